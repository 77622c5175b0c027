"""Convert Project Chrono suspension JSON files into drake-susp hardpoint files.

Chrono (``data/vehicle/.../suspension/*.json``, BSD-3-Clause) gives the left
half of a suspension in SI, ISO 8855 axes (x forward, y left, z up).  The
templates map onto ours as follows:

* ``DoubleWishbone``: upper and lower control arms -> RS arms, tie rod -> SS
  rod on the rack, spring and shock on the lower arm.
* ``DoubleWishboneReduced``: the four arm distance constraints and the tie
  rod -> five SS rods, the coil-over between chassis and upright.
* ``MacPhersonStrut``: control arm -> RS arm, strut -> SC link (top mount
  at the spring's chassis point, cylinder along the spring line), tie rod
  -> SS rod on the rack, spring and shock between chassis and upright.
* ``MultiLink``: upper arm -> RS arm, lateral and trailing links -> SS rods
  (Chrono's universal joint at the chassis removes the rod spin, as ours),
  tie rod -> SS rod on the rack, spring and shock on the trailing link.
* ``SolidAxle``: axle tube with both spindles -> a rigid axle; upper and
  lower links and the track bar -> SS rods; spring and shock on the axle.
  The steering linkage (knuckle kingpins, tie rod, drag link, bell crank)
  has no counterpart: the knuckles are taken welded straight ahead (the
  kinematic sweeps lock the steering anyway) and the header says so.
* ``ThreeLinkIRS``, ``SolidThreeLinkAxle``: not expressible (a guided body
  on a spherical joint to the chassis; a triangular link whose apex joins
  two guided bodies): the error names the missing part.

Choices written into each converted file: spindle and upright lumped
(wheel spin removed), wheel centre = spindle COM; a massless Chrono tie rod
becomes a 0.5 kg slender rod; arm inertias in Chrono's arm frame (x front
to back bushing, z normal to the arm) are mapped onto the RS-arm frame and
made physical when Chrono's violate the triangle inequality; a spring
curve is linearised at the design length, a damper curve at zero speed;
bump and rebound stops are dropped; the loaded radius is a parameter
(default 0.3099 m, Chrono's generic Fiala tyre).
"""

import json
from pathlib import Path

import numpy as np
import yaml

from drake_susp.core.errors import SuspensionDataError

__all__ = ["read_chrono_json", "ConvertChronoSuspension", "chrono_to_yaml", "TEMPLATES"]

TEMPLATES = ("DoubleWishbone", "DoubleWishboneReduced", "MacPhersonStrut", "MultiLink",
             "SolidAxle")
_NOT_EXPRESSIBLE = {
    "ThreeLinkIRS": "the trailing arm is the guided body and sits on a spherical joint "
                    "directly on the chassis; our links (SS rod, RS arm, SC strut) have no "
                    "chassis-to-guided-body ball joint",
    "SolidThreeLinkAxle": "the triangular link's apex is a spherical joint on the axle "
                          "whose base is a revolute on the chassis (expressible), but the "
                          "spindles' revolute joints and the non-linear spring/damper curves "
                          "with bump stops need a wheel-spin and curve model we do not have",
}
#: Mass [kg] of the slender rod that replaces a massless Chrono tie rod or
#: distance constraint.
MASSLESS_ROD_KG = 0.5
NOTICE = ("Copyright (c) 2016, Project Chrono Development Team. BSD-3-Clause licence, "
          "full text in drake_susp/data/LICENSE_chrono.txt.")


def read_chrono_json(path):
    """Parse a Chrono JSON file (``//`` comment lines allowed)."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise SuspensionDataError(path, "file", exc.strerror) from None
    text = "\n".join(line for line in text.splitlines() if not line.lstrip().startswith("//"))
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise SuspensionDataError(path, f"line {exc.lineno}", f"malformed JSON: {exc.msg}") \
            from None
    if not isinstance(data, dict) or data.get("Type") != "Suspension":
        raise SuspensionDataError(path, "Type", "not a Chrono suspension file "
                                  f"(Type {data.get('Type') if isinstance(data, dict) else None!r})")
    return data


class _Converter:
    def __init__(self, path, data, loaded_radius, name):
        self.path = Path(path)
        self.d = data
        self.r = loaded_radius
        self.name = name
        self.hp = {}
        self.notes = []

    def fail(self, field, reason):
        raise SuspensionDataError(self.path, field, reason)

    def block(self, key):
        b = self.d.get(key)
        if not isinstance(b, dict):
            self.fail(key, "missing block")
        return b

    def vec(self, block, key, n=3):
        v = self.block(block).get(key)
        if not isinstance(v, list) or len(v) != n or not all(
                isinstance(x, (int, float)) and np.isfinite(x) for x in v):
            self.fail(f"{block}.{key}", f"expected {n} numbers, got {v!r}")
        return [float(x) for x in v]

    def num(self, block, key, default=None):
        v = self.block(block).get(key, default)
        if v is None:
            self.fail(f"{block}.{key}", "missing")
        if not isinstance(v, (int, float)) or not np.isfinite(v):
            self.fail(f"{block}.{key}", f"expected a number, got {v!r}")
        return float(v)

    def point(self, name, block, key):
        self.hp[name] = self.vec(block, key)
        return name

    # -- inertia -------------------------------------------------------
    def moments(self, block):
        b = self.block(block)
        if "Inertia" in b:
            return self.vec(block, "Inertia"), [0.0, 0.0, 0.0]
        return self.vec(block, "Moments of Inertia"), (
            self.vec(block, "Products of Inertia") if "Products of Inertia" in b else [0.0] * 3)

    def tensor(self, block):
        m, p = self.moments(block)
        return [*m, *p]

    def physical(self, m, where):
        """Raise the smaller moments so that each is at most the sum of the
        other two (keeps the largest); note the change."""
        m = list(m)
        big = int(np.argmax(m))
        rest = [i for i in range(3) if i != big]
        if m[rest[0]] + m[rest[1]] < m[big]:
            new = 0.5 * m[big]
            self.notes.append(f"{where}: Chrono's moments {m} violate the triangle inequality; "
                              f"the two smaller raised to {new:g} (a flat plate)")
            for i in rest:
                m[i] = max(m[i], new)
        return m

    def arm_inertia(self, block):
        """Chrono A-arm frame (x front->back, z normal) -> RS frame (x hinge,
        y normal, z toward apex); vehicle-frame inertia stays a tensor."""
        m, p = self.moments(block)
        if self.d.get("Vehicle-Frame Inertia", False):
            return [*m, *p]
        if any(p):
            self.fail(f"{block}.Products of Inertia", "non-zero products in the arm frame "
                      "are not supported; give Vehicle-Frame Inertia")
        return {"frame": "rod", "moments": self.physical([m[0], m[2], m[1]], block)}

    def rod_inertia(self, block):
        m, p = self.moments(block)
        axial = int(np.argmin(m))
        others = [m[i] for i in range(3) if i != axial]
        return {"frame": "rod", "moments": self.physical([*others, m[axial]], block)}

    def massless_rod(self, a, b):
        L = float(np.linalg.norm(np.subtract(self.hp[b], self.hp[a])))
        I = MASSLESS_ROD_KG * L ** 2 / 12
        return {"mass": MASSLESS_ROD_KG,
                "inertia": {"frame": "rod", "moments": [I, I, 1e-6 * I]}}

    def body_link(self, block, name, kind, chassis, guided, steer=False, axle_com=None):
        b = self.block(block)
        link = {"name": name, "type": kind, "chassis": chassis, "guided": guided}
        if steer:
            link["steer"] = True
        if "Mass" in b and b["Mass"]:
            link["mass"] = self.num(block, "Mass")
            if "COM" in b:
                link["com"] = self.vec(block, "COM")
            link["inertia"] = self.arm_inertia(block) if kind == "RS" else self.rod_inertia(block)
        else:
            ends = [chassis[0] if isinstance(chassis, list) else chassis,
                    guided if isinstance(guided, str) else guided[0]]
            link.update(self.massless_rod(*ends))
            self.notes.append(f"{block}: massless in Chrono (a distance constraint); an SS "
                              f"rod of {MASSLESS_ROD_KG} kg here")
        return link

    # -- springs and dampers -------------------------------------------------
    def spring(self, block, name, chassis, body, point):
        b = self.block(block)
        L = float(np.linalg.norm(np.subtract(self.hp[point], self.hp[chassis])))
        preload = float(b.get("Preload", 0.0))
        if "Spring Coefficient" in b:
            k = self.num(block, "Spring Coefficient")
            L0 = self.num(block, "Free Length") + preload / k if k > 0 else L
        elif "Spring Curve Data" in b:
            curve = np.asarray(b["Spring Curve Data"], float)
            L0c = self.num(block, "Free Length")
            d = L - L0c
            # Chrono interpolates the curve linearly: the slope of the segment at d
            i = int(np.clip(np.searchsorted(curve[:, 0], d, side="right"), 1, len(curve) - 1))
            k = float((curve[i, 1] - curve[i - 1, 1]) / (curve[i, 0] - curve[i - 1, 0]))
            F = float(np.interp(d, curve[:, 0], curve[:, 1])) - preload   # tension +
            L0 = L - F / k
            self.notes.append(f"{block}: spring curve linearised at the design length "
                              f"{L:.4f} m: k = {k:.6g} N/m, equivalent free length {L0:.4f} m")
        else:
            return None
        for key in ("Minimum Length", "Maximum Length"):
            if key in b:
                self.notes.append(f"{block}: '{key}' (bump/rebound stop) not converted")
        return {"name": name, "type": "spring", "chassis": chassis, "body": body,
                "point": point, "stiffness": k, "free_length": L0}

    def damper(self, block, name, chassis, body, point):
        b = self.block(block)
        if "Damping Coefficient" in b:
            c = self.num(block, "Damping Coefficient")
        elif "Damping Curve Data" in b:
            curve = np.asarray(b["Damping Curve Data"], float)
            i = int(np.clip(np.searchsorted(curve[:, 0], 0.0, side="right"), 1, len(curve) - 1))
            lo = (curve[i - 1, 1] - curve[i - 2, 1]) / (curve[i - 1, 0] - curve[i - 2, 0]) \
                if i >= 2 and curve[i - 1, 0] == 0.0 else None
            hi = (curve[i, 1] - curve[i - 1, 1]) / (curve[i, 0] - curve[i - 1, 0])
            c = float(hi if lo is None else 0.5 * (lo + hi))   # mean slope about v = 0
            self.notes.append(f"{block}: damping curve linearised at zero speed: "
                              f"c = {c:.6g} N*s/m")
        else:
            return None
        return {"name": name, "type": "damper", "chassis": chassis, "body": body,
                "point": point, "damping": c}

    def coil_over(self, block, name, chassis, body, point):
        out = [e for e in (self.spring(block, f"{name}_spring", chassis, body, point),
                           self.damper(block, f"{name}_damper", chassis, body, point)) if e]
        return out

    # -- corner parts ----------------------------------------------------------
    def wheel(self):
        self.point("wheel_center", "Spindle", "COM")
        return {"side": "left", "wheel_center": "wheel_center",
                "static_camber_deg": float(self.d.get("Camber Angle (deg)", 0.0)),
                "static_toe_deg": float(self.d.get("Toe Angle (deg)", 0.0)),
                "loaded_radius": self.r}

    def carrier_masses(self, upright="Upright"):
        out = [{"name": "spindle", "mass": self.num("Spindle", "Mass"), "com": "wheel_center",
                "inertia": self.tensor("Spindle")}]
        if upright in self.d:
            out.append({"name": upright.lower(), "mass": self.num(upright, "Mass"),
                        "com": self.vec(upright, "COM"), "inertia": self.tensor(upright)})
        return out

    # -- templates -------------------------------------------------------------
    def double_wishbone(self):
        links = []
        for arm, tag in (("Upper Control Arm", "uca"), ("Lower Control Arm", "lca")):
            f = self.point(f"{tag}_chassis_front", arm, "Location Chassis Front")
            b = self.point(f"{tag}_chassis_back", arm, "Location Chassis Back")
            u = self.point(f"{tag}_upright", arm, "Location Upright")
            links.append(self.body_link(arm, arm.lower().replace(" ", "_"), "RS", [f, b], u))
        links.append(self._tierod())
        forces = []
        s = self.spring("Spring", "spring", self.point("spring_chassis", "Spring", "Location Chassis"),
                        "lower_control_arm", self.point("spring_arm", "Spring", "Location Arm"))
        d = self.damper("Shock", "shock", self.point("shock_chassis", "Shock", "Location Chassis"),
                        "lower_control_arm", self.point("shock_arm", "Shock", "Location Arm"))
        forces += [e for e in (s, d) if e]
        return self.corner(links, forces, kingpin=("lca_upright", "uca_upright"))

    def double_wishbone_reduced(self):
        links = []
        for arm, tag in (("Upper Control Arm", "uca"), ("Lower Control Arm", "lca")):
            u = self.point(f"{tag}_upright", arm, "Location Upright")
            for end in ("Front", "Back"):
                c = self.point(f"{tag}_chassis_{end.lower()}", arm, f"Location Chassis {end}")
                links.append({"name": f"{tag}_{end.lower()}_rod", "type": "SS", "chassis": c,
                              "guided": u, **self.massless_rod(c, u)})
            self.notes.append(f"{arm}: two distance constraints, SS rods of "
                              f"{MASSLESS_ROD_KG} kg here")
        links.append(self._tierod())
        forces = self.coil_over("Shock", "shock",
                                self.point("shock_chassis", "Shock", "Location Chassis"),
                                "upright", self.point("shock_upright", "Shock", "Location Upright"))
        return self.corner(links, forces, kingpin=("lca_upright", "uca_upright"))

    def macpherson(self):
        f = self.point("lca_chassis_front", "Control Arm", "Location Chassis Front")
        b = self.point("lca_chassis_back", "Control Arm", "Location Chassis Back")
        u = self.point("lca_upright", "Control Arm", "Location Upright")
        links = [self.body_link("Control Arm", "control_arm", "RS", [f, b], u), self._tierod()]
        top = self.point("strut_chassis", "Spring", "Location Chassis")
        low = self.point("strut_upright", "Spring", "Location Upright")
        axis = np.subtract(self.hp[top], self.hp[low])
        self.hp["strut_upright_upper"] = [float(x) for x in np.add(self.hp[low], 0.5 * axis)]
        strut = {"name": "strut", "type": "SC", "chassis": top,
                 "guided": [low, "strut_upright_upper"]}
        blk = self.block("Strut")
        strut["mass"] = self.num("Strut", "Mass")
        strut["inertia"] = self.rod_inertia("Strut") if "Inertia" in blk or \
            "Moments of Inertia" in blk else {"frame": "rod", "moments": [0.01, 0.01, 0.001]}
        links.append(strut)
        self.notes.append("Strut: the cylinder runs along the spring line (Chrono's strut "
                          "axis) from the upright spring seat to the top mount; its second "
                          "axis point on the upright is half way up")
        forces = [e for e in (
            self.spring("Spring", "spring", top, "upright", low),
            self.damper("Shock", "shock", self.point("shock_chassis", "Shock", "Location Chassis"),
                        "upright", self.point("shock_upright", "Shock", "Location Upright")))
            if e]
        return self.corner(links, forces, kingpin=("lca_upright", "strut_chassis"))

    def multilink(self):
        f = self.point("upper_chassis_front", "Upper Arm", "Location Chassis Front")
        b = self.point("upper_chassis_back", "Upper Arm", "Location Chassis Back")
        u = self.point("upper_upright", "Upper Arm", "Location Upright")
        links = [self.body_link("Upper Arm", "upper_arm", "RS", [f, b], u)]
        for block, tag in (("Lateral", "lateral"), ("Trailing Link", "trailing")):
            c = self.point(f"{tag}_chassis", block, "Location Chassis")
            g = self.point(f"{tag}_upright", block, "Location Upright")
            links.append(self.body_link(block, f"{tag}_link", "SS", c, g))
        links.append(self._tierod())
        forces = [e for e in (
            self.spring("Spring", "spring", self.point("spring_chassis", "Spring", "Location Chassis"),
                        "trailing_link", self.point("spring_link", "Spring", "Location Link")),
            self.damper("Shock", "shock", self.point("shock_chassis", "Shock", "Location Chassis"),
                        "trailing_link", self.point("shock_link", "Shock", "Location Link")))
            if e]
        return self.corner(links, forces, kingpin=None)

    def _tierod(self):
        c = self.point("tierod_chassis", "Tierod", "Location Chassis")
        g = self.point("tierod_upright", "Tierod", "Location Upright")
        return self.body_link("Tierod", "tierod", "SS", c, g, steer=True)

    def corner(self, links, forces, kingpin):
        guided = {"name": "upright", "origin": "wheel_center", "wheels": [self.wheel()],
                  "mass_elements": self.carrier_masses()}
        if kingpin:
            guided["kingpin"] = {"lower": kingpin[0], "upper": kingpin[1]}
        self.notes.append("spindle lumped with the upright (wheel spin removed); wheel "
                          "centre = spindle COM; loaded radius "
                          f"{self.r:g} m (rigid tyre)")
        return {"template": "independent", "mobility": 1, "side": "left",
                "guided_body": guided, "links": links, "force_elements": forces,
                "steering": {"rack_direction": [0.0, 1.0, 0.0]}}

    def solid_axle(self):
        for part in ("Knuckle", "Tierod", "Draglink", "Bell Crank"):
            if part in self.d:
                self.notes.append(f"{part}: the steering linkage is not converted (no "
                                  "counterpart in our template); the knuckles are welded to "
                                  "the axle straight ahead")
        left = self.vec("Spindle", "COM")
        right = [left[0], -left[1], left[2]]
        self.hp["axle_center"] = self.vec("Axle Tube", "COM")
        self.hp["wheel_center_left"], self.hp["wheel_center_right"] = left, right
        masses = [{"name": "axle_tube", "mass": self.num("Axle Tube", "Mass"),
                   "com": "axle_center", "inertia": self.tensor("Axle Tube")}]
        for side, c in (("left", "wheel_center_left"), ("right", "wheel_center_right")):
            masses.append({"name": f"spindle_{side}", "mass": self.num("Spindle", "Mass"),
                           "com": c, "inertia": self.tensor("Spindle")})
            if "Knuckle" in self.d:
                k = self.vec("Knuckle", "COM")
                masses.append({"name": f"knuckle_{side}", "mass": self.num("Knuckle", "Mass"),
                               "com": k if side == "left" else [k[0], -k[1], k[2]],
                               "inertia": self.tensor("Knuckle")})
        links, forces = [], []
        for block, tag in (("Upper Link", "upper"), ("Lower Link", "lower")):
            a, c = self.vec(block, "Location Axle"), self.vec(block, "Location Chassis")
            for side, s in (("left", 1.0), ("right", -1.0)):
                self.hp[f"{tag}_{side}_axle"] = [a[0], s * a[1], a[2]]
                self.hp[f"{tag}_{side}_chassis"] = [c[0], s * c[1], c[2]]
                link = self.body_link(block, f"{tag}_link_{side}", "SS", f"{tag}_{side}_chassis",
                                      f"{tag}_{side}_axle")
                if "com" in link and side == "right":
                    link["com"] = [link["com"][0], -link["com"][1], link["com"][2]]
                links.append(link)
        if "Trackbar" in self.d:
            self.point("trackbar_axle", "Trackbar", "Location Axle")
            self.point("trackbar_chassis", "Trackbar", "Location Chassis")
            links.append(self.body_link("Trackbar", "trackbar", "SS", "trackbar_chassis",
                                        "trackbar_axle"))
        for side, s in (("left", 1.0), ("right", -1.0)):
            for block, kind in (("Spring", "spring"), ("Shock", "damper")):
                a, c = self.vec(block, "Location Axle"), self.vec(block, "Location Chassis")
                self.hp[f"{block.lower()}_{side}_axle"] = [a[0], s * a[1], a[2]]
                self.hp[f"{block.lower()}_{side}_chassis"] = [c[0], s * c[1], c[2]]
                make = self.spring if kind == "spring" else self.damper
                e = make(block, f"{block.lower()}_{side}", f"{block.lower()}_{side}_chassis",
                         "axle", f"{block.lower()}_{side}_axle")
                if e:
                    forces.append(e)
        camber = float(self.d.get("Camber Angle (deg)", 0.0))
        toe = float(self.d.get("Toe Angle (deg)", 0.0))
        wheels = [{"side": side, "wheel_center": f"wheel_center_{side}",
                   "static_camber_deg": camber, "static_toe_deg": toe,
                   "loaded_radius": self.r} for side in ("left", "right")]
        return {"template": "rigid_axle", "mobility": 2, "side": "left",
                "guided_body": {"name": "axle", "origin": "axle_center", "wheels": wheels,
                                "mass_elements": masses},
                "links": links, "force_elements": forces}

    def convert(self):
        template = self.d.get("Template")
        if template in _NOT_EXPRESSIBLE:
            self.fail("Template", f"'{template}' cannot be expressed: "
                      f"{_NOT_EXPRESSIBLE[template]}")
        build = {"DoubleWishbone": self.double_wishbone,
                 "DoubleWishboneReduced": self.double_wishbone_reduced,
                 "MacPhersonStrut": self.macpherson, "MultiLink": self.multilink,
                 "SolidAxle": self.solid_axle}.get(template)
        if build is None:
            self.fail("Template", f"'{template}' is not one of {list(TEMPLATES)}")
        body = build()
        raw = {"name": self.name, "template": body.pop("template"),
               "description": f"{self.d.get('Name', self.path.stem)} (Chrono template "
                              f"{template}), converted by drake-susp import-chrono.",
               "source": {"citation": f"Project Chrono, {self.path.name} (BSD-3-Clause). "
                                      + NOTICE,
                          "choices": "; ".join(self.notes) + "."},
               "units": {"length": "m", "inertia": "kg*m^2"},
               "axes": {"x": "forward", "y": "left", "z": "up"},
               "side": body.pop("side"), "mobility": body.pop("mobility"),
               "hardpoints": self.hp}
        raw.update(body)
        return raw


def ConvertChronoSuspension(path, loaded_radius=0.3099, name=None):
    """A Chrono suspension JSON file -> raw drake-susp mapping (as the YAML
    file holds it).  Raises SuspensionDataError naming the file and the
    field (or the part that our templates cannot express)."""
    path = Path(path)
    data = read_chrono_json(path)
    return _Converter(path, data, float(loaded_radius), name or _model_name(path)).convert()


def chrono_to_yaml(path, loaded_radius=0.3099, name=None):
    """The converted file's text: a header naming the source, then YAML."""
    raw = ConvertChronoSuspension(path, loaded_radius, name)
    header = [f"# Converted from Project Chrono's {Path(path).name} by drake-susp import-chrono.",
              f"# {NOTICE}",
              "# Units m, ISO 8855 axes (x forward, y left, z up), left corner as in Chrono.",
              "# Choices: see source.choices below."]
    return "\n".join(header) + "\n" + yaml.safe_dump(raw, sort_keys=False, width=100)


def _model_name(path):
    """'HMMWV_DoubleWishboneFront' -> 'hmmwv_double_wishbone_front'."""
    out, prev = [], ""
    for c in Path(path).stem:
        if not c.isalnum():
            c = "_"
        elif c.isupper() and prev.islower():
            out.append("_")
        out.append(c.lower())
        prev = c
    return "".join(out).strip("_")
