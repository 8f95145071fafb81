"""An assessment with uncertainty, turbulence, a failure case and the MHQRM matrix."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from hqcert.cli.main import main

pytestmark = pytest.mark.slow  # one CLI run of the plan (about 20 s) feeds every test

PLAN = Path(__file__).parent / "data" / "plan-matrix.yaml"


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("matrix") / "report"
    code = main(["assess", str(PLAN), "-o", str(out), "--quiet"])
    return code, json.loads((out / "results.json").read_text()), out


def test_the_plan_passes_its_gated_checks_and_carries_every_dimension(run):
    code, results, out = run
    assert code == 0
    ids = [c["id"] for c in results["checks"]]
    assert ids == [
        "pitch-bandwidth-hover",
        "heave-hover",
        "turbulence-attitude-moderate",
        "pitch-bandwidth-hover@rotor-out.r4r",
        "transient@rotor-out.r4r",
    ]
    by_id = {c["id"]: c for c in results["checks"]}
    assert by_id["pitch-bandwidth-hover@rotor-out.r4r"]["failure"] == "rotor-out.r4r"
    assert by_id["pitch-bandwidth-hover"]["probability"]["probabilities"]["level"]["1"]["n"] == 64
    # the computation delay lengthens the phase delay; the pitch inertia slows the loop
    drivers = dict(by_id["pitch-bandwidth-hover"]["probability"]["drivers_spearman"])
    assert drivers["control_laws.computation_delay_s"] > 0.9
    for name in ("mc-samples-seed11.csv", "mc-levels-seed11.csv", "report.pdf", "junit.xml"):
        assert (out / name).is_file()


def test_a_departure_is_worse_than_level_3_and_fails_its_cell(run):
    _, results, _ = run
    transient = next(c for c in results["checks"] if c["id"] == "transient@rotor-out.r4r")
    assert transient["values"]["peak_attitude_change_deg"] == "inf"
    assert transient["level"] is None and "departs" in transient["reason"]
    cells = {
        (c["failure"], c["disturbance"], c["envelope"]): c
        for phase in results["mhqrm"]["phases"]
        for c in phase["cells"]
    }
    remote = cells[("probable_remote", "light", "NFE")]
    assert remote["status"] == "not_compliant" and remote["predicted_rating"] == "unacceptable"
    nominal = cells[("nominal", "light", "NFE")]
    assert nominal["status"] == "rests_on_provisional" and nominal["predicted_rating"] == "SAT"
    assert any("calm-air checks stand for" in r for r in nominal["rests_on"])
    assert nominal["n_samples"] == 64
    moderate = cells[("nominal", "moderate", "NFE")]
    assert [c["check_id"] for c in moderate["criteria"]] == ["turbulence-attitude-moderate"]
    # cells without evidence say so instead of inheriting the nominal rating
    severe = cells[("nominal", "severe", "NFE")]
    assert severe["status"] == "not_assessed" and severe["criteria"] == []


def test_strict_runs_refuse_the_illustrative_evidence(tmp_path, capsys):
    plan = tmp_path / "strict.yaml"
    text = PLAN.read_text().replace("name: matrix-hover", "name: matrix-hover\nstrict: true")
    plan.write_text(text.replace("../../models", str(PLAN.parent.parent.parent / "models")))
    assert main(["assess", str(plan), "-o", str(tmp_path / "r")]) == 2
    assert "strict" in capsys.readouterr().err


def test_monte_carlo_options_need_an_uncertainty_specification(tmp_path, capsys):
    fast = PLAN.parent / "plan-fast.yaml"
    assert main(["assess", str(fast), "-o", str(tmp_path / "r"), "--samples", "10"]) == 2
    assert "uncertainty specification" in capsys.readouterr().err
    assert main(["assess", str(PLAN), "-o", str(tmp_path / "r"), "--samples", "0"]) == 2
