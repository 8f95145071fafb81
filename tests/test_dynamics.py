"""Nonlinear vehicle: kinematics, trim, linearisation, simulation, against independent truth."""

import dataclasses

import numpy as np
import pytest
import yaml

from hqcert.dynamics.atmosphere import GRAVITY_M_S2
from hqcert.dynamics.closed_loop import allocate
from hqcert.dynamics.integrate import simulate_rk4
from hqcert.dynamics.linearize import jacobians, linearize_bare_airframe, linearize_closed_loop
from hqcert.dynamics.simulate import simulate
from hqcert.dynamics.trim import TrimCondition, trim
from hqcert.dynamics.vehicle import build_vehicle, rigid_body_derivative
from hqcert.errors import AnalysisError
from hqcert.model.load import load_model
from oracle_hover import hover_linear_model


class RigidBody:
    """Rigid body under a constant body-axis load (no delays): a kinematics test system."""

    def __init__(self, vehicle, force_n, moment_nm, gravity=True):
        self.vehicle = vehicle
        self.force = np.asarray(force_n, float)
        self.moment = np.asarray(moment_nm, float)
        self.gravity = gravity
        self.n_states, self.n_inputs, self.n_delays = 12, 1, 0
        self.delays_s = np.zeros(0)

    def derivative(self, t, x, u, w):
        force = np.broadcast_to(self.force, (x.shape[0], 3)).copy()
        if not self.gravity:  # cancel gravity exactly
            th, ph = x[:, 7], x[:, 6]
            g_body = GRAVITY_M_S2 * np.stack(
                [-np.sin(th), np.sin(ph) * np.cos(th), np.cos(ph) * np.cos(th)], axis=1
            )
            force -= self.vehicle.mass_kg[:, None] * g_body
        moment = np.broadcast_to(self.moment, (x.shape[0], 3))
        return rigid_body_derivative(self.vehicle, x, force, moment)

    def delay_inputs(self, t, x, u, w):
        return np.zeros((x.shape[0], 0))


def _run(system, x0, t_end=2.0, dt=0.001):
    t = np.arange(0.0, t_end + dt / 2, dt)
    history = simulate_rk4(system, np.atleast_2d(x0), np.zeros((1, 0)), t, np.zeros((t.size, 1)))
    return t, history.x[0]


@pytest.fixture(scope="module")
def vehicle(reference_aircraft):
    return build_vehicle(reference_aircraft)


def test_free_fall_from_a_pitched_attitude(vehicle):
    x0 = np.zeros(12)
    x0[7] = np.radians(30.0)  # pitched up: gravity has a body-x component
    x0[0] = 3.0  # moving forward along the body axis
    t, x = _run(RigidBody(vehicle, [0, 0, 0], [0, 0, 0]), x0)
    # NED position: x_n = 3 cos(30) t, z_d = -3 sin(30) t + g t^2 / 2
    np.testing.assert_allclose(x[:, 9], 3.0 * np.cos(np.radians(30)) * t, atol=1e-9)
    np.testing.assert_allclose(x[:, 11], -3.0 * 0.5 * t + 0.5 * GRAVITY_M_S2 * t**2, atol=1e-9)
    np.testing.assert_allclose(x[:, 7], np.radians(30.0), atol=1e-12)


def test_pure_rotation_under_constant_pitch_moment(vehicle):
    moment = 0.5  # N m about y, gravity cancelled: theta = M t^2 / (2 Iyy)
    iyy = vehicle.inertia_kg_m2[0, 1, 1]
    t, x = _run(RigidBody(vehicle, [0, 0, 0], [0, moment, 0], gravity=False), np.zeros(12), 1.0)
    np.testing.assert_allclose(x[:, 4], moment / iyy * t, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(x[:, 7], moment / iyy * t**2 / 2, rtol=1e-9, atol=1e-12)


def test_torque_free_spin_about_the_intermediate_principal_axis_stays_put(vehicle):
    # a spin about a principal axis is an exact solution of Euler's equations: q constant
    x0 = np.zeros(12)
    x0[4] = 0.3
    t, x = _run(RigidBody(vehicle, [0, 0, 0], [0, 0, 0], gravity=False), x0, 2.0)
    np.testing.assert_allclose(x[:, 4], 0.3, atol=1e-9)
    np.testing.assert_allclose(x[:, 7], 0.3 * t, atol=1e-9)


def test_hover_trim_balances_weight_per_rotor(reference_aircraft):
    result = trim(reference_aircraft, TrimCondition())
    np.testing.assert_allclose(result.rotor_thrust_n, 7.1 * GRAVITY_M_S2 / 8, rtol=1e-9)
    assert result.theta_deg == pytest.approx(0.0, abs=1e-9)
    assert max(abs(v) for v in result.residuals.values()) < 1e-9


def test_interference_changes_trim_throttle_like_the_reference_study(reference_aircraft):
    """6 m/s, level: rows 1 and 3 lower, rows 2 and 4 higher (paper: about -3 % and +5 %)."""
    off = trim(reference_aircraft, TrimCondition(speed_m_s=6.0, interference=False))
    on = trim(reference_aircraft, TrimCondition(speed_m_s=6.0, interference=True))
    change = dict(zip(on.rotor_names, on.rotor_throttle_pct - off.rotor_throttle_pct, strict=True))
    for name, value in change.items():
        if name[1] in "13":
            assert -4.5 < value < -1.5, (name, value)
        else:
            assert 3.0 < value < 8.0, (name, value)
    # the same finding in the paper's unit, 0.22 N of thrust per 1 % throttle
    thrust = (on.rotor_thrust_n - off.rotor_thrust_n) / 0.22
    assert np.all(thrust[[0, 1, 4, 5]] < 0) and np.all(thrust[[2, 3, 6, 7]] > 5.0)


@pytest.mark.slow
def test_level_turn_flies_the_analytic_circle(reference_aircraft):
    speed, turn_deg_s = 4.0, 10.0
    result = trim(reference_aircraft, TrimCondition(speed_m_s=speed, turn_rate_deg_s=turn_deg_s))
    t = np.arange(0.0, 6.0, 0.005)
    sim = simulate(reference_aircraft, result, t, {})
    x = sim.history.x[0]
    turn = np.radians(turn_deg_s)
    np.testing.assert_allclose(x[:, 8], turn * t, atol=1e-6)  # heading rate
    np.testing.assert_allclose(x[:, 6], np.radians(result.phi_deg), atol=1e-7)
    radius = speed / turn
    centre = np.array([0.0, radius])  # turning right from heading north
    distance = np.hypot(x[:, 9] - centre[0], x[:, 10] - centre[1])
    np.testing.assert_allclose(distance, radius, rtol=1e-6)
    np.testing.assert_allclose(x[:, 11], 0.0, atol=1e-6)


def test_linearisation_of_a_linear_function_is_exact():
    rng = np.random.default_rng(1)
    a = rng.normal(size=(5, 7))
    point = rng.normal(size=7)
    jac = jacobians(lambda batch: batch @ a.T, point, np.full(7, 1e-3))
    np.testing.assert_allclose(jac, a, rtol=1e-10, atol=1e-12)


def test_closed_loop_linearisation_matches_the_analytic_hover_model(reference_aircraft):
    result = trim(reference_aircraft, TrimCondition())
    numeric = linearize_closed_loop(reference_aircraft, result)
    analytic = hover_linear_model(reference_aircraft)
    omega = np.logspace(-1, 2, 25)
    for out, inp in (
        ("theta", "d_lon"),
        ("phi", "d_lat"),
        ("psi", "d_ped"),
        ("h_dot", "d_col"),
        ("u", "d_lon"),
        ("v", "d_lat"),
    ):
        a = numeric.siso_response(out, inp)(omega)
        b = analytic.siso_response(out, inp)(omega)
        np.testing.assert_allclose(a, b, rtol=1e-5, err_msg=f"{out}/{inp}")


def test_bare_airframe_hover_derivatives(reference_aircraft):
    result = trim(reference_aircraft, TrimCondition())
    model = linearize_bare_airframe(reference_aircraft, result)
    i = model.state_names.index
    assert model.A[i("u"), i("theta")] == pytest.approx(-GRAVITY_M_S2, rel=1e-8)
    assert model.A[i("v"), i("phi")] == pytest.approx(GRAVITY_M_S2, rel=1e-8)
    # every rotor speed raises the thrust: w' = -2 T / (m Omega) per rad/s
    col = model.input_names.index("omega_R1L")
    expected = -2 * result.rotor_thrust_n[0] / (7.1 * result.rotor_omega_rad_s[0])
    assert model.B[i("w"), col] == pytest.approx(expected, rel=1e-6)


def _doublet(t, start=1.0, width=0.5, amplitude=1.0):
    return amplitude * (
        ((t >= start) & (t < start + width)).astype(float)
        - ((t >= start + width) & (t < start + 2 * width)).astype(float)
    )


@pytest.mark.slow
@pytest.mark.parametrize("speed", [0.0, 6.0])
def test_small_doublet_matches_the_linear_model(reference_aircraft, speed):
    import control

    result = trim(reference_aircraft, TrimCondition(speed_m_s=speed))
    t = np.arange(0.0, 4.0, 0.005)
    d = _doublet(t)
    sim = simulate(reference_aircraft, result, t, {"d_lon": d})
    linear = linearize_closed_loop(reference_aircraft, result).rational(5, input_delays=True)
    u = np.zeros((5, t.size))
    u[0] = d
    response = control.forced_response(linear, T=t, U=u)
    theta_lin = response.outputs[linear.output_labels.index("theta")]
    theta = sim.history.x[0][:, 7] - np.radians(result.theta_deg)
    assert np.max(np.abs(theta - theta_lin)) < 0.02 * np.max(np.abs(theta_lin))


def _zero_delay_model(model_folder):
    path = model_folder / "aircraft.yaml"
    data = yaml.safe_load(path.read_text())
    data["control_laws"]["sensor_delay_s"] = 0.0
    data["control_laws"]["computation_delay_s"] = 0.0
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return load_model(model_folder)


@pytest.mark.slow
def test_batched_rk4_agrees_with_solve_ivp_on_a_doublet(model_copy):
    aircraft = _zero_delay_model(model_copy)
    result = trim(aircraft, TrimCondition(speed_m_s=6.0))
    t = np.arange(0.0, 10.0, 0.005)
    pilot = {"d_lon": _doublet(t, amplitude=5.0), "d_lat": _doublet(t, 2.0, amplitude=5.0)}
    rk4 = simulate(aircraft, result, t, pilot).history.x[0]
    ref = simulate(aircraft, result, t, pilot, method="solve_ivp", rtol=1e-9, atol=1e-11)
    ref = ref.history.x[0]
    for index in (4, 3, 6, 7, 0, 2):  # q, p, phi, theta, u, w
        scale = np.max(np.abs(ref[:, index] - ref[0, index]))
        assert np.max(np.abs(rk4[:, index] - ref[:, index])) < 1e-4 * scale


@pytest.mark.slow
def test_batch_of_samples_with_different_mass(reference_aircraft):
    """One batched run equals separate runs of each sample's own vehicle."""
    from hqcert.dynamics.closed_loop import ClosedLoopVehicle

    result = trim(reference_aircraft, TrimCondition())
    base = build_vehicle(reference_aircraft, n_samples=3)
    heavier = dataclasses.replace(base, mass_kg=np.array([7.1, 7.3, 6.9]))
    laws = reference_aircraft.spec.control_laws
    t = np.arange(0.0, 2.0, 0.005)
    pilot = np.zeros((t.size, 5))
    batch = simulate(
        reference_aircraft, result, t, pilot, system=ClosedLoopVehicle(heavier, laws, result.point)
    ).history.x
    for k, mass in enumerate([7.1, 7.3, 6.9]):
        one = dataclasses.replace(build_vehicle(reference_aircraft), mass_kg=np.array([mass]))
        single = simulate(
            reference_aircraft, result, t, pilot, system=ClosedLoopVehicle(one, laws, result.point)
        ).history.x[0]
        np.testing.assert_allclose(batch[k], single, rtol=1e-12, atol=1e-12)
    # a heavier aircraft at the trim thrust sinks, a lighter one climbs
    assert batch[1, -1, 11] > 0 > batch[2, -1, 11]


def test_mixer_saturation_keeps_collective_and_sheds_yaw_first(vehicle):
    weight = 7.1 * GRAVITY_M_S2
    huge_yaw = np.array([[weight, 0.0, 0.0, 50.0]])
    thrust = allocate(vehicle, huge_yaw)[0]
    t_max = vehicle.thrust_constant_n_s2 * vehicle.omega_max_rad_s**2
    t_min = vehicle.thrust_constant_n_s2 * vehicle.omega_min_rad_s**2
    assert np.all(thrust <= t_max + 1e-9) and np.all(thrust >= t_min - 1e-9)
    assert thrust.sum() == pytest.approx(weight, rel=1e-9)  # collective kept
    # within limits the allocation is exact
    small = np.array([[weight, 0.1, -0.2, 0.05]])
    np.testing.assert_allclose(allocate(vehicle, small)[0], vehicle.allocation @ small[0])


def test_untrimmable_conditions_say_which_limit(reference_aircraft, model_copy):
    with pytest.raises(AnalysisError, match=r"rotor R\dL? ?.*(outside its table|omega_m)"):
        trim(reference_aircraft, TrimCondition(speed_m_s=20.0))
    spec = reference_aircraft.spec
    heavy = dataclasses.replace(
        reference_aircraft,
        spec=spec.model_copy(update={"mass": spec.mass.model_copy(update={"mass_kg": 14.0})}),
    )
    with pytest.raises(AnalysisError, match=r"rotor R1L needs \d+ rad/s, beyond omega_max"):
        trim(heavy, TrimCondition())


def test_tables_not_covering_the_trim_alpha_are_refused(model_copy):
    table = model_copy / "tables" / "wing_fuselage.csv"
    table.write_text("alpha_deg,cl,cd,cm\n2,0.7,0.06,-0.08\n6,1.0,0.09,-0.09\n10,1.1,0.2,-0.1\n")
    with pytest.raises(
        AnalysisError, match=r"surface wing_fuselage at 0.0 deg outside its table \(2 to 10 deg\)"
    ):
        trim(load_model(model_copy), TrimCondition(speed_m_s=6.0))
