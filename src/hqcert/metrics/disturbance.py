"""Metrics under disturbance: disturbance rejection, excursions and control margin.

Disturbance-rejection bandwidth and peak (after Berger, Ivler, Berrios, Tischler and Miller,
"Disturbance Rejection Handling Qualities Criteria for Rotorcraft", AHS 72nd Forum, 2016, the
basis of the ADS-33 disturbance-rejection criteria): a disturbance ``d`` added to the attitude at
the aircraft's output, the feedback sees ``θ + d``; the *disturbance response* is the sensitivity
function of the attitude loop

.. code-block:: text

    S(jω) = (θ + d) / d = 1 / (1 + L(jω))           (single loop, loop transfer L)

* DRB, disturbance-rejection bandwidth: the lowest frequency where ``|S|`` rises through −3 dB;
* DRP, disturbance-rejection peak: the largest ``|S|`` [dB] (and where).

For a closed-loop :class:`~hqcert.model.linear.LinearModel` (as from
:func:`~hqcert.dynamics.linearize.linearize_closed_loop`) the disturbance is injected in the
sensed signals before the sensor delay, on the attitude and, consistently, its derivative on the
rate (a disturbance of the attitude is one of its rate too), with every other loop closed and
every delay exact. No DRB/DRP boundaries are encoded: the published ADS-33 values were not
checked, so the results carry no Level.

Time-domain metrics from simulated records (batched over samples): RMS and peak excursions of
attitude, rates and position from the trim, and the control margin (fraction of time any rotor's
speed command sits at a limit, smallest speed headroom).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import control
import numpy as np
from scipy.optimize import brentq, minimize_scalar

from hqcert.axes import AXES
from hqcert.dynamics.vehicle import STATE_INDEX
from hqcert.errors import InputError
from hqcert.metrics.batch import closed_loop_poles
from hqcert.metrics.stability import UNSTABLE_TEXT, unstable_poles
from hqcert.model.linear import LinearModel
from hqcert.validation import finite_float

DRB_LEVEL_DB = -3.0
AXIS_CHANNELS = {
    axis: (f"sensor:{AXES[axis].attitude}", f"sensor:{AXES[axis].rate}")
    for axis in ("pitch", "roll")
}
"""Sensed attitude and rate delay channels of each attitude loop."""
CRITERIA_NOTE = (
    "no DRB/DRP boundary encoded: the published ADS-33 values were not verified, so no Level "
    "is given"
)
_LIMIT_RTOL = 1e-9


# ----------------------------------------------------------------------------- DRB / DRP
@dataclass(frozen=True, eq=False)
class DisturbanceRejection:
    """Disturbance-rejection bandwidth and peak of one loop.

    Attributes
    ----------
    drb_rad_s : float or None
        Lowest frequency where ``|S|`` rises through ``level_db`` [rad/s].
    drp_db : float or None
        Largest ``|S|`` on the band [dB]; None for an unstable closed loop.
    drp_frequency_rad_s : float or None
        Where it occurs [rad/s].
    drp_at_band_edge : bool
        True when the largest value is at the top of the band (no interior peak, e.g. a loop
        whose ``|S|`` rises monotonically to 0 dB).
    reason : str or None
        Why ``drb_rad_s`` (or ``drp_db``) is undefined.
    level_db : float
        The DRB level (−3 dB).
    band_rad_s : tuple of float
    omega_rad_s, gain_db : numpy.ndarray
        The grid and ``|S|`` on it [dB].
    criteria_note : str
        Why no Level is given.
    """

    drb_rad_s: float | None
    drp_db: float | None
    drp_frequency_rad_s: float | None
    drp_at_band_edge: bool
    reason: str | None
    level_db: float
    band_rad_s: tuple[float, float]
    omega_rad_s: np.ndarray
    gain_db: np.ndarray
    criteria_note: str = CRITERIA_NOTE

    def to_dict(self) -> dict:
        """Scalar results (no grid arrays)."""
        return {
            "drb_rad_s": self.drb_rad_s,
            "drp_db": self.drp_db,
            "drp_frequency_rad_s": self.drp_frequency_rad_s,
            "drp_at_band_edge": self.drp_at_band_edge,
            "reason": self.reason,
            "level_db": self.level_db,
            "band_rad_s": list(self.band_rad_s),
            "criteria_note": self.criteria_note,
        }


def _as_callable(response, delay_s: float):
    if isinstance(response, control.TransferFunction | control.StateSpace):
        if response.ninputs != 1 or response.noutputs != 1:
            raise InputError("system must be SISO", field="response")
        if control.isdtime(response, strict=True):
            raise InputError("system must be continuous-time", field="response")
        system = response

        def base(omega):
            return np.asarray(system(1j * omega), dtype=complex).reshape(omega.shape)

    elif callable(response) and not isinstance(response, control.LTI):
        base = response
    else:
        raise InputError(
            "response must be a callable omega_rad_s -> complex array, a control.TransferFunction"
            f" or a control.StateSpace, got {type(response).__name__}",
            field="response",
        )
    if not delay_s:
        return base
    return lambda omega: np.asarray(base(omega), dtype=complex) * np.exp(-1j * omega * delay_s)


def disturbance_rejection(
    response,
    *,
    loop: bool = False,
    delay_s: float = 0.0,
    band_rad_s=(0.01, 100.0),
    n_grid: int = 2000,
    level_db: float = DRB_LEVEL_DB,
) -> DisturbanceRejection:
    """DRB and DRP of a sensitivity function (or of the loop that gives it).

    Parameters
    ----------
    response : callable or control.TransferFunction or control.StateSpace
        ``S(jω)`` as a vectorised ``response(omega_rad_s) -> complex array``, or a SISO
        continuous-time system; with ``loop=True`` the loop transfer ``L`` instead
        (``S = 1 / (1 + L)``, negative feedback).
    loop : bool
        ``response`` is the loop transfer.
    delay_s : float
        Pure delay on ``response`` [s], exact (``e^{-jωτ}``); with ``loop=True`` it delays the
        loop.
    band_rad_s : (float, float)
        Search band [rad/s].
    n_grid : int
        Log-spaced grid points.
    level_db : float
        DRB level [dB].

    Raises
    ------
    InputError
        Bad band, grid, delay or response (non-finite or of the wrong shape).
    """
    delay = finite_float(delay_s, "delay_s")
    if delay < 0.0:
        raise InputError("must be >= 0", field="delay_s")
    try:
        low, high = (finite_float(v, "band_rad_s") for v in band_rad_s)
    except (TypeError, ValueError):
        raise InputError("must be a pair (omega_min, omega_max)", field="band_rad_s") from None
    if not 0.0 < low < high:
        raise InputError("must satisfy 0 < omega_min < omega_max", field="band_rad_s")
    if isinstance(n_grid, bool) or not isinstance(n_grid, int | np.integer) or n_grid < 3:
        raise InputError("must be an integer >= 3", field="n_grid")
    level = finite_float(level_db, "level_db")
    inner = _as_callable(response, delay)
    if loop:

        def sensitivity(omega):
            return 1.0 / (1.0 + np.asarray(inner(omega), dtype=complex))
    else:
        sensitivity = inner

    def gain_db(omega):
        omega = np.atleast_1d(np.asarray(omega, dtype=float))
        values = np.asarray(sensitivity(omega), dtype=complex)
        if values.shape != omega.shape:
            raise InputError(
                f"response returned shape {values.shape} for {omega.shape} frequencies",
                field="response",
            )
        if not np.all(np.isfinite(values)):
            raise InputError("response must be finite in the band", field="response")
        with np.errstate(divide="ignore"):
            return 20.0 * np.log10(np.abs(values))

    omega = np.geomspace(low, high, int(n_grid))
    gain = gain_db(omega)
    above = gain >= level
    reason = None
    drb = None
    if above[0]:
        reason = (
            f"|S| is already at or above {level:g} dB at the bottom of the band ({low:g} rad/s): "
            "DRB below the band"
        )
    elif not above.any():
        reason = f"|S| stays below {level:g} dB up to {high:g} rad/s: DRB above the band"
    else:
        i = int(np.argmax(above))
        drb = float(
            brentq(lambda w: float(gain_db(w)[0]) - level, omega[i - 1], omega[i], xtol=1e-14)
        )
    k = int(np.nanargmax(gain))
    at_edge = k == omega.size - 1
    if 0 < k < omega.size - 1:
        peak = minimize_scalar(
            lambda lw: -float(gain_db(math.exp(lw))[0]),
            bounds=(math.log(omega[k - 1]), math.log(omega[k + 1])),
            method="bounded",
            options={"xatol": 1e-12},
        )
        drp_w, drp = math.exp(peak.x), -float(peak.fun)
        if drp < gain[k]:
            drp_w, drp = float(omega[k]), float(gain[k])
    else:
        drp_w, drp = float(omega[k]), float(gain[k])
    return DisturbanceRejection(
        drb_rad_s=drb,
        drp_db=float(drp),
        drp_frequency_rad_s=float(drp_w),
        drp_at_band_edge=bool(at_edge),
        reason=reason,
        level_db=level,
        band_rad_s=(low, high),
        omega_rad_s=omega,
        gain_db=gain,
    )


def sensor_sensitivity(model: LinearModel, attitude: str, rate: str | None = None):
    """Output sensitivity of a loop of a closed-loop model, broken at a sensed signal.

    A disturbance ``d`` is added to the signal entering the delay channel ``attitude`` (and
    ``jω d`` to the channel ``rate``, when given); the response is that signal plus ``d``. With
    the delay channels ``w = Δ z_in``, ``z = P22 w`` and ``z_in = z + e d``:
    ``S = 1 + e_att' P22 (I - Δ P22)^-1 Δ e`` (all delays exact).

    Parameters
    ----------
    model : LinearModel
        Closed-loop model with internal delay channels (e.g. ``sensor:theta``).
    attitude, rate : str
        Names of the internal delays of the attitude and rate signals.

    Returns
    -------
    callable
        ``S(omega_rad_s) -> complex array``.
    """
    names = [d.name for d in model.internal_delays]
    for name in (attitude, rate):
        if name is not None and name not in names:
            raise InputError(
                f"unknown internal delay {name!r}; available: {', '.join(names)}",
                field="internal_delays",
            )
    p, m, k = len(model.outputs), len(model.inputs), len(names)
    a, b2, c2, d22 = model.A, model.B[:, m:], model.C[p:], model.D[p:, m:]
    tau = np.array([d.delay_s for d in model.internal_delays])
    i_att = names.index(attitude)
    i_rate = None if rate is None else names.index(rate)
    n = a.shape[0]

    def sensitivity(omega_rad_s):
        omega = np.atleast_1d(np.asarray(omega_rad_s, dtype=float))
        resolvent = 1j * omega[:, None, None] * np.eye(n)[None] - a[None]
        p22 = c2[None] @ np.linalg.solve(resolvent, np.broadcast_to(b2, (omega.size, *b2.shape)))
        p22 = p22 + d22
        delay = np.exp(-1j * omega[:, None] * tau[None, :])  # (n_w, k)
        e = np.zeros((omega.size, k), dtype=complex)
        e[:, i_att] = 1.0
        if i_rate is not None:
            e[:, i_rate] = 1j * omega
        loop = np.eye(k)[None] - delay[:, :, None] * p22
        w = np.linalg.solve(loop, (delay * e)[..., None])[..., 0]
        return 1.0 + np.einsum("wj,wj->w", p22[:, i_att, :], w)

    return sensitivity


def attitude_disturbance_rejection(
    model: LinearModel,
    axis: str,
    *,
    check_stability: bool = True,
    pade_order: int = 3,
    **options,
) -> DisturbanceRejection:
    """DRB and DRP of the pitch or roll attitude loop of a closed-loop model.

    The sensitivity is meaningful only for a stable closed loop: with ``check_stability`` the
    rule of :mod:`hqcert.metrics.stability` is applied first to the eigenvalues of the model
    Padé-closed at ``pade_order``, and for an unstable loop DRB and DRP are None with the
    reason. ``options`` are passed to :func:`disturbance_rejection` (``band_rad_s``,
    ``n_grid``).
    """
    if axis not in AXIS_CHANNELS:
        raise InputError(f"axis must be one of {tuple(AXIS_CHANNELS)}, got {axis!r}", field="axis")
    result = disturbance_rejection(sensor_sensitivity(model, *AXIS_CHANNELS[axis]), **options)
    if check_stability and model.A.shape[0]:
        poles = closed_loop_poles(model, pade_order)
        worst = poles[np.argmax(poles.real)]
        if unstable_poles(worst):
            return dataclasses.replace(
                result,
                drb_rad_s=None,
                drp_db=None,
                drp_frequency_rad_s=None,
                drp_at_band_edge=False,
                reason=(
                    f"{UNSTABLE_TEXT} (pole {worst.real:.4g} {worst.imag:+.4g}j 1/s): the "
                    "disturbance response has no steady-state meaning; DRB and DRP undefined"
                ),
            )
    return result


# ----------------------------------------------------------------------------- records
def _per_sample(values: np.ndarray) -> list:
    return [float(v) for v in np.atleast_1d(values)]


@dataclass(frozen=True, eq=False)
class ExcursionStatistics:
    """RMS and peak deviations from the trim over a window, per sample (arrays (n_samples,)).

    RMS values are about the trim (not about the record's mean). Horizontal position is the
    distance from the trim position; height is positive above it.
    """

    start_s: float
    end_s: float
    rms_phi_deg: np.ndarray
    rms_theta_deg: np.ndarray
    rms_psi_deg: np.ndarray
    peak_phi_deg: np.ndarray
    peak_theta_deg: np.ndarray
    peak_psi_deg: np.ndarray
    rms_p_deg_s: np.ndarray
    rms_q_deg_s: np.ndarray
    rms_r_deg_s: np.ndarray
    peak_p_deg_s: np.ndarray
    peak_q_deg_s: np.ndarray
    peak_r_deg_s: np.ndarray
    rms_horizontal_m: np.ndarray
    peak_horizontal_m: np.ndarray
    rms_height_m: np.ndarray
    peak_height_m: np.ndarray
    criteria_note: str = "no public criterion boundary for these excursions is encoded"

    def to_dict(self) -> dict:
        out = {}
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            out[f.name] = _per_sample(value) if isinstance(value, np.ndarray) else value
        return out


def _window(t_s: np.ndarray, start_s: float | None, end_s: float | None) -> np.ndarray:
    t = np.asarray(t_s, dtype=float)
    start = t[0] if start_s is None else finite_float(start_s, "start_s")
    end = t[-1] if end_s is None else finite_float(end_s, "end_s")
    keep = (t >= start - 1e-9) & (t <= end + 1e-9)
    if keep.sum() < 2:
        raise InputError(
            f"window {start:g} to {end:g} s holds fewer than 2 samples", field="start_s"
        )
    return keep


def excursion_statistics(
    t_s: np.ndarray,
    x: np.ndarray,
    reference: np.ndarray,
    *,
    start_s: float | None = None,
    end_s: float | None = None,
) -> ExcursionStatistics:
    """Attitude, rate and position excursions of simulated records.

    Parameters
    ----------
    t_s : (n_t,)
        Time grid [s].
    x : (n_samples, n_t, n_states) or (n_t, n_states)
        States in the vehicle layout (u v w p q r phi theta psi x_n y_e z_d ...).
    reference : (n_states,) or (n_samples, n_states)
        The trim state the deviations are taken from.
    start_s, end_s : float, optional
        Window [s]; default the whole record.
    """
    x = np.asarray(x, dtype=float)
    if x.ndim == 2:
        x = x[None]
    if x.ndim != 3 or x.shape[1] != np.size(t_s) or x.shape[2] < 12:
        raise InputError(
            f"x has shape {x.shape}, expected (n_samples, {np.size(t_s)}, >= 12)", field="x"
        )
    ref = np.asarray(reference, dtype=float)
    ref = np.broadcast_to(ref[..., :12], (x.shape[0], 12))
    keep = _window(t_s, start_s, end_s)
    t = np.asarray(t_s, dtype=float)[keep]
    dev = x[:, keep, :12] - ref[:, None, :]

    def rms(v):
        return np.sqrt(np.mean(v**2, axis=1))

    def peak(v):
        return np.max(np.abs(v), axis=1)

    att = np.degrees(dev[..., [STATE_INDEX[s] for s in ("phi", "theta", "psi")]])
    rates = np.degrees(dev[..., [STATE_INDEX[s] for s in ("p", "q", "r")]])
    horizontal = np.hypot(dev[..., STATE_INDEX["x_n"]], dev[..., STATE_INDEX["y_e"]])
    height = -dev[..., STATE_INDEX["z_d"]]
    return ExcursionStatistics(
        start_s=float(t[0]),
        end_s=float(t[-1]),
        rms_phi_deg=rms(att[..., 0]),
        rms_theta_deg=rms(att[..., 1]),
        rms_psi_deg=rms(att[..., 2]),
        peak_phi_deg=peak(att[..., 0]),
        peak_theta_deg=peak(att[..., 1]),
        peak_psi_deg=peak(att[..., 2]),
        rms_p_deg_s=rms(rates[..., 0]),
        rms_q_deg_s=rms(rates[..., 1]),
        rms_r_deg_s=rms(rates[..., 2]),
        peak_p_deg_s=peak(rates[..., 0]),
        peak_q_deg_s=peak(rates[..., 1]),
        peak_r_deg_s=peak(rates[..., 2]),
        rms_horizontal_m=rms(horizontal),
        peak_horizontal_m=peak(horizontal),
        rms_height_m=rms(height),
        peak_height_m=peak(height),
    )


@dataclass(frozen=True, eq=False)
class ControlMargin:
    """How close the rotors come to their limits, per sample (arrays (n_samples,)).

    Attributes
    ----------
    saturation_fraction : numpy.ndarray
        Fraction of the time samples at which any rotor's speed command is at ``omega_min`` or
        ``omega_max`` [-].
    min_headroom_pct : numpy.ndarray
        Smallest ``100 (omega_max - omega) / omega_max`` over time and rotors [%].
    min_floor_margin_pct : numpy.ndarray
        Smallest ``100 (omega - omega_min) / omega_max`` [%].
    limiting_rotor : tuple of str
        Per sample, the rotor with the smallest headroom.
    """

    start_s: float
    end_s: float
    saturation_fraction: np.ndarray
    min_headroom_pct: np.ndarray
    min_floor_margin_pct: np.ndarray
    limiting_rotor: tuple[str, ...]

    def to_dict(self) -> dict:
        return {
            "start_s": self.start_s,
            "end_s": self.end_s,
            "saturation_fraction": _per_sample(self.saturation_fraction),
            "min_headroom_pct": _per_sample(self.min_headroom_pct),
            "min_floor_margin_pct": _per_sample(self.min_floor_margin_pct),
            "limiting_rotor": list(self.limiting_rotor),
        }


def control_margin(
    t_s: np.ndarray,
    omega_rad_s: np.ndarray,
    omega_cmd_rad_s: np.ndarray,
    omega_min_rad_s: np.ndarray,
    omega_max_rad_s: np.ndarray,
    *,
    rotor_names=None,
    start_s: float | None = None,
    end_s: float | None = None,
) -> ControlMargin:
    """Control margin of rotor-speed records.

    Parameters
    ----------
    t_s : (n_t,)
        Time grid [s].
    omega_rad_s, omega_cmd_rad_s : (n_samples, n_t, n_r)
        Rotor speeds and speed commands (after the mixer's clipping) [rad/s].
    omega_min_rad_s, omega_max_rad_s : (n_r,)
        Speed limits [rad/s].
    rotor_names : sequence of str, optional
    start_s, end_s : float, optional
        Window [s].
    """
    omega = np.asarray(omega_rad_s, dtype=float)
    command = np.asarray(omega_cmd_rad_s, dtype=float)
    if omega.ndim != 3 or command.shape != omega.shape:
        raise InputError(
            f"omega and its command must share a shape (n_samples, n_t, n_r), got {omega.shape} "
            f"and {command.shape}",
            field="omega_rad_s",
        )
    low = np.asarray(omega_min_rad_s, dtype=float)
    high = np.asarray(omega_max_rad_s, dtype=float)
    keep = _window(t_s, start_s, end_s)
    t = np.asarray(t_s, dtype=float)[keep]
    omega, command = omega[:, keep], command[:, keep]
    at_limit = (np.abs(command - high) <= _LIMIT_RTOL * high) | (
        np.abs(command - low) <= _LIMIT_RTOL * high
    )
    headroom = 100.0 * (high - omega) / high
    floor = 100.0 * (omega - low) / high
    names = rotor_names or [f"rotor_{i}" for i in range(omega.shape[2])]
    worst = np.argmin(headroom.min(axis=1), axis=1)
    return ControlMargin(
        start_s=float(t[0]),
        end_s=float(t[-1]),
        saturation_fraction=at_limit.any(axis=2).mean(axis=1),
        min_headroom_pct=headroom.min(axis=(1, 2)),
        min_floor_margin_pct=floor.min(axis=(1, 2)),
        limiting_rotor=tuple(names[i] for i in worst),
    )


def simulation_records(simulation) -> tuple[np.ndarray, np.ndarray]:
    """Rotor speeds and speed commands (n_samples, n_t, n_r) of a
    :class:`~hqcert.dynamics.simulate.Simulation` (commands recomputed at the grid times)."""
    system, history = simulation.system, simulation.history
    veh = system.vehicle
    x, u, w = history.x, history.u, history.w
    commands = np.empty((x.shape[0], x.shape[1], veh.n_rotors))
    for k in range(x.shape[1]):
        commands[:, k] = system.actuator_commands(x[:, k], u[:, k], w[:, k])[0]
    return x[:, :, veh.rotor_slice], commands


def simulation_control_margin(
    simulation, *, start_s: float | None = None, end_s: float | None = None
) -> ControlMargin:
    """:func:`control_margin` of a simulated batch."""
    omega, command = simulation_records(simulation)
    veh = simulation.system.vehicle
    return control_margin(
        simulation.history.t_s,
        omega,
        command,
        veh.omega_min_rad_s,
        veh.omega_max_rad_s,
        rotor_names=list(veh.rotor_names),
        start_s=start_s,
        end_s=end_s,
    )


def simulation_excursions(
    simulation, *, start_s: float | None = None, end_s: float | None = None
) -> ExcursionStatistics:
    """:func:`excursion_statistics` of a simulated batch about its trim."""
    return excursion_statistics(
        simulation.history.t_s,
        simulation.history.x,
        simulation.trim.point.x_vehicle,
        start_s=start_s,
        end_s=end_s,
    )
