"""Inverse-dynamics joint reactions against Drake's own reaction-forces
port (which includes the SAP constraint forces) on a discrete plant driven
by the inverse-dynamics road force (feed-forward, plus a weak PD on the
wheel-centre height against drift)."""

import numpy as np
import pytest
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.plant import ExternallyAppliedSpatialForce
from pydrake.multibody.tree import JointIndex
from pydrake.systems.analysis import Simulator

from drake_susp.kinematics.motion import RunMotionAnalysis, sinusoidal_travel
from drake_susp.loads import ComputeJointLoads
from drake_susp.suspension.model import MakeSuspensionModel


@pytest.mark.parametrize("name", ["macpherson_405", "five_link"])
def test_reactions_match_forward_simulation(name):
    model = MakeSuspensionModel(name)
    plant = model.plant
    dt = plant.time_step()
    t = np.arange(0.0, 1.0 + 1e-9, dt)
    amp, omega = 0.05, 5.0
    motion = RunMotionAnalysis(model, t, *sinusoidal_travel(t, amp, omega))
    res = ComputeJointLoads(model, motion)

    ctx = plant.CreateDefaultContext()
    plant.SetPositions(ctx, motion.q[0])
    plant.SetVelocities(ctx, motion.v[0])
    plant.GetJointByName("steering_rack_slider").Lock(ctx)      # the rack is held
    body = plant.GetBodyByName(model.guided)
    pW_B = model.carrier_points[model.spec.guided.wheels[0].center_point]
    z0 = plant.EvalBodyPoseInWorld(ctx, body).multiply(pW_B)[2]
    port = plant.get_applied_spatial_force_input_port()
    reactions = plant.get_reaction_forces_output_port()
    sim = Simulator(plant, ctx)
    kp, kd = 2e4, 2e2
    out = []
    for k in range(len(t) - 1):
        X = plant.EvalBodyPoseInWorld(ctx, body)
        V = plant.EvalBodySpatialVelocityInWorld(ctx, body)
        pW = X.multiply(pW_B)
        vW = V.Shift(pW - X.translation()).translational()
        z_ref, zd_ref, _ = sinusoidal_travel(t[k], amp, omega)
        u = res.drive_force_N[k, 0] + kp * (z0 + z_ref - pW[2]) + kd * (zd_ref - vW[2])
        f = ExternallyAppliedSpatialForce()
        f.body_index = body.index()
        f.p_BoBq_B = X.inverse().multiply(res.drive_point_m[k, 0])
        f.F_Bq_W = SpatialForce(np.zeros(3), np.array([0.0, 0.0, u]))
        port.FixValue(ctx, [f])
        sim.AdvanceTo(t[k + 1])
        # the sampled port after a step holds the reactions at the step's start
        out.append([np.concatenate([r.translational(), r.rotational()])
                    for r in reactions.Eval(ctx)])
    out = np.array(out)
    after = t[:-1] > 0.2                                  # past the start transient
    checked = 0
    for i in range(plant.num_joints()):
        j = plant.get_joint(JointIndex(i))
        if j.name() not in res.reactions:
            continue
        r = res.reactions[j.name()]
        F_id, M_id = r.F_J[:-1][after], r.M_J[:-1][after]
        F_sim, M_sim = out[after, i, :3], out[after, i, 3:]
        F_peak = np.abs(F_id).max()
        M_scale = max(np.abs(M_id).max(), 0.1 * F_peak)     # N*m; torsion-free joints
        assert np.abs(F_sim - F_id).max() < 0.01 * F_peak, j.name()
        assert np.abs(M_sim - M_id).max() < 0.01 * M_scale, j.name()
        checked += 1
    assert checked >= 5
