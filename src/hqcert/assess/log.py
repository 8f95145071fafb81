"""What a run says while it works: one line per stage on stderr with the elapsed time, the check
results as they are decided, and labelled progress bars (on a terminal) for batched studies.
"""

from __future__ import annotations

import sys
import time


class RunLog:
    """Stage lines on stderr, prefixed with the time since the run started; silent when not
    ``enabled`` (``hqcert assess --quiet``, and the Python API by default).

    Parameters
    ----------
    enabled : bool
        Print anything at all.
    """

    def __init__(self, enabled: bool = False):
        self.enabled = enabled
        self._start_s = time.monotonic()

    def stage(self, text: str) -> None:
        """One line: ``[  12.3 s] text``."""
        if self.enabled:
            elapsed_s = time.monotonic() - self._start_s
            print(f"[{elapsed_s:7.1f} s] {text}", file=sys.stderr, flush=True)

    def result(self, item) -> None:
        """A decided check or fidelity card (its ``summary_line()``)."""
        self.stage(item.summary_line())

    def bar(self, total: int, initial: int, label: str):
        """A progress bar of ``total`` batches labelled ``label`` (None when silent or when
        stderr is not a terminal); the caller updates and closes it."""
        if not self.enabled or not sys.stderr.isatty():
            return None
        from tqdm import tqdm

        return tqdm(total=total, initial=initial, unit="batch", desc=label, file=sys.stderr)
