"""`drake-susp describe`: bodies, joints, constraints, DOF, hardpoints."""

import json

__all__ = ["add_parser", "run"]


def add_parser(sub):
    d = sub.add_parser("describe", help="bodies, joints, constraints, DOF, hardpoints")
    d.add_argument("model")
    d.add_argument("--json", action="store_true", help="print JSON")
    d.set_defaults(func=run)
    return d


def run(args):
    from drake_susp.kinematics.describe import describe_model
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


#: Shown under --help.
EXAMPLE = """drake-susp describe five_link --json"""
