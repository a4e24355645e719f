"""``softgrasp reproduce`` end to end: output, verdicts, real recomputation, malformed data."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from softgrasp_rs import thesis_data
from softgrasp_rs.cli import main
from softgrasp_rs.reproduce import CLAIM_TABLES, CLAIM_VERDICTS, TABLE_ORDER, VERDICTS, reproduce
from softgrasp_rs.reproduce.records import last_digit_unit, verdict

JSON_KEYS = {"table", "quantity", "thesis", "recomputed", "verdict", "note"}


def _json(capsys, *args: str, claims: bool = False) -> list[dict]:
    """The number records (and the claims if ``claims``) of ``softgrasp reproduce``."""
    assert main(["reproduce", "--format", "json", *args]) == 0
    records = json.loads(capsys.readouterr().out)
    return records if claims else [r for r in records if r["kind"] == "number"]


def _by_key(records: list[dict]) -> dict[tuple[str, str], dict]:
    keyed = {(r["table"], r["quantity"]): r for r in records}
    assert len(keyed) == len(records), "table + quantity must identify a record"
    return keyed


@pytest.fixture(scope="module")
def baseline() -> dict[tuple[str, str], dict]:
    return _by_key([r.as_dict() for r in reproduce()])


def test_verdict_rule():
    assert last_digit_unit("0.390") == pytest.approx(1e-3)
    assert last_digit_unit("49") == 1.0
    assert last_digit_unit("-0.10152901") == pytest.approx(1e-8)
    assert verdict("0.390", 0.3904) == "match"
    assert verdict("0.390", 0.3906) == "mismatch"
    assert verdict("0.390", 0.3906, from_printed=0.3901) == "rounding"
    assert verdict("0.390", 0.3906, from_printed=None) == "mismatch"
    assert verdict("49", 49.4) == "match"


def test_text_output_groups_by_table_with_summary(capsys):
    assert main(["reproduce", "--all"]) == 0
    out = capsys.readouterr().out
    for table in TABLE_ORDER:
        assert f"\n{table}\n" in f"\n{out}"
    assert "thesis" in out and "recomputed" in out and "verdict" in out
    assert "30A lowest arc-point model (°)" in out
    last = out.strip().splitlines()[-1]
    assert "numbers)" in last and "match" in last and "mismatch" in last
    assert last.endswith("claims)") and "supported" in last and "refuted" in last


def test_json_records_have_contract_keys_and_verdicts(capsys):
    records = _json(capsys, claims=True)
    assert len(records) > 500
    keys = set(records[0])
    assert JSON_KEYS | {"kind", "convention", "convention_value", "thesis_line"} <= keys
    for r in records:
        assert set(r) == keys
        if r["kind"] == "number":
            assert r["verdict"] in VERDICTS
            assert isinstance(r["thesis"], float) and isinstance(r["recomputed"], float)
        else:
            assert r["kind"] == "claim" and r["verdict"] in CLAIM_VERDICTS
            assert isinstance(r["thesis_line"], int)
    numbers = {r["table"] for r in records if r["kind"] == "number"}
    assert numbers == set(TABLE_ORDER)
    assert {r["table"] for r in records if r["kind"] == "claim"} == set(CLAIM_TABLES)


def test_known_findings(baseline):
    """The thesis's printed numbers that reproduce, and those that do not."""
    v = {k: r["verdict"] for k, r in baseline.items()}
    for tip in ("30A", "15A"):
        for model in ("centre-point", "lowest arc-point", "highest arc-point"):
            assert v[("Table 8", f"{tip} {model} model")] == "match"
        assert v[("Table 5", f"{tip} resultant force R")] == "match"
        assert v[("Table 5", f"{tip} normal force N")] == "match"
        assert v[("Section 7.1", f"{tip} centre-point normal force")] == "match"
    assert v[("Table 3", "PLA coefficient of static friction")] == "rounding"
    assert v[("Table 3", "30A coefficient of static friction")] == "match"
    assert v[("Section 7.1", "weight force of the 0.0255 kg cylinder")] == "convention"
    assert v[("Section 7.1", "15A max angle at the 30A normal force")] == "rounding"
    assert v[("Section 7.3", "30A centre-point θ_max")] == "rounding"
    assert v[("Section 7.3", "15A lowest arc-point θ_max")] == "convention"
    # the SD printed for one SE while the column prints SEs: a typo, not a convention
    assert v[("Table 4", "15A ± max angle")] == "mismatch"
    assert baseline[("Table 4", "15A ± max angle")]["mismatch_kind"] == "printed number"
    assert v[("Table 6", "15A average test normal force")] == "match"
    assert v[("Table 6", "30A average test normal force")] == "convention"
    assert all(r["verdict"] == "match" for k, r in baseline.items() if k[0] == "Table 13")
    assert all(r["verdict"] == "convention" for k, r in baseline.items() if k[0] == "Table 16")
    assert "fingers" in baseline[("Section 7.1", "30A centre-point normal force")]["note"]


def _set_cell(path: Path, line: int, column: str, value: str) -> None:
    lines = path.read_text().splitlines()
    header = lines[0].split(",")
    cells = lines[line - 1].split(",")
    cells[header.index(column)] = value
    lines[line - 1] = ",".join(cells)
    path.write_text("\n".join(lines) + "\n")


def test_changing_one_raw_height_moves_exactly_its_dependents(capsys, data_dir, baseline):
    """Table 12 trial 1, d1 of the left finger: 1.1564 -> 1.2564 cm."""
    _set_cell(data_dir / "table12_30a.csv", 2, "d1_left_cm", "1.2564")
    after = _by_key(_json(capsys, "--data", str(data_dir)))
    assert after.keys() == baseline.keys()
    moved = {k for k in after if after[k]["recomputed"] != baseline[k]["recomputed"]}
    must_move = {
        ("Table 13", "trial  1: LF mid angle"),
        ("Table 13", "trial  1: LF arc length"),
        ("Table 13", "trial  1: average arc length"),
        ("Table 4", "30A mean LF arc length"),
        ("Table 4", "30A population mean max angle"),
        ("Table 5", "30A resultant force R"),
        ("Table 8", "30A lowest arc-point model"),
        ("Section 7.1", "15A max angle at the 30A normal force"),
        ("Appendix 8", "30A resultant-cone: target scale reading"),
    }
    assert must_move <= moved
    must_stay = {k for k in baseline if k[0] in ("Table 15", "Table 21", "Table 23", "Table 10")}
    must_stay |= {
        ("Table 13", "trial  1: RF mid angle"),
        ("Table 13", "trial  2: LF mid angle"),
        ("Table 8", "15A lowest arc-point model"),
        ("Table 8", "30A centre-point model"),
        ("Table 5", "15A normal force N"),
        ("Section 7.1", "weight force of the 0.0255 kg cylinder"),
    }
    assert not (must_stay & moved)
    assert after[("Table 13", "trial  1: LF mid angle")]["verdict"] == "mismatch"


def test_every_record_is_recomputed_from_the_raw_files(capsys, data_dir, baseline):
    """Perturb every raw file: no record (least of all a `match`) keeps its value."""
    for spec in thesis_data.FILES.values():
        path = data_dir / spec.file
        lines = path.read_text().splitlines()
        header = lines[0].split(",")
        out = [lines[0]]
        for line in lines[1:]:
            cells = line.split(",")
            for i, col in enumerate(header):
                if col.endswith("_cm"):
                    cells[i] = repr(float(cells[i]) * 0.99)  # keeps |d| <= R and d1 >= d2
                elif col == "angle_deg":
                    cells[i] = repr(float(cells[i]) + 0.5)
                elif col == "scale_mass_g":
                    cells[i] = repr(float(cells[i]) * 1.01)  # moves means and SEs
            out.append(",".join(cells))
        path.write_text("\n".join(out) + "\n")
    _set_cell(data_dir / "setup.csv", 3, "value", "0.0265")  # cylinder mass
    _set_cell(data_dir / "setup.csv", 4, "value", "2.5")  # fingertip mass
    after = _by_key(_json(capsys, "--data", str(data_dir)))
    frozen = [k for k in baseline if after[k]["recomputed"] == baseline[k]["recomputed"]]
    assert frozen == []
    assert any(r["verdict"] == "match" for r in baseline.values())


def test_malformed_data_dir_is_a_clean_error(capsys, data_dir):
    _set_cell(data_dir / "table18_scale_centre_30a.csv", 5, "scale_mass_g", "-27.88")
    assert main(["reproduce", "--data", str(data_dir)]) == 2
    err = capsys.readouterr().err
    assert "table18_scale_centre_30a.csv, line 5, column scale_mass_g" in err
    assert "must be > 0" in err and "Traceback" not in err


def test_malformed_file_through_the_console_process(data_dir):
    path = data_dir / "table14_15a.csv"
    path.write_text(path.read_text().replace("1.5603", "1.56o3"))
    proc = subprocess.run(
        [sys.executable, "-m", "softgrasp_rs.cli", "reproduce", "--data", str(data_dir)],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 2
    assert (
        "table14_15a.csv, line 4, column d1_left_cm: '1.56o3' is not a finite number" in proc.stderr
    )
    assert "Traceback" not in proc.stderr
    assert proc.stdout == ""


def test_table_filter_and_unknown_table(capsys):
    records = _json(capsys, "--table", "8", "--table", "Appendix 6")
    assert {r["table"] for r in records} == {"Table 8", "Appendix 6"}
    assert main(["reproduce", "--table", "99"]) == 2
    assert "unknown table '99'" in capsys.readouterr().err
