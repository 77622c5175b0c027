"""State-space FRFs and ride response to ISO 8608 roads, against closed forms."""

import numpy as np
import pytest
from scipy import signal

from drake_susp.core.errors import SuspensionDataError
from drake_susp.ride.frf import rms_response_to_road, road_input_frf, state_space_frf
from drake_susp.ride.iso2631 import weighted_rms_from_psd
from drake_susp.ride.iso8608 import ROAD_CLASS_GD0, N0

# Base-excited SDOF: m x'' + c (x' - y') + k (x - y) = 0; quarter-car-like.
M, K, C = 400.0, 2.0e4, 1.5e3  # [kg], [N/m], [N s/m]


def _sdof():
    """State [x, x'], inputs [y, y'], outputs [x'' (m/s^2), x' (m/s), x - y (m)]."""
    A = np.array([[0.0, 1.0], [-K / M, -C / M]])
    B = np.array([[0.0, 0.0], [K / M, C / M]])
    Cm = np.array([[-K / M, -C / M], [0.0, 1.0], [1.0, 0.0]])
    D = np.array([[K / M, C / M], [0.0, 0.0], [-1.0, 0.0]])
    return A, B, Cm, D


def _transmissibility(f):
    w = 2 * np.pi * f
    return (K + 1j * w * C) / (K - M * w**2 + 1j * w * C)


def test_sdof_frf_matches_transmissibility():
    A, B, Cm, D = _sdof()
    f = np.logspace(-1, 2, 300)
    H = state_space_frf(A, B, Cm, D, f)
    assert H.shape == (f.size, 3, 2)
    jw = 2j * np.pi * f
    # y and y' inputs combined into one road height: x''/y = (jw)^2 T, x'/y = jw T.
    road = road_input_frf(A, B, Cm, D, f, delays_s=[0.0, 0.0], inputs=[0, 1], rate_inputs={1})
    assert road[:, 0] == pytest.approx(jw**2 * _transmissibility(f), rel=1e-9)
    assert road[:, 1] == pytest.approx(jw * _transmissibility(f), rel=1e-9)
    assert road[:, 2] == pytest.approx(_transmissibility(f) - 1.0, rel=1e-9, abs=1e-12)
    # Without the rate input the damper sees no road velocity: x/y = k/(k - m w^2 + j w c).
    h_only = road_input_frf(A, B, Cm, D, f, delays_s=[0.0], inputs=[0])
    assert h_only[:, 2] + 1.0 == pytest.approx(
        K / (K - M * (2 * np.pi * f) ** 2 + jw * C), rel=1e-9)


def test_eig_and_solve_routes_agree_with_scipy():
    rng = np.random.default_rng(2)
    n = 6
    A = rng.normal(size=(n, n)) - 4.0 * np.eye(n)
    B = rng.normal(size=(n, 2))
    Cm = rng.normal(size=(3, n))
    D = rng.normal(size=(3, 2))
    f = np.logspace(-2, 2, 50)
    h_eig = state_space_frf(A, B, Cm, D, f, method="eig")
    h_solve = state_space_frf(A, B, Cm, D, f, method="solve")
    assert h_eig == pytest.approx(h_solve, rel=1e-8)
    for i in range(2):  # transfer-function polynomials, an independent route
        num, den = signal.ss2tf(A, B, Cm, D, input=i)
        for o in range(3):
            _, ref = signal.freqs(num[o], den, worN=2 * np.pi * f)
            assert h_solve[:, o, i] == pytest.approx(ref, rel=1e-7)


def test_defective_matrix_falls_back_to_solve():
    A = np.array([[-1.0, 1.0], [0.0, -1.0]])  # Jordan block
    f = np.array([0.1, 1.0])
    h = state_space_frf(A, np.eye(2), np.eye(2), None, f)
    s = 2j * np.pi * f
    assert h[:, 0, 1] == pytest.approx(1.0 / (s + 1.0) ** 2, rel=1e-9)


def test_pure_delay_combination():
    """y = u0 + u1 with u1 delayed by tau: H = 1 + exp(-j w tau)."""
    tau = 0.125
    f = np.linspace(0.1, 20.0, 200)
    H = road_input_frf(np.zeros((0, 0)), np.zeros((0, 2)), np.zeros((1, 0)), [[1.0, 1.0]], f,
                       delays_s=[0.0, tau])
    w = 2 * np.pi * f
    assert H[:, 0] == pytest.approx(1.0 + np.exp(-1j * w * tau), rel=1e-12)
    assert np.abs(H[:, 0]) ** 2 == pytest.approx(2.0 + 2.0 * np.cos(w * tau), abs=1e-12)


def test_sdof_rms_on_iso_road_matches_white_velocity_closed_form():
    """An ISO road (w = 2) has white velocity: S_v = 4 pi^2 G_d(n0) n0^2 V [(m/s)^2/Hz].

    For white base velocity (one-sided S_v) the SDOF variances are
    sigma^2(x') = S_v (k/c + c/m)/4 and sigma^2(x - y) = S_v m/(4 c)
    (the absolute acceleration has infinite variance: x''/y' -> c/m).
    """
    A, B, Cm, D = _sdof()
    speed = 20.0
    f = np.logspace(-4, 4, 20001)
    resp = rms_response_to_road(A, B, Cm, D, f, "C", speed, [[0.0, 0.0]], track_inputs=[[0, 1]],
                                rate_inputs={1}, output_names=["acc", "vel", "travel"])
    s_v = 4 * np.pi**2 * ROAD_CLASS_GD0["C"] * N0**2 * speed
    assert resp.names == ("acc", "vel", "travel")
    assert resp.rms[1] == pytest.approx(np.sqrt(s_v * (K / C + C / M) / 4), rel=1e-3)
    assert resp.rms[2] == pytest.approx(np.sqrt(s_v * M / (4 * C)), rel=1e-3)
    assert resp.psd.shape == (f.size, 3)


def test_track_coherence_and_weighting():
    f = np.logspace(-1, 1.5, 500)
    D = np.array([[1.0, 1.0]])
    none = np.zeros
    kwargs = dict(road_class="B", speed=15.0, track_delays_s=[[0.0], [0.0]])
    r0 = rms_response_to_road(none((0, 0)), none((0, 2)), none((1, 0)), D, f, **kwargs)
    r1 = rms_response_to_road(none((0, 0)), none((0, 2)), none((1, 0)), D, f,
                              track_coherence=1.0, **kwargs)
    rg = rms_response_to_road(none((0, 0)), none((0, 2)), none((1, 0)), D, f,
                              track_coherence=lambda n: np.full_like(n, 0.5), **kwargs)
    # PSD = G (2 + 2 gamma): uncorrelated 2G, coherent 4G, half 3G.
    assert r1.psd[:, 0] == pytest.approx(2.0 * r0.psd[:, 0], rel=1e-12)
    assert rg.psd[:, 0] == pytest.approx(1.5 * r0.psd[:, 0], rel=1e-12)
    rw = rms_response_to_road(none((0, 0)), none((0, 2)), none((1, 0)), D, f,
                              weighting="Wk", **kwargs)
    assert rw.rms[0] == pytest.approx(weighted_rms_from_psd(f, r0.psd[:, 0], "Wk"), rel=1e-12)
    assert rw.weighting == ("Wk",)


def test_bad_inputs_raise():
    A, B, Cm, D = _sdof()
    with pytest.raises(SuspensionDataError):
        rms_response_to_road(A, B, Cm, D, [1.0, 2.0], "C", 10.0, [[0.0, 0.1, 0.2]],
                             track_inputs=[[0, 1]])
    with pytest.raises(SuspensionDataError):
        rms_response_to_road(A, B, Cm, D, [0.0, 1.0], "C", 10.0, [[0.0]])
    with pytest.raises(SuspensionDataError):
        state_space_frf(A, B[:1], Cm, D, [1.0])


def test_wheelbase_filtering_in_road_psd():
    """Front and rear wheel on one track: S_y = G_d(f)·(2 + 2 cos(w L/V))."""
    speed, wheelbase = 12.0, 2.7
    tau = wheelbase / speed
    f = np.linspace(0.2, 25.0, 400)
    zeros = np.zeros
    resp = rms_response_to_road(zeros((0, 0)), zeros((0, 2)), zeros((1, 0)), [[1.0, 1.0]], f,
                                "D", speed, [[0.0, tau]])
    w = 2 * np.pi * f
    assert resp.psd[:, 0] == pytest.approx(resp.road_psd * (2 + 2 * np.cos(w * tau)), rel=1e-9,
                                           abs=1e-18)
