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


def test_manoeuvres_flown_in_one_batch_give_what_each_gives_flown_alone(reference_aircraft, hover):
    """Records of different lengths, with and without wind, padded into one batch and cut: every
    result equals the manoeuvre flown alone, bit for bit; a grid that is not a prefix of the
    others flies apart."""
    from hqcert.dynamics.wind import SampledWind

    point, _ = hover
    t = np.arange(0.0, 1.3, manoeuvres.STEP_S)
    fine = np.arange(0.0, 0.2, manoeuvres.STEP_S / 2)
    gust = SampledWind.from_components(t, v=np.where(t > 0.3, 2.0, 0.0), r=0.1 * np.sin(t))

    def states(sim):
        return sim.history.x

    flights = [
        manoeuvres.quickness_manoeuvre(reference_aircraft, "roll", (5.0, 10.0), duration_s=1.2),
        manoeuvres.heave_manoeuvre(amplitude_pct=5.0, duration_s=1.1),
        manoeuvres.control_power_manoeuvre(("yaw",), duration_s=1.1),
        manoeuvres.Manoeuvre("side gust", t, np.zeros((1, t.size, 5)), states, gust),
        manoeuvres.Manoeuvre("finer grid", fine, np.zeros((1, fine.size, 5)), states),
    ]
    together = manoeuvres.fly(reference_aircraft, point, flights)
    for flight, result in zip(flights, together, strict=True):
        (alone,) = manoeuvres.fly(reference_aircraft, point, [flight])
        if isinstance(alone, np.ndarray):
            np.testing.assert_array_equal(result, alone)
        else:
            assert repr(result) == repr(alone), flight.label
    assert together[3][0, -1, 1] > 0.005  # the gust is really flown (sideways drift)


def test_a_diverging_record_is_named_by_its_manoeuvre(reference_aircraft, hover):
    """The integrator names the diverging sample of the batch; the error says which
    manoeuvre flew which samples."""
    from hqcert.errors import AnalysisError

    point, _ = hover
    t = np.arange(0.0, 0.05, manoeuvres.STEP_S)
    calm = manoeuvres.Manoeuvre("calm", t, np.zeros((2, t.size, 5)), lambda sim: None)
    faulty = np.zeros((1, t.size, 5))
    faulty[0, 3:, 3] = 1e308  # a collective command that overflows the state
    overflow = manoeuvres.Manoeuvre("overflow", t, faulty, lambda sim: None)
    with pytest.raises(
        AnalysisError, match=r"in 1 sample\(s\): 2;.*calm \(samples 0-1\), overflow"
    ):
        manoeuvres.fly(reference_aircraft, point, [calm, overflow])
