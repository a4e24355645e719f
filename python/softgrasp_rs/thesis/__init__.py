"""The thesis's parametric wing: disk, sphere and cylinder patches, wrenches, closed forms, presets.

The general library (objects, fingertips, poses, patches and grasps on any shape, batches,
closure, soft contact, sweeps, forces) is the top level of :mod:`softgrasp_rs`. This namespace
holds the thesis's own parametrisation — an object of radius R centred at the origin, a
fingertip of radius r at polar angle θ pressed δ into it — and its presets::

    from softgrasp_rs import thesis
    patch = thesis.contact_patch_2d(thesis.RADIUS, thesis.FINGER_RADIUS, 0.3, 0.2, 7)
    w = thesis.grasp_wrenches_2d(0.3, thesis.fingertip("30A").mu, 0.4, thesis.RADIUS)

- :func:`contact_patch_2d`, :func:`contact_patch_arc`, :func:`contact_patch_sphere`,
  :func:`contact_patch_cylinder`, :func:`cylinder_patch_extent`, :class:`PlanarPatch`
  (section 4; implemented in :mod:`softgrasp_rs.patch`);
- :func:`grasp_wrenches_2d`, :func:`grasp_wrenches_3d`: the symmetric two-finger grasp's
  set-of-cones wrenches (:mod:`softgrasp_rs.wrench`);
- :func:`theta_max_closed_form`: eqs. 19, 21, 22, 31, 32;
- the presets (:mod:`softgrasp_rs.thesis.presets`): :data:`RADIUS`, :data:`FINGER_RADIUS`,
  :data:`WEIGHT`, :data:`FINGERTIPS`, :func:`fingertip`, ...

These names were top-level names of :mod:`softgrasp_rs` before; there they still work for one
release, with a :class:`DeprecationWarning`.

Angles in radians; lengths in any consistent unit (the thesis: cm).
"""

from __future__ import annotations

from softgrasp_rs._api import theta_max_closed_form
from softgrasp_rs.patch import (
    PlanarPatch,
    contact_patch_2d,
    contact_patch_arc,
    contact_patch_cylinder,
    contact_patch_sphere,
    cylinder_patch_extent,
)
from softgrasp_rs.thesis import presets
from softgrasp_rs.thesis.presets import *  # noqa: F403 (the presets, listed once in presets.__all__)
from softgrasp_rs.wrench import grasp_wrenches_2d, grasp_wrenches_3d

__all__ = [
    "MOVED_FROM_TOP_LEVEL",
    "PlanarPatch",
    "contact_patch_2d",
    "contact_patch_arc",
    "contact_patch_cylinder",
    "contact_patch_sphere",
    "cylinder_patch_extent",
    "grasp_wrenches_2d",
    "grasp_wrenches_3d",
    "theta_max_closed_form",
]
#: The parametric names that moved here from the top level of :mod:`softgrasp_rs` (which
#: still answers them, with a DeprecationWarning, for one release).
MOVED_FROM_TOP_LEVEL: tuple[str, ...] = tuple(__all__[1:])  # the list above but its name
__all__ += presets.__all__  # the presets, listed in presets.py
