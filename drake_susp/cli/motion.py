"""`drake-susp motion`: velocity and acceleration analysis along z = A sin(omega t)."""

import numpy as np

from drake_susp.cli.common import MAX_POINTS
from drake_susp.core.io import staged_outputs
from drake_susp.core.errors import UsageError

__all__ = ["add_parser", "run"]


def add_parser(sub):
    m = sub.add_parser("motion", help="velocity/acceleration analysis, z = A sin(omega t)")
    m.add_argument("model")
    m.add_argument("--amplitude", type=float, default=80.0, help="travel amplitude [mm]")
    m.add_argument("--omega", type=float, default=5.0, help="angular frequency [rad/s]")
    m.add_argument("--duration", type=float, default=2.0, help="[s]")
    m.add_argument("--dt", type=float, default=0.01, help="sample interval [s]")
    m.add_argument("--mode", default="parallel", choices=["parallel", "opposite", "single"])
    m.add_argument("--csv", help="write velocities and accelerations here")
    m.set_defaults(func=run)
    return m


def run(args):
    from drake_susp.suspension.model import MakeSuspensionModel
    from drake_susp.kinematics.motion import RunMotionAnalysis, sinusoidal_travel
    from drake_susp.core.tables import write_columns_csv

    model = MakeSuspensionModel(args.model)
    if not (np.isfinite([args.duration, args.dt, args.amplitude, args.omega]).all()
            and args.duration > 0 and args.dt > 0):
        raise UsageError("--duration and --dt must be positive and every number finite")
    if args.duration / args.dt > MAX_POINTS:
        raise UsageError(f"--duration/--dt gives more than {MAX_POINTS} samples")
    t = np.arange(0.0, args.duration + 1e-12, args.dt)
    z, zd, zdd = sinusoidal_travel(t, args.amplitude * 1e-3, args.omega)
    res = RunMotionAnalysis(model, t, z, zd, zdd, mode=args.mode)
    if args.csv:
        with staged_outputs(args.csv) as tmp:
            write_columns_csv(res.columns, tmp[args.csv])
    print(f"{model.spec.name}: {len(t)} samples, max residual {res.max_residual_m:.2e} m, "
          f"peak |omega| {np.abs(res.omega_radps).max():.4g} rad/s, "
          f"peak |alpha| {np.abs(res.alpha_radps2).max():.4g} rad/s^2")
    return 0
