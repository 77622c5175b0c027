"""Body-level bookkeeping for joint loads: per-sample body kinematics from
the plant, inertial and applied wrenches, and the tip-to-base recursion
that turns them into tree-joint reaction wrenches.

Every wrench here is a pair (F, M_O): force [N] and moment [N*m] about the
world origin O, world (ISO 8855) axes, stacked as arrays (..., 6) =
[F, M_O].  Shifting to a point p: M_p = M_O - p x F.
"""

from dataclasses import dataclass

import numpy as np
from pydrake.multibody.tree import (BodyIndex, ForceElementIndex, JacobianWrtVariable,
                                    JointIndex, LinearBushingRollPitchYaw, LinearSpringDamper)

__all__ = ["BodyTable", "SampleKinematics", "sample_bodies", "inertial_wrenches",
           "point_wrench", "joint_wrenches", "shift_moment", "line_forces",
           "bushing_wrenches"]

_KV = JacobianWrtVariable.kV


@dataclass
class BodyTable:
    """Mass properties and tree of a finalized plant (indices are
    BodyIndex values; body 0 is the world).

    ``mass`` (nb,) [kg]; ``com_B`` (nb, 3) [m, body frame]; ``I_B`` (nb, 3,
    3) [kg*m^2] about the COM in body axes; ``joints`` list of dicts with
    name, kind (Drake type name), parent, child (body indices), v (velocity
    indices), X_CJc (4x4 pose of the joint's child frame in the child
    body); ``order``: joint indices from the tips to the root."""
    names: list
    mass: np.ndarray
    com_B: np.ndarray
    I_B: np.ndarray
    joints: list
    order: list
    gravity: np.ndarray

    @classmethod
    def of(cls, plant):
        nb = plant.num_bodies()
        names, mass = [], np.zeros(nb)
        com, inertia = np.zeros((nb, 3)), np.zeros((nb, 3, 3))
        for i in range(nb):
            b = plant.get_body(BodyIndex(i))
            names.append(b.name())
            if i == 0:
                continue
            M = b.default_spatial_inertia()
            mass[i] = M.get_mass()
            com[i] = M.get_com()
            inertia[i] = M.Shift(com[i]).CalcRotationalInertia().CopyToFullMatrix3()
        joints = []
        for k in range(plant.num_joints()):
            j = plant.get_joint(JointIndex(k))
            joints.append({"name": j.name(), "kind": j.type_name(),
                           "parent": int(j.parent_body().index()),
                           "child": int(j.child_body().index()),
                           "v": list(range(j.velocity_start(),
                                           j.velocity_start() + j.num_velocities())),
                           "X_CJc": j.frame_on_child().GetFixedPoseInBodyFrame().GetAsMatrix4(),
                           "joint": j})
        depth = {0: 0}
        pending = list(range(len(joints)))
        while pending:                       # parents are inboard in our builder
            for k in list(pending):
                if joints[k]["parent"] in depth:
                    depth[joints[k]["child"]] = depth[joints[k]["parent"]] + 1
                    pending.remove(k)
        order = sorted(range(len(joints)), key=lambda k: -depth[joints[k]["child"]])
        g = np.asarray(plant.gravity_field().gravity_vector(), float)
        return cls(names, mass, com, inertia, joints, order, g)

    def index(self, name):
        return self.names.index(name)


@dataclass
class SampleKinematics:
    """Body kinematics at N samples, world frame: ``R`` (N, nb, 3, 3),
    ``p`` (N, nb, 3) body-frame origin [m], ``w``/``v`` angular [rad/s] and
    origin [m/s] velocity, ``alpha``/``a`` angular [rad/s^2] and origin
    [m/s^2] acceleration."""
    R: np.ndarray
    p: np.ndarray
    w: np.ndarray
    v: np.ndarray
    alpha: np.ndarray
    a: np.ndarray

    @classmethod
    def gather(cls, plant, ctx, bodies, qs, vs, vdots, on_sample=None):
        """Body kinematics at the states (qs, vs, vdots) (N rows each) for
        ``bodies`` (all plant bodies, world first).  Also returns the
        spatial Jacobians J (N, nb, 6, nv) [rows: w, v at Bo, world].
        ``on_sample(n)`` is called with each state set (positions and
        velocities) for extra per-sample work."""
        world = plant.world_frame()
        # the world and the welded ground body stand still: skip them
        first = 2 if bodies[1].name() == "ground" else 1
        moving = bodies[first:]
        frames = [b.body_frame() for b in moving]
        X, J, A = [], [], []
        nv = plant.num_velocities()
        zero = np.zeros(3)
        for n in range(len(qs)):
            plant.SetPositions(ctx, qs[n])
            plant.SetVelocities(ctx, vs[n])
            A_list = plant.CalcSpatialAccelerationsFromVdot(ctx, vdots[n])
            for i, (b, f) in enumerate(zip(moving, frames), start=first):
                X.append(plant.EvalBodyPoseInWorld(ctx, b).GetAsMatrix4())
                J.append(plant.CalcJacobianSpatialVelocity(ctx, _KV, f, zero, world, world))
                A.append(A_list[i].get_coeffs())
            if on_sample is not None:
                on_sample(n)
        N, nb = len(qs), len(bodies)
        Xa = np.zeros((N, nb, 4, 4))
        Xa[:, :first] = np.eye(4)
        Xa[:, first:] = np.array(X).reshape(N, nb - first, 4, 4)
        Ja = np.zeros((N, nb, 6, nv))
        Ja[:, first:] = np.array(J).reshape(N, nb - first, 6, nv)
        Aa = np.zeros((N, nb, 6))
        Aa[:, first:] = np.array(A).reshape(N, nb - first, 6)
        V = (Ja @ np.asarray(vs, float)[:, None, :, None])[..., 0]
        kin = cls(Xa[..., :3, :3], Xa[..., :3, 3].copy(), V[..., :3], V[..., 3:],
                  Aa[..., :3], Aa[..., 3:])
        return kin, Ja

    def point_jacobian(self, J, body, p_B):
        """Translational Jacobian (N, 3, nv) of the body-fixed point p_B,
        from the spatial Jacobians J (N, nb, 6, nv)."""
        return self.points_jacobian(J, [body], [p_B])[:, 0]

    def points_jacobian(self, J, bodies, p_Bs):
        """Translational Jacobians (N, K, 3, nv) of K body-fixed points
        (``bodies`` indices, ``p_Bs`` (K, 3) in their body frames)."""
        idx = np.asarray(bodies, int)
        r = self.R[:, idx] @ np.asarray(p_Bs, float)[None, :, :, None]       # (N, K, 3, 1)
        Jk = J[:, idx]
        Jw, out = Jk[:, :, :3], Jk[:, :, 3:].copy()
        # v_P = v_o + w x r = v_o - r x w (components written out: np.cross is slow here)
        out[:, :, 0] -= r[:, :, 1] * Jw[:, :, 2] - r[:, :, 2] * Jw[:, :, 1]
        out[:, :, 1] -= r[:, :, 2] * Jw[:, :, 0] - r[:, :, 0] * Jw[:, :, 2]
        out[:, :, 2] -= r[:, :, 0] * Jw[:, :, 1] - r[:, :, 1] * Jw[:, :, 0]
        return out

    def point(self, body, p_B):
        """World position, velocity (N, 3) of the body-fixed point ``p_B``."""
        r = self.R[:, body] @ np.asarray(p_B, float)
        return self.p[:, body] + r, self.v[:, body] + np.cross(self.w[:, body], r)


def sample_bodies(plant):
    return [plant.get_body(BodyIndex(i)) for i in range(plant.num_bodies())]


def shift_moment(W, p):
    """Moment of the wrench ``W`` (..., 6) about point ``p`` (..., 3)."""
    return W[..., 3:] - np.cross(p, W[..., :3])


def point_wrench(F, p):
    """Wrench (..., 6) about O of the force ``F`` applied at ``p``."""
    return np.concatenate([F, np.cross(p, F)], axis=-1)


def inertial_wrenches(table, kin):
    """Rate of change of each body's momentum, (N, nb, 6) about O:
    [m a_cm, p_cm x m a_cm + I alpha + w x I w].  The world body's is zero."""
    R = kin.R
    c = (R @ table.com_B[None, :, :, None])[..., 0]
    a_cm = kin.a + np.cross(kin.alpha, c) + np.cross(kin.w, np.cross(kin.w, c))
    I_W = R @ table.I_B[None] @ np.swapaxes(R, -1, -2)
    F = table.mass[None, :, None] * a_cm
    Iw = (I_W @ kin.w[..., None])[..., 0]
    H = (I_W @ kin.alpha[..., None])[..., 0] + np.cross(kin.w, Iw)
    out = np.concatenate([F, np.cross(kin.p + c, F) + H], axis=-1)
    out[:, 0] = 0.0
    return out


def gravity_wrenches(table, kin):
    """Weight of each body, (N, nb, 6) about O (the world body's is zero)."""
    c = kin.p + (kin.R @ table.com_B[None, :, :, None])[..., 0]
    F = np.broadcast_to(table.mass[None, :, None] * table.gravity, c.shape)
    out = point_wrench(F, c)
    out[:, 0] = 0.0
    return out


def line_forces(plant):
    """The LinearSpringDamper elements of ``plant``: list of dicts with
    name, bodies A and B (indices), p_AP, p_BQ [m], stiffness [N/m],
    free_length [m], damping [N*s/m]."""
    out = []
    for k in range(plant.num_force_elements()):
        e = plant.get_force_element(ForceElementIndex(k))
        if isinstance(e, LinearSpringDamper):
            out.append({"element": e, "A": int(e.bodyA().index()), "B": int(e.bodyB().index()),
                        "p_AP": np.asarray(e.p_AP(), float),
                        "p_BQ": np.asarray(e.p_BQ(), float), "stiffness": e.stiffness(),
                        "free_length": e.free_length(), "damping": e.damping()})
    return out


def line_tension(kin, line):
    """Length [m], rate [m/s], unit vector P->Q and tension [N] (positive
    pulling the ends together: k (l - l0) + c dl/dt) of a spring-damper."""
    pP, vP = kin.point(line["A"], line["p_AP"])
    pQ, vQ = kin.point(line["B"], line["p_BQ"])
    d = pQ - pP
    length = np.linalg.norm(d, axis=1)
    u = d / length[:, None]
    rate = np.sum(u * (vQ - vP), axis=1)
    tension = line["stiffness"] * (length - line["free_length"]) + line["damping"] * rate
    return length, rate, u, tension, pP, pQ


def bushing_wrenches(plant):
    """The LinearBushingRollPitchYaw elements of ``plant``."""
    return [plant.get_force_element(ForceElementIndex(k))
            for k in range(plant.num_force_elements())
            if isinstance(plant.get_force_element(ForceElementIndex(k)),
                          LinearBushingRollPitchYaw)]


def joint_wrenches(table, net):
    """Reaction wrench of every tree joint on its child body, (N, nj, 6)
    about O, from ``net`` (N, nb, 6) = inertial minus applied wrench of
    each body (applied including the constraint forces): the child's net
    plus everything its outboard joints pass on (tip-to-base)."""
    N = net.shape[0]
    acc = net.copy()
    W = np.zeros((N, len(table.joints), 6))
    for k in table.order:
        j = table.joints[k]
        W[:, k] = acc[:, j["child"]]
        acc[:, j["parent"]] += W[:, k]
    return W
