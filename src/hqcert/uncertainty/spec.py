"""The uncertainty specification: which parameters are uncertain, how, and how to sample them.

A parameter is addressed by a path (see :mod:`hqcert.uncertainty.parameters`) and carries one
distribution of its *value*: the physical value for scalar parameters (``mass.inertia.iyy_kg_m2``
in kg m², ``control_laws.sensor_delay_s`` in s), a multiplicative factor (nominal 1) for a whole
table column (``surfaces.horizontal_tail.table.cl``), an additive offset (nominal 0) for a table
breakpoint (``surfaces.horizontal_tail.table.cl[alpha_deg=4]``).

Distributions
-------------
==============  =====================================  ================================
name            parameters                             notes
==============  =====================================  ================================
normal          ``mean`` (default nominal), ``std``    or ``std_pct`` of the nominal
truncnormal     as normal, plus ``low``, ``high``      normal truncated to [low, high]
uniform         ``low``, ``high``                      or ``half_width_pct`` of nominal
triangular      ``low``, ``mode`` (default nominal),
                ``high``
lognormal       ``median`` (default nominal),          ``sigma_log`` is the std of ln x
                ``sigma_log``
==============  =====================================  ================================

Correlations act through a Gaussian copula: the uniform design points are mapped to standard
normals, correlated with the Cholesky factor of the group's correlation matrix, mapped back to
uniforms and through each marginal's inverse CDF. Rank order within a parameter is preserved.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Literal

import numpy as np
from pydantic import Field, model_validator
from scipy import stats

from hqcert.model.files import read_yaml, validate
from hqcert.schema import FileSchema
from hqcert.validation import SAMPLE_COUNT_RANGE

Sampler = Literal["sobol", "lhs", "random"]


_SPREAD_FIELDS = (
    *("mean", "std", "std_pct", "low", "high", "mode"),
    *("half_width_pct", "median", "sigma_log"),
)


class ParameterSpec(FileSchema):
    """One uncertain parameter and its distribution."""

    path: str = Field(min_length=1)
    distribution: Literal["normal", "truncnormal", "uniform", "triangular", "lognormal"]
    mean: float | None = None
    std: Annotated[float, Field(gt=0.0)] | None = None
    std_pct: Annotated[float, Field(gt=0.0)] | None = None
    low: float | None = None
    high: float | None = None
    mode: float | None = None
    half_width_pct: Annotated[float, Field(gt=0.0)] | None = None
    median: float | None = None
    sigma_log: Annotated[float, Field(gt=0.0)] | None = None
    note: str = ""

    @model_validator(mode="after")
    def _complete(self) -> ParameterSpec:
        d = self.distribution
        allowed = {
            "normal": {"mean", "std", "std_pct"},
            "truncnormal": {"mean", "std", "std_pct", "low", "high"},
            "uniform": {"low", "high", "half_width_pct"},
            "triangular": {"low", "mode", "high"},
            "lognormal": {"median", "sigma_log"},
        }[d]
        given = {k for k in _SPREAD_FIELDS if getattr(self, k) is not None}
        extra = sorted(given - allowed)
        if extra:
            raise ValueError(f"{d} distribution takes {sorted(allowed)}, not {extra}")
        if d in ("normal", "truncnormal") and (self.std is None) == (self.std_pct is None):
            raise ValueError(f"{d} distribution needs exactly one of std, std_pct")
        if d == "truncnormal" and (self.low is None or self.high is None):
            raise ValueError("truncnormal distribution needs low and high")
        if d == "uniform" and not (
            (self.low is not None and self.high is not None) ^ (self.half_width_pct is not None)
        ):
            raise ValueError("uniform distribution needs low and high, or half_width_pct")
        if d == "triangular" and (self.low is None or self.high is None):
            raise ValueError("triangular distribution needs low and high (mode: default nominal)")
        if d == "lognormal" and self.sigma_log is None:
            raise ValueError("lognormal distribution needs sigma_log")
        if self.low is not None and self.high is not None and not self.low < self.high:
            raise ValueError(f"bounds reversed: low {self.low:g} must be below high {self.high:g}")
        return self

    def frozen(self, nominal: float):
        """The scipy.stats frozen distribution of the parameter value, given its nominal.

        Raises
        ------
        ValueError
            When the distribution does not fit the nominal (e.g. a mode outside the bounds,
            a lognormal of a non-positive nominal).
        """
        d = self.distribution
        if d in ("normal", "truncnormal"):
            mean = nominal if self.mean is None else self.mean
            std = self.std if self.std is not None else abs(nominal) * self.std_pct / 100.0
            if not std > 0:
                raise ValueError(f"std_pct of a zero nominal is zero: give std for {self.path}")
            if d == "normal":
                return stats.norm(mean, std)
            a, b = (self.low - mean) / std, (self.high - mean) / std
            return stats.truncnorm(a, b, loc=mean, scale=std)
        if d == "uniform":
            if self.half_width_pct is not None:
                half = abs(nominal) * self.half_width_pct / 100.0
                if not half > 0:
                    raise ValueError("half_width_pct of a zero nominal is zero: give low/high")
                return stats.uniform(nominal - half, 2 * half)
            return stats.uniform(self.low, self.high - self.low)
        if d == "triangular":
            mode = nominal if self.mode is None else self.mode
            if not self.low <= mode <= self.high:
                raise ValueError(f"mode {mode:g} outside [{self.low:g}, {self.high:g}]")
            width = self.high - self.low
            return stats.triang((mode - self.low) / width, loc=self.low, scale=width)
        median = nominal if self.median is None else self.median
        if not median > 0:
            raise ValueError(f"lognormal needs a positive median, got {median:g}")
        return stats.lognorm(self.sigma_log, scale=median)


class Correlation(FileSchema):
    """A correlation group: a common correlation ``rho`` or a full matrix (Gaussian copula)."""

    parameters: tuple[str, ...] = Field(min_length=2)
    rho: Annotated[float, Field(gt=-1.0, lt=1.0)] | None = None
    matrix: tuple[tuple[float, ...], ...] | None = None
    note: str = ""

    @model_validator(mode="after")
    def _one_form(self) -> Correlation:
        if (self.rho is None) == (self.matrix is None):
            raise ValueError("give rho or matrix")
        if len(set(self.parameters)) != len(self.parameters):
            raise ValueError("a parameter appears twice in the group")
        matrix = self.correlation_matrix()
        if not np.allclose(matrix, matrix.T) or not np.allclose(np.diag(matrix), 1.0):
            raise ValueError("correlation matrix must be symmetric with a unit diagonal")
        if np.linalg.eigvalsh(matrix).min() <= 1e-10:
            raise ValueError("correlation matrix is not positive definite")
        return self

    def correlation_matrix(self) -> np.ndarray:
        n = len(self.parameters)
        if self.matrix is not None:
            matrix = np.asarray(self.matrix, dtype=float)
            if matrix.shape != (n, n):
                raise ValueError(f"matrix must be {n}×{n} for {n} parameters")
            return matrix
        return np.full((n, n), self.rho) + (1.0 - self.rho) * np.eye(n)


class SensitivitySettings(FileSchema):
    """Variance-based (Sobol) indices; rank correlations are always computed."""

    sobol: bool = False
    sobol_base_samples: Annotated[int, Field(ge=16, le=65536)] = 256


#: Largest default batch [samples]: a batch's metric arrays stay a few tens of megabytes.
DEFAULT_BATCH_MAX = 10_000


class UncertaintySpec(FileSchema):
    """How many samples, how drawn, of which parameters; how the probabilities are judged.

    ``batch_size``: samples per batch (the numbers do not depend on it); by default a tenth of a
    study of at least 100 samples, at most :data:`DEFAULT_BATCH_MAX` (:meth:`batch_samples`), so
    progress shows in ten steps or more and a worker's memory does not grow with the study.
    ``nonlinear_samples``: how many of the samples also fly the nonlinear (quickness) studies
    (the first ones of the design; 0 for none). ``confidence``: the probability a verdict must
    reach (P(Level ≤ required) ≥ confidence). ``convergence_half_width``: the largest 95 %
    Wilson half-width of any reported probability for the study to count as converged.
    """

    seed: Annotated[int, Field(ge=0)]
    samples: Annotated[int, Field(ge=SAMPLE_COUNT_RANGE[0], le=SAMPLE_COUNT_RANGE[1])] = 1000
    sampler: Sampler = "sobol"
    batch_size: Annotated[int, Field(ge=1, le=1_000_000)] | None = None
    parameters: tuple[ParameterSpec, ...] = Field(min_length=1)
    correlations: tuple[Correlation, ...] = ()
    confidence: Annotated[float, Field(gt=0.5, lt=1.0)] = 0.95
    convergence_half_width: Annotated[float, Field(gt=0.0, lt=0.5)] = 0.025
    sensitivity: SensitivitySettings = SensitivitySettings()
    nonlinear_samples: Annotated[int, Field(ge=0, le=100_000)] = 200

    @model_validator(mode="after")
    def _names(self) -> UncertaintySpec:
        paths = [p.path for p in self.parameters]
        repeated = sorted({p for p in paths if paths.count(p) > 1})
        if repeated:
            raise ValueError(f"parameters listed twice: {repeated}")
        seen: set[str] = set()
        for i, group in enumerate(self.correlations):
            unknown = [p for p in group.parameters if p not in paths]
            if unknown:
                raise ValueError(f"correlations.{i}: unknown parameters {unknown}")
            twice = seen & set(group.parameters)
            if twice:
                raise ValueError(f"correlations.{i}: {sorted(twice)} already in another group")
            seen |= set(group.parameters)
        return self

    def batch_samples(self, n: int | None = None) -> int:
        """Samples per batch for a study of ``n`` samples (default ``samples``): ``batch_size``
        when given, otherwise ``min(ceil(n / 10), DEFAULT_BATCH_MAX)`` for ``n ≥ 100`` and one
        batch below."""
        n = self.samples if n is None else n
        if self.batch_size is not None:
            return self.batch_size
        return min(math.ceil(n / 10), DEFAULT_BATCH_MAX) if n >= 100 else max(1, n)

    @property
    def paths(self) -> tuple[str, ...]:
        return tuple(p.path for p in self.parameters)

    def correlation_matrix(self) -> np.ndarray:
        """The full (d, d) correlation matrix of the copula."""
        paths = self.paths
        matrix = np.eye(len(paths))
        for group in self.correlations:
            index = [paths.index(p) for p in group.parameters]
            matrix[np.ix_(index, index)] = group.correlation_matrix()
        return matrix


def load_uncertainty(path: str | Path) -> UncertaintySpec:
    """Read and validate an uncertainty file (YAML with the fields of :class:`UncertaintySpec`)."""
    return validate(UncertaintySpec, read_yaml(Path(path)), file=path)
