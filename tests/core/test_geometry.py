"""Frame constructions of core.geometry: orthonormal right-handed frames
with the stated axes, checked against independent vector identities."""

import numpy as np
import pytest

from drake_susp.core.geometry import frame_with_z, rotation_between, rs_arm_frame

_RNG = np.random.default_rng(11)
_VECTORS = [_RNG.standard_normal(3) * s for s in (1e-3, 1.0, 1e3) for _ in range(20)]
_VECTORS += [np.array([1.0, 0.0, 0.0]), np.array([-0.95, 0.2, 0.1]), np.array([0.0, 0.0, -2.0]),
             np.array([0.0, 1.0, 0.0])]


def _assert_rotation(R, atol=1e-14):
    assert R.shape == (3, 3)
    np.testing.assert_allclose(R.T @ R, np.eye(3), atol=atol)
    assert np.linalg.det(R) == pytest.approx(1.0, abs=atol)


@pytest.mark.parametrize("z", _VECTORS)
def test_frame_with_z_default_hint(z):
    R = frame_with_z(z)
    _assert_rotation(R)
    np.testing.assert_allclose(R[:, 2], z / np.sqrt(z @ z), atol=1e-15)
    # x is world x (world y when z is within ~26 deg of x) made normal to z
    hint = np.array([1.0, 0, 0]) if abs(z[0]) / np.sqrt(z @ z) < 0.9 else np.array([0, 1.0, 0])
    assert R[:, 0] @ hint > 0
    assert abs(np.linalg.det(np.column_stack([R[:, 0], hint, R[:, 2]]))) < 1e-14


@pytest.mark.parametrize("z", _VECTORS[:12])
def test_frame_with_z_given_hint(z):
    hint = [0.3, -0.4, 0.8]
    R = frame_with_z(z, hint)
    _assert_rotation(R)
    np.testing.assert_allclose(R[:, 2], z / np.sqrt(z @ z), atol=1e-15)
    assert R[:, 0] @ hint > 0
    assert abs(np.linalg.det(np.column_stack([R[:, 0], hint, R[:, 2]]))) < 1e-14


def test_frame_with_z_of_zero_is_nan():
    with np.errstate(invalid="ignore"):
        assert np.isnan(frame_with_z(np.zeros(3))).all()


@pytest.mark.parametrize("k", range(15))
def test_rs_arm_frame_axes_and_radius(k):
    P0, P1, apex = _RNG.standard_normal((3, 3))
    R, radius = rs_arm_frame(P0, P1, apex)
    _assert_rotation(R)
    u = (P1 - P0) / np.sqrt((P1 - P0) @ (P1 - P0))
    np.testing.assert_allclose(R[:, 0], u, atol=1e-15)
    # distance of the apex from the hinge line, |d x u|
    assert radius == pytest.approx(np.linalg.norm(np.cross(apex - P0, u)), rel=1e-13)
    np.testing.assert_allclose(R.T @ (apex - P0), [(apex - P0) @ u, 0.0, radius], atol=1e-14)


def test_rs_arm_frame_apex_on_hinge_line():
    P0, P1 = np.array([0.1, 0.2, 0.3]), np.array([1.1, 0.2, 0.3])
    assert rs_arm_frame(P0, P1, np.array([2.1, 0.2, 0.3])) == (None, 0.0)


@pytest.mark.parametrize("k", range(10))
def test_rotation_between_maps_a_onto_b(k):
    a, b = _RNG.standard_normal((2, 3))
    for target in (b, -a, a):
        R = rotation_between(a, target)
        _assert_rotation(R, atol=1e-12)      # Rodrigues: round-off grows as a nears -b
        np.testing.assert_allclose(R @ a / np.linalg.norm(a), target / np.linalg.norm(target),
                                   atol=1e-14)
