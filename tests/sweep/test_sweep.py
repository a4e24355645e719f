"""Sweeps and θ_max maps of the closed-form models: the kernel against per-cell calls and the
reference layer, thread-count independence, cancellation and argument errors."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from _interrupt import interrupt_after_first

import softgrasp_rs
from softgrasp_rs import reference
from softgrasp_rs.sweep import GridTooLargeError, SweepResult, load_sweep

R = 3.0
THETA = np.linspace(0.0, np.pi / 2, 91)
MU = np.linspace(0.05, 1.5, 59)
S = np.linspace(0.0, 1.0, 21)

REFERENCE = {
    "centre": lambda mu, s: reference.theta_max_centre(mu) + 0.0 * s,
    "top": lambda mu, s: reference.theta_max_top(mu, s, R),
    "bottom": lambda mu, s: reference.theta_max_bottom(mu, s, R),
}


S_ORDERS = {
    "increasing": S,
    "decreasing": S[::-1].copy(),
    "shuffled": np.random.default_rng(1).permutation(S),
    "repeats": np.array([0.5, 0.0, 0.5, 1.0, 0.25, 0.25]),
}


@pytest.mark.parametrize("order", S_ORDERS)
@pytest.mark.parametrize("model", ["centre", "top", "bottom"])
def test_sweep_equals_per_cell_kernel(model: str, order: str) -> None:
    s = S_ORDERS[order]
    res = softgrasp_rs.sweep(THETA, MU, s, radius=R, model=model)
    assert isinstance(res, SweepResult)
    assert res.force_closure.shape == (91, 59, s.size)
    assert res.force_closure.dtype == np.bool_ and res.force_closure.flags.c_contiguous
    mu_g, s_g = np.meshgrid(MU, s, indexing="ij")
    limit = softgrasp_rs.thesis.theta_max_closed_form(mu_g, s_g, R, model)
    expected = THETA[:, None, None] < limit[None]
    np.testing.assert_array_equal(res.force_closure, expected)
    assert expected.any() and not expected.all()


@pytest.mark.parametrize("model", ["centre", "top", "bottom"])
def test_sweep_agrees_with_reference_layer(model: str) -> None:
    res = softgrasp_rs.sweep(THETA, MU, S, radius=R, model=model)
    mu_g, s_g = np.meshgrid(MU, S, indexing="ij")
    limit = REFERENCE[model](mu_g, s_g)
    expected = THETA[:, None, None] < limit[None]
    # libm and NumPy may round atan differently in the last bit: ignore cells within 1e-12.
    clear = np.abs(THETA[:, None, None] - limit[None]) > 1e-12
    np.testing.assert_array_equal(res.force_closure[clear], expected[clear])


@pytest.mark.parametrize("model", ["centre", "top", "bottom"])
def test_theta_max_closed_form_map_is_the_reference(model: str) -> None:
    got = softgrasp_rs.theta_max(MU, S, radius=R, model=model)
    assert got.shape == (59, 21) and got.dtype == np.float64
    mu_g, s_g = np.meshgrid(MU, S, indexing="ij")
    np.testing.assert_allclose(got, REFERENCE[model](mu_g, s_g), rtol=0, atol=1e-14)
    np.testing.assert_array_equal(
        got, softgrasp_rs.thesis.theta_max_closed_form(mu_g, s_g, R, model)
    )


def test_theta_max_thesis_table_8() -> None:
    # Table 8 (degrees): 30A 39.7 / 43.5 / 35.9, 15A 49.0 / 55.1 / 43.0.
    mu = [0.8310, 1.1509]
    for model, want in [("centre", (39.7, 49.0)), ("bottom", (43.5, 55.1)), ("top", (35.9, 43.0))]:
        got = np.degrees(softgrasp_rs.theta_max(mu, [0.39919, 0.63380], model=model, radius=3.0))
        assert got[0, 0] == pytest.approx(want[0], abs=0.05)
        assert got[1, 1] == pytest.approx(want[1], abs=0.05)


@pytest.mark.parametrize("model", ["centre", "bottom"])
def test_identical_for_any_thread_count(model: str) -> None:
    theta = np.linspace(0, np.pi / 2, 181)
    mu = np.linspace(0.0, 1.5, 301)
    s = np.linspace(0.0, 1.0, 101)
    one = softgrasp_rs.sweep(theta, mu, s, model=model, n_threads=1, radius=3.0).force_closure
    for n in (2, 4):
        other = softgrasp_rs.sweep(theta, mu, s, model=model, n_threads=n, radius=3.0).force_closure
        assert np.array_equal(one, other), n
    m1 = softgrasp_rs.theta_max(mu, s, model=model, n_threads=1, radius=3.0)
    for n in (2, 4):
        assert (
            softgrasp_rs.theta_max(mu, s, model=model, n_threads=n, radius=3.0).tobytes()
            == m1.tobytes()
        )


def test_progress_is_reported_and_monotone() -> None:
    calls: list[tuple[int, int]] = []
    theta = np.linspace(0, np.pi / 2, 91)
    mu = np.linspace(0.0, 1.5, 400)
    s = np.linspace(0.0, 1.0, 400)
    softgrasp_rs.sweep(
        theta, mu, s, model="bottom", progress=lambda d, t: calls.append((d, t)), radius=3.0
    )
    total = theta.size * mu.size * s.size
    assert calls[0] == (0, total) and calls[-1] == (total, total)
    assert len(calls) > 2, "a 14.6 M cell grid runs in several chunks"
    assert all(a[0] < b[0] for a, b in itertools.pairwise(calls))


def test_progress_raising_keyboard_interrupt_stops_between_chunks() -> None:
    calls: list[int] = []
    progress = interrupt_after_first(calls)

    theta = np.linspace(0, np.pi / 2, 91)
    mu = np.linspace(0.0, 1.5, 400)
    s = np.linspace(0.0, 1.0, 400)
    out = np.zeros((91, 400, 400), dtype=bool)
    with pytest.raises(KeyboardInterrupt) as info:
        softgrasp_rs.sweep(theta, mu, s, model="bottom", progress=progress, out=out, radius=3.0)
    assert info.value.cells_done == calls[-1]
    assert len(calls) == 2
    done = calls[-1]
    assert 0 < done < out.size, "stopped before completing"
    full = softgrasp_rs.sweep(theta, mu, s, model="bottom", radius=3.0).force_closure
    np.testing.assert_array_equal(out.reshape(-1)[:done], full.reshape(-1)[:done])


def test_sweep_partial_keeps_finished_chunks(tmp_path) -> None:
    from softgrasp_rs.sweep import sweep_partial

    def progress(done: int, total: int) -> None:
        if done > 0:
            raise KeyboardInterrupt

    theta = np.linspace(0, np.pi / 2, 91)
    mu = np.linspace(0.0, 1.5, 400)
    s = np.linspace(0.0, 1.0, 400)
    res, exc = sweep_partial(theta, mu, s, model="top", progress=progress, radius=3.0)
    assert isinstance(exc, KeyboardInterrupt)
    assert not res.complete and 0 < res.cells_done < res.force_closure.size
    path = res.save(tmp_path / "partial.npz")
    back = load_sweep(path)
    assert not back.complete and back.cells_done == res.cells_done
    np.testing.assert_array_equal(back.force_closure, res.force_closure)


def test_save_and_load_round_trip(tmp_path) -> None:
    res = softgrasp_rs.sweep(THETA, MU, S, model="top", radius=3.0)
    back = load_sweep(res.save(tmp_path / "s.npz"))
    assert back.model == "top" and back.radius == R and back.complete
    np.testing.assert_array_equal(back.force_closure, res.force_closure)
    np.testing.assert_array_equal(back.theta, THETA)
    on_axis = back.theta_max_on_axis()
    exact = softgrasp_rs.theta_max(MU, S, model="top", radius=3.0)
    ok = ~np.isnan(on_axis)
    assert np.all(on_axis[ok] < exact[ok]) and np.all(exact[ok] - on_axis[ok] <= THETA[1] + 1e-12)


def test_memmap_output_is_filled_in_place(tmp_path) -> None:
    path = tmp_path / "fc.npy"
    out = np.lib.format.open_memmap(path, mode="w+", dtype=np.bool_, shape=(91, 59, 21))
    softgrasp_rs.sweep(THETA, MU, S, model="bottom", out=out, radius=3.0)
    out.flush()
    expected = softgrasp_rs.sweep(THETA, MU, S, model="bottom", radius=3.0).force_closure
    np.testing.assert_array_equal(np.load(path), expected)


BAD_AXES = [
    (dict(theta=[]), "theta axis must not be empty"),
    (dict(mu=[]), "mu axis must not be empty"),
    (dict(arc_length=np.array([])), "arc_length axis must not be empty"),
    (dict(theta=[0.0, math.nan]), "finite"),
    (dict(mu=[0.1, math.inf]), "finite"),
    (dict(theta=[0.3, 0.1]), "strictly increasing"),
    (dict(theta=[0.1, 0.1]), "strictly increasing"),
    (dict(theta=[0.0, 2.0]), "pi/2"),
    (dict(theta=[-0.1, 0.2]), "pi/2"),
    (dict(mu=[-0.1, 0.5]), "mu must be >= 0"),
    (dict(arc_length=[0.0, 19.0]), r"2\*pi\*R"),
    (dict(arc_length=[-0.1]), r"2\*pi\*R"),
    (dict(theta=np.zeros((2, 2))), "1-D"),
    (dict(radius=0.0), "radius"),
    (dict(radius=math.nan), "radius"),
    (dict(model="nope"), "unknown model"),
    (dict(n_points=1), "n_points"),
    (dict(n_threads=0), "n_threads"),
]


@pytest.mark.parametrize(("kwargs", "message"), BAD_AXES)
def test_bad_axes_give_clear_value_errors(kwargs: dict, message: str) -> None:
    args = dict(theta=THETA, mu=MU, arc_length=S, radius=R, model="bottom")
    args.update(kwargs)
    with pytest.raises(ValueError, match=message):
        softgrasp_rs.sweep(**args)


def test_bad_types() -> None:
    with pytest.raises(TypeError):
        softgrasp_rs.sweep(["a"], MU, S, radius=3.0)
    with pytest.raises(TypeError):
        softgrasp_rs.sweep(THETA, MU, S, n_threads=1.5, radius=3.0)


def test_absurd_grid_is_refused_up_front_with_its_size() -> None:
    big = np.linspace(0, 1.5, 100_000)
    with pytest.raises(GridTooLargeError, match=r"909\.5 TiB") as info:
        softgrasp_rs.sweep(big, big, np.linspace(0, 1, 100_000), model="centre", radius=3.0)
    assert isinstance(info.value, ValueError) and isinstance(info.value, MemoryError)
    with pytest.raises(ValueError, match="max_bytes"):
        softgrasp_rs.sweep(THETA, MU, S, model="centre", max_bytes=1000, radius=3.0)
    with pytest.raises(ValueError, match="max_bytes"):
        softgrasp_rs.theta_max(big, big, model="centre", radius=3.0)


def test_kernel_refuses_oversize_too() -> None:
    from softgrasp_rs import _core

    out = np.zeros((91, 59, 21), dtype=bool)
    with pytest.raises(MemoryError, match="max_bytes"):
        _core.sweep(out, THETA, MU, S, R, "centre", 8, None, None, 1000)
    with pytest.raises(ValueError, match="shape"):
        _core.sweep(np.zeros((2, 2, 2), dtype=bool), THETA, MU, S, R, "centre", 8)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        (dict(mu=[]), "empty"),
        (dict(mu=[math.nan]), "finite"),
        (dict(mu=[-1.0]), ">= 0"),
        (dict(arc_length=[100.0]), "2\\*pi\\*R"),
        (dict(tol=0.0), "tol"),
        (dict(tol=math.nan), "tol"),
        (dict(model="middle"), "unknown model"),
    ],
)
def test_theta_max_bad_arguments(kwargs: dict, message: str) -> None:
    args = dict(mu=MU, arc_length=S, radius=R, model="bottom")
    args.update(kwargs)
    with pytest.raises(ValueError, match=message):
        softgrasp_rs.theta_max(**args)


def test_theta_max_accepts_unsorted_axes_and_scalars() -> None:
    mu = np.array([0.8310, 0.11687, 1.1509])
    got = softgrasp_rs.theta_max(mu, 0.4, model="bottom", radius=3.0)
    assert got.shape == (3, 1)
    np.testing.assert_allclose(got[:, 0], np.arctan(mu) + 0.4 / 6, atol=1e-15)


def test_read_only_or_misshapen_out_is_refused() -> None:
    out = np.zeros((91, 59, 21), dtype=bool)
    out.flags.writeable = False
    with pytest.raises(ValueError, match="writeable"):
        softgrasp_rs.sweep(THETA, MU, S, model="top", out=out, radius=3.0)
    with pytest.raises(ValueError, match="shape"):
        softgrasp_rs.sweep(
            THETA, MU, S, model="top", out=np.zeros((91, 59, 20), dtype=bool), radius=3.0
        )
    with pytest.raises(ValueError, match="bool"):
        softgrasp_rs.sweep(THETA, MU, S, model="top", out=np.zeros((91, 59, 21)), radius=3.0)
