"""The one tyre model of drake-susp: a thin disc on a flat road with a
radial spring-damper that lifts off.

Geometry (world frame W, ISO 8855, z up; the road is locally flat at
height z_r with normal +z):
  * wheel centre Wo at p_WWo, unit spin axis a (world);
  * d = unit((a·z)a - z), the downward direction in the wheel plane;
  * contact point C = Wo + r·d on the road (the wheel plane, the road plane
    and the plane through the spin axis normal to the road meet there, as
    in Pacejka's and Chrono's tyre frames); r = (Wo_z - z_r)/(-d_z) is the
    loaded radius;
  * radial deflection delta = R_u - r (> 0: compressed; R_u the unloaded
    radius).
C is a geometric point, not a material point of the wheel carrier: when
the carrier rotates about an axis parallel to the spin axis (a trailing
arm) C stays below the wheel centre; when it cambers (a transverse arm) C
moves sideways by r times the camber angle. So a static load F0 gives a
trailing arm no geometric stiffness and a transverse arm -F0·r.

Force: F = k·delta + c·deltadot along the road normal +z at C, with
deltadot = (zdot_r - v_Cz)/(-d_z) (v_C: velocity of the carrier's material
point at C); F = 0 when delta < 0 (lifted off) and never negative (no pull).

Scalar-generic (float or AutoDiffXd), so the vehicle plants use the same
code in simulation and in their exact linearisation.
"""

from dataclasses import dataclass

import numpy as np
from pydrake.autodiffutils import AutoDiffXd
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform_
from pydrake.multibody.math import SpatialForce_, SpatialVelocity_
from pydrake.multibody.plant import ExternallyAppliedSpatialForce_
from pydrake.multibody.tree import BodyIndex
from pydrake.systems.framework import BasicVector_, LeafSystem_, ValueProducer
from pydrake.systems.scalar_conversion import TemplateSystem

from drake_susp.core.errors import UsageError

__all__ = [
    "TyreParams",
    "TyreWheel",
    "TyreContact",
    "thin_disc_contact",
    "tyre_radial_force",
    "tyre_wrench",
    "TyreForceSystem",
    "TyreForceSystem_",
    "FloatingTyreForceSystem",
    "FloatingTyreForceSystem_",
]

_Z = np.array([0.0, 0.0, 1.0])


@dataclass(frozen=True)
class TyreParams:
    """Radial tyre parameters.

    Attributes:
        radial_stiffness_N_per_m: k >= 0 [N/m] (0: no radial force).
        radial_damping_Ns_per_m: c >= 0 [N*s/m].
        unloaded_radius_m: R_u > 0 [m] (the loaded radius is R_u - F/k).
    """

    radial_stiffness_N_per_m: float
    radial_damping_Ns_per_m: float
    unloaded_radius_m: float

    def __post_init__(self):
        k, c, r = (self.radial_stiffness_N_per_m, self.radial_damping_Ns_per_m,
                   self.unloaded_radius_m)
        if not (np.isfinite(k) and k >= 0):
            raise UsageError(f"tyre: radial_stiffness_N_per_m must be >= 0, got {k}")
        if not (np.isfinite(c) and c >= 0):
            raise UsageError(f"tyre: radial_damping_Ns_per_m must be >= 0, got {c}")
        if not (np.isfinite(r) and r > 0):
            raise UsageError(f"tyre: unloaded_radius_m must be > 0, got {r}")


@dataclass(frozen=True)
class TyreWheel:
    """A tyre on one body of a MultibodyPlant.

    Attributes:
        body_index: index (int) of the body carrying the wheel (a wheel, an
            arm or an axle).
        p_BWo_B: wheel centre in the body frame B [m].
        spin_axis_B: spin axis in B (normalised here) [-].
        params: TyreParams.
        name: label (log columns).
        unilateral: True (the tyre lifts off); False keeps the linear
            spring-damper in tension too (only for the unstressed reference
            plant whose linearisation is the paper's elastic stiffness).
    """

    body_index: int
    p_BWo_B: tuple
    spin_axis_B: tuple
    params: TyreParams
    name: str = "wheel"
    unilateral: bool = True


@dataclass
class TyreContact:
    """Thin-disc contact geometry (world frame).

    Attributes:
        p_WC: contact point on the road [m].
        down_W: d, unit downward direction in the wheel plane [-].
        loaded_radius_m: r = |C - Wo| [m].
        deflection_m: R_u - r [m] (> 0 in contact).
    """

    p_WC: np.ndarray
    down_W: np.ndarray
    loaded_radius_m: object
    deflection_m: object


def _value(x):
    return x.value() if hasattr(x, "value") else float(x)


def thin_disc_contact(p_WWo, spin_axis_W, road_z, unloaded_radius_m):
    """Thin-disc contact of a wheel centred at p_WWo [m] with unit spin axis
    ``spin_axis_W`` on a flat road at height road_z [m]; see the module
    docstring. Works on floats or AutoDiffXd. Raises UsageError for a spin
    axis within 1e-6 rad of vertical (the disc lies flat)."""
    a = np.asarray(spin_axis_W)
    d = a[2] * a - _Z
    n2 = d @ d
    if _value(n2) < 1e-12:
        raise UsageError("tyre: the spin axis is vertical; the thin disc has no lowest point")
    d = d / n2 ** 0.5
    p_WWo = np.asarray(p_WWo)
    r = (p_WWo[2] - road_z) / (-d[2])
    return TyreContact(p_WWo + r * d, d, r, unloaded_radius_m - r)


def tyre_radial_force(deflection_m, deflection_rate_mps, params, unilateral=True):
    """Radial force F [N] >= 0: k·delta + c·deltadot in contact (delta >= 0),
    0 when lifted off; a negative sum (fast rebound) is clipped to 0.
    ``unilateral=False``: the plain linear spring-damper (may pull)."""
    f = params.radial_stiffness_N_per_m * deflection_m \
        + params.radial_damping_Ns_per_m * deflection_rate_mps
    if not unilateral:
        return f
    if _value(deflection_m) < 0.0:
        return 0.0 * deflection_m
    return f if _value(f) >= 0.0 else 0.0 * f


def _wheel_geometry(wheel):
    """(p_BWo_B, unit spin axis) as arrays, computed once per TyreWheel."""
    g = wheel.__dict__.get("_geometry")
    if g is None:
        a = np.asarray(wheel.spin_axis_B, float)
        g = (np.asarray(wheel.p_BWo_B, float), a / np.linalg.norm(a))
        object.__setattr__(wheel, "_geometry", g)
    return g


def tyre_wrench(wheel, X_WB, V_WB, road_z, road_zdot):
    """(p_BC_B [m], F [N], in_contact) of ``wheel`` with body pose X_WB and
    spatial velocity V_WB (world frame): the force is F·z applied to the
    body at its point coincident with the contact point C."""
    R = X_WB.rotation().matrix()
    p_BoC_W, force, contact = _tyre_force_at(wheel, R, X_WB.translation(), V_WB.rotational(),
                                             V_WB.translational(), road_z, road_zdot)
    return R.T @ p_BoC_W, force, contact


def _tyre_force_at(wheel, R_WB, p_WBo, w_WB, v_WBo, road_z, road_zdot):
    """(p_BoC_W [m], F [N], in_contact) of ``wheel`` on a body at rotation
    R_WB, origin p_WBo, angular velocity w_WB and origin velocity v_WBo
    (all world; arrays of float or AutoDiffXd)."""
    p_BWo_B, a_B = _wheel_geometry(wheel)
    p_WWo = p_WBo + R_WB @ p_BWo_B
    a_W = R_WB @ a_B
    contact = thin_disc_contact(p_WWo, a_W, road_z, wheel.params.unloaded_radius_m)
    p_BoC_W = contact.p_WC - p_WBo
    w, v = w_WB, v_WBo
    v_Cz = v[2] + w[0] * p_BoC_W[1] - w[1] * p_BoC_W[0]
    delta = contact.deflection_m
    rate = (road_zdot - v_Cz) / (-contact.down_W[2])
    force = tyre_radial_force(delta, rate, wheel.params, wheel.unilateral)
    return p_BoC_W, force, _value(delta) >= 0.0


def _rotation_from_quaternion(q):
    """Rotation matrix (3x3 array) of the quaternion q = (w, x, y, z),
    normalised here (as Drake's floating joint does)."""
    n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]
    w, x, y, z = q[0], q[1], q[2], q[3]
    s = 2.0 / n2
    return np.array([
        [1.0 - s * (y * y + z * z), s * (x * y - w * z), s * (x * z + w * y)],
        [s * (x * y + w * z), 1.0 - s * (x * x + z * z), s * (y * z - w * x)],
        [s * (x * z - w * y), s * (y * z + w * x), 1.0 - s * (x * x + y * y)]])


@TemplateSystem.define("TyreForceSystem_")
def TyreForceSystem_(T):

    class Impl(LeafSystem_[T]):
        """Thin-disc tyres on bodies of a MultibodyPlant (one or more wheels).

        Input ports:
            "body_poses": the plant's body_poses output (std::vector of
                RigidTransform, world frame);
            "body_spatial_velocities": the plant's body_spatial_velocities
                output (world frame);
            "road_z": road height under each wheel [m] (n_wheels);
            "road_zdot": its rate [m/s] (n_wheels).
        Output ports:
            "spatial_forces": vector of ExternallyAppliedSpatialForce, one
                per wheel (to the plant's applied_spatial_force input; join
                several sources with ExternallyAppliedSpatialForceMultiplexer);
            "contact_force_N": radial (vertical) tyre force F >= 0 [N];
            "in_contact": 1.0 where the tyre touches the road, else 0.0.

        Args:
            wheels: a TyreWheel or a sequence of them.
        """

        def _construct(self, wheels, converter=None):
            LeafSystem_[T].__init__(self, converter)
            if isinstance(wheels, TyreWheel):
                wheels = [wheels]
            self._wheels = tuple(wheels)
            self._indices = [BodyIndex(w.body_index) for w in self._wheels]
            self._Force = ExternallyAppliedSpatialForce_[T]
            self._Spatial = SpatialForce_[T]
            self._zero = np.zeros(3)
            n = len(self._wheels)
            if n == 0:
                raise UsageError("TyreForceSystem: no wheels")
            self._poses = self.DeclareAbstractInputPort(
                "body_poses", AbstractValue.Make([RigidTransform_[T]()]))
            self._vels = self.DeclareAbstractInputPort(
                "body_spatial_velocities", AbstractValue.Make([SpatialVelocity_[T]()]))
            self._z = self.DeclareVectorInputPort("road_z", BasicVector_[T](n))
            self._zdot = self.DeclareVectorInputPort("road_zdot", BasicVector_[T](n))
            self._cache = self.DeclareCacheEntry(
                "tyre_wrenches",
                ValueProducer(allocate=AbstractValue.Make(object()).Clone,
                              calc=self._CalcWrenches),
                prerequisites_of_calc={self.all_input_ports_ticket()})
            self.DeclareAbstractOutputPort(
                "spatial_forces",
                lambda: AbstractValue.Make([ExternallyAppliedSpatialForce_[T]()]),
                self.CalcSpatialForces,
                prerequisites_of_calc={self._cache.ticket()})
            self.DeclareVectorOutputPort("contact_force_N", BasicVector_[T](n),
                                         self.CalcContactForce,
                                         prerequisites_of_calc={self._cache.ticket()})
            self.DeclareVectorOutputPort("in_contact", BasicVector_[T](n), self.CalcInContact,
                                         prerequisites_of_calc={self._cache.ticket()})

        def _construct_copy(self, other, converter=None):
            Impl._construct(self, other._wheels, converter=converter)

        @property
        def wheels(self):
            return self._wheels

        def _CalcWrenches(self, context, value):
            poses = self._poses.Eval(context)
            vels = self._vels.Eval(context)
            z = self._z.Eval(context)
            zdot = self._zdot.Eval(context)
            value.set_value([tyre_wrench(w, poses[w.body_index], vels[w.body_index], z[k],
                                         zdot[k]) for k, w in enumerate(self._wheels)])

        def CalcSpatialForces(self, context, output):
            out = []
            for index, (p_BC_B, force, _) in zip(self._indices, self._cache.Eval(context)):
                f = self._Force()
                f.body_index = index
                f.p_BoBq_B = p_BC_B
                f.F_Bq_W = self._Spatial(self._zero + 0.0 * force, force * _Z)
                out.append(f)
            output.set_value(out)

        def CalcContactForce(self, context, output):
            output.SetFromVector([T(f) if isinstance(f, float) else f
                                  for _, f, _ in self._cache.Eval(context)])

        def CalcInContact(self, context, output):
            output.SetFromVector([T(1.0) if c else T(0.0) for _, _, c in self._cache.Eval(context)])

    return Impl


#: The double-valued system (TyreForceSystem_[AutoDiffXd] for autodiff).
TyreForceSystem = TyreForceSystem_[None]


@TemplateSystem.define("FloatingTyreForceSystem_", T_list=(float, AutoDiffXd))
def FloatingTyreForceSystem_(T):

    class Impl(LeafSystem_[T]):
        """The thin-disc tyre (same model as :class:`TyreForceSystem`) of one
        wheel on a **floating** body (quaternion floating joint to the
        world), computed from the plant's state vector and returned as
        generalized forces: one Python evaluation per step, no abstract
        ports (no per-step conversion of the plant's body-pose vectors).

        Input ports:
            "state": the plant's state output [q; v];
            "road_z": road height under the wheel [m] (1);
            "road_zdot": its rate [m/s] (1).
        Output port:
            "forces": [generalized forces of the tyre (n_v), radial force
                F >= 0 [N], in-contact flag (1/0)] (n_v + 2); split it with
                a Demultiplexer (n_v, 1, 1) for the plant's
                applied_generalized_force input and the logs.

        Args:
            wheel: a TyreWheel on the floating body.
            q_start, v_start: start of the body's 7 positions (qw, qx, qy,
                qz, x, y, z) and 6 velocities (w_WB, v_WBo; world) in the
                plant's q and v; n_q, n_v: the plant's sizes.
        """

        def _construct(self, wheel, q_start, v_start, n_q, n_v, converter=None):
            LeafSystem_[T].__init__(self, converter)
            self._args = (wheel, q_start, v_start, n_q, n_v)
            self._state = self.DeclareVectorInputPort("state", BasicVector_[T](n_q + n_v))
            self._z = self.DeclareVectorInputPort("road_z", BasicVector_[T](1))
            self._zdot = self.DeclareVectorInputPort("road_zdot", BasicVector_[T](1))
            self.DeclareVectorOutputPort("forces", BasicVector_[T](n_v + 2), self.CalcForces)

        def _construct_copy(self, other, converter=None):
            Impl._construct(self, *other._args, converter=converter)

        def CalcForces(self, context, output):
            wheel, iq, iv, n_q, n_v = self._args
            x = self._state.Eval(context)
            q = x[iq:iq + 7]
            v = x[n_q + iv:n_q + iv + 6]
            p_BoC_W, F, contact = _tyre_force_at(
                wheel, _rotation_from_quaternion(q), q[4:7], v[0:3], v[3:6],
                self._z.Eval(context)[0], self._zdot.Eval(context)[0])
            out = np.full(n_v + 2, T(0.0), dtype=x.dtype)
            # Wrench F z at C: moment p_BoC x (F z) about Bo, force F z.
            out[iv] = p_BoC_W[1] * F
            out[iv + 1] = -p_BoC_W[0] * F
            out[iv + 5] = F
            out[n_v] = F
            out[n_v + 1] = T(1.0) if contact else T(0.0)
            output.SetFromVector(out)

    return Impl


#: The double-valued floating-body tyre (FloatingTyreForceSystem_[AutoDiffXd] for autodiff).
FloatingTyreForceSystem = FloatingTyreForceSystem_[None]
