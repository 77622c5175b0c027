"""Benchmarks of the dynamics rigs (one function per part, so parts merge
cleanly).

Quarter-car part: the five-link quarter car (SDF-loaded linkage, 15 ball
constraints on a discrete SAP plant, shared thin-disc tyre, road from a
TrajectorySource, 1 kHz loggers) at dt = 1 ms on the sine road of the
issue (40 mm, 5 m, 10 m/s) for 5 s of simulated time.  Rear-axle part:
Alexandru's model on the 80 mm bump at 20 km/h; target >= 2x real time.  The real-time factor
is simulated time / wall time of ``Simulator.AdvanceTo`` (post-processing
excluded), best of ``--repeats`` runs; the same plant without tyre, road and
loggers is run in the same process as the baseline.  Targets: >= 5x real
time (stretch 20x).

    python benchmarks/dynamics.py [--repeats 3]
"""

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

QUARTER_CAR_TARGET = 5.0
QUARTER_CAR_STRETCH = 20.0


def _best_rtf(diagram, duration, repeats, prepare=None):
    from pydrake.systems.analysis import Simulator

    best = 0.0
    for _ in range(repeats):
        sim = Simulator(diagram)
        if prepare is not None:
            prepare(sim.get_mutable_context())
        sim.Initialize()
        t0 = time.perf_counter()
        sim.AdvanceTo(duration)
        best = max(best, duration / (time.perf_counter() - t0))
    return best


def quarter_car_part(repeats=3, duration=5.0):
    """Print the five-link quarter car's real-time factor; returns
    (name, passed)."""
    from pydrake.systems.framework import DiagramBuilder

    from drake_susp.dynamics.quarter_car import MakeQuarterCarDiagram, _parse

    rig = MakeQuarterCarDiagram("five_link", road="sine:amplitude_mm=40:wavelength_m=5",
                                speed_mps=10.0, duration_s=duration, time_step=1e-3)
    rtf = _best_rtf(rig.diagram, duration, repeats)
    builder = DiagramBuilder()
    _parse(builder, rig.sdf_text, 1e-3)
    base = _best_rtf(builder.Build(), duration, repeats)
    ok = rtf >= QUARTER_CAR_TARGET
    print(f"quarter car five_link (dt 1 ms, {rig.plant.num_constraints()} ball constraints "
          f"({3 * rig.plant.num_constraints()} rows), "
          f"{rig.plant.num_velocities()} velocities), {duration:g} s simulated, best of "
          f"{repeats}:")
    print(f"  rig (tyre, road, loggers): {rtf:6.2f}x real time   target >= "
          f"{QUARTER_CAR_TARGET:g}x: {'PASS' if ok else 'FAIL'}   stretch {QUARTER_CAR_STRETCH:g}x:"
          f" {'PASS' if rtf >= QUARTER_CAR_STRETCH else 'FAIL'}")
    print(f"  baseline, the same plant alone: {base:6.2f}x real time "
          f"(rig / baseline = {rtf / base:.2f})")
    return "quarter_car", ok


REAR_AXLE_TARGET = 2.0


def rear_axle_part(repeats=3, duration=3.0):
    """Print the rear-axle ride model's real-time factor on Alexandru's
    bump (dt = 1 ms); returns (name, passed)."""
    from drake_susp.dynamics.rear_axle import ALEXANDRU_BUMP, MakeRearAxleDiagram

    model = MakeRearAxleDiagram(road=ALEXANDRU_BUMP, duration_s=duration, time_step=1e-3)
    rtf = _best_rtf(model.diagram, duration, repeats)
    ok = rtf >= REAR_AXLE_TARGET
    print(f"rear axle 2S1C ({model.plant.num_velocities()} velocities, dt 1 ms, 80 mm bump at "
          f"20 km/h), {duration:g} s simulated, best of {repeats}:")
    print(f"  {rtf:6.2f}x real time   target >= {REAR_AXLE_TARGET:g}x: "
          f"{'PASS' if ok else 'FAIL'}")
    return "rear_axle", ok


PARTS = [quarter_car_part, rear_axle_part]


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--repeats", type=int, default=3)
    args = p.parse_args(argv)
    results = [part(repeats=args.repeats) for part in PARTS]
    missed = [name for name, ok in results if not ok]
    print("ALL TARGETS MET" if not missed else f"TARGETS MISSED: {', '.join(missed)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
