"""The batched minimal-coordinate solver against the plant's Newton route:
two independent formulations (6 pose unknowns and 5-6 closure rows versus
the plant's tree coordinates and ball constraints) of one mechanism."""

import numpy as np
import pytest

from drake_susp.core.errors import AssemblyError
from drake_susp.kinematics.batched import RunBatchedSweep, batched_applies
from drake_susp.kinematics.position import SolveOptions
from drake_susp.kinematics.sweep import RunKinematicSweep
from drake_susp.suspension.loader import shipped_models
from drake_susp.suspension.model import MakeSuspensionModel

TIGHT = SolveOptions(tolerance=1e-14)
CASES = [(n, "parallel") for n in shipped_models() if not n.startswith("axle")] + \
    [("axle_2s1c", m) for m in ("parallel", "opposite", "single", "heave", "roll")]
#: Instant centres go to infinity where the screw axis turns parallel to
#: the section plane; they are compared relative to their distance.
IC_COLUMNS = ("fvic_y_mm", "fvic_z_mm", "svic_x_mm", "svic_z_mm", "fv_swing_arm_mm",
              "sv_swing_arm_mm")
#: Not K&C: the condition number is that of each route's own Jacobian, the
#: residual each route's own closure measure.
OWN = ("jacobian_rcond", "residual_m")


@pytest.fixture(scope="module")
def models():
    return {n: MakeSuspensionModel(n) for n in shipped_models()}


def _values(mode, n):
    if mode == "roll":
        return np.radians(np.linspace(-6.676, 6.676, n))
    return np.linspace(-0.08, 0.08, n)


def _tolerance(column, x):
    if column in IC_COLUMNS:
        return 1e-9 + 1e-11 * np.abs(x)
    if "_N" in column:                              # loads and rates: relative
        return 1e-10 * (1.0 + np.abs(x))
    if column.endswith("_mm"):
        return 1e-9                                  # 1e-12 m
    return 1e-10                                     # deg, deg/mm, mm/mm


@pytest.mark.parametrize("n", [161, 7])             # with and without the node predictor
@pytest.mark.parametrize("name,mode", CASES)
def test_batched_matches_plant_route(models, name, mode, n):
    model = models[name]
    assert batched_applies(model, mode)
    values = _values(mode, n)
    d = RunKinematicSweep(model, values, mode, TIGHT, poses=False, solver="drake")
    b = RunBatchedSweep(model, values, mode, TIGHT, poses=False)
    assert b.solver == "batched" and d.solver == "drake"
    assert set(b.columns) == set(d.columns)
    for k in d.columns:
        if k in OWN:
            continue
        x, y = d.columns[k], b.columns[k]
        fin = np.isfinite(x)
        assert np.array_equal(fin, np.isfinite(y)), k
        err = np.abs(x[fin] - y[fin])
        assert np.all(err <= _tolerance(k, x[fin])), (k, err.max())
    # every point carries the minimal closure's own residual
    assert np.all(b.columns["residual_m"] < 1e-13)
    # the same plant configuration, and the plant's own residual there
    np.testing.assert_allclose(b.q, d.q, atol=1e-10)
    sampled = set(range(0, n, 50)) | {n - 1}
    assert set(b.plant_residuals_m) == sampled
    assert max(b.plant_residuals_m.values()) < 1e-13


def test_body_poses_match(models):
    model = models["macpherson_405"]
    values = np.linspace(-0.05, 0.05, 11)
    d = RunKinematicSweep(model, values, solver="drake")
    b = RunKinematicSweep(model, values)
    assert b.solver == "batched" and set(b.body_poses) == set(d.body_poses)
    for k in d.body_poses:
        np.testing.assert_allclose(b.body_poses[k], d.body_poses[k], atol=1e-11)


def test_unreachable_travel_is_explained_by_the_plant_route(models):
    model = models["macpherson_405"]
    with pytest.raises(AssemblyError):
        RunBatchedSweep(model, np.linspace(-0.4, 0.0, 5))
    with pytest.raises(AssemblyError, match="reachable"):
        RunKinematicSweep(model, np.linspace(-0.4, 0.0, 5), poses=False)


def test_steer_and_heaved_roll_take_the_plant_route(models):
    res = RunKinematicSweep(models["five_link"], np.linspace(-0.01, 0.01, 3), "steer",
                            poses=False)
    assert res.solver == "drake"
    res = RunKinematicSweep(models["axle_2s1c"], np.radians([-1.0, 1.0]), "roll",
                            heave=0.02, poses=False)
    assert res.solver == "drake"
