"""Frequency-response identification from time histories against known linear systems."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from scipy import signal

from hqcert.errors import InputError
from hqcert.metrics import identification
from hqcert.metrics.bandwidth import bandwidth
from hqcert.metrics.identification import IdentifiedResponse, check_band, identify

FS_HZ = 100.0
DT_S = 1.0 / FS_HZ
SWEEP_S = 90.0
TRIM_S = 5.0
SWEEP_RAD_S = (0.3, 20.0)
SNR_DB = 20.0
# Assessed band: inside the sweep, below its top where the excitation ends inside the windows.
BAND_RAD_S = (0.3, 16.0)
WN_RAD_S, ZETA, DELAY_S = 8.0, 0.6, 0.05
GAIN, LAG_S = 2.0, 0.2


def log_sweep(seconds: float = SWEEP_S, trim_s: float = TRIM_S):
    """Time grid and a unit logarithmic sweep over SWEEP_RAD_S with trim (zero) before and after."""
    low, high = SWEEP_RAD_S
    time_s = DT_S * np.arange(round(seconds * FS_HZ))
    rate = math.log(high / low) / seconds
    sweep = np.sin(low / rate * np.expm1(rate * time_s))
    trim = np.zeros(round(trim_s * FS_HZ))
    u = np.concatenate((trim, sweep, trim))
    return DT_S * np.arange(u.size), u


def second_order(omega):
    """ωn² e^(-τs) / (s² + 2ζωn s + ωn²) at s = jω."""
    s = 1j * np.asarray(omega)
    return WN_RAD_S**2 * np.exp(-s * DELAY_S) / (s**2 + 2 * ZETA * WN_RAD_S * s + WN_RAD_S**2)


def first_order(omega):
    """K / (Ts + 1) at s = jω."""
    return GAIN / (1j * np.asarray(omega) * LAG_S + 1.0)


SYSTEMS = {
    "second_order_delay": ([WN_RAD_S**2], [1.0, 2 * ZETA * WN_RAD_S, WN_RAD_S**2], DELAY_S),
    "first_order": ([GAIN], [LAG_S, 1.0], 0.0),
}
EXACT = {"second_order_delay": second_order, "first_order": first_order}


def simulate(name: str, t_s, u):
    """Noise-free output; the delay is an integer-sample shift."""
    num, den, delay_s = SYSTEMS[name]
    _, y, _ = signal.lsim((num, den), u, t_s)
    shift = round(delay_s / DT_S)
    return np.concatenate((np.zeros(shift), y[: y.size - shift]))


def with_noise(y, seed: int):
    """``y`` plus white measurement noise SNR_DB below its RMS."""
    rng = np.random.default_rng(seed)
    return y + rng.standard_normal(y.size) * np.std(y) * 10.0 ** (-SNR_DB / 20.0)


def in_band(result: IdentifiedResponse, low: float, high: float):
    return (result.omega_rad_s >= low) & (result.omega_rad_s <= high)


@pytest.fixture(scope="module")
def sweep():
    return log_sweep()


@pytest.fixture(scope="module")
def clean(sweep):
    t_s, u = sweep
    return {name: simulate(name, t_s, u) for name in SYSTEMS}


@pytest.fixture(scope="module")
def second_order_result(sweep, clean):
    t_s, u = sweep
    y = with_noise(clean["second_order_delay"], seed=1)
    return identify(t_s, u, y, omega_min_rad_s=BAND_RAD_S[0], omega_max_rad_s=BAND_RAD_S[1])


@pytest.mark.parametrize("name", sorted(SYSTEMS))
def test_sweep_identifies_known_system(sweep, clean, name):
    t_s, u = sweep
    y = with_noise(clean[name], seed=1)
    result = identify(t_s, u, y, omega_min_rad_s=BAND_RAD_S[0], omega_max_rad_s=BAND_RAD_S[1])
    exact = EXACT[name](result.omega_rad_s)
    coherent = result.coherent_mask()
    assert coherent.sum() > 0.9 * coherent.size
    gain_error_db = result.gain_db[coherent] - 20.0 * np.log10(np.abs(exact[coherent]))
    phase_error_deg = np.degrees(np.angle(result.response[coherent] / exact[coherent]))
    assert np.max(np.abs(gain_error_db)) <= 1.0
    assert np.max(np.abs(phase_error_deg)) <= 5.0
    # The continuous phase is on the analytic branch, not only equal modulo 360 deg.
    continuous_deg = np.degrees(np.unwrap(np.angle(exact)))
    assert np.max(np.abs(result.phase_deg - continuous_deg)[coherent]) <= 5.0
    assert np.min(result.coherence) >= 0.9
    assert result.coherent_band_rad_s == pytest.approx(BAND_RAD_S)
    assert result.coherent_band_reason is None


def test_coherence_low_where_output_is_noise_only(sweep, clean):
    t_s, u = sweep
    y = with_noise(clean["second_order_delay"], seed=2)
    sos = signal.butter(4, [30.0, 45.0], btype="bandpass", fs=2.0 * math.pi * FS_HZ, output="sos")
    band_noise = signal.sosfilt(sos, np.random.default_rng(3).standard_normal(y.size))
    y = y + band_noise * 0.3 * np.std(y) / np.std(band_noise)
    result = identify(t_s, u, y, omega_min_rad_s=0.3, omega_max_rad_s=50.0)
    assert np.min(result.coherence[in_band(result, 0.3, 16.0)]) >= 0.9
    assert np.max(result.coherence[in_band(result, 33.0, 42.0)]) < 0.3
    low, high = result.coherent_band_rad_s
    assert low == pytest.approx(0.3)
    assert 16.0 < high < 30.0
    assert check_band(result, [1.0, 10.0]) == []
    reasons = check_band(result, [35.0, 10.0, 0.2])
    assert len(reasons) == 2
    assert "35 rad/s is outside the coherent band" in reasons[0]
    assert "0.2 rad/s is outside the coherent band" in reasons[1]


def test_output_noise_does_not_bias_the_gain():
    # Random input, output noise as strong as the output at 5 rad/s: γ² is about 0.5, so an
    # estimator dividing by the output spectrum (H2 = G_yy / G_yu) would read 1/γ², ~2.5 dB, high.
    rng = np.random.default_rng(8)
    t_s = DT_S * np.arange(20000)
    u = rng.standard_normal(t_s.size)
    y = simulate("first_order", t_s, u) + math.sqrt(2.0) * rng.standard_normal(t_s.size)
    result = identify(t_s, u, y, omega_min_rad_s=1.0, omega_max_rad_s=40.0)
    band = in_band(result, 2.0, 8.0)
    gain_error_db = (
        result.gain_db[band] - 20 * np.log10(np.abs(first_order(result.omega_rad_s)))[band]
    )
    assert np.median(-10 * np.log10(result.coherence[band])) > 1.8
    assert abs(np.median(gain_error_db)) < 1.0


def test_no_coherent_band_when_output_is_unrelated(sweep):
    t_s, u = sweep
    y = np.random.default_rng(4).standard_normal(u.size)
    result = identify(t_s, u, y, omega_min_rad_s=0.5, omega_max_rad_s=16.0)
    assert result.coherent_band_rad_s is None
    assert "no analysis frequency has coherence >= 0.6" in result.coherent_band_reason
    assert not result.coherent_mask().any()
    assert result.coherent_mask(0.01).any()
    (reason,) = check_band(result, [5.0])
    assert "5 rad/s: no coherent band" in reason


def test_default_window_lengths_follow_the_documented_rule(second_order_result):
    result = second_order_result
    longest_s = 2 * 2 * math.pi / 0.3
    shortest_s = 20 * 2 * math.pi / 16.0
    expected_s = np.ceil(np.geomspace(shortest_s, longest_s, 5) / DT_S - 1e-6) * DT_S
    assert result.window_lengths_s == pytest.approx(tuple(expected_s), abs=1e-12)
    record_samples = round((SWEEP_S + 2 * TRIM_S) * FS_HZ)
    for length_s, n_d in zip(result.window_lengths_s, result.n_averages, strict=True):
        length = round(length_s / DT_S)
        step = round(length * 0.2)
        assert n_d == 1 + math.ceil((record_samples - length) / step)
    # A window is used only where it holds two periods.
    used = np.isfinite(result.window_coherence)
    for i, length_s in enumerate(result.window_lengths_s):
        assert np.array_equal(used[i], result.omega_rad_s * length_s >= 4 * math.pi * (1 - 1e-6))
    assert used[-1].all()


def test_composite_random_error_not_above_best_window(second_order_result):
    result = second_order_result
    best = np.nanmin(result.window_random_error, axis=0)
    assert np.all(result.random_error <= best * (1.0 + 1e-12))
    # Where several windows contribute, the composite is strictly better than each of them.
    several = np.sum(np.isfinite(result.window_random_error), axis=0) >= 2
    assert several.sum() > result.omega_rad_s.size / 2
    assert np.all(result.random_error[several] < best[several])


def test_two_records_lower_random_error(sweep, clean, second_order_result):
    t_s, u = sweep
    y = clean["second_order_delay"]
    two = identify(
        t_s,
        [u, u],
        [with_noise(y, seed=1), with_noise(y, seed=5)],
        omega_min_rad_s=BAND_RAD_S[0],
        omega_max_rad_s=BAND_RAD_S[1],
    )
    one = second_order_result
    assert two.n_averages == tuple(2 * n for n in one.n_averages)
    assert np.all(two.random_error < one.random_error)
    assert np.median(two.random_error / one.random_error) == pytest.approx(
        1 / math.sqrt(2), rel=0.1
    )
    assert two.settings["n_records"] == 2


def test_records_of_different_lengths(sweep, clean):
    t_s, u = sweep
    y = with_noise(clean["first_order"], seed=6)
    cut = u.size - 500
    result = identify(
        [t_s, t_s[:cut]],
        [u, u[:cut]],
        [y, y[:cut]],
        omega_min_rad_s=0.3,
        omega_max_rad_s=16.0,
    )
    assert result.settings["record_lengths_s"] == pytest.approx([u.size * DT_S, cut * DT_S])
    exact = first_order(result.omega_rad_s)
    assert np.max(np.abs(result.gain_db - 20 * np.log10(np.abs(exact)))) <= 1.0


@pytest.mark.parametrize("cycles", [2, 5])
def test_pure_sinusoid_at_a_bin_frequency_is_exact(cycles):
    window_s = 10.0
    omega = 2 * math.pi * cycles / window_s
    gain, phase_rad = 2.5, -0.7
    t_s = DT_S * np.arange(round(4 * window_s * FS_HZ))
    u = np.sin(omega * t_s + 0.3)
    y = gain * np.sin(omega * t_s + 0.3 + phase_rad)
    result = identify(
        t_s,
        u,
        y,
        omega_min_rad_s=omega,
        omega_max_rad_s=1.5 * omega,
        n_omega=2,
        window_lengths_s=[window_s],
        detrend="constant",
    )
    assert result.omega_rad_s[0] == omega
    assert result.response[0] == pytest.approx(gain * np.exp(1j * phase_rad), rel=1e-10)
    assert result.window_response[0, 0] == pytest.approx(gain * np.exp(1j * phase_rad), rel=1e-10)
    assert result.coherence[0] == pytest.approx(1.0, abs=1e-10)
    assert result.window_coherence[0, 0] == pytest.approx(1.0, abs=1e-10)
    assert result.n_averages == (16,)


def test_frequency_chunks_do_not_change_the_result(sweep, clean, monkeypatch):
    t_s, u = sweep
    y = with_noise(clean["first_order"], seed=7)
    whole = identify(t_s, u, y, omega_min_rad_s=0.5, omega_max_rad_s=10.0, n_omega=50)
    monkeypatch.setattr(identification, "_KERNEL_ELEMENTS", 7000)
    chunked = identify(t_s, u, y, omega_min_rad_s=0.5, omega_max_rad_s=10.0, n_omega=50)
    np.testing.assert_allclose(chunked.response, whole.response, rtol=1e-10)
    np.testing.assert_allclose(chunked.coherence, whole.coherence, rtol=1e-10)


def test_bandwidth_of_identified_acah_response(second_order_result):
    result = second_order_result
    band = (float(result.omega_rad_s[0]), float(result.omega_rad_s[-1]))
    identified = bandwidth(result.as_callable(), response_type="acah", band_rad_s=band)
    analytic = bandwidth(second_order, response_type="acah", band_rad_s=band)
    assert analytic.omega_bw_rad_s is not None and analytic.omega_180_rad_s is not None
    assert identified.omega_bw_rad_s == pytest.approx(analytic.omega_bw_rad_s, rel=0.03)
    assert identified.omega_180_rad_s == pytest.approx(analytic.omega_180_rad_s, rel=0.05)
    omega_180 = identified.omega_180_rad_s
    reasons = check_band(result, [identified.omega_bw_rad_s, omega_180, 2 * omega_180])
    assert len(reasons) == 1
    assert f"omega = {2 * omega_180:.6g} rad/s is outside the coherent band" in reasons[0]


def test_as_callable_interpolates_inside_and_rejects_outside(second_order_result):
    result = second_order_result
    response = result.as_callable()
    np.testing.assert_allclose(response(result.omega_rad_s), result.response, rtol=1e-9)
    middle = np.sqrt(result.omega_rad_s[10] * result.omega_rad_s[11])
    value = response(np.array([middle]))[0]
    gain_db = 20 * math.log10(abs(value))
    assert gain_db == pytest.approx((result.gain_db[10] + result.gain_db[11]) / 2, abs=1e-9)
    assert response(np.full((2, 3), 1.0)).shape == (2, 3)
    with pytest.raises(InputError, match=r"identified range \[0.3, 16\] rad/s"):
        response(np.array([0.2, 1.0]))
    with pytest.raises(InputError, match="identified range"):
        response(np.array([20.0]))


def test_result_is_frozen_and_json_able(second_order_result):
    result = second_order_result
    with pytest.raises(AttributeError):
        result.coherence = None
    with pytest.raises(ValueError):
        result.gain_db[0] = 0.0
    data = json.loads(json.dumps(result.to_dict(), allow_nan=False))
    assert len(data["omega_rad_s"]) == 200
    assert data["coherent_band_rad_s"] == pytest.approx([0.3, 16.0])
    assert data["n_averages"] == list(result.n_averages)
    assert data["window_coherence"][0][0] is None
    assert data["settings"]["detrend"] == "linear"


def _grid(seconds: float = 100.0):
    t_s = DT_S * np.arange(round(seconds * FS_HZ))
    return t_s, np.sin(t_s**1.5), np.cos(t_s**1.5)


def _call(t_s, u, y, **options):
    kwargs = {"omega_min_rad_s": 0.5, "omega_max_rad_s": 10.0} | options
    return identify(t_s, u, y, **kwargs)


def test_bad_time_grids():
    t_s, u, y = _grid()
    jittered = t_s.copy()
    jittered[100] += 0.3 * DT_S
    with pytest.raises(InputError, match="uniform step"):
        _call(jittered, u, y)
    with pytest.raises(InputError, match="uniform step"):
        _call(t_s[::-1], u, y)
    with pytest.raises(InputError, match="at least 16 samples"):
        _call(t_s[:10], u[:10], y[:10])
    with pytest.raises(InputError, match="same length"):
        _call(t_s, u, y[:-1])
    with pytest.raises(InputError, match="share one sample interval"):
        _call([t_s, 2 * t_s], [u, u], [y, y])
    with pytest.raises(InputError, match="t_s has 3 grids for 2 records"):
        _call([t_s, t_s, t_s], [u, u], [y, y])
    with pytest.raises(InputError, match="u has 2 records but y has 1"):
        _call(t_s, [u, u], y)
    with pytest.raises(InputError, match="1-D array"):
        _call(t_s, np.vstack((u, u)), y)


@pytest.mark.parametrize("name", ["t_s", "u", "y"])
def test_non_finite_values(name):
    arrays = dict(zip(("t_s", "u", "y"), _grid(), strict=True))
    arrays[name] = arrays[name].copy()
    arrays[name][42] = np.nan
    with pytest.raises(InputError, match=r"non-finite values \(first at index 42\)") as error:
        _call(arrays["t_s"], arrays["u"], arrays["y"])
    assert error.value.field == name


def test_bad_frequency_ranges():
    t_s, u, y = _grid()
    with pytest.raises(InputError, match=r"Nyquist = 314\.159 rad/s"):
        _call(t_s, u, y, omega_max_rad_s=400.0)
    with pytest.raises(InputError, match="omega_min < omega_max"):
        _call(t_s, u, y, omega_min_rad_s=12.0)
    with pytest.raises(InputError, match="must be > 0"):
        _call(t_s, u, y, omega_min_rad_s=0.0)
    with pytest.raises(InputError, match="finite number"):
        _call(t_s, u, y, omega_min_rad_s=float("nan"))


def test_record_too_short_for_lowest_frequency():
    t_s, u, y = _grid(60.0)
    needed_s = 4 * 2 * math.pi / 0.3
    with pytest.raises(InputError, match=f"at least {needed_s:.6g} s") as error:
        _call(t_s, u, y, omega_min_rad_s=0.3)
    assert "four periods of omega_min" in str(error.value)
    assert "lasts 60 s" in str(error.value)


def test_zero_input_or_output_energy():
    t_s, u, y = _grid()
    with pytest.raises(InputError, match="u has no energy after removing its linear trend"):
        _call(t_s, np.zeros_like(u), y)
    with pytest.raises(InputError, match="u has no energy after removing its linear trend"):
        _call(t_s, 3.0 + 0.5 * t_s, y)
    with pytest.raises(InputError, match="u has no energy after removing its mean"):
        _call(t_s, np.full_like(u, 2.0), y, detrend="constant")
    with pytest.raises(InputError, match="record 1: y has no energy"):
        _call([t_s, t_s], [u, u], [y, np.zeros_like(y)])


def test_bad_windows_and_options():
    t_s, u, y = _grid()
    with pytest.raises(InputError, match=r"two periods of omega_min = 0.5 rad/s: at least 25.13"):
        _call(t_s, u, y, window_lengths_s=[10.0, 20.0])
    with pytest.raises(InputError, match="does not fit twice in the shortest record"):
        _call(t_s, u, y, window_lengths_s=[30.0, 60.0])
    with pytest.raises(InputError, match="never used"):
        _call(t_s, u, y, window_lengths_s=[0.5, 30.0])
    with pytest.raises(InputError, match="finite and > 0"):
        _call(t_s, u, y, window_lengths_s=[-1.0, 30.0])
    with pytest.raises(InputError, match="overlap"):
        _call(t_s, u, y, overlap=1.0)
    with pytest.raises(InputError, match="n_omega"):
        _call(t_s, u, y, n_omega=1)
    with pytest.raises(InputError, match="0 < value < 1"):
        _call(t_s, u, y, coherence_min=1.0)
    with pytest.raises(InputError, match="detrend must be one of"):
        _call(t_s, u, y, detrend="quadratic")
    result = _call(t_s, u, y, window_lengths_s=[30.0, 15.0, 30.0])
    assert result.window_lengths_s == pytest.approx((15.0, 30.0))
    with pytest.raises(InputError, match="omega_list"):
        check_band(result, [float("nan")])


def test_coherent_band_is_the_longest_coherent_run_lowest_on_a_tie():
    from hqcert.metrics.identification import coherent_band

    omega = np.arange(1.0, 11.0)
    gamma2 = np.array([0.7, 0.7, 0.2, 0.9, 0.9, 0.9, 0.1, 0.8, 0.8, 0.8])
    assert coherent_band(omega, gamma2, 0.6) == ((4.0, 6.0), None, 3)  # tie: the lower run
    assert coherent_band(omega, gamma2, 0.85) == ((4.0, 6.0), None, 3)
    band, reason, start = coherent_band(omega, gamma2, 0.95)
    assert band is None and start == 0 and "highest 0.9" in reason
