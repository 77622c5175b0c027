"""Helpers shared by the subcommand modules: range options and limits."""

import sys

import numpy as np

from drake_susp.core.errors import UsageError

__all__ = ["parse_range", "join_range_options", "MAX_POINTS", "DEFAULT_TRAVEL"]

DEFAULT_TRAVEL = "-80:80:1"
#: Largest number of sweep or motion samples a command accepts.
MAX_POINTS = 1_000_001
#: Options whose value may start with '-' (a negative range start).
RANGE_OPTIONS = ("--travel", "--roll", "--range")


def parse_range(text, what="travel", note=None):
    """'a:b:step' (or 'a:b' with step 1) -> numpy array from a to b inclusive.

    When the step does not divide b - a, the range still closes at b with a
    shorter last step, and ``note(message)`` (default: print to stderr)
    says so."""
    parts = text.split(":")
    try:
        nums = [float(p) for p in parts]
    except ValueError:
        raise UsageError(f"--{what} '{text}': expected start:stop:step numbers") from None
    if not all(np.isfinite(nums)):
        raise UsageError(f"--{what} '{text}': values must be finite numbers")
    if len(nums) == 2:
        nums.append(1.0)
    if len(nums) != 3 or nums[2] <= 0 or nums[1] < nums[0]:
        raise UsageError(f"--{what} '{text}': expected start:stop:step with stop >= start "
                         "and step > 0")
    a, b, h = nums
    span = (b - a) / h
    if not np.isfinite(span) or span > MAX_POINTS:
        raise UsageError(f"--{what} '{text}': more than {MAX_POINTS} points")
    n = int(np.floor(span + 1e-9)) + 1
    if n > MAX_POINTS:
        raise UsageError(f"--{what} '{text}': {n} points is too many")
    values = a + h * np.arange(n)
    if abs(b - values[-1]) <= 1e-9 * h:
        values[-1] = b                              # round-off: end exactly at b
    elif b - values[-1] > 1e-9 * h:
        last = b - values[-1]
        values = np.append(values, b)
        message = (f"note: --{what} {text}: the step does not divide the range; the last "
                   f"step is {last:.6g} so that the range ends at {b:g}")
        (note or (lambda m: print(m, file=sys.stderr)))(message)
    return values


def join_range_options(argv):
    """Let '--travel -80:80:1' through argparse (it would read '-80:80:1'
    as an option) by rewriting it as '--travel=-80:80:1'."""
    out, i = [], 0
    while i < len(argv):
        tok = argv[i]
        if tok in RANGE_OPTIONS and i + 1 < len(argv) and argv[i + 1].startswith("-") \
                and ":" in argv[i + 1]:
            out.append(f"{tok}={argv[i + 1]}")
            i += 2
            continue
        out.append(tok)
        i += 1
    return out
