"""Ride comfort (ISO 2631-1), road roughness (ISO 8608) and ride response.

Submodules:
    iso8608      road PSDs, class values/limits, profile synthesis;
    iso2631      frequency weightings and comfort metrics;
    frf          state-space FRFs and RMS response to random roads;
    road         road specs and the Drake road source (MakeRoadSource);
    road_source  the bump profile.

Conventions and choices: docs/ride.md.
"""

from drake_susp.ride.frf import (
    RideResponse,
    rms_response_to_road,
    road_input_frf,
    state_space_frf,
)
from drake_susp.ride.iso2631 import (
    COMFORT_BANDS,
    WEIGHTINGS,
    ComfortMetrics,
    comfort_label,
    comfort_metrics,
    weight_time_signal,
    weighted_rms_from_psd,
    weighting_filter,
    weighting_response,
)
from drake_susp.ride.iso8608 import (
    N0,
    ROAD_CLASS_GD0,
    HarmonicRoadProfile,
    angular_psd,
    band_variance,
    class_limits,
    displacement_psd,
    random_road_profile,
    road_class_from_gd0,
    synthesize_profile,
    temporal_psd,
)
from drake_susp.ride.road import MakeRoadSource, RoadSpec, SampleRoad, parse_road_spec
from drake_susp.ride.road_source import BumpProfile, bump_profile

__all__ = [
    # ISO 8608
    "N0",
    "ROAD_CLASS_GD0",
    "class_limits",
    "road_class_from_gd0",
    "displacement_psd",
    "angular_psd",
    "temporal_psd",
    "band_variance",
    "HarmonicRoadProfile",
    "random_road_profile",
    "synthesize_profile",
    # ISO 2631-1
    "WEIGHTINGS",
    "COMFORT_BANDS",
    "weighting_response",
    "weighting_filter",
    "weight_time_signal",
    "weighted_rms_from_psd",
    "ComfortMetrics",
    "comfort_metrics",
    "comfort_label",
    # FRF / ride response
    "state_space_frf",
    "road_input_frf",
    "RideResponse",
    "rms_response_to_road",
    # road input
    "RoadSpec",
    "parse_road_spec",
    "SampleRoad",
    "MakeRoadSource",
    "BumpProfile",
    "bump_profile",
]
