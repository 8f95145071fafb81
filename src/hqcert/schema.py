"""The one base of every file schema: frozen, no unknown keys, no NaN or infinity."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict


class FileSchema(BaseModel):
    """Base of the pydantic models of input files (aircraft, plans, criteria, run sets, ...).

    ``frozen``: a validated file cannot be changed afterwards; ``extra="forbid"``: a misspelt
    key is an error, not a silently ignored line; ``allow_inf_nan=False``: ``.nan`` and
    ``.inf`` are refused in every float field.
    """

    model_config = ConfigDict(frozen=True, extra="forbid", allow_inf_nan=False)
