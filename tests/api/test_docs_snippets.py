"""Every code block of the README and of the documentation pages runs (issue 19).

Each page's ``python`` blocks are executed in order in one namespace (a page builds on its
earlier blocks), in a fresh temporary folder; a literal ``...`` (a placeholder) is refused.
``pycon`` blocks (``>>>`` with the output) are checked by doctest. The ``softgrasp`` lines of
``sh`` blocks are run through the CLI's ``main`` and must exit 0 (other lines of ``sh``
blocks -- pip, cargo, make -- are the install and CI commands, run by CI itself).
``console`` blocks (``$`` prompts) show commands that need a cluster or your own files and
are not run. The API reference must list every public name.
"""

from __future__ import annotations

import ast
import doctest
import re
import shlex
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
DOCS = ROOT / "docs"
FENCE = re.compile(r"^```([A-Za-z0-9_-]*)[^\n]*\n(.*?)^```\s*$", re.M | re.S)


def _pages() -> list[Path]:
    skip = {"_build", "generated", "gallery", "findings"}
    pages = [ROOT / "README.md"]
    pages += sorted(p for p in DOCS.rglob("*.md") if not skip & set(p.relative_to(DOCS).parts[:-1]))
    return pages


def blocks(path: Path) -> list[tuple[str, str, int]]:
    """(language, code, line) of each fenced block of ``path``."""
    text = path.read_text(encoding="utf-8")
    return [
        (m.group(1), m.group(2), text.count("\n", 0, m.start()) + 1) for m in FENCE.finditer(text)
    ]


def test_the_pages_have_code_to_run():
    langs = {lang for p in _pages() for lang, _, _ in blocks(p)}
    assert {"python", "sh"} <= langs
    assert len(_pages()) >= 12


def _no_placeholder(code: str, where: str) -> None:
    tree = ast.parse(code, where)
    for node in ast.walk(tree):
        if isinstance(node, ast.Constant) and node.value is Ellipsis:
            raise AssertionError(f"{where}: a literal ... placeholder")


@pytest.mark.parametrize("page", _pages(), ids=lambda p: str(p.relative_to(ROOT)))
def test_code_blocks_run(page, tmp_path, monkeypatch, capsys):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from softgrasp_rs.cli import main

    monkeypatch.chdir(tmp_path)
    namespace: dict[str, object] = {"__name__": "__docs__"}
    ran = 0
    for lang, code, line in blocks(page):
        where = f"{page.relative_to(ROOT)}:{line}"
        if lang == "python":
            _no_placeholder(code, where)
            exec(compile(code, where, "exec"), namespace)
            ran += 1
        elif lang == "pycon":
            test = doctest.DocTestParser().get_doctest(code, namespace, where, where, line)
            runner = doctest.DocTestRunner(optionflags=doctest.NORMALIZE_WHITESPACE)
            runner.run(test, out=print)
            assert runner.failures == 0, f"{where}: doctest failed (see the output above)"
            namespace.update(test.globs)
            ran += 1
        elif lang == "sh":
            for cmd in code.splitlines():
                cmd = cmd.split(" #")[0].strip()
                if not cmd.startswith("softgrasp "):
                    continue
                argv = shlex.split(cmd)[1:]
                assert main(argv) == 0, f"{where}: {cmd!r} failed"
                ran += 1
        plt.close("all")
    if page.name not in ("rust.md", "development.md", "performance.md", "index.md"):
        assert ran, f"{page}: no block ran"


def test_api_reference_lists_every_public_name():
    import softgrasp_rs as sg

    api = (DOCS / "api.rst").read_text(encoding="utf-8")
    listed = set(re.findall(r"^   ([A-Za-z_][A-Za-z0-9_.]*)\s*$", api, re.M))
    public = {n for n in sg.__all__ if not n.startswith("_")}
    modules = {n for n in public if type(getattr(sg, n)).__name__ == "module"}
    missing = (public - modules - {"__version__"}) - listed
    assert not missing, f"docs/api.rst does not list {sorted(missing)}"
    assert modules <= listed | {"errors", "reference", "thesis"}
    for name in public - modules - {"__version__", "FC_TOL", "GRASP_CONTACT_MODELS"}:
        assert (getattr(sg, name).__doc__ or "").strip(), f"{name} has no docstring"
