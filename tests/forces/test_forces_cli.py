"""``softgrasp forces`` end to end."""

from __future__ import annotations

import json
import math

import pytest

from softgrasp_rs import forces
from softgrasp_rs.cli import main

ARGS = ["forces", "--weight", "0.2502", "--mu", "0.831", "--arc-length", "0.399", "--radius", "3"]


def test_text_table(capsys):
    assert main([*ARGS, "--theta", "17.2"]) == 0
    out = capsys.readouterr().out
    for m in forces.FORCE_MODELS:
        assert m in out
    assert "0.3157 N" in out  # resultant cone, Table 5's 0.316 N
    assert "0.2511 N" in out  # centre point, section 7.1's 0.251 N


def test_json_matches_the_api(capsys):
    assert main([*ARGS, "--theta", "10", "--normal-force", "0.3", "--format", "json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    for row in doc["models"]:
        m = row["model"]
        want = forces.min_normal_force(0.2502, 0.831, math.radians(10), 0.399, 3.0, m)
        assert row["squeeze_force_N"] == pytest.approx(want, rel=1e-12)
        t = forces.slip_angle(0.2502, 0.831, 0.3, 0.399, 3.0, m)
        assert row["slip_angle_deg"] == pytest.approx(math.degrees(t), rel=1e-12)


def test_cannot_hold_is_reported(capsys):
    assert main([*ARGS, "--theta", "10", "--normal-force", "0.001"]) == 0
    assert "slips at every angle" in capsys.readouterr().out
    assert main([*ARGS, "--theta", "45", "--normal-force", "1", "--model", "centre"]) == 0
    assert "cannot hold" in capsys.readouterr().out


@pytest.mark.parametrize(
    "extra", [["--weight", "-1"], ["--theta", "95"], ["--n-points", "0"], ["--radius", "nan"]]
)
def test_bad_input_exits_2(extra, capsys):
    assert main([*ARGS, *extra]) == 2
    assert "error" in capsys.readouterr().err


def test_elastic_patch_names_are_accepted(capsys):
    """``--model elastic_patch`` (an alias of section 7.1's prescribed-pressure set of cones,
    which is the elastic patch) gives that model's numbers."""
    assert forces.FORCE_MODEL_ALIASES["elastic_patch"] == "set_of_cones"
    args = [*ARGS, "--theta", "10", "--format", "json"]
    assert main([*args, "--model", "elastic_patch_hertz"]) == 0
    (row,) = json.loads(capsys.readouterr().out)["models"]
    hertz = "set_of_cones_hertz"
    want = forces.min_normal_force(0.2502, 0.831, math.radians(10), 0.399, 3.0, hertz)
    assert row["squeeze_force_N"] == pytest.approx(want, rel=1e-12)
