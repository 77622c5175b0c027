"""Drake M, K, B against the paper's closed-form matrices (independent route)."""

import numpy as np
import pytest

from drake_susp.vehicle import (
    LinearizeVehicle,
    closed_form_matrices,
    compare_with_closed_form,
    load_vehicle_parameters,
    paper_assumption_parameters,
)

EXPECTED_DOF = {"kunchev_fig1": 7, "kunchev_fig2": 7, "kunchev_fig3": 7, "kunchev_fig4": 10,
                "kunchev_fig5": 10, "kunchev_fig6": 17, "quarter_car": 2}


@pytest.mark.parametrize("name", sorted(EXPECTED_DOF))
def test_drake_matches_closed_form_at_paper_assumptions(name):
    p = paper_assumption_parameters(load_vehicle_parameters(name))
    lm = LinearizeVehicle(p)
    assert lm.num_dof == EXPECTED_DOF[name]
    cf = closed_form_matrices(p)
    assert cf.coordinates == lm.coordinates
    chk = compare_with_closed_form(lm.coordinates, lm.M, lm.K_elastic, lm.B, cf, tol=1e-9)
    assert chk.passed, (chk.max_rel, chk.differences[:5])
    assert not chk.differences


@pytest.mark.parametrize("name", ["kunchev_fig1", "kunchev_fig4", "kunchev_fig5"])
def test_pivot_depth_adds_horizontal_kinetic_energy(name):
    """With H, Hd, Hd_i != 0 the multibody M has the horizontal-velocity terms
    the paper drops: sum m h^2 on roll and on pitch, nothing else."""
    p = load_vehicle_parameters(name)
    v = p.values
    lm = LinearizeVehicle(p)
    cf = closed_form_matrices(p)
    mh2 = 4 * v["mp"] * v["H"] ** 2
    if "md" in v and name == "kunchev_fig4":
        mh2 += v["md"] * v["Hd"] ** 2
    for s in p.seats:
        mh2 += s["md"] * s["Hd"] ** 2
    D = lm.M - cf.M
    i_roll, i_pitch = lm.coordinates.index("phi0"), lm.coordinates.index("psi0")
    assert D[i_roll, i_roll] == pytest.approx(mh2, rel=1e-9)
    assert D[i_pitch, i_pitch] == pytest.approx(mh2, rel=1e-9)
    D[i_roll, i_roll] = D[i_pitch, i_pitch] = 0.0
    assert np.max(np.abs(D)) < 1e-9 * np.max(np.abs(cf.M))
    # stiffness and damping do not depend on the arm-pivot depth
    assert np.max(np.abs(lm.K_elastic - cf.C)) < 1e-9 * np.max(np.abs(cf.C))


def test_more_seats_add_rows_and_columns():
    p = load_vehicle_parameters("kunchev_fig5")
    raw = dict(p.values)
    raw.update(md4=70.0, Jd4=4.0, bd4=0.35, Hd4=0.0, cd4=45000.0, betad4=1000.0)
    from drake_susp.vehicle.params import vehicle_parameters_from_dict

    p4 = vehicle_parameters_from_dict({
        "scheme": "kunchev_fig5", "units": "SI", "parameters": raw,
        "layout": {"seat_rows": ["front", "front", "rear", "rear"],
                   "seat_sides": ["left", "right", "right", "left"]}})
    p4 = paper_assumption_parameters(p4)
    lm = LinearizeVehicle(p4)
    assert lm.num_dof == 11 and lm.coordinates[-1] == "zd4"
    chk = compare_with_closed_form(lm.coordinates, lm.M, lm.K_elastic, lm.B,
                                   closed_form_matrices(p4))
    assert chk.passed
    # the seat row couples to bounce with -md4 and to roll with -md4*y4 (left: y = +bd4)
    assert lm.M[0, 10] == pytest.approx(-70.0)
    assert lm.M[1, 10] == pytest.approx(-70.0 * 0.35)


def test_printed_fig1_entries():
    """A few [M1]/[C1]/[B1] cells typed straight from the paper, on round numbers."""
    p = load_vehicle_parameters("kunchev_fig1").replace(
        m0=1000.0, mp=50.0, Lf=1.0, Lb=1.0, Lmpb=0.5, Lmpf=0.4, bf=0.3, cgz=1e5, Lkb=0.5,
        bkf=0.4, crf=2e4, Lcf=0.3, csf=1e4, Lsf=0.2, betarb=2000.0, Lcb=0.25, H=0.0)
    cf = closed_form_matrices(p)
    lm = LinearizeVehicle(p)
    assert cf.M[0, 0] == pytest.approx(1000 + 4 * 50)
    assert cf.M[0, 2] == pytest.approx(2 * 50 * 1.0 - 2 * 50 * (0.5 + 1.0))
    assert cf.C[0, 2] == pytest.approx(2e5 * 1.0 - 2e5 * (1.0 + 0.5))
    assert cf.C[3, 3] == pytest.approx(2e4 * 0.09 + 1e5 * 0.16 + 1e4 * 0.04)
    assert cf.B[5, 5] == pytest.approx(2000 * 0.0625)
    for a, b in ((lm.M, cf.M), (lm.K_elastic, cf.C), (lm.B, cf.B)):
        assert np.allclose(a, b, rtol=0, atol=1e-9 * np.max(np.abs(b)))
