"""Every derived quantity of the thesis, recomputed from the raw data through the reference.

Nothing here reads a printed thesis value: the inputs are the raw CSVs only
(:mod:`softgrasp_rs.thesis_data`). Angles are radians here; the tables convert to degrees.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from softgrasp_rs.reference import experiment as ex
from softgrasp_rs.reference import forces as fo
from softgrasp_rs.reference import theta_max as tm
from softgrasp_rs.thesis_data import FINGERTIPS, ThesisData

SOFT = ("30A", "15A")
MODELS = ("resultant", "centre")  # the two scale tests of appendix 8


@dataclass
class Trials:
    """Per-trial angles (rad) and arc lengths (cm) of both fingers, and their averages."""

    mid_left: NDArray[np.float64]
    mid_right: NDArray[np.float64]
    arc_left: NDArray[np.float64]
    arc_right: NDArray[np.float64]

    @property
    def mid_average(self) -> NDArray[np.float64]:
        return 0.5 * (self.mid_left + self.mid_right)

    @property
    def arc_average(self) -> NDArray[np.float64]:
        return 0.5 * (self.arc_left + self.arc_right)


def _trials(table: dict[str, NDArray], radius: float) -> Trials:
    """Eq. 24 and 27 for both fingers of a four-height table (12, 14, 20, 22)."""
    return Trials(
        ex.mid_angle(table["d1_left_cm"], table["d2_left_cm"], radius),
        ex.mid_angle(table["d1_right_cm"], table["d2_right_cm"], radius),
        ex.arc_length_from_heights(table["d1_left_cm"], table["d2_left_cm"], radius),
        ex.arc_length_from_heights(table["d1_right_cm"], table["d2_right_cm"], radius),
    )


@dataclass
class ScaleTest:
    """One scale test of appendix 8 (tables 16–19)."""

    arcs: NDArray[np.float64]  # eq. 24 per trial, cm
    masses: NDArray[np.float64]  # scale readings, g (fingertip included)
    force: float  # mean normal force, N (fingertip mass removed, figure 38)
    force_se: float  # its standard error, N
    predicted_force: float  # the model's normal force per finger, N (the test's target)


@dataclass
class Derived:
    """All recomputed quantities (radians, cm, N, g)."""

    radius: float
    weight: float
    gravity: float
    fingertip_mass_g: float
    incline_mean_deg: dict[str, float] = field(default_factory=dict)
    mu: dict[str, float] = field(default_factory=dict)
    pla_left: NDArray[np.float64] = field(default_factory=lambda: np.empty(0))
    pla_right: NDArray[np.float64] = field(default_factory=lambda: np.empty(0))
    main: dict[str, Trials] = field(default_factory=dict)
    asymmetric: dict[str, Trials] = field(default_factory=dict)
    theta_exp: dict[str, float] = field(default_factory=dict)  # Table 4 population mean angle
    arc_exp: dict[str, float] = field(default_factory=dict)  # Table 4 population mean arc
    resultant: dict[str, float] = field(default_factory=dict)  # Table 5, eq. 28
    normal_resultant: dict[str, float] = field(default_factory=dict)  # Table 5, eq. 29
    normal_centre: dict[str, float] = field(default_factory=dict)  # eq. 30, two fingers
    scale: dict[tuple[str, str], ScaleTest] = field(default_factory=dict)

    @property
    def pla_average(self) -> NDArray[np.float64]:
        return 0.5 * (self.pla_left + self.pla_right)

    def average_angles(self, tip: str) -> NDArray[np.float64]:
        """Per-trial average angle (rad) of a fingertip's 20 trials (both fingers)."""
        return self.pla_average if tip == "PLA" else self.main[tip].mid_average


def derive(data: ThesisData) -> Derived:
    """Recompute everything from the raw data (the order of the thesis's argument)."""
    s = data.setup
    radius = s.cylinder_radius_cm
    d = Derived(
        radius=radius,
        weight=float(ex.weight_force(s.cylinder_mass_kg, s.gravity_m_per_s2)),
        gravity=s.gravity_m_per_s2,
        fingertip_mass_g=s.fingertip_mass_g,
    )
    for tip in FINGERTIPS:  # Table 10 / Table 3: mean of tan over the incline trials
        angles = data.incline_angles_deg(tip)
        d.incline_mean_deg[tip] = float(np.mean(angles))
        d.mu[tip] = float(np.mean(ex.mu_from_incline(np.radians(angles))))
    pla = data.tables["pla"]  # Table 11: eq. 40
    d.pla_left = ex.contact_angle(pla["d_left_cm"], radius)
    d.pla_right = ex.contact_angle(pla["d_right_cm"], radius)
    for tip in SOFT:  # Tables 13, 15, 21, 23
        d.main[tip] = _trials(data.tables[f"main_{tip.lower()}"], radius)
        d.asymmetric[tip] = _trials(data.tables[f"asymmetric_{tip.lower()}"], radius)
    for tip in FINGERTIPS:  # Table 4: population means
        d.theta_exp[tip] = float(np.mean(d.average_angles(tip)))
    for tip in SOFT:
        d.arc_exp[tip] = float(np.mean(d.main[tip].arc_average))
        args = (d.weight, d.mu[tip], d.theta_exp[tip], d.arc_exp[tip], radius)
        d.resultant[tip] = float(fo.resultant_force(*args, fingers=2))
        d.normal_resultant[tip] = float(fo.resultant_cone_normal_force(*args, fingers=2))
        d.normal_centre[tip] = float(
            fo.centre_point_normal_force(d.weight, d.mu[tip], d.theta_exp[tip], fingers=2)
        )
    for tip in SOFT:  # Tables 16-19 and appendix 8
        for model in MODELS:
            t = data.tables[f"scale_{model}_{tip.lower()}"]
            masses = t["scale_mass_g"]
            predicted = d.normal_resultant[tip] if model == "resultant" else d.normal_centre[tip]
            d.scale[(model, tip)] = ScaleTest(
                arcs=ex.arc_length_from_heights(t["d1_cm"], t["d2_cm"], radius),
                masses=masses,
                force=float(
                    ex.scale_normal_force(np.mean(masses), s.fingertip_mass_g, s.gravity_m_per_s2)
                ),
                force_se=float(ex.standard_error(masses)) * 1e-3 * s.gravity_m_per_s2,
                predicted_force=predicted,
            )
    return d


def theta_max_symmetric(d: Derived, tip: str, model: str) -> float:
    """Table 8: θ_max (rad) of the symmetric grasp, centre / bottom / top model."""
    if model == "centre":
        return float(tm.theta_max_centre(d.mu[tip]))
    f = tm.theta_max_bottom if model == "bottom" else tm.theta_max_top
    return float(f(d.mu[tip], d.arc_exp[tip], d.radius))


def asymmetric_arc(d: Derived, tip: str) -> float:
    """Table 9: mean of the per-trial average arc lengths of tables 21/23 (cm)."""
    return float(np.mean(d.asymmetric[tip].arc_average))
