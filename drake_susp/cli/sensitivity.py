"""`drake-susp sensitivity`: exact derivatives of K&C columns with respect to
the hardpoint coordinates (and link lengths, wheel radius)."""

from drake_susp.cli.common import DEFAULT_TRAVEL, range_option
from drake_susp.core.errors import UsageError
from drake_susp.core.io import IMAGE_SUFFIXES, check_suffix, staged_outputs

__all__ = ["add_parser", "run"]


def add_parser(sub):
    k = sub.add_parser("sensitivity", help="exact K&C sensitivities to the hardpoints")
    k.add_argument("model", help="shipped model name or path to a hardpoint YAML file")
    k.add_argument("--metric", action="append",
                   help="K&C column (repeatable; default every column)")
    k.add_argument("--at", type=float, action="append",
                   help="sweep value [mm, or deg for roll] at which to report "
                        "(repeatable; default every sweep point)")
    k.add_argument("--travel", default=DEFAULT_TRAVEL, type=range_option("travel"),
                   help=f"wheel travel start:stop:step [mm] (default {DEFAULT_TRAVEL})")
    k.add_argument("--mode", default=None,
                   choices=["parallel", "opposite", "single", "heave", "roll"],
                   help="sweep mode (default parallel; --travel is roll in deg for 'roll')")
    k.add_argument("--vary", action="append",
                   help="design variable hardpoint.axis, loaded_radius.<side> or "
                        "<link>.length (repeatable; default every hardpoint coordinate, "
                        "SS link length and wheel radius)")
    k.add_argument("--csv", help="write the tidy table here")
    k.add_argument("--plot", help="bar plot of the most influential variables (PNG/SVG/PDF)")
    k.add_argument("--top", type=int, default=15, help="variables in the plot and listing")
    k.set_defaults(func=run)
    return k


def run(args):
    import numpy as np
    from drake_susp.studies.sensitivity import ComputeSensitivities, sensitivity_unit
    from drake_susp.studies.variants import design_variables
    from drake_susp.suspension.loader import load_suspension

    check_suffix(args.plot, IMAGE_SUFFIXES, "--plot")
    if args.csv is not None and not str(args.csv).endswith(".csv"):
        raise UsageError(f"--csv {args.csv}: expected a .csv file")
    if args.top < 1:
        raise UsageError("--top must be at least 1")
    spec = load_suspension(args.model)
    mode = args.mode or ("opposite" if spec.template == "rigid_axle" else "parallel")
    values = args.travel
    values = np.radians(values) if mode == "roll" else values * 1e-3
    variables = args.vary or design_variables(spec, ("hardpoint", "length", "radius"))
    with staged_outputs(args.csv, args.plot) as tmp:
        res = ComputeSensitivities(spec, values, mode, variables)
        metrics = args.metric or list(res.derivatives)
        at = None if args.at is None else list(args.at)
        rows = res.table(metrics, at)
        if args.csv:
            _write_rows(rows, tmp[args.csv])
        first = metrics[0]
        i = 0 if at is None else int(np.argmin(np.abs(res.sweep - at[0])))
        unit = sensitivity_unit(first)
        d = res.derivatives[first][i] * 1e-3
        labels = [v.label for v in res.variables]
        if args.plot:
            from drake_susp.viz.studies_plots import plot_sensitivity_bars
            plot_sensitivity_bars(labels, d, tmp[args.plot],
                                  f"{spec.name}: d({first})/d(variable) at "
                                  f"{res.parameter} = {res.sweep[i]:g}", unit, args.top)
    print(f"{spec.name}: {len(res.variables)} design variables, {len(res.sweep)} sweep points, "
          f"{len(res.derivatives)} K&C columns (exact, complex step through the batched solver)")
    print(f"most influential on {first} at {res.parameter} = {res.sweep[i]:g} "
          f"(value {res.values[first][i]:.6g}):")
    for j in np.argsort(-np.abs(d))[:args.top]:
        print(f"  {labels[j]:<32} {d[j]:+.6e} {unit}")
    return 0


def _write_rows(rows, path):
    import csv
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.12g}" if isinstance(v, float) else v) for k, v in r.items()})


#: Shown under --help.
EXAMPLE = """drake-susp sensitivity five_link --metric bump_steer_deg_per_mm --at 0 --csv out/sens.csv --plot out/sens.png"""
