"""Where batches run: in this process, in local worker processes, or on a Dask cluster.

Every executor calls the same pure function on the same batches, so the results do not depend
on the executor (a test checks serial, process and Dask runs for equality).
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import ProcessPoolExecutor, as_completed

from hqcert.errors import InputError
from hqcert.extras import require

EXECUTORS = ("serial", "process", "dask")


def run_batches(
    func: Callable,
    shared,
    batches: Iterable[tuple[int, object]],
    *,
    executor: str = "serial",
    scheduler: str | None = None,
    workers: int | None = None,
) -> Iterator[tuple[int, object]]:
    """Yield ``(key, func(shared, batch))`` for every ``(key, batch)``, in completion order.

    Parameters
    ----------
    func : callable
        A module-level (picklable) function ``func(shared, batch)``.
    shared : object
        Data every batch needs (sent once per worker where the executor allows).
    batches : iterable of (key, batch)
    executor : {"serial", "process", "dask"}
    scheduler : str, optional
        Dask scheduler address (``tcp://host:8786``); a local cluster of ``workers`` processes
        when omitted.
    workers : int, optional
        Number of local worker processes (default: the number of CPUs).
    """
    batches = list(batches)
    if executor == "serial":
        for key, batch in batches:
            yield key, func(shared, batch)
    elif executor == "process":
        n = workers or os.cpu_count() or 1
        with ProcessPoolExecutor(max_workers=n) as pool:
            futures = {pool.submit(func, shared, batch): key for key, batch in batches}
            for future in as_completed(futures):
                yield futures[future], future.result()
    elif executor == "dask":
        yield from _dask(func, shared, batches, scheduler, workers)
    else:
        raise InputError(f"unknown executor {executor!r}; one of {', '.join(EXECUTORS)}")


def _dask(func, shared, batches, scheduler, workers):
    distributed = require("distributed", "the Dask executor")
    Client, LocalCluster = distributed.Client, distributed.LocalCluster
    dask_completed = distributed.as_completed

    cluster = None
    if scheduler is None:
        cluster = LocalCluster(
            n_workers=workers or os.cpu_count() or 1,
            threads_per_worker=1,
            processes=True,
            dashboard_address=None,
        )
    try:
        client = Client(cluster if cluster is not None else scheduler, timeout="30s")
    except OSError as exc:
        if cluster is not None:
            cluster.close()
        raise InputError(f"cannot reach the Dask scheduler {scheduler!r}: {exc}") from None
    try:
        shared_future = client.scatter(shared, broadcast=True)
        futures = {
            client.submit(func, shared_future, batch, pure=False): key for key, batch in batches
        }
        for future in dask_completed(futures):
            yield futures[future], future.result()
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
