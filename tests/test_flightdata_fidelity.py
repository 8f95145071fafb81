"""Fidelity cards from flight logs (a ULog and a DataFlash log written by the
tests): the reference aircraft's exact roll response at hover, flown through the roll sweep FTM
with sensor noise, must give a small Tischler cost and pass; the same log with an extra 60 ms
delay in the measured response must fail the cost."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest
import yaml

from flightlogs import microseconds, write_dataflash, write_ulog
from hqcert.assess.plan import FidelityEntry
from hqcert.criteria.ftm_catalogue import load_catalogue
from hqcert.dynamics.simulate import simulate
from hqcert.errors import InputError
from hqcert.fidelity.cards import frequency_test, time_history_test
from hqcert.fidelity.tolerances import load_tolerances
from hqcert.flightdata.fidelity import flight_reference, frequency_reference
from hqcert.ftm.signals import step
from hqcert.metrics.bandwidth import bandwidth
from hqcert.metrics.manoeuvres import SWEEP_MARGIN

STEP_S = 0.002  # 500 Hz synthesis grid


@pytest.fixture(scope="module")
def hover_roll(hover):
    """The trimmed hover point and the exact roll attitude response φ/δ_lat of the model."""
    point, linear = hover
    return point, linear.siso_response("phi", "d_lat")


def _flown(response, extra_delay_s: float, seed: int = 3):
    """Stick [%], roll rate [rad/s] and roll angle [rad]: the roll sweep FTM (designed from the
    model's exact ω_BW and ω180) through ``response`` by exact frequency-domain filtering of a
    zero-padded record, plus white sensor noise (10 % of each response's RMS)."""
    expected = bandwidth(response, response_type="acah", band_rad_s=(0.1, 100.0))
    design = load_catalogue().get("ftm.roll.sweep.hover").input
    sweep = design.model_copy(
        update={
            "duration_s": 40.0,
            "omega_min_per_omega_bw": SWEEP_MARGIN * design.omega_min_per_omega_bw,
            "omega_max_per_omega_180": design.omega_max_per_omega_180 / SWEEP_MARGIN,
        }
    ).design(design.amplitude_pct[0], expected.omega_bw_rad_s, expected.omega_180_rad_s)
    t = np.arange(0.0, sweep.end_s + 3.0, STEP_S)
    stick = sweep.signal(t)
    n = 2 * t.size
    omega = 2 * np.pi * np.fft.rfftfreq(n, STEP_S)
    h = np.zeros(omega.size, complex)
    h[1:] = response(omega[1:]) * np.exp(-1j * omega[1:] * extra_delay_s)
    spectrum = np.fft.rfft(stick, n)
    phi = np.fft.irfft(h * spectrum, n)[: t.size]
    p = np.fft.irfft(1j * omega * h * spectrum, n)[: t.size]
    rng = np.random.default_rng(seed)
    noisy = [x + 0.1 * np.std(x) * rng.standard_normal(t.size) for x in (phi, p)]
    return t, stick, *noisy, sweep


def _logs(folder, flown):
    t, stick, phi, p, _ = flown
    fast = slice(None, None, 2)  # 250 Hz
    slow = slice(None, None, 5)  # 100 Hz
    ulog = write_ulog(
        folder / "roll.ulg",
        {
            "manual_control_setpoint": (
                [("float", "roll")],
                {"timestamp": microseconds(t[slow]) + 10**6, "roll": stick[slow] / 100.0},
            ),
            "vehicle_angular_velocity": (
                [("float", "xyz[0]")],
                {"timestamp": microseconds(t[fast]) + 10**6, "xyz[0]": p[fast]},
            ),
        },
    )
    dataflash = write_dataflash(
        folder / "roll.bin",
        {
            "RCIN": (
                "QI",
                ["TimeUS", "C1"],
                {"TimeUS": microseconds(t[slow]), "C1": np.round(1500 + 5 * stick[slow])},
            ),
            "ATT": (
                "Qf",
                ["TimeUS", "Roll"],
                {"TimeUS": microseconds(t[fast]), "Roll": np.degrees(phi[fast])},
            ),
        },
    )
    return ulog, dataflash


SIGNALS = {
    "ulog": {
        "d_lat": "manual_control_setpoint.roll:norm",
        "p": "vehicle_angular_velocity.xyz[0]:rad/s",
    },
    "dataflash": {"d_lat": "RCIN.C1:pwm_us", "phi": "ATT.Roll:deg"},
}


def _entry(path, kind, sweep):
    band = (sweep.omega_min_rad_s / SWEEP_MARGIN, SWEEP_MARGIN * sweep.omega_max_rad_s)
    return FidelityEntry(
        id=f"roll-sweep-{kind}",
        condition="hover",
        kind="frequency_response",
        axis="roll",
        reference=path.name,
        log={"signals": SIGNALS[kind], "band_rad_s": band},
    )


@pytest.mark.parametrize("kind", ["ulog", "dataflash"])
def test_fidelity_card_from_a_log(reference_aircraft, hover_roll, tmp_path, kind):
    result, response = hover_roll
    cards = {}
    for delay_s in (0.0, 0.06):
        folder = tmp_path / f"delay{delay_s:g}"
        folder.mkdir()
        flown = _flown(response, delay_s)
        path = dict(zip(("ulog", "dataflash"), _logs(folder, flown), strict=True))[kind]
        entry = _entry(path, kind, flown[-1])
        reference = frequency_reference(entry, folder)
        cards[delay_s] = frequency_test(entry, reference_aircraft, result, reference, "model")
    same, delayed = cards[0.0], cards[0.06]
    assert same.passed, same.checks
    assert same.checks[0].worst_excursion < 10.0  # J of noise alone
    assert not delayed.checks[0].passed  # 60 ms: J > 100
    origin = same.alignment["reference_origin"]
    assert origin["integrated"] is (kind == "ulog")
    assert same.reference_file == path.name


def test_log_signal_of_the_wrong_kind_named(hover_roll, tmp_path):
    flown = _flown(hover_roll[1], 0.0)
    path = _logs(tmp_path, flown)[1]
    entry = FidelityEntry(
        id="x",
        condition="hover",
        kind="frequency_response",
        axis="roll",
        reference=path.name,
        log={"signals": {"d_lat": "RCIN.C1:pwm_us", "phi": "ATT.Roll:deg/s"}},
    )
    with pytest.raises(
        InputError, match=re.escape("phi is in rad, but ATT.Roll:deg/s is in rad/s")
    ):
        frequency_reference(entry, tmp_path)


def test_plan_log_needs_the_axis_signals():
    with pytest.raises(ValueError, match="map d_lat and one of phi, p"):
        FidelityEntry(
            id="x",
            condition="hover",
            kind="frequency_response",
            axis="roll",
            reference="a.ulg",
            log={"signals": {"d_lon": "a.b:norm", "q": "c.d:rad/s"}},
        )


def test_plan_fidelity_entry_from_a_log(hover_roll, tmp_path, capsys):
    """``hqcert fidelity PLAN`` with a frequency_response entry naming a DataFlash log."""
    from hqcert.cli.main import main
    from hqcert.resources import data_dir

    flown = _flown(hover_roll[1], 0.0)
    path = _logs(tmp_path, flown)[1]
    Path(f"{path}.yaml").write_text(
        "origin: synthetic\ndescription: model response with sensor noise (test)\n"
    )
    sweep = flown[-1]
    band = [sweep.omega_min_rad_s / SWEEP_MARGIN, SWEEP_MARGIN * sweep.omega_max_rad_s]
    plan = {
        "name": "flight-log-card",
        "model": str(data_dir("models") / "polimi-evtol" / "aircraft.yaml"),
        "conditions": [{"name": "hover"}],
        "checks": [
            {
                "id": "roll-bandwidth",
                "metric": "bandwidth",
                "condition": "hover",
                "axis": "roll",
                "criterion": "ads33e.bandwidth.roll.hover.other_mte",
            }
        ],
        "fidelity": [
            {
                "id": "roll-sweep-flight",
                "condition": "hover",
                "kind": "frequency_response",
                "axis": "roll",
                "reference": path.name,
                "log": {"signals": SIGNALS["dataflash"], "band_rad_s": band},
            }
        ],
    }
    plan_path = tmp_path / "plan.yaml"
    plan_path.write_text(yaml.safe_dump(plan))
    assert main(["fidelity", str(plan_path), "--json"]) == 0
    (card,) = json.loads(capsys.readouterr().out)
    assert card["passed"] and card["reference"] == "roll.bin"
    assert card["alignment"]["reference_origin"]["input"] == "RCIN.C1:pwm_us"


def _step_dataflash(folder, aircraft, result, log_start_s, q_shift_deg_s=0.0):
    """A pitch step flown on the model at 6 m/s, logged as ArduPilot RCIN (pwm), RATE (deg/s)
    and ATT (deg) at 100 Hz on a log clock that starts ``log_start_s`` before the record."""
    t = np.arange(0.0, 5.0, 0.005)
    frame = simulate(aircraft, result, t, {"d_lon": step(t, 20.0, 1.0)}).dataframe()
    q = np.degrees(frame["q"].to_numpy()) + q_shift_deg_s * (t >= 1.0)
    stick, theta = frame["d_lon"].to_numpy(), frame["theta_deg"].to_numpy()
    k = slice(None, None, 2)
    stamps = microseconds(t[k] + log_start_s)
    return write_dataflash(
        folder / "pitch-step.bin",
        {
            "RCIN": (
                "QI",
                ["TimeUS", "C2"],
                {"TimeUS": stamps, "C2": np.round(1500 + 5 * stick[k])},
            ),
            "RATE": ("Qf", ["TimeUS", "P"], {"TimeUS": stamps, "P": q[k]}),
            "ATT": ("Qf", ["TimeUS", "Pitch"], {"TimeUS": stamps, "Pitch": theta[k]}),
        },
    )


@pytest.mark.slow
@pytest.mark.parametrize(("q_shift_deg_s", "q_passes"), [(0.0, True), (2.2, False)])
def test_time_history_card_from_a_log(
    reference_aircraft, forward_6ms, tmp_path, q_shift_deg_s, q_passes
):
    """The example's pitch step (CS-FSTD(H) 2.b.3.a) from a DataFlash log: identical data pass,
    a pitch rate 2.2 deg/s off fails its 2 deg/s band; the log clock is cut to the window."""
    result = forward_6ms[0]
    path = _step_dataflash(tmp_path, reference_aircraft, result, 312.0, q_shift_deg_s)
    entry = FidelityEntry(
        id="pitch-step-log",
        test="2.b.3.a",
        condition="6 m/s",
        kind="time_history",
        reference=path.name,
        signals=("q", "theta"),
        input={"name": "d_lon", "amplitude_pct": 20.0, "start_s": 1.0, "duration_s": 5.0},
        log={
            "signals": {"d_lon": "RCIN.C2:pwm_us", "q": "RATE.P:deg/s", "theta": "ATT.Pitch:deg"},
            "window_s": [312.0, 317.0],
        },
    )
    reference = flight_reference(entry, tmp_path)
    assert reference.info["d_lon"].source_unit == "pwm_us"
    card = time_history_test(
        entry, load_tolerances().get("2.b.3.a"), reference_aircraft, result, reference, "same"
    )
    verdicts = {c.signal: c.passed for c in card.checks}
    assert verdicts == {"q": q_passes, "theta": True}
    assert card.alignment["offset_s"] == pytest.approx(0.0, abs=0.011)
    assert card.reference_file == "pitch-step.bin"


def test_plan_time_history_log_maps_the_input_and_every_signal():
    with pytest.raises(ValueError, match=re.escape("map ['d_lon', 'q', 'theta']")):
        FidelityEntry(
            id="x",
            test="2.b.3.a",
            condition="6 m/s",
            kind="time_history",
            reference="a.bin",
            signals=("q", "theta"),
            input={"name": "d_lon", "amplitude_pct": 20.0},
            log={"signals": {"d_lon": "RCIN.C2:pwm_us", "q": "RATE.P:deg/s"}},
        )


def test_report_shows_how_a_flight_reference_was_identified(
    reference_aircraft, hover_roll, tmp_path
):
    """The HTML card of a log reference says where the reference came from; a card of a
    reference file (an alignment without that origin) renders beside it."""
    import dataclasses

    from hqcert.report.write import render_html
    from report_results import hand_built_results

    result, response = hover_roll
    flown = _flown(response, 0.0)
    path = _logs(tmp_path, flown)[0]
    entry = _entry(path, "ulog", flown[-1])
    card = frequency_test(
        entry, reference_aircraft, result, frequency_reference(entry, tmp_path), "m"
    )
    plain = dataclasses.replace(
        card, id="from-a-table", alignment={"band_rad_s": [1.0, 2.0], "n_points": 3}
    )
    results = hand_built_results()
    html = render_html(dataclasses.replace(results, fidelity=(card, plain)))
    assert "Reference identified from 1 flight log record(s)" in html
    assert "<code>manual_control_setpoint.roll:norm</code>" in html
    assert html.count("Reference identified from") == 1
