"""The shipped raw-data CSVs: complete, transcribed as printed, and validated on load."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from softgrasp_rs import thesis_data
from softgrasp_rs.thesis_data import FILES, ThesisDataError


def test_shipped_data_loads_with_thesis_row_counts():
    data = thesis_data.load()
    rows = {name: len(t["trial"]) for name, t in data.tables.items()}
    assert rows == {
        "incline": 9,
        "pla": 20,
        "main_30a": 20,
        "main_15a": 20,
        "scale_resultant_30a": 20,
        "scale_resultant_15a": 20,
        "scale_centre_30a": 20,
        "scale_centre_15a": 20,
        "asymmetric_30a": 10,
        "asymmetric_15a": 10,
    }
    assert data.setup.cylinder_radius_cm == 3.0
    assert data.setup.fingertip_mass_g == 2.38


def test_spot_values_as_printed_in_the_thesis():
    """A few cells checked by hand against thesis.txt (table, trial, column)."""
    t = thesis_data.load().tables
    assert list(thesis_data.load().incline_angles_deg("PLA")) == [7.0, 6.5, 6.5]  # Table 10
    assert t["pla"]["d_right_cm"][6] == 0.3528  # Table 11 trial 7 (appendix 6 example)
    assert t["main_30a"]["d1_left_cm"][0] == 1.1564  # Table 12 trial 1
    assert t["main_15a"]["d2_right_cm"][19] == 0.9089  # Table 14 trial 20
    assert t["scale_resultant_30a"]["scale_mass_g"][9] == 35.7  # Table 16 trial 10
    assert t["scale_resultant_15a"]["d2_cm"][1] == -0.1946  # Table 17 trial 2
    assert t["scale_centre_15a"]["scale_mass_g"][19] == 23.19  # Table 19 trial 20
    assert t["asymmetric_15a"]["d2_left_cm"][3] == 2.10037  # Table 22 trial 4, as printed
    assert np.mean(t["scale_resultant_30a"]["scale_mass_g"]) == pytest.approx(34.1925)


def _edit(path: Path, line: int, old: str, new: str) -> None:
    lines = path.read_text().splitlines()
    assert old in lines[line - 1], (old, lines[line - 1])
    lines[line - 1] = lines[line - 1].replace(old, new, 1)
    path.write_text("\n".join(lines) + "\n")


@pytest.mark.parametrize(
    ("file", "line", "old", "new", "message"),
    [
        (
            "table12_30a.csv",
            1,
            "d2_left_cm,",
            "",
            r"table12_30a\.csv, line 1: missing column.*d2_left_cm",
        ),
        (
            "table14_15a.csv",
            4,
            "1.5603",
            "abc",
            r"table14_15a\.csv, line 4, column d1_left_cm: 'abc' is not",
        ),
        (
            "table14_15a.csv",
            4,
            "1.5603",
            "nan",
            r"line 4, column d1_left_cm: 'nan' is not a finite",
        ),
        (
            "table16_scale_resultant_30a.csv",
            3,
            "34.02",
            "-34.02",
            r"table16.*line 3, column scale_mass_g.*> 0",
        ),
        (
            "table11_pla.csv",
            5,
            "0.4138",
            "0.4138,1",
            r"table11_pla\.csv, line 5: 4 cells, expected 3",
        ),
        (
            "table20_asymmetric_30a.csv",
            2,
            "1.8577",
            "3.8577",
            r"table20.*line 2, column d1_left_cm.*outside",
        ),
        (
            "table12_30a.csv",
            2,
            "1.1564",
            "0.5",
            r"line 2, column d1_left_cm: top height.*>= bottom",
        ),
        (
            "table18_scale_centre_30a.csv",
            6,
            "5,",
            "7,",
            r"table18.*line 6, column trial: trial 7, expected 5",
        ),
        ("table10_incline.csv", 3, "6.5", "95", r"table10_incline\.csv, line 3, column angle_deg"),
        ("table10_incline.csv", 5, "30A", "40A", r"line 5, column fingertip: '40A' is not one of"),
        (
            "setup.csv",
            2,
            "3",
            "-3",
            r"setup\.csv, line 2, column value: cylinder_radius_cm must be > 0",
        ),
    ],
)
def test_malformed_file_names_file_line_and_expectation(data_dir, file, line, old, new, message):
    _edit(data_dir / file, line, old, new)
    with pytest.raises(ThesisDataError, match=message):
        thesis_data.load(data_dir)


def test_too_few_rows_and_missing_file(data_dir):
    path = data_dir / FILES["asymmetric_15a"].file
    path.write_text(path.read_text().splitlines()[0] + "\n1,2.5,2.1,0.3,-0.3\n")
    with pytest.raises(ThesisDataError, match=r"table22_asymmetric_15a\.csv: 1 data row"):
        thesis_data.load(data_dir)
    path.unlink()
    with pytest.raises(ThesisDataError, match=r"table22_asymmetric_15a\.csv: file not found"):
        thesis_data.load(data_dir)


def test_missing_directory_is_a_clear_error(tmp_path):
    with pytest.raises(ThesisDataError, match="does not exist"):
        thesis_data.load(tmp_path / "nope")
