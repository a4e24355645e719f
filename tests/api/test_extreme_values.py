"""Extreme values: huge and tiny scales, huge μ, overflowing rows, unhelpful messages; known
bugs as strict xfails."""

from __future__ import annotations

import math

import numpy as np
import pytest
from _audit import NAN, call

import softgrasp_rs as sg
from softgrasp_rs import _core

# --- known bugs (xfail strict: the mark must go when the bug is fixed)


@pytest.mark.parametrize("shape", ["sphere", "cylinder"])
def test_spatial_patch_at_full_depth_is_finite_or_refused(shape):
    try:
        if shape == "sphere":
            p = call(lambda: sg.thesis.contact_patch_sphere(3.0, 1.0, 0.2, 2.0, 2, 4))
        else:
            p = call(lambda: sg.thesis.contact_patch_cylinder(3.0, 1.0, 0.2, 2.0, 3, 3))
    except ValueError as exc:
        assert "depth" in str(exc)
        return
    assert np.all(np.isfinite(p.weights)) and math.isclose(p.weights.sum(), 1.0)


@pytest.mark.parametrize("model", ["set_of_cones", "set_of_cones_hertz", "set_of_cones_free"])
def test_min_normal_force_is_linear_in_a_huge_weight(model):
    w = 1e200
    unit = sg.min_normal_force(1.0, 0.5, 0.2, 0.1, 3.0, model, n_points=5)
    big = call(lambda: sg.min_normal_force(w, 0.5, 0.2, 0.1, 3.0, model, n_points=5))
    assert math.isclose(big, w * unit, rel_tol=1e-6)


def test_min_normal_force_huge_mu_is_not_inf():
    r = call(lambda: sg.min_normal_force(1.0, 1e200, 0.2, 0.1, 3.0, "set_of_cones", n_points=33))
    assert math.isfinite(r)


@pytest.mark.parametrize(
    "what",
    [
        "wrenches",
        "sweep",
        "theta_max",
    ],
)
def test_huge_mu_is_refused_or_right(what):
    mu = 1e308
    try:
        if what == "wrenches":
            w = call(lambda: sg.thesis.grasp_wrenches_2d(0.1, mu, 0.1, radius=3.0))
            assert np.all(np.isfinite(w))
        elif what == "sweep":
            assert bool(
                call(lambda: sg.sweep([0.1], [mu], [0.1], n_points=4, radius=3.0)).force_closure[
                    0, 0, 0
                ]
            )
        else:
            assert call(lambda: sg.theta_max([mu], [0.1], n_points=4, radius=3.0))[
                0, 0
            ] == pytest.approx(math.pi / 2)
    except ValueError as exc:
        assert "mu" in str(exc)


@pytest.mark.parametrize("depth", [1e-15, 1e-12])
def test_shallow_patch_arc_length(depth):
    big_r, small_r = 3.0, 1.0
    d = big_r + small_r - depth
    one_minus_cos = depth * (2.0 * small_r - depth) / (2.0 * big_r * d)
    exact = 2.0 * big_r * 2.0 * math.asin(math.sqrt(one_minus_cos / 2.0))
    try:
        p = call(lambda: sg.thesis.contact_patch_2d(big_r, small_r, 0.2, depth, 3))
    except ValueError as exc:
        assert "depth" in str(exc)
        return
    assert p.arc_length == pytest.approx(exact, rel=1e-6)


def test_arc_patch_at_huge_scale_is_finite_or_refused():
    try:
        p = call(lambda: sg.thesis.contact_patch_arc(1e308, 0.0, 1e308, 5))
    except ValueError:
        return
    assert math.isfinite(p.arc_length)


def test_cylinder_patch_at_tiny_scale_is_finite_or_refused():
    try:
        p = call(lambda: sg.thesis.contact_patch_cylinder(1e-300, 1e-300, 0.0, 1e-300, 4, 5))
    except ValueError:
        return
    assert np.all(np.isfinite(p.points)) and math.isfinite(p.area)


@pytest.mark.parametrize("batched", [False, True])
def test_epsilon_quality_when_a_row_norm_overflows(batched):
    w = np.array(
        [
            [0.0, 1.0, 0.0],
            [0.0, -1.0, 0.0],
            [-1.49e308, 0.0, 1e308],
            [1.0, 0.0, 0.0],
            [0.0, 0.0, -1.0],
        ]
    )
    assert sg.force_closure(w)
    try:
        eps = call(
            lambda: sg.epsilon_quality_batch(w[None])[0] if batched else sg.epsilon_quality(w)
        )
    except ValueError as exc:
        assert "wrenches" in str(exc)
        return
    assert math.isfinite(eps) and eps > 0.0


@pytest.mark.parametrize("mu", [1e4, 1e7, 5e7])
def test_theta_max_for_large_mu(mu):
    # s = 0: every patch point is the arc centre, so the set of cones is the centre model.
    got = call(lambda: sg.theta_max([mu], [0.0], n_points=3, tol=1e-6, radius=3.0))[0, 0]
    assert math.atan(mu) - 1e-6 - 1e-12 <= got <= math.atan(mu)


def test_theta_max_refuses_mu_beyond_its_range():
    # Above SET_OF_CONES_MU_MAX = 1e8 the closure margin near θ_max (≈ (θ_max − θ)/2μ) falls
    # below rounding, so the rigorous θ_max cannot keep tol = 1e-6: refused, naming mu.
    with pytest.raises(ValueError, match="mu"):
        sg.theta_max([1e9], [0.0], n_points=3, tol=1e-6, radius=3.0)


UNHELPFUL = [
    ("theta_max tol str", lambda: sg.theta_max([0.5], [0.1], tol="x", radius=3.0), "tol"),
    (
        "sweep max_bytes str",
        lambda: sg.sweep([0.1], [0.5], [0.1], max_bytes="big", radius=3.0),
        "max_bytes",
    ),
    (
        "sweep max_bytes 2^70",
        lambda: sg.sweep([0.1], [0.5], [0.1], max_bytes=2**70, radius=3.0),
        "max_bytes",
    ),
    (
        "sweep progress int",
        lambda: sg.sweep([0.1], [0.5], [0.1], progress=3, radius=3.0),
        "progress",
    ),
    ("sweep radius array", lambda: sg.sweep([0.1], [0.5], [0.1], radius=[3.0, 4.0]), "radius"),
    (
        "nguyen mu array",
        lambda: sg.nguyen_two_contacts((0, 0), (1, 0), (1, 0), (-1, 0), [0.5, 0.5]),
        "mu",
    ),
]


@pytest.mark.parametrize(("label", "f", "name"), UNHELPFUL, ids=[u[0] for u in UNHELPFUL])
def test_unhelpful_messages_name_the_argument(label, f, name):
    with pytest.raises((ValueError, TypeError), match=name):
        call(f)


def test_closed_form_radius_must_be_a_single_number():
    with pytest.raises(ValueError, match="radius must be a single number"):
        call(lambda: sg.thesis.theta_max_closed_form(0.5, 0.1, [3.0, 4.0]))
    with pytest.raises(TypeError, match="radius"):
        call(lambda: sg.thesis.theta_max_closed_form(0.5, 0.1, "3"))


@pytest.mark.parametrize("f", [sg.sweep, sg.theta_max], ids=["sweep", "theta_max"])
def test_string_radius_is_refused(f):
    args = ([0.1], [0.5], [0.1]) if f is sg.sweep else ([0.5], [0.1])
    with pytest.raises(TypeError, match="radius"):
        call(lambda: f(*args, radius="3", n_points=4))


@pytest.mark.parametrize(
    "f",
    [
        lambda: sg.min_normal_force(1.0, 0.5, 0.2, 0.1, 3.0, "set_of_cones", n_points=10**9),
        lambda: sg.contact_forces(1.0, 0.5, 0.2, 0.1, 3.0, "set_of_cones", n_points=10**9),
        lambda: sg.thesis.contact_patch_sphere(3, 1, 0.2, 0.3, 2**19, 2**19),
        lambda: sg.thesis.contact_patch_cylinder(3, 1, 0.2, 0.3, 2**11, 2**11),
    ],
    ids=["mnf", "forces", "sphere", "cylinder"],
)
def test_over_cap_patch_size_is_a_value_error(f):
    with pytest.raises(ValueError, match=r"too large|n_points|rings|n_angle"):
        call(f)


def test_default_torque_scale_of_far_points():
    try:
        w = call(lambda: sg.contact_wrenches([[1e200, 1e200]], [[-1.0, 0.0]], 0.5))
    except ValueError as exc:
        assert "NaN or inf" not in str(exc), str(exc)
        return
    assert np.all(np.isfinite(w))


def test_kernel_messages_stay_short_for_extreme_values():
    with pytest.raises(ValueError) as info:
        call(lambda: sg.thesis.contact_patch_2d(1e308, 1e308, 0.2, 1e308, 5))
    assert len(str(info.value)) < 200, str(info.value)


@pytest.mark.parametrize(
    "f",
    [
        lambda: _core.tangent_basis((NAN, 0.0, 0.0)),
        lambda: _core.tangent_basis((0.0, 0.0, 0.0)),
        lambda: _core.nguyen_two_contacts((((0, 0), (0, 0)), ((1, 0), (-1, 0))), 0.5),
        lambda: _core.nguyen_two_contacts((((0, 0), (NAN, 0)), ((1, 0), (-1, 0))), 0.5),
    ],
    ids=["tangent NaN", "tangent zero", "nguyen zero normal", "nguyen NaN normal"],
)
def test_compiled_functions_validate_normals(f):
    with pytest.raises(ValueError, match=r"normal|n1"):
        call(f)


@pytest.mark.parametrize("n", [-1, -(2**70), 2**70])
def test_compiled_negative_or_huge_count_is_a_value_error(n):
    # PyO3 would raise OverflowError converting these to usize; the bindings name the argument.
    with pytest.raises(ValueError, match=r"n_points (must be >= 1|is too large)"):
        call(lambda: _core.contact_patch_2d(3.0, 1.0, 0.2, 0.3, n))
    with pytest.raises(ValueError, match=r"edges (must be >= \d|is too large)"):
        call(
            lambda: _core.contact_wrenches_3d(
                (np.zeros((1, 3)), np.array([[1.0, 0, 0]])),
                0.5,
                "point",
                0.0,
                n,
                (0.0, 0.0, 0.0),
                1.0,
            )
        )


@pytest.mark.parametrize("n", [2.0, "3", True, None])
def test_compiled_count_of_another_type_is_a_type_error(n):
    with pytest.raises(TypeError, match="n_points must be an integer"):
        call(lambda: _core.contact_patch_2d(3.0, 1.0, 0.2, 0.3, n))
