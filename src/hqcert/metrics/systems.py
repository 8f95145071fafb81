"""One attitude channel of any system hqcert takes: a linear model, a python-control system,
frequency-response data, an identified response or a callable.

:func:`attitude_channel` selects the channel of a MIMO system (by axis, name or index) and
returns what :func:`hqcert.metrics.bandwidth.bandwidth` evaluates at ``s = jω``, with the
response type the system records (a closed-loop :class:`~hqcert.model.linear.LinearModel` knows
it from its control laws; nothing else does) and the system's poles for the stability rule of
:mod:`hqcert.metrics.stability` (None for frequency-response data).
"""

from __future__ import annotations

import control
import numpy as np

from hqcert.axes import ATTITUDE_AXES, axis_of_channel
from hqcert.errors import InputError
from hqcert.metrics.batch import closed_loop_poles
from hqcert.metrics.identification import IdentifiedResponse
from hqcert.model.linear import LinearModel


def attitude_channel(
    system,
    *,
    axis: str | None = None,
    output: str | int | None = None,
    input=None,
    pade_order: int = 3,
) -> tuple[object, str | None, np.ndarray | None]:
    """The SISO response of one channel, the response type the system records for it and the
    system's poles.

    Parameters
    ----------
    system : LinearModel, control.StateSpace, control.TransferFunction,
             control.FrequencyResponseData, IdentifiedResponse or callable
        The system (continuous time).
    axis : {"pitch", "roll", "yaw"}, optional
        The attitude channel by hqcert's signal names (``theta``/``d_lon``, ``phi``/``d_lat``,
        ``psi``/``d_ped``).
    output, input : str or int, optional
        The channel by name or index (instead of ``axis``).
    pade_order : int
        Padé order closing the delays of a :class:`LinearModel` for its poles.

    Returns
    -------
    response : callable, control.StateSpace or control.TransferFunction
        SISO response evaluable at ``s = jω`` [rad/s].
    response_type : {"rate", "acah"} or None
        The response type a closed-loop linear model records for the channel's axis.
    poles : numpy.ndarray or None
        Eigenvalues [1/s] of the whole system (Padé-closed delays); None for frequency-response
        data and response functions.

    Raises
    ------
    InputError
        An unknown axis or channel; both an axis and a channel; a MIMO system without either;
        a discrete-time system.
    """
    if axis is not None:
        if axis not in ATTITUDE_AXES:
            raise InputError(f"axis must be one of {tuple(ATTITUDE_AXES)}, got {axis!r}")
        if output is not None or input is not None:
            raise InputError("give an axis or an output/input channel, not both")
        output, input = ATTITUDE_AXES[axis]
    if isinstance(system, LinearModel):
        out_name = _name(system.output_names, output, "output")
        in_name = _name(system.input_names, input, "input")
        found = axis_of_channel(out_name, in_name)
        recorded = None if found is None else system.response_types.get(found)
        poles = closed_loop_poles(system, pade_order)
        return system.siso_response(out_name, in_name), recorded, poles
    if isinstance(system, IdentifiedResponse):
        _siso_only(output, input, "an identified response")
        return system.as_callable(), None, None
    if isinstance(system, control.LTI):
        if not system.isctime():
            raise InputError("the system must be continuous time (dt = 0)")
        i_out = system.output_labels.index(_name(system.output_labels, output, "output"))
        i_in = system.input_labels.index(_name(system.input_labels, input, "input"))
        channel = system[i_out, i_in] if (system.noutputs, system.ninputs) != (1, 1) else system
        if isinstance(channel, control.FrequencyResponseData):
            return _interpolating(channel), None, None
        return channel, None, np.asarray(control.poles(system), dtype=complex)
    if callable(system):
        _siso_only(output, input, "a response function")
        return system, None, None
    raise InputError(
        "expected a LinearModel, a python-control system, an IdentifiedResponse or a "
        f"response function, got {type(system).__name__}"
    )


def _name(names: list[str], chosen: str | int | None, kind: str) -> str:
    """The signal ``chosen`` (name or index) of ``names``; the only one when not chosen."""
    if chosen is None:
        if len(names) != 1:
            raise InputError(
                f"the system has {len(names)} {kind}s ({', '.join(names)}): choose one with "
                f"axis= or {kind}="
            )
        return names[0]
    if isinstance(chosen, int | np.integer) and not isinstance(chosen, bool):
        if not 0 <= chosen < len(names):
            raise InputError(f"{kind} index {chosen} out of range 0..{len(names) - 1}")
        return names[int(chosen)]
    if chosen not in names:
        raise InputError(f"unknown {kind} {chosen!r}; available: {', '.join(names)}")
    return str(chosen)


def _siso_only(output, input, what: str) -> None:
    if output is not None or input is not None:
        raise InputError(f"{what} has one channel: give no axis, output or input")


def _interpolating(data: control.FrequencyResponseData):
    """A SISO FRD as a response function between its frequencies (python-control's smooth
    interpolation); a frequency outside the data is an :class:`InputError`."""
    omega = np.asarray(data.omega, dtype=float)
    smooth = control.frd(np.asarray(data.frdata).reshape(-1), omega, smooth=True)
    low, high = float(omega.min()), float(omega.max())

    def response(omega_rad_s: np.ndarray) -> np.ndarray:
        w = np.atleast_1d(np.asarray(omega_rad_s, dtype=float))
        if w.min() < low * (1 - 1e-12) or w.max() > high * (1 + 1e-12):
            raise InputError(
                f"the band must lie within the data's frequencies [{low:.6g}, {high:.6g}] rad/s",
                field="band_rad_s",
            )
        return np.asarray(smooth.eval(np.clip(w, low, high)), dtype=complex).reshape(-1)

    return response
