"""The drake-susp command line: bad input gives exit status 2, one line on
stderr naming the file and the field (or the link and the travel), no
traceback and no output or temporary file left behind; the happy paths
write the documented CSV/PNG/HTML/JSON."""

import json
import os

import numpy as np
import pytest

from drake_susp.cli.main import main
from drake_susp.core.tables import read_columns_csv

BAD_CASES = ["unknown_top", "unknown_nested", "missing_point", "deleted_point", "inch",
             "zero_length", "negative_mass", "negative_carrier_mass", "bad_axes",
             "missing_units", "malformed_yaml", "list_document", "empty_document"]
CORNER_COLUMNS = ["travel_mm", "camber_deg", "toe_deg", "caster_deg", "kpi_deg",
                  "scrub_radius_mm", "trail_mm", "dx_wc_mm", "dy_wc_mm",
                  "half_track_change_mm", "residual_m"]
AXLE_COLUMNS = ["travel_mm", "roll_deg", "heave_mm", "dX_P_mm", "dY_P_mm", "phi_Y_deg",
                "phi_Z_deg", "residual_m"]


def _run_failing(capsys, argv):
    rc = main(argv)
    out, err = capsys.readouterr()
    assert rc == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("drake-susp: error: ")
    assert "Traceback" not in err and "Traceback" not in out
    return lines[0]


def _outputs(directory):
    return {"csv": directory / "out.csv", "plot": directory / "out.png",
            "html": directory / "out.html"}


def _kinematics_argv(model, directory, travel="-10:10:5"):
    o = _outputs(directory)
    return ["kinematics", str(model), "--travel", travel, "--csv", str(o["csv"]),
            "--plot", str(o["plot"]), "--html", str(o["html"]), "--quiet"]


def _assert_nothing_written(directory, keep):
    """Only the input file is left: no output, no temporary file."""
    assert sorted(p.name for p in directory.iterdir()) == sorted(keep)


# --------------------------------------------------------------------------
# bad input
# --------------------------------------------------------------------------
@pytest.mark.parametrize("case", BAD_CASES)
def test_bad_file(capsys, bad_yaml, case):
    path, field = bad_yaml(case)
    line = _run_failing(capsys, _kinematics_argv(path, path.parent))
    assert str(path) in line and field in line
    _assert_nothing_written(path.parent, [path.name])


@pytest.mark.parametrize("command", ["describe", "motion"])
def test_bad_file_other_commands(capsys, bad_yaml, command):
    path, field = bad_yaml("missing_point")
    argv = [command, str(path)]
    if command == "motion":
        argv += ["--csv", str(path.parent / "out.csv")]
    line = _run_failing(capsys, argv)
    assert str(path) in line and field in line
    _assert_nothing_written(path.parent, [path.name])


def test_travel_beyond_reach(capsys, tmp_path):
    line = _run_failing(capsys, _kinematics_argv("macpherson_405", tmp_path, "-300:300:1"))
    assert "'lower_control_arm'" in line
    assert "travel -283" in line
    _assert_nothing_written(tmp_path, [])


def test_inconsistent_strut_is_refused(capsys, variant_yaml):
    path = variant_yaml("strut_off_axis")
    line = _run_failing(capsys, _kinematics_argv(path, path.parent))
    assert any(f"'{n}'" in line for n in ("lower_control_arm", "tierod", "strut"))
    _assert_nothing_written(path.parent, [path.name])


@pytest.mark.parametrize("kind", ["no_tierod", "six_rods"])
def test_mobility_mismatch_is_refused(capsys, variant_yaml, kind):
    path = variant_yaml(kind)
    line = _run_failing(capsys, _kinematics_argv(path, path.parent))
    assert "mobility" in line.lower() or "dof" in line.lower()
    _assert_nothing_written(path.parent, [path.name])


@pytest.mark.parametrize("argv,needle", [
    (["kinematics", "macpherson_404"], "macpherson_405"),
    (["kinematics", "macpherson_405", "--travel", "5:-5:1"], "--travel"),
    (["kinematics", "macpherson_405", "--travel", "a:b:c"], "--travel"),
    (["kinematics", "macpherson_405", "--roll", "-5:5:1"], "rigid axle"),
    (["kinematics", "five_link", "--mode", "opposite"], "independent"),
    (["motion", "macpherson_405", "--dt", "0"], "positive"),
])
def test_bad_arguments(capsys, tmp_path, argv, needle):
    line = _run_failing(capsys, argv + ["--csv", str(tmp_path / "out.csv")]
                        if argv[0] == "kinematics" else argv)
    assert needle in line
    _assert_nothing_written(tmp_path, [])


def test_failed_run_leaves_no_csv(capsys, tmp_path):
    """An unsupported plot format is bad input too: the command fails, and
    must not leave the CSV of the failed run behind."""
    line = _run_failing(capsys, ["kinematics", "macpherson_405", "--travel", "-10:10:5",
                                 "--csv", str(tmp_path / "out.csv"),
                                 "--plot", str(tmp_path / "out.xyz")])
    assert "xyz" in line
    _assert_nothing_written(tmp_path, [])


# --------------------------------------------------------------------------
# happy paths
# --------------------------------------------------------------------------
@pytest.fixture(scope="module")
def mac_outputs(tmp_path_factory):
    d = tmp_path_factory.mktemp("mac")
    rc = main(["kinematics", "macpherson_405", "--travel", "-80:80:1", "--csv",
               str(d / "out.csv"), "--plot", str(d / "out.png"), "--quiet"])
    return rc, d


def test_kinematics_csv_and_plot(mac_outputs):
    rc, d = mac_outputs
    assert rc == 0
    cols = read_columns_csv(d / "out.csv")
    for name in CORNER_COLUMNS:
        assert name in cols, name
    assert len(cols["travel_mm"]) == 161
    np.testing.assert_allclose(cols["travel_mm"], np.arange(-80.0, 81.0))
    assert cols["residual_m"].max() <= 1e-9
    # the prescribed travel is the wheel-centre rise
    np.testing.assert_allclose(cols["dz_wc_mm"], cols["travel_mm"], atol=1e-9)
    assert abs(cols["half_track_change_mm"][80]) <= 1e-9
    assert (d / "out.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    _assert_nothing_written(d, ["out.csv", "out.png"])


def test_output_files_respect_umask(mac_outputs):
    """Outputs get the permissions of an ordinary file (0o666 & ~umask),
    not the 0o600 of the temporary file they were renamed from."""
    _, d = mac_outputs
    umask = os.umask(0)
    os.umask(umask)
    for name in ("out.csv", "out.png"):
        assert (d / name).stat().st_mode & 0o777 == 0o666 & ~umask, name


def test_kinematics_axle_csv_html(capsys, tmp_path):
    rc = main(["kinematics", "axle_2s1c", "--mode", "opposite", "--travel", "-80:80:2",
               "--csv", str(tmp_path / "a.csv"), "--html", str(tmp_path / "a.html"),
               "--quiet"])
    out, _ = capsys.readouterr()
    assert rc == 0
    assert "DOF 2 (declared 2)" in out
    cols = read_columns_csv(tmp_path / "a.csv")
    for name in AXLE_COLUMNS:
        assert name in cols, name
    assert len(cols["travel_mm"]) == 81
    np.testing.assert_allclose(cols["dY_P_mm"], -cols["dY_P_mm"][::-1], atol=1e-9)
    np.testing.assert_allclose(cols["heave_mm"], 0.0, atol=1e-9)
    html = (tmp_path / "a.html").read_text()
    assert html.lstrip().lower().startswith("<!doctype html")
    assert "</html>" in html.lower()
    assert "<script src" not in html.lower()         # standalone: nothing fetched
    assert len(html) > 100_000                       # viewer and frames inlined
    _assert_nothing_written(tmp_path, ["a.csv", "a.html"])


def test_kinematics_axle_roll(tmp_path):
    rc = main(["kinematics", "axle_2s1c", "--roll", "-6:6:1", "--csv", str(tmp_path / "r.csv")])
    assert rc == 0
    cols = read_columns_csv(tmp_path / "r.csv")
    np.testing.assert_allclose(cols["roll_deg"], np.arange(-6.0, 7.0), atol=1e-9)
    np.testing.assert_allclose(cols["heave_mm"], 0.0, atol=1e-9)
    np.testing.assert_allclose(cols["left_travel_mm"], -cols["right_travel_mm"], atol=1e-9)


def test_describe_json_macpherson(capsys):
    assert main(["describe", "macpherson_405", "--json"]) == 0
    info = json.loads(capsys.readouterr().out)
    for key in ("bodies", "joints", "constraints", "dof", "hardpoints", "links",
                "parameters"):
        assert key in info, key
    assert info["dof"] == info["declared_mobility"] == 1
    names = {b["name"] for b in info["bodies"]}
    assert {"upright", "lower_control_arm", "tierod", "strut"} <= names
    assert {c["link"] for c in info["constraints"]} == {"lower_control_arm", "tierod"}
    # Fallah's A1 = (503.46, 687.25, 191.5) mm, x rearward, y outboard (right
    # corner), z up -> ISO (x forward, y left, z up) in m: (-x, -y, z)/1000
    a1 = info["hardpoints"]["lca_upright"]
    assert a1["file_mm"] == [503.46, 687.25, 191.5]
    np.testing.assert_allclose(a1["iso_m"], [-0.50346, -0.68725, 0.1915], rtol=0, atol=1e-15)
    # tie rod B0-B1 (Fallah section 6), length by hand
    B0, B1 = np.array([670.85, 312.5, 341.0]), np.array([639.178, 664.471, 292.165])
    tierod = next(l for l in info["links"] if l["name"] == "tierod")
    assert tierod["length_m"] == pytest.approx(np.linalg.norm(B1 - B0) / 1e3, abs=1e-12)
    # Fallah's parameters: k_s = 15.6 N/mm, S0 = 245 mm, r_k = 90 N.mm/rad; the
    # file's damping is 1.2 N.s/mm (the paper's "12" is garbled)
    p = {d["name"]: d for d in info["parameters"]}
    assert p["spring"]["stiffness_SI"] == pytest.approx(15600.0)
    assert p["spring"]["free_length_m"] == pytest.approx(0.245)
    assert p["damper"]["damping_Nspm"] == pytest.approx(1200.0)
    assert p["top_mount_torque"]["stiffness_SI"] == pytest.approx(0.09)


@pytest.mark.parametrize("name,dof,unit", [("five_link", 1, "m"), ("axle_2s1c", 2, "mm"),
                                           ("five_link_lamat_variant", 1, "m")])
def test_describe_json_other_models(capsys, name, dof, unit):
    assert main(["describe", name, "--json"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert info["dof"] == dof
    for hp in info["hardpoints"].values():
        assert set(hp) == {f"file_{unit}", "iso_m"}


def test_describe_text(capsys):
    assert main(["describe", "axle_2s1c"]) == 0
    out = capsys.readouterr().out
    assert "DOF 2" in out and "triangular_arm" in out


def test_motion_csv(capsys, tmp_path):
    rc = main(["motion", "macpherson_405", "--duration", "0.4", "--dt", "0.01",
               "--csv", str(tmp_path / "m.csv")])
    assert rc == 0
    cols = read_columns_csv(tmp_path / "m.csv")
    t = cols["t_s"]
    assert len(t) == 41
    # Fallah: z = 80 mm sin(5 t) (see test_motion.py for the reading)
    np.testing.assert_allclose(cols["travel_mm"], 80.0 * np.sin(5.0 * t), atol=1e-9)
    np.testing.assert_allclose(cols["upright__wheel_center_vz_mps"], cols["travel_rate_mps"],
                               atol=1e-9)
    np.testing.assert_allclose(cols["upright__wheel_center_az_mps2"],
                               cols["travel_accel_mps2"], atol=1e-8)
    for k in ("omega_x_radps", "alpha_z_radps2", "upright__lca_upright_vy_mps"):
        assert k in cols
    _assert_nothing_written(tmp_path, ["m.csv"])
