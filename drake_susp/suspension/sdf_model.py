"""Parser route: a :class:`~drake_susp.suspension.model.SuspensionModel` loaded from the
generated SDFormat file instead of built from the topology.

The bodies, joints and force elements come from Drake's SDFormat parser;
the loop closures and spring-dampers the analyses use are read back from the
same XML (``drake:ball_constraint``, ``drake:linear_spring_damper``), not
from the topology, so an SDF that drifted from its data file gives different
kinematics.  Only the measurement points (wheel centre, kingpin, ... in the
guided-body frame; named link points) come from the data file, through
:func:`~drake_susp.suspension.topology.MakeTopology`.

The guided body of a suspension without a strut is a free body here (a
quaternion floating joint, 7 positions / 6 velocities) where the builder
uses a roll-pitch-yaw joint; the Newton solver steps in velocities and this
module's closure renormalises the quaternion after each step.
"""

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import DiscreteContactApproximation, MultibodyPlant
from pydrake.multibody.tree import BodyIndex

from drake_susp.core.errors import SuspensionDataError, UsageError, drake_model_errors
from drake_susp.suspension.loader import load_suspension, shipped_models
from drake_susp.suspension.model import SuspensionModel
from drake_susp.suspension.sdf_export import DRAKE_XMLNS, shipped_sdf_path
from drake_susp.suspension.spec import SuspensionSpec
from drake_susp.core.elements import SpringDamper
from drake_susp.suspension.topology import BallDef, MakeTopology

__all__ = ["LoadSdfSuspensionModel", "read_sdf_constraints", "SdfSuspensionModel"]

_NS = f"{{{DRAKE_XMLNS}}}"


def read_sdf_constraints(sdf_path):
    """Ball constraints and linear spring-dampers of an SDFormat file, read
    from its XML.  Returns (balls, springs): lists of
    :class:`~drake_susp.suspension.topology.BallDef` and
    :class:`~drake_susp.core.elements.SpringDamper` (points [m] in the body
    frames, free length [m], stiffness [N/m], damping [N*s/m]).  Names come
    from the ``name`` (and ``link``) attributes written by
    :mod:`drake_susp.suspension.sdf_export`."""
    root = ET.parse(sdf_path).getroot()
    model = root.find("model")
    if model is None:
        raise SuspensionDataError(sdf_path, "sdf", "no <model> element")
    balls, springs = [], []
    for k, e in enumerate(model.findall(f"{_NS}ball_constraint")):
        where = f"drake:ball_constraint[{k}]"
        get = _getter(sdf_path, where, e, "ball_constraint")
        balls.append(BallDef(_attr(sdf_path, where, e, "name"), _attr(sdf_path, where, e, "link"),
                             get("body_A"), _vector(sdf_path, where, get("p_AP")),
                             get("body_B"), _vector(sdf_path, where, get("p_BQ"))))
    for k, e in enumerate(model.findall(f"{_NS}linear_spring_damper")):
        where = f"drake:linear_spring_damper[{k}]"
        get = _getter(sdf_path, where, e, "linear_spring_damper")
        springs.append(SpringDamper(
            _attr(sdf_path, where, e, "name"), get("body_A"),
            _vector(sdf_path, where, get("p_AP")), get("body_B"),
            _vector(sdf_path, where, get("p_BQ")), free_length_m=float(get("free_length")),
            stiffness_N_per_m=float(get("stiffness")), damping_N_s_per_m=float(get("damping"))))
    return balls, springs


def _attr(path, where, e, key):
    if key not in e.attrib:
        raise SuspensionDataError(path, where, f"missing attribute '{key}'")
    return e.attrib[key]


def _getter(path, where, e, prefix):
    def get(key):
        child = e.find(f"{_NS}{prefix}_{key}")
        if child is None or child.text is None:
            raise SuspensionDataError(path, where, f"missing drake:{prefix}_{key}")
        return child.text.strip()
    return get


def _vector(path, where, text):
    v = np.array([float(x) for x in text.split()])
    if v.shape != (3,):
        raise SuspensionDataError(path, where, f"expected 3 numbers, got '{text}'")
    return v


class SdfSuspensionModel(SuspensionModel):
    """SuspensionModel on a parsed SDFormat plant (``route`` 'sdf');
    ``sdf_path`` is the file it came from; ``quaternion_slices`` the
    position slices of quaternion floating bodies (the closure of
    drake_susp.kinematics.assembly renormalises them)."""

    def __init__(self, *args, sdf_path=None, **kwargs):
        super().__init__(*args, **kwargs)
        self.sdf_path = sdf_path
        plant = self.plant
        slices = []
        for index in range(plant.num_bodies()):
            body = plant.get_body(BodyIndex(index))
            if body.is_floating_base_body() and body.has_quaternion_dofs():
                start = body.floating_positions_start()
                slices.append(slice(start, start + 4))
        self.quaternion_slices = tuple(slices)
        self._freeze()


def LoadSdfSuspensionModel(model, sdf_path=None, time_step=1e-3):
    """SDF route: a shipped name, YAML path or SuspensionSpec, and its
    SDFormat file (default: the shipped ``drake_susp.sdf/<name>.sdf``) ->
    :class:`SdfSuspensionModel` on a discrete SAP plant parsed by Drake
    (``time_step`` [s] > 0, needed for the ball constraints).  Ball
    constraints and spring-dampers are read back from the XML; measurement
    points come from the data file; ``q_design`` is the parsed plant's
    default positions (link poses)."""
    spec = model if isinstance(model, SuspensionSpec) else load_suspension(model)
    if sdf_path is None:
        if spec.name not in shipped_models():
            raise SuspensionDataError(spec.name, "sdf", "no shipped SDFormat file; write one "
                                      "with drake_susp.suspension.sdf_export.WriteSdf and pass sdf_path")
        sdf_path = shipped_sdf_path(spec.name)
    sdf_path = Path(sdf_path)
    if not time_step > 0:
        raise UsageError("ball constraints need a discrete plant (time_step > 0)")
    plant = MultibodyPlant(time_step)
    plant.set_discrete_contact_approximation(DiscreteContactApproximation.kSap)
    with drake_model_errors(sdf_path):
        Parser(plant).AddModels(str(sdf_path))
        plant.Finalize()
    balls, springs = read_sdf_constraints(sdf_path)
    if len(balls) != plant.num_constraints():
        raise SuspensionDataError(sdf_path, "drake:ball_constraint",
                                  f"{len(balls)} in the XML but {plant.num_constraints()} "
                                  "constraints in the parsed plant")
    topology = MakeTopology(spec)
    body_points = {b.name: dict(b.points) for b in topology.bodies}
    q_design = plant.GetDefaultPositions()
    return SdfSuspensionModel(spec, plant, balls, springs, body_points, q_design, "sdf",
                              sdf_path=sdf_path)
