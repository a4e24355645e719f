"""Grasp forces of the thesis's two-finger cylinder grasp: squeeze force, slip angle, contacts.

The least squeeze force, the slip angle and the contact forces under each contact model
(section 7.1, eq. 28–30, appendix 3).

Conventions (see also the Rust module ``softgrasp_core::equilibrium``):

- Object frame: the cylinder's centre (its centre of mass) at the origin, x right, y up.
  Finger 1 touches at R(cos θ, sin θ), finger 2 at R(−cos θ, sin θ); θ > 0 is above the
  horizontal diameter. Each contact is an arc of length s, half-angle ω = s/(2R) (eq. 28).
- The weight W (newtons) acts at the origin in direction ``load_angle`` (radians from +x;
  default −π/2, straight down).
- **Squeeze force** of a finger ("normal force per finger" of eq. 29–30, and what the scale of
  appendix 8 reads): the component of that finger's total contact force along its axis, the
  inward normal at the arc centre. For the resultant cone this is eq. 29's N = R cos(α − ω).
- **Least squeeze force**: the smallest N such that an equilibrium exists with every finger
  squeezing at most N and every patch point's force inside its own Coulomb cone. For a vertical
  load both fingers then squeeze the same N.
- **Slip angle** at squeeze N: the largest contact angle θ at which the object is still held.

Models (``model=``):

- ``"centre"``: one cone at the arc centre; vertical load: eq. 30 with the two-finger factor,
  N = (W/2)/(μ cos θ − sin θ).
- ``"resultant"``: the thesis's resultant cone, the intersection of all arc points' cones,
  half-angle α − ω (eq. 28–29).
- ``"set_of_cones"`` (uniform pressure), ``"set_of_cones_hertz"``, ``"set_of_cones_winkler"``:
  one cone per point of a kernel-built patch, normal pressure prescribed by the profile.
- ``"set_of_cones_free"``: one cone per patch point, pressures free; for a vertical load this
  is the cone of half-angle α + ω (the bottom point's), N = (W/2) cos(α+ω)/sin(α+ω−θ).

Units: angles in radians, forces in newtons, ``arc_length`` in the unit of ``radius``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from softgrasp_rs import _core
from softgrasp_rs._validate import as_float_array, broadcast, positive
from softgrasp_rs.errors import ArgumentError, ArgumentTypeError

__all__ = [
    "FORCE_MODELS",
    "FORCE_MODEL_ALIASES",
    "ContactForces",
    "contact_forces",
    "effective_half_angle",
    "min_normal_force",
    "slip_angle",
    "slip_angle_map",
    "squeeze_force_map",
]

#: every model name accepted by the functions of this module (the kernel also takes its
#: aliases, e.g. "center" for "centre")
FORCE_MODELS: tuple[str, ...] = _core.FORCE_MODELS
#: the other names they accept, alias → model: ``"center"``, and ``"elastic_patch[_profile]"``
#: for section 7.1's prescribed-pressure set of cones, which is the elastic patch
FORCE_MODEL_ALIASES: dict[str, str] = dict(_core.FORCE_MODEL_ALIASES)
#: patch points per finger of the set-of-cones models by default (the kernel's): enough to
#: resolve the pressure along the arc; force closure needs only the ends (sweeps default to 8)
DEFAULT_N_POINTS: int = _core.FORCE_DEFAULT_N_POINTS
DOWN = -0.5 * math.pi


def _model(model: object) -> str:
    # The kernel parses the name (aliases included) and words the error.
    if not isinstance(model, str):
        raise ArgumentTypeError(f"model must be a string, got {type(model).__name__}")
    return model


def _scalar(name: str, value: ArrayLike, check) -> float:
    arr = check(name, value)
    if arr.ndim != 0:
        raise ArgumentError(f"{name} must be a scalar, got shape {arr.shape}")
    return float(arr)


def _settings(model: object, radius: float, load_angle: float, n_points: object):
    """``(model, n_points, radius, load_angle)`` coerced for the array functions; the kernel
    checks the model name, the count and every value (same messages)."""
    return (
        _model(model),
        n_points,
        _scalar("radius", radius, as_float_array),
        _scalar("load_angle", load_angle, as_float_array),
    )


def _out(shape: tuple[int, ...], flat: NDArray[np.float64]) -> float | NDArray[np.float64]:
    return float(flat[0]) if shape == () else flat.reshape(shape)


def min_normal_force(
    weight: ArrayLike,
    mu: ArrayLike,
    theta: ArrayLike,
    arc_length: ArrayLike,
    radius: float,
    model: str = "resultant",
    *,
    load_angle: float = DOWN,
    n_points: int = DEFAULT_N_POINTS,
) -> float | NDArray[np.float64]:
    """Least squeeze force per finger (newtons) that holds the object (eq. 28–30).

    Args:
        weight: object weight W ≥ 0 in newtons.
        mu: coefficient of static friction μ ≥ 0.
        theta: contact angle θ of the arc centres above the horizontal, radians;
            |θ| + s/(2R) < π/2.
        arc_length: contact arc length s ≥ 0 of each finger, s < πR.
        radius: cylinder radius R > 0 (scalar).
        model: one of :data:`FORCE_MODELS`.
        load_angle: direction of the weight, radians from +x (default −π/2: down).
        n_points: patch points per finger for the set-of-cones models (≥ 1).

    Array arguments broadcast together; the result is a float for scalar inputs.

    Returns:
        N in newtons; ``inf`` where no squeeze force holds the object (e.g. θ beyond the
        model's cone).

    Example:
        >>> round(min_normal_force(0.2502, 0.8310, 0.3002, 0.399, 3.0, "resultant"), 3)
        0.316
    """
    name, n, r, psi = _settings(model, radius, load_angle, n_points)
    shape, (w, m, t, s) = broadcast(weight=weight, mu=mu, theta=theta, arc_length=arc_length)
    return _out(shape, _core.min_normal_force_array(w, m, t, s, r, name, psi, n))


def slip_angle(
    weight: ArrayLike,
    mu: ArrayLike,
    normal_force: ArrayLike,
    arc_length: ArrayLike,
    radius: float,
    model: str = "resultant",
    *,
    load_angle: float = DOWN,
    n_points: int = DEFAULT_N_POINTS,
    on_fail: str = "raise",
) -> float | NDArray[np.float64]:
    """Largest contact angle θ (radians) before slip at a squeeze of ``normal_force`` per finger.

    The inverse of :func:`min_normal_force` in θ. Closed form for ``"centre"`` and
    ``"resultant"`` under a vertical load, θ = β − asin(W cos β/(2N)) with β = α or α − ω
    (eq. 28–30); otherwise a scan of the admissible range (−(π/2 − ω), π/2 − ω) followed by
    bisection to ~1e-13 rad. Capped at π/2 − ω if the object holds up to where the arcs meet.

    Args:
        normal_force: squeeze force N > 0 per finger, newtons. Other arguments as in
            :func:`min_normal_force`.
        on_fail: ``"raise"`` (default): a ValueError if N cannot hold W at any admissible
            angle; ``"nan"``: NaN there instead (for maps).

    Example:
        >>> import math
        >>> round(math.degrees(slip_angle(0.2502, 1.1509, 0.251, 0.0, 3.0, "centre")), 1)
        29.9
    """
    if on_fail not in ("raise", "nan"):
        raise ArgumentError(f"on_fail must be 'raise' or 'nan', got {on_fail!r}")
    name, n, r, psi = _settings(model, radius, load_angle, n_points)
    shape, (w, m, nf, s) = broadcast(
        weight=weight, mu=mu, normal_force=normal_force, arc_length=arc_length
    )
    out = _core.slip_angle_array(w, m, nf, s, r, name, psi, n)
    if on_fail == "raise" and np.any(np.isnan(out)):
        i = int(np.flatnonzero(np.isnan(out))[0])
        raise ArgumentError(
            f"a squeeze of {nf[i]:g} N per finger cannot hold a weight of {w[i]:g} N at any "
            f"contact angle (model {name!r}, mu={m[i]:g}, arc_length={s[i]:g}); pass "
            "on_fail='nan' to get NaN there instead"
        )
    return _out(shape, out)


def effective_half_angle(mu: ArrayLike, arc_length: ArrayLike, radius: float, model: str):
    """Half-angle β (radians) of the one cone that stands for a point-cone model in the
    symmetric grasp: α = atan μ (``"centre"``), α − ω (``"resultant"``, eq. 28), α + ω
    (``"set_of_cones_free"``), ω = s/(2R). Prescribed-pressure models have none (ValueError).
    """
    name = _model(model)
    shape, (m, s) = broadcast(mu=mu, arc_length=arc_length)
    r = _scalar("radius", radius, as_float_array)
    return _out(shape, _core.effective_half_angle_array(m, s, r, name))  # the kernel's eq. 28


@dataclass(frozen=True)
class ContactForces:
    """The least-squeeze equilibrium of the grasp: arrays per finger (finger 1 = right).

    Attributes:
        min_squeeze: the least squeeze force N* (newtons).
        squeeze: (2,) each finger's squeeze, its contact force along its axis.
        pressure: (2,) each finger's total normal pressure Σ n_i.
        points, normals, forces: (2, n, 2) contact points, inward unit normals and the force
            each point puts on the object.
        normal, tangential: (2, n) normal force n_i ≥ 0 and tangential force t_i
            (along the normal turned +90°), |t_i| ≤ μ n_i.
        mu: (2,) the cone's μ used (tan(α − ω) for the resultant model).
    """

    min_squeeze: float
    squeeze: NDArray[np.float64]
    pressure: NDArray[np.float64]
    points: NDArray[np.float64]
    normals: NDArray[np.float64]
    forces: NDArray[np.float64]
    normal: NDArray[np.float64]
    tangential: NDArray[np.float64]
    mu: NDArray[np.float64]


def contact_forces(
    weight: float,
    mu: float,
    theta: float,
    arc_length: float,
    radius: float,
    model: str = "set_of_cones_free",
    *,
    load_angle: float = DOWN,
    n_points: int = DEFAULT_N_POINTS,
) -> ContactForces | None:
    """The contact forces of the least-squeeze equilibrium (always by the linear program),
    or ``None`` if no squeeze force holds the object. Arguments as in
    :func:`min_normal_force` (scalars)."""
    name, n, r, psi = _settings(model, radius, load_angle, n_points)
    d = _core.contact_forces(
        _scalar("weight", weight, as_float_array),
        _scalar("mu", mu, as_float_array),
        _scalar("theta", theta, as_float_array),
        _scalar("arc_length", arc_length, as_float_array),
        r,
        name,
        psi,
        n,
    )
    return None if d is None else ContactForces(**d)


def _axis(name: str, values: ArrayLike, check) -> NDArray[np.float64]:
    arr = np.atleast_1d(check(name, values))
    if arr.ndim != 1 or arr.size == 0:
        raise ArgumentError(f"{name} must be a non-empty 1-D axis, got shape {arr.shape}")
    return arr


def squeeze_force_map(
    theta: ArrayLike,
    mu: ArrayLike,
    arc_length: ArrayLike,
    radius: float,
    model: str = "resultant",
    *,
    load_angle: float = DOWN,
    n_points: int = DEFAULT_N_POINTS,
) -> NDArray[np.float64]:
    """Least squeeze force per unit weight, N/W, on the grid θ × μ × s (shape
    ``(len θ, len μ, len s)``); ``inf`` where nothing holds.

    N is proportional to W in every model (the equilibrium is linear in the load), so one map
    per unit weight serves every weight: multiply by W for newtons. Cells where |θ| + s/(2R)
    ≥ π/2 (the arcs would meet) raise ValueError: choose the axes inside that range.
    """
    t = _axis("theta", theta, as_float_array)  # values: checked by the kernel
    m = _axis("mu", mu, as_float_array)
    s = _axis("arc_length", arc_length, as_float_array)
    tt, mm, ss = np.meshgrid(t, m, s, indexing="ij")
    out = min_normal_force(1.0, mm, tt, ss, radius, model, load_angle=load_angle, n_points=n_points)
    return np.asarray(out, dtype=np.float64)


def slip_angle_map(
    mu: ArrayLike,
    arc_length: ArrayLike,
    weight_per_force: ArrayLike,
    radius: float,
    model: str = "resultant",
    *,
    load_angle: float = DOWN,
    n_points: int = DEFAULT_N_POINTS,
) -> NDArray[np.float64]:
    """Slip angle (radians) on the grid μ × s × W/N (shape ``(len μ, len s, len W/N)``).

    The slip angle depends on the weight and the squeeze only through their ratio W/N
    (``weight_per_force`` > 0, the weight per newton of squeeze per finger). NaN marks the
    cells where that squeeze holds the weight at no admissible contact angle.
    """
    m = _axis("mu", mu, as_float_array)  # values: checked by the kernel
    s = _axis("arc_length", arc_length, as_float_array)
    # W/N is this map's own argument (the kernel sees W = W/N and N = 1): checked here.
    q = _axis("weight_per_force", weight_per_force, positive)
    mm, ss, qq = np.meshgrid(m, s, q, indexing="ij")
    out = slip_angle(
        qq, mm, 1.0, ss, radius, model, load_angle=load_angle, n_points=n_points, on_fail="nan"
    )
    return np.asarray(out, dtype=np.float64)
