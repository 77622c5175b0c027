"""`drake-susp import-chrono`: convert a Project Chrono suspension JSON file."""

from drake_susp.cli.common import bounded_float, output_file
from drake_susp.core.io import staged_outputs

__all__ = ["add_parser", "run"]


def add_parser(sub):
    p = sub.add_parser("import-chrono",
                       help="convert a Chrono suspension JSON file into a hardpoint YAML file")
    p.add_argument("file", help="Chrono suspension JSON (DoubleWishbone, DoubleWishboneReduced, "
                                "MacPhersonStrut, MultiLink, SolidAxle)")
    p.add_argument("--out", type=output_file("yaml"), required=True,
                   help="the YAML file to write")
    p.add_argument("--name", help="model name (default from the file name)")
    p.add_argument("--loaded-radius", type=bounded_float("radius"), default=309.9,
                   help="rigid-tyre loaded radius [mm] (default 309.9, Chrono's generic "
                        "Fiala tyre)")
    p.set_defaults(func=run)
    return p


def run(args):
    import numpy as np

    from drake_susp.core.errors import AssemblyError
    from drake_susp.kinematics.sweep import RunKinematicSweep
    from drake_susp.suspension.chrono import chrono_to_yaml
    from drake_susp.suspension.model import MakeSuspensionModel

    text = chrono_to_yaml(args.file, args.loaded_radius * 1e-3, args.name)
    with staged_outputs(args.out) as tmp:
        path = tmp[args.out]
        path.write_text(text)
        # Check the conversion before it replaces --out: DOF and loop closure.
        try:
            model = MakeSuspensionModel(path)
            res = RunKinematicSweep(model, np.array([0.0]), poses=False)
        except AssemblyError as exc:
            from drake_susp.core.yamlio import parse_yaml_text
            raw = parse_yaml_text(text, args.out)
            links = [l["name"] for l in raw.get("links", [])]
            raise AssemblyError(
                f"{args.file}: converted, but the model does not assemble as its template "
                f"requires: {str(exc).split(': ', 1)[-1]} (links: {', '.join(links)}; each SS "
                f"rod removes one DOF of the guided body's six)") from None
    rep = res.assembly
    print(f"{args.file} -> {args.out}: {model.spec.template}, DOF {rep.mobility}, "
          f"design residual {rep.design_residual_m:.1e} m, {len(model.spec.links)} links")
    return 0


#: Shown under --help.
EXAMPLE = """drake-susp import-chrono DoubleWishbone.json --out out/dw.yaml"""
