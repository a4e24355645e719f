"""Section 7.3, Tables 8, 9, 21 and 23: θ_max of Nguyen's condition, symmetric and asymmetric."""

from __future__ import annotations

import numpy as np

from softgrasp_rs.reference import theta_max as tm
from softgrasp_rs.reproduce.build import DEG, column_records, finger_columns, gate, printed, scalar
from softgrasp_rs.reproduce.derive import SOFT, Derived, asymmetric_arc, theta_max_symmetric
from softgrasp_rs.reproduce.records import Record, within_half_unit

_EQ = {
    "centre": "eq. 19: atan μ",
    "bottom": "eq. 22: atan μ + s/2R",
    "top": "eq. 21: atan μ − s/2R",
}
_NAME = {"centre": "centre-point", "bottom": "lowest arc-point", "top": "highest arc-point"}


def _symmetric_from_printed(tip: str, model: str, radius: float) -> float:
    """The section 7.3 worked example: printed μ (0.8310 / 1.1509) and s (0.39919 / 0.63380)."""
    mu = float(printed(f"t3.mu.{tip}"))
    s = float(printed(f"s73.arc.{tip}"))
    if model == "centre":
        return float(np.degrees(tm.theta_max_centre(mu)))
    f = tm.theta_max_bottom if model == "bottom" else tm.theta_max_top
    return float(np.degrees(f(mu, s, radius)))


def _implied_arc(tip: str, model: str, radius: float, key: str) -> str:
    """The arc length a non-reproduced printed θ_max implies with the printed μ."""
    if model == "centre" or within_half_unit(
        printed(key), _symmetric_from_printed(tip, model, radius)
    ):
        return ""
    alpha = np.arctan(float(printed(f"t3.mu.{tip}")))
    sign = 1.0 if model == "bottom" else -1.0
    s = sign * (np.radians(float(printed(key))) - alpha) * 2 * radius
    return f"; the printed value implies s = {s:.5f} cm"


def symmetric(d: Derived) -> list[Record]:
    out = []
    for tip in SOFT:
        out.append(
            scalar(
                "Section 7.3",
                f"s73.arc.{tip}",
                f"{tip} arc length s used",
                d.arc_exp[tip],
                "cm",
                "Table 4 mean",
            )
        )
    gates = {
        tip: [(f"t3.mu.{tip}", [d.mu[tip]]), (f"s73.arc.{tip}", [d.arc_exp[tip]])] for tip in SOFT
    }
    for model in ("centre", "bottom", "top"):
        for tip in SOFT:
            value = np.degrees(theta_max_symmetric(d, tip, model))
            alt = _symmetric_from_printed(tip, model, d.radius)
            key = f"s73.{model}.{tip}"
            note = f"{_EQ[model]}; with the printed μ, s: {alt:.5f}°" + _implied_arc(
                tip, model, d.radius, key
            )
            out.append(
                scalar(
                    "Section 7.3",
                    key,
                    f"{tip} {_NAME[model]} θ_max",
                    value,
                    DEG,
                    note,
                    gate(alt, *gates[tip]),
                )
            )
    for tip in SOFT:
        for model in ("centre", "bottom", "top"):
            value = np.degrees(theta_max_symmetric(d, tip, model))
            out.append(
                scalar(
                    "Table 8",
                    f"t8.{model}.{tip}",
                    f"{tip} {_NAME[model]} model",
                    value,
                    DEG,
                    _EQ[model],
                )
            )
    return out


def table9(d: Derived) -> list[Record]:
    t = "Table 9"
    out = [
        scalar(
            t,
            "t9.centre.PLA",
            "PLA centre-point model",
            np.degrees(tm.theta_max_asymmetric_centre(d.mu["PLA"])),
            DEG,
            "eq. 31: 2 atan μ",
        )
    ]
    for tip in SOFT:
        s = asymmetric_arc(d, tip)
        mu_p, s_p = float(printed(f"t3.mu.{tip}")), float(printed(f"t9.arc.{tip}"))
        g = [(f"t3.mu.{tip}", [d.mu[tip]]), (f"t9.arc.{tip}", [s])]
        out += [
            scalar(
                t,
                f"t9.arc.{tip}",
                f"{tip} contact arc length",
                s,
                "cm",
                f"mean of table {21 if tip == '30A' else 23}'s average arc column (eq. 24)",
            ),
            scalar(
                t,
                f"t9.centre.{tip}",
                f"{tip} centre-point model",
                np.degrees(tm.theta_max_asymmetric_centre(d.mu[tip])),
                DEG,
                "eq. 31: 2 atan μ",
            ),
            scalar(
                t,
                f"t9.bottom.{tip}",
                f"{tip} bottom-point set-of-cones model",
                np.degrees(tm.theta_max_asymmetric_bottom(d.mu[tip], s, d.radius)),
                DEG,
                "eq. 32/46: 2 atan μ + s/R (a full s/R, R = 3 cm)",
                gate(float(np.degrees(tm.theta_max_asymmetric_bottom(mu_p, s_p, d.radius))), *g),
            ),
        ]
    return out


def tables21_23(d: Derived) -> list[Record]:
    out = []
    note = "eq. 27 (mid angle) and eq. 24 (arc), R = 3 cm; negative: below the mid-line"
    for tip, table, file, line in (
        ("30A", "Table 21", "table21_asymmetric_30a.csv", 1799),
        ("15A", "Table 23", "table23_asymmetric_15a.csv", 1833),
    ):
        tr = d.asymmetric[tip]
        cols = [
            *finger_columns(tr),
            ("average_arc_length_cm", "average arc length", tr.arc_average, "cm"),
        ]
        out += column_records(table, file, line, cols, note)
    return out


def records(d: Derived) -> list[Record]:
    """Every record of this module."""
    return symmetric(d) + table9(d) + tables21_23(d)
