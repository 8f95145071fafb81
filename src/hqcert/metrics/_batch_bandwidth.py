"""Batched ADS-33E bandwidth and phase delay with exact delays.

The one implementation of the definitions of :mod:`hqcert.metrics.bandwidth` (whose
:func:`~hqcert.metrics.bandwidth.bandwidth` is a batch of one): the response is evaluated on a
log-spaced grid, the phase is unwrapped from the 2π branch nearest the reference phase at the
lowest grid point, the lowest crossing is the first grid interval whose end values change sign,
and each crossing is refined between its two grid points on the continuous phase ``φ(ω_left) +
angle(H(ω) / H(ω_left))`` (or the gain) to a relative tolerance of 1e-15 with a vectorised
Chandrupatla iteration over every sample and axis at once.
"""

from __future__ import annotations

import math

import numpy as np

from hqcert.errors import InputError
from hqcert.metrics import _batch_reasons as R
from hqcert.metrics._channel_plan import channel_plan
from hqcert.metrics._channels import (
    ChannelModel,
    LoopAlgebra,
    Structure,
    exact_delays,
    needed_entries,
)
from hqcert.metrics.threads import one_blas_thread

GAIN_MARGIN_DB = 6.0
PHASE_MARGIN_DEG = 45.0
#: Reference phase [deg] at the lowest grid point per response type (selects the 2π branch).
DEFAULT_LOW_FREQUENCY_PHASE_DEG = {"rate": -90.0, "acah": 0.0}
#: Largest phase change between grid points that the unwrapping accepts [rad].
_MAX_GRID_STEP_RAD = math.pi / 2
#: Relative frequency tolerance of the refined crossings.
_XTOL_REL = 1e-15

#: Quantities per axis, in the order of the value keys ``"<axis>.<quantity>"``.
QUANTITIES = (
    "omega_bw_rad_s",
    "omega_bw_phase_rad_s",
    "omega_bw_gain_rad_s",
    "omega_180_rad_s",
    "tau_p_s",
    "limited_by",
    "pio_susceptible",
)
_EPS = np.finfo(float).eps
#: Relative tolerance of the refined crossings (brentq in ``bandwidth`` uses about 2e-15).
ROOT_RTOL = 1e-13
#: Evaluations with fewer points pivot every loop solve (overhead-bound anyway).
PIVOT_BELOW = 2048


class AttitudeResponses:
    """Closed-loop responses ``H(jω)`` of several external channels of a batch, exact delays.

    Parameters
    ----------
    A, B, C, D : numpy.ndarray
        Stacked plant matrices of the samples.
    input_delay_s, internal_delay_s : numpy.ndarray
        Delays per sample, shapes ``(n_s, m)`` and ``(n_s, k)`` [s].
    structure : Structure
    pairs : sequence of (output row, input column)
    model : ChannelModel, optional
        A channel model of these samples with (at least) the pairs' entries; built when
        omitted.
    """

    def __init__(
        self, A, B, C, D, input_delay_s, internal_delay_s, structure: Structure, pairs, model=None
    ):
        if model is None:
            rows = [r for r, _ in pairs] + structure.z_rows
            cols = [c for _, c in pairs] + structure.w_cols
            states = np.flatnonzero(structure.relevant(rows, cols))
            model = ChannelModel(A, B, C, D, structure, states, needed_entries(structure, pairs))
        self.model = model
        self.loop = LoopAlgebra(self.model.index, structure, pairs)
        self.tau = np.asarray(internal_delay_s, dtype=float)
        self.tau_in = np.asarray(input_delay_s, dtype=float)[:, [c for _, c in pairs]]

    @classmethod
    def of_batch(cls, batch, pairs) -> AttitudeResponses:
        """The responses of the channels ``pairs`` of a
        :class:`~hqcert.model.linear_batch.LinearModelBatch`, from the channel model of its
        channel plan (:func:`hqcert.metrics._channel_plan.channel_plan`)."""
        structure = Structure.of(batch)
        plan = channel_plan(batch.nominal, structure, pairs)
        A, B, C, D = batch.A, batch.B, batch.C, batch.D
        return cls(
            A,
            B,
            C,
            D,
            batch.input_delay_s,
            batch.internal_delay_s,
            structure,
            plan.pairs,
            model=plan.model(A, B, C, D, structure),
        )

    @property
    def n_samples(self) -> int:
        return self.tau.shape[0]

    def __call__(self, omega_rad_s: np.ndarray, rows=None) -> np.ndarray:
        """Responses at ``omega`` (shape (n_rows, q) or (q,)) [rad/s], shape (n_pairs, n_rows, q).

        ``rows`` (slice or index array) selects the samples (all when omitted).
        """
        rows = slice(None) if rows is None else rows
        tau = self.tau[rows]
        omega = np.asarray(omega_rad_s, dtype=float)
        if omega.ndim == 1:
            omega = np.broadcast_to(omega, (tau.shape[0], omega.size))
        P = self.model.evaluate(1j * omega, rows=rows)
        h = self.loop.responses(P, exact_delays(omega, tau), pivot=omega.size < PIVOT_BELOW)
        angle = self.tau_in[rows].T[:, :, None] * omega[None]
        factor = np.empty(angle.shape, dtype=complex)
        factor.real = np.cos(angle)
        factor.imag = -np.sin(angle)
        return h * factor

    def on_grid(self, omega_rad_s: np.ndarray, chunk: int) -> np.ndarray:
        """Responses on a common grid, shape (n_pairs, n_s, n_w), ``chunk`` samples at a time."""
        out = np.empty((len(self.loop.pairs), self.n_samples, omega_rad_s.size), dtype=complex)
        for lo in range(0, self.n_samples, chunk):
            rows = slice(lo, min(self.n_samples, lo + chunk))
            out[:, rows] = self(omega_rad_s, rows)
        return out


class OneResponse:
    """One SISO response ``H(ω)`` as a batch of one sample and one pair (the scalar path).

    Parameters
    ----------
    response : callable
        Vectorised ``response(omega_rad_s) -> complex ndarray`` of the shape of its argument.
    """

    n_samples = 1

    def __init__(self, response):
        self._response = response

    def __call__(self, omega_rad_s: np.ndarray, rows=None) -> np.ndarray:
        """Responses at ``omega`` (shape (1, q) or (q,)) [rad/s], shape (1, 1, q)."""
        omega = np.asarray(omega_rad_s, dtype=float).reshape(-1)
        values = np.asarray(self._response(omega), dtype=complex)
        if values.shape != omega.shape:
            raise InputError(
                f"response returned shape {values.shape} for {omega.shape} frequencies",
                field="response",
            )
        return values[None, None, :]

    def on_grid(self, omega_rad_s: np.ndarray, chunk: int) -> np.ndarray:
        """Responses on the grid, shape (1, 1, n_w)."""
        return self(omega_rad_s)


@one_blas_thread
@np.errstate(divide="ignore", invalid="ignore")  # unusable responses give NaN, with a code
def batch_bandwidth(
    responses: AttitudeResponses | OneResponse,
    response_types: list[str],
    band_rad_s: tuple[float, float],
    n_grid: int,
    grid_chunk: int = 32,
    reference_phase_deg: list[float] | None = None,
) -> tuple[list[dict[str, np.ndarray]], list[dict[str, np.ndarray]], _Curves]:
    """Bandwidth and phase delay of every pair of ``responses`` for every sample.

    Parameters
    ----------
    responses : AttitudeResponses or OneResponse
        One pair per attitude axis.
    response_types : list of {"rate", "acah"}
        Per pair.
    band_rad_s : (float, float)
        Search band [rad/s].
    n_grid : int
        Grid points over the band.
    grid_chunk : int
        Samples per evaluation on the grid (bounds the memory).
    reference_phase_deg : list of float, optional
        Per pair, the phase [deg] selecting the 2π branch at the lowest grid point (default
        :data:`~hqcert.metrics.bandwidth.DEFAULT_LOW_FREQUENCY_PHASE_DEG` of its type).

    Returns
    -------
    values : list of dict
        Per pair, :data:`QUANTITIES` to arrays of shape (n_s,): floats (NaN when undefined),
        ``limited_by`` as strings (``""`` when undefined) and ``pio_susceptible`` as bools.
    codes : list of dict
        Per pair, the reason code of every quantity (:mod:`hqcert.metrics._batch_reasons`).
    curves : _Curves
        The grid, the values on it, their continuous phase [rad] and gain [dB].
    """
    n_axes = len(response_types)
    grid = np.geomspace(band_rad_s[0], band_rad_s[1], int(n_grid))
    values = responses.on_grid(grid, grid_chunk)  # (n_axes, n_s, n_w)
    n_s = values.shape[1]
    if reference_phase_deg is None:
        reference_phase_deg = [DEFAULT_LOW_FREQUENCY_PHASE_DEG[t] for t in response_types]
    curves = _Curves(grid, values, reference_phase_deg)
    code = {q: np.zeros((n_axes, n_s), dtype=np.uint8) for q in QUANTITIES}
    usable = curves.usable
    unusable_code = np.where(curves.finite, R.BW_PHASE_TOO_FAST, R.BW_NOT_FINITE)
    for q in QUANTITIES:
        if q != "pio_susceptible":
            code[q] = np.where(usable, code[q], unusable_code).astype(np.uint8)

    # lowest -135 deg and -180 deg crossings, refined together
    targets = (-math.pi + math.radians(PHASE_MARGIN_DEG), -math.pi)
    lo, hi, f_lo, f_hi, exact, bracketed, guess = [], [], [], [], [], [], []
    for target in targets:
        parts = _lowest_bracket(grid, curves.phase - target, usable)
        stores = (lo, hi, f_lo, f_hi, exact, bracketed, guess)
        for store, part in zip(stores, parts, strict=True):
            store.append(part)
    lo, hi = np.concatenate(lo).T, np.concatenate(hi).T  # (n_s, 2 n_axes)
    f_lo, f_hi = np.concatenate(f_lo).T, np.concatenate(f_hi).T
    exact, bracketed = np.concatenate(exact).T, np.concatenate(bracketed).T
    guess = np.concatenate(guess).T
    axis_of = np.tile(np.arange(n_axes), 2)
    target_of = np.repeat(np.array(targets), n_axes)

    def phase_error(omega, rows):
        return curves.phase_at(omega, axis_of, responses, rows) - target_of

    roots = _bracketed_roots(
        phase_error, lo, hi, f_lo, f_hi, bracketed, _XTOL_REL * lo, guess=guess
    )
    roots = np.where(bracketed, roots, exact)
    omega_phase = roots[:, :n_axes].T  # (n_axes, n_s)
    omega_180 = roots[:, n_axes:].T

    # gain at omega_180 and phase at 2 omega_180, in one evaluation
    has_180 = np.isfinite(omega_180)
    in_band = has_180 & (2.0 * omega_180 <= band_rad_s[1])
    probe = np.concatenate(
        [np.where(has_180, omega_180, grid[0]).T, np.where(in_band, 2.0 * omega_180, grid[0]).T],
        axis=1,
    )
    probe_axes = np.tile(np.arange(n_axes), 2)
    h_probe = _select(responses(probe), probe_axes)
    gain_180_db = 20.0 * np.log10(np.abs(h_probe[:, :n_axes])).T
    phase_2w180 = curves.phase_from(probe[:, n_axes:], h_probe[:, n_axes:], np.arange(n_axes)).T
    tau_p = np.where(
        in_band, (-math.pi - phase_2w180) / (2.0 * np.where(has_180, omega_180, 1.0)), np.nan
    )

    # gain bandwidth: lowest crossing of gain(omega_180) + 6 dB below omega_180
    target_db = gain_180_db + GAIN_MARGIN_DB
    g_lo, g_hi, gf_lo, gf_hi, g_exact, g_bracketed, g_guess = _gain_brackets(
        grid, curves.gain_db, omega_180, gain_180_db, target_db, has_180
    )

    def gain_error(omega, rows):
        h = _select(responses(omega, rows), np.arange(n_axes))
        return 20.0 * np.log10(np.abs(h)) - target_db.T[rows]

    gain_roots = _bracketed_roots(
        gain_error,
        g_lo.T,
        g_hi.T,
        gf_lo.T,
        gf_hi.T,
        g_bracketed.T,
        _XTOL_REL * g_lo.T,
        guess=g_guess.T,
    )
    omega_gain = np.where(g_bracketed.T, gain_roots, g_exact.T).T

    out = []
    codes = []
    for a, response_type in enumerate(response_types):
        ok = usable[a]
        phase_bw = np.where(ok, omega_phase[a], np.nan)
        w180 = np.where(ok, omega_180[a], np.nan)
        gain_bw = np.where(ok & np.isfinite(w180), omega_gain[a], np.nan)
        tp = np.where(ok & np.isfinite(w180), tau_p[a], np.nan)
        c = {q: code[q][a].copy() for q in QUANTITIES}
        no_phase = ok & ~np.isfinite(phase_bw)
        no_180 = ok & ~np.isfinite(w180)
        c["omega_bw_phase_rad_s"][no_phase] = R.BW_NO_PHASE_135
        c["omega_180_rad_s"][no_180] = R.BW_NO_PHASE_180
        c["omega_bw_gain_rad_s"][no_180] = R.BW_NO_PHASE_180
        c["tau_p_s"][no_180] = R.BW_NO_PHASE_180
        c["omega_bw_gain_rad_s"][ok & ~no_180 & ~np.isfinite(gain_bw)] = R.BW_NO_GAIN
        c["tau_p_s"][ok & ~no_180 & ~np.isfinite(tp)] = R.BW_2W180_ABOVE_BAND
        if response_type == "acah":
            bw = phase_bw
            pio = np.isfinite(gain_bw) & np.isfinite(phase_bw) & (gain_bw < phase_bw)
            c["omega_bw_rad_s"][no_phase] = R.BW_ACAH_NO_PHASE
        else:
            both = np.isfinite(gain_bw) & np.isfinite(phase_bw)
            practice = ~np.isfinite(w180) & np.isfinite(phase_bw)
            bw = np.where(both, np.minimum(gain_bw, phase_bw), np.where(practice, phase_bw, np.nan))
            pio = np.zeros(n_s, dtype=bool)
            c["omega_bw_rad_s"][ok & practice] = R.BW_PHASE_PRACTICE
            c["omega_bw_rad_s"][ok & ~np.isfinite(bw)] = R.BW_RATE_UNDEFINED
        defined = np.isfinite(bw)
        limited = np.where(defined, np.where(bw == phase_bw, "phase", "gain"), "").astype("<U5")
        c["limited_by"] = np.where(defined, R.DEFINED, c["omega_bw_rad_s"]).astype(np.uint8)
        c["pio_susceptible"][:] = R.DEFINED
        out.append(
            {
                "omega_bw_rad_s": bw,
                "omega_bw_phase_rad_s": phase_bw,
                "omega_bw_gain_rad_s": gain_bw,
                "omega_180_rad_s": w180,
                "tau_p_s": tp,
                "limited_by": limited,
                "pio_susceptible": pio & ok,
            }
        )
        codes.append(c)
    return out, codes, curves


class _Curves:
    """Grid values, continuous phase [rad] and gain [dB] of every axis and sample."""

    def __init__(self, grid: np.ndarray, values: np.ndarray, reference_phase_deg: list[float]):
        self.grid = grid
        self.values = values
        self.finite = np.all(np.isfinite(values) & (values != 0), axis=2)
        safe = np.where(self.finite[:, :, None], values, 1.0)
        steps = np.angle(safe[:, :, 1:] / safe[:, :, :-1])
        self.usable = self.finite & ~(np.max(np.abs(steps), axis=2) > _MAX_GRID_STEP_RAD)
        reference = np.radians(np.asarray(reference_phase_deg, dtype=float))[:, None]
        start = np.angle(safe[:, :, 0])
        start = start + 2.0 * math.pi * np.round((reference - start) / (2.0 * math.pi))
        self.phase = np.concatenate(
            [start[:, :, None], start[:, :, None] + np.cumsum(steps, axis=2)], axis=2
        )
        self.gain_db = 20.0 * np.log10(np.abs(safe))
        self._safe = safe

    def phase_from(self, omega, h, axis_of, rows=None) -> np.ndarray:
        """Continuous phase at ``omega`` (n_rows, q) from the values ``h`` there, per column."""
        left = np.clip(np.searchsorted(self.grid, omega, side="right") - 1, 0, self.grid.size - 2)
        samples = np.arange(self.values.shape[1]) if rows is None else np.asarray(rows)
        samples = samples[:, None]
        axes = np.broadcast_to(axis_of[None, :], omega.shape)
        ratio = h / self._safe[axes, samples, left]
        return self.phase[axes, samples, left] + np.angle(ratio)

    def phase_at(self, omega, axis_of, responses, rows=None) -> np.ndarray:
        """Continuous phase at ``omega`` (n_rows, q) [rad/s] for the axis of each column."""
        return self.phase_from(omega, _select(responses(omega, rows), axis_of), axis_of, rows)


def _select(h: np.ndarray, axis_of: np.ndarray) -> np.ndarray:
    """``h[axis_of[j], :, j]`` for every column ``j``: (n_pairs, n_s, q) → (n_s, q)."""
    return h[axis_of, :, np.arange(axis_of.size)].T


def _lowest_bracket(nodes: np.ndarray, values: np.ndarray, usable: np.ndarray):
    """First sign change of ``values`` (n_axes, n_s, n_nodes) along a common node grid.

    Returns ``lo, hi, f_lo, f_hi, exact, bracketed, guess`` of shape (n_axes, n_s): the
    bracketing nodes and values, the root when it is a node (NaN otherwise), whether to refine
    and a starting point (:func:`_inverse_cubic`).
    """
    signs = np.sign(values)
    hits = (signs[..., :-1] == 0) | (signs[..., :-1] * signs[..., 1:] < 0)
    any_hit = hits.any(axis=-1) & usable
    i = np.argmax(hits, axis=-1)
    take = np.take_along_axis
    s_i = take(signs, i[..., None], axis=-1)[..., 0]
    node_zero = any_hit & (s_i == 0)
    last_zero = ~hits.any(axis=-1) & (signs[..., -1] == 0) & usable
    exact = np.where(node_zero, nodes[i], np.where(last_zero, nodes[-1], np.nan))
    bracketed = any_hit & ~node_zero
    lo = nodes[i]
    hi = nodes[np.minimum(i + 1, nodes.size - 1)]
    f_lo = take(values, i[..., None], axis=-1)[..., 0]
    f_hi = take(values, np.minimum(i + 1, nodes.size - 1)[..., None], axis=-1)[..., 0]
    guess = _inverse_cubic(np.broadcast_to(nodes, values.shape), values, i)
    return lo, hi, f_lo, f_hi, exact, bracketed, guess


def _gain_brackets(grid, gain_db, omega_180, gain_180_db, target_db, has_180):
    """Brackets of the lowest gain crossing over ``grid < omega_180`` plus ``omega_180``."""
    n_w = grid.size
    w180 = np.where(has_180, omega_180, -np.inf)
    below = grid[None, None, :] < w180[..., None]
    n_below = below.sum(axis=-1)
    nodes = np.where(below, grid, np.nan)
    nodes = np.concatenate([nodes, np.full((*nodes.shape[:2], 1), np.nan)], axis=-1)
    values = np.where(below, gain_db - target_db[..., None], np.nan)
    values = np.concatenate([values, np.full((*values.shape[:2], 1), np.nan)], axis=-1)
    last = n_below[..., None]
    np.put_along_axis(nodes, last, np.where(has_180, omega_180, np.nan)[..., None], axis=-1)
    np.put_along_axis(
        values, last, np.where(has_180, gain_180_db - target_db, np.nan)[..., None], axis=-1
    )
    signs = np.sign(values)
    pair_valid = np.arange(n_w)[None, None, :] < n_below[..., None]
    hits = ((signs[..., :-1] == 0) | (signs[..., :-1] * signs[..., 1:] < 0)) & pair_valid
    any_hit = hits.any(axis=-1) & has_180
    i = np.argmax(hits, axis=-1)
    take = np.take_along_axis
    s_i = take(signs, i[..., None], axis=-1)[..., 0]
    node_zero = any_hit & (s_i == 0)
    last_sign = take(signs, last, axis=-1)[..., 0]
    last_zero = ~hits.any(axis=-1) & (last_sign == 0) & has_180
    lo = take(nodes, i[..., None], axis=-1)[..., 0]
    hi = take(nodes, (i + 1)[..., None], axis=-1)[..., 0]
    f_lo = take(values, i[..., None], axis=-1)[..., 0]
    f_hi = take(values, (i + 1)[..., None], axis=-1)[..., 0]
    exact = np.where(
        node_zero, lo, np.where(last_zero, np.where(has_180, omega_180, np.nan), np.nan)
    )
    bracketed = any_hit & ~node_zero
    guess = _inverse_cubic(nodes, values, i)
    safe = grid[0]
    return (
        np.where(bracketed, lo, safe),
        np.where(bracketed, hi, safe * (1 + 1e-3)),
        np.where(bracketed, f_lo, -1.0),
        np.where(bracketed, f_hi, 1.0),
        exact,
        bracketed,
        guess,
    )


def _inverse_cubic(nodes: np.ndarray, values: np.ndarray, i: np.ndarray) -> np.ndarray:
    """Zero of ``values`` near ``[nodes[i], nodes[i+1]]`` by inverse cubic interpolation.

    Uses the nodes ``i-1 .. i+2`` (shifted to stay inside, log of the node as abscissa); NaN
    where the four values are not strictly monotonic (the inverse is then not a function).
    """
    n = nodes.shape[-1]
    first = np.clip(i - 1, 0, max(n - 4, 0))
    index = first[..., None] + np.arange(min(4, n))
    x = np.log(np.take_along_axis(nodes, index, axis=-1))
    f = np.take_along_axis(values, index, axis=-1)
    with np.errstate(all="ignore"):
        steps = np.diff(f, axis=-1)
        monotonic = np.all(steps > 0, axis=-1) | np.all(steps < 0, axis=-1)
        estimate = np.zeros(i.shape)
        for j in range(index.shape[-1]):
            weight = np.ones(i.shape)
            for m in range(index.shape[-1]):
                if m != j:
                    weight = weight * (0.0 - f[..., m]) / (f[..., j] - f[..., m])
            estimate = estimate + weight * x[..., j]
        out = np.exp(estimate)
    return np.where(monotonic & np.isfinite(out), out, np.nan)


def _bracketed_roots(func, lo, hi, f_lo, f_hi, active, xatol, maxiter: int = 200, guess=None):
    """Roots of ``func`` in the brackets ``[lo, hi]`` (Chandrupatla), vectorised.

    ``func(x, rows)`` maps the points of the sample rows ``rows`` (shape ``(len(rows), q)``)
    to values; only rows with a root still moving are evaluated, and the elements that are not
    ``active`` are left as NaN in the result. The first
    point is ``guess`` where it lies inside the bracket (else regula falsi). The iteration
    stops per element when the bracket is below ``ROOT_RTOL |x| + xatol`` or the value is
    exactly zero.
    """
    lo = np.where(active, lo, 1.0)
    hi = np.where(active, hi, 1.0 + 1e-3)
    xatol = np.where(active, xatol, 0.0)
    x1, f1 = lo.astype(float), np.where(active, f_lo, -1.0)
    x2, f2 = hi.astype(float), np.where(active, f_hi, 1.0)
    x3, f3 = x1.copy(), f1.copy()
    with np.errstate(all="ignore"):
        t = np.clip(np.nan_to_num(f1 / (f1 - f2), nan=0.5), 0.05, 0.95)  # regula falsi
        if guess is not None:
            t_guess = (guess - x1) / (x2 - x1)
            inside = np.isfinite(t_guess) & (t_guess > 1e-3) & (t_guess < 1.0 - 1e-3)
            t = np.where(inside, t_guess, t)
    result = np.full(lo.shape, np.nan)
    done = ~active
    with np.errstate(all="ignore"):
        for _ in range(maxiter):
            if done.all():
                break
            x = np.where(done, x1, x1 + t * (x2 - x1))
            rows = np.flatnonzero(~done.all(axis=1))  # samples with a root still moving
            f = f1.copy()
            f[rows] = func(x[rows], rows)
            live = ~done
            same = np.sign(f) == np.sign(f1)
            x3 = np.where(live, np.where(same, x1, x2), x3)
            f3 = np.where(live, np.where(same, f1, f2), f3)
            x2n = np.where(same, x2, x1)
            f2n = np.where(same, f2, f1)
            x2 = np.where(live, x2n, x2)
            f2 = np.where(live, f2n, f2)
            x1 = np.where(live, x, x1)
            f1 = np.where(live, f, f1)
            pick1 = np.abs(f1) < np.abs(f2)
            xm = np.where(pick1, x1, x2)
            fm = np.where(pick1, f1, f2)
            tol = ROOT_RTOL * np.abs(xm) + xatol
            tl = 0.5 * tol / np.abs(x2 - x1)
            converged = live & ((tl > 0.5) | (fm == 0) | ~np.isfinite(tl))
            result = np.where(converged, xm, result)
            done = done | converged
            xi = (x1 - x2) / (x3 - x2)
            phi = (f1 - f2) / (f3 - f2)
            alpha = (x3 - x1) / (x2 - x1)
            interpolate = (1.0 - np.sqrt(1.0 - xi) < phi) & (phi < np.sqrt(xi))
            t_new = np.where(
                interpolate,
                f1 / (f1 - f2) * f3 / (f3 - f2) - alpha * f1 / (f3 - f1) * f2 / (f2 - f3),
                0.5,
            )
            t_new = np.clip(np.nan_to_num(t_new, nan=0.5), tl, 1.0 - tl)
            t = np.where(done, t, t_new)
    result = np.where(done | ~active, result, np.where(np.abs(f1) < np.abs(f2), x1, x2))
    return result
