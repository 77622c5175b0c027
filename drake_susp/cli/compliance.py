"""`drake-susp compliance`: static K&C load cases with bushings, chassis fixed."""

from drake_susp.cli.common import bounded_float, output_file, range_option
from drake_susp.core.errors import UsageError
from drake_susp.core.io import staged_outputs

__all__ = ["add_parser", "run"]

CASES = ("lateral", "braking", "longitudinal", "aligning", "vertical")


def add_parser(sub):
    c = sub.add_parser("compliance", help="static compliance (K&C load cases) with bushings")
    c.add_argument("model", help="shipped model name or path to a hardpoint YAML file")
    c.add_argument("--case", required=True, choices=CASES,
                   help="lateral (+y at the contact patch), braking (-x at the contact "
                        "patch), longitudinal (+x at the wheel centre), aligning (+z moment "
                        "at the contact patch, N*m), vertical (+z at the contact patch, "
                        "travel free)")
    c.add_argument("--force", type=bounded_float("force"), default=1000.0,
                   help="load [N, or N*m for aligning] for the JSON report (default 1000)")
    c.add_argument("--travel", type=bounded_float("travel"), default=0.0,
                   help="wheel travel [mm] at which the rig holds the wheel (default 0)")
    c.add_argument("--range", default=None, type=range_option("force"),
                   help="load sweep start:stop:step [N or N*m] for the CSV")
    c.add_argument("--no-preload", action="store_true",
                   help="springs unstressed at the reference pose (default: design preload "
                        "carried by the joints)")
    c.add_argument("--json", type=output_file("json"), help="write the report at --force here")
    c.add_argument("--csv", type=output_file("csv"), help="write the load sweep (--range) here")
    c.add_argument("--quiet", action="store_true", help="no progress bar")
    c.set_defaults(func=run)
    return c


def run(args):
    from drake_susp.core.progress import ProgressBar
    from drake_susp.core.tables import write_columns_csv, write_json
    from drake_susp.kinematics.compliance import RunCompliance
    from drake_susp.suspension.model import MakeSuspensionModel

    if args.csv and args.range is None:
        raise UsageError("--csv writes a load sweep: give --range start:stop:step")
    loads = args.range
    model = MakeSuspensionModel(args.model)
    travel = args.travel * 1e-3
    preload = not args.no_preload
    with staged_outputs(args.json, args.csv) as tmp:
        single = RunCompliance(model, args.case, [args.force], travel, preload)
        if loads is not None:
            bar = ProgressBar(f"{model.spec.name} {args.case}",
                              enabled=not args.quiet and len(loads) > 50)
            sweep = RunCompliance(model, args.case, loads, travel, preload, progress=bar)
            if args.csv:
                write_columns_csv(sweep.columns, tmp[args.csv])
        if args.json:
            write_json(_report(single, preload), tmp[args.json])
    c = single.columns
    per = f"per_{single.unit}"
    unit = "kN*m" if single.unit == "kNm" else "kN"
    print(f"{model.spec.name}: {args.case} {args.force:g} {unit[1:]} at travel "
          f"{args.travel:g} mm; per {unit}: toe {c[f'toe_deg_{per}'][0]:+.4f} deg, camber "
          f"{c[f'camber_deg_{per}'][0]:+.4f} deg, dy_wc {c[f'dy_wc_mm_{per}'][0]:+.4f} mm, "
          f"dx_wc {c[f'dx_wc_mm_{per}'][0]:+.4f} mm, dz_wc {c[f'dz_wc_mm_{per}'][0]:+.4f} mm "
          f"({single.iterations[0]} Newton iterations)")
    return 0


def _report(result, preload):
    """The JSON document of a one-load ComplianceResult."""
    unit = "N*m" if result.unit == "kNm" else "N"
    return {"model": result.model, "case": result.case, "travel_mm": result.travel_m * 1e3,
            "load": float(result.loads[0]), "load_unit": unit, "preload": preload,
            "frame": "ISO 8855 (x forward, y left, z up); bushing vectors in the bushing frame",
            "results": {k: float(v[0]) for k, v in result.columns.items()
                        if not k.startswith(tuple(result.bushings[0]))},
            "bushings": result.bushings[0],
            "checks": {"work_J": float(result.work_J[0]),
                       "twice_elastic_energy_J": float(2 * result.energy_J[0]),
                       "newton_iterations": int(result.iterations[0])}}


#: Shown under --help.
EXAMPLE = """drake-susp compliance double_wishbone --case lateral --force 1000 --json out/c.json --csv out/c.csv --range -3000:3000:250"""
