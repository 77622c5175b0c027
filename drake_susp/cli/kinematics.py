"""`drake-susp kinematics`: kinematic sweep with K&C metrics."""

import time

import numpy as np

from drake_susp.cli.common import DEFAULT_TRAVEL, bounded_float, output_file, range_option
from drake_susp.core.errors import UsageError
from drake_susp.core.io import staged_outputs

__all__ = ["add_parser", "run"]


def add_parser(sub):
    k = sub.add_parser("kinematics", help="kinematic sweep with K&C metrics")
    k.add_argument("model", help="shipped model name or path to a hardpoint YAML file")
    k.add_argument("--travel", default=None, type=range_option("travel"),
                   help=f"wheel travel start:stop:step [mm] (default {DEFAULT_TRAVEL})")
    k.add_argument("--roll", default=None, type=range_option("roll"),
                   help="axle only: roll start:stop:step [deg] at constant heave")
    k.add_argument("--mode", default=None,
                   choices=["parallel", "opposite", "single", "heave", "steer"],
                   help="axle: how the two wheels follow the travel, or 'heave' of the "
                        "axle centre at zero roll; corner: 'steer' makes --travel the "
                        "steering-rack travel at design ride height (default parallel)")
    k.add_argument("--heave", type=bounded_float("heave"), default=0.0,
                   help="axle, with --roll: axle-centre height above design [mm]")
    k.add_argument("--solver", choices=["batched", "drake"], default="batched",
                   help="batched: every point at once in the guided body's pose, the plant "
                        "checking the DOF and a sample of residuals (steer sweeps, heaved "
                        "roll and failures go to the plant route); drake: the plant's "
                        "Newton continuation at every point (default batched)")
    k.add_argument("--csv", type=output_file("csv"), help="write the K&C table here")
    k.add_argument("--plot", type=output_file("image"),
                   help="write the K&C panel figure here (PNG/SVG/PDF)")
    k.add_argument("--html", type=output_file("html"),
                   help="write a standalone Meshcat animation here")
    k.add_argument("--quiet", action="store_true", help="no progress bar")
    k.set_defaults(func=run)
    return k


def run(args):
    from drake_susp.suspension.model import MakeSuspensionModel
    from drake_susp.core.progress import ProgressBar
    from drake_susp.kinematics.sweep import RunKinematicSweep

    model = MakeSuspensionModel(args.model)
    heave = 0.0
    if args.roll is not None:
        if args.travel is not None or args.mode is not None:
            raise UsageError("--roll prescribes roll at constant heave; do not combine it "
                             "with --travel or --mode")
        mode, values = "roll", np.radians(args.roll)
        heave = args.heave * 1e-3
    elif args.heave:
        raise UsageError("--heave sets the ride height of a --roll sweep; for a heave sweep "
                         "use --mode heave --travel ...")
    else:
        mode = args.mode or "parallel"
        travel = range_option("travel")(DEFAULT_TRAVEL) if args.travel is None else args.travel
        values = travel * 1e-3
    # Stage the outputs first: a bad path fails before a long sweep.
    with staged_outputs(args.csv, args.plot, args.html) as tmp:
        t0 = time.perf_counter()
        bar = ProgressBar(f"{model.spec.name} {mode}",
                          enabled=not args.quiet and len(values) > 2000)
        result = RunKinematicSweep(model, values, mode, progress=bar,
                                   poses=args.html is not None, heave=heave,
                                   solver=args.solver)
        elapsed = time.perf_counter() - t0
        _write_kinematics_outputs(args, model, mode, result, tmp)
    rep = result.assembly
    print(f"{model.spec.name}: {len(values)} points, mode {mode}, solver {result.solver}, "
          f"DOF {rep.mobility} "
          f"(declared {model.spec.mobility}), max residual {result.max_residual_m:.2e} m, "
          f"design residual {rep.design_residual_m:.2e} m, "
          f"{elapsed / len(values) * 1e3:.3f} ms/point")
    return 0


def _write_kinematics_outputs(args, model, mode, result, tmp):
    """Write the requested outputs to their staged temporary paths."""
    from drake_susp.core.tables import write_columns_csv
    if args.csv:
        write_columns_csv(result.columns, tmp[args.csv])
    if args.plot:
        from drake_susp.viz.kinematics_plots import plot_sweep
        plot_sweep(result, tmp[args.plot])
    if args.html:
        from drake_susp.viz.animation import WriteSweepAnimationHtml
        ground = {n: p for n, p in model.body_points["ground"].items()}
        points = {b: pts for b, pts in model.body_points.items() if b in result.body_poses}
        WriteSweepAnimationHtml(points, result.body_poses, tmp[args.html], ground_points=ground,
                                title=f"{model.spec.name} {mode} sweep")


#: Shown under --help.
EXAMPLE = """drake-susp kinematics macpherson_405 --travel -80:80:1 --csv out/mac.csv --plot out/mac.png --html out/mac.html
  drake-susp kinematics axle_2s1c --roll -6.676:6.676:0.1 --heave 40 --csv out/roll.csv"""
