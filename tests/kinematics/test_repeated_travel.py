"""A sine travel history visits every travel twice (and nearly coinciding
values in floating point); continuation must stay on one assembly branch."""

import numpy as np

from drake_susp.kinematics.motion import RunMotionAnalysis, sinusoidal_travel
from drake_susp.suspension.model import MakeSuspensionModel


def test_full_sine_period_stays_on_one_branch():
    model = MakeSuspensionModel("macpherson_405")
    t = np.linspace(0.0, 2 * np.pi / 5, 201)
    motion = RunMotionAnalysis(model, t, *sinusoidal_travel(t, 0.06, 5.0))
    h = t[1] - t[0]
    # the sampled q is smooth: central differences match the solved v to O(h^2)
    fd = (motion.q[2:] - motion.q[:-2]) / (2 * h)
    assert np.abs(fd - motion.v[1:-1]).max() < 1e-3
    # equal travels give equal poses
    assert np.allclose(motion.q[60], motion.q[40], atol=1e-9)


def test_states_only_motion_gives_the_same_states():
    model = MakeSuspensionModel("five_link")
    t = np.linspace(0.0, 1.0, 21)
    z = sinusoidal_travel(t, 0.05, 5.0)
    full = RunMotionAnalysis(model, t, *z)
    lean = RunMotionAnalysis(model, t, *z, points=False)
    assert lean.point_names == [] and lean.p_m.shape == (21, 0, 3)
    for a, b in ((full.q, lean.q), (full.v, lean.v), (full.vdot, lean.vdot)):
        assert np.array_equal(a, b)
