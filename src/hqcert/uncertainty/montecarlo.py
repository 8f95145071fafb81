"""The Monte Carlo run: draw the design, evaluate it in batches, save and resume the batches.

A run is a pure function of (model, parameters, distributions, seed, sample count, metric
settings): the design is drawn in full from the seed first, batches are slices of it, and each
batch's metrics are saved in a store (:mod:`hqcert.uncertainty.store`: a manifest of what
produced them and the SHA-256 of every batch). A run that finds a matching manifest reuses the
batches whose hashes match and recomputes the others; a manifest of another study is an error
rather than a silent mix of two studies.
"""

from __future__ import annotations

import hashlib
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from hqcert.dynamics.trim import TrimResult
from hqcert.errors import InputError
from hqcert.extras import require
from hqcert.metrics.batch import batch_analytic_metrics
from hqcert.metrics.manoeuvres import sampled_quickness
from hqcert.model.load import Aircraft
from hqcert.uncertainty.executors import run_batches
from hqcert.uncertainty.nonlinear import sampled_closed_loop
from hqcert.uncertainty.parameters import Parameter
from hqcert.uncertainty.parametric import ParametricModel
from hqcert.uncertainty.sampling import correlate, seed_streams, to_values, unit_design
from hqcert.uncertainty.spec import UncertaintySpec
from hqcert.uncertainty.store import resume


@dataclass(frozen=True)
class Design:
    """The drawn samples: one row per sample, one column per parameter id."""

    ids: tuple[str, ...]
    values: np.ndarray
    distributions: tuple
    seed: int
    sampler: str

    def frame(self) -> pd.DataFrame:
        frame = pd.DataFrame(self.values, columns=list(self.ids))
        frame.index.name = "sample"
        return frame


def draw(spec: UncertaintySpec, parameters: list[Parameter], origins: list[str]) -> Design:
    """Draw the full design of ``spec`` for the resolved parameters.

    Raises
    ------
    InputError
        A distribution that does not fit its parameter's nominal (the message names it), or a
        correlation group holding a ``[*]`` breakpoint parameter.
    """
    by_path = {p.path: p for p in spec.parameters}
    distributions = []
    for parameter, origin in zip(parameters, origins, strict=True):
        try:
            distributions.append(by_path[origin].frozen(parameter.nominal))
        except ValueError as exc:
            raise InputError(f"uncertainty parameter {parameter.id}: {exc}") from None
    grouped = {p for group in spec.correlations for p in group.parameters}
    expanded = {o for o, p in zip(origins, parameters, strict=True) if o != p.id}
    if grouped & expanded:
        raise InputError(f"correlations cannot hold [*] parameters: {sorted(grouped & expanded)}")
    base = spec.correlation_matrix()
    index = [spec.paths.index(o) for o in origins]
    correlation = base[np.ix_(index, index)]
    np.fill_diagonal(correlation, 1.0)
    points = unit_design(
        spec.sampler, spec.samples, len(parameters), seed_streams(spec.seed)["design"]
    )
    values = to_values(correlate(points, correlation), distributions)
    return Design(
        tuple(p.id for p in parameters), values, tuple(distributions), spec.seed, spec.sampler
    )


@dataclass(frozen=True)
class LinearStudy:
    """What the batched linear metrics of a study need (sent once to every worker).

    ``band_rad_s`` is the search band [rad/s] of every attitude axis but those of
    ``axis_bands`` (``(axis, band)`` pairs), each searched in its own band: an axis's sampled
    numbers are those the nominal check of the same band computes.
    """

    parametric: ParametricModel
    response_types: tuple[tuple[str, str], ...]
    band_rad_s: tuple[float, float]
    n_grid: int
    pade_order: int
    tracked_modes: tuple[complex, ...]
    axis_bands: tuple[tuple[str, tuple[float, float]], ...] = ()

    def digest(self) -> str:
        text = repr(
            (self.response_types, self.band_rad_s, self.n_grid, self.pade_order, self.tracked_modes)
        )
        if self.axis_bands:
            text += repr(self.axis_bands)
        return hashlib.sha256((self.parametric.digest() + text).encode()).hexdigest()


def evaluate_linear(study: LinearStudy, batch: tuple[int, np.ndarray]) -> pd.DataFrame:
    """Linear metrics of one batch ``(first sample, values)``, one row per sample."""
    start, values = batch
    frame = batch_analytic_metrics(
        study.parametric.batch(values),
        dict(study.response_types),
        band_rad_s=study.band_rad_s,
        n_grid=study.n_grid,
        pade_order=study.pade_order,
        tracked_modes=study.tracked_modes,
        axis_bands=dict(study.axis_bands),
    ).to_frame()
    frame.index = pd.RangeIndex(start, start + len(frame), name="sample")
    return frame


@dataclass(frozen=True)
class QuicknessStudy:
    """What a batch of sampled quickness studies needs (sent once to every worker)."""

    aircraft: Aircraft
    trim: TrimResult
    axis: str
    changes_deg: tuple[float, ...]
    ids: tuple[str, ...]

    def digest(self) -> str:
        text = repr(
            (
                sorted(self.aircraft.file_sha256.items()),
                self.trim.point.x.tobytes(),
                self.axis,
                self.changes_deg,
                self.ids,
            )
        )
        return hashlib.sha256(text.encode()).hexdigest()


def evaluate_quickness(study: QuicknessStudy, batch: tuple[int, np.ndarray]) -> pd.DataFrame:
    """Quickness points of one batch ``(first sample, values)``: Δ_min and Q per change."""
    start, values = batch
    k = len(study.changes_deg)
    system = sampled_closed_loop(study.aircraft, study.trim, study.ids, values, repeat=k)
    change, quick = sampled_quickness(
        study.aircraft, study.trim, study.axis, study.changes_deg, system
    )
    columns = {}
    for i, target in enumerate(study.changes_deg):
        columns[f"{study.axis}.{target:g}deg.attitude_change_min_deg"] = change[:, i]
        columns[f"{study.axis}.{target:g}deg.quickness_per_s"] = quick[:, i]
    return pd.DataFrame(columns, index=pd.RangeIndex(start, start + len(values), name="sample"))


def run(
    evaluate: Callable,
    study,
    design: Design,
    *,
    batch_size: int,
    executor: str = "serial",
    scheduler: str | None = None,
    workers: int | None = None,
    store: Path | None = None,
    progress: Callable[[int, int], object] | None = None,
) -> pd.DataFrame:
    """Evaluate every sample of ``design`` in batches; one row per sample, in sample order.

    Parameters
    ----------
    evaluate : callable
        Module-level ``evaluate(study, (first_sample, values)) -> DataFrame``.
    study : object
        Shared data of the evaluation, with a ``digest()`` for the manifest.
    design : Design
    batch_size : int
    executor, scheduler, workers : see :func:`hqcert.uncertainty.executors.run_batches`.
    store : path, optional
        Folder for the saved batches (resume); nothing is saved when omitted.
    progress : callable, optional
        ``progress(total_batches, batches_already_done)`` returns a progress bar (``update(1)``
        per batch, ``close()``) or None; no bar when omitted.
    """
    n = design.values.shape[0]
    starts = list(range(0, n, batch_size))
    saved = None
    done: dict[int, pd.DataFrame] = {}
    if store is not None:
        require("pyarrow", "a resumable Monte Carlo store (--resume)")
        saved = resume(store, _study_identity(study, design, batch_size, evaluate), n, batch_size)
        done = dict(saved.batches)
        for name in saved.recomputed:
            print(
                f"hqcert: {store / name}: does not match its SHA-256 in the manifest; recomputed",
                file=sys.stderr,
            )
    todo = [(s, (s, design.values[s : s + batch_size])) for s in starts if s not in done]
    bar = None if progress is None else progress(len(starts), len(starts) - len(todo))
    try:
        for start, frame in run_batches(
            evaluate, study, todo, executor=executor, scheduler=scheduler, workers=workers
        ):
            done[start] = frame
            if saved is not None:
                saved.save(start, frame)
            if bar is not None:
                bar.update(1)
    finally:
        if bar is not None:
            bar.close()
    result = pd.concat([done[s] for s in starts])
    if saved is not None:
        result.attrs["store"] = saved.summary()
    return result


def _study_identity(study, design: Design, batch_size: int, evaluate: Callable) -> dict:
    values = hashlib.sha256(np.ascontiguousarray(design.values).tobytes()).hexdigest()
    return {
        "evaluate": f"{evaluate.__module__}.{evaluate.__qualname__}",
        "study_sha256": study.digest(),
        "design_sha256": values,
        "seed": design.seed,
        "sampler": design.sampler,
        "samples": int(design.values.shape[0]),
        "batch_size": batch_size,
    }
