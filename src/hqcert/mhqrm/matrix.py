"""The MHQRM matrix file (``requirements/mhqrm-vtol2135.yaml``): its schema, its loading, and
the minimum rating of a cell with NOTE 2 (improbable combination) applied."""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path
from typing import Literal

from pydantic import ConfigDict, Field, model_validator

from hqcert.criteria.library import Status
from hqcert.errors import InputError
from hqcert.mhqrm.inputs import CellKey, RequiredRating
from hqcert.mhqrm.ratings import RATING_ORDER, Rating
from hqcert.model.files import read_yaml_with_overrides, validate
from hqcert.resources import data_dir
from hqcert.schema import FileSchema

MHQRM_FILE = "mhqrm-vtol2135.yaml"


class RatingDefinition(FileSchema):
    """One MHQRM rating: its HQR range (Cooper-Harper) and meaning."""

    name: str
    hqr_min: int = Field(ge=1, le=10)
    hqr_max: int = Field(ge=1, le=10)
    cooper_harper_level: int | None = None
    meaning: str
    status: Status
    status_note: str | None = None


class ProbabilityBands(FileSchema):
    """Failure-condition probability bands per flight hour (as text, as the reference has them)."""

    model_config = ConfigDict(frozen=True, extra="allow")
    status: Status
    status_note: str


class DisturbanceAssumption(FileSchema):
    """An applicant's numeric assumption for the disturbance levels (not a regulatory value)."""

    model: str
    w20_kt: dict[str, float]
    sigma_w: str
    status: Status
    status_note: str


class Dimension(FileSchema):
    """One axis of the matrix: its levels, most favourable first."""

    levels: tuple[str, ...] = Field(min_length=1)
    order: Literal["most favourable first"]
    definitions: dict[str, str] = {}
    source: str
    status: Status
    status_note: str | None = None
    note: str | None = None
    numeric_definition: None = None
    example_assumption_unverified: DisturbanceAssumption | None = None
    not_to_confuse_with: str | None = None
    not_rated: str | None = None
    probability_bands_per_fh_unverified: ProbabilityBands | None = None

    @model_validator(mode="after")
    def _unique(self) -> Dimension:
        if len(set(self.levels)) != len(self.levels):
            raise ValueError(f"levels repeat: {list(self.levels)}")
        unknown = set(self.definitions) - set(self.levels)
        if unknown:
            raise ValueError(f"definitions of unknown levels {sorted(unknown)}")
        return self


class Dimensions(FileSchema):
    flight_envelope: Dimension
    atmospheric_disturbance: Dimension
    failure_condition: Dimension


class NoteSemantics(FileSchema):
    """What a note does to the cells that carry it (see the module docstring)."""

    transient: bool = False
    more_favourable_envelopes_must_comply: bool = False
    better_rating_expected_at_lower_disturbance: bool = False
    open_items: tuple[str, ...] = ()
    not_considered_when_extremely_improbable: bool = False
    minimum_rating_otherwise: Rating | None = None


class Note(FileSchema):
    text: str
    semantics: NoteSemantics


class Cell(FileSchema):
    """A cell of a phase table: the minimum rating (``n/a``: not assessed) and its notes."""

    rating: Literal["SAT", "ADQ", "CON", "n/a"] | None = None
    notes: tuple[str, ...] = ()


class PhaseTable(FileSchema):
    """The matrix of one phase of flight: ``cells[failure][disturbance][envelope]``."""

    label: str
    provenance: str
    layout: str | None = None
    status: Status
    status_note: str
    cells: dict[str, dict[str, dict[str, Cell]]]


def _same(phase: str, where: str, found, axis: tuple[str, tuple[str, ...]]) -> None:
    what, expected = axis
    if set(found) != set(expected):
        raise ValueError(
            f"phase {phase}{where}: {what} must be {list(expected)}, got {list(found)}"
        )


class MhqrmDefinition(FileSchema):
    """The MHQRM matrix file (``requirements/mhqrm-vtol2135.yaml``)."""

    schema_version: Literal[1]
    title: str
    document: str
    documents: dict[str, str]
    source: str
    compliance_rule: str
    ratings: dict[Literal["SAT", "ADQ", "CON", "unacceptable"], RatingDefinition]
    dimensions: Dimensions
    notes: dict[str, Note]
    phases: dict[str, PhaseTable] = Field(min_length=1)

    @model_validator(mode="after")
    def _complete_tables(self) -> MhqrmDefinition:
        if set(self.ratings) != set(RATING_ORDER):
            raise ValueError(f"ratings must define {list(RATING_ORDER)}")
        dims = self.dimensions
        axes = (
            ("failure condition", dims.failure_condition.levels),
            ("disturbance", dims.atmospheric_disturbance.levels),
            ("envelope", dims.flight_envelope.levels),
        )
        for phase, table in self.phases.items():
            _same(phase, "", table.cells, axes[0])
            for failure, row in table.cells.items():
                _same(phase, f", {failure}", row, axes[1])
                for disturbance, cells in row.items():
                    _same(phase, f", {failure}, {disturbance}", cells, axes[2])
                    for envelope, cell in cells.items():
                        self._check_cell(cell, f"phase {phase}, {failure}/{disturbance}/{envelope}")
        return self

    def _check_cell(self, cell: Cell, where: str) -> None:
        unknown = [n for n in cell.notes if n not in self.notes]
        if unknown:
            raise ValueError(f"{where}: unknown notes {unknown}; known: {sorted(self.notes)}")
        rating_from_note = [
            n for n in cell.notes if self.notes[n].semantics.minimum_rating_otherwise is not None
        ]
        if cell.rating is None and not rating_from_note:
            raise ValueError(f"{where}: give a rating (or n/a), or a note that sets it")
        if cell.rating is not None and rating_from_note:
            raise ValueError(f"{where}: the rating comes from {rating_from_note}; give none")

    # -- queries --

    @property
    def envelopes(self) -> tuple[str, ...]:
        """Flight envelopes, most favourable first."""
        return self.dimensions.flight_envelope.levels

    @property
    def disturbances(self) -> tuple[str, ...]:
        """Disturbance levels, most favourable first."""
        return self.dimensions.atmospheric_disturbance.levels

    @property
    def failures(self) -> tuple[str, ...]:
        """Failure conditions, most favourable first."""
        return self.dimensions.failure_condition.levels

    def cell(self, phase: str, envelope: str, disturbance: str, failure: str) -> Cell:
        """The cell of the matrix, :class:`InputError` naming an unknown coordinate."""
        table = self.phase(phase)
        for value, levels, what in (
            (failure, self.failures, "failure condition"),
            (disturbance, self.disturbances, "disturbance"),
            (envelope, self.envelopes, "envelope"),
        ):
            if value not in levels:
                raise InputError(f"unknown {what} {value!r}; one of {list(levels)}")
        return table.cells[failure][disturbance][envelope]

    def phase(self, phase: str) -> PhaseTable:
        """The table of a phase of flight, :class:`InputError` when the phase is unknown."""
        if phase not in self.phases:
            raise InputError(f"unknown phase of flight {phase!r}; one of {list(self.phases)}")
        return self.phases[phase]

    def required_rating(
        self,
        phase: str,
        envelope: str,
        disturbance: str,
        failure: str,
        *,
        extremely_improbable: bool | None = None,
    ) -> RequiredRating:
        """The minimum acceptable rating of a cell with the notes applied.

        Parameters
        ----------
        phase, envelope, disturbance, failure : str
            The cell (e.g. ``"cruise"``, ``"LFE"``, ``"moderate"``, ``"extremely_remote"``).
        extremely_improbable : bool, optional
            For a NOTE 2 cell: whether the combination has been shown extremely improbable
            (the applicant's safety assessment). ``None``, not shown: the CON minimum applies.

        Returns
        -------
        RequiredRating
        """
        cell = self.cell(phase, envelope, disturbance, failure)
        table = self.phases[phase]
        notes = tuple(cell.notes)
        semantics = [self.notes[n].semantics for n in notes]
        key = CellKey(phase, failure, disturbance, envelope)
        transient = any(s.transient for s in semantics)
        common = {"notes": notes, "status": table.status, "transient": transient}
        if cell.rating == "n/a":
            basis = "n/a in the matrix: combination not assessed"
            return RequiredRating(key, None, "n/a", basis, **common)
        if cell.rating is not None:
            basis = f"{cell.rating} from the {phase} table"
            if transient:
                basis += " (NOTE 1: transient condition)"
            return RequiredRating(key, cell.rating, "minimum", basis, **common)
        note = next(n for n, s in zip(notes, semantics, strict=True) if s.minimum_rating_otherwise)
        sem = self.notes[note].semantics
        name = note.replace("NOTE", "NOTE ")
        if sem.not_considered_when_extremely_improbable and extremely_improbable:
            basis = f"{name}: combination shown extremely improbable; not considered"
            return RequiredRating(key, None, "not_considered", basis, **common)
        basis = (
            f"{name}: combination probability greater than extremely improbable; minimum "
            f"{sem.minimum_rating_otherwise}"
            if extremely_improbable is False
            else f"{name}: combination not shown extremely improbable; minimum "
            f"{sem.minimum_rating_otherwise} applies"
        )
        return RequiredRating(key, sem.minimum_rating_otherwise, "minimum", basis, **common)


def load_mhqrm(
    path: str | os.PathLike | None = None, *, overrides: Sequence[str | os.PathLike] = ()
) -> MhqrmDefinition:
    """Read and validate an MHQRM matrix file, then the user's table files.

    Parameters
    ----------
    path : path-like, optional
        The file; by default the bundled ``requirements/mhqrm-vtol2135.yaml``.
    overrides : sequence of path-like
        Files read after it, in order (a plan's ``mhqrm.table_files``), each with ``phases``
        (and optionally ``documents``): a phase table of a known name replaces it, a new one is
        added.

    Returns
    -------
    MhqrmDefinition

    Raises
    ------
    InputError
        When the file is missing or malformed, naming the file and the field.
    """
    file = Path(path) if path is not None else data_dir("requirements") / MHQRM_FILE
    extra = [Path(p) for p in overrides]
    data, named = read_yaml_with_overrides(file, extra, "phases", merged=("documents",))
    return validate(MhqrmDefinition, data, file=named)


def required_rating(
    phase: str,
    envelope: str,
    disturbance: str,
    failure: str,
    *,
    extremely_improbable: bool | None = None,
    definition: MhqrmDefinition | None = None,
) -> RequiredRating:
    """:meth:`MhqrmDefinition.required_rating` of ``definition`` (default: the bundled file)."""
    definition = definition if definition is not None else load_mhqrm()
    return definition.required_rating(
        phase, envelope, disturbance, failure, extremely_improbable=extremely_improbable
    )
