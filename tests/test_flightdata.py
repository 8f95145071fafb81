"""Flight-log readers, resampling and identification from logs the tests write themselves.

Truth: a known linear roll-rate loop ``p/p_cmd = ωn² e^(-τs) / (s² + 2ζωn s + ωn²)`` excited by
the bundled roll sweep FTM (designed from the loop's exact ω_BW and ω180), its exact response
and the exact ADS-33E bandwidth of ``φ/p_cmd`` (:func:`hqcert.metrics.bandwidth.bandwidth` on
the transfer function with the exact delay).
"""

from __future__ import annotations

import json
import math
import sys

import control
import numpy as np
import pandas as pd
import pytest
from scipy import signal

from flightlogs import (
    ROLL_DELAY_S,
    ROLL_GAIN,
    ROLL_OMEGA_N,
    ROLL_ZETA,
    SWEEP_BAND_RAD_S,
    microseconds,
    synthetic_roll_sweep_csv,
    write_dataflash,
    write_ulog,
)
from hqcert.cli.main import main
from hqcert.criteria.ftm_catalogue import load_catalogue
from hqcert.errors import InputError
from hqcert.flightdata import identify_flight, load_record, parse_signal
from hqcert.metrics.bandwidth import bandwidth
from hqcert.metrics.manoeuvres import SWEEP_MARGIN, window_lengths_s

OMEGA_N, ZETA, DELAY_S = 12.0, 0.6, 0.04
RATE_PER_PCT = 0.02  # rate command per % of the FTM's sweep amplitude [rad/s]
LOOP = control.tf([OMEGA_N**2], [1.0, 2.0 * ZETA * OMEGA_N, OMEGA_N**2])
SWEEP_S = 40.0


def exact_response(omega):
    return LOOP(1j * np.asarray(omega)) * np.exp(-1j * np.asarray(omega) * DELAY_S)


@pytest.fixture(scope="module")
def exact_bandwidth():
    return bandwidth(LOOP, delay_s=DELAY_S, integrate=True, band_rad_s=(0.1, 100.0))


def fly_sweep(exact, seed: int, mirrored: bool, noise: float = 0.3):
    """Rate command and measured rate on a 1 kHz time base: the roll sweep FTM through the loop,
    white measurement noise of ``noise`` times the response RMS. As the library flies its
    sweeps, the sweep runs 25 % beyond the analysis band at both ends (``SWEEP_MARGIN``)."""
    design = load_catalogue().get("ftm.roll.sweep.hover").input
    update = {
        "duration_s": SWEEP_S,
        "omega_min_per_omega_bw": SWEEP_MARGIN * design.omega_min_per_omega_bw,
        "omega_max_per_omega_180": design.omega_max_per_omega_180 / SWEEP_MARGIN,
    }
    sweep = design.model_copy(update=update).design(
        design.amplitude_pct[0], exact.omega_bw_rad_s, exact.omega_180_rad_s
    )
    t = np.arange(0.0, sweep.end_s + 2.0, 0.001)
    command = (-1.0 if mirrored else 1.0) * RATE_PER_PCT * sweep.signal(t)
    delayed = np.interp(t - DELAY_S, t, command, left=0.0)
    _, rate, _ = signal.lsim((LOOP.num[0][0], LOOP.den[0][0]), delayed, t)
    rng = np.random.default_rng(seed)
    rate = rate + noise * np.std(rate) * rng.standard_normal(t.size)
    return t, command, rate, sweep


def _ulog(path, t, command, rate, jitter_us=0):
    """PX4 topics: rate setpoint at 100 Hz, angular velocity at 250 Hz (timestamps from boot)."""
    boot_us = 5_000_000
    slow, fast = t[::10], t[::4]
    rng = np.random.default_rng(1)
    stamps = microseconds(fast) + boot_us + rng.integers(-jitter_us, jitter_us + 1, fast.size)
    return write_ulog(
        path,
        {
            "vehicle_rates_setpoint": (
                [("float", "roll"), ("float", "pitch")],
                {
                    "timestamp": microseconds(slow) + boot_us,
                    "roll": command[::10],
                    "pitch": np.zeros(slow.size),
                },
            ),
            "vehicle_angular_velocity": (
                [("float", "xyz[0]"), ("float", "xyz[1]"), ("float", "xyz[2]")],
                {
                    "timestamp": stamps,
                    "xyz[0]": rate[::4],
                    "xyz[1]": np.zeros(fast.size),
                    "xyz[2]": np.zeros(fast.size),
                },
            ),
        },
    )


def _dataflash(path, t, command, rate):
    """ArduPilot RATE message at 500 Hz in deg/s."""
    k = np.arange(0, t.size, 2)
    return write_dataflash(
        path,
        {
            "RATE": (
                "Qffff",
                ["TimeUS", "RDes", "R", "Out", "PDes"],
                {
                    "TimeUS": microseconds(t[k]) + 2_000_000,
                    "RDes": np.degrees(command[k]),
                    "R": np.degrees(rate[k]),
                    "Out": np.zeros(k.size),
                    "PDes": np.zeros(k.size),
                },
            )
        },
    )


@pytest.fixture(scope="module")
def logs(tmp_path_factory, exact_bandwidth):
    folder = tmp_path_factory.mktemp("logs")
    flights = [fly_sweep(exact_bandwidth, seed, mirrored=bool(seed % 2)) for seed in (0, 1)]
    ulogs = [_ulog(folder / f"sweep{k}.ulg", *f[:3], jitter_us=200) for k, f in enumerate(flights)]
    bins = [_dataflash(folder / f"sweep{k}.bin", *f[:3]) for k, f in enumerate(flights)]
    return {"ulog": ulogs, "dataflash": bins, "flights": flights, "sweep": flights[0][3]}


SIGNALS = {
    "ulog": ("vehicle_rates_setpoint.roll:rad/s", "vehicle_angular_velocity.xyz[0]:rad/s"),
    "dataflash": ("RATE.RDes:deg/s", "RATE.R:deg/s"),
}


def test_parse_signal():
    assert parse_signal("RATE.R:deg/s").unit == "deg/s"
    spec = parse_signal("vehicle_angular_velocity.xyz[0]")
    assert (spec.group, spec.field, spec.unit) == ("vehicle_angular_velocity", "xyz[0]", None)
    with pytest.raises(InputError, match="unknown unit 'degs'"):
        parse_signal("RATE.R:degs")


@pytest.mark.parametrize("kind", ["ulog", "dataflash"])
def test_log_resampled_to_uniform_grid(logs, kind):
    """Values on the grid are the logged ones (to float32 and interpolation accuracy), in SI."""
    u_name, y_name = SIGNALS[kind]
    record = load_record(logs[kind][0], [u_name, y_name], window_s=(10.0, 30.0), trim="none")
    steps = np.diff(record.time_s)
    assert np.ptp(steps) < 1e-9
    assert record.sample_interval_s == pytest.approx(0.01 if kind == "ulog" else 0.002, rel=1e-3)
    assert record.time_s[0] >= 10.0 and record.time_s[-1] <= 30.0
    t, command, _, _ = logs["flights"][0]
    offset = 5.0 if kind == "ulog" else 2.0
    expected = np.interp(record.time_s - offset, t, command)
    got = record.signals[parse_signal(u_name).name]
    assert np.max(np.abs(got - expected)) < 1e-3 * np.max(np.abs(command))


def _band_and_windows(logs):
    """Analysis band (inside the sweep by SWEEP_MARGIN) and the library's sweep windows."""
    sweep = logs["sweep"]
    band = (sweep.omega_min_rad_s / SWEEP_MARGIN, SWEEP_MARGIN * sweep.omega_max_rad_s)
    return band, window_lengths_s(band[0], SWEEP_S)


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["ulog", "dataflash"])
def test_identified_from_logs_against_exact(logs, kind, exact_bandwidth):
    """Gain and phase within the random error of the exact response over the coherent band;
    bandwidth within 2 % of the exact one; ω180 and 2ω180 inside the coherent band (no flag).

    The composite random error ε_r is optimistic by a factor 4 to 5 (documented in
    :mod:`hqcert.metrics.identification`): the RMS of error / ε_r must stay within 5 and every
    point within 3 times that (a 3σ bound of the inflated error).
    """
    band, windows = _band_and_windows(logs)
    u_name, y_name = SIGNALS[kind]
    result = identify_flight(
        logs[kind], u_name, [y_name], band_rad_s=band, window_lengths_s=windows, integrate=True
    )
    out = result.outputs[0]
    ident = out.identified
    inside = ident.coherent_mask()
    assert np.count_nonzero(inside) > 0.9 * inside.size
    ratio = ident.response[inside] / exact_response(ident.omega_rad_s[inside])
    epsilon = ident.random_error[inside]
    for error in (np.abs(ratio) - 1.0, np.angle(ratio)):
        assert np.sqrt(np.mean((error / epsilon) ** 2)) <= 5.0
        assert np.all(np.abs(error) <= 15.0 * epsilon)
    assert out.flags == ()
    metric = out.bandwidth
    assert metric.omega_bw_rad_s == pytest.approx(exact_bandwidth.omega_bw_rad_s, rel=0.02)
    assert metric.omega_180_rad_s == pytest.approx(exact_bandwidth.omega_180_rad_s, rel=0.02)
    assert metric.tau_p_s == pytest.approx(exact_bandwidth.tau_p_s, rel=0.05)
    assert out.unit == "rad/s per rad/s"


def test_identify_cli_json_matches_api(logs, capsys):
    """``hqcert identify`` of both ULog records: the JSON keys, the API's numbers, exit 0."""
    band, windows = _band_and_windows(logs)
    u_name, y_name = SIGNALS["ulog"]
    argv = ["identify", *map(str, logs["ulog"]), "--input", u_name, "--output", y_name]
    argv += ["--band", *map(str, band), "--windows", *map(str, windows), "--integrate", "--json"]
    assert main(argv) == 0
    data = json.loads(capsys.readouterr().out)
    keys = ("frequency_rad_s", "gain_db", "phase_deg", "coherence", "random_error")
    assert set(keys) | {"coherent_band_rad_s", "bandwidth", "flags"} <= set(data)
    api = identify_flight(
        logs["ulog"], u_name, y_name, band_rad_s=band, window_lengths_s=windows, integrate=True
    ).outputs[0]
    assert data["bandwidth"] == api.bandwidth.to_dict()
    assert np.allclose(data["gain_db"], api.identified.gain_db)
    assert len(data["records"]) == 2


@pytest.mark.parametrize(
    ("signal_name", "message"),
    [
        ("vehicle_angular_velocity.xyz[3]:rad/s", "topic 'vehicle_angular_velocity' has no field"),
        ("vehicle_attitude.q[0]:rad", "no topic 'vehicle_attitude'"),
    ],
)
def test_identify_cli_bad_log_exit_2(logs, capsys, signal_name, message):
    argv = ["identify", str(logs["ulog"][0]), "--input", SIGNALS["ulog"][0], "--output"]
    assert main([*argv, signal_name]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and message in err and "sweep0.ulg" in err


@pytest.mark.parametrize(
    ("kind", "signal_name", "message"),
    [
        (
            "ulog",
            "vehicle_angular_velocity.xyz[3]:rad/s",
            "topic 'vehicle_angular_velocity' has no field 'xyz\\[3\\]'",
        ),
        ("ulog", "vehicle_attitude.q[0]:rad", "no topic 'vehicle_attitude'"),
        (
            "dataflash",
            "RATE.Y:deg/s",
            "message 'RATE' has no field 'Y'; fields: RDes, R, Out, PDes",
        ),
        ("dataflash", "ATT.Roll:deg", "no message 'ATT'"),
        ("dataflash", "RATE.R", "give the unit of 'RATE.R'"),
    ],
)
def test_missing_topic_or_field_named(logs, kind, signal_name, message):
    with pytest.raises(InputError, match=message) as caught:
        load_record(logs[kind][0], [SIGNALS[kind][0], signal_name])
    assert str(logs[kind][0]) in str(caught.value)


def test_time_not_monotonic_named(tmp_path):
    t = np.arange(0.0, 1.0, 0.01)
    stamps = microseconds(t)
    stamps[50] = stamps[48]
    path = write_ulog(
        tmp_path / "bad.ulg",
        {"vehicle_rates_setpoint": ([("float", "roll")], {"timestamp": stamps, "roll": t})},
        interleave=False,
    )
    with pytest.raises(InputError, match="vehicle_rates_setpoint field roll: time not monotonic"):
        load_record(path, ["vehicle_rates_setpoint.roll:rad/s"])


def test_window_outside_log_refused(logs):
    with pytest.raises(InputError, match="outside the span"):
        load_record(logs["dataflash"][0], list(SIGNALS["dataflash"]), window_s=(500.0, 600.0))


def test_trim_removed(logs):
    """Trim over the first second: the sweep starts after 1 s of zero command plus the offset."""
    name = parse_signal(SIGNALS["dataflash"][0]).name
    record = load_record(logs["dataflash"][0], [SIGNALS["dataflash"][0]], trim=0.5)
    assert record.info[name].trim == pytest.approx(0.0, abs=1e-9)
    mean = load_record(logs["dataflash"][0], [SIGNALS["dataflash"][0]])
    assert np.mean(mean.signals[name]) == pytest.approx(0.0, abs=1e-12)


WELCH_SEGMENT = 2048  # samples of the plain Welch estimate (8.2 s at 250 Hz)


@pytest.fixture(scope="module")
def roll_record(tmp_path_factory):
    return synthetic_roll_sweep_csv(tmp_path_factory.mktemp("csv") / "roll_sweep.csv")


def test_noisy_roll_sweep_csv_agrees_with_plain_welch(roll_record, capsys):
    """``hqcert identify`` of a synthetic noisy multirotor roll-rate sweep (vibration, gusts,
    drift) against a plain Welch H1 estimate (``scipy.signal.csd / welch``, Hann segments of
    8.2 s, half overlap, linear detrend) of the same record: within 1 dB and 5 deg wherever the
    coherence of both estimates exceeds 0.9 (and above two Welch bins, the lowest frequency
    Welch resolves; at the top of the sweep Welch's long segments lose coherence first).
    The unexcited band above the sweep, where Welch's coherence is low too, is kept out of the
    coherent band. The bandwidth is within 5 % of the exact one of the known roll dynamics (the
    gusts and vibration of this record leave about 2 deg of phase scatter near ω_BW; the 2 %
    test is the sweep-FTM one above)."""
    argv = ["identify", str(roll_record), "--input", "stick", "--output", "p", "--integrate"]
    assert main([*argv, "--band", "0.6", "80", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    omega = np.array(data["frequency_rad_s"])
    gain_db, phase_deg = np.array(data["gain_db"]), np.array(data["phase_deg"])
    coherence = np.array(data["coherence"])

    frame = pd.read_csv(roll_record)
    u, y = frame["stick [%]"].to_numpy(), np.radians(frame["p [deg/s]"].to_numpy())
    options = {"fs": 250.0, "nperseg": WELCH_SEGMENT, "detrend": "linear"}
    f_hz, p_uy = signal.csd(u, y, **options)
    _, p_uu = signal.welch(u, **options)
    _, welch_coherence = signal.coherence(u, y, **options)
    w, h1 = 2 * np.pi * f_hz[1:], p_uy[1:] / p_uu[1:]
    welch_gain_db = np.interp(omega, w, 20 * np.log10(np.abs(h1)))
    welch_phase = np.interp(omega, w, np.degrees(np.unwrap(np.angle(h1))))
    welch_phase -= 360.0 * np.round((welch_phase - phase_deg) / 360.0)

    welch_coherence = np.interp(omega, w, welch_coherence[1:])
    compared = (coherence > 0.9) & (welch_coherence > 0.9) & (omega >= 2 * w[0])
    assert np.count_nonzero(compared) >= 100
    assert np.max(np.abs(gain_db - welch_gain_db)[compared]) <= 1.0
    assert np.max(np.abs(phase_deg - welch_phase)[compared]) <= 5.0

    low, high = data["coherent_band_rad_s"]
    assert high < SWEEP_BAND_RAD_S[1]
    above = omega > high
    assert np.count_nonzero(above) > 20
    assert np.all(welch_coherence[above] < 0.6)

    roll = control.tf(
        [ROLL_GAIN * math.radians(1.0) * ROLL_OMEGA_N**2],
        [1.0, 2 * ROLL_ZETA * ROLL_OMEGA_N, ROLL_OMEGA_N**2],
    )
    exact = bandwidth(roll, delay_s=ROLL_DELAY_S, integrate=True, band_rad_s=(low, high))
    assert data["bandwidth"]["omega_bw_rad_s"] == pytest.approx(exact.omega_bw_rad_s, rel=0.05)
    assert data["flags"] == []


@pytest.mark.parametrize(("kind", "module"), [("ulog", "pyulog"), ("dataflash", "pymavlink")])
def test_missing_reader_names_the_extra(logs, monkeypatch, kind, module):
    monkeypatch.setitem(sys.modules, module, None)
    with pytest.raises(InputError, match=r"pip install 'hqcert\[logs\]'"):
        load_record(logs[kind][0], list(SIGNALS[kind]))


def test_several_outputs_give_a_simo_result(roll_record, tmp_path, capsys):
    """Two outputs of one input: the second is the first doubled, so its gain is 6.02 dB higher
    and its phase the same; each output gets its CSV table (``{output}``)."""
    frame = pd.read_csv(roll_record)
    frame["p2 [deg/s]"] = 2.0 * frame["p [deg/s]"]
    record = tmp_path / "roll2.csv"
    frame.to_csv(record, index=False)
    (tmp_path / "roll2.csv.yaml").write_text(
        (roll_record.parent / "roll_sweep.csv.yaml").read_text()
    )
    table = tmp_path / "frf_{output}.csv"
    argv = ["identify", str(record), "--input", "stick", "--output", "p", "p2", "--band", "1", "20"]
    assert main([*argv, "--json", "--csv", str(table)]) == 0
    data = json.loads(capsys.readouterr().out)
    first, second = data["outputs"]
    assert (first["output"], second["output"]) == ("p", "p2")
    gain = np.array(second["gain_db"]) - np.array(first["gain_db"])
    assert np.allclose(gain, 20 * np.log10(2.0), atol=1e-9)
    assert np.allclose(second["phase_deg"], first["phase_deg"], atol=1e-9)
    written = pd.read_csv(tmp_path / "frf_p2.csv")
    assert np.allclose(written["gain_db"], second["gain_db"], rtol=1e-8)
    assert main([*argv, "--csv", str(tmp_path / "one.csv")]) == 2
    assert "must contain {output}" in capsys.readouterr().err


def _two_instances_apart(path, word: str, group: str, field: str, t0, t1) -> None:
    """Instance 0 (``group.field``, sin t at ``t0``) and instance 1 (``group[1].field``, 2 + t
    at ``t1``) of a log read apart, each with its own times; instance 2 refused, naming 0, 1."""
    first = load_record(path, [f"{group}.{field}:rad/s"], trim="none")
    second = load_record(path, [f"{group}[1].{field}:rad/s"], trim="none")
    assert np.allclose(first.time_s, t0) and np.allclose(second.time_s, t1)
    assert np.allclose(first.signals[f"{group}.{field}"], np.sin(t0), atol=1e-6)
    assert np.allclose(second.signals[f"{group}[1].{field}"], 2.0 + t1, atol=1e-6)
    with pytest.raises(InputError, match=rf"{word} '{group}' has no instance 2; instances: 0, 1"):
        load_record(path, [f"{group}[2].{field}:rad/s"], trim="none")


def test_ulog_instances_are_read_apart_by_their_multi_id(tmp_path):
    """Two gyros logged as instances 0 and 1 of one topic (different rates and values):
    ``topic.field`` reads instance 0, ``topic[1].field`` instance 1, each with its own times;
    a missing instance names those there are."""
    t0, t1 = np.arange(0.0, 2.0, 0.004), np.arange(0.0, 2.0, 0.005)
    fields = [("float", "x")]
    path = write_ulog(
        tmp_path / "gyros.ulg",
        {
            ("sensor_gyro", 0): (fields, {"timestamp": microseconds(t0), "x": np.sin(t0)}),
            ("sensor_gyro", 1): (fields, {"timestamp": microseconds(t1), "x": 2.0 + t1}),
        },
    )
    _two_instances_apart(path, "topic", "sensor_gyro", "x", t0, t1)
    with pytest.raises(InputError, match=r"topics: sensor_gyro, sensor_gyro\[1\]"):
        load_record(path, ["sensor_accel.x:m/s"], trim="none")


def test_dataflash_instances_are_read_apart_by_their_instance_field(tmp_path):
    """Two IMUs logged as instances 0 and 1 of one message (field ``I``, marked ``#`` in the
    log's FMTU units), interleaved at different rates: ``IMU.GyrX`` reads instance 0,
    ``IMU[1].GyrX`` instance 1, each with its own times; a missing instance names those there
    are, and an instance of a message that has none is refused."""
    t0, t1 = np.arange(0.0, 2.0, 0.004), np.arange(0.001, 2.0, 0.005)
    times = np.concatenate([t0, t1])
    order = np.argsort(times, kind="stable")
    rows = {
        "TimeUS": microseconds(times[order]),
        "I": np.concatenate([np.zeros(t0.size), np.ones(t1.size)])[order],
        "GyrX": np.concatenate([np.sin(t0), 2.0 + t1])[order],
    }
    rate = {"TimeUS": microseconds(t0), "R": np.zeros(t0.size)}
    messages = {
        "IMU": ("QBf", ["TimeUS", "I", "GyrX"], rows),
        "RATE": ("Qf", ["TimeUS", "R"], rate),
    }
    path = write_dataflash(tmp_path / "imus.bin", messages, instances={"IMU": "I"})
    _two_instances_apart(path, "message", "IMU", "GyrX", t0, t1)
    with pytest.raises(InputError, match=r"'RATE' is not logged by instances.*RATE\.R"):
        load_record(path, ["RATE[1].R:deg/s"], trim="none")
    with pytest.raises(InputError, match=r"message 'IMU' has no field 'GyrY'"):
        load_record(path, ["IMU[1].GyrY:rad/s"], trim="none")
    # without the FMTU mark the instances interleave in one series: refused, not mixed
    unmarked = write_dataflash(tmp_path / "unmarked.bin", messages)
    with pytest.raises(InputError, match="time not monotonic"):
        load_record(unmarked, ["IMU.GyrX:rad/s"], trim="none")


def test_ulog_attitude_angles_from_the_quaternion(tmp_path):
    """vehicle_attitude.roll/pitch/yaw derived from q: the Z-Y-X angles a quaternion was built
    from (scipy's rotation as the second method), yaw continuous through ±180 deg."""
    from scipy.spatial.transform import Rotation

    t = np.arange(0.0, 4.0, 0.01)
    angles = np.column_stack([0.3 * np.sin(2 * t), 0.2 * np.cos(3 * t), 2.5 + 0.5 * t])  # rad
    xyzw = Rotation.from_euler("ZYX", angles[:, ::-1]).as_quat()
    rows = {"timestamp": microseconds(t)} | {f"q[{i}]": xyzw[:, (3, 0, 1, 2)[i]] for i in range(4)}
    path = write_ulog(
        tmp_path / "att.ulg",
        {"vehicle_attitude": ([("float", f"q[{i}]") for i in range(4)], rows)},
    )
    names = [f"vehicle_attitude.{a}:rad" for a in ("roll", "pitch", "yaw")]
    record = load_record(path, names, trim="none")
    for k, name in enumerate(names):
        got = record.signals[parse_signal(name).name]
        assert np.max(np.abs(got - angles[:, k])) < 1e-6  # float32 quaternion
