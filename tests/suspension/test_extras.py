"""Optional data blocks: static alignment, vehicle data, bushings."""

import numpy as np
import pytest
import yaml

from drake_susp.core.errors import SuspensionDataError
from drake_susp.kinematics import metrics as km
from drake_susp.kinematics.sweep import RunKinematicSweep
from drake_susp.suspension.loader import load_suspension, resolve_model_path
from drake_susp.suspension.model import MakeSuspensionModel


def _write(tmp_path, name, edit):
    raw = yaml.safe_load(resolve_model_path(name).read_text())
    edit(raw)
    path = tmp_path / f"{name}_edited.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    return path


def _align(camber, toe):
    def edit(raw):
        w = raw["guided_body"]["wheels"][0]
        del w["spin_axis"]
        w["static_camber_deg"], w["static_toe_deg"] = camber, toe
    return edit


@pytest.mark.parametrize("name", ["double_wishbone", "macpherson_405"])
def test_static_alignment_gives_the_absolute_angles(tmp_path, name):
    """static_camber_deg = -1.2, static_toe_deg = 0.3 (left and right
    corners, file axes of each): the design row reads them back as absolute
    camber and toe, the change columns start at 0; the wheel front really
    points inboard (toe-in) and the top leans inboard (negative camber)."""
    model = MakeSuspensionModel(_write(tmp_path, name, _align(-1.2, 0.3)))
    w = model.spec.guided.wheels[0]
    a = w.spin_axis
    heading = km.heading(a, w.sigma)
    assert heading[0] > 0.99 and w.sigma * heading[1] < 0      # front turned inboard
    assert a[2] > 0                                            # top inboard: axis tips up
    c = RunKinematicSweep(model, np.array([-0.02, 0.0, 0.02])).columns
    # atol 1e-5 deg: assembly turns the 405's carrier by ~1e-7 rad (its printed
    # hardpoints close to 1.8e-7 m); Chrono's close exactly
    tol = 1e-5 if name == "macpherson_405" else 1e-9
    np.testing.assert_allclose([c["camber_deg"][1], c["toe_deg"][1]], [-1.2, 0.3], atol=tol)
    np.testing.assert_allclose([c["camber_change_deg"][1], c["toe_change_deg"][1]], 0.0,
                               atol=1e-12)
    base = RunKinematicSweep(MakeSuspensionModel(name), np.array([-0.02, 0.0, 0.02])).columns
    # the carrier motion is the same: the changes agree to second order in the angles
    np.testing.assert_allclose(c["camber_change_deg"], base["camber_change_deg"], atol=2e-3)


def test_alignment_and_spin_axis_together_is_an_error(tmp_path):
    def edit(raw):
        raw["guided_body"]["wheels"][0]["static_toe_deg"] = 0.1
    with pytest.raises(SuspensionDataError, match=r"wheels\[0\]\.static_toe_deg"):
        load_suspension(_write(tmp_path, "double_wishbone", edit))


@pytest.mark.parametrize("key, value, field", [
    ("axle", "middle", "vehicle.axle"),
    ("brake_front_share", 1.5, "vehicle.brake_front_share"),
    ("brakes", "hub", "vehicle.brakes"),
    ("wheelbase", -2.0, "vehicle.wheelbase"),
    ("colour", "red", "vehicle.colour"),
])
def test_bad_vehicle_data_names_the_field(tmp_path, key, value, field):
    def edit(raw):
        raw["vehicle"][key] = value
    with pytest.raises(SuspensionDataError, match=field.replace(".", r"\.")):
        load_suspension(_write(tmp_path, "double_wishbone", edit))


def test_vehicle_data_in_si():
    v = load_suspension("macpherson_405").extra["vehicle"]
    assert v.axle == "front" and v.wheelbase == pytest.approx(2.669)
    assert v.cg_height == pytest.approx(0.55) and v.tyre_vertical_stiffness == pytest.approx(2e5)
    assert v.share("braking") == pytest.approx(0.7) and v.share("drive") == 1.0
    r = load_suspension("double_wishbone").extra["vehicle"]
    assert r.share("braking") == pytest.approx(0.35) and r.share("drive") == 1.0


@pytest.mark.parametrize("key, value, field", [
    ("link", "no_such_link", r"bushings\[0\]\.link"),
    ("point", "tierod_chassis", r"bushings\[0\]\.point"),
    ("frame", "wheel", r"bushings\[0\]\.frame"),
    ("translational_stiffness", [1.0, -1.0, 1.0], r"bushings\[0\]\.translational_stiffness"),
    ("rotational_stiffness", [1.0, 1.0], r"bushings\[0\]\.rotational_stiffness"),
])
def test_bad_bushing_data_names_the_field(tmp_path, key, value, field):
    def edit(raw):
        raw["bushings"][0][key] = value
    with pytest.raises(SuspensionDataError, match=field):
        load_suspension(_write(tmp_path, "double_wishbone", edit))


def test_bushing_frames_and_units():
    """Link frame of an RS arm: x along the hinge (front to back bushing);
    mm files convert N/mm -> N/m and N*mm/rad -> N*m/rad."""
    spec = load_suspension("macpherson_405")
    b = spec.extra["bushings"][0]
    hinge = spec.point("lca_chassis_back") - spec.point("lca_chassis_front")
    np.testing.assert_allclose(b.R_WF[:, 0], hinge / np.linalg.norm(hinge), atol=1e-12)
    np.testing.assert_allclose(b.R_WF.T @ b.R_WF, np.eye(3), atol=1e-12)
    np.testing.assert_allclose(b.k_translational, [1.5e6, 8e6, 8e6])
    np.testing.assert_allclose(b.k_rotational, [50.0, 500.0, 500.0])


def test_ss_rod_bushing_frame_is_along_the_rod():
    """Link frame of an SS rod: z from its chassis point to its guided point,
    right-handed and orthonormal."""
    spec = load_suspension("five_link")
    links = {l.name: l for l in spec.links}
    checked = 0
    for b in spec.extra["bushings"]:
        link = links[b.link]
        if b.frame != "link" or link.type != "SS":
            continue
        rod = spec.point(link.guided[0]) - spec.point(link.chassis[0])
        np.testing.assert_allclose(b.R_WF[:, 2], rod / np.linalg.norm(rod), atol=1e-12)
        np.testing.assert_allclose(b.R_WF.T @ b.R_WF, np.eye(3), atol=1e-12)
        assert np.linalg.det(b.R_WF) > 0
        checked += 1
    assert checked > 0
