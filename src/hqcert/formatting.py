"""Numbers for people: significant digits suited to the unit, tiny values as 0.

Text output (command line, report) rounds with :func:`format_number`; ``results.json`` keeps
full precision. The unit of a quantity comes from its name's suffix (:func:`unit_of`).
"""

from __future__ import annotations

import math

#: Unit of a quantity from its name's suffix (``-`` for a ratio such as ``zeta``).
_UNITS = (
    ("_rad_s", "rad/s"),
    ("_deg_s", "deg/s"),
    ("_per_s", "1/s"),
    ("_deg", "deg"),
    ("_pct", "%"),
    ("_m_s", "m/s"),
    ("_s", "s"),
)
#: Below these magnitudes a value prints as 0 (far below any resolution that matters).
_ZERO_BELOW = {"rad/s": 1e-6, "deg/s": 1e-6, "1/s": 1e-6, "deg": 1e-6, "%": 1e-6, "s": 1e-6}
_ZERO_BELOW_DEFAULT = 1e-9
#: Significant digits per unit (3 unless listed).
_DIGITS = {"%": 3}


def split_unit(quantity: str) -> tuple[str, str]:
    """A quantity name without its unit suffix, and the unit: ``"omega_bw_rad_s"`` →
    ``("omega_bw", "rad/s")``; ``("zeta", "-")`` for a name without one."""
    for suffix, unit in _UNITS:
        if quantity.endswith(suffix):
            return quantity[: -len(suffix)], unit
    return quantity, "-"


def unit_of(quantity: str) -> str:
    """Unit of a quantity from its name's suffix: ``"omega_bw_rad_s"`` → ``"rad/s"``."""
    return split_unit(quantity)[1]


def negligible(value: float, unit: str = "-") -> bool:
    """Whether ``value`` is below the magnitude that prints as 0 for ``unit``."""
    return abs(value) < _ZERO_BELOW.get(unit, _ZERO_BELOW_DEFAULT)


def format_number(value, unit: str = "-", *, digits: int | None = None) -> str:
    """A number rounded for reading.

    Parameters
    ----------
    value : float, int, str or None
        The value; ``None`` prints as an em dash, ``±inf`` (or the strings ``"inf"``/``"-inf"``
        of ``results.json``) as ``∞``/``−∞``.
    unit : str
        The unit (``"rad/s"``, ``"s"``, ``"deg"``, ``"%"``, ``"-"``): sets the magnitude below which
        the value prints as ``0`` and the significant digits.
    digits : int, optional
        Significant digits (default 3).

    Returns
    -------
    str
        E.g. ``6.29``, ``0.0742``, ``1578``, ``0``; scientific notation only for magnitudes of a
        million and more or below 1e-4 (and above the zero tolerance).
    """
    if isinstance(value, str):
        return {"inf": "∞", "-inf": "−∞"}.get(value, value)
    if value is None:
        return "—"
    if isinstance(value, bool):
        return str(value)
    value = float(value)
    if math.isnan(value):
        return "—"
    if math.isinf(value):
        return "∞" if value > 0 else "−∞"
    if negligible(value, unit):
        return "0"
    n = digits or _DIGITS.get(unit, 3)
    magnitude = math.floor(math.log10(abs(value)))
    if magnitude >= 6 or magnitude < -4:
        return f"{value:.{n - 1}e}"
    decimals = max(0, n - 1 - magnitude)
    return f"{value:.{decimals}f}"


def format_quantity(quantity: str, value) -> str:
    """``value`` of the quantity named ``quantity`` with its name and unit:
    ``"omega_bw = 6.29 rad/s"``."""
    stem, unit = split_unit(quantity)
    text = format_number(value, unit)
    bare = unit == "-" or text in ("—", "∞", "−∞")
    return f"{stem} = {text}" if bare else f"{stem} = {text} {unit}"
