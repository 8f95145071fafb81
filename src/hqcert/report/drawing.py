"""Drawing the report's figures on every CPU: figure calls deferred, then drawn in a process pool.

The report builds its figures as deferred calls (:class:`functools.partial` of the figure
functions of :mod:`hqcert.report.figures`, each a pure function of its arguments) inside the
structure the template reads; :func:`draw_all` replaces each call by its SVG text. Drawn in
worker processes or here, a figure is the same text (same code, same rc settings, the SVG ids
come from a fixed hash salt), so the report does not depend on the number of workers.
"""

from __future__ import annotations

import multiprocessing
import os
from concurrent.futures import ProcessPoolExecutor
from functools import partial

#: Fewest figures worth a process pool (starting the workers costs about a figure's time).
MIN_PARALLEL_FIGURES = 8


def _available_cpus() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def figure_workers(n_figures: int, workers: int | None = None) -> int:
    """Worker processes for ``n_figures`` figures: ``workers`` when given, otherwise the CPUs
    this process may use; 1 (draw here) for fewer than :data:`MIN_PARALLEL_FIGURES` figures or
    inside a daemonic process (it may not start workers)."""
    if workers is None:
        workers = _available_cpus() if n_figures >= MIN_PARALLEL_FIGURES else 1
    if multiprocessing.current_process().daemon:
        return 1
    return max(1, min(int(workers), n_figures))


def _collect(tree, calls: list) -> None:
    if isinstance(tree, partial):
        calls.append(tree)
    elif isinstance(tree, dict):
        for value in tree.values():
            _collect(value, calls)
    elif isinstance(tree, list | tuple):
        for value in tree:
            _collect(value, calls)


def _replace(tree, drawn):
    if isinstance(tree, partial):
        return next(drawn)
    if isinstance(tree, dict):
        return {key: _replace(value, drawn) for key, value in tree.items()}
    if isinstance(tree, list | tuple):
        return type(tree)(_replace(value, drawn) for value in tree)
    return tree


def _draw(call: partial) -> str:
    return call()


def draw_all(tree, workers: int | None = None):
    """``tree`` (nested dicts, lists and tuples) with every :class:`functools.partial` in it
    replaced by its value, the figures drawn in :func:`figure_workers` processes.

    Parameters
    ----------
    tree : dict, list, tuple, functools.partial or any other value
        The structure holding the deferred figure calls; other values are kept as they are.
    workers : int, optional
        Worker processes (1: draw here); default the CPUs this process may use.

    Returns
    -------
    The same structure with the drawn figures (SVG text) in place of the calls.
    """
    calls: list[partial] = []
    _collect(tree, calls)
    n_workers = figure_workers(len(calls), workers)
    if n_workers == 1:
        drawn = [call() for call in calls]
    else:
        # the platform's start method, as the Monte Carlo process executor
        with ProcessPoolExecutor(n_workers) as pool:
            drawn = list(pool.map(_draw, calls))
    return _replace(tree, iter(drawn))
