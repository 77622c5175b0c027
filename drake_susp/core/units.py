"""Unit and axis conversion of data files to SI in ISO 8855 axes.

ISO 8855 vehicle axes: x forward, y left, z up.  A data file declares its
length unit and the ISO direction of each of its own axes; the loader
converts every point, direction and inertia tensor exactly once.
"""

import numpy as np

__all__ = [
    "LENGTH_UNITS",
    "INERTIA_UNITS",
    "axes_matrix",
]

#: metres per length unit
LENGTH_UNITS = {"m": 1.0, "mm": 1e-3}

#: kg*m^2 per inertia unit
INERTIA_UNITS = {"kg*m^2": 1.0, "kg*mm^2": 1e-6, "g*cm^2": 1e-7, "g*mm^2": 1e-9}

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
    for col, key in enumerate("xyz"):
        word = axes.get(key)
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
    if not np.allclose(np.abs(T).sum(axis=0), 1) or not np.allclose(np.abs(T).sum(axis=1), 1):
        raise ValueError(f"axes {axes} do not span x, y and z once each")
    return T
