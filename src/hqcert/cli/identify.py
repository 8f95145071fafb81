"""``hqcert identify DATA ... --input SIGNAL --output SIGNAL ...``: frequency responses from logs.

Logs are CSV (units in the header), PX4 ULog (``.ulg``, ``topic.field:unit``) or ArduPilot
DataFlash (``.bin``, ``MSG.Field:unit``); several logs are several records of the same
manoeuvre. Prints the identified response (gain, phase, coherence, random error, coherent band),
the ADS-33E bandwidth, ω180 and τp of the attitude response and the flags. Exit codes: 0 done,
2 bad input (the log, topic and field named).
"""

from __future__ import annotations

import json
import sys

from hqcert.cli import options
from hqcert.errors import InputError

EXIT_OK = 0


def add_parser(sub) -> None:
    """Add the ``identify`` sub-command to the ``hqcert`` sub-parsers ``sub``."""
    cmd = sub.add_parser(
        "identify",
        help="frequency response, bandwidth and phase delay identified from flight logs",
        description="Frequency response with coherence and random error, and the ADS-33E "
        "bandwidth and phase delay of the attitude response, from flight logs (CSV, PX4 ULog, "
        "ArduPilot DataFlash). Several logs are several records of the same manoeuvre.",
    )
    cmd.add_argument("data", nargs="+", help="logs: .csv, .ulg or .bin (one record each)")
    cmd.add_argument(
        "--input", required=True, help="input signal: name or name:unit (e.g. RATE.RDes:deg/s)"
    )
    cmd.add_argument(
        "--output", required=True, nargs="+", help="output signal(s): name or name:unit"
    )
    cmd.add_argument(
        "--window",
        type=options.non_negative,
        nargs=2,
        metavar=("START", "END"),
        help="time window [s]",
    )
    cmd.add_argument(
        "--band", type=options.positive, nargs=2, metavar=("LO", "HI"), help="analysis band [rad/s]"
    )
    cmd.add_argument(
        "--windows", type=options.positive, nargs="+", metavar="S", help="window lengths [s]"
    )
    cmd.add_argument(
        "--integrate", action="store_true", help="the outputs are rates: integrate to attitude"
    )
    cmd.add_argument("--response-type", choices=["rate", "acah"], default="rate")
    cmd.add_argument(
        "--coherence-min", type=options.probability, default=0.6, help="coherent-band threshold"
    )
    cmd.add_argument(
        "--trim",
        default="mean",
        help="trim removed: 'mean' (default), 'none' or seconds of the initial span averaged",
    )
    cmd.add_argument(
        "--sample-interval-s", type=options.positive, help="grid step (default: slowest log rate)"
    )
    cmd.add_argument("--json", action="store_true", help="print the result as JSON")
    cmd.add_argument("--svg", help="figure to write ({output} for several outputs)")
    cmd.add_argument("--csv", help="response table to write ({output} for several outputs)")


def run(args) -> int:
    """Run ``hqcert identify``; returns the exit code."""
    from hqcert.flightdata.identify import identify_flight

    several = len(args.output) > 1
    for option in ("svg", "csv"):
        path = getattr(args, option)
        if several and path is not None and "{output}" not in path:
            raise InputError(f"with several --output signals, --{option} must contain {{output}}")
    result = identify_flight(
        args.data,
        args.input,
        args.output,
        window_s=args.window,
        band_rad_s=args.band,
        window_lengths_s=args.windows,
        integrate=args.integrate,
        response_type=args.response_type,
        coherence_min=args.coherence_min,
        sample_interval_s=args.sample_interval_s,
        trim=_trim(args.trim),
    )
    if args.json:
        print(json.dumps(result.to_dict(), indent=2))
    else:
        _print_text(result)
    from hqcert.atomic import fill, unique_safe_names

    unique_safe_names([o.output for o in result.outputs], "output signal")
    for output in result.outputs:
        if args.csv:
            _write_csv(args, fill(args.csv, "output", output.output), output)
        if args.svg:
            from hqcert.atomic import write_text_atomic
            from hqcert.report.flight_figures import identified_svg

            path = fill(args.svg, "output", output.output)
            title = f"{output.output} / {result.input}" + (
                " (bandwidth of its integral, the attitude)" if result.integrate else ""
            )
            write_text_atomic(path, identified_svg(output, title))
            _wrote(args, path)
    return EXIT_OK


def _trim(text: str):
    if text in ("mean", "none"):
        return text
    try:
        return float(text)
    except ValueError:
        raise InputError(
            f"--trim must be 'mean', 'none' or a number of seconds, got {text!r}"
        ) from None


def _print_text(result) -> None:
    for record in result.records:
        print(
            f"{record.file}: {record.format}, {record.time_s[0]:.3f} to {record.time_s[-1]:.3f} s, "
            f"{record.time_s.size} samples of {record.sample_interval_s:.6g} s"
        )
    for output in result.outputs:
        ident = output.identified
        band = ident.coherent_band_rad_s
        print(f"{output.output} / {result.input} [{output.unit}]")
        print(
            "  coherent band          "
            + (
                ident.coherent_band_reason
                if band is None
                else f"{band[0]:.4g} to {band[1]:.4g} rad/s"
            )
        )
        print(
            f"  windows                {', '.join(f'{w:.3g}' for w in ident.window_lengths_s)} s "
            f"({', '.join(str(n) for n in ident.n_averages)} averages)"
        )
        if output.bandwidth is not None:
            for key, value in output.bandwidth.to_dict().items():
                print(f"  {key:22s} {value if value is not None else '—'}")
        for flag in output.flags:
            print(f"  FLAG {flag}")


def _write_csv(args, path: str, output) -> None:
    import pandas as pd

    from hqcert.atomic import write_text_atomic

    ident = output.identified
    frame = pd.DataFrame(
        {
            "omega_rad_s": ident.omega_rad_s,
            "gain_db": ident.gain_db,
            "phase_deg": ident.phase_deg,
            "coherence": ident.coherence,
            "random_error": ident.random_error,
        }
    )
    write_text_atomic(path, frame.to_csv(index=False, float_format="%.9g"))
    _wrote(args, path)


def _wrote(args, path) -> None:
    print(f"wrote {path}", file=sys.stderr if args.json else sys.stdout)
