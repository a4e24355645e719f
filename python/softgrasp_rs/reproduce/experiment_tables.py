"""Tables 3, 4, 10, 11, 13, 15 and appendix 6: μ, contact angles and arc lengths."""

from __future__ import annotations

import math

import numpy as np

from softgrasp_rs.reference import experiment as ex
from softgrasp_rs.reproduce.build import (
    DEG,
    Rows,
    column_records,
    finger_columns,
    printed,
    printed_table,
)
from softgrasp_rs.reproduce.derive import SOFT, Derived
from softgrasp_rs.reproduce.records import Record, last_digit_unit, within_half_unit
from softgrasp_rs.thesis_data import FINGERTIPS, ThesisData


def _mu_note(data: ThesisData, tip: str) -> str:
    tan_of_mean = np.tan(np.radians(np.mean(data.incline_angles_deg(tip))))
    return (
        f"eq. 23, mean of tan θ_i over the trials; tan(mean θ) would give {tan_of_mean:.5f}; "
        f"with each tan θ_i rounded to 4 decimals first: {_mu_rounded_trials(data, tip):.6f}"
    )


def _mu_rounded_trials(data: ThesisData, tip: str) -> float:
    """Table 10's μ with the per-trial tan θ_i rounded to 4 decimals before averaging.

    The precision the thesis prints μ with; this intermediate rounding reproduces the
    printed PLA 0.11687 (full precision gives 0.116885).
    """
    return float(np.mean(np.round(ex.mu_from_incline(np.radians(data.incline_angles_deg(tip))), 4)))


def table10(d: Derived, data: ThesisData) -> list[Record]:
    out = []
    for row in printed_table("table10_incline.csv"):
        tip = row["fingertip"]
        line = 1413 + FINGERTIPS.index(tip)
        mean = d.incline_mean_deg[tip]
        out.append(
            Record(
                "Table 10", f"{tip} average angle", row["average_angle_deg"], mean, DEG, "", line
            )
        )
        mu = (row["mu"], d.mu[tip], "", _mu_note(data, tip), line, _mu_rounded_trials(data, tip))
        out.append(Record("Table 10", f"{tip} average μ", *mu))
    return out


def table3(d: Derived, data: ThesisData) -> list[Record]:
    rows = Rows("Table 3")
    for tip in FINGERTIPS:
        quantity = f"{tip} coefficient of static friction"
        alt = _mu_rounded_trials(data, tip)
        rows.add(f"t3.mu.{tip}", quantity, d.mu[tip], "", _mu_note(data, tip), alt)
    return rows


def _truncated(key: str, value: float) -> str:
    """A note clause when the printed value is the recomputation truncated, not rounded."""
    text = printed(key)
    unit = last_digit_unit(text)
    cut = math.floor(value / unit + 1e-9) * unit
    if within_half_unit(text, value) or not within_half_unit(text, cut):
        return ""
    return f"; the printed value is {value:.4g} truncated, not rounded"


def _se_note(key: str, per_trial: np.ndarray, per_finger: np.ndarray) -> str:
    """How the ± is computed, and what the alternatives would give."""
    sd = float(np.std(per_trial, ddof=1))
    se_all = float(ex.standard_error(per_finger))
    note = (
        f"SE = sample SD/√n of the {per_trial.size} per-trial averages; SE of the "
        f"{per_finger.size} single-finger values: {se_all:.3g}; SD of the averages: {sd:.3g}"
    )
    if not within_half_unit(printed(key), float(ex.standard_error(per_trial))):
        if within_half_unit(printed(key), sd):
            note += "; the printed ± is the SD, not the SE"
    return note


def table4(d: Derived) -> list[Record]:
    rows = Rows("Table 4")
    for tip in FINGERTIPS:
        if tip == "PLA":
            left, right, eq = d.pla_left, d.pla_right, "40"
        else:
            tr, eq = d.main[tip], "27"
            left, right = tr.mid_left, tr.mid_right
            both = np.concatenate([tr.arc_left, tr.arc_right])
            se = ex.standard_error(tr.arc_average)
            for side, arcs in (("lf", tr.arc_left), ("rf", tr.arc_right)):
                quantity = f"{tip} mean {side.upper()} arc length"
                rows.add(f"t4.arc_{side}.{tip}", quantity, np.mean(arcs), "cm", "eq. 24")
            rows.add(f"t4.arc.{tip}", f"{tip} population mean arc length", d.arc_exp[tip], "cm")
            rows.add(f"t4.arc_se.{tip}", f"{tip} ± arc length", se, "cm",
                     _se_note(f"t4.arc_se.{tip}", tr.arc_average, both))  # fmt: skip
        averages = np.degrees(0.5 * (left + right))
        both = np.degrees(np.concatenate([left, right]))
        for side, angles in (("lf", left), ("rf", right)):
            key = f"t4.angle_{side}.{tip}"
            mean = float(np.degrees(np.mean(angles)))
            note = f"mean of eq. {eq} over the trials" + _truncated(key, mean)
            rows.add(key, f"{tip} mean {side.upper()} max angle", mean, DEG, note)
        rows.add(f"t4.angle.{tip}", f"{tip} population mean max angle", np.mean(averages), DEG)
        rows.add(f"t4.angle_se.{tip}", f"{tip} ± max angle", ex.standard_error(averages), DEG,
                 _se_note(f"t4.angle_se.{tip}", averages, both))  # fmt: skip
    return rows


def table11(d: Derived) -> list[Record]:
    cols = [
        ("angle_left_deg", "LH angle", np.degrees(d.pla_left), DEG),
        ("angle_right_deg", "RH angle", np.degrees(d.pla_right), DEG),
        ("average_angle_deg", "average angle", np.degrees(d.pla_average), DEG),
    ]
    return column_records("Table 11", "table11_pla.csv", 1469, cols, "eq. 40: asin(d/R)")


def table13_15(d: Derived) -> list[Record]:
    note = "eq. 24 (arc) and eq. 27 (mid angle), R = 3 cm"
    out = []
    places = {
        "30A": ("Table 13", "table13_30a.csv", 1523),
        "15A": ("Table 15", "table15_15a.csv", 1578),
    }
    for tip in SOFT:
        tr = d.main[tip]
        cols = [
            *finger_columns(tr),
            ("average_angle_deg", "average angle", np.degrees(tr.mid_average), DEG),
            ("average_arc_length_cm", "average arc length", tr.arc_average, "cm"),
        ]
        out += column_records(*places[tip], cols, note)
    return out


def appendix6(d: Derived) -> list[Record]:
    """The sample calculation: PLA trial 7, right finger (d = 0.3528 cm)."""
    rows = Rows("Appendix 6")
    if d.pla_right.size >= 7:
        angle = float(d.pla_right[6])
        note = "eq. 40 for table 11 trial 7, right finger"
        rows.add("a6.angle_rad", "PLA trial 7 RF θ_max (rad)", angle, "rad", note)
        rows.add("a6.angle_deg", "PLA trial 7 RF θ_max", np.degrees(angle), DEG, note)
    return rows


def records(d: Derived, data: ThesisData) -> list[Record]:
    """Every record of this module."""
    return (
        table3(d, data) + table4(d) + table10(d, data) + appendix6(d) + table11(d) + table13_15(d)
    )
