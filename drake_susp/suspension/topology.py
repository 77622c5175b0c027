"""Template topology: turn a SuspensionSpec into bodies, joints, loop
closures and force elements, independent of Drake.

Both the Drake builder (:mod:`drake_susp.suspension.builder`) and the SDFormat writer
(:mod:`drake_susp.suspension.sdf_export`) consume this description, so the two cannot
drift.  All poses are 4x4 homogeneous transforms; positions in metres, ISO
8855 axes; ``X_AB`` is the pose of frame B in frame A.

Template:
- ``ground`` is welded to the world (a constraint on the world body crashes
  Drake 1.51.1).
- SS rod: a body on a universal joint at its chassis point (its spin about
  its own axis is removed), closed by a ball constraint at the guided body.
- RS arm: a body on a revolute joint about the axis through its two chassis
  points, closed by a ball constraint at its apex.
- SC strut: a rod on a universal joint at the top mount, then a cylindrical
  pair (revolute + prismatic along the strut axis) to the guided body,
  which is then part of the tree.  Without an SC link the guided body is on
  a roll-pitch-yaw floating joint.
- A steerable SS rod hangs from a ``steering_rack`` body on a prismatic
  joint along the rack direction; the rack is locked during kinematics.
"""

from dataclasses import dataclass, field

import numpy as np

from drake_susp.core.elements import Bushing, SpringDamper
from drake_susp.core.errors import SuspensionDataError
from drake_susp.core.geometry import frame_with_z, norm3, rs_arm_frame

__all__ = ["BodyDef", "JointDef", "BallDef", "Topology", "MakeTopology", "pose", "GROUND",
           "RACK"]

GROUND = "ground"
RACK = "steering_rack"
#: Mass [kg] and inertia [kg*m^2] of bookkeeping bodies (strut sleeve, rack).
#: Positive so the SAP mass matrix and SDFormat accept them; small enough to
#: be immaterial to the dynamics of a 30 kg corner.
_AUX_MASS = 1e-3
_AUX_INERTIA = 1e-7


_EYE3 = np.eye(3)
_EYE4 = np.eye(4)


def pose(R=None, p=None):
    """4x4 transform from rotation ``R`` (3x3) and translation ``p`` (3,)."""
    X = _EYE4.copy()
    if R is not None:
        X[:3, :3] = R
    if p is not None:
        X[:3, 3] = p
    return X


@dataclass
class BodyDef:
    """A rigid body.  ``X_WB0`` design pose; ``com_B`` [m] and ``I_B``
    [kg*m^2, about the COM, body axes]; ``points`` named points in B [m]."""
    name: str
    mass: float
    com_B: np.ndarray
    I_B: np.ndarray
    X_WB0: np.ndarray
    points: dict = field(default_factory=dict)


@dataclass
class JointDef:
    """A joint.  ``kind`` in weld, revolute, prismatic, universal,
    rpy_floating.  ``X_PF`` joint frame F in the parent body frame,
    ``X_CM`` joint frame M in the child body frame; revolute and prismatic
    act along F's x axis (RS arm) or z axis (strut), given as ``axis_F``."""
    name: str
    kind: str
    parent: str
    child: str
    X_PF: np.ndarray
    X_CM: np.ndarray
    axis_F: np.ndarray = None


@dataclass
class BallDef:
    """Ball constraint: point P of ``body_A`` coincides with point Q of
    ``body_B``.  ``link`` names the binary link it closes."""
    name: str
    link: str
    body_A: str
    p_AP: np.ndarray
    body_B: str
    p_BQ: np.ndarray


@dataclass
class Topology:
    """Bodies, joints, ball constraints and force elements of a suspension,
    plus the names the analyses need."""
    name: str
    bodies: list
    joints: list
    balls: list
    springs: list                  # core.elements.SpringDamper (chassis end on ground)
    top_mount_springs: list        # core.elements.Bushing (ground frame -> strut)
    guided: str
    rack_joint: str = None
    strut_bodies: dict = field(default_factory=dict)

    def body(self, name):
        return next(b for b in self.bodies if b.name == name)


def MakeTopology(spec):
    """Build the :class:`Topology` of a :class:`~drake_susp.suspension.spec.SuspensionSpec`."""
    g = spec.guided
    hp = spec.hardpoints
    bodies = [BodyDef(GROUND, 1.0, np.zeros(3), _EYE3.copy(), _EYE4.copy(),
                      {n: p.copy() for n, p in hp.items()})]
    joints = [JointDef("ground_weld", "weld", "world", GROUND, _EYE4.copy(), _EYE4.copy())]
    balls, springs, mounts = [], [], []
    carrier_points = {}
    for name in _guided_point_names(spec):
        carrier_points[name] = hp[name] - g.origin
    mass, com, I = _combine(g.mass_elements)
    carrier = BodyDef(g.name, mass, com - g.origin, I, pose(p=g.origin), carrier_points)
    bodies.append(carrier)

    rack_parent = GROUND
    rack_joint = None
    if spec.steerable:
        bodies.append(BodyDef(RACK, _AUX_MASS, np.zeros(3), _AUX_INERTIA * _EYE3,
                              _EYE4.copy()))
        R = frame_with_z(spec.rack_direction)
        rack_joint = "steering_rack_slider"
        joints.append(JointDef(rack_joint, "prismatic", GROUND, RACK, pose(R), pose(R),
                               np.array([0, 0, 1.0])))
        rack_parent = RACK

    struts = [l for l in spec.links if l.type == "SC"]
    if len(struts) > 1:
        raise SuspensionDataError(spec.source_file, "links",
                                  "the template supports one SC strut per guided body")
    strut_bodies = {}
    if not struts:
        joints.append(JointDef(f"{g.name}_floating", "rpy_floating", GROUND, g.name,
                               pose(p=g.origin), _EYE4.copy()))
    for link in spec.links:
        P = [hp[n] for n in link.chassis]
        G = [hp[n] for n in link.guided]
        if link.type == "SS":
            r = G[0] - P[0]
            R = frame_with_z(r)
            length = norm3(r)
            X_WB = pose(R, P[0])
            # the parent (ground or rack) is at the world origin at design: X_PF = X_WB
            parent = rack_parent if link.steer else GROUND
            bodies.append(_link_body(link, X_WB, {link.chassis[0]: np.zeros(3),
                                                  link.guided[0]: np.array([0, 0, length])}))
            joints.append(JointDef(f"{link.name}_universal", "universal", parent, link.name,
                                   X_WB.copy(), _EYE4.copy()))
            balls.append(BallDef(f"{link.name}_ball", link.name, link.name,
                                 np.array([0, 0, length]), g.name, G[0] - g.origin))
        elif link.type == "RS":
            R, _ = rs_arm_frame(P[0], P[1], G[0])
            X_WB = pose(R, P[0])
            R_T = R.T
            p_apex = R_T @ (G[0] - P[0])
            bodies.append(_link_body(link, X_WB, {link.chassis[0]: np.zeros(3),
                                                  link.chassis[1]: R_T @ (P[1] - P[0]),
                                                  link.guided[0]: p_apex}))
            joints.append(JointDef(f"{link.name}_revolute", "revolute", GROUND, link.name,
                                   X_WB, _EYE4.copy(), np.array([1.0, 0, 0])))
            balls.append(BallDef(f"{link.name}_ball", link.name, link.name, p_apex,
                                 g.name, G[0] - g.origin))
        else:  # SC
            top, lower, upper = P[0], G[0], G[1]
            a = upper - lower
            z = a / norm3(a)
            R = frame_with_z(z)
            X_WS = pose(R, top)
            on_axis = lower + z * ((top - lower) @ z)      # top mount projected on the axis
            bodies.append(_link_body(link, X_WS, {link.chassis[0]: np.zeros(3)}))
            sleeve = f"{link.name}_sleeve"
            bodies.append(BodyDef(sleeve, _AUX_MASS, np.zeros(3), _AUX_INERTIA * _EYE3,
                                  X_WS))
            joints.append(JointDef(f"{link.name}_universal", "universal", GROUND, link.name,
                                   X_WS, _EYE4.copy()))
            joints.append(JointDef(f"{link.name}_revolute", "revolute", link.name, sleeve,
                                   _EYE4.copy(), _EYE4.copy(), np.array([0, 0, 1.0])))
            joints.append(JointDef(f"{link.name}_prismatic", "prismatic", sleeve, g.name,
                                   _EYE4.copy(), pose(R, on_axis - g.origin),
                                   np.array([0, 0, 1.0])))
            # The cylinder puts the guided body where the top mount lies on its axis.
            carrier.X_WB0 = pose(p=g.origin + (top - on_axis))
            strut_bodies = {"strut": link.name, "sleeve": sleeve}
            # torsional spring normal to the strut: bushing torque stiffness (k, k, 0)
            mounts.extend(Bushing(f.name, GROUND, X_WS, link.name, _EYE4.copy(),
                                  torque_stiffness_N_m_per_rad=(f.stiffness, f.stiffness, 0.0))
                          for f in spec.force_elements
                          if f.type == "torsional_spring" and f.link == link.name)

    by_name = {}
    for b in bodies:
        by_name.setdefault(b.name, b)
    R_BW = {}                  # body -> rotation of the world in the body at design
    for f in spec.force_elements:
        if f.type == "torsional_spring":
            continue
        body = by_name[f.body]
        if f.body != g.name:
            if f.body not in R_BW:
                R_BW[f.body] = np.linalg.inv(body.X_WB0)[:3, :3]
            p_BQ = R_BW[f.body] @ (hp[f.point] - body.X_WB0[:3, 3])
        else:
            p_BQ = hp[f.point] - g.origin
        body.points.setdefault(f.point, p_BQ)
        r = hp[f.point] - hp[f.chassis]
        length = norm3(r)
        springs.append(SpringDamper(
            f.name, GROUND, hp[f.chassis].copy(), f.body, p_BQ,
            stiffness_N_per_m=f.stiffness, damping_N_s_per_m=f.damping,
            free_length_m=f.free_length if f.stiffness > 0 else length, role=f.type))
    return Topology(spec.name, bodies, joints, balls, springs, mounts, g.name, rack_joint,
                    strut_bodies)


def _guided_point_names(spec):
    names = {w.center_point for w in spec.guided.wheels}
    for link in spec.links:
        names.update(link.guided)
    for f in spec.force_elements:
        if f.body == spec.guided.name:
            names.add(f.point)
    if spec.guided.kingpin:
        names.add(spec.guided.kingpin[0])
    if spec.guided.track_alteration_point:
        names.add(spec.guided.track_alteration_point)
    return sorted(names)


def _link_body(link, X_WB, points):
    R, p = X_WB[:3, :3], X_WB[:3, 3]
    R_T = R.T
    return BodyDef(link.name, link.mass, R_T @ (link.com - p), R_T @ link.inertia @ R,
                   X_WB, points)


def _combine(elements):
    """Total mass [kg], COM [m] and inertia about the COM [kg*m^2]."""
    m = sum(e.mass for e in elements)
    c = sum(e.mass * e.com for e in elements) / m
    I = np.zeros((3, 3))
    for e in elements:
        d = e.com - c
        I += e.inertia + e.mass * (d @ d * _EYE3 - d[:, None] * d)
    return m, c, I
