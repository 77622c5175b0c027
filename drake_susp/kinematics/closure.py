"""Loop-closure residuals and Jacobians from the plant's own kinematics.

Points are grouped by body so that one ``CalcPointsPositions`` and one
``CalcJacobianTranslationalVelocity`` call per body serve a whole Newton
iteration.  An *oriented* body (the guided body) also carries four virtual
points (its frame origin and the tips of its unit axes), from which its
orientation, spin axis and angular velocity follow exactly (rigid-body
kinematics), with no further calls.
All Jacobians are with respect to the generalized velocities v.
"""

import math
from dataclasses import dataclass

import numpy as np
from pydrake.multibody.tree import JacobianWrtVariable

from drake_susp.core.errors import SingularConfigurationError

__all__ = ["PointSet", "PointKinematics", "Driver", "LoopClosure", "axes_rate", "line_length"]

_EYE = np.eye(3)
#: Virtual points of an oriented PointSet: origin and unit axes of the body frame.
AXIS_POINTS = ("_origin", "_ex", "_ey", "_ez")
_KV = JacobianWrtVariable.kV


@dataclass(frozen=True)
class Driver:
    """A prescribed scalar of the configuration.

    kind 'point_z': world z [m] of ``point`` on ``body``; 'roll': roll angle
    phi_X [rad] of ``body`` (R = Rz Ry Rx); 'joint': position (index
    ``q_index`` in q) of the 1-dof joint whose velocity index is ``index``;
    'length': distance [m] from the world point ``anchor`` to ``point`` on
    ``body`` (a spring held at its length)."""
    name: str
    kind: str
    body: str = None
    point: str = None
    index: int = None
    p_B: tuple = None
    q_index: int = None
    anchor: tuple = None


class PointSet:
    """Named points on one body, evaluated together.  An *oriented* set
    also carries the body origin and unit-axis points ``_origin``, ``_ex``,
    ``_ey``, ``_ez`` (consecutive), which give its rotation and angular
    velocity."""

    def __init__(self, plant, body_name, on_change=None):
        self.on_change = on_change
        self.body = plant.GetBodyByName(body_name)
        self.frame = self.body.body_frame()
        self.names = []
        self._p = []
        self.index = {}

    def add_axes(self):
        if "_origin" not in self.index:
            for i, e in enumerate(AXIS_POINTS):
                self.add(e, np.zeros(3) if i == 0 else _EYE[i - 1])

    def add(self, name, p_B):
        if name in self.index:
            return self.index[name]
        self.index[name] = len(self.names)
        self.names.append(name)
        self._p.append(np.asarray(p_B, float))
        self.P = np.asfortranarray(np.array(self._p).T)     # column-major: no copy into Eigen
        if self.on_change is not None:
            self.on_change()
        return self.index[name]


class PointKinematics:
    """Positions [m] and translational Jacobians [m/(unit v)] of the points
    of several bodies, in world, at the plant context's configuration.

    After :meth:`update`, ``P`` (3 x K) and ``J`` (3K x nv) stack every
    point of every body; :meth:`gid` gives a point's column."""

    def __init__(self, plant, context):
        self.plant = plant
        self.context = context
        self.world = plant.world_frame()
        self.sets = {}
        self._offsets = None
        self._version = 0

    def points(self, body_name, oriented=False):
        """The PointSet of ``body_name`` (created on first use); with
        ``oriented`` it also carries the axis points."""
        if body_name not in self.sets:
            self.sets[body_name] = PointSet(self.plant, body_name, self._invalidate)
            self._invalidate()
        if oriented:
            self.sets[body_name].add_axes()
        return self.sets[body_name]

    def _invalidate(self):
        self._offsets = None
        self._version += 1

    @property
    def layout(self):
        """Changes whenever a point is added (invalidates cached indices)."""
        return self._version

    def _layout(self):
        offsets, k = {}, 0
        for name, s in self.sets.items():
            offsets[name] = k
            k += len(s.names)
        self._offsets = offsets
        self._slices = [(s.frame, s.P, offsets[n], offsets[n] + len(s.names))
                        for n, s in self.sets.items()]
        self._K = k

    def gid(self, body, point):
        """Global column of ``point`` on ``body`` in P."""
        if self._offsets is None:
            self._layout()
        return self._offsets[body] + self.sets[body].index[point]

    def update(self, jacobians=True):
        if self._offsets is None:
            self._layout()
        plant, ctx, W = self.plant, self.context, self.world
        P = np.empty((3, self._K))
        for frame, p, a, b in self._slices:
            P[:, a:b] = plant.CalcPointsPositions(ctx, frame, p, W)
        self.P = P
        if jacobians:
            J = np.empty((3 * self._K, plant.num_velocities()))
            for frame, p, a, b in self._slices:
                J[3 * a:3 * b] = plant.CalcJacobianTranslationalVelocity(
                    ctx, _KV, frame, p, W, W)
            self.J = J



def line_length(kin, i, anchor, jacobian=True):
    """Distance [m] from the world point ``anchor`` to stacked point ``i``
    of ``kin`` and, with ``jacobian``, its gradient w.r.t. v (a row)."""
    u = kin.P[:, i] - anchor
    length = math.sqrt(np.dot(u, u))
    return length, (np.dot(u, kin.J[3 * i:3 * i + 3]) / length if jacobian else None)


def axes_rate(R, d):
    """Rigid-body rate from the rates of a body's origin and unit-axis
    points: w = 1/2 sum_k r_k x (d_k - d_0), with r_k the columns of R.
    ``R`` (..., 3, 3); ``d`` a list of four (..., 3) arrays (origin, x, y,
    z points).  With velocities it gives the angular velocity; with
    accelerations minus the centripetal terms, the angular acceleration."""
    return 0.5 * sum(np.cross(R[..., :, k], d[k + 1] - d[0]) for k in range(3))


class LoopClosure:
    """Ball-constraint residuals r_c(q) [m] plus driver rows.

    ``balls``: objects with name, link, body_A, p_AP, body_B, p_BQ (body
    names; the ground body's points have zero Jacobian).  ``drivers``: list
    of :class:`Driver`."""

    def __init__(self, plant, context, balls, drivers, ground="ground"):
        self.plant = plant
        self.context = context
        self.kin = PointKinematics(plant, context)
        self.balls = list(balls)
        self.drivers = list(drivers)
        self.ground = ground
        self.nv = plant.num_velocities()
        self._pairs = []
        for b in self.balls:
            self.kin.points(b.body_A).add(f"{b.name}_P", b.p_AP)
            self.kin.points(b.body_B).add(f"{b.name}_Q", b.p_BQ)
            self._pairs.append((b.body_A, f"{b.name}_P", b.body_B, f"{b.name}_Q"))
        for d in self.drivers:
            if d.kind in ("point_z", "roll", "length"):
                self.kin.points(d.body, oriented=d.kind == "roll" or d.point in AXIS_POINTS)
            if d.kind in ("point_z", "length") and d.p_B is not None:
                self.kin.points(d.body).add(d.point, d.p_B)
        self.n_constraints = 3 * len(self.balls)
        self.n_rows = self.n_constraints + len(self.drivers)
        self.link_of_row = [b.link for b in self.balls for _ in range(3)] + \
            [d.name for d in self.drivers]

    # -- configuration ---------------------------------------------------
    def step(self, q, dv):
        """q + N(q) dv (the exact map for rpy joints to first order), N at
        q (N only steers Newton; the residual decides convergence).  Leaves
        the closure's context at q."""
        self.set_positions(q)
        try:
            return q + self.plant.MapVelocityToQDot(self.context, dv)
        except RuntimeError as exc:          # e.g. an rpy joint at pitch +-90 deg
            raise SingularConfigurationError(
                f"a floating joint reached its coordinate singularity "
                f"({' '.join(str(exc).split())[:120]})") from None

    # -- evaluation ------------------------------------------------------
    def _index(self):
        kin = self.kin
        iA = np.array([kin.gid(a, pa) for a, pa, _, _ in self._pairs], int)
        iB = np.array([kin.gid(b, pb) for _, _, b, pb in self._pairs], int)
        rows = lambda i: (3 * i[:, None] + np.arange(3)).ravel()
        self._iA, self._iB, self._rA, self._rB = iA, iB, rows(iA), rows(iB)
        nc = self.n_constraints
        self._dz = [(nc + k, 3 * kin.gid(d.body, d.point) + 2)
                    for k, d in enumerate(self.drivers) if d.kind == "point_z"]
        self._roll = [(nc + k, kin.gid(d.body, "_origin"))
                      for k, d in enumerate(self.drivers) if d.kind == "roll"]
        self._joint = [(nc + k, d.q_index) for k, d in enumerate(self.drivers)
                       if d.kind == "joint"]
        self._length = [(nc + k, kin.gid(d.body, d.point), np.asarray(d.anchor, float))
                        for k, d in enumerate(self.drivers) if d.kind == "length"]
        self._J0 = np.zeros((self.n_rows, self.nv))
        for k, d in enumerate(self.drivers):
            if d.kind == "joint":
                self._J0[nc + k, d.index] = 1.0
        self._layout = kin.layout

    def set_positions(self, q):
        self._q = q
        self.plant.SetPositions(self.context, q)

    def evaluate(self, jacobians=True):
        """Return (r, J): r = [closure (3 per ball); driver values], J its
        Jacobian w.r.t. v (n_rows x nv).  Driver values are raw (not minus
        targets).  The positions must have been set with set_positions."""
        kin = self.kin
        kin.update(jacobians)
        if getattr(self, "_layout", None) != kin.layout:
            self._index()
        nc = self.n_constraints
        P = kin.P
        r = np.empty(self.n_rows)
        r[:nc] = (P[:, self._iA] - P[:, self._iB]).T.ravel()
        J = None
        if jacobians:
            KJ = kin.J
            J = self._J0.copy()
            J[:nc] = KJ[self._rA] - KJ[self._rB]
        for row, i in self._dz:
            r[row] = P[2, i // 3]
            if jacobians:
                J[row] = KJ[i]
        for row, i in self._roll:
            # phi_X = atan2(R21, R22), R columns from the origin and axis points.
            o, ey, ez = P[:, i], P[:, i + 2], P[:, i + 3]
            R21, R22 = ey[2] - o[2], ez[2] - o[2]
            r[row] = np.arctan2(R21, R22)
            if jacobians:
                J[row] = (R22 * (KJ[3 * (i + 2) + 2] - KJ[3 * i + 2])
                          - R21 * (KJ[3 * (i + 3) + 2] - KJ[3 * i + 2])) / (R21 ** 2 + R22 ** 2)
        for row, iq in self._joint:
            r[row] = self._q[iq]
        for row, i, anchor in self._length:
            r[row], grad = line_length(kin, i, anchor, jacobians)
            if jacobians:
                J[row] = grad
        return r, J

    def closure_rows(self, X):
        """Closure-row values (3 per ball, P minus Q) of any per-point
        quantity X (3 x K) stacked like ``kin.P``: positions give the
        residual, bias accelerations the constraint bias."""
        if getattr(self, "_layout", None) != self.kin.layout:
            self._index()
        return (X[:, self._iA] - X[:, self._iB]).T.ravel()

    def closure_residuals(self, qs):
        """Largest ball-constraint residual [m] (max |component|, world axes)
        at each of the positions ``qs`` (k, nq): one SetPositions and one
        CalcPointsPositions per body carrying points, per q."""
        kin = self.kin
        P = np.empty((len(qs), 3, 0))
        for k, q in enumerate(qs):
            self.set_positions(q)
            kin.update(jacobians=False)
            if k == 0:
                P = np.empty((len(qs),) + kin.P.shape)
            P[k] = kin.P
        if getattr(self, "_layout", None) != kin.layout:
            self._index()
        return np.abs(P[:, :, self._iA] - P[:, :, self._iB]).max(axis=(1, 2)) if len(qs) \
            else np.zeros(0)

    def link_residuals(self, r):
        """Largest closure residual [m] of each link."""
        out = {}
        for k, b in enumerate(self.balls):
            out[b.link] = max(out.get(b.link, 0.0), float(np.linalg.norm(r[3 * k:3 * k + 3])))
        return out
