"""Fallah's MacPherson (Peugeot 405) with the chassis fixed and the wheel
driven by z_r = A sin(omega t).

    python diagrams/macpherson_sine.py [--omega 5] [--amplitude-mm 80]
        [--periods 2] [--out macpherson_sine]

The seed's text is garbled between omega = 5 and 1/5 rad/s, so omega is a
parameter (default 5 rad/s).  Writes OUT/fallah.csv (time series: spring,
damper and road forces, resisting torque at C0, camber, toe, caster, KPI,
track change), OUT/fallah_peaks.json and OUT/fallah.png; prints the peak
forces.  Logic: drake_susp.dynamics.rig_studies.
"""

import argparse
import sys

from drake_susp.core.errors import run_reporting_errors


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--omega", type=float, default=5.0, help="omega [rad/s] (default 5)")
    ap.add_argument("--amplitude-mm", type=float, default=80.0, help="A [mm] (default 80)")
    ap.add_argument("--periods", type=float, default=2.0, help="periods simulated")
    ap.add_argument("--out", default="macpherson_sine", help="output folder")
    a = ap.parse_args(argv)
    return run_reporting_errors("macpherson_sine", run, a)


def run(a):
    import json
    from pathlib import Path

    from drake_susp.core.errors import UsageError
    from drake_susp.core.io import staged_outputs
    from drake_susp.core.tables import write_columns_csv
    from drake_susp.dynamics.rig_studies import RunFallahStudy
    from drake_susp.viz.rig_plots import plot_fallah

    if not (a.omega > 0 and a.amplitude_mm > 0 and a.periods > 0):
        raise UsageError("command line: --omega, --amplitude-mm and --periods must be > 0")
    r = RunFallahStudy(omega_rad_s=a.omega, amplitude_m=a.amplitude_mm * 1e-3,
                       periods=a.periods)
    out = Path(a.out)
    paths = [out / "fallah.csv", out / "fallah_peaks.json", out / "fallah.png"]
    with staged_outputs(*paths) as tmp:
        write_columns_csv(r.columns, tmp[str(paths[0])])
        tmp[str(paths[1])].write_text(json.dumps(r.peaks, indent=1) + "\n")
        plot_fallah(r).savefig(tmp[str(paths[2])], dpi=110, format="png")
    print(f"Fallah MacPherson, z_r = {a.amplitude_mm:g} mm sin({a.omega:g} t) -> {out}")
    for k, v in r.peaks.items():
        print(f"  peak {k:24s} {v:.6g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
