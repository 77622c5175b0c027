"""ISO 2631-1 weightings and comfort metrics."""

import numpy as np
import pytest
from scipy import integrate, signal

from drake_susp.core.errors import SuspensionDataError
from drake_susp.ride.iso2631 import (
    WEIGHTINGS,
    comfort_label,
    comfort_metrics,
    weight_time_signal,
    weighted_rms_from_psd,
    weighting_filter,
    weighting_response,
)

# ISO 2631-1:1997 Table 3, weighting factors x1000 at the nominal third-octave
# band centres (as reproduced in public sources).
TABLE3_WK = {0.1: 31.2, 0.5: 418, 1.0: 482, 1.6: 494, 2.5: 631, 4.0: 967, 5.0: 1039,
             6.3: 1054, 8.0: 1036, 10.0: 988, 12.5: 902, 16.0: 768, 20.0: 636,
             31.5: 405, 80.0: 132}
TABLE3_WD = {0.5: 853, 1.0: 1011, 2.0: 890, 4.0: 512, 8.0: 253, 16.0: 125}
TABLE3_WF = {0.05: 157, 0.1: 695, 0.16: 1006, 0.25: 854, 0.5: 224, 1.0: 23.5}


def _magnitude_by_hand(f, p):
    """|W| from the real-valued magnitude forms of H_h, H_l, H_t, H_s (test-side route)."""
    f = np.asarray(f, float)
    hh = f**2 / np.sqrt((f**2 - p.f1**2) ** 2 + 2 * p.f1**2 * f**2)
    hl = p.f2**2 / np.sqrt((f**2 - p.f2**2) ** 2 + 2 * p.f2**2 * f**2)
    num_t = 1.0 if np.isinf(p.f3) else np.sqrt(1 + (f / p.f3) ** 2)
    ht = num_t / np.sqrt((1 - (f / p.f4) ** 2) ** 2 + (f / (p.q4 * p.f4)) ** 2)
    if np.isinf(p.f5):
        hs = 1.0
    else:
        hs = (np.sqrt((1 - (f / p.f5) ** 2) ** 2 + (f / (p.q5 * p.f5)) ** 2)
              / np.sqrt((1 - (f / p.f6) ** 2) ** 2 + (f / (p.q6 * p.f6)) ** 2)
              * (p.f5 / p.f6) ** 2)
    return hh * hl * ht * hs


@pytest.mark.parametrize("name, table", [("Wk", TABLE3_WK), ("Wd", TABLE3_WD),
                                         ("Wf", TABLE3_WF)])
def test_weighting_matches_iso_table(name, table):
    f = np.array(list(table))
    expected = np.array(list(table.values())) / 1000.0
    assert np.abs(weighting_response(f, name)) == pytest.approx(expected, rel=5e-3)


def test_wk_sanity_points():
    mag = lambda f: float(np.abs(weighting_response(f, "Wk")))  # noqa: E731
    assert mag(1.0) == pytest.approx(0.48, rel=0.05)
    assert mag(16.0) == pytest.approx(0.77, rel=0.05)
    plateau = np.abs(weighting_response(np.linspace(5.0, 8.0, 31), "Wk"))
    assert np.all((plateau > 0.95) & (plateau < 1.07))


@pytest.mark.parametrize("name", sorted(WEIGHTINGS))
def test_polynomial_and_product_forms_agree(name):
    f = np.logspace(-2, 3, 400)
    num, den = weighting_filter(name)
    assert den[0] == 1.0
    _, h = signal.freqs(num, den, worN=2 * np.pi * f)
    direct = weighting_response(f, name)
    assert h == pytest.approx(direct, rel=1e-9)
    assert np.abs(direct) == pytest.approx(_magnitude_by_hand(f, WEIGHTINGS[name]), rel=1e-9)


def test_unknown_weighting_is_named():
    with pytest.raises(SuspensionDataError, match="'Wz'") as err:
        weighting_response(1.0, "Wz")
    assert isinstance(err.value, ValueError)


FS = 1000.0  # [Hz]


def _sine(freq, amp, duration):
    t = np.arange(0.0, duration, 1.0 / FS)
    return t, amp * np.sin(2 * np.pi * freq * t)


@pytest.mark.parametrize("freq", [1.0, 4.0, 16.0])
def test_weighted_rms_of_sine(freq):
    amp = 1.3
    t, a = _sine(freq, amp, 30.0)
    aw = weight_time_signal(t, a, "Wk")
    steady = t > 8.0  # past the 0.4 Hz high-pass transient
    rms = np.sqrt(np.mean(aw[steady] ** 2))
    expected = abs(weighting_response(freq, "Wk")) * amp / np.sqrt(2)
    assert rms == pytest.approx(expected, rel=3e-3)
    # Whole-record metric, start-up transient included.
    assert comfort_metrics(t, a, "Wk").a_w == pytest.approx(expected, rel=0.02)


def test_vdv_running_rms_and_crest_of_sine():
    freq, amp, duration = 4.3, 0.9, 20.0
    t, a = _sine(freq, amp, duration)
    m = comfort_metrics(t, a, name=None)
    assert m.a_w == pytest.approx(amp / np.sqrt(2), rel=1e-3)
    # integral (A sin)^4 dt = 3 A^4 T / 8
    assert m.vdv == pytest.approx((3 * amp**4 * duration / 8) ** 0.25, rel=1e-3)
    assert m.crest_factor == pytest.approx(np.sqrt(2), rel=1e-3)
    # The running RMS of a sine deviates from a_w by at most 1/(4 pi f tau).
    bound = 1.0 / (4 * np.pi * freq * m.tau_s) + 1e-3
    full = t >= m.tau_s
    assert np.max(np.abs(m.running_rms[full] / m.a_w - 1.0)) < bound
    assert m.mtvv == pytest.approx(m.a_w, rel=bound)
    assert m.running_rms.shape == t.shape


def test_vdv_of_weighted_sine():
    freq, amp, duration = 6.3, 1.0, 60.0
    t, a = _sine(freq, amp, duration)
    m = comfort_metrics(t, a, "Wk")
    amp_w = abs(weighting_response(freq, "Wk")) * amp
    assert m.vdv == pytest.approx((3 * amp_w**4 * duration / 8) ** 0.25, rel=0.01)


def test_psd_route_matches_time_route_for_noise():
    rng = np.random.default_rng(0)
    t = np.arange(0.0, 200.0, 1.0 / FS)
    a = rng.normal(0.0, 1.0, t.size)
    b, a_lp = signal.butter(4, 30.0, fs=FS)  # band-limit the noise to ~30 Hz
    a = signal.lfilter(b, a_lp, a)
    f, s = signal.welch(a, fs=FS, nperseg=8192)
    band = f > 0
    from_psd = weighted_rms_from_psd(f[band], s[band], "Wk")
    from_time = comfort_metrics(t, a, "Wk").a_w
    assert from_psd == pytest.approx(from_time, rel=0.03)


def test_weighted_rms_from_flat_psd():
    s0, fa, fb = 0.02, 2.0, 20.0
    f = np.linspace(fa, fb, 20001)
    ref = np.sqrt(s0 * integrate.quad(
        lambda x: abs(weighting_response(x, "Wk")) ** 2, fa, fb, limit=200)[0])
    assert weighted_rms_from_psd(f, np.full_like(f, s0), "Wk") == pytest.approx(ref, rel=1e-6)
    two = weighted_rms_from_psd(f, np.column_stack([np.full_like(f, s0)] * 2), "Wk")
    assert two == pytest.approx([ref, ref], rel=1e-6)


def test_comfort_labels():
    assert comfort_label(0.2) == "not uncomfortable"
    assert comfort_label(0.315) == "a little uncomfortable"
    assert comfort_label(0.55) == "a little uncomfortable / fairly uncomfortable"
    assert comfort_label(1.4) == "uncomfortable / very uncomfortable"
    assert comfort_label(3.0) == "extremely uncomfortable"
    with pytest.raises(ValueError):
        comfort_label(-1.0)


def test_non_uniform_time_rejected():
    t = np.array([0.0, 0.1, 0.3, 0.4])
    with pytest.raises(SuspensionDataError, match="uniform"):
        weight_time_signal(t, np.zeros(4), "Wk")
