"""A derivative estimate with its confidence interval, the result type of every derivative
extraction."""

from __future__ import annotations

from dataclasses import asdict, dataclass

from scipy import stats


@dataclass(frozen=True)
class DerivativeEstimate:
    """An estimated derivative with its uncertainty.

    Attributes
    ----------
    name : str
        E.g. ``cm_q_per_rad`` (model field names).
    value, std : float or None
        Estimate and standard error (None with a reason when undefined).
    ci_low, ci_high : float or None
        Confidence interval.
    confidence : float
    dof : float or None
        Degrees of freedom of the interval.
    unit : str
    method : str
    note : str or None
        E.g. that a pitch-only estimate is the q + α̇ sum.
    reason : str or None
        Why no interval (or value) could be given.
    """

    name: str
    value: float | None
    std: float | None
    ci_low: float | None
    ci_high: float | None
    confidence: float
    dof: float | None
    unit: str
    method: str
    note: str | None = None
    reason: str | None = None

    def covers(self, value: float) -> bool:
        """True when ``value`` lies inside the confidence interval."""
        return self.ci_low is not None and self.ci_low <= value <= self.ci_high

    def to_dict(self) -> dict:
        return asdict(self)


def derivative_estimate(name, value, std, dof, confidence, method, unit="1/rad", note=None):
    half = float(stats.t.ppf(0.5 + 0.5 * confidence, max(dof, 1)) * std)
    return DerivativeEstimate(
        name=name,
        value=float(value),
        std=float(std),
        ci_low=float(value - half),
        ci_high=float(value + half),
        confidence=confidence,
        dof=float(dof),
        unit=unit,
        method=method,
        note=note,
    )
