"""What a cell is judged on: its key, its required rating, and the outcome of each applicable
criterion (nominal Level, Level probabilities or per-sample Level codes)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, NamedTuple

import numpy as np

from hqcert.errors import InputError
from hqcert.levels import LEVEL_UNDEFINED, level_to_rating


class CellKey(NamedTuple):
    """Coordinates of a cell."""

    phase: str
    failure: str
    disturbance: str
    envelope: str


@dataclass(frozen=True)
class RequiredRating:
    """The minimum acceptable rating of a cell.

    Attributes
    ----------
    key : CellKey
        The cell.
    rating : {"SAT", "ADQ", "CON"} or None
        The minimum; ``None`` when the cell is not considered (NOTE 2) or n/a.
    kind : {"minimum", "n/a", "not_considered"}
        A minimum applies; the matrix does not assess the combination; the combination is not
        considered (NOTE 2, shown extremely improbable).
    basis : str
        Where the minimum comes from (the table, a note).
    notes : tuple of str
        Note ids of the cell.
    status : str
        Status of the table the minimum comes from.
    transient : bool
        The minimum applies to a transient (NOTE 1).
    """

    key: CellKey
    rating: str | None
    kind: Literal["minimum", "n/a", "not_considered"]
    basis: str
    notes: tuple[str, ...] = ()
    status: str = "sourced"
    transient: bool = False

    @property
    def considered(self) -> bool:
        """Whether a minimum applies (the cell is judged)."""
        return self.kind == "minimum"

    def to_dict(self) -> dict:
        return {
            "rating": self.rating,
            "kind": self.kind,
            "basis": self.basis,
            "notes": list(self.notes),
            "status": self.status,
            "transient": self.transient,
        }


def _worse_than(reason: str | None) -> int | None:
    """What a Level-less criterion result says about the Level, from its reason."""
    if reason is None:
        return None
    if reason.startswith("worse than Level 3"):
        return 3
    if reason.startswith("not Level 1"):
        return 1
    return None


@dataclass(frozen=True, eq=False)
class CriterionOutcome:
    """The result of one applicable criterion in one cell.

    Parameters
    ----------
    criterion_id : str
        The criterion.
    status : {"sourced", "provisional", "illustrative"}
        Status of the criterion.
    level : {1, 2, 3} or None
        Nominal predicted Level; ``None`` when not computable or worse than Level 3.
    reason : str, optional
        Why ``level`` is ``None``.
    worse_than_level : {1, 3} or None
        With ``level=None``: the Level is known to be worse than this (1: not Level 1, Level 2/3
        boundary not encoded; 3: worse than Level 3, unacceptable). ``None``: undefined.
    sample_levels : array of int, shape (n_samples,), optional
        Per-sample Levels of the Monte Carlo run, the codes of
        :func:`hqcert.criteria.library.levels`: 1, 2, 3; 4 no Level because worse than the
        lowest encoded boundary; 0 (or ``None``/NaN) undefined. Samples coded 0 or 4 meet no
        minimum. Sample ``i`` of every criterion of a cell is the same draw.
    level_probabilities : (float, float, float), optional
        ``(P(L1), P(L2), P(L3))`` when per-sample Levels are not available; the remainder is the
        probability of no Level. Needs ``n_samples``.
    n_samples : int, optional
        Number of Monte Carlo samples behind ``level_probabilities`` (taken from
        ``sample_levels`` when given).
    check_id, condition : str, optional
        The plan check and flight condition the result comes from.
    """

    criterion_id: str
    status: str
    level: int | None = None
    reason: str | None = None
    worse_than_level: int | None = None
    sample_levels: np.ndarray | None = None
    level_probabilities: tuple[float, float, float] | None = None
    n_samples: int | None = None
    check_id: str | None = None
    condition: str | None = None

    def __post_init__(self):
        where = f"criterion outcome {self.criterion_id}"
        if self.status not in ("sourced", "provisional", "illustrative"):
            raise InputError(f"{where}: unknown status {self.status!r}")
        if self.level not in (None, 1, 2, 3):
            raise InputError(f"{where}: level must be 1, 2, 3 or None, got {self.level!r}")
        if self.level is not None and self.worse_than_level is not None:
            raise InputError(f"{where}: worse_than_level only goes with level None")
        if self.worse_than_level not in (None, 1, 3):
            raise InputError(f"{where}: worse_than_level must be 1, 3 or None")
        if self.sample_levels is not None:
            samples = _sample_codes(self.sample_levels, where)
            if self.n_samples is not None and self.n_samples != samples.size:
                raise InputError(f"{where}: n_samples {self.n_samples} != {samples.size} samples")
            object.__setattr__(self, "sample_levels", samples)
            object.__setattr__(self, "n_samples", int(samples.size))
            if self.level_probabilities is not None:
                raise InputError(f"{where}: give sample_levels or level_probabilities, not both")
        elif self.level_probabilities is not None:
            probabilities = tuple(float(p) for p in self.level_probabilities)
            if len(probabilities) != 3 or any(not 0.0 <= p <= 1.0 for p in probabilities):
                raise InputError(f"{where}: level_probabilities must be three values in [0, 1]")
            if sum(probabilities) > 1.0 + 1e-9:
                raise InputError(f"{where}: level_probabilities add up to more than 1")
            if self.n_samples is None or self.n_samples < 1:
                raise InputError(f"{where}: level_probabilities need n_samples ≥ 1")
            object.__setattr__(self, "level_probabilities", probabilities)

    @classmethod
    def from_level_result(cls, result, **kwargs) -> CriterionOutcome:
        """From a :class:`hqcert.criteria.library.LevelResult` (``kwargs``: the other fields)."""
        return cls(
            result.criterion_id,
            result.status,
            result.level,
            result.reason,
            _worse_than(result.reason) if result.level is None else None,
            **kwargs,
        )

    @classmethod
    def from_check(cls, check, **kwargs) -> CriterionOutcome:
        """From an assessment check result (reads ``criterion_id``, ``status``, ``level``,
        ``reason``, ``id`` and ``condition``; ``kwargs``: the Monte Carlo fields)."""
        return cls(
            check.criterion_id,
            check.status,
            check.level,
            check.reason if check.level is None else None,
            _worse_than(check.reason) if check.level is None else None,
            check_id=check.id,
            condition=check.condition,
            **kwargs,
        )

    @property
    def nominal_rating(self) -> str | None:
        """SAT, ADQ or CON of the nominal Level; ``"unacceptable"`` beyond Level 3; else None."""
        if self.level is not None:
            return level_to_rating(self.level)
        return "unacceptable" if self.worse_than_level == 3 else None

    @property
    def has_monte_carlo(self) -> bool:
        return self.sample_levels is not None or self.level_probabilities is not None


def _sample_codes(values, where: str) -> np.ndarray:
    """Per-sample Levels as a read-only int array (None and NaN → 0, undefined)."""
    raw = np.asarray(values, dtype=object)
    if raw.ndim != 1 or raw.size == 0:
        raise InputError(f"{where}: sample_levels must be a non-empty 1-D array")
    try:
        as_float = np.array([np.nan if v is None else v for v in raw], dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"{where}: sample_levels must be numbers or None") from None
    as_float[np.isnan(as_float)] = LEVEL_UNDEFINED
    codes = as_float.astype(int)
    if not np.array_equal(codes, as_float) or codes.min() < 0 or codes.max() > 4:
        raise InputError(f"{where}: sample_levels must be 0 (undefined), 1, 2, 3 or 4")
    codes.setflags(write=False)
    return codes


@dataclass(frozen=True)
class CellInput:
    """The criterion results of one flight condition for one cell (input of
    :func:`evaluate_matrix`).

    Parameters
    ----------
    condition : str
        Flight condition of the plan (mapped to a phase of flight).
    failure, disturbance, envelope : str
        The cell coordinates the condition was flown at.
    outcomes : sequence of CriterionOutcome
        The applicable criteria at that condition.
    rests_on : tuple of str
        Non-sourced assumptions the inputs rest on (e.g. ``"disturbance levels: W20 assumption
        (illustrative)"``); shown with the cell and making a compliant cell
        ``rests_on_provisional``.
    """

    condition: str
    failure: str
    disturbance: str
    envelope: str
    outcomes: tuple[CriterionOutcome, ...]
    rests_on: tuple[str, ...] = ()
