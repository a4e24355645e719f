"""The NumPy reference layer (cones, wrenches, closure, patches, θ_max) against the thesis's
printed numbers and against independent oracles (SciPy Qhull, HiGHS linprog, analytic
circle–circle intersection)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from scipy.integrate import quad
from scipy.optimize import linprog
from scipy.spatial import ConvexHull, QhullError

from softgrasp_rs import reference as ref

R = 3.0  # cylinder radius of the thesis, cm
MU = {"PLA": 0.11687, "30A": 0.8310, "15A": 1.1509}  # table 3
ARC_SYMMETRIC = {"30A": 0.399, "15A": 0.634}  # table 4, population mean arc length (cm)
ARC_ASYMMETRIC = {"30A": 0.430, "15A": 0.596}  # table 9, contact arc length (cm)


def deg(x: object) -> float:
    return float(np.degrees(np.asarray(x)))


# ---------------------------------------------------------------- θ_max vs the thesis


@pytest.mark.parametrize(
    ("tip", "centre", "bottom", "top"),
    [("30A", 39.7, 43.5, 35.9), ("15A", 49.0, 55.1, 43.0)],
)
def test_table_8(tip: str, centre: float, bottom: float, top: float) -> None:
    mu, s = MU[tip], ARC_SYMMETRIC[tip]
    assert round(deg(ref.theta_max_centre(mu)), 1) == centre
    assert round(deg(ref.theta_max_bottom(mu, s, R)), 1) == bottom
    assert round(deg(ref.theta_max_top(mu, s, R)), 1) == top


def test_section_7_worked_example() -> None:
    # section 7.2 prints θ_max = atan(1.1509) − 0.63380/(2*3) = 42.96076°
    assert deg(ref.theta_max_top(1.1509, 0.63380, 3.0)) == pytest.approx(42.96076, abs=5e-6)


@pytest.mark.parametrize(
    ("tip", "centre", "bottom"),
    [("PLA", 13.3, None), ("30A", 79.5, 87.7), ("15A", 98.0, 109.4)],
)
def test_table_9_uses_s_over_R(tip: str, centre: float, bottom: float | None) -> None:
    mu = MU[tip]
    assert round(deg(ref.theta_max_asymmetric_centre(mu)), 1) == centre
    if bottom is not None:
        s = ARC_ASYMMETRIC[tip]
        assert round(deg(ref.theta_max_asymmetric_bottom(mu, s, R)), 1) == bottom
        # the symmetric s/2R term would not reproduce table 9
        half = deg(ref.theta_max_asymmetric_centre(mu)) + deg(s / (2 * R))
        assert abs(half - bottom) > 1.0


def test_theta_max_broadcasts() -> None:
    mu = np.array([0.2, 0.5, 1.0])[:, None]
    s = np.array([0.0, 0.3])[None, :]
    radius = np.array([3.0, 2.0])
    for f in (ref.theta_max_top, ref.theta_max_bottom, ref.theta_max_asymmetric_bottom):
        assert f(mu, s, radius).shape == (3, 2)
    assert ref.theta_max_centre(mu).shape == (3, 1)
    np.testing.assert_allclose(
        ref.theta_max_bottom(mu, s, 3.0) - ref.theta_max_top(mu, s, 3.0),
        np.broadcast_to(s / 3, (3, 2)),
    )


@given(mu=st.floats(0.0, 10.0), dmu=st.floats(1e-6, 5.0), s=st.floats(0.0, 2.0))
def test_theta_max_monotone_in_mu(mu: float, dmu: float, s: float) -> None:
    for f in (ref.theta_max_top, ref.theta_max_bottom, ref.theta_max_asymmetric_bottom):
        assert f(mu + dmu, s, R) > f(mu, s, R)
    assert ref.theta_max_centre(mu + dmu) > ref.theta_max_centre(mu)
    assert ref.theta_max_top(mu, s, R) <= ref.theta_max_centre(mu) <= ref.theta_max_bottom(mu, s, R)


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: ref.theta_max_centre(-0.1), "mu.*>= 0"),
        (lambda: ref.theta_max_centre(float("nan")), "mu must be finite"),
        (lambda: ref.theta_max_bottom([0.5, np.inf], 0.1, R), "mu must be finite"),
        (lambda: ref.theta_max_bottom(0.5, 2 * np.pi * R + 1e-9, R), "circumference"),
        (lambda: ref.theta_max_top(0.5, [0.1, 100.0], R), "circumference"),
        (lambda: ref.theta_max_asymmetric_bottom(0.5, 0.1, 0.0), "radius must be > 0"),
        (lambda: ref.theta_max_top(0.5, 0.1, -3.0), "radius must be > 0"),
        (lambda: ref.theta_max_top(0.5, -0.1, 3.0), "arc_length must be >= 0"),
        (lambda: ref.theta_max_asymmetric_centre(float("nan")), "finite"),
    ],
)
def test_theta_max_rejects_bad_input(call, match: str) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ValueError, match=match):
        call()


def test_theta_max_rejects_non_numbers() -> None:
    with pytest.raises(TypeError, match="mu must be real numbers"):
        ref.theta_max_centre("0.5")
    # the full circumference itself is allowed
    assert np.isfinite(ref.theta_max_bottom(0.5, 2 * np.pi * R, R))


# ---------------------------------------------------------------- cones


def test_coulomb_and_table_1_cones() -> None:
    assert ref.coulomb_condition(0.5, 1.0, 0.5)
    assert not ref.coulomb_condition(0.51, 1.0, 0.5)
    assert not ref.coulomb_condition(0.0, -1.0, 0.5)  # a pull is never allowed
    np.testing.assert_array_equal(
        ref.coulomb_condition([-0.4, 0.4, 0.6], 1.0, [0.5]), [True, True, False]
    )
    f = np.array([[0.3, 0.4, 1.0], [0.3, 0.4, 0.99], [0.0, 0.0, -0.1], [0.0, 0.0, 0.0]])
    np.testing.assert_array_equal(ref.in_point_contact_cone(f, 0.5), [True, False, False, True])
    soft = np.array([[0.3, 0.4, 1.0, 0.2], [0.3, 0.4, 1.0, -0.21], [0.0, 0.0, 1.0, 0.0]])
    np.testing.assert_array_equal(ref.in_soft_finger_cone(soft, 0.5, 0.2), [True, False, True])
    np.testing.assert_array_equal(ref.in_frictionless_cone([[1.0], [-1.0]]), [True, False])
    assert ref.in_contact_cone("soft_finger", soft[0], 0.5, 0.2)
    with pytest.raises(ValueError, match="unknown contact model"):
        ref.in_contact_cone("sticky", soft[0])
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 3\)"):
        ref.in_point_contact_cone([1.0, 2.0], 0.5)
    with pytest.raises(ValueError, match="friction coefficient"):
        ref.in_soft_finger_cone(soft, 0.5, -1.0)


def test_friction_half_angle_eq_20() -> None:
    np.testing.assert_allclose(ref.friction_half_angle([0.0, 1.0]), [0.0, np.pi / 4])


@pytest.mark.parametrize("mu", [0.0, 0.3, 1.1509])
def test_cone_edges_2d(mu: float) -> None:
    n = np.array([[1.0, 0.0], [0.0, 3.0], [-1.0, -1.0]])
    edges = ref.cone_edges_2d(n, mu)
    assert edges.shape == (3, 2, 2)
    unit = n / np.linalg.norm(n, axis=1, keepdims=True)
    for k in range(2):
        cos = np.sum(edges[:, k] * unit, axis=1) / np.linalg.norm(edges[:, k], axis=1)
        np.testing.assert_allclose(np.arccos(np.clip(cos, -1, 1)), np.arctan(mu), atol=1e-7)
    # n + μt is counter-clockwise of n: z-component of n × e positive when μ > 0
    cross = unit[:, 0] * edges[:, 0, 1] - unit[:, 1] * edges[:, 0, 0]
    np.testing.assert_allclose(cross, mu)
    assert ref.cone_edges_2d([1.0, 0.0], [0.1, 0.2, 0.3]).shape == (3, 2, 2)


def test_cone_edges_3d_lie_on_the_cone() -> None:
    rng = np.random.default_rng(1)
    normals = rng.normal(size=(20, 3))
    normals[0] = [0, 0, 1]
    normals[1] = [1, 1, 1]
    mu = 0.7
    edges = ref.cone_edges_3d(normals, mu, 6)
    assert edges.shape == (20, 6, 3)
    t1, t2 = ref.tangent_basis(normals)
    n = normals / np.linalg.norm(normals, axis=1, keepdims=True)
    # right-handed orthonormal frames (t1, t2, n)
    np.testing.assert_allclose(np.linalg.det(np.stack([t1, t2, n], axis=-1)), 1.0)
    # in the contact frame each edge has normal component 1 and tangential norm μ
    frame = np.stack([t1, t2, n], axis=-1)  # columns
    local = np.einsum("kji,kmj->kmi", frame, edges)
    np.testing.assert_allclose(local[..., 2], 1.0)
    np.testing.assert_allclose(np.hypot(local[..., 0], local[..., 1]), mu)
    inside = local * np.array([0.999, 0.999, 1.0])
    assert ref.in_point_contact_cone(inside, mu).all()
    with pytest.raises(ValueError, match=">= 3"):
        ref.cone_edges_3d([0, 0, 1], 0.5, 2)
    with pytest.raises(ValueError, match="non-zero"):
        ref.cone_edges_3d([0, 0, 0], 0.5, 4)


# ---------------------------------------------------------------- wrenches and grasp maps


def test_hat_is_the_cross_product() -> None:
    rng = np.random.default_rng(2)
    v, w = rng.normal(size=(2, 5, 3))
    np.testing.assert_allclose(np.einsum("kij,kj->ki", ref.hat(v), w), np.cross(v, w))
    np.testing.assert_array_equal(
        ref.hat([1.0, 2.0, 3.0]), [[0, -3, 2], [3, 0, -1], [-2, 1, 0]]
    )  # eq. 35


def test_wrench_bases_table_1() -> None:
    assert ref.wrench_basis("frictionless").tolist() == [[0], [0], [1], [0], [0], [0]]
    np.testing.assert_array_equal(ref.wrench_basis("point_with_friction"), np.eye(6)[:, :3])
    expected_soft = np.zeros((6, 4))
    expected_soft[[0, 1, 2, 5], [0, 1, 2, 3]] = 1
    np.testing.assert_array_equal(ref.wrench_basis("soft_finger"), expected_soft)  # eq. 13
    assert ref.planar_wrench_basis("point_with_friction").shape == (3, 2)


def test_grasp_maps_of_appendices_1_and_2() -> None:
    r = 1.5
    rotations, positions = ref.symmetric_grasp_frames(r)
    g_soft = ref.grasp_map(rotations, positions, "soft_finger")
    printed_soft = np.array(
        [
            [0, 1, 0, 0, 1, 0, 0, 0],
            [0, 0, 1, 0, 0, 0, -1, 0],
            [1, 0, 0, 0, 0, 1, 0, 0],
            [-r, 0, 0, 0, 0, r, 0, 0],
            [0, 0, 0, 1, 0, 0, 0, -1],
            [0, r, 0, 0, -r, 0, 0, 0],
        ]
    )
    np.testing.assert_array_equal(g_soft, printed_soft)
    g_hard = ref.grasp_map(rotations, positions, "point_with_friction")
    printed_hard = np.array(
        [
            [0, 1, 0, 1, 0, 0],
            [0, 0, 1, 0, 0, -1],
            [1, 0, 0, 0, 1, 0],
            [-r, 0, 0, 0, r, 0],
            [0, 0, 0, 0, 0, 0],
            [0, r, 0, -r, 0, 0],
        ]
    )
    np.testing.assert_array_equal(g_hard, printed_hard)
    # the 6x6 map of contact 1 (eq. 34 before B) as printed in appendix 1
    printed_ad1 = np.array(
        [
            [0, 1, 0, 0, 0, 0],
            [0, 0, 1, 0, 0, 0],
            [1, 0, 0, 0, 0, 0],
            [-r, 0, 0, 0, 1, 0],
            [0, 0, 0, 0, 0, 1],
            [0, r, 0, 1, 0, 0],
        ]
    )
    np.testing.assert_array_equal(ref.contact_adjoint(rotations[0], positions[0]), printed_ad1)


def test_appendix_1_off_centre_weight_needs_torsion() -> None:
    """Off the centre of mass the weight's torque mg r_1 can be balanced by soft fingers
    only (appendix 1, fifth row); through the centre of mass both can (appendix 2)."""
    r, mg, r1 = 1.5, 2.0, 0.7
    rotations, positions = ref.symmetric_grasp_frames(r)
    weight = ref.spatial_wrench([0.0, 0.0, -mg], [r1, 0.0, 0.0])
    np.testing.assert_allclose(weight, [0, 0, -mg, 0, mg * r1, 0])
    for model, balanced_off in (("soft_finger", True), ("point_with_friction", False)):
        g = ref.grasp_map(rotations, positions, model)
        for external in (weight, ref.spatial_wrench([0.0, 0.0, -mg], [0.0, 0.0, 0.0])):
            f, *_ = np.linalg.lstsq(g, -external, rcond=None)
            residual = np.linalg.norm(g @ f + external)
            expect = balanced_off or external[4] == 0
            assert (residual < 1e-12) == expect, (model, external)


def test_wrenches_broadcast_and_scale() -> None:
    w = ref.planar_wrench([[1.0, 0.0], [0.0, 2.0]], [0.0, 1.0], torque_scale=[[1.0], [2.0]])
    assert w.shape == (2, 2, 3)
    np.testing.assert_allclose(w[1, :, 2], [-0.5, 0.0])
    w3 = ref.spatial_wrench([1.0, 0.0, 0.0], [[0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], torque_scale=2.0)
    np.testing.assert_allclose(w3, [[1, 0, 0, 0, 0, -0.5], [1, 0, 0, 0, 0.5, 0]])
    # the planar wrench is the (f_x, f_y, τ_z) slice of the spatial one
    rng = np.random.default_rng(3)
    f, p, o = rng.normal(size=(3, 7, 2))
    pad = lambda x: np.concatenate([x, np.zeros((7, 1))], axis=1)  # noqa: E731
    spatial = ref.spatial_wrench(pad(f), pad(p), pad(o))
    np.testing.assert_allclose(ref.planar_wrench(f, p, o), spatial[:, [0, 1, 5]])
    with pytest.raises(ValueError, match="torque_scale must be > 0"):
        ref.planar_wrench([1.0, 0.0], [0.0, 1.0], torque_scale=0.0)


def test_appendix_3_planar_force_balance() -> None:
    theta, radius = 0.3, R
    f1, f2 = np.array([2.0, 0.5]), np.array([1.5, 0.25])
    c, s = np.cos(theta), np.sin(theta)
    # appendix 3's grasp map with its contact positions p_c = (∓R cos θ, 0)
    normals = np.array([[c, -s], [-c, -s]])
    g = ref.planar_grasp_map(
        normals, [[-radius * c, 0.0], [radius * c, 0.0]], "point_with_friction"
    )
    # our planar frame has t = n turned +90°; appendix 3's right-finger tangent is −t
    got = g @ np.array([f1[0], f1[1], f2[0], -f2[1]])
    np.testing.assert_allclose(ref.planar_force_balance(theta, radius, f1, f2), got)
    # symmetric equal forces: no net torque or horizontal force, f_y = 2(F² cos θ − F¹ sin θ) − mg
    mg = 2 * (0.5 * c - 2.0 * s)
    np.testing.assert_allclose(
        ref.planar_force_balance(theta, radius, f1, [2.0, 0.5 * 1.0], weight=mg),
        [0, 0, 0],
        atol=1e-12,
    )
    assert ref.planar_force_balance([0.1, 0.2], radius, f1, f2).shape == (2, 3)


# ---------------------------------------------------------------- force closure vs oracles


def hull_oracle(w: np.ndarray) -> bool:
    """Qhull: the origin strictly inside conv(w) (every facet offset strictly negative)."""
    try:
        hull = ConvexHull(w)
    except QhullError:
        return False  # flat point set: no interior
    return bool(np.all(hull.equations[:, -1] < -1e-9))


def lp_oracle(w: np.ndarray) -> bool:
    """HiGHS: full rank and a combination Σλ_i w_i = 0, Σλ_i = 1 with min λ_i > 0."""
    k, d = w.shape
    if np.linalg.matrix_rank(w, tol=1e-9) < d:
        return False
    # variables (λ_1..λ_k, t): maximise t s.t. w^T λ = 0, Σλ = 1, λ_i ≥ t
    c = np.zeros(k + 1)
    c[-1] = -1.0
    a_eq = np.zeros((d + 1, k + 1))
    a_eq[:d, :k] = w.T
    a_eq[d, :k] = 1.0
    b_eq = np.zeros(d + 1)
    b_eq[d] = 1.0
    a_ub = np.hstack([-np.eye(k), np.ones((k, 1))])
    res = linprog(
        c, A_ub=a_ub, b_ub=np.zeros(k), A_eq=a_eq, b_eq=b_eq, bounds=[(0, None)] * k + [(None, 1)]
    )
    return bool(res.status == 0 and -res.fun > 1e-9)


def random_wrench_sets() -> list[np.ndarray]:
    rng = np.random.default_rng(4)
    sets: list[np.ndarray] = []
    for i in range(150):
        k = int(rng.integers(4, 14))
        shift = rng.normal(scale=0.8, size=3) * (i % 3)
        sets.append(rng.normal(size=(k, 3)) + shift)
    # degenerate sets
    plane = rng.normal(size=(8, 2)) @ rng.normal(size=(2, 3))
    sets.append(plane)  # rank 2
    sets.append(np.array([[1.0, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [1, 1, 2]]))
    sets.append(np.array([[1.0, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]]))
    sets.append(
        np.array([[1.0, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]] * 2)
    )
    sets.append(np.array([[1.0, 1, 1], [2, 2, 2], [-1, 0, 0], [0, -1, 0], [0, 0, 0]]))
    sets.append(np.array([[1.0, 1, 1], [-1, 0, 0], [0, -1, 0], [0, 0, -1]]))  # simplex
    sets.append(np.array([[1.0, 1, 1], [-1, 0, 0], [0, -1, 0], [0, 0, -1], [0, 0, 0]]))
    sets.append(np.array([[1.0, 0, 0], [0, 1, 0], [0, 0, 1]]))  # too few
    sets.append(np.array([[1.0, 0, 0], [-1, 0, 0], [0, 1, 1], [0, -1, -1]]))  # a plane pencil
    return sets


@pytest.mark.parametrize("index", range(len(random_wrench_sets())))
def test_hull_test_matches_qhull_and_linprog(index: int) -> None:
    w = random_wrench_sets()[index]
    expected = lp_oracle(w)
    if np.linalg.matrix_rank(w, tol=1e-9) == 3 and not np.any(np.all(w == 0, axis=1)):
        assert hull_oracle(w) == expected  # the two oracles agree with each other
    assert ref.force_closure_hull(w) == expected
    v = ref.separating_direction(w)
    if v is not None:
        assert np.linalg.norm(v) > 0.5 and np.all(w @ v >= -1e-9 * np.abs(w).max())


def test_hull_test_in_other_dimensions() -> None:
    assert ref.force_closure_hull([[1.0], [-2.0]])
    assert not ref.force_closure_hull([[1.0], [2.0], [0.0]])
    square = np.array([[1.0, 0], [-1, 0], [0, 1], [0, -1]])
    assert ref.force_closure_hull(square)
    assert not ref.force_closure_hull(square[:3])
    cross6 = np.vstack([np.eye(6), -np.eye(6)])
    assert ref.force_closure_hull(cross6)
    assert not ref.force_closure_hull(cross6[:-1])
    assert ref.force_closure_hull(1e-12 * cross6)  # closure does not depend on scale
    assert ref.force_closure_hull(1e12 * cross6)
    with pytest.raises(ValueError, match="2-D array"):
        ref.force_closure_hull([1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match="finite"):
        ref.force_closure_hull([[np.nan, 0, 0]])


def test_eq_8_scenarios_of_figure_8() -> None:
    a = 0.3  # every cone has half-angle a; angles measured from the connecting line
    inside = ref.eq8_wrench_matrix(a, a, a, a)
    assert ref.force_closure_hull(inside.T)  # (i) line inside both cones
    assert not ref.force_closure_hull(ref.eq8_wrench_matrix(-0.1, 2 * a + 0.1, a, a).T)  # (ii)
    # (iii) outside both, cones tilted to opposite sides; (iv) to the same side
    assert not ref.force_closure_hull(ref.eq8_wrench_matrix(-0.1, 2 * a + 0.1, 2 * a + 0.1, -0.1).T)
    assert not ref.force_closure_hull(ref.eq8_wrench_matrix(-0.1, 2 * a + 0.1, -0.1, 2 * a + 0.1).T)


def test_closure_inputs_are_checked() -> None:
    with pytest.raises(ValueError, match=r"points1 must have shape \(k, 2\)"):
        ref.nguyen_set_of_cones([1.0, 0.0], [[1.0, 0.0]], [[0.0, 0.0]], [[1.0, 0.0]], 0.5)
    with pytest.raises(ValueError, match="distinct"):
        ref.nguyen_two_finger([0.0, 0.0], [1.0, 0.0], [0.0, 0.0], [-1.0, 0.0], 0.5)
    with pytest.raises(ValueError, match=r"mu.*>= 0"):
        ref.nguyen_two_finger([0.0, 0.0], [1.0, 0.0], [1.0, 0.0], [-1.0, 0.0], -0.5)
    with pytest.raises(ValueError, match="theta must be finite"):
        ref.eq8_wrench_matrix(0.1, np.nan, 0.1, 0.1)
    with pytest.raises(ValueError, match=r"normals must have shape \(\.\.\., 2\)"):
        ref.planar_primitive_wrenches([[0.0, 0.0]], [[1.0, 0.0, 0.0]], 0.5)


def two_contacts(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    points = rng.normal(size=(2, 2)) * 2
    normals = rng.normal(size=(2, 2))
    return points, normals


def test_nguyen_matches_hull_for_two_contacts() -> None:
    rng = np.random.default_rng(5)
    checked = 0
    for _ in range(400):
        (p1, p2), (n1, n2) = two_contacts(rng)
        mu = float(rng.uniform(0.05, 1.5))
        a1, a2 = ref.nguyen_angles(p1, n1, p2, n2)
        alpha = np.arctan(mu)
        if (
            min(abs(a1 - alpha), abs(a2 - alpha), abs(np.pi - a1 - alpha), abs(np.pi - a2 - alpha))
            < 1e-6
        ):
            continue
        w = ref.planar_primitive_wrenches([p1, p2], [n1, n2], mu, torque_scale=2.0)
        assert ref.force_closure_hull(w) == bool(ref.nguyen_two_finger(p1, n1, p2, n2, mu))
        assert ref.force_closure_hull(w) == lp_oracle(w)
        checked += 1
    assert checked > 350


def symmetric_patches(
    theta: float, mu: float, depth: float, n: int, left_theta: float | None = None
):  # type: ignore[no-untyped-def]
    right = ref.contact_patch_2d(R, 1.0, theta, depth, n)
    left = ref.contact_patch_2d(R, 1.0, theta if left_theta is None else left_theta, depth, n)
    mirror = np.array([-1.0, 1.0])
    return left.points * mirror, left.normals * mirror, right.points, right.normals, right


@pytest.mark.parametrize("mu", [0.11687, 0.8310, 1.1509])
def test_set_of_cones_reproduces_eq_19_21_22(mu: float) -> None:
    depth = 0.04
    beta = float(ref.arc_half_angle(R, 1.0, depth))
    s = 2 * R * beta
    eps = 1e-6
    cases = {
        "bottom": (ref.theta_max_bottom(mu, s, R), slice(None)),
        "top": (ref.theta_max_top(mu, s, R), slice(-1, None)),  # only the top end's cones
        "centre": (ref.theta_max_centre(mu), slice(4, 5)),  # only the middle cone
    }
    for limit, pick in cases.values():
        for theta, expect in ((float(limit) - eps, True), (float(limit) + eps, False)):
            lp, ln, rp, rn, _ = symmetric_patches(theta, mu, depth, 9)
            assert ref.nguyen_set_of_cones(lp[pick], ln[pick], rp[pick], rn[pick], mu) == expect


@pytest.mark.parametrize("mu", [0.11687, 0.8310])
def test_set_of_cones_reproduces_asymmetric_eq_31_32(mu: float) -> None:
    """Right finger on the horizontal, left raised: the bottom-point limit is 2α + s/R
    (eq. 32 / 46 with the full s/R) when both fingers have the same arc."""
    depth = 0.04
    s = 2 * R * float(ref.arc_half_angle(R, 1.0, depth))
    for limit, pick in (
        (ref.theta_max_asymmetric_bottom(mu, s, R), slice(None)),
        (ref.theta_max_asymmetric_centre(mu), slice(4, 5)),
    ):
        for theta, expect in ((float(limit) - 1e-6, True), (float(limit) + 1e-6, False)):
            lp, ln, rp, rn, _ = symmetric_patches(0.0, mu, depth, 9, left_theta=theta)
            assert ref.nguyen_set_of_cones(lp[pick], ln[pick], rp[pick], rn[pick], mu) == expect


def rotation(phi: float) -> np.ndarray:
    return np.array([[np.cos(phi), -np.sin(phi)], [np.sin(phi), np.cos(phi)]])


@settings(max_examples=60, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    mu=st.floats(0.05, 2.0),
    phi=st.floats(-np.pi, np.pi),
    k=st.integers(2, 4),
)
def test_hull_test_rotation_invariant_and_monotone_in_mu(
    seed: int, mu: float, phi: float, k: int
) -> None:
    rng = np.random.default_rng(seed)
    points = rng.normal(size=(k, 2))
    normals = rng.normal(size=(k, 2))
    assume(np.all(np.linalg.norm(normals, axis=1) > 1e-3))
    w = ref.planar_primitive_wrenches(points, normals, mu)
    # stay away from the boundary, where rounding may decide either way
    margin = _lp_margin(w)
    assume(abs(margin) > 1e-6)
    rot = rotation(phi)
    w_rot = ref.planar_primitive_wrenches(points @ rot.T, normals @ rot.T, mu)
    closed = ref.force_closure_hull(w)
    assert closed == ref.force_closure_hull(w_rot) == (margin > 0)
    if closed:
        assert ref.force_closure_hull(ref.planar_primitive_wrenches(points, normals, 1.5 * mu))


def _lp_margin(w: np.ndarray) -> float:
    """Signed margin: > 0 in force closure (min λ of the best strictly positive combination),
    < 0 otherwise (the best separating direction's worst dot)."""
    if lp_oracle(w):
        return 1.0
    # distance of the origin to being inside: max over unit-box v of min_i v·w_i ≥ 0?
    k, d = w.shape
    wn = w / np.linalg.norm(w, axis=1, keepdims=True)
    c = np.zeros(d + 1)
    c[-1] = -1.0  # maximise s: wn v ≥ s, -1 ≤ v ≤ 1
    res = linprog(
        c,
        A_ub=np.hstack([-wn, np.ones((k, 1))]),
        b_ub=np.zeros(k),
        bounds=[(-1, 1)] * d + [(None, 1)],
    )
    return -1.0 if -res.fun > 1e-6 else 0.0


# ---------------------------------------------------------------- limit surface, Hertz, Winkler


def test_limit_surface_eq_9() -> None:
    phi = np.linspace(0, 2 * np.pi, 7)
    on_circle = ref.limit_surface_value(2.0 * np.cos(phi), 2.0 * np.sin(phi), 0.0, 2.0, 0.1)
    np.testing.assert_allclose(on_circle, 1.0)  # τ = 0: Coulomb's circle
    assert ref.limit_surface_value(0.0, 0.0, 0.1, 2.0, 0.1) == pytest.approx(1.0)
    np.testing.assert_array_equal(
        ref.within_limit_surface([1.0, 1.9], 0.0, [0.05, 0.05], 2.0, 0.1), [True, False]
    )
    with pytest.raises(ValueError, match="tau_max must be > 0"):
        ref.limit_surface_value(0, 0, 0, 1.0, 0.0)


def test_hertz_eq_14_15_and_winkler_eq_16() -> None:
    np.testing.assert_allclose(ref.hertz_radius_scaling([1.0, 8.0], 1.0, 0.2), [0.2, 0.4])
    a = ref.hertz_contact_radius([1.0, 8.0], ref.effective_radius(1.0, 3.0), 1e3)
    assert a[1] / a[0] == pytest.approx(2.0)
    assert float(ref.effective_radius(2.0, np.inf)) == 2.0
    e_star = ref.effective_modulus(1e6, 0.5, np.inf, 0.3)
    assert float(e_star) == pytest.approx(1e6 / 0.75)
    force, radius = 3.0, 0.4
    assert ref.hertz_max_pressure(force, radius) == pytest.approx(
        3 * force / (2 * np.pi * radius**2)
    )
    # the semi-elliptic distribution carries the whole force
    total, _ = quad(lambda rho: 2 * np.pi * rho * ref.hertz_pressure(rho, force, radius), 0, radius)
    assert total == pytest.approx(force, rel=1e-6)
    assert ref.hertz_pressure(0.5, force, radius) == 0.0
    np.testing.assert_allclose(ref.winkler_pressure([-0.1, 0.0, 0.2], 50.0), [0.0, 0.0, 10.0])
    np.testing.assert_allclose(ref.winkler_pressure(-0.1, 50.0, tensionless=False), -5.0)
    with pytest.raises(ValueError, match="Poisson"):
        ref.effective_modulus(1.0, 0.6, 1.0, 0.3)


# ---------------------------------------------------------------- contact patches


def intersection_angles(big_r: float, small_r: float, theta: float, depth: float) -> np.ndarray:
    """Independent oracle: intersect the two circles in a frame along the centre line
    (chord distance a from the object's centre, half-chord h), then rotate by θ."""
    d = big_r + small_r - depth
    a = (d**2 - small_r**2 + big_r**2) / (2 * d)
    h = np.sqrt(big_r**2 - a**2)
    pts = np.array([[a, -h], [a, h]]) @ rotation(theta).T
    return np.arctan2(pts[:, 1], pts[:, 0])


@pytest.mark.parametrize(
    ("big_r", "small_r", "theta", "depth"),
    [(3.0, 1.0, 0.3, 0.05), (3.0, 1.0, 2.5, 0.5), (1.0, 3.0, -0.4, 0.3), (2.0, 2.0, 1.0, 1.0)],
)
def test_patch_matches_circle_intersection(
    big_r: float, small_r: float, theta: float, depth: float
) -> None:
    patch = ref.contact_patch_2d(big_r, small_r, theta, depth, 11)
    ends = intersection_angles(big_r, small_r, theta, depth)
    got_ends = np.arctan2(patch.points[[0, -1], 1], patch.points[[0, -1], 0])
    np.testing.assert_allclose(got_ends, ends, atol=1e-12)
    assert patch.arc_length == pytest.approx(2 * big_r * patch.half_angle)
    assert patch.half_angle == pytest.approx(float(ref.arc_half_angle(big_r, small_r, depth)))
    # points on the object's circle, ends on the fingertip's circle, interior inside it
    np.testing.assert_allclose(np.linalg.norm(patch.points, axis=1), big_r)
    gap = np.linalg.norm(patch.points - patch.finger_centre, axis=1)
    np.testing.assert_allclose(gap[[0, -1]], small_r)
    assert np.all(gap[1:-1] < small_r)
    np.testing.assert_allclose(patch.normals, -patch.points / big_r)
    np.testing.assert_allclose(np.diff(patch.angles), 2 * patch.half_angle / 10)
    # the deepest point is the contact point, indented by exactly δ
    centre = patch.points[5]
    np.testing.assert_allclose(centre, big_r * np.array([np.cos(theta), np.sin(theta)]))
    assert small_r - gap[5] == pytest.approx(depth)


@pytest.mark.parametrize("profile", ["uniform", "hertz", "winkler"])
def test_patch_weights(profile: str) -> None:
    patch = ref.contact_patch_2d(3.0, 1.0, 0.4, 0.1, 21, profile)
    w = patch.weights
    assert w.shape == (21,) and np.all(w >= 0)
    assert w.sum() == pytest.approx(1.0)
    np.testing.assert_allclose(w, w[::-1], atol=1e-15)  # symmetric about the centre
    if profile == "uniform":
        np.testing.assert_allclose(w, 1 / 21)
    else:
        assert w[0] == pytest.approx(0.0, abs=1e-12) and w[-1] == pytest.approx(0.0, abs=1e-12)
        assert np.argmax(w) == 10
    if profile == "hertz":
        u = np.linspace(-1, 1, 21)
        np.testing.assert_allclose(w / w[10], np.sqrt(1 - u**2))
    if profile == "winkler":
        gap = np.linalg.norm(patch.points - patch.finger_centre, axis=1)
        np.testing.assert_allclose(w / w[10], (1.0 - gap) / 0.1, atol=1e-12)
    # a symmetric pressure pushes along the centre normal (eq. 17)
    resultant = w @ patch.normals
    np.testing.assert_allclose(resultant / np.linalg.norm(resultant), patch.normals[10], atol=1e-12)


def test_patch_edge_cases_and_errors() -> None:
    touch = ref.contact_patch_2d(3.0, 1.0, 0.2, 0.0, 4, "hertz")
    assert touch.arc_length == 0.0 and np.allclose(touch.weights, 0.25)
    single = ref.contact_patch_2d(3.0, 1.0, 0.2, 0.1, 1, "winkler")
    assert single.points.shape == (1, 2) and single.weights.tolist() == [1.0]
    assert ref.arc_half_angle([3.0, 2.0], 1.0, [[0.0], [0.1], [0.2]]).shape == (3, 2)
    # half-angle grows with depth over the physical range
    assert np.all(np.diff(ref.arc_half_angle(3.0, 1.0, np.linspace(0, 1.0, 50))) > 0)
    with pytest.raises(ValueError, match="n_points >= 3"):
        ref.contact_patch_2d(3.0, 1.0, 0.2, 0.1, 2, "hertz")
    with pytest.raises(ValueError, match="unknown profile"):
        ref.contact_patch_2d(3.0, 1.0, 0.2, 0.1, 5, "parabolic")
    with pytest.raises(ValueError, match="depth must be < 2"):
        ref.contact_patch_2d(3.0, 1.0, 0.2, 2.0, 5)
    with pytest.raises(ValueError, match="depth must be >= 0"):
        ref.arc_half_angle(3.0, 1.0, -0.1)
    with pytest.raises(ValueError, match="object_radius must be > 0"):
        ref.arc_half_angle(0.0, 1.0, 0.1)
    with pytest.raises(ValueError, match="theta must be finite"):
        ref.contact_patch_2d(3.0, 1.0, np.nan, 0.1, 5)
    with pytest.raises(TypeError, match="n_points must be an integer"):
        ref.contact_patch_2d(3.0, 1.0, 0.2, 0.1, 5.0)  # type: ignore[arg-type]


@pytest.mark.parametrize("shape", ["sphere", "cylinder"])
def test_sphere_patch_boundary(shape: str) -> None:
    big_r, small_r, depth, theta = 3.0, 1.0, 0.15, 0.6
    patch = ref.contact_patch_sphere(big_r, small_r, depth, 16, theta=theta, object_shape=shape)
    b = patch.boundary
    # on the fingertip sphere ...
    np.testing.assert_allclose(np.linalg.norm(b - patch.finger_centre, axis=1), small_r)
    # ... and on the object's surface
    radial = np.linalg.norm(b if shape == "sphere" else b[:, :2], axis=1)
    np.testing.assert_allclose(radial, big_r)
    assert patch.half_angle == pytest.approx(float(ref.arc_half_angle(big_r, small_r, depth)))
    assert np.abs(b[:, 2]).max() <= patch.axial_half_length + 1e-12
    np.testing.assert_allclose(patch.contact_point, -big_r * patch.normal)
    if shape == "cylinder":
        assert b.shape == (30, 3)
        assert patch.axial_half_length == pytest.approx(np.sqrt(depth * (2 * small_r - depth)))
        # the z = 0 cross-section is the planar arc
        flat = ref.contact_patch_2d(big_r, small_r, theta, depth, 16)
        np.testing.assert_allclose(b[[0, 15], :2], flat.points[[0, -1]], atol=1e-12)
    else:
        assert patch.axial_half_length == pytest.approx(big_r * np.sin(patch.half_angle))


@pytest.mark.parametrize(("mu", "depth"), [(0.11687, 0.01), (0.8310, 0.04), (1.1509, 0.04)])
def test_hull_of_the_set_of_cones_gives_the_bottom_point_model(mu: float, depth: float) -> None:
    """The full convex-hull test (eq. 7) on every cone of both sampled arcs flips at eq. 22's
    θ_max = atan μ + s/(2R): the set of cones adds no closure beyond the bottom cones."""
    s = 2 * R * float(ref.arc_half_angle(R, 1.0, depth))
    limit = float(ref.theta_max_bottom(mu, s, R))
    for theta, expect in ((limit - 1e-6, True), (limit + 1e-6, False)):
        lp, ln, rp, rn, _ = symmetric_patches(theta, mu, depth, 9)
        w = ref.planar_primitive_wrenches(
            np.vstack([lp, rp]), np.vstack([ln, rn]), mu, torque_scale=R
        )
        assert ref.force_closure_hull(w) == expect
        assert lp_oracle(w) == expect
