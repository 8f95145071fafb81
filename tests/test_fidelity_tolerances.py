"""Tests of the CS-FSTD(H) tolerance file and of the tolerance engine.

Expected bands and features are computed by hand from the rules of the reference fidelity.md and
the numbers of cs-fstd-h-tolerances.yaml; the encoded file is compared with that shared table.
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import numpy as np
import pytest
import yaml

from hqcert.errors import InputError
from hqcert.fidelity.bands import band, compare_snapshot, compare_time_history
from hqcert.fidelity.evaluation import evaluate_test, transport_delay
from hqcert.fidelity.free_response import free_response, response_features, zero_crossings
from hqcert.fidelity.stability import NonOscillatoryResponse, dynamic_stability
from hqcert.fidelity.tolerances import (
    ENGINEERING_REFERENCE_FRACTION,
    EvaluationContext,
    load_tolerances,
)
from hqcert.metrics.modes import Mode
from hqcert.resources import data_dir

SHARED = Path(__file__).resolve().parents[2] / "shared" / "reference"
SHARED_TABLE = SHARED / "cs-fstd-h-tolerances.yaml"
needs_shared = pytest.mark.skipif(
    not SHARED_TABLE.is_file(), reason="shared reference cs-fstd-h-tolerances.yaml not available"
)
TOLERANCE_FILE = data_dir("requirements") / "cs-fstd-h.yaml"
# Check fields kept verbatim from the shared table.
KEPT = ("quantity", "unit", "abs", "rel", "rel_basis", "rule", "alternative_group", "window_s")
KEPT += ("max", "note", "applies", "also")


@pytest.fixture(scope="module")
def library():
    return load_tolerances()


@pytest.fixture(scope="module")
def shared():
    return yaml.safe_load(SHARED_TABLE.read_text(encoding="utf-8"))


def _text(value: str) -> str:
    return " ".join(value.split())


# --------------------------------------------------------------------------------------------
# The file


def test_bundled_file_has_46_tests_sourced_exactly_when_confidence_is_high(library):
    assert library.file == TOLERANCE_FILE
    assert len(library.tests) == 46
    for test in library.tests:
        assert test.status == ("sourced" if test.confidence == "high" else "provisional"), test.id
        assert (test.caveat is None) == (test.status == "sourced")
    assert {t.id for t in library.tests if t.status == "provisional"} == {"1.c.2", "2.a.1", "2.a.2"}


def _expected_checks(test: dict) -> list[dict]:
    """The shared table's checks, its one nested alternative written as a group member."""
    checks = []
    for check in test["checks"]:
        check = dict(check)
        alternative = check.pop("alternative", None)
        if alternative is None:
            checks.append(check)
            continue
        check["alternative_group"] = "speed_change"
        note = f"the source's alternative to {check['quantity']}"
        checks += [
            check,
            {
                **alternative,
                "rule": check["rule"],
                "alternative_group": "speed_change",
                "note": note,
            },
        ]
    return checks


@needs_shared
def test_every_test_and_check_matches_the_shared_table(library, shared):
    assert library.ids == tuple(t["id"] for t in shared["tests"])
    for expected in shared["tests"]:
        test = library.get(expected["id"])
        for key in ("name", "section", "flight_condition", "source", "confidence"):
            assert getattr(test, key) == expected[key], (test.id, key)
        for key in ("levels_note", "note"):
            assert getattr(test, key) == expected.get(key), (test.id, key)
        levels = expected["levels_faa_ffs"]
        assert test.levels_faa_ffs == (None if levels is None else tuple(levels)), test.id
        evtol = expected.get("applicable_evtol", True)
        if isinstance(evtol, str):
            assert (test.applicable_evtol, test.applicable_evtol_note) == (
                "partial",
                "rotor/propulsor speed governing",
            )
            assert evtol == "partial (rotor/propulsor speed governing)"
        else:
            assert test.applicable_evtol is evtol, test.id

        table_checks = [c for c in test.checks if c.source is None]
        checks = _expected_checks(expected)
        assert [c.quantity for c in table_checks] == [c["quantity"] for c in checks], test.id
        for check, source in zip(table_checks, checks, strict=True):
            where = (test.id, check.quantity)
            for key in KEPT:
                value = getattr(check, key)
                if key == "rel" and check.rel_per_period_index is not None:
                    value = f"{check.rel_per_period_index:.2f}*(n+1)"
                assert value == source.get(key), (*where, key)
            si = None if check.abs_si is None else check.abs_si.model_dump()
            assert si == source.get("abs_si"), where
            percent = check.rel_basis == "full_scale" and check.unit in (
                "percent",
                "percent_travel",
            )
            assert check.full_scale == (100.0 if percent else None), where


@needs_shared
def test_control_dynamics_numbers_and_semantics_match_the_shared_table(library, shared):
    method, source = library.control_dynamics, shared["control_dynamics_method"]
    for key in ("source", "procedure"):
        assert getattr(method, key) == source[key]
    for key in ("significant_overshoot_threshold", "residual_band_T_Ad", "T_P0", "T_P1", "T_P2"):
        assert getattr(method, key) == source[key], key
    assert method.overshoot_count_tolerance == source["overshoot_count_tolerance"] == 1
    assert method.overdamped_time_to_90pct_tolerance == source["overdamped_time_to_90pct_tolerance"]
    assert f"{method.T_Pn_per_index:.2f}*(n+1)" == source["T_Pn"]
    # "T_An: 0.10 of A1": A1-based tolerances, 0.10 for the first overshoot; the 2.a.5 row gives
    # 0.20 for the later ones.
    fraction, basis = source["T_An"].split(" of ")
    assert (float(fraction), basis) == (method.T_A1, "A1")
    row = {
        c["quantity"]: c for c in next(t for t in shared["tests"] if t["id"] == "2.a.5")["checks"]
    }
    assert method.T_An == row["subsequent_overshoot_amplitude"]["rel"] == 0.2
    assert method.T_A1 == row["first_overshoot_amplitude"]["rel"]
    overdamped = library.get("2.a.5").check("time_to_90_percent")
    assert overdamped.source is not None
    assert overdamped.rel == source["overdamped_time_to_90pct_tolerance"]

    semantics, text = library.tolerance_semantics, shared["tolerance_semantics"]
    for key in ("greater_of", "either_may_be_used", "time_histories", "low_speed_airspeed"):
        assert _text(getattr(semantics, key)) == _text(text[key]), key
    assert _text(semantics.non_flight_test_reference) == _text(text["non_flight_test_reference"])
    for key, value in text["rel_basis"].items():
        assert _text(getattr(semantics.rel_basis, key)) == _text(value), key
    assert {k: _text(v) for k, v in library.sources.items()} == {
        k: _text(v) for k, v in shared["sources"].items()
    }
    # a note with ": " in it reads as a one-entry mapping in the shared file
    notes = [
        n if isinstance(n, str) else "".join(f"{k}: {v}" for k, v in n.items())
        for n in shared["notes"]
    ]
    assert [_text(n) for n in library.notes[:3]] == [_text(n) for n in notes]


def test_evtol_mapping_is_stated_in_the_file(library):
    mapping = library.evtol_mapping
    assert mapping["collective_control_position"].evtol_quantity == "heave_command"
    assert mapping["torque"].evtol_quantity == "total_shaft_power"
    assert mapping["torque"].alternatives == ("mean_rotor_speed",)
    assert mapping["rotor_speed"].evtol_quantity == "rotor_speed_per_rotor"
    sticks = {
        "longitudinal_control_position": "longitudinal_stick_position",
        "lateral_control_position": "lateral_stick_position",
        "directional_control_position": "pedal_position",
    }
    for quantity, name in sticks.items():
        assert (mapping[quantity].evtol_quantity, mapping[quantity].unit) == (
            name,
            "percent_travel",
        )
    assert library.aliases["torque"] == ("total_shaft_power", "mean_rotor_speed")


def _write(tmp_path: Path, data: dict) -> Path:
    file = tmp_path / "tolerances.yaml"
    file.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return file


def _raw() -> dict:
    return yaml.safe_load(TOLERANCE_FILE.read_text(encoding="utf-8"))


def _unknown_check_key(data):
    data["tests"][0]["checks"][0]["tolerance"] = 1.0


def _status_not_from_confidence(data):
    data["tests"][1]["status"] = "provisional"


def _greater_of_without_rule(data):
    data["tests"][4]["checks"][0].pop("rule")


def _missing_source(data):
    data["tests"][0].pop("source")


def _period_tolerances_disagree(data):
    data["control_dynamics"]["T_P1"] = 0.25


def _delay_limit_not_in_ms(data):
    data["tests"][-1]["checks"][0]["unit"] = "s"


@pytest.mark.parametrize(
    ("mutate", "field", "message"),
    [
        (_unknown_check_key, "tests.0.checks.0.tolerance", "unknown key"),
        (_status_not_from_confidence, "tests.1", "status must be 'sourced' for confidence"),
        (_greater_of_without_rule, "tests.4.checks.0", "need rule greater_of"),
        (_missing_source, "tests.0.source", "Field required"),
        (_period_tolerances_disagree, "control_dynamics", "T_P1 = 0.25 disagrees"),
        (_delay_limit_not_in_ms, "tests.45.checks.0", "is in unit ms"),
    ],
)
def test_malformed_file_is_refused_naming_file_and_field(tmp_path, mutate, field, message):
    data = _raw()
    mutate(data)
    file = _write(tmp_path, data)
    with pytest.raises(InputError, match=message) as error:
        load_tolerances(file)
    assert error.value.file == str(file)
    assert error.value.field == field


def test_malformed_yaml_and_unknown_id_are_input_errors(tmp_path, library):
    file = tmp_path / "broken.yaml"
    file.write_text("tests: [\n", encoding="utf-8")
    with pytest.raises(InputError, match="malformed YAML") as error:
        load_tolerances(file)
    assert error.value.file == str(file)
    with pytest.raises(InputError, match=re.escape("close ids: 2.b.3.a, 2.b.3.b")):
        library.get("2.b.3")


# --------------------------------------------------------------------------------------------
# Bands


def test_greater_of_rule_both_branches(library):
    pitch_rate = library.get("2.b.3.a").check("pitch_rate")  # ±10 % or ±2 deg/s
    assert band(pitch_rate, reference_value=15.0) == pytest.approx(2.0)  # 1.5 < 2: abs wins
    assert band(pitch_rate, reference_value=-30.0) == pytest.approx(3.0)  # 3 > 2: rel wins
    np.testing.assert_allclose(band(pitch_rate, reference_value=[0.0, 10.0, 30.0]), [2, 2, 3])


def test_full_scale_percentage_is_not_a_percentage_of_the_local_value(library):
    collective = library.get("1.d").check("collective_control_position")  # ±5 % of travel
    assert band(collective) == pytest.approx(5.0)  # 5 % of 100 % travel, whatever the position
    assert band(collective, reference_value=40.0) == pytest.approx(5.0)  # not 5 % of 40 = 2
    assert band(collective, full_scale=80.0) == pytest.approx(4.0)
    time = library.get("1.b.4").check("time")  # ±10 % of the reference value (local)
    assert band(time, reference_value=40.0) == pytest.approx(4.0)
    fuel_flow = library.get("1.a.1.a").check("fuel_flow")  # no full scale in the file
    with pytest.raises(InputError, match="give full_scale"):
        band(fuel_flow)
    assert band(fuel_flow, full_scale=300.0) == pytest.approx(30.0)


def test_change_from_trim_and_reference_change(library):
    position = library.get("2.c.2").check("longitudinal_control_position")  # 0.25 in or 10 %
    assert band(position, reference_value=3.0, trim_value=1.0) == pytest.approx(0.25)  # 0.2
    assert band(position, reference_value=-4.0, trim_value=1.0) == pytest.approx(0.5)  # 0.1·5
    with pytest.raises(InputError, match="trim value"):
        band(position, reference_value=3.0)
    turbine = library.get("1.a.2").check("power_turbine_speed_change")  # 10 % of the change
    assert band(turbine, reference_change=-4.0) == pytest.approx(0.4)
    with pytest.raises(InputError, match="reference change"):
        band(turbine)


def test_engineering_reference_band_is_20_percent_of_the_flight_test_band(library):
    pitch_rate = library.get("2.b.3.a").check("pitch_rate")
    assert ENGINEERING_REFERENCE_FRACTION == 0.2
    assert band(pitch_rate, reference_value=30.0, engineering_reference=True) == pytest.approx(0.6)
    assert band(pitch_rate, reference_value=5.0, engineering_reference=True) == pytest.approx(0.4)
    collective = library.get("1.d").check("collective_control_position")
    assert band(collective, engineering_reference=True) == pytest.approx(1.0)


def test_si_band_uses_the_tables_si_equivalent(library):
    climb = library.get("1.c.1").check("vertical_velocity")  # 100 ft/min (0.5 m/s) or 10 %
    assert band(climb, reference_value=500.0) == pytest.approx(100.0)
    assert band(climb, reference_value=2.0, si_units=True) == pytest.approx(0.5)
    assert band(climb, reference_value=8.0, si_units=True) == pytest.approx(0.8)


def test_period_tolerance_grows_with_the_period_index(library):
    period = library.get("2.a.5").check("period_n")
    np.testing.assert_allclose(
        band(period, reference_value=[2.0, 2.0, 2.0], period_index=[1, 2, 3]), [0.4, 0.6, 0.8]
    )
    with pytest.raises(ValueError, match="per-level maximum"):
        band(library.get("4.a.2").checks[0])


# --------------------------------------------------------------------------------------------
# Comparisons and test verdicts

T_S = np.linspace(0.0, 30.0, 601)


def _take_off_signals() -> dict[str, np.ndarray]:
    """Reference time histories of test 1.c.1, in the table's units, eVTOL names where mapped."""
    ramp = np.clip(T_S / 10.0, 0.0, 1.0)
    return {
        "airspeed": 40.0 * ramp,
        "altitude": 200.0 * ramp**2,
        "total_shaft_power": 80.0 + 5.0 * np.sin(0.3 * T_S),
        "rotor_speed_per_rotor": np.column_stack([100.0 + 0.2 * k * ramp for k in range(4)]),
        "vertical_velocity": 600.0 * ramp,
        "pitch_attitude": -5.0 * ramp,
        "bank_attitude": 0.5 * np.sin(0.2 * T_S),
        "heading": 90.0 + 0.0 * T_S,
        "longitudinal_stick_position": 50.0 + 10.0 * ramp,
        "lateral_stick_position": 50.0 + 0.0 * T_S,
        "pedal_position": 50.0 - 5.0 * ramp,
        "heave_command": 40.0 + 20.0 * ramp,
    }


def _signals(reference: dict[str, np.ndarray], model: dict[str, np.ndarray] | None = None):
    model = reference if model is None else model
    return {name: (T_S, model[name], reference[name]) for name in reference}


def test_identical_data_pass_every_check(library):
    test = library.get("1.c.1")
    reference = _take_off_signals()
    result = evaluate_test(test, _signals(reference), library.context())
    assert result.passed
    assert [c.status for c in result.checks] == ["passed"] * len(test.checks)
    assert result.check("torque").data_name == "total_shaft_power"
    assert result.check("rotor_speed").data_name == "rotor_speed_per_rotor"
    assert result.check("pitch_attitude").comparison.worst_ratio == 0.0
    json.dumps(result.to_dict())


@pytest.mark.parametrize(
    ("name", "quantity", "tolerance"),
    [
        ("pitch_attitude", "pitch_attitude", 1.5),  # abs ±1.5 deg
        ("heave_command", "collective_control_position", 10.0),  # 10 % of 100 % travel
        ("altitude", "altitude", 20.0),  # abs ±20 ft
    ],
)
def test_shift_just_beyond_one_tolerance_fails_exactly_that_check(
    library, name, quantity, tolerance
):
    test = library.get("1.c.1")
    reference = _take_off_signals()
    for factor, expected in ((1.001, "failed"), (0.999, "passed")):
        model = dict(reference)
        model[name] = reference[name] + factor * tolerance
        result = evaluate_test(test, _signals(reference, model), library.context())
        statuses = {c.quantity: c.status for c in result.checks}
        assert statuses.pop(quantity) == expected
        assert set(statuses.values()) == {"passed"}
        assert result.verdict == expected
        assert result.check(quantity).comparison.worst_ratio == pytest.approx(factor)


def test_shift_beyond_a_per_sample_greater_of_band_fails(library):
    test = library.get("1.c.1")
    reference = _take_off_signals()
    # vertical velocity: 100 ft/min or 10 %; at 600 ft/min the band is 60 -> 100, at t = 0 it is
    # 100: a bump of 101 ft/min at t = 15 s (reference 600) fails, 99 passes.
    at = int(np.searchsorted(T_S, 15.0))
    for bump, expected in ((101.0, "failed"), (99.0, "passed")):
        model = dict(reference)
        model["vertical_velocity"] = reference["vertical_velocity"].copy()
        model["vertical_velocity"][at] += bump
        check = evaluate_test(test, _signals(reference, model)).check("vertical_velocity")
        assert check.status == expected
        assert check.comparison.worst_time_s == pytest.approx(15.0)
        assert check.comparison.band == pytest.approx(100.0)


def test_noise_within_tolerance_passes(library):
    test = library.get("1.c.1")
    reference = _take_off_signals()
    rng = np.random.default_rng(7)
    bands = {"airspeed": 3.0, "altitude": 20.0, "pitch_attitude": 1.5, "bank_attitude": 2.0}
    bands |= {"heading": 2.0, "vertical_velocity": 100.0, "total_shaft_power": 3.0}
    bands |= {"rotor_speed_per_rotor": 1.5}
    bands |= dict.fromkeys(
        ("longitudinal_stick_position", "lateral_stick_position", "pedal_position"), 10.0
    )
    bands["heave_command"] = 10.0
    model = {
        name: values + rng.uniform(-0.9, 0.9, values.shape) * bands[name]
        for name, values in reference.items()
    }
    result = evaluate_test(test, _signals(reference, model), library.context())
    assert result.passed, result.reason
    ratios = [c.comparison.worst_ratio for c in result.checks]
    assert 0.5 < max(ratios) <= 0.9


def test_per_rotor_speeds_are_each_compared(library):
    test = library.get("1.c.1")
    reference = _take_off_signals()
    model = dict(reference)
    model["rotor_speed_per_rotor"] = reference["rotor_speed_per_rotor"].copy()
    model["rotor_speed_per_rotor"][300, 2] += 2.0  # 1.5 % of 100 % is the band
    check = evaluate_test(test, _signals(reference, model), library.context()).check("rotor_speed")
    assert check.status == "failed"
    assert (check.comparison.worst_index, check.comparison.worst_channel) == (300, 2)
    assert check.comparison.worst_time_s == pytest.approx(T_S[300])
    assert check.comparison.worst_ratio == pytest.approx(2.0 / 1.5)


def test_missing_data_is_not_assessed_never_a_pass(library):
    test = library.get("1.c.1")
    signals = _signals(_take_off_signals())
    del signals["heading"]
    result = evaluate_test(test, signals, library.context())
    assert result.verdict == "not_assessed"
    assert not result.passed
    assert result.check("heading").status == "not_assessed"
    assert result.check("heading").reason == "no data for heading"
    assert result.reason == "not assessed: heading"
    torque = evaluate_test(test, signals).check("torque")  # without the eVTOL names
    assert (torque.status, torque.reason) == ("not_assessed", "no data for torque")


def test_time_history_result_reports_the_worst_sample_and_the_window():
    t = np.linspace(0.0, 10.0, 101)
    reference = np.sin(t)
    model = reference.copy()
    model[30] += 0.4
    model[70] -= 0.1
    result = compare_time_history(t, model, reference, 0.2)
    assert not result.passed
    assert (result.worst_time_s, result.worst_index) == (pytest.approx(3.0), 30)
    assert result.worst_excursion == pytest.approx(0.4)
    assert (result.worst_ratio, result.band) == (pytest.approx(2.0), 0.2)
    assert result.window_s == (0.0, 10.0)
    inside = compare_time_history(t, model, reference, 0.2, window_s=2.0)
    assert inside.passed and inside.window_s == (0.0, 2.0) and inside.n_compared == 21
    snapshot = compare_snapshot([1.0, 2.0, 3.0], [1.0, 2.5, 3.0], [1.0, 0.4, 1.0])
    assert not snapshot.passed and snapshot.worst_index == 1 and snapshot.worst_time_s is None
    with pytest.raises(InputError, match="increase strictly"):
        compare_time_history(t[::-1], model, reference, 0.2)


def test_alternative_group_passes_when_any_member_passes(library):
    test = library.get("2.c.2")  # position (0.25 in or 10 % of change from trim) OR force
    context = EvaluationContext(trim_value={"longitudinal_control_position": 0.0})
    trims = np.array([-2.0, 0.0, 2.0])  # reference position at three speeds [in]; band 0.25
    forces = np.array([-4.0, 0.0, 4.0])  # reference force [lbf]; band 0.5
    cases = {
        (0.3, 0.4): ("failed", "passed", "passed"),
        (0.2, 0.6): ("passed", "failed", "passed"),
        (0.3, 0.6): ("failed", "failed", "failed"),
    }
    for (dx, df), (position, force, verdict) in cases.items():
        signals = {
            "longitudinal_control_position": (None, trims + dx, trims),
            "longitudinal_control_force": (None, forces + df, forces),
        }
        result = evaluate_test(test, signals, context)
        assert result.check("longitudinal_control_position").status == position
        assert result.check("longitudinal_control_force").status == force
        assert result.verdict == verdict
        assert result.groups == {"longitudinal": verdict}
    failing_position = {"longitudinal_control_position": (None, trims + 0.3, trims)}
    result = evaluate_test(test, failing_position, context)
    assert result.groups == {"longitudinal": "not_assessed"}
    assert result.verdict == "not_assessed"


def test_control_dynamics_row_with_snapshot_features(library):
    test = library.get("2.a.5")
    context = EvaluationContext(response="oscillatory")
    signals = {
        "time_to_first_zero_crossing": (None, 0.54, 0.5),  # ±10 %: 0.05
        "period_n": (None, [2.39, 2.59], [2.0, 2.0]),  # P1 ±20 %: 0.4, P2 ±30 %: 0.6
        "first_overshoot_amplitude": (None, 0.65, 0.6),  # ±10 %: 0.06
        "subsequent_overshoot_amplitude": (None, [0.47], [0.36]),  # ±20 % of A1 = 0.12
        "number_of_significant_overshoots": (None, 5, 4),  # ±1
    }
    result = evaluate_test(test, signals, context)
    assert result.passed, result.reason
    assert result.check("time_to_90_percent").status == "not_applicable"
    assert result.check("subsequent_overshoot_amplitude").comparison.band == pytest.approx(0.12)
    signals["period_n"] = (None, [2.39, 2.61], [2.0, 2.0])
    assert evaluate_test(test, signals, context).reason == "failed: period_n"


def test_delay_checks_in_a_test_need_the_level(library):
    test = library.get("4.a.2")
    signals = {"transport_delay_after_controller_movement": (None, 120.0, None)}
    assert evaluate_test(test, signals, EvaluationContext(level="B")).passed
    assert evaluate_test(test, signals, EvaluationContext(level="C")).verdict == "failed"
    unknown = evaluate_test(test, signals).check("transport_delay_after_controller_movement")
    assert (unknown.status, unknown.reason) == ("not_assessed", "give the FFS level")


def test_transport_delay_limits_per_level():
    assert transport_delay(0.150, "B").passed
    assert not transport_delay(0.151, "B").passed
    assert transport_delay(0.100, "C").passed
    result = transport_delay(0.101, "D")
    assert not result.passed and result.limit_s == pytest.approx(0.100)
    with pytest.raises(InputError, match="no transport_delay_after_controller_movement limit"):
        transport_delay(0.05, "A")


# --------------------------------------------------------------------------------------------
# Control dynamics: free response

T_FREE = np.linspace(0.0, 40.0, 40001)


def _damped(zeta: float, period_s: float, t: np.ndarray = T_FREE) -> np.ndarray:
    """Released from 1 at t = 0: exp(-σt) cos(ωd t), zero crossings at (2k+1)/4 periods."""
    omega_d = 2.0 * math.pi / period_s
    sigma = zeta * omega_d / math.sqrt(1.0 - zeta**2)
    return np.exp(-sigma * t) * np.cos(omega_d * t)


def _comparison(result, name):
    return next(c for c in result.comparisons if c.name == name)


def test_features_of_a_damped_sinusoid():
    zeta, period = 0.1, 2.0
    features = response_features(T_FREE, 3.0 + _damped(zeta, period))
    assert features.steady_state == pytest.approx(3.0, abs=1e-6)
    assert features.initial_displacement == pytest.approx(1.0, abs=1e-6)
    assert features.time_to_first_zero_crossing_s == pytest.approx(0.5, abs=1e-4)  # P/4
    np.testing.assert_allclose(features.periods_s, period, atol=1e-4)
    # successive overshoots alternate in sign, in the ratio exp(-σ P/2)
    ratio = math.exp(-zeta * math.pi / math.sqrt(1.0 - zeta**2))
    overshoots = np.asarray(features.overshoots)
    np.testing.assert_allclose(overshoots[1:] / overshoots[:-1], -ratio, rtol=1e-3)
    significant = np.abs(overshoots) > 0.05
    assert features.significant_overshoots == int(significant.sum()) > 3


def test_hysteresis_ignores_noise_crossings_near_the_steady_state():
    t = np.linspace(0.0, 10.0, 2001)
    clean = np.sin(2.0 * math.pi * t / 4.0)  # crossings at 2, 4, 6, 8 s
    noisy = clean + 0.02 * np.random.default_rng(3).standard_normal(t.size)
    np.testing.assert_allclose(zero_crossings(t, noisy, hysteresis=0.1), [2, 4, 6, 8], atol=0.05)
    assert len(zero_crossings(t, noisy)) > 4


def test_identical_free_responses_pass():
    reference = _damped(0.1, 2.0)
    result = free_response(T_FREE, reference, reference)
    assert result.passed and not result.overdamped
    names = [c.name for c in result.comparisons]
    assert names[:3] == ["P0", "P1", "P2"] and "A1" in names
    assert names[-1] == "significant_overshoots"
    json.dumps(result.to_dict())


def test_period_tolerances_p0_10_percent_pn_10_n_plus_1_percent():
    reference = _damped(0.1, 2.0)
    slow = free_response(T_FREE, _damped(0.1, 2.3), reference)  # every period 15 % longer
    assert not _comparison(slow, "P0").passed  # ±10 %
    assert _comparison(slow, "P1").passed  # ±20 %
    assert _comparison(slow, "P2").passed  # ±30 %
    assert _comparison(slow, "P1").band == pytest.approx(0.4, abs=1e-3)
    assert _comparison(slow, "P3").band == pytest.approx(0.8, abs=1e-3)
    assert _comparison(free_response(T_FREE, _damped(0.1, 2.16), reference), "P0").passed  # 8 %


def _scaled_after(t, values, crossings, start, end, factor):
    """``values`` times ``factor`` between crossings ``start`` and ``end`` (1-based)."""
    scaled = values.copy()
    stop = crossings[end - 1] if end <= len(crossings) else math.inf
    inside = (t > crossings[start - 1]) & (t < stop)
    scaled[inside] *= factor
    return scaled


def test_first_overshoot_within_10_percent_of_a1():
    reference = _damped(0.1, 2.0)
    crossings = response_features(T_FREE, reference).zero_crossings_s
    for factor, passed in ((1.08, True), (1.12, False)):
        model = _scaled_after(T_FREE, reference, crossings, 1, 2, factor)
        result = free_response(T_FREE, model, reference)
        assert _comparison(result, "A1").passed is passed
        assert _comparison(result, "P1").passed and _comparison(result, "A2").passed


def test_later_overshoots_within_20_percent_of_a1_not_of_their_own_amplitude():
    reference = _damped(0.1, 2.0)
    features = response_features(T_FREE, reference)
    a1, a3 = abs(features.overshoots[0]), abs(features.overshoots[2])
    for excess, passed in ((0.15, True), (0.25, False)):  # of A1; 0.15 A1 is > 20 % of A3
        factor = 1.0 + excess * a1 / a3
        model = _scaled_after(T_FREE, reference, features.zero_crossings_s, 3, 4, factor)
        a3_comparison = _comparison(free_response(T_FREE, model, reference), "A3")
        assert a3_comparison.band == pytest.approx(0.2 * a1)
        assert abs(a3_comparison.model_value - a3_comparison.reference_value) > 0.2 * a3
        assert a3_comparison.passed is passed


def test_number_of_significant_overshoots_must_match_within_one():
    reference = _damped(0.1, 2.0)
    features = response_features(T_FREE, reference)
    n = features.significant_overshoots
    for lost, passed in ((1, True), (2, False)):
        # the model settles (0) from the crossing that starts its last overshoots
        model = np.where(T_FREE >= features.zero_crossings_s[n - lost], 0.0, reference)
        count = _comparison(free_response(T_FREE, model, reference), "significant_overshoots")
        assert (count.model_value, count.reference_value) == (n - lost, n)
        assert count.passed is passed


def test_overshoots_below_5_percent_of_the_displacement_do_not_count(library):
    t = np.linspace(0.0, 20.0, 20001)
    # ζ 0.358: overshoots -0.322, 0.0966, -0.0290 of the displacement (ratio 0.300 each)
    response = _damped(0.358, 2.0, t)
    narrow = library.control_dynamics.model_copy(update={"residual_band_T_Ad": 0.01})
    features = response_features(t, response, method=narrow)
    np.testing.assert_allclose(features.overshoots, [-0.322, 0.0966, -0.0290], atol=5e-4)
    assert features.significant_overshoots == 2
    # with the 5 % residual band the third is inside the band: no zero crossing before it
    assert response_features(t, response).overshoots == features.overshoots[:2]


def test_overdamped_time_to_90_percent_within_10_percent():
    tau = 1.5
    reference = np.exp(-T_FREE / tau)
    features = response_features(T_FREE, reference)
    assert features.significant_overshoots == 0
    assert features.time_to_90_percent_s == pytest.approx(tau * math.log(10.0), abs=1e-3)
    for factor, passed in ((1.08, True), (1.12, False)):
        result = free_response(T_FREE, np.exp(-T_FREE / (factor * tau)), reference)
        assert result.overdamped
        assert _comparison(result, "time_to_90_percent").passed is passed
        assert result.passed is passed
    overshooting = free_response(T_FREE, _damped(0.3, 8.0), reference)
    assert not _comparison(overshooting, "significant_overshoots").passed


# --------------------------------------------------------------------------------------------
# Dynamic stability


def _mode(sigma: float, period_s: float = 10.0) -> Mode:
    return Mode.from_eigenvalue(complex(sigma, 2.0 * math.pi / period_s))


def test_long_term_period_within_10_percent(library):
    reference = _mode(-0.05)
    assert dynamic_stability(_mode(-0.05, 10.9), reference).passed
    result = dynamic_stability(_mode(-0.05, 11.1), reference)
    assert result.verdict == "failed" and result.reason == "failed: period"
    assert result.check("non_periodic_pitch_attitude").status == "not_applicable"


def test_time_to_half_or_damping_ratio_either_may_be_used():
    # σ -0.05, ω 0.628 rad/s: ζ 0.0793, t_half 13.86 s
    reference = _mode(-0.05)
    # σ -0.06: t_half 11.55 s (-16.7 %, fails), ζ 0.0951 (Δ 0.016, passes)
    result = dynamic_stability(_mode(-0.06), reference)
    assert result.check("time_to_half_or_double_amplitude").status == "failed"
    assert result.check("damping_ratio").status == "passed"
    assert result.passed and result.groups == {"damping": "passed"}
    # σ -0.5 vs -0.54: t_half -7.4 % (passes), ζ 0.623 vs 0.652 (Δ 0.029, fails)
    result = dynamic_stability(_mode(-0.54), _mode(-0.5))
    assert result.check("time_to_half_or_double_amplitude").status == "passed"
    assert result.check("damping_ratio").status == "failed"
    assert result.passed
    # σ -0.075: t_half 9.24 s (-33 %) and ζ 0.119 (Δ 0.039): both fail
    result = dynamic_stability(_mode(-0.075), reference)
    assert result.verdict == "failed" and result.groups == {"damping": "failed"}


def test_divergent_model_of_a_convergent_reference_fails_time_to_half():
    # ζ ±0.008: Δ 0.016 passes, so the group passes through the damping ratio
    result = dynamic_stability(_mode(0.005), _mode(-0.005))
    check = result.check("time_to_half_or_double_amplitude")
    assert check.status == "failed"
    assert "diverges (time to double)" in check.reason
    assert result.passed


def test_non_oscillatory_response_within_3_deg_and_5_kt_over_20_s():
    t = np.linspace(0.0, 30.0, 301)
    reference = NonOscillatoryResponse(t, {"pitch_attitude": 0.2 * t, "airspeed": 80.0 - 0.5 * t})
    cases = (
        (lambda p: p + 2.9, "passed"),
        (lambda p: p + 3.1 * (np.abs(t - 10.0) < 0.5), "failed"),
        (lambda p: p + 3.1 * (t > 21.0), "passed"),  # beyond the 20 s window
    )
    for change, verdict in cases:
        model = NonOscillatoryResponse(
            t, {"pitch_attitude": change(0.2 * t), "airspeed": 80.0 - 0.5 * t + 4.9}
        )
        result = dynamic_stability(model, reference)
        assert result.verdict == verdict
        assert result.check("period").status == "not_applicable"
        assert result.check("non_periodic_pitch_attitude").data_name == "pitch_attitude"
    mixed = dynamic_stability(_mode(-0.05), reference)
    assert mixed.verdict == "failed"
    assert mixed.reason == (
        "the model response is oscillatory and the reference response is non-oscillatory"
    )
