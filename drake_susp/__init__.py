"""drake-susp: vehicle suspension models on Drake MultibodyPlant.

Kinematics (loop-closure sweeps, K&C metrics, velocity and acceleration
analysis) of guided-body suspensions built from hardpoint data files, and
modal analysis of full-vehicle ride models.  SI units, ISO 8855 axes
(x forward, y left, z up) everywhere in the API.
"""

# Public names, imported on first use (PEP 562) so that `import drake_susp`
# and each CLI subcommand load only what they touch.
from drake_susp.core.lazy import lazy_exports

__getattr__, __dir__, __all__ = lazy_exports(__name__, {
    ".core.errors": ["AssemblyError", "SimulationDivergedError", "SingularConfigurationError",
                     "SuspensionDataError", "DrakeSuspError", "UsageError"],
    ".suspension.loader": ["load_suspension", "shipped_models"],
    ".suspension.model": ["MakeSuspensionModel", "SuspensionModel"],
    ".kinematics.sweep": ["RunKinematicSweep", "KinematicSweepResult"],
    ".kinematics.motion": ["RunMotionAnalysis", "MotionResult", "sinusoidal_travel"],
})
