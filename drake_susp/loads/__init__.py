"""Inverse dynamics and joint loads: reaction wrenches at every joint and
loop constraint along a prescribed motion or in static load cases, the
road force (with the work-energy and virtual-work checks), rod forces.
See docs/loads.md for frames and signs."""

from drake_susp.loads.inverse_dynamics import (DRIVES, CheckConstraintSet, ComputeJointLoads,
                                               JointLoadsResult, Reaction,
                                               RedundantConstraintError, reaction_columns)
from drake_susp.loads.energy import virtual_work_road_force, work_energy_road_force
from drake_susp.loads.fallah import FALLAH_JOINTS, fallah_aliases, fallah_columns, is_macpherson
from drake_susp.loads.cases import STANDARD_CASES, ComputeLoadCases, LoadCaseResult

__all__ = ["ComputeJointLoads", "CheckConstraintSet", "JointLoadsResult", "Reaction",
           "RedundantConstraintError", "DRIVES", "reaction_columns",
           "work_energy_road_force", "virtual_work_road_force",
           "fallah_columns", "fallah_aliases", "is_macpherson", "FALLAH_JOINTS",
           "ComputeLoadCases", "LoadCaseResult", "STANDARD_CASES"]
