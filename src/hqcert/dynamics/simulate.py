"""Simulation of the augmented aircraft from a trim point, batched over samples.

The batched fixed-step RK4 of :mod:`hqcert.dynamics.integrate` is the production path; the
``solve_ivp`` reference (zero delays only) checks it. Results come as a tidy
:class:`pandas.DataFrame` or as :class:`control.TimeResponseData`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import control
import numpy as np
import pandas as pd

from hqcert.dynamics.closed_loop import PILOT_INPUTS, ClosedLoopVehicle
from hqcert.dynamics.integrate import TimeHistory, simulate_rk4, simulate_solve_ivp
from hqcert.dynamics.trim import TrimResult, closed_loop_at
from hqcert.dynamics.vehicle import climb_rate_m_s, total_loads
from hqcert.errors import InputError
from hqcert.model.load import Aircraft


def pilot_inputs(t_s: np.ndarray, **signals: np.ndarray) -> np.ndarray:
    """Stack named pilot-input histories (deviations from trim) into (n_t, 5).

    Parameters
    ----------
    t_s : (n_t,)
        Time grid [s].
    **signals
        Any of ``d_lon, d_lat, d_ped, d_col`` [% stick] and ``d_push`` [% throttle], each of
        shape (n_t,); missing ones are zero.
    """
    unknown = sorted(set(signals) - set(PILOT_INPUTS))
    if unknown:
        raise InputError(f"unknown pilot inputs {unknown}; known: {', '.join(PILOT_INPUTS)}")
    out = np.zeros((len(t_s), len(PILOT_INPUTS)))
    for name, values in signals.items():
        values = np.asarray(values, dtype=float)
        if values.shape != (len(t_s),):
            raise InputError(f"pilot input {name} has shape {values.shape}, expected ({len(t_s)},)")
        out[:, PILOT_INPUTS.index(name)] = values
    return out


@dataclass(frozen=True)
class Simulation:
    """A simulated batch and what produced it."""

    system: ClosedLoopVehicle
    trim: TrimResult
    history: TimeHistory

    @property
    def settings(self) -> dict:
        return self.history.settings.to_dict()

    def _derived(self, sample: int) -> dict[str, np.ndarray]:
        system, veh = self.system, self.system.vehicle
        x = self.history.x[sample]
        u = self.history.u[sample]
        w = self.history.w[sample]
        omega_cmd, _ = system.actuator_commands(x, u, w)
        omega = x[:, veh.rotor_slice]
        omega_dot = np.clip(
            (omega_cmd - omega) / veh.motor_time_constant_s[:1],
            -veh.omega_rate_max_rad_s2,
            veh.omega_rate_max_rad_s2,
        )
        wind = getattr(system, "wind", None)
        air = None
        if wind is not None:
            air = wind.for_sample(sample).air_motion(self.history.t_s, x[:, : system.n_vehicle])
        loads = total_loads(_single(veh), x[:, : system.n_vehicle], omega_dot, air)
        out = {
            "h_dot_m_s": climb_rate_m_s(x),
            "alpha_deg": np.degrees(loads.alpha_rad),
            "airspeed_m_s": loads.airspeed_m_s,
        }
        for i, axis in enumerate("xyz"):
            out[f"force_{axis}_n"] = loads.force_n[:, i]
            out[f"moment_{axis}_nm"] = loads.moment_nm[:, i]
        for i, name in enumerate(veh.rotor_names):
            out[f"rpm_{name}"] = omega[:, i] * 30.0 / np.pi
            out[f"throttle_{name}_pct"] = 100.0 * omega[:, i] / veh.omega_max_rad_s[i]
            out[f"thrust_{name}_n"] = loads.rotor_thrust_n[:, i]
        return out

    def dataframe(self, sample: int = 0) -> pd.DataFrame:
        """Tidy table of one sample: time, states, pilot inputs, attitudes in degrees, rotor
        RPM, throttle and thrust, total forces and moments."""
        names = [n for n, _ in self.system.state_signals()]
        frame = pd.DataFrame(self.history.x[sample], columns=names)
        frame.insert(0, "time_s", self.history.t_s)
        for i, name in enumerate(PILOT_INPUTS):
            frame[name] = self.history.u[sample][:, i]
        for angle in ("phi", "theta", "psi"):
            frame[f"{angle}_deg"] = np.degrees(frame[angle])
        for key, values in self._derived(sample).items():
            frame[key] = values
        return frame

    def time_response(self, sample: int = 0) -> control.TimeResponseData:
        """The sample as ``control.TimeResponseData`` (outputs = states)."""
        x = self.history.x[sample].T
        names = [n for n, _ in self.system.state_signals()]
        return control.TimeResponseData(
            self.history.t_s,
            x,
            x,
            self.history.u[sample].T,
            output_labels=names,
            state_labels=names,
            input_labels=list(PILOT_INPUTS),
            title=self.system.vehicle.name,
        )


def _single(vehicle):
    """The vehicle with the per-sample parameters of its first sample (for derived outputs)."""
    return vehicle.rows(slice(0, 1))


def simulate(
    aircraft: Aircraft,
    result: TrimResult,
    t_s: np.ndarray,
    pilot: np.ndarray | Mapping[str, np.ndarray],
    *,
    n_samples: int = 1,
    system: ClosedLoopVehicle | None = None,
    method: str = "rk4",
    rtol: float = 1e-10,
    atol: float = 1e-12,
    wind=None,
    n_steps: np.ndarray | None = None,
) -> Simulation:
    """Fly pilot inputs from a trim point.

    Parameters
    ----------
    aircraft : Aircraft
        The model.
    result : TrimResult
        The trim point flown from.
    t_s : (n_t,)
        Uniform time grid [s]; its step is the RK4 step.
    pilot : array (n_t, 5) or (n_samples, n_t, 5), or mapping name -> (n_t,)
        Pilot-input deviations from trim (see :func:`pilot_inputs`).
    n_samples : int
        Batch size when ``system`` is not given.
    system : ClosedLoopVehicle, optional
        A closed loop with per-sample parameters (Monte Carlo); default the nominal one.
    method : {"rk4", "solve_ivp"}
        Batched RK4, or the solve_ivp reference (per sample, zero delays only).
    rtol, atol : float
        Tolerances of the solve_ivp reference.
    wind : Wind, optional
        Air-mass motion (:mod:`hqcert.dynamics.wind`: steady wind, turbulence or gust records,
        batched per sample) for the nominal closed loop; give a ``system`` its own wind instead.
    n_steps : (n_samples,) int, optional
        RK4 steps of each sample (records of different lengths in one batch; see
        :func:`~hqcert.dynamics.integrate.simulate_rk4`).
    """
    t_s = np.asarray(t_s, dtype=float)
    if isinstance(pilot, Mapping):
        pilot = pilot_inputs(t_s, **pilot)
    if wind is not None and system is not None:
        raise InputError("give the wind to the ClosedLoopVehicle passed as system, not to simulate")
    system = system or closed_loop_at(aircraft, result, n_samples=n_samples, wind=wind)
    n = system.vehicle.n_samples
    x0 = system.initial_state(n)
    z0 = system.initial_delay_history(n)
    if method == "rk4":
        history = simulate_rk4(system, x0, z0, t_s, np.asarray(pilot, dtype=float), n_steps=n_steps)
    elif method == "solve_ivp":
        if n_steps is not None:
            raise InputError("n_steps is an option of the rk4 method only")
        history = simulate_solve_ivp(
            system, x0, z0, t_s, np.asarray(pilot, dtype=float), rtol=rtol, atol=atol
        )
    else:
        raise InputError(f"unknown method {method!r}; use 'rk4' or 'solve_ivp'")
    return Simulation(system, result, history)
