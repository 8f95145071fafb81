"""Dynamic derivatives: the single-point hysteresis method and the regression recover the
known rate derivatives; with the first-order lag the equivalent derivatives follow the closed
form and the frequency study says they depend on the reduced frequency."""

import numpy as np
import pytest
from scipy import stats

from aerodata_cases import NOISY, history, pitch_run, plunge_run, steady_run
from hqcert.aerodata.dynamic import dynamic_derivatives, separated_derivatives
from hqcert.aerodata.frequency_study import frequency_study
from hqcert.aerodata.oscillation import oscillation_data
from hqcert.aerodata.regression import regression_derivatives
from hqcert.aerodata.synthetic import Disturbances, SyntheticAero, equivalent_derivatives
from hqcert.errors import AnalysisError, InputError

QUASI_STEADY = SyntheticAero()
LAGGED = SyntheticAero(lag_tau=5.0)
QUIET = Disturbances(noise_force_n=1e-7, noise_moment_nm=1e-8)


def test_hysteresis_half_thickness_is_cq_times_amplitude_times_k():
    run = pitch_run(frequency_hz=1.5, amplitude_deg=1.5)
    result = dynamic_derivatives(history(run, 0, disturbances=QUIET), run)
    k, amplitude = run.reduced_frequency, np.radians(1.5)
    assert k == pytest.approx(2 * np.pi * 1.5 * 0.26 / (2 * 6.0))
    for c in ("cl", "cm"):
        expected = getattr(QUASI_STEADY, f"{c}_q_per_rad") * amplitude * k  # half, not full
        assert result.half_thickness[c] == pytest.approx([expected] * result.n_cycles, rel=1e-5)
        assert result.hysteresis[f"{c}_q_per_rad"].value == pytest.approx(
            getattr(QUASI_STEADY, f"{c}_q_per_rad"), rel=1e-5
        )
    # the loop's width at α0 is the full thickness 2 Δ
    loop = result.loops
    assert max(loop["alpha_deg"]) == pytest.approx(2.0 + 1.5, abs=0.01)


@pytest.mark.parametrize("seed", [0, 1])
def test_quasi_steady_rate_derivatives_are_recovered(seed):
    run = pitch_run(frequency_hz=1.0)
    result = dynamic_derivatives(history(run, seed), run, confidence=1 - 0.05 / 6)
    truth = {
        "cl_q_per_rad": 3.5,
        "cm_q_per_rad": -4.0,
        "cl_alpha_per_rad": 4.8,
        "cm_alpha_per_rad": -0.23,
    }
    for name in ("cl_q_per_rad", "cm_q_per_rad"):
        e = result.hysteresis[name]
        assert e.covers(truth[name]), ("hysteresis", name, e.value, e.ci_low, e.ci_high)
        assert "q + α̇" in e.note
    for name, value in truth.items():
        e = result.regression[name]
        assert e.covers(value), ("regression", name, e.value, e.ci_low, e.ci_high)
    assert result.n_cycles == 5 and result.n_spikes > 0  # 6 periods, the first skipped


def test_confidence_interval_shrinks_with_less_noise():
    run = pitch_run(frequency_hz=1.0)
    quiet = Disturbances(noise_force_n=0.005, noise_moment_nm=0.001, noise_correlation_s=0.005)
    loud = Disturbances(noise_force_n=0.05, noise_moment_nm=0.01, noise_correlation_s=0.005)
    widths = []
    for d in (loud, quiet):
        e = dynamic_derivatives(history(run, 4, disturbances=d), run).regression["cm_q_per_rad"]
        widths.append(e.ci_high - e.ci_low)
    assert widths[1] / widths[0] == pytest.approx(0.1, rel=0.15)


@pytest.fixture(scope="module")
def lagged_runs():
    runs = [pitch_run(frequency_hz=f) for f in (0.5, 1.0, 2.0, 4.0)]
    runs.append(pitch_run(frequency_hz=1.0, amplitude_deg=1.0))
    return [dynamic_derivatives(history(r, 50 + i, aero=LAGGED), r) for i, r in enumerate(runs)]


def test_lagged_equivalent_derivatives_follow_the_closed_form(lagged_runs):
    checked = [
        (r, n)
        for r in lagged_runs
        for n in ("cl_alpha_per_rad", "cl_q_per_rad", "cm_alpha_per_rad", "cm_q_per_rad")
    ]
    z = stats.norm.ppf(1 - 0.05 / (2 * len(checked)))  # all at once, 95 % family-wise
    for r, name in checked:
        expected = equivalent_derivatives(LAGGED, r.reduced_frequency)[name]
        e = r.regression[name]
        assert abs(e.value - expected) <= z * e.std, (name, r.reduced_frequency, e.value, expected)
    # the lag is large: at k = 0.068 the pitch-damping sum CLq,eq = 3.5 − 4.8·5/(1 + 0.116)
    low = lagged_runs[0].regression["cl_q_per_rad"]
    assert low.value == pytest.approx(3.5 - 4.8 * 5 / (1 + (5 * 0.0681) ** 2), abs=0.2)


def test_frequency_study_reports_the_dependence_and_fits_the_lag(lagged_runs):
    study = frequency_study(lagged_runs)
    assert study.frequency_dependent and study.verdict.startswith("DEPENDENT")
    for key in (
        "regression:cl_q_per_rad",
        "regression:cm_q_per_rad",
        "hysteresis:cm_q_per_rad",
        "regression:cl_alpha_per_rad",
    ):
        d = study.derivatives[key]
        assert d.frequency_dependent and d.recommended is None
        assert "depends on the reduced frequency" in d.verdict
        assert "no single value" in d.verdict
    # two amplitudes at k = 0.136: tested, and the linear model does not depend on amplitude
    assert study.derivatives["regression:cm_q_per_rad"].amplitude_dependent is False
    fit = study.lag_fits["cl"]
    assert fit.tau.covers(5.0) and fit.static_slope.covers(4.8)
    assert fit.rate_derivative.covers(3.5)
    assert fit.time_constant_s == pytest.approx(fit.tau.value * 0.26 / 12)
    assert study.lag_fits["cm"].rate_derivative.covers(-4.0)
    assert "explains" in study.verdict


def test_quasi_steady_frequency_study_finds_no_dependence():
    runs = [pitch_run(frequency_hz=f) for f in (0.5, 1.0, 2.0)]
    runs.append(pitch_run(frequency_hz=1.0, amplitude_deg=1.0))
    results = [dynamic_derivatives(history(r, 70 + i), r) for i, r in enumerate(runs)]
    study = frequency_study(results)
    assert not study.frequency_dependent and study.verdict.startswith("INDEPENDENT")
    for name, truth in (("cl_q_per_rad", 3.5), ("cm_q_per_rad", -4.0)):
        d = study.derivatives[f"regression:{name}"]
        assert d.frequency_dependent is False and d.amplitude_dependent is False
        assert d.recommended.covers(truth), (name, d.recommended)


def test_single_run_study_is_untested():
    run = pitch_run()
    study = frequency_study([dynamic_derivatives(history(run, 0), run)])
    assert study.verdict.startswith("UNTESTED")
    assert all(d.frequency_dependent is None for d in study.derivatives.values())


def test_plunge_run_separates_q_and_alphadot():
    aero = SyntheticAero(cl_alphadot_per_rad=1.5, cm_alphadot_per_rad=-2.0)
    pitch, plunge = pitch_run(frequency_hz=1.0), plunge_run(frequency_hz=1.0)
    cases = [
        oscillation_data(history(r, 90 + i, aero=aero), r) for i, r in enumerate((pitch, plunge))
    ]
    result = separated_derivatives(cases, confidence=1 - 0.05 / 4)
    for name, truth in (
        ("cl_q_per_rad", 3.5),
        ("cm_q_per_rad", -4.0),
        ("cl_alphadot_per_rad", 1.5),
        ("cm_alphadot_per_rad", -2.0),
    ):
        e = result.regression[name]
        assert e.covers(truth), (name, e.value, e.ci_low, e.ci_high)
    plunge_only = dynamic_derivatives(cases[1])
    assert plunge_only.hysteresis["cl_alphadot_per_rad"].covers(1.5)
    pitch_only = dynamic_derivatives(cases[0])
    assert pitch_only.regression["cl_q_per_rad"].covers(3.5 + 1.5)  # the sum


def test_cycle_clustered_covariance_also_covers_the_truth():
    run = pitch_run(frequency_hz=2.0)
    data = oscillation_data(history(run, 5, duration_s=5.0), run)
    estimates, diagnostics = regression_derivatives(
        [data], covariance="cycles", confidence=1 - 0.05 / 2
    )
    assert diagnostics["cm"].n_cycles == 9 and diagnostics["cm"].bandwidth is None
    assert estimates["cl_q_per_rad"].covers(3.5) and estimates["cm_q_per_rad"].covers(-4.0)
    assert estimates["cm_q_per_rad"].dof == 8


def test_dynamic_input_errors():
    with pytest.raises(InputError, match="need a pitch or plunge"):
        oscillation_data(history(steady_run(), 0), steady_run())
    run = pitch_run(frequency_hz=1.0)
    with pytest.raises(InputError, match="periods"):
        oscillation_data(history(run, 0, duration_s=2.5), run)
    a = oscillation_data(history(run, 0), run)
    b_run = pitch_run(frequency_hz=2.0)
    b = oscillation_data(history(b_run, 1), b_run)
    with pytest.raises(AnalysisError, match="share α0 and the reduced frequency"):
        regression_derivatives([a, b])
    c_run = pitch_run(alpha0_deg=4.0)
    c = dynamic_derivatives(history(c_run, 2), c_run)
    with pytest.raises(AnalysisError, match="share α0"):
        frequency_study([dynamic_derivatives(a), c])
    with pytest.raises(AnalysisError, match="one plunge run"):
        separated_derivatives([a])
    wrong = pitch_run(frequency_hz=1.0, amplitude_deg=2.5)
    with pytest.raises(InputError, match="run description says"):
        oscillation_data(history(run, 0), wrong)
    assert NOISY.spikes == 3  # the noisy cases above carry spikes, which are excluded


def test_lag_fit_near_zero_lag_has_an_honest_rate_interval():
    # quasi-steady data: the fitted lag sits on its bound 0, where the lag and the rate
    # derivative are collinear; the profile-likelihood interval still covers the truth and is
    # not narrower than the pooled estimate of the same data (it was 29x narrower)
    runs = [pitch_run(frequency_hz=f) for f in (0.5, 1.0, 2.0)]
    runs.append(pitch_run(frequency_hz=1.0, amplitude_deg=1.0))
    study = frequency_study(
        [dynamic_derivatives(history(r, 70 + i), r) for i, r in enumerate(runs)]
    )
    for c, truth in (("cl", 3.5), ("cm", -4.0)):
        fit = study.lag_fits[c]
        pooled = study.derivatives[f"regression:{c}_q_per_rad"].recommended
        rate = fit.rate_derivative
        assert fit.tau.ci_low == 0.0 and fit.tau.value < 0.1
        assert rate.covers(truth), (c, rate.ci_low, rate.ci_high)
        assert rate.ci_high - rate.ci_low >= pooled.ci_high - pooled.ci_low
        assert "profile-likelihood" in rate.method
