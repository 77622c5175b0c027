"""The ``drake-susp`` command line: builds the parser from the subcommand
modules and dispatches.

Exit status 0 on success, 2 on bad input (one message on stderr, no
traceback, no partial output file); 130, 143 or 129 after SIGINT, SIGTERM
or SIGHUP (one line ``interrupted``, staged outputs removed).  Each
subcommand lives in its own module ``drake_susp.cli.<name>`` with ``add_parser(subparsers)``; the module imports
only what building its parser needs, and its ``run(args)`` imports the
analysis, so one subcommand never pays for another's imports.
"""

import argparse
import importlib
import logging
import sys

from drake_susp.cli.common import ArgumentParser, join_range_options, parse_range
from drake_susp.core.errors import run_reporting_errors
from drake_susp.core.interrupts import run_interruptible

__all__ = ["main", "parse_range", "SUBCOMMANDS"]

#: Subcommand modules, in help order.  A new analysis adds its name here.
SUBCOMMANDS = ("kinematics", "describe", "motion", "modal", "compliance", "import_chrono",
               "ride", "simulate", "loads", "sensitivity", "optimise", "doe")


def _parser():
    p = ArgumentParser(prog="drake-susp",
                       description="Suspension kinematics and modal analysis on Drake.")
    sub = p.add_subparsers(dest="command", required=True)
    for name in SUBCOMMANDS:
        module = importlib.import_module(f"drake_susp.cli.{name}")
        cmd = module.add_parser(sub)
        cmd.formatter_class = argparse.RawDescriptionHelpFormatter
        cmd.epilog = f"example:\n  {module.EXAMPLE}"
    return p


def main(argv=None):
    """Entry point; returns the exit status."""
    logging.getLogger("drake").setLevel(logging.WARNING)   # quiet Meshcat's banner
    argv = sys.argv[1:] if argv is None else list(argv)
    return run_interruptible("drake-susp", run_reporting_errors, "drake-susp", _parse_and_run,
                             argv)


def _parse_and_run(argv):
    args = _parser().parse_args(join_range_options(argv))
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
