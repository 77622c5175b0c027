"""`drake-susp optimise`: move hardpoints within bounds to minimise K&C
objectives over the travel, with exact gradients; the optimum is written as
a variant data file and re-swept by the plant's own Newton route."""

from pathlib import Path

from drake_susp.cli.common import DEFAULT_TRAVEL, range_option
from drake_susp.core.errors import UsageError

__all__ = ["add_parser", "run"]

#: Columns drawn before/after (those present).
_PLOT = ("toe_deg", "bump_steer_deg_per_mm", "camber_deg", "camber_gain_deg_per_mm",
         "caster_deg", "half_track_change_mm")


def add_parser(sub):
    k = sub.add_parser("optimise", help="hardpoint optimisation with exact gradients")
    k.add_argument("model", help="shipped model name or path to a hardpoint YAML file")
    k.add_argument("--vary", action="append", required=True,
                   help="hardpoint.axis=lo:hi or =±d [mm from design] (repeatable; also "
                        "<link>.length, loaded_radius.<side>)")
    k.add_argument("--objective", action="append", required=True,
                   help="<column>_rms[:weight] or <column>_mean[:weight] (repeatable), e.g. "
                        "toe_rms:1")
    k.add_argument("--constraint", action="append", default=[],
                   help="<column>@<travel mm|mean>~<p>%%, <column>@<travel>=lo:hi, or "
                        "<link>.length=lo:hi [mm] (repeatable)")
    k.add_argument("--travel", default=DEFAULT_TRAVEL, type=range_option("travel"),
                   help=f"wheel travel start:stop:step [mm] (default {DEFAULT_TRAVEL}; must "
                        "contain 0)")
    k.add_argument("--maxiter", type=int, default=100)
    k.add_argument("--out", required=True, help="output directory (created)")
    k.add_argument("--overwrite", action="store_true", help="replace an existing --out")
    k.set_defaults(func=run)
    return k


def run(args):
    import json
    import shutil
    import tempfile

    import numpy as np

    from drake_susp.core.progress import ProgressBar
    from drake_susp.core.tables import to_jsonable, write_columns_csv
    from drake_susp.kinematics.sweep import RunKinematicSweep
    from drake_susp.studies.optimise import OptimiseHardpoints, evaluate_objective, \
        parse_objective
    from drake_susp.suspension.loader import load_suspension
    from drake_susp.suspension.model import MakeSuspensionModel
    from drake_susp.viz.studies_plots import plot_before_after

    out = Path(args.out)
    if out.exists() and not args.overwrite:
        raise UsageError(f"--out {out}: exists; give --overwrite to replace it")
    if args.maxiter < 1:
        raise UsageError("--maxiter must be at least 1")
    spec = load_suspension(args.model)
    if spec.template != "independent":
        raise UsageError(f"{spec.source_file}: optimise sweeps wheel travel of an independent "
                         "corner")
    values = args.travel * 1e-3
    bar = ProgressBar(f"optimise {spec.name}", enabled=True)
    res = OptimiseHardpoints(spec, values, args.vary, args.objective, args.constraint,
                             maxiter=args.maxiter, progress=bar)
    bar(res.iterations, res.iterations)
    # Stage everything in a sibling temporary directory; rename at the end.
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", dir=out.parent))
    try:
        variant = tmp / "optimised.yaml"
        _write_variant(spec, res, variant, load_suspension)
        # the plant route on the written file: DOF check and a fresh sweep
        model = MakeSuspensionModel(variant)
        drake = RunKinematicSweep(model, values, poses=False, solver="drake")
        cols = dict(drake.columns)
        i0 = int(np.argmin(np.abs(values)))
        cols["_design"] = {k: v[i0] for k, v in cols.items()}
        objs = [parse_objective(t, res.after) for t in args.objective]
        f_drake = float(evaluate_objective(objs, cols))
        write_columns_csv(res.before, tmp / "baseline.csv")
        write_columns_csv(drake.columns, tmp / "optimum_drake.csv")
        shown = [c for c in _PLOT if c in res.before]
        plot_before_after(values * 1e3, {c: res.before[c] for c in shown},
                          {c: drake.columns[c] for c in shown}, tmp / "before_after.png",
                          "travel [mm]", f"{spec.name}: {' + '.join(args.objective)}")
        summary = {
            "model": spec.name, "source_file": spec.source_file,
            "objective": args.objective, "constraints": args.constraint,
            "travel_mm": [float(values[0] * 1e3), float(values[-1] * 1e3), len(values)],
            "objective_before": res.objective_before, "objective_after": res.objective_after,
            "objective_after_drake_route": f_drake,
            "success": res.success, "message": res.message, "iterations": res.iterations,
            "evaluations": res.evaluations,
            "moved_mm": {v.label: float(x * 1e3) for v, x in zip(res.variables, res.x)},
            "bounds_mm": {v.label: [float(b[0] * 1e3), float(b[1] * 1e3)]
                          for v, b in zip(res.variables, res.bounds)},
            "constraints_at_optimum": [{"constraint": t, "lo": lo, "value": v, "hi": hi}
                                       for t, lo, v, hi in res.constraints],
            "link_lengths_mm": {k: [a * 1e3, b * 1e3] for k, (a, b) in res.link_lengths.items()},
            "drake_route": {"dof": drake.assembly.mobility,
                            "max_residual_m": drake.max_residual_m},
        }
        (tmp / "result.json").write_text(json.dumps(to_jsonable(summary), indent=2))
        if out.exists():
            shutil.rmtree(out)
        tmp.rename(out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    print(f"{spec.name}: {len(res.variables)} variables, objective {res.objective_before:.6g} "
          f"-> {res.objective_after:.6g} (plant route on the optimum: {f_drake:.6g}), "
          f"{res.iterations} iterations, {res.message}")
    for v, x in zip(res.variables, res.x):
        print(f"  {v.label:<28} {x * 1e3:+8.3f} mm")
    for t, lo, val, hi in res.constraints:
        margin = np.min(np.minimum(val - lo, hi - val))
        print(f"  constraint {t}: {'met' if margin >= -1e-9 * (1 + np.max(np.abs(val))) else 'VIOLATED'}"
              f" (smallest margin {margin:.3g}; value {val[0]:.6g} in [{lo[0]:.6g}, {hi[0]:.6g}]"
              f"{' at the first point' if len(val) > 1 else ''})")
    print(f"wrote {out}/optimised.yaml, result.json, before_after.png, baseline.csv, "
          "optimum_drake.csv")
    return 0


def _write_variant(spec, res, path, load_suspension):
    """A variant data file of the optimum: ``extends`` the root data file,
    hardpoint offsets in mm, ISO axes."""
    import numpy as np
    from drake_susp.studies.variants import VariantSpec
    if any(v.kind != "hardpoint" for v in res.variables):
        raise UsageError("only hardpoint moves can be written as a variant data file")
    root = spec.extra.get("variant_of") or spec.source_file
    root_spec = load_suspension(root)
    moved = VariantSpec(spec, res.variables, res.x).hardpoints
    lines = [f"# drake-susp optimise: optimum of {spec.name}",
             f"name: {spec.name}_optimised",
             f"extends: {Path(root).resolve()}",
             "description: >",
             f"  {spec.name} with hardpoints moved by drake-susp optimise "
             f"({res.objective_before:.6g} -> {res.objective_after:.6g}).",
             "units: {length: mm}",
             "axes: {x: forward, y: left, z: up}",
             "hardpoint_offsets:"]
    for name, p in moved.items():
        d = (np.asarray(p) - root_spec.hardpoints[name]) * 1e3
        if np.any(np.abs(d) > 0):
            lines.append(f"  {name}: [{float(d[0])!r}, {float(d[1])!r}, {float(d[2])!r}]")
    path.write_text("\n".join(lines) + "\n")


#: Shown under --help.
EXAMPLE = """drake-susp optimise five_link --vary upper_front_chassis.z=-20:20 --vary lateral_chassis.z=-20:20 --objective toe_rms:1 --constraint camber_gain_deg_per_mm@all~10% --travel -80:80:5 --out out/opt"""
