"""drake-susp: vehicle suspension models on Drake MultibodyPlant.

Kinematics (loop-closure sweeps, K&C metrics, compliance, velocity and
acceleration analysis) of guided-body suspensions built from hardpoint data
files; joint loads by inverse dynamics; time simulation of quarter-car,
rear-axle and vehicle ride Diagrams on road profiles; modal analysis of
full-vehicle ride models; sensitivities, optimisation and DOE.  SI units, ISO 8855 axes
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
    ".kinematics.compliance": ["RunCompliance"],
    ".loads.inverse_dynamics": ["ComputeJointLoads", "JointLoadsResult"],
    ".loads.cases": ["ComputeLoadCases", "LoadCaseResult"],
    ".dynamics.quarter_car": ["MakeQuarterCarDiagram", "RunQuarterCar"],
    ".dynamics.rear_axle": ["MakeRearAxleDiagram", "RunRearAxle"],
    ".dynamics.vehicle_ride": ["RunRideSimulation"],
    ".dynamics.log": ["LoadSimulationLog"],
    ".studies.sensitivity": ["ComputeSensitivities"],
})
