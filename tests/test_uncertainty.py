"""Uncertainty specification, sampling, batched Levels and statistics (no model runs)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from pydantic import ValidationError
from scipy import stats

from hqcert.criteria.library import evaluate, levels, load_criteria
from hqcert.errors import InputError
from hqcert.levels import LEVEL_UNDEFINED
from hqcert.model.load import load_model
from hqcert.resources import data_dir
from hqcert.statistics import level_probabilities, rank_correlations, wilson_interval
from hqcert.uncertainty.parameters import expand, perturbed
from hqcert.uncertainty.sampling import correlate, seed_streams, to_values, unit_design
from hqcert.uncertainty.spec import ParameterSpec, UncertaintySpec


@pytest.fixture(scope="module")
def aircraft():
    return load_model(data_dir("models") / "polimi-evtol")


def spec(**overrides) -> UncertaintySpec:
    data = {
        "seed": 7,
        "samples": 512,
        "parameters": [
            {"path": "mass.inertia.iyy_kg_m2", "distribution": "normal", "std_pct": 10},
            {
                "path": "control_laws.sensor_delay_s",
                "distribution": "uniform",
                "low": 0.0,
                "high": 0.01,
            },
        ],
    }
    return UncertaintySpec.model_validate({**data, **overrides})


# ----------------------------------------------------------------------------- specification
@pytest.mark.parametrize(
    ("parameter", "message"),
    [
        ({"distribution": "normal", "std": -1.0}, "greater than 0"),
        ({"distribution": "normal"}, "exactly one of std, std_pct"),
        ({"distribution": "uniform", "low": 2.0, "high": 1.0}, "bounds reversed"),
        ({"distribution": "truncnormal", "std": 1.0, "low": 0.0}, "needs low and high"),
        ({"distribution": "lognormal", "std": 1.0}, "takes"),
        ({"distribution": "triangular", "low": 1.0}, "needs low and high"),
        ({"distribution": "weibull", "std": 1.0}, "Input should be"),
    ],
)
def test_bad_parameter_specifications_are_refused(parameter, message):
    with pytest.raises(ValidationError, match=message):
        ParameterSpec.model_validate({"path": "mass.mass_kg", **parameter})


def test_correlation_groups_are_validated():
    with pytest.raises(ValidationError, match="unknown parameters"):
        spec(correlations=[{"parameters": ["mass.inertia.iyy_kg_m2", "nope"], "rho": 0.5}])
    with pytest.raises(ValidationError, match="not positive definite"):
        spec(
            correlations=[
                {
                    "parameters": ["mass.inertia.iyy_kg_m2", "control_laws.sensor_delay_s"],
                    "matrix": [[1.0, 1.0], [1.0, 1.0]],
                }
            ]
        )


def test_distribution_values_follow_their_definition():
    normal = ParameterSpec(path="x", distribution="normal", std_pct=10).frozen(2.0)
    assert normal.mean() == pytest.approx(2.0) and normal.std() == pytest.approx(0.2)
    uniform = ParameterSpec(path="x", distribution="uniform", half_width_pct=5).frozen(4.0)
    assert (uniform.ppf(0.0), uniform.ppf(1.0)) == pytest.approx((3.8, 4.2))
    tri = ParameterSpec(path="x", distribution="triangular", low=0.0, high=4.0).frozen(1.0)
    assert tri.mean() == pytest.approx((0 + 1 + 4) / 3)
    logn = ParameterSpec(path="x", distribution="lognormal", sigma_log=0.1).frozen(3.0)
    assert logn.median() == pytest.approx(3.0)
    trunc = ParameterSpec(path="x", distribution="truncnormal", std=1, low=-1, high=1).frozen(0)
    assert trunc.cdf(1.0) == 1.0 and trunc.cdf(-1.0) == 0.0
    with pytest.raises(ValueError, match="outside"):
        ParameterSpec(path="x", distribution="triangular", low=0.0, high=1.0).frozen(2.0)


# ----------------------------------------------------------------------------- parameter paths
def test_unknown_and_non_numeric_paths_say_what_is_wrong(aircraft):
    with pytest.raises(InputError, match="no field 'inertiaa'"):
        expand(aircraft, "mass.inertiaa.iyy_kg_m2")
    with pytest.raises(InputError, match="no entry 'canard'"):
        expand(aircraft, "surfaces.canard.dynamic.cm_q_per_rad")
    with pytest.raises(InputError, match="does not address a number"):
        expand(aircraft, "mass.inertia")
    with pytest.raises(InputError, match=r"no breakpoint alpha_deg = 3\.3"):
        expand(aircraft, "surfaces.horizontal_tail.table.cl[alpha_deg=3.3]")


def test_breakpoint_wildcard_expands_to_every_alpha(aircraft):
    alphas = aircraft.surface_tables["horizontal_tail"]["alpha_deg"]
    params = expand(aircraft, "surfaces.horizontal_tail.table.cm[*]")
    assert [p.id for p in params] == [
        f"surfaces.horizontal_tail.table.cm[alpha_deg={a:g}]" for a in alphas
    ]
    assert all(p.nominal == 0.0 for p in params)


def test_perturbed_aircraft_changes_exactly_what_was_asked(aircraft):
    alpha = aircraft.surface_tables["horizontal_tail"]["alpha_deg"]
    changed = perturbed(
        aircraft,
        {
            "mass.inertia.iyy_kg_m2": 1.5,
            "lift_rotor_types.lift_propeller.motor.time_constant_s": 0.06,
            "surfaces.horizontal_tail.table.cl": 1.2,
            f"surfaces.horizontal_tail.table.cm[alpha_deg={alpha[3]:g}]": 0.01,
            "interference.tail.table.delta_moment_nm": 0.5,
        },
    )
    assert changed.spec.mass.inertia.iyy_kg_m2 == 1.5
    assert aircraft.spec.mass.inertia.iyy_kg_m2 != 1.5  # the original is untouched
    assert all(r.kind.motor.time_constant_s == 0.06 for r in changed.lift_rotors)
    base, new = (
        aircraft.surface_tables["horizontal_tail"],
        changed.surface_tables["horizontal_tail"],
    )
    np.testing.assert_array_equal(new["cl"], 1.2 * base["cl"])
    expected_cm = base["cm"].copy()
    expected_cm[3] += 0.01
    np.testing.assert_array_equal(new["cm"], expected_cm)
    np.testing.assert_array_equal(
        changed.interference["tail"].values["delta_moment_nm"],
        0.5 * aircraft.interference["tail"].values["delta_moment_nm"],
    )
    with pytest.raises(InputError, match="make the model invalid"):
        perturbed(aircraft, {"mass.inertia.iyy_kg_m2": -1.0})


# ----------------------------------------------------------------------------- sampling
@pytest.mark.parametrize("sampler", ["sobol", "lhs", "random"])
def test_designs_are_reproducible_and_seed_dependent(sampler):
    a = unit_design(sampler, 300, 3, seed_streams(11)["design"])
    b = unit_design(sampler, 300, 3, seed_streams(11)["design"])
    c = unit_design(sampler, 300, 3, seed_streams(12)["design"])
    np.testing.assert_array_equal(a, b)
    assert not np.allclose(a, c)
    assert np.all((a > 0) & (a < 1))


@pytest.mark.parametrize("sampler", ["sobol", "lhs", "random"])
def test_sampled_marginals_match_their_distribution(sampler):
    dists = [stats.norm(2.0, 0.3), stats.lognorm(0.2, scale=1.5)]
    values = to_values(unit_design(sampler, 4096, 2, seed_streams(3)["design"]), dists)
    for j, dist in enumerate(dists):
        assert stats.kstest(values[:, j], dist.cdf).pvalue > 0.01


@pytest.mark.parametrize("sampler", ["sobol", "lhs", "random"])
def test_rows_drawn_alone_are_those_of_the_whole_design(sampler):
    """A batch draws only its sample range (Sobol fast-forward, PCG64 advance); its rows, through
    the copula and the inverse CDFs, equal those rows of the whole design bit for bit."""
    matrix = np.array([[1.0, 0.6, 0.0], [0.6, 1.0, 0.3], [0.0, 0.3, 1.0]])
    dists = [stats.norm(2.0, 0.3), stats.uniform(0.1, 0.2), stats.lognorm(0.2, scale=1.5)]

    def values(rows=None):
        points = unit_design(sampler, 1000, 3, seed_streams(4)["design"], rows=rows)
        return to_values(correlate(points, matrix), dists)

    whole = values()
    for start, stop in ((0, 1), (1, 2), (0, 1000), (3, 17), (511, 513), (999, 1000), (5, 5)):
        np.testing.assert_array_equal(values((start, stop)), whole[start:stop])
    with pytest.raises(ValueError, match="outside a design"):
        values((10, 1001))


def test_gaussian_copula_gives_the_rank_correlation_of_its_rho():
    rho = 0.6
    matrix = np.array([[1.0, rho], [rho, 1.0]])
    points = correlate(unit_design("sobol", 8192, 2, seed_streams(5)["design"]), matrix)
    spearman = stats.spearmanr(points[:, 0], points[:, 1]).statistic
    assert spearman == pytest.approx(6 / math.pi * math.asin(rho / 2), abs=0.02)
    identity = unit_design("sobol", 64, 2, seed_streams(5)["design"])
    np.testing.assert_array_equal(correlate(identity, np.eye(2)), identity)


# ----------------------------------------------------------------------------- batched Levels
def test_batched_levels_equal_the_scalar_evaluation_for_every_criterion():
    library = load_criteria()
    rng = np.random.default_rng(0)
    for criterion in library.criteria:
        if criterion.table is not None:
            rows = list(criterion.table.rows)
        else:
            rows = [None]
        for row in rows:
            quantities = criterion.inputs
            values = {}
            for q in quantities:
                values[q] = _spread(criterion, q, row, rng)
            values[quantities[0]][:3] = np.nan  # undefined samples
            batched = levels(criterion, values, row=row)
            for i in range(values[quantities[0]].size):
                one = evaluate(criterion, {q: float(values[q][i]) for q in quantities}, row=row)
                expected = LEVEL_UNDEFINED if one.reason and "undefined" in one.reason else None
                if one.level is not None:
                    expected = one.level
                elif expected is None:
                    expected = 0 if "outside the criterion's range" in one.reason else 4
                assert batched[i] == expected, (criterion.id, row, i, one)


def _spread(criterion, quantity, row, rng) -> np.ndarray:
    """Values spanning the criterion's boundaries for one quantity."""
    plane = criterion.chart if criterion.chart is not None else criterion.region
    if plane is not None:
        lo, hi = plane.x_range if quantity == criterion.metric.x else plane.y_range
    else:
        limits = criterion.table.rows[row] if criterion.table is not None else criterion.limits
        bounds = [
            b
            for boundary in (limits.level_1_2, limits.level_2_3, limits.level_3)
            for q, limit in boundary.items()
            if q == quantity
            for b in limit.bounds.values()
        ]
        extent = criterion.applies_when.get(quantity)
        bounds += [b for b in (extent.min, extent.max) if b is not None] if extent else []
        bounds = bounds or [0.0, 1.0]
        lo, hi = min(bounds), max(bounds)
        pad = 0.5 * (hi - lo) + 0.5 * abs(hi) + 0.1
        lo, hi = lo - pad, hi + pad
    return rng.uniform(lo, hi, 400)


# ----------------------------------------------------------------------------- statistics
def test_wilson_interval_against_a_hand_computation():
    # k = 8, n = 10, z = 1.959964: centre (0.8 + z²/20)/(1 + z²/10), half z√(0.016 + z²/400)/(...)
    low, high = wilson_interval(8, 10)
    assert (float(low), float(high)) == pytest.approx((0.490163, 0.943317), abs=2e-6)
    low, high = wilson_interval(0, 50)
    assert float(low) == 0.0
    assert float(high) == pytest.approx(0.071348, abs=2e-6)


def test_level_probabilities_and_convergence():
    sampled = np.array([1] * 700 + [2] * 200 + [3] * 50 + [4] * 30 + [0] * 20, dtype=np.int8)
    result = level_probabilities(sampled, half_width_tolerance=0.05)
    assert result.level["1"].p == 0.7 and result.level["undefined"].p == 0.02
    assert result.at_least["2"].p == pytest.approx(0.9)
    assert result.at_least["3"].p == pytest.approx(0.95)
    assert result.converged
    assert not level_probabilities(sampled[::10], half_width_tolerance=0.05).converged


def test_rank_correlations_find_the_driver():
    rng = np.random.default_rng(1)
    x = rng.normal(size=(2000, 3))
    metric = np.exp(x[:, 1]) + 0.05 * rng.normal(size=2000)  # monotone in x1 only
    rho = rank_correlations(x, metric)
    assert rho[1] > 0.95 and abs(rho[0]) < 0.1 and abs(rho[2]) < 0.1
    assert np.isnan(rank_correlations(x, np.ones(2000))).all()


# ----------------------------------------------------------------------------- nonlinear batch
@pytest.mark.slow
def test_sampled_quickness_equals_the_study_of_each_perturbed_aircraft(aircraft):
    """Per-sample inertia and motor lag in one batch = separate runs of perturbed aircraft; the
    pitch and roll studies flown in one batch give each axis what it gives flown alone."""
    from hqcert.dynamics.trim import TrimCondition, trim
    from hqcert.metrics.manoeuvres import quickness_study, sampled_quickness
    from hqcert.uncertainty.nonlinear import sampled_closed_loop

    ids = ("mass.inertia.iyy_kg_m2", "lift_rotor_types.lift_propeller.motor.time_constant_s")
    values = np.array([[1.043, 0.04], [1.4, 0.07]])
    changes, roll_changes = (5.0, 15.0), (12.0,)
    point = trim(aircraft, TrimCondition())
    both = sampled_closed_loop(aircraft, point, ids, values, repeat=3)
    (change, quick), roll = sampled_quickness(
        aircraft, point, [("pitch", changes), ("roll", roll_changes)], both
    )
    alone = sampled_closed_loop(aircraft, point, ids, values, repeat=1)
    (roll_alone,) = sampled_quickness(aircraft, point, [("roll", roll_changes)], alone)
    np.testing.assert_array_equal(roll[1], roll_alone[1])
    np.testing.assert_array_equal(roll[0], roll_alone[0])
    for i, row in enumerate(values):
        changed = perturbed(aircraft, dict(zip(ids, row, strict=True)))
        study = quickness_study(changed, trim(changed, TrimCondition()), "pitch", changes)
        for k, p in enumerate(study.points):
            assert change[i, k] == pytest.approx(p.min_change_deg, rel=1e-9)
            assert quick[i, k] == pytest.approx(p.q_per_s, rel=1e-9)
    assert quick[1, 0] < quick[0, 0]  # more inertia and motor lag: less quick


def test_unphysical_sampled_inertia_is_refused(aircraft):
    from hqcert.dynamics.trim import TrimCondition, trim
    from hqcert.uncertainty.nonlinear import sampled_closed_loop

    point = trim(aircraft, TrimCondition())
    with pytest.raises(InputError, match="not physical"):
        sampled_closed_loop(aircraft, point, ("mass.inertia.izz_kg_m2",), np.array([[5.0]]))
    with pytest.raises(InputError, match="cannot vary"):
        sampled_closed_loop(aircraft, point, ("mass.mass_kg",), np.array([[7.0]]))


def _counted_trims(monkeypatch):
    import hqcert.uncertainty.parametric as parametric

    calls = []
    real_trim = parametric.trim

    def counted(changed, condition):
        calls.append(changed)
        return real_trim(changed, condition)

    monkeypatch.setattr(parametric, "trim", counted)
    return calls


@pytest.mark.parametrize(
    ("path", "spread", "retrimmed"),
    [
        ("mass.inertia.ixx_kg_m2", {"distribution": "uniform", "low": 0.8, "high": 0.9}, False),
        ("surfaces.horizontal_tail.table.cl", {"distribution": "normal", "std_pct": 10}, True),
    ],
)
def test_response_curve_retrims_only_where_the_trim_can_move(
    aircraft, monkeypatch, path, spread, retrimmed
):
    """A response curve re-trims each node but the nominal one (whose change is zero by
    definition), and the spline check's two points, for a parameter that moves the trim (a
    table); an inertia or motor time constant enters no steady force or moment, so its nodes
    are linearised at the nominal trim: one trim in all, the nominal one."""
    import hqcert.uncertainty.parametric as parametric
    from hqcert.dynamics.trim import TrimCondition

    spec = ParameterSpec.model_validate({"path": path, **spread})
    (parameter,) = expand(aircraft, spec.path)
    distribution = spec.frozen(parameter.nominal)
    nodes = parametric._nodes(parameter, distribution)
    assert parameter.nominal in nodes
    calls = _counted_trims(monkeypatch)
    model = parametric.from_aircraft(aircraft, TrimCondition(), [parameter], [distribution])
    others = (nodes.size - 1) + len(parametric.CHECK_QUANTILES)
    assert len(calls) == 1 + (others if retrimmed else 0)
    at = int(np.flatnonzero(nodes == parameter.nominal)[0])
    for name in parametric.MATRICES:
        assert not model.curves[0][1][name][at].any()


@pytest.mark.parametrize(
    ("path", "value"),
    [
        ("mass.inertia.ixx_kg_m2", 0.95),
        ("mass.inertia.iyy_kg_m2", 1.25),
        ("lift_rotor_types.lift_propeller.motor.time_constant_s", 0.06),
    ],
)
def test_an_inertia_or_motor_lag_leaves_the_trim_and_the_model_at_it_unchanged(
    aircraft, path, value
):
    """The premise of linearising such a parameter's nodes at the nominal trim: the re-trimmed
    aircraft trims where the nominal does (to the solver's tolerance) and its model there is
    the model at the nominal trim."""
    from hqcert.dynamics.linearize import linearize_closed_loop
    from hqcert.dynamics.trim import TrimCondition, trim

    nominal = trim(aircraft, TrimCondition())
    changed = perturbed(aircraft, {path: value})
    moved = trim(changed, TrimCondition())
    for name in ("x_vehicle", "virtual_n_nm", "pusher_omega_rad_s"):
        np.testing.assert_allclose(
            getattr(moved.point, name), getattr(nominal.point, name), rtol=1e-8, atol=1e-9
        )
    at_nominal = linearize_closed_loop(changed, nominal)
    retrimmed = linearize_closed_loop(changed, moved)
    for name in ("A", "B", "C", "D"):
        exact, used = np.asarray(getattr(retrimmed, name)), np.asarray(getattr(at_nominal, name))
        assert np.abs(used - exact).max() <= 1e-6 * max(1.0, np.abs(exact).max())
    assert not np.array_equal(at_nominal.A, linearize_closed_loop(aircraft, nominal).A)
