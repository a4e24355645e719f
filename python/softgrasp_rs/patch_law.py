"""The patch-size law: contact arc length against squeeze force, s = k·N^p.

Hertz's theory (eq. 14) gives a contact half-width a ∝ N^(1/3) for elastic bodies; the
thesis's text assumes the arc length proportional to the force (p = 1, section 5.3.1). This
module fits s = k·N^p to paired (force, arc length) measurements by least squares in log
space, ln s = ln k + p ln N, with a Student-t confidence interval on p, and the Hertz form
with p fixed at 1/3 (then only ln k is fitted: the mean of ln s − ln N/3).

The thesis's pairs are its scale tests (appendix 8, tables 16–19): per trial, the normal
force is the scale reading less the fingertip's mass (figure 38), N = (m − 2.38 g)·g, and
the arc length is recomputed from the printed heights d1, d2 by eq. 24. Both scale tests of a
material (at the resultant-cone and at the centre-point predicted force) are pooled: 40 pairs.

The t quantile is computed here (regularised incomplete beta by continued fraction, then
bisection), so this module needs only NumPy; the tests check it against SciPy.

Units: forces in newtons, arc lengths in the unit of the data (the thesis: cm).
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from softgrasp_rs._validate import positive
from softgrasp_rs.errors import ArgumentError

__all__ = [
    "PatchLawFit",
    "arc_length_from_force",
    "fit_hertz_law",
    "fit_power_law",
    "force_from_arc_length",
    "slip_angle_with_law",
    "squeeze_force_with_law",
    "student_t_quantile",
    "thesis_fits",
    "thesis_scale_pairs",
]

HERTZ_EXPONENT = 1.0 / 3.0


@dataclass(frozen=True)
class PatchLawFit:
    """A fitted law s = k·N^p.

    Attributes:
        k: prefactor (arc-length unit per newton^p).
        p: exponent (fixed at 1/3 for the Hertz form).
        p_interval: confidence interval on p (``(p, p)`` when p is fixed).
        k_interval: confidence interval on k (from the interval on ln k).
        confidence: confidence level of the intervals (e.g. 0.95).
        n: number of pairs; dof: residual degrees of freedom.
        residual_sd: standard deviation of the log residuals (≈ relative scatter of s).
        p_se: standard error of p (0 when fixed).
        fixed_exponent: True for the Hertz form.
    """

    k: float
    p: float
    p_interval: tuple[float, float]
    k_interval: tuple[float, float]
    confidence: float
    n: int
    dof: int
    residual_sd: float
    p_se: float
    fixed_exponent: bool

    def contains(self, p0: float) -> bool:
        """Whether the exponent ``p0`` lies inside the confidence interval on p."""
        lo, hi = self.p_interval
        return lo <= p0 <= hi


def _betacf(a: float, b: float, x: float) -> float:
    """Continued fraction of the incomplete beta function (modified Lentz)."""
    tiny = 1e-300
    qab, qap, qam = a + b, a + 1.0, a - 1.0
    c, d = 1.0, 1.0 - qab * x / qap
    d = 1.0 / (d if abs(d) > tiny else tiny)
    h = d
    for m in range(1, 400):
        m2 = 2 * m
        aa = m * (b - m) * x / ((qam + m2) * (a + m2))
        d = 1.0 + aa * d
        d = 1.0 / (d if abs(d) > tiny else tiny)
        c = 1.0 + aa / c
        c = c if abs(c) > tiny else tiny
        h *= d * c
        aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2))
        d = 1.0 + aa * d
        d = 1.0 / (d if abs(d) > tiny else tiny)
        c = 1.0 + aa / c
        c = c if abs(c) > tiny else tiny
        delta = d * c
        h *= delta
        if abs(delta - 1.0) < 1e-15:
            break
    return h


def _betainc(a: float, b: float, x: float) -> float:
    """Regularised incomplete beta I_x(a, b)."""
    if x <= 0.0:
        return 0.0
    if x >= 1.0:
        return 1.0
    ln_front = (
        math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) + b * math.log1p(-x)
    )
    front = math.exp(ln_front)
    if x < (a + 1.0) / (a + b + 2.0):
        return front * _betacf(a, b, x) / a
    return 1.0 - front * _betacf(b, a, 1.0 - x) / b


def _t_cdf(t: float, dof: float) -> float:
    tail = 0.5 * _betainc(0.5 * dof, 0.5, dof / (dof + t * t))
    return 1.0 - tail if t >= 0 else tail


def student_t_quantile(prob: float, dof: float) -> float:
    """The ``prob`` quantile of Student's t distribution with ``dof`` degrees of freedom."""
    if not (0.0 < prob < 1.0):
        raise ArgumentError(f"prob must be in (0, 1), got {prob}")
    if not (dof > 0 and math.isfinite(dof)):
        raise ArgumentError(f"dof must be finite and > 0, got {dof}")
    if prob < 0.5:
        return -student_t_quantile(1.0 - prob, dof)
    lo, hi = 0.0, 1.0
    while _t_cdf(hi, dof) < prob:
        hi *= 2.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if _t_cdf(mid, dof) < prob:
            lo = mid
        else:
            hi = mid
        if hi - lo <= 1e-14 * max(1.0, hi):
            break
    return 0.5 * (lo + hi)


def _pairs(normal_force: ArrayLike, arc_length: ArrayLike, minimum: int):
    n = positive("normal_force", normal_force).ravel()
    s = positive("arc_length", arc_length).ravel()
    if n.shape != s.shape:
        raise ArgumentError(
            f"normal_force and arc_length must pair up, got {n.size} and {s.size} values"
        )
    if n.size < minimum:
        raise ArgumentError(f"need at least {minimum} (force, arc length) pairs, got {n.size}")
    return np.log(n), np.log(s)


def _confidence(confidence: float) -> float:
    c = float(confidence)
    if not (0.0 < c < 1.0):
        raise ArgumentError(f"confidence must be in (0, 1), got {confidence}")
    return c


def fit_power_law(
    normal_force: ArrayLike, arc_length: ArrayLike, confidence: float = 0.95
) -> PatchLawFit:
    """Least-squares fit of ln s = ln k + p ln N, with t-based intervals on p and k.

    Args:
        normal_force: squeeze forces N > 0 (newtons), one per measurement.
        arc_length: the arc lengths s > 0 measured at those forces.
        confidence: confidence level of the intervals.

    Raises:
        ValueError: fewer than 3 pairs, non-positive values, or all forces equal.
    """
    c = _confidence(confidence)
    x, y = _pairs(normal_force, arc_length, 3)
    xm, ym = x.mean(), y.mean()
    sxx = float(np.sum((x - xm) ** 2))
    if sxx <= 1e-300:
        raise ArgumentError("the forces must not all be equal: the exponent is not identifiable")
    p = float(np.sum((x - xm) * (y - ym)) / sxx)
    lnk = float(ym - p * xm)
    resid = y - (lnk + p * x)
    dof = x.size - 2
    sd = math.sqrt(float(np.sum(resid**2)) / dof)
    p_se = sd / math.sqrt(sxx)
    lnk_se = sd * math.sqrt(1.0 / x.size + xm**2 / sxx)
    q = student_t_quantile(0.5 + 0.5 * c, dof)
    return PatchLawFit(
        k=math.exp(lnk),
        p=p,
        p_interval=(p - q * p_se, p + q * p_se),
        k_interval=(math.exp(lnk - q * lnk_se), math.exp(lnk + q * lnk_se)),
        confidence=c,
        n=int(x.size),
        dof=dof,
        residual_sd=sd,
        p_se=p_se,
        fixed_exponent=False,
    )


def fit_hertz_law(
    normal_force: ArrayLike,
    arc_length: ArrayLike,
    confidence: float = 0.95,
    exponent: float = HERTZ_EXPONENT,
) -> PatchLawFit:
    """Fit of s = k·N^p with p fixed (Hertz, eq. 14: p = 1/3): ln k = mean(ln s − p ln N).

    Raises:
        ValueError: fewer than 2 pairs or non-positive values.
    """
    c = _confidence(confidence)
    x, y = _pairs(normal_force, arc_length, 2)
    p = float(exponent)
    r = y - p * x
    lnk = float(r.mean())
    dof = x.size - 1
    sd = float(np.std(r, ddof=1))
    q = student_t_quantile(0.5 + 0.5 * c, dof)
    half = q * sd / math.sqrt(x.size)
    return PatchLawFit(
        k=math.exp(lnk),
        p=p,
        p_interval=(p, p),
        k_interval=(math.exp(lnk - half), math.exp(lnk + half)),
        confidence=c,
        n=int(x.size),
        dof=dof,
        residual_sd=sd,
        p_se=0.0,
        fixed_exponent=True,
    )


def arc_length_from_force(fit: PatchLawFit, normal_force: ArrayLike) -> NDArray[np.float64]:
    """The arc length s = k·N^p the law predicts at squeeze ``normal_force`` (N > 0)."""
    return fit.k * positive("normal_force", normal_force) ** fit.p


def force_from_arc_length(fit: PatchLawFit, arc_length: ArrayLike) -> NDArray[np.float64]:
    """The squeeze force N = (s/k)^(1/p) at which the law predicts arc length ``arc_length``."""
    if fit.p == 0:
        raise ArgumentError("a law with p = 0 cannot be inverted")
    return (positive("arc_length", arc_length) / fit.k) ** (1.0 / fit.p)


#: material -> the two scale-test tables of appendix 8 (resultant-cone and centre-point targets)
_SCALE_TABLES = {
    "30A": ("scale_resultant_30a", "scale_centre_30a"),
    "15A": ("scale_resultant_15a", "scale_centre_15a"),
}


def thesis_scale_pairs(data=None, arc_source: str = "eq24") -> dict[str, tuple[NDArray, NDArray]]:
    """Per material, the (normal force N, arc length s cm) pairs of the scale tests.

    Args:
        data: a :class:`softgrasp_rs.thesis_data.ThesisData` (default: the shipped data).
        arc_source: ``"eq24"`` (default): s recomputed from the raw heights by eq. 24;
            ``"printed"``: the thesis's printed arc column of tables 16–19 (which does not
            follow from its heights by eq. 24; offered for comparison only, shipped data only).
    """
    from softgrasp_rs import thesis_data
    from softgrasp_rs.reference import experiment as ex

    if arc_source not in ("eq24", "printed"):
        raise ArgumentError(f"arc_source must be 'eq24' or 'printed', got {arc_source!r}")
    d = thesis_data.load() if data is None else data
    su = d.setup
    out = {}
    for tip, names in _SCALE_TABLES.items():
        forces, arcs = [], []
        for name in names:
            t = d.tables[name]
            forces.append(
                ex.scale_normal_force(t["scale_mass_g"], su.fingertip_mass_g, su.gravity_m_per_s2)
            )
            if arc_source == "eq24":
                arcs.append(
                    ex.arc_length_from_heights(t["d1_cm"], t["d2_cm"], su.cylinder_radius_cm)
                )
            else:
                path = (
                    thesis_data.shipped_data_dir() / "thesis_printed" / thesis_data.FILES[name].file
                )
                with open(path, newline="") as fh:
                    arcs.append(np.array([float(r["arc_length_cm"]) for r in csv.DictReader(fh)]))
        out[tip] = (np.concatenate(forces), np.concatenate(arcs))
    return out


def thesis_fits(
    data=None, confidence: float = 0.95, arc_source: str = "eq24"
) -> dict[str, dict[str, PatchLawFit]]:
    """Per material (``"30A"``, ``"15A"``): ``{"power": fit_power_law, "hertz": fit_hertz_law}``
    on the scale-test pairs of :func:`thesis_scale_pairs`."""
    out = {}
    for tip, (n, s) in thesis_scale_pairs(data, arc_source).items():
        out[tip] = {
            "power": fit_power_law(n, s, confidence),
            "hertz": fit_hertz_law(n, s, confidence),
        }
    return out


def squeeze_force_with_law(
    weight: float,
    mu: float,
    theta: float,
    radius: float,
    fit: PatchLawFit,
    model: str = "resultant",
    **kwargs,
) -> tuple[float, float]:
    """The forward question with a patch that grows with the squeeze: the least N such that
    N ≥ min_normal_force(W, μ, θ, s(N), R, model), with s(N) = k·N^p from ``fit``.

    Scans N geometrically from 1e-6·W to 1e4·W for the first N that holds the object with
    its own arc length, then bisects to relative 1e-12.

    Returns:
        ``(N, s(N))``; ``(inf, nan)`` if no squeeze in that range holds the object.
        Extra keyword arguments go to :func:`softgrasp_rs.forces.min_normal_force`.
    """
    from softgrasp_rs.forces import min_normal_force

    w = float(weight)
    if w == 0:
        return 0.0, 0.0

    def holds(n: float) -> bool:
        s = float(arc_length_from_force(fit, n))
        if s >= math.pi * radius or abs(theta) + s / (2 * radius) >= 0.5 * math.pi:
            return False
        return float(min_normal_force(w, mu, theta, s, radius, model, **kwargs)) <= n

    grid = w * np.logspace(-6, 4, 201)
    prev = None
    for n in grid:
        if holds(float(n)):
            lo, hi = (float(prev) if prev is not None else 0.0), float(n)
            for _ in range(200):
                mid = 0.5 * (lo + hi)
                if mid <= 0:
                    break
                if holds(mid):
                    hi = mid
                else:
                    lo = mid
                if hi - lo <= 1e-12 * hi:
                    break
            return hi, float(arc_length_from_force(fit, hi))
        prev = n
    return math.inf, math.nan


def slip_angle_with_law(
    weight: float,
    mu: float,
    normal_force: float,
    radius: float,
    fit: PatchLawFit,
    model: str = "resultant",
    **kwargs,
) -> tuple[float, float]:
    """Slip angle (radians) at squeeze ``normal_force`` with the arc length the law predicts
    for it, s = k·N^p. Returns ``(θ_slip, s)``; keyword arguments go to
    :func:`softgrasp_rs.forces.slip_angle`."""
    from softgrasp_rs.forces import slip_angle

    s = float(arc_length_from_force(fit, normal_force))
    return float(slip_angle(weight, mu, normal_force, s, radius, model, **kwargs)), s
