"""Fidelity test cards on the reference vehicle: the interference question of the Politecnico di
Milano study."""

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from hqcert.assess.plan import FidelityEntry
from hqcert.cli.main import main
from hqcert.dynamics.simulate import simulate
from hqcert.dynamics.trim import TrimCondition, trim
from hqcert.fidelity.cards import snapshot_test, time_history_test
from hqcert.fidelity.tolerances import load_tolerances
from hqcert.ftm.signals import step
from hqcert.resources import example_plan

TOLERANCES = load_tolerances()
STEP = {"name": "d_lon", "amplitude_pct": 20.0, "start_s": 1.0, "duration_s": 5.0}


@pytest.fixture(scope="module")
def trims(reference_aircraft):
    return {
        on: trim(reference_aircraft, TrimCondition(speed_m_s=6.0, interference=on))
        for on in (True, False)
    }


def _snapshot_file(tmp_path, result, shift=None):
    values = {
        f"throttle_{n}": float(v)
        for n, v in zip(result.rotor_names, result.rotor_throttle_pct, strict=True)
    }
    values |= {
        "pitch_attitude": result.theta_deg,
        "bank_attitude": result.phi_deg,
        "mean_rotor_speed": float(np.mean(result.rotor_throttle_pct)),
    }
    for name, delta in (shift or {}).items():
        values[name] += delta
    units = {k: "%" for k in values} | {"pitch_attitude": "deg", "bank_attitude": "deg"}
    path = tmp_path / "snapshot.yaml"
    path.write_text(
        yaml.safe_dump({"snapshots": [{"condition": "6 m/s", "values": values, "units": units}]})
    )
    return path


def _entry(**fields):
    base = {"id": "t", "test": "2.b.1", "condition": "6 m/s", "kind": "snapshot", "reference": "x"}
    return FidelityEntry(**(base | fields))


def test_identical_snapshot_passes_every_check(reference_aircraft, trims, tmp_path):
    card = snapshot_test(
        _entry(),
        TOLERANCES.get("2.b.1"),
        reference_aircraft,
        trims[True],
        _snapshot_file(tmp_path, trims[True]),
        "same",
    )
    assert card.passed and len(card.checks) == 11
    assert max(abs(c.worst_excursion) for c in card.checks) == 0.0


def test_a_throttle_just_beyond_five_percent_fails_only_that_rotor(
    reference_aircraft, trims, tmp_path
):
    path = _snapshot_file(tmp_path, trims[True], {"throttle_R3L": 5.01, "pitch_attitude": 1.49})
    card = snapshot_test(
        _entry(), TOLERANCES.get("2.b.1"), reference_aircraft, trims[True], path, "same"
    )
    failed = [c.signal for c in card.checks if not c.passed]
    assert failed == ["throttle_R3L"]
    r3l = next(c for c in card.checks if c.signal == "throttle_R3L")
    assert r3l.band == pytest.approx(5.0) and r3l.worst_excursion == pytest.approx(-5.01)


def test_model_without_interference_leaves_the_collective_band_on_rows_2_and_4(
    reference_aircraft, trims, tmp_path
):
    """Reference: the model with interference (no noise); model under test: without."""
    card = snapshot_test(
        _entry(),
        TOLERANCES.get("2.b.1"),
        reference_aircraft,
        trims[False],
        _snapshot_file(tmp_path, trims[True]),
        "without interference",
    )
    failed = sorted(c.signal for c in card.checks if not c.passed)
    assert failed == ["throttle_R2L", "throttle_R2R", "throttle_R4L", "throttle_R4R"]
    worst = card.worst
    assert worst.worst_excursion == pytest.approx(-7.33, abs=0.02)  # 70.74 % against 78.07 %


def _reference_csv(tmp_path, aircraft, result, offset_s, q_shift_deg_s=0.0):
    t = np.arange(0.0, 5.0, 0.005)
    frame = simulate(aircraft, result, t, {"d_lon": step(t, 20.0, 1.0)}).dataframe()
    q = np.degrees(frame["q"].to_numpy()) + q_shift_deg_s * (t >= 1.0)
    rows = np.column_stack(
        [
            t,
            np.interp(t + offset_s, t, frame["d_lon"]),
            np.interp(t + offset_s, t, q),
            np.interp(t + offset_s, t, frame["theta_deg"]),
        ]
    )
    path = tmp_path / "ref.csv"
    np.savetxt(
        path,
        rows,
        delimiter=",",
        header="time_s,d_lon [%],q [deg/s],theta [deg]",
        comments="",
        fmt="%.9f",
    )
    return path


@pytest.mark.slow
def test_time_history_alignment_finds_the_offset_and_identical_data_pass(
    reference_aircraft, trims, tmp_path
):
    path = _reference_csv(tmp_path, reference_aircraft, trims[True], offset_s=0.05)
    entry = _entry(kind="time_history", test="2.b.3.a", signals=("q", "theta"), input=STEP)
    card = time_history_test(
        entry, TOLERANCES.get("2.b.3.a"), reference_aircraft, trims[True], path, "same"
    )
    assert card.alignment["offset_s"] == pytest.approx(0.05, abs=0.005)
    assert card.passed
    assert max(c.worst_ratio for c in card.checks) < 0.05


@pytest.mark.slow
def test_pitch_rate_shifted_beyond_its_band_fails_only_pitch_rate(
    reference_aircraft, trims, tmp_path
):
    # the 2 deg/s absolute band rules where 10 % of the reference rate is smaller
    path = _reference_csv(tmp_path, reference_aircraft, trims[True], 0.0, q_shift_deg_s=2.2)
    entry = _entry(kind="time_history", test="2.b.3.a", signals=("q", "theta"), input=STEP)
    card = time_history_test(
        entry, TOLERANCES.get("2.b.3.a"), reference_aircraft, trims[True], path, "same"
    )
    verdicts = {c.signal: c.passed for c in card.checks}
    assert verdicts == {"q": False, "theta": True}


@pytest.mark.slow
def test_fidelity_cli_on_the_example(capsys):
    assert main(["fidelity", str(example_plan()), "--json"]) == 0  # the failing card is not gated
    cards = {c["id"]: c for c in json.loads(capsys.readouterr().out)}
    assert cards["trim-6ms-without-interference"]["passed"] is False
    assert cards["trim-6ms-with-interference"]["passed"] is True
    assert cards["pitch-step-6ms-without-interference"]["alignment"]["offset_s"] == pytest.approx(
        0.05, abs=0.005
    )
    for card in cards.values():  # generated from the model: declared, shown, never sourced
        assert (card["origin"], card["evidence"]) == ("synthetic", "synthetic")
        assert "Not flight data" in card["origin_description"]


def test_fidelity_cli_plan_without_fidelity_exits_2(capsys):
    from pathlib import Path

    fast = Path(__file__).resolve().parent / "data" / "plan-fast.yaml"
    assert main(["fidelity", str(fast)]) == 2
    assert "no fidelity entries" in capsys.readouterr().err


def _frequency_reference(tmp_path, linear, gain_offset_db=0.0):
    omega = np.logspace(np.log10(3.0), np.log10(25.0), 120)
    h = linear.siso_response("theta", "d_lon")(omega)
    rows = np.column_stack(
        [
            omega,
            20 * np.log10(np.abs(h)) + gain_offset_db,
            np.degrees(np.unwrap(np.angle(h))),
            np.ones_like(omega),
        ]
    )
    path = tmp_path / "frf.csv"
    np.savetxt(
        path,
        rows,
        delimiter=",",
        header="omega_rad_s,gain_db,phase_deg,coherence",
        comments="",
        fmt="%.12g",
    )
    return path


def test_frequency_card_cost_is_zero_for_identical_and_known_for_an_offset(
    reference_aircraft, trims, tmp_path
):
    from hqcert.dynamics.linearize import linearize_closed_loop
    from hqcert.fidelity.cards import frequency_test

    linear = linearize_closed_loop(reference_aircraft, trims[False])
    entry = _entry(kind="frequency_response", axis="pitch", test=None)
    same = frequency_test(
        entry, reference_aircraft, trims[False], _frequency_reference(tmp_path, linear), "same"
    )
    assert same.passed and same.checks[0].worst_excursion == pytest.approx(0.0, abs=1e-9)
    shifted = frequency_test(
        entry,
        reference_aircraft,
        trims[False],
        _frequency_reference(tmp_path, linear, gain_offset_db=3.0),
        "same",
    )
    weight = (1.58 * (1 - np.exp(-1.0))) ** 2
    assert shifted.checks[0].worst_excursion == pytest.approx(20 * weight * 9.0, rel=1e-6)
    assert not shifted.checks[0].passed  # J about 179 > 100


def test_fidelity_cli_on_one_data_file(capsys):
    from hqcert.resources import data_dir

    data = data_dir("models") / "polimi-evtol" / "reference" / "trim-6ms.yaml"
    args = ["fidelity", str(data), "--test", "2.b.1", "--speed-m-s", "6", "--json"]
    assert main([*args, "--interference", "off"]) == 1  # gated: rows 2 and 4 fail
    card = json.loads(capsys.readouterr().out)[0]
    assert [c["signal"] for c in card["checks"] if not c["passed"]] == [
        "throttle_R2L",
        "throttle_R2R",
        "throttle_R4L",
        "throttle_R4R",
    ]
    assert main([*args, "--interference", "on"]) == 0


def test_a_snapshot_unit_of_the_wrong_kind_is_bad_input_not_a_failed_check(tmp_path, capsys):
    from hqcert.cli.main import main

    source = Path(__file__).resolve().parent.parent / "models/polimi-evtol/reference/trim-6ms.yaml"
    text = source.read_text().replace("throttle_R1L: '%'", "throttle_R1L: deg", 1)
    (tmp_path / "trim.yaml").write_text(text)
    argv = ["fidelity", str(tmp_path / "trim.yaml"), "--test", "2.b.1", "--speed-m-s", "6"]
    assert main(argv) == 2  # a throttle in degrees: not a fidelity failure (exit 1)
    err = capsys.readouterr().err
    assert "snapshots.0.units.throttle_R1L: unit 'deg' is not a unit of" in err
