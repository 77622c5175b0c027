"""Metrics of a simulation log: ISO 2631-1 comfort of the body acceleration,
peaks, settling time, suspension travel, dynamic tyre load, lift-off.

All take uniformly sampled signals (SI) and return plain floats or a
:class:`LogMetrics` dataclass.
"""

from dataclasses import asdict, dataclass
import math

import numpy as np

from drake_susp.core.errors import UsageError
from drake_susp.ride.iso2631 import comfort_metrics

__all__ = [
    "LogMetrics",
    "settling_time",
    "rms",
    "peak_abs",
    "dynamic_load_rms",
    "lifted_fraction",
    "ComputeLogMetrics",
]

#: Default settling band: 2 % of the largest deviation from the final value.
SETTLING_BAND_FRACTION = 0.02


def rms(x):
    """Root mean square of a signal (rectangle rule on uniform samples)."""
    x = np.asarray(x, float)
    return float(np.sqrt(np.mean(x**2)))


def peak_abs(x):
    """max |x|."""
    return float(np.max(np.abs(np.asarray(x, float))))


def settling_time(t, x, band=None, band_fraction=SETTLING_BAND_FRACTION, final=None, t0=None):
    """Time [s] after which x stays within ``band`` of its final value.

    Args:
        t, x: uniformly sampled signal.
        band: absolute half-width (signal unit); default band_fraction
            times the largest |x - final| after t0.
        final: the settled value (default: x at the last sample).
        t0: start of the search [s] (default t[0]); the result is measured
            from t0.
    Returns the time from t0 to the first sample after the last one outside
    the band (0 if x never leaves it), or nan if the last sample is outside.
    """
    t = np.asarray(t, float)
    x = np.asarray(x, float)
    t0 = t[0] if t0 is None else float(t0)
    sel = t >= t0
    t, x = t[sel], x[sel]
    final = x[-1] if final is None else float(final)
    dev = np.abs(x - final)
    if band is None:
        band = band_fraction * float(np.max(dev))
    outside = np.flatnonzero(dev > band)
    if outside.size == 0:
        return 0.0
    k = outside[-1]
    return math.nan if k == t.size - 1 else float(t[k + 1] - t0)


def dynamic_load_rms(force, static=None):
    """RMS of the dynamic tyre load F - F_static [N] (F_static: the given
    static load, default the mean of F)."""
    f = np.asarray(force, float)
    return rms(f - (np.mean(f) if static is None else float(static)))


def lifted_fraction(in_contact):
    """Fraction [-] of samples with the tyre off the road (flag < 0.5)."""
    c = np.asarray(in_contact, float)
    return float(np.mean(c < 0.5))


@dataclass
class LogMetrics:
    """Metrics of one simulation (SI).

    Attributes:
        a_w_mps2: ISO 2631-1 Wk-weighted RMS body acceleration [m/s^2].
        vdv_mps175: vibration dose value of the Wk-weighted signal [m/s^1.75].
        crest_factor: of the weighted signal [-].
        comfort: ISO 2631-1 Annex C label.
        peak_accel_mps2: max |body acceleration| (unweighted) [m/s^2].
        settling_time_s: of the settle signal (nan: not settled; None: not asked).
        settling_band: the band used (signal unit).
        travel_min_m, travel_max_m: suspension travel range [m] (per wheel dict).
        tyre_load_rms_N: RMS dynamic tyre load [N] (per wheel dict).
        lifted_fraction: fraction of time off the road (per wheel dict).
    """

    a_w_mps2: float
    vdv_mps175: float
    crest_factor: float
    comfort: str
    peak_accel_mps2: float
    settling_time_s: float | None
    settling_band: float | None
    travel_min_m: dict
    travel_max_m: dict
    tyre_load_rms_N: dict
    lifted_fraction: dict

    def to_dict(self):
        return asdict(self)


def _col(log, name):
    if name not in log.columns:
        raise UsageError(f"metrics: no column {name!r} in the log "
                         f"(have {', '.join(log.columns)})")
    return log.columns[name]


def ComputeLogMetrics(log, body_accel, travel=(), tyre_force=(), in_contact=(),
                      static_tyre_load=None, settle=None, settle_band=None, settle_t0=None):
    """Metrics of a SimulationLog from the named columns.

    Args:
        body_accel: column of the vertical body acceleration [m/s^2].
        travel, tyre_force, in_contact: columns per wheel (same order).
        static_tyre_load: per-wheel static loads [N] (default: the means).
        settle: column whose settling time to report (or None).
        settle_band: absolute band for it (default 2 % of its largest deviation).
        settle_t0: start of the settling search [s].
    """
    t = log.t_s
    a = _col(log, body_accel)
    cm = comfort_metrics(t, a, "Wk")
    static = list(static_tyre_load) if static_tyre_load is not None else [None] * len(tyre_force)
    st, band = None, None
    if settle is not None:
        x = _col(log, settle)
        sel = t >= (t[0] if settle_t0 is None else settle_t0)
        dev = np.abs(x[sel] - x[sel][-1])
        band = float(settle_band) if settle_band is not None else \
            SETTLING_BAND_FRACTION * float(np.max(dev))
        st = settling_time(t, x, band=band, t0=settle_t0)
    return LogMetrics(
        a_w_mps2=cm.a_w, vdv_mps175=cm.vdv, crest_factor=cm.crest_factor, comfort=cm.label,
        peak_accel_mps2=peak_abs(a), settling_time_s=st, settling_band=band,
        travel_min_m={c: float(np.min(_col(log, c))) for c in travel},
        travel_max_m={c: float(np.max(_col(log, c))) for c in travel},
        tyre_load_rms_N={c: dynamic_load_rms(_col(log, c), s)
                         for c, s in zip(tyre_force, static)},
        lifted_fraction={c: lifted_fraction(_col(log, c)) for c in in_contact},
    )
