"""drake_susp.dynamics: time simulation of suspensions and vehicles.

Submodules (blocks configured by dataclasses, LeafSystems with named ports):
    road          road specs and the played-back road source (from ride.road);
    tyre          the thin-disc tyre (from vehicle.tyre);
    stops         bump and rebound stops;
    log           fixed-rate logging, SimulationLog, log.csv / log.json;
    metrics       ISO 2631-1 comfort, settling, travel, tyre load, lift-off;
    timestep      k/m against (2/dt)^2 before a fixed-step run;
    vehicle_ride  ride simulation of the Kunchev-Pavlov vehicle models.

Docs: docs/dynamics.md.
"""
