"""Static load cases at the design pose: a force at each contact patch,
the weight of every body, the supports (springs, preloaded so that the
design pose is the loaded ride height) carrying the mobility, ideal joints
and loop constraints carrying the rest.

At rest the inverse dynamics is -tau_g - J_C^T F; the unknowns are the
support tensions s (one per mobility) and the constraint multipliers:

    [-grad(l)^T, J_c^T] [s; lambda] = CalcInverseDynamics(q0, 0, 0; tau_g + J_C^T F)

Standard cases (``STANDARD_CASES``), in multiples of the corner weight
m_c g at each wheel (m_c from the data file's ``load_cases.corner_mass``),
ISO axes: vertical 1 g up; cornering 1 g up plus ``lateral_g`` towards the
centre of the turn, which lies away from the first (left-most) wheel (that
wheel is the outer one; for a right corner, to its left); braking 1 g up
plus ``longitudinal_g`` rearward.
"""

from dataclasses import dataclass, field

import numpy as np
from pydrake.multibody.tree import MultibodyForces

from drake_susp.core.errors import SuspensionDataError, UsageError
from drake_susp.kinematics.assembly import AssembleModel
from drake_susp.kinematics.position import SolveOptions
from drake_susp.loads import wrenches as wr
from drake_susp.loads.bushings import bushing_loads
from drake_susp.loads.inverse_dynamics import JointLoadsResult, LoadSolver

__all__ = ["STANDARD_CASES", "LoadCaseResult", "ComputeLoadCases", "link_loads"]

STANDARD_CASES = ("vertical", "cornering", "braking")
G0 = 9.80665


@dataclass
class LoadCaseResult:
    """Static load cases of one model at its design pose.

    ``cases`` names; ``contact_force_N`` (n_cases, nw, 3) the force on each
    tyre at its contact patch (ISO world axes); ``support_tension_N``: support
    name -> (n_cases,) tension (positive pulling its ends together; a
    compressed spring is negative); ``loads``: the
    :class:`~drake_susp.loads.inverse_dynamics.JointLoadsResult` (one
    sample per case; ``drive_force_N`` holds the vertical contact forces);
    ``links``: link name -> summary (see :func:`link_loads`);
    ``bushings``: bushing name -> its share of its joint's reaction in the
    rigid-bushing limit (see :func:`drake_susp.loads.bushings.bushing_loads`:
    ``F_B_N``, ``M_B_Nm`` (n_cases, 3) on the link, bushing frame)."""
    model: str
    cases: list
    corner_mass_kg: float
    contact_force_N: np.ndarray
    support_tension_N: dict
    loads: JointLoadsResult
    links: dict
    bushings: dict = field(default_factory=dict)

    def table(self):
        """JSON-ready dict: per case, every joint's force and moment (world
        and joint frame), support tensions, lock forces, link summaries."""
        out = {"model": self.model, "corner_mass_kg": self.corner_mass_kg,
               "frames": "ISO 8855 world (x forward, y left, z up) and each joint's child frame "
                         "Jc; forces on the outboard body [N], moments about the joint point "
                         "[N*m]; tension positive", "cases": {}}
        L = self.loads
        for n, case in enumerate(self.cases):
            joints = {name: {"point_m": r.p_W[n], "F_W_N": r.F_W[n], "M_W_Nm": r.M_W[n],
                             "F_J_N": r.F_J[n], "M_J_Nm": r.M_J[n],
                             "inboard": r.inboard, "outboard": r.outboard, "kind": r.kind}
                      for name, r in L.reactions.items()}
            out["cases"][case] = {
                "contact_force_N": {side: self.contact_force_N[n, i]
                                    for i, side in enumerate(L.wheel_sides)},
                "support_tension_N": {k: v[n] for k, v in self.support_tension_N.items()},
                "steering_rack_force_N": L.lock_force_N[n] if L.lock_force_N.size else None,
                "joints": joints,
                "links": {k: {f: v[n] if isinstance(v, np.ndarray) else v
                              for f, v in d.items()} for k, d in self.links.items()},
                "bushings": {k: {"joint": b["joint"], "point_m": b["point_m"],
                                 "F_B_N": b["F_B_N"][n], "M_B_Nm": b["M_B_Nm"][n],
                                 "F_W_N": b["F_W_N"][n], "M_W_Nm": b["M_W_Nm"][n],
                                 "frame_axes_W": b["R_WB"].T}
                             for k, b in self.bushings.items()},
                "chassis_F_N": L.chassis.F_W[n], "chassis_M_about_origin_Nm": L.chassis.M_W[n]}
        return out


def _case_forces(spec, lc, cases):
    """Contact-patch force multipliers (n_cases, 3) in corner weights."""
    wheels = sorted(spec.guided.wheels, key=lambda w: -w.sigma)
    inward = -wheels[0].sigma
    standard = {"vertical": [0.0, 0.0, 1.0],
                "cornering": [0.0, inward * lc["lateral_g"], 1.0],
                "braking": [-lc["longitudinal_g"], 0.0, 1.0]}
    out = []
    for c in cases:
        if isinstance(c, str):
            if c not in standard:
                raise UsageError(f"unknown load case '{c}'; standard cases: "
                                 f"{', '.join(STANDARD_CASES)}")
            out.append(standard[c])
        else:
            out.append(list(c))
    return np.array(out, float)


def ComputeLoadCases(model, cases=STANDARD_CASES, options=SolveOptions()):
    """Static load cases of ``model`` (SuspensionModel) at its design pose.
    ``cases``: standard names, or a dict name -> (fx, fy, fz) in corner
    weights (ISO axes, force on the tyre).  Returns a :class:`LoadCaseResult`."""
    spec = model.spec
    lc = spec.extra.get("load_cases")
    if lc is None:
        raise SuspensionDataError(spec.source_file, "load_cases",
                                  "missing: give corner_mass (kg) for the static load cases")
    names = list(cases) if not isinstance(cases, dict) else list(cases.keys())
    mult = _case_forces(spec, lc, list(cases.values()) if isinstance(cases, dict) else names)
    s = LoadSolver(model, "contact_patch", options)
    s.check_design()
    plant, ctx = s.plant, s.ctx
    q0, _ = AssembleModel(model, options)
    N, nv = len(names), s.nv
    zeros = np.zeros((N, nv))
    kin, J = wr.SampleKinematics.gather(plant, ctx, s.bodies, np.tile(q0, (N, 1)), zeros, zeros)
    weight = lc["corner_mass_kg"] * G0
    F = np.repeat(mult[:, None, :] * weight, s.nw, axis=1)            # (N, nw, 3)
    p_C = s.drive_points(kin)
    ig = s.ig
    JC = [kin.point_jacobian(J, ig, np.einsum("ij,i->j", kin.R[0, ig],
                                              p_C[0, i] - kin.p[0, ig]))[0]
          for i in range(s.nw)]
    tau_F = sum(JC[i].T @ F[:, i].T for i in range(s.nw)).T           # (N, nv)
    supports = _supports(model, s, lc)
    grads = []
    for sup in supports:
        S, _ = kin.point(sup["body"], sup["p_B"])
        u = (S[0] - sup["anchor"]) / np.linalg.norm(S[0] - sup["anchor"])
        grads.append(u @ kin.point_jacobian(J, sup["body"], sup["p_B"])[0])
    if len(supports) != spec.mobility:
        raise SuspensionDataError(spec.source_file, "load_cases.support",
                                  f"{len(supports)} support(s) for mobility {spec.mobility}: "
                                  "give one spring or support line per degree of freedom")
    plant.SetPositions(ctx, q0)
    plant.SetVelocities(ctx, np.zeros(nv))
    forces = MultibodyForces(plant)
    tau_g = plant.CalcGravityGeneralizedForces(ctx)
    tau = np.empty((N, nv))
    for n in range(N):
        forces.SetZero()
        forces.mutable_generalized_forces()[:] = tau_g + tau_F[n]
        tau[n] = plant.CalcInverseDynamics(ctx, np.zeros(nv), forces)
    Jc = s.constraint_jacobian(kin, J)
    A = np.concatenate([np.repeat(-np.array(grads).T[None], N, axis=0),
                        np.transpose(Jc, (0, 2, 1))], axis=2)
    y, rcond = s.solve(A, tau, lambda n: "the design pose",
                       [f"support {sup['name']}" for sup in supports] + s.closure.link_of_row)
    ns = len(supports)
    tensions = y[:, :ns]
    line_T = np.zeros((N, len(s.lines)))        # springs that are not supports: unloaded
    W_extra = np.zeros((N, len(s.bodies), 6))
    for k, sup in enumerate(supports):
        if sup["line"] is not None:
            line_T[:, sup["line"]] = tensions[:, k]
        else:
            S, _ = kin.point(sup["body"], sup["p_B"])
            u = (S - sup["anchor"]) / np.linalg.norm(S - sup["anchor"], axis=1)[:, None]
            W_extra[:, sup["body"]] += wr.point_wrench(-tensions[:, k, None] * u, S)
            W_extra[:, s.table.index("ground")] += wr.point_wrench(tensions[:, k, None] * u,
                                             np.broadcast_to(sup["anchor"], S.shape))
    bushing_F = [{"C": np.zeros((N, 6)), "A": np.zeros((N, 6)), "torque": np.zeros((N, 3))}
                 for _ in s.bushings]                 # at design the bushings are unloaded
    W_app, elements = s.applied_wrenches(kin, y[:, ns:], F, p_C, bushing_F, line_T)
    reactions, chassis = s.reactions(kin, W_app + W_extra, y[:, ns:])
    nl = len(s.locks)
    loads = JointLoadsResult(spec.name, "contact_patch", np.arange(N, dtype=float), np.zeros(N),
                             reactions, chassis, F[:, :, 2], p_C, y[:, ns + s.nc - nl:],
                             y[:, ns:], elements, rcond, kin, s.table,
                             tuple(w.side for w in s.wheels))
    result = LoadCaseResult(spec.name, names, lc["corner_mass_kg"], F,
                            {sup["name"]: tensions[:, k] for k, sup in enumerate(supports)},
                            loads, {})
    result.links = link_loads(model, loads)
    result.bushings = bushing_loads(model, loads, q0)
    return result


def _supports(model, s, lc):
    """Support lines: dicts name, body (index), p_B, anchor (world), line
    (index into the plant's spring-dampers, or None)."""
    spec = model.spec
    ig = s.ig
    out = []
    for item in lc["support"] or [{"name": sp.name} for sp in model.springs
                                  if _is_spring(spec, sp.name)]:
        if "chassis" in item:
            out.append({"name": item["name"], "body": ig,
                        "p_B": item["guided"] - spec.guided.origin,
                        "anchor": np.asarray(item["chassis"], float), "line": None})
            continue
        k = next(i for i, sp in enumerate(model.springs) if sp.name == item["name"])
        sp = model.springs[k]
        out.append({"name": sp.name, "body": s.table.index(sp.body_B),
                    "p_B": np.asarray(sp.p_BQ, float), "anchor": np.asarray(sp.p_AP, float),
                    "line": k})
    return out


def _is_spring(spec, name):
    return any(f.name == name and f.type in ("spring", "spring_damper")
               for f in spec.force_elements)


def link_loads(model, loads):
    """Per link: SS rod ``axial_N`` (tension positive: the force of the rod
    on the guided body along the rod, towards the chassis) and ``shear_N``
    (the rest; zero for a rod with no other load); RS arm ``ball_F_N`` (N,
    3) on the guided body at the apex, ``hinge_F_N`` and ``hinge_M_Nm`` on
    the arm at the hinge frame origin (world); SC strut ``top_mount_F_N``
    on the strut and ``cylinder_F_N``, ``cylinder_M_Nm`` on the guided body
    at the sliding joint (world)."""
    R = loads.reactions
    kin, t = loads.kinematics, loads.table
    out = {}
    for link in model.spec.links:
        if link.type == "SS":
            ball = R[f"{link.name}_ball"]
            P = kin.p[:, t.index(link.name)]                   # rod frame at the chassis end
            u = ball.p_W - P
            u /= np.linalg.norm(u, axis=1)[:, None]
            axial = -np.sum(ball.F_W * u, axis=1)
            shear = np.linalg.norm(ball.F_W + axial[:, None] * u, axis=1)
            out[link.name] = {"type": "SS", "axial_N": axial, "shear_N": shear,
                              "direction": u}
        elif link.type == "RS":
            hinge = R[f"{link.name}_revolute"]
            out[link.name] = {"type": "RS", "ball_F_N": R[f"{link.name}_ball"].F_W,
                              "hinge_F_N": hinge.F_W, "hinge_M_Nm": hinge.M_W}
        else:
            cyl = R[f"{link.name}_prismatic"]
            out[link.name] = {"type": "SC", "top_mount_F_N": R[f"{link.name}_universal"].F_W,
                              "cylinder_F_N": cyl.F_W, "cylinder_M_Nm": cyl.M_W}
    return out
