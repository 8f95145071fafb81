"""Cost of one state derivative of the batched closed loop against the batch size, and what is
left for a compiled kernel.

Case: the reference vehicle's closed loop at the hover trim (every load model: lift rotors with
their bicubic performance tables, pushers, wing and tail tables, rotor-wake interference,
mixer and control laws), ``n`` records a little off trim, ``n`` from 1 to 4096. Per ``n`` the
script times ``ClosedLoopVehicle.derivative`` (CPU time, ``time.process_time``) and the plain
baseline of the same ``n`` records evaluated one by one (``n`` calls of a batch of one, timed
once at ``n = 1``), and prints both and their ratio. A least-squares fit ``T(n) = a + b n``
over the batch sizes (relative residuals) splits the cost into the per-call part ``a`` (Python
and NumPy call overhead, independent of the batch) and the per-record part ``b`` (the arithmetic
as NumPy does it); the
last line gives the per-call share at the bundled plan's batch sizes (31 records of the hover
flights, 384 of the quickness Monte Carlo: 32 samples × 12 attitude changes).

Run: ``python benchmarks/bench_loads.py``.
"""

from __future__ import annotations

import time

import numpy as np

from hqcert.dynamics.trim import TrimCondition, closed_loop_at, trim
from hqcert.model.load import load_model
from hqcert.resources import data_dir

SIZES = (1, 4, 16, 31, 64, 256, 1024, 4096)
BUNDLED = (31, 384)


def per_step_s(aircraft, result, n: int) -> float:
    """CPU seconds of one derivative of ``n`` records (best of three repeats)."""
    system = closed_loop_at(aircraft, result, n_samples=n)
    x0 = system.initial_state(n)
    x = x0 + 1e-3 * np.random.default_rng(0).standard_normal(x0.shape)
    u = np.zeros((n, system.n_inputs))
    w = system.delay_inputs(0.0, x, u, np.zeros((n, system.n_delays)))
    repeats = max(10, 10_000 // n)
    best = np.inf
    for _ in range(3):
        start = time.process_time()
        for _ in range(repeats):
            system.derivative(0.0, x, u, w)
        best = min(best, (time.process_time() - start) / repeats)
    return best


def main() -> None:
    aircraft = load_model(data_dir("models") / "polimi-evtol")
    result = trim(aircraft, TrimCondition())
    times = {n: per_step_s(aircraft, result, n) for n in SIZES}
    one = times[1]
    print("records  batched [us/step]  one by one [us/step]  ratio  per record [us]")
    for n, t in times.items():
        print(f"{n:7d}  {1e6 * t:17.0f}  {1e6 * n * one:20.0f}  {n * one / t:5.1f}", end="")
        print(f"  {1e6 * t / n:15.2f}")
    n = np.array(SIZES, dtype=float)
    t = np.array([times[k] for k in SIZES])
    # relative residuals: every batch size counts alike
    design = np.column_stack([np.ones_like(n), n]) / t[:, None]
    (a, b), *_ = np.linalg.lstsq(design, np.ones_like(t), rcond=None)
    print(f"fit T(n) = a + b n: a = {1e6 * a:.0f} us per call, b = {1e6 * b:.2f} us per record")
    print(
        "per-call share at the bundled batch sizes: "
        + ", ".join(f"{k} records {100 * a / (a + b * k):.0f} %" for k in BUNDLED)
    )


if __name__ == "__main__":
    main()
