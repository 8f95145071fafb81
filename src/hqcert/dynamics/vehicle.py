"""Nonlinear 6-DOF vehicle: rigid body, rotors and motors, pushers, aero surfaces, interference.

Every function works on a batch of samples: states have shape ``(n_samples, n)`` and parameters
broadcast over the leading sample axis, so a Monte Carlo batch is one call. The loads of all
rotors, pushers and surfaces are evaluated together, as arrays over samples x rotors (or
surfaces), from data stacked once per vehicle (:class:`SurfaceSet`, :func:`point_transfer`,
the look-ups of :mod:`hqcert.dynamics.tables`): the NumPy calls per step do not grow with the
number of surfaces or pushers (the rotor spline tables take one call per rotor type).

State vector (per sample)::

    u v w [m/s]  p q r [rad/s]  phi theta psi [rad]  x_n y_e z_d [m]
    omega of each lift rotor [rad/s]  omega of each pusher [rad/s]

Body axes x forward, y right, z down; Euler angles 3-2-1; position in a local north-east-down
frame. Loads are well defined at zero airspeed: dynamic pressures vanish smoothly and no load
divides by the airspeed.
"""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from scipy.interpolate import RectBivariateSpline

from hqcert.dynamics.atmosphere import GRAVITY_M_S2, density_kg_m3
from hqcert.dynamics.mixer import allocation_matrix
from hqcert.dynamics.rows import rows_times
from hqcert.dynamics.tables import Bilinear, LinearRows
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
class SurfaceSet:
    """All aerodynamic surfaces as arrays over the surface axis (n_surf,), for one-pass loads.

    Coefficients that only horizontal surfaces carry are zero on vertical ones; the dimensional
    factors (area, chord, span) are folded in, so that the loads are these factors times the
    density, a power of the local airspeed and the rate or sideslip (see
    :func:`surface_loads`).

    Attributes
    ----------
    position_m : (n_surf, 3) aerodynamic centres relative to the CG [m]
    transfer : (6, n_surf, 3) their :func:`point_transfer`
    vertical : (n_surf,) True for fins
    area_m2, incidence_rad : (n_surf,)
    table : LinearRows
        Per surface, versus local angle of attack [deg]: cl, cd and cm x chord [m] (zero on fins).
    flap_effect : (n_surf, n_cs) angle-of-attack shift per flap deflection [rad/rad]
    aileron_m3 : (n_surf, n_cs) S b Cl_delta / 2 [m^3/rad]
    lift_q_m3, pitch_q_m4 : (n_surf,) S c CL_q / 4 [m^3/rad], S c^2 Cm_q / 4 [m^4/rad]
    side_beta_m2 : (n_surf,) S CY_beta / 2 [m^2/rad]
    roll_beta_m3, yaw_beta_m3 : (n_surf,) S b Cl_beta / 2, S b Cn_beta / 2 [m^3/rad]
    roll_p_m4, yaw_r_m4 : (n_surf,) S b^2 Cl_p / 4, S b^2 Cn_r / 4 [m^4/rad]
    """

    position_m: np.ndarray
    transfer: np.ndarray
    vertical: np.ndarray
    area_m2: np.ndarray
    incidence_rad: np.ndarray
    table: LinearRows
    flap_effect: np.ndarray
    aileron_m3: np.ndarray
    lift_q_m3: np.ndarray
    pitch_q_m4: np.ndarray
    side_beta_m2: np.ndarray
    roll_beta_m3: np.ndarray
    yaw_beta_m3: np.ndarray
    roll_p_m4: np.ndarray
    yaw_r_m4: np.ndarray


def surface_set(surfaces: Sequence[SurfaceData]) -> SurfaceSet:
    """The surfaces stacked along a surface axis (see :class:`SurfaceSet`)."""

    def stack(name):
        return np.array([getattr(s, name) for s in surfaces], dtype=float)

    vertical = np.array([s.vertical for s in surfaces])
    horizontal = (~vertical).astype(float)
    area, chord, span = stack("area_m2"), stack("chord_m"), stack("span_m")
    return SurfaceSet(
        position_m=stack("position_m"),
        transfer=point_transfer(stack("position_m")),
        vertical=vertical,
        area_m2=area,
        incidence_rad=stack("incidence_rad"),
        table=LinearRows(
            [s.alpha_deg for s in surfaces],
            [
                np.column_stack([s.cl, s.cd, s.cm * s.chord_m * h])
                for s, h in zip(surfaces, horizontal, strict=True)
            ],
        ),
        flap_effect=stack("flap_effect"),
        aileron_m3=(0.5 * area * span * horizontal)[:, None] * stack("aileron_croll_per_rad"),
        lift_q_m3=0.25 * area * chord * stack("cl_q_per_rad") * horizontal,
        pitch_q_m4=0.25 * area * chord**2 * stack("cm_q_per_rad") * horizontal,
        side_beta_m2=0.5 * area * stack("cy_beta_per_rad") * horizontal,
        roll_beta_m3=0.5 * area * span * stack("croll_beta_per_rad") * horizontal,
        yaw_beta_m3=0.5 * area * span * stack("cn_beta_per_rad") * horizontal,
        roll_p_m4=0.25 * area * span**2 * stack("croll_p_per_rad") * horizontal,
        yaw_r_m4=0.25 * area * span**2 * stack("cn_r_per_rad") * horizontal,
    )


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

    @functools.cached_property
    def surface_set(self) -> SurfaceSet | None:
        """The surfaces as one :class:`SurfaceSet`; None without surfaces."""
        return surface_set(self.surfaces) if self.surfaces else None

    @functools.cached_property
    def rotor_transfer(self) -> np.ndarray:
        """:func:`point_transfer` of the rotor hubs (6, n_r, 3)."""
        return point_transfer(self.rotor_position_m)

    @functools.cached_property
    def pusher_transfer(self) -> np.ndarray:
        """:func:`point_transfer` of the pushers (6, n_p, 3)."""
        return point_transfer(self.pusher_position_m)

    @functools.cached_property
    def point_matrix(self) -> np.ndarray:
        """Matrix (3 k, 6) taking body (V, omega) to ``V + omega x r`` at every load point: the
        rotor hubs, the pushers, then the surfaces' aerodynamic centres, x, y, z per point."""
        transfers = [self.rotor_transfer, self.pusher_transfer]
        if self.surface_set is not None:
            transfers.append(self.surface_set.transfer)
        return np.concatenate(transfers, axis=1).reshape(6, -1).T.copy()

    @functools.cached_property
    def pusher_table(self) -> LinearRows:
        """ct and cp of every pusher versus its advance ratio."""
        return LinearRows(
            [advance for advance, _, _ in self.pusher_tables],
            [np.column_stack([ct, cp]) for _, ct, cp in self.pusher_tables],
        )

    @functools.cached_property
    def _interference_groups(self) -> list[tuple[Bilinear, list[tuple[str, str]]]]:
        """The interference tables merged by grid: one interpolant per distinct grid."""
        groups: list[tuple[Bilinear, list[tuple[str, str]]]] = []
        for key, (interp, columns) in self.interference.items():
            names = [(key, c) for c in columns]
            for k, (other, other_names) in enumerate(groups):
                if np.array_equal(other.x, interp.x) and np.array_equal(other.y, interp.y):
                    stacked = np.concatenate([other.values, interp.values], axis=-1)
                    groups[k] = (Bilinear(other.x, other.y, stacked), other_names + names)
                    break
            else:
                groups.append((interp, names))
        return groups

    def interference_columns(
        self, alpha_deg: np.ndarray, speed_sq_m2_s2: np.ndarray
    ) -> dict[tuple[str, str], np.ndarray]:
        """Every interference column, keyed (table, column), at body α [deg] and V² [m²/s²]."""
        out = {}
        for interp, names in self._interference_groups:
            out.update(zip(names, interp(alpha_deg, speed_sq_m2_s2).T, strict=True))
        return out

    @functools.cached_property
    def thrust_limits_n(self) -> tuple[np.ndarray, np.ndarray]:
        """Lowest and highest thrust each lift rotor can be commanded to (n_r,) [N]."""
        low, high = self.omega_limits_rad_s()
        return self.thrust_constant_n_s2 * low**2, self.thrust_constant_n_s2 * high**2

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

    def rows(self, index) -> Vehicle:
        """The vehicle of some samples: the per-sample parameters (mass, inertia, motor time
        constants) at ``index`` (an index array or slice); parameters shared by all samples
        stay shared."""

        def pick(values: np.ndarray) -> np.ndarray:
            return values if values.shape[0] == 1 else values[index]

        return dataclasses.replace(
            self,
            mass_kg=pick(self.mass_kg),
            inertia_kg_m2=pick(self.inertia_kg_m2),
            motor_time_constant_s=pick(self.motor_time_constant_s),
        )

    def omega_limits_rad_s(self) -> tuple[np.ndarray, np.ndarray]:
        """Lowest and highest rotor speed a motor can be commanded to (0 and 0 when off)."""
        return self._omega_limits

    @functools.cached_property
    def _omega_limits(self) -> tuple[np.ndarray, np.ndarray]:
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
    per-rotor thrust (n_s, n_r) and the air-relative body velocity the loads saw (n_s, 3)
    [m/s], whose flow angle and airspeed are there for outputs and checks."""

    force_n: np.ndarray
    moment_nm: np.ndarray
    rotor_thrust_n: np.ndarray
    pusher_thrust_n: np.ndarray
    air_velocity_m_s: np.ndarray

    @property
    def alpha_rad(self) -> np.ndarray:
        """Body angle of attack of the air-relative velocity (n_s,) [rad]."""
        return np.arctan2(self.air_velocity_m_s[:, 2], self.air_velocity_m_s[:, 0])

    @property
    def airspeed_m_s(self) -> np.ndarray:
        """Airspeed (n_s,) [m/s]."""
        return np.linalg.norm(self.air_velocity_m_s, axis=1)


def _columns(*columns: np.ndarray) -> np.ndarray:
    """Equal-length 1-D arrays side by side, (n_s, n_columns)."""
    out = np.empty((columns[0].shape[0], len(columns)))
    for k, column in enumerate(columns):
        out[:, k] = column
    return out


def _moment_of(position: np.ndarray, fx, fy, fz) -> tuple[np.ndarray, ...]:
    """Components of ``sum_k r_k x f_k`` for points ``position`` (k, 3) and forces (n_s, k)."""
    rx, ry, rz = position[:, 0], position[:, 1], position[:, 2]
    return (
        (ry * fz - rz * fy).sum(axis=1),
        (rz * fx - rx * fz).sum(axis=1),
        (rx * fy - ry * fx).sum(axis=1),
    )


def point_transfer(position_m: np.ndarray) -> np.ndarray:
    """Matrix (6, k, 3) taking body (V, omega) to the velocities ``V + omega x r`` of points r."""
    position_m = np.asarray(position_m, dtype=float).reshape(-1, 3)
    rx, ry, rz = position_m[:, 0], position_m[:, 1], position_m[:, 2]
    m = np.zeros((6, len(position_m), 3))
    for i in range(3):
        m[i, :, i] = 1.0
    m[3, :, 1], m[3, :, 2] = -rz, ry  # p
    m[4, :, 0], m[4, :, 2] = rz, -rx  # q
    m[5, :, 0], m[5, :, 1] = -ry, rx  # r
    return m


@dataclass(frozen=True)
class PointVelocities:
    """Air-relative velocity components (n_s, k) [m/s] at the load points of a vehicle
    (:attr:`Vehicle.point_matrix`), by group: lift-rotor hubs, pushers, surfaces."""

    rotors: tuple[np.ndarray, np.ndarray, np.ndarray]
    pushers: tuple[np.ndarray, np.ndarray, np.ndarray]
    surfaces: tuple[np.ndarray, np.ndarray, np.ndarray]


def point_velocities(vehicle: Vehicle, motion: np.ndarray) -> PointVelocities:
    """``V + omega x r`` at every load point, from body (V, omega) rows ``motion`` (n_s, 6)."""
    local = rows_times(motion, vehicle.point_matrix)
    u, v, w = local[:, 0::3], local[:, 1::3], local[:, 2::3]
    n_r = vehicle.n_rotors
    n_rp = n_r + vehicle.n_pushers
    return PointVelocities(
        (u[:, :n_r], v[:, :n_r], w[:, :n_r]),
        (u[:, n_r:n_rp], v[:, n_r:n_rp], w[:, n_r:n_rp]),
        (u[:, n_rp:], v[:, n_rp:], w[:, n_rp:]),
    )


def rotor_loads(
    vehicle: Vehicle,
    hubs: tuple[np.ndarray, np.ndarray, np.ndarray],
    inertial_rates: np.ndarray,
    omega: np.ndarray,
    omega_dot: np.ndarray,
    delta_thrust_n: np.ndarray | None,
):
    """Lift-rotor forces and moments.

    Parameters
    ----------
    hubs : three (n_s, n_r)
        Air-relative velocity components at the hubs [m/s] (:func:`point_velocities`).
    inertial_rates : (n_s, 3)
        Inertial body rates for the gyroscopic moment [rad/s].
    omega, omega_dot : (n_s, n_r)
        Rotor speeds [rad/s] and their rates [rad/s^2] (motor acceleration reaction).
    delta_thrust_n : (n_s, n_r) or None
        Interference thrust changes.
    """
    position = vehicle.rotor_position_m  # (n_r, 3)
    hx, hy, hz = hubs
    radius = vehicle.rotor_radius_m
    tip = np.maximum(omega, 1e-6) * radius  # ΩR
    rho = vehicle.density_kg_m3
    mu = np.hypot(hx, hy) / tip
    lam = -hz / tip
    scale = (rho * np.pi) * (radius * tip) ** 2  # ρ A (ΩR)^2
    thrust = np.empty_like(omega)
    torque = np.empty_like(omega)
    h_over_mu = np.empty_like(omega)
    shape = (omega.shape[0], -1)
    for index, (splines, mu_b, lam_b) in vehicle.rotor_tables:
        m = np.minimum(np.maximum(mu[:, index], mu_b[0]), mu_b[1]).ravel()
        lc = np.minimum(np.maximum(lam[:, index], lam_b[0]), lam_b[1]).ravel()
        thrust[:, index] = splines["ct"].ev(m, lc).reshape(shape)
        torque[:, index] = splines["cq"].ev(m, lc).reshape(shape) * radius[index]
        # H-force per unit mu, continuous as mu -> 0 (ch vanishes with mu)
        m_eval = np.maximum(m, 1e-4)
        h_over_mu[:, index] = (splines["ch"].ev(m_eval, lc) / m_eval).reshape(shape)
    thrust *= scale
    torque *= scale
    h_over_tip = h_over_mu * scale / tip
    if delta_thrust_n is not None:
        thrust = thrust + delta_thrust_n
    fx, fy, fz = -h_over_tip * hx, -h_over_tip * hy, -thrust
    stopped = vehicle.rotor_stopped
    if stopped.any():
        # motor off: no thrust, torque or H-force, the drag of the parked rotor
        drag = -0.5 * rho * np.sqrt(hx**2 + hy**2 + hz**2)
        area = vehicle.stopped_drag_area_m2
        fx = np.where(stopped, drag * hx * area[:, 0], fx)
        fy = np.where(stopped, drag * hy * area[:, 1], fy)
        fz = np.where(stopped, drag * hz * area[:, 2], fz)
        thrust = np.where(stopped, 0.0, thrust)
        torque = np.where(stopped, 0.0, torque)
    mx, my, mz = _moment_of(position, fx, fy, fz)
    spin, inertia = vehicle.rotor_spin, vehicle.rotor_polar_inertia_kg_m2
    mz = mz - (spin * (torque + inertia * omega_dot)).sum(axis=1)
    # gyroscopic moment -omega x (0, 0, H) of the spinning rotors
    momentum = (spin * inertia * omega).sum(axis=1)
    force = _columns(fx.sum(axis=1), fy.sum(axis=1), fz.sum(axis=1))
    moment = _columns(
        mx - inertial_rates[:, 1] * momentum, my + inertial_rates[:, 0] * momentum, mz
    )
    return force, moment, thrust


def pusher_loads(vehicle: Vehicle, axial: np.ndarray, omega: np.ndarray):
    """Pusher thrust along +x and torque reaction about x from the axial air-relative velocity
    at the pushers ``axial`` (n_s, n_p) [m/s]; returns (force, moment, thrust)."""
    n_s = axial.shape[0]
    if not vehicle.n_pushers:
        return np.zeros((n_s, 3)), np.zeros((n_s, 3)), np.zeros((n_s, 0))
    position = vehicle.pusher_position_m
    rev_s = np.maximum(omega, 0.0) / (2 * np.pi)
    d = vehicle.pusher_diameter_m
    coefficients = vehicle.pusher_table(axial / np.maximum(rev_s * d, 1e-9))  # ct, cp
    base = vehicle.density_kg_m3 * rev_s**2 * d**4
    thrust = coefficients[..., 0] * base
    torque = coefficients[..., 1] * base * d / (2 * np.pi)
    moment = _columns(
        -(vehicle.pusher_spin * torque).sum(axis=1),
        (position[:, 2] * thrust).sum(axis=1),
        -(position[:, 1] * thrust).sum(axis=1),
    )
    force = np.zeros((n_s, 3))
    force[:, 0] = thrust.sum(axis=1)
    return force, moment, thrust


def surface_loads(
    vehicle: Vehicle,
    local: tuple[np.ndarray, np.ndarray, np.ndarray],
    rates: np.ndarray,
    deflection_rad: np.ndarray | None = None,
):
    """Aerodynamic loads of every surface from its coefficient table (and derivatives), from the
    air-relative velocity components at the surfaces ``local`` (three (n_s, n_surf) [m/s],
    :func:`point_velocities`) and the air-relative body rates ``rates`` (n_s, 3) [rad/s].

    All surfaces are evaluated together (arrays over samples x surfaces, see
    :class:`SurfaceSet`). A horizontal surface's angle of attack is that of the flow in the
    x-z plane; a vertical surface (fin) takes the local sideslip as its angle of attack and its
    lift is a side force. Rate and sideslip derivatives act on horizontal surfaces in
    dimensional form (no division by the airspeed).

    ``deflection_rad`` (n_cs,) or (n_s, n_cs): control-surface deflections [rad]; default the
    vehicle's trim deflections.
    """
    deflection = vehicle.deflection_rad if deflection_rad is None else deflection_rad
    n_s = rates.shape[0]
    s = vehicle.surface_set
    if s is None:
        return np.zeros((n_s, 3)), np.zeros((n_s, 3))
    rho = vehicle.density_kg_m3
    lu, lv, lw = local  # (n_s, n_surf)
    normal = np.where(s.vertical, lv, lw)
    speed_sq = lu**2 + normal**2
    speed = np.sqrt(speed_sq)
    angle = np.arctan2(normal, lu)
    qbar_s = (0.5 * rho * s.area_m2) * speed_sq
    local_deg = np.degrees(angle + s.incidence_rad + rows_times(deflection, s.flap_effect))
    coefficients = s.table(local_deg)  # cl, cd, cm x chord (zero on fins)
    p, q, r = rates[:, 0:1], rates[:, 1:2], rates[:, 2:3]
    rho_v = rho * speed
    lift = coefficients[..., 0] * qbar_s + rho_v * s.lift_q_m3 * q
    drag = coefficients[..., 1] * qbar_s
    pitching = coefficients[..., 2] * qbar_s + rho_v * s.pitch_q_m4 * q
    ca, sa = np.cos(angle), np.sin(angle)
    fx = lift * sa - drag * ca
    fn = -drag * sa - lift * ca
    # sideslip derivatives on sin(beta) (side force) and sin(beta) cos(beta) (moments):
    # linear at small sideslip, bounded in sideways flight
    side = rho * np.sqrt(speed_sq + lv**2) * lv
    moment_base = rho_v * lv
    fy = np.where(s.vertical, fn, 0.0) + s.side_beta_m2 * side
    fz = np.where(s.vertical, 0.0, fn)
    mx = (
        s.roll_beta_m3 * moment_base
        + (rho * speed_sq) * rows_times(deflection, s.aileron_m3)
        + rho_v * s.roll_p_m4 * p
    )
    mz = s.yaw_beta_m3 * moment_base + rho_v * s.yaw_r_m4 * r
    arm_x, arm_y, arm_z = _moment_of(s.position_m, fx, fy, fz)
    force = _columns(fx.sum(axis=1), fy.sum(axis=1), fz.sum(axis=1))
    moment = _columns(mx.sum(axis=1) + arm_x, pitching.sum(axis=1) + arm_y, mz.sum(axis=1) + arm_z)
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
    u, w = velocity[:, 0], velocity[:, 2]
    alpha = np.arctan2(w, u)
    value = vehicle.interference_columns(np.degrees(alpha), u**2 + w**2)
    lift = np.zeros(n_s)
    if "tail" in vehicle.interference:
        lift += value[("tail", "delta_lift_n")]
        moment[:, 1] += value[("tail", "delta_moment_nm")]
    if "wing" in vehicle.interference:
        lift += value[("wing", "delta_lift_n")]
    force[:, 0] = lift * np.sin(alpha)
    force[:, 2] = -lift * np.cos(alpha)
    if "rotors" in vehicle.interference:
        delta_thrust = _columns(
            *(value[("rotors", f"delta_thrust_{name}_n")] for name in vehicle.rotor_names)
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
    motion = x[:, 0:6].copy()  # (V, omega), air-relative
    if air is not None:
        motion[:, 0:3] -= air.velocity_m_s
        if air.rates_rad_s is not None:
            motion[:, 3:6] -= air.rates_rad_s
    velocity, rates = motion[:, 0:3], motion[:, 3:6]
    points = point_velocities(vehicle, motion)
    f_i, m_i, delta_thrust = interference_loads(vehicle, velocity)
    f_r, m_r, thrust = rotor_loads(
        vehicle, points.rotors, x[:, 3:6], x[:, vehicle.rotor_slice], omega_dot, delta_thrust
    )
    f_p, m_p, push = pusher_loads(vehicle, points.pushers[0], x[:, vehicle.pusher_slice])
    f_s, m_s = surface_loads(vehicle, points.surfaces, rates, deflection_rad)
    return Loads(f_i + f_r + f_p + f_s, m_i + m_r + m_p + m_s, thrust, push, velocity)


# ----------------------------------------------------------------------------- rigid body
def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross product of (n_s, 3) rows, without ``np.cross``'s overhead."""
    a0, a1, a2 = a[:, 0], a[:, 1], a[:, 2]
    b0, b1, b2 = b[:, 0], b[:, 1], b[:, 2]
    return _columns(a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0)


def rigid_body_derivative(
    vehicle: Vehicle, x: np.ndarray, force: np.ndarray, moment: np.ndarray
) -> np.ndarray:
    """Time derivative of the 12 rigid-body states for body-axis loads (gravity added here)."""
    u, v, w = x[:, 0], x[:, 1], x[:, 2]
    rates = x[:, 3:6]
    p, q, r = rates[:, 0], rates[:, 1], rates[:, 2]
    sine, cosine = np.sin(x[:, 6:9]), np.cos(x[:, 6:9])
    sphi, sth, spsi = sine[:, 0], sine[:, 1], sine[:, 2]
    cphi, cth, cpsi = cosine[:, 0], cosine[:, 1], cosine[:, 2]
    out = np.empty((x.shape[0], N_RIGID))
    g_cth = GRAVITY_M_S2 * cth
    gravity = _columns(-GRAVITY_M_S2 * sth, sphi * g_cth, cphi * g_cth)
    out[:, 0:3] = force / vehicle.mass_kg[:, None] + gravity - _cross(rates, x[:, 0:3])
    h = np.einsum("...ij,...j->...i", vehicle.inertia_kg_m2, rates)
    out[:, 3:6] = np.einsum("...ij,...j->...i", vehicle.inverse_inertia, moment - _cross(rates, h))
    yaw_part = q * sphi + r * cphi
    out[:, 6] = p + yaw_part * sth / cth
    out[:, 7] = q * cphi - r * sphi
    out[:, 8] = yaw_part / cth
    # body to NED
    out[:, 9] = (
        cth * cpsi * u
        + (sphi * sth * cpsi - cphi * spsi) * v
        + (cphi * sth * cpsi + sphi * spsi) * w
    )
    out[:, 10] = (
        cth * spsi * u
        + (sphi * sth * spsi + cphi * cpsi) * v
        + (cphi * sth * spsi - sphi * cpsi) * w
    )
    out[:, 11] = -sth * u + sphi * cth * v + cphi * cth * w
    return out


def climb_rate_m_s(x: np.ndarray) -> np.ndarray:
    """Rate of climb ḣ = −ż_d [m/s] of states (n_s, n)."""
    u, v, w = x[:, 0], x[:, 1], x[:, 2]
    phi, theta = x[:, 6], x[:, 7]
    return -(-np.sin(theta) * u + np.sin(phi) * np.cos(theta) * v + np.cos(phi) * np.cos(theta) * w)
