"""SuspensionModel: a plant, its loop closures and the named points that the
analyses measure.  Built from a data file (builder route) or loaded from the
generated SDFormat file (parser route); both expose the same interface."""

import threading
from types import MappingProxyType

import numpy as np
from pydrake.multibody.tree import BodyIndex, JointIndex

from drake_susp.suspension.builder import MakeSuspensionPlant
from drake_susp.suspension.loader import load_suspension
from drake_susp.suspension.spec import SuspensionSpec
from drake_susp.suspension.topology import BallDef

__all__ = ["SuspensionModel", "MakeSuspensionModel"]


class SuspensionModel:
    """A suspension plant ready for the kinematic analyses (its loop
    closures and design pose: drake_susp.kinematics.assembly); immutable
    after construction (attributes cannot be rebound, arrays are read-only).

    Attributes: ``spec`` (SuspensionSpec, SI/ISO), ``plant`` (finalized
    MultibodyPlant), ``balls`` (loop closures), ``guided`` (guided-body
    name), ``q_design`` (the plant's design configuration guess),
    ``springs`` (tuple of :class:`drake_susp.core.elements.SpringDamper`,
    chassis end on the ground body), ``carrier_points`` (name -> point in
    the guided-body frame [m]), ``body_points`` (body -> name -> point in
    body frame [m], for drawing).

    The model holds no Context: every analysis makes its own (through
    :meth:`MakeClosure` or :meth:`CreateContext`), so analyses can be
    interleaved and run from several threads on one model."""

    def __init__(self, spec, plant, balls, springs, body_points, q_design, route):
        self.spec = spec
        self.plant = plant
        ends = _frozen_rows([p for b in balls for p in (b.p_AP, b.p_BQ)])
        self.balls = tuple(BallDef(b.name, b.link, b.body_A, ends[2 * i], b.body_B,
                                   ends[2 * i + 1]) for i, b in enumerate(balls))
        self.springs = tuple(springs)
        self.body_points = MappingProxyType({
            body: MappingProxyType(dict(zip(pts, _frozen_rows(list(pts.values())))))
            for body, pts in body_points.items()})
        self.guided = spec.guided.name
        self.carrier_points = self.body_points[self.guided]
        self.q_design = _frozen(q_design)
        self.route = route
        self.rack_index = self.rack_q_index = None
        if spec.steerable:
            rack = plant.GetJointByName("steering_rack_slider")
            self.rack_index, self.rack_q_index = rack.velocity_start(), rack.position_start()
        # design assemblies by solver options (by value), filled on first use by
        # drake_susp.kinematics.assembly.AssembleModel under the lock: derived
        # data of this immutable model, not analysis state
        self._assemblies = {}
        self._assembly_lock = threading.Lock()
        if type(self) is SuspensionModel:
            self._freeze()

    def _freeze(self):
        object.__setattr__(self, "_is_frozen", True)

    def __setattr__(self, name, value):
        if getattr(self, "_is_frozen", False):
            raise AttributeError(f"SuspensionModel is immutable (cannot set '{name}'); "
                                 "build a new model instead")
        object.__setattr__(self, name, value)

    @property
    def n_locked(self):
        return 0 if self.rack_index is None else 1

    def CreateContext(self):
        """A new default Context of the plant, owned by the caller."""
        return self.plant.CreateDefaultContext()

    def structure(self):
        """Bodies, joints and constraints of the plant as a JSON-ready dict
        (the DOF count is kinematics: drake_susp.kinematics.describe)."""
        plant = self.plant
        joints = []
        for index in range(plant.num_joints()):
            j = plant.get_joint(JointIndex(index))
            joints.append({"name": j.name(), "type": j.type_name(),
                           "parent": j.parent_body().name(), "child": j.child_body().name(),
                           "num_positions": j.num_positions()})
        bodies = []
        for index in range(1, plant.num_bodies()):
            b = plant.get_body(BodyIndex(index))
            bodies.append({"name": b.name(), "mass_kg": b.default_mass()})
        return {"bodies": bodies, "joints": joints,
                "constraints": [{"name": c.name, "link": c.link, "type": "ball",
                                 "body_A": c.body_A, "body_B": c.body_B}
                                for c in self.balls],
                "num_positions": plant.num_positions(),
                "num_velocities": plant.num_velocities()}


def MakeSuspensionModel(model, time_step=1e-3):
    """Builder route: a shipped name, a YAML path or a SuspensionSpec ->
    SuspensionModel on a discrete (SAP) plant with ball constraints."""
    spec = model if isinstance(model, SuspensionSpec) else load_suspension(model)
    plant, topology = MakeSuspensionPlant(spec, time_step=time_step)
    body_points = {b.name: dict(b.points) for b in topology.bodies}
    return SuspensionModel(spec, plant, topology.balls, topology.springs, body_points,
                           np.zeros(plant.num_positions()), "builder")


def _frozen_rows(points):
    """Read-only float copies of the 3-vectors ``points``: the rows of one
    read-only array (views cannot be made writeable)."""
    a = np.array(points, float).reshape(-1, 3)
    a.setflags(write=False)
    return list(a)


def _frozen(a):
    """A read-only float copy of ``a``."""
    a = np.array(a, float)
    a.setflags(write=False)
    return a
