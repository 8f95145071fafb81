"""Batched heave step response of the Padé-closed model and its first-order-plus-delay fit.

Step response (the rational model of :func:`hqcert.metrics.analytic.step_response`: internal
and input delays closed with Padé approximants, sampled exactly at ``t_k = k dt``):

``y(t) = d + Σ_p (r_p / p) (e^(p t) - 1)``

over the poles ``p`` of the closed-loop ``ḣ/δc`` with residues ``r_p``: the loop eigenvalues
of :mod:`hqcert.metrics._batch_modes` that are roots of ``det(I - P22 Δ)`` (residues from the
null vectors of the loop matrix), the hidden open-loop poles that the heave channel can see
(residues by a 16-point contour integral; the others carry none) and the poles of the input
delay's approximant. A sample is accepted when ``Σ r_p`` and ``Σ r_p p`` equal the first two
Markov parameters of the Padé-closed state space; otherwise, and when the heave path leaves
the loop, the response is computed by exact zero-order-hold discretisation (matrix
exponential) and recursion.

Fit (the objective, bounds and start of :func:`hqcert.metrics.time_domain.heave_fit`): bounded
least squares of ``K A (1 - e^(-(t - τ)/T))``, the gain eliminated by variable projection, by
a batched projected Levenberg–Marquardt iteration run to the rounding floor of the cost. The
sampled objective has a kink at every sample time ``τ = k dt`` with a shallow spurious minimum
just before it; a fit that ends next to a sample time is restarted on both sides of it and
the lowest cost is kept (so where two local minima sit on either side of a sample time, the
result can be the lower one while ``heave_fit`` stops in the other).
"""

from __future__ import annotations

import functools

import numpy as np
import scipy.linalg

from hqcert.metrics import _batch_reasons as R
from hqcert.metrics._channels import LoopAlgebra, pade_delays
from hqcert.metrics._heave_fit import fit_first_order_steps
from hqcert.metrics.time_domain import (
    _MIN_FIT_POINTS,
    _NEGLIGIBLE_RTOL,
    _NOISE_FACTOR,
    _grid_tol,
)
from hqcert.model.pade import pade_polynomials, pade_unit_realization

MARKOV_RTOL = 1e-9
CONTOUR_POINTS = 16
STEP_POINTS = 200_000
HEAVE_POINTS = 1024
SHORT_STEPS = 16


# ----------------------------------------------------------------------------- time grid
def heave_grid(fit_window_s: float, dt_s: float) -> dict:
    """The time grid of :func:`hqcert.metrics.analytic.heave_from_linear` and its fit window.

    Returns
    -------
    dict
        ``n_steps`` (samples of the step response), ``first``/``stop`` (fitted samples of the
        padded record), ``time`` (fit times from the step [s]), ``step_time`` [s] and
        ``window_ok`` (False when the window is not covered or too short, with ``reason``).
    """
    start_s = 1.0
    t = np.arange(0.0, fit_window_s + 0.5 + dt_s / 2, dt_s)
    t_full = np.concatenate([np.arange(0.0, start_s, dt_s), start_s + t])
    collective = (t_full >= start_s).astype(float)
    change = collective - collective[0]
    first = int(np.argmax(np.abs(change) >= 0.5 * float(np.max(np.abs(change)))))
    t0 = float(t_full[first])
    tol = _grid_tol(t_full)
    out = {"n_steps": t.size, "first": first, "step_time": t0, "reason": R.DEFINED}
    end_s = t0 + fit_window_s
    stop = int(np.searchsorted(t_full, end_s + tol, side="right"))
    out["stop"] = stop
    out["time"] = t_full[first:stop] - t0
    out["n_pad"] = t_full.size - t.size
    out["amplitude"] = float(np.median(collective[first:stop]) - np.mean(collective[:first]))
    if end_s > t_full[-1] + tol or stop - first < _MIN_FIT_POINTS:
        out["reason"] = R.HEAVE_FEW_POINTS
    return out


# ----------------------------------------------------------------------------- step response
def step_from_poles(poles, residues, feedthrough, dt_s: float, n_steps: int) -> np.ndarray:
    """``y_k = d + Re Σ (r/p)(e^(p k dt) - 1)`` for ``k < n_steps``, shape (n_s, n_steps).

    Each term ``(r/p) e^(p k dt)`` is summed only while it is above ``1e-17`` of the response
    scale ``Σ |r/p| + |d|`` (below rounding), so fast poles cost a few steps. The powers
    ``e^(p dt)^k`` are accumulated by repeated multiplication (relative error about ``k`` ulps).
    """
    poles = np.asarray(poles, dtype=complex)
    residues = np.asarray(residues, dtype=complex)
    small = np.abs(poles) * dt_s < 1e-12
    ratio = np.where(small, 0.0, residues / np.where(small, 1.0, poles))
    linear = np.where(small, residues, 0.0).sum(axis=1)
    t = dt_s * np.arange(n_steps)
    scale = np.abs(ratio).sum(axis=1) + np.abs(feedthrough)
    y = (
        np.real(linear[:, None] * t[None] - ratio.sum(axis=1)[:, None])
        + np.real(feedthrough)[:, None]
    )
    z = np.exp(poles * dt_s)
    magnitude = np.abs(ratio)
    with np.errstate(divide="ignore", invalid="ignore"):
        steps = np.where(
            np.abs(z) < 1.0,
            np.ceil(np.log(1e-17 * scale[:, None] / magnitude) / np.log(np.abs(z))) + 1,
            n_steps,
        )
    steps = np.where(magnitude > 1e-17 * scale[:, None], np.clip(steps, 1, n_steps), 0)
    short = steps <= SHORT_STEPS
    for group, length in ((short & (steps > 0), min(SHORT_STEPS, n_steps)), (~short, n_steps)):
        y[:, :length] += _power_sum(ratio, z, group, length)
    return y


def _power_sum(ratio, z, mask, length):
    """``Re Σ_{p in mask} ratio_p z_p^k`` for ``k < length`` (rows of samples)."""
    n_s = ratio.shape[0]
    width = int(mask.sum(axis=1).max()) if n_s else 0
    out = np.zeros((n_s, length))
    if width == 0:
        return out
    order = np.argsort(~mask, axis=1, kind="stable")[:, :width]
    keep = np.take_along_axis(mask, order, axis=1)
    c = np.where(keep, np.take_along_axis(ratio, order, axis=1), 0.0)
    zz = np.take_along_axis(z, order, axis=1)
    per = max(1, STEP_POINTS // max(1, length * width))
    for lo in range(0, n_s, per):
        part = slice(lo, min(n_s, lo + per))
        powers = np.empty((part.stop - lo, width, length), dtype=complex)
        powers[:, :, 0] = 1.0
        if length > 1:
            powers[:, :, 1:] = zz[part, :, None]
            np.cumprod(powers[:, :, 1:], axis=2, out=powers[:, :, 1:])
        # term by term in each row's own order: padding terms add exact zeros, so a row's sum
        # does not depend on the other rows (a matrix product's summation order would)
        for j in range(width):
            out[part] += np.real(c[part, j, None] * powers[:, j, :])
    return out


def fast_heave_step(lm, structure, heave_pair, idx, tau_s, input_delay_s, order, dt_s, n_steps):
    """Step responses from the loop roots of ``lm`` for the samples ``idx``.

    ``tau_s`` are the internal delays and ``input_delay_s`` the delay of the heave input, per
    sample of ``lm`` [s].

    Returns
    -------
    y : numpy.ndarray, shape (len(idx), n_steps)
    ok : numpy.ndarray of bool
        Samples that pass the Markov-parameter check.
    """
    algebra = LoopAlgebra(lm.model.index, structure, [heave_pair])
    per = max(1, HEAVE_POINTS // max(1, lm.loop.shape[1]))
    y = np.empty((idx.size, n_steps))
    ok = np.empty(idx.size, dtype=bool)
    for lo in range(0, idx.size, per):
        part = slice(lo, min(idx.size, lo + per))
        y[part], ok[part] = _fast_heave_part(
            lm, algebra, idx[part], tau_s, input_delay_s, order, dt_s, n_steps
        )
    return y, ok


def _fast_heave_part(lm, algebra, idx, tau_s, input_delay_s, order, dt_s, n_steps):
    merged = lm.merged
    tau_internal = tau_s[idx]
    moved = lm.moved[idx]
    roots = np.where(moved, lm.loop[idx], 1e3j)  # hidden ones: a harmless placeholder
    poles_m = merged.poles[idx]
    residues_m = merged.residues[idx]
    d_m = lm.model.d[idx]
    channels = lm.channels

    def evaluate(z, derivative):
        w = 1.0 / (z[:, None, :] - poles_m[:, :, None])
        q = z.shape[1]
        if derivative:
            both = residues_m @ np.concatenate([w, w * w], axis=2)
            return both[:, :, :q] + d_m[:, :, None], -both[:, :, q:]
        return residues_m @ w + d_m[:, :, None]

    def response(s):
        ds = pade_delays(s, tau_internal, order, channels=channels)
        return algebra.responses(evaluate(s, False), ds)[0]

    # residues at the loop roots
    P, dP = evaluate(roots, True)
    delta, ddelta, _ = pade_delays(roots, tau_internal, order, derivative=True, channels=channels)
    with np.errstate(all="ignore"):
        res_roots = algebra.root_residues(P, dP, delta, ddelta, 0)
    # a loop eigenvalue on a pole of a delay's approximant is an uncontrollable mode of the
    # approximant states (equal delays on a signal and on its derivative, theta and q = dtheta/dt:
    # x_q - dx_theta/dt evolves alone): it carries no residue. The loop's value there is not
    # finite; the Markov check below confirms the sum without it
    on_pole = _on_approximant_pole(roots, tau_internal[:, channels], order) & moved
    res_roots = np.where(on_pole & ~np.isfinite(res_roots), 0.0, res_roots)
    pole_list = [roots]
    res_list = [np.where(moved, res_roots, 0.0)]

    # hidden open-loop poles that the heave channel can see: contour integrals
    hidden = lm.visible[idx]
    if hidden.any():
        keep = hidden.any(axis=0)
        centre = np.where(hidden, poles_m, 0.0)[:, keep]
        hid = hidden[:, keep]
        others = np.concatenate(
            [np.where(moved, roots, np.nan), np.where(merged.hidden[idx] > 0, np.nan, poles_m)],
            axis=1,
        )
        distance = np.abs(centre[:, :, None] - others[:, None, :])
        radius = 0.2 * np.nanmin(np.where(distance > 0, distance, np.nan), axis=2)
        radius = np.where(np.isfinite(radius), radius, 1e-3 * np.maximum(np.abs(centre), 1.0))
        theta = 2.0 * np.pi * (np.arange(CONTOUR_POINTS) + 0.5) / CONTOUR_POINTS
        ring = np.exp(1j * theta)
        n_h = centre.shape[1]
        points = (centre[:, :, None] + radius[:, :, None] * ring).reshape(idx.size, -1)
        values = response(points).reshape(idx.size, n_h, CONTOUR_POINTS)
        pole_list.append(centre)
        res_list.append(np.where(hid, (values * ring).mean(axis=2) * radius, 0.0))
    poles = np.concatenate(pole_list, axis=1)
    residues = np.concatenate(res_list, axis=1)

    # the input delay's approximant, in series
    tau_in = input_delay_s[idx]
    a_cl, b_cl, c_cl, d_cl = (x[idx] for x in lm.closed)
    d_h = d_cl[:, 0, 0]
    c_row, b_col = c_cl[:, 0, :], b_cl[:, :, 0]
    m1_h = (c_row * b_col).sum(axis=1)
    m2_h = (c_row * (a_cl @ b_col[:, :, None])[:, :, 0]).sum(axis=1)
    with_delay = tau_in > 0.0
    if with_delay.any():
        num, den = pade_polynomials(order)
        p_unit = np.roots(den)
        tau_safe = np.where(with_delay, tau_in, 1.0)
        p_in = p_unit[None, :] / tau_safe[:, None]
        h_at = response(p_in.astype(complex))
        res_unit = np.polyval(num, p_unit) / np.polyval(np.polyder(den), p_unit)
        res_in = h_at * res_unit[None, :] / tau_safe[:, None]
        factor = pade_delays(poles, tau_safe[:, None], order)[0]
        residues = residues * np.where(with_delay[:, None], factor, 1.0)
        poles = np.concatenate([poles, p_in], axis=1)
        residues = np.concatenate([residues, np.where(with_delay[:, None], res_in, 0.0)], axis=1)
        ua, ub, uc, ud = pade_unit_realization(order)
        m1_r = np.where(with_delay, (uc @ ub).item() / tau_safe, 0.0)
        m2_r = np.where(with_delay, (uc @ ua @ ub).item() / tau_safe**2, 0.0)
        d_r = np.where(with_delay, ud, 1.0)
    else:
        m1_r = m2_r = np.zeros(idx.size)
        d_r = np.ones(idx.size)
    feedthrough = d_h * d_r
    m1 = d_h * m1_r + m1_h * d_r
    m2 = d_h * m2_r + m1_h * m1_r + m2_h * d_r
    with np.errstate(all="ignore"):
        s1 = residues.sum(axis=1)
        s2 = (residues * poles).sum(axis=1)
        ok = np.abs(s1 - m1) <= MARKOV_RTOL * (np.abs(residues).sum(axis=1) + np.abs(m1))
        ok &= np.abs(s2 - m2) <= MARKOV_RTOL * (np.abs(residues * poles).sum(axis=1) + np.abs(m2))
        ok &= np.all(np.isfinite(residues), axis=1)
    return step_from_poles(poles, residues, feedthrough, dt_s, n_steps), ok


@functools.lru_cache(maxsize=16)
def _approximant_poles(order: int) -> np.ndarray:
    """Poles of the Padé approximant of ``e^(-p)`` in ``p`` (read-only)."""
    poles = np.roots(pade_polynomials(order)[1])
    poles.setflags(write=False)
    return poles


def _on_approximant_pole(points, tau_s, order, rtol: float = 1e-9) -> np.ndarray:
    """Whether each point (n_s, q) lies on a pole ``p / τ`` of an approximant of the delays
    ``tau_s`` (n_s, k), to ``rtol`` of the pole's modulus (bool, shape of ``points``)."""
    if tau_s.shape[1] == 0:
        return np.zeros(points.shape, dtype=bool)
    unit = _approximant_poles(order)
    poles = (unit[None, None, :] / tau_s[:, :, None]).reshape(tau_s.shape[0], -1)
    distance = np.abs(points[:, :, None] - poles[:, None, :])
    return np.any(distance <= rtol * np.abs(poles)[:, None, :], axis=2)


def expm_heave_step(a, b, c, d, input_delay_s, order, dt_s, n_steps) -> np.ndarray:
    """Step responses by exact zero-order-hold discretisation of the Padé-closed heave channel.

    ``a`` (n_s, n, n), ``b`` (n_s, n), ``c`` (n_s, n), ``d`` (n_s,); the input delay's
    approximant is put in series ahead of the plant.
    """
    n_s = a.shape[0]
    tau_in = np.asarray(input_delay_s, dtype=float)
    positive = tau_in > 0.0
    if positive.any() and not positive.all():
        # with and without an input delay apart: a sample's matrices do not depend on the others'
        y = np.empty((n_s, n_steps))
        for group in (positive, ~positive):
            y[group] = expm_heave_step(
                a[group], b[group], c[group], d[group], tau_in[group], order, dt_s, n_steps
            )
        return y
    if positive.any():
        ua, ub, uc, ud = pade_unit_realization(order)
        o = ua.shape[0]
        inv = 1.0 / tau_in
        n = a.shape[1]
        big = np.zeros((n_s, o + n, o + n))
        big[:, :o, :o] = ua[None] * inv[:, None, None]
        big[:, o:, :o] = b[:, :, None] * uc[None]
        big[:, o:, o:] = a
        b_new = np.concatenate([ub[None, :, 0] * inv[:, None], b * ud], axis=1)
        c = np.concatenate([np.zeros((n_s, o)) + (d[:, None] * uc[0])[:, :], c], axis=1)
        d = d * ud
        a, b = big, b_new
    n = a.shape[1]
    block = np.zeros((n_s, n + 1, n + 1))
    block[:, :n, :n] = a * dt_s
    block[:, :n, n] = b * dt_s
    phi = scipy.linalg.expm(block)
    a_d, b_d = phi[:, :n, :n], phi[:, :n, n]
    x = np.zeros((n_s, n))
    y = np.empty((n_s, n_steps))
    for k in range(n_steps):  # time steps, vectorised over the samples
        y[:, k] = np.einsum("si,si->s", c, x) + d
        x = np.einsum("sij,sj->si", a_d, x) + b_d
    return y


# ----------------------------------------------------------------------------- fit
def batch_heave_fit(y: np.ndarray, grid: dict, fit_window_s: float):
    """The heave fit of every step response ``y`` (n_s, n_steps) on ``grid`` (:func:`heave_grid`).

    Returns
    -------
    values : dict
        ``k_m_s_per_unit``, ``t_hdot_eq_s``, ``tau_hdot_eq_s``, ``r_squared`` (NaN when
        undefined).
    code : numpy.ndarray of uint8
        Reason code per sample.
    """
    n_s = y.shape[0]
    nan = np.full(n_s, np.nan)
    values = {
        "k_m_s_per_unit": nan.copy(),
        "t_hdot_eq_s": nan.copy(),
        "tau_hdot_eq_s": nan.copy(),
        "r_squared": nan.copy(),
    }
    code = np.full(n_s, grid["reason"], dtype=np.uint8)
    if grid["reason"] != R.DEFINED:
        return values, code
    first, stop, n_pad = grid["first"], grid["stop"], grid["n_pad"]
    time = grid["time"]
    amplitude = grid["amplitude"]
    padded = np.concatenate([np.zeros((n_s, n_pad)), y], axis=1)
    response = padded[:, first:stop]  # trim (mean before the step) is exactly 0
    before = padded[:, :first]
    trim = before.mean(axis=1)
    response = response - trim[:, None]
    n = response.shape[1]
    tail = response[:, -max(1, n // 10) :]
    level = tail.mean(axis=1)
    noise = _NOISE_FACTOR * before.std(axis=1)
    negligible = np.abs(level) <= _NEGLIGIBLE_RTOL * np.maximum(1.0, np.abs(padded).max(axis=1))
    moves = ~((np.abs(level) <= noise) | negligible)
    code[~moves] = R.HEAVE_NO_MOVE
    if not moves.any():
        return values, code
    rows = np.flatnonzero(moves)
    p, fun, converged = fit_first_order_steps(
        time, response[rows], level[rows], amplitude, fit_window_s
    )
    code[rows[~converged]] = R.HEAVE_FIT_FAILED
    good = rows[converged]
    total = ((response[rows] - response[rows].mean(axis=1, keepdims=True)) ** 2).sum(axis=1)
    r2 = 1.0 - (fun**2).sum(axis=1) / total
    values["k_m_s_per_unit"][good] = p[converged, 0]
    values["t_hdot_eq_s"][good] = p[converged, 1]
    values["tau_hdot_eq_s"][good] = p[converged, 2]
    values["r_squared"][good] = r2[converged]
    return values, code
