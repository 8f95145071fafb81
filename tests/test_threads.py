"""The batched engine runs with one BLAS thread and gives the thread count back afterwards."""

import numpy as np
from threadpoolctl import threadpool_info, threadpool_limits

from hqcert.metrics.threads import one_blas_thread


def _blas_threads() -> list[int]:
    return [lib["num_threads"] for lib in threadpool_info() if lib["user_api"] == "blas"]


def test_one_blas_thread_inside_and_restored_after():
    np.linalg.eigvals(np.eye(2))  # BLAS loaded
    seen = []

    @one_blas_thread
    def work(x):
        seen.append(_blas_threads())
        return x + 1

    with threadpool_limits(limits=2, user_api="blas"):
        before = _blas_threads()
        assert work(1) == 2
        after = _blas_threads()
    assert before and set(before) == {2}
    assert seen == [[1] * len(before)]
    assert after == before


def test_one_blas_thread_restores_after_an_error():
    @one_blas_thread
    def fails():
        raise ValueError("bad")

    with threadpool_limits(limits=2, user_api="blas"):
        try:
            fails()
        except ValueError:
            pass
        assert set(_blas_threads()) == {2}
