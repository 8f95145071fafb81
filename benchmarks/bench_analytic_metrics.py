"""All analytic metrics of one closed-loop linear model against a plain python-control version.

hqcert: exact-delay frequency responses in pole–residue form, root-refined crossings, Padé-closed
modes and an exactly discretised heave step response (:func:`hqcert.metrics.analytic`).

Baseline: the straightforward python-control route — the model with its delays closed by Padé
approximants (order 3) as a ``control.StateSpace``, ``control.frequency_response`` on a
2000-point grid per axis with crossings interpolated on that grid, ``control.step_response``
for the heave fit, and ``control.damp`` for the modes.

Run: ``python benchmarks/bench_analytic_metrics.py [--repeat N]``.
"""

from __future__ import annotations

import argparse
import time
import warnings

import control
import numpy as np

from hqcert.axes import ATTITUDE_AXES
from hqcert.dynamics.linearize import linearize_closed_loop
from hqcert.dynamics.trim import TrimCondition, trim
from hqcert.metrics.analytic import analytic_metrics
from hqcert.metrics.time_domain import heave_fit
from hqcert.model.load import load_model
from hqcert.resources import data_dir

RESPONSE_TYPES = {"pitch": "acah", "roll": "acah", "yaw": "rate"}


def baseline(model) -> dict:
    system = model.rational(3, input_delays=True)
    omega = np.logspace(-1, np.log10(300.0), 2000)
    out = {}
    for axis, (output, pilot) in ATTITUDE_AXES.items():
        siso = system[system.output_labels.index(output), system.input_labels.index(pilot)]
        response = control.frequency_response(siso, omega)
        phase = np.degrees(np.unwrap(np.angle(np.squeeze(response.complex))))
        phase -= 360.0 * np.round(phase[0] / 360.0)
        i135 = np.argmax(phase <= -135.0)
        i180 = np.argmax(phase <= -180.0)
        w180 = omega[i180]
        tau_p = np.radians(-180.0 - np.interp(2 * w180, omega, phase)) / (2 * w180)
        out[axis] = (omega[i135], w180, tau_p)
    heave = system[system.output_labels.index("h_dot"), system.input_labels.index("d_col")]
    t = np.arange(0.0, 6.0, 0.01)
    step = control.step_response(heave, T=t)
    y = np.concatenate([np.zeros(100), np.squeeze(step.outputs)])
    tt = np.arange(y.size) * 0.01
    out["heave"] = heave_fit(tt, y, (tt >= 1.0).astype(float))
    with warnings.catch_warnings():  # damp divides by zero for the neutral (lambda = 0) modes
        warnings.simplefilter("ignore", RuntimeWarning)
        out["modes"] = control.damp(system, doprint=False)
    return out


def timed(func, repeat: int) -> float:
    best = np.inf
    for _ in range(repeat):
        start = time.perf_counter()
        func()
        best = min(best, time.perf_counter() - start)
    return best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7)
    args = parser.parse_args()
    aircraft = load_model(data_dir("models") / "polimi-evtol")
    point = trim(aircraft, TrimCondition())

    def fresh():
        return linearize_closed_loop(aircraft, point)  # new model: no cached forms

    models = [fresh() for _ in range(2 * args.repeat)]
    ours = timed(lambda: analytic_metrics(models.pop(), RESPONSE_TYPES), args.repeat)
    plain = timed(lambda: baseline(models.pop()), args.repeat)
    result = analytic_metrics(fresh(), RESPONSE_TYPES)
    print(
        "case: closed-loop hover model of the reference vehicle "
        f"({len(result.modes)} Padé-closed modes), pitch/roll/yaw bandwidth + heave + modes"
    )
    print(f"hqcert analytic_metrics: {ours * 1e3:7.2f} ms (best of {args.repeat})")
    print(f"python-control baseline: {plain * 1e3:7.2f} ms (best of {args.repeat})")
    print(f"ratio baseline / hqcert: {plain / ours:.1f}x")
    for axis, bw in result.bandwidth.items():
        print(f"  {axis}: omega_BW {bw.omega_bw_rad_s:.4f} rad/s, tau_p {bw.tau_p_s:.4f} s")
    print(f"  heave: T {result.heave.t_hdot_eq_s:.3f} s, tau {result.heave.tau_hdot_eq_s:.3f} s")


if __name__ == "__main__":
    main()
