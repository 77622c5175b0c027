"""Suspension models from hardpoint data files: spec, loader, topology,
MultibodyPlant builder, SuspensionModel, SDFormat export and parser route.
Public names are imported on first use."""

from drake_susp.core.lazy import lazy_exports

__getattr__, __dir__, __all__ = lazy_exports(__name__, {
    ".loader": ["load_suspension", "shipped_models"],
    ".model": ["MakeSuspensionModel", "SuspensionModel"],
    ".spec": ["SuspensionSpec"],
    ".chrono": ["ConvertChronoSuspension", "chrono_to_yaml"],
})
