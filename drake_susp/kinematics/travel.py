"""The prescribed-travel problem shared by sweeps and motion analysis: which
drivers a mode prescribes, their targets as a function of the sweep
parameter, and the loop closure that solves it."""

from dataclasses import dataclass

import numpy as np

from drake_susp.kinematics.assembly import AssembleModel, MakeClosure
from drake_susp.kinematics.closure import Driver
from drake_susp.core.errors import UsageError

__all__ = ["TRAVEL_MODES", "TravelProblem", "MakeTravelProblem", "check_mode"]

#: parallel: every wheel +s; opposite: left +s, right -s; single: left +s,
#: right held; roll: axle roll phi_X = s at constant axle-centre height;
#: heave: axle-centre height +s at zero roll; steer: steering-rack travel +s
#: with the wheel centre held at its design height.
TRAVEL_MODES = ("parallel", "opposite", "single", "roll", "heave", "steer")
_GAINS = {"parallel": [1.0, 1.0], "opposite": [1.0, -1.0], "single": [1.0, 0.0]}
_DEG = 180.0 / np.pi


@dataclass
class TravelProblem:
    """A loop closure with its drivers and targets.

    ``targets_of(p)`` gives the targets of the driver and lock rows for
    parameter p (m of travel or rack travel, or rad of roll); ``dtargets``
    is the derivative of the full right-hand side [0; gains; lock_gains]
    with respect to p; ``q0`` and ``report`` are the assembled design
    pose."""
    model: object
    mode: str
    closure: object
    drivers: list
    gains: np.ndarray
    dtargets: np.ndarray
    q0: np.ndarray
    report: object
    base: np.ndarray
    locks: np.ndarray
    lock_gains: np.ndarray = None

    def targets_of(self, p):
        return np.concatenate([self.base + self.gains * p, self.locks + self.lock_gains * p])

    def describe(self, p):
        """'travel +12.000 mm' / 'roll +1.000 deg' for messages."""
        if self.mode == "roll":
            return f"roll {p * _DEG:+.3f} deg"
        if self.mode == "steer":
            return f"rack travel {p * 1e3:+.3f} mm"
        if self.mode == "heave":
            return f"heave {p * 1e3:+.3f} mm"
        return f"travel {p * 1e3:+.3f} mm"


def _drivers(model, mode):
    if mode not in TRAVEL_MODES:
        raise UsageError(f"mode '{mode}' is not one of {TRAVEL_MODES}")
    g = model.guided
    wheels = model.spec.guided.wheels
    cp = model.carrier_points
    if mode in ("roll", "heave"):
        if len(wheels) < 2:
            raise UsageError(f"mode '{mode}' applies to a rigid axle; '{model.spec.name}' is "
                             "an independent corner")
        return [Driver("heave", "point_z", g, "_origin"), Driver("roll", "roll", g)], \
            np.array([0.0, 1.0] if mode == "roll" else [1.0, 0.0])
    if mode == "steer":
        if len(wheels) != 1 or model.rack_index is None:
            raise UsageError(f"mode 'steer' needs a steerable independent corner (a tie rod "
                             f"with steer: true); '{model.spec.name}' has none")
        w = wheels[0]
        return [Driver("travel", "point_z", g, w.center_point, p_B=tuple(cp[w.center_point]))], \
            np.array([0.0])
    if len(wheels) == 1:
        if mode == "opposite":
            raise UsageError(f"mode 'opposite' needs two wheels on one guided body; "
                             f"'{model.spec.name}' is an independent corner (use parallel)")
        w = wheels[0]
        return [Driver("travel", "point_z", g, w.center_point, p_B=tuple(cp[w.center_point]))], \
            np.array([1.0])
    by_side = sorted(wheels, key=lambda w: -w.sigma)       # left first
    return [Driver(f"travel_{w.side}", "point_z", g, w.center_point,
                   p_B=tuple(cp[w.center_point])) for w in by_side], np.array(_GAINS[mode])


def check_mode(model, mode):
    """Raise ValueError if ``mode`` does not apply to ``model``."""
    _drivers(model, mode)


def MakeTravelProblem(model, mode, options, q_start=None):
    """Assemble ``model`` and set up the travel problem of ``mode``.  The
    parameter is 0 at the assembled design pose, or at ``q_start`` (a
    consistent pose, e.g. an axle already heaved) if given."""
    drivers, gains = _drivers(model, mode)
    q0, report = AssembleModel(model, options)
    if q_start is not None:
        q0 = np.asarray(q_start, float)
    closure = MakeClosure(model, drivers)
    closure.set_positions(q0)
    r0, _ = closure.evaluate()
    nc, nd = closure.n_constraints, len(drivers)
    lock_gains = np.full(model.n_locked, 1.0 if mode == "steer" else 0.0)
    dtargets = np.concatenate([np.zeros(nc), gains, lock_gains])
    return TravelProblem(model, mode, closure, drivers, gains, dtargets, q0, report,
                         r0[nc:nc + nd].copy(), r0[nc + nd:].copy(), lock_gains)
