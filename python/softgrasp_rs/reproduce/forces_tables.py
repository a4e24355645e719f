"""Tables 5–7 recomputed through the force kernel (:mod:`softgrasp_rs.forces`), and which
contact model predicts the measured squeeze force best, through the fitted patch-size law
(:mod:`softgrasp_rs.patch_law`).

"Tables 5–7 (kernel)": the resultant force R (eq. 28, the norm of one finger's contact force
in the kernel's least-squeeze equilibrium), the resultant-cone normal force (eq. 29) and the
centre-point normal force (eq. 30, two fingers), from the raw-data μ, θ_max and s, by
:func:`softgrasp_rs.forces.min_normal_force` and :func:`softgrasp_rs.forces.contact_forces`.

"Best model (fitted law)": the squeeze force at slip was never measured; the thesis's
argument (section 7.1) is that the scale test at a model's predicted force should reproduce
the arc length seen at slip. With the law s = k·N^p fitted to all 40 scale-test pairs of a
material (appendix 8, arc lengths by eq. 24), each model's predicted force N_m gives an arc
length s(N_m), compared with the measured slip-experiment arc (Table 4, printed 0.399 / 0.634
cm); and the measured arc gives, through the inverse law, the force the fingers most likely
applied, compared with the thesis's claim that it is the resultant-cone prediction. The note
of each row ranks the models by |s(N_m) − s_exp|.
"""

from __future__ import annotations

import math

import numpy as np

from softgrasp_rs import forces, patch_law
from softgrasp_rs.reproduce.build import Rows, printed
from softgrasp_rs.reproduce.derive import SOFT, Derived
from softgrasp_rs.reproduce.records import Record
from softgrasp_rs.thesis_data import ThesisData

KERNEL = "Tables 5–7 (kernel)"
BEST = "Best model (fitted law)"
#: the models compared; prescribed-pressure sets of cones are listed with their profile
MODELS = forces.FORCE_MODELS


def _inputs(d: Derived, tip: str) -> tuple[float, float, float]:
    return d.mu[tip], d.theta_exp[tip], d.arc_exp[tip]


def _printed_inputs(tip: str) -> tuple[float, float, float]:
    mu, theta, s = (float(printed(f"{k}.{tip}")) for k in ("t3.mu", "t4.angle", "t4.arc"))
    return mu, math.radians(theta), s


def _resultant_force(d: Derived, mu: float, theta: float, s: float) -> float:
    cf = forces.contact_forces(d.weight, mu, theta, s, d.radius, "resultant")
    if cf is None:
        return math.inf
    return float(np.linalg.norm(cf.forces[0].sum(axis=0)))


def kernel_tables(d: Derived) -> list[Record]:
    """Tables 5–7's predicted forces through the kernel."""
    rows = Rows(KERNEL)
    note = (
        f"kernel (softgrasp_rs.forces) from the raw-data mu, theta_max, s; W = {d.weight:.4f} N; "
        "from_printed: the same with the printed mu, theta, s"
    )
    for tip in SOFT:
        mu, th, s = _inputs(d, tip)
        pm, pt, ps = _printed_inputs(tip)
        rows.add(
            f"t5.resultant.{tip}",
            f"{tip} resultant force R (eq. 28)",
            _resultant_force(d, mu, th, s),
            "N",
            note,
            _resultant_force(d, pm, pt, ps),
        )
        for key, model, what in (
            (f"t5.normal.{tip}", "resultant", "resultant-cone normal force (eq. 29)"),
            (f"t7.predicted.{tip}", "centre", "centre-point normal force (eq. 30, 2 fingers)"),
        ):
            rows.add(
                key,
                f"{tip} {what}",
                forces.min_normal_force(d.weight, mu, th, s, d.radius, model),
                "N",
                note,
                float(forces.min_normal_force(d.weight, pm, pt, ps, d.radius, model)),
            )
    return rows


def best_model_table(d: Derived, data: ThesisData) -> list[Record]:
    """Each model's predicted force, turned into an arc length by the fitted law, against the
    measured slip arc; and the force the measured arc implies."""
    out: list[Record] = []
    fits = patch_law.thesis_fits(data)
    for tip in SOFT:
        mu, th, s_exp = _inputs(d, tip)
        power, hertz = fits[tip]["power"], fits[tip]["hertz"]
        law = (
            f"law s = {power.k:.4f} N^{power.p:.3f} (p 95% CI [{power.p_interval[0]:.3f}, "
            f"{power.p_interval[1]:.3f}], 40 scale-test pairs)"
        )
        pred = {
            m: float(forces.min_normal_force(d.weight, mu, th, s_exp, d.radius, m)) for m in MODELS
        }
        arcs = {m: float(patch_law.arc_length_from_force(power, n)) for m, n in pred.items()}
        ranking = sorted(MODELS, key=lambda m: abs(arcs[m] - s_exp))
        rank_text = " < ".join(f"{m} ({abs(arcs[m] - s_exp) / s_exp:.1%})" for m in ranking)
        for m in MODELS:
            out.append(
                Record(
                    BEST,
                    f"{tip} arc length at the {m}-predicted force",
                    printed(f"t4.arc.{tip}"),
                    arcs[m],
                    "cm",
                    f"N = {pred[m]:.4f} N; {law}; thesis = measured slip arc (Table 4); "
                    f"closest first: {rank_text}",
                    854 if tip == "30A" else 855,
                )
            )
        n_imp = float(patch_law.force_from_arc_length(power, s_exp))
        n_imp_h = float(patch_law.force_from_arc_length(hertz, s_exp))
        best = min(MODELS, key=lambda m: abs(pred[m] - n_imp))
        out.append(
            Record(
                BEST,
                f"{tip} squeeze force implied by the measured arc (inverse law)",
                printed(f"t5.normal.{tip}"),
                n_imp,
                "N",
                f"{law}; thesis = the resultant-cone prediction it says the fingers applied; "
                f"Hertz form (p = 1/3) gives {n_imp_h:.4f} N; closest model: {best} "
                f"({pred[best]:.4f} N, {(pred[best] - n_imp) / n_imp:+.1%})",
                893 if tip == "30A" else 894,
            )
        )
    return out


def records(d: Derived, data: ThesisData) -> list[Record]:
    """Every record of this module."""
    return kernel_tables(d) + best_model_table(d, data)
