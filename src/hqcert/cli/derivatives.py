"""``hqcert derivatives static|dynamic|interference``: derivative tables from load files.

Load files (DUST ``integral_loads`` ``.dat``, ``.csv``, ``.h5``) are given as files or
folders; their run descriptions come from a run-set YAML (``--run``, default ``run.yaml`` in
the folder of the first path). Exit codes: 0 done, 1 a rotor's throttle correction is not
shown within the collective tolerance (``interference``), 2 bad input or no result.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from hqcert.cli import options
from hqcert.errors import InputError

EXIT_OK, EXIT_FAILED_CHECK = 0, 1


def add_parser(sub) -> None:
    """Add the ``derivatives`` sub-command to the ``hqcert`` sub-parsers ``sub``."""
    cmd = sub.add_parser(
        "derivatives",
        help="derivative tables with uncertainty from aero-solver load histories",
        description="Static and dynamic derivatives and interference corrections, with "
        "confidence intervals, from load time histories (DUST integral_loads, CSV, HDF5).",
    )
    kinds = cmd.add_subparsers(dest="derivatives_kind", required=True)
    texts = {
        "static": "coefficient tables and static derivatives from α or β sweeps",
        "dynamic": "rate derivatives from forced oscillations, with the frequency study",
        "interference": "rotor-wake load offsets and per-rotor throttle corrections",
    }
    for name, text in texts.items():
        p = kinds.add_parser(name, help=text, description=text)
        p.add_argument("paths", nargs="+", help="load files or folders of load files")
        p.add_argument("--run", help="run-set YAML (default: run.yaml beside the first path)")
        p.add_argument("--json", action="store_true", help="print the results as JSON")
        p.add_argument(
            "--output",
            help="CSV table to write"
            + (" ({component} for several components)" if name == "static" else "")
            + (" (a folder for the interference tables)" if name == "interference" else ""),
        )
        p.add_argument("--svg", help="figure to write (SVG)")
        p.add_argument(
            "--confidence", type=options.probability, default=0.95, help="interval level"
        )
        if name in ("static", "dynamic"):
            p.add_argument("--surface", help="model surface name, for uncertainty paths")
            p.add_argument("--uncertainty", help="YAML of uncertainty-specification entries")
        if name == "static":
            p.add_argument("--variable", choices=["alpha", "beta"], help="swept angle")
            p.add_argument(
                "--seed-deg",
                type=options.finite,
                default=0.0,
                help="angle where the linear range starts growing and the "
                "derivatives are taken [deg]",
            )
            p.add_argument(
                "--include-unconverged",
                action="store_true",
                help="use runs whose convergence verdict failed",
            )
        if name == "dynamic":
            p.add_argument("--skip-cycles", type=options.integer(0), default=1)
            p.add_argument("--covariance", choices=["hac", "cycles"], default="hac")
            p.add_argument(
                "--significance",
                type=options.probability,
                default=0.01,
                help="family-wise level of the frequency/amplitude tests",
            )
        if name == "interference":
            p.add_argument(
                "--model", help="aircraft.yaml or folder (default: the bundled reference vehicle)"
            )
            p.add_argument(
                "--thrust-per-pct-n",
                type=options.positive,
                help="thrust–throttle slope [N/%%] (default: from the trimmed model)",
            )
            p.add_argument("--tolerance-pct", type=options.positive, default=5.0)


# ----------------------------------------------------------------------------- inputs
def _collect(args) -> list[tuple[Path, object]]:
    """(load file, RunDescription) pairs of the command's paths."""
    from hqcert.aerodata.run import load_run_set

    paths = [Path(p) for p in args.paths]
    for p in paths:
        if not p.exists():
            raise InputError("load file or folder not found", file=p)
    run_file = Path(args.run) if args.run else None
    if run_file is None:
        first = paths[0]
        run_file = (first if first.is_dir() else first.parent) / "run.yaml"
        if not run_file.is_file():
            raise InputError(
                "no run description: give --run or put run.yaml beside the loads", file=run_file
            )
    runs = load_run_set(run_file)
    pairs = []
    for p in paths:
        if p.is_dir():
            folder = p.resolve()
            linked = {(p / child.name).resolve() for child in p.iterdir()}  # symlinks followed
            inside = [
                (f, r)
                for f, r in runs.items()
                if f != Path("") and (f.parent == folder or f in linked)
            ]
            if not inside:
                raise InputError(f"the run set lists no file in {p}", file=run_file)
            for f, r in sorted(inside):
                if not f.is_file():
                    raise InputError(
                        f"listed load file {f.name!r} not found", file=run_file, field="runs.file"
                    )
                pairs.append((f, r))
            continue
        key = p.resolve()
        if key in runs:
            pairs.append((key, runs[key]))
        elif Path("") in runs and len(paths) == 1 and len(runs) == 1:
            pairs.append((key, runs[Path("")]))
        else:
            raise InputError(f"no run description for load file {p.name!r}", file=run_file)
    return pairs


def _histories(pairs):
    from hqcert.aerodata.loads import read_loads

    return [(read_loads(f), r) for f, r in pairs]


def _component(history, run) -> str:
    return run.component or ",".join(history.components) or "loads"


def _wrote(args, path) -> None:
    """Report a written file (on stderr with --json, so that stdout stays JSON)."""
    print(f"wrote {path}", file=sys.stderr if args.json else sys.stdout)


def _write_svg(args, path, text: str) -> None:
    from hqcert.atomic import write_text_atomic

    write_text_atomic(path, text)
    _wrote(args, path)


def _fmt(value, digits: int = 4) -> str:
    return "—" if value is None else f"{value:.{digits}g}"


# ----------------------------------------------------------------------------- static
def _run_static(args) -> int:
    from hqcert.aerodata.static import static_derivatives
    from hqcert.aerodata.steady import steady_loads
    from hqcert.aerodata.tables import (
        uncertainty_parameters,
        write_coefficient_table,
        write_uncertainty_parameters,
    )
    from hqcert.atomic import fill, unique_safe_names

    items = _histories(_collect(args))
    groups: dict[str, list] = {}
    for history, run in items:
        if run.is_oscillation:
            raise InputError(
                "a static sweep needs steady runs; this one oscillates",
                file=history.source,
                field="motion.kind",
            )
        steady = steady_loads(history, run, confidence=args.confidence)
        groups.setdefault(_component(history, run), []).append(steady)
    if len(groups) > 1 and args.output and "{component}" not in args.output:
        raise InputError("with several components, --output must contain {component}")
    unique_safe_names(groups, "component")  # two components must not share a file
    results = {
        name: static_derivatives(
            points,
            variable=args.variable,
            seed_deg=args.seed_deg,
            confidence=args.confidence,
            include_unconverged=args.include_unconverged,
        )
        for name, points in groups.items()
    }
    if args.json:
        print(
            json.dumps(
                {
                    "kind": "static",
                    "runs": {n: [p.to_dict() for p in pts] for n, pts in groups.items()},
                    "results": {n: r.to_dict() for n, r in results.items()},
                },
                indent=2,
            )
        )
    else:
        for name, result in results.items():
            _print_static(name, result, groups[name])
    entries = []
    for name, result in results.items():
        if args.output:
            path = write_coefficient_table(fill(args.output, "component", name), result)
            _wrote(args, path)
        if args.svg:
            from hqcert.report.aero_figures import coefficient_svg

            _write_svg(args, fill(args.svg, "component", name), coefficient_svg(result))
        entries += uncertainty_parameters(static=result, surface=args.surface or name)
    if args.uncertainty:
        path = write_uncertainty_parameters(args.uncertainty, entries)
        _wrote(args, path)
    return EXIT_OK


def _print_static(name, result, points) -> None:
    v = result.variable
    symbol = "alpha" if v == "alpha" else "beta"
    print(f"{name}: {len(points)} runs, {symbol} sweep; {result.confidence:.0%} intervals")
    by_angle = {round(p.alpha_deg if v == "alpha" else p.beta_deg, 9): p for p in points}
    cols = result.coefficients
    print(
        f"  {symbol + '_deg':>9s} "
        + " ".join(f"{c:>19s}" for c in cols)
        + "  window_s     spikes converged"
    )
    for i, a in enumerate(result.angle_deg):
        p = by_angle[round(a, 9)]
        values = " ".join(f"{result.table[c][i]:9.5f} ±{result.table_std[c][i]:8.2g}" for c in cols)
        print(
            f"  {a:9.3g} {values}  {p.window_start_s:5.2f}-{p.window_end_s:<5.2f} "
            f"{p.n_spikes:6d} {'yes' if p.converged else 'no'}"
        )
    for source, angle, reason in result.excluded:
        print(f"  set aside {Path(source).name} ({angle:g} deg): {reason}")
    for d in result.derivatives.values():
        print(
            f"  {d.name:20s} {d.value_per_rad:9.4f} /rad  [{d.ci_low_per_rad:.4f}, "
            f"{d.ci_high_per_rad:.4f}]  at {d.at_deg:g} deg, {d.n_points} points, "
            f"dof {d.dof}"
        )
    lo, hi = result.linear_range_deg
    print(f"  linear range {lo:g} … {hi:g} deg")
    for label, stall in (("stall", result.stall), ("negative stall", result.stall_negative)):
        if stall.detected:
            print(
                f"  {label} at {stall.angle_deg:g} deg ({cols[0]} = "
                f"{stall.coefficient_max:.4f} ± {stall.coefficient_max_std:.2g})"
            )
        else:
            print(f"  {label}: {stall.reason}")
    if result.zero_lift_deg is not None:
        print(f"  zero lift at {result.zero_lift_deg:.3f} ± {result.zero_lift_std_deg:.2g} deg")


# ----------------------------------------------------------------------------- dynamic
def _run_dynamic(args) -> int:
    from hqcert.aerodata.dynamic import dynamic_derivatives, separated_derivatives
    from hqcert.aerodata.frequency_study import frequency_study
    from hqcert.aerodata.oscillation import oscillation_data
    from hqcert.aerodata.tables import (
        derivative_rows,
        uncertainty_parameters,
        write_derivative_table,
        write_uncertainty_parameters,
    )

    items = _histories(_collect(args))
    cases = [oscillation_data(h, r, skip_cycles=args.skip_cycles) for h, r in items]
    results = [
        dynamic_derivatives(c, confidence=args.confidence, covariance=args.covariance)
        for c in cases
    ]
    groups: dict = {}
    for case in cases:
        key = (round(case.run.alpha0_deg, 6), round(case.run.reduced_frequency, 4))
        groups.setdefault(key, []).append(case)
    separated = [
        separated_derivatives(g, confidence=args.confidence, covariance=args.covariance)
        for g in groups.values()
        if {c.run.motion.kind for c in g} == {"pitch", "plunge"}
    ]
    pitch = [r for r in results if r.motion == "pitch"]
    studies = []
    for alpha0 in sorted({round(r.alpha0_deg, 6) for r in pitch}):
        members = [r for r in pitch if round(r.alpha0_deg, 6) == alpha0]
        studies.append(
            frequency_study(members, significance=args.significance, confidence=args.confidence)
        )
    if args.json:
        print(
            json.dumps(
                {
                    "kind": "dynamic",
                    "runs": [r.to_dict() for r in results],
                    "separated": [r.to_dict() for r in separated],
                    "studies": [s.to_dict() for s in studies],
                },
                indent=2,
            )
        )
    else:
        _print_dynamic(results, separated, studies, args.significance)
    rows = []
    for r in (*results, *separated):
        source = ",".join(Path(s).name for s in r.sources)
        for method in ("hysteresis", "regression"):
            found = list(getattr(r, method).values())
            rows += derivative_rows(
                found, surface=args.surface, source=f"{source} (k = {r.reduced_frequency:.4f})"
            )
    recommended = [
        d.recommended
        for s in studies
        for d in s.derivatives.values()
        if d.recommended is not None and d.method == "regression"
    ]
    for s in studies:
        rows += derivative_rows(
            [
                d.recommended
                for d in s.derivatives.values()
                if d.recommended is not None and d.method == "regression"
            ],
            surface=args.surface,
            source="frequency study",
        )
    estimates, skipped = _model_values(results, separated, studies, recommended)
    if args.output:
        path = write_derivative_table(args.output, rows)
        _wrote(args, path)
    if args.uncertainty:
        if not args.surface:
            raise InputError("--uncertainty needs --surface (the model surface name)")
        for name in skipped:
            print(
                f"not written to {args.uncertainty}: {name} depends on the reduced frequency "
                "or amplitude (see the study)"
            )
        path = write_uncertainty_parameters(
            args.uncertainty, uncertainty_parameters(derivatives=estimates, surface=args.surface)
        )
        _wrote(args, path)
    if args.svg:
        from hqcert.report.aero_figures import frequency_study_svg, hysteresis_svg

        several = studies and len({round(r.reduced_frequency, 4) for r in pitch}) > 1
        figure = frequency_study_svg(studies[0]) if several else hysteresis_svg(results)
        _write_svg(args, args.svg, figure)
    return EXIT_OK


def _model_values(results, separated, studies, recommended):
    """Rate derivatives fit for the model's constant-derivative fields, and the names left
    out because they depend on the reduced frequency or amplitude."""
    dependent = {
        d.name.split("_")[0]
        for s in studies
        for d in s.derivatives.values()
        if d.method == "regression"
        and (d.frequency_dependent or d.amplitude_dependent)
        and "_alpha_per_rad" not in d.name
    }
    if separated:
        candidates = [e for r in separated for e in r.regression.values()]
    elif recommended:
        candidates = recommended
    elif len(results) == 1:
        candidates = list(results[0].regression.values())
    else:
        candidates = []
    kept, skipped = [], []
    for e in candidates:
        if "_alpha_per_rad" in e.name:
            continue
        (skipped if e.name.split("_")[0] in dependent else kept).append(e)
    return kept, sorted({e.name for e in skipped})


def _print_estimates(estimates) -> None:
    for e in estimates:
        interval = f"[{e.ci_low:.4f}, {e.ci_high:.4f}]" if e.ci_low is not None else f"({e.reason})"
        print(f"    {e.name:22s} {_fmt(e.value, 5):>9s} {interval}")


def _print_dynamic(results, separated, studies, significance: float) -> None:
    for r in results:
        print(
            f"{Path(r.sources[0]).name}: {r.motion} α0 = {r.alpha0_deg:g} deg, "
            f"α_A = {r.amplitude_deg:.3g} deg, f = {r.frequency_hz:g} Hz, "
            f"k = {r.reduced_frequency:.4f}; {r.n_cycles} cycles, {r.n_spikes} spike samples"
        )
        print(f"  single-point hysteresis ({r.confidence:.0%}):")
        _print_estimates(r.hysteresis.values())
        print("  regression:")
        _print_estimates(r.regression.values())
    for r in separated:
        print(f"pitch + plunge at α0 = {r.alpha0_deg:g} deg, k = {r.reduced_frequency:.4f}:")
        _print_estimates(r.regression.values())
    for s in studies:
        print(f"frequency/amplitude study at α0 = {s.alpha0_deg:g} deg:")
        for d in s.derivatives.values():
            print(f"  {d.verdict}")
        for c, fit in s.lag_fits.items():
            print(
                f"  lag model {c}: τ̂ = {fit.tau.value:.3g} [{fit.tau.ci_low:.3g}, "
                f"{fit.tau.ci_high:.3g}], {c}_alpha = {fit.static_slope.value:.4g} "
                f"[{fit.static_slope.ci_low:.4g}, {fit.static_slope.ci_high:.4g}], {c}_q = "
                f"{fit.rate_derivative.value:.4g} [{fit.rate_derivative.ci_low:.4g}, "
                f"{fit.rate_derivative.ci_high:.4g}], fit p = {fit.p_value:.2g}"
            )
            if fit.p_value < significance:
                print(
                    f"  WARNING lag model {c}: rejected by its own χ² test (p = "
                    f"{fit.p_value:.2g} < {significance:g}); the lag does not explain the "
                    "frequency dependence and its parameters are not estimates"
                )
        print(f"  verdict: {s.verdict.split(':')[0]}")


# ----------------------------------------------------------------------------- interference
_TAIL = {"tail", "horizontal_tail", "htail"}
_WING = {"wing", "wing_fuselage", "fuselage"}


def _thrust_slope(aircraft, speed_m_s: float):
    """dT/dthrottle per rotor [N/%] at the isolated (no-interference) trim: throttle =
    100 ω/ω_max and T ∝ ω², so dT/dthrottle = 2 T/ω · ω_max/100."""
    import numpy as np

    from hqcert.dynamics.trim import TrimCondition, trim

    result = trim(aircraft, TrimCondition(speed_m_s=speed_m_s, interference=False))
    omega_max = np.array([r.kind.motor.omega_max_rad_s for r in aircraft.lift_rotors])
    return 2.0 * result.rotor_thrust_n / result.rotor_omega_rad_s * omega_max / 100.0


def _run_interference(args) -> int:
    from hqcert.aerodata.interference import interference_corrections
    from hqcert.aerodata.steady import steady_loads
    from hqcert.aerodata.tables import write_interference_tables
    from hqcert.model.load import load_model
    from hqcert.resources import data_dir

    aircraft = load_model(Path(args.model) if args.model else data_dir("models") / "polimi-evtol")
    names = [r.name for r in aircraft.spec.lift_rotors]
    if aircraft.mixer_table is not None:
        allocation = aircraft.mixer_table[:, [0, 2]]
    else:
        allocation = None
    positions = [r.position_m[:2] for r in aircraft.lift_rotors]
    conditions: dict = {}
    for history, run in _histories(_collect(args)):
        if run.configuration is None or run.component is None:
            raise InputError(
                "interference runs need 'component' and 'configuration'",
                file=history.source,
                field="component",
            )
        component = run.component
        if component not in _TAIL | _WING | set(names):
            raise InputError(
                f"component {component!r} is neither tail, wing nor a rotor of the model "
                f"({', '.join(names)})",
                file=history.source,
                field="component",
            )
        steady = steady_loads(history, run, confidence=args.confidence)
        key = (round(steady.alpha_deg, 6), round(run.speed_m_s, 6))
        slot = conditions.setdefault(key, {}).setdefault(component, {})
        if run.configuration in slot:
            raise InputError(
                f"two {run.configuration} runs of {component!r} at α = "
                f"{key[0]:g} deg, U = {key[1]:g} m/s",
                file=history.source,
            )
        slot[run.configuration] = steady
    results = []
    for (alpha, speed), found in sorted(conditions.items()):
        pairs = {}
        for component, slot in found.items():
            if set(slot) != {"with_rotors", "without_rotors"}:
                missing = {"with_rotors", "without_rotors"} - set(slot)
                raise InputError(
                    f"{component!r} at α = {alpha:g} deg, U = {speed:g} m/s has "
                    f"no {', '.join(sorted(missing))} run"
                )
            pairs[component] = (slot["with_rotors"], slot["without_rotors"])
        slope = args.thrust_per_pct_n if args.thrust_per_pct_n else _thrust_slope(aircraft, speed)
        results.append(
            interference_corrections(
                rotor_names=names,
                thrust_per_pct_n=slope,
                tail=next((v for k, v in pairs.items() if k in _TAIL), None),
                wing=next((v for k, v in pairs.items() if k in _WING), None),
                rotors={k: v for k, v in pairs.items() if k in names},
                allocation=allocation,
                rotor_position_m=positions,
                tolerance_pct=args.tolerance_pct,
                confidence=args.confidence,
            )
        )
    if args.json:
        print(
            json.dumps(
                {
                    "kind": "interference",
                    "model": aircraft.name,
                    "results": [r.to_dict() for r in results],
                },
                indent=2,
            )
        )
    else:
        for r in results:
            _print_interference(r)
    if args.output:
        for path in write_interference_tables(args.output, results, names):
            _wrote(args, path)
    if args.svg:
        from hqcert.report.aero_figures import throttle_corrections_svg

        _write_svg(args, args.svg, throttle_corrections_svg(results))
    return EXIT_OK if all(r.passed for r in results) else EXIT_FAILED_CHECK


def _print_interference(r) -> None:
    print(
        f"interference at α = {r.alpha_deg:g} deg, U = {r.speed_m_s:g} m/s "
        f"({r.confidence:.0%} intervals):"
    )
    for offset in (
        r.tail_delta_lift_n,
        r.tail_delta_moment_nm,
        r.wing_delta_lift_n,
        r.wing_delta_moment_nm,
        *r.rotor_delta_thrust.values(),
    ):
        if offset is not None:
            print(
                f"  {offset.name:24s} {offset.value:+8.4f} {offset.unit:4s} "
                f"[{offset.ci_low:+.4f}, {offset.ci_high:+.4f}]"
            )
    print(
        f"  {'rotor':6s} {'dT_req_n':>9s} {'tail':>7s} {'wing':>7s} {'rotor':>7s} "
        f"{'N/%':>6s} {'throttle_%':>10s} {'interval_%':>17s} verdict"
    )
    for c in r.corrections:
        parts = c.contributions_n
        print(
            f"  {c.rotor:6s} {c.required_delta_thrust_n:+9.4f} {parts['tail']:+7.3f} "
            f"{parts['wing']:+7.3f} {parts['rotor']:+7.3f} {c.thrust_per_pct_n:6.3f} "
            f"{c.throttle_correction_pct:+10.2f} [{c.ci_low_pct:+6.2f}, {c.ci_high_pct:+6.2f}]"
            f" {c.verdict}"
        )
    print(f"  {r.verdict}")


def _check_outputs(args) -> None:
    """Refuse unwritable output locations before reading any load file."""
    from hqcert.atomic import check_output_file, check_output_folder

    if args.output and args.derivatives_kind == "interference":
        check_output_folder(args.output)
    elif args.output:
        check_output_file(args.output.replace("{component}", "component"))
    if args.svg:
        check_output_file(args.svg.replace("{component}", "component"))
    if getattr(args, "uncertainty", None):
        check_output_file(args.uncertainty)


def run(args) -> int:
    """Run ``hqcert derivatives <kind>``; returns the exit code."""
    _check_outputs(args)
    return {
        "static": _run_static,
        "dynamic": _run_dynamic,
        "interference": _run_interference,
    }[args.derivatives_kind](args)
