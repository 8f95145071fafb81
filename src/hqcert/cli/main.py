"""The ``hqcert`` command line.

Exit codes: 0 success (every gated check passed), 1 a gated check failed, 2 bad input or a run
that cannot produce a result, 3 an internal error (a defect of hqcert, never a verdict on the
aircraft), 130 interrupted (Ctrl-C or SIGTERM). Errors print one line; ``--debug`` shows the
traceback.
"""

from __future__ import annotations

import argparse
import json
import math
import signal
import sys
from pathlib import Path

from hqcert import __version__
from hqcert.atomic import all_or_nothing, check_output_file, check_output_folder, safe_name
from hqcert.axes import DEFAULT_BAND_RAD_S
from hqcert.cli import options
from hqcert.errors import AnalysisError, InputError, token
from hqcert.reading import allowed_roots
from hqcert.validation import PADE_ORDER_RANGE, SAMPLE_COUNT_RANGE

EXIT_OK, EXIT_FAILED_CHECK, EXIT_BAD_INPUT, EXIT_INTERNAL, EXIT_INTERRUPTED = 0, 1, 2, 3, 130


def _numbers(text: str) -> list[float]:
    try:
        values = [float(v) for v in text.replace(",", " ").split()]
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected numbers separated by commas or spaces, got {token(text)}"
        ) from None
    if not values or not all(math.isfinite(v) for v in values):
        raise argparse.ArgumentTypeError(f"expected finite numbers, got {token(text)}")
    return values


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors (exit 2): the usage text is what ``--help`` is for."""

    def error(self, message: str):
        self.exit(EXIT_BAD_INPUT, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="hqcert", description=("Handling-qualities certification evidence for eVTOL aircraft.")
    )
    parser.add_argument("--version", action="version", version=f"hqcert {__version__}")
    parser.add_argument("--debug", action="store_true", help="show tracebacks on errors")
    parser.add_argument(
        "--allow-path",
        action="append",
        default=[],
        metavar="DIR",
        help="also allow file references of plans into DIR (default: only the plan's and the "
        "model's folders); repeatable",
    )
    sub = parser.add_subparsers(dest="command", required=True)

    assess = sub.add_parser("assess", help="run an assessment plan and write the report")
    assess.add_argument("plan", nargs="?", help="plan file (default: the bundled example)")
    assess.add_argument("--output", "-o", help="output folder (default: reports/<plan name>)")
    assess.add_argument(
        "--criteria",
        action="append",
        default=[],
        metavar="FILE",
        help="criteria file read after the bundled ones and the plan's (repeatable): a known "
        "criterion id is replaced, a new one added",
    )
    assess.add_argument(
        "--tolerances",
        action="append",
        default=[],
        metavar="FILE",
        help="CS-FSTD(H) tolerance file read after the bundled one and the plan's (repeatable)",
    )
    assess.add_argument(
        "--mhqrm-table",
        action="append",
        default=[],
        metavar="FILE",
        help="MHQRM table file read after the bundled one and the plan's (repeatable)",
    )
    mc = assess.add_argument_group("Monte Carlo (needs an uncertainty specification in the plan)")
    mc.add_argument(
        "--samples",
        type=options.integer(*SAMPLE_COUNT_RANGE),
        help="number of samples (overrides the plan)",
    )
    mc.add_argument("--seed", type=options.integer(0), help="random seed (overrides the plan)")
    mc.add_argument(
        "--executor",
        choices=["serial", "process", "dask"],
        default="serial",
        help="where batches run (the numbers do not depend on it; default serial)",
    )
    mc.add_argument("--scheduler", help="Dask scheduler address (default: a local cluster)")
    mc.add_argument(
        "--workers", type=options.integer(1), help="local worker processes (default: CPU count)"
    )
    mc.add_argument(
        "--resume",
        metavar="FOLDER",
        help="save each batch in FOLDER and reuse the batches saved there by an earlier run",
    )
    mc.add_argument(
        "--batch-size",
        type=options.integer(1, 1_000_000),
        metavar="N",
        help="samples per batch (default: a tenth of a study of 100 samples or more)",
    )
    assess.add_argument(
        "--quiet",
        action="store_true",
        help="say nothing on stderr while running (no stage lines, results or progress bars)",
    )

    schema = sub.add_parser("schema", help="print a JSON Schema")
    schema.add_argument("kind", choices=["model", "plan", "linear"])

    modes = sub.add_parser("modes", help="eigenvalues of a linear model or of an aircraft at hover")
    modes.add_argument("file", help="linear-model file (.yaml, .mat) or aircraft.yaml / folder")
    modes.add_argument(
        "--pade-order",
        type=options.integer(*PADE_ORDER_RANGE),
        default=3,
        help="Padé order closing internal delays (default 3)",
    )
    modes.add_argument("--json", action="store_true")

    for name, text in (
        ("trim", "trim the aircraft at a flight condition"),
        ("linearize", "linearise the aircraft at a trimmed flight condition"),
    ):
        cmd = sub.add_parser(name, help=text)
        cmd.add_argument("model", help="aircraft.yaml or its folder")
        cmd.add_argument(
            "--speed-m-s",
            type=options.non_negative,
            nargs="+" if name == "linearize" else None,
            default=[0.0] if name == "linearize" else 0.0,
            help="airspeed [m/s]" + (" (several: a speed schedule)" if name == "linearize" else ""),
        )
        cmd.add_argument(
            "--interference",
            choices=["on", "off"],
            help="rotor-wake interference (default: as the model file says)",
        )
        cmd.add_argument("--flight-path-deg", type=options.inclination_deg, default=0.0)
        cmd.add_argument("--turn-rate-deg-s", type=options.finite, default=0.0)
        cmd.add_argument("--altitude-m", type=options.altitude_m, default=0.0)
        cmd.add_argument(
            "--pitch-deg",
            type=options.inclination_deg,
            help="prescribed pitch attitude in forward flight (pusher solved)",
        )
        cmd.add_argument(
            "--lift-rotors",
            choices=["auto", "powered", "stopped"],
            default="auto",
            help="lift rotors turning, or stopped (wing-borne); auto: powered when that trims",
        )
        if name == "trim":
            cmd.add_argument("--json", action="store_true")
        else:
            cmd.add_argument(
                "--out",
                required=True,
                help="linear-model file (.yaml or .mat); with several speeds it "
                "must contain {speed}",
            )
            cmd.add_argument(
                "--kind",
                choices=["closed_loop", "bare_airframe", "actuators"],
                default="closed_loop",
            )

    cor = sub.add_parser("corridor", help="transition corridor: pitch range that trims per speed")
    cor.add_argument("model", help="aircraft.yaml or its folder")
    cor.add_argument(
        "--speed-m-s",
        type=options.non_negative,
        nargs="+",
        default=[0.0, 4.0, 8.0, 12.0, 14.0, 16.0, 20.0],
    )
    cor.add_argument("--plot", help="write the corridor plot (.png, .svg or .pdf)")
    cor.add_argument("--json", action="store_true")

    fid = sub.add_parser("fidelity", help="CS-FSTD(H) fidelity tests of a plan or one data file")
    fid.add_argument(
        "plan",
        nargs="?",
        help="plan file (default: the bundled example), or a reference data file "
        "(snapshot .yaml, time-history .csv/.mat) with --test",
    )
    fid.add_argument("--test", help="with a data file: the CS-FSTD(H) test id (e.g. 2.b.1)")
    fid.add_argument("--model", help="with a data file: aircraft model (default: the example's)")
    fid.add_argument(
        "--speed-m-s",
        type=options.non_negative,
        default=0.0,
        help="with a data file: trim airspeed [m/s]",
    )
    fid.add_argument(
        "--interference",
        choices=["on", "off"],
        help="with a data file: model configuration under test",
    )
    fid.add_argument(
        "--signals",
        nargs="+",
        default=["q", "theta"],
        help="with a time history: compared model signals",
    )
    fid.add_argument("--input", default="d_lon", help="with a time history: the stepped input")
    fid.add_argument("--amplitude-pct", type=options.finite, default=20.0)
    fid.add_argument("--start-s", type=options.non_negative, default=1.0)
    fid.add_argument("--duration-s", type=options.positive, default=5.0)
    fid.add_argument("--json", action="store_true")

    bw = sub.add_parser("bandwidth", help="ADS-33E bandwidth and phase delay")
    bw.add_argument(
        "file", nargs="?", help="linear-model file or aircraft (instead of --num/--den)"
    )
    bw.add_argument("--num", type=_numbers, help="numerator coefficients, highest power first")
    bw.add_argument("--den", type=_numbers, help="denominator coefficients, highest power first")
    bw.add_argument("--delay", type=options.non_negative, default=0.0, help="pure time delay [s]")
    bw.add_argument(
        "--response-type",
        choices=["rate", "acah"],
        help="default: an aircraft's attitude channel takes its control law's type, else rate",
    )
    bw.add_argument(
        "--pade-order",
        type=options.integer(*PADE_ORDER_RANGE),
        default=3,
        help="Padé order of the delays in the stability check",
    )
    bw.add_argument("--input", help="input name (with a model file)")
    bw.add_argument("--output", help="output name (with a model file)")
    bw.add_argument(
        "--integrate",
        action="store_true",
        help="the output is a rate: integrate it to the attitude (×1/s)",
    )
    bw.add_argument(
        "--band",
        type=options.positive,
        nargs=2,
        metavar=("LO", "HI"),
        default=DEFAULT_BAND_RAD_S,
        help="search band [rad/s]",
    )
    bw.add_argument("--phase-delay-method", choices=["two_point", "fit"], default="two_point")
    bw.add_argument("--json", action="store_true")
    from hqcert.cli import derivatives, identify

    derivatives.add_parser(sub)
    identify.add_parser(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point of the console script; returns the exit code.

    Bad input (:class:`~hqcert.errors.InputError`, :class:`~hqcert.errors.AnalysisError`, an
    unreadable or unwritable file) gives one line and 2; anything unexpected gives one
    "internal error" line with the ``--debug`` hint and 3, never 1 (which means a gated check
    failed); Ctrl-C or SIGTERM give one line and 130.
    """
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # usage errors (one line, 2), --help and --version (0)
        return exc.code if isinstance(exc.code, int) else EXIT_BAD_INPUT
    previous = _terminate_as_interrupt()
    try:
        from hqcert.validation import source_date

        source_date()  # a malformed SOURCE_DATE_EPOCH is refused before any work
        with all_or_nothing(), allowed_roots(*args.allow_path):  # files appear together or not
            if args.command == "derivatives":
                from hqcert.cli import derivatives

                return derivatives.run(args)
            if args.command == "identify":
                from hqcert.cli import identify

                return identify.run(args)
            return _COMMANDS[args.command](args)
    except BrokenPipeError:  # output piped into a reader that stopped early
        sys.stderr.close()
        return EXIT_OK
    except KeyboardInterrupt:
        if args.debug:
            raise
        _error(_interrupted_line(args))
        return EXIT_INTERRUPTED
    except (InputError, AnalysisError) as exc:
        if args.debug:
            raise
        _error(f"error: {exc}")
        return EXIT_BAD_INPUT
    except OSError as exc:
        if args.debug:
            raise
        _error(f"error: {_os_error_line(exc)}")
        return EXIT_BAD_INPUT
    except Exception as exc:  # every other error is a defect of hqcert, reported as one
        if args.debug:
            raise
        first = (str(exc).splitlines() or [""])[0][:200]
        _error(
            f"internal error: {type(exc).__name__}: {first} "
            "(this is a defect of hqcert, not a check result; rerun with --debug for the "
            "traceback)"
        )
        return EXIT_INTERNAL
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)


def _error(line: str) -> None:
    print(f"hqcert: {line}", file=sys.stderr)


def _os_error_line(exc: OSError) -> str:
    """``cannot write out/x.csv: Permission denied`` from an OSError."""
    reason = exc.strerror or type(exc).__name__
    return f"{exc.filename}: {reason}" if exc.filename else reason


def _interrupted_line(args) -> str:
    """The one line printed on Ctrl-C: nothing was written; where finished batches are kept."""
    store = getattr(args, "resume", None)
    if store:
        return (
            f"interrupted; no report written; the finished Monte Carlo batches are kept: "
            f"rerun with --resume {store} to continue"
        )
    if getattr(args, "command", None) == "assess":
        return (
            "interrupted; no output written (with --resume FOLDER a rerun continues from the "
            "finished Monte Carlo batches)"
        )
    return "interrupted; no output written"


def _terminate_as_interrupt():
    """Handle SIGTERM as Ctrl-C (same message, exit 130, outputs untouched); the old handler."""

    def _raise(signum, frame):
        raise KeyboardInterrupt

    try:
        return signal.signal(signal.SIGTERM, _raise)
    except ValueError:  # not the main thread: leave signals alone
        return None


def _cmd_assess(args) -> int:
    from hqcert.assess.log import RunLog
    from hqcert.assess.run import run_assessment
    from hqcert.assess.uncertainty import RunOptions
    from hqcert.report.write import write_outputs
    from hqcert.resources import example_plan

    plan_path = Path(args.plan) if args.plan else example_plan()
    check_output_folder(args.output or "reports")  # before the analysis, not after it
    if args.resume:
        from hqcert.uncertainty.store import open_store

        open_store(args.resume)  # a file, or a folder that is not a store: refused now
    options = RunOptions(
        executor=args.executor,
        scheduler=args.scheduler,
        workers=args.workers,
        store=None if args.resume is None else Path(args.resume),
        log=RunLog(enabled=not args.quiet),
    )
    results = run_assessment(
        plan_path,
        samples=args.samples,
        seed=args.seed,
        options=options,
        criteria=tuple(args.criteria),
        tolerances=tuple(args.tolerances),
        mhqrm_tables=tuple(args.mhqrm_table),
        batch_size=args.batch_size,
    )
    out_dir = Path(args.output or Path("reports") / safe_name(results.plan_name, "plan name"))
    options.log.stage(f"write the report to {out_dir}")
    written = write_outputs(results, out_dir)
    options.log.stage("done")
    for item in (*results.checks, *results.fidelity):
        print(item.summary_line())
    for path in written:
        print(f"wrote {path}")
    verdict = results.verdict
    for line in (verdict.headline, *verdict.lines):
        print(line)
    return EXIT_OK if verdict.passed else EXIT_FAILED_CHECK


def _fidelity_of_data(args, data_path: Path):
    """One fidelity test card of a reference data file (``hqcert fidelity DATA --test ID``)."""
    import pydantic

    from hqcert.assess.plan import FidelityEntry, FlightCondition
    from hqcert.fidelity.cards import run_fidelity
    from hqcert.fidelity.tolerances import load_tolerances
    from hqcert.model.files import validation_error_to_input_error
    from hqcert.model.load import load_model
    from hqcert.resources import data_dir

    kind = "snapshot" if data_path.suffix in (".yaml", ".yml") else "time_history"
    fields = dict(
        id=data_path.stem,
        test=args.test,
        condition="data",
        kind=kind,
        reference=str(data_path.resolve()),
        interference=None if args.interference is None else args.interference == "on",
        signals=tuple(args.signals) if kind == "time_history" else (),
        input={
            "name": args.input,
            "amplitude_pct": args.amplitude_pct,
            "start_s": args.start_s,
            "duration_s": args.duration_s,
        }
        if kind == "time_history"
        else None,
    )
    try:
        entry = FidelityEntry(**fields)
    except pydantic.ValidationError as exc:
        raise validation_error_to_input_error(exc, "command line") from None
    condition = FlightCondition(name="data", speed_m_s=args.speed_m_s)
    model = Path(args.model) if args.model else data_dir("models") / "polimi-evtol"
    return run_fidelity(
        entry, load_tolerances().get(args.test), load_model(model), condition, Path.cwd()
    )


def _cmd_fidelity(args) -> int:
    from hqcert.assess.plan import load_plan
    from hqcert.assess.run import run_plan_fidelity
    from hqcert.fidelity.tolerances import load_tolerances
    from hqcert.model.load import load_model
    from hqcert.resources import example_plan

    plan_path = Path(args.plan) if args.plan else example_plan()
    if args.test is not None:
        results = (_fidelity_of_data(args, plan_path),)
    else:
        plan, model_path = load_plan(plan_path)
        if not plan.fidelity:
            raise InputError("the plan has no fidelity entries", file=plan_path, field="fidelity")
        results = run_plan_fidelity(plan, plan_path, load_model(model_path), load_tolerances())
    if args.json:
        print(json.dumps([r.to_dict() for r in results], indent=2))
    else:
        for result in results:
            print(result.summary_line())
            for check in result.checks:
                where = "" if check.worst_time_s is None else f" at {check.worst_time_s:.2f} s"
                print(
                    f"    {'ok  ' if check.passed else 'FAIL'} {check.signal:18s} "
                    f"{check.worst_excursion:+9.3g} {check.unit:6s} band ±{check.band:.3g}"
                    f"{where}  [{check.quantity}: {check.rule}]"
                )
    failed = [r.id for r in results if r.gate and not r.passed]
    return EXIT_FAILED_CHECK if failed else EXIT_OK


def _cmd_schema(args) -> int:
    if args.kind == "model":
        from hqcert.model.aircraft import AircraftFile as schema
    elif args.kind == "plan":
        from hqcert.assess.plan import Plan as schema
    else:
        from hqcert.model.linear_io import LinearModelFile as schema
    print(json.dumps(schema.model_json_schema(), indent=2))
    return EXIT_OK


def _load_linear_or_aircraft(path: str):
    """A linear-model file as is; an aircraft model as its closed-loop hover linear model."""
    return _load_model(path)[0]


def _load_model(path: str):
    """The linear model of a file and the aircraft (None for a linear-model file)."""
    from hqcert.dynamics.linearize import linearize_closed_loop
    from hqcert.dynamics.trim import TrimCondition, trim
    from hqcert.model.files import read_yaml
    from hqcert.model.linear_io import load_linear
    from hqcert.model.load import load_model

    file = Path(path)
    if file.is_dir() or (
        file.suffix in (".yaml", ".yml")
        and isinstance(data := read_yaml(file), dict)
        and "lift_rotors" in data
    ):
        aircraft = load_model(file)
        return linearize_closed_loop(aircraft, trim(aircraft, TrimCondition())), aircraft
    return load_linear(file), None


def _cmd_modes(args) -> int:
    from hqcert.metrics.modes import modes, modes_table

    result = modes(_load_linear_or_aircraft(args.file), pade_order=args.pade_order)
    if args.json:
        print(json.dumps([m.to_dict() for m in result], indent=2))
    else:
        print(modes_table(result))
    return EXIT_OK


def _cmd_bandwidth(args) -> int:
    import control
    import numpy as np

    from hqcert.axes import axis_of_channel, response_type
    from hqcert.metrics.analytic import closed_loop_bandwidth
    from hqcert.metrics.batch import closed_loop_poles

    if not args.band[0] < args.band[1]:
        raise InputError(f"--band LO HI needs LO < HI, got {args.band[0]:g} {args.band[1]:g}")
    kind = args.response_type
    if args.file is not None:
        if args.num is not None or args.den is not None:
            raise InputError("give either a model file or --num/--den, not both")
        if not (args.input and args.output):
            raise InputError("a model file needs --input and --output")
        linear, aircraft = _load_model(args.file)
        response = linear.siso_response(args.output, args.input)
        poles = closed_loop_poles(linear, args.pade_order)
        axis = axis_of_channel(args.output, args.input)
        if kind is None and aircraft is not None and axis is not None and not args.integrate:
            kind = response_type(aircraft.spec.control_laws, axis)
    else:
        if args.num is None or args.den is None:
            raise InputError("give --num and --den (or a model file with --input/--output)")
        if not any(args.den):
            raise InputError("--den must have a non-zero coefficient")
        num_degree = len(np.trim_zeros(np.asarray(args.num), "f")) - 1
        den_degree = len(np.trim_zeros(np.asarray(args.den), "f")) - 1
        if num_degree > den_degree:
            raise InputError(
                f"improper transfer function: --num of degree {num_degree} over --den of "
                f"degree {den_degree}"
            )
        response = control.tf(args.num, args.den)
        poles = control.poles(response)
    result = closed_loop_bandwidth(
        response,
        poles,
        response_type=kind or "rate",
        delay_s=args.delay,
        integrate=args.integrate,
        band_rad_s=tuple(args.band),
        phase_delay_method=args.phase_delay_method,
    )
    if args.json:
        keys = (
            "omega_bw_rad_s",
            "omega_bw_phase_rad_s",
            "omega_bw_gain_rad_s",
            "omega_180_rad_s",
            "tau_p_s",
            "limited_by",
            "reason",
        )
        full = result.to_dict()
        print(
            json.dumps(
                {k: full[k] for k in keys} | {k: v for k, v in full.items() if k not in keys},
                indent=2,
            )
        )
    else:
        for key, value in result.to_dict().items():
            print(f"{key:22s} {value if value is not None else '—'}")
    return EXIT_OK


def _trim_condition(args, speed_m_s: float):
    from hqcert.dynamics.trim import TrimCondition

    interference = None if args.interference is None else args.interference == "on"
    return TrimCondition(
        speed_m_s=speed_m_s,
        flight_path_deg=args.flight_path_deg,
        turn_rate_deg_s=args.turn_rate_deg_s,
        altitude_m=args.altitude_m,
        pitch_deg=args.pitch_deg,
        interference=interference,
        lift_rotors=args.lift_rotors,
    )


def _cmd_trim(args) -> int:
    from hqcert.dynamics.trim import trim
    from hqcert.model.load import load_model

    result = trim(load_model(args.model), _trim_condition(args, args.speed_m_s)).to_dict()
    if args.json:
        print(json.dumps(result, indent=2))
        return EXIT_OK
    print(
        f"speed {result['speed_m_s']:g} m/s, lift rotors {result['lift_rotors']}, interference "
        f"{'on' if result['interference'] else 'off'}: theta {result['theta_deg']:.3f} deg, "
        f"phi {result['phi_deg']:.3f} deg, alpha {result['alpha_deg']:.3f} deg"
    )
    if result["lift_rotors"] == "stopped":
        print(
            "control surfaces: "
            + ", ".join(f"{n} {v:.2f} deg" for n, v in result["control_surfaces_deg"].items())
        )
    print(f"{'rotor':8s} {'x_m':>7s} {'y_m':>8s} {'rpm':>8s} {'thrust_n':>9s} {'throttle_%':>10s}")
    for r in result["rotors"]:
        print(
            f"{r['name']:8s} {r['x_m']:7.3f} {r['y_m']:8.4f} {r['rpm']:8.0f} "
            f"{r['thrust_n']:9.3f} {r['throttle_pct']:10.2f}"
        )
    for p in result["pushers"]:
        print(
            f"{p['name']:8s} {'':7s} {'':8s} {p['rpm']:8.0f} {p['thrust_n']:9.3f} "
            f"{p['throttle_pct']:10.2f}"
        )
    worst = max(abs(v) for v in result["residuals"].values())
    print(f"largest residual acceleration {worst:.2e}; {result['throttle_definition']}")
    return EXIT_OK


def _cmd_linearize(args) -> int:
    from hqcert.dynamics.linearize import (
        linearize_actuators,
        linearize_bare_airframe,
        linearize_closed_loop,
    )
    from hqcert.dynamics.trim import trim
    from hqcert.model.linear_io import save_linear
    from hqcert.model.load import load_model

    speeds = args.speed_m_s
    if len(speeds) > 1 and "{speed}" not in args.out:
        raise InputError("with several --speed-m-s values, --out must contain {speed}")
    targets = [check_output_file(args.out.replace("{speed}", f"{s:g}")) for s in speeds]
    aircraft = load_model(args.model)
    wrote = []
    for speed, target in zip(speeds, targets, strict=True):
        if args.kind == "actuators":
            model = linearize_actuators(aircraft)
        else:
            result = trim(aircraft, _trim_condition(args, speed))
            build = (
                linearize_closed_loop if args.kind == "closed_loop" else (linearize_bare_airframe)
            )
            model = build(aircraft, result)
        path = save_linear(model, target)  # staged: every speed's file appears, or none
        wrote.append(
            f"wrote {path} ({len(model.states)} states, {len(model.inputs)} inputs, "
            f"{len(model.outputs)} outputs, {len(model.internal_delays)} internal delays)"
        )
    print("\n".join(wrote))
    return EXIT_OK


def _cmd_corridor(args) -> int:
    from hqcert.dynamics.corridor import edge_kind, transition_corridor
    from hqcert.model.load import load_model

    if args.plot:
        if Path(args.plot).suffix.lower() not in (".png", ".svg", ".pdf"):
            raise InputError("--plot must end in .png, .svg or .pdf", file=args.plot)
        check_output_file(args.plot)
    corridor = transition_corridor(load_model(args.model), args.speed_m_s)
    if args.plot:
        corridor.plot(args.plot)
    if args.json:
        print(json.dumps(corridor.to_dict(), indent=2))
        return EXIT_OK

    def deg(value):
        return "—" if value is None else f"{value:.1f}"

    print(
        f"{'speed_m_s':>9s} {'theta_min':>9s} {'theta_max':>9s}  low edge / high edge; wing-borne"
    )
    for s in corridor.speeds:
        wing = deg(s.wing_borne_theta_deg) if s.wing_borne_reason is None else "none"
        print(
            f"{s.speed_m_s:9g} {deg(s.theta_min_deg):>9s} {deg(s.theta_max_deg):>9s}  "
            f"{edge_kind(s.low_reason)} / {edge_kind(s.high_reason)}; theta {wing}"
        )
    return EXIT_OK


_COMMANDS = {
    "assess": _cmd_assess,
    "corridor": _cmd_corridor,
    "schema": _cmd_schema,
    "modes": _cmd_modes,
    "bandwidth": _cmd_bandwidth,
    "trim": _cmd_trim,
    "linearize": _cmd_linearize,
    "fidelity": _cmd_fidelity,
}


if __name__ == "__main__":
    sys.exit(main())
