"""Issue 9, "one source of truth": every check lives in the kernel, so the compiled module
``_core`` refuses bad input with the same messages as the public API, and the constants the
Python layer shows are the kernel's."""

from __future__ import annotations

import math

import numpy as np
import pytest

import softgrasp_rs as sg
from softgrasp_rs import _core

NAN = float("nan")


@pytest.mark.parametrize(
    ("wrenches", "message"),
    [
        (
            np.zeros(3),
            r"wrenches must have shape \(M, 3\) or \(M, 6\), got an array of shape \(3,\)",
        ),
        (np.zeros((5, 4)), "rows of 3 .* or 6 .* entries, got 4"),
        (np.zeros((0, 6)), r"empty wrench set \(M = 0\)"),
        (np.array([[0.0, NAN, 0.0]]), "wrenches must be finite, got NaN in row 0"),
    ],
)
def test_compiled_closure_checks_shapes_like_the_api(wrenches, message):
    for f in (sg.force_closure, _core.force_closure, _core.epsilon_quality, _core.closure_margin):
        with pytest.raises(ValueError, match=message):
            f(wrenches)


def test_compiled_batch_checks_shapes_like_the_api():
    for f in (sg.force_closure_batch, _core.force_closure_batch, _core.epsilon_quality_batch):
        with pytest.raises(ValueError, match=r"\(B, M, 3\) or \(B, M, 6\)"):
            f(np.zeros((4, 3)))
        with pytest.raises(ValueError, match="empty wrench set"):
            f(np.zeros((0, 0, 3)))
    assert _core.force_closure_batch(np.zeros((0, 4, 3))).shape == (0,)


def test_compiled_closure_reads_any_layout_in_row_order():
    w = sg.thesis.grasp_wrenches_2d(0.2, 0.5, 0.5, 3.0, n_points=4)
    for layout in (np.asfortranarray(w), np.repeat(w, 2, axis=0)[::2]):
        assert _core.epsilon_quality(layout) == _core.epsilon_quality(w)
    with pytest.raises(TypeError, match="float64"):
        _core.force_closure(w.astype(np.float32))


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (((0, 0), (1, 0), (1, 0), (-1, 0), -0.5), "mu must be >= 0"),
        (((0, 0), (1, 0), (1, 0), (-1, 0), NAN), "mu must be finite"),
        (((0, 0), (0, 0), (1, 0), (-1, 0), 0.5), "n1 must be a non-zero normal vector"),
        (((1, 0), (1, 0), (1, 0), (-1, 0), 0.5), "p1 and p2 must be distinct contact points"),
        (((0, NAN), (1, 0), (1, 0), (-1, 0), 0.5), "p1 must be finite"),
    ],
)
def test_nguyen_refuses_bad_input_in_the_kernel(args, message):
    # The kernel used to answer False here, while the Python layer raised.
    p1, n1, p2, n2, mu = args
    with pytest.raises(ValueError, match=message):
        sg.nguyen_two_contacts(*args)
    with pytest.raises(ValueError, match=message):
        _core.nguyen_two_contacts(((p1, n1), (p2, n2)), mu)
    assert not sg.nguyen_two_contacts((0, 0), (1, 0), (1, 0), (-1, 0), 0.0)
    assert sg.nguyen_two_contacts((0, 0), (1, 0), (1, 0), (-1, 0), 0.1)


def test_fc_tol_is_the_kernels():
    assert sg.FC_TOL == _core.closure_tolerance() == 1e-9
    assert not math.isnan(sg.FC_TOL)


# --- sweeps: the kernel's rule is the only rule


@pytest.mark.parametrize("model", ["centre", "bottom", "set_of_cones"])
@pytest.mark.parametrize("n_points", [0, 1, 4097])
def test_sweep_n_points_rule_is_one_rule(model, n_points):
    # The core used to accept n_points = 1 where the Python layer asked for >= 2. One cone per
    # finger would be the arc's centre only (the closed-form centre model), so a sweep needs
    # both arc ends: 2 <= n_points <= 4096, for every model and through every entry point.
    th, mu, s = np.array([0.1]), np.array([0.5]), np.array([0.1])
    message = r"n_points must be in \[2, 4096\]"
    with pytest.raises(ValueError, match=message):
        _core.sweep(np.zeros((1, 1, 1), bool), th, mu, s, 3.0, model, n_points)
    with pytest.raises(ValueError, match=message):
        _core.theta_max_map(np.zeros((1, 1)), mu, s, 3.0, model, 1e-6, n_points)
    with pytest.raises(ValueError, match=message):
        sg.sweep(th, mu, s, 3.0, model, n_points)
    with pytest.raises(ValueError, match=message):
        sg.theta_max(mu, s, 3.0, model, n_points=n_points)


def test_sweep_messages_come_from_the_kernel():
    th, mu, s = np.array([0.1]), np.array([0.5]), np.array([0.1])
    out = np.zeros((1, 1, 1), bool)
    cases = [
        ((out, np.array([0.3, 0.1]), mu, s), "theta axis must be strictly increasing"),
        ((out, np.array([]), mu, s), "theta axis must not be empty"),
        ((out, th, np.array([-0.5]), s), "mu must be >= 0, got min -0.5"),
        ((out, th, mu, np.array([19.0])), r"arc_length must lie in \[0, 2\*pi\*R\]"),
    ]
    for args, message in cases:
        with pytest.raises(ValueError, match=message):
            _core.sweep(*args, 3.0, "bottom", 8)
        with pytest.raises(ValueError, match=message):
            sg.sweep(*args[1:], 3.0, "bottom")
    with pytest.raises(ValueError, match=r"unknown model 'x'"):
        _core.sweep(out, th, mu, s, 3.0, "x", 8)
    with pytest.raises(TypeError, match="progress"):
        _core.sweep(out, th, mu, s, 3.0, "bottom", 8, None, 3)
    with pytest.raises(ValueError, match="max_bytes"):
        _core.sweep(out, th, mu, s, 3.0, "bottom", 8, None, None, 2**70)
    with pytest.raises(ValueError, match=r"out must be a C-contiguous bool array of shape"):
        _core.sweep(np.zeros((1, 1, 1)), th, mu, s, 3.0, "bottom", 8)
    with pytest.raises(ValueError, match=r"tol must be finite and > 0"):
        _core.theta_max_map(np.zeros((1, 1)), mu, s, 3.0, "bottom", 0.0, 8)


def test_grid_too_large_error_is_too_large_error():
    from softgrasp_rs import errors
    from softgrasp_rs.sweep import GridTooLargeError

    assert GridTooLargeError is errors.TooLargeError is errors.GridTooLargeError
    for base in (errors.SoftgraspError, ValueError, MemoryError):
        assert issubclass(errors.TooLargeError, base)
    from softgrasp_rs.thesis_data import ThesisDataError

    assert issubclass(ThesisDataError, errors.SoftgraspError) and issubclass(
        ThesisDataError, ValueError
    )
    with pytest.raises(errors.TooLargeError, match="max_bytes"):
        _core.check_output_size([10**6, 10**6], 8, 1 << 30)


def test_constants_are_the_kernels():
    import sys

    sweep = sys.modules["softgrasp_rs.sweep"]

    assert sweep.MODELS == _core.SWEEP_MODELS
    assert sweep.MODELS == ("centre", "top", "bottom", "set_of_cones", "elastic_patch")
    # the thesis's models and the closed forms come from the kernel's tables too (the CLI's
    # default --models is the former)
    from softgrasp_rs.cli import sweep as cli_sweep

    assert sweep.THESIS_MODELS == _core.SWEEP_THESIS_MODELS == cli_sweep.DEFAULT_MODELS
    assert sweep.THESIS_MODELS == ("centre", "top", "bottom", "set_of_cones")
    assert sweep.CLOSED_FORMS == _core.CLOSED_FORM_MODELS == ("centre", "top", "bottom")
    assert (sweep.MIN_N_POINTS, sweep.MAX_N_POINTS) == (2, 4096)
    assert sweep.DEFAULT_N_POINTS == _core.SWEEP_DEFAULT_N_POINTS
    assert sweep.SET_OF_CONES_MU_MAX == _core.SET_OF_CONES_MU_MAX == 1e8
    assert sweep.DEFAULT_MAX_BYTES == _core.SWEEP_DEFAULT_MAX_BYTES == 4 << 30
    assert _core.MAX_PATCH_SAMPLES == 1 << 20


def test_no_import_cycle_between_sweep_and_distributed():
    import ast
    import pathlib

    import softgrasp_rs.distributed as dist

    tree = ast.parse(pathlib.Path(dist.__file__).read_text())
    imported = {
        node.module for node in ast.walk(tree) if isinstance(node, ast.ImportFrom) and node.module
    }
    assert "softgrasp_rs.sweep" not in imported


# --- wrenches: the geometry is the kernel's


@pytest.mark.parametrize("model", ["top", "bottom", "frictionless"])
def test_end_point_grasps_are_the_kernels_geometry(model):
    # What wrench.py used to compute in NumPy: one contact at polar angle θ ± β on each side.
    r, th, s, mu = 3.0, 0.4, 1.2, 0.6
    beta = s / (2 * r)
    offset = {"top": beta, "bottom": -beta, "frictionless": 0.0}[model]
    angles = np.array([th + offset, math.pi - th - offset])
    radial = np.stack([np.cos(angles), np.sin(angles)], axis=1)
    rows = []
    for p, n in zip(r * radial, -radial, strict=True):
        t = np.array([-n[1], n[0]])
        forces = [n] if model == "frictionless" else [n + mu * t, n - mu * t]
        rows += [[f[0], f[1], (p[0] * f[1] - p[1] * f[0]) / r] for f in forces]
    got = sg.thesis.grasp_wrenches_2d(th, mu, s, r, model=model)
    np.testing.assert_allclose(got, np.array(rows), rtol=0, atol=1e-15)
    np.testing.assert_array_equal(_core.grasp_wrenches_2d(model, r, th, s, 1, mu), got)


def test_planar_cone_edges_and_default_torque_scale_are_the_kernels():
    n = np.array([0.6, -0.8])
    np.testing.assert_allclose(
        sg.cone_edges(n, 0.5), [n + 0.5 * np.array([0.8, 0.6]), n - 0.5 * np.array([0.8, 0.6])]
    )
    with pytest.raises(ValueError, match="unit"):
        _core.cone_edges_2d((2.0, 0.0), 0.5)
    with pytest.raises(ValueError, match="mu"):
        _core.cone_edges_2d((1.0, 0.0), -0.5)
    pts = np.array([[2.0, 0.0], [0.0, 5.0]])
    nrm = np.array([[-1.0, 0.0], [0.0, -1.0]])
    w = sg.contact_wrenches(pts, nrm, 0.5, centre=[0.0, 1.0])
    scaled = sg.contact_wrenches(pts, nrm, 0.5, centre=[0.0, 1.0], torque_scale=4.0)
    np.testing.assert_array_equal(w, scaled)  # max |p − c| = 4
    np.testing.assert_array_equal(
        _core.contact_wrenches_2d((pts, nrm), 0.5, "point_with_friction", (0.0, 1.0)), w
    )


def test_contact_model_aliases_the_api_refused_are_refused_by_the_kernel_too():
    for name in ("hard", "soft"):
        with pytest.raises(ValueError, match="unknown contact model"):
            _core.contact_wrenches_2d(
                (np.array([[1.0, 0.0]]), np.array([[-1.0, 0.0]])), 0.5, name, (0.0, 0.0)
            )
    with pytest.raises(ValueError, match="torsion"):
        _core.contact_wrenches_2d(
            (np.array([[1.0, 0.0]]), np.array([[-1.0, 0.0]])), 0.5, "frictionless", (0, 0), None, -1
        )
    assert _core.CONTACT_MODELS == sg.wrench.CONTACT_MODELS


# --- the thesis presets live in one module


def test_thesis_presets_are_one_source():
    from softgrasp_rs import plot, thesis, thesis_data

    setup = thesis_data.load().setup
    assert setup.cylinder_radius_cm == thesis.RADIUS
    assert setup.cylinder_mass_kg * setup.gravity_m_per_s2 == thesis.WEIGHT
    assert round(thesis.WEIGHT, 4) == 0.2502
    assert thesis_data.FINGERTIPS == thesis.FINGERTIP_NAMES == ("PLA", "30A", "15A")
    arrays = plot.fingertip_arrays()
    assert list(arrays["fingertip_mu"]) == [t.mu for t in thesis.FINGERTIPS]
    assert thesis.fingertip("30A").arc_length == 0.399
    with pytest.raises(ValueError, match="unknown fingertip"):
        thesis.fingertip("60A")


def test_cli_modules_live_in_one_package():
    from softgrasp_rs.cli import COMMANDS

    assert {name: mod for name, (mod, _) in COMMANDS.items()} == {
        "reproduce": "softgrasp_rs.reproduce.cli",
        "sweep": "softgrasp_rs.cli.sweep",
        "plot": "softgrasp_rs.cli.plot",
        "forces": "softgrasp_rs.cli.forces",
        "grasp": "softgrasp_rs.cli.grasp",
    }


def test_force_checks_are_the_kernels():
    from softgrasp_rs import forces

    f64 = lambda *v: np.array(v, dtype=np.float64)  # noqa: E731
    for args, message in [
        ((f64(-1.0), f64(0.5), f64(0.2), f64(0.1)), "weight must be >= 0"),
        ((f64(1.0), f64(np.nan), f64(0.2), f64(0.1)), "mu must be finite, got NaN"),
        ((f64(1.0), f64(0.5), f64(1.6), f64(0.1)), "theta"),
    ]:
        with pytest.raises(ValueError, match=message):
            _core.min_normal_force_array(*args, 3.0, "centre", -math.pi / 2, 5)
        with pytest.raises(ValueError, match=message):
            forces.min_normal_force(*(float(a[0]) for a in args), 3.0, "centre")
    with pytest.raises(ValueError, match=r"unknown model 'hertz': expected one of \('centre'"):
        forces.min_normal_force(1.0, 0.5, 0.2, 0.1, 3.0, "hertz")
    with pytest.raises(ValueError, match="normal_force must be > 0"):
        forces.slip_angle(1.0, 0.5, 0.0, 0.1, 3.0, "centre")
    assert forces.DEFAULT_N_POINTS == _core.FORCE_DEFAULT_N_POINTS == 33


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"object_radius": NAN}, "object_radius must be finite, got NaN"),
        ({"finger_radius": -1.0}, "finger_radius must be > 0, got -1"),
        ({"depth": 2.5}, r"depth must be in \(0, 2r\] = \(0, 2\] .*cannot indent"),
        ({"profile": "gauss"}, r"unknown profile 'gauss': expected one of \('uniform'"),
    ],
)
def test_patch_checks_are_the_kernels(kwargs, message):
    args = {"object_radius": 3.0, "finger_radius": 1.0, "theta": 0.2, "depth": 0.3}
    args.update(kwargs)
    profile = args.pop("profile", "uniform")
    with pytest.raises(ValueError, match=message):
        sg.thesis.contact_patch_2d(**args, n_points=5, profile=profile)
    with pytest.raises(ValueError, match=message):
        _core.contact_patch_2d(*args.values(), 5, profile)
