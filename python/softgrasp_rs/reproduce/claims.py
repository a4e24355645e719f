"""Claims: the statements of the thesis that a number can test, each with a verdict.

Every claim quotes words of one line of ``thesis.txt`` (``thesis_line``, 1-based) and gets a
verdict under the standard :data:`VERDICT_STANDARD` (applied by :func:`agreement`,
:func:`effect` and the explicit constructions below): ``"supported"``, ``"refuted"``, ``"not
supported"`` or ``"not testable"``. Each record states its ``test`` (the criterion), a short
``note`` (≤ :data:`NOTE_LIMIT` characters, the key numbers), the long ``evidence``, a one-line
``caveat`` when the verdict is vacuous or holds only under an assumption, the
``contact_model`` it holds under, and the ``simulation`` evidence where the committed Drake
study bears on it. Numbers come from the raw data
(:class:`~softgrasp_rs.reproduce.derive.Derived`), the kernel (force closure, least squeeze
forces, equilibrium constructions), the fitted patch-size law (:mod:`softgrasp_rs.patch_law`)
and the shipped simulation results (:mod:`.simulation`, read, never run).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

import softgrasp_rs as sg
from softgrasp_rs import patch_law
from softgrasp_rs.errors import ArgumentError
from softgrasp_rs.reference import theta_max as tm
from softgrasp_rs.reproduce.build import printed
from softgrasp_rs.reproduce.derive import SOFT, Derived, asymmetric_arc, theta_max_symmetric
from softgrasp_rs.reproduce.records import record_dict
from softgrasp_rs.reproduce.simulation import NO_SIMULATION, Simulation, load_simulation
from softgrasp_rs.thesis_data import ThesisData

CLAIM_VERDICTS = ("supported", "refuted", "not supported", "not testable")
CLAIMS = "Claims"
#: the package's own results (not claims of the thesis), reported apart
KERNEL_ADDS = "What the kernel adds"
#: the longest ``note`` of a claim (the long evidence goes to ``evidence``)
NOTE_LIMIT = 300
#: the verdict standard, as the report and the docs state it
VERDICT_STANDARD = (
    ("supported", "the numbers agree with the claim within the stated test"),
    (
        "refuted",
        "the numbers exclude the claim at the stated level (e.g. outside 2 SE, a 95 % "
        "interval excluding it), or an explicit construction contradicts it",
    ),
    (
        "not supported",
        "the stated test cannot tell (e.g. an effect that does not reach significance): the "
        "claim is neither shown nor excluded",
    ),
    (
        "not testable",
        "no number in or derivable from the thesis bears on it (the record says why)",
    ),
)
__all__ = ["NO_SIMULATION"]  # re-exported: claims without a shipped simulation say so


@dataclass(frozen=True)
class Claim:
    """A testable statement of the thesis: the quoted words, its line, verdict and evidence.

    ``value`` is the claim's key number (or None), in ``unit``; ``test`` the criterion behind
    the verdict; ``note`` the key numbers (≤ :data:`NOTE_LIMIT` characters); ``evidence`` the
    full computation; ``caveat`` one line when the verdict is vacuous or conditional;
    ``contact_model`` the contact model the verdict holds under ("" when none is involved);
    ``simulation`` the committed Drake study's evidence with its provenance ("" when it does
    not bear on the claim; :func:`new_claim` also appends it to ``evidence``).
    """

    table: str
    quantity: str
    quote: str
    line: int
    verdict: str
    note: str
    value: float | None = None
    unit: str = ""
    test: str = ""
    evidence: str = ""
    caveat: str = ""
    contact_model: str = ""
    simulation: str = ""

    def details(self) -> list[tuple[str, str]]:
        """The lines shown under the claim (the CLI's ``--all`` and ``findings.md``):
        ``(label, text)`` for its test, note, caveat, contact model and simulation evidence,
        those it has; the note's label is ""."""
        rows = [
            ("test", self.test),
            ("", self.note),
            ("caveat", self.caveat),
            ("contact model", self.contact_model),
            ("simulation", self.simulation),
        ]
        return [(label, text) for label, text in rows if text or not label]

    def as_dict(self) -> dict[str, object]:
        """The JSON record (same keys as a number's; ``thesis`` is the quoted words)."""
        return record_dict(
            kind="claim",
            table=self.table,
            quantity=self.quantity,
            thesis=self.quote,
            thesis_printed=self.quote,
            recomputed=self.value,
            unit=self.unit,
            verdict=self.verdict,
            note=self.note,
            thesis_line=self.line,
            test=self.test,
            evidence=self.evidence,
            caveat=self.caveat,
            contact_model=self.contact_model,
            simulation=self.simulation or None,
        )


def tiny(x: float, bound: float) -> str:
    """``x`` as text, or "< bound" when it is below it (rounding noise, which would make the
    committed report depend on the last bits of the arithmetic)."""
    return f"< {bound:.0e}" if abs(x) < bound else f"{x:.1e}"


def agreement(ok: bool) -> str:
    """The verdict of an agreement test: supported if the numbers agree within it, else
    refuted (the test's bar excludes the claim)."""
    return "supported" if ok else "refuted"


def effect(statistic: float, critical: float, sign: float = 1.0) -> str:
    """The verdict of a claimed effect of sign ``sign``: supported when ``statistic`` is
    significant in that direction (|statistic| > ``critical``), refuted when significant the
    other way, not supported when it does not reach significance."""
    if abs(statistic) <= critical:
        return "not supported"
    return "supported" if statistic * sign > 0 else "refuted"


def combined(verdicts: list[str]) -> str:
    """One verdict from several (e.g. one per fingertip): refuted if any is, supported if all
    are, otherwise not supported."""
    if "refuted" in verdicts:
        return "refuted"
    return "supported" if set(verdicts) == {"supported"} else "not supported"


def new_claim(
    quantity: str,
    quote: str,
    line: int,
    verdict: bool | str | None,
    note: str,
    *,
    table: str = CLAIMS,
    value: float | None = None,
    unit: str = "",
    test: str = "",
    evidence: str = "",
    caveat: str = "",
    contact_model: str = "",
    simulation: str = "",
) -> Claim:
    """A claim. ``verdict``: one of :data:`CLAIM_VERDICTS`, or a bool (an agreement test:
    True supported, False refuted) or None (not testable). ``simulation`` (the Drake study's
    evidence) is also appended to ``evidence``."""
    if verdict is None:
        verdict = "not testable"
    elif isinstance(verdict, bool):
        verdict = agreement(verdict)
    if verdict not in CLAIM_VERDICTS:
        raise ArgumentError(f"claim verdict {verdict!r}; expected one of {CLAIM_VERDICTS}")
    if len(note) > NOTE_LIMIT:
        raise ArgumentError(f"claim note of line {line} has {len(note)} > {NOTE_LIMIT} characters")
    if simulation:
        evidence = f"{evidence}; simulation: {simulation}" if evidence else simulation
    return Claim(
        table,
        quantity,
        quote,
        line,
        verdict,
        note,
        value,
        unit,
        test,
        evidence,
        caveat,
        contact_model,
        simulation,
    )


def _claims_at(
    quotes: Sequence[tuple[int, str]],
    quantity: str,
    verdict: bool | str | None,
    note: str,
    **fields: Any,
) -> list[Claim]:
    """The one claim the thesis makes at several places: a :func:`new_claim` for each
    ``(line, quote)``, the same verdict and evidence."""
    return [new_claim(quantity, quote, line, verdict, note, **fields) for line, quote in quotes]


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


def _printed_gaps(short: bool = False) -> str:
    """Table 6's printed predicted and test forces, their gap in printed SEs."""
    out = []
    for tip in SOFT:
        pred, force, se = (
            float(printed(f"t6.{k}.{tip}")) for k in ("predicted", "force", "force_se")
        )
        gap = abs(pred - force)
        out.append(
            f"{tip} {gap / se:.1f} SE"
            if short
            else f"{tip} |{pred:g} − {force:g}| = {gap:.3f} N = {gap / se:.1f} × ±{se:g}"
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


#: bootstrap resamples of the patch-size law (line 1051's calibration inversion); the seed
#: is fixed so the report is reproducible
BOOTSTRAP = 2000
SEED = 20


def implied_force_interval(
    force: np.ndarray, arc: np.ndarray, arc_length: float, level: float = 0.95
) -> tuple[float, float, float]:
    """(implied force, low, high), newtons: the squeeze force at which the law s = k N^p
    fitted to the pairs (``force``, ``arc``) gives ``arc_length``, and its ``level`` percentile
    bootstrap interval (:data:`BOOTSTRAP` resamples of the pairs, seed :data:`SEED`). The fit
    is the least squares of ln s on ln N, as :func:`softgrasp_rs.patch_law.fit_power_law`."""
    x, y = np.log(np.asarray(force, float)), np.log(np.asarray(arc, float))
    n = x.size
    idx = np.random.default_rng(SEED).integers(0, n, size=(BOOTSTRAP, n))
    xs, ys = x[idx], y[idx]
    xm, ym = xs.mean(axis=1, keepdims=True), ys.mean(axis=1, keepdims=True)
    with np.errstate(all="ignore"):
        p = np.sum((xs - xm) * (ys - ym), axis=1) / np.sum((xs - xm) ** 2, axis=1)
        lnk = ym[:, 0] - p * xm[:, 0]
        implied = np.exp((math.log(arc_length) - lnk) / p)
    implied = implied[np.isfinite(implied) & (p > 0)]
    fit = patch_law.fit_power_law(force, arc)
    point = float(patch_law.force_from_arc_length(fit, arc_length))
    lo, hi = np.percentile(implied, [50 * (1 - level), 50 * (1 + level)])
    return point, float(lo), float(hi)


def theta_max_fixed_pressure(
    mu: float, arc_length: float, radius: float, shape: str = "uniform", points: int = 9
) -> float:
    """θ_max (rad) of the symmetric planar two-finger grasp when each contact's pressure
    *shape* over its arc is fixed (uniform or Hertz, e.g. set by the fingertip's elasticity)
    and only its scale is free: each point's friction within μ times its own pressure. The
    contact's wrench set is then the cone over a zonotope, generated by its 2^points sign
    vertices; θ_max by bisection on the kernel's :func:`softgrasp_rs.force_closure`. Fingers
    at polar angles θ (right) and π − θ (left) of the cylinder of ``radius``."""
    psi = np.linspace(-1.0, 1.0, points) * arc_length / (2 * radius)
    w = np.ones(points) if shape == "uniform" else np.sqrt(np.clip(1 - (psi / psi[-1]) ** 2, 0, 1))
    w = w / w.sum()
    signs = np.array(np.meshgrid(*[[-1.0, 1.0]] * points, indexing="ij")).reshape(points, -1).T

    def wrenches(centre: float) -> np.ndarray:
        a = centre + psi
        pos = radius * np.stack([np.cos(a), np.sin(a)], axis=1)
        n = -pos / radius
        tau = np.stack([-n[:, 1], n[:, 0]], axis=1)
        f = w[:, None] * n  # (points, 2)
        t = (mu * w)[:, None] * tau
        total = f.sum(axis=0)[None, :] + signs @ t  # (2^points, 2)
        # torque about the centre: normals pass through it, friction has lever arm R
        torque = signs @ (mu * w * radius * (pos[:, 0] * tau[:, 1] - pos[:, 1] * tau[:, 0]))
        torque = torque / radius  # normalised by the radius, as the kernel's wrenches
        return np.column_stack([total, torque])

    def closed(theta: float) -> bool:
        return bool(sg.force_closure(np.vstack([wrenches(theta), wrenches(math.pi - theta)])))

    lo, hi = 0.0, 0.5 * math.pi - arc_length / (2 * radius) - 1e-9
    if not closed(lo):
        return math.nan
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if closed(mid) else (lo, mid)
    return lo


def _z_arcs(test_arcs: np.ndarray, exp: np.ndarray, s_exp: float) -> float:
    """(mean test arc − slip arc) / combined SE of the two means."""
    se_t = float(np.std(test_arcs, ddof=1) / math.sqrt(test_arcs.size))
    se_e = float(np.std(exp, ddof=1) / math.sqrt(exp.size))
    return (float(np.mean(test_arcs)) - s_exp) / math.hypot(se_t, se_e)


def claims(d: Derived, data: ThesisData) -> list[Claim]:
    """Every claim, in thesis order (then the kernel's own results)."""
    from softgrasp_rs.reproduce import conventions  # the printed arc columns

    out: list[Claim] = []
    deg = math.degrees
    w, r = d.weight, d.radius
    fits = patch_law.thesis_fits(data)

    # abstract, line 14: the resultant cone predicts the squeeze force better
    lines, short, better = [], [], []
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
        rel = {m: (pred[m] - implied) / implied for m in pred}
        short.append(
            f"{tip}: implied {implied:.4f} N, resultant {rel['resultant']:+.1%}, centre "
            f"{rel['centre']:+.1%}; test-arc error {err['resultant']:.1%} vs {err['centre']:.1%}"
        )
        lines.append(
            f"{tip}: force implied by the slip arc through the fitted law {implied:.4f} N; "
            f"resultant {pred['resultant']:.4f} N ({rel['resultant']:+.1%}), "
            f"centre {pred['centre']:.4f} N ({rel['centre']:+.1%}); "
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
            "; ".join(short),
            test="for both soft fingertips the resultant-cone force is nearer the force the "
            "slip arc implies (fitted law), and its scale test reproduces the slip arc better",
            evidence="; ".join(lines),
            caveat="relative only: nearer than the centre point, not equal (see lines 945 and "
            "1051 for the absolute agreement)",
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
            "; ".join(
                f"{t}: p = {fits[t]['power'].p:.3f}, 95% CI [{fits[t]['power'].p_interval[0]:.3f}"
                f", {fits[t]['power'].p_interval[1]:.3f}]"
                for t in SOFT
            )
            + " — 1 excluded, Hertz's 1/3 inside",
            test="exponent p = 1 inside the 95% CI of the law s = k N^p fitted to the "
            f"{fits['30A']['power'].n} / {fits['15A']['power'].n} scale-test pairs of each "
            "material (arcs by eq. 24)",
            evidence="; ".join(parts),
            value=fits["30A"]["power"].p,
        )
    )

    # line 834: every kept trial's arc within about 1 mm of the average
    parts, short, ok = [], [], True
    for tip in SOFT:
        tr = d.main[tip]
        dev = float(np.max(np.abs(tr.arc_average - tr.arc_average.mean())))
        single = np.concatenate([tr.arc_left, tr.arc_right])
        dev1 = float(np.max(np.abs(single - single.mean())))
        ok &= dev <= 0.1
        short.append(f"{tip}: {dev * 10:.2f} mm")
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
            "largest |trial average − mean|: " + ", ".join(short),
            test="every trial's average arc (eq. 24, both fingers) of tables 12/14 within "
            "0.1 cm of the population mean",
            evidence="; ".join(parts),
        )
    )

    # line 857: per-trial averages within 1 mm of each other
    parts, short, ok = [], [], True
    for tip in SOFT:
        a = d.main[tip].arc_average
        spread = float(a.max() - a.min())
        ok &= spread <= 0.1
        short.append(f"{tip}: {spread * 10:.2f} mm")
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
            "span of the 20 per-trial average arcs: " + ", ".join(short),
            test="max − min of the 20 per-trial average arcs ≤ 0.1 cm",
            evidence="; ".join(parts),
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
            f"atan {d.mu['PLA']:.5f} = {deg(eq19):.2f}° vs measured {deg(d.theta_exp['PLA']):.2f}"
            f"° ± {deg(se):.2f}° ({gap / se:.1f} SE)",
            test="eq. 19 atan μ within 2 SE of the measured mean angle",
            value=deg(eq19),
            unit="°",
            contact_model="point contact (eq. 19)",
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
            test="eq. 30 (two fingers) below eq. 29 for both soft fingertips (arithmetic of "
            "the thesis's own formulas)",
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
            test="both models' N lower and eq. 28's R higher for 15A than for 30A",
        )
    )

    # line 941: resultant prediction similar to the test force; 943: within the SE range
    parts, short, similar, within = [], [], True, True
    for tip in SOFT:
        t = d.scale[("resultant", tip)]
        gap = t.predicted_force - t.force
        similar &= abs(gap) / t.force <= 0.05
        within &= abs(gap) <= t.force_se
        short.append(f"{tip}: gap {gap / t.force:+.1%} = {abs(gap) / t.force_se:.1f} SE")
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
            "; ".join(short),
            test="the predicted force within 5 % of the scale test's mean force",
            evidence="; ".join(parts),
            caveat="vacuous: the scale was set to the predicted force (line 925), so this "
            "measures how well the target was hit, not the model",
        )
    )
    out.append(
        new_claim(
            "predicted forces within the SE range of the test forces",
            "within the range the average normal forces during the test using the standard error",
            943,
            within,
            "; ".join(short) + "; Table 6 printed: " + _printed_gaps(short=True),
            test="|predicted − test mean| ≤ 1 SE of the test (stated fingertip mass "
            f"{d.fingertip_mass_g} g)",
            evidence="; ".join(parts) + "; with Table 6's printed numbers: " + _printed_gaps(),
        )
    )

    # lines 945 and 959: the test arcs against the slip arcs (eq. 24), in standard errors
    z: dict[tuple[str, str], float] = {}
    zp: dict[tuple[str, str], float] = {}
    parts = []
    for model in ("resultant", "centre"):
        for tip in SOFT:
            test_arcs = d.scale[(model, tip)].arcs
            exp = d.main[tip].arc_average
            gap = float(np.mean(test_arcs)) - d.arc_exp[tip]
            z[(model, tip)] = _z_arcs(test_arcs, exp, d.arc_exp[tip])
            pa = conventions._printed_arcs(model, tip)
            zp[(model, tip)] = _z_arcs(pa, exp, d.arc_exp[tip]) if pa.size > 1 else math.nan
            parts.append(
                f"{tip} {model} test: {float(np.mean(test_arcs)):.4f} − {d.arc_exp[tip]:.4f} = "
                f"{gap:+.4f} cm ({abs(gap) / d.arc_exp[tip]:.1%}, {z[(model, tip)]:+.1f} "
                f"combined SE; printed arc column {zp[(model, tip)]:+.1f} SE)"
            )
    evidence = "; ".join(parts)
    out.append(
        new_claim(
            "resultant-cone test arcs agree with the slip arcs",
            "the arc lengths from the test are agreeable with the arc lengths measured",
            945,
            all(abs(z[("resultant", t)]) < 2 for t in SOFT),
            "eq. 24 arcs: "
            + ", ".join(f"{t} {z[('resultant', t)]:+.1f} SE" for t in SOFT)
            + "; printed arcs: "
            + ", ".join(f"{t} {zp[('resultant', t)]:+.1f} SE" for t in SOFT),
            test="the resultant-cone scale test's mean arc (eq. 24) within 2 combined SE of the "
            "slip experiment's mean arc",
            evidence=evidence,
            caveat=(
                "with the thesis's printed arc column (tables 16–19) it fails the same bar: "
                + ", ".join(f"{t} {zp[('resultant', t)]:+.1f} SE" for t in SOFT)
            )
            if any(abs(zp[("resultant", t)]) >= 2 for t in SOFT)
            else "",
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
            "centre-point test arcs off the slip arcs by "
            + ", ".join(f"{t} {z[('centre', t)]:+.1f} SE" for t in SOFT)
            + " (resultant: "
            + ", ".join(f"{z[('resultant', t)]:+.1f}" for t in SOFT)
            + ")",
            test="each centre-point test arc more than 2 combined SE from the slip arc and "
            "farther than the resultant-cone one",
            evidence=evidence,
        )
    )

    # line 963: little difference between the centre-point and resultant predictions
    parts, short, little = [], [], True
    for tip in SOFT:
        diff = d.normal_resultant[tip] - d.normal_centre[tip]
        se = d.scale[("resultant", tip)].force_se
        little &= diff <= 2 * se
        short.append(f"{tip}: {diff:.4f} N = {diff / se:.0f} SE")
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
            "eq. 29 − eq. 30: " + "; ".join(short) + " of the scale test",
            test="the difference within 2 SE of the scale-test force (what the test resolves)",
            evidence="; ".join(parts),
        )
    )

    # lines 963 and 1122: a heavier object gives a bigger difference between the models
    heavier = _heavier(d)
    out += _claims_at(
        (
            (963, "in heavier weight scenarios would mean a more significant difference"),
            (1122, "This would result in there being a larger difference in the predicted normal"),
        ),
        "a heavier object separates the two models' forces more",
        "not supported",
        heavier[0],
        test="the two models' forces at the measured angle for W and 10 W: does their "
        "relative difference (what the arc calibration compares) grow with W?",
        evidence=heavier[1],
        caveat="the absolute gap grows ∝ W; whether that helps depends on how the force "
        "measurement's error grows with force, which the thesis does not give",
        contact_model="eq. 28–30 (the thesis's models)",
    )

    # line 965: arc fluctuations correspond to the scale fluctuations
    parts, stats = [], []
    for model in ("resultant", "centre"):
        for tip in SOFT:
            t = d.scale[(model, tip)]
            rr, tt, crit = _pearson(t.arcs, t.masses)
            stats.append((tip, model, rr, tt, crit))
            sig = abs(tt) > crit
            parts.append(
                f"{tip} {model} test: r = {rr:+.2f} (t = {tt:+.2f}, |t| > {crit:.2f} "
                f"needed){'' if sig else ', not significant'}"
            )
    verdicts = [effect(tt, crit) for tip, _, _, tt, crit in stats if tip == "15A"]
    verdict = combined(verdicts)
    out.append(
        new_claim(
            "arc fluctuations follow the scale-reading fluctuations",
            "did correspond with the fluctuations in the normal force",
            965,
            verdict,
            "r = "
            + ", ".join(f"{rr:+.2f} ({tip} {m[:4]})" for tip, m, rr, _, _ in stats)
            + f" at n = {d.scale[('resultant', '15A')].arcs.size}; "
            + f"{sum(abs(tt) > crit for *_, tt, crit in stats)} of {len(stats)} significant",
            test="a significant positive Pearson correlation (5 %, two-sided) between the "
            "per-trial arc (eq. 24) and scale reading in both 15A tests (the sentence's example)"
            "; not significant either way = not supported",
            evidence="; ".join(parts),
        )
    )
    # lines 971 and 973: the set of cones needs *more* squeeze than the centre cone
    tension, tension_long = [], []
    for tip in SOFT:
        mu, th, s = d.mu[tip], d.theta_exp[tip], d.arc_exp[tip]
        sq = {
            m: float(sg.min_normal_force(w, mu, th, s, r, m))
            for m in ("centre", "set_of_cones", "set_of_cones_hertz", "set_of_cones_free")
        }
        tension.append(
            f"{tip}: per-point cones {sq['set_of_cones']:.4f} (uniform) / "
            f"{sq['set_of_cones_free']:.4f} N (free) vs centre {sq['centre']:.4f} N"
        )
        tension_long.append(
            f"{tip} at the measured {deg(th):.2f}°: least squeeze of per-point cones over the arc "
            f"(kernel min_normal_force) uniform pressure {sq['set_of_cones']:.6f} N, Hertz "
            f"{sq['set_of_cones_hertz']:.6f} N, free pressure {sq['set_of_cones_free']:.6f} N; "
            f"centre cone (eq. 30) {sq['centre']:.6f} N; eq. 29 {d.normal_resultant[tip]:.6f} N "
            "(reached only with all the pressure at the arc's limiting edge)"
        )
    more = all(
        float(sg.min_normal_force(w, d.mu[t], d.theta_exp[t], d.arc_exp[t], r, m))
        > float(sg.min_normal_force(w, d.mu[t], d.theta_exp[t], d.arc_exp[t], r, "centre"))
        * (1 + 1e-9)
        for t in SOFT
        for m in ("set_of_cones", "set_of_cones_hertz", "set_of_cones_free")
    )
    simulated = load_simulation()
    sim_force = _simulated_holding(simulated)
    out += _claims_at(
        (
            (971, "a slightly higher net normal force has to be applied"),
            (973, "a higher net normal force would have to be applied for a soft finger contact"),
        ),
        "the set of cones needs more squeeze than the centre cone",
        "supported" if more else "refuted",
        "; ".join(tension),
        test="per-point Coulomb cones over the arc, symmetric (uniform, Hertz) or free "
        "pressure: is their least squeeze above the centre cone's (eq. 30)?",
        evidence="; ".join(tension_long),
        caveat="more only if all the pressure sits at the limiting edge (= eq. 29); yet "
        "the measured angles sit nearer eq. 28–29 (line 1051); "
        + (
            "simulated elastic fingertips need the centre cone's force, not more"
            if sim_force
            else NO_SIMULATION
        ),
        contact_model="per-point cones, rigid pressure shape (symmetric) or free",
        simulation=sim_force,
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
            test="eq. 22 above the measured mean slip angle for both soft fingertips",
            contact_model="per-point cones with free pressures (eq. 22)",
        )
    )

    # line 1051: the measured angles correspond to the resultant cone (calibration inverted)
    pairs_law = patch_law.thesis_scale_pairs(data)
    rows, rows_long, verdicts = [], [], []
    for tip in SOFT:
        mu, s = d.mu[tip], d.arc_exp[tip]
        n0, n_lo, n_hi = implied_force_interval(*pairs_law[tip], s)
        ang = {}
        for m in ("resultant", "centre"):
            ang[m] = [
                float(sg.slip_angle(w, mu, n, s, r, m, on_fail="nan")) for n in (n0, n_lo, n_hi)
            ]
        meas = d.average_angles(tip)
        se_m = float(np.std(meas, ddof=1) / math.sqrt(meas.size))
        lo_m, hi_m = d.theta_exp[tip] - 2 * se_m, d.theta_exp[tip] + 2 * se_m
        inside = {m: ang[m][1] <= hi_m and ang[m][2] >= lo_m for m in ang}
        verdicts.append(
            "refuted"
            if not inside["resultant"]
            else ("supported" if not inside["centre"] else "not supported")
        )
        rows.append(
            f"{tip}: resultant {deg(ang['resultant'][0]):.1f}°, centre "
            f"{deg(ang['centre'][0]):.1f}° vs measured {deg(d.theta_exp[tip]):.1f}°"
        )
        rows_long.append(
            f"{tip}: the slip arc {s:.4f} cm implies {n0:.4f} N (95 % bootstrap "
            f"[{n_lo:.4f}, {n_hi:.4f}] N, {BOOTSTRAP} resamples of the law's pairs); slip angle "
            f"at that force (kernel slip_angle): resultant cone {deg(ang['resultant'][0]):.2f}° "
            f"[{deg(ang['resultant'][1]):.2f}, {deg(ang['resultant'][2]):.2f}], centre point "
            f"{deg(ang['centre'][0]):.2f}° [{deg(ang['centre'][1]):.2f}, "
            f"{deg(ang['centre'][2]):.2f}]; measured {deg(d.theta_exp[tip]):.2f}° ± 2 SE "
            f"[{deg(lo_m):.2f}, {deg(hi_m):.2f}]"
        )
    verdict = combined(verdicts)
    out.append(
        new_claim(
            "measured slip angles correspond to the resultant cone with Coulomb's law",
            "corresponded to the resultant cone's use with Coulomb's law",
            1051,
            verdict,
            "at the force the slip arc implies: " + "; ".join(rows),
            test="invert the calibration: at the force the slip arc implies (fitted law, 95 % "
            "bootstrap), the resultant cone's slip angle overlaps the measured mean ± 2 SE "
            "(and the centre point's does not)",
            evidence="; ".join(rows_long)
            + "; per fingertip: "
            + ", ".join(f"{t} {v}" for t, v in zip(SOFT, verdicts, strict=True)),
            caveat="the resultant cone is much nearer than the centre point for both "
            "fingertips; 'corresponds' fails where the interval misses the measured angle",
            contact_model="eq. 28–29 (resultant cone) vs eq. 30 (centre point)",
        )
    )

    # line 1053: the resultant cone widens the force-closure range — under which model?
    sim_squeeze = _simulated_squeeze(simulated)
    parts, short, ok = [], [], True
    for tip in SOFT:
        s = d.arc_exp[tip]
        wider = _planar_theta_max(d.mu[tip], s, r)
        centre = float(tm.theta_max_centre(d.mu[tip]))
        fixed = theta_max_fixed_pressure(d.mu[tip], s, r)
        ok &= wider > centre
        short.append(f"{tip}: {deg(wider):.2f}° vs {deg(centre):.2f}°; fixed {deg(fixed):.2f}°")
        parts.append(
            f"{tip}: kernel set-of-cones θ_max {deg(wider):.3f}° (bisection on "
            f"force_closure(grasp_wrenches_2d), free pressures) vs centre point "
            f"{deg(centre):.3f}° (+{deg(wider - centre):.3f}°); with the pressure shape fixed "
            f"(uniform, 9 points, zonotope wrenches) {deg(fixed):.4f}° (eq. 19 "
            f"{deg(centre):.4f}°)"
        )
    out.append(
        new_claim(
            "the contact arc widens the force-closure range",
            "increases the range of positions where the grasp is in force closure",
            1053,
            ok,
            "free pressures vs centre point, fixed symmetric pressure: " + "; ".join(short),
            test="the kernel's set-of-cones θ_max (free pressures) above eq. 19's centre-point "
            "θ_max",
            evidence="; ".join(parts),
            caveat="holds only if the closure test may move all of a contact's pressure to the "
            "patch's edge; with a fixed symmetric pressure θ_max stays atan μ"
            + (
                ", and simulated elastic fingertips (issue 17) slip just above it"
                if sim_squeeze
                else "; " + NO_SIMULATION
            ),
            contact_model="per-point cones, free pressures (eq. 22)",
            simulation=sim_squeeze,
        )
    )

    # line 1106: both models predict > 90° for the soft fingertips
    sim_asym = _simulated_asymmetric(simulated)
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
            test="every Table 9 soft-fingertip limit (eq. 31, eq. 32) above 90°",
            simulation=sim_asym,
        )
    )

    # lines 1106 and 1110: no push-only equilibrium beyond 90° (point contacts)
    mu = d.mu["15A"]
    limit = float(tm.theta_max_asymmetric_centre(mu))
    theta = 0.5 * (math.pi / 2 + limit)
    closed, forces = push_only_equilibrium(mu, theta, w, r)
    if forces is not None:
        check = equilibrium_check(forces, mu, theta, w, r)
        short_eq = (
            f"at θ = {deg(theta):.1f}° (μ = {mu:.4f}): both fingers push (normal "
            f"{check.normal[0]:.3f}, {check.normal[1]:.3f} N), inside their cones, residual "
            f"{tiny(check.residual, 1e-12)}"
        )
        evidence = (
            f"15A (μ = {mu:.4f}), left finger at θ = {deg(theta):.1f}° (> 90°, < 2 atan μ = "
            f"{deg(limit):.1f}°): kernel force closure {closed}; an explicit equilibrium with "
            f"W = {w:.4f} N: right finger force ({forces[0][0]:+.4f}, {forces[0][1]:+.4f}) N, "
            f"left ({forces[1][0]:+.4f}, {forces[1][1]:+.4f}) N; normal components "
            f"{check.normal[0]:.4f} and {check.normal[1]:.4f} N (both pushing); "
            f"μn − |t| = {check.margin[0]:.4f}, {check.margin[1]:.4f} N (inside or on "
            f"the cones, to rounding); force and moment residual {tiny(check.residual, 1e-12)}"
        )
    else:
        short_eq = f"no push-only equilibrium at θ = {deg(theta):.1f}° (force closure {closed})"
        evidence = short_eq
    for line, quote, what in (
        (
            1106,
            "cannot be applying a positive normal force while grasping the object in equilibrium",
            "no push-only equilibrium beyond 90°",
        ),
        (
            1110,
            "would require a negative pull force",
            "over 90° needs a negative pull, even with point contacts",
        ),
    ):
        out.append(
            new_claim(
                what,
                quote,
                line,
                forces is None,
                short_eq,
                test="construct an equilibrium with pushing fingers inside their friction cones "
                "(point contacts, section 8's grasp, the weight at the centre); one that exists "
                "refutes the claim",
                evidence=evidence,
                value=deg(theta),
                unit="°",
                contact_model="point contacts with Coulomb friction",
                simulation=sim_asym,
            )
        )
    return sorted(out, key=lambda c: c.line)  # thesis order


def _simulated_holding(sim: Simulation | None) -> str:
    """The Drake study's least holding forces at the measured angles against the models'
    (the evidence for lines 971–973), or "" without a shipped results file."""
    if sim is None:
        return ""
    parts = []
    for tip in SOFT:
        h = sim.holding(tip)
        k = h["kernel_N"]
        parts.append(
            f"{tip} at {h['theta_deg']}°: {h['sim_hydroelastic_N']:.3f} N simulated "
            f"(Drake point contact {h['sim_point_N']:.3f} N) vs centre cone (eq. 30) "
            f"{k['centre']:.3f} N, eq. 29 {k['resultant']:.3f} N, free pressure "
            f"{k['set_of_cones_free']:.3f} N"
        )
    return (
        "Drake's compliant fingertips (a pressure field fixed by elasticity, Coulomb friction "
        "at every point) hold the cylinder with the centre cone's least force, not more: "
        + "; ".join(parts)
        + f" ({sim.provenance})"
    )


def _simulated_asymmetric(sim: Simulation | None) -> str:
    """The Drake squeeze test of section 8's asymmetric grasp against eq. 31 and eq. 32, and
    the largest angle held with both fingers pushing (the evidence for lines 1106 and 1110),
    or "" without a shipped results file (or one without that study)."""
    if sim is None or sim.asymmetric(SOFT[0]) is None:
        return ""
    parts = []
    for tip in SOFT:
        q = sim.asymmetric(tip)
        assert q is not None
        k = q["models_theta_max_deg"]
        held = [g for g in q["grid"] if g["verdict"] == "held"]
        best = max(held, key=lambda g: g["theta_deg"]) if held else None
        parts.append(
            f"{tip}: simulated limit {q['sim_hydroelastic_theta_max_deg']:.2f}° vs eq. 31 "
            f"{k['centre']:.2f}° and eq. 32 {k['bottom']:.2f}°"
            + (
                f", held at {best['theta_deg']:.1f}° with both fingers pushing "
                f"({best['contact_force_N'][0]:.3f}, {best['contact_force_N'][1]:.3f} N)"
                if best is not None
                else ""
            )
        )
    return (
        "Drake squeeze test of section 8's grasp (no gravity; compliant fingertips): "
        + "; ".join(parts)
        + f" ({sim.asymmetric_provenance})"
    )


def _simulated_squeeze(sim: Simulation | None) -> str:
    """The Drake squeeze test's limits against atan μ and eq. 22 (the evidence for line
    1053), or "" without a shipped results file."""
    if sim is None:
        return ""
    parts = []
    for tip in SOFT:
        for scale in (1.0, 3.0):
            q = sim.squeeze(tip, scale)
            k = q["kernel_theta_max_deg"]
            above = [g for g in q["grid"] if g["k"] > 0]
            slipped = sum(g["verdict"] == "slipped" for g in above)
            parts.append(
                f"{tip}, patch ×{scale:g} (ω = {q['omega_deg']:.2f}°): simulated limit "
                f"{q['sim_hydroelastic_theta_max_deg']:.2f}° vs atan μ {k['centre']:.2f}° and "
                f"eq. 22 {k['bottom']:.2f}°; slipped at {slipped} of {len(above)} angles tried "
                "above atan μ"
            )
    return (
        "Drake squeeze test (no gravity; compliant fingertips, a fixed pressure field): the "
        "cylinder squirts out just above atan μ, the patch widens nothing: "
        + "; ".join(parts)
        + f" ({sim.provenance})"
    )


def _heavier(d: Derived) -> tuple[str, str]:
    """The two models' forces at W and 10 W: (short note, evidence)."""
    short, long = [], []
    for tip in SOFT:
        mu, th, s, r = d.mu[tip], d.theta_exp[tip], d.arc_exp[tip], d.radius
        f = {
            k: [
                float(sg.min_normal_force(k * d.weight, mu, th, s, r, m))
                for m in ("resultant", "centre")
            ]
            for k in (1.0, 10.0)
        }
        ratio = {k: v[0] / v[1] for k, v in f.items()}
        short.append(f"{tip}: eq. 29/eq. 30 = {ratio[1.0]:.4f} at W, {ratio[10.0]:.4f} at 10 W")
        long.append(
            f"{tip} at {math.degrees(th):.2f}°: W = {d.weight:.4f} N: resultant {f[1.0][0]:.4f}, "
            f"centre {f[1.0][1]:.4f} N (gap {f[1.0][0] - f[1.0][1]:.4f} N, ratio "
            f"{ratio[1.0]:.6f}); 10 W: {f[10.0][0]:.4f}, {f[10.0][1]:.4f} N (gap "
            f"{f[10.0][0] - f[10.0][1]:.4f} N, ratio {ratio[10.0]:.6f}); both forces ∝ W, so "
            "their ratio (and the arcs' ratio through s = k N^p) does not change"
        )
    return "; ".join(short) + ": the ratio does not depend on W", "; ".join(long)
