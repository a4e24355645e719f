"""Sweep and θ_max-map throughput: the Rust kernel vs NumPy and a SciPy Qhull loop, in one run.

Run after a release build::

    maturin develop --release
    python benchmarks/bench_sweep.py [--quick]

Measured, all on this machine in this run:

1. memory bandwidth: ``numpy.copyto`` of a 512 MiB float64 array (read + write bytes / s);
2. closed form ``θ < atan μ + s/2R`` (bottom point, eq. 22) on a θ × μ × s grid: the kernel
   (1 and 2 threads) vs the NumPy broadcast over the same grid, cells/s and output bytes/s
   against the bandwidth;
3. the rigorous set-of-cones test (N = 8 points per finger): the kernel's sweep (1 and 2
   threads) vs a Python loop over cells calling ``scipy.spatial.ConvexHull`` (Qhull) on the
   same wrenches, per-cell time ratio;
4. peak memory (``VmHWM`` of a fresh child process per case) against the output size;
5. the 2000 μ × 2000 s rigorous θ_max map (tolerance 1e-6 rad), 2 threads (and 1 thread on a
   tenth of it, scaled).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import resource
import subprocess
import sys
import time

import numpy as np

import softgrasp_rs as sg

R = 3.0


def best(f, repeat: int = 3) -> float:
    """Best wall time of ``repeat`` calls, seconds."""
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times)


CPU: dict[int, float] = {}


def best_pair(f1, f2, repeat: int = 5) -> tuple[float, float]:
    """Best wall times of ``f1`` and ``f2`` run alternately (fairer on a shared machine).

    The CPU time (all threads) of each best run is left in ``CPU[1]`` and ``CPU[2]``: on a
    machine shared with other processes the wall-time ratio understates the speed-up, while
    ``CPU[2] / CPU[1]`` shows the parallel overhead.
    """
    t1: list[tuple[float, float]] = []
    t2: list[tuple[float, float]] = []
    for _ in range(repeat):
        for f, times in ((f1, t1), (f2, t2)):
            c, t = time.process_time(), time.perf_counter()
            f()
            times.append((time.perf_counter() - t, time.process_time() - c))
    (w1, c1), (w2, c2) = min(t1), min(t2)
    CPU[1], CPU[2] = c1, c2
    return w1, w2


def bandwidth(n_bytes: int = 512 << 20) -> float:
    src = np.ones(n_bytes // 8)
    dst = np.empty_like(src)
    t = best(lambda: np.copyto(dst, src))
    return 2 * n_bytes / t


def grid(n_theta: int, n_mu: int, n_s: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    return (
        np.linspace(0, np.pi / 2, n_theta),
        np.linspace(0.05, 1.5, n_mu),
        np.linspace(0.0, 1.0, n_s),
    )


def numpy_closed_form(theta, mu, s) -> np.ndarray:
    return theta[:, None, None] < (np.arctan(mu)[:, None] + s[None, :] / (2 * R))[None]


def qhull_cell(theta: float, mu: float, s: float, n: int) -> bool:
    from scipy.spatial import ConvexHull, QhullError

    beta = s / (2 * R)
    u = np.linspace(-1.0, 1.0, n)
    phis = np.concatenate([theta + beta * u, np.pi - theta + beta * u])
    p = R * np.stack([np.cos(phis), np.sin(phis)], axis=1)
    nrm = -p / R
    t = np.stack([-nrm[:, 1], nrm[:, 0]], axis=1)
    rows = []
    for sign in (1.0, -1.0):
        f = nrm + sign * mu * t
        rows.append(np.column_stack([f, (p[:, 0] * f[:, 1] - p[:, 1] * f[:, 0]) / R]))
    w = np.vstack(rows)
    w /= np.linalg.norm(w, axis=1, keepdims=True)
    try:
        hull = ConvexHull(w)
    except QhullError:
        return False
    return bool(np.all(hull.equations[:, -1] < -1e-9))


def vm_hwm() -> int:
    """Peak resident set of this process in bytes (Linux ``VmHWM``; ru_maxrss otherwise).

    ``ru_maxrss`` survives ``exec`` on Linux, so a child would report its parent's peak.
    """
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024


def child(case: str, n_theta: int, n_mu: int, n_s: int) -> None:
    """Run one case in this (fresh) process and print its peak RSS in bytes."""
    th, mu, s = grid(n_theta, n_mu, n_s)
    sg.sweep(
        th[:2], mu[:2], s[:2], model=case_model(case), radius=3.0
    )  # warm up: load, thread pool
    base = vm_hwm()
    if case == "kernel":
        sg.sweep(th, mu, s, model="bottom", n_threads=2, radius=3.0)
    elif case == "numpy":
        numpy_closed_form(th, mu, s)
    elif case == "rigorous":
        sg.sweep(th, mu, s, model="set_of_cones", n_threads=2, radius=3.0)
    print(json.dumps({"base": base, "peak": vm_hwm()}))


def case_model(case: str) -> str:
    return "set_of_cones" if case == "rigorous" else "bottom"


def peak_memory(case: str, dims: tuple[int, int, int]) -> dict[str, int]:
    out = subprocess.run(
        [sys.executable, __file__, "--child", case, *map(str, dims)],
        capture_output=True,
        text=True,
        check=True,
    )
    return json.loads(out.stdout)


def mib(n: float) -> str:
    return f"{n / 2**20:8.1f} MiB"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--quick", action="store_true", help="smaller grids")
    parser.add_argument("--child", nargs=4, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        child(args.child[0], *map(int, args.child[1:]))
        return

    print(
        f"softgrasp_rs {sg.__version__}; cores: {len(os.sched_getaffinity(0))}; "
        f"load average {os.getloadavg()[0]:.2f}"
    )
    bw = bandwidth()
    print(f"\n1. memory bandwidth (numpy copy of 512 MiB): {bw / 1e9:.2f} GB/s")

    dims = (91, 1000, 1000) if args.quick else (91, 2000, 2000)
    th, mu, s = grid(*dims)
    cells = math.prod(dims)
    print(f"\n2. closed form (eq. 22) on {dims[0]} x {dims[1]} x {dims[2]} = {cells:.3g} cells")
    t_np = best(lambda: numpy_closed_form(th, mu, s))
    t_k1, t_k2 = best_pair(
        lambda: sg.sweep(th, mu, s, model="bottom", n_threads=1, radius=3.0),
        lambda: sg.sweep(th, mu, s, model="bottom", n_threads=2, radius=3.0),
    )
    differ = int(
        np.count_nonzero(
            sg.sweep(th, mu, s, model="bottom", radius=3.0).force_closure
            != numpy_closed_form(th, mu, s)
        )
    )  # libm and NumPy may round atan differently in the last bit on exact ties
    print(f"   cells where kernel and NumPy differ: {differ}")
    buf = np.ones(dims, dtype=bool)  # touched: no page faults
    t_o1, t_o2 = best_pair(
        lambda: sg.sweep(th, mu, s, model="bottom", n_threads=1, out=buf, radius=3.0),
        lambda: sg.sweep(th, mu, s, model="bottom", n_threads=2, out=buf, radius=3.0),
    )
    for name, t in [
        ("NumPy broadcast", t_np),
        ("kernel, 1 thread", t_k1),
        ("kernel, 2 threads", t_k2),
        ("kernel, 1 thread, into a touched out=", t_o1),
        ("kernel, 2 threads, into a touched out=", t_o2),
    ]:
        print(
            f"   {name:<38} {t:7.3f} s  {cells / t / 1e9:6.2f} Gcells/s  "
            f"output {cells / t / 1e9:5.2f} GB/s = {cells / t / bw:5.1%} of bandwidth"
        )
    print(
        f"   ratio kernel(2 threads)/NumPy: {t_np / t_k2:.2f}x faster; "
        f"2 vs 1 thread: {t_k1 / t_k2:.2f}x"
    )

    small = (91, 146, 101) if not args.quick else (46, 73, 51)
    th, mu, s = grid(*small)
    cells = math.prod(small)
    print(f"\n3. rigorous set of cones (N = 8 per finger), kernel sweep on {small} = {cells} cells")
    r1, r2 = best_pair(
        lambda: sg.sweep(th, mu, s, n_threads=1, radius=3.0),
        lambda: sg.sweep(th, mu, s, n_threads=2, radius=3.0),
    )
    rng = np.random.default_rng(0)
    n_q = 300 if not args.quick else 100
    picks = [(rng.choice(th), rng.choice(mu), rng.choice(s)) for _ in range(n_q)]
    t = time.perf_counter()
    q = [qhull_cell(a, b, c, 8) for a, b, c in picks]
    t_q = (time.perf_counter() - t) / n_q
    res = sg.sweep(th, mu, s, radius=3.0).force_closure
    agree = sum(
        qv == res[np.searchsorted(th, a), np.searchsorted(mu, b), np.searchsorted(s, c)]
        for qv, (a, b, c) in zip(q, picks, strict=True)
    )
    print(
        f"   kernel, 1 thread   {r1 / cells * 1e9:8.1f} ns/cell ({cells / r1 / 1e6:.2f} Mcells/s)"
    )
    print(
        f"   kernel, 2 threads  {r2 / cells * 1e9:8.1f} ns/cell ({cells / r2 / 1e6:.2f} Mcells/s)"
    )
    print(
        f"   SciPy Qhull loop   {t_q * 1e9:8.0f} ns/cell ({n_q} random cells; "
        f"{agree}/{n_q} agree with the kernel)"
    )
    print(
        f"   ratio Qhull/kernel per cell: {t_q / (r1 / cells):.0f}x (1 thread), "
        f"{t_q / (r2 / cells):.0f}x (2 threads); 2 vs 1 thread: {r1 / r2:.2f}x"
    )
    print(
        f"   CPU time of those runs: 1 thread {CPU[1]:.3f} s, 2 threads {CPU[2]:.3f} s "
        f"(2 threads busy {CPU[2] / r2:.2f} cores on average)"
    )

    print("\n4. peak memory (fresh process each; RSS)")
    big = dims
    for case, d in [("kernel", big), ("numpy", big), ("rigorous", small)]:
        m = peak_memory(case, d)
        out_bytes = math.prod(d)
        print(
            f"   {case:<9} output {mib(out_bytes)}  peak RSS {mib(m['peak'])} "
            f"(baseline {mib(m['base'])}; extra over output "
            f"{mib(m['peak'] - m['base'] - out_bytes)})"
        )

    n = 1000 if args.quick else 2000
    mu_m, s_m = np.linspace(0.05, 1.5, n), np.linspace(0.0, 1.0, n)
    print(f"\n5. rigorous theta_max map {n} mu x {n} s, tol 1e-6 rad, 2 threads")
    t = time.perf_counter()
    tm = sg.theta_max(mu_m, s_m, n_threads=2, radius=3.0)
    t_map = time.perf_counter() - t
    bottom = sg.theta_max(mu_m, s_m, model="bottom", radius=3.0)
    print(
        f"   {t_map:.1f} s ({n * n / t_map / 1e3:.0f} kcells/s); "
        f"max |set_of_cones - eq. 22| = {np.nanmax(np.abs(tm - bottom)):.2e} rad"
    )
    part = mu_m[: n // 10]
    m1, m2 = best_pair(
        lambda: sg.theta_max(part, s_m, n_threads=1, radius=3.0),
        lambda: sg.theta_max(part, s_m, n_threads=2, radius=3.0),
        repeat=3,
    )
    print(
        f"   on a tenth of it (best of 3, alternating): 1 thread {m1:.2f} s, 2 threads {m2:.2f} s, "
        f"2 vs 1 thread: {m1 / m2:.2f}x (2 threads busy {CPU[2] / m2:.2f} cores on average)"
    )
    print(f"\nload average at the end: {os.getloadavg()[0]:.2f} (other processes share the cores)")


if __name__ == "__main__":
    main()
