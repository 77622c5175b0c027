"""Static compliance (the C of K&C): bushings at link ends, loads at the
contact patch or the wheel centre, chassis fixed.

The compliant plant is the kinematic template with every bushing end
released: a link with a bushing at a chassis end goes on a floating joint
(its other chassis point, if any and rigid, on a ball constraint), a
bushing at a guided-body end replaces that ball constraint, and each
bushing is a Drake ``LinearBushingRollPitchYaw`` between the two bodies.
Bushings are neutral at the kinematic pose of the requested wheel travel
(they are mounted there).  The static equilibrium

    tau(q) + tau_load(q) + J(q)^T (lambda_0 + lambda) + B(q)^T w_0 = 0,   r(q) = r_ref

(tau: Drake's force elements, springs and bushings; J, r: the remaining
ball constraints, the wheel-centre height held by the rig except in the
vertical case, the steering rack locked) is solved by Newton's method on
(q, lambda) with the stiffness by central differences.  With
``preload=True`` the spring preload at the reference pose is carried by the
rigid joints (their multipliers lambda_0) and, where the joints cannot,
by constant world wrenches at the bushings (their preload), both fitted at
the reference, so that zero load gives the kinematic pose exactly and the
preload keeps its geometric stiffness (in the vertical case the static wheel load stays a vertical force
at the wheel centre, so the vertical stiffness is the wheel rate with its
geometric term); with ``preload=False`` the springs are unstressed at the
reference.
Gravity is off (a K&C rig measures increments over the static state).

Units: SI inside; columns carry their units (mm, deg, N, N*m, per kN or
per kN*m).  Loads in ISO 8855 axes (x forward, y left, z up).
"""

from dataclasses import dataclass, field

import dataclasses
import numpy as np
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import (FixedOffsetFrame, JacobianWrtVariable,
                                    LinearBushingRollPitchYaw, LinearSpringDamper,
                                    MultibodyForces)

from drake_susp.core.errors import AssemblyError, UsageError
from drake_susp.kinematics import metrics as km
from drake_susp.kinematics.closure import Driver, LoopClosure
from drake_susp.suspension.builder import AddSuspension, to_rigid_transform
from drake_susp.suspension.topology import GROUND, RACK, BallDef, JointDef, MakeTopology

__all__ = ["LOAD_CASES", "ComplianceResult", "RunCompliance", "MakeCompliancePlant"]

#: case -> (application point 'C' contact patch / 'W' wheel centre, ISO
#: direction of a positive load, 'force' or 'moment', travel held).
LOAD_CASES = {
    "lateral": ("C", (0.0, 1.0, 0.0), "force", True),
    "braking": ("C", (-1.0, 0.0, 0.0), "force", True),
    "longitudinal": ("W", (1.0, 0.0, 0.0), "force", True),
    "aligning": ("C", (0.0, 0.0, 1.0), "moment", True),
    "vertical": ("C", (0.0, 0.0, 1.0), "force", False),
}
_KV = JacobianWrtVariable.kV
_DEG = 180.0 / np.pi


@dataclass
class ComplianceResult:
    """Static compliance of one load case.

    ``loads``: (N,) applied load [N or N*m]; ``columns``: name -> (N,)
    array (units in the names): changes from the kinematic pose at the
    travel (toe, camber, wheel-centre displacement), the tangent
    compliance per kN (or per kN*m) at each load, and per bushing the
    translational deflection [mm], rotation [deg], force [N] and moment
    [N*m] magnitudes.  ``bushings``: per load, name -> dict of per-axis
    vectors in the bushing frame (deflection_mm, rotation_deg, force_N,
    moment_Nm).  ``q``: (N, nq) equilibrium positions of the compliant
    plant.  ``energy_J``: stored elastic energy increment; ``work_J``:
    the load times its point's displacement (virtual-work check).
    ``iterations``: Newton iterations per load."""
    model: str
    case: str
    travel_m: float
    unit: str
    loads: np.ndarray
    columns: dict
    bushings: list
    q: np.ndarray
    energy_J: np.ndarray
    work_J: np.ndarray
    iterations: np.ndarray = field(default=None)


class _Bushing:
    """A bushing in the compliant plant: the Drake element, its frames and
    stiffness, and its neutral at the reference pose."""

    def __init__(self, spec, element, frame_A, frame_C):
        self.spec = spec
        self.element = element
        self.frame_A = frame_A
        self.frame_C = frame_C

    def deflection(self, plant, ctx):
        """(translation of C in A [m], roll-pitch-yaw of R_AC [rad])."""
        X_AC = self.frame_C.CalcPose(ctx, self.frame_A)
        return X_AC.translation().copy(), RollPitchYaw(X_AC.rotation()).vector()

    def energy(self, plant, ctx):
        d, th = self.deflection(plant, ctx)
        return 0.5 * (d @ (self.spec.k_translational * d) + th @ (self.spec.k_rotational * th))


class CompliancePlant:
    """The compliant plant of a model at a wheel travel (see module doc)."""

    def __init__(self, model, travel, preload=True):
        spec = model.spec
        self.model = model
        self.spec = spec
        if not spec.extra.get("bushings"):
            raise UsageError(f"{spec.source_file}: no 'bushings' in the model; compliance "
                             "needs bushing data (see docs/kinematics.md)")
        if spec.template != "independent":
            raise UsageError("compliance applies to independent corners")
        self.travel = travel
        q_rigid, X_ref, wheel_load = _ReferencePose(model, travel)
        self.wheel_load = wheel_load if preload else 0.0
        self.X_ref = X_ref
        topo = MakeTopology(spec)
        bushings = spec.extra["bushings"]
        freed, balls = _ReleaseJoints(topo, spec, bushings)
        plant = MultibodyPlant(0.0)
        if not preload:
            # unstressed at the reference pose (the elements are immutable: copies)
            topo.springs = [dataclasses.replace(s, free_length_m=_SpringLength(s, topo, X_ref))
                            for s in topo.springs]
            topo.top_mount_springs = [dataclasses.replace(t, X_AF=X_ref[t.body_B])
                                      for t in topo.top_mount_springs]
        bodies = AddSuspension(plant, topo)
        self.bushings = [self._AddBushing(plant, bodies, b, X_ref, topo) for b in bushings]
        plant.mutable_gravity_field().set_gravity_vector([0.0, 0.0, 0.0])
        plant.Finalize()
        self.plant = plant
        self.context = plant.CreateDefaultContext()
        self.q_ref = _CopyPose(model, q_rigid, plant, self.context, topo, freed, X_ref)
        self.balls = balls
        self.guided = spec.guided.name
        self.wheel = spec.guided.wheels[0]
        self.p_GW = topo.body(self.guided).points[self.wheel.center_point]
        self.forces = MultibodyForces(plant)

    def _AddBushing(self, plant, bodies, b, X_ref, topo):
        link = next(l for l in self.spec.links if l.name == b.link)
        other = self.spec.guided.name if b.point in link.guided else \
            (RACK if link.steer else GROUND)
        R_W = b.R_WF
        if b.frame == "link":       # the link frame turned with the link to the reference
            X0 = topo.body(b.link).X_WB0
            R_W = X_ref[b.link][:3, :3] @ X0[:3, :3].T @ b.R_WF
        p_W = _PointAtReference(topo, b.link, b.point, X_ref)
        X_WF = np.eye(4)
        X_WF[:3, :3], X_WF[:3, 3] = R_W, p_W
        frames = []
        for body in (other, b.link):
            X_BF = np.linalg.inv(X_ref[body]) @ X_WF
            frames.append(plant.AddFrame(FixedOffsetFrame(
                f"{b.name}_{'A' if body == other else 'C'}", bodies[body].body_frame(),
                to_rigid_transform(X_BF))))
        element = plant.AddForceElement(LinearBushingRollPitchYaw(
            frames[0], frames[1], b.k_rotational, np.zeros(3), b.k_translational, np.zeros(3)))
        return _Bushing(b, element, frames[0], frames[1])

    # -- evaluation ---------------------------------------------------------
    def internal_forces(self, q):
        """Generalized forces of springs and bushings [N, N*m] at q."""
        plant, ctx = self.plant, self.context
        plant.SetPositions(ctx, q)
        self.forces.SetZero()
        plant.CalcForceElementsContribution(ctx, self.forces)
        return plant.CalcGeneralizedForces(ctx, self.forces)

    def load_forces(self, q, case, load):
        """Generalized force of ``load`` [N or N*m] of ``case`` at q."""
        point, direction, kind, _ = LOAD_CASES[case]
        plant, ctx = self.plant, self.context
        plant.SetPositions(ctx, q)
        frame = plant.GetBodyByName(self.guided).body_frame()
        p = self.p_GC if point == "C" else self.p_GW
        Js = plant.CalcJacobianSpatialVelocity(ctx, _KV, frame, p, plant.world_frame(),
                                               plant.world_frame())
        u = load * np.asarray(direction)
        return Js[:3].T @ u if kind == "moment" else Js[3:].T @ u

    def bushing_jacobians(self, q):
        """Stacked (6 per bushing) relative spatial Jacobians, link frame C
        with respect to frame A at C's origin: a constant world wrench
        [torque; force] on the link (and its opposite on the other body)
        has the generalized force J^T w."""
        plant, ctx = self.plant, self.context
        plant.SetPositions(ctx, q)
        W = plant.world_frame()
        rows = []
        for b in self.bushings:
            p_WC = b.frame_C.CalcPoseInWorld(ctx).translation()
            JC = plant.CalcJacobianSpatialVelocity(ctx, _KV, b.frame_C, np.zeros(3), W, W)
            p_AC = b.frame_A.CalcPoseInWorld(ctx).inverse().multiply(p_WC)
            JA = plant.CalcJacobianSpatialVelocity(ctx, _KV, b.frame_A, p_AC, W, W)
            rows.append(JC - JA)
        return np.vstack(rows) if rows else np.zeros((0, plant.num_velocities()))

    def wheel_centre_jacobian(self, q):
        """Translational Jacobian (3 x nv) of the carrier point at W."""
        plant, ctx = self.plant, self.context
        plant.SetPositions(ctx, q)
        return plant.CalcJacobianTranslationalVelocity(
            ctx, _KV, plant.GetBodyByName(self.guided).body_frame(), self.p_GW,
            plant.world_frame(), plant.world_frame())

    def carrier(self, q):
        """(W [m], spin axis, X_WG) of the carrier at q."""
        plant, ctx = self.plant, self.context
        plant.SetPositions(ctx, q)
        X = plant.EvalBodyPoseInWorld(ctx, plant.GetBodyByName(self.guided)).GetAsMatrix4()
        return X[:3, :3] @ self.p_GW + X[:3, 3], X[:3, :3] @ self.wheel.spin_axis, X

    def energy(self, q):
        """Elastic energy [J] of bushings and springs at q (own formula:
        Drake 1.51.1 gives no potential energy for the bushing)."""
        plant, ctx = self.plant, self.context
        plant.SetPositions(ctx, q)
        E = sum(b.energy(plant, ctx) for b in self.bushings)
        for f in self.springs:
            ends = [plant.CalcPointsPositions(ctx, b.body_frame(), p.reshape(3, 1),
                                              plant.world_frame()).ravel()
                    for b, p in ((f.bodyA(), f.p_AP()), (f.bodyB(), f.p_BQ()))]
            E += 0.5 * f.stiffness() * (np.linalg.norm(ends[1] - ends[0]) - f.free_length()) ** 2
        return E

    @property
    def springs(self):
        from pydrake.multibody.tree import ForceElementIndex
        plant = self.plant
        return [f for f in (plant.get_force_element(ForceElementIndex(i))
                            for i in range(plant.num_force_elements()))
                if isinstance(f, LinearSpringDamper) and f.stiffness() > 0]


def MakeCompliancePlant(model, travel=0.0, preload=True):
    """The compliant plant of a SuspensionModel at wheel travel [m]."""
    cp = CompliancePlant(model, travel, preload)
    W, a, X = cp.carrier(cp.q_ref)
    C = km.contact_point(W, a, W[2] - cp.wheel.loaded_radius)
    cp.p_GC = X[:3, :3].T @ (C - X[:3, 3])
    return cp


def RunCompliance(model, case, loads, travel=0.0, preload=True, progress=None,
                  tolerance=1e-10, max_iterations=30):
    """Static compliance of ``model`` (a SuspensionModel with bushings)
    under ``loads`` [N, or N*m for 'aligning'] of ``case`` (see
    LOAD_CASES) at wheel ``travel`` [m].  Returns a ComplianceResult."""
    if case not in LOAD_CASES:
        raise UsageError(f"case '{case}' is not one of {sorted(LOAD_CASES)}")
    loads = np.atleast_1d(np.asarray(loads, float))
    if not np.all(np.isfinite(loads)):
        raise UsageError("loads must be finite numbers")
    cp = MakeCompliancePlant(model, travel, preload)
    solver = _Equilibrium(cp, case, tolerance, max_iterations)
    W0, a0, _ = cp.carrier(cp.q_ref)
    sigma = cp.wheel.sigma
    toe0, cam0 = km.toe(a0, sigma), km.camber(a0)
    E0 = cp.energy(cp.q_ref)
    order = np.argsort(np.abs(loads))
    rows = [None] * len(loads)
    state = (cp.q_ref, np.zeros(solver.n_rows))
    for done, i in enumerate(order):
        q, lam, its = solver.solve(loads[i], *state)
        state = (q, lam)
        dq = solver.tangent(q, lam, loads[i])
        rows[i] = (q, its, dq)
        if progress is not None:
            progress(done + 1, len(loads))
    unit = "kNm" if LOAD_CASES[case][2] == "moment" else "kN"
    cols = {f"load_{'Nm' if unit == 'kNm' else 'N'}": loads}
    out = {k: [] for k in ("toe", "camber", "dx", "dy", "dz", "dtoe", "dcam", "ddx", "ddy",
                           "ddz")}
    bushings, energy, work = [], [], []
    for (q, its, dq), load in zip(rows, loads):
        W, a, X = cp.carrier(q)
        out["toe"].append(km.toe(a, sigma) - toe0)
        out["camber"].append(km.camber(a) - cam0)
        for k, axis in zip(("dx", "dy", "dz"), range(3)):
            out[k].append(W[axis] - W0[axis])
        d = _Rates(cp, q, dq, sigma)
        for k, v in zip(("dtoe", "dcam", "ddx", "ddy", "ddz"), d):
            out[k].append(v)
        bushings.append(_BushingReport(cp))
        energy.append(cp.energy(q) - E0)
        work.append(load * solver.load_displacement(q))
    cols["toe_change_deg"] = np.array(out["toe"]) * _DEG
    cols["camber_change_deg"] = np.array(out["camber"]) * _DEG
    cols["dx_wc_mm"] = np.array(out["dx"]) * 1e3
    cols["dy_wc_mm"] = np.array(out["dy"]) * 1e3
    cols["dz_wc_mm"] = np.array(out["dz"]) * 1e3
    per = f"per_{unit}"
    cols[f"toe_deg_{per}"] = np.array(out["dtoe"]) * _DEG * 1e3
    cols[f"camber_deg_{per}"] = np.array(out["dcam"]) * _DEG * 1e3
    cols[f"dx_wc_mm_{per}"] = np.array(out["ddx"]) * 1e6
    cols[f"dy_wc_mm_{per}"] = np.array(out["ddy"]) * 1e6
    cols[f"dz_wc_mm_{per}"] = np.array(out["ddz"]) * 1e6
    for b in cp.bushings:
        name = b.spec.name
        rep = [r[name] for r in bushings]
        cols[f"{name}_deflection_mm"] = np.array([np.linalg.norm(r["deflection_mm"]) for r in rep])
        cols[f"{name}_rotation_deg"] = np.array([np.linalg.norm(r["rotation_deg"]) for r in rep])
        cols[f"{name}_force_N"] = np.array([np.linalg.norm(r["force_N"]) for r in rep])
        cols[f"{name}_moment_Nm"] = np.array([np.linalg.norm(r["moment_Nm"]) for r in rep])
    return ComplianceResult(model.spec.name, case, travel, unit, loads, cols, bushings,
                            np.array([r[0] for r in rows]), np.array(energy), np.array(work),
                            np.array([r[1] for r in rows]))


class _Equilibrium:
    """Newton's method on the static equilibrium of a CompliancePlant."""

    def __init__(self, cp, case, tolerance, max_iterations):
        self.cp = cp
        self.case = case
        self.tolerance = tolerance
        self.max_iterations = max_iterations
        drivers = []
        if LOAD_CASES[case][3]:
            drivers.append(Driver("travel", "point_z", cp.guided, cp.wheel.center_point,
                                  p_B=tuple(cp.p_GW)))
        if cp.spec.steerable:
            rack = cp.plant.GetJointByName("steering_rack_slider")
            drivers.append(Driver("steering_rack", "joint", index=rack.velocity_start(),
                                  q_index=rack.position_start()))
        self.closure = LoopClosure(cp.plant, cp.context, cp.balls, drivers, GROUND)
        self.n_rows = self.closure.n_rows
        self.closure.set_positions(cp.q_ref)
        self.r_ref, J = self.closure.evaluate()
        self.nv = cp.plant.num_velocities()
        # tau_0: the preload at the reference carried by the joints (lambda_0);
        # the rest, which only the bushings could carry, balanced by a constant.
        # With the travel free (vertical case) the rig's share of the preload
        # (the static wheel load) stays a vertical force at the wheel centre.
        tau = cp.internal_forces(cp.q_ref)
        # The static wheel load (rigid route, sum F_s MR) is a vertical force
        # at the wheel centre: the rig's pad.  The rest of the preload is
        # carried by the joints (lambda_0) and, where they cannot, by
        # constant world wrenches at the bushings (their preload).
        self.wheel_load = cp.wheel_load
        Jw = cp.wheel_centre_jacobian(cp.q_ref)[2]
        tau = tau + Jw * self.wheel_load
        B = cp.bushing_jacobians(cp.q_ref)
        keep = [i for i, d in enumerate(self.closure.link_of_row) if d != "travel"]
        A = np.hstack([J[keep].T, B.T])
        x = np.linalg.lstsq(A, -tau, rcond=None)[0]
        self.lam0 = np.zeros(self.n_rows)
        self.lam0[keep] = x[:len(keep)]
        self.wrenches = x[len(keep):]
        self.tau0 = -(tau + A @ x)            # round-off only
        ks = [np.max(b.spec.k_translational) for b in cp.bushings] + \
            [f.stiffness() for f in cp.springs]
        self.k_max = max(ks)

    def residual(self, q, lam, load):
        cp, cl = self.cp, self.closure
        cl.set_positions(q)
        r, J = cl.evaluate()
        R1 = cp.internal_forces(q) + self.tau0 + cp.load_forces(q, self.case, load) \
            + J.T @ (lam + self.lam0) + cp.bushing_jacobians(q).T @ self.wrenches
        if self.wheel_load:
            R1 = R1 + cp.wheel_centre_jacobian(q)[2] * self.wheel_load
        return R1, r - self.r_ref, J

    def _stiffness(self, q, lam, load, h=1e-7):
        cl = self.closure
        K = np.empty((self.nv, self.nv))
        for i in range(self.nv):
            e = np.zeros(self.nv)
            e[i] = h
            Rp = self.residual(cl.step(q, e), lam, load)[0]
            Rm = self.residual(cl.step(q, -e), lam, load)[0]
            K[:, i] = (Rp - Rm) / (2 * h)
        return K

    def _kkt(self, q, lam, load):
        """The KKT matrix with the constraint rows and multipliers scaled by
        the largest stiffness, so that its singular values are of one
        magnitude (a free passive spin stays a zero singular value)."""
        K = self._stiffness(q, lam, load)
        R1, R2, J = self.residual(q, lam, load)
        s = self.k_max
        A = np.block([[K, s * J.T], [s * J, np.zeros((self.n_rows, self.n_rows))]])
        return A, R1, s * R2

    def _step(self, A, b):
        x = np.linalg.lstsq(A, b, rcond=1e-12)[0]
        x[self.nv:] *= self.k_max                 # back to multipliers
        return x

    def solve(self, load, q, lam):
        # force tolerance: relative to the load, floored by what the stiffest
        # element resolves at 1e-13 m of position round-off
        tol = self.tolerance * max(1.0, abs(load)) + 1e-13 * self.k_max
        for it in range(self.max_iterations):
            A, R1, R2 = self._kkt(q, lam, load)
            if np.max(np.abs(R1)) < tol and np.max(np.abs(R2)) < 1e-12 * self.k_max:
                return q, lam, it
            x = self._step(A, -np.concatenate([R1, R2]))
            q = self.closure.step(q, x[:self.nv])
            lam = lam + x[self.nv:]
        R1, R2, _ = self.residual(q, lam, load)
        raise AssemblyError(f"{self.cp.spec.name}: the static equilibrium under {load:g} "
                            f"({self.case}) did not converge in {self.max_iterations} "
                            f"iterations (force residual {np.max(np.abs(R1)):.2e}, "
                            f"constraint residual {np.max(np.abs(R2)):.2e} m)")

    def tangent(self, q, lam, load):
        """dv/dload at the equilibrium (q, lam) under ``load``."""
        A, _, _ = self._kkt(q, lam, load)
        rhs = np.concatenate([-self.cp.load_forces(q, self.case, 1.0), np.zeros(self.n_rows)])
        return self._step(A, rhs)[:self.nv]

    def load_displacement(self, q):
        """Displacement of the load's point along its direction [m] (or the
        carrier rotation about it [rad]) from the reference."""
        point, direction, kind, _ = LOAD_CASES[self.case]
        cp = self.cp
        _, _, X = cp.carrier(q)
        _, _, X0 = cp.carrier(cp.q_ref)
        u = np.asarray(direction)
        if kind == "moment":
            R = X[:3, :3] @ X0[:3, :3].T
            aa = RotationMatrix(R).ToAngleAxis()
            return aa.axis() @ u * aa.angle()
        p = cp.p_GC if point == "C" else cp.p_GW
        return (X[:3, :3] @ p + X[:3, 3] - (X0[:3, :3] @ p + X0[:3, 3])) @ u


def _Rates(cp, q, dq, sigma, eps=1e-3):
    """d(toe, camber, W_x, W_y, W_z)/dload along the tangent dq [per N]
    (central difference of the pose functions over +-eps N)."""
    cp.plant.SetPositions(cp.context, q)
    qdot = cp.plant.MapVelocityToQDot(cp.context, dq)
    vals = []
    for s in (eps, -eps):
        W, a, _ = cp.carrier(q + s * qdot)
        vals.append(np.array([km.toe(a, sigma), km.camber(a), *W]))
    cp.plant.SetPositions(cp.context, q)
    return (vals[0] - vals[1]) / (2 * eps)


def _BushingReport(cp):
    """Per bushing at the context's pose: per-axis vectors in its frame."""
    out = {}
    for b in cp.bushings:
        d, th = b.deflection(cp.plant, cp.context)
        out[b.spec.name] = {"deflection_mm": d * 1e3, "rotation_deg": th * _DEG,
                            "force_N": b.spec.k_translational * d,
                            "moment_Nm": b.spec.k_rotational * th}
    return out


# -- building the compliant topology -------------------------------------------
def _ReferencePose(model, travel):
    """Rigid q, every body's world pose (4x4) and the static wheel load [N]
    (sum of F_s MR) at the wheel travel [m]."""
    from drake_susp.kinematics.sweep import RunKinematicSweep   # same package
    res = RunKinematicSweep(model, np.array([travel]), poses=False)
    q = res.q[0]
    wheel_load = float(res.columns.get("wheel_load_N", [0.0])[0])
    plant = model.plant
    ctx = plant.CreateDefaultContext()
    plant.SetPositions(ctx, q)
    from pydrake.multibody.tree import BodyIndex
    X = {}
    for i in range(plant.num_bodies()):
        b = plant.get_body(BodyIndex(i))
        X[b.name()] = plant.EvalBodyPoseInWorld(ctx, b).GetAsMatrix4()
    return q, X, wheel_load


def _ReleaseJoints(topo, spec, bushings):
    """Edit ``topo`` in place: floating joints for links with a chassis-end
    bushing (balls at their rigid chassis points), guided-end balls removed
    where a bushing replaces them.  Returns (freed link names, balls)."""
    links = {l.name: l for l in spec.links}
    freed = set()
    balls = list(topo.balls)
    for b in bushings:
        link = links[b.link]
        if b.point in link.guided:
            balls = [c for c in balls if c.link != link.name]
        else:
            freed.add(link.name)
    at_chassis = {(b.link, b.point) for b in bushings}
    for name in freed:
        link = links[name]
        j = next(j for j in topo.joints if j.child == name)
        parent = j.parent
        X_P0 = next(bd.X_WB0 for bd in topo.bodies if bd.name == parent) \
            if parent != "world" else np.eye(4)
        X_WL = topo.body(name).X_WB0
        topo.joints[topo.joints.index(j)] = JointDef(
            f"{name}_floating", "rpy_floating", parent, name,
            np.linalg.inv(X_P0) @ X_WL, np.eye(4))
        body = topo.body(name)
        for point in link.chassis:
            if (name, point) not in at_chassis:
                balls.append(BallDef(f"{name}_{point}_ball", name, name,
                                     body.points[point].copy(), parent,
                                     (np.linalg.inv(X_P0) @ np.append(spec.point(point), 1))[:3]))
    return freed, balls


def _PointAtReference(topo, body, point, X_ref):
    p = topo.body(body).points[point]
    return X_ref[body][:3, :3] @ p + X_ref[body][:3, 3]


def _SpringLength(s, topo, X_ref):
    pA = X_ref[s.body_A][:3, :3] @ s.p_AP + X_ref[s.body_A][:3, 3]
    pB = X_ref[s.body_B][:3, :3] @ s.p_BQ + X_ref[s.body_B][:3, 3]
    return float(np.linalg.norm(pB - pA))


def _CopyPose(model, q_rigid, plant, ctx, topo, freed, X_ref):
    """Compliant-plant positions at the reference: joints shared with the
    rigid plant copied, the released links' floating joints set from their
    poses."""
    rigid, rctx = model.plant, model.plant.CreateDefaultContext()
    rigid.SetPositions(rctx, q_rigid)
    from pydrake.multibody.tree import JointIndex
    for i in range(plant.num_joints()):
        j = plant.get_joint(JointIndex(i))
        if j.num_positions() == 0:
            continue
        if j.child_body().name() in freed:
            X_WP = X_ref.get(j.parent_body().name(), np.eye(4))
            X_WF = X_WP @ j.frame_on_parent().GetFixedPoseInBodyFrame().GetAsMatrix4()
            X_FM = np.linalg.inv(X_WF) @ X_ref[j.child_body().name()]
            j.SetPose(ctx, RigidTransform(X_FM))
        else:
            jr = rigid.GetJointByName(j.name())
            values = q_rigid[jr.position_start():jr.position_start() + jr.num_positions()]
            plant.SetPositions(ctx, _Merge(plant.GetPositions(ctx), j, values))
    return plant.GetPositions(ctx).copy()


def _Merge(q, joint, values):
    q = q.copy()
    q[joint.position_start():joint.position_start() + joint.num_positions()] = values
    return q
