"""One unit vocabulary for every data file, and axis conversion to ISO 8855.

Units are looked up, never parsed: each accepted spelling is declared below
with its factor to SI and its quantity (Cantera style: derived units such as
``N/mm`` or ``N*s/mm`` are listed explicitly, so a typo is an error rather
than a silently different unit).  Suspension and vehicle files use the same
table; :func:`to_si` converts one value.

ISO 8855 vehicle axes: x forward, y left, z up.  A data file declares its
length unit and the ISO direction of each of its own axes; the loader
converts every point, direction and inertia tensor exactly once.
"""

import numpy as np

__all__ = [
    "UNITS",
    "QUANTITY_LIMITS",
    "LENGTH_UNITS",
    "INERTIA_UNITS",
    "units_of",
    "to_si",
    "derived_unit",
    "axes_matrix",
]

#: unit spelling -> (factor to SI, quantity)
UNITS = {
    # length
    "m": (1.0, "length"), "mm": (1e-3, "length"), "cm": (1e-2, "length"),
    # mass
    "kg": (1.0, "mass"), "g": (1e-3, "mass"),
    # inertia
    "kg*m^2": (1.0, "inertia"), "kg*mm^2": (1e-6, "inertia"),
    "g*cm^2": (1e-7, "inertia"), "g*mm^2": (1e-9, "inertia"),
    # translational stiffness
    "N/m": (1.0, "stiffness"), "N/mm": (1e3, "stiffness"), "N/cm": (1e2, "stiffness"),
    # translational damping
    "N*s/m": (1.0, "damping"), "N*s/mm": (1e3, "damping"), "N*s/cm": (1e2, "damping"),
    # rotational stiffness
    "N*m/rad": (1.0, "torsional_stiffness"), "N*mm/rad": (1e-3, "torsional_stiffness"),
    "N*cm/rad": (1e-2, "torsional_stiffness"),
    # rotational damping
    "N*m*s/rad": (1.0, "torsional_damping"), "N*mm*s/rad": (1e-3, "torsional_damping"),
    # others used by the vehicle files
    "m/s^2": (1.0, "acceleration"), "mm/s^2": (1e-3, "acceleration"),
    "N": (1.0, "force"),
    "rad": (1.0, "angle"), "deg": (np.pi / 180.0, "angle"),
}

#: quantity -> largest accepted magnitude in SI.  Wide physical envelopes
#: of a road vehicle: they catch a wrong exponent (a mass of 1e30 kg) and
#: values that overflow downstream, not unusual designs.  Signs are the
#: loaders' business (masses positive, stiffnesses not negative, ...).
QUANTITY_LIMITS = {
    "length": 100.0,                # m; coordinates and lengths
    "mass": 1.0e6,                  # kg
    "inertia": 1.0e7,               # kg*m^2 (tensor components)
    "stiffness": 1.0e15,            # N/m (a "rigid" bushing direction is a large stiffness)
    "damping": 1.0e9,               # N*s/m
    "torsional_stiffness": 1.0e15,  # N*m/rad
    "torsional_damping": 1.0e9,     # N*m*s/rad
    "acceleration": 1.0e3,          # m/s^2 (gravity)
    "force": 1.0e8,                 # N
    "angle": 2 * np.pi,             # rad
    "factor": 1.0e12,               # dimensionless or unclassified (directions, counts)
}

#: derived-unit name for each quantity, as a function of the file's length unit
_DERIVED = {
    "stiffness": "N/{L}", "damping": "N*s/{L}", "torsional_stiffness": "N*{L}/rad",
    "inertia": "kg*{L}^2",
}


def units_of(quantity):
    """Accepted spellings of ``quantity`` (e.g. 'stiffness' -> N/m, N/mm, ...)."""
    return sorted(u for u, (_, q) in UNITS.items() if q == quantity)


#: metres per length unit
LENGTH_UNITS = {u: UNITS[u][0] for u in units_of("length")}

#: kg*m^2 per inertia unit
INERTIA_UNITS = {u: UNITS[u][0] for u in units_of("inertia")}


def derived_unit(quantity, length_unit):
    """The unit of ``quantity`` implied by a file's length unit, e.g.
    ('stiffness', 'mm') -> 'N/mm'.  Raises KeyError if not declared."""
    unit = _DERIVED[quantity].format(L=length_unit)
    if unit not in UNITS:
        raise KeyError(unit)
    return unit


def to_si(value, unit, quantity):
    """``value`` in ``unit`` -> SI.  Raises ValueError naming the accepted
    units when ``unit`` is not a declared unit of ``quantity``."""
    entry = UNITS.get(unit) if isinstance(unit, str) else None
    if entry is None or entry[1] != quantity:
        raise ValueError(f"expected a {quantity.replace('_', ' ')} unit such as "
                         f"{', '.join(units_of(quantity))}, got {unit!r}")
    return value * entry[0]


_DIRECTIONS = {
    "forward": (0, 1.0), "rearward": (0, -1.0),
    "left": (1, 1.0), "right": (1, -1.0),
    "up": (2, 1.0), "down": (2, -1.0),
}


def axes_matrix(axes, side):
    """Return the 3x3 matrix T with p_ISO = T @ p_source.

    ``axes`` maps 'x', 'y', 'z' of the source file to one of forward,
    rearward, left, right, up, down, outboard, inboard.  ``side`` ('left' or
    'right') resolves outboard/inboard.  Raises ValueError with the reason
    when the mapping is not a signed permutation.  A reflection (det -1) is
    accepted: some papers use left-handed axes."""
    T = np.zeros((3, 3))
    rows = set()
    for col, key in enumerate("xyz"):
        word = axes.get(key)
        if not isinstance(word, str):
            raise ValueError(f"axis '{key}': expected a direction such as 'forward', "
                             f"got {_kind(word)}")
        if word in ("outboard", "inboard"):
            if side not in ("left", "right"):
                raise ValueError(f"axis '{key}: {word}' needs side: left or right")
            outboard_is_left = side == "left"
            word = "left" if (word == "outboard") == outboard_is_left else "right"
        if word not in _DIRECTIONS:
            raise ValueError(f"axis '{key}' is '{word}'; expected one of "
                             f"{sorted(_DIRECTIONS) + ['outboard', 'inboard']}")
        row, sign = _DIRECTIONS[word]
        T[row, col] = sign
        rows.add(row)
    if len(rows) != 3:      # one entry per column: a signed permutation iff the rows differ
        raise ValueError(f"axes {axes} do not span x, y and z once each")
    return T


def _kind(value):
    from drake_susp.core.schema import describe_value
    return describe_value(value)
