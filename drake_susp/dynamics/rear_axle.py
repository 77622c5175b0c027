"""Alexandru's rear-axle ride model: the car body on a spherical joint at C0,
the rigid axle guided by the 2S1C linkage of ``axle_2s1c``, coil springs,
dampers and bump stops between body and axle, the shared thin-disc tyres
on a road whose heights are the seed's actuator posts.

The linkage comes from ``sdf/axle_2s1c.sdf`` through Drake's Parser (ball
constraints on a discrete SAP plant), with the quarter-car rig's XML edits:
the ``ground`` link becomes the car body (mass, COM, inertia of the data
file) and its weld to the world a ball joint at C0.  Springs, dampers and
the body's yaw restraint are added to the plant from the vehicle data file
(``drake_susp/data/rear_axle/axle_2s1c_vehicle.yaml``); the spring free lengths
make the design pose the static equilibrium (constrained statics on the
null space of the ball constraints, as in the quarter car).

The posts: the seed drives two actuator parts on translational joints with
motion generators.  A post whose motion is prescribed has no dynamics of
its own, so here the road height under each tyre *is* the post height (the
``road_z`` inputs), and the posts add no coordinates.  DOF: see
:func:`CountDegreesOfFreedom`.

Frames: world W = the data file's (ISO 8855, z up), units SI.
"""

import dataclasses
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import numpy as np
from pydrake.multibody.plant import ExternallyAppliedSpatialForceMultiplexer
from pydrake.multibody.tree import LinearBushingRollPitchYaw, LinearSpringDamper
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import Adder, ConstantVectorSource, VectorLogSink
from scipy.linalg import null_space

from drake_susp.core.errors import SuspensionDataError, UsageError
from drake_susp.dynamics.log import SimulationLog, run_metadata
from drake_susp.dynamics.quarter_car import (AdvanceRig, RigRun, _constraint_jacobian, _line,
                                             _max_drift, _parse, _point_jacobian,
                                             _point_position, _rig_sdf_text, mechanical_energy)
from drake_susp.dynamics.road import MakeRoadSource, parse_road_spec
from drake_susp.dynamics.stops import StopForceSystem, StopParams
from drake_susp.dynamics.tyre import TyreForceSystem, TyreParams, TyreWheel, thin_disc_contact
from drake_susp.suspension.loader import load_suspension
from drake_susp.suspension.sdf_export import shipped_sdf_path
from drake_susp.suspension.sdf_model import read_sdf_constraints
from drake_susp.core.elements import SpringDamper
from drake_susp.core.yamlio import read_yaml
from drake_susp.suspension.topology import GROUND

__all__ = ["RearAxleData", "load_rear_axle_data", "RearAxleModel", "MakeRearAxleDiagram",
           "RunRearAxle", "RearAxleRun", "CountDegreesOfFreedom", "REAR_AXLE_COLUMNS", "BODY",
           "ALEXANDRU_BUMP", "RunSpringSweep", "spring_sweep_markdown",
           "rear_axle_energy", "LinearizeRearAxle"]

BODY = GROUND          # the SDF's ground link is the car body here
_DEFAULT = "axle_2s1c_vehicle"
_UNITS = {"length": "m", "mass": "kg", "stiffness": "N/m", "damping": "N*s/m"}


@dataclass(frozen=True)
class RearAxleData:
    """The vehicle data file: body mass [kg], ``com`` [m], principal
    ``inertia`` about the CG [kg*m^2] (ISO axes), ``spherical_joint`` C0
    [m], ``yaw_stiffness`` [N*m/rad], ``seat_point`` [m]; ``springs`` and
    ``dampers``: (side, body point, axle point) [m]; ``spring_stiffness``
    [N/m], ``damping`` [N*s/m]; bump stop ``stop_clearance`` [m],
    ``stop_stiffness`` [N/m], ``stop_progressive`` [N/m^3]; tyre
    ``tyre_stiffness`` [N/m], ``tyre_damping`` [N*s/m]."""
    suspension: str
    mass: float
    com: np.ndarray
    inertia: np.ndarray
    spherical_joint: np.ndarray
    yaw_stiffness: float
    seat_point: np.ndarray
    springs: tuple
    dampers: tuple
    spring_stiffness: float
    damping: float
    stop_clearance: float
    stop_stiffness: float
    stop_progressive: float
    tyre_stiffness: float
    tyre_damping: float
    source_file: str


def load_rear_axle_data(name=_DEFAULT):
    """Load a vehicle data file (shipped name or YAML path)."""
    path = Path(str(name))
    if path.suffix not in (".yaml", ".yml"):
        path = Path(str(resources.files("drake_susp") / "data" / "rear_axle" / f"{name}.yaml"))
    if not path.is_file():
        raise SuspensionDataError(name, "file", "no such rear-axle vehicle file")
    raw = read_yaml(path)

    def get(d, key, where):
        if not isinstance(d, dict) or key not in d:
            raise SuspensionDataError(path, f"{where}{key}", "missing")
        return d[key]

    def vec(x, where):
        v = np.asarray(x, float)
        if v.shape != (3,) or not np.all(np.isfinite(v)):
            raise SuspensionDataError(path, where, f"expected 3 finite numbers, got {x!r}")
        return v

    def pos(x, where, zero=False):
        x = float(x)
        if not np.isfinite(x) or (x < 0 if zero else x <= 0):
            raise SuspensionDataError(path, where, f"must be {'>= 0' if zero else '> 0'}")
        return x

    if get(raw, "units", "") != _UNITS:
        raise SuspensionDataError(path, "units", f"expected {_UNITS}")
    body, stop, tyre = get(raw, "body", ""), get(raw, "bump_stop", ""), get(raw, "tyre", "")

    def lines(key):
        out = []
        for k, e in enumerate(get(raw, key, "")):
            w = f"{key}[{k}]."
            out.append((get(e, "side", w), vec(get(e, "body_point", w), w + "body_point"),
                        vec(get(e, "axle_point", w), w + "axle_point")))
        return tuple(out)

    return RearAxleData(
        str(get(raw, "suspension", "")), pos(get(body, "mass", "body."), "body.mass"),
        vec(get(body, "com", "body."), "body.com"), vec(get(body, "inertia", "body."),
                                                        "body.inertia"),
        vec(get(body, "spherical_joint", "body."), "body.spherical_joint"),
        pos(get(body, "yaw_stiffness", "body."), "body.yaw_stiffness", zero=True),
        vec(get(body, "seat_point", "body."), "body.seat_point"), lines("springs"),
        lines("dampers"), pos(get(raw, "spring_stiffness", ""), "spring_stiffness"),
        pos(get(raw, "damping", ""), "damping", zero=True),
        pos(get(stop, "clearance", "bump_stop."), "bump_stop.clearance", zero=True),
        pos(get(stop, "stiffness", "bump_stop."), "bump_stop.stiffness"),
        pos(get(stop, "progressive", "bump_stop."), "bump_stop.progressive", zero=True),
        pos(get(tyre, "radial_stiffness", "tyre."), "tyre.radial_stiffness"),
        pos(get(tyre, "radial_damping", "tyre."), "tyre.radial_damping", zero=True),
        str(path))


@dataclass
class RearAxleModel:
    """A built rear-axle Diagram: ``diagram``, ``plant``, ``spec`` (axle
    SuspensionSpec), ``data``; ``balls``; ``springs``/``dampers``
    (core.elements.SpringDamper, free lengths after preload); ``spring_tensions_N``
    (design, negative = compression) and ``tyre_loads_N`` (left, right);
    ``statics_residual_N`` (largest generalized-force residual of the
    design equilibrium); ``wheels`` (TyreWheel list) and ``ground_z``
    (design road heights); ``q0``; ``loggers``; ``road`` (RoadSpec or None);
    ``speed_mps``; ``time_step``; ``body_welded``."""
    diagram: object
    plant: object
    spec: object
    data: RearAxleData
    balls: list
    springs: list
    dampers: list
    spring_tensions_N: np.ndarray
    tyre_loads_N: np.ndarray
    statics_residual_N: float
    wheels: list
    ground_z: np.ndarray
    q0: np.ndarray
    loggers: dict
    road: object
    speed_mps: float
    time_step: float
    body_welded: bool
    stops: list = field(default_factory=list)


def _wheel_defs(spec):
    g = spec.guided
    return [(w.side, w.center - g.origin, np.asarray(w.spin_axis, float), w.loaded_radius)
            for w in g.wheels]


def MakeRearAxleDiagram(data=_DEFAULT, spring_stiffness=None, road=None, speed_mps=20 / 3.6,
                        duration_s=None, time_step=1e-3, damper_scale=1.0, tyre_damping_scale=1.0,
                        body_welded=False, log_period=1e-3, with_stops=True):
    """Build the rear-axle ride Diagram.

    ``data``: vehicle data file (name or path); ``spring_stiffness`` [N/m]
    overrides its springs; ``road``: RoadSpec or text on the left and right
    tracks at ``speed_mps`` over ``duration_s`` (None: flat, exported
    ``road_z``/``road_zdot`` 2-vector inputs); ``damper_scale`` multiplies
    the dampers and ``tyre_damping_scale`` the tyres' damping;
    ``body_welded`` keeps the body welded to the world; ``with_stops=False``
    leaves the bump stops out (they are double-only; without them the
    Diagram converts to AutoDiff for Drake's linearisation).  Returns a
    :class:`RearAxleModel`."""
    if not time_step > 0:
        raise UsageError(f"field 'dt': must be > 0, got {time_step}")
    d = load_rear_axle_data(data) if not isinstance(data, RearAxleData) else data
    if spring_stiffness is not None:
        if not (np.isfinite(spring_stiffness) and spring_stiffness > 0):
            raise UsageError(f"field 'k': must be > 0 N/m, got {spring_stiffness}")
        d = dataclasses.replace(d, spring_stiffness=float(spring_stiffness))
    spec = load_suspension(d.suspension)
    if spec.template != "rigid_axle":
        raise UsageError(f"{d.source_file}: field 'suspension': a rigid axle is needed")
    sdf_path = shipped_sdf_path(spec.name)
    balls, _ = read_sdf_constraints(sdf_path)
    axle = spec.guided.name
    origin = spec.guided.origin
    wheels = _wheel_defs(spec)
    if [w[0] for w in wheels] != ["left", "right"]:
        raise UsageError(f"{spec.source_file}: the axle needs a left and a right wheel")
    I_cg = np.diag(d.inertia)
    text = _rig_sdf_text(sdf_path, d.mass, body_welded, {}, 1.0, joint_type="ball",
                         joint_point=d.spherical_joint, com=d.com, inertia=I_cg)

    def line_defs(lines, stiffness, damping, prefix):
        return [SpringDamper(f"{prefix}_{side}", BODY, p_body, axle, p_axle - origin,
                             stiffness_N_per_m=stiffness, damping_N_s_per_m=damping,
                             free_length_m=float(np.linalg.norm(p_body - p_axle)), role=prefix)
                for side, p_body, p_axle in lines]

    springs = line_defs(d.springs, d.spring_stiffness, 0.0, "spring")
    dampers = line_defs(d.dampers, 0.0, d.damping * damper_scale, "damper")

    # Statics on the free body: spring tensions and tyre loads at design.
    probe_builder = DiagramBuilder()
    probe = _parse(probe_builder, _rig_sdf_text(sdf_path, d.mass, False, {}, 1.0,
                                                joint_type="ball", joint_point=d.spherical_joint,
                                                com=d.com, inertia=I_cg), time_step)
    ctx = probe.CreateDefaultContext()
    X_WA = probe.EvalBodyPoseInWorld(ctx, probe.GetBodyByName(axle))
    N = null_space(_constraint_jacobian(probe, ctx, balls), rcond=1e-9)
    columns = [-(_line(probe, ctx, s)[2]) for s in springs]
    contacts = []
    for side, p_AW, a_A, r in wheels:
        W = X_WA @ p_AW
        C = W + r * thin_disc_contact(W, a_A, 0.0, r).down_W
        contacts.append(C)
        columns.append(_point_jacobian(probe, ctx, axle, X_WA.inverse() @ C)[2])
    A = N.T @ np.column_stack(columns)
    b = -N.T @ probe.CalcGravityGeneralizedForces(ctx)
    x, *_ = np.linalg.lstsq(A, b, rcond=None)
    residual = float(np.max(np.abs(A @ x - b)))
    tensions, loads = x[:2], x[2:]
    springs = [dataclasses.replace(s, free_length_m=s.free_length_m - T / s.stiffness_N_per_m)
               for s, T in zip(springs, tensions)]

    builder = DiagramBuilder()
    plant = _parse(builder, text, time_step, finalize=False)
    plant.set_name("plant")
    body_A, body_B = plant.GetBodyByName(BODY), plant.GetBodyByName(axle)
    for s in springs + dampers:
        plant.AddForceElement(LinearSpringDamper(body_A, s.p_AP, body_B, s.p_BQ, s.free_length_m,
                                                 s.stiffness_N_per_m, s.damping_N_s_per_m))
    if not body_welded and d.yaw_stiffness > 0:
        from pydrake.math import RigidTransform
        from pydrake.multibody.tree import FixedOffsetFrame
        F = plant.AddFrame(FixedOffsetFrame("yaw_restraint_F", plant.world_frame(),
                                            RigidTransform(d.spherical_joint)))
        C = plant.AddFrame(FixedOffsetFrame("yaw_restraint_C", body_A.body_frame(),
                                            RigidTransform(d.spherical_joint)))
        plant.AddForceElement(LinearBushingRollPitchYaw(
            F, C, [0.0, 0.0, d.yaw_stiffness], [0.0, 0.0, 0.0], [0.0] * 3, [0.0] * 3))
    plant.Finalize()

    tyre_wheels = []
    for (side, p_AW, a_A, r), W_load in zip(wheels, loads):
        params = TyreParams(d.tyre_stiffness, d.tyre_damping * tyre_damping_scale,
                            r + W_load / d.tyre_stiffness)
        tyre_wheels.append(TyreWheel(int(body_B.index()), tuple(p_AW), tuple(a_A), params,
                                     name=side))
    tyre = builder.AddSystem(TyreForceSystem(tyre_wheels))
    tyre.set_name("tyres")
    builder.Connect(plant.get_body_poses_output_port(), tyre.GetInputPort("body_poses"))
    builder.Connect(plant.get_body_spatial_velocities_output_port(),
                    tyre.GetInputPort("body_spatial_velocities"))
    stops = [StopParams(f"bump_stop_{s.name[7:]}", "bump", d.stop_clearance, d.stop_stiffness,
                        d.stop_progressive, int(body_A.index()), tuple(s.p_AP),
                        int(body_B.index()), tuple(s.p_BQ),
                        float(np.linalg.norm(d.springs[k][1] - d.springs[k][2])))
             for k, s in enumerate(springs)]
    stop_sys = None
    if with_stops:
        stop_sys = builder.AddSystem(StopForceSystem(stops))
        builder.Connect(plant.get_body_poses_output_port(), stop_sys.GetInputPort("body_poses"))
        mux = builder.AddSystem(ExternallyAppliedSpatialForceMultiplexer(2))
        builder.Connect(tyre.GetOutputPort("spatial_forces"), mux.get_input_port(0))
        builder.Connect(stop_sys.GetOutputPort("spatial_forces"), mux.get_input_port(1))
        builder.Connect(mux.get_output_port(), plant.get_applied_spatial_force_input_port())
    else:
        stops = []
        builder.Connect(tyre.GetOutputPort("spatial_forces"),
                        plant.get_applied_spatial_force_input_port())
    ground_z = np.array([C[2] for C in contacts])
    z0 = builder.AddSystem(ConstantVectorSource(ground_z))
    add = builder.AddSystem(Adder(2, 2))
    builder.Connect(z0.get_output_port(), add.get_input_port(1))
    builder.Connect(add.get_output_port(), tyre.GetInputPort("road_z"))
    loggers = {}
    road_spec = None
    if road is None:
        builder.ExportInput(add.get_input_port(0), "road_z")
        builder.ExportInput(tyre.GetInputPort("road_zdot"), "road_zdot")
    else:
        if duration_s is None:
            raise UsageError("field 'duration': a road needs the run's duration")
        road_spec = parse_road_spec(road) if isinstance(road, str) else road
        src = MakeRoadSource(builder, road_spec, speed_mps, duration_s,
                             wheel_x_offsets_m=(0.0, 0.0), tracks=("left", "right"))
        builder.Connect(src.GetOutputPort("road_z"), add.get_input_port(0))
        builder.Connect(src.GetOutputPort("road_zdot"), tyre.GetInputPort("road_zdot"))
        loggers["road_z"] = src.GetOutputPort("road_z")
    ports = {"state": plant.get_state_output_port(),
             "tyre_force": tyre.GetOutputPort("contact_force_N")}
    if stop_sys is not None:
        ports["stop_force"] = stop_sys.GetOutputPort("stop_force_N")
    ports.update(loggers)
    for name, port in ports.items():
        sink = builder.AddSystem(VectorLogSink(port.size(), log_period))
        sink.set_name(f"log_{name}")
        builder.Connect(port, sink.get_input_port())
        loggers[name] = sink
    diagram = builder.Build()
    return RearAxleModel(diagram, plant, spec, d, balls, springs, dampers, tensions, loads,
                         residual, tyre_wheels, ground_z, plant.GetDefaultPositions(), loggers,
                         road_spec, float(speed_mps), time_step, body_welded, stops)


def CountDegreesOfFreedom(model):
    """(n_v, constraint rank, DOF) of the model at design: DOF = n_v -
    rank of the ball-constraint Jacobian (SVD, relative tolerance 1e-9)."""
    plant = model.plant
    ctx = plant.CreateDefaultContext()
    plant.SetPositions(ctx, model.q0)
    J = _constraint_jacobian(plant, ctx, model.balls)
    s = np.linalg.svd(J, compute_uv=False)
    rank = int(np.sum(s > 1e-9 * s[0]))
    return plant.num_velocities(), rank, plant.num_velocities() - rank


#: Log columns (SI): body CG height change, body vertical velocity and
#: acceleration at the CG and the seat point, body roll/pitch/yaw, axle
#: heave (centre P) and roll, tyre forces and contact flags, stop forces,
#: road heights, constraint drift.
REAR_AXLE_COLUMNS = ("body_z_m", "body_vz_mps", "body_az_mps2", "seat_vz_mps", "seat_az_mps2",
                     "body_roll_rad", "body_pitch_rad", "body_yaw_rad", "axle_z_m",
                     "axle_roll_rad", "tyre_force_left_N", "tyre_force_right_N",
                     "in_contact_left_1", "in_contact_right_1", "stop_force_left_N",
                     "stop_force_right_N", "road_z_left_m", "road_z_right_m",
                     "constraint_drift_m")


#: A rear-axle run (log columns :data:`REAR_AXLE_COLUMNS`).
RearAxleRun = RigRun


def RunRearAxle(model, duration, drift_limit_m=1e-3, progress=None, v0=None, x0=None):
    """Simulate ``model`` for ``duration`` [s] from the design pose (at
    rest, or with generalized velocities ``v0``; ``x0``: a full initial
    state instead).  Raises
    SimulationDivergedError on NaN or a constraint drift over
    ``drift_limit_m``.  Returns a :class:`RearAxleRun`."""
    from pydrake.math import RollPitchYaw
    from pydrake.systems.analysis import Simulator

    if not (np.isfinite(duration) and duration > 0):
        raise UsageError(f"field 'duration': must be a finite number > 0, got {duration}")
    diagram, plant = model.diagram, model.plant
    sim = Simulator(diagram)
    ctx = sim.get_mutable_context()
    pctx = plant.GetMyMutableContextFromRoot(ctx)
    plant.SetPositions(pctx, model.q0)
    if v0 is not None:
        plant.SetVelocities(pctx, v0)
    if x0 is not None:
        plant.SetPositionsAndVelocities(pctx, x0)
    if model.road is None:
        diagram.GetInputPort("road_z").FixValue(ctx, [0.0, 0.0])
        diagram.GetInputPort("road_zdot").FixValue(ctx, [0.0, 0.0])
    sim.Initialize()
    wall = AdvanceRig(sim, model, duration, drift_limit_m, progress, model.data.source_file)
    log = model.loggers["state"].FindLog(ctx)
    t, X = log.sample_times(), log.data()
    F = model.loggers["tyre_force"].FindLog(ctx).data()
    S = model.loggers["stop_force"].FindLog(ctx).data() if "stop_force" in model.loggers \
        else np.zeros((2, t.size))
    Z = model.loggers["road_z"].FindLog(ctx).data() if "road_z" in model.loggers \
        else np.zeros((2, t.size))
    c = {k: np.zeros(t.size) for k in REAR_AXLE_COLUMNS}
    q_ctx = plant.CreateDefaultContext()
    body = plant.GetBodyByName(BODY)
    axle = plant.GetBodyByName(model.spec.guided.name)
    p_cg = np.asarray(model.data.com, float)
    p_seat = np.asarray(model.data.seat_point, float)
    half = 0.5 * np.linalg.norm(model.spec.guided.wheels[0].center
                                - model.spec.guided.wheels[1].center)
    plant.SetPositions(q_ctx, model.q0)
    z_cg0 = (plant.EvalBodyPoseInWorld(q_ctx, body) @ p_cg)[2]
    z_ax0 = plant.EvalBodyPoseInWorld(q_ctx, axle).translation()[2]
    wl, wr = (np.asarray(w.p_BWo_B) for w in model.wheels)
    for i in range(t.size):
        plant.SetPositionsAndVelocities(q_ctx, X[:, i])
        X_B = plant.EvalBodyPoseInWorld(q_ctx, body)
        V_B = plant.EvalBodySpatialVelocityInWorld(q_ctx, body)
        X_A = plant.EvalBodyPoseInWorld(q_ctx, axle)
        rpy = RollPitchYaw(X_B.rotation()).vector()
        w, v = V_B.rotational(), V_B.translational()
        c["body_z_m"][i] = (X_B @ p_cg)[2] - z_cg0
        c["body_vz_mps"][i] = (v + np.cross(w, X_B.rotation() @ p_cg))[2]
        c["seat_vz_mps"][i] = (v + np.cross(w, X_B.rotation() @ p_seat))[2]
        c["body_roll_rad"][i], c["body_pitch_rad"][i], c["body_yaw_rad"][i] = rpy
        c["axle_z_m"][i] = X_A.translation()[2] - z_ax0
        dz = (X_A @ wl)[2] - (X_A @ wr)[2]
        c["axle_roll_rad"][i] = np.arcsin(np.clip(dz / (2 * half), -1, 1))
        c["constraint_drift_m"][i] = _max_drift(model, q_ctx)
    dt = np.gradient(t) if t.size > 1 else np.ones(1)
    c["body_az_mps2"] = np.gradient(c["body_vz_mps"]) / dt
    c["seat_az_mps2"] = np.gradient(c["seat_vz_mps"]) / dt
    c["tyre_force_left_N"], c["tyre_force_right_N"] = F[0], F[1]
    c["in_contact_left_1"] = (F[0] > 0).astype(float)
    c["in_contact_right_1"] = (F[1] > 0).astype(float)
    c["stop_force_left_N"], c["stop_force_right_N"] = S[0], S[1]
    c["road_z_left_m"], c["road_z_right_m"] = Z[0], Z[1]
    meta = run_metadata(model.spec.name, data_file=model.data.source_file,
                        parameters={"duration_s": duration, "speed_mps": model.speed_mps,
                                    "spring_stiffness_N_per_m": model.data.spring_stiffness,
                                    "spring_preload_N": (-model.spring_tensions_N).tolist(),
                                    "static_tyre_load_N": model.tyre_loads_N.tolist()},
                        road=model.road, dt_s=float(t[1] - t[0]) if t.size > 1 else None,
                        integrator={"name": "MultibodyPlant discrete SAP",
                                    "time_step_s": model.time_step}, wall_time_s=wall)
    return RigRun(SimulationLog(t, c, meta), X)


def rear_axle_energy(model, plant_context, road_z=(0.0, 0.0)):
    """Total mechanical energy [J]: kinetic, gravity, springs, yaw
    restraint, tyres (radial deflection over the road heights ``road_z``
    [m from design]) and bump stops."""
    plant = model.plant
    E = mechanical_energy(plant, plant_context, model.springs)
    X_A = plant.EvalBodyPoseInWorld(plant_context, plant.GetBodyByName(model.spec.guided.name))
    R = X_A.rotation().matrix()
    for w, z0, zr in zip(model.wheels, model.ground_z, road_z):
        a = R @ np.asarray(w.spin_axis_B, float)
        delta = float(thin_disc_contact(X_A @ np.asarray(w.p_BWo_B), a / np.linalg.norm(a),
                                        z0 + zr, w.params.unloaded_radius_m).deflection_m)
        E += 0.5 * w.params.radial_stiffness_N_per_m * max(delta, 0.0) ** 2
    for s in model.stops:
        P = _point_position(plant, plant_context, BODY, s.p_AP)
        Q = _point_position(plant, plant_context, model.spec.guided.name, s.p_BQ)
        e = max(0.0, s.design_length_m - np.linalg.norm(Q - P) - s.clearance_m)
        E += 0.5 * s.stiffness_N_per_m * e ** 2 + 0.25 * s.progressive_N_per_m3 * e ** 4
    return E


def LinearizeRearAxle(model, settle_s=4.0):
    """Frequencies [Hz] of ``model`` (flat road inputs, built with
    ``with_stops=False``) from Drake's linearisation about its discrete static
    equilibrium, reached by a copy with 3x dampers settling for
    ``settle_s``.  Returns (frequencies, equilibrium state)."""
    from pydrake.systems.analysis import Simulator

    from drake_susp.dynamics.quarter_car import DiscreteLinearizationFrequencies

    damped = MakeRearAxleDiagram(model.data, time_step=model.time_step, damper_scale=3.0,
                                 with_stops=False)
    sim = Simulator(damped.diagram)
    ctx = sim.get_mutable_context()
    for m, c in ((damped, ctx),):
        m.diagram.GetInputPort("road_z").FixValue(c, [0.0, 0.0])
        m.diagram.GetInputPort("road_zdot").FixValue(c, [0.0, 0.0])
    sim.AdvanceTo(settle_s)
    x_eq = damped.plant.GetPositionsAndVelocities(damped.plant.GetMyContextFromRoot(ctx))
    root = model.diagram.CreateDefaultContext()
    model.diagram.GetInputPort("road_z").FixValue(root, [0.0, 0.0])
    model.diagram.GetInputPort("road_zdot").FixValue(root, [0.0, 0.0])
    model.plant.SetPositionsAndVelocities(model.plant.GetMyMutableContextFromRoot(root), x_eq)
    return DiscreteLinearizationFrequencies(model.diagram, root, model.time_step), x_eq


#: Alexandru's bump: 80 mm under the left wheel; 0.5 m long by default.
ALEXANDRU_BUMP = "bump:height_mm=80:length_m=0.5:side=left"


def RunSpringSweep(k_values_N_per_m=(20e3, 30e3, 40e3, 50e3), road=ALEXANDRU_BUMP,
                   speed_mps=20 / 3.6, duration_s=3.0, data=_DEFAULT, time_step=5e-4,
                   progress=None):
    """The seed's study: the same bump passage for each spring stiffness.
    Returns a list of (k [N/m], RearAxleRun, metrics dict): per point (CG,
    seat) the peak |a_z|, its RMS, the ISO 2631-1 Wk-weighted RMS and VDV;
    body roll and pitch peaks [rad]; peak tyre load [N] per side; time
    lifted off [s] per side.  ``time_step`` 0.5 ms keeps the loop-closure
    drift under 0.01 mm through the landing after the bump (12 µm at 1 ms;
    the metrics change by 0.1 %)."""
    from drake_susp.dynamics.metrics import ComputeLogMetrics, rms

    out = []
    for n, k in enumerate(k_values_N_per_m):
        model = MakeRearAxleDiagram(data, spring_stiffness=k, road=road, speed_mps=speed_mps,
                                    duration_s=duration_s, time_step=time_step)
        run = RunRearAxle(model, duration_s)
        c, dt = run.columns, run.log.dt_s
        m = {}
        for point in ("body", "seat"):
            lm = ComputeLogMetrics(run.log, f"{point}_az_mps2")
            m[f"{point}_peak_az_mps2"] = lm.peak_accel_mps2
            m[f"{point}_rms_az_mps2"] = rms(c[f"{point}_az_mps2"])
            m[f"{point}_aw_mps2"] = lm.a_w_mps2
            m[f"{point}_vdv_mps175"] = lm.vdv_mps175
        m["roll_peak_rad"] = float(np.max(np.abs(c["body_roll_rad"])))
        m["pitch_peak_rad"] = float(np.max(np.abs(c["body_pitch_rad"])))
        for side in ("left", "right"):
            m[f"peak_tyre_load_{side}_N"] = float(np.max(c[f"tyre_force_{side}_N"]))
            m[f"lifted_time_{side}_s"] = float(np.sum(c[f"in_contact_{side}_1"] < 0.5) * dt)
        m["max_constraint_drift_m"] = float(np.max(c["constraint_drift_m"]))
        m["real_time_factor"] = duration_s / run.log.metadata["wall_time_s"]
        out.append((float(k), run, m))
        if progress is not None:
            progress(n + 1, len(k_values_N_per_m))
    return out


def spring_sweep_markdown(sweep):
    """Markdown table of :func:`RunSpringSweep` (one row per k)."""
    lines = ["| k [N/mm] | CG peak a_z | CG RMS | CG a_w (Wk) | CG VDV | seat peak a_z | "
             "seat a_w (Wk) | seat VDV | roll peak [deg] | pitch peak [deg] | "
             "peak tyre load L/R [N] | lifted L/R [ms] |", "|" + "---|" * 12]
    for k, _, m in sweep:
        lines.append(
            f"| {k / 1e3:g} | {m['body_peak_az_mps2']:.3f} | {m['body_rms_az_mps2']:.3f} | "
            f"{m['body_aw_mps2']:.3f} | {m['body_vdv_mps175']:.3f} | "
            f"{m['seat_peak_az_mps2']:.3f} | {m['seat_aw_mps2']:.3f} | "
            f"{m['seat_vdv_mps175']:.3f} | {np.degrees(m['roll_peak_rad']):.3f} | "
            f"{np.degrees(m['pitch_peak_rad']):.3f} | {m['peak_tyre_load_left_N']:.0f} / "
            f"{m['peak_tyre_load_right_N']:.0f} | {1e3 * m['lifted_time_left_s']:.0f} / "
            f"{1e3 * m['lifted_time_right_s']:.0f} |")
    return "\n".join(lines) + "\n(accelerations in m/s^2, VDV in m/s^1.75)\n"
