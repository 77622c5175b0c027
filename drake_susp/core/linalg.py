"""Low-overhead dense LU for the small square Newton systems (direct LAPACK
calls; the scipy.linalg wrappers cost several times the factorisation)."""

import numpy as np
from scipy.linalg.lapack import dgecon, dgetrf, dgetrs, dlange

__all__ = ["lu_factor", "lu_solve", "lu_rcond"]


def lu_factor(J):
    """LU factors (lu, piv) of the square matrix J.  Raises
    np.linalg.LinAlgError if J is exactly singular."""
    lu, piv, info = dgetrf(J)
    if info > 0:
        raise np.linalg.LinAlgError("singular matrix")
    return lu, piv


def lu_solve(factors, b):
    """Solve J x = b from :func:`lu_factor` output."""
    x, info = dgetrs(factors[0], factors[1], b)
    return x


def lu_rcond(factors, J):
    """Reciprocal condition number of J (1-norm LAPACK estimate)."""
    return dgecon(factors[0], dlange("1", J))[0]
