"""The five-link seed's own position solver, as a reference and a baseline.

S. E. Lamat, "Studies and Simulation of Five Link Suspension Systems"
(UTP, 2010), section 2.1 (the seed paper of the project brief):
for a prescribed height z_N of the wheel-carrier frame origin N, find the
carrier's x_N, y_N and angles (alpha yaw, beta pitch, gamma roll) by
minimising an objective F0 built from the rod-length constraints (eq. 5)

    |A_i - B_i|^2 = l_i^2,   B_i = R B_i' + N,   i = 1..5,
    R = R_x(gamma) R_z(alpha) R_y(beta).

Two corrections to the extracted seed text, documented here:

* The printed F0 is garbled: it reads sum_i |A_i - B_i|^2, the plain sum
  of squared rod lengths, which neither vanishes at nor is minimised by a
  closed pose (it pulls the carrier towards the chassis points), and l_i
  does not appear in it.  Following eq. (5), the objective used is the sum
  of squared constraint violations
      F0(alpha, beta, gamma, x_N, y_N) = sum_i [ |A_i - B_i|^2 - l_i^2 ]^2,
  which is zero exactly at a closed pose.
* The printed expansion of R has two sign slips (elements (2,3) and (3,1)
  carry '+' where the product R_x R_z R_y gives '-'); R is composed here
  from the basic rotations, as the text defines it.

The carrier frame Nx'y'z' is the guided body's frame of the data file: its
origin N is ``spec.guided.origin`` (the wheel centre for five_link) and it is
world-aligned at the design pose, so B_i' = B_i(design) - N(design).  A
steerable rod's chassis point is held (rack locked), as in the Drake sweep.

Solver: ``scipy.optimize.minimize`` (BFGS, the default for an unconstrained
problem) with the analytic gradient of F0, warm-started from the previous
point's solution (the seed starts from the synthesis pose at the same z_N;
in a sweep the previous point is the nearest known pose).  Pure numpy/scipy,
independent of Drake, so it doubles as an independent route to the wheel
centre path and the camber/toe of the Drake sweep.
"""

from dataclasses import dataclass

from math import cos, sin

import numpy as np
from scipy.optimize import minimize

__all__ = ["LamatSweep", "lamat_f0_sweep", "lamat_rods", "rotation"]

#: BFGS gradient tolerance (max |dF0/dx|).  Near the solution |grad F0| ~ 4 l |B_i|
#: |d_i - l_i|; 1e-14 stops at rod-length errors of ~1e-13 m (see README.md).
GTOL = 1e-14


@dataclass
class LamatSweep:
    """Result of :func:`lamat_f0_sweep` (N points, world = chassis, SI, ISO).

    ``z_N`` (N,) prescribed heights [m]; ``x`` (N, 5) solutions
    (alpha, beta, gamma [rad], x_N, y_N [m]); ``X_WC`` (N, 4, 4) carrier
    poses; ``wheel_center`` (N, 3) [m]; ``spin_axis`` (N, 3) unit, outboard;
    ``rod_error`` (N, 5) d_i - l_i [m]; ``max_closure_error_m``
    max |d_i - l_i| over the sweep; ``iterations``, ``evaluations`` (N,)
    BFGS iterations and F0 evaluations per point; ``success`` (N,) the
    optimiser's convergence flag; ``rod_names``."""
    z_N: np.ndarray
    x: np.ndarray
    X_WC: np.ndarray
    wheel_center: np.ndarray
    spin_axis: np.ndarray
    rod_error: np.ndarray
    max_closure_error_m: float
    iterations: np.ndarray
    evaluations: np.ndarray
    success: np.ndarray
    rod_names: tuple


def _rx(t):
    c, s = np.cos(t), np.sin(t)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def _ry(t):
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def _rz(t):
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rotation(alpha, beta, gamma):
    """R = R_x(gamma) R_z(alpha) R_y(beta) (the seed's R_beta_alpha_gamma)."""
    return _rx(gamma) @ _rz(alpha) @ _ry(beta)


def lamat_rods(spec):
    """(names, A (5, 3) chassis points, Bp (5, 3) carrier points in the
    carrier frame, l (5,) rod lengths) of a five-rod (5 x SS) corner."""
    if spec.template != "independent" or len(spec.guided.wheels) != 1:
        raise ValueError(f"'{spec.name}': the seed's method is for one wheel carrier")
    if len(spec.links) != 5 or any(link.type != "SS" for link in spec.links):
        raise ValueError(f"'{spec.name}': the seed's method needs five SS rods, got "
                         f"{[link.type for link in spec.links]}")
    hp = spec.hardpoints
    N0 = np.asarray(spec.guided.origin, float)
    A = np.array([hp[link.chassis[0]] for link in spec.links], float)
    B0 = np.array([hp[link.guided[0]] for link in spec.links], float)
    l = np.linalg.norm(B0 - A, axis=1)
    return tuple(link.name for link in spec.links), A, B0 - N0, l


def _objective(A, Bp, l2):
    """F0(x; z_N) and its analytic gradient, x = (alpha, beta, gamma, x_N, y_N)."""
    BpT = np.ascontiguousarray(Bp.T)                          # 3 x 5

    def f(x, zN):
        alpha, beta, gamma, xN, yN = x
        ca, sa, cb, sb, cg, sg = cos(alpha), sin(alpha), cos(beta), sin(beta), \
            cos(gamma), sin(gamma)
        Rx = np.array([[1.0, 0.0, 0.0], [0.0, cg, -sg], [0.0, sg, cg]])
        Rz = np.array([[ca, -sa, 0.0], [sa, ca, 0.0], [0.0, 0.0, 1.0]])
        Ry = np.array([[cb, 0.0, sb], [0.0, 1.0, 0.0], [-sb, 0.0, cb]])
        dRx = np.array([[0.0, 0.0, 0.0], [0.0, -sg, -cg], [0.0, cg, -sg]])
        dRz = np.array([[-sa, -ca, 0.0], [ca, -sa, 0.0], [0.0, 0.0, 0.0]])
        dRy = np.array([[-sb, 0.0, cb], [0.0, 0.0, 0.0], [-cb, 0.0, -sb]])
        RzRy = Rz @ Ry
        RxRz = Rx @ Rz
        D = (Rx @ RzRy) @ BpT                                  # 3 x 5: R B_i'
        D[0] += xN - A[:, 0]
        D[1] += yN - A[:, 1]
        D[2] += zN - A[:, 2]                                   # B_i - A_i
        e = (D * D).sum(axis=0) - l2                           # constraint violations
        # de_i/dx_k = 2 D_i . (dR/dx_k B_i'), de_i/dx_N = 2 D_ix, de_i/dy_N = 2 D_iy
        dB = np.stack([(Rx @ dRz @ Ry) @ BpT, (RxRz @ dRy) @ BpT, (dRx @ RzRy) @ BpT])
        g = np.empty(5)
        g[:3] = (dB * D).sum(axis=1) @ e
        g[3] = D[0] @ e
        g[4] = D[1] @ e
        return e @ e, 4.0 * g
    return f


def lamat_f0_sweep(spec, z_values, gtol=GTOL, x0=None, maxiter=2000):
    """Solve the carrier pose at every prescribed z_N in ``z_values`` [m]
    (world z of the carrier-frame origin N = ``spec.guided.origin``; for
    five_link N is the wheel centre, so z_values = W_z(design) + travel).

    Points are solved in the given order, each warm-started from the
    previous solution (the first from ``x0``, default the design pose:
    zero angles, x_N, y_N of the design).  Returns a :class:`LamatSweep`."""
    names, A, Bp, l = lamat_rods(spec)
    f = _objective(A, Bp, l * l)
    N0 = np.asarray(spec.guided.origin, float)
    w = spec.guided.wheels[0]
    c_W = np.asarray(w.center, float) - N0
    a_C = np.asarray(w.spin_axis, float)
    z = np.asarray(z_values, float).ravel()
    n = len(z)
    x = np.array([0.0, 0.0, 0.0, N0[0], N0[1]]) if x0 is None else np.asarray(x0, float)
    xs = np.empty((n, 5))
    its = np.empty(n, int)
    nfev = np.empty(n, int)
    ok = np.empty(n, bool)
    for k, zN in enumerate(z):
        res = minimize(f, x, args=(zN,), jac=True, method="BFGS",
                       options={"gtol": gtol, "maxiter": maxiter})
        x = res.x
        xs[k], its[k], nfev[k], ok[k] = x, res.nit, res.nfev, res.success
    X = np.tile(np.eye(4), (n, 1, 1))
    for k in range(n):
        X[k, :3, :3] = rotation(*xs[k, :3])
        X[k, :3, 3] = (xs[k, 3], xs[k, 4], z[k])
    R, p = X[:, :3, :3], X[:, :3, 3]
    B = np.einsum("nij,kj->nki", R, Bp) + p[:, None, :]
    err = np.linalg.norm(B - A, axis=2) - l
    return LamatSweep(z_N=z, x=xs, X_WC=X,
                      wheel_center=np.einsum("nij,j->ni", R, c_W) + p,
                      spin_axis=np.einsum("nij,j->ni", R, a_C),
                      rod_error=err, max_closure_error_m=float(np.max(np.abs(err))),
                      iterations=its, evaluations=nfev, success=ok, rod_names=names)
