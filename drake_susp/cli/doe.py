"""`drake-susp doe`: design of experiments over hardpoint variants on Dask
(a LocalCluster, or any cluster by its scheduler address), Parquet out."""

from drake_susp.cli.common import range_option
from drake_susp.core.errors import UsageError
from drake_susp.core.io import IMAGE_SUFFIXES, check_suffix

__all__ = ["add_parser", "run"]


def add_parser(sub):
    k = sub.add_parser("doe", help="design of experiments over hardpoint variants (Dask)")
    k.add_argument("model", help="shipped model name or path to a hardpoint YAML file")
    k.add_argument("--vary", action="append", required=True,
                   help="hardpoint.axis=±d or =lo:hi [mm from design] (repeatable; also "
                        "loaded_radius.<side>, <link>.length)")
    k.add_argument("--samples", type=int, default=1000, help="variants (lhs, sobol)")
    k.add_argument("--design", choices=["lhs", "sobol", "full"], default="lhs")
    k.add_argument("--levels", type=int, default=3, help="levels per variable (full)")
    k.add_argument("--seed", type=int, default=0)
    k.add_argument("--travel", default="-80:80:1.6", type=range_option("travel"),
                   help="wheel travel start:stop:step [mm] (default -80:80:1.6, 101 points)")
    k.add_argument("--out", required=True, help="results file (.parquet)")
    k.add_argument("--scheduler", help="address of a running Dask scheduler, e.g. "
                                       "tcp://host:8786 (default: a LocalCluster)")
    k.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes")
    k.add_argument("--chunk", type=int, default=200, help="variants per task")
    k.add_argument("--resume", action="store_true",
                   help="continue a run whose results exist (computed chunks are kept)")
    k.add_argument("--overwrite", action="store_true", help="replace existing results")
    k.add_argument("--plot", help="scatter matrix of the varied variables and metrics "
                                  "(PNG/SVG/PDF)")
    k.add_argument("--plot-metric", action="append",
                   help="summary column(s) for --plot (default bump_steer and camber gain "
                        "at design)")
    k.add_argument("--quiet", action="store_true", help="no progress bar")
    k.set_defaults(func=run)
    return k


def run(args):
    import numpy as np

    from drake_susp.core.progress import ProgressBar
    from drake_susp.studies.doe import RunDoe
    from drake_susp.suspension.loader import load_suspension

    check_suffix(args.plot, IMAGE_SUFFIXES, "--plot")
    spec = load_suspension(args.model)
    mode = "opposite" if spec.template == "rigid_axle" else "parallel"
    values = args.travel * 1e-3
    if not np.any(np.abs(values) < 1e-12):
        raise UsageError("--travel: must contain the design point 0")
    bar = ProgressBar(f"doe {spec.name}", enabled=not args.quiet)
    res = RunDoe(spec, args.vary, args.out, args.samples, args.design, args.seed, args.levels,
                 values, mode, args.scheduler, args.workers, args.chunk, args.resume,
                 args.overwrite, bar)
    print(f"{spec.name}: {res.rows} variants in {res.path} ({res.failed} failed); "
          f"{res.computed} chunk(s) computed, {res.reused} reused"
          + (f"; {res.variants_per_s:.0f} variants/s" if res.computed else ""))
    if args.plot:
        _plot(args, spec, res.path)
    return 0


def _plot(args, spec, path):
    import pyarrow.parquet as pq
    from drake_susp.viz.studies_plots import plot_scatter_matrix
    table = pq.read_table(path)
    names = table.column_names
    variables = [n for n in names if n.startswith("d_") and n.endswith("_mm")][:4]
    metrics = args.plot_metric or [n for n in ("bump_steer_deg_per_mm__design",
                                               "camber_gain_deg_per_mm__design",
                                               "roll__design") if n in names][:2]
    for m in metrics:
        if m not in names:
            raise UsageError(f"--plot-metric {m}: no such column in {path}")
    data = {n: table[n].to_numpy() for n in variables + metrics}
    plot_scatter_matrix(data, args.plot, f"{spec.name} DOE ({table.num_rows} variants)")


#: Shown under --help.
EXAMPLE = """drake-susp doe five_link --vary tierod_chassis.z=±5 --vary lateral_chassis.z=±5 --samples 1000 --design lhs --out out/doe.parquet"""
