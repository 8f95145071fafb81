"""Signal names of flight logs: ``name`` or ``name:unit``.

A signal is chosen by its name in the log: a CSV column (``p``, the unit in the header as
``p [deg/s]``), a PX4 ULog ``topic.field`` (``vehicle_angular_velocity.xyz[0]``) or an ArduPilot
DataFlash ``MSG.Field`` (``RATE.R``). A unit follows a colon: ``RATE.R:deg/s``. ULog and
DataFlash logs do not carry units the readers can use, so their signals need one; a CSV signal
takes the unit of its header, and a unit given with the name must agree with it. Units are those
of the reference-data import (:data:`hqcert.fidelity.reference_data.UNITS`), converted to SI.
"""

from __future__ import annotations

from dataclasses import dataclass

from hqcert.errors import InputError
from hqcert.fidelity.reference_data import UNITS


@dataclass(frozen=True)
class SignalSpec:
    """A signal of a log chosen by name, with its unit when given.

    Attributes
    ----------
    name : str
        Name in the log: CSV column, ULog ``topic.field`` or DataFlash ``MSG.Field``, with the
        instance of a multi-instance topic or message as ``topic[k].field``, ``MSG[k].Field``.
    unit : str or None
        Unit of the values in the log (a key of ``UNITS``); None to take the CSV header's.
    """

    name: str
    unit: str | None = None

    @property
    def group(self) -> str:
        """ULog topic or DataFlash message, with its instance if given (``topic[k]``): the part
        of ``name`` before the first dot."""
        return self.name.split(".", 1)[0]

    @property
    def field(self) -> str:
        """ULog or DataFlash field: the part of ``name`` after the first dot ('' if none)."""
        return self.name.split(".", 1)[1] if "." in self.name else ""

    def __str__(self) -> str:
        return self.name if self.unit is None else f"{self.name}:{self.unit}"


def parse_signal(text: str, field: str = "signal") -> SignalSpec:
    """Parse ``name`` or ``name:unit`` into a :class:`SignalSpec`.

    Parameters
    ----------
    text : str
        The signal as written on the command line or in a plan.
    field : str
        Name of the option or field, for error messages.

    Raises
    ------
    InputError
        An empty name, an empty unit after the colon, or a unit not in ``UNITS``.
    """
    if not isinstance(text, str):
        raise InputError(f"a signal is a string 'name' or 'name:unit', got {text!r}", field=field)
    name, colon, unit = text.strip().rpartition(":") if ":" in text else (text.strip(), "", "")
    name, unit = name.strip(), unit.strip()
    if not name:
        raise InputError(f"empty signal name in {text!r}", field=field)
    if colon and not unit:
        raise InputError(f"empty unit after ':' in {text!r}", field=field)
    if colon and unit not in UNITS:
        raise InputError(
            f"unknown unit {unit!r} in {text!r}; known units: {', '.join(UNITS)}", field=field
        )
    return SignalSpec(name, unit if colon else None)
