"""Batched RK4 with delay lines and the solve_ivp reference, against closed-form solutions."""

import re

import numpy as np
import pytest

from hqcert.dynamics.integrate import (
    IntegratorSettings,
    TimeHistory,
    simulate_rk4,
    simulate_solve_ivp,
)
from hqcert.errors import AnalysisError, InputError


class Oscillators:
    """q'' = -ω² q per sample; states (q, q'), no inputs, no delays."""

    n_states, n_inputs, n_delays = 2, 0, 0
    delays_s = np.zeros(0)

    def __init__(self, omega_rad_s):
        self.omega_rad_s = np.asarray(omega_rad_s, dtype=float)

    def sample(self, i):
        return Oscillators(self.omega_rad_s[i : i + 1])

    def derivative(self, t, x, u, w):
        return np.column_stack([x[:, 1], -(self.omega_rad_s**2) * x[:, 0]])

    def delay_inputs(self, t, x, u, w):
        return w


class FirstOrderLag:
    """x' = (u - x) / T."""

    n_states, n_inputs, n_delays = 1, 1, 0
    delays_s = np.zeros(0)

    def __init__(self, time_constant_s):
        self.time_constant_s = time_constant_s

    def derivative(self, t, x, u, w):
        return (u - x) / self.time_constant_s

    def delay_inputs(self, t, x, u, w):
        return w


class DelayedDecay:
    """x'(t) = -k x(t - τ) through one delay line: z = x, x' = -k w."""

    n_states, n_inputs, n_delays = 1, 0, 1

    def __init__(self, k, delays_s):
        self.k, self.delays_s = k, np.asarray(delays_s, dtype=float)

    def derivative(self, t, x, u, w):
        return -self.k * w

    def delay_inputs(self, t, x, u, w):
        return x.copy()


class SensorController:
    """x' = w_c with a sensor delay line z_s = x and a controller line z_c = -k w_s.

    With a zero controller delay this is x'(t) = -k x(t - τ_sensor); with both delays zero it
    is x' = -k x, which needs two zero-delay passes (w_s from x, then w_c from w_s).
    """

    n_states, n_inputs, n_delays = 1, 0, 2

    def __init__(self, k, delays_s):
        self.k, self.delays_s = k, np.asarray(delays_s, dtype=float)

    def derivative(self, t, x, u, w):
        return w[:, 1:2]

    def delay_inputs(self, t, x, u, w):
        return np.column_stack([x[:, 0], -self.k * w[:, 0]])


class Pendulums:
    """θ'' = -(g/L) sin θ + u with zero-delay sensing w = θ; L per sample."""

    n_states, n_inputs, n_delays = 2, 1, 1
    delays_s = np.zeros(1)

    def __init__(self, length_m):
        self.length_m = np.asarray(length_m, dtype=float)

    def sample(self, i):
        return Pendulums(self.length_m[i : i + 1])

    def derivative(self, t, x, u, w):
        return np.column_stack([x[:, 1], -9.81 / self.length_m * np.sin(w[:, 0]) + u[:, 0]])

    def delay_inputs(self, t, x, u, w):
        return x[:, :1].copy()


class Blowup:
    """x' = x², which reaches infinity at t = 1 from x(0) = 1."""

    n_states, n_inputs, n_delays = 1, 0, 0
    delays_s = np.zeros(0)

    def derivative(self, t, x, u, w):
        return x**2

    def delay_inputs(self, t, x, u, w):
        return w


def no_inputs(t_s):
    return np.zeros((t_s.size, 0))


def exact_delayed_decay(t, k, tau):
    """Method of steps for x' = -k x(t - τ), x = 1 for t <= 0, on [0, 3τ]."""
    x = 1.0 - k * t
    x = x + np.where(t > tau, k**2 * (t - tau) ** 2 / 2.0, 0.0)
    return x - np.where(t > 2 * tau, k**3 * (t - 2 * tau) ** 3 / 6.0, 0.0)


def interpolation_error(t, k, tau, h):
    """RK4 minus exact for x' = -k x(t - τ) when τ is a multiple of h.

    Up to 2τ the solution is a polynomial that RK4 and the linear delay line reproduce exactly.
    On [2τ, 3τ] the midpoint stages read x(t - τ) ∈ [τ, 2τ], where x'' = k², from a linear
    interpolation that is k² h²/8 too high; Simpson's weights 4/6 give -k³ h³/12 per step.
    """
    return -np.where(t > 2 * tau, k**3 * h**2 * (t - 2 * tau) / 12.0, 0.0)


def test_oscillator_batch_matches_closed_form_at_fourth_order():
    omega = np.array([1.0, 2.0, 3.0])
    x0 = np.column_stack([np.ones(3), np.zeros(3)])
    errors = []
    for h in (0.02, 0.01):
        t = np.linspace(0.0, 10.0, round(10.0 / h) + 1)
        result = simulate_rk4(Oscillators(omega), x0, np.zeros((3, 0)), t, no_inputs(t))
        exact = np.stack(
            [np.cos(np.outer(omega, t)), -omega[:, None] * np.sin(np.outer(omega, t))], axis=-1
        )
        assert result.x.shape == exact.shape == (3, t.size, 2)
        errors.append(np.max(np.abs(result.x - exact), axis=(1, 2)))
    assert np.all(errors[1] < 1e-5)
    ratio = errors[0] / errors[1]
    assert np.all((ratio > 12.0) & (ratio < 20.0)), ratio


def test_first_order_lag_follows_step_and_ramp_with_per_sample_inputs():
    time_constant_s, t_corner_s = 0.5, 1.0
    t = np.linspace(0.0, 3.0, 601)
    step = np.array([1.0, -0.5])  # u jumps from the initial x = 0 to this value at t = 0
    slope = np.array([2.0, 0.7])  # then ramps until t_corner_s and holds
    u = step[:, None] + slope[:, None] * np.minimum(t, t_corner_s)[None, :]
    result = simulate_rk4(
        FirstOrderLag(time_constant_s), np.zeros((2, 1)), np.zeros((2, 0)), t, u[:, :, None]
    )

    def ramp_response(t_s):
        decay = np.exp(-t_s / time_constant_s)
        return step[:, None] * (1 - decay) + slope[:, None] * (t_s - time_constant_s * (1 - decay))

    x_corner = ramp_response(np.array([t_corner_s]))
    u_hold = step + slope * t_corner_s
    exact = np.where(
        t <= t_corner_s,
        ramp_response(t),
        u_hold[:, None]
        + (x_corner - u_hold[:, None]) * np.exp(-(t - t_corner_s) / time_constant_s),
    )
    np.testing.assert_allclose(result.x[:, :, 0], exact, atol=1e-9)
    np.testing.assert_array_equal(result.u[:, :, 0], u)


def test_shared_input_is_broadcast_to_every_sample():
    t = np.linspace(0.0, 1.0, 101)
    u = np.sin(3.0 * t)[:, None]
    result = simulate_rk4(FirstOrderLag(0.2), np.zeros((4, 1)), np.zeros((4, 0)), t, u)
    assert result.u.shape == (4, t.size, 1)
    np.testing.assert_array_equal(result.x[0], result.x[3])
    assert np.max(np.abs(result.x)) > 0.1


@pytest.mark.parametrize("steps_per_delay", [10, 1])
def test_delay_line_matches_method_of_steps(steps_per_delay):
    k, tau = 1.3, 0.4
    h = tau / steps_per_delay
    t = np.linspace(0.0, 3 * tau, 3 * steps_per_delay + 1)
    result = simulate_rk4(DelayedDecay(k, [tau]), np.ones((1, 1)), np.ones((1, 1)), t, no_inputs(t))
    x = result.x[0, :, 0]
    exact = exact_delayed_decay(t, k, tau)
    np.testing.assert_allclose(x - exact, interpolation_error(t, k, tau, h), atol=1e-13)
    assert np.max(np.abs(x - exact)) > 1e-4  # the interpolation error is really there
    # the delayed signal is the state τ earlier (1 before t = τ)
    np.testing.assert_allclose(result.w[0, :, 0], np.interp(t - tau, t, x, left=1.0), atol=1e-13)


def test_per_sample_delays_match_each_samples_own_solution():
    k, h = 1.3, 0.01
    tau = np.array([0.1, 0.25, 0.4])  # multiples of h
    t = np.linspace(0.0, 1.2, 121)
    system = DelayedDecay(k, tau[:, None])
    result = simulate_rk4(system, np.ones((3, 1)), np.ones((3, 1)), t, no_inputs(t))
    for i, tau_i in enumerate(tau):
        inside = t <= 3 * tau_i + 1e-12
        expected = exact_delayed_decay(t, k, tau_i) + interpolation_error(t, k, tau_i, h)
        np.testing.assert_allclose(result.x[i, inside, 0], expected[inside], atol=1e-12)


def test_delay_not_a_multiple_of_the_step_converges_at_second_order():
    k, tau = 1.3, 0.4
    errors = []
    for h in (tau / 7.3, tau / 14.6):
        t = np.arange(round(3 * tau / h) + 1) * h
        result = simulate_rk4(
            DelayedDecay(k, [tau]), np.ones((1, 1)), np.ones((1, 1)), t, no_inputs(t)
        )
        errors.append(np.max(np.abs(result.x[0, :, 0] - exact_delayed_decay(t, k, tau))))
    assert errors[1] < 1e-3
    assert 3.0 < errors[0] / errors[1] < 5.0


def test_zero_delay_chain_equals_undelayed_system():
    k = 2.0
    t = np.linspace(0.0, 2.0, 201)
    result = simulate_rk4(
        SensorController(k, [0.0, 0.0]), np.ones((1, 1)), np.zeros((1, 2)), t, no_inputs(t)
    )
    np.testing.assert_allclose(result.x[0, :, 0], np.exp(-k * t), rtol=1e-8)
    np.testing.assert_allclose(result.w[0], np.column_stack([np.exp(-k * t), -k * np.exp(-k * t)]))
    lagging = simulate_rk4(
        SensorController(k, [0.0, 0.0]),
        np.ones((1, 1)),
        np.zeros((1, 2)),
        t,
        no_inputs(t),
        zero_delay_passes=1,
    )
    assert np.max(np.abs(lagging.x[0, :, 0] - np.exp(-k * t))) > 1e-4


def test_sensor_delay_feeding_zero_delay_controller_per_sample():
    # sample 0: 0.2 s sensor delay; sample 1: no delay at all
    k, tau = 1.3, 0.2
    t = np.linspace(0.0, 3 * tau, 61)
    h = t[1] - t[0]
    system = SensorController(k, [[tau, 0.0], [0.0, 0.0]])
    z0 = np.array([[1.0, -k], [1.0, -k]])
    result = simulate_rk4(system, np.ones((2, 1)), z0, t, no_inputs(t))
    expected = exact_delayed_decay(t, k, tau) + interpolation_error(t, k, tau, h)
    np.testing.assert_allclose(result.x[0, :, 0], expected, atol=1e-12)
    np.testing.assert_allclose(result.x[1, :, 0], np.exp(-k * t), rtol=1e-8)


def test_rk4_agrees_with_solve_ivp_on_nonlinear_pendulums():
    length_m = np.array([0.5, 1.0, 2.0])
    t = np.linspace(0.0, 4.0, 801)
    u = np.where(t < 1.0, 0.5 * t, 0.5)[:, None]  # torque ramp with a corner at a grid time
    x0 = np.column_stack([[0.3, 1.0, 2.5], [0.0, -0.5, 0.2]])
    z0 = x0[:, :1]
    rk4 = simulate_rk4(Pendulums(length_m), x0, z0, t, u)
    reference = simulate_solve_ivp(Pendulums(length_m), x0, z0, t, u, method="DOP853")
    scale = np.max(np.abs(reference.x), axis=1, keepdims=True)
    assert np.max(np.abs(rk4.x - reference.x) / scale) < 1e-6
    np.testing.assert_allclose(reference.w[:, :, 0], reference.x[:, :, 0])
    np.testing.assert_allclose(rk4.w, reference.w, atol=1e-6)
    # the pendulums really differ and really swing
    assert np.ptp(reference.x[:, :, 0], axis=1).min() > 0.5
    assert not np.allclose(reference.x[0], reference.x[2], atol=0.1)


def test_solve_ivp_reference_matches_closed_form():
    omega = np.array([1.0, 2.5])
    t = np.linspace(0.0, 5.0, 101)
    x0 = np.column_stack([np.ones(2), np.zeros(2)])
    result = simulate_solve_ivp(Oscillators(omega), x0, np.zeros((2, 0)), t, no_inputs(t))
    np.testing.assert_allclose(result.x[:, :, 0], np.cos(np.outer(omega, t)), atol=1e-8)


def test_results_carry_settings_for_provenance():
    t = np.linspace(0.0, 1.0, 11)
    args = (FirstOrderLag(0.5), np.zeros((1, 1)), np.zeros((1, 0)), t, np.ones((11, 1)))
    rk4 = simulate_rk4(*args, zero_delay_passes=3)
    reference = simulate_solve_ivp(*args, method="Radau", rtol=1e-8, atol=1e-10)
    assert isinstance(rk4, TimeHistory)
    assert rk4.settings == IntegratorSettings("rk4", pytest.approx(0.1), None, None, 3)
    assert reference.settings.to_dict() == {
        "method": "Radau",
        "dt_s": pytest.approx(0.1),
        "rtol": 1e-8,
        "atol": 1e-10,
        "zero_delay_passes": 2,
    }


def test_non_uniform_grid_is_rejected():
    t = np.array([0.0, 0.1, 0.2, 0.31])
    with pytest.raises(InputError, match="uniformly spaced"):
        simulate_rk4(FirstOrderLag(0.5), np.zeros((1, 1)), np.zeros((1, 0)), t, np.ones((4, 1)))


@pytest.mark.parametrize(
    ("x0", "z0", "u", "message"),
    [
        (np.zeros(1), np.zeros((1, 1)), np.zeros((11, 0)), r"x0 has shape \(1,\)"),
        (np.zeros((2, 1)), np.zeros((1, 1)), np.zeros((11, 0)), r"z0 has shape \(1, 1\)"),
        (np.zeros((2, 1)), np.zeros((2, 1)), np.zeros((10, 0)), r"u has shape \(10, 0\)"),
        (np.zeros((2, 1)), np.zeros((2, 1)), np.zeros((3, 11, 0)), r"u has shape \(3, 11, 0\)"),
    ],
)
def test_wrong_shapes_are_named(x0, z0, u, message):
    t = np.linspace(0.0, 1.0, 11)
    with pytest.raises(InputError, match=message):
        simulate_rk4(DelayedDecay(1.0, [0.1]), x0, z0, t, u)


def test_wrong_per_sample_delay_shape_is_named():
    t = np.linspace(0.0, 1.0, 11)
    system = DelayedDecay(1.0, [[0.1], [0.2], [0.3]])
    with pytest.raises(InputError, match=r"delays_s has shape \(3, 1\)"):
        simulate_rk4(system, np.ones((2, 1)), np.ones((2, 1)), t, no_inputs(t))


def test_wrong_system_output_shape_is_named():
    class Flat(FirstOrderLag):
        def derivative(self, t, x, u, w):
            return (u - x)[:, 0]

    t = np.linspace(0.0, 1.0, 11)
    with pytest.raises(InputError, match=r"system.derivative returned shape \(1,\)"):
        simulate_rk4(Flat(0.5), np.zeros((1, 1)), np.zeros((1, 0)), t, np.ones((11, 1)))


def test_step_larger_than_smallest_delay_says_largest_allowed_step():
    t = np.linspace(0.0, 1.0, 11)  # h = 0.1 s
    system = DelayedDecay(1.0, [[0.2], [0.05]])
    with pytest.raises(InputError, match=r"largest allowed step is 0\.05 s"):
        simulate_rk4(system, np.ones((2, 1)), np.ones((2, 1)), t, no_inputs(t))


def test_negative_delay_is_rejected():
    t = np.linspace(0.0, 1.0, 11)
    with pytest.raises(InputError, match="delays_s must be finite and >= 0"):
        simulate_rk4(DelayedDecay(1.0, [-0.2]), np.ones((1, 1)), np.ones((1, 1)), t, no_inputs(t))


def test_solve_ivp_reference_rejects_positive_delays():
    t = np.linspace(0.0, 1.0, 11)
    with pytest.raises(InputError, match="solve_ivp reference supports zero delays only"):
        simulate_solve_ivp(
            DelayedDecay(1.0, [0.2]), np.ones((1, 1)), np.ones((1, 1)), t, no_inputs(t)
        )


def test_divergence_names_time_and_sample():
    t = np.linspace(0.0, 2.0, 201)
    x0 = np.array([[0.1], [1.0], [0.2]])  # only sample 1 reaches the singularity before t = 2
    with pytest.raises(AnalysisError, match=r"non-finite at t = \S+ s") as error:
        simulate_rk4(Blowup(), x0, np.zeros((3, 0)), t, no_inputs(t))
    time_s = float(re.search(r"t = (\S+) s", str(error.value)).group(1))
    assert 1.0 < time_s < 1.5
    assert str(error.value).endswith("1 sample(s): 1")


def test_solve_ivp_reference_needs_sample_for_per_sample_parameters():
    t = np.linspace(0.0, 1.0, 11)
    system = FirstOrderLag(np.array([[0.2], [0.5]]))  # time constant per sample, no sample(i)
    with pytest.raises(InputError, match=r"returned shape \(2, 1\).*for sample 0.*sample\(i\)"):
        simulate_solve_ivp(system, np.zeros((2, 1)), np.zeros((2, 0)), t, np.ones((11, 1)))


def test_solve_ivp_failure_is_an_analysis_error():
    t = np.linspace(0.0, 2.0, 201)
    with pytest.raises(AnalysisError, match=r"solve_ivp \(RK45\) failed for sample 0"):
        simulate_solve_ivp(Blowup(), np.ones((1, 1)), np.zeros((1, 0)), t, no_inputs(t))


class DecayPerSample:
    """x'(t) = -k x(t - τ) with one k per sample."""

    n_states, n_inputs, n_delays = 1, 0, 1

    def __init__(self, k, tau_s):
        self.k, self.delays_s = np.asarray(k, dtype=float), np.array([tau_s])
        self.sizes = []  # the batch size of every derivative call

    def derivative(self, t, x, u, w):
        self.sizes.append(x.shape[0])
        return -self.k[:, None] * w

    def delay_inputs(self, t, x, u, w):
        return x


class SplitDecay(DecayPerSample):
    """:class:`DecayPerSample` with ``rows``: records that end leave the batch."""

    def rows(self, index):
        out = SplitDecay(self.k[index], self.delays_s[0])
        out.sizes = self.sizes
        return out


@pytest.mark.parametrize("split", [False, True])
def test_records_of_different_lengths_in_one_batch_equal_each_flown_alone(split):
    """A sample integrated for fewer steps than the grid: its states up to its last step are
    those of the short grid alone (bit for bit), then held; a system with ``rows`` lets the
    finished samples leave the batch, one without keeps them in, held."""
    t = np.linspace(0.0, 2.0, 401)
    k = np.array([1.0, 2.0, 3.0])
    steps = np.array([400, 150, 37])
    x0 = np.ones((3, 1))

    def system(k):
        return (SplitDecay if split else DecayPerSample)(k, 0.02)

    batch_system = system(k)
    batch = simulate_rk4(batch_system, x0, x0, t, no_inputs(t), n_steps=steps)
    for i, n in enumerate(steps):
        short = t[: n + 1]
        alone = simulate_rk4(system(k[i : i + 1]), x0[:1], x0[:1], short, no_inputs(short))
        np.testing.assert_array_equal(batch.x[i, : n + 1], alone.x[0])
        np.testing.assert_array_equal(batch.w[i, : n + 1], alone.w[0])
        np.testing.assert_array_equal(batch.x[i, n:, 0], batch.x[i, n, 0])
    assert 0.1 < batch.x[0, -1, 0] < 0.2  # the full record is really integrated (~exp(-2))
    if split:  # 3 samples for 37 steps, 2 up to step 150, then 1
        sizes = np.array(batch_system.sizes[1:])  # after the shape check of the first call
        assert np.count_nonzero(sizes == 3) == 4 * 37
        assert np.count_nonzero(sizes == 2) == 4 * (150 - 37)
        assert np.count_nonzero(sizes == 1) == 4 * (400 - 150)


def test_held_samples_do_not_count_as_diverged():
    """A sample past its last step is not integrated, so it cannot diverge there."""
    t = np.linspace(0.0, 1.0, 101)
    x0 = np.array([[1.0], [1.0]])
    growth = DelayedDecay(-5000.0, [0.0])  # x' = 5000 x overflows within the grid
    with pytest.raises(AnalysisError, match="sample"):
        simulate_rk4(growth, x0, np.ones((2, 1)), t, no_inputs(t))
    held = simulate_rk4(growth, x0, np.ones((2, 1)), t, no_inputs(t), n_steps=np.array([3, 5]))
    assert np.all(np.isfinite(held.x))
    np.testing.assert_array_equal(held.x[0, 3:, 0], held.x[0, 3, 0])


@pytest.mark.parametrize(
    "steps", [np.array([1, 2]), np.array([1.0, 2.0, 3.0]), np.array([-1, 2, 3])]
)
def test_bad_step_counts_are_refused(steps):
    t = np.linspace(0.0, 1.0, 11)
    with pytest.raises(InputError, match="n_steps"):
        simulate_rk4(
            Oscillators(np.ones(3)),
            np.ones((3, 2)),
            np.zeros((3, 0)),
            t,
            no_inputs(t),
            n_steps=steps,
        )
