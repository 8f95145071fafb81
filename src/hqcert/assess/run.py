"""Run an assessment plan: model → trim and linear model per condition → metrics → Levels.

Expensive evidence (simulated manoeuvres) is computed once per condition and shared by the
checks that read it; each study flies its inputs as one batch.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
from collections import defaultdict
from collections.abc import Hashable
from pathlib import Path

import numpy as np

from hqcert.assess.beside import Pending, can_fork_beside
from hqcert.assess.cruise import bare_airframe_modes
from hqcert.assess.disturbances import transient_values, turbulence_manoeuvre
from hqcert.assess.kinds import Measured, kind_of
from hqcert.assess.log import RunLog
from hqcert.assess.matrix import assess_mhqrm
from hqcert.assess.plan import Plan, TransientCheck, load_plan, plan_reference
from hqcert.assess.provenance import InputFile, input_file, provenance
from hqcert.assess.results import (
    AssessmentResults,
    CheckResult,
    ConditionModes,
    chart_data,
    limits_data,
)
from hqcert.assess.uncertainty import (
    RunOptions,
    apply_overrides,
    begin_uncertainty,
    run_uncertainty,
    sampled_axis_bands,
    with_probability,
)
from hqcert.axes import ATTITUDE_AXES, response_type
from hqcert.criteria.library import (
    CriteriaLibrary,
    Criterion,
    LevelResult,
    check_admissible,
    evaluate,
    load_criteria,
)
from hqcert.criteria.similarity import (
    AS_FULL_SIZE,
    Similarity,
    load_similarity,
    similarity_file,
)
from hqcert.dynamics.corridor import Corridor, transition_corridor
from hqcert.dynamics.failures import apply_failure, load_failures, mhqrm_failure_condition
from hqcert.dynamics.linearize import linearize_closed_loop
from hqcert.dynamics.trim import trim
from hqcert.errors import AnalysisError, InputError
from hqcert.fidelity.cards import FidelityResult, run_fidelity
from hqcert.fidelity.tolerances import load_tolerances
from hqcert.flightdata.fidelity import flight_reference
from hqcert.metrics import manoeuvres
from hqcert.metrics.bandwidth import BandwidthResult, bandwidth
from hqcert.metrics.modes import Mode, modes
from hqcert.metrics.stability import UNSTABLE_TEXT, unstable_poles
from hqcert.mhqrm.matrix import MHQRM_FILE, load_mhqrm
from hqcert.model.load import Aircraft, load_model
from hqcert.resources import data_dir
from hqcert.uncertainty.spec import load_uncertainty


def unstable_reason(condition_modes: tuple[Mode, ...]) -> str | None:
    """Why the metrics of a closed loop are not meaningful, or None when it is stable.

    The rule of :mod:`hqcert.metrics.stability` on the modes (the Padé-closed loop's
    eigenvalues).
    """
    poles = np.array([complex(m.real, m.imag) for m in condition_modes], dtype=complex)
    unstable = [m for m, bad in zip(condition_modes, unstable_poles(poles), strict=True) if bad]
    if not unstable:
        return None
    worst = max(unstable, key=lambda m: m.real)
    states = ", ".join(name for name, _ in worst.dominant_states) or "-"
    return (
        f"{UNSTABLE_TEXT} ({len(unstable)} mode(s) with positive real part, worst "
        f"λ = {worst.real:.3g}{worst.imag:+.3g}j 1/s, dominant states {states})"
    )


class ConditionEvidence:
    """Trim, linear model, modes and the flown studies of one flight condition (lazy).

    The flight plan: every manoeuvre the condition's checks ask for (their kinds'
    :meth:`~hqcert.assess.kinds.CheckKind.requests`) is flown from the trim in one batch, the
    first time a check reads one, and each check reads its own study's result.

    ``checks``: the checks run on this evidence (default: the plan's checks at the condition).
    ``log`` says each stage as it starts (``where``: the condition and, for a failed aircraft,
    its failure case)."""

    def __init__(
        self,
        aircraft: Aircraft,
        condition,
        plan: Plan,
        log: RunLog | None = None,
        checks=None,
    ):
        self.aircraft = aircraft
        self.plan = plan
        self.name = condition.name
        self.log = log or RunLog()
        failure = aircraft.name.partition(" [")[2].rstrip("]")
        self.where = self.name + (f" ({failure})" if failure else "")
        self.log.stage(f"trim and linearise {self.where}")
        self.trim = trim(aircraft, condition.trim_condition())
        self.linear = linearize_closed_loop(aircraft, self.trim)
        self.modes = tuple(modes(self.linear, pade_order=plan.settings.pade_order))
        self.unstable = unstable_reason(self.modes)
        self._flights: tuple[tuple, Pending] | None = None
        if checks is None:
            checks = [c for c in plan.checks if c.condition == self.name]
        # the evidence the checks here ask for, by name, in plan order
        self.requests: dict[str, dict] = defaultdict(dict)
        for check in checks:
            for name, request in kind_of(check).requests(check).items():
                self.requests[name][request] = None

    def analytic_bandwidth(self, axis: str, band_rad_s) -> BandwidthResult:
        output, pilot_input = ATTITUDE_AXES[axis]
        settings = self.plan.settings
        return bandwidth(
            self.linear.siso_response(output, pilot_input),
            response_type=response_type(self.aircraft.spec.control_laws, axis),
            band_rad_s=tuple(band_rad_s),
            n_grid=settings.n_grid,
            phase_delay_method=settings.phase_delay_method,
        )

    def flight_plan(self) -> dict[tuple[str, Hashable], manoeuvres.Manoeuvre]:
        """The manoeuvres the checks ask for, keyed ``(request name, request)``."""
        wanted = self.requests
        aircraft = self.aircraft
        plan: dict[tuple[str, Hashable], manoeuvres.Manoeuvre] = {}
        if wanted["identified_bandwidth"]:
            axes = tuple(sorted(wanted["identified_bandwidth"]))
            expected = {a: self.analytic_bandwidth(a, (0.1, 300.0)) for a in axes}
            plan["identified_bandwidth", None] = manoeuvres.sweep_manoeuvre(
                aircraft, axes, expected
            )
        for axis, changes_deg in wanted["quickness"]:
            plan["quickness", (axis, changes_deg)] = manoeuvres.quickness_manoeuvre(
                aircraft, axis, changes_deg
            )
        if wanted["control_power"]:
            axes = tuple(wanted["control_power"])
            plan["control_power", None] = manoeuvres.control_power_manoeuvre(axes)
        for step_pct in wanted["heave"]:
            plan["heave", step_pct] = manoeuvres.heave_manoeuvre(amplitude_pct=step_pct)
        if wanted["coupling"]:
            plan["coupling", None] = manoeuvres.coupling_manoeuvre(aircraft)
        for settings in dict.fromkeys(key for key, _ in wanted["turbulence"]):
            records, duration_s = settings
            levels = tuple(level for key, level in wanted["turbulence"] if key == settings)
            plan["turbulence", settings] = turbulence_manoeuvre(
                aircraft, self.trim, levels, records=records, duration_s=duration_s
            )
        return plan

    def start_flights(self, *, fork: bool) -> None:
        """Begin flying :meth:`flight_plan` as one batch: in a forked process beside this one
        (``fork``), or here when :attr:`flown` is first read. Nothing to fly, nothing begun."""
        plan = self.flight_plan()
        if not plan or self._flights is not None:
            return
        records = sum(m.n_records for m in plan.values())
        what = "; ".join(m.label for m in plan.values())
        records_text = "1 record" if records == 1 else f"{records} records in one batch"
        beside = " (in a second process)" if fork else ""
        self.log.stage(f"fly {records_text} at {self.where}{beside}: {what}")
        fly = functools.partial(manoeuvres.fly, self.aircraft, self.trim, list(plan.values()))
        self._flights = tuple(plan), Pending(fly, f"the flights at {self.where}", fork=fork)

    def stop_flights(self) -> None:
        """Stop flights begun in a second process and not read (an error elsewhere)."""
        if self._flights is not None:
            self._flights[1].cancel()

    @functools.cached_property
    def flown(self) -> dict[tuple[str, Hashable], object]:
        """The result of every manoeuvre of :meth:`flight_plan`, flown as one batch."""
        self.start_flights(fork=False)
        if self._flights is None:
            return {}
        keys, pending = self._flights
        return dict(zip(keys, pending.result(), strict=True))

    @property
    def identified(self) -> dict:
        return self.flown["identified_bandwidth", None]

    @functools.cached_property
    def bare_airframe_modes(self) -> list[Mode]:
        return bare_airframe_modes(self.aircraft, self.trim)

    @property
    def control_power(self) -> dict:
        return self.flown["control_power", None]

    def quickness(self, axis: str, changes_deg: tuple[float, ...]):
        return self.flown["quickness", (axis, tuple(changes_deg))]

    def heave(self, step_pct: float):
        return self.flown["heave", step_pct]

    @property
    def coupling(self):
        return self.flown["coupling", None]

    def turbulence(self, records: int, duration_s: float) -> dict[str, dict]:
        """Every turbulence level the plan asks for here with these settings."""
        return self.flown["turbulence", (records, duration_s)]


def run_assessment(
    plan_path: str | Path | Plan,
    *,
    samples: int | None = None,
    seed: int | None = None,
    options: RunOptions | None = None,
    criteria: tuple[str | Path, ...] = (),
    batch_size: int | None = None,
    aircraft: Aircraft | None = None,
    library: CriteriaLibrary | None = None,
    tolerances: tuple[str | Path, ...] = (),
    mhqrm_tables: tuple[str | Path, ...] = (),
) -> AssessmentResults:
    """Run every check of a plan, and its Monte Carlo when the plan specifies uncertainty.

    ``plan_path`` is the plan file or a :class:`Plan` (whose relative paths start from
    :attr:`Plan.folder`). ``samples``, ``seed`` and ``batch_size`` override the plan's
    uncertainty specification; ``options`` say where the Monte Carlo runs (executor, workers,
    saved batches) and how the run talks (``options.log``: a line per stage, the results as
    decided, progress bars). ``criteria``: criteria files read after the bundled ones and the
    plan's ``criteria:`` (a known id is replaced, a new one added); ``tolerances`` and
    ``mhqrm_tables`` likewise come after the plan's ``tolerances:`` and ``mhqrm.table_files``.
    ``aircraft`` replaces the plan's model and ``library`` the whole criteria set.

    Raises
    ------
    InputError
        Bad plan, model or criteria; a non-sourced criterion in a ``strict`` plan.
    AnalysisError
        A condition that cannot be trimmed.
    """
    if isinstance(plan_path, Plan):
        plan = plan_path
        if plan.uncertainty is None and plan.uncertainty_file is not None:
            spec = load_uncertainty(plan.folder / plan.uncertainty_file)
            plan = plan.model_copy(update={"uncertainty": spec})
        model_path = (plan.folder / plan.model).resolve()
    else:
        plan, model_path = load_plan(plan_path)
    # the plan's relative paths start from the folder of this path
    plan_path = plan.folder / f"{plan.name}.yaml" if plan.file is None else Path(plan.file)
    check_references(plan, Path(plan_path), model_path)  # before anything is read or computed
    plan = _with_command_line_files(plan, tolerances, mhqrm_tables)
    options = options or RunOptions()
    log = options.log
    spec = apply_overrides(plan.uncertainty, samples, seed, batch_size)
    plan = plan.model_copy(update={"uncertainty": spec})
    if spec is not None:  # one search band per axis and condition, refused before any work
        for condition in plan.conditions:
            sampled_axis_bands([c for c in plan.checks if c.condition == condition.name])
    if library is None:
        user_criteria = [plan_path.parent / f for f in plan.criteria] + [Path(f) for f in criteria]
        library = load_criteria(overrides=user_criteria)
    for check in plan.checks:
        check_admissible(library.get(check.criterion), plan.strict)
    for case in plan.failures.cases if plan.failures else ():
        if case.transient is not None:
            check_admissible(library.get(case.transient.criterion), plan.strict)
    folder = plan_path.parent
    tolerances = load_tolerances(overrides=[folder / f for f in plan.tolerances])
    mhqrm = None
    if plan.mhqrm is not None:
        mhqrm = load_mhqrm(overrides=[folder / f for f in plan.mhqrm.table_files])
    for entry in plan.fidelity:
        status = "provisional" if entry.test is None else tolerances.get(entry.test).status
        if plan.strict and status != "sourced":
            raise InputError(
                f"fidelity test {entry.id} rests on {status} tolerances; strict runs refuse it"
            )
    if aircraft is None:
        aircraft = load_model(model_path)
    inputs = _inputs(plan, plan_path, aircraft, library, tolerances)
    log.stage(
        f"plan {plan.name}: {len(plan.conditions)} conditions, {len(plan.checks)} checks, "
        f"{len(plan.failures.cases) if plan.failures else 0} failure cases, "
        f"{len(plan.fidelity)} fidelity cards"
    )
    evidence = {c.name: ConditionEvidence(aircraft, c, plan, log) for c in plan.conditions}
    fork = can_fork_beside() if options.fly_beside is None else options.fly_beside
    begun = None
    try:
        if fork:  # the conditions' flights beside the failure cases and the Monte Carlo
            for e in evidence.values():
                e.start_flights(fork=True)
        if plan.uncertainty is not None:  # its flown studies beside the rest too
            begun = begin_uncertainty(plan, aircraft, evidence, options, fork=fork)
        trims = {name: e.trim for name, e in evidence.items()}
        failure_checks, failure_rows = run_failures(plan, plan_path, aircraft, library, log, trims)
        uncertainty = None
        if begun is not None:
            uncertainty = run_uncertainty(plan, aircraft, evidence, library, options, begun)
        checks = []
        for check in plan.checks:
            checks.append(_run_check(check, evidence[check.condition], library))
            if uncertainty is not None:
                checks[-1] = with_probability(checks[-1], uncertainty.checks[check.id])
            log.result(checks[-1])
    finally:
        for e in evidence.values():
            e.stop_flights()
        if begun is not None:
            begun.stop()
    criteria_files = {
        f.resolve(): input_file("criteria", f, plan_path.parent) for f in library.files
    }
    checks = tuple(_with_origin(c, library, criteria_files) for c in (*checks, *failure_checks))
    matrix = None
    if plan.mhqrm is not None:
        matrix = assess_mhqrm(plan, checks, uncertainty, failure_rows, mhqrm)
    fidelity = run_plan_fidelity(plan, plan_path, aircraft, tolerances, log)
    condition_modes = tuple(
        ConditionModes(e.name, e.linear.name, plan.settings.pade_order, e.modes)
        for e in evidence.values()
    )
    seed_used = None if uncertainty is None else uncertainty.spec.seed
    similarity = load_similarity(plan.similarity)
    return AssessmentResults(
        plan.name,
        plan.description,
        aircraft.name,
        plan.strict,
        checks,
        condition_modes,
        plan.settings.model_dump(),
        provenance(inputs, seed_used),
        fidelity,
        uncertainty,
        matrix,
        plan.mhqrm is not None and plan.mhqrm.gate,
        None if plan.corridor is None else _corridor(aircraft, plan.corridor, log),
        similarity.to_dict(),
    )


def _corridor(aircraft: Aircraft, section, log: RunLog) -> Corridor:
    log.stage(f"transition corridor at {len(section.speeds_m_s)} speeds")
    return transition_corridor(
        aircraft,
        section.speeds_m_s,
        pitch_grid_deg=section.pitch_grid_deg,
        resolution_deg=section.resolution_deg,
    )


def _inputs(
    plan: Plan, plan_path: Path, aircraft: Aircraft, library: CriteriaLibrary, tolerances
) -> list[InputFile]:
    """Every file the run reads, with its role; a plan built in Python by the SHA-256 of its
    canonical JSON."""
    folder = plan_path.parent
    model_folder = aircraft.folder
    if plan.file is None:
        digest = hashlib.sha256(plan.model_dump_json().encode()).hexdigest()
        records = [InputFile("plan", f"{plan.name} (in memory)", digest, False)]
    else:
        records = [input_file("plan", plan_path, folder)]
    for name in aircraft.file_sha256:
        role = "model" if name.endswith((".yaml", ".yml")) else "model table"
        records.append(input_file(role, model_folder / name, folder))
    if plan.uncertainty_file is not None:
        records.append(input_file("uncertainty", folder / plan.uncertainty_file, folder))
    if plan.failures is not None:
        records.append(input_file("failures", folder / plan.failures.file, folder))
    if any("disturbance levels" in kind_of(c).input_files for c in plan.checks):
        records.append(input_file("disturbance levels", disturbance_levels_file(), folder))
    records += [input_file("criteria", f, folder) for f in library.files]
    if plan.fidelity:
        records += [input_file("tolerances", f, folder) for f in tolerances.files]
    if plan.mhqrm is not None:
        records.append(input_file("MHQRM table", mhqrm_file(), folder))
        records += [input_file("MHQRM table", folder / f, folder) for f in plan.mhqrm.table_files]
    if plan.similarity is not None:
        records.append(input_file("similarity rules", similarity_file(), folder))
    for entry in plan.fidelity:
        reference = (folder / entry.reference).resolve()
        records.append(input_file("reference data", reference, folder))
        sidecar = Path(f"{reference}.yaml")
        if sidecar.is_file():
            records.append(input_file("reference data", sidecar, folder))
    return records


def _with_origin(check: CheckResult, library, files: dict[Path, InputFile]) -> CheckResult:
    """The check with the file its criterion came from and that file's SHA-256 (``files``: the
    criteria files by resolved path)."""
    record = files[library.origin(check.criterion_id).resolve()]
    return dataclasses.replace(check, criterion_file=record.path, criterion_sha256=record.sha256)


def run_failures(
    plan: Plan,
    plan_path: Path,
    aircraft: Aircraft,
    library,
    log: RunLog | None = None,
    trims: dict | None = None,
) -> tuple:
    """The checks of every failure case, re-run on the failed aircraft, and its transients
    (``log`` says each case and each result as it is decided; ``trims``: the nominal trim
    results by condition name, which the sudden failures fly from, default trimmed here).

    A failed aircraft that cannot be trimmed at a condition gives its checks there no Level,
    with the trim error as the reason (the cells they feed are then not assessed).

    Returns
    -------
    checks : tuple of CheckResult
    rows : dict of str to str
        The MHQRM failure-condition row of each assessed case.
    """
    if plan.failures is None:
        return (), {}
    log = log or RunLog()
    file = plan_reference(plan_path, aircraft.folder, plan.failures.file, "failures.file")
    catalogue = load_failures(file, aircraft)
    cases = {c.id: c for c in catalogue.failures}
    by_id = {c.id: c for c in plan.checks}
    conditions = {c.name: c for c in plan.conditions}
    similarity = load_similarity(plan.similarity)
    out = []
    for spec in plan.failures.cases:
        if spec.case not in cases:
            raise InputError(
                f"failure case {spec.case!r} is not in {plan.failures.file}; "
                f"known: {', '.join(cases)}",
                field="failures.cases",
            )
        case = cases[spec.case]
        log.stage(f"failure case {case.id}: {len(spec.checks)} checks on the failed aircraft")
        failed = apply_failure(aircraft, case)
        failed_evidence: dict[str, ConditionEvidence | AnalysisError] = {}
        failed_checks = [
            by_id[check_id].model_copy(update={"id": f"{check_id}@{case.id}", "gate": spec.gate})
            for check_id in spec.checks
        ]
        for check in failed_checks:
            if check.condition not in failed_evidence:
                here = [c for c in failed_checks if c.condition == check.condition]
                try:
                    failed_evidence[check.condition] = ConditionEvidence(
                        failed, conditions[check.condition], plan, log, here
                    )
                except AnalysisError as exc:
                    failed_evidence[check.condition] = exc
            found = failed_evidence[check.condition]
            if isinstance(found, AnalysisError):
                result = _not_computed(
                    check,
                    library.get(check.criterion),
                    str(found),
                    load_similarity(plan.similarity),
                )
            else:
                result = _run_check(check, found, library)
            out.append(dataclasses.replace(result, failure=case.id))
            log.result(out[-1])
        if spec.transient is not None:
            log.stage(f"fly the sudden failure {case.id} from trim at {spec.transient.condition}")
            condition = conditions[spec.transient.condition]
            start = (trims or {}).get(condition.name) or condition.trim_condition()
            out.append(_transient_check(spec, case, aircraft, start, library, similarity))
            log.result(out[-1])
    rows = {s.case: mhqrm_failure_condition(cases[s.case]) for s in plan.failures.cases}
    return tuple(out), rows


def _transient_check(spec, case, aircraft, start, library, similarity) -> CheckResult:
    transient = spec.transient
    check = TransientCheck(
        id=f"transient@{case.id}",
        condition=transient.condition,
        criterion=transient.criterion,
        required_level=transient.required_level,
        gate=transient.gate,
    )
    criterion = library.get(check.criterion)
    flown = _FlownTransient(aircraft, case, start)
    measured = kind_of(check).measure(check, flown, _judge(criterion, similarity), criterion)
    result = _verdict(check, criterion, measured, similarity)
    return dataclasses.replace(result, failure=case.id)


@dataclasses.dataclass(frozen=True)
class _FlownTransient:
    """The evidence of a failure transient: the sudden failure flown from the nominal trim
    (``start``: the trim result, or the condition to trim at)."""

    aircraft: Aircraft
    case: object
    start: object

    def transient(self) -> tuple[dict, dict]:
        return transient_values(self.aircraft, self.case, self.start)


def _judge(criterion: Criterion, similarity: Similarity):
    """The Level of values as computed: the criterion's Level of their full-scale equivalents."""

    def judge(values, row=None) -> LevelResult:
        return evaluate(criterion, similarity.full_scale(values), row=row)

    return judge


def _not_computed(check, criterion: Criterion, why: str, similarity: Similarity) -> CheckResult:
    values = dict.fromkeys(criterion.inputs)
    measured = Measured(values, evaluate(criterion, values), {}, [], why)
    return _verdict(check, criterion, measured, similarity)


def check_references(plan: Plan, plan_path: Path, model: Path) -> None:
    """Refuse a plan whose file references (reference data and flight logs, uncertainty,
    criteria, tolerance and MHQRM files, failures file) leave the plan's and model's folders.

    See :func:`hqcert.assess.plan.plan_reference` (``--allow-path`` adds folders).
    """
    for i, entry in enumerate(plan.fidelity):
        plan_reference(plan_path, model, entry.reference, f"fidelity.{i}.reference")
        for j, record in enumerate(entry.log.records if entry.log is not None else ()):
            plan_reference(plan_path, model, record, f"fidelity.{i}.log.records.{j}")
    named = [
        ("uncertainty_file", [plan.uncertainty_file] if plan.uncertainty_file else []),
        ("criteria", plan.criteria),
        ("tolerances", plan.tolerances),
        ("mhqrm.table_files", plan.mhqrm.table_files if plan.mhqrm is not None else []),
    ]
    for field, files in named:
        for i, name in enumerate(files):
            plan_reference(
                plan_path, model, name, field if field == "uncertainty_file" else f"{field}.{i}"
            )
    if plan.failures is not None:
        plan_reference(plan_path, model, plan.failures.file, "failures.file")


def _with_command_line_files(
    plan: Plan, tolerances: tuple[str | Path, ...], mhqrm_tables: tuple[str | Path, ...]
) -> Plan:
    """The plan with tolerance and MHQRM table files of the command line read after its own.

    The files are the user's explicit choice, so they are not confined to the plan's folder;
    they enter the plan as absolute paths (and so its provenance, with their hashes)."""
    if mhqrm_tables and plan.mhqrm is None:
        raise InputError("an MHQRM table file was given, but the plan has no mhqrm section")
    update = {}
    if tolerances:
        update["tolerances"] = [*plan.tolerances, *(str(Path(f).resolve()) for f in tolerances)]
    if mhqrm_tables:
        files = [*plan.mhqrm.table_files, *(str(Path(f).resolve()) for f in mhqrm_tables)]
        update["mhqrm"] = plan.mhqrm.model_copy(update={"table_files": files})
    return plan.model_copy(update=update) if update else plan


def run_plan_fidelity(
    plan: Plan, plan_path: Path, aircraft: Aircraft, tolerances, log: RunLog | None = None
) -> tuple[FidelityResult, ...]:
    """Every fidelity entry of a plan, in order (``log`` says each card as it is decided)."""
    log = log or RunLog()
    conditions = {c.name: c for c in plan.conditions}
    check_references(plan, plan_path, aircraft.folder)
    cards = []
    for entry in plan.fidelity:
        log.stage(f"fidelity {entry.id}: {entry.kind} at {entry.condition}")
        cards.append(
            run_fidelity(
                entry,
                None if entry.test is None else tolerances.get(entry.test),
                aircraft,
                conditions[entry.condition],
                plan_path.parent,
                None if entry.log is None else flight_reference(entry, plan_path.parent),
            )
        )
        log.result(cards[-1])
    return tuple(cards)


def _run_check(check, evidence: ConditionEvidence, library: CriteriaLibrary) -> CheckResult:
    """One check at one condition: no Level on an unstable closed loop, else its kind's measure,
    judged at full scale when the plan states a similarity rule."""
    criterion = library.get(check.criterion)
    similarity = load_similarity(evidence.plan.similarity)
    if evidence.unstable is not None:
        return _not_computed(check, criterion, evidence.unstable, similarity)
    judge = _judge(criterion, similarity)
    measured = kind_of(check).measure(check, evidence, judge, criterion)
    return _verdict(check, criterion, measured, similarity)


def _verdict(
    check, criterion: Criterion, measured: Measured, similarity: Similarity = AS_FULL_SIZE
) -> CheckResult:
    """The check's result; ``measured.level`` is the Level of its values at full scale
    (``similarity``), chart points are given as computed and reported at full scale."""
    level, values, reason = measured.level, measured.values, measured.reason
    if level.level is None:
        reason = reason or level.reason
    passed = level.level is not None and level.level <= check.required_level
    if level.level is not None and not passed:
        reason = f"Level {level.level} where Level {check.required_level} is required"
    if level.level is not None and passed:
        reason = None
    return CheckResult(
        id=check.id,
        metric=check.metric,
        condition=check.condition,
        axis=kind_of(check).axis(check),
        criterion_id=criterion.id,
        criterion_title=criterion.title,
        required_level=check.required_level,
        gate=check.gate,
        values=values,
        values_full_scale=None if similarity.rule is None else similarity.full_scale(values),
        similarity=similarity.note(values),
        level=level.level,
        margin_pct=level.margin_pct,
        status=level.status,
        caveat=level.caveat,
        reason=reason,
        passed=passed,
        chart=chart_data(criterion),
        limits=limits_data(criterion, level.row),
        points=_full_scale_points(criterion, measured.points, similarity),
        detail=measured.detail,
        analytic=measured.analytic,
        identified=measured.identified,
    )


def _full_scale_points(criterion: Criterion, points: list, similarity: Similarity) -> list:
    """Chart points ``[x, y]`` at full scale."""
    if criterion.chart is None or not points:
        return points
    fx, fy = (similarity.factor(q) for q in (criterion.metric.x, criterion.metric.y))
    return [[x * fx, y * fy] for x, y in points]


def disturbance_levels_file() -> Path:
    """The bundled disturbance-level file."""
    return data_dir("requirements") / "disturbances.yaml"


def mhqrm_file() -> Path:
    """The bundled MHQRM matrix file."""
    return data_dir("requirements") / MHQRM_FILE
