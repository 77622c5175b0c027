"""Quarter-car rig data: the corner (sprung) mass and the tyre of a
suspension, in a YAML file beside the suspension's hardpoint file.

A rig file names its suspension (a shipped model or a hardpoint YAML path,
relative to the rig file) and gives, in the units it declares (SI only)::

    suspension: five_link
    units: {length: m, mass: kg, stiffness: N/m, damping: N*s/m}
    corner_mass: 400.0          # sprung mass carried by this corner [kg]
    tyre: {radial_stiffness: 250000.0, radial_damping: 100.0}

The tyre's unloaded radius is not a datum: it is the suspension file's
loaded radius plus the static deflection under the corner load, so the
design pose is the loaded pose.  Shipped rig files live in
``drake_susp/data/rigs/<suspension>.yaml``.
"""

from dataclasses import dataclass
from importlib import resources
from pathlib import Path


from drake_susp.core.errors import SuspensionDataError
from drake_susp.core.yamlio import read_yaml

__all__ = ["RigSpec", "load_rig", "shipped_rigs"]

_KEYS = {"suspension", "units", "corner_mass", "tyre"}
_TYRE_KEYS = {"radial_stiffness", "radial_damping"}
_UNITS = {"length": "m", "mass": "kg", "stiffness": "N/m", "damping": "N*s/m"}


@dataclass(frozen=True)
class RigSpec:
    """A loaded rig file: ``suspension`` (shipped name or resolved path),
    ``corner_mass`` [kg], ``tyre_stiffness`` [N/m], ``tyre_damping``
    [N*s/m], ``source_file``."""
    suspension: str
    corner_mass: float
    tyre_stiffness: float
    tyre_damping: float
    source_file: str


def _rig_dir():
    return resources.files("drake_susp") / "data" / "rigs"


def shipped_rigs():
    """Names of the suspensions with a shipped rig file."""
    return sorted(p.name[:-5] for p in _rig_dir().iterdir() if p.name.endswith(".yaml"))


def load_rig(model):
    """Load a rig file (path) or the shipped rig of suspension ``model``."""
    path = Path(str(model))
    if path.suffix not in (".yaml", ".yml"):
        candidate = _rig_dir() / f"{model}.yaml"
        if not candidate.is_file():
            raise SuspensionDataError(model, "rig", "no shipped quarter-car rig file; "
                                      f"shipped: {', '.join(shipped_rigs())}; or pass a rig "
                                      "YAML (suspension, units, corner_mass, tyre)")
        path = Path(str(candidate))
    raw = read_yaml(path)          # the one safe reader: mapping or a named error
    for key in raw:
        if key not in _KEYS:
            raise SuspensionDataError(path, key, f"unknown key; expected one of {sorted(_KEYS)}")
    for key in _KEYS:
        if key not in raw:
            raise SuspensionDataError(path, key, "missing")
    units = raw["units"]
    if not isinstance(units, dict) or dict(units) != _UNITS:
        raise SuspensionDataError(path, "units", f"rig files are SI: expected {_UNITS}")
    tyre = raw["tyre"]
    if not isinstance(tyre, dict) or set(tyre) != _TYRE_KEYS:
        raise SuspensionDataError(path, "tyre", f"expected the keys {sorted(_TYRE_KEYS)}")

    def positive(value, field, allow_zero=False):
        try:
            x = float(value)
        except (TypeError, ValueError):
            raise SuspensionDataError(path, field, f"expected a number, got {value!r}") from None
        if not (x >= 0 if allow_zero else x > 0) or x != x or x == float("inf"):
            raise SuspensionDataError(path, field, f"must be {'>= 0' if allow_zero else '> 0'}"
                                      f" and finite, got {value!r}")
        return x

    suspension = raw["suspension"]
    if not isinstance(suspension, str) or not suspension:
        raise SuspensionDataError(path, "suspension", "expected a model name or a file")
    local = path.parent / suspension
    if Path(suspension).suffix in (".yaml", ".yml"):
        suspension = str(local if not Path(suspension).is_absolute() else Path(suspension))
    return RigSpec(suspension, positive(raw["corner_mass"], "corner_mass"),
                   positive(tyre["radial_stiffness"], "tyre.radial_stiffness"),
                   positive(tyre["radial_damping"], "tyre.radial_damping", allow_zero=True),
                   str(path))
