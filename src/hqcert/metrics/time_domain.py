"""ADS-33E time-domain handling-qualities metrics from sampled time histories.

Every function takes 1-D arrays on one uniform, strictly increasing time grid [s] and returns a
frozen result whose ``reason`` is None, or says why the metric is undefined (its values are then
None). Angles and angular rates are given in rad and rad/s and reported in deg and deg/s.

* Heave response (hover, ADS-33E-PRF height response): the vertical rate after a collective
  step is fitted by least squares to ``ḣ/δc = K e^(-τ s) / (T s + 1)``, i.e.
  ``K A (1 - e^(-(t - t0 - τ)/T))`` for ``t > t0 + τ`` and 0 before, with ``τ = τ_ḣeq`` and
  ``T = T_ḣeq``.
* Attitude quickness: ``Q = peak |rate| / peak |attitude change|`` [1/s] of one rapid attitude
  change, with ``Δ_min``, the smallest attitude change from trim after the peak change.
* Inter-axis coupling (hover): peak off-axis attitude change within a window over the on-axis
  attitude change at the end of the window; yaw due to collective: peak yaw-rate change within the
  first 3 s over the vertical-rate change at 3 s.
* Control power: the peak rate magnitude achieved within a window after a full-stick step.

Changes are taken from the value at the start time (trim); values at a start or end time between
samples are linearly interpolated.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

import numpy as np

from hqcert.errors import InputError
from hqcert.metrics import _batch_reasons as R
from hqcert.metrics._heave_fit import fit_first_order_steps
from hqcert.validation import finite_float, finite_vector, positive_float

HEAVE_FIT_WINDOW_S = 5.0
COUPLING_WINDOW_S = 4.0
YAW_DUE_TO_COLLECTIVE_WINDOW_S = 3.0
FT_PER_MIN_PER_M_S = 60.0 / 0.3048

_GRID_RTOL = 1e-6
_NEGLIGIBLE_RTOL = 1e-12
_NOISE_FACTOR = 3.0
_MIN_FIT_POINTS = 4


class _Result:
    """``to_dict`` for the frozen result dataclasses below."""

    def to_dict(self) -> dict[str, Any]:
        """Every field as a JSON-able dict; undefined values are None."""
        return {
            key: list(value) if isinstance(value, tuple) else value
            for key, value in dataclasses.asdict(self).items()
        }


@dataclass(frozen=True)
class HeaveFit(_Result):
    """First-order-plus-delay fit of the vertical-rate response to a collective step.

    Attributes
    ----------
    k_m_s_per_unit : float or None
        Steady-state gain K [m/s per collective unit].
    t_hdot_eq_s : float or None
        Equivalent time constant T_ḣeq [s].
    tau_hdot_eq_s : float or None
        Equivalent time delay τ_ḣeq [s].
    r_squared : float or None
        Coefficient of determination of the fit over the fit window [-].
    step_time_s : float or None
        Collective step time t0 [s]; None when there is no step.
    step_amplitude : float or None
        Collective step amplitude A [collective unit], from the trim before the step.
    trim_h_dot_m_s : float or None
        Vertical rate before the step (mean), removed from the response [m/s].
    fit_window_s : float
        Length of the fit window after the step [s].
    fit_indices : tuple of int
        ``(first, stop)``: the samples ``first:stop`` fitted.
    n_points : int
        Number of samples fitted.
    reason : str or None
        Why the fit is undefined; None when defined.
    """

    k_m_s_per_unit: float | None
    t_hdot_eq_s: float | None
    tau_hdot_eq_s: float | None
    r_squared: float | None
    step_time_s: float | None
    step_amplitude: float | None
    trim_h_dot_m_s: float | None
    fit_window_s: float
    fit_indices: tuple[int, int]
    n_points: int
    reason: str | None


@dataclass(frozen=True)
class Quickness(_Result):
    """Attitude quickness of one rapid attitude change.

    Attributes
    ----------
    q_per_s : float or None
        Quickness Q = peak rate / peak attitude change [1/s].
    peak_rate_deg_s : float or None
        Peak rate magnitude from the start to the end of the record [deg/s].
    peak_change_deg : float or None
        Peak attitude change magnitude from the attitude at the start [deg].
    min_change_deg : float or None
        Δ_min: smallest attitude change from the start after the peak change, in the direction
        of the peak [deg]; negative when the attitude passes back through trim.
    peak_rate_time_s, peak_change_time_s, min_change_time_s : float or None
        Times of the peak rate, the peak change and Δ_min [s].
    start_time_s, end_time_s : float
        The manoeuvre analysed: from the start time to the end of the record [s].
    reason : str or None
        Why Q is undefined; None when defined.
    """

    q_per_s: float | None
    peak_rate_deg_s: float | None
    peak_change_deg: float | None
    min_change_deg: float | None
    peak_rate_time_s: float | None
    peak_change_time_s: float | None
    min_change_time_s: float | None
    start_time_s: float
    end_time_s: float
    reason: str | None


@dataclass(frozen=True)
class Coupling(_Result):
    """Pitch-roll coupling: off-axis attitude response over the on-axis one.

    Attributes
    ----------
    off_axis_attitude_ratio : float or None
        Peak |off-axis change| within the window / |on-axis change at the window end| [-].
    off_axis_peak_change_deg : float
        Off-axis attitude change (signed) where its magnitude peaks within the window [deg].
    off_axis_peak_time_s : float
        Time of that peak [s].
    on_axis_change_deg : float
        On-axis attitude change (signed) at the end of the window [deg].
    start_time_s, window_s : float
        Window ``[start_time_s, start_time_s + window_s]`` [s].
    reason : str or None
        Why the ratio is undefined; None when defined.
    """

    off_axis_attitude_ratio: float | None
    off_axis_peak_change_deg: float
    off_axis_peak_time_s: float
    on_axis_change_deg: float
    start_time_s: float
    window_s: float
    reason: str | None


@dataclass(frozen=True)
class YawDueToCollective(_Result):
    """Yaw-rate response to a collective input over the vertical-rate response.

    ADS-33E states the ratio in deg/s per ft/min; here it is in deg/s per m/s (divide by
    ``FT_PER_MIN_PER_M_S`` for deg/s per ft/min).

    Attributes
    ----------
    ratio_deg_s_per_m_s : float or None
        Peak |yaw-rate change| within the window / |vertical-rate change at the window end|
        [deg/s per m/s].
    yaw_rate_peak_change_deg_s : float
        Yaw-rate change (signed) where its magnitude peaks within the window [deg/s].
    yaw_rate_peak_time_s : float
        Time of that peak [s].
    yaw_rate_change_at_end_deg_s : float
        Yaw rate at the window end minus the trim (start) yaw rate [deg/s].
    h_dot_change_at_end_m_s : float
        Vertical rate at the window end minus the trim vertical rate [m/s].
    start_time_s, window_s : float
        Window ``[start_time_s, start_time_s + window_s]`` [s].
    reason : str or None
        Why the ratio is undefined; None when defined.
    """

    ratio_deg_s_per_m_s: float | None
    yaw_rate_peak_change_deg_s: float
    yaw_rate_peak_time_s: float
    yaw_rate_change_at_end_deg_s: float
    h_dot_change_at_end_m_s: float
    start_time_s: float
    window_s: float
    reason: str | None


@dataclass(frozen=True)
class RateAchieved(_Result):
    """Peak angular rate achieved within a window after a full-stick step.

    Attributes
    ----------
    achievable_rate_deg_s : float or None
        Peak rate magnitude within the window [deg/s].
    peak_rate_signed_deg_s : float or None
        The rate (signed) at that peak [deg/s].
    peak_time_s : float or None
        Time of the peak [s].
    start_time_s, window_s : float
        Window ``[start_time_s, start_time_s + window_s]`` [s].
    reason : str or None
        Why the rate is undefined; None when defined.
    """

    achievable_rate_deg_s: float | None
    peak_rate_signed_deg_s: float | None
    peak_time_s: float | None
    start_time_s: float
    window_s: float
    reason: str | None


def heave_fit(
    t_s,
    h_dot_m_s,
    collective,
    *,
    fit_window_s: float = HEAVE_FIT_WINDOW_S,
    step_time_s: float | None = None,
    step_amplitude: float | None = None,
) -> HeaveFit:
    """Fit ``ḣ/δc = K e^(-τ s) / (T s + 1)`` to the vertical rate after a collective step.

    The trim (mean of the samples before the step) is removed from the vertical rate, the step
    amplitude is the median collective over the fit window minus its mean before the step, and
    the samples in ``[t0, t0 + fit_window_s]`` are fitted with bounded least squares (τ in
    ``[0, fit_window_s]``, T > 0). The detected step time is the first sample where the collective
    has moved half of its largest change from the first sample.

    Parameters
    ----------
    t_s : array_like
        Time [s], uniform and strictly increasing.
    h_dot_m_s : array_like
        Vertical rate ḣ [m/s] (attitudes held).
    collective : array_like
        Collective control δc [any unit; K is per that unit].
    fit_window_s : float
        Fit window after the step [s].
    step_time_s : float, optional
        Step time t0 [s], inside the record after the first sample; detected when omitted.
    step_amplitude : float, optional
        Step amplitude A [collective unit], nonzero; measured when omitted.

    Returns
    -------
    HeaveFit
        Undefined (with ``reason``) when there is no step, the fit window extends beyond the
        data, the vertical rate does not move from trim (its mean over the last tenth of the
        window, of either sign, is within 3 pre-step standard deviations of trim), or the fit
        fails.

    Raises
    ------
    InputError
        Bad arrays, window, step time or amplitude.
    """
    t, (h_dot, control) = _histories(t_s, h_dot_m_s=h_dot_m_s, collective=collective)
    window = positive_float(fit_window_s, "fit_window_s")

    def undefined(reason: str, t0=None, amplitude=None, trim=None) -> HeaveFit:
        return HeaveFit(None, None, None, None, t0, amplitude, trim, window, (0, 0), 0, reason)

    if step_time_s is None:
        change = control - control[0]
        largest = float(np.max(np.abs(change)))
        if _negligible(largest, control):
            return undefined("no collective step: the collective does not move")
        first = int(np.argmax(np.abs(change) >= 0.5 * largest))
        t0 = float(t[first])
    else:
        t0 = finite_float(step_time_s, "step_time_s")
        if not t[0] + _grid_tol(t) < t0 <= t[-1]:
            raise InputError(
                f"step time must be after the first sample {t[0]:g} s and within the record "
                f"(end {t[-1]:g} s), got {t0:g} s",
                field="step_time_s",
            )
        first = int(np.searchsorted(t, t0 - _grid_tol(t)))
    before = slice(0, first)
    trim = float(np.mean(h_dot[before]))
    end_s = t0 + window
    if end_s > t[-1] + _grid_tol(t):
        return undefined(
            f"fit window [{t0:g}, {end_s:g}] s extends beyond the data (end {t[-1]:g} s)",
            t0,
            trim=trim,
        )
    stop = int(np.searchsorted(t, end_s + _grid_tol(t), side="right"))
    if step_amplitude is None:
        amplitude = float(np.median(control[first:stop]) - np.mean(control[before]))
        if _negligible(abs(amplitude), control):
            return undefined("no collective step: the collective returns to trim", t0)
    else:
        amplitude = finite_float(step_amplitude, "step_amplitude")
        if amplitude == 0.0:
            raise InputError("step amplitude must be nonzero", field="step_amplitude")
    if stop - first < _MIN_FIT_POINTS:
        return undefined(
            f"{R.REASONS[R.HEAVE_FEW_POINTS]} ({stop - first} samples)", t0, amplitude, trim
        )

    time = t[first:stop] - t0
    response = h_dot[first:stop] - trim
    tail = response[-max(1, response.size // 10) :]
    level = float(np.mean(tail))
    noise = _NOISE_FACTOR * float(np.std(h_dot[before]))
    if abs(level) <= noise or _negligible(abs(level), h_dot):
        return undefined(
            f"{R.REASONS[R.HEAVE_NO_MOVE]} (trim {trim:.6g} m/s, change {level:.3g} m/s at the "
            f"window end, noise threshold {noise:.3g} m/s)",
            t0,
            amplitude,
            trim,
        )

    p, fun, converged = fit_first_order_steps(
        time, response[None, :], np.array([level]), amplitude, window
    )
    if not converged[0]:
        return undefined(R.REASONS[R.HEAVE_FIT_FAILED], t0, amplitude, trim)
    gain, lag, delay = (float(value) for value in p[0])
    total = float(np.sum((response - np.mean(response)) ** 2))
    r_squared = 1.0 - float(np.sum(fun[0] ** 2)) / total
    return HeaveFit(
        k_m_s_per_unit=gain,
        t_hdot_eq_s=lag,
        tau_hdot_eq_s=delay,
        r_squared=r_squared,
        step_time_s=t0,
        step_amplitude=amplitude,
        trim_h_dot_m_s=trim,
        fit_window_s=window,
        fit_indices=(first, stop),
        n_points=stop - first,
        reason=None,
    )


def attitude_quickness(t_s, attitude_rad, rate_rad_s, *, start_s: float | None = None) -> Quickness:
    """Attitude quickness of one rapid attitude change (pulse or step-and-return).

    The manoeuvre runs from ``start_s`` to the end of the record: the peak attitude change is the
    largest ``|attitude - attitude(start)|``, the peak rate the largest ``|rate|``, and Δ_min the
    smallest change in the direction of the peak from the peak to the end of the record (for a
    pulse into an attitude hold, the held change; for a partial return, the change remaining).

    Parameters
    ----------
    t_s : array_like
        Time [s], uniform and strictly increasing.
    attitude_rad : array_like
        Attitude θ, φ or ψ [rad].
    rate_rad_s : array_like
        The matching angular rate [rad/s].
    start_s : float, optional
        Start of the manoeuvre (trim) [s]; the first sample when omitted.

    Returns
    -------
    Quickness
        Undefined (with ``reason``) when the attitude does not change.

    Raises
    ------
    InputError
        Bad arrays or a start time outside the record.
    """
    t, signals = _histories(t_s, attitude_rad=attitude_rad, rate_rad_s=rate_rad_s)
    start = float(t[0]) if start_s is None else _start(t, start_s)
    time, (attitude, rate) = _segment(t, signals, start, float(t[-1]))
    change = attitude - attitude[0]
    i_peak = int(np.argmax(np.abs(change)))
    peak_change = float(abs(change[i_peak]))
    if _negligible(peak_change, signals[0]):
        return Quickness(
            q_per_s=None,
            peak_rate_deg_s=None,
            peak_change_deg=None,
            min_change_deg=None,
            peak_rate_time_s=None,
            peak_change_time_s=None,
            min_change_time_s=None,
            start_time_s=start,
            end_time_s=float(t[-1]),
            reason="the attitude does not change",
        )
    i_rate = int(np.argmax(np.abs(rate)))
    remaining = np.sign(change[i_peak]) * change[i_peak:]
    i_min = i_peak + int(np.argmin(remaining))
    peak_rate = float(abs(rate[i_rate]))
    return Quickness(
        q_per_s=peak_rate / peak_change,
        peak_rate_deg_s=math.degrees(peak_rate),
        peak_change_deg=math.degrees(peak_change),
        min_change_deg=math.degrees(float(remaining[i_min - i_peak])),
        peak_rate_time_s=float(time[i_rate]),
        peak_change_time_s=float(time[i_peak]),
        min_change_time_s=float(time[i_min]),
        start_time_s=start,
        end_time_s=float(t[-1]),
        reason=None,
    )


def quickness_series(manoeuvres: Iterable) -> list[Quickness]:
    """Attitude quickness of several manoeuvres, e.g. of increasing size for a quickness chart.

    Parameters
    ----------
    manoeuvres : iterable of (t_s, attitude_rad, rate_rad_s)
        One record per manoeuvre, each starting at trim (see :func:`attitude_quickness`).

    Returns
    -------
    list of Quickness
        In the order given.

    Raises
    ------
    InputError
        An item that is not a triple of arrays, or bad arrays (the field names the item).
    """
    results = []
    for i, item in enumerate(manoeuvres):
        try:
            t, attitude, rate = item
            results.append(attitude_quickness(t, attitude, rate))
        except (TypeError, ValueError):
            raise InputError(
                "each manoeuvre must be a triple (t_s, attitude_rad, rate_rad_s)",
                field=f"manoeuvres[{i}]",
            ) from None
        except InputError as error:
            field = f"manoeuvres[{i}]" + (f".{error.field}" if error.field else "")
            raise InputError(error.message, field=field) from None
    return results


def pitch_roll_coupling(
    t_s, on_axis_rad, off_axis_rad, *, start_s: float, window_s: float = COUPLING_WINDOW_S
) -> Coupling:
    """Inter-axis coupling ratio of a pitch or roll input, hover (ADS-33E-PRF interaxis coupling).

    Parameters
    ----------
    t_s : array_like
        Time [s], uniform and strictly increasing.
    on_axis_rad : array_like
        Attitude of the axis the input is on [rad].
    off_axis_rad : array_like
        Attitude of the other axis [rad].
    start_s : float
        Input time (trim) [s].
    window_s : float
        Window after the input [s]; the record must cover it.

    Returns
    -------
    Coupling
        Ratio undefined (with ``reason``) when the on-axis attitude has not changed at the window
        end.

    Raises
    ------
    InputError
        Bad arrays, or a window outside the record.
    """
    t, signals = _histories(t_s, on_axis_rad=on_axis_rad, off_axis_rad=off_axis_rad)
    start, end = _window(t, start_s, window_s)
    time, (on_axis, off_axis) = _segment(t, signals, start, end)
    on_change = float(on_axis[-1] - on_axis[0])
    off_change = off_axis - off_axis[0]
    i_peak = int(np.argmax(np.abs(off_change)))
    off_peak = float(off_change[i_peak])
    undefined = _negligible(abs(on_change), signals[0])
    return Coupling(
        off_axis_attitude_ratio=None if undefined else abs(off_peak) / abs(on_change),
        off_axis_peak_change_deg=math.degrees(off_peak),
        off_axis_peak_time_s=float(time[i_peak]),
        on_axis_change_deg=math.degrees(on_change),
        start_time_s=start,
        window_s=end - start,
        reason="the on-axis attitude has not changed at the window end" if undefined else None,
    )


def yaw_due_to_collective(
    t_s,
    yaw_rate_rad_s,
    h_dot_m_s,
    *,
    start_s: float,
    window_s: float = YAW_DUE_TO_COLLECTIVE_WINDOW_S,
) -> YawDueToCollective:
    """Yaw-rate response to a collective input, hover.

    Parameters
    ----------
    t_s : array_like
        Time [s], uniform and strictly increasing.
    yaw_rate_rad_s : array_like
        Yaw rate r [rad/s].
    h_dot_m_s : array_like
        Vertical rate ḣ [m/s].
    start_s : float
        Collective input time (trim) [s].
    window_s : float
        Window after the input [s] (3 s in ADS-33E); the record must cover it.

    Returns
    -------
    YawDueToCollective
        Ratio undefined (with ``reason``) when the vertical rate has not changed at the window
        end.

    Raises
    ------
    InputError
        Bad arrays, or a window outside the record.
    """
    t, signals = _histories(t_s, yaw_rate_rad_s=yaw_rate_rad_s, h_dot_m_s=h_dot_m_s)
    start, end = _window(t, start_s, window_s)
    time, (yaw_rate, h_dot) = _segment(t, signals, start, end)
    yaw_change = yaw_rate - yaw_rate[0]
    h_dot_change = float(h_dot[-1] - h_dot[0])
    i_peak = int(np.argmax(np.abs(yaw_change)))
    yaw_peak_deg_s = math.degrees(float(yaw_change[i_peak]))
    undefined = _negligible(abs(h_dot_change), signals[1])
    return YawDueToCollective(
        ratio_deg_s_per_m_s=None if undefined else abs(yaw_peak_deg_s) / abs(h_dot_change),
        yaw_rate_peak_change_deg_s=yaw_peak_deg_s,
        yaw_rate_peak_time_s=float(time[i_peak]),
        yaw_rate_change_at_end_deg_s=math.degrees(float(yaw_change[-1])),
        h_dot_change_at_end_m_s=h_dot_change,
        start_time_s=start,
        window_s=end - start,
        reason="the vertical rate has not changed at the window end" if undefined else None,
    )


def achieved_rate(t_s, rate_rad_s, *, start_s: float, window_s: float) -> RateAchieved:
    """Peak angular-rate magnitude achieved within a window after a full-stick step.

    For the large-amplitude (control power) criterion: the rate itself, not its change from trim,
    so start from a trim with zero rate.

    Parameters
    ----------
    t_s : array_like
        Time [s], uniform and strictly increasing.
    rate_rad_s : array_like
        Angular rate p, q or r [rad/s].
    start_s : float
        Step time [s].
    window_s : float
        Window after the step [s]; the record must cover it.

    Returns
    -------
    RateAchieved
        Undefined (with ``reason``) when the rate stays zero.

    Raises
    ------
    InputError
        Bad arrays, or a window outside the record.
    """
    t, signals = _histories(t_s, rate_rad_s=rate_rad_s)
    start, end = _window(t, start_s, window_s)
    time, (rate,) = _segment(t, signals, start, end)
    i_peak = int(np.argmax(np.abs(rate)))
    peak = float(rate[i_peak])
    if _negligible(abs(peak), signals[0]):
        return RateAchieved(None, None, None, start, end - start, "the rate stays zero")
    return RateAchieved(
        achievable_rate_deg_s=math.degrees(abs(peak)),
        peak_rate_signed_deg_s=math.degrees(peak),
        peak_time_s=float(time[i_peak]),
        start_time_s=start,
        window_s=end - start,
        reason=None,
    )


def _first_order_step(
    time_s: np.ndarray, amplitude: float, gain: float, lag_s: float, delay_s: float
) -> tuple[np.ndarray, np.ndarray]:
    """Step response ``K A (1 - e^(-(t - τ)/T))`` for ``t > τ`` and its Jacobian in (K, T, τ)."""
    shifted = np.maximum(time_s - delay_s, 0.0)
    decay = np.exp(-shifted / lag_s)
    active = time_s > delay_s
    value = gain * amplitude * (1.0 - decay)
    jacobian = np.column_stack(
        (
            amplitude * (1.0 - decay),
            -gain * amplitude * decay * shifted / lag_s**2,
            -gain * amplitude * decay / lag_s * active,
        )
    )
    return value, jacobian


def _histories(t_s, **signals) -> tuple[np.ndarray, list[np.ndarray]]:
    """Time and signals as finite 1-D float arrays of one length on a uniform increasing grid."""
    t = finite_vector(t_s, "t_s")
    if t.size < 2:
        raise InputError(f"need at least 2 samples, got {t.size}", field="t_s")
    step = np.diff(t)
    if not np.all(step > 0.0):
        raise InputError("time must be strictly increasing", field="t_s")
    mean_step = (t[-1] - t[0]) / (t.size - 1)
    if np.max(np.abs(step - mean_step)) > _GRID_RTOL * mean_step:
        raise InputError(
            f"time grid must be uniform: steps range from {step.min():.6g} to {step.max():.6g} s",
            field="t_s",
        )
    arrays = []
    for name, values in signals.items():
        array = finite_vector(values, name)
        if array.size != t.size:
            raise InputError(f"has {array.size} samples, t_s has {t.size}", field=name)
        arrays.append(array)
    return t, arrays


def _grid_tol(t: np.ndarray) -> float:
    """Tolerance [s] for comparing times with grid points."""
    return _GRID_RTOL * (t[-1] - t[0]) / (t.size - 1)


def _start(t: np.ndarray, start_s) -> float:
    """``start_s`` checked to lie in the record before its last sample."""
    start = finite_float(start_s, "start_s")
    if not t[0] - _grid_tol(t) <= start < t[-1]:
        raise InputError(
            f"start must be within the record [{t[0]:g}, {t[-1]:g}) s, got {start:g} s",
            field="start_s",
        )
    return max(start, float(t[0]))


def _window(t: np.ndarray, start_s, window_s) -> tuple[float, float]:
    """``(start, end)`` [s] of a window that the record covers, else InputError."""
    start = _start(t, start_s)
    end = start + positive_float(window_s, "window_s")
    if end > t[-1] + _grid_tol(t):
        raise InputError(
            f"window [{start:g}, {end:g}] s extends beyond the data (end {t[-1]:g} s)",
            field="window_s",
        )
    return start, min(end, float(t[-1]))


def _segment(
    t: np.ndarray, signals: list[np.ndarray], start_s: float, end_s: float
) -> tuple[np.ndarray, list[np.ndarray]]:
    """Samples strictly inside ``(start_s, end_s)`` plus interpolated values at both ends."""
    inside = (t > start_s) & (t < end_s)
    time = np.concatenate(([start_s], t[inside], [end_s]))
    return time, [np.interp(time, t, values) for values in signals]


def _negligible(magnitude: float, signal: np.ndarray) -> bool:
    """True when ``magnitude`` is at round-off level for ``signal``."""
    return magnitude <= _NEGLIGIBLE_RTOL * max(1.0, float(np.max(np.abs(signal))))
