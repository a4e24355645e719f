"""Regression tests of issue 19's CLI friction points: defaults in every ``--help`` and the
same as the API's, ε at every μ, no silent overwrite, memory checked before sampling or
loading, progress with an ETA, file-type errors in one line, and the figures' legends and
titles true to the labels."""

from __future__ import annotations

import argparse
import inspect
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

import softgrasp_rs as sg
from softgrasp_rs.cli import build_parser, main
from softgrasp_rs.grasp import DEFAULT_MAX_POINTS

pybullet_data = pytest.importorskip("pybullet_data")
pytest.importorskip("trimesh")
DUCK = os.path.join(pybullet_data.getDataPath(), "duck.obj")
ROOT = Path(__file__).resolve().parents[2]


def _sub_parsers() -> dict[str, argparse.ArgumentParser]:
    parser = build_parser()
    action = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return dict(action.choices)


@pytest.mark.parametrize("command", ["grasp", "sweep", "plot", "forces", "reproduce"])
def test_every_help_shows_every_default(command):
    sub = _sub_parsers()[command]
    text = "".join(sub.format_help().split())  # wrapping may break at hyphens
    for a in sub._actions:
        if a.help is argparse.SUPPRESS or any(
            a.default is x for x in (None, False, argparse.SUPPRESS)
        ):
            continue
        if not a.option_strings:
            continue
        helptext = " ".join(sub._get_formatter()._expand_help(a).split())
        assert "default" in helptext.lower(), (command, a.option_strings, helptext)
        assert "".join(helptext.split()) in text


def test_grasp_defaults_are_the_apis():
    sub = _sub_parsers()["grasp"]
    defaults = {a.dest: a.default for a in sub._actions}
    api = inspect.signature(sg.evaluate_grasps).parameters
    assert defaults["max_points"] == api["max_points"].default == DEFAULT_MAX_POINTS
    assert defaults["edges"] == api["edges"].default
    assert defaults["model"] == api["model"].default
    assert defaults["mu_max"] == inspect.signature(sg.min_friction).parameters["mu_max"].default
    # the figure module takes the constant from the same place (no copied 33)
    from softgrasp_rs import _plot3d

    for f in (_plot3d.plot_grasp, _plot3d.draw_grasp, _plot3d.grasp_figure):
        assert inspect.signature(f).parameters["max_points"].default is DEFAULT_MAX_POINTS
    assert "= 33" not in Path(_plot3d.__file__).read_text()


def _grasp(tmp_path, *extra):
    out = tmp_path / "labels.npz"
    args = ["grasp", DUCK, "--sample", "30", "--fingertip", "ball:0.1", "--depth", "0.03"]
    return out, [*args, "--out", str(out), *extra]


def test_no_silent_overwrite(tmp_path, capsys):
    out, args = _grasp(tmp_path, "--quiet")
    assert main(args) == 0
    before = out.stat().st_mtime_ns
    capsys.readouterr()
    assert main(args) == 2
    err = capsys.readouterr().err
    assert "exists" in err and "--force" in err and len(err.strip().splitlines()) == 1
    assert out.stat().st_mtime_ns == before
    assert main([*args, "--force"]) == 0
    sweep = tmp_path / "s.npz"
    small = ["sweep", "--theta-deg", "0 10 3", "--mu", "0.5 1 2", "--arc-length", "0 1 2"]
    small += ["--models", "bottom", "--out", str(sweep), "--no-progress"]
    assert main(small) == 0
    assert main(small) == 2
    assert "--force" in capsys.readouterr().err
    assert main([*small, "--force"]) == 0


def test_sample_is_checked_against_memory_before_allocating(tmp_path, capsys):
    _, args = _grasp(tmp_path, "--quiet")
    args[args.index("--sample") + 1] = str(10**9)
    t0 = time.perf_counter()
    assert main(args) == 2
    assert time.perf_counter() - t0 < 10
    err = capsys.readouterr().err
    assert "--sample 1000000000" in err and "too large" in err and "--max-gib" in err
    assert len(err.strip().splitlines()) == 1


def test_grasps_file_is_checked_from_its_header(tmp_path, capsys):
    src = tmp_path / "g.npz"
    np.savez(src, poses=np.tile(np.eye(4), (1000, 2, 1, 1)))
    out = tmp_path / "l.npz"
    args = ["grasp", DUCK, "--grasps", str(src), "--fingertip", "ball:0.1", "--depth", "0.03"]
    assert main([*args, "--out", str(out), "--max-gib", "1e-6", "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "--grasps" in err and "too large" in err
    np.savez(src, rows=np.zeros(3))
    assert main([*args, "--out", str(out), "--quiet"]) == 2
    assert "expected an array 'poses'" in capsys.readouterr().err


def test_too_large_is_the_library_error(tmp_path):
    from softgrasp_rs.cli.grasp import _sample
    from softgrasp_rs.errors import TooLargeError

    ns = argparse.Namespace(sample=10**9, mu=[0.5], seed=0, quiet=True)
    with pytest.raises(TooLargeError):
        _sample(sg.Object.sphere(1.0), ns, 2**30)


def test_progress_bars_for_sampling_and_labelling(tmp_path, capsys):
    pytest.importorskip("tqdm")
    _, args = _grasp(tmp_path, "--min-mu")
    assert main(args) == 0
    err = capsys.readouterr().err
    for what in ("sampling antipodal candidates", "labelling at mu=0.5", "least mu"):
        assert what in err
    assert "grasp/s" in err  # tqdm's rate (and its ETA, "<00:00")


def test_progress_without_tqdm_prints_an_eta(monkeypatch, capsys):
    from softgrasp_rs.cli._common import Progress

    monkeypatch.setitem(sys.modules, "tqdm", None)
    bar = Progress("labelling", 10)
    assert bar.bar is None
    bar(5, 10)
    bar(10, 10)
    bar.close()
    err = capsys.readouterr().err
    assert "labelling: 10/10 grasps" in err and "ETA" in err


def test_labels_match_evaluate_grasps_at_every_mu(tmp_path, capsys):
    out, args = _grasp(tmp_path, "--mu", "0.3", "0.6", "--quiet")
    assert main(args) == 0
    summary = json.loads(capsys.readouterr().out)
    obj = sg.Object.from_file(DUCK)
    tip = sg.Fingertip.ball(0.1, "hertz")
    with np.load(out) as f:
        for k, mu in enumerate((0.3, 0.6)):
            lab = sg.evaluate_grasps(obj, tip, f["poses"], 0.03, mu)
            np.testing.assert_array_equal(lab.epsilon, f["epsilon_by_mu"][k])
            fc = lab.force_closure
            want = float(np.median(lab.epsilon[fc])) if fc.any() else None
            assert summary["epsilon_median"][f"{mu:g}"] == want
        assert int(f["max_points"]) == DEFAULT_MAX_POINTS and int(f["edges"]) == 8


def test_default_fingertip_is_named_when_the_depth_does_not_fit(tmp_path, capsys):
    out = tmp_path / "l.npz"
    args = ["grasp", DUCK, "--sample", "5", "--depth", "0.03", "--out", str(out), "--quiet"]
    assert main(args) == 2
    err = capsys.readouterr().err
    assert "default --fingertip ball:0.01" in err and len(err.strip().splitlines()) == 1


def test_file_type_errors_are_one_line(tmp_path, capsys):
    png = tmp_path / "picture.png"
    png.write_bytes(b"\x89PNG\r\n\x1a\n" + bytes(64))
    out = tmp_path / "l.npz"
    args = ["--sample", "5", "--fingertip", "ball:0.1", "--depth", "0.03", "--out", str(out)]
    assert main(["grasp", str(png), *args]) == 2
    err = capsys.readouterr().err
    assert "not a mesh file" in err and len(err.strip().splitlines()) == 1
    assert main(["plot", DUCK, "--out-dir", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "not a sweep or label file" in err and "a mesh" in err and "pickle" not in err
    assert main(["plot", str(png), "--out-dir", str(tmp_path)]) == 2
    assert "a PNG image" in capsys.readouterr().err


def test_a_label_file_where_a_sweep_is_expected(tmp_path, capsys):
    out, args = _grasp(tmp_path, "--quiet")
    assert main(args) == 0
    from softgrasp_rs.plot import load

    with pytest.raises(ValueError, match="looks like a 'softgrasp grasp' label file"):
        load(out)


def test_mesh_extra_brings_what_trimesh_needs_for_obj_materials():
    tomllib = pytest.importorskip("tomllib")
    extras = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"][
        "optional-dependencies"
    ]
    names = {r.split(">")[0].split("=")[0].split("[")[0].strip().lower() for r in extras["mesh"]}
    # duck.obj has a .mtl with a texture: trimesh needs Pillow to read it
    assert {"trimesh", "pillow"} <= names


def test_figure_legend_and_titles_are_true_to_the_labels(tmp_path, capsys):
    out, args = _grasp(tmp_path, "--max-points", "12", "--edges", "6", "--min-mu", "--quiet")
    assert main(args) == 0
    with np.load(out) as f:
        data = {k: f[k] for k in f.files}
    # a reason column, as GraspLabels.reason provides it
    data["reason"] = np.where(data["valid"], "", "missed")
    np.savez(out, **data)
    import softgrasp_rs._plot3d as p3
    from softgrasp_rs import plot

    seen: dict[str, list] = {}
    orig = p3.plot_grasps

    def spy(*a, **k):
        fig = p3.grasp_figure(*a[:5], **{x: y for x, y in k.items() if x != "dpi"})
        seen["titles"] = [ax.get_title() for ax in fig.axes]
        seen["legends"] = [ax.get_legend_handles_labels()[1] for ax in fig.axes]
        seen["xlabels"] = [ax.get_xlabel() for ax in fig.axes]
        return orig(*a, **k)

    p3.plot_grasps = spy
    try:
        plot.plot_labels(out, tmp_path / "figs", dpi=40, n_best=2)
    finally:
        p3.plot_grasps = orig
    assert len(seen["titles"]) == 2  # one panel per grasp
    best = np.argsort(-np.where(data["valid"], data["epsilon"], -1.0), kind="stable")[:2]
    for title, i in zip(seen["titles"], best, strict=True):
        assert f"ε = {data['epsilon'][i]:.4g}" in title
        assert f"least μ = {data['min_friction'][i]:.4g}" in title
    for labels in seen["legends"]:
        assert len(labels) == 2  # both fingers
        assert all("× 6 cone edges" in x for x in labels)
        assert all(int(x.split(": ")[1].split()[0]) <= 12 for x in labels)
    assert all("mesh units" in x for x in seen["xlabels"])
    assert plot.reason_counts(data["reason"]) == (
        {"missed": int((~data["valid"]).sum())} if (~data["valid"]).any() else {}
    )


def test_plot_does_not_import_the_cli(tmp_path):
    code = (
        "import sys, softgrasp_rs.plot, softgrasp_rs._tipspec; "
        "assert not [m for m in sys.modules if m.startswith('softgrasp_rs.cli')]"
    )
    subprocess.run([sys.executable, "-c", code], check=True)
