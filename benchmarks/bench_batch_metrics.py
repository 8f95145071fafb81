"""Batched linear metrics of 10,000 perturbed hover models against a per-sample python-control loop.

Case: the reference vehicle's closed loop at hover, 10,000 samples (seeded): the airframe rows
of ``A`` (u, v, w, p, q, r) scaled by ``1 + 0.02 N(0, 1)`` entry by entry and every internal
delay by ``1 + 0.03 N(0, 1)``. Metrics: pitch, roll and yaw bandwidth and phase delay
(exact delays), the heave fit, the pitch, roll and heave modes and the largest real part of all
modes.

hqcert: :func:`hqcert.metrics.batch.batch_analytic_metrics` on chunks of ``--chunk`` samples
(each chunk's samples drawn from its own child of one ``SeedSequence``, so the result does not
depend on where a chunk runs), in ``--workers`` processes.

Baseline (timed on ``--baseline`` samples and scaled): per sample, python-control calls —
the plant as a ``control.StateSpace`` whose frequency response (``frequency_response``) is closed
through the exact delays with numpy and handed to the same crossing rules (grid, unwrapping,
``scipy.optimize.brentq``; :func:`hqcert.metrics.bandwidth.bandwidth`), the Padé-closed
``control.ss`` and its eigenvalues for the modes, and ``control.step_response`` +
:func:`hqcert.metrics.time_domain.heave_fit` for the heave.

Run: ``python benchmarks/bench_batch_metrics.py [--samples N] [--chunk N] [--workers N]``.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # small matrices: one BLAS thread each
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse
import time
import tracemalloc
from concurrent.futures import ProcessPoolExecutor

import control
import numpy as np

from hqcert.axes import ATTITUDE_AXES
from hqcert.criteria.modes import axis_mode
from hqcert.dynamics.linearize import linearize_closed_loop
from hqcert.dynamics.trim import TrimCondition, trim
from hqcert.metrics.bandwidth import bandwidth
from hqcert.metrics.batch import BatchMetrics, batch_analytic_metrics
from hqcert.metrics.modes import modes
from hqcert.metrics.time_domain import _first_order_step, heave_fit
from hqcert.model.linear_batch import LinearModelBatch
from hqcert.model.load import load_model
from hqcert.resources import data_dir

RESPONSE_TYPES = {"pitch": "acah", "roll": "acah", "yaw": "rate"}
SEED = 20260611
AIRFRAME_STATES = ("u", "v", "w", "p", "q", "r")
BAND_RAD_S = (0.1, 300.0)
N_GRID = 256
HEAVE_KEYS = ("k_m_s_per_unit", "t_hdot_eq_s", "tau_hdot_eq_s", "r_squared")

_WORKER: dict = {}


# ----------------------------------------------------------------------------- samples
def nominal_model():
    aircraft = load_model(data_dir("models") / "polimi-evtol")
    return linearize_closed_loop(aircraft, trim(aircraft, TrimCondition()))


def tracked_modes(model) -> tuple[complex, ...]:
    """Nominal pitch and roll modes (``axis_mode``) and the w-dominated real (heave) mode."""
    nominal = modes(model)
    tracked = []
    for axis in ("pitch", "roll", "yaw"):
        mode, _ = axis_mode(nominal, axis)
        if mode is not None:
            tracked.append(complex(mode.real, mode.imag))
    heave = max(
        (m for m in nominal if m.imag == 0.0 and m.real < 0.0),
        key=lambda m: dict(m.dominant_states).get("w", 0.0),
    )
    return (*tracked, complex(heave.real, 0.0))


def chunk_batch(model, n: int, seed: np.random.SeedSequence) -> LinearModelBatch:
    """``n`` perturbed copies of ``model`` drawn from ``seed``."""
    rng = np.random.default_rng(seed)
    base = LinearModelBatch.from_model(model, n)
    rows = [model.state_names.index(s) for s in AIRFRAME_STATES]
    A = base.A.copy()
    A[:, rows, :] *= 1.0 + 0.02 * rng.standard_normal((n, len(rows), A.shape[2]))
    tau = base.internal_delay_s * (1.0 + 0.03 * rng.standard_normal(base.internal_delay_s.shape))
    return LinearModelBatch(model, A, base.B, base.C, base.D, base.input_delay_s, tau)


def chunk_plan(n_samples: int, chunk: int) -> list[tuple[int, int, np.random.SeedSequence]]:
    sizes = [min(chunk, n_samples - start) for start in range(0, n_samples, chunk)]
    seeds = np.random.SeedSequence(SEED).spawn(len(sizes))
    return [(i, size, seed) for i, (size, seed) in enumerate(zip(sizes, seeds, strict=True))]


def _init_worker(model, tracked) -> None:
    _WORKER["model"] = model
    _WORKER["tracked"] = tracked


def _run_chunk(job) -> tuple[int, BatchMetrics]:
    index, size, seed = job
    batch = chunk_batch(_WORKER["model"], size, seed)
    return index, batch_analytic_metrics(
        batch,
        RESPONSE_TYPES,
        band_rad_s=BAND_RAD_S,
        n_grid=N_GRID,
        tracked_modes=_WORKER["tracked"],
    )


def run_batched(model, tracked, plan, workers: int) -> BatchMetrics:
    if workers <= 1:
        _init_worker(model, tracked)
        parts = dict(_run_chunk(job) for job in plan)
    else:
        with ProcessPoolExecutor(
            workers, initializer=_init_worker, initargs=(model, tracked)
        ) as pool:
            parts = dict(pool.map(_run_chunk, plan))
    return BatchMetrics.concat([parts[i] for i in range(len(plan))])


# ----------------------------------------------------------------------------- baseline
def baseline(model, tracked) -> dict[str, float]:
    """The same numbers for one model with python-control calls, one sample at a time."""
    out: dict[str, float] = {}
    p, m, k = len(model.outputs), len(model.inputs), len(model.internal_delays)
    tau = np.array([d.delay_s for d in model.internal_delays])
    for axis, (output, pilot) in ATTITUDE_AXES.items():
        i_out, i_in = model.output_index(output), model.input_index(pilot)
        rows, cols = [i_out, *range(p, p + k)], [i_in, *range(m, m + k)]
        plant = control.ss(model.A, model.B[:, cols], model.C[rows], model.D[np.ix_(rows, cols)])
        tau_in = model.inputs[i_in].delay_s

        def response(omega, plant=plant, tau_in=tau_in):
            omega = np.atleast_1d(omega)
            P = np.moveaxis(plant.frequency_response(omega).complex, -1, 0)
            delay = np.exp(-1j * omega[:, None] * tau[None, :])
            loop = np.eye(k)[None] - P[:, 1:, 1:] * delay[:, None, :]
            closed = (P[:, :1, 1:] * delay[:, None, :]) @ np.linalg.solve(loop, P[:, 1:, :1])
            return (P[:, 0, 0] + closed[:, 0, 0]) * np.exp(-1j * omega * tau_in)

        result = bandwidth(
            response, response_type=RESPONSE_TYPES[axis], band_rad_s=BAND_RAD_S, n_grid=N_GRID
        )
        for key in (
            "omega_bw_rad_s",
            "omega_bw_phase_rad_s",
            "omega_bw_gain_rad_s",
            "omega_180_rad_s",
            "tau_p_s",
        ):
            value = getattr(result, key)
            out[f"{axis}.{key}"] = np.nan if value is None else value
    pade = model.rational(3)
    system = control.ss(pade.A, pade.B, pade.C, pade.D)
    eigenvalues = system.poles()
    for j, nominal in enumerate(tracked):
        match = eigenvalues[np.argmin(np.abs(eigenvalues - nominal))]
        out[f"mode.{j}.real_1_s"] = match.real
        out[f"mode.{j}.omega_n_rad_s"] = abs(match)
        out[f"mode.{j}.zeta"] = -match.real / abs(match)
    out["max_real_part_1_s"] = float(eigenvalues.real.max())
    rational = model.rational(3, input_delays=True)
    heave = rational[rational.output_labels.index("h_dot"), rational.input_labels.index("d_col")]
    t = np.arange(0.0, 5.5 + 0.01, 0.02)
    y = np.squeeze(control.step_response(heave, T=t).outputs)
    t_full = np.concatenate([np.arange(0.0, 1.0, 0.02), 1.0 + t])
    y_full = np.concatenate([np.zeros(t_full.size - t.size), y])
    fit = heave_fit(t_full, y_full, (t_full >= 1.0).astype(float), fit_window_s=5.0)
    for key in HEAVE_KEYS:
        value = getattr(fit, key)
        out[f"heave.{key}"] = np.nan if value is None else value
    out["_fit_time"] = t_full[fit.fit_indices[0] : fit.fit_indices[1]] - fit.step_time_s
    out["_fit_response"] = y_full[fit.fit_indices[0] : fit.fit_indices[1]]
    return out


def heave_cost(record: dict, gain: float, lag: float, delay: float) -> float:
    """The heave-fit objective of a baseline record at (K, T, τ)."""
    model = _first_order_step(record["_fit_time"], 1.0, gain, lag, delay)[0]
    return 0.5 * float(np.sum((model - record["_fit_response"]) ** 2))


def kink_samples(batched: BatchMetrics, reference: list[dict]) -> np.ndarray:
    """Samples whose heave fits differ (> 1e-6) with the batched one at a strictly lower cost.

    The sampled heave objective has a kink at each sample time ``τ = k dt``; there two local
    minima can sit on either side, and ``heave_fit`` may stop in the higher one.
    """
    marks = np.zeros(len(reference), dtype=bool)
    for i, record in enumerate(reference):
        ours = [batched.values[f"heave.{k}"][i] for k in HEAVE_KEYS[:3]]
        theirs = [record[f"heave.{k}"] for k in HEAVE_KEYS[:3]]
        if all(abs(a - b) <= 1e-6 * abs(b) for a, b in zip(ours, theirs, strict=True)):
            continue
        marks[i] = heave_cost(record, *ours) < heave_cost(record, *theirs)
    return marks


def differences(batched: BatchMetrics, reference: list[dict], skip_heave) -> dict[str, tuple]:
    """Largest absolute and relative difference per quantity over the baseline samples.

    The heave quantities leave out the samples ``skip_heave`` (see :func:`kink_samples`).
    """
    worst = {}
    for key in (k for k in reference[0] if not k.startswith("_")):
        keep = ~skip_heave if key.startswith("heave.") else np.ones(len(reference), bool)
        ours = batched.values[key][: len(reference)][keep]
        theirs = np.array([r[key] for r in reference])[keep]
        both = np.isfinite(ours) & np.isfinite(theirs)
        mismatch = int(np.sum(np.isfinite(ours) != np.isfinite(theirs)))
        absolute = np.abs(ours - theirs)[both]
        relative = absolute / np.maximum(np.abs(theirs[both]), 1e-300)
        worst[key] = (
            float(absolute.max()) if absolute.size else 0.0,
            float(relative.max()) if relative.size else 0.0,
            mismatch,
        )
    return worst


# ----------------------------------------------------------------------------- main
def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=10_000)
    parser.add_argument("--chunk", type=int, default=500)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--baseline", type=int, default=100)
    args = parser.parse_args()

    model = nominal_model()
    tracked = tracked_modes(model)
    plan = chunk_plan(args.samples, args.chunk)
    print(
        f"case: reference vehicle hover closed loop ({len(model.states)} states, "
        f"{len(model.internal_delays)} internal delays), {args.samples} samples in "
        f"{len(plan)} chunks of {args.chunk}, {args.workers} worker process(es)"
    )

    # peak memory of one chunk (not timed)
    tracemalloc.start()
    _init_worker(model, tracked)
    _, first = _run_chunk(plan[0])
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    print(f"peak traced memory per chunk of {plan[0][1]}: {peak / 2**20:.1f} MiB")

    start = time.perf_counter()
    batched = run_batched(model, tracked, plan, args.workers)
    elapsed = time.perf_counter() - start
    identical = all(
        np.array_equal(
            first.values[key],
            batched.values[key][: plan[0][1]],
            equal_nan=first.values[key].dtype.kind == "f",
        )
        for key in first.values
    )
    print(
        f"hqcert batched: {elapsed:.2f} s for {batched.n_samples} samples "
        f"({elapsed / batched.n_samples * 1e6:.0f} us/sample); chunk 0 identical to the "
        f"in-process run: {identical}; heave by residues: "
        f"{batched.diagnostics['heave_fast'].mean():.1%}"
    )

    n_base = min(args.baseline, args.samples)
    models = chunk_batch(model, plan[0][1], plan[0][2])
    subset = [models.model(i) for i in range(min(n_base, models.n_samples))]
    start = time.perf_counter()
    reference = [baseline(m, tracked) for m in subset]
    per_sample = (time.perf_counter() - start) / len(subset)
    projected = per_sample * args.samples
    print(
        f"python-control loop: {per_sample * 1e3:.1f} ms/sample on {len(subset)} samples, "
        f"projected {projected:.0f} s for {args.samples}"
    )
    kinks = kink_samples(batched, reference)
    print(f"{'quantity':32s} {'max abs diff':>14s} {'max rel diff':>14s} {'NaN mismatches':>15s}")
    for key, (absolute, relative, mismatch) in differences(batched, reference, kinks).items():
        print(f"{key:32s} {absolute:14.3e} {relative:14.3e} {mismatch:15d}")
    for i in np.flatnonzero(kinks):
        ours = [batched.values[f"heave.{k}"][i] for k in HEAVE_KEYS[:3]]
        theirs = [reference[i][f"heave.{k}"] for k in HEAVE_KEYS[:3]]
        print(
            f"heave sample {i}: the fits sit on either side of a sample time (tau "
            f"{ours[2]:.5f} s batched, {theirs[2]:.5f} s per model); batched cost lower by "
            f"{heave_cost(reference[i], *theirs) - heave_cost(reference[i], *ours):.3e} "
            "(left out of the heave rows above)"
        )
    print(f"samples_per_s: {batched.n_samples / elapsed:.1f}")
    print(f"speedup_vs_loop: {projected / elapsed:.1f}")


if __name__ == "__main__":
    main()
