"""Exception types of drake-susp.

Every error subclasses a builtin so that callers can catch it generically,
and carries one message naming the file, the field (or link) and the reason.
"""

import contextlib
import sys
import traceback

from drake_susp.core.interrupts import Interrupted

__all__ = [
    "run_reporting_errors",
    "drake_model_errors",
    "DrakeSuspError",
    "UsageError",
    "SuspensionDataError",
    "AssemblyError",
    "SingularConfigurationError",
    "SimulationDivergedError",
]


class DrakeSuspError(Exception):
    """Base of every error drake-susp raises on purpose (bad input, geometry
    that cannot assemble, a diverging simulation)."""


class UsageError(DrakeSuspError, ValueError):
    """A command-line option or API argument is out of range or inconsistent."""


class SuspensionDataError(DrakeSuspError, ValueError):
    """A data file is malformed: unknown key, missing field, bad unit or value."""

    def __init__(self, source, field, reason):
        self.source = str(source)
        self.field = field
        self.reason = reason
        super().__init__(f"{self.source}: field '{field}': {reason}")


class AssemblyError(DrakeSuspError, RuntimeError):
    """The loop closures cannot be satisfied (geometry cannot assemble or the
    requested travel is beyond the reachable range)."""

    def __init__(self, message, *, link=None, travel=None, residual=None):
        self.link = link
        self.travel = travel
        self.residual = residual
        super().__init__(message)


class SingularConfigurationError(AssemblyError):
    """The constraint Jacobian lost rank (a lock-up or branch point)."""


class SimulationDivergedError(DrakeSuspError, RuntimeError):
    """A time simulation produced non-finite or runaway states."""


def _one_line(exc):
    return " ".join(str(exc).split())


@contextlib.contextmanager
def drake_model_errors(source, field="model"):
    """Where a model is built: Drake's own ``RuntimeError`` for a model it
    rejects (non-physical inertia, a zero joint axis, an SDFormat error)
    becomes a :class:`SuspensionDataError` naming ``source``; errors of
    drake-susp pass through unchanged."""
    try:
        yield
    except DrakeSuspError:
        raise
    except RuntimeError as exc:
        raise SuspensionDataError(source, field,
                                  f"Drake rejects the model: {_one_line(exc)}") from exc


def run_reporting_errors(prog, func, *args):
    """Call ``func(*args)`` and return its exit status (None counts as 0).

    A :class:`DrakeSuspError` (bad input, geometry that cannot assemble, a
    diverging simulation) or a file-system ``OSError`` prints one line
    ``prog: error: message`` on stderr, no traceback, and returns 2.
    Anything else is a bug in drake-susp: its traceback is printed, then a
    line saying so, and the status is 1.  Ctrl-C returns 130 (128 + SIGINT)."""
    try:
        return func(*args) or 0
    except (DrakeSuspError, OSError) as exc:
        # One line: Drake's own messages can span several.
        print(f"{prog}: error: {_one_line(exc)}", file=sys.stderr)
        return 2
    except KeyboardInterrupt as exc:
        if isinstance(exc, Interrupted):
            raise                     # run_interruptible reports it (128 + signal)
        print(f"{prog}: interrupted", file=sys.stderr)
        return 130
    except Exception:
        traceback.print_exc()
        print(f"{prog}: internal error: this is a bug in drake-susp, please report it "
              "with the traceback above", file=sys.stderr)
        return 1
