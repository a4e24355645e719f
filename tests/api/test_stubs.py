"""The hand-written stubs ``_core.pyi`` agree with the compiled module ``softgrasp_rs._core``.

- ``mypy.stubtest`` (names, parameters, defaults) passes, with the allowlist
  ``.stubtest-allowlist`` at the repository root holding only explained exceptions;
- every name of ``softgrasp_rs.__all__`` exists, every ``_core`` name the Python layer uses is
  in the stub and in the module, and every name the module exports is in the stub;
- what each compiled function returns for a valid call has the type its stub annotation says
  (stubtest cannot see return types of compiled functions).
"""

from __future__ import annotations

import ast
import inspect
import math
import subprocess
import sys
import types
from collections.abc import Callable
from pathlib import Path
from typing import Any, Union, get_args, get_origin

import numpy as np
import pytest
from numpy.typing import NDArray

import softgrasp_rs as sg
from softgrasp_rs import _core

ROOT = Path(__file__).resolve().parents[2]
PACKAGE = Path(sg.__file__).resolve().parent
STUB = PACKAGE / "_core.pyi"
ALLOWLIST = ROOT / ".stubtest-allowlist"


def stub_tree() -> ast.Module:
    return ast.parse(STUB.read_text(encoding="utf-8"))


def stub_functions() -> dict[str, ast.FunctionDef]:
    return {n.name: n for n in stub_tree().body if isinstance(n, ast.FunctionDef)}


def stub_names() -> set[str]:
    names = set(stub_functions())
    names.update(n.name for n in stub_tree().body if isinstance(n, ast.ClassDef))
    for node in stub_tree().body:
        if isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.add(node.target.id)
        elif isinstance(node, ast.Assign):
            names.update(t.id for t in node.targets if isinstance(t, ast.Name))
    return names


def test_stubtest_passes():
    pytest.importorskip("mypy")
    cmd = [sys.executable, "-m", "mypy.stubtest", "softgrasp_rs._core", "--concise"]
    if ALLOWLIST.exists():
        cmd += ["--allowlist", str(ALLOWLIST)]
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, f"stubtest failed:\n{proc.stdout}\n{proc.stderr}"


def test_every_public_name_exists():
    missing = [n for n in sg.__all__ if not hasattr(sg, n)]
    assert not missing
    assert len(set(sg.__all__)) == len(sg.__all__), "duplicated names in __all__"


def _core_uses() -> set[str]:
    used: set[str] = set()
    for path in PACKAGE.rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if (
                isinstance(node, ast.Attribute)
                and isinstance(node.value, ast.Name)
                and node.value.id == "_core"
            ):
                used.add(node.attr)
            elif isinstance(node, ast.ImportFrom) and node.module == "softgrasp_rs._core":
                used.update(a.name for a in node.names)
    return used


def test_every_core_name_used_is_stubbed_and_exists():
    used = _core_uses()
    assert used, "no use of _core found: the scan is broken"
    assert not sorted(used - stub_names()), "used but not in _core.pyi"
    assert not sorted(n for n in used if not hasattr(_core, n)), "used but not in _core"


def test_every_core_export_is_stubbed():
    exported = set(getattr(_core, "__all__", [n for n in dir(_core) if not n.startswith("_")]))
    assert not sorted(exported - stub_names()), "exported by _core but not in _core.pyi"
    assert not sorted(set(stub_functions()) - exported), "in _core.pyi but not exported"


def test_stub_parameters_match_the_compiled_signatures():
    # The part of stubtest that needs no mypy: parameter names, order and which have defaults.
    for name, fn in stub_functions().items():
        runtime = inspect.signature(getattr(_core, name))
        args = fn.args.args
        stub = [(a.arg, i >= len(args) - len(fn.args.defaults)) for i, a in enumerate(args)]
        got = [(p.name, p.default is not p.empty) for p in runtime.parameters.values()]
        assert stub == got, name


# --- runtime return values against the stubs' return annotations


def conforms(value: object, tp: Any) -> bool:
    if tp is Any:
        return True
    if tp is None or tp is type(None):
        return value is None
    origin = get_origin(tp)
    if origin in (Union, types.UnionType):
        return any(conforms(value, t) for t in get_args(tp))
    if tp is bool:
        return type(value) is bool
    if tp is float:
        return type(value) is float
    if tp is int:
        return type(value) is int
    if tp is str:
        return type(value) is str
    if origin is np.ndarray:
        dtype = get_args(get_args(tp)[1])[0]
        return isinstance(value, np.ndarray) and value.dtype == np.dtype(dtype)
    if origin is tuple:
        args = get_args(tp)
        if len(args) == 2 and args[1] is Ellipsis:
            return isinstance(value, tuple) and all(conforms(v, args[0]) for v in value)
        return (
            isinstance(value, tuple)
            and len(value) == len(args)
            and all(conforms(v, t) for v, t in zip(value, args, strict=True))
        )
    if origin is dict:
        k, v = get_args(tp)
        return isinstance(value, dict) and all(
            conforms(a, k) and conforms(b, v) for a, b in value.items()
        )
    raise NotImplementedError(f"annotation {tp!r}")


def stub_namespace() -> dict[str, Any]:
    ns: dict[str, Any] = {"np": np, "NDArray": NDArray, "Any": Any, "Callable": Callable}
    for node in stub_tree().body:  # module-level aliases such as _PatchArrays
        if isinstance(node, ast.Assign) and isinstance(node.targets[0], ast.Name):
            ns[node.targets[0].id] = eval(ast.unparse(node.value), ns)
    return ns


def f64(*xs: float) -> NDArray[np.float64]:
    return np.array(xs, dtype=np.float64)


W2 = sg.thesis.grasp_wrenches_2d(0.2, 0.5, 0.5, n_points=4, radius=3.0)
DOWN = -0.5 * math.pi
PTS2 = np.array([[3.0, 0.0], [-3.0, 0.0]])
PTS3 = np.array([[3.0, 0.0, 0.0], [-3.0, 0.0, 0.0]])
# A fingertip 10 above the origin looking down (approach −z).
DOWN4 = np.array([[[1.0, 0, 0, 0], [0, -1.0, 0, 0], [0, 0, -1.0, 10.0], [0, 0, 0, 1.0]]])

# name -> valid calls (each returns what the stub promises)
SAMPLES = {
    "theta_max_closed_form": [lambda: _core.theta_max_closed_form(f64(0.5), f64(0.1), 3.0, "top")],
    "sweep": [
        lambda: _core.sweep(
            np.zeros((2, 1, 1), bool), f64(0.1, 0.2), f64(0.5), f64(0.1), 3.0, "set_of_cones", 4
        ),
        lambda: _core.sweep(
            None, f64(0.1, 0.2), f64(0.5), f64(0.1), 3.0, "set_of_cones", 4, check_only=True
        ),
    ],
    "grasp_wrenches_2d": [lambda: _core.grasp_wrenches_2d("top", 3.0, 0.2, 0.5, 1, 0.5)],
    "cone_edges_2d": [lambda: _core.cone_edges_2d((0.0, -1.0), 0.5)],
    "effective_half_angle_array": [
        lambda: _core.effective_half_angle_array(f64(0.5), f64(0.1), 3.0, "resultant")
    ],
    "check_output_size": [lambda: _core.check_output_size([2, 3], 8, 1 << 20)],
    "theta_max_map": [
        lambda: _core.theta_max_map(
            np.zeros((1, 1)), f64(0.5), f64(0.1), 3.0, "set_of_cones", 1e-3, 4
        ),
        lambda: _core.theta_max_map(
            None, f64(0.5), f64(0.1), 3.0, "set_of_cones", 1e-3, 4, check_only=True
        ),
    ],
    "min_normal_force_array": [
        lambda: _core.min_normal_force_array(
            f64(1.0), f64(0.5), f64(0.2), f64(0.1), 3.0, "centre", DOWN, 5
        )
    ],
    "slip_angle_array": [
        lambda: _core.slip_angle_array(
            f64(1.0), f64(0.5), f64(2.0), f64(0.1), 3.0, "centre", DOWN, 5
        )
    ],
    "contact_forces": [
        lambda: _core.contact_forces(1.0, 0.5, 0.2, 0.1, 3.0, "set_of_cones_free", DOWN, 5),
        lambda: _core.contact_forces(1.0, 0.1, 1.4, 0.1, 3.0, "centre", DOWN, 5),  # None
    ],
    "force_closure": [lambda: _core.force_closure(W2)],
    "epsilon_quality": [lambda: _core.epsilon_quality(W2)],
    "closure_margin": [lambda: _core.closure_margin(W2)],
    "force_closure_batch": [lambda: _core.force_closure_batch(np.stack([W2, W2]))],
    "epsilon_quality_batch": [lambda: _core.epsilon_quality_batch(np.stack([W2, W2]))],
    "closure_margin_batch": [lambda: _core.closure_margin_batch(np.stack([W2, W2]))],
    "closure_tolerance": [_core.closure_tolerance],
    "nguyen_two_contacts": [
        lambda: _core.nguyen_two_contacts(
            (((0.0, 0.0), (1.0, 0.0)), ((1.0, 0.0), (-1.0, 0.0))), 0.5
        )
    ],
    "contact_patch_2d": [lambda: _core.contact_patch_2d(3.0, 1.0, 0.2, 0.3, 5)],
    "max_torsion": [
        lambda: _core.max_torsion(_core.contact_patch_sphere(3.0, 1.0, 0, 0.3, 2, 4)[:3], 0.5, 1.0)
    ],
    "limit_surface": [
        lambda: _core.limit_surface(
            _core.contact_patch_sphere(3.0, 1.0, 0, 0.3, 2, 4)[:3], 0.5, 1.0, 8
        )
    ],
    "limit_curve": [
        lambda: _core.limit_curve(_core.contact_patch_2d(3.0, 1.0, 0.2, 0.3, 5)[:3], 0.5, 1.0, 8)
    ],
    "mujoco_friction": [
        lambda: _core.mujoco_friction(_core.contact_patch_sphere(3.0, 1.0, 0, 0.3, 2, 4)[:3], 0.5)
    ],
    "contact_patch_arc": [lambda: _core.contact_patch_arc(3.0, 0.2, 0.5, 5, "hertz")],
    "contact_patch_sphere": [lambda: _core.contact_patch_sphere(3.0, 1.0, 0.2, 0.3, 2, 4)],
    "contact_patch_cylinder": [lambda: _core.contact_patch_cylinder(3.0, 5.0, 1.0, 0.2, 0.3, 3, 3)],
    "cylinder_patch_extent": [lambda: _core.cylinder_patch_extent(3.0, 1.0, 0.3)],
    "contact_wrenches_2d": [
        lambda: _core.contact_wrenches_2d(
            (PTS2, -PTS2 / 3), 0.5, "point_with_friction", (0.0, 0.0), 3.0
        )
    ],
    "contact_wrenches_3d": [
        lambda: _core.contact_wrenches_3d(
            (PTS3, -PTS3 / 3), 0.5, "soft_finger", 0.1, 4, (0.0, 0.0, 0.0), 3.0
        )
    ],
    "symmetric_grasp_2d": [lambda: _core.symmetric_grasp_2d(3.0, 0.2, 0.5, 4, 0.5, 3.0)],
    "cone_edges_3d": [lambda: _core.cone_edges_3d((0.0, 0.0, 1.0), 0.5, 4)],
    "tangent_basis": [lambda: _core.tangent_basis((0.0, 0.0, 1.0))],
    "contact_patch": [
        lambda: _core.contact_patch(
            _core.Object.sphere(3.0), _core.Fingertip.ball(1.0), DOWN4, 0.2, 2, 4
        )
    ],
    "grasp_wrenches": [
        lambda: _core.grasp_wrenches(
            (_core.Object.sphere(3.0), _core.Fingertip.ball(1.0), 0.2, "point", 4, 1, 4),
            DOWN4,
            0.5,
        )
    ],
    "grasp_squeeze": [
        lambda: _core.grasp_squeeze(
            (_core.Object.sphere(3.0), _core.Fingertip.ball(1.0), 0.2, "point", 4, 1, 4),
            DOWN4,
            0.5,
            [0.0, 0.0, -1.0, 0.0, 0.0, 0.0],
        )  # None: one finger from above cannot hold a weight
    ],
    "patch_layout": [lambda: _core.patch_layout(16)],
    "pose_array": [
        lambda: _core.pose_array(DOWN4[0]),
        lambda: _core.pose_array(DOWN4[None], "grasps", batched=True),
    ],
    "cast_rays": [
        lambda: _core.cast_rays(
            _core.Object.sphere(1.0), np.array([[0, 0, 5.0]]), np.array([[0, 0, -1.0]])
        )
    ],
    "evaluate_grasps_into": [
        lambda: _core.evaluate_grasps_into(
            np.zeros(1, bool),
            np.zeros(1, bool),
            np.zeros(1),
            (_core.Object.sphere(3.0), _core.Fingertip.ball(1.0), 0.2, "point", 4, 1, 4),
            DOWN4[None],
            0.5,
            True,
        )
    ],
    "min_friction_into": [
        lambda: _core.min_friction_into(
            np.zeros(1),
            (_core.Object.sphere(3.0), _core.Fingertip.ball(1.0), 0.2, "point", 4, 1, 4),
            DOWN4[None],
            2.0,
            1e-3,
        )
    ],
}


def test_every_stubbed_function_has_a_sample():
    assert set(SAMPLES) == set(stub_functions())


@pytest.mark.parametrize("name", sorted(SAMPLES))
def test_return_values_match_the_stub(name):
    ns = stub_namespace()
    tp = eval(ast.unparse(stub_functions()[name].returns), ns)
    for sample in SAMPLES[name]:
        value = sample()
        assert conforms(value, tp), f"{name} returned {value!r}, stub says {tp}"
