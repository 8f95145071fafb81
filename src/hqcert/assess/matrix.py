"""Which check fills which MHQRM cell, and the matrix results of an assessment.

A check at a flight condition lands in the cell (phase of the condition's table, failure row,
disturbance column, envelope of the condition):

- failure row: ``nominal`` for the nominal aircraft; a failure case's MHQRM row (from its
  probability class) for the checks re-run on the failed aircraft and its transient;
- disturbance column: the check's level for turbulence checks; for calm-air checks the plan's
  ``mhqrm.calm_air_as`` (an applicant assumption, stated with the cell) or no cell at all.

Cells that no check reaches are ``not_assessed`` (they never inherit the nominal rating). A
check with a Monte Carlo probability contributes its per-sample Levels (the same samples across
the checks of the run) so the cell's probability is the joint one; a check whose probability
comes from fewer samples (the flown quickness) contributes its Level probabilities instead.
"""

from __future__ import annotations

import numpy as np

from hqcert.assess.kinds import kind_of
from hqcert.errors import InputError
from hqcert.mhqrm.evaluate import evaluate_matrix
from hqcert.mhqrm.inputs import CellInput, CriterionOutcome
from hqcert.mhqrm.matrix import load_mhqrm


def assess_mhqrm(plan, checks, uncertainty, failure_rows: dict[str, str], definition=None):
    """The MHQRM matrix results of the checks of ``plan``.

    ``failure_rows`` maps each failure case id to its MHQRM failure-condition row;
    ``definition``: the matrix (default: the bundled file, :func:`load_mhqrm`).

    Raises
    ------
    InputError
        A phase mapped to an unknown table, or a strict plan whose matrix rests on an applicant
        assumption (a table applied to another phase, calm air standing for a disturbance).
    """
    section = plan.mhqrm
    definition = definition if definition is not None else load_mhqrm()
    assumptions = _assumptions(plan, definition)
    if plan.strict and assumptions:
        raise InputError(
            "the MHQRM matrix rests on applicant assumptions, which strict runs refuse: "
            + "; ".join(assumptions)
        )
    conditions = {c.name: c for c in plan.conditions}
    phase_of = {c.name: section.tables[c.phase] for c in plan.conditions if c.phase is not None}
    by_id = {c.id: c for c in plan.checks}
    n_samples = None if uncertainty is None else uncertainty.spec.samples
    grouped: dict[tuple, list[CriterionOutcome]] = {}
    for result in checks:
        condition = conditions[result.condition]
        if condition.phase is None:
            continue
        base = by_id.get(result.id.split("@")[0])
        disturbance = _disturbance(result, base, section)
        if disturbance is None:
            continue
        failure = "nominal" if result.failure is None else failure_rows[result.failure]
        key = (result.condition, failure, disturbance, condition.envelope)
        grouped.setdefault(key, []).append(_outcome(result, n_samples))
    inputs = [
        CellInput(
            condition,
            failure,
            disturbance,
            envelope,
            tuple(outcomes),
            rests_on=tuple(_rests_on(plan, conditions[condition], disturbance, assumptions)),
        )
        for (condition, failure, disturbance, envelope), outcomes in grouped.items()
    ]
    return evaluate_matrix(
        definition,
        phase_of,
        inputs,
        section.confidence,
        extremely_improbable=[tuple(k) for k in section.extremely_improbable],
    )


def _assumptions(plan, definition) -> list[str]:
    out = []
    for phase, table in plan.mhqrm.tables.items():
        if table not in definition.phases:
            raise InputError(
                f"mhqrm.tables: phase {phase!r} maps to unknown table {table!r}; "
                f"known: {', '.join(definition.phases)}"
            )
        if table != phase:
            out.append(
                f"phase {phase!r} judged with the {table!r} table (applicant assumption, "
                "illustrative: the MOC prints only the cruise example)"
            )
    if plan.mhqrm.calm_air_as is not None:
        out.append(
            f"calm-air checks stand for the {plan.mhqrm.calm_air_as!r} disturbance level "
            "(applicant assumption, illustrative)"
        )
    return out


def _rests_on(plan, condition, disturbance: str, assumptions: list[str]) -> list[str]:
    table = plan.mhqrm.tables[condition.phase]
    out = [a for a in assumptions if f"phase {condition.phase!r}" in a and table != condition.phase]
    if disturbance == plan.mhqrm.calm_air_as:
        out += [a for a in assumptions if a.startswith("calm-air")]
    out.append(
        f"disturbance level {disturbance!r}: W20 of requirements/disturbances.yaml "
        "(applicant assumption, illustrative)"
    )
    return out


def _disturbance(result, base, section) -> str | None:
    level = None if base is None else kind_of(base).disturbance(base)
    return section.calm_air_as if level is None else level


def _outcome(result, n_samples: int | None) -> CriterionOutcome:
    probability = result.probability or {}
    samples = result.samples or {}
    levels = samples.get("levels")
    if levels is not None and n_samples is not None and len(levels) == n_samples:
        return CriterionOutcome.from_check(result, sample_levels=np.asarray(levels))
    stats = probability.get("probabilities")
    if stats:
        p = stats["level"]
        return CriterionOutcome.from_check(
            result,
            level_probabilities=(p["1"]["p"], p["2"]["p"], p["3"]["p"]),
            n_samples=p["1"]["n"],
        )
    return CriterionOutcome.from_check(result)
