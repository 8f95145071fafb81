"""The scalar metrics of a linear model are a batch of one: equal to the batch sample EXACTLY.

For random stable linear models with input and internal delays and for random perturbations of
the reference aircraft, every number the nominal path computes (bandwidth, ω180, τp, what limits
the bandwidth, the PIO flag, the tracked modes, the closed-loop poles judged for stability,
the heave fit) equals, bit for bit, the number
the Monte Carlo's batched metrics compute for the same sample, and so does the Level of each
(``evaluate`` of the scalar numbers against ``levels`` of the batch columns).
"""

from __future__ import annotations

import numpy as np
import pytest

from hqcert.axes import ATTITUDE_AXES
from hqcert.criteria.library import LEVEL_UNDEFINED, LEVEL_WORSE, evaluate, levels, load_criteria
from hqcert.metrics.analytic import heave_from_linear
from hqcert.metrics.bandwidth import bandwidth
from hqcert.metrics.batch import batch_analytic_metrics, closed_loop_poles
from hqcert.metrics.modes import modes
from hqcert.model.linear import InternalDelay, LinearModel, Signal
from hqcert.model.linear_batch import LinearModelBatch
from test_batch_metrics import BANDWIDTH_KEYS, HEAVE_KEYS, _perturbed

RESPONSE_TYPES = {"pitch": "acah", "roll": "rate", "yaw": "rate"}
BAND_RAD_S = (0.1, 100.0)
N_GRID = 256
#: Criteria judged on both paths: (criterion id, the batch's column prefix).
CRITERIA = (
    ("ads33e.bandwidth.pitch.hover.tracking", "pitch"),
    ("ads33e.bandwidth.roll.hover.tracking", "roll"),
    ("ads33e.heave.hover", "heave"),
)


def _random_model(rng: np.random.Generator) -> LinearModel:
    """A random stable model: 4 attitude/heave channels, input delays and two internal delays.

    The plant without the delay loop is stable (diagonally dominant ``A``) and the loop gain is
    below one at every frequency, so the delayed closed loop is stable whatever the delays.
    """
    n, m, p, k = 6, 4, 4, 2
    A = (
        np.diag(-rng.uniform(1.0, 8.0, n))
        + 0.3 * rng.standard_normal((n, n)) * (1.0 - np.eye(n)) / n
    )
    B = np.zeros((n, m + k))
    B[:, :m] = rng.standard_normal((n, m)) * 3.0
    B[:, m:] = 0.1 * rng.standard_normal((n, k))
    C = np.zeros((p + k, n))
    C[:p] = rng.standard_normal((p, n))
    C[p:] = 0.1 * rng.standard_normal((k, n))
    D = np.zeros((p + k, m + k))
    inputs = tuple(
        Signal(name, "%", float(rng.uniform(0.03, 0.15)))
        for name in ("d_lon", "d_lat", "d_ped", "d_col")
    )
    return LinearModel(
        name="random",
        A=A,
        B=B,
        C=C,
        D=D,
        states=tuple(Signal(f"x{i}", "-") for i in range(n)),
        inputs=inputs,
        outputs=tuple(Signal(s, "rad") for s in ("theta", "phi", "psi", "h_dot")),
        internal_delays=tuple(
            InternalDelay(f"loop{i}", float(rng.uniform(0.01, 0.1))) for i in range(k)
        ),
    )


def _random_batch(seed: int, n: int) -> LinearModelBatch:
    rng = np.random.default_rng(seed)
    models = [_random_model(rng) for _ in range(n)]
    return LinearModelBatch(
        models[0],
        np.stack([mo.A for mo in models]),
        np.stack([mo.B for mo in models]),
        np.stack([mo.C for mo in models]),
        np.stack([mo.D for mo in models]),
        np.stack([[s.delay_s for s in mo.inputs] for mo in models]),
        np.stack([[d.delay_s for d in mo.internal_delays] for mo in models]),
    )


def _equal(batch_value, value, what: str) -> None:
    """Bit-for-bit equality; an undefined scalar (None) is the batch's NaN."""
    np.testing.assert_array_equal(batch_value, np.nan if value is None else value, err_msg=what)


def _separated_modes(model: LinearModel) -> list[complex]:
    """The nominal eigenvalues at least 1e-3 1/s from every other one (a repeated eigenvalue,
    e.g. of identical motors, has no single nearest match)."""
    values = np.array([complex(mo.real, mo.imag) for mo in modes(model)])
    distance = np.abs(values[:, None] - values[None, :])
    np.fill_diagonal(distance, np.inf)
    return [complex(v) for v in values[distance.min(axis=1) > 1e-3]]


def _level(criterion, values: dict) -> int:
    """The Level of :func:`evaluate` of one point, in the codes of :func:`levels`."""
    if any(v is None for v in values.values()):
        return LEVEL_UNDEFINED
    result = evaluate(criterion, values)
    if result.level is not None:
        return result.level
    return LEVEL_UNDEFINED if any(np.isnan(v) for v in values.values()) else LEVEL_WORSE


def _assert_levels_equal(result, scalars: list[dict]) -> None:
    """Levels of the batch columns (the Monte Carlo's form) equal each scalar evaluation."""
    library = load_criteria()
    for criterion_id, prefix in CRITERIA:
        criterion = library.get(criterion_id)
        columns = {q: result.values[f"{prefix}.{q}"] for q in criterion.inputs}
        batch_levels = levels(criterion, columns)
        single = [_level(criterion, {q: s[prefix][q] for q in criterion.inputs}) for s in scalars]
        np.testing.assert_array_equal(batch_levels, single, err_msg=criterion_id)


def _assert_scalar_is_batch(batch: LinearModelBatch) -> None:
    tracked = _separated_modes(batch.nominal)
    assert len(tracked) >= 3
    result = batch_analytic_metrics(
        batch, RESPONSE_TYPES, band_rad_s=BAND_RAD_S, n_grid=N_GRID, tracked_modes=tracked
    )
    scalars = []
    for i in range(batch.n_samples):
        model = batch.model(i)
        scalars.append({})
        for axis, (output, pilot) in ATTITUDE_AXES.items():
            single = bandwidth(
                model.siso_response(output, pilot),
                response_type=RESPONSE_TYPES[axis],
                band_rad_s=BAND_RAD_S,
                n_grid=N_GRID,
            )
            for key in BANDWIDTH_KEYS:
                _equal(result.values[f"{axis}.{key}"][i], getattr(single, key), f"{i} {axis}.{key}")
            assert result.values[f"{axis}.limited_by"][i] == (single.limited_by or "")
            assert result.values[f"{axis}.pio_susceptible"][i] == single.pio_susceptible
            scalars[i][axis] = single.to_dict()
        heave = heave_from_linear(model)
        scalars[i]["heave"] = heave.to_dict()
        for key in HEAVE_KEYS:
            _equal(result.values[f"heave.{key}"][i], getattr(heave, key), f"{i} heave.{key}")
        found = modes(model)
        eigenvalues = np.array([complex(mo.real, mo.imag) for mo in found])
        for j, nominal in enumerate(tracked):
            mode = found[int(np.argmin(np.abs(eigenvalues - nominal)))]
            # a conjugate pair is equally near a real tracked value: compare |imag|
            for key, value in (
                ("real_1_s", mode.real),
                ("omega_n_rad_s", mode.omega_n_rad_s),
                ("zeta", mode.zeta),
            ):
                _equal(result.values[f"mode.{j}.{key}"][i], value, f"{i} mode.{j}.{key}")
            _equal(abs(result.values[f"mode.{j}.imag_rad_s"][i]), abs(mode.imag), f"{i} mode.{j}")
        assert not result.values["unstable"][i]
        _equal(result.values["max_real_part_1_s"][i], max(mo.real for mo in found), f"{i} max")
        _equal(result.values["max_real_part_1_s"][i], closed_loop_poles(model).real.max(), "poles")
    _assert_levels_equal(result, scalars)


@pytest.mark.parametrize("seed", [1, 2])
def test_random_delayed_models_scalar_equals_batch(seed):
    _assert_scalar_is_batch(_random_batch(seed, 4))


@pytest.mark.parametrize("fixture", ["hover", "forward_6ms"])
def test_perturbed_reference_aircraft_scalar_equals_batch(fixture, request):
    _, model = request.getfixturevalue(fixture)
    _assert_scalar_is_batch(_perturbed(model, 4, 20261219))


def test_asked_axes_do_not_change_the_numbers():
    """The channel model serves every attitude axis whichever are asked for: asking for pitch
    alone gives the pitch, heave and mode numbers of asking for all three, bit for bit."""
    batch = _random_batch(3, 4)
    tracked = _separated_modes(batch.nominal)
    every = batch_analytic_metrics(batch, RESPONSE_TYPES, tracked_modes=tracked)
    pitch = batch_analytic_metrics(batch, {"pitch": "acah"}, tracked_modes=tracked)
    assert not any(key.startswith(("roll.", "yaw.")) for key in pitch.values)
    for key, value in pitch.values.items():
        np.testing.assert_array_equal(value, every.values[key], err_msg=key)
