"""The position problem: Newton iteration on the loop-closure residuals.

Steps are taken in generalized velocities (dq = N(q) dv), so the solver works
on any plant, with rpy or quaternion floating joints alike.
"""

from dataclasses import dataclass

import numpy as np

from drake_susp.core.linalg import lu_solve
from drake_susp.core.errors import AssemblyError, SingularConfigurationError

__all__ = ["SolveOptions", "AssemblyReport", "AssembleDesign", "SolvePose",
           "LeastSquaresPose", "CountMobility"]


@dataclass(frozen=True)
class SolveOptions:
    """Newton settings.  ``tolerance`` [m or rad] on the max residual;
    ``singular_rcond``: reciprocal condition number below which J is
    declared singular; ``design_tolerance`` [m]: largest closure residual
    of the hardpoints as given that assembly may correct (rounded design
    data close to ~0.01 mm; more is a data error)."""
    tolerance: float = 1e-12
    max_iterations: int = 12
    singular_rcond: float = 1e-10
    design_tolerance: float = 5e-4


@dataclass(frozen=True)
class AssemblyReport:
    """Result of assembling the design pose.

    ``design_residual_m``: largest closure residual of the hardpoints as
    given; ``residual_m``: after assembly; ``mobility``: n_v - rank(J_c) - locked inputs;
    ``link_residuals_m``: per link, as given."""
    design_residual_m: float
    residual_m: float
    link_residuals_m: dict
    mobility: int
    constraint_rank: int
    iterations: int


def CountMobility(J_c, n_locked=0, rtol=1e-9):
    """Degrees of freedom from the rank of the constraint Jacobian J_c."""
    s = np.linalg.svd(J_c, compute_uv=False)
    rank = int(np.sum(s > rtol * s[0])) if s.size else 0
    return J_c.shape[1] - rank - n_locked, rank


def AssembleDesign(closure, q0, n_locked, options=SolveOptions()):
    """Minimum-norm Gauss-Newton from the design guess ``q0`` to the nearest
    consistent pose.  Driver rows for locked inputs (the steering rack) are
    held; travel drivers are free.  Returns (q, AssemblyReport)."""
    nc = closure.n_constraints
    lock_rows = [nc + i for i, d in enumerate(closure.drivers) if d.kind == "joint"]
    rows = list(range(nc)) + lock_rows
    closure.set_positions(q0)
    r, J = closure.evaluate()
    targets = r[lock_rows].copy()
    design = float(np.max(np.abs(r[:nc]))) if nc else 0.0
    link_res = closure.link_residuals(r)
    if design > options.design_tolerance:
        worst = max(link_res, key=link_res.get)
        raise AssemblyError(f"design geometry cannot assemble: link '{worst}' misses its "
                            f"guided-body point by {link_res[worst] * 1e3:.4g} mm at the "
                            f"design pose (tolerance {options.design_tolerance * 1e3:g} mm)",
                            link=worst, travel=0.0, residual=link_res[worst])
    q = q0.copy()
    for it in range(1, 50):
        e = np.concatenate([r[:nc], r[lock_rows] - targets])
        if np.max(np.abs(e), initial=0.0) < options.tolerance:
            break
        dv = np.linalg.lstsq(J[rows], -e, rcond=None)[0]
        q = closure.step(q, dv)
        closure.set_positions(q)
        r, J = closure.evaluate()
    final = float(np.max(np.abs(r[:nc]))) if nc else 0.0
    if final > 1e3 * options.tolerance:
        worst = max(link_res, key=link_res.get)
        raise AssemblyError(f"design geometry cannot assemble: link '{worst}' misses its "
                            f"guided-body point by {link_res[worst] * 1e3:.3f} mm and "
                            f"Gauss-Newton stalls at {final * 1e3:.3g} mm",
                            link=worst, travel=0.0, residual=final)
    mobility, rank = CountMobility(J[:nc], n_locked)
    return q, AssemblyReport(design, final, link_res, mobility, rank, it)


def SolvePose(closure, q_guess, targets, options=SolveOptions(), lu=None):
    """Newton on [r_c; drivers - targets] = 0 from ``q_guess``.

    With ``lu`` (an LU factorisation of the Jacobian at a nearby pose, as
    from scipy.linalg.lu_factor) the first step is a chord step that needs
    no Jacobian at the guess.  Returns (q, r, J, iterations) with r the
    residual at q (closure rows in m) and J the Jacobian there.  Raises
    AssemblyError when Newton does not converge and
    SingularConfigurationError when J loses rank."""
    q = q_guess
    closure.set_positions(q)
    nc = closure.n_constraints
    last = np.inf
    for it in range(options.max_iterations + 1):
        chord = it == 0 and lu is not None
        r, J = closure.evaluate(jacobians=not chord)
        r[nc:] -= targets
        err = np.abs(r).max()
        if err < options.tolerance and not chord:
            return q, r, J, it
        if not np.isfinite(err) or (it > 3 and err > 0.5 * last) or it == options.max_iterations:
            raise AssemblyError(f"Newton did not converge (residual {err:.3g})",
                                residual=err)
        last = err
        try:
            dv = lu_solve(lu, -r) if chord else np.linalg.solve(J, -r)
        except np.linalg.LinAlgError:
            raise SingularConfigurationError("constraint Jacobian is singular",
                                             residual=err) from None
        q = closure.step(q, dv)
        closure.set_positions(q)


def LeastSquaresPose(closure, q_guess, targets, iterations=200, driver_weight=1e3):
    """Least squares of |r_c|^2 + w^2 |drivers - targets|^2 by
    ``scipy.optimize.least_squares`` (MINPACK Levenberg-Marquardt; 'trf'
    if there are fewer rows than velocities): with the targets (nearly)
    enforced, how far the loop closures miss.  Used to explain a failure
    (which link misses, by how much).  The unknown is the velocity-space
    displacement x from ``q_guess`` (q = closure.step(q_guess, x)), with the
    closure Jacobian w.r.t. v as its Jacobian.  Returns (q, r) with r =
    [closure residuals [m]; weighted driver errors]."""
    from scipy.optimize import least_squares

    q0 = np.array(q_guess, float)
    nc = closure.n_constraints
    w = np.ones(closure.n_rows)
    w[nc:] = driver_weight
    last = {}

    def evaluate(x):
        if last.get("x") is None or not np.array_equal(last["x"], x):
            q = closure.step(q0, x) if np.any(x) else q0
            closure.set_positions(q)
            r, J = closure.evaluate()
            r[nc:] -= targets
            last.update(x=x.copy(), q=q, r=r * w, J=J * w[:, None])
        return last

    nv = closure.nv
    method = "lm" if closure.n_rows >= nv else "trf"
    sol = least_squares(lambda x: evaluate(x)["r"], np.zeros(nv), jac=lambda x: evaluate(x)["J"],
                        method=method, max_nfev=iterations * (nv + 1), xtol=1e-10, ftol=1e-10,
                        gtol=1e-10)
    best = evaluate(sol.x)
    closure.set_positions(best["q"])
    return best["q"], best["r"]
