"""Road profiles for dynamics Diagrams: RoadSpec, parse_road_spec,
MakeRoadSource and the rest of :mod:`drake_susp.ride.road`, re-exported here
(the module lives in ``ride`` so that the vehicle ride simulation and the
suspension rigs share one road source). See docs/dynamics.md.
"""

from drake_susp.ride.road import *  # noqa: F401,F403 (curated re-export)
from drake_susp.ride.road import __all__  # noqa: F401
