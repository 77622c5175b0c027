"""Time-step check for discrete (fixed-step) simulations.

An element of stiffness k [N/m] acting on a mass m [kg] has omega = sqrt(k/m);
an explicitly integrated force element (a tyre or a stop from a LeafSystem
in a discrete plant) is stable only for omega·dt < 2, i.e. k/m < (2/dt)^2.
Check before running and name the offending element.
"""

import math

from drake_susp.core.errors import UsageError

__all__ = ["max_stable_time_step", "check_time_step"]


def max_stable_time_step(stiffness_N_per_m, mass_kg):
    """dt_max = 2/sqrt(k/m) [s] (inf for k = 0)."""
    if stiffness_N_per_m <= 0:
        return math.inf
    return 2.0 / math.sqrt(stiffness_N_per_m / mass_kg)


def check_time_step(dt_s, elements, margin=1.0):
    """Raise UsageError if ``dt_s`` >= margin·dt_max of any element.

    ``elements``: iterable of (name, stiffness [N/m], mass [kg]) -- the
    mass the element moves (e.g. the unsprung mass for a tyre). Returns the
    smallest dt_max [s]."""
    if not (math.isfinite(dt_s) and dt_s > 0):
        raise UsageError(f"dt: must be a finite number > 0 s, got {dt_s}")
    limits = []
    for name, k, m in elements:
        if not m > 0:
            raise UsageError(f"time step check: element {name}: mass must be > 0, got {m}")
        limits.append((max_stable_time_step(k, m), name, k / m))
    if not limits:
        return math.inf
    dt_max, name, w2 = min(limits, key=lambda x: x[0])
    if dt_s >= margin * dt_max:
        raise UsageError(
            f"dt = {dt_s:g} s is too large for {name}: k/m = {w2:.4g} 1/s^2 >= "
            f"(2/dt)^2 = {(2 / dt_s) ** 2:.4g} 1/s^2 (dt must be < {margin * dt_max:.3g} s)")
    return dt_max
