"""Checks of numeric arguments and settings (InputError naming the field).

The metric functions, the Python API and the command-line options all check their values here,
so that a domain (a range, finiteness, a probability, a count) is stated once.
"""

from __future__ import annotations

import difflib
import math
import os
from datetime import UTC, datetime

import numpy as np

from hqcert.errors import InputError

SAMPLE_COUNT_RANGE = (2, 10_000_000)
"""Fewest and most Monte Carlo samples of one run."""

PADE_ORDER_RANGE = (1, 10)
"""Orders of the Padé approximation closing a pure delay."""


def inclination_deg(value, field: str) -> float:
    """A pitch or flight-path angle [deg]: finite and strictly between -90 and 90."""
    return bounded_float(value, field, low=-90.0, high=90.0, open_low=True, open_high=True)


def altitude_m(value, field: str) -> float:
    """An altitude [m] inside the atmosphere model's range (:data:`ALTITUDE_RANGE_M`)."""
    return bounded_float(value, field, low=ALTITUDE_RANGE_M[0], high=ALTITUDE_RANGE_M[1])


ALTITUDE_RANGE_M = (-1000.0, 11000.0)
"""Altitudes where the troposphere model holds [m] (down to 1 km below sea level)."""


def finite_float(value, field: str) -> float:
    """``value`` as a finite float (booleans refused), else :class:`InputError`."""
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise InputError(f"must be a number, got {value!r}", field=field) from None
    if isinstance(value, bool) or not math.isfinite(number):
        raise InputError(f"must be a finite number, got {value!r}", field=field)
    return number


def positive_float(value, field: str, *, allow_zero: bool = False) -> float:
    """``value`` as a finite float > 0 (>= 0 with ``allow_zero``), else :class:`InputError`."""
    number = finite_float(value, field)
    if number < 0.0 or (number == 0.0 and not allow_zero):
        raise InputError(f"must be {'>=' if allow_zero else '>'} 0, got {number:g}", field=field)
    return number


def bounded_float(
    value,
    field: str,
    *,
    low: float | None = None,
    high: float | None = None,
    open_low: bool = False,
    open_high: bool = False,
) -> float:
    """``value`` as a finite float inside ``[low, high]`` (ends open on request).

    Parameters
    ----------
    value : object
        The value to check.
    field : str
        Its name, for the message (e.g. ``"--altitude-m"``).
    low, high : float, optional
        Bounds; None leaves that side unbounded.
    open_low, open_high : bool
        Exclude the bound itself.

    Returns
    -------
    float
        The value.
    """
    number = finite_float(value, field)
    below = low is not None and (number < low or (open_low and number == low))
    above = high is not None and (number > high or (open_high and number == high))
    if below or above:
        raise InputError(
            f"must be {_interval(low, high, open_low, open_high)}, got {number:g}", field=field
        )
    return number


def _interval(low, high, open_low: bool, open_high: bool) -> str:
    """``> 0``, ``<= 1``, ``within (-90, 90)``: the words for a range."""
    if high is None:
        return f"{'>' if open_low else '>='} {low:g}"
    if low is None:
        return f"{'<' if open_high else '<='} {high:g}"
    return f"within {'(' if open_low else '['}{low:g}, {high:g}{')' if open_high else ']'}"


def probability(value, field: str) -> float:
    """``value`` as a probability strictly between 0 and 1 (a confidence, a significance)."""
    return bounded_float(value, field, low=0.0, high=1.0, open_low=True, open_high=True)


def count(value, field: str, *, low: int = 0, high: int | None = None) -> int:
    """``value`` as an integer within ``[low, high]`` (booleans and fractions refused)."""
    if isinstance(value, bool):
        raise InputError(f"must be an integer, got {value!r}", field=field)
    try:
        number = int(value)
        exact = number == float(value) if not isinstance(value, str) else True
    except (TypeError, ValueError, OverflowError):
        raise InputError(f"must be an integer, got {value!r}", field=field) from None
    if not exact:
        raise InputError(f"must be an integer, got {value!r}", field=field)
    if number < low or (high is not None and number > high):
        bounds = f">= {low}" if high is None else f"in {low}..{high}"
        raise InputError(f"must be an integer {bounds}, got {number}", field=field)
    return number


def source_date() -> datetime | None:
    """``SOURCE_DATE_EPOCH`` (reproducible-build time) as an aware UTC datetime, None if unset.

    Raises
    ------
    InputError
        When the variable is set but is not a whole number of seconds within the dates a
        computer can show (years 1..9999).
    """
    text = os.environ.get("SOURCE_DATE_EPOCH", "").strip()
    if not text:
        return None
    try:
        return datetime.fromtimestamp(int(text), UTC)
    except (ValueError, OverflowError, OSError):
        shown = text if len(text) <= 24 else text[:24] + "…"
        raise InputError(
            f"must be whole seconds since 1970-01-01 UTC, got {shown!r}",
            field="SOURCE_DATE_EPOCH",
        ) from None


def finite_vector(values, field: str) -> np.ndarray:
    """``values`` as a finite 1-D float array, else :class:`InputError`."""
    try:
        array = np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        raise InputError("must be a numeric array", field=field) from None
    if array.ndim != 1:
        raise InputError(f"must be 1-D, got shape {array.shape}", field=field)
    if not np.all(np.isfinite(array)):
        raise InputError("must be finite (no NaN or inf)", field=field)
    return array


def find_by_id(items, wanted: str, kind: str):
    """The item whose ``id`` is ``wanted``; :class:`InputError` listing close ids otherwise.

    Parameters
    ----------
    items : iterable
        Objects with an ``id`` attribute, in file order.
    wanted : str
        The id looked for.
    kind : str
        What the items are, for the message (e.g. ``"criterion"``).
    """
    items = list(items)
    for item in items:
        if item.id == wanted:
            return item
    ids = [item.id for item in items]
    close = [i for i in ids if i.startswith(wanted)]
    close += [i for i in difflib.get_close_matches(wanted, ids, n=5) if i not in close]
    hint = f"; close ids: {', '.join(close)}" if close else ""
    raise InputError(f"unknown {kind} {wanted!r}{hint}")
