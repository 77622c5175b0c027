"""Kinematic analyses of a SuspensionModel: loop closure and design pose,
sweeps with K&C metrics, velocity and acceleration analysis, description.
Public names are imported on first use."""

from drake_susp.core.lazy import lazy_exports

__getattr__, __dir__, __all__ = lazy_exports(__name__, {
    ".assembly": ["AssembleModel", "MakeClosure"],
    ".position": ["SolveOptions", "AssemblyReport"],
    ".sweep": ["RunKinematicSweep", "KinematicSweepResult"],
    ".motion": ["RunMotionAnalysis", "MotionResult", "sinusoidal_travel"],
    ".describe": ["describe_model"],
    ".compliance": ["RunCompliance", "ComplianceResult", "LOAD_CASES"],
})
