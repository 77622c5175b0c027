"""Tests of drake_susp.viz.kinematics_plots: the K&C panel and axle figures."""

import numpy as np
import pytest
from matplotlib.figure import Figure
from matplotlib.image import imread

from drake_susp.viz.kinematics_plots import plot_axle_figure, plot_kc_panels

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def _kc_columns(camber_gain=-0.02, n=21):
    travel = np.linspace(-80.0, 80.0, n)
    return {
        "travel_mm": travel,
        "camber_deg": -1.0 + camber_gain * travel,
        "toe_deg": 1e-4 * travel**2,
        "caster_deg": 5.0 + 0.01 * travel,
        "kpi_deg": 10.0 - 0.01 * travel,
        "half_track_change_mm": -2e-3 * travel**2,
        "dx_wc_mm": 0.05 * travel,
        "scrub_radius_mm": 20.0 + 0.1 * travel,
        "trail_mm": 25.0 - 0.05 * travel,
        "spring_motion_ratio": 0.6 + 1e-3 * travel,
        "damper_motion_ratio": 0.65 + 1e-3 * travel,
        "roll_centre_height_mm": 80.0 - 2.0 * travel,
        "residual_m": np.zeros(n),
    }


def _axle_columns(n=21, with_coeff=True):
    roll = np.linspace(-3.0, 3.0, n)
    cols = {
        "roll_deg": roll,
        "heave_mm": np.zeros(n),
        "dX_P_mm": 0.2 * roll**2,
        "dY_P_mm": 1.5 * roll,
        "phi_Y_deg": 0.01 * roll**2,
        "phi_Z_deg": 0.12 * roll,
    }
    if with_coeff:
        cols["roll_steer_coeff"] = np.full(n, 0.12)
    return cols


def _pixels(path):
    return imread(str(path))


def test_kc_panels_write_png(tmp_path):
    out = plot_kc_panels(_kc_columns(), tmp_path / "kc.png", title="Front left")
    assert out == tmp_path / "kc.png"
    data = out.read_bytes()
    assert data.startswith(PNG_MAGIC) and len(data) > 10_000
    assert [p.name for p in tmp_path.iterdir()] == ["kc.png"]  # no temp left


def test_kc_panels_depend_on_data(tmp_path):
    a = plot_kc_panels(_kc_columns(camber_gain=-0.02), tmp_path / "a.png")
    b = plot_kc_panels(_kc_columns(camber_gain=+0.02), tmp_path / "b.png")
    again = plot_kc_panels(_kc_columns(camber_gain=-0.02), tmp_path / "a2.png")
    assert _pixels(a).shape == _pixels(b).shape
    assert not np.array_equal(_pixels(a), _pixels(b))
    assert np.array_equal(_pixels(a), _pixels(again))  # deterministic


def test_all_nan_column_is_skipped_like_absent(tmp_path):
    nan_cols = _kc_columns()
    nan_cols["caster_deg"] = np.full(nan_cols["travel_mm"].size, np.nan)
    absent_cols = _kc_columns()
    del absent_cols["caster_deg"]
    a = plot_kc_panels(nan_cols, tmp_path / "nan.png")
    b = plot_kc_panels(absent_cols, tmp_path / "absent.png")
    assert np.array_equal(_pixels(a), _pixels(b))


def test_partial_nan_and_sparse_columns(tmp_path):
    cols = {"travel_mm": np.linspace(-50, 50, 5),
            "camber_deg": np.array([np.nan, -1.0, -1.2, np.nan, -1.5])}
    out = plot_kc_panels(cols, tmp_path / "one.png")
    assert out.read_bytes().startswith(PNG_MAGIC)


def test_missing_sweep_column_raises_and_writes_nothing(tmp_path):
    cols = _kc_columns()
    del cols["travel_mm"]
    with pytest.raises(ValueError, match="travel_mm"):
        plot_kc_panels(cols, tmp_path / "kc.png")
    with pytest.raises(ValueError, match="none of the columns"):
        plot_kc_panels({"travel_mm": np.arange(3.0)}, tmp_path / "kc.png")
    assert list(tmp_path.iterdir()) == []


def test_axle_figure(tmp_path):
    a = plot_axle_figure(_axle_columns(), tmp_path / "axle.png", title="Rear axle")
    b = plot_axle_figure(_axle_columns(with_coeff=False), tmp_path / "axle_nc.png")
    assert a.read_bytes().startswith(PNG_MAGIC)
    assert not np.array_equal(_pixels(a), _pixels(b))  # roll-steer note drawn


def test_svg_suffix(tmp_path):
    out = plot_axle_figure(_axle_columns(), tmp_path / "axle.svg")
    assert b"<svg" in out.read_bytes()[:2000]


def test_failed_write_directory_is_file(tmp_path):
    blocker = tmp_path / "blocker"
    blocker.write_text("not a directory")
    with pytest.raises(OSError):
        plot_kc_panels(_kc_columns(), blocker / "kc.png")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["blocker"]


def test_failed_savefig_leaves_no_file(tmp_path, monkeypatch):
    def broken_savefig(self, fname, **kwargs):
        with open(fname, "wb") as f:
            f.write(PNG_MAGIC + b"partial")
        raise RuntimeError("disk full")

    monkeypatch.setattr(Figure, "savefig", broken_savefig)
    with pytest.raises(RuntimeError, match="disk full"):
        plot_axle_figure(_axle_columns(), tmp_path / "axle.png")
    assert list(tmp_path.iterdir()) == []


def test_round_off_is_not_autoscaled_into_a_curve(tmp_path):
    """Parallel travel of an axle: dY_P and phi_Z are zero up to 1e-16
    round-off; the figure draws them flat, exactly as exact zeros."""
    n = 21
    rng = np.random.default_rng(0)
    base = {"left_travel_mm": np.linspace(-80, 80, n), "dX_P_mm": np.linspace(0, 1, n) ** 2,
            "phi_Y_deg": np.linspace(-0.1, 0.1, n)}
    noisy = dict(base, dY_P_mm=1e-16 * rng.normal(size=n), phi_Z_deg=3e-17 * rng.normal(size=n))
    clean = dict(base, dY_P_mm=np.zeros(n), phi_Z_deg=np.zeros(n))
    a = plot_axle_figure(noisy, tmp_path / "noisy.png", x="left_travel_mm")
    b = plot_axle_figure(clean, tmp_path / "clean.png", x="left_travel_mm")
    assert np.array_equal(_pixels(a), _pixels(b))
