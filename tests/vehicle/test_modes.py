"""Natural frequencies, damping, mode labels and energy shares."""

import numpy as np
import pytest

from drake_susp.vehicle import (
    ComputeModes,
    LinearizeVehicle,
    load_vehicle_parameters,
    quarter_car_frequencies,
)
from drake_susp.vehicle.modes import _body_jacobians

KUNCHEV = tuple(f"kunchev_fig{i}" for i in range(1, 7))

DAMPING_KEYS = ("betarf", "betarb", "betade", "c_s", "c_t")


def _undamped(name):
    p = load_vehicle_parameters(name)
    zero = {k: 0.0 for k in DAMPING_KEYS if k in p.values}
    zero.update({f"betad{i}": 0.0 for i in range(1, len(p.seats) + 1)})
    return p.replace(**zero)


@pytest.mark.parametrize("name", KUNCHEV + ("quarter_car",))
def test_undamped_eig_A_equals_generalized_eig_KM(name):
    r = ComputeModes(_undamped(name), closed_form_check=False)
    assert np.allclose(r.B, 0.0)
    assert np.all(np.abs(r.eigenvalues.real) < 1e-9 * np.abs(r.eigenvalues))
    rel = np.abs(np.abs(r.eigenvalues.imag) / (2 * np.pi) - r.frequencies_hz) / r.frequencies_hz
    assert np.max(rel) < 1e-9
    assert np.allclose(r.damping_ratios, 0.0, atol=1e-9)


def test_quarter_car_two_mass_formula():
    r = ComputeModes("quarter_car")
    v = r.parameters
    f = quarter_car_frequencies(v["m_s"], v["m_u"], v["k_s"], v["k_t"])
    assert np.max(np.abs(r.frequencies_hz - f) / f) < 1e-9
    assert r.labels == ["bounce", "wheel_hop"]


def test_quarter_car_damped_eigenvalues_are_characteristic_roots():
    """det(M s^2 + B s + K) = 0 written out for the two-mass system."""
    r = ComputeModes("quarter_car")
    v = r.parameters
    ms, mu, ks, cs, kt, ct = (v[k] for k in ("m_s", "m_u", "k_s", "c_s", "k_t", "c_t"))
    # (ms s^2 + cs s + ks)(mu s^2 + (cs+ct) s + ks+kt) - (cs s + ks)^2
    poly = np.polysub(np.polymul([ms, cs, ks], [mu, cs + ct, ks + kt]),
                      np.polymul([cs, ks], [cs, ks]))
    roots = np.roots(poly)
    roots = np.sort_complex(roots[roots.imag > 0])
    got = np.sort_complex(r.eigenvalues)
    assert np.allclose(got, roots, rtol=1e-9, atol=0)
    wn = np.abs(roots)
    assert np.allclose(np.sort(r.damping_ratios), np.sort(-roots.real / wn), rtol=1e-9)


@pytest.mark.parametrize("kunchev_name", KUNCHEV)
def test_body_kinetic_energy_sums_to_mass_matrix(kunchev_name):
    """sum_b J_b^T diag(I_b, m_b) J_b from Drake's spatial Jacobians equals CalcMassMatrix."""
    lm = LinearizeVehicle(kunchev_name)
    M = np.zeros_like(lm.M)
    for b, J in _body_jacobians(lm.vehicle):
        M += J.T @ np.diag(np.concatenate([b.inertia, [b.mass] * 3])) @ J
    assert np.max(np.abs(M - lm.M)) < 1e-10 * np.max(np.abs(lm.M))


def test_symmetric_car_modes_are_symmetric_or_antisymmetric():
    """Fig. 2 is left-right symmetric: every mode is either in-phase
    (bounce/pitch/hop: no roll, no tramp energy) or anti-phase."""
    r = ComputeModes("kunchev_fig2", closed_form_check=False)
    sym = {"bounce", "pitch", "front_hop", "rear_hop"}
    anti = {"roll", "front_tramp", "rear_tramp"}
    for shares in r.energy_shares:
        assert sum(shares.values()) == pytest.approx(1.0, abs=1e-12)
        s = sum(v for k, v in shares.items() if k in sym)
        a = sum(v for k, v in shares.items() if k in anti)
        assert min(s, a) < 1e-9
    # ride frequencies in the textbook band, wheel hop near 10-15 Hz
    assert 0.8 < r.frequencies_hz[0] < 2.0
    assert all(10.0 < f < 16.0 for f in r.frequencies_hz[3:])


def test_mode_shapes_are_mass_normalised():
    r = ComputeModes("kunchev_fig6", closed_form_check=False)
    G = r.mode_shapes.T @ r.M @ r.mode_shapes
    assert np.allclose(G, np.eye(r.num_dof), atol=1e-9)
    W = r.mode_shapes.T @ (0.5 * (r.K + r.K.T)) @ r.mode_shapes
    assert np.allclose(np.diag(W), (2 * np.pi * r.frequencies_hz) ** 2, rtol=1e-9)


def test_power_unit_and_seat_labels():
    r4 = ComputeModes("kunchev_fig4", closed_form_check=False)
    assert r4.labels.count("power_unit") >= 2
    r5 = ComputeModes("kunchev_fig5", closed_form_check=False)
    assert r5.labels.count("seat") == 3
    seat_f = [f for f, lab in zip(r5.frequencies_hz, r5.labels) if lab == "seat"]
    v = r5.parameters
    # each seat mode is near its own sqrt(cd/md)
    f_alone = np.sqrt(v["cd1"] / v["md1"]) / (2 * np.pi)
    assert all(abs(f / f_alone - 1.0) < 0.25 for f in seat_f)


@pytest.mark.parametrize("name, damping", [("kunchev_fig6", {}),
                                           ("kunchev_fig2", {"betarf": 2e4, "betarb": 2e4})])
def test_paired_eigenvalue_is_the_one_whose_eigenvector_matches_the_mode(name, damping):
    """The eigen step computes no eigenvectors of A; its pairing must agree with
    the mass-weighted MAC of the full eigenvectors (A x = lambda x, top half)."""
    import scipy.linalg
    from scipy.optimize import linear_sum_assignment

    from drake_susp.vehicle import ComputeModes, load_vehicle_parameters

    r = ComputeModes(load_vehicle_parameters(name).replace(**damping), closed_form_check=False)
    n, M, Phi = r.num_dof, r.M, r.mode_shapes
    lam, V = scipy.linalg.eig(r.A)
    up = np.nonzero(lam.imag >= 0)[0]
    X = V[:n, up]
    mac = np.abs(Phi.T @ M @ X) ** 2 / np.outer(
        np.einsum("ij,ij->j", Phi, M @ Phi), np.real(np.einsum("ij,ij->j", X.conj(), M @ X)))
    rows, cols = linear_sum_assignment(-mac)
    assert np.allclose(r.eigenvalues[rows], lam[up[cols]], rtol=1e-9, atol=1e-9)


def test_elastic_frequencies_equal_the_paper_closed_form():
    """f_n from K_elastic at the paper's assumptions (H = 0) are the roots of
    det(C - w^2 M) with the closed-form C, M of Kunchev & Pavlov."""
    import scipy.linalg

    from drake_susp.vehicle import ComputeModes, closed_form_matrices, load_vehicle_parameters
    from drake_susp.vehicle.closed_form import paper_assumption_parameters

    pa = paper_assumption_parameters(load_vehicle_parameters("kunchev_fig1"))
    cf = closed_form_matrices(pa)
    w2 = np.sort(scipy.linalg.eigvalsh(cf.C, cf.M))
    r = ComputeModes(pa, closed_form_check=False)
    assert np.allclose(r.frequencies_elastic_hz, np.sqrt(w2) / (2 * np.pi), rtol=1e-9)
    assert r.frequencies_hz[0] < 0.9 * r.frequencies_elastic_hz[0]   # compressed tyres
