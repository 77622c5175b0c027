"""Spring preload for prescribed-motion loads, consistent with the static
load cases: the springs that support the corner (``load_cases.support``)
get the free length at which, at the design pose, they carry the vertical
load case (1 g of ``load_cases.corner_mass`` at the contact patch, every
body's weight).  At design and at rest the road force is then exactly
m_c g; along a motion it is the tyre load of a corner at its static ride
height.  The data file's own free lengths (often with little or no
installed preload: Fallah's MacPherson) are the other option."""

from dataclasses import dataclass, replace

import numpy as np

from drake_susp.core.errors import SuspensionDataError
from drake_susp.kinematics.position import SolveOptions

__all__ = ["PRELOADS", "SpringPreload", "PreloadModel", "lift_off_note"]

#: 'load_case': springs preloaded to carry the vertical load case at design;
#: 'data': the data file's free lengths.
PRELOADS = ("load_case", "data")


@dataclass
class SpringPreload:
    """One preloaded spring: ``free_length_m`` (data file) and
    ``preloaded_free_length_m``, ``design_length_m``, ``tension_N`` at
    design (tension positive; a compressed spring is negative), before
    (``data_tension_N``) and after."""
    name: str
    stiffness_N_per_m: float
    design_length_m: float
    free_length_m: float
    preloaded_free_length_m: float
    data_tension_N: float
    tension_N: float


def PreloadModel(model, options=SolveOptions()):
    """Returns (SuspensionModel, {spring name: SpringPreload}): a new model of
    the same spec whose support springs carry the vertical load case at the
    design pose (same plant layout: a motion of ``model`` applies to it).
    Where the supports are not springs (support lines, e.g. the 2S1C axle)
    there is nothing to preload: returns ``model`` and an empty dict."""
    from drake_susp.loads.cases import ComputeLoadCases
    from drake_susp.suspension.model import MakeSuspensionModel

    if model.spec.extra.get("load_cases") is None:
        raise SuspensionDataError(model.spec.source_file, "load_cases",
                                  "missing: give corner_mass (kg) so that the springs carry the "
                                  "corner at design, or keep the file's springs (--preload data)")
    res = ComputeLoadCases(model, ["vertical"], options)
    elements = res.loads.elements
    spec = model.spec
    by_name = {f.name: f for f in spec.force_elements}
    out = {}
    for name, T in res.support_tension_N.items():
        f = by_name.get(name)
        if f is None or f.type not in ("spring", "spring_damper"):
            continue
        if not f.stiffness > 0:
            raise SuspensionDataError(spec.source_file, f"force_elements.{name}.stiffness",
                                      "a support spring needs a positive stiffness to be "
                                      "preloaded")
        length = float(elements[name]["length_m"][0])
        l0 = length - T[0] / f.stiffness
        if not l0 > 0:
            raise SuspensionDataError(spec.source_file, f"force_elements.{name}",
                                      f"the preload of {T[0]:.0f} N needs a free length of "
                                      f"{l0 * 1e3:.1f} mm: the spring is too soft")
        out[name] = SpringPreload(name, f.stiffness, length, f.free_length, l0,
                                  f.stiffness * (length - f.free_length), float(T[0]))
    if not out:
        return model, out
    new = replace(spec, force_elements=tuple(
        replace(f, free_length=out[f.name].preloaded_free_length_m) if f.name in out else f
        for f in spec.force_elements))
    return MakeSuspensionModel(new, time_step=model.plant.time_step()), out


def lift_off_note(result):
    """One warning line if the road force of ``result`` (a JointLoadsResult)
    is negative anywhere, else None."""
    F = result.drive_force_N
    bad = np.flatnonzero((F < 0).any(axis=1))
    if not bad.size:
        return None
    t = result.t_s
    return (f"warning: road force F_R < 0 (down to {F.min():.0f} N) at {bad.size} of {len(t)} "
            f"samples, t = {t[bad[0]]:.3g} .. {t[bad[-1]]:.3g} s: the tyre would lift off "
            f"there (a rigid prescribed contact cannot pull); see the F_R_*_lift_off columns")
