"""Optional data blocks of a suspension file: static alignment of a wheel,
vehicle data for anti-geometry and rates, and bushings for compliance.

Each parser takes the loader's validating parser (for units, axes and
messages that name the file and field) and returns SI values in ISO 8855
axes.  Kept apart from the loader so the core loader stays small.
"""

from dataclasses import dataclass

import numpy as np


__all__ = ["VehicleData", "BushingSpec", "ALIGNMENT_KEYS", "VEHICLE_KEYS", "BUSHING_KEYS",
           "parse_alignment", "parse_vehicle", "parse_bushings", "spin_axis_from_alignment"]

#: Wheel keys for the static alignment [deg] (ISO signs: camber top outboard,
#: toe-in positive).
ALIGNMENT_KEYS = ("static_camber_deg", "static_toe_deg")
VEHICLE_KEYS = {"axle", "wheelbase", "cg_height", "brake_front_share", "drive_front_share",
                "brakes", "drive", "tyre_vertical_stiffness", "tyre_vertical_damping"}
BUSHING_KEYS = {"name", "link", "point", "frame", "translational_stiffness",
                "rotational_stiffness"}
_REACTION = ("outboard", "inboard")


@dataclass(frozen=True)
class VehicleData:
    """Vehicle data of a corner (SI).

    ``axle`` 'front'/'rear'; ``wheelbase`` and ``cg_height`` [m];
    ``brake_front_share``, ``drive_front_share`` (0..1) the front share of
    the braking and drive force; ``brakes`` / ``drive`` 'outboard' (torque
    reacted by the carrier: hub brakes, hub motors, a solid axle) or
    'inboard' (torque reacted by the chassis: inboard brakes, a
    chassis-mounted differential with half shafts); ``tyre_vertical_stiffness``
    [N/m] (the K&C ride rate and the dynamic rigs) and
    ``tyre_vertical_damping`` [N*s/m] (the dynamic rigs), or None."""
    axle: str
    wheelbase: float
    cg_height: float
    brake_front_share: float
    drive_front_share: float
    brakes: str = "outboard"
    drive: str = "inboard"
    tyre_vertical_stiffness: float = None
    tyre_vertical_damping: float = None

    def share(self, case):
        """This axle's share of the 'braking' or 'drive' force."""
        front = self.brake_front_share if case == "braking" else self.drive_front_share
        return front if self.axle == "front" else 1.0 - front


@dataclass(frozen=True)
class BushingSpec:
    """A bushing at one end of a link (a Drake ``LinearBushingRollPitchYaw``).

    ``link`` the link name; ``point`` the hardpoint name of that end (a
    chassis or a guided-body end); ``position`` [m, ISO]; ``R_WF`` the
    bushing frame at design (columns = its axes in ISO; the link frame or the
    chassis axes); ``k_translational`` [N/m] and ``k_rotational``
    [N*m/rad] per axis of that frame."""
    name: str
    link: str
    point: str
    position: np.ndarray
    frame: str
    R_WF: np.ndarray
    k_translational: np.ndarray
    k_rotational: np.ndarray


def spin_axis_from_alignment(camber_rad, toe_rad, sigma):
    """Unit outboard spin axis with camber ``gamma`` (top outboard +) and
    toe ``delta`` (toe-in +): ``(cos g sin d, sigma cos g cos d, -sin g)``,
    the inverse of ``metrics.camber`` and ``metrics.toe``."""
    cg, sg = np.cos(camber_rad), np.sin(camber_rad)
    return np.array([cg * np.sin(toe_rad), sigma * cg * np.cos(toe_rad), -sg])


def parse_alignment(p, w, where, sigma):
    """The spin axis from ``static_camber_deg``/``static_toe_deg`` of wheel
    mapping ``w``, or None when neither is given (then ``spin_axis`` is
    required).  Giving both a ``spin_axis`` and an angle is an error."""
    given = [k for k in ALIGNMENT_KEYS if k in w]
    if not given:
        return None
    if "spin_axis" in w:
        p.fail(f"{where}.{given[0]}", "give either spin_axis or the static camber/toe angles")
    camber = p.number(w.get("static_camber_deg", 0.0), f"{where}.static_camber_deg", "angle",
                      np.pi / 180) * 180 / np.pi
    toe = p.number(w.get("static_toe_deg", 0.0), f"{where}.static_toe_deg", "angle",
                   np.pi / 180) * 180 / np.pi
    if abs(camber) >= 45 or abs(toe) >= 45:
        p.fail(f"{where}.{given[0]}", "static camber and toe must be below 45 deg")
    return spin_axis_from_alignment(np.radians(camber), np.radians(toe), sigma)


def parse_vehicle(p, raw):
    """The optional ``vehicle`` block -> :class:`VehicleData` or None.
    Lengths in the file's unit, stiffness in N/(length unit), damping in
    N*s/(length unit)."""
    v = raw.get("vehicle")
    if v is None:
        return None
    p.check_keys(v, VEHICLE_KEYS, "vehicle")
    axle = p.text(p.require(v, "axle", "vehicle"), "vehicle.axle", choices=("front", "rear"))
    if axle not in ("front", "rear"):
        p.fail("vehicle.axle", f"'{axle}' is not 'front' or 'rear'")
    L = p.number(p.require(v, "wheelbase", "vehicle"), "vehicle.wheelbase", "length", p.scale,
                 positive=True)
    h = p.number(p.require(v, "cg_height", "vehicle"), "vehicle.cg_height", "length", p.scale,
                 positive=True)
    shares = {}
    for key, default in (("brake_front_share", None), ("drive_front_share", 0.0)):
        value = v.get(key, default)
        if value is None:
            p.fail(f"vehicle.{key}", "missing")
        value = p.number(value, f"vehicle.{key}")
        if not 0.0 <= value <= 1.0:
            p.fail(f"vehicle.{key}", f"must lie in [0, 1], got {value}")
        shares[key] = value
    reaction = {}
    for key, default in (("brakes", "outboard"), ("drive", "inboard")):
        value = p.text(v.get(key, default), f"vehicle.{key}", choices=_REACTION)
        if value not in _REACTION:
            p.fail(f"vehicle.{key}", f"'{value}' is not one of {list(_REACTION)}")
        reaction[key] = value
    k_t = v.get("tyre_vertical_stiffness")
    if k_t is not None:
        k_t = p.number(k_t, "vehicle.tyre_vertical_stiffness", "stiffness",
                       p.unit_scale["stiffness"], positive=True)
    c_t = v.get("tyre_vertical_damping")
    if c_t is not None:
        c_t = p.number(c_t, "vehicle.tyre_vertical_damping", "damping",
                       p.unit_scale["damping"], nonnegative=True)
    return VehicleData(axle, L, h, shares["brake_front_share"],
                       shares["drive_front_share"], reaction["brakes"], reaction["drive"], k_t,
                       c_t)


def parse_bushings(p, raw, links):
    """The optional ``bushings`` list -> tuple of :class:`BushingSpec`.

    Each entry: ``link``, ``point`` (one of the link's end points),
    ``frame`` 'link' (the link's frame: z along the rod, or for an RS arm x
    along the hinge and z toward the apex) or 'chassis' (ISO axes),
    ``translational_stiffness`` [N/(length unit)] x3 and
    ``rotational_stiffness`` [N*(length unit)/rad] x3 in that frame.
    ``p`` is the loader's parser after its links, whose ``link_frames`` hold
    those frames."""
    entries = raw.get("bushings") or []
    if not isinstance(entries, list):
        p.fail("bushings", "expected a list")
    by_name = {l.name: l for l in links}
    out, seen = [], set()
    for i, b in enumerate(entries):
        where = f"bushings[{i}]"
        p.check_keys(b, BUSHING_KEYS, where)
        link = p.text(p.require(b, "link", where), f"{where}.link")
        if link not in by_name:
            p.fail(f"{where}.link", f"unknown link '{link}'; links: {sorted(by_name)}")
        l = by_name[link]
        point = p.point_name(p.require(b, "point", where), f"{where}.point")
        if point not in l.chassis + l.guided:
            p.fail(f"{where}.point", f"'{point}' is not an end of link '{link}' "
                   f"(ends: {list(l.chassis + l.guided)})")
        if l.type == "SC":
            p.fail(f"{where}.link", "bushings on an SC strut are not supported")
        if (link, point) in seen:
            p.fail(f"{where}.point", f"a second bushing at '{point}' of '{link}'")
        seen.add((link, point))
        frame = p.text(b.get("frame", "link"), f"{where}.frame", choices=("link", "chassis"))
        if frame not in ("link", "chassis"):
            p.fail(f"{where}.frame", f"'{frame}' is not 'link' or 'chassis'")
        R = p.link_frames[link] if frame == "link" else np.eye(3)
        k_unit, kr_unit = p.unit_scale["stiffness"], p.unit_scale["torsional_stiffness"]
        kt = p.vector(p.require(b, "translational_stiffness", where),
                      f"{where}.translational_stiffness", 3, "stiffness", k_unit) * k_unit
        kr = p.vector(p.require(b, "rotational_stiffness", where),
                      f"{where}.rotational_stiffness", 3, "torsional_stiffness", kr_unit) * kr_unit
        for name, k in (("translational_stiffness", kt), ("rotational_stiffness", kr)):
            if k.min() < 0:
                p.fail(f"{where}.{name}", "stiffness must not be negative")
        if kt.min() <= 0:
            p.fail(f"{where}.translational_stiffness", "must be positive on every axis "
                   "(a rigid direction is a large stiffness)")
        name = p.text(b["name"], f"{where}.name") if "name" in b else f"{link}_{point}_bushing"
        out.append(BushingSpec(name, link, point, p.points[point].copy(), frame, R, kt, kr))
    return tuple(out)
