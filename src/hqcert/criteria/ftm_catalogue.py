"""Catalogue of flight test manoeuvres (FTMs) read from ``requirements/ftm.yaml``.

An FTM names the controlled axis, the pilot input (kind and parameters), the flight condition,
the metrics it feeds and the ADS-33E criteria of ``requirements/ads33e.yaml`` those metrics are
judged against. The loader checks every criterion id against the criteria library and checks
that the criterion fits the manoeuvre: same axis, same flight phase, an MTE class the manoeuvre
serves, and a metric the manoeuvre feeds.

Input amplitudes are in % of control travel from neutral (% stick); an input may list several
amplitudes, one run each (a pulse series, or full-stick steps in both directions).
"""

from __future__ import annotations

import itertools
from pathlib import Path
from typing import Annotated, Any, Literal, get_args

import numpy as np
from pydantic import (
    AfterValidator,
    BeforeValidator,
    Field,
    ValidationInfo,
    field_validator,
    model_validator,
)

from hqcert.criteria.library import CriteriaLibrary, load_criteria
from hqcert.errors import InputError
from hqcert.ftm import signals
from hqcert.model.files import read_yaml, validate
from hqcert.resources import data_dir
from hqcert.schema import FileSchema
from hqcert.validation import find_by_id

# FTM metrics that a criterion's metric family (``metric.name`` in ads33e.yaml) needs.
CRITERION_METRICS: dict[str, tuple[str, ...]] = {
    "bandwidth": ("bandwidth", "phase_delay"),
    "attitude_quickness": ("quickness",),
    "control_power": ("control_power",),
    "heave_response": ("heave_response",),
    "interaxis_coupling": ("coupling",),
    "mid_term_damping": ("modes",),
}

Metric = Literal[
    "bandwidth", "phase_delay", "quickness", "control_power", "heave_response", "coupling", "modes"
]
METRICS: tuple[str, ...] = get_args(Metric)
MteClass = Literal["tracking", "all_other"]
Status = Literal["sourced", "provisional", "illustrative"]
Positive = Annotated[float, Field(gt=0.0)]
NonNegative = Annotated[float, Field(ge=0.0)]


def _non_blank(text: str) -> str:
    if not text.strip():
        raise ValueError("must not be blank")
    return text


def _nonzero(value: float) -> float:
    if value == 0.0:
        raise ValueError("must not be zero")
    return value


def _one_or_more(value: Any) -> Any:
    return value if isinstance(value, list | tuple) else (value,)


def _unique(values: tuple) -> tuple:
    repeated = sorted({str(v) for v in values if values.count(v) > 1})
    if repeated:
        raise ValueError(f"values repeat: {repeated}")
    return values


NonBlank = Annotated[str, AfterValidator(_non_blank)]
AmplitudePct = Annotated[float, Field(ge=-100.0, le=100.0), AfterValidator(_nonzero)]
Amplitudes = Annotated[tuple[AmplitudePct, ...], BeforeValidator(_one_or_more), Field(min_length=1)]


class _Input(FileSchema):
    """Fields shared by every input.

    Parameters
    ----------
    amplitude_pct : float or tuple of float
        Amplitude of each run [% stick], nonzero, within ±100.
    start_s : float
        Start of the input on the time grid [s].
    """

    amplitude_pct: Amplitudes
    start_s: NonNegative = 1.0


class _EdgedInput(_Input):
    """Fields shared by the inputs made of edges.

    Parameters
    ----------
    ramp_s : float
        Duration of the linear ramp of every edge [s], at most the shortest segment.
    """

    ramp_s: NonNegative = 0.0

    @property
    def shortest_segment_s(self) -> float:
        """Duration of the shortest constant segment [s]."""
        return float("inf")

    @model_validator(mode="after")
    def _ramps_fit(self) -> _EdgedInput:
        if self.ramp_s > self.shortest_segment_s:
            raise ValueError(
                f"ramp_s {self.ramp_s:g} s is longer than the shortest segment "
                f"({self.shortest_segment_s:g} s)"
            )
        return self


class StepInput(_EdgedInput):
    """Step held to the end of the record (:func:`~hqcert.ftm.signals.step`)."""

    kind: Literal["step"]

    def signal(self, t_s, amplitude: float) -> np.ndarray:
        """The step of ``amplitude`` [% stick] on ``t_s`` [s]."""
        return signals.step(t_s, amplitude, self.start_s, ramp_s=self.ramp_s)


class PulseInput(_EdgedInput):
    """Rectangular pulse of ``width_s`` (:func:`~hqcert.ftm.signals.pulse`)."""

    kind: Literal["pulse"]
    width_s: Positive

    @property
    def shortest_segment_s(self) -> float:
        """Duration of the shortest constant segment [s]."""
        return self.width_s

    def signal(self, t_s, amplitude: float) -> np.ndarray:
        """The pulse of ``amplitude`` [% stick] on ``t_s`` [s]."""
        return signals.pulse(t_s, amplitude, self.width_s, self.start_s, ramp_s=self.ramp_s)


class DoubletInput(_EdgedInput):
    """Doublet of two halves of ``width_s`` (:func:`~hqcert.ftm.signals.doublet`)."""

    kind: Literal["doublet"]
    width_s: Positive

    @property
    def shortest_segment_s(self) -> float:
        """Duration of the shortest constant segment [s]."""
        return self.width_s

    def signal(self, t_s, amplitude: float) -> np.ndarray:
        """The doublet of ``amplitude`` [% stick] on ``t_s`` [s]."""
        return signals.doublet(t_s, amplitude, self.width_s, self.start_s, ramp_s=self.ramp_s)


class Input3211(_EdgedInput):
    """3-2-1-1 input of time unit ``unit_s`` (:func:`~hqcert.ftm.signals.input_3211`)."""

    kind: Literal["3211"]
    unit_s: Positive

    @property
    def shortest_segment_s(self) -> float:
        """Duration of the shortest constant segment [s]."""
        return self.unit_s

    def signal(self, t_s, amplitude: float) -> np.ndarray:
        """The 3-2-1-1 input of ``amplitude`` [% stick] on ``t_s`` [s]."""
        return signals.input_3211(t_s, amplitude, self.unit_s, self.start_s, ramp_s=self.ramp_s)


class MultisineInput(_Input):
    """Schroeder-phased multisine at ``omega_rad_s`` (:func:`~hqcert.ftm.signals.multisine`)."""

    kind: Literal["multisine"]
    omega_rad_s: tuple[Positive, ...] = Field(min_length=1)

    @field_validator("omega_rad_s")
    @classmethod
    def _increasing(cls, omega: tuple[float, ...]) -> tuple[float, ...]:
        if any(high <= low for low, high in itertools.pairwise(omega)):
            raise ValueError("frequencies must increase strictly")
        return omega

    def signal(self, t_s, amplitude: float) -> np.ndarray:
        """The multisine of peak ``amplitude`` [% stick] on ``t_s`` [s]."""
        return signals.multisine(t_s, amplitude, self.omega_rad_s, start_s=self.start_s)


class SweepInput(_Input):
    """Frequency sweep designed from the expected ω_BW and ω180 (:func:`design_sweep`).

    Parameters
    ----------
    omega_min_per_omega_bw, omega_max_per_omega_180 : float
        Band of the sweep relative to the expected ω_BW and ω180.
    record_periods : float
        Minimum record length in periods of the lowest frequency.
    duration_s : float, optional
        Record length [s]; default the minimum of the rule.
    dwell_periods : int
        Whole periods of dwell at the lowest frequency.
    fade_periods : float
        Fade-in and fade-out in periods of the lowest frequency.
    law : {"log", "linear"}
        Chirp law.
    """

    kind: Literal["sweep"]
    omega_min_per_omega_bw: Positive = signals.OMEGA_MIN_PER_OMEGA_BW
    omega_max_per_omega_180: Positive = signals.OMEGA_MAX_PER_OMEGA_180
    record_periods: Positive = signals.RECORD_PERIODS
    duration_s: Positive | None = None
    dwell_periods: Annotated[int, Field(ge=0)] = signals.DWELL_PERIODS
    fade_periods: NonNegative = signals.FADE_PERIODS
    law: Literal["log", "linear"] = "log"

    def design(
        self, amplitude: float, omega_bw_rad_s: float | None, omega_180_rad_s: float | None
    ) -> signals.SweepDesign:
        """The sweep of peak ``amplitude`` [% stick] for the expected ω_BW and ω180 [rad/s]."""
        return signals.design_sweep(
            omega_bw_rad_s,
            omega_180_rad_s,
            amplitude=amplitude,
            start_s=self.start_s,
            duration_s=self.duration_s,
            omega_min_per_omega_bw=self.omega_min_per_omega_bw,
            omega_max_per_omega_180=self.omega_max_per_omega_180,
            record_periods=self.record_periods,
            dwell_periods=self.dwell_periods,
            fade_periods=self.fade_periods,
            kind=self.law,
        )


def _kind_as_text(data: Any) -> Any:
    """YAML reads ``kind: 3211`` as a number; take it as the kind ``"3211"``."""
    if isinstance(data, dict) and data.get("kind") == 3211:
        return {**data, "kind": "3211"}
    return data


Input = Annotated[
    StepInput | PulseInput | DoubletInput | Input3211 | MultisineInput | SweepInput,
    Field(discriminator="kind"),
    BeforeValidator(_kind_as_text),
]


class FlightCondition(FileSchema):
    """Where the manoeuvre is flown.

    Parameters
    ----------
    regime : {"hover_low_speed", "forward_flight"}
        Flight phase, as the criteria's ``flight_phase``.
    speed_m_s : float
        Airspeed [m/s]; > 0 in forward flight.
    """

    regime: Literal["hover_low_speed", "forward_flight"]
    speed_m_s: NonNegative = 0.0

    @model_validator(mode="after")
    def _moving_in_forward_flight(self) -> FlightCondition:
        if self.regime == "forward_flight" and self.speed_m_s == 0.0:
            raise ValueError("forward flight needs speed_m_s > 0")
        return self


def _criterion_fits(criterion_id: str, info: ValidationInfo) -> str:
    """Check that the criterion exists and fits the FTM fields validated so far."""
    library = (info.context or {}).get("criteria")
    if not isinstance(library, CriteriaLibrary):
        raise ValueError("no criteria library to check against; read the file with load_catalogue")
    try:
        criterion = library.get(criterion_id)
    except InputError as exc:
        raise ValueError(exc.message) from None
    ftm = info.data
    if "axis" in ftm and criterion.axis != ftm["axis"]:
        raise ValueError(
            f"{criterion_id} is a {criterion.axis} criterion, the FTM axis is {ftm['axis']}"
        )
    condition = ftm.get("flight_condition")
    if condition is not None and criterion.flight_phase != condition.regime:
        raise ValueError(
            f"{criterion_id} applies to {criterion.flight_phase}, the FTM is flown in "
            f"{condition.regime}"
        )
    if "mte_class" in ftm and criterion.mte != "any" and criterion.mte not in ftm["mte_class"]:
        raise ValueError(
            f"{criterion_id} is for {criterion.mte} MTEs, the FTM serves {list(ftm['mte_class'])}"
        )
    needed = CRITERION_METRICS.get(criterion.metric.name)
    if needed is None:
        raise ValueError(f"{criterion_id}: no FTM metric feeds {criterion.metric.name!r}")
    if "metrics" in ftm and not set(needed) <= set(ftm["metrics"]):
        raise ValueError(f"{criterion_id} needs the metrics {list(needed)}")
    return criterion_id


class FTM(FileSchema):
    """One flight test manoeuvre.

    Parameters
    ----------
    id : str
        Dotted identifier starting with ``ftm.``, e.g. ``"ftm.pitch.sweep.hover"``.
    title : str
        Human-readable name.
    axis : {"pitch", "roll", "yaw", "heave"}
        Axis of the pilot input.
    input : StepInput, PulseInput, DoubletInput, Input3211, MultisineInput or SweepInput
        The pilot input, selected by its ``kind``.
    flight_condition : FlightCondition
        Where it is flown.
    metrics : tuple of str
        Metrics it feeds, from :data:`METRICS`.
    mte_class : tuple of {"tracking", "all_other"}
        Mission-task-element classes it serves.
    agility : {"limited", "moderate", "aggressive"}, optional
        Agility level, where it matters.
    criteria : tuple of str
        Ids of the criteria of ``requirements/ads33e.yaml`` the metrics are judged against.
    record_s : float, optional
        Minimum record length after the input starts [s], when the metric prescribes one.
    source : str
        Where the manoeuvre comes from (reference file and section).
    status : {"sourced", "provisional", "illustrative"}
        Status of the manoeuvre's definition.
    status_note : str
        What the status rests on; amplitudes and durations are test-design choices.
    """

    id: str = Field(pattern=r"^ftm(\.[a-z0-9_]+)+$")
    title: NonBlank
    axis: Literal["pitch", "roll", "yaw", "heave"]
    input: Input
    flight_condition: FlightCondition
    metrics: Annotated[tuple[Metric, ...], Field(min_length=1), AfterValidator(_unique)]
    mte_class: Annotated[tuple[MteClass, ...], Field(min_length=1), AfterValidator(_unique)]
    agility: Literal["limited", "moderate", "aggressive"] | None = None
    criteria: Annotated[
        tuple[Annotated[str, AfterValidator(_criterion_fits)], ...], AfterValidator(_unique)
    ] = ()
    record_s: Positive | None = None
    source: NonBlank
    status: Status
    status_note: NonBlank

    @property
    def runs(self) -> int:
        """Number of runs, one per input amplitude."""
        return len(self.input.amplitude_pct)

    def signal(
        self,
        t_s,
        *,
        run: int = 0,
        omega_bw_rad_s: float | None = None,
        omega_180_rad_s: float | None = None,
    ) -> np.ndarray:
        """The pilot input of one run on a uniform time grid.

        Parameters
        ----------
        t_s : array_like
            Uniform time grid [s]; it must contain the input and ``record_s`` after its start.
        run : int
            Index of the run (of the input amplitude).
        omega_bw_rad_s, omega_180_rad_s : float, optional
            Expected ω_BW and ω180 [rad/s]; needed by sweeps, unused by the other inputs.

        Returns
        -------
        numpy.ndarray
            The input on ``t_s`` [% stick].

        Raises
        ------
        InputError
            For an unknown run, a grid too short or not uniform, or a sweep without its
            expected frequencies.
        """
        if not 0 <= run < self.runs:
            raise InputError(f"{self.id} has runs 0 to {self.runs - 1}, got {run}", field="run")
        amplitude = self.input.amplitude_pct[run]
        if isinstance(self.input, SweepInput):
            design = self.input.design(amplitude, omega_bw_rad_s, omega_180_rad_s)
            signal = design.signal(t_s)
        else:
            signal = self.input.signal(t_s, amplitude)
        if self.record_s is not None:
            end_s = self.input.start_s + self.record_s
            if np.asarray(t_s, dtype=float)[-1] < end_s:
                raise InputError(
                    f"{self.id} needs a record to {end_s:g} s ({self.record_s:g} s after the "
                    "input starts)",
                    field="t_s",
                )
        return signal


class Catalogue(FileSchema):
    """A versioned catalogue of flight test manoeuvres.

    Parameters
    ----------
    schema_version : int
        Format version (1).
    documents : dict of str to str
        Cited documents: key to full reference.
    ftms : tuple of FTM
        The manoeuvres, with unique ids.
    """

    schema_version: Literal[1]
    documents: dict[str, NonBlank] = Field(min_length=1)
    ftms: tuple[FTM, ...] = Field(min_length=1)

    @field_validator("ftms")
    @classmethod
    def _unique_ids(cls, ftms: tuple[FTM, ...]) -> tuple[FTM, ...]:
        seen: set[str] = set()
        for index, ftm in enumerate(ftms):
            if ftm.id in seen:
                raise ValueError(f"FTM {index}: id {ftm.id!r} repeats")
            seen.add(ftm.id)
        return ftms

    @property
    def ids(self) -> tuple[str, ...]:
        """FTM ids in file order."""
        return tuple(ftm.id for ftm in self.ftms)

    def get(self, ftm_id: str) -> FTM:
        """The FTM with id ``ftm_id``.

        Raises
        ------
        InputError
            When the id is unknown, listing close ids.
        """
        return find_by_id(self.ftms, ftm_id, "FTM")

    def for_metric(self, metric: str) -> tuple[FTM, ...]:
        """The FTMs that feed ``metric``, in file order.

        Raises
        ------
        InputError
            When ``metric`` is not one of :data:`METRICS`.
        """
        if metric not in METRICS:
            raise InputError(f"unknown metric {metric!r}; known: {', '.join(METRICS)}")
        return tuple(ftm for ftm in self.ftms if metric in ftm.metrics)


def load_catalogue(
    path: str | Path | None = None, *, criteria: CriteriaLibrary | None = None
) -> Catalogue:
    """Read and validate an FTM catalogue.

    Parameters
    ----------
    path : path-like, optional
        The file; by default the bundled ``requirements/ftm.yaml``.
    criteria : CriteriaLibrary, optional
        Criteria the FTMs refer to; by default :func:`~hqcert.criteria.library.load_criteria`.

    Returns
    -------
    Catalogue
        The validated catalogue.

    Raises
    ------
    InputError
        When the file is missing or malformed or names an unknown or unfitting criterion,
        naming the file and the field.
    """
    file = Path(path) if path is not None else data_dir("requirements") / "ftm.yaml"
    library = criteria if criteria is not None else load_criteria()
    return validate(Catalogue, read_yaml(file), file=file, context={"criteria": library})
