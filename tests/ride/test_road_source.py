"""The bump profile (the road source itself: tests/dynamics/test_dynamics_road.py)."""

import numpy as np
import pytest

from drake_susp.core.errors import SuspensionDataError
from drake_susp.ride.road_source import ALEXANDRU_BUMP_HEIGHT_M, bump_profile


def test_bump_shape():
    bump = bump_profile()
    assert bump.height == ALEXANDRU_BUMP_HEIGHT_M == 0.080
    x = np.linspace(bump.x_start - 1, bump.x_start + bump.length + 1, 20001)
    h = bump(x)
    assert h.max() == pytest.approx(0.080, rel=1e-6)
    assert x[np.argmax(h)] == pytest.approx(bump.x_start + bump.length / 2, abs=1e-3)
    assert np.all(h[(x < bump.x_start) | (x > bump.x_start + bump.length)] == 0.0)
    # Area of a (1 - cos) bump: height·length/2.
    assert np.trapezoid(h, x) == pytest.approx(0.080 * bump.length / 2, rel=1e-5)
    # Slope: matches finite differences and is continuous (zero) at the ends.
    fd = np.gradient(h, x)
    assert bump.slope(x) == pytest.approx(fd, abs=2e-3)
    assert bump.slope(bump.x_start) == pytest.approx(0.0, abs=1e-12)
    half = bump_profile(0.05, 1.0, 0.0, shape="half_sine")
    assert half(0.5) == pytest.approx(0.05)
    with pytest.raises(SuspensionDataError, match="'square'"):
        bump_profile(shape="square")


def test_trapezoid_bump():
    """Trapezoid: linear ramps over the first and last quarter, flat top."""
    b = bump_profile(0.04, 2.0, 1.0, shape="trapezoid")
    assert b(1.25) == pytest.approx(0.02) and b(2.0) == pytest.approx(0.04)
    assert b.slope(1.2) == pytest.approx(0.04 / 0.5) and b.slope(2.8) == pytest.approx(-0.08)
    assert b.breaks() == [1.0, 1.5, 2.5, 3.0]
