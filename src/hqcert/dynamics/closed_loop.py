"""The augmented aircraft: vehicle + control laws + mixer + motors, with delay lines open.

Pilot inputs (``PILOT_INPUTS``, % of stick travel, deviations from the trim stick) drive the
control laws of :mod:`hqcert.dynamics.control_laws` (the same linear laws the linear models
use); their virtual commands, added to the trim commands, go through the computation delay to
the mixer, which allocates rotor thrusts with saturation priority (collective, then roll and
pitch together, then yaw), converts them to rotor-speed commands through the static thrust curve
and clips them to the motor limits. The pusher command is open loop.

Delay channels: the six sensed signals (deviations from trim) through the sensor delay, the four
virtual commands through the computation delay. :class:`ClosedLoopVehicle` implements the
:class:`~hqcert.dynamics.integrate.DelayedSystem` protocol.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass

import numpy as np

from hqcert.dynamics.control_laws import COMMANDS, SENSED, control_law_system
from hqcert.dynamics.rows import rows_times
from hqcert.dynamics.vehicle import (
    STATE_INDEX,
    Vehicle,
    climb_rate_m_s,
    rigid_body_derivative,
    total_loads,
)
from hqcert.model.aircraft import ControlLaws

PILOT_INPUTS = ("d_lon", "d_lat", "d_ped", "d_col", "d_push")
PILOT_UNITS = ("% stick", "% stick", "% stick", "% stick", "% pusher throttle")
#: State indices of the sensed signals but the climb rate (which is computed).
_SENSED_STATES = [STATE_INDEX[name] for name in SENSED[:-1]]


def sensed_signals(x: np.ndarray) -> np.ndarray:
    """The sensed signals theta, q, phi, p, r, h_dot of states (n_s, n) [rad, rad/s, m/s]."""
    return np.column_stack([x[:, _SENSED_STATES], climb_rate_m_s(x)])


def allocate(vehicle: Vehicle, virtual: np.ndarray) -> np.ndarray:
    """Rotor thrust commands (n_s, n_r) [N] from virtual commands (n_s, 4), within the limits.

    Priority when a rotor would leave its thrust range: the collective part is kept (clipped
    per rotor if it alone is out of range), the roll and pitch part is scaled by the largest
    common factor in [0, 1] that fits, then the yaw part likewise. A rotor whose motor is off
    gets zero thrust and does not limit the others.
    """
    alloc = vehicle.allocation
    t_min, t_max = vehicle.thrust_limits_n
    base = np.minimum(np.maximum(virtual[:, :1] * alloc[:, 0], t_min), t_max)
    for part in (rows_times(virtual[:, 1:3], alloc[:, 1:3]), virtual[:, 3:4] * alloc[:, 3]):
        part = np.where(vehicle.rotor_stopped, 0.0, part)  # a motor that is off takes no share
        base = base + _largest_fit(base, part, t_min, t_max)[:, None] * part
    return np.minimum(np.maximum(base, t_min), t_max)


def _largest_fit(base, part, low, high) -> np.ndarray:
    """Largest k in [0, 1] per sample with low <= base + k part <= high for every rotor."""
    room = np.full(part.shape, np.inf)
    np.divide(high - base, part, out=room, where=part > 0)
    np.divide(low - base, part, out=room, where=part < 0)
    return np.minimum(np.maximum(room.min(axis=1), 0.0), 1.0)


@dataclass(frozen=True)
class TrimPoint:
    """What the closed loop holds: the trim state and the trim commands.

    Attributes
    ----------
    x_vehicle : (n_vehicle_states,) trim state of the vehicle
    virtual_n_nm : (4,) trim virtual commands [thrust N, roll N m, pitch N m, yaw N m]
    pusher_omega_rad_s : (n_p,) trim pusher speeds
    """

    x_vehicle: np.ndarray
    virtual_n_nm: np.ndarray
    pusher_omega_rad_s: np.ndarray

    @property
    def sensed(self) -> np.ndarray:
        return sensed_signals(self.x_vehicle[None])[0]


class ClosedLoopVehicle:
    """The augmented aircraft as a batched system with open delay lines.

    Parameters
    ----------
    vehicle : Vehicle
        Vehicle data (its sample axis sets the batch of per-sample parameters).
    laws : ControlLaws
        The flight control laws of the model file (scheduled gains taken at the trim airspeed).
    trim : TrimPoint
        Trim state and commands the laws regulate about.
    wind : Wind, optional
        Air-mass motion (:mod:`hqcert.dynamics.wind`) seen by the rotors and surfaces; None for
        calm air.
    """

    def __init__(self, vehicle: Vehicle, laws: ControlLaws, trim: TrimPoint, *, wind=None):
        self.vehicle = vehicle
        # gain scheduling: the gains of the trim's airspeed (calm-air trim: |V| of the state)
        laws = laws.at_speed(float(np.linalg.norm(trim.x_vehicle[0:3])))
        self.laws = laws
        self.trim = trim
        system = control_law_system(laws)
        self._a_k, self._b_k = np.asarray(system.A), np.asarray(system.B)
        self._c_k, self._d_k = np.asarray(system.C), np.asarray(system.D)
        self.controller_states = tuple(system.state_labels)
        self.n_vehicle = vehicle.n_states
        self.n_states = self.n_vehicle + self._a_k.shape[0]
        self.n_inputs = len(PILOT_INPUTS)
        self.n_delays = len(SENSED) + len(COMMANDS)
        self.delays_s = np.array(
            [laws.sensor_delay_s] * len(SENSED) + [laws.computation_delay_s] * len(COMMANDS)
        )
        self._sensed0 = trim.sensed
        self.wind = wind

    def rows(self, index: np.ndarray) -> ClosedLoopVehicle | None:
        """The closed loop of the samples ``index``: their parameters and their wind; None when
        the wind cannot be split by sample (see :func:`~hqcert.dynamics.integrate.simulate_rk4`,
        which lets records that end early leave the batch)."""
        wind = self.wind
        if wind is not None:
            split = getattr(wind, "rows", None)
            if split is None:
                return None
            wind = split(index)
        out = copy.copy(self)
        out.vehicle = self.vehicle.rows(index)
        out.wind = wind
        return out

    # --------------------------------------------------------------- signals
    def state_signals(self) -> list[tuple[str, str]]:
        return [*self.vehicle.state_signals(), *((n, "-") for n in self.controller_states)]

    def initial_state(self, n_samples: int) -> np.ndarray:
        """Trim state with zero controller states, (n_samples, n_states)."""
        x = np.zeros((n_samples, self.n_states))
        x[:, : self.n_vehicle] = self.trim.x_vehicle
        return x

    def initial_delay_history(self, n_samples: int) -> np.ndarray:
        """Delay-line contents at trim: zero deviations and zero command increments."""
        return np.zeros((n_samples, self.n_delays))

    # ------------------------------------------------------------ the system
    def _controller_inputs(self, u: np.ndarray, w: np.ndarray) -> np.ndarray:
        return np.concatenate([u[:, :4], w[:, : len(SENSED)]], axis=1)

    def delay_inputs(self, t: float, x: np.ndarray, u: np.ndarray, w: np.ndarray) -> np.ndarray:
        """Signals entering the delay lines: sensed deviations and controller commands."""
        sensed = sensed_signals(x[:, : self.n_vehicle]) - self._sensed0
        xk = x[:, self.n_vehicle :]
        commands = rows_times(xk, self._c_k) + rows_times(self._controller_inputs(u, w), self._d_k)
        return np.concatenate([sensed, commands], axis=1)

    def actuator_commands(self, x: np.ndarray, u: np.ndarray, w: np.ndarray):
        """Rotor-speed and pusher-speed commands (n_s, n_r), (n_s, n_p) [rad/s]."""
        veh = self.vehicle
        virtual = self.trim.virtual_n_nm + w[:, len(SENSED) :]
        thrust = allocate(veh, virtual)
        low, high = veh.omega_limits_rad_s()
        omega_cmd = np.minimum(np.maximum(np.sqrt(thrust / veh.thrust_constant_n_s2), low), high)
        push = self.trim.pusher_omega_rad_s + u[:, 4:5] / 100.0 * veh.pusher_omega_max_rad_s
        push_cmd = np.minimum(np.maximum(push, 0.0), veh.pusher_omega_max_rad_s)
        return omega_cmd, push_cmd

    def derivative(self, t: float, x: np.ndarray, u: np.ndarray, w: np.ndarray) -> np.ndarray:
        """State derivative of the batch (n_s, n_states)."""
        veh = self.vehicle
        xv = x[:, : self.n_vehicle]
        xk = x[:, self.n_vehicle :]
        xk_dot = rows_times(xk, self._a_k) + rows_times(self._controller_inputs(u, w), self._b_k)
        omega_cmd, push_cmd = self.actuator_commands(x, u, w)
        omega = xv[:, veh.rotor_slice]
        rate_max = veh.omega_rate_max_rad_s2
        omega_dot = np.minimum(
            np.maximum((omega_cmd - omega) / veh.motor_time_constant_s, -rate_max), rate_max
        )
        push_dot = (push_cmd - xv[:, veh.pusher_slice]) / veh.pusher_time_constant_s
        air = None if self.wind is None else self.wind.air_motion(t, xv)
        loads = total_loads(veh, xv, omega_dot, air)
        rigid = rigid_body_derivative(veh, xv, loads.force_n, loads.moment_nm)
        return np.concatenate([rigid, omega_dot, push_dot, xk_dot], axis=1)
