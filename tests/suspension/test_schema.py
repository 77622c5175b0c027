"""Issue 12, data files: every malformed value is refused by the loader,
before any computation, with one SuspensionDataError naming the file and the
field (the fuzz run's 22 tracebacks and the clean exits that named no file)."""

import copy

import pytest
import yaml

from drake_susp.cli.main import main
from drake_susp.core.errors import SuspensionDataError
from drake_susp.suspension.loader import load_suspension, resolve_model_path
from drake_susp.vehicle.params import load_vehicle_parameters, resolve_vehicle_file

HUGE = 10 ** 400                      # a 401-digit integer


def _raw(path):
    return yaml.safe_load(path.read_text())


def _set(raw, dotted, value):
    """raw['a']['b'][0]['c'] = value for dotted 'a.b.0.c'."""
    *head, last = dotted.split(".")
    node = raw
    for k in head:
        node = node[int(k)] if isinstance(node, list) else node[k]
    node[int(last) if isinstance(node, list) else last] = value


# (dotted path to mutate, new value, field named in the message, words in the reason)
SUSPENSION_CASES = [
    ("units.length", ["mm"], "units.length", "expected a string such as 'mm', got a list"),
    ("units.inertia", {"a": 1}, "units.inertia", "got a mapping"),
    ("axes.x", ["rearward"], "axes", "expected a direction"),
    ("template", ["independent"], "template", "got a list"),
    ("side", ["left"], "side", "got a list"),
    ("links.1.inertia.units", ["list"], "inertia.units", "got a list"),
    ("links.0.inertia", 5, "links[0] 'lower_control_arm'.inertia", "or a mapping"),
    ("force_elements", 5, "force_elements", "expected a list"),
    ("guided_body.mass_elements", 5, "guided_body.mass_elements", "expected a list"),
    ("guided_body.wheels", {"side": "left"}, "guided_body.wheels", "expected a list"),
    ("guided_body", [1, 2], "guided_body", "expected a mapping"),
    ("hardpoints", [1, 2, 3], "hardpoints", "expected a mapping"),
    ("hardpoints.C0", [HUGE, 0.0, 0.0], "hardpoints.C0[0]", "401 digits is too large"),
    ("hardpoints.C0", [1e300, 0.0, 0.0], "hardpoints.C0[0]", "physical range of a length"),
    ("hardpoints.C0", [float("nan"), 0.0, 0.0], "hardpoints.C0[0]", "finite"),
    ("hardpoints.C0", [0.0, 0.0], "hardpoints.C0", "list of 3 numbers, got 2"),
    ("hardpoints.C0", 5.0, "hardpoints.C0", "expected a list of numbers"),
    ("hardpoints.C0", [True, 0.0, 0.0], "hardpoints.C0[0]", "boolean"),
    ("force_elements.0.stiffness", HUGE, "stiffness", "too large"),
    ("force_elements.0.stiffness", 1e30, "stiffness", "physical range of a stiffness"),
    ("force_elements.0.stiffness", "stiff", "stiffness", "expected a number"),
    ("guided_body.mass_elements.0.mass", 1e30, "mass", "physical range of a mass"),
    ("guided_body.mass_elements.0.mass", [1.0], "mass", "got a list"),
    ("links.0.steer", "yes", "steer", "expected true or false"),
    ("description", ["x"], "description", "got a list"),
    ("source", "a book", "source", "expected a mapping"),
    ("mobility", float("inf"), "mobility", "finite"),
]

# blocks added by the kc branch (double_wishbone carries them all)
EXTRA_CASES = [
    ("axle_2s1c", "load_cases.support", 5, "load_cases.support", "expected a list"),
    ("axle_2s1c", "load_cases.corner_mass", 1e30, "load_cases.corner_mass",
     "physical range of a mass"),
    ("double_wishbone", "bushings.0.translational_stiffness", [1e30, 1.0, 1.0],
     "translational_stiffness[0]", "physical range of a stiffness"),
    ("double_wishbone", "bushings.0.frame", ["link"], "bushings[0].frame", "got a list"),
    ("double_wishbone", "vehicle.brakes", ["outboard"], "vehicle.brakes", "got a list"),
    ("double_wishbone", "vehicle.wheelbase", 10 ** 400, "vehicle.wheelbase", "too large"),
]


@pytest.mark.parametrize("model, dotted, value, field, words", EXTRA_CASES,
                         ids=[c[1] for c in EXTRA_CASES])
def test_extra_blocks_are_refused_by_name(tmp_path, model, dotted, value, field, words):
    raw = _raw(resolve_model_path(model))
    _set(raw, dotted, copy.deepcopy(value))
    path = tmp_path / "m.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    with pytest.raises(SuspensionDataError) as info:
        load_suspension(str(path))
    assert field in info.value.field and words in info.value.reason, str(info.value)


@pytest.mark.parametrize("dotted, value, field, words", SUSPENSION_CASES,
                         ids=[c[0] + ":" + type(c[1]).__name__ for c in SUSPENSION_CASES])
def test_suspension_field_is_refused_by_name(tmp_path, dotted, value, field, words):
    raw = _raw(resolve_model_path("macpherson_405"))
    _set(raw, dotted, copy.deepcopy(value))
    path = tmp_path / "m.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    with pytest.raises(SuspensionDataError) as info:
        load_suspension(str(path))
    msg = str(info.value)
    assert msg.startswith(f"{path}: field '") and "\n" not in msg, msg
    assert field in info.value.field, msg
    assert words in info.value.reason, msg


VEHICLE_CASES = [
    ("quarter_car", "scheme", ["quarter_car"], "scheme", "got a list"),
    ("quarter_car", "units", ["SI"], "units", "got a list"),
    ("quarter_car", "sources", 5, "sources", "expected a mapping"),
    ("quarter_car", "parameters", 5, "parameters", "expected a mapping"),
    ("quarter_car", "parameters.k_s", HUGE, "k_s", "401 digits is too large"),
    ("quarter_car", "parameters.k_s.value", HUGE, "k_s", "too large"),
    ("quarter_car", "parameters.m_s.value", 1e30, "m_s", "physical range of a mass"),
    ("quarter_car", "parameters.m_s.value", [340.0], "m_s", "got a list"),
    ("quarter_car", "parameters.m_s.value", ".nan", "m_s", "finite"),
    ("quarter_car", "parameters.k_s.unit", "N/in", "k_s.unit", "stiffness unit such as"),
    ("quarter_car", "parameters.k_s.unit", ["N/m"], "k_s.unit", "got a list"),
    ("quarter_car", "parameters.m_s.source", {"a": 1}, "m_s.source", "got a mapping"),
    ("kunchev_fig5", "layout", 5, "layout", "expected a mapping"),
    ("kunchev_fig5", "layout.seat_rows", 5, "layout.seat_rows", "expected a list"),
    ("kunchev_fig1", "parameters.Lkb.value", 0, "Lkb", "zero-length"),
    ("kunchev_fig1", "parameters.Lkb.value", 0.0, "Lkb", "zero-length"),
]


@pytest.mark.parametrize("model, dotted, value, field, words", VEHICLE_CASES,
                         ids=[f"{c[0]}:{c[1]}:{type(c[2]).__name__}" for c in VEHICLE_CASES])
def test_vehicle_field_is_refused_by_name(tmp_path, model, dotted, value, field, words):
    shipped = resolve_vehicle_file(model)
    raw = _raw(shipped)
    if raw.get("extends"):
        raw["extends"] = str(shipped.parent / raw["extends"])
    if value == ".nan":
        value = float("nan")
    if dotted == "parameters.k_s":
        raw["parameters"]["k_s"] = value
    else:
        _set(raw, dotted, copy.deepcopy(value))
    path = tmp_path / "v.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    with pytest.raises(SuspensionDataError) as info:
        load_vehicle_parameters(path)
    msg = str(info.value)
    assert msg.startswith(f"{path}: field '") and "\n" not in msg, msg
    assert field in info.value.field, msg
    assert words in info.value.reason, msg


def test_vehicle_parameter_in_its_own_unit_is_converted(tmp_path):
    """One unit vocabulary: k_s given in N/mm equals the SI value."""
    shipped = resolve_vehicle_file("quarter_car")
    raw = _raw(shipped)
    raw["parameters"]["k_s"] = {"value": 25.6, "unit": "N/mm"}
    raw["parameters"]["m_u"] = {"value": 40000.0, "unit": "g"}
    path = tmp_path / "v.yaml"
    path.write_text(yaml.safe_dump(raw))
    p, ref = load_vehicle_parameters(path), load_vehicle_parameters(shipped)
    assert p["k_s"] == pytest.approx(ref["k_s"], rel=1e-15)
    assert p["m_u"] == pytest.approx(ref["m_u"], rel=1e-15)


def test_suspension_explicit_units_equal_the_derived_default(tmp_path):
    """macpherson_405 is in mm, so its stiffness is in N/mm: writing
    units.stiffness: N/m with the value times 1000 gives the same spring."""
    raw = _raw(resolve_model_path("macpherson_405"))
    k_file = raw["force_elements"][0]["stiffness"]
    raw["units"]["stiffness"] = "N/m"
    raw["force_elements"][0]["stiffness"] = k_file * 1e3
    path = tmp_path / "m.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    a = load_suspension(str(path)).force_elements[0].stiffness
    b = load_suspension("macpherson_405").force_elements[0].stiffness
    assert a == pytest.approx(b, rel=1e-15) and b == pytest.approx(k_file * 1e3, rel=1e-15)


@pytest.mark.parametrize("argv_of", [
    lambda p: ["kinematics", str(p), "--travel=-10:10:5", "--quiet"],
    lambda p: ["describe", str(p)],
])
def test_cli_exits_2_naming_the_file(tmp_path, capsys, argv_of):
    raw = _raw(resolve_model_path("macpherson_405"))
    raw["units"]["length"] = ["mm"]
    path = tmp_path / "m.yaml"
    path.write_text(yaml.safe_dump(raw))
    assert main(argv_of(path)) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1
    assert f"{path}: field 'units.length'" in err


def test_modal_cli_exits_2_for_a_huge_mass(tmp_path, capsys):
    raw = _raw(resolve_vehicle_file("quarter_car"))
    raw["parameters"]["m_s"] = 1e30
    path = tmp_path / "v.yaml"
    path.write_text(yaml.safe_dump(raw))
    assert main(["modal", str(path), "--no-ride"]) == 2
    err = capsys.readouterr().err
    assert f"{path}: field 'm_s'" in err and "Traceback" not in err


def test_rigid_axle_needs_both_wheels(tmp_path):
    raw = _raw(resolve_model_path("axle_2s1c"))
    del raw["guided_body"]["wheels"][1]
    path = tmp_path / "a.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    with pytest.raises(SuspensionDataError, match="needs a left and a right wheel"):
        load_suspension(str(path))


@pytest.mark.parametrize("model, edit, names", [
    ("kunchev_fig1", {"J0x": 5.0}, "J0x, J0y, J0z"),      # 5 + 1800 < 2000
    ("kunchev_fig3", {"Jgry": 1e3}, "Jgrx, Jgry"),
])
def test_vehicle_inertias_must_be_a_rigid_body(tmp_path, model, edit, names):
    """Drake refused these with a bare 'IsPhysicallyValid' RuntimeError."""
    shipped = resolve_vehicle_file(model)
    raw = _raw(shipped)
    raw["extends"] = str(shipped.parent / raw["extends"])
    raw["parameters"].update(edit)
    path = tmp_path / "v.yaml"
    path.write_text(yaml.safe_dump(raw))
    with pytest.raises(SuspensionDataError) as info:
        load_vehicle_parameters(path)
    assert info.value.field == names and "not those of a rigid body" in info.value.reason
