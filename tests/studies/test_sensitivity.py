"""Exact sensitivities (complex step through the batched solver) against
central finite differences, and against rigid-motion invariance."""

import numpy as np
import pytest

from drake_susp.core.errors import UsageError
from drake_susp.studies.sensitivity import ComputeSensitivities, VariantSweep
from drake_susp.studies.variants import design_variables, parse_bounds, parse_variable
from drake_susp.suspension.loader import load_suspension, shipped_models

TRAVEL = np.linspace(-0.06, 0.06, 5)
IC = ("fvic_y_mm", "fvic_z_mm", "svic_x_mm", "svic_z_mm", "roll_centre_height_mm")


def _mode(spec):
    return "opposite" if spec.template == "rigid_axle" else "parallel"


@pytest.fixture(scope="module", params=shipped_models())
def case(request):
    spec = load_suspension(request.param)
    variables = design_variables(spec, ("hardpoint", "length", "radius"))
    return spec, variables, ComputeSensitivities(spec, TRAVEL, _mode(spec), variables)


def test_matches_central_differences(case):
    """Fourth-order central differences (h = 0.01 mm, solved to 1e-15 m)
    agree to 1e-6 relative; derivatives below 1e-3 of a column's largest
    (or below 1e-5 per mm) are compared against that floor.  Instant
    centres are compared where they lie within 20 m of the wheel (beyond,
    the 1/u map is too curved for any finite step)."""
    spec, variables, res = case
    h = 1e-5
    for j, v in enumerate(variables):
        f = {k: VariantSweep(spec, TRAVEL, _mode(spec), [v], [k * h], tol=1e-15)
             for k in (-2, -1, 1, 2)}
        for col, D in res.derivatives.items():
            fd = (8 * (f[1][col] - f[-1][col]) - (f[2][col] - f[-2][col])) / (12 * h)
            cs = D[:, j]
            ok = np.isfinite(cs)
            if col in IC:
                ok &= np.abs(res.values[col]) < 2e4
            floor = 1e-3 * np.nanmax(np.abs(D)) + 1e-2
            err = np.abs(fd - cs)[ok]
            assert np.all(err <= 1e-6 * (np.abs(cs[ok]) + floor)), (col, v.label, err.max())


def test_rigid_translation_changes_no_angle(case):
    """Moving every hardpoint by the same vector moves the whole suspension:
    no angle, gradient or displacement changes (sum of the hardpoint
    derivatives along each axis is zero); the instant centres' positions
    along the axis follow one to one."""
    spec, variables, res = case
    for axis in "xyz":
        cols = [j for j, v in enumerate(variables) if v.kind == "hardpoint" and v.axis == axis]
        for col, D in res.derivatives.items():
            total = D[:, cols].sum(axis=1)
            scale = np.abs(D).max() + 1.0
            if (col, axis) == ("roll_centre_height_mm", "y"):
                continue                   # measured at the vehicle centre plane y = 0
            follows = (col, axis) in (("fvic_y_mm", "y"), ("svic_x_mm", "x"),
                                      ("roll_centre_y_mm", "y"))
            expected = 1e3 if follows else 0.0           # mm per m
            np.testing.assert_allclose(total[np.isfinite(total)], expected,
                                       atol=1e-9 * scale, err_msg=f"{col} along {axis}")


def test_wheel_radius_moves_only_the_contact_point(case):
    spec, variables, res = case
    for j, v in enumerate(variables):
        if v.kind != "radius":
            continue
        for col in res.derivatives:
            if col.startswith(("camber", "toe", "bump_steer", "caster", "kpi", "dx_", "dy_",
                               "dz_", "phi", "roll_deg", "spring", "damper", "shock")):
                assert np.all(np.abs(res.derivatives[col][:, j]) < 1e-12), (col, v.label)


def test_bad_variables():
    spec = load_suspension("five_link")
    with pytest.raises(UsageError, match="unknown hardpoint 'nope'"):
        parse_variable(spec, "nope.x")
    with pytest.raises(UsageError, match="unknown axis 'w'"):
        parse_variable(spec, "tierod_chassis.w")
    with pytest.raises(UsageError, match="not an SS link"):
        parse_variable(spec, "upright.length")
    v, lo, hi = parse_bounds(spec, "tierod_chassis.z=±5")
    assert (v.name, v.axis, lo, hi) == ("tierod_chassis", "z", -5e-3, 5e-3)
    assert parse_bounds(spec, "tierod_chassis.z=-2:3")[1:] == (-2e-3, 3e-3)
    with pytest.raises(UsageError, match="empty range"):
        parse_bounds(spec, "tierod_chassis.z=1:1")
