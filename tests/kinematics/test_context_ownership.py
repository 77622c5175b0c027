"""Each analysis owns its Context: interleaving analyses on one model, or
running them from two threads, gives bit-for-bit the numbers of running
them one after the other; the model cannot be changed after construction."""

import threading

import numpy as np
import pytest

from drake_susp.kinematics.motion import RunMotionAnalysis, sinusoidal_travel
from drake_susp.kinematics.sweep import RunKinematicSweep
from drake_susp.suspension.model import MakeSuspensionModel

TRAVEL = np.linspace(-0.06, 0.06, 25)
T = np.linspace(0.0, 0.5, 21)


def _motion(model):
    return RunMotionAnalysis(model, T, *sinusoidal_travel(T, 0.04, 2 * np.pi * 2.0))


def _assert_same_sweep(a, b):
    assert a.columns.keys() == b.columns.keys()
    for k in a.columns:
        np.testing.assert_array_equal(a.columns[k], b.columns[k], err_msg=k)
    np.testing.assert_array_equal(a.q, b.q)


def _assert_same_motion(a, b):
    for field in ("p_m", "v_mps", "a_mps2", "omega_radps", "alpha_radps2", "q", "v", "vdot"):
        if hasattr(a, field):
            np.testing.assert_array_equal(getattr(a, field), getattr(b, field), err_msg=field)


@pytest.mark.parametrize("name", ["five_link", "macpherson_405"])
def test_interleaved_analyses_match_separate_runs(name):
    separate_model = MakeSuspensionModel(name)
    sweep_alone = RunKinematicSweep(separate_model, TRAVEL, poses=True, solver="drake")
    motion_alone = _motion(separate_model)

    model = MakeSuspensionModel(name)
    inner = []

    def progress(done, total):
        # a whole motion analysis and a roll of other poses between two
        # points of the sweep, on the same model
        if done in (3, 12):
            inner.append(_motion(model))
            RunKinematicSweep(model, TRAVEL[::-1] * 0.5, poses=True, solver="drake")

    # the plant route (the batched solver reports no progress)
    sweep = RunKinematicSweep(model, TRAVEL, progress=progress, poses=True, solver="drake")
    assert len(inner) == 2
    _assert_same_sweep(sweep, sweep_alone)
    for body in sweep.body_poses:
        np.testing.assert_array_equal(sweep.body_poses[body], sweep_alone.body_poses[body])
    for m in inner:
        _assert_same_motion(m, motion_alone)
    # a physical check that the numbers compared are meaningful
    assert sweep.max_residual_m < 1e-10
    assert np.ptp(sweep.columns["camber_deg"]) > 0.1


def test_two_threads_on_one_model_match_separate_runs():
    model = MakeSuspensionModel("five_link")
    sweep_alone = RunKinematicSweep(model, TRAVEL, poses=False, solver="drake")
    motion_alone = _motion(model)
    out, errors = {}, []

    def run(key, fn):
        try:
            out[key] = [fn() for _ in range(3)]
        except Exception as exc:          # re-raised in the main thread below
            errors.append(exc)

    threads = [threading.Thread(target=run, args=("sweep", lambda: RunKinematicSweep(
                   model, TRAVEL, poses=False, solver="drake"))),
               threading.Thread(target=run, args=("motion", lambda: _motion(model)))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    for s in out["sweep"]:
        _assert_same_sweep(s, sweep_alone)
    for m in out["motion"]:
        _assert_same_motion(m, motion_alone)


def test_model_and_results_are_immutable():
    model = MakeSuspensionModel("macpherson_405")
    with pytest.raises(AttributeError):
        model.plant = None
    with pytest.raises(ValueError):
        model.q_design[0] = 1.0
    with pytest.raises(TypeError):
        model.carrier_points["x"] = np.zeros(3)
    result = RunKinematicSweep(model, TRAVEL[:3], poses=False)
    with pytest.raises(AttributeError):
        result.columns = {}
    # two calls give two contexts: nothing is shared through the model
    assert model.CreateContext() is not model.CreateContext()


def test_rpy_angles_and_rates_match_drake():
    """The vectorised RPY helpers against Drake's RollPitchYaw (an
    independent implementation), away from gimbal lock."""
    from pydrake.math import RollPitchYaw, RotationMatrix

    from drake_susp.kinematics import metrics as km

    rng = np.random.default_rng(3)
    ang = rng.uniform([-3, -1.4, -3], [3, 1.4, 3], (50, 3))
    omega = rng.standard_normal((50, 3))
    R = km.rotation_from_rpy(ang[:, 0], ang[:, 1], ang[:, 2])
    back = np.column_stack(km.rpy_from_rotation(R))
    rates = km.rpy_rates(back[:, 1], back[:, 2], omega)
    for i in range(50):
        rpy = RollPitchYaw(RotationMatrix(R[i]))
        np.testing.assert_allclose(back[i], rpy.vector(), atol=1e-12)
        np.testing.assert_allclose(rates[i], rpy.CalcRpyDtFromAngularVelocityInParent(omega[i]),
                                   rtol=1e-12, atol=1e-12)
