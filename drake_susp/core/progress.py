"""A minimal progress reporter on stderr for long runs."""

import sys
import time

__all__ = ["ProgressBar"]


class ProgressBar:
    """Callable ``(done, total)`` that redraws a one-line bar on stderr at
    most every ``interval`` seconds; silent when ``enabled`` is False."""

    #: True while a bar has drawn a line it has not ended yet.
    line_open = False

    def __init__(self, label, enabled=True, interval=0.2, stream=None):
        self.label = label
        self.enabled = enabled
        self.interval = interval
        self.stream = stream or sys.stderr
        self._last = 0.0
        self._start = time.perf_counter()

    def __call__(self, done, total):
        if not self.enabled:
            return
        now = time.perf_counter()
        if done < total and now - self._last < self.interval:
            return
        self._last = now
        frac = done / max(total, 1)
        bar = "#" * int(30 * frac)
        self.stream.write(f"\r{self.label} [{bar:<30}] {done}/{total} "
                          f"{now - self._start:6.2f} s")
        ProgressBar.line_open = done < total
        if done >= total:
            self.stream.write("\n")
        self.stream.flush()
