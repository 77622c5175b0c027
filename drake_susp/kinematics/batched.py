"""Batched minimal-coordinate kinematic sweeps.

The loop closures of a guided-body suspension are written in the guided
body's pose alone (position p [m] and rotation R of the carrier or axle
frame in world = chassis axes, 6 unknowns) and solved at every sweep point
at once, vectorised across points:

* SS rod: ``|R c + p - A| - l = 0`` (one row, metres);
* RS arm: the same row to each of its two hinge points (the apex moves on
  a circle);
* SC strut: the top mount T lies on the carrier's strut axis,
  ``(T - p - R c_0) . (R n_k) = 0`` for two carrier-fixed normals n_k of
  the axis (two rows, metres);
* drivers: wheel-centre height, axle-centre height or axle roll (the rows of
  :mod:`drake_susp.kinematics.travel`).

Newton steps are taken in (dp, dtheta) with R <- exp([dtheta]x) R.  The
predictor is the design tangent for a few Chebyshev nodes (batched Newton),
then a polynomial through the nodes for every point, then one or two
batched Newton iterations.  Tangents dx/ds = -J^-1 dF/ds give the K&C
gradients through the metric code of :mod:`drake_susp.kinematics.sweep`.

Everything here is written with complex-safe arithmetic (no abs, norm or
arctan2 on the unknowns), so the same solver gives exact first derivatives
by the complex step (:mod:`drake_susp.studies.sensitivity`).

The plant stays the model of record: :func:`RunBatchedSweep` takes the
design pose from the plant's assembly (which checks the DOF), converts
every solution to plant positions q, and recomputes the closure residual of
a sample of points (first, last, every 50th and any flagged) with the
plant's ``CalcPointsPositions``.
"""

from dataclasses import dataclass
from types import SimpleNamespace

import numpy as np

from drake_susp.core.errors import AssemblyError, UsageError
from drake_susp.core.geometry import frame_with_z
from drake_susp.kinematics.metrics import atan2 as _atan2, rpy_from_rotation
from drake_susp.kinematics.position import SolveOptions
from drake_susp.kinematics.travel import _drivers

__all__ = ["MinimalClosure", "MinimalSweep", "SolveMinimalSweep", "RunBatchedSweep",
           "batched_applies", "minimal_columns", "BATCHED_MODES", "DRAKE_CHECK_EVERY"]

#: Modes the batched solver handles (steer and heaved roll go to the plant route).
BATCHED_MODES = ("parallel", "opposite", "single", "roll", "heave")
#: Every how many points the plant recomputes a residual.
DRAKE_CHECK_EVERY = 50
#: Chebyshev nodes of the predictor, and the point count above which it is used.
_NODES = 11
_NODE_MIN_POINTS = 40
_MAX_NEWTON = 10
#: The nodes on [-1, 1] and the inverse of their Chebyshev Vandermonde matrix.
_CHEB_X = -np.cos(np.pi * np.arange(_NODES) / (_NODES - 1))
_CHEB_VINV = np.linalg.inv(np.polynomial.chebyshev.chebvander(_CHEB_X, _NODES - 1))
_DEG = 180.0 / np.pi
_EYE6 = np.eye(6)
_FIRST = slice(0, 1)
#: The Jacobian row of a height driver, before its rotational terms.
_HEIGHT_ROW = np.array([0.0, 0.0, 1.0, 0.0, 0.0, 0.0])


# -- complex-safe small helpers ---------------------------------------------
_ROLL1, _ROLL2 = np.array([1, 2, 0]), np.array([2, 0, 1])


def _cross(a, b, axis=-1):
    """a x b along ``axis`` (a and b broadcast; complex-safe): four takes,
    the fewest numpy calls for stacks of a few vectors per point."""
    return (a.take(_ROLL1, axis) * b.take(_ROLL2, axis)
            - a.take(_ROLL2, axis) * b.take(_ROLL1, axis))


def _cols(x, y, z):
    """The (N, 3) array with columns x, y, z (np.stack(axis=1) with less
    overhead)."""
    out = np.empty(x.shape + (3,), dtype=np.result_type(x, y, z))
    out[..., 0], out[..., 1], out[..., 2] = x, y, z
    return out


def _rotv(R, v):
    """R v for (N,3,3) R and a (3,) or per-point (N,3) v (one 2-D product
    for a shared v: numpy's batched matmul of 3x3 blocks is ~15x slower)."""
    if v.ndim == 1:
        return (R.reshape(-1, 3) @ v).reshape(-1, 3)
    return R[:, :, 0] * v[:, :1] + R[:, :, 1] * v[:, 1:2] + R[:, :, 2] * v[:, 2:]


def _rotTv(R, v):
    """R^T v for a (3,3) or per-point (N,3,3) R and (N,3) v."""
    return v @ R if R.ndim == 2 else (v[:, None, :] @ R)[:, 0]


def _rotv_any(R, v):
    """R v for a (3,3) or per-point (N,3,3) R and (N,3) v."""
    return v @ R.T if R.ndim == 2 else (R @ v[:, :, None])[:, :, 0]


def _dot(a, b, axis=-1):
    """Sum over a length-3 ``axis`` (-1 or 1) of a * b, written out (numpy's
    reduction over a short axis costs several times more)."""
    if axis == -1:
        return a[..., 0] * b[..., 0] + a[..., 1] * b[..., 1] + a[..., 2] * b[..., 2]
    return a[:, 0] * b[:, 0] + a[:, 1] * b[:, 1] + a[:, 2] * b[:, 2]


def _rowdot(a, b):
    """Row-wise dot products of two (N, k) arrays."""
    return np.einsum("ij,ij->i", a, b)


def _norm(a, axis=-1):
    return np.sqrt(_dot(a, a, axis))


#: v @ _SKEW is [v]x, row-major flattened (entries 0, +-v_i: exact).
_SKEW = np.zeros((3, 9))
_SKEW[0, 7], _SKEW[0, 5] = 1.0, -1.0
_SKEW[1, 2], _SKEW[1, 6] = 1.0, -1.0
_SKEW[2, 3], _SKEW[2, 1] = 1.0, -1.0


#: Series coefficients of sin(th)/th and (1 - cos(th))/th^2, one row each:
#: 1 - th2 (1/3! - th2 (1/5! - th2 (1/7! - th2/9!))), and 1/2! - th2 (1/4! ...).
_SERIES = (1.0 / np.array([[1.0, 2.0], [6.0, 24.0], [120.0, 720.0], [5040.0, 40320.0],
                           [362880.0, 3628800.0]]))[:, :, None]


def _exp_left(dth, R):
    """exp([dth]x) R for (N,3) dth and (N,3,3) R (Rodrigues)."""
    th2 = np.einsum("ni,ni->n", dth, dth)                # no conjugate: complex-step safe
    m = th2.real.max()
    if m < 1e-2:
        # |dth| < 0.1: the series to th^8 is exact to 1e-17; a and b at once, with
        # only the terms above 1e-17 (a Newton step's tiny angle needs two)
        k = 1 if m < 1e-10 else 2 if m < 1e-5 else 3 if m < 2e-3 else 4
        ab = _SERIES[k]
        for ck in _SERIES[k - 1::-1]:
            ab = ck - th2 * ab
        a, b = ab
    else:
        small = th2.real < 1e-8
        th = np.sqrt(np.where(small, 1.0, th2))
        a = np.where(small, 1.0 - th2 / 6.0, np.sin(th) / th)
        b = np.where(small, 0.5 - th2 / 24.0, (1.0 - np.cos(th)) / (th * th))
    K = (dth @ _SKEW).reshape(-1, 3, 3)                  # [dth]x, exactly
    KR = K @ R
    return R + a[:, None, None] * KR + b[:, None, None] * (K @ KR)


def _orthonormal(R):
    """Nearest-enough rotation to an interpolated R (Gram-Schmidt on columns)."""
    x = R[:, :, 0] / _norm(R[:, :, 0])[:, None]
    y = R[:, :, 1] - x * _dot(x, R[:, :, 1])[:, None]
    y = y / _norm(y)[:, None]
    out = np.empty(R.shape, dtype=x.dtype)
    out[:, :, 0], out[:, :, 1], out[:, :, 2] = x, y, _cross(x, y)
    return out


def _clip1(x):
    """np.clip(x, -1, 1) (nan kept) without its dispatch overhead."""
    return np.minimum(np.maximum(x, -1.0), 1.0)


def _unit(v):
    return v / _norm(v)


def _name_of(spec, point):
    """The hardpoint name whose coordinates equal ``point`` (or None)."""
    key = (id(spec), id(point))
    if key in _NAME_CACHE and _NAME_CACHE[key][0] is spec:
        return _NAME_CACHE[key][1]
    if len(_NAME_CACHE) > 64:
        _NAME_CACHE.clear()
    _NAME_CACHE[key] = (spec, _find_name(spec, point))
    return _NAME_CACHE[key][1]


_NAME_CACHE = {}


def _find_name(spec, point):
    for name, p in spec.hardpoints.items():
        if np.array_equal(p, point):
            return name
    return None


class MinimalClosure:
    """Closure rows of a guided body in its pose, from a SuspensionSpec.

    ``hardpoints`` (name -> (3,) [m, ISO], may be complex) replaces the
    spec's points, ``loaded_radius`` (side -> [m]) the wheels' radii; both
    serve the sensitivities.  Link lengths are those of the hardpoints, or
    ``lengths`` (link name -> [m] for SS rods) if given."""

    def __init__(self, spec, mode="parallel", hardpoints=None, loaded_radius=None,
                 lengths=None):
        if spec.template not in ("independent", "rigid_axle"):
            raise UsageError(f"template '{spec.template}' has no minimal form")
        self.spec = spec
        hp = dict(spec.hardpoints if hardpoints is None else hardpoints)
        self.hp = hp
        g = spec.guided
        origin_name = _name_of(spec, g.origin)
        self.origin = hp[origin_name] if origin_name else g.origin
        carrier = {n: hp[n] - self.origin for n in hp}
        stub = SimpleNamespace(guided=g.name, spec=spec, carrier_points=carrier,
                               rack_index=0 if spec.steerable else None)
        drivers, gains = _drivers(stub, mode)
        self.mode = mode
        self.gains = np.asarray(gains, float)
        lengths = lengths or {}
        A, C, l, self.link_of_row, steer = [], [], [], [], []
        self.rods = {}
        self.arms = {}
        sc = None
        for link in spec.links:
            if link.type == "SS":
                a, c = hp[link.chassis[0]], hp[link.guided[0]]
                self.rods[link.name] = (len(A), link.chassis[0], link.guided[0])
                A.append(a), C.append(c - self.origin)
                l.append(lengths.get(link.name, _norm(c - a)))
                steer.append(link.steer)
                self.link_of_row.append(link.name)
            elif link.type == "RS":
                self.arms[link.name] = (link.chassis[0], link.chassis[1], link.guided[0])
                c = hp[link.guided[0]]
                for h in link.chassis:
                    A.append(hp[h]), C.append(c - self.origin), l.append(_norm(c - hp[h]))
                    steer.append(False)
                    self.link_of_row.append(link.name)
            else:
                sc = link
        # contiguous: numpy's matmul is several times slower on a transposed view
        self.A = np.ascontiguousarray(np.array(A).T)     # (3, m) chassis ends
        self.C = np.ascontiguousarray(np.array(C).T)     # (3, m) carrier ends, carrier frame
        self.l = np.array(l)
        self.steer = np.array(steer, bool)
        self.steer_rows = [int(i) for i in np.flatnonzero(self.steer)]
        self.rack = spec.rack_direction
        self.m = len(l)
        self.sc = None
        if sc is not None:
            top, lo, up = (hp[sc.chassis[0]], hp[sc.guided[0]], hp[sc.guided[1]])
            u = _unit(up - lo)
            hint = np.array([1.0, 0, 0]) if abs(u[0].real) < 0.9 else np.array([0, 1.0, 0])
            n1 = _unit(hint - u * (hint @ u))
            self.sc = (top, lo - self.origin, n1, _cross(u, n1))
            self.link_of_row += [sc.name, sc.name]
        self.n_closure = self.m + (2 if self.sc is not None else 0)
        self.drivers = drivers
        self.driver_points = []
        for d in drivers:
            self.driver_points.append(None if d.kind == "roll" else
                                      (np.zeros(3) if d.point == "_origin" else carrier[d.point]))
        self.link_of_row += [d.name for d in drivers]
        self.n = self.n_closure + len(drivers)
        if self.n != 6:
            raise UsageError(f"{spec.source_file}: the minimal problem of '{spec.name}' in "
                             f"mode '{mode}' has {self.n} rows for 6 pose unknowns")
        self.carrier = carrier
        self.radius = {w.side: (loaded_radius or {}).get(w.side, w.loaded_radius)
                       for w in g.wheels}
        self.springs = self._springs()
        # All carrier points rotated at once: closure ends, then driver points.
        pts = [self.C] + [np.asarray(c).reshape(3, 1) for c in self.driver_points if c is not None]
        self._Call = np.concatenate(pts, axis=1)
        self._design = None

    # -- variants stacked along the point axis ---------------------------
    @staticmethod
    def stack(closures):
        """One closure for V variants of one spec (same mode): every
        constant gains a leading variant axis; :meth:`take` lays it out per
        point.  The variants are solved together by SolveMinimalSweep."""
        import copy
        c0 = closures[0]
        out = copy.copy(c0)
        st = lambda get: np.stack([get(c) for c in closures])
        for name in ("A", "C", "l", "_Call", "origin"):
            setattr(out, name, st(lambda c: getattr(c, name)))
        if c0.sc is not None:
            out.sc = tuple(st(lambda c: c.sc[k]) for k in range(4))
        out.driver_points = [None if d is None else st(lambda c: c.driver_points[i])
                             for i, d in enumerate(c0.driver_points)]
        out.carrier = {k: st(lambda c: c.carrier[k]) for k in c0.carrier}
        out.hp = {k: st(lambda c: c.hp[k]) for k in c0.hp}
        out.radius = {k: st(lambda c: np.asarray(c.radius[k])) for k in c0.radius}
        out.springs = []
        for i, (name, kind, _, data) in enumerate(c0.springs):
            anchor = st(lambda c: c.springs[i][2])
            d = (data[0],) + tuple(
                x if isinstance(x, int) else st(lambda c: c.springs[i][3][k + 1])
                for k, x in enumerate(data[1:]))
            out.springs.append((name, kind, anchor, d))
        out.n_variants = len(closures)
        out.stacked = True
        return out

    stacked = False
    n_variants = 1

    def take(self, idx):
        """This closure with per-point constants for the variant indices
        ``idx`` (itself if not stacked)."""
        if not self.stacked:
            return self
        import copy
        out = copy.copy(self)
        out.stacked = False
        tk = lambda a: a[idx]
        for name in ("A", "C", "l", "_Call", "origin"):
            setattr(out, name, tk(getattr(self, name)))
        out.sc = None if self.sc is None else tuple(tk(a) for a in self.sc)
        out.driver_points = [None if d is None else tk(d) for d in self.driver_points]
        out.carrier = {k: tk(v) for k, v in self.carrier.items()}
        out.hp = {k: tk(v) for k, v in self.hp.items()}
        out.radius = {k: tk(v) for k, v in self.radius.items()}
        out.springs = [(n, k, tk(a), (d[0],) + tuple(x if isinstance(x, int) else tk(x)
                                                   for x in d[1:]))
                       for n, k, a, d in self.springs]
        out.per_point = True
        return out

    per_point = False

    # -- springs (on the carrier or on an SS rod) -------------------------
    def _springs(self):
        """(name, kind, chassis point, body, data) per spring/damper line;
        data is the carrier point, (rod row, R_WF, p_B) for an SS rod, or
        (apex on the carrier, hinge point, arm frame, point in it) for an RS
        arm."""
        out = []
        spec, hp = self.spec, self.hp
        kinds = []
        for f in spec.force_elements:
            if f.type == "torsional_spring":
                continue
            kind = "spring" if f.stiffness > 0 else "damper"
            if f.body == spec.guided.name:
                data = ("carrier", hp[f.point] - self.origin)
            elif f.body in self.rods:
                row, a_name, g_name = self.rods[f.body]
                R_WF = _frame_with_z(hp[g_name] - hp[a_name])
                data = ("rod", row, R_WF, R_WF.T @ (hp[f.point] - hp[a_name]))
            elif f.body in self.arms:
                h0, h1, apex = self.arms[f.body]
                R_F = _rs_arm_frame(hp[h0], hp[h1], hp[apex])
                data = ("arm", hp[apex] - self.origin, hp[h0], R_F,
                        R_F.T @ (hp[f.point] - hp[h0]))
            else:
                raise UsageError(f"{spec.source_file}: force element '{f.name}' sits on "
                                 f"'{f.body}', which the batched solver cannot place "
                                 "(use --solver drake)")
            out.append((f.name, kind, hp[f.chassis], data))
            kinds.append(kind)
        return out

    # -- residuals and Jacobians -----------------------------------------
    def _A(self, s):
        """Chassis ends (3, m), or (N, 3, m) when the rack moves (steer)."""
        return self.A

    def evaluate(self, p, R, targets, jacobian=True):
        """F (N, 6) and, with ``jacobian``, dF/d(p, theta) (N, 6, 6) at the
        poses (p (N,3), R (N,3,3)); ``targets`` (N, n_drivers)."""
        N = p.shape[0]
        dt = np.result_type(p, R, self.A)
        if self._Call.ndim == 2:                         # one 2-D product (see _rotv)
            RC = (R.reshape(-1, 3) @ self._Call).reshape(N, 3, -1)   # (N, 3, K)
        else:
            RC = R @ self._Call
        m = self.m
        RCc = RC[:, :, :m]
        d = RCc + p[:, :, None] - self.A
        n = np.sqrt(np.einsum("nim,nim->nm", d, d))      # (N, m); einsum: no conjugate
        F = np.empty((N, 6), dt)
        F[:, :m] = n - self.l
        J = np.empty((N, 6, 6), dt) if jacobian else None
        if jacobian:
            dh = d / n[:, None, :]
            J[:, :m, :3] = dh.transpose(0, 2, 1)
            J[:, :m, 3:] = _cross(RCc, dh, axis=1).transpose(0, 2, 1)
        k = m
        if self.sc is not None:
            top, c0, n1, n2 = self.sc
            Rc0 = _rotv(R, c0)
            w = top - p - Rc0
            for nk in (n1, n2):
                Rn = _rotv(R, nk)
                F[:, k] = _dot(w, Rn)
                if jacobian:
                    J[:, k, :3] = -Rn
                    J[:, k, 3:] = _cross(Rn, w) - _cross(Rc0, Rn)
                k += 1
        j = m
        for i, c in enumerate(self.driver_points):
            if c is None:                                # roll = atan2(R21, R22)
                R21, R22 = R[:, 2, 1], R[:, 2, 2]
                F[:, k] = _atan2(R21, R22) - targets[:, i]
                if jacobian:
                    den = R21 * R21 + R22 * R22
                    J[:, k, :3] = 0.0
                    J[:, k, 3] = (R22 * R[:, 1, 1] - R21 * R[:, 1, 2]) / den
                    J[:, k, 4] = (-R22 * R[:, 0, 1] + R21 * R[:, 0, 2]) / den
                    J[:, k, 5] = 0.0
            else:
                rc = RC[:, :, j]
                j += 1
                F[:, k] = rc[:, 2] + p[:, 2] - targets[:, i]
                if jacobian:
                    J[:, k] = _HEIGHT_ROW                # d(z)/dp_z = 1, d/dtheta_z = 0
                    J[:, k, 3], J[:, k, 4] = rc[:, 1], -rc[:, 0]
            k += 1
        return F, J

    def driver_values(self, p, R):
        """Driver values (n_drivers,) at one pose."""
        F, _ = self.evaluate(p[None], R[None], np.zeros((1, len(self.drivers))), False)
        return F[0, self.n_closure:]

    def dF_ds(self, N):
        """dF/ds (N, 6) of the sweep parameter (targets move with the gains)."""
        b = np.zeros((N, 6))
        b[:, self.n_closure:] = -self.gains
        return b

    # -- solution -------------------------------------------------------
    def newton(self, p, R, targets, tol, max_iter=_MAX_NEWTON):
        """Batched Newton from the guesses (p, R).  Returns (p, R, F, J,
        Jinv, converged mask, iterations) with F and J at the returned poses
        and Jinv J's inverse (the steps are LU solves; the one inverse is
        taken at the end)."""
        F, J = self.evaluate(p, R, targets)
        it = 0
        # complex step: one more iteration once the real part has converged,
        # which converges the (linear) imaginary part too
        extra = 1 if np.iscomplexobj(F) else 0
        while True:
            done = _absmax(F) < tol or it == max_iter
            if done and extra and it < max_iter:
                extra, done = 0, False
            try:
                if done:
                    return p, R, F, J, np.linalg.inv(J), _converged(F, tol), it
                dx = -np.linalg.solve(J, F[:, :, None])[:, :, 0]
            except np.linalg.LinAlgError:
                return p, R, F, J, None, np.zeros(len(p), bool), it
            p = p + dx[:, :3]
            R = _exp_left(dx[:, 3:], R)
            it += 1
            F, J = self.evaluate(p, R, targets)

    def assemble(self, p0, R0, tol=1e-13):
        """Design pose from a guess (p0, R0): Newton on the closures with the
        drivers held at their values at the guess (the ride height kept)."""
        t = self.driver_values(p0, R0)
        p, R, F, _, _, ok, it = self.newton(p0[None], R0[None], t[None], tol, 30)
        if not ok[0]:
            raise AssemblyError(f"{self.spec.source_file}: design geometry cannot assemble "
                                f"(closure residual {np.max(np.abs(F.real)):.3g} m)")
        return p[0], R[0]


def _rs_arm_frame(P0, P1, apex):
    """rs_arm_frame (x along the hinge, z towards the apex) for possibly
    complex points."""
    u = _unit(P1 - P0)
    d = apex - P0
    z = _unit(d - u * (d @ u))
    return np.column_stack([u, _cross(z, u), z])


def _frame_with_z(z):
    """frame_with_z for a possibly complex z (the same construction)."""
    if not np.iscomplexobj(z):
        return frame_with_z(z)
    z = _unit(z)
    hint = np.array([1.0, 0, 0]) if abs(z[0].real) < 0.9 else np.array([0, 1.0, 0])
    x = _unit(hint - z * (hint @ z))
    return np.column_stack([x, _cross(z, x), z])


@dataclass
class MinimalSweep:
    """Solution of the minimal closure at every sweep point.

    ``s`` (N,) sweep parameter [m or rad]; ``p`` (N,3) [m] and ``R`` (N,3,3)
    the guided-body pose; ``tangent`` (N,6) d(p, theta)/ds; ``residual``
    (N,) largest closure row [m]; ``rcond`` (N,) reciprocal 1-norm condition
    of the 6x6 Jacobian; ``converged`` (N,) bool; ``iterations`` Newton
    iterations of the final batched correction; ``J``, ``Jinv`` (N,6,6)
    the Jacobian and its inverse the tangents come from; ``variant`` (N,)
    the variant of each point (stacked closures) and ``n_points`` the sweep
    points per variant; ``closure`` has per-point constants then."""
    closure: MinimalClosure
    s: np.ndarray
    p: np.ndarray
    R: np.ndarray
    tangent: np.ndarray
    residual: np.ndarray
    rcond: np.ndarray
    converged: np.ndarray
    iterations: int
    J: np.ndarray
    Jinv: np.ndarray
    variant: np.ndarray = None
    n_points: int = None


def SolveMinimalSweep(closure, values, p0, R0, tol=1e-12, base=None):
    """Solve ``closure`` at the sweep parameters ``values`` from the
    consistent design pose (p0 (3,), R0 (3,3)) at parameter 0, or, for a
    closure stacked from V variants (:meth:`MinimalClosure.stack`), from
    their design poses p0 (V,3), R0 (V,3,3): then the points are ordered
    variant by variant.  ``base``: driver values at parameter 0 (default:
    those of the design pose).

    Predictor: the second-order Taylor curve at the design pose (tangent,
    and its rate from a central second difference of F along the tangent);
    for many points, first a batched Newton at Chebyshev nodes spanning the
    sweep, then their polynomial interpolant (poses and inverse Jacobians).
    Corrector: batched Newton."""
    s = np.asarray(values)
    N = len(s)
    P0 = p0[None] if p0.ndim == 1 else p0
    RR0 = R0[None] if R0.ndim == 2 else R0
    V = len(P0)
    nd = len(closure.drivers)
    real = not np.iscomplexobj(P0)
    # the design-pose predictor is a constant of (closure, design pose): kept
    # on the closure for a plain real sweep (the plant's sweeps of one model)
    key = (P0.tobytes(), RR0.tobytes()) if base is None and real and not closure.stacked \
        else None
    cache = closure.__dict__.setdefault("_predictors", {}) if key else {}
    if key in cache:
        base, taylor = cache[key]
    else:
        if base is None:
            F, _ = closure.take(np.arange(V)).evaluate(P0, RR0, np.zeros((V, nd)), False)
            base = F[:, closure.n_closure:]
            base = base if not real else base.real
        base = np.broadcast_to(base, (V, nd)) + 0 * P0[:, :1]   # carry a complex dtype
        taylor = _taylor(closure, P0, RR0, base,
                         lambda x, vi: base[vi] + x[:, None] * closure.gains[None, :])
        if key:
            if len(cache) > 8:
                cache.clear()
            cache[key] = base, taylor
    targets_of = lambda x, vi: base[_FIRST if V == 1 else vi] + x[:, None] * closure.gains[None, :]
    p_guess = None
    vidx = np.zeros(N, int) if V == 1 else np.repeat(np.arange(V), N)
    x_all = s.copy() if V == 1 else np.tile(s, V)
    if N >= _NODE_MIN_POINTS and real:
        lo, hi = min(s.min(), 0.0), max(s.max(), 0.0)
        nodes = 0.5 * (lo + hi) + 0.5 * (hi - lo) * _CHEB_X
        vn, xn = (np.zeros(_NODES, int), nodes) if V == 1 else \
            (np.repeat(np.arange(V), _NODES), np.tile(nodes, V))
        pn, Rn, _, _, Jn, ok, _ = closure.take(vn).newton(*taylor(xn, vn),
                                                           targets_of(xn, vn), tol)
        if ok.all():
            # Chebyshev interpolation of (p, R) and of J^-1 through the nodes:
            # T_k at the points times the inverse of the nodes' (constant)
            # Vandermonde matrix
            Y = np.concatenate([pn, Rn.reshape(-1, 9), Jn.reshape(-1, 36)], axis=1)
            Y = Y.reshape(V, _NODES, 48).transpose(1, 0, 2).reshape(_NODES, V * 48)
            Vs = _chebvander((2 * s - (lo + hi)) / (hi - lo))
            Y = ((Vs @ _CHEB_VINV) @ Y).reshape(N, V, 48).transpose(1, 0, 2).reshape(V * N, 48)
            p_guess, R_guess = Y[:, :3], _orthonormal(Y[:, 3:12].reshape(-1, 3, 3))
            Jinv_guess = Y[:, 12:].reshape(-1, 6, 6)
    cl = closure.take(vidx)
    if p_guess is None:
        p_guess, R_guess = taylor(x_all, vidx)
        p, R, F, J, Jinv, ok, it = cl.newton(p_guess, R_guess, targets_of(x_all, vidx), tol)
    else:
        p, R, F, J, Jinv, ok, it = _chord_newton(cl, p_guess, R_guess,
                                                 targets_of(x_all, vidx), tol, Jinv_guess)
    if Jinv is None:
        raise AssemblyError("singular minimal Jacobian in the batched sweep")
    tangent = lsolve(J, Jinv, -cl.dF_ds(len(x_all)), range(closure.n_closure, 6))
    rcond = 1.0 / _norm1_product(J, Jinv)
    residual = _rowmax_abs(F[:, :closure.n_closure])
    return MinimalSweep(cl, x_all, p, R, tangent, residual, rcond, ok, it, J, Jinv,
                        vidx, N)


def _chebvander(x):
    """T_0..T_10 at x (N,) as (N, 11), by the three-term recurrence (what
    numpy's chebvander computes, with less overhead)."""
    V = np.empty((_NODES, len(x)))
    V[0] = 1.0
    V[1] = x
    x2 = 2.0 * x
    for k in range(2, _NODES):
        np.multiply(x2, V[k - 1], out=V[k])
        V[k] -= V[k - 2]
    return V.T


def _taylor(closure, P0, R0, base, targets_of, eps=1e-3):
    """The second-order predictor (x, variant index) -> (p, R) at the
    design poses (P0 (V,3), R0 (V,3,3))."""
    V = len(P0)
    iv = np.arange(V)
    cV = closure.take(iv)
    F0, J0 = cV.evaluate(P0, R0, base)
    t = np.linalg.solve(J0, -cV.dF_ds(V)[:, :, None])[:, :, 0]
    if np.iscomplexobj(P0):
        a = np.zeros((V, 6))
    else:
        i2 = np.concatenate([iv, iv])
        e = np.concatenate([np.full(V, eps), np.full(V, -eps)])
        Fe, _ = closure.take(i2).evaluate(P0[i2] + e[:, None] * t[i2, :3], _exp_left(
            e[:, None] * t[i2, 3:], R0[i2]), targets_of(e, i2), False)
        a = -np.linalg.solve(J0, ((Fe[:V] + Fe[V:] - 2 * F0) / eps ** 2)[:, :, None])[:, :, 0]

    def at(x, vi):
        if V == 1:
            vi = _FIRST                              # broadcast, not gather, the one pose
        s1, s2 = x[:, None], 0.5 * x[:, None] ** 2
        return (P0[vi] + s1 * t[vi, :3] + s2 * a[vi, :3],
                _exp_left(s1 * t[vi, 3:] + s2 * a[vi, 3:], R0[vi]))
    return at


def _chord_newton(closure, p, R, targets, tol, Jinv, max_iter=_MAX_NEWTON):
    """Newton with an approximate inverse Jacobian (interpolated from the
    nodes), each solve refined once with the current J (:func:`lsolve`);
    falls back to exact inverses where the approximation is poor."""
    F, J = closure.evaluate(p, R, targets)
    # quality of the interpolated inverse, sampled (it varies smoothly)
    k = slice(None, None, 7)
    if max(np.abs(Jinv[k] @ J[k] - _EYE6).max(), np.abs(Jinv[-1] @ J[-1] - _EYE6).max()) > 1e-4:
        return closure.newton(p, R, targets, tol, max_iter)
    it = 0
    while True:
        if _absmax(F) < tol or it == max_iter:
            return p, R, F, J, Jinv, _converged(F, tol), it
        dx = -lsolve(J, Jinv, F)
        p = p + dx[:, :3]
        R = _exp_left(dx[:, 3:], R)
        it += 1
        F, J = closure.evaluate(p, R, targets)


def lsolve(J, Jinv, b, cols=None):
    """Solve J x = b (b (N,6)) with an approximate inverse of J (the
    inverse of a Jacobian a small step away, or one interpolated from the
    predictor nodes), refined once: the error |I - Jinv J| is squared.
    ``cols``: the only nonzero columns of b, if known (a cheaper first
    product)."""
    if cols is None:
        x = _matvec(Jinv, b)
    elif len(cols) == 1:
        x = Jinv[:, :, cols[0]] * b[:, cols[0], None]
    else:
        x = np.einsum("nij,nj->ni", Jinv[:, :, cols], b[:, cols])
    return x + _matvec(Jinv, b - _matvec(J, x))


def _matvec(M, x):
    """M x for stacks (N,6,6) and (N,6) (einsum: less overhead than matmul
    on a stack of small matrices)."""
    return np.einsum("nij,nj->ni", M, x)


def _absmax(F):
    """Largest |real part| of F (nan if any is nan)."""
    return np.abs(F.real).max()


def _rowmax_abs(F):
    """Largest |real part| of each row of F (N, k), column by column (a
    reduction over a short axis costs several times more)."""
    A = np.abs(F.real)
    m = A[:, 0].copy()
    for k in range(1, A.shape[1]):
        np.maximum(m, A[:, k], out=m)
    return m


def _converged(F, tol):
    """Per point: every row of F below tol and finite."""
    if _absmax(F) < tol:                     # all converged (a nan fails the test)
        return np.ones(len(F), bool)
    return (_rowmax_abs(F) < tol) & np.all(np.isfinite(F.real), axis=1)


def _norm1_product(J, Jinv):
    """Product of the 1-norms of the matrices of two stacks of the same
    shape (column sums, written out; both stacks in one pass)."""
    N = len(J)
    A = np.empty((2 * N,) + J.shape[1:])
    np.abs(J.real, out=A[:N])
    np.abs(Jinv.real, out=A[N:])
    s = A[:, 0] + A[:, 1]
    for k in range(2, 6):
        s += A[:, k]
    m = s[:, 0].copy()
    for k in range(1, 6):
        np.maximum(m, s[:, k], out=m)
    return m[:N] * m[N:]


# -- raw vectors for the K&C columns -----------------------------------------
def minimal_raw(sol):
    """The per-point vectors that sweep._corner_columns / _axle_columns take
    (the same keys as the plant route's probe), from a MinimalSweep."""
    c = sol.closure
    spec = c.spec
    R, p, tg = sol.R, sol.p, sol.tangent
    v, omega = tg[:, :3], tg[:, 3:]
    raw = {"R": R, "origin": p, "v_origin": v, "omega": omega, "residual": sol.residual,
           "rcond": sol.rcond}

    def carrier_point(c_B, rate=(v, omega)):
        x = _rotv(R, c_B)
        return x + p, rate[0] + _cross(rate[1], x)

    gb = spec.guided
    for w in gb.wheels:
        raw[f"W_{w.side}"], raw[f"vW_{w.side}"] = carrier_point(c.carrier[w.center_point])
    if gb.kingpin:
        for key, name in zip("LU", gb.kingpin):
            if _on_carrier(spec, name):
                raw[key], raw[f"v{key}"] = carrier_point(c.carrier[name])
            else:
                raw[key] = np.broadcast_to(c.hp[name], p.shape)
                raw[f"v{key}"] = np.zeros_like(p)
    if gb.track_alteration_point:
        raw["track_point"] = carrier_point(c.carrier[gb.track_alteration_point])[0]
    for name, kind, anchor, data in c.springs:
        length, row = spring_rows(sol, name)
        raw[f"len_{name}"] = length
        raw[f"rate_{name}"] = _rowdot(row, tg)
    if spec.steerable and not gb.kingpin and spec.template == "independent":
        raw["omega_steer"], raw["vW_steer"] = _steer_twist(sol)
    return raw


def _on_carrier(spec, name):
    names = {w.center_point for w in spec.guided.wheels}
    for link in spec.links:
        names.update(link.guided)
    names.update(f.point for f in spec.force_elements if f.body == spec.guided.name)
    if spec.guided.track_alteration_point:
        names.add(spec.guided.track_alteration_point)
    return name in names or name == spec.guided.kingpin[0]


def spring_rows(sol, name):
    """Length [m] of spring ``name``'s line and its gradient with respect
    to the twist (v, omega) of the guided body: (length (N,), row (N,6));
    computed once per solution.

    A spring end on an SS rod turns with the rod, whose universal joint at
    the chassis removes its spin: R_WB = R_WF Rx(a) Ry(b) with the rod axis
    uF = R_WF^T u = (sin b, -sin a cos b, cos a cos b), so the rod's angular
    velocity in F is e_x da + (0, cos a, sin a) db with db = duF_x / cos b,
    da = (uF_y duF_z - uF_z duF_y) / cos^2 b."""
    cache = sol.__dict__.setdefault("_springs", {})
    if name in cache:
        return cache[name]
    _, kind, anchor, data = next(sp for sp in sol.closure.springs if sp[0] == name)
    R, p = sol.R, sol.p
    if data[0] == "carrier":
        x = _rotv(R, data[1])
        u = x + p - anchor
        length = _norm(u)
        g = u / length[:, None]
    elif data[0] == "arm":
        # the arm turns about its hinge (F's x axis) by theta, set by the apex
        _, c_apex, P0, R_F, pS = data
        x = _rotv(R, c_apex)
        a = _rotTv(R_F, x + p - P0)                       # apex in F
        rho2 = a[:, 1] * a[:, 1] + a[:, 2] * a[:, 2]
        rho = np.sqrt(rho2)
        cth, sth = a[:, 2] / rho, -a[:, 1] / rho
        py, pz = pS[..., 1], pS[..., 2]
        r = _rotv_any(R_F, _cols(pS[..., 0] + 0 * cth, cth * py - sth * pz,
                                    sth * py + cth * pz))   # S - P0
        u = P0 + r - anchor
        length = _norm(u)
        axis = R_F[..., :, 0]
        c_s = _dot(_cross(r, u / length[:, None]), axis)  # d(length)/d(theta)
        k = _rotv_any(R_F, _cols(0 * rho2, -a[:, 2] / rho2, a[:, 1] / rho2))
        g = c_s[:, None] * k
    else:
        _, row, R_WF, p_B = data
        A, x, L, ur, uF, sb, cb2, cb, sa, ca = _rod_state(sol, row, R_WF)
        if R_WF.ndim == 2 and p_B.ndim == 1 and anchor.ndim == 1:
            # every spring and damper on this rod at once, along a leading axis
            names, p_B, anchor = _rod_group(sol.closure, row)
        # all in the rod's chassis frame F, rotated to world once at the end
        x0, y0, z0 = p_B[..., 0], p_B[..., 1], p_B[..., 2]
        w = sb * x0 - cb * z0
        r = _cols(cb * x0 + sb * z0, sa * w + ca * y0, sa * y0 - ca * w)  # S - A
        u = r + _rotTv(R_WF, A - anchor)
        length = np.sqrt(np.einsum("...i,...i->...", u, u))
        y = _cross(r, u) / length[..., None]          # r x u_hat
        m_y = ca * y[..., 1] + sa * y[..., 2]
        yb = y[..., 0] / cb2
        z = _cols(m_y / cb, -uF[:, 2] * yb, uF[:, 1] * yb)
        g = _rotv_any(R_WF, (z - uF * _dot(uF, z)[..., None]) / L[:, None])
    if g.ndim == 2:
        names, g, length = [name], g[None], length[None]
    rows = np.concatenate([g, _cross(x, g)], axis=-1)          # x broadcasts
    for i, n in enumerate(names):
        cache[n] = length[i], rows[i]
    return cache[name]


def _rod_group(c, row):
    """Names, points in the rod frame (k, 1, 3) and chassis anchors (k, 1, 3)
    of the springs and dampers on the SS rod of closure row ``row``; once
    per closure."""
    cache = c.__dict__.setdefault("_rod_groups", {})
    if row not in cache:
        group = [sp for sp in c.springs if sp[3][0] == "rod" and sp[3][1] == row]
        cache[row] = ([sp[0] for sp in group], np.array([sp[3][3] for sp in group])[:, None, :],
                      np.array([sp[2] for sp in group])[:, None, :])
    return cache[row]


def _rod_state(sol, row, R_WF):
    """An SS rod's chassis end A, carrier end x - p (rotated), length L,
    unit axis ur, its components uF in the rod's chassis frame and the
    universal angles' sines and cosines; once per rod and solution (the
    springs and dampers on one rod share it)."""
    cache = sol.__dict__.setdefault("_rods", {})
    if row not in cache:
        c = sol.closure
        A = c.A[..., row]
        x = _rotv(sol.R, c.C[..., row])
        d = x + sol.p - A
        L = _norm(d)
        ur = d / L[:, None]
        uF = _rotTv(R_WF, ur)
        sb = uF[:, 0]
        cb2 = 1.0 - sb * sb
        cb = np.sqrt(cb2)
        cache[row] = A, x, L, ur, uF, sb, cb2, cb, -uF[:, 1] / cb, uF[:, 2] / cb
    return cache[row]


def _rx_ry(sa, ca, sb, cb):
    z = 0 * sa
    return np.stack([np.stack([cb, z, sb], 1), np.stack([sa * sb, ca, -sa * cb], 1),
                     np.stack([-ca * sb, sa, ca * cb], 1)], 1)


def _steer_twist(sol):
    """Carrier twist per unit rack travel with the first spring's length
    held (the travel row replaced by it, Sherman-Morrison on J^-1), or the
    wheel travel held if there is no spring."""
    c = sol.closure
    N = len(sol.s)
    b = np.zeros((N, 6), dtype=sol.J.dtype)
    # d(row)/d(rack) of the steer rod rows: the chassis end moves along the
    # rack; the rod's unit direction is the translational part of its J row
    for i in c.steer_rows:
        b[:, i] = sol.J[:, i, :3] @ c.rack
    Jinv = sol.Jinv
    t = lsolve(sol.J, Jinv, b, c.steer_rows)
    spring = next((sp for sp in c.springs if sp[1] == "spring"), None)
    if spring is not None:
        i = c.n_closure                                   # the travel row
        _, row = spring_rows(sol, spring[0])
        cvec = row - sol.J[:, i]
        if len(c.drivers) == 1 and c.gains[0] != 0:
            w = sol.tangent / c.gains[0]              # the tangent is J^-1 e_i gain
        else:
            e = np.zeros((N, 6))
            e[:, i] = 1.0
            w = lsolve(sol.J, Jinv, e)
        t = t - w * (_rowdot(cvec, t) / (1.0 + _rowdot(cvec, w)))[:, None]
    v, omega = t[:, :3], t[:, 3:]
    wl = c.spec.guided.wheels[0]
    x = _rotv(sol.R, c.carrier[wl.center_point])
    return omega, v + _cross(omega, x)


def minimal_columns(sol, params=None):
    """K&C columns of a MinimalSweep whose first point is the design pose
    (parameter 0), through the plant route's column code.  ``params``: the
    sweep parameters of the points, for the columns the plant route takes
    from finite differences over the sweep (wheel rate); without them (the
    studies) those columns are left out."""
    from drake_susp.kinematics import sweep as ks
    c = sol.closure
    raw = minimal_raw(sol)
    spec = c.spec
    ref = 0 if sol.variant is None else sol.variant * sol.n_points
    if spec.template == "rigid_axle":
        return ks._axle_columns(raw, spec.guided.wheels, c.mode, ref)
    view, springs = _column_view(c)
    return ks._corner_columns(raw, view, springs, steer=False, params=params, ref=ref)


def _column_view(c):
    """The spec as the closure sees it (its hardpoints and wheel radii) and
    its springs in the plant route's form; once per closure."""
    hit = c.__dict__.get("_view")
    if hit is None or hit[0] is not c.hp or hit[1] is not c.radius:
        import dataclasses
        spec = c.spec
        wheels = tuple(dataclasses.replace(w, loaded_radius=c.radius[w.side])
                       for w in spec.guided.wheels)
        view = dataclasses.replace(spec, hardpoints=c.hp,
                                   guided=dataclasses.replace(spec.guided, wheels=wheels))
        from drake_susp.core.elements import SpringDamper
        elements = {f.name: f for f in spec.force_elements}
        springs = SimpleNamespace(springs=[
            SpringDamper(name, "ground", anchor, None, None,
                         stiffness_N_per_m=elements[name].stiffness,
                         damping_N_s_per_m=elements[name].damping, role=elements[name].type)
            for name, _, anchor, _ in c.springs])
        hit = c.__dict__["_view"] = (c.hp, c.radius, view, springs)
    return hit[2], hit[3]


# -- the plant route's bookkeeping: q, sampled residuals ----------------------
class _PlantMap:
    """Plant positions q from guided-body poses, per joint of the topology."""

    def __init__(self, model):
        from drake_susp.suspension.topology import MakeTopology
        self.model = model
        plant = model.plant
        top = MakeTopology(model.spec)
        self.top = top
        self.joints = []
        for j in top.joints:
            if j.kind == "weld":
                continue
            J = plant.GetJointByName(j.name)
            self.joints.append((j, J.position_start()))
        self.guided = top.body(top.guided)
        self.nq = plant.num_positions()

    def _rods(self, c):
        """(carrier ends (3,k), chassis ends (3,k), R_WF (k,3,3), q columns)
        of the SS rods' universal joints, or None; per closure."""
        cache = self.__dict__.setdefault("_rod_cache", {})
        hit = cache.get(id(c))
        if hit is None or hit[0] is not c:
            rods = [(j, i0) for j, i0 in self.joints
                    if j.kind == "universal" and j.child in c.rods]
            rows = [c.rods[j.child][0] for j, _ in rods]
            val = None if not rods else (
                np.ascontiguousarray(c.C[:, rows].real), np.ascontiguousarray(c.A[:, rows].real),
                np.stack([j.X_PF[:3, :3] for j, _ in rods]), np.array([i0 for _, i0 in rods]))
            if len(cache) > 16:
                cache.clear()
            hit = cache[id(c)] = (c, val)
        return hit[1]

    def q(self, sol, q_rack=0.0):
        """(N, nq) plant positions for a MinimalSweep (rack at ``q_rack``)."""
        p, R = sol.p.real, sol.R.real
        N = len(p)
        c = sol.closure
        q = np.zeros((N, self.nq))
        hp = self.model.spec.hardpoints
        origin = c.origin.real
        rods = self._rods(c)
        if rods is not None:
            # all SS rods at once; the rack (locked at 0) is world-aligned, so
            # X_PF is X_WF for a rod on it too
            C, A, R_WF, cols = rods
            u = (R.reshape(-1, 3) @ C).reshape(N, 3, -1) + p[:, :, None] - A   # (N, 3, k)
            uF = (u.transpose(2, 0, 1) @ R_WF).transpose(1, 0, 2)            # (N, k, 3)
            q[:, cols] = np.arctan2(-uF[:, :, 1], uF[:, :, 2])
            q[:, cols + 1] = np.arcsin(_clip1(uF[:, :, 0] / np.sqrt(np.einsum(
                "nik,nik->nk", u, u))))
        for j, i0 in self.joints:
            if j.kind == "rpy_floating":
                q[:, i0], q[:, i0 + 1], q[:, i0 + 2] = rpy_from_rotation(R)
                q[:, i0 + 3:i0 + 6] = p - j.X_PF[:3, 3]
            elif j.kind == "prismatic" and j.child == "steering_rack":
                q[:, i0] = q_rack
            elif j.kind == "universal" and j.child in c.rods:
                pass                                                 # above
            elif j.kind == "revolute" and j.parent == "ground":      # RS arm
                link = next(l for l in self.model.spec.links if l.name == j.child)
                G = (R @ (hp[link.guided[0]] - origin)) + p
                a = (G - j.X_PF[:3, 3]) @ j.X_PF[:3, :3]
                q[:, i0] = np.arctan2(-a[:, 1], a[:, 2])
            elif j.kind == "universal":                              # SC top mount
                self._strut(j, i0, q, p, R)
        return q

    def _strut(self, j, i0, q, p, R):
        top = self.top
        rev = next(x for x, _ in self.joints if x.kind == "revolute" and x.parent == j.child)
        pri = next(x for x, _ in self.joints if x.kind == "prismatic" and x.child == top.guided)
        i_rev = next(i for x, i in self.joints if x is rev)
        i_pri = next(i for x, i in self.joints if x is pri)
        R_WF = j.X_PF[:3, :3]
        X_CM = pri.X_CM
        R_WM = R @ X_CM[:3, :3]
        u = R_WM[:, :, 2] @ R_WF                      # strut axis in F
        a = np.arctan2(-u[:, 1], u[:, 2])
        b = np.arcsin(_clip1(u[:, 0]))
        q[:, i0], q[:, i0 + 1] = a, b
        ca, sa, cb, sb = np.cos(a), np.sin(a), np.cos(b), np.sin(b)
        R_FS = _rx_ry(sa, ca, sb, cb)
        R_SM = np.einsum("nji,jk,nkl->nil", R_FS, R_WF.T, R_WM)   # = Rz(gamma)
        q[:, i_rev] = np.arctan2(R_SM[:, 1, 0], R_SM[:, 0, 0])
        p_M = p + R @ X_CM[:3, 3]
        q[:, i_pri] = _dot(p_M - j.X_PF[:3, 3], R_WM[:, :, 2])


_PLANT_MAPS = {}


def _plant_map(model):
    key = id(model)
    pm = _PLANT_MAPS.get(key)
    if pm is None or pm.model is not model:
        pm = _PLANT_MAPS[key] = _PlantMap(model)
    return pm


def design_pose(model, options):
    """The plant's assembled design pose (DOF checked) as (p, R, q0) of the
    guided body."""
    from drake_susp.kinematics.assembly import AssembleModel
    q0, report = AssembleModel(model, options)
    hit = _DESIGN_POSES.get(id(model))
    if hit is None or hit[0] is not model or not (hit[1] == q0).all():
        plant, ctx = model.plant, model.CreateContext()
        plant.SetPositions(ctx, q0)
        X = plant.EvalBodyPoseInWorld(ctx, plant.GetBodyByName(model.guided)).GetAsMatrix4()
        if len(_DESIGN_POSES) > 64:
            _DESIGN_POSES.clear()
        hit = _DESIGN_POSES[id(model)] = (model, q0.copy(), X[:3, 3].copy(), X[:3, :3].copy())
    return hit[2].copy(), hit[3].copy(), q0, report


#: model id -> (model, assembled q, its guided-body pose): the pose of the
#: plant's assembled q, recomputed whenever the assembly gives another q
_DESIGN_POSES = {}


def check_with_plant(model, q, flagged, every=DRAKE_CHECK_EVERY):
    """Closure residual [m] recomputed by the plant at the sample points
    (first, last, every ``every``-th, flagged).  Returns {index: residual}."""
    idx = sorted(set(range(0, len(q), every)) | {len(q) - 1} | set(np.flatnonzero(flagged).tolist()))
    res = _plant_closure(model).closure_residuals(q[idx])
    return dict(zip(map(int, idx), res.tolist()))


_CLOSURES = {}


def _plant_closure(model):
    c = _CLOSURES.get(id(model))
    if c is None or c[0] is not model:
        from drake_susp.kinematics.assembly import MakeClosure
        c = _CLOSURES[id(model)] = (model, MakeClosure(model))
    return c[1]


_PROBLEMS = {}


def _problem(model, mode):
    key = (id(model), mode)
    c = _PROBLEMS.get(key)
    if c is None or c[0] is not model:
        c = _PROBLEMS[key] = (model, MinimalClosure(model.spec, mode))
    return c[1]


def batched_applies(model, mode, heave=0.0):
    """Whether the batched solver handles this model and mode: builder-route
    models, modes in BATCHED_MODES at the design ride height, springs on
    the guided body or on SS rods."""
    if model.route != "builder" or mode not in BATCHED_MODES or heave:
        return False
    spec = model.spec
    links = {l.name for l in spec.links if l.type in ("SS", "RS")}
    return all(f.type == "torsional_spring" or f.body == spec.guided.name or f.body in links
               for f in spec.force_elements)


def RunBatchedSweep(model, values, mode="parallel", options=None, poses=True):
    """A kinematic sweep by the batched minimal solver, in the form of
    :func:`~drake_susp.kinematics.sweep.RunKinematicSweep`.

    Raises UsageError for a mode it does not handle, AssemblyError where a
    point does not converge or the plant's recomputed residual disagrees
    (the caller falls back to the plant route for the explanation)."""
    from drake_susp.kinematics.sweep import KinematicSweepResult, _PARAMETER, _Probe
    options = options or SolveOptions()
    if mode not in BATCHED_MODES:
        raise UsageError(f"the batched solver does not handle mode '{mode}'")
    p0, R0, q0, report = design_pose(model, options)      # the plant checks the DOF
    closure = _problem(model, mode)
    values = np.asarray(values, float)
    if not np.isfinite(values).all():
        raise ValueError("sweep values must be finite numbers")
    s = np.concatenate([[0.0], values])
    sol = SolveMinimalSweep(closure, s, p0, R0, options.tolerance)
    flagged = ~sol.converged | (sol.rcond < options.singular_rcond)
    if flagged[1:].any():
        i = int(np.flatnonzero(flagged)[0])
        raise AssemblyError(f"batched solve did not converge at parameter {s[i]:g}",
                            travel=s[i])
    cols = minimal_columns(sol, s)
    scale = _DEG if mode == "roll" else 1e3
    parameter = _PARAMETER.get(mode, "travel_mm")
    columns = {parameter: values * scale}
    columns.update({k: v[1:] for k, v in cols.items() if k not in columns})
    columns["residual_m"] = sol.residual[1:]
    q = _plant_map(model).q(sol)[1:]
    checked = check_with_plant(model, q, flagged[1:])
    worst = max(checked.values())
    if worst > 1e3 * options.tolerance:
        raise AssemblyError(f"the plant's residual {worst:.3g} m at a batched point "
                            "disagrees with the minimal closure", residual=worst)
    body_poses = _Probe.body_poses(SimpleNamespace(model=model), q) if poses else {}
    return KinematicSweepResult(model.spec.name, mode, parameter, columns, q, body_poses,
                                float(np.max(sol.residual[1:])), report,
                                np.full(len(values), sol.iterations),
                                template=model.spec.template, solver="batched",
                                plant_residuals_m=checked)
