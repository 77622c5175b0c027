"""Dense factor-and-solve for the small square Newton systems (6 x 6 to
about 20 x 20), on ``numpy.linalg``.

A "factorisation" is the explicit inverse: a sweep point factors once and
solves one to three times, and for these sizes ``inv`` plus a mat-vec is as
fast as LAPACK's dgetrf/dgetrs called directly, while the scipy wrappers
cost 3-20x more per call (measured for issue 6: ``lu_factor`` 12.5 us vs
``dgetrf`` 3.7 us, ``lu_solve`` 13.5 us vs ``dgetrs`` 0.6 us on the 17 x 17
five-link Jacobian).  Staying on numpy also keeps ``scipy.linalg`` (about
0.17 s of imports) off the start-up of ``drake-susp kinematics``
(benchmarks/startup.py).  The condition number is the exact 1-norm one,
which LAPACK's dgecon only estimates.  Newton iterations correct the
round-off of a solve with the inverse, so closures still converge to
1e-13 m."""

import numpy as np

__all__ = ["lu_factor", "lu_solve", "lu_rcond"]


def lu_factor(J):
    """Factors of the square matrix J (its inverse).  Raises
    np.linalg.LinAlgError if J is singular or not square."""
    J = np.asarray(J, dtype=float)
    if J.ndim != 2 or J.shape[0] != J.shape[1]:
        raise np.linalg.LinAlgError(f"expected a square matrix, got shape {J.shape}")
    return np.linalg.inv(J)


def lu_solve(factors, b):
    """Solve J x = b from :func:`lu_factor` output (b a vector or a matrix of
    right-hand sides).  Raises ValueError on mismatched sizes."""
    return factors @ b


def lu_rcond(factors, J):
    """Reciprocal 1-norm condition number of J: 1 / (|J|_1 |J^-1|_1)."""
    return 1.0 / (np.linalg.norm(J, 1) * np.linalg.norm(factors, 1))
