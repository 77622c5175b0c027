"""Bushing forces of a rigid-joint load case: the reaction of each bushed
joint shared among its bushings, in the rigid-bushing limit.

A link end with bushings (``bushings:`` in the data file) is a rigid joint
in the kinematic model: an RS arm's revolute (two bushings), an SS rod's
chassis universal (one bushing) or a guided-end ball.  With the bushings
stiff in every direction the joint holds, and carrying nothing in the
directions it leaves free (the hinge spin), the link moves relative to
the other body by a small twist delta (rotation, translation at the joint
point O) with

    sum_i A_i^T K_i A_i delta = -W,    G^T delta = 0

K_i = diag(k_rotational, k_translational) of bushing i in its frame
with the joint's free motion at the bushing projected out (for the
shipped frames: an RS arm's hinge torsion, an SS rod's two bending
rotations),
A_i the map from delta to its deflection (rotation R_i^T theta,
translation R_i^T (d + theta x (p_i - O))), W the joint's reaction wrench
on the link about O, G the joint's free twists (its Jacobian columns).
Each bushing's wrench on the link is -K_i A_i delta.  The split depends only
on the stiffness ratios, so it is the limit of the compliance analysis
(``kinematics.compliance``) as the bushings stiffen; a single bushing
carries its joint's reaction.
"""

import numpy as np
from pydrake.multibody.tree import JacobianWrtVariable

from drake_susp.core.errors import SuspensionDataError

__all__ = ["bushing_loads"]


def _skew(r):
    return np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])


def _joint_of(model, bushing, loads):
    """(reaction name, +1 if the link is the reaction's outboard body else
    -1) of the rigid joint the bushing stands for."""
    link = next(l for l in model.spec.links if l.name == bushing.link)
    if bushing.point in link.guided:
        return f"{link.name}_ball", -1.0          # a ball's outboard body is the carrier
    child = loads.table.index(link.name)          # the tree joint holding the link
    joint = next(j["name"] for j in loads.table.joints
                 if j["child"] == child and j["name"] in loads.reactions)
    return joint, 1.0


def _free_twists(model, q, reaction, joint_name):
    """World twists (6, f) [w; v at the reaction point] the joint allows."""
    plant, ctx = model.plant, model.CreateContext()
    if reaction.kind == "ball":
        return np.vstack([np.eye(3), np.zeros((3, 3))])
    plant.SetPositions(ctx, q)
    j = plant.GetJointByName(joint_name)
    W = plant.world_frame()
    kv = JacobianWrtVariable.kV
    H = (plant.CalcJacobianSpatialVelocity(ctx, kv, j.frame_on_child(), np.zeros(3), W, W)
         - plant.CalcJacobianSpatialVelocity(ctx, kv, j.frame_on_parent(), np.zeros(3), W, W))
    return H[:, j.velocity_start():j.velocity_start() + j.num_velocities()]


def bushing_loads(model, loads, q):
    """Bushing wrenches of the static ``loads`` (a JointLoadsResult at the
    design pose ``q``, as from ComputeLoadCases).  Returns name -> dict:
    ``joint`` (the reaction shared), ``link``, ``point_m`` (3,) [world],
    ``R_WB`` (3, 3) bushing frame (columns: its axes in world),
    ``F_B_N``, ``M_B_Nm`` (N, 3): force and moment (about the bushing point)
    on the link from the other body, in the bushing frame; ``F_W_N``,
    ``M_W_Nm`` the same in world axes.  Empty without bushings."""
    spec = model.spec
    bushings = spec.extra.get("bushings") or ()
    groups = {}
    for b in bushings:
        groups.setdefault(_joint_of(model, b, loads), []).append(b)
    out = {}
    for (name, sign), members in groups.items():
        r = loads.reactions[name]
        O = r.p_W[0]
        G = _free_twists(model, q, r, name)
        A, K = [], []
        for b in members:
            Ri = b.R_WF
            Ai = np.zeros((6, 6))
            Ai[:3, :3] = Ri.T
            Ai[3:, :3] = -Ri.T @ _skew(b.position - O)
            Ai[3:, 3:] = Ri.T
            A.append(Ai)
            # the joint's free motion, seen at this bushing, carries nothing
            g = Ai @ G
            P = np.eye(6) - g @ np.linalg.pinv(g)
            K.append(P @ np.diag(np.concatenate([b.k_rotational, b.k_translational])) @ P)
        Ktot = sum(Ai.T @ Ki @ Ai for Ai, Ki in zip(A, K))
        f = G.shape[1]
        scale = np.abs(Ktot).max()
        kkt = np.block([[Ktot / scale, G], [G.T, np.zeros((f, f))]])
        W = sign * np.concatenate([r.M_W, r.F_W], axis=1)            # on the link, about O
        rhs = np.concatenate([-W, np.zeros((len(W), f))], axis=1)
        try:
            if np.linalg.cond(kkt) > 1e12:
                raise np.linalg.LinAlgError
            delta = np.linalg.solve(kkt, rhs.T).T[:, :6] / scale
        except np.linalg.LinAlgError:
            raise SuspensionDataError(
                spec.source_file, "bushings",
                f"{', '.join(b.name for b in members)} on {name}: their stiffness cannot "
                "carry the joint's reaction (a direction the joint holds has no stiffness)"
            ) from None
        for b, Ai, Ki in zip(members, A, K):
            w = -(delta @ Ai.T) @ Ki.T                    # (N, 6) [M; F] in the bushing frame
            out[b.name] = {"joint": name, "link": b.link, "point_m": b.position,
                           "R_WB": b.R_WF, "M_B_Nm": w[:, :3], "F_B_N": w[:, 3:],
                           "M_W_Nm": w[:, :3] @ b.R_WF.T, "F_W_N": w[:, 3:] @ b.R_WF.T}
    return out
