"""Level codes shared by every stage: the per-sample codes of batched Level evaluation and the
MHQRM rating of a Level.

ADS-33E Levels are 1, 2 and 3. :data:`LEVEL_UNDEFINED` and :data:`LEVEL_WORSE` are the two codes
for no Level in an integer array of Levels (:func:`hqcert.criteria.library.levels`).
"""

from __future__ import annotations

#: Codes of batched Level arrays: 1, 2, 3 the Level; these two for no Level (an undefined input
#: or a point outside ``applies_when``; a point worse than the lowest encoded boundary).
LEVEL_UNDEFINED, LEVEL_WORSE = 0, 4

_RATINGS: dict[int, str] = {1: "SAT", 2: "ADQ", 3: "CON"}


def level_to_rating(level: int | None) -> str | None:
    """MHQRM rating of a Level: 1 → ``"SAT"``, 2 → ``"ADQ"``, 3 → ``"CON"``, ``None`` → ``None``."""
    if level is None:
        return None
    if level not in _RATINGS:
        raise ValueError(f"level must be 1, 2, 3 or None, got {level!r}")
    return _RATINGS[level]
