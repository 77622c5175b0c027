"""The isolated bump profile h(x) of the road coordinate x [m].

The Drake road source (every profile, played back from C++) is
:func:`drake_susp.ride.road.MakeRoadSource`; it builds its bumps from here.
"""

from dataclasses import dataclass

import numpy as np
from drake_susp.core.errors import SuspensionDataError

__all__ = [
    "ALEXANDRU_BUMP_HEIGHT_M",
    "BumpProfile",
    "bump_profile",
]

_SOURCE = "road profile"

#: Bump height of the Alexandru rear-axle "passing over bumps" test [m]:
#: the left wheel passes an 80 mm bump, the right wheel stays on flat road.
ALEXANDRU_BUMP_HEIGHT_M = 0.080

_BUMP_SHAPES = ("cosine", "haversine", "half_sine", "trapezoid")
#: Fraction of a trapezoid bump's length taken by each of its two ramps.
TRAPEZOID_RAMP_FRACTION = 0.25


@dataclass(frozen=True)
class BumpProfile:
    """Isolated bump of ``height`` [m] over [x_start, x_start + length] [m], flat elsewhere.

    Shapes, with xi = (x - x_start)/length in [0, 1]:
        "cosine":    h = height/2·(1 - cos(2*pi*xi))  (slope continuous, C1);
        "haversine": the same curve, height·sin^2(pi*xi) (the name some tools use);
        "half_sine": h = height·sin(pi*xi)            (slope jumps at the ends);
        "trapezoid": linear ramps over the first and last quarter of the
                     length, flat top in between (slope jumps at the corners).
    Callable on x [m] (any shape); ``slope(x)`` gives dh/dx [-].
    """

    height: float
    length: float
    x_start: float
    shape: str = "cosine"

    def _xi(self, x):
        xi = (np.asarray(x, dtype=float) - self.x_start) / self.length
        return xi, (xi >= 0.0) & (xi <= 1.0)

    def __call__(self, x):
        xi, on = self._xi(x)
        if self.shape in ("cosine", "haversine"):
            h = 0.5 * self.height * (1.0 - np.cos(2.0 * np.pi * xi))
        elif self.shape == "trapezoid":
            r = TRAPEZOID_RAMP_FRACTION
            h = self.height * np.clip(np.minimum(xi, 1.0 - xi) / r, 0.0, 1.0)
        else:
            h = self.height * np.sin(np.pi * xi)
        return np.where(on, h, 0.0)

    def slope(self, x):
        """dh/dx [-] at x [m] (0 off the bump; the interior value at the ends)."""
        xi, on = self._xi(x)
        if self.shape in ("cosine", "haversine"):
            d = np.pi * self.height / self.length * np.sin(2.0 * np.pi * xi)
        elif self.shape == "trapezoid":
            r = TRAPEZOID_RAMP_FRACTION
            g = self.height / (r * self.length)
            d = np.where(xi < r, g, np.where(xi > 1.0 - r, -g, 0.0))
        else:
            d = np.pi * self.height / self.length * np.cos(np.pi * xi)
        return np.where(on, d, 0.0)

    def breaks(self):
        """Road coordinates [m] where the slope may jump (segment ends for splines)."""
        xs = [self.x_start, self.x_start + self.length]
        if self.shape == "trapezoid":
            r = TRAPEZOID_RAMP_FRACTION * self.length
            xs[1:1] = [self.x_start + r, self.x_start + self.length - r]
        return xs


def bump_profile(height=ALEXANDRU_BUMP_HEIGHT_M, length=0.5, x_start=5.0, shape="cosine"):
    """Make a :class:`BumpProfile` (default: the 80 mm bump of the Alexandru seed).

    The seed gives only the height (80 mm, left wheel; right wheel on flat
    road); its profile figure is not available, so the shape ("cosine",
    i.e. 1 - cos) and the length (0.5 m) are our choices. At V the bump lasts
    length/V seconds.

    Args:
        height: bump height [m] (negative for a pothole).
        length: bump length along the road [m] (> 0).
        x_start: road coordinate where the bump starts [m].
        shape: "cosine" (= "haversine"), "half_sine" or "trapezoid".
    """
    if shape not in _BUMP_SHAPES:
        raise SuspensionDataError(
            _SOURCE, "shape", f"unknown bump shape {shape!r}; expected one of {_BUMP_SHAPES}")
    if not (np.isfinite(length) and length > 0.0):
        raise SuspensionDataError(_SOURCE, "length", f"must be positive, got {length!r}")
    return BumpProfile(float(height), float(length), float(x_start), shape)
