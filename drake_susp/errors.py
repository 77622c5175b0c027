"""Exception types of drake-susp.

Every error subclasses a builtin so that callers can catch it generically,
and carries one message naming the file, the field (or link) and the reason.
"""

__all__ = [
    "SuspensionDataError",
    "AssemblyError",
    "SingularConfigurationError",
    "SimulationDivergedError",
]


class SuspensionDataError(ValueError):
    """A data file is malformed: unknown key, missing field, bad unit or value."""

    def __init__(self, source, field, reason):
        self.source = str(source)
        self.field = field
        self.reason = reason
        super().__init__(f"{self.source}: field '{field}': {reason}")


class AssemblyError(RuntimeError):
    """The loop closures cannot be satisfied (geometry cannot assemble or the
    requested travel is beyond the reachable range)."""

    def __init__(self, message, *, link=None, travel=None, residual=None):
        self.link = link
        self.travel = travel
        self.residual = residual
        super().__init__(message)


class SingularConfigurationError(AssemblyError):
    """The constraint Jacobian lost rank (a lock-up or branch point)."""


class SimulationDivergedError(RuntimeError):
    """A time simulation produced non-finite or runaway states."""
