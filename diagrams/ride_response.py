"""Ride simulation on an ISO 8608 road: vehicle Diagram + road source + logger -> CSV.

    python diagrams/ride_response.py [MODEL] [--class C]
        [--speed 20] [--duration 5] [--linear] [--seed 0] [--out ride.csv]

MODEL: shipped name (default kunchev_fig1) or parameter file. The full
preloaded MultibodyPlant is simulated (or, with --linear, its Drake
linearisation). CSV columns: t [s], the paper's coordinates [m, rad], the
road height under each wheel [m]. Logic: drake_susp.ride.response.
"""

import sys

import numpy as np
from pydrake.systems.analysis import Simulator

from drake_susp.cli.common import (ArgumentParser, bounded_float, bounded_int,
                                   check_simulation_size, output_file)
from drake_susp.core.errors import run_reporting_errors
from drake_susp.core.interrupts import run_interruptible
from drake_susp.core.io import atomic_output
from drake_susp.core.tables import write_columns_csv
from drake_susp.ride.iso8608 import ISO8608_BAND
from drake_susp.ride.response import MakeRideSimulationDiagram
from drake_susp.core.progress import ProgressBar
from drake_susp.core.simulate import AdvanceWithChecks


#: Integrator steps per shortest road wavelength (1 / n_high of the ISO 8608
#: band) and per second of vehicle dynamics: measured on kunchev_fig1 at
#: 1e-6 accuracy, 40-80 on class C, about 220 on class H.
STEPS_PER_WAVELENGTH = 100.0
STEPS_PER_SECOND = 100.0


def main(argv=None):
    return run_interruptible("ride_response", run_reporting_errors, "ride_response",
                             _parse_and_run, argv)


def _parse_and_run(argv):
    ap = ArgumentParser(prog="ride_response", description=__doc__.split("\n\n")[0])
    ap.add_argument("model", nargs="?", default="kunchev_fig1")
    ap.add_argument("--class", dest="road_class", default="C")
    ap.add_argument("--speed", type=bounded_float("speed"), default=20.0)
    ap.add_argument("--duration", type=bounded_float("duration"), default=5.0)
    ap.add_argument("--seed", type=bounded_int(0, 2**32 - 1, "random seed"), default=0)
    ap.add_argument("--linear", action="store_true")
    ap.add_argument("--out", type=output_file("csv"), default="ride_response.csv")
    return run(ap.parse_args(argv))


def estimated_steps(speed, duration):
    """Rough integrator step count of a ride simulation [-]."""
    return duration * (STEPS_PER_WAVELENGTH * ISO8608_BAND[1] * speed + STEPS_PER_SECOND)


def run(a):
    check_simulation_size(a.duration, estimated_steps(a.speed, a.duration),
                          f"--duration {a.duration:g} s at --speed {a.speed:g} m/s")
    sim = MakeRideSimulationDiagram(a.model, a.road_class, a.speed, a.seed, linear=a.linear)
    with atomic_output(a.out) as tmp:              # a bad path fails before the simulation
        simulator = Simulator(sim.diagram)
        simulator.get_mutable_integrator().set_target_accuracy(1e-6)
        ctx = simulator.get_context()
        AdvanceWithChecks(simulator, a.duration, a.model, progress=ProgressBar(
            f"{a.model} class {a.road_class} at {a.speed:g} m/s"))
        slog = sim.state_logger.FindLog(ctx)
        rlog = sim.road_logger.FindLog(ctx)
        t = slog.sample_times()
        q = slog.data()[sim.q_index, :].T
        h = np.array([np.interp(t, rlog.sample_times(), row) for row in rlog.data()]).T
        columns = {"t": t, **{c: q[:, i] for i, c in enumerate(sim.coordinates)},
                   **{f"road_{w}": h[:, i] for i, w in enumerate(sim.wheels)}}
        write_columns_csv(columns, tmp)
    print(f"wrote {a.out}: {t.size} samples, RMS z0 = "
          f"{np.sqrt(np.mean(q[:, 0] ** 2)):.4g} m")
    return 0


if __name__ == "__main__":
    sys.exit(main())
