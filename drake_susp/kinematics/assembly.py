"""A SuspensionModel's loop closures and its assembled design pose.

The model (drake_susp.suspension) holds the plant, the ball constraints and
the named points; the kinematic machinery that closes the loops lives here:
:func:`MakeClosure` (the LoopClosure of a model with given drivers and the
steering lock) and :func:`AssembleModel` (the design pose and its
mobility, checked against the file).
"""


import numpy as np

from drake_susp.core.errors import AssemblyError
from drake_susp.kinematics.closure import Driver, LoopClosure
from drake_susp.kinematics.position import AssembleDesign, SolveOptions
from drake_susp.suspension.topology import GROUND

__all__ = ["MakeClosure", "AssembleModel", "lock_drivers"]


class _QuaternionLoopClosure(LoopClosure):
    """LoopClosure whose step renormalises the quaternions of free bodies
    (``quaternions``: list of position slices)."""

    def __init__(self, *args, quaternions=(), **kwargs):
        super().__init__(*args, **kwargs)
        self.quaternions = list(quaternions)

    def step(self, q, dv):
        q = super().step(q, dv)
        for s in self.quaternions:
            q[s] /= np.linalg.norm(q[s])
        return q


def lock_drivers(model):
    """Drivers that hold the steering rack of ``model`` (none if it has no rack)."""
    if model.rack_index is None:
        return []
    return [Driver("steering_rack", "joint", index=model.rack_index,
                   q_index=model.rack_q_index)]


def MakeClosure(model, drivers=(), context=None):
    """A LoopClosure of ``model`` with ``drivers`` followed by the steering
    lock, on ``context`` (default: a new Context of its own, so analyses on
    one model never share one); a model with quaternion floating bodies (the
    SDFormat route) renormalises them after each Newton step."""
    if context is None:
        context = model.CreateContext()
    args = (model.plant, context, model.balls, list(drivers) + lock_drivers(model), GROUND)
    slices = getattr(model, "quaternion_slices", ())
    if slices:
        return _QuaternionLoopClosure(*args, quaternions=slices)
    return LoopClosure(*args)


def AssembleModel(model, options=SolveOptions()):
    """Assemble the design pose of ``model``; returns (q, AssemblyReport).
    Solved once per distinct ``options`` (compared by value, under the
    model's lock) and remembered in the model's memo.  Raises AssemblyError
    naming the file if the links leave a mobility other than the file
    declares."""
    key = options                        # frozen dataclass: hashed and compared by value
    with model._assembly_lock:
        if key not in model._assemblies:
            q, report = AssembleDesign(MakeClosure(model), model.q_design, model.n_locked,
                                       options)
            if report.mobility != model.spec.mobility:
                raise AssemblyError(
                    f"{model.spec.source_file}: field 'mobility': the links leave "
                    f"{report.mobility} degree(s) of freedom (constraint rank "
                    f"{report.constraint_rank} of {model.plant.num_velocities()} velocities, "
                    f"{model.n_locked} locked) but the file declares {model.spec.mobility}")
            q = np.array(q, float)
            q.flags.writeable = False
            model._assemblies[key] = (q, report)
        q, report = model._assemblies[key]
    return q.copy(), report
