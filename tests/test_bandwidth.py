"""ADS-33E bandwidth and phase delay against closed-form responses."""

from __future__ import annotations

import json
import math

import control
import numpy as np
import pytest
from scipy.optimize import brentq

from hqcert.errors import InputError
from hqcert.metrics.bandwidth import BandwidthResult, bandwidth

GAIN_RATIO_6DB = 10.0 ** (6.0 / 20.0)
LOW, HIGH = 0.1, 100.0


def delay_over_s(gain: float, tau_s: float):
    """K e^(-τs) / s as a vectorised callable."""
    return lambda w: gain * np.exp(-1j * w * tau_s) / (1j * w)


def lag_over_s(gain: float, lag_s: float, tau_s: float):
    """K e^(-τs) / (s (Ts + 1)) as a vectorised callable."""
    return lambda w: gain * np.exp(-1j * w * tau_s) / (1j * w * (1j * w * lag_s + 1.0))


def acah(omega_n: float, zeta: float, tau_s: float):
    """ωn² e^(-τs) / (s² + 2ζωn s + ωn²) as a vectorised callable."""
    return lambda w: (
        omega_n**2
        * np.exp(-1j * w * tau_s)
        / ((1j * w) ** 2 + 2 * zeta * omega_n * 1j * w + omega_n**2)
    )


def lag_phase_deg(w, lag_s, tau_s):
    return -90.0 - math.degrees(math.atan(w * lag_s)) - math.degrees(w * tau_s)


def lag_gain_db(w, gain, lag_s):
    return 20.0 * math.log10(gain / (w * math.hypot(1.0, w * lag_s)))


def acah_phase_deg(w, omega_n, zeta, tau_s):
    return -math.degrees(math.atan2(2 * zeta * omega_n * w, omega_n**2 - w**2) + w * tau_s)


def acah_gain_db(w, omega_n, zeta):
    return 20.0 * math.log10(omega_n**2 / math.hypot(omega_n**2 - w**2, 2 * zeta * omega_n * w))


@pytest.mark.parametrize("method", ["two_point", "fit"])
@pytest.mark.parametrize("gain", [0.5, 2.0, 10.0])
@pytest.mark.parametrize("tau_s", [0.05, 0.1, 0.2, 0.4])
def test_pure_delay_integrator(gain, tau_s, method):
    result = bandwidth(delay_over_s(gain, tau_s), phase_delay_method=method)
    omega_180 = math.pi / (2 * tau_s)
    omega_phase = math.pi / (4 * tau_s)
    omega_gain = omega_180 / GAIN_RATIO_6DB
    assert result.omega_180_rad_s == pytest.approx(omega_180, rel=1e-12)
    assert result.omega_bw_phase_rad_s == pytest.approx(omega_phase, rel=1e-12)
    assert result.omega_bw_gain_rad_s == pytest.approx(omega_gain, rel=1e-12)
    assert result.tau_p_s == pytest.approx(tau_s / 2, rel=1e-12)
    assert result.omega_bw_rad_s == pytest.approx(min(omega_phase, omega_gain), rel=1e-12)
    assert result.limited_by == ("phase" if omega_phase <= omega_gain else "gain")
    assert result.phase_delay_method == method
    assert result.reason is None
    assert result.pio_susceptible is False


def test_first_order_lag_without_delay_has_only_phase_bandwidth():
    lag_s = 0.5
    result = bandwidth(control.tf([3.0], [lag_s, 1.0, 0.0]))
    assert result.omega_bw_phase_rad_s == pytest.approx(1.0 / lag_s, rel=1e-12)
    assert result.omega_180_rad_s is None
    assert result.omega_bw_gain_rad_s is None
    assert result.tau_p_s is None
    assert result.omega_bw_rad_s == result.omega_bw_phase_rad_s
    assert result.limited_by == "phase"
    assert "-180" in result.reason
    assert "gain bandwidth" in result.reason


@pytest.mark.parametrize(
    ("gain", "lag_s", "tau_s"), [(1.5, 0.2, 0.05), (4.0, 0.5, 0.1), (1.0, 0.05, 0.15)]
)
def test_lag_with_delay_matches_closed_form_roots(gain, lag_s, tau_s):
    omega_phase = brentq(lambda w: lag_phase_deg(w, lag_s, tau_s) + 135.0, LOW, HIGH, xtol=1e-14)
    omega_180 = brentq(lambda w: lag_phase_deg(w, lag_s, tau_s) + 180.0, LOW, HIGH, xtol=1e-14)
    target_db = lag_gain_db(omega_180, gain, lag_s) + 6.0
    omega_gain = brentq(lambda w: lag_gain_db(w, gain, lag_s) - target_db, LOW, omega_180)
    phase_2w180_deg = lag_phase_deg(2 * omega_180, lag_s, tau_s)
    tau_p = math.radians(-180.0 - phase_2w180_deg) / (2 * omega_180)

    result = bandwidth(lag_over_s(gain, lag_s, tau_s))
    assert result.omega_bw_phase_rad_s == pytest.approx(omega_phase, rel=1e-10)
    assert result.omega_180_rad_s == pytest.approx(omega_180, rel=1e-10)
    assert result.omega_bw_gain_rad_s == pytest.approx(omega_gain, rel=1e-10)
    assert result.tau_p_s == pytest.approx(tau_p, rel=1e-9)
    assert result.omega_bw_rad_s == pytest.approx(min(omega_phase, omega_gain), rel=1e-10)
    assert result.limited_by == ("phase" if omega_phase < omega_gain else "gain")

    omega = np.linspace(omega_180, 2 * omega_180, 20001)
    phase_rad = np.radians([lag_phase_deg(w, lag_s, tau_s) for w in omega])
    fit_tau_p = -np.polyfit(omega, phase_rad, 1)[0] / 2
    fitted = bandwidth(lag_over_s(gain, lag_s, tau_s), phase_delay_method="fit")
    assert fitted.tau_p_s == pytest.approx(fit_tau_p, rel=1e-4)


def test_continuous_phase_on_grid_matches_closed_form():
    gain, lag_s, tau_s = 1.0, 0.05, 0.15
    result = bandwidth(lag_over_s(gain, lag_s, tau_s), n_grid=3000)
    expected_deg = [lag_phase_deg(w, lag_s, tau_s) for w in result.omega_rad_s]
    expected_db = [lag_gain_db(w, gain, lag_s) for w in result.omega_rad_s]
    assert result.omega_rad_s.size == 3000
    assert result.omega_rad_s[0] == pytest.approx(LOW)
    assert result.omega_rad_s[-1] == pytest.approx(HIGH)
    np.testing.assert_allclose(result.phase_deg, expected_deg, rtol=0, atol=1e-9)
    np.testing.assert_allclose(result.gain_db, expected_db, rtol=0, atol=1e-9)


def test_rate_response_limited_by_gain():
    # K / (s (s²/ωa² + 2ζ s/ωa + 1)): phase -180 deg exactly at ωa, a resonant gain peak there.
    gain, omega_a, zeta = 3.0, 10.0, 0.2

    def gain_db(w):
        x = w / omega_a
        return 20.0 * math.log10(gain / (w * math.hypot(1.0 - x**2, 2 * zeta * x)))

    omega_phase = omega_a * (math.sqrt(zeta**2 + 1.0) - zeta)
    target_db = gain_db(omega_a) + 6.0
    omega_gain = brentq(lambda w: gain_db(w) - target_db, LOW, 0.5 * omega_a, xtol=1e-14)
    phase_2w180_rad = -math.pi / 2 - math.atan2(4 * zeta, -3.0)
    tau_p = (-math.pi - phase_2w180_rad) / (2 * omega_a)

    system = control.tf([gain], [1 / omega_a**2, 2 * zeta / omega_a, 1.0, 0.0])
    result = bandwidth(system)
    assert result.omega_180_rad_s == pytest.approx(omega_a, rel=1e-12)
    assert result.omega_bw_phase_rad_s == pytest.approx(omega_phase, rel=1e-12)
    assert result.omega_bw_gain_rad_s == pytest.approx(omega_gain, rel=1e-10)
    assert result.omega_bw_rad_s == pytest.approx(omega_gain, rel=1e-10)
    assert result.limited_by == "gain"
    assert result.tau_p_s == pytest.approx(tau_p, rel=1e-10)


@pytest.mark.parametrize(
    ("omega_n", "zeta", "tau_s", "pio"),
    [
        (4.0, 0.75, 0.1, False),
        (4.0, 1.0, 0.1, False),
        (4.0, 0.75, 0.2, True),
        (4.0, 1.0, 0.3, True),
    ],
)
def test_acah_matches_closed_form_roots(omega_n, zeta, tau_s, pio):
    def phase(w):
        return acah_phase_deg(w, omega_n, zeta, tau_s)

    omega_phase = brentq(lambda w: phase(w) + 135.0, LOW, HIGH, xtol=1e-14)
    omega_180 = brentq(lambda w: phase(w) + 180.0, LOW, HIGH, xtol=1e-14)
    target_db = acah_gain_db(omega_180, omega_n, zeta) + 6.0
    omega_gain = brentq(lambda w: acah_gain_db(w, omega_n, zeta) - target_db, LOW, omega_180)
    tau_p = math.radians(-180.0 - phase(2 * omega_180)) / (2 * omega_180)

    result = bandwidth(acah(omega_n, zeta, tau_s), response_type="acah")
    assert result.response_type == "acah"
    assert result.phase_deg[0] == pytest.approx(phase(LOW), abs=1e-9)
    assert result.omega_bw_phase_rad_s == pytest.approx(omega_phase, rel=1e-10)
    assert result.omega_180_rad_s == pytest.approx(omega_180, rel=1e-10)
    assert result.omega_bw_gain_rad_s == pytest.approx(omega_gain, rel=1e-10)
    assert result.tau_p_s == pytest.approx(tau_p, rel=1e-9)
    assert result.omega_bw_rad_s == result.omega_bw_phase_rad_s
    assert result.limited_by == "phase"
    assert (omega_gain < omega_phase) is pio
    assert result.pio_susceptible is pio


def test_acah_gain_bandwidth_undefined_is_not_pio():
    omega_n, zeta, tau_s = 4.0, 0.5, 0.2
    omega_180 = brentq(lambda w: acah_phase_deg(w, omega_n, zeta, tau_s) + 180.0, LOW, HIGH)
    peak_db = acah_gain_db(omega_n * math.sqrt(1 - 2 * zeta**2), omega_n, zeta)
    assert peak_db < acah_gain_db(omega_180, omega_n, zeta) + 6.0  # 6 dB never reached

    result = bandwidth(acah(omega_n, zeta, tau_s), response_type="acah")
    assert result.omega_180_rad_s == pytest.approx(omega_180, rel=1e-10)
    assert result.omega_bw_gain_rad_s is None
    assert result.pio_susceptible is False
    assert result.omega_bw_rad_s == result.omega_bw_phase_rad_s
    assert "6 dB" in result.reason


def test_transfer_function_state_space_and_callable_agree():
    gain, lag_s, tau_s = 2.0, 0.3, 0.08
    tf = control.tf([gain], [lag_s, 1.0, 0.0])
    results = [
        bandwidth(lag_over_s(gain, lag_s, tau_s)),
        bandwidth(tf, delay_s=tau_s),
        bandwidth(control.ss(tf), delay_s=tau_s),
        bandwidth(lag_over_s(gain, lag_s, 0.0), delay_s=tau_s),
    ]
    reference = results[0]
    for result in results[1:]:
        for key in ("omega_bw_rad_s", "omega_bw_phase_rad_s", "omega_bw_gain_rad_s"):
            assert getattr(result, key) == pytest.approx(getattr(reference, key), rel=1e-11)
        assert result.omega_180_rad_s == pytest.approx(reference.omega_180_rad_s, rel=1e-11)
        assert result.tau_p_s == pytest.approx(reference.tau_p_s, rel=1e-9)
        assert result.limited_by == reference.limited_by
        np.testing.assert_allclose(result.phase_deg, reference.phase_deg, rtol=0, atol=1e-9)
        np.testing.assert_allclose(result.gain_db, reference.gain_db, rtol=0, atol=1e-9)


def test_integrate_turns_rate_response_into_attitude_response():
    gain, tau_s = 3.0, 0.1
    attitude = bandwidth(delay_over_s(gain, tau_s))
    from_rate = bandwidth(lambda w: gain * np.exp(-1j * w * tau_s), integrate=True)
    from_tf = bandwidth(control.tf([gain], [1.0]), integrate=True, delay_s=tau_s)
    for result in (from_rate, from_tf):
        expected = attitude.to_dict()
        for key, value in result.to_dict().items():
            if isinstance(value, float):
                assert value == pytest.approx(expected[key], rel=1e-12), key
            else:
                assert value == expected[key], key
        np.testing.assert_allclose(result.phase_deg, attitude.phase_deg, rtol=0, atol=1e-9)


def test_low_frequency_phase_reference_selects_branch():
    gain, tau_s = 1.0, 0.1
    default = bandwidth(delay_over_s(gain, tau_s))
    shifted = bandwidth(delay_over_s(gain, tau_s), low_frequency_phase_deg=270.0)
    np.testing.assert_allclose(shifted.phase_deg, default.phase_deg + 360.0, rtol=0, atol=1e-9)
    expected = -90.0 - np.degrees(default.omega_rad_s * tau_s)
    np.testing.assert_allclose(default.phase_deg, expected, rtol=0, atol=1e-9)
    # the shifted phase 270 deg - ω τ reaches -135 deg at ω τ = 405 deg
    assert shifted.omega_bw_phase_rad_s == pytest.approx(math.radians(405.0) / tau_s, rel=1e-12)


def test_omega_180_above_band_is_undefined():
    tau_s = 0.01  # ω180 = 157 rad/s, ω_BW,phase = 78.5 rad/s
    result = bandwidth(delay_over_s(1.0, tau_s))
    assert result.omega_180_rad_s is None
    assert result.omega_bw_gain_rad_s is None
    assert result.tau_p_s is None
    assert result.omega_bw_phase_rad_s == pytest.approx(math.pi / (4 * tau_s), rel=1e-12)
    assert result.omega_bw_rad_s == result.omega_bw_phase_rad_s
    assert result.limited_by == "phase"
    assert "-180" in result.reason


def test_twice_omega_180_above_band_leaves_phase_delay_undefined():
    tau_s = 0.02  # ω180 = 78.5 rad/s
    result = bandwidth(delay_over_s(1.0, tau_s))
    assert result.omega_180_rad_s == pytest.approx(math.pi / (2 * tau_s), rel=1e-12)
    assert result.tau_p_s is None
    assert "phase delay undefined" in result.reason
    assert result.omega_bw_rad_s == pytest.approx(math.pi / (4 * tau_s), rel=1e-12)
    assert bandwidth(delay_over_s(1.0, tau_s), band_rad_s=(0.1, 200.0)).tau_p_s == pytest.approx(
        tau_s / 2, rel=1e-12
    )


def test_phase_bandwidth_above_band_is_undefined():
    result = bandwidth(delay_over_s(1.0, 0.005))  # ω_BW,phase = 157 rad/s
    assert result.omega_bw_phase_rad_s is None
    assert result.omega_bw_rad_s is None
    assert result.limited_by is None
    assert "-135" in result.reason


def test_crossings_below_band_are_undefined():
    # phase at 10 rad/s is already -204.6 deg: no crossing inside the band
    result = bandwidth(delay_over_s(1.0, 0.2), band_rad_s=(10.0, 100.0))
    assert result.omega_180_rad_s is None
    assert result.omega_bw_phase_rad_s is None
    assert result.omega_bw_rad_s is None
    assert result.limited_by is None


def test_gain_bandwidth_below_band_leaves_rate_bandwidth_undefined():
    system = control.tf([3.0], [1 / 100.0, 0.4 / 10.0, 1.0, 0.0])  # ω_BW,gain = 2.09 rad/s
    result = bandwidth(system, band_rad_s=(3.0, 100.0))
    assert result.omega_180_rad_s == pytest.approx(10.0, rel=1e-12)
    assert result.omega_bw_phase_rad_s is not None
    assert result.omega_bw_gain_rad_s is None
    assert result.omega_bw_rad_s is None
    assert result.limited_by is None
    assert "6 dB" in result.reason


def test_to_dict_is_json_without_arrays():
    result = bandwidth(delay_over_s(1.0, 0.1))
    assert isinstance(result, BandwidthResult)
    data = json.loads(json.dumps(result.to_dict()))
    assert set(data) == {
        "omega_bw_rad_s",
        "omega_bw_phase_rad_s",
        "omega_bw_gain_rad_s",
        "omega_180_rad_s",
        "tau_p_s",
        "limited_by",
        "reason",
        "response_type",
        "pio_susceptible",
        "phase_delay_method",
        "band_rad_s",
    }
    assert data["band_rad_s"] == [0.1, 100.0]
    assert data["tau_p_s"] == pytest.approx(0.05, rel=1e-12)


@pytest.mark.parametrize("delay_s", [-0.01, math.nan, math.inf, "soon", None])
def test_invalid_delay_raises(delay_s):
    with pytest.raises(InputError) as info:
        bandwidth(delay_over_s(1.0, 0.1), delay_s=delay_s)
    assert info.value.field == "delay_s"


@pytest.mark.parametrize(
    "band", [(0.0, 10.0), (-1.0, 10.0), (10.0, 1.0), (1.0, 1.0), (1.0, math.inf), (1.0,), None]
)
def test_invalid_band_raises(band):
    with pytest.raises(InputError) as info:
        bandwidth(delay_over_s(1.0, 0.1), band_rad_s=band)
    assert info.value.field == "band_rad_s"


def test_invalid_systems_and_options_raise():
    mimo = control.ss(-np.eye(2), np.eye(2), np.eye(2), np.zeros((2, 2)))
    with pytest.raises(InputError, match="SISO"):
        bandwidth(mimo)
    with pytest.raises(InputError, match="continuous-time"):
        bandwidth(control.tf([1.0], [1.0, -0.5], 0.01))
    with pytest.raises(InputError):
        bandwidth("not a response")
    with pytest.raises(InputError):
        bandwidth(delay_over_s(1.0, 0.1), response_type="attitude")
    with pytest.raises(InputError):
        bandwidth(delay_over_s(1.0, 0.1), phase_delay_method="slope")
    with pytest.raises(InputError):
        bandwidth(delay_over_s(1.0, 0.1), n_grid=1)
    with pytest.raises(InputError, match="finite and nonzero"):
        bandwidth(lambda w: np.zeros_like(w, dtype=complex))
    with pytest.raises(InputError, match="increase n_grid"):
        bandwidth(delay_over_s(1.0, 5.0), n_grid=100)


def _random_attitude_response(rng):
    """A random stable rational attitude response with an exact delay (rate or ACAH shape)."""
    poles = -rng.uniform(0.5, 20.0, size=rng.integers(1, 4))
    wn, zeta = rng.uniform(2.0, 15.0), rng.uniform(0.2, 0.9)
    den = np.polymul(np.poly(poles), [1.0, 2 * zeta * wn, wn**2])
    num = [rng.uniform(0.5, 5.0) * np.prod(-poles) * wn**2]
    acah = bool(rng.integers(2))
    if not acah:
        den = np.polymul(den, [1.0, 0.0])
    return control.tf(num, den), float(rng.uniform(0.0, 0.15)), "acah" if acah else "rate"


@pytest.mark.parametrize("method", ["two_point", "fit"])
def test_engine_equals_the_scalar_root_finding_oracle(method):
    """The batched engine (one sample) against per-crossing brentq: 40 random responses."""
    from oracle_bandwidth import oracle_bandwidth

    rng = np.random.default_rng(13)
    for _ in range(40):
        system, delay_s, kind = _random_attitude_response(rng)

        def response(omega, system=system, delay_s=delay_s):
            return np.asarray(system(1j * omega)).reshape(omega.shape) * np.exp(
                -1j * omega * delay_s
            )

        got = bandwidth(
            system, response_type=kind, delay_s=delay_s, n_grid=400, phase_delay_method=method
        )
        expected = oracle_bandwidth(response, kind, n_grid=400, phase_delay_method=method)
        for key, value in expected.items():
            if isinstance(value, float):
                assert getattr(got, key) == pytest.approx(value, rel=1e-10), (key, system)
            else:
                assert getattr(got, key) == value, (key, system)
