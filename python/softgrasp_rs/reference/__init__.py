"""Readable NumPy reference of the thesis's formulas, one function per equation (cited).

Radians in and out; lengths in any consistent unit (the thesis uses cm); forces in newtons.
This module only hands names on: see the submodules for the formulas.
"""

from __future__ import annotations

from softgrasp_rs.reference import elastic, experiment, forces  # noqa: F401  (eq. 23-30)
from softgrasp_rs.reference.closure import (
    eq8_wrench_matrix,
    force_closure_hull,
    nguyen_angles,
    nguyen_set_of_cones,
    nguyen_two_finger,
    planar_force_balance,
    planar_primitive_wrenches,
    separating_direction,
)
from softgrasp_rs.reference.cones import (
    CONTACT_MODELS,
    cone_edges_2d,
    cone_edges_3d,
    coulomb_condition,
    friction_half_angle,
    in_contact_cone,
    in_frictionless_cone,
    in_point_contact_cone,
    in_soft_finger_cone,
    tangent_basis,
)
from softgrasp_rs.reference.contact import (
    effective_modulus,
    effective_radius,
    hertz_contact_radius,
    hertz_max_pressure,
    hertz_pressure,
    hertz_radius_scaling,
    winkler_pressure,
)
from softgrasp_rs.reference.elastic import (
    elastic_min_pressure,
    elastic_slip_angle,
    elastic_squeeze_force,
    elastic_theta_max,
)
from softgrasp_rs.reference.limit_surface import limit_surface_value, within_limit_surface
from softgrasp_rs.reference.patch import (
    PATCH_PROFILES,
    ContactPatch2D,
    SpherePatch,
    arc_half_angle,
    contact_patch_2d,
    contact_patch_sphere,
)
from softgrasp_rs.reference.theta_max import (
    theta_max_asymmetric_bottom,
    theta_max_asymmetric_centre,
    theta_max_bottom,
    theta_max_centre,
    theta_max_top,
)
from softgrasp_rs.reference.wrench import (
    contact_adjoint,
    grasp_map,
    hat,
    planar_contact_adjoint,
    planar_grasp_map,
    planar_wrench,
    planar_wrench_basis,
    spatial_wrench,
    symmetric_grasp_frames,
    wrench_basis,
)

__all__ = [
    "CONTACT_MODELS",
    "PATCH_PROFILES",
    "ContactPatch2D",
    "SpherePatch",
    "arc_half_angle",
    "cone_edges_2d",
    "cone_edges_3d",
    "contact_adjoint",
    "contact_patch_2d",
    "contact_patch_sphere",
    "coulomb_condition",
    "effective_modulus",
    "effective_radius",
    "elastic_min_pressure",
    "elastic_slip_angle",
    "elastic_squeeze_force",
    "elastic_theta_max",
    "eq8_wrench_matrix",
    "force_closure_hull",
    "friction_half_angle",
    "grasp_map",
    "hat",
    "hertz_contact_radius",
    "hertz_max_pressure",
    "hertz_pressure",
    "hertz_radius_scaling",
    "in_contact_cone",
    "in_frictionless_cone",
    "in_point_contact_cone",
    "in_soft_finger_cone",
    "limit_surface_value",
    "nguyen_angles",
    "nguyen_set_of_cones",
    "nguyen_two_finger",
    "planar_contact_adjoint",
    "planar_force_balance",
    "planar_grasp_map",
    "planar_primitive_wrenches",
    "planar_wrench",
    "planar_wrench_basis",
    "separating_direction",
    "spatial_wrench",
    "symmetric_grasp_frames",
    "tangent_basis",
    "theta_max_asymmetric_bottom",
    "theta_max_asymmetric_centre",
    "theta_max_bottom",
    "theta_max_centre",
    "theta_max_top",
    "winkler_pressure",
    "within_limit_surface",
    "wrench_basis",
]
