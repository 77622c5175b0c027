"""Modal analysis of vehicles with arm suspensions (Kunchev & Pavlov schemes).

Pipeline: parameter file (params) -> Drake MultibodyPlant (plants) -> static
equilibrium and exact linearisation (linearize) -> modes (modes), with the
paper's closed-form matrices (closed_form) as an independent cross-check,
reports (report).  The road-input ride response lives in drake_susp.ride.response
and the plots in drake_susp.viz.modal_plots.

Conventions: ISO 8855 body axes (x forward, y left, z up), SI units, the
paper's generalized coordinates and signs (see plants). Details: docs/modal.md.
"""

from drake_susp.vehicle.closed_form import (
    ClosedFormCheck,
    ClosedFormMatrices,
    closed_form_matrices,
    compare_with_closed_form,
    paper_assumption_parameters,
    quarter_car_frequencies,
)
from drake_susp.vehicle.linearize import (
    LinearVehicleModel,
    LinearizeVehicle,
    SolveStaticEquilibrium,
    StaticEquilibrium,
)
from drake_susp.vehicle.modes import ComputeModes, ModalResult
from drake_susp.vehicle.params import (
    VehicleParameters,
    load_vehicle_parameters,
    shipped_vehicle_names,
)
from drake_susp.vehicle.plants import (
    COORDINATES,
    MakeVehicleDiagram,
    MakeVehicleLayout,
    MakeVehiclePlant,
    VehiclePlant,
)

__all__ = [
    "ComputeModes",
    "ModalResult",
    "MakeVehiclePlant",
    "MakeVehicleLayout",
    "MakeVehicleDiagram",
    "VehiclePlant",
    "COORDINATES",
    "load_vehicle_parameters",
    "shipped_vehicle_names",
    "VehicleParameters",
    "SolveStaticEquilibrium",
    "StaticEquilibrium",
    "LinearizeVehicle",
    "LinearVehicleModel",
    "closed_form_matrices",
    "ClosedFormMatrices",
    "compare_with_closed_form",
    "ClosedFormCheck",
    "paper_assumption_parameters",
    "quarter_car_frequencies",
]
