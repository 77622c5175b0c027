"""Chrono suspension JSON import: every DoubleWishbone, MacPhersonStrut and
MultiLink file (copied into tests/data/chrono with Chrono's licence)
converts, assembles with DOF 1 and closes over a sweep; the generic files
reproduce the shipped models built by hand from the same hardpoints (the
five-link with two SS rods where the import uses an RS arm); the parts our
templates cannot express are named."""

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from drake_susp.cli.main import main
from drake_susp.core.errors import SuspensionDataError
from drake_susp.kinematics.sweep import RunKinematicSweep
from drake_susp.suspension.chrono import ConvertChronoSuspension, chrono_to_yaml
from drake_susp.suspension.model import MakeSuspensionModel

DATA = Path(__file__).resolve().parents[1] / "data" / "chrono"
CORNERS = ["DoubleWishbone", "DoubleWishboneCurve", "MacPhersonStrut", "MultiLink",
           "HMMWV_DoubleWishboneFront", "HMMWV_DoubleWishboneRear",
           "HMMWV_DoubleWishboneReducedFront", "HMMWV_DoubleWishboneReducedRear",
           "Sedan_DoubleWishbone", "Sedan_MultiLink", "audi_DoubleWishbone", "audi_MultiLink"]
TRAVEL = np.linspace(-0.06, 0.06, 13)


def _convert(tmp_path, stem, **kw):
    out = tmp_path / f"{stem}.yaml"
    out.write_text(chrono_to_yaml(DATA / f"{stem}.json", **kw))
    return out


@pytest.mark.parametrize("stem", CORNERS)
def test_corner_converts_with_dof_1_and_closes(tmp_path, stem):
    path = _convert(tmp_path, stem)
    text = path.read_text()
    assert f"Project Chrono's {stem}.json" in text.splitlines()[0]
    assert "BSD-3-Clause" in text.splitlines()[1]
    model = MakeSuspensionModel(path)
    res = RunKinematicSweep(model, TRAVEL)
    assert res.assembly.mobility == 1 and model.spec.template == "independent"
    assert res.assembly.design_residual_m < 1e-12     # Chrono's hardpoints close exactly
    assert res.max_residual_m < 1e-10
    c = res.columns
    assert np.all(np.isfinite(c["roll_centre_height_mm"]))
    assert np.all(np.abs(c["roll_centre_height_mm"]) < 1000.0)


def test_solid_axle_converts_with_dof_2(tmp_path):
    """The city bus's four-link axle (no track bar): heave and roll."""
    path = _convert(tmp_path, "CityBus_SolidAxleFront")
    model = MakeSuspensionModel(path)
    res = RunKinematicSweep(model, np.linspace(-0.05, 0.05, 5), "opposite")
    assert res.assembly.mobility == 2 and res.max_residual_m < 1e-10
    assert "steering linkage is not converted" in model.spec.choices


@pytest.mark.parametrize("stem, shipped", [("DoubleWishbone", "double_wishbone"),
                                           ("MultiLink", "five_link")])
def test_generic_files_reproduce_the_shipped_models(tmp_path, stem, shipped):
    """Same kinematics as the hand-made shipped files (five_link models
    Chrono's upper A-arm as two SS rods, the import as one RS arm)."""
    a = RunKinematicSweep(MakeSuspensionModel(_convert(tmp_path, stem)), TRAVEL).columns
    b = RunKinematicSweep(MakeSuspensionModel(shipped), TRAVEL).columns
    for key in ("camber_deg", "toe_deg", "roll_centre_height_mm", "fvic_y_mm", "svic_x_mm",
                "half_track_change_mm", "spring_motion_ratio", "dx_wc_mm"):
        np.testing.assert_allclose(a[key], b[key], rtol=1e-8, atol=1e-8, err_msg=key)


def test_spring_curve_is_linearised_at_the_design_length(tmp_path):
    """HMMWV front: k is the slope of the (linearly interpolated) curve's
    segment at the design deflection and the equivalent free length gives
    the curve's force there."""
    raw = ConvertChronoSuspension(DATA / "HMMWV_DoubleWishboneFront.json")
    src = json.loads((DATA / "HMMWV_DoubleWishboneFront.json").read_text())["Spring"]
    spring = next(f for f in raw["force_elements"] if f["type"] == "spring")
    hp = raw["hardpoints"]
    L = np.linalg.norm(np.subtract(hp[spring["point"]], hp[spring["chassis"]]))
    curve = np.array(src["Spring Curve Data"])
    d = L - src["Free Length"]
    F = np.interp(d, curve[:, 0], curve[:, 1])
    assert spring["stiffness"] * (L - spring["free_length"]) == pytest.approx(F, rel=1e-9)
    h = 1e-4                                 # central difference inside the segment
    slope = (np.interp(d + h, curve[:, 0], curve[:, 1])
             - np.interp(d - h, curve[:, 0], curve[:, 1])) / (2 * h)
    assert spring["stiffness"] == pytest.approx(slope, rel=1e-9)


def test_static_camber_and_toe_are_carried_over(tmp_path):
    src = json.loads((DATA / "DoubleWishbone.json").read_text())
    src["Camber Angle (deg)"], src["Toe Angle (deg)"] = -1.5, 0.25
    f = tmp_path / "dw_aligned.json"
    f.write_text(json.dumps(src))
    out = tmp_path / "dw_aligned.yaml"
    out.write_text(chrono_to_yaml(f))
    c = RunKinematicSweep(MakeSuspensionModel(out), np.array([0.0])).columns
    np.testing.assert_allclose([c["camber_deg"][0], c["toe_deg"][0]], [-1.5, 0.25], atol=1e-9)


def test_masses_and_units_are_carried_over(tmp_path):
    spec = MakeSuspensionModel(_convert(tmp_path, "MacPhersonStrut")).spec
    src = json.loads((DATA / "MacPhersonStrut.json").read_text())
    assert sum(m.mass for m in spec.guided.mass_elements) == pytest.approx(
        src["Spindle"]["Mass"] + src["Upright"]["Mass"])
    arm = next(l for l in spec.links if l.type == "RS")
    assert arm.mass == src["Control Arm"]["Mass"]
    np.testing.assert_allclose(np.linalg.eigvalsh(arm.inertia),
                               np.sort(src["Control Arm"]["Inertia"]), rtol=1e-12)
    k = next(f for f in spec.force_elements if f.type == "spring")
    assert k.stiffness == src["Spring"]["Spring Coefficient"]          # N/m, SI as Chrono


def test_what_cannot_be_expressed_is_named(tmp_path, capsys):
    with pytest.raises(SuspensionDataError, match="ThreeLinkIRS.*spherical joint"):
        ConvertChronoSuspension(DATA / "ThreeLinkIRS.json")
    out = tmp_path / "axle.yaml"
    assert main(["import-chrono", str(DATA / "SolidAxle.json"), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "1 degree(s) of freedom" in err and "Traceback" not in err
    assert not out.exists()


def test_import_command(tmp_path, capsys):
    out = tmp_path / "ml.yaml"
    assert main(["import-chrono", str(DATA / "MultiLink.json"), "--out", str(out),
                 "--name", "generic_multilink"]) == 0
    assert "DOF 1" in capsys.readouterr().out
    assert yaml.safe_load(out.read_text())["name"] == "generic_multilink"


def test_damper_curve_is_linearised_at_zero_speed():
    """DoubleWishboneCurve: the damping curve is 9000 N per 0.4 m/s about 0."""
    raw = ConvertChronoSuspension(DATA / "DoubleWishboneCurve.json")
    damper = next(f for f in raw["force_elements"] if f["type"] == "damper")
    src = json.loads((DATA / "DoubleWishboneCurve.json").read_text())["Shock"]
    curve = np.array(src["Damping Curve Data"])
    i0 = int(np.argmin(np.abs(curve[:, 0])))
    assert damper["damping"] == pytest.approx(
        (curve[i0 + 1, 1] - curve[i0 - 1, 1]) / (curve[i0 + 1, 0] - curve[i0 - 1, 0]))
