"""Ride comfort (ISO 2631-1), road roughness (ISO 8608) and ride response.

Submodules:
    iso8608      road PSDs, class values/limits, profile synthesis;
    iso2631      frequency weightings and comfort metrics;
    frf          state-space FRFs and RMS response to random roads;
    road         road specs and the Drake road source (MakeRoadSource);
    road_source  the bump profile.

Conventions and choices: docs/ride.md.
"""

from drake_susp.core.lazy import lazy_exports

__getattr__, __dir__, __all__ = lazy_exports(__name__, {
    ".frf": ["state_space_frf", "road_input_frf", "RideResponse", "rms_response_to_road"],
    ".iso2631": ["WEIGHTINGS", "COMFORT_BANDS", "weighting_response", "weighting_filter",
                 "weight_time_signal", "weighted_rms_from_psd", "ComfortMetrics",
                 "comfort_metrics", "comfort_label"],
    ".iso8608": ["N0", "ROAD_CLASS_GD0", "class_limits", "road_class_from_gd0",
                 "displacement_psd", "angular_psd", "temporal_psd", "band_variance",
                 "HarmonicRoadProfile", "random_road_profile", "synthesize_profile"],
    ".road": ["RoadSpec", "parse_road_spec", "SampleRoad", "MakeRoadSource"],
    ".road_source": ["BumpProfile", "bump_profile"],
})
