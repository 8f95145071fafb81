"""The confidence rule: when a cell's probability of meeting its minimum counts as compliant."""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from hqcert.schema import FileSchema
from hqcert.statistics import wilson_interval


class ConfidenceRule(FileSchema):
    """When a cell counts as compliant: ``P(rating at least as good as required) ≥ confidence``.

    Parameters
    ----------
    confidence : float
        Required probability, in (0, 1]; default 0.95.
    lower_bound : {"none", "wilson"}
        ``"none"``: compare the estimated probability itself. ``"wilson"``: compare its Wilson
        score lower bound (one-sided, at ``lower_bound_level``), which accounts for the number
        of Monte Carlo samples. With several combined per-criterion probabilities each is
        replaced by its bound at the Bonferroni-adjusted level ``1 − (1 − level)/m`` before
        combining (``m`` the number of combined probabilities).
    lower_bound_level : float
        One-sided confidence level of the Wilson bound, in [0.5, 1); default 0.95.
    marginal_combination : {"bonferroni", "independence"}
        How per-criterion probabilities combine into the cell's when no per-sample Levels tie
        them together: the Bonferroni lower bound ``max(0, 1 − Σ (1 − p_i))`` (any dependence;
        conservative) or the product ``Π p_i`` (independent criteria).
    require_probability : bool
        When true, a cell without any Monte Carlo result is not assessed instead of judged on
        its nominal predicted rating.
    """

    confidence: float = Field(default=0.95, gt=0.0, le=1.0)
    lower_bound: Literal["none", "wilson"] = "none"
    lower_bound_level: float = Field(default=0.95, ge=0.5, lt=1.0)
    marginal_combination: Literal["bonferroni", "independence"] = "bonferroni"
    require_probability: bool = False

    def text(self, required: str = "required") -> str:
        """The rule in words, e.g. for the report."""
        estimate = (
            f"the Wilson score lower bound (one-sided {100 * self.lower_bound_level:g} %) of "
            if self.lower_bound == "wilson"
            else ""
        )
        combination = (
            "the Bonferroni lower bound 1 − Σ(1 − p_i)"
            if self.marginal_combination == "bonferroni"
            else "the product Π p_i (independent criteria)"
        )
        fallback = (
            "cells without Monte Carlo results are not assessed"
            if self.require_probability
            else "without Monte Carlo results the nominal predicted rating is compared with the "
            "minimum"
        )
        return (
            f"compliant when {estimate}P(rating at least as good as {required}) ≥ "
            f"{self.confidence:g}; P is the fraction of Monte Carlo samples whose worst rating "
            f"over the criteria meets the minimum (per-sample Levels), else {combination} over "
            f"the criteria's probabilities; a sample without a Level does not meet; {fallback}"
        )

    def to_dict(self) -> dict:
        return self.model_dump() | {"text": self.text()}


def wilson_lower_bound(p_hat: float, n: int, level: float = 0.95) -> float:
    """One-sided Wilson score lower bound of a binomial proportion.

    Parameters
    ----------
    p_hat : float
        Observed fraction of successes, in [0, 1].
    n : int
        Number of trials (Monte Carlo samples), ≥ 1.
    level : float
        One-sided confidence level, in [0.5, 1); ``z = Φ⁻¹(level)``.

    Returns
    -------
    float
        ``(p + z²/2n − z √(p(1−p)/n + z²/4n²)) / (1 + z²/n)``; ``n/(n + z²)`` at ``p = 1``.
    """
    if n < 1:
        raise ValueError(f"n must be at least 1, got {n}")
    if not 0.0 <= p_hat <= 1.0:
        raise ValueError(f"p_hat must lie in [0, 1], got {p_hat}")
    # the one-sided bound at `level` is the lower end of the two-sided interval at 2 level − 1
    return float(wilson_interval(p_hat * n, n, confidence=2.0 * level - 1.0)[0])
