"""The layer order of the packages (``[tool.importlinter]`` of pyproject.toml) and no import cycle.

Two methods: import-linter over its import graph, and an independent walk of the source with
``ast`` (every ``import`` statement, those inside functions included) that builds the graph
between the children of ``hqcert`` and checks the same layer order and the absence of cycles.
Both are also run on small packages built to break the rules, so a broken rule is seen.
"""

from __future__ import annotations

import ast
import os
import subprocess
import sys
import textwrap
import tomllib
from pathlib import Path

import pytest

import hqcert

PYPROJECT = Path(__file__).resolve().parents[1] / "pyproject.toml"
PACKAGE_DIR = Path(hqcert.__file__).resolve().parent


def _module_name(path: Path, root: Path) -> tuple[str, bool]:
    """Dotted name of a source file below ``root`` (the folder holding the top package)."""
    parts = list(path.relative_to(root).with_suffix("").parts)
    is_package = parts[-1] == "__init__"
    return ".".join(parts[:-1] if is_package else parts), is_package


def _imported(tree: ast.AST, module: str, is_package: bool) -> set[str]:
    """Absolute names imported anywhere in a module (``from m import n``: ``m`` and ``m.n``)."""
    package = module.split(".") if is_package else module.split(".")[:-1]
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = package[: len(package) - node.level + 1] if node.level else []
            source = ".".join([*base, *([node.module] if node.module else [])])
            names.add(source)
            names.update(f"{source}.{alias.name}" for alias in node.names)
    return names


def child_graph(package_dir: Path) -> dict[str, set[str]]:
    """Imports between the direct children of a package: ``{child: {children it imports}}``.

    A child is a top-level module or subpackage (``hqcert.criteria``); imports within a child and
    of the package itself are left out.
    """
    root, top = package_dir.parent, package_dir.name
    graph: dict[str, set[str]] = {}
    for path in sorted(package_dir.rglob("*.py")):
        module, is_package = _module_name(path, root)
        parts = module.split(".")
        if len(parts) < 2:
            continue
        child = ".".join(parts[:2])
        edges = graph.setdefault(child, set())
        for name in _imported(ast.parse(path.read_text(encoding="utf-8")), module, is_package):
            target = name.split(".")
            if target[0] == top and len(target) > 1 and ".".join(target[:2]) != child:
                edges.add(".".join(target[:2]))
    existing = set(graph)
    return {child: edges & existing for child, edges in graph.items()}


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One cycle of ``graph`` (its nodes in order, the first repeated at the end), or None."""
    state: dict[str, str] = {}
    path: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = "open"
        path.append(node)
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == "open":
                return [*path[path.index(nxt) :], nxt]
            if nxt not in state and (cycle := visit(nxt)) is not None:
                return cycle
        state[node] = "done"
        path.pop()
        return None

    for node in sorted(graph):
        if node not in state and (cycle := visit(node)) is not None:
            return cycle
    return None


def _layer_contract(pyproject: Path) -> dict:
    contracts = tomllib.loads(pyproject.read_text(encoding="utf-8"))["tool"]["importlinter"]
    return next(c for c in contracts["contracts"] if c["type"] == "layers")


def layer_violations(graph: dict[str, set[str]], layers: list[str]) -> list[tuple[str, str]]:
    """Imports that go up the layer order, or sideways between independent siblings (``a | b``)."""
    rank: dict[str, int] = {}
    independent: dict[str, bool] = {}
    for index, layer in enumerate(layers):
        for name in layer.split("|" if "|" in layer else ":"):
            rank[name.strip().strip("()")] = index
            independent[name.strip().strip("()")] = ":" not in layer
    bad = []
    for importer, imported in sorted((a, b) for a, edges in graph.items() for b in edges):
        if importer in rank and imported in rank:
            if rank[imported] < rank[importer] or (
                rank[imported] == rank[importer] and independent[importer]
            ):
                bad.append((importer, imported))
    return bad


def _lint_imports(config: Path, python_path: Path) -> subprocess.CompletedProcess:
    code = (
        "import sys; from importlinter.cli import lint_imports; "
        f"sys.exit(lint_imports(config_filename={str(config)!r}, no_cache=True))"
    )
    env = {**os.environ, "PYTHONPATH": str(python_path)}
    return subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=120
    )


def test_import_linter_keeps_the_contracts():
    run = _lint_imports(PYPROJECT, PACKAGE_DIR.parent)
    assert run.returncode == 0, run.stdout + run.stderr
    assert "2 kept, 0 broken" in run.stdout


@pytest.fixture(scope="module")
def graph() -> dict[str, set[str]]:
    return child_graph(PACKAGE_DIR)


def test_the_source_has_no_package_level_import_cycle(graph):
    assert {"hqcert.criteria", "hqcert.fidelity", "hqcert.mhqrm", "hqcert.levels"} <= set(graph)
    assert find_cycle(graph) is None


def test_the_source_follows_the_layer_order(graph):
    assert layer_violations(graph, _layer_contract(PYPROJECT)["layers"]) == []
    # the cycles that the leaf modules removed stay removed
    assert "hqcert.criteria" not in graph["hqcert.ftm"] | graph["hqcert.uncertainty"]
    assert "hqcert.uncertainty" not in graph["hqcert.mhqrm"]


@pytest.fixture
def broken_package(tmp_path: Path) -> Path:
    """``pkg.low`` imports ``pkg.high`` inside a function, ``pkg.high`` imports ``pkg.low``."""
    pkg = tmp_path / "pkg"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "high.py").write_text("from pkg import low\n")
    (pkg / "low.py").write_text(
        textwrap.dedent(
            """
            def later():
                from .high import low  # noqa
            """
        )
    )
    (tmp_path / "pyproject.toml").write_text(
        textwrap.dedent(
            """
            [tool.importlinter]
            root_package = "pkg"

            [[tool.importlinter.contracts]]
            name = "high over low"
            type = "layers"
            layers = ["pkg.high", "pkg.low"]
            """
        )
    )
    return tmp_path


def test_both_methods_see_an_upward_import_and_its_cycle(broken_package):
    graph = child_graph(broken_package / "pkg")
    assert graph == {"pkg.high": {"pkg.low"}, "pkg.low": {"pkg.high"}}
    assert find_cycle(graph) == ["pkg.high", "pkg.low", "pkg.high"]
    layers = _layer_contract(broken_package / "pyproject.toml")["layers"]
    assert layer_violations(graph, layers) == [("pkg.low", "pkg.high")]
    run = _lint_imports(broken_package / "pyproject.toml", broken_package)
    assert run.returncode == 1 and "high over low BROKEN" in run.stdout, run.stdout + run.stderr
