"""One BLAS thread for the batched linear metrics.

The batched engine multiplies and factorises many small matrices (one per sample and
frequency). A multi-threaded BLAS splits each of those small products across its threads, and
the synchronisation costs more than the arithmetic: on a busy two-core machine a batch took
ten times longer with the default thread count than with one thread. Parallelism belongs to
the executors (one process per core), so the engine's entry points run with the BLAS limited
to one thread for their duration (``threadpoolctl``); the numbers do not depend on it.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from typing import TypeVar

import numpy as np
import scipy.linalg  # noqa: F401  (loads SciPy's BLAS, so that the controller sees it too)

F = TypeVar("F", bound=Callable)


@functools.cache
def _controller():
    from threadpoolctl import ThreadpoolController

    np.linalg.eigvals(np.eye(2))  # the BLAS libraries are loaded before they are listed
    return ThreadpoolController()


def one_blas_thread(func: F) -> F:
    """Run ``func`` with the BLAS libraries limited to one thread (restored afterwards)."""

    @functools.wraps(func)
    def limited(*args, **kwargs):
        with _controller().limit(limits=1, user_api="blas"):
            return func(*args, **kwargs)

    return limited  # type: ignore[return-value]
