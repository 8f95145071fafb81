"""MHQRM ratings (SAT, ADQ, CON, unacceptable), their order, and the cell statuses."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal

Rating = Literal["SAT", "ADQ", "CON"]
#: Ratings from best to worst.
RATING_ORDER: tuple[str, ...] = ("SAT", "ADQ", "CON", "unacceptable")
_RANK = {rating: rank for rank, rating in enumerate(RATING_ORDER, start=1)}

COMPLIANT = "compliant"
RESTS_ON_PROVISIONAL = "rests_on_provisional"
NOT_COMPLIANT = "not_compliant"
NOT_ASSESSED = "not_assessed"
NOT_CONSIDERED = "not_considered"
CELL_STATUSES = (COMPLIANT, RESTS_ON_PROVISIONAL, NOT_COMPLIANT, NOT_ASSESSED, NOT_CONSIDERED)


def rating_rank(rating: str) -> int:
    """Rank of a rating, 1 best: SAT 1, ADQ 2, CON 3, unacceptable 4."""
    try:
        return _RANK[rating]
    except KeyError:
        raise ValueError(f"rating must be one of {list(RATING_ORDER)}, got {rating!r}") from None


def rating_at_least(rating: str | None, required: str) -> bool:
    """Whether ``rating`` is at least as good as ``required`` (``None``, undefined: False)."""
    return rating is not None and rating_rank(rating) <= rating_rank(required)


def worst_rating(ratings: Sequence[str]) -> str:
    """The worst of ``ratings`` (at least one)."""
    return max(ratings, key=rating_rank)
