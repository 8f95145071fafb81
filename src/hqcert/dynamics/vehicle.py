"""Nonlinear 6-DOF vehicle: rigid body, rotors and motors, pushers, aero surfaces, interference.

Every function works on a batch of samples: states have shape ``(n_samples, n)`` and parameters
broadcast over the leading sample axis, so a Monte Carlo batch is one call.

State vector (per sample)::

    u v w [m/s]  p q r [rad/s]  phi theta psi [rad]  x_n y_e z_d [m]
    omega of each lift rotor [rad/s]  omega of each pusher [rad/s]

Body axes x forward, y right, z down; Euler angles 3-2-1; position in a local north-east-down
frame. Loads are well defined at zero airspeed: dynamic pressures vanish smoothly and no load
divides by the airspeed.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from scipy.interpolate import RectBivariateSpline

from hqcert.dynamics.atmosphere import GRAVITY_M_S2, density_kg_m3
from hqcert.dynamics.mixer import allocation_matrix
from hqcert.errors import InputError
from hqcert.model.load import Aircraft, Grid2D

RIGID_STATES = (
    ("u", "m/s"),
    ("v", "m/s"),
    ("w", "m/s"),
    ("p", "rad/s"),
    ("q", "rad/s"),
    ("r", "rad/s"),
    ("phi", "rad"),
    ("theta", "rad"),
    ("psi", "rad"),
    ("x_n", "m"),
    ("y_e", "m"),
    ("z_d", "m"),
)
N_RIGID = len(RIGID_STATES)
#: Rigid-body state name → its index in the state vector.
STATE_INDEX = {name: i for i, (name, _) in enumerate(RIGID_STATES)}


@dataclass(frozen=True)
class SurfaceData:
    """One aerodynamic surface, positions relative to the CG [m]."""

    name: str
    vertical: bool
    area_m2: float
    chord_m: float
    span_m: float
    position_m: np.ndarray
    incidence_rad: float
    alpha_deg: np.ndarray
    cl: np.ndarray
    cd: np.ndarray
    cm: np.ndarray
    cl_q_per_rad: float
    cm_q_per_rad: float
    croll_p_per_rad: float
    cn_r_per_rad: float
    cy_beta_per_rad: float
    croll_beta_per_rad: float
    cn_beta_per_rad: float
    flap_effect: np.ndarray
    aileron_croll_per_rad: np.ndarray


@dataclass(frozen=True)
class Vehicle:
    """Everything the equations of motion need, built once from an :class:`Aircraft`.

    ``mass_kg`` (n_s,), ``inertia_kg_m2`` (n_s, 3, 3) and ``motor_time_constant_s`` (n_s, n_r)
    carry the sample axis so that uncertain parameters can differ per sample.

    Configuration: ``rotor_stopped`` (n_r,) marks the lift rotors whose motor is off (no thrust,
    only the drag areas ``stopped_drag_area_m2`` (n_r, 3) along body x, y, z); ``deflection_rad``
    (n_cs,) holds the control surfaces ``control_names`` at their trim deflection.
    """

    name: str
    density_kg_m3: float
    mass_kg: np.ndarray
    inertia_kg_m2: np.ndarray
    rotor_names: tuple[str, ...]
    rotor_position_m: np.ndarray
    rotor_spin: np.ndarray
    rotor_radius_m: np.ndarray
    rotor_polar_inertia_kg_m2: np.ndarray
    motor_time_constant_s: np.ndarray
    omega_min_rad_s: np.ndarray
    omega_max_rad_s: np.ndarray
    omega_rate_max_rad_s2: np.ndarray
    rotor_tables: tuple
    allocation: np.ndarray
    thrust_constant_n_s2: np.ndarray
    pusher_names: tuple[str, ...]
    pusher_position_m: np.ndarray
    pusher_spin: np.ndarray
    pusher_diameter_m: np.ndarray
    pusher_time_constant_s: np.ndarray
    pusher_omega_max_rad_s: np.ndarray
    pusher_tables: tuple
    surfaces: tuple[SurfaceData, ...]
    interference: dict = field(default_factory=dict)
    rotor_stopped: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=bool))
    stopped_drag_area_m2: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    control_names: tuple[str, ...] = ()
    control_limit_rad: np.ndarray = field(default_factory=lambda: np.zeros(0))
    deflection_rad: np.ndarray = field(default_factory=lambda: np.zeros(0))

    @functools.cached_property
    def inverse_inertia(self) -> np.ndarray:
        """Inverse inertia tensors (n_s, 3, 3) [1/(kg m^2)]."""
        return np.linalg.inv(self.inertia_kg_m2)

    @property
    def n_rotors(self) -> int:
        return len(self.rotor_names)

    @property
    def n_pushers(self) -> int:
        return len(self.pusher_names)

    @property
    def n_states(self) -> int:
        return N_RIGID + self.n_rotors + self.n_pushers

    @property
    def n_samples(self) -> int:
        return self.mass_kg.shape[0]

    def state_signals(self) -> list[tuple[str, str]]:
        """(name, unit) of every state."""
        return [
            *RIGID_STATES,
            *((f"omega_{n}", "rad/s") for n in self.rotor_names),
            *((f"omega_{n}", "rad/s") for n in self.pusher_names),
        ]

    def omega_limits_rad_s(self) -> tuple[np.ndarray, np.ndarray]:
        """Lowest and highest rotor speed a motor can be commanded to (0 and 0 when off)."""
        stopped = self.rotor_stopped
        return (
            np.where(stopped, 0.0, self.omega_min_rad_s),
            np.where(stopped, 0.0, self.omega_max_rad_s),
        )

    @property
    def rotor_slice(self) -> slice:
        return slice(N_RIGID, N_RIGID + self.n_rotors)

    @property
    def pusher_slice(self) -> slice:
        return slice(N_RIGID + self.n_rotors, self.n_states)


def build_vehicle(
    aircraft: Aircraft,
    *,
    altitude_m: float = 0.0,
    interference: bool | None = None,
    n_samples: int = 1,
    stopped_rotors: Sequence[str] = (),
    deflection_rad: Sequence[float] | None = None,
) -> Vehicle:
    """Vehicle data from a loaded aircraft.

    Parameters
    ----------
    aircraft : Aircraft
        The loaded model.
    altitude_m : float
        Altitude for the ISA density [m].
    interference : bool, optional
        Use the rotor-wake interference tables; default: the model file's ``enabled`` flag.
    n_samples : int
        Size of the sample axis of the per-sample parameters.
    stopped_rotors : sequence of str
        Lift rotors whose motor is off (each type needs its ``stopped`` drag). With every lift
        rotor stopped the rotor-wake interference tables (measured with the rotors turning) are
        not used.
    deflection_rad : sequence of float, optional
        Deflection of each control surface in model-file order [rad]; default zero.

    Raises
    ------
    InputError
        For an unknown rotor name or a stopped rotor without ``stopped`` data.
    """
    spec = aircraft.spec
    rho = float(density_kg_m3(altitude_m))
    rotors = aircraft.lift_rotors
    radius = np.array([r.radius_m for r in rotors])
    area = np.pi * radius**2
    ct0 = np.array([r.performance.coefficient("ct", 0.0, 0.0) for r in rotors])
    cg = np.asarray(spec.mass.cg_m)
    groups: dict[int, list[int]] = {}
    for i, rotor in enumerate(rotors):
        groups.setdefault(id(rotor.performance), []).append(i)
    tables = tuple(
        (np.array(index), _rotor_splines(rotors[index[0]].performance.grid))
        for index in groups.values()
    )
    pushers = spec.pushers
    pusher_types = [spec.pusher_types[p.type] for p in pushers]
    pusher_tables = []
    for p in pusher_types:
        frame = _pusher_table(aircraft, p)
        pusher_tables.append(frame)
    controls = spec.control_surfaces
    surfaces = tuple(
        _surface(s, aircraft.surface_tables[s.name], cg, controls) for s in spec.surfaces
    )
    deflection = np.zeros(len(controls)) if deflection_rad is None else np.asarray(deflection_rad)
    if deflection.shape != (len(controls),):
        raise InputError(f"deflection_rad needs {len(controls)} values, one per control surface")
    stopped = _stopped_mask(rotors, stopped_rotors)
    use_interference = spec.interference.enabled if interference is None else interference
    inter = {}
    if use_interference and not stopped.all():
        inter = {key: _grid_interpolator(grid) for key, grid in aircraft.interference.items()}
    ones = np.ones(n_samples)
    motor = [r.kind.motor for r in rotors]
    return Vehicle(
        name=aircraft.name,
        density_kg_m3=rho,
        mass_kg=spec.mass.mass_kg * ones,
        inertia_kg_m2=np.broadcast_to(aircraft.inertia_kg_m2, (n_samples, 3, 3)).copy(),
        rotor_names=tuple(r.name for r in rotors),
        rotor_position_m=np.array([r.position_m for r in rotors]),
        rotor_spin=np.array([r.spin_sign for r in rotors], dtype=float),
        rotor_radius_m=radius,
        rotor_polar_inertia_kg_m2=np.array([r.kind.polar_inertia_kg_m2 for r in rotors]),
        motor_time_constant_s=np.outer(ones, [m.time_constant_s for m in motor]),
        omega_min_rad_s=np.array([m.omega_min_rad_s for m in motor]),
        omega_max_rad_s=np.array([m.omega_max_rad_s for m in motor]),
        omega_rate_max_rad_s2=np.array([m.omega_rate_max_rad_s2 or np.inf for m in motor]),
        rotor_tables=tables,
        allocation=allocation_matrix(aircraft),
        thrust_constant_n_s2=ct0 * rho * area * radius**2,
        pusher_names=tuple(p.name for p in pushers),
        pusher_position_m=np.array([np.asarray(p.position_m) - cg for p in pushers]).reshape(-1, 3),
        pusher_spin=np.array([1.0 if p.spin == "cw" else -1.0 for p in pushers]),
        pusher_diameter_m=np.array([t.diameter_m for t in pusher_types]),
        pusher_time_constant_s=np.array([t.motor.time_constant_s for t in pusher_types]),
        pusher_omega_max_rad_s=np.array([t.motor.omega_max_rad_s for t in pusher_types]),
        pusher_tables=tuple(pusher_tables),
        surfaces=surfaces,
        interference=inter,
        rotor_stopped=stopped,
        stopped_drag_area_m2=np.array(
            [
                (s.in_plane_drag_area_m2, s.in_plane_drag_area_m2, s.normal_drag_area_m2)
                if (s := r.kind.stopped) is not None
                else (0.0, 0.0, 0.0)
                for r in rotors
            ]
        ),
        control_names=tuple(c.name for c in controls),
        control_limit_rad=np.radians([c.limit_deg for c in controls]),
        deflection_rad=deflection.astype(float),
    )


def _stopped_mask(rotors, names: Sequence[str]) -> np.ndarray:
    """Boolean mask of the stopped lift rotors; InputError for unknown or unequipped rotors."""
    known = [r.name for r in rotors]
    unknown = sorted(set(names) - set(known))
    if unknown:
        raise InputError(f"stopped rotors {unknown} are not lift rotors; known: {known}")
    mask = np.array([r.name in names for r in rotors], dtype=bool)
    missing = [r.name for r, m in zip(rotors, mask, strict=True) if m and r.kind.stopped is None]
    if missing:
        raise InputError(
            f"lift rotors {missing} cannot be stopped: their type gives no 'stopped' drag"
        )
    return mask


def _rotor_splines(grid: Grid2D):
    """Bicubic splines of ct, cq, ch on (mu, lambda_c), with the table bounds."""
    kx, ky = min(3, len(grid.x) - 1), min(3, len(grid.y) - 1)
    splines = {
        name: RectBivariateSpline(grid.x, grid.y, grid.values[name], kx=kx, ky=ky)
        for name in ("ct", "cq", "ch")
    }
    return splines, (grid.x[0], grid.x[-1]), (grid.y[0], grid.y[-1])


class Bilinear:
    """Bilinear interpolation of stacked columns on a rectangular grid, clipped at its edges.

    Parameters
    ----------
    x, y : (nx,), (ny,)
        Strictly increasing breakpoints.
    values : (nx, ny, n_columns)
    """

    def __init__(self, x: np.ndarray, y: np.ndarray, values: np.ndarray):
        self.x, self.y, self.values = x, y, values

    @staticmethod
    def _cell(breaks: np.ndarray, query: np.ndarray):
        query = np.clip(query, breaks[0], breaks[-1])
        i = np.clip(np.searchsorted(breaks, query) - 1, 0, breaks.size - 2)
        return i, (query - breaks[i]) / (breaks[i + 1] - breaks[i])

    def __call__(self, xq: np.ndarray, yq: np.ndarray) -> np.ndarray:
        """Values at the query points, shape (n, n_columns)."""
        i, tx = self._cell(self.x, xq)
        j, ty = self._cell(self.y, yq)
        v = self.values
        tx, ty = tx[:, None], ty[:, None]
        return (
            (1 - tx) * (1 - ty) * v[i, j]
            + tx * (1 - ty) * v[i + 1, j]
            + (1 - tx) * ty * v[i, j + 1]
            + tx * ty * v[i + 1, j + 1]
        )


def _grid_interpolator(grid: Grid2D):
    """Interference interpolant on (alpha_deg, airspeed squared) and its column names.

    Linear in the square of the airspeed, i.e. in dynamic pressure, so that offsets that vanish
    at zero airspeed do so smoothly (no kink in the derivatives at hover).
    """
    columns = tuple(grid.values)
    stacked = np.stack([grid.values[c] for c in columns], axis=-1)
    return Bilinear(grid.x, grid.y**2, stacked), columns


def _pusher_table(aircraft: Aircraft, kind) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    from hqcert.model.files import read_csv_table

    frame = read_csv_table(aircraft.folder / kind.performance_table.path)
    return (frame["advance_ratio"].to_numpy(), frame["ct"].to_numpy(), frame["cp"].to_numpy())


def _surface(spec, table: dict[str, np.ndarray], cg: np.ndarray, controls) -> SurfaceData:
    if spec.dynamic.cl_alphadot_per_rad or spec.dynamic.cm_alphadot_per_rad:
        raise InputError(
            f"surfaces: {spec.name}: alpha-dot derivatives are not modelled by the flight model; "
            "leave cl_alphadot_per_rad and cm_alphadot_per_rad at 0"
        )
    on_surface = [spec.name in c.surfaces for c in controls]
    return SurfaceData(
        name=spec.name,
        vertical=spec.orientation == "vertical",
        area_m2=spec.area_m2,
        chord_m=spec.chord_m,
        span_m=spec.span_m,
        position_m=np.asarray(spec.position_m) - cg,
        incidence_rad=np.radians(spec.incidence_deg),
        alpha_deg=table["alpha_deg"],
        cl=table["cl"],
        cd=table["cd"],
        cm=table["cm"],
        cl_q_per_rad=spec.dynamic.cl_q_per_rad,
        cm_q_per_rad=spec.dynamic.cm_q_per_rad,
        croll_p_per_rad=spec.dynamic.croll_p_per_rad,
        cn_r_per_rad=spec.dynamic.cn_r_per_rad,
        cy_beta_per_rad=spec.lateral.cy_beta_per_rad,
        croll_beta_per_rad=spec.lateral.croll_beta_per_rad,
        cn_beta_per_rad=spec.lateral.cn_beta_per_rad,
        flap_effect=np.array(
            [
                c.effectiveness if on and c.kind == "flap" else 0.0
                for c, on in zip(controls, on_surface, strict=True)
            ]
        ),
        aileron_croll_per_rad=np.array(
            [
                c.croll_per_rad if on and c.kind == "aileron" else 0.0
                for c, on in zip(controls, on_surface, strict=True)
            ]
        ),
    )


# ----------------------------------------------------------------------------- loads
@dataclass(frozen=True)
class Loads:
    """Forces [N] and moments about the CG [N m] in body axes, shape (n_s, 3) each, with the
    per-rotor thrust (n_s, n_r) and the flow angles used (for outputs and checks)."""

    force_n: np.ndarray
    moment_nm: np.ndarray
    rotor_thrust_n: np.ndarray
    pusher_thrust_n: np.ndarray
    alpha_rad: np.ndarray
    airspeed_m_s: np.ndarray


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross product over the last axis (broadcasting), without ``np.cross``'s overhead."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


def _clip_to(values: np.ndarray, bounds: tuple[float, float]) -> np.ndarray:
    return np.clip(values, bounds[0], bounds[1])


def rotor_loads(
    vehicle: Vehicle,
    velocity: np.ndarray,
    rates: np.ndarray,
    omega: np.ndarray,
    omega_dot: np.ndarray,
    delta_thrust_n: np.ndarray | None,
    inertial_rates: np.ndarray | None = None,
):
    """Lift-rotor forces and moments.

    Parameters
    ----------
    velocity, rates : (n_s, 3)
        Air-relative body velocity [m/s] and body rates [rad/s].
    inertial_rates : (n_s, 3), optional
        Inertial body rates for the gyroscopic moment [rad/s]; default ``rates`` (calm air).
    omega, omega_dot : (n_s, n_r)
        Rotor speeds [rad/s] and their rates [rad/s^2] (motor acceleration reaction).
    delta_thrust_n : (n_s, n_r) or None
        Interference thrust changes.
    """
    r = vehicle.rotor_position_m  # (n_r, 3)
    hub = velocity[:, None, :] + _cross(rates[:, None, :], r[None])  # (n_s, n_r, 3)
    tip = np.maximum(omega, 1e-6) * vehicle.rotor_radius_m  # ΩR
    area = np.pi * vehicle.rotor_radius_m**2
    rho = vehicle.density_kg_m3
    edge = np.hypot(hub[..., 0], hub[..., 1])
    mu = edge / tip
    lam = -hub[..., 2] / tip
    scale = rho * area * tip**2  # ρ A (ΩR)^2
    thrust = np.empty_like(omega)
    torque = np.empty_like(omega)
    h_over_mu = np.empty_like(omega)
    for index, (splines, mu_b, lam_b) in vehicle.rotor_tables:
        m = _clip_to(mu[:, index], mu_b).ravel()
        lc = _clip_to(lam[:, index], lam_b).ravel()
        shape = (omega.shape[0], index.size)
        thrust[:, index] = splines["ct"].ev(m, lc).reshape(shape) * scale[:, index]
        torque[:, index] = (
            splines["cq"].ev(m, lc).reshape(shape) * scale[:, index] * vehicle.rotor_radius_m[index]
        )
        # H-force per unit mu, continuous as mu -> 0 (ch vanishes with mu)
        m_eval = np.maximum(m, 1e-4)
        h_over_mu[:, index] = (splines["ch"].ev(m_eval, lc) / m_eval).reshape(shape) * scale[
            :, index
        ]
    if delta_thrust_n is not None:
        thrust = thrust + delta_thrust_n
    force = np.zeros_like(hub)
    force[..., 0] = -h_over_mu * hub[..., 0] / tip
    force[..., 1] = -h_over_mu * hub[..., 1] / tip
    force[..., 2] = -thrust
    stopped = vehicle.rotor_stopped
    if stopped.any():
        # motor off: no thrust, torque or H-force, the drag of the parked rotor
        drag = -0.5 * rho * np.linalg.norm(hub, axis=-1, keepdims=True) * hub
        force = np.where(stopped[:, None], drag * vehicle.stopped_drag_area_m2, force)
        thrust = np.where(stopped, 0.0, thrust)
        torque = np.where(stopped, 0.0, torque)
    moment = _cross(np.broadcast_to(r, force.shape), force)
    reaction = torque + vehicle.rotor_polar_inertia_kg_m2 * omega_dot
    moment[..., 2] -= vehicle.rotor_spin * reaction
    spin_momentum = (vehicle.rotor_spin * vehicle.rotor_polar_inertia_kg_m2 * omega).sum(axis=1)
    gyro = np.zeros_like(rates)
    gyro[:, 2] = spin_momentum
    body_rates = rates if inertial_rates is None else inertial_rates
    return force.sum(axis=1), moment.sum(axis=1) - _cross(body_rates, gyro), thrust


def pusher_loads(vehicle: Vehicle, velocity: np.ndarray, rates: np.ndarray, omega: np.ndarray):
    """Pusher thrust along +x and torque reaction about x; returns (force, moment, thrust)."""
    n_s = velocity.shape[0]
    force = np.zeros((n_s, 3))
    moment = np.zeros((n_s, 3))
    thrust_all = np.zeros((n_s, vehicle.n_pushers))
    rho = vehicle.density_kg_m3
    for i, (advance, ct, cp) in enumerate(vehicle.pusher_tables):
        r = vehicle.pusher_position_m[i]
        axial = velocity[:, 0] + _cross(rates, np.broadcast_to(r, rates.shape))[:, 0]
        rev_s = np.maximum(omega[:, i], 0.0) / (2 * np.pi)
        d = vehicle.pusher_diameter_m[i]
        j = np.clip(axial / np.maximum(rev_s * d, 1e-9), advance[0], advance[-1])
        thrust = np.interp(j, advance, ct) * rho * rev_s**2 * d**4
        torque = np.interp(j, advance, cp) * rho * rev_s**2 * d**5 / (2 * np.pi)
        f = np.zeros((n_s, 3))
        f[:, 0] = thrust
        force += f
        moment += _cross(np.broadcast_to(r, f.shape), f)
        moment[:, 0] -= vehicle.pusher_spin[i] * torque
        thrust_all[:, i] = thrust
    return force, moment, thrust_all


def surface_loads(
    vehicle: Vehicle,
    velocity: np.ndarray,
    rates: np.ndarray,
    deflection_rad: np.ndarray | None = None,
):
    """Aerodynamic loads of every surface from its coefficient table (and derivatives).

    ``deflection_rad`` (n_cs,) or (n_s, n_cs): control-surface deflections [rad]; default the
    vehicle's trim deflections.
    """
    deflection = vehicle.deflection_rad if deflection_rad is None else deflection_rad
    n_s = velocity.shape[0]
    force = np.zeros((n_s, 3))
    moment = np.zeros((n_s, 3))
    rho = vehicle.density_kg_m3
    for s in vehicle.surfaces:
        local = velocity + _cross(rates, np.broadcast_to(s.position_m, rates.shape))
        u, v, w = local[:, 0], local[:, 1], local[:, 2]
        f = np.zeros((n_s, 3))
        m = np.zeros((n_s, 3))
        if s.vertical:
            # the fin's angle of attack is the local sideslip; its lift is a side force
            speed_sq = u**2 + v**2
            angle = np.arctan2(v, u)
            axes = (0, 1)
        else:
            speed_sq = u**2 + w**2
            angle = np.arctan2(w, u)
            axes = (0, 2)
        qbar_s = 0.5 * rho * speed_sq * s.area_m2
        shift = deflection @ s.flap_effect
        local_deg = np.clip(
            np.degrees(angle + s.incidence_rad + shift), s.alpha_deg[0], s.alpha_deg[-1]
        )
        lift = np.interp(local_deg, s.alpha_deg, s.cl) * qbar_s
        drag = np.interp(local_deg, s.alpha_deg, s.cd) * qbar_s
        pitching = np.interp(local_deg, s.alpha_deg, s.cm) * qbar_s * s.chord_m
        if not s.vertical:
            # rate terms in dimensional form, 1/4 rho V S c C_q q: no division by V
            speed = np.sqrt(speed_sq)
            lift = lift + 0.25 * rho * speed * s.area_m2 * s.chord_m * s.cl_q_per_rad * rates[:, 1]
            pitching = pitching + (
                0.25 * rho * speed * s.area_m2 * s.chord_m**2 * s.cm_q_per_rad * rates[:, 1]
            )
        ca, sa = np.cos(angle), np.sin(angle)
        f[:, axes[0]] = -drag * ca + lift * sa
        f[:, axes[1]] = -drag * sa - lift * ca
        if not s.vertical:
            m[:, 1] = pitching
            # sideslip derivatives on sin(beta) (side force) and sin(beta) cos(beta) (moments):
            # linear at small sideslip, bounded in sideways flight, no division by V
            half_rho_s = 0.5 * rho * s.area_m2
            side = half_rho_s * np.sqrt(speed_sq + v**2) * v  # q S sin(beta)
            moment_base = half_rho_s * np.sqrt(speed_sq) * v  # q S sin(beta) cos(beta)
            f[:, 1] += s.cy_beta_per_rad * side
            m[:, 0] += s.croll_beta_per_rad * moment_base * s.span_m
            m[:, 0] += qbar_s * s.span_m * (deflection @ s.aileron_croll_per_rad)
            m[:, 2] += s.cn_beta_per_rad * moment_base * s.span_m
            # roll and yaw damping, 1/4 rho V S b^2 C_p p (and C_r r): no division by V
            rate_base = 0.25 * rho * speed * s.area_m2 * s.span_m**2
            m[:, 0] += rate_base * s.croll_p_per_rad * rates[:, 0]
            m[:, 2] += rate_base * s.cn_r_per_rad * rates[:, 2]
        force += f
        moment += m + _cross(np.broadcast_to(s.position_m, f.shape), f)
    return force, moment


def interference_loads(vehicle: Vehicle, velocity: np.ndarray):
    """Rotor-wake interference offsets versus body α and airspeed (zero when disabled).

    The airspeed is the flow component in the plane of symmetry (the tables come from
    forward flight; sideways flight adds no offsets).

    The tail and wing lift offsets act at the CG along the lift direction; the tail moment
    offset is the pitching moment about the CG. Returns (force, moment, rotor thrust change).
    """
    n_s = velocity.shape[0]
    force = np.zeros((n_s, 3))
    moment = np.zeros((n_s, 3))
    delta_thrust = None
    if not vehicle.interference:
        return force, moment, delta_thrust
    speed = np.hypot(velocity[:, 0], velocity[:, 2])  # freestream in the plane of symmetry
    alpha = np.arctan2(velocity[:, 2], velocity[:, 0])
    alpha_deg = np.degrees(alpha)

    def lookup(key):
        interp, columns = vehicle.interference[key]
        return dict(zip(columns, interp(alpha_deg, speed**2).T, strict=True))

    lift = np.zeros(n_s)
    if "tail" in vehicle.interference:
        tail = lookup("tail")
        lift += tail["delta_lift_n"]
        moment[:, 1] += tail["delta_moment_nm"]
    if "wing" in vehicle.interference:
        lift += lookup("wing")["delta_lift_n"]
    force[:, 0] = lift * np.sin(alpha)
    force[:, 2] = -lift * np.cos(alpha)
    if "rotors" in vehicle.interference:
        rotors = lookup("rotors")
        delta_thrust = np.stack(
            [rotors[f"delta_thrust_{name}_n"] for name in vehicle.rotor_names], axis=1
        )
    return force, moment, delta_thrust


def total_loads(
    vehicle: Vehicle,
    x: np.ndarray,
    omega_dot: np.ndarray,
    air=None,
    deflection_rad: np.ndarray | None = None,
) -> Loads:
    """All external loads except gravity at state ``x`` (n_s, n_states).

    ``deflection_rad``: control-surface deflections (see :func:`surface_loads`).

    ``air`` (an :class:`~hqcert.dynamics.wind.AirMotion`, optional) is the air-mass velocity and
    rotation in body axes: every aerodynamic load then sees ``V - V_w`` and ``omega - omega_w``
    (flow angles and airspeed in the result too); the gyroscopic moments keep the inertial rates.
    """
    velocity, rates = x[:, 0:3], x[:, 3:6]
    inertial_rates = rates
    if air is not None:
        velocity = velocity - air.velocity_m_s
        if air.rates_rad_s is not None:
            rates = rates - air.rates_rad_s
    f_i, m_i, delta_thrust = interference_loads(vehicle, velocity)
    f_r, m_r, thrust = rotor_loads(
        vehicle,
        velocity,
        rates,
        x[:, vehicle.rotor_slice],
        omega_dot,
        delta_thrust,
        inertial_rates=inertial_rates,
    )
    f_p, m_p, push = pusher_loads(vehicle, velocity, rates, x[:, vehicle.pusher_slice])
    f_s, m_s = surface_loads(vehicle, velocity, rates, deflection_rad)
    return Loads(
        f_i + f_r + f_p + f_s,
        m_i + m_r + m_p + m_s,
        thrust,
        push,
        np.arctan2(velocity[:, 2], velocity[:, 0]),
        np.linalg.norm(velocity, axis=1),
    )


# ----------------------------------------------------------------------------- rigid body
def rigid_body_derivative(
    vehicle: Vehicle, x: np.ndarray, force: np.ndarray, moment: np.ndarray
) -> np.ndarray:
    """Time derivative of the 12 rigid-body states for body-axis loads (gravity added here)."""
    u, v, w = x[:, 0], x[:, 1], x[:, 2]
    rates = x[:, 3:6]
    p, q, r = rates[:, 0], rates[:, 1], rates[:, 2]
    phi, theta, psi = x[:, 6], x[:, 7], x[:, 8]
    sphi, cphi, sth, cth = np.sin(phi), np.cos(phi), np.sin(theta), np.cos(theta)
    spsi, cpsi = np.sin(psi), np.cos(psi)
    gravity = GRAVITY_M_S2 * np.stack([-sth, sphi * cth, cphi * cth], axis=1)
    velocity = x[:, 0:3]
    accel = force / vehicle.mass_kg[:, None] + gravity - _cross(rates, velocity)
    h = np.einsum("nij,nj->ni", vehicle.inertia_kg_m2, rates)
    rate_dot = np.einsum("nij,nj->ni", vehicle.inverse_inertia, moment - _cross(rates, h))
    phi_dot = p + (q * sphi + r * cphi) * sth / cth
    theta_dot = q * cphi - r * sphi
    psi_dot = (q * sphi + r * cphi) / cth
    # body to NED
    xn_dot = (
        cth * cpsi * u
        + (sphi * sth * cpsi - cphi * spsi) * v
        + (cphi * sth * cpsi + sphi * spsi) * w
    )
    ye_dot = (
        cth * spsi * u
        + (sphi * sth * spsi + cphi * cpsi) * v
        + (cphi * sth * spsi - sphi * cpsi) * w
    )
    zd_dot = -sth * u + sphi * cth * v + cphi * cth * w
    return np.column_stack([accel, rate_dot, phi_dot, theta_dot, psi_dot, xn_dot, ye_dot, zd_dot])


def climb_rate_m_s(x: np.ndarray) -> np.ndarray:
    """Rate of climb ḣ = −ż_d [m/s] of states (n_s, n)."""
    u, v, w = x[:, 0], x[:, 1], x[:, 2]
    phi, theta = x[:, 6], x[:, 7]
    return -(-np.sin(theta) * u + np.sin(phi) * np.cos(theta) * v + np.cos(phi) * np.cos(theta) * w)
