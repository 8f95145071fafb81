"""The registry of check kinds: one kind per plan metric, and no other place reads the name.

The plan schema (the union of check classes) is the independent list of metrics; the source of
the pipeline, report and command line is searched for comparisons with a check's ``metric``.
"""

from __future__ import annotations

import ast
import re
import typing
from pathlib import Path

import pytest

import hqcert
from hqcert.assess import plan as plan_schema
from hqcert.assess.kinds import KINDS, kind_of
from hqcert.errors import InputError

PACKAGE_DIR = Path(hqcert.__file__).resolve().parent
DISPATCHING = ("assess", "report", "cli", "uncertainty")


def _plan_metrics() -> set[str]:
    union = typing.get_args(plan_schema.Check)[0]
    classes = [*typing.get_args(union), plan_schema.TransientCheck]
    return {typing.get_args(cls.model_fields["metric"].annotation)[0] for cls in classes}


def test_every_metric_of_the_plan_schema_has_one_kind():
    assert set(KINDS) == _plan_metrics()
    assert all(name == kind.name for name, kind in KINDS.items())


def test_an_unknown_metric_is_refused_by_name():
    class Check:
        id, metric = "x", "vibration"

    with pytest.raises(InputError, match="check x: unknown metric 'vibration'; known: bandwidth"):
        kind_of(Check())


def _metric_comparisons(tree: ast.AST) -> list[int]:
    """Lines comparing ``<something>.metric`` (not ``criterion.metric.name``) with a value."""
    lines = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Compare):
            for side in (node.left, *node.comparators):
                if isinstance(side, ast.Attribute) and side.attr == "metric":
                    lines.append(node.lineno)
    return lines


def metric_dispatch(package_dir: Path) -> list[str]:
    """Places outside the registry that compare a check's metric name (Python and templates)."""
    found = []
    for folder in DISPATCHING:
        for path in sorted((package_dir / folder).rglob("*.py")):
            if path.name == "kinds.py" and path.parent.name == "assess":
                continue
            tree = ast.parse(path.read_text(encoding="utf-8"))
            found += [f"{path.name}:{line}" for line in _metric_comparisons(tree)]
        for path in sorted((package_dir / folder).rglob("*.j2")):
            for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
                if re.search(r"\bmetric\s*(==|!=|\bin\b)", line):
                    found.append(f"{path.name}:{number}")
    return found


def test_nothing_but_the_registry_dispatches_on_the_metric_name():
    assert metric_dispatch(PACKAGE_DIR) == []


def test_the_dispatch_search_finds_a_comparison(tmp_path):
    (tmp_path / "assess").mkdir()
    (tmp_path / "report").mkdir()
    (tmp_path / "assess" / "run.py").write_text(
        "def f(check):\n    if check.metric == 'heave':\n        return 1\n"
    )
    (tmp_path / "report" / "x.html.j2").write_text("{% if c.metric == 'bandwidth' %}{% endif %}\n")
    assert metric_dispatch(tmp_path) == ["run.py:2", "x.html.j2:1"]


def test_kinds_declare_their_sampling_and_renderer():
    bandwidth = plan_schema.BandwidthCheck(
        id="b", condition="hover", criterion="c", metric="bandwidth", axis="pitch"
    )
    identified = bandwidth.model_copy(update={"source": "identified"})
    assert kind_of(bandwidth).sampled(bandwidth) == "linear"
    assert kind_of(identified).sampled(identified) is None
    assert kind_of(identified).requests(identified) == {"identified_bandwidth": "pitch"}
    assert {n for n, k in KINDS.items() if k.sampling == "linear"} == {
        "bandwidth",
        "damping",
        "heave",
    }
    assert {n for n, k in KINDS.items() if k.sampling == "flown"} == {"quickness"}
    template = (PACKAGE_DIR / "report" / "templates" / "kinds.html.j2").read_text()
    for kind in KINDS.values():
        if kind.renderer is not None:
            assert f"{{% macro {kind.renderer}(c)" in template
