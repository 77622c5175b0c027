"""Load a suspension hardpoint file (YAML) into a :class:`SuspensionSpec`.

The file declares its length unit and axes; every point, direction and
inertia is converted here, once, to SI in ISO 8855 axes.  Every problem is
reported as one :class:`SuspensionDataError` naming the file and the field.
"""

from pathlib import Path

import numpy as np

from drake_susp.core.geometry import frame_with_z, norm3, rotation_between, rs_arm_frame
from drake_susp.core.schema import Checker, describe_value
from drake_susp.core.units import INERTIA_UNITS, LENGTH_UNITS, axes_matrix, derived_unit, to_si
from drake_susp.core.yamlio import (INHERIT_ALIASES, INHERIT_KEY, read_with_extends,
                                    resolve_data_file, shipped_names)
from drake_susp.suspension.spec import (FORCE_TYPES, LINK_TYPES, ForceElement, GuidedBody, Link,
                   MassElement, SuspensionSpec, Wheel)
from drake_susp.suspension.extras import (ALIGNMENT_KEYS, parse_alignment, parse_bushings,
                                          parse_vehicle)

__all__ = ["load_suspension", "shipped_models", "resolve_model_path"]

_TOP_KEYS = {"name", "template", "description", "source", "units", "axes", "side",
             "mobility", "hardpoints", "guided_body", "links", "force_elements",
             "steering", "hardpoint_offsets", "load_cases", "vehicle", "bushings",
             INHERIT_KEY, *INHERIT_ALIASES}
_VARIANT_KEYS = {"name", "description", "source", "units", "axes", "hardpoint_offsets",
                 INHERIT_KEY, *INHERIT_ALIASES}
_SOURCE_KEYS = {"citation", "choices", "licence"}
#: units keys -> quantity; all but length are optional (defaults below)
_UNIT_KEYS = {"length": "length", "inertia": "inertia", "stiffness": "stiffness",
              "damping": "damping", "torsional_stiffness": "torsional_stiffness"}
_GUIDED_KEYS = {"name", "origin", "wheels", "mass_elements", "kingpin",
                "track_alteration_point"}
_WHEEL_KEYS = {"side", "wheel_center", "spin_axis", "loaded_radius", *ALIGNMENT_KEYS}
_MASS_KEYS = {"name", "mass", "com", "inertia"}
_LINK_KEYS = {"name", "type", "chassis", "guided", "mass", "com", "inertia", "steer",
              "top_mount"}
_FORCE_KEYS = {"name", "type", "chassis", "body", "point", "link", "stiffness",
               "free_length", "damping"}
_LOAD_CASE_KEYS = {"corner_mass", "lateral_g", "longitudinal_g", "support"}
_INERTIA_KEYS = {"frame", "moments", "tensor", "reference_direction", "units"}
_TEMPLATES = {"independent": 1, "rigid_axle": 2}
_LINE = {"chassis", "body", "point"}
_FORCE_FIELDS = {"spring": _LINE | {"stiffness", "free_length"},
                 "damper": _LINE | {"damping"},
                 "spring_damper": _LINE | {"stiffness", "free_length", "damping"},
                 "torsional_spring": {"link", "stiffness"}}
_GUIDED_COUNT = {"SS": 1, "RS": 1, "SC": 2}
_CHASSIS_COUNT = {"SS": 1, "RS": 2, "SC": 1}
#: Minimum link length [m]; shorter links are rejected as degenerate.
_MIN_LINK_LENGTH = 1e-6
#: Largest distance [m] of a strut top mount from the guided body's strut
#: axis that assembly may absorb (rounded design data, ~0.01 mm).
_MAX_STRUT_OFFSET = 5e-4
_KIND = "suspensions"


def shipped_models():
    """Names of the shipped suspension models."""
    return shipped_names(_KIND)


def resolve_model_path(model):
    """Path of a shipped model name, or ``model`` itself if it is a file."""
    return resolve_data_file(model, _KIND)


def load_suspension(model):
    """Load a shipped model name or a YAML path; return a SuspensionSpec (SI, ISO).

    A file may extend another (key ``extends``; ``base`` is an alias): it
    then holds only ``hardpoint_offsets`` (in its own units and axes) and
    its name, description and source."""
    chain = read_with_extends(resolve_model_path(model), _KIND)
    path, raw = chain[0]
    for var_path, var_raw in chain[1:]:
        raw = _apply_variant(raw, chain[0], var_path, var_raw)
        path = var_path
    return _Parser(path, raw).parse()


def _apply_variant(merged, root, path, raw):
    """Merge the variant ``raw`` (file ``path``) onto ``merged``, whose
    hardpoints are in the units/axes of the root file ``root`` (path, raw).
    Offsets are converted from the variant's units/axes to the root's."""
    checker = Checker(path)
    checker.mapping(raw, "", _VARIANT_KEYS)
    root_path, root_raw = root
    merged = dict(merged)
    for key in ("name", "description", "source"):
        if key in raw:
            merged[key] = raw[key]
    base_parser = _Parser(root_path, root_raw)
    var_parser = _Parser(path, raw, side=root_raw.get("side"))
    offsets = checker.mapping(raw.get("hardpoint_offsets") or {}, "hardpoint_offsets")
    points = dict(checker.mapping(root_raw.get("hardpoints") or {}, "hardpoints"))
    for name, off in offsets.items():
        if name not in points:
            checker.fail(f"hardpoint_offsets.{name}",
                         f"no hardpoint '{name}' in base {root_path.name}")
        base_point = base_parser.vector(points[name], f"hardpoints.{name}")
        d_iso = var_parser.to_iso(var_parser.vector(off, f"hardpoint_offsets.{name}"))
        d_base = base_parser.T.T @ d_iso / base_parser.scale   # T is a signed permutation
        points[name] = list(base_point + d_base)
    merged["hardpoints"] = points
    merged["_variant_of"] = str(root_path)
    for key in (INHERIT_KEY, *INHERIT_ALIASES):
        merged.pop(key, None)
    return merged


class _Parser(Checker):
    """Validating converter for one raw YAML mapping."""

    def __init__(self, path, raw, side=None):
        super().__init__(Path(path))
        self.path = self.source
        self.raw = raw
        self.mapping(raw, "")
        units = raw.get("units")
        if units is None:
            self.fail("units", "missing; declare e.g. {length: mm}")
        self.mapping(units, "units", set(_UNIT_KEYS), example="{length: mm}")
        length = self.text(units.get("length"), "units.length", example="mm")
        if length not in LENGTH_UNITS:
            self.fail("units.length", f"'{length}' is not one of {sorted(LENGTH_UNITS)}")
        self.scale = LENGTH_UNITS[length]
        self.units = {"length": length}
        self.unit_scale = {}
        for key, quantity in _UNIT_KEYS.items():
            if key == "length":
                continue
            # inertia defaults to kg*m^2; the others to N/<length>, N*s/<length>, ...
            default = "kg*m^2" if key == "inertia" else derived_unit(quantity, length)
            unit = units.get(key, default)
            self.unit_scale[key] = self._unit(unit, f"units.{key}", quantity)
            self.units[key] = unit
        self.inertia_scale = self.unit_scale["inertia"]
        axes = raw.get("axes")
        if axes is None:
            self.fail("axes", "missing; declare e.g. {x: forward, y: left, z: up}")
        self.mapping(axes, "axes", {"x", "y", "z"}, example="{x: forward, y: left, z: up}")
        if side is None:
            side = raw.get("side")
            if side is not None:
                self.text(side, "side", choices=("left", "right"))
        try:
            self.T = axes_matrix(axes, side)
        except ValueError as exc:
            self.fail("axes", str(exc))
        self.axes = dict(axes)

    # -- helpers ---------------------------------------------------------
    def _unit(self, unit, where, quantity):
        """SI factor of ``unit`` (a declared unit of ``quantity``)."""
        self.text(unit, where, example=derived_unit(quantity, "mm")
                  if quantity != "inertia" else "kg*mm^2")
        try:
            return to_si(1.0, unit, quantity)
        except ValueError as exc:
            self.fail(where, f"'{unit}' is not one of {sorted(INERTIA_UNITS)}"
                      if quantity == "inertia" else str(exc))

    def check_keys(self, mapping, allowed, where):
        self.mapping(mapping, where, allowed)

    def vector(self, value, where, n=3, quantity="length", scale=None):
        """A list of ``n`` numbers as written (source units); each is
        range-checked as ``quantity`` after ``scale`` (default the length
        scale for lengths, 1 otherwise)."""
        if scale is None:
            scale = self.scale if quantity == "length" else 1.0
        self.numbers(value, where, n, quantity, scale)
        return np.array(value, float)

    def direction(self, value, where):
        """A direction written in source axes -> ISO (not normalised)."""
        return self.T @ self.vector(value, where, quantity="factor")

    def to_iso(self, p_source):
        return self.T @ p_source * self.scale

    def point_ref(self, value, where):
        """A hardpoint name or inline coordinates -> ISO point [m]."""
        if isinstance(value, str):
            if value not in self.points:
                self.fail(where, f"unknown hardpoint '{value}'")
            return self.points[value]
        return self.to_iso(self.vector(value, where))

    def point_name(self, value, where):
        if not isinstance(value, str):
            self.fail(where, f"expected a hardpoint name, got {describe_value(value)}")
        if value not in self.points:
            self.fail(where, f"unknown hardpoint '{value}'")
        return value

    def inertia(self, value, where, rod_frame=None):
        """Inertia about the COM in ISO axes [kg*m^2].  ``rod_frame``: the
        link's frame (z along the rod or arm) for the link-frame forms."""
        if isinstance(value, list):
            t = self.vector(value, where, 6, "inertia", self.inertia_scale) * self.inertia_scale
            return self.T @ _tensor(t) @ self.T.T
        if not isinstance(value, dict):
            self.fail(where, "expected a list [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] or a mapping "
                      f"{{frame: ...}}, got {describe_value(value)}")
        self.mapping(value, where, _INERTIA_KEYS)
        frame = self.text(self.require(value, "frame", where), f"{where}.frame",
                          choices=("rod", "reference_direction"))
        scale = self.inertia_scale
        if value.get("units") is not None:
            scale = self._unit(value["units"], f"{where}.units", "inertia")
        if rod_frame is None:
            self.fail(f"{where}.frame", f"frame '{frame}' is only valid on a link")
        if frame == "rod":
            m = self.vector(self.require(value, "moments", where), f"{where}.moments", 3,
                            "inertia", scale) * scale
            return rod_frame @ np.diag(m) @ rod_frame.T
        if frame == "reference_direction":
            t = self.vector(self.require(value, "tensor", where), f"{where}.tensor", 6,
                            "inertia", scale) * scale
            ref = self.to_iso(self.vector(self.require(value, "reference_direction", where),
                                          f"{where}.reference_direction", quantity="factor"))
            I_ref = self.T @ _tensor(t) @ self.T.T
            R = rotation_between(ref, rod_frame[:, 2])
            return R @ I_ref @ R.T
        self.fail(f"{where}.frame", f"'{frame}' is not one of ['rod', 'reference_direction']")

    def check_inertias(self, items):
        """Each (I, where) of ``items`` must be a physical inertia: principal
        moments non-negative and obeying the triangle inequality (one
        eigenvalue call for all)."""
        if not items:
            return
        for ev, (_, where) in zip(np.linalg.eigvalsh(np.array([I for I, _ in items])), items):
            if ev.min() < 0 or ev.sum() - 2 * ev.max() < -1e-9 * max(ev.sum(), 1e-12):
                self.fail(where, f"not a physical inertia (principal moments {ev})")

    # -- sections --------------------------------------------------------
    def parse(self):
        raw = self.raw
        allowed = _TOP_KEYS | ({"_variant_of"} if "_variant_of" in raw else set())
        self.check_keys(raw, allowed, "")
        name = self.text(self.require(raw, "name", ""), "name")
        template = self.text(self.require(raw, "template", ""), "template", choices=_TEMPLATES)
        mobility = self.number(self.require(raw, "mobility", ""), "mobility", positive=True)
        if mobility != int(mobility):
            self.fail("mobility", f"expected a whole number, got {mobility}")
        mobility = int(mobility)
        if mobility != _TEMPLATES[template]:
            self.fail("mobility", f"{mobility} contradicts template '{template}' "
                      f"(expects {_TEMPLATES[template]})")
        hp = self.require(raw, "hardpoints", "")
        self.mapping(hp, "hardpoints", example="name: [x, y, z]")
        if not hp:
            self.fail("hardpoints", "expected a non-empty mapping of name: [x, y, z]")
        self.source_points = {k: self.vector(v, f"hardpoints.{k}") for k, v in hp.items()}
        self.points = {k: self.to_iso(v) for k, v in self.source_points.items()}
        guided = self.guided_body(self.require(raw, "guided_body", ""))
        sides = sorted(w.side for w in guided.wheels)
        if (len(sides) != 1) if template == "independent" else (sides != ["left", "right"]):
            need = "one wheel" if template == "independent" else "a left and a right wheel"
            self.fail("guided_body.wheels", f"a '{template}' suspension needs {need}, "
                      f"got {', '.join(sides)}")
        links = self.links(self.require(raw, "links", ""), guided)
        forces = self.forces(self.sequence(raw.get("force_elements") or [], "force_elements",
                                           what="force elements"), guided, links)
        rack = None
        steering = raw.get("steering")
        if steering is not None:
            self.check_keys(steering, {"rack_direction"}, "steering")
            rack = self.direction(self.require(steering, "rack_direction", "steering"),
                                  "steering.rack_direction")
            if norm3(rack) < 1e-12:
                self.fail("steering.rack_direction", "zero vector")
            rack = rack / norm3(rack)
        if any(l.steer for l in links) and rack is None:
            self.fail("steering.rack_direction", "missing although a link has steer: true")
        source = raw.get("source") or {}
        self.check_keys(source, _SOURCE_KEYS, "source")
        for key, value in source.items():
            self.text(value, f"source.{key}")
        if raw.get("description") is not None:
            self.text(raw["description"], "description")
        return SuspensionSpec(
            name=str(name), source_file=str(self.path), template=template,
            mobility=mobility, hardpoints=self.points, hardpoints_source=self.source_points,
            units=self.units, axes=self.axes, T_source=self.T, length_scale=self.scale,
            guided=guided, links=tuple(links), force_elements=tuple(forces),
            rack_direction=rack, description=str(raw.get("description", "")).strip(),
            citation=str(source.get("citation", "")).strip(),
            choices=str(source.get("choices", "")).strip(),
            extra={"variant_of": raw.get("_variant_of"),
                   "load_cases": self.load_cases(raw.get("load_cases"), forces),
                   **self.extras(raw, links)})

    def load_cases(self, raw, forces):
        """Static load-case data: corner mass [kg] per wheel, the lateral and
        longitudinal levels [g], and the supports that carry the load (force
        element names, or lines {name, chassis, guided} of points)."""
        if raw is None:
            return None
        where = "load_cases"
        self.check_keys(raw, _LOAD_CASE_KEYS, where)
        out = {"corner_mass_kg": self.number(self.require(raw, "corner_mass", where),
                                             f"{where}.corner_mass", "mass", positive=True),
               "lateral_g": self.number(raw.get("lateral_g", 0.8), f"{where}.lateral_g"),
               "longitudinal_g": self.number(raw.get("longitudinal_g", 0.8),
                                             f"{where}.longitudinal_g"),
               "support": []}
        names = {f.name for f in forces if f.type in ("spring", "spring_damper")}
        for i, item in enumerate(self.sequence(raw.get("support") or [], f"{where}.support",
                                               what="supports")):
            w = f"{where}.support[{i}]"
            if isinstance(item, str):
                if item not in names:
                    self.fail(w, f"'{item}' is not a spring of this file ({sorted(names)})")
                out["support"].append({"name": item})
                continue
            self.check_keys(item, {"name", "chassis", "guided"}, w)
            out["support"].append({"name": self.text(self.require(item, "name", w), f"{w}.name"),
                                   "chassis": self.point_ref(self.require(item, "chassis", w),
                                                             f"{w}.chassis"),
                                   "guided": self.point_ref(self.require(item, "guided", w),
                                                            f"{w}.guided")})
        return out

    def extras(self, raw, links):
        """Optional blocks (suspension.extras): vehicle data and bushings."""
        return {"vehicle": parse_vehicle(self, raw), "bushings": parse_bushings(self, raw, links)}

    def guided_body(self, g):
        where = "guided_body"
        self.check_keys(g, _GUIDED_KEYS, where)
        wheels = []
        raw_wheels = self.sequence(self.require(g, "wheels", where), f"{where}.wheels",
                                   nonempty=True, what="wheels")
        for i, w in enumerate(raw_wheels):
            ww = f"{where}.wheels[{i}]"
            self.check_keys(w, _WHEEL_KEYS, ww)
            side = self.text(self.require(w, "side", ww), f"{ww}.side", choices=("left", "right"))
            sigma = 1.0 if side == "left" else -1.0
            c_name = self.point_name(self.require(w, "wheel_center", ww), f"{ww}.wheel_center")
            a = parse_alignment(self, w, ww, sigma)
            if a is None:
                a = self.direction(self.require(w, "spin_axis", ww), f"{ww}.spin_axis")
            if norm3(a) < 1e-12:
                self.fail(f"{ww}.spin_axis", "zero vector")
            a = a / norm3(a)
            if sigma * a[1] <= 0:
                self.fail(f"{ww}.spin_axis", "must point outboard")
            r = self.number(self.require(w, "loaded_radius", ww), f"{ww}.loaded_radius",
                            "length", self.scale, positive=True)
            wheels.append(Wheel(side, sigma, c_name, self.points[c_name], a, r))
        masses, inertias = [], []
        raw_masses = self.sequence(self.require(g, "mass_elements", where),
                                   f"{where}.mass_elements", what="mass elements")
        for i, m in enumerate(raw_masses):
            mw = f"{where}.mass_elements[{i}]"
            self.check_keys(m, _MASS_KEYS, mw)
            mass = self.number(self.require(m, "mass", mw), f"{mw}.mass", "mass", positive=True)
            com = self.point_ref(self.require(m, "com", mw), f"{mw}.com")
            I = self.inertia(self.require(m, "inertia", mw), f"{mw}.inertia")
            inertias.append((I, f"{mw}.inertia"))
            mname = self.text(m["name"], f"{mw}.name") if "name" in m else f"mass{i}"
            masses.append(MassElement(mname, mass, com, I))
        if not masses:
            self.fail(f"{where}.mass_elements", "empty")
        self.check_inertias(inertias)
        kingpin = None
        if g.get("kingpin") is not None:
            k = g["kingpin"]
            self.check_keys(k, {"lower", "upper"}, f"{where}.kingpin")
            kingpin = (self.point_name(self.require(k, "lower", f"{where}.kingpin"),
                                       f"{where}.kingpin.lower"),
                       self.point_name(self.require(k, "upper", f"{where}.kingpin"),
                                       f"{where}.kingpin.upper"))
        tap = g.get("track_alteration_point")
        if tap is not None:
            tap = self.point_name(tap, f"{where}.track_alteration_point")
        origin = self.point_ref(self.require(g, "origin", where), f"{where}.origin")
        return GuidedBody(self.text(self.require(g, "name", where), f"{where}.name"), origin,
                          tuple(wheels),
                          tuple(masses), kingpin, tap)

    def links(self, raw_links, guided):
        self.sequence(raw_links, "links", nonempty=True, what="links")
        links, names, inertias = [], {guided.name, "ground"}, []
        self.link_frames = {}
        for i, l in enumerate(raw_links):
            where = f"links[{i}]"
            self.check_keys(l, _LINK_KEYS, where)
            name = self.text(self.require(l, "name", where), f"{where}.name")
            where = f"links[{i}] '{name}'"
            if name in names:
                self.fail(f"{where}.name", "duplicate body name")
            names.add(name)
            kind = self.text(self.require(l, "type", where), f"{where}.type", choices=LINK_TYPES)
            chassis = self._names(self.require(l, "chassis", where), f"{where}.chassis",
                                  _CHASSIS_COUNT[kind], kind)
            guided_pts = self._names(self.require(l, "guided", where), f"{where}.guided",
                                     _GUIDED_COUNT[kind], kind)
            P = [self.points[n] for n in chassis]
            G = [self.points[n] for n in guided_pts]
            if kind == "RS":
                if norm3(P[1] - P[0]) < _MIN_LINK_LENGTH:
                    self.fail(f"{where}.chassis", "the two axis points coincide (zero-length axis)")
                R_arm, length = rs_arm_frame(P[0], P[1], G[0])
                if length < _MIN_LINK_LENGTH:
                    self.fail(f"{where}.guided", f"apex {guided_pts[0]} lies on the hinge line "
                              f"{chassis[0]}-{chassis[1]} (zero arm length)")
                rod_frame = R_arm
                default_com = (P[0] + P[1] + G[0]) / 3
            elif kind == "SC":
                axis = G[1] - G[0]
                if norm3(axis) < _MIN_LINK_LENGTH:
                    self.fail(f"{where}.guided", "the two strut-axis points coincide")
                length = norm3(P[0] - G[0])
                rod_frame = frame_with_z(P[0] - G[0]) if length > 0 else None
                default_com = (P[0] + G[1]) / 2
                u = axis / norm3(axis)
                off = P[0] - G[0] - u * ((P[0] - G[0]) @ u)
                if norm3(off) > _MAX_STRUT_OFFSET:
                    self.fail(f"{where}.chassis", f"top mount {chassis[0]} lies "
                              f"{norm3(off) * 1e3:.3f} mm off the strut axis "
                              f"{guided_pts[0]}-{guided_pts[1]} (tolerance "
                              f"{_MAX_STRUT_OFFSET * 1e3:g} mm)")
                if any(x.type == "SC" for x in links):
                    self.fail(f"{where}.type", "the template takes one SC strut")
            else:
                length = norm3(G[0] - P[0])
                rod_frame = frame_with_z(G[0] - P[0]) if length > 0 else None
                default_com = (P[0] + G[0]) / 2
            if length < _MIN_LINK_LENGTH:
                self.fail(f"{where}", f"zero length ({length:.3g} m) between "
                          f"{chassis[0]} and {guided_pts[0]}")
            mass = self.number(self.require(l, "mass", where), f"{where}.mass", "mass",
                               positive=True)
            com = self.point_ref(l["com"], f"{where}.com") if "com" in l else default_com
            I = self.inertia(self.require(l, "inertia", where), f"{where}.inertia", rod_frame)
            inertias.append((I, f"{where}.inertia"))
            steer = self.flag(l.get("steer", False), f"{where}.steer")
            if steer and kind != "SS":
                self.fail(f"{where}.steer", "only an SS rod can sit on the steering rack")
            top = l.get("top_mount", "universal")
            if top != "universal":
                self.fail(f"{where}.top_mount", "only 'universal' is supported (a spherical "
                          "top mount leaves the strut spin as a passive mobility)")
            links.append(Link(name, kind, chassis, guided_pts, mass, com, I, steer, top))
            if kind != "SC":     # the bushings' 'link' frame (SC bushings are refused)
                self.link_frames[name] = rod_frame
        self.check_inertias(inertias)
        return links

    def _names(self, value, where, n, kind):
        names = [value] if isinstance(value, str) else value
        if not isinstance(names, list) or len(names) != n:
            self.fail(where, f"a {kind} link needs {n} point name(s), "
                      f"got {describe_value(value)}")
        return tuple(self.point_name(v, f"{where}[{i}]" if n > 1 else where)
                     for i, v in enumerate(names))

    def forces(self, raw_forces, guided, links):
        bodies = {guided.name} | {l.name for l in links}
        out = []
        for i, f in enumerate(raw_forces):
            where = f"force_elements[{i}]"
            self.check_keys(f, _FORCE_KEYS, where)
            name = self.text(self.require(f, "name", where), f"{where}.name")
            where = f"force_elements[{i}] '{name}'"
            kind = self.text(self.require(f, "type", where), f"{where}.type", choices=FORCE_TYPES)
            extra = set(f) - {"name", "type"} - _FORCE_FIELDS[kind]
            if extra:
                self.fail(f"{where}.{sorted(extra)[0]}", f"not used by a '{kind}' element; "
                          f"expected {sorted(_FORCE_FIELDS[kind])}")
            if kind == "torsional_spring":
                link = self.text(self.require(f, "link", where), f"{where}.link")
                match = [l for l in links if l.name == link]
                if not match or match[0].type != "SC":
                    self.fail(f"{where}.link", f"'{link}' is not an SC link")
                k = self.number(self.require(f, "stiffness", where), f"{where}.stiffness",
                                "torsional_stiffness", self.unit_scale["torsional_stiffness"],
                                nonnegative=True, unit_text=self.units["torsional_stiffness"])
                out.append(ForceElement(name, kind, link=link, stiffness=k))
                continue
            chassis = self.point_name(self.require(f, "chassis", where), f"{where}.chassis")
            body = self.text(self.require(f, "body", where), f"{where}.body")
            if body not in bodies:
                self.fail(f"{where}.body", f"unknown body '{body}'; bodies: {sorted(bodies)}")
            point = self.point_name(self.require(f, "point", where), f"{where}.point")
            k = L0 = c = 0.0
            if kind in ("spring", "spring_damper"):
                k = self.number(self.require(f, "stiffness", where), f"{where}.stiffness",
                                "stiffness", self.unit_scale["stiffness"], nonnegative=True,
                                unit_text=self.units["stiffness"])
                L0 = self.number(self.require(f, "free_length", where), f"{where}.free_length",
                                 "length", self.scale, positive=True)
            if kind in ("damper", "spring_damper"):
                c = self.number(self.require(f, "damping", where), f"{where}.damping",
                                "damping", self.unit_scale["damping"], nonnegative=True,
                                unit_text=self.units["damping"])
            if norm3(self.points[chassis] - self.points[point]) < _MIN_LINK_LENGTH:
                self.fail(where, "zero length between its end points")
            out.append(ForceElement(name, kind, chassis, body, point, None, k, L0, c))
        return out


def _tensor(t):
    """[Ixx, Iyy, Izz, Ixy, Ixz, Iyz] -> symmetric 3x3."""
    xx, yy, zz, xy, xz, yz = t
    return np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
