"""The public verbs of hqcert, re-exported at the top level (``hqcert.trim``, ``hqcert.modes``…).

``assess`` is defined in :mod:`hqcert.assess.public` (the ``hqcert.assess`` package calls it).
Each verb takes data (an aircraft, a trim point, a linear model or a python-control system, a
plan) and returns a result object; it calls the library's one implementation of its stage.
"""

from __future__ import annotations

import os
from collections.abc import Sequence

import hqcert.assess.plan as plan_file
import hqcert.dynamics.linearize as lin
import hqcert.dynamics.trim as trim_module
import hqcert.metrics.bandwidth as bandwidth_module
import hqcert.metrics.modes as modes_module
from hqcert.assess.plan import Plan
from hqcert.assess.public import assess
from hqcert.dynamics.trim import TrimCondition, TrimResult
from hqcert.errors import InputError
from hqcert.metrics.analytic import closed_loop_bandwidth
from hqcert.metrics.bandwidth import BandwidthResult
from hqcert.metrics.manoeuvres import QuicknessStudy, quickness_study
from hqcert.metrics.modes import ModeSet
from hqcert.metrics.systems import attitude_channel
from hqcert.model.linear import LinearModel
from hqcert.model.load import Aircraft, as_aircraft

PathLike = str | os.PathLike

__all__ = ["assess", "bandwidth", "linearize", "load_plan", "modes", "quickness", "trim"]


def trim(
    aircraft: Aircraft | PathLike,
    condition: TrimCondition | None = None,
    *,
    speed_m_s: float = 0.0,
    flight_path_deg: float = 0.0,
    turn_rate_deg_s: float = 0.0,
    altitude_m: float = 0.0,
    pitch_deg: float | None = None,
    interference: bool | None = None,
    lift_rotors: str = "powered",
    motors_off: Sequence[str] = (),
) -> TrimResult:
    """Trim an aircraft at a steady flight condition.

    Parameters
    ----------
    aircraft : Aircraft or path-like
        The model (from :func:`load_model`), or its ``aircraft.yaml`` / folder.
    condition : TrimCondition, optional
        The whole condition; when given, the keyword fields below must be left at their
        defaults.
    speed_m_s : float
        True airspeed [m/s].
    flight_path_deg : float
        Flight-path angle, positive climbing [deg].
    turn_rate_deg_s : float
        Heading rate, positive to the right [deg/s].
    altitude_m : float
        Altitude for the ISA density [m].
    pitch_deg : float, optional
        Prescribed pitch attitude in forward flight [deg] (the pusher is solved).
    interference : bool, optional
        Rotor-wake interference on or off; default as the model file says.
    lift_rotors : {"powered", "stopped", "auto"}
        Lift rotors turning, or stopped (wing-borne: attitudes, pusher and control surfaces
        solved); ``auto``: powered when that trims, otherwise stopped.
    motors_off : sequence of str
        With the lift rotors powered: lift motors switched off.

    Returns
    -------
    TrimResult
        Attitudes [deg], rotor speeds [rad/s], thrusts [N], throttles [%], residuals.

    Raises
    ------
    AnalysisError
        No trim within the rotor, motor and table limits (the message names the limit).
    """
    fields = {
        "speed_m_s": speed_m_s,
        "flight_path_deg": flight_path_deg,
        "turn_rate_deg_s": turn_rate_deg_s,
        "altitude_m": altitude_m,
        "pitch_deg": pitch_deg,
        "interference": interference,
        "lift_rotors": lift_rotors,
        "motors_off": tuple(motors_off),
    }
    defaults = {
        **dict.fromkeys(fields, 0.0),
        "pitch_deg": None,
        "interference": None,
        "lift_rotors": "powered",
        "motors_off": (),
    }
    if condition is None:
        condition = TrimCondition(**fields)
    elif fields != defaults:
        raise InputError("give either a TrimCondition or its fields as keywords, not both")
    return trim_module.trim(as_aircraft(aircraft), condition)


def linearize(
    aircraft: Aircraft | PathLike,
    point: TrimResult,
    *,
    kind: str = "closed_loop",
    states: Sequence[str] | None = None,
    inputs: Sequence[str] | None = None,
    outputs: Sequence[str] | None = None,
) -> LinearModel:
    """Linear model of an aircraft about a trim point, with its delays kept exact.

    Parameters
    ----------
    aircraft : Aircraft or path-like
        The model, or its ``aircraft.yaml`` / folder.
    point : TrimResult
        The trim point (from :func:`trim`).
    kind : {"closed_loop", "bare_airframe"}
        ``closed_loop``: pilot inputs [%] through the control laws, sensor and computation
        delays as internal delays [s], the response type of each attitude axis recorded
        (``LinearModel.response_types``). ``bare_airframe``: rigid body with the rotor and
        pusher speeds [rad/s] as inputs.
    states, inputs, outputs : sequence of str, optional
        Closed loop only: the states to keep (the others frozen at trim), the inputs and the
        outputs; default all.

    Returns
    -------
    LinearModel
    """
    aircraft = as_aircraft(aircraft)
    if kind == "closed_loop":
        return lin.linearize_closed_loop(
            aircraft, point, states=states, inputs=inputs, outputs=outputs
        )
    if kind == "bare_airframe":
        if (states, inputs, outputs) != (None, None, None):
            raise InputError("states, inputs and outputs select parts of a closed loop only")
        return lin.linearize_bare_airframe(aircraft, point)
    raise InputError(f"kind must be 'closed_loop' or 'bare_airframe', got {kind!r}", field="kind")


def bandwidth(
    system,
    axis: str | None = None,
    response_type: str | None = None,
    *,
    output: str | int | None = None,
    input: str | int | None = None,
    delay_s: float = 0.0,
    integrate: bool = False,
    band_rad_s: tuple[float, float] = (0.1, 100.0),
    n_grid: int = 2000,
    phase_delay_method: str = "two_point",
) -> BandwidthResult:
    """ADS-33E bandwidth ω_BW and phase delay τp of an attitude response.

    Parameters
    ----------
    system : LinearModel, control.StateSpace, control.TransferFunction,
             control.FrequencyResponseData, IdentifiedResponse or callable
        The system. A :class:`LinearModel` is evaluated with its delays exact; a python-control
        system at ``s = jω`` (its ``dt`` must be 0); frequency-response data (and an identified
        response) between its frequencies, gain [dB] and phase interpolated in ``log ω``; a
        callable is ``response(omega_rad_s) -> complex ndarray``.
    axis : {"pitch", "roll", "yaw"}, optional
        Selects the attitude output and pilot input of a MIMO system by the names hqcert
        gives them (``theta``/``d_lon``, ``phi``/``d_lat``, ``psi``/``d_ped``).
    response_type : {"rate", "acah"}, optional
        The ADS-33 response type. Default: the one a closed-loop :class:`LinearModel` records
        for ``axis`` from its control laws; required for any other system (never guessed).
    output, input : str or int, optional
        Channel of a MIMO system by name or index, instead of ``axis``.
    delay_s : float
        Extra pure time delay [s], applied exactly.
    integrate : bool
        The output is a rate: integrate it to the attitude (× 1/(jω)).
    band_rad_s : tuple of float
        Search band (lowest, highest) [rad/s].
    n_grid : int
        Log-spaced grid points over the band (crossings are root-refined between them).
    phase_delay_method : {"two_point", "fit"}
        How τp is computed from the phase at ω180 and 2ω180.

    Returns
    -------
    BandwidthResult
        ω_BW, ω_BW,phase, ω_BW,gain, ω180 [rad/s], τp [s], the rule applied, the reason when a
        quantity is undefined (every quantity is undefined for an unstable linear model or
        python-control system, by the rule of :mod:`hqcert.metrics.stability`), and the Bode
        curves.

    Raises
    ------
    InputError
        No response type, an unknown channel, a MIMO system without a channel, a band outside
        the data of a frequency response.
    """
    response, recorded, poles = attitude_channel(system, axis=axis, output=output, input=input)
    response_type = response_type or recorded
    if response_type is None:
        raise InputError(
            "give response_type ('rate' or 'acah'): this system does not record the control "
            "law of the axis",
            field="response_type",
        )
    options = {
        "response_type": response_type,
        "delay_s": delay_s,
        "integrate": integrate,
        "band_rad_s": band_rad_s,
        "n_grid": n_grid,
        "phase_delay_method": phase_delay_method,
    }
    if poles is None:
        return bandwidth_module.bandwidth(response, **options)
    return closed_loop_bandwidth(response, poles, **options)


def modes(system, *, pade_order: int = 3) -> ModeSet:
    """Modes (eigenvalues) of a linear model or python-control ``StateSpace``.

    Parameters
    ----------
    system : LinearModel or control.StateSpace
        The system; the internal delays of a :class:`LinearModel` are closed with Padé
        approximants (input delays do not change the modes).
    pade_order : int
        Order of the Padé approximant of each internal delay.

    Returns
    -------
    ModeSet
        The modes sorted by natural frequency [rad/s]: ωn, ζ, period [s], time to half or
        double amplitude [s], dominant states.
    """
    return ModeSet(tuple(modes_module.modes(system, pade_order=pade_order)))


def quickness(
    aircraft: Aircraft | PathLike,
    point: TrimResult,
    axis: str,
    changes_deg: Sequence[float],
    *,
    duration_s: float = 3.0,
) -> QuicknessStudy:
    """ADS-33 attitude quickness flown on the nonlinear model, one manoeuvre per change.

    Parameters
    ----------
    aircraft : Aircraft or path-like
        The model, or its ``aircraft.yaml`` / folder.
    point : TrimResult
        The trim point the manoeuvres start from.
    axis : {"pitch", "roll", "yaw"}
        The attitude axis.
    changes_deg : sequence of float
        Target attitude changes [deg] (a step of an attitude-command law, a pulse of a rate
        law).
    duration_s : float
        Length of each record [s]; the change is measured over the ``duration_s − 1`` s after
        the input.

    Returns
    -------
    QuicknessStudy
        Per change: quickness Q [1/s], peak rate [deg/s], peak and minimum change [deg].
    """
    changes = tuple(float(c) for c in changes_deg)
    return quickness_study(as_aircraft(aircraft), point, axis, changes, duration_s=duration_s)


def load_plan(path: PathLike) -> Plan:
    """Read and validate an assessment plan (YAML).

    Parameters
    ----------
    path : path-like
        The plan file; its relative paths (model, reference data, failure and uncertainty
        files) start from its folder.

    Returns
    -------
    Plan
        The validated plan (``plan.file`` is the file read); an ``uncertainty_file`` is read
        into ``plan.uncertainty``.
    """
    plan, _ = plan_file.load_plan(path)
    return plan
