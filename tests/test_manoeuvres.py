"""Metrics flown on the nonlinear model against a second method (the linear model)."""

import numpy as np
import pytest

from hqcert.metrics import manoeuvres
from hqcert.metrics.analytic import heave_from_linear, step_response
from hqcert.metrics.bandwidth import bandwidth


@pytest.mark.slow
def test_identified_response_matches_the_analytic_one_where_coherent(reference_aircraft, hover):
    point, linear = hover
    response = linear.siso_response("theta", "d_lon")
    analytic = bandwidth(response, response_type="acah", band_rad_s=(0.1, 300.0))
    result = manoeuvres.identified_bandwidth(
        reference_aircraft, point, ("pitch",), {"pitch": analytic}
    )["pitch"]
    ident = result.identified
    mask = ident.coherent_mask(0.6)
    assert mask.sum() > 50
    omega = ident.omega_rad_s[mask]
    exact = response(omega)
    gain_error_db = ident.gain_db[mask] - 20 * np.log10(np.abs(exact))
    phase_error_deg = np.degrees(np.angle(ident.response[mask] / exact))
    assert np.max(np.abs(gain_error_db)) < 1.0
    assert np.max(np.abs(phase_error_deg)) < 5.0
    assert result.bandwidth.omega_bw_rad_s == pytest.approx(analytic.omega_bw_rad_s, rel=0.03)


@pytest.mark.slow
def test_heave_fit_on_the_nonlinear_model_matches_the_linear_model(reference_aircraft, hover):
    point, linear = hover
    flown = manoeuvres.heave_study(reference_aircraft, point, amplitude_pct=2.0)
    analytic = heave_from_linear(linear)
    assert flown.t_hdot_eq_s == pytest.approx(analytic.t_hdot_eq_s, rel=0.03)
    assert flown.tau_hdot_eq_s == pytest.approx(analytic.tau_hdot_eq_s, abs=0.01)
    assert flown.r_squared > 0.97


@pytest.mark.slow
def test_small_pitch_quickness_matches_the_linear_step_response(reference_aircraft, hover):
    point, linear = hover
    study = manoeuvres.quickness_study(reference_aircraft, point, "pitch", (2.0,))
    law = reference_aircraft.spec.control_laws.pitch
    _, q = step_response(linear, "q", "d_lon", duration_s=3.0, dt_s=0.005)
    _, theta = step_response(linear, "theta", "d_lon", duration_s=3.0, dt_s=0.005)
    amplitude = 2.0 / law.stick_gain_deg_per_pct
    expected = np.max(np.abs(q)) / np.max(np.abs(theta))  # Q is independent of the size
    assert study.points[0].q_per_s == pytest.approx(expected, rel=0.02)
    assert study.amplitudes_pct[0] == pytest.approx(amplitude)


@pytest.mark.slow
def test_control_power_saturates_with_stick(reference_aircraft, hover):
    point, _ = hover
    full = manoeuvres.control_power(reference_aircraft, point, ("roll",), stick_pct=100.0)
    half = manoeuvres.control_power(reference_aircraft, point, ("roll",), stick_pct=50.0)
    ratio = full["roll"].rate_deg_s / half["roll"].rate_deg_s
    assert 1.0 < ratio < 2.0  # rotor limits cap the rate below proportionality
