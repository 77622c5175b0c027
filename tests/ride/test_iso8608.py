"""ISO 8608 road roughness: class table, PSD forms, synthesis statistics."""

import numpy as np
import pytest
from scipy import integrate, signal

from drake_susp.core.errors import SuspensionDataError
from drake_susp.ride import iso8608
from drake_susp.ride.iso8608 import (
    N0,
    ROAD_CLASS_GD0,
    angular_psd,
    band_variance,
    class_limits,
    displacement_psd,
    random_road_profile,
    road_class_from_gd0,
    synthesize_profile,
    temporal_psd,
)

# Conventions table (geometric means), 1e-6 m^3.
CLASS_TABLE_1E6 = dict(A=16, B=64, C=256, D=1024, E=4096, F=16384, G=65536, H=262144)
# ISO 8608 class limits of G_d(n0), 1e-6 m^3, for the closed classes.
ISO_LIMITS_1E6 = dict(B=(32, 128), C=(128, 512), D=(512, 2048), E=(2048, 8192),
                      F=(8192, 32768), G=(32768, 131072))


def test_class_values_are_the_geometric_means():
    assert N0 == 0.1
    assert list(ROAD_CLASS_GD0) == list("ABCDEFGH")
    for k, v in CLASS_TABLE_1E6.items():
        assert ROAD_CLASS_GD0[k] == pytest.approx(v * 1e-6, rel=1e-12)
    # Not the upper class limit (the known error of one public generator).
    assert ROAD_CLASS_GD0["A"] != pytest.approx(32e-6)


def test_class_limits_halfway_on_log_scale():
    for k, (lo, hi) in ISO_LIMITS_1E6.items():
        assert class_limits(k) == pytest.approx((lo * 1e-6, hi * 1e-6), rel=1e-12)
    letters = list(ROAD_CLASS_GD0)
    for k in letters:
        lo, hi = class_limits(k)
        assert np.sqrt(lo * hi) == pytest.approx(ROAD_CLASS_GD0[k], rel=1e-12)
    for a, b in zip(letters, letters[1:]):
        assert class_limits(a)[1] == pytest.approx(class_limits(b)[0], rel=1e-12)
    assert road_class_from_gd0(100e-6) == "B"
    assert road_class_from_gd0(ROAD_CLASS_GD0["E"]) == "E"


def test_unknown_class_is_named():
    with pytest.raises(SuspensionDataError, match="'Z'") as err:
        displacement_psd(0.1, "Z")
    assert isinstance(err.value, ValueError)
    with pytest.raises(ValueError):
        displacement_psd(0.0, "A")


def test_psd_forms():
    n = np.array([0.01, 0.1, 1.0])
    g = displacement_psd(n, "c")
    assert g == pytest.approx(256e-6 * np.array([100.0, 1.0, 0.01]), rel=1e-12)
    # ISO 8608 angular value Phi(Omega0 = 1 rad/m) of class A is ~1e-6 m^3.
    assert angular_psd(1.0, "A") == pytest.approx(1e-6, rel=0.01)
    assert angular_psd(2 * np.pi * 0.3, "D") == pytest.approx(
        displacement_psd(0.3, "D") / (2 * np.pi), rel=1e-12)
    # A numeric G_d(n0) acts as a class.
    assert displacement_psd(0.2, 256e-6) == pytest.approx(displacement_psd(0.2, "C"))


@pytest.mark.parametrize("speed", [5.0, 27.8])
def test_temporal_psd_preserves_band_variance(speed):
    n1, n2 = 0.02, 2.0
    spatial = integrate.quad(lambda n: displacement_psd(n, "D"), n1, n2, limit=200)[0]
    temporal = integrate.quad(lambda f: temporal_psd(f, "D", speed), n1 * speed, n2 * speed,
                              limit=200)[0]
    assert temporal == pytest.approx(spatial, rel=1e-8)
    assert band_variance("D", (n1, n2)) == pytest.approx(spatial, rel=1e-8)


@pytest.mark.parametrize("waviness", [1.0, 1.5, 2.5])
def test_band_variance_closed_form_other_waviness(waviness):
    ref = integrate.quad(lambda n: displacement_psd(n, "B", waviness), 0.011, 2.83,
                         limit=200)[0]
    assert band_variance("B", (0.011, 2.83), waviness) == pytest.approx(ref, rel=1e-8)


def test_synthesised_variance_matches_band_integral():
    """Ensemble over seeds of the mean square at widely spaced points.

    The estimator's standard error is taken from the ensemble itself (per-seed
    means are independent), and the 4-sigma tolerance is also capped so that
    the test stays meaningful.
    """
    target = band_variance("C")
    x = np.arange(64) * 29.0  # [m]; beyond most of the correlation length
    seeds = 800
    per_seed = np.array([np.mean(synthesize_profile(x, "C", rng=s) ** 2) for s in range(seeds)])
    ratio = per_seed / target
    se = ratio.std(ddof=1) / np.sqrt(seeds)
    assert se < 0.01
    assert abs(ratio.mean() - 1.0) < 4.0 * se


def test_realisation_variance_is_exact_for_waviness_two():
    prof = random_road_profile("E", rng=3, n_terms=250)
    assert prof.variance == pytest.approx(band_variance("E"), rel=1e-12)
    # Spatial variance over a long road approaches it as well.
    x = np.arange(0.0, 2000.0, 0.1)
    assert np.var(prof(x)) == pytest.approx(band_variance("E"), rel=0.08)


def test_welch_psd_slope_is_minus_two():
    dx = 0.125
    x = np.arange(0.0, 4096.0, dx)
    h = synthesize_profile(x, "B", rng=11)
    n, g = signal.welch(h, fs=1.0 / dx, nperseg=4096)
    band = (n >= 0.05) & (n <= 2.0)
    slope, intercept = np.polyfit(np.log10(n[band]), np.log10(g[band]), 1)
    assert slope == pytest.approx(-2.0, abs=0.05)
    # Level: the fitted line at n0 recovers G_d(n0) of class B.
    assert 10 ** (intercept + slope * np.log10(N0)) == pytest.approx(ROAD_CLASS_GD0["B"],
                                                                      rel=0.10)


def test_profile_slope_matches_finite_difference():
    prof = random_road_profile("C", rng=5, n_terms=200)
    x = np.linspace(0.0, 50.0, 101)
    dx = 1e-5
    fd = (prof(x + dx) - prof(x - dx)) / (2 * dx)
    assert prof.slope(x) == pytest.approx(fd, rel=1e-5, abs=1e-9)


def test_reproducible_with_seed():
    x = np.linspace(0, 10, 7)
    assert np.array_equal(synthesize_profile(x, "A", rng=1), synthesize_profile(x, "A", rng=1))
    assert not np.array_equal(synthesize_profile(x, "A", rng=1),
                              synthesize_profile(x, "A", rng=2))
