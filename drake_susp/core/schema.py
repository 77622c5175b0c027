"""Small declarative checks of data-file values, shared by both loaders.

Each loader declares, per field, what it expects (a mapping with these
keys, a list of n numbers of a quantity, one of these words); the
:class:`Checker` methods below test the raw YAML value against that and
raise one :class:`SuspensionDataError` naming the file, the field and the
reason (``file: field 'units.length': expected a string such as 'mm', got a
list``).  Numbers must be finite, not booleans, and within the physical range
of their quantity (:data:`drake_susp.core.units.QUANTITY_LIMITS`); an integer
too large for a float is refused by name.

Why not pydantic: it is not a dependency (and not installed here); the
checks must name the field in the file's own path syntax and the unit, and
a model per file shape would double the field tables the loaders already
keep; the few methods here do it with no import cost.
"""

import math

from drake_susp.core.errors import SuspensionDataError
from drake_susp.core.units import QUANTITY_LIMITS

__all__ = ["Checker", "describe_value"]

#: Largest integer accepted as a number (a float holds it exactly).
MAX_INTEGER = 2 ** 53


def describe_value(value, limit=40):
    """A short description of a raw value for messages: its kind and, for
    scalars, the value (shortened)."""
    if value is None:
        return "nothing (null)"
    if isinstance(value, bool):
        return f"{str(value).lower()} (a boolean)"
    if isinstance(value, dict):
        return f"a mapping ({len(value)} keys)"
    if isinstance(value, (list, tuple)):
        return f"a list ({len(value)} items)"
    if isinstance(value, int) and abs(value) > MAX_INTEGER:
        return f"an integer of {len(str(abs(value)))} digits"
    text = repr(value)
    if len(text) > limit:
        text = text[:limit] + "..."
    return f"{text} (a {type(value).__name__})" if isinstance(value, str) else text


def _join(where, key):
    return f"{where}.{key}" if where else str(key)


class Checker:
    """Typed access to one file's raw values; every failure names the file."""

    def __init__(self, source):
        self.source = source

    def fail(self, field, reason):
        raise SuspensionDataError(self.source, field, reason)

    # -- containers ------------------------------------------------------
    def mapping(self, value, where, allowed=None, required=(), example=None):
        """``value`` must be a mapping with keys from ``allowed`` (None: any
        string keys) and every key in ``required``."""
        if not isinstance(value, dict):
            hint = f" such as {example}" if example else ""
            self.fail(where or "document", f"expected a mapping{hint}, "
                      f"got {describe_value(value)}")
        for key in value:
            if not isinstance(key, str):
                self.fail(_join(where, key), f"expected a name as key, got {describe_value(key)}")
            if allowed is not None and key not in allowed:
                self.fail(_join(where, key), f"unknown key; expected one of {sorted(allowed)}")
        for key in required:
            if value.get(key) is None:
                self.fail(_join(where, key), "missing")
        return value

    def sequence(self, value, where, length=None, nonempty=False, what="items"):
        if not isinstance(value, list):
            self.fail(where, f"expected a list of {what}, got {describe_value(value)}")
        if length is not None and len(value) != length:
            self.fail(where, f"expected a list of {length} {what}, got {len(value)}")
        if nonempty and not value:
            self.fail(where, f"expected a non-empty list of {what}")
        return value

    def require(self, mapping, key, where):
        if key not in mapping or mapping[key] is None:
            self.fail(_join(where, key), "missing")
        return mapping[key]

    # -- scalars ---------------------------------------------------------
    def text(self, value, where, choices=None, example=None):
        """A non-empty string; with ``choices``, one of them."""
        if not isinstance(value, str) or not value:
            hint = f" such as {example!r}" if example else ""
            if choices and not example:
                hint = f", one of {sorted(choices)}"
            self.fail(where, f"expected a string{hint}, got {describe_value(value)}")
        if choices is not None and value not in choices:
            self.fail(where, f"'{value}' is not one of {sorted(choices)}")
        return value

    def flag(self, value, where):
        if not isinstance(value, bool):
            self.fail(where, f"expected true or false, got {describe_value(value)}")
        return value

    def number(self, value, where, quantity="factor", scale=1.0, positive=False,
               nonnegative=False, unit_text=""):
        """A finite number; ``value * scale`` (SI) must lie in the range of
        ``quantity``.  Returns the SI value as a float."""
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.fail(where, f"expected a number, got {describe_value(value)}")
        if isinstance(value, int) and abs(value) > MAX_INTEGER:
            self.fail(where, f"integer of {len(str(abs(value)))} digits is too large")
        if not math.isfinite(value):
            self.fail(where, f"expected a finite number, got {value}")
        x = float(value) * scale
        if positive and not x > 0:
            self.fail(where, f"must be positive, got {value}")
        if nonnegative and x < 0:
            self.fail(where, f"must not be negative, got {value}")
        limit = QUANTITY_LIMITS[quantity]
        if not abs(x) <= limit:
            self.fail(where, f"{value}{' ' + unit_text if unit_text else ''} is outside the "
                      f"physical range of a {quantity.replace('_', ' ')} (magnitude at most "
                      f"{limit:g} in SI)")
        return x

    def numbers(self, value, where, n, quantity="factor", scale=1.0):
        """A list of ``n`` numbers (SI floats)."""
        self.sequence(value, where, length=n, what="numbers")
        limit = QUANTITY_LIMITS[quantity]
        out = []
        for v in value:     # the common case; anything odd gets number()'s message
            kind = type(v)
            if (kind is float or (kind is int and -MAX_INTEGER <= v <= MAX_INTEGER)) \
                    and abs(v * scale) <= limit:
                out.append(float(v) * scale)
            else:
                return [self.number(v, f"{where}[{i}]", quantity, scale)
                        for i, v in enumerate(value)]
        return out
