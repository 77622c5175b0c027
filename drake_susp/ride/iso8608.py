"""Road roughness after ISO 8608: class PSDs, temporal PSD, profile synthesis.

Units: spatial frequency n in cycle/m, angular spatial frequency Omega in
rad/m, temporal frequency f in Hz, speed V in m/s, heights in m.

- Displacement PSD (one-sided): G_d(n) = G_d(n0)·(n/n0)^-w, n0 = 0.1 cycle/m,
  w = 2 (the ISO waviness), in m^3 (= m^2 per cycle/m).
- Angular PSD: Phi(Omega) = G_d(n)/(2*pi) at Omega = 2*pi*n, in m^3/rad.
- Temporal PSD at speed V: G_d(f) = G_d(n)/V with n = f/V, in m^2/Hz.

The class values G_d(n0) are the *geometric means* of the classes; the class
limits lie halfway between neighbouring means on a log scale (a factor 2
either side). Some public generators wrongly use the upper limit as the class
value (e.g. 32e-6 m^3 for class A); we do not.
"""

from dataclasses import dataclass

import numpy as np

from drake_susp.core.errors import SuspensionDataError

__all__ = [
    "N0",
    "ROAD_CLASS_GD0",
    "ISO8608_BAND",
    "class_limits",
    "road_class_from_gd0",
    "displacement_psd",
    "angular_psd",
    "temporal_psd",
    "band_variance",
    "HarmonicRoadProfile",
    "random_road_profile",
    "synthesize_profile",
]

_SOURCE = "ISO 8608"

#: Reference spatial frequency n0 [cycle/m] (ISO 8608).
N0 = 0.1

# ISO 8608:2016, Table (degree of roughness): geometric-mean class values
# G_d(n0) in 1e-6 m^3, at n0 = 0.1 cycle/m. Consecutive classes differ by 4x.
_CLASS_GD0_1E6 = {
    "A": 16.0,
    "B": 64.0,
    "C": 256.0,
    "D": 1024.0,
    "E": 4096.0,
    "F": 16384.0,
    "G": 65536.0,
    "H": 262144.0,
}

#: Road class letter -> G_d(n0) [m^3] (geometric mean of the class).
ROAD_CLASS_GD0 = {k: v * 1e-6 for k, v in _CLASS_GD0_1E6.items()}

#: Usual synthesis band [cycle/m] (wavelengths ~91 m down to ~0.35 m).
ISO8608_BAND = (0.011, 2.83)

# Ratio between consecutive class values; the limits sit at sqrt of it.
_CLASS_RATIO = 4.0


def _gd0(road_class):
    """G_d(n0) [m^3] of a class letter (case-insensitive) or a positive number."""
    if isinstance(road_class, str):
        key = road_class.strip().upper()
        if key not in ROAD_CLASS_GD0:
            raise SuspensionDataError(
                _SOURCE, "road_class",
                f"unknown road class {road_class!r}; expected one of "
                f"{', '.join(ROAD_CLASS_GD0)} or a G_d(n0) value in m^3")
        return ROAD_CLASS_GD0[key]
    try:
        value = float(road_class)
    except (TypeError, ValueError):
        raise SuspensionDataError(
            _SOURCE, "road_class",
            f"unknown road class {road_class!r}; expected a letter A..H or a "
            "G_d(n0) value in m^3") from None
    if not np.isfinite(value) or value <= 0.0:
        raise SuspensionDataError(
            _SOURCE, "road_class", f"G_d(n0) must be positive and finite, got {value!r}")
    return value


def _positive(values, field):
    arr = np.asarray(values, dtype=float)
    if not np.all(np.isfinite(arr)) or np.any(arr <= 0.0):
        raise SuspensionDataError(_SOURCE, field, "must be positive and finite")
    return arr


def _band(n_band):
    try:
        n1, n2 = (float(v) for v in n_band)
    except (TypeError, ValueError):
        raise SuspensionDataError(
            _SOURCE, "n_band", f"expected (n_low, n_high) in cycle/m, got {n_band!r}") from None
    if not (0.0 < n1 < n2 < np.inf):
        raise SuspensionDataError(
            _SOURCE, "n_band", f"need 0 < n_low < n_high, got ({n1}, {n2})")
    return n1, n2


def class_limits(road_class):
    """(lower, upper) limits of G_d(n0) [m^3] for a class letter.

    The limits are halfway between neighbouring class values on a log scale,
    i.e. G_d(n0)/2 and 2·G_d(n0), so the class value is their geometric mean.
    ISO 8608 leaves the lower limit of A and the upper limit of H open; we
    extend the same factor-2 pattern there (8e-6 and 524288e-6 m^3).
    """
    if not isinstance(road_class, str):
        raise SuspensionDataError(
            _SOURCE, "road_class", f"class limits need a class letter A..H, got {road_class!r}")
    g = _gd0(road_class)
    half = np.sqrt(_CLASS_RATIO)
    return float(g / half), float(g * half)


def road_class_from_gd0(gd0):
    """Class letter whose limits contain G_d(n0) [m^3] (nearest on a log scale)."""
    g = float(_positive(gd0, "gd0"))
    letters = list(ROAD_CLASS_GD0)
    logs = np.log([ROAD_CLASS_GD0[k] for k in letters])
    return letters[int(np.argmin(np.abs(logs - np.log(g))))]


def displacement_psd(n, road_class, waviness=2.0):
    """One-sided displacement PSD G_d(n) [m^3] at spatial frequency n [cycle/m] (n > 0)."""
    n = _positive(n, "n")
    return _gd0(road_class) * (n / N0) ** (-float(waviness))


def angular_psd(omega, road_class, waviness=2.0):
    """Angular displacement PSD Phi(Omega) = G_d(Omega/2pi)/(2pi) [m^3/rad], Omega in rad/m.

    For class A this gives Phi(Omega0 = 1 rad/m) ~ 1e-6 m^3, the ISO value.
    """
    omega = _positive(omega, "omega")
    return displacement_psd(omega / (2.0 * np.pi), road_class, waviness) / (2.0 * np.pi)


def temporal_psd(f, road_class, speed, waviness=2.0):
    """Temporal PSD G_d(f) = G_d(n)/V [m^2/Hz] of the height seen at speed V [m/s], n = f/V."""
    speed = float(_positive(speed, "speed"))
    f = _positive(f, "f")
    return displacement_psd(f / speed, road_class, waviness) / speed


def band_variance(road_class, n_band=ISO8608_BAND, waviness=2.0):
    """Height variance [m^2] = integral of G_d(n) dn over n_band [cycle/m], closed form."""
    n1, n2 = _band(n_band)
    w = float(waviness)
    g = _gd0(road_class)
    if np.isclose(w, 1.0):
        return g * N0 * np.log(n2 / n1)
    return g * N0**w * (n2 ** (1.0 - w) - n1 ** (1.0 - w)) / (1.0 - w)


@dataclass(frozen=True, eq=False)
class HarmonicRoadProfile:
    """Fixed realisation h(x) = sum_i a_i·cos(2*pi*n_i*x + phi_i) of a road [m].

    Attributes:
        n: spatial frequencies n_i [cycle/m].
        amplitude: a_i = sqrt(2·G_d(n_i)·dn) [m].
        phase: phi_i [rad].
    Callable on x [m] (any shape); ``slope(x)`` is dh/dx [-].
    """

    n: np.ndarray
    amplitude: np.ndarray
    phase: np.ndarray

    # Max elements of the (x, term) work array per chunk (memory bound).
    _CHUNK = 2_000_000

    def _sum(self, x, fn, weights):
        x = np.asarray(x, dtype=float)
        flat = x.ravel()
        out = np.empty_like(flat)
        step = max(1, self._CHUNK // max(1, self.n.size))
        k = 2.0 * np.pi * self.n
        for start in range(0, flat.size, step):
            arg = np.multiply.outer(flat[start:start + step], k) + self.phase
            out[start:start + step] = fn(arg) @ weights
        return out.reshape(x.shape)

    def __call__(self, x):
        return self._sum(x, np.cos, self.amplitude)

    def slope(self, x):
        """dh/dx [-] at x [m]."""
        return self._sum(x, np.sin, -2.0 * np.pi * self.n * self.amplitude)

    @property
    def variance(self):
        """Variance of the realisation over a long distance [m^2] = sum a_i^2/2."""
        return float(np.sum(self.amplitude**2) / 2.0)


def random_road_profile(road_class, rng=None, n_band=ISO8608_BAND, n_terms=1000,
                        waviness=2.0):
    """Draw one ISO 8608 profile as a :class:`HarmonicRoadProfile`.

    The band is split into ``n_terms`` equal bins of width dn; each bin gets
    one harmonic at the geometric mean n_i of its edges, with amplitude
    sqrt(2·G_d(n_i)·dn) and a phase uniform on [0, 2*pi). For w = 2 this
    choice makes G_d(n_i)·dn equal to the exact bin integral, so the variance
    of the realisation is exactly ``band_variance`` (no midpoint bias).

    Args:
        rng: None, an int seed or a numpy Generator.
    """
    n1, n2 = _band(n_band)
    n_terms = int(n_terms)
    if n_terms < 1:
        raise SuspensionDataError(_SOURCE, "n_terms", f"must be >= 1, got {n_terms}")
    rng = np.random.default_rng(rng)
    edges = np.linspace(n1, n2, n_terms + 1)
    dn = edges[1] - edges[0]
    n = np.sqrt(edges[:-1] * edges[1:])
    amplitude = np.sqrt(2.0 * displacement_psd(n, road_class, waviness) * dn)
    phase = rng.uniform(0.0, 2.0 * np.pi, n_terms)
    return HarmonicRoadProfile(n=n, amplitude=amplitude, phase=phase)


def synthesize_profile(x, road_class, rng=None, n_band=ISO8608_BAND, n_terms=1000):
    """Heights h(x) [m] of one random ISO 8608 profile at positions x [m].

    h(x) = sum_i sqrt(2·G_d(n_i)·dn)·cos(2*pi*n_i*x + phi_i); see
    :func:`random_road_profile` (use it directly when the same realisation
    must be evaluated again).
    """
    return random_road_profile(road_class, rng, n_band, n_terms)(x)
