"""Claims: the statements of the thesis that a number can test, each with a verdict.

Every claim quotes words of one line of ``thesis.txt`` (``thesis_line``, 1-based) and gets a
verdict ``"supported"``, ``"refuted"`` or ``"not testable"``, with the numbers in its
``note``; each criterion is stated in the note. Numbers come from the raw data
(:class:`~softgrasp_rs.reproduce.derive.Derived`), the kernel (force closure, equilibrium
constructions) and the fitted patch-size law (:mod:`softgrasp_rs.patch_law`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

import softgrasp_rs as sg
from softgrasp_rs import patch_law
from softgrasp_rs.reference import theta_max as tm
from softgrasp_rs.reproduce.build import printed
from softgrasp_rs.reproduce.derive import SOFT, Derived, asymmetric_arc, theta_max_symmetric
from softgrasp_rs.thesis_data import ThesisData

CLAIM_VERDICTS = ("supported", "refuted", "not testable")
CLAIMS = "Claims"


@dataclass(frozen=True)
class Claim:
    """A testable statement of the thesis: the quoted words, its line, verdict and evidence.

    ``value`` is the claim's key number (or None), in ``unit``.
    """

    table: str
    quantity: str
    quote: str
    line: int
    verdict: str
    note: str
    value: float | None = None
    unit: str = ""

    def as_dict(self) -> dict[str, object]:
        """The JSON record (same keys as a number's; ``thesis`` is the quoted words)."""
        return {
            "kind": "claim",
            "table": self.table,
            "quantity": self.quantity,
            "thesis": self.quote,
            "thesis_printed": self.quote,
            "recomputed": self.value,
            "difference": None,
            "unit": self.unit,
            "verdict": self.verdict,
            "note": self.note,
            "thesis_line": self.line,
            "from_printed_intermediates": None,
            "convention": None,
            "convention_value": None,
        }


def new_claim(
    quantity: str,
    quote: str,
    line: int,
    ok: bool | None,
    note: str,
    *,
    table: str = CLAIMS,
    value: float | None = None,
    unit: str = "",
) -> Claim:
    """A claim whose verdict is ``ok`` (True: supported, False: refuted, None: not testable)."""
    verdict = "not testable" if ok is None else ("supported" if ok else "refuted")
    return Claim(table, quantity, quote, line, verdict, note, value, unit)


def _pearson(x: np.ndarray, y: np.ndarray) -> tuple[float, float, float]:
    """(r, t, critical |t| at 5 % two-sided) of the correlation of x and y."""
    r = float(np.corrcoef(x, y)[0, 1])
    dof = x.size - 2
    t = r * math.sqrt(dof / max(1e-300, 1 - r * r))
    return r, t, float(patch_law.student_t_quantile(0.975, dof))


def push_only_equilibrium(
    mu: float, theta: float, weight: float, radius: float
) -> tuple[bool, np.ndarray | None]:
    """Section 8's asymmetric grasp: right finger at R(1, 0), left finger at R(−cos θ, sin θ)
    (θ from the left horizontal; θ > π/2 puts it right of the top). Point contacts with
    friction μ. Returns (force closure by the kernel, an explicit equilibrium with the weight
    W at the centre): (2, 2) contact forces (right, left), each pushing (normal component > 0)
    and inside its cone, or None if none exists.
    """
    p = np.array([[radius, 0.0], [-radius * math.cos(theta), radius * math.sin(theta)]])
    n = -p / radius  # inward normals
    closed = bool(sg.force_closure(sg.contact_wrenches(p, n, mu)))
    # cone edges n ± μ t as columns; wrenches (fx, fy, τ) about the centre
    cols = []
    for i in range(2):
        t = np.array([-n[i, 1], n[i, 0]])
        for sign in (1.0, -1.0):
            e = n[i] + sign * mu * t
            cols.append([e[0], e[1], p[i, 0] * e[1] - p[i, 1] * e[0]])
    e_mat = np.array(cols).T  # 3 × 4
    target = np.array([0.0, weight, 0.0])  # the fingers carry the weight
    c0 = np.linalg.lstsq(e_mat, target, rcond=None)[0]
    null = np.linalg.svd(e_mat)[2][-1]
    lo, hi = -math.inf, math.inf
    for c, k in zip(c0, null, strict=True):
        if abs(k) < 1e-15:
            if c < 0:
                return closed, None
        elif k > 0:
            lo = max(lo, -c / k)
        else:
            hi = min(hi, -c / k)
    if lo > hi or not np.allclose(e_mat @ c0, target, atol=1e-12):
        return closed, None
    t_star = lo if math.isfinite(lo) else (hi if math.isfinite(hi) else 0.0)
    coef = c0 + t_star * null  # the least-squeeze equilibrium: one edge coefficient is 0
    forces = np.array(
        [
            coef[0] * e_mat[:2, 0] + coef[1] * e_mat[:2, 1],
            coef[2] * e_mat[:2, 2] + coef[3] * e_mat[:2, 3],
        ]
    )
    return closed, forces


@dataclass(frozen=True)
class EquilibriumCheck:
    """Normal components n (N), cone margins μn − |t| (N) and the largest force/moment
    residual of two contact forces."""

    normal: list[float]
    margin: list[float]
    residual: float


def equilibrium_check(
    forces: np.ndarray, mu: float, theta: float, weight: float, radius: float
) -> EquilibriumCheck:
    """Normal components, cone margins μn − |t| and the equilibrium residual (force and
    moment about the centre, the weight W down at the centre) of :func:`push_only_equilibrium`'s
    forces."""
    p = np.array([[radius, 0.0], [-radius * math.cos(theta), radius * math.sin(theta)]])
    n = -p / radius
    normal = [float(forces[i] @ n[i]) for i in range(2)]
    tang = [float(forces[i] @ np.array([-n[i, 1], n[i, 0]])) for i in range(2)]
    margin = [mu * normal[i] - abs(tang[i]) for i in range(2)]
    total = forces.sum(axis=0) + np.array([0.0, -weight])
    moment = sum(float(p[i, 0] * forces[i, 1] - p[i, 1] * forces[i, 0]) for i in range(2))
    residual = float(max(np.max(np.abs(total)), abs(moment)))
    return EquilibriumCheck(normal, margin, residual)


def _printed_gaps() -> str:
    """Table 6's printed predicted and test forces, their gap in printed SEs."""
    out = []
    for tip in SOFT:
        pred, force, se = (
            float(printed(f"t6.{k}.{tip}")) for k in ("predicted", "force", "force_se")
        )
        out.append(
            f"{tip} |{pred:g} − {force:g}| = {abs(pred - force):.3f} N = "
            f"{abs(pred - force) / se:.1f} × ±{se:g}"
        )
    return ", ".join(out)


def _planar_theta_max(mu: float, arc: float, radius: float, steps: int = 40) -> float:
    """θ_max (rad) of the planar two-arc grasp by bisection on the kernel's force closure."""

    def closed(theta: float) -> bool:
        return bool(sg.force_closure(sg.grasp_wrenches_2d(theta, mu, arc, radius)))

    lo, hi = 0.0, 0.5 * math.pi - arc / (2 * radius) - 1e-9
    if not closed(lo):
        return math.nan
    for _ in range(steps):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if closed(mid) else (lo, mid)
    return lo


def claims(d: Derived, data: ThesisData) -> list[Claim]:
    """Every claim, in thesis order."""
    out: list[Claim] = []
    deg = math.degrees
    w, r = d.weight, d.radius
    fits = patch_law.thesis_fits(data)

    # abstract, line 14: the resultant cone predicts the squeeze force better
    lines = []
    better = []
    for tip in SOFT:
        pred = {
            m: float(sg.min_normal_force(w, d.mu[tip], d.theta_exp[tip], d.arc_exp[tip], r, m))
            for m in ("resultant", "centre")
        }
        implied = float(patch_law.force_from_arc_length(fits[tip]["power"], d.arc_exp[tip]))
        arcs = {m: float(np.mean(d.scale[(m, tip)].arcs)) for m in ("resultant", "centre")}
        err = {m: abs(arcs[m] - d.arc_exp[tip]) / d.arc_exp[tip] for m in arcs}
        better.append(
            abs(pred["resultant"] - implied) < abs(pred["centre"] - implied)
            and err["resultant"] < err["centre"]
        )
        lines.append(
            f"{tip}: force implied by the slip arc through the fitted law {implied:.4f} N; "
            f"resultant {pred['resultant']:.4f} N "
            f"({(pred['resultant'] - implied) / implied:+.1%}), "
            f"centre {pred['centre']:.4f} N ({(pred['centre'] - implied) / implied:+.1%}); "
            f"scale-test arc (eq. 24) off the slip arc by {err['resultant']:.1%} (resultant) "
            f"vs {err['centre']:.1%} (centre)"
        )
    out.append(
        new_claim(
            "resultant cone predicts the squeeze force better than the centre point",
            "predicted the normal force applied at the maximum angle before slipping "
            "more accurately",
            14,
            all(better),
            "criterion: for both soft fingertips the resultant-cone force is closer to the force "
            "the measured slip arc implies, and its scale test reproduces the slip arc better; "
            + "; ".join(lines),
        )
    )

    # line 780 (and 910): arc length directly proportional to the force
    parts, ok = [], True
    for tip in SOFT:
        f = fits[tip]["power"]
        ok &= f.contains(1.0)
        parts.append(
            f"{tip}: s = {f.k:.3f} N^{f.p:.3f}, p 95% CI [{f.p_interval[0]:.3f}, "
            f"{f.p_interval[1]:.3f}], {'contains' if f.contains(1.0) else 'excludes'} 1, "
            f"{'contains' if f.contains(1 / 3) else 'excludes'} Hertz's 1/3"
        )
    out.append(
        new_claim(
            "arc length directly proportional to the force",
            "directly proportional to the force applied",
            780,
            ok,
            "criterion: exponent p = 1 inside the 95% CI of the law s = k N^p fitted to the "
            f"{fits['30A']['power'].n} / {fits['15A']['power'].n} scale-test pairs of each "
            "material (arcs by eq. 24); " + "; ".join(parts),
            value=fits["30A"]["power"].p,
        )
    )

    # line 834: every kept trial's arc within about 1 mm of the average
    parts, ok = [], True
    for tip in SOFT:
        tr = d.main[tip]
        dev = float(np.max(np.abs(tr.arc_average - tr.arc_average.mean())))
        single = np.concatenate([tr.arc_left, tr.arc_right])
        dev1 = float(np.max(np.abs(single - single.mean())))
        ok &= dev <= 0.1
        parts.append(
            f"{tip}: largest |trial average − mean| = {dev * 10:.2f} mm over "
            f"{tr.arc_average.size} trials (single fingers: {dev1 * 10:.2f} mm)"
        )
    out.append(
        new_claim(
            "every kept trial's arc within 1 mm of the average",
            "not within approximately 1mm of the average",
            834,
            ok,
            "criterion: every trial's average arc (eq. 24, both fingers) of tables 12/14 "
            "within 0.1 cm of the population mean; " + "; ".join(parts),
        )
    )

    # line 857: per-trial averages within 1 mm of each other
    parts, ok = [], True
    for tip in SOFT:
        a = d.main[tip].arc_average
        spread = float(a.max() - a.min())
        ok &= spread <= 0.1
        parts.append(
            f"{tip}: per-trial average arcs span {spread * 10:.2f} mm "
            f"({a.min():.3f}–{a.max():.3f} cm)"
        )
    out.append(
        new_claim(
            "trial-average arcs within 1 mm of each other",
            "approximately within 1mm of each other",
            857,
            ok,
            "criterion: max − min of the 20 per-trial average arcs ≤ 0.1 cm; " + "; ".join(parts),
        )
    )

    # line 861: PLA's low angle expected from its low μ (eq. 19)
    pla = d.average_angles("PLA")
    se = float(np.std(pla, ddof=1) / math.sqrt(pla.size))
    eq19 = float(tm.theta_max_centre(d.mu["PLA"]))
    gap = abs(eq19 - d.theta_exp["PLA"])
    out.append(
        new_claim(
            "PLA's low slip angle expected from its low μ",
            "was expected for such a hard material",
            861,
            gap <= 2 * se,
            f"criterion: eq. 19 atan μ within 2 SE of the measured mean; atan {d.mu['PLA']:.5f} = "
            f"{deg(eq19):.2f}° vs measured {deg(d.theta_exp['PLA']):.2f}° ± {deg(se):.2f}° "
            f"({gap / se:.1f} SE)",
            value=deg(eq19),
            unit="°",
        )
    )

    # line 906: centre-point forces smaller than resultant-cone forces
    pairs = [(tip, d.normal_centre[tip], d.normal_resultant[tip]) for tip in SOFT]
    out.append(
        new_claim(
            "centre-point forces below the resultant-cone forces",
            "These normal forces are smaller than",
            906,
            all(c < res for _, c, res in pairs),
            "; ".join(f"{t}: centre {c:.4f} N < resultant {res:.4f} N" for t, c, res in pairs),
        )
    )

    # line 908: 15A lower normal force yet larger resultant force
    ok = (
        d.normal_resultant["15A"] < d.normal_resultant["30A"]
        and d.normal_centre["15A"] < d.normal_centre["30A"]
        and d.resultant["15A"] > d.resultant["30A"]
    )
    out.append(
        new_claim(
            "15A needs less normal force than 30A though its resultant force is larger",
            "exerting a lower normal force than the 30A",
            908,
            ok,
            f"N resultant 15A {d.normal_resultant['15A']:.4f} vs 30A "
            f"{d.normal_resultant['30A']:.4f} N; "
            f"N centre 15A {d.normal_centre['15A']:.4f} vs 30A {d.normal_centre['30A']:.4f} N; "
            f"R 15A {d.resultant['15A']:.4f} vs 30A {d.resultant['30A']:.4f} N",
        )
    )

    # line 941: resultant prediction similar to the test force; 943: within the SE range
    parts, similar, within = [], True, True
    for tip in SOFT:
        t = d.scale[("resultant", tip)]
        gap = t.predicted_force - t.force
        similar &= abs(gap) / t.force <= 0.05
        within &= abs(gap) <= t.force_se
        parts.append(
            f"{tip}: predicted {t.predicted_force:.4f} N, test {t.force:.4f} ± "
            f"{t.force_se:.4f} N (SE), gap {gap:+.4f} N = {abs(gap) / t.force_se:.1f} SE "
            f"= {gap / t.force:+.1%}"
        )
    out.append(
        new_claim(
            "resultant-cone force similar to the scale-test force",
            "is similar to the normal force from the actual experiment",
            941,
            similar,
            "criterion: within 5 % of the test's mean force; " + "; ".join(parts),
        )
    )
    out.append(
        new_claim(
            "predicted forces within the SE range of the test forces",
            "within the range the average normal forces during the test using the standard error",
            943,
            within,
            "criterion: |predicted − test mean| ≤ 1 SE of the test (stated fingertip mass "
            f"{d.fingertip_mass_g} g); " + "; ".join(parts) + "; with Table 6's printed "
            "numbers: " + _printed_gaps(),
        )
    )

    # lines 945 and 959: the test arcs against the slip arcs (eq. 24), in standard errors
    z: dict[tuple[str, str], float] = {}
    parts = []
    for model in ("resultant", "centre"):
        for tip in SOFT:
            test_arcs = d.scale[(model, tip)].arcs
            se_test = float(np.std(test_arcs, ddof=1) / math.sqrt(test_arcs.size))
            exp = d.main[tip].arc_average
            se_exp = float(np.std(exp, ddof=1) / math.sqrt(exp.size))
            gap = float(np.mean(test_arcs)) - d.arc_exp[tip]
            z[(model, tip)] = gap / math.hypot(se_test, se_exp)
            parts.append(
                f"{tip} {model} test: {float(np.mean(test_arcs)):.4f} − {d.arc_exp[tip]:.4f} = "
                f"{gap:+.4f} cm ({abs(gap) / d.arc_exp[tip]:.1%}, {z[(model, tip)]:+.1f} "
                "combined SE)"
            )
    evidence = "; ".join(parts)
    out.append(
        new_claim(
            "resultant-cone test arcs agree with the slip arcs",
            "the arc lengths from the test are agreeable with the arc lengths measured",
            945,
            all(abs(z[("resultant", t)]) < 2 for t in SOFT),
            "criterion: the resultant-cone scale-test mean arc (eq. 24) within 2 combined SE of "
            "the slip-experiment mean arc; " + evidence,
        )
    )
    out.append(
        new_claim(
            "centre-point test errors significantly larger than the resultant-cone ones",
            "significantly larger than the errors using the resultant cone theory",
            959,
            all(
                abs(z[("centre", t)]) > 2 and abs(z[("centre", t)]) > abs(z[("resultant", t)])
                for t in SOFT
            ),
            "criterion: each centre-point test arc more than 2 combined SE from the slip arc "
            "and farther than the resultant-cone one; " + evidence,
        )
    )

    # line 1053: the resultant cone widens the force-closure range (the 3-D kernel test is in
    # the 3-D vs 2-D group; here the planar set of cones of the kernel against eq. 19)
    parts, ok = [], True
    for tip in SOFT:
        s = d.arc_exp[tip]
        wider = _planar_theta_max(d.mu[tip], s, r)
        centre = float(tm.theta_max_centre(d.mu[tip]))
        ok &= wider > centre
        parts.append(
            f"{tip}: kernel set-of-cones θ_max {deg(wider):.3f}° (bisection on "
            f"force_closure(grasp_wrenches_2d)) vs centre point {deg(centre):.3f}° "
            f"(+{deg(wider - centre):.3f}°)"
        )
    out.append(
        new_claim(
            "the contact arc widens the force-closure range",
            "increases the range of positions where the grasp is in force closure",
            1053,
            ok,
            "criterion: the kernel's set-of-cones θ_max above the centre-point θ_max (eq. 19); "
            + "; ".join(parts),
        )
    )

    # line 963: little difference between the centre-point and resultant predictions
    parts, little = [], True
    for tip in SOFT:
        diff = d.normal_resultant[tip] - d.normal_centre[tip]
        se = d.scale[("resultant", tip)].force_se
        little &= diff <= 2 * se
        parts.append(
            f"{tip}: {d.normal_resultant[tip]:.4f} − {d.normal_centre[tip]:.4f} = "
            f"{diff:.4f} N ({diff / d.normal_resultant[tip]:.0%} of the resultant "
            f"prediction, {diff / se:.0f} SE of the scale test)"
        )
    out.append(
        new_claim(
            "little difference between the two models' forces",
            "little difference in the prediction",
            963,
            little,
            "criterion: the difference within 2 SE of the scale-test force (what the test can "
            "resolve); " + "; ".join(parts),
        )
    )

    # line 965: arc fluctuations correspond to the scale fluctuations
    parts, ok = [], True
    for model in ("resultant", "centre"):
        for tip in SOFT:
            t = d.scale[(model, tip)]
            rr, tt, crit = _pearson(t.arcs, t.masses)
            sig = rr > 0 and abs(tt) > crit
            if tip == "15A":
                ok &= sig
            parts.append(
                f"{tip} {model} test: r = {rr:+.2f} (t = {tt:+.2f}, |t| > {crit:.2f} "
                f"needed){'' if sig else ', not significant'}"
            )
    out.append(
        new_claim(
            "arc fluctuations follow the scale-reading fluctuations",
            "did correspond with the fluctuations in the normal force",
            965,
            ok,
            "criterion: a significant positive Pearson correlation (5 %, two-sided) between the "
            "per-trial arc (eq. 24) and scale reading in both 15A tests (the sentence's example); "
            + "; ".join(parts),
        )
    )

    # line 1051: lowest arc-point θ_max larger than the measured slip angles
    limits = [(tip, theta_max_symmetric(d, tip, "bottom"), d.theta_exp[tip]) for tip in SOFT]
    out.append(
        new_claim(
            "Nguyen's lowest-point limit above the measured slip angles",
            "is larger than the maximum experimental angle",
            1051,
            all(b > e for _, b, e in limits),
            "; ".join(f"{t}: eq. 22 {deg(b):.2f}° > measured {deg(e):.2f}°" for t, b, e in limits),
        )
    )
    out.append(
        new_claim(
            "measured slip angles correspond to the resultant cone with Coulomb's law",
            "corresponded to the resultant cone's use with Coulomb's law",
            1051,
            None,
            "eq. 28–29 take the measured slip angle as an input, so the angles agree with the "
            "resultant cone by construction; the squeeze force at slip was not measured, so only "
            "the force comparison (the claim of line 14) tests the model",
        )
    )

    # line 1106: both models predict > 90° for the soft fingertips
    preds = []
    for tip in SOFT:
        s = asymmetric_arc(d, tip)
        preds.append((tip, "centre", float(tm.theta_max_asymmetric_centre(d.mu[tip]))))
        preds.append((tip, "bottom", float(tm.theta_max_asymmetric_bottom(d.mu[tip], s, r))))
    out.append(
        new_claim(
            "both models predict over 90° for the soft fingertips",
            "predict that the left finger will be over 90 degrees above the horizontal",
            1106,
            all(v > math.pi / 2 for *_, v in preds),
            "Table 9 recomputed: " + "; ".join(f"{t} {m} {deg(v):.1f}°" for t, m, v in preds),
        )
    )

    # line 1106: no push-only equilibrium beyond 90°
    mu = d.mu["15A"]
    limit = float(tm.theta_max_asymmetric_centre(mu))
    theta = 0.5 * (math.pi / 2 + limit)
    closed, forces = push_only_equilibrium(mu, theta, w, r)
    if forces is not None:
        check = equilibrium_check(forces, mu, theta, w, r)
        evidence = (
            f"15A (μ = {mu:.4f}), left finger at θ = {deg(theta):.1f}° (> 90°, < 2 atan μ = "
            f"{deg(limit):.1f}°): kernel force closure {closed}; an explicit equilibrium with "
            f"W = {w:.4f} N: right finger force ({forces[0][0]:+.4f}, {forces[0][1]:+.4f}) N, "
            f"left ({forces[1][0]:+.4f}, {forces[1][1]:+.4f}) N; normal components "
            f"{check.normal[0]:.4f} and {check.normal[1]:.4f} N (both pushing); "
            f"μn − |t| = {check.margin[0]:.2e}, {check.margin[1]:.2e} N (inside or on "
            f"the cones, to rounding); force and moment residual {check.residual:.1e}"
        )
    else:
        evidence = f"no push-only equilibrium at θ = {deg(theta):.1f}° (force closure {closed})"
    out.append(
        new_claim(
            "no push-only equilibrium beyond 90°",
            "cannot be applying a positive normal force while grasping the object in equilibrium",
            1106,
            forces is None,
            "criterion: no equilibrium with pushing fingers inside their friction cones exists; "
            "construction (point contacts, section 8's grasp, the cylinder's weight at its "
            "centre): " + evidence,
            value=deg(theta),
            unit="°",
        )
    )
    return sorted(out, key=lambda c: c.line)  # thesis order
