"""Running Drake simulations with progress and a divergence check."""

import numpy as np
from pydrake.systems.framework import EventStatus

from drake_susp.core.errors import SimulationDivergedError, UsageError

__all__ = ["AdvanceWithChecks"]


def AdvanceWithChecks(simulator, t_final, label, chunks=50, state_limit=1e3, progress=None):
    """Advance ``simulator`` to ``t_final`` [s] in ``chunks`` steps.

    A ``Simulator.set_monitor`` monitor checks after every integrator step
    that the continuous state is finite and below ``state_limit`` in
    magnitude (SI: m, rad, m/s, rad/s); otherwise the run stops and
    :class:`SimulationDivergedError` names ``label`` and the time.  A
    monitor already set on ``simulator`` runs first and is restored after.
    ``progress(done, total)`` is called after each of the ``chunks``."""
    if not (np.isfinite(t_final) and t_final > 0):
        raise UsageError(f"{label}: field 'duration': must be a finite number > 0, "
                         f"got {t_final}")
    previous = simulator.get_monitor()
    diverged = []

    def monitor(context):
        if previous is not None:
            status = previous(context)
            if status is not None and status.severity() == EventStatus.Severity.kFailed:
                return status
        x = context.get_continuous_state_vector().CopyToVector()
        if np.all(np.isfinite(x)) and not (x.size and np.max(np.abs(x)) > state_limit):
            return EventStatus.Succeeded()
        diverged.append((context.get_time(), np.max(np.abs(x))))
        return EventStatus.Failed(None, "state diverged")

    simulator.set_monitor(monitor)
    ctx = simulator.get_context()
    t0 = ctx.get_time()
    try:
        for k in range(1, chunks + 1):
            try:
                simulator.AdvanceTo(t0 + (t_final - t0) * k / chunks)
            except RuntimeError:
                if not diverged:
                    raise
                t, peak = diverged[0]
                raise SimulationDivergedError(
                    f"{label}: field 'state': the simulation diverged at t = {t:.3f} s "
                    f"(max |x| = {peak:.3g}, limit {state_limit:g})") from None
            if progress is not None:
                progress(k, chunks)
    finally:
        if previous is None:
            simulator.clear_monitor()
        else:
            simulator.set_monitor(previous)
