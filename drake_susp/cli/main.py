"""The ``drake-susp`` command line.

Exit status 0 on success, 2 on bad input (one message on stderr, no
traceback, no partial output file)."""

import argparse
import json
import logging
import sys
import time

import numpy as np

from drake_susp.core.errors import run_reporting_errors
from drake_susp.core.io import IMAGE_SUFFIXES, check_suffix, staged_outputs

__all__ = ["main", "parse_range"]

_DEFAULT_TRAVEL = "-80:80:1"
#: Largest number of sweep or motion samples a command accepts.
_MAX_POINTS = 1_000_001


def parse_range(text, what="travel"):
    """'a:b:step' (or 'a:b' with step 1) -> inclusive numpy array."""
    parts = text.split(":")
    try:
        nums = [float(p) for p in parts]
    except ValueError:
        raise ValueError(f"--{what} '{text}': expected start:stop:step numbers") from None
    if not all(np.isfinite(nums)):
        raise ValueError(f"--{what} '{text}': values must be finite numbers")
    if len(nums) == 2:
        nums.append(1.0)
    if len(nums) != 3 or nums[2] <= 0 or nums[1] < nums[0]:
        raise ValueError(f"--{what} '{text}': expected start:stop:step with stop >= start "
                         "and step > 0")
    a, b, h = nums
    span = (b - a) / h
    if not np.isfinite(span) or span > _MAX_POINTS:
        raise ValueError(f"--{what} '{text}': more than {_MAX_POINTS} points")
    n = int(np.floor(span + 1e-9)) + 1
    if n > _MAX_POINTS:
        raise ValueError(f"--{what} '{text}': {n} points is too many")
    return a + h * np.arange(n)


def _cmd_kinematics(args):
    from drake_susp.suspension.model import MakeSuspensionModel
    from drake_susp.core.progress import ProgressBar
    from drake_susp.kinematics.sweep import RunKinematicSweep

    check_suffix(args.plot, IMAGE_SUFFIXES, "--plot")
    check_suffix(args.html, (".html", ".htm"), "--html")
    model = MakeSuspensionModel(args.model)
    heave = 0.0
    if args.roll is not None:
        if args.travel is not None or args.mode is not None:
            raise ValueError("--roll prescribes roll at constant heave; do not combine it "
                             "with --travel or --mode")
        mode, values = "roll", np.radians(parse_range(args.roll, "roll"))
        if not np.isfinite(args.heave):
            raise ValueError(f"--heave {args.heave}: expected a finite number [mm]")
        heave = args.heave * 1e-3
    elif args.heave:
        raise ValueError("--heave sets the ride height of a --roll sweep; for a heave sweep "
                         "use --mode heave --travel ...")
    else:
        mode = args.mode or "parallel"
        values = parse_range(args.travel or _DEFAULT_TRAVEL) * 1e-3
    # Stage the outputs first: a bad path fails before a long sweep.
    with staged_outputs(args.csv, args.plot, args.html) as tmp:
        t0 = time.perf_counter()
        bar = ProgressBar(f"{model.spec.name} {mode}",
                          enabled=not args.quiet and len(values) > 2000)
        result = RunKinematicSweep(model, values, mode, progress=bar,
                                   poses=args.html is not None, heave=heave)
        elapsed = time.perf_counter() - t0
        _write_kinematics_outputs(args, model, mode, result, tmp)
    rep = result.assembly
    print(f"{model.spec.name}: {len(values)} points, mode {mode}, DOF {rep.mobility} "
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
        from drake_susp.viz.kinematics_plots import plot_axle_figure, plot_kc_panels
        title = f"{model.spec.name} ({mode})"
        if model.spec.template == "rigid_axle":
            plot_axle_figure(result.columns, tmp[args.plot], title=title,
                             x={"roll": "roll_deg", "opposite": "roll_deg",
                                "heave": "heave_mm"}.get(mode, "left_travel_mm"))
        else:
            plot_kc_panels(result.columns, tmp[args.plot], title=title, x=result.parameter)
    if args.html:
        from drake_susp.viz.animation import WriteSweepAnimationHtml
        ground = {n: p for n, p in model.body_points["ground"].items()}
        points = {b: pts for b, pts in model.body_points.items() if b in result.body_poses}
        WriteSweepAnimationHtml(points, result.body_poses, tmp[args.html], ground_points=ground,
                                title=f"{model.spec.name} {mode} sweep")


def _cmd_describe(args):
    from drake_susp.suspension.describe import describe_model
    from drake_susp.suspension.model import MakeSuspensionModel
    from drake_susp.core.tables import to_jsonable

    info = describe_model(MakeSuspensionModel(args.model))
    if args.json:
        print(json.dumps(to_jsonable(info), indent=2))
    else:
        print(f"{info['name']}: {info['template']}, DOF {info['dof']} "
              f"(declared {info['declared_mobility']})")
        for key in ("bodies", "joints", "constraints"):
            print(f"  {key}: " + ", ".join(d["name"] for d in info[key]))
    return 0


def _cmd_motion(args):
    from drake_susp.suspension.model import MakeSuspensionModel
    from drake_susp.kinematics.motion import RunMotionAnalysis, sinusoidal_travel
    from drake_susp.core.tables import write_columns_csv

    model = MakeSuspensionModel(args.model)
    if not (np.isfinite([args.duration, args.dt, args.amplitude, args.omega]).all()
            and args.duration > 0 and args.dt > 0):
        raise ValueError("--duration and --dt must be positive and every number finite")
    if args.duration / args.dt > _MAX_POINTS:
        raise ValueError(f"--duration/--dt gives more than {_MAX_POINTS} samples")
    t = np.arange(0.0, args.duration + 1e-12, args.dt)
    z, zd, zdd = sinusoidal_travel(t, args.amplitude * 1e-3, args.omega)
    res = RunMotionAnalysis(model, t, z, zd, zdd, mode=args.mode)
    cols = {"t_s": t, "travel_mm": z * 1e3, "travel_rate_mps": zd, "travel_accel_mps2": zdd}
    for k, name in enumerate(res.point_names):
        label = name.replace("/", "__")
        for j, ax in enumerate("xyz"):
            cols[f"{label}_v{ax}_mps"] = res.v_mps[:, k, j]
        for j, ax in enumerate("xyz"):
            cols[f"{label}_a{ax}_mps2"] = res.a_mps2[:, k, j]
    for j, ax in enumerate("xyz"):
        cols[f"omega_{ax}_radps"] = res.omega_radps[:, j]
    for j, ax in enumerate("xyz"):
        cols[f"alpha_{ax}_radps2"] = res.alpha_radps2[:, j]
    if args.csv:
        with staged_outputs(args.csv) as tmp:
            write_columns_csv(cols, tmp[args.csv])
    print(f"{model.spec.name}: {len(t)} samples, max residual {res.max_residual_m:.2e} m, "
          f"peak |omega| {np.abs(res.omega_radps).max():.4g} rad/s, "
          f"peak |alpha| {np.abs(res.alpha_radps2).max():.4g} rad/s^2")
    return 0


def _parser():
    p = argparse.ArgumentParser(prog="drake-susp",
                                description="Suspension kinematics and modal analysis on Drake.")
    sub = p.add_subparsers(dest="command", required=True)
    k = sub.add_parser("kinematics", help="kinematic sweep with K&C metrics")
    k.add_argument("model", help="shipped model name or path to a hardpoint YAML file")
    k.add_argument("--travel", default=None,
                   help=f"wheel travel start:stop:step [mm] (default {_DEFAULT_TRAVEL})")
    k.add_argument("--roll", default=None,
                   help="axle only: roll start:stop:step [deg] at constant heave")
    k.add_argument("--mode", default=None,
                   choices=["parallel", "opposite", "single", "heave", "steer"],
                   help="axle: how the two wheels follow the travel, or 'heave' of the "
                        "axle centre at zero roll; corner: 'steer' makes --travel the "
                        "steering-rack travel at design ride height (default parallel)")
    k.add_argument("--heave", type=float, default=0.0,
                   help="axle, with --roll: axle-centre height above design [mm]")
    k.add_argument("--csv", help="write the K&C table here")
    k.add_argument("--plot", help="write the K&C panel figure here (PNG/SVG/PDF)")
    k.add_argument("--html", help="write a standalone Meshcat animation here")
    k.add_argument("--quiet", action="store_true", help="no progress bar")
    k.set_defaults(func=_cmd_kinematics)
    d = sub.add_parser("describe", help="bodies, joints, constraints, DOF, hardpoints")
    d.add_argument("model")
    d.add_argument("--json", action="store_true", help="print JSON")
    d.set_defaults(func=_cmd_describe)
    m = sub.add_parser("motion", help="velocity/acceleration analysis, z = A sin(omega t)")
    m.add_argument("model")
    m.add_argument("--amplitude", type=float, default=80.0, help="travel amplitude [mm]")
    m.add_argument("--omega", type=float, default=5.0, help="angular frequency [rad/s]")
    m.add_argument("--duration", type=float, default=2.0, help="[s]")
    m.add_argument("--dt", type=float, default=0.01, help="sample interval [s]")
    m.add_argument("--mode", default="parallel", choices=["parallel", "opposite", "single"])
    m.add_argument("--csv", help="write velocities and accelerations here")
    m.set_defaults(func=_cmd_motion)
    try:
        from drake_susp.cli.modal import add_modal_parser
    except ImportError:
        pass
    else:
        add_modal_parser(sub)
    return p


def _join_range_options(argv):
    """Let '--travel -80:80:1' through argparse (it would read '-80:80:1'
    as an option) by rewriting it as '--travel=-80:80:1'."""
    out, i = [], 0
    while i < len(argv):
        tok = argv[i]
        if tok in _RANGE_OPTIONS and i + 1 < len(argv) and argv[i + 1].startswith("-") \
                and ":" in argv[i + 1]:
            out.append(f"{tok}={argv[i + 1]}")
            i += 2
            continue
        out.append(tok)
        i += 1
    return out


_RANGE_OPTIONS = ("--travel", "--roll")


def main(argv=None):
    """Entry point; returns the exit status."""
    logging.getLogger("drake").setLevel(logging.WARNING)   # quiet Meshcat's banner
    argv = sys.argv[1:] if argv is None else list(argv)
    args = _parser().parse_args(_join_range_options(argv))
    return run_reporting_errors("drake-susp", args.func, args)


if __name__ == "__main__":
    sys.exit(main())
