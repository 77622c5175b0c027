"""Continuation of the position problem along a sweep parameter.

From the assembled design pose (parameter 0), march outward in each
direction with a second-order predictor (tangent plus its change) and a
Newton corrector; subdivide a step that fails; explain a failure with a
least-squares fit (which link misses, by how much, at which parameter).
"""

from dataclasses import dataclass

import numpy as np
from drake_susp.core.linalg import lu_factor, lu_rcond, lu_solve

from drake_susp.core.errors import AssemblyError, SingularConfigurationError, UsageError
from drake_susp.kinematics.position import LeastSquaresPose, SolveOptions, SolvePose

__all__ = ["PosePoint", "March"]

#: How many times a failing step is halved before the failure is explained.
_MAX_HALVINGS = 8


@dataclass
class PosePoint:
    """A converged pose: parameter value, q, residual vector r (closure rows
    in m), Jacobian J (w.r.t. v) and its LU factors, tangent dv/dparam,
    Newton iterations, reciprocal condition number of J (1-norm estimate)."""
    param: float
    q: np.ndarray
    r: np.ndarray
    J: np.ndarray
    tangent: np.ndarray
    iterations: int
    rcond: float
    lu: tuple = None


def March(closure, q0, params, targets_of, dtargets, options=SolveOptions(),
          describe=lambda p: f"{p:g}", progress=None, capture=None):
    """Solve the pose at every value of ``params`` (any order), starting
    from the consistent pose ``q0`` at parameter 0.

    ``targets_of(p)`` gives the driver targets; ``dtargets`` their constant
    derivative with respect to p (appended with zeros for the locks by the
    caller).  ``capture(point)``, if given, is called while the closure's
    point kinematics hold that converged pose; its return value replaces
    the PosePoint in the output.  Returns a list in the order of
    ``params``."""
    params = np.asarray(params, float)
    if not np.all(np.isfinite(params)):
        raise UsageError("sweep values must be finite numbers")
    order = np.argsort(params)
    pos = [i for i in order if params[i] >= 0]
    neg = [i for i in order[::-1] if params[i] < 0]
    out = [None] * len(params)
    q, r, J, it = SolvePose(closure, q0, targets_of(0.0), options)
    start = _point(closure, 0.0, q, r, J, it, dtargets)
    if start.rcond < options.singular_rcond:
        _explain_failure(closure, start, 0.0, targets_of, describe)
    done = 0
    for branch in (pos, neg):
        prev, point = None, start
        for i in branch:
            prev, point = _advance(closure, prev, point, params[i], targets_of, dtargets,
                                   options, describe)
            if point is start:
                closure.set_positions(point.q)
                closure.kin.update()
            out[i] = capture(point) if capture is not None else point
            done += 1
            if progress is not None:
                progress(done, len(params))
    return out


def _point(closure, p, q, r, J, it, dtargets):
    try:
        lu = lu_factor(J)
    except np.linalg.LinAlgError:
        raise SingularConfigurationError("singular", residual=0.0) from None
    rcond = lu_rcond(lu, J)
    tangent = lu_solve(lu, dtargets)
    return PosePoint(p, q, r, J, tangent, it, rcond, lu)


def _advance(closure, prev, point, p_target, targets_of, dtargets, options, describe):
    """Step from ``point`` to ``p_target``; halve the step on failure and
    grow it back after a success."""
    h_full = p_target - point.param
    h = h_full
    while point.param != p_target:
        if abs(h) < abs(h_full) * 2.0 ** -_MAX_HALVINGS:
            _explain_failure(closure, point, p_target, targets_of, describe)
        remaining = p_target - point.param
        h = remaining if abs(h) >= abs(remaining) else h
        p = p_target if h == remaining else point.param + h
        dv = point.tangent * h
        # second-order predictor only from a step comparable to this one: two
        # (nearly) coinciding samples, e.g. the repeated travels of a sine, give a
        # roundoff "curvature" that can throw the guess onto another branch
        if prev is not None and abs(point.param - prev.param) > 1e-3 * abs(h):
            curv = (point.tangent - prev.tangent) / (point.param - prev.param)
            dv = dv + 0.5 * curv * h * h
        q_guess = closure.step(point.q, dv)
        try:
            q, r, J, it = SolvePose(closure, q_guess, targets_of(p), options, point.lu)
            new = _point(closure, p, q, r, J, it, dtargets)
            if new.rcond < options.singular_rcond:
                raise SingularConfigurationError("singular", residual=0.0)
        except AssemblyError:
            h *= 0.5
            continue
        prev, point = point, new
        h *= 2.0
    return prev, point


def _explain_failure(closure, point, p_target, targets_of, describe):
    """Raise the AssemblyError (or SingularConfigurationError) that says
    which link fails, at which parameter and by how much: the closure miss
    of the least-squares pose at the requested ``p_target``."""
    try:
        q, r = LeastSquaresPose(closure, point.q, targets_of(p_target))
    except SingularConfigurationError as exc:
        raise SingularConfigurationError(
            f"{exc} on the way to {describe(p_target)} (reachable up to "
            f"{describe(point.param)})", travel=point.param, residual=None) from None
    nc = closure.n_constraints
    links = closure.link_residuals(r)
    worst = max(links, key=links.get) if links else None
    miss = links.get(worst, 0.0)
    closure.set_positions(point.q)
    _, J = closure.evaluate()
    U, s, Vt = np.linalg.svd(J)
    if miss < 1e-9 or s[-1] / s[0] < 1e-8:
        weights = np.abs(U[:nc, -1])
        rows = [closure.link_of_row[i] for i in np.argsort(weights)[::-1][:6]]
        involved = list(dict.fromkeys(rows))[:2]
        raise SingularConfigurationError(
            f"the mechanism turns singular near {describe(point.param)} on the way to "
            f"{describe(p_target)} (links {', '.join(repr(n) for n in involved)}; "
            f"reciprocal condition {s[-1] / s[0]:.2e})",
            link=involved[0] if involved else None, travel=point.param, residual=miss)
    raise AssemblyError(
        f"cannot assemble at {describe(p_target)}: link '{worst}' misses its guided-body "
        f"point by {miss * 1e3:.3f} mm (reachable up to {describe(point.param)})",
        link=worst, travel=p_target, residual=miss)
