"""`drake-susp simulate` subcommand: a quarter-car time simulation.

    drake-susp simulate MODEL --road sine:amplitude_mm=40:wavelength_m=5 --speed 10
                        --duration 3 --out DIR [--html] [--dt 0.001] [--log-rate 1000]
                        [--drop-mm 0]

MODEL is an independent suspension (five_link, five_link_lamat_variant,
macpherson_405, double_wishbone, or a hardpoint YAML path) whose file gives
the static corner load (load_cases.corner_mass) and the tyre
(vehicle.tyre_vertical_stiffness/_damping).  Writes
DIR/log.csv, DIR/log.json, DIR/summary.json (metrics), DIR/response.png
and, with --html, DIR/animation.html; prints the metrics.  The time step is
checked against the stiffest element before the run; a diverging run (NaN,
or a loop-closure drift over 1 mm) and every bad input give one message and
exit status 2, and nothing is written.
"""

import argparse

from drake_susp.cli.common import (MAX_STEPS, bounded_float, check_simulation_size,
                                   output_dir)

__all__ = ["add_parser", "run"]


def add_parser(subparsers):
    """Register ``simulate``."""
    p = subparsers.add_parser("simulate", help="quarter-car time simulation on a road",
                              description=__doc__.split("\n\n")[0],
                              formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("model", help="independent suspension (five_link, ...) or hardpoint YAML")
    p.add_argument("--road", default="flat",
                   help="road spec, e.g. sine:amplitude_mm=40:wavelength_m=5, "
                        "bump:height_mm=80:length_m=0.5, bumpy, flat (default flat)")
    p.add_argument("--speed", type=bounded_float("ride_speed", allow_zero=True), default=10.0,
                   help="speed [m/s] (default 10)")
    p.add_argument("--duration", type=bounded_float("duration"), default=3.0,
                   help="simulated time [s] (default 3)")
    p.add_argument("--out", type=output_dir, required=True, help="output folder")
    p.add_argument("--html", action="store_true", help="also write animation.html (Meshcat)")
    p.add_argument("--dt", type=bounded_float("dt"), default=1e-3,
                   help="plant time step [s] (default 0.001)")
    p.add_argument("--log-rate", type=bounded_float("rate"), default=1000.0,
                   help="logging rate [Hz] (default 1000)")
    p.add_argument("--drop-mm", type=bounded_float("travel"), default=0.0,
                   help="start the whole corner this far above design [mm] (default 0)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=run)
    return p


def run(args):
    """Run the subcommand; returns 0."""
    import json
    from pathlib import Path

    from drake_susp.core.progress import ProgressBar
    from drake_susp.dynamics.log import WriteSimulationLog
    from drake_susp.dynamics.quarter_car import (MakeQuarterCarDiagram, RunQuarterCar,
                                                 check_time_step)
    from drake_susp.dynamics.rig_metrics import SummarizeQuarterCarRun
    from drake_susp.dynamics.road import parse_road_spec
    from drake_susp.viz.modal_plots import close_figure
    from drake_susp.viz.rig_plots import plot_quarter_car_log

    steps = args.duration / min(args.dt, 1.0 / args.log_rate)
    check_simulation_size(args.duration, steps,
                          f"--duration {args.duration:g} s at --dt {args.dt:g} s", MAX_STEPS)
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise OSError(f"cannot write {out}: not a directory")
    road = parse_road_spec(args.road)
    rig = MakeQuarterCarDiagram(args.model, road=road, speed_mps=args.speed,
                                duration_s=args.duration, time_step=args.dt,
                                log_period=1.0 / args.log_rate)
    check_time_step(rig)
    run_ = RunQuarterCar(rig, args.duration, dz0=args.drop_mm * 1e-3,
                         progress=ProgressBar(f"simulate {rig.spec.name}",
                                              enabled=not args.quiet))
    # A settling time means something after a transient, not on a periodic or random road.
    summary = SummarizeQuarterCarRun(rig, run_, settle=road.kind not in ("sine", "iso8608"))
    title = f"{rig.spec.name}: {road.text or road.kind} at {args.speed:g} m/s"
    fig = plot_quarter_car_log(run_.log, title)

    def write_plot(path):
        fig.savefig(path, dpi=110, format="png")

    def write_summary(path):
        path.write_text(json.dumps(summary, indent=2, sort_keys=True, default=float) + "\n")

    extra = {"summary.json": write_summary, "response.png": write_plot}
    if args.html:
        from drake_susp.viz.rig_animation import WriteQuarterCarAnimationHtml

        def write_html(path):
            WriteQuarterCarAnimationHtml(rig, run_, path, title=title)
        extra["animation.html"] = write_html
    try:
        WriteSimulationLog(run_.log, out, extra_files=extra)
    finally:
        close_figure(fig)
    _print_summary(rig, summary, out)
    return 0


def _print_summary(rig, s, out):
    st = s["settling_time_s"]
    rows = [
        ("peak body bounce", f"{s['peak_body_bounce_m'] * 1e3:.2f} mm"),
        ("peak wheel travel", f"{s['peak_wheel_travel_m'] * 1e3:.2f} mm"),
        ("peak body acceleration", f"{s['peak_accel_mps2']:.3f} m/s^2"),
        ("ISO 2631 Wk RMS / VDV", f"{s['a_w_mps2']:.3f} m/s^2 / {s['vdv_mps175']:.3f} m/s^1.75"
                                  f" ({s['comfort']})"),
        ("settling time (2 % band)", "n/a (periodic or random road)" if st is None else
         "not settled" if st != st else f"{st:.3f} s"),
        ("peak spring / damper force", f"{s['peak_spring_force_N']:.0f} N / "
                                       f"{s['peak_damper_force_N']:.0f} N"),
        ("peak tyre force (static)", f"{s['peak_tyre_force_N']:.0f} N "
                                     f"({s['static_tyre_load_N']:.0f} N)"),
        ("RMS dynamic tyre load", f"{s['tyre_load_rms_N']['tyre_force_N']:.1f} N"),
        ("lifted off", f"{100 * s['lifted_fraction']['in_contact_1']:.1f} % of the time"),
        ("max constraint drift", f"{s['max_constraint_drift_m'] * 1e6:.3f} um"),
        ("real-time factor", f"{s['real_time_factor']:.2f}x"),
    ]
    width = max(len(k) for k, _ in rows)
    print(f"{rig.spec.name} quarter car -> {out}")
    for k, v in rows:
        print(f"  {k:<{width}}  {v}")


#: Shown under --help.
EXAMPLE = """drake-susp simulate five_link --road sine:amplitude_mm=40:wavelength_m=5 --speed 10 --duration 3 --out out/run1 --html"""
