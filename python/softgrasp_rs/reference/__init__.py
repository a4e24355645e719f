"""Readable NumPy reference of the thesis's formulas, one function per equation (cited).

Radians in and out; lengths in any consistent unit (the thesis uses cm); forces in newtons.
This module only hands names on: see the submodules for the formulas.
"""

from __future__ import annotations

from softgrasp_rs.reference.theta_max import (
    friction_half_angle,
    theta_max_asymmetric_bottom,
    theta_max_asymmetric_centre,
    theta_max_bottom,
    theta_max_centre,
    theta_max_top,
)

__all__ = [
    "friction_half_angle",
    "theta_max_asymmetric_bottom",
    "theta_max_asymmetric_centre",
    "theta_max_bottom",
    "theta_max_centre",
    "theta_max_top",
]
