"""Command-line option types: each option's domain checked at parse time, before any work.

The checks are those of :mod:`hqcert.validation` (the Python API applies the same ones); an
option outside its domain is an argparse error: one usage line and exit code 2.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable

from hqcert import validation
from hqcert.errors import InputError

MAX_SAMPLES = 10_000_000
"""Most Monte Carlo samples one run may ask for."""


def _option(check: Callable, description: str) -> Callable[[str], object]:
    def convert(text: str):
        try:
            return check(text, "value")
        except InputError as exc:
            raise argparse.ArgumentTypeError(f"{exc.message}") from None

    convert.__name__ = description  # argparse names the type in "invalid <name> value"
    return convert


def number(low=None, high=None, *, open_low=False, open_high=False) -> Callable:
    """A finite float within ``[low, high]`` (ends open on request)."""
    return _option(
        lambda v, f: validation.bounded_float(
            v, f, low=low, high=high, open_low=open_low, open_high=open_high
        ),
        "number",
    )


def integer(low: int = 0, high: int | None = None) -> Callable:
    """An integer within ``[low, high]``."""
    return _option(lambda v, f: validation.count(v, f, low=low, high=high), "integer")


probability = _option(validation.probability, "probability")
"""A probability strictly between 0 and 1 (a confidence level, a significance)."""

positive = number(0.0, open_low=True)
"""A finite float > 0."""

non_negative = number(0.0)
"""A finite float >= 0."""

finite = number()
"""Any finite float."""

inclination_deg = _option(validation.inclination_deg, "angle")
"""A pitch or flight-path angle [deg] strictly between -90 and 90."""

altitude_m = _option(validation.altitude_m, "altitude")
"""An altitude [m] inside the atmosphere model's range."""
