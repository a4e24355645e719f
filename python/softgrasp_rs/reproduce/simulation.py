"""The simulation results that claims cite as evidence: the Drake study of the thesis's
symmetric cylinder grasp (issue 17, ``python benchmarks/sim_thesis.py``), read from the
committed results file — never a simulation run inside ``reproduce``.

The file ships with the package (``softgrasp_rs/reproduce/evidence/sim_thesis.json``, a copy
of ``benchmarks/results/sim_thesis.json`` that the benchmark writes with it) and carries its
provenance: the command, the date, the Drake and package versions, the commit. Forces are in
newtons, angles in degrees (as the file stores them).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

#: the shipped results file, relative to the package
EVIDENCE_FILE = ("reproduce", "evidence", "sim_thesis.json")
#: what claims say when no results file is shipped
NO_SIMULATION = "no simulation of the elastic patch is shipped (benchmarks/sim_thesis.py)"


def evidence_path() -> Path:
    """Where the shipped results file is."""
    where = resources.files("softgrasp_rs")
    for part in EVIDENCE_FILE:
        where = where / part
    return Path(str(where))


@dataclass(frozen=True)
class Simulation:
    """The committed Drake study: its rows (``slip``, ``holding_force``, ``squeeze``) and
    provenance, as ``benchmarks/sim_thesis.py`` wrote them."""

    data: dict[str, Any]

    @property
    def provenance(self) -> str:
        """One line: the command, its date, Drake's and the package's versions, the commit."""
        p = self.data["provenance"]
        return (
            f"`{p['command']}`, {p['date'][:10]}, Drake {p['drake']}, softgrasp_rs "
            f"{p['softgrasp_rs']} ({p['git_commit']}), results file "
            "benchmarks/results/sim_thesis.json"
            + (
                f"; models' columns `{p['models']['command']}`, {p['models']['date'][:10]}"
                if "models" in p
                else ""
            )
        )

    @property
    def asymmetric_provenance(self) -> str:
        """One line for section 8's asymmetric study, which has its own run."""
        p = self.data["provenance"]["asymmetric"]
        return (
            f"`{p['command']}`, {p['date'][:10]}, Drake {p['drake']}, softgrasp_rs "
            f"{p['softgrasp_rs']} ({p['git_commit']}), results file "
            "benchmarks/results/sim_thesis.json"
        )

    def holding(self, tip: str) -> dict[str, Any]:
        """The least-holding-force row of fingertip ``tip`` ("30A" or "15A")."""
        return _row(self.data["holding_force"], tip=tip)

    def squeeze(self, tip: str, scale: float = 1.0) -> dict[str, Any]:
        """The squeeze-test row of ``tip`` with patches ``scale`` × the thesis's."""
        return _row(self.data["squeeze"], tip=tip, scale=scale)

    def asymmetric(self, tip: str, scale: float = 1.0) -> dict[str, Any] | None:
        """Section 8's asymmetric squeeze-test row of ``tip`` (None in older results files)."""
        rows = self.data.get("asymmetric")
        return None if rows is None else _row(rows, tip=tip, scale=scale)


def _row(rows: list[dict[str, Any]], **match: object) -> dict[str, Any]:
    for row in rows:
        if all(row.get(k) == v for k, v in match.items()):
            return row
    raise KeyError(f"no simulated row with {match} in the results file")


def load_simulation(path: str | Path | None = None) -> Simulation | None:
    """The shipped results file (or ``path``), or None if there is none."""
    p = evidence_path() if path is None else Path(path)
    if not p.is_file():
        return None
    with p.open(encoding="utf-8") as fh:
        return Simulation(json.load(fh))
