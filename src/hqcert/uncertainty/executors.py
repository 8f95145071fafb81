"""Where batches run: in this process, in local worker processes, or on a Dask cluster.

Every executor calls the same pure function on the same batches, so the results do not depend
on the executor (a test checks serial, process and Dask runs for equality). Batches are taken
from their iterable as they are submitted and at most ``in_flight`` run or wait at a time (a
new one is submitted as one finishes), so neither the batches nor their results pile up.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from itertools import islice

from hqcert.errors import InputError
from hqcert.extras import require

EXECUTORS = ("serial", "process", "dask")

#: Batches submitted per worker ahead of the finished ones.
IN_FLIGHT_PER_WORKER = 2


def run_batches(
    func: Callable,
    shared,
    batches: Iterable[tuple[int, object]],
    *,
    executor: str = "serial",
    scheduler: str | None = None,
    workers: int | None = None,
    in_flight: int | None = None,
) -> Iterator[tuple[int, object]]:
    """Yield ``(key, func(shared, batch))`` for every ``(key, batch)``, in completion order.

    Parameters
    ----------
    func : callable
        A module-level (picklable) function ``func(shared, batch)``.
    shared : object
        Data every batch needs (sent once per worker where the executor allows).
    batches : iterable of (key, batch)
        Consumed lazily, as batches are submitted.
    executor : {"serial", "process", "dask"}
    scheduler : str, optional
        Dask scheduler address (``tcp://host:8786``); a local cluster of ``workers`` processes
        when omitted.
    workers : int, optional
        Number of local worker processes (default: the number of CPUs).
    in_flight : int, optional
        Most batches submitted and not yet yielded (default :data:`IN_FLIGHT_PER_WORKER` per
        worker; for a remote scheduler, per worker it has when the run starts).
    """
    batches = iter(batches)
    if executor == "serial":
        for key, batch in batches:
            yield key, func(shared, batch)
    elif executor == "process":
        n = workers or os.cpu_count() or 1
        limit = in_flight or IN_FLIGHT_PER_WORKER * n
        with ProcessPoolExecutor(max_workers=n) as pool:
            pending = {}

            def submit(count: int) -> None:
                for key, batch in islice(batches, count):
                    pending[pool.submit(func, shared, batch)] = key

            submit(limit)
            while pending:
                done, _ = wait(pending, return_when=FIRST_COMPLETED)
                for future in done:
                    yield pending.pop(future), future.result()
                submit(limit - len(pending))
    elif executor == "dask":
        yield from _dask(func, shared, batches, scheduler, workers, in_flight)
    else:
        raise InputError(f"unknown executor {executor!r}; one of {', '.join(EXECUTORS)}")


def _dask(func, shared, batches, scheduler, workers, in_flight):
    distributed = require("distributed", "the Dask executor")
    dask = require("dask", "the Dask executor")
    Client, LocalCluster = distributed.Client, distributed.LocalCluster

    cluster = None
    if scheduler is None:
        # Dask's nanny starts workers with MALLOC_TRIM_THRESHOLD_=65536, which makes glibc
        # return freed memory at once: the batched metrics' temporaries are then mapped and
        # zeroed again at every allocation (measured 3-4x slower per batch); leave glibc's
        # adaptive default.
        with dask.config.set({"distributed.nanny.pre-spawn-environ.MALLOC_TRIM_THRESHOLD_": None}):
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
        n_workers = max(1, len(client.scheduler_info().get("workers", {})))
        limit = in_flight or IN_FLIGHT_PER_WORKER * n_workers
        keys = {}
        running = distributed.as_completed()

        def submit(count: int) -> None:
            for key, batch in islice(batches, count):
                future = client.submit(func, shared_future, batch, pure=False)
                keys[future] = key
                running.add(future)

        submit(limit)
        for future in running:
            key = keys.pop(future)
            result = future.result()
            future.release()
            yield key, result
            submit(limit - len(keys))
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
