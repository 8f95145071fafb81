"""The bundled example's check results against the numbers stored before the flight model's
loads were evaluated in one pass (``tests/data/bundled_check_numbers.json``, from the
surface-by-surface implementation of commit 220cbc6, same plan, samples and seed).

Every value, point, Level and pass/fail of every check must agree within a relative 1e-6
(the flown metrics see state differences of order 1e-12 from the changed order of
floating-point sums). Regenerate on purpose only, from a ``results.json``:
``python tests/test_bundled_numbers.py reports/polimi-evtol-hover/results.json``.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

REFERENCE = Path(__file__).parent / "data" / "bundled_check_numbers.json"
RTOL = 1e-6


def check_numbers(document: dict) -> dict[str, dict]:
    """Per check id: its values, points, Level, pass/fail and reason code."""
    return {
        c["id"]: {
            "values": c["values"],
            "points": c["points"],
            "level": c["level"],
            "passed": c["passed"],
            "reason": c["reason"],
        }
        for c in document["checks"]
    }


def _assert_close(got, expected, where: str) -> None:
    if isinstance(expected, dict):
        assert got is not None and set(got) == set(expected), where
        for key in expected:
            _assert_close(got[key], expected[key], f"{where}/{key}")
    elif isinstance(expected, list):
        assert got is not None and len(got) == len(expected), where
        for i, (g, e) in enumerate(zip(got, expected, strict=True)):
            _assert_close(g, e, f"{where}[{i}]")
    elif isinstance(expected, float) and not isinstance(got, bool):
        assert got == pytest.approx(expected, rel=RTOL, abs=1e-12), where
    else:
        assert got == expected, where


@pytest.mark.slow
def test_every_check_of_the_bundled_example_is_unchanged():
    from hqcert.assess.run import run_assessment
    from hqcert.resources import example_plan

    got = check_numbers(run_assessment(example_plan()).to_dict())
    expected = json.loads(REFERENCE.read_text())
    assert set(got) == set(expected)
    for check_id, numbers in expected.items():
        _assert_close(got[check_id], numbers, check_id)


def test_the_comparison_can_fail():
    numbers = {"a": {"values": {"x": 1.0}, "points": [[1.0, 2.0]], "level": 1}}
    _assert_close(numbers, numbers, "same")
    changed = {"a": {"values": {"x": 1.0 + 1e-5}, "points": [[1.0, 2.0]], "level": 1}}
    with pytest.raises(AssertionError):
        _assert_close(changed, numbers, "changed")


if __name__ == "__main__":
    document = json.loads(Path(sys.argv[1]).read_text())
    REFERENCE.write_text(json.dumps(check_numbers(document), indent=1, sort_keys=True) + "\n")
    print(f"wrote {REFERENCE}")
