"""MIL-F-8785C modal criteria judged on a wing-borne trim.

The modes are those of the bare airframe at the trim (controls fixed: surfaces at their trim
deflection, lift rotors stopped, pusher speed held), classified by :mod:`hqcert.criteria.modes`
and judged by :func:`hqcert.criteria.library.evaluate` against every criterion of
``requirements/mil-f-8785c.yaml`` for the flight phase category.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from hqcert.criteria import modes as classify
from hqcert.criteria.library import Criterion, LevelResult, evaluate, load_criteria
from hqcert.dynamics.linearize import linearize_bare_airframe
from hqcert.dynamics.trim import TrimResult
from hqcert.errors import InputError
from hqcert.metrics.modes import Mode, modes
from hqcert.model.load import Aircraft
from hqcert.resources import data_dir

CLASSIFIERS = {
    "short_period": classify.short_period,
    "phugoid": classify.phugoid,
    "dutch_roll": classify.dutch_roll,
    "roll_subsidence": classify.roll_subsidence,
    "spiral": classify.spiral,
}


@dataclass(frozen=True)
class CruiseModeResult:
    """One MIL-F-8785C criterion on the mode it reads.

    Attributes
    ----------
    mode : str
        Mode kind (``short_period``, ``phugoid``, ``dutch_roll``, ``roll_subsidence``,
        ``spiral``).
    quantities : dict
        ζ, ωn [rad/s], ζωn [rad/s], time to double [s], time constant [s] of the chosen mode.
    level : LevelResult
        Level, margin and status; undefined (``level.level is None``) with ``level.reason``
        when no mode of the kind exists (``mode_reason``).
    chosen : Mode or None
        The mode judged.
    mode_reason : str or None
        Why no mode was chosen.
    """

    mode: str
    quantities: dict
    level: LevelResult
    chosen: Mode | None
    mode_reason: str | None

    def to_dict(self) -> dict:
        return {
            "criterion": self.level.criterion_id,
            "mode": self.mode,
            "quantities": self.quantities,
            "level": self.level.level,
            "margin_pct": self.level.margin_pct,
            "status": self.level.status,
            "reason": self.level.reason if self.mode_reason is None else self.mode_reason,
        }


@dataclass(frozen=True)
class CruiseJudgement:
    """Every MIL-F-8785C modal criterion of one category at one wing-borne trim."""

    speed_m_s: float
    category: str
    results: tuple[CruiseModeResult, ...]

    def to_dict(self) -> dict:
        return {
            "speed_m_s": self.speed_m_s,
            "category": self.category,
            "results": [r.to_dict() for r in self.results],
        }


def judge_cruise_modes(
    aircraft: Aircraft, result: TrimResult, *, category: Literal["A", "B", "C"] = "B"
) -> CruiseJudgement:
    """Judge the bare-airframe modes of a wing-borne trim against MIL-F-8785C.

    Parameters
    ----------
    aircraft : Aircraft
        The model.
    result : TrimResult
        A trim with the lift rotors stopped (``lift_rotors="stopped"``).
    category : {"A", "B", "C"}
        Flight phase category (B: climb, cruise, descent).

    Raises
    ------
    InputError
        For a trim with the lift rotors powered (the fixed-wing criteria do not apply).
    """
    if result.lift_rotors != "stopped":
        raise InputError(
            "MIL-F-8785C cruise criteria apply to a wing-borne trim (lift rotors stopped)"
        )
    found = bare_airframe_modes(aircraft, result)
    library = load_criteria(data_dir("requirements") / "mil-f-8785c.yaml")
    judged = [
        judge_mode(criterion, found)
        for criterion in library.criteria
        if category in criterion.categories and criterion.metric.name in CLASSIFIERS
    ]
    return CruiseJudgement(result.condition.speed_m_s, category, tuple(judged))


def bare_airframe_modes(aircraft: Aircraft, result: TrimResult) -> list[Mode]:
    """Modes of the bare airframe at a trim (controls fixed), the modes fixed-wing criteria read."""
    return modes(linearize_bare_airframe(aircraft, result))


def judge_mode(criterion: Criterion, found: list[Mode]) -> CruiseModeResult:
    """One modal criterion on the mode of its kind (``criterion.metric.name``) among ``found``.

    Raises
    ------
    InputError
        When the criterion reads no fixed-wing mode kind.
    """
    kind = criterion.metric.name
    if kind not in CLASSIFIERS:
        raise InputError(
            f"criterion {criterion.id} reads {kind!r}, not a mode of {', '.join(CLASSIFIERS)}"
        )
    choice = CLASSIFIERS[kind](found)
    quantities = choice.quantities
    return CruiseModeResult(
        kind, quantities, evaluate(criterion, quantities), choice.mode, choice.reason
    )
