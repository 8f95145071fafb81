"""Shared machinery of the batched linear metrics: structure, channel models and loop algebra.

A :class:`~hqcert.model.linear_batch.LinearModelBatch` is a plant ``P`` per sample whose last
``k`` inputs ``w`` and outputs ``z`` are closed by delays, ``w_k = Δ_k z_k`` (exact
``e^(-s τ_k)`` or a Padé approximant). Everything here is vectorised over the samples.

* :class:`Structure`: the union sparsity pattern of the batch and graph reachability, used to
  keep only the states on a path between the inputs and outputs a metric needs (an exact
  reduction: the removed states do not change those transfer functions).
* :class:`ChannelModel`: the needed entries of ``P(s)`` in pole–residue form,
  ``P(s) = Σ R_i / (s - λ_i) + D``, from one eigendecomposition per connected block of states
  and sample, equal poles merged; samples whose eigenvector matrix is ill-conditioned are
  evaluated by solving the resolvent instead.
* :class:`LoopAlgebra`: closes the delay channels. The channels are split into a set ``S``
  without structural coupling among themselves (``P_SS ≡ 0``) and the rest ``C``; eliminating
  ``S`` exactly leaves the ``|C|×|C|`` loop matrix ``M = I - (P_CC + P_CS Δ_S P_SC) Δ_C`` with
  ``det M = det(I - P22 Δ)``, solved by vectorised Gaussian elimination
  (:func:`solve_small`, :func:`solve_small_checked`).
* :func:`close_delays`: the Padé-closed state space of stacked plants (for eigenvalues and the
  heave checks).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
from scipy.sparse.csgraph import connected_components

from hqcert.model.linear import MODAL_CONDITION_LIMIT
from hqcert.model.pade import pade_polynomials, pade_unit_realization

#: Poles equal to this relative tolerance are evaluated as one pole with the summed residue.
MERGE_RTOL = 1e-12
#: Where unused and ill-conditioned poles are put (their residues are zero).
FAR_POLE = -1e150
#: Elimination without pivoting is kept where every pivot is at least this fraction of the
#: largest entry of its column (error growth below 1e3); other points are pivoted.
NO_PIVOT_RATIO = 1e-3


# ----------------------------------------------------------------------------- structure
@dataclass(frozen=True, eq=False)
class Structure:
    """Union sparsity pattern of a batch (nominal and every sample) and its graph.

    Attributes
    ----------
    n, m, p, k : int
        States, external inputs, external outputs and internal delay channels.
    pattern_A, pattern_B, pattern_C, pattern_D : numpy.ndarray of bool
        Entries that are nonzero in the nominal or in any sample.
    """

    n: int
    m: int
    p: int
    k: int
    pattern_A: np.ndarray
    pattern_B: np.ndarray
    pattern_C: np.ndarray
    pattern_D: np.ndarray

    @classmethod
    def of(cls, batch) -> Structure:
        """The structure of a :class:`~hqcert.model.linear_batch.LinearModelBatch`."""
        n, m, p, k = batch.dimensions
        patterns = {
            name: (getattr(batch, name) != 0.0).any(axis=0) | (getattr(batch.nominal, name) != 0.0)
            for name in ("A", "B", "C", "D")
        }
        return cls(n, m, p, k, *(patterns[name] for name in ("A", "B", "C", "D")))

    @property
    def w_cols(self) -> list[int]:
        """Columns of ``B`` and ``D`` that are delay outputs ``w``."""
        return list(range(self.m, self.m + self.k))

    @property
    def z_rows(self) -> list[int]:
        """Rows of ``C`` and ``D`` that are delay inputs ``z``."""
        return list(range(self.p, self.p + self.k))

    def reach(self, cols) -> np.ndarray:
        """States reachable from the ``B`` columns ``cols`` (bool, shape (n,))."""
        return self._reach(tuple(sorted({int(c) for c in cols}))).copy()

    def coreach(self, rows) -> np.ndarray:
        """States from which the ``C`` rows ``rows`` are reachable (bool, shape (n,))."""
        return self._coreach(tuple(sorted({int(r) for r in rows}))).copy()

    def _reach(self, cols: tuple[int, ...]) -> np.ndarray:
        cache = self.__dict__.setdefault("_reach_cache", {})
        if cols not in cache:
            seeds = self.pattern_B[:, list(cols)].any(axis=1)
            cache[cols] = _closure(self.pattern_A, seeds)
        return cache[cols]

    def _coreach(self, rows: tuple[int, ...]) -> np.ndarray:
        cache = self.__dict__.setdefault("_coreach_cache", {})
        if rows not in cache:
            seeds = self.pattern_C[list(rows)].any(axis=0)
            cache[rows] = _closure(self.pattern_A.T, seeds)
        return cache[rows]

    def relevant(self, rows, cols) -> np.ndarray:
        """States on some path from the columns ``cols`` to the rows ``rows`` (bool)."""
        return self.reach(cols) & self.coreach(rows)

    def entry_nonzero(self, row: int, col: int) -> bool:
        """Whether ``P[row, col](s)`` can be nonzero (a state path or a feedthrough)."""
        return bool(self.pattern_D[row, col] or self.relevant([row], [col]).any())

    def components(self, states: np.ndarray) -> list[np.ndarray]:
        """Connected (undirected) blocks of ``A`` among ``states`` (index arrays)."""
        if states.size == 0:
            return []
        sub = self.pattern_A[np.ix_(states, states)]
        count, labels = connected_components(sub | sub.T, directed=False)
        return [states[labels == g] for g in range(count)]

    def strong_components(self, states: np.ndarray) -> list[np.ndarray]:
        """Strongly connected blocks of ``A`` among ``states`` (index arrays)."""
        if states.size == 0:
            return []
        sub = self.pattern_A[np.ix_(states, states)]
        count, labels = connected_components(sub, directed=True, connection="strong")
        return [states[labels == g] for g in range(count)]


def _closure(adjacency: np.ndarray, seeds: np.ndarray) -> np.ndarray:
    """Nodes reachable from ``seeds`` along ``adjacency[i, j]`` = edge ``j -> i``."""
    reached = seeds.copy()
    frontier = seeds.copy()
    while frontier.any():
        new = adjacency[:, frontier].any(axis=1) & ~reached
        reached |= new
        frontier = new
    return reached


def needed_entries(structure: Structure, pairs, *, loop: bool = True) -> list[tuple[int, int]]:
    """The structurally nonzero entries of ``P`` that closing the delays for ``pairs`` needs.

    Parameters
    ----------
    structure : Structure
    pairs : sequence of (output row, input column)
        External channels whose closed-loop responses are wanted.
    loop : bool
        Include every structurally nonzero ``P22`` entry (delay input ← delay output).
    """
    z, w = structure.z_rows, structure.w_cols
    wanted = []
    for row, col in pairs:
        wanted += [(row, col), *((row, j) for j in w), *((i, col) for i in z)]
    if loop:
        wanted += [(i, j) for i in z for j in w]
    entries, seen = [], set()
    for entry in wanted:
        if entry not in seen and structure.entry_nonzero(*entry):
            seen.add(entry)
            entries.append(entry)
    return entries


# ----------------------------------------------------------------------------- channel model
@dataclass(eq=False)
class _Block:
    """One connected block of states in pole–residue form for the entries it reaches."""

    entries: np.ndarray  # indices into the channel model's entry list
    poles: np.ndarray  # (n_s, n_g) complex
    residues: np.ndarray  # (n_s, n_entries, n_g) complex, zero for ill-conditioned samples
    bad: np.ndarray  # indices of the samples evaluated by the resolvent
    a: np.ndarray | None  # (n_bad, n_g, n_g) for the resolvent samples
    b: np.ndarray | None  # (n_bad, n_g, n_cols)
    c: np.ndarray | None  # (n_bad, n_rows, n_g)
    row_index: np.ndarray  # entry -> row of c
    col_index: np.ndarray  # entry -> column of b


class ChannelModel:
    """Entries ``P[r, c](s)`` of a batch's plants, vectorised over samples and points ``s``.

    Parameters
    ----------
    A, B, C, D : numpy.ndarray
        Stacked plant matrices of the samples, shapes ``(n_s, n, n)`` etc.
    structure : Structure
        Union pattern the blocks and paths are taken from.
    states : numpy.ndarray of int
        The states kept (every state on a path of a wanted entry must be in it).
    entries : sequence of (row, col)
        The wanted entries: row of ``C``/``D``, column of ``B``/``D``.
    merge_rtol : float, optional
        Poles equal to this relative tolerance are evaluated as one (default ``MERGE_RTOL``).
    """

    def __init__(self, A, B, C, D, structure: Structure, states, entries, merge_rtol=None):
        self.entries = [tuple(map(int, e)) for e in entries]
        self.index = {e: i for i, e in enumerate(self.entries)}
        self.n_samples = int(A.shape[0])
        rows = np.array([r for r, _ in self.entries], dtype=int)
        cols = np.array([c for _, c in self.entries], dtype=int)
        self.d = np.ascontiguousarray(D[:, rows, cols]).astype(complex)
        self.blocks: list[_Block] = []
        states = np.asarray(states, dtype=int)
        reach = {c: structure.reach([c]) for c in set(cols.tolist())}
        coreach = {r: structure.coreach([r]) for r in set(rows.tolist())}
        for block_states in structure.components(states):
            inside = np.zeros(structure.n, dtype=bool)
            inside[block_states] = True
            selected = np.array(
                [
                    e
                    for e, (r, c) in enumerate(self.entries)
                    if (reach[c] & coreach[r] & inside).any()
                ],
                dtype=int,
            )
            if selected.size:
                self.blocks.append(
                    _modal_block(A, B, C, block_states, selected, rows[selected], cols[selected])
                )
        self.merge_rtol = MERGE_RTOL if merge_rtol is None else merge_rtol
        merged = self.merged_form(self.merge_rtol)
        self.poles_merged, self.residues_merged, self.multiplicity = merged
        self._bad = [block for block in self.blocks if block.bad.size]

    def evaluate(self, s: np.ndarray, *, derivative: bool = False, rows=None):
        """The entries at the points ``s`` (shape (n_rows, q), complex).

        Parameters
        ----------
        s : numpy.ndarray, shape (n_rows, q)
        derivative : bool
        rows : slice or array of int, optional
            The samples ``s`` belongs to (all when omitted).

        Returns
        -------
        P : numpy.ndarray, shape (n_rows, n_entries, q)
        dP : numpy.ndarray, shape (n_rows, n_entries, q)
            ``dP/ds``; only with ``derivative``.
        """
        s = np.asarray(s, dtype=complex)
        rows = slice(None) if rows is None else rows
        if isinstance(rows, slice):
            rows_index = np.arange(self.n_samples)[rows]
        else:
            rows_index = np.asarray(rows, dtype=int)
        q = s.shape[1]
        weights = _reciprocal(s[:, None, :] - self.poles_merged[rows][:, :, None])
        residues = self.residues_merged[rows]
        if derivative:
            both = residues @ np.concatenate([weights, weights * weights], axis=2)
            out = both[:, :, :q] + self.d[rows][:, :, None]
            dout = -both[:, :, q:]
        else:
            out = residues @ weights
            out += self.d[rows][:, :, None]
            dout = None
        for block in self._bad:
            inside = np.isin(block.bad, rows_index)
            if inside.any():
                local = np.flatnonzero(np.isin(rows_index, block.bad))
                which = np.searchsorted(block.bad, rows_index[local])
                value, dvalue = _resolvent_entries(block, s[local], derivative, which)
                grid = np.ix_(local, block.entries)
                out[grid] += value
                if derivative:
                    dout[grid] += dvalue
        return (out, dout) if derivative else out

    def merged_form(self, rtol: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Poles of all blocks with the equal ones (to ``rtol``) merged, per sample.

        Returns
        -------
        poles : numpy.ndarray, shape (n_s, n_m), complex
            Distinct poles; padding poles are far away (their residues are zero).
        residues : numpy.ndarray, shape (n_s, n_entries, n_m), complex
            Summed residues of every entry (zero for resolvent samples).
        multiplicity : numpy.ndarray of int, shape (n_s, n_m)
            How many poles each merged pole stands for (0 for padding).
        """
        poles, _ = self.poles()
        n_s, n_p = poles.shape
        n_e = len(self.entries)
        full = np.zeros((n_s, n_e, n_p), dtype=complex)
        at = 0
        for block in self.blocks:
            width = block.poles.shape[1]
            full[:, block.entries, at : at + width] = block.residues
            at += width
        if n_p == 0:
            return poles, full, np.zeros((n_s, 0), int)
        order = np.argsort(poles, axis=1, kind="stable")
        sorted_poles = np.take_along_axis(poles, order, axis=1)
        gap = np.abs(np.diff(sorted_poles, axis=1))
        size = np.maximum(1.0, np.abs(sorted_poles[:, 1:]))
        new = np.concatenate([np.ones((n_s, 1), bool), gap > rtol * size], axis=1)
        cluster_sorted = np.cumsum(new, axis=1) - 1
        width = int(cluster_sorted.max()) + 1
        if width == n_p and np.all(order == np.arange(n_p)):
            multiplicity = np.ones((n_s, n_p), dtype=int)
            merged = poles.copy()
        else:
            cluster = np.empty_like(cluster_sorted)
            np.put_along_axis(cluster, order, cluster_sorted, axis=1)
            onehot = (cluster[:, :, None] == np.arange(width)[None, None, :]).astype(float)
            multiplicity = onehot.sum(axis=1).astype(int)
            merged = np.where(
                multiplicity > 0,
                (poles[:, None, :] @ onehot)[:, 0, :] / np.maximum(multiplicity, 1),
                FAR_POLE,
            )
            full = full @ onehot
        for block in self.blocks:
            merged[block.bad] = np.where(multiplicity[block.bad] > 0, FAR_POLE, merged[block.bad])
        return merged, full, multiplicity

    def take(self, rows: np.ndarray) -> ChannelModel:
        """The model of the samples ``rows`` (index array), sharing nothing mutable."""
        rows = np.asarray(rows, dtype=int)
        out = object.__new__(ChannelModel)
        out.entries, out.index = self.entries, self.index
        out.n_samples = rows.size
        out.d = self.d[rows]
        out.merge_rtol = self.merge_rtol
        out.blocks = []
        for block in self.blocks:
            inside = np.isin(block.bad, rows)
            keep = np.flatnonzero(inside)
            out.blocks.append(
                _Block(
                    entries=block.entries,
                    poles=block.poles[rows],
                    residues=block.residues[rows],
                    bad=np.searchsorted(rows, block.bad[inside]) if rows.size else block.bad[:0],
                    a=None if block.a is None else block.a[keep],
                    b=None if block.b is None else block.b[keep],
                    c=None if block.c is None else block.c[keep],
                    row_index=block.row_index,
                    col_index=block.col_index,
                )
            )
        out.poles_merged = self.poles_merged[rows]
        out.residues_merged = self.residues_merged[rows]
        out.multiplicity = self.multiplicity[rows]
        out._bad = [block for block in out.blocks if block.bad.size]
        return out

    def poles(self) -> tuple[np.ndarray, np.ndarray]:
        """Poles of every block and whether they come from a well-conditioned modal form.

        Returns
        -------
        poles : numpy.ndarray, shape (n_s, n_poles), complex
        modal : numpy.ndarray, shape (n_s,), bool
            False for samples with an ill-conditioned block (their residues are not available).
        """
        if not self.blocks:
            return np.zeros((self.n_samples, 0), complex), np.ones(self.n_samples, bool)
        modal = np.ones(self.n_samples, dtype=bool)
        for block in self.blocks:
            modal[block.bad] = False
        return np.concatenate([b.poles for b in self.blocks], axis=1), modal


def _reciprocal(x: np.ndarray) -> np.ndarray:
    """``1 / x`` for complex ``x`` as ``conj(x) / |x|²`` (no overflow guard: |x| ≪ 1e150)."""
    out = np.empty(x.shape, dtype=complex)
    norm = x.real * x.real + x.imag * x.imag
    np.divide(x.real, norm, out=out.real)
    np.divide(x.imag, norm, out=out.imag)
    np.negative(out.imag, out=out.imag)
    return out


def _modal_block(A, B, C, states, selected, rows, cols) -> _Block:
    n_s = A.shape[0]
    rows_u, row_index = np.unique(rows, return_inverse=True)
    cols_u, col_index = np.unique(cols, return_inverse=True)
    a = A[:, states][:, :, states]
    b = B[:, states][:, :, cols_u]
    c = C[:, rows_u][:, :, states]
    if states.size == 1:
        poles = a[:, :, 0].astype(complex)
        right = c.astype(complex)
        left = b.astype(complex)
        bad = np.zeros(n_s, dtype=bool)
    else:
        poles, vectors = np.linalg.eig(a)
        poles = poles.astype(complex)
        vectors = vectors.astype(complex)
        inverse, bad = _safe_inverse(vectors)
        right = c @ vectors
        left = inverse @ b
    residues = right[:, row_index, :] * np.swapaxes(left[:, :, col_index], 1, 2)
    bad_index = np.flatnonzero(bad)
    if bad_index.size:
        residues[bad_index] = 0.0
        poles[bad_index] = FAR_POLE
    return _Block(
        entries=selected,
        poles=np.ascontiguousarray(poles),
        residues=np.ascontiguousarray(residues),
        bad=bad_index,
        a=a[bad_index] if bad_index.size else None,
        b=b[bad_index] if bad_index.size else None,
        c=c[bad_index] if bad_index.size else None,
        row_index=row_index,
        col_index=col_index,
    )


def _safe_inverse(vectors: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Inverses of eigenvector matrices and which are too ill-conditioned to use."""
    try:
        inverse = np.linalg.inv(vectors)
    except np.linalg.LinAlgError:
        inverse = np.zeros_like(vectors)
        singular = np.zeros(vectors.shape[0], dtype=bool)
        for chunk in np.array_split(np.arange(vectors.shape[0]), max(1, vectors.shape[0] // 64)):
            try:
                inverse[chunk] = np.linalg.inv(vectors[chunk])
            except np.linalg.LinAlgError:
                condition = np.linalg.cond(vectors[chunk])
                ok = np.isfinite(condition) & (condition < MODAL_CONDITION_LIMIT)
                singular[chunk[~ok]] = True
                if ok.any():
                    inverse[chunk[ok]] = np.linalg.inv(vectors[chunk[ok]])
    else:
        singular = np.zeros(vectors.shape[0], dtype=bool)
    norm = np.abs(vectors).sum(axis=-2).max(axis=-1) * np.abs(inverse).sum(axis=-2).max(axis=-1)
    bad = singular | ~np.isfinite(norm) | (norm >= MODAL_CONDITION_LIMIT)
    return inverse, bad


def _resolvent_entries(block: _Block, s: np.ndarray, derivative: bool, which=None):
    """``C (sI - A)^-1 B`` (and its derivative) for the resolvent samples of a block."""
    which = slice(None) if which is None else which
    a, b, c = block.a[which], block.b[which], block.c[which]
    n_g = a.shape[1]
    shifted = s[:, :, None, None] * np.eye(n_g) - a[:, None]
    rhs = np.broadcast_to(b[:, None], (*s.shape, *b.shape[1:])).astype(complex)
    x = np.linalg.solve(shifted, rhs)
    full = c[:, None] @ x  # (n_bad, q, rows, cols)
    value = np.moveaxis(full[..., block.row_index, block.col_index], 1, 2)
    if not derivative:
        return value, None
    x2 = np.linalg.solve(shifted, x)
    dfull = -(c[:, None] @ x2)
    return value, np.moveaxis(dfull[..., block.row_index, block.col_index], 1, 2)


# ----------------------------------------------------------------------------- delays
def exact_delays(omega_rad_s: np.ndarray, tau_s: np.ndarray) -> list[np.ndarray]:
    """``e^(-j ω τ_k)`` per channel: ``omega`` (n_s, q) or (q,), ``tau`` (n_s, k).

    Returns
    -------
    list of numpy.ndarray
        ``k`` arrays of shape (n_s, q); channels whose delays are equal in every sample (the
        sensors, the computation channels) share one array, computed once.
    """
    omega = np.asarray(omega_rad_s, dtype=float)
    if omega.ndim == 1:
        omega = np.broadcast_to(omega, (tau_s.shape[0], omega.size))
    first, spread = equal_columns(tau_s)
    values = []
    for j in first:
        angle = tau_s[:, j, None] * omega
        value = np.empty(angle.shape, dtype=complex)
        value.real = np.cos(angle)
        value.imag = -np.sin(angle)
        values.append(value)
    return [values[i] for i in spread]


def pade_delays(
    s: np.ndarray,
    tau_s: np.ndarray,
    order: int,
    *,
    derivative: bool = False,
    channels: np.ndarray | None = None,
):
    """Padé approximants ``Δ_k(s) = D(-s τ_k) / D(s τ_k)`` per channel (1 for ``τ_k = 0``).

    Parameters
    ----------
    s : numpy.ndarray, shape (n_s, q), complex
    tau_s : numpy.ndarray, shape (n_s, k)
    order : int
    derivative : bool
        Also return ``dΔ/ds`` and ``Σ_k d/ds log D(s τ_k)`` (over channels with ``τ_k > 0``).
    channels : numpy.ndarray of int, optional
        The channels with ``τ_k > 0`` in every sample (found from ``tau_s`` when omitted).

    Returns
    -------
    delta : numpy.ndarray, shape (k, n_s, q)
    ddelta : numpy.ndarray, shape (k, n_s, q)
    dlog_den : numpy.ndarray, shape (n_s, q)

    Notes
    -----
    The diagonal approximant of ``e^(-p)`` has numerator ``N(p) = D(-p)``; with
    ``D(p) = E(p²) + p O(p²)`` both follow from the even and odd parts.
    """
    even, odd, deven, dodd = _pade_parts(order)
    k = tau_s.shape[1]
    if channels is None:
        positive = tau_s > 0.0
        if not np.all(positive == positive[:1]):
            delta, extra = _pade_delays_masked(s, tau_s, order, derivative)
            return (delta, *extra) if derivative else delta
        channels = np.flatnonzero(positive[0]) if tau_s.shape[0] else np.zeros(0, int)
    shape = (k, *s.shape)
    delta = np.ones(shape, dtype=complex)
    ddelta = np.zeros(shape, dtype=complex) if derivative else None
    dlog_den = np.zeros(s.shape, dtype=complex) if derivative else None
    if channels.size:
        # points on a pole of the approximant (or non-finite points of failed samples) give
        # inf/NaN here, which the callers report as undefined for those samples
        return _pade_positive(
            s, tau_s, channels, derivative, (even, odd, deven, dodd), delta, ddelta, dlog_den
        )
    return (delta, ddelta, dlog_den) if derivative else delta


@np.errstate(divide="ignore", invalid="ignore")
def _pade_positive(s, tau_s, channels, derivative, parts, delta, ddelta, dlog_den):
    """The channels with positive delays of :func:`pade_delays` (filled in place)."""
    even, odd, deven, dodd = parts
    # channels with equal delays in every sample (the sensors, the computation channels) are
    # evaluated once; ``spread`` maps each channel to its evaluated row
    first, spread = equal_columns(tau_s[:, channels])
    tau = tau_s[:, channels[first]].T[:, :, None]
    x = tau * s[None]
    u = x * x
    e_val = np.polyval(even, u) if even.size > 1 else np.full(u.shape, even[0], complex)
    o_val = np.polyval(odd, u) if odd.size > 1 else np.full(u.shape, odd[0], complex)
    xo = x * o_val
    d_plus = e_val + xo
    d_minus = e_val - xo
    value = d_minus / d_plus
    delta[channels] = value[spread]
    if derivative:
        de = np.polyval(deven, u) if deven.size > 1 else deven[0]
        do = np.polyval(dodd, u) if dodd.size > 1 else dodd[0]
        xdo = x * do
        r_plus = (de + xdo) / d_plus
        r_minus = (de - xdo) / d_minus
        ddelta[channels] = (-tau * value * (r_minus + r_plus))[spread]
        dlog_den = (tau * r_plus)[spread].sum(axis=0)
    return (delta, ddelta, dlog_den) if derivative else delta


def equal_columns(tau_s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Columns of ``tau_s`` (n_s, k) equal in every sample: the first of each set and, per
    column, the position of its set in that list (``tau_s[:, first][:, spread] == tau_s``)."""
    first: list[int] = []
    spread = np.empty(tau_s.shape[1], dtype=int)
    for j in range(tau_s.shape[1]):
        same = next(
            (a for a, i in enumerate(first) if np.array_equal(tau_s[:, i], tau_s[:, j])), None
        )
        if same is None:
            same = len(first)
            first.append(j)
        spread[j] = same
    return np.array(first, dtype=int), spread


@functools.lru_cache(maxsize=16)
def _pade_parts(order: int):
    """Even and odd parts of the Padé denominator ``D(p) = E(p²) + p O(p²)`` and of ``D'``.

    ``D'(p) = Ê(p²) + p Ô(p²)`` with ``Ê = O + 2u O'`` and ``Ô = 2 E'`` (``u = p²``).
    Coefficients highest power first.
    """
    _, den = pade_polynomials(order)
    ascending = den[::-1]
    even = ascending[0::2][::-1].copy()
    odd = ascending[1::2][::-1].copy() if order >= 1 else np.zeros(1)
    even_der = np.polyder(even) if even.size > 1 else np.zeros(1)
    odd_der = np.polyder(odd) if odd.size > 1 else np.zeros(1)
    deven = np.polyadd(odd, 2.0 * np.polymul([1.0, 0.0], odd_der))
    dodd = 2.0 * even_der
    return even, odd, np.atleast_1d(deven), np.atleast_1d(dodd)


def _pade_delays_masked(s, tau_s, order, derivative):
    """:func:`pade_delays` when the zero delays differ between samples (slower)."""
    num, den = pade_polynomials(order)
    tau = tau_s.T[:, :, None]
    x = tau * s[None]
    n_val = np.full(x.shape, num[0], dtype=complex)
    d_val = np.ones(x.shape, dtype=complex)
    n_der = np.zeros(x.shape, dtype=complex)
    d_der = np.zeros(x.shape, dtype=complex)
    for cn, cd in zip(num[1:], den[1:], strict=True):
        n_der = n_der * x + n_val
        d_der = d_der * x + d_val
        n_val = n_val * x + cn
        d_val = d_val * x + cd
    active = np.broadcast_to(tau > 0.0, x.shape)
    delta = np.where(active, n_val / d_val, 1.0)
    ddelta = np.where(active, tau * (n_der * d_val - n_val * d_der) / (d_val * d_val), 0.0)
    dlog_den = np.where(active, tau * d_der / d_val, 0.0).sum(axis=0)
    return delta, (ddelta, dlog_den)


# ----------------------------------------------------------------------------- loop algebra
class LoopAlgebra:
    """Closed-loop responses of a channel model and their residues at the roots of ``det M``.

    Parameters
    ----------
    index : dict of (row, col) to int
        Entry indices of a :class:`ChannelModel`.
    structure : Structure
    pairs : sequence of (output row, input column)
        External channels whose closed-loop responses are wanted.
    """

    def __init__(self, index: dict, structure: Structure, pairs):
        p, m, k = structure.p, structure.m, structure.k
        self.k = k
        self.pairs = [tuple(map(int, pair)) for pair in pairs]
        p22 = {
            (i, j): index[(p + i, m + j)]
            for i in range(k)
            for j in range(k)
            if (p + i, m + j) in index
        }
        self.p22 = p22
        self.S, self.C = _partition(k, p22)
        S, C = self.S, self.C
        self.q_terms = [(c, s, p22[(c, s)]) for c in C for s in S if (c, s) in p22]
        self.g_terms = {}
        for c in C:
            for c2 in C:
                direct = p22.get((c, c2))
                via = [
                    (s, p22[(c, s)], p22[(s, c2)]) for s in S if (c, s) in p22 and (s, c2) in p22
                ]
                if direct is not None or via:
                    self.g_terms[(c, c2)] = (direct, via)
        self.pair_terms = []
        for row, col in self.pairs:
            p21 = {i: index[(p + i, col)] for i in range(k) if (p + i, col) in index}
            p12 = {j: index[(row, m + j)] for j in range(k) if (row, m + j) in index}
            rhs = {}
            for c in C:
                via = [(s, p22[(c, s)], p21[s]) for s in S if (c, s) in p22 and s in p21]
                if c in p21 or via:
                    rhs[c] = (p21.get(c), via)
            xs = {}
            for s in S:
                if s in p12:
                    xs[s] = (p21.get(s), [(c, p22[(s, c)]) for c in C if (s, c) in p22])
            self.pair_terms.append(
                {
                    "p11": index.get((row, col)),
                    "rhs": rhs,
                    "xs": xs,
                    "out_s": [(s, p12[s]) for s in S if s in p12],
                    "out_c": [(c, p12[c]) for c in C if c in p12],
                }
            )

    # ------------------------------------------------------------------ pieces
    def _schur(self, P, delta, dP=None, ddelta=None):
        """``Q = P_CS Δ_S``, ``G = P_CC + Q P_SC`` and their derivatives (dicts of arrays)."""
        q, g = {}, {}
        dq, dg = {}, {}
        for c, s, e in self.q_terms:
            q[(c, s)] = P[:, e] * delta[s]
            if dP is not None:
                dq[(c, s)] = dP[:, e] * delta[s] + P[:, e] * ddelta[s]
        for key, (direct, via) in self.g_terms.items():
            value = P[:, direct].copy() if direct is not None else None
            dvalue = dP[:, direct].copy() if (dP is not None and direct is not None) else None
            for s, _, e_sc in via:
                term = q[(key[0], s)] * P[:, e_sc]
                value = term if value is None else value + term
                if dP is not None:
                    dterm = dq[(key[0], s)] * P[:, e_sc] + q[(key[0], s)] * dP[:, e_sc]
                    dvalue = dterm if dvalue is None else dvalue + dterm
            g[key] = value
            if dP is not None:
                dg[key] = dvalue if dvalue is not None else np.zeros_like(value)
        return q, g, dq, dg

    def _loop_matrix(self, g, delta, shape):
        nc = len(self.C)
        loop = np.zeros((nc, nc, *shape), dtype=complex)
        for a in range(nc):
            loop[a, a] = 1.0
        for (c, c2), value in g.items():
            loop[self.C.index(c), self.C.index(c2)] -= value * delta[c2]
        return loop

    def _loop_derivative(self, g, dg, delta, ddelta, shape):
        nc = len(self.C)
        dloop = np.zeros((nc, nc, *shape), dtype=complex)
        for (c, c2), value in g.items():
            dloop[self.C.index(c), self.C.index(c2)] = -(
                dg[(c, c2)] * delta[c2] + value * ddelta[c2]
            )
        return dloop

    def _rhs(self, terms, P, q, shape):
        nc = len(self.C)
        rhs = np.zeros((nc, *shape), dtype=complex)
        for c, (direct, via) in terms["rhs"].items():
            a = self.C.index(c)
            if direct is not None:
                rhs[a] += P[:, direct]
            for s, _, e_s in via:
                rhs[a] += q[(c, s)] * P[:, e_s]
        return rhs

    def _output(self, terms, P, delta, x_c, shape):
        """``P11 + P12_S Δ_S X_S + P12_C Δ_C X_C`` for one pair."""
        out = P[:, terms["p11"]].copy() if terms["p11"] is not None else np.zeros(shape, complex)
        for s, e in terms["out_s"]:
            direct, via = terms["xs"][s]
            x_s = P[:, direct].copy() if direct is not None else np.zeros(shape, complex)
            for c, e_sc in via:
                x_s += P[:, e_sc] * delta[c] * x_c[self.C.index(c)]
            out += P[:, e] * delta[s] * x_s
        for c, e in terms["out_c"]:
            out += P[:, e] * delta[c] * x_c[self.C.index(c)]
        return out

    # ------------------------------------------------------------------ public
    def responses(self, P: np.ndarray, delta: np.ndarray, *, pivot: bool = True) -> np.ndarray:
        """Closed-loop responses of every pair, shape (n_pairs, n_s, q).

        Parameters
        ----------
        P : numpy.ndarray, shape (n_s, n_entries, q)
            Channel-model entries at the points.
        delta : numpy.ndarray, shape (k, n_s, q), or a sequence of k arrays (n_s, q)
            Delay factors at the points.
        pivot : bool
            Always pivot the loop solve; otherwise only where needed
            (:func:`solve_small_checked`, faster on large arrays).
        """
        shape = (P.shape[0], P.shape[2])
        q, g, _, _ = self._schur(P, delta)
        x_c = None
        if self.C:
            rhs = np.stack([self._rhs(t, P, q, shape) for t in self.pair_terms], axis=1)
            solver = solve_small if pivot else solve_small_checked
            x_c = solver(self._loop_matrix(g, delta, shape), rhs)
        out = np.empty((len(self.pairs), *shape), dtype=complex)
        for i, terms in enumerate(self.pair_terms):
            out[i] = self._output(terms, P, delta, None if x_c is None else x_c[:, i], shape)
        return out

    def root_residues(self, P, dP, delta, ddelta, pair: int) -> np.ndarray:
        """Residues of pair ``pair``'s closed-loop response at simple roots of ``det M``.

        The points must be roots (to working precision): ``M u = 0``, ``v^T M = 0`` are found
        by one step of inverse iteration and ``Res M^-1 = u v^T / (v^T M' u)``.
        """
        shape = (P.shape[0], P.shape[2])
        nc = len(self.C)
        if not nc:
            return np.zeros(shape, dtype=complex)
        q, g, _, dg = self._schur(P, delta, dP, ddelta)
        loop = self._loop_matrix(g, delta, shape)
        dloop = self._loop_derivative(g, dg, delta, ddelta, shape)
        ones = np.ones((nc, 1, *shape), dtype=complex)
        u = solve_small(loop, ones)[:, 0]
        v = solve_small(np.swapaxes(loop, 0, 1), ones)[:, 0]
        u = u / np.abs(u).max(axis=0)
        v = v / np.abs(v).max(axis=0)
        denominator = np.einsum("a...,ab...,b...->...", v, dloop, u)
        terms = self.pair_terms[pair]
        rhs = self._rhs(terms, P, q, shape)
        x_c = u * (np.einsum("a...,a...->...", v, rhs) / denominator)
        singular = dict(terms)
        singular["p11"] = None
        singular["xs"] = {s: (None, via) for s, (_, via) in terms["xs"].items()}
        return self._output(singular, P, delta, x_c, shape)


def _partition(k: int, p22: dict) -> tuple[list[int], list[int]]:
    """Channels split into an uncoupled set ``S`` (``P_SS ≡ 0``) and the rest ``C``."""
    neighbours = {i: set() for i in range(k)}
    for i, j in p22:
        neighbours[i].add(j)
        neighbours[j].add(i)
    order = sorted(range(k), key=lambda i: (len(neighbours[i]), i))
    chosen: list[int] = []
    for i in order:
        if (i, i) in p22 or any(j in neighbours[i] for j in chosen):
            continue
        chosen.append(i)
    S = sorted(chosen)
    return S, [i for i in range(k) if i not in S]


def solve_small_checked(matrix: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """Solve many small systems by elimination without pivoting where that is safe.

    Each pivot is compared with the largest entry of its column in the original matrix; the
    points where a pivot falls below ``NO_PIVOT_RATIO`` of it are solved again with partial
    pivoting (:func:`solve_small`). Same shapes as :func:`solve_small`.
    """
    n = matrix.shape[0]
    r = rhs.shape[1]
    batch = matrix.shape[2:]
    flat = matrix.reshape(n, n, -1)
    column_max = np.abs(flat).max(axis=0)  # (n, N)
    aug = np.concatenate([flat, rhs.reshape(n, r, -1)], axis=1)
    weak = np.zeros(aug.shape[2], dtype=bool)
    for j in range(n):
        diagonal = aug[j, j]
        weak |= ~(np.abs(diagonal) >= NO_PIVOT_RATIO * column_max[j])
        safe = np.where(diagonal == 0.0, 1.0, diagonal)
        for i in range(j + 1, n):
            factor = aug[i, j] / safe
            aug[i, j + 1 :] -= factor * aug[j, j + 1 :]
    x = np.empty((n, r, aug.shape[2]), dtype=aug.dtype)
    for j in range(n - 1, -1, -1):
        acc = aug[j, n:].copy()
        for col in range(j + 1, n):
            acc -= aug[j, col] * x[col]
        x[j] = acc / np.where(aug[j, j] == 0.0, 1.0, aug[j, j])
    if weak.any():
        points = np.flatnonzero(weak)
        x[:, :, points] = solve_small(flat[:, :, points], rhs.reshape(n, r, -1)[:, :, points])
    return x.reshape(n, r, *batch)


def solve_small(matrix: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """Solve many small systems by Gaussian elimination with partial pivoting.

    Parameters
    ----------
    matrix : numpy.ndarray, shape (n, n, ...)
    rhs : numpy.ndarray, shape (n, r, ...)

    Returns
    -------
    numpy.ndarray, shape (n, r, ...)
        An exactly zero pivot is replaced by a tiny one, so a singular system returns a very
        large solution along its null direction (what inverse iteration needs) instead of NaN.
    """
    n = matrix.shape[0]
    r = rhs.shape[1]
    batch = matrix.shape[2:]
    aug = np.concatenate([matrix, rhs], axis=1).reshape(n, n + r, -1)
    points = np.arange(aug.shape[2])
    for j in range(n):
        if j < n - 1:
            pivot = j + np.argmax(np.abs(aug[j:, j]), axis=0)
            swap = pivot != j
            if swap.any():
                at, to = points[swap], pivot[swap]
                row = aug[j][:, at].copy()
                aug[j][:, at] = aug[to, :, at].T
                aug[to, :, at] = row.T
        diagonal = aug[j, j]
        diagonal[diagonal == 0.0] = 1e-300
        for i in range(j + 1, n):
            factor = aug[i, j] / diagonal
            aug[i, j + 1 :] -= factor * aug[j, j + 1 :]
    x = np.empty((n, r, aug.shape[2]), dtype=aug.dtype)
    for j in range(n - 1, -1, -1):
        acc = aug[j, n:].copy()
        for col in range(j + 1, n):
            acc -= aug[j, col] * x[col]
        x[j] = acc / aug[j, j]
    return x.reshape(n, r, *batch)


# ----------------------------------------------------------------------------- Padé closure
def close_delays(a, b, c, d, n_out: int, n_in: int, tau_s: np.ndarray, order: int):
    """Close the delay channels of stacked plants with Padé approximants (state space).

    Parameters
    ----------
    a : (n_s, n, n); b : (n_s, n, n_in + k); c : (n_s, n_out + k, n); d : (n_s, n_out + k, n_in + k)
        Plants whose last ``k`` inputs and outputs are the delay channels.
    tau_s : (n_s, k)
        Delays; the channels with a zero delay must be the same in every sample.
    order : int

    Returns
    -------
    a_cl, b_cl, c_cl, d_cl : numpy.ndarray
        The rational closed loop of :func:`hqcert.model.linear._close_delay_channels`; the
        approximant states follow the plant states, channel by channel, in the scaled
        realization of :func:`pade_unit_realization` (its block structure is used instead of
        dense products).
    """
    n_s, n = a.shape[0], a.shape[1]
    k = tau_s.shape[1]
    positive = tau_s[0] > 0.0
    if np.any((tau_s > 0.0) != positive):
        raise ValueError("the zero delays must be the same in every sample")
    ua, ub, uc, ud = pade_unit_realization(order)
    channels = np.flatnonzero(positive)
    n_p = channels.size
    n_pade = order * n_p
    dd = np.ones(k)
    dd[channels] = ud
    inv_tau = 1.0 / tau_s[:, channels] if n_p else np.zeros((n_s, 0))  # (n_s, n_p)
    b1, b2 = b[:, :, :n_in], b[:, :, n_in:]
    c1, c2 = c[:, :n_out], c[:, n_out:]
    d11, d12 = d[:, :n_out, :n_in], d[:, :n_out, n_in:]
    d21, d22 = d[:, n_out:, :n_in], d[:, n_out:, n_in:]
    e = np.linalg.inv(np.eye(k) - dd[None, :, None] * d22)
    edd = e * dd[None, None, :]
    w_x, w_u = edd @ c2, edd @ d21
    # w_xd = e @ Cd: column block of channel j is e[:, :, j] ⊗ uc
    w_xd = (e[:, :, channels, None] * uc[0][None, None, None, :]).reshape(n_s, k, n_pade)
    z_x, z_u = c2 + d22 @ w_x, d21 + d22 @ w_u
    z_xd = d22 @ w_xd
    scale = (inv_tau[:, :, None] * ub[None, None, :, 0]).reshape(n_s, n_pade)  # Bd rows

    def bd_times(m):
        """``Bd @ m``: the rows of channel j's block are ``ub / τ_j`` times row j of ``m``."""
        rows = np.repeat(m[:, channels, :], order, axis=1)
        return scale[:, :, None] * rows

    a_cl = np.empty((n_s, n + n_pade, n + n_pade))
    a_cl[:, :n, :n] = a + b2 @ w_x
    a_cl[:, :n, n:] = b2 @ w_xd
    a_cl[:, n:, :n] = bd_times(z_x)
    a_cl[:, n:, n:] = bd_times(z_xd)
    for i in range(n_p):
        block = slice(n + order * i, n + order * (i + 1))
        a_cl[:, block, block] += ua[None] * inv_tau[:, i, None, None]
    b_cl = np.concatenate([b1 + b2 @ w_u, bd_times(z_u)], axis=1)
    c_cl = np.concatenate([c1 + d12 @ w_x, d12 @ w_xd], axis=2)
    d_cl = d11 + d12 @ w_u
    return a_cl, b_cl, c_cl, d_cl
