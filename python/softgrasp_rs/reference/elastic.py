"""The elastic patch on the thesis's symmetric two-finger grasp of a disk (issue 17, item 0).

The elastic patch (``model="elastic_patch"`` of the grasp API) fixes each contact's pressure
*shape* — elasticity sets it (uniform, Hertz, Winkler) — and leaves one magnitude ``P ≥ 0``
per contact free; every patch point carries Coulomb friction ``|f_k| ≤ μ p_k`` on its own
pressure. The derivation, with the equations (E1)–(E8) cited below, is in the documentation
page ``docs/elastic-patch.md`` ("The elastic patch on the thesis's cylinder").

Setting (thesis chapter 4, appendix 3): a disk of radius R, finger 1 on the right with its arc
centred at R(cos θ, sin θ), finger 2 its mirror image; each arc spans the polar angles
θ + φ, φ ∈ [−β, β], β = s/(2R) (the thesis's ω). A *profile* is the pressure's distribution
over the offsets φ: weights ``w`` ≥ 0 summing to 1. Its moments

- ``c1 = Σ w cos φ`` — the length of the mean inward normal, ≤ 1 (E2), and
- ``m1 = Σ w sin φ`` — zero for a profile symmetric about the arc's centre,

are all the symmetric grasp's closure and force depend on (in the closed-form regime).

Results (α = atan μ):

- θ_max = min(atan μ, π/2 − β) for every symmetric profile and every patch (E3): the patch
  does **not** widen the force-closure range — eq. 19, not eq. 22 (atan μ + s/2R).
- the least total pressure per finger that holds a weight W,
  ``P = W / (2 c1 (μ cos θ − sin θ))`` (E4), and the least squeeze (the component along the
  finger's axis, the thesis's N) ``N = W / (2 (μ cos θ − sin θ))`` — eq. 30, the centre
  cone — whenever ``sin β (μ cos θ − sin θ) ≤ cos(θ + β)`` (E5–E6), which holds on the
  thesis's grasps; otherwise a smaller N (E7, :func:`elastic_squeeze_force_profile`).
- the slip angle at squeeze N, ``θ = α − asin(W cos α / (2N))`` (E8), the centre cone's.
- section 8's asymmetric grasp (finger 1 fixed at polar angle 0, finger 2's arc centred at
  π − θ): θ_max = min(2 atan μ, π − s/R) (E9), twice the symmetric one — eq. 31 (the centre
  cone), not eq. 32 (2 atan μ + s/R).

Radians in and out; lengths in any consistent unit (the thesis's cm); forces in newtons.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from softgrasp_rs._validate import as_float_array, finite, integer, non_negative, positive
from softgrasp_rs.errors import ArgumentError
from softgrasp_rs.reference.cones import friction_half_angle

__all__ = [
    "ELASTIC_PROFILES",
    "arc_profile",
    "cos_moment",
    "elastic_closed_form_holds",
    "elastic_min_pressure",
    "elastic_slip_angle",
    "elastic_squeeze_force",
    "elastic_squeeze_force_profile",
    "elastic_theta_max",
    "elastic_theta_max_asymmetric",
    "elastic_theta_max_profile",
    "vertical_capacity",
]

#: the profiles with a closed-form moment c1 (:func:`cos_moment`); "winkler" is the
#: small-patch limit of the overlap depth, the parabola 1 − (φ/β)²
ELASTIC_PROFILES = ("uniform", "hertz", "winkler")
#: the bound on the iterations of the fractional program of (E7) (each one changes the set of
#: points whose friction points down; it ends in a few)
MAX_ITERATIONS = 200


def _half_angle(arc_length: ArrayLike, radius: ArrayLike) -> NDArray[np.float64]:
    """β = s/(2R) after checking s ≥ 0, R > 0 and β < π/2 (the arcs fit on the disk)."""
    s = non_negative("arc_length", arc_length)
    r = positive("radius", radius)
    beta = s / (2.0 * r)
    if np.any(beta >= 0.5 * np.pi):
        raise ArgumentError(
            f"arc_length must be < pi*radius (half-angle s/2R < pi/2), got s/2R = {beta.max():.6g}"
        )
    return np.asarray(beta, dtype=np.float64)


def _profile(offsets: ArrayLike, weights: ArrayLike) -> tuple[NDArray[np.float64], ...]:
    phi = finite("offsets", as_float_array("offsets", offsets)).ravel()
    w = non_negative("weights", weights).ravel()
    if phi.shape != w.shape or phi.size == 0:
        raise ArgumentError(
            f"offsets and weights must be non-empty and of one length, got {phi.size} and {w.size}"
        )
    if np.any(np.abs(phi) >= 0.5 * np.pi):
        raise ArgumentError("offsets must lie in (-pi/2, pi/2) (radians from the arc's centre)")
    total = w.sum()
    if not total > 0.0:
        raise ArgumentError("weights must not all be zero")
    return phi, w / total


def arc_profile(
    profile: str, half_angle: float, n_points: int = 201
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``(offsets, weights)``: a profile sampled at ``n_points`` offsets φ evenly spaced on
    [−β, β], ends included (weights sum to 1). ``"uniform"``: 1; ``"hertz"``: √(1 − u²);
    ``"winkler"``: 1 − u², u = φ/β (:data:`ELASTIC_PROFILES`)."""
    if profile not in ELASTIC_PROFILES:
        raise ArgumentError(f"unknown profile {profile!r}: expected one of {ELASTIC_PROFILES}")
    n_points = integer("n_points", n_points, 3)
    beta = float(_half_angle(2.0 * float(half_angle), 1.0))
    u = np.linspace(-1.0, 1.0, int(n_points))
    raw = {"uniform": np.ones_like(u), "hertz": np.sqrt(np.clip(1 - u**2, 0, None))}.get(
        profile, 1.0 - u**2
    )
    return beta * u, raw / raw.sum()


def cos_moment(profile: str, half_angle: ArrayLike) -> NDArray[np.float64]:
    """The profile's moment ``c1 = ∫ w(φ) cos φ dφ`` over [−β, β] (E2), in closed form:

    - uniform: ``sin β / β``;
    - Hertz (√(1 − u²)): ``2 J1(β)/β`` (J1 by its power series, exact to rounding for β < π/2);
    - Winkler (1 − u²): ``3 (sin β − β cos β)/β³``.

    c1 → 1 as β → 0 (a point contact). Broadcasts over ``half_angle``.
    """
    if profile not in ELASTIC_PROFILES:
        raise ArgumentError(f"unknown profile {profile!r}: expected one of {ELASTIC_PROFILES}")
    beta = _half_angle(2.0 * non_negative("half_angle", half_angle), 1.0)
    b = np.where(beta > 0, beta, 1.0)
    if profile == "uniform":
        out = np.sin(b) / b
    elif profile == "hertz":
        # 2 J1(β)/β = Σ_k (−1)^k (β/2)^(2k) / (k! (k+1)!): 12 terms reach 1e-17 for β < π/2
        out = sum(
            (-1) ** k * (b / 2.0) ** (2 * k) / (math.factorial(k) * math.factorial(k + 1))
            for k in range(12)
        )
    else:
        # 3 (sin β − β cos β)/β³ cancels for small β: its series below β = 1e-2
        series = 1.0 - b**2 / 10.0 + b**4 / 280.0
        big = np.maximum(b, 1e-2)
        out = np.where(b < 1e-2, series, 3.0 * (np.sin(big) - big * np.cos(big)) / big**3)
    return np.where(beta > 0, out, 1.0)


def vertical_capacity(
    mu: ArrayLike, theta: ArrayLike, offsets: ArrayLike, weights: ArrayLike
) -> NDArray[np.float64]:
    """The largest upward force per unit pressure magnitude that finger 1's limit set holds
    (E2): ``max F_y / P = Σ w (μ |cos(θ + φ)| − sin(θ + φ))`` — every point's friction along
    its tangent, upwards. Equal to ``√(1 + μ²) (c1 sin(α − θ) − m1 cos(α − θ))`` where every
    cos(θ + φ) ≥ 0. Broadcasts over ``mu`` and ``theta``."""
    phi, w = _profile(offsets, weights)
    m = non_negative("mu", mu)[..., None]
    a = finite("theta", as_float_array("theta", theta))[..., None] + phi
    return np.asarray((w * (m * np.abs(np.cos(a)) - np.sin(a))).sum(axis=-1))


def elastic_theta_max(
    mu: ArrayLike, arc_length: ArrayLike, radius: ArrayLike
) -> NDArray[np.float64]:
    """θ_max of the symmetric grasp under the elastic patch, any symmetric profile (E3):
    ``min(atan μ, π/2 − s/(2R))``.

    Generalises eq. 19 (θ_max = atan μ, which it equals whenever atan μ + s/2R ≤ π/2) and
    answers eq. 22 (atan μ + s/2R, the set of cones with free pressure): with the pressure
    shape fixed the patch adds no range. Past π/2 − s/2R the two arcs overlap at the top.
    Broadcasts.
    """
    alpha = friction_half_angle(mu)
    beta = _half_angle(arc_length, radius)
    return np.asarray(np.minimum(alpha, 0.5 * np.pi - beta))


def elastic_theta_max_asymmetric(
    mu: ArrayLike, arc_length: ArrayLike, radius: ArrayLike
) -> NDArray[np.float64]:
    """θ_max of section 8's asymmetric grasp (finger 1 fixed on the horizontal, finger 2 at θ
    above the other horizontal) under the elastic patch, any symmetric profile (E9):
    ``min(2 atan μ, π − s/R)``.

    Without a load, force closure does not change when the disk turns, and the grasp turned by
    θ/2 is the symmetric one at ±θ/2 (arc centres π − θ apart in both), so this is twice (E3).
    It equals eq. 31 (2 atan μ, the centre cone) wherever 2 atan μ + s/R ≤ π and answers
    eq. 32 (2 atan μ + s/R, free pressures on the lowest points): a fixed pressure adds no
    range. Past π − s/R the two arcs overlap. Broadcasts.
    """
    return np.asarray(2.0 * elastic_theta_max(mu, arc_length, radius))


def elastic_theta_max_profile(mu: float, offsets: ArrayLike, weights: ArrayLike) -> float:
    """θ_max (E3) for any profile, symmetric or not: ``atan μ − atan(m1/c1)`` (the centre
    cone turned to the pressure's resultant), capped at π/2 − max φ; the symmetric case
    (m1 = 0) is :func:`elastic_theta_max`."""
    phi, w = _profile(offsets, weights)
    c1, m1 = float(w @ np.cos(phi)), float(w @ np.sin(phi))
    alpha = float(friction_half_angle(mu))
    return min(alpha - math.atan2(m1, c1), 0.5 * math.pi - float(phi.max()))


def elastic_min_pressure(
    weight: ArrayLike, mu: ArrayLike, theta: ArrayLike, c1: ArrayLike
) -> NDArray[np.float64]:
    """The least total pressure ``P = Σ p_k`` per finger that holds a weight W (E4):
    ``P = W / (2 c1 (μ cos θ − sin θ))``, every point's friction upwards along its tangent;
    ``inf`` where μ cos θ ≤ sin θ (θ ≥ atan μ). ``c1`` from :func:`cos_moment` (or
    ``Σ w cos φ`` of a sampled patch). Valid while θ + β ≤ π/2. Broadcasts."""
    w = non_negative("weight", weight)
    m = non_negative("mu", mu)
    t = finite("theta", as_float_array("theta", theta))
    c = positive("c1", c1)
    cap = m * np.cos(t) - np.sin(t)
    with np.errstate(divide="ignore"):
        return np.asarray(np.where(cap > 0, w / (2.0 * c * np.where(cap > 0, cap, 1.0)), np.inf))


def elastic_closed_form_holds(
    mu: ArrayLike, theta: ArrayLike, arc_length: ArrayLike, radius: ArrayLike
) -> NDArray[np.bool_]:
    """Condition (E6), ``sin β (μ cos θ − sin θ) ≤ cos(θ + β)``: the least squeeze is eq. 30
    (E5), with every point's friction upwards. It fails only for large μ and large patches,
    where turning the top points' friction down lowers the axial squeeze more than the lift it
    costs. Broadcasts."""
    beta = _half_angle(arc_length, radius)
    m = non_negative("mu", mu)
    t = finite("theta", as_float_array("theta", theta))
    return np.asarray(np.sin(beta) * (m * np.cos(t) - np.sin(t)) <= np.cos(t + beta))


def elastic_squeeze_force(
    weight: ArrayLike, mu: ArrayLike, theta: ArrayLike, arc_length: ArrayLike, radius: ArrayLike
) -> NDArray[np.float64]:
    """The least squeeze per finger (the contact force's component along the finger's axis,
    eq. 29–30's N) that holds a weight W, any symmetric profile (E5):
    ``N = W / (2 (μ cos θ − sin θ))`` — eq. 30 with the thesis's two-finger factor, the centre
    cone's force; ``inf`` where θ ≥ atan μ.

    Raises:
        ValueError: where condition (E6) fails (the answer then depends on the profile: use
            :func:`elastic_squeeze_force_profile`).
    """
    ok = elastic_closed_form_holds(mu, theta, arc_length, radius)
    if not np.all(ok):
        raise ArgumentError(
            "the closed form (E5) needs sin(s/2R)(mu cos(theta) - sin(theta)) <= "
            "cos(theta + s/2R), which fails here; use elastic_squeeze_force_profile"
        )
    return elastic_min_pressure(weight, mu, theta, 1.0)


def elastic_squeeze_force_profile(
    weight: float, mu: float, theta: float, offsets: ArrayLike, weights: ArrayLike
) -> float:
    """The least squeeze per finger for any sampled profile and θ (E7): ``N = (W/2) r*`` with
    ``r* = min_g N(g)/F_y(g)`` over the friction signs ``g_k ∈ [−1, 1]``,
    ``N(g) = Σ w (cos φ + μ g sin φ)``, ``F_y(g) = Σ w (μ g cos(θ + φ) − sin(θ + φ))``. The
    optimum is bang-bang, ``g_k = −sign(sin φ_k − r* cos(θ + φ_k))`` (friction down above the
    switch angle ``atan(r* cos θ / (1 + r* sin θ))``); Dinkelbach's iteration finds it, from
    ``g = 1`` (which is optimal exactly when (E6) holds). ``inf`` when no g lifts the weight.

    Raises:
        ValueError: where some friction pattern makes the axial force pull
            (``Σ w (cos φ − μ |sin φ|) ≤ 0``, friction on a patch wider than about
            2 atan(1/μ)): the squeeze is then not bounded below by the rigid-body model.
    """
    phi, w = _profile(offsets, weights)
    m = float(non_negative("mu", mu))
    load = float(non_negative("weight", weight))
    t = float(finite("theta", as_float_array("theta", theta)))
    a = t + phi
    if not float(w @ (np.cos(phi) - m * np.abs(np.sin(phi)))) > 0.0:
        raise ArgumentError(
            "the patch's edge friction can pull the finger outwards "
            "(sum of w (cos(phi) - mu |sin(phi)|) <= 0): the least squeeze is unbounded"
        )

    def ratio(g: NDArray[np.float64]) -> tuple[float, float]:
        return float(w @ (np.cos(phi) + m * g * np.sin(phi))), float(
            w @ (m * g * np.cos(a) - np.sin(a))
        )

    g = np.sign(np.cos(a))  # the most lift
    num, den = ratio(g)
    if not den > 0.0:
        return math.inf
    r = num / den
    for _ in range(MAX_ITERATIONS):
        g = np.where(np.sin(phi) - r * np.cos(a) > 0.0, -1.0, 1.0)
        num, den = ratio(g)
        if not (den > 0.0 and num / den < r * (1.0 - 1e-15)):
            break
        r = num / den
    return 0.5 * load * r


def elastic_slip_angle(
    weight: ArrayLike, mu: ArrayLike, normal_force: ArrayLike
) -> NDArray[np.float64]:
    """The largest θ at which a squeeze N per finger holds W (E8), inverting (E5):
    ``θ = atan μ − asin(W cos(atan μ) / (2N))`` — the centre cone's slip angle (eq. 30 solved
    for θ). NaN where no angle holds (W cos α > 2N). Valid where (E6) holds at that θ.
    Broadcasts."""
    w = non_negative("weight", weight)
    alpha = friction_half_angle(mu)
    n = positive("normal_force", normal_force)
    x = w * np.cos(alpha) / (2.0 * n)
    return np.asarray(np.where(x <= 1.0, alpha - np.arcsin(np.minimum(x, 1.0)), np.nan))
