"""Sample designs: Sobol, Latin hypercube or plain random points, seeded, with a Gaussian copula.

A design is a pure function of (sampler, sample count, dimensions, seed): the rows of any
sample range are drawn alone (:func:`unit_design` with ``rows``) and equal those rows of the
whole design, bit for bit, so a batch can be drawn where it runs and results do not depend on
the batch size or the number of workers. Sobol points are reached by ``fast_forward``, random
points by advancing the PCG64 stream; a Latin hypercube's strata are a permutation of all
samples, so its rows are cut from the whole design (memory grows with the sample count).
"""

from __future__ import annotations

import warnings

import numpy as np
from scipy import stats
from scipy.stats import qmc

#: Streams spawned from the root seed, by use (the order is part of the reproducibility contract).
STREAMS = ("design", "sensitivity")

#: Samplers whose rows are drawn alone, in memory independent of the sample count.
STREAMING_SAMPLERS = ("sobol", "random")


def seed_streams(seed: int) -> dict[str, np.random.SeedSequence]:
    """Independent child seed sequences of ``seed``, one per entry of :data:`STREAMS`."""
    return dict(zip(STREAMS, np.random.SeedSequence(seed).spawn(len(STREAMS)), strict=True))


def unit_design(
    sampler: str,
    n: int,
    d: int,
    seed: np.random.SeedSequence,
    rows: tuple[int, int] | None = None,
) -> np.ndarray:
    """Points of an ``n``-point design in the open unit hypercube ``(0, 1)^d``.

    Parameters
    ----------
    sampler : {"sobol", "lhs", "random"}
        Scrambled Sobol (the first ``n`` points of the sequence), Latin hypercube, or
        independent uniforms.
    n, d : int
        Number of points and of dimensions.
    seed : numpy.random.SeedSequence
        The design's seed stream, fresh (spawning from it changes it).
    rows : (int, int), optional
        The sample range ``[start, stop)`` to draw (default: all ``n``): those rows of the
        whole design, bit for bit.
    """
    start, stop = (0, n) if rows is None else rows
    if not 0 <= start <= stop <= n:
        raise ValueError(f"rows {rows} outside a design of {n} samples")
    rng = np.random.default_rng(seed)
    count = stop - start
    if sampler == "sobol":
        engine = qmc.Sobol(d, scramble=True, seed=rng)
        if start:
            engine.fast_forward(start)
        with warnings.catch_warnings():  # a prefix of a 2^m sequence is still a valid design
            warnings.simplefilter("ignore", UserWarning)
            points = engine.random(count)
    elif sampler == "lhs":
        points = qmc.LatinHypercube(d, seed=rng).random(n)[start:stop]
    elif sampler == "random":
        rng.bit_generator.advance(start * d)  # one 64-bit draw per double
        points = rng.random((count, d))
    else:
        raise ValueError(f"unknown sampler {sampler!r}")
    tiny = np.finfo(float).eps
    return np.clip(points, tiny, 1.0 - tiny)


def correlate(points: np.ndarray, correlation: np.ndarray) -> np.ndarray:
    """Impose a correlation matrix on unit-hypercube points through a Gaussian copula.

    Each row is transformed alone, in a fixed order of operations (no matrix product whose
    rounding could depend on the number of rows), so a range of rows correlates as it does in
    the whole design. The identity matrix returns the points unchanged (so an uncorrelated
    design keeps its stratification exactly).
    """
    if np.allclose(correlation, np.eye(correlation.shape[0])):
        return points
    normal = stats.norm.ppf(points)
    lower = np.linalg.cholesky(correlation)
    mixed = np.zeros_like(normal)
    for k in range(normal.shape[1]):
        mixed += normal[:, k : k + 1] * lower[:, k]
    return stats.norm.cdf(mixed)


def to_values(points: np.ndarray, distributions) -> np.ndarray:
    """Map unit points (n, d) through each column's frozen distribution's inverse CDF."""
    return np.column_stack([dist.ppf(points[:, j]) for j, dist in enumerate(distributions)])
