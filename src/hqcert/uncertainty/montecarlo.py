"""The Monte Carlo run: draw the design, evaluate it in batches, save and resume the batches.

A run is a pure function of (model, parameters, distributions, seed, sample count, metric
settings). A batch is a sample range ``[start, stop)``: its rows of the design are drawn where
the batch runs (:meth:`Design.rows`, bit for bit those rows of the whole design), a bounded
number of batches is in flight at a time, and each finished batch goes to the caller's
``consume`` function and, with a store, is saved at once (:mod:`hqcert.uncertainty.store`: a
manifest of what produced the batches and the SHA-256 of every batch). A run that finds a
matching manifest reuses the batches whose hashes match and recomputes the others; a manifest
of another study is an error rather than a silent mix of two studies.
"""

from __future__ import annotations

import hashlib
import sys
from collections.abc import Callable
from dataclasses import dataclass, field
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
from hqcert.uncertainty.sampling import (
    STREAMING_SAMPLERS,
    correlate,
    seed_streams,
    to_values,
    unit_design,
)
from hqcert.uncertainty.spec import UncertaintySpec
from hqcert.uncertainty.store import Resume, resume

#: Rows drawn at a time when a whole design is hashed.
_HASH_ROWS = 65_536


@dataclass(frozen=True)
class Design:
    """The samples of a study: one row per sample, one column per parameter id.

    A design either holds its values (``held``, shape (n, d)) or is drawn on demand from its
    recipe (``samples``, ``correlation``, the seed and sampler): :meth:`rows` draws one sample
    range only, so a batch is drawn where it runs and memory does not grow with the sample
    count.
    """

    ids: tuple[str, ...]
    held: np.ndarray | None
    distributions: tuple
    seed: int
    sampler: str
    samples: int = 0
    correlation: np.ndarray | None = field(default=None, repr=False)

    @property
    def n_samples(self) -> int:
        return self.samples if self.held is None else int(self.held.shape[0])

    def rows(self, start: int, stop: int) -> np.ndarray:
        """Samples ``[start, stop)`` (clipped to the design), shape (stop - start, d)."""
        stop = min(stop, self.n_samples)
        if self.held is not None:
            return self.held[start:stop]
        points = unit_design(
            self.sampler,
            self.samples,
            len(self.ids),
            seed_streams(self.seed)["design"],
            rows=(start, stop),
        )
        return to_values(correlate(points, self.correlation), self.distributions)

    @property
    def values(self) -> np.ndarray:
        """The whole design, shape (n, d) (drawn in full when not held: memory grows with n)."""
        return self.rows(0, self.n_samples)

    def frame(self) -> pd.DataFrame:
        frame = pd.DataFrame(self.values, columns=list(self.ids))
        frame.index.name = "sample"
        return frame

    def sha256(self) -> str:
        """SHA-256 of the whole design's float64 bytes (drawn a block of rows at a time)."""
        digest = hashlib.sha256()
        for start in range(0, self.n_samples, _HASH_ROWS):
            digest.update(np.ascontiguousarray(self.rows(start, start + _HASH_ROWS)).tobytes())
        return digest.hexdigest()


def draw(spec: UncertaintySpec, parameters: list[Parameter], origins: list[str]) -> Design:
    """The design of ``spec`` for the resolved parameters: drawn batch by batch where the
    batches run (Sobol, random), or in full here (a Latin hypercube).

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
    design = Design(
        tuple(p.id for p in parameters),
        None,
        tuple(distributions),
        spec.seed,
        spec.sampler,
        samples=spec.samples,
        correlation=correlation,
    )
    if spec.sampler in STREAMING_SAMPLERS:
        return design
    return Design(design.ids, design.values, design.distributions, spec.seed, spec.sampler)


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
    """What a batch of sampled quickness studies needs (sent once to every worker): the
    attitude changes of each axis ``studies`` (``(axis, changes_deg)`` pairs, one per axis),
    all flown from one trim, every sample's records of every axis in one batch."""

    aircraft: Aircraft
    trim: TrimResult
    studies: tuple[tuple[str, tuple[float, ...]], ...]
    ids: tuple[str, ...]

    def digest(self) -> str:
        text = repr(
            (
                sorted(self.aircraft.file_sha256.items()),
                self.trim.point.x.tobytes(),
                self.studies,
                self.ids,
            )
        )
        return hashlib.sha256(text.encode()).hexdigest()


def evaluate_quickness(study: QuicknessStudy, batch: tuple[int, np.ndarray]) -> pd.DataFrame:
    """Quickness points of one batch ``(first sample, values)``: Δ_min and Q per axis and
    change (columns ``<axis>.<change>deg.attitude_change_min_deg`` and ``….quickness_per_s``)."""
    start, values = batch
    k = sum(len(changes) for _, changes in study.studies)
    system = sampled_closed_loop(study.aircraft, study.trim, study.ids, values, repeat=k)
    flown = sampled_quickness(study.aircraft, study.trim, study.studies, system)
    columns = {}
    for (axis, changes), (change, quick) in zip(study.studies, flown, strict=True):
        for i, target in enumerate(changes):
            columns[f"{axis}.{target:g}deg.attitude_change_min_deg"] = change[:, i]
            columns[f"{axis}.{target:g}deg.quickness_per_s"] = quick[:, i]
    return pd.DataFrame(columns, index=pd.RangeIndex(start, start + len(values), name="sample"))


def _evaluate_rows(shared: tuple, batch: tuple[int, int]) -> pd.DataFrame:
    """``evaluate(study, (start, rows))`` of the batch ``(start, stop)``, its rows drawn here."""
    evaluate, study, design = shared
    start, stop = batch
    return evaluate(study, (start, design.rows(start, stop)))


@dataclass
class Batches:
    """The finished batches of a study, in sample order: held in memory (``frames``) or read
    back from the store one at a time; ``partials`` holds what ``consume`` returned per batch.
    """

    starts: list[int]
    partials: list
    frames: dict[int, pd.DataFrame] | None
    saved: Resume | None

    def batch(self, start: int) -> pd.DataFrame:
        return self.frames[start] if self.frames is not None else self.saved.load(start)

    def frame(self) -> pd.DataFrame:
        """Every sample's metrics, one row per sample (memory grows with the sample count)."""
        result = pd.concat([self.batch(s) for s in self.starts])
        if self.saved is not None:
            result.attrs["store"] = self.saved.summary()
        return result

    def column_names(self) -> list[str]:
        """The numeric (not boolean) metric columns."""
        first = self.batch(self.starts[0])
        return list(first.select_dtypes(include="number", exclude="bool").columns)

    def column(self, name: str) -> np.ndarray:
        """One column over every sample, in sample order (8 bytes per sample)."""
        if self.frames is not None:
            return np.concatenate([self.frames[s][name].to_numpy() for s in self.starts])
        return np.concatenate([self.saved.column(s, name) for s in self.starts])


def run(evaluate: Callable, study, design: Design, **options) -> pd.DataFrame:
    """Every sample's metrics of ``design`` in one frame, one row per sample, in sample order
    (:func:`stream` holding its batches; see there for the options)."""
    return stream(evaluate, study, design, **options).frame()


def stream(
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
    consume: Callable[[pd.DataFrame], object] | None = None,
    hold: bool = True,
) -> Batches:
    """Evaluate every sample of ``design`` in batches.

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
    consume : callable, optional
        ``consume(batch_frame)``, called once per batch as it finishes (saved batches first);
        its returns are :attr:`Batches.partials`, in sample order whatever the completion
        order.
    hold : bool
        Keep every batch's frame in memory (default); with ``False`` (a store is then required)
        the frames are dropped once consumed and saved, and read back from the store.
    """
    if not hold and store is None:
        raise ValueError("a study that does not hold its batches needs a store")
    n = design.n_samples
    starts = list(range(0, n, batch_size))
    saved = None
    trusted: set[int] = set()
    if store is not None:
        require("pyarrow", "a resumable Monte Carlo store (--resume)")
        saved = resume(store, _study_identity(study, design, batch_size, evaluate), n, batch_size)
        trusted = set(saved.batches)
        for name in saved.recomputed:
            print(
                f"hqcert: {store / name}: does not match its SHA-256 in the manifest; recomputed",
                file=sys.stderr,
            )
    frames: dict[int, pd.DataFrame] | None = {} if hold else None
    partials: dict[int, object] = {}

    def finished(start: int, frame: pd.DataFrame) -> None:
        if frames is not None:
            frames[start] = frame
        if consume is not None:
            partials[start] = consume(frame)

    for start in sorted(trusted):
        finished(start, saved.load(start))
    todo = ((s, (s, min(s + batch_size, n))) for s in starts if s not in trusted)
    bar = None if progress is None else progress(len(starts), len(trusted))
    try:
        for start, frame in run_batches(
            _evaluate_rows,
            (evaluate, study, design),
            todo,
            executor=executor,
            scheduler=scheduler,
            workers=workers,
        ):
            if saved is not None:
                saved.save(start, frame)
            finished(start, frame)
            if bar is not None:
                bar.update(1)
    finally:
        if bar is not None:
            bar.close()
    return Batches(starts, [partials.get(s) for s in starts], frames, saved)


def _study_identity(study, design: Design, batch_size: int, evaluate: Callable) -> dict:
    return {
        "evaluate": f"{evaluate.__module__}.{evaluate.__qualname__}",
        "study_sha256": study.digest(),
        "design_sha256": design.sha256(),
        "seed": design.seed,
        "sampler": design.sampler,
        "samples": design.n_samples,
        "batch_size": batch_size,
    }
