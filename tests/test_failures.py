"""Failure conditions: data, model modifications, re-allocation, trim and transients."""

import dataclasses

import numpy as np
import pytest
import yaml

from conftest import REFERENCE_MODEL
from hqcert.dynamics.atmosphere import GRAVITY_M_S2
from hqcert.dynamics.closed_loop import allocate
from hqcert.dynamics.control_laws import STICK_INPUTS, control_law_system
from hqcert.dynamics.failures import (
    MHQRM_ROW,
    apply_failure,
    failure_transient,
    load_failures,
    mhqrm_failure_condition,
    reallocate_mixer,
)
from hqcert.dynamics.linearize import linearize_closed_loop
from hqcert.dynamics.mixer import effectiveness_matrix
from hqcert.dynamics.trim import TrimCondition, trim
from hqcert.dynamics.vehicle import build_vehicle
from hqcert.errors import AnalysisError, InputError
from hqcert.metrics.disturbance import attitude_disturbance_rejection

CATALOGUE = REFERENCE_MODEL / "failures.yaml"
WEIGHT_N = 7.1 * GRAVITY_M_S2


@pytest.fixture(scope="module")
def catalogue(reference_aircraft):
    return load_failures(CATALOGUE, reference_aircraft)


def _with_mass(aircraft, mass_kg):
    spec = aircraft.spec
    mass = spec.mass.model_copy(update={"mass_kg": mass_kg})
    return dataclasses.replace(aircraft, spec=spec.model_copy(update={"mass": mass}))


def test_catalogue_cases_land_in_mhqrm_rows(catalogue):
    kinds = {case.kind for case in catalogue.failures}
    assert kinds == {
        "rotor_out",
        "motor_limited",
        "motor_stuck",
        "motor_lag",
        "sensor_failed",
        "added_delay",
        "control_law_mode",
    }
    for case in catalogue.failures:
        assert mhqrm_failure_condition(case) == MHQRM_ROW[case.probability_class]
    assert catalogue.case("motor-stuck.r3r").mhqrm_row == "extremely_remote"
    assert catalogue.case("rotor-out.r1l").mhqrm_row == "probable_remote"
    with pytest.raises(InputError, match="unknown failure case 'nope'"):
        catalogue.case("nope")


def test_bad_catalogues_name_the_file_and_field(tmp_path, reference_aircraft):
    data = yaml.safe_load(CATALOGUE.read_text())
    data["failures"][0]["rotor"] = "R9X"
    bad = tmp_path / "failures.yaml"
    bad.write_text(yaml.safe_dump(data))
    with pytest.raises(InputError, match=r"failures.yaml: failures.0.rotor: unknown rotor 'R9X'"):
        load_failures(bad, reference_aircraft)
    data = yaml.safe_load(CATALOGUE.read_text())
    data["failures"][1]["probability_class"] = "improbable"
    bad.write_text(yaml.safe_dump(data))
    with pytest.raises(InputError, match=r"failures\.1\.rotor_out\.probability_class"):
        load_failures(bad)
    data = yaml.safe_load(CATALOGUE.read_text())
    data["failures"][1]["id"] = data["failures"][0]["id"]
    bad.write_text(yaml.safe_dump(data))
    with pytest.raises(InputError, match="duplicate failure ids"):
        load_failures(bad)
    data = yaml.safe_load(CATALOGUE.read_text())
    data["aircraft"] = "another-evtol"
    bad.write_text(yaml.safe_dump(data))
    load_failures(bad)  # without a model there is nothing to compare the name with
    with pytest.raises(InputError, match=r"failures.yaml: aircraft: .*'another-evtol'.*'polimi"):
        load_failures(bad, reference_aircraft)


def test_apply_failure_returns_a_new_aircraft(reference_aircraft, catalogue):
    before = reference_aircraft.mixer_table.copy()
    failed = apply_failure(reference_aircraft, catalogue.case("rotor-out.r4r"))
    assert [r.name for r in failed.lift_rotors] == ["R1L", "R1R", "R2L", "R2R", "R3L", "R3R", "R4L"]
    assert failed.name == "polimi-evtol [rotor-out_r4r]"
    assert len(reference_aircraft.lift_rotors) == 8 and reference_aircraft.name == "polimi-evtol"
    np.testing.assert_array_equal(reference_aircraft.mixer_table, before)
    assert build_vehicle(failed).n_rotors == 7
    # the other modifications
    limited = build_vehicle(apply_failure(reference_aircraft, catalogue.case("motor-limited.r2l")))
    assert limited.omega_max_rad_s[2] == pytest.approx(0.9 * 1980.0)
    assert limited.omega_max_rad_s[[0, 1, 3]] == pytest.approx(1980.0)
    slow = build_vehicle(apply_failure(reference_aircraft, catalogue.case("motor-lag.all")))
    np.testing.assert_allclose(slow.motor_time_constant_s, 0.08)
    delayed = apply_failure(reference_aircraft, catalogue.case("added-delay.computation"))
    assert delayed.spec.control_laws.computation_delay_s == pytest.approx(0.030)
    degraded = apply_failure(reference_aircraft, catalogue.case("law-mode.rate"))
    assert degraded.spec.control_laws.pitch.type == "rate"
    assert reference_aircraft.spec.control_laws.pitch.type == "acah"


def test_lost_sensor_is_not_fed_back(reference_aircraft, catalogue):
    failed = apply_failure(reference_aircraft, catalogue.case("sensor-failed.q"))
    laws = control_law_system(failed.spec.control_laws)
    nominal = control_law_system(reference_aircraft.spec.control_laws)
    q = len(STICK_INPUTS) + 1  # inputs: sticks, then theta, q, ...
    assert np.all(np.asarray(laws.B)[:, q] == 0) and np.all(np.asarray(laws.D)[:, q] == 0)
    assert np.any(np.asarray(nominal.D)[:, q] != 0)
    others = [i for i in range(np.asarray(laws.B).shape[1]) if i != q]
    np.testing.assert_array_equal(np.asarray(laws.D)[:, others], np.asarray(nominal.D)[:, others])
    # the failed aircraft trims and linearises unchanged; its pitch loop loses damping
    model = linearize_closed_loop(failed, trim(failed, TrimCondition()))
    plain = linearize_closed_loop(reference_aircraft, trim(reference_aircraft, TrimCondition()))
    assert np.max(np.linalg.eigvals(model.rational().A).real) > np.max(
        np.linalg.eigvals(plain.rational().A).real
    )
    # without rate feedback the hover pitch loop is unstable: no DRB, and the result says why
    pitch = attitude_disturbance_rejection(model, "pitch")
    assert pitch.drb_rad_s is None and pitch.drp_db is None and "unstable" in pitch.reason
    unchecked = attitude_disturbance_rejection(model, "pitch", check_stability=False)
    assert unchecked.drb_rad_s is not None  # a number, but of an unstable loop


def test_reallocated_mixer_produces_the_commanded_moments(reference_aircraft):
    g = effectiveness_matrix(reference_aircraft)
    for method in ("pseudo_inverse", "max_margin_hover"):
        m = reallocate_mixer(reference_aircraft, ["R1L"], method=method)
        g_f = g[:, 1:]
        np.testing.assert_allclose(g_f @ m, np.eye(4), atol=1e-12)
    failed = _with_mass(reference_aircraft, 6.0)
    failed = apply_failure(
        failed,
        load_failures(CATALOGUE).case("rotor-out.r1l"),
    )
    vehicle = build_vehicle(failed)
    g_f = effectiveness_matrix(failed)
    weight = 6.0 * GRAVITY_M_S2
    within = np.array([[weight, 0.3, -0.4, 0.05], [weight * 0.9, -0.2, 0.1, -0.03]])
    thrust = allocate(vehicle, within)
    np.testing.assert_allclose(thrust @ g_f.T, within, rtol=1e-12, atol=1e-12)
    # beyond the limits: collective kept, then roll/pitch, yaw shed first
    t_max = vehicle.thrust_constant_n_s2 * vehicle.omega_max_rad_s**2
    big_yaw = np.array([[weight, 0.0, 0.0, 5.0]])
    produced = allocate(vehicle, big_yaw)[0]
    assert np.all(produced <= t_max * (1 + 1e-12))
    achieved = g_f @ produced
    assert achieved[0] == pytest.approx(weight, rel=1e-12)
    assert 0.0 < achieved[3] < 5.0 and abs(achieved[1]) < 1e-9 and abs(achieved[2]) < 1e-9


def test_max_margin_reallocation_keeps_every_rotor_within_its_limits(reference_aircraft):
    vehicle = build_vehicle(reference_aircraft)
    t_max = (vehicle.thrust_constant_n_s2 * vehicle.omega_max_rad_s**2)[1:]
    hover = np.array([WEIGHT_N, 0.0, 0.0, 0.0])
    plain = reallocate_mixer(reference_aircraft, ["R1L"]) @ hover
    best = reallocate_mixer(reference_aircraft, ["R1L"], method="max_margin_hover") @ hover
    assert np.max(plain / t_max) > 1.0 > np.max(best / t_max)
    assert best.sum() == pytest.approx(WEIGHT_N, rel=1e-12)


def test_hover_trim_with_one_rotor_out(reference_aircraft, catalogue):
    # R4R out: trims, the seven rotors hold the weight with zero moments
    failed = apply_failure(reference_aircraft, catalogue.case("rotor-out.r4r"))
    result = trim(failed, TrimCondition())
    assert "R4R" not in result.rotor_names
    assert result.rotor_thrust_n.sum() == pytest.approx(WEIGHT_N, rel=1e-6)
    assert max(abs(v) for v in result.residuals.values()) < 1e-6
    assert np.all(result.rotor_throttle_pct < 100.0)
    assert abs(result.theta_deg) < 1e-6 and abs(result.phi_deg) < 1e-6
    # R1L out with the pseudo-inverse: the error names the rotor and the limit
    with pytest.raises(AnalysisError, match=r"rotor R2L needs \d+ rad/s, beyond omega_max 1980"):
        trim(apply_failure(reference_aircraft, catalogue.case("rotor-out.r1l")), TrimCondition())
    # with the hover-optimised thrust column it trims
    best = trim(
        apply_failure(reference_aircraft, catalogue.case("rotor-out.r1l.max-margin")),
        TrimCondition(),
    )
    assert 95.0 < np.max(best.rotor_throttle_pct) < 100.0


def test_stuck_motor_trim_names_the_limit(reference_aircraft, catalogue):
    failed = apply_failure(reference_aircraft, catalogue.case("motor-stuck.r3r"))
    vehicle = build_vehicle(failed)
    assert vehicle.omega_max_rad_s[5] == pytest.approx(0.7 * 1980.0)
    assert vehicle.omega_min_rad_s[5] == pytest.approx(0.7 * 1980.0, rel=1e-8)
    with pytest.raises(AnalysisError, match=r"rotor R3R needs \d+ rad/s, beyond omega_max 1386"):
        trim(failed, TrimCondition())


def test_rotor_out_transient_recovers_with_thrust_margin(reference_aircraft, catalogue):
    light = _with_mass(reference_aircraft, 5.0)
    result = failure_transient(light, catalogue.case("rotor-out.r4r"), t_fail_s=0.2, duration_s=2.5)
    assert result.detection_delay_s == 0.1
    assert result.time_to_recover_s is not None and 0.3 < result.time_to_recover_s < 1.5
    assert result.peak_theta_deg > 1.0 and result.peak_q_deg_s > 5.0
    assert result.saturation_fraction == 0.0 and result.min_headroom_pct > 0.0
    assert result.time_to_depart_s is None
    assert result.failed_trim is not None and "R4R" not in result.failed_trim["rotor_throttle_pct"]
    # the record is at trim before the failure, then the rotor spins down
    before = result.t_s < 0.2
    r4r = result.state_names.index("omega_R4R")
    assert np.ptp(result.x[before, r4r]) == 0.0 and result.x[-1, r4r] < 1.0
    # a longer detection delay gives a larger upset
    late = failure_transient(
        light, catalogue.case("rotor-out.r4r"), t_fail_s=0.2, duration_s=0.8, detection_delay_s=0.3
    )
    assert late.peak_theta_deg > result.peak_theta_deg


def test_reference_vehicle_does_not_recover_from_r1l_out(reference_aircraft, catalogue):
    result = failure_transient(
        reference_aircraft, catalogue.case("rotor-out.r1l"), t_fail_s=0.2, duration_s=1.5
    )
    assert result.time_to_recover_s is None and "did not recover" in result.reason
    assert result.time_to_depart_s is not None and result.time_to_depart_s < 1.3
    assert result.failed_trim is None and "R2L" in result.failed_trim_error
    assert result.saturation_fraction > 0.5
    with pytest.raises(InputError, match="no sudden-failure transient"):
        failure_transient(reference_aircraft, catalogue.case("added-delay.computation"))
