"""Tolerance bands of a check and the band comparisons of time histories and snapshots."""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from hqcert.errors import InputError
from hqcert.fidelity.results import ToleranceResult
from hqcert.fidelity.tolerances import ENGINEERING_REFERENCE_FRACTION, Check

#: Relative slack on window ends and time-base comparisons.
TIME_RTOL = 1e-9


def band(
    check: Check,
    *,
    reference_value: ArrayLike | None = None,
    full_scale: float | None = None,
    trim_value: float | None = None,
    reference_change: float | None = None,
    period_index: ArrayLike | None = None,
    engineering_reference: bool = False,
    si_units: bool = False,
) -> float | np.ndarray:
    """Tolerance band of a check, in the unit of the data.

    Parameters
    ----------
    check : Check
        The check.
    reference_value : float or array_like, optional
        Reference value(s) of the quantity: the basis of ``reference_value``, and with
        ``trim_value`` of ``change_from_trim``. An array (a time history) gives a band per sample.
    full_scale : float, optional
        The parameter's full normal operating range from neutral [unit], for ``full_scale``;
        defaults to the check's ``full_scale``.
    trim_value : float, optional
        Trim value of the parameter, for ``change_from_trim`` (basis ``reference − trim``).
    reference_change : float, optional
        Total change of the parameter in the reference test, for ``reference_change``.
    period_index : int or array_like, optional
        Period index ``n`` for ``rel_per_period_index`` (fraction ``rel_per_period_index·(n+1)``).
    engineering_reference : bool
        Reference data from an engineering simulator: the band is
        :data:`ENGINEERING_REFERENCE_FRACTION` of the flight-test band.
    si_units : bool
        Data in SI units: the absolute part is the check's ``abs_si`` where it has one.

    Returns
    -------
    float or numpy.ndarray
        ``abs``, ``rel · |basis|``, or ``max(abs, rel · |basis|)`` (greater-of rule), times 0.2
        for engineering-simulator reference data; an array for array inputs.

    Raises
    ------
    InputError
        When the basis the check needs is not given.
    ValueError
        For a check with a per-level maximum, which has no band.
    """
    if check.max is not None:
        raise ValueError(f"{check.quantity}: a check with a per-level maximum has no band")
    parts = []
    if check.abs is not None:
        parts.append(check.abs_si.value if si_units and check.abs_si else check.abs)
    if check.rel_basis is not None:
        if check.rel_per_period_index is not None:
            if period_index is None:
                raise InputError(f"{check.quantity}: give the period index n")
            rel = check.rel_per_period_index * (np.asarray(period_index, dtype=float) + 1.0)
        else:
            rel = check.rel
        basis = _basis(check, reference_value, full_scale, trim_value, reference_change)
        parts.append(rel * np.abs(basis))
    value = np.asarray(parts[0] if len(parts) == 1 else np.maximum(*parts), dtype=float)
    if engineering_reference:
        value = ENGINEERING_REFERENCE_FRACTION * value
    return float(value) if value.ndim == 0 else value


def _basis(
    check: Check,
    reference_value: ArrayLike | None,
    full_scale: float | None,
    trim_value: float | None,
    reference_change: float | None,
) -> float | np.ndarray:
    """The basis of a relative tolerance; :class:`InputError` naming what is missing."""
    name, unit = check.quantity, check.unit or "the unit of the data"
    if check.rel_basis == "full_scale":
        value = full_scale if full_scale is not None else check.full_scale
        if value is None:
            raise InputError(
                f"{name}: give full_scale (the full normal operating range from neutral, in {unit})"
            )
        return value
    if check.rel_basis == "reference_change":
        if reference_change is None:
            raise InputError(f"{name}: give the reference change of the parameter")
        return reference_change
    if reference_value is None:
        raise InputError(f"{name}: give the reference value")
    reference = np.asarray(reference_value, dtype=float)
    if check.rel_basis == "change_from_trim":
        if trim_value is None:
            raise InputError(f"{name}: give the trim value (change from trim)")
        return reference - trim_value
    return reference


def compare_time_history(
    t_s: ArrayLike,
    model: ArrayLike,
    reference: ArrayLike,
    band: ArrayLike,
    *,
    window_s: float | None = None,
) -> ToleranceResult:
    """Compare a model time history with the reference against a band.

    Parameters
    ----------
    t_s : array_like
        Common time base [s], strictly increasing; the record starts at the event (input or
        control release).
    model, reference : array_like
        Values in the unit of the band, shape ``(n,)`` or ``(n, k)`` for ``k`` channels (e.g. one
        column per rotor).
    band : float or array_like
        Band, scalar or per sample (broadcast to the data).
    window_s : float, optional
        Compare the first ``window_s`` seconds only; the whole record by default.

    Returns
    -------
    ToleranceResult
        Fails when ``|model − reference| > band`` at any compared sample.
    """
    t = time_base(t_s)
    model_values, reference_values = paired(model, reference, len(t))
    bands = _bands(band, model_values.shape)
    keep = window_mask(t, window_s)
    result = _compare(model_values[keep], reference_values[keep], bands[keep])
    index, channel = result["index"], result["channel"]
    compared = t[keep]
    return ToleranceResult(
        passed=result["passed"],
        worst_excursion=result["excursion"],
        worst_ratio=result["ratio"],
        band=result["band"],
        worst_index=int(np.flatnonzero(keep)[index]),
        worst_time_s=float(compared[index]),
        worst_channel=channel,
        window_s=(float(compared[0]), float(compared[-1])),
        n_compared=result["n"],
    )


def compare_snapshot(
    model_value: ArrayLike, reference_value: ArrayLike, band: ArrayLike
) -> ToleranceResult:
    """Compare snapshot value(s) with the reference against a band.

    Parameters
    ----------
    model_value, reference_value : float or array_like
        One value, or one per snapshot (e.g. trim points), in the unit of the band.
    band : float or array_like
        Band, scalar or per snapshot.

    Returns
    -------
    ToleranceResult
        Fails when ``|model − reference| > band`` at any snapshot; no times.
    """
    model_values = np.atleast_1d(np.asarray(model_value, dtype=float))
    model_values, reference_values = paired(model_values, reference_value, len(model_values))
    result = _compare(model_values, reference_values, _bands(band, model_values.shape))
    return ToleranceResult(
        passed=result["passed"],
        worst_excursion=result["excursion"],
        worst_ratio=result["ratio"],
        band=result["band"],
        worst_index=result["index"],
        worst_time_s=None,
        worst_channel=result["channel"],
        window_s=None,
        n_compared=result["n"],
    )


def time_base(t_s: ArrayLike) -> np.ndarray:
    """A finite, strictly increasing 1-D time base [s]."""
    t = np.asarray(t_s, dtype=float)
    if t.ndim != 1 or t.size == 0:
        raise InputError(f"the time base must be a non-empty 1-D array, got shape {t.shape}")
    if not np.all(np.isfinite(t)):
        raise InputError("the time base has NaN or infinite values")
    if np.any(np.diff(t) <= 0.0):
        raise InputError("the time base must increase strictly")
    return t


def paired(model: ArrayLike, reference: ArrayLike, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Model and reference as finite arrays of equal shape with ``n`` rows."""
    model_values = np.atleast_1d(np.asarray(model, dtype=float))
    reference_values = np.atleast_1d(np.asarray(reference, dtype=float))
    for name, values in (("model", model_values), ("reference", reference_values)):
        if values.ndim > 2 or values.shape[0] != n:
            raise InputError(f"{name} data must have {n} rows (one per sample), got {values.shape}")
        if not np.all(np.isfinite(values)):
            raise InputError(f"{name} data have NaN or infinite values")
    if model_values.shape != reference_values.shape:
        raise InputError(
            f"model shape {model_values.shape} differs from reference {reference_values.shape}"
        )
    return model_values, reference_values


def _bands(band: ArrayLike, shape: tuple[int, ...]) -> np.ndarray:
    """A finite, non-negative band broadcast to ``shape``."""
    values = np.asarray(band, dtype=float)
    if not np.all(np.isfinite(values)) or np.any(values < 0.0):
        raise InputError("the band must be finite and non-negative")
    if values.ndim == 1 and len(shape) == 2 and values.shape[0] == shape[0]:
        values = values[:, np.newaxis]  # one band per sample, shared by the channels
    try:
        return np.broadcast_to(values, shape)
    except ValueError:
        raise InputError(f"a band of shape {values.shape} does not fit data {shape}") from None


def window_mask(t: np.ndarray, window_s: float | None) -> np.ndarray:
    """Mask of the samples in the first ``window_s`` seconds (all when None)."""
    if window_s is None:
        return np.ones(t.shape, dtype=bool)
    if not window_s > 0.0:
        raise InputError(f"window_s must be positive, got {window_s}")
    elapsed = t - t[0]
    return elapsed <= window_s * (1.0 + TIME_RTOL)


def _compare(model: np.ndarray, reference: np.ndarray, bands: np.ndarray) -> dict[str, Any]:
    """Pass/fail and the worst sample (largest ratio of excursion to band)."""
    excursion = model - reference
    size = np.abs(excursion)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(bands > 0.0, size / bands, np.where(size > 0.0, np.inf, 0.0))
    flat = int(np.argmax(ratio))
    index, *column = np.unravel_index(flat, ratio.shape)
    return {
        "passed": bool(np.all(size <= bands)),
        "excursion": float(excursion.flat[flat]),
        "ratio": float(ratio.flat[flat]),
        "band": float(bands.flat[flat]),
        "index": int(index),
        "channel": int(column[0]) if column else None,
        "n": int(size.size),
    }
