"""Bad input at the library level: every malformed data file gives one
SuspensionDataError naming the file and the field; geometry that cannot
assemble, or travel beyond the reachable range, gives one AssemblyError
naming the link (and the travel).  The CLI side is in test_cli.py."""

import numpy as np
import pytest
import yaml

from drake_susp.core.errors import AssemblyError, SuspensionDataError
from drake_susp.suspension.loader import load_suspension, resolve_model_path
from drake_susp.suspension.model import MakeSuspensionModel
from drake_susp.kinematics.sweep import RunKinematicSweep
from drake_susp.kinematics.assembly import AssembleModel

BAD_CASES = ["unknown_top", "unknown_nested", "missing_point", "deleted_point", "inch",
             "zero_length", "negative_mass", "negative_carrier_mass", "bad_axes",
             "missing_units", "malformed_yaml", "list_document", "empty_document"]


@pytest.mark.parametrize("case", BAD_CASES)
def test_bad_file_names_file_and_field(bad_yaml, case):
    path, field = bad_yaml(case)
    with pytest.raises(SuspensionDataError) as info:
        load_suspension(str(path))
    msg = str(info.value)
    assert str(path) in msg
    assert field in msg, msg
    assert "\n" not in msg
    assert info.value.source == str(path)


def test_the_mutations_are_the_only_problem(tmp_path):
    """Guard: the unmutated copy of the file written the same way loads."""
    raw = yaml.safe_load(resolve_model_path("macpherson_405").read_text())
    path = tmp_path / "ok.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    spec = load_suspension(str(path))
    assert spec.mobility == 1 and len(spec.links) == 3


def test_specific_reasons(bad_yaml):
    """The reason part says what is wrong, in the file's own terms."""
    expect = {"inch": "'inch' is not one of", "zero_length": "zero length",
              "negative_mass": "must be positive", "missing_point": "unknown hardpoint",
              "unknown_top": "unknown key", "bad_axes": "do not span"}
    for case, reason in expect.items():
        path, _ = bad_yaml(case)
        with pytest.raises(SuspensionDataError, match=reason):
            load_suspension(str(path))


def test_variant_with_unknown_offset_point(tmp_path):
    path = tmp_path / "variant.yaml"
    path.write_text(yaml.safe_dump({
        "name": "bad_variant", "extends": "five_link", "units": {"length": "mm"},
        "axes": {"x": "forward", "y": "left", "z": "up"},
        "hardpoint_offsets": {"no_such_point": [1.0, 0.0, 0.0]}}))
    with pytest.raises(SuspensionDataError) as info:
        load_suspension(str(path))
    assert str(path) in str(info.value) and "hardpoint_offsets.no_such_point" in str(info.value)


def test_unknown_model_name_lists_the_shipped_ones():
    with pytest.raises(SuspensionDataError) as info:
        load_suspension("macpherson_404")
    assert "macpherson_405" in str(info.value)


# --------------------------------------------------------------------------
# geometry / reach
# --------------------------------------------------------------------------
def test_inconsistent_strut_does_not_assemble_silently(variant_yaml):
    """The strut top mount C0 300 mm off the carrier's C1-j1 strut axis is
    not a design that rounding can explain: assembling it moves the carrier
    by ~0.3 m.  It must be refused -- an AssemblyError (or, if caught by the
    loader, a SuspensionDataError) whose message names the offending link
    (the strut, or the link that cannot be closed) and how much it misses."""
    path = variant_yaml("strut_off_axis")
    with pytest.raises((AssemblyError, SuspensionDataError)) as info:
        model = MakeSuspensionModel(str(path))
        AssembleModel(model)
        RunKinematicSweep(model, np.array([0.0, 0.01]))
    err = info.value
    msg = str(err)
    links = ("lower_control_arm", "tierod", "strut")
    assert any(f"'{name}'" in msg for name in links), msg
    if isinstance(err, AssemblyError):
        assert err.link in links
    assert "mm" in msg
    assert "\n" not in msg


def test_shipped_macpherson_needs_only_a_rounding_correction(models):
    """Contrast to the case above: the shipped hardpoints miss by ~1.8e-7 m
    (the paper's rounding) and assemble."""
    _, report = AssembleModel(models["macpherson_405"])
    assert 1e-8 < report.design_residual_m < 1e-6
    assert report.residual_m < 1e-12


@pytest.fixture(scope="module")
def reach_error(models):
    with pytest.raises(AssemblyError) as info:
        RunKinematicSweep(models["macpherson_405"], np.arange(-300.0, 301.0) * 1e-3)
    return info.value


def test_travel_beyond_reach_names_link_and_travel(reach_error):
    err = reach_error
    assert err.link == "lower_control_arm"
    assert -0.2835 <= err.travel <= -0.2825         # fails at -283 mm (1 mm grid)
    msg = str(err)
    assert "'lower_control_arm'" in msg
    assert "-283" in msg
    assert "\n" not in msg


def test_reach_limit_is_a_genuine_fold(models, reach_error):
    """Near a turning point s* of the travel, dq/ds ~ (s - s*)^(-1/2), so
    1/MR^2 -> 0 linearly.  Extrapolating 1/MR^2 from the last 2 mm before
    the failure puts s* between the last reachable travel the error quotes
    and the failed one."""
    res = RunKinematicSweep(models["macpherson_405"], np.arange(-282.1, -280.0, 0.1) * 1e-3,
                            poses=False)
    s = res.columns["travel_mm"]
    y = 1.0 / res.columns["spring_motion_ratio"] ** 2
    roots = np.roots(np.polyfit(s, y, 2))
    fold = roots[np.argmin(np.abs(roots - s[0]))].real
    assert reach_error.travel * 1e3 < fold < -282.1
    assert res.columns["jacobian_rcond"][0] < 0.2 * res.columns["jacobian_rcond"][-1]
