"""The thesis's raw measurements (appendices 5, 7, 8 and 10), loaded and checked.

The shipped CSV files live in ``softgrasp_rs/data/`` (see the README there). :func:`load`
reads that folder, or any folder of CSV files in the same format (a lab repeating the
experiment with its own fingertips), and rejects a malformed file with a
:class:`ThesisDataError` naming the file, the line and what was expected.

Only raw measurements are read: heights in cm, incline angles and scale readings. Every
derived number (angles, arc lengths, averages, forces) is recomputed by
:mod:`softgrasp_rs.reproduce` through :mod:`softgrasp_rs.reference`.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import NoReturn

import numpy as np
from numpy.typing import NDArray

from softgrasp_rs import thesis
from softgrasp_rs.errors import SoftgraspError

__all__ = [
    "FILES",
    "FINGERTIPS",
    "Setup",
    "TableSpec",
    "ThesisData",
    "ThesisDataError",
    "load",
    "shipped_data_dir",
]

#: fingertip materials of the thesis: hard PLA, 30A and 15A shore-hardness silicone rubber
#: (the names of :data:`softgrasp_rs.thesis.FINGERTIPS`)
FINGERTIPS = thesis.FINGERTIP_NAMES

_HEIGHTS_4 = ("trial", "d1_left_cm", "d2_left_cm", "d1_right_cm", "d2_right_cm")
_SCALE = ("trial", "d1_cm", "d2_cm", "scale_mass_g")
#: (top height, bottom height) column pairs: the top point of an arc lies above its bottom
_TOP_BOTTOM = (("d1_cm", "d2_cm"), ("d1_left_cm", "d2_left_cm"), ("d1_right_cm", "d2_right_cm"))


@dataclass(frozen=True)
class TableSpec:
    """One raw-data CSV file: its thesis table and its columns (in order)."""

    file: str
    table: int
    what: str
    columns: tuple[str, ...]


#: short name -> file spec, in thesis order
FILES: dict[str, TableSpec] = {
    "incline": TableSpec(
        "table10_incline.csv", 10, "incline angles at sliding", ("fingertip", "trial", "angle_deg")
    ),
    "pla": TableSpec("table11_pla.csv", 11, "PLA heights", ("trial", "d_left_cm", "d_right_cm")),
    "main_30a": TableSpec("table12_30a.csv", 12, "30A heights", _HEIGHTS_4),
    "main_15a": TableSpec("table14_15a.csv", 14, "15A heights", _HEIGHTS_4),
    "scale_resultant_30a": TableSpec(
        "table16_scale_resultant_30a.csv", 16, "30A scale test, resultant cone", _SCALE
    ),
    "scale_resultant_15a": TableSpec(
        "table17_scale_resultant_15a.csv", 17, "15A scale test, resultant cone", _SCALE
    ),
    "scale_centre_30a": TableSpec(
        "table18_scale_centre_30a.csv", 18, "30A scale test, centre point", _SCALE
    ),
    "scale_centre_15a": TableSpec(
        "table19_scale_centre_15a.csv", 19, "15A scale test, centre point", _SCALE
    ),
    "asymmetric_30a": TableSpec("table20_asymmetric_30a.csv", 20, "30A asymmetric", _HEIGHTS_4),
    "asymmetric_15a": TableSpec("table22_asymmetric_15a.csv", 22, "15A asymmetric", _HEIGHTS_4),
}

SETUP_FILE = "setup.csv"
_SETUP_QUANTITIES = (
    "cylinder_radius_cm",
    "cylinder_mass_kg",
    "fingertip_mass_g",
    "gravity_m_per_s2",
)


class ThesisDataError(SoftgraspError, ValueError):
    """A raw-data CSV file is missing or malformed (the message names file and line)."""


@dataclass(frozen=True)
class Setup:
    """Constants of the experiment (setup.csv): R = 3 cm, 0.0255 kg, 2.38 g, g = 9.81."""

    cylinder_radius_cm: float
    cylinder_mass_kg: float
    fingertip_mass_g: float
    gravity_m_per_s2: float


@dataclass(frozen=True)
class ThesisData:
    """All raw measurements: ``tables[name][column]`` is a float array (fingertip: str)."""

    directory: str
    setup: Setup
    tables: dict[str, dict[str, NDArray]]

    def incline_angles_deg(self, fingertip: str) -> NDArray[np.float64]:
        """Table 10: the incline angles (degrees) of one fingertip's trials."""
        t = self.tables["incline"]
        return np.asarray(t["angle_deg"][t["fingertip"] == fingertip], dtype=np.float64)


def shipped_data_dir() -> Path:
    """The folder of the CSV files shipped in the package."""
    return Path(str(resources.files("softgrasp_rs") / "data"))


def load(directory: str | Path | None = None) -> ThesisData:
    """Read and validate every raw-data file of ``directory`` (default: the shipped data).

    Raises:
        ThesisDataError: a file is missing, a column is missing, a cell is not a number,
            a row has the wrong number of cells, trials are not numbered 1..n, a height
            lies outside the cylinder (|d| > R) or below its partner (d1 < d2), an angle
            is outside [0°, 90°), or a mass is not positive.
    """
    folder = Path(directory) if directory is not None else shipped_data_dir()
    if not folder.is_dir():
        raise ThesisDataError(f"data directory {str(folder)!r} does not exist")
    setup = _read_setup(folder / SETUP_FILE)
    tables = {name: _read_table(folder / spec.file, spec, setup) for name, spec in FILES.items()}
    return ThesisData(str(folder), setup, tables)


def _rows(path: Path, expected: tuple[str, ...]) -> list[tuple[int, dict[str, str]]]:
    """(line number, row) of a CSV file whose header holds every ``expected`` column."""
    if not path.is_file():
        raise ThesisDataError(f"{path.name}: file not found in {str(path.parent)!r}")
    with path.open(newline="", encoding="utf-8-sig") as f:
        lines = list(csv.reader(f))
    if not lines:
        raise ThesisDataError(f"{path.name}: empty file, expected a header {','.join(expected)}")
    header = [h.strip() for h in lines[0]]
    missing = [c for c in expected if c not in header]
    if missing:
        raise ThesisDataError(
            f"{path.name}, line 1: missing column(s) {', '.join(missing)}; "
            f"expected header {','.join(expected)}"
        )
    out = []
    for lineno, cells in enumerate(lines[1:], start=2):
        if not any(c.strip() for c in cells):
            continue  # blank line
        if len(cells) != len(header):
            raise ThesisDataError(
                f"{path.name}, line {lineno}: {len(cells)} cells, expected {len(header)} "
                f"({','.join(header)})"
            )
        out.append((lineno, {h: c.strip() for h, c in zip(header, cells, strict=True)}))
    return out


def _number(path: Path, lineno: int, column: str, text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not math.isfinite(value):
        raise ThesisDataError(
            f"{path.name}, line {lineno}, column {column}: {text!r} is not a finite number"
        )
    return value


def _fail(path: Path, lineno: int, column: str, message: str) -> NoReturn:
    raise ThesisDataError(f"{path.name}, line {lineno}, column {column}: {message}")


def _read_setup(path: Path) -> Setup:
    rows = _rows(path, ("quantity", "value"))
    values: dict[str, float] = {}
    for lineno, row in rows:
        name = row["quantity"]
        if name not in _SETUP_QUANTITIES:
            _fail(
                path, lineno, "quantity", f"unknown {name!r}, expected one of {_SETUP_QUANTITIES}"
            )
        value = _number(path, lineno, "value", row["value"])
        if value <= 0:
            _fail(path, lineno, "value", f"{name} must be > 0, got {row['value']}")
        values[name] = value
    missing = [q for q in _SETUP_QUANTITIES if q not in values]
    if missing:
        raise ThesisDataError(f"{path.name}: missing quantity row(s) {', '.join(missing)}")
    return Setup(**values)


def _read_table(path: Path, spec: TableSpec, setup: Setup) -> dict[str, NDArray]:
    rows = _rows(path, spec.columns)
    if len(rows) < 2:
        raise ThesisDataError(f"{path.name}: {len(rows)} data row(s), expected at least 2")
    cols: dict[str, list] = {c: [] for c in spec.columns}
    for lineno, row in rows:
        for c in spec.columns:
            if c == "fingertip":
                if row[c] not in FINGERTIPS:
                    _fail(path, lineno, c, f"{row[c]!r} is not one of {', '.join(FINGERTIPS)}")
                cols[c].append(row[c])
                continue
            value = _number(path, lineno, c, row[c])
            _check_value(path, lineno, c, value, setup)
            cols[c].append(value)
        for top, bottom in _TOP_BOTTOM:
            if top in cols and cols[top][-1] < cols[bottom][-1]:
                _fail(path, lineno, top, f"top height {top} must be >= bottom height {bottom}")
    _check_trials(path, rows, cols)
    return {
        c: np.array(v) if c == "fingertip" else np.array(v, dtype=np.float64)
        for c, v in cols.items()
    }


def _check_value(path: Path, lineno: int, column: str, value: float, setup: Setup) -> None:
    radius = setup.cylinder_radius_cm
    if column.startswith("d") and column.endswith("_cm") and abs(value) > radius:
        _fail(
            path, lineno, column, f"height {value} cm is outside the cylinder, |d| <= R = {radius}"
        )
    elif column == "angle_deg" and not 0.0 <= value < 90.0:
        _fail(path, lineno, column, f"incline angle {value} must be in [0, 90) degrees")
    elif column == "scale_mass_g" and value <= 0.0:
        _fail(path, lineno, column, f"scale reading {value} g must be > 0")
    elif column == "trial" and (value != int(value) or value < 1):
        _fail(path, lineno, column, f"trial {value} must be a positive integer")


def _check_trials(path: Path, rows: list, cols: dict[str, list]) -> None:
    """Trials numbered 1..n in order (per fingertip in the incline table)."""
    groups = cols.get("fingertip", [""] * len(rows))
    seen: dict[str, int] = {}
    for (lineno, _), group, trial in zip(rows, groups, cols["trial"], strict=True):
        expected = seen.get(group, 0) + 1
        if trial != expected:
            _fail(
                path,
                lineno,
                "trial",
                f"trial {trial:g}, expected {expected} (trials 1..n in order)",
            )
        seen[group] = expected
    if "fingertip" in cols:
        for tip in FINGERTIPS:
            if tip not in seen:
                raise ThesisDataError(f"{path.name}: no rows for fingertip {tip}")
