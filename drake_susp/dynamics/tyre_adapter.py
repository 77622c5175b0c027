"""Wire the shared thin-disc tyre into a rig Diagram.

TEMPORARY stand-in until ``drake_susp.dynamics.tyre`` lands: a thin-disc
radial spring-damper that lifts off.  Ports as promised for
``TyreForceSystem``: inputs ``body_poses``, ``body_spatial_velocities``,
``road_z``, ``road_zdot``; outputs ``spatial_forces``, ``contact_force_N``,
``in_contact``.
"""

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform
from pydrake.multibody.math import SpatialForce, SpatialVelocity
from pydrake.multibody.plant import ExternallyAppliedSpatialForce
from pydrake.systems.framework import LeafSystem

__all__ = ["AddTyre"]


class _StandInTyre(LeafSystem):
    def __init__(self, body_index, tyre):
        super().__init__()
        self._body = body_index
        self._t = tyre
        self.DeclareAbstractInputPort("body_poses", AbstractValue.Make([RigidTransform()]))
        self.DeclareAbstractInputPort("body_spatial_velocities",
                                      AbstractValue.Make([SpatialVelocity()]))
        self.DeclareVectorInputPort("road_z", 1)
        self.DeclareVectorInputPort("road_zdot", 1)
        self.DeclareAbstractOutputPort(
            "spatial_forces", lambda: AbstractValue.Make([ExternallyAppliedSpatialForce()]),
            self.CalcSpatialForces)
        self.DeclareVectorOutputPort("contact_force_N", 1, self.CalcContactForce)
        self.DeclareVectorOutputPort("in_contact", 1, self.CalcInContact)

    def _force(self, context):
        t = self._t
        X_WB = self.get_input_port(0).Eval(context)[int(self._body)]
        V_WB = self.get_input_port(1).Eval(context)[int(self._body)]
        R = X_WB.rotation().matrix()
        p = X_WB.translation()
        W = p + R @ t.p_BW
        a = R @ t.a_B
        d = np.array([0.0, 0.0, -1.0]) + a[2] * a
        C = W + t.r0 * d / np.linalg.norm(d)
        z_r = t.z0 + self.get_input_port(2).Eval(context)[0]
        delta = z_r - C[2]
        if delta <= 0:
            return 0.0, C, p
        v_C = V_WB.translational() + np.cross(V_WB.rotational(), C - p)
        rate = self.get_input_port(3).Eval(context)[0] - v_C[2]
        return max(0.0, t.k * delta + t.c * rate), C, p

    def CalcSpatialForces(self, context, output):
        F, C, p = self._force(context)
        X_WB = self.get_input_port(0).Eval(context)[int(self._body)]
        f = ExternallyAppliedSpatialForce()
        f.body_index = self._body
        f.p_BoBq_B = X_WB.rotation().inverse() @ (C - p)
        f.F_Bq_W = SpatialForce(np.zeros(3), np.array([0.0, 0.0, F]))
        output.set_value([f])

    def CalcContactForce(self, context, output):
        output.SetAtIndex(0, self._force(context)[0])

    def CalcInContact(self, context, output):
        output.SetAtIndex(0, float(self._force(context)[0] > 0))


def AddTyre(builder, plant, tyre):
    """Add the tyre of ``tyre`` (quarter_car._Tyre) on ``plant`` to
    ``builder`` and connect it to the plant.  Returns the tyre system."""
    body = plant.GetBodyByName(tyre.body)
    sys = builder.AddSystem(_StandInTyre(body.index(), tyre))
    sys.set_name("tyre")
    builder.Connect(plant.get_body_poses_output_port(), sys.GetInputPort("body_poses"))
    builder.Connect(plant.get_body_spatial_velocities_output_port(),
                    sys.GetInputPort("body_spatial_velocities"))
    builder.Connect(sys.GetOutputPort("spatial_forces"),
                    plant.get_applied_spatial_force_input_port())
    return sys
