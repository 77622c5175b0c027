"""Load a suspension hardpoint file (YAML) into a :class:`SuspensionSpec`.

The file declares its length unit and axes; every point, direction and
inertia is converted here, once, to SI in ISO 8855 axes.  Every problem is
reported as one :class:`SuspensionDataError` naming the file and the field.
"""

from importlib import resources
from pathlib import Path

import numpy as np
import yaml

from drake_susp.core.errors import SuspensionDataError
from drake_susp.core.geometry import frame_with_z, rotation_between, rs_arm_frame
from drake_susp.suspension.spec import (FORCE_TYPES, LINK_TYPES, ForceElement, GuidedBody, Link,
                   MassElement, SuspensionSpec, Wheel)
from drake_susp.core.units import INERTIA_UNITS, LENGTH_UNITS, axes_matrix
from drake_susp.suspension.extras import (ALIGNMENT_KEYS, parse_alignment, parse_bushings,
                                          parse_vehicle)

__all__ = ["load_suspension", "shipped_models", "resolve_model_path"]

_TOP_KEYS = {"name", "template", "description", "source", "units", "axes", "side",
             "mobility", "hardpoints", "guided_body", "links", "force_elements",
             "steering", "extends", "hardpoint_offsets", "load_cases",
             "vehicle", "bushings"}
_SOURCE_KEYS = {"citation", "choices", "licence"}
_UNIT_KEYS = {"length", "inertia"}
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
_PACKAGE = "drake_susp"


def shipped_models():
    """Names of the shipped suspension models."""
    root = resources.files(_PACKAGE) / "data" / "suspensions"
    return sorted(p.name[:-5] for p in root.iterdir() if p.name.endswith(".yaml"))


def resolve_model_path(model):
    """Path of a shipped model name, or ``model`` itself if it is a file."""
    path = Path(model)
    if path.suffix in (".yaml", ".yml") or path.exists():
        if not path.is_file():
            raise SuspensionDataError(model, "file", "no such file")
        return path
    candidate = resources.files(_PACKAGE) / "data" / "suspensions" / f"{model}.yaml"
    if not candidate.is_file():
        raise SuspensionDataError(model, "model", "not a file and not a shipped model; "
                                  f"shipped: {', '.join(shipped_models())}")
    return Path(str(candidate))


def load_suspension(model):
    """Load a shipped model name or a YAML path; return a SuspensionSpec (SI, ISO)."""
    path = resolve_model_path(model)
    raw = _read_yaml(path)
    if "extends" in raw:
        raw = _apply_extends(raw, path)
    return _Parser(path, raw).parse()


def _read_yaml(path):
    try:
        raw = yaml.safe_load(Path(path).read_text())
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}" if mark is not None else "document"
        raise SuspensionDataError(path, where, f"malformed YAML: "
                                  f"{getattr(exc, 'problem', exc)}") from None
    except OSError as exc:
        raise SuspensionDataError(path, "file", exc.strerror) from None
    if not isinstance(raw, dict):
        raise SuspensionDataError(path, "document", "expected a mapping at top level")
    return raw


def _apply_extends(raw, path):
    """Merge a variant file onto its base.  Offsets are converted from the
    variant's units/axes to the base file's units/axes."""
    unknown = set(raw) - {"name", "extends", "description", "source", "units", "axes",
                          "hardpoint_offsets"}
    if unknown:
        raise SuspensionDataError(path, sorted(unknown)[0],
                                  "unknown key in a variant file (extends)")
    base = raw["extends"]
    if not isinstance(base, str) or not base:
        raise SuspensionDataError(path, "extends", f"expected a model name or file, got {base!r}")
    local = path.parent / base
    base_path = local if local.is_file() else resolve_model_path(base)
    base = _read_yaml(base_path)
    merged = dict(base)
    for key in ("name", "description", "source"):
        if key in raw:
            merged[key] = raw[key]
    base_parser = _Parser(base_path, base)
    var_parser = _Parser(path, raw, side=base.get("side"))
    offsets = raw.get("hardpoint_offsets") or {}
    if not isinstance(offsets, dict):
        raise SuspensionDataError(path, "hardpoint_offsets", "expected a mapping")
    points = dict(base.get("hardpoints") or {})
    for name, off in offsets.items():
        if name not in points:
            raise SuspensionDataError(path, f"hardpoint_offsets.{name}",
                                      f"no hardpoint '{name}' in base {base_path.name}")
        d_iso = var_parser.vector(off, f"hardpoint_offsets.{name}") * var_parser.scale
        d_base = base_parser.T.T @ d_iso / base_parser.scale   # T is a signed permutation
        points[name] = list(np.asarray(points[name], float) + d_base)
    merged["hardpoints"] = points
    merged["_variant_of"] = str(base_path)
    return merged


class _Parser:
    """Validating converter for one raw YAML mapping."""

    def __init__(self, path, raw, side=None):
        self.path = Path(path)
        self.raw = raw
        units = raw.get("units")
        if not isinstance(units, dict):
            self.fail("units", "missing; declare e.g. {length: mm}")
        self.check_keys(units, _UNIT_KEYS, "units")
        length = units.get("length")
        if length not in LENGTH_UNITS:
            self.fail("units.length", f"'{length}' is not one of {sorted(LENGTH_UNITS)}")
        self.scale = LENGTH_UNITS[length]
        inertia = units.get("inertia", "kg*m^2")
        if inertia not in INERTIA_UNITS:
            self.fail("units.inertia", f"'{inertia}' is not one of {sorted(INERTIA_UNITS)}")
        self.inertia_scale = INERTIA_UNITS[inertia]
        self.units = {"length": length, "inertia": inertia}
        axes = raw.get("axes")
        if not isinstance(axes, dict):
            self.fail("axes", "missing; declare e.g. {x: forward, y: left, z: up}")
        self.check_keys(axes, {"x", "y", "z"}, "axes")
        try:
            self.T = axes_matrix(axes, side if side is not None else raw.get("side"))
        except ValueError as exc:
            self.fail("axes", str(exc))
        self.axes = dict(axes)

    # -- helpers ---------------------------------------------------------
    def fail(self, field, reason):
        raise SuspensionDataError(self.path, field, reason)

    def check_keys(self, mapping, allowed, where):
        if not isinstance(mapping, dict):
            self.fail(where, "expected a mapping")
        for key in mapping:
            if key not in allowed:
                self.fail(f"{where}.{key}" if where else key,
                          f"unknown key; expected one of {sorted(allowed)}")

    def require(self, mapping, key, where):
        if key not in mapping or mapping[key] is None:
            self.fail(f"{where}.{key}" if where else key, "missing")
        return mapping[key]

    def text(self, value, where):
        """A string field (names, types, sides)."""
        if not isinstance(value, str) or not value:
            self.fail(where, f"expected a name (text), got {value!r}")
        return value

    def number(self, value, where, positive=False, nonnegative=False):
        if isinstance(value, bool) or not isinstance(value, (int, float)) \
                or not np.isfinite(value):
            self.fail(where, f"expected a finite number, got {value!r}")
        if positive and value <= 0:
            self.fail(where, f"must be positive, got {value}")
        if nonnegative and value < 0:
            self.fail(where, f"must not be negative, got {value}")
        return float(value)

    def vector(self, value, where, n=3):
        if not isinstance(value, (list, tuple)) or len(value) != n:
            self.fail(where, f"expected a list of {n} numbers, got {value!r}")
        return np.array([self.number(v, f"{where}[{i}]") for i, v in enumerate(value)])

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
            self.fail(where, f"expected a hardpoint name, got {value!r}")
        if value not in self.points:
            self.fail(where, f"unknown hardpoint '{value}'")
        return value

    def inertia(self, value, where, rod_frame=None):
        """Inertia about the COM in ISO axes [kg*m^2].  ``rod_frame``: the
        link's frame (z along the rod or arm) for the link-frame forms."""
        if isinstance(value, list):
            t = self.vector(value, where, 6) * self.inertia_scale
            return self.T @ _tensor(t) @ self.T.T
        self.check_keys(value, _INERTIA_KEYS, where)
        frame = self.require(value, "frame", where)
        units = value.get("units")
        scale = self.inertia_scale
        if units is not None:
            if units not in INERTIA_UNITS:
                self.fail(f"{where}.units", f"'{units}' is not one of {sorted(INERTIA_UNITS)}")
            scale = INERTIA_UNITS[units]
        if rod_frame is None:
            self.fail(f"{where}.frame", f"frame '{frame}' is only valid on a link")
        if frame == "rod":
            m = self.vector(self.require(value, "moments", where), f"{where}.moments") * scale
            return rod_frame @ np.diag(m) @ rod_frame.T
        if frame == "reference_direction":
            t = self.vector(self.require(value, "tensor", where), f"{where}.tensor", 6) * scale
            ref = self.to_iso(self.vector(self.require(value, "reference_direction", where),
                                          f"{where}.reference_direction"))
            I_ref = self.T @ _tensor(t) @ self.T.T
            R = rotation_between(ref, rod_frame[:, 2])
            return R @ I_ref @ R.T
        self.fail(f"{where}.frame", f"'{frame}' is not one of ['rod', 'reference_direction']")

    def check_inertia(self, I, where):
        ev = np.linalg.eigvalsh(I)
        if ev.min() < 0 or ev.sum() - 2 * ev.max() < -1e-9 * max(ev.sum(), 1e-12):
            self.fail(where, f"not a physical inertia (principal moments {ev})")

    # -- sections --------------------------------------------------------
    def parse(self):
        raw = self.raw
        allowed = _TOP_KEYS | ({"_variant_of"} if "_variant_of" in raw else set())
        self.check_keys(raw, allowed, "")
        name = self.text(self.require(raw, "name", ""), "name")
        template = self.text(self.require(raw, "template", ""), "template")
        if template not in _TEMPLATES:
            self.fail("template", f"'{template}' is not one of {sorted(_TEMPLATES)}")
        mobility = self.number(self.require(raw, "mobility", ""), "mobility", positive=True)
        if mobility != int(mobility):
            self.fail("mobility", f"expected a whole number, got {mobility}")
        mobility = int(mobility)
        if mobility != _TEMPLATES[template]:
            self.fail("mobility", f"{mobility} contradicts template '{template}' "
                      f"(expects {_TEMPLATES[template]})")
        hp = self.require(raw, "hardpoints", "")
        if not isinstance(hp, dict) or not hp:
            self.fail("hardpoints", "expected a non-empty mapping of name: [x, y, z]")
        self.source_points = {k: self.vector(v, f"hardpoints.{k}") for k, v in hp.items()}
        self.points = {k: self.to_iso(v) for k, v in self.source_points.items()}
        guided = self.guided_body(self.require(raw, "guided_body", ""))
        links = self.links(self.require(raw, "links", ""), guided)
        forces = self.forces(raw.get("force_elements") or [], guided, links)
        rack = None
        steering = raw.get("steering")
        if steering is not None:
            self.check_keys(steering, {"rack_direction"}, "steering")
            rack = self.T @ self.vector(self.require(steering, "rack_direction", "steering"),
                                        "steering.rack_direction")
            if np.linalg.norm(rack) < 1e-12:
                self.fail("steering.rack_direction", "zero vector")
            rack = rack / np.linalg.norm(rack)
        if any(l.steer for l in links) and rack is None:
            self.fail("steering.rack_direction", "missing although a link has steer: true")
        source = raw.get("source") or {}
        self.check_keys(source, _SOURCE_KEYS, "source")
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
                                             f"{where}.corner_mass", positive=True),
               "lateral_g": self.number(raw.get("lateral_g", 0.8), f"{where}.lateral_g"),
               "longitudinal_g": self.number(raw.get("longitudinal_g", 0.8),
                                             f"{where}.longitudinal_g"),
               "support": []}
        names = {f.name for f in forces if f.type in ("spring", "spring_damper")}
        for i, item in enumerate(raw.get("support") or []):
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
        raw_wheels = self.require(g, "wheels", where)
        if not isinstance(raw_wheels, list) or not raw_wheels:
            self.fail(f"{where}.wheels", "expected a non-empty list")
        for i, w in enumerate(raw_wheels):
            ww = f"{where}.wheels[{i}]"
            self.check_keys(w, _WHEEL_KEYS, ww)
            side = self.text(self.require(w, "side", ww), f"{ww}.side")
            if side not in ("left", "right"):
                self.fail(f"{ww}.side", f"'{side}' is not 'left' or 'right'")
            sigma = 1.0 if side == "left" else -1.0
            c_name = self.point_name(self.require(w, "wheel_center", ww), f"{ww}.wheel_center")
            a = parse_alignment(self, w, ww, sigma)
            a = self.T @ self.vector(self.require(w, "spin_axis", ww), f"{ww}.spin_axis") \
                if a is None else a
            if np.linalg.norm(a) < 1e-12:
                self.fail(f"{ww}.spin_axis", "zero vector")
            a = a / np.linalg.norm(a)
            if sigma * a[1] <= 0:
                self.fail(f"{ww}.spin_axis", "must point outboard")
            r = self.number(self.require(w, "loaded_radius", ww), f"{ww}.loaded_radius",
                            positive=True) * self.scale
            wheels.append(Wheel(side, sigma, c_name, self.points[c_name], a, r))
        masses = []
        for i, m in enumerate(self.require(g, "mass_elements", where)):
            mw = f"{where}.mass_elements[{i}]"
            self.check_keys(m, _MASS_KEYS, mw)
            mass = self.number(self.require(m, "mass", mw), f"{mw}.mass", positive=True)
            com = self.point_ref(self.require(m, "com", mw), f"{mw}.com")
            I = self.inertia(self.require(m, "inertia", mw), f"{mw}.inertia")
            self.check_inertia(I, f"{mw}.inertia")
            masses.append(MassElement(str(m.get("name", f"mass{i}")), mass, com, I))
        if not masses:
            self.fail(f"{where}.mass_elements", "empty")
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
        if not isinstance(raw_links, list) or not raw_links:
            self.fail("links", "expected a non-empty list")
        links, names = [], {guided.name, "ground"}
        for i, l in enumerate(raw_links):
            where = f"links[{i}]"
            self.check_keys(l, _LINK_KEYS, where)
            name = self.text(self.require(l, "name", where), f"{where}.name")
            where = f"links[{i}] '{name}'"
            if name in names:
                self.fail(f"{where}.name", "duplicate body name")
            names.add(name)
            kind = self.text(self.require(l, "type", where), f"{where}.type")
            if kind not in LINK_TYPES:
                self.fail(f"{where}.type", f"'{kind}' is not one of {list(LINK_TYPES)}")
            chassis = self._names(self.require(l, "chassis", where), f"{where}.chassis",
                                  _CHASSIS_COUNT[kind], kind)
            guided_pts = self._names(self.require(l, "guided", where), f"{where}.guided",
                                     _GUIDED_COUNT[kind], kind)
            P = [self.points[n] for n in chassis]
            G = [self.points[n] for n in guided_pts]
            if kind == "RS":
                if np.linalg.norm(P[1] - P[0]) < _MIN_LINK_LENGTH:
                    self.fail(f"{where}.chassis", "the two axis points coincide (zero-length axis)")
                R_arm, length = rs_arm_frame(P[0], P[1], G[0])
                if length < _MIN_LINK_LENGTH:
                    self.fail(f"{where}.guided", f"apex {guided_pts[0]} lies on the hinge line "
                              f"{chassis[0]}-{chassis[1]} (zero arm length)")
                rod_frame = R_arm
                default_com = (P[0] + P[1] + G[0]) / 3
            elif kind == "SC":
                axis = G[1] - G[0]
                if np.linalg.norm(axis) < _MIN_LINK_LENGTH:
                    self.fail(f"{where}.guided", "the two strut-axis points coincide")
                length = np.linalg.norm(P[0] - G[0])
                rod_frame = frame_with_z(P[0] - G[0]) if length > 0 else None
                default_com = (P[0] + G[1]) / 2
                u = axis / np.linalg.norm(axis)
                off = P[0] - G[0] - u * ((P[0] - G[0]) @ u)
                if np.linalg.norm(off) > _MAX_STRUT_OFFSET:
                    self.fail(f"{where}.chassis", f"top mount {chassis[0]} lies "
                              f"{np.linalg.norm(off) * 1e3:.3f} mm off the strut axis "
                              f"{guided_pts[0]}-{guided_pts[1]} (tolerance "
                              f"{_MAX_STRUT_OFFSET * 1e3:g} mm)")
                if any(x.type == "SC" for x in links):
                    self.fail(f"{where}.type", "the template takes one SC strut")
            else:
                length = np.linalg.norm(G[0] - P[0])
                rod_frame = frame_with_z(G[0] - P[0]) if length > 0 else None
                default_com = (P[0] + G[0]) / 2
            if length < _MIN_LINK_LENGTH:
                self.fail(f"{where}", f"zero length ({length:.3g} m) between "
                          f"{chassis[0]} and {guided_pts[0]}")
            mass = self.number(self.require(l, "mass", where), f"{where}.mass", positive=True)
            com = self.point_ref(l["com"], f"{where}.com") if "com" in l else default_com
            I = self.inertia(self.require(l, "inertia", where), f"{where}.inertia", rod_frame)
            self.check_inertia(I, f"{where}.inertia")
            steer = l.get("steer", False)
            if not isinstance(steer, bool):
                self.fail(f"{where}.steer", "expected true or false")
            if steer and kind != "SS":
                self.fail(f"{where}.steer", "only an SS rod can sit on the steering rack")
            top = l.get("top_mount", "universal")
            if top != "universal":
                self.fail(f"{where}.top_mount", "only 'universal' is supported (a spherical "
                          "top mount leaves the strut spin as a passive mobility)")
            links.append(Link(name, kind, chassis, guided_pts, mass, com, I, steer, top))
        return links

    def _names(self, value, where, n, kind):
        names = [value] if isinstance(value, str) else value
        if not isinstance(names, list) or len(names) != n:
            self.fail(where, f"a {kind} link needs {n} point name(s), got {value!r}")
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
            kind = self.text(self.require(f, "type", where), f"{where}.type")
            if kind not in FORCE_TYPES:
                self.fail(f"{where}.type", f"'{kind}' is not one of {list(FORCE_TYPES)}")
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
                                nonnegative=True) * self.scale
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
                                nonnegative=True) / self.scale
                L0 = self.number(self.require(f, "free_length", where), f"{where}.free_length",
                                 positive=True) * self.scale
            if kind in ("damper", "spring_damper"):
                c = self.number(self.require(f, "damping", where), f"{where}.damping",
                                nonnegative=True) / self.scale
            if np.linalg.norm(self.points[chassis] - self.points[point]) < _MIN_LINK_LENGTH:
                self.fail(where, "zero length between its end points")
            out.append(ForceElement(name, kind, chassis, body, point, None, k, L0, c))
        return out


def _tensor(t):
    """[Ixx, Iyy, Izz, Ixy, Ixz, Iyz] -> symmetric 3x3."""
    xx, yy, zz, xy, xz, yz = t
    return np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
