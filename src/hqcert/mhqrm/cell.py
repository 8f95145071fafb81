"""The verdict of one cell from the outcomes of its applicable criteria."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from hqcert.errors import InputError
from hqcert.levels import LEVEL_UNDEFINED
from hqcert.mhqrm.confidence import ConfidenceRule, wilson_lower_bound
from hqcert.mhqrm.inputs import CriterionOutcome, RequiredRating
from hqcert.mhqrm.ratings import (
    COMPLIANT,
    NOT_ASSESSED,
    NOT_COMPLIANT,
    NOT_CONSIDERED,
    RESTS_ON_PROVISIONAL,
    rating_rank,
    worst_rating,
)
from hqcert.mhqrm.results import CellResult, CriterionCellResult


def _combine(probabilities: Sequence[float], how: str) -> float:
    if how == "bonferroni":
        return max(0.0, 1.0 - sum(1.0 - p for p in probabilities))
    return math.prod(probabilities)


_RATING_OF_RANK = {1: "SAT", 2: "ADQ", 3: "CON", 4: "no_level"}
# rank of a sample code 0..4 (undefined, Level 1, 2, 3, worse than Level 3): no Level is worst
_SAMPLE_RANK = np.array([4, 1, 2, 3, 4])


def evaluate_cell(
    required: RequiredRating,
    outcomes: Sequence[CriterionOutcome],
    rule: ConfidenceRule | None = None,
    *,
    conditions: Sequence[str] = (),
    rests_on: Sequence[str] = (),
) -> CellResult:
    """The verdict of one cell from the results of its applicable criteria.

    NOTE 1 dependencies between cells are applied by :func:`~hqcert.mhqrm.evaluate.evaluate_phase` /
    :func:`~hqcert.mhqrm.evaluate.evaluate_matrix`, not here.

    Parameters
    ----------
    required : RequiredRating
        The cell's minimum (:meth:`~hqcert.mhqrm.matrix.MhqrmDefinition.required_rating`).
    outcomes : sequence of CriterionOutcome
        The applicable criteria (over every flight condition of the cell). With per-sample
        Levels, every array of the cell must have the same length (the same Monte Carlo draws).
    rule : ConfidenceRule, optional
        Default ``ConfidenceRule()`` (P ≥ 0.95, no lower bound, Bonferroni).
    conditions : sequence of str
        Flight conditions behind the outcomes (reported).
    rests_on : sequence of str
        Further non-sourced items the inputs rest on.

    Returns
    -------
    CellResult
    """
    rule = rule if rule is not None else ConfidenceRule()
    outcomes = tuple(outcomes)
    items, weakest = _rests_on(required, outcomes, rests_on)
    cell = _Cell(
        required, _predicted_rating(outcomes), items, weakest, tuple(dict.fromkeys(conditions))
    )
    if not required.considered:
        status = NOT_CONSIDERED if required.kind == "not_considered" else NOT_ASSESSED
        return cell.result(status, required.basis)
    if not outcomes:
        return cell.result(NOT_ASSESSED, "no criterion results for this cell")
    rank = rating_rank(required.rating)
    criteria = [_criterion_result(o, rank, rule) for o in outcomes]
    evidence = _evidence(required, outcomes, criteria, rank, rule)
    if not evidence.events and rule.require_probability:
        return cell.result(
            NOT_ASSESSED,
            "no Monte Carlo results and the confidence rule requires a probability",
            combination="deterministic",
            criteria=criteria,
        )
    p, decision = _decision(evidence, rule)
    summary = {
        "p_meet": p,
        "p_decision": decision if evidence.events else None,
        "n_samples": evidence.n_joint,
        "n_meet": evidence.n_meet,
        "rating_probabilities": _rating_distribution(outcomes, evidence.sampled),
        "combination": _combination_text(evidence, rule, required.rating),
        "criteria": criteria,
    }
    status, reason = _verdict(cell, evidence, decision, rule)
    return cell.result(status, reason, **summary)


@dataclass(frozen=True)
class _Cell:
    """What every result of a cell carries, whatever its verdict."""

    required: RequiredRating
    predicted: str | None
    rests_on: tuple[str, ...]
    rests_on_status: str | None
    conditions: tuple[str, ...]

    def result(self, status: str, reason: str | None, **numbers) -> CellResult:
        fields = {
            "p_meet": None,
            "p_decision": None,
            "n_samples": None,
            "n_meet": None,
            "rating_probabilities": None,
            "combination": "",
        } | numbers
        fields["criteria"] = tuple(fields.get("criteria", ()))
        return CellResult(
            key=self.required.key,
            required=self.required,
            predicted_rating=self.predicted,
            status=status,
            reason=reason,
            rests_on=self.rests_on,
            rests_on_status=self.rests_on_status,
            conditions=self.conditions,
            **fields,
        )


def _predicted_rating(outcomes: Sequence[CriterionOutcome]) -> str | None:
    """The worst nominal rating over the criteria; None when one of them has no rating."""
    nominal = [o.nominal_rating for o in outcomes]
    if "unacceptable" in nominal:
        return "unacceptable"
    if outcomes and None not in nominal:
        return worst_rating(nominal)
    return None


def _rests_on(
    required: RequiredRating, outcomes: Sequence[CriterionOutcome], further: Sequence[str]
) -> tuple[tuple[str, ...], str | None]:
    """The non-sourced items the verdict rests on (the minimum, the criteria, the assumptions)
    and the weakest of their statuses (``illustrative`` before ``provisional``; None when every
    item is sourced). An assumption counts as illustrative unless its text says provisional."""
    rests = list(further)
    statuses = ["provisional" if "provisional" in item else "illustrative" for item in further]
    if required.status != "sourced":
        rests.insert(0, f"{required.key.phase} minimum ratings ({required.status})")
        statuses.append(required.status)
    for o in outcomes:
        if o.status != "sourced":
            rests.append(f"{o.criterion_id} ({o.status})")
            statuses.append(o.status)
    weakest = next((s for s in ("illustrative", "provisional") if s in statuses), None)
    return tuple(dict.fromkeys(rests)), weakest


@dataclass(frozen=True)
class _Evidence:
    """The probabilistic events of a cell and the criteria judged at their nominal Level.

    ``events`` holds ``(probability, n_samples)``: one joint event over the criteria with
    per-sample Levels, one per criterion with Level probabilities only. ``level_adjusted`` is
    the one-sided level of each event's lower bound (Bonferroni over the events).
    """

    sampled: list[CriterionOutcome]
    marginal: list[CriterionOutcome]
    events: list[tuple[float, int]]
    n_meet: int | None
    n_joint: int | None
    deterministic: list[CriterionCellResult]
    known_fail: list[CriterionCellResult]
    undefined: list[CriterionCellResult]
    level_adjusted: float


def _evidence(
    required: RequiredRating,
    outcomes: Sequence[CriterionOutcome],
    criteria: Sequence[CriterionCellResult],
    rank: int,
    rule: ConfidenceRule,
) -> _Evidence:
    sampled = [o for o in outcomes if o.sample_levels is not None]
    marginal = [o for o in outcomes if o.sample_levels is None and o.level_probabilities]
    n_events = (1 if sampled else 0) + len(marginal)
    level_adjusted = rule.lower_bound_level
    if n_events > 1:
        level_adjusted = 1.0 - (1.0 - rule.lower_bound_level) / n_events
    if sampled and len({o.sample_levels.size for o in sampled}) != 1:
        sizes = {o.criterion_id: int(o.sample_levels.size) for o in sampled}
        raise InputError(
            f"cell {'/'.join(required.key)}: per-sample Level arrays differ in length {sizes}; "
            "they must come from the same Monte Carlo samples"
        )
    events: list[tuple[float, int]] = []
    n_meet = n_joint = None
    deterministic = [c for o, c in zip(outcomes, criteria, strict=True) if not o.has_monte_carlo]
    known_fail = [c for c in deterministic if c.p_meet == 0.0]
    if sampled:
        codes = np.stack([o.sample_levels for o in sampled])
        meets = np.all((codes >= 1) & (codes <= rank), axis=0)
        if known_fail:  # a criterion that fails at its nominal Level fails in every sample
            meets[:] = False
        n_joint, n_meet = int(meets.size), int(np.count_nonzero(meets))
        events.append((n_meet / n_joint, n_joint))
    for o, c in zip(outcomes, criteria, strict=True):
        if o.sample_levels is None and o.level_probabilities is not None:
            events.append((c.p_meet, o.n_samples))
    return _Evidence(
        sampled=sampled,
        marginal=marginal,
        events=events,
        n_meet=n_meet,
        n_joint=n_joint,
        deterministic=deterministic,
        known_fail=known_fail,
        undefined=[c for c in deterministic if c.p_meet is None],
        level_adjusted=level_adjusted,
    )


def _decision(evidence: _Evidence, rule: ConfidenceRule) -> tuple[float | None, float]:
    """The probability of meeting the minimum and the value compared with the confidence."""
    if not evidence.events:
        return None, 0.0 if evidence.known_fail else 1.0
    if evidence.known_fail:
        return 0.0, 0.0
    p = _combine([e[0] for e in evidence.events], rule.marginal_combination)
    if rule.lower_bound != "wilson":
        return p, p
    bounds = [wilson_lower_bound(pe, ne, evidence.level_adjusted) for pe, ne in evidence.events]
    return p, _combine(bounds, rule.marginal_combination)


def _combination_text(evidence: _Evidence, rule: ConfidenceRule, required: str) -> str:
    """How the decision value was obtained, in words."""
    if not evidence.events:
        return "deterministic: nominal predicted rating against the minimum"
    parts = []
    if evidence.sampled:
        parts.append(
            f"joint per-sample worst rating over {len(evidence.sampled)} criteria "
            f"({evidence.n_meet}/{evidence.n_joint} samples meet {required})"
        )
    if evidence.marginal:
        how = "Bonferroni bound" if rule.marginal_combination == "bonferroni" else "product"
        parts.append(f"{how} with {len(evidence.marginal)} per-criterion probabilities")
    if evidence.deterministic:
        parts.append(f"{len(evidence.deterministic)} criteria at their nominal Level (P 0 or 1)")
    if rule.lower_bound == "wilson":
        parts.append(f"Wilson lower bound at one-sided {100 * evidence.level_adjusted:.4g} %")
    return "; ".join(parts)


def _verdict(
    cell: _Cell, evidence: _Evidence, decision: float, rule: ConfidenceRule
) -> tuple[str, str | None]:
    """The cell status and its reason."""
    required = cell.required.rating
    if decision < rule.confidence:
        fails = [c.criterion_id for c in evidence.known_fail]
        needed = f"P {decision:.4g} < {rule.confidence:g}" if evidence.events else ""
        if fails and not evidence.events:
            reason = f"predicted {cell.predicted or 'rating'} where {required} is required " + (
                f"({', '.join(fails)})"
            )
        elif fails:
            reason = f"{', '.join(fails)} nominally worse than {required}; {needed}"
        else:
            reason = f"{needed} of meeting {required}"
        return NOT_COMPLIANT, reason
    if evidence.undefined:
        which = "; ".join(
            f"{c.criterion_id}: {c.reason or 'undefined'}" for c in evidence.undefined
        )
        return NOT_ASSESSED, f"criterion undefined: {which}"
    return (RESTS_ON_PROVISIONAL if cell.rests_on else COMPLIANT), None


def _criterion_result(o: CriterionOutcome, rank: int, rule: ConfidenceRule) -> CriterionCellResult:
    """One criterion's probability of meeting the minimum of rank ``rank``."""
    lower = n_undefined = None
    if o.sample_levels is not None:
        codes = o.sample_levels
        p = float(np.count_nonzero((codes >= 1) & (codes <= rank))) / codes.size
        n_undefined = int(np.count_nonzero(codes == LEVEL_UNDEFINED))
        basis = "samples"
    elif o.level_probabilities is not None:
        p = float(sum(o.level_probabilities[:rank]))
        basis = "level_probabilities"
    elif o.level is not None:
        p, basis = (1.0 if o.level <= rank else 0.0), "deterministic"
    elif o.worse_than_level is not None and o.worse_than_level >= rank:
        p, basis = 0.0, "deterministic"
    else:
        p, basis = None, "undefined"
    if basis in ("samples", "level_probabilities") and rule.lower_bound == "wilson":
        lower = wilson_lower_bound(min(p, 1.0), o.n_samples, rule.lower_bound_level)
    return CriterionCellResult(
        criterion_id=o.criterion_id,
        check_id=o.check_id,
        condition=o.condition,
        status=o.status,
        level=o.level,
        rating=o.nominal_rating,
        reason=o.reason,
        p_meet=p,
        p_meet_lower=lower,
        n_samples=o.n_samples,
        n_undefined_samples=n_undefined,
        basis=basis,
    )


def _rating_distribution(outcomes, sampled) -> dict | None:
    """Probabilities of the cell's worst rating (SAT, ADQ, CON, no Level) when exactly known."""
    if sampled and len(sampled) == len(outcomes):
        ranks = _SAMPLE_RANK[np.stack([o.sample_levels for o in sampled])].max(axis=0)
        n = ranks.size
        return {name: int(np.count_nonzero(ranks == r)) / n for r, name in _RATING_OF_RANK.items()}
    if len(outcomes) == 1 and outcomes[0].level_probabilities is not None:
        p1, p2, p3 = outcomes[0].level_probabilities
        return {"SAT": p1, "ADQ": p2, "CON": p3, "no_level": max(0.0, 1.0 - p1 - p2 - p3)}
    return None
