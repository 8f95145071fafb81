"""Predicted-HQ metrics flown on the nonlinear model: manoeuvres in, metrics out.

Each study builds the flight-test inputs of one metric, flies them from a trim point as one
batch (one sample per input size or axis), and measures the response with the time-domain and
identification metrics. The studies record the inputs they flew.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from hqcert.axes import AXES, response_type
from hqcert.dynamics.closed_loop import PILOT_INPUTS, ClosedLoopVehicle
from hqcert.dynamics.simulate import simulate
from hqcert.dynamics.trim import TrimResult
from hqcert.dynamics.vehicle import STATE_INDEX, climb_rate_m_s
from hqcert.errors import InputError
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


def _fly(aircraft: Aircraft, result: TrimResult, t_s: np.ndarray, pilot: np.ndarray):
    return simulate(aircraft, result, t_s, pilot, n_samples=pilot.shape[0]).history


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
    _, attitude, rate = _CHANNELS[axis]
    t = _time(duration_s)
    pilot, kind, amplitudes = _quickness_pilot(aircraft, axis, targets_deg, t)
    history = _fly(aircraft, result, t, pilot)
    points = tuple(
        attitude_quickness(t, history.x[k, :, attitude], history.x[k, :, rate], start_s=START_S)
        for k in range(len(targets_deg))
    )
    return QuicknessStudy(axis, tuple(targets_deg), kind, tuple(amplitudes), points)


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
    axis: str,
    targets_deg: tuple[float, ...],
    system: ClosedLoopVehicle,
    *,
    duration_s: float = 3.0,
) -> tuple[np.ndarray, np.ndarray]:
    """The quickness study flown by every sample of a closed loop with per-sample parameters.

    Parameters
    ----------
    system : ClosedLoopVehicle
        Closed loop whose vehicle holds ``n_mc × len(targets_deg)`` samples, sample-major
        (sample ``i`` flies change ``k`` in record ``i * len(targets_deg) + k``).

    Returns
    -------
    min_change_deg, quickness_per_s : numpy.ndarray, shape (n_mc, len(targets_deg))
        NaN where a point is undefined.
    """
    _, attitude, rate = _CHANNELS[axis]
    t = _time(duration_s)
    pilot, _, _ = _quickness_pilot(aircraft, axis, targets_deg, t)
    k = len(targets_deg)
    n_records = system.vehicle.n_samples
    if n_records % k:
        raise InputError(f"closed loop has {n_records} samples, not a multiple of {k} changes")
    history = simulate(
        aircraft, result, t, np.tile(pilot, (n_records // k, 1, 1)), system=system
    ).history
    points = [
        attitude_quickness(t, history.x[j, :, attitude], history.x[j, :, rate], start_s=START_S)
        for j in range(n_records)
    ]
    change = np.array([np.nan if p.min_change_deg is None else p.min_change_deg for p in points])
    quick = np.array([np.nan if p.q_per_s is None else p.q_per_s for p in points])
    return change.reshape(-1, k), quick.reshape(-1, k)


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
    t = _time(duration_s)
    signals = [
        (_CHANNELS[a][0], step(t, sign * stick_pct, start_s=START_S))
        for a in axes
        for sign in (1.0, -1.0)
    ]
    history = _fly(aircraft, result, t, _batch(t, signals))
    out = {}
    for k, axis in enumerate(axes):
        rate = _CHANNELS[axis][2]
        pos, neg = (
            achieved_rate(
                t, history.x[2 * k + j, :, rate], start_s=START_S, window_s=t[-1] - START_S
            )
            for j in (0, 1)
        )
        out[axis] = ControlPower(axis, stick_pct, pos, neg)
    return out


def heave_study(
    aircraft: Aircraft, result: TrimResult, *, amplitude_pct: float = 10.0, duration_s: float = 7.0
) -> HeaveFit:
    """Collective step in hover; first-order-with-delay fit of the vertical rate."""
    t = _time(duration_s)
    collective = step(t, amplitude_pct, start_s=START_S)
    history = _fly(aircraft, result, t, _batch(t, [("d_col", collective)]))
    h_dot = climb_rate_m_s(history.x[0])
    return heave_fit(t, h_dot - h_dot[0], collective)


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
    history = _fly(aircraft, result, t, _batch(t, signals))
    x_pitch, x_roll = history.x[0], history.x[1]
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
    history = _fly(aircraft, result, t, _batch(t, signals))
    law_kind = {a: response_type(aircraft.spec.control_laws, a) for a in axes}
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
        d = designs[axis]
        metric, flags = bandwidth_of_identified(ident, response_type=law_kind[axis])
        out[axis] = IdentifiedBandwidth(axis, ident, metric, flags, asdict(d))
    return out
