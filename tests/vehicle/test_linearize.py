"""Equilibrium, linearisation routes and geometric stiffness."""

import functools

import numpy as np
import pytest

from drake_susp.vehicle import LinearizeVehicle, load_vehicle_parameters

KUNCHEV = tuple(f"kunchev_fig{i}" for i in range(1, 7))


@functools.lru_cache(maxsize=None)
def linear_model(name):
    return LinearizeVehicle(load_vehicle_parameters(name))


@pytest.mark.parametrize("kunchev_name", KUNCHEV)
def test_design_pose_is_equilibrium(kunchev_name):
    lm = linear_model(kunchev_name)
    eq = lm.equilibrium
    weight = np.max(np.abs(eq.gravity_force))
    assert weight > 1e3
    assert eq.residual_norm < 1e-10 * weight
    # tyres are in compression and together carry the whole weight
    p = lm.params.values
    tyres = [v for k, v in eq.preloads.items() if k.startswith("tyre_")]
    assert all(t < 0 for t in tyres)
    total = sum(b.mass for b in lm.vehicle.layout.bodies) * p["g"]
    assert -sum(tyres) == pytest.approx(total, rel=1e-10)


@pytest.mark.parametrize("kunchev_name", KUNCHEV)
def test_drake_linearize_matches_mass_stiffness_damping(kunchev_name):
    """A from Drake Linearize vs [[0, I], [-M^-1 K, -M^-1 B]] with K, B from AutoDiff."""
    lm = linear_model(kunchev_name)
    n = lm.num_dof
    Minv = np.linalg.inv(lm.M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ lm.K, -Minv @ lm.B]])
    assert np.max(np.abs(A - lm.A)) < 1e-9 * np.max(np.abs(lm.A))
    for X in (lm.M, lm.K, lm.K_elastic, lm.B):
        assert np.max(np.abs(X - X.T)) < 1e-9 * np.max(np.abs(X))


def test_pitch_geometric_stiffness_closed_form():
    """Fig. 1 pitch: gravity on the arm CGs (depth H) and the tyre preloads T
    (tension, < 0) give K_geo(psi0, psi0) = 4 mp g H + sum_T T·H: pitching
    the body turns every wheel about an axis parallel to its spin axis, so
    the thin-disc contact stays below the wheel centre (depth H) and the
    vertical tyre force does not tilt."""
    lm = linear_model("kunchev_fig1")
    v = lm.params.values
    expected = 4 * v["mp"] * v["g"] * v["H"]
    for name, T in lm.equilibrium.preloads.items():
        if name.startswith("tyre_"):
            expected += T * v["H"]
    i = lm.coordinates.index("psi0")
    assert lm.K_geometric[i, i] == pytest.approx(expected, rel=1e-9)


def test_quarter_car_has_no_geometric_stiffness():
    lm = linear_model("quarter_car")
    assert np.max(np.abs(lm.K_geometric)) < 1e-9 * np.max(np.abs(lm.K_elastic))
    v = lm.params.values
    assert lm.equilibrium.preloads["tyre_W"] == pytest.approx(-(v["m_s"] + v["m_u"]) * v["g"])
    assert lm.equilibrium.preloads["spring_W"] == pytest.approx(-v["m_s"] * v["g"])


def test_road_input_is_tyre_stiffness_through_contact_jacobian():
    """Raising the road under wheel FR by u changes generalized forces by k J_z^T u;
    in the paper's coordinates J_z of the FR contact is (1, -(bf+bkf), Lf, -bkf, 0, 0, 0)."""
    lm = linear_model("kunchev_fig2")
    v = lm.params.values
    n = lm.num_dof
    jz = np.array([1.0, -(v["bf"] + v["bkf"]), v["Lf"], -v["bkf"], 0, 0, 0])
    k = lm.wheels.index("FR")
    assert np.allclose(lm.M @ lm.B_road[n:, k], v["cgz"] * jz, rtol=0, atol=1e-6)
    assert np.allclose(lm.B_road[:n], 0.0)


def test_road_rate_input_for_damped_tyre():
    lm = linear_model("quarter_car")
    v = lm.params.values
    # tyre damping c_t acts on the unsprung mass only
    assert lm.B_road[3, 1] * v["m_u"] == pytest.approx(v["c_t"])
    assert lm.B_road[2, 1] == pytest.approx(0.0, abs=1e-12)


def test_unstable_equilibrium_is_reported():
    """A transverse arm carries its tyre load F0 at depth R_k below the pivot:
    the thin-disc contact moves out as the arm turns, -F0·R_k; with R_k = 20 m
    it beats the arm's elastic stiffness."""
    p = load_vehicle_parameters("kunchev_fig2").replace(Rkf=20.0)
    with pytest.raises(ValueError, match="unstable equilibrium"):
        LinearizeVehicle(p)
