"""The ride simulation Diagram: full MultibodyPlant vs its Drake linearisation."""

import numpy as np
from pydrake.systems.analysis import Simulator

from drake_susp.ride.response import MakeRideSimulationDiagram


def _run(linear, T=0.4):
    # 100 harmonics: the road still moves by centimetres, at a tenth of the cost
    sim = MakeRideSimulationDiagram("quarter_car", "C", 20.0, seed=3, linear=linear, ramp_m=2.0,
                                    n_terms=100)
    s = Simulator(sim.diagram)
    s.get_mutable_integrator().set_target_accuracy(1e-8)
    s.AdvanceTo(T)
    log = sim.state_logger.FindLog(s.get_context())
    road = sim.road_logger.FindLog(s.get_context())
    return log.sample_times(), log.data()[sim.q_index], road


def test_quarter_car_full_plant_equals_linear_system():
    """Vertical quarter car: every force element is linear along a fixed
    vertical line, so the preloaded MultibodyPlant and the LinearSystem built
    from Linearize give the same trajectory on the same ISO 8608 road."""
    t0, q0, road = _run(False)
    t1, q1, _ = _run(True)
    assert np.max(np.abs(road.data())) > 1e-3           # the road really moves
    assert np.max(np.abs(q0)) > 1e-3
    for i in range(2):
        assert np.max(np.abs(q0[i] - np.interp(t0, t1, q1[i]))) < 1e-6 * np.max(np.abs(q0[i]))
