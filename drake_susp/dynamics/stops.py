"""Bump and rebound stops: one-sided springs past a clearance.

A stop acts between point P of body A and point Q of body B (e.g. the
strut's top mount on the chassis and its lower end on the arm). With the
current length L = |p_WQ - p_WP| and the design length L0:
  * bump stop: compression s = L0 - L; engaged when s > clearance;
  * rebound stop: extension s = L - L0; engaged when s > clearance;
and then F = k·e + k3·e^3 [N] with e = s - clearance [m] (k3 >= 0 makes it
progressive), pushing P and Q apart (bump) or together (rebound), along PQ.
"""

import math

import numpy as np

from drake_susp.core.elements import TravelStop
from drake_susp.core.errors import SuspensionDataError

__all__ = ["StopParams", "stop_force", "stop_params_from_mapping", "StopForceSystem"]

_KINDS = ("bump", "rebound")


#: One stop (the shared type of drake_susp.core.elements).
StopParams = TravelStop


def stop_force(deflection_m, params):
    """Stop force magnitude [N] >= 0 for a deflection s [m] (compression for
    a bump stop, extension for a rebound stop): 0 up to the clearance, then
    k·e + k3·e^3 with e = s - clearance. Vectorised over s."""
    e = np.maximum(np.asarray(deflection_m, float) - params.clearance_m, 0.0)
    return params.stiffness_N_per_m * e + params.progressive_N_per_m3 * e**3


def stop_params_from_mapping(d, source):
    """StopParams from a data-file mapping (SI, after the loader's unit
    conversion): name, type ("bump_stop" | "rebound_stop"), clearance [m],
    stiffness [N/m], optional progressive [N/m^3], chassis/body/point
    names (kept as body_A, body_B, p names for the caller to resolve) and
    optional design_length [m]. Raises SuspensionDataError naming
    ``source`` and the field."""
    name = d.get("name", "stop")
    typ = d.get("type", "")
    kind = typ[:-5] if typ.endswith("_stop") else typ
    if kind not in _KINDS:
        raise SuspensionDataError(source, f"{name}.type",
                                  f"{typ!r}; expected bump_stop or rebound_stop")
    vals = {}
    for key, lo, required in (("clearance", 0.0, True), ("stiffness", 0.0, True),
                              ("progressive", 0.0, False)):
        if key not in d:
            if required:
                raise SuspensionDataError(source, f"{name}.{key}", "missing")
            vals[key] = 0.0
            continue
        try:
            v = float(d[key])
        except (TypeError, ValueError):
            raise SuspensionDataError(source, f"{name}.{key}", f"not a number: {d[key]!r}") \
                from None
        if not math.isfinite(v) or v < lo or (key == "stiffness" and v == 0):
            raise SuspensionDataError(source, f"{name}.{key}", f"out of range: {v}")
        vals[key] = v
    L0 = d.get("design_length")
    return StopParams(name, kind, vals["clearance"], vals["stiffness"], vals["progressive"],
                      d.get("chassis"), d.get("chassis_point", (0.0, 0.0, 0.0)),
                      d.get("body"), d.get("point", (0.0, 0.0, 0.0)),
                      None if L0 is None else float(L0))


def _StopForceSystemClass():
    from pydrake.common.value import AbstractValue
    from pydrake.math import RigidTransform
    from pydrake.multibody.math import SpatialForce
    from pydrake.multibody.plant import ExternallyAppliedSpatialForce
    from pydrake.multibody.tree import BodyIndex
    from pydrake.systems.framework import BasicVector, LeafSystem

    class StopForceSystem(LeafSystem):
        """Stops between bodies of a MultibodyPlant (double only).

        Input port "body_poses" (the plant's body_poses output). Output
        ports "spatial_forces" (two ExternallyAppliedSpatialForce per stop,
        for the plant's applied_spatial_force input, via an
        ExternallyAppliedSpatialForceMultiplexer if there are other
        sources), "stop_force_N" (magnitude per stop [N] >= 0) and
        "stop_deflection_m" (s per stop [m], see the module docstring).

        Args:
            stops: StopParams whose body_A/body_B are body indices (int) and
                whose design_length_m is set (see ``with_design_lengths``).
        """

        def __init__(self, stops):
            LeafSystem.__init__(self)
            self._stops = tuple(stops)
            n = len(self._stops)
            for s in self._stops:
                if s.design_length_m is None:
                    raise SuspensionDataError(s.name, "design_length", "not set")
            self._poses = self.DeclareAbstractInputPort(
                "body_poses", AbstractValue.Make([RigidTransform()]))
            self.DeclareAbstractOutputPort(
                "spatial_forces", lambda: AbstractValue.Make([ExternallyAppliedSpatialForce()]),
                self.CalcSpatialForces)
            self.DeclareVectorOutputPort("stop_force_N", BasicVector(n), self.CalcForce)
            self.DeclareVectorOutputPort("stop_deflection_m", BasicVector(n),
                                         self.CalcDeflection)

        def _geometry(self, context):
            poses = self._poses.Eval(context)
            out = []
            for s in self._stops:
                X_A, X_B = poses[s.body_A], poses[s.body_B]
                p_P = X_A.multiply(np.asarray(s.p_AP, float))
                p_Q = X_B.multiply(np.asarray(s.p_BQ, float))
                d = p_Q - p_P
                L = float(np.linalg.norm(d))
                defl = s.design_length_m - L if s.kind == "bump" else L - s.design_length_m
                out.append((X_A, X_B, p_P, p_Q, d / L, defl, float(stop_force(defl, s))))
            return out

        def CalcSpatialForces(self, context, output):
            forces = []
            for s, (X_A, X_B, p_P, p_Q, u, _, f) in zip(self._stops, self._geometry(context)):
                # bump: push apart (Q along +u, P along -u); rebound: pull together
                sign = 1.0 if s.kind == "bump" else -1.0
                for body, X, p, direction in ((s.body_A, X_A, p_P, -sign),
                                              (s.body_B, X_B, p_Q, sign)):
                    e = ExternallyAppliedSpatialForce()
                    e.body_index = BodyIndex(body)
                    e.p_BoBq_B = X.inverse().multiply(p)
                    e.F_Bq_W = SpatialForce(np.zeros(3), direction * f * u)
                    forces.append(e)
            output.set_value(forces)

        def CalcForce(self, context, output):
            output.SetFromVector([g[6] for g in self._geometry(context)])

        def CalcDeflection(self, context, output):
            output.SetFromVector([g[5] for g in self._geometry(context)])

    return StopForceSystem


def __getattr__(name):
    # the LeafSystem needs pydrake; build the class on first use
    if name == "StopForceSystem":
        cls = _StopForceSystemClass()
        globals()[name] = cls
        return cls
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
