"""Hover linear model: trim, rotor sensitivities, mixer, control laws and the closed loop."""

import dataclasses

import control
import numpy as np
import pytest

from hqcert.dynamics.atmosphere import GRAVITY_M_S2, density_kg_m3
from hqcert.dynamics.control_laws import COMMANDS, SENSED, STICK_INPUTS, control_law_system
from hqcert.dynamics.mixer import allocation_matrix, effectiveness_matrix
from hqcert.errors import AnalysisError
from oracle_hover import bare_airframe_hover, hover_linear_model, hover_trim


def test_isa_density_at_known_altitudes():
    # ISA tables (geometric altitude): 1.225 kg/m^3 at sea level, 1.0066 at 2000 m, 0.7364 at
    # 5000 m; the function takes geopotential altitude (5000 m geometric = 4996 m geopotential)
    assert density_kg_m3(0.0) == pytest.approx(1.225)
    assert density_kg_m3(2000.0 * 6356766 / (6356766 + 2000.0)) == pytest.approx(1.0066, abs=1e-4)
    assert density_kg_m3(5000.0 * 6356766 / (6356766 + 5000.0)) == pytest.approx(0.7364, abs=1e-4)


def test_hover_trim_shares_weight_and_matches_thrust_curve(reference_aircraft):
    point = hover_trim(reference_aircraft)
    weight = 7.1 * GRAVITY_M_S2
    np.testing.assert_allclose(point.thrust_n, weight / 8, rtol=1e-12)
    rotor = reference_aircraft.lift_rotors[0]
    ct = 0.0147206  # table value at mu = 0, lambda_c = 0
    expected_omega = np.sqrt(weight / 8 / (ct * 1.225 * rotor.disk_area_m2 * rotor.radius_m**2))
    np.testing.assert_allclose(point.omega_rad_s, expected_omega, rtol=1e-5)
    # the paper's thrust-throttle slope of 0.22 N per 1 % throttle (throttle = omega/omega_max)
    slope_n_per_pct = point.dthrust_domega_n_s_rad[0] * rotor.kind.motor.omega_max_rad_s / 100
    assert slope_n_per_pct == pytest.approx(0.22, rel=0.01)


def test_hover_beyond_motor_limit_says_which_rotor(reference_aircraft):
    spec = reference_aircraft.spec
    heavy = spec.model_copy(update={"mass": spec.mass.model_copy(update={"mass_kg": 14.0})})
    with pytest.raises(AnalysisError, match=r"rotor R1L needs \d+ rad/s.*limits"):
        hover_trim(dataclasses.replace(reference_aircraft, spec=heavy))


def test_mixer_inverts_effectiveness_and_has_physical_signs(reference_aircraft):
    g = effectiveness_matrix(reference_aircraft)
    m = allocation_matrix(reference_aircraft)
    np.testing.assert_allclose(g @ m, np.eye(4), atol=1e-5)  # table holds 6 digits
    names = [r.name for r in reference_aircraft.lift_rotors]
    pitch = dict(zip(names, m[:, 2], strict=True))
    roll = dict(zip(names, m[:, 1], strict=True))
    yaw = dict(zip(names, m[:, 3], strict=True))
    # nose up inside each fore/aft pair: rows 1 and 3 up, rows 2 and 4 down, 0.93 N per N m
    # (the Politecnico di Milano study's re-trim of the 1 N m tail moment, +-0.93 N per propeller)
    for name, value in pitch.items():
        assert value == pytest.approx(0.926 if name[1] in "13" else -0.926, abs=1e-3)
    assert roll["R1L"] > 0 > roll["R1R"]  # right roll: left rotors up
    # nose right: rotors turning clockwise from above (reaction to the left) slow down
    cw = [r.name for r in reference_aircraft.lift_rotors if r.spin_sign == 1]
    assert all(yaw[n] < 0 for n in cw) and all(yaw[n] > 0 for n in names if n not in cw)


def test_bare_airframe_matches_hand_derived_derivatives(reference_aircraft):
    ac = reference_aircraft
    point = hover_trim(ac)
    a, b = bare_airframe_hover(ac, point)
    x = np.array([r.position_m[0] for r in ac.lift_rotors])
    z = np.array([r.position_m[2] for r in ac.lift_rotors])
    dtdw, kh = point.dthrust_dw_n_s_m, point.hforce_per_edgewise_speed_n_s_m
    iyy = ac.spec.mass.inertia.iyy_kg_m2
    idx = {n: i for i, n in enumerate("u v w p q r phi theta psi".split())}
    # heave damping Z_w = -sum(dT/dw)/m, speed damping X_u = -sum(k_H)/m
    assert a[idx["w"], idx["w"]] == pytest.approx(-dtdw.sum() / 7.1, rel=1e-12)
    assert a[idx["u"], idx["u"]] == pytest.approx(-kh.sum() / 7.1, rel=1e-12)
    # pitch damping from the rotors' inflow: M_q = -sum(x^2 dT/dw)/Iyy (+ H-force z^2 term)
    mq = (-(x**2 * dtdw).sum() - (z**2 * kh).sum()) / iyy
    assert a[idx["q"], idx["q"]] == pytest.approx(mq, rel=1e-12)
    # speed stability: the H-force of rotors above the CG (z < 0) pitches nose up,
    # M_u = -sum(z k_H) / Iyy > 0
    assert a[idx["q"], idx["u"]] == pytest.approx(-(z * kh).sum() / iyy, rel=1e-12)
    assert a[idx["q"], idx["u"]] > 0
    assert a[idx["u"], idx["theta"]] == pytest.approx(-GRAVITY_M_S2)
    assert a[idx["v"], idx["phi"]] == pytest.approx(GRAVITY_M_S2)
    # a rotor-speed command: pitch acceleration x_i dT/dOmega / Iyy once the motor has settled
    tau = ac.lift_rotors[0].kind.motor.time_constant_s
    assert b[9, 0] == pytest.approx(1 / tau)
    assert a[idx["q"], 9] == pytest.approx(x[0] * point.dthrust_domega_n_s_rad[0] / iyy, rel=1e-12)


def test_control_gains_follow_the_stated_design_rule(reference_aircraft):
    laws = reference_aircraft.spec.control_laws
    inertia = reference_aircraft.spec.mass.inertia
    for law, moment in ((laws.pitch, inertia.iyy_kg_m2), (laws.roll, inertia.ixx_kg_m2)):
        wn, zeta = 5.0, 0.7
        assert law.attitude_gain_nm_per_rad == pytest.approx(moment * wn**2, rel=2e-3)
        assert law.rate_gain_nm_s_per_rad == pytest.approx(2 * zeta * wn * moment, rel=2e-3)
        assert law.integral_gain_nm_per_rad_s == pytest.approx(moment * wn**3 / 10, rel=2e-3)
    assert laws.yaw.rate_gain_nm_s_per_rad == pytest.approx(3 * inertia.izz_kg_m2, rel=2e-3)
    assert laws.yaw.integral_gain_nm_per_rad == pytest.approx(
        3 * inertia.izz_kg_m2 * 3 / 5, rel=2e-3
    )
    assert laws.heave.rate_gain_n_s_per_m == pytest.approx(2 * 7.1, rel=2e-3)
    assert laws.heave.integral_gain_n_per_m == pytest.approx(2 * 7.1 * 2 / 5, rel=2e-3)


def test_steady_state_gains_equal_the_stick_gains(reference_aircraft):
    model = hover_linear_model(reference_aircraft)
    laws = reference_aircraft.spec.control_laws
    h = model.frequency_response(np.array([1e-5]))[0]
    out, inp = model.output_index, model.input_index
    assert abs(h[out("theta"), inp("d_lon")]) == pytest.approx(
        np.radians(laws.pitch.stick_gain_deg_per_pct), rel=1e-4
    )
    assert abs(h[out("phi"), inp("d_lat")]) == pytest.approx(
        np.radians(laws.roll.stick_gain_deg_per_pct), rel=1e-4
    )
    assert abs(h[out("r"), inp("d_ped")]) == pytest.approx(
        np.radians(laws.yaw.stick_gain_deg_s_per_pct), rel=1e-4
    )
    assert abs(h[out("h_dot"), inp("d_col")]) == pytest.approx(
        laws.heave.stick_gain_m_s_per_pct, rel=1e-4
    )


def test_closed_loop_equals_block_algebra_with_exact_delays(reference_aircraft):
    """The assembled LFT model against the loop closed by hand, block by block, per frequency."""
    ac = reference_aircraft
    model = hover_linear_model(ac)
    point = hover_trim(ac)
    a_g, b_air = bare_airframe_hover(ac, point)
    n_g = a_g.shape[0]
    mixer = np.diag(1 / point.dthrust_domega_n_s_rad) @ allocation_matrix(ac)
    airframe = control.ss(a_g, b_air, np.eye(n_g), np.zeros((n_g, b_air.shape[1])))
    laws = control_law_system(ac.spec.control_laws)
    state_index = {n: i for i, n in enumerate(model.state_names[:n_g])}
    select = np.zeros((len(SENSED), n_g))
    for row, name in enumerate(SENSED):
        if name == "h_dot":
            select[row, state_index["w"]] = -1.0
        else:
            select[row, state_index[name]] = 1.0
    tau_s = ac.spec.control_laws.sensor_delay_s
    tau_c = ac.spec.control_laws.computation_delay_s
    omega = np.array([0.3, 2.0, 7.0, 25.0])
    exact = model.frequency_response(omega)
    for k, w in enumerate(omega):
        g = airframe(1j * w) @ mixer  # states per virtual command
        kk = laws(1j * w)
        k_pilot, k_sensed = kk[:, : len(STICK_INPUTS)], kk[:, len(STICK_INPUTS) :]
        loop = np.exp(-1j * w * (tau_s + tau_c)) * k_sensed @ select @ g
        v = np.linalg.solve(np.eye(len(COMMANDS)) - loop, k_pilot)
        states = np.exp(-1j * w * tau_c) * g @ v
        np.testing.assert_allclose(exact[k, :n_g, :], states, rtol=1e-9, atol=1e-14)
