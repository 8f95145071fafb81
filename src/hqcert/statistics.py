"""Statistics of a Monte Carlo study: Level probabilities with confidence intervals,
convergence, rank correlations and variance-based sensitivity."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import stats

from hqcert.levels import LEVEL_UNDEFINED, LEVEL_WORSE

#: Sample fractions at which the running estimates are reported (convergence history).
HISTORY_FRACTIONS = (0.125, 0.25, 0.5, 0.75, 1.0)


def wilson_interval(successes, n, confidence: float = 0.95) -> tuple[np.ndarray, np.ndarray]:
    """Wilson score interval of a binomial proportion.

    Parameters
    ----------
    successes, n : array_like
        Number of successes and of trials (``n > 0``).
    confidence : float
        Two-sided confidence level, e.g. 0.95.

    Returns
    -------
    low, high : numpy.ndarray
        Interval bounds, within [0, 1].
    """
    k, n = np.asarray(successes, dtype=float), np.asarray(n, dtype=float)
    z = stats.norm.ppf(0.5 + confidence / 2.0)
    p = k / n
    centre = (p + z**2 / (2 * n)) / (1 + z**2 / n)
    half = z * np.sqrt(p * (1 - p) / n + z**2 / (4 * n**2)) / (1 + z**2 / n)
    # the interval holds p exactly (rounding could put a bound a few ulp on the wrong side)
    return np.clip(np.minimum(centre - half, p), 0.0, 1.0), np.clip(
        np.maximum(centre + half, p), 0.0, 1.0
    )


@dataclass(frozen=True)
class Probability:
    """An estimated probability with its 95 % Wilson interval."""

    p: float
    low: float
    high: float
    count: int
    n: int

    def to_dict(self) -> dict:
        return {"p": self.p, "ci95": [self.low, self.high], "count": self.count, "n": self.n}


def probability(mask: np.ndarray) -> Probability:
    """Fraction of True in ``mask`` with its 95 % Wilson interval."""
    n, k = int(mask.size), int(np.count_nonzero(mask))
    low, high = wilson_interval(k, n)
    return Probability(k / n, float(low), float(high), k, n)


@dataclass(frozen=True)
class LevelProbabilities:
    """P(Level 1, 2, 3, worse than 3, undefined, unstable) of one criterion over the samples.

    ``level`` partitions the samples: ``"undefined"`` counts the stable samples with no Level
    (undefined metric, outside the criterion's range), ``"unstable"`` the samples whose closed
    loop is unstable (no Level either). ``at_least`` holds P(Level ≤ k) for k = 1, 2, 3 (at
    least as good as Level k; a sample with no Level meets none, and stays in the denominator);
    ``history`` the running P(Level 1) at :data:`HISTORY_FRACTIONS` of the samples;
    ``converged`` whether every interval half-width is within the study's tolerance.
    """

    level: dict[str, Probability]
    at_least: dict[str, Probability]
    history: tuple[tuple[int, float], ...]
    converged: bool
    half_width_tolerance: float

    def to_dict(self) -> dict:
        return {
            "level": {k: v.to_dict() for k, v in self.level.items()},
            "at_least": {k: v.to_dict() for k, v in self.at_least.items()},
            "history_p_level_1": [list(h) for h in self.history],
            "converged": self.converged,
            "half_width_tolerance": self.half_width_tolerance,
        }


def level_probabilities(
    levels: np.ndarray, half_width_tolerance: float, unstable: np.ndarray | None = None
) -> LevelProbabilities:
    """Level probabilities of per-sample Level codes (see :func:`hqcert.criteria.library.levels`).

    Parameters
    ----------
    levels : numpy.ndarray of int, shape (n,)
        Per-sample Level codes; an unstable sample has :data:`LEVEL_UNDEFINED` (no Level).
    half_width_tolerance : float
        Convergence rule: every reported probability's 95 % Wilson half-width is at most this.
    unstable : numpy.ndarray of bool, shape (n,), optional
        Samples whose closed loop is unstable (default: none).

    Raises
    ------
    ValueError
        An unstable sample with a Level.
    """
    levels = np.asarray(levels)
    unstable = np.zeros(levels.shape, bool) if unstable is None else np.asarray(unstable, bool)
    if np.any(unstable & (levels != LEVEL_UNDEFINED)):
        raise ValueError("an unstable sample has a Level; it must have none")
    names = {"1": 1, "2": 2, "3": 3, "worse": LEVEL_WORSE}
    level = {name: probability(levels == code) for name, code in names.items()}
    level["undefined"] = probability((levels == LEVEL_UNDEFINED) & ~unstable)
    level["unstable"] = probability(unstable)
    defined = levels != LEVEL_UNDEFINED
    at_least = {str(k): probability(defined & (levels <= k)) for k in (1, 2, 3)}
    n = levels.size
    history = tuple(
        (m, float(np.mean(levels[:m] == 1)))
        for m in sorted({max(1, int(f * n)) for f in HISTORY_FRACTIONS})
    )
    widest = max((p.high - p.low) / 2 for p in (*level.values(), *at_least.values()))
    return LevelProbabilities(
        level, at_least, history, widest <= half_width_tolerance, half_width_tolerance
    )


def rank_correlations(values: np.ndarray, metric: np.ndarray) -> np.ndarray:
    """Spearman rank correlation of each parameter column with a metric (NaN rows dropped).

    Returns
    -------
    numpy.ndarray, shape (d,)
        NaN where the metric is constant or fewer than three samples are defined.
    """
    keep = np.isfinite(metric)
    if keep.sum() < 3 or np.ptp(metric[keep]) == 0:
        return np.full(values.shape[1], np.nan)
    ranked_metric = stats.rankdata(metric[keep])
    ranked = stats.rankdata(values[keep], axis=0)
    ranked_metric = ranked_metric - ranked_metric.mean()
    ranked = ranked - ranked.mean(axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        return (ranked * ranked_metric[:, None]).sum(axis=0) / np.sqrt(
            (ranked**2).sum(axis=0) * (ranked_metric**2).sum()
        )


def summary(metric: np.ndarray) -> dict:
    """Mean, standard deviation and percentiles of the defined samples of a metric."""
    finite = np.isfinite(metric)
    keep = metric if finite.all() else metric[finite]  # no copy of a long column without need
    if keep.size == 0:
        return {"n_defined": 0}
    p = np.percentile(keep, [2.5, 5, 50, 95, 97.5])
    return {
        "n_defined": int(keep.size),
        "mean": float(keep.mean()),
        "std": float(keep.std(ddof=1)) if keep.size > 1 else 0.0,
        "min": float(keep.min()),
        "p2_5": float(p[0]),
        "p5": float(p[1]),
        "median": float(p[2]),
        "p95": float(p[3]),
        "p97_5": float(p[4]),
        "max": float(keep.max()),
    }
