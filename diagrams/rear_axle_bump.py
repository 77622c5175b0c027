"""Alexandru's rear-axle ride model: 80 mm bump under the left wheel, body
vertical acceleration against spring stiffness.

    python diagrams/rear_axle_bump.py [--k 20,30,40,50] [--speed-kmh 20]
        [--bump-length-m 0.5] [--duration 3] [--out rear_axle_bump] [--html]

Writes OUT/rear_axle_table.md and .json (per k: CG and seat peak, RMS, ISO
2631 Wk RMS and VDV of the vertical acceleration, roll and pitch peaks,
peak tyre loads, time lifted off), OUT/rear_axle_accel.png (the seed's
Figure 4), with --html OUT/animation.html (Meshcat: body, axle, links,
wheels, springs, dampers, road) and OUT/k<k>/log.csv + log.json per k;
prints the table and the
DOF count.  Logic: drake_susp.dynamics.rear_axle.
"""

import argparse
import sys

from drake_susp.core.errors import run_reporting_errors


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--k", default="20,30,40,50", help="spring stiffnesses [N/mm]")
    ap.add_argument("--speed-kmh", type=float, default=20.0)
    ap.add_argument("--bump-length-m", type=float, default=0.5)
    ap.add_argument("--bump-height-mm", type=float, default=80.0)
    ap.add_argument("--duration", type=float, default=3.0)
    ap.add_argument("--out", default="rear_axle_bump")
    ap.add_argument("--html", action="store_true",
                    help="also write OUT/animation.html of the first k's bump passage")
    a = ap.parse_args(argv)
    return run_reporting_errors("rear_axle_bump", run, a)


def run(a):
    import json
    from pathlib import Path

    from drake_susp.core.errors import UsageError
    from drake_susp.core.io import staged_outputs
    from drake_susp.core.progress import ProgressBar
    from drake_susp.dynamics.log import WriteSimulationLog
    from drake_susp.dynamics.rear_axle import (CountDegreesOfFreedom, MakeRearAxleDiagram,
                                               RunSpringSweep, spring_sweep_markdown)
    from drake_susp.viz.rig_plots import plot_rear_axle_sweep

    try:
        ks = [float(x) * 1e3 for x in a.k.split(",") if x.strip()]
    except ValueError:
        raise UsageError(f"command line: field '--k': expected numbers in N/mm, got {a.k!r}")
    if not ks or min(ks) <= 0 or not (a.speed_kmh > 0 and a.duration > 0):
        raise UsageError("command line: --k, --speed-kmh and --duration must be > 0")
    road = f"bump:height_mm={a.bump_height_mm!r}:length_m={a.bump_length_m!r}:side=left"
    sweep = RunSpringSweep(ks, road, a.speed_kmh / 3.6, a.duration,
                           progress=ProgressBar("rear axle k sweep"))
    n_v, rank, dof = CountDegreesOfFreedom(MakeRearAxleDiagram())
    out = Path(a.out)
    table = spring_sweep_markdown(sweep)
    paths = [out / "rear_axle_table.md", out / "rear_axle_table.json",
             out / "rear_axle_accel.png"] + ([out / "animation.html"] if a.html else [])
    with staged_outputs(*paths) as tmp:
        tmp[str(paths[0])].write_text(table)
        tmp[str(paths[1])].write_text(json.dumps(
            [{"k_N_per_m": k, **m} for k, _, m in sweep], indent=1) + "\n")
        plot_rear_axle_sweep(sweep).savefig(tmp[str(paths[2])], dpi=110, format="png")
        if a.html:
            from drake_susp.viz.rig_animation import WriteRearAxleAnimationHtml

            k, run_, _ = sweep[0]
            model = MakeRearAxleDiagram(spring_stiffness=k, road=road,
                                        speed_mps=a.speed_kmh / 3.6, duration_s=a.duration)
            WriteRearAxleAnimationHtml(model, run_, tmp[str(paths[3])],
                                       title=f"rear axle, k = {k / 1e3:g} N/mm")
    for k, run_, _ in sweep:
        WriteSimulationLog(run_.log, out / f"k{k / 1e3:g}")
    print(f"rear axle 2S1C, {road} at {a.speed_kmh:g} km/h -> {out}")
    print(f"DOF: {n_v} velocities - constraint rank {rank} = {dof} "
          "(seed: 7, counting the two bars' spins; see docs/rigs.md)")
    print(table)
    return 0


if __name__ == "__main__":
    sys.exit(main())
