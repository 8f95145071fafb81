"""Tests of the flight-test-manoeuvre signals and of the FTM catalogue.

Expected values are written from the definitions: segment levels and times of the discrete
inputs, closed-form integrals, the sweep rule of fidelity.md (0.5 ω_BW to 2.5 ω180, at least 5
periods of the lowest frequency), and the spectrum of a sum of harmonics.
"""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest
import yaml

from hqcert.criteria.ftm_catalogue import load_catalogue
from hqcert.criteria.library import load_criteria
from hqcert.errors import InputError
from hqcert.ftm.signals import (
    SweepDesign,
    design_sweep,
    doublet,
    frequency_sweep,
    input_3211,
    multisine,
    pulse,
    step,
)
from hqcert.resources import data_dir

DT = 2.0**-6  # exact in binary: edges fall on grid points
T = np.arange(0, 8 * 64 + 1) * DT  # 0 to 8 s


def piecewise(t, pieces):
    """Levels on half-open intervals ``[(t0, t1, level), ...]``, zero elsewhere."""
    out = np.zeros_like(t)
    for t0, t1, level in pieces:
        out[(t >= t0) & (t < t1)] = level
    return out


# ---------------------------------------------------------------- discrete inputs


def test_step_samples():
    y = step(T, -3.5, start_s=1.5)
    assert np.array_equal(y, np.where(T >= 1.5, -3.5, 0.0))


def test_pulse_samples_integral_and_energy():
    y = pulse(T, 2.5, 0.75, start_s=1.0)
    assert np.array_equal(y, piecewise(T, [(1.0, 1.75, 2.5)]))
    assert np.sum(y) * DT == pytest.approx(2.5 * 0.75, abs=1e-12)
    assert np.sum(y**2) * DT == pytest.approx(2.5**2 * 0.75, abs=1e-12)


def test_doublet_samples_integral_and_energy():
    y = doublet(T, 4.0, 0.5, start_s=2.0)
    assert np.array_equal(y, piecewise(T, [(2.0, 2.5, 4.0), (2.5, 3.0, -4.0)]))
    assert np.sum(y) * DT == 0.0
    assert np.sum(y**2) * DT == pytest.approx(2 * 4.0**2 * 0.5, abs=1e-12)


def test_3211_samples_integral_and_energy():
    a, u, s = 5.0, 0.5, 1.0
    y = input_3211(T, a, u, start_s=s)
    expected = piecewise(
        T, [(1.0, 2.5, a), (2.5, 3.5, -a), (3.5, 4.0, a), (4.0, 4.5, -a)]
    )  # 3, 2, 1, 1 units of 0.5 s
    assert np.array_equal(y, expected)
    assert np.sum(y) * DT == pytest.approx(a * u, abs=1e-12)
    assert np.sum(y**2) * DT == pytest.approx(7 * a**2 * u, abs=1e-12)
    assert np.all(y[T >= 4.5] == 0.0)


def test_ramps_are_linear_and_keep_the_integral():
    a, w, r, s = 2.0, 1.0, 0.25, 1.0
    y = pulse(T, a, w, start_s=s, ramp_s=r)
    at = dict(zip(T.tolist(), y.tolist(), strict=True))
    assert at[s] == 0.0 and at[s + r / 2] == pytest.approx(a / 2) and at[s + r] == a
    assert at[s + w] == a and at[s + w + r / 2] == pytest.approx(a / 2) and at[s + w + r] == 0.0
    assert np.trapezoid(y, T) == pytest.approx(a * w, rel=1e-12)

    d = doublet(T, a, w, start_s=s, ramp_s=r)
    at = dict(zip(T.tolist(), d.tolist(), strict=True))
    assert at[s + w + r / 2] == pytest.approx(0.0, abs=1e-12)  # mid-way from +a to -a
    assert at[s + w + r] == -a and at[s + 2 * w + r] == 0.0
    assert np.trapezoid(d, T) == pytest.approx(0.0, abs=1e-12)

    q = input_3211(T, a, 0.5, start_s=s, ramp_s=0.125)
    assert np.trapezoid(q, T) == pytest.approx(a * 0.5, rel=1e-12)

    st = step(T, a, start_s=s, ramp_s=r)
    ramp = (T >= s) & (T <= s + r)
    assert np.allclose(st[ramp], a * (T[ramp] - s) / r)
    assert np.all(st[T >= s + r] == a)


def test_ramp_longer_than_a_segment_is_refused():
    with pytest.raises(InputError) as info:
        input_3211(T, 1.0, 0.25, ramp_s=0.3)
    assert info.value.field == "ramp_s"


# ---------------------------------------------------------------- sweeps


def log_sweep(**changes):
    values = dict(
        omega_min_rad_s=0.5,
        omega_max_rad_s=12.0,
        duration_s=40.0,
        dwell_s=2 * 2 * math.pi / 0.5,
        fade_s=3.0,
        amplitude=8.0,
        start_s=1.0,
    )
    return SweepDesign(**(values | changes))


def smooth(design, t):
    """Samples inside the input, away from its ends and from the dwell-to-chirp kink of ω(t)."""
    kink = design.start_s + design.dwell_s
    return (t > design.start_s + 0.01) & (t < design.end_s - 0.01) & (np.abs(t - kink) > 0.01)


def test_log_sweep_frequency_is_the_derivative_of_its_phase():
    design = log_sweep()
    t = np.arange(0, int(42.0 / 1e-3) + 1) * 1e-3
    derivative = np.gradient(design.phase_rad(t), t)
    mask = smooth(design, t)
    assert np.allclose(derivative[mask], design.instantaneous_omega(t)[mask], rtol=1e-7)
    start, end = design.instantaneous_omega([design.start_s, design.end_s])
    assert start == pytest.approx(0.5, rel=1e-12) and end == pytest.approx(12.0, rel=1e-12)
    # Exponential law: geometric mean half-way through the chirp.
    middle = design.start_s + design.dwell_s + design.sweep_s / 2
    assert design.instantaneous_omega([middle])[0] == pytest.approx(math.sqrt(0.5 * 12.0))
    assert np.all(np.isnan(design.instantaneous_omega([0.5, design.end_s + 0.1])))


def test_linear_sweep_frequency_is_linear_in_time():
    design = log_sweep(kind="linear")
    t = np.arange(0, int(42.0 / 1e-3) + 1) * 1e-3
    derivative = np.gradient(design.phase_rad(t), t)
    mask = smooth(design, t)
    assert np.allclose(derivative[mask], design.instantaneous_omega(t)[mask], rtol=1e-7)
    middle = design.start_s + design.dwell_s + design.sweep_s / 2
    assert design.instantaneous_omega([middle])[0] == pytest.approx((0.5 + 12.0) / 2)


def test_dwell_holds_whole_periods_at_the_lowest_frequency():
    design = log_sweep(dwell_s=20.0, fade_s=0.0)  # 20 s is 1.59 periods of 0.5 rad/s
    period = 2 * math.pi / 0.5
    assert design.dwell_s == pytest.approx(2 * period)
    assert design.dwell_periods == 2
    t = np.arange(0, int(42.0 / 1e-3) + 1) * 1e-3
    dwell = (t >= 1.0) & (t <= 1.0 + design.dwell_s)
    y = design.signal(t)
    assert np.allclose(y[dwell], 8.0 * np.sin(0.5 * (t[dwell] - 1.0)), atol=1e-9)
    assert np.allclose(design.instantaneous_omega(t[dwell]), 0.5)
    end_phase = design.phase_rad([1.0 + design.dwell_s])[0]
    assert end_phase == pytest.approx(2 * 2 * math.pi, rel=1e-12)


def test_fade_envelope_starts_and_ends_at_zero():
    design = log_sweep(fade_s=4.0)
    t = np.arange(0, int(42.0 / 1e-3) + 1) * 1e-3
    envelope = design.envelope(t)
    assert design.envelope([1.0, 41.0]).tolist() == [0.0, 0.0]
    assert design.envelope([3.0, 39.0]) == pytest.approx([0.5, 0.5])  # half-way through the fades
    assert np.all(envelope[(t >= 5.0) & (t <= 37.0)] == 1.0)
    assert np.all(envelope[(t < 1.0) | (t > 41.0)] == 0.0)
    y = design.signal(t)
    assert np.max(np.abs(y)) <= 8.0
    assert np.allclose(y[(t <= 1.0) | (t >= 41.0)], 0.0, rtol=0.0, atol=1e-12)


def test_frequency_sweep_function_matches_its_design():
    t = np.arange(0, 4001) * 0.01
    y = frequency_sweep(t, 5.0, 1.0, 10.0, start_s=2.0, duration_s=30.0, dwell_s=0.0, fade_s=1.0)
    expected = SweepDesign(1.0, 10.0, 30.0, 0.0, 1.0, 5.0, start_s=2.0).signal(t)
    assert np.array_equal(y, expected)
    assert np.all(y[(t < 2.0) | (t > 32.0)] == 0.0)


def test_design_rule_numbers():
    design = design_sweep(2.0, 5.0, amplitude=10.0)
    assert design.omega_min_rad_s == pytest.approx(1.0)  # 0.5 ω_BW
    assert design.omega_max_rad_s == pytest.approx(12.5)  # 2.5 ω180
    lowest_period = 2 * math.pi / 1.0
    assert design.duration_s == pytest.approx(5 * lowest_period)  # >= 5 periods, dwell + sweep
    assert design.dwell_s == pytest.approx(2 * lowest_period)
    assert design.duration_s >= 5 * lowest_period - 1e-12
    longer = design_sweep(2.0, 5.0, amplitude=10.0, duration_s=60.0)
    assert longer.duration_s == 60.0
    with pytest.raises(InputError) as info:
        design_sweep(2.0, 5.0, amplitude=10.0, duration_s=30.0)  # < 31.4 s
    assert info.value.field == "duration_s"


@pytest.mark.parametrize(
    ("omega_bw", "omega_180", "field"),
    [
        (None, 5.0, "omega_bw_rad_s"),
        (2.0, None, "omega_180_rad_s"),
        (0.0, 5.0, "omega_bw_rad_s"),
        (2.0, -5.0, "omega_180_rad_s"),
        (6.0, 5.0, "omega_bw_rad_s"),
        (float("nan"), 5.0, "omega_bw_rad_s"),
    ],
)
def test_design_rule_refuses_bad_frequencies(omega_bw, omega_180, field):
    with pytest.raises(InputError) as info:
        design_sweep(omega_bw, omega_180, amplitude=10.0)
    assert info.value.field == field


# ---------------------------------------------------------------- multisine


def test_multisine_crest_factor_and_spectrum():
    base_period = 10.0
    harmonics = np.arange(1, 31)
    omega = harmonics * 2 * math.pi / base_period
    n = 4000  # samples per base period
    t = 1.0 + np.arange(-200, n) * (base_period / n)
    y = multisine(t, 6.0, omega, start_s=1.0)
    assert np.all(y[:200] == 0.0)
    record = y[200:]  # exactly one base period from the start
    assert np.max(np.abs(record)) == pytest.approx(6.0, rel=1e-12)
    crest = np.max(np.abs(record)) / np.sqrt(np.mean(record**2))
    assert crest < 1.8
    zero_phase = np.cos(np.outer(t[200:] - 1.0, omega)).sum(axis=1)
    assert np.max(np.abs(zero_phase)) / np.sqrt(np.mean(zero_phase**2)) > 5.0
    power = np.abs(np.fft.rfft(record)) ** 2
    requested = np.zeros(power.size, dtype=bool)
    requested[harmonics] = True
    assert power[~requested].sum() < 1e-20 * power.sum()
    assert np.allclose(power[requested], power[requested].mean(), rtol=1e-9)  # equal components
    assert np.array_equal(y, multisine(t, 6.0, omega, start_s=1.0))


# ---------------------------------------------------------------- bad signal arguments


def test_bad_signal_arguments():
    uneven = T.copy()
    uneven[10] += DT / 3
    cases = [
        (lambda: step(uneven, 1.0), "t_s"),
        (lambda: step(T[::-1], 1.0), "t_s"),
        (lambda: step([1.0], 1.0), "t_s"),
        (lambda: step(T, float("nan")), "amplitude"),
        (lambda: step(T, 1.0, start_s=-1.0), "start_s"),
        (lambda: pulse(T, 1.0, 0.0), "width_s"),
        (lambda: pulse(T, 1.0, -0.5), "width_s"),
        (lambda: pulse(T, 1.0, 0.5, ramp_s=-0.1), "ramp_s"),
        (lambda: doublet(T, 1.0, 4.0), "t_s"),  # ends after the grid
        (lambda: input_3211(T, float("inf"), 0.5), "amplitude"),
        (lambda: input_3211(T, 1.0, float("nan")), "unit_s"),
        (lambda: frequency_sweep(T, 1.0, 2.0, 1.0, duration_s=5.0), "omega_max_rad_s"),
        (lambda: frequency_sweep(T, 1.0, 1.0, 300.0, duration_s=6.5, dwell_s=0.0), "t_s"),
        (lambda: log_sweep(fade_s=25.0), "fade_s"),
        (lambda: log_sweep(dwell_s=40.0), "dwell_s"),
        (lambda: log_sweep(kind="cubic"), "kind"),
        (lambda: multisine(T, 1.0, []), "omega_rad_s"),
        (lambda: multisine(T, 1.0, [2.0, 1.0]), "omega_rad_s"),
        (lambda: multisine(T, 1.0, [1.0, -2.0]), "omega_rad_s"),
    ]
    for call, field in cases:
        with pytest.raises(InputError) as info:
            call()
        assert info.value.field == field, info.value


# ---------------------------------------------------------------- catalogue

REQUIRED = [
    "ftm.pitch.sweep.hover",
    "ftm.roll.sweep.hover",
    "ftm.yaw.sweep.hover",
    "ftm.heave.sweep.hover",
    "ftm.pitch.quickness_pulses.hover",
    "ftm.roll.quickness_pulses.hover",
    "ftm.yaw.quickness_pulses.hover",
    "ftm.heave.step.hover",
    "ftm.pitch.control_power_steps.hover",
    "ftm.roll.control_power_steps.hover",
    "ftm.yaw.control_power_steps.hover",
    "ftm.pitch.coupling_step.hover",
    "ftm.roll.coupling_step.hover",
    "ftm.heave.yaw_coupling_step.hover",
    "ftm.pitch.sweep.forward_flight",
    "ftm.roll.sweep.forward_flight",
]


@pytest.fixture(scope="module")
def catalogue():
    return load_catalogue()


def test_every_entry_loads_and_references_existing_criteria(catalogue):
    criteria = {c.id: c for c in load_criteria().criteria}
    assert set(REQUIRED) <= set(catalogue.ids)
    assert len(set(catalogue.ids)) == len(catalogue.ids)
    for ftm in catalogue.ftms:
        assert ftm.status in ("sourced", "provisional", "illustrative")
        assert ftm.source.strip() and ftm.status_note.strip()
        for criterion_id in ftm.criteria:
            criterion = criteria[criterion_id]
            assert criterion.axis == ftm.axis
            assert criterion.flight_phase == ftm.flight_condition.regime
            assert criterion.mte in ("any", *ftm.mte_class)
    fed = {cid for ftm in catalogue.ftms for cid in ftm.criteria}
    assert {c for c in criteria if c.startswith("ads33e.heave")} <= fed
    forward = catalogue.get("ftm.pitch.sweep.forward_flight").flight_condition
    assert (forward.regime, forward.speed_m_s) == ("forward_flight", 6.0)


def test_every_entry_builds_its_input(catalogue):
    t = np.arange(0, 120 * 100 + 1) * 0.01
    for ftm in catalogue.ftms:
        for run in range(ftm.runs):
            y = ftm.signal(t, run=run, omega_bw_rad_s=2.0, omega_180_rad_s=5.0)
            assert y.shape == t.shape and np.all(y[t < ftm.input.start_s] == 0.0)
            peak = abs(ftm.input.amplitude_pct[run])
            assert 0.0 < np.max(np.abs(y)) <= peak + 1e-9 and peak <= 100.0
            if ftm.input.kind != "sweep":
                assert np.max(np.abs(y)) == peak


def test_catalogue_inputs_match_the_signal_functions(catalogue):
    t = np.arange(0, 60 * 100 + 1) * 0.01
    steps = catalogue.get("ftm.yaw.control_power_steps.hover")
    assert steps.runs == 2
    assert np.array_equal(steps.signal(t, run=1), step(t, -100.0, 1.0))
    pulses = catalogue.get("ftm.roll.quickness_pulses.hover")
    assert np.array_equal(pulses.signal(t, run=1), pulse(t, pulses.input.amplitude_pct[1], 1.0))
    sweep = catalogue.get("ftm.pitch.sweep.hover")
    y = sweep.signal(t, omega_bw_rad_s=2.0, omega_180_rad_s=5.0)
    assert np.array_equal(y, design_sweep(2.0, 5.0, amplitude=10.0).signal(t))


def test_lookup_by_id_and_metric(catalogue):
    bandwidth = {ftm.id for ftm in catalogue.for_metric("bandwidth")}
    assert bandwidth == {
        "ftm.pitch.sweep.hover",
        "ftm.roll.sweep.hover",
        "ftm.yaw.sweep.hover",
        "ftm.pitch.sweep.forward_flight",
        "ftm.roll.sweep.forward_flight",
    }
    assert {f.id for f in catalogue.for_metric("control_power")} == {
        f"ftm.{axis}.control_power_steps.hover" for axis in ("pitch", "roll", "yaw")
    }
    with pytest.raises(InputError, match="unknown metric"):
        catalogue.for_metric("agility")
    with pytest.raises(InputError, match=r"close ids: ftm\.pitch\.sweep\.hover"):
        catalogue.get("ftm.pitch.sweep.hovr")


def test_ftm_signal_refusals(catalogue):
    t = np.arange(0, 60 * 100 + 1) * 0.01
    sweep = catalogue.get("ftm.roll.sweep.hover")
    with pytest.raises(InputError) as info:
        sweep.signal(t, omega_bw_rad_s=2.0)
    assert info.value.field == "omega_180_rad_s"
    with pytest.raises(InputError) as info:
        catalogue.get("ftm.heave.step.hover").signal(np.arange(0, 501) * 0.01)  # 5 s only
    assert info.value.field == "t_s"
    with pytest.raises(InputError) as info:
        catalogue.get("ftm.heave.step.hover").signal(t, run=1)
    assert info.value.field == "run"


def raw_catalogue():
    return yaml.safe_load((data_dir("requirements") / "ftm.yaml").read_text(encoding="utf-8"))


def load_modified(tmp_path, change):
    data = copy.deepcopy(raw_catalogue())
    change(data)
    path = tmp_path / "ftm.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return path, load_catalogue(path)


def first_entry(**values):
    def change(data):
        data["ftms"][0].update(values)

    return change


@pytest.mark.parametrize(
    ("change", "field", "message"),
    [
        (first_entry(colour="red"), "ftms.0.colour", "unknown key"),
        (first_entry(axis="surge"), "ftms.0.axis", "pitch"),
        (
            first_entry(criteria=["ads33e.bandwidth.pitch.hover.trackin"]),
            "ftms.0.criteria.0",
            "unknown criterion",
        ),
        (
            first_entry(criteria=["ads33e.bandwidth.roll.hover.tracking"]),
            "ftms.0.criteria.0",
            "roll criterion",
        ),
        (
            first_entry(criteria=["ads33e.bandwidth.pitch.forward_flight.tracking"]),
            "ftms.0.criteria.0",
            "forward_flight",
        ),
        (
            first_entry(criteria=["ads33e.control_power.pitch.hover"]),
            "ftms.0.criteria.0",
            "control_power",
        ),
        (first_entry(mte_class=["all_other"]), "ftms.0.criteria.0", "tracking MTEs"),
        (first_entry(metrics=["bandwidth"]), "ftms.0.criteria.0", "phase_delay"),
        (first_entry(metrics=["bandwidth", "bandwidth"]), "ftms.0.metrics", "repeat"),
        (first_entry(status="guessed"), "ftms.0.status", "sourced"),
        (
            first_entry(flight_condition={"regime": "forward_flight"}),
            "ftms.0.flight_condition",
            "speed_m_s",
        ),
        (
            first_entry(input={"kind": "pulse", "amplitude_pct": 120.0, "width_s": 1.0}),
            "ftms.0.input.pulse.amplitude_pct.0",
            "100",
        ),
        (
            first_entry(
                input={"kind": "pulse", "amplitude_pct": 10.0, "width_s": 0.5, "ramp_s": 0.6}
            ),
            "ftms.0.input.pulse",
            "ramp_s",
        ),
        (first_entry(input={"kind": "chirp", "amplitude_pct": 10.0}), "ftms.0.input", "chirp"),
        (first_entry(id="ftm.roll.sweep.hover"), "ftms", "repeats"),
    ],
)
def test_bad_catalogue_names_file_and_field(tmp_path, change, field, message):
    with pytest.raises(InputError) as info:
        load_modified(tmp_path, change)
    assert info.value.file == str(tmp_path / "ftm.yaml")
    assert info.value.field == field
    assert message in info.value.message


def test_3211_and_multisine_entries(tmp_path):
    def change(data):
        data["ftms"][0]["input"] = {"kind": 3211, "amplitude_pct": 20.0, "unit_s": 0.5}
        data["ftms"][1]["input"] = {
            "kind": "multisine",
            "amplitude_pct": 5.0,
            "omega_rad_s": [1.0, 2.0, 3.0],
        }

    _, catalogue = load_modified(tmp_path, change)
    t = np.arange(0, 30 * 100 + 1) * 0.01
    first, second = catalogue.ftms[:2]
    assert np.array_equal(first.signal(t), input_3211(t, 20.0, 0.5, 1.0))
    assert np.array_equal(second.signal(t), multisine(t, 5.0, [1.0, 2.0, 3.0], start_s=1.0))


def test_missing_catalogue_file(tmp_path):
    with pytest.raises(InputError, match="file not found"):
        load_catalogue(tmp_path / "absent.yaml")
