"""SIGINT, SIGTERM and SIGHUP as exceptions, so that staged outputs are
cleaned up and a command line ends with one line and status 128 + signal.

A command line wraps its work in :func:`run_interruptible`; library code
that must not be cut in half by a signal (renaming a group of finished
outputs into place) runs inside :func:`deferred_signals`."""

import contextlib
import signal
import sys
import threading

__all__ = ["Interrupted", "run_interruptible", "deferred_signals", "HANDLED_SIGNALS"]

#: Signals turned into :class:`Interrupted` (SIGHUP does not exist on Windows).
HANDLED_SIGNALS = tuple(getattr(signal, n) for n in ("SIGINT", "SIGTERM", "SIGHUP")
                        if hasattr(signal, n))

_state = threading.local()


class Interrupted(KeyboardInterrupt):
    """The run was stopped by signal ``signum``; ``status`` = 128 + signum
    is the exit status a shell reports for it."""

    def __init__(self, signum):
        self.signum = int(signum)
        self.status = 128 + self.signum
        super().__init__(signal.Signals(self.signum).name)


def _pending():
    if not hasattr(_state, "depth"):
        _state.depth, _state.pending = 0, None
    return _state


def _handler(signum, frame):
    st = _pending()
    if st.depth:                       # inside deferred_signals: raise on its exit
        st.pending = signum
        return
    raise Interrupted(signum)


@contextlib.contextmanager
def deferred_signals():
    """Hold back :class:`Interrupted` until the block ends (no-op unless
    :func:`run_interruptible` installed the handlers)."""
    st = _pending()
    st.depth += 1
    try:
        yield
    finally:
        st.depth -= 1
        if st.depth == 0 and st.pending is not None:
            signum, st.pending = st.pending, None
            raise Interrupted(signum)


def run_interruptible(prog, func, *args):
    """Call ``func(*args)`` with SIGINT/SIGTERM/SIGHUP raising
    :class:`Interrupted`; on a signal print ``prog: interrupted (SIGNAME)``
    on stderr and return 128 + signum (130, 143, 129).  The previous
    handlers are restored afterwards.  Off the main thread signals cannot be
    caught, so ``func`` just runs."""
    if threading.current_thread() is not threading.main_thread():
        return func(*args)
    previous = {s: signal.signal(s, _handler) for s in HANDLED_SIGNALS}
    try:
        return func(*args)
    except KeyboardInterrupt as exc:
        signum = exc.signum if isinstance(exc, Interrupted) else signal.SIGINT
        _close_progress_bars()                   # the message gets its own line
        print(f"{prog}: interrupted ({signal.Signals(signum).name})", file=sys.stderr)
        return 128 + int(signum)
    finally:
        for s, h in previous.items():
            signal.signal(s, h)


def _close_progress_bars():
    from drake_susp.core.progress import ProgressBar
    ProgressBar.close_all()
