"""Design variables and variants of a suspension data file.

A design variable is a hardpoint coordinate (``upper_front_chassis.x``, in
ISO axes, metres internally, millimetres on the command line), a wheel's
loaded radius (``loaded_radius.left``) or an SS rod's length
(``tierod.length``; the rod's guided-body end then has to move to close the
loop, see docs/studies.md).  A variant is the base spec with some of these
changed; it is built in memory from the parsed base file (no YAML parse,
no plant), which is what makes thousands of variants cheap.
"""

import dataclasses
import re

import numpy as np

from drake_susp.core.errors import UsageError
from drake_susp.kinematics.batched import MinimalClosure

__all__ = ["DesignVariable", "parse_variable", "parse_bounds", "variant_hardpoints",
           "VariantClosure", "VariantSpec", "design_variables", "AXES"]

AXES = {"x": 0, "y": 1, "z": 2}


@dataclasses.dataclass(frozen=True)
class DesignVariable:
    """``kind`` 'hardpoint' (``name`` a hardpoint, ``axis`` x/y/z, value
    in m, ISO), 'radius' (``name`` a wheel side, m) or 'length' (``name``
    an SS link, m).  ``label`` is how the user wrote it."""
    kind: str
    name: str
    axis: str = None

    @property
    def label(self):
        return {"hardpoint": f"{self.name}.{self.axis}", "radius": f"loaded_radius.{self.name}",
                "length": f"{self.name}.length"}[self.kind]

    def value(self, spec):
        """The design value [m]."""
        if self.kind == "hardpoint":
            return float(spec.hardpoints[self.name][AXES[self.axis]])
        if self.kind == "radius":
            return next(w.loaded_radius for w in spec.guided.wheels if w.side == self.name)
        link = next(l for l in spec.links if l.name == self.name)
        return float(np.linalg.norm(spec.hardpoints[link.guided[0]]
                                    - spec.hardpoints[link.chassis[0]]))


def parse_variable(spec, text):
    """'hardpoint.axis', 'loaded_radius.side' or 'link.length' -> DesignVariable;
    UsageError naming the model and the unknown part."""
    name, sep, axis = text.rpartition(".")
    where = f"{spec.source_file}: design variable '{text}'"
    if not sep or not name:
        raise UsageError(f"{where}: expected hardpoint.axis (axis x, y or z), "
                         "loaded_radius.<side> or <link>.length")
    if name == "loaded_radius":
        sides = [w.side for w in spec.guided.wheels]
        if axis not in sides:
            raise UsageError(f"{where}: no wheel on side '{axis}' (wheels: {', '.join(sides)})")
        return DesignVariable("radius", axis)
    if axis == "length":
        rods = [l.name for l in spec.links if l.type == "SS"]
        if name not in rods:
            raise UsageError(f"{where}: '{name}' is not an SS link (SS links: "
                             f"{', '.join(rods)})")
        return DesignVariable("length", name)
    if name not in spec.hardpoints:
        raise UsageError(f"{where}: unknown hardpoint '{name}' (hardpoints: "
                         f"{', '.join(spec.hardpoints)})")
    if axis not in AXES:
        raise UsageError(f"{where}: unknown axis '{axis}' (expected x, y or z)")
    return DesignVariable("hardpoint", name, axis)


_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def parse_bounds(spec, text):
    """'var=lo:hi' or 'var=±d' / 'var=+-d' [mm, about the design value] ->
    (DesignVariable, lo [m], hi [m]) as absolute bounds on the variable's
    change from design."""
    var, sep, rng = text.partition("=")
    if not sep:
        raise UsageError(f"--vary '{text}': expected variable=lo:hi or variable=±d [mm]")
    v = parse_variable(spec, var.strip())
    rng = rng.strip()
    m = re.fullmatch(rf"(?:±|\+-|\+/-)({_NUM})", rng)
    if m:
        d = float(m.group(1))
        lo, hi = -d, d
    else:
        m = re.fullmatch(rf"({_NUM}):({_NUM})", rng)
        if not m:
            raise UsageError(f"--vary '{text}': expected lo:hi or ±d in mm")
        lo, hi = float(m.group(1)), float(m.group(2))
    if not (np.isfinite(lo) and np.isfinite(hi)) or hi < lo:
        raise UsageError(f"--vary '{text}': the range must be finite with lo <= hi")
    if hi == lo:
        raise UsageError(f"--vary '{text}': empty range")
    return v, lo * 1e-3, hi * 1e-3


def design_variables(spec, kinds=("hardpoint",)):
    """Every design variable of ``spec`` of the given kinds, in a fixed order."""
    out = []
    if "hardpoint" in kinds:
        out += [DesignVariable("hardpoint", n, a) for n in spec.hardpoints for a in AXES]
    if "length" in kinds:
        out += [DesignVariable("length", l.name) for l in spec.links if l.type == "SS"]
    if "radius" in kinds:
        out += [DesignVariable("radius", w.side) for w in spec.guided.wheels]
    return out


def variant_hardpoints(spec, variables, deltas):
    """(hardpoints, loaded radii, SS rod lengths) of the variant whose
    variables change by ``deltas`` [m] from design (may be complex).  A
    length variable adds its delta to the length the (moved) hardpoints
    give the rod."""
    hp = dict(spec.hardpoints)
    radius, lengths = {}, {}
    for v, d in zip(variables, deltas):
        if v.kind == "hardpoint":
            p = hp[v.name] + np.zeros(3, dtype=np.result_type(d, float))
            p[AXES[v.axis]] = p[AXES[v.axis]] + d
            hp[v.name] = p
        elif v.kind == "radius":
            radius[v.name] = v.value(spec) + d
        else:
            lengths[v.name] = lengths.get(v.name, 0.0) + d
    for name, d in list(lengths.items()):
        link = next(l for l in spec.links if l.name == name)
        r = hp[link.guided[0]] - hp[link.chassis[0]]
        lengths[name] = np.sqrt(np.sum(r * r)) + d
    return hp, radius, lengths


def VariantClosure(spec, mode, variables, deltas):
    """The MinimalClosure of a variant (no plant, no YAML)."""
    hp, radius, lengths = variant_hardpoints(spec, variables, deltas)
    return MinimalClosure(spec, mode, hardpoints=hp, loaded_radius=radius, lengths=lengths)


def VariantSpec(spec, variables, deltas):
    """A SuspensionSpec of the variant with moved hardpoints (real deltas):
    the points, the guided-body origin and wheel centres follow; masses,
    COMs and inertias stay at the base file's values (kinematics do not
    depend on them).  Link lengths and radii as variables are not
    expressible in a data file and are refused here."""
    if any(v.kind != "hardpoint" for v in variables):
        raise UsageError("a variant data file can only move hardpoints")
    hp, _, _ = variant_hardpoints(spec, variables, np.asarray(deltas, float))
    g = spec.guided
    origin = next((hp[n] for n, p in spec.hardpoints.items() if np.array_equal(p, g.origin)),
                  g.origin)
    wheels = tuple(dataclasses.replace(w, center=hp[w.center_point]) for w in g.wheels)
    guided = dataclasses.replace(g, origin=origin, wheels=wheels)
    return dataclasses.replace(spec, hardpoints=hp, guided=guided)
