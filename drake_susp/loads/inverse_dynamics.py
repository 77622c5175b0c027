"""Prescribed-motion inverse dynamics with loop closures.

Along a loop-closed path (q, v, vdot) from the kinematics, solve

    M vdot + C(q, v) - tau_g - tau_forces = B u + J_c^T lambda

for the driving forces u (the vertical road force at each contact patch,
or at each wheel centre: a post) and the constraint multipliers lambda
(three per ball constraint, one per locked input).  The left side is
Drake's ``CalcInverseDynamics`` with the force elements (gravity, springs,
dampers, the top-mount bushing) as applied forces; it ignores the loop
constraints, which enter through J_c (the loop-closure Jacobian).  The
square matrix [B, J_c^T] is factorised once per sample; a reciprocal
condition below ``SolveOptions.singular_rcond`` is reported (redundant or
singular constraint set), never solved by least squares.

The reaction wrench of every tree joint and ball constraint then follows
from Newton-Euler body by body (tip to base).  Frames and signs: see
:class:`JointLoadsResult` and docs/loads.md.
"""

from dataclasses import dataclass, field

import numpy as np
from pydrake.multibody.tree import JacobianWrtVariable, MultibodyForces

from drake_susp.core.errors import SingularConfigurationError, UsageError
from drake_susp.kinematics.assembly import AssembleModel, MakeClosure
from drake_susp.kinematics.metrics import contact_point
from drake_susp.kinematics.position import SolveOptions
from drake_susp.loads import wrenches as wr

__all__ = ["Reaction", "JointLoadsResult", "ComputeJointLoads", "CheckConstraintSet", "reaction_columns",
           "RedundantConstraintError", "DRIVES", "LoadSolver"]

#: Where the driving force acts: vertically at the rigid-tyre contact patch
#: (a point of the carrier) or at the wheel centre (a post).
DRIVES = ("contact_patch", "wheel_center")
_KV = JacobianWrtVariable.kV
_ZERO3 = np.zeros(3)


class RedundantConstraintError(SingularConfigurationError):
    """The constraint set is redundant or singular: the multipliers are not
    unique (or do not exist) and no least-squares answer is given."""


@dataclass
class Reaction:
    """Reaction at one joint or constraint, on the *outboard* body (the
    tree joint's child; a ball constraint's guided-body side) exerted by the
    inboard one; the inboard body receives the opposite wrench at the same
    point.

    ``kind``: Drake joint type name, 'ball' or 'support'; ``inboard``,
    ``outboard``: body names; ``p_W`` (N, 3) [m] the point (a joint's child
    frame origin Jc, a ball's point); ``F_W``, ``M_W`` (N, 3) [N, N*m] force
    and moment about ``p_W`` in world axes; ``R_WJ`` (N, 3, 3) the joint
    frame (Jc; world for balls), ``F_J``, ``M_J`` the same in it (Drake's
    reaction-port convention F_CJc_Jc)."""
    name: str
    kind: str
    inboard: str
    outboard: str
    p_W: np.ndarray
    F_W: np.ndarray
    M_W: np.ndarray
    R_WJ: np.ndarray

    @property
    def F_J(self):
        return (np.swapaxes(self.R_WJ, -1, -2) @ self.F_W[..., None])[..., 0]

    @property
    def M_J(self):
        return (np.swapaxes(self.R_WJ, -1, -2) @ self.M_W[..., None])[..., 0]

    def wrench_on(self, body, frame="W"):
        """(F, M) (N, 3) each on ``body`` (the inboard or the outboard one)
        about ``p_W``, in the world (``frame='W'``) or joint frame ('J')."""
        if body not in (self.inboard, self.outboard):
            raise UsageError(f"{self.name} joins {self.inboard} and {self.outboard}, not {body}")
        sign = 1.0 if body == self.outboard else -1.0
        F, M = (self.F_W, self.M_W) if frame == "W" else (self.F_J, self.M_J)
        return sign * F, sign * M

    @property
    def wrench_O(self):
        """(N, 6) [F, M about the world origin] on the outboard body."""
        return np.concatenate([self.F_W, self.M_W + np.cross(self.p_W, self.F_W)], axis=1)


@dataclass
class JointLoadsResult:
    """Joint loads along a motion or in a static load case.

    ``t_s`` (N,) [s] (case index for load cases); ``travel_m`` (N,) the
    prescribed travel; ``reactions``: name -> :class:`Reaction` for every
    tree joint that carries load (prismatic, revolute, universal; a locked
    joint's reaction includes the locking force along its axis) and every
    ball constraint (``<link>_ball``); ``chassis``: the total wrench
    the suspension applies to the chassis (ground body, excluding its own
    weight), a Reaction at the world origin; ``drive_force_N`` (N, nw) the
    upward road force on each wheel (left first); ``drive_point_m`` (N, nw,
    3) where it acts; ``lock_force_N`` (N, n_locked) the force on the
    steering rack along its axis; ``multipliers`` (N, n_c) raw lambda in
    closure-row order (ball rows: force on the link at its ball point, the
    guided body gets minus); ``elements``: name -> dict of (N,) arrays
    (``tension_N`` positive pulling the ends together, ``length_m``,
    ``rate_mps``; the bushing's ``torque_Nm`` (N, 3) on the strut, world);
    ``rcond`` (N,) reciprocal condition of [B, J_c^T]; ``energy``: the
    work-energy terms (see :func:`drake_susp.loads.energy.work_energy_road_force`)."""
    model: str
    drive: str
    t_s: np.ndarray
    travel_m: np.ndarray
    reactions: dict
    chassis: Reaction
    drive_force_N: np.ndarray
    drive_point_m: np.ndarray
    lock_force_N: np.ndarray
    multipliers: np.ndarray
    elements: dict
    rcond: np.ndarray
    kinematics: object = field(default=None, repr=False)
    table: object = field(default=None, repr=False)
    wheel_sides: tuple = ()
    system: tuple = field(default=None, repr=False)

    @property
    def lift_off(self):
        """(N, nw) bool: the road force is negative (it would have to pull:
        the tyre lifts off there)."""
        return self.drive_force_N < 0

    def reaction(self, name):
        if name not in self.reactions:
            raise UsageError(f"unknown joint '{name}'; known: {', '.join(self.reactions)}")
        return self.reactions[name]


class LoadSolver:
    """Per-model setup shared by the time-history and load-case solvers:
    the closure (balls + locks), body table, force elements, wheels."""

    def __init__(self, model, drive="contact_patch", options=SolveOptions()):
        if drive not in DRIVES:
            raise UsageError(f"drive '{drive}' is not one of {', '.join(DRIVES)}")
        self.model, self.drive, self.options = model, drive, options
        plant = self.plant = model.plant
        self.ctx = model.CreateContext()          # this analysis's own context
        self.closure = MakeClosure(model, context=self.ctx)
        self.table = wr.BodyTable.of(plant)
        self.bodies = wr.sample_bodies(plant)
        self.lines = wr.line_forces(plant)
        self.bushings = wr.bushing_wrenches(plant)
        self.wheels = sorted(model.spec.guided.wheels, key=lambda w: -w.sigma)
        self.guided = plant.GetBodyByName(model.guided)
        self.ig = int(self.guided.index())
        self.nv = plant.num_velocities()
        self.nc = self.closure.n_rows
        self.nw = len(self.wheels)
        self.forces = MultibodyForces(plant)
        self.ball_bodies = [(self.table.index(b.body_A), np.asarray(b.p_AP, float),
                             self.table.index(b.body_B), np.asarray(b.p_BQ, float))
                            for b in self.closure.balls]
        self.locks = []
        for d in self.closure.drivers:        # joint locks (the steering rack)
            j = next(j for j in self.table.joints if j["v"] == [d.index])
            self.locks.append(j)

    # -- drives and the linear solve (vectorized over samples) ------------
    def drive_points(self, kin):
        """World points (N, nw, 3) [m] where the drive forces act."""
        cp = self.model.carrier_points
        R, p = kin.R[:, self.ig], kin.p[:, self.ig]
        out = []
        for w in self.wheels:
            W = p + R @ cp[w.center_point]
            if self.drive == "wheel_center":
                out.append(W)
            else:
                a = R @ w.spin_axis
                out.append(contact_point(W, a, W[:, 2] - w.loaded_radius))
        return np.stack(out, axis=1)

    def drive_matrix(self, J_g, p_g, p_C):
        """B (N, nv, nw): generalized force per unit upward force at p_C,
        from the guided body's spatial Jacobian J_g (N, 6, nv) at p_g."""
        r = p_C - p_g[:, None, :]
        # v_z at p = v_z(origin) + w . (r x e_z), r x e_z = (r_y, -r_x, 0)
        B = J_g[:, None, 5] + r[..., 1:2] * J_g[:, None, 0] - r[..., 0:1] * J_g[:, None, 1]
        return np.transpose(B, (0, 2, 1))

    def constraint_jacobian(self, kin, J):
        """J_c (N, nc, nv) in closure-row order: P minus Q of every ball
        (P on body_A), then one unit row per locked joint."""
        N, nb = kin.p.shape[0], len(self.ball_bodies)
        Jc = np.zeros((N, self.nc, self.nv))
        if nb:
            iA, pA, iB, pB = zip(*self.ball_bodies)
            JP = kin.points_jacobian(J, iA + iB, pA + pB)
            Jc[:, :3 * nb] = (JP[:, :nb] - JP[:, nb:]).reshape(N, 3 * nb, self.nv)
        for k, j in enumerate(self.locks):
            Jc[:, 3 * len(self.ball_bodies) + k, j["v"][0]] = 1.0
        return Jc

    def solve(self, A, b, describe, names=None):
        """Solve A x = b for every sample (A (N, m, m)), refusing a
        reciprocal condition (1-norm, exact: from the inverse) below
        ``singular_rcond``.  Returns (x, rcond)."""
        if A.shape[1] != A.shape[2]:
            self.explain_singular(A[0], describe(0), 0.0, names or self.row_names(),
                                  f"{A.shape[2]} unknowns for {A.shape[1]} velocities")
        try:
            Ainv = np.linalg.inv(A)
        except np.linalg.LinAlgError:                  # exactly singular somewhere
            Ainv = None
        if Ainv is not None:
            # exact 1-norm reciprocal condition 1 / (|A|_1 |A^-1|_1)
            rcond = 1.0 / (np.abs(A).sum(axis=1).max(axis=1)
                           * np.abs(Ainv).sum(axis=1).max(axis=1))
        else:
            sv = np.linalg.svd(A, compute_uv=False)
            rcond = sv[:, -1] / sv[:, 0]
        bad = np.flatnonzero(~(rcond >= self.options.singular_rcond))
        if bad.size:
            self.explain_singular(A[bad[0]], describe(bad[0]), rcond[bad[0]],
                                  names or self.row_names())
        return (Ainv @ b[..., None])[..., 0], rcond

    def row_names(self):
        names = [f"drive_{w.side}" for w in self.wheels]
        names += self.closure.link_of_row
        return names

    def explain_singular(self, A, where, rcond, names, detail=None):
        """Raise RedundantConstraintError naming the unknowns (drives,
        constraints) of the self-balanced combination A x = 0."""
        U, s, Vt = np.linalg.svd(A)
        x = Vt[-1]
        weights = {}
        for i, name in enumerate(names):
            weights[name] = weights.get(name, 0.0) + x[i] ** 2
        top = [k for k, v in sorted(weights.items(), key=lambda kv: -kv[1]) if v > 1e-6][:3]
        why = detail or f"reciprocal condition {rcond:.1e}"
        raise RedundantConstraintError(
            f"{self.model.spec.source_file}: the constraint set is redundant or singular at "
            f"{where} ({why}): {', '.join(repr(t) for t in top)} can carry a self-balanced "
            f"load, so the joint loads are not unique")

    def check_design(self):
        """Refuse a redundant or singular constraint set at the assembled
        design pose (before any kinematics is run)."""
        q0, _ = AssembleModel(self.model, self.options)
        zeros = np.zeros((1, self.nv))
        kin, J = wr.SampleKinematics.gather(self.plant, self.ctx, self.bodies, q0[None], zeros,
                                            zeros)
        p_C = self.drive_points(kin)
        A = np.concatenate([self.drive_matrix(J[:, self.ig], kin.p[:, self.ig], p_C),
                            np.transpose(self.constraint_jacobian(kin, J), (0, 2, 1))], axis=2)
        self.solve(A, zeros, lambda n: "the design pose")

    # -- after the loop ---------------------------------------------------
    def applied_wrenches(self, kin, lam, F_C, p_C, bushing_F, line_tensions=None):
        """Applied wrenches (N, nb, 6) about O: gravity, spring-dampers,
        bushings, the forces ``F_C`` (N, nw, 3) at the drive points ``p_C``
        on the guided body and the ball-constraint forces from ``lam`` (N,
        nc) (the locks' forces stay in their joints' reactions).
        ``line_tensions`` (N, n_lines) overrides the spring-damper tensions
        where finite (static supports).  Returns (W, elements)."""
        t = self.table
        N, nb = kin.p.shape[0], len(t.names)
        W = wr.gravity_wrenches(t, kin)
        elements = {}
        for k, line in enumerate(self.lines):
            length, rate, u, T, pP, pQ = wr.line_tension(kin, line)
            if line_tensions is not None and np.isfinite(line_tensions[0, k]):
                T = line_tensions[:, k]
            F_Q = -T[:, None] * u                       # tension pulls Q towards P
            W[:, line["B"]] += wr.point_wrench(F_Q, pQ)
            W[:, line["A"]] -= wr.point_wrench(F_Q, pP)
            elements[self._line_name(k)] = {
                "tension_N": T, "length_m": length, "rate_mps": rate}
        for e, F in zip(self.bushings, bushing_F):
            iA = int(e.frameA().body().index())
            iC = int(e.frameC().body().index())
            W[:, iC] += F["C"]
            W[:, iA] += F["A"]
            elements[self._bushing_name(e)] = {"torque_Nm": F["torque"]}
        for i in range(self.nw):
            W[:, self.ig] += wr.point_wrench(F_C[:, i], p_C[:, i])
        for k, (iA, pA, iB, pB) in enumerate(self.ball_bodies):
            f = lam[:, 3 * k:3 * k + 3]
            P, _ = kin.point(iA, pA)
            Q, _ = kin.point(iB, pB)
            W[:, iA] += wr.point_wrench(f, P)
            W[:, iB] -= wr.point_wrench(f, Q)
        return W, elements

    def _line_name(self, k):
        return self.model.springs[k].name if k < len(self.model.springs) else f"line_{k}"

    def _bushing_name(self, e):
        name = e.frameA().name()
        return name[:-2] if name.endswith("_F") else name

    def _carrying(self):
        """Tree joints that carry load: not floating, not the ground weld
        (whose load is the chassis wrench)."""
        ig = self.table.index("ground")
        return [(k, j) for k, j in enumerate(self.table.joints)
                if j["kind"] not in ("rpy_floating", "quaternion_floating") and j["child"] != ig]

    def reaction_names(self):
        """Names of the reactions :meth:`reactions` returns, in order."""
        return [j["name"] for _, j in self._carrying()] + [b.name for b in self.closure.balls]

    def reactions(self, kin, W_app, lam):
        """Reaction objects of every load-carrying joint and ball, plus
        the chassis wrench."""
        t = self.table
        net = wr.inertial_wrenches(t, kin) - W_app
        Wj = wr.joint_wrenches(t, net)
        out = {}
        N = kin.p.shape[0]
        for k, j in self._carrying():
            R_WC = kin.R[:, j["child"]]
            R_WJ = R_WC @ j["X_CJc"][:3, :3]
            p = kin.p[:, j["child"]] + R_WC @ j["X_CJc"][:3, 3]
            out[j["name"]] = Reaction(j["name"], j["kind"], t.names[j["parent"]],
                                      t.names[j["child"]], p, Wj[:, k, :3],
                                      wr.shift_moment(Wj[:, k], p), R_WJ)
        # the suspension on the chassis: minus what the ground body needs from the world,
        # less the ground body's own weight
        ig = t.index("ground")
        weld = next(k for k, j in enumerate(t.joints) if j["child"] == ig)
        load = -Wj[:, weld] - wr.gravity_wrenches(t, kin)[:, ig]
        chassis = Reaction("chassis", "total", "suspension", "ground", np.zeros((N, 3)),
                           load[:, :3], load[:, 3:], np.broadcast_to(np.eye(3), (N, 3, 3)))
        for k, (b, (iA, pA, iB, pB)) in enumerate(zip(self.closure.balls, self.ball_bodies)):
            Q, _ = kin.point(iB, pB)
            out[b.name] = Reaction(b.name, "ball", b.body_A, b.body_B, Q,
                                   -lam[:, 3 * k:3 * k + 3], np.zeros((N, 3)),
                                   np.broadcast_to(np.eye(3), (N, 3, 3)))
        return out, chassis


def CheckConstraintSet(model, drive="contact_patch", options=SolveOptions()):
    """Raise :class:`RedundantConstraintError` if the constraint set of
    ``model`` with its drives is redundant or singular at the design pose
    (run it before the kinematics: the kinematic solver needs a square
    closure)."""
    LoadSolver(model, drive, options).check_design()


def ComputeJointLoads(model, motion, drive="contact_patch", options=SolveOptions(),
                      keep_system=False):
    """Inverse dynamics along ``motion`` (a
    :class:`~drake_susp.kinematics.motion.MotionResult` of ``model``):
    returns a :class:`JointLoadsResult`.  ``drive``: 'contact_patch'
    (vertical road force at the rigid-tyre contact point, the default) or
    'wheel_center' (a post under the wheel centre).  ``keep_system``: keep
    the per-sample linear systems as ``result.system`` = (A (N, nv, nv),
    b (N, nv)) with A [B, J_c^T] and b Drake's inverse dynamics.  All N
    samples are processed as one batch (about 8 kB per sample for the
    five-link): split very long histories."""
    s = LoadSolver(model, drive, options)
    plant, ctx, closure = s.plant, s.ctx, s.closure
    q, v, vdot = motion.q, motion.v, motion.vdot
    N, nb, nw = q.shape[0], len(s.bodies), s.nw
    tau = np.empty((N, s.nv))
    bushing_F = [{"C": np.empty((N, 6)), "A": np.empty((N, 6)), "torque": np.empty((N, 3)),
                  "pC": np.empty((N, 3)), "pA": np.empty((N, 3))} for _ in s.bushings]
    forces = s.forces

    def per_sample(n):
        plant.CalcForceElementsContribution(ctx, forces)
        tau[n] = plant.CalcInverseDynamics(ctx, vdot[n], forces)
        for e, F in zip(s.bushings, bushing_F):
            _store_bushing(plant, ctx, e, F, n)

    kin, J = wr.SampleKinematics.gather(plant, ctx, s.bodies, q, v, vdot, per_sample)
    plant.SetVelocities(ctx, np.zeros(s.nv))
    for F in bushing_F:
        for key in "CA":
            F[key][:, 3:] += np.cross(F["p" + key], F[key][:, :3])
    Jc = s.constraint_jacobian(kin, J)
    p_C = s.drive_points(kin)
    A = np.concatenate([s.drive_matrix(J[:, s.ig], kin.p[:, s.ig], p_C),
                        np.transpose(Jc, (0, 2, 1))], axis=2)
    describe = lambda n: f"t = {motion.t_s[n]:.4g} s (travel {motion.travel_m[n] * 1e3:+.3f} mm)"
    x, rcond = s.solve(A, tau, describe)
    F_C = x[:, :nw, None] * np.array([0.0, 0.0, 1.0])
    W_app, elements = s.applied_wrenches(kin, x[:, nw:], F_C, p_C, bushing_F)
    reactions, chassis = s.reactions(kin, W_app, x[:, nw:])
    nl = len(s.locks)
    out = JointLoadsResult(model.spec.name, drive, np.asarray(motion.t_s, float),
                           np.asarray(motion.travel_m, float), reactions, chassis,
                           x[:, :nw], p_C, x[:, nw + s.nc - nl:], x[:, nw:], elements, rcond,
                           kin, s.table, tuple(w.side for w in s.wheels))
    out.system = (A, tau) if keep_system else None
    return out


def _store_bushing(plant, ctx, e, F, n):
    """Spatial forces of a roll-pitch-yaw bushing on its two bodies (about
    O, world) and its torque on frame C."""
    FC = e.CalcBushingSpatialForceOnFrameC(ctx)
    FA = e.CalcBushingSpatialForceOnFrameA(ctx)
    pC = e.frameC().CalcPoseInWorld(ctx).translation()
    pA = e.frameA().CalcPoseInWorld(ctx).translation()
    for key, Fs, p in (("C", FC, pC), ("A", FA, pA)):
        F[key][n, :3] = Fs.translational()
        F[key][n, 3:] = Fs.rotational()          # about p; shifted to O after the loop
        F["p" + key][n] = p
    F["torque"][n] = FC.rotational()


def reaction_columns(result, names=None):
    """Time-history columns of ``result`` (name -> (N,) array, units in the
    names): ``t_s``, ``travel_mm``, ``F_R_<side>_N`` (upward road force),
    ``F_R_<side>_lift_off`` (1 where that road force is negative: the tyre
    would lift off, else 0), for every reaction ``<joint>_F{x,y,z}_W_N``,
    ``<joint>_M{x,y,z}_W_Nm`` (world) and ``..._J_N``/``..._J_Nm`` (joint
    frame Jc), the steering rack force, the spring-damper tensions and
    bushing torques.  ``names`` restricts the reactions (unknown names raise
    UsageError)."""
    cols = {"t_s": result.t_s, "travel_mm": result.travel_m * 1e3}
    for i, side in enumerate(result.wheel_sides):
        cols[f"F_R_{side}_N"] = result.drive_force_N[:, i]
        cols[f"F_R_{side}_lift_off"] = result.lift_off[:, i].astype(float)
    for name in names if names is not None else result.reactions:
        r = result.reaction(name)
        for frame, F, M in (("W", r.F_W, r.M_W), ("J", r.F_J, r.M_J)):
            for i, ax in enumerate("xyz"):
                cols[f"{name}_F{ax}_{frame}_N"] = F[:, i]
            for i, ax in enumerate("xyz"):
                cols[f"{name}_M{ax}_{frame}_Nm"] = M[:, i]
    for k in range(result.lock_force_N.shape[1]):
        cols["steering_rack_force_N" if k == 0 else f"lock_{k}_force_N"] = \
            result.lock_force_N[:, k]
    for el, d in result.elements.items():
        if "tension_N" in d:
            cols[f"{el}_tension_N"] = d["tension_N"]
        else:
            for i, ax in enumerate("xyz"):
                cols[f"{el}_T{ax}_Nm"] = d["torque_Nm"][:, i]
    return cols
