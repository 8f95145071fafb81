"""Products over a batch whose rounding does not depend on the batch.

A BLAS kernel's rounding depends on how many rows it is given (``gemv`` for one row, blocked
``gemm`` kernels for many), so a sample's numbers would change with the batch it is computed in.
The batched flight model multiplies its rows by small matrices with :func:`rows_times` instead:
the same summation order for every row, whatever the batch.
"""

from __future__ import annotations

import numpy as np


def rows_times(rows: np.ndarray, matrix: np.ndarray) -> np.ndarray:
    """``rows @ matrix.T`` row by row: (..., n) times (m, n) gives (..., m)."""
    return np.einsum("...j,ij->...i", rows, matrix)
