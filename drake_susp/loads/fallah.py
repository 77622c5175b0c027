"""Fallah's names for the MacPherson joint loads (Fallah, Mahzoon and
Eghtesad 2008, section 5): revolute A0 (three forces, two moments normal
to the hinge), spherical A, B0, B, C0, cylindrical C and J (two transverse
forces each), plus the spring and damper forces, the resisting torque R_C0
and the road force F_R.

Any model made of one RS arm, one SS rod and one SC strut is a MacPherson
for this purpose.  Forces are on the outboard body (the arm at A0, the
upright at A, B and C/J, the tie rod at B0, the strut at C0), world ISO
axes, [N]; A0's moments [N*m] are about A0 (the lower ball joint projected
on the hinge line, as Fallah does) in the arm's frame: y along the hinge
(front to back bushing), z from the hinge towards the ball joint, x = y
cross z.
"""

import numpy as np

__all__ = ["is_macpherson", "fallah_columns", "fallah_aliases", "FALLAH_JOINTS"]

#: Fallah's joint names, in his order.
FALLAH_JOINTS = ("A0", "A", "B0", "B", "C0", "C", "J")


def _links(spec):
    by_type = {}
    for link in spec.links:
        by_type.setdefault(link.type, []).append(link)
    return by_type


def is_macpherson(spec):
    """One RS arm, one SS rod and one SC strut."""
    t = _links(spec)
    return all(len(t.get(k, [])) == 1 for k in ("RS", "SS", "SC")) and len(spec.links) == 3


def fallah_aliases(spec):
    """Fallah's joint name -> the reaction that carries it (C and J both
    come from the strut's sliding joint); empty if not a MacPherson."""
    if not is_macpherson(spec):
        return {}
    t = _links(spec)
    rs, ss, sc = t["RS"][0].name, t["SS"][0].name, t["SC"][0].name
    return {"A0": f"{rs}_revolute", "A": f"{rs}_ball", "B0": f"{ss}_universal",
            "B": f"{ss}_ball", "C0": f"{sc}_universal", "C": f"{sc}_prismatic",
            "J": f"{sc}_prismatic"}


def fallah_columns(result, spec):
    """Fallah-named time histories of a MacPherson
    :class:`~drake_susp.loads.inverse_dynamics.JointLoadsResult`: dict
    name -> (N,) array, names carrying axis and unit (``A0_Fx_N``,
    ``A0_Mx_Nm``, ``C_Fy_N``, ``spring_force_N``, ``R_C0_Nm``, ``F_R_N``).
    Empty if the model is not a MacPherson."""
    if not is_macpherson(spec):
        return {}
    t = _links(spec)
    rs, ss, sc = t["RS"][0], t["SS"][0], t["SC"][0]
    R = result.reactions
    cols = {}

    def forces(name, F):
        for i, ax in enumerate("xyz"):
            cols[f"{name}_F{ax}_N"] = F[:, i]

    hinge = R[f"{rs.name}_revolute"]
    ball_A = R[f"{rs.name}_ball"]
    y = hinge.R_WJ[:, :, 0]                       # hinge axis (joint x)
    z = hinge.R_WJ[:, :, 2]
    x = np.cross(y, z)
    d = ball_A.p_W - hinge.p_W
    A0 = hinge.p_W + y * np.sum(d * y, axis=1)[:, None]
    M_A0 = hinge.M_W - np.cross(A0 - hinge.p_W, hinge.F_W)
    forces("A0", hinge.F_W)
    cols["A0_Mx_Nm"] = np.sum(M_A0 * x, axis=1)
    cols["A0_Mz_Nm"] = np.sum(M_A0 * z, axis=1)
    forces("A", ball_A.F_W)
    forces("B0", R[f"{ss.name}_universal"].F_W)
    forces("B", R[f"{ss.name}_ball"].F_W)
    forces("C0", R[f"{sc.name}_universal"].F_W)
    F_C, F_J = cylinder_forces(R[f"{sc.name}_prismatic"], result, spec, sc)
    forces("C", F_C)
    forces("J", F_J)
    el = result.elements
    for f in spec.force_elements:
        if f.type == "spring":
            cols["spring_force_N"] = el[f.name]["tension_N"]
        elif f.type == "damper":
            cols["damper_force_N"] = el[f.name]["tension_N"]
        elif f.type == "torsional_spring":
            torque = el[f.name]["torque_Nm"]
            cols["R_C0_Nm"] = np.linalg.norm(torque, axis=1)
            for i, ax in enumerate("xyz"):
                cols[f"R_C0_M{ax}_Nm"] = torque[:, i]
    cols["F_R_N"] = result.drive_force_N[:, 0]
    return cols


def cylinder_forces(prismatic, result, spec, sc):
    """Split the cylindrical joint's transverse wrench on the upright into
    two forces normal to the strut axis at C (``sc.guided[0]``) and J
    (``sc.guided[1]``): F_J = (M_C x d)/|d|^2, F_C = F - F_J, d = J - C,
    M_C the moment about C.  Returns (F_C, F_J), (N, 3) each, world."""
    kin, table = result.kinematics, result.table
    ig = table.index(spec.guided.name)
    o = spec.guided.origin
    C = kin.p[:, ig] + np.einsum("nij,j->ni", kin.R[:, ig], spec.point(sc.guided[0]) - o)
    J = kin.p[:, ig] + np.einsum("nij,j->ni", kin.R[:, ig], spec.point(sc.guided[1]) - o)
    d = J - C
    e = d / np.linalg.norm(d, axis=1)[:, None]
    F = prismatic.F_W - e * np.sum(prismatic.F_W * e, axis=1)[:, None]
    M_C = prismatic.M_W - np.cross(C - prismatic.p_W, prismatic.F_W)
    M_C = M_C - e * np.sum(M_C * e, axis=1)[:, None]
    F_J = np.cross(M_C, d) / np.sum(d * d, axis=1)[:, None]
    return F - F_J, F_J
