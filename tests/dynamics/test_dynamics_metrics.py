"""Log metrics and stop forces against closed forms."""

import numpy as np
import pytest
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import PrismaticJoint, SpatialInertia, UnitInertia
from pydrake.systems.framework import DiagramBuilder

from drake_susp.dynamics.log import SimulationLog
from drake_susp.dynamics.metrics import ComputeLogMetrics, dynamic_load_rms, lifted_fraction, \
    rms, settling_time
from drake_susp.dynamics.stops import StopForceSystem, StopParams, stop_force, \
    stop_params_from_mapping
from drake_susp.core.errors import SuspensionDataError


def test_sine_rms_vdv_and_weighting():
    """a = A sin(2 pi 6.3 t) for 40 s at 1 kHz: RMS A/sqrt2; Wk weights 6.3 Hz
    by 1.054 (ISO 2631-1 Table 3), so a_w = 1.054 A/sqrt2 and the VDV is
    1.054 A (3T/8)^(1/4)."""
    A, f, T = 0.7, 6.3, 40.0
    t = np.arange(0, T, 1e-3)
    a = A * np.sin(2 * np.pi * f * t)
    assert rms(a) == pytest.approx(A / np.sqrt(2), rel=1e-6)
    m = ComputeLogMetrics(SimulationLog(t, {"a_mps2": a}), "a_mps2")
    assert m.a_w_mps2 == pytest.approx(1.054 * A / np.sqrt(2), rel=5e-3)
    assert m.vdv_mps175 == pytest.approx(1.054 * A * (3 * T / 8) ** 0.25, rel=5e-3)
    assert m.peak_accel_mps2 == pytest.approx(A, rel=1e-4)


def test_settling_time_of_an_exponential():
    """x = e^{-t/tau} enters the 2 % band at tau ln 50."""
    tau = 0.3
    t = np.arange(0, 5, 1e-3)
    ts = settling_time(t, np.exp(-t / tau), final=0.0)
    assert ts == pytest.approx(tau * np.log(50), abs=2e-3)
    assert np.isnan(settling_time(t, np.sin(t), final=0.0))     # never settles


def test_tyre_load_and_liftoff_metrics():
    t = np.arange(0, 2, 1e-3)
    F = 3000 + 400 * np.sin(2 * np.pi * 3 * t)
    assert dynamic_load_rms(F, 3000.0) == pytest.approx(400 / np.sqrt(2), rel=1e-6)
    flag = (t % 1.0 >= 0.25).astype(float)        # off 25 % of the time
    assert lifted_fraction(flag) == pytest.approx(0.25, abs=1e-3)


def test_stop_force_closed_form():
    p = StopParams("bump", "bump", 0.01, 5e4, 2e7)
    s = np.array([0.0, 0.005, 0.01, 0.02, 0.03])
    e = np.maximum(s - 0.01, 0)
    assert np.allclose(stop_force(s, p), 5e4 * e + 2e7 * e**3)
    assert stop_force(-0.1, p) == 0.0
    with pytest.raises(SuspensionDataError, match="clearance"):
        stop_params_from_mapping({"name": "b", "type": "bump_stop", "stiffness": 1e4}, "f.yaml")
    with pytest.raises(SuspensionDataError, match="type"):
        stop_params_from_mapping({"name": "b", "type": "stop", "clearance": 0, "stiffness": 1},
                                 "f.yaml")


@pytest.mark.parametrize("kind, sign", [("bump", 1.0), ("rebound", -1.0)])
def test_stop_system_force_balance(kind, sign):
    """A 50 kg block on a vertical slider, a stop between the ground point 0.3 m
    below it and the block: compressing (bump) or stretching (rebound) it by
    clearance + e gives m·zddot = -m g + sign·(k e + k3 e^3)."""
    m, g, k, k3, c = 50.0, 9.81, 8e4, 1e8, 0.015
    b = DiagramBuilder()
    plant = b.AddSystem(MultibodyPlant(0.0))
    body = plant.AddRigidBody("block", SpatialInertia(m, np.zeros(3), UnitInertia(1, 1, 1)))
    plant.AddJoint(PrismaticJoint("z", plant.world_frame(), body.body_frame(), [0, 0, 1.0]))
    plant.mutable_gravity_field().set_gravity_vector([0, 0, -g])
    plant.Finalize()
    stop = StopParams("s", kind, c, k, k3, int(plant.world_body().index()), (0, 0, -0.3),
                      int(body.index()), (0, 0, 0), 0.3)
    sys = b.AddSystem(StopForceSystem([stop]))
    b.Connect(plant.get_body_poses_output_port(), sys.GetInputPort("body_poses"))
    b.Connect(sys.GetOutputPort("spatial_forces"), plant.get_applied_spatial_force_input_port())
    d = b.Build()
    ctx = d.CreateDefaultContext()
    pc = plant.GetMyMutableContextFromRoot(ctx)
    for e in (0.0, 0.004, 0.01):
        plant.SetPositions(pc, [-sign * (c + e)])
        a = plant.get_generalized_acceleration_output_port().Eval(pc)[0]
        assert m * a == pytest.approx(-m * g + sign * (k * e + k3 * e**3), rel=1e-9, abs=1e-9)
        assert sys.GetOutputPort("stop_force_N").Eval(
            sys.GetMyContextFromRoot(ctx))[0] == pytest.approx(k * e + k3 * e**3, abs=1e-6)


def test_time_step_check_names_the_stiffest_element():
    from drake_susp.core.errors import UsageError
    from drake_susp.dynamics.timestep import check_time_step

    els = [("spring", 2e4, 300.0), ("tyre", 2e5, 40.0)]   # tyre: omega = 70.7 rad/s
    assert check_time_step(1e-3, els) == pytest.approx(2 / np.sqrt(5000.0))
    with pytest.raises(UsageError, match="tyre"):
        check_time_step(0.03, els)
    with pytest.raises(UsageError, match="dt"):
        check_time_step(-1.0, els)
