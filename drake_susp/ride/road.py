"""Road profiles as Drake sources: parsed from a one-line spec, evaluated
once on a time grid and played back from C++.

A road is described by a :class:`RoadSpec` (parsed from text such as
``bump:height_mm=80:length_m=0.5:shape=cosine:side=left``). The vehicle
moves forward at V [m/s]; wheel k trails the reference point by
``offset_k`` [m] (0 front, wheelbase for the rear) and runs on track
``tracks[k]`` ("left" or "right"), so it sees

    z_k(t) = h_track(V·t - offset_k)  [m],   zdot_k = V·h'(x)  [m/s].

:func:`MakeRoadSource` samples z and zdot exactly on a grid (at most 1 ms,
finer for short features, every kink and jump on a break), builds a cubic
Hermite ``PiecewisePolynomial`` and plays it back from a ``TrajectorySource``
(no Python per integrator step). zddot is the spline's second derivative
(piecewise linear in time).

Profiles (units in the key names, SI inside):
    flat
    bump:height_mm=80:length_m=0.5:shape=cosine|haversine|half_sine|trapezoid:start_m=2
    bumps:height_mm=50:length_m=0.5:start_m=2:spacing_m=3:count=5
    sine:amplitude_mm=40:wavelength_m=5   (or frequency_hz=1.5):start_m=0
    step:height_mm=50:start_m=2[:length_m=0]  (length 0: a true jump)
    ramp:height_mm=50:start_m=2:length_m=1
    iso8608:class=C:seed=0[:fade_m=5]
    csv:path=road.csv   (columns x_m and z_m or z_mm)
Every profile but iso8608 takes ``side=left|right|both`` (default both);
the other track is then flat. Lamat's selector words: ``bumpy`` (= bumps),
``flat`` and ``sine`` (= sine with its defaults).
"""

from dataclasses import asdict, dataclass, field
import math

import numpy as np

from drake_susp.core.errors import UsageError
from drake_susp.ride.iso8608 import ISO8608_BAND, ROAD_CLASS_GD0, band_variance
from drake_susp.ride.road_source import bump_profile

__all__ = [
    "RoadSpec",
    "ROAD_KINDS",
    "parse_road_spec",
    "format_road_spec",
    "RoadProfile",
    "MakeRoadProfile",
    "RoadGrid",
    "SampleRoad",
    "RoadSource",
    "MakeRoadSource",
]

# Spec keys per kind: key -> (RoadSpec field, factor to SI, type).
_MM, _M = 1e-3, 1.0
_SIDE = {"side": ("side", None, str)}
_KEYS = {
    "flat": dict(_SIDE),
    "bump": {"height_mm": ("height_m", _MM, float), "length_m": ("length_m", _M, float),
             "shape": ("shape", None, str), "start_m": ("start_m", _M, float), **_SIDE},
    "bumps": {"height_mm": ("height_m", _MM, float), "length_m": ("length_m", _M, float),
              "shape": ("shape", None, str), "start_m": ("start_m", _M, float),
              "spacing_m": ("spacing_m", _M, float), "count": ("count", None, int), **_SIDE},
    "sine": {"amplitude_mm": ("amplitude_m", _MM, float),
             "wavelength_m": ("wavelength_m", _M, float),
             "frequency_hz": ("frequency_hz", 1.0, float), "start_m": ("start_m", _M, float),
             **_SIDE},
    "step": {"height_mm": ("height_m", _MM, float), "start_m": ("start_m", _M, float),
             "length_m": ("length_m", _M, float), **_SIDE},
    "ramp": {"height_mm": ("height_m", _MM, float), "start_m": ("start_m", _M, float),
             "length_m": ("length_m", _M, float), **_SIDE},
    "iso8608": {"class": ("road_class", None, str), "seed": ("seed", None, int),
                "fade_m": ("fade_m", _M, float)},
    "csv": {"path": ("path", None, str), **_SIDE},
}
ROAD_KINDS = tuple(_KEYS)
# Lamat's road-surface selector (Fig. 11): the seed gives no numbers, so
# these are our choices (docs/dynamics.md).
_ALIASES = {"bumpy": "bumps"}
# Defaults per kind where they differ from the dataclass defaults.
_DEFAULTS = {
    "bump": dict(height_m=0.080, length_m=0.5),
    "bumps": dict(height_m=0.050, length_m=0.5, spacing_m=3.0, count=5),
    "sine": dict(amplitude_m=0.040, start_m=0.0),
    "step": dict(height_m=0.050, length_m=0.0),
    "ramp": dict(height_m=0.050, length_m=1.0),
}
_SIDES = ("both", "left", "right")
# Grid: at most this time step [s], and at least this many samples per
# shortest feature (wavelength, bump or ramp length).
_MAX_GRID_DT = 1e-3
_SAMPLES_PER_FEATURE = 32
_MAX_GRID_POINTS = 2_000_000
# ISO 8608 synthesis: spatial samples per shortest wavelength of the band.
_ISO_SAMPLES_PER_WAVELENGTH = 64


@dataclass(frozen=True)
class RoadSpec:
    """One road profile (SI units; see the module docstring for the text form).

    Attributes:
        kind: one of ROAD_KINDS.
        height_m: bump / step / ramp height [m] (negative: pothole, step down).
        length_m: bump length, ramp length, step smoothing length [m].
        shape: bump shape ("cosine", "haversine", "half_sine", "trapezoid").
        start_m: road coordinate x where the feature (or sine) starts [m].
        spacing_m, count: bump pitch [m] and number of bumps ("bumps").
        amplitude_m: sine amplitude [m].
        wavelength_m: sine wavelength [m]; or give frequency_hz [Hz] (then
            the wavelength is V/f; at V = 0 the sine runs in time).
        road_class: ISO 8608 class letter A-H.
        seed: ISO 8608 random seed (left track first, then right).
        fade_m: ISO 8608 cosine fade-in distance [m] (the vehicle starts
            from its static pose on a flat start).
        path: CSV table of x_m and z_m (or z_mm).
        side: "both", "left" or "right" (the other track is flat).
    """

    kind: str
    height_m: float = 0.0
    length_m: float = 0.5
    shape: str = "cosine"
    start_m: float = 2.0
    spacing_m: float = 3.0
    count: int = 1
    amplitude_m: float = 0.0
    wavelength_m: float | None = None
    frequency_hz: float | None = None
    road_class: str = "C"
    seed: int = 0
    fade_m: float = 5.0
    path: str = ""
    side: str = "both"
    text: str = field(default="", compare=False)

    def to_dict(self):
        """JSON-ready dict (for log.json)."""
        return asdict(self)


def _bad(text, reason):
    return UsageError(f"road '{text}': {reason}")


def parse_road_spec(text):
    """Parse ``kind[:key=value]...`` into a :class:`RoadSpec`.

    Raises UsageError naming the unknown type or key, or the bad value.
    A RoadSpec passes through unchanged.
    """
    if isinstance(text, RoadSpec):
        return text
    text = str(text).strip()
    parts = text.split(":")
    kind = _ALIASES.get(parts[0].strip().lower(), parts[0].strip().lower())
    if kind not in _KEYS:
        raise _bad(text, f"unknown road type '{parts[0]}'; expected one of "
                         f"{', '.join(ROAD_KINDS + tuple(_ALIASES))}")
    values = dict(_DEFAULTS.get(kind, {}))
    for item in parts[1:]:
        key, sep, raw = item.partition("=")
        key = key.strip()
        if not sep:
            raise _bad(text, f"'{item}' is not key=value")
        if key not in _KEYS[kind]:
            raise _bad(text, f"unknown key '{key}' for {kind}; expected one of "
                             f"{', '.join(_KEYS[kind]) or 'none'}")
        name, factor, typ = _KEYS[kind][key]
        try:
            val = typ(raw.strip())
        except ValueError:
            raise _bad(text, f"{key}={raw!r} is not a valid {typ.__name__}") from None
        if typ is float:
            if not math.isfinite(val):
                raise _bad(text, f"{key} must be finite")
            val *= factor
        values[name] = val
    spec = RoadSpec(kind, text=text, **values)
    _validate(spec, text)
    return spec


def _validate(s, text):
    if s.side not in _SIDES:
        raise _bad(text, f"side={s.side!r}; expected one of {', '.join(_SIDES)}")
    if s.kind in ("bump", "bumps"):
        if s.shape not in ("cosine", "haversine", "half_sine", "trapezoid"):
            raise _bad(text, f"unknown bump shape {s.shape!r}")
        if not s.length_m > 0:
            raise _bad(text, "length_m must be > 0")
        if s.kind == "bumps" and not (s.count >= 1 and s.spacing_m >= s.length_m):
            raise _bad(text, "need count >= 1 and spacing_m >= length_m")
    if s.kind in ("step", "ramp") and s.length_m < 0:
        raise _bad(text, "length_m must be >= 0")
    if s.kind == "ramp" and not s.length_m > 0:
        raise _bad(text, "ramp length_m must be > 0")
    if s.kind == "sine":
        if (s.wavelength_m is None) == (s.frequency_hz is None):
            if s.wavelength_m is None and s.frequency_hz is None:
                object.__setattr__(s, "wavelength_m", 5.0)
            else:
                raise _bad(text, "give wavelength_m or frequency_hz, not both")
        for k in ("wavelength_m", "frequency_hz"):
            v = getattr(s, k)
            if v is not None and not v > 0:
                raise _bad(text, f"{k} must be > 0")
    if s.kind == "iso8608":
        if str(s.road_class).upper() not in ROAD_CLASS_GD0:
            raise _bad(text, f"class={s.road_class!r}; expected one of "
                             f"{', '.join(ROAD_CLASS_GD0)}")
        object.__setattr__(s, "road_class", str(s.road_class).upper())
        if s.fade_m < 0:
            raise _bad(text, "fade_m must be >= 0")
    if s.kind == "csv" and not s.path:
        raise _bad(text, "csv needs path=FILE")


def format_road_spec(spec):
    """Canonical text of a RoadSpec (inverse of parse_road_spec)."""
    out = [spec.kind]
    ref = RoadSpec(spec.kind, **_DEFAULTS.get(spec.kind, {}))
    for key, (name, factor, typ) in _KEYS[spec.kind].items():
        val = getattr(spec, name)
        if val is None or val == getattr(ref, name):
            continue
        if typ is float:
            val = f"{val / factor:.9g}"
        out.append(f"{key}={val}")
    return ":".join(out)


# ---------------------------------------------------------------- profiles


class RoadProfile:
    """Height h(x) [m] of one track and its slope dh/dx [-] on the road
    coordinate x [m]. ``breaks`` lists x where the slope (or, in ``jumps``,
    the height) is discontinuous; ``feature_m`` the shortest length to resolve."""

    breaks = ()
    jumps = ()
    feature_m = math.inf

    def height(self, x):
        return np.zeros_like(np.asarray(x, float))

    def slope(self, x):
        return np.zeros_like(np.asarray(x, float))


class _Bumps(RoadProfile):
    def __init__(self, bumps):
        self.bumps = bumps
        self.breaks = tuple(b for p in bumps for b in p.breaks())
        self.feature_m = min(p.length for p in bumps) * (
            0.25 if bumps[0].shape == "trapezoid" else 1.0)

    def height(self, x):
        return sum(p(x) for p in self.bumps)

    def slope(self, x):
        return sum(p.slope(x) for p in self.bumps)


class _Sine(RoadProfile):
    def __init__(self, amplitude, wavelength, start):
        self.a, self.k, self.x0 = amplitude, 2.0 * np.pi / wavelength, start
        self.breaks = (start,)
        self.feature_m = wavelength

    def height(self, x):
        x = np.asarray(x, float)
        return np.where(x >= self.x0, self.a * np.sin(self.k * (x - self.x0)), 0.0)

    def slope(self, x):
        x = np.asarray(x, float)
        return np.where(x >= self.x0, self.a * self.k * np.cos(self.k * (x - self.x0)), 0.0)


class _StepRamp(RoadProfile):
    """Rise by ``height`` from x0 over ``length`` (linear ramp or cosine-
    smoothed step; length 0: a jump at x0)."""

    def __init__(self, height, start, length, smooth):
        self.h, self.x0, self.L, self.smooth = height, start, length, smooth
        if length > 0:
            self.breaks = (start, start + length)
            self.feature_m = length
        else:
            self.jumps = (start,)

    def _xi(self, x):
        x = np.asarray(x, float)
        if self.L == 0:
            return np.where(x >= self.x0, 1.0, 0.0)
        return np.clip((x - self.x0) / self.L, 0.0, 1.0)

    def height(self, x):
        xi = self._xi(x)
        return self.h * (0.5 - 0.5 * np.cos(np.pi * xi) if self.smooth else xi)

    def slope(self, x):
        if self.L == 0:
            return np.zeros_like(np.asarray(x, float))
        xi = self._xi(x)
        inside = (xi > 0) & (xi < 1)
        d = 0.5 * np.pi * np.sin(np.pi * xi) if self.smooth else np.ones_like(xi)
        return np.where(inside, self.h / self.L * d, 0.0)


class _Hermite(RoadProfile):
    """Cubic Hermite through (x_i, h_i, h'_i), flat beyond the ends."""

    def __init__(self, x, h, dh, feature_m):
        self.x, self.h, self.dh = (np.asarray(a, float) for a in (x, h, dh))
        self.feature_m = feature_m
        self.breaks = (float(self.x[0]), float(self.x[-1]))

    def _eval(self, x):
        x = np.asarray(x, float)
        xc = np.clip(x, self.x[0], self.x[-1])
        i = np.clip(np.searchsorted(self.x, xc, side="right") - 1, 0, self.x.size - 2)
        dx = self.x[i + 1] - self.x[i]
        s = (xc - self.x[i]) / dx
        h0, h1, m0, m1 = self.h[i], self.h[i + 1], self.dh[i] * dx, self.dh[i + 1] * dx
        s2, s3 = s * s, s * s * s
        h = (2 * s3 - 3 * s2 + 1) * h0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * h1 \
            + (s3 - s2) * m1
        d = ((6 * s2 - 6 * s) * h0 + (3 * s2 - 4 * s + 1) * m0 + (-6 * s2 + 6 * s) * h1
             + (3 * s2 - 2 * s) * m1) / dx
        inside = (x >= self.x[0]) & (x <= self.x[-1])
        return h, np.where(inside, d, 0.0)

    def height(self, x):
        return self._eval(x)[0]

    def slope(self, x):
        return self._eval(x)[1]


def _iso_track(spec, x_lo, x_hi, rng):
    """ISO 8608 track over [x_lo, x_hi] [m] by inverse FFT.

    Harmonics n_i = i/L (L >= 2 (x_hi - x_lo), so nothing repeats within the
    run), amplitude sqrt(2·integral of G_d over the bin) (the realisation's
    variance is the band variance), phases uniform; then a cosine fade-in
    over [0, fade_m], flat before x = 0 (so every wheel, the rear ones
    behind x = 0, starts on a flat road)."""
    n1, n2 = ISO8608_BAND
    dx = 1.0 / (n2 * _ISO_SAMPLES_PER_WAVELENGTH)
    span = max(x_hi - x_lo, 1.0)
    m = 1 << int(math.ceil(math.log2(2.0 * span / dx)))
    L = m * dx
    dn = 1.0 / L
    i = np.arange(m // 2 + 1)
    n = i * dn
    lo = np.clip(n - dn / 2, n1, n2)
    hi = np.clip(n + dn / 2, n1, n2)
    var = np.zeros(n.size)
    sel = hi > lo
    var[sel] = [band_variance(spec.road_class, (a, b)) for a, b in zip(lo[sel], hi[sel])]
    amp = np.sqrt(2.0 * var)
    phase = rng.uniform(0.0, 2.0 * np.pi, n.size)
    c = amp * np.exp(1j * phase) * (m / 2.0)         # irfft scaling: a_i cos(...)
    h = np.fft.irfft(c, m)
    dh = np.fft.irfft(c * 2j * np.pi * n, m)
    x = x_lo + dx * np.arange(m)
    keep = x <= x_hi + 2 * dx
    x, h, dh = x[keep], h[keep], dh[keep]
    if spec.fade_m > 0:
        xi = np.clip(x / spec.fade_m, 0.0, 1.0)
        s = 0.5 - 0.5 * np.cos(np.pi * xi)
        ds = np.where(xi < 1, 0.5 * np.pi / spec.fade_m * np.sin(np.pi * xi), 0.0)
        h, dh = h * s, dh * s + h * ds
    return _Hermite(x, h, dh, 1.0 / n2)


def _csv_track(spec):
    from scipy.interpolate import PchipInterpolator

    try:
        with open(spec.path) as f:
            names = [c.strip() for c in f.readline().strip().split(",")]
        data = np.loadtxt(spec.path, delimiter=",", skiprows=1, ndmin=2)
    except (OSError, ValueError) as exc:
        raise UsageError(f"road csv {spec.path}: cannot read: {exc}") from None
    if "x_m" not in names or not ({"z_m", "z_mm"} & set(names)):
        raise UsageError(f"road csv {spec.path}: field 'header': need columns x_m and "
                         f"z_m or z_mm, got {', '.join(names)}")
    x = data[:, names.index("x_m")]
    z = data[:, names.index("z_m")] if "z_m" in names else data[:, names.index("z_mm")] * 1e-3
    if x.size < 2 or np.any(np.diff(x) <= 0) or not np.all(np.isfinite(z)):
        raise UsageError(f"road csv {spec.path}: field 'x_m': need >= 2 strictly "
                         "increasing rows with finite heights")
    p = PchipInterpolator(x, z)
    track = _Hermite(x, z, p.derivative()(x), float(np.min(np.diff(x))))
    track.breaks = tuple(x)           # the table's nodes fall on the time grid
    return track


def MakeRoadProfile(spec, side="left", speed_mps=None, x_range=(0.0, 100.0), rng=None):
    """The :class:`RoadProfile` of one track ("left" or "right") of a road.

    ``speed_mps`` turns a sine's frequency into a wavelength; ``x_range``
    [m] is the stretch an ISO 8608 track must cover; ``rng`` draws its
    phases (numpy Generator)."""
    s = parse_road_spec(spec)
    if s.kind != "iso8608" and s.side not in ("both", side):
        return RoadProfile()
    if s.kind == "flat":
        return RoadProfile()
    if s.kind in ("bump", "bumps"):
        count = s.count if s.kind == "bumps" else 1
        return _Bumps([bump_profile(s.height_m, s.length_m, s.start_m + j * s.spacing_m,
                                    s.shape) for j in range(count)])
    if s.kind == "sine":
        wl = s.wavelength_m if s.wavelength_m is not None else speed_mps / s.frequency_hz
        return _Sine(s.amplitude_m, wl, s.start_m)
    if s.kind in ("step", "ramp"):
        return _StepRamp(s.height_m, s.start_m, s.length_m, smooth=s.kind == "step")
    if s.kind == "iso8608":
        return _iso_track(s, *x_range, rng if rng is not None else np.random.default_rng(s.seed))
    return _csv_track(s)


# ---------------------------------------------------------------- sampling


@dataclass
class RoadGrid:
    """A road sampled under each wheel.

    Attributes:
        spec: the RoadSpec.
        speed_mps: V [m/s].
        t: break times [s] (n_t,), strictly increasing.
        z, zdot: heights [m] and rates [m/s] (n_wheels, n_t), right limits.
        z_left, zdot_left: the left limits (differ from z, zdot only at a
            jump or a kink of the profile).
        offsets_m, tracks: per wheel.
    """

    spec: RoadSpec
    speed_mps: float
    t: np.ndarray
    z: np.ndarray
    zdot: np.ndarray
    z_left: np.ndarray
    zdot_left: np.ndarray
    offsets_m: np.ndarray
    tracks: tuple


def _check_run(speed_mps, duration_s):
    if not (isinstance(speed_mps, (int, float)) and math.isfinite(speed_mps)
            and speed_mps >= 0):
        raise UsageError(f"speed: must be a finite number >= 0 m/s, got {speed_mps}")
    if not (isinstance(duration_s, (int, float)) and math.isfinite(duration_s)
            and duration_s > 0):
        raise UsageError(f"duration: must be a finite number > 0 s, got {duration_s}")


def SampleRoad(road, speed_mps, duration_s, wheel_x_offsets_m=(0.0,), tracks=("left",)):
    """Sample a road under each wheel on the playback grid (see the module
    docstring); returns a :class:`RoadGrid`. Deterministic: the ISO 8608
    phases come from the spec's seed (left track, then right)."""
    spec = parse_road_spec(road)
    speed_mps, duration_s = float(speed_mps), float(duration_s)
    _check_run(speed_mps, duration_s)
    offsets = np.atleast_1d(np.asarray(wheel_x_offsets_m, float))
    tracks = tuple(tracks)
    if len(tracks) != offsets.size or any(t not in ("left", "right") for t in tracks):
        raise UsageError(f"tracks: need one of 'left'/'right' per wheel ({offsets.size}), "
                         f"got {tracks}")
    if spec.kind == "sine" and spec.frequency_hz is not None and speed_mps == 0:
        # a shaker: the sine runs in time, x := t (start_m read as seconds)
        v_eff, offsets_eff = 1.0, np.zeros_like(offsets)
    else:
        v_eff, offsets_eff = speed_mps, offsets
    t_end = duration_s * (1.0 + 1e-9)
    x_lo = -float(np.max(offsets_eff))
    x_hi = v_eff * t_end
    rng = np.random.default_rng(spec.seed)
    profiles = {side: MakeRoadProfile(spec, side, v_eff, (x_lo, x_hi), rng)
                for side in ("left", "right")}
    if v_eff == 0:
        t = np.array([0.0, t_end])
        z = np.array([[float(profiles[tr].height(-o))] * 2 for tr, o in zip(tracks, offsets)])
        v = np.zeros_like(z)
        return RoadGrid(spec, speed_mps, t, z, v, z, v, offsets, tracks)
    feature = min(p.feature_m for p in profiles.values())
    dt = min(_MAX_GRID_DT, feature / v_eff / _SAMPLES_PER_FEATURE)
    n = int(math.ceil(t_end / dt))
    if n * offsets.size > _MAX_GRID_POINTS:
        raise UsageError(f"road '{spec.text or spec.kind}': {n} grid points per wheel over "
                         f"{duration_s:g} s; shorten the run or lengthen the features")
    t = np.linspace(0.0, t_end, n + 1)
    # every kink or jump of every wheel becomes a break; jumps get both limits
    kinks, jumps = [], []
    for tr, o in zip(tracks, offsets_eff):
        p = profiles[tr]
        kinks += [(b + o) / v_eff for b in p.breaks]
        jumps += [(b + o) / v_eff for b in p.jumps]
    kinks = [k for k in kinks + jumps if 0.0 < k < t_end]
    t = np.union1d(t, kinks)
    t = t[np.concatenate(([True], np.diff(t) > 1e-9 * max(dt, 1e-12)))]
    # sample on each segment's inside: left/right limits at every break
    eps = 1e-9 * dt
    t_left = np.clip(t - eps, 0.0, None)
    t_right = t + eps
    zl, zr, vl, vr = [], [], [], []
    for tr, o in zip(tracks, offsets_eff):
        p = profiles[tr]
        for tt, hz, hv in ((t_left, zl, vl), (t_right, zr, vr)):
            x = v_eff * tt - o
            hz.append(p.height(x))
            hv.append(v_eff * p.slope(x))
    return RoadGrid(spec, speed_mps, t, np.array(zr), np.array(vr), np.array(zl),
                    np.array(vl), offsets, tracks)


def _piecewise(grid):
    """Cubic Hermite PiecewisePolynomial (n_wheels x 1) through the grid's
    exact heights and rates; cut into pieces at every jump or kink, each
    piece starting from the right limits and ending at the left limits."""
    from pydrake.trajectories import PiecewisePolynomial

    t, z, v, zl, vl = grid.t, grid.z, grid.zdot, grid.z_left, grid.zdot_left
    tol_z = 1e-12 + 1e-9 * float(np.max(np.abs(z), initial=0.0))
    tol_v = 1e-12 + 1e-9 * float(np.max(np.abs(v), initial=0.0))
    cut = np.any((np.abs(zl - z) > tol_z) | (np.abs(vl - v) > tol_v), axis=0)
    cut[0] = cut[-1] = False
    cuts = np.concatenate(([0], np.flatnonzero(cut), [t.size - 1]))
    traj = None
    for a, b in zip(cuts[:-1], cuts[1:]):
        zp = np.column_stack([z[:, a], zl[:, a + 1:b + 1]])
        vp = np.column_stack([v[:, a], vl[:, a + 1:b + 1]])
        piece = PiecewisePolynomial.CubicHermite(t[a:b + 1], zp, vp)
        if traj is None:
            traj = piece
        else:
            traj.ConcatenateInTime(piece)
    return traj


class RoadSource:
    """Road heights, rates and accelerations under each wheel, in a Diagram.

    Made by :func:`MakeRoadSource`. Attributes:
        system: the Drake subsystem (a Diagram) with output ports
            "road_z" [m], "road_zdot" [m/s], "road_zddot" [m/s^2], one
            entry per wheel, and "road_all" (the three stacked).
        grid: the :class:`RoadGrid` it plays back.
        trajectory: the PiecewisePolynomial of z (n_wheels x 1).
    """

    def __init__(self, system, grid, trajectory):
        self.system = system
        self.grid = grid
        self.trajectory = trajectory

    @property
    def num_wheels(self):
        return self.grid.offsets_m.size

    def GetOutputPort(self, name):
        return self.system.GetOutputPort(name)

    def heights(self, t):
        """z [m] per wheel at time t [s] (the played-back spline)."""
        return self.trajectory.value(float(t)).ravel()


def MakeRoadSource(builder, road, speed_mps, duration_s, wheel_x_offsets_m=(0.0,),
                   tracks=("left",), name="road"):
    """Add a road source to ``builder`` and return a :class:`RoadSource`.

    Args:
        builder: a DiagramBuilder.
        road: a RoadSpec or its text (see the module docstring).
        speed_mps: forward speed V >= 0 [m/s].
        duration_s: run length > 0 [s]; the road is sampled over [0, duration]
            and held (zero rates) beyond.
        wheel_x_offsets_m: distance of each wheel behind the foremost one [m]
            (the rear wheels see the road wheelbase/V later).
        tracks: "left" or "right" per wheel.
        name: the subsystem's name.

    Output ports of ``.system`` (vectors, one entry per wheel, in the order
    given): "road_z" [m], "road_zdot" [m/s], "road_zddot" [m/s^2]; and
    "road_all" = [z; zdot; zddot] (3 n_wheels, no demultiplexer: the
    cheapest feed for a LinearSystem).
    Raises UsageError for a bad spec, speed or duration.
    """
    from pydrake.systems.framework import DiagramBuilder
    from pydrake.systems.primitives import Demultiplexer, TrajectorySource

    grid = SampleRoad(road, speed_mps, duration_s, wheel_x_offsets_m, tracks)
    traj = _piecewise(grid)
    nw = grid.offsets_m.size
    sub = DiagramBuilder()
    src = sub.AddSystem(TrajectorySource(traj, output_derivative_order=2,
                                         zero_derivatives_beyond_limits=True))
    src.set_name(f"{name}_trajectory")
    demux = sub.AddSystem(Demultiplexer([nw, nw, nw]))
    sub.Connect(src.get_output_port(), demux.get_input_port())
    for k, port in enumerate(("road_z", "road_zdot", "road_zddot")):
        sub.ExportOutput(demux.get_output_port(k), port)
    sub.ExportOutput(src.get_output_port(), "road_all")
    system = builder.AddSystem(sub.Build())
    system.set_name(name)
    return RoadSource(system, grid, traj)
