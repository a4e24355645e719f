"""Force-closure and ε speed: the Rust kernel vs SciPy Qhull vs HiGHS linprog, in one run.

Run after a release build::

    maturin develop --release
    python benchmarks/bench_closure.py [--quick]

Problems (geometry exactly as in the project's force_closure_baselines.md): R = 3, contacts at
±θ on a disk, inward normals, cone edges n ± μ t, planar wrench (f_x, f_y, p_x f_y − p_y f_x).

* P1: two point contacts, 4 × 3.
* P2: each finger an arc of length s = 1 centred at θ, N = 8, 32, 128 samples by
  ``linspace(θ − s/2R, θ + s/2R, N)`` (ends included), 2 edges each: 4N × 3.
* P3 soft: the same contacts in the z = 0 section of a cylinder, 8-edge pyramids
  n + μ(cos φ ẑ + sin φ (n × ẑ)), wrench (f, p × f), plus ±γ n torques (γ = π r² μ,
  r = 0.5): 20 × 6.

Each method runs on the same 64 random (θ, μ) cases. Reported: the median over repetitions
of the time per test (µs). The kernel is timed per call (``force_closure``: includes the
Python-call and validation overhead) and through the batch API (``force_closure_batch`` on one
core, ``RAYON_NUM_THREADS=1`` is set below, so the kernel cost per set is visible). ε is compared
with two Python facet-enumeration approaches: the vectorised one,
``min(-ConvexHull(W).equations[:, -1])`` (Qhull computes every facet plane in C), and a
per-facet Python loop in the style of Dex-Net's ``ferrari_canny_L1`` (Qhull for the facets, then
one small linear-algebra step per facet in Python; Dex-Net solves a QP per facet, which is
slower still, so this baseline is the kinder one).
"""

from __future__ import annotations

import os

os.environ.setdefault("RAYON_NUM_THREADS", "1")

import argparse
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np
from scipy.spatial import ConvexHull, QhullError

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "closure"))

from test_closure_oracles import arc_wrenches, lp_maxt_fc, p3_wrenches

import softgrasp_rs as sg

R = 3.0
ARC = 1.0
TIP = 0.5


def planar_set(theta: float, mu: float, n: int) -> np.ndarray:
    """P1 (n = 1) or P2 (n samples per finger, arcs of length ARC)."""
    return arc_wrenches(theta, mu, ARC, n, R)


def spatial_soft_set(theta: float, mu: float, m: int = 8) -> np.ndarray:
    """P3 soft: 2 × (8 pyramid edges) + 2 × ±γn = 20 × 6."""
    return p3_wrenches(theta, mu, R, TIP, m, soft=True)


def qhull_fc(w: np.ndarray) -> bool:
    try:
        return bool(np.all(ConvexHull(w).equations[:, -1] < -1e-9))
    except QhullError:
        return False


def qhull_eps(w: np.ndarray) -> float:
    """The Python facet-enumeration approach to Ferrari–Canny ε."""
    try:
        off = -ConvexHull(w).equations[:, -1]
    except QhullError:
        return 0.0
    return float(max(off.min(), 0.0))


def facet_loop_eps(w: np.ndarray) -> float:
    """ε by a per-facet Python loop: each facet plane from its vertices (SVD), min distance."""
    try:
        hull = ConvexHull(w)
    except QhullError:
        return 0.0
    inside = w[hull.vertices].mean(axis=0)  # a point inside the hull, to orient the facets
    best = np.inf
    for simplex in hull.simplices:
        v = w[simplex]
        _, sv, vt = np.linalg.svd(v[1:] - v[0])
        if sv[-1] <= 1e-12 * sv[0]:
            continue  # a flat sliver of a triangulated facet: its neighbours carry the plane
        normal = vt[-1]
        if normal @ (inside - v[0]) > 0.0:
            normal = -normal  # point it outwards
        offset = float(normal @ v[0])  # distance of the origin behind this facet
        if offset <= 1e-9:  # the origin on or outside this facet: no force closure
            return 0.0
        best = min(best, offset)
    return float(best)


# lp_maxt of force_closure_baselines.md, as the oracle tests run it (on the rows as given).
highs_fc = lp_maxt_fc


def median_time(fn: Callable[[], object], n_calls: int, reps: int) -> float:
    """Median over `reps` repetitions of the time of one of `n_calls` calls (seconds)."""
    times = []
    for _ in range(reps):
        t0 = time.perf_counter()
        fn()
        times.append((time.perf_counter() - t0) / n_calls)
    return float(np.median(times))


def per_set(f: Callable[[np.ndarray], object], sets: Sequence[np.ndarray], loops: int):
    def run() -> None:
        for _ in range(loops):
            for w in sets:
                f(w)

    return run, loops * len(sets)


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="fewer repetitions")
    ap.add_argument("--reps", type=int, default=None)
    ap.add_argument("--per-call", action="store_true", help="only the per-call overhead rows")
    args = ap.parse_args(argv)
    reps = args.reps or (3 if args.quick else 9)
    rng = np.random.default_rng(2026)
    cases = np.column_stack([rng.uniform(0.02, 1.5, 64), rng.uniform(0.05, 1.5, 64)])
    if args.per_call:
        per_call_rows(cases, reps)
        return 0

    problems = [("P1 2 point contacts", [planar_set(t, m, 1) for t, m in cases])]
    for n in (8, 32, 128):
        problems.append((f"P2 N={n}", [planar_set(t, m, n) for t, m in cases]))
    problems.append(("P3 soft 20x6", [spatial_soft_set(t, m) for t, m in cases]))

    print(f"softgrasp_rs {sg.__version__}; median of {reps} repetitions; 64 (θ, μ) cases each")
    print("times in µs per test; ratio = baseline / kernel (batch API, 1 thread)\n")
    head = (
        f"{'problem':<22}{'W':>8}{'FC%':>5}{'kernel':>9}{'batch':>9}{'qhull':>9}{'highs':>9}"
        f"{'×qhull':>8}{'×highs':>8} | {'ε kern':>8}{'ε batch':>8}{'ε qhull':>9}{'×':>7}"
    )
    print(head)
    print("-" * len(head))
    for name, sets in problems:
        batch = np.stack(sets)
        # Same answers first (outside a boundary band there must be no disagreement).
        fc_k = sg.force_closure_batch(batch)
        fc_q = np.array([qhull_fc(w) for w in sets])
        eps_k = sg.epsilon_quality_batch(batch)
        eps_q = np.array([qhull_eps(w) for w in sets])
        agree = int(np.sum(fc_k == fc_q))
        eps_err = float(np.max(np.abs(eps_k - eps_q)))

        scale = max(1, 512 // batch.shape[1])
        loop_k = max(1, 20 * scale)

        def batched(f: Callable[[np.ndarray], object], b: np.ndarray = batch, k: int = 16):
            """k calls on the same 64 sets (kept in cache, as for the other methods)."""

            def run() -> None:
                for _ in range(k):
                    f(b)

            return run, k * len(b)

        # Interleaved: every repetition times every method once, so that the machine's noise
        # hits all of them alike; the figure per method is the median over repetitions.
        timers = {
            "kern": per_set(sg.force_closure, sets, loop_k),
            "batch": batched(sg.force_closure_batch),
            "qhull": per_set(qhull_fc, sets, 2),
            "highs": per_set(highs_fc, sets[:16], 1),
            "e_kern": per_set(sg.epsilon_quality, sets, max(1, loop_k // 2)),
            "e_batch": batched(sg.epsilon_quality_batch),
            "e_qhull": per_set(qhull_eps, sets, 2),
            "e_loop": per_set(facet_loop_eps, sets[:8], 1),
        }
        samples: dict[str, list[float]] = {k: [] for k in timers}
        for _ in range(reps):
            for key, (fn, n_calls) in timers.items():
                samples[key].append(median_time(fn, n_calls, 1))
        med = {k: float(np.median(v)) for k, v in samples.items()}
        t_kern, t_batch, t_q, t_h = med["kern"], med["batch"], med["qhull"], med["highs"]
        t_ek, t_eb, t_eq = med["e_kern"], med["e_batch"], med["e_qhull"]
        us = 1e6
        print(
            f"{name:<22}{f'{batch.shape[1]}x{batch.shape[2]}':>8}{100 * fc_k.mean():>5.0f}"
            f"{t_kern * us:>9.2f}{t_batch * us:>9.3f}{t_q * us:>9.1f}{t_h * us:>9.1f}"
            f"{t_q / t_batch:>8.0f}{t_h / t_batch:>8.0f} | {t_ek * us:>8.2f}{t_eb * us:>8.3f}"
            f"{t_eq * us:>9.1f}{t_eq / t_eb:>7.0f}"
        )
        print(f"{'':<22}agreement with Qhull {agree}/64, max |ε − ε_qhull| = {eps_err:.1e}")
        loop_err = max(abs(facet_loop_eps(w) - e) for w, e in zip(sets[:8], eps_k, strict=False))
        print(
            f"{'':<22}ε by a per-facet Python loop: {med['e_loop'] * us:.1f} µs, "
            f"{med['e_loop'] / t_eb:.0f}× the kernel (max |Δε| on 8 sets {loop_err:.1e})"
        )
    print(
        "\nkernel = one Python call per set (incl. validation); batch = force_closure_batch "
        "per set; ×qhull, ×highs and ε × use the batch time."
    )
    per_call_rows(cases, reps)
    return 0


def per_call_rows(cases: np.ndarray, reps: int) -> None:
    """Per-call cost of one Python call on a (128, 3) set (P2, N = 32) against the batch API's
    per-set time measured in the same run (issue 9: within 0.5 µs).

    Both are the *fastest* of ``max(reps, 41)`` interleaved repetitions of 20 passes over the
    64 sets: on a shared machine the minimum is the cost of the call, the median mostly the
    neighbours' load.
    """
    sets = [planar_set(t, m, 32) for t, m in cases]
    batch = np.stack(sets)
    assert batch.shape[1:] == (128, 3)
    reps = max(reps, 41)
    print(f"\nper-call overhead on a (128, 3) set (P2 N=32), fastest of {reps} repetitions")
    head = (
        f"{'call':<26}{'per call':>10}{'batch/set':>11}{'overhead':>10}{'ratio':>8}"
        f"{'qhull':>10}{'× qhull':>9}"
    )
    print(head)
    print("-" * len(head))
    for name, one, many, hull in (
        ("force_closure", sg.force_closure, sg.force_closure_batch, qhull_fc),
        ("epsilon_quality", sg.epsilon_quality, sg.epsilon_quality_batch, qhull_eps),
    ):
        timers = {"one": per_set(one, sets, 20), "qhull": per_set(hull, sets, 1)}

        def run(f: Callable[[np.ndarray], object] = many, k: int = 20) -> None:
            for _ in range(k):
                f(batch)

        timers["many"] = (run, 20 * len(batch))
        samples: dict[str, list[float]] = {k: [] for k in timers}
        for _ in range(reps):
            for key, (fn, n_calls) in timers.items():
                samples[key].append(median_time(fn, n_calls, 1))
        t_one, t_many, t_hull = (min(samples[k]) for k in ("one", "many", "qhull"))
        us = 1e6
        print(
            f"{name + ' (128x3)':<26}{t_one * us:>10.3f}{t_many * us:>11.3f}"
            f"{(t_one - t_many) * us:>10.3f}{t_one / t_many:>8.2f}"
            f"{t_hull * us:>10.1f}{t_hull / t_one:>8.0f}×"
        )
    print(
        "overhead = per call − batch per set (µs); ratio = per call / batch per set; "
        "× qhull = SciPy Qhull's time per set (force closure: facet offsets < −1e-9; ε: "
        "the smallest facet offset) / one Python call's"
    )


if __name__ == "__main__":
    raise SystemExit(main())
