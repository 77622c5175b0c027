"""The divergence check of drake_susp.core.simulate on systems with known
solutions: x' = a x grows as exp(a t)."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.primitives import LinearSystem

from drake_susp.core.errors import SimulationDivergedError
from drake_susp.core.simulate import AdvanceWithChecks


def _growth(a, x0=1.0):
    sys = LinearSystem(A=[[a]], B=np.zeros((1, 0)), C=np.zeros((0, 1)), D=np.zeros((0, 0)))
    sim = Simulator(sys)
    sim.get_mutable_context().SetContinuousState([x0])
    return sim


def test_unstable_system_is_reported_near_the_analytic_crossing_time():
    """exp(2 t) passes 1e3 at t = ln(1000)/2 = 3.45 s: the error must come
    at the first check after that, not before."""
    sim = _growth(2.0)
    with pytest.raises(SimulationDivergedError, match="diverged at t") as info:
        AdvanceWithChecks(sim, 10.0, "growth", chunks=100)
    t_cross = np.log(1e3) / 2.0
    t_hit = float(str(info.value).split("t = ")[1].split(" s")[0])
    assert t_cross <= t_hit <= t_cross + 0.1 + 1e-9


def test_stable_system_runs_to_the_end_with_progress():
    sim = _growth(-1.0)
    calls = []
    AdvanceWithChecks(sim, 2.0, "decay", chunks=10, progress=lambda k, n: calls.append(k))
    assert calls == list(range(1, 11))
    x = sim.get_context().get_continuous_state_vector().CopyToVector()[0]
    assert abs(x - np.exp(-2.0)) < 1e-4


def test_bad_duration_is_a_clear_error():
    with pytest.raises(ValueError, match="duration"):
        AdvanceWithChecks(_growth(-1.0), -1.0, "decay")


def test_divergence_is_caught_within_one_integrator_step():
    """The monitor runs after every step, not only at the chunk ends: with
    one chunk over 10 s the report still comes right after the crossing
    (exp(2 t) grows by at most exp(2 h) over one step h <= 0.1 s), and the
    simulator stops there instead of running on to overflow."""
    sim = _growth(2.0)
    with pytest.raises(SimulationDivergedError) as info:
        AdvanceWithChecks(sim, 10.0, "growth", chunks=1)
    t_hit = float(str(info.value).split("t = ")[1].split(" s")[0])
    t_cross = np.log(1e3) / 2.0
    assert t_cross <= t_hit <= t_cross + 0.1
    assert sim.get_context().get_time() == pytest.approx(t_hit, abs=1e-3)
    assert sim.get_monitor() is None


def test_a_monitor_already_set_runs_and_is_restored():
    sim = _growth(-1.0)
    seen = []

    def own(context):
        seen.append(context.get_time())

    sim.set_monitor(own)
    AdvanceWithChecks(sim, 1.0, "decay", chunks=4)
    assert seen and seen[-1] == pytest.approx(1.0)
    n = len(seen)
    sim.AdvanceTo(1.5)                     # the user's monitor is back in place
    assert len(seen) > n and seen[-1] == pytest.approx(1.5)
