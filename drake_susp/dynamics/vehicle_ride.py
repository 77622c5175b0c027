"""Ride simulation of the Kunchev-Pavlov vehicle models on a road: Diagram
(road source -> vehicle -> fixed-rate loggers), run, log and metrics.

Two vehicle models (``model=``):
  * "linear" (default): Drake's linearisation of the preloaded plant about
    its static equilibrium as a ``LinearSystem`` with the outputs of
    ``ride.response.MakeRoadInputModel`` (accelerations, travel, dynamic
    tyre loads) -- the model the frequency-domain ``ride_rms`` uses, so the
    two routes can be compared; tyre loads may go below zero (the log's
    contact flag marks where the static load would be exceeded);
  * "full": the nonlinear MultibodyPlant Diagram (MakeVehicleDiagram) with
    the thin-disc tyres, which lift off; travel is the linearised spring
    compression of the logged coordinates.

Log columns (SI, units in the names): ``<coordinate>_m|_rad`` and their
rates ``_mps|_radps``, ``bounce_acc_mps2``, ``pitch_acc_radps2``,
``roll_acc_radps2`` (those the scheme has), ``travel_<wheel>_m`` (spring
compression, bump positive), ``tyre_force_<wheel>_N`` (total),
``tyre_load_<wheel>_N`` (dynamic: total - static), ``in_contact_<wheel>_1``
and ``road_z_<wheel>_m``.
"""

from dataclasses import dataclass, field
import math
import time

import numpy as np

from drake_susp.core.errors import UsageError
from drake_susp.dynamics.log import DEFAULT_LOG_RATE_HZ, LogSignals, SimulationLog, \
    run_metadata
from drake_susp.dynamics.metrics import ComputeLogMetrics
from drake_susp.ride.road import MakeRoadSource, parse_road_spec
from drake_susp.ride.response import MakeRoadInputModel, wheel_offsets

__all__ = [
    "RIDE_MODELS",
    "RideDiagram",
    "MakeRideDiagram",
    "RideResult",
    "RunRideSimulation",
    "iso_road_spec",
]

RIDE_MODELS = ("linear", "full")
#: Default integrator of the ride runs: fixed-step RK3 at the logging period
#: (the 1 kHz publish events bound the step anyway). The error against an
#: RK5 run at accuracy 1e-9 is checked in tests/dynamics/test_vehicle_ride.py.
#: Give {"integrator": name, "accuracy": a} for an error-controlled run.
RIDE_INTEGRATOR = {"integrator": "runge_kutta3", "fixed_step": True}
_UNITS = {"bounce_acc": "mps2", "pitch_acc": "radps2", "roll_acc": "radps2"}


def iso_road_spec(road_class="C", seed=0, fade_m=5.0):
    """The ISO 8608 road text for a class and seed."""
    return f"iso8608:class={road_class}:seed={int(seed)}:fade_m={fade_m:g}"


def _pad(M, nw):
    """Append nw zero columns (the unused road acceleration inputs)."""
    return np.hstack([M, np.zeros((M.shape[0], nw))])


def _coord_unit(c):
    return ("m", "mps") if c.startswith(("z", "y")) else ("rad", "radps")


@dataclass
class RideDiagram:
    """A ride simulation Diagram.

    Attributes:
        diagram: road source -> vehicle -> loggers.
        logger: the SignalLogger (fixed rate).
        road: the RoadSource.
        linear_model: the LinearVehicleModel (for both models).
        road_input_model: its RoadInputModel (outputs, C, D).
        model: "linear" or "full".
        plant: the MultibodyPlant ("full"), else None.
        static_tyre_load_N: per wheel [N].
        wheels: wheel names.
    """

    diagram: object
    logger: object
    road: object
    linear_model: object
    road_input_model: object
    model: str
    plant: object
    static_tyre_load_N: np.ndarray
    wheels: tuple
    travel_rows: np.ndarray = field(repr=False, default=None)


def MakeRideDiagram(vehicle, road, speed_mps, duration_s, model="linear",
                    log_rate_hz=DEFAULT_LOG_RATE_HZ, linear_model=None):
    """Build the ride Diagram (see the module docstring).

    Args:
        vehicle: shipped vehicle name or parameter file.
        road: RoadSpec or its text (e.g. ``iso_road_spec('C', 0)``).
        speed_mps, duration_s: forward speed [m/s] (>= 0), run length [s] (> 0).
        model: "linear" or "full".
        log_rate_hz: logging rate [Hz] (default 1 kHz).
        linear_model: an existing LinearizeVehicle result (saves the solve).
    """
    from pydrake.systems.framework import DiagramBuilder
    from pydrake.systems.primitives import LinearSystem, Multiplexer

    from drake_susp.vehicle.linearize import LinearizeVehicle
    from drake_susp.vehicle.plants import MakeVehicleDiagram, MakeVehiclePlant

    if model not in RIDE_MODELS:
        raise UsageError(f"model: {model!r}; expected one of {', '.join(RIDE_MODELS)}")
    if not (math.isfinite(log_rate_hz) and log_rate_hz > 0):
        raise UsageError(f"log rate: must be a finite number > 0 Hz, got {log_rate_hz}")
    spec = parse_road_spec(road)
    lm = linear_model if linear_model is not None else LinearizeVehicle(vehicle)
    rim = MakeRoadInputModel(lm)
    wheels = tuple(lm.wheels)
    nw, n = len(wheels), lm.num_dof
    tracks = tuple("right" if w.endswith("R") else "left" for w in wheels)
    static = np.array([-lm.equilibrium.preloads[f"tyre_{w}"] for w in wheels])

    b = DiagramBuilder()
    src = MakeRoadSource(b, spec, speed_mps, duration_s, wheel_offsets(lm.wheel_x), tracks)
    names = list(rim.output_names)
    out_cols = [f"{nm}_{_UNITS[nm]}" if nm in _UNITS else
                (f"{nm}_m" if nm.startswith("travel_") else f"{nm}_N") for nm in names]
    q_cols = [f"{c}_{_coord_unit(c)[0]}" for c in lm.coordinates]
    v_cols = [f"{c}_dot_{_coord_unit(c)[1]}" for c in lm.coordinates]
    period = 1.0 / float(log_rate_hz)
    plant = None
    road_cols = [f"road_z_{w}_m" for w in wheels]
    if model == "linear":
        # input [z; zdot; zddot] straight from the TrajectorySource (zddot
        # unused); outputs [q; v; rim outputs; road z] to one logger
        C = np.vstack([np.eye(2 * n), rim.C, np.zeros((nw, 2 * n))])
        D = np.vstack([np.zeros((2 * n, 2 * nw)), rim.D,
                       np.hstack([np.eye(nw), np.zeros((nw, nw))])])
        vehicle_sys = b.AddSystem(LinearSystem(lm.A, _pad(lm.B_road, nw), C, _pad(D, nw)))
        vehicle_sys.set_name("linear_vehicle")
        b.Connect(src.GetOutputPort("road_all"), vehicle_sys.get_input_port())
        signals = [(vehicle_sys.get_output_port(), q_cols + v_cols + out_cols + road_cols)]
        travel_rows = None
    else:
        mux = b.AddSystem(Multiplexer([nw, nw]))
        b.Connect(src.GetOutputPort("road_z"), mux.get_input_port(0))
        b.Connect(src.GetOutputPort("road_zdot"), mux.get_input_port(1))
        vp = MakeVehiclePlant(lm.params, gravity=True, preloads=lm.equilibrium.preloads)
        sub, plant = MakeVehicleDiagram(vp)
        vehicle_sys = b.AddSystem(sub)
        vehicle_sys.set_name("vehicle")
        b.Connect(mux.get_output_port(), vehicle_sys.GetInputPort("road"))
        nq = plant.num_positions()
        qi = vp.q_index
        state_names = [None] * (2 * nq)
        acc_names = [None] * nq
        for k, c in enumerate(lm.coordinates):
            state_names[qi[k]] = q_cols[k]
            state_names[nq + qi[k]] = v_cols[k]
        for coord, nm in (("z0", "bounce_acc"), ("z_s", "bounce_acc"), ("psi0", "pitch_acc"),
                          ("phi0", "roll_acc")):
            if coord in lm.coordinates:
                acc_names[qi[list(lm.coordinates).index(coord)]] = f"{nm}_{_UNITS[nm]}"
        signals = [(vehicle_sys.GetOutputPort("state"), state_names),
                   (vehicle_sys.GetOutputPort("acceleration"), acc_names),
                   (vehicle_sys.GetOutputPort("tyre_force"), [f"tyre_force_{w}_N"
                                                              for w in wheels]),
                   (vehicle_sys.GetOutputPort("in_contact"), [f"in_contact_{w}_1"
                                                              for w in wheels])]
        travel_rows = np.array([rim.C[i, :2 * n] for i, nm in enumerate(names)
                                if nm.startswith("travel_")])
        signals.append((src.GetOutputPort("road_z"), road_cols))
    logger = LogSignals(b, signals, period)
    return RideDiagram(b.Build(), logger, src, lm, rim, model, plant, static, wheels,
                       travel_rows)


@dataclass
class RideResult:
    """A ride run.

    Attributes:
        log: SimulationLog (uniform, 1 kHz by default; metadata filled).
        metrics: LogMetrics (Wk a_w, VDV, peaks, travel, tyre loads, lift-off).
        steps: integrator steps taken.
        wall_time_s: simulation wall time (Simulator.AdvanceTo) [s].
        setup_time_s: Diagram building (linearisation and road) [s].
        real_time_factor: duration / wall_time_s.
        wheels: wheel names (log column suffixes).
        linear_model: the LinearVehicleModel (for the PSD route).
    """

    log: SimulationLog
    metrics: object
    steps: int
    wall_time_s: float
    setup_time_s: float
    real_time_factor: float
    wheels: tuple = ()
    linear_model: object = field(default=None, repr=False)


def RunRideSimulation(vehicle, road, speed_mps, duration_s, model="linear",
                      log_rate_hz=DEFAULT_LOG_RATE_HZ, progress=None, linear_model=None,
                      integrator=None):
    """Simulate a vehicle on a road and return a :class:`RideResult`.

    ``integrator``: dict with "integrator" (Drake scheme name) and either
    "fixed_step": True (step = the logging period) or "accuracy" (error
    control); default RIDE_INTEGRATOR. ``progress(done, total)`` is called as the
    run advances. Raises UsageError for bad arguments and
    SimulationDivergedError if the state blows up."""
    from pydrake.systems.analysis import ApplySimulatorConfig, Simulator, SimulatorConfig

    from drake_susp.core.simulate import AdvanceWithChecks

    t0 = time.perf_counter()
    rd = MakeRideDiagram(vehicle, road, speed_mps, duration_s, model, log_rate_hz,
                         linear_model)
    cfg = dict(RIDE_INTEGRATOR if integrator is None else integrator)
    fixed = bool(cfg.get("fixed_step", False))
    if fixed:
        cfg["max_step_s"] = 1.0 / float(log_rate_hz)
    sim = Simulator(rd.diagram)
    ApplySimulatorConfig(SimulatorConfig(
        integration_scheme=cfg["integrator"], accuracy=cfg.get("accuracy", 1e-6),
        max_step_size=cfg.get("max_step_s", 0.1), use_error_control=not fixed,
        publish_every_time_step=False), sim)
    setup = time.perf_counter() - t0
    t1 = time.perf_counter()
    sim.Initialize()
    AdvanceWithChecks(sim, float(duration_s), str(vehicle), progress=progress)
    wall = time.perf_counter() - t1
    t, cols = rd.logger.Extract(sim.get_context())
    _complete_columns(rd, cols)
    lm = rd.linear_model
    spec = rd.road.grid.spec
    meta = run_metadata(
        str(vehicle), data_file=lm.params.path,
        parameters={"speed_mps": float(speed_mps), "duration_s": float(duration_s),
                    "model": model, "log_rate_hz": float(log_rate_hz),
                    "static_tyre_load_N": dict(zip(rd.wheels, rd.static_tyre_load_N))},
        road=spec, dt_s=1.0 / float(log_rate_hz),
        integrator={"name": cfg["integrator"], "fixed_step": fixed,
                    "accuracy": None if fixed else cfg.get("accuracy", 1e-6),
                    "max_step_s": cfg.get("max_step_s", 0.1),
                    "steps": int(sim.get_num_steps_taken())},
        wall_time_s=wall)
    log = SimulationLog(t, cols, meta)
    metrics = ComputeLogMetrics(
        log, "bounce_acc_mps2", travel=[f"travel_{w}_m" for w in rd.wheels],
        tyre_force=[f"tyre_force_{w}_N" for w in rd.wheels],
        in_contact=[f"in_contact_{w}_1" for w in rd.wheels],
        static_tyre_load=rd.static_tyre_load_N)
    return RideResult(log, metrics, int(sim.get_num_steps_taken()), wall, setup,
                      float(duration_s) / wall if wall > 0 else math.inf, rd.wheels, lm)


def _complete_columns(rd, cols):
    """Tyre force / dynamic load / contact flag and travel columns that the
    model does not produce directly."""
    lm = rd.linear_model
    for k, w in enumerate(rd.wheels):
        static = rd.static_tyre_load_N[k]
        if rd.model == "linear":
            cols[f"tyre_force_{w}_N"] = static + cols[f"tyre_load_{w}_N"]
            cols[f"in_contact_{w}_1"] = (cols[f"tyre_force_{w}_N"] > 0).astype(float)
        else:
            cols[f"tyre_load_{w}_N"] = cols[f"tyre_force_{w}_N"] - static
    if rd.model == "full":
        x = np.array([cols[f"{c}_{_coord_unit(c)[0]}"] for c in lm.coordinates]
                     + [cols[f"{c}_dot_{_coord_unit(c)[1]}"] for c in lm.coordinates])
        for row, w in zip(rd.travel_rows, [nm[len("travel_"):] for nm in
                                           rd.road_input_model.output_names
                                           if nm.startswith("travel_")]):
            cols[f"travel_{w}_m"] = row @ x
