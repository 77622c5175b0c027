"""Velocity and acceleration analysis along a prescribed travel history.

Given z(t), z'(t), z''(t) the position problem is solved at every sample
(Newton, continuation), then the velocity problem J v = [0; z' g; 0] and the
acceleration problem J v' = [-b_c; z'' g - b_d; 0], where J is the
loop-closure Jacobian and b the bias accelerations (J' v) from the plant.
Point velocities are J_p v and accelerations J_p v' + b_p (Lamat 2.2), the
guided body's angular velocity and acceleration follow from three of its
points (Lamat 2.3).  World frame, ISO 8855 axes, SI units.
"""

from dataclasses import dataclass

import numpy as np
from pydrake.multibody.tree import JacobianWrtVariable

from drake_susp.core.linalg import lu_solve
from drake_susp.kinematics.closure import AXIS_POINTS, axes_rate
from drake_susp.kinematics.continuation import March
from drake_susp.kinematics.position import SolveOptions
from drake_susp.kinematics.travel import MakeTravelProblem
from drake_susp.core.errors import UsageError

__all__ = ["MotionResult", "RunMotionAnalysis", "sinusoidal_travel"]


@dataclass(frozen=True)
class MotionResult:
    """Velocities and accelerations along a travel history.

    ``t_s`` (N,) [s]; ``travel_m``, ``travel_rate_mps``, ``travel_accel_mps2``
    (N,); ``point_names`` list of 'body/point' labels; ``p_m``, ``v_mps``,
    ``a_mps2`` (N, K, 3) world position, velocity and acceleration of each
    point; ``omega_radps``, ``alpha_radps2`` (N, 3) angular velocity and
    acceleration of the guided body in world; ``q``, ``v``, ``vdot`` plant
    states; ``max_residual_m`` largest loop-closure residual."""
    t_s: np.ndarray
    travel_m: np.ndarray
    travel_rate_mps: np.ndarray
    travel_accel_mps2: np.ndarray
    point_names: list
    p_m: np.ndarray
    v_mps: np.ndarray
    a_mps2: np.ndarray
    omega_radps: np.ndarray
    alpha_radps2: np.ndarray
    q: np.ndarray
    v: np.ndarray
    vdot: np.ndarray
    max_residual_m: float

    @property
    def columns(self):
        """The result as a table: column name -> (N,) array, units in the
        names: ``t_s``, ``travel_mm``, ``travel_rate_mps``,
        ``travel_accel_mps2``; per point ``<body>__<point>_v{x,y,z}_mps``
        and ``_a{x,y,z}_mps2`` (world axes); ``omega_{x,y,z}_radps`` and
        ``alpha_{x,y,z}_radps2`` of the guided body."""
        cols = {"t_s": self.t_s, "travel_mm": self.travel_m * 1e3,
                "travel_rate_mps": self.travel_rate_mps,
                "travel_accel_mps2": self.travel_accel_mps2}
        for k, name in enumerate(self.point_names):
            label = name.replace("/", "__")
            for j, ax in enumerate("xyz"):
                cols[f"{label}_v{ax}_mps"] = self.v_mps[:, k, j]
            for j, ax in enumerate("xyz"):
                cols[f"{label}_a{ax}_mps2"] = self.a_mps2[:, k, j]
        for j, ax in enumerate("xyz"):
            cols[f"omega_{ax}_radps"] = self.omega_radps[:, j]
        for j, ax in enumerate("xyz"):
            cols[f"alpha_{ax}_radps2"] = self.alpha_radps2[:, j]
        return cols

    def point(self, label):
        """(p, v, a) arrays (N, 3) of point 'body/point'."""
        i = self.point_names.index(label)
        return self.p_m[:, i], self.v_mps[:, i], self.a_mps2[:, i]


def sinusoidal_travel(t, amplitude, omega):
    """z = A sin(omega t) and its first two derivatives.  ``amplitude`` [m],
    ``omega`` [rad/s] (Fallah's input is 80 mm at 5 rad/s)."""
    t = np.asarray(t, float)
    return (amplitude * np.sin(omega * t), amplitude * omega * np.cos(omega * t),
            -amplitude * omega ** 2 * np.sin(omega * t))


def RunMotionAnalysis(model, t, z, zd, zdd, mode="parallel", options=SolveOptions(),
                      points=True):
    """Velocity and acceleration analysis of ``model`` (SuspensionModel)
    along the travel history z(t) [m] with rates zd [m/s] and zdd [m/s^2].
    For a rigid axle ``mode`` sets how the two wheels follow z (parallel,
    opposite, single).  With ``points=False`` only the plant states q, v,
    vdot are computed (no named points, no angular rates: ``point_names``
    is empty and those arrays are empty).  Returns a :class:`MotionResult`."""
    if mode not in ("parallel", "opposite", "single"):
        raise UsageError(f"motion analysis takes wheel travel; mode '{mode}' is not one of "
                         "parallel, opposite, single")
    t, z, zd, zdd = (np.asarray(a, float) for a in (t, z, zd, zdd))
    if not all(np.all(np.isfinite(a)) for a in (t, z, zd, zdd)):
        raise UsageError("the travel history contains non-finite values")
    tp = MakeTravelProblem(model, mode, options)
    closure, drivers, gains = tp.closure, tp.drivers, tp.gains
    kin = closure.kin
    labels = []
    if points:
        kin.points(model.guided, oriented=True)
        for body, pts in model.body_points.items():
            if body == "ground":
                continue
            for name, p_B in pts.items():
                kin.points(body).add(name, p_B)
                labels.append((body, name))
    nc, nd = closure.n_constraints, len(drivers)
    samples = March(closure, tp.q0, z, tp.targets_of, tp.dtargets, options, tp.describe,
                    capture=lambda pt: pt)
    plant, ctx = model.plant, closure.context            # this analysis's own context
    world = plant.world_frame()
    g = model.guided
    cols = [kin.gid(b, n) for b, n in labels]
    axes = [kin.gid(g, n) for n in AXIS_POINTS] if points else None
    driver_cols = [kin.gid(d.body, d.point) for d in drivers]
    N, K = len(samples), len(labels)
    out = {k: np.empty((N, K, 3)) for k in ("p", "v", "a")}
    omega, alpha = (np.empty((N, 3)), np.empty((N, 3))) if points else (np.empty((0, 3)),) * 2
    qs, vs, vds = (np.empty((N, plant.num_positions())), np.empty((N, plant.num_velocities())),
                   np.empty((N, plant.num_velocities())))
    residual = 0.0
    for n, s in enumerate(samples):
        plant.SetPositions(ctx, s.q)
        if points:
            kin.update()
        rhs = np.zeros(closure.n_rows)
        rhs[nc:nc + nd] = gains * zd[n]
        v = lu_solve(s.lu, rhs)
        plant.SetVelocities(ctx, v)
        bias = np.hstack([plant.CalcBiasTranslationalAcceleration(
            ctx, JacobianWrtVariable.kV, ps.frame, ps.P, world, world) for ps in kin.sets.values()])
        rhs_a = np.zeros(closure.n_rows)
        rhs_a[:nc] = -closure.closure_rows(bias)
        rhs_a[nc:nc + nd] = gains * zdd[n] - bias[2, driver_cols]
        vdot = lu_solve(s.lu, rhs_a)
        qs[n], vs[n], vds[n] = s.q, v, vdot
        residual = max(residual, float(np.max(np.abs(s.r[:nc]))))
        if not points:
            continue
        P = kin.P
        V = (kin.J @ v).reshape(-1, 3)
        A = (kin.J @ vdot).reshape(-1, 3) + bias.T
        out["p"][n], out["v"][n], out["a"][n] = P[:, cols].T, V[cols], A[cols]
        R = P[:, axes[1:]] - P[:, [axes[0]]]
        w = axes_rate(R, [V[i] for i in axes])
        omega[n] = w
        centripetal = [np.zeros(3)] + [np.cross(w, np.cross(w, R[:, k])) for k in range(3)]
        alpha[n] = axes_rate(R, [A[i] - c for i, c in zip(axes, centripetal)])
    return MotionResult(t, z, zd, zdd, [f"{b}/{n}" for b, n in labels], out["p"],
                        out["v"], out["a"], omega, alpha, qs, vs, vds, residual)
