"""Property-based bad input: mutated bundled files and options always end in one clean line.

Each example mutates a bundled file (types, ranges, missing and extra keys, NaN/inf, duplicate
keys, nesting, encodings, truncation) or a command-line option, runs the command in-process
and requires: exit code 2 (or 0 when the mutation happens to leave a valid input), one line
on stderr, never a traceback and never the internal-error code 3. Examples are bounded so the
whole layer stays within the fast tier.
"""

from __future__ import annotations

import contextlib
import io
import math
import shutil
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hqcert.cli.main import main

ROOT = Path(__file__).resolve().parent.parent
MODEL = ROOT / "models" / "polimi-evtol"
FAST_PLAN = ROOT / "tests" / "data" / "plan-fast.yaml"
LINEAR = {
    "name": "pitch-sketch",
    "states": [{"name": "q", "unit": "rad/s"}, {"name": "theta", "unit": "rad"}],
    "inputs": [{"name": "d_lon", "unit": "%", "delay_s": 0.05}],
    "outputs": [{"name": "theta", "unit": "rad"}],
    "A": [[-2.0, -1.0], [1.0, 0.0]],
    "B": [[0.5], [0.0]],
    "C": [[0.0, 1.0]],
    "D": [[0.0]],
}

FAST = settings(
    max_examples=20,
    deadline=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)


def _run(argv: list[str]) -> tuple[int, str]:
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        code = main(argv)
    return code, err.getvalue()


def _assert_clean(code: int, err: str, allowed=(2,)) -> None:
    assert "Traceback" not in err, err
    assert code != 3, err  # never an internal error
    assert code in allowed, (code, err)
    if code == 2:
        assert err.count("\n") == 1 and err.startswith("hqcert"), err
        assert len(err) < 600, err  # names the token, never echoes the file


# ----------------------------------------------------------------------------- mutations
def _paths(node, prefix=()):
    """Every path of a parsed YAML tree (mappings, lists and leaves)."""
    yield prefix
    if isinstance(node, dict):
        for key, value in node.items():
            yield from _paths(value, (*prefix, key))
    elif isinstance(node, list):
        for i, value in enumerate(node):
            yield from _paths(value, (*prefix, i))


def _get(node, path):
    for part in path:
        node = node[part]
    return node


def _set(node, path, value):
    for part in path[:-1]:
        node = node[part]
    node[path[-1]] = value


def _numeric_leaves(data):
    return [
        p
        for p in _paths(data)
        if p and isinstance(_get(data, p), int | float) and not isinstance(_get(data, p), bool)
    ]


REFUSED_VALUES = st.sampled_from(
    [math.nan, math.inf, -math.inf, {"nested": 1}, [{"a": 1}], "not-a-number", None]
)


@st.composite
def refused_documents(draw, data: dict) -> bytes:
    """The document with one change that no schema accepts."""
    kind = draw(st.sampled_from(["value", "extra_key", "duplicate", "deep", "bytes", "top_type"]))
    text = yaml.safe_dump(data, sort_keys=False)
    if kind == "value":
        leaves = _numeric_leaves(data)
        path = draw(st.sampled_from(leaves))
        changed = yaml.safe_load(text)
        _set(changed, path, draw(REFUSED_VALUES))
        return yaml.safe_dump(changed, sort_keys=False).encode()
    if kind == "extra_key":
        name = draw(st.text("abcdefghijklmnopqrstuvwxyz_", min_size=12, max_size=20))
        return (text + f"zz_{name}: 1\n").encode()
    if kind == "duplicate":
        first = next(iter(data))
        return (text + yaml.safe_dump({first: data[first]}, sort_keys=False)).encode()
    if kind == "deep":
        depth = draw(st.integers(65, 3000))
        return (text + "zz_deep: " + "[" * depth + "]" * depth + "\n").encode()
    if kind == "bytes":
        bad = draw(st.sampled_from([b"\xff\xfe", b"\xe9", b"\x00", b"\x1b[2J"]))
        at = draw(st.integers(0, len(text)))
        return text[:at].encode() + bad + text[at:].encode()
    return draw(st.sampled_from([b"- a\n- b\n", b"just text\n", b"42\n", b"", b"~\n"]))


@st.composite
def any_documents(draw, data: dict) -> bytes:
    """The document with one change that may or may not leave it valid."""
    kind = draw(st.sampled_from(["delete", "scalar", "truncate"]))
    changed = yaml.safe_load(yaml.safe_dump(data))
    paths = [p for p in _paths(changed) if p]
    path = draw(st.sampled_from(paths))
    if kind == "delete":
        parent = _get(changed, path[:-1])
        del parent[path[-1]]
    elif kind == "scalar":
        value = draw(
            st.one_of(
                st.integers(-(10**30), 10**30),
                st.floats(allow_nan=True, allow_infinity=True),
                st.text(max_size=30),
                st.booleans(),
                st.none(),
            )
        )
        _set(changed, path, value)
    else:
        text = yaml.safe_dump(changed, sort_keys=False).encode()
        return text[: draw(st.integers(0, len(text)))]
    return yaml.safe_dump(changed, sort_keys=False, allow_unicode=True).encode()


# ----------------------------------------------------------------------------- files
@pytest.fixture(scope="module")
def model_folder(tmp_path_factory):
    folder = tmp_path_factory.mktemp("model") / "polimi-evtol"
    shutil.copytree(MODEL, folder)
    return folder


AIRCRAFT = yaml.safe_load((MODEL / "aircraft.yaml").read_text())


@FAST
@given(document=refused_documents(AIRCRAFT))
def test_mutated_aircraft_file_is_refused_in_one_line(model_folder, document):
    (model_folder / "aircraft.yaml").write_bytes(document)
    _assert_clean(*_run(["trim", str(model_folder)]))


@FAST
@given(document=refused_documents(LINEAR))
def test_mutated_linear_model_is_refused_in_one_line(tmp_path_factory, document):
    path = tmp_path_factory.mktemp("lin") / "model.yaml"
    path.write_bytes(document)
    _assert_clean(*_run(["modes", str(path)]))


@settings(FAST, max_examples=40)
@given(document=any_documents(LINEAR))
def test_any_change_to_a_linear_model_ends_cleanly(tmp_path_factory, document):
    path = tmp_path_factory.mktemp("lin") / "model.yaml"
    path.write_bytes(document)
    _assert_clean(*_run(["modes", str(path)]), allowed=(0, 2))


PLAN = yaml.safe_load(FAST_PLAN.read_text()) | {"model": str(MODEL / "aircraft.yaml")}


@FAST
@given(document=refused_documents(PLAN))
def test_mutated_plan_is_refused_before_any_analysis(tmp_path_factory, document):
    folder = tmp_path_factory.mktemp("plan")
    (folder / "plan.yaml").write_bytes(document)
    _assert_clean(*_run(["assess", str(folder / "plan.yaml"), "-o", str(folder / "out")]))
    assert not (folder / "out").exists()  # nothing written


# ----------------------------------------------------------------------------- options
NUMBER_TEXT = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(-(10**6), 10**6).map(str),
    st.text("0123456789.-+eEnaif", min_size=1, max_size=8),
)

NUMERIC_OPTIONS = [
    ["derivatives", "static", "{missing}", "--confidence"],
    ["derivatives", "dynamic", "{missing}", "--significance"],
    ["derivatives", "dynamic", "{missing}", "--skip-cycles"],
    ["derivatives", "interference", "{missing}", "--tolerance-pct"],
    ["derivatives", "interference", "{missing}", "--thrust-per-pct-n"],
    ["trim", "{missing}", "--altitude-m"],
    ["trim", "{missing}", "--flight-path-deg"],
    ["modes", "{missing}", "--pade-order"],
    ["assess", "{missing}", "--samples"],
    ["bandwidth", "{missing}", "--delay"],
]


@settings(FAST, max_examples=60)
@given(option=st.sampled_from(NUMERIC_OPTIONS), value=NUMBER_TEXT)
def test_any_option_value_ends_in_one_line(tmp_path_factory, option, value):
    missing = str(tmp_path_factory.getbasetemp() / "no-such-file.yaml")
    argv = [missing if a == "{missing}" else a for a in option]
    code, err = _run(
        [*argv, value] if not value.startswith("-") else [*argv[:-1], f"{argv[-1]}={value}"]
    )
    _assert_clean(code, err)  # refused at parse time, or the missing file is named
