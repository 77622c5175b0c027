"""`drake-susp loads`: outputs, and bad input (one message, exit 2, no
partial output)."""

import json

import numpy as np
import pytest

from drake_susp.cli.main import main
from drake_susp.core.tables import read_columns_csv
from drake_susp.suspension.loader import resolve_model_path

SHORT = "sine:amplitude_mm=80:omega=5:samples=41"


def _redundant(tmp_path):
    """The five-link with a second, identical lateral link."""
    text = resolve_model_path("five_link").read_text()
    text = text.replace("  - name: tierod\n    type: SS", """  - name: lateral_link_twin
    type: SS
    chassis: lateral_chassis
    guided: lateral_upright
    mass: 1.910
    inertia: {frame: rod, moments: [0.0543, 0.0541, 0.000279]}
  - name: tierod
    type: SS""")
    path = tmp_path / "redundant.yaml"
    path.write_text(text)
    return path


def test_motion_csv_plot_and_json(tmp_path, capsys):
    csv, png, js = tmp_path / "r.csv", tmp_path / "r.png", tmp_path / "r.json"
    assert main(["loads", "macpherson_405", "--motion", SHORT, "--csv", str(csv),
                 "--plot", str(png), "--json", str(js)]) == 0
    cols = read_columns_csv(csv)
    assert len(cols["t_s"]) == 41
    for name in ("A0_Fx_N", "A0_Mx_Nm", "A0_Mz_Nm", "A_Fz_N", "B0_Fy_N", "B_Fx_N", "C0_Fz_N",
                 "C_Fx_N", "J_Fy_N", "spring_force_N", "damper_force_N", "R_C0_Nm", "F_R_N",
                 "lower_control_arm_revolute_Fx_J_N", "tierod_ball_Fz_W_N"):
        assert name in cols, name
    assert np.allclose(cols["F_R_N"], cols["F_R_right_N"])
    assert png.stat().st_size > 10_000
    peaks = json.loads(js.read_text())["peaks"]
    assert peaks["lower_control_arm_ball"]["peak_F_N"] == pytest.approx(
        np.max(np.linalg.norm([cols[f"A_F{a}_N"] for a in "xyz"], axis=0)), rel=1e-9)
    assert "A0" in capsys.readouterr().out


def test_case_json_and_joint_filter(tmp_path):
    js = tmp_path / "c.json"
    assert main(["loads", "five_link", "--case", "cornering", "--json", str(js),
                 "--joints", "lateral_link_ball,tierod_ball"]) == 0
    table = json.loads(js.read_text())
    case = table["cases"]["cornering"]
    assert set(case["joints"]) == {"lateral_link_ball", "tierod_ball"}
    assert set(case["links"]) == {"upper_front_rod", "upper_back_rod", "lateral_link",
                                  "trailing_link", "tierod"}
    assert case["contact_force_N"]["left"][1] < 0          # towards the turn centre


def _bad(argv, capsys, tmp_path):
    csv = tmp_path / "out.csv"
    code = main(argv + ["--csv", str(csv)])
    err = capsys.readouterr().err
    assert code == 2
    assert not csv.exists() and not list(tmp_path.glob(".out.csv*"))
    assert err.count("\n") == 1 and "Traceback" not in err
    return err


def test_unknown_joint(capsys, tmp_path):
    err = _bad(["loads", "macpherson_405", "--motion", SHORT, "--joints", "A0,Z9"], capsys,
               tmp_path)
    assert "unknown joint 'Z9'" in err and "A0" in err


def test_motion_beyond_reach(capsys, tmp_path):
    err = _bad(["loads", "macpherson_405", "--motion", "sine:amplitude_mm=400:omega=5:samples=21"],
               capsys, tmp_path)
    assert "reachable" in err


def test_redundant_constraint_set(capsys, tmp_path):
    path = _redundant(tmp_path)
    err = _bad(["loads", str(path), "--motion", SHORT], capsys, tmp_path)
    assert "redundant" in err and "lateral_link_twin" in err and str(path) in err


@pytest.mark.parametrize("motion", ["square:amplitude_mm=3", "sine:amp=3",
                                    "sine:omega=-1", "sine:samples=2.5",
                                    "sine:samples=1000001"])
def test_bad_motion_spec(capsys, tmp_path, motion):
    _bad(["loads", "five_link", "--motion", motion], capsys, tmp_path)
