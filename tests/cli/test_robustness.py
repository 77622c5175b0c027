"""Behaviour found in review: geometry edge cases in the loader, a kingpin
point riding on the carrier, option-dependent assembly, outputs that must
survive a failed run, non-finite CLI input, several dampers."""

import numpy as np
import pytest

from drake_susp import MakeSuspensionModel, RunKinematicSweep, SuspensionDataError
from drake_susp.cli.main import main
from drake_susp.core.errors import AssemblyError
from drake_susp.kinematics.position import SolveOptions
from drake_susp.kinematics.assembly import AssembleModel, MakeClosure
from conftest import _shipped_raw as _raw, _write_yaml as _write


def test_rs_apex_on_hinge_line_is_a_data_error(tmp_path):
    raw = _raw("macpherson_405")
    e, d = np.array(raw["hardpoints"]["lca_chassis_front"]), np.array(raw["hardpoints"]["lca_chassis_back"])
    raw["hardpoints"]["lca_upright"] = list(map(float, 0.5 * (e + d)))
    with pytest.raises(SuspensionDataError) as info:
        MakeSuspensionModel(str(_write(tmp_path, "apex_on_hinge", raw)))
    assert "lower_control_arm" in str(info.value) and "hinge" in str(info.value)


def test_kingpin_upper_point_on_the_carrier_moves_with_it(tmp_path):
    """Declare the steering axis from A1 to j1 (both on the carrier): the
    caster must follow the closed form from the moving points, taken from
    the plant's body pose (an independent route)."""
    raw = _raw("macpherson_405")
    raw["guided_body"]["kingpin"] = {"lower": "lca_upright", "upper": "strut_upright_upper"}
    model = MakeSuspensionModel(str(_write(tmp_path, "kingpin_on_carrier", raw)))
    s = np.linspace(-0.06, 0.06, 13)
    res = RunKinematicSweep(model, s)
    X = res.body_poses["upright"]
    cp = model.carrier_points
    L = np.einsum("nij,j->ni", X[:, :3, :3], cp["lca_upright"]) + X[:, :3, 3]
    U = np.einsum("nij,j->ni", X[:, :3, :3], cp["strut_upright_upper"]) + X[:, :3, 3]
    e = (U - L) / np.linalg.norm(U - L, axis=1)[:, None]
    caster = np.degrees(np.arctan2(-e[:, 0], e[:, 2]))
    np.testing.assert_allclose(res.columns["caster_deg"], caster, atol=1e-9)
    # and the caster gain is the derivative of that curve
    fine = RunKinematicSweep(model, np.linspace(-1e-4, 1e-4, 3), poses=False)
    fd = np.diff(fine.columns["caster_deg"][[0, 2]])[0] / 0.2
    assert abs(fine.columns["caster_gain_deg_per_mm"][1] - fd) < 1e-6


def test_assembly_honours_the_options_of_each_call():
    model = MakeSuspensionModel("macpherson_405")
    AssembleModel(model)                               # default tolerance accepts 1.7e-7 m
    with pytest.raises(AssemblyError, match="misses"):
        AssembleModel(model, SolveOptions(design_tolerance=1e-9))
    q, report = AssembleModel(model)
    assert report.design_residual_m < 1e-6


def test_failed_output_keeps_existing_files(tmp_path, capsys):
    csv = tmp_path / "out.csv"
    csv.write_text("previous run\n")
    bad_html = tmp_path / "adir.html"
    bad_html.mkdir()
    code = main(["kinematics", "macpherson_405", "--travel", "-2:2:1", "--csv", str(csv),
                 "--html", str(bad_html)])
    assert code == 2
    assert csv.read_text() == "previous run\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["adir.html", "out.csv"]
    assert "Traceback" not in capsys.readouterr().err


@pytest.mark.parametrize("argv", [
    ["kinematics", "macpherson_405", "--travel", "0:inf:1"],
    ["kinematics", "macpherson_405", "--travel", "nan:1:1"],
    ["kinematics", "axle_2s1c", "--roll", "-1:1:0.5", "--mode", "opposite"],
    ["kinematics", "macpherson_405", "--mode", "opposite"],
    ["motion", "macpherson_405", "--amplitude", "nan"],
    ["motion", "macpherson_405", "--omega", "inf"],
    ["motion", "macpherson_405", "--mode", "opposite"],
])
def test_cli_rejects_with_one_line(argv, capsys):
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("drake-susp: error:")


def test_two_dampers_get_one_column_each(tmp_path):
    """A second damper must not overwrite the first one's motion ratio; each
    column equals the rate of its own length (np.gradient route)."""
    raw = _raw("macpherson_405")
    raw["force_elements"].append({"name": "extra_damper", "type": "damper",
                                  "chassis": "spring_chassis", "body": "upright",
                                  "point": "lca_upright", "damping": 0.0})
    model = MakeSuspensionModel(str(_write(tmp_path, "two_dampers", raw)))
    s = np.linspace(-0.02, 0.02, 401)
    c = RunKinematicSweep(model, s, poses=False).columns
    for name in ("damper", "extra_damper"):
        rate = np.gradient(c[f"{name}_length_mm"], c["travel_mm"])
        np.testing.assert_allclose(c[f"{name}_motion_ratio"][5:-5], rate[5:-5], atol=1e-6)
    assert "spring_motion_ratio" in c


def test_multilink_steer_axis_from_finite_differences():
    """Conventions: the five-link steering axis is the carrier's screw axis
    when the rack moves with the spring locked.  Rebuild it from two poses
    solved with the rack at +-h and the spring held at its design length
    (central differences of the plant's body poses) and compare caster and
    KPI with the sweep's analytic values."""
    from drake_susp.kinematics import metrics as km
    from drake_susp.kinematics.position import SolvePose
    from drake_susp.kinematics.sweep import SpringLengthRow

    model = MakeSuspensionModel("five_link")
    q0, _ = AssembleModel(model)
    closure = MakeClosure(model, [])
    row = SpringLengthRow(model, closure.kin)
    closure = MakeClosure(model, [row.driver()])
    closure.set_positions(q0)
    r0, _ = closure.evaluate()
    L0 = r0[closure.n_constraints]
    plant, ctx = model.plant, model.CreateContext()
    body = plant.GetBodyByName(model.guided)
    W_B = model.carrier_points[model.spec.guided.wheels[0].center_point]
    h = 1e-5
    poses = []
    for rack in (-h, h):
        q, *_ = SolvePose(closure, q0, np.array([L0, rack]))
        plant.SetPositions(ctx, q)
        poses.append(plant.EvalBodyPoseInWorld(ctx, body).GetAsMatrix4())
    (Rm, pm), (Rp, pp) = [(X[:3, :3], X[:3, :3] @ W_B + X[:3, 3]) for X in poses]
    S = (Rp - Rm) @ (0.5 * (Rp + Rm)).T / (2 * h)
    omega = np.array([S[2, 1] - S[1, 2], S[0, 2] - S[2, 0], S[1, 0] - S[0, 1]]) / 2
    v_W = (pp - pm) / (2 * h)
    point, direction, _ = km.screw_axis(omega, v_W, 0.5 * (pp + pm))
    e = direction * np.sign(direction[2])
    sweep = RunKinematicSweep(model, np.array([0.0]), poses=False).columns
    assert abs(np.degrees(km.caster(e)) - sweep["caster_deg"][0]) < 1e-5
    assert abs(np.degrees(km.kingpin_inclination(e, 1.0)) - sweep["kpi_deg"][0]) < 1e-5


@pytest.mark.parametrize("name", ["macpherson_405", "five_link"])
def test_steer_sweep_moves_the_tie_rod_end_with_the_rack(name):
    """Steer sweep: the tie rod's inner end follows the rack by exactly the
    prescribed travel, its length is kept, the wheel centre stays at its
    design height; the steer gradient is the derivative of the toe curve."""
    model = MakeSuspensionModel(name)
    p = np.linspace(-0.03, 0.03, 61)
    res = RunKinematicSweep(model, p, "steer")
    c = res.columns
    np.testing.assert_allclose(c["rack_travel_mm"], p * 1e3)
    np.testing.assert_allclose(c["dz_wc_mm"], 0.0, atol=1e-9)
    spec = model.spec
    tie = next(l for l in spec.links if l.steer)
    B0, B1 = spec.point(tie.chassis[0]), spec.point(tie.guided[0])
    length = np.linalg.norm(B1 - B0)
    X = res.body_poses[model.guided]
    B1_now = np.einsum("nij,j->ni", X[:, :3, :3], model.carrier_points[tie.guided[0]]) \
        + X[:, :3, 3]
    B0_now = B0 + p[:, None] * spec.rack_direction
    np.testing.assert_allclose(np.linalg.norm(B1_now - B0_now, axis=1), length, atol=1e-9)
    rate = np.gradient(c["toe_deg"], c["rack_travel_mm"])
    np.testing.assert_allclose(c["toe_per_rack_deg_per_mm"][2:-2], rate[2:-2], atol=2e-4)
    assert np.ptp(c["steer_angle_deg"]) > 5.0           # the wheel really steers


def test_steer_sweep_needs_a_steerable_corner():
    with pytest.raises(ValueError, match="steer"):
        RunKinematicSweep(MakeSuspensionModel("axle_2s1c"), np.array([0.01]), "steer")


def test_staged_outputs_refuse_a_path_named_twice(tmp_path):
    from drake_susp.core.io import staged_outputs
    with pytest.raises(OSError, match="twice"):
        with staged_outputs(tmp_path / "a.csv", tmp_path / "sub" / ".." / "a.csv"):
            pass
    assert list(tmp_path.iterdir()) == []


def test_staged_outputs_refuse_a_write_protected_file(tmp_path):
    import os
    from drake_susp.core.io import staged_outputs
    ro = tmp_path / "ro.csv"
    ro.write_text("keep\n")
    ro.chmod(0o444)
    if os.access(ro, os.W_OK):            # root ignores permissions
        pytest.skip("running as a user who can write read-only files")
    with pytest.raises(OSError, match="write-protected"):
        with staged_outputs(ro):
            pass
    assert ro.read_text() == "keep\n"


def test_staged_outputs_transactions(tmp_path, monkeypatch):
    import os
    from drake_susp.core.io import staged_outputs
    deep = tmp_path / "new" / "deeper" / "x.csv"
    with pytest.raises(RuntimeError):
        with staged_outputs(deep) as tmp:
            tmp[str(deep)].write_text("partial")
            raise RuntimeError("fail mid-way")
    assert list(tmp_path.iterdir()) == []            # no file, no new directory
    keep = tmp_path / "keep.csv"
    keep.write_text("old")
    keep.chmod(0o640)
    monkeypatch.chdir(tmp_path)
    with staged_outputs("./keep.csv") as tmp:
        tmp["./keep.csv"].write_text("new")
    assert keep.read_text() == "new" and (keep.stat().st_mode & 0o777) == 0o640
