"""`drake-susp loads`: joint loads along a prescribed travel history
(``--motion sine:amplitude_mm=80:omega=5``) or in static load cases
(``--case cornering``)."""

import numpy as np

from drake_susp.core.errors import UsageError
from drake_susp.cli.common import check_envelope, output_file
from drake_susp.core.io import staged_outputs

__all__ = ["add_parser", "run", "parse_motion"]

_MOTION_KEYS = {"amplitude_mm": 80.0, "omega": 5.0, "duration_s": None, "samples": 1001}
_MOTION_ENVELOPE = {"amplitude_mm": "amplitude", "omega": "omega", "duration_s": "duration"}
#: Largest sample count (the batched solver holds a few kB per sample).
MAX_SAMPLES = 20001


def add_parser(sub):
    p = sub.add_parser("loads", help="joint reactions, road force and rod forces "
                                     "(inverse dynamics or static load cases)")
    p.add_argument("model", help="shipped model name or path to a hardpoint YAML file")
    p.add_argument("--motion", help="travel history sine:amplitude_mm=A:omega=W"
                                    "[:duration_s=D][:samples=N] (default one period, "
                                    "1001 samples)")
    p.add_argument("--case", help="static load case: vertical, cornering, braking or all")
    p.add_argument("--mode", default="parallel", choices=["parallel", "opposite", "single"],
                   help="axle: how the two wheels follow the travel")
    p.add_argument("--drive", default="contact_patch", choices=["contact_patch", "wheel_center"],
                   help="where the road force acts (default: the contact patch)")
    p.add_argument("--preload", default="load_case", choices=["load_case", "data"],
                   help="--motion: spring preload; load_case (default): the support springs "
                        "carry the vertical load case (load_cases.corner_mass) at design, so "
                        "the road force is the tyre load; data: the data file's free lengths")
    p.add_argument("--joints", help="comma-separated joints to output (default all; "
                                    "MacPherson: Fallah's A0, A, B0, B, C0, C, J also)")
    p.add_argument("--csv", type=output_file("csv"), help="--motion: write the reaction time histories here")
    p.add_argument("--plot", type=output_file("image"), help="--motion: write reactions against time here (PNG/SVG/PDF)")
    p.add_argument("--json", type=output_file("json"), help="write the load-case table (--case) or the peaks (--motion)")
    p.set_defaults(func=run)
    return p


def parse_motion(text):
    """'sine:amplitude_mm=80:omega=5' -> dict amplitude_mm, omega [rad/s],
    duration_s (default one period), samples."""
    kind, *items = text.split(":")
    if kind != "sine":
        raise UsageError(f"--motion '{text}': only 'sine:amplitude_mm=A:omega=W' is supported")
    out = dict(_MOTION_KEYS)
    for item in items:
        key, eq, value = item.partition("=")
        if key not in _MOTION_KEYS or not eq:
            raise UsageError(f"--motion '{text}': '{item}' is not one of "
                             f"{', '.join(k + '=...' for k in _MOTION_KEYS)}")
        try:
            out[key] = float(value)
        except ValueError:
            raise UsageError(f"--motion '{text}': {key} '{value}' is not a number") from None
        if not np.isfinite(out[key]):
            raise UsageError(f"--motion '{text}': {key} must be finite")
        if key in _MOTION_ENVELOPE:
            check_envelope(out[key], _MOTION_ENVELOPE[key], f"--motion '{text}': {key}")
    if out["omega"] <= 0:
        raise UsageError(f"--motion '{text}': omega must be positive")
    if out["duration_s"] is None:
        out["duration_s"] = 2 * np.pi / out["omega"]
    if out["duration_s"] <= 0 or not 5 <= out["samples"] <= MAX_SAMPLES \
            or out["samples"] != int(out["samples"]):
        raise UsageError(f"--motion '{text}': duration_s must be positive and samples a whole "
                         f"number from 5 to {MAX_SAMPLES}")
    out["samples"] = int(out["samples"])
    return out


def run(args):
    from drake_susp.suspension.model import MakeSuspensionModel
    from drake_susp.loads.inverse_dynamics import LoadSolver

    if (args.motion is None) == (args.case is None):
        raise UsageError("give exactly one of --motion (time history) or --case (load case)")
    if args.case is not None and (args.csv or args.plot):
        raise UsageError("--case writes a table: use --json (--csv and --plot go with --motion)")
    motion = parse_motion(args.motion) if args.motion else None
    model = MakeSuspensionModel(args.model)
    solver = LoadSolver(model, args.drive)
    args.selected = _selected(args, model, solver.reaction_names())   # before any long run
    solver.check_design()
    if motion is not None:
        return _run_motion(args, model, motion)
    return _run_case(args, model)


def _selected(args, model, names):
    """Reaction names chosen by --joints (Drake or Fallah names)."""
    from drake_susp.loads.fallah import fallah_aliases
    aliases = fallah_aliases(model.spec)
    if not args.joints:
        return None, aliases
    out = []
    for j in (s.strip() for s in args.joints.split(",")):
        name = aliases.get(j, j)
        if name not in names:
            known = list(names) + list(aliases)
            raise UsageError(f"--joints: unknown joint '{j}' in {model.spec.name}; known: "
                             f"{', '.join(known)}")
        if name not in out:
            out.append(name)
    return out, aliases


def _run_motion(args, model, m):
    from drake_susp.core.tables import write_columns_csv, write_json
    from drake_susp.kinematics.motion import RunMotionAnalysis, sinusoidal_travel
    from drake_susp.loads import ComputeJointLoads, fallah_columns
    from drake_susp.loads.inverse_dynamics import reaction_columns
    from drake_susp.loads.preload import PreloadModel, lift_off_note

    t = np.linspace(0.0, m["duration_s"], m["samples"])
    z = sinusoidal_travel(t, m["amplitude_mm"] * 1e-3, m["omega"])
    with staged_outputs(args.csv, args.plot, args.json) as tmp:
        motion = RunMotionAnalysis(model, t, *z, mode=args.mode, points=False)
        springs = {}
        if args.preload == "load_case":
            model, springs = PreloadModel(model)
        res = ComputeJointLoads(model, motion, drive=args.drive)
        warning = lift_off_note(res)
        names, aliases = args.selected
        cols = reaction_columns(res, names)
        fallah = fallah_columns(res, model.spec)
        if fallah:
            keep = {a for a, n in aliases.items() if names is None or n in names}
            cols.update({k: v for k, v in fallah.items()
                         if k.split("_")[0] in keep or not k.split("_")[0] in aliases})
        peaks = {name: {"peak_F_N": float(np.linalg.norm(r.F_W, axis=1).max()),
                        "peak_M_Nm": float(np.linalg.norm(r.M_W, axis=1).max())}
                 for name, r in res.reactions.items() if names is None or name in names}
        if args.csv:
            write_columns_csv(cols, tmp[args.csv])
        if args.plot:
            from drake_susp.viz.loads_plots import plot_reactions
            labels = {}
            for a, n in aliases.items():
                labels[n] = f"{labels[n].split(' (')[0]}/{a} ({n})" if n in labels else f"{a} ({n})"
            extra = {f"{j} (cylinder, {where})": np.linalg.norm(
                [fallah[f"{j}_F{a}_N"] for a in "xyz"], axis=0)
                for j, where in (("C", "lower"), ("J", "upper"))
                if fallah and (names is None or aliases[j] in names)}
            plot_reactions(res, tmp[args.plot], names, labels, extra=extra,
                           title=f"{model.spec.name}: z = {m['amplitude_mm']:g} mm sin("
                                 f"{m['omega']:g} t), reactions on the outboard body")
        if args.json:
            write_json({"model": model.spec.name, "motion": m, "drive": args.drive,
                        "preload": args.preload,
                        "preloaded_springs": {k: vars(v) for k, v in springs.items()},
                        "road_force_N": {"min": float(res.drive_force_N.min()),
                                         "max": float(res.drive_force_N.max())},
                        "lift_off_samples": int(res.lift_off.any(axis=1).sum()),
                        "peaks": peaks,
                        "fallah_peaks": {k: float(np.abs(v).max()) for k, v in fallah.items()}},
                       tmp[args.json])
    print(f"{model.spec.name}: {len(t)} samples, z = {m['amplitude_mm']:g} mm sin({m['omega']:g} t),"
          f" road force {res.drive_force_N.min():.1f} .. {res.drive_force_N.max():.1f} N, "
          f"min reciprocal condition {res.rcond.min():.2e}")
    if args.preload == "load_case" and not springs:
        print("  preload: no support spring (support lines); the data file's force elements "
              "as given")
    for sp in springs.values():
        print(f"  preload: {sp.name} carries {sp.tension_N:.1f} N at design (free length "
              f"{sp.free_length_m * 1e3:.1f} -> {sp.preloaded_free_length_m * 1e3:.1f} mm; the "
              f"data file's gives {sp.data_tension_N:.1f} N)")
    if warning:
        import sys
        print(warning, file=sys.stderr)
    width = max(len(n) for n in peaks)
    for name, p in peaks.items():
        alias = [a for a, n in aliases.items() if n == name]
        tag = f" [{'/'.join(alias)}]" if alias else ""
        print(f"  {name:{width}s} peak |F| {p['peak_F_N']:10.2f} N   peak |M| "
              f"{p['peak_M_Nm']:9.3f} N m{tag}")
    return 0


def _run_case(args, model):
    from drake_susp.core.tables import write_json
    from drake_susp.loads.cases import STANDARD_CASES, ComputeLoadCases

    cases = list(STANDARD_CASES) if args.case == "all" else [args.case]
    if any(c not in STANDARD_CASES for c in cases):
        raise UsageError(f"--case '{args.case}': expected one of {', '.join(STANDARD_CASES)} "
                         "or all")
    with staged_outputs(args.json) as tmp:
        res = ComputeLoadCases(model, cases)
        names, _ = args.selected
        table = res.table()
        if names is not None:
            for c in table["cases"].values():
                c["joints"] = {k: v for k, v in c["joints"].items() if k in names}
        if args.json:
            write_json(table, tmp[args.json])
    print(f"{model.spec.name}: static load cases at the design pose, corner mass "
          f"{res.corner_mass_kg:g} kg")
    for n, case in enumerate(res.cases):
        F = res.contact_force_N[n, 0]
        print(f" {case}: contact force ({F[0]:.0f}, {F[1]:.0f}, {F[2]:.0f}) N per wheel")
        for s, v in res.support_tension_N.items():
            print(f"   support {s}: tension {v[n]:.1f} N")
        for link, d in res.links.items():
            if d["type"] == "SS":
                print(f"   {link}: axial {d['axial_N'][n]:.1f} N (tension +), "
                      f"shear {d['shear_N'][n]:.1f} N")
            elif d["type"] == "RS":
                b, h = d["ball_F_N"][n], d["hinge_M_Nm"][n]
                print(f"   {link}: ball force ({b[0]:.1f}, {b[1]:.1f}, {b[2]:.1f}) N, "
                      f"hinge moment ({h[0]:.1f}, {h[1]:.1f}, {h[2]:.1f}) N m")
            else:
                f = d["top_mount_F_N"][n]
                print(f"   {link}: top mount force ({f[0]:.1f}, {f[1]:.1f}, {f[2]:.1f}) N")
        for name, b in res.bushings.items():
            f, m = b["F_B_N"][n], b["M_B_Nm"][n]
            print(f"   bushing {name}: force ({f[0]:.1f}, {f[1]:.1f}, {f[2]:.1f}) N, moment "
                  f"({m[0]:.2f}, {m[1]:.2f}, {m[2]:.2f}) N m on the link, bushing frame")
    return 0


#: Shown under --help.
EXAMPLE = """drake-susp loads macpherson_405 --motion sine:amplitude_mm=80:omega=5 --csv out/loads.csv --plot out/loads.png
  drake-susp loads five_link --case cornering --json out/cases.json"""
