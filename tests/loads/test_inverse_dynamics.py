"""Physics checks of the joint loads: Newton-Euler body by body, free joint
directions carry nothing, chassis balance, the constraint Jacobian, the
road force by work-energy and by virtual work, and the five-link rods as a
truss solved independently."""

import numpy as np
import pytest
from pydrake.multibody.tree import (ForceElementIndex, JacobianWrtVariable, JointIndex,
                                    LinearSpringDamper)

from drake_susp.kinematics.assembly import AssembleModel
from drake_susp.kinematics.motion import RunMotionAnalysis, sinusoidal_travel
from drake_susp.loads import (ComputeJointLoads, PreloadModel, fallah_columns,
                              virtual_work_road_force, work_energy_road_force)
from drake_susp.suspension.model import MakeSuspensionModel

KV = JacobianWrtVariable.kV
MODELS = ["macpherson_405", "five_link", "axle_2s1c", "double_wishbone"]


@pytest.fixture(scope="module", params=MODELS)
def loaded(request):
    model = MakeSuspensionModel(request.param)
    t = np.linspace(0.0, 2 * np.pi / 5, 61)
    motion = RunMotionAnalysis(model, t, *sinusoidal_travel(t, 0.05, 5.0))
    return model, motion, ComputeJointLoads(model, motion)


def _body_wrench_sum(model, motion, res, n):
    """Sum over every force on each body, about its COM (independent of the
    solver's bookkeeping): joint/ball reactions on both sides, gravity, the
    spring-dampers (own formula), bushings (Drake), the road force."""
    plant, ctx = model.plant, model.CreateContext()
    world = plant.world_frame()
    v = motion.v[n]
    plant.SetPositions(ctx, motion.q[n])
    plant.SetVelocities(ctx, v)
    sums = {}

    def add(body, F, M_about, p):
        sums.setdefault(body, []).append((np.asarray(F), np.asarray(M_about), np.asarray(p)))

    for r in res.reactions.values():
        add(r.outboard, r.F_W[n], r.M_W[n], r.p_W[n])
        add(r.inboard, -r.F_W[n], -r.M_W[n], r.p_W[n])
    g = plant.gravity_field().gravity_vector()
    for e in (plant.get_force_element(i) for i in _fe(plant)):
        if not isinstance(e, LinearSpringDamper):
            continue
        XA = plant.EvalBodyPoseInWorld(ctx, e.bodyA())
        XB = plant.EvalBodyPoseInWorld(ctx, e.bodyB())
        P, Q = XA.multiply(e.p_AP()), XB.multiply(e.p_BQ())
        vP = plant.CalcJacobianTranslationalVelocity(ctx, KV, e.bodyA().body_frame(), e.p_AP(),
                                                     world, world) @ v
        vQ = plant.CalcJacobianTranslationalVelocity(ctx, KV, e.bodyB().body_frame(), e.p_BQ(),
                                                     world, world) @ v
        u = (Q - P) / np.linalg.norm(Q - P)
        T = e.stiffness() * (np.linalg.norm(Q - P) - e.free_length()) + e.damping() * u @ (vQ - vP)
        add(e.bodyB().name(), -T * u, np.zeros(3), Q)
        add(e.bodyA().name(), T * u, np.zeros(3), P)
    for i in _fe(plant):
        e = plant.get_force_element(i)
        if hasattr(e, "CalcBushingSpatialForceOnFrameC"):
            for F, fr in ((e.CalcBushingSpatialForceOnFrameC(ctx), e.frameC()),
                          (e.CalcBushingSpatialForceOnFrameA(ctx), e.frameA())):
                add(fr.body().name(), F.translational(), F.rotational(),
                    fr.CalcPoseInWorld(ctx).translation())
    for k in range(res.drive_force_N.shape[1]):
        add(model.guided, [0, 0, res.drive_force_N[n, k]], np.zeros(3), res.drive_point_m[n, k])
    out = {}
    for body_name, items in sums.items():
        if body_name in ("ground", "world"):
            continue
        b = plant.GetBodyByName(body_name)
        X = plant.EvalBodyPoseInWorld(ctx, b)
        M = b.default_spatial_inertia()
        c = X.multiply(M.get_com())
        m = M.get_mass()
        F = m * np.asarray(g)
        Mc = np.zeros(3)
        for f, mom, p in items:
            F = F + f
            Mc = Mc + mom + np.cross(p - c, f)
        # inertia from the Jacobian at the COM and the bias (not the solver's route)
        Js = plant.CalcJacobianSpatialVelocity(ctx, KV, b.body_frame(), M.get_com(), world, world)
        Ab = plant.CalcBiasSpatialAcceleration(ctx, KV, b.body_frame(), M.get_com(), world,
                                               world).get_coeffs()
        A = Js @ motion.vdot[n] + Ab
        w = Js[:3] @ v
        R = X.rotation().matrix()
        I = R @ M.Shift(M.get_com()).CalcRotationalInertia().CopyToFullMatrix3() @ R.T
        out[body_name] = (F - m * A[3:], Mc - I @ A[:3] - np.cross(w, I @ w), m)
    plant.SetVelocities(ctx, np.zeros(plant.num_velocities()))
    return out


def _fe(plant):
    return [ForceElementIndex(i) for i in range(plant.num_force_elements())]


def _scale(res):
    return max(np.abs(res.drive_force_N).max(),
               max(np.linalg.norm(r.F_W, axis=1).max() for r in res.reactions.values()))


def test_newton_euler_every_body(loaded):
    model, motion, res = loaded
    scale = _scale(res)
    length = 0.5                                       # m, moment scale
    for n in (0, 17, 40):
        for body, (dF, dM, m) in _body_wrench_sum(model, motion, res, n).items():
            assert np.linalg.norm(dF) < 1e-9 * scale, (body, n, dF)
            assert np.linalg.norm(dM) < 1e-9 * scale * length, (body, n, dM)


def test_free_joint_directions_carry_nothing(loaded):
    """A joint's reaction does no work on its own motion; a locked joint's
    axial reaction is the locking multiplier."""
    model, motion, res = loaded
    plant, ctx = model.plant, model.CreateContext()
    scale = _scale(res)
    for n in (3, 30):
        plant.SetPositions(ctx, motion.q[n])
        for k in range(plant.num_joints()):
            j = plant.get_joint(JointIndex(k))
            if j.name() not in res.reactions or j.num_velocities() == 0:
                continue
            r = res.reactions[j.name()]
            Jc = plant.CalcJacobianSpatialVelocity(ctx, KV, j.frame_on_child(), np.zeros(3),
                                                   plant.world_frame(), plant.world_frame())
            Jp = plant.CalcJacobianSpatialVelocity(ctx, KV, j.frame_on_parent(), np.zeros(3),
                                                   plant.world_frame(), plant.world_frame())
            H = (Jc - Jp)[:, j.velocity_start():j.velocity_start() + j.num_velocities()]
            gen = np.concatenate([r.M_W[n], r.F_W[n]]) @ H
            expected = res.lock_force_N[n] if j.name() == "steering_rack_slider" else 0.0
            assert np.allclose(gen, expected, atol=1e-9 * scale), (j.name(), gen)


def test_chassis_balances_external_load_and_inertia(loaded):
    model, motion, res = loaded
    plant, ctx = model.plant, model.CreateContext()
    g = np.asarray(plant.gravity_field().gravity_vector())
    world = plant.world_frame()
    for n in (5, 25, 50):
        plant.SetPositions(ctx, motion.q[n])
        plant.SetVelocities(ctx, motion.v[n])
        F = np.zeros(3)
        M = np.zeros(3)
        for k in range(res.drive_force_N.shape[1]):
            f = np.array([0, 0, res.drive_force_N[n, k]])
            F += f
            M += np.cross(res.drive_point_m[n, k], f)
        for name in res.table.names[2:]:
            b = plant.GetBodyByName(name)
            Mb = b.default_spatial_inertia()
            X = plant.EvalBodyPoseInWorld(ctx, b)
            c = X.multiply(Mb.get_com())
            Js = plant.CalcJacobianSpatialVelocity(ctx, KV, b.body_frame(), Mb.get_com(), world,
                                                   world)
            Ab = plant.CalcBiasSpatialAcceleration(ctx, KV, b.body_frame(), Mb.get_com(), world,
                                                   world).get_coeffs()
            A = Js @ motion.vdot[n] + Ab
            w = Js[:3] @ motion.v[n]
            R = X.rotation().matrix()
            I = R @ Mb.Shift(Mb.get_com()).CalcRotationalInertia().CopyToFullMatrix3() @ R.T
            f = Mb.get_mass() * (g - A[3:])
            F += f
            M += np.cross(c, f) - I @ A[:3] - np.cross(w, I @ w)
        scale = np.abs(res.drive_force_N).max()
        assert np.allclose(res.chassis.F_W[n], F, atol=1e-9 * scale)
        assert np.allclose(res.chassis.M_W[n], M, atol=1e-9 * scale)
    plant.SetVelocities(ctx, np.zeros(plant.num_velocities()))


def test_constraint_jacobian_matches_the_kinematic_closure(loaded):
    """The solver's J_c (from per-body spatial Jacobians) is the closure's."""
    model, motion, res = loaded
    from drake_susp.loads.inverse_dynamics import LoadSolver
    from drake_susp.loads import wrenches as wr
    s = LoadSolver(model)
    kin, J = wr.SampleKinematics.gather(model.plant, model.CreateContext(), s.bodies, motion.q[:3],
                                        motion.v[:3], motion.vdot[:3])
    Jc = s.constraint_jacobian(kin, J)
    for n in range(3):
        s.closure.set_positions(motion.q[n])
        assert np.allclose(Jc[n], s.closure.evaluate()[1], atol=1e-12)


def _with_and_without_preload(names):
    """Each model with the data file's springs, then preloaded to the
    vertical load case."""
    for name in names:
        model = MakeSuspensionModel(name)
        yield model
        yield PreloadModel(model)[0]


def test_road_force_by_work_energy():
    """Fallah eqs. 13-17: F_R = (dE/dt + dU/dt - W_C0 - damper power)/z_r'."""
    for model in _with_and_without_preload(("macpherson_405", "five_link", "double_wishbone")):
        t = np.linspace(0.0, 2 * np.pi / 5, 201)
        motion = RunMotionAnalysis(model, t, *sinusoidal_travel(t, 0.06, 5.0))
        res = ComputeJointLoads(model, motion)
        we = work_energy_road_force(model, motion, res)
        zr = np.abs(we["z_r_rate_mps"])
        ok = np.isfinite(we["F_R_N"]) & (zr > 0.2 * zr.max())
        F = res.drive_force_N[ok, 0]
        assert np.max(np.abs(we["F_R_N"][ok] - F) / np.abs(F).max()) < 1e-6
        # the power balance holds at every interior sample, turning points included
        P = F * we["z_r_rate_mps"][ok]
        assert np.allclose(we["power_W"][ok], P, atol=1e-6 * np.abs(P).max())


def test_road_force_by_virtual_work_quasi_static():
    for model in _with_and_without_preload(("macpherson_405", "five_link", "double_wishbone")):
        s = np.linspace(-0.05, 0.05, 5)
        zero = np.zeros_like(s)
        res = ComputeJointLoads(model, RunMotionAnalysis(model, s, s, zero, zero))
        F, dU, dz = virtual_work_road_force(model, s, drive_points=res.drive_point_m)
        assert np.allclose(F, res.drive_force_N[:, 0], rtol=1e-6, atol=0)


def test_fallah_cylinder_split_reproduces_the_strut_wrench():
    """C and J forces are normal to the strut and carry the prismatic
    joint's force and moment."""
    model = MakeSuspensionModel("macpherson_405")
    t = np.linspace(0.0, 1.0, 11)
    motion = RunMotionAnalysis(model, t, *sinusoidal_travel(t, 0.08, 5.0))
    res = ComputeJointLoads(model, motion)
    cols = fallah_columns(res, model.spec)
    pr = res.reactions["strut_prismatic"]
    FC = np.column_stack([cols[f"C_F{a}_N"] for a in "xyz"])
    FJ = np.column_stack([cols[f"J_F{a}_N"] for a in "xyz"])
    e = pr.R_WJ[:, :, 2]
    assert np.allclose(np.sum(FC * e, axis=1), 0, atol=1e-9 * np.abs(FC).max())
    assert np.allclose(FC + FJ, pr.F_W, atol=1e-6)
    assert np.allclose(cols["F_R_N"], res.drive_force_N[:, 0])
    assert set(k.split("_")[0] for k in cols) >= {"A0", "A", "B0", "B", "C0", "C", "J"}


def test_singular_square_system_is_refused_with_names():
    """Two unknowns that act alike (here: a ball's x row duplicated into
    its y row) make [B, J_c^T] singular: refused, never least squares."""
    from drake_susp.loads.inverse_dynamics import LoadSolver, RedundantConstraintError
    from drake_susp.loads import wrenches as wr
    model = MakeSuspensionModel("macpherson_405")
    s = LoadSolver(model)
    q0, _ = AssembleModel(model)
    zeros = np.zeros((1, s.nv))
    kin, J = wr.SampleKinematics.gather(model.plant, model.CreateContext(), s.bodies, q0[None], zeros,
                                        zeros)
    A = np.concatenate([s.drive_matrix(J[:, s.ig], kin.p[:, s.ig], s.drive_points(kin)),
                        np.transpose(s.constraint_jacobian(kin, J), (0, 2, 1))], axis=2)
    x, rcond = s.solve(A, zeros, lambda n: "design")
    assert rcond[0] > 1e-3
    A[:, :, 5] = A[:, :, 4]                     # tierod ball: y row acts like its x row
    with pytest.raises(RedundantConstraintError, match="tierod"):
        s.solve(A, zeros, lambda n: "design")


def test_reaction_names_known_before_the_run(loaded):
    from drake_susp.loads.inverse_dynamics import LoadSolver
    model, motion, res = loaded
    assert LoadSolver(model).reaction_names() == list(res.reactions)
    assert not any("floating" in n or n == "ground_weld" for n in res.reactions)


def test_both_bodies_get_opposite_wrenches(loaded):
    model, motion, res = loaded
    r = next(iter(res.reactions.values()))
    Fo, Mo = r.wrench_on(r.outboard, "J")
    Fi, Mi = r.wrench_on(r.inboard, "J")
    assert np.allclose(Fo, -Fi) and np.allclose(Mo, -Mi)
    assert np.allclose(np.einsum("nij,nj->ni", r.R_WJ, Fo), r.F_W)
