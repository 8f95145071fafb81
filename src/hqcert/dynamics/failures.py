"""Failure conditions as model modifications declared in data.

A failure catalogue (YAML, e.g. ``models/polimi-evtol/failures.yaml``) lists failure cases, each
with its assumed probability class, which places it in a row of the MHQRM matrix
(:data:`MHQRM_ROW`). :func:`apply_failure` turns a case into a modified
:class:`~hqcert.model.load.Aircraft` (a new object; the original is not changed), so that trim,
linearisation, simulation and the metrics run unchanged on the failed aircraft.

Kinds of failure and what :func:`apply_failure` changes:

``rotor_out``
    The rotor (or its motor) stops and produces no load: it is removed from the model (its
    state, thrust, torque, H-force and gyroscopic moment; its drag and the change of the
    rotor-rotor interference are neglected). The mixer is re-allocated over the remaining rotors
    (:func:`reallocate_mixer`); the saturation priority of
    :func:`~hqcert.dynamics.closed_loop.allocate` (collective, then roll and pitch, then yaw)
    applies to the new allocation unchanged.
``motor_limited``
    The rotor's speed limit becomes ``max_fraction`` of ``omega_max`` (part power: about
    ``max_fraction³`` of the power of a fixed-pitch propeller).
``motor_stuck``
    The rotor's speed is held at ``throttle_pct`` of ``omega_max`` whatever the mixer commands
    (its speed range shrinks to that value); the flight control system is not told.
``motor_lag``
    The motor time constant of the listed rotors becomes ``time_constant_s`` or is multiplied
    by ``factor``.
``sensor_failed``
    The sensed signal is lost: the control laws receive its trim value (zero deviation).
``added_delay``
    ``delay_s`` is added to the sensor or the computation delay.
``control_law_mode``
    The laws of the listed axes are replaced by the declared degraded laws (e.g. rate command
    instead of attitude command / attitude hold).

:func:`failure_transient` simulates the trimmed nominal aircraft through a sudden failure at
``t_fail`` and reports the peak attitude and rate excursions and the time to recover.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Literal

import numpy as np
from pydantic import Field, model_validator
from scipy.optimize import linprog, minimize

from hqcert.dynamics.atmosphere import GRAVITY_M_S2
from hqcert.dynamics.closed_loop import ClosedLoopVehicle, TrimPoint
from hqcert.dynamics.integrate import TimeHistory, simulate_rk4
from hqcert.dynamics.mixer import effectiveness_matrix
from hqcert.dynamics.trim import TrimCondition, TrimResult, closed_loop_at, trim
from hqcert.dynamics.vehicle import N_RIGID, STATE_INDEX, build_vehicle
from hqcert.errors import AnalysisError, InputError
from hqcert.model.aircraft import (
    AttitudeCommandLaw,
    HeaveRateLaw,
    NonNegativeFloat,
    PositiveFloat,
    RateCommandLaw,
)
from hqcert.model.load import Aircraft
from hqcert.schema import FileSchema

ProbabilityClass = Literal["probable", "remote", "extremely_remote"]
MHQRM_ROW = {
    "probable": "probable_remote",
    "remote": "probable_remote",
    "extremely_remote": "extremely_remote",
}
"""Failure-condition row of the MHQRM matrix (``requirements/mhqrm-vtol2135.yaml``) for each
probability class."""

REALLOCATION_METHODS = ("pseudo_inverse", "max_margin_hover")
SENSED_SIGNALS = ("theta", "q", "phi", "p", "r", "h_dot")
DEFAULT_DETECTION_DELAY_S = 0.1
_CaseId = Annotated[str, Field(pattern=r"^[a-z0-9][a-z0-9_.\-]*$")]


# ----------------------------------------------------------------------------- schema
class _Case(FileSchema):
    id: _CaseId
    description: str
    probability_class: ProbabilityClass
    probability_note: str = ""

    @property
    def mhqrm_row(self) -> str:
        """The MHQRM failure-condition row this case is rated in."""
        return MHQRM_ROW[self.probability_class]


class RotorOut(_Case):
    """Rotor or motor out; the mixer re-allocates after ``detection_delay_s``."""

    kind: Literal["rotor_out"]
    rotor: str
    reallocation: Literal["pseudo_inverse", "max_margin_hover"] = "pseudo_inverse"
    detection_delay_s: NonNegativeFloat = DEFAULT_DETECTION_DELAY_S


class MotorLimited(_Case):
    """A motor limited to part of its speed range: ``omega_max`` becomes
    ``max_fraction · omega_max``."""

    kind: Literal["motor_limited"]
    rotor: str
    max_fraction: Annotated[float, Field(gt=0.0, le=1.0, allow_inf_nan=False)]


class MotorStuck(_Case):
    """A motor stuck at ``throttle_pct`` of ``omega_max`` (the control system not told)."""

    kind: Literal["motor_stuck"]
    rotor: str
    throttle_pct: Annotated[float, Field(gt=0.0, le=100.0, allow_inf_nan=False)]


class MotorLag(_Case):
    """Slower motors: a new time constant or a factor on it, for the listed rotors or all."""

    kind: Literal["motor_lag"]
    rotors: list[str] | Literal["all"] = "all"
    time_constant_s: PositiveFloat | None = None
    factor: PositiveFloat | None = None

    @model_validator(mode="after")
    def _one_of(self) -> MotorLag:
        if (self.time_constant_s is None) == (self.factor is None):
            raise ValueError("give exactly one of time_constant_s and factor")
        return self


class SensorFailed(_Case):
    """A lost sensed signal: the control laws receive its trim value."""

    kind: Literal["sensor_failed"]
    signal: Literal["theta", "q", "phi", "p", "r", "h_dot"]


class AddedDelay(_Case):
    """Extra delay on the sensed signals or on the computation."""

    kind: Literal["added_delay"]
    channel: Literal["sensor", "computation"] = "computation"
    delay_s: PositiveFloat


AxisName = Literal["pitch", "roll", "yaw", "heave"]
DegradedLaw = Annotated[
    AttitudeCommandLaw | RateCommandLaw | HeaveRateLaw, Field(discriminator="type")
]
_LAW_TYPES = {
    "pitch": ("acah", "rate"),
    "roll": ("acah", "rate"),
    "yaw": ("rate",),
    "heave": ("vertical_rate",),
}


class ControlLawMode(_Case):
    """A degraded control-law mode: the laws of the listed axes replaced by the given ones."""

    kind: Literal["control_law_mode"]
    laws: dict[AxisName, DegradedLaw] = Field(min_length=1)

    @model_validator(mode="after")
    def _laws_fit_axes(self) -> ControlLawMode:
        for axis, law in self.laws.items():
            allowed = _LAW_TYPES[axis]
            if law.type not in allowed:
                raise ValueError(f"the {axis} law must be of type {' or '.join(allowed)}")
        return self


FailureCase = Annotated[
    RotorOut | MotorLimited | MotorStuck | MotorLag | SensorFailed | AddedDelay | ControlLawMode,
    Field(discriminator="kind"),
]


class FailureCatalogue(FileSchema):
    """A failure catalogue file."""

    schema_version: Literal[1] = 1
    aircraft: str
    note: str = ""
    failures: list[FailureCase] = Field(min_length=1)

    @model_validator(mode="after")
    def _unique_ids(self) -> FailureCatalogue:
        ids = [f.id for f in self.failures]
        duplicates = sorted({i for i in ids if ids.count(i) > 1})
        if duplicates:
            raise ValueError(f"duplicate failure ids {duplicates}")
        return self

    def case(self, case_id: str):
        """The case with id ``case_id``; :class:`InputError` listing the ids otherwise."""
        for case in self.failures:
            if case.id == case_id:
                return case
        raise InputError(
            f"unknown failure case {case_id!r}; known: {', '.join(f.id for f in self.failures)}",
            field="failures",
        )


def load_failures(path: str | Path, aircraft: Aircraft | None = None) -> FailureCatalogue:
    """Read a failure catalogue; with ``aircraft``, check its ``aircraft:`` name and rotor names.

    Raises
    ------
    InputError
        Naming the file and field of the first problem.
    """
    from hqcert.model.files import read_yaml, validate

    file = Path(path)
    catalogue = validate(FailureCatalogue, read_yaml(file), file=file)
    if aircraft is not None:
        if catalogue.aircraft != aircraft.name:
            raise InputError(
                f"the failure cases are for aircraft {catalogue.aircraft!r}, the model is "
                f"{aircraft.name!r}",
                file=file,
                field="aircraft",
            )
        for i, case in enumerate(catalogue.failures):
            try:
                _check_rotors(aircraft, case)
            except InputError as exc:
                raise InputError(
                    exc.message, file=file, field=f"failures.{i}.{exc.field}"
                ) from None
    return catalogue


def mhqrm_failure_condition(case) -> str:
    """The MHQRM failure-condition row (``probable_remote`` or ``extremely_remote``)."""
    return MHQRM_ROW[case.probability_class]


# ----------------------------------------------------------------------------- re-allocation
def reallocate_mixer(
    aircraft: Aircraft,
    failed_rotors: Sequence[str],
    *,
    method: Literal["pseudo_inverse", "max_margin_hover"] = "pseudo_inverse",
) -> np.ndarray:
    """Allocation over the rotors that remain, shape (n_remaining, 4), rows in rotor order.

    The effectiveness matrix ``G`` (:func:`~hqcert.dynamics.mixer.effectiveness_matrix`,
    rows thrust, roll, pitch, yaw) loses the failed rotors' columns, giving ``G_f``. Methods:

    ``pseudo_inverse``
        ``M = pinv(G_f)``: the minimum-norm thrusts that produce each virtual command exactly.
    ``max_margin_hover``
        The moment columns as ``pseudo_inverse``; the thrust column is the distribution that
        holds the weight with zero moments and leaves every rotor the largest common margin
        ``d`` to both its thrust limits (``T_min + d T_max <= T <= (1 - d) T_max``, a linear
        programme), and among those the most even one (least sum of squared thrust fractions).
        When no distribution fits the limits, ``d`` is negative and the trim reports the rotor
        beyond its limit. Every column still satisfies ``G_f M = I``.

    Whatever the method, commands beyond the rotor limits are handled at run time by the
    saturation priority of :func:`~hqcert.dynamics.closed_loop.allocate`.

    Raises
    ------
    InputError
        Unknown rotor names or method.
    AnalysisError
        When the remaining rotors cannot produce independent thrust, roll, pitch and yaw, or
        cannot hold the weight at all.
    """
    if method not in REALLOCATION_METHODS:
        raise InputError(
            f"unknown re-allocation method {method!r}; use one of {REALLOCATION_METHODS}",
            field="reallocation",
        )
    names = [r.name for r in aircraft.lift_rotors]
    unknown = [n for n in failed_rotors if n not in names]
    if unknown:
        raise InputError(f"unknown rotors {unknown}; rotors: {', '.join(names)}", field="rotor")
    keep = [i for i, n in enumerate(names) if n not in failed_rotors]
    g = effectiveness_matrix(aircraft)[:, keep]
    if np.linalg.matrix_rank(g) < 4:
        raise AnalysisError(
            f"without {', '.join(failed_rotors)} the rotors cannot produce independent thrust, "
            "roll, pitch and yaw moments"
        )
    allocation = np.linalg.pinv(g)
    if method == "max_margin_hover":
        allocation[:, 0] = _max_margin_thrust_column(aircraft, keep, g)
    return allocation


def _max_margin_thrust_column(aircraft: Aircraft, keep: list[int], g: np.ndarray) -> np.ndarray:
    vehicle = build_vehicle(aircraft)
    t_max = (vehicle.thrust_constant_n_s2 * vehicle.omega_max_rad_s**2)[keep]
    t_min = (vehicle.thrust_constant_n_s2 * vehicle.omega_min_rad_s**2)[keep]
    weight = aircraft.spec.mass.mass_kg * GRAVITY_M_S2
    target = np.array([weight, 0.0, 0.0, 0.0])
    n = len(keep)
    g_frac = g * t_max  # per unit thrust fraction f = T / T_max
    f_low = t_min / t_max
    # maximise d subject to f_low + d <= f <= 1 - d and G diag(T_max) f = target
    lp = linprog(
        c=np.r_[np.zeros(n), -1.0],
        A_ub=np.block([[np.eye(n), np.ones((n, 1))], [-np.eye(n), np.ones((n, 1))]]),
        b_ub=np.r_[np.ones(n), -f_low],
        A_eq=np.c_[g_frac, np.zeros(4)],
        b_eq=target,
        bounds=[(None, None)] * (n + 1),
        method="highs",
    )
    if lp.status != 0:
        raise AnalysisError(f"no thrust distribution holds the weight ({lp.message})")
    margin = lp.x[n] - 1e-9
    qp = minimize(
        lambda f: float(f @ f),
        lp.x[:n],
        jac=lambda f: 2.0 * f,
        method="SLSQP",
        bounds=[(lo + margin, 1.0 - margin) for lo in f_low],
        constraints=[{"type": "eq", "fun": lambda f: g_frac @ f - target, "jac": lambda f: g_frac}],
        options={"ftol": 1e-15, "maxiter": 500},
    )
    fractions = qp.x if qp.success else lp.x[:n]
    thrust = fractions * t_max
    thrust = thrust + np.linalg.pinv(g) @ (target - g @ thrust)  # exact G T = target
    return thrust / weight


# ----------------------------------------------------------------------------- applying
def _check_rotors(aircraft: Aircraft, case) -> None:
    names = [r.name for r in aircraft.lift_rotors]
    wanted = []
    if hasattr(case, "rotor"):
        wanted = [(case.rotor, "rotor")]
    elif getattr(case, "rotors", "all") != "all":
        wanted = [(r, "rotors") for r in case.rotors]
    for name, field in wanted:
        if name not in names:
            raise InputError(
                f"unknown rotor {name!r}; lift rotors: {', '.join(names)}", field=field
            )


def _with_motor(aircraft: Aircraft, rotor_names: Sequence[str], tag: str, **motor_update):
    """The aircraft with a modified motor on the named rotors (each gets its own rotor type)."""
    spec = aircraft.spec
    types = dict(spec.lift_rotor_types)
    instances = list(spec.lift_rotors)
    rotors = list(aircraft.lift_rotors)
    for i, rotor in enumerate(rotors):
        if rotor.name not in rotor_names:
            continue
        motor = rotor.kind.motor
        update = {k: (v(motor) if callable(v) else v) for k, v in motor_update.items()}
        new_motor = motor.model_copy(update=update)
        if not new_motor.omega_min_rad_s < new_motor.omega_max_rad_s:
            raise InputError(
                f"rotor {rotor.name}: omega_max {new_motor.omega_max_rad_s:g} rad/s would not "
                f"exceed omega_min {new_motor.omega_min_rad_s:g} rad/s",
                field="max_fraction",
            )
        kind = rotor.kind.model_copy(update={"motor": new_motor})
        key = f"{instances[i].type}@{rotor.name}:{tag}"
        types[key] = kind
        instances[i] = instances[i].model_copy(update={"type": key})
        rotors[i] = dataclasses.replace(rotor, kind=kind)
    new_spec = spec.model_copy(update={"lift_rotor_types": types, "lift_rotors": instances})
    return dataclasses.replace(aircraft, spec=new_spec, lift_rotors=tuple(rotors))


def _with_laws(aircraft: Aircraft, **update) -> Aircraft:
    """The aircraft with some control-law fields replaced; a replaced axis law drops its gain
    schedule (the schedule was made for the law it replaces)."""
    spec = aircraft.spec
    schedule = spec.control_laws.schedule
    replaced = {"pitch", "roll", "yaw", "heave"} & set(update)
    if schedule is not None and replaced and "schedule" not in update:
        update["schedule"] = schedule.model_copy(update={key: {} for key in replaced})
    laws = spec.control_laws.model_copy(update=update)
    return dataclasses.replace(aircraft, spec=spec.model_copy(update={"control_laws": laws}))


def _renamed(aircraft: Aircraft, case) -> Aircraft:
    tag = case.id.replace(".", "_")  # python-control refuses dots in system names
    spec = aircraft.spec.model_copy(update={"name": f"{aircraft.spec.name} [{tag}]"})
    return dataclasses.replace(aircraft, spec=spec)


def apply_failure(aircraft: Aircraft, case) -> Aircraft:
    """The aircraft with failure ``case`` applied (a new object; ``aircraft`` is unchanged).

    The model name gets the case id appended in brackets (dots as underscores).

    Raises
    ------
    InputError
        A rotor name the aircraft does not have, or a modification that leaves a motor without
        a speed range.
    AnalysisError
        A rotor-out case whose remaining rotors cannot be re-allocated.
    """
    _check_rotors(aircraft, case)
    kind = case.kind
    if kind == "rotor_out":
        allocation = reallocate_mixer(aircraft, [case.rotor], method=case.reallocation)
        spec = aircraft.spec
        instances = [r for r in spec.lift_rotors if r.name != case.rotor]
        failed = dataclasses.replace(
            aircraft,
            spec=spec.model_copy(update={"lift_rotors": instances}),
            lift_rotors=tuple(r for r in aircraft.lift_rotors if r.name != case.rotor),
            mixer_table=allocation,
        )
    elif kind == "motor_limited":
        failed = _with_motor(
            aircraft,
            [case.rotor],
            case.id,
            omega_max_rad_s=lambda m: case.max_fraction * m.omega_max_rad_s,
        )
    elif kind == "motor_stuck":
        stuck = next(r for r in aircraft.lift_rotors if r.name == case.rotor).kind.motor
        speed = case.throttle_pct / 100.0 * stuck.omega_max_rad_s
        failed = _with_motor(
            aircraft,
            [case.rotor],
            case.id,
            omega_min_rad_s=speed * (1.0 - 1e-9),
            omega_max_rad_s=speed,
        )
    elif kind == "motor_lag":
        names = (
            [r.name for r in aircraft.lift_rotors] if case.rotors == "all" else list(case.rotors)
        )
        if case.time_constant_s is not None:
            update = {"time_constant_s": case.time_constant_s}
        else:
            update = {"time_constant_s": lambda m: case.factor * m.time_constant_s}
        failed = _with_motor(aircraft, names, case.id, **update)
    elif kind == "sensor_failed":
        lost = tuple(sorted({*aircraft.spec.control_laws.failed_sensors, case.signal}))
        failed = _with_laws(aircraft, failed_sensors=lost)
    elif kind == "added_delay":
        laws = aircraft.spec.control_laws
        field = f"{case.channel}_delay_s"
        failed = _with_laws(aircraft, **{field: getattr(laws, field) + case.delay_s})
    elif kind == "control_law_mode":
        failed = _with_laws(aircraft, **dict(case.laws))
    else:  # pragma: no cover - the schema admits no other kind
        raise InputError(f"unknown failure kind {kind!r}", field="kind")
    return _renamed(failed, case)


# ----------------------------------------------------------------------------- transient
TRANSIENT_KINDS = ("rotor_out", "motor_limited", "motor_stuck", "motor_lag", "sensor_failed")


@dataclass(frozen=True, eq=False)
class FailureTransient:
    """The response of the trimmed aircraft to a sudden failure.

    Excursions are the largest absolute deviations from the pre-failure trim after the
    failure; the aircraft has recovered when ``|Δφ|, |Δθ| <= attitude_band_deg`` and
    ``|p|, |q|, |r| <= rate_band_deg_s`` from some time to the end of the record, and for at
    least ``hold_s``.

    Attributes
    ----------
    case_id, kind, mhqrm_row : str
    t_fail_s : float
        Time of the failure [s].
    detection_delay_s : float or None
        Delay from the failure to the mixer re-allocation [s] (rotor out only).
    peak_phi_deg, peak_theta_deg, peak_psi_deg : float
        Peak attitude excursions [deg].
    peak_p_deg_s, peak_q_deg_s, peak_r_deg_s : float
        Peak body-rate excursions [deg/s].
    peak_height_loss_m : float
        Largest height lost below the height at the failure [m] (0 when it only climbs).
    time_to_recover_s : float or None
        From the failure to re-entering the band for good [s]; None when undefined.
    reason : str or None
        Why ``time_to_recover_s`` is undefined.
    time_to_depart_s : float or None
        From the failure to the first ``|Δφ|`` or ``|Δθ|`` beyond ``departure_deg`` [s]; None
        when it stays within.
    saturation_fraction : float
        Fraction of the time after the failure with a rotor speed command at a limit [-].
    min_headroom_pct : float
        Smallest ``100 (omega_max - omega) / omega_max`` of a working rotor after the failure [%].
    failed_trim : dict or None
        The failed aircraft's own trim at the same condition (``theta_deg``, ``phi_deg`` and
        per-rotor throttles), or None with the trim error in ``failed_trim_error``.
    failed_trim_error : str or None
    attitude_band_deg, rate_band_deg_s, hold_s : float
        The recovery band and how long it must hold.
    departure_deg : float
        Attitude excursion counted as a departure [deg].
    t_s : numpy.ndarray, shape (n_t,)
    x : numpy.ndarray, shape (n_t, n_states)
        The state history (nominal state layout).
    state_names : tuple of str
    """

    case_id: str
    kind: str
    mhqrm_row: str
    t_fail_s: float
    detection_delay_s: float | None
    peak_phi_deg: float
    peak_theta_deg: float
    peak_psi_deg: float
    peak_p_deg_s: float
    peak_q_deg_s: float
    peak_r_deg_s: float
    peak_height_loss_m: float
    time_to_recover_s: float | None
    reason: str | None
    time_to_depart_s: float | None
    saturation_fraction: float
    min_headroom_pct: float
    failed_trim: dict | None
    failed_trim_error: str | None
    attitude_band_deg: float
    rate_band_deg_s: float
    hold_s: float
    departure_deg: float
    t_s: np.ndarray
    x: np.ndarray
    state_names: tuple[str, ...]

    def to_dict(self) -> dict:
        """The scalar results (no histories)."""
        skip = {"t_s", "x", "state_names"}
        return {
            f.name: getattr(self, f.name) for f in dataclasses.fields(self) if f.name not in skip
        }


class _SwitchedLoop:
    """The nominal closed loop until ``t_fail``, then the failed one(s) (a DelayedSystem).

    ``phases`` are ``(t_start, system, keep)``: from ``t_start`` on, ``system`` runs on the
    states ``keep`` of the nominal state vector (all when None); a dropped rotor state spins
    down with the motor time constant and produces no load.
    """

    def __init__(self, nominal: ClosedLoopVehicle, phases, dropped: int | None, tau_s: float):
        self.nominal = nominal
        self.phases = phases
        self.dropped = dropped
        self.tau_s = tau_s
        self.n_states = nominal.n_states
        self.n_inputs = nominal.n_inputs
        self.n_delays = nominal.n_delays
        self.delays_s = nominal.delays_s
        for _, system, _ in phases:
            if not np.array_equal(system.delays_s, nominal.delays_s):
                raise InputError("a failure transient cannot change the delays", field="kind")

    def phase(self, t: float):
        chosen = (None, self.nominal, None)
        for entry in self.phases:
            if t >= entry[0] - 1e-9:
                chosen = entry
        return chosen

    def derivative(self, t, x, u, w):
        _, system, keep = self.phase(t)
        if keep is None:
            return system.derivative(t, x, u, w)
        out = np.empty_like(x)
        out[:, keep] = system.derivative(t, x[:, keep], u, w)
        out[:, self.dropped] = -x[:, self.dropped] / self.tau_s
        return out

    def delay_inputs(self, t, x, u, w):
        _, system, keep = self.phase(t)
        return system.delay_inputs(t, x if keep is None else x[:, keep], u, w)

    def rotor_margins(self, t_s: np.ndarray, x: np.ndarray, w: np.ndarray):
        """Per time: any working rotor command at a limit, and the smallest headroom [%]."""
        n_t = t_s.size
        at_limit = np.zeros(n_t, dtype=bool)
        headroom = np.full(n_t, np.inf)
        for k in range(n_t):
            _, system, keep = self.phase(float(t_s[k]))
            xs = x[k : k + 1] if keep is None else x[k : k + 1, keep]
            cmd, _ = system.actuator_commands(xs, np.zeros((1, self.n_inputs)), w[k : k + 1])
            veh = system.vehicle
            omega = xs[0, veh.rotor_slice]
            # a stuck rotor (speed range pinned) is not a working rotor
            working = veh.omega_max_rad_s - veh.omega_min_rad_s > 1e-6 * veh.omega_max_rad_s
            limit = np.isclose(cmd[0], veh.omega_max_rad_s, rtol=1e-9) | np.isclose(
                cmd[0], veh.omega_min_rad_s, rtol=1e-9
            )
            at_limit[k] = bool(limit[working].any())
            room = 100.0 * (veh.omega_max_rad_s - omega) / veh.omega_max_rad_s
            headroom[k] = float(np.min(room[working]))
        return at_limit, headroom


def failure_transient(
    aircraft: Aircraft,
    case,
    condition: TrimCondition | TrimResult | None = None,
    *,
    t_fail_s: float = 0.5,
    duration_s: float = 6.0,
    dt_s: float = 0.005,
    detection_delay_s: float | None = None,
    attitude_band_deg: float = 1.0,
    rate_band_deg_s: float = 2.0,
    hold_s: float = 1.0,
    departure_deg: float = 30.0,
    wind=None,
) -> FailureTransient:
    """Simulate a sudden failure from the nominal trim (pilot hands off: zero stick inputs).

    One sample (the nominal parameters); ``wind``, when given, must hold one sample too.

    The nominal aircraft is trimmed at ``condition`` (default hover) and flown by its control
    laws; at ``t_fail_s`` the failure happens. Rotor out: the rotor's loads vanish at once
    (thrust to zero), the mixer keeps the intact allocation (the failed rotor's share is lost)
    until ``t_fail_s + detection_delay_s`` (default: the case's ``detection_delay_s``), then
    switches to the re-allocated mixer of :func:`apply_failure`. The other kinds switch to the
    failed aircraft at ``t_fail_s``. Switch times take effect at the RK4 stages at or after
    them (within one step ``dt_s``). A failure that leaves the trim unchanged (a slower motor,
    a lost rate signal) gives no transient in calm air: pass a ``wind`` (e.g. a turbulence
    record, :mod:`hqcert.dynamics.wind`) to fly the failure in a disturbance.

    Raises
    ------
    InputError
        Kinds that change the delays or the control-law structure (``added_delay``,
        ``control_law_mode``: analyse the failed aircraft from its own trim), or bad times.
    AnalysisError
        When the nominal aircraft cannot be trimmed, or the simulation diverges.
    """
    if case.kind not in TRANSIENT_KINDS:
        raise InputError(
            f"no sudden-failure transient for kind {case.kind!r} (supported: "
            f"{', '.join(TRANSIENT_KINDS)}); trim and analyse the failed aircraft instead",
            field="kind",
        )
    if not 0.0 <= t_fail_s < duration_s:
        raise InputError("t_fail_s must lie within the record", field="t_fail_s")
    result = (
        condition
        if isinstance(condition, TrimResult)
        else trim(aircraft, condition or TrimCondition())
    )
    failed = apply_failure(aircraft, case)
    nominal = closed_loop_at(aircraft, result, wind=wind)
    veh = nominal.vehicle
    laws = failed.spec.control_laws
    dropped = None
    detection = None
    if case.kind == "rotor_out":
        detection = case.detection_delay_s if detection_delay_s is None else detection_delay_s
        if detection < 0.0:
            raise InputError("detection_delay_s must be >= 0", field="detection_delay_s")
        index = veh.rotor_names.index(case.rotor)
        dropped = N_RIGID + index
        keep = [i for i in range(nominal.n_states) if i != dropped]
        point = TrimPoint(
            np.delete(result.point.x_vehicle, dropped),
            result.point.virtual_n_nm,
            result.point.pusher_omega_rad_s,
        )
        vehicle_failed = build_vehicle(
            failed, altitude_m=result.condition.altitude_m, interference=result.interference
        )
        lost_share = dataclasses.replace(
            vehicle_failed, allocation=np.delete(veh.allocation, index, axis=0)
        )
        phases = [
            (t_fail_s, ClosedLoopVehicle(lost_share, laws, point, wind=wind), keep),
            (t_fail_s + detection, ClosedLoopVehicle(vehicle_failed, laws, point, wind=wind), keep),
        ]
        tau = float(veh.motor_time_constant_s[0, index])
    else:
        phases = [(t_fail_s, closed_loop_at(failed, result, wind=wind), None)]
        tau = 1.0
    system = _SwitchedLoop(nominal, phases, dropped, tau)
    t = np.arange(round(duration_s / dt_s) + 1) * dt_s
    history: TimeHistory = simulate_rk4(
        system,
        nominal.initial_state(1),
        nominal.initial_delay_history(1),
        t,
        np.zeros((t.size, nominal.n_inputs)),
    )
    x = history.x[0]
    after = t >= t_fail_s - 1e-9
    reference = np.zeros(nominal.n_states)
    reference[: nominal.n_vehicle] = result.point.x_vehicle
    dev = x - reference
    att = np.degrees(np.abs(dev[:, [STATE_INDEX[s] for s in ("phi", "theta", "psi")]]))
    rates = np.degrees(np.abs(dev[:, [STATE_INDEX[s] for s in ("p", "q", "r")]]))
    down = STATE_INDEX["z_d"]
    height_loss = float(max(0.0, np.max(x[after, down] - x[after][0, down])))
    inside = (att[:, :2].max(axis=1) <= attitude_band_deg) & (rates.max(axis=1) <= rate_band_deg_s)
    recover, reason = _recovery(t, inside, t_fail_s, hold_s)
    departed = np.flatnonzero(after & (att[:, :2].max(axis=1) > departure_deg))
    depart = float(t[departed[0]] - t_fail_s) if departed.size else None
    at_limit, headroom = system.rotor_margins(t, x, history.w[0])
    failed_trim, failed_trim_error = None, None
    try:
        ft = trim(failed, result.condition)
        failed_trim = {
            "theta_deg": ft.theta_deg,
            "phi_deg": ft.phi_deg,
            "rotor_throttle_pct": dict(
                zip(ft.rotor_names, map(float, ft.rotor_throttle_pct), strict=True)
            ),
        }
    except AnalysisError as exc:
        failed_trim_error = str(exc)
    return FailureTransient(
        case_id=case.id,
        kind=case.kind,
        mhqrm_row=case.mhqrm_row,
        t_fail_s=float(t_fail_s),
        detection_delay_s=None if detection is None else float(detection),
        peak_phi_deg=float(att[after, 0].max()),
        peak_theta_deg=float(att[after, 1].max()),
        peak_psi_deg=float(att[after, 2].max()),
        peak_p_deg_s=float(rates[after, 0].max()),
        peak_q_deg_s=float(rates[after, 1].max()),
        peak_r_deg_s=float(rates[after, 2].max()),
        peak_height_loss_m=height_loss,
        time_to_recover_s=recover,
        reason=reason,
        time_to_depart_s=depart,
        saturation_fraction=float(at_limit[after].mean()),
        min_headroom_pct=float(headroom[after].min()),
        failed_trim=failed_trim,
        failed_trim_error=failed_trim_error,
        attitude_band_deg=float(attitude_band_deg),
        rate_band_deg_s=float(rate_band_deg_s),
        hold_s=float(hold_s),
        departure_deg=float(departure_deg),
        t_s=t,
        x=x,
        state_names=tuple(n for n, _ in nominal.state_signals()),
    )


def _recovery(t: np.ndarray, inside: np.ndarray, t_fail: float, hold_s: float):
    """Time from the failure to the start of the final in-band stretch, or None and why."""
    if not inside[-1]:
        return None, (
            f"not back within the band at the end of the record (t = {t[-1]:g} s); the "
            "aircraft did not recover in the time simulated"
        )
    outside = np.flatnonzero(~inside & (t >= t_fail - 1e-9))
    start = t_fail if outside.size == 0 else float(t[outside[-1] + 1])
    if t[-1] - start < hold_s - 1e-9:
        return None, (
            f"back within the band only for the last {t[-1] - start:.3g} s, less than the "
            f"{hold_s:g} s hold; lengthen the record"
        )
    return start - t_fail, None
