"""Decimation of long curves to what a figure resolves, extremes kept (min/max per pixel column).

A curve of tens of thousands of samples drawn on an axes a few inches wide puts hundreds of
samples in every pixel column; the SVG (and the PDF printed from it) would carry all of them.
:func:`decimate_indices` keeps, in each of ``columns`` equal columns of the x range, the first and
the last sample and those of the smallest and the largest y (the "M4" rule): drawn as a line, the
kept samples cover the same vertical span in every column as the original, and the segments
joining neighbouring columns are the original ones, so no peak a reader could see is lost and
the drawn curve stays within one pixel column of the original.

:data:`COLUMNS_PER_INCH` columns per inch of axes width are kept (finer than a 1280-pixel screen
and close to print resolution); curves with fewer samples than four per column are drawn as
they are.
"""

from __future__ import annotations

import numpy as np

#: Pixel columns per inch of axes width that a decimated curve resolves.
COLUMNS_PER_INCH = 200


def columns_of(ax) -> int:
    """Pixel columns of ``ax`` (a matplotlib Axes) at :data:`COLUMNS_PER_INCH`."""
    width_in = ax.get_position().width * ax.figure.get_figwidth()
    return max(int(np.ceil(width_in * COLUMNS_PER_INCH)), 1)


def _gap_edges(defined: np.ndarray) -> np.ndarray:
    """The defined samples beside an undefined one and the undefined samples beside a defined
    one: a curve stops where it stopped and its gaps stay gaps (inner undefined samples go)."""
    beside_undefined = ~(np.r_[True, defined[:-1]] & np.r_[defined[1:], True])
    beside_defined = np.r_[False, defined[:-1]] | np.r_[defined[1:], False]
    return np.where(defined, beside_undefined, beside_defined)


def decimate_indices(x, ys, columns: int, *, log_x: bool = False) -> np.ndarray:
    """Indices of the samples to draw of curves ``ys`` over ``x``: per column the first, the last,
    and the smallest and largest of each curve; the ends of every gap (non-finite samples) and
    one non-finite sample in it, so gaps stay gaps.

    Parameters
    ----------
    x : array_like, shape (n,)
        Abscissa, non-decreasing (time [s], frequency [rad/s]); otherwise every index is kept.
    ys : array_like, shape (n,) or (k, n)
        One curve, or ``k`` curves sharing ``x`` (e.g. the two edges of a band): the union of
        their extremes is kept, so the curves stay aligned sample for sample.
    columns : int
        Number of equal columns of the x range (the axes width in pixels).
    log_x : bool
        Columns equal in ``log10(x)`` (a logarithmic axis); ``x`` must then be positive.

    Returns
    -------
    numpy.ndarray of int
        Increasing indices into ``x``; all of them when ``n <= 4 * columns``.
    """
    x = np.asarray(x, dtype=float)
    ys = np.atleast_2d(np.asarray(ys, dtype=float))
    n = x.size
    if ys.shape[1] != n:
        raise ValueError(f"curves of {ys.shape[1]} samples over an abscissa of {n}")
    finite_x = np.isfinite(x)
    u = np.log10(np.where(finite_x & (x > 0), x, np.nan)) if log_x else x
    usable = np.isfinite(u)
    if n <= 4 * columns or not np.all(np.diff(u[usable]) >= 0):
        return np.arange(n)
    low, high = u[usable][0], u[usable][-1]
    span = high - low if high > low else 1.0
    column = np.clip(((u - low) / span * columns).astype(np.int64, copy=False), 0, columns - 1)
    keep = _gap_edges(usable)
    rows = np.flatnonzero(usable)
    # samples come in x order, so the columns are contiguous runs of rows
    cols = column[rows]
    starts = np.flatnonzero(np.r_[True, cols[1:] != cols[:-1]])
    ends = np.r_[starts[1:], rows.size] - 1
    keep[rows[starts]] = True
    keep[rows[ends]] = True
    for y in ys:
        defined = np.isfinite(y)
        keep |= _gap_edges(defined)
        good = rows[defined[rows]]
        if good.size == 0:
            continue
        c = column[good]
        order = np.lexsort((y[good], c))  # by column, then by value
        c_sorted = c[order]
        first = np.flatnonzero(np.r_[True, c_sorted[1:] != c_sorted[:-1]])
        last = np.r_[first[1:], good.size] - 1
        keep[good[order[first]]] = True  # smallest of each column
        keep[good[order[last]]] = True  # largest of each column
    return np.flatnonzero(keep)


def decimate(ax, x, *ys, log_x: bool = False) -> tuple[np.ndarray, ...]:
    """``x`` and each curve of ``ys`` at the samples :func:`decimate_indices` keeps for ``ax``.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes the curves are drawn on (its width sets the columns).
    x : array_like, shape (n,)
        Abscissa.
    *ys : array_like, shape (n,)
        Curves over ``x``, decimated together.
    log_x : bool
        The x axis is logarithmic.

    Returns
    -------
    tuple of numpy.ndarray
        ``(x, y1, y2, ...)`` at the kept samples.
    """
    arrays = [np.asarray(a, dtype=float) for a in (x, *ys)]
    kept = decimate_indices(arrays[0], np.stack(arrays[1:]), columns_of(ax), log_x=log_x)
    return tuple(a[kept] for a in arrays)
