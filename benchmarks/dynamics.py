"""Dynamics benchmarks (ratios measured in this process; not a test).

Ride part: ``kunchev_fig1`` (7 DOF) on an ISO 8608 class C road at 20 m/s
for 5 s, logged at 1 kHz, simulated by ``RunRideSimulation`` (Drake
``LinearSystem`` of the linearised vehicle, road played back from a
``TrajectorySource``), against ``scipy.integrate.solve_ivp`` (RK45) on the
same linear system with the same road (a scipy cubic Hermite spline through
the same samples), output at the same 1 kHz instants. Both are timed on the
integration alone (best of --repeats, interleaved); both are checked
against a tight Drake RK5 reference (accuracy 1e-10).

Targets: Drake at least 20x real time and at least as fast as solve_ivp.

Quarter-car part: the five-link quarter car (SDF-loaded linkage, 5 ball
constraints on a discrete SAP plant, shared thin-disc tyre, road from a
TrajectorySource, 1 kHz loggers) at dt = 1 ms on the issue's sine road
(40 mm, 5 m, 10 m/s), 5 s; real-time factor = simulated / wall time of
Simulator.AdvanceTo, best of 3, with the same plant with a C++ spring for
the tyre, dropped 5 mm, as the in-process baseline, and the same rig with
the body-pose (spatial-force) tyre as "before". Target >= 5x (stretch
20x). Rear-axle part: Alexandru's model on the 80 mm bump at 20 km/h,
dt = 1 ms; target >= 2x.

    python benchmarks/dynamics.py [--repeats 5] [--duration 5] [--full]
        [--parts ride,quarter_car,rear_axle]
"""

import argparse
import os
import sys
import time

import numpy as np


def _solve_ivp_run(lm, grid, duration, rtol, atol):
    from scipy.integrate import solve_ivp
    from scipy.interpolate import CubicHermiteSpline

    z = CubicHermiteSpline(grid.t, grid.z.T, grid.zdot.T)
    zd = z.derivative()
    A, B = lm.A, lm.B_road
    t_eval = np.arange(0.0, duration + 1e-12, 1e-3)

    def rhs(t, x):
        return A @ x + B @ np.concatenate([z(t), zd(t)])

    t0 = time.perf_counter()
    sol = solve_ivp(rhs, (0.0, duration), np.zeros(A.shape[0]), method="RK45", t_eval=t_eval,
                    rtol=rtol, atol=atol)
    wall = time.perf_counter() - t0
    return wall, sol.t, sol.y, sol.nfev


def ride_benchmark(repeats=5, duration=5.0, full=False):
    from drake_susp.dynamics.vehicle_ride import RunRideSimulation, iso_road_spec
    from drake_susp.vehicle.linearize import LinearizeVehicle

    model, speed = "kunchev_fig1", 20.0
    road = iso_road_spec("C", 0)
    lm = LinearizeVehicle(model)
    ref = RunRideSimulation(model, road, speed, duration, "linear", linear_model=lm,
                            integrator={"integrator": "runge_kutta5", "accuracy": 1e-10})
    from drake_susp.ride.road import SampleRoad
    from drake_susp.ride.response import wheel_offsets
    tracks = tuple("right" if w.endswith("R") else "left" for w in lm.wheels)
    grid = SampleRoad(road, speed, duration, wheel_offsets(lm.wheel_x), tracks)
    coords = [f"{c}_{'m' if c.startswith('z') else 'rad'}" for c in lm.coordinates]
    q_ref = np.array([ref.log[c] for c in coords])
    scale = np.max(np.abs(q_ref), axis=1, keepdims=True)

    tolerances = ((1e-6, 1e-9), (1e-4, 1e-7))
    drake_walls, ivp_walls = [], {tol: [] for tol in tolerances}
    ivp_out = {}
    for _ in range(repeats):
        r = RunRideSimulation(model, road, speed, duration, "linear", linear_model=lm)
        drake_walls.append(r.wall_time_s)
        for tol in tolerances:
            w, t_ivp, y, nfev = _solve_ivp_run(lm, grid, duration, *tol)
            ivp_walls[tol].append(w)
            ivp_out[tol] = (y, nfev)
    q_drake = np.array([r.log[c] for c in coords])
    err_drake = float(np.max(np.abs(q_drake - q_ref) / scale))
    n = lm.num_dof
    d_best = min(drake_walls)
    rtf = duration / d_best
    print(f"ride {model}, {len(lm.coordinates)} DOF, class C, {speed:g} m/s, {duration:g} s, "
          f"1 kHz log; load average {os.getloadavg()[0]:.2f}")
    print(f"  Drake RunRideSimulation (linear, RK3 fixed 1 ms): best {d_best * 1e3:.1f} ms, "
          f"median {np.median(drake_walls) * 1e3:.1f} ms, {r.steps} steps, "
          f"{rtf:.1f}x real time, max rel. error of q vs RK5(1e-10) {err_drake:.1e}")
    ratios = []
    for tol in tolerances:
        y, nfev = ivp_out[tol]
        err = float(np.max(np.abs(y[:n] - q_ref[:, :y.shape[1]]) / scale))
        best = min(ivp_walls[tol])
        ratios.append(best / d_best)
        print(f"  scipy solve_ivp RK45 (rtol {tol[0]:g}, atol {tol[1]:g}): best "
              f"{best * 1e3:.1f} ms, median {np.median(ivp_walls[tol]) * 1e3:.1f} ms, "
              f"{nfev} evaluations, {duration / best:.1f}x real time, max rel. error {err:.1e}, "
              f"ratio solve_ivp / Drake {best / d_best:.1f}x")
    ratio = min(ratios)
    print(f"  speed ratio against the faster solve_ivp run: {ratio:.1f}x")
    print(f"  comfort a_w (Wk) {r.metrics.a_w_mps2:.4f} m/s^2 (reference "
          f"{ref.metrics.a_w_mps2:.4f})")
    missed = []
    if rtf < 20.0:
        missed.append(f"ride real-time factor {rtf:.1f} < 20")
    if ratio < 1.0:
        missed.append(f"ride slower than solve_ivp ({ratio:.2f}x)")
    if full:
        rf = RunRideSimulation(model, road, speed, duration, "full", linear_model=lm)
        print(f"  full MultibodyPlant with thin-disc tyres (information): "
              f"{rf.wall_time_s:.2f} s, {rf.real_time_factor:.2f}x real time, "
              f"a_w {rf.metrics.a_w_mps2:.4f} m/s^2")
    print(f"  ride: {'PASS' if not missed else 'FAIL'}")
    return missed


QUARTER_CAR_TARGET = 5.0
QUARTER_CAR_STRETCH = 20.0


def _best_rtf(diagram, duration, repeats, prepare=None):
    from pydrake.systems.analysis import Simulator

    if isinstance(diagram, tuple):
        diagram, prepare = diagram
    best = 0.0
    for _ in range(repeats):
        sim = Simulator(diagram)
        if prepare is not None:
            prepare(sim.get_mutable_context())
        sim.Initialize()
        t0 = time.perf_counter()
        sim.AdvanceTo(duration)
        best = max(best, duration / (time.perf_counter() - t0))
    return best


def _cpp_spring_baseline(rig):
    """The rig's plant alone with the tyre replaced by a C++ vertical
    LinearSpringDamper (to a world point 50 m below the wheel centre, same
    rate), started 5 mm high so SAP works as hard as on a road: the cost of
    the plant's step without the Python tyre and the road source."""
    from pydrake.multibody.tree import LinearSpringDamper
    from pydrake.systems.framework import DiagramBuilder

    from drake_susp.dynamics.quarter_car import _parse, lifted_positions

    ctx = rig.plant.CreateDefaultContext()
    p_WW = rig.plant.EvalBodyPoseInWorld(ctx, rig.plant.GetBodyByName(rig.tyre.body)) \
        @ rig.tyre.p_BW
    builder = DiagramBuilder()
    plant = _parse(builder, rig.sdf_text, rig.time_step, finalize=False)
    plant.AddForceElement(LinearSpringDamper(
        plant.world_body(), p_WW - [0.0, 0.0, 50.0], plant.GetBodyByName(rig.tyre.body),
        rig.tyre.p_BW, 50.0 + rig.wheel_load_N / rig.tyre.k, rig.tyre.k, rig.tyre.c))
    plant.Finalize()
    diagram = builder.Build()
    return diagram, lambda ctx: plant.SetPositions(
        plant.GetMyMutableContextFromRoot(ctx), lifted_positions(plant, rig.q0, 0.005))


def quarter_car_part(repeats=3, duration=5.0):
    """Print the five-link quarter car's real-time factor; returns the
    missed targets."""
    from drake_susp.dynamics.quarter_car import MakeQuarterCarDiagram

    rig = MakeQuarterCarDiagram("five_link", road="sine:amplitude_mm=40:wavelength_m=5",
                                speed_mps=10.0, duration_s=duration, time_step=1e-3)
    before = MakeQuarterCarDiagram("five_link", road="sine:amplitude_mm=40:wavelength_m=5",
                                   speed_mps=10.0, duration_s=duration, time_step=1e-3,
                                   floating_tyre=False)
    rtf = _best_rtf(rig.diagram, duration, repeats)
    base = _best_rtf(_cpp_spring_baseline(rig), duration, repeats)
    old = _best_rtf(before.diagram, duration, repeats)
    ok = rtf >= QUARTER_CAR_TARGET
    print(f"quarter car five_link (dt 1 ms, {rig.plant.num_constraints()} ball constraints "
          f"({3 * rig.plant.num_constraints()} rows), "
          f"{rig.plant.num_velocities()} velocities), {duration:g} s simulated, best of "
          f"{repeats}:")
    print(f"  rig (tyre, road, loggers): {rtf:6.2f}x real time   target >= "
          f"{QUARTER_CAR_TARGET:g}x: {'PASS' if ok else 'FAIL'}   stretch {QUARTER_CAR_STRETCH:g}x:"
          f" {'PASS' if rtf >= QUARTER_CAR_STRETCH else 'FAIL'}")
    print(f"  baseline, the same plant with a C++ spring for the tyre, dropped 5 mm: "
          f"{base:6.2f}x real time (rig / baseline = {rtf / base:.2f}; load average "
          f"{os.getloadavg()[0]:.2f})")
    print(f"  before: the same rig with the body-pose tyre (TyreForceSystem, spatial force): "
          f"{old:6.2f}x real time (rig / before = {rtf / old:.2f})")
    return [] if ok else [f"quarter car real-time factor {rtf:.2f} < {QUARTER_CAR_TARGET:g}"]


REAR_AXLE_TARGET = 2.0


def rear_axle_part(repeats=3, duration=3.0):
    """Print the rear-axle ride model's real-time factor on Alexandru's
    bump (dt = 1 ms); returns the missed targets."""
    from drake_susp.dynamics.rear_axle import ALEXANDRU_BUMP, MakeRearAxleDiagram

    model = MakeRearAxleDiagram(road=ALEXANDRU_BUMP, duration_s=duration, time_step=1e-3)
    rtf = _best_rtf(model.diagram, duration, repeats)
    ok = rtf >= REAR_AXLE_TARGET
    print(f"rear axle 2S1C ({model.plant.num_velocities()} velocities, dt 1 ms, 80 mm bump at "
          f"20 km/h), {duration:g} s simulated, best of {repeats}:")
    print(f"  {rtf:6.2f}x real time   target >= {REAR_AXLE_TARGET:g}x: "
          f"{'PASS' if ok else 'FAIL'}")
    return [] if ok else [f"rear axle real-time factor {rtf:.2f} < {REAR_AXLE_TARGET:g}"]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--duration", type=float, default=5.0)
    ap.add_argument("--full", action="store_true", help="also time the nonlinear plant")
    ap.add_argument("--parts", default="ride,quarter_car,rear_axle")
    a = ap.parse_args(argv)
    parts = a.parts.split(",")
    missed = []
    if "ride" in parts:
        missed += ride_benchmark(a.repeats, a.duration, a.full)
    if "quarter_car" in parts:
        missed += quarter_car_part(repeats=min(a.repeats, 3))
    if "rear_axle" in parts:
        missed += rear_axle_part(repeats=min(a.repeats, 3))
    print("ALL TARGETS MET" if not missed else "TARGETS MISSED: " + "; ".join(missed))
    return 0


if __name__ == "__main__":
    sys.exit(main())
