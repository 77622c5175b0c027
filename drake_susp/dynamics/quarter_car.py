"""Quarter-car rig for any independent hardpoint suspension.

The suspension's loop-closed linkage is loaded from its SDFormat file
(``sdf/<name>.sdf``) with Drake's :class:`~pydrake.multibody.parsing.Parser`
on a discrete SAP plant, ball constraints included.  The rig edits the
parsed XML in four places, and nothing else:

- the ``ground`` link becomes the sprung mass (the suspension file's static
  corner load ``load_cases.corner_mass`` less the linkage's own mass, so the
  static tyre load is the corner load) and its weld to the world a vertical prismatic joint
  ``chassis_bounce`` (kept as a weld with ``chassis_fixed=True``);
- the steering-rack slider is welded (steering held);
- the spring's free length is set so that the design pose is the static
  equilibrium under the corner load (the preload), computed from the
  constrained statics of the same plant (see :func:`_DesignLoads`);
- dampers are scaled by ``damper_scale`` (0 switches them off).

The wheel carrier gets the shared thin-disc tyre; its unloaded radius is the
data file's loaded radius plus the static deflection, so the design pose is
the loaded pose.  The road height input is measured from the design ground
plane (0 = design).

Frames: world W (ISO 8855, z up), design pose of the data file.  Units SI.
"""

import dataclasses
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field

import numpy as np
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import DiscreteContactApproximation, MultibodyPlant
from pydrake.multibody.tree import JacobianWrtVariable
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import VectorLogSink
from scipy.linalg import null_space

from drake_susp.core.errors import SimulationDivergedError, UsageError
from drake_susp.dynamics.log import SimulationLog, run_metadata
from drake_susp.dynamics.rig_data import RigSpec, load_rig_suspension, rig_spec_of
from drake_susp.dynamics.road import MakeRoadSource, parse_road_spec
from drake_susp.dynamics.tyre import (FloatingTyreForceSystem, TyreForceSystem, TyreParams,
                                      TyreWheel, thin_disc_contact)
from drake_susp.suspension.sdf_export import DRAKE_XMLNS, shipped_sdf_path
from drake_susp.suspension.sdf_model import read_sdf_constraints
from drake_susp.suspension.topology import GROUND, MakeTopology

__all__ = ["QuarterCarRig", "MakeQuarterCarDiagram", "LOG_COLUMNS", "RunQuarterCar",
           "QuarterCarRun", "RigRun", "AdvanceRig", "QuarterCarModes", "QuarterCarModalAnalysis",
           "DiscreteLinearizationFrequencies", "LinearizeQuarterCar", "fit_free_decay_hz",
           "rig_energy", "mechanical_energy", "linkage_mass", "lifted_positions", "motion_basis", "check_time_step", "BOUNCE_JOINT"]

BOUNCE_JOINT = "chassis_bounce"
_NS = f"{{{DRAKE_XMLNS}}}"
_G = 9.81


# -- SDF edits ---------------------------------------------------------------
def _rig_sdf_text(sdf_path, corner_mass, chassis_fixed, free_lengths, damper_scale,
                  joint_type="prismatic", joint_point=None, com=None, inertia=None):
    """The linkage SDF with the rig's edits (module docstring).  ``joint_type``:
    what replaces the ground's weld to the world (``prismatic`` along z,
    named BOUNCE_JOINT, or ``ball`` at ``joint_point`` [m, ground frame]);
    ``com`` [m] and ``inertia`` (3x3 about the COM [kg*m^2]) of the ground
    link, if given."""
    ET.register_namespace("drake", DRAKE_XMLNS)
    tree = ET.parse(sdf_path)
    model = tree.getroot().find("model")
    for link in model.findall("link"):
        if link.get("name") == GROUND:
            link.find("inertial/mass").text = repr(float(corner_mass))
            if com is not None:
                link.find("inertial/pose").text = " ".join(map(repr, map(float, com))) + \
                    " 0 0 0"
            if inertia is not None:
                I = np.asarray(inertia, float)
                for key, (i, j) in {"ixx": (0, 0), "iyy": (1, 1), "izz": (2, 2), "ixy": (0, 1),
                                    "ixz": (0, 2), "iyz": (1, 2)}.items():
                    link.find(f"inertial/inertia/{key}").text = repr(float(I[i, j]))
    for joint in model.findall("joint"):
        child = joint.findtext("child")
        if child == GROUND and joint.findtext("parent") == "world" and not chassis_fixed:
            joint.set("name", BOUNCE_JOINT if joint_type == "prismatic"
                      else f"{GROUND}_{joint_type}")
            joint.set("type", joint_type)
            if joint_type == "prismatic":
                axis = ET.SubElement(joint, "axis")
                ET.SubElement(axis, "xyz").text = "0 0 1"
                ET.SubElement(ET.SubElement(axis, "limit"), "effort").text = "0"
            else:
                joint.find("pose").text = " ".join(map(repr, map(float, joint_point))) + \
                    " 0 0 0 1.0"
        elif joint.get("name") == "steering_rack_slider":
            joint.set("type", "fixed")
            for axis in joint.findall("axis"):
                joint.remove(axis)
    tag = f"{_NS}linear_spring_damper"
    for e in model.findall(tag):
        name = e.get("name")
        if name in free_lengths:
            e.find(f"{tag}_free_length").text = repr(float(free_lengths[name]))
        damping = e.find(f"{tag}_damping")
        damping.text = repr(float(damping.text) * damper_scale)
    return ET.tostring(tree.getroot(), encoding="unicode")


def _parse(builder, text, time_step, finalize=True):
    """A discrete SAP plant in ``builder`` with the SDF ``text`` parsed
    (finalized unless ``finalize`` is False, for adding force elements)."""
    plant = builder.AddSystem(MultibodyPlant(time_step))
    plant.set_discrete_contact_approximation(DiscreteContactApproximation.kSap)
    # Output ports from the current state (the tyre reads the body poses);
    # the sampled-port bookkeeping costs ~30 % of a step here.
    plant.SetUseSampledOutputPorts(False)
    Parser(plant).AddModelsFromString(text, "sdf")
    if finalize:
        plant.Finalize()
    return plant


# -- statics ----------------------------------------------------------------
def _point_jacobian(plant, context, body_name, p_B):
    body = plant.GetBodyByName(body_name)
    return plant.CalcJacobianTranslationalVelocity(
        context, JacobianWrtVariable.kV, body.body_frame(), np.asarray(p_B, float),
        plant.world_frame(), plant.world_frame())


def _point_position(plant, context, body_name, p_B):
    body = plant.GetBodyByName(body_name)
    return plant.CalcPointsPositions(context, body.body_frame(), np.asarray(p_B, float),
                                     plant.world_frame()).ravel()


def _constraint_jacobian(plant, context, balls):
    return np.vstack([_point_jacobian(plant, context, b.body_A, b.p_AP)
                      - _point_jacobian(plant, context, b.body_B, b.p_BQ) for b in balls])


def _line(plant, context, s):
    """Length [m], unit vector P->Q and d(length)/dv row of spring-damper s."""
    P = _point_position(plant, context, s.body_A, s.p_AP)
    Q = _point_position(plant, context, s.body_B, s.p_BQ)
    L = np.linalg.norm(Q - P)
    u = (Q - P) / L
    dL = u @ (_point_jacobian(plant, context, s.body_B, s.p_BQ)
              - _point_jacobian(plant, context, s.body_A, s.p_AP))
    return L, u, dL


@dataclass
class _Tyre:
    """Thin-disc tyre on ``body``: wheel centre ``p_BW`` and spin axis
    ``a_B`` in the body frame, unloaded radius ``r0`` [m], radial
    stiffness ``k`` [N/m] and damping ``c`` [N*s/m], design ground height
    ``z0`` [m] (world)."""
    body: str
    p_BW: np.ndarray
    a_B: np.ndarray
    r0: float
    k: float
    c: float
    z0: float


def _wheel_geometry(X_WB, tyre):
    """Wheel centre [m] and unit spin axis (world) of ``tyre`` at body pose X_WB."""
    R = X_WB.rotation().matrix()
    a = R @ tyre.a_B
    return X_WB.translation() + R @ tyre.p_BW, a / np.linalg.norm(a)


def _contact_point(X_WB, tyre, radius):
    """Point of the wheel disc ``radius`` [m] below the centre in the wheel
    plane (world), from the shared thin-disc geometry."""
    W, a = _wheel_geometry(X_WB, tyre)
    return W + radius * thin_disc_contact(W, a, 0.0, radius).down_W


def AddTyre(builder, plant, tyre, floating=None):
    """Add the shared thin-disc tyre of ``tyre`` on ``plant`` and connect
    it.  On a floating carrier (``floating`` None: when the body is one) the
    tyre is :class:`FloatingTyreForceSystem` (one Python evaluation per
    step, generalized forces from the state vector), else
    :class:`TyreForceSystem` (spatial force from the body poses); both
    evaluate the same thin-disc functions.  Returns (radial force output
    port [N], road_z input port, road_zdot input port); road_z is measured
    from the design ground height ``tyre.z0`` (a constant added here)."""
    from pydrake.systems.primitives import Adder, ConstantVectorSource, Demultiplexer

    body = plant.GetBodyByName(tyre.body)
    wheel = TyreWheel(int(body.index()), tuple(tyre.p_BW), tuple(tyre.a_B),
                      TyreParams(tyre.k, tyre.c, tyre.r0), name=tyre.body)
    if floating is None:
        floating = body.is_floating_base_body() and body.has_quaternion_dofs()
    if floating:
        n_v = plant.num_velocities()
        sys = builder.AddSystem(FloatingTyreForceSystem(
            wheel, body.floating_positions_start(), body.floating_velocities_start_in_v(),
            plant.num_positions(), n_v))
        builder.Connect(plant.get_state_output_port(), sys.GetInputPort("state"))
        split = builder.AddSystem(Demultiplexer([n_v, 1, 1]))
        split.set_name("tyre_split")
        builder.Connect(sys.GetOutputPort("forces"), split.get_input_port())
        builder.Connect(split.get_output_port(0), plant.get_applied_generalized_force_input_port())
        force_port = split.get_output_port(1)
    else:
        sys = builder.AddSystem(TyreForceSystem(wheel))
        builder.Connect(plant.get_body_poses_output_port(), sys.GetInputPort("body_poses"))
        builder.Connect(plant.get_body_spatial_velocities_output_port(),
                        sys.GetInputPort("body_spatial_velocities"))
        builder.Connect(sys.GetOutputPort("spatial_forces"),
                        plant.get_applied_spatial_force_input_port())
        force_port = sys.GetOutputPort("contact_force_N")
    sys.set_name("tyre")
    ground = builder.AddSystem(ConstantVectorSource([tyre.z0]))
    ground.set_name("design_ground_height")
    add = builder.AddSystem(Adder(2, 1))
    builder.Connect(ground.get_output_port(), add.get_input_port(1))
    builder.Connect(add.get_output_port(), sys.GetInputPort("road_z"))
    return force_port, add.get_input_port(0), sys.GetInputPort("road_zdot")


def _DesignLoads(plant, context, balls, spring, tyre_body, C_W):
    """Spring tension T [N] and vertical tyre load W [N] that hold the
    design pose in static equilibrium: the generalized forces of gravity,
    spring and tyre have no component in the null space of the ball
    constraints (the rig's two free motions)."""
    J_c = _constraint_jacobian(plant, context, balls)
    N = null_space(J_c, rcond=1e-9)
    if N.shape[1] != 2:
        raise UsageError(f"the rig has {N.shape[1]} free motions at design, expected 2 "
                         "(body bounce and wheel travel)")
    tau_g = plant.CalcGravityGeneralizedForces(context)
    _, _, dL = _line(plant, context, spring)
    body = plant.GetBodyByName(tyre_body)
    X_WB = plant.EvalBodyPoseInWorld(context, body)
    J_C = _point_jacobian(plant, context, tyre_body, X_WB.inverse() @ C_W)
    A = np.column_stack([N.T @ (-dL), N.T @ J_C[2]])
    T, W = np.linalg.solve(A, -N.T @ tau_g)
    return float(T), float(W)


# -- the rig -----------------------------------------------------------------
@dataclass
class QuarterCarRig:
    """A built quarter-car Diagram and what its users need.

    ``diagram``; ``plant`` (discrete SAP MultibodyPlant); ``spec``
    (SuspensionSpec) and ``rig`` (RigSpec); ``time_step`` [s];
    ``chassis_fixed``; ``balls``/``springs`` (as read from the SDF, free
    lengths after preload); ``spring_name``; ``spring_tension_N`` at design
    (negative = compression); ``wheel_load_N`` static vertical tyre load;
    ``tyre`` (_Tyre); ``sprung_mass_kg``; ``q0`` design positions;
    ``loggers`` (name -> VectorLogSink); ``road_input`` (True when the
    diagram exports ``road_z``/``road_zdot`` input ports)."""
    diagram: object
    plant: object
    spec: object
    rig: RigSpec
    time_step: float
    chassis_fixed: bool
    balls: list
    springs: list
    spring_name: str
    spring_tension_N: float
    data_free_length_m: float
    wheel_load_N: float
    tyre: _Tyre
    sprung_mass_kg: float
    q0: np.ndarray
    loggers: dict
    road_input: bool
    road: object = None
    speed_mps: float = 0.0
    sdf_text: str = field(repr=False, default="")
    sdf_path: str = None

    def spring(self, name=None):
        name = name or self.spring_name
        return next(s for s in self.springs if s.name == name)


def _preloaded_spring(springs, spec):
    stiff = [s for s in springs if s.is_spring]
    if len(stiff) != 1:
        raise UsageError(f"{spec.source_file}: field 'force_elements': the quarter-car rig "
                         f"preloads exactly one spring; found {len(stiff)}")
    return stiff[0]


def MakeQuarterCarDiagram(model, rig=None, road=None, speed_mps=10.0, duration_s=None,
                          time_step=1e-3, damper_scale=1.0, tyre_damping_scale=1.0,
                          chassis_fixed=False, log_period=1e-3, sdf_path=None, payload_kg=0.0,
                          floating_tyre=None):
    """Build the quarter-car Diagram of suspension ``model``.

    ``model``: shipped suspension name or hardpoint YAML path (its
    ``load_cases.corner_mass`` and ``vehicle`` tyre are the rig data,
    :func:`~drake_susp.dynamics.rig_data.load_rig`); ``rig``: a RigSpec
    overriding them (e.g. Fallah's stiff wheel pad).
    ``road``: None exports vector input ports ``road_z`` and ``road_zdot``
    [m, m/s, from the design ground]; otherwise a RoadSpec or its text
    (:func:`~drake_susp.dynamics.road.parse_road_spec`), played at
    ``speed_mps`` [m/s] over ``duration_s`` [s] on the wheel's track.
    ``time_step`` [s] of the SAP plant; ``damper_scale`` multiplies every
    damper (0: off); ``chassis_fixed`` welds the sprung mass to the world
    (Fallah's rig); ``log_period`` [s] of the state and tyre loggers;
    ``sdf_path`` overrides the shipped SDFormat file; ``payload_kg`` is
    added to the sprung mass (derived from the corner load) after the
    preload is set (a static load
    increment, for sag checks).  ``tyre_damping_scale`` multiplies the
    tyre's radial damping.  ``floating_tyre`` (None: automatic) selects the
    tyre system (:func:`AddTyre`; False: the spatial-force one, for
    comparison).  Returns a
    :class:`QuarterCarRig`."""
    if not time_step > 0:
        raise UsageError(f"field 'dt': must be > 0 (ball constraints need a discrete plant), "
                         f"got {time_step}")
    spec = load_rig_suspension(rig.suspension if rig is not None else model)
    if spec.template != "independent":
        raise UsageError(f"{spec.source_file}: field 'template': the quarter-car rig takes an "
                         f"independent suspension, not '{spec.template}'")
    rig_spec = rig if rig is not None else rig_spec_of(spec, str(model))
    sdf_path = sdf_path or shipped_sdf_path(spec.name)
    balls, springs = read_sdf_constraints(sdf_path)
    spring = _preloaded_spring(springs, spec)
    wheel = spec.guided.wheels[0]
    topology = MakeTopology(spec)
    p_BW = topology.body(spec.guided.name).points[wheel.center_point]
    a_B = np.asarray(wheel.spin_axis, float)

    # Statics on the free rig: the preload and the tyre load at design.
    probe_builder = DiagramBuilder()
    probe = _parse(probe_builder, _rig_sdf_text(sdf_path, 1.0, False, {}, 1.0), time_step)
    ctx = probe.CreateDefaultContext()
    # The corner load is the whole rig's weight: the sprung mass is what the
    # linkage bodies leave of it.
    sprung_mass = rig_spec.corner_mass - linkage_mass(probe)
    if not sprung_mass > 0:
        raise UsageError(f"{rig_spec.source_file}: field 'load_cases.corner_mass': "
                         f"{rig_spec.corner_mass:g} kg does not exceed the linkage's own mass "
                         f"{linkage_mass(probe):.3g} kg")
    probe.GetBodyByName(GROUND).SetMass(ctx, sprung_mass)
    body = probe.GetBodyByName(spec.guided.name)
    X_WB = probe.EvalBodyPoseInWorld(ctx, body)
    tyre = _Tyre(spec.guided.name, p_BW, a_B, wheel.loaded_radius, rig_spec.tyre_stiffness,
                 rig_spec.tyre_damping * tyre_damping_scale, 0.0)
    C_W = _contact_point(X_WB, tyre, wheel.loaded_radius)
    T, W = _DesignLoads(probe, ctx, balls, spring, spec.guided.name, C_W)
    if W <= 0:
        raise UsageError(f"{rig_spec.source_file}: field 'load_cases.corner_mass': the design "
                         f"pose needs a "
                         f"tyre load of {W:.1f} N; the corner cannot stand on its tyre")
    L_design, _, _ = _line(probe, ctx, spring)
    free_length = L_design - T / spring.stiffness_N_per_m
    tyre.r0 = wheel.loaded_radius + W / tyre.k
    tyre.z0 = float(C_W[2])

    text = _rig_sdf_text(sdf_path, sprung_mass + payload_kg, chassis_fixed,
                         {spring.name: free_length}, damper_scale)
    builder = DiagramBuilder()
    plant = _parse(builder, text, time_step)
    plant.set_name("plant")
    tyre_force, z_in, zdot_in = AddTyre(builder, plant, tyre, floating_tyre)
    if road is None:
        builder.ExportInput(z_in, "road_z")
        builder.ExportInput(zdot_in, "road_zdot")
    else:
        if duration_s is None:
            raise UsageError("field 'duration': a road needs the run's duration")
        source = MakeRoadSource(builder, road, speed_mps, duration_s, tracks=(wheel.side,))
        z_port = source.GetOutputPort("road_z")
        zdot_port = source.GetOutputPort("road_zdot")
        builder.Connect(z_port, z_in)
        builder.Connect(zdot_port, zdot_in)
    loggers = {}
    road_spec = None if road is None else (
        parse_road_spec(road) if isinstance(road, str) else road)
    if road is not None:
        sink = builder.AddSystem(VectorLogSink(1, log_period))
        sink.set_name("log_road_z")
        builder.Connect(z_port, sink.get_input_port())
        loggers["road_z"] = sink
    for name, port in (("state", plant.get_state_output_port()),
                       ("tyre_force", tyre_force)):
        sink = builder.AddSystem(VectorLogSink(port.size(), log_period))
        sink.set_name(f"log_{name}")
        builder.Connect(port, sink.get_input_port())
        loggers[name] = sink
    diagram = builder.Build()
    rig_springs = [dataclasses.replace(
        d, free_length_m=free_length if d.name == spring.name else d.free_length_m,
        damping_N_s_per_m=d.damping_N_s_per_m * damper_scale) for d in springs]
    return QuarterCarRig(diagram, plant, spec, rig_spec, time_step, chassis_fixed, balls,
                         rig_springs, spring.name, T, spring.free_length_m, W, tyre,
                         sprung_mass + payload_kg, plant.GetDefaultPositions(), loggers,
                         road is None, road_spec, float(speed_mps), text, str(sdf_path))


# -- initial conditions, energy and checks ---------------------------------
def lifted_positions(plant, q, dz):
    """Positions ``q`` with the whole rig (sprung mass and linkage) moved up
    by ``dz`` [m]: the bounce joint and every free body's z."""
    q = np.array(q, float)
    if plant.HasJointNamed(BOUNCE_JOINT):
        q[plant.GetJointByName(BOUNCE_JOINT).position_start()] += dz
    for body_index in plant.GetFloatingBaseBodies():
        body = plant.get_body(body_index)
        q[body.floating_positions_start() + (6 if body.has_quaternion_dofs() else 5)] += dz
    return q


def motion_basis(rig, plant_context):
    """Generalized velocities of the loop-closed rig's free motions at
    ``plant_context``: columns per unit body z velocity and unit wheel-centre
    z velocity (only the latter for a chassis-fixed rig), from the null
    space of the ball constraints.  (n_v, 2) or (n_v, 1)."""
    plant = rig.plant
    N = null_space(_constraint_jacobian(plant, plant_context, rig.balls), rcond=1e-9)
    J_w = _point_jacobian(plant, plant_context, rig.tyre.body, rig.tyre.p_BW)[2]
    if rig.chassis_fixed:
        return N[:, :1] / (J_w @ N[:, 0])
    J_b = _point_jacobian(plant, plant_context, GROUND, np.zeros(3))[2]
    return N @ np.linalg.inv(np.vstack([J_b @ N, J_w @ N]))


def rig_energy(rig, plant_context, road_z=0.0):
    """Kinetic + gravity + spring + top-mount + tyre potential energy [J] of
    the rig at ``plant_context`` over a road at height ``road_z`` [m from
    design]."""
    E = mechanical_energy(rig.plant, plant_context, rig.springs)
    return E + 0.5 * rig.tyre.k * _tyre_deflection(rig, plant_context, road_z) ** 2


def mechanical_energy(plant, plant_context, springs):
    """Kinetic + gravity + spring-damper (``springs``: core.elements.SpringDamper list)
    + rpy-bushing potential energy [J] at ``plant_context``.  (Drake's
    CalcPotentialEnergy does not cover the rpy bushing.)"""
    from pydrake.math import RollPitchYaw
    from pydrake.multibody.tree import BodyIndex, ForceElementIndex, LinearBushingRollPitchYaw

    ctx = plant_context
    E = plant.CalcKineticEnergy(ctx)
    g = -plant.gravity_field().gravity_vector()[2]
    for i in range(1, plant.num_bodies()):
        body = plant.get_body(BodyIndex(i))
        E += body.default_mass() * g * (
            plant.EvalBodyPoseInWorld(ctx, body) @ body.default_com())[2]
    for s in springs:
        L, _, _ = _line(plant, ctx, s)
        E += 0.5 * s.stiffness_N_per_m * (L - s.free_length_m) ** 2
    for i in range(plant.num_force_elements()):
        f = plant.get_force_element(ForceElementIndex(i))
        if isinstance(f, LinearBushingRollPitchYaw):
            rpy = RollPitchYaw(f.frameC().CalcPose(ctx, f.frameA()).rotation()).vector()
            E += 0.5 * np.dot(f.torque_stiffness_constants(), rpy ** 2)
    return E


def _tyre_deflection(rig, plant_context, road_z):
    """Radial deflection [m] of the shared thin-disc tyre (0 when lifted off)."""
    body = rig.plant.GetBodyByName(rig.tyre.body)
    W, a = _wheel_geometry(rig.plant.EvalBodyPoseInWorld(plant_context, body), rig.tyre)
    return max(0.0, float(thin_disc_contact(W, a, rig.tyre.z0 + road_z,
                                            rig.tyre.r0).deflection_m))


def check_time_step(rig):
    """Refuse a time step too large for the stiffest element: every element's
    k/m must stay below (2/dt)^2 (the explicit stability bound of its
    oscillator).  Checked: the tyre on the unsprung mass and the spring's
    wheel rate on the unsprung mass.  Raises UsageError naming the
    element."""
    dt = rig.time_step
    m_u = linkage_mass(rig.plant)
    s = rig.spring()
    ctx = rig.plant.CreateDefaultContext()
    limit = (2.0 / dt) ** 2
    for name, k in (("tyre radial stiffness", rig.tyre.k), (f"spring '{s.name}'", s.stiffness_N_per_m)):
        if k / m_u > limit:
            raise UsageError(f"{rig.rig.source_file}: field 'dt': {dt:g} s is too large for the "
                             f"{name} ({k:.4g} N/m on {m_u:.3g} kg: k/m = {k / m_u:.4g} s^-2 "
                             f"> (2/dt)^2 = {limit:.4g}); use dt < {2 * np.sqrt(m_u / k):.3g} s")
    del ctx


def linkage_mass(plant):
    """Mass [kg] of every body of ``plant`` but the world and the chassis
    (``ground``): the corner's linkage, carrier and wheel."""
    ground = plant.GetBodyByName(GROUND)
    total = 0.0
    for i in range(1, plant.num_bodies()):
        b = plant.get_body(type(ground.index())(i))
        if b.index() != ground.index():
            total += b.default_mass()
    return total


# -- simulation --------------------------------------------------------------
#: Columns of a quarter-car log (SimulationLog), units in the names:
#: sprung-mass displacement from design, its velocity and acceleration; the
#: wheel centre's displacement and its travel relative to the body (bump
#: +); spring (with its own damping) and damper forces, compression +; tyre
#: force and contact flag; road height; the largest ball-constraint gap;
#: the rig's total energy.
LOG_COLUMNS = ("body_z_m", "body_vz_mps", "body_az_mps2", "wheel_z_m", "wheel_travel_m",
               "spring_force_N", "damper_force_N", "tyre_force_N", "in_contact_1", "road_z_m",
               "constraint_drift_m", "energy_J")


@dataclass
class RigRun:
    """A rig run: ``log`` (SimulationLog) and ``states`` (plant positions
    and velocities, one column per log sample, for animation)."""
    log: SimulationLog
    states: np.ndarray = field(repr=False)

    @property
    def columns(self):
        return self.log.columns

    @property
    def t_s(self):
        return self.log.t_s


#: A quarter-car run (log columns :data:`LOG_COLUMNS`).
QuarterCarRun = RigRun


def AdvanceRig(simulator, rig, duration, drift_limit_m, progress=None, label=None):
    """Advance ``simulator`` (of ``rig.diagram``) to ``duration`` [s] in
    50 ms chunks; after each, the plant state must be finite and the
    largest ball-constraint gap below ``drift_limit_m``, else
    SimulationDivergedError naming ``label``.  Returns the wall time [s]."""
    import time

    plant = rig.plant
    pctx = plant.GetMyContextFromRoot(simulator.get_context())
    chunks = max(1, int(round(duration / 0.05)))
    t_wall = time.perf_counter()
    for k in range(1, chunks + 1):
        simulator.AdvanceTo(duration * k / chunks)
        t = simulator.get_context().get_time()
        if not np.all(np.isfinite(plant.GetPositionsAndVelocities(pctx))):
            raise SimulationDivergedError(f"{label}: field 'state': the simulation diverged "
                                          f"at t = {t:.3f} s (NaN)")
        drift = _max_drift(rig, pctx)
        if drift > drift_limit_m:
            raise SimulationDivergedError(
                f"{label}: field 'constraint_drift': {drift * 1e3:.3g} mm at t = {t:.3f} s "
                f"exceeds {drift_limit_m * 1e3:g} mm; reduce dt")
        if progress is not None:
            progress(k, chunks)
    return time.perf_counter() - t_wall


def RunQuarterCar(rig, duration, dz0=0.0, progress=None, drift_limit_m=1e-3, wheel_vz0=0.0):
    """Simulate ``rig`` for ``duration`` [s] from the design pose lifted by
    ``dz0`` [m], the wheel centre moving up at ``wheel_vz0`` [m/s] (the
    body at rest; a consistent velocity of the closed linkage); exported
    road ports (``road=None``) are held flat.  Raises
    SimulationDivergedError on a non-finite state or a constraint drift over
    ``drift_limit_m`` (checked every 50 ms).  Returns a
    :class:`~drake_susp.dynamics.log.SimulationLog` with :data:`LOG_COLUMNS`
    sampled at the rig's log period; ``metadata['wall_time_s']`` is the
    simulation's wall time (post-processing excluded); returned in a
    :class:`QuarterCarRun` with the sampled plant states."""
    from pydrake.systems.analysis import Simulator

    if not (np.isfinite(duration) and duration > 0):
        raise UsageError(f"field 'duration': must be a finite number > 0, got {duration}")
    check_time_step(rig)
    diagram, plant = rig.diagram, rig.plant
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    plant_ctx = plant.GetMyMutableContextFromRoot(context)
    plant.SetPositions(plant_ctx, lifted_positions(plant, rig.q0, dz0))
    if wheel_vz0:
        B = motion_basis(rig, plant_ctx)
        plant.SetVelocities(plant_ctx, B[:, -1] * wheel_vz0)
    if rig.road_input:
        diagram.GetInputPort("road_z").FixValue(context, [0.0])
        diagram.GetInputPort("road_zdot").FixValue(context, [0.0])
    simulator.Initialize()
    wall = AdvanceRig(simulator, rig, duration, drift_limit_m, progress, rig.spec.name)
    t, columns, states = _signals(rig, simulator)
    meta = run_metadata(rig.spec.name, data_file=rig.spec.source_file,
                        parameters={"duration_s": duration, "dz0_m": dz0,
                                    "corner_load_kg": rig.rig.corner_mass,
                                    "sprung_mass_kg": rig.sprung_mass_kg,
                                    "tyre_stiffness_N_per_m": rig.tyre.k,
                                    "tyre_damping_Ns_per_m": rig.tyre.c,
                                    "chassis_fixed": rig.chassis_fixed,
                                    "speed_mps": rig.speed_mps,
                                    "spring_preload_N": -rig.spring_tension_N,
                                    "static_tyre_load_N": rig.wheel_load_N},
                        road=rig.road, dt_s=float(t[1] - t[0]) if t.size > 1 else None,
                        integrator={"name": "MultibodyPlant discrete SAP",
                                    "time_step_s": rig.time_step},
                        wall_time_s=wall)
    return RigRun(SimulationLog(t, columns, meta), states)


def _max_drift(rig, plant_ctx):
    plant = rig.plant
    return max(np.linalg.norm(_point_position(plant, plant_ctx, b.body_A, b.p_AP)
                              - _point_position(plant, plant_ctx, b.body_B, b.p_BQ))
               for b in rig.balls)


def _signals(rig, simulator):
    """Post-process the logged states into :class:`QuarterCarResult` columns."""
    plant, diagram = rig.plant, rig.diagram
    context = simulator.get_context()
    log = rig.loggers["state"].FindLog(context)
    t = log.sample_times()
    X = log.data()
    F_t = rig.loggers["tyre_force"].FindLog(context).data()[0]
    Z_r = rig.loggers["road_z"].FindLog(context).data()[0] if "road_z" in rig.loggers \
        else np.zeros(t.size)
    ctx = plant.CreateDefaultContext()
    n_q = plant.num_positions()
    body = plant.GetBodyByName(rig.tyre.body)
    ground = plant.GetBodyByName(GROUND)
    s = rig.spring()
    dampers = [d for d in rig.springs if d.damping_N_s_per_m > 0]
    cols = {k: np.zeros(t.size) for k in LOG_COLUMNS}
    plant.SetPositions(ctx, rig.q0)
    z_b0 = plant.EvalBodyPoseInWorld(ctx, ground).translation()[2]
    W0 = (plant.EvalBodyPoseInWorld(ctx, body) @ rig.tyre.p_BW)[2]
    for i in range(t.size):
        plant.SetPositionsAndVelocities(ctx, X[:, i])
        zb = plant.EvalBodyPoseInWorld(ctx, ground).translation()[2] - z_b0
        vb = plant.EvalBodySpatialVelocityInWorld(ctx, ground).translational()[2]
        zw = (plant.EvalBodyPoseInWorld(ctx, body) @ rig.tyre.p_BW)[2] - W0
        zr = Z_r[i]
        v = X[n_q:, i]
        L, _, dL = _line(plant, ctx, s)
        cols["body_z_m"][i] = zb
        cols["body_vz_mps"][i] = vb
        cols["wheel_z_m"][i] = zw
        cols["wheel_travel_m"][i] = zw - zb
        cols["spring_force_N"][i] = -(s.stiffness_N_per_m * (L - s.free_length_m)
                                      + s.damping_N_s_per_m * (dL @ v))
        cols["damper_force_N"][i] = -sum(d.damping_N_s_per_m * (_line(plant, ctx, d)[2] @ v)
                                         for d in dampers if not d.is_spring)
        cols["road_z_m"][i] = zr
        cols["constraint_drift_m"][i] = _max_drift(rig, ctx)
        cols["energy_J"][i] = rig_energy(rig, ctx, zr)
    cols["body_az_mps2"] = np.gradient(cols["body_vz_mps"], t) if t.size > 1 else 0 * t
    cols["tyre_force_N"] = np.asarray(F_t, float)
    cols["in_contact_1"] = (cols["tyre_force_N"] > 0).astype(float)
    return t, cols, X


# -- modal analysis of the loop-closed rig ------------------------------------
@dataclass
class QuarterCarModes:
    """Undamped modes of the rig about the design pose, in the coordinates
    (body z, wheel-centre z) [m].

    ``frequencies_hz`` (bounce, wheel hop), ``mass_matrix`` [kg] (the
    plant's mass matrix reduced onto the two free motions of the loop-closed
    linkage), ``stiffness_matrix`` [N/m] (wheel rate ``wheel_rate_N_per_m``
    from the kinematic spring motion ratio with its geometric term, in series
    with the tyre rate), ``spring_motion_ratio`` and its derivative
    ``dMR_ds_per_m``."""
    frequencies_hz: np.ndarray
    mass_matrix: np.ndarray
    stiffness_matrix: np.ndarray
    wheel_rate_N_per_m: float
    spring_motion_ratio: float
    dMR_ds_per_m: float


def spring_motion_ratio(spec, spring_name, h=1e-3):
    """Spring motion ratio MR = dl/ds and dMR/ds [1/m] at design, from a
    kinematic sweep of ``spec`` (central differences over +-``h`` [m])."""
    from drake_susp.kinematics.sweep import RunKinematicSweep
    from drake_susp.suspension.model import MakeSuspensionModel

    model = MakeSuspensionModel(spec)
    cols = RunKinematicSweep(model, np.array([-h, 0.0, h]), poses=False).columns
    key = "spring_motion_ratio" if "spring_motion_ratio" in cols else \
        f"{spring_name}_motion_ratio"
    mr = cols[key]            # rows: -h, design, +h
    return float(mr[1]), float((mr[2] - mr[0]) / (2 * h))


def QuarterCarModalAnalysis(rig):
    """Modes of ``rig`` (a free, not chassis-fixed, QuarterCarRig): the
    plant's mass matrix on the null space of the ball constraints, and the
    kinematic wheel rate.  Independent of the time stepping."""
    from drake_susp.kinematics.metrics import wheel_rate

    if rig.chassis_fixed:
        raise UsageError("modal analysis needs the free (not chassis-fixed) rig")
    plant = rig.plant
    ctx = plant.CreateDefaultContext()
    plant.SetPositions(ctx, rig.q0)
    B = motion_basis(rig, ctx)
    M = B.T @ plant.CalcMassMatrix(ctx) @ B
    s = rig.spring()
    MR, dMR = spring_motion_ratio(rig.spec, s.name)
    K_w = float(wheel_rate(s.stiffness_N_per_m, MR, rig.spring_tension_N, dMR))
    K = np.array([[K_w, -K_w], [-K_w, K_w + rig.tyre.k]])
    w2 = np.sort(np.real(np.linalg.eigvals(np.linalg.solve(M, K))))
    return QuarterCarModes(np.sqrt(w2) / (2 * np.pi), M, K, K_w, MR, dMR)


def fit_free_decay_hz(t, x, n_modes=2):
    """Natural frequencies [Hz] of a free decay: a linear map fitted by least
    squares to the sampled states ``x`` (rows: coordinates and their rates,
    columns: samples at uniform ``t``), x[k+1] = A x[k]; the undamped
    frequencies |ln(lambda)|/(2 pi dt) of A, lowest first."""
    X0, X1 = x[:, :-1], x[:, 1:]
    A = X1 @ np.linalg.pinv(X0)
    dt = t[1] - t[0]
    s = np.log(np.linalg.eigvals(A).astype(complex)) / dt
    s = s[np.imag(s) > 0]
    return np.sort(np.abs(s))[:n_modes] / (2 * np.pi)


def DiscreteLinearizationFrequencies(diagram, root_context, time_step, min_modulus=0.5):
    """Natural frequencies [Hz] from Drake's linearisation of a discrete
    Diagram at ``root_context`` (an equilibrium; inputs fixed): ``Linearize``
    (AutoDiff through the SAP step; the plant's output ports unsampled)
    gives x[k+1] = A x[k]; each oscillatory eigenvalue lambda with |lambda|
    > ``min_modulus`` (the constraint-regularisation modes decay within a
    step and are dropped) gives |ln(lambda)| / (2 pi dt).  Sorted."""
    from pydrake.systems.framework import InputPortSelection, OutputPortSelection
    from pydrake.systems.primitives import Linearize

    lin = Linearize(diagram, root_context, InputPortSelection.kNoInput,
                    OutputPortSelection.kNoOutput, equilibrium_check_tolerance=1e-6)
    lam = np.linalg.eigvals(lin.A()).astype(complex)
    s = np.log(lam) / time_step
    keep = (np.imag(s) > 0) & (np.abs(lam) > min_modulus)
    return np.sort(np.abs(s[keep])) / (2 * np.pi)


def LinearizeQuarterCar(rig, settle_s=4.0):
    """Frequencies [Hz] of ``rig`` (road inputs exported) from Drake's
    linearisation about its discrete static equilibrium: a copy of the rig
    with 3x dampers settles for ``settle_s`` from design, its state is
    loaded into ``rig``.  Returns (frequencies, equilibrium state)."""
    from pydrake.systems.analysis import Simulator

    damped = MakeQuarterCarDiagram(rig.spec.name, rig=rig.rig, time_step=rig.time_step,
                                   damper_scale=3.0, sdf_path=rig.sdf_path,
                                   chassis_fixed=rig.chassis_fixed)
    sim = Simulator(damped.diagram)
    ctx = sim.get_mutable_context()
    for d, c in ((damped, ctx),):
        d.diagram.GetInputPort("road_z").FixValue(c, [0.0])
        d.diagram.GetInputPort("road_zdot").FixValue(c, [0.0])
    sim.AdvanceTo(settle_s)
    x_eq = damped.plant.GetPositionsAndVelocities(damped.plant.GetMyContextFromRoot(ctx))
    root = rig.diagram.CreateDefaultContext()
    rig.diagram.GetInputPort("road_z").FixValue(root, [0.0])
    rig.diagram.GetInputPort("road_zdot").FixValue(root, [0.0])
    rig.plant.SetPositionsAndVelocities(rig.plant.GetMyMutableContextFromRoot(root), x_eq)
    return DiscreteLinearizationFrequencies(rig.diagram, root, rig.time_step), x_eq
