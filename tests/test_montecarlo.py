"""The Monte Carlo: analytic distributions, reproducibility across executors, resume, Levels."""

from __future__ import annotations

import functools
import math

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from hqcert.criteria.library import levels, load_criteria
from hqcert.errors import InputError
from hqcert.metrics.batch import batch_analytic_metrics
from hqcert.model.linear import LinearModel, Signal
from hqcert.statistics import level_probabilities
from hqcert.uncertainty import montecarlo
from hqcert.uncertainty.parametric import from_linear
from hqcert.uncertainty.spec import UncertaintySpec

CHART = "ads33e.bandwidth.pitch.hover.other_mte"  # Level 1/2: tau_p <= 0.2 s for w_BW >= 1.5


def delayed_integrator(delay_s: float = 0.4) -> LinearModel:
    """theta/d_lon = 2 e^(-tau s) / s: phase -90 - w tau [deg], so w180 = pi/(2 tau) exactly,
    the rate bandwidth pi/(4 tau) and the phase delay tau/2."""
    return LinearModel(
        "delayed integrator",
        np.zeros((1, 1)),
        np.array([[2.0]]),
        np.array([[1.0]]),
        np.zeros((1, 1)),
        (Signal("theta", "rad"),),
        (Signal("d_lon", "%", delay_s),),
        (Signal("theta", "rad"),),
    )


def study_of(spec: UncertaintySpec):
    parametric = from_linear(delayed_integrator(), spec.paths)
    design = montecarlo.draw(spec, list(parametric.parameters), list(spec.paths))
    study = montecarlo.LinearStudy(parametric, (("pitch", "rate"),), (0.1, 100.0), 400, 3, ())
    return study, design


def spec_of(**overrides) -> UncertaintySpec:
    data = {
        "seed": 3,
        "samples": 400,
        "sampler": "random",
        "batch_size": 128,
        "parameters": [
            {"path": "delay[d_lon]", "distribution": "uniform", "low": 0.35, "high": 0.45}
        ],
    }
    return UncertaintySpec.model_validate({**data, **overrides})


def test_sampled_metrics_follow_the_closed_form_of_the_delay():
    study, design = study_of(spec_of())
    frame = montecarlo.run(montecarlo.evaluate_linear, study, design, batch_size=128)
    tau = design.values[:, 0]
    np.testing.assert_allclose(frame["pitch.omega_180_rad_s"], math.pi / (2 * tau), rtol=1e-8)
    np.testing.assert_allclose(frame["pitch.omega_bw_rad_s"], math.pi / (4 * tau), rtol=1e-8)
    np.testing.assert_allclose(frame["pitch.tau_p_s"], tau / 2, rtol=1e-6)
    # the distribution of w180 = pi/(2 tau), tau ~ U(a, b): F(w) = (b - pi/(2w)) / (b - a)
    a, b = 0.35, 0.45

    def cdf(w):
        return np.clip((b - math.pi / (2 * np.asarray(w))) / (b - a), 0.0, 1.0)

    assert stats.kstest(frame["pitch.omega_180_rad_s"], cdf).pvalue > 0.01


def test_probability_of_a_case_on_a_boundary_converges_to_its_fraction():
    """tau_p = tau/2 with tau ~ U(0.35, 0.45) straddles the Level 1/2 line tau_p = 0.2 s:
    P(Level 1) = P(tau <= 0.4) = 1/2 exactly (Level 2 otherwise)."""
    criterion = load_criteria().get(CHART)
    estimates = {}
    for n in (256, 4096):
        study, design = study_of(spec_of(samples=n, sampler="sobol"))
        frame = montecarlo.run(montecarlo.evaluate_linear, study, design, batch_size=1024)
        sampled = levels(
            criterion,
            {"omega_bw_rad_s": frame["pitch.omega_bw_rad_s"], "tau_p_s": frame["pitch.tau_p_s"]},
        )
        assert set(np.unique(sampled)) == {1, 2}
        estimates[n] = level_probabilities(sampled, half_width_tolerance=0.02)
    coarse, fine = estimates[256], estimates[4096]
    for result in (coarse, fine):
        assert result.level["1"].low <= 0.5 <= result.level["1"].high
    assert abs(fine.level["1"].p - 0.5) < 0.01
    assert not coarse.converged and fine.converged


@pytest.mark.slow
def test_same_seed_same_numbers_for_any_batch_size_and_executor(tmp_path):
    study, design = study_of(spec_of(samples=96))
    serial = montecarlo.run(montecarlo.evaluate_linear, study, design, batch_size=96)
    for batch_size, executor in ((7, "serial"), (32, "process"), (40, "dask")):
        other = montecarlo.run(
            montecarlo.evaluate_linear,
            study,
            design,
            batch_size=batch_size,
            executor=executor,
            workers=2,
        )
        pd.testing.assert_frame_equal(other, serial, check_exact=True)
    _, other_design = study_of(spec_of(samples=96, seed=4))
    assert not np.array_equal(other_design.values, design.values)


def test_an_interrupted_run_resumes_from_its_saved_batches(tmp_path):
    study, design = study_of(spec_of(samples=100))
    store = tmp_path / "batches"
    full = montecarlo.run(montecarlo.evaluate_linear, study, design, batch_size=25, store=store)
    saved = sorted(store.glob("batch-*.parquet"))
    assert len(saved) == 4 and full.attrs["store"]["reused_batches"] == 0
    saved[2].unlink()  # as if the run had stopped before its third batch
    kept = {p.name: p.stat().st_mtime_ns for p in saved if p.exists()}
    resumed = montecarlo.run(montecarlo.evaluate_linear, study, design, batch_size=25, store=store)
    pd.testing.assert_frame_equal(resumed, full, check_exact=True)
    assert {p.name: p.stat().st_mtime_ns for p in saved if p.name in kept} == kept  # reused
    assert saved[2].exists()  # only the missing batch was evaluated again
    _, other_design = study_of(spec_of(samples=100, seed=9))
    with pytest.raises(InputError, match="another study"):
        montecarlo.run(montecarlo.evaluate_linear, study, other_design, batch_size=25, store=store)


def test_linear_model_paths_are_resolved_or_refused():
    model = delayed_integrator()
    parametric = from_linear(model, ("A[theta,theta]", "B[theta,d_lon]", "delay[d_lon]"))
    batch = parametric.batch(np.array([[-0.5, 3.0, 0.1]]))
    assert batch.A[0, 0, 0] == -0.5 and batch.B[0, 0, 0] == 3.0
    assert batch.input_delay_s[0, 0] == 0.1
    with pytest.raises(InputError, match="is not one of"):
        from_linear(model, ("A[q,theta]",))
    with pytest.raises(InputError, match="unknown linear-model parameter"):
        from_linear(model, ("E[theta,theta]",))
    with pytest.raises(InputError, match="negative"):
        parametric.batch(np.array([[-0.5, 3.0, -0.1]]))


def test_aircraft_response_curves_reproduce_exact_models_between_their_nodes():
    """Inertia and motor lag enter the matrices as 1/p: the curves must follow the exact,
    re-linearised models at samples that are not nodes, jointly too."""
    from hqcert.dynamics.linearize import linearize_closed_loop
    from hqcert.dynamics.trim import TrimCondition, trim
    from hqcert.metrics.bandwidth import bandwidth
    from hqcert.model.load import load_model
    from hqcert.resources import data_dir
    from hqcert.uncertainty.parameters import perturbed
    from hqcert.uncertainty.parametric import from_aircraft, resolve

    aircraft = load_model(data_dir("models") / "polimi-evtol")
    spec = UncertaintySpec.model_validate(
        {
            "seed": 5,
            "samples": 3,
            "sampler": "random",
            "parameters": [
                {
                    "path": "mass.inertia.iyy_kg_m2",
                    "distribution": "uniform",
                    "low": 1.043,
                    "high": 1.3,
                },
                {
                    "path": "lift_rotor_types.lift_propeller.motor.time_constant_s",
                    "distribution": "triangular",
                    "low": 0.03,
                    "high": 0.06,
                },
            ],
        }
    )
    parameters, origins = resolve(aircraft, spec.paths)
    design = montecarlo.draw(spec, parameters, origins)
    parametric = from_aircraft(
        aircraft, TrimCondition(), parameters, design.distributions, joint_values=design.values
    )
    assert max(parametric.curve_error) < 1e-3
    assert parametric.interaction_error < 1e-2
    batch = parametric.batch(design.values)
    for i, row in enumerate(design.values):
        changed = perturbed(aircraft, dict(zip(design.ids, row, strict=True)))
        exact = linearize_closed_loop(changed, trim(changed, TrimCondition()))
        ours = batch.model(i)
        scale = np.abs(exact.A).max()
        assert np.abs(ours.A - exact.A).max() < 1e-2 * scale
        bw = [
            bandwidth(
                m.siso_response("theta", "d_lon"), response_type="acah", band_rad_s=(0.1, 100)
            )
            for m in (ours, exact)
        ]
        assert bw[0].omega_bw_rad_s == pytest.approx(bw[1].omega_bw_rad_s, rel=2e-3)
        assert bw[0].tau_p_s == pytest.approx(bw[1].tau_p_s, rel=5e-3)


def test_sobol_indices_attribute_the_phase_delay_to_the_delay_alone():
    """tau_p = tau/2 does not depend on the gain K: first-order index 1 for tau, 0 for K."""
    from hqcert.assess.uncertainty import sobol_study

    spec = spec_of(
        parameters=[
            {"path": "delay[d_lon]", "distribution": "uniform", "low": 0.35, "high": 0.45},
            {"path": "B[theta,d_lon]", "distribution": "uniform", "low": 1.0, "high": 4.0},
        ],
        sensitivity={"sobol": True, "sobol_base_samples": 128},
    )
    parametric = from_linear(delayed_integrator(), spec.paths)
    design = montecarlo.draw(spec, list(parametric.parameters), list(spec.paths))
    study = montecarlo.LinearStudy(parametric, (("pitch", "rate"),), (0.1, 100.0), 400, 3, ())
    result = sobol_study(study, design, spec, {"c": {"tau_p_s": "pitch.tau_p_s"}})
    indices = result["metrics"]["pitch.tau_p_s"]
    assert indices["delay[d_lon]"]["first"] == pytest.approx(1.0, abs=0.05)
    assert indices["B[theta,d_lon]"]["total"] == pytest.approx(0.0, abs=1e-6)
    assert result["evaluations"] == 128 * 4


def test_an_axis_with_its_own_band_is_searched_in_it_exactly_as_alone():
    # yaw searched in (0.1, 300), pitch in the default band: each column equals the batched
    # metrics computed with that axis's band alone (the nominal check's band), bit for bit
    spec = spec_of(samples=16, batch_size=16)
    two_axes = LinearModel(
        "two delayed integrators",
        np.zeros((2, 2)),
        np.diag([2.0, 3.0]),
        np.eye(2),
        np.zeros((2, 2)),
        (Signal("theta", "rad"), Signal("psi", "rad")),
        (Signal("d_lon", "%", 0.4), Signal("d_ped", "%", 0.01)),
        (Signal("theta", "rad"), Signal("psi", "rad")),
    )
    parametric = from_linear(two_axes, spec.paths)
    design = montecarlo.draw(spec, list(parametric.parameters), list(spec.paths))
    types = (("pitch", "rate"), ("yaw", "rate"))
    study = montecarlo.LinearStudy(
        parametric, types, (0.1, 100.0), 300, 3, (), axis_bands=(("yaw", (0.1, 300.0)),)
    )
    frame = montecarlo.evaluate_linear(study, (0, design.values))
    models = parametric.batch(design.values)
    for axis, band in (("pitch", (0.1, 100.0)), ("yaw", (0.1, 300.0))):
        alone = batch_analytic_metrics(
            models, dict(types), band_rad_s=band, n_grid=300, pade_order=3
        ).to_frame()
        own = [c for c in frame.columns if c.startswith(f"{axis}.")]
        assert own
        pd.testing.assert_frame_equal(
            frame[own].reset_index(drop=True), alone[own].reset_index(drop=True), check_exact=True
        )
    # psi = 3 e^(-0.01 s)/s: omega180 = pi/(2 * 0.01) = 157 rad/s, outside the default band
    assert np.isnan(
        batch_analytic_metrics(models, dict(types), n_grid=300).values["yaw.omega_180_rad_s"]
    ).all()
    assert frame["yaw.omega_180_rad_s"].to_numpy() == pytest.approx(np.pi / 0.02, rel=1e-9)
    assert (
        study.digest()
        != montecarlo.LinearStudy(parametric, types, (0.1, 100.0), 300, 3, ()).digest()
    )


def test_two_bands_for_one_sampled_axis_are_refused():
    from types import SimpleNamespace

    from hqcert.assess.uncertainty import sampled_axis_bands

    def check(id_, band):
        return SimpleNamespace(
            id=id_,
            metric="bandwidth",
            source="analytic",
            axis="pitch",
            condition="hover",
            band_rad_s=band,
        )

    assert sampled_axis_bands([check("a", (0.1, 100.0)), check("b", (0.1, 100.0))]) == ()
    assert sampled_axis_bands([check("a", (0.1, 300.0))]) == (("pitch", (0.1, 300.0)),)
    with pytest.raises(InputError, match="must share one band_rad_s"):
        sampled_axis_bands([check("a", (0.1, 100.0)), check("b", (0.1, 300.0))])


def _judged_study(samples: int):
    """The delayed-integrator study with a bandwidth check judged per batch."""
    from hqcert.assess.uncertainty import Judge
    from hqcert.criteria.similarity import AS_FULL_SIZE

    study, design = study_of(spec_of(samples=samples, sampler="sobol"))
    columns = {"omega_bw_rad_s": "pitch.omega_bw_rad_s", "tau_p_s": "pitch.tau_p_s"}
    judge = Judge("bw", load_criteria().get(CHART), columns, AS_FULL_SIZE)
    return study, design, judge


def test_streamed_statistics_equal_those_of_the_whole_frame(tmp_path, monkeypatch):
    """A study read back from its store a column at a time, judged batch by batch, gives the
    numbers of the whole frame in memory: summaries, Level codes, P(Level), judged values; the
    kept values and the drivers stop at the per-sample limit."""
    from hqcert.assess import uncertainty as assess_mc

    study, design, judge = _judged_study(300)
    frame = montecarlo.run(montecarlo.evaluate_linear, study, design, batch_size=300)
    whole_levels, whole_values = judge(frame)
    monkeypatch.setattr(assess_mc, "PER_SAMPLE_LIMIT", 100)
    batches = montecarlo.stream(
        montecarlo.evaluate_linear,
        study,
        design,
        batch_size=35,
        store=tmp_path,
        consume=functools.partial(assess_mc.judge_batch, (judge,)),
        hold=False,
    )
    assert batches.frames is None and len(batches.partials) == 9
    for part in batches.partials:  # nothing a batch keeps holds on to the batch's arrays
        kept = [part["unstable"], part["bw"][0], *part["bw"][1].values()]
        assert all(v.base is None for v in kept)
    assert assess_mc.metric_summary(batches) == assess_mc.metric_summary(frame)
    judged = assess_mc.merge_judged(batches.partials)
    levels_, values = judged["bw"]
    np.testing.assert_array_equal(levels_, whole_levels)
    np.testing.assert_array_equal(judged["unstable"], frame["unstable"].to_numpy())
    for q, v in values.items():
        np.testing.assert_array_equal(v, whole_values[q][:100])
    unstable = frame["unstable"].to_numpy()
    expected = level_probabilities(whole_levels, 0.025, unstable).to_dict()
    assert level_probabilities(levels_, 0.025, judged["unstable"]).to_dict() == expected
    assert {1, 2} <= set(np.unique(levels_))  # the check straddles the Level 1/2 line


def test_no_more_batches_are_in_flight_than_the_limit():
    from hqcert.uncertainty.executors import run_batches

    taken, yielded = [], []

    def batches():
        for i in range(12):
            taken.append(i)
            yield i, i

    for key, result in run_batches(
        _square, None, batches(), executor="process", workers=2, in_flight=3
    ):
        yielded.append(key)
        assert result == key * key
        assert len(taken) - len(yielded) <= 2  # three taken at most, one of them just yielded
    assert sorted(yielded) == list(range(12))


def _square(shared, batch):
    return batch * batch
