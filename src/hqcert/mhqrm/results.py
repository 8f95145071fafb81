"""Results of the MHQRM evaluation: per criterion in a cell, per cell, per phase, the matrix."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass, field

from hqcert.errors import InputError
from hqcert.formatting import format_number
from hqcert.mhqrm.confidence import ConfidenceRule
from hqcert.mhqrm.inputs import CellKey, RequiredRating
from hqcert.mhqrm.ratings import (
    CELL_STATUSES,
    COMPLIANT,
    NOT_ASSESSED,
    NOT_COMPLIANT,
    NOT_CONSIDERED,
    RESTS_ON_PROVISIONAL,
)


@dataclass(frozen=True)
class CriterionCellResult:
    """One criterion's contribution to a cell.

    Attributes
    ----------
    p_meet : float or None
        P(this criterion's rating at least as good as required); 0 or 1 for a criterion without
        Monte Carlo results; ``None`` when unknown (undefined).
    p_meet_lower : float or None
        Wilson lower bound of ``p_meet`` at the rule's level (Monte Carlo only).
    basis : {"samples", "level_probabilities", "deterministic", "undefined"}
    """

    criterion_id: str
    check_id: str | None
    condition: str | None
    status: str
    level: int | None
    rating: str | None
    reason: str | None
    p_meet: float | None
    p_meet_lower: float | None
    n_samples: int | None
    n_undefined_samples: int | None
    basis: str

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


@dataclass(frozen=True)
class CellResult:
    """The verdict of one cell.

    Attributes
    ----------
    key : CellKey
        The cell.
    required : RequiredRating
        The minimum with its basis.
    predicted_rating : str or None
        Worst nominal rating over the criteria (``None`` when one is undefined).
    p_meet : float or None
        Estimated ``P(rating at least as good as required)`` (``None`` without Monte Carlo).
    p_decision : float or None
        The value compared with the confidence (``p_meet`` or its Wilson bound).
    n_samples : int or None
        Monte Carlo samples of the joint estimate over the criteria with per-sample Levels.
    n_meet : int or None
        Of those, the samples whose worst rating meets the minimum (exact; 0 when a criterion
        without samples fails at its nominal Level, which fails every sample).
    rating_probabilities : dict or None
        ``SAT``, ``ADQ``, ``CON`` and ``no_level`` (worse than Level 3 or undefined): the
        probabilities of the cell's worst rating, when known exactly (per-sample Levels for every
        criterion, or a single criterion).
    combination : str
        How ``p_meet`` was formed.
    status : str
        One of :data:`CELL_STATUSES`.
    reason : str or None
        Why (not compliant, not assessed, not considered).
    rests_on : tuple of str
        Non-sourced items the verdict rests on.
    rests_on_status : str or None
        The weakest status among them (``illustrative`` before ``provisional``).
    open_items : tuple of str
        What the notes require that predicted-HQ criteria cannot show, and unmet expectations.
    links : tuple of dict
        NOTE 1 dependencies: the more favourable envelope cells and their statuses.
    conditions : tuple of str
        Flight conditions that contributed.
    criteria : tuple of CriterionCellResult
    """

    key: CellKey
    required: RequiredRating
    predicted_rating: str | None
    p_meet: float | None
    p_decision: float | None
    n_samples: int | None
    n_meet: int | None
    rating_probabilities: dict | None
    combination: str
    status: str
    reason: str | None
    rests_on: tuple[str, ...]
    rests_on_status: str | None = None
    open_items: tuple[str, ...] = ()
    links: tuple[dict, ...] = ()
    conditions: tuple[str, ...] = ()
    criteria: tuple[CriterionCellResult, ...] = ()

    @property
    def met(self) -> bool:
        """Compliant, with or without provisional items."""
        return self.status in (COMPLIANT, RESTS_ON_PROVISIONAL)

    @property
    def label(self) -> str:
        """The status in words; a compliant cell on non-sourced items names the weakest."""
        if self.status == RESTS_ON_PROVISIONAL:
            return f"compliant, rests on {self.rests_on_status or 'provisional'}"
        return _LABELS[self.status]

    @property
    def evidence_text(self) -> str | None:
        """The probability with the sample counts behind it, in words (None without one); the
        same numbers as ``p_meet``, ``n_meet`` and ``n_samples``."""
        if self.p_meet is None:
            return None
        text = f"P = {format_number(self.p_meet)}"
        if self.n_meet is None or self.n_samples is None:
            return text
        counted = f"{self.n_meet} of {self.n_samples} samples meet {self.required.rating}"
        others = [c for c in self.criteria if c.basis != "samples" and c.p_meet is not None]
        if others and abs(self.n_meet / self.n_samples - self.p_meet) > 1e-12:
            lowest = min(others, key=lambda c: c.p_meet)
            counted += (
                f" on the sampled criteria; with {len(others)} other "
                f"{'criterion' if len(others) == 1 else 'criteria'}, the lowest "
                f"{lowest.criterion_id} at P = {format_number(lowest.p_meet)}"
            )
        return f"{text} ({counted})"

    def to_dict(self) -> dict:
        return {
            "phase": self.key.phase,
            "failure": self.key.failure,
            "disturbance": self.key.disturbance,
            "envelope": self.key.envelope,
            "required": self.required.to_dict(),
            "predicted_rating": self.predicted_rating,
            "p_meet": self.p_meet,
            "p_decision": self.p_decision,
            "n_samples": self.n_samples,
            "n_meet": self.n_meet,
            "rating_probabilities": self.rating_probabilities,
            "combination": self.combination,
            "status": self.status,
            "label": self.label,
            "evidence_text": self.evidence_text,
            "reason": self.reason,
            "rests_on": list(self.rests_on),
            "rests_on_status": self.rests_on_status,
            "open_items": list(self.open_items),
            "links": list(self.links),
            "conditions": list(self.conditions),
            "criteria": [c.to_dict() for c in self.criteria],
        }


_LABELS = {
    COMPLIANT: "compliant",
    NOT_COMPLIANT: "NOT COMPLIANT",
    NOT_ASSESSED: "not assessed",
    NOT_CONSIDERED: "not considered",
}


def _counts(cells: Sequence[CellResult]) -> dict[str, int]:
    counts = dict.fromkeys(CELL_STATUSES, 0)
    for cell in cells:
        counts[cell.status] += 1
    return counts


@dataclass(frozen=True)
class PhaseResult:
    """Every cell of one phase of flight, in index order (failure, disturbance, envelope)."""

    phase: str
    label: str
    status: str
    status_note: str
    conditions: tuple[str, ...]
    failures: tuple[str, ...]
    disturbances: tuple[str, ...]
    envelopes: tuple[str, ...]
    cells: tuple[CellResult, ...]

    def cell(self, failure: str, disturbance: str, envelope: str) -> CellResult:
        """The result of a cell."""
        for cell in self.cells:
            if cell.key[1:] == (failure, disturbance, envelope):
                return cell
        raise InputError(f"no cell {failure}/{disturbance}/{envelope} in phase {self.phase}")

    @property
    def counts(self) -> dict[str, int]:
        """Number of cells per status."""
        return _counts(self.cells)

    def to_dict(self) -> dict:
        return {
            "phase": self.phase,
            "label": self.label,
            "status": self.status,
            "status_note": self.status_note,
            "conditions": list(self.conditions),
            "failures": list(self.failures),
            "disturbances": list(self.disturbances),
            "envelopes": list(self.envelopes),
            "counts": self.counts,
            "cells": [c.to_dict() for c in self.cells],
        }


@dataclass(frozen=True)
class MatrixResults:
    """The MHQRM matrix verdicts of an assessment (``to_dict`` goes into ``results.json``)."""

    title: str
    document: str
    source: str
    rule: ConfidenceRule
    notes: dict[str, str]
    phases: tuple[PhaseResult, ...]
    phase_of_condition: dict[str, str] = field(default_factory=dict)

    def phase(self, name: str) -> PhaseResult:
        for phase in self.phases:
            if phase.phase == name:
                return phase
        raise InputError(f"no phase {name!r} in the matrix results")

    @property
    def counts(self) -> dict[str, int]:
        """Number of cells per status over every phase."""
        return _counts([c for p in self.phases for c in p.cells])

    @property
    def not_compliant(self) -> list[CellKey]:
        """Cells that are not compliant."""
        return [c.key for p in self.phases for c in p.cells if c.status == NOT_COMPLIANT]

    @property
    def caveats(self) -> list[str]:
        """Distinct non-sourced items the verdicts rest on."""
        seen: dict[str, None] = {}
        for phase in self.phases:
            for cell in phase.cells:
                for item in cell.rests_on:
                    seen.setdefault(item, None)
        return list(seen)

    def to_dict(self) -> dict:
        return {
            "title": self.title,
            "document": self.document,
            "source": self.source,
            "rule": self.rule.to_dict(),
            "notes": dict(self.notes),
            "phase_of_condition": dict(self.phase_of_condition),
            "counts": self.counts,
            "caveats": self.caveats,
            "phases": [p.to_dict() for p in self.phases],
        }
