"""Undefined is never a Level: unstable sampled aircraft meet no Level and stay in P(Level)."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pandas as pd
import pytest

from delayed_loop import delayed_loop
from hqcert.assess.uncertainty import _check_probability, _judges, judge_batch, merge_judged
from hqcert.criteria.library import load_criteria
from hqcert.criteria.similarity import AS_FULL_SIZE
from hqcert.levels import LEVEL_UNDEFINED
from hqcert.metrics.stability import UNSTABLE_REAL_PART_1_S, unstable
from hqcert.statistics import level_probabilities
from hqcert.uncertainty.spec import UncertaintySpec

CRITERION = "ads33e.bandwidth.pitch.hover.other_mte"


def test_the_stability_rule_flags_growing_modes_and_not_neutral_ones():
    poles = np.array(
        [
            [-1.0 + 2.0j, 0.0, 1e-12],  # neutral heading and a numerical zero: stable
            [-1.0, 2.0 * UNSTABLE_REAL_PART_1_S, -3.0],  # a slow divergence
            [-5.0, 0.92 + 4.0j, 0.92 - 4.0j],
        ]
    )
    assert unstable(poles).tolist() == [False, True, True]


def test_unstable_samples_stay_in_the_denominator_and_meet_no_level():
    codes = np.array([1, 1, 2, LEVEL_UNDEFINED, LEVEL_UNDEFINED, 3])
    diverging = np.array([False, False, False, True, False, False])
    stats = level_probabilities(codes, 0.5, diverging)
    assert stats.level["1"].count == 2 and stats.level["1"].n == 6
    assert stats.level["unstable"].count == 1 and stats.level["undefined"].count == 1
    assert sum(p.count for p in stats.level.values()) == 6  # a partition of the samples
    assert stats.at_least["3"].count == 4  # neither the unstable nor the undefined sample
    with pytest.raises(ValueError, match="unstable sample has a Level"):
        level_probabilities(np.array([1, 1]), 0.5, np.array([True, False]))


def _bandwidth_frame(n: int, n_unstable: int) -> pd.DataFrame:
    """Every sample a Level 1 point (ω_BW 4 rad/s, τp 0.05 s); the first ``n_unstable`` diverge."""
    return pd.DataFrame(
        {
            "pitch.omega_bw_rad_s": np.full(n, 4.0),
            "pitch.tau_p_s": np.full(n, 0.05),
            "unstable": np.arange(n) < n_unstable,
        }
    )


@pytest.mark.parametrize(("n_unstable", "meets"), [(0, True), (2, True), (3, False)])
def test_a_gated_check_fails_when_unstable_samples_push_p_below_the_confidence(n_unstable, meets):
    n = 20  # confidence 0.9: 18 of 20 stable Level 1 samples meet it, 17 do not
    check = SimpleNamespace(
        id="pitch-bandwidth",
        metric="bandwidth",
        source="analytic",
        axis="pitch",
        criterion=CRITERION,
        required_level=1,
    )
    design = SimpleNamespace(ids=("delay",), values=np.linspace(0.0, 1.0, n)[:, None])
    spec = UncertaintySpec.model_validate(
        {
            "seed": 1,
            "samples": n,
            "confidence": 0.9,
            "parameters": [
                {"path": "control_laws.computation_delay_s", "distribution": "uniform"}
                | {"low": 0.01, "high": 0.02}
            ],
        }
    )
    judges = _judges([check], load_criteria(), {}, AS_FULL_SIZE)
    judged = merge_judged([judge_batch(judges, _bandwidth_frame(n, n_unstable))])
    result = _check_probability(check, judged, {}, design, design.values, spec)
    assert result.meets_confidence is meets
    assert (result.levels[:n_unstable] == LEVEL_UNDEFINED).all()
    assert (result.levels[n_unstable:] == 1).all()
    assert np.isnan(result.values["omega_bw_rad_s"][:n_unstable]).all()
    level = result.probabilities["level"]
    assert level["unstable"]["count"] == n_unstable and level["1"]["count"] == n - n_unstable


PLAN = """\
schema_version: 1
name: computation-delay
model: {model}
conditions:
  - {{name: hover, speed_m_s: 0.0, phase: hover, envelope: NFE}}
checks:
  - {{id: pitch-bandwidth-hover, metric: bandwidth, condition: hover, axis: pitch,
     criterion: {criterion}}}
uncertainty:
  seed: 1
  samples: 64
  sampler: sobol
  confidence: 0.8
  nonlinear_samples: 0
  parameters:
    - {{path: control_laws.computation_delay_s, distribution: uniform, low: 0.01, high: 0.16}}
"""


@pytest.mark.slow
def test_sampled_computation_delay_gives_unstable_aircraft_no_level(tmp_path):
    """Reference vehicle at hover, computation delay U(0.01, 0.16) s, 64 Sobol samples: about a
    third of the sampled aircraft diverge; none of them is scored, and the gated check that
    passed on their meaningless bandwidths now fails."""
    from hqcert.assess.run import run_assessment, unstable_reason
    from hqcert.dynamics.linearize import linearize_closed_loop
    from hqcert.dynamics.trim import TrimCondition, trim
    from hqcert.metrics.modes import modes
    from hqcert.model.load import load_model
    from hqcert.resources import data_dir
    from hqcert.uncertainty.parameters import perturbed

    model = data_dir("models") / "polimi-evtol" / "aircraft.yaml"
    plan = tmp_path / "plan.yaml"
    plan.write_text(PLAN.format(model=model, criterion=CRITERION))
    results = run_assessment(plan)
    check = results.checks[0]
    frame = results.uncertainty.metrics["hover"]
    diverging = frame["unstable"].to_numpy()
    sampled = check.samples["levels"]
    level = check.probability["probabilities"]["level"]
    assert 10 <= diverging.sum() <= 40
    assert (sampled[diverging] == LEVEL_UNDEFINED).all()
    assert level["unstable"]["count"] == diverging.sum()
    assert level["1"]["p"] == pytest.approx(np.mean((sampled == 1) & ~diverging))
    assert level["1"]["p"] < 1.0 - level["unstable"]["p"] + 1e-12
    assert check.level == 1 and not check.passed and "below the required confidence" in check.reason
    # independent truth: the exact perturbed aircraft, trimmed and linearised, nominal path
    aircraft = load_model(model)
    delay = results.uncertainty.design.values[:, 0]
    stable_max = delay[~diverging].max()
    unstable_min = delay[diverging].min()
    assert stable_max < unstable_min  # one delay margin splits the samples
    for value, expected in ((stable_max, False), (unstable_min, True)):
        changed = perturbed(aircraft, {"control_laws.computation_delay_s": float(value)})
        linear = linearize_closed_loop(changed, trim(changed, TrimCondition()))
        assert (unstable_reason(tuple(modes(linear))) is not None) is expected


def test_metric_distributions_leave_out_the_diverging_samples():
    from hqcert.assess.uncertainty import metric_summary

    frame = pd.DataFrame(
        {
            "pitch.omega_bw_rad_s": [2.0, 3.0, 4.0, 35.9],
            "max_real_part_1_s": [-0.1, -0.2, -0.3, 0.92],
            "unstable": [False, False, False, True],
        }
    )
    out = metric_summary(frame)
    assert out["pitch.omega_bw_rad_s"]["n_defined"] == 3
    assert out["pitch.omega_bw_rad_s"]["max"] == 4.0 and out["pitch.omega_bw_rad_s"]["mean"] == 3.0
    assert out["max_real_part_1_s"]["max"] == 0.92 and out["max_real_part_1_s"]["n_defined"] == 4
    assert "unstable" not in out


def test_every_batched_metric_of_an_unstable_sample_carries_the_unstable_reason():
    """x' = -x - 2 x(t - τ): stable for τ = 0.1 s, unstable beyond τ = 2π/(3√3) ≈ 1.21 s."""
    from hqcert.metrics.batch import batch_analytic_metrics
    from hqcert.metrics.stability import UNSTABLE_TEXT
    from hqcert.model.linear_batch import LinearModelBatch

    batch = LinearModelBatch.from_models([delayed_loop(0.1), delayed_loop(2.0)])
    result = batch_analytic_metrics(batch, {}, tracked_modes=[-1.0])
    assert result.values["unstable"].tolist() == [False, True]
    assert list(result.reason("mode.0.real_1_s")) == ["", UNSTABLE_TEXT]
    assert list(result.reason("mode.0.zeta")) == ["", UNSTABLE_TEXT]
