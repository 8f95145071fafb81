"""The heave fit's solver, for one record or many: ``ḣ/δc = K e^(-τ s) / (T s + 1)`` by
bounded least squares (variable projection and Levenberg–Marquardt, every record at once).

The one solver of :func:`hqcert.metrics.time_domain.heave_fit` (a batch of one) and of the
Monte Carlo's :func:`hqcert.metrics._batch_heave.batch_heave_fit`.
"""

from __future__ import annotations

import math

import numpy as np

#: Smallest equivalent lag T [s] the fit accepts.
LAG_MIN_S = 1e-6
FIT_MAX_ITERATIONS = 300
FIT_STEP_RTOL = 1e-10
FIT_COST_RTOL = 1e-14
FIT_STALL_RTOL = 1e-6
KINK_WINDOW = 0.01


def fit_first_order_steps(time, response, level, amplitude, window):
    """Fit the heave model to every record.

    Parameters
    ----------
    time : numpy.ndarray, shape (n_t,)
        Time after the step [s], uniform.
    response : numpy.ndarray, shape (n, n_t)
        Vertical rate minus trim [m/s] per record.
    level : numpy.ndarray, shape (n,)
        Mean response over the last tenth of the window [m/s] (for the start values).
    amplitude : float
        Step amplitude [collective unit].
    window : float
        Fit window [s], the upper bound of τ.

    Returns
    -------
    p : numpy.ndarray, shape (n, 3)
        K [m/s per unit], T [s], τ [s].
    fun : numpy.ndarray, shape (n, n_t)
        Residuals [m/s].
    converged : numpy.ndarray of bool, shape (n,)
    """
    start = _guess(time, response, level, amplitude, window)
    p, fun, converged = _fit(time, response, start, amplitude, window)
    return _escape_kinks(time, response, amplitude, window, p, fun, converged)


def _guess(time, response, level, amplitude, window):
    """Start values (K, T, τ) from the final level and the 10 % and 63 % crossing times."""
    rising = np.sign(level)[:, None] * response
    t10 = time[np.argmax(rising >= 0.1 * np.abs(level)[:, None], axis=1)]
    t63 = time[np.argmax(rising >= (1.0 - math.exp(-1.0)) * np.abs(level)[:, None], axis=1)]
    lag = np.maximum((t63 - t10) / (1.0 + math.log(0.9)), 0.05 * window)
    delay = np.minimum(np.maximum(t63 - lag, 0.0), 0.5 * window)
    return np.stack([level / amplitude, lag, delay], axis=1)


def _escape_kinks(time, response, amplitude, window, p, fun, converged):
    """Restart fits that ended next to a sample time and keep the lowest cost.

    The sampled objective has a kink at every sample time ``τ = t_j`` (sample ``j`` starts to
    respond) with a shallow spurious minimum just before it, where a local method can stop.
    A fit whose ``τ`` lies within ``KINK_WINDOW`` sample steps of a sample time is restarted
    just after that time and half a step before it.
    """
    dt = float(time[1] - time[0])
    nearest = np.rint(p[:, 2] / dt)
    near = converged & (np.abs(p[:, 2] - nearest * dt) <= KINK_WINDOW * dt) & (nearest >= 1)
    if not near.any():
        return p, fun, converged
    rows = np.flatnonzero(near)
    cost = 0.5 * (fun**2).sum(axis=1)
    upper_tau = window
    for offset in (KINK_WINDOW * 1e-2, -0.5):
        start = p[rows].copy()
        start[:, 2] = np.clip((nearest[rows] + offset) * dt, 0.0, upper_tau)
        q, f, ok = _fit(time, response[rows], start, amplitude, window)
        c = 0.5 * (f**2).sum(axis=1)
        better = ok & (c < cost[rows])
        take = rows[better]
        p[take], fun[take], cost[take] = q[better], f[better], c[better]
    return p, fun, converged


def _fit(time, response, start, amplitude, window):
    """Bounded least squares of the heave model by variable projection and Levenberg–Marquardt.

    The gain enters linearly: for a lag and delay ``θ = (T, τ)`` the best gain is
    ``K(θ) = <g, y> / (A <g, g>)`` with ``g = 1 - e^(-(t - τ)/T)`` (0 before ``τ``), so the
    objective of ``heave_fit`` is minimised over ``θ`` alone (Kaufman's Jacobian
    ``A K (I - g g^T / <g, g>) ∂g/∂θ``), which has the same minimiser. Bounds: ``T >=
    LAG_MIN_S`` and ``0 <= τ <= window``; a parameter on a bound whose gradient points out of
    the box is held. Iterates from ``start`` (rows of K, T, τ; K is not used) until the
    relative step is below ``FIT_STEP_RTOL``, or an accepted step below ``FIT_STALL_RTOL``
    lowers the cost by less than ``FIT_COST_RTOL`` (the rounding floor), or the cost cannot
    decrease any more.

    Returns
    -------
    p : (n, 3) array of K, T, τ; fun : (n, n_t) residuals; converged : (n,) bool
    """
    lower = np.array([LAG_MIN_S, 0.0])
    upper = np.array([np.inf, window])
    theta = np.clip(start[:, 1:3], lower, upper)
    n = theta.shape[0]
    cost, gain, fun, jac = _projected(time, response, amplitude, theta)
    mu = np.zeros(n)
    nu = np.full(n, 2.0)
    first = np.ones(n, dtype=bool)
    active = np.ones(n, dtype=bool)
    converged = np.zeros(n, dtype=bool)
    eye = np.eye(2)
    for _ in range(FIT_MAX_ITERATIONS):
        if not active.any():
            break
        rows = np.flatnonzero(active)
        J = jac[rows]
        g = (J @ fun[rows][:, :, None])[:, :, 0]
        H = J @ np.swapaxes(J, 1, 2)
        diag = np.diagonal(H, axis1=1, axis2=2).copy()
        start_mu = first[rows]
        mu[rows[start_mu]] = 1e-3 * diag[start_mu].max(axis=1)
        first[rows] = False
        th = theta[rows]
        held = ((th <= lower) & (g > 0)) | ((th >= upper) & (g < 0))
        free = ~held
        system = H + mu[rows, None, None] * (diag[:, :, None] * eye)
        system = np.where(free[:, :, None] & free[:, None, :], system, eye)
        rhs = np.where(free, -g, 0.0)
        det = system[:, 0, 0] * system[:, 1, 1] - system[:, 0, 1] * system[:, 1, 0]
        step = np.stack(
            [
                (system[:, 1, 1] * rhs[:, 0] - system[:, 0, 1] * rhs[:, 1]) / det,
                (system[:, 0, 0] * rhs[:, 1] - system[:, 1, 0] * rhs[:, 0]) / det,
            ],
            axis=1,
        )
        trial = np.clip(th + step, lower, upper)
        actual = trial - th
        t_cost, t_gain, t_fun, t_jac = _projected(time, response[rows], amplitude, trial)
        curvature = (actual[:, None, :] @ H @ actual[:, :, None])[:, 0, 0]
        predicted = -((g * actual).sum(axis=1) + 0.5 * curvature)
        accept = t_cost < cost[rows]
        with np.errstate(divide="ignore", invalid="ignore"):
            rho = (cost[rows] - t_cost) / predicted
        rel = np.abs(actual).max(axis=1) / np.maximum(np.abs(th).max(axis=1), 1e-300)
        decrease = np.where(accept, cost[rows] - t_cost, 0.0)
        small = (rel <= FIT_STEP_RTOL) | (
            accept & (decrease <= FIT_COST_RTOL * cost[rows]) & (rel <= FIT_STALL_RTOL)
        )
        idx = rows[accept]
        theta[idx], cost[idx], gain[idx] = trial[accept], t_cost[accept], t_gain[accept]
        fun[idx], jac[idx] = t_fun[accept], t_jac[accept]
        mu[idx] *= np.maximum(1.0 / 3.0, 1.0 - (2.0 * np.nan_to_num(rho[accept]) - 1.0) ** 3)
        nu[idx] = 2.0
        reject = rows[~accept]
        mu[reject] *= nu[reject]
        nu[reject] *= 2.0
        stuck = ~accept & (mu[rows] > 1e30 * np.maximum(diag.max(axis=1), 1e-300))
        done = small | stuck
        converged[rows[done]] = True
        active[rows[done]] = False
    return np.column_stack([gain, theta]), fun, converged


def _projected(time, response, amplitude, theta):
    """Cost, best gain, residuals and Kaufman Jacobian (rows, 2, n_t) at ``θ = (T, τ)``."""
    lag, delay = theta[:, 0:1], theta[:, 1:2]
    shifted = np.maximum(time[None] - delay, 0.0)
    decay = np.exp(-shifted / lag)
    g = 1.0 - decay
    gg = (g * g).sum(axis=1)
    gy = (g * response).sum(axis=1)
    safe = np.where(gg > 0.0, gg, 1.0)
    gain = np.where(gg > 0.0, gy / (amplitude * safe), 0.0)
    fun = (amplitude * gain)[:, None] * g - response
    cost = 0.5 * (fun * fun).sum(axis=1)
    dg = np.empty((theta.shape[0], 2, time.size))
    dg[:, 0] = -decay * shifted / lag**2
    dg[:, 1] = -(decay / lag) * (time[None] > delay)
    projection = (dg @ g[:, :, None])[:, :, 0] / safe[:, None]  # <g, dg> / <g, g>
    jac = (amplitude * gain)[:, None, None] * (dg - projection[:, :, None] * g[:, None, :])
    return cost, gain, fun, jac
