"""The rigorous force-closure test and ε against independent oracles: SciPy Qhull and HiGHS.

Oracles, on the unit-scaled wrenches (force closure only depends on directions):

* Qhull: the closure margin is ``min(-hull.equations[:, -1])`` (distance of the origin to the
  nearest facet, negative if it is outside); a QhullError (flat set) means not FC.
* HiGHS: ``max t`` s.t. ``Uᵀλ = 0, Σλ = 1, λ ≥ t`` with a rank check (lp_maxt of
  force_closure_baselines.md); FC iff rank = d and ``t* > 0``.

The kernel says FC iff margin > FC_TOL. Any disagreement outside the band
``|margin − FC_TOL| ≤ BAND`` (Qhull) or ``|margin| ≤ LP_BAND`` (HiGHS, whose own tolerances are
~1e-7) fails. ε is compared with Qhull's facet offsets on the raw wrenches.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import linprog
from scipy.spatial import ConvexHull, QhullError

import softgrasp_rs as sg

BAND = 1e-10
# Rounding of a hull facet's offset on unit-length wrenches (a few ulps of 1).
ROUNDING = 1e-15
LP_BAND = 1e-6


def unit_rows(w: np.ndarray) -> np.ndarray:
    n = np.linalg.norm(w, axis=1)
    return w[n > 0] / n[n > 0, None]


def qhull_depth(w: np.ndarray) -> float:
    """Min facet distance of the origin (negative outside); -inf for flat or tiny sets."""
    if len(w) <= w.shape[1]:
        return -np.inf
    try:
        hull = ConvexHull(w)
    except QhullError:
        return -np.inf
    return float(np.min(-hull.equations[:, -1]))


def qhull_margin(w: np.ndarray) -> float:
    return qhull_depth(unit_rows(w))


def highs_fc(w: np.ndarray) -> bool:
    return lp_maxt_fc(unit_rows(w))


def lp_maxt_fc(u: np.ndarray) -> bool:
    """lp_maxt of force_closure_baselines.md on the rows ``u``: FC iff they have full rank and
    ``max t`` s.t. ``Uᵀλ = 0, 1ᵀλ = 1, λ ≥ t`` is positive (HiGHS)."""
    k, d = u.shape
    if k == 0 or np.linalg.matrix_rank(u) < d:
        return False
    # Variables (ν_1..ν_k, t) with λ = ν + t: Uᵀν + t Uᵀ1 = 0, 1ᵀν + k t = 1, ν ≥ 0, t free.
    a_eq = np.zeros((d + 1, k + 1))
    a_eq[:d, :k] = u.T
    a_eq[:d, k] = u.sum(axis=0)
    a_eq[d, :k] = 1.0
    a_eq[d, k] = k
    b_eq = np.zeros(d + 1)
    b_eq[d] = 1.0
    c = np.zeros(k + 1)
    c[k] = -1.0
    bounds = [(0, None)] * k + [(None, None)]
    res = linprog(c, A_eq=a_eq, b_eq=b_eq, bounds=bounds, method="highs")
    return bool(res.status == 0 and -res.fun > 1e-9)


def random_sets(rng: np.random.Generator, d: int, n_sets: int) -> list[np.ndarray]:
    """Random wrench sets, FC and not, including degenerate ones."""
    lo = d + 1
    sets = []
    for i in range(n_sets):
        m = int(rng.integers(lo, 4 * lo))
        kind = i % 8
        w = rng.normal(size=(m, d))
        if kind == 1:  # biased: often one-sided
            w[:, 0] += rng.uniform(0.5, 2.0)
        elif kind == 2:  # rank-deficient: in a hyperplane through the origin
            q, _ = np.linalg.qr(rng.normal(size=(d, d)))
            w = (w[:, : d - 1] @ q[:, : d - 1].T).copy()
        elif kind == 3:  # one-sided in a random direction
            v = rng.normal(size=d)
            w = w - np.outer(w @ v, v) / (v @ v) + np.outer(np.abs(w @ v), v) / (v @ v)
        elif kind == 4:  # duplicates and zero rows
            w = np.vstack([w, w[: m // 2], np.zeros((2, d))])
        elif kind == 5:  # wildly different per-wrench scales
            w = w * 10.0 ** rng.uniform(-6, 6, size=(m, 1))
        elif kind == 6:  # coplanar with one point off the plane on each side (thin)
            q, _ = np.linalg.qr(rng.normal(size=(d, d)))
            w = w[:, : d - 1] @ q[:, : d - 1].T
            w = np.vstack([w, 1e-3 * q[:, d - 1], -1e-3 * q[:, d - 1]])
        sets.append(w)
    return sets


def patch_sets(rng: np.random.Generator, d: int, n_sets: int) -> list[np.ndarray]:
    """Wrench sets of 2–3 contact patches: each patch's wrenches lie on a ``d // 2``-flat up to
    a thickness of 1e-14..1e-11 (as the generators of one elastic patch do), so a new hull
    vertex is within rounding of many facets' planes at once."""
    flat = d // 2
    sets = []
    for _ in range(n_sets):
        rows = []
        for _ in range(int(rng.integers(2, 4))):
            per = int(rng.integers(d, 2 * d))
            q, _ = np.linalg.qr(rng.normal(size=(d, d)))
            inside = rng.normal(size=(per, flat)) @ q[:, :flat].T
            thick = 10.0 ** rng.uniform(-14, -11) * rng.normal(size=(per, d - flat))
            rows.append(0.05 * rng.normal(size=d) + inside + thick @ q[:, flat:].T)
        sets.append(np.vstack(rows))
    return sets


def bipyramid(d: int, t: float) -> np.ndarray:
    """Unit wrenches with the origin exactly t above the bottom facet (closure margin t)."""
    r = np.sqrt(1 - t * t)
    rows = []
    for j in range(d - 1):
        for s in (-1.0, 1.0):
            v = np.zeros(d)
            v[j] = s * r
            v[-1] = -t
            rows.append(v)
    apex = np.zeros(d)
    apex[-1] = 1.0
    rows.append(apex)
    return np.array(rows)


@pytest.mark.parametrize("d", [3, 6])
def test_force_closure_agrees_with_qhull(d: int) -> None:
    rng = np.random.default_rng(10 + d)
    checked = fc_count = 0
    for w in random_sets(rng, d, 400):
        m = qhull_margin(w)
        fc = sg.force_closure(w)
        if abs(m - sg.FC_TOL) > BAND:
            assert fc == (m > sg.FC_TOL), (m, w)
            checked += 1
            fc_count += fc
        # The kernel's margin is the same quantity.
        margin = sg.closure_margin(w)
        if m > 0:
            assert margin == pytest.approx(m, abs=1e-9)
        elif m < -ROUNDING:
            assert margin == 0.0
        else:
            # The origin on the boundary (Qhull's own value is ±1e-17 rounding): the margin is 0
            # up to the rounding of unit wrenches, never near FC_TOL.
            assert 0.0 <= margin <= ROUNDING, (m, margin)
    assert checked >= 390
    assert 0.15 * checked < fc_count < 0.85 * checked, fc_count


@pytest.mark.parametrize("d", [3, 6])
def test_force_closure_agrees_with_highs(d: int) -> None:
    rng = np.random.default_rng(20 + d)
    checked = 0
    for w in random_sets(rng, d, 160):
        m = qhull_margin(w)
        if abs(m) > LP_BAND:
            assert sg.force_closure(w) == highs_fc(w), (m, w)
            checked += 1
    assert checked >= 150


@pytest.mark.parametrize("d", [3, 6])
def test_epsilon_agrees_with_qhull_facet_offsets(d: int) -> None:
    rng = np.random.default_rng(30 + d)
    n_fc = 0
    for w in random_sets(rng, d, 300):
        eps = sg.epsilon_quality(w)
        if sg.force_closure(w):
            n_fc += 1
            # Exact to the rounding of the largest wrench, also when sizes span 12 decades.
            scale = np.max(np.linalg.norm(w, axis=1))
            assert eps == pytest.approx(qhull_depth(w), abs=1e-14 * scale, rel=1e-9)
        else:
            assert eps == 0.0
    assert n_fc > 50


def ducks_patch_sets() -> dict[str, np.ndarray]:
    """The wrench sets of ``patch_sets_duck.txt`` (see its header), by name."""
    return read_sets("patch_sets_duck.txt")


def read_sets(name: str) -> dict[str, np.ndarray]:
    """Named wrench sets of a fixture file next to this one (format: see its header)."""
    sets: dict[str, list[list[float]]] = {}
    path = Path(__file__).with_name(name)
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.startswith("set "):
            rows = sets.setdefault(line[4:], [])
        elif line and not line.startswith("#"):
            rows.append([float(x) for x in line.split()])
    return {k: np.array(v) for k, v in sets.items()}


def test_epsilon_of_the_ducks_patch_sets_is_qhulls_in_both_frames() -> None:
    """Two elastic-patch grasps of the duck whose ε was 1.3 % and 15 % low after a change of
    frame: the expanding polytope's visibility threshold let a new facet cut into the hull."""
    sets = ducks_patch_sets()
    assert len(sets) == 4
    for name, w in sets.items():
        assert w.shape == (20, 6)
        assert sg.force_closure(w), name
        assert sg.epsilon_quality(w) == pytest.approx(qhull_depth(w), rel=1e-12), name
    for g in (57, 178):
        base, moved = sets[f"grasp{g}_base"], sets[f"grasp{g}_moved"]
        assert sg.epsilon_quality(moved) == pytest.approx(sg.epsilon_quality(base), rel=1e-12)


def test_epsilon_of_patch_sets_with_a_degenerate_first_hull_step_is_qhulls() -> None:
    """Two near-flat patch sets (soak seeds 1711 and 1891) in force closure whose ε was 0: the
    support point of an early hull step's closest facet could not be coned to its horizon."""
    sets = read_sets("patch_sets_degenerate.txt")
    assert sorted(sets) == ["rng1711_2", "rng1891_15"]
    for name, w in sets.items():
        assert qhull_margin(w) > 1e-3, name
        assert sg.force_closure(w), name
        q = qhull_depth(w)
        assert q > 1e-3, name
        assert sg.epsilon_quality(w) == pytest.approx(q, rel=1e-12), name


@pytest.mark.parametrize("d", [3, 6])
def test_epsilon_of_near_flat_patch_sets_agrees_with_qhull(d: int) -> None:
    rng = np.random.default_rng(40 + d)
    n_fc = 0
    for w in patch_sets(rng, d, 400):
        if qhull_margin(w) > 1e-8:  # clearly in force closure
            n_fc += 1
            scale = np.max(np.linalg.norm(w, axis=1))
            assert sg.epsilon_quality(w) == pytest.approx(qhull_depth(w), abs=1e-12 * scale)
    assert n_fc > 100


def exact_planar_epsilon(w: np.ndarray) -> float:
    """ε of a small planar set in exact rational arithmetic: every triple whose plane has all
    points on one side is a hull facet; ε is the smallest facet distance (0 if the origin is
    not strictly inside)."""
    from decimal import Decimal, localcontext
    from fractions import Fraction
    from itertools import combinations

    p = [[Fraction(float(x)) for x in row] for row in w]
    best = None
    for i, j, k in combinations(range(len(p)), 3):
        u = [p[j][t] - p[i][t] for t in range(3)]
        v = [p[k][t] - p[i][t] for t in range(3)]
        n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
        if not any(n):
            continue
        off = sum(n[t] * p[i][t] for t in range(3))
        sides = [sum(n[t] * q[t] for t in range(3)) - off for q in p]
        if all(x <= 0 for x in sides) or all(x >= 0 for x in sides):
            if off == 0 or (off > 0) != all(x <= 0 for x in sides):
                return 0.0  # the origin on or beyond this facet
            d2 = off * off / sum(x * x for x in n)
            best = d2 if best is None else min(best, d2)
    if best is None:
        return 0.0
    with localcontext() as ctx:
        ctx.prec = 40
        return float((Decimal(best.numerator) / Decimal(best.denominator)).sqrt())


def test_epsilon_of_wrenches_spanning_twelve_decades_is_exact_to_rounding() -> None:
    # A triangle with a far vertex: the kernel used to cross two long, nearly parallel edges
    # and lost up to 12 % of ε (issue found by comparing with exact arithmetic).
    rng = np.random.default_rng(77)
    checked = 0
    for _ in range(120):
        m = int(rng.integers(4, 9))
        w = rng.normal(size=(m, 3)) * 10.0 ** rng.uniform(-6, 6, size=(m, 1))
        exact = exact_planar_epsilon(w)
        scale = np.max(np.linalg.norm(w, axis=1))
        if qhull_margin(w) > 1e-8:  # clearly in force closure
            checked += 1
            assert sg.epsilon_quality(w) == pytest.approx(exact, abs=1e-15 * scale, rel=1e-9)
    assert checked >= 15


def test_batch_matches_single_calls() -> None:
    rng = np.random.default_rng(5)
    batch = rng.normal(size=(300, 12, 3))
    batch[::3, :, 0] += 1.5
    fc = sg.force_closure_batch(batch)
    eps = sg.epsilon_quality_batch(batch)
    margin = sg.closure_margin_batch(batch)
    assert fc.dtype == np.bool_ and fc.shape == (300,)
    assert list(fc) == [sg.force_closure(w) for w in batch]
    assert np.array_equal(eps, [sg.epsilon_quality(w) for w in batch])
    assert np.array_equal(margin, [sg.closure_margin(w) for w in batch])
    assert 0 < fc.sum() < 300


@pytest.mark.parametrize("d", [3, 6])
def test_boundary_band(d: int) -> None:
    tol = sg.FC_TOL
    assert not sg.force_closure(bipyramid(d, 0.0)), "origin exactly on a facet"
    assert sg.epsilon_quality(bipyramid(d, 0.0)) == 0.0
    assert not sg.force_closure(bipyramid(d, -1e-12))
    assert not sg.force_closure(bipyramid(d, 0.5 * tol))
    assert sg.force_closure(bipyramid(d, 1.01 * tol))
    assert sg.force_closure(bipyramid(d, 2 * tol))
    for t in (1e-8, 1e-5, 0.01):
        assert sg.closure_margin(bipyramid(d, t)) == pytest.approx(t, abs=1e-13)
        assert qhull_margin(bipyramid(d, t)) == pytest.approx(t, abs=1e-12)


def p1_wrenches(theta: float, mu: float, radius: float = 3.0) -> np.ndarray:
    """Two point contacts at ±θ (force_closure_baselines.md P1), 2 edges each."""
    return arc_wrenches(theta, mu, 0.0, 1, radius)


def arc_wrenches(theta: float, mu: float, s: float, n: int, radius: float = 3.0) -> np.ndarray:
    """P2 of force_closure_baselines.md: arcs of length s centred at θ, n samples incl. ends."""
    half = s / (2 * radius)
    a = np.linspace(theta - half, theta + half, n) if n > 1 else np.array([theta])
    rows = []
    for side in (-1.0, 1.0):
        p = radius * np.stack([side * np.cos(a), np.sin(a)], axis=1)
        nrm = -p / radius
        t = np.stack([-nrm[:, 1], nrm[:, 0]], axis=1)
        for sign in (-1.0, 1.0):
            f = nrm + sign * mu * t
            rows.append(np.column_stack([f, p[:, 0] * f[:, 1] - p[:, 1] * f[:, 0]]))
    return np.vstack(rows)


def test_epsilon_of_a_planar_patch_set_with_a_sliver_is_exact() -> None:
    """A near-flat planar set (soak seed 707) whose new hull vertex was within rounding of a
    ridge: the triangle's plane through its vertices cut the hull, and ε came out 0."""
    w = patch_sets(np.random.default_rng(1707), 3, 20)[10]
    assert w.shape == (14, 3) and sg.force_closure(w)
    assert sg.epsilon_quality(w) == pytest.approx(exact_planar_epsilon(w), rel=1e-12)


def test_two_point_contacts_match_nguyen_and_qhull() -> None:
    r = 3.0
    for theta in np.linspace(0.02, 1.5, 25):
        for mu in np.linspace(0.05, 1.5, 20):
            w = p1_wrenches(theta, mu, r)
            p1 = (-r * np.cos(theta), r * np.sin(theta))
            p2 = (r * np.cos(theta), r * np.sin(theta))
            ng = sg.nguyen_two_contacts(
                p1, (-p1[0] / r, -p1[1] / r), p2, (-p2[0] / r, -p2[1] / r), mu
            )
            assert ng == (theta < np.arctan(mu))
            assert sg.force_closure(w) == ng == (qhull_margin(w) > sg.FC_TOL)


def test_set_of_cones_matches_the_bottom_point_closed_form() -> None:
    """FC ⇔ θ − s/2R < atan μ (thesis eq. 22; force_closure_baselines.md §3 P2)."""
    r = 3.0
    disagreements = 0
    for theta in np.linspace(0.02, 1.5, 16):
        for mu in np.linspace(0.05, 1.5, 10):
            for s in (0.25, 1.0, 4.0):
                closed = theta - s / (2 * r) < np.arctan(mu)
                if abs(theta - s / (2 * r) - np.arctan(mu)) < 1e-6:
                    continue
                disagreements += sg.force_closure(arc_wrenches(theta, mu, s, 8, r)) != closed
    assert disagreements == 0


def p3_wrenches(
    theta: float, mu: float, radius: float = 3.0, tip: float = 0.5, edges: int = 8, *, soft: bool
) -> np.ndarray:
    """P3 of force_closure_baselines.md: two contacts at ±θ in the z = 0 section of a cylinder
    of radius R, friction pyramids of ``edges`` edges (rows ``(f, p × f)``); ``soft`` adds the
    torsion wrenches ``±γn``, γ = π tip² μ, after them."""
    hard, torsion = [], []
    z = np.array([0.0, 0.0, 1.0])
    for side in (-1.0, 1.0):
        p = np.array([side * radius * np.cos(theta), radius * np.sin(theta), 0.0])
        n = -p / radius
        b = np.cross(n, z)
        for j in range(edges):
            phi = 2 * np.pi * j / edges
            f = n + mu * (np.cos(phi) * z + np.sin(phi) * b)
            hard.append(np.concatenate([f, np.cross(p, f)]))
        gamma = np.pi * tip**2 * mu
        torsion += [np.concatenate([np.zeros(3), s * gamma * n]) for s in (-1.0, 1.0)]
    return np.array(hard + torsion if soft else hard)


def test_spatial_soft_contacts_p3() -> None:
    """Hard point contacts in 3-D are never FC (rank 5); soft ones are iff θ < atan μ."""
    for theta in np.linspace(0.05, 1.4, 12):
        for mu in np.linspace(0.1, 1.4, 8):
            hard_w = p3_wrenches(theta, mu, soft=False)
            soft_w = p3_wrenches(theta, mu, soft=True)
            assert not sg.force_closure(hard_w)
            if abs(theta - np.arctan(mu)) > 1e-6:
                assert sg.force_closure(soft_w) == (theta < np.arctan(mu))
                assert sg.force_closure(soft_w) == (qhull_margin(soft_w) > sg.FC_TOL)


def test_kernel_agrees_with_the_reference_hull_test() -> None:
    from softgrasp_rs.reference import force_closure_hull

    rng = np.random.default_rng(7)
    checked_wide = 0
    for i, w in enumerate(random_sets(rng, 3, 80)):
        # Both normalise each wrench on its own, so sizes spanning 12 decades (kind 5) are in
        # scope too.
        m = qhull_margin(w)
        if abs(m) > 1e-6:
            assert sg.force_closure(w) == force_closure_hull(w), (i, m)
            checked_wide += i % 8 == 5
    assert checked_wide >= 8


def test_reference_hull_test_is_scale_free() -> None:
    """Rescaling single wrenches by 1e-150..1e150 never changes the reference's answer."""
    from softgrasp_rs.reference import force_closure_hull

    rng = np.random.default_rng(8)
    n_fc = 0
    for w in random_sets(rng, 3, 40):
        m = qhull_margin(w)
        if abs(m) <= 1e-6:
            continue
        fc = force_closure_hull(w)
        assert fc == (m > 0)
        scaled = w * 10.0 ** rng.uniform(-150, 150, size=(len(w), 1))
        assert force_closure_hull(scaled) == fc
        n_fc += fc
    assert n_fc >= 5


@pytest.mark.parametrize("mu", [0.2, 0.7, 1.2])
def test_boundary_resolution_on_the_thesis_geometry(mu: float) -> None:
    """θ = θ_max ∓ 1e-7 rad is decided correctly for P1 and P2 (every N); θ_max itself is not FC."""
    r, d = 3.0, 1e-7
    a = np.arctan(mu)
    assert sg.force_closure(p1_wrenches(a - d, mu, r))
    assert not sg.force_closure(p1_wrenches(a + d, mu, r))
    assert not sg.force_closure(p1_wrenches(a, mu, r))
    for n in (8, 32, 128):
        tb = a + 1.0 / (2 * r)
        assert sg.force_closure(arc_wrenches(tb - d, mu, 1.0, n, r))
        assert not sg.force_closure(arc_wrenches(tb + d, mu, 1.0, n, r))
