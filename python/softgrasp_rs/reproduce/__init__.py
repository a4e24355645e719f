"""``softgrasp reproduce``: every derived number of the thesis, recomputed from its raw data.

:func:`reproduce` reads the raw CSVs (:mod:`softgrasp_rs.thesis_data`), recomputes through
:mod:`softgrasp_rs.reference` (:mod:`.derive`), and compares with the printed values
(:mod:`.thesis_values`, ``data/thesis_printed/``) under the verdict rule of :mod:`.records`;
the convention search (:mod:`.conventions`) explains what it can of the mismatches.
:func:`findings` adds the claims of the text (:mod:`.claims`) and the 3-D check of the 2-D
model (:mod:`.threed`); :mod:`.report` writes them as ``findings.md``.
"""

from __future__ import annotations

from pathlib import Path

from softgrasp_rs import thesis_data
from softgrasp_rs.reproduce import (
    claims,
    conventions,
    experiment_tables,
    force_tables,
    forces_tables,
    nguyen_tables,
    threed,
)
from softgrasp_rs.reproduce.derive import Derived, derive
from softgrasp_rs.reproduce.records import VERDICTS, Record, verdict

__all__ = [
    "CLAIM_TABLES",
    "CLAIM_VERDICTS",
    "TABLE_ORDER",
    "VERDICTS",
    "Claim",
    "Record",
    "findings",
    "reproduce",
    "verdict",
]

#: the groups in the order the thesis prints them
TABLE_ORDER = (
    "Table 3",
    "Table 4",
    "Table 5",
    "Section 7.1",
    "Table 6",
    "Table 7",
    "Tables 5–7 (kernel)",
    "Best model (fitted law)",
    "Section 7.3",
    "Table 8",
    "Table 9",
    "Table 10",
    "Appendix 6",
    "Table 11",
    "Table 13",
    "Table 15",
    "Appendix 8",
    "Table 16",
    "Table 17",
    "Table 18",
    "Table 19",
    "Table 21",
    "Table 23",
)
#: the groups of the claim records (after the numbers)
CLAIM_TABLES = (claims.CLAIMS, threed.THREE_D, claims.KERNEL_ADDS)
CLAIM_VERDICTS = claims.CLAIM_VERDICTS
Claim = claims.Claim


def reproduce(data_dir: str | Path | None = None) -> list[Record]:
    """All comparison records, grouped in thesis order (default: the shipped data).

    Raises:
        ThesisDataError: a raw-data file is missing or malformed.
    """
    data = thesis_data.load(data_dir)
    return _numbers(derive(data), data)


def findings(data_dir: str | Path | None = None) -> tuple[list[Record], list[Claim]]:
    """The number records (:func:`reproduce`) and the claims (text and 3-D vs 2-D).

    Raises:
        ThesisDataError: a raw-data file is missing or malformed.
    """
    data = thesis_data.load(data_dir)
    d = derive(data)
    return _numbers(d, data), claims.claims(d, data) + threed.claims(d, data)


def _numbers(d: Derived, data: thesis_data.ThesisData) -> list[Record]:
    records = (
        experiment_tables.records(d, data)
        + force_tables.records(d, data)
        + forces_tables.records(d, data)
        + nguyen_tables.records(d)
    )
    records = conventions.apply(records, conventions.columns(d, data))
    return sorted(records, key=lambda r: TABLE_ORDER.index(r.table))
