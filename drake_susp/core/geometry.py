"""Small frame constructions shared by the loader and the topology."""

import numpy as np

__all__ = ["frame_with_z", "rotation_between", "rs_arm_frame"]


def frame_with_z(z, x_hint=None):
    """A rotation matrix whose third column is the unit vector along ``z``;
    its x axis is ``x_hint`` (default: world x, or world y when z is near
    x) made orthogonal to z."""
    z = np.asarray(z, float) / np.linalg.norm(z)
    if x_hint is None:
        x_hint = np.array([1.0, 0, 0]) if abs(z[0]) < 0.9 else np.array([0, 1.0, 0])
    x = x_hint - z * (x_hint @ z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def rotation_between(a, b):
    """The smallest rotation taking direction ``a`` onto direction ``b``."""
    a = np.asarray(a, float) / np.linalg.norm(a)
    b = np.asarray(b, float) / np.linalg.norm(b)
    v = np.cross(a, b)
    c = a @ b
    if np.linalg.norm(v) < 1e-12:
        if c > 0:
            return np.eye(3)
        R = frame_with_z(a)
        return R @ np.diag([1.0, -1.0, -1.0]) @ R.T   # half turn about a normal
    V = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
    return np.eye(3) + V + V @ V / (1 + c)


def rs_arm_frame(P0, P1, apex):
    """Frame of an RS arm hinged on the line P0-P1 with its ball at
    ``apex``: x along the hinge (P0 to P1), z from the hinge line to the
    apex.  Returns (R, radius [m]); radius 0 means the apex is on the hinge
    line (R is then not defined and None is returned for it)."""
    u = (P1 - P0) / np.linalg.norm(P1 - P0)
    d = apex - P0
    arm = d - u * (d @ u)
    radius = float(np.linalg.norm(arm))
    if radius == 0.0:
        return None, 0.0
    z = arm / radius
    return np.column_stack([u, np.cross(z, u), z]), radius
