"""Ride simulation on an ISO 8608 road (a thin wrapper of `drake-susp ride`).

    python diagrams/ride_response.py [VEHICLE] [--class C] [--speed 20]
        [--duration 5] [--seed 0] [--model linear|full] [--out ride_out]

VEHICLE: shipped name (default kunchev_fig1) or parameter file. Writes
OUT/log.csv (1 kHz, accelerations, travel, tyre loads, road), log.json,
summary.json (ISO 2631-1 metrics) and ride.png. Logic:
drake_susp.dynamics.vehicle_ride; options as `drake-susp ride --help`.
"""

import sys

from drake_susp.cli.main import main as cli_main


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0].startswith("-"):
        if argv[:1] in (["-h"], ["--help"]):
            print(__doc__)
            return 0
        argv = ["kunchev_fig1"] + argv
    if not any(a == "--out" or a.startswith("--out=") for a in argv):
        argv += ["--out", "ride_out"]
    return cli_main(["ride"] + argv)


if __name__ == "__main__":
    sys.exit(main())
