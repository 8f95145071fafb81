"""Table look-ups of the flight model, built once and evaluated for a whole batch per call.

:class:`Bilinear` interpolates stacked columns on one rectangular grid; :class:`LinearRows`
interpolates several 1-D tables (one per row, each on its own breakpoints) at one query per
row and sample with a single binary search. Both clip queries at the table edges.
"""

from __future__ import annotations

import numpy as np


def _cell(breaks: np.ndarray, query: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Cell index and fraction of ``query`` in increasing ``breaks``, clipped at the ends."""
    query = np.minimum(np.maximum(query, breaks[0]), breaks[-1])
    i = np.minimum(np.maximum(breaks.searchsorted(query) - 1, 0), breaks.size - 2)
    return i, (query - breaks[i]) / (breaks[i + 1] - breaks[i])


class Bilinear:
    """Bilinear interpolation of stacked columns on a rectangular grid, clipped at its edges.

    Parameters
    ----------
    x, y : (nx,), (ny,)
        Strictly increasing breakpoints.
    values : (nx, ny, n_columns)
    """

    def __init__(self, x: np.ndarray, y: np.ndarray, values: np.ndarray):
        self.x, self.y, self.values = x, y, values

    def __call__(self, xq: np.ndarray, yq: np.ndarray) -> np.ndarray:
        """Values at the query points, shape (n, n_columns)."""
        i, tx = _cell(self.x, xq)
        j, ty = _cell(self.y, yq)
        v = self.values
        tx, ty = tx[:, None], ty[:, None]
        return (
            (1 - tx) * (1 - ty) * v[i, j]
            + tx * (1 - ty) * v[i + 1, j]
            + (1 - tx) * ty * v[i, j + 1]
            + tx * ty * v[i + 1, j + 1]
        )


class LinearRows:
    """Piecewise-linear tables, one per row, evaluated together and clipped at their ends.

    Row ``k`` maps its breakpoints ``x[k]`` to ``values[k]`` (n_x_k, n_columns). The rows'
    breakpoints are laid end to end on one increasing axis (each row shifted past the previous
    one), so that one binary search finds the cell of every row; the interpolation weights come
    from the unshifted breakpoints.

    Parameters
    ----------
    x : sequence of (n_x_k,) arrays
        Strictly increasing breakpoints of each row (at least two).
    values : sequence of (n_x_k, n_columns) arrays
    """

    def __init__(self, x, values):
        x = [np.asarray(b, dtype=float) for b in x]
        self.low = np.array([b[0] for b in x])
        self.high = np.array([b[-1] for b in x])
        sizes = np.array([b.size for b in x])
        self.first = np.concatenate([[0], np.cumsum(sizes)[:-1]])  # row k starts here
        self.last_cell = self.first + sizes - 2
        widths = self.high - self.low
        self.offset = np.concatenate([[0.0], np.cumsum(widths + 1.0)[:-1]]) - self.low
        self.x = np.concatenate(x)
        self.shifted = np.concatenate([b + o for b, o in zip(x, self.offset, strict=True)])
        self.values = np.concatenate([np.asarray(v, dtype=float) for v in values])

    def __call__(self, query: np.ndarray) -> np.ndarray:
        """Values at ``query`` (..., n_rows), shape (..., n_rows, n_columns)."""
        query = np.minimum(np.maximum(query, self.low), self.high)
        i = self.shifted.searchsorted(query + self.offset) - 1
        i = np.minimum(np.maximum(i, self.first), self.last_cell)
        x0 = self.x[i]
        t = ((query - x0) / (self.x[i + 1] - x0))[..., None]
        v0 = self.values[i]
        return v0 + t * (self.values[i + 1] - v0)
