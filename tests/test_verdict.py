"""The verdict block: built once from the results, the same in results.json, HTML and CLI."""

import dataclasses

from hqcert.assess.verdict import build_verdict
from hqcert.report.write import render_html
from report_results import hand_built_results


def _results():
    """Hand-built results with one more non-gated check below its Level and the fidelity card
    on synthetic reference data."""
    results = hand_built_results()
    roll = results.checks[1]  # Level 2 where Level 1 is required
    short = dataclasses.replace(roll, id="roll-bandwidth-hover@rotor-out", gate=False)
    card = dataclasses.replace(
        results.fidelity[0], origin="synthetic", origin_description="made by the model"
    )
    return dataclasses.replace(results, checks=(*results.checks, short), fidelity=(card,))


def test_verdict_names_gate_shortfalls_fidelity_and_reliance():
    verdict = build_verdict(_results())
    assert not verdict.passed and verdict.gated == 5  # four gated checks and the gated card
    assert verdict.gated_failures == (
        "roll-bandwidth-hover",
        "short-period-cruise",
        "heave-hover",
        "trim-hover",
    )
    assert [s.id for s in verdict.short_checks] == ["roll-bandwidth-hover@rotor-out"]
    assert "Level 2 where Level 1 is required" in verdict.short_checks[0].reason
    assert [s.id for s in verdict.failed_fidelity] == ["trim-hover"]
    assert verdict.synthetic_fidelity == ("trim-hover",)
    # checks: pitch, roll, roll@rotor-out illustrative; short period, heave, yaw provisional;
    # the card's tolerances are sourced but its data synthetic
    assert verdict.reliance == {"provisional": 3, "illustrative": 3, "synthetic": 1}
    assert verdict.n_results == 7
    assert verdict.mhqrm_counts is None
    text = "\n".join(verdict.lines)
    assert "1 non-gated check(s) fall short: roll-bandwidth-hover@rotor-out (Level 2" in text
    assert "compare with synthetic reference data, not flight test: trim-hover" in text
    assert "Of 7 results, 3 on provisional inputs, 3 on illustrative inputs, 1 on synthetic" in text


def test_the_same_verdict_in_results_json_and_first_in_the_html():
    results = _results()
    document = results.to_dict()
    assert document["verdict"]["lines"] == list(results.verdict.lines)
    assert document["verdict"]["headline"].startswith("FAIL — gated checks failing: roll-")
    html = render_html(results)
    block = html[html.index('<section id="verdict"') : html.index("</section>")]
    assert html.index('<section id="verdict"') < html.index('<h2 id="checks">')
    assert document["verdict"]["headline"] in block
    for line in document["verdict"]["lines"]:
        assert line.replace("'", "&#39;") in block


def test_a_passing_run_says_what_still_falls_short():
    results = hand_built_results(with_fidelity=False)
    fixed = tuple(dataclasses.replace(c, gate=c.passed) for c in results.checks)
    verdict = build_verdict(dataclasses.replace(results, checks=fixed))
    assert (
        verdict.passed and verdict.headline == "PASS — all 2 gated checks meet their required Level"
    )
    assert [s.id for s in verdict.short_checks] == [
        "roll-bandwidth-hover",
        "short-period-cruise",
        "heave-hover",
    ]
