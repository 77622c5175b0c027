"""Small frame constructions shared by the loader and the topology.

The 3-vector arithmetic is plain Python on floats (numpy's call overhead
dominates on 3-vectors); dot products and norms stay numpy's (``x @ x``, the
BLAS dot np.linalg.norm uses), so the results are bit-identical to the
vectorised formulas the docstrings state."""

import math

import numpy as np

__all__ = ["norm3", "frame_with_z", "rotation_between", "rs_arm_frame"]


def norm3(v):
    """Euclidean norm of the 3-vector ``v`` (float ndarray) as
    np.linalg.norm computes it, sqrt(v . v), without its call overhead."""
    return math.sqrt(v @ v)


def _unit(v):
    """(unit vector of ``v`` as three floats, |v|) for a float ndarray ``v``;
    NaNs for a zero v."""
    n = norm3(v)
    if n == 0.0:                        # as numpy's 0/0
        return (math.nan,) * 3, 0.0
    a, b, c = v.tolist()
    return (a / n, b / n, c / n), n


def _columns(x, y, z):
    """3x3 array with columns x, y, z (three-float sequences)."""
    return np.array([[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]])


def _cross(a, b):
    """a x b on three-float sequences (numpy's cross: products, then difference)."""
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def frame_with_z(z, x_hint=None):
    """A rotation matrix whose third column is the unit vector along ``z``;
    its x axis is ``x_hint`` (default: world x, or world y when z is near
    x) made orthogonal to z."""
    z, _ = _unit(np.asarray(z, float))
    if x_hint is None:
        # hint . z is z[0] (world x) or z[1] (world y): x = hint - z (hint . z)
        s = z[0] if abs(z[0]) < 0.9 else z[1]
        h = (1.0, 0.0, 0.0) if abs(z[0]) < 0.9 else (0.0, 1.0, 0.0)
    else:
        h = np.asarray(x_hint, float)
        s = float(h @ np.array(z))
        h = h.tolist()
    x, _ = _unit(np.array([h[0] - z[0] * s, h[1] - z[1] * s, h[2] - z[2] * s]))
    return _columns(x, _cross(z, x), z)


def rotation_between(a, b):
    """The smallest rotation taking direction ``a`` onto direction ``b``:
    I + [v]x + [v]x^2 / (1 + c) with v = a x b, c = a . b (unit a, b)."""
    a, _ = _unit(np.asarray(a, float))
    b, _ = _unit(np.asarray(b, float))
    v = np.array(_cross(a, b))
    c = np.array(a) @ np.array(b)
    if norm3(v) < 1e-12:
        if c > 0:
            return np.eye(3)
        R = frame_with_z(a)
        return R @ np.diag([1.0, -1.0, -1.0]) @ R.T   # half turn about a normal
    v0, v1, v2 = v.tolist()
    V = np.array([[0.0, -v2, v1], [v2, 0.0, -v0], [-v1, v0, 0.0]])
    return np.eye(3) + V + V @ V / (1 + c)


def rs_arm_frame(P0, P1, apex):
    """Frame of an RS arm hinged on the line P0-P1 with its ball at
    ``apex``: x along the hinge (P0 to P1), z from the hinge line to the
    apex.  Returns (R, radius [m]); radius 0 means the apex is on the hinge
    line (R is then not defined and None is returned for it)."""
    u, _ = _unit(np.asarray(P1 - P0, float))
    d = np.asarray(apex - P0, float)
    s = float(d @ np.array(u))
    d0, d1, d2 = d.tolist()
    arm, radius = _unit(np.array([d0 - u[0] * s, d1 - u[1] * s, d2 - u[2] * s]))
    if radius == 0.0:
        return None, 0.0
    return _columns(u, _cross(arm, u), arm), radius
