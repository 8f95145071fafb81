"""Rotor tables at transition advance ratios, stopped rotors, wing-borne trim."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import REFERENCE_MODEL
from hqcert.dynamics.atmosphere import GRAVITY_M_S2
from hqcert.dynamics.trim import TrimCondition, trim
from hqcert.dynamics.vehicle import N_RIGID, build_vehicle, point_velocities, rotor_loads
from hqcert.errors import AnalysisError, InputError
from hqcert.model.aircraft import AircraftFile

# Section model of the table derivation (models/polimi-evtol/README.md), restated here
LIFT_SLOPE_PER_RAD = 5.7
CD0 = 0.03
FLAT_PLATE_NORMAL_COEFFICIENT = 1.2


@pytest.fixture(scope="module")
def aircraft():
    from hqcert.model.load import load_model

    return load_model(REFERENCE_MODEL)


def blade_element_ct(theta_rad, sigma, mu, lambda_c, *, reverse_flow):
    """CT by blade-element integration over radius and azimuth (midpoint rule) with uniform
    inflow from Glauert's momentum relation, solved by fixed-point iteration.

    ``reverse_flow``: the section load changes sign with the tangential velocity (lift
    ∝ θ U_T |U_T| − U_P |U_T|) instead of the attached-flow form θ U_T² − U_P U_T."""
    r = (np.arange(200) + 0.5) / 200
    psi = (np.arange(180) + 0.5) / 180 * 2 * np.pi
    u_t = r[None, :] + mu * np.sin(psi)[:, None]
    lambda_i, ct = 0.05, 0.0
    for _ in range(300):
        u_p = lambda_c + lambda_i
        if reverse_flow:
            load = theta_rad * u_t * np.abs(u_t) - u_p * np.abs(u_t)
        else:
            load = theta_rad * u_t**2 - u_p * u_t
        ct = 0.5 * sigma * LIFT_SLOPE_PER_RAD * load.mean()
        lambda_i = 0.5 * lambda_i + 0.5 * ct / (2 * np.hypot(mu, lambda_c + lambda_i))
    return ct


def _table_pitch_rad(aircraft):
    """The equivalent blade pitch the table was made with, from its hover (mu = 0) point."""
    kind = aircraft.lift_rotors[0].kind
    sigma = kind.blades * kind.chord_m / (np.pi * 0.5 * kind.diameter_m)
    ct = aircraft.lift_rotors[0].performance.coefficient("ct", 0.0, 0.0)
    lambda_i = np.sqrt(ct / 2)
    theta = (2 * ct / (sigma * LIFT_SLOPE_PER_RAD) + lambda_i / 2) * 3
    return theta, sigma


@pytest.mark.parametrize("mu", [0.36, 0.5, 0.64, 0.8])
@pytest.mark.parametrize("lambda_c", [-0.04, 0.0, 0.08])
def test_rotor_table_matches_blade_element_integration_at_transition_advance_ratios(
    aircraft, mu, lambda_c
):
    theta, sigma = _table_pitch_rad(aircraft)
    table = aircraft.lift_rotors[0].performance.coefficient("ct", mu, lambda_c)
    assert table == pytest.approx(
        blade_element_ct(theta, sigma, mu, lambda_c, reverse_flow=False), rel=2e-3
    )


def test_reverse_flow_loss_stated_for_the_table_is_what_blade_elements_give(aircraft):
    """The table neglects reverse flow; README states the resulting overestimate of CT at
    lambda_c = 0: about 2 % at mu 0.3, 6 % at 0.5 and 14 % at 0.8."""
    theta, sigma = _table_pitch_rad(aircraft)
    performance = aircraft.lift_rotors[0].performance
    stated = {0.3: 0.02, 0.5: 0.06, 0.8: 0.14}
    for mu, loss in stated.items():
        table = performance.coefficient("ct", mu, 0.0)
        reverse = blade_element_ct(theta, sigma, mu, 0.0, reverse_flow=True)
        assert 1 - reverse / table == pytest.approx(loss, abs=0.01)


def _rotor_forces(vehicle, velocity):
    n = vehicle.n_rotors
    omega = np.zeros((1, n))
    motion = np.concatenate([np.asarray(velocity, float), np.zeros(3)])[None]
    hubs = point_velocities(vehicle, motion).rotors
    force, moment, thrust = rotor_loads(vehicle, hubs, np.zeros((1, 3)), omega, omega, None)
    return force[0], moment[0], thrust[0]


def test_stopped_rotor_drag_is_the_flat_plate_estimate(aircraft):
    names = [r.name for r in aircraft.lift_rotors]
    vehicle = build_vehicle(aircraft, stopped_rotors=names)
    kind = aircraft.lift_rotors[0].kind
    radius, chord, blades = 0.5 * kind.diameter_m, kind.chord_m, kind.blades
    rho = vehicle.density_kg_m3
    n = len(names)
    # edgewise at 15 m/s: parked with one blade along the flow, the other two at ±60 deg, each
    # with its profile drag on the velocity component across its span
    q = 0.5 * rho * 15.0**2
    edgewise = q * chord * radius * CD0 * sum(np.sin(np.radians(a)) ** 2 for a in (0, 120, 240))
    force, _, thrust = _rotor_forces(vehicle, [15.0, 0.0, 0.0])
    assert force[0] == pytest.approx(-n * edgewise, rel=1e-3)
    assert force[1] == 0.0 and force[2] == 0.0
    assert np.all(thrust == 0.0)
    # straight down through the discs at 5 m/s: the blades as flat plates
    q = 0.5 * rho * 5.0**2
    normal = q * FLAT_PLATE_NORMAL_COEFFICIENT * blades * chord * radius
    force, _, _ = _rotor_forces(vehicle, [0.0, 0.0, 5.0])
    assert force[2] == pytest.approx(-n * normal, rel=1e-3)


def test_stopped_rotor_drag_moment_is_its_force_at_the_hub(aircraft):
    vehicle = build_vehicle(aircraft, stopped_rotors=["R1L"])
    force, moment, _ = _rotor_forces(vehicle, [0.0, 0.0, 5.0])
    powered = build_vehicle(aircraft)
    # only R1L differs; the others turn at zero speed in both (no thrust at omega = 0)
    f_p, m_p, _ = _rotor_forces(powered, [0.0, 0.0, 5.0])
    arm = vehicle.rotor_position_m[0]
    assert np.allclose(moment - m_p, np.cross(arm, force - f_p), atol=1e-12)


def test_stopping_an_unknown_or_unequipped_rotor_is_refused(aircraft):
    with pytest.raises(InputError, match="not lift rotors"):
        build_vehicle(aircraft, stopped_rotors=["R9X"])


def test_wing_borne_trim_balances_weight_with_wing_and_tail_lift(aircraft):
    result = trim(aircraft, TrimCondition(speed_m_s=14.0, lift_rotors="stopped"))
    assert result.lift_rotors == "stopped" and not result.interference
    assert np.all(result.rotor_omega_rad_s == 0.0) and np.all(result.rotor_thrust_n == 0.0)
    assert max(abs(v) for v in result.residuals.values()) < 1e-6
    # independent balance from the coefficient tables: level flight at alpha = theta, so
    # wing and tail lift (tail at alpha + tau * elevator) carry the weight less the pusher's
    # vertical component
    tables = aircraft.surface_tables
    spec = {s.name: s for s in aircraft.spec.surfaces}
    tau = next(c for c in aircraft.spec.control_surfaces if c.name == "elevator").effectiveness
    alpha = result.alpha_deg
    q = 0.5 * 1.225 * 14.0**2
    wing = np.interp(alpha, tables["wing_fuselage"]["alpha_deg"], tables["wing_fuselage"]["cl"])
    tail_alpha = alpha + tau * result.deflection_deg["elevator"]
    tail = np.interp(
        tail_alpha, tables["horizontal_tail"]["alpha_deg"], tables["horizontal_tail"]["cl"]
    )
    lift = q * (wing * spec["wing_fuselage"].area_m2 + tail * spec["horizontal_tail"].area_m2)
    weight = aircraft.spec.mass.mass_kg * GRAVITY_M_S2
    pusher_up = result.pusher_thrust_n.sum() * np.sin(np.radians(result.theta_deg))
    drag_down = 0.0  # zero flight-path angle: drag is horizontal
    assert lift * np.cos(np.radians(alpha - result.theta_deg)) + pusher_up - drag_down == (
        pytest.approx(weight, rel=0.01)
    )
    assert result.deflection_deg["aileron"] == pytest.approx(0.0, abs=1e-9)
    assert result.deflection_deg["rudder"] == pytest.approx(0.0, abs=1e-9)


def test_trim_at_20_m_s_names_the_limit_that_prevents_it(aircraft):
    with pytest.raises(AnalysisError) as error:
        trim(aircraft, TrimCondition(speed_m_s=20.0, lift_rotors="auto"))
    text = str(error.value)
    assert "(lift rotors powered)" in text
    assert "pusher PL needs" in text and "beyond omega_max 1000 rad/s (lift rotors stopped)" in text


def test_wing_borne_trim_below_stall_speed_says_stall(aircraft):
    with pytest.raises(AnalysisError, match="stall"):
        trim(aircraft, TrimCondition(speed_m_s=10.0, lift_rotors="stopped"))


def test_auto_keeps_the_powered_trim_where_it_exists(aircraft):
    powered = trim(aircraft, TrimCondition(speed_m_s=6.0))
    auto = trim(aircraft, TrimCondition(speed_m_s=6.0, lift_rotors="auto"))
    assert auto.lift_rotors == "powered"
    assert np.array_equal(auto.point.x_vehicle, powered.point.x_vehicle)
    assert auto.point.x_vehicle.size == N_RIGID + 10


def test_control_surface_on_unknown_surface_is_refused():
    import yaml
    from pydantic import ValidationError

    data = yaml.safe_load((REFERENCE_MODEL / "aircraft.yaml").read_text())
    data["control_surfaces"][0]["surfaces"] = ["tail"]
    with pytest.raises(ValidationError, match="unknown surfaces"):
        AircraftFile.model_validate(data)


def test_trim_cli_wing_borne(capsys):
    import json

    from hqcert.cli.main import main

    args = ["trim", str(REFERENCE_MODEL), "--speed-m-s", "14", "--lift-rotors", "stopped"]
    assert main([*args, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["lift_rotors"] == "stopped"
    assert all(r["thrust_n"] == 0.0 for r in out["rotors"])
    assert set(out["control_surfaces_deg"]) == {"elevator", "aileron", "rudder"}


def test_corridor_edges_trim_inside_and_fail_outside_with_their_reason(aircraft):
    from hqcert.dynamics.corridor import edge_kind, transition_corridor

    corridor = transition_corridor(
        aircraft, [12.0], pitch_grid_deg=[-7.5, -2.5, 2.5, 7.5], resolution_deg=1.0
    )
    (entry,) = corridor.speeds
    assert entry.theta_min_deg < 0.0 < entry.theta_max_deg
    for theta in (entry.theta_min_deg, entry.theta_max_deg):
        trim(aircraft, TrimCondition(speed_m_s=12.0, pitch_deg=theta))
    with pytest.raises(AnalysisError, match="below omega_min"):
        trim(aircraft, TrimCondition(speed_m_s=12.0, pitch_deg=entry.theta_max_deg + 1.0))
    assert edge_kind(entry.high_reason) == "lift rotor below omega_min"
    assert edge_kind(entry.low_reason) == "pusher negative thrust"
    wing_borne = trim(aircraft, TrimCondition(speed_m_s=12.0, lift_rotors="stopped"))
    assert entry.wing_borne_theta_deg == pytest.approx(wing_borne.theta_deg)
    data = corridor.to_dict()
    assert data["speeds"][0]["high_kind"] == "lift rotor below omega_min"
    assert data["stall_angle_deg"] == 8.0


def test_cruise_short_period_and_dutch_roll_judged_against_mil_f_8785c(aircraft):
    from hqcert.assess.cruise import judge_cruise_modes
    from hqcert.dynamics.linearize import linearize_bare_airframe

    result = trim(aircraft, TrimCondition(speed_m_s=14.0, lift_rotors="stopped"))
    judged = {r.mode: r for r in judge_cruise_modes(aircraft, result).results}
    assert {"short_period", "dutch_roll", "phugoid", "roll_subsidence", "spiral"} <= set(judged)
    # second method: the decoupled longitudinal (u, w, q, theta) and lateral (v, p, r, phi)
    # four-state models of the same linearisation, their fastest oscillation
    model = linearize_bare_airframe(aircraft, result)
    names = model.state_names

    def approximate(states):
        index = [names.index(s) for s in states]
        poles = np.linalg.eigvals(model.A[np.ix_(index, index)])
        pole = poles[np.argmax(poles.imag)]
        return -pole.real / abs(pole), abs(pole)

    for mode, states, tolerance in (
        ("short_period", ("u", "w", "q", "theta"), 0.02),
        ("dutch_roll", ("v", "p", "r", "phi"), 0.02),
    ):
        zeta, omega = approximate(states)
        assert judged[mode].quantities["zeta"] == pytest.approx(zeta, rel=tolerance)
        assert judged[mode].quantities["omega_n_rad_s"] == pytest.approx(omega, rel=tolerance)
        assert judged[mode].level.level in (1, 2, 3)
        assert judged[mode].level.status == "provisional"
    # Category B short period: Level 1 for 0.30 <= zeta <= 2.0
    assert (judged["short_period"].level.level == 1) == (
        0.30 <= judged["short_period"].quantities["zeta"] <= 2.0
    )


def test_cruise_criteria_refuse_a_powered_trim(aircraft):
    from hqcert.assess.cruise import judge_cruise_modes

    with pytest.raises(InputError, match="wing-borne"):
        judge_cruise_modes(aircraft, trim(aircraft, TrimCondition(speed_m_s=6.0)))


@pytest.mark.slow
def test_transition_plan_runs_and_judges_the_wing_borne_point_once(aircraft):
    from hqcert.assess.cruise import judge_cruise_modes
    from hqcert.assess.run import run_assessment

    results = run_assessment(REFERENCE_MODEL / "plans" / "transition.yaml")
    checks = {c.id: c for c in results.checks}
    assert len(checks) == 7 and all(c.level is not None for c in checks.values())
    wing_borne = trim(aircraft, TrimCondition(speed_m_s=14.0, lift_rotors="stopped"))
    judged = {r.level.criterion_id: r for r in judge_cruise_modes(aircraft, wing_borne).results}
    for check_id, criterion in (
        ("short-period-14ms-wing-borne", "mil-f-8785c.short_period.cat_b"),
        ("dutch-roll-14ms-wing-borne", "mil-f-8785c.dutch_roll.cat_b"),
        ("phugoid-14ms-wing-borne", "mil-f-8785c.phugoid"),
    ):
        assert checks[check_id].level == judged[criterion].level.level
        assert checks[check_id].values["zeta"] == judged[criterion].quantities["zeta"]
    assert {c.condition for c in results.modes} == {
        "10 m/s",
        "14 m/s powered",
        "14 m/s wing-borne",
    }
    assert results.mhqrm is not None
    # the corridor of the plan, in results.json and in the report with its figure
    corridor = results.to_dict()["corridor"]
    assert [s["speed_m_s"] for s in corridor["speeds"]] == [0.0, 4.0, 8.0, 12.0, 14.0, 16.0]
    at_12 = corridor["speeds"][3]
    assert at_12["high_kind"] == "lift rotor below omega_min"
    assert at_12["wing_borne_theta_deg"] == pytest.approx(wing_borne_theta(aircraft, 12.0))
    from hqcert.report.write import render_html

    html = render_html(results)
    section = html[html.index('id="corridor"') :]
    assert "<svg" in section[: section.index("<h2")] and "lift rotor below omega_min" in section


def wing_borne_theta(aircraft, speed_m_s):
    return trim(aircraft, TrimCondition(speed_m_s=speed_m_s, lift_rotors="stopped")).theta_deg


def test_wing_roll_damping_gives_the_one_degree_of_freedom_roll_mode(model_copy):
    """With strip-theory roll damping of the wing (Clp = -a/6 for a rectangular wing) the
    wing-borne roll subsidence is judged, its time constant near the single-degree-of-freedom
    value Ixx / (-L_p), L_p = 1/4 rho V S b^2 Clp."""
    import yaml

    from hqcert.assess.cruise import judge_cruise_modes
    from hqcert.model.load import load_model

    path = model_copy / "aircraft.yaml"
    data = yaml.safe_load(path.read_text())
    lift_slope_per_rad = 0.084 * 180 / np.pi  # the wing table's slope
    clp = -lift_slope_per_rad / 6
    data["surfaces"][0]["dynamic"] = {"croll_p_per_rad": clp}
    path.write_text(yaml.safe_dump(data))
    damped = load_model(model_copy)
    result = trim(damped, TrimCondition(speed_m_s=14.0, lift_rotors="stopped"))
    judged = {r.mode: r for r in judge_cruise_modes(damped, result).results}
    roll = judged["roll_subsidence"]
    assert roll.level.level is not None
    l_p = 0.25 * 1.225 * 14.0 * 0.78 * 3.0**2 * clp
    assert roll.quantities["tau_r_s"] == pytest.approx(0.807 / -l_p, rel=0.15)


def test_gain_schedule_keeps_the_total_pitch_damping_through_transition(aircraft):
    """The bundled schedule takes back the tail's pitch damping gained above 6 m/s: the sum of
    the rate gain and the airframe's own damping -Iyy M_q (from the linearised flight model, an
    independent measure of the tail estimate behind the schedule) stays that of 6 m/s."""
    from hqcert.dynamics.linearize import linearize_bare_airframe
    from hqcert.dynamics.trim import closed_loop_at

    total = []
    for speed in (6.0, 10.0, 14.0):
        result = trim(aircraft, TrimCondition(speed_m_s=speed, interference=False))
        model = linearize_bare_airframe(aircraft, result)
        q = model.state_names.index("q")
        airframe = -model.A[q, q] * aircraft.spec.mass.inertia.iyy_kg_m2
        gain = closed_loop_at(aircraft, result).laws.pitch.rate_gain_nm_s_per_rad
        total.append(gain + airframe)
    assert closed_loop_at(aircraft, trim(aircraft, TrimCondition())).laws == (
        aircraft.spec.control_laws.at_speed(0.0)
    )
    assert aircraft.spec.control_laws.at_speed(3.0).pitch.rate_gain_nm_s_per_rad == 7.301
    assert np.ptp(total) / total[0] < 0.02


def test_gain_schedule_of_a_non_gain_field_is_refused():
    import yaml
    from pydantic import ValidationError

    data = yaml.safe_load((REFERENCE_MODEL / "aircraft.yaml").read_text())
    data["control_laws"]["schedule"]["pitch"] = {"stick_gain_deg_per_pct": [1, 1, 1, 1]}
    with pytest.raises(ValidationError, match="not a feedback gain"):
        AircraftFile.model_validate(data)
    data["control_laws"]["schedule"]["pitch"] = {"rate_gain_nm_s_per_rad": [1, 1]}
    with pytest.raises(ValidationError, match="needs 4 values"):
        AircraftFile.model_validate(data)


def test_a_degraded_law_drops_the_schedule_of_the_law_it_replaces(aircraft):
    from hqcert.dynamics.failures import apply_failure, load_failures

    catalogue = load_failures(REFERENCE_MODEL / "failures.yaml", aircraft)
    case = next(c for c in catalogue.failures if c.id == "law-mode.rate")
    failed = apply_failure(aircraft, case).spec.control_laws
    assert failed.pitch.type == "rate" and failed.schedule.pitch == {}
    assert failed.at_speed(14.0).pitch == failed.pitch


def test_motors_switched_off_in_powered_lift_hold_a_steady_closed_loop(aircraft):
    from hqcert.dynamics.trim import closed_loop_at

    condition = TrimCondition(speed_m_s=12.0, motors_off=("R2L", "R2R"))
    result = trim(aircraft, condition)
    off = [result.rotor_names.index(n) for n in ("R2L", "R2R")]
    assert np.all(result.rotor_omega_rad_s[off] == 0.0) and np.all(result.rotor_thrust_n[off] == 0)
    assert result.lift_rotors == "powered" and result.stopped_rotors == ("R2L", "R2R")
    # the augmented aircraft at its trim: every state derivative but the position's vanishes
    # (body, motors of the powered and the stopped rotors, laws)
    system = closed_loop_at(aircraft, result)
    x = system.initial_state(1)
    u = np.zeros((1, system.n_inputs))
    w = system.initial_delay_history(1)
    derivative = system.derivative(0.0, x, u, w)[0]
    assert derivative[9] == pytest.approx(12.0)  # north position rate
    assert np.max(np.abs(np.delete(derivative, [9, 10, 11]))) < 1e-6
    with pytest.raises(InputError, match="not lift rotors"):
        trim(aircraft, TrimCondition(speed_m_s=12.0, motors_off=("PL",)))


def test_plan_condition_passes_lift_rotor_choice_and_motors_off():
    from hqcert.assess.plan import FlightCondition

    condition = FlightCondition(name="x", speed_m_s=12.0, motors_off=["R2L"]).trim_condition()
    assert condition.motors_off == ("R2L",) and condition.lift_rotors == "powered"
    stopped = FlightCondition(name="y", speed_m_s=14.0, lift_rotors="stopped").trim_condition()
    assert stopped.lift_rotors == "stopped"


@pytest.mark.slow
def test_corridor_cli_table_plot_and_bad_input(tmp_path, capsys):
    from hqcert.cli.main import main

    plot = tmp_path / "corridor.png"
    assert main(["corridor", str(REFERENCE_MODEL), "--speed-m-s", "12", "--plot", str(plot)]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[1].split()[:3] == ["12", "-5.0", "2.5"]
    assert "pusher negative thrust / lift rotor below omega_min; theta 6.2" in out[1]
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert main(["corridor", str(REFERENCE_MODEL), "--speed-m-s", "-1"]) == 2
    assert "--speed-m-s: must be >= 0, got -1" in capsys.readouterr().err  # at parse time
    args = ["trim", str(REFERENCE_MODEL), "--speed-m-s", "0", "--lift-rotors", "stopped"]
    assert main(args) == 2
    assert "needs speed_m_s > 0" in capsys.readouterr().err


def test_public_trim_takes_the_lift_rotor_choice():
    import hqcert

    result = hqcert.trim(REFERENCE_MODEL, speed_m_s=14.0, lift_rotors="stopped")
    assert result.lift_rotors == "stopped" and result.condition.lift_rotors == "stopped"
    off = hqcert.trim(REFERENCE_MODEL, speed_m_s=12.0, motors_off=["R2L", "R2R"])
    assert off.stopped_rotors == ("R2L", "R2R")
