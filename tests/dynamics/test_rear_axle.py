"""Alexandru's rear-axle ride model: statics, DOF, symmetry, energy, bump study."""

import numpy as np
import pytest
from pydrake.multibody.tree import BodyIndex

from drake_susp.dynamics.rear_axle import (CountDegreesOfFreedom, MakeRearAxleDiagram,
                                           RunRearAxle, RunSpringSweep, rear_axle_energy)
from drake_susp.dynamics.quarter_car import motion_basis

G = 9.81


@pytest.fixture(scope="module")
def model():
    return MakeRearAxleDiagram()


def test_static_equilibrium_at_design(model):
    plant = model.plant
    ctx = plant.CreateDefaultContext()
    weight = sum(plant.get_body(BodyIndex(i)).default_mass() for i in
                 range(1, plant.num_bodies())) * G
    assert model.statics_residual_N < 1e-6 * weight
    # Pitch moment about C0 of gravity and the tyre loads (the joint's
    # reaction has none): an independent closed form of the rear load.
    x0 = model.data.spherical_joint[0]
    m_gx = sum(b.default_mass() * G * ((plant.EvalBodyPoseInWorld(ctx, b) @ b.default_com())[0]
                                       - x0)
               for b in (plant.get_body(BodyIndex(i)) for i in range(1, plant.num_bodies())))
    x_c = np.array([(plant.EvalBodyPoseInWorld(ctx, plant.GetBodyByName("axle"))
                     @ np.asarray(w.p_BWo_B))[0] for w in model.wheels])
    assert np.sum(model.tyre_loads_N * (x_c - x0)) == pytest.approx(m_gx, rel=1e-9)
    assert model.tyre_loads_N[0] == pytest.approx(model.tyre_loads_N[1], rel=1e-9)
    c = RunRearAxle(model, 0.5).columns
    assert np.max(np.abs(c["body_z_m"])) < 1e-6 and np.max(np.abs(c["axle_z_m"])) < 1e-6


def test_dof_from_constraint_rank(model):
    # body 3 + axle 2; the seed's 7 adds the two bars' spins, which the
    # universal joints remove; the prescribed posts add none.
    n_v, rank, dof = CountDegreesOfFreedom(model)
    assert (n_v, rank, dof) == (14, 9, 5)


def test_same_bump_under_both_wheels_gives_no_roll():
    m = MakeRearAxleDiagram(road="bump:height_mm=80:length_m=0.5", duration_s=1.2)
    c = RunRearAxle(m, 1.2).columns
    assert np.max(np.abs(c["body_z_m"])) > 1e-3          # the bump moved the body
    assert np.max(np.abs(c["body_roll_rad"])) < 1e-9
    assert np.max(np.abs(c["axle_roll_rad"])) < 1e-9


def test_energy_without_dampers_posts_held(model):
    m = MakeRearAxleDiagram(damper_scale=0.0, tyre_damping_scale=0.0, time_step=5e-4)
    ctx = m.plant.CreateDefaultContext()
    m.plant.SetPositions(ctx, m.q0)
    B = np.linalg.qr(np.random.default_rng(0).standard_normal((5, 5)))[0]
    from scipy.linalg import null_space
    from drake_susp.dynamics.quarter_car import _constraint_jacobian
    N = null_space(_constraint_jacobian(m.plant, ctx, m.balls))
    v0 = 0.05 * (N @ B[:, 0]) / np.max(np.abs(N @ B[:, 0]))
    run = RunRearAxle(m, 5.0, v0=v0)
    E_eq = rear_axle_energy(m, ctx)
    E = np.array([rear_axle_energy(m, _ctx_at(m, x)) for x in run.states.T[::10]]) - E_eq
    n = 100
    assert E[0] > 0
    assert abs(np.mean(E[-n:]) - np.mean(E[:n])) / np.mean(E[:n]) < 0.005
    assert np.max(run.columns["constraint_drift_m"]) < 1e-5


def _ctx_at(m, x):
    ctx = m.plant.CreateDefaultContext()
    m.plant.SetPositionsAndVelocities(ctx, x)
    return ctx


def test_bump_study_trend():
    """The seed's experiment: stiffer springs, harsher body acceleration."""
    sweep = RunSpringSweep((20e3, 50e3), duration_s=1.2)
    (k1, _, m1), (k2, _, m2) = sweep
    assert m2["body_aw_mps2"] > m1["body_aw_mps2"]
    assert m2["body_vdv_mps175"] > m1["body_vdv_mps175"]
    assert m1["max_constraint_drift_m"] < 1e-5
    assert m1["roll_peak_rad"] > 0.005                  # one-sided bump rolls the body


def test_free_decay_matches_drake_linearisation():
    """Dampers and stops off: the five frequencies fitted from a free decay
    (body roll, pitch, yaw; axle heave, roll) equal those of Drake's
    linearisation of the same discrete Diagram within 2 %."""
    from scipy.linalg import null_space
    from drake_susp.dynamics.quarter_car import _constraint_jacobian, fit_free_decay_hz
    from drake_susp.dynamics.rear_axle import LinearizeRearAxle

    m = MakeRearAxleDiagram(damper_scale=0.0, tyre_damping_scale=0.0, with_stops=False)
    f_lin, x_eq = LinearizeRearAxle(m)
    assert f_lin.size == 5
    ctx = m.plant.CreateDefaultContext()
    m.plant.SetPositionsAndVelocities(ctx, x_eq)
    N = null_space(_constraint_jacobian(m.plant, ctx, m.balls))
    v = N @ np.ones(N.shape[1])
    x0 = x_eq.copy()
    x0[m.plant.num_positions():] += 0.02 * v / np.max(np.abs(v))
    run = RunRearAxle(m, 3.0, x0=x0)
    c, t = run.columns, run.t_s
    q = [c[k] for k in ("body_roll_rad", "body_pitch_rad", "body_yaw_rad", "axle_z_m",
                        "axle_roll_rad")]
    fitted = fit_free_decay_hz(t, np.vstack(q + [np.gradient(x, t) for x in q]), n_modes=5)
    np.testing.assert_allclose(fitted, f_lin, rtol=0.02)
    assert np.max(c["constraint_drift_m"]) < 1e-5


def test_bump_animation_html(tmp_path):
    from drake_susp.viz.rig_animation import WriteRearAxleAnimationHtml
    m = MakeRearAxleDiagram(road="bump:height_mm=80:length_m=0.5:side=left:start_m=0.5",
                            duration_s=0.3)
    run = RunRearAxle(m, 0.3)
    path = WriteRearAxleAnimationHtml(m, run, tmp_path / "a.html", title="bump")
    text = path.read_text()
    assert "<title>bump</title>" in text and len(text) > 10000


def test_welded_body_axle_follows_the_kinematic_sweep():
    """Body welded, the left post over the bump: at every sampled instant the
    axle's dependent coordinates (dX_P, dY_P, phi_Y, phi_Z) equal the
    kinematic closure's at the same heave and roll.  Tolerance 0.01 mm /
    0.001 deg: the SAP ball constraints are compliant at the micrometre
    level (the logged drift), far above the closure solver's 1e-12 m."""
    from drake_susp.kinematics.metrics import rpy_from_rotation
    from drake_susp.kinematics.sweep import RunKinematicSweep
    from drake_susp.suspension.model import MakeSuspensionModel

    m = MakeRearAxleDiagram(road="bump:height_mm=80:length_m=0.5:side=left:start_m=0.5",
                            speed_mps=20 / 3.6, duration_s=0.4, body_welded=True,
                            time_step=5e-4)
    run = RunRearAxle(m, 0.4)
    drift = np.max(run.columns["constraint_drift_m"])
    plant = m.plant
    ctx = plant.CreateDefaultContext()
    axle = plant.GetBodyByName("axle")
    plant.SetPositions(ctx, m.q0)
    X0 = plant.EvalBodyPoseInWorld(ctx, axle)
    kin = MakeSuspensionModel("axle_2s1c")
    checked = 0
    for i in range(0, run.t_s.size, 80):
        plant.SetPositionsAndVelocities(ctx, run.states[:, i])
        X = plant.EvalBodyPoseInWorld(ctx, axle)
        d = X.translation() - X0.translation()
        phi_x, phi_y, phi_z = rpy_from_rotation(X.rotation().matrix() @
                                                X0.rotation().matrix().T)
        if abs(d[2]) < 1e-4 and abs(phi_x) < 1e-4:
            continue
        cols = RunKinematicSweep(kin, np.array([phi_x]), mode="roll", heave=d[2],
                                 poses=False).columns
        assert d[0] * 1e3 == pytest.approx(cols["dX_P_mm"][0], abs=0.01)
        assert d[1] * 1e3 == pytest.approx(cols["dY_P_mm"][0], abs=0.01)
        assert np.degrees(phi_y) == pytest.approx(cols["phi_Y_deg"][0], abs=1e-3)
        assert np.degrees(phi_z) == pytest.approx(cols["phi_Z_deg"][0], abs=1e-3)
        checked += 1
    assert checked >= 3 and drift < 1e-5
