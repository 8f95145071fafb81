"""Schema of ``aircraft.yaml``: what the aircraft is.

Every quantity carries its unit in its name. Axes: body x forward, y right, z down; positions
are given in the *geometry frame* (origin in the plane of symmetry at the 25 % wing chord, z
down from the wing plane) and converted to CG-relative positions by :class:`Aircraft`.
Tables are CSV files referenced by a path relative to the model folder; they must resolve
inside that folder.
"""

from __future__ import annotations

import itertools
from pathlib import Path
from typing import Annotated, Literal

import numpy as np
from pydantic import Field, ValidationInfo, field_validator, model_validator

from hqcert.schema import FileSchema

PositiveFloat = Annotated[float, Field(gt=0, allow_inf_nan=False)]
NonNegativeFloat = Annotated[float, Field(ge=0, allow_inf_nan=False)]
FiniteFloat = Annotated[float, Field(allow_inf_nan=False)]
Vector3 = tuple[FiniteFloat, FiniteFloat, FiniteFloat]


class TablePath(FileSchema):
    """Reference to a CSV table inside the model folder.

    Parameters
    ----------
    path : str
        File path relative to the folder of ``aircraft.yaml``.
    """

    path: str

    @field_validator("path")
    @classmethod
    def _inside_model_folder(cls, value: str, info: ValidationInfo) -> str:
        folder = (info.context or {}).get("model_folder")
        if folder is None:
            return value
        root = Path(folder).resolve()
        resolved = (root / value).resolve()
        if not resolved.is_relative_to(root):
            raise ValueError(f"table path {value!r} resolves outside the model folder")
        if not resolved.is_file():
            raise ValueError(f"table file {value!r} not found in the model folder")
        return value


class Inertia(FileSchema):
    """Moments and product of inertia about the CG in body axes [kg m^2].

    ``ixz_kg_m2`` is the product ∫ x z dm (the inertia tensor carries −Ixz off the diagonal).
    """

    ixx_kg_m2: PositiveFloat
    iyy_kg_m2: PositiveFloat
    izz_kg_m2: PositiveFloat
    ixz_kg_m2: FiniteFloat = 0.0

    @model_validator(mode="after")
    def _physical(self) -> Inertia:
        tensor = self.tensor()
        eig = np.linalg.eigvalsh(tensor)
        if eig.min() <= 1e-9 * eig.max():
            raise ValueError("inertia tensor is singular or not positive definite")
        a, b, c = sorted(eig)
        if c > a + b + 1e-12:
            raise ValueError("principal moments violate the triangle inequality (Ia + Ib >= Ic)")
        return self

    def tensor(self) -> np.ndarray:
        """The 3x3 inertia tensor [kg m^2]."""
        return np.array(
            [
                [self.ixx_kg_m2, 0.0, -self.ixz_kg_m2],
                [0.0, self.iyy_kg_m2, 0.0],
                [-self.ixz_kg_m2, 0.0, self.izz_kg_m2],
            ]
        )


class MassProperties(FileSchema):
    mass_kg: PositiveFloat
    cg_m: Vector3 = Field(description="CG position in the geometry frame [m]")
    inertia: Inertia


class ReferenceGeometry(FileSchema):
    wing_area_m2: PositiveFloat
    chord_m: PositiveFloat
    span_m: PositiveFloat


class Motor(FileSchema):
    """First-order motor/ESC speed dynamics with limits.

    Parameters
    ----------
    time_constant_s : float
        Time constant of the commanded-to-actual rotor speed response [s].
    omega_min_rad_s, omega_max_rad_s : float
        Rotor speed limits [rad/s]; throttle is 100 % at ``omega_max_rad_s``.
    omega_rate_max_rad_s2 : float, optional
        Rotor acceleration limit [rad/s^2].
    """

    time_constant_s: PositiveFloat
    omega_min_rad_s: NonNegativeFloat
    omega_max_rad_s: PositiveFloat
    omega_rate_max_rad_s2: PositiveFloat | None = None

    @model_validator(mode="after")
    def _limits(self) -> Motor:
        if self.omega_min_rad_s >= self.omega_max_rad_s:
            raise ValueError("omega_min_rad_s must be below omega_max_rad_s")
        return self


class StoppedRotor(FileSchema):
    """Loads of a stopped lift rotor (motor off, blades parked aligned with the flight direction).

    The rotor then carries only drag, ``F = −½ ρ |V| (f_x V_x, f_y V_y, f_z V_z)`` with the hub's
    air-relative body velocity V and no torque.

    Parameters
    ----------
    in_plane_drag_area_m2 : float
        Drag area D/q of edgewise flow (parked blades, hub and motor) [m^2].
    normal_drag_area_m2 : float
        Drag area D/q of flow through the disc (blades as flat plates, hub and motor) [m^2].
    """

    in_plane_drag_area_m2: NonNegativeFloat
    normal_drag_area_m2: NonNegativeFloat


class LiftRotorType(FileSchema):
    """A fixed-pitch lift propeller type.

    ``performance_table`` columns: ``mu`` (edgewise advance ratio V_edge/(ΩR)), ``lambda_c``
    (axial inflow ratio, positive for flow entering from above, i.e. climb: −w/(ΩR)), ``ct``,
    ``cq``, ``ch`` (thrust, torque and H-force coefficients based on ρA(ΩR)^2 and ρA(ΩR)^2 R),
    on a complete rectangular grid. ``stopped``: drag of the stopped rotor, needed to fly with
    its motor off.
    """

    diameter_m: PositiveFloat
    blades: Annotated[int, Field(ge=2)]
    chord_m: PositiveFloat
    performance_table: TablePath
    polar_inertia_kg_m2: PositiveFloat
    motor: Motor
    stopped: StoppedRotor | None = None


class PusherType(FileSchema):
    """A pusher propeller type; ``performance_table`` columns ``advance_ratio`` (V/(nD)), ``ct``,
    ``cp`` with T = ct ρ n^2 D^4 and P = cp ρ n^3 D^5 (n in rev/s)."""

    diameter_m: PositiveFloat
    blades: Annotated[int, Field(ge=2)]
    performance_table: TablePath
    motor: Motor


class RotorInstance(FileSchema):
    """One installed rotor.

    Parameters
    ----------
    name : str
        Unique rotor name.
    type : str
        Key into ``lift_rotor_types`` or ``pusher_types``.
    position_m : (float, float, float)
        Hub position in the geometry frame [m].
    spin : {"cw", "ccw"}
        Rotation seen from above (lift rotors) or from behind (pushers).
    """

    name: str
    type: str
    position_m: Vector3
    spin: Literal["cw", "ccw"]


class DynamicDerivatives(FileSchema):
    """Rate derivatives per radian of non-dimensional rate q c/(2V), p b/(2V), r b/(2V).

    The flight model applies ``cl_q``, ``cm_q`` (pitch rate), ``croll_p`` (roll damping) and
    ``cn_r`` (yaw damping) of horizontal surfaces; α-dot derivatives are not modelled and must
    be 0. Rates also act through each surface's position (local velocity ω × r)."""

    cl_q_per_rad: FiniteFloat = 0.0
    cm_q_per_rad: FiniteFloat = 0.0
    cl_alphadot_per_rad: FiniteFloat = 0.0
    cm_alphadot_per_rad: FiniteFloat = 0.0
    croll_p_per_rad: FiniteFloat = 0.0
    cn_r_per_rad: FiniteFloat = 0.0


class LateralDerivatives(FileSchema):
    """Sideslip derivatives [1/rad]."""

    cy_beta_per_rad: FiniteFloat = 0.0
    croll_beta_per_rad: FiniteFloat = 0.0
    cn_beta_per_rad: FiniteFloat = 0.0


class Surface(FileSchema):
    """An aerodynamic surface (or wing+fuselage) with its coefficient table versus α.

    ``coefficients`` columns: ``alpha_deg`` (local angle of attack including incidence,
    strictly increasing), ``cl``, ``cd``, ``cm`` (about ``position_m``, on the surface's own
    area and chord).
    """

    name: str
    orientation: Literal["horizontal", "vertical"] = "horizontal"
    area_m2: PositiveFloat
    chord_m: PositiveFloat
    span_m: PositiveFloat
    position_m: Vector3 = Field(description="aerodynamic reference point (geometry frame) [m]")
    incidence_deg: FiniteFloat = 0.0
    coefficients: TablePath
    dynamic: DynamicDerivatives = DynamicDerivatives()
    lateral: LateralDerivatives = LateralDerivatives()


class ControlSurface(FileSchema):
    """A movable surface, deflection δ [rad] within ±``limit_deg``, positive trailing edge down
    (elevator; right aileron) or left (rudder).

    ``kind: flap`` (elevator, rudder): δ adds ``effectiveness`` · δ to the local angle of attack
    of each surface in ``surfaces`` (their tables then give lift, drag and stall); the sign is
    negative for a rudder on fins, whose angle of attack is the sideslip.
    ``kind: aileron``: a rolling moment ``q S b croll_per_rad δ`` (positive right wing down, so
    ``croll_per_rad`` is negative for the usual sign of δ) on the dynamic pressure, area and span
    of the one surface in ``surfaces``.
    """

    name: str
    kind: Literal["flap", "aileron"]
    surfaces: list[str] = Field(min_length=1)
    effectiveness: FiniteFloat = 0.0
    croll_per_rad: FiniteFloat = 0.0
    limit_deg: PositiveFloat

    @model_validator(mode="after")
    def _kind_fields(self) -> ControlSurface:
        if self.kind == "flap" and self.effectiveness == 0.0:
            raise ValueError("a flap needs a non-zero 'effectiveness'")
        if self.kind == "aileron" and (self.croll_per_rad == 0.0 or len(self.surfaces) != 1):
            raise ValueError("an aileron needs a non-zero 'croll_per_rad' and one surface")
        return self


class Interference(FileSchema):
    """Rotor-wake interference tables (long format, complete grid of ``alpha_deg`` ×
    ``airspeed_m_s``).

    ``tail``: columns ``delta_lift_n``, ``delta_moment_nm`` (tail lift and pitching-moment offsets
    about the CG); ``wing``: ``delta_lift_n`` (wing/fuselage lift offset); ``rotors``: one
    ``delta_thrust_<rotor name>_n`` column per lift rotor (rotor–rotor thrust changes).
    Interpolation is linear in α and in the square of the airspeed (dynamic pressure), clipped
    at the table edges.
    """

    enabled: bool = True
    tail: TablePath | None = None
    wing: TablePath | None = None
    rotors: TablePath | None = None


class Mixer(FileSchema):
    """Allocation of the virtual commands [thrust N, roll N m, pitch N m, yaw N m] to the lift
    rotors' thrusts (and through the static thrust curve to rotor-speed commands).

    ``pseudo_inverse``: minimum-norm allocation from the rotor geometry and the hover
    torque-to-thrust ratio. ``table``: a CSV with columns ``rotor``, ``thrust_n``, ``roll_nm``,
    ``pitch_nm``, ``yaw_nm`` giving each rotor's thrust change per unit command [N per N or
    per N m], one row per lift rotor.

    When commands exceed the rotor limits the allocation keeps, in order of priority, the
    collective thrust, then roll and pitch (scaled together), then yaw.
    """

    method: Literal["pseudo_inverse", "table"] = "pseudo_inverse"
    table: TablePath | None = None

    @model_validator(mode="after")
    def _table_given(self) -> Mixer:
        if (self.method == "table") != (self.table is not None):
            raise ValueError("give 'table' exactly when method is 'table'")
        return self


class AttitudeCommandLaw(FileSchema):
    """Attitude command / attitude hold (ACAH) on pitch or roll.

    Command θc = stick_gain · δ through a first-order command filter; moment command
    M = K_att (θc − θ) + K_int ∫(θc − θ) − K_rate q  [N m].
    """

    type: Literal["acah"]
    stick_gain_deg_per_pct: FiniteFloat
    command_filter_time_constant_s: NonNegativeFloat = 0.0
    attitude_gain_nm_per_rad: PositiveFloat
    rate_gain_nm_s_per_rad: NonNegativeFloat
    integral_gain_nm_per_rad_s: NonNegativeFloat = 0.0


class RateCommandLaw(FileSchema):
    """Rate command on pitch, roll or yaw: rc = stick_gain · δ (first-order filtered);
    moment command N = K_rate (rc − r) + K_int ∫(rc − r)  [N m]."""

    type: Literal["rate"]
    stick_gain_deg_s_per_pct: FiniteFloat
    command_filter_time_constant_s: NonNegativeFloat = 0.0
    rate_gain_nm_s_per_rad: PositiveFloat
    integral_gain_nm_per_rad: NonNegativeFloat = 0.0


class HeaveRateLaw(FileSchema):
    """Vertical-rate command: ḣc = stick_gain · δ; thrust command
    ΔT = K_rate (ḣc − ḣ) + K_int ∫(ḣc − ḣ)  [N]."""

    type: Literal["vertical_rate"]
    stick_gain_m_s_per_pct: FiniteFloat
    command_filter_time_constant_s: NonNegativeFloat = 0.0
    rate_gain_n_s_per_m: PositiveFloat
    integral_gain_n_per_m: NonNegativeFloat = 0.0


AxisLaw = Annotated[AttitudeCommandLaw | RateCommandLaw, Field(discriminator="type")]


FEEDBACK_GAINS = (
    "attitude_gain_nm_per_rad",
    "rate_gain_nm_s_per_rad",
    "integral_gain_nm_per_rad_s",
    "integral_gain_nm_per_rad",
    "rate_gain_n_s_per_m",
    "integral_gain_n_per_m",
)
"""Gain fields of the axis laws that a :class:`GainSchedule` may schedule."""


class GainSchedule(FileSchema):
    """Feedback gains of the control laws versus trim airspeed (gain scheduling by speed).

    For each axis (``pitch``, ``roll``, ``yaw``, ``heave``) a mapping from a gain field of that
    axis' law (e.g. ``rate_gain_nm_s_per_rad``) to the factors [-] on the law's value at
    ``speeds_m_s``; linear in airspeed between them and held at the end values outside. The
    closed loop about a trim uses the gains at the trim's airspeed (frozen during a manoeuvre
    flown from it).
    """

    speeds_m_s: list[NonNegativeFloat] = Field(min_length=2)
    pitch: dict[str, list[PositiveFloat]] = {}
    roll: dict[str, list[PositiveFloat]] = {}
    yaw: dict[str, list[PositiveFloat]] = {}
    heave: dict[str, list[PositiveFloat]] = {}

    @model_validator(mode="after")
    def _shape(self) -> GainSchedule:
        speeds = self.speeds_m_s
        if any(b <= a for a, b in itertools.pairwise(speeds)):
            raise ValueError("schedule speeds_m_s must increase")
        for axis in ("pitch", "roll", "yaw", "heave"):
            for gain, values in getattr(self, axis).items():
                if gain not in FEEDBACK_GAINS:
                    raise ValueError(
                        f"schedule {axis}.{gain} is not a feedback gain; "
                        f"feedback gains: {', '.join(FEEDBACK_GAINS)}"
                    )
                if len(values) != len(speeds):
                    raise ValueError(
                        f"schedule {axis}.{gain} needs {len(speeds)} values, one per speed"
                    )
        return self

    def factors_at(self, axis: str, speed_m_s: float) -> dict[str, float]:
        """The factors on the scheduled gains of ``axis`` at an airspeed [m/s]."""
        return {
            gain: float(np.interp(speed_m_s, self.speeds_m_s, values))
            for gain, values in getattr(self, axis).items()
        }


class ControlLaws(FileSchema):
    """Flight control laws: pilot inputs in % of stick travel (±100 %), positive for nose up
    (longitudinal), right roll (lateral), nose right (pedal) and climb (collective).

    ``failed_sensors`` lists sensed signals that are lost: the laws receive their trim value
    (zero deviation). Normally empty; failure cases (:mod:`hqcert.dynamics.failures`) set it.
    """

    sensor_delay_s: NonNegativeFloat
    computation_delay_s: NonNegativeFloat
    pitch: AxisLaw
    roll: AxisLaw
    yaw: RateCommandLaw
    heave: HeaveRateLaw
    design_rule: str = ""
    failed_sensors: tuple[Literal["theta", "q", "phi", "p", "r", "h_dot"], ...] = ()
    schedule: GainSchedule | None = None

    @model_validator(mode="after")
    def _scheduled_gains_exist(self) -> ControlLaws:
        if self.schedule is not None:
            for axis in ("pitch", "roll", "yaw", "heave"):
                law = getattr(self, axis)
                unknown = sorted(set(getattr(self.schedule, axis)) - set(type(law).model_fields))
                if unknown:
                    raise ValueError(f"schedule {axis}: the {law.type} law has no gains {unknown}")
        return self

    def at_speed(self, speed_m_s: float) -> ControlLaws:
        """The laws with the scheduled gains of an airspeed [m/s] (self without a schedule)."""
        if self.schedule is None:
            return self
        update = {}
        for axis in ("pitch", "roll", "yaw", "heave"):
            law = getattr(self, axis)
            factors = self.schedule.factors_at(axis, speed_m_s)
            if factors:
                gains = {gain: getattr(law, gain) * f for gain, f in factors.items()}
                update[axis] = law.model_copy(update=gains)
        return self.model_copy(update=update)


class AircraftFile(FileSchema):
    """Top level of ``aircraft.yaml``."""

    schema_version: Literal[1] = 1
    name: str
    description: str = ""
    mass: MassProperties
    reference: ReferenceGeometry
    lift_rotor_types: dict[str, LiftRotorType]
    pusher_types: dict[str, PusherType] = {}
    lift_rotors: list[RotorInstance] = Field(min_length=3)
    pushers: list[RotorInstance] = []
    surfaces: list[Surface] = []
    control_surfaces: list[ControlSurface] = []
    interference: Interference = Interference()
    mixer: Mixer = Mixer()
    control_laws: ControlLaws

    @model_validator(mode="after")
    def _references(self) -> AircraftFile:
        names = [r.name for r in [*self.lift_rotors, *self.pushers]]
        duplicates = sorted({n for n in names if names.count(n) > 1})
        if duplicates:
            raise ValueError(f"duplicate rotor names {duplicates}")
        for kind, rotors, types in (
            ("lift_rotors", self.lift_rotors, self.lift_rotor_types),
            ("pushers", self.pushers, self.pusher_types),
        ):
            for rotor in rotors:
                if rotor.type not in types:
                    raise ValueError(
                        f"{kind}: rotor {rotor.name!r} has unknown type "
                        f"{rotor.type!r}; known: {sorted(types)}"
                    )
        surfaces = {s.name for s in self.surfaces}
        for control in self.control_surfaces:
            unknown = sorted(set(control.surfaces) - surfaces)
            if unknown:
                raise ValueError(
                    f"control_surfaces: {control.name!r} names unknown surfaces {unknown}; "
                    f"known: {sorted(surfaces)}"
                )
        return self
