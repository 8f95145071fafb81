"""Batched linear metrics against the per-model functions, closed forms and batching rules."""

from __future__ import annotations

import numpy as np
import pytest

from hqcert.axes import ATTITUDE_AXES
from hqcert.criteria.modes import axis_mode
from hqcert.dynamics.linearize import linearize_closed_loop
from hqcert.dynamics.trim import TrimCondition, trim
from hqcert.errors import InputError
from hqcert.metrics import _batch_reasons as R
from hqcert.metrics._batch_heave import batch_heave_fit, expm_heave_step, heave_grid
from hqcert.metrics._batch_modes import closed_loop
from hqcert.metrics._channel_plan import channel_plan
from hqcert.metrics._channels import Structure
from hqcert.metrics.analytic import heave_from_linear
from hqcert.metrics.bandwidth import bandwidth
from hqcert.metrics.batch import BatchMetrics, batch_analytic_metrics, batch_responses
from hqcert.metrics.modes import modes
from hqcert.model.linear import InternalDelay, LinearModel, Signal
from hqcert.model.linear_batch import LinearModelBatch
from hqcert.model.load import load_model
from hqcert.resources import data_dir

RESPONSE_TYPES = {"pitch": "acah", "roll": "acah", "yaw": "rate"}
BANDWIDTH_KEYS = (
    "omega_bw_rad_s",
    "omega_bw_phase_rad_s",
    "omega_bw_gain_rad_s",
    "omega_180_rad_s",
    "tau_p_s",
)
HEAVE_KEYS = ("k_m_s_per_unit", "t_hdot_eq_s", "tau_hdot_eq_s", "r_squared")
RTOL = 1e-6
N_SAMPLES = 50


# ----------------------------------------------------------------------------- fixtures
@pytest.fixture(scope="module")
def aircraft():
    return load_model(data_dir("models") / "polimi-evtol")


def _perturbed(model: LinearModel, n: int, seed: int) -> LinearModelBatch:
    """``n`` copies with the airframe rows of A and every internal delay perturbed by ~2-3 %."""
    rng = np.random.default_rng(np.random.SeedSequence(seed))
    base = LinearModelBatch.from_model(model, n)
    airframe = [model.state_names.index(s) for s in ("u", "v", "w", "p", "q", "r")]
    A = base.A.copy()
    A[:, airframe, :] *= 1.0 + 0.02 * rng.standard_normal((n, len(airframe), A.shape[2]))
    tau = base.internal_delay_s * (1.0 + 0.03 * rng.standard_normal(base.internal_delay_s.shape))
    return LinearModelBatch(model, A, base.B, base.C, base.D, base.input_delay_s, tau)


def _tracked(model: LinearModel) -> list[complex]:
    """Nominal pitch/roll/yaw modes (where they exist) and the heave (w-dominated real) mode."""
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
    tracked.append(complex(heave.real, 0.0))
    return tracked


def _case(aircraft, speed_m_s: float, seed: int):
    model = linearize_closed_loop(aircraft, trim(aircraft, TrimCondition(speed_m_s=speed_m_s)))
    batch = _perturbed(model, N_SAMPLES, seed)
    tracked = _tracked(model)
    result = batch_analytic_metrics(
        batch, RESPONSE_TYPES, band_rad_s=(0.1, 300.0), tracked_modes=tracked
    )
    return batch, tracked, result


@pytest.fixture(scope="module")
def hover(aircraft):
    return _case(aircraft, 0.0, 20260101)


@pytest.fixture(scope="module")
def forward(aircraft):
    return _case(aircraft, 6.0, 20260102)


def _close(a, b, rtol=RTOL, atol=0.0) -> bool:
    if b is None:
        return bool(np.isnan(a))
    return bool(abs(a - b) <= rtol * abs(b) + atol)


# ----------------------------------------------------------------------------- vs single
@pytest.mark.slow
@pytest.mark.parametrize("case", ["hover", "forward"])
def test_bandwidth_matches_single_function(case, request):
    batch, _, result = request.getfixturevalue(case)
    for i in range(batch.n_samples):
        model = batch.model(i)
        for axis, (output, pilot) in ATTITUDE_AXES.items():
            single = bandwidth(
                model.siso_response(output, pilot),
                response_type=RESPONSE_TYPES[axis],
                band_rad_s=(0.1, 300.0),
                n_grid=256,
            )
            for key in BANDWIDTH_KEYS:
                got = result.values[f"{axis}.{key}"][i]
                # exactly equal with every axis asked for (tests/test_one_engine.py)
                assert _close(got, getattr(single, key), 0.0), (case, i, axis, key, got, single)
            assert result.values[f"{axis}.limited_by"][i] == (single.limited_by or "")
            assert result.values[f"{axis}.pio_susceptible"][i] == single.pio_susceptible


@pytest.mark.parametrize("case", ["hover", "forward"])
def test_heave_matches_single_function(case, request):
    """One engine: every sample's fit equals the per-model fit (a batch of one) exactly."""
    batch, _, result = request.getfixturevalue(case)
    for i in range(batch.n_samples):
        single = heave_from_linear(batch.model(i))
        for key in HEAVE_KEYS:
            got = result.values[f"heave.{key}"][i]
            assert _close(got, getattr(single, key), 0.0), (case, i, key, got, single)


@pytest.mark.parametrize("case", ["hover", "forward"])
def test_modes_match_single_function(case, request):
    batch, tracked, result = request.getfixturevalue(case)
    for i in range(batch.n_samples):
        eigenvalues = np.array([complex(m.real, m.imag) for m in modes(batch.model(i))])
        for j, nominal in enumerate(tracked):
            match = eigenvalues[np.argmin(np.abs(eigenvalues - nominal))]
            assert _close(result.values[f"mode.{j}.real_1_s"][i], match.real)
            assert _close(result.values[f"mode.{j}.omega_n_rad_s"][i], abs(match))
            assert _close(result.values[f"mode.{j}.zeta"][i], -match.real / abs(match))
            assert _close(
                result.values[f"mode.{j}.imag_rad_s"][i], match.imag, atol=1e-9 * abs(match)
            )
        largest = eigenvalues.real.max()
        assert abs(result.values["max_real_part_1_s"][i] - largest) <= 1e-7
        assert not result.values["unstable"][i]
    assert np.all(result.reason_codes["max_real_part_1_s"] == 0)


def test_single_sample_batch_equals_single_functions(aircraft):
    model = linearize_closed_loop(aircraft, trim(aircraft, TrimCondition()))
    tracked = _tracked(model)
    result = batch_analytic_metrics(
        LinearModelBatch.from_model(model, 1),
        RESPONSE_TYPES,
        band_rad_s=(0.1, 300.0),
        tracked_modes=tracked,
    )
    assert result.n_samples == 1
    for axis, (output, pilot) in ATTITUDE_AXES.items():
        single = bandwidth(
            model.siso_response(output, pilot),
            response_type=RESPONSE_TYPES[axis],
            band_rad_s=(0.1, 300.0),
            n_grid=256,
        )
        for key in BANDWIDTH_KEYS:
            assert _close(result.values[f"{axis}.{key}"][0], getattr(single, key), 0.0)
    single = heave_from_linear(model)
    for key in HEAVE_KEYS:
        assert _close(result.values[f"heave.{key}"][0], getattr(single, key), 0.0)
    eigenvalues = np.array([complex(m.real, m.imag) for m in modes(model)])
    for j, nominal in enumerate(tracked):
        match = eigenvalues[np.argmin(np.abs(eigenvalues - nominal))]
        assert _close(result.values[f"mode.{j}.real_1_s"][0], match.real, 1e-9)
        assert _close(result.values[f"mode.{j}.zeta"][0], -match.real / abs(match), 1e-9)


# ----------------------------------------------------------------------------- closed forms
def _delay_integrator_batch(gain: float, taus: np.ndarray, lag_s: float = 0.0):
    """Samples of ``K e^(-τ s) / s`` (or ``/ (s (T s + 1))``) with τ an input delay per sample."""
    if lag_s:
        A = np.array([[0.0, 1.0], [0.0, -1.0 / lag_s]])
        B, C = np.array([[0.0], [gain / lag_s]]), np.array([[1.0, 0.0]])
        states = (Signal("theta", "rad"), Signal("q", "rad/s"))
    else:
        A, B, C = np.zeros((1, 1)), np.array([[gain]]), np.array([[1.0]])
        states = (Signal("theta", "rad"),)
    nominal = LinearModel(
        name="delayed integrator",
        A=A,
        B=B,
        C=C,
        D=np.zeros((1, 1)),
        states=states,
        inputs=(Signal("d_lon", "%", float(taus[0])),),
        outputs=(Signal("theta", "rad"),),
    )
    base = LinearModelBatch.from_model(nominal, taus.size)
    return LinearModelBatch(
        nominal, base.A, base.B, base.C, base.D, taus[:, None], base.internal_delay_s
    )


def test_delayed_integrator_closed_form():
    """K e^(-τ s) / s: ω180 = π / (2τ), ω_BW = ω_BW,phase = π / (4τ), τp = τ / 2."""
    taus = np.linspace(0.05, 0.4, 17)
    result = batch_analytic_metrics(
        _delay_integrator_batch(2.0, taus), {"pitch": "rate"}, band_rad_s=(0.1, 100.0)
    )
    v = result.values
    omega_180 = np.pi / (2 * taus)
    np.testing.assert_allclose(v["pitch.omega_180_rad_s"], omega_180, rtol=1e-12)
    np.testing.assert_allclose(v["pitch.omega_bw_phase_rad_s"], np.pi / (4 * taus), rtol=1e-12)
    np.testing.assert_allclose(
        v["pitch.omega_bw_gain_rad_s"], omega_180 / 10.0 ** (6.0 / 20.0), rtol=1e-12
    )
    np.testing.assert_allclose(v["pitch.omega_bw_rad_s"], np.pi / (4 * taus), rtol=1e-12)
    np.testing.assert_allclose(v["pitch.tau_p_s"], taus / 2, rtol=1e-10)
    assert list(v["pitch.limited_by"]) == ["phase"] * taus.size
    assert not v["pitch.pio_susceptible"].any()
    assert np.all(np.isnan(v["heave.t_hdot_eq_s"]))
    assert set(result.reason("heave.t_hdot_eq_s")) == {R.REASONS[R.HEAVE_NO_CHANNEL]}
    np.testing.assert_array_equal(v["max_real_part_1_s"], 0.0)
    assert not v["unstable"].any()


def test_unusable_grid_is_nan_with_reason():
    """Where ``bandwidth`` raises (phase steps above 90 deg on the grid), the batch says why."""
    taus = np.array([0.1, 0.3])
    result = batch_analytic_metrics(
        _delay_integrator_batch(2.0, taus), {"pitch": "rate"}, band_rad_s=(0.1, 300.0)
    )
    with pytest.raises(InputError, match="increase n_grid"):
        bandwidth(
            _delay_integrator_batch(2.0, taus).model(1).siso_response("theta", "d_lon"),
            band_rad_s=(0.1, 300.0),
            n_grid=256,
        )
    assert np.isfinite(result.values["pitch.omega_bw_rad_s"][0])
    assert np.isnan(result.values["pitch.omega_bw_rad_s"][1])
    assert result.reason("pitch.omega_180_rad_s")[1] == R.REASONS[R.BW_PHASE_TOO_FAST]


def test_undefined_bandwidth_is_nan_with_reason():
    """K / s: the phase never leaves -90 deg; nothing is defined and each NaN says why."""
    result = batch_analytic_metrics(_delay_integrator_batch(1.0, np.zeros(3)), {"pitch": "rate"})
    single = bandwidth(lambda w: 1.0 / (1j * w), band_rad_s=(0.1, 300.0), n_grid=256)
    assert single.omega_bw_rad_s is None
    for key in BANDWIDTH_KEYS:
        assert np.all(np.isnan(result.values[f"pitch.{key}"]))
    assert np.all(result.values["pitch.limited_by"] == "")
    reason = result.reason
    assert set(reason("pitch.omega_bw_phase_rad_s")) == {R.REASONS[R.BW_NO_PHASE_135]}
    assert set(reason("pitch.omega_180_rad_s")) == {R.REASONS[R.BW_NO_PHASE_180]}
    assert set(reason("pitch.tau_p_s")) == {R.REASONS[R.BW_NO_PHASE_180]}
    assert set(reason("pitch.omega_bw_rad_s")) == {R.REASONS[R.BW_RATE_UNDEFINED]}
    with pytest.raises(KeyError, match="unknown quantity"):
        result.reason("pitch.nothing")


def test_phase_bandwidth_practice_without_omega_180():
    """K / (s (T s + 1)) never reaches -180 deg: the rate bandwidth is the phase bandwidth."""
    result = batch_analytic_metrics(
        _delay_integrator_batch(1.5, np.zeros(2), lag_s=0.2), {"pitch": "rate"}
    )
    np.testing.assert_allclose(result.values["pitch.omega_bw_phase_rad_s"], 5.0, rtol=1e-12)
    np.testing.assert_allclose(result.values["pitch.omega_bw_rad_s"], 5.0, rtol=1e-12)
    assert np.all(np.isnan(result.values["pitch.omega_180_rad_s"]))
    assert set(result.reason("pitch.omega_bw_rad_s")) == {R.REASONS[R.BW_PHASE_PRACTICE]}
    assert list(result.values["pitch.limited_by"]) == ["phase", "phase"]


def test_defective_block_uses_the_resolvent_and_matches_bandwidth():
    """K e^(-τ s) / (s (s + 1)²) with a Jordan block: no usable modal form, same numbers."""
    A = np.array([[0.0, 1.0, 0.0], [0.0, -1.0, 1.0], [0.0, 0.0, -1.0]])
    nominal = LinearModel(
        name="jordan",
        A=A,
        B=np.array([[0.0], [0.0], [3.0]]),
        C=np.array([[1.0, 0.0, 0.0]]),
        D=np.zeros((1, 1)),
        states=(Signal("theta", "rad"), Signal("x1"), Signal("x2")),
        inputs=(Signal("d_lon", "%", 0.05),),
        outputs=(Signal("theta", "rad"),),
    )
    taus = np.array([0.02, 0.05, 0.1])
    base = LinearModelBatch.from_model(nominal, taus.size)
    batch = LinearModelBatch(
        nominal, base.A, base.B, base.C, base.D, taus[:, None], base.internal_delay_s
    )
    assert nominal.modal_form is None  # the per-model route also falls back to the resolvent
    result = batch_analytic_metrics(batch, {"pitch": "rate"}, band_rad_s=(0.1, 100.0))
    for i in range(taus.size):
        single = bandwidth(
            batch.model(i).siso_response("theta", "d_lon"), band_rad_s=(0.1, 100.0), n_grid=256
        )
        for key in BANDWIDTH_KEYS:
            assert _close(result.values[f"pitch.{key}"][i], getattr(single, key), 0.0), key


def test_hidden_mode_seen_by_the_heave_channel():
    """Two identical lags driven together by the loop (their difference is hidden from it), the
    collective driving one of them and ḣ seeing it: the hidden mode's residue (contour
    integral) must enter the step response, which then passes the Markov check."""
    a = 4.0
    A = np.array([[-a, 0.0, 0.0], [0.0, -a, 0.0], [1.0, 1.0, -1.5]])
    # inputs: d_col, then w; outputs: h_dot, then z
    B = np.array([[1.0, 2.0], [0.0, 2.0], [0.0, 0.0]])
    C = np.array([[0.3, 0.0, 1.0], [0.0, 0.0, 1.0]])
    D = np.array([[0.0, 0.0], [0.5, 0.0]])
    nominal = LinearModel(
        name="hidden heave mode",
        A=A,
        B=B,
        C=C,
        D=D,
        states=(Signal("r1"), Signal("r2"), Signal("w", "m/s")),
        inputs=(Signal("d_col", "%"),),
        outputs=(Signal("h_dot", "m/s"),),
        internal_delays=(InternalDelay("sensor", 0.02),),
    )
    base = LinearModelBatch.from_model(nominal, 4)
    batch = LinearModelBatch(
        nominal,
        base.A,
        base.B,
        base.C,
        base.D,
        np.array([[0.0], [0.013], [0.0], [0.027]]),  # the input delay's poles join the sum
        np.array([[0.015], [0.02], [0.03], [0.04]]),
    )
    result = batch_analytic_metrics(batch, {})
    assert result.diagnostics["heave_fast"].all()
    for i in range(batch.n_samples):
        single = heave_from_linear(batch.model(i))
        for key in HEAVE_KEYS:
            assert _close(result.values[f"heave.{key}"][i], getattr(single, key), 0.0), (i, key)
        eigenvalues = np.array([complex(m.real, m.imag) for m in modes(batch.model(i))])
        assert abs(result.values["max_real_part_1_s"][i] - eigenvalues.real.max()) < 1e-9


def test_unobserved_approximant_modes_keep_the_fast_heave_path(hover):
    """Equal sensor delays on θ and q = θ̇ (and φ, p): the approximant states keep
    uncontrollable modes at the approximant's poles, where the loop's value is not finite. They
    carry no residue: every sample takes the pole-residue path, and its heave fit equals that of
    the exact zero-order-hold recursion of the Padé-closed heave channel."""
    model = hover[0].nominal
    n = 48
    rng = np.random.default_rng(np.random.SeedSequence(12))
    base = LinearModelBatch.from_model(model, n)
    computation = [i for i, d in enumerate(model.internal_delays) if d.name.startswith("comp")]
    tau = base.internal_delay_s.copy()
    tau[:, computation] = rng.uniform(0.005, 0.02, n)[:, None]  # one computation delay each
    batch = LinearModelBatch(model, base.A, base.B, base.C, base.D, base.input_delay_s, tau)
    result = batch_analytic_metrics(batch, {})
    assert result.diagnostics["heave_fast"].all()
    structure = Structure.of(batch)
    plan = channel_plan(model, structure, [])
    row, col = plan.heave_pair
    a, b, c, d = closed_loop(
        batch.A, batch.B, batch.C, batch.D, tau, structure, plan.heave_states, 3, [row], [col]
    )
    grid = heave_grid(5.0, 0.02)
    y = expm_heave_step(
        a,
        b[:, :, 0],
        c[:, 0, :],
        d[:, 0, 0],
        batch.input_delay_s[:, col],
        3,
        0.02,
        grid["stop"] - grid["n_pad"],
    )
    reference, _ = batch_heave_fit(y, grid, 5.0)
    for key in HEAVE_KEYS:
        np.testing.assert_allclose(result.values[f"heave.{key}"], reference[key], rtol=1e-7)


def test_heave_path_outside_the_loop_uses_the_matrix_exponential():
    """A collective filter upstream of the loop: the step response comes from the exact
    zero-order-hold recursion and equals the per-model fit exactly (with and without an input
    delay in one batch)."""
    A = np.array(
        [[-5.0, 0.0, 0.0, 0.0], [1.0, -4.0, 0.0, 0.0], [0.0, 0.0, -4.0, 0.0], [0.0, 1.0, 1.0, -1.5]]
    )
    B = np.array([[5.0, 0.0], [0.0, 2.0], [0.0, 2.0], [0.0, 0.0]])
    C = np.array([[0.0, 0.3, 0.0, 1.0], [0.0, 0.0, 0.0, 1.0]])
    D = np.array([[0.0, 0.0], [0.2, 0.0]])
    nominal = LinearModel(
        name="filtered collective",
        A=A,
        B=B,
        C=C,
        D=D,
        states=(Signal("filter"), Signal("r1"), Signal("r2"), Signal("w", "m/s")),
        inputs=(Signal("d_col", "%"),),
        outputs=(Signal("h_dot", "m/s"),),
        internal_delays=(InternalDelay("sensor", 0.02),),
    )
    base = LinearModelBatch.from_model(nominal, 3)
    batch = LinearModelBatch(
        nominal,
        base.A,
        base.B,
        base.C,
        base.D,
        np.array([[0.0], [0.01], [0.03]]),
        np.array([[0.015], [0.02], [0.03]]),
    )
    result = batch_analytic_metrics(batch, {})
    assert not result.diagnostics["heave_fast"].any()
    for i in range(batch.n_samples):
        single = heave_from_linear(batch.model(i))
        for key in HEAVE_KEYS:
            assert _close(result.values[f"heave.{key}"][i], getattr(single, key), 0.0), (i, key)


# ----------------------------------------------------------------------------- batching
def test_batch_size_independence(hover):
    batch, tracked, whole = hover
    parts = [
        batch_analytic_metrics(
            batch[a:b], RESPONSE_TYPES, band_rad_s=(0.1, 300.0), tracked_modes=tracked
        )
        for a, b in ((0, 7), (7, 31), (31, batch.n_samples))
    ]
    joined = BatchMetrics.concat(parts)
    assert joined.n_samples == whole.n_samples
    assert list(joined.values) == list(whole.values)
    for key, value in whole.values.items():
        np.testing.assert_array_equal(joined.values[key], value, err_msg=key)
        np.testing.assert_array_equal(joined.reason_codes[key], whole.reason_codes[key])


def test_frame_and_keys(hover):
    batch, tracked, result = hover
    frame = result.to_frame()
    assert len(frame) == batch.n_samples
    expected = {
        f"{axis}.{q}"
        for axis in ATTITUDE_AXES
        for q in (*BANDWIDTH_KEYS, "limited_by", "pio_susceptible")
    }
    expected |= {f"heave.{key}" for key in HEAVE_KEYS}
    expected |= {
        f"mode.{i}.{q}"
        for i in range(len(tracked))
        for q in ("real_1_s", "imag_rad_s", "omega_n_rad_s", "zeta")
    }
    expected |= {"max_real_part_1_s", "unstable"}
    assert set(frame.columns) == expected
    assert frame.index.name == "sample"
    with pytest.raises(ValueError):
        result.values["max_real_part_1_s"][0] = 1.0


# ----------------------------------------------------------------------------- LinearModelBatch
def test_linear_model_batch_round_trip_and_validation(aircraft):
    model = linearize_closed_loop(aircraft, trim(aircraft, TrimCondition()))
    batch = _perturbed(model, 4, 7)
    again = batch.model(2)
    assert again.state_names == model.state_names
    np.testing.assert_array_equal(again.A, batch.A[2])
    assert [d.delay_s for d in again.internal_delays] == list(batch.internal_delay_s[2])
    stacked = LinearModelBatch.from_models([batch.model(i) for i in range(4)], nominal=model)
    np.testing.assert_array_equal(stacked.A, batch.A)
    np.testing.assert_array_equal(stacked.internal_delay_s, batch.internal_delay_s)
    assert batch[1:3].n_samples == 2 and batch[np.array([0, 3])].n_samples == 2
    assert batch[-1].n_samples == 1
    assert not batch.A.flags.writeable
    with pytest.raises(InputError, match="shape"):
        LinearModelBatch(
            model,
            batch.A[:, :3],
            batch.B,
            batch.C,
            batch.D,
            batch.input_delay_s,
            batch.internal_delay_s,
        )
    bad = batch.internal_delay_s.copy()
    bad[1, 2] = -1e-3
    with pytest.raises(InputError, match=">= 0"):
        LinearModelBatch(model, batch.A, batch.B, batch.C, batch.D, batch.input_delay_s, bad)
    with pytest.raises(InputError, match="unknown axes"):
        batch_analytic_metrics(batch, {"heave": "rate"})
    with pytest.raises(InputError, match="response type"):
        batch_analytic_metrics(batch, {"pitch": "fast"})


def test_batch_responses_equal_each_models_own_response(hover):
    """The batch's channel-model responses against each sample's own exact-delay response
    (LinearModel.siso_response: the plant solved at every frequency, a second method)."""
    batch = hover[0]
    omega = np.geomspace(0.3, 60.0, 40)
    responses = batch_responses(batch, omega)
    assert set(responses) == set(ATTITUDE_AXES)
    for axis, (output, pilot) in ATTITUDE_AXES.items():
        assert responses[axis].shape == (batch.n_samples, omega.size)
        for i in range(0, batch.n_samples, 3):
            own = batch.model(i).siso_response(output, pilot)(omega)
            np.testing.assert_allclose(responses[axis][i], own, rtol=1e-9, err_msg=axis)
