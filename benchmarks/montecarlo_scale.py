"""A large linear Monte Carlo on a Dask LocalCluster: peak memory against the sample count.

Case: the reference vehicle at hover with the bundled uncertainty specification
(``models/polimi-evtol/plans/uncertainty.yaml``), its batched linear metrics (pitch, roll, yaw
bandwidth and phase delay, heave fit, stability) at each sample count of ``--samples``
(default 100,000 and 1,000,000), each in a fresh process, the way ``hqcert assess`` runs a study
of more than :data:`hqcert.assess.uncertainty.PER_SAMPLE_LIMIT` samples: batches drawn on the
workers, a bounded number in flight, each batch judged as it finishes (pitch and roll bandwidth
Levels) and written to a store in a temporary folder, the metric summaries read back a column
at a time.

Memory: the resident set size (psutil RSS) of the client process and of its worker processes
(summed), sampled every 50 ms; printed per sample count with the ratio of the largest count's
peaks to the smallest's, and the samples/s of each run. A digest of the statistics of every run
is printed (the same seed gives the same digest on any executor and batch size).

Run: ``python benchmarks/montecarlo_scale.py [--samples 100000 1000000] [--workers 2]
[--batch 10000] [--executor dask]``.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse
import functools
import hashlib
import json
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import psutil

CRITERIA = {
    "pitch": "ads33e.bandwidth.pitch.hover.other_mte",
    "roll": "ads33e.bandwidth.roll.hover.other_mte",
}
RESPONSE_TYPES = (("pitch", "acah"), ("roll", "acah"), ("yaw", "rate"))


class PeakMemory:
    """Peak RSS [bytes] of this process and, summed, of its descendants, sampled in a thread."""

    def __init__(self, period_s: float = 0.05):
        self.period_s = period_s
        self.client = self.workers = 0
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._sample, daemon=True)

    def __enter__(self) -> PeakMemory:
        self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self._stop.set()
        self._thread.join()

    def _sample(self) -> None:
        me = psutil.Process()
        while not self._stop.is_set():
            self.client = max(self.client, me.memory_info().rss)
            total = 0
            for child in me.children(recursive=True):
                try:
                    total += child.memory_info().rss
                except psutil.Error:  # a process that just ended
                    pass
            self.workers = max(self.workers, total)
            self._stop.wait(self.period_s)


def one_run(samples: int, workers: int, batch: int, executor: str) -> dict:
    """One study of ``samples`` samples; its time, peaks and statistics digest."""
    from hqcert.assess.uncertainty import Judge, judge_batch, merge_judged, metric_summary
    from hqcert.criteria.library import load_criteria
    from hqcert.criteria.similarity import AS_FULL_SIZE
    from hqcert.dynamics.trim import TrimCondition
    from hqcert.model.load import load_model
    from hqcert.resources import data_dir
    from hqcert.statistics import level_probabilities
    from hqcert.uncertainty import montecarlo
    from hqcert.uncertainty.parametric import from_aircraft, resolve
    from hqcert.uncertainty.spec import UncertaintySpec, load_uncertainty

    aircraft = load_model(data_dir("models") / "polimi-evtol")
    plan_spec = load_uncertainty(data_dir("models") / "polimi-evtol" / "plans" / "uncertainty.yaml")
    spec = UncertaintySpec.model_validate({**plan_spec.model_dump(), "samples": samples})
    parameters, origins = resolve(aircraft, spec.paths)
    design = montecarlo.draw(spec, parameters, origins)
    parametric = from_aircraft(aircraft, TrimCondition(), parameters, design.distributions)
    study = montecarlo.LinearStudy(parametric, RESPONSE_TYPES, (0.1, 300.0), 256, 3, ())
    library = load_criteria()
    judges = tuple(
        Judge(
            axis,
            library.get(criterion),
            {"omega_bw_rad_s": f"{axis}.omega_bw_rad_s", "tau_p_s": f"{axis}.tau_p_s"},
            AS_FULL_SIZE,
        )
        for axis, criterion in CRITERIA.items()
    )
    with PeakMemory() as peak, tempfile.TemporaryDirectory(prefix="hqcert-bench-") as folder:
        start = time.perf_counter()
        batches = montecarlo.stream(
            montecarlo.evaluate_linear,
            study,
            design,
            batch_size=batch,
            executor=executor,
            workers=workers,
            store=Path(folder),
            consume=functools.partial(judge_batch, judges),
            hold=False,
        )
        run_s = time.perf_counter() - start
        summaries = metric_summary(batches)
        judged = merge_judged(batches.partials)
        probabilities = {
            j.check_id: level_probabilities(
                judged[j.check_id][0], spec.convergence_half_width, judged["unstable"]
            ).to_dict()
            for j in judges
        }
        total_s = time.perf_counter() - start
    text = json.dumps({"summaries": summaries, "probabilities": probabilities}, sort_keys=True)
    return {
        "samples": samples,
        "run_s": run_s,
        "total_s": total_s,
        "client_peak_bytes": peak.client,
        "workers_peak_bytes": peak.workers,
        "statistics_sha256": hashlib.sha256(text.encode()).hexdigest()[:16],
        "p_level_1": {k: v["level"]["1"]["p"] for k, v in probabilities.items()},
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, nargs="+", default=[100_000, 1_000_000])
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--batch", type=int, default=10_000)
    parser.add_argument("--executor", default="dask", choices=("serial", "process", "dask"))
    parser.add_argument("--one", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.one:
        print(json.dumps(one_run(args.samples[0], args.workers, args.batch, args.executor)))
        return
    runs = []
    for n in args.samples:
        command = [sys.executable, __file__, "--one", "--samples", str(n)]
        command += ["--workers", str(args.workers), "--batch", str(args.batch)]
        command += ["--executor", args.executor]
        out = subprocess.run(command, check=True, capture_output=True, text=True).stdout
        run = json.loads(out.strip().splitlines()[-1])
        runs.append(run)
        print(
            f"{n} samples ({args.executor}, {args.workers} workers, batches of {args.batch}): "
            f"{run['run_s']:.1f} s, {n / run['run_s']:.0f} samples/s; statistics "
            f"{run['total_s'] - run['run_s']:.1f} s; peak RSS client "
            f"{run['client_peak_bytes'] / 1e6:.0f} MB, workers "
            f"{run['workers_peak_bytes'] / 1e6:.0f} MB; P(Level 1) "
            + ", ".join(f"{k} {p:.4f}" for k, p in run["p_level_1"].items())
            + f"; statistics digest {run['statistics_sha256']}"
        )
    small, large = runs[0], runs[-1]
    for name in ("client", "workers"):
        ratio = large[f"{name}_peak_bytes"] / small[f"{name}_peak_bytes"]
        print(f"{name}_peak_ratio ({large['samples']} / {small['samples']} samples): {ratio:.3f}")
    total = [r["client_peak_bytes"] + r["workers_peak_bytes"] for r in (small, large)]
    print(f"total_peak_ratio: {total[1] / total[0]:.3f}")
    print(f"samples_per_s: {large['samples'] / large['run_s']:.0f}")


if __name__ == "__main__":
    main()
