"""The axis vocabulary: per attitude axis its attitude, rate and pilot input, the ADS-33E
response type its control law gives, and the bandwidth search band every path defaults to.

Every module that names an axis's signals reads them here (state and output names of
:mod:`hqcert.dynamics.vehicle` and :mod:`hqcert.dynamics.closed_loop`).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Axis:
    """Signals of one attitude axis.

    Attributes
    ----------
    attitude : str
        Attitude state and output name (``theta``, ``phi``, ``psi``) [rad].
    rate : str
        Body rate state name (``q``, ``p``, ``r``) [rad/s].
    pilot_input : str
        Pilot input name (``d_lon``, ``d_lat``, ``d_ped``) [% of travel].
    """

    attitude: str
    rate: str
    pilot_input: str

    @property
    def states(self) -> tuple[str, str]:
        """The attitude and rate state names."""
        return (self.attitude, self.rate)


#: The ADS-33E response types of an attitude axis: rate command, attitude command / attitude hold.
RESPONSE_TYPES = ("rate", "acah")

#: The default bandwidth search band [rad/s] (plan checks, ``hqcert bandwidth``, the engine).
DEFAULT_BAND_RAD_S = (0.1, 100.0)

#: Axis name → its signals.
AXES: dict[str, Axis] = {
    "pitch": Axis("theta", "q", "d_lon"),
    "roll": Axis("phi", "p", "d_lat"),
    "yaw": Axis("psi", "r", "d_ped"),
}
#: Axis name → (attitude output, pilot input): the channel of its attitude response.
ATTITUDE_AXES: dict[str, tuple[str, str]] = {
    name: (axis.attitude, axis.pilot_input) for name, axis in AXES.items()
}


def response_type(control_laws, axis: str) -> str:
    """ADS-33E response type of an axis from its control law: ``"acah"`` or ``"rate"``.

    Parameters
    ----------
    control_laws : hqcert.model.aircraft.ControlLaws
        The aircraft's control laws (``aircraft.spec.control_laws``).
    axis : {"pitch", "roll", "yaw"}
    """
    return "acah" if getattr(control_laws, axis).type == "acah" else "rate"


def axis_of_channel(output: str, pilot_input: str) -> str | None:
    """The axis whose attitude response is ``output`` to ``pilot_input`` (None if none is)."""
    for name, channel in ATTITUDE_AXES.items():
        if channel == (output, pilot_input):
            return name
    return None
