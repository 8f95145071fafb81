"""Time-domain HQ metrics against closed-form time histories."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from hqcert.errors import InputError
from hqcert.metrics.time_domain import (
    FT_PER_MIN_PER_M_S,
    _first_order_step,
    achieved_rate,
    attitude_quickness,
    heave_fit,
    pitch_roll_coupling,
    quickness_series,
    yaw_due_to_collective,
)

STEP_S = 1.0
COLLECTIVE_TRIM = 0.45
H_DOT_TRIM_M_S = 0.3


def grid(duration_s: float, dt_s: float) -> np.ndarray:
    return np.arange(round(duration_s / dt_s) + 1) * dt_s


def heave_record(gain, amplitude, lag_s, delay_s, *, dt_s=0.01, duration_s=8.0):
    """Collective step at STEP_S and the closed-form ḣ of K e^(-τs)/(Ts+1), with trims."""
    t = grid(duration_s, dt_s)
    after = t - STEP_S - delay_s
    h_dot = np.where(
        after > 0.0, gain * amplitude * (1.0 - np.exp(-np.maximum(after, 0.0) / lag_s)), 0.0
    )
    collective = COLLECTIVE_TRIM + np.where(t >= STEP_S - 1e-9, amplitude, 0.0)
    return t, H_DOT_TRIM_M_S + h_dot, collective


def pulse_record(gain, amplitude, lag_s, width_s, *, dt_s=1e-3, attitude_trim_rad=0.05):
    """p/δ = K/(Ts+1) for a rectangular pulse of width t_p: closed-form rate and attitude."""
    t = grid(width_s + 15.0 * lag_s, dt_s)
    ka = gain * amplitude
    during = t <= width_s
    decay_end = 1.0 - math.exp(-width_s / lag_s)
    after = np.exp(-(t - width_s) / lag_s)
    rate = np.where(during, ka * (1.0 - np.exp(-t / lag_s)), ka * decay_end * after)
    attitude = np.where(
        during,
        ka * (t - lag_s * (1.0 - np.exp(-t / lag_s))),
        ka * (width_s - lag_s * decay_end) + ka * lag_s * decay_end * (1.0 - after),
    )
    return t, attitude_trim_rad + attitude, rate


def bump(t, start_s, peak, peak_after_s):
    """peak · x e^(1-x), x = (t - start)/peak_after (0 before start): maximum `peak` there."""
    x = np.maximum(t - start_s, 0.0) / peak_after_s
    return peak * x * np.exp(1.0 - x)


# --- heave ------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("gain", "amplitude", "lag_s", "delay_s"),
    [(2.5, 0.1, 1.5, 0.123), (2.5, 0.1, 0.3, 0.0), (-1.0, 0.2, 4.0, 0.25), (3.0, 0.05, 8.0, 0.3)],
)
def test_heave_fit_noise_free_is_exact(gain, amplitude, lag_s, delay_s):
    t, h_dot, collective = heave_record(gain, amplitude, lag_s, delay_s)
    fit = heave_fit(t, h_dot, collective)
    assert fit.reason is None
    assert fit.t_hdot_eq_s == pytest.approx(lag_s, abs=1e-6)
    assert fit.tau_hdot_eq_s == pytest.approx(delay_s, abs=1e-6)
    assert fit.k_m_s_per_unit == pytest.approx(gain, rel=1e-6)
    assert fit.r_squared == pytest.approx(1.0, abs=1e-9)
    assert fit.step_time_s == pytest.approx(STEP_S)
    assert fit.step_amplitude == pytest.approx(amplitude, rel=1e-9)
    assert fit.trim_h_dot_m_s == pytest.approx(H_DOT_TRIM_M_S, rel=1e-12)
    assert fit.fit_indices == (100, 601)
    assert fit.n_points == 501
    assert fit.fit_window_s == 5.0


def test_heave_fit_with_given_step_and_shorter_window():
    t, h_dot, collective = heave_record(2.0, 0.1, 1.0, 0.1)
    fit = heave_fit(t, h_dot, collective, step_time_s=STEP_S, step_amplitude=0.1, fit_window_s=3.0)
    assert fit.reason is None
    assert fit.t_hdot_eq_s == pytest.approx(1.0, abs=1e-6)
    assert fit.tau_hdot_eq_s == pytest.approx(0.1, abs=1e-6)
    assert fit.n_points == 301


@pytest.mark.parametrize("seed", range(5))
def test_heave_fit_with_noise(seed):
    gain, amplitude, lag_s, delay_s = 2.5, 0.1, 1.5, 0.123
    t, h_dot, collective = heave_record(gain, amplitude, lag_s, delay_s, dt_s=0.002)
    rng = np.random.default_rng(seed)
    noisy = h_dot + rng.normal(0.0, 0.02 * gain * amplitude, t.size)
    fit = heave_fit(t, noisy, collective)
    assert fit.reason is None
    assert fit.t_hdot_eq_s == pytest.approx(lag_s, rel=0.03)
    assert fit.tau_hdot_eq_s == pytest.approx(delay_s, abs=0.01)
    assert fit.r_squared >= 0.97


@pytest.mark.parametrize("seed", range(5))
def test_heave_fit_equals_an_independent_least_squares_solver_on_noisy_records(seed):
    """Variable projection and Levenberg-Marquardt against trust-region least squares on all
    three parameters (the oracle), on noisy records where the optimum is not the truth."""
    from oracle_heave import oracle_heave_fit

    rng = np.random.default_rng(100 + seed)
    gain, lag_s, delay_s = rng.uniform(1.0, 4.0), rng.uniform(0.3, 3.0), rng.uniform(0.0, 0.3)
    t, h_dot, collective = heave_record(gain, 0.1, lag_s, delay_s)
    noisy = h_dot + rng.normal(0.0, 0.03 * gain * 0.1, t.size)
    fit = heave_fit(t, noisy, collective)
    first, stop = fit.fit_indices
    response = noisy[first:stop] - fit.trim_h_dot_m_s
    expected = oracle_heave_fit(t[first:stop] - fit.step_time_s, response, 0.1, 5.0)
    got = (fit.k_m_s_per_unit, fit.t_hdot_eq_s, fit.tau_hdot_eq_s)
    time_s = t[first:stop] - fit.step_time_s

    def cost(p):
        return 0.5 * np.sum((_first_order_step(time_s, 0.1, *p)[0] - response) ** 2)

    # the sampled objective has a kink at every sample time; where the oracle stops at a
    # different local minimum, ours is the lower one
    if got != pytest.approx(tuple(expected), rel=1e-6, abs=1e-7):
        assert cost(got) < cost(expected)
        assert abs(got[2] / 0.01 - round(got[2] / 0.01)) < 1e-6  # next to a sample time


def test_heave_fit_without_a_step():
    t, h_dot, _ = heave_record(2.5, 0.1, 1.5, 0.1)
    fit = heave_fit(t, h_dot, np.full(t.size, COLLECTIVE_TRIM))
    assert fit.reason is not None and "no collective step" in fit.reason
    assert fit.t_hdot_eq_s is None and fit.tau_hdot_eq_s is None and fit.r_squared is None
    assert fit.step_time_s is None
    json.dumps(fit.to_dict())


def test_heave_fit_of_a_response_that_does_not_move():
    t, _, collective = heave_record(2.5, 0.1, 1.5, 0.1)
    rng = np.random.default_rng(7)
    for h_dot in (np.full(t.size, H_DOT_TRIM_M_S), H_DOT_TRIM_M_S + rng.normal(0, 0.005, t.size)):
        fit = heave_fit(t, h_dot, collective)
        assert fit.reason is not None and "does not move" in fit.reason
        assert fit.k_m_s_per_unit is None and fit.t_hdot_eq_s is None
        assert fit.step_time_s == pytest.approx(STEP_S)


def test_heave_fit_window_longer_than_the_data():
    t, h_dot, collective = heave_record(2.5, 0.1, 1.5, 0.1, duration_s=5.0)
    fit = heave_fit(t, h_dot, collective)
    assert fit.reason is not None and "beyond the data" in fit.reason
    assert fit.t_hdot_eq_s is None


def test_heave_fit_to_dict_is_json():
    fit = heave_fit(*heave_record(2.5, 0.1, 1.5, 0.1))
    data = json.loads(json.dumps(fit.to_dict()))
    assert data["t_hdot_eq_s"] == pytest.approx(1.5)
    assert data["fit_indices"] == [100, 601]
    assert data["reason"] is None


# --- quickness --------------------------------------------------------------------------------


@pytest.mark.parametrize("width_over_lag", [0.05, 0.2, 0.5, 1.0, 2.0, 5.0])
@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_quickness_of_a_first_order_pulse(width_over_lag, sign):
    lag_s, gain, amplitude = 0.4, 1.5, sign * 0.2
    width_s = width_over_lag * lag_s
    t, attitude, rate = pulse_record(gain, amplitude, lag_s, width_s)
    result = attitude_quickness(t, attitude, rate)
    expected = (1.0 - math.exp(-width_s / lag_s)) / width_s
    assert result.reason is None
    assert result.q_per_s == pytest.approx(expected, rel=1e-3)
    assert result.peak_rate_deg_s == pytest.approx(
        math.degrees(abs(gain * amplitude) * (1.0 - math.exp(-width_s / lag_s))), rel=1e-3
    )
    assert result.peak_change_deg == pytest.approx(
        math.degrees(abs(gain * amplitude) * width_s), rel=1e-3
    )
    assert result.min_change_deg == pytest.approx(result.peak_change_deg, rel=1e-9)
    assert result.peak_rate_time_s == pytest.approx(width_s, abs=1e-3)


def test_quickness_tends_to_one_over_lag_for_short_pulses():
    lag_s = 0.4
    values = [attitude_quickness(*pulse_record(1.0, 0.3, lag_s, w)).q_per_s for w in (0.02, 0.004)]
    assert abs(values[1] - 1.0 / lag_s) < abs(values[0] - 1.0 / lag_s)
    assert values[1] == pytest.approx(1.0 / lag_s, rel=0.006)


def test_quickness_of_a_partial_return_and_a_start_time():
    t = grid(6.0, 0.001)
    start_s = 1.0
    # From start_s the attitude rises 20 deg in 1 s (sin² shape), holds, and returns to 5 deg
    # from 3 s to 4 s: Δ_min = 5 deg; peak rate 20 deg · π/2 per s half-way up.
    peak_rad, held_rad = math.radians(20.0), math.radians(5.0)
    up, down = np.clip(t - start_s, 0.0, 1.0), np.clip(t - 3.0, 0.0, 1.0)
    attitude = 0.1 + peak_rad * np.sin(0.5 * math.pi * up) ** 2
    attitude -= (peak_rad - held_rad) * np.sin(0.5 * math.pi * down) ** 2
    rate = (
        0.5
        * math.pi
        * (peak_rad * np.sin(math.pi * up) - (peak_rad - held_rad) * np.sin(math.pi * down))
    )
    rate[t < 0.5] = 10.0  # before the start: must not count
    attitude[t < 0.5] = -1.0
    result = attitude_quickness(t, attitude, rate, start_s=start_s)
    assert result.reason is None
    assert result.peak_change_deg == pytest.approx(20.0, rel=1e-9)
    assert result.min_change_deg == pytest.approx(5.0, rel=1e-9)
    assert result.min_change_time_s >= 4.0
    assert result.peak_rate_deg_s == pytest.approx(20.0 * math.pi / 2, rel=1e-9)
    assert result.peak_rate_time_s == pytest.approx(start_s + 0.5)
    assert result.q_per_s == pytest.approx(math.pi / 2, rel=1e-9)
    assert result.start_time_s == start_s
    assert result.end_time_s == pytest.approx(6.0)


def test_quickness_min_change_when_the_attitude_overshoots_trim():
    t = grid(4.0, 0.001)
    attitude = 0.3 * np.sin(math.pi * t / 2.0)  # up to 0.3 rad at 1 s, back through 0 to -0.3
    rate = 0.3 * math.pi / 2.0 * np.cos(math.pi * t / 2.0)
    result = attitude_quickness(t, attitude, rate)
    assert result.peak_change_deg == pytest.approx(math.degrees(0.3), rel=1e-9)
    assert result.min_change_deg == pytest.approx(-math.degrees(0.3), rel=1e-9)
    assert result.min_change_time_s == pytest.approx(3.0)


def test_quickness_undefined_when_the_attitude_does_not_change():
    t = grid(3.0, 0.01)
    result = attitude_quickness(t, np.full(t.size, 0.2), np.zeros(t.size))
    assert result.reason is not None and "does not change" in result.reason
    assert result.q_per_s is None and result.min_change_deg is None
    json.dumps(result.to_dict())


def test_quickness_series():
    lag_s = 0.5
    widths = (0.1, 0.5, 1.0)
    results = quickness_series(pulse_record(1.0, 0.3, lag_s, w) for w in widths)
    assert [r.q_per_s for r in results] == pytest.approx(
        [(1.0 - math.exp(-w / lag_s)) / w for w in widths], rel=1e-3
    )
    assert [r.peak_change_deg for r in results] == sorted(r.peak_change_deg for r in results)


def test_quickness_series_names_the_bad_item():
    good = pulse_record(1.0, 0.3, 0.5, 0.2)
    with pytest.raises(InputError) as info:
        quickness_series([good, (good[0], good[1][:-1], good[2])])
    assert info.value.field == "manoeuvres[1].attitude_rad"
    with pytest.raises(InputError) as info:
        quickness_series([good[:2]])
    assert info.value.field == "manoeuvres[0]"


# --- coupling ---------------------------------------------------------------------------------


def on_axis_response(t, start_s, trim_rad=0.03):
    """Attitude of a first-order rate response to a step from start_s: monotonic."""
    x = np.maximum(t - start_s, 0.0)
    return trim_rad + 0.2 * (x - 0.5 * (1.0 - np.exp(-x / 0.5)))


def test_coupling_proportional_off_axis():
    t = grid(8.0, 0.01)
    start_s = 1.0
    on_axis = on_axis_response(t, start_s)
    off_axis = -0.02 + 0.2 * (on_axis - on_axis[0])
    result = pitch_roll_coupling(t, on_axis, off_axis, start_s=start_s)
    assert result.reason is None
    assert result.off_axis_attitude_ratio == pytest.approx(0.2, rel=1e-9)
    on_change_rad = on_axis_response(np.array([start_s + 4.0]), start_s)[0] - on_axis[0]
    assert result.on_axis_change_deg == pytest.approx(math.degrees(on_change_rad), rel=1e-9)
    assert result.off_axis_peak_time_s == pytest.approx(start_s + 4.0)
    assert result.window_s == pytest.approx(4.0)


@pytest.mark.parametrize("peak_after_s", [0.8, 2.5])
def test_coupling_transient_off_axis_bump(peak_after_s):
    t = grid(8.0, 0.01)
    start_s = 0.5
    on_axis = on_axis_response(t, start_s)
    off_axis = 0.01 - bump(t, start_s, 0.05, peak_after_s)
    on_change_rad = on_axis_response(np.array([start_s + 4.0]), start_s)[0] - on_axis[0]
    result = pitch_roll_coupling(t, on_axis, off_axis, start_s=start_s)
    assert result.off_axis_attitude_ratio == pytest.approx(0.05 / on_change_rad, rel=1e-6)
    assert result.off_axis_peak_change_deg == pytest.approx(math.degrees(-0.05), rel=1e-6)
    assert result.off_axis_peak_time_s == pytest.approx(start_s + peak_after_s, abs=0.011)


def test_coupling_ignores_the_off_axis_peak_after_the_window():
    t = grid(12.0, 0.01)
    on_axis = on_axis_response(t, 0.0)
    off_axis = bump(t, 0.0, 0.05, 6.0)
    result = pitch_roll_coupling(t, on_axis, off_axis, start_s=0.0, window_s=4.0)
    at_end = bump(np.array([4.0]), 0.0, 0.05, 6.0)[0]
    on_change_rad = on_axis_response(np.array([4.0]), 0.0)[0] - on_axis[0]
    assert result.off_axis_attitude_ratio == pytest.approx(at_end / on_change_rad, rel=1e-9)
    assert result.off_axis_peak_time_s == pytest.approx(4.0)


def test_coupling_off_grid_start_interpolates_the_trim():
    t = grid(8.0, 0.01)
    on_axis = 0.1 * t  # linear: interpolation is exact
    off_axis = 0.02 * t
    result = pitch_roll_coupling(t, on_axis, off_axis, start_s=1.005, window_s=4.0)
    assert result.on_axis_change_deg == pytest.approx(math.degrees(0.4), rel=1e-9)
    assert result.off_axis_attitude_ratio == pytest.approx(0.2, rel=1e-9)


def test_coupling_undefined_without_on_axis_change():
    t = grid(6.0, 0.01)
    result = pitch_roll_coupling(t, np.full(t.size, 0.1), 0.01 * t, start_s=1.0)
    assert result.off_axis_attitude_ratio is None
    assert result.reason is not None and "on-axis" in result.reason
    json.dumps(result.to_dict())


def test_yaw_due_to_collective():
    t = grid(6.0, 0.01)
    start_s = 1.0
    yaw_trim, yaw_peak, peak_after_s = 0.01, math.radians(4.0), 1.2
    h_dot_rise_m_s, h_dot_lag_s = 2.0, 0.8
    yaw_rate = yaw_trim + bump(t, start_s, yaw_peak, peak_after_s)
    h_dot = -0.1 + h_dot_rise_m_s * (1.0 - np.exp(-np.maximum(t - start_s, 0.0) / h_dot_lag_s))
    result = yaw_due_to_collective(t, yaw_rate, h_dot, start_s=start_s)
    h_dot_3 = h_dot_rise_m_s * (1.0 - math.exp(-3.0 / h_dot_lag_s))
    yaw_3 = bump(np.array([start_s + 3.0]), start_s, yaw_peak, peak_after_s)[0]
    assert result.reason is None
    assert result.h_dot_change_at_end_m_s == pytest.approx(h_dot_3, rel=1e-12)
    assert result.yaw_rate_peak_change_deg_s == pytest.approx(4.0, rel=1e-6)
    assert result.yaw_rate_peak_time_s == pytest.approx(start_s + peak_after_s, abs=1e-9)
    assert result.ratio_deg_s_per_m_s == pytest.approx(4.0 / h_dot_3, rel=1e-6)
    assert result.yaw_rate_change_at_end_deg_s == pytest.approx(math.degrees(yaw_3), rel=1e-9)
    assert result.window_s == pytest.approx(3.0)
    assert FT_PER_MIN_PER_M_S == pytest.approx(196.8504, rel=1e-6)


def test_yaw_due_to_collective_undefined_without_vertical_rate():
    t = grid(6.0, 0.01)
    yaw_rate = bump(t, 1.0, 0.05, 1.0)
    result = yaw_due_to_collective(t, yaw_rate, np.zeros(t.size), start_s=1.0)
    assert result.ratio_deg_s_per_m_s is None
    assert result.reason is not None and "vertical rate" in result.reason
    assert result.yaw_rate_peak_change_deg_s == pytest.approx(math.degrees(0.05), rel=1e-6)


# --- achieved rate ----------------------------------------------------------------------------


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_achieved_rate_of_an_underdamped_response(sign):
    zeta, omega_n, steady_rad_s = 0.5, 4.0, math.radians(30.0)
    omega_d = omega_n * math.sqrt(1.0 - zeta**2)
    t = grid(6.0, 0.001)
    x = np.maximum(t - 1.0, 0.0)
    rate = (
        sign
        * steady_rad_s
        * (
            1.0
            - np.exp(-zeta * omega_n * x)
            * (np.cos(omega_d * x) + zeta / math.sqrt(1.0 - zeta**2) * np.sin(omega_d * x))
        )
    )
    result = achieved_rate(t, rate, start_s=1.0, window_s=3.0)
    overshoot = 1.0 + math.exp(-zeta * math.pi / math.sqrt(1.0 - zeta**2))
    assert result.reason is None
    assert result.achievable_rate_deg_s == pytest.approx(30.0 * overshoot, rel=1e-6)
    assert result.peak_rate_signed_deg_s == pytest.approx(sign * 30.0 * overshoot, rel=1e-6)
    assert result.peak_time_s == pytest.approx(1.0 + math.pi / omega_d, abs=1e-3)


def test_achieved_rate_still_rising_at_the_window_end():
    t = grid(5.0, 0.01)
    rate = math.radians(20.0) * (1.0 - np.exp(-t / 2.0))
    result = achieved_rate(t, rate, start_s=0.0, window_s=1.5)
    assert result.achievable_rate_deg_s == pytest.approx(20.0 * (1.0 - math.exp(-0.75)))
    assert result.peak_time_s == pytest.approx(1.5)
    assert result.window_s == pytest.approx(1.5)


def test_achieved_rate_undefined_when_the_rate_stays_zero():
    t = grid(5.0, 0.01)
    result = achieved_rate(t, np.zeros(t.size), start_s=0.0, window_s=2.0)
    assert result.achievable_rate_deg_s is None
    assert result.reason is not None
    json.dumps(result.to_dict())


# --- bad input --------------------------------------------------------------------------------

T_GOOD = grid(6.0, 0.01)
X_GOOD = np.sin(T_GOOD)
STEP_GOOD = np.where(T_GOOD >= 1.0, 1.0, 0.0)
CALLS = {
    "heave": lambda t, x: heave_fit(t, x, STEP_GOOD),
    "quickness": lambda t, x: attitude_quickness(t, x, X_GOOD),
    "coupling": lambda t, x: pitch_roll_coupling(t, X_GOOD, x, start_s=0.5),
    "yaw": lambda t, x: yaw_due_to_collective(t, x, X_GOOD, start_s=0.5),
    "rate": lambda t, x: achieved_rate(t, x, start_s=0.5, window_s=2.0),
}


def non_uniform(t):
    t = t.copy()
    t[10] += 0.003
    return t


def with_nan(x):
    x = x.copy()
    x[5] = np.nan
    return x


@pytest.mark.parametrize("name", CALLS)
@pytest.mark.parametrize(
    ("t", "x", "field"),
    [
        (T_GOOD, X_GOOD[:-1], None),
        (T_GOOD, with_nan(X_GOOD), None),
        (non_uniform(T_GOOD), X_GOOD, "t_s"),
        (T_GOOD[::-1], X_GOOD, "t_s"),
        (T_GOOD, np.vstack([X_GOOD, X_GOOD]), None),
    ],
    ids=["length", "nan", "non_uniform", "decreasing", "2d"],
)
def test_bad_arrays_raise(name, t, x, field):
    with pytest.raises(InputError) as info:
        CALLS[name](t, x)
    if field is not None:
        assert info.value.field == field


@pytest.mark.parametrize(
    "call",
    [
        lambda: pitch_roll_coupling(T_GOOD, X_GOOD, X_GOOD, start_s=2.5),
        lambda: yaw_due_to_collective(T_GOOD, X_GOOD, X_GOOD, start_s=3.5),
        lambda: achieved_rate(T_GOOD, X_GOOD, start_s=1.0, window_s=5.5),
        lambda: achieved_rate(T_GOOD, X_GOOD, start_s=-1.0, window_s=1.0),
        lambda: achieved_rate(T_GOOD, X_GOOD, start_s=1.0, window_s=0.0),
        lambda: attitude_quickness(T_GOOD, X_GOOD, X_GOOD, start_s=6.0),
        lambda: heave_fit(T_GOOD, X_GOOD, X_GOOD, fit_window_s=-1.0),
        lambda: heave_fit(T_GOOD, X_GOOD, X_GOOD, step_time_s=0.0),
        lambda: heave_fit(T_GOOD, X_GOOD, X_GOOD, step_time_s=1.0, step_amplitude=0.0),
    ],
    ids=[
        "coupling_window",
        "yaw_window",
        "rate_window",
        "start_before_data",
        "zero_window",
        "start_at_end",
        "negative_fit_window",
        "step_at_first_sample",
        "zero_amplitude",
    ],
)
def test_bad_windows_raise(call):
    with pytest.raises(InputError):
        call()
