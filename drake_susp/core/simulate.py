"""Running Drake simulations with progress and a divergence check."""

import numpy as np

from drake_susp.core.errors import SimulationDivergedError, UsageError

__all__ = ["AdvanceWithChecks"]


def AdvanceWithChecks(simulator, t_final, label, chunks=50, state_limit=1e3, progress=None):
    """Advance ``simulator`` to ``t_final`` [s] in ``chunks`` steps.

    After each step the continuous state must be finite and below
    ``state_limit`` in magnitude (SI: m, rad, m/s, rad/s), otherwise
    :class:`SimulationDivergedError` names ``label`` and the time.
    ``progress(done, total)`` is called after each step."""
    if not (np.isfinite(t_final) and t_final > 0):
        raise UsageError(f"{label}: field 'duration': must be a finite number > 0, "
                         f"got {t_final}")
    ctx = simulator.get_context()
    t0 = ctx.get_time()
    for k in range(1, chunks + 1):
        simulator.AdvanceTo(t0 + (t_final - t0) * k / chunks)
        x = ctx.get_continuous_state_vector().CopyToVector()
        if not np.all(np.isfinite(x)) or (x.size and np.max(np.abs(x)) > state_limit):
            raise SimulationDivergedError(
                f"{label}: field 'state': the simulation diverged at t = {ctx.get_time():.3f} s "
                f"(max |x| = {np.max(np.abs(x)):.3g}, limit {state_limit:g})")
        if progress is not None:
            progress(k, chunks)
