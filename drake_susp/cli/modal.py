"""`drake-susp modal` subcommand.

    drake-susp modal MODEL [--report out.md] [--json out.json] [--plot modes.png]
                           [--frf frf.png] [--road-class C] [--speed 20]
    drake-susp modal --compare kunchev_fig1 ... kunchev_fig6 [--report cmp.md]
                           [--json cmp.json]

MODEL is a shipped name (kunchev_fig1 ... kunchev_fig6, quarter_car) or a
parameter file path. Without output options a summary is printed. Output
extensions are checked first (--report .md, --json .json, --plot/--frf .png,
.svg, .pdf, .jpg); all outputs are computed, staged to temporary files and
renamed into place together only if every one was written, so bad input or
an unwritable path leaves no partial output and existing files untouched.
Bad options raise UsageError, bad data files SuspensionDataError (OSError
for paths), which the top-level CLI turns into one line on stderr and exit
status 2 (``main`` here does the same when run on its own).
"""

import json
import sys
from pathlib import Path

from drake_susp.cli.common import ArgumentParser, bounded_float, output_file
from drake_susp.core.errors import UsageError, run_reporting_errors
from drake_susp.core.interrupts import run_interruptible
from drake_susp.core.io import staged_outputs

__all__ = ["add_parser", "add_modal_parser", "run_modal", "main"]


def add_parser(subparsers):
    """Register the ``modal`` subcommand on an argparse subparsers object."""
    p = subparsers.add_parser(
        "modal", help="modal analysis of the Kunchev-Pavlov vehicle models",
        description=__doc__.split("\n\n")[0])
    _add_arguments(p)
    p.set_defaults(func=run_modal)
    return p


add_modal_parser = add_parser


def _add_arguments(p):
    p.add_argument("model", nargs="?", help="shipped model name or parameter file")
    p.add_argument("--compare", nargs="+", metavar="MODEL",
                   help="side-by-side table of several models")
    p.add_argument("--report", type=output_file("markdown"),
                   help="write a Markdown report here")
    p.add_argument("--json", type=output_file("json"), help="write the results as JSON here")
    p.add_argument("--plot", type=output_file("image"),
                   help="write a mode-shape plot (PNG) here")
    p.add_argument("--frf", type=output_file("image"),
                   help="write a road-input transmissibility plot (PNG) here")
    p.add_argument("--road-class", default="C",
                   help="ISO 8608 road class A-H for the RMS ride response (default C)")
    p.add_argument("--speed", type=bounded_float("speed"), default=20.0,
                   help="speed for the ride response [m/s] (default 20)")
    p.add_argument("--no-ride", action="store_true", help="skip the ride response")


def _ride(result, args):
    if args.no_ride:
        return None
    from drake_susp.ride.response import MakeRoadInputModel, ride_rms

    rim = MakeRoadInputModel(result.linear_model)
    return ride_rms(rim, args.road_class, args.speed)


def run_modal(args):
    """Run the subcommand; returns the exit code (0)."""
    from drake_susp.vehicle.modes import ComputeModes
    from drake_susp.vehicle.report import compare_markdown, modal_report_markdown, \
        modal_result_json

    if args.compare and args.model:
        raise UsageError("give MODEL or --compare, not both")
    if not args.compare and not args.model:
        raise UsageError("a MODEL or --compare is required")
    if args.compare:
        if args.plot or args.frf:
            raise UsageError("--plot/--frf: not with --compare")
        results = [ComputeModes(m) for m in args.compare]
        rides = [_ride(r, args) for r in results]
        text = compare_markdown(results, rides)
        payload = None
        if args.json:
            payload = json.dumps({r.scheme: modal_result_json(r, ride)
                                  for r, ride in zip(results, rides)}, indent=1)
        with staged_outputs(args.report, args.json) as tmp:
            if args.report:
                tmp[str(Path(args.report))].write_text(text)
            if payload is not None:
                tmp[str(Path(args.json))].write_text(payload)
        if not args.report:
            sys.stdout.write(text)
        return 0

    result = ComputeModes(args.model)
    ride = _ride(result, args)
    text = modal_report_markdown(result, ride)
    payload = json.dumps(modal_result_json(result, ride), indent=1) if args.json else None
    figs = []
    from drake_susp.viz import modal_plots as plots

    if args.plot:
        figs.append((plots.plot_mode_shapes(result), args.plot))
    if args.frf:
        from drake_susp.ride.response import MakeRoadInputModel

        rim = MakeRoadInputModel(result.linear_model)
        figs.append((plots.plot_transmissibility(rim, f"{result.scheme}: transmissibility",
                                                 speed=args.speed), args.frf))
    with staged_outputs(args.report, args.json, args.plot, args.frf) as tmp:
        if args.report:
            tmp[str(Path(args.report))].write_text(text)
        if payload is not None:
            tmp[str(Path(args.json))].write_text(payload)
        for fig, path in figs:
            plots.save_figure(fig, tmp[str(Path(path))], fmt=Path(path).suffix[1:])
    if not (args.report or args.json or args.plot or args.frf):
        head = text.split("## Matrices")[0]
        sys.stdout.write(head)
    return 0


def main(argv=None):
    """Stand-alone entry point (same error handling as drake_susp.cli.main)."""
    def parse_and_run(argv):
        parser = ArgumentParser(prog="drake-susp modal")
        _add_arguments(parser)
        return run_modal(parser.parse_args(argv))

    return run_interruptible("drake-susp modal", run_reporting_errors, "drake-susp modal",
                             parse_and_run, argv)


if __name__ == "__main__":
    sys.exit(main())


#: Shown under --help.
EXAMPLE = """drake-susp modal kunchev_fig1 --report out/fig1.md --plot out/modes.png --frf out/frf.png
  drake-susp modal --compare kunchev_fig1 kunchev_fig2 kunchev_fig3 --report out/compare.md"""
