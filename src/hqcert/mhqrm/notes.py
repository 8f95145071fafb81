"""NOTE 1 (transient) between the cells of a phase: more favourable envelopes must comply, a
better rating is expected at a lower disturbance level, open items."""

from __future__ import annotations

import dataclasses

from hqcert.mhqrm.matrix import MhqrmDefinition
from hqcert.mhqrm.ratings import NOT_ASSESSED, NOT_COMPLIANT, NOT_CONSIDERED, rating_rank


def apply_notes(definition: MhqrmDefinition, cells: dict) -> dict:
    """NOTE 1: more favourable envelopes must comply; lower-disturbance expectation; open items."""
    envelopes, disturbances = definition.envelopes, definition.disturbances
    out = dict(cells)
    for (failure, disturbance, envelope), cell in cells.items():
        semantics = [definition.notes[n].semantics for n in cell.required.notes]
        if not cell.required.considered or not semantics:
            continue
        open_items = [item for s in semantics for item in s.open_items]
        links, status, reason = [], cell.status, cell.reason
        if any(s.more_favourable_envelopes_must_comply for s in semantics):
            for better in envelopes[: envelopes.index(envelope)]:
                other = cells[(failure, disturbance, better)]
                if other.status == NOT_CONSIDERED:
                    continue
                links.append(
                    {
                        "rule": "more favourable envelope must comply (NOTE 1)",
                        "envelope": better,
                        "disturbance": disturbance,
                        "required": other.required.rating,
                        "status": other.status,
                    }
                )
            failing = [lk["envelope"] for lk in links if lk["status"] == NOT_COMPLIANT]
            missing = [lk["envelope"] for lk in links if lk["status"] == NOT_ASSESSED]
            if cell.met and failing:
                status = NOT_COMPLIANT
                reason = f"NOTE 1: more favourable envelope not compliant: {', '.join(failing)}"
            elif cell.met and missing:
                status = NOT_ASSESSED
                reason = f"NOTE 1: more favourable envelope not assessed: {', '.join(missing)}"
        if any(s.better_rating_expected_at_lower_disturbance for s in semantics):
            here = cell.predicted_rating
            for lower in disturbances[: disturbances.index(disturbance)]:
                other = cells[(failure, lower, envelope)].predicted_rating
                if (
                    here is not None
                    and other is not None
                    and rating_rank(other) > rating_rank(here)
                ):
                    open_items.append(
                        f"NOTE 1 expectation not met: predicted {other} in {lower} disturbance, "
                        f"worse than {here} in {disturbance}"
                    )
        out[(failure, disturbance, envelope)] = dataclasses.replace(
            cell,
            status=status,
            reason=reason,
            open_items=tuple(dict.fromkeys(open_items)),
            links=tuple(links),
        )
    return out
