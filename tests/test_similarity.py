"""Froude similarity: model-scale metrics judged at their full-scale equivalents.

Independent truth: the closed form of Froude scaling (times × √N, frequencies and rates ÷ √N,
speeds × √N, attitudes unchanged) and the same aircraft assessed without a similarity rule.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

from hqcert.assess.plan import Plan
from hqcert.assess.run import run_assessment
from hqcert.criteria.library import evaluate, load_criteria
from hqcert.criteria.similarity import AS_FULL_SIZE, SimilaritySpec, load_similarity
from hqcert.errors import InputError
from hqcert.resources import data_dir

MODEL = data_dir("models") / "polimi-evtol" / "aircraft.yaml"
BASIS = "ratio of wing spans (test)"


def froude(n: float):
    return load_similarity(SimilaritySpec(rule="froude", length_scale=n, basis=BASIS))


@pytest.mark.parametrize("n", [4.0, 9.0, 2.5])
def test_factors_are_the_closed_form(n):
    rule = froude(n)
    root = math.sqrt(n)
    expected = {
        "omega_bw_rad_s": 1 / root,
        "tau_p_s": root,
        "quickness_per_s": 1 / root,
        "achievable_rate_deg_s": 1 / root,
        "omega_n_rad_s": 1 / root,
        "t_double_s": root,
        "t_hdot_eq_s": root,
        "tau_hdot_eq_s": root,
        "hdot_m_s": root,  # a speed
        "omega_180_rad_s": 1 / root,
        "t_half_s": root,
        "drb_rad_s": 1 / root,  # disturbance-rejection bandwidth
        "zeta": 1.0,
        "attitude_change_min_deg": 1.0,
        "off_axis_attitude_ratio": 1.0,
    }
    for quantity, factor in expected.items():
        assert rule.factor(quantity) == pytest.approx(factor, rel=1e-15), quantity


def test_length_scale_four_is_exact():
    rule = froude(4.0)
    values = {"omega_bw_rad_s": 6.2886, "tau_p_s": 0.0739, "zeta": 0.31, "t_hdot_eq_s": None}
    full = rule.full_scale(values)
    assert full == {
        "omega_bw_rad_s": 6.2886 / 2,
        "tau_p_s": 0.0739 * 2,
        "zeta": 0.31,
        "t_hdot_eq_s": None,
    }
    batch = rule.full_scale({"quickness_per_s": np.array([2.0, np.nan, np.inf])})
    np.testing.assert_array_equal(batch["quickness_per_s"], [1.0, np.nan, np.inf])


def test_without_a_rule_nothing_scales():
    assert load_similarity(None) is AS_FULL_SIZE
    values = {"omega_bw_rad_s": 6.0, "unknown_quantity": 1.0}
    assert AS_FULL_SIZE.full_scale(values) == values
    assert AS_FULL_SIZE.note(values) is None
    assert "as if full size" in AS_FULL_SIZE.statement


def test_every_bundled_criterion_input_has_dimensions():
    rule = froude(4.0)
    for criterion in load_criteria().criteria:
        for quantity in criterion.inputs:
            rule.factor(quantity)  # raises for a quantity without dimensions


def test_a_quantity_without_dimensions_is_refused():
    with pytest.raises(InputError) as info:
        froude(4.0).full_scale({"made_up_s": 1.0})
    assert "made_up_s" in info.value.message and info.value.file.endswith("similarity.yaml")


def test_statement_and_note_state_the_rule_and_n():
    rule = froude(4.0)
    assert "Froude similarity" in rule.statement and "N = 4" in rule.statement
    assert BASIS in rule.statement
    assert rule.note(["omega_bw_rad_s", "tau_p_s"]) == (
        "judged at full scale, Froude similarity with N = 4: omega_bw_rad_s ÷ 2, tau_p_s × 2"
    )
    assert rule.note(["zeta", "off_axis_attitude_ratio"]) is None  # nothing to scale
    text = " ".join(rule.to_dict()["unscaled"])
    for unscaled in ("Reynolds number", "Motor and sensor dynamics", "delays", "pilot"):
        assert unscaled in text


@pytest.mark.parametrize(
    ("section", "message"),
    [
        ({"rule": "froude", "length_scale": 0.0, "basis": BASIS}, "greater than 0"),
        ({"rule": "froude", "length_scale": 4.0}, "basis"),
        ({"rule": "froude", "length_scale": 4.0, "basis": "  "}, "basis"),
        ({"rule": "reynolds", "length_scale": 4.0, "basis": BASIS}, "froude"),
    ],
)
def test_bad_similarity_section_is_refused(section, message):
    plan = {
        "name": "x",
        "model": "m.yaml",
        "conditions": [{"name": "hover"}],
        "checks": [
            {"id": "c", "metric": "heave", "condition": "hover", "criterion": "ads33e.heave.hover"}
        ],
        "similarity": section,
    }
    with pytest.raises(ValueError, match=message):
        Plan.model_validate(plan)


def _plan(tmp_path, name, checks, similarity=None):
    plan = {
        "schema_version": 1,
        "name": name,
        "model": str(MODEL),
        "conditions": [{"name": "hover", "speed_m_s": 0.0}],
        "checks": checks,
        "settings": {"n_grid": 500},
    }
    if similarity is not None:
        plan["similarity"] = similarity
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(plan, sort_keys=False), encoding="utf-8")
    return path


HEAVE = "ads33e.heave.hover"
FROUDE_4 = {"rule": "froude", "length_scale": 4, "basis": BASIS}
BANDWIDTH = {
    "id": "pitch-bandwidth-hover",
    "metric": "bandwidth",
    "condition": "hover",
    "axis": "pitch",
    "criterion": "ads33e.bandwidth.pitch.hover.other_mte",
}


def _assess_both(tmp_path, checks):
    model = run_assessment(_plan(tmp_path, "as-full-size", checks)).to_dict()
    full = run_assessment(_plan(tmp_path, "froude", checks, FROUDE_4)).to_dict()
    return model, full


def _judged_at(check: dict) -> int | None:
    criterion = load_criteria().get(check["criterion"])
    return evaluate(criterion, check["values_full_scale"]).level


def test_bandwidth_at_full_scale_is_exact(tmp_path):
    plain, scaled = _assess_both(tmp_path, [BANDWIDTH])
    before, after = plain["checks"][0], scaled["checks"][0]
    assert after["values"] == before["values"]  # as computed, model scale
    omega, tau = before["values"]["omega_bw_rad_s"], before["values"]["tau_p_s"]
    assert after["values_full_scale"] == {"omega_bw_rad_s": omega / 2, "tau_p_s": 2 * tau}
    assert after["level"] == _judged_at(after)
    assert after["points"] == [[omega / 2, 2 * tau]]  # the chart shows the full-scale point
    assert "N = 4" in after["similarity"]
    assert scaled["similarity"]["rule"] == "froude"
    assert scaled["similarity"]["length_scale"] == 4
    assert before["values_full_scale"] is None and before["similarity"] is None
    assert plain["similarity"]["rule"] is None
    assert "as if full size" in plain["similarity"]["statement"]


@pytest.mark.slow
def test_quickness_and_heave_at_full_scale_are_exact(tmp_path):
    checks = [
        {
            "id": "pitch-quickness-hover",
            "metric": "quickness",
            "condition": "hover",
            "axis": "pitch",
            "criterion": "ads33e.quickness.pitch.hover",
            "changes_deg": [10, 20],
        },
        {"id": "heave-hover", "metric": "heave", "condition": "hover", "criterion": HEAVE},
    ]
    plain, scaled = _assess_both(tmp_path, checks)
    quick_before, heave_before = plain["checks"]
    quick, heave = scaled["checks"]
    assert heave["values"] == heave_before["values"]
    t, tau = heave_before["values"]["t_hdot_eq_s"], heave_before["values"]["tau_hdot_eq_s"]
    assert heave["values_full_scale"] == {"t_hdot_eq_s": 2 * t, "tau_hdot_eq_s": 2 * tau}
    assert heave["level"] == _judged_at(heave)
    # the worst point at full scale decides; every point's quickness halves, attitudes unchanged
    assert [[x, 2 * q] for x, q in quick["points"]] == quick_before["points"]
    full = quick["values_full_scale"]
    assert full["quickness_per_s"] == quick["values"]["quickness_per_s"] / 2
    assert full["attitude_change_min_deg"] == quick["values"]["attitude_change_min_deg"]
    criterion = load_criteria().get("ads33e.quickness.pitch.hover")
    worst = max(
        evaluate(criterion, {"attitude_change_min_deg": x, "quickness_per_s": q}).level
        for x, q in quick["points"]
    )
    assert quick["level"] == worst == _judged_at(quick)


PLANS = data_dir("models") / "polimi-evtol" / "plans"


def test_full_scale_example_is_the_hover_plan_under_a_stated_scale():
    hover = yaml.safe_load((PLANS / "hover.yaml").read_text(encoding="utf-8"))
    full = yaml.safe_load((PLANS / "full-scale.yaml").read_text(encoding="utf-8"))
    assert full["model"] == hover["model"] and full["conditions"] == hover["conditions"]
    calm_air = {c["id"]: c for c in hover["checks"] if c["metric"] != "turbulence"}
    for check in full["checks"]:
        assert calm_air[check["id"]] == check, check["id"]
    assert full["similarity"]["rule"] == "froude" and full["similarity"]["length_scale"] == 4
    assert "wing span" in full["similarity"]["basis"]
    assert "similarity" not in hover


@pytest.mark.slow
def test_full_scale_example_judges_every_check_at_full_scale():
    results = run_assessment(PLANS / "full-scale.yaml")
    rule = froude(4.0)
    library = load_criteria()
    for check in results.checks:
        expected = {q: None if v is None else v * rule.factor(q) for q, v in check.values.items()}
        assert check.values_full_scale == expected, check.id
        row = "moderate" if check.metric == "control_power" else None
        criterion = library.get(check.criterion_id)
        assert check.level == evaluate(criterion, check.values_full_scale, row=row).level
    assert results.gated_failures == ["roll-control-power-hover"]


def test_oscillation_region_reads_the_axis_mode_at_full_scale(tmp_path):
    check = {
        "id": "pitch-oscillation-hover",
        "metric": "damping",
        "condition": "hover",
        "axis": "pitch",
        "criterion": "ads33e.oscillation.pitch.hover",
        "gate": False,
    }
    plain, scaled = _assess_both(tmp_path, [check])
    before, after = plain["checks"][0], scaled["checks"][0]
    mode = before["metric_detail"]["mode"]
    assert before["values"] == {"sigma_rad_s": mode["real"], "omega_d_rad_s": abs(mode["imag"])}
    assert after["values_full_scale"] == {
        "sigma_rad_s": mode["real"] / 2,
        "omega_d_rad_s": abs(mode["imag"]) / 2,
    }
    assert after["level"] == _judged_at(after)
    assert before["level"] == _judged_at({**before, "values_full_scale": before["values"]})


def test_junit_message_of_a_scaled_check_judges_the_full_scale_values():
    """T_hdot_eq = 3 s at model scale is 6 s at full scale (N = 4): beyond the Level 1 limit of
    5 s, though the model-scale value alone would pass."""
    import dataclasses

    from hqcert.report.junit import check_failure_message
    from report_results import _check

    rule = froude(4.0)
    values = {"t_hdot_eq_s": 3.0, "tau_hdot_eq_s": 0.12}
    full = rule.full_scale(values)
    check = _check("heave-hover", HEAVE, full, metric="heave", axis="heave")
    check = dataclasses.replace(
        check, values=values, values_full_scale=full, similarity=rule.note(values)
    )
    assert check.level == 2
    _, message = check_failure_message(check)
    assert "Froude similarity with N = 4: t_hdot_eq_s × 2, tau_hdot_eq_s × 2" in message
    assert "t_hdot_eq_s = 6 s" in message and "t_hdot_eq_s = 3 s" in message
