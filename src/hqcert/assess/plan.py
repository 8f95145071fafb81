"""Schema of an assessment plan (YAML): which model, which conditions, which checks gate."""

from __future__ import annotations

import itertools
from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field, PrivateAttr, field_validator, model_validator

from hqcert.atomic import unique_safe_names
from hqcert.axes import AXES as AXIS_SIGNALS
from hqcert.axes import DEFAULT_BAND_RAD_S
from hqcert.criteria.similarity import SimilaritySpec
from hqcert.errors import InputError
from hqcert.mhqrm.confidence import ConfidenceRule
from hqcert.model.files import read_yaml, validate
from hqcert.reading import confined_path
from hqcert.schema import FileSchema
from hqcert.uncertainty.spec import UncertaintySpec, load_uncertainty

AXES = ("pitch", "roll", "yaw")


class FlightCondition(FileSchema):
    """A steady flight condition of the plan, trimmed and linearised for the checks.

    ``pitch_deg`` prescribes the trim pitch attitude in forward flight (default level when the
    aircraft has pushers); ``interference`` switches the rotor-wake interference tables
    (default: as the model file says); ``lift_rotors: stopped`` trims wing-borne with the lift
    motors off, ``motors_off`` switches off single lift motors in powered lift
    (:mod:`hqcert.dynamics.trim`). ``phase`` (phase of flight) and ``envelope``
    (normal, operational or limit flight envelope) place the condition in the MHQRM matrix.
    """

    name: str
    speed_m_s: Annotated[float, Field(ge=0.0)] = 0.0
    flight_path_deg: Annotated[float, Field(ge=-90.0, le=90.0)] = 0.0
    turn_rate_deg_s: float = 0.0
    altitude_m: Annotated[float, Field(ge=0.0, le=11000.0)] = 0.0
    pitch_deg: Annotated[float, Field(ge=-45.0, le=45.0)] | None = None
    interference: bool | None = None
    lift_rotors: Literal["powered", "stopped"] = "powered"
    motors_off: list[str] = []
    phase: str | None = None
    envelope: Literal["NFE", "OFE", "LFE"] = "NFE"

    def trim_condition(self):
        """The :class:`~hqcert.dynamics.trim.TrimCondition` of this flight condition."""
        from hqcert.dynamics.trim import TrimCondition

        return TrimCondition(
            speed_m_s=self.speed_m_s,
            flight_path_deg=self.flight_path_deg,
            turn_rate_deg_s=self.turn_rate_deg_s,
            altitude_m=self.altitude_m,
            pitch_deg=self.pitch_deg,
            interference=self.interference,
            lift_rotors=self.lift_rotors,
            motors_off=tuple(self.motors_off),
        )


class _Check(FileSchema):
    """Fields every check has: what it is called, where it is flown, what it must reach."""

    id: str
    condition: str
    criterion: str
    required_level: Literal[1, 2, 3] = 1
    gate: bool = True


class BandwidthCheck(_Check):
    """Bandwidth and phase delay of one axis against a chart of ``requirements/``.

    ``source: analytic`` evaluates the linearised model's exact frequency response;
    ``identified`` flies frequency sweeps (designed from the analytic ω_BW and ω180) on the
    nonlinear model and identifies the response. The response type (rate or ACAH) comes from
    the model's control law of that axis.
    """

    metric: Literal["bandwidth"]
    axis: Literal["pitch", "roll", "yaw"]
    source: Literal["analytic", "identified"] = "analytic"
    band_rad_s: tuple[float, float] = DEFAULT_BAND_RAD_S


class QuicknessCheck(_Check):
    """Attitude quickness from rapid attitude changes of the listed sizes [deg]; the Level is
    the worst over the points."""

    metric: Literal["quickness"]
    axis: Literal["pitch", "roll", "yaw"]
    changes_deg: tuple[Annotated[float, Field(gt=0.0, le=90.0)], ...] = Field(min_length=1)


class ControlPowerCheck(_Check):
    """Achievable rate with full stick (rotor saturation included), per agility class."""

    metric: Literal["control_power"]
    axis: Literal["pitch", "roll", "yaw"]
    agility: Literal["limited", "moderate", "aggressive"]


class DampingCheck(_Check):
    """Mid-term damping of the closed-loop oscillatory mode dominated by the axis' states."""

    metric: Literal["damping"]
    axis: Literal["pitch", "roll", "yaw"]


class ModeCheck(_Check):
    """A fixed-wing modal criterion (MIL-F-8785C) on the bare-airframe mode of its kind
    (short period, phugoid, Dutch roll, roll subsidence, spiral; controls fixed) at a
    wing-borne condition; the criterion names the mode (:mod:`hqcert.assess.cruise`)."""

    metric: Literal["mode"]


class HeaveCheck(_Check):
    """Height response to a collective step in hover (T_ḣeq, τ_ḣeq)."""

    metric: Literal["heave"]
    step_pct: Annotated[float, Field(gt=0.0, le=100.0)] = 10.0


class CouplingCheck(_Check):
    """Pitch↔roll coupling: off-axis attitude within 4 s over the on-axis attitude."""

    metric: Literal["coupling"]
    direction: Literal["pitch_to_roll", "roll_to_pitch"]


class TurbulenceCheck(_Check):
    """Hands-off flight in seeded records of a turbulence level (``requirements/
    disturbances.yaml``): the worst record's attitude RMS or time at a rotor limit."""

    metric: Literal["turbulence"]
    level: Literal["light", "moderate", "severe"]
    quantity: Literal["attitude_rms", "saturation"]
    records: Annotated[int, Field(ge=1, le=50)] = 3
    duration_s: Annotated[float, Field(gt=1.0, le=600.0)] = 30.0


Check = Annotated[
    BandwidthCheck
    | QuicknessCheck
    | ControlPowerCheck
    | DampingCheck
    | ModeCheck
    | HeaveCheck
    | CouplingCheck
    | TurbulenceCheck,
    Field(discriminator="metric"),
]


class TransientCheck(_Check):
    """The check a failure case's :class:`TransientSpec` becomes (built by the run)."""

    metric: Literal["failure_transient"] = "failure_transient"


class TransientSpec(FileSchema):
    """The sudden failure flown from the nominal trim at ``condition`` (hands off)."""

    condition: str
    criterion: str
    required_level: Literal[1, 2, 3] = 1
    gate: bool = False


class FailureCaseSpec(FileSchema):
    """A failure case of the failures file: the checks re-run on the failed aircraft (their ids
    get ``@<case>``) and, optionally, its sudden-failure transient."""

    case: str
    checks: tuple[str, ...] = ()
    transient: TransientSpec | None = None
    gate: bool = False


class FailuresSection(FileSchema):
    """``file``: the failure cases (relative to the plan); ``cases``: the ones assessed."""

    file: str
    cases: list[FailureCaseSpec] = Field(min_length=1)


class MhqrmSection(FileSchema):
    """How the checks fill the MHQRM matrix of ``requirements/mhqrm-vtol2135.yaml``.

    ``tables`` maps each phase of flight of the plan's conditions to the requirement table used
    for it; a phase mapped to a table of another name (the MOC prints only the cruise example)
    is an applicant assumption, stated with every cell. ``calm_air_as``: the disturbance column
    the calm-air checks stand for (an applicant assumption when given; without it calm-air
    evidence fills no cell). ``gate``: a non-compliant cell fails the run. ``table_files``: the
    user's MHQRM tables (relative to the plan), read after the bundled matrix: a phase table of a
    known name replaces it, a new one is added.
    """

    tables: dict[str, str] = Field(min_length=1)
    table_files: list[str] = []
    calm_air_as: Literal["light"] | None = None
    confidence: ConfidenceRule = ConfidenceRule()
    extremely_improbable: tuple[tuple[str, str, str, str], ...] = ()
    gate: bool = False


class FidelityInput(FileSchema):
    """The nominal input of a time-history fidelity test (flown on the model)."""

    name: Literal["d_lon", "d_lat", "d_ped", "d_col"]
    kind: Literal["step"] = "step"
    amplitude_pct: float
    start_s: Annotated[float, Field(ge=0.0)] = 1.0
    duration_s: Annotated[float, Field(gt=0.0, le=120.0)] = 5.0


class FlightLogReference(FileSchema):
    """Flight logs as the reference of a ``frequency_response`` or ``time_history`` entry.

    The entry's ``reference`` is the first log (``.csv``, ``.ulg``, ``.bin``). ``signals`` maps
    model signal names to log signals ``name:unit`` (:mod:`hqcert.flightdata`). For a
    ``frequency_response`` entry: the axis's pilot input (``d_lon``, ``d_lat``, ``d_ped``, in %
    of travel) and its attitude (``theta``, ``phi``, ``psi``) or rate (``q``, ``p``, ``r``;
    integrated to the attitude), identified by :func:`hqcert.flightdata.identify_flight` with
    ``window_s``, ``band_rad_s``, ``window_lengths_s`` and ``trim`` over the first log and the
    further ``records`` of the same manoeuvre. For a ``time_history`` entry: the nominal input
    and every compared signal, read from the first log inside ``window_s`` (time counted from
    the window start; the alignment finds the input and removes the trim).
    """

    signals: dict[str, str] = Field(min_length=2)
    records: tuple[str, ...] = ()
    window_s: tuple[float, float] | None = None
    band_rad_s: tuple[Annotated[float, Field(gt=0.0)], Annotated[float, Field(gt=0.0)]] | None = (
        None
    )
    window_lengths_s: tuple[Annotated[float, Field(gt=0.0)], ...] | None = None
    trim: Literal["mean", "none"] | Annotated[float, Field(gt=0.0)] = "mean"


class FidelityEntry(FileSchema):
    """One fidelity test of the model against reference data.

    ``reference`` is relative to the plan: a snapshot YAML (``kind: snapshot``), a time-history
    CSV/.mat (``kind: time_history``, with the compared model ``signals`` and the nominal
    ``input``), both judged by the CS-FSTD(H) ``test``; or a reference frequency response CSV
    (``kind: frequency_response`` of an ``axis``: omega_rad_s, gain_db, phase_deg, coherence)
    judged by the Tischler cost and the MUAD envelopes. A frequency response may instead be
    identified from flight logs (``log``, :class:`FlightLogReference`). ``interference``
    selects the model configuration under test.
    """

    id: str
    test: str | None = None
    condition: str
    kind: Literal["snapshot", "time_history", "frequency_response"]
    reference: str
    axis: Literal["pitch", "roll", "yaw"] | None = None
    interference: bool | None = None
    engineering_reference: bool = False
    gate: bool = True
    signals: tuple[Literal["q", "theta", "p", "phi", "r", "psi"], ...] = ()
    input: FidelityInput | None = None
    log: FlightLogReference | None = None

    @model_validator(mode="after")
    def _log_signals(self) -> FidelityEntry:
        if self.log is None:
            return self
        names = set(self.log.signals)
        if self.kind == "time_history":
            needed = {*self.signals, *([self.input.name] if self.input else [])}
            if names != needed:
                raise ValueError(f"log.signals of a time_history entry map {sorted(needed)}")
            log = self.log
            if log.records or log.band_rad_s or log.window_lengths_s or log.trim != "mean":
                raise ValueError(
                    "a time_history log is one record aligned as the reference data: no "
                    "records, band_rad_s, window_lengths_s or trim"
                )
            return self
        if self.kind != "frequency_response":
            raise ValueError("log references are read for frequency_response and time_history")
        axis = AXIS_SIGNALS[self.axis or "pitch"]
        pilot, attitude, rate = axis.pilot_input, axis.attitude, axis.rate
        if len(names) != 2 or pilot not in names or not names & {attitude, rate}:
            raise ValueError(
                f"log.signals of a {self.axis} entry map {pilot} and one of {attitude}, {rate}; "
                f"got {sorted(names)}"
            )
        return self

    @model_validator(mode="after")
    def _time_history_needs(self) -> FidelityEntry:
        if self.kind == "time_history" and (not self.signals or self.input is None):
            raise ValueError("a time_history fidelity test needs signals and input")
        if (self.kind == "frequency_response") != (self.axis is not None):
            raise ValueError("give axis exactly for a frequency_response fidelity test")
        if (self.kind == "frequency_response") == (self.test is not None):
            raise ValueError(
                "name the CS-FSTD(H) test of snapshot and time_history fidelity "
                "tests (and none for frequency_response)"
            )
        return self


class CorridorSection(FileSchema):
    """The transition corridor of the plan's aircraft (:func:`hqcert.dynamics.corridor.
    transition_corridor`), computed, tabled and plotted in the report; it does not gate."""

    speeds_m_s: list[Annotated[float, Field(ge=0.0, le=200.0)]] = Field(min_length=1)
    pitch_grid_deg: list[Annotated[float, Field(ge=-45.0, le=45.0)]] = Field(min_length=1)
    resolution_deg: Annotated[float, Field(gt=0.0, le=10.0)] = 1.0

    @field_validator("pitch_grid_deg")
    @classmethod
    def _increasing(cls, value: list[float]) -> list[float]:
        if any(b <= a for a, b in itertools.pairwise(value)):
            raise ValueError("pitch_grid_deg must increase")
        return value


class Settings(FileSchema):
    """Numerical settings recorded with the results."""

    n_grid: Annotated[int, Field(ge=200, le=100000)] = 2000
    pade_order: Annotated[int, Field(ge=1, le=10)] = 3
    phase_delay_method: Literal["two_point", "fit"] = "two_point"


class Plan(FileSchema):
    """Top level of a plan file; ``model`` is relative to the plan's folder.

    ``criteria``: the user's criteria files (relative to the plan), read after the bundled ones
    in order: a criterion with a known id replaces it, a new id is added. ``tolerances``: the
    same for CS-FSTD(H) tolerance files (their ``tests``, by test id).
    """

    schema_version: Literal[1] = 1
    name: Annotated[str, Field(pattern=r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")]
    description: str = ""
    model: str
    strict: bool = False
    criteria: list[str] = []
    tolerances: list[str] = []
    conditions: list[FlightCondition] = Field(min_length=1)
    checks: list[Check] = Field(min_length=1)
    fidelity: list[FidelityEntry] = []
    uncertainty: UncertaintySpec | None = None
    uncertainty_file: str | None = None
    failures: FailuresSection | None = None
    mhqrm: MhqrmSection | None = None
    corridor: CorridorSection | None = None
    similarity: SimilaritySpec | None = None
    settings: Settings = Settings()
    _file: Path | None = PrivateAttr(default=None)

    @property
    def file(self) -> Path | None:
        """The plan file read by :func:`load_plan`; None for a plan built in Python."""
        return self._file

    @property
    def folder(self) -> Path:
        """The folder that the plan's relative paths (``model``, reference data, failure and
        uncertainty files) start from: the plan file's, or the working directory."""
        return Path.cwd() if self._file is None else self._file.parent

    @model_validator(mode="after")
    def _consistent(self) -> Plan:
        names = [c.name for c in self.conditions]
        if len(set(names)) != len(names):
            raise ValueError(f"duplicate condition names in {names}")
        ids = [c.id for c in self.checks]
        if len(set(ids)) != len(ids):
            raise ValueError(f"duplicate check ids in {ids}")
        fidelity_ids = [f.id for f in self.fidelity]
        if len(set(fidelity_ids)) != len(fidelity_ids) or set(fidelity_ids) & set(ids):
            raise ValueError("fidelity ids must be unique and differ from the check ids")
        try:  # names become file names (Monte Carlo tables, saved batches): one file each
            unique_safe_names(names, "condition name")
            unique_safe_names([*ids, *fidelity_ids], "check id")
        except InputError as exc:
            raise ValueError(exc.message) from None
        for check in [*self.checks, *self.fidelity]:
            if check.condition not in names:
                raise ValueError(
                    f"check {check.id!r} names unknown condition "
                    f"{check.condition!r}; known: {names}"
                )
        for case in self.failures.cases if self.failures else ():
            unknown = sorted(set(case.checks) - set(ids))
            if unknown:
                raise ValueError(f"failure case {case.case!r} re-runs unknown checks {unknown}")
            if case.transient is not None and case.transient.condition not in names:
                raise ValueError(
                    f"failure case {case.case!r}: transient at unknown condition "
                    f"{case.transient.condition!r}"
                )
        if self.uncertainty is not None and self.uncertainty_file is not None:
            raise ValueError("give uncertainty (inline) or uncertainty_file, not both")
        if self.mhqrm is not None:
            phases = {c.phase for c in self.conditions if c.phase is not None}
            if not phases:
                raise ValueError("mhqrm needs conditions with a phase of flight")
            unmapped = sorted(phases - set(self.mhqrm.tables))
            if unmapped:
                raise ValueError(f"mhqrm.tables does not map the phases {unmapped}")
        return self


def load_plan(path: str | Path) -> tuple[Plan, Path]:
    """Read and validate a plan; returns it with the resolved model path.

    An ``uncertainty_file`` (relative to the plan) is read and validated too, so the returned
    plan's ``uncertainty`` holds the specification whichever way it was given.
    """
    file = Path(path)
    plan = validate(Plan, read_yaml(file), file=file)
    plan._file = file
    model = (file.parent / plan.model).resolve()
    if plan.uncertainty_file is not None:
        spec = load_uncertainty(
            plan_reference(file, model, plan.uncertainty_file, "uncertainty_file")
        )
        plan = plan.model_copy(update={"uncertainty": spec})
    return plan, model


def plan_reference(plan_file: Path, model: Path, reference: str, field: str) -> Path:
    """A file named by a plan: relative to the plan, inside the plan's or the model's folder.

    Parameters
    ----------
    plan_file : pathlib.Path
        The plan.
    model : pathlib.Path
        The model file or folder of the plan.
    reference : str
        The path as written in the plan.
    field : str
        The plan field that names it (for the message).

    Raises
    ------
    InputError
        When it leaves both folders and no ``--allow-path`` folder holds it
        (:func:`hqcert.reading.allowed_roots`).
    """
    model_folder = model if model.is_dir() else model.parent
    plan_folder = Path(plan_file).resolve().parent
    return confined_path(
        reference, base=plan_folder, roots=(plan_folder, model_folder), file=plan_file, field=field
    )
