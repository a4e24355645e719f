"""The elastic patch on the thesis's symmetric cylinder grasp: the closed forms (E1)–(E8) of
``softgrasp_rs.reference.elastic`` (docs/elastic-patch.md) against

- an independent oracle: HiGHS (``scipy.optimize.linprog``) on the planar limit set, one
  pressure magnitude per finger and per-point friction ``|f_k| ≤ μ P w_k``, written here
  from positions, normals and tangents (no use of the derivation's reductions);
- the kernel's general 3-D API on ``Object.cylinder`` with ``model="elastic_patch"``
  (``grasp_wrenches`` + ``force_closure`` bisected on θ, ``squeeze_forces``), and its planar
  prescribed-pressure force model (``min_normal_force``/``slip_angle``, ``"set_of_cones"``).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import softgrasp_rs as sg
from softgrasp_rs import sim
from softgrasp_rs.reference import elastic as el

linprog = pytest.importorskip("scipy.optimize").linprog

R = 3.0  # cm, the thesis's cylinder
W = 0.2502  # N, 25.5 g
#: (μ, s in cm): the thesis's soft fingertips (tables 3–4) and a patch 3× the 15A one
GRASPS = [(0.8310, 0.399), (1.1509, 0.634), (1.1509, 3 * 0.634), (0.3, 0.5)]


# -- the oracle ---------------------------------------------------------------------------


def _fingers(theta, offsets):
    """Per finger (right, left): points, inward normals, tangents, axis; the left finger is
    the right one mirrored in x (its arc at polar angles π − θ − φ)."""
    out = []
    for ang, axis in (
        (theta + offsets, -np.array([math.cos(theta), math.sin(theta)])),
        (math.pi - theta - offsets, np.array([math.cos(theta), -math.sin(theta)])),
    ):
        p = R * np.stack([np.cos(ang), np.sin(ang)], axis=1)
        n = -p / R
        t = np.stack([-n[:, 1], n[:, 0]], axis=1)
        out.append((p, n, t, axis))
    return out


def _cross(p, f):
    return p[:, 0] * f[:, 1] - p[:, 1] * f[:, 0]


def _lp_rows(theta, mu, offsets, weights):
    """Variables x = (P1, P2, f1[k], f2[k], t). Returns (A_eq force/torque rows of the
    fingers, per-finger axial rows, A_ub friction rows)."""
    k = offsets.size
    nv = 2 + 2 * k + 1
    eq = np.zeros((3, nv))
    axial = np.zeros((2, nv))
    ub = []
    for i, (p, n, t, axis) in enumerate(_fingers(theta, offsets)):
        # normal part: P_i Σ w n (force), Σ w p × n (torque); friction: f t, p × t
        eq[:2, i] = weights @ n
        eq[2, i] = weights @ _cross(p, n)
        cols = slice(2 + i * k, 2 + (i + 1) * k)
        eq[:2, cols] = t.T
        eq[2, cols] = _cross(p, t)
        axial[i, i] = axis @ (weights @ n)
        axial[i, cols] = t @ axis
        for j in range(k):  # |f_j| ≤ μ P_i w_j
            for sign in (1.0, -1.0):
                row = np.zeros(nv)
                row[2 + i * k + j] = sign
                row[i] = -mu * weights[j]
                ub.append(row)
    return eq, axial, np.array(ub)


def _bounds(k):
    return [(0, None)] * 2 + [(None, None)] * (2 * k) + [(None, None)]


def oracle_closed(theta, mu, offsets, weights) -> bool:
    """Force closure: some zero-load equilibrium strictly inside both contacts' limit sets
    (P_i ≥ s, |f_j| ≤ μ P_i w_j − s w_j, max s > 0), and the contacts' wrenches span the
    plane (rank 3)."""
    k = offsets.size
    eq, _, ub = _lp_rows(theta, mu, offsets, weights)
    wj = np.tile(np.repeat(weights, 2), 2)
    ub[:, -1] = wj  # ... + s w_j ≤ 0
    extra = np.zeros((3, eq.shape[1]))
    extra[0, 0] = extra[1, 1] = -1.0  # s − P_i ≤ 0
    extra[:2, -1] = 1.0
    extra[2, :2] = 1.0  # P1 + P2 ≤ 2
    c = np.zeros(eq.shape[1])
    c[-1] = -1.0
    bounds = _bounds(k)
    bounds[-1] = (None, 1.0)
    res = linprog(
        c, A_ub=np.vstack([ub, extra]), b_ub=np.r_[np.zeros(len(ub)), 0.0, 0.0, 2.0],
        A_eq=eq, b_eq=np.zeros(3), bounds=bounds, method="highs",
    )  # fmt: skip
    assert res.status == 0, res.message
    return -res.fun > 1e-9 and np.linalg.matrix_rank(eq[:, :-1], tol=1e-9) == 3


def oracle_theta_max(mu, offsets, weights, steps=40) -> float:
    lo, hi = 0.0, 0.5 * math.pi - float(offsets.max()) - 1e-12
    assert oracle_closed(lo, mu, offsets, weights)
    if oracle_closed(hi, mu, offsets, weights):
        return hi
    for _ in range(steps):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if oracle_closed(mid, mu, offsets, weights) else (lo, mid)
    return lo


def oracle_holding(theta, mu, offsets, weights, weight, objective):
    """Least holding forces under a weight (down): ``objective="squeeze"`` minimises the
    larger axial squeeze (the thesis's N), ``"pressure"`` the total pressure P1 + P2.
    Returns (value per finger, P per finger)."""
    k = offsets.size
    eq, axial, ub = _lp_rows(theta, mu, offsets, weights)
    c = np.zeros(eq.shape[1])
    a_ub, b_ub = ub, np.zeros(len(ub))
    if objective == "squeeze":
        c[-1] = 1.0
        ax = axial.copy()
        ax[:, -1] = -1.0
        a_ub, b_ub = np.vstack([ub, ax]), np.r_[b_ub, 0.0, 0.0]
    else:
        c[:2] = 0.5
    res = linprog(
        c, A_ub=a_ub, b_ub=b_ub, A_eq=eq, b_eq=np.array([0.0, weight, 0.0]),
        bounds=_bounds(k), method="highs",
    )  # fmt: skip
    if res.status == 2:
        return math.inf, (math.inf, math.inf)
    assert res.status == 0, res.message
    return float(res.fun), (float(res.x[0]), float(res.x[1]))


# -- the closed forms against the oracle ---------------------------------------------------


@pytest.mark.parametrize("profile", el.ELASTIC_PROFILES)
def test_cos_moment_closed_forms_are_the_profiles_integrals(profile):
    for beta in (1e-4, 0.05, 0.2, 0.7, 1.3):
        phi, w = el.arc_profile(profile, beta, 400001)  # the integrals by the trapezoid rule
        c1 = np.trapezoid(w * np.cos(phi), phi) / np.trapezoid(w, phi)
        np.testing.assert_allclose(el.cos_moment(profile, beta), c1, rtol=1e-8)
    assert float(el.cos_moment(profile, 0.0)) == 1.0


@pytest.mark.parametrize("profile", el.ELASTIC_PROFILES)
@pytest.mark.parametrize(("mu", "s"), GRASPS)
def test_theta_max_is_atan_mu_by_the_highs_oracle(profile, mu, s):
    """(E3): closed just below atan μ, open just above it — for every profile and for patches
    3× the thesis's, where eq. 22 would add up to 18°."""
    beta = s / (2 * R)
    offsets, weights = el.arc_profile(profile, beta, 21)
    theta = float(el.elastic_theta_max(mu, s, R))
    assert theta == pytest.approx(math.atan(mu), abs=1e-15)
    assert theta < math.atan(mu) + beta  # eq. 22 is strictly wider
    assert oracle_closed(theta - 1e-6, mu, offsets, weights)
    assert not oracle_closed(theta + 1e-6, mu, offsets, weights)


def test_theta_max_bisected_on_the_oracle():
    for profile, (mu, s) in [("uniform", GRASPS[0]), ("hertz", GRASPS[2])]:
        offsets, weights = el.arc_profile(profile, s / (2 * R), 15)
        got = oracle_theta_max(mu, offsets, weights)
        # the LP calls s* > 1e-9 closed: ~3e-8 rad short of the limit
        assert got == pytest.approx(float(el.elastic_theta_max(mu, s, R)), abs=1e-7)


def test_theta_max_is_capped_where_the_arcs_meet():
    mu, s = 6.0, 3.0  # atan μ = 80.5° > 90° − s/2R = 61.4°
    offsets, weights = el.arc_profile("uniform", s / (2 * R), 15)
    cap = 0.5 * math.pi - s / (2 * R)
    assert float(el.elastic_theta_max(mu, s, R)) == pytest.approx(cap)
    assert oracle_closed(cap - 1e-6, mu, offsets, weights)


def test_an_asymmetric_profile_turns_the_cone_to_its_pressure_resultant():
    """(E3) in general: θ_max = atan μ − atan(m1/c1), here with more pressure on the top."""
    beta, mu = 0.25, 0.9
    offsets = np.linspace(-beta, beta, 15)
    weights = np.exp(3 * offsets / beta)
    weights /= weights.sum()
    want = el.elastic_theta_max_profile(mu, offsets, weights)
    m1 = weights @ np.sin(offsets)
    assert m1 > 0 and want < math.atan(mu) - 0.05
    assert oracle_theta_max(mu, offsets, weights) == pytest.approx(want, abs=1e-7)


@pytest.mark.parametrize("profile", el.ELASTIC_PROFILES)
@pytest.mark.parametrize(("mu", "s"), GRASPS)
def test_least_forces_against_the_highs_oracle(profile, mu, s):
    """(E4) the least total pressure and (E5) the least squeeze = eq. 30, both fingers
    equal, at angles up to near θ_max."""
    beta = s / (2 * R)
    offsets, weights = el.arc_profile(profile, beta, 21)
    c1 = float(weights @ np.cos(offsets))
    for theta in (-0.2, 0.0, 0.5 * math.atan(mu), math.atan(mu) - 0.05):
        assert bool(el.elastic_closed_form_holds(mu, theta, s, R))
        n, _ = oracle_holding(theta, mu, offsets, weights, W, "squeeze")
        p, per = oracle_holding(theta, mu, offsets, weights, W, "pressure")
        assert n == pytest.approx(float(el.elastic_squeeze_force(W, mu, theta, s, R)), rel=1e-9)
        assert n == pytest.approx(W / (2 * (mu * math.cos(theta) - math.sin(theta))), rel=1e-9)
        assert p == pytest.approx(float(el.elastic_min_pressure(W, mu, theta, c1)), rel=1e-9)
        assert per[0] == pytest.approx(per[1], rel=1e-6)
    # beyond θ_max nothing holds the weight
    assert oracle_holding(math.atan(mu) + 0.01, mu, offsets, weights, W, "squeeze")[0] == math.inf
    assert float(el.elastic_min_pressure(W, mu, math.atan(mu) + 0.01, c1)) == math.inf


def test_outside_e6_the_profile_solution_matches_the_oracle():
    """(E7): a large patch and large μ, where turning the top points' friction down lowers
    the squeeze below eq. 30."""
    mu, beta, theta = 3.0, 0.4, 0.05
    s = 2 * R * beta
    assert not bool(el.elastic_closed_form_holds(mu, theta, s, R))
    with pytest.raises(ValueError, match="E5"):
        el.elastic_squeeze_force(W, mu, theta, s, R)
    for profile in el.ELASTIC_PROFILES:
        offsets, weights = el.arc_profile(profile, beta, 31)
        want = el.elastic_squeeze_force_profile(W, mu, theta, offsets, weights)
        got, _ = oracle_holding(theta, mu, offsets, weights, W, "squeeze")
        assert got == pytest.approx(want, rel=1e-9)
        assert want < W / (2 * (mu * math.cos(theta) - math.sin(theta))) * (1 - 1e-3)


def test_the_profile_solution_is_eq_30_inside_e6():
    offsets, weights = el.arc_profile("hertz", 0.1, 41)
    got = el.elastic_squeeze_force_profile(W, 0.831, 0.3, offsets, weights)
    assert got == pytest.approx(float(el.elastic_squeeze_force(W, 0.831, 0.3, 0.6, R)), rel=1e-12)


def test_slip_angle_inverts_the_squeeze():
    """(E8): the squeeze at the slip angle is the squeeze given; the oracle holds just below
    it with that squeeze and not just above."""
    mu, s, n = 0.831, 0.399, 0.316
    theta = float(el.elastic_slip_angle(W, mu, n))
    assert float(el.elastic_squeeze_force(W, mu, theta, s, R)) == pytest.approx(n, rel=1e-12)
    offsets, weights = el.arc_profile("uniform", s / (2 * R), 21)
    assert oracle_holding(theta - 1e-4, mu, offsets, weights, W, "squeeze")[0] < n
    assert oracle_holding(theta + 1e-4, mu, offsets, weights, W, "squeeze")[0] > n
    assert math.isnan(float(el.elastic_slip_angle(10.0, mu, 0.1)))


# -- the kernel ---------------------------------------------------------------------------


def _kernel_theta_max(obj, tip, mu, depth, steps=40):
    def closed(theta: float) -> bool:
        poses = sim.cylinder_poses(theta, R, 1.0)
        w = sg.grasp_wrenches(obj, tip, poses, depth, mu, model="elastic_patch", edges=8)
        return bool(sg.force_closure(w))

    lo, hi = 0.0, 1.4
    assert closed(lo)
    for _ in range(steps):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if closed(mid) else (lo, mid)
    return lo


def _patch_profile(obj, tip, theta, depth):
    """The kernel's patch on the cylinder as a planar profile: each sample's polar offset
    from the arc centre and its weight (the patch's spread along the axis carries no
    planar wrench)."""
    p = sg.contact_patch(obj, tip, sim.cylinder_poses(theta, R, 1.0)[0], depth)
    pts, w = np.asarray(p.points), np.asarray(p.weights)
    return np.arctan2(pts[:, 1], pts[:, 0]) - theta, w, p


@pytest.mark.parametrize("profile", el.ELASTIC_PROFILES)
def test_kernel_elastic_patch_theta_max_on_the_cylinder(profile):
    """The kernel's 3-D elastic patch (grasp_wrenches + force_closure, bisection on θ) on
    Object.cylinder: θ_max = atan μ, although its patch reaches β = 7.3° about the centre."""
    obj, tip = sg.Object.cylinder(R, 5.0), sg.Fingertip.ball(1.0, profile)
    for mu in (0.8310, 1.1509):
        offsets, _, _ = _patch_profile(obj, tip, math.atan(mu), 0.1)
        assert offsets.max() > math.radians(7)
        got = _kernel_theta_max(obj, tip, mu, 0.1)
        arc = 2 * R * float(offsets.max())
        assert got == pytest.approx(float(el.elastic_theta_max(mu, arc, R)), abs=1e-6)


@pytest.mark.parametrize("profile", el.ELASTIC_PROFILES)
def test_kernel_squeeze_forces_on_the_cylinder(profile):
    """The kernel's least squeeze_forces (min Σλ: total pressure) on Object.cylinder under
    gravity −y: (E4) with the patch's c1, and the HiGHS oracle on the same patch samples."""
    obj, tip = sg.Object.cylinder(R, 5.0), sg.Fingertip.ball(1.0, profile)
    for mu, theta in ((0.8310, math.radians(17.2)), (1.1509, math.radians(24.5))):
        poses = sim.cylinder_poses(theta, R, 1.0)
        sq = sg.squeeze_forces(
            obj, tip, poses, 0.1, mu, weight=W, gravity=(0, -1, 0), model="elastic_patch"
        )
        assert sq is not None
        offsets, weights, patch = _patch_profile(obj, tip, theta, 0.1)
        c1 = float(np.linalg.norm(np.asarray(patch.weights) @ np.asarray(patch.normals)))
        assert c1 == pytest.approx(weights @ np.cos(offsets), rel=1e-9)
        want = float(el.elastic_min_pressure(W, mu, theta, c1))
        np.testing.assert_allclose(sq.per_finger, [want, want], rtol=1e-7)
        keep = weights > 0
        oracle, _ = oracle_holding(theta, mu, offsets[keep], weights[keep], W, "pressure")
        assert oracle == pytest.approx(want, rel=1e-9)


@pytest.mark.parametrize("model", ["set_of_cones", "set_of_cones_hertz", "set_of_cones_winkler"])
def test_kernel_planar_prescribed_pressure_is_the_elastic_patch(model):
    """The planar force models with prescribed pressure are the elastic patch in 2-D: their
    least squeeze and slip angle are (E5) and (E8) at the thesis's grasps."""
    for mu, s in GRASPS[:3]:
        for theta in (0.1, 0.3, 0.6):
            got = float(sg.min_normal_force(W, mu, theta, s, R, model))
            want = float(el.elastic_squeeze_force(W, mu, theta, s, R))
            assert got == pytest.approx(want, rel=1e-9)
        for n in (0.2, 0.316):
            got = float(sg.slip_angle(W, mu, n, s, R, model))
            assert got == pytest.approx(float(el.elastic_slip_angle(W, mu, n)), abs=1e-9)


def test_bad_input_is_a_clear_error():
    with pytest.raises(ValueError, match="arc_length"):
        el.elastic_theta_max(0.5, 10.0, R)
    with pytest.raises(ValueError, match="mu"):
        el.elastic_theta_max(-0.5, 0.4, R)
    with pytest.raises(ValueError, match="unknown profile"):
        el.cos_moment("gauss", 0.1)
    with pytest.raises(ValueError, match="one length"):
        el.elastic_squeeze_force_profile(W, 0.5, 0.1, [0.0, 0.1], [1.0])
    with pytest.raises(ValueError, match="unbounded"):
        o, w = el.arc_profile("uniform", 1.2, 11)
        el.elastic_squeeze_force_profile(W, 3.0, 0.1, o, w)
