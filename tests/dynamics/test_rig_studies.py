"""Lamat's and Fallah's rig studies: physics checks on short runs."""

import numpy as np
import pytest

from drake_susp.dynamics.rig_studies import RunFallahStudy, RunLamatStudy, lamat_table_markdown
from drake_susp.kinematics.sweep import RunKinematicSweep
from drake_susp.suspension.model import MakeSuspensionModel


@pytest.fixture(scope="module")
def fallah():
    return RunFallahStudy(periods=0.5)


def test_fallah_wheel_follows_the_road(fallah):
    c = fallah.columns
    assert np.max(np.abs(c["road_z_m"])) == pytest.approx(0.080, rel=1e-3)
    assert fallah.peaks["wheel_follow_error_m"] < 1e-3
    assert np.min(c["road_force_N"]) > 0


def test_fallah_angles_match_the_kinematic_sweep(fallah):
    """Camber, toe, caster and KPI of the simulated carrier (SAP dynamics)
    equal the kinematic closure's at the same wheel travel."""
    c = fallah.columns
    travel = c["wheel_z_m"][::25]
    order = np.argsort(travel)
    sweep = RunKinematicSweep(MakeSuspensionModel("macpherson_405"), travel[order],
                              poses=False).columns
    for key, tol in (("camber_deg", 2e-3), ("toe_deg", 2e-3), ("caster_deg", 2e-3),
                     ("kpi_deg", 2e-3)):
        np.testing.assert_allclose(c[key][::25][order], sweep[key], atol=tol, err_msg=key)
    np.testing.assert_allclose(c["track_change_m"][::25][order] * 1e3,
                               sweep["track_alteration_mm"], atol=2e-3)


def test_fallah_resisting_torque_is_rk_times_strut_angle(fallah):
    # Fallah: r_k = 90 N.mm/rad; the strut swings a few degrees over +-80 mm.
    peak = fallah.peaks["resisting_torque_Nm"]
    assert 0.09 * np.radians(0.5) < peak < 0.09 * np.radians(5)


def test_lamat_flat_release_settles():
    cases = RunLamatStudy(models=("five_link",), roads=("flat",), duration_s=2.0)
    (case,) = cases
    assert 0.1 < case.settling_time_s < 2.0 and 0.1 < case.body_settling_time_s < 2.0
    assert case.peak_bounce_m == pytest.approx(0.030, rel=1e-3)    # the release height
    assert "| flat | five_link |" in lamat_table_markdown(cases)
