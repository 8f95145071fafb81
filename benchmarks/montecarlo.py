"""The Monte Carlo path end to end against plain per-sample loops, in the same run.

Case: the reference vehicle at hover with the bundled uncertainty specification
(``models/polimi-evtol/plans/uncertainty.yaml``: inertias, motor lag, computation delay, tail
and interference tables).

Linear: ``--samples`` samples (default 10,000) — design drawn from the seed, re-trimmed
sensitivities (a one-off, timed apart), batched linear metrics (pitch, roll, yaw bandwidth
and phase delay, heave fit, tracked pitch/roll modes, stability) through
:func:`hqcert.uncertainty.montecarlo.run` with the ``process`` executor on ``--workers``
processes. Baseline: per sample, the python-control loop of ``bench_batch_metrics.baseline``
(``control.StateSpace`` frequency responses closed through the exact delays, brentq crossings,
Padé-closed eigenvalues, ``control.step_response`` heave fit), timed on ``--baseline`` samples
and scaled; the largest difference on those samples is printed.

Nonlinear: ``--quickness`` flown attitude changes (default 1,000: 250 samples × 4 pitch changes)
through the batched integrator with per-sample inertias and motor lags. Baseline: a loop of
single-sample quickness studies of perturbed aircraft on a few samples, scaled.

Floor: the share of one batch's time spent in the eigenvalues of the Padé-closed loop matrices
(``numpy.linalg.eigvals``, one ``|L| + order·k`` matrix per sample), and the samples per second
those alone would allow.

Memory: the peak traced memory of one batch, and what 100,000 samples hold (design and metric
tables; batches are evaluated one at a time per worker).

Run: ``python benchmarks/montecarlo.py [--samples N] [--workers N] [--baseline N]``. The last two
lines are ``samples_per_s: X`` and ``speedup_vs_loop: Y`` (linear metrics).
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse
import dataclasses
import sys
import time
import tracemalloc
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_batch_metrics import baseline
from hqcert.criteria.modes import axis_mode
from hqcert.dynamics.trim import TrimCondition, trim
from hqcert.metrics.manoeuvres import quickness_study
from hqcert.metrics.modes import modes
from hqcert.model.load import load_model
from hqcert.resources import data_dir
from hqcert.uncertainty import montecarlo
from hqcert.uncertainty.nonlinear import nonlinear_path
from hqcert.uncertainty.parameters import perturbed
from hqcert.uncertainty.parametric import from_aircraft, resolve
from hqcert.uncertainty.spec import UncertaintySpec, load_uncertainty

RESPONSE_TYPES = (("pitch", "acah"), ("roll", "acah"), ("yaw", "rate"))
CHANGES_DEG = (5.0, 10.0, 15.0, 20.0)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=10_000)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--batch", type=int, default=1000)
    parser.add_argument("--baseline", type=int, default=40)
    parser.add_argument("--quickness", type=int, default=1000)
    args = parser.parse_args()

    aircraft = load_model(data_dir("models") / "polimi-evtol")
    plan_spec = load_uncertainty(data_dir("models") / "polimi-evtol" / "plans" / "uncertainty.yaml")
    spec = UncertaintySpec.model_validate({**plan_spec.model_dump(), "samples": args.samples})
    parameters, origins = resolve(aircraft, spec.paths)
    design = montecarlo.draw(spec, parameters, origins)

    start = time.perf_counter()
    parametric = from_aircraft(aircraft, TrimCondition(), parameters, design.distributions)
    setup_s = time.perf_counter() - start
    nominal_modes = modes(parametric.nominal, pade_order=3)
    tracked = tuple(
        complex(m.real, m.imag)
        for m in (axis_mode(nominal_modes, a)[0] for a in ("pitch", "roll"))
        if m is not None
    )
    study = montecarlo.LinearStudy(parametric, RESPONSE_TYPES, (0.1, 300.0), 256, 3, tracked)

    start = time.perf_counter()
    frame = montecarlo.run(
        montecarlo.evaluate_linear,
        study,
        design,
        batch_size=args.batch,
        executor="process",
        workers=args.workers,
    )
    batched_s = time.perf_counter() - start

    batch = parametric.batch(design.values[: args.baseline])
    start = time.perf_counter()
    reference = [baseline(batch.model(i), tracked) for i in range(args.baseline)]
    loop_s = (time.perf_counter() - start) / args.baseline * args.samples
    worst: dict[str, float] = {}
    heave_off = set()
    for i, ref in enumerate(reference):
        for key, value in ref.items():
            if key in frame.columns and np.isfinite(value):
                group = key.split(".")[0] if key.startswith(("heave", "mode")) else "bandwidth"
                error = abs(float(frame[key].iloc[i]) - value) / max(abs(value), 1e-12)
                worst[group] = max(worst.get(group, 0.0), error)
                if group == "heave" and error > 1e-6:
                    heave_off.add(i)

    eig_s, total_s, size = eigenvalue_share(study, design.values[: args.batch])
    tracemalloc.start()
    montecarlo.evaluate_linear(study, (0, design.values[: args.batch]))
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    per_sample_bytes = frame.memory_usage(deep=True).sum() / len(frame) + 8 * len(design.ids)

    print(f"case: reference vehicle, hover, {len(design.ids)} uncertain parameters, {spec.sampler}")
    print(
        "response curves (re-linearised, re-trimmed where the trim moves), one-off: "
        f"{setup_s:.2f} s"
    )
    print(
        f"batched linear metrics, {args.samples} samples, {args.workers} processes: "
        f"{batched_s:.2f} s"
    )
    print(f"per-sample python-control loop (scaled from {args.baseline}): {loop_s:.1f} s")
    print(
        "largest relative difference on those samples: "
        + ", ".join(f"{group} {value:.1e}" for group, value in sorted(worst.items()))
        + f" (heave: {len(heave_off)} of {args.baseline} samples differ by more than 1e-6)"
    )
    n_eval = min(args.batch, args.samples)
    print(
        f"one batch of {n_eval} in this process: {1e3 * total_s / n_eval:.3f} ms per sample, of "
        f"which the eigenvalues of the Pade-closed loops ({size}x{size}, numpy.linalg.eigvals) "
        f"{1e3 * eig_s / n_eval:.3f} ms ({100 * eig_s / total_s:.0f} %): those alone allow at "
        f"most {args.workers * n_eval / eig_s:.0f} samples/s on {args.workers} processes"
    )
    print(
        f"memory: peak {peak / 1e6:.0f} MB per batch of {args.batch}; 100,000 samples hold "
        f"{1e5 * per_sample_bytes / 1e6:.0f} MB of design and metric tables"
    )

    columns = [j for j, i in enumerate(design.ids) if nonlinear_path(i)]
    n_q = max(1, args.quickness // len(CHANGES_DEG))
    sub = dataclasses.replace(
        design,
        ids=tuple(design.ids[j] for j in columns),
        held=design.values[:n_q, columns],
        distributions=tuple(design.distributions[j] for j in columns),
    )
    point = trim(aircraft, TrimCondition())
    q_study = montecarlo.QuicknessStudy(aircraft, point, (("pitch", CHANGES_DEG),), sub.ids)
    start = time.perf_counter()
    montecarlo.run(montecarlo.evaluate_quickness, q_study, sub, batch_size=64)
    quick_s = time.perf_counter() - start
    start = time.perf_counter()
    n_loop = 3
    for row in sub.values[:n_loop]:
        changed = perturbed(aircraft, dict(zip(sub.ids, row, strict=True)))
        quickness_study(changed, trim(changed, TrimCondition()), "pitch", CHANGES_DEG)
    quick_loop_s = (time.perf_counter() - start) / n_loop * n_q
    print(
        f"quickness: {n_q * len(CHANGES_DEG)} flown changes ({n_q} samples) batched "
        f"{quick_s:.1f} s; single-sample loop (scaled from {n_loop}) {quick_loop_s:.1f} s; "
        f"ratio {quick_loop_s / quick_s:.1f}x"
    )
    print(f"samples_per_s: {args.samples / batched_s:.0f}")
    print(f"speedup_vs_loop: {loop_s / batched_s:.1f}")


def eigenvalue_share(study, values) -> tuple[float, float, int]:
    """Seconds spent in ``numpy.linalg.eigvals`` of the Pade-closed loop matrices while one
    batch is evaluated here, the batch's seconds, and the largest matrix size."""
    import hqcert.metrics._batch_modes as batch_modes

    spent, sizes = [0.0], [0]
    eigvals = np.linalg.eigvals

    def timed(a):
        start = time.perf_counter()
        out = eigvals(a)
        spent[0] += time.perf_counter() - start
        sizes[0] = max(sizes[0], a.shape[-1])
        return out

    batch_modes.np.linalg.eigvals = timed
    try:
        start = time.perf_counter()
        montecarlo.evaluate_linear(study, (0, values))
        total_s = time.perf_counter() - start
    finally:
        batch_modes.np.linalg.eigvals = eigvals
    return spent[0], total_s, sizes[0]


if __name__ == "__main__":
    main()
