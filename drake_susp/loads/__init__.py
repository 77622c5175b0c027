"""Inverse dynamics and joint loads: reaction wrenches at every joint and
loop constraint along a prescribed motion or in static load cases, the
road force (with the work-energy and virtual-work checks), rod forces.
See docs/loads.md for frames and signs.  Public names are imported on
first use."""

from drake_susp.core.lazy import lazy_exports

__getattr__, __dir__, __all__ = lazy_exports(__name__, {
    ".inverse_dynamics": ["ComputeJointLoads", "CheckConstraintSet", "JointLoadsResult",
                          "Reaction", "RedundantConstraintError", "DRIVES", "reaction_columns"],
    ".energy": ["work_energy_road_force", "virtual_work_road_force"],
    ".fallah": ["fallah_columns", "fallah_aliases", "is_macpherson", "FALLAH_JOINTS"],
    ".cases": ["ComputeLoadCases", "LoadCaseResult", "STANDARD_CASES"],
})
