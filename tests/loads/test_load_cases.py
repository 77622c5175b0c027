"""Static load cases: an independent truss solution of the five-link, the
spring force by virtual work (motion ratio), chassis balance, symmetry."""

import numpy as np
import pytest
from pydrake.multibody.tree import JacobianWrtVariable

from drake_susp.core.errors import SuspensionDataError
from drake_susp.kinematics.assembly import AssembleModel
from drake_susp.kinematics.motion import RunMotionAnalysis
from drake_susp.kinematics.sweep import RunKinematicSweep
from drake_susp.loads.cases import G0, ComputeLoadCases
from drake_susp.suspension.model import MakeSuspensionModel

KV = JacobianWrtVariable.kV


def _weightless(name):
    model = MakeSuspensionModel(name)
    model.plant.mutable_gravity_field().set_gravity_vector([0.0, 0.0, 0.0])
    return model


def _cross_matrix(r):
    return np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])


def test_five_link_rods_as_an_independent_truss():
    """Pure vertical load, no weight: four plain rods are two-force members;
    the trailing link also carries the spring.  Solve the 9 equilibrium
    equations (carrier: 6; trailing link, moments about its chassis end:
    3) for the 4 rod forces, the trailing-link ball force (3), the spring
    tension and the universal joint's torsion, from the geometry alone."""
    model = _weightless("five_link")
    res = ComputeLoadCases(model, {"pure": (0.0, 0.0, 1.0)})
    L = res.loads
    plant, ctx = model.plant, model.CreateContext()
    q0, _ = AssembleModel(model)
    plant.SetPositions(ctx, q0)
    F = res.contact_force_N[0, 0]
    C = L.drive_point_m[0, 0]
    plain = ["upper_front_rod", "upper_back_rod", "lateral_link", "tierod"]
    pos = lambda body, p: plant.EvalBodyPoseInWorld(ctx, plant.GetBodyByName(body)).multiply(p)
    ball = {b.link: b for b in model.balls}
    A = np.zeros((9, 9))
    b = np.zeros(9)
    for k, name in enumerate(plain):
        P = pos(name, np.zeros(3))                  # chassis end (rod frame origin)
        Q = pos(name, ball[name].p_AP)
        u = (Q - P) / np.linalg.norm(Q - P)
        A[:3, k] = -u                               # tension f pulls the carrier to P
        A[3:6, k] = np.cross(Q, -u)
    tl = "trailing_link"
    O = pos(tl, np.zeros(3))
    Qt = pos(tl, ball[tl].p_AP)
    A[:3, 4:7] = np.eye(3)                          # T: force of the link on the carrier
    A[3:6, 4:7] = _cross_matrix(Qt)
    b[:3] = -F
    b[3:6] = -np.cross(C, F)
    spring = next(s for s in model.springs if s.name == "spring")
    H, S = spring.p_AP, pos(tl, spring.p_BQ)
    us = (S - H) / np.linalg.norm(S - H)
    A[6:9, 4:7] = -_cross_matrix(Qt - O)            # -T on the link at Qt
    A[6:9, 7] = np.cross(S - O, -us)                 # tension s pulls S towards H
    j = plant.GetJointByName(f"{tl}_universal")
    Rf = j.frame_on_parent().CalcPoseInWorld(ctx).rotation().matrix()
    Rm = j.frame_on_child().CalcPoseInWorld(ctx).rotation().matrix()
    e = np.cross(Rf[:, 0], Rm[:, 1])
    A[6:9, 8] = e / np.linalg.norm(e)                # the universal's torsion
    x = np.linalg.solve(A, b)
    axial = [res.links[n]["axial_N"][0] for n in plain]
    scale = np.linalg.norm(F)
    assert np.allclose(axial, x[:4], atol=1e-9 * scale)
    assert np.allclose(L.reactions[f"{tl}_ball"].F_W[0], x[4:7], atol=1e-9 * scale)
    assert np.isclose(res.support_tension_N["spring"][0], x[7], atol=1e-9 * scale)
    # the rods' axial forces, projected, with the trailing link's force reproduce the load
    resid = sum(-a * res.links[n]["direction"][0] for a, n in zip(axial, plain)) \
        + L.reactions[f"{tl}_ball"].F_W[0] + F
    assert np.linalg.norm(resid) < 1e-9 * scale
    for n in plain:
        assert res.links[n]["shear_N"][0] < 1e-9 * scale


@pytest.mark.parametrize("name", ["macpherson_405", "five_link", "double_wishbone"])
def test_vertical_spring_force_by_virtual_work(name):
    """No weight, vertical load F at the contact patch: the spring tension is
    T = F dz_C/ds / (dl/ds), with dl/ds the kinematic sweep's motion ratio."""
    model = _weightless(name)
    res = ComputeLoadCases(model, {"pure": (0.0, 0.0, 1.0)})
    mr = RunKinematicSweep(MakeSuspensionModel(name), [0.0], poses=False) \
        .columns["spring_motion_ratio"][0]
    tangent = RunMotionAnalysis(model, [0.0], [0.0], [1.0], [0.0])
    plant, ctx = model.plant, model.CreateContext()
    plant.SetPositions(ctx, tangent.q[0])
    body = plant.GetBodyByName(model.guided)
    p_B = plant.EvalBodyPoseInWorld(ctx, body).inverse().multiply(res.loads.drive_point_m[0, 0])
    Jz = plant.CalcJacobianTranslationalVelocity(ctx, KV, body.body_frame(), p_B,
                                                 plant.world_frame(), plant.world_frame())[2]
    F = res.contact_force_N[0, 0, 2]
    assert np.isclose(res.support_tension_N["spring"][0], F * (Jz @ tangent.v[0]) / mr,
                      rtol=1e-6)


@pytest.mark.parametrize("name", ["macpherson_405", "five_link", "axle_2s1c",
                                  "double_wishbone"])
def test_chassis_carries_the_wheel_loads_and_the_weights(name):
    model = MakeSuspensionModel(name)
    res = ComputeLoadCases(model)
    table = res.loads.table
    weight = table.mass[2:].sum() * table.gravity          # moving bodies
    for n, case in enumerate(res.cases):
        total = res.contact_force_N[n].sum(axis=0) + weight
        assert np.allclose(res.loads.chassis.F_W[n], total, atol=1e-9 * np.abs(total).max())
    m = model.spec.extra["load_cases"]["corner_mass_kg"]
    assert np.allclose(res.contact_force_N[:, :, 2], m * G0)
    assert res.cases == ["vertical", "cornering", "braking"]


def test_double_wishbone_arms_by_independent_statics():
    """No weight, a general load at the contact patch.  From the geometry
    alone: the upright (6 equations) and each arm's moment about its hinge
    line (2) give the two ball forces (3 + 3), the tie-rod axial force and
    the spring tension.  The hinge reactions then balance the ball forces."""
    model = _weightless("double_wishbone")
    res = ComputeLoadCases(model, {"mixed": (-0.5, 0.7, 1.0)})
    L = res.loads
    plant, ctx = model.plant, model.CreateContext()
    q0, _ = AssembleModel(model)
    plant.SetPositions(ctx, q0)
    F, C = res.contact_force_N[0, 0], L.drive_point_m[0, 0]
    pos = lambda body, p: plant.EvalBodyPoseInWorld(ctx, plant.GetBodyByName(body)).multiply(p)
    ball = {b.link: b for b in model.balls}
    spec = model.spec
    A, b = np.zeros((8, 8)), np.zeros(8)
    for k, arm in enumerate(["upper_control_arm", "lower_control_arm"]):
        Q = pos(arm, ball[arm].p_AP)                 # ball centre
        A[:3, 3 * k:3 * k + 3] = np.eye(3)           # force of the arm on the upright
        A[3:6, 3 * k:3 * k + 3] = _cross_matrix(Q)
        link = next(l for l in spec.links if l.name == arm)
        H0, H1 = (spec.point(p) for p in link.chassis)
        e = (H1 - H0) / np.linalg.norm(H1 - H0)
        A[6 + k, 3 * k:3 * k + 3] = np.cross(Q - H0, e)    # e . ((Q - H0) x (-f))
    P, Q = pos("tierod", np.zeros(3)), pos("tierod", ball["tierod"].p_AP)
    u = (Q - P) / np.linalg.norm(Q - P)
    A[:3, 6], A[3:6, 6] = -u, np.cross(Q, -u)        # tension pulls the upright to P
    spring = next(s for s in model.springs if s.name == "spring")
    Hs, S = spring.p_AP, pos("lower_control_arm", spring.p_BQ)
    us = (S - Hs) / np.linalg.norm(S - Hs)
    H0, H1 = (spec.point(p) for p in spec.links[1].chassis)
    e = (H1 - H0) / np.linalg.norm(H1 - H0)
    A[7, 7] = e @ np.cross(S - H0, -us)              # tension pulls S towards Hs
    b[:3], b[3:6] = -F, -np.cross(C, F)
    x = np.linalg.solve(A, b)
    scale = np.linalg.norm(F)
    for k, arm in enumerate(["upper_control_arm", "lower_control_arm"]):
        assert np.allclose(L.reactions[f"{arm}_ball"].F_W[0], x[3 * k:3 * k + 3],
                           atol=1e-9 * scale), arm
    assert np.isclose(res.links["tierod"]["axial_N"][0], x[6], atol=1e-9 * scale)
    assert np.isclose(res.support_tension_N["spring"][0], x[7], atol=1e-9 * scale)
    # the weightless upper arm: its hinge force balances the ball force on it (-x)
    h = res.links["upper_control_arm"]
    assert np.allclose(h["hinge_F_N"][0], x[:3], atol=1e-9 * scale)


def test_axle_vertical_case_is_symmetric():
    res = ComputeLoadCases(MakeSuspensionModel("axle_2s1c"), ["vertical"])
    T = res.support_tension_N
    assert np.isclose(T["spring_left"][0], T["spring_right"][0], rtol=1e-9)
    bl, br = res.links["bar_left"]["axial_N"][0], res.links["bar_right"]["axial_N"][0]
    assert np.isclose(bl, br, rtol=1e-9)
    assert abs(res.links["triangular_arm"]["ball_F_N"][0, 1]) < 1e-9 * abs(T["spring_left"][0])


def test_missing_load_case_data_is_reported(tmp_path):
    from drake_susp.suspension.loader import resolve_model_path
    text = resolve_model_path("five_link").read_text().split("load_cases:")[0]
    path = tmp_path / "no_cases.yaml"
    path.write_text(text)
    with pytest.raises(SuspensionDataError, match="load_cases"):
        ComputeLoadCases(MakeSuspensionModel(str(path)))
