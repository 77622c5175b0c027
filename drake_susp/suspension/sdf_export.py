"""Write a suspension :class:`~drake_susp.suspension.topology.Topology` as an SDFormat
file that Drake's :class:`~pydrake.multibody.parsing.Parser` loads.

The shipped ``sdf/*.sdf`` files are generated from the data files by this
module (``python -m drake_susp.suspension.sdf_export``; ``--check`` fails on a stale
file) and are package data of ``drake_susp.sdf``.  They describe the same
plant as :mod:`drake_susp.suspension.builder`; ``tests/test_sdf.py`` shows both give the
same kinematics.

Mapping of the topology (lengths in m, poses in the model frame = world at
design, ISO 8855 axes):

- body B -> ``<link>`` with ``<pose>`` X_WB0 (relative to ``__model__``) and
  ``<inertial>``: mass [kg], ``<pose>`` of the COM in B (axes of B), inertia
  [kg*m^2] about the COM in B's axes (tensor entries ixy = I_B[0, 1], ...).
- joint -> ``<joint>`` whose ``<pose relative_to=child>`` is X_CM.  Drake's
  parser puts the joint frame J = M on the child and derives F on the
  parent from the link poses (X_PF = X_WP0^-1 X_WC0 X_CM), which equals the
  topology's X_PF because every topology joint closes at zero position.
  Revolute/prismatic ``<axis>`` is axis_F, expressed in J.  For
  ``universal`` Drake builds F and M with x = ``axis``, y = ``axis2``
  (rotation about F.x, then M.y); ``axis`` = (1 0 0), ``axis2`` = (0 1 0)
  make F and M the joint frame itself, as in the builder.  Every axis has
  ``<effort>0</effort>`` (no actuator).
- ``rpy_floating`` has no SDFormat joint: it is omitted, so the guided body
  is a free (quaternion) body whose default pose is its link pose.
- ball constraints -> ``<drake:ball_constraint>``; spring-dampers ->
  ``<drake:linear_spring_damper>``; the top-mount torsional spring ->
  ``<drake:linear_bushing_rpy>`` between a ``<frame>`` on ``ground`` and
  the strut link.  The ``name`` (and, for balls, ``link``) attributes carry
  the topology names; Drake ignores them and :mod:`drake_susp.suspension.sdf_model`
  reads them back.

Numbers are written with Python's shortest round-trip ``repr``; rotations as
``quat_xyzw`` quaternions, so the parsed poses equal the topology's to
rounding (~1e-16).
"""

import argparse
import sys
import xml.etree.ElementTree as ET
from importlib import resources
from pathlib import Path

from pydrake.math import RotationMatrix

from drake_susp.core.io import write_text_atomic
from drake_susp.suspension.loader import load_suspension, resolve_model_path, shipped_models
from drake_susp.suspension.spec import SuspensionSpec
from drake_susp.suspension.topology import MakeTopology

__all__ = ["MakeSdfString", "WriteSdf", "sdf_dir", "shipped_sdf_path", "main",
           "SDF_VERSION", "DRAKE_XMLNS"]

SDF_VERSION = "1.9"
DRAKE_XMLNS = "http://drake.mit.edu"
ET.register_namespace("drake", DRAKE_XMLNS)
_SDF_PACKAGE = "drake_susp.sdf"
#: The repository's ``sdf/`` directory (package ``drake_susp.sdf`` once installed).
_REPO_SDF_DIR = Path(__file__).resolve().parents[2] / "sdf"
_CHRONO_NOTICE = ("Copyright (c) 2016, Project Chrono Development Team; BSD-3-Clause, "
                  "see drake_susp/data/LICENSE_chrono.txt")
_CHRONO_MARK = "LICENSE_chrono.txt"


def sdf_dir():
    """Directory of the shipped SDFormat files: the installed package
    ``drake_susp.sdf``, or the repository's ``sdf/`` when running from a
    source tree (``PYTHONPATH=.``), where that package is not importable."""
    try:
        return Path(str(resources.files(_SDF_PACKAGE)))
    except ModuleNotFoundError:
        return _REPO_SDF_DIR


def shipped_sdf_path(name):
    """Path of the shipped SDFormat file of model ``name``."""
    return sdf_dir() / f"{name}.sdf"


# -- formatting -----------------------------------------------------------
def _num(x):
    x = float(x)
    return "0" if x == 0.0 else repr(x)       # also folds -0.0


def _vec(v):
    return " ".join(_num(x) for x in v)


def _pose(parent, X, relative_to=None):
    """Append a ``<pose>`` of the 4x4 transform X to ``parent``: translation
    [m] and quaternion (x y z w) of its rotation."""
    q = RotationMatrix(X[:3, :3]).ToQuaternion()
    if q.w() < 0:
        q.set_wxyz(-q.wxyz())
    attrs = {"relative_to": relative_to} if relative_to is not None else {}
    attrs["rotation_format"] = "quat_xyzw"
    return _sub(parent, "pose", f"{_vec(X[:3, 3])} {_vec([q.x(), q.y(), q.z(), q.w()])}", **attrs)


def _sub(parent, tag, text=None, **attrs):
    """Append element ``tag`` (``drake:`` prefix allowed) to ``parent``."""
    if tag.startswith("drake:"):
        tag = f"{{{DRAKE_XMLNS}}}{tag[6:]}"
    e = ET.SubElement(parent, tag, attrs)
    if text is not None:
        e.text = text
    return e


def _comment(text):
    """Text safe inside an XML comment (no '--')."""
    text = " ".join(str(text).split())
    while "--" in text:
        text = text.replace("--", "- -")
    return text


def _data_file_label(spec):
    """Stable name of the data file: package-relative for shipped models."""
    path = Path(spec.source_file).resolve()
    shipped = Path(str(resolve_model_path(spec.name))).resolve() \
        if spec.name in shipped_models() else None
    if shipped is not None and path == shipped:
        return f"drake_susp/data/suspensions/{path.name}"
    return path.name


def _chrono_derived(spec):
    """True if the data file (or the file it extends) refers to the Chrono
    licence."""
    names = [spec.source_file]
    if spec.extra.get("variant_of"):
        names.append(spec.extra["variant_of"])
    return any(_CHRONO_MARK in Path(n).read_text() for n in names)


# -- writer ---------------------------------------------------------------
def MakeSdfString(topology, spec):
    """SDFormat 1.9 XML of ``topology`` (from :func:`MakeTopology` of
    ``spec``), built with ``xml.etree.ElementTree`` (so names and text are
    escaped).  The model is named ``spec.name``; see the module docstring
    for the mapping.  Returns the file text (ends with a newline)."""
    base = spec.extra.get("variant_of")
    extends = f" (extends {Path(base).name})" if base else ""
    head = [f"{spec.name}.sdf: GENERATED from {_data_file_label(spec)}{extends} by "
            "drake_susp.suspension.sdf_export.",
            "Do not edit; regenerate with `python -m drake_susp.suspension.sdf_export`."]
    if spec.citation:
        head.append(f"Source: {spec.citation}")
    if _chrono_derived(spec):
        head.append(_CHRONO_NOTICE)
    head.append("Units: m, kg, kg*m^2, N/m, N*s/m, N*m/rad; axes ISO 8855.")
    root = ET.Element("sdf", version=SDF_VERSION)
    model = _sub(root, "model", name=spec.name)
    for b in topology.bodies:
        _link(model, b)
    for j in topology.joints:
        _joint(model, j)
    for t in topology.top_mount_springs:
        _pose(_sub(model, "frame", name=f"{t.name}_F", attached_to=t.body_A), t.X_AF, t.body_A)
    for c in topology.balls:
        e = _sub(model, "drake:ball_constraint", name=c.name, link=c.link)
        for key, value in (("body_A", c.body_A), ("body_B", c.body_B),
                           ("p_AP", _vec(c.p_AP)), ("p_BQ", _vec(c.p_BQ))):
            _sub(e, f"drake:ball_constraint_{key}", value)
    for sd in topology.springs:
        e = _sub(model, "drake:linear_spring_damper", name=sd.name)
        for key, value in (("body_A", sd.body_A), ("body_B", sd.body_B),
                           ("p_AP", _vec(sd.p_AP)), ("p_BQ", _vec(sd.p_BQ)),
                           ("free_length", _num(sd.free_length_m)),
                           ("stiffness", _num(sd.stiffness_N_per_m)),
                           ("damping", _num(sd.damping_N_s_per_m))):
            _sub(e, f"drake:linear_spring_damper_{key}", value)
    for t in topology.top_mount_springs:
        e = _sub(model, "drake:linear_bushing_rpy", name=t.name)
        for key, value in (("frameA", f"{t.name}_F"), ("frameC", t.body_B),
                           ("torque_stiffness", _vec(t.torque_stiffness_N_m_per_rad)),
                           ("torque_damping", _vec(t.torque_damping_N_m_s_per_rad)),
                           ("force_stiffness", _vec(t.force_stiffness_N_per_m)),
                           ("force_damping", _vec(t.force_damping_N_s_per_m))):
            _sub(e, f"drake:bushing_{key}", value)
    ET.indent(root, space="  ")
    comment = "\n".join(f"  {_comment(line)}" for line in head)
    return ('<?xml version="1.0"?>\n<!--\n' + comment + "\n-->\n"
            + ET.tostring(root, encoding="unicode") + "\n")


def _link(model, b):
    I = b.I_B
    link = _sub(model, "link", name=b.name)
    _pose(link, b.X_WB0, "__model__")
    inertial = _sub(link, "inertial")
    _sub(inertial, "pose", f"{_vec(b.com_B)} 0 0 0")
    _sub(inertial, "mass", _num(b.mass))
    inertia = _sub(inertial, "inertia")
    for key, (r, c) in (("ixx", (0, 0)), ("ixy", (0, 1)), ("ixz", (0, 2)),
                        ("iyy", (1, 1)), ("iyz", (1, 2)), ("izz", (2, 2))):
        _sub(inertia, key, _num(I[r, c]))


def _axis(joint, tag, xyz):
    axis = _sub(joint, tag)
    _sub(axis, "xyz", _vec(xyz))
    _sub(_sub(axis, "limit"), "effort", "0")


_SDF_JOINT_TYPE = {"weld": "fixed", "revolute": "revolute", "prismatic": "prismatic",
                   "universal": "universal"}


def _joint(model, j):
    if j.kind == "rpy_floating":
        model.append(ET.Comment(f" {_comment(f'{j.name}: {j.child} is a free body')} "
                                "(no SDFormat joint) "))
        return
    if j.kind not in _SDF_JOINT_TYPE:
        raise ValueError(f"joint '{j.name}': kind '{j.kind}' has no SDFormat equivalent")
    joint = _sub(model, "joint", name=j.name, type=_SDF_JOINT_TYPE[j.kind])
    _sub(joint, "parent", j.parent)
    _sub(joint, "child", j.child)
    _pose(joint, j.X_CM, j.child)
    if j.kind in ("revolute", "prismatic"):
        _axis(joint, "axis", j.axis_F)
    elif j.kind == "universal":
        _axis(joint, "axis", [1.0, 0.0, 0.0])
        _axis(joint, "axis2", [0.0, 1.0, 0.0])


def _as_spec(model):
    return model if isinstance(model, SuspensionSpec) else load_suspension(model)


def WriteSdf(spec, path):
    """Write the SDFormat file of ``spec`` (a SuspensionSpec, shipped name
    or YAML path) to ``path`` atomically.  Returns the path."""
    spec = _as_spec(spec)
    write_text_atomic(path, MakeSdfString(MakeTopology(spec), spec))
    return Path(path)


def main(argv=None):
    """Regenerate every shipped model into the repository's ``sdf/``; with
    ``--check`` write nothing and exit 1 if a file is missing or stale."""
    parser = argparse.ArgumentParser(prog="python -m drake_susp.suspension.sdf_export",
                                     description=main.__doc__)
    parser.add_argument("--check", action="store_true",
                        help="exit 1 if any shipped SDF file is stale")
    parser.add_argument("--out", type=Path, default=_REPO_SDF_DIR,
                        help=f"output directory (default {_REPO_SDF_DIR})")
    args = parser.parse_args(argv)
    stale = []
    for name in shipped_models():
        spec = load_suspension(name)
        text = MakeSdfString(MakeTopology(spec), spec)
        path = args.out / f"{name}.sdf"
        current = path.read_text() if path.is_file() else None
        if current == text:
            continue
        if args.check:
            stale.append(path)
        else:
            write_text_atomic(path, text)
            print(f"wrote {path}")
    if stale:
        print("stale SDF files (run `python -m drake_susp.suspension.sdf_export`): "
              + ", ".join(str(p) for p in stale), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
