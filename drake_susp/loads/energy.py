"""Independent routes to the road force: Fallah's work-energy method
(eqs. 13-17) and virtual work in the quasi-static limit.

Work-energy: the road force F_R is the only external force that does work
on the moving bodies (ideal joints and constraints do none; the chassis is
fixed), so

    F_R z_r' = dE/dt + dU/dt - W_nc

with E the kinetic energy, U the potential energy (gravity, the spring and
the top-mount torsional spring), W_nc the power of the non-conservative
elements (the damper; Fallah's W_C0 is the power of the resisting torque,
which here is conservative and sits in U) and z_r' the vertical velocity
of the carrier's material point where F_R acts.  E, U and W_nc come from
Drake's ``CalcKineticEnergy``, ``CalcPotentialEnergy`` and
``CalcNonConservativePower``; their time derivatives from a five-point
central difference on the sampled motion (interior samples only).

Virtual work (v = 0): F_R = dU/dz_r, from U at static poses around each
travel (five-point stencil) and the material point's dz_r/ds from the
motion tangent.
"""

import numpy as np
from pydrake.multibody.tree import JacobianWrtVariable

from drake_susp.core.errors import UsageError
from drake_susp.kinematics.motion import RunMotionAnalysis
from drake_susp.loads import wrenches as wr

__all__ = ["work_energy_road_force", "virtual_work_road_force", "five_point_derivative"]


def five_point_derivative(f, h):
    """df/dx of uniformly sampled ``f`` (N, ...) with step ``h``; the two
    samples at each end are nan (fourth-order central stencil)."""
    f = np.asarray(f, float)
    d = np.full_like(f, np.nan)
    d[2:-2] = (f[:-4] - 8 * f[1:-3] + 8 * f[3:-1] - f[4:]) / (12 * h)
    return d


def _energies(model, q, v, points, dampers=True):
    """E (Drake's ``CalcKineticEnergy``), U (gravity and spring-dampers'
    springs) [J], W_nc [W] (dampers, -c l'^2, and roll-pitch-yaw bushings,
    torque . angular velocity: Fallah's W_C0), and the vertical velocity
    [m/s] of the guided body's material points ``points`` (N, nw, 3)."""
    plant, ctx = model.plant, model.CreateContext()
    table = wr.BodyTable.of(plant)
    lines, bushings = wr.line_forces(plant), wr.bushing_wrenches(plant)
    bodies = wr.sample_bodies(plant)
    body = plant.GetBodyByName(model.guided)
    world = plant.world_frame()
    N = len(q)
    E, U, P = np.empty(N), np.zeros(N), np.zeros(N)
    zr = np.empty((N, points.shape[1]))
    g = table.gravity
    for n in range(N):
        plant.SetPositions(ctx, q[n])
        plant.SetVelocities(ctx, v[n])
        E[n] = plant.CalcKineticEnergy(ctx)
        for i in range(1, len(bodies)):
            X = plant.EvalBodyPoseInWorld(ctx, bodies[i])
            U[n] -= table.mass[i] * g @ X.multiply(table.com_B[i])
        for line in lines:
            e = line["element"]
            pP = plant.EvalBodyPoseInWorld(ctx, e.bodyA()).multiply(line["p_AP"])
            pQ = plant.EvalBodyPoseInWorld(ctx, e.bodyB()).multiply(line["p_BQ"])
            vP = plant.EvalBodySpatialVelocityInWorld(ctx, e.bodyA())
            vQ = plant.EvalBodySpatialVelocityInWorld(ctx, e.bodyB())
            u = (pQ - pP) / np.linalg.norm(pQ - pP)
            rate = u @ (vQ.Shift(pQ - plant.EvalBodyPoseInWorld(ctx, e.bodyB()).translation())
                        .translational()
                        - vP.Shift(pP - plant.EvalBodyPoseInWorld(ctx, e.bodyA()).translation())
                        .translational())
            U[n] += 0.5 * line["stiffness"] * (np.linalg.norm(pQ - pP) - line["free_length"]) ** 2
            if dampers:
                P[n] -= line["damping"] * rate ** 2
        for e in bushings:
            for F, frame in ((e.CalcBushingSpatialForceOnFrameC(ctx), e.frameC()),
                             (e.CalcBushingSpatialForceOnFrameA(ctx), e.frameA())):
                V = frame.CalcSpatialVelocityInWorld(ctx)
                P[n] += F.dot(V)
        X = plant.EvalBodyPoseInWorld(ctx, body).inverse()
        p_B = np.array([X.multiply(p) for p in points[n]]).T
        J = plant.CalcJacobianTranslationalVelocity(ctx, JacobianWrtVariable.kV,
                                                    body.body_frame(), p_B, world, world)
        zr[n] = (J @ v[n]).reshape(-1, 3)[:, 2]
    plant.SetVelocities(ctx, np.zeros(plant.num_velocities()))
    return E, U, P, zr


def work_energy_road_force(model, motion, result):
    """Fallah's road force F_R = (dE/dt + dU/dt - W_nc)/z_r' along
    ``motion`` (uniform time steps), at the drive points of ``result`` (a
    JointLoadsResult of the same motion; one wheel).  Returns a dict of (N,)
    arrays: ``F_R_N`` (nan at the two end samples at each side), ``power_W``
    = dE/dt + dU/dt - W_nc, ``dE_dt_W``, ``dU_dt_W``, ``W_nc_W``,
    ``z_r_rate_mps``."""
    t = np.asarray(motion.t_s, float)
    h = np.diff(t)
    if len(t) < 5 or np.ptp(h) > 1e-9 * max(h.mean(), 1e-300):
        raise UsageError("the work-energy road force needs at least 5 uniform time steps")
    if result.drive_point_m.shape[1] != 1:
        raise UsageError("the work-energy road force takes one driven wheel")
    E, U, P, zr = _energies(model, motion.q, motion.v, result.drive_point_m)
    dE, dU = five_point_derivative(E, h.mean()), five_point_derivative(U, h.mean())
    power = dE + dU - P
    return {"F_R_N": power / zr[:, 0], "power_W": power, "dE_dt_W": dE, "dU_dt_W": dU,
            "W_nc_W": P, "z_r_rate_mps": zr[:, 0]}


def virtual_work_road_force(model, travel, step=1e-3, drive_points=None, mode="parallel"):
    """Quasi-static road force F_R = dU/dz_r [N] at each wheel travel in
    ``travel`` [m]: U from static poses at travel +- step, +- 2 step; dz_r/ds
    of the material point at ``drive_points`` (N, 1, 3) [world] from the
    motion tangent (z' = 1).  Returns (F_R (N,), dU_ds (N,), dzr_ds (N,))."""
    travel = np.asarray(travel, float)
    offsets = np.array([-2, -1, 1, 2]) * step
    s = (travel[:, None] + offsets[None, :]).ravel()
    zeros = np.zeros_like(s)
    static = RunMotionAnalysis(model, s, s, zeros, zeros, mode=mode)
    _, U, _, _ = _energies(model, static.q, static.v,
                           np.zeros((len(s), 1, 3)))
    U = U.reshape(len(travel), 4)
    dU = (U[:, 0] - 8 * U[:, 1] + 8 * U[:, 2] - U[:, 3]) / (12 * step)
    ones = np.ones_like(travel)
    tangent = RunMotionAnalysis(model, travel, travel, ones, np.zeros_like(travel), mode=mode)
    # the bushing power per unit travel rate (dampers do none at the tangent's
    # v: their power is quadratic in v and v is per unit travel rate, so it is
    # excluded by taking the linear part: the bushing term only)
    _, _, W, dzr = _energies(model, tangent.q, tangent.v, drive_points, dampers=False)
    return (dU - W) / dzr[:, 0], dU, dzr[:, 0]
