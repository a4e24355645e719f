"""Helpers shared by the per-table modules: scalar records, per-trial columns, the gate."""

from __future__ import annotations

import csv
import io
from collections.abc import Sequence
from importlib import resources
from typing import SupportsFloat

import numpy as np

from softgrasp_rs.reproduce.derive import Trials
from softgrasp_rs.reproduce.records import Record, within_half_unit
from softgrasp_rs.reproduce.thesis_values import PRINTED

#: unit of the printed angles
DEG = "°"


def printed(key: str) -> str:
    """The printed text of a scalar thesis value."""
    return PRINTED[key][0]


def scalar(
    table: str,
    key: str,
    quantity: str,
    value: SupportsFloat,
    unit: str,
    note: str = "",
    from_printed: float | None = None,
) -> Record:
    """A record for the scalar printed value ``key`` (see :mod:`.thesis_values`)."""
    text, line = PRINTED[key]
    return Record(table, quantity, text, float(value), unit, note, line, from_printed)


class Rows(list):
    """The records of one table (or section), appended with :meth:`add`."""

    def __init__(self, table: str) -> None:
        super().__init__()
        self.table = table

    def add(
        self,
        key: str,
        quantity: str,
        value: SupportsFloat,
        unit: str,
        note: str = "",
        from_printed: float | None = None,
    ) -> None:
        """Append the record of the scalar printed value ``key``."""
        self.append(scalar(self.table, key, quantity, value, unit, note, from_printed))


def gate(value: float, *intermediates: tuple[str, Sequence[float | None]]) -> float | None:
    """``value`` (computed from printed intermediates) if every intermediate is reproduced.

    Each intermediate is (key of its printed value, candidate recomputations); it counts as
    reproduced when one candidate rounds to the printed text. Otherwise the printed-
    intermediate route is not a legitimate explanation and ``None`` is returned.
    """
    for key, candidates in intermediates:
        if not any(within_half_unit(printed(key), c) for c in candidates):
            return None
    return value


def printed_table(file: str) -> list[dict[str, str]]:
    """Rows of ``data/thesis_printed/<file>`` (printed strings, for comparison only)."""
    path = resources.files("softgrasp_rs") / "data" / "thesis_printed" / file
    return list(csv.DictReader(io.StringIO(path.read_text(encoding="utf-8"))))


def column_records(
    table: str,
    file: str,
    line: int,
    columns: Sequence[tuple[str, str, np.ndarray, str]],
    note: str = "",
) -> list[Record]:
    """Per-trial records: (printed column, label, recomputed values, unit) for each trial.

    Trials present in both the printed table and the recomputation are compared (a lab's
    own data may have another number of trials).
    """
    out = []
    rows = printed_table(file)
    for column, label, values, unit in columns:
        for row in rows:
            k = int(row["trial"])
            if k <= len(values):
                quantity = f"trial {k:>2}: {label}"
                out.append(
                    Record(table, quantity, row[column], float(values[k - 1]), unit, note, line)
                )
    return out


def finger_columns(trials: Trials) -> list[tuple[str, str, np.ndarray, str]]:
    """The per-finger columns of an experiment table, for :func:`column_records`: LF and RF
    mid angle (eq. 27, printed in degrees) and arc length (eq. 24, cm)."""
    return [
        ("mid_angle_left_deg", "LF mid angle", np.degrees(trials.mid_left), DEG),
        ("mid_angle_right_deg", "RF mid angle", np.degrees(trials.mid_right), DEG),
        ("arc_length_left_cm", "LF arc length", trials.arc_left, "cm"),
        ("arc_length_right_cm", "RF arc length", trials.arc_right, "cm"),
    ]
