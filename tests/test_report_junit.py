"""junit.xml: one test case per check, failure messages with the numbers, deterministic."""

from __future__ import annotations

import dataclasses
import xml.etree.ElementTree as ET

from hqcert.report.junit import junit_xml, unit_of
from report_results import EVIL, hand_built_results


def _parse(text: str) -> ET.Element:
    assert text.startswith('<?xml version="1.0" encoding="UTF-8"?>\n') and text.endswith("\n")
    return ET.fromstring(text.encode("utf-8"))


def _cases(root: ET.Element) -> dict[str, ET.Element]:
    return {case.get("name"): case for case in root.iter("testcase")}


def test_counts_and_outcomes():
    root = _parse(junit_xml(hand_built_results()))
    assert (root.get("tests"), root.get("failures"), root.get("errors"), root.get("skipped")) == (
        "6",
        "4",
        "0",
        "1",
    )
    checks, fidelity = root.findall("testsuite")
    assert checks.get("name") == "hqcert.checks" and checks.get("tests") == "5"
    assert checks.get("failures") == "3" and checks.get("skipped") == "1"
    assert fidelity.get("name") == "hqcert.fidelity" and fidelity.get("failures") == "1"
    cases = _cases(root)
    assert cases["pitch-bandwidth-hover"].get("classname") == "hover.pitch"
    assert list(cases["pitch-bandwidth-hover"]) == []  # passed
    assert cases["yaw-bandwidth-hover"].find("skipped").get("message") == (
        "not gated (passes: Level 1)"
    )
    assert cases["trim-hover"].get("classname") == "hover.fidelity"


def test_failure_messages_say_what_and_by_how_much():
    cases = _cases(_parse(junit_xml(hand_built_results())))
    roll = cases["roll-bandwidth-hover"].find("failure")
    assert roll.get("type") == "level"
    message = roll.get("message")
    assert message.startswith("Level 2 obtained, Level 1 required")
    # roll placeholder Level 1/2 boundary: omega_BW ≥ 2.0 rad/s and tau_p ≤ 0.20 s
    assert "omega_bw_rad_s = 1.2 rad/s" in message and "tau_p_s = 0.25 s" in message
    assert "minimum 2 rad/s (short by 0.8 rad/s)" in message
    assert "boundary 0.2 s at omega_bw_rad_s = 1.2 rad/s (over by 0.05 s)" in message
    assert "design margin -85 %" in message and "[illustrative]" in message
    assert roll.text == message

    damping = cases["short-period-cruise"].find("failure").get("message")
    # MIL-F-8785C Cat A/C short period Level 1: 0.35 ≤ ζ ≤ 1.30
    assert "zeta = 0.3 below the Level 1 minimum 0.35 (short by 0.05)" in damping
    assert "design margin -50 %" in damping

    heave = cases["heave-hover"].find("failure")
    assert heave.get("type") == "not_computed"
    assert heave.get("message").startswith(
        "no Level (input undefined: t_hdot_eq_s, tau_hdot_eq_s (no collective step flown)); "
        "Level 1 required"
    )

    trim = cases["trim-hover"].find("failure").get("message")
    assert "worst excursion -7.5 % against the band ±5 % (150 % of the band; over by 2.5 %" in trim


def test_text_is_escaped_and_output_is_deterministic(monkeypatch):
    monkeypatch.delenv("SOURCE_DATE_EPOCH", raising=False)
    results = hand_built_results(condition=EVIL)
    text = junit_xml(results)
    assert "<script>" not in text and "&lt;script&gt;" in text
    assert "timestamp" not in text and " time=" not in text
    assert text == junit_xml(results)
    root = _parse(text)
    assert _cases(root)["roll-bandwidth-hover"].get("classname") == f"{EVIL}.roll"
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1700000000")
    stamped = _parse(junit_xml(results))
    assert {s.get("timestamp") for s in stamped.findall("testsuite")} == {"2023-11-14T22:13:20"}


def test_units_from_quantity_names():
    assert [unit_of(q) for q in ("omega_bw_rad_s", "tau_p_s", "quickness_per_s", "zeta")] == [
        "rad/s",
        "s",
        "1/s",
        "",
    ]
    assert unit_of("attitude_change_min_deg") == "deg" and unit_of("rate_deg_s") == "deg/s"


def test_failure_message_carries_the_monte_carlo_probability():
    results = hand_built_results(with_fidelity=False)
    roll = results.checks[1]
    probability = {
        "source": "monte_carlo",
        "probabilities": {
            "at_least": {"1": {"p": 0.875, "ci95": [0.529, 0.978], "count": 7, "n": 8}}
        },
        "meets_confidence": False,
    }
    checks = (results.checks[0], dataclasses.replace(roll, probability=probability))
    root = _parse(junit_xml(dataclasses.replace(results, checks=checks)))
    message = _cases(root)["roll-bandwidth-hover"].find("failure").get("message")
    assert (
        "P(Level ≤ 1) = 0.875 (95 % interval 0.529–0.978, 8 samples); does not meet the required "
        "confidence" in message
    )


def test_limits_come_from_the_results_not_from_the_bundled_criteria_files():
    results = hand_built_results()
    checks = tuple(
        dataclasses.replace(
            c,
            criterion_id="own-criteria.short_period",
            limits={"Level 1/2": {"zeta": {"min": 0.5, "max": 2.0}}},
        )
        if c.id == "short-period-cruise"
        else c
        for c in results.checks
    )
    own = dataclasses.replace(results, checks=checks)
    damping = _cases(_parse(junit_xml(own)))["short-period-cruise"].find("failure").get("message")
    # the bundled MIL-F-8785C minimum is 0.35; this criterion (not in any bundled file) says 0.5
    assert "zeta = 0.3 below the Level 1 minimum 0.5 (short by 0.2)" in damping
    assert "criterion own-criteria.short_period" in damping
