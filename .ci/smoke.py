"""Smoke test of an installed softgrasp_rs (run by .ci/wheels inside a fresh virtualenv).

Checks that the package imports from the virtualenv (not from a source tree), ships its
type stubs, data files and the simulation evidence ``softgrasp reproduce`` cites, answers a
force-closure question both ways, and solves one least-squeeze linear program to the
thesis's closed form. Exits non-zero on any failure.
"""

import math
import sys
from pathlib import Path

import numpy as np

import softgrasp_rs as sg

pkg = Path(sg.__file__).resolve().parent
assert Path(sys.prefix).resolve() in pkg.parents, f"imported from {pkg}, not the virtualenv"
shipped = (
    "_core.pyi",
    "py.typed",
    "data/setup.csv",
    "data/thesis_printed/table13_30a.csv",
    "reproduce/evidence/sim_thesis.json",  # the Drake study `softgrasp reproduce` cites
)
for name in shipped:
    assert (pkg / name).is_file(), f"installed package lacks {name}"
# the evidence is read from the installed copy, with its provenance, without Drake
from softgrasp_rs.reproduce import simulation  # noqa: E402

evidence = simulation.load_simulation()
assert evidence is not None, "reproduce finds no simulation evidence"
assert Path(simulation.evidence_path()).resolve().is_relative_to(pkg), simulation.evidence_path()
assert evidence.data["provenance"]["command"].startswith("python benchmarks/sim_thesis.py")

# Force closure: the six signed unit wrenches surround the origin; three of them do not.
assert sg.force_closure(np.vstack([np.eye(3), -np.eye(3)])) is True
assert sg.force_closure(np.eye(3)) is False

# The squeeze-force LP ("set_of_cones_free" always solves it) against its closed form for a
# vertical load, N = (W/2) cos(α + ω) / sin(α + ω − θ), α = atan μ, ω = s/(2R).
w, mu, s, r, theta = 0.25, 0.831, 0.399, 3.0, 0.3
n = float(
    sg.min_normal_force(
        weight=w,
        mu=mu,
        theta=theta,
        arc_length=s,
        radius=r,
        model="set_of_cones_free",
    )
)
beta = math.atan(mu) + s / (2 * r)
expect = 0.5 * w * math.cos(beta) / math.sin(beta - theta)
assert abs(n - expect) <= 1e-9 * expect, (n, expect)

print(f"smoke ok: softgrasp_rs {sg.__version__} on Python {sys.version.split()[0]} from {pkg}")
