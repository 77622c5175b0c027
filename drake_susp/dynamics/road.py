"""Road profiles for dynamics Diagrams (re-exported from drake_susp.ride.road,
where the ride simulation of the vehicle models can use them too).

See :mod:`drake_susp.ride.road` and docs/dynamics.md.
"""

from drake_susp.ride.road import (
    ROAD_KINDS,
    MakeRoadProfile,
    MakeRoadSource,
    RoadGrid,
    RoadProfile,
    RoadSource,
    RoadSpec,
    SampleRoad,
    format_road_spec,
    parse_road_spec,
)

__all__ = [
    "RoadSpec",
    "ROAD_KINDS",
    "parse_road_spec",
    "format_road_spec",
    "RoadProfile",
    "MakeRoadProfile",
    "RoadGrid",
    "SampleRoad",
    "RoadSource",
    "MakeRoadSource",
]
