"""Turbulence, gusts and shear: spectra, variances, exact discretisation, seeding, data."""

import itertools

import numpy as np
import pytest
import yaml
from scipy.integrate import quad, quad_vec
from scipy.linalg import expm
from scipy.signal import welch

from hqcert.dynamics.turbulence import (
    load_disturbance_levels,
    low_altitude_turbulence,
    transport_speed_m_s,
    turbulence_filter,
    turbulence_record,
)
from hqcert.dynamics.wind import (
    FOOT_M,
    KNOT_M_S,
    ShearProfile,
    SteadyWind,
    mean_wind_speed_m_s,
    one_minus_cosine_gust,
)
from hqcert.errors import InputError

SPEED = 10.0  # transport speed [m/s]
SPAN = 3.0  # wing span [m]


@pytest.fixture(scope="module")
def intensity():
    return low_altitude_turbulence(10.0, 30.0 * KNOT_M_S)  # moderate, 10 m


def dryden(omega, sigma_u, sigma_w, l_u, l_w, v=SPEED, b=SPAN):
    """One-sided Dryden spectra u, v, w, p, q, r written out from MIL-F-8785C (rad/s)."""
    phi_u = sigma_u**2 * 2 * l_u / (np.pi * v) / (1 + (l_u * omega / v) ** 2)

    def lateral(s, length):
        x = (length * omega / v) ** 2
        return s**2 * length / (np.pi * v) * (1 + 3 * x) / (1 + x) ** 2

    phi_v, phi_w = lateral(sigma_u, l_u), lateral(sigma_w, l_w)
    # spatial Phi_p(Omega) = sigma_w^2 / L_w 0.8 (pi L_w / 4b)^(1/3) / (1 + (4 b Omega / pi)^2)
    big_omega = omega / v
    phi_p = (
        sigma_w**2
        / l_w
        * 0.8
        * (np.pi * l_w / (4 * b)) ** (1 / 3)
        / (1 + (4 * b * big_omega / np.pi) ** 2)
        / v
    )
    phi_q = (omega / v) ** 2 / (1 + (4 * b * omega / (np.pi * v)) ** 2) * phi_w
    phi_r = (omega / v) ** 2 / (1 + (3 * b * omega / (np.pi * v)) ** 2) * phi_v
    return np.array([phi_u, phi_v, phi_w, phi_p, phi_q, phi_r])


def test_low_altitude_scale_lengths_and_intensities():
    w20 = 15.0 * KNOT_M_S
    i = low_altitude_turbulence(100.0 * FOOT_M, w20)
    base = 0.177 + 0.000823 * 100.0
    assert i.sigma_w_m_s == pytest.approx(0.1 * w20, rel=1e-12)
    assert i.sigma_u_m_s == pytest.approx(0.1 * w20 / base**0.4, rel=1e-12)
    assert i.sigma_v_m_s == i.sigma_u_m_s
    assert i.length_w_m == pytest.approx(100.0 * FOOT_M, rel=1e-12)
    assert i.length_u_m == pytest.approx(100.0 / base**1.2 * FOOT_M, rel=1e-12)
    # below 10 ft the 10 ft values are used; above 1000 ft the model does not apply
    low = low_altitude_turbulence(0.5, w20)
    assert low.height_used_ft == 10.0
    assert low.length_w_m == pytest.approx(10.0 * FOOT_M)
    assert low.sigma_u_m_s == low_altitude_turbulence(10.0 * FOOT_M, w20).sigma_u_m_s
    with pytest.raises(InputError, match="1000 ft"):
        low_altitude_turbulence(400.0, w20)


def test_filters_reproduce_the_dryden_spectra_and_variances(intensity):
    f = turbulence_filter(intensity, transport_speed_m_s=SPEED, span_m=SPAN)
    i = intensity
    omega = np.geomspace(1e-3, 1e3, 61)
    expected = dryden(omega, i.sigma_u_m_s, i.sigma_w_m_s, i.length_u_m, i.length_w_m)
    np.testing.assert_allclose(f.psd(omega).T, expected, rtol=1e-9)
    # stationary variances against the integral of the analytic spectra
    for k, variance in enumerate(f.variances()):
        integral = quad(
            lambda w, k=k: dryden(w, i.sigma_u_m_s, i.sigma_w_m_s, i.length_u_m, i.length_w_m)[k],
            0,
            np.inf,
            limit=400,
        )[0]
        assert variance == pytest.approx(integral, rel=1e-6)
    assert f.variances()[0] == pytest.approx(i.sigma_u_m_s**2, rel=1e-9)
    assert f.variances()[2] == pytest.approx(i.sigma_w_m_s**2, rel=1e-9)


@pytest.mark.slow
def test_long_seeded_records_match_the_dryden_psd(intensity):
    f = turbulence_filter(intensity, transport_speed_m_s=SPEED, span_m=SPAN)
    dt = 0.05
    record = turbulence_record(f, duration_s=1200.0, dt_s=dt, seed=11, n_samples=32)
    y = record.components()  # (32, n_t, 6)
    freq_hz, pxx = welch(y, fs=1.0 / dt, nperseg=4096, axis=1)
    omega = 2 * np.pi * freq_hz[1:]
    estimate = pxx[:, 1:].mean(axis=0) / (2 * np.pi)  # one-sided per rad/s, (n_f, 6)
    i = intensity
    # the sampled process has the aliased spectrum sum_k Phi(|omega + k omega_s|); it matters
    # for q and r, whose spectra vanish like omega^2 at low frequency
    omega_s = 2 * np.pi / dt
    images = np.abs(omega[:, None] + omega_s * np.arange(-400, 401)[None, :])
    exact = dryden(images, i.sigma_u_m_s, i.sigma_w_m_s, i.length_u_m, i.length_w_m).sum(axis=-1).T
    # octave bands from 0.1 to 6.4 rad/s; a Welch average of K segments over n bins has a
    # relative standard error of about sqrt(2 / (K n)) (Hann neighbours correlated): allow 4 of it
    segments = 32 * ((y.shape[1] - 4096) // 2048 + 1)
    edges = 0.1 * 2.0 ** np.arange(7)
    for lo, hi in itertools.pairwise(edges):
        band = (omega >= lo) & (omega < hi)
        ratio = estimate[band].mean(axis=0) / exact[band].mean(axis=0)
        tolerance = 4.0 * np.sqrt(2.0 / (segments * band.sum()))
        np.testing.assert_allclose(ratio, 1.0, atol=tolerance, err_msg=f"{lo:g}-{hi:g} rad/s")
    # and the variances over all samples
    np.testing.assert_allclose(y.var(axis=(0, 1)) / f.variances(), 1.0, atol=0.05)


def test_exact_discretisation_keeps_variance_and_correlation_at_a_coarse_step(intensity):
    f = turbulence_filter(intensity, transport_speed_m_s=SPEED, span_m=SPAN)
    dt = 2.0  # twice the w time constant L_w / V, five times that of p
    record = turbulence_record(f, duration_s=400.0, dt_s=dt, seed=5, n_samples=400)
    y = record.components()
    np.testing.assert_allclose(y.var(axis=(0, 1)) / f.variances(), 1.0, atol=0.04)
    # Dryden u is first order: its correlation at one step is exp(-V dt / L_u)
    u = record.velocity_m_s[..., 0]
    lag1 = np.mean(u[:, 1:] * u[:, :-1]) / np.mean(u**2)
    assert lag1 == pytest.approx(np.exp(-SPEED * dt / intensity.length_u_m), abs=0.01)
    # a plain zero-order hold of white noise (variance W/dt per step) would be far off
    phi, q_d = f.discrete(dt)
    p = f.stationary_covariance()
    np.testing.assert_allclose(phi @ p @ phi.T + q_d, p, atol=1e-12 * np.abs(p).max())
    w = np.pi * f.B @ f.B.T
    direct = quad_vec(lambda s: expm(f.A * s) @ w @ expm(f.A * s).T, 0.0, 0.3)[0]
    np.testing.assert_allclose(f.discrete(0.3)[1], direct, atol=1e-9 * np.abs(direct).max())


def test_same_seed_same_record_and_independent_of_batch_size(intensity):
    f = turbulence_filter(intensity, transport_speed_m_s=SPEED, span_m=SPAN)

    def run(**kw):
        return turbulence_record(f, duration_s=5.0, dt_s=0.01, **kw).components()

    five = run(seed=7, n_samples=5)
    np.testing.assert_array_equal(five, run(seed=7, n_samples=5))
    np.testing.assert_array_equal(five[:3], run(seed=7, n_samples=3))
    np.testing.assert_array_equal(five[3:], run(seed=7, n_samples=2, first_sample=3))
    sequence = np.random.SeedSequence(7)
    np.testing.assert_array_equal(five, run(seed=sequence, n_samples=5))
    np.testing.assert_array_equal(five, run(seed=sequence, n_samples=5))  # not consumed
    other = run(seed=8, n_samples=5)
    assert np.max(np.abs(other - five)) > 0.1
    assert np.max(np.abs(five[0] - five[1])) > 0.1  # samples differ from each other
    with pytest.raises(InputError, match="seed"):
        run(seed=-1)


def test_fade_in_ramps_the_record_without_changing_it_afterwards(intensity):
    f = turbulence_filter(intensity, transport_speed_m_s=SPEED, span_m=SPAN)
    record = turbulence_record(f, duration_s=4.0, dt_s=0.01, seed=2, n_samples=2)
    faded = record.wind(fade_in_s=1.0)
    assert np.all(faded.velocity_m_s[:, 0] == 0.0) and np.all(faded.rates_rad_s[:, 0] == 0.0)
    after = record.t_s >= 1.0
    np.testing.assert_array_equal(faded.velocity_m_s[:, after], record.velocity_m_s[:, after])
    half = np.searchsorted(record.t_s, 0.5)
    np.testing.assert_allclose(faded.velocity_m_s[:, half], 0.5 * record.velocity_m_s[:, half])
    assert record.wind(rotational=False).rates_rad_s is None


def test_von_karman_rational_filters_follow_the_exact_spectra(intensity):
    f = turbulence_filter(intensity, transport_speed_m_s=SPEED, span_m=SPAN, form="von_karman")
    i = intensity
    omega = np.geomspace(1e-3, 1.0, 40) * SPEED / i.length_u_m * 10.0  # up to omega L_u / V = 10
    x = (1.339 * i.length_u_m * omega / SPEED) ** 2
    exact_u = i.sigma_u_m_s**2 * 2 * i.length_u_m / (np.pi * SPEED) / (1 + x) ** (5 / 6)
    exact_v = (
        i.sigma_v_m_s**2 * i.length_v_m / (np.pi * SPEED) * (1 + 8 / 3 * x) / (1 + x) ** (11 / 6)
    )
    psd = f.psd(omega)
    np.testing.assert_allclose(psd[:, 0] / exact_u, 1.0, atol=0.034)
    np.testing.assert_allclose(psd[:, 1] / exact_v, 1.0, atol=0.046)
    assert np.max(np.abs(psd[:, 0] / exact_u - 1.0)) > 0.02  # a fit, not the exact spectrum
    # the fits lose a few per cent of the variance in their faster high-frequency roll-off
    ratio = f.variances()[:3] / np.array([i.sigma_u_m_s, i.sigma_v_m_s, i.sigma_w_m_s]) ** 2
    assert np.all((ratio > 0.95) & (ratio < 1.0))


def test_one_minus_cosine_gust_shape():
    t = np.linspace(0.0, 4.0, 4001)
    v = one_minus_cosine_gust(
        t, amplitude_m_s=3.0, length_m=10.0, transport_speed_m_s=5.0, start_s=1.0
    )
    assert np.all(v[t < 1.0] == 0.0) and np.all(v[t > 3.0] == 0.0)
    assert v[np.searchsorted(t, 2.0)] == pytest.approx(3.0)  # peak half-way, x = d / 2
    np.testing.assert_allclose(v[1000:3001], v[1000:3001][::-1], atol=1e-12)  # symmetric
    assert np.trapezoid(v, t) == pytest.approx(3.0 * 10.0 / (2 * 5.0), rel=1e-6)
    ramp = one_minus_cosine_gust(
        t, amplitude_m_s=3.0, length_m=10.0, transport_speed_m_s=5.0, start_s=1.0, shape="ramp"
    )
    assert ramp[np.searchsorted(t, 2.0)] == pytest.approx(1.5)  # half way up at x = d / 2
    assert np.all(ramp[t >= 3.0] == pytest.approx(3.0))
    with pytest.raises(InputError, match="length_m"):
        one_minus_cosine_gust(t, amplitude_m_s=1.0, length_m=0.0, transport_speed_m_s=5.0)


def test_shear_profiles():
    w20 = 20.0
    log = ShearProfile()  # MIL-F-8785C log law, z0 = 0.15 ft
    assert mean_wind_speed_m_s(w20, 20 * FOOT_M, log) == pytest.approx(w20)
    h = 50 * FOOT_M
    expected = w20 * np.log(50 / 0.15) / np.log(20 / 0.15)
    assert mean_wind_speed_m_s(w20, h, log) == pytest.approx(expected, rel=1e-12)
    assert mean_wind_speed_m_s(w20, 0.1 * FOOT_M, log) == 0.0  # below z0
    power = ShearProfile(law="power", exponent=1 / 7)
    assert mean_wind_speed_m_s(w20, 2 * 20 * FOOT_M, power) == pytest.approx(w20 * 2 ** (1 / 7))
    # a steady wind with shear: a north wind at the aircraft's height, in body axes
    wind = SteadyWind(speed_m_s=w20, from_deg=0.0, shear=log, height_agl_m=20 * FOOT_M)
    x = np.zeros((2, 12))
    x[1, 11] = -(50 - 20) * FOOT_M  # 30 ft higher (z down)
    velocity = wind.air_motion(0.0, x).velocity_m_s
    np.testing.assert_allclose(velocity[:, 0], [-w20, -expected], rtol=1e-12)
    np.testing.assert_allclose(velocity[:, 1:], 0.0, atol=1e-12)


def test_disturbance_levels_are_data_with_their_status(tmp_path):
    levels = load_disturbance_levels()
    assert {k: v.w20_kt for k, v in levels.levels.items()} == {
        "light": 15,
        "moderate": 30,
        "severe": 45,
    }
    assert all(v.status == "illustrative" for v in levels.levels.values())
    assert "MOC VTOL.2135" in levels.note and "assumption" in levels.note
    assert levels.turbulence.sigma_w_over_w20 == 0.1
    # hover: turbulence carried by the mean wind at the height (log law, Category C)
    speed = transport_speed_m_s(0.0, 15 * KNOT_M_S, 10.0, levels.shear.profile())
    expected = 15 * KNOT_M_S * np.log(10 / FOOT_M / 0.15) / np.log(20 / 0.15)
    assert speed == pytest.approx(expected, rel=1e-12)
    assert transport_speed_m_s(30.0, 15 * KNOT_M_S, 10.0) == 30.0
    # bad data names the file and the field
    data = yaml.safe_load(levels_file().read_text())
    del data["levels"]["severe"]
    bad = tmp_path / "disturbances.yaml"
    bad.write_text(yaml.safe_dump(data))
    with pytest.raises(InputError, match=r"disturbances.yaml: levels: missing .*severe"):
        load_disturbance_levels(bad)
    data["levels"]["severe"] = {"w20_kt": -1, "source": "x", "status": "illustrative"}
    bad.write_text(yaml.safe_dump(data))
    with pytest.raises(InputError, match=r"levels.severe.w20_kt"):
        load_disturbance_levels(bad)


def levels_file():
    from hqcert.resources import data_dir

    return data_dir("requirements") / "disturbances.yaml"
