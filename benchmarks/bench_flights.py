"""The manoeuvres of one flight condition flown one by one against one batch, in the same run.

Case: the bundled plan's hover condition and the manoeuvres its checks ask for (frequency
sweeps in pitch and roll, quickness series in pitch, roll and yaw, full-stick control power,
the heave step, the coupling steps and two turbulence records per level), built by the run's
flight plan (:class:`hqcert.assess.run.ConditionEvidence`). The script flies each manoeuvre alone
(:func:`hqcert.metrics.manoeuvres.fly` of one, as every study flew before) and all of them as one
batch, prints both CPU times (``time.process_time``, which a shared machine disturbs less than the
wall clock), their ratio, and whether every result is the same both ways.

Second case: the nonlinear quickness Monte Carlo of the plan's three quickness checks, N samples
(default 32, the bundled ``nonlinear_samples``) with per-sample pitch inertia and motor time
constant: the three axes flown one at a time (as each check's study flew before) against all
of them in one batch, with the same report.

Run: ``python benchmarks/bench_flights.py [--samples N]``.
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from hqcert.assess.plan import load_plan
from hqcert.assess.run import ConditionEvidence
from hqcert.metrics.manoeuvres import fly, sampled_quickness
from hqcert.model.load import load_model
from hqcert.resources import data_dir
from hqcert.uncertainty.nonlinear import sampled_closed_loop

CONDITION = "hover"


def _plain(value):
    """A study result as JSON-able data (for comparing the two ways of flying)."""
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    return value.to_dict() if hasattr(value, "to_dict") else value


def flights(evidence, aircraft) -> None:
    """The condition's manoeuvres one by one against one batch."""
    manoeuvres = list(evidence.flight_plan().values())
    start = time.process_time()
    alone = [fly(aircraft, evidence.trim, [m])[0] for m in manoeuvres]
    alone_s = time.process_time() - start
    start = time.process_time()
    together = fly(aircraft, evidence.trim, manoeuvres)
    together_s = time.process_time() - start
    same = all(
        json.dumps(_plain(a), default=str) == json.dumps(_plain(b), default=str)
        for a, b in zip(alone, together, strict=True)
    )
    steps = sum(m.t_s.size - 1 for m in manoeuvres)
    longest = max(m.t_s.size - 1 for m in manoeuvres)
    records = sum(m.n_records for m in manoeuvres)
    record_steps = sum(m.n_records * (m.t_s.size - 1) for m in manoeuvres)
    print(f"case: {len(manoeuvres)} manoeuvres, {records} records at {CONDITION}")
    for m in manoeuvres:
        print(f"  {m.label}: {m.n_records} records x {m.t_s.size - 1} steps")
    print(
        f"one by one: {alone_s:6.1f} s CPU ({steps} RK4 steps in {len(manoeuvres)} batches, "
        f"{record_steps / alone_s:.0f} record-steps/s)"
    )
    print(
        f"one batch:  {together_s:6.1f} s CPU ({longest} RK4 steps of {records} records, "
        f"{record_steps / together_s:.0f} record-steps/s)"
    )
    print(f"results identical: {same}")
    print(f"speedup: {alone_s / together_s:.2f}x")


def monte_carlo(evidence, aircraft, checks, n_samples: int) -> None:
    """The quickness Monte Carlo one axis at a time against all axes in one batch."""
    studies = [(c.axis, tuple(c.changes_deg)) for c in checks if c.metric == "quickness"]
    ids = ("mass.inertia.iyy_kg_m2", "lift_rotor_types.lift_propeller.motor.time_constant_s")
    motor = aircraft.lift_rotors[0].kind.motor
    nominal = np.array([aircraft.inertia_kg_m2[1, 1], motor.time_constant_s])
    values = nominal * np.linspace(1.0, 1.2, n_samples)[:, None]

    def flown(group):
        system = sampled_closed_loop(
            aircraft, evidence.trim, ids, values, repeat=sum(len(c) for _, c in group)
        )
        return sampled_quickness(aircraft, evidence.trim, group, system)

    start = time.process_time()
    alone = [flown([study])[0] for study in studies]
    alone_s = time.process_time() - start
    start = time.process_time()
    together = flown(studies)
    together_s = time.process_time() - start
    same = all(
        np.array_equal(a, b, equal_nan=True)
        for pair_a, pair_b in zip(alone, together, strict=True)
        for a, b in zip(pair_a, pair_b, strict=True)
    )
    records = n_samples * sum(len(c) for _, c in studies)
    print(f"case: quickness Monte Carlo, {n_samples} samples, {records} records at {CONDITION}")
    print(f"axis by axis: {alone_s:6.1f} s CPU ({len(studies)} batches)")
    print(f"one batch:    {together_s:6.1f} s CPU")
    print(f"results identical: {same}")
    print(f"speedup: {alone_s / together_s:.2f}x")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=32)
    args = parser.parse_args()
    plan, model_path = load_plan(data_dir("models") / "polimi-evtol" / "plans" / "hover.yaml")
    aircraft = load_model(model_path)
    condition = next(c for c in plan.conditions if c.name == CONDITION)
    evidence = ConditionEvidence(aircraft, condition, plan)
    flights(evidence, aircraft)
    checks = [c for c in plan.checks if c.condition == CONDITION]
    monte_carlo(evidence, aircraft, checks, args.samples)


if __name__ == "__main__":
    main()
