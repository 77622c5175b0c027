"""Quarter-car rig data, read from the suspension file itself.

A corner's static load and its tyre are suspension data, used by the K&C
analysis (ride rate), the load cases, the compliance rig and the dynamic
rig alike, so they are given once, in the suspension's hardpoint file:

- ``load_cases.corner_mass`` [kg]: the **total static corner load** at the
  contact patch (sprung share plus the corner's own linkage, wheel and
  carrier);
- ``vehicle.tyre_vertical_stiffness`` [N/(length unit)] and
  ``vehicle.tyre_vertical_damping`` [N*s/(length unit)]: the tyre's radial
  rate and damping.

The quarter-car rig derives its sprung mass as the corner load minus the
mass of the model's linkage bodies (everything but the chassis), so the
static tyre load of the rig is exactly ``corner_mass * g``.  There are no
separate rig files; a programmatic override (Fallah's stiff wheel pad, a
payload step) replaces fields of the :class:`RigSpec`.
"""

from dataclasses import dataclass

from drake_susp.core.errors import SuspensionDataError
from drake_susp.core.yamlio import read_yaml
from drake_susp.suspension.loader import load_suspension, resolve_model_path

__all__ = ["RigSpec", "load_rig", "load_rig_suspension", "rig_spec_of"]


@dataclass(frozen=True)
class RigSpec:
    """Rig data of a suspension: ``suspension`` (shipped name or path),
    ``corner_mass`` [kg] the total static corner load at the contact patch,
    ``tyre_stiffness`` [N/m], ``tyre_damping`` [N*s/m], ``source_file``
    (the suspension file the values come from)."""
    suspension: str
    corner_mass: float
    tyre_stiffness: float
    tyre_damping: float
    source_file: str


def rig_spec_of(spec, suspension=None):
    """The :class:`RigSpec` of a loaded SuspensionSpec ``spec``: its
    ``load_cases.corner_mass`` and ``vehicle`` tyre.  Raises
    SuspensionDataError naming the file and the missing field."""
    src = spec.source_file
    lc = spec.extra.get("load_cases")
    if not lc or "corner_mass_kg" not in lc:
        raise SuspensionDataError(src, "load_cases.corner_mass", "missing: the quarter-car rig "
                                  "needs the static corner load [kg] at the contact patch")
    vehicle = spec.extra.get("vehicle")
    for key in ("tyre_vertical_stiffness", "tyre_vertical_damping"):
        if vehicle is None or getattr(vehicle, key) is None:
            raise SuspensionDataError(src, f"vehicle.{key}", "missing: the quarter-car rig "
                                      "needs the tyre's radial stiffness and damping")
    return RigSpec(suspension or spec.name, float(lc["corner_mass_kg"]),
                   float(vehicle.tyre_vertical_stiffness), float(vehicle.tyre_vertical_damping),
                   str(src))


def load_rig_suspension(model):
    """The SuspensionSpec of ``model`` (shipped name or hardpoint YAML path)
    for a rig; a file in the former rig-file form (``suspension:`` and no
    hardpoints) gets one message saying where its values now go."""
    path = resolve_model_path(model)
    raw = read_yaml(path)          # the one safe reader: a mapping or a named error
    if isinstance(raw, dict) and "suspension" in raw and "hardpoints" not in raw:
        raise SuspensionDataError(path, "suspension", "separate rig files are no longer read: "
                                  "give the corner load as load_cases.corner_mass and the tyre "
                                  "as vehicle.tyre_vertical_stiffness/_damping in the "
                                  "suspension file, and pass that file")
    return load_suspension(model)


def load_rig(model):
    """Rig data of ``model`` (a shipped suspension name or a hardpoint YAML
    path), from its suspension file."""
    return rig_spec_of(load_rig_suspension(model), suspension=str(model))
