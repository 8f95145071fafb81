"""Batched time integration of flight models whose feedback loops contain pure time delays.

A :class:`DelayedSystem` is a set of ODEs with delay lines: the system exposes the signals ``z``
that enter the delays and receives the delayed signals ``w_k(t) = z_k(t - tau_k)``.
:func:`simulate_rk4` integrates a Monte Carlo batch of such systems with the classic fourth-order
Runge-Kutta method, vectorised over the samples (the only Python loop is over time steps). Each
delay line keeps the history of ``z`` at the step times and reads it back at ``t - tau``, so
every delay is exact in time (no Padé approximant); values between step times are interpolated
linearly. Records of different lengths fly in one batch (``n_steps``): every operation on the
batch is row by row, so a sample's numbers do not depend on the batch it is flown in.
:func:`simulate_solve_ivp` is an adaptive-step reference for systems whose delays are all zero.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import NamedTuple, Protocol

import numpy as np
from scipy.integrate import solve_ivp

from hqcert.errors import AnalysisError, InputError

UNIFORM_GRID_RTOL = 1e-9
"""Allowed deviation of each grid interval from the step, relative to the step."""

SOLVE_IVP_METHODS = ("RK45", "RK23", "DOP853", "Radau", "BDF", "LSODA")

_LISTED_SAMPLES = 10


class DelayedSystem(Protocol):
    """A batch of ODE systems with delay lines.

    Attributes
    ----------
    n_states, n_inputs, n_delays : int
        Number of states ``x``, external inputs ``u`` and delay channels ``z -> w``.
    delays_s : numpy.ndarray, shape (n_delays,) or (n_samples, n_delays)
        Delay of each channel [s], ≥ 0, shared by all samples or per sample.

    Notes
    -----
    A system holding per-sample parameters also defines ``sample(i) -> DelayedSystem``, the
    system of sample ``i`` alone (a batch of one), for :func:`simulate_solve_ivp`, and may
    define ``rows(index) -> DelayedSystem | None``, the system of some samples, so that
    :func:`simulate_rk4` drops records that end early (``n_steps``) from the batch.
    """

    n_states: int
    n_inputs: int
    n_delays: int
    delays_s: np.ndarray

    def derivative(self, t: float, x: np.ndarray, u: np.ndarray, w: np.ndarray) -> np.ndarray:
        """State derivative ``xdot`` (n_s, n_x) from ``x`` (n_s, n_x), ``u`` (n_s, n_u) and the
        delayed signals ``w`` (n_s, n_w) at time ``t`` [s]."""
        ...

    def delay_inputs(self, t: float, x: np.ndarray, u: np.ndarray, w: np.ndarray) -> np.ndarray:
        """Signals ``z`` (n_s, n_w) entering the delay lines at time ``t`` [s].

        A channel of ``z`` may depend on other channels of ``w`` (a controller output depends on
        the delayed sensed signals); zero-delay channels are resolved by evaluating this method
        repeatedly with ``w = z`` (see ``zero_delay_passes``).
        """
        ...


@dataclass(frozen=True)
class IntegratorSettings:
    """How a :class:`TimeHistory` was integrated (for provenance).

    Parameters
    ----------
    method : str
        ``"rk4"`` or the :func:`scipy.integrate.solve_ivp` method name.
    dt_s : float
        Grid step [s]: the fixed step of ``"rk4"``, the largest allowed step of the reference.
    rtol, atol : float or None
        Tolerances of the reference; ``None`` for ``"rk4"``.
    zero_delay_passes : int
        Evaluations of ``delay_inputs`` resolving the zero-delay channels.
    """

    method: str
    dt_s: float
    rtol: float | None
    atol: float | None
    zero_delay_passes: int

    def to_dict(self) -> dict[str, object]:
        """The settings as a plain dictionary."""
        return asdict(self)


@dataclass(frozen=True)
class TimeHistory:
    """A simulated batch on the time grid.

    Parameters
    ----------
    t_s : numpy.ndarray, shape (n_t,)
        Time grid [s].
    x : numpy.ndarray, shape (n_samples, n_t, n_states)
        States.
    w : numpy.ndarray, shape (n_samples, n_t, n_delays)
        Delayed signals at the grid times.
    u : numpy.ndarray, shape (n_samples, n_t, n_inputs)
        Inputs (a read-only broadcast view when one input history was shared by all samples).
    settings : IntegratorSettings
        Method and settings used.
    """

    t_s: np.ndarray
    x: np.ndarray
    w: np.ndarray
    u: np.ndarray
    settings: IntegratorSettings


class _Problem(NamedTuple):
    x0: np.ndarray  # (n_s, n_x)
    z0: np.ndarray  # (n_s, n_w)
    t_s: np.ndarray  # (n_t,)
    u: np.ndarray  # (n_s, n_t, n_u)
    delays_s: np.ndarray  # (n_s, n_w)
    dt_s: float


def simulate_rk4(
    system: DelayedSystem,
    x0: np.ndarray,
    z0: np.ndarray,
    t_s: np.ndarray,
    u: np.ndarray,
    *,
    zero_delay_passes: int = 2,
    n_steps: np.ndarray | None = None,
) -> TimeHistory:
    """Integrate a batch with fixed-step RK4 and exact-in-time delay lines.

    Parameters
    ----------
    system : DelayedSystem
        The batch of systems.
    x0 : array_like, shape (n_samples, n_states)
        Initial states.
    z0 : array_like, shape (n_samples, n_delays)
        Delay-line prehistory: the constant value of ``z`` before ``t_s[0]`` (e.g. the trim).
    t_s : array_like, shape (n_t,)
        Uniformly spaced output times [s], n_t ≥ 2; the RK4 step is ``t_s[1] - t_s[0]``, which
        must not exceed the smallest positive delay.
    u : array_like, shape (n_t, n_inputs) or (n_samples, n_t, n_inputs)
        Inputs sampled on ``t_s`` (shared or per sample), linearly interpolated at stage times.
    zero_delay_passes : int
        Evaluations of ``delay_inputs`` per stage resolving ``w = z`` on zero-delay channels,
        starting from the previous value; a chain of ``m`` zero-delay levels needs ``m``.
    n_steps : array_like of int, shape (n_samples,), optional
        Steps each sample is integrated (default all ``n_t - 1``): records of different lengths
        flown in one batch. Its history up to its last step is what it would be flown alone,
        since every operation on the batch is row by row; after it, its state is held (not part
        of its record, not checked for divergence), and a system defining ``rows`` carries on
        without it.

    Returns
    -------
    TimeHistory

    Raises
    ------
    InputError
        Bad shapes, a non-uniform grid, a negative delay, a step larger than the smallest
        positive delay or step counts outside ``0 .. n_t - 1``.
    AnalysisError
        When the state becomes non-finite (the time and the samples are named).
    """
    problem = _validated(system, x0, z0, t_s, u, zero_delay_passes)
    h = problem.dt_s
    positive = problem.delays_s[problem.delays_s > 0.0]
    if positive.size and h > positive.min() * (1.0 + UNIFORM_GRID_RTOL):
        raise InputError(
            f"time step {h:.6g} s is larger than the smallest positive delay "
            f"{positive.min():.6g} s; the largest allowed step is {positive.min():.6g} s"
        )
    n_s, n_t = problem.u.shape[:2]
    last_step = _step_counts(n_steps, n_s, n_t)
    _check_system_outputs(system, problem.t_s[0], problem.x0, problem.u[:, 0], problem.z0)
    lines = _DelayLines(problem.z0, problem.delays_s / h, n_t, zero_delay_passes)
    x = np.empty((n_s, n_t, system.n_states))
    w_out = np.empty((n_s, n_t, system.n_delays))
    x[:, 0] = x_n = problem.x0
    w = problem.z0
    batch = _Active(system, problem.u, last_step)
    ends = set() if last_step is None else set(last_step.tolist())
    with np.errstate(over="ignore", invalid="ignore"):  # non-finite states raise AnalysisError
        for n in range(n_t - 1):
            t, t_mid, t_next = problem.t_s[n], problem.t_s[n] + 0.5 * h, problem.t_s[n] + h
            sub, f, u, rows = batch.system, batch.system.derivative, batch.u, batch.rows
            u_n, u_next = u[:, n], u[:, n + 1]
            u_mid = 0.5 * (u_n + u_next)
            w = w_out[rows, n] = lines.at_step(sub, n, t, x_n, u_n, w)
            if n in ends and (keep := batch.drop_ended(n)) is not None:
                ended = batch.dropped
                x[ended, n + 1 :] = x[ended, n][:, None]  # held: not part of their records
                w_out[ended, n + 1 :] = w_out[ended, n][:, None]
                lines, x_n, w = lines.rows(keep), x_n[keep], w[keep]
                sub, f, u, rows = batch.system, batch.system.derivative, batch.u, batch.rows
                u_n, u_next, u_mid = u_n[keep], u_next[keep], u_mid[keep]
            k1 = f(t, x_n, u_n, w)
            x_stage = x_n + (0.5 * h) * k1
            w_mid = lines.delayed(n, 1)
            w = lines.at_stage(sub, t_mid, x_stage, u_mid, w_mid, w)
            k2 = f(t_mid, x_stage, u_mid, w)
            x_stage = x_n + (0.5 * h) * k2
            w = lines.at_stage(sub, t_mid, x_stage, u_mid, w_mid, w)
            k3 = f(t_mid, x_stage, u_mid, w)
            x_stage = x_n + h * k3
            w = lines.at_stage(sub, t_next, x_stage, u_next, lines.delayed(n, 2), w)
            k4 = f(t_next, x_stage, u_next, w)
            x_next = x_n + (h / 6.0) * (k1 + 2.0 * (k2 + k3) + k4)
            if n >= batch.first_held:
                x_next = np.where((n >= batch.last_step)[:, None], x_n, x_next)
            diverged = ~np.isfinite(x_next).all(axis=1)
            if diverged.any():
                raise AnalysisError(
                    f"state became non-finite at t = {problem.t_s[n + 1]:.6g} s "
                    f"(step {n + 1} of {n_t - 1}) in {_samples(batch.in_batch(diverged))}"
                )
            x[rows, n + 1] = x_n = x_next
        w_out[batch.rows, -1] = lines.at_step(
            batch.system, n_t - 1, problem.t_s[-1], x_n, batch.u[:, -1], w
        )
    settings = IntegratorSettings("rk4", float(h), None, None, zero_delay_passes)
    return TimeHistory(problem.t_s, x, w_out, problem.u, settings)


def simulate_solve_ivp(
    system: DelayedSystem,
    x0: np.ndarray,
    z0: np.ndarray,
    t_s: np.ndarray,
    u: np.ndarray,
    *,
    method: str = "RK45",
    rtol: float = 1e-10,
    atol: float = 1e-12,
    zero_delay_passes: int = 2,
) -> TimeHistory:
    """Reference solution with :func:`scipy.integrate.solve_ivp`, one sample at a time.

    Only zero delays are supported. Each sample is integrated separately, calling the system
    with a batch of one: ``system.sample(i)`` when the system defines it (needed when it holds
    per-sample parameters), else ``system`` itself. ``w = z`` is resolved with
    ``zero_delay_passes`` evaluations of ``delay_inputs`` starting from the sample's ``z0``, so
    the right-hand side is a function of ``(t, x)`` alone.

    Parameters
    ----------
    system, x0, z0, t_s, u, zero_delay_passes
        As for :func:`simulate_rk4`; ``t_s`` is the output grid and its step the largest step
        the solver takes, so inputs with corners at grid times are resolved.
    method : str
        A :func:`scipy.integrate.solve_ivp` method, one of :data:`SOLVE_IVP_METHODS`.
    rtol, atol : float
        Solver tolerances.

    Returns
    -------
    TimeHistory

    Raises
    ------
    InputError
        Bad shapes, a non-uniform grid, an unknown method or a positive delay.
    AnalysisError
        When the solver fails or returns non-finite states.
    """
    problem = _validated(system, x0, z0, t_s, u, zero_delay_passes)
    if np.any(problem.delays_s > 0.0):
        raise InputError(
            "solve_ivp reference supports zero delays only, "
            f"got delays up to {problem.delays_s.max():.6g} s"
        )
    if method not in SOLVE_IVP_METHODS:
        raise InputError(
            f"unknown solve_ivp method {method!r}, expected one of {SOLVE_IVP_METHODS}"
        )
    n_s, n_t = problem.u.shape[:2]
    x = np.empty((n_s, n_t, system.n_states))
    w = np.empty((n_s, n_t, system.n_delays))
    for i in range(n_s):
        one = system.sample(i) if hasattr(system, "sample") else system
        rows = slice(i, i + 1)
        _check_system_outputs(
            one,
            problem.t_s[0],
            problem.x0[rows],
            problem.u[rows, 0],
            problem.z0[rows],
            f" for sample {i} alone (a system with per-sample parameters defines sample(i))",
        )
        x[i], w[i] = _solve_sample(one, problem, i, method, rtol, atol, zero_delay_passes)
    settings = IntegratorSettings(method, float(problem.dt_s), rtol, atol, zero_delay_passes)
    return TimeHistory(problem.t_s, x, w, problem.u, settings)


def _solve_sample(system, problem: _Problem, i: int, method, rtol, atol, passes):
    """States (n_t, n_x) and delayed signals (n_t, n_w) of sample ``i`` from ``solve_ivp``."""
    t_s, u_i, z0_i = problem.t_s, problem.u[i], problem.z0[i : i + 1]

    def inputs(t: float) -> np.ndarray:
        return np.array([[np.interp(t, t_s, column) for column in u_i.T]])

    def resolved(t: float, x_row: np.ndarray) -> np.ndarray:
        w_row = z0_i
        for _ in range(passes):
            w_row = system.delay_inputs(t, x_row, inputs(t), w_row)
        return w_row

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        x_row = y[None, :]
        return system.derivative(t, x_row, inputs(t), resolved(t, x_row))[0]

    solution = solve_ivp(
        rhs,
        (t_s[0], t_s[-1]),
        problem.x0[i],
        method=method,
        t_eval=t_s,
        rtol=rtol,
        atol=atol,
        max_step=problem.dt_s,
    )
    if not solution.success or not np.all(np.isfinite(solution.y)):
        raise AnalysisError(
            f"solve_ivp ({method}) failed for sample {i} at t = {solution.t[-1]:.6g} s: "
            f"{solution.message}"
        )
    x = solution.y.T
    w = np.array([resolved(t, x_n[None, :])[0] for t, x_n in zip(t_s, x, strict=True)])
    return x, w.reshape(t_s.size, system.n_delays)


class _Active:
    """The samples of a batch still being integrated (records of different lengths).

    When samples reach their last step, a system that defines ``rows(index)`` (the system of
    some of its samples, or None when it cannot be split) is replaced by the system of the
    others, so finished records cost nothing more; otherwise they stay in the batch, held at
    their last state.
    """

    def __init__(self, system, u: np.ndarray, last_step: np.ndarray | None):
        self.full_system = system
        self.system = system
        self.u = u
        self.n_samples = u.shape[0]
        self.index = np.arange(u.shape[0])
        self.dropped = self.index[:0]  # the samples left at the last drop
        self.rows: slice | np.ndarray = slice(None)  # where the active samples are in the batch
        self.last_step = last_step
        self.first_held = u.shape[1] if last_step is None else int(last_step.min())

    def drop_ended(self, n: int) -> np.ndarray | None:
        """Leave the samples whose last step is ``n``; the mask of those kept, or None when
        none leaves (the system cannot be split, or every sample ends)."""
        keep = self.last_step > n
        split = getattr(self.full_system, "rows", None)
        if keep.all() or not keep.any() or split is None:
            return None
        system = split(self.index[keep])
        if system is None:
            return None
        self.system = system
        self.dropped = self.index[~keep]
        self.index = self.index[keep]
        self.rows = self.index
        self.u = self.u[keep]
        self.last_step = self.last_step[keep]
        self.first_held = int(self.last_step.min())
        return keep

    def in_batch(self, mask: np.ndarray) -> np.ndarray:
        """A mask over the active samples as a mask over the whole batch."""
        full = np.zeros(self.n_samples, dtype=bool)
        full[self.index[mask]] = True
        return full


class _DelayLines:
    """History of the delay inputs ``z`` at the step times, read back ``tau`` later.

    Stage ``c`` (0, 1/2 or 1) of step ``n`` at ``t_n + c h`` needs ``z(t_n + c h - tau)``, at
    ``s = n + c - tau/h`` steps from ``t_0``. With ``h <= tau`` this is at most ``n``, so it lies
    in the stored history ``z(t_0) .. z(t_n)`` or, for ``s < 0``, in the constant prehistory
    ``z0``. Zero-delay channels take ``z`` at the stage itself, by fixed-point passes.
    """

    def __init__(self, z0: np.ndarray, delays_steps: np.ndarray, n_t: int, passes: int):
        n_s, n_w = z0.shape
        self.z0 = z0
        self._delays_steps, self._passes = delays_steps, passes
        self.zero = delays_steps == 0.0
        self.any_zero = bool(self.zero.any())
        self.passes = passes if self.any_zero else 1
        self.history = np.zeros((n_t, n_s, n_w))
        self._flat = self.history.reshape(-1)  # a view: one step is `stride` entries
        self._stride = n_s * n_w
        self._cell = np.arange(self._stride).reshape(n_s, n_w)
        # s - n per stage; clipped to 0 for zero delays (replaced by the passes) and for a step
        # equal to the delay within the grid tolerance
        self._lag = [np.minimum(c - delays_steps, 0.0) for c in (0.0, 0.5, 1.0)]
        lower = [np.ceil(lag).astype(np.intp) - 1 for lag in self._lag]  # s in (lower, lower + 1]
        self._weight = [lag - lo for lag, lo in zip(self._lag, lower, strict=True)]
        self._first = [lo * self._stride + self._cell for lo in lower]  # flat index at n = 0
        self._in_history_from = [int(-lo.min(initial=0)) for lo in lower]  # n without prehistory

    def rows(self, keep: np.ndarray) -> _DelayLines:
        """The delay lines of the samples ``keep`` (a mask), with their history."""
        lines = _DelayLines(
            self.z0[keep], self._delays_steps[keep], self.history.shape[0], self._passes
        )
        lines.history[:] = self.history[:, keep]
        return lines

    def delayed(self, n: int, stage: int) -> np.ndarray:
        """``z(t_n + c h - tau)`` for stage ``c = (0, 1/2, 1)[stage]`` of step ``n``, (n_s, n_w)."""
        lower = self._first[stage] + n * self._stride
        upper = lower + self._stride
        if n >= self._in_history_from[stage]:
            z_lo, z_hi = self._flat.take(lower), self._flat.take(upper)
            return z_lo + self._weight[stage] * (z_hi - z_lo)
        z_lo = self._flat.take(np.maximum(lower, self._cell))
        z_hi = self._flat.take(np.maximum(upper, self._cell))
        value = z_lo + self._weight[stage] * (z_hi - z_lo)
        return np.where(self._lag[stage] < -n, self.z0, value)

    def at_step(self, system, n, t, x, u, w_prev) -> np.ndarray:
        """``w(t_n)``; stores ``z(t_n)`` in the history."""
        w, z = self._resolve(system, t, x, u, self.delayed(n, 0), w_prev)
        self.history[n] = z
        return w

    def at_stage(self, system, t, x, u, w_delayed, w_prev) -> np.ndarray:
        """``w`` at an intermediate stage from its delayed values and the zero-delay passes."""
        return self._resolve(system, t, x, u, w_delayed, w_prev)[0] if self.any_zero else w_delayed

    def _resolve(self, system, t, x, u, w_delayed, w_prev):
        w = np.where(self.zero, w_prev, w_delayed)
        for _ in range(self.passes):
            z = system.delay_inputs(t, x, u, w)
            w = np.where(self.zero, z, w)
        return w, z


def _step_counts(n_steps, n_s: int, n_t: int) -> np.ndarray | None:
    """The per-sample step counts of :func:`simulate_rk4`, or None when every sample flies the
    whole grid."""
    if n_steps is None:
        return None
    counts = np.asarray(n_steps)
    if counts.shape != (n_s,) or not np.issubdtype(counts.dtype, np.integer):
        raise InputError(f"n_steps must be {n_s} integers (one per sample), got {counts!r}")
    if counts.min() < 0 or counts.max() > n_t - 1:
        raise InputError(f"n_steps must lie in 0 .. {n_t - 1} (the grid's steps)")
    return None if counts.min() == n_t - 1 else counts


def _validated(system, x0, z0, t_s, u, zero_delay_passes) -> _Problem:
    n_x, n_u, n_w = int(system.n_states), int(system.n_inputs), int(system.n_delays)
    x0 = _finite(x0, "x0")
    if x0.ndim != 2 or x0.shape[0] < 1 or x0.shape[1] != n_x:
        raise InputError(f"x0 has shape {x0.shape}, expected (n_samples, n_states={n_x})")
    n_s = x0.shape[0]
    z0 = _finite(z0, "z0")
    if z0.shape != (n_s, n_w):
        raise InputError(f"z0 has shape {z0.shape}, expected (n_samples, n_delays) = {(n_s, n_w)}")
    t_s = _finite(t_s, "t_s")
    if t_s.ndim != 1 or t_s.size < 2:
        raise InputError(f"t_s has shape {t_s.shape}, expected (n_t,) with n_t >= 2")
    dt_s = float(t_s[1] - t_s[0])
    deviation = float(np.max(np.abs(np.diff(t_s) - dt_s)))
    if not dt_s > 0.0 or deviation > UNIFORM_GRID_RTOL * dt_s:
        raise InputError(
            f"t_s must be increasing and uniformly spaced: step {dt_s:.6g} s, intervals deviate "
            f"by up to {deviation:.3g} s (allowed {UNIFORM_GRID_RTOL:g} of the step)"
        )
    n_t = t_s.size
    u = _finite(u, "u")
    if u.shape == (n_t, n_u):
        u = np.broadcast_to(u, (n_s, n_t, n_u))
    elif u.shape != (n_s, n_t, n_u):
        raise InputError(
            f"u has shape {u.shape}, expected (n_t, n_inputs) = {(n_t, n_u)} "
            f"or (n_samples, n_t, n_inputs) = {(n_s, n_t, n_u)}"
        )
    delays_s = np.asarray(system.delays_s, dtype=float)
    if delays_s.shape == (n_w,):
        delays_s = np.broadcast_to(delays_s, (n_s, n_w))
    elif delays_s.shape != (n_s, n_w):
        raise InputError(
            f"system.delays_s has shape {delays_s.shape}, expected (n_delays,) = ({n_w},) "
            f"or (n_samples, n_delays) = {(n_s, n_w)}"
        )
    if not np.all(np.isfinite(delays_s) & (delays_s >= 0.0)):
        raise InputError(f"system.delays_s must be finite and >= 0, got min {delays_s.min()} s")
    if isinstance(zero_delay_passes, bool) or not isinstance(zero_delay_passes, int | np.integer):
        raise InputError(f"zero_delay_passes must be an integer, got {zero_delay_passes!r}")
    if zero_delay_passes < 1:
        raise InputError(f"zero_delay_passes must be >= 1, got {zero_delay_passes}")
    return _Problem(x0, z0, t_s, u, delays_s, dt_s)


def _check_system_outputs(system, t, x, u, w, context: str = "") -> None:
    """Evaluate the system once at the start and check the shapes it returns."""
    for name, expected in (("delay_inputs", w.shape), ("derivative", x.shape)):
        shape = np.shape(getattr(system, name)(t, x, u, w))
        if shape != expected:
            raise InputError(f"system.{name} returned shape {shape}, expected {expected}{context}")


def _finite(value, name: str) -> np.ndarray:
    array = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(array)):
        raise InputError(f"{name} contains NaN or infinite values")
    return array


def _samples(mask: np.ndarray) -> str:
    index = np.flatnonzero(mask)
    listed = ", ".join(str(i) for i in index[:_LISTED_SAMPLES])
    more = f" and {index.size - _LISTED_SAMPLES} more" if index.size > _LISTED_SAMPLES else ""
    return f"{index.size} sample(s): {listed}{more}"
