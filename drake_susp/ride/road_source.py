"""Road-height source for Drake diagrams, and a bump profile.

The vehicle moves forward at constant speed V [m/s] along the road. The
reference point is at x(t) = x0 + V·t [m]; wheel k is ``offset_k`` metres
behind it (offset_k = V·tau_k for a delay tau_k [s]), so it sees

    h_k(t) = profile_k(x0 + V·t - offset_k),    h_k'(t) = V·profile_k'(x).

Profiles are functions of the road coordinate x [m] returning heights [m].
"""

from dataclasses import dataclass

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem

from drake_susp.core.errors import SuspensionDataError

__all__ = [
    "ALEXANDRU_BUMP_HEIGHT_M",
    "BumpProfile",
    "bump_profile",
    "RoadProfileSource",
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


class _GridProfile:
    """Piecewise-linear profile through (x_grid, h_grid), held flat beyond its ends."""

    def __init__(self, x_grid, h_grid):
        self.x = np.asarray(x_grid, dtype=float)
        self.h = np.asarray(h_grid, dtype=float)
        if self.x.ndim != 1 or self.x.shape != self.h.shape or self.x.size < 2:
            raise SuspensionDataError(
                _SOURCE, "profile", "x_grid and h_grid must be 1-D of equal length >= 2")
        if np.any(np.diff(self.x) <= 0.0):
            raise SuspensionDataError(_SOURCE, "profile", "x_grid must be strictly increasing")
        self._seg_slope = np.diff(self.h) / np.diff(self.x)

    def __call__(self, x):
        return np.interp(x, self.x, self.h)

    def slope(self, x):
        x = np.asarray(x, dtype=float)
        i = np.clip(np.searchsorted(self.x, x, side="right") - 1, 0, self._seg_slope.size - 1)
        inside = (x >= self.x[0]) & (x < self.x[-1])
        return np.where(inside, self._seg_slope[i], 0.0)


class _CallableProfile:
    """A height function h(x); slope from ``h.slope`` if present, else central differences."""

    _DX = 1e-6  # [m] finite-difference step

    def __init__(self, fn):
        self.fn = fn
        self._slope = getattr(fn, "slope", None)

    def __call__(self, x):
        return np.asarray(self.fn(x), dtype=float)

    def slope(self, x):
        if self._slope is not None:
            return np.asarray(self._slope(x), dtype=float)
        x = np.asarray(x, dtype=float)
        return (self(x + self._DX) - self(x - self._DX)) / (2.0 * self._DX)


def _is_grid_pair(p):
    if not isinstance(p, (tuple, list)) or len(p) != 2 or callable(p[0]) or callable(p[1]):
        return False
    try:
        return np.asarray(p[0], dtype=float).ndim == 1 and np.asarray(p[1], dtype=float).ndim == 1
    except (TypeError, ValueError):
        return False


def _as_profile(p):
    if callable(p):
        return _CallableProfile(p)
    if _is_grid_pair(p):
        return _GridProfile(*p)
    raise SuspensionDataError(
        _SOURCE, "profile", "expected a callable h(x) or an (x_grid, h_grid) pair")


class RoadProfileSource(LeafSystem):
    """Drake source of the road height and its rate under each wheel (double only).

    Output ports (vectors of size n_wheels, no state, depend on time only):
        "road_height": h_k(t) [m];
        "road_rate":   dh_k/dt [m/s] = V·dh/dx (exact for grid and bump
            profiles; central differences for plain callables).

    Args:
        profile: a callable h(x) [m] (optionally with a ``slope(x)`` method,
            e.g. :class:`BumpProfile` or an ISO 8608 ``HarmonicRoadProfile``),
            an (x_grid, h_grid) pair (linear interpolation, flat beyond the
            ends), or a list of these, one per wheel (e.g. bump on the left,
            flat on the right).
        speed: forward speed V >= 0 [m/s].
        delays_s: time delay of each wheel [s] (0 for the leading wheel,
            wheelbase/V for the wheel behind it). Give this or ``x_offsets_m``.
        x_offsets_m: distance of each wheel behind the reference point [m].
        x0_m: road coordinate of the reference point at t = 0 [m].
    """

    def __init__(self, profile, speed, delays_s=None, *, x_offsets_m=None, x0_m=0.0):
        LeafSystem.__init__(self)
        speed = float(speed)
        if not (np.isfinite(speed) and speed >= 0.0):
            raise SuspensionDataError(_SOURCE, "speed", f"must be finite and >= 0, got {speed!r}")
        if (delays_s is None) == (x_offsets_m is None):
            raise SuspensionDataError(
                _SOURCE, "delays_s", "give exactly one of delays_s or x_offsets_m")
        if delays_s is not None:
            offsets = speed * np.atleast_1d(np.asarray(delays_s, dtype=float))
        else:
            offsets = np.atleast_1d(np.asarray(x_offsets_m, dtype=float))
        if offsets.ndim != 1 or offsets.size == 0 or not np.all(np.isfinite(offsets)):
            raise SuspensionDataError(_SOURCE, "delays_s", "need a finite 1-D list, one per wheel")
        n = offsets.size
        if callable(profile) or _is_grid_pair(profile):
            shared = _as_profile(profile)
            self._profiles = [shared] * n
        else:
            self._profiles = [_as_profile(p) for p in profile]
            if len(self._profiles) != n:
                raise SuspensionDataError(
                    _SOURCE, "profile", f"{len(self._profiles)} profiles for {n} wheels")
        self._speed = speed
        self._offsets = offsets
        self._x0 = float(x0_m)
        ticket = {self.time_ticket()}
        self.DeclareVectorOutputPort("road_height", BasicVector(n), self.CalcRoadHeight,
                                     prerequisites_of_calc=ticket)
        self.DeclareVectorOutputPort("road_rate", BasicVector(n), self.CalcRoadRate,
                                     prerequisites_of_calc=ticket)

    @property
    def speed(self):
        """Forward speed V [m/s]."""
        return self._speed

    @property
    def num_wheels(self):
        return self._offsets.size

    def wheel_positions(self, t):
        """Road coordinate x_k [m] of each wheel at time t [s]."""
        return self._x0 + self._speed * float(t) - self._offsets

    def heights(self, t):
        """Road height h_k [m] under each wheel at time t [s]."""
        x = self.wheel_positions(t)
        return np.array([float(p(xk)) for p, xk in zip(self._profiles, x)])

    def rates(self, t):
        """dh_k/dt [m/s] under each wheel at time t [s]."""
        x = self.wheel_positions(t)
        return self._speed * np.array([float(p.slope(xk)) for p, xk in zip(self._profiles, x)])

    def CalcRoadHeight(self, context, output):
        output.SetFromVector(self.heights(context.get_time()))

    def CalcRoadRate(self, context, output):
        output.SetFromVector(self.rates(context.get_time()))
