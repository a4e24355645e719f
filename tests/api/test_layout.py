"""The package's layout: no import cycles, two wings (general top level, thesis namespace), and
every module saying in its first line what it owns."""

from __future__ import annotations

import ast
import importlib
import warnings
from pathlib import Path

import pytest

import softgrasp_rs as sg

PACKAGE = Path(sg.__file__).resolve().parent

# Edges allowed to close a cycle: none (batch.py <-> _dask_batch.py went with Dask's private
# block runner, plot.py -> cli.grasp with the fingertip parser's move to _tipspec).
KNOWN_CYCLE_EDGES: set[tuple[str, str]] = set()


def module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def modules() -> dict[str, Path]:
    return {module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def resolve(target: str, known: dict[str, Path]) -> str | None:
    """The package module ``target`` names (itself, or its nearest enclosing module)."""
    while target:
        if target in known:
            return target
        target = target.rpartition(".")[0]
    return None


def imports_of(name: str, path: Path, known: dict[str, Path]) -> set[str]:
    """Package modules imported anywhere in ``path``: module level, inside functions, classes
    and ``if TYPE_CHECKING`` blocks alike (an import cycle through a function body still
    ties the two modules together)."""
    is_pkg = path.name == "__init__.py"
    out: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = name.split(".")
                base = base[: len(base) - node.level + (1 if is_pkg else 0)]
                mod = ".".join([*base, *([node.module] if node.module else [])])
            else:
                mod = node.module or ""
            # `from pkg import sub` imports the submodule when there is one.
            targets = [f"{mod}.{a.name}" if f"{mod}.{a.name}" in known else mod for a in node.names]
        else:
            continue
        for t in targets:
            r = resolve(t, known)
            if r is not None and r != name:
                out.add(r)
    return out


def import_graph() -> dict[str, set[str]]:
    sources = modules()
    # The compiled kernel (``_core``, described by ``_core.pyi``) imports nothing of ours, but
    # `from softgrasp_rs import _core` names it, not the package.
    compiled = {module_name(p.with_suffix(".py")): p for p in PACKAGE.rglob("*.pyi")}
    known = {**compiled, **sources}
    graph = {name: imports_of(name, path, known) for name, path in sources.items()}
    return {**{name: set() for name in compiled}, **graph}


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One cycle of ``graph`` as a list of modules (first == last), or None."""
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(u: str) -> list[str] | None:
        state[u] = 1
        stack.append(u)
        for v in sorted(graph.get(u, ())):
            if state.get(v) == 1:
                return [*stack[stack.index(v) :], v]
            if v not in state and (found := visit(v)) is not None:
                return found
        stack.pop()
        state[u] = 2
        return None

    for u in sorted(graph):
        if u not in state and (found := visit(u)) is not None:
            return found
    return None


def test_graph_sees_function_level_and_relative_imports(tmp_path):
    # The checker itself: a function-level import and a package-relative one are edges.
    known = {"p": Path("p/__init__.py"), "p.a": Path("p/a.py"), "p.b": Path("p/b.py")}
    probe = tmp_path / "c.py"
    probe.write_text("def f():\n    from p import b\n    from . import a\n", encoding="utf-8")
    assert imports_of("p.c", probe, known) == {"p.a", "p.b"}
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": set()}) is None


def test_no_import_cycles():
    graph = import_graph()
    for u, v in KNOWN_CYCLE_EDGES:
        assert v in graph[u], f"known edge {u} -> {v} is gone: delete it from KNOWN_CYCLE_EDGES"
        graph[u].discard(v)
    assert find_cycle(graph) is None, f"import cycle: {' -> '.join(find_cycle(graph) or [])}"


def test_every_module_opens_with_what_it_owns():
    missing = []
    for name, path in modules().items():
        doc = ast.get_docstring(ast.parse(path.read_text(encoding="utf-8")), clean=False)
        if not doc or not doc.split("\n", 1)[0].strip():
            missing.append(name)
    assert not missing, f"modules without a one-line summary: {missing}"


def test_thesis_wing_holds_the_parametric_names():
    for name in sg.thesis.MOVED_FROM_TOP_LEVEL:
        assert name in sg.thesis.__all__
        assert name not in sg.__all__, f"{name} is in softgrasp_rs.__all__"
    # The presets are still where they were.
    assert sg.thesis.RADIUS == 3.0
    assert sg.thesis.fingertip("30A").mu == pytest.approx(0.8310)


@pytest.mark.parametrize("name", sorted(sg.thesis.MOVED_FROM_TOP_LEVEL))
def test_old_top_level_names_warn_and_still_work(name):
    with pytest.warns(DeprecationWarning, match=f"softgrasp_rs.thesis.{name}"):
        old = getattr(sg, name)
    assert old is getattr(sg.thesis, name)
    with pytest.warns(DeprecationWarning):
        exec(f"from softgrasp_rs import {name}", {})


def test_old_name_answers_the_same():
    with pytest.warns(DeprecationWarning):
        old = sg.contact_patch_2d(3.0, 1.0, 0.3, 0.2, 5)
    new = sg.thesis.contact_patch_2d(3.0, 1.0, 0.3, 0.2, 5)
    assert (old.points == new.points).all() and old.arc_length == new.arc_length


def test_unknown_attribute_is_still_an_attribute_error():
    with pytest.raises(AttributeError, match="no_such_name"):
        _ = sg.no_such_name  # type: ignore[attr-defined]


def test_general_names_do_not_warn():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for name in sg.__all__:
            getattr(sg, name)
        for name in sg.thesis.__all__:
            getattr(importlib.import_module("softgrasp_rs.thesis"), name)
