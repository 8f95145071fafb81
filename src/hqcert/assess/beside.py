"""Work begun now in a forked process beside this one, and read when it is needed.

An assessment's longest single stage is the batch of a condition's flown manoeuvres; it does
not depend on the failure cases or the Monte Carlo, so on a machine with a CPU to spare it is
flown in a child process while this one goes on. The child is a fork of this process (nothing
is pickled on the way in, only the result on the way back) and runs the same function on the
same inputs, so where it runs does not change a number.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
from collections.abc import Callable

from hqcert.errors import AnalysisError


def can_fork_beside() -> bool:
    """Whether a forked process can run beside this one: two CPUs or more are available to
    this process and the platform forks (Linux; not Windows, and macOS only discourages it)."""
    try:
        cpus = len(os.sched_getaffinity(0))
    except AttributeError:  # no affinity API (macOS, Windows)
        cpus = os.cpu_count() or 1
    return cpus >= 2 and "fork" in multiprocessing.get_all_start_methods()


class Pending:
    """The value of ``func()``, computed in a forked process (``fork=True``) or here, when
    :meth:`result` is first called.

    Parameters
    ----------
    func : callable
        Takes no argument; its value (or the exception it raises) must pickle.
    what : str
        What ``func`` computes, for the error when the child ends without a value.
    fork : bool
        Compute it in a child process started now.
    """

    def __init__(self, func: Callable[[], object], what: str, *, fork: bool):
        self._func = func
        self._what = what
        self._process = None
        if fork:
            context = multiprocessing.get_context("fork")
            self._reader, writer = context.Pipe(duplex=False)
            self._process = context.Process(target=_child, args=(func, writer), daemon=True)
            self._process.start()
            writer.close()

    def result(self):
        """``func()``, or the exception it raised, raised here (call it once)."""
        if self._process is None:
            return self._func()
        try:
            ok, value = self._reader.recv()
        except EOFError:
            self._process.join()
            raise AnalysisError(
                f"the process computing {self._what} ended without a result "
                f"(exit code {self._process.exitcode})"
            ) from None
        finally:
            self._reader.close()
        self._process.join()
        if not ok:
            raise value
        return value

    def cancel(self) -> None:
        """Stop the child process if it still runs (an error or interrupt elsewhere)."""
        if self._process is not None and self._process.is_alive():
            self._process.terminate()
            self._process.join()
            self._reader.close()


def _child(func: Callable[[], object], writer) -> None:
    # the parent answers Ctrl-C and SIGTERM (and stops this process with SIGTERM): no handler
    # inherited from it runs here, nothing is printed
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    try:
        message = (True, func())
    except Exception as exc:  # raised again in the parent by Pending.result
        message = (False, exc)
    try:
        writer.send(message)
    except Exception as exc:  # a value or error that does not pickle
        writer.send((False, AnalysisError(f"cannot return the result to the parent: {exc}")))
    writer.close()
