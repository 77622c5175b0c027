"""drake-susp: vehicle suspension models on Drake MultibodyPlant.

Kinematics (loop-closure sweeps, K&C metrics, velocity and acceleration
analysis) of guided-body suspensions built from hardpoint data files, and
modal analysis of full-vehicle ride models.  SI units, ISO 8855 axes
(x forward, y left, z up) everywhere in the API.
"""

from drake_susp.core.errors import (AssemblyError, SimulationDivergedError, SingularConfigurationError,
                     SuspensionDataError)
from drake_susp.suspension.loader import load_suspension, shipped_models
from drake_susp.suspension.model import MakeSuspensionModel, SuspensionModel
from drake_susp.kinematics.motion import MotionResult, RunMotionAnalysis, sinusoidal_travel
from drake_susp.kinematics.sweep import KinematicSweepResult, RunKinematicSweep

__all__ = [
    "AssemblyError", "SimulationDivergedError", "SingularConfigurationError",
    "SuspensionDataError",
    "load_suspension", "shipped_models",
    "MakeSuspensionModel", "SuspensionModel",
    "RunKinematicSweep", "KinematicSweepResult",
    "RunMotionAnalysis", "MotionResult", "sinusoidal_travel",
]
