"""JUnit XML of an assessment for CI systems: one test case per check.

Layout (``junit.xml``)::

    <testsuites name="hqcert" tests= failures= errors="0" skipped=>
      <testsuite name="hqcert.checks" ...>   predicted-HQ checks
      <testsuite name="hqcert.fidelity" ...> CS-FSTD(H) fidelity test cards (when the plan has any)

A test case has ``classname`` ``<condition>.<axis>`` (``<condition>.fidelity`` for a test card)
and ``name`` the check id. A gated check that fails has a ``<failure>``: its ``message`` says the
Level obtained against the Level required, the values with their units, how far they are from
the boundary of the required Level and the design margin; ``type`` is ``level`` (a Level worse
than required) or ``not_computed`` (no Level could be decided: the gate counts it as failed, so
it is a failure here too, with the reason). A check that is not gated is ``<skipped>`` with its
verdict. The document is deterministic: no time attributes, and a ``timestamp`` only when
``SOURCE_DATE_EPOCH`` is set.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np

from hqcert.validation import source_date

_UNIT_SUFFIXES = (
    ("_rad_s", "rad/s"),
    ("_deg_s", "deg/s"),
    ("_per_s", "1/s"),
    ("_m_s", "m/s"),
    ("_deg", "deg"),
    ("_rad", "rad"),
    ("_pct", "%"),
    ("_s", "s"),
)


def unit_of(quantity: str) -> str:
    """The unit a quantity name carries (``tau_p_s`` → ``s``); ``""`` for a ratio."""
    for suffix, unit in _UNIT_SUFFIXES:
        if quantity.endswith(suffix):
            return unit
    return ""


def _num(value: float | None, unit: str = "") -> str:
    if value is None:
        return "undefined"
    text = f"{value:.4g}"
    return f"{text} {unit}".strip()


def _values_text(values: dict) -> str:
    return ", ".join(f"{q} = {_num(v, unit_of(q))}" for q, v in values.items())


def _boundary_label(required_level: int) -> str:
    return {1: "Level 1/2", 2: "Level 2/3"}.get(required_level, "Level 3")


def _chart_shortfall(chart: dict, point: list, required_level: int) -> str | None:
    """How far a chart point lies outside the region of the required Level, in chart units."""
    label = _boundary_label(required_level)
    vertices = chart["boundaries"].get(label)
    if vertices is None or point is None:
        return None
    x_name, y_name = chart["x"], chart["y"]
    x, y = point
    xs = np.array([v[0] for v in vertices], dtype=float)
    ys = np.array([v[1] for v in vertices], dtype=float)
    ux, uy = unit_of(x_name), unit_of(y_name)
    parts = []
    if chart.get("better") == "below":
        start = 1 if len(xs) > 1 and xs[0] == xs[1] else 0
        if x < xs[0]:
            parts.append(
                f"{x_name} = {_num(x, ux)} below the {label} boundary's minimum "
                f"{_num(xs[0], ux)} (short by {_num(xs[0] - x, ux)})"
            )
        limit = float(np.interp(x, xs[start:], ys[start:]))
        if y > limit:
            parts.append(
                f"{y_name} = {_num(y, uy)} above the {label} boundary {_num(limit, uy)} at "
                f"{x_name} = {_num(x, ux)} (over by {_num(y - limit, uy)})"
            )
    else:
        limit = float(np.interp(x, xs, ys))
        if y < limit:
            parts.append(
                f"{y_name} = {_num(y, uy)} below the {label} boundary {_num(limit, uy)} at "
                f"{x_name} = {_num(x, ux)} (short by {_num(limit - y, uy)})"
            )
    return "; ".join(parts) or None


def _limits_shortfall(limits: dict, values: dict, required_level: int) -> str | None:
    """How far threshold values lie outside the limits of the required Level (``check.limits``)."""
    parts = []
    for quantity, limit in limits.get(_boundary_label(required_level), {}).items():
        value, unit = values.get(quantity), unit_of(quantity)
        if value is None:
            continue
        low, high = limit.get("min"), limit.get("max")
        if low is not None and value < low:
            parts.append(
                f"{quantity} = {_num(value, unit)} below the Level {required_level} minimum "
                f"{_num(low, unit)} (short by {_num(low - value, unit)})"
            )
        if high is not None and value > high:
            parts.append(
                f"{quantity} = {_num(value, unit)} above the Level {required_level} maximum "
                f"{_num(high, unit)} (over by {_num(value - high, unit)})"
            )
    return "; ".join(parts) or None


def check_failure_message(check) -> tuple[str, str]:
    """``(type, message)`` of a failed predicted-HQ check (a :class:`CheckResult`)."""
    required = f"Level {check.required_level} required"
    if check.level is None:
        why = check.reason or "undefined"
        head = f"no Level ({why}); {required}"
        kind = "level" if why.startswith("worse than Level 3") else "not_computed"
    else:
        head = f"Level {check.level} obtained, {required}"
        kind = "level"
    parts = [head]
    if check.values:
        parts.append(_values_text(check.values))
    judged = check.values_full_scale or check.values  # what the Level is of
    if check.similarity and judged:
        parts.append(f"{check.similarity}: {_values_text(judged)}")
    shortfall = None
    if check.chart is not None and check.points and check.level is not None:
        worst = _worst_point(check)
        shortfall = _chart_shortfall(check.chart, worst, check.required_level)
    elif check.limits is not None and judged:
        shortfall = _limits_shortfall(check.limits, judged, check.required_level)
    if shortfall:
        parts.append(shortfall)
    if check.margin_pct is not None:
        parts.append(
            f"design margin {check.margin_pct:+.0f} % (0 on the Level 1/2 boundary, −100 on "
            "the Level 2/3 boundary)"
        )
    chance = _probability_text(getattr(check, "probability", None), check.required_level)
    if chance:
        parts.append(chance)
    parts.append(f"criterion {check.criterion_id} [{check.status}]")
    return kind, "; ".join(parts)


def _probability_text(probability: dict | None, required_level: int) -> str | None:
    """``P(Level ≤ k) = p (95 % interval a–b, n samples)`` of a check's Monte Carlo, if any."""
    try:
        at_least = probability["probabilities"]["at_least"][str(required_level)]
        p, (low, high), n = at_least["p"], at_least["ci95"], at_least["n"]
    except (KeyError, TypeError, ValueError):
        return None
    verdict = {True: "meets", False: "does not meet"}.get(probability.get("meets_confidence"))
    tail = f"; {verdict} the required confidence" if verdict else ""
    return (
        f"P(Level ≤ {required_level}) = {p:.4g} (95 % interval {low:.4g}–{high:.4g}, "
        f"{n} samples){tail}"
    )


def _worst_point(check) -> list | None:
    """The chart point of ``values`` (the point that decided the Level)."""
    chart = check.chart
    x, y = check.values.get(chart["x"]), check.values.get(chart["y"])
    if x is not None and y is not None:
        return [x, y]
    return check.points[0] if check.points else None


def fidelity_failure_message(result) -> str:
    """The failing quantities of a fidelity test card: excursion against band, and where."""
    parts = []
    for c in result.checks:
        if c.passed:
            continue
        at = "" if c.worst_time_s is None else f" at {c.worst_time_s:.3g} s"
        parts.append(
            f"{c.quantity} ({c.signal}): worst excursion {c.worst_excursion:+.4g} {c.unit}{at} "
            f"against the band ±{c.band:.4g} {c.unit} ({100 * c.worst_ratio:.0f} % of the band; "
            f"over by {abs(c.worst_excursion) - c.band:.4g} {c.unit}; tolerance {c.rule})"
        )
    return f"test {result.test_id} {result.test_name}: " + "; ".join(parts)


def _timestamp() -> str | None:
    moment = source_date()
    return None if moment is None else moment.strftime("%Y-%m-%dT%H:%M:%S")


def _suite(parent: ET.Element, name: str, cases: list[tuple[str, str, str | None, tuple]]):
    """A ``<testsuite>``: cases are (classname, name, outcome, detail)."""
    suite = ET.SubElement(parent, "testsuite", name=name)
    counts = {"failure": 0, "skipped": 0}
    for classname, case_name, outcome, detail in cases:
        case = ET.SubElement(suite, "testcase", classname=classname, name=case_name)
        if outcome == "failure":
            kind, message = detail
            failure = ET.SubElement(case, "failure", message=message, type=kind)
            failure.text = message
        elif outcome == "skipped":
            ET.SubElement(case, "skipped", message=detail[0])
        if outcome in counts:
            counts[outcome] += 1
    suite.set("tests", str(len(cases)))
    suite.set("failures", str(counts["failure"]))
    suite.set("errors", "0")
    suite.set("skipped", str(counts["skipped"]))
    stamp = _timestamp()
    if stamp:
        suite.set("timestamp", stamp)
    return suite, len(cases), counts


def junit_xml(results) -> str:
    """The JUnit XML document of an assessment.

    Parameters
    ----------
    results : AssessmentResults
        The assessment (its ``checks`` and ``fidelity`` test cards).

    Returns
    -------
    str
        UTF-8 XML text with a declaration, ending in a newline; the same results give the same
        text (``SOURCE_DATE_EPOCH`` sets the optional timestamp).
    """
    root = ET.Element("testsuites", name=f"hqcert {results.plan_name}")
    check_cases = []
    for c in results.checks:
        classname = f"{c.condition}.{c.axis}"
        if not c.gate:
            verdict = "passes" if c.passed else "fails"
            level = "undefined" if c.level is None else c.level
            check_cases.append(
                (classname, c.id, "skipped", (f"not gated ({verdict}: Level {level})",))
            )
        elif c.passed:
            check_cases.append((classname, c.id, None, ()))
        else:
            check_cases.append((classname, c.id, "failure", check_failure_message(c)))
    totals = [_suite(root, "hqcert.checks", check_cases)]
    if results.fidelity:
        fidelity_cases = []
        for f in results.fidelity:
            classname = f"{f.condition}.fidelity"
            if not f.gate:
                verdict = "passes" if f.passed else "fails"
                fidelity_cases.append((classname, f.id, "skipped", (f"not gated ({verdict})",)))
            elif f.passed:
                fidelity_cases.append((classname, f.id, None, ()))
            else:
                message = fidelity_failure_message(f)
                fidelity_cases.append((classname, f.id, "failure", ("tolerance", message)))
        totals.append(_suite(root, "hqcert.fidelity", fidelity_cases))
    for suite, _, _ in totals:
        properties = ET.Element("properties")
        for key, value in (
            ("plan", results.plan_name),
            ("model", results.model_name),
            ("strict", str(results.strict).lower()),
        ):
            ET.SubElement(properties, "property", name=key, value=value)
        suite.insert(0, properties)
    root.set("tests", str(sum(n for _, n, _ in totals)))
    root.set("failures", str(sum(c["failure"] for _, _, c in totals)))
    root.set("errors", "0")
    root.set("skipped", str(sum(c["skipped"] for _, _, c in totals)))
    ET.indent(root)
    body = ET.tostring(root, encoding="unicode")
    return f'<?xml version="1.0" encoding="UTF-8"?>\n{body}\n'
