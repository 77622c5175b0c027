"""Whole-body vibration comfort after ISO 2631-1: frequency weightings, metrics.

W(s) = H_h·H_l·H_t·H_s with s = j*2*pi*f, omega_i = 2*pi*f_i:

- high pass   H_h = s^2/(s^2 + sqrt2·w1·s + w1^2)
- low pass    H_l = w2^2/(s^2 + sqrt2·w2·s + w2^2)
- transition  H_t = (1 + s/w3)/(1 + s/(Q4·w4) + s^2/w4^2)
- upward step H_s = [(1 + s/(Q5·w5) + s^2/w5^2)/(1 + s/(Q6·w6) + s^2/w6^2)]·(w5/w6)^2

An infinite f3 drops the zero of H_t; infinite f5 = f6 make H_s = 1.
Accelerations are in m/s^2, frequencies in Hz, time in s.
"""

from dataclasses import dataclass, field
import math

import numpy as np
from scipy import signal

from drake_susp.core.errors import SuspensionDataError

__all__ = [
    "WeightingParameters",
    "WEIGHTINGS",
    "COMFORT_BANDS",
    "RUNNING_RMS_TAU_S",
    "CREST_FACTOR_LIMIT",
    "weighting_response",
    "weighting_filter",
    "weight_time_signal",
    "weighted_rms_from_psd",
    "ComfortMetrics",
    "comfort_metrics",
    "comfort_label",
]

_SOURCE = "ISO 2631-1"
_INF = math.inf


@dataclass(frozen=True)
class WeightingParameters:
    """Corner frequencies [Hz] and quality factors [-] of one weighting."""

    f1: float
    f2: float
    f3: float
    f4: float
    q4: float
    f5: float = _INF
    q5: float = 1.0
    f6: float = _INF
    q6: float = 1.0
    description: str = ""


# ISO 2631-1:1997, Table A.2 (parameters of the transfer functions); the same
# values appear in ISO 8041. "inf" marks the terms the standard omits.
WEIGHTINGS = {
    "Wk": WeightingParameters(0.4, 100.0, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91,
                              "vertical (z), seat / standing / recumbent"),
    "Wd": WeightingParameters(0.4, 100.0, 2.0, 2.0, 0.63,
                              description="horizontal (x, y), seat / standing"),
    "Wf": WeightingParameters(0.08, 0.63, _INF, 0.25, 0.86, 0.0625, 0.80, 0.10, 0.80,
                              "motion sickness (z)"),
}

# ISO 2631-1:1997, Annex C.2.3: likely reactions to overall weighted RMS
# acceleration a_w [m/s^2] in public transport. The bands overlap on purpose.
COMFORT_BANDS = (
    (0.0, 0.315, "not uncomfortable"),
    (0.315, 0.63, "a little uncomfortable"),
    (0.5, 1.0, "fairly uncomfortable"),
    (0.8, 1.6, "uncomfortable"),
    (1.25, 2.5, "very uncomfortable"),
    (2.0, _INF, "extremely uncomfortable"),
)

#: Integration time of the running RMS [s] (ISO 2631-1, 6.3.1, "1 s recommended").
RUNNING_RMS_TAU_S = 1.0
#: Crest factor above which the basic (RMS) method alone is not enough (6.2.1).
CREST_FACTOR_LIMIT = 9.0


def _params(name):
    if name not in WEIGHTINGS:
        raise SuspensionDataError(
            _SOURCE, "weighting",
            f"unknown frequency weighting {name!r}; expected one of {', '.join(WEIGHTINGS)}")
    return WEIGHTINGS[name]


def _sections(name):
    """(num, den) polynomials in s (highest power first) of H_h, H_l, H_t, H_s."""
    p = _params(name)
    w = {k: 2.0 * np.pi * getattr(p, k) for k in ("f1", "f2", "f3", "f4", "f5", "f6")}
    r2 = np.sqrt(2.0)
    sections = [
        ([1.0, 0.0, 0.0], [1.0, r2 * w["f1"], w["f1"] ** 2]),
        ([w["f2"] ** 2], [1.0, r2 * w["f2"], w["f2"] ** 2]),
    ]
    num_t = [1.0] if math.isinf(w["f3"]) else [1.0 / w["f3"], 1.0]
    sections.append((num_t, [1.0 / w["f4"] ** 2, 1.0 / (p.q4 * w["f4"]), 1.0]))
    if not (math.isinf(w["f5"]) and math.isinf(w["f6"])):
        gain = (w["f5"] / w["f6"]) ** 2
        sections.append((
            [gain / w["f5"] ** 2, gain / (p.q5 * w["f5"]), gain],
            [1.0 / w["f6"] ** 2, 1.0 / (p.q6 * w["f6"]), 1.0],
        ))
    return sections


def weighting_response(f, name):
    """Complex W(j*2*pi*f) [-] of weighting ``name`` ('Wk', 'Wd', 'Wf') at f [Hz]."""
    s = 2j * np.pi * np.asarray(f, dtype=float)
    out = np.ones_like(s)
    for num, den in _sections(name):
        out = out * np.polyval(num, s) / np.polyval(den, s)
    return out


def weighting_filter(name):
    """(num, den) coefficients in s, highest power first, of W(s) (scipy.signal form).

    den is monic. Usable with ``scipy.signal.freqs``/``lti``.
    """
    num, den = np.array([1.0]), np.array([1.0])
    for n_s, d_s in _sections(name):
        num = np.polymul(num, n_s)
        den = np.polymul(den, d_s)
    lead = den[0]
    return num / lead, den / lead


def _sample_rate(t):
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or t.size < 2:
        raise SuspensionDataError(_SOURCE, "t", "need a 1-D time vector with >= 2 samples")
    dt = np.diff(t)
    step = (t[-1] - t[0]) / (t.size - 1)
    if step <= 0.0 or np.max(np.abs(dt - step)) > 1e-6 * step:
        raise SuspensionDataError(_SOURCE, "t", "samples must be uniform and increasing")
    return 1.0 / step


def _sos(name, fs):
    """Second-order sections of the bilinear (Tustin) discretisation at fs [Hz]."""
    zeros, poles, gain = [], [], 1.0
    for num, den in _sections(name):
        z, p, k = signal.tf2zpk(num, den)
        zeros.extend(z)
        poles.extend(p)
        gain *= k
    zd, pd, kd = signal.bilinear_zpk(np.array(zeros), np.array(poles), gain, fs)
    return signal.zpk2sos(zd, pd, kd)


def weight_time_signal(t, a, name):
    """Frequency-weighted acceleration [m/s^2] of a uniformly sampled signal.

    The analogue W(s) is discretised by the bilinear transform (per pole/zero,
    as second-order sections) and run causally from rest, as an instrument
    would. Frequencies are warped by tan(pi f/fs)/(pi f/fs); keep fs well above
    2·f2 (e.g. >= 500 Hz for Wk/Wd) when content near f2 matters.
    ``a`` may be (n,) or (n, k) (filtered along axis 0).
    """
    fs = _sample_rate(t)
    a = np.asarray(a, dtype=float)
    if a.shape[0] != np.asarray(t).size:
        raise SuspensionDataError(_SOURCE, "a", "length must match t")
    return signal.sosfilt(_sos(name, fs), a, axis=0)


def weighted_rms_from_psd(f, accel_psd, name):
    """a_w = sqrt(integral |W(f)|^2·S(f) df) [m/s^2] from a one-sided PSD S [(m/s^2)^2/Hz].

    Trapezoidal rule on the given f grid [Hz]; ``accel_psd`` (n_f,) or (n_f, k).
    """
    f = np.asarray(f, dtype=float)
    s = np.asarray(accel_psd, dtype=float)
    w2 = np.abs(weighting_response(f, name)) ** 2
    if s.ndim > 1:
        w2 = w2.reshape((-1,) + (1,) * (s.ndim - 1))
    return np.sqrt(np.trapezoid(w2 * s, f, axis=0))


def comfort_label(a_w):
    """Reaction label(s) for a_w [m/s^2] from ISO 2631-1 Annex C.

    The bands overlap; in an overlap both labels are joined by " / "
    (e.g. 0.55 -> "a little uncomfortable / fairly uncomfortable").
    A band includes its lower bound and excludes its upper bound.
    """
    a_w = float(a_w)
    if not np.isfinite(a_w) or a_w < 0.0:
        raise SuspensionDataError(_SOURCE, "a_w", f"must be finite and >= 0, got {a_w!r}")
    return " / ".join(label for lo, hi, label in COMFORT_BANDS if lo <= a_w < hi)


@dataclass
class ComfortMetrics:
    """ISO 2631-1 metrics of one weighted acceleration record.

    Attributes:
        a_w: weighted RMS acceleration [m/s^2].
        crest_factor: peak |a_w(t)| / a_w [-]; above 9 use VDV/MTVV too.
        vdv: vibration dose value (integral a_w^4 dt)^(1/4) [m/s^1.75].
        mtvv: maximum transient vibration value, max of running RMS [m/s^2].
        running_rms: running RMS over tau at each sample [m/s^2].
        tau_s: running-RMS integration time [s].
        weighting: weighting used (None if the input was already weighted).
        label: comfort reaction label (see :func:`comfort_label`).
        weighted: the weighted acceleration signal [m/s^2].
    """

    a_w: float
    crest_factor: float
    vdv: float
    mtvv: float
    running_rms: np.ndarray = field(repr=False)
    tau_s: float
    weighting: str | None
    label: str
    weighted: np.ndarray = field(repr=False)


def _running_rms(aw, fs, tau):
    """sqrt((1/tau)·integral_{t-tau}^{t} a_w^2) per sample, a_w = 0 before the record."""
    n_win = max(1, int(round(tau * fs)))
    csum = np.concatenate(([0.0], np.cumsum(aw**2)))
    idx = np.arange(1, aw.size + 1)
    window = csum[idx] - csum[np.maximum(idx - n_win, 0)]
    return np.sqrt(np.maximum(window, 0.0) / n_win)


def comfort_metrics(t, a, name="Wk", tau_s=RUNNING_RMS_TAU_S):
    """ISO 2631-1 comfort metrics of an acceleration record a(t) [m/s^2].

    ``name`` is the weighting ('Wk', 'Wd', 'Wf'), or None when ``a`` is
    already weighted. Integrals use the rectangle rule (sum·dt); the running
    RMS uses linear integration over ``tau_s`` (zero before the record).
    """
    fs = _sample_rate(t)
    a = np.asarray(a, dtype=float)
    if a.ndim != 1 or a.size != np.asarray(t).size:
        raise SuspensionDataError(_SOURCE, "a", "need a 1-D signal matching t")
    aw = a if name is None else weight_time_signal(t, a, name)
    dt = 1.0 / fs
    rms = float(np.sqrt(np.mean(aw**2)))
    running = _running_rms(aw, fs, float(tau_s))
    return ComfortMetrics(
        a_w=rms,
        crest_factor=float(np.max(np.abs(aw)) / rms) if rms > 0.0 else math.nan,
        vdv=float(np.sum(aw**4) * dt) ** 0.25,
        mtvv=float(np.max(running)),
        running_rms=running,
        tau_s=float(tau_s),
        weighting=name,
        label=comfort_label(rms),
        weighted=aw,
    )
