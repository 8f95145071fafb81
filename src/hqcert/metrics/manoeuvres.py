"""Predicted-HQ metrics flown on the nonlinear model: manoeuvres in, metrics out.

Each study is a :class:`Manoeuvre`: the flight-test inputs of one metric (one record per input
size or axis, on the :data:`STEP_S` grid from t = 0) and how the metric reads its records with
the time-domain and identification metrics. :func:`fly` flies any set of manoeuvres from one
trim point as one batch (shorter records padded and cut: the batched integrator's cost per step
hardly grows with the batch), and the study functions (:func:`quickness_study`,
:func:`heave_study`, …) fly their own manoeuvre alone through it. The studies record the inputs
they flew.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass

import numpy as np

from hqcert.axes import AXES, response_type
from hqcert.dynamics.closed_loop import PILOT_INPUTS, ClosedLoopVehicle
from hqcert.dynamics.integrate import TimeHistory
from hqcert.dynamics.simulate import Simulation, simulate
from hqcert.dynamics.trim import TrimResult
from hqcert.dynamics.vehicle import STATE_INDEX, climb_rate_m_s
from hqcert.dynamics.wind import SampledWind
from hqcert.errors import AnalysisError, InputError
from hqcert.ftm.signals import design_sweep, pulse, step
from hqcert.metrics.bandwidth import BandwidthResult
from hqcert.metrics.identification import (
    IdentifiedResponse,
    bandwidth_of_identified,
    identify,
)
from hqcert.metrics.time_domain import (
    Coupling,
    HeaveFit,
    Quickness,
    RateAchieved,
    achieved_rate,
    attitude_quickness,
    heave_fit,
    pitch_roll_coupling,
)
from hqcert.model.load import Aircraft

#: axis -> (pilot input, attitude state index, rate state index)
_CHANNELS = {
    name: (axis.pilot_input, STATE_INDEX[axis.attitude], STATE_INDEX[axis.rate])
    for name, axis in AXES.items()
}
STEP_S = 0.005
START_S = 1.0


def _time(duration_s: float) -> np.ndarray:
    return np.arange(0.0, duration_s, STEP_S)


def _batch(t_s: np.ndarray, signals: list[tuple[str, np.ndarray]]) -> np.ndarray:
    """Pilot inputs (n_samples, n_t, 5), one sample per (input name, history)."""
    pilot = np.zeros((len(signals), t_s.size, len(PILOT_INPUTS)))
    for k, (name, values) in enumerate(signals):
        pilot[k, :, PILOT_INPUTS.index(name)] = values
    return pilot


@dataclass(frozen=True)
class Manoeuvre:
    """The records one study flies from a trim, and how the study reads them.

    Attributes
    ----------
    label : str
        What is flown (for a run's log), e.g. ``"pitch quickness"``.
    t_s : numpy.ndarray, shape (n_t,)
        Time grid [s]: ``STEP_S`` steps from 0.
    pilot : numpy.ndarray, shape (n_records, n_t, 5)
        Pilot-input deviations from trim per record (:data:`PILOT_INPUTS`).
    measure : callable
        ``measure(simulation)`` → the study's result, from a
        :class:`~hqcert.dynamics.simulate.Simulation` holding just its records on ``t_s``.
    wind : SampledWind, optional
        Air-mass motion of each record on ``t_s`` (None: calm air).
    """

    label: str
    t_s: np.ndarray
    pilot: np.ndarray
    measure: Callable[[Simulation], object]
    wind: SampledWind | None = None

    @property
    def n_records(self) -> int:
        return self.pilot.shape[0]


def fly(aircraft: Aircraft, result: TrimResult, manoeuvres: Sequence[Manoeuvre]) -> list:
    """Fly manoeuvres from one trim point as one batch; each one's result, in order.

    Records shorter than the longest are padded (zero stick, calm air) and each sample is
    integrated over its own record only (``n_steps``), then cut: every operation on the batch
    is row by row, so a record gives the same numbers as flown alone. Manoeuvres whose time
    grids are not prefixes of one another fly in separate batches.
    """
    out: list = [None] * len(manoeuvres)
    for group in _grid_groups(manoeuvres):
        members = [manoeuvres[i] for i in group]
        t, pilot, n_steps, wind, rows = _stacked(members)
        try:
            sim = simulate(
                aircraft, result, t, pilot, n_samples=pilot.shape[0], wind=wind, n_steps=n_steps
            )
        except AnalysisError as exc:
            flown = ", ".join(
                f"{m.label} (samples {r.start}-{r.stop - 1})"
                for m, r in zip(members, rows, strict=True)
            )
            raise AnalysisError(f"{exc}; the batch flew {flown}") from None
        for i, m, r in zip(group, members, rows, strict=True):
            out[i] = m.measure(_records(sim, r, m.t_s.size))
    return out


def _grid_groups(manoeuvres: Sequence[Manoeuvre]) -> list[list[int]]:
    """Indices of the manoeuvres by shared time grid (each grid a prefix of the longest)."""
    order = sorted(range(len(manoeuvres)), key=lambda i: -manoeuvres[i].t_s.size)
    groups: list[list[int]] = []
    for i in order:
        t = manoeuvres[i].t_s
        for group in groups:
            if np.array_equal(manoeuvres[group[0]].t_s[: t.size], t):
                group.append(i)
                break
        else:
            groups.append([i])
    return [sorted(g) for g in groups]


def _stacked(manoeuvres: Sequence[Manoeuvre]):
    """The batch of manoeuvres sharing a grid: time grid, pilot inputs (n, n_t, 5), steps per
    record, the wind of every record (None when all fly in calm air) and each one's rows."""
    t = max((m.t_s for m in manoeuvres), key=np.size)
    n = sum(m.n_records for m in manoeuvres)
    pilot = np.zeros((n, t.size, len(PILOT_INPUTS)))
    n_steps = np.empty(n, dtype=np.intp)
    windy = [m for m in manoeuvres if m.wind is not None]
    velocity = np.zeros((n, t.size, 3)) if windy else None
    rates = np.zeros((n, t.size, 3)) if any(m.wind.rates_rad_s is not None for m in windy) else None
    rows, first = [], 0
    for m in manoeuvres:
        r = slice(first, first + m.n_records)
        pilot[r, : m.t_s.size] = m.pilot
        n_steps[r] = m.t_s.size - 1
        if m.wind is not None:
            if m.wind.frame != "body" or not np.array_equal(m.wind.t_s, m.t_s):
                raise InputError(f"{m.label}: its wind must be in body axes on its time grid")
            velocity[r, : m.t_s.size] = m.wind.velocity_m_s
            if m.wind.rates_rad_s is not None:
                rates[r, : m.t_s.size] = m.wind.rates_rad_s
        rows.append(r)
        first = r.stop
    wind = None if velocity is None else SampledWind(t, velocity, rates)
    return t, pilot, n_steps, wind, rows


def _records(sim: Simulation, rows, n_t: int) -> Simulation:
    """The simulation of some rows of a batch, on the first ``n_t`` grid times."""
    h = sim.history
    history = TimeHistory(
        h.t_s[:n_t], h.x[rows, :n_t], h.w[rows, :n_t], h.u[rows, :n_t], h.settings
    )
    return Simulation(sim.system, sim.trim, history)


def _law(aircraft: Aircraft, axis: str):
    return getattr(aircraft.spec.control_laws, axis)


def stick_for_attitude_deg(
    aircraft: Aircraft, axis: str, change_deg: float, hold_s: float = 1.0
) -> tuple[str, float, float]:
    """The stick input giving an attitude change: (kind, amplitude in %, width in s).

    Attitude-command axes take a step (the attitude follows the stick); rate-command axes a
    pulse of ``hold_s`` at the rate ``change_deg / hold_s``.
    """
    law = _law(aircraft, axis)
    if law.type == "acah":
        return "step", change_deg / law.stick_gain_deg_per_pct, 0.0
    return "pulse", change_deg / hold_s / law.stick_gain_deg_s_per_pct, hold_s


@dataclass(frozen=True)
class QuicknessStudy:
    """Attitude quickness of one axis from a series of attitude changes of increasing size."""

    axis: str
    targets_deg: tuple[float, ...]
    input_kind: str
    amplitudes_pct: tuple[float, ...]
    points: tuple[Quickness, ...]

    def to_dict(self) -> dict:
        return {
            "axis": self.axis,
            "targets_deg": list(self.targets_deg),
            "input": self.input_kind,
            "amplitudes_pct": list(self.amplitudes_pct),
            "points": [p.to_dict() for p in self.points],
        }

    def to_frame(self):
        """One row per manoeuvre: ``target_deg``, ``amplitude_pct`` and the fields of
        :class:`~hqcert.metrics.time_domain.Quickness` (Q [1/s], peak rate [deg/s], …)."""
        import pandas as pd

        rows = [
            {"target_deg": t, "amplitude_pct": a, **p.to_dict()}
            for t, a, p in zip(self.targets_deg, self.amplitudes_pct, self.points, strict=True)
        ]
        return pd.DataFrame(rows)

    def plot(self, ax=None):
        """Quickness Q [1/s] against the peak attitude change [deg]; returns the axes."""
        from hqcert import plots

        return plots.quickness(self, ax)


def quickness_study(
    aircraft: Aircraft,
    result: TrimResult,
    axis: str,
    targets_deg: tuple[float, ...],
    *,
    duration_s: float = 3.0,
) -> QuicknessStudy:
    """Fly rapid attitude changes of the target sizes (one batch) and measure their quickness.

    Each change is measured over the ``duration_s − 1`` s after the input: the rapid change
    itself, before the translation that follows a held attitude builds up (sideways drift
    brings weathervaning yaw moments that a hovering eVTOL's weak yaw control cannot hold).
    """
    manoeuvre = quickness_manoeuvre(aircraft, axis, targets_deg, duration_s=duration_s)
    return fly(aircraft, result, [manoeuvre])[0]


def quickness_manoeuvre(
    aircraft: Aircraft, axis: str, targets_deg: tuple[float, ...], *, duration_s: float = 3.0
) -> Manoeuvre:
    """The manoeuvre of :func:`quickness_study`: one record per attitude change; its result a
    :class:`QuicknessStudy`."""
    _, attitude, rate = _CHANNELS[axis]
    t = _time(duration_s)
    pilot, kind, amplitudes = _quickness_pilot(aircraft, axis, targets_deg, t)

    def measure(sim: Simulation) -> QuicknessStudy:
        x = sim.history.x
        points = tuple(
            attitude_quickness(t, x[k, :, attitude], x[k, :, rate], start_s=START_S)
            for k in range(len(targets_deg))
        )
        return QuicknessStudy(axis, tuple(targets_deg), kind, tuple(amplitudes), points)

    return Manoeuvre(f"{axis} quickness", t, pilot, measure)


def _quickness_pilot(aircraft: Aircraft, axis: str, targets_deg, t: np.ndarray):
    """Pilot inputs (one sample per attitude change), the input kind and the amplitudes [%]."""
    name = _CHANNELS[axis][0]
    signals, amplitudes = [], []
    kind = "step"
    for target in targets_deg:
        kind, amplitude, width = stick_for_attitude_deg(aircraft, axis, target)
        if abs(amplitude) > 100.0:
            raise InputError(
                f"{axis} attitude change of {target} deg needs {amplitude:.0f} % "
                "stick, beyond full travel"
            )
        signal = (
            step(t, amplitude, start_s=START_S)
            if kind == "step"
            else pulse(t, amplitude, width, start_s=START_S)
        )
        signals.append((name, signal))
        amplitudes.append(amplitude)
    return _batch(t, signals), kind, amplitudes


def sampled_quickness(
    aircraft: Aircraft,
    result: TrimResult,
    studies: Sequence[tuple[str, tuple[float, ...]]],
    system: ClosedLoopVehicle,
    *,
    duration_s: float = 3.0,
) -> list[tuple[np.ndarray, np.ndarray]]:
    """Quickness studies of several axes flown by every sample of a closed loop with
    per-sample parameters, all in one batch.

    Parameters
    ----------
    studies : sequence of (axis, attitude changes [deg])
        The studies each sample flies (``k`` records in all: one per change).
    system : ClosedLoopVehicle
        Closed loop whose vehicle holds ``n_mc × k`` samples, sample-major (sample ``i`` flies
        the records ``i * k`` to ``i * k + k - 1``, the studies in order).

    Returns
    -------
    list of (min_change_deg, quickness_per_s)
        Per study, two arrays of shape (n_mc, len(changes)); NaN where a point is undefined.
    """
    manoeuvres = [
        quickness_manoeuvre(aircraft, axis, tuple(changes), duration_s=duration_s)
        for axis, changes in studies
    ]
    t, pilot, n_steps, _, rows = _stacked(manoeuvres)
    k = pilot.shape[0]
    n_records = system.vehicle.n_samples
    if n_records % k:
        raise InputError(f"closed loop has {n_records} samples, not a multiple of {k} changes")
    n_mc = n_records // k
    sim = simulate(
        aircraft,
        result,
        t,
        np.tile(pilot, (n_mc, 1, 1)),
        system=system,
        n_steps=np.tile(n_steps, n_mc),
    )
    out = []
    for m, r in zip(manoeuvres, rows, strict=True):
        flown = [
            m.measure(_records(sim, slice(i * k + r.start, i * k + r.stop), t.size))
            for i in range(n_mc)
        ]
        change = [
            [np.nan if p.min_change_deg is None else p.min_change_deg for p in f.points]
            for f in flown
        ]
        quick = [[np.nan if p.q_per_s is None else p.q_per_s for p in f.points] for f in flown]
        out.append(
            (
                np.array(change, dtype=float).reshape(n_mc, -1),
                np.array(quick, dtype=float).reshape(n_mc, -1),
            )
        )
    return out


@dataclass(frozen=True)
class ControlPower:
    """Largest rates reached with full stick (both directions), rotor saturation included."""

    axis: str
    stick_pct: float
    positive: RateAchieved
    negative: RateAchieved

    @property
    def rate_deg_s(self) -> float | None:
        """The smaller of the two directions' peak rates [deg/s] (the achievable rate)."""
        values = [r.achievable_rate_deg_s for r in (self.positive, self.negative)]
        return None if None in values else min(values)

    def to_dict(self) -> dict:
        return {
            "axis": self.axis,
            "stick_pct": self.stick_pct,
            "rate_deg_s": self.rate_deg_s,
            "positive": self.positive.to_dict(),
            "negative": self.negative.to_dict(),
        }


def control_power(
    aircraft: Aircraft,
    result: TrimResult,
    axes=("pitch", "roll", "yaw"),
    *,
    duration_s: float = 4.0,
    stick_pct: float = 100.0,
) -> dict[str, ControlPower]:
    """Full-stick steps in both directions on each axis (one batch of 2 × axes samples)."""
    manoeuvre = control_power_manoeuvre(axes, duration_s=duration_s, stick_pct=stick_pct)
    return fly(aircraft, result, [manoeuvre])[0]


def control_power_manoeuvre(
    axes=("pitch", "roll", "yaw"), *, duration_s: float = 4.0, stick_pct: float = 100.0
) -> Manoeuvre:
    """The manoeuvre of :func:`control_power`; its result a dict axis → :class:`ControlPower`."""
    t = _time(duration_s)
    signals = [
        (_CHANNELS[a][0], step(t, sign * stick_pct, start_s=START_S))
        for a in axes
        for sign in (1.0, -1.0)
    ]

    def measure(sim: Simulation) -> dict[str, ControlPower]:
        x = sim.history.x
        out = {}
        for k, axis in enumerate(axes):
            rate = _CHANNELS[axis][2]
            pos, neg = (
                achieved_rate(t, x[2 * k + j, :, rate], start_s=START_S, window_s=t[-1] - START_S)
                for j in (0, 1)
            )
            out[axis] = ControlPower(axis, stick_pct, pos, neg)
        return out

    return Manoeuvre("full-stick control power", t, _batch(t, signals), measure)


def heave_study(
    aircraft: Aircraft, result: TrimResult, *, amplitude_pct: float = 10.0, duration_s: float = 7.0
) -> HeaveFit:
    """Collective step in hover; first-order-with-delay fit of the vertical rate."""
    manoeuvre = heave_manoeuvre(amplitude_pct=amplitude_pct, duration_s=duration_s)
    return fly(aircraft, result, [manoeuvre])[0]


def heave_manoeuvre(*, amplitude_pct: float = 10.0, duration_s: float = 7.0) -> Manoeuvre:
    """The manoeuvre of :func:`heave_study`; its result a :class:`HeaveFit`."""
    t = _time(duration_s)
    collective = step(t, amplitude_pct, start_s=START_S)

    def measure(sim: Simulation) -> HeaveFit:
        h_dot = climb_rate_m_s(sim.history.x[0])
        return heave_fit(t, h_dot - h_dot[0], collective)

    pilot = _batch(t, [("d_col", collective)])
    return Manoeuvre(f"{amplitude_pct:g} % collective step", t, pilot, measure)


@dataclass(frozen=True)
class CouplingStudy:
    """Pitch↔roll coupling from steps on each axis."""

    pitch_to_roll: Coupling
    roll_to_pitch: Coupling

    def to_dict(self) -> dict:
        return {
            "pitch_to_roll": self.pitch_to_roll.to_dict(),
            "roll_to_pitch": self.roll_to_pitch.to_dict(),
        }


def coupling_study(
    aircraft: Aircraft, result: TrimResult, *, change_deg: float = 10.0, window_s: float = 4.0
) -> CouplingStudy:
    """Attitude changes on pitch and on roll (one batch); off-axis ratio within the window."""
    manoeuvre = coupling_manoeuvre(aircraft, change_deg=change_deg, window_s=window_s)
    return fly(aircraft, result, [manoeuvre])[0]


def coupling_manoeuvre(
    aircraft: Aircraft, *, change_deg: float = 10.0, window_s: float = 4.0
) -> Manoeuvre:
    """The manoeuvre of :func:`coupling_study`; its result a :class:`CouplingStudy`."""
    t = _time(START_S + window_s + 0.5)
    signals = []
    for axis in ("pitch", "roll"):
        kind, amplitude, width = stick_for_attitude_deg(aircraft, axis, change_deg)
        sig = (
            step(t, amplitude, start_s=START_S)
            if kind == "step"
            else pulse(t, amplitude, width, start_s=START_S)
        )
        signals.append((_CHANNELS[axis][0], sig))

    def measure(sim: Simulation) -> CouplingStudy:
        x_pitch, x_roll = sim.history.x[0], sim.history.x[1]
        theta, phi = STATE_INDEX["theta"], STATE_INDEX["phi"]
        return CouplingStudy(
            pitch_roll_coupling(
                t,
                x_pitch[:, theta] - x_pitch[0, theta],
                x_pitch[:, phi] - x_pitch[0, phi],
                start_s=START_S,
                window_s=window_s,
            ),
            pitch_roll_coupling(
                t,
                x_roll[:, phi] - x_roll[0, phi],
                x_roll[:, theta] - x_roll[0, theta],
                start_s=START_S,
                window_s=window_s,
            ),
        )

    return Manoeuvre("pitch and roll coupling", t, _batch(t, signals), measure)


@dataclass(frozen=True)
class IdentifiedBandwidth:
    """Bandwidth from a response identified on simulated frequency sweeps, with the flags."""

    axis: str
    identified: IdentifiedResponse
    bandwidth: BandwidthResult | None
    flags: tuple[str, ...]
    sweep: dict

    def to_dict(self) -> dict:
        return {
            "axis": self.axis,
            "flags": list(self.flags),
            "sweep": self.sweep,
            "bandwidth": None if self.bandwidth is None else self.bandwidth.to_dict(),
            "coherent_band_rad_s": self.identified.coherent_band_rad_s,
        }


#: analysis band of identified bandwidths: 0.5 ω_BW to 2.5 ω180 (fidelity.md sweep design)
ANALYSIS_MIN_PER_OMEGA_BW, ANALYSIS_MAX_PER_OMEGA_180 = 0.5, 2.5
#: the sweep excites 25 % beyond both ends, so the analysis band avoids the fades
SWEEP_MARGIN = 0.8
SWEEP_S = 30.0


def window_lengths_s(omega_min_rad_s: float, sweep_s: float, n: int = 4) -> tuple[float, ...]:
    """Window lengths for a sweep: from 2 to 5 periods of the lowest analysis frequency,
    capped at 40 % of the sweep (log-spaced)."""
    period = 2 * np.pi / omega_min_rad_s
    return tuple(np.geomspace(2 * period, max(2 * period, min(5 * period, 0.4 * sweep_s)), n))


def identified_bandwidth(
    aircraft: Aircraft,
    result: TrimResult,
    axes: tuple[str, ...],
    expected: dict[str, BandwidthResult],
    *,
    amplitude_pct: float = 5.0,
    records: int = 2,
    sweep_s: float = SWEEP_S,
) -> dict[str, IdentifiedBandwidth]:
    """Fly frequency sweeps designed from the analytic ω_BW and ω180, identify each attitude
    response and compute its bandwidth; all sweeps of all axes fly as one batch.

    Each axis gets ``records`` sweeps of ``sweep_s`` (alternate ones mirrored), exciting 25 %
    beyond the analysis band 0.5 ω_BW to 2.5 ω180 at each end; the response is identified over
    the analysis band (window lengths from :func:`window_lengths_s`).
    """
    manoeuvre = sweep_manoeuvre(
        aircraft, axes, expected, amplitude_pct=amplitude_pct, records=records, sweep_s=sweep_s
    )
    return fly(aircraft, result, [manoeuvre])[0]


def sweep_manoeuvre(
    aircraft: Aircraft,
    axes: tuple[str, ...],
    expected: dict[str, BandwidthResult],
    *,
    amplitude_pct: float = 5.0,
    records: int = 2,
    sweep_s: float = SWEEP_S,
) -> Manoeuvre:
    """The manoeuvre of :func:`identified_bandwidth`; its result a dict axis →
    :class:`IdentifiedBandwidth`."""
    designs = {}
    for axis in axes:
        analytic = expected[axis]
        if analytic.omega_bw_rad_s is None or analytic.omega_180_rad_s is None:
            raise InputError(
                f"{axis}: a sweep needs the expected omega_BW and omega_180; "
                f"the analytic bandwidth is undefined ({analytic.reason})"
            )
        designs[axis] = design_sweep(
            analytic.omega_bw_rad_s,
            analytic.omega_180_rad_s,
            amplitude=amplitude_pct,
            start_s=START_S,
            duration_s=sweep_s,
            omega_min_per_omega_bw=SWEEP_MARGIN * ANALYSIS_MIN_PER_OMEGA_BW,
            omega_max_per_omega_180=ANALYSIS_MAX_PER_OMEGA_180 / SWEEP_MARGIN,
        )
    duration = max(d.end_s for d in designs.values()) + 1.0
    t = _time(duration)
    signals = []
    for axis in axes:
        d = designs[axis]
        for record in range(records):
            sign = 1.0 if record % 2 == 0 else -1.0  # mirrored records
            signals.append((_CHANNELS[axis][0], sign * d.signal(t)))
    law_kind = {a: response_type(aircraft.spec.control_laws, a) for a in axes}

    def measure(sim: Simulation) -> dict[str, IdentifiedBandwidth]:
        history = sim.history
        out = {}
        for j, axis in enumerate(axes):
            name, attitude, _ = _CHANNELS[axis]
            rows = range(j * records, (j + 1) * records)
            u = [history.u[k][:, PILOT_INPUTS.index(name)] for k in rows]
            y = [history.x[k][:, attitude] - history.x[k][0, attitude] for k in rows]
            analysis = (
                ANALYSIS_MIN_PER_OMEGA_BW * expected[axis].omega_bw_rad_s,
                ANALYSIS_MAX_PER_OMEGA_180 * expected[axis].omega_180_rad_s,
            )
            ident = identify(
                t,
                u,
                y,
                omega_min_rad_s=analysis[0],
                omega_max_rad_s=analysis[1],
                window_lengths_s=window_lengths_s(analysis[0], sweep_s),
            )
            metric, flags = bandwidth_of_identified(ident, response_type=law_kind[axis])
            out[axis] = IdentifiedBandwidth(axis, ident, metric, flags, asdict(designs[axis]))
        return out

    label = f"frequency sweeps ({', '.join(axes)})"
    return Manoeuvre(label, t, _batch(t, signals), measure)
