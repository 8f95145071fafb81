"""Reference and model time histories on one time grid, in SI units.

:func:`align` puts the reference and the model on one time grid and records every step in an
:class:`AlignmentRecord`: the model columns converted to SI from their units, a time offset added
to the reference time (none, given, or estimated by cross-correlation of one signal), the grid
(the samples of the reference or of the model inside the common time span, the other
interpolated linearly onto it) and the trim removed from each signal (the mean of the grid samples
before the first input).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass

import numpy as np
import pandas as pd
from scipy import signal

from hqcert.dynamics.closed_loop import PILOT_INPUTS
from hqcert.errors import InputError
from hqcert.fidelity.reference_data import TIME, UNITS, ReferenceData, read_only
from hqcert.validation import finite_float

RESAMPLE = ("reference", "model")
_GRID_RTOL = 1e-9


@dataclass(frozen=True)
class AlignmentRecord:
    """Every step :func:`align` took, in order.

    Attributes
    ----------
    file : str
        The reference data file.
    signals : tuple of str
        The aligned signals.
    model_units : dict of str to str
        Unit of each model column, converted to SI.
    file_time_offset_s : float
        Offset already added to the reference time on loading [s].
    offset_s : float
        Offset added to the reference time here [s].
    offset_method : str
        ``"none"``, ``"given"`` or ``"cross-correlation"``.
    offset_signal : str or None
        The signal cross-correlated.
    offset_correlation : float or None
        Normalised cross-correlation at the chosen lag [-] (1 = identical shapes).
    resample : str
        Whose samples form the grid: ``"reference"`` or ``"model"``.
    interpolation : str
        How the other series was put on the grid.
    grid_start_s, grid_end_s : float
        First and last grid time [s].
    grid_step_s : float
        Median grid step [s].
    n_samples : int
        Number of grid samples.
    remove_trim : bool
        Whether the trim was removed.
    start_s : float or None
        Time of the first input [s]; None without trim removal.
    start_method : str or None
        How ``start_s`` was found.
    n_trim_samples : int
        Grid samples before ``start_s`` averaged for the trim.
    trim_reference, trim_model : dict of str to float
        Trim removed from each signal [SI unit].
    """

    file: str
    signals: tuple[str, ...]
    model_units: dict[str, str]
    file_time_offset_s: float
    offset_s: float
    offset_method: str
    offset_signal: str | None
    offset_correlation: float | None
    resample: str
    interpolation: str
    grid_start_s: float
    grid_end_s: float
    grid_step_s: float
    n_samples: int
    remove_trim: bool
    start_s: float | None
    start_method: str | None
    n_trim_samples: int
    trim_reference: dict[str, float]
    trim_model: dict[str, float]

    def to_dict(self) -> dict:
        """JSON-able dict."""
        data = asdict(self)
        data["signals"] = list(self.signals)
        return data


@dataclass(frozen=True, eq=False)
class Alignment:
    """Reference and model on one time grid, in SI units.

    Attributes
    ----------
    time_s : numpy.ndarray
        Grid [s] (model time base).
    reference, model : dict of str to numpy.ndarray
        Values on the grid [SI unit], trim removed when requested.
    units : dict of str to str
        SI unit of each signal.
    record : AlignmentRecord
        How the grid and values were obtained.
    """

    time_s: np.ndarray
    reference: dict[str, np.ndarray]
    model: dict[str, np.ndarray]
    units: dict[str, str]
    record: AlignmentRecord

    def to_dict(self) -> dict:
        """JSON-able dict with the aligned data."""
        return {
            "time_s": self.time_s.tolist(),
            "reference": {name: values.tolist() for name, values in self.reference.items()},
            "model": {name: values.tolist() for name, values in self.model.items()},
            "units": dict(self.units),
            "record": self.record.to_dict(),
        }


def align(
    reference: ReferenceData,
    model_frame: pd.DataFrame,
    *,
    signals: Sequence[str],
    start_s: float | None = None,
    remove_trim: bool = True,
    resample: str = "reference",
    offset_s: float | None = None,
    offset_signal: str | None = None,
) -> Alignment:
    """Put reference and model time histories on one grid, in SI units.

    Parameters
    ----------
    reference : ReferenceData
        Loaded with a model unit for every signal in ``signals`` (``units`` of
        :func:`load_reference`).
    model_frame : pandas.DataFrame
        Model time histories with a ``time_s`` column [s], e.g.
        :meth:`hqcert.dynamics.simulate.Simulation.dataframe`.
    signals : sequence of str
        Model signal names to align.
    start_s : float, optional
        Time of the first input on the model time base [s]; default the first model sample where
        a pilot input column (``d_lon``, ...) is nonzero. Only used to remove the trim.
    remove_trim : bool
        Subtract from every signal the mean of its grid samples before ``start_s``.
    resample : {"reference", "model"}
        Whose samples form the grid; the other is interpolated linearly onto it.
    offset_s : float, optional
        Time offset added to the reference time [s].
    offset_signal : str, optional
        Estimate the offset by cross-correlating this signal (one of ``signals``) instead:
        both series are interpolated onto uniform grids with the median step of the ``resample``
        series, their means removed, and the lag with the largest cross-correlation taken (a
        resolution of one step). Not with ``offset_s``.

    Returns
    -------
    Alignment

    Raises
    ------
    InputError
        A signal missing from the reference or the model, or without a model unit; model
        time not increasing or a non-finite model value; invalid options; no common time span;
        no input found or no grid sample before the first input when the trim is removed.
    """
    names = _signal_names(signals)
    if resample not in RESAMPLE:
        raise InputError(f"resample must be one of {RESAMPLE}, got {resample!r}", field="resample")
    ref_time = reference.time_s
    model_time = _model_column(model_frame, TIME)
    if not np.all(np.diff(model_time) > 0.0) or model_time.size < 2:
        raise InputError("model time_s must have at least 2 increasing values", field=TIME)

    model_units, model_si = {}, {}
    for name in names:
        if name not in reference.signals:
            raise InputError(
                f"signal not in the reference data; found {sorted(reference.signals)}",
                file=reference.file,
                field=name,
            )
        unit = reference.info[name].model_unit
        if unit is None:
            raise InputError(
                f"no model unit for {name!r}: pass units={{{name!r}: ...}} to load_reference",
                file=reference.file,
                field=name,
            )
        model_units[name] = unit
        model_si[name] = UNITS[unit][1] * _model_column(model_frame, name)

    correlation = None
    if offset_signal is not None:
        if offset_s is not None:
            raise InputError("give offset_s or offset_signal, not both", field="offset_signal")
        if offset_signal not in names:
            raise InputError(
                f"must be one of signals {list(names)}, got {offset_signal!r}",
                field="offset_signal",
            )
        step_s = _median_step(ref_time if resample == "reference" else model_time)
        offset, correlation = _cross_correlation_offset(
            ref_time, reference.signals[offset_signal], model_time, model_si[offset_signal], step_s
        )
        method = "cross-correlation"
    elif offset_s is not None:
        offset, method = finite_float(offset_s, "offset_s"), "given"
    else:
        offset, method = 0.0, "none"

    shifted = ref_time + offset
    low, high = max(shifted[0], model_time[0]), min(shifted[-1], model_time[-1])
    source = shifted if resample == "reference" else model_time
    tolerance = _GRID_RTOL * max(abs(low), abs(high), _median_step(source))
    grid = source[(source >= low - tolerance) & (source <= high + tolerance)]
    if grid.size < 2:
        raise InputError(
            f"reference [{shifted[0]:.6g}, {shifted[-1]:.6g}] s and model "
            f"[{model_time[0]:.6g}, {model_time[-1]:.6g}] s share fewer than 2 "
            f"{resample} samples",
            field="offset_s",
        )
    on_grid_ref = {n: np.interp(grid, shifted, reference.signals[n]) for n in names}
    on_grid_model = {n: np.interp(grid, model_time, model_si[n]) for n in names}

    trim_ref, trim_model, n_trim, start_method = {}, {}, 0, None
    if remove_trim:
        start_s, start_method = _first_input(model_frame, model_time, start_s)
        before = grid < start_s
        n_trim = int(np.count_nonzero(before))
        if n_trim == 0:
            raise InputError(
                f"no grid sample before the first input at {start_s:.6g} s (grid "
                f"starts at {grid[0]:.6g} s)",
                field="start_s",
            )
        for n in names:
            trim_ref[n] = float(np.mean(on_grid_ref[n][before]))
            trim_model[n] = float(np.mean(on_grid_model[n][before]))
            on_grid_ref[n] = on_grid_ref[n] - trim_ref[n]
            on_grid_model[n] = on_grid_model[n] - trim_model[n]
    else:
        start_s = None

    record = AlignmentRecord(
        file=reference.file,
        signals=names,
        model_units=model_units,
        file_time_offset_s=reference.time_offset_s,
        offset_s=float(offset),
        offset_method=method,
        offset_signal=offset_signal,
        offset_correlation=correlation,
        resample=resample,
        interpolation="linear",
        grid_start_s=float(grid[0]),
        grid_end_s=float(grid[-1]),
        grid_step_s=_median_step(grid),
        n_samples=int(grid.size),
        remove_trim=bool(remove_trim),
        start_s=None if start_s is None else float(start_s),
        start_method=start_method,
        n_trim_samples=n_trim,
        trim_reference=trim_ref,
        trim_model=trim_model,
    )
    return Alignment(
        time_s=read_only(grid.copy()),
        reference={n: read_only(v) for n, v in on_grid_ref.items()},
        model={n: read_only(v) for n, v in on_grid_model.items()},
        units={n: reference.info[n].unit for n in names},
        record=record,
    )


def _signal_names(signals: Sequence[str]) -> tuple[str, ...]:
    """``signals`` as a non-empty tuple of distinct names."""
    if isinstance(signals, str):
        signals = (signals,)
    names = tuple(signals)
    if not names or len(set(names)) != len(names):
        raise InputError(f"need distinct signal names, got {names!r}", field="signals")
    return names


def _model_column(frame: pd.DataFrame, name: str) -> np.ndarray:
    """A finite numeric model column."""
    if name not in frame.columns:
        raise InputError(f"signal not in the model frame; found {list(frame.columns)}", field=name)
    values = pd.to_numeric(frame[name], errors="coerce").to_numpy(dtype=float)
    bad = np.flatnonzero(~np.isfinite(values))
    if bad.size:
        raise InputError(f"model value at row {bad[0] + 1} is not a finite number", field=name)
    return values


def _first_input(frame: pd.DataFrame, time_s: np.ndarray, start_s: float | None):
    """Time of the first input [s] and how it was found."""
    if start_s is not None:
        return finite_float(start_s, "start_s"), "given"
    first_rows = {}
    for name in PILOT_INPUTS:
        if name in frame.columns:
            rows = np.flatnonzero(_model_column(frame, name) != 0.0)
            if rows.size:
                first_rows[name] = int(rows[0])
    if not first_rows:
        raise InputError(
            f"no nonzero pilot input ({', '.join(PILOT_INPUTS)}) in the model frame: give start_s",
            field="start_s",
        )
    name = min(first_rows, key=first_rows.get)
    return float(time_s[first_rows[name]]), f"first nonzero model input {name!r}"


def _cross_correlation_offset(ref_time, ref_values, model_time, model_values, step_s: float):
    """Offset to add to the reference time [s] and the normalised correlation at that lag."""
    series = []
    for time_s, values in ((ref_time, ref_values), (model_time, model_values)):
        n = math.floor((time_s[-1] - time_s[0]) / step_s * (1.0 + _GRID_RTOL)) + 1
        uniform = time_s[0] + step_s * np.arange(n)
        sampled = np.interp(uniform, time_s, values)
        series.append(sampled - np.mean(sampled))
    ref, model = series
    norm = float(np.linalg.norm(ref) * np.linalg.norm(model))
    if norm == 0.0:
        raise InputError("offset signal is constant: cannot cross-correlate", field="offset_signal")
    correlation = signal.correlate(model, ref, mode="full")
    lags = signal.correlation_lags(model.size, ref.size, mode="full")
    k = int(np.argmax(correlation))
    offset = model_time[0] - ref_time[0] + lags[k] * step_s
    return float(offset), float(correlation[k] / norm)


def _median_step(time_s: np.ndarray) -> float:
    """Median sample step [s]."""
    return float(np.median(np.diff(time_s)))
