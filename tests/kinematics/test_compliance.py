"""Static compliance against independent routes: the rigid kinematic
answer with stiff bushings, a hand calculation with one compliant
bushing, virtual work, and the kinematic pose at zero load."""

import json

import numpy as np
import pytest
import yaml

from drake_susp.cli.main import main
from drake_susp.kinematics import metrics as km
from drake_susp.kinematics.compliance import LOAD_CASES, MakeCompliancePlant, RunCompliance
from drake_susp.kinematics.sweep import RunKinematicSweep
from drake_susp.suspension.loader import resolve_model_path
from drake_susp.suspension.model import MakeSuspensionModel

CORNERS = ("double_wishbone", "macpherson_405", "five_link")
HELD = ("lateral", "braking", "longitudinal", "aligning")


@pytest.fixture(scope="module")
def corners():
    return {n: MakeSuspensionModel(n) for n in CORNERS}


def _variant(tmp_path, name, edit):
    raw = yaml.safe_load(resolve_model_path(name).read_text())
    edit(raw)
    path = tmp_path / f"{name}_{edit.__name__}.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    return MakeSuspensionModel(path)


def _stiff(k):
    def stiff(raw):
        for b in raw["bushings"]:
            b["translational_stiffness"] = [k] * 3
            # the hinge of an RS arm stays free, as the revolute joint it replaces
            b["rotational_stiffness"] = [0.0, k, k] if b["link"].endswith("control_arm") \
                else [k] * 3
    return stiff


@pytest.mark.parametrize("name", CORNERS)
def test_zero_load_is_the_kinematic_pose(corners, name):
    """At 40 mm of travel and no load the compliant plant stays at the
    rigid kinematic pose (0 Newton iterations) with and without preload."""
    model = corners[name]
    s = 0.04
    kin = RunKinematicSweep(model, np.array([s]))
    X = kin.body_poses[model.guided][0]
    for preload in (True, False):
        for case in LOAD_CASES:
            r = RunCompliance(model, case, [0.0], travel=s, preload=preload)
            assert r.iterations[0] == 0
            cp = MakeCompliancePlant(model, s, preload)
            _, _, Xc = cp.carrier(r.q[0])
            np.testing.assert_allclose(Xc, X, atol=1e-12)
            assert np.all(np.abs(r.columns["toe_change_deg"]) == 0)


@pytest.mark.parametrize("name", CORNERS)
def test_virtual_work_equals_twice_the_elastic_energy(corners, name):
    """Linear case (springs unstressed at the reference, 1 N or 1 N*m):
    load x displacement of its point = 2 x stored energy, to 1e-4 (the
    elastic energy by our own formula, the forces by Drake's elements)."""
    model = corners[name]
    for case in LOAD_CASES:
        r = RunCompliance(model, case, [1.0], preload=False)
        assert r.work_J[0] > 0
        np.testing.assert_allclose(r.work_J[0], 2 * r.energy_J[0], rtol=1e-4, err_msg=case)


def test_stiff_bushings_give_the_rigid_answer(tmp_path):
    """Bushings of 1e9 (N/m, N*m/rad): held travel, the wheel barely moves
    (the rigid linkage cannot: < 1e-6 m and < 5e-6 rad per kN, four
    times that per kN*m of aligning moment), and the
    deviation is the 1/k of an elastic element (1e10 gives a tenth).  The
    vertical case follows the kinematic path: at the loaded wheel-centre
    height the toe, camber and lateral position are those of the rigid
    sweep to < 2e-6 rad and 1e-6 m."""
    m9 = _variant(tmp_path, "double_wishbone", _stiff(1e9))
    m10 = _variant(tmp_path, "double_wishbone", _stiff(1e10))
    for case in HELD:
        c9 = RunCompliance(m9, case, [1000.0]).columns
        c10 = RunCompliance(m10, case, [1000.0]).columns
        per = "per_kNm" if case == "aligning" else "per_kN"
        for key, scale in (("toe_deg", np.pi / 180), ("camber_deg", np.pi / 180),
                           ("dx_wc_mm", 1e-3), ("dy_wc_mm", 1e-3)):
            v9, v10 = c9[f"{key}_{per}"][0] * scale, c10[f"{key}_{per}"][0] * scale
            bound = (5e-6 if "deg" in key else 1e-6) * (4.0 if case == "aligning" else 1.0)
            assert abs(v9) < bound, (case, key, v9)
            if abs(v9) > 1e-9:
                assert abs(v10 / v9 - 0.1) < 0.02, (case, key, v9, v10)
    r = RunCompliance(m9, "vertical", [1000.0])
    dz = r.columns["dz_wc_mm"][0] * 1e-3
    kin = RunKinematicSweep(m9, np.array([dz])).columns
    assert abs((r.columns["toe_change_deg"][0] - kin["toe_deg"][0]) * np.pi / 180) < 2e-6
    assert abs((r.columns["camber_change_deg"][0] - kin["camber_deg"][0]) * np.pi / 180) < 2e-6
    assert abs((r.columns["dy_wc_mm"][0] - kin["dy_wc_mm"][0]) * 1e-3) < 1e-6
    # and the vertical compliance is the inverse wheel rate (its own FD route)
    K = RunKinematicSweep(m9, np.array([-1e-3, 0.0, 1e-3])).columns["wheel_rate_N_per_mm"][1]
    np.testing.assert_allclose(RunCompliance(m9, "vertical", [0.0]).columns[
        "dz_wc_mm_per_kN"][0], 1e3 / K, rtol=2e-3)


def test_one_compliant_bushing_by_hand(tmp_path):
    """Double wishbone without spring (a rigid linkage), one bushing k at
    the inner tie-rod end (isotropic, no moment: the tie rod stays a
    two-force member).  Statics (virtual work with the rack, travel held):
    tie-rod tension T = F.dC/dr / (u.r); deflection T/k along the rod; a
    rack travel (T/k)/(u.r) gives the same carrier motion; toe = dtoe/dr
    times it.  dC/dr and dtoe/dr by central differences of a rigid steer
    sweep.  Tangent compliance at zero load equals it to 1e-6 relative."""
    k = 2.0e6

    def one_bushing(raw):
        raw["force_elements"][0]["stiffness"] = 0.0
        raw["bushings"] = [{"name": "tierod_inner", "link": "tierod", "point": "tierod_chassis",
                            "frame": "link", "translational_stiffness": [k, k, k],
                            "rotational_stiffness": [0.0, 0.0, 0.0]}]
    model = _variant(tmp_path, "double_wishbone", one_bushing)
    spec = model.spec
    w = spec.guided.wheels[0]
    h = 1e-5
    steer = RunKinematicSweep(model, np.array([-h, 0.0, h]), mode="steer")
    X = steer.body_poses[model.guided]
    W = X[1, :3, :3] @ model.carrier_points[w.center_point] + X[1, :3, 3]
    C = km.contact_point(W, X[1, :3, :3] @ w.spin_axis, W[2] - w.loaded_radius)
    p_B = X[1, :3, :3].T @ (C - X[1, :3, 3])
    dC_dr = ((X[2, :3, :3] - X[0, :3, :3]) @ p_B + X[2, :3, 3] - X[0, :3, 3]) / (2 * h)
    dtoe_dr = (steer.columns["toe_deg"][2] - steer.columns["toe_deg"][0]) / (2 * h)
    u = spec.point("tierod_upright") - spec.point("tierod_chassis")
    u /= np.linalg.norm(u)
    ur = u @ spec.rack_direction
    for case in ("lateral", "braking"):
        F = 1000.0 * np.asarray(LOAD_CASES[case][1])          # 1 kN
        T = F @ dC_dr / ur
        hand = dtoe_dr * (T / k) / ur
        got = RunCompliance(model, case, [0.0]).columns["toe_deg_per_kN"][0]
        np.testing.assert_allclose(got, hand, rtol=1e-6, err_msg=case)
        assert abs(hand) > 1e-4


def test_mirrored_pair_and_linearity(corners):
    """The tangent compliance at 0 and the secant at +-100 N agree (small
    loads are linear), and the response is odd in the load."""
    model = corners["double_wishbone"]
    r = RunCompliance(model, "lateral", [-100.0, 0.0, 100.0])
    c = r.columns
    np.testing.assert_allclose(c["toe_change_deg"][2], -c["toe_change_deg"][0], rtol=2e-3)
    np.testing.assert_allclose(c["toe_change_deg"][2] * 10, c["toe_deg_per_kN"][1], rtol=2e-3)


def test_compliance_command(tmp_path, capsys):
    out, csv = tmp_path / "out.json", tmp_path / "sweep.csv"
    assert main(["compliance", "double_wishbone", "--case", "lateral", "--force", "1000",
                 "--json", str(out), "--csv", str(csv), "--range", "-3000:3000:1000",
                 "--travel", "20"]) == 0
    doc = json.loads(out.read_text())
    assert doc["case"] == "lateral" and doc["travel_mm"] == 20.0
    assert set(doc["bushings"]) == {b.name for b in
                                    MakeSuspensionModel("double_wishbone").spec.extra["bushings"]}
    assert doc["preload"] is True and doc["checks"]["newton_iterations"] >= 1
    from drake_susp.core.tables import read_columns_csv
    cols = read_columns_csv(csv)
    np.testing.assert_allclose(cols["load_N"], np.arange(-3000.0, 3001.0, 1000.0))
    assert "toe_deg_per_kN" in cols and "lca_front_bushing_force_N" in cols
    assert "toe" in capsys.readouterr().out


def test_compliance_command_refuses_bad_input(tmp_path, capsys):
    assert main(["compliance", "axle_2s1c", "--case", "lateral"]) == 2
    assert main(["compliance", "double_wishbone", "--case", "lateral",
                 "--csv", str(tmp_path / "x.csv")]) == 2
    assert not (tmp_path / "x.csv").exists()
    err = capsys.readouterr().err
    assert "Traceback" not in err and "--range" in err
