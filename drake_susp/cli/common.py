"""Helpers shared by the subcommand modules: a parser whose errors are one
line, typed option values checked where they are parsed (finite, inside a
named physical envelope; output paths with the right suffix), range
options and limits."""

import argparse
import math
import re
import sys

import numpy as np

from drake_susp.core.errors import UsageError
from drake_susp.core.io import OUTPUT_SUFFIXES, check_suffix

__all__ = ["parse_range", "join_range_options", "MAX_POINTS", "DEFAULT_TRAVEL",
           "ArgumentParser", "bounded_float", "bounded_int", "range_option", "output_file",
           "output_dir", "check_envelope", "ENVELOPE", "MAX_SIMULATED_S", "MAX_STEPS", "check_simulation_size"]

DEFAULT_TRAVEL = "-80:80:1"
#: Largest number of sweep or motion samples a command accepts.
MAX_POINTS = 1_000_001
#: Options whose value may start with '-' (a negative range start).
RANGE_OPTIONS = ("--travel", "--roll", "--range")
#: Longest simulated time [s] and most integrator steps a command starts
#: (every step is logged: 1e7 steps of ~20 doubles is ~1.6 GB of log).
MAX_SIMULATED_S = 1e5
MAX_STEPS = 1e7

#: Physical envelope of each command-line number: (low, high, unit, why).
#: Beyond these a road-vehicle suspension model means nothing (and the
#: numerics overflow); inside them the analyses report their own limits
#: (reach of a linkage, divergence of a simulation) by name.
ENVELOPE = {
    "travel": (-500.0, 500.0, "mm", "wheel or rack travel beyond any road suspension's stroke"),
    "heave": (-500.0, 500.0, "mm", "axle heave beyond any road suspension's stroke"),
    "roll": (-30.0, 30.0, "deg", "rigid-axle roll past any bump stop"),
    "amplitude": (-500.0, 500.0, "mm", "travel amplitude beyond any suspension's stroke"),
    "omega": (0.0, 1000.0, "rad/s", "wheel motion above 160 Hz, beyond wheel hop"),
    "duration": (1e-6, MAX_SIMULATED_S, "s", "a positive time, at most the simulation bound"),
    "dt": (1e-6, 10.0, "s", "a positive sample interval"),
    "speed": (0.1, 100.0, "m/s", "road-vehicle speed, 0.36 to 360 km/h"),
    "ride_speed": (0.1, 100.0, "m/s", "road-vehicle speed, 0.36 to 360 km/h, or 0 to stand"),
    "rate": (1.0, 1e5, "Hz", "a logging rate that resolves the ride and stays storable"),
    "fade": (0.0, 1e4, "m", "a fade-in distance on a road"),
    "force": (-1e5, 1e5, "N or N*m", "a wheel load beyond ten tonnes"),
    "radius": (50.0, 1500.0, "mm", "a road-vehicle tyre's loaded radius"),
}


class ArgumentParser(argparse.ArgumentParser):
    """argparse parser whose errors raise :class:`UsageError` (one line,
    exit 2 through :func:`drake_susp.core.errors.run_reporting_errors`)
    instead of printing the usage and exiting."""

    def _get_values(self, action, arg_strings):
        # argparse drops a lone '--' ('--dt=--') and would hand the option an
        # empty list instead of a value
        if action.option_strings and action.nargs is None and arg_strings == ["--"]:
            raise argparse.ArgumentError(action, "'--' is not a value")
        return super()._get_values(action, arg_strings)

    def error(self, message):
        # "argument --speed: '1e308' m/s is ..." -> "--speed '1e308' m/s is ..."
        message = re.sub(r"^argument ([^:]+): ", r"\1 ", " ".join(message.split()))
        raise UsageError(message)


def _number(text, kind=float):
    if not str(text).strip():
        raise argparse.ArgumentTypeError("'': empty value; expected a number")
    try:
        return kind(text)
    except (ValueError, OverflowError):
        raise argparse.ArgumentTypeError(
            f"{text!r} is not {'an integer' if kind is int else 'a number'}") from None


def _check_envelope(value, name, text):
    lo, hi, unit, why = ENVELOPE[name]
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"{text!r}: must be a finite number [{unit}]")
    if not lo <= value <= hi:
        raise argparse.ArgumentTypeError(
            f"{text!r} {unit} is outside the envelope [{lo:g}, {hi:g}] {unit} ({why})")


def check_envelope(value, name, what):
    """Raise :class:`UsageError` ``what: ...`` unless ``value`` is finite and
    inside ``ENVELOPE[name]`` (for numbers parsed inside a spec string)."""
    try:
        _check_envelope(float(value), name, str(value))
    except argparse.ArgumentTypeError as exc:
        raise UsageError(f"{what} {exc}") from None


def bounded_float(name, allow_zero=False):
    """argparse ``type=`` for a finite float inside ``ENVELOPE[name]`` (or
    exactly 0 with ``allow_zero``)."""
    def parse(text):
        value = _number(text)
        if not (allow_zero and value == 0.0):
            _check_envelope(value, name, text)
        return value

    parse.__name__ = name
    return parse


def bounded_int(low, high, what):
    """argparse ``type=`` for an integer in [low, high]."""
    def parse(text):
        value = _number(text, int)
        if not low <= value <= high:
            raise argparse.ArgumentTypeError(f"{value} is outside [{low}, {high}] ({what})")
        return value

    parse.__name__ = what
    return parse


def _range_values(text, what="range", note=None):
    """'a:b:step' (or 'a:b' with step 1) -> numpy array from a to b
    inclusive; raises ValueError with the reason.

    When the step does not divide b - a, the range still closes at b with a
    shorter last step, and ``note(message)`` (default: print to stderr)
    says so."""
    parts = str(text).split(":")
    try:
        nums = [float(p) for p in parts]
    except ValueError:
        raise ValueError("expected start:stop:step numbers") from None
    if not all(np.isfinite(nums)):
        raise ValueError("values must be finite numbers")
    if len(nums) == 2:
        nums.append(1.0)
    if len(nums) != 3 or nums[2] <= 0 or nums[1] < nums[0]:
        raise ValueError("expected start:stop:step with stop >= start and step > 0")
    a, b, h = nums
    span = (b - a) / h
    if not np.isfinite(span) or span > MAX_POINTS:
        raise ValueError(f"more than {MAX_POINTS} points")
    n = int(np.floor(span + 1e-9)) + 1
    if n > MAX_POINTS:
        raise ValueError(f"{n} points is too many (at most {MAX_POINTS})")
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


def parse_range(text, what="travel", note=None):
    """'a:b:step' (or 'a:b' with step 1) -> numpy array from a to b inclusive
    (see :func:`_range_values`); a bad range is a :class:`UsageError`."""
    try:
        return _range_values(text, what, note)
    except ValueError as exc:
        raise UsageError(f"--{what} '{text}': {exc}") from None


def range_option(name):
    """argparse ``type=`` for a start:stop:step range inside ``ENVELOPE[name]``
    (values in the option's unit)."""
    def parse(text):
        if not text.strip():
            raise argparse.ArgumentTypeError("'': empty value; expected start:stop:step")
        try:
            values = _range_values(text, name)
        except ValueError as exc:
            raise argparse.ArgumentTypeError(f"'{text}': {exc}") from None
        for end in (values[0], values[-1]):
            _check_envelope(float(end), name, text)
        return values

    parse.__name__ = name
    return parse


def output_file(fmt):
    """argparse ``type=`` for an output path of format ``fmt`` (a key of
    :data:`drake_susp.core.io.OUTPUT_SUFFIXES`): not empty, with a
    matching suffix (:func:`drake_susp.core.io.check_suffix`)."""
    def parse(text):
        try:
            check_suffix(text, fmt, "")
        except UsageError as exc:
            raise argparse.ArgumentTypeError(str(exc).strip()) from None
        return text

    parse.__name__ = f"{fmt} file"
    return parse


def check_simulation_size(duration_s, steps, what, max_steps=MAX_STEPS):
    """Refuse a simulation longer than :data:`MAX_SIMULATED_S` or with more
    than ``max_steps`` (estimated) steps, before it starts."""
    if duration_s > MAX_SIMULATED_S:
        raise UsageError(f"{what}: {duration_s:g} s simulated is more than the bound "
                         f"{MAX_SIMULATED_S:g} s")
    if steps > max_steps:
        raise UsageError(f"{what}: about {steps:.3g} steps is more than the bound "
                         f"{max_steps:g} steps; shorten --duration")


def output_dir(text):
    """argparse ``type=`` for an output folder: not empty, and not named like
    a file of one of the output formats (``--out r.png``)."""
    if not text.strip():
        raise argparse.ArgumentTypeError("'': empty path; expected a folder")
    for fmt, endings in OUTPUT_SUFFIXES.items():
        if text.lower().endswith(endings):
            raise argparse.ArgumentTypeError(f"{text}: expected a folder, not a {fmt} file "
                                             "name (the outputs are written inside it)")
    return text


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
