"""Trim: attitudes and controls for a steady flight condition.

The lift rotors are a trim choice (``TrimCondition.lift_rotors``):

* ``powered`` (powered lift and mixed flight, the default): unknowns pitch and roll attitude,
  the four virtual commands (thrust, roll, pitch and yaw moments) and the pusher speed, the
  control surfaces at zero. With a prescribed pitch attitude (the default in forward flight,
  level fuselage as in the Politecnico di Milano study) the pusher speed is solved; with
  ``pitch_deg=None`` the pusher throttle is fixed (default off) and the pitch attitude is solved
  (the only choice in hover).
* ``stopped`` (wing-borne): every lift motor off, the wing carries the weight; unknowns pitch and
  roll attitude, the pusher speed and the control-surface deflections (elevator, ailerons,
  rudder of the model file).
* ``auto``: powered if that trims, otherwise stopped.

Sideslip is zero. The six body-axis accelerations must vanish, with the body rates of a steady
turn at the given turn rate.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Literal

import numpy as np
from scipy.optimize import root

from hqcert.dynamics.atmosphere import GRAVITY_M_S2
from hqcert.dynamics.closed_loop import ClosedLoopVehicle, TrimPoint, allocate
from hqcert.dynamics.vehicle import (
    N_RIGID,
    STATE_INDEX,
    Vehicle,
    build_vehicle,
    rigid_body_derivative,
    total_loads,
)
from hqcert.errors import AnalysisError, InputError
from hqcert.model.load import Aircraft
from hqcert.validation import altitude_m, inclination_deg

THROTTLE_NOTE = "throttle = 100 · omega / omega_max (the ESC speed command)"


@dataclass(frozen=True)
class TrimCondition:
    """A steady flight condition.

    Parameters
    ----------
    speed_m_s : float
        True airspeed [m/s] (calm air).
    flight_path_deg : float
        Flight-path angle, positive climbing [deg].
    turn_rate_deg_s : float
        Heading rate, positive to the right [deg/s].
    altitude_m : float
        Altitude for the ISA density [m].
    pitch_deg : float or None
        Prescribed pitch attitude [deg], the pusher speed being solved. None: level (0 deg) in
        forward flight when the aircraft has pushers, solved otherwise.
    solve_pitch : bool
        Solve the pitch attitude with the pusher throttle fixed (multicopter-style flight).
    pusher_throttle_pct : float
        Pusher throttle when the pitch is solved [%].
    interference : bool or None
        Rotor-wake interference on/off; None: as the model file says.
    lift_rotors : {"powered", "stopped", "auto"}
        Lift rotors turning (powered lift, mixed) or stopped (wing-borne); ``auto``: powered
        when that trims, otherwise stopped.
    motors_off : tuple of str
        With the lift rotors powered: lift rotors whose motor is switched off (stopped, with
        their drag); the others trim through the model's mixer as it is (no re-allocation).
    """

    speed_m_s: float = 0.0
    flight_path_deg: float = 0.0
    turn_rate_deg_s: float = 0.0
    altitude_m: float = 0.0
    pitch_deg: float | None = None
    solve_pitch: bool = False
    pusher_throttle_pct: float = 0.0
    interference: bool | None = None
    lift_rotors: Literal["powered", "stopped", "auto"] = "powered"
    motors_off: tuple[str, ...] = ()

    def __post_init__(self):
        for name in (
            "speed_m_s",
            "flight_path_deg",
            "turn_rate_deg_s",
            "altitude_m",
            "pusher_throttle_pct",
        ):
            if not np.isfinite(getattr(self, name)):
                raise InputError(f"{name} must be finite")
        if self.speed_m_s < 0:
            raise InputError("speed_m_s must be >= 0")
        altitude_m(self.altitude_m, "altitude_m")
        inclination_deg(self.flight_path_deg, "flight_path_deg")
        if not 0.0 <= self.pusher_throttle_pct <= 100.0:
            raise InputError("pusher_throttle_pct must be within 0..100")
        if self.pitch_deg is not None and (self.speed_m_s == 0.0 or self.solve_pitch):
            raise InputError("pitch_deg is solved in hover and with solve_pitch; leave it unset")
        if self.pitch_deg is not None:
            inclination_deg(self.pitch_deg, "pitch_deg")
        if self.lift_rotors not in ("powered", "stopped", "auto"):
            raise InputError("lift_rotors must be 'powered', 'stopped' or 'auto'")
        if self.lift_rotors == "stopped" and self.speed_m_s == 0.0:
            raise InputError("wing-borne flight (lift_rotors 'stopped') needs speed_m_s > 0")
        if self.motors_off and self.lift_rotors == "stopped":
            raise InputError("motors_off is for powered lift; wing-borne every lift motor is off")
        if self.lift_rotors == "stopped" and (self.pitch_deg is not None or self.solve_pitch):
            raise InputError("wing-borne, the pitch attitude is solved; leave pitch_deg unset")

    def prescribed_pitch_rad(self, has_pushers: bool) -> float | None:
        """The pitch attitude held in trim, or None when it is solved."""
        if self.pitch_deg is not None:
            return float(np.radians(self.pitch_deg))
        if self.speed_m_s > 0 and has_pushers and not self.solve_pitch:
            return 0.0
        return None


@dataclass(frozen=True)
class TrimResult:
    """A trimmed flight condition.

    Attributes
    ----------
    theta_deg, phi_deg, alpha_deg : float
        Pitch and roll attitude, body angle of attack [deg].
    point : TrimPoint
        Trim state and commands for the closed loop.
    rotor_omega_rad_s, rotor_thrust_n, rotor_throttle_pct : numpy.ndarray
        Per lift rotor.
    pusher_omega_rad_s, pusher_thrust_n, pusher_throttle_pct : numpy.ndarray
        Per pusher.
    residuals : dict
        Remaining body accelerations [m/s^2 and rad/s^2].
    lift_rotors : {"powered", "stopped"}
        How it trimmed.
    deflection_deg : dict
        Control-surface deflections [deg] (zero with the lift rotors powered).
    """

    condition: TrimCondition
    interference: bool
    theta_deg: float
    phi_deg: float
    alpha_deg: float
    point: TrimPoint
    rotor_names: tuple[str, ...]
    rotor_position_m: np.ndarray
    rotor_omega_rad_s: np.ndarray
    rotor_thrust_n: np.ndarray
    rotor_throttle_pct: np.ndarray
    pusher_names: tuple[str, ...]
    pusher_omega_rad_s: np.ndarray
    pusher_thrust_n: np.ndarray
    pusher_throttle_pct: np.ndarray
    residuals: dict
    solver: dict
    lift_rotors: Literal["powered", "stopped"] = "powered"
    deflection_deg: dict = field(default_factory=dict)

    @property
    def stopped_rotors(self) -> tuple[str, ...]:
        """Lift rotors whose motor is off."""
        if self.lift_rotors == "stopped":
            return self.rotor_names
        return tuple(self.condition.motors_off)

    @property
    def deflection_rad(self) -> np.ndarray:
        """Control-surface deflections in model-file order [rad]."""
        return np.radians(list(self.deflection_deg.values()))

    def to_dict(self) -> dict:
        """JSON-able summary (keys ``theta_deg``, ``phi_deg``, ``rotors``, ``residuals``, …)."""
        c = self.condition
        return {
            "speed_m_s": c.speed_m_s,
            "flight_path_deg": c.flight_path_deg,
            "turn_rate_deg_s": c.turn_rate_deg_s,
            "altitude_m": c.altitude_m,
            "interference": self.interference,
            "lift_rotors": self.lift_rotors,
            "theta_deg": self.theta_deg,
            "phi_deg": self.phi_deg,
            "alpha_deg": self.alpha_deg,
            "virtual_commands": dict(
                zip(
                    ("thrust_n", "roll_nm", "pitch_nm", "yaw_nm"),
                    map(float, self.point.virtual_n_nm),
                    strict=True,
                )
            ),
            "rotors": [
                {
                    "name": n,
                    "x_m": float(p[0]),
                    "y_m": float(p[1]),
                    "rpm": float(w * 30 / np.pi),
                    "omega_rad_s": float(w),
                    "thrust_n": float(t),
                    "throttle_pct": float(thr),
                }
                for n, p, w, t, thr in zip(
                    self.rotor_names,
                    self.rotor_position_m,
                    self.rotor_omega_rad_s,
                    self.rotor_thrust_n,
                    self.rotor_throttle_pct,
                    strict=True,
                )
            ],
            "pushers": [
                {
                    "name": n,
                    "rpm": float(w * 30 / np.pi),
                    "thrust_n": float(t),
                    "throttle_pct": float(thr),
                }
                for n, w, t, thr in zip(
                    self.pusher_names,
                    self.pusher_omega_rad_s,
                    self.pusher_thrust_n,
                    self.pusher_throttle_pct,
                    strict=True,
                )
            ],
            "control_surfaces_deg": dict(self.deflection_deg),
            "throttle_definition": THROTTLE_NOTE,
            "residuals": self.residuals,
            "solver": self.solver,
        }

    def to_frame(self):
        """One row per lift rotor and pusher: ``name``, ``kind``, ``omega_rad_s``, ``rpm``,
        ``thrust_n``, ``throttle_pct``."""
        import pandas as pd

        lift = (self.rotor_omega_rad_s, self.rotor_thrust_n, self.rotor_throttle_pct)
        pusher = (self.pusher_omega_rad_s, self.pusher_thrust_n, self.pusher_throttle_pct)
        rows = [
            {"name": n, "kind": kind, "omega_rad_s": float(w), "rpm": float(w * 30 / np.pi)}
            | {"thrust_n": float(t), "throttle_pct": float(thr)}
            for kind, names, arrays in (
                ("lift", self.rotor_names, lift),
                ("pusher", self.pusher_names, pusher),
            )
            for n, w, t, thr in zip(names, *arrays, strict=True)
        ]
        return pd.DataFrame(rows)


def _body_state(condition: TrimCondition, theta: float, phi: float) -> tuple[np.ndarray, float]:
    """Rigid-body state (12,) for attitudes, zero sideslip and the turn's body rates."""
    speed = condition.speed_m_s
    gamma = np.radians(condition.flight_path_deg)
    turn = np.radians(condition.turn_rate_deg_s)
    # sin(gamma) = cos(a) sin(theta) - sin(a) cos(phi) cos(theta)  (zero sideslip)
    a_coef, b_coef = np.sin(theta), np.cos(phi) * np.cos(theta)
    radius = np.hypot(a_coef, b_coef)
    delta = np.arctan2(b_coef, a_coef)
    ratio = np.clip(np.sin(gamma) / radius, -1.0, 1.0)
    candidates = (np.arccos(ratio) - delta, -np.arccos(ratio) - delta)
    wrapped = [(c + np.pi) % (2 * np.pi) - np.pi for c in candidates]
    alpha = min(wrapped, key=lambda c: abs(c - (theta - gamma)))
    x = np.zeros(N_RIGID)
    i = STATE_INDEX
    x[i["u"]], x[i["w"]] = speed * np.cos(alpha), speed * np.sin(alpha)
    x[i["p"]] = -turn * np.sin(theta)
    x[i["q"]] = turn * np.sin(phi) * np.cos(theta)
    x[i["r"]] = turn * np.cos(phi) * np.cos(theta)
    x[i["phi"]], x[i["theta"]] = phi, theta
    return x, float(alpha)


def _pusher_omega(vehicle: Vehicle, scaled: float) -> np.ndarray:
    return np.full(vehicle.n_pushers, scaled * (vehicle.pusher_omega_max_rad_s.max(initial=0.0)))


def _vehicle_state(
    vehicle: Vehicle, condition: TrimCondition, pitch: float | None, unknowns: np.ndarray
):
    """Vehicle state and virtual commands from the scaled trim unknowns.

    Unknowns: [pitch (rad) or pusher speed / its maximum, roll (rad), thrust / weight, roll,
    pitch and yaw moment commands (N m)].
    """
    weight = vehicle.mass_kg[0] * GRAVITY_M_S2
    theta = unknowns[0] if pitch is None else pitch
    phi = unknowns[1]
    virtual = np.array([unknowns[2] * weight, unknowns[3], unknowns[4], unknowns[5]])
    push_scaled = condition.pusher_throttle_pct / 100.0 if pitch is None else unknowns[0]
    rigid, alpha = _body_state(condition, theta, phi)
    thrust_cmd = np.where(vehicle.rotor_stopped, 0.0, vehicle.allocation @ virtual)
    omega = np.sqrt(np.maximum(thrust_cmd, 0.0) / vehicle.thrust_constant_n_s2)
    x = np.concatenate([rigid, omega, _pusher_omega(vehicle, push_scaled)])
    return x, virtual, alpha, thrust_cmd


def _residual(
    vehicle: Vehicle, condition: TrimCondition, pitch: float | None, unknowns: np.ndarray
) -> np.ndarray:
    x, _, _, _ = _vehicle_state(vehicle, condition, pitch, unknowns)
    loads = total_loads(vehicle, x[None], np.zeros((1, vehicle.n_rotors)))
    rigid = rigid_body_derivative(vehicle, x[None], loads.force_n, loads.moment_nm)[0]
    return rigid[:6]


def trim(aircraft: Aircraft, condition: TrimCondition) -> TrimResult:
    """Trim the aircraft at ``condition``.

    Raises
    ------
    AnalysisError
        When the solver does not converge or the solution needs a rotor, pusher or control
        surface beyond its limits (the message names it and the limit), the wing beyond its
        stall angle (wing-borne), or a table does not cover it. With ``lift_rotors="auto"`` the
        message gives the reason of both attempts.
    InputError
        Wing-borne trim of a model whose lift rotors have no ``stopped`` drag.
    """
    if condition.lift_rotors == "stopped":
        return _trim_wing_borne(aircraft, condition)
    if condition.lift_rotors == "auto":
        try:
            return _trim_powered(aircraft, replace(condition, lift_rotors="powered"))
        except AnalysisError as powered:
            if condition.speed_m_s == 0.0:
                raise
            try:
                return _trim_wing_borne(aircraft, replace(condition, lift_rotors="stopped"))
            except AnalysisError as stopped:
                raise AnalysisError(
                    f"{powered} (lift rotors powered); {stopped} (lift rotors stopped)"
                ) from None
    return _trim_powered(aircraft, condition)


def _trim_powered(aircraft: Aircraft, condition: TrimCondition) -> TrimResult:
    vehicle = build_vehicle(
        aircraft,
        altitude_m=condition.altitude_m,
        interference=condition.interference,
        stopped_rotors=condition.motors_off,
    )
    pitch = condition.prescribed_pitch_rad(vehicle.n_pushers > 0)
    guess = np.array([0.0 if pitch is None else 0.5, 0.0, 1.0, 0.0, 0.0, 0.0])

    def residual_of(z):
        return _residual(vehicle, condition, pitch, z)

    # Powell's hybrid method first; from a few other pusher/pitch starts when it stalls
    for start in (guess, *(_restarts(guess, pitch))):
        solution = root(residual_of, start, method="hybr", options={"xtol": 1e-13, "maxfev": 4000})
        if solution.success and np.max(np.abs(residual_of(solution.x))) <= 1e-6:
            break
    residual = residual_of(solution.x)
    x, virtual, alpha, thrust_cmd = _vehicle_state(vehicle, condition, pitch, solution.x)
    if not solution.success or np.max(np.abs(residual)) > 1e-6:
        message = " ".join(solution.message.split())
        raise AnalysisError(
            f"cannot trim at {condition.speed_m_s} m/s: solver did not converge ({message}; "
            f"largest residual {np.max(np.abs(residual)):.3g})" + _limit_hint(vehicle, x)
        )
    _check_limits(vehicle, condition, x, thrust_cmd, virtual)
    _check_tables(vehicle, x, condition)
    solver = {"method": "scipy.optimize.root (hybr)", "xtol": 1e-13}
    return _result(aircraft, vehicle, condition, x, virtual, alpha, residual, solver, solution)


RESIDUAL_NAMES = (
    "u_dot_m_s2",
    "v_dot_m_s2",
    "w_dot_m_s2",
    "p_dot_rad_s2",
    "q_dot_rad_s2",
    "r_dot_rad_s2",
)


def _result(
    aircraft: Aircraft,
    vehicle: Vehicle,
    condition: TrimCondition,
    x: np.ndarray,
    virtual: np.ndarray,
    alpha: float,
    residual: np.ndarray,
    solver: dict,
    solution,
) -> TrimResult:
    loads = total_loads(vehicle, x[None], np.zeros((1, vehicle.n_rotors)))
    omega = x[vehicle.rotor_slice]
    push = x[vehicle.pusher_slice]
    return TrimResult(
        condition=condition,
        interference=bool(vehicle.interference),
        theta_deg=float(np.degrees(x[STATE_INDEX["theta"]])),
        phi_deg=float(np.degrees(x[STATE_INDEX["phi"]])),
        alpha_deg=float(np.degrees(alpha)),
        point=TrimPoint(x, virtual, push),
        rotor_names=vehicle.rotor_names,
        rotor_position_m=vehicle.rotor_position_m + np.asarray(aircraft.spec.mass.cg_m),
        rotor_omega_rad_s=omega,
        rotor_thrust_n=loads.rotor_thrust_n[0],
        rotor_throttle_pct=100.0 * omega / vehicle.omega_max_rad_s,
        pusher_names=vehicle.pusher_names,
        pusher_omega_rad_s=push,
        pusher_thrust_n=loads.pusher_thrust_n[0],
        pusher_throttle_pct=100.0 * push / np.maximum(vehicle.pusher_omega_max_rad_s, 1e-12),
        residuals={n: float(v) for n, v in zip(RESIDUAL_NAMES, residual, strict=True)},
        solver={**solver, "function_evaluations": int(solution.nfev)},
        lift_rotors="stopped" if vehicle.rotor_stopped.all() else "powered",
        deflection_deg={
            n: float(np.degrees(d))
            for n, d in zip(vehicle.control_names, vehicle.deflection_rad, strict=True)
        },
    )


def _trim_wing_borne(aircraft: Aircraft, condition: TrimCondition) -> TrimResult:
    """Wing-borne trim, lift rotors stopped: pitch, roll, pusher speed and the deflections.

    Square systems (three control surfaces) by Powell's hybrid method, fewer surfaces by
    Levenberg-Marquardt least squares (a symmetric aircraft in straight flight still trims).
    """
    base = build_vehicle(
        aircraft,
        altitude_m=condition.altitude_m,
        interference=condition.interference,
        stopped_rotors=[r.name for r in aircraft.lift_rotors],
    )
    n_cs = len(base.control_names)
    if n_cs > 3:
        raise InputError(
            f"wing-borne trim solves at most three control-surface deflections, the model has "
            f"{n_cs}"
        )
    zero_omega_dot = np.zeros((1, base.n_rotors))

    def state(z):
        rigid, alpha = _body_state(condition, z[0], z[1])
        x = np.concatenate([rigid, np.zeros(base.n_rotors), _pusher_omega(base, z[2])])
        return x, alpha

    def residual_of(z):
        x, _ = state(z)
        loads = total_loads(base, x[None], zero_omega_dot, deflection_rad=z[3:][None])
        return rigid_body_derivative(base, x[None], loads.force_n, loads.moment_nm)[0][:6]

    method = "hybr" if n_cs == 3 else "lm"
    options = {"xtol": 1e-13, "maxfev": 4000} if method == "hybr" else {"xtol": 1e-13}
    for theta0, push0 in ((0.0, 0.6), (0.05, 0.9), (-0.05, 0.4), (0.1, 0.99)):
        start = np.concatenate([[theta0, 0.0, push0], np.zeros(n_cs)])
        solution = root(residual_of, start, method=method, options=options)
        residual = residual_of(solution.x)
        if np.max(np.abs(residual)) <= 1e-6:
            break
    x, alpha = state(solution.x)
    vehicle = replace(base, deflection_rad=np.array(solution.x[3:]))
    if np.max(np.abs(residual)) > 1e-6:
        message = " ".join(str(solution.message).split())
        raise AnalysisError(
            f"cannot trim wing-borne at {condition.speed_m_s} m/s: solver did not converge "
            f"({message}; largest residual {np.max(np.abs(residual)):.3g})"
            + _limit_hint(vehicle, x)
            + _lift_hint(vehicle, condition)
        )
    _check_limits(vehicle, condition, x, np.zeros(base.n_rotors), np.zeros(4))
    _check_deflections(vehicle, condition)
    _check_stall(vehicle, x, condition)
    _check_tables(vehicle, x, condition)
    solver = {"method": f"scipy.optimize.root ({method})", "xtol": 1e-13}
    return _result(aircraft, vehicle, condition, x, np.zeros(4), alpha, residual, solver, solution)


def _check_deflections(vehicle: Vehicle, condition: TrimCondition) -> None:
    for name, value, limit in zip(
        vehicle.control_names, vehicle.deflection_rad, vehicle.control_limit_rad, strict=True
    ):
        if abs(value) > limit:
            raise AnalysisError(
                f"cannot trim at {condition.speed_m_s} m/s: {name} needs "
                f"{np.degrees(value):.1f} deg, beyond its limit ±{np.degrees(limit):g} deg"
            )


def stall_angle_deg(vehicle: Vehicle) -> tuple[str, float]:
    """The main wing (largest horizontal surface) and the angle of attack of its maximum lift
    coefficient [deg], the stall angle of its table."""
    wing = max((s for s in vehicle.surfaces if not s.vertical), key=lambda s: s.area_m2)
    return wing.name, float(wing.alpha_deg[np.argmax(wing.cl)])


def wing_alpha_deg(vehicle: Vehicle, x: np.ndarray) -> float:
    """Local angle of attack of the main wing at state ``x`` (n,) [deg]."""
    name, _ = stall_angle_deg(vehicle)
    wing = next(s for s in vehicle.surfaces if s.name == name)
    local = x[0:3] + np.cross(x[3:6], wing.position_m)
    return float(np.degrees(np.arctan2(local[2], local[0]) + wing.incidence_rad))


def _lift_hint(vehicle: Vehicle, condition: TrimCondition) -> str:
    """Whether the main wing can carry the weight below its stall angle at this speed."""
    name, stall = stall_angle_deg(vehicle)
    wing = next(s for s in vehicle.surfaces if s.name == name)
    cl_max = float(np.max(wing.cl))
    weight = vehicle.mass_kg[0] * GRAVITY_M_S2
    needed = weight / (0.5 * vehicle.density_kg_m3 * condition.speed_m_s**2 * wing.area_m2)
    if needed <= cl_max:
        return ""
    stall_speed = np.sqrt(weight / (0.5 * vehicle.density_kg_m3 * wing.area_m2 * cl_max))
    return (
        f"; {name} would need CL {needed:.2f}, above its maximum {cl_max:.2f} at the stall "
        f"angle {stall:g} deg (wing-alone stall speed {stall_speed:.1f} m/s)"
    )


def _check_stall(vehicle: Vehicle, x: np.ndarray, condition: TrimCondition) -> None:
    """Refuse a trim with the main wing beyond the angle of its maximum lift."""
    name, stall = stall_angle_deg(vehicle)
    alpha = wing_alpha_deg(vehicle, x)
    if alpha > stall:
        raise AnalysisError(
            f"cannot trim at {condition.speed_m_s} m/s: {name} at alpha {alpha:.1f} deg, "
            f"beyond its stall angle {stall:g} deg"
        )


def _restarts(guess: np.ndarray, pitch: float | None) -> list[np.ndarray]:
    """Further starting points: other pusher speeds (prescribed pitch) or pitch attitudes."""
    values = (0.25, 0.75, 0.95) if pitch is not None else (-0.1, 0.1, -0.2)
    return [np.concatenate([[v], guess[1:]]) for v in values]


def _limit_hint(vehicle: Vehicle, x: np.ndarray) -> str:
    """The actuator limits and table ranges the solver's last iterate violates."""
    problems = []
    omega = x[vehicle.rotor_slice]
    for i, name in enumerate(vehicle.rotor_names):
        if vehicle.rotor_stopped[i]:
            continue
        if omega[i] > vehicle.omega_max_rad_s[i]:
            problems.append(
                f"rotor {name} at {omega[i]:.0f} rad/s beyond omega_max "
                f"{vehicle.omega_max_rad_s[i]:.0f}"
            )
        elif omega[i] < vehicle.omega_min_rad_s[i]:
            problems.append(
                f"rotor {name} at {omega[i]:.0f} rad/s below omega_min "
                f"{vehicle.omega_min_rad_s[i]:.0f}"
            )
    push = x[vehicle.pusher_slice]
    for i, name in enumerate(vehicle.pusher_names):
        advance, ct, _ = vehicle.pusher_tables[i]
        j = x[STATE_INDEX["u"]] / max(push[i] / (2 * np.pi) * vehicle.pusher_diameter_m[i], 1e-9)
        if push[i] < 0.0 or (ct[-1] < 0.0 and j > np.interp(0.0, -ct, advance)):
            problems.append(
                f"pusher {name} would need negative thrust (windmilling at J {min(j, 99):.2f}, "
                "beyond its zero-thrust advance ratio)"
            )
        elif push[i] > vehicle.pusher_omega_max_rad_s[i]:
            problems.append(
                f"pusher {name} at {push[i]:.0f} rad/s beyond omega_max "
                f"{vehicle.pusher_omega_max_rad_s[i]:.0f}"
            )
    problems += _table_excursions(vehicle, x, margin=0.01)  # at or beyond a table edge
    return ("; limits reached: " + "; ".join(problems[:3])) if problems else ""


def _check_limits(
    vehicle: Vehicle,
    condition: TrimCondition,
    x: np.ndarray,
    thrust_cmd: np.ndarray,
    virtual: np.ndarray,
) -> None:
    omega = x[vehicle.rotor_slice]
    for i, name in enumerate(vehicle.rotor_names):
        if vehicle.rotor_stopped[i]:
            continue
        if thrust_cmd[i] <= 0 or omega[i] < vehicle.omega_min_rad_s[i]:
            raise AnalysisError(
                f"cannot trim at {condition.speed_m_s} m/s: rotor {name} needs "
                f"{omega[i]:.0f} rad/s, below omega_min {vehicle.omega_min_rad_s[i]:.0f} rad/s"
            )
        if omega[i] > vehicle.omega_max_rad_s[i]:
            raise AnalysisError(
                f"cannot trim at {condition.speed_m_s} m/s: rotor {name} needs "
                f"{omega[i]:.0f} rad/s, beyond omega_max {vehicle.omega_max_rad_s[i]:.0f} rad/s"
            )
    push = x[vehicle.pusher_slice]
    for i, name in enumerate(vehicle.pusher_names):
        if push[i] < 0:
            pitch_deg = np.degrees(x[STATE_INDEX["theta"]])
            raise AnalysisError(
                f"cannot trim at {condition.speed_m_s} m/s with pitch {pitch_deg:.1f} "
                f"deg: pusher {name} would need negative thrust; prescribe a lower pitch attitude "
                "or solve the pitch attitude"
            )
        if push[i] > vehicle.pusher_omega_max_rad_s[i]:
            raise AnalysisError(
                f"cannot trim at {condition.speed_m_s} m/s: pusher {name} needs {push[i]:.0f} "
                f"rad/s, beyond omega_max {vehicle.pusher_omega_max_rad_s[i]:.0f} rad/s"
            )
    allocated = allocate(vehicle, virtual[None])[0]
    if not np.allclose(allocated, thrust_cmd, rtol=1e-9, atol=1e-9):
        raise AnalysisError(f"cannot trim at {condition.speed_m_s} m/s: the mixer saturates")


def _table_excursions(vehicle: Vehicle, x: np.ndarray, margin: float = 0.0) -> list[str]:
    """Surfaces and rotors whose flow angles at state ``x`` lie outside their tables."""
    velocity, rates = x[0:3], x[3:6]
    found = []
    if np.linalg.norm(velocity) > 0.0:
        for s in vehicle.surfaces:
            local = velocity + np.cross(rates, s.position_m)
            angle = np.arctan2(local[1] if s.vertical else local[2], local[0])
            local_deg = np.degrees(angle + s.incidence_rad)
            if not s.alpha_deg[0] <= local_deg <= s.alpha_deg[-1]:
                found.append(
                    f"surface {s.name} at {local_deg:.1f} deg outside its table "
                    f"({s.alpha_deg[0]:g} to {s.alpha_deg[-1]:g} deg)"
                )
    omega = x[vehicle.rotor_slice]
    for index, (_, mu_b, lam_b) in vehicle.rotor_tables:
        for i in index[~vehicle.rotor_stopped[index]]:
            hub = velocity + np.cross(rates, vehicle.rotor_position_m[i])
            tip = max(omega[i], 1e-6) * vehicle.rotor_radius_m[i]
            mu, lam = np.hypot(hub[0], hub[1]) / tip, -hub[2] / tip
            mu_room, lam_room = margin * (mu_b[1] - mu_b[0]), margin * (lam_b[1] - lam_b[0])
            if not (
                mu_b[0] <= mu <= mu_b[1] - mu_room
                and lam_b[0] + lam_room <= lam <= lam_b[1] - lam_room
            ):
                found.append(
                    f"rotor {vehicle.rotor_names[i]} at mu={mu:.3f}, "
                    f"lambda_c={lam:.3f} outside its table (mu {mu_b[0]:g}..{mu_b[1]:g}"
                    f", lambda_c {lam_b[0]:g}..{lam_b[1]:g})"
                )
    return found


def _check_tables(vehicle: Vehicle, x: np.ndarray, condition: TrimCondition) -> None:
    """Refuse a trim whose surface angles or rotor inflow lie outside the model's tables."""
    excursions = _table_excursions(vehicle, x)
    if excursions:
        raise AnalysisError(f"cannot trim at {condition.speed_m_s} m/s: {excursions[0]}")


def closed_loop_at(
    aircraft: Aircraft, result: TrimResult, *, n_samples: int = 1, wind=None
) -> ClosedLoopVehicle:
    """The closed-loop vehicle regulating about a trim point (``wind``: see
    :mod:`hqcert.dynamics.wind`; None for calm air)."""
    vehicle = build_vehicle(
        aircraft,
        altitude_m=result.condition.altitude_m,
        interference=result.interference,
        n_samples=n_samples,
        stopped_rotors=result.stopped_rotors,
        deflection_rad=result.deflection_rad,
    )
    return ClosedLoopVehicle(vehicle, aircraft.spec.control_laws, result.point, wind=wind)
