"""softgrasp_rs: the general library's names (the thesis's parametric wing is softgrasp_rs.thesis).

The set-of-cones soft-finger grasp model, with a Rust kernel.

Implements "Incorporating contact area in soft finger grasp models" (the thesis): a soft
fingertip touches a curved object over a contact patch, modelled as a set of Coulomb friction
cones, one per patch point.

Units: radians in the API (degrees only at the CLI and in printed tables), lengths in any
consistent unit (the thesis uses cm), forces in newtons.

- :mod:`softgrasp_rs.reference` -- readable NumPy reference of every thesis formula.
- :mod:`softgrasp_rs.thesis` -- the thesis's parametric wing: patches and wrenches of a
  fingertip at angle θ on a disk, sphere or cylinder of radius R (``contact_patch_2d``,
  ``grasp_wrenches_2d``, ...), the θ_max closed forms and the presets (R, r, W, the three
  fingertips). Those names were top-level names before and still work there for one release,
  with a :class:`DeprecationWarning`.
- :mod:`softgrasp_rs.errors` -- :class:`SoftgraspError`, the base of every exception the
  package raises, and its subclasses.
- :func:`max_torsion`, :func:`limit_surface`, :func:`mujoco_friction` -- soft-contact models
  of a patch (:mod:`softgrasp_rs.soft_contact`).
"""

from __future__ import annotations

from typing import Any

from softgrasp_rs import errors, reference, thesis
from softgrasp_rs._core import __version__
from softgrasp_rs.batch import (
    GraspLabels,
    approach_pose,
    cast_rays,
    evaluate_grasps,
    graspnet_fingertip,
    graspnet_labels,
    min_friction,
    poses_from_graspnet,
    sample_antipodal,
)
from softgrasp_rs.closure import (
    FC_TOL,
    closure_margin,
    closure_margin_batch,
    epsilon_quality,
    epsilon_quality_batch,
    force_closure,
    force_closure_batch,
    nguyen_two_contacts,
)
from softgrasp_rs.errors import SoftgraspError, TooLargeError
from softgrasp_rs.forces import contact_forces, min_normal_force, slip_angle
from softgrasp_rs.grasp import (
    GRASP_CONTACT_MODELS,
    ObjectPatch,
    SqueezeForces,
    contact_patch,
    grasp_wrenches,
    squeeze_forces,
)
from softgrasp_rs.objects import Fingertip, Object
from softgrasp_rs.patch import SpatialPatch
from softgrasp_rs.soft_contact import limit_surface, max_torsion, mujoco_friction
from softgrasp_rs.sweep import SweepResult, sweep, theta_max
from softgrasp_rs.wrench import (
    cone_edges,
    contact_wrenches,
    set_of_cones_wrenches,
    tangent_basis,
)

__all__ = [
    "FC_TOL",
    "GRASP_CONTACT_MODELS",
    "Fingertip",
    "GraspLabels",
    "Object",
    "ObjectPatch",
    "SoftgraspError",
    "SpatialPatch",
    "SqueezeForces",
    "SweepResult",
    "TooLargeError",
    "__version__",
    "approach_pose",
    "cast_rays",
    "closure_margin",
    "closure_margin_batch",
    "cone_edges",
    "contact_forces",
    "contact_patch",
    "contact_wrenches",
    "epsilon_quality",
    "epsilon_quality_batch",
    "errors",
    "evaluate_grasps",
    "force_closure",
    "force_closure_batch",
    "grasp_wrenches",
    "graspnet_fingertip",
    "graspnet_labels",
    "limit_surface",
    "max_torsion",
    "min_friction",
    "min_normal_force",
    "mujoco_friction",
    "nguyen_two_contacts",
    "poses_from_graspnet",
    "reference",
    "sample_antipodal",
    "set_of_cones_wrenches",
    "slip_angle",
    "squeeze_forces",
    "sweep",
    "tangent_basis",
    "thesis",
    "theta_max",
]


def __getattr__(name: str) -> Any:
    # The thesis's parametric names moved to softgrasp_rs.thesis; one release of grace.
    if name in thesis.MOVED_FROM_TOP_LEVEL:
        import warnings

        warnings.warn(
            f"softgrasp_rs.{name} moved to softgrasp_rs.thesis.{name}; the top-level name "
            "will be removed in the next release",
            DeprecationWarning,
            stacklevel=2,
        )
        return getattr(thesis, name)
    raise AttributeError(f"module 'softgrasp_rs' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted({*globals(), *thesis.MOVED_FROM_TOP_LEVEL})
