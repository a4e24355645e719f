"""Tables 5–7, 16–19, appendix 8 and the numbers of section 7.1: forces and the scale tests."""

from __future__ import annotations

import numpy as np

from softgrasp_rs.reference import experiment as ex
from softgrasp_rs.reference import forces as fo
from softgrasp_rs.reproduce.build import (
    DEG,
    Rows,
    column_records,
    gate,
    printed,
    printed_table,
)
from softgrasp_rs.reproduce.derive import MODELS, SOFT, Derived
from softgrasp_rs.reproduce.records import Record
from softgrasp_rs.thesis_data import ThesisData

#: (model, fingertip) -> (table, printed-values file, thesis line) of the scale tests
SCALE_TABLES = {
    ("resultant", "30A"): ("Table 16", "table16_scale_resultant_30a.csv", 1615),
    ("resultant", "15A"): ("Table 17", "table17_scale_resultant_15a.csv", 1647),
    ("centre", "30A"): ("Table 18", "table18_scale_centre_30a.csv", 1681),
    ("centre", "15A"): ("Table 19", "table19_scale_centre_15a.csv", 1713),
}
_KEY = {"resultant": "t6", "centre": "t7"}  # Table 6: resultant-cone test, Table 7: centre-point
_WORD = {"resultant": "resultant-cone", "centre": "centre-point"}


def _printed_arc_column(model: str, tip: str) -> np.ndarray:
    """The thesis's printed arc-length column of tables 16–19 (quoted in notes only)."""
    rows = printed_table(SCALE_TABLES[(model, tip)][1])
    return np.array([float(r["arc_length_cm"]) for r in rows])


def _printed_inputs(tip: str) -> tuple[float, float, float]:
    """μ (Table 3), θ (Table 4, in rad) and s (Table 4) as the thesis printed them."""
    mu, theta, s = (printed(f"{k}.{tip}") for k in ("t3.mu", "t4.angle", "t4.arc"))
    return float(mu), float(np.radians(float(theta))), float(s)


def _inputs_reproduced(d: Derived, tip: str) -> list[tuple[str, list[float | None]]]:
    """Gate entries for the printed μ, θ, s (see :func:`build.gate`)."""
    return [
        (f"t3.mu.{tip}", [d.mu[tip]]),
        (f"t4.angle.{tip}", [np.degrees(d.theta_exp[tip])]),
        (f"t4.arc.{tip}", [d.arc_exp[tip]]),
    ]


def _predicted_from_printed(d: Derived, model: str, tip: str) -> float:
    """The model's normal force from the printed μ, θ, s."""
    mu, theta, s = _printed_inputs(tip)
    if model == "resultant":
        return float(fo.resultant_cone_normal_force(d.weight, mu, theta, s, d.radius))
    return float(fo.centre_point_normal_force(d.weight, mu, theta))


def table5(d: Derived) -> list[Record]:
    rows = Rows("Table 5")
    for tip in SOFT:
        args = (d.mu[tip], d.theta_exp[tip], d.arc_exp[tip], d.radius)
        mu, theta, s = _printed_inputs(tip)
        r_p = float(fo.resultant_force(d.weight, mu, theta, s, d.radius))
        gated = _inputs_reproduced(d, tip)
        base = f"fingers = 2, W = {d.weight:.4f} N, μ of table 10, θ and s of table 4"
        r245 = float(fo.resultant_force(0.245, *args))
        n245 = float(fo.resultant_cone_normal_force(0.245, *args))
        rows.add(f"t5.resultant.{tip}", f"{tip} resultant force R", d.resultant[tip], "N",
                 f"eq. 28, {base}; W = 0.245 N (the text) would give {r245:.3f}",
                 gate(r_p, *gated))  # fmt: skip
        rows.add(f"t5.normal.{tip}", f"{tip} normal force N", d.normal_resultant[tip], "N",
                 f"eq. 29, {base}; W = 0.245 N would give {n245:.3f}",
                 gate(_predicted_from_printed(d, "resultant", tip), *gated))  # fmt: skip
    return rows


def section71(d: Derived, data: ThesisData) -> list[Record]:
    """The weight, the centre-point forces, the 29.9°, the percentage errors and ranges."""
    rows = Rows("Section 7.1")
    s = data.setup
    rows.add("s71.weight", "weight force of the 0.0255 kg cylinder", d.weight, "N",
             f"W = {s.cylinder_mass_kg} kg × {s.gravity_m_per_s2} m/s²; every force the thesis "
             f"prints (tables 5, 7, appendix 8, the 29.9°) needs W = {d.weight:.4f} N; "
             f"0.245 N would be {0.245 / s.gravity_m_per_s2:.4f} kg")  # fmt: skip
    for tip in ("15A", "30A"):
        one = float(fo.centre_point_normal_force(d.weight, d.mu[tip], d.theta_exp[tip], fingers=1))
        alt = gate(_predicted_from_printed(d, "centre", tip), *_inputs_reproduced(d, tip)[:2])
        rows.add(f"s71.centre_normal.{tip}", f"{tip} centre-point normal force",
                 d.normal_centre[tip], "N",
                 "eq. 30 with two fingers sharing W, 2N(μ cos θ − sin θ) = W; eq. 30 as printed "
                 f"(one finger) gives {one:.3f} N", alt)  # fmt: skip
    slip = float(fo.centre_point_slip_angle(d.weight, d.mu["15A"], d.normal_centre["30A"]))
    n_p = float(printed("s71.centre_normal.30A"))
    slip_p = np.degrees(fo.centre_point_slip_angle(d.weight, float(printed("t3.mu.15A")), n_p))
    alt = gate(float(slip_p), ("t3.mu.15A", [d.mu["15A"]]),
               ("s71.centre_normal.30A", [d.normal_centre["30A"]]))  # fmt: skip
    rows.add("s71.slip_angle_15A_at_30A_force", "15A max angle at the 30A normal force",
             np.degrees(slip), DEG,
             "eq. 30 solved for θ, two fingers, μ of 15A, N = the 30A centre-point force; "
             f"the text uses the rounded N = {n_p} N: {float(slip_p):.3f}°", alt)  # fmt: skip
    for model in MODELS:
        key = _KEY[model]
        for tip in SOFT:
            s_test = float(np.mean(d.scale[(model, tip)].arcs))
            e = float(ex.percentage_error(d.arc_exp[tip], s_test))
            exp_p, test_p = printed(f"{key}.exp_arc.{tip}"), printed(f"{key}.arc.{tip}")
            e_p = float(ex.percentage_error(float(exp_p), float(test_p)))
            rows.add(f"s71.error_{model}.{tip}", f"{tip} arc-length error, {_WORD[model]} test",
                     e, "%",
                     f"100|s_exp − s_test|/s_exp, s_test = {s_test:.3f} cm by eq. 24; from the "
                     f"printed {exp_p} and {test_p} (the latter an average of the non-reproducible "
                     f"arc column): {e_p:.3f} %")  # fmt: skip
    for model in MODELS:
        arcs = d.scale[(model, "15A")].arcs
        col = _printed_arc_column(model, "15A")
        note = (
            f"eq. 24 over {SCALE_TABLES[(model, '15A')][0]}; the printed arc column spans "
            f"{col.min():.3f}–{col.max():.3f}"
        )
        quantity = f"15A {{}} arc, {_WORD[model]} test"
        rows.add(f"s71.range_{model}_min.15A", quantity.format("shortest"), arcs.min(), "cm", note)
        rows.add(f"s71.range_{model}_max.15A", quantity.format("longest"), arcs.max(), "cm", note)
    return rows


def tables6_7(d: Derived) -> list[Record]:
    """Tables 6 and 7: the scale tests at the resultant-cone and centre-point forces."""
    out: list[Record] = []
    for model in MODELS:
        key = _KEY[model]
        rows = Rows("Table 6" if model == "resultant" else "Table 7")
        for tip in SOFT:
            test = d.scale[(model, tip)]
            col = _printed_arc_column(model, tip)
            printed_force = float(printed(f"{key}.force.{tip}"))
            implied_tip = float(np.mean(test.masses)) - printed_force / d.gravity * 1e3
            arc_se = ex.standard_error(d.main[tip].arc_average)
            source = "Table 5 N (eq. 29)" if model == "resultant" else "eq. 30, two fingers"
            rows.add(f"{key}.exp_arc.{tip}", f"{tip} experimental arc length", d.arc_exp[tip],
                     "cm", "Table 4")  # fmt: skip
            rows.add(
                f"{key}.exp_arc_se.{tip}", f"{tip} ± experimental arc", arc_se, "cm", "Table 4"
            )
            rows.add(f"{key}.predicted.{tip}", f"{tip} predicted normal force",
                     test.predicted_force, "N", source)  # fmt: skip
            rows.add(f"{key}.force.{tip}", f"{tip} average test normal force", test.force, "N",
                     f"(mean scale reading − {d.fingertip_mass_g} g fingertip) × g; the printed "
                     f"value implies a fingertip mass of {implied_tip:.2f} g")  # fmt: skip
            rows.add(f"{key}.force_se.{tip}", f"{tip} ± test normal force", test.force_se, "N",
                     "SE of the scale readings × g")  # fmt: skip
            mean_note = f"mean of eq. 24; mean of the printed arc column: {col.mean():.4f}"
            se_note = f"SE of eq. 24; SE of the printed arc column: {ex.standard_error(col):.4f}"
            rows.add(f"{key}.arc.{tip}", f"{tip} average test arc length", np.mean(test.arcs),
                     "cm", mean_note)  # fmt: skip
            rows.add(f"{key}.arc_se.{tip}", f"{tip} ± test arc length",
                     ex.standard_error(test.arcs), "cm", se_note)  # fmt: skip
        out += rows
    return out


def appendix8(d: Derived) -> list[Record]:
    """Appendix 8: predicted forces in N and g, scale targets, averages of tables 16–19."""
    rows = Rows("Appendix 8")
    for model in MODELS:
        for tip in SOFT:
            test = d.scale[(model, tip)]
            k = f"{model}.{tip}"
            what = f"{tip} {_WORD[model]}:"
            n = test.predicted_force
            n_p = _predicted_from_printed(d, model, tip)
            grams = float(ex.grams_from_newtons(n, d.gravity))
            grams_p = float(ex.grams_from_newtons(float(printed(f"a8.predicted_n.{k}")), d.gravity))
            grams_alt = gate(grams_p, (f"a8.predicted_n.{k}", [n]))
            target_p = float(printed(f"a8.predicted_g.{k}")) + d.fingertip_mass_g
            col = _printed_arc_column(model, tip)
            source = "Table 5 N (eq. 29)" if model == "resultant" else "eq. 30, two fingers"
            rows.add(f"a8.predicted_n.{k}", f"{what} predicted normal force", n, "N",
                     f"{source}; with the printed μ, θ, s: {n_p:.5f} N",
                     gate(n_p, *_inputs_reproduced(d, tip)))  # fmt: skip
            rows.add(f"a8.predicted_g.{k}", f"{what} predicted force in grams", grams, "g",
                     f"N / g; from the printed {printed(f'a8.predicted_n.{k}')} N: {grams_p:.3f} g",
                     grams_alt)  # fmt: skip
            rows.add(f"a8.target_g.{k}", f"{what} target scale reading",
                     grams + d.fingertip_mass_g, "g",
                     f"predicted grams + {d.fingertip_mass_g} g fingertip",
                     gate(target_p, (f"a8.predicted_g.{k}", [grams, grams_alt])))  # fmt: skip
            rows.add(f"a8.mass.{k}", f"{what} average scale reading", np.mean(test.masses), "g")
            rows.add(f"a8.mass_se.{k}", f"{what} ± scale reading",
                     ex.standard_error(test.masses), "g", "SE = sample SD/√n")  # fmt: skip
            mean_note = f"eq. 24 from d1, d2; mean of the printed arc column: {col.mean():.5f}"
            se_note = f"SE of eq. 24; SE of the printed arc column: {ex.standard_error(col):.5f}"
            rows.add(f"a8.arc.{k}", f"{what} average arc length", np.mean(test.arcs), "cm",
                     mean_note)  # fmt: skip
            rows.add(f"a8.arc_se.{k}", f"{what} ± arc length", ex.standard_error(test.arcs),
                     "cm", se_note)  # fmt: skip
    return rows


def tables16_19(d: Derived) -> list[Record]:
    """The per-trial arc lengths of the scale tests (eq. 24)."""
    out = []
    note = (
        f"eq. 24 with R = {d.radius:g} cm from the printed d1, d2; the thesis's arc column does "
        "not follow from its d1, d2 by eq. 24 (nor is it d1 − d2)"
    )
    for (model, tip), (table, file, line) in SCALE_TABLES.items():
        arcs = d.scale[(model, tip)].arcs
        out += column_records(
            table, file, line, [("arc_length_cm", "arc length", arcs, "cm")], note
        )
    return out


def records(d: Derived, data: ThesisData) -> list[Record]:
    """Every record of this module."""
    return table5(d) + section71(d, data) + tables6_7(d) + appendix8(d) + tables16_19(d)
