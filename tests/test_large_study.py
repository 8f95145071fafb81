"""A study above the per-sample limit (batches in a temporary store, summaries read back a column
at a time, no per-sample files) gives the numbers of the same study held in memory."""

from __future__ import annotations

import numpy as np

PLAN = """\
schema_version: 1
name: large-study
model: {model}
conditions:
  - {{name: hover, speed_m_s: 0.0, phase: hover, envelope: NFE}}
checks:
  - {{id: pitch-bandwidth-hover, metric: bandwidth, condition: hover, axis: pitch,
     criterion: ads33e.bandwidth.pitch.hover.other_mte}}
  - {{id: roll-bandwidth-hover, metric: bandwidth, condition: hover, axis: roll,
     criterion: ads33e.bandwidth.roll.hover.other_mte}}
uncertainty:
  seed: 5
  samples: 60
  batch_size: 7
  sampler: sobol
  nonlinear_samples: 0
  parameters:
    - {{path: control_laws.computation_delay_s, distribution: uniform, low: 0.01, high: 0.12}}
    - {{path: mass.inertia.iyy_kg_m2, distribution: uniform, low: 1.05, high: 1.25}}
"""


def test_a_study_streamed_through_its_store_equals_the_study_held(tmp_path, monkeypatch):
    from hqcert.assess import uncertainty
    from hqcert.assess.run import run_assessment
    from hqcert.resources import data_dir

    plan = tmp_path / "plan.yaml"
    plan.write_text(PLAN.format(model=data_dir("models") / "polimi-evtol" / "aircraft.yaml"))
    held = run_assessment(plan)
    monkeypatch.setattr(uncertainty, "PER_SAMPLE_LIMIT", 20)
    streamed = run_assessment(plan)

    a, b = held.uncertainty, streamed.uncertainty
    assert a.per_sample_files and not b.per_sample_files
    assert b.metrics == {} and b.csv_files() == {} and "mc-levels-seed5.csv" in a.csv_files()
    assert b.to_dict()["metrics"] == a.to_dict()["metrics"]  # exact, read from the store
    for x, y in zip(held.checks, streamed.checks, strict=True):
        p, q = dict(x.probability), dict(y.probability)
        assert q.pop("drivers_samples") == 20 and p.pop("drivers_samples") == 60
        p.pop("drivers_spearman"), q.pop("drivers_spearman")
        assert q == p and y.passed == x.passed
        np.testing.assert_array_equal(y.samples["levels"], x.samples["levels"])
        for name, values in y.samples.items():
            if name != "levels":
                np.testing.assert_array_equal(values, x.samples[name][:20])
    assert {1, 2} <= {int(v) for v in held.checks[0].samples["levels"]}
