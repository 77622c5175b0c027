"""Road source + thin-disc tyre + fixed-rate logger on a linear 2-DOF
quarter car built as a MultibodyPlant, against closed forms."""

import numpy as np
import pytest
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import LinearSpringDamper, PrismaticJoint, SpatialInertia, UnitInertia
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from scipy.linalg import expm

from drake_susp.core.errors import UsageError
from drake_susp.dynamics.log import LoadSimulationLog, LogSignals, SimulationLog, \
    WriteSimulationLog, run_metadata
from drake_susp.dynamics.metrics import ComputeLogMetrics, lifted_fraction
from drake_susp.dynamics.road import MakeRoadSource
from drake_susp.dynamics.tyre import TyreForceSystem, TyreParams, TyreWheel

MS, MU, KS, CS, KT, CT = 300.0, 40.0, 20000.0, 1500.0, 200000.0, 0.0
G, R, H = 9.81, 0.3, 0.5


def _quarter_car(road, speed, duration, kt=KT, ct=CT, period=1e-3):
    b = DiagramBuilder()
    plant = b.AddSystem(MultibodyPlant(0.0))
    body = plant.AddRigidBody("body", SpatialInertia(MS, np.zeros(3), UnitInertia(1, 1, 1)))
    wheel = plant.AddRigidBody("wheel", SpatialInertia(MU, np.zeros(3), UnitInertia(1, 1, 1)))
    plant.AddJoint(PrismaticJoint("zs", plant.world_frame(), body.body_frame(), [0, 0, 1.0]))
    plant.AddJoint(PrismaticJoint("zu", plant.world_frame(), wheel.body_frame(), [0, 0, 1.0]))
    plant.AddForceElement(LinearSpringDamper(body, np.zeros(3), wheel, np.zeros(3),
                                             H + MS * G / KS, KS, CS))
    plant.mutable_gravity_field().set_gravity_vector([0, 0, -G])
    plant.Finalize()
    tyre = b.AddSystem(TyreForceSystem(TyreWheel(int(wheel.index()), (0, 0, 0), (0, 1, 0),
                                                 TyreParams(kt, ct, R))))
    b.Connect(plant.get_body_poses_output_port(), tyre.GetInputPort("body_poses"))
    b.Connect(plant.get_body_spatial_velocities_output_port(),
              tyre.GetInputPort("body_spatial_velocities"))
    b.Connect(tyre.GetOutputPort("spatial_forces"), plant.get_applied_spatial_force_input_port())
    src = MakeRoadSource(b, road, speed, duration)
    b.Connect(src.GetOutputPort("road_z"), tyre.GetInputPort("road_z"))
    b.Connect(src.GetOutputPort("road_zdot"), tyre.GetInputPort("road_zdot"))
    logger = LogSignals(b, [
        (plant.get_state_output_port(), ["body_z_m", "wheel_z_m", "body_vz_mps", "wheel_vz_mps"]),
        (plant.get_generalized_acceleration_output_port(), ["body_az_mps2", "wheel_az_mps2"]),
        (tyre.GetOutputPort("contact_force_N"), ["tyre_force_N"]),
        (tyre.GetOutputPort("in_contact"), ["in_contact_1"]),
        (src.GetOutputPort("road_z"), ["road_z_m"]),
    ], period)
    d = b.Build()
    sim = Simulator(d)
    ctx = sim.get_mutable_context()
    zu0 = R - (MS + MU) * G / kt
    plant.SetPositions(plant.GetMyMutableContextFromRoot(ctx), [zu0 + H, zu0])
    sim.get_mutable_integrator().set_target_accuracy(1e-8)
    sim.AdvanceTo(duration)
    t, cols = logger.Extract(ctx)
    cols["body_z_m"] = cols["body_z_m"] - (zu0 + H)
    cols["wheel_z_m"] = cols["wheel_z_m"] - zu0
    meta = run_metadata("quarter_car_test", parameters={"speed_mps": speed}, road=src.grid.spec,
                        dt_s=period, integrator={"name": "runge_kutta3", "accuracy": 1e-8})
    return SimulationLog(t, cols, meta), src


@pytest.fixture(scope="module")
def step_log():
    return _quarter_car("step:height_mm=20:start_m=0", 10.0, 1.5)


def test_step_response_matches_closed_form(step_log):
    """z_s, z_u after a 20 mm road step at t = 0 equal x_inf + e^{At}(x0 - x_inf)
    of the linear 2-DOF model (tyre stays in contact)."""
    log, _ = step_log
    M = np.diag([MS, MU])
    K = np.array([[KS, -KS], [-KS, KS + KT]])
    C = np.array([[CS, -CS], [-CS, CS]])
    A = np.block([[np.zeros((2, 2)), np.eye(2)],
                  [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]])
    u = 0.02
    x_inf = np.array([u, u, 0.0, 0.0])
    X = np.array([x_inf + expm(A * t) @ (-x_inf) for t in log.t_s])
    assert np.allclose(np.diff(log.t_s), 1e-3, rtol=0, atol=1e-12)     # fixed rate
    assert log.t_s[0] == 0.0 and abs(log.t_s[-1] - 1.5) < 1e-9
    assert np.max(np.abs(log["body_z_m"] - X[:, 0])) < 1e-6 * u
    assert np.max(np.abs(log["wheel_z_m"] - X[:, 1])) < 1e-6 * u
    # acceleration port = second derivative of the closed form
    acc = (A @ X.T).T[:, 2]
    assert np.max(np.abs(log["body_az_mps2"] - acc)) < 1e-5 * np.max(np.abs(acc))
    # tyre force = static load + k_t (u - z_u)
    assert np.allclose(log["tyre_force_N"], (MS + MU) * G + KT * (u - X[:, 1]), rtol=1e-7)
    assert np.all(log["in_contact_1"] == 1.0)


def test_log_round_trip(step_log, tmp_path):
    log, _ = step_log
    paths = WriteSimulationLog(log, tmp_path / "out")
    back = LoadSimulationLog(tmp_path / "out")
    assert list(back.columns) == list(log.columns)
    for k, v in log.columns.items():
        assert np.allclose(back[k], v, rtol=1e-8, atol=1e-300)
    assert np.array_equal(back.t_s, np.round(log.t_s, 12))
    assert back.metadata["road"]["kind"] == "step"
    assert back.metadata["versions"]["drake"] == "1.51.1"
    text = paths["log.csv"].read_text()
    WriteSimulationLog(back, tmp_path / "again")               # a reloaded log re-writes
    assert (tmp_path / "again" / "log.csv").read_text() == text  # identically
    header = text.splitlines()[0].split(",")
    assert header[0] == "t_s" and all(h.rsplit("_", 1)[-1] in
                                      ("m", "mps", "mps2", "N", "1") for h in header[1:])


def test_liftoff_on_a_large_bump():
    """A 150 mm bump at 15 m/s throws the wheel off the road: the tyre
    force is never negative, it is exactly zero while the flag says off,
    and the metric reports the lifted interval."""
    log, _ = _quarter_car("bump:height_mm=150:length_m=0.6:start_m=1", 15.0, 0.6)
    f, c = log["tyre_force_N"], log["in_contact_1"]
    assert np.min(f) >= 0.0
    assert np.all(f[c == 0.0] == 0.0)
    frac = lifted_fraction(c)
    assert 0.01 < frac < 0.9
    m = ComputeLogMetrics(log, "body_az_mps2", travel=[], tyre_force=["tyre_force_N"],
                          in_contact=["in_contact_1"], static_tyre_load=[(MS + MU) * G])
    assert m.lifted_fraction["in_contact_1"] == frac
    assert m.tyre_load_rms_N["tyre_force_N"] > 0.1 * (MS + MU) * G


def test_same_seed_same_log_bytes(tmp_path):
    a, ra = _quarter_car("iso8608:class=D:seed=7:fade_m=1", 20.0, 0.3)
    b, rb = _quarter_car("iso8608:class=D:seed=7:fade_m=1", 20.0, 0.3)
    c, rc = _quarter_car("iso8608:class=D:seed=8:fade_m=1", 20.0, 0.3)
    assert np.array_equal(ra.grid.z, rb.grid.z) and not np.array_equal(ra.grid.z, rc.grid.z)
    WriteSimulationLog(a, tmp_path / "a")
    WriteSimulationLog(b, tmp_path / "b")
    assert (tmp_path / "a/log.csv").read_bytes() == (tmp_path / "b/log.csv").read_bytes()
    assert np.max(np.abs(a["road_z_m"])) > 1e-3


def test_unwritable_output_leaves_nothing(step_log, tmp_path):
    log, _ = step_log
    blocker = tmp_path / "file"
    blocker.write_text("x")
    with pytest.raises(OSError):
        WriteSimulationLog(log, blocker)
    out = tmp_path / "new" / "run"

    def failing_plot(path):
        raise OSError("disk full")

    with pytest.raises(OSError):
        WriteSimulationLog(log, out, extra_files={"plot.png": failing_plot})
    assert not (tmp_path / "new").exists()          # no half-written log, no folder


def test_bad_run_arguments():
    b = DiagramBuilder()
    for speed, dur in ((-1.0, 1.0), (10.0, -1.0), (10.0, 0.0), (float("nan"), 1.0)):
        with pytest.raises(UsageError):
            MakeRoadSource(b, "flat", speed, dur)
