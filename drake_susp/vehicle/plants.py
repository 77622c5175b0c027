"""Drake MultibodyPlant models of the Kunchev-Pavlov arm-suspension schemes.

Each model is a continuous-time tree MultibodyPlant. The sprung mass moves on
a chain PrismaticJoint (z0) -> RevoluteJoint (phi0) -> RevoluteJoint (psi0)
(Fig. 6: PrismaticJoint y0 -> PrismaticJoint z0 -> RevoluteJoint theta0 ->
phi0 -> psi0), through massless intermediate links; there is no free body.

Frames and signs (the paper's generalized coordinates, so the matrices
compare entry by entry):
  * World and body axes are ISO 8855: x forward, y left, z up. The world
    origin is the sprung CG at the design pose, where every frame is
    parallel to the world.
  * z0, y0: sprung CG displacement, up / left positive [m].
  * phi (roll, phi0 and the transverse arms' phi1..phi4 and beam phi3):
    right-handed about +x [rad] (right side goes down).
  * psi (pitch, psi0, trailing arms psi3, psi4, power unit psid): right-handed
    about -y, i.e. nose up positive [rad]. The paper writes z = z0 + x*psi0
    (eqs. 13, 17, 20) which is a rotation about -y in ISO axes.
  * theta0 (yaw, Fig. 6): right-handed about -z [rad] (the paper's M6 has the
    front arms' lateral velocity y0' - Lf*theta0').
  * z1..z4, y1..y4 (Fig. 6): arm pivot displacement relative to the body,
    up and outboard positive [m].
  * zd, zd1..zdN (Figs. 4, 5): power unit / seat displacement relative to
    the body, DOWN positive [m] (paper eqs. 83, 86-88: "Hd - zd").
  * z3 (Fig. 3): beam displacement relative to the body, up positive [m].
  * Quarter car: z_s, z_u absolute heights, up positive [m].

Paper numbering of the corners: 1 front right, 2 front left, 3 rear right,
4 rear left.

Force elements:
  * main springs + dampers, power unit mounts, seat supports and (Fig. 6)
    lateral tyres: drake LinearSpringDamper along a line that is vertical
    (lateral) at the design pose; preloaded through its free length so that
    the design pose is the static equilibrium under gravity;
  * vertical tyres: the thin-disc tyre of drake_susp.vehicle.tyre (the one
    tyre model of every plant). The wheel centre sits R_k above the design
    contact point on the arm (beam, wheel), the spin axis is the body's y
    axis, and the unloaded radius is R_k + F0/c_gz (F0 the static tyre
    load), so the contact point is the lowest point of the disc, not a
    material point of the arm. The tyre forces enter the plant as
    ExternallyAppliedSpatialForce from a TyreForceSystem in the Diagram
    (MakeVehicleDiagram) and, for the exact linearisation, through
    AddTyreForces (the same code on the AutoDiff plant). In the unstressed
    (gravity-off) plant the tyre is bilateral, so K_elastic keeps c_gz;
  * rubber-metal bushings (Fig. 6): PrismaticSpring on the pivot joints;
  * anti-roll bars: the paper's massless equivalent spring, whose deflection
    is the difference of the vertical displacements, relative to the body, of
    the two link points (eqs. 64, 68). It couples three bodies, which no
    Drake force element does, so it is a linear generalized spring
    tau = -c*g*g^T*q whose gradient g is computed from Drake point Jacobians
    at the design pose, added in a Diagram (MakeVehicleDiagram) through the
    plant's applied-generalized-force input.

Before the thin-disc tyre, the vertical tyre was a LinearSpringDamper on a
material point of the arm R_k below the wheel centre; on a trailing arm that
gave a spurious geometric stiffness -F0·R_k (see docs/ride.md).
"""

from dataclasses import dataclass, field

import numpy as np
from pydrake.math import RigidTransform
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import (
    BodyIndex,
    FixedOffsetFrame,
    JacobianWrtVariable,
    LinearSpringDamper,
    PrismaticJoint,
    PrismaticSpring,
    RevoluteJoint,
    RotationalInertia,
    SpatialInertia,
)
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import Adder, MatrixGain

from drake_susp.core.elements import AntiRollBar, JointSpring, SpringDamper
from drake_susp.core.errors import SuspensionDataError, drake_model_errors
from drake_susp.vehicle.tyre import TyreForceSystem, TyreParams, TyreWheel, tyre_wrench
from drake_susp.vehicle.params import (
    COORDINATES,
    VehicleParameters,
    as_vehicle_parameters,
    paper_coordinates,
    seat_position,
)

__all__ = [
    "VehicleLayout",
    "VehiclePlant",
    "MakeVehicleLayout",
    "MakeVehiclePlant",
    "MakeVehicleDiagram",
    "AddTyreForces",
    "COORDINATES",
]

WORLD = "world"
X, Y, Z = np.eye(3)

@dataclass
class LayoutBody:
    """A rigid body. ``category`` feeds the modal energy shares."""

    name: str
    mass: float = 0.0                     # [kg]; 0 = massless link
    inertia: tuple = (0.0, 0.0, 0.0)      # central principal inertia, body axes [kg m^2]
    p_com: tuple = (0.0, 0.0, 0.0)        # CG in the body frame [m]
    category: str = "link"                # body | arm | beam | power_unit | seat | link
    axle: str = ""                        # front | rear (arms, beam)
    side: int = 0                         # +1 left, -1 right (arms)


@dataclass
class LayoutJoint:
    """A 1-DOF joint; the body frame of ``child`` sits at the joint origin."""

    coordinate: str                       # paper name, or "" for none
    kind: str                             # prismatic | revolute
    parent: str
    child: str
    p_parent: tuple                       # joint origin in the parent body frame [m]
    axis: tuple                           # joint axis (parent axes)


def _spring(name, role, body_A, p_AP, body_B, p_BQ, stiffness, damping, **kwargs):
    """A SpringDamper of the layout ([m], [N/m], [N*s/m]); the free length
    follows from the preload when the plant is built."""
    return SpringDamper(name, body_A, p_AP, body_B, p_BQ, stiffness_N_per_m=stiffness,
                        damping_N_s_per_m=damping, role=role, **kwargs)


@dataclass
class VehicleLayout:
    """Drake-independent description of one scheme at its design pose.

    Attributes:
        scheme: the scheme name.
        coordinates: generalized coordinates in the paper's order.
        bodies, joints, springs, joint_springs, links: the model pieces.
        wheels: wheel names in road-input order (FR, FL, RR, RL; quarter car: W).
        gravity: g [m/s^2].
    """

    scheme: str
    coordinates: tuple
    bodies: list = field(default_factory=list)
    joints: list = field(default_factory=list)
    springs: list = field(default_factory=list)
    joint_springs: list = field(default_factory=list)
    links: list = field(default_factory=list)
    wheels: tuple = ()
    gravity: float = 9.80665

    def origin(self, name):
        """Design-pose world position of the body frame origin [m]."""
        if name == WORLD:
            return np.zeros(3)
        j = next(j for j in self.joints if j.child == name)
        return self.origin(j.parent) + np.asarray(j.p_parent, float)

    def point(self, body, p):
        """Design-pose world position of point p of ``body`` [m]."""
        return self.origin(body) + np.asarray(p, float)


def _chain(layout, parent, child, p_parent, dofs, child_body):
    """Add a serial chain of 1-DOF joints (massless links in between)."""
    prev = parent
    for k, (coord, kind, axis) in enumerate(dofs):
        last = k == len(dofs) - 1
        name = child if last else f"{child}_link{k}"
        if not last:
            layout.bodies.append(LayoutBody(name))
        layout.joints.append(LayoutJoint(coord, kind, prev, name,
                                       p_parent if k == 0 else (0.0, 0.0, 0.0), axis))
        prev = name
    layout.bodies.append(child_body)


def _add_tyre(layout, v, body, p_contact, wheel, radius, lateral=False):
    zline = v["Lgz"]
    pw = layout.point(body, p_contact)
    layout.springs.append(_spring(
        f"tyre_{wheel}", "tyre", WORLD, tuple(pw - zline * Z), body, tuple(p_contact),
        v["cgz"], 0.0, wheel=wheel, parameter="cgz", radius_m=float(radius)))
    if lateral:
        side = 1.0 if wheel.endswith("L") else -1.0
        layout.springs.append(_spring(
            f"tyre_lateral_{wheel}", "tyre_lateral", WORLD, tuple(pw + side * v["Lgy"] * Y),
            body, tuple(p_contact), v["cgy"], 0.0, preloadable=False, wheel=wheel,
            parameter="cgy"))


def _transverse_arm(layout, v, axle, side, index, bushings=False):
    """Transverse arm `index` (1..4) pivoting about x at (x, side*b, -H)."""
    f = axle == "front"
    s = float(side)
    x = v["Lf"] if f else -v["Lb"]
    b = v["bf"] if f else v["bb"]
    sfx = "f" if f else "b"
    lm, lc, ls, bk, R = (v[f"Lmp{sfx}"], v[f"Lc{sfx}"], v[f"Ls{sfx}"], v[f"bk{sfx}"],
                         v[f"Rk{sfx}"])
    name = f"arm{index}"
    wheel = ("F" if f else "R") + ("L" if side > 0 else "R")
    body = LayoutBody(name, v["mp"], (v[f"Jpx{sfx}"], v[f"Jpy{sfx}"], v[f"Jpz{sfx}"]),
                    (0.0, s * lm, 0.0), "arm", axle, side)
    dofs = []
    if bushings:
        dofs += [(f"z{index}", "prismatic", tuple(Z)), (f"y{index}", "prismatic", tuple(s * Y))]
    dofs.append((f"phi{index}", "revolute", tuple(X)))
    _chain(layout, "body", name, (x, s * b, -v["H"]), dofs, body)
    h = v[f"hc{sfx}"]
    layout.springs.append(_spring(
        f"spring_{wheel}", "spring", "body", (x, s * (b + lc), -v["H"] + h), name,
        (0.0, s * lc, 0.0), v[f"cr{sfx}"], v[f"betar{sfx}"], parameter=f"cr{sfx}"))
    _add_tyre(layout, v, name, (0.0, s * bk, -R), wheel, R, lateral=bushings)
    if bushings:
        for c in (f"z{index}", f"y{index}"):
            layout.joint_springs.append(JointSpring(
                f"bushing_{c}", c, v["ct"], preloadable=c.startswith("z"), parameter="ct"))
    return name, (0.0, s * ls, 0.0)


def _trailing_arm(layout, v, side, index):
    """Rear trailing arm `index` (3, 4) pivoting about -y at (-Lb, side*bb, -H)."""
    s = float(side)
    name = f"arm{index}"
    wheel = "RL" if side > 0 else "RR"
    body = LayoutBody(name, v["mp"], (v["Jpxb"], v["Jpyb"], v["Jpzb"]),
                    (-v["Lmpb"], 0.0, 0.0), "arm", "rear", side)
    _chain(layout, "body", name, (-v["Lb"], s * v["bb"], -v["H"]),
           [(f"psi{index}", "revolute", tuple(-Y))], body)
    layout.springs.append(_spring(
        f"spring_{wheel}", "spring", "body",
        (-v["Lb"] - v["Lcb"], s * v["bb"], -v["H"] + v["hcb"]), name,
        (-v["Lcb"], 0.0, 0.0), v["crb"], v["betarb"], parameter="crb"))
    _add_tyre(layout, v, name, (-v["Lkb"], s * v["bkb"], -v["Rkb"]), wheel, v["Rkb"])
    return name, (-v["Lsb"], 0.0, 0.0)


def _sprung_body(layout, v, lateral_yaw=False):
    body = LayoutBody("body", v["m0"], (v["J0x"], v["J0y"], v["J0z"]), category="body")
    dofs = []
    if lateral_yaw:
        dofs.append(("y0", "prismatic", tuple(Y)))
    dofs.append(("z0", "prismatic", tuple(Z)))
    if lateral_yaw:
        dofs.append(("theta0", "revolute", tuple(-Z)))
    dofs += [("phi0", "revolute", tuple(X)), ("psi0", "revolute", tuple(-Y))]
    _chain(layout, WORLD, "body", (0.0, 0.0, 0.0), dofs, body)


def MakeVehicleLayout(params):
    """Build the VehicleLayout of a VehicleParameters set (no Drake objects)."""
    v = params.values
    scheme = params.scheme
    if scheme == "quarter_car":
        return _quarter_car_layout(v)
    layout = VehicleLayout(scheme, paper_coordinates(params), wheels=("FR", "FL", "RR", "RL"),
                           gravity=v["g"])
    _sprung_body(layout, v, lateral_yaw=scheme == "kunchev_fig6")
    bush = scheme == "kunchev_fig6"
    a1, l1 = _transverse_arm(layout, v, "front", -1, 1, bush)
    a2, l2 = _transverse_arm(layout, v, "front", +1, 2, bush)
    layout.links.append(AntiRollBar("arb_front", a1, l1, a2, l2, v["csf"]))
    if scheme in ("kunchev_fig1", "kunchev_fig4", "kunchev_fig5"):
        a3, l3 = _trailing_arm(layout, v, -1, 3)
        a4, l4 = _trailing_arm(layout, v, +1, 4)
        layout.links.append(AntiRollBar("arb_rear", a3, l3, a4, l4, v["csb"]))
    elif scheme in ("kunchev_fig2", "kunchev_fig6"):
        a3, l3 = _transverse_arm(layout, v, "rear", -1, 3, bush)
        a4, l4 = _transverse_arm(layout, v, "rear", +1, 4, bush)
        layout.links.append(AntiRollBar("arb_rear", a3, l3, a4, l4, v["csb"]))
    elif scheme == "kunchev_fig3":
        _beam_axle(layout, v)
    if scheme == "kunchev_fig4":
        _power_unit(layout, v)
    if scheme == "kunchev_fig5":
        _seats(layout, v, params.seats)
    return layout


def _beam_axle(layout, v):
    body = LayoutBody("beam", v["mgr"], (v["Jgrx"], v["Jgry"], v["Jgrx"]), category="beam",
                    axle="rear")
    _chain(layout, "body", "beam", (-v["Lb"], 0.0, -v["H"]),
           [("z3", "prismatic", tuple(Z)), ("phi3", "revolute", tuple(X))], body)
    for s, wheel in ((-1.0, "RR"), (1.0, "RL")):
        layout.springs.append(_spring(
            f"spring_{wheel}", "spring", "body", (-v["Lb"], s * v["Lcb"], -v["H"] + v["hcb"]),
            "beam", (0.0, s * v["Lcb"], 0.0), v["crb"], v["betarb"], parameter="crb"))
        _add_tyre(layout, v, "beam", (0.0, s * v["bkb"], -v["Rkb"]), wheel, v["Rkb"])
    layout.links.append(AntiRollBar("arb_rear", "beam", (0.0, -v["Lsb"], 0.0), "beam",
                                 (0.0, v["Lsb"], 0.0), v["csb"]))


def _power_unit(layout, v):
    body = LayoutBody("power_unit", v["md"], (v["Jd"], v["Jd"], v["Jd"]), category="power_unit")
    _chain(layout, "body", "power_unit", (v["Ld"], 0.0, v["Hd"]),
           [("zd", "prismatic", tuple(-Z)), ("phid", "revolute", tuple(X)),
            ("psid", "revolute", tuple(-Y))], body)
    k = 0
    for sx in (1.0, -1.0):
        for sy in (-1.0, 1.0):
            k += 1
            layout.springs.append(_spring(
                f"mount_{k}", "mount", "body",
                (v["Ld"] + sx * v["ld"], sy * v["bd"], v["Hd"] - v["hde"]), "power_unit",
                (sx * v["ld"], sy * v["bd"], 0.0), v["cde"], v["betade"], parameter="cde"))


def _seats(layout, v, seats):
    for i, seat in enumerate(seats, start=1):
        x, y = seat_position(v, seat)
        name = f"seat{i}"
        body = LayoutBody(name, seat["md"], (seat["Jd"], seat["Jd"], seat["Jd"]), category="seat")
        _chain(layout, "body", name, (x, y, seat["Hd"]), [(f"zd{i}", "prismatic", tuple(-Z))],
               body)
        layout.springs.append(_spring(
            f"seat_{i}", "seat", "body", (x, y, seat["Hd"] - v["hds"]), name, (0.0, 0.0, 0.0),
            seat["cd"], seat["betad"], parameter=f"cd{i}"))


def _quarter_car_layout(v):
    layout = VehicleLayout("quarter_car", COORDINATES["quarter_car"], wheels=("W",),
                           gravity=v["g"])
    layout.bodies.append(LayoutBody("body", v["m_s"], (1.0, 1.0, 1.0), category="body"))
    layout.joints.append(LayoutJoint("z_s", "prismatic", WORLD, "body", (0.0, 0.0, 0.0), tuple(Z)))
    layout.bodies.append(LayoutBody("wheel", v["m_u"], (0.1, 0.1, 0.1), category="arm",
                                  axle="front", side=0))
    layout.joints.append(LayoutJoint("z_u", "prismatic", WORLD, "wheel", (0.0, 0.0, -v["L_s"]),
                                   tuple(Z)))
    layout.springs.append(_spring("spring_W", "spring", "body", (0.0, 0.0, 0.0), "wheel",
                                  (0.0, 0.0, 0.0), v["k_s"], v["c_s"], parameter="k_s"))
    # the wheel only translates, so any radius gives the same tyre; use L_t
    layout.springs.append(_spring("tyre_W", "tyre", WORLD,
                                  (0.0, 0.0, -v["L_s"] - v["L_t"]), "wheel", (0.0, 0.0, 0.0),
                                  v["k_t"], v["c_t"], wheel="W", parameter="k_t",
                                  radius_m=v["L_t"]))
    return layout


@dataclass
class VehiclePlant:
    """A finalized plant plus the bookkeeping that maps it to the paper.

    Attributes:
        plant: continuous-time MultibodyPlant (time step 0), finalized.
        layout: the VehicleLayout it was built from.
        params: the VehicleParameters.
        q_index: for each paper coordinate, its index in Drake's q (and v).
        bodies: name -> drake RigidBody.
        spring_elements: spring name -> LinearSpringDamper (not the tyres).
        design_lengths: spring name -> length at the design pose [m].
        tyres: TyreWheel per vertical tyre, in ``layout.wheels`` order.
        tyre_road_z: design road height under each of them [m] (the road
            input u is added to it).
        preloads: element name -> preload (spring tension [N], positive
            pulls the ends together; joint spring force [N]).
        gravity_on: whether the gravity field is on.
    """

    plant: MultibodyPlant
    layout: VehicleLayout
    params: VehicleParameters
    q_index: np.ndarray
    bodies: dict
    spring_elements: dict
    design_lengths: dict
    preloads: dict
    gravity_on: bool
    tyres: tuple = ()
    tyre_road_z: np.ndarray = None

    @property
    def coordinates(self):
        return self.layout.coordinates

    @property
    def num_dof(self):
        return len(self.layout.coordinates)

    def drake_to_paper_matrix(self, A):
        """Reorder an (n, n) Drake-ordered matrix into the paper's order."""
        i = self.q_index
        return np.asarray(A)[np.ix_(i, i)]


def _spring_length(layout, s):
    return float(np.linalg.norm(layout.point(s.body_B, s.p_BQ) - layout.point(s.body_A, s.p_AP)))


def MakeVehiclePlant(params, *, gravity=True, preloads=None):
    """Build the continuous tree MultibodyPlant of a scheme.

    Args:
        params: VehicleParameters, or a shipped model name / file path.
        gravity: gravity field on (g from the parameters) or off.
        preloads: element name -> preload, see ``VehiclePlant.preloads``;
            None means every element is unstressed at the design pose.

    Returns: VehiclePlant (finalized).  Drake's own errors for a model it
    rejects become a SuspensionDataError naming the parameter file.
    """
    params = as_vehicle_parameters(params)
    with drake_model_errors(params.path):
        return _BuildVehiclePlant(params, gravity, preloads)


def _BuildVehiclePlant(params, gravity, preloads):
    layout = MakeVehicleLayout(params)
    preloads = dict(preloads or {})
    plant = MultibodyPlant(0.0)
    bodies = {WORLD: plant.world_body()}
    for b in layout.bodies:
        if b.mass > 0.0:
            M = SpatialInertia.MakeFromCentralInertia(
                b.mass, np.asarray(b.p_com, float), RotationalInertia(*b.inertia))
        else:
            M = SpatialInertia.Zero()
        bodies[b.name] = plant.AddRigidBody(b.name, M)
    joints = {}
    for k, j in enumerate(layout.joints):
        parent = bodies[j.parent]
        frame = plant.AddFrame(FixedOffsetFrame(
            f"{j.child}_joint_frame", parent.body_frame(), RigidTransform(np.asarray(j.p_parent,
                                                                                    float))))
        cls = PrismaticJoint if j.kind == "prismatic" else RevoluteJoint
        name = j.coordinate or f"joint{k}"
        joints[name] = plant.AddJoint(cls(name, frame, bodies[j.child].body_frame(),
                                          np.asarray(j.axis, float)))
    springs, lengths, tyres = {}, {}, {}
    for s in layout.springs:
        length = _spring_length(layout, s)
        if length <= 0.0:
            raise SuspensionDataError(params.path, s.name, "spring end points coincide")
        lengths[s.name] = length
        tension = preloads.get(s.name, 0.0)
        if s.role == "tyre":
            tyres[s.wheel] = _tyre_wheel(params, s, bodies, tension, unilateral=gravity)
            continue
        if tension != 0.0 and not s.is_spring:
            raise SuspensionDataError(
                params.path, s.parameter or s.name,
                f"{s.name}: a zero-stiffness spring cannot carry a preload of {tension:.4g} N")
        free = length - tension / s.stiffness_N_per_m if s.is_spring else length
        if free <= 0.0:
            raise SuspensionDataError(
                params.path, s.name,
                f"preload {tension:.4g} N needs a free length <= 0; increase its line length")
        springs[s.name] = plant.AddForceElement(LinearSpringDamper(
            bodies[s.body_A], np.asarray(s.p_AP, float), bodies[s.body_B],
            np.asarray(s.p_BQ, float), free, s.stiffness_N_per_m, s.damping_N_s_per_m))
    for js in layout.joint_springs:
        force = preloads.get(js.name, 0.0)
        if force != 0.0 and not js.stiffness_N_per_m > 0:
            raise SuspensionDataError(
                params.path, js.parameter or js.name,
                f"{js.name}: a zero-stiffness spring cannot carry a preload of {force:.4g} N")
        k = js.stiffness_N_per_m
        nominal = force / k if k > 0 else 0.0
        plant.AddForceElement(PrismaticSpring(joints[js.joint], nominal, k))
    if gravity:
        plant.mutable_gravity_field().set_gravity_vector([0.0, 0.0, -layout.gravity])
    else:
        plant.mutable_gravity_field().set_gravity_vector([0.0, 0.0, 0.0])
    plant.Finalize()
    q_index = np.array([joints[c].position_start() for c in layout.coordinates], dtype=int)
    vi = np.array([joints[c].velocity_start() for c in layout.coordinates], dtype=int)
    if plant.num_positions() != len(layout.coordinates) or not np.array_equal(q_index, vi):
        raise AssertionError("internal: coordinate bookkeeping does not match the plant")
    wheels = tuple(tyres[w] for w in layout.wheels)
    road_z = np.array([layout.point(s.body_B, s.p_BQ)[2] for w in layout.wheels
                       for s in layout.springs if s.role == "tyre" and s.wheel == w])
    return VehiclePlant(plant, layout, params, q_index, bodies, springs, lengths, preloads,
                        gravity, wheels, road_z)


def _tyre_wheel(params, s, bodies, tension, unilateral):
    """TyreWheel of a vertical-tyre SpringDamper: centre R_k above the design
    contact point, spin axis body y, unloaded radius R_k + F0/c (F0 = -tension,
    the static load)."""
    load = -float(tension)
    if load < 0.0:
        raise SuspensionDataError(params.path, s.parameter or s.name,
                                  f"{s.name}: the static tyre load is {load:.4g} N < 0 "
                                  "(the tyre would have to pull)")
    k = s.stiffness_N_per_m
    radius = s.radius_m + (load / k if k > 0 else 0.0)
    centre = tuple(np.asarray(s.p_BQ, float) + s.radius_m * Z)
    return TyreWheel(int(bodies[s.body_B].index()), centre, tuple(Y),
                     TyreParams(k, s.damping_N_s_per_m, radius), s.wheel,
                     unilateral=unilateral)


def AddTyreForces(vp, plant, context, forces, road_z=None, road_zdot=None):
    """Add the thin-disc tyre forces of ``vp`` to MultibodyForces ``forces``
    of ``plant`` (vp.plant or its AutoDiff clone) at ``context``; road
    heights ``road_z`` (default: the design road, vp.tyre_road_z) [m] and
    rates [m/s] per wheel. Same code as the Diagram's TyreForceSystem."""
    from pydrake.multibody.math import SpatialForce_

    z = vp.tyre_road_z if road_z is None else road_z
    zd = np.zeros(len(vp.tyres)) if road_zdot is None else road_zdot
    world = plant.world_frame()
    for k, w in enumerate(vp.tyres):
        body = plant.get_body(BodyIndex(w.body_index))
        X_WB = plant.EvalBodyPoseInWorld(context, body)
        V_WB = plant.EvalBodySpatialVelocityInWorld(context, body)
        p_BC_B, force, _ = tyre_wrench(w, X_WB, V_WB, z[k], zd[k])
        p_BC_W = X_WB.rotation().matrix() @ p_BC_B
        if isinstance(force, float):
            F = SpatialForce_[float](np.zeros(3), force * Z)
        else:
            F = SpatialForce_[type(force)](np.array([0.0 * force] * 3), force * Z)
        body.AddInForce(context, p_BC_W, F, world, forces)


def point_jacobian(vp, context, body, p, frame_a=None, frame_e=None):
    """3 x n translational Jacobian (Drake v order) of point p of ``body``."""
    plant = vp.plant
    fa = frame_a if frame_a is not None else plant.world_frame()
    fe = frame_e if frame_e is not None else plant.world_frame()
    return plant.CalcJacobianTranslationalVelocity(
        context, JacobianWrtVariable.kV, vp.bodies[body].body_frame(),
        np.asarray(p, float).reshape(3, 1), fa, fe)


def spring_length_gradient(vp, context, spring):
    """d(length)/dv (Drake order) of a SpringDamper at the context's pose."""
    plant = vp.plant
    pa = plant.CalcPointsPositions(context, vp.bodies[spring.body_A].body_frame(),
                                   np.asarray(spring.p_AP, float), plant.world_frame()).ravel()
    pb = plant.CalcPointsPositions(context, vp.bodies[spring.body_B].body_frame(),
                                   np.asarray(spring.p_BQ, float), plant.world_frame()).ravel()
    u = (pb - pa) / np.linalg.norm(pb - pa)
    Ja = point_jacobian(vp, context, spring.body_A, spring.p_AP)
    Jb = point_jacobian(vp, context, spring.body_B, spring.p_BQ)
    return u @ (Jb - Ja)


def link_gradient(vp, context, link):
    """d(deflection)/dv (Drake order) of an AntiRollBar.

    The deflection is the body-z component of p1 - p2 measured in the body
    frame, so rigid motion of the whole vehicle does not deflect it."""
    ref = vp.bodies["body"].body_frame()
    J1 = point_jacobian(vp, context, link.body_1, link.p_1, ref, ref)
    J2 = point_jacobian(vp, context, link.body_2, link.p_2, ref, ref)
    return (J1 - J2)[2]


def link_stiffness_matrix(vp, context=None):
    """Sum of c*g*g^T over the anti-roll-bar links (Drake order) [N/m, N, N m]."""
    ctx = context if context is not None else vp.plant.CreateDefaultContext()
    n = vp.plant.num_velocities()
    K = np.zeros((n, n))
    for link in vp.layout.links:
        g = link_gradient(vp, ctx, link)
        K += link.stiffness_N_per_m * np.outer(g, g)
    return K


def MakeVehicleDiagram(vp):
    """Diagram: plant + thin-disc tyres on the road + anti-roll-bar
    generalized springs.

    Input port "road" (size 2 n_w, n_w = len(layout.wheels)): the road height
    under each wheel relative to its design contact height [m], followed by
    its rate [m/s]. Output ports "state" (Drake x = [q; v]), "acceleration"
    (Drake vdot), "tyre_force" (radial tyre force per wheel [N] >= 0) and
    "in_contact" (1/0 per wheel). The road acts through the TyreForceSystem
    (lift-off included); the anti-roll bars as -K_arb q. Scalar-convertible
    (Drake Linearize uses it).

    Returns (diagram, plant) where plant is the MultibodyPlant inside.
    """
    from pydrake.systems.primitives import ConstantVectorSource, Demultiplexer

    plant = vp.plant
    n = plant.num_positions()
    nw = len(vp.tyres)
    ctx = plant.CreateDefaultContext()
    K_arb = link_stiffness_matrix(vp, ctx)
    builder = DiagramBuilder()
    builder.AddSystem(plant)
    arb = builder.AddSystem(MatrixGain(np.hstack([-K_arb, np.zeros((n, n))])))
    arb.set_name("anti_roll_bars")
    builder.Connect(plant.get_state_output_port(), arb.get_input_port())
    builder.Connect(arb.get_output_port(), plant.get_applied_generalized_force_input_port())
    tyres = builder.AddSystem(TyreForceSystem(list(vp.tyres)))
    tyres.set_name("tyres")
    road = builder.AddSystem(Demultiplexer([nw, nw]))
    road.set_name("road_split")
    datum = builder.AddSystem(ConstantVectorSource(np.asarray(vp.tyre_road_z, float)))
    datum.set_name("road_datum")
    height = builder.AddSystem(Adder(2, nw))
    builder.Connect(road.get_output_port(0), height.get_input_port(0))
    builder.Connect(datum.get_output_port(), height.get_input_port(1))
    builder.Connect(height.get_output_port(), tyres.GetInputPort("road_z"))
    builder.Connect(road.get_output_port(1), tyres.GetInputPort("road_zdot"))
    builder.Connect(plant.get_body_poses_output_port(), tyres.GetInputPort("body_poses"))
    builder.Connect(plant.get_body_spatial_velocities_output_port(),
                    tyres.GetInputPort("body_spatial_velocities"))
    builder.Connect(tyres.GetOutputPort("spatial_forces"),
                    plant.get_applied_spatial_force_input_port())
    builder.ExportInput(road.get_input_port(), "road")
    builder.ExportOutput(plant.get_state_output_port(), "state")
    builder.ExportOutput(plant.get_generalized_acceleration_output_port(), "acceleration")
    builder.ExportOutput(tyres.GetOutputPort("contact_force_N"), "tyre_force")
    builder.ExportOutput(tyres.GetOutputPort("in_contact"), "in_contact")
    return builder.Build(), plant
