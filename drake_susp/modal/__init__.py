"""Modal analysis of vehicles with arm suspensions (Kunchev & Pavlov schemes).

Pipeline: parameter file (params) -> Drake MultibodyPlant (plants) -> static
equilibrium and exact linearisation (linearize) -> modes (modes), with the
paper's closed-form matrices (closed_form) as an independent cross-check,
road-input ride response (ride_response), reports (report) and plots (plots).

Conventions: ISO 8855 body axes (x forward, y left, z up), SI units, the
paper's generalized coordinates and signs (see plants). Details: docs/modal.md.
"""

from drake_susp.modal.closed_form import (
    ClosedFormCheck,
    ClosedFormMatrices,
    closed_form_matrices,
    compare_with_closed_form,
    paper_assumption_parameters,
    quarter_car_frequencies,
)
from drake_susp.modal.linearize import (
    LinearVehicleModel,
    LinearizeVehicle,
    SolveStaticEquilibrium,
    StaticEquilibrium,
)
from drake_susp.modal.modes import ComputeModes, ModalResult
from drake_susp.modal.params import (
    VehicleParameters,
    load_vehicle_parameters,
    shipped_vehicle_names,
)
from drake_susp.modal.plants import (
    COORDINATES,
    MakeVehicleDiagram,
    MakeVehicleLayout,
    MakeVehiclePlant,
    VehiclePlant,
)
from drake_susp.modal.ride_response import (
    MakeRoadInputModel,
    RideRms,
    RoadInputModel,
    ride_rms,
    road_frf,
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
    "MakeRoadInputModel",
    "RoadInputModel",
    "road_frf",
    "ride_rms",
    "RideRms",
]
