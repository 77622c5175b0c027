"""Ride simulation on an ISO 8608 road: vehicle Diagram + road source + logger -> CSV.

    python diagrams/ride_response.py [MODEL] [--class C]
        [--speed 20] [--duration 5] [--linear] [--seed 0] [--out ride.csv]

MODEL: shipped name (default kunchev_fig1) or parameter file. The full
preloaded MultibodyPlant is simulated (or, with --linear, its Drake
linearisation). CSV columns: t [s], the paper's coordinates [m, rad], the
road height under each wheel [m]. Logic: drake_susp.ride.response.
"""

import argparse
import sys

import numpy as np
from pydrake.systems.analysis import Simulator

from drake_susp.core.errors import UsageError, run_reporting_errors
from drake_susp.core.io import atomic_output
from drake_susp.ride.response import MakeRideSimulationDiagram
from drake_susp.core.progress import ProgressBar
from drake_susp.core.simulate import AdvanceWithChecks


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("model", nargs="?", default="kunchev_fig1")
    ap.add_argument("--class", dest="road_class", default="C")
    ap.add_argument("--speed", type=float, default=20.0)
    ap.add_argument("--duration", type=float, default=5.0)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--linear", action="store_true")
    ap.add_argument("--out", default="ride_response.csv")
    a = ap.parse_args(argv)
    return run_reporting_errors("ride_response", run, a)


def run(a):
    import math

    for opt, val in (("--duration", a.duration), ("--speed", a.speed)):
        if not (val > 0 and math.isfinite(val)):
            raise UsageError(f"{opt} must be a finite number > 0, got {val:g}")
    sim = MakeRideSimulationDiagram(a.model, a.road_class, a.speed, a.seed, linear=a.linear)
    simulator = Simulator(sim.diagram)
    simulator.get_mutable_integrator().set_target_accuracy(1e-6)
    ctx = simulator.get_context()
    AdvanceWithChecks(simulator, a.duration, a.model,
                      progress=ProgressBar(f"{a.model} class {a.road_class} at {a.speed:g} m/s"))
    slog = sim.state_logger.FindLog(ctx)
    rlog = sim.road_logger.FindLog(ctx)
    t = slog.sample_times()
    q = slog.data()[sim.q_index, :].T
    h = np.array([np.interp(t, rlog.sample_times(), row) for row in rlog.data()]).T
    header = ",".join(["t"] + list(sim.coordinates) + [f"road_{w}" for w in sim.wheels])
    with atomic_output(a.out) as tmp:
        np.savetxt(tmp, np.column_stack([t, q, h]), delimiter=",", header=header, comments="")
    print(f"wrote {a.out}: {t.size} samples, RMS z0 = "
          f"{np.sqrt(np.mean(q[:, 0] ** 2)):.4g} m")
    return 0


if __name__ == "__main__":
    sys.exit(main())
