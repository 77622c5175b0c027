"""The analysis results carry their own tables and plot axes (the CLI only
writes them): MotionResult.columns and KinematicSweepResult.plot_axis."""

import numpy as np
import pytest

from drake_susp.kinematics.motion import RunMotionAnalysis, sinusoidal_travel


def test_motion_columns_carry_the_prescribed_travel(models):
    """The wheel-centre z velocity and acceleration columns equal the
    prescribed travel rate and acceleration (the driver holds them), and
    the table has 4 + 6 per point + 6 columns, each of length N."""
    model = models["five_link"]
    t = np.linspace(0.0, 0.6, 31)
    z, zd, zdd = sinusoidal_travel(t, 0.05, 5.0)
    res = RunMotionAnalysis(model, t, z, zd, zdd)
    cols = res.columns
    assert len(cols) == 4 + 6 * len(res.point_names) + 6
    assert all(np.shape(v) == t.shape for v in cols.values())
    np.testing.assert_allclose(cols["travel_mm"], 1e3 * z, rtol=0, atol=1e-12)
    for w in model.spec.guided.wheels:
        label = f"{model.guided}__{w.center_point}"
        np.testing.assert_allclose(cols[f"{label}_vz_mps"], zd, rtol=0, atol=1e-12)
        np.testing.assert_allclose(cols[f"{label}_az_mps2"], zdd, rtol=0, atol=1e-9)
    w_norm = np.linalg.norm([cols[f"omega_{a}_radps"] for a in "xyz"], axis=0)
    np.testing.assert_allclose(w_norm, np.linalg.norm(res.omega_radps, axis=1), rtol=1e-15)


@pytest.mark.parametrize("name,mode,axis", [
    ("five_link", "parallel", "travel_mm"),
    ("axle_2s1c", "roll", "roll_deg"),
    ("axle_2s1c", "opposite", "roll_deg"),
    ("axle_2s1c", "parallel", "left_travel_mm"),
])
def test_sweep_plot_axis(sweeps, name, mode, axis):
    """The plot axis is a column of the sweep that moves monotonically with
    the sweep parameter (it is the quantity the sweep prescribes)."""
    res = sweeps(name, mode, step=8.0)
    assert res.plot_axis == axis
    assert res.is_axle == (name == "axle_2s1c")
    x = res.columns[axis]
    assert np.all(np.diff(x) > 0)
