"""Quarter-car rig: statics, modes, energy, loop closure, determinism, lift-off
and bad input, on the SDF-loaded SAP plant."""

import numpy as np
import pytest

from drake_susp.core.errors import UsageError
from drake_susp.dynamics.quarter_car import (LinearizeQuarterCar, MakeQuarterCarDiagram,
                                             QuarterCarModalAnalysis,
                                             RunQuarterCar, fit_free_decay_hz, rig_energy)
from drake_susp.dynamics.rig_data import load_rig
from drake_susp.suspension.sdf_export import shipped_sdf_path

G = 9.81
RIGS = ("five_link", "macpherson_405", "double_wishbone")


def _total_mass(plant):
    from pydrake.multibody.tree import BodyIndex
    return sum(plant.get_body(BodyIndex(i)).default_mass() for i in range(1, plant.num_bodies()))


@pytest.fixture(scope="module", params=RIGS)
def free_decay(request):
    """Dampers and tyre damping off, released 5 mm above design."""
    rig = MakeQuarterCarDiagram(request.param, damper_scale=0.0, tyre_damping_scale=0.0)
    return rig, RunQuarterCar(rig, 3.0, dz0=0.005)


@pytest.mark.parametrize("name", RIGS)
def test_design_pose_is_static_equilibrium(name):
    rig = MakeQuarterCarDiagram(name)
    # The prismatic joint takes no vertical load: the tyre carries all of it.
    assert rig.wheel_load_N == pytest.approx(_total_mass(rig.plant) * G, rel=1e-9)
    c = RunQuarterCar(rig, 1.0).columns
    assert np.max(np.abs(c["body_z_m"])) < 2e-5
    assert np.max(np.abs(c["wheel_travel_m"])) < 2e-5
    assert np.max(c["constraint_drift_m"]) < 1e-5
    # The spring's preload is what the statics asked for.
    assert np.mean(c["spring_force_N"]) == pytest.approx(-rig.spring_tension_N, rel=1e-5)


@pytest.mark.parametrize("name", RIGS)
def test_sag_under_load_matches_wheel_rate(name):
    """Sag of the sprung mass per load step dW = dW (1/K_w + 1/k_t), K_w from
    the kinematic motion ratio with its geometric term.  Central difference
    of +-5 % load steps: K_w is the derivative at design, and the wheel
    rate's variation over a one-sided 11 mm sag (the MacPherson's) is 1 %."""
    base = MakeQuarterCarDiagram(name)
    payload = 0.05 * base.sprung_mass_kg
    modes = QuarterCarModalAnalysis(base)
    sags = []
    for dm in (payload, -payload):
        rig = MakeQuarterCarDiagram(name, payload_kg=dm, damper_scale=2.0)
        c = RunQuarterCar(rig, 4.0).columns
        sags.append(-np.mean(c["body_z_m"][-200:]))
    sag = 0.5 * (sags[0] - sags[1])
    expected = payload * G * (1 / modes.wheel_rate_N_per_m + 1 / rig.tyre.k)
    assert sag == pytest.approx(expected, rel=0.01)
    # The geometric term matters at this tolerance for the five-link.
    if name == "five_link":
        s = base.spring()
        no_geometry = payload * G * (1 / (s.stiffness_N_per_m * modes.spring_motion_ratio ** 2)
                                     + 1 / rig.tyre.k)
        assert abs(sag / no_geometry - 1) > abs(sag / expected - 1)


def test_free_decay_frequencies_match_modal_analysis(free_decay):
    rig, log = free_decay
    c, t = log.columns, log.t_s
    zb, zw = c["body_z_m"], c["wheel_z_m"]
    x = np.vstack([zb, zw, np.gradient(zb, t), np.gradient(zw, t)])
    fitted = fit_free_decay_hz(t, x)
    modal = QuarterCarModalAnalysis(rig).frequencies_hz
    np.testing.assert_allclose(fitted, modal, rtol=0.02)
    # Drake's own linearisation of the same discrete rig (the two physical
    # modes are the oscillatory ones that survive a step).
    linearized, _ = LinearizeQuarterCar(rig)
    np.testing.assert_allclose(fitted, linearized, rtol=0.02)
    assert 0.8 < modal[0] < 2.0 and 8.0 < modal[1] < 30.0    # bounce, wheel hop


def test_constraint_drift_logged_and_small(free_decay):
    _, log = free_decay
    assert np.max(log.columns["constraint_drift_m"]) < 1e-5


def test_energy_conserved_without_dampers():
    """Dampers off, flat road: the oscillation energy (above the design
    equilibrium) drifts < 0.5 % over 5 s (dt = 0.5 ms; means over 0.5 s
    windows, which average out the step's bounded energy oscillation)."""
    rig = MakeQuarterCarDiagram("five_link", damper_scale=0.0, tyre_damping_scale=0.0,
                                time_step=5e-4)
    c = RunQuarterCar(rig, 5.0, dz0=0.005).columns
    ctx = rig.plant.CreateDefaultContext()
    rig.plant.SetPositions(ctx, rig.q0)
    E = c["energy_J"] - rig_energy(rig, ctx)
    n = 1000
    first, last = np.mean(E[:n]), np.mean(E[-n:])
    assert abs(last - first) / first < 0.005
    # A rigid lift by dz within contact stores M g dz - (k d0 dz - k dz^2/2)
    # = k_t dz^2 / 2, since k_t d0 = M g.
    assert E[0] == pytest.approx(0.5 * rig.tyre.k * 0.005 ** 2, rel=1e-6)


def test_dampers_dissipate():
    rig = MakeQuarterCarDiagram("five_link")
    c = RunQuarterCar(rig, 2.0, dz0=0.005).columns
    E = c["energy_J"]
    assert E[-1] < E[0] - 0.9 * (E[0] - np.min(E))


def test_lift_off_and_no_tension():
    """A 40 mm drop: the tyre leaves the road (static deflection ~17 mm),
    never pulls, and lands."""
    rig = MakeQuarterCarDiagram("five_link")
    c = RunQuarterCar(rig, 1.0, dz0=0.040).columns
    assert np.min(c["tyre_force_N"]) >= 0.0
    assert c["in_contact_1"][0] == 0.0 and c["in_contact_1"][-1] == 1.0
    assert np.max(c["tyre_force_N"]) > rig.wheel_load_N


def test_deterministic():
    rig = MakeQuarterCarDiagram("five_link")
    a = RunQuarterCar(rig, 0.3, dz0=0.01).columns
    b = RunQuarterCar(MakeQuarterCarDiagram("five_link"), 0.3, dz0=0.01).columns
    for k in a:
        assert a[k].tobytes() == b[k].tobytes(), k


def test_chassis_fixed_keeps_body_still():
    rig = MakeQuarterCarDiagram("macpherson_405", chassis_fixed=True)
    assert not rig.plant.HasJointNamed("chassis_bounce")
    c = RunQuarterCar(rig, 0.2, dz0=0.0).columns
    assert np.all(c["body_z_m"] == 0.0)


def test_dt_too_large_names_the_element():
    rig = MakeQuarterCarDiagram("five_link", time_step=0.05)
    with pytest.raises(UsageError, match="tyre radial stiffness"):
        RunQuarterCar(rig, 0.1)


@pytest.mark.parametrize("name", RIGS + ("five_link_lamat_variant",))
def test_rig_data_are_the_suspension_files(name):
    """One corner load and one tyre per suspension: the rig's static tyre
    load is the load cases' corner load, its tyre the K&C ride-rate tyre."""
    from drake_susp.dynamics.quarter_car import linkage_mass
    from drake_susp.suspension.loader import load_suspension
    spec = load_suspension(name)
    rig = MakeQuarterCarDiagram(name)
    m_c = spec.extra["load_cases"]["corner_mass_kg"]
    assert rig.wheel_load_N == pytest.approx(m_c * G, rel=1e-9)
    assert rig.sprung_mass_kg + linkage_mass(rig.plant) == pytest.approx(m_c, rel=1e-12)
    assert rig.tyre.k == spec.extra["vehicle"].tyre_vertical_stiffness
    assert rig.tyre.c == spec.extra["vehicle"].tyre_vertical_damping


def test_rig_data_errors(tmp_path):
    import yaml
    from drake_susp.core.errors import SuspensionDataError
    from drake_susp.suspension.loader import resolve_model_path
    raw = yaml.safe_load(resolve_model_path("macpherson_405").read_text())
    del raw["vehicle"]["tyre_vertical_damping"]
    bad = tmp_path / "no_damping.yaml"
    bad.write_text(yaml.safe_dump(raw))
    with pytest.raises(SuspensionDataError, match="vehicle.tyre_vertical_damping") as info:
        load_rig(bad)
    assert str(bad) in str(info.value)
    del raw["load_cases"]
    bad.write_text(yaml.safe_dump(raw))
    with pytest.raises(SuspensionDataError, match="load_cases.corner_mass"):
        load_rig(bad)
    old = tmp_path / "rig.yaml"
    old.write_text("suspension: five_link\ncorner_mass: 300\n")
    for load in (load_rig, MakeQuarterCarDiagram):
        with pytest.raises(SuspensionDataError, match="rig files are no longer read"):
            load(old)
    with pytest.raises(UsageError, match="independent suspension"):
        MakeQuarterCarDiagram("axle_2s1c")


def test_user_suspension_file_builds_the_shipped_rig(tmp_path):
    """A user's copy of a hardpoint file builds the same rig as the shipped one."""
    import shutil
    from drake_susp.suspension.loader import resolve_model_path
    shutil.copy(resolve_model_path("macpherson_405"), tmp_path / "my_strut.yaml")
    user = MakeQuarterCarDiagram(str(tmp_path / "my_strut.yaml"),
                                 sdf_path=shipped_sdf_path("macpherson_405"))
    shipped = MakeQuarterCarDiagram("macpherson_405")
    assert user.spring_tension_N == pytest.approx(shipped.spring_tension_N, rel=1e-12)


def test_drift_over_limit_is_divergence():
    from drake_susp.core.errors import SimulationDivergedError
    rig = MakeQuarterCarDiagram("five_link")
    with pytest.raises(SimulationDivergedError, match="constraint_drift"):
        RunQuarterCar(rig, 0.2, drift_limit_m=1e-9)


def test_sine_road_is_played_under_the_wheel():
    """Lamat/issue sine: 40 mm, 5 m wavelength, at 10 m/s, from the spec's start."""
    rig = MakeQuarterCarDiagram("five_link", road="sine:amplitude_mm=40:wavelength_m=5",
                                speed_mps=10.0, duration_s=0.6)
    run = RunQuarterCar(rig, 0.6)
    t, z = run.t_s, run.columns["road_z_m"]
    x = 10.0 * t - rig.road.start_m
    expected = np.where(x >= 0, 0.04 * np.sin(2 * np.pi * x / 5.0), 0.0)
    np.testing.assert_allclose(z, expected, atol=1e-9)
    assert run.log.metadata["road"]["kind"] == "sine"


def test_floating_tyre_equals_spatial_force_tyre():
    """The state-vector tyre (generalized forces on the floating carrier)
    and the body-pose tyre (spatial force at C) are one model: a 40 mm drop
    (lift-off and landing) gives the same log to rounding."""
    fast = MakeQuarterCarDiagram("five_link")
    slow = MakeQuarterCarDiagram("five_link", floating_tyre=False)
    assert type(fast.diagram.GetSubsystemByName("tyre")).__name__ != \
        type(slow.diagram.GetSubsystemByName("tyre")).__name__
    a = RunQuarterCar(fast, 0.5, dz0=0.04).columns
    b = RunQuarterCar(slow, 0.5, dz0=0.04).columns
    assert a["in_contact_1"].min() == 0.0 and a["in_contact_1"].max() == 1.0
    np.testing.assert_array_equal(a["in_contact_1"], b["in_contact_1"])
    for key in ("body_z_m", "wheel_z_m"):
        np.testing.assert_allclose(a[key], b[key], rtol=0, atol=1e-12)
    np.testing.assert_allclose(a["tyre_force_N"], b["tyre_force_N"], rtol=0, atol=1e-6)
