"""Progress of long runs on stderr, drawn by ``tqdm``."""

import weakref

__all__ = ["ProgressBar"]


class ProgressBar:
    """Callable ``progress(done, total)`` for the analyses' ``progress=``
    argument, drawn as a ``tqdm`` bar on ``stream`` (default stderr) redrawn
    at most every ``interval`` seconds.  Silent, and ``tqdm`` not even
    imported (35 ms), when ``enabled`` is False (``--quiet``).  The bar
    closes when ``done`` reaches ``total``, or on :meth:`close`."""

    #: Bars drawn and not closed yet (see :meth:`close_all`).
    _open = weakref.WeakSet()

    def __init__(self, label, enabled=True, interval=0.2, stream=None):
        self.label = label
        self.enabled = enabled
        self.interval = interval
        self.stream = stream
        self._bar = None

    def __call__(self, done, total):
        if not self.enabled:
            return
        if self._bar is None:
            from tqdm import tqdm
            self._bar = tqdm(total=total, desc=self.label, file=self.stream,
                             mininterval=self.interval, leave=True, dynamic_ncols=True)
            ProgressBar._open.add(self)
        if self._bar.total != total:
            self._bar.total = total
        self._bar.update(done - self._bar.n)
        if done >= total:
            self.close()

    def close(self):
        """Finish the bar (idempotent); the next call starts a new one."""
        if self._bar is not None:
            self._bar.close()
            self._bar = None
        ProgressBar._open.discard(self)

    @classmethod
    def close_all(cls):
        """Finish every open bar, so that a message can follow on its own line."""
        for bar in list(cls._open):
            bar.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False
