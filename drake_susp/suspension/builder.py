"""Build a Drake MultibodyPlant from a suspension :class:`Topology`."""

import numpy as np
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.plant import DiscreteContactApproximation, MultibodyPlant
from pydrake.multibody.tree import (FixedOffsetFrame, LinearBushingRollPitchYaw,
                                    LinearSpringDamper, PrismaticJoint, RevoluteJoint,
                                    RotationalInertia, RpyFloatingJoint,
                                    SpatialInertia, UniversalJoint, WeldJoint)

from drake_susp.core.errors import drake_model_errors
from drake_susp.suspension.topology import MakeTopology

__all__ = ["AddSuspension", "MakeSuspensionPlant", "to_rigid_transform"]


_EYE4 = np.eye(4)
_EYE4_BYTES = _EYE4.tobytes()
_EYE4_LIST = _EYE4.ravel().tolist()
#: np.allclose(X, I4) tolerances (atol 1e-8, rtol 1e-5) per entry of the identity.
_CLOSE_TO_EYE4 = (1e-8 + 1e-5 * _EYE4).ravel().tolist()


def _is_identity(X):
    """np.allclose(X, I4) for a 4x4 transform (exact identity first, then
    entry by entry with early exit; NaN is not close)."""
    X = np.asarray(X, float)
    if X.tobytes() == _EYE4_BYTES:
        return True
    if X.shape != (4, 4):
        return np.allclose(X, _EYE4)
    return all(abs(x - e) <= t for x, e, t in zip(X.ravel().tolist(), _EYE4_LIST, _CLOSE_TO_EYE4))


def to_rigid_transform(X):
    """4x4 numpy transform -> RigidTransform."""
    return RigidTransform(RotationMatrix(X[:3, :3]), X[:3, 3])


def _spatial_inertia(body):
    (Ixx, Ixy, Ixz), (_, Iyy, Iyz), (_, _, Izz) = np.asarray(body.I_B, float).tolist()
    rot = RotationalInertia(Ixx, Iyy, Izz, Ixy, Ixz, Iyz)
    return SpatialInertia.MakeFromCentralInertia(body.mass, body.com_B, rot)


def AddSuspension(plant, topology, model_instance=None):
    """Add the bodies, joints, ball constraints (discrete plants only) and
    force elements of ``topology`` to ``plant``.  Returns a dict body name
    -> RigidBody.  The plant is not finalized."""
    if model_instance is None:
        model_instance = plant.AddModelInstance(topology.name)
    bodies = {}
    body_frames = {}
    for b in topology.bodies:
        bodies[b.name] = body = plant.AddRigidBody(b.name, model_instance, _spatial_inertia(b))
        body_frames[b.name] = body.body_frame()
    body_frames["world"] = plant.world_frame()

    def frame(body_name, X, name):
        parent = body_frames[body_name]
        if _is_identity(X):
            return parent
        return plant.AddFrame(FixedOffsetFrame(name, parent, to_rigid_transform(X)))

    for j in topology.joints:
        F = frame(j.parent, j.X_PF, f"{j.name}_F")
        M = frame(j.child, j.X_CM, f"{j.name}_M")
        if j.kind == "weld":
            plant.AddJoint(WeldJoint(j.name, F, M, RigidTransform()))
        elif j.kind == "revolute":
            plant.AddJoint(RevoluteJoint(j.name, F, M, j.axis_F))
        elif j.kind == "prismatic":
            plant.AddJoint(PrismaticJoint(j.name, F, M, j.axis_F))
        elif j.kind == "universal":
            plant.AddJoint(UniversalJoint(j.name, F, M))
        elif j.kind == "rpy_floating":
            plant.AddJoint(RpyFloatingJoint(j.name, F, M))
        else:
            raise ValueError(f"unknown joint kind {j.kind}")

    if plant.time_step() > 0:
        for c in topology.balls:
            plant.AddBallConstraint(bodies[c.body_A], c.p_AP, bodies[c.body_B], c.p_BQ)
    for s in topology.springs:
        plant.AddForceElement(LinearSpringDamper(
            bodies[s.body_A], s.p_AP, bodies[s.body_B], s.p_BQ,
            s.free_length_m, s.stiffness_N_per_m, s.damping_N_s_per_m))
    for t in topology.top_mount_springs:
        plant.AddForceElement(LinearBushingRollPitchYaw(
            frame(t.body_A, t.X_AF, f"{t.name}_F"), frame(t.body_B, t.X_BM, f"{t.name}_M"),
            list(t.torque_stiffness_N_m_per_rad), list(t.torque_damping_N_m_s_per_rad),
            list(t.force_stiffness_N_per_m), list(t.force_damping_N_s_per_m)))
    return bodies


def MakeSuspensionPlant(spec, time_step=1e-3, gravity=True):
    """A finalized MultibodyPlant of ``spec``.  ``time_step`` > 0 gives a
    discrete SAP plant with the ball constraints; 0 gives a continuous tree
    plant without them (kinematics only).  Returns (plant, topology)."""
    topology = MakeTopology(spec)
    plant = MultibodyPlant(time_step)
    if time_step > 0:
        plant.set_discrete_contact_approximation(DiscreteContactApproximation.kSap)
    with drake_model_errors(spec.source_file):
        AddSuspension(plant, topology)
        if not gravity:
            plant.mutable_gravity_field().set_gravity_vector([0.0, 0.0, 0.0])
        plant.Finalize()
    return plant, topology
