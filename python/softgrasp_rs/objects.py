"""Objects and fingertips for grasps of any shape: the kernel's classes, documented here.

An :class:`Object` lives in its own frame, the frame of every fingertip pose. Primitives are
centred at the origin; cylinders and capsules have their axis along z. Meshes are arrays
(vertices ``(V, 3)``, faces ``(F, 3)`` of vertex indices), open or closed, convex or not; a
closed, consistently oriented mesh gets its volume and centroid computed (the centre of mass
of a uniform solid), an open one needs ``centre=``. Lengths are in whatever unit the geometry
uses — many mesh files are in millimetres — and every answer scales with it.

A :class:`Fingertip` approaches the object along its own **+z** axis:

- ``Fingertip.ball(r)``: a ball of radius r at its frame's origin;
- ``Fingertip.capsule(r, h)``: the points within r of the segment ``x ∈ [−h, h]`` (a finger
  lying across the approach, touching with its side);
- ``Fingertip.box((a, b, c))``: a parallel-jaw pad, contact face ``z = +c``.

Its pressure profile (``"uniform"``, ``"hertz"`` eq. 14–15, ``"winkler"`` eq. 16) weights its
patches' samples.

Both are the kernel's classes (``softgrasp_rs._core``) themselves: their constructors check
every argument (an :class:`~softgrasp_rs.errors.ArgumentError` or
:class:`~softgrasp_rs.errors.ArgumentTypeError` naming it), and they pickle by their
constructor's arguments (for Dask workers and multiprocessing).

``Object``: build one with ``Object.sphere(radius)``, ``Object.cylinder(radius,
half_height)`` (axis z, ``z ∈ [−half_height, half_height]``), ``Object.box((a, b, c))``,
``Object.capsule(radius, half_height)``, ``Object.convex_hull(points, centre=None)`` (``(n,
3)`` points, n ≥ 4, not coplanar; centre: their hull's centroid unless given),
``Object.from_mesh(vertices, faces, *, centre=None)`` (``(V, 3)`` finite coordinates, ``(F,
3)`` integer vertex indices; degenerate faces dropped and counted in ``dropped_faces``),
``Object.from_trimesh(mesh, *, centre=None)`` or ``Object.from_file(path, *, scale=1.0,
centre=None)`` (trimesh, the ``mesh`` extra). Attributes: ``kind`` (``"sphere"``,
``"cylinder"``, ``"box"``, ``"capsule"``, ``"convex_hull"`` or ``"mesh"``), ``centre`` (the
reference point of wrenches), ``volume`` (None for an open mesh), ``length`` (the largest
distance from the centre to the surface: the default torque scale), ``closed``,
``n_faces``, ``dropped_faces`` (meshes) and ``mesh`` (the ``(vertices, faces)`` a mesh was
built from, None for primitives).

``Fingertip``: ``Fingertip.ball(radius, profile="uniform")``, ``Fingertip.capsule(radius,
half_length, profile="uniform")``, ``Fingertip.box((a, b, c), profile="uniform")`` (a
``profile`` of None is ``"uniform"``; ``Object.from_file``'s ``scale`` of None is 1).
Attributes: ``kind`` (``"ball"``, ``"capsule"`` or ``"box"``), ``profile`` and
``thickness`` (its extent along the approach; an indentation must be smaller).

Sizes (radii, half-extents, a hull's or mesh's length) must lie in
[:data:`MIN_LENGTH`, :data:`MAX_COORDINATE`] = [1e-50, 1e50] and every coordinate within
±:data:`MAX_COORDINATE` (any length unit), so that no area, volume or torque derived from them
overflows or underflows; outside, an :class:`~softgrasp_rs.errors.ArgumentError` says so.
"""

from __future__ import annotations

from typing import Any

from softgrasp_rs import _core
from softgrasp_rs._core import Fingertip, Object

__all__ = ["Fingertip", "Object"]

#: Largest |coordinate| or size accepted anywhere (objects, centres, patch points), in the
#: length unit: the kernel's bound, so that no area, volume or torque derived overflows.
MAX_COORDINATE: float = _core.MAX_COORDINATE

#: Smallest size of an object (radius, half-extent, a hull's or mesh's length): the kernel's.
MIN_LENGTH: float = _core.MIN_LENGTH


# Pickles written before the classes moved into the kernel name these rebuilders; they still
# load (the kernel's constructors check the arguments again).
def _rebuild_object(name: str, args: tuple[Any, ...], kwargs: dict[str, Any]) -> Object:
    return getattr(Object, "from_mesh" if name == "mesh" else name)(*args, **kwargs)  # type: ignore[no-any-return]


def _rebuild_tip(name: str, args: tuple[Any, ...]) -> Fingertip:
    return getattr(Fingertip, name)(*args)  # type: ignore[no-any-return]
