"""Exception types of drake-susp.

Every error subclasses a builtin so that callers can catch it generically,
and carries one message naming the file, the field (or link) and the reason.
"""

import sys

__all__ = [
    "run_reporting_errors",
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


#: What a command line turns into "one message, exit status 2" (Drake
#: reports bad models as RuntimeError).
USER_ERRORS = (ValueError, RuntimeError, OSError)


def run_reporting_errors(prog, func, *args):
    """Call ``func(*args)``; on a user-facing error print one line
    ``prog: error: message`` on stderr (no traceback) and return 2."""
    try:
        return func(*args) or 0
    except USER_ERRORS as exc:
        # One line: Drake's own messages can span several.
        print(f"{prog}: error: {' '.join(str(exc).split())}", file=sys.stderr)
        return 2
