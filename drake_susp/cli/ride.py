"""`drake-susp ride`: time-domain ride simulation of a vehicle model.

    drake-susp ride VEHICLE [--class C] [--seed 0] [--road SPEC] [--speed 20]
                    [--duration 5] [--model linear|full] [--rate 1000]
                    --out DIR [--no-plots] [--quiet]

Writes DIR/log.csv (uniform samples, units in the column names), DIR/log.json
(metadata), DIR/summary.json (ISO 2631-1 Wk a_w, VDV, peaks, travel, RMS
dynamic tyre load, lift-off; and the frequency-domain a_w of the same linear
model for comparison) and DIR/ride.png, all together or not at all.
Logic: drake_susp.dynamics.vehicle_ride.
"""

import sys

from drake_susp.cli.common import (bounded_float, bounded_int, check_simulation_size,
                                   output_dir)

__all__ = ["add_parser", "run"]

#: Most log samples (= fixed integrator steps) a ride run starts.
MAX_LOG_SAMPLES = 2e6


def add_parser(sub):
    p = sub.add_parser("ride", help="ride simulation of a vehicle model on a road",
                       description=__doc__.split("\n\n")[0])
    p.add_argument("vehicle", help="shipped vehicle model (kunchev_fig1 ...) or parameter file")
    p.add_argument("--class", dest="road_class", default="C", help="ISO 8608 class A-H")
    p.add_argument("--seed", type=bounded_int(0, 2**32 - 1, "random seed"), default=0,
                   help="ISO 8608 random seed")
    p.add_argument("--fade", type=bounded_float("fade"), default=5.0,
                   help="ISO 8608 fade-in distance [m] (default 5)")
    p.add_argument("--road", help="any road spec instead of the ISO road, e.g. "
                                  "bump:height_mm=80:length_m=0.5:side=left")
    p.add_argument("--speed", type=bounded_float("ride_speed", allow_zero=True), default=20.0, help="[m/s]")
    p.add_argument("--duration", type=bounded_float("duration"), default=5.0, help="[s]")
    p.add_argument("--model", default="linear", choices=["linear", "full"],
                   help="linearised vehicle (default) or the full plant with lift-off")
    p.add_argument("--rate", type=bounded_float("rate"), default=1000.0,
                   help="logging rate [Hz] (the fixed integrator step is 1/rate)")
    p.add_argument("--out", type=output_dir, required=True, help="output folder")
    p.add_argument("--no-plots", action="store_true")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=run)
    return p


def _check(args):
    """The option values are range-checked by their types; here the size of
    the run: every fixed step is logged."""
    check_simulation_size(args.duration, args.duration * args.rate,
                          f"--duration {args.duration:g} s at --rate {args.rate:g} Hz",
                          max_steps=MAX_LOG_SAMPLES)


def run(args):
    import json
    from pathlib import Path

    from drake_susp.core.progress import ProgressBar
    from drake_susp.core.tables import to_jsonable
    from drake_susp.dynamics.log import WriteSimulationLog
    from drake_susp.dynamics.vehicle_ride import RunRideSimulation, iso_road_spec
    from drake_susp.ride.road import parse_road_spec

    _check(args)
    road = parse_road_spec(args.road if args.road else
                           iso_road_spec(args.road_class, args.seed, args.fade))
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise OSError(f"cannot write {out}: not a directory")
    label = f"{args.vehicle} {road.text} at {args.speed:g} m/s"
    res = RunRideSimulation(args.vehicle, road, args.speed, args.duration, args.model,
                            args.rate, progress=ProgressBar(label, enabled=not args.quiet))
    summary = {"metrics": res.metrics.to_dict(), "real_time_factor": res.real_time_factor,
               "steps": res.steps, "wall_time_s": res.wall_time_s}
    if road.kind == "iso8608" and args.speed > 0:
        from drake_susp.ride.response import MakeRoadInputModel, ride_rms

        rr = ride_rms(MakeRoadInputModel(res.linear_model), road.road_class, args.speed)
        summary["psd_a_w_mps2"] = rr.rms.get("bounce_acc_Wk")
    extra = {"summary.json": lambda p: p.write_text(
        json.dumps(to_jsonable(summary), indent=2, sort_keys=True) + "\n")}
    if not args.no_plots:
        from drake_susp.viz.log_plots import plot_log_panels, ride_panels
        from drake_susp.viz.modal_plots import save_figure

        panels, scales = ride_panels(res.wheels)
        fig = plot_log_panels(res.log, panels, f"{args.vehicle}: {road.text}, "
                                               f"{args.speed:g} m/s ({args.model})", scales)
        extra["ride.png"] = lambda p: save_figure(fig, p, fmt="png")   # p is staged
    WriteSimulationLog(res.log, out, extra)
    m = res.metrics
    print(f"{args.vehicle}: {res.log.t_s.size} samples at {args.rate:g} Hz -> {out}/log.csv")
    print(f"  Wk a_w {m.a_w_mps2:.4f} m/s^2 ({m.comfort}), VDV {m.vdv_mps175:.4f} m/s^1.75, "
          f"peak |a| {m.peak_accel_mps2:.3f} m/s^2"
          + (f"; PSD route a_w {summary['psd_a_w_mps2']:.4f} m/s^2"
             if summary.get("psd_a_w_mps2") else ""))
    for w in m.tyre_load_rms_N:
        print(f"  {w}: RMS dynamic load {m.tyre_load_rms_N[w]:.1f} N")
    for w in m.lifted_fraction:
        if m.lifted_fraction[w] > 0:
            print(f"  {w}: off the road {100 * m.lifted_fraction[w]:.1f} % of the time")
    if args.model == "linear" and any(f > 0 for f in m.lifted_fraction.values()):
        # A linear tyre pulls where a real one lifts off: say so, once.
        print("drake-susp ride: warning: the linear model's tyre force goes below zero "
              "(a real tyre would lift off), so the log is not physical there; "
              "rerun with --model full", file=sys.stderr)
    print(f"  {res.steps} steps, {res.wall_time_s:.3f} s wall, "
          f"{res.real_time_factor:.1f}x real time")
    return 0


#: Shown under --help.
EXAMPLE = """drake-susp ride kunchev_fig1 --class C --speed 20 --duration 5 --out out/ride"""
