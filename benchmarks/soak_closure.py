"""Soak test: the kernel's force closure and ε against SciPy Qhull on many random wrench sets.

    python benchmarks/soak_closure.py [--seeds 100] [--sets 80]

Uses the random set kinds of ``tests/closure/test_closure_oracles.py`` (FC and not, one-sided,
rank-deficient, duplicates and zero rows, sizes spanning 12 decades, thin) and its
near-flat contact-patch sets (``patch_sets``), planar and spatial, more of them than the
test-suite runs. Prints the number of force-closure answers
that disagree with Qhull outside the band |margin − FC_TOL| ≤ 1e-10 and the worst
|ε − ε_Qhull| / max‖w‖ over the sets clearly in force closure (margin > 1e-8), per kind of
set. Exits 1 on a disagreement (force closure, or ε off by more than 1e-9 max‖w‖). Not part
of CI: a few minutes at the defaults.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "closure"))

from test_closure_oracles import patch_sets, qhull_depth, qhull_margin, random_sets

import softgrasp_rs as sg

# An ε this far from Qhull's (relative to the largest wrench) is a disagreement, not rounding.
EPS_OFF = 1e-9


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seeds", type=int, default=100)
    ap.add_argument("--sets", type=int, default=80, help="random sets per seed and dimension")
    args = ap.parse_args(argv)
    bad = bad_eps = no_hull = 0
    for d in (3, 6):
        for kind, make in (("random", random_sets), ("patch", patch_sets)):
            worst, n, n_fc = 0.0, 0, 0
            for seed in range(args.seeds):
                n_sets = args.sets if kind == "random" else max(1, args.sets // 4)
                for w in make(np.random.default_rng(1000 + seed), d, n_sets):
                    n += 1
                    m = qhull_margin(w)
                    if abs(m - sg.FC_TOL) > 1e-10 and sg.force_closure(w) != (m > sg.FC_TOL):
                        bad += 1
                        print(f"d = {d}: force closure disagrees (Qhull margin {m:.3e})")
                    if m > 1e-8:
                        q = qhull_depth(w)
                        if not np.isfinite(q):
                            no_hull += 1  # Qhull refused the raw set (precision): no oracle
                            continue
                        n_fc += 1
                        err = abs(sg.epsilon_quality(w) - q)
                        err /= float(np.max(np.linalg.norm(w, axis=1)))
                        worst = max(worst, err)
                        bad_eps += err > EPS_OFF
            print(
                f"d = {d}, {kind} sets: {n} ({n_fc} clearly in force closure); "
                f"worst |eps - eps_qhull| / max|w| = {worst:.1e}"
            )
    print(f"force-closure disagreements outside the band: {bad}")
    print(f"eps off Qhull's by more than {EPS_OFF:.0e} max|w|: {bad_eps}")
    print(f"sets in force closure whose raw hull Qhull could not build (not compared): {no_hull}")
    return 1 if bad or bad_eps else 0


if __name__ == "__main__":
    raise SystemExit(main())
