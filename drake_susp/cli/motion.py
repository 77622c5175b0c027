"""`drake-susp motion`: velocity and acceleration analysis along z = A sin(omega t)."""

import numpy as np

from drake_susp.cli.common import MAX_POINTS, bounded_float, output_file
from drake_susp.core.errors import UsageError
from drake_susp.core.io import staged_outputs

__all__ = ["add_parser", "run"]


def add_parser(sub):
    m = sub.add_parser("motion", help="velocity/acceleration analysis, z = A sin(omega t)")
    m.add_argument("model")
    m.add_argument("--amplitude", type=bounded_float("amplitude"), default=80.0,
                   help="travel amplitude [mm]")
    m.add_argument("--omega", type=bounded_float("omega"), default=5.0,
                   help="angular frequency [rad/s]")
    m.add_argument("--duration", type=bounded_float("duration"), default=2.0, help="[s]")
    m.add_argument("--dt", type=bounded_float("dt"), default=0.01, help="sample interval [s]")
    m.add_argument("--mode", default="parallel", choices=["parallel", "opposite", "single"])
    m.add_argument("--csv", type=output_file("csv"), help="write velocities and accelerations here")
    m.set_defaults(func=run)
    return m


def run(args):
    from drake_susp.suspension.model import MakeSuspensionModel
    from drake_susp.kinematics.motion import RunMotionAnalysis, sinusoidal_travel
    from drake_susp.core.tables import write_columns_csv

    if args.duration / args.dt > MAX_POINTS:
        raise UsageError(f"--duration {args.duration:g} s / --dt {args.dt:g} s gives more than "
                         f"the bound of {MAX_POINTS} samples")
    model = MakeSuspensionModel(args.model)
    with staged_outputs(args.csv) as tmp:          # a bad path fails before the analysis
        t = np.arange(0.0, args.duration + 1e-12, args.dt)
        z, zd, zdd = sinusoidal_travel(t, args.amplitude * 1e-3, args.omega)
        res = RunMotionAnalysis(model, t, z, zd, zdd, mode=args.mode)
        if args.csv:
            write_columns_csv(res.columns, tmp[args.csv])
    print(f"{model.spec.name}: {len(t)} samples, max residual {res.max_residual_m:.2e} m, "
          f"peak |omega| {np.abs(res.omega_radps).max():.4g} rad/s, "
          f"peak |alpha| {np.abs(res.alpha_radps2).max():.4g} rad/s^2")
    return 0


#: Shown under --help.
EXAMPLE = """drake-susp motion macpherson_405 --amplitude 80 --omega 5 --duration 2 --csv out/motion.csv"""
