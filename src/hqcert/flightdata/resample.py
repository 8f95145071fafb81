"""Signals of a log on one uniform time grid, inside a time window, with the trim removed.

Method
------
1. Every signal is read on its own sample times (:func:`hqcert.flightdata.readers.read_signals`)
   and converted to SI.
2. Grid: the step is ``sample_interval_s`` when given, else the largest median sample step of the
   signals (the slowest signal's rate: no signal is interpolated finer than it was logged). The
   grid starts at the latest first sample of the signals (or the window start, if later) and
   holds every step up to the earliest last sample (or the window end, if earlier).
3. Inside the grid span no signal may have a gap longer than ``GAP_FACTOR`` (3) times its median
   step (the rule of the reference-data import).
4. Anti-aliasing: a signal logged faster than the grid (median step below 0.999 grid steps) is
   first low-pass filtered on its own samples, taken as uniform at its median step, by a
   zero-phase (forward-backward, ``scipy.signal.sosfiltfilt``) 4th-order Butterworth filter with
   its cut-off at ``ANTI_ALIAS_FRACTION`` (0.8) of the grid's Nyquist frequency. Zero phase: the
   filter adds no delay. Its gain is within 0.01 dB of 1 below a fifth of that Nyquist frequency
   (the default top of the ``identify`` analysis band).
5. Every signal is interpolated linearly (``numpy.interp``) onto the grid.
6. Trim: ``trim="mean"`` removes the mean over the grid, a number ``T`` removes the mean over the
   first ``T`` s of the grid (the trim before the input starts), ``"none"`` keeps the values.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy import signal as sps

from hqcert.errors import InputError
from hqcert.fidelity.reference_data import GAP_FACTOR
from hqcert.flightdata.readers import RawSignal, log_format, read_signals
from hqcert.flightdata.signals import SignalSpec, parse_signal

ANTI_ALIAS_ORDER = 4
ANTI_ALIAS_FRACTION = 0.8
METHOD = (
    "linear interpolation onto a uniform grid at the slowest signal's median step (or the given "
    "step); signals logged faster first low-pass filtered (zero-phase 4th-order Butterworth at "
    "0.8 of the grid Nyquist frequency)"
)
_FASTER = 0.999
_MIN_SAMPLES = 16


@dataclass(frozen=True)
class SignalRecord:
    """How one signal of a :class:`FlightRecord` was obtained.

    Attributes
    ----------
    name : str
        Name in the log.
    unit : str
        Unit in the log.
    si_unit : str
        Unit of the values on the grid.
    log_rate_hz : float
        Logged rate, from the median sample step [Hz].
    anti_alias_filtered : bool
        Whether the signal was low-pass filtered before interpolation.
    trim : float
        Value removed as trim [si_unit].
    """

    name: str
    unit: str
    si_unit: str
    log_rate_hz: float
    anti_alias_filtered: bool
    trim: float

    def to_dict(self) -> dict:
        return dict(self.__dict__)


@dataclass(frozen=True, eq=False)
class FlightRecord:
    """Signals of one log on one uniform time grid, trim removed, in SI.

    Attributes
    ----------
    file : str
        The log.
    format : {"csv", "ulog", "dataflash"}
        Its format.
    time_s : numpy.ndarray
        Uniform grid on the log's clock [s].
    signals : dict of str to numpy.ndarray
        Values on the grid, by name in the log.
    info : dict of str to SignalRecord
        Units, logged rate, filtering and trim of every signal.
    sample_interval_s : float
        Grid step [s].
    window_s : tuple of float or None
        Requested time window [s].
    trim : str or float
        Trim removal: "mean", "none" or the length [s] of the initial span averaged.
    """

    file: str
    format: str
    time_s: np.ndarray
    signals: dict[str, np.ndarray]
    info: dict[str, SignalRecord]
    sample_interval_s: float
    window_s: tuple[float, float] | None
    trim: str | float

    def to_dict(self) -> dict:
        """JSON-able description (without the samples)."""
        return {
            "file": self.file,
            "format": self.format,
            "start_s": float(self.time_s[0]),
            "end_s": float(self.time_s[-1]),
            "n_samples": int(self.time_s.size),
            "sample_interval_s": self.sample_interval_s,
            "window_s": None if self.window_s is None else list(self.window_s),
            "trim": self.trim,
            "resampling": METHOD,
            "signals": {name: info.to_dict() for name, info in self.info.items()},
        }


def load_record(
    path,
    signals,
    *,
    window_s=None,
    sample_interval_s: float | None = None,
    trim: str | float = "mean",
) -> FlightRecord:
    """Read signals of a log onto one uniform grid (see module docstring).

    Parameters
    ----------
    path : path-like
        ``.csv``, ``.ulg`` or ``.bin`` log.
    signals : sequence of str or SignalSpec
        Signals, ``name`` or ``name:unit`` (:func:`hqcert.flightdata.signals.parse_signal`).
    window_s : tuple of float, optional
        ``(start, end)`` on the log's clock [s]; default the span all signals cover.
    sample_interval_s : float, optional
        Grid step [s]; default the largest median step of the signals.
    trim : "mean", "none" or float
        Trim removal (see module docstring).

    Returns
    -------
    FlightRecord

    Raises
    ------
    InputError
        Reader errors (naming the log, topic and field); an empty or repeated signal list; a
        window outside the log or with ``end <= start``; a gap inside the grid span; fewer than
        16 grid samples; an invalid ``trim`` or ``sample_interval_s``.
    """
    file = Path(path)
    specs = [s if isinstance(s, SignalSpec) else parse_signal(s) for s in signals]
    names = [s.name for s in specs]
    if not specs:
        raise InputError("no signals requested", file=file)
    if len(set(names)) != len(names):
        raise InputError(f"signals repeated in {names}", file=file)
    window = _window(window_s, file)
    trim = _trim(trim)
    raw = read_signals(file, specs)

    steps = {name: float(np.median(np.diff(r.time_s))) for name, r in raw.items()}
    if sample_interval_s is None:
        dt = max(steps.values())
    else:
        dt = float(sample_interval_s)
        if not (math.isfinite(dt) and dt > 0.0):
            raise InputError(f"must be > 0 s, got {sample_interval_s!r}", field="sample_interval_s")
    start = max(float(r.time_s[0]) for r in raw.values())
    end = min(float(r.time_s[-1]) for r in raw.values())
    if window is not None:
        if window[0] >= end or window[1] <= start:
            raise InputError(
                f"window [{window[0]:g}, {window[1]:g}] s is outside the span all signals cover "
                f"[{start:.6g}, {end:.6g}] s",
                file=file,
                field="window_s",
            )
        start, end = max(start, window[0]), min(end, window[1])
    n = math.floor((end - start) / dt * (1.0 + 1e-12)) + 1
    if n < _MIN_SAMPLES:
        raise InputError(
            f"{n} grid samples of {dt:.6g} s in [{start:.6g}, {end:.6g}] s, need at least "
            f"{_MIN_SAMPLES}",
            file=file,
            field="window_s",
        )
    time_s = start + dt * np.arange(n)
    values, info = {}, {}
    for name, r in raw.items():
        _check_gaps(file, r, steps[name], time_s)
        filtered = steps[name] < _FASTER * dt
        source = _anti_alias(r.values, steps[name], dt) if filtered else r.values
        on_grid = np.interp(time_s, r.time_s, source)
        offset = _trim_value(on_grid, time_s, trim, file)
        values[name] = _frozen(on_grid - offset)
        info[name] = SignalRecord(name, r.unit, r.si_unit, 1.0 / steps[name], filtered, offset)
    return FlightRecord(
        file=str(file),
        format=log_format(file),
        time_s=_frozen(time_s),
        signals=values,
        info=info,
        sample_interval_s=dt,
        window_s=window,
        trim=trim,
    )


def _anti_alias(values: np.ndarray, step_s: float, grid_step_s: float) -> np.ndarray:
    """Zero-phase Butterworth low-pass at ANTI_ALIAS_FRACTION of the grid Nyquist frequency."""
    cutoff_hz = ANTI_ALIAS_FRACTION * 0.5 / grid_step_s
    sos = sps.butter(ANTI_ALIAS_ORDER, cutoff_hz, fs=1.0 / step_s, output="sos")
    return sps.sosfiltfilt(sos, values)


def _check_gaps(file: Path, raw: RawSignal, median_s: float, time_s: np.ndarray) -> None:
    """InputError for a gap longer than GAP_FACTOR median steps inside the grid span."""
    t = raw.time_s
    steps = np.diff(t)
    inside = (t[1:] > time_s[0]) & (t[:-1] < time_s[-1])
    gaps = np.flatnonzero(inside & (steps > GAP_FACTOR * median_s))
    if gaps.size:
        i = int(gaps[0])
        spec = raw.spec
        where = f"{spec.group} field {spec.field}" if spec.field else spec.name
        raise InputError(
            f"{where}: gap of {steps[i]:.6g} s from {t[i]:.6f} s, more than {GAP_FACTOR:g} x the "
            f"median step {median_s:.6g} s",
            file=file,
            field=spec.name,
        )


def _trim_value(values: np.ndarray, time_s: np.ndarray, trim, file: Path) -> float:
    if trim == "none":
        return 0.0
    if trim == "mean":
        return float(np.mean(values))
    first = time_s <= time_s[0] + trim
    if np.count_nonzero(first) < 2:
        raise InputError(
            f"trim span {trim:g} s holds fewer than 2 grid samples", file=file, field="trim"
        )
    return float(np.mean(values[first]))


def _trim(trim) -> str | float:
    if trim in ("mean", "none"):
        return trim
    if isinstance(trim, bool) or not isinstance(trim, int | float) or not trim > 0:
        raise InputError(f"trim must be 'mean', 'none' or a span > 0 s, got {trim!r}", field="trim")
    return float(trim)


def _window(window_s, file: Path) -> tuple[float, float] | None:
    if window_s is None:
        return None
    try:
        start, end = (float(v) for v in window_s)
    except (TypeError, ValueError):
        raise InputError(
            f"window must be two numbers START END [s], got {window_s!r}", file=file
        ) from None
    if not (math.isfinite(start) and math.isfinite(end) and end > start):
        raise InputError(f"window needs finite START < END, got [{start}, {end}]", file=file)
    return (start, end)


def _frozen(array: np.ndarray) -> np.ndarray:
    array.flags.writeable = False
    return array
