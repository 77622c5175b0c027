"""A SuspensionModel's loop closures and its assembled design pose.

The model (drake_susp.suspension) holds the plant, the ball constraints and
the named points; the kinematic machinery that closes the loops lives here:
:func:`MakeClosure` (the LoopClosure of a model with given drivers and the
steering lock) and :func:`AssembleModel` (the design pose and its
mobility, checked against the file).
"""

import dataclasses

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


def MakeClosure(model, drivers=()):
    """A LoopClosure on ``model``'s context with ``drivers`` followed by the
    steering lock; a model with quaternion floating bodies (the SDFormat
    route) renormalises them after each Newton step."""
    args = (model.plant, model.context, model.balls, list(drivers) + lock_drivers(model), GROUND)
    slices = getattr(model, "quaternion_slices", ())
    if slices:
        return _QuaternionLoopClosure(*args, quaternions=slices)
    return LoopClosure(*args)


def AssembleModel(model, options=SolveOptions()):
    """Assemble the design pose of ``model`` once (per ``options``); returns
    (q, AssemblyReport).  Raises AssemblyError naming the file if the links
    leave a mobility other than the file declares."""
    key = dataclasses.astuple(options)
    cached = getattr(model, "_assembled", None)
    if cached is None or cached[0] != key:
        q, report = AssembleDesign(MakeClosure(model), model.q_design, model.n_locked, options)
        if report.mobility != model.spec.mobility:
            raise AssemblyError(
                f"{model.spec.source_file}: field 'mobility': the links leave "
                f"{report.mobility} degree(s) of freedom (constraint rank "
                f"{report.constraint_rank} of {model.plant.num_velocities()} velocities, "
                f"{model.n_locked} locked) but the file declares {model.spec.mobility}")
        model._assembled = cached = (key, (q, report))
    q, report = cached[1]
    return q.copy(), report
