"""Wind in the nonlinear and linear models, and the metrics under disturbance."""

import numpy as np
import pytest
from scipy.optimize import brentq, minimize_scalar
from scipy.spatial.transform import Rotation

from hqcert.dynamics.failures import AddedDelay, apply_failure
from hqcert.dynamics.linearize import WIND_INPUTS, linearize_closed_loop
from hqcert.dynamics.simulate import simulate
from hqcert.dynamics.trim import TrimCondition, trim
from hqcert.dynamics.turbulence import level_filter, turbulence_record
from hqcert.dynamics.vehicle import build_vehicle, rigid_body_derivative, total_loads
from hqcert.dynamics.wind import (
    ConstantWind,
    SampledWind,
    SteadyWind,
    in_steady_wind,
    ned_to_body,
)
from hqcert.errors import InputError
from hqcert.metrics.disturbance import (
    attitude_disturbance_rejection,
    control_margin,
    disturbance_rejection,
    excursion_statistics,
    sensor_sensitivity,
    simulation_control_margin,
    simulation_excursions,
)
from hqcert.model.linear import InternalDelay, LinearModel, Signal

HALF_POWER = 10 ** (-3.0 / 10.0)  # |S|^2 at -3 dB


@pytest.fixture(scope="module")
def hover(reference_aircraft):
    return trim(reference_aircraft, TrimCondition())


# ----------------------------------------------------------------------------- DRB / DRP
def test_drb_of_an_integrator_loop_is_its_closed_form():
    k = 3.0  # L = K/s: |S|^2 = w^2 / (w^2 + K^2)
    result = disturbance_rejection(lambda w: k / (1j * w), loop=True, band_rad_s=(0.01, 1000.0))
    assert result.drb_rad_s == pytest.approx(k * np.sqrt(HALF_POWER / (1 - HALF_POWER)), rel=1e-10)
    assert result.drp_at_band_edge and -0.01 < result.drp_db < 0.0  # tends to 0 dB, no peak
    assert result.reason is None and "no DRB/DRP boundary" in result.criteria_note


def test_drb_and_drp_of_a_delayed_integrator_loop():
    k, tau = 2.0, 0.1  # L = K e^(-tau s) / s: |S|^2 = w^2 / (w^2 + K^2 - 2 w K sin(w tau))
    result = disturbance_rejection(lambda w: k / (1j * w), loop=True, delay_s=tau)

    def s2(w):
        return w**2 / (w**2 + k**2 - 2 * w * k * np.sin(w * tau))

    drb = brentq(lambda w: s2(w) - HALF_POWER, 0.1, 5.0, xtol=1e-14)
    assert result.drb_rad_s == pytest.approx(drb, rel=1e-9)
    peak = minimize_scalar(
        lambda w: -s2(w), bounds=(2.0, 20.0), method="bounded", options={"xatol": 1e-10}
    )
    assert result.drp_frequency_rad_s == pytest.approx(peak.x, rel=1e-4)
    assert result.drp_db == pytest.approx(10 * np.log10(-peak.fun), abs=1e-8)
    assert not result.drp_at_band_edge and result.drp_db > 0.0
    # the delay lowers the DRB below the undelayed loop's
    assert result.drb_rad_s < k * np.sqrt(HALF_POWER / (1 - HALF_POWER))


def test_drb_undefined_says_why():
    low = disturbance_rejection(lambda w: 0.001 / (1j * w), loop=True, band_rad_s=(1.0, 10.0))
    assert low.drb_rad_s is None and "bottom of the band" in low.reason
    high = disturbance_rejection(lambda w: 1e6 / (1j * w), loop=True, band_rad_s=(1.0, 10.0))
    assert high.drb_rad_s is None and "above the band" in high.reason
    with pytest.raises(InputError, match="band_rad_s"):
        disturbance_rejection(lambda w: w, band_rad_s=(1.0, 0.5))


def test_sensitivity_at_the_sensors_of_a_delayed_attitude_loop():
    """1/(I s^2) with PD feedback of delayed attitude and rate: S = 1 / (1 + L) exactly."""
    inertia, k_att, k_rate, tau = 0.8, 20.0, 5.0, 0.015
    # states q, theta; inputs: one dummy, then the delayed theta and q; outputs theta, z
    a = np.array([[0.0, 0.0], [1.0, 0.0]])
    b = np.array([[0.0, -k_att / inertia, -k_rate / inertia], [0.0, 0.0, 0.0]])
    c = np.array([[0.0, 1.0], [0.0, 1.0], [1.0, 0.0]])
    model = LinearModel(
        "pd loop",
        a,
        b,
        c,
        np.zeros((3, 3)),
        (Signal("q", "rad/s"), Signal("theta", "rad")),
        (Signal("d_lon"),),
        (Signal("theta", "rad"),),
        (InternalDelay("sensor:theta", tau), InternalDelay("sensor:q", tau)),
    )
    omega = np.geomspace(0.1, 100.0, 50)
    s = 1j * omega
    loop = (k_att + k_rate * s) * np.exp(-tau * s) / (inertia * s**2)
    np.testing.assert_allclose(
        sensor_sensitivity(model, "sensor:theta", "sensor:q")(omega), 1 / (1 + loop), rtol=1e-10
    )
    result = attitude_disturbance_rejection(model, "pitch")
    closed_form = disturbance_rejection(
        lambda w: (k_att + k_rate * 1j * w) / (inertia * (1j * w) ** 2), loop=True, delay_s=tau
    )
    assert result.drb_rad_s == pytest.approx(closed_form.drb_rad_s, rel=1e-10)
    assert result.drp_db == pytest.approx(closed_form.drp_db, abs=1e-9)


def test_reference_hover_drb_and_a_delay_failure_worsens_it(reference_aircraft, hover):
    model = linearize_closed_loop(reference_aircraft, hover)
    pitch = attitude_disturbance_rejection(model, "pitch")
    roll = attitude_disturbance_rejection(model, "roll")
    for result in (pitch, roll):
        assert result.reason is None
        assert 1.0 < result.drb_rad_s < 10.0 and 0.0 < result.drp_db < 10.0
    slow = apply_failure(
        reference_aircraft,
        AddedDelay(
            id="d", description="", probability_class="probable", kind="added_delay", delay_s=0.03
        ),
    )
    delayed = attitude_disturbance_rejection(
        linearize_closed_loop(slow, trim(slow, TrimCondition())), "pitch"
    )
    assert delayed.drp_db > pitch.drp_db + 0.5


# ----------------------------------------------------------------------------- wind in the model
def test_a_steady_wind_equals_the_same_air_relative_motion(reference_aircraft):
    """Zero ground speed in a wind gives the loads of flying at minus the wind (independent
    rotation from scipy)."""
    vehicle = build_vehicle(reference_aircraft)
    x = np.zeros(vehicle.n_states)
    x[vehicle.rotor_slice] = 1500.0
    x[3:6] = [0.05, -0.02, 0.03]
    phi, theta, psi = np.radians([8.0, -5.0, 30.0])
    x[6:9] = phi, theta, psi
    wind = SteadyWind(speed_m_s=6.0, from_deg=10.0, up_m_s=0.5)
    wind_ned = np.array([-6.0 * np.cos(np.radians(10.0)), -6.0 * np.sin(np.radians(10.0)), -0.5])
    body_from_ned = Rotation.from_euler("ZYX", [psi, theta, phi]).as_matrix().T
    air_relative = x.copy()
    air_relative[0:3] = -body_from_ned @ wind_ned  # ground speed zero
    omega_dot = np.zeros((1, vehicle.n_rotors))
    in_wind = total_loads(vehicle, x[None], omega_dot, wind.air_motion(0.0, x[None]))
    calm = total_loads(vehicle, air_relative[None], omega_dot)
    np.testing.assert_allclose(in_wind.force_n, calm.force_n, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(in_wind.moment_nm, calm.moment_nm, rtol=1e-12, atol=1e-12)
    assert in_wind.airspeed_m_s[0] == pytest.approx(np.linalg.norm(wind_ned))
    np.testing.assert_allclose(ned_to_body(x[None], wind_ned[None])[0], body_from_ned @ wind_ned)


@pytest.mark.slow
def test_trim_holds_position_in_a_headwind(reference_aircraft):
    """Trimmed at 6 m/s airspeed, the aircraft holds its ground position in a 6 m/s headwind."""
    result = trim(reference_aircraft, TrimCondition(speed_m_s=6.0))
    wind = SteadyWind(speed_m_s=6.0, from_deg=0.0)  # heading north, wind from the north
    in_wind = in_steady_wind(result, wind)
    x_ground = in_wind.point.x_vehicle
    np.testing.assert_allclose(x_ground[0:3], 0.0, atol=1e-12)  # no motion over the ground
    vehicle = build_vehicle(reference_aircraft)
    air = wind.air_motion(0.0, x_ground[None])
    loads = total_loads(vehicle, x_ground[None], np.zeros((1, vehicle.n_rotors)), air)
    rates = rigid_body_derivative(vehicle, x_ground[None], loads.force_n, loads.moment_nm)[0]
    np.testing.assert_allclose(rates[:6], 0.0, atol=1e-8)
    np.testing.assert_allclose(rates[9:12], 0.0, atol=1e-12)
    # the closed loop flown in the wind from the ground-relative trim stays put
    t = np.arange(0.0, 1.0 + 1e-9, 0.005)
    sim = simulate(reference_aircraft, in_wind, t, np.zeros((t.size, 5)), wind=wind)
    drift = sim.history.x[0, :, : x_ground.size] - x_ground
    assert np.max(np.abs(drift)) < 1e-6
    assert sim.dataframe()["airspeed_m_s"].to_numpy() == pytest.approx(6.0, abs=1e-6)
    # without the wind the same state falls out of trim
    calm = simulate(reference_aircraft, in_wind, t, np.zeros((t.size, 5))).history.x[0]
    assert np.max(np.abs(calm[:, : x_ground.size] - x_ground)) > 1e-3


def test_no_wind_and_a_zero_wind_give_identical_simulations(reference_aircraft, hover):
    t = np.arange(0.0, 0.5 + 1e-9, 0.005)
    pilot = {"d_lon": np.where((t > 0.1) & (t < 0.3), 5.0, 0.0)}
    calm = simulate(reference_aircraft, hover, t, pilot).history.x
    zero = simulate(
        reference_aircraft, hover, t, pilot, wind=ConstantWind(np.zeros(3), np.zeros(3))
    ).history.x
    np.testing.assert_array_equal(calm, zero)


def test_linear_wind_inputs_are_minus_the_velocity_derivatives(reference_aircraft, hover):
    model = linearize_closed_loop(reference_aircraft, hover, wind_inputs=True)
    assert model.input_names[-6:] == [n for n, _ in WIND_INPUTS]
    index = {n: i for i, n in enumerate(model.state_names)}
    rows = [index[n] for n in ("u", "v", "w", "p", "q", "r")]
    for axis in ("u", "v", "w", "p", "q", "r"):
        b = model.B[rows, model.input_index(f"{axis}_wind")]
        a = model.A[rows, index[axis]]
        np.testing.assert_allclose(b, -a, rtol=1e-6, atol=1e-9 * np.abs(a).max())
    # the wind moves no kinematics and no sensor: position rows see no wind
    assert np.all(model.B[index["x_n"], model.input_index("u_wind")] == 0.0)
    plain = linearize_closed_loop(reference_aircraft, hover)
    np.testing.assert_array_equal(plain.A, model.A)
    assert plain.input_names == model.input_names[:5]


# ----------------------------------------------------------------------------- record metrics
def test_excursions_and_control_margin_of_known_records():
    t = np.linspace(0.0, 10.0, 10001)
    x = np.zeros((2, t.size, 12))
    x[0, :, 6] = np.radians(2.0) * np.sin(2 * np.pi * t)  # phi: 2 deg amplitude
    x[1, :, 11] = -0.5  # 0.5 m above the trim
    stats = excursion_statistics(t, x, np.zeros(12))
    assert stats.rms_phi_deg[0] == pytest.approx(2.0 / np.sqrt(2), rel=1e-4)
    assert stats.peak_phi_deg[0] == pytest.approx(2.0, rel=1e-6)
    assert stats.rms_height_m[1] == pytest.approx(0.5) and stats.rms_phi_deg[1] == 0.0
    omega = np.full((1, t.size, 2), 1000.0)
    command = omega.copy()
    command[0, : t.size // 4, 1] = 2000.0  # a quarter of the time at omega_max
    omega[0, 5000, 0] = 1900.0
    margin = control_margin(
        t,
        omega,
        command,
        np.array([300.0, 300.0]),
        np.array([2000.0, 2000.0]),
        rotor_names=["a", "b"],
    )
    assert margin.saturation_fraction[0] == pytest.approx(0.25, abs=1e-3)
    assert margin.min_headroom_pct[0] == pytest.approx(5.0)
    assert margin.limiting_rotor == ("a",)
    assert margin.min_floor_margin_pct[0] == pytest.approx(35.0)


@pytest.mark.slow
def test_turbulence_record_flown_by_the_reference_vehicle(reference_aircraft, hover):
    records = [
        turbulence_record(
            level_filter(level, height_agl_m=10.0, airspeed_m_s=0.0, span_m=3.0),
            duration_s=2.0,
            dt_s=0.005,
            seed=3,
        )
        for level in ("light", "severe")
    ]
    wind = SampledWind(
        records[0].t_s,
        np.concatenate([r.velocity_m_s for r in records]),
        np.concatenate([r.rates_rad_s for r in records]),
    )
    t = records[0].t_s
    sim = simulate(reference_aircraft, hover, t, np.zeros((t.size, 5)), n_samples=2, wind=wind)
    stats = simulation_excursions(sim)
    margin = simulation_control_margin(sim)
    # the same noise streams, three times the intensity: larger excursions, less margin
    assert 0.0 < stats.rms_phi_deg[0] < stats.rms_phi_deg[1]
    assert 0.0 < stats.rms_theta_deg[0] < stats.rms_theta_deg[1]
    assert margin.min_headroom_pct[1] < margin.min_headroom_pct[0]
    assert margin.saturation_fraction[0] == 0.0
    # the record must cover the simulated time
    with pytest.raises(InputError, match="wind record covers"):
        simulate(
            reference_aircraft,
            hover,
            np.arange(0.0, 3.0, 0.005),
            np.zeros((600, 5)),
            n_samples=2,
            wind=wind,
        )


@pytest.mark.parametrize("shared", [True, False])
def test_sampled_wind_at_one_time_is_the_linear_interpolation_of_its_record(shared):
    """The integrator's scalar-time path against the grid interpolation of the record (closed
    form: linear between samples), and bit for bit against the array-time path."""
    t = np.linspace(0.0, 2.0, 9)
    rng = np.random.default_rng(3)
    n_rec = 1 if shared else 4
    velocity, rates = rng.normal(size=(n_rec, 9, 3)), rng.normal(size=(n_rec, 9, 3))
    wind = SampledWind(t, velocity, rates)
    x = np.zeros((4, 12))
    for time_s in (0.0, 0.6, 1.125, 2.0):
        scalar = wind.air_motion(time_s, x)
        array = wind.air_motion(np.full(4, time_s), x)
        np.testing.assert_array_equal(scalar.velocity_m_s, array.velocity_m_s)
        np.testing.assert_array_equal(scalar.rates_rad_s, array.rates_rad_s)
        for k in range(3):
            expected = [np.interp(time_s, t, velocity[i % n_rec, :, k]) for i in range(4)]
            np.testing.assert_allclose(scalar.velocity_m_s[:, k], expected, rtol=1e-12)
    with pytest.raises(InputError, match="wind record covers"):
        wind.air_motion(2.5, x)
    if not shared:
        with pytest.raises(InputError, match="4 samples for a batch of 3"):
            wind.air_motion(1.0, np.zeros((3, 12)))
