"""The uncertainty stage of an assessment: the Monte Carlo of every check that can be sampled.

The design is drawn once for the plan (the same sample is the same aircraft at every flight
condition, so probabilities across conditions can be joined sample by sample). Per condition,
the linear checks (analytic bandwidth and phase delay, mode damping, the linear model's heave
fit) are evaluated on the batched linear models; the nonlinear checks (quickness, control
power) through the batched integrator when every parameter varies in the nonlinear model
(inertias and motor time constants), otherwise they say why they carry no probability.

Each batch of linear metrics is judged as it finishes: every check's per-sample Level code is
kept (one byte per sample), the judged values and the design rows only for the first
:data:`PER_SAMPLE_LIMIT` samples (figures, rank-correlation drivers). A study of at most
:data:`PER_SAMPLE_LIMIT` samples holds its metric frames (and writes them as CSV); a larger one
writes its batches to the store (the ``--resume`` folder, or a temporary one) and reads its
metric summaries back a column at a time, so memory does not grow with the batches.

A check's probability verdict: ``P(Level ≤ required) ≥ confidence`` (the point estimate; its
95 % Wilson interval is reported beside it). A gated check passes when its nominal Level and its
probability both meet the requirement.
"""

from __future__ import annotations

import contextlib
import dataclasses
import functools
import math
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
import pydantic

from hqcert.assess.beside import Pending
from hqcert.assess.kinds import kind_of
from hqcert.assess.log import RunLog
from hqcert.atomic import safe_name
from hqcert.axes import ATTITUDE_AXES, DEFAULT_BAND_RAD_S, response_type
from hqcert.criteria.library import CriteriaLibrary, levels
from hqcert.criteria.similarity import AS_FULL_SIZE, load_similarity
from hqcert.errors import InputError
from hqcert.fidelity.frequency import muad_check
from hqcert.levels import LEVEL_UNDEFINED
from hqcert.metrics.batch import batch_responses
from hqcert.metrics.threads import one_blas_thread
from hqcert.model.files import validation_error_to_input_error
from hqcert.model.linear_batch import LinearModelBatch
from hqcert.statistics import level_probabilities, rank_correlations, summary
from hqcert.uncertainty import montecarlo
from hqcert.uncertainty.nonlinear import nonlinear_path
from hqcert.uncertainty.parametric import from_aircraft, resolve
from hqcert.uncertainty.sampling import seed_streams
from hqcert.uncertainty.spec import UncertaintySpec
from hqcert.uncertainty.store import open_store

#: Joint samples at which the additive parametric model is checked against exact models.
INTERACTION_SAMPLES = 4

#: Studies up to this many samples hold every sample's metrics (and write them as CSV); in
#: larger ones the judged values and design rows of the first this-many samples are kept.
PER_SAMPLE_LIMIT = 10_000


@dataclass(frozen=True)
class RunOptions:
    """How an assessment runs (none of it changes the numbers): where the Monte Carlo batches
    run (``executor``, ``scheduler``, ``workers``, ``store``); whether each condition's flown
    manoeuvres are flown in a forked process beside the failure cases and the Monte Carlo
    (``fly_beside``; default: when two CPUs or more are available and the platform forks,
    :func:`hqcert.assess.beside.can_fork_beside`); ``log`` prints the stages and progress
    bars."""

    executor: str = "serial"
    scheduler: str | None = None
    workers: int | None = None
    store: Path | None = None
    fly_beside: bool | None = None
    log: RunLog = dataclasses.field(default_factory=RunLog)

    def where(self) -> dict:
        """The ``executor``, ``scheduler`` and ``workers`` keywords of
        :func:`hqcert.uncertainty.montecarlo.run` and ``stream``."""
        return {"executor": self.executor, "scheduler": self.scheduler, "workers": self.workers}


@dataclass(frozen=True)
class CheckProbability:
    """The sampled Levels of one check and what they say."""

    check_id: str
    source: str
    levels: np.ndarray | None
    values: dict[str, np.ndarray] | None
    probabilities: dict | None
    meets_confidence: bool | None
    drivers: tuple[tuple[str, float], ...]
    reason: str | None

    def to_dict(self) -> dict:
        return {
            "source": self.source,
            "probabilities": self.probabilities,
            "meets_confidence": self.meets_confidence,
            "drivers_spearman": [list(d) for d in self.drivers],
            "drivers_samples": None if self.values is None else _kept(self.values),
            "reason": self.reason,
        }


@dataclass(frozen=True)
class UncertaintyResults:
    """The Monte Carlo of a plan."""

    spec: UncertaintySpec
    design: montecarlo.Design
    metrics: dict[str, pd.DataFrame]
    model_error: dict[str, dict]
    checks: dict[str, CheckProbability]
    options: RunOptions
    sobol: dict = dataclasses.field(default_factory=dict)
    envelopes: dict = dataclasses.field(default_factory=dict)
    summaries: dict[str, dict] = dataclasses.field(default_factory=dict)
    stores: dict[str, dict] = dataclasses.field(default_factory=dict)
    per_sample_limit: int | None = None

    @property
    def kept_samples(self) -> int:
        """The first samples whose judged values are kept (all below ``per_sample_limit``)."""
        n = self.design.n_samples
        return n if self.per_sample_limit is None else min(n, self.per_sample_limit)

    @property
    def per_sample_files(self) -> bool:
        """Whether the per-sample CSV files are written (every sample kept)."""
        return self.kept_samples == self.design.n_samples

    def to_dict(self) -> dict:
        return {
            "seed": self.spec.seed,
            "samples": self.spec.samples,
            "sampler": self.spec.sampler,
            "batch_size": self.spec.batch_samples(),
            "confidence": self.spec.confidence,
            "rule": (
                f"P(Level <= required) >= {self.spec.confidence:g} (point estimate, "
                "95 % Wilson interval reported)"
            ),
            "parameters": [p.model_dump(exclude_defaults=True) for p in self.spec.parameters],
            "parameter_ids": list(self.design.ids),
            "model_error": self.model_error,
            "metrics": self.summaries,
            "executor": self.options.executor,
            "resume": self.stores,
            "per_sample_files": self.per_sample_files,
            "kept_samples": self.kept_samples,
            "sobol_indices": self.sobol,
            "muad_envelopes": self.envelopes,
        }

    def csv_files(self) -> dict[str, str]:
        """Samples and per-sample metrics and Levels as CSV texts (with the seed in the names).

        Returns
        -------
        dict of str to str
            File name → CSV text (``\\n`` line ends): ``mc-samples-seed<seed>.csv`` (one row per
            sample, one column per parameter id), ``mc-metrics-<condition>-seed<seed>.csv`` per
            metric frame, ``mc-levels-seed<seed>.csv`` (per check the sampled Level code: 1, 2, 3,
            4 worse than Level 3, 0 undefined; empty past a check's last sample); none for a study
            of more than :data:`PER_SAMPLE_LIMIT` samples (its batches are in the store).
        """
        if not self.per_sample_files:
            return {}
        seed = self.spec.seed
        files = {f"mc-samples-seed{seed}.csv": self.design.frame().to_csv(lineterminator="\n")}
        for condition, frame in self.metrics.items():
            name = f"mc-metrics-{safe_name(condition)}-seed{seed}.csv"
            files[name] = frame.to_csv(lineterminator="\n")
        level_frame = pd.DataFrame(
            {
                k: pd.Series(np.asarray(v.levels), dtype="Int8")
                for k, v in self.checks.items()
                if v.levels is not None
            }
        )
        level_frame.index.name = "sample"
        files[f"mc-levels-seed{seed}.csv"] = level_frame.to_csv(lineterminator="\n")
        return files


@dataclass
class BegunUncertainty:
    """The part of a plan's Monte Carlo begun before the rest: the design, and the flown
    (nonlinear) quickness studies, which depend on nothing else and may run in a process
    beside this one (:func:`begin_uncertainty`)."""

    parameters: tuple
    design: montecarlo.Design
    quickness: Pending

    def stop(self) -> None:
        """Stop the flown studies begun in a second process and not read (an error elsewhere)."""
        self.quickness.cancel()


def begin_uncertainty(plan, aircraft, evidence: dict, options: RunOptions, *, fork: bool):
    """Draw the design of ``plan``'s Monte Carlo and begin its flown quickness studies, in a
    forked process beside this one when ``fork`` and the executor is the serial one (another
    executor runs its own processes). Where they run does not change a number.

    Returns
    -------
    BegunUncertainty
        To hand to :func:`run_uncertainty`.
    """
    spec: UncertaintySpec = plan.uncertainty
    if options.store is not None:
        open_store(options.store)
    parameters, origins = resolve(aircraft, spec.paths)
    design = montecarlo.draw(spec, parameters, origins)
    fork = fork and options.executor == "serial"
    quickness = _sampled_quickness(plan, aircraft, evidence, design, spec, options, fork=fork)
    return BegunUncertainty(parameters, design, quickness)


def run_uncertainty(
    plan,
    aircraft,
    evidence: dict,
    library: CriteriaLibrary,
    options: RunOptions,
    begun: BegunUncertainty | None = None,
) -> UncertaintyResults:
    """The Monte Carlo of every check of ``plan`` (see the module text); ``begun``: what
    :func:`begin_uncertainty` began (begun here, in this process, when omitted)."""
    spec: UncertaintySpec = plan.uncertainty
    if begun is None:
        begun = begin_uncertainty(plan, aircraft, evidence, options, fork=False)
    parameters, design = begun.parameters, begun.design
    kept_rows = design.rows(0, PER_SAMPLE_LIMIT)
    metrics, model_error, tracked, sobol, envelopes = {}, {}, {}, {}, {}
    summaries, stores, judged = {}, {}, {}
    similarity = load_similarity(plan.similarity)
    for condition in plan.conditions:
        checks = [c for c in plan.checks if c.condition == condition.name]
        if not any(_linear(c) for c in checks):
            continue
        ev = evidence[condition.name]
        modes = {}
        for c in checks:
            if (pole := kind_of(c).tracked_mode(c, ev.modes)) is not None:
                modes[c.id] = pole
        tracked[condition.name] = list(dict.fromkeys(modes.values()))
        parametric = from_aircraft(
            aircraft,
            condition.trim_condition(),
            parameters,
            design.distributions,
            joint_values=design.rows(0, INTERACTION_SAMPLES),
        )
        study = montecarlo.LinearStudy(
            parametric,
            tuple(sorted(_response_types(aircraft).items())),
            DEFAULT_BAND_RAD_S,
            plan.settings.n_grid,
            plan.settings.pade_order,
            tuple(tracked[condition.name]),
            axis_bands=sampled_axis_bands(checks),
        )
        store = None if options.store is None else options.store / safe_name(condition.name)
        label = f"Monte Carlo {condition.name}"
        batch = spec.batch_samples()
        options.log.stage(_study_line(label, "linear models", spec.samples, batch))
        tracked[condition.name] = {k: tracked[condition.name].index(v) for k, v in modes.items()}
        judges = _judges(checks, library, tracked[condition.name], similarity)
        hold = design.n_samples <= PER_SAMPLE_LIMIT
        with _batch_folder(store, hold) as folder:
            batches = montecarlo.stream(
                montecarlo.evaluate_linear,
                study,
                design,
                batch_size=batch,
                **options.where(),
                store=folder,
                progress=functools.partial(options.log.bar, label=label),
                consume=functools.partial(judge_batch, judges),
                hold=hold,
            )
            summaries[condition.name] = metric_summary(batches)
            if hold:
                metrics[condition.name] = batches.frame()
        if store is not None:
            stores[condition.name] = batches.saved.summary()
        judged[condition.name] = merge_judged(batches.partials)
        model_error[condition.name] = {
            "curve_error": dict(zip(parametric.ids, parametric.curve_error, strict=True)),
            "interaction_error": parametric.interaction_error,
        }
        envelopes[condition.name] = muad_envelopes(parametric, design)
        if spec.sensitivity.sobol:
            columns = {
                c.id: kind_of(c).sample_columns(c, tracked[condition.name])
                for c in checks
                if _linear(c)
            }
            sobol[condition.name] = sobol_study(study, design, spec, columns)
    flown = begun.quickness.result()
    results = {}
    for check in plan.checks:
        if check.id in flown:
            results[check.id] = _quickness_probability(
                check, library, flown[check.id], design, spec, similarity
            )
            continue
        results[check.id] = _check_probability(
            check,
            judged.get(check.condition),
            tracked.get(check.condition, {}),
            design,
            kept_rows,
            spec,
        )
    for check_id, frame in flown.items():
        name = f"quickness-{check_id}"
        metrics[name] = frame
        summaries[name] = metric_summary(frame)
        if "store" in frame.attrs:
            stores[name] = frame.attrs["store"]
    return UncertaintyResults(
        spec,
        design,
        metrics,
        model_error,
        results,
        options,
        sobol,
        envelopes,
        summaries,
        stores,
        PER_SAMPLE_LIMIT,
    )


@contextlib.contextmanager
def _batch_folder(store: Path | None, hold: bool):
    """The folder a study's batches are saved in: ``store``, none for a study held in memory,
    a temporary folder (removed afterwards) for a larger study without a store."""
    if store is not None or hold:
        yield store
        return
    with tempfile.TemporaryDirectory(prefix="hqcert-batches-") as folder:
        yield Path(folder)


def _study_line(label: str, model: str, samples: int, batch: int) -> str:
    batches = math.ceil(samples / batch)
    return f"{label} on the {model}: {samples} samples in {batches} batches of {batch}"


def metric_summary(frame: pd.DataFrame | montecarlo.Batches) -> dict:
    """Per numeric metric column, :func:`~hqcert.statistics.summary` over the stable samples
    (the metrics of an unstable closed loop are not meaningful); ``max_real_part_1_s`` over
    every sample.

    ``frame``: one row per sample, or a study's batches (read one column at a time: memory of
    a few columns of the study, 8 bytes per sample each).
    """
    if isinstance(frame, pd.DataFrame):
        names = list(frame.select_dtypes(include="number", exclude="bool").columns)
        has_unstable = "unstable" in frame

        def column(name: str) -> np.ndarray:
            return frame[name].to_numpy()

    else:
        names, column = frame.column_names(), frame.column
        has_unstable = "unstable" in frame.batch(frame.starts[0])
    unstable = column("unstable").astype(bool) if has_unstable else None
    out = {}
    for name in names:
        values = np.asarray(column(name), dtype=float)
        if unstable is not None and name != "max_real_part_1_s" and unstable.any():
            values = values[~unstable]
        out[name] = summary(values)
    return out


def _sampled_quickness(plan, aircraft, evidence, design, spec, options, *, fork: bool) -> Pending:
    """Per quickness check, the flown points of the first ``nonlinear_samples`` samples (a
    :class:`~hqcert.assess.beside.Pending` dict of frames by check id, computed in a forked
    process when ``fork``); the quickness checks of a condition are flown together (one batch
    per sample batch)."""
    columns = [j for j, i in enumerate(design.ids) if nonlinear_path(i)]
    if spec.nonlinear_samples == 0 or not columns:
        return Pending(dict, "no flown studies", fork=False)
    n = min(spec.nonlinear_samples, design.n_samples)
    subset = dataclasses.replace(
        design,
        ids=tuple(design.ids[j] for j in columns),
        held=design.rows(0, n)[:, columns],
        distributions=tuple(design.distributions[j] for j in columns),
    )
    flown = [c for c in plan.checks if kind_of(c).sampled(c) == "flown"]
    studies = []
    for condition in dict.fromkeys(c.condition for c in flown):
        checks = [c for c in flown if c.condition == condition]
        changes: dict[str, dict[float, None]] = {}  # per axis, the union of its checks' changes
        for check in checks:
            changes.setdefault(check.axis, {}).update(dict.fromkeys(check.changes_deg))
        study = montecarlo.QuicknessStudy(
            aircraft,
            evidence[condition].trim,
            tuple((axis, tuple(c)) for axis, c in changes.items()),
            subset.ids,
        )
        name = f"quickness-{safe_name(condition)}"
        store = None if options.store is None else options.store / name
        label = f"Monte Carlo quickness at {condition} ({', '.join(changes)})"
        flights = 4 * sum(len(c) for c in changes.values())  # manoeuvres flown per sample
        batch = spec.batch_samples(n)
        if spec.batch_size is not None:
            batch = max(1, spec.batch_size // flights)
        line = _study_line(label, "nonlinear model", n, batch)
        if fork:  # said when begun; the child draws no progress bar
            options.log.stage(f"{line} (in a second process)")
        studies.append((checks, study, batch, store, line, label))

    def fly() -> dict[str, pd.DataFrame]:
        out = {}
        for checks, study, batch, store, line, label in studies:
            progress = None
            if not fork:  # said when flown here
                options.log.stage(line)
                progress = functools.partial(options.log.bar, label=label)
            frame = montecarlo.run(
                montecarlo.evaluate_quickness,
                study,
                subset,
                batch_size=batch,
                **options.where(),
                store=store,
                progress=progress,
            )
            for check in checks:
                own = [
                    f"{check.axis}.{c:g}deg.{q}"
                    for c in check.changes_deg
                    for q in ("attitude_change_min_deg", "quickness_per_s")
                ]
                out[check.id] = frame[own]
        return out

    return Pending(fly, "the Monte Carlo quickness flights", fork=fork)


def _quickness_probability(
    check, library, frame, design, spec, similarity=AS_FULL_SIZE
) -> CheckProbability:
    """Per sample the worst Level over the attitude changes (undefined if any is undefined),
    judged at full scale (``similarity``)."""
    criterion = library.get(check.criterion)
    quantities = ("attitude_change_min_deg", "quickness_per_s")

    def at_full_scale(change_deg: float) -> dict:
        columns = {q: frame[f"{check.axis}.{change_deg:g}deg.{q}"].to_numpy() for q in quantities}
        return similarity.full_scale(columns)

    per_change = np.stack([levels(criterion, at_full_scale(c)) for c in check.changes_deg], axis=1)
    sampled = np.where((per_change == 0).any(axis=1), 0, per_change.max(axis=1)).astype(np.int8)
    stats = level_probabilities(sampled, spec.convergence_half_width)
    at_least = stats.at_least[str(check.required_level)]
    n = sampled.size
    quick = {c: frame[c].to_numpy() for c in frame.columns if c.endswith("quickness_per_s")}
    drivers = _drivers(design.ids, design.rows(0, n), quick)
    held = [i for i in design.ids if not nonlinear_path(i)]
    source = f"nonlinear model (batched integrator), first {n} samples"
    if held:
        source += f"; held at nominal (not varied by the nonlinear batch): {', '.join(held)}"
    full = [at_full_scale(c) for c in check.changes_deg]
    points = {q: np.concatenate([f[q] for f in full]) for q in quantities}
    return CheckProbability(
        check.id,
        source,
        sampled,
        points,
        stats.to_dict(),
        bool(at_least.p >= spec.confidence),
        drivers,
        None,
    )


MUAD_SAMPLES = 100
MUAD_GRID_RAD_S = np.logspace(np.log10(0.5), np.log10(30.0), 60)


@one_blas_thread
def muad_envelopes(parametric, design, n_samples: int = MUAD_SAMPLES) -> dict:
    """Per attitude axis, the envelope of the sampled responses against the nominal, judged by
    the MUAD boundaries (provisional): the credibility of the uncertain model per axis.

    The first ``n_samples`` samples' exact responses (a report figure; the batch's channel
    model, :func:`hqcert.metrics.batch.batch_responses`) over 0.5–30 rad/s;
    ``fraction_inside`` is the fraction of samples whose mismatch with the nominal lies inside
    every MUAD boundary at every frequency.
    """
    omega = MUAD_GRID_RAD_S
    batch = parametric.batch(design.rows(0, n_samples))
    sampled = batch_responses(batch, omega)
    nominal = batch_responses(LinearModelBatch.from_model(parametric.nominal, 1), omega)
    out = {}
    for axis in ATTITUDE_AXES:
        checks = [muad_check(omega, h / nominal[axis][0]) for h in sampled[axis]]
        gains = np.array([c.gain_db for c in checks])
        phases = np.array([c.phase_deg for c in checks])
        first = checks[0]
        out[axis] = {
            "omega_rad_s": omega.tolist(),
            "gain_db_min": gains.min(axis=0).tolist(),
            "gain_db_max": gains.max(axis=0).tolist(),
            "phase_deg_min": phases.min(axis=0).tolist(),
            "phase_deg_max": phases.max(axis=0).tolist(),
            "gain_upper_db": first.gain_upper_db.tolist(),
            "gain_lower_db": first.gain_lower_db.tolist(),
            "phase_upper_deg": first.phase_upper_deg.tolist(),
            "phase_lower_deg": first.phase_lower_deg.tolist(),
            "fraction_inside": float(np.mean([bool(np.all(c.inside)) for c in checks])),
            "samples": batch.n_samples,
            "status": "provisional",
        }
    return out


def sobol_study(study, design, spec, columns: dict) -> dict:
    """First-order and total Sobol indices of each check's metrics (Saltelli 2010 estimators,
    ``scipy.stats.sobol_indices``) over the parameters' marginal distributions.

    The indices assume independent parameters: with correlation groups they describe the
    marginals only, and say so. A metric undefined in some evaluations carries no indices.
    """
    from scipy.stats import sobol_indices

    names = sorted(
        {col for cols in columns.values() if isinstance(cols, dict) for col in cols.values()}
    )

    def func(x: np.ndarray) -> np.ndarray:
        frame = montecarlo.evaluate_linear(study, (0, x.T))
        return np.vstack([frame[name].to_numpy(dtype=float) for name in names])

    rng = np.random.default_rng(seed_streams(spec.seed)["sensitivity"])
    n = spec.sensitivity.sobol_base_samples
    n = 1 << (n - 1).bit_length()  # the estimators need a power of two
    try:
        result = sobol_indices(func=func, n=n, dists=list(design.distributions), rng=rng)
    except ValueError as exc:  # non-finite evaluations
        return {"reason": f"not computed: {exc}"}
    out = {
        "method": "Saltelli 2010 (scipy.stats.sobol_indices)",
        "base_samples": n,
        "evaluations": n * (len(design.ids) + 2),
        "note": (
            "independent marginals; the correlation groups are not represented"
            if spec.correlations
            else "independent parameters"
        ),
        "metrics": {},
    }
    first = np.atleast_2d(result.first_order)  # (s, d); scipy drops s for one output
    total = np.atleast_2d(result.total_order)
    for k, name in enumerate(names):
        out["metrics"][name] = {
            pid: {"first": round(float(f), 4), "total": round(float(t), 4)}
            for pid, f, t in zip(design.ids, first[k], total[k], strict=True)
        }
    return out


def sampled_axis_bands(checks) -> tuple[tuple[str, tuple[float, float]], ...]:
    """The search band of each attitude axis whose sampled checks do not use the default band.

    Each axis is searched in the band of its own checks, so that a sample's numbers are those
    the nominal check computes (one engine, one band).

    Raises
    ------
    InputError
        Two sampled checks of one axis and condition search different bands (the Monte Carlo
        computes an axis once per sample).
    """
    bands: dict[str, tuple[float, float]] = {}
    for check in checks:
        if not _linear(check) or (band := kind_of(check).band_rad_s(check)) is None:
            continue
        band = (float(band[0]), float(band[1]))
        if bands.setdefault(check.axis, band) != band:
            raise InputError(
                f"checks of the {check.axis} axis at condition {check.condition!r} search the "
                f"bands {bands[check.axis]} and {band} rad/s; with uncertainty they must share "
                "one band_rad_s (the Monte Carlo computes an axis once per sample)",
                field=f"checks.{check.id}.band_rad_s",
            )
    default = tuple(float(x) for x in DEFAULT_BAND_RAD_S)
    return tuple(sorted((axis, band) for axis, band in bands.items() if band != default))


def _linear(check) -> bool:
    """Whether the batched linear metrics sample the check."""
    return kind_of(check).sampled(check) == "linear"


def _response_types(aircraft) -> dict[str, str]:
    laws = aircraft.spec.control_laws
    return {axis: response_type(laws, axis) for axis in ATTITUDE_AXES}


# omega_d of an s-plane region is the damped frequency |Im lambda| of the tracked eigenvalue
_COLUMN_TRANSFORM = {"omega_d_rad_s": np.abs}


@dataclass(frozen=True)
class Judge:
    """How one sampled linear check judges a batch: its criterion, the metric column of each
    criterion input, and the similarity rule (values judged at full scale)."""

    check_id: str
    criterion: object
    columns: dict[str, str]
    similarity: object

    def __call__(self, frame: pd.DataFrame) -> tuple[np.ndarray, dict[str, np.ndarray]]:
        """Per-sample Level codes and judged (full-scale) values of the batch ``frame``."""
        unstable = frame["unstable"].to_numpy(dtype=bool)
        values = self.similarity.full_scale(
            {
                q: np.where(
                    unstable,
                    np.nan,
                    _COLUMN_TRANSFORM.get(q, np.asarray)(frame[self.columns[q]].to_numpy(float)),
                )
                for q in self.criterion.inputs
            }
        )
        return sampled_levels(self.criterion, values, unstable), values


def _judges(checks, library, tracked, similarity) -> tuple[Judge, ...]:
    """The judges of the checks sampled on the linear models (those with sample columns)."""
    out = []
    for check in checks:
        if not _linear(check):
            continue
        columns = kind_of(check).sample_columns(check, tracked)
        if not isinstance(columns, str):
            out.append(Judge(check.id, library.get(check.criterion), columns, similarity))
    return tuple(out)


def judge_batch(judges: tuple[Judge, ...], frame: pd.DataFrame) -> dict:
    """One batch judged: its unstable flags, and per check its Level codes and judged values
    (values only for samples below :data:`PER_SAMPLE_LIMIT`)."""
    keep = max(0, PER_SAMPLE_LIMIT - int(frame.index[0]))
    out = {"unstable": frame["unstable"].to_numpy(dtype=bool, copy=True)}
    for judge in judges:
        sampled, values = judge(frame)
        # copies: a view would keep the whole batch's arrays alive until the study ends
        out[judge.check_id] = (sampled, {q: v[:keep].copy() for q, v in values.items()})
    return out


def merge_judged(partials: list[dict]) -> dict:
    """The batches' :func:`judge_batch` results joined in sample order."""
    out = {"unstable": np.concatenate([p["unstable"] for p in partials])}
    for check_id in (k for k in partials[0] if k != "unstable"):
        pieces = [p[check_id] for p in partials]
        values = {q: np.concatenate([v[q] for _, v in pieces]) for q in pieces[0][1]}
        out[check_id] = (np.concatenate([levels for levels, _ in pieces]), values)
    return out


def _kept(values: dict) -> int:
    """Samples of the judged values kept (all of a small study)."""
    return min((len(v) for v in values.values()), default=0)


def _check_probability(check, judged, tracked, design, kept_rows, spec) -> CheckProbability:
    """P(Level) of a linear-model check from its judged batches (:func:`merge_judged`);
    ``kept_rows`` are the first rows of ``design``."""
    kind = kind_of(check)
    if not _linear(check):
        why = kind.not_sampled_reason(check)
        return CheckProbability(check.id, "none", None, None, None, None, (), why)
    columns = kind.sample_columns(check, tracked)
    if isinstance(columns, str):
        return CheckProbability(check.id, "none", None, None, None, None, (), columns)
    sampled, values = judged[check.id]
    stats = level_probabilities(sampled, spec.convergence_half_width, judged["unstable"])
    at_least = stats.at_least[str(check.required_level)]
    drivers = _drivers(design.ids, kept_rows[: _kept(values)], values)
    source = kind.sample_source(check)
    return CheckProbability(
        check.id,
        f"{source}, {sampled.size} samples",
        sampled,
        values,
        stats.to_dict(),
        bool(at_least.p >= spec.confidence),
        drivers,
        None,
    )


def sampled_levels(criterion, values: dict, unstable: np.ndarray) -> np.ndarray:
    """Per-sample Level codes of a check: the criterion's Level of each stable sample, no Level
    (:data:`~hqcert.criteria.library.LEVEL_UNDEFINED`) for a sample whose closed loop is
    unstable (the rule of :mod:`hqcert.metrics.stability`), whatever its metric values.

    Parameters
    ----------
    criterion : Criterion
    values : dict of str to numpy.ndarray
        The criterion's inputs per sample, shape (n,) each.
    unstable : numpy.ndarray of bool, shape (n,)

    Returns
    -------
    numpy.ndarray of int8, shape (n,)
    """
    return np.where(unstable, LEVEL_UNDEFINED, levels(criterion, values)).astype(np.int8)


def _drivers(ids, rows: np.ndarray, values: dict) -> tuple[tuple[str, float], ...]:
    """Parameters (``ids``, the columns of the design ``rows``) ranked by |Spearman
    correlation| with the metric that drives the Level (``values``, one per row)."""
    best: dict[str, float] = {}
    for series in values.values():
        rho = rank_correlations(rows, np.asarray(series, dtype=float))
        for name, r in zip(ids, rho, strict=True):
            if np.isfinite(r) and abs(r) > abs(best.get(name, 0.0)):
                best[name] = float(r)
    ranked = sorted(best.items(), key=lambda kv: -abs(kv[1]))
    return tuple((name, round(r, 4)) for name, r in ranked[:5])


def with_probability(check_result, probability: CheckProbability):
    """The check result carrying its probability; a gated check needs both verdicts."""
    passed = check_result.passed and probability.meets_confidence is not False
    reason = check_result.reason
    if check_result.passed and not passed:
        p = probability.probabilities["at_least"][str(check_result.required_level)]["p"]
        reason = (
            f"P(Level <= {check_result.required_level}) = {p:.3f} below the required confidence"
        )
    samples = None
    if probability.values is not None:
        samples = {**probability.values, "levels": probability.levels}
    return dataclasses.replace(
        check_result,
        passed=passed,
        reason=reason,
        probability=probability.to_dict(),
        samples=samples,
    )


def apply_overrides(
    spec: UncertaintySpec | None,
    samples: int | None,
    seed: int | None,
    batch_size: int | None = None,
):
    """The plan's specification with the command line's sample count, seed and batch size."""
    given = (("samples", samples), ("seed", seed), ("batch_size", batch_size))
    update = {k: v for k, v in given if v is not None}
    if not update:
        return spec
    if spec is None:
        raise InputError(
            "--samples/--seed/--batch-size need an uncertainty specification in the plan"
        )
    try:
        return UncertaintySpec.model_validate({**spec.model_dump(), **update})
    except pydantic.ValidationError as exc:
        raise validation_error_to_input_error(exc, "command line") from None
