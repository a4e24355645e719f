"""The convention search, the claims, the 3-D comparison and ``--report`` (issue 13)."""

from __future__ import annotations

import csv
import json
import math
import re
from pathlib import Path

import numpy as np
import pytest

import softgrasp_rs as sg
from softgrasp_rs import thesis_data
from softgrasp_rs.cli import main
from softgrasp_rs.reproduce import CLAIM_VERDICTS, findings, report, reproduce, threed
from softgrasp_rs.reproduce import conventions as cv
from softgrasp_rs.reproduce.claims import equilibrium_check, push_only_equilibrium
from softgrasp_rs.reproduce.derive import derive
from softgrasp_rs.reproduce.records import within_half_unit
from softgrasp_rs.reproduce.report import fmt

THESIS = Path(__file__).resolve().parents[2].parent / "shared" / "thesis.txt"


@pytest.fixture(scope="module")
def shipped():
    return findings()


def _by_key(records):
    return {(r.table, r.quantity): r for r in records}


# ------------------------------------------------------------------ the engine, synthetic


def _column(x: np.ndarray) -> cv.Column:
    """A synthetic column with the generic slips: deg vs rad inside sin, one vs two fingers,
    SE vs SD, a transposed constant."""
    knobs = {
        "unit": [cv.Option("", "rad"), cv.Option("degrees inside sin", "deg")],
        "fingers": [cv.Option("", 2.0), cv.Option("one finger, not two", 1.0)],
        "spread": cv.SPREAD,
        "k": cv.constant_options("constant", "2.38"),
        "render": cv.RENDER,
    }

    def evaluate(c: dict) -> list[float]:
        a = np.radians(x) if c["unit"] == "rad" else x
        return [
            float(np.mean(np.sin(a))) * c["k"] / c["fingers"],
            cv._se(np.sin(a) * c["k"], c["spread"]),
            float(np.max(np.sin(a))) * c["k"],
        ]

    return cv.Column("synthetic", [("T", "mean"), ("T", "spread"), ("T", "max")], knobs, evaluate)


def _printed(values: list[float], decimals: int = 4) -> list[str]:
    return [f"{v:.{decimals}f}" for v in values]


@pytest.mark.parametrize(
    ("plant", "label"),
    [
        ({"unit": "deg"}, "degrees inside sin"),
        ({"fingers": 1.0}, "one finger, not two"),
        ({"spread": "sd"}, "SD instead of SE"),
        ({"k": 2.83}, "constant 2.83 (digits of 2.38 transposed)"),
        ({"fingers": 1.0, "spread": "sd"}, "one finger, not two; SD instead of SE"),
    ],
)
def test_search_recovers_planted_slips(plant, label):
    x = np.array([10.0, 20.0, 35.0, 50.0])
    col = _column(x)
    choice = {n: o[0].value for n, o in col.knobs.items()} | plant
    texts = _printed(col.evaluate(choice))
    stated = col.evaluate({n: o[0].value for n, o in col.knobs.items()})
    todo = {
        i for i, (t, v) in enumerate(zip(texts, stated, strict=True)) if not within_half_unit(t, v)
    }
    assert todo, "the planted slip must change a printed number"
    found = cv.search(col, texts, todo)
    assert {f.label for f in found} == {label}
    assert all(f.scope == "column" and f.cost == len(plant) for f in found)


def test_search_reports_none_and_truncation():
    col = _column(np.array([10.0, 20.0, 35.0, 50.0]))
    stated = col.evaluate({n: o[0].value for n, o in col.knobs.items()})
    assert [f.scope for f in cv.search(col, ["9.9999", "9.9999", "9.9999"], {0, 1, 2})] == [
        "none"
    ] * 3
    cut = [f"{math.floor(v * 1e4) / 1e4:.4f}" for v in stated]
    todo = {i for i, t in enumerate(cut) if not within_half_unit(t, stated[i])}
    found = cv.search(col, cut, todo)
    assert found and {f.label for f in found} == {"printed truncated, not rounded"}


def test_generators():
    assert cv.transpositions("2.38") == ["2.83"]  # adjacent characters only
    assert cv.transpositions("0.0255") == ["0.2055", "0.0525"]
    assert "0.63390" in cv.digit_slips("0.63380")
    assert dict((v, lab) for lab, v in cv.roundings(0.0255, [3]))[0.026].startswith("rounded")
    assert dict((v, lab) for lab, v in cv.roundings(0.0255, [3]))[0.025].startswith("truncated")


# ------------------------------------------------------------------ the thesis's conventions


def test_conventions_found_in_the_thesis(shipped):
    records, _ = shipped
    v = _by_key(records)
    expect = {
        ("Table 7", "30A average test normal force"): "fingertip mass (g) 2.83",
        ("Table 7", "15A average test normal force"): "fingertip mass (g) 2.83",
        ("Table 6", "30A average test normal force"): "fingertip mass (g) 2.83",
        ("Section 7.1", "weight force of the 0.0255 kg cylinder"): "cylinder mass truncated",
        ("Section 7.3", "15A lowest arc-point θ_max"): "s typed 0.63390 for 0.63380",
        ("Appendix 8", "30A resultant-cone: average arc length"): "arcs of tables 16–19 by R asin",
        ("Section 7.1", "15A longest arc, centre-point test"): "arcs of tables 16–19 by R asin",
        ("Table 16", "trial  1: arc length"): "R asin((d1 − d2)/R)",
        # equivalent explanations of a coarse column resolve to the upstream convention
        ("Table 7", "15A ± test arc length"): "arcs of tables 16–19 by R asin",
        ("Table 19", "trial 20: arc length"): "R asin((d1 − d2)/R)",
    }
    for key, label in expect.items():
        r = v[key]
        assert r.verdict == "convention", key
        assert r.convention.startswith(label), (key, r.convention)
        assert not within_half_unit(r.printed, r.recomputed)
        assert "the stated computation gives" in r.note
    for r in records:
        if r.verdict == "convention":
            assert r.convention and r.convention_value is not None
        elif r.verdict == "mismatch" and r.table.startswith("Table 1"):
            assert "convention search: none of" in r.note
    # one-number conventions contradicted by their column are typos, not conventions
    for key, not_this in (
        (("Table 4", "PLA mean LF max angle"), "printed truncated"),  # 17.688 → 17.7 rounds
        (("Table 4", "15A ± max angle"), "SD instead of SE"),  # 0.270, 0.306 are SEs
    ):
        r = v[key]
        assert r.verdict == "mismatch" and r.mismatch_kind == "printed number", key
        assert r.hypothesis.startswith("typo") and not_this in r.hypothesis
        assert r.convention is None
    assert v[("Table 4", "PLA mean LF max angle")].should_be == "6.8"
    # 5.67: one last-digit unit from 5.678 under the column's convention
    slip = v[("Section 7.1", "15A arc-length error, resultant-cone test")]
    assert slip.hypothesis.startswith("last-digit slip") and "5.6782" in slip.hypothesis
    assert slip.should_be == "3.12"
    # 55.06641: "should be" from the printed inputs at the printed precision
    assert v[("Section 7.3", "15A lowest arc-point θ_max")].should_be == "55.06545"
    # 0.245 N rests on one number: a guess
    weight = v[("Section 7.1", "weight force of the 0.0255 kg cylinder")]
    assert "a guess: it rests on this number alone" in weight.note
    # the fingertip mass 2.83 g holds across 3 numbers (Table 7's column and Table 6's 30A)
    assert v[("Table 6", "30A average test normal force")].hypothesis.startswith(
        "explains 3 number(s)"
    )
    for t in ("Table 16", "Table 17", "Table 18", "Table 19"):
        column = [r for r in records if r.table == t]
        assert len(column) == 20 and {r.verdict for r in column} == {"convention"}
        assert all("reproduces all 20 printed numbers" in r.note for r in column)


def _column_of(path: Path, column: str) -> np.ndarray:
    with path.open() as f:
        return np.array([float(r[column]) for r in csv.DictReader(f)])


def _rewrite(path: Path, column: str, values) -> None:
    with path.open() as f:
        rows = list(csv.DictReader(f))
    for row, value in zip(rows, values, strict=True):
        row[column] = repr(float(value))
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


def test_planted_transposed_fingertip_mass_is_found_for_the_whole_column(data_dir):
    """Table 17's readings 0.45 g heavier: the printed 0.294 N now needs a 2.83 g fingertip,
    like the 30A one: the whole Table 6 column follows the transposed mass."""
    path = data_dir / "table17_scale_resultant_15a.csv"
    _rewrite(path, "scale_mass_g", _column_of(path, "scale_mass_g") + 0.45)
    v = _by_key(reproduce(data_dir))
    for tip in ("30A", "15A"):
        r = v[("Table 6", f"{tip} average test normal force")]
        assert r.verdict == "convention"
        assert r.convention == "fingertip mass (g) 2.83 (digits of 2.38 transposed)"
        assert "reproduces all 2 printed numbers" in r.note


def test_planted_straight_distance_is_found(data_dir):
    """Table 16's d2 rewritten so that the printed arc column is d1 − d2."""
    path = data_dir / "table16_scale_resultant_30a.csv"
    d1 = _column_of(path, "d1_cm")
    printed = np.array(
        [float(r["arc_length_cm"]) for r in cv.printed_table("table16_scale_resultant_30a.csv")]
    )
    _rewrite(path, "d2_cm", d1 - printed)
    records = [r for r in reproduce(data_dir) if r.table == "Table 16"]
    assert len(records) == 20
    assert {r.verdict for r in records} == {"convention"}
    assert {r.convention for r in records} == {"straight distance d1 − d2 instead of eq. 24"}


def test_planted_sd_for_se_is_found(data_dir):
    """Every scale test's readings pulled towards their mean by √n: the printed ± of appendix 8
    (and of tables 6–7) are now the SD of the readings, not their SE."""
    for name in (
        "16_scale_resultant_30a",
        "17_scale_resultant_15a",
        "18_scale_centre_30a",
        "19_scale_centre_15a",
    ):
        path = data_dir / f"table{name}.csv"
        m = _column_of(path, "scale_mass_g")
        _rewrite(path, "scale_mass_g", m.mean() + (m - m.mean()) / math.sqrt(m.size))
    records = reproduce(data_dir)
    se = [r for r in records if r.table == "Appendix 8" and r.quantity.endswith("± scale reading")]
    assert len(se) == 4
    assert {r.verdict for r in se} == {"convention"}
    assert {r.convention for r in se} == {"SD instead of SE"}
    assert all("reproduces all 4 printed numbers" in r.note for r in se)


def test_planted_one_finger_is_found(data_dir):
    """Half the cylinder's mass: the printed forces of Table 5 and section 7.1 now follow
    from eq. 28–30 with one finger carrying the whole weight."""
    path = data_dir / "setup.csv"
    path.write_text(path.read_text().replace("0.0255", "0.01275"))
    v = _by_key(reproduce(data_dir))
    keys = [("Section 7.1", f"{t} centre-point normal force") for t in ("15A", "30A")]
    keys += [
        ("Table 5", f"{t} {q}")
        for t in ("30A", "15A")
        for q in ("resultant force R", "normal force N")
    ]
    for key in keys:
        assert v[key].verdict == "convention", key
        assert v[key].convention == "one finger, not two (the weight not shared)"
        assert v[key].recomputed == pytest.approx(0.5 * v[key].convention_value)


def test_planted_ratio_of_means_is_found(data_dir):
    """Incline angles shifted so that the printed μ is tan of the mean angle (not the mean
    of tan θ_i, eq. 23 as the thesis computes it)."""
    path = data_dir / "table10_incline.csv"
    with path.open() as f:
        rows = list(csv.DictReader(f))
    printed = {"PLA": 0.11687, "30A": 0.8310, "15A": 1.1509}
    for tip, mu in printed.items():
        mine = [r for r in rows if r["fingertip"] == tip]
        mean = float(np.mean([float(r["angle_deg"]) for r in mine]))
        for r in mine:
            r["angle_deg"] = repr(float(r["angle_deg"]) - mean + math.degrees(math.atan(mu)))
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    v = _by_key(reproduce(data_dir))
    for tip in ("30A", "15A"):
        r = v[("Table 3", f"{tip} coefficient of static friction")]
        assert r.verdict == "convention"
        assert r.convention == "tan of the mean angle, not the mean of tan"


def test_planted_rounded_mass_is_found(data_dir):
    """A 0.0245 kg cylinder: the printed 0.245 N is its mass rounded to 0.025 kg."""
    path = data_dir / "setup.csv"
    path.write_text(path.read_text().replace("0.0255", "0.0245"))
    r = _by_key(reproduce(data_dir))[("Section 7.1", "weight force of the 0.0255 kg cylinder")]
    assert r.verdict == "convention"
    assert r.convention == "cylinder mass rounded to 3 decimals (0.025)"
    assert r.recomputed == pytest.approx(0.0245 * 9.81)


# ------------------------------------------------------------------ claims


def test_every_claim_quotes_its_line(shipped):
    _, claims = shipped
    assert len(claims) >= 15
    if not THESIS.is_file():
        pytest.skip(f"{THESIS} not available")
    lines = THESIS.read_text(encoding="utf-8").splitlines()
    for c in claims:
        assert c.verdict in CLAIM_VERDICTS
        assert c.quote in lines[c.line - 1], (c.line, c.quote)


def test_key_claim_verdicts(shipped):
    _, claims = shipped
    v = {(c.line, c.quantity): c for c in claims}

    def at(line: int, word: str):
        (hit,) = [c for (ln, q), c in v.items() if ln == line and word in q]
        return hit

    assert at(1106, "over 90").verdict == "refuted"  # 30A: 79.5° and 87.7°
    assert "79.5°" in at(1106, "over 90").note
    assert at(1106, "push-only").verdict == "refuted"
    assert at(780, "proportional").verdict == "refuted"
    assert at(14, "squeeze force better").verdict == "supported"
    assert at(943, "SE range").verdict == "refuted"
    # inverting the calibration: 30A inside the resultant cone's interval, 15A outside
    assert at(1051, "correspond").verdict == "refuted"
    assert "30A supported" in at(1051, "correspond").evidence
    assert at(577, "θ_max").verdict == "supported"
    assert at(577, "circle").verdict == "refuted"  # 15 % longer along the axis
    assert at(945, "agree").verdict == "supported"  # with eq. 24 arcs: 0.8 and 1.7 SE
    assert at(959, "significantly").verdict == "supported"
    assert at(1053, "widens").verdict == "supported"
    assert at(965, "fluctuations").verdict == "not supported"  # no r significant either way
    assert at(963, "little").verdict == "refuted"
    assert at(834, "1 mm of the average").verdict == "supported"
    assert at(857, "1 mm of each other").verdict == "refuted"
    assert at(900, "eq. 30").verdict == "supported"
    assert at(886, "eq. 29").verdict == "supported"  # the limiting edge's squeeze
    assert at(900, "eq. 30").table == "What the kernel adds"
    assert at(941, "similar").caveat.startswith("vacuous")
    assert "-2.5 SE" in at(945, "agree").caveat and "-3.1 SE" in at(945, "agree").caveat
    assert at(1053, "widens").contact_model and "issue 17" in at(1053, "widens").caveat
    for line in (971, 973):
        assert at(line, "more squeeze").verdict == "refuted"
    for line in (963, 1122):
        assert at(line, "heavier").verdict == "not supported"
    assert at(1110, "negative pull").verdict == "refuted"
    for c in claims:
        assert c.test and len(c.note) <= 300, (c.line, c.quantity)


@pytest.mark.parametrize("deg", [80.0, 94.0, 97.5])
def test_push_only_equilibrium_beyond_90_degrees(deg):
    mu, w, r = 1.1509, 0.2502, 3.0
    theta = math.radians(deg)
    closed, forces = push_only_equilibrium(mu, theta, w, r)
    assert closed and forces is not None
    check = equilibrium_check(forces, mu, theta, w, r)
    assert min(check.normal) > 0
    assert min(check.margin) > -1e-9
    assert check.residual < 1e-9


def test_no_push_only_equilibrium_beyond_nguyen():
    closed, forces = push_only_equilibrium(1.1509, math.radians(99.0), 0.2502, 3.0)
    assert not closed and forces is None


# ------------------------------------------------------------------ 3-D vs 2-D


def test_squeeze_formula_is_the_kernel_lp_in_2d():
    w, mu, th, s, r = 0.2502, 0.831, 0.3, 0.399, 3.0
    psi = s / (2 * r)
    ang = np.linspace(-psi, psi, 33)
    uniform = threed.squeeze(ang, np.ones(33), w, mu, th)
    assert uniform == pytest.approx(sg.min_normal_force(w, mu, th, s, r, "set_of_cones"), rel=1e-9)
    free = threed.free_squeeze(ang, w, mu, th)
    assert free == pytest.approx(
        sg.min_normal_force(w, mu, th, s, r, "set_of_cones_free"), rel=1e-9
    )


def test_indentation_gives_the_measured_arc():
    for s in (0.399, 0.634):
        depth = threed.indentation(s, 3.0)
        psi, _ = sg.thesis.cylinder_patch_extent(3.0, 1.0, depth)
        assert 2 * 3.0 * psi == pytest.approx(s, rel=1e-12)


def test_theta_max_3d_against_eq22():
    data = thesis_data.load()
    geo = threed.geometry(derive(data), data)
    for g in geo:
        assert abs(g.theta_max_3d - g.theta_max_eq22) < 1e-6
        assert g.theta_max_3d > g.theta_max_eq19 + 0.05
        assert g.squeeze_3d["free"] < g.eq30 < g.eq29
        assert g.squeeze_3d["uniform"] == pytest.approx(g.eq30, rel=1e-9)
        # at slip the uniform patch's force is the centre cone's edge: |F| = N √(1 + μ²)
        mu = math.tan(g.theta_max_eq19)
        assert g.resultant_3d == pytest.approx(g.eq30 * math.hypot(1.0, mu), rel=1e-9)
        assert g.resultant_3d < g.eq28
        # the kernel's general-object 3-D LP agrees with the lowest-point construction
        assert g.lp_normal == pytest.approx(g.construction_normal, rel=1e-4)


# ------------------------------------------------------------------ the report


def test_report_numbers_are_the_json_records(capsys, tmp_path):
    assert main(["reproduce", "--format", "json", "--report", str(tmp_path)]) == 0
    records = json.loads(capsys.readouterr().out)
    text = (tmp_path / "findings.md").read_text(encoding="utf-8")
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        pass
    else:
        assert (tmp_path / "patch_law.png").stat().st_size > 1000
        assert "![theta_max_3d](theta_max_3d.png)" in text
    numbers = [r for r in records if r["kind"] == "number"]
    claims = [r for r in records if r["kind"] == "claim"]
    counts = {v: sum(r["verdict"] == v for r in numbers) for v in ("match", "convention")}
    assert f"{len(numbers)} printed numbers: {counts['match']} match" in text
    assert f"{counts['convention']} convention" in text
    conv = [r for r in numbers if r["verdict"] == "convention"]
    assert conv
    for r in conv:
        row = (
            f"| {r['table']} | {r['quantity'].replace('|', chr(92) + '|')} | "
            f"{r['thesis_printed']} | {fmt(r['recomputed'], r['thesis_printed'])} | "
            f"{fmt(r['convention_value'], r['thesis_printed'])} |"
        )
        assert row in text
    for c in claims:
        assert c["note"].replace("|", "\\|") in text
        assert f"line {c['thesis_line']}" in text
    # every decimal number from the claims on is a JSON record's (its note, printed or
    # recomputed value)
    section = text.split("## Claims of the text", 1)[1].split("## What a reader", 1)[0]
    known = " ".join(
        " ".join(str(r[k] or "") for k in ("note", "test", "caveat", "evidence", "should_be"))
        for r in records
    ).split() + [
        x for r in numbers for x in (r["thesis_printed"], fmt(r["recomputed"], r["thesis_printed"]))
    ]
    known_text = " ".join(known)
    for number in set(re.findall(r"\d+\.\d+", section)):
        assert number in known_text, number


def test_readme_findings_are_the_reports(tmp_path):
    """Every decimal number of the docs' findings section (docs/thesis.md, moved there from
    the README by issue 19) is in the generated report."""
    page = Path(__file__).resolve().parents[2] / "docs" / "thesis.md"
    text = page.read_text(encoding="utf-8")
    heading = "## Conventions, claims and the 3-D check"
    assert heading in text
    section = text.split(heading, 1)[1]
    section = section.split("Comparing the rigorous set-of-cones test", 1)[0]
    records, claims = findings()

    generated = report.write(tmp_path, records, claims, figures=False).read_text(encoding="utf-8")
    numbers = set(re.findall(r"\d+\.\d+", section))
    assert len(numbers) > 20
    assert sorted(n for n in numbers if n not in generated) == []


def test_report_for_a_lab_with_fewer_trials(capsys, data_dir, tmp_path):
    """A lab's own data with other trial counts: the run and the report complete."""
    for name, keep in (("table16_scale_resultant_30a.csv", 11), ("table14_15a.csv", 8)):
        path = data_dir / name
        path.write_text("\n".join(path.read_text().splitlines()[:keep]) + "\n")
    out = tmp_path / "report"
    assert main(["reproduce", "--data", str(data_dir), "--report", str(out)]) == 0
    text = (out / "findings.md").read_text(encoding="utf-8")
    assert str(data_dir) in text and "## Claims of the text" in text
    assert "claims)" in capsys.readouterr().out


# ------------------------------------------------------------------ planted errors


def test_planted_slip_in_a_printed_number_is_reported(monkeypatch, tmp_path):
    """A wrong printed number (Table 8's 43.5° typed 44.5°): a printed-number mismatch, in
    the summary's wrong numbers and in the report's corrections with its right value."""
    from softgrasp_rs.reproduce import summary, thesis_values

    key = "t8.bottom.30A"
    assert thesis_values.PRINTED[key][0] == "43.5"
    monkeypatch.setitem(thesis_values.PRINTED, key, ("44.5", thesis_values.PRINTED[key][1]))
    records, claims = findings()
    (r,) = [r for r in records if r.table == "Table 8" and r.printed == "44.5"]
    assert r.verdict == "mismatch" and r.mismatch_kind == "printed number"
    assert r.should_be == "43.5"
    assert any(
        "Table 8 30A lowest arc-point model 44.5" in h for h in summary.headlines(records, claims)
    )
    text = report.write(tmp_path, records, claims, figures=False).read_text(encoding="utf-8")
    assert "30A lowest arc-point model: printed 44.5 °, should be 43.5" in text
    numbers, _ = summary.counts_line(records, claims)
    assert "5 printed numbers wrong, 14 model-vs-measurement rows" in numbers


def test_planted_false_claim_is_refuted(data_dir):
    """Trial 1 of Table 12 with both fingers' lower heights 3 mm lower: its average arc is
    now > 1 mm from the mean, so line 834's claim is false and must be reported refuted."""
    v = {(c.line, c.quantity): c for c in findings()[1]}
    key = (834, "every kept trial's arc within 1 mm of the average")
    assert v[key].verdict == "supported"
    path = data_dir / "table12_30a.csv"
    for column in ("d2_left_cm", "d2_right_cm"):
        values = _column_of(path, column)
        values[0] -= 0.3
        _rewrite(path, column, values)
    planted = {(c.line, c.quantity): c for c in findings(data_dir)[1]}[key]
    assert planted.verdict == "refuted"
    assert "30A" in planted.note and planted.test


def test_planted_correlation_makes_line_965_supported(data_dir):
    """Scale readings that follow the arcs in both 15A tests: the correlation claim of line
    965 (not supported on the thesis's data) becomes supported."""
    for name in ("17_scale_resultant_15a", "19_scale_centre_15a"):
        path = data_dir / f"table{name}.csv"
        d1, d2 = _column_of(path, "d1_cm"), _column_of(path, "d2_cm")
        arcs = 3.0 * (np.arcsin(d1 / 3.0) - np.arcsin(d2 / 3.0))
        _rewrite(path, "scale_mass_g", 30.0 + 10.0 * (arcs - arcs.mean()))
    (c,) = [c for c in findings(data_dir)[1] if c.line == 965]
    assert c.verdict == "supported"
    assert "4 of 4 significant" in c.note or "significant" in c.note


def test_claim_verdict_rules():
    from softgrasp_rs.reproduce.claims import agreement, effect, new_claim

    assert effect(2.5, 2.1) == "supported"
    assert effect(-2.5, 2.1) == "refuted"
    assert effect(2.0, 2.1) == "not supported"
    assert agreement(True) == "supported" and agreement(False) == "refuted"
    assert new_claim("q", "w", 1, None, "n").verdict == "not testable"
    with pytest.raises(ValueError, match="300"):
        new_claim("q", "w", 1, True, "x" * 301)
    with pytest.raises(ValueError, match="verdict"):
        new_claim("q", "w", 1, "maybe", "n")


def test_eq29_is_the_limiting_edge_point_independently():
    """Independent of threed: a single contact point at the arc's upper edge (polar angle
    θ + s/2R) holding W/2 with its friction at the cone limit needs exactly eq. 29's squeeze;
    uniform pressure over the arc needs eq. 30's."""
    w, mu, th, s, r = 0.2502, 0.831, math.radians(17.2), 0.399, 3.0
    a = th + s / (2 * r)
    n = -np.array([math.cos(a), math.sin(a)])
    t = np.array([-n[1], n[0]])
    t = t if t[1] > 0 else -t  # friction up, holding the weight
    p = 0.5 * w / (n[1] + mu * t[1])
    f = p * (n + mu * t)
    axis = -np.array([math.cos(th), math.sin(th)])
    alpha, omega = math.atan(mu), s / (2 * r)
    eq29 = w / (2 * math.sin(alpha - omega - th)) * math.cos(alpha - omega)
    assert f @ axis == pytest.approx(eq29, rel=1e-12)
    eq30 = w / (2 * (mu * math.cos(th) - math.sin(th)))
    psi = np.linspace(-omega, omega, 41)
    assert threed.squeeze(psi, np.ones(41), w, mu, th) == pytest.approx(eq30, rel=1e-12)
    assert threed.worst_squeeze(psi, w, mu, th) == pytest.approx(eq29, rel=1e-12)


def test_fixed_pressure_theta_max_is_the_centre_cone():
    """With the pressure shape fixed, per-point cones over a symmetric arc give θ_max = atan μ
    (eq. 19), not eq. 22: the widening of line 1053 needs free pressures."""
    from softgrasp_rs.reproduce.claims import theta_max_fixed_pressure

    for mu, s in ((0.831, 0.399), (1.1509, 0.634)):
        got = theta_max_fixed_pressure(mu, s, 3.0, points=7)
        assert got == pytest.approx(math.atan(mu), abs=1e-7)
        assert got < math.atan(mu) + s / 6.0 - 1e-3


def test_summary_screen_first_and_all(capsys):
    assert main(["reproduce"]) == 0
    out = capsys.readouterr().out.splitlines()
    head = "\n".join(out[:40])
    assert "624 printed numbers" in head and "claims:" in head
    assert "Table 5" in head and "Table 23" in head and "Headline findings" in head
    assert "printed numbers wrong" in head and "model-vs-measurement rows" in head
    assert len(out) <= 45
    assert main(["reproduce", "--all"]) == 0
    full = capsys.readouterr().out
    assert "trial 20: RF arc length" in full and len(full.splitlines()) > 600
    assert full.strip().splitlines()[-1] == out[-1]
    assert main(["reproduce", "--table", "8"]) == 0
    table = capsys.readouterr().out
    assert "30A lowest arc-point model" in table and "Headline" not in table


def test_findings_md_opens_with_summary(tmp_path):
    records, claims = findings()
    text = report.write(tmp_path, records, claims, figures=False).read_text(encoding="utf-8")
    before = text.split("## Summary", 1)[0]
    assert "|" not in before and before.count("##") == 0
    summary_section = text.split("## Summary", 1)[1].split("\n## ", 1)[0]
    assert "|---" not in summary_section
    for verdict in CLAIM_VERDICTS:
        assert f"**{verdict}**" in summary_section
    assert "Appendix A" in text and text.index("## Claims of the text") < text.index("Appendix")


def test_committed_findings_are_current(tmp_path):
    """docs/findings/findings.md is the report the code writes (regenerate with
    `softgrasp reproduce --report docs/findings`), up to the figures and Appendix A's long
    evidence, whose last digits follow the kernel's numerics (LP, sampled patches)."""
    committed = Path(__file__).resolve().parents[2] / "docs" / "findings" / "findings.md"
    records, claims = findings()
    generated = report.write(tmp_path, records, claims, figures=False).read_text(encoding="utf-8")

    def strip(text: str) -> str:
        text = re.sub(r"## Figures.*?## Appendix A", "## Appendix A", text, flags=re.S)
        return re.sub(r"## Appendix A.*?## Appendix B", "## Appendix B", text, flags=re.S)

    assert strip(committed.read_text(encoding="utf-8")) == strip(generated)
