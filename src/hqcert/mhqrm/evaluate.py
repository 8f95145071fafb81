"""Evaluation of a phase of flight and of the whole matrix from the cell inputs of an assessment."""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Collection, Mapping, Sequence

from hqcert.errors import InputError
from hqcert.mhqrm.cell import evaluate_cell
from hqcert.mhqrm.confidence import ConfidenceRule
from hqcert.mhqrm.inputs import CellInput, CellKey, CriterionOutcome
from hqcert.mhqrm.matrix import MhqrmDefinition
from hqcert.mhqrm.notes import apply_notes
from hqcert.mhqrm.results import CellResult, MatrixResults, PhaseResult


def evaluate_phase(
    definition: MhqrmDefinition,
    phase: str,
    cell_outcomes: Mapping[tuple[str, str, str], Sequence[CriterionOutcome]],
    rule: ConfidenceRule | None = None,
    *,
    extremely_improbable: Collection[tuple[str, str, str]] = (),
    conditions: Mapping[tuple[str, str, str], Sequence[str]] | None = None,
    rests_on: Mapping[tuple[str, str, str], Sequence[str]] | None = None,
    phase_conditions: Sequence[str] = (),
) -> PhaseResult:
    """Every cell of one phase of flight, NOTE 1 dependencies applied.

    Parameters
    ----------
    definition : MhqrmDefinition
        The matrix.
    phase : str
        Phase of flight (a key of ``definition.phases``).
    cell_outcomes : mapping of (failure, disturbance, envelope) to outcomes
        The applicable criterion results per cell; absent cells are not assessed.
    rule : ConfidenceRule, optional
        The confidence rule.
    extremely_improbable : collection of (failure, disturbance, envelope)
        NOTE 2 cells whose combination has been shown extremely improbable.
    conditions, rests_on : mapping, optional
        Per cell, the contributing flight conditions and non-sourced assumptions.
    phase_conditions : sequence of str
        The flight conditions mapped to the phase (reported).

    Returns
    -------
    PhaseResult
    """
    table = definition.phase(phase)
    rule = rule if rule is not None else ConfidenceRule()
    for key in (*cell_outcomes, *extremely_improbable):
        definition.cell(phase, key[2], key[1], key[0])  # validates the coordinates
    improbable = {tuple(k) for k in extremely_improbable}
    cells: dict[tuple[str, str, str], CellResult] = {}
    for failure in definition.failures:
        for disturbance in definition.disturbances:
            for envelope in definition.envelopes:
                key = (failure, disturbance, envelope)
                required = definition.required_rating(
                    phase,
                    envelope,
                    disturbance,
                    failure,
                    extremely_improbable=True if key in improbable else None,
                )
                cells[key] = evaluate_cell(
                    required,
                    cell_outcomes.get(key, ()),
                    rule,
                    conditions=(conditions or {}).get(key, ()),
                    rests_on=(rests_on or {}).get(key, ()),
                )
    cells = apply_notes(definition, cells)
    return PhaseResult(
        phase,
        table.label,
        table.status,
        table.status_note,
        tuple(phase_conditions),
        definition.failures,
        definition.disturbances,
        definition.envelopes,
        tuple(cells.values()),
    )


def evaluate_matrix(
    definition: MhqrmDefinition,
    phase_of_condition: Mapping[str, str],
    cell_inputs: Sequence[CellInput],
    rule: ConfidenceRule | None = None,
    *,
    extremely_improbable: Collection[CellKey | tuple[str, str, str, str]] = (),
) -> MatrixResults:
    """The MHQRM matrix results of an assessment.

    Parameters
    ----------
    definition : MhqrmDefinition
        The matrix (:func:`load_mhqrm`).
    phase_of_condition : mapping of str to str
        Phase of flight of each flight condition of the plan (e.g. ``{"cruise-40": "cruise"}``).
    cell_inputs : sequence of CellInput
        Per flight condition and cell, the applicable criterion results. Several inputs of one
        cell (several conditions of a phase) are judged together: the worst rating over all of
        them decides.
    rule : ConfidenceRule, optional
        The confidence rule (default ``ConfidenceRule()``).
    extremely_improbable : collection of CellKey
        NOTE 2 cells ``(phase, failure, disturbance, envelope)`` shown extremely improbable.

    Returns
    -------
    MatrixResults
        One :class:`PhaseResult` per phase of the definition, every cell present (cells without
        inputs are ``not_assessed``).

    Raises
    ------
    InputError
        For an unmapped condition, an unknown phase or an unknown cell coordinate.
    """
    rule = rule if rule is not None else ConfidenceRule()
    for condition, phase in phase_of_condition.items():
        if phase not in definition.phases:
            raise InputError(
                f"condition {condition!r}: unknown phase of flight {phase!r}; "
                f"one of {list(definition.phases)}"
            )
    grouped: dict[str, dict] = defaultdict(lambda: defaultdict(list))
    conditions: dict[str, dict] = defaultdict(lambda: defaultdict(list))
    assumptions: dict[str, dict] = defaultdict(lambda: defaultdict(list))
    for index, item in enumerate(cell_inputs):
        if item.condition not in phase_of_condition:
            raise InputError(
                f"cell input {index}: condition {item.condition!r} has no phase of flight; "
                f"mapped: {sorted(phase_of_condition)}"
            )
        phase = phase_of_condition[item.condition]
        try:
            definition.cell(phase, item.envelope, item.disturbance, item.failure)
        except InputError as exc:
            raise InputError(f"cell input {index} ({item.condition}): {exc.message}") from None
        key = (item.failure, item.disturbance, item.envelope)
        grouped[phase][key].extend(item.outcomes)
        conditions[phase][key].append(item.condition)
        assumptions[phase][key].extend(item.rests_on)
    improbable: dict[str, list] = defaultdict(list)
    for key in extremely_improbable:
        phase, *rest = key
        definition.phase(phase)
        improbable[phase].append(tuple(rest))
    phases = tuple(
        evaluate_phase(
            definition,
            phase,
            grouped[phase],
            rule,
            extremely_improbable=improbable[phase],
            conditions=conditions[phase],
            rests_on=assumptions[phase],
            phase_conditions=[c for c, p in phase_of_condition.items() if p == phase],
        )
        for phase in definition.phases
    )
    return MatrixResults(
        definition.title,
        definition.document,
        definition.source,
        rule,
        {name: note.text for name, note in definition.notes.items()},
        phases,
        dict(phase_of_condition),
    )
