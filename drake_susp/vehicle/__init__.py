"""Modal analysis of vehicles with arm suspensions (Kunchev & Pavlov schemes).

Pipeline: parameter file (params) -> Drake MultibodyPlant (plants) -> static
equilibrium and exact linearisation (linearize) -> modes (modes), with the
paper's closed-form matrices (closed_form) as an independent cross-check,
reports (report).  The road-input ride response lives in drake_susp.ride.response
and the plots in drake_susp.viz.modal_plots.

Conventions: ISO 8855 body axes (x forward, y left, z up), SI units, the
paper's generalized coordinates and signs (see plants). Details: docs/modal.md.
"""

from drake_susp.core.lazy import lazy_exports

__getattr__, __dir__, __all__ = lazy_exports(__name__, {
    ".closed_form": ["closed_form_matrices", "ClosedFormMatrices", "compare_with_closed_form",
                     "ClosedFormCheck", "paper_assumption_parameters",
                     "quarter_car_frequencies"],
    ".linearize": ["SolveStaticEquilibrium", "StaticEquilibrium", "LinearizeVehicle",
                   "LinearVehicleModel"],
    ".modes": ["ComputeModes", "ModalResult"],
    ".params": ["load_vehicle_parameters", "shipped_vehicle_names", "VehicleParameters"],
    ".plants": ["MakeVehiclePlant", "MakeVehicleLayout", "MakeVehicleDiagram", "VehiclePlant",
                "COORDINATES"],
})
