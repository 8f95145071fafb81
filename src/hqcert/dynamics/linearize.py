"""Linearisation by central differences at a trim point.

The closed loop is linearised with its delay lines open: the plant ``P`` maps the states, the
pilot inputs and the delayed signals ``w`` to the state derivative, the outputs and the signals
``z`` entering the delays, and the delays close it exactly as internal delays of a
:class:`~hqcert.model.linear.LinearModel` (no Padé approximant). All perturbed points are
evaluated in one batched call.

Step of variable j: ``h_j = relative_step · max(|v_j|, scale_j)`` with the scale from its unit
(1 m/s, 0.1 rad/s, 0.1 rad, 1 m, 10 rad/s for rotor speeds, 1 for pilot inputs in %, controller
states, thrust and moments).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from hqcert.axes import AXES, response_type
from hqcert.dynamics.closed_loop import PILOT_INPUTS, PILOT_UNITS, ClosedLoopVehicle
from hqcert.dynamics.control_laws import COMMANDS, SENSED
from hqcert.dynamics.trim import TrimCondition, TrimResult, closed_loop_at, trim
from hqcert.dynamics.vehicle import (
    N_RIGID,
    build_vehicle,
    climb_rate_m_s,
    rigid_body_derivative,
    total_loads,
)
from hqcert.dynamics.wind import ConstantWind, combine
from hqcert.errors import InputError
from hqcert.model.linear import InternalDelay, LinearModel, Signal
from hqcert.model.load import Aircraft

UNIT_SCALES = {"m/s": 1.0, "rad/s": 0.1, "rad": 0.1, "m": 1.0}
ROTOR_SPEED_SCALE_RAD_S = 10.0
DEFAULT_RELATIVE_STEP = 1e-5
EXTRA_OUTPUTS = (("h_dot", "m/s"),)
WIND_INPUTS = (
    ("u_wind", "m/s"),
    ("v_wind", "m/s"),
    ("w_wind", "m/s"),
    ("p_wind", "rad/s"),
    ("q_wind", "rad/s"),
    ("r_wind", "rad/s"),
)
"""Disturbance inputs: body-axis air-mass velocity and rotation (:mod:`hqcert.dynamics.wind`)."""


def jacobians(
    func: Callable[[np.ndarray], np.ndarray], point: np.ndarray, steps: np.ndarray
) -> np.ndarray:
    """Central-difference Jacobian of a batched function.

    Parameters
    ----------
    func : callable
        Maps a batch of points (n_batch, n) to values (n_batch, m).
    point : (n,)
        Where to differentiate.
    steps : (n,)
        Step per variable (> 0).

    Returns
    -------
    (m, n) numpy.ndarray
    """
    n = point.size
    perturbed = np.repeat(point[None], 2 * n, axis=0)
    index = np.arange(n)
    perturbed[2 * index, index] += steps
    perturbed[2 * index + 1, index] -= steps
    values = func(perturbed)
    return ((values[0::2] - values[1::2]) / (2.0 * steps[:, None])).T


def _steps(point: np.ndarray, scales: np.ndarray, relative_step: float) -> np.ndarray:
    return relative_step * np.maximum(np.abs(point), scales)


def _closed_loop_outputs(system: ClosedLoopVehicle, x: np.ndarray) -> np.ndarray:
    return np.hstack([x[:, : system.n_vehicle], climb_rate_m_s(x)[:, None]])


def linearize_closed_loop(
    aircraft: Aircraft,
    result: TrimResult,
    *,
    states: Sequence[str] | None = None,
    inputs: Sequence[str] | None = None,
    outputs: Sequence[str] | None = None,
    relative_step: float = DEFAULT_RELATIVE_STEP,
    wind=None,
    wind_inputs: bool = False,
) -> LinearModel:
    """Closed-loop linear model: pilot inputs to vehicle states and ``h_dot``, exact delays.

    Parameters
    ----------
    aircraft : Aircraft
        The model.
    result : TrimResult
        Trim point (from :func:`hqcert.dynamics.trim.trim`).
    states : sequence of str, optional
        States to keep (default all); the others are frozen at trim (truncation).
    inputs, outputs : sequence of str, optional
        External inputs (of ``PILOT_INPUTS``) and outputs (vehicle states and ``h_dot``) to
        keep; default all.
    relative_step : float
        Relative central-difference step.
    wind : Wind, optional
        Air-mass motion at the trim (e.g. the steady wind the trim was found in).
    wind_inputs : bool
        Add the disturbance inputs :data:`WIND_INPUTS` (body-axis air-mass velocity [m/s] and
        rotation [rad/s], perturbations about ``wind``) after the pilot inputs.
    """
    system = closed_loop_at(aircraft, result, wind=wind)
    n_x, n_u = system.n_states, system.n_inputs
    n_d = len(WIND_INPUTS) if wind_inputs else 0
    x0 = system.initial_state(1)[0]
    w0 = system.initial_delay_history(1)[0]
    point = np.concatenate([x0, np.zeros(n_u + n_d), w0])
    signals = system.state_signals()
    scales = [UNIT_SCALES.get(unit, 1.0) for name, unit in signals]
    for i, (name, _) in enumerate(signals):
        if name.startswith("omega_"):
            scales[i] = ROTOR_SPEED_SCALE_RAD_S
    w_scales = [
        UNIT_SCALES["rad"],
        UNIT_SCALES["rad/s"],
        UNIT_SCALES["rad"],
        UNIT_SCALES["rad/s"],
        UNIT_SCALES["rad/s"],
        UNIT_SCALES["m/s"],
        1.0,
        1.0,
        1.0,
        1.0,
    ]
    d_scales = [UNIT_SCALES[unit] for _, unit in WIND_INPUTS[:n_d]]
    steps = _steps(point, np.array(scales + [1.0] * n_u + d_scales + w_scales), relative_step)

    def plant(batch: np.ndarray) -> np.ndarray:
        x, u = batch[:, :n_x], batch[:, n_x : n_x + n_u]
        d, w = batch[:, n_x + n_u : n_x + n_u + n_d], batch[:, n_x + n_u + n_d :]
        if n_d:
            system.wind = combine(wind, ConstantWind(d[:, :3], d[:, 3:]))
        return np.hstack(
            [
                system.derivative(0.0, x, u, w),
                _closed_loop_outputs(system, x),
                system.delay_inputs(0.0, x, u, w),
            ]
        )

    jac = jacobians(plant, point, steps)
    a, b = jac[:n_x, :n_x], jac[:n_x, n_x:]
    c, d = jac[n_x:, :n_x], jac[n_x:, n_x:]
    out_signals = [*signals[: system.n_vehicle], *EXTRA_OUTPUTS]
    laws = aircraft.spec.control_laws
    delays = tuple(
        [InternalDelay(f"sensor:{s}", laws.sensor_delay_s) for s in SENSED]
        + [InternalDelay(f"computation:{c_}", laws.computation_delay_s) for c_ in COMMANDS]
    )
    model = LinearModel(
        name=f"{aircraft.name} closed loop at {result.condition.speed_m_s:g} m/s",
        A=a,
        B=b,
        C=c,
        D=d,
        states=tuple(Signal(n, u) for n, u in signals),
        inputs=tuple(
            Signal(n, u)
            for n, u in [*zip(PILOT_INPUTS, PILOT_UNITS, strict=True), *WIND_INPUTS[:n_d]]
        ),
        outputs=tuple(Signal(n, u) for n, u in out_signals),
        internal_delays=delays,
        notes=_notes(result, relative_step),
        response_types={axis: response_type(laws, axis) for axis in AXES},
    )
    return select(model, states=states, inputs=inputs, outputs=outputs)


def _notes(result: TrimResult, relative_step: float) -> str:
    c = result.condition
    return (
        f"central-difference linearisation (relative step {relative_step:g}) at "
        f"{c.speed_m_s:g} m/s, flight path {c.flight_path_deg:g} deg, turn rate "
        f"{c.turn_rate_deg_s:g} deg/s, altitude {c.altitude_m:g} m, interference "
        f"{'on' if result.interference else 'off'}; theta {result.theta_deg:.3f} deg"
    )


def select(model: LinearModel, *, states=None, inputs=None, outputs=None) -> LinearModel:
    """Keep chosen states (truncation), external inputs and external outputs of a model."""
    m, p = len(model.inputs), len(model.outputs)
    k = len(model.internal_delays)
    keep_x = _indices(model.state_names, states, "state")
    keep_u = _indices(model.input_names, inputs, "input")
    keep_y = _indices(model.output_names, outputs, "output")
    cols = [*keep_u, *range(m, m + k)]
    rows = [*keep_y, *range(p, p + k)]
    return LinearModel(
        model.name,
        model.A[np.ix_(keep_x, keep_x)],
        model.B[np.ix_(keep_x, cols)],
        model.C[np.ix_(rows, keep_x)],
        model.D[np.ix_(rows, cols)],
        tuple(model.states[i] for i in keep_x),
        tuple(model.inputs[i] for i in keep_u),
        tuple(model.outputs[i] for i in keep_y),
        model.internal_delays,
        model.notes,
        model.response_types,
    )


def _indices(names: list[str], chosen, kind: str) -> list[int]:
    if chosen is None:
        return list(range(len(names)))
    unknown = [c for c in chosen if c not in names]
    if unknown:
        raise InputError(f"unknown {kind}s {unknown}; available: {', '.join(names)}")
    return [names.index(c) for c in chosen]


def linearize_bare_airframe(
    aircraft: Aircraft, result: TrimResult, *, relative_step: float = DEFAULT_RELATIVE_STEP
) -> LinearModel:
    """Rigid body at trim with the rotor and pusher speeds as inputs [rad/s] (no motor lag)."""
    system = closed_loop_at(aircraft, result)
    veh = system.vehicle
    x_trim = result.point.x_vehicle
    n_rb = N_RIGID
    n_act = veh.n_rotors + veh.n_pushers
    point = x_trim.copy()
    signals = veh.state_signals()
    scales = np.array(
        [UNIT_SCALES.get(u, 1.0) for _, u in signals[:n_rb]] + [ROTOR_SPEED_SCALE_RAD_S] * n_act
    )
    steps = _steps(point, scales, relative_step)

    def rigid(batch: np.ndarray) -> np.ndarray:
        loads = total_loads(veh, batch, np.zeros((batch.shape[0], veh.n_rotors)))
        return rigid_body_derivative(veh, batch, loads.force_n, loads.moment_nm)

    jac = jacobians(rigid, point, steps)
    return LinearModel(
        name=f"{aircraft.name} bare airframe at {result.condition.speed_m_s:g} m/s",
        A=jac[:, :n_rb],
        B=jac[:, n_rb:],
        C=np.eye(n_rb),
        D=np.zeros((n_rb, n_act)),
        states=tuple(Signal(n, u) for n, u in signals[:n_rb]),
        inputs=tuple(Signal(n, u) for n, u in signals[n_rb:]),
        outputs=tuple(Signal(n, u) for n, u in signals[:n_rb]),
        notes=_notes(result, relative_step) + "; rotor speeds as inputs",
    )


def linearize_actuators(aircraft: Aircraft) -> LinearModel:
    """First-order motors: rotor-speed commands to rotor speeds [rad/s]."""
    veh = build_vehicle(aircraft)
    tau = np.concatenate([veh.motor_time_constant_s[0], veh.pusher_time_constant_s])
    names = [*veh.rotor_names, *veh.pusher_names]
    return LinearModel(
        name=f"{aircraft.name} motors",
        A=np.diag(-1.0 / tau),
        B=np.diag(1.0 / tau),
        C=np.eye(tau.size),
        D=np.zeros((tau.size, tau.size)),
        states=tuple(Signal(f"omega_{n}", "rad/s") for n in names),
        inputs=tuple(Signal(f"omega_cmd_{n}", "rad/s") for n in names),
        outputs=tuple(Signal(f"omega_{n}", "rad/s") for n in names),
        notes="first-order motor lags; rate limits and saturation are not linear",
    )


def speed_schedule(
    aircraft: Aircraft,
    speeds_m_s: Sequence[float],
    *,
    interference: bool | None = None,
    altitude_m: float = 0.0,
) -> list[tuple[float, LinearModel]]:
    """Closed-loop linear models versus airspeed (each at its own trim)."""
    return [
        (
            float(v),
            linearize_closed_loop(
                aircraft,
                trim(
                    aircraft,
                    TrimCondition(
                        speed_m_s=float(v), altitude_m=altitude_m, interference=interference
                    ),
                ),
            ),
        )
        for v in speeds_m_s
    ]
