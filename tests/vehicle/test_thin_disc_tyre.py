"""Thin-disc tyre of the vehicle plants: the geometric stiffness its
linearisation implies, checked by finite differences of the generalized
tyre force; the contact geometry itself against hand geometry."""

import numpy as np
import pytest
from pydrake.multibody.tree import MultibodyForces

from drake_susp.vehicle.linearize import LinearizeVehicle
from drake_susp.vehicle.plants import AddTyreForces, point_jacobian
from drake_susp.vehicle.tyre import thin_disc_contact


def _tyre_generalized_force(vp, q):
    plant = vp.plant
    ctx = plant.CreateDefaultContext()
    x = np.zeros(plant.num_positions())
    x[vp.q_index] = q
    plant.SetPositions(ctx, x)
    forces = MultibodyForces(plant)
    AddTyreForces(vp, plant, ctx, forces)
    return plant.CalcGeneralizedForces(ctx, forces)[vp.q_index]


def _autodiff_tyre_stiffness(vp):
    """-dQ_tyre/dq (Drake order) on the AutoDiff plant (the linearisation's route)."""
    from pydrake.autodiffutils import AutoDiffXd, ExtractGradient, InitializeAutoDiff
    from pydrake.multibody.tree import MultibodyForces_

    plant = vp.plant.ToAutoDiffXd()
    n = plant.num_positions()
    ctx = plant.CreateDefaultContext()
    plant.SetPositionsAndVelocities(ctx, InitializeAutoDiff(np.zeros(2 * n)))
    forces = MultibodyForces_[AutoDiffXd](plant)
    AddTyreForces(vp, plant, ctx, forces)
    return -ExtractGradient(plant.CalcGeneralizedForces(ctx, forces))[:, :n]


@pytest.fixture(scope="module")
def fig1():
    return LinearizeVehicle("kunchev_fig1")


def _fd_stiffness(vp, coord, h=1e-6):
    i = list(vp.coordinates).index(coord)
    e = np.zeros(vp.num_dof)
    e[i] = h
    return -(_tyre_generalized_force(vp, e) - _tyre_generalized_force(vp, -e))[i] / (2 * h)


@pytest.mark.parametrize("coord, wheel, camber", [("psi3", "RR", False), ("psi4", "RL", False),
                                                 ("phi1", "FR", True), ("phi2", "FL", True)])
def test_geometric_stiffness_of_the_thin_disc(fig1, coord, wheel, camber):
    """-dQ/dq of the tyre force on an arm coordinate = c_gz·J_z^2 (elastic)
    plus, on a camber-changing (transverse) arm, -F0·R_k; nothing on a
    trailing arm, whose pivot is parallel to the spin axis."""
    vp = fig1.vehicle
    v = vp.params.values
    k = v["cgz"]
    spring = next(s for s in vp.layout.springs if s.role == "tyre" and s.wheel == wheel)
    F0 = -vp.preloads[spring.name]
    assert F0 > 1000.0                                     # the static load
    ctx = vp.plant.CreateDefaultContext()
    i = vp.q_index[list(vp.coordinates).index(coord)]
    Jz = point_jacobian(vp, ctx, spring.body_B, spring.p_BQ)[2, i]
    K_fd = _fd_stiffness(vp, coord)
    geometric = K_fd - k * Jz**2
    expected = -F0 * spring.radius_m if camber else 0.0
    assert geometric == pytest.approx(expected, abs=1e-5 * k * Jz**2)
    # the AutoDiff route the linearisation takes gives the same tyre stiffness
    assert _autodiff_tyre_stiffness(vp)[i, i] == pytest.approx(K_fd, rel=1e-6)


def test_contact_point_geometry():
    """Wheel centre 0.3 m above the road, R_u = 0.31 m: upright, the contact
    is straight below and the deflection 10 mm; cambered by 5 deg the
    contact moves sideways by 0.3 tan 5deg and the loaded radius is
    0.3/cos 5deg; spinning about its own axis changes nothing."""
    R = 0.31
    c = thin_disc_contact(np.array([1.0, 0.8, 0.3]), np.array([0, 1.0, 0]), 0.0, R)
    assert np.allclose(c.p_WC, [1.0, 0.8, 0.0]) and c.deflection_m == pytest.approx(0.01)
    g = np.radians(5.0)
    a = np.array([0.0, np.cos(g), np.sin(g)])               # cambered spin axis
    c = thin_disc_contact(np.array([0.0, 0.0, 0.3]), a, 0.0, R)
    assert np.allclose(c.p_WC, [0.0, 0.3 * np.tan(g), 0.0])
    assert c.loaded_radius_m == pytest.approx(0.3 / np.cos(g))
    assert c.deflection_m == pytest.approx(R - 0.3 / np.cos(g))


def test_floating_tyre_rotation_is_drakes_quaternion_rotation():
    """The floating-body tyre's rotation from the state's quaternion is
    Drake's (normalised) for a non-unit quaternion."""
    from pydrake.common.eigen_geometry import Quaternion
    from pydrake.math import RotationMatrix
    from drake_susp.vehicle.tyre import _rotation_from_quaternion
    q = np.array([0.9, -0.2, 0.35, 0.1]) * 1.3
    R = RotationMatrix(Quaternion(q / np.linalg.norm(q))).matrix()
    np.testing.assert_allclose(_rotation_from_quaternion(q), R, rtol=0, atol=1e-15)
