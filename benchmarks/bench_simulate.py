"""Nonlinear simulation throughput: samples x steps per second, this tree against a git ref.

Case: the reference aircraft from the 6 m/s trim, N samples (default 8, the size of a
quickness batch) each flying a different pitch pulse, T seconds (default 4) at the 200 Hz step
of the assessment. The same case runs in a subprocess on the source tree of ``--baseline``
(default ``220cbc6``, the loads evaluated surface by surface and rotor by rotor with small-array
NumPy calls), extracted with ``git archive``; the script prints both throughputs, their ratio
and the largest state difference between the two runs. Times are the CPU time of the process
(``time.process_time``), which a shared, loaded machine disturbs less than the wall clock.

Run: ``python benchmarks/bench_simulate.py [--samples N] [--duration-s T] [--baseline REF]``.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tarfile
import tempfile
import time
from io import BytesIO
from pathlib import Path

import numpy as np

STEP_S = 0.005
REPO = Path(__file__).resolve().parents[1]


def run_case(samples: int, duration_s: float, states_path: str) -> dict:
    """Time one batch with the hqcert on the import path; save its states to ``states_path``."""
    from hqcert.dynamics.simulate import simulate
    from hqcert.dynamics.trim import TrimCondition, trim
    from hqcert.model.load import load_model
    from hqcert.resources import data_dir

    aircraft = load_model(data_dir("models") / "polimi-evtol")
    point = trim(aircraft, TrimCondition(speed_m_s=6.0))
    t = np.arange(0.0, duration_s, STEP_S)
    pilot = np.zeros((samples, t.size, 5))
    pulse = (t >= 1.0) & (t < 2.0)
    pilot[:, pulse, 0] = np.linspace(1.0, 8.0, samples)[:, None]
    simulate(aircraft, point, t[:3], pilot[:, :3], n_samples=samples)  # warm caches
    start = time.process_time()
    history = simulate(aircraft, point, t, pilot, n_samples=samples).history
    seconds = time.process_time() - start
    np.save(states_path, history.x)
    return {"seconds": seconds, "sample_steps_per_s": samples * (t.size - 1) / seconds}


def baseline(ref: str, samples: int, duration_s: float, states_path: str) -> dict:
    """The same case on the source tree of git ``ref``, in a subprocess."""
    archive = subprocess.run(
        ["git", "-C", str(REPO), "archive", ref], check=True, capture_output=True
    ).stdout
    with tempfile.TemporaryDirectory() as tmp:
        with tarfile.open(fileobj=BytesIO(archive)) as tar:
            tar.extractall(tmp, filter="data")
        env = {**os.environ, "PYTHONPATH": str(Path(tmp) / "src")}
        run = subprocess.run(
            [
                sys.executable,
                __file__,
                "--worker",
                states_path,
                "--samples",
                str(samples),
                "--duration-s",
                str(duration_s),
            ],
            capture_output=True,
            text=True,
            env=env,
            cwd=tmp,
        )
    if run.returncode:
        sys.exit(f"baseline {ref} failed:\n{run.stderr}")
    return json.loads(run.stdout.splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=8)
    parser.add_argument("--duration-s", type=float, default=4.0)
    parser.add_argument("--baseline", default="220cbc6")
    parser.add_argument("--worker", metavar="STATES_NPY", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker:
        print(json.dumps(run_case(args.samples, args.duration_s, args.worker)))
        return
    with tempfile.TemporaryDirectory() as tmp:
        old = baseline(args.baseline, args.samples, args.duration_s, f"{tmp}/old.npy")
        new = run_case(args.samples, args.duration_s, f"{tmp}/new.npy")
        difference = np.abs(np.load(f"{tmp}/old.npy") - np.load(f"{tmp}/new.npy")).max()
    steps = round(args.duration_s / STEP_S)
    print(f"case: {args.samples} samples x {steps} RK4 steps of {STEP_S} s, 6 m/s pitch pulses")
    print(f"baseline {args.baseline}: {old['sample_steps_per_s']:9.0f} sample-steps/s")
    print(f"this tree:        {new['sample_steps_per_s']:9.0f} sample-steps/s")
    print(f"largest state difference: {difference:.3g}")
    print(f"speedup: {new['sample_steps_per_s'] / old['sample_steps_per_s']:.2f}x")


if __name__ == "__main__":
    main()
