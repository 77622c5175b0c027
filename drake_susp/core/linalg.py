"""Dense LU for the small square Newton systems, by direct LAPACK calls.

Kept by measurement (a hand-written piece, issue 6): for the 17 x 17
Jacobian of five_link, best of 7 x 5000 on this machine,
``scipy.linalg.lu_factor(check_finite=False)`` takes 12.5 us against 3.7 us
for ``dgetrf``, and ``scipy.linalg.lu_solve(check_finite=False)`` 13.5 us
against 0.6 us for ``dgetrs``: the wrappers' argument checking costs more
than the factorisation.  A sweep point (about 0.1 ms) does one factorisation
and one to three solves, so the wrappers would make sweeps 20-45 % slower.
Both calls check LAPACK's ``info`` like the wrappers do."""

import numpy as np
from scipy.linalg.lapack import dgecon, dgetrf, dgetrs, dlange

__all__ = ["lu_factor", "lu_solve", "lu_rcond"]


def lu_factor(J):
    """LU factors (lu, piv) of the square matrix J.  Raises
    np.linalg.LinAlgError if J is exactly singular, ValueError on an
    illegal argument (LAPACK info < 0)."""
    lu, piv, info = dgetrf(J)
    if info > 0:
        raise np.linalg.LinAlgError("singular matrix")
    if info < 0:
        raise ValueError(f"dgetrf: illegal value in argument {-info}")
    return lu, piv


def lu_solve(factors, b):
    """Solve J x = b from :func:`lu_factor` output.  Raises ValueError on an
    illegal argument (LAPACK info < 0, e.g. mismatched sizes)."""
    x, info = dgetrs(factors[0], factors[1], b)
    if info != 0:
        raise ValueError(f"dgetrs: illegal value in argument {-info}")
    return x


def lu_rcond(factors, J):
    """Reciprocal condition number of J (1-norm LAPACK estimate)."""
    rcond, info = dgecon(factors[0], dlange("1", J))
    if info != 0:
        raise ValueError(f"dgecon: illegal value in argument {-info}")
    return rcond
