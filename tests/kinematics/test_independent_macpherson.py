"""An independent solver for Fallah's MacPherson strut: the displacement
matrix method of the paper (section 2) in plain numpy/scipy, no Drake.

Unknowns: the carrier's roll-pitch-yaw and translation.  Equations (Fallah
eqs. 3-7): tie rod B0-B1 keeps its length; A1 stays on the lower arm's
circle (distance to the hinge point A0 and perpendicular to the hinge axis
DE); the top mount C0 stays on the carrier's strut line C1-j1 (two
components of a cross product); the wheel centre is at the prescribed
height.  The Drake sweep must give the same carrier poses."""

import numpy as np
import pytest
from scipy.optimize import least_squares

from drake_susp import MakeSuspensionModel, RunKinematicSweep
from drake_susp.kinematics.metrics import rotation_from_rpy


def _fallah_pose(spec, z_target, x0):
    hp = spec.hardpoints
    O = spec.guided.origin                       # carrier frame origin (design, world-aligned)
    rel = {n: hp[n] - O for n in ("lca_upright", "tierod_upright", "strut_upright",
                                  "strut_upright_upper", "wheel_center")}
    E, D, B0, C0 = (hp[n] for n in ("lca_chassis_front", "lca_chassis_back",
                                    "tierod_chassis", "strut_chassis"))
    u = (D - E) / np.linalg.norm(D - E)
    A0 = E + u * ((hp["lca_upright"] - E) @ u)   # Fallah: projection of A1 on the hinge
    r_arm = np.linalg.norm(hp["lca_upright"] - A0)
    l_tie = np.linalg.norm(hp["tierod_upright"] - B0)

    def residual(x):
        R = rotation_from_rpy(*x[:3])
        p = {n: O + x[3:] + R @ v for n, v in rel.items()}
        axis = p["strut_upright_upper"] - p["strut_upright"]
        axis /= np.linalg.norm(axis)
        off = np.cross(axis, C0 - p["strut_upright"])
        return np.array([
            np.linalg.norm(p["tierod_upright"] - B0) - l_tie,
            np.linalg.norm(p["lca_upright"] - A0) - r_arm,
            (p["lca_upright"] - A0) @ u,
            off[0], off[1],                       # two independent components near design
            p["wheel_center"][2] - z_target])

    sol = least_squares(residual, x0, xtol=1e-15, ftol=1e-15, gtol=1e-15, method="lm")
    return sol.x, np.max(np.abs(residual(sol.x)))


def test_drake_sweep_matches_the_displacement_matrix_method():
    model = MakeSuspensionModel("macpherson_405")
    spec = model.spec
    s = np.linspace(-0.08, 0.08, 9)
    res = RunKinematicSweep(model, s)
    X = res.body_poses["upright"]
    W0 = X[len(s) // 2][:3, :3] @ model.carrier_points["wheel_center"] + X[len(s) // 2][:3, 3]
    x = np.zeros(6)
    for k in list(range(len(s) // 2, len(s))) + list(range(len(s) // 2, -1, -1)):
        x, miss = _fallah_pose(spec, W0[2] + s[k], x)
        assert miss < 1e-12
        R = rotation_from_rpy(*x[:3])
        np.testing.assert_allclose(R, X[k][:3, :3], atol=1e-9)
        np.testing.assert_allclose(spec.guided.origin + x[3:], X[k][:3, 3], atol=1e-9)
