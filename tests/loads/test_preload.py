"""Prescribed-motion preload consistent with the static load cases: the
support springs carry the vertical load case at design, so the road force
at rest at design is the corner weight; lift-off is flagged."""

import json

import numpy as np
import pytest

from drake_susp.cli.main import main
from drake_susp.core.tables import read_columns_csv
from drake_susp.kinematics.motion import RunMotionAnalysis, sinusoidal_travel
from drake_susp.loads import ComputeJointLoads, ComputeLoadCases, PreloadModel
from drake_susp.loads.cases import G0
from drake_susp.suspension.model import MakeSuspensionModel

SPRUNG = ("macpherson_405", "five_link", "double_wishbone")


@pytest.mark.parametrize("name", SPRUNG)
def test_at_rest_at_design_the_road_force_is_the_corner_weight(name):
    """v = v' = 0 at zero travel: the inverse dynamics of the preloaded model
    gives F_R = m_c g and the spring tension of the vertical load case (an
    independent solve: the load case takes F_R as given and solves for the
    spring; here the spring is given and F_R solved for); every joint
    reaction is that of the load case."""
    model = MakeSuspensionModel(name)
    pre, springs = PreloadModel(model)
    assert set(springs) == {"spring"}
    res = ComputeJointLoads(pre, RunMotionAnalysis(pre, [0.0], [0.0], [0.0], [0.0]))
    weight = model.spec.extra["load_cases"]["corner_mass_kg"] * G0
    assert res.drive_force_N[0, 0] == pytest.approx(weight, rel=1e-9)
    case = ComputeLoadCases(model, ["vertical"])
    T = case.support_tension_N["spring"][0]
    assert res.elements["spring"]["tension_N"][0] == pytest.approx(T, rel=1e-9)
    assert springs["spring"].tension_N == pytest.approx(T, rel=1e-12)
    scale = max(np.abs(r.F_W).max() for r in case.loads.reactions.values())
    for joint, r in case.loads.reactions.items():
        assert np.allclose(res.reactions[joint].F_W[0], r.F_W[0], atol=1e-9 * scale), joint
    # the data file's own preload does not carry the corner
    assert springs["spring"].data_tension_N != pytest.approx(T, rel=1e-3)


def test_macpherson_road_force_stays_a_push_under_the_80_mm_sine():
    """With the load-case preload the 405's road force is the tyre load:
    positive throughout (the data file's free length lets it pull).  The
    preload adds one constant spring force along the same motion."""
    model = MakeSuspensionModel("macpherson_405")
    pre, _ = PreloadModel(model)
    t = np.linspace(0.0, 2 * np.pi / 5, 201)
    motion = RunMotionAnalysis(model, t, *sinusoidal_travel(t, 0.08, 5.0), points=False)
    res = ComputeJointLoads(pre, motion)
    data = ComputeJointLoads(model, motion)
    assert not res.lift_off.any() and data.lift_off.any()
    # same motion, same masses: the preload only adds its constant spring force
    dT = res.elements["spring"]["tension_N"] - data.elements["spring"]["tension_N"]
    assert np.ptp(dT) < 1e-9 * np.abs(dT).max()


def test_cli_flags_lift_off(tmp_path, capsys):
    """The five-link's stiff damper lifts the wheel in fast rebound: the flag
    column marks exactly the negative road forces and one warning line says so."""
    csv, js = tmp_path / "f.csv", tmp_path / "f.json"
    assert main(["loads", "five_link", "--motion", "sine:amplitude_mm=80:omega=5:samples=81",
                 "--csv", str(csv), "--json", str(js)]) == 0
    cols = read_columns_csv(csv)
    flag = cols["F_R_left_lift_off"]
    assert np.array_equal(flag, (cols["F_R_left_N"] < 0).astype(float)) and flag.any()
    err = capsys.readouterr()
    assert err.err.count("warning: road force F_R < 0") == 1 and "lift off" in err.err
    assert "preload: spring carries" in err.out
    out = json.loads(js.read_text())
    assert out["preload"] == "load_case" and out["lift_off_samples"] == int(flag.sum())


def test_cli_data_preload_option(tmp_path, capsys):
    csv = tmp_path / "m.csv"
    motion = "sine:amplitude_mm=80:omega=5:samples=81"
    assert main(["loads", "macpherson_405", "--motion", motion, "--csv", str(csv)]) == 0
    assert "warning" not in capsys.readouterr().err
    assert read_columns_csv(csv)["F_R_N"].min() > 0
    assert main(["loads", "macpherson_405", "--motion", motion, "--csv", str(csv),
                 "--preload", "data"]) == 0
    assert "lift off" in capsys.readouterr().err
    assert read_columns_csv(csv)["F_R_N"].min() < 0


def test_preload_without_load_cases_is_refused_cleanly(tmp_path, capsys):
    from drake_susp.suspension.loader import resolve_model_path
    path = tmp_path / "no_cases.yaml"
    path.write_text(resolve_model_path("five_link").read_text().split("load_cases:")[0])
    csv = tmp_path / "out.csv"
    motion = "sine:amplitude_mm=20:omega=5:samples=21"
    assert main(["loads", str(path), "--motion", motion, "--csv", str(csv)]) == 2
    err = capsys.readouterr().err
    assert "load_cases" in err and "--preload data" in err and err.count("\n") == 1
    assert not csv.exists() and not list(tmp_path.glob(".out.csv*"))
    assert main(["loads", str(path), "--motion", motion, "--csv", str(csv),
                 "--preload", "data"]) == 0
