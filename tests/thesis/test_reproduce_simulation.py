"""``softgrasp reproduce`` cites the committed Drake study (issue 17, item 5): read from the
shipped results file with its provenance, never by running Drake."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

from softgrasp_rs import reproduce
from softgrasp_rs.reproduce import report, simulation

ROOT = Path(__file__).resolve().parents[2]
RESULTS = ROOT / "benchmarks" / "results" / "sim_thesis.json"


def _claims():
    return reproduce.findings()[1]


def test_the_shipped_copy_is_the_committed_results_file():
    shipped = simulation.evidence_path()
    assert shipped.is_file()
    assert shipped.read_bytes() == RESULTS.read_bytes()  # `benchmarks/sim_thesis.py` writes both


def test_the_results_file_carries_its_provenance():
    sim = simulation.load_simulation()
    assert sim is not None
    p = sim.data["provenance"]
    for key in ("command", "date", "drake", "softgrasp_rs", "git_commit"):
        assert p[key]
    assert p["command"].startswith("python benchmarks/sim_thesis.py")
    assert f"Drake {p['drake']}" in sim.provenance and p["date"][:10] in sim.provenance


def test_claims_cite_the_simulated_numbers_without_running_drake(monkeypatch):
    # Drake is made unimportable: reproduce must only read the file
    monkeypatch.setitem(sys.modules, "pydrake", None)
    monkeypatch.delitem(sys.modules, "softgrasp_rs.sim", raising=False)
    got = _claims()
    assert "softgrasp_rs.sim" not in sys.modules
    results = json.loads(RESULTS.read_text(encoding="utf-8"))
    hold = {r["tip"]: r for r in results["holding_force"]}
    more = [c for c in got if c.line in (971, 973)]
    assert len(more) == 2
    for c in more:
        assert c.verdict == "refuted"
        for tip in ("30A", "15A"):
            assert f"{hold[tip]['sim_hydroelastic_N']:.3f} N simulated" in c.simulation
            assert f"eq. 29 {hold[tip]['kernel_N']['resultant']:.3f} N" in c.simulation
        assert c.simulation in c.evidence  # also in the long evidence
        assert "Drake 1." in c.simulation and "sim_thesis.json" in c.simulation
        assert c.as_dict()["simulation"] == c.simulation
        # the simulated force is the centre cone's (eq. 30), not eq. 29's
        for tip in ("30A", "15A"):
            h = hold[tip]
            assert h["sim_hydroelastic_N"] == pytest.approx(h["kernel_N"]["centre"], rel=0.01)
            assert h["sim_hydroelastic_N"] < 0.85 * h["kernel_N"]["resultant"]
    widens = next(c for c in got if c.line == 1053 and "widens" in c.quantity)
    squeeze = {(r["tip"], r["scale"]): r for r in results["squeeze"]}
    for (tip, scale), row in squeeze.items():
        assert f"simulated limit {row['sim_hydroelastic_theta_max_deg']:.2f}°" in widens.simulation
        assert f"{tip}, patch ×{scale:g}" in widens.simulation
    assert "issue 17" in widens.caveat and "slip just above" in widens.caveat
    # section 8's asymmetric squeeze test: eq. 31's limit, and 15A held past 90° pushing
    asym = {r["tip"]: r for r in results["asymmetric"] if r["scale"] == 1.0}
    over = [c for c in got if c.line in (1106, 1110)]
    assert len(over) == 3
    for c in over:
        for tip, row in asym.items():
            assert f"{tip}: simulated limit {row['sim_hydroelastic_theta_max_deg']:.2f}°" in (
                c.simulation
            )
            k = row["models_theta_max_deg"]
            assert row["sim_hydroelastic_theta_max_deg"] == pytest.approx(k["centre"], abs=0.05)
            assert row["sim_hydroelastic_theta_max_deg"] < k["bottom"] - 5.0
        held = [g["theta_deg"] for g in asym["15A"]["grid"] if g["verdict"] == "held"]
        assert max(held) > 90.0 and f"held at {max(held):.1f}°" in c.simulation
        assert "--asymmetric-only" in c.simulation
    # only the claims the study bears on cite it
    assert {c.line for c in got if c.simulation} == {971, 973, 1053, 1106, 1110}


def test_every_record_has_the_simulation_key():
    records, claims = reproduce.findings()
    keys = {frozenset(r.as_dict()) for r in records} | {frozenset(c.as_dict()) for c in claims}
    assert len(keys) == 1 and "simulation" in next(iter(keys))


def test_findings_show_the_simulation(tmp_path):
    records, got = reproduce.findings()
    text = report.write(tmp_path, records, got, figures=False).read_text("utf-8")
    assert text.count("  - simulation: Drake") == 6
    committed = (ROOT / "docs" / "findings" / "findings.md").read_text(encoding="utf-8")
    assert committed.count("  - simulation: Drake") == 6


def test_without_a_shipped_file_the_claims_say_so(monkeypatch, tmp_path):
    monkeypatch.setattr(simulation, "evidence_path", lambda: tmp_path / "missing.json")
    assert simulation.load_simulation() is None
    got = _claims()
    assert not any(c.simulation for c in got)
    more = next(c for c in got if c.line == 971)
    assert simulation.NO_SIMULATION in more.caveat
    with pytest.raises(KeyError, match="no simulated row"):
        simulation.Simulation({"holding_force": []}).holding("30A")
