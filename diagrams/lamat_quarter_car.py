"""Lamat's five-link quarter car on his bumpy, flat and sine roads.

    python diagrams/lamat_quarter_car.py [--speed 10] [--duration 4]
        [--models five_link,five_link_lamat_variant,macpherson_405] [--out lamat_out]

The flat road releases the corner 30 mm above its design height.  Writes
OUT/lamat_table.md and .json (settling time of the shock force, peak shock
force, peak bounce, peak wheel travel per road and model) and
OUT/lamat_<road>.png (shock force, body bounce, wheel travel against time,
all models), and prints the table.  Logic: drake_susp.dynamics.rig_studies.
"""

import argparse
import sys

from drake_susp.core.errors import run_reporting_errors


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--speed", type=float, default=10.0, help="vehicle speed [m/s]")
    ap.add_argument("--duration", type=float, default=4.0, help="simulated time [s]")
    ap.add_argument("--models", default="five_link,five_link_lamat_variant,macpherson_405")
    ap.add_argument("--roads", default="bumpy,flat,sine")
    ap.add_argument("--out", default="lamat_out", help="output folder")
    a = ap.parse_args(argv)
    return run_reporting_errors("lamat_quarter_car", run, a)


def run(a):
    import json
    from pathlib import Path

    from drake_susp.core.errors import UsageError
    from drake_susp.core.io import staged_outputs
    from drake_susp.core.progress import ProgressBar
    from drake_susp.dynamics.rig_studies import (RunLamatStudy, lamat_table_json,
                                                 lamat_table_markdown)
    from drake_susp.viz.rig_plots import plot_lamat_road

    if not (a.speed >= 0 and a.duration > 0):
        raise UsageError(f"command line: --speed must be >= 0 and --duration > 0, got "
                         f"{a.speed}, {a.duration}")
    models = [m for m in a.models.split(",") if m]
    roads = [r for r in a.roads.split(",") if r]
    cases = RunLamatStudy(models, roads, a.speed, a.duration,
                          progress=ProgressBar("lamat quarter car"))
    out = Path(a.out)
    table = lamat_table_markdown(cases)
    paths = [out / "lamat_table.md", out / "lamat_table.json"] + \
        [out / f"lamat_{road}.png" for road in roads]
    with staged_outputs(*paths) as tmp:
        tmp[str(paths[0])].write_text(table)
        tmp[str(paths[1])].write_text(json.dumps(lamat_table_json(cases), indent=1) + "\n")
        for road, path in zip(roads, paths[2:]):
            plot_lamat_road(cases, road).savefig(tmp[str(path)], dpi=110, format="png")
    print(f"Lamat quarter car at {a.speed:g} m/s -> {out}")
    print(table)
    return 0


if __name__ == "__main__":
    sys.exit(main())
