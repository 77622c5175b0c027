"""Kinematic-sweep benchmark: Drake sweep speed per point, the speed
ratio against the five-link seed's own method (benchmarks/lamat_baseline.py),
and the batched minimal-coordinate solver against Exudyn (a load-stepped
SolveStatic on the same five-rod geometry, benchmarks/exudyn_five_link.py;
the ``[bench]`` extra), all run in the same process.  A report: the exit status is 0 regardless; the
last line is "ALL TARGETS MET" or "TARGETS MISSED: ...".

    python benchmarks/kinematics.py

Options: --repeats N (default 5), --points N (default 1001).
"""

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from benchmarks.lamat_baseline import lamat_f0_sweep  # noqa: E402
from drake_susp.suspension.model import MakeSuspensionModel       # noqa: E402
from drake_susp.kinematics.sweep import RunKinematicSweep          # noqa: E402

#: ms per point, for a 1001-point sweep.
TARGET_MS = 0.2
#: Minimum speed-up of the Drake five_link sweep over the seed's method.
TARGET_RATIO = 20.0
#: Batched solver: ms per point at 1001 points, and speed-ups over Exudyn.
TARGET_BATCHED_MS = 0.005
TARGET_EXUDYN_1001 = 5.0
TARGET_EXUDYN_101 = 2.5
#: Model build from a data file [ms].
TARGET_BUILD_MS = 2.0
TRAVEL_MM = 80.0
ROLL_DEG = 6.676


def _cases(n):
    travel = np.linspace(-TRAVEL_MM, TRAVEL_MM, n) * 1e-3
    roll = np.deg2rad(np.linspace(-ROLL_DEG, ROLL_DEG, n))
    return [("macpherson_405", "parallel", travel),
            ("five_link", "parallel", travel),
            ("five_link_lamat_variant", "parallel", travel),
            ("axle_2s1c", "opposite", travel),
            ("axle_2s1c", "roll", roll)]


def _time(fn, repeats):
    """Warm up once, then (best, median) wall time [s] of ``repeats`` runs
    and the last result."""
    out = fn()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), statistics.median(times), out


def _load():
    return "load average %.2f %.2f %.2f (%d cores)" % (os.getloadavg() + (os.cpu_count(),))


def _agreement(model, result, base):
    """Largest differences between the Drake sweep ``result`` (with poses)
    and the baseline ``base`` on the same travel values."""
    spec = model.spec
    w = spec.guided.wheels[0]
    X = result.body_poses[model.guided]
    W = X[:, :3, :3] @ (w.center - spec.guided.origin) + X[:, :3, 3]
    a = base.spin_axis
    camber = -np.degrees(np.arctan2(a[:, 2], np.hypot(a[:, 0], a[:, 1])))
    toe = np.degrees(np.arctan2(a[:, 0], w.sigma * a[:, 1]))
    # rotation angle between the two carrier orientations: |R1 - R2|_F = 2 sqrt(2) sin(t/2)
    dR = np.linalg.norm(X[:, :3, :3] - base.X_WC[:, :3, :3], axis=(1, 2))
    angle = 2 * np.arcsin(np.clip(dR / (2 * np.sqrt(2)), 0, 1))
    return {"wheel_centre_m": float(np.max(np.abs(W - base.wheel_center))),
            "carrier_origin_m": float(np.max(np.abs(X[:, :3, 3] - base.X_WC[:, :3, 3]))),
            "rotation_rad": float(np.max(angle)),
            "camber_deg": float(np.max(np.abs(result.columns["camber_deg"] - camber))),
            "toe_deg": float(np.max(np.abs(result.columns["toe_deg"] - toe)))}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--points", type=int, default=1001)
    ap.add_argument("--only-batched", action="store_true",
                    help="only the batched-versus-Exudyn section and the build times")
    args = ap.parse_args(argv)
    if args.only_batched:
        missed = []
        _batched_vs_exudyn(args.repeats, missed)
        _build_times(args.repeats, missed)
        print("ALL TARGETS MET" if not missed else "TARGETS MISSED: " + "; ".join(missed))
        return 0
    n, reps = args.points, args.repeats
    print(f"Kinematic sweep benchmark: {n} points, best of {reps} and median, "
          f"after one warm-up run; drake_susp RunKinematicSweep(..., poses=False)")
    print(f"start: {_load()}")
    missed = []
    models = {}
    rows = []
    five_link = None
    for name, mode, values in _cases(n):
        label = f"{name} ({mode})"
        try:
            if name not in models:
                models[name] = MakeSuspensionModel(name)
            model = models[name]
            best, med, res = _time(
                lambda: RunKinematicSweep(model, values, mode, poses=False), reps)
            best_p, _, _ = _time(
                lambda: RunKinematicSweep(model, values, mode, poses=True), 2)
        except Exception as exc:              # a report: note the failure, go on
            print(f"{label}: sweep failed: {type(exc).__name__}: {exc}")
            missed.append(f"{label} failed")
            continue
        ms_best, ms_med = best / n * 1e3, med / n * 1e3
        ok = ms_best <= TARGET_MS
        if not ok:
            missed.append(f"{label} {ms_best:.3f} ms/point > {TARGET_MS}")
        rows.append((label, n, ms_best, ms_med, res.max_residual_m, best_p / n * 1e3, ok))
        if name == "five_link":
            five_link = (ms_best, ms_med, res.max_residual_m)

    hdr = (f"{'model (mode)':<36}{'points':>7}{'best':>9}{'median':>9}"
           f"{'max resid [m]':>15}{'target':>8}{'':>6}{'w/ poses':>10}")
    print()
    print(f"{'':<43}{'ms/point':^18}")
    print(hdr)
    print("-" * len(hdr))
    for label, pts, b, m, r, bp, ok in rows:
        print(f"{label:<36}{pts:>7}{b:>9.3f}{m:>9.3f}{r:>15.2e}{TARGET_MS:>8.1f}"
              f"{'PASS' if ok else 'FAIL':>6}{bp:>10.3f}")
    print("(w/ poses: best ms/point with poses=True, i.e. also the body poses; "
          "not part of the target)")

    if five_link is None:
        print("five_link sweep unavailable: no speed ratio")
        print("TARGETS MISSED: " + "; ".join(missed + ["speed ratio not measured"]))
        return 0

    # -- the seed's method on five_link, same travel values -----------------
    # Paired runs (Drake, baseline, Drake) so that both see the same machine
    # state; the Drake best is taken over these and the table's runs.
    model = models["five_link"]
    spec = model.spec
    travel = _cases(n)[1][2]
    z = spec.guided.origin[2] + travel          # z_N: the carrier origin = wheel centre
    drake = lambda: RunKinematicSweep(model, travel, "parallel", poses=False)
    base = lamat_f0_sweep(spec, z)               # warm-up
    t_base, t_drake, pair = [], [], []
    for _ in range(reps):
        d = []
        for k in range(3):
            t0 = time.perf_counter()
            if k == 1:
                base = lamat_f0_sweep(spec, z)
            else:
                drake()
            (t_base if k == 1 else d).append(time.perf_counter() - t0)
        t_drake += d
        pair.append(t_base[-1] / np.mean(d))
    lb, lm = min(t_base) / n * 1e3, statistics.median(t_base) / n * 1e3
    db = min(min(t_drake) / n * 1e3, five_link[0])
    ratio_best, ratio_med = lb / db, statistics.median(pair)
    ok = ratio_best >= TARGET_RATIO
    if not ok:
        missed.append(f"speed ratio {ratio_best:.1f}x < {TARGET_RATIO:g}x")
    print()
    print("Seed baseline (Lamat sec. 2.1: minimise F0 = sum_i (|A_i-B_i|^2 - l_i^2)^2, "
          "scipy BFGS, analytic gradient, warm start), five_link")
    print(f"  ms/point best {lb:.3f}  median {lm:.3f}   BFGS iterations/point "
          f"{base.iterations.mean():.1f}, F0 evaluations/point {base.evaluations.mean():.1f}, "
          f"converged {int(base.success.sum())}/{n}")
    print(f"  achieved max |d_i - l_i| = {base.max_closure_error_m:.2e} m "
          f"(Drake five_link max residual {five_link[2]:.2e} m)")
    print(f"  speed ratio baseline / Drake five_link: best/best {ratio_best:.1f}x "
          f"({lb:.3f} / {db:.3f} ms), median of {reps} paired runs {ratio_med:.1f}x   "
          f"target >= {TARGET_RATIO:g}x  {'PASS' if ok else 'FAIL'}")

    # -- agreement of the independent route with the Drake sweep ----------
    print()
    print("Baseline vs Drake sweep, max |difference| over the sweep:")
    for name in ("five_link", "five_link_lamat_variant"):
        m = models.get(name)
        if m is None:
            continue
        res = RunKinematicSweep(m, travel, "parallel", poses=True)
        b = base if name == "five_link" else \
            lamat_f0_sweep(m.spec, m.spec.guided.origin[2] + travel)
        d = _agreement(m, res, b)
        print(f"  {name:<25} wheel centre {d['wheel_centre_m']:.1e} m, carrier rotation "
              f"{d['rotation_rad']:.1e} rad, camber {d['camber_deg']:.1e} deg, "
              f"toe {d['toe_deg']:.1e} deg (baseline |d-l| {b.max_closure_error_m:.1e} m)")
    _batched_vs_exudyn(reps, missed)
    _build_times(reps, missed)
    print()
    print(f"end:   {_load()}")
    print("ALL TARGETS MET" if not missed else "TARGETS MISSED: " + "; ".join(missed))
    return 0


def _best_interleaved(fns, reps):
    """Best wall time [s] of each function over ``reps`` interleaved rounds
    (after one warm-up each), so all see the same machine state."""
    for f in fns:
        f()
    best = [np.inf] * len(fns)
    for _ in range(reps):
        for i, f in enumerate(fns):
            t0 = time.perf_counter()
            f()
            best[i] = min(best[i], time.perf_counter() - t0)
    return best


def _best_blocks(fns, rounds, block=5):
    """Steady-state time [s] of each function: in each of ``rounds``
    interleaved rounds every function runs ``block`` times in a row; the
    best of the calls after the first of each block.  Both solvers are
    measured the same way, as a study runs them (one sweep after another),
    while the interleaving shares the machine's load between them."""
    for f in fns:
        f()
    best = [np.inf] * len(fns)
    for _ in range(rounds):
        for i, f in enumerate(fns):
            f()
            for _ in range(block - 1):
                t0 = time.perf_counter()
                f()
                best[i] = min(best[i], time.perf_counter() - t0)
    return best


def _batched_vs_exudyn(reps, missed):
    """The batched solver against Exudyn on five_link, 1001 and 101 points."""
    print()
    print("Batched minimal-coordinate solver vs Exudyn (five_link, load-stepped SolveStatic, "
          "same five-rod geometry, same run)")
    try:
        from benchmarks.exudyn_five_link import ExudynFiveLink
        import exudyn
    except ImportError as exc:
        print(f"  Exudyn unavailable ({exc}); install the [bench] extra")
        missed.append("Exudyn not measured")
        return
    model = MakeSuspensionModel("five_link")
    ex = ExudynFiveLink(model.spec)
    k = max(reps, 30)
    print(f"  Exudyn {exudyn.__version__}; drake_susp RunKinematicSweep(solver='batched', "
          "poses=False), K&C columns and the plant's sampled residual check included")
    print(f"  steady: each solver 5 sweeps in a row, best of the last 4, {k} interleaved rounds "
          "(the target); after-plant: one call each, in turn with the plant route, best of "
          f"{k} (caches evicted by the Drake sweep before every call)")
    print(f"  {'points':>6}{'batched ms/pt':>15}{'Exudyn ms/pt':>14}{'Exudyn/batched':>16}"
          f"{'target':>8}{'':>6}{'after-plant':>13}{'drake ms/pt':>13}{'|dp| m':>10}{'|dR|':>10}")
    from drake_susp.kinematics import batched
    from drake_susp.kinematics.position import SolveOptions
    closure = batched.MinimalClosure(model.spec, "parallel")
    p0, R0, _, _ = batched.design_pose(model, SolveOptions())
    solve_only = {}
    for n, target in ((1001, TARGET_EXUDYN_1001), (101, TARGET_EXUDYN_101)):
        travel = np.linspace(-TRAVEL_MM, TRAVEL_MM, n) * 1e-3
        s = np.concatenate([[0.0], travel])
        run_batched = lambda: RunKinematicSweep(model, travel, poses=False, solver="batched")
        run_exudyn = lambda: ex.Sweep(travel)
        run_solve = lambda: batched.SolveMinimalSweep(closure, s, p0, R0)
        cb, td, ce = _best_interleaved(
            [run_batched, lambda: RunKinematicSweep(model, travel, poses=False, solver="drake"),
             run_exudyn], k)
        tb, te, ts = _best_blocks([run_batched, run_exudyn, run_solve], k)
        solve_only[n] = (ts, te)
        res = RunKinematicSweep(model, travel, poses=True, solver="batched")
        X = res.body_poses[model.guided]
        e = ex.Sweep(travel)
        dp = float(np.max(np.abs(X[:, :3, 3] - e.p)))
        dR = float(np.max(np.abs(X[:, :3, :3] - e.R)))
        ratio = te / tb
        ok = ratio >= target and dp < 1e-9
        if n == 1001 and tb / n * 1e3 > TARGET_BATCHED_MS:
            ok = False
            missed.append(f"batched 1001 points {tb / n * 1e3:.4f} ms/pt > {TARGET_BATCHED_MS}")
        if ratio < target:
            missed.append(f"{n} points {ratio:.2f}x Exudyn < {target:g}x")
        print(f"  {n:>6}{tb / n * 1e3:>15.4f}{te / n * 1e3:>14.4f}{ratio:>15.2f}x"
              f"{target:>7.1f}x{'PASS' if ok else 'FAIL':>6}{ce / cb:>12.2f}x"
              f"{td / n * 1e3:>13.4f}{dp:>10.1e}{dR:>10.1e}")
    print(f"  (target at 1001 points also <= {TARGET_BATCHED_MS} ms/pt; |dp|, |dR|: largest "
          "difference of the carrier position [m] and rotation-matrix entries from Exudyn's)")
    for n, (ts, te) in solve_only.items():
        print(f"  poses and tangents only (SolveMinimalSweep, no K&C columns, no plant check), "
              f"{n} points: {ts / n * 1e3:.4f} ms/pt, {te / ts:.2f}x Exudyn (not a target)")


def _build_times(reps, missed):
    """Model build from a data file: full (YAML + plant), and a variant of
    a parsed base file (hardpoints moved in memory)."""
    import yaml
    from drake_susp.kinematics.batched import MinimalClosure
    from drake_susp.suspension.loader import load_suspension, resolve_model_path
    from drake_susp.studies.variants import VariantSpec, parse_variable
    spec = load_suspension("five_link")
    path = resolve_model_path("five_link")
    var = [parse_variable(spec, "upper_front_chassis.x"), parse_variable(spec, "tierod_chassis.z")]
    delta = np.array([1e-3, -2e-3])
    k = max(reps, 50)
    full, parse, fast_yaml, variant, minimal = _best_interleaved(
        [lambda: MakeSuspensionModel("five_link"),
         lambda: load_suspension("five_link"),
         lambda: yaml.load(path.read_text(), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader)),
         lambda: MakeSuspensionModel(VariantSpec(spec, var, delta)),
         lambda: MinimalClosure(VariantSpec(spec, var, delta))], k)
    print()
    print(f"Model build from a data file (five_link, best of {k}, interleaved):")
    ok = full * 1e3 <= TARGET_BUILD_MS
    print(f"  cold: load_suspension + MakeSuspensionModel (YAML + plant)  {full * 1e3:7.3f} ms"
          f"   target <= {TARGET_BUILD_MS:g} ms  {'PASS' if ok else 'FAIL'}")
    print(f"    of which load_suspension                                 {parse * 1e3:7.3f} ms"
          f"  (PyYAML's own CSafeLoader on the text alone: {fast_yaml * 1e3:.3f} ms)")
    print(f"  variant of the parsed file + MakeSuspensionModel (plant)    {variant * 1e3:7.3f} ms")
    print(f"  variant + batched closure only (no plant; DOE, optimiser)   {minimal * 1e3:7.3f} ms")
    if not ok:
        missed.append(f"cold build {full * 1e3:.2f} ms > {TARGET_BUILD_MS:g} ms")


if __name__ == "__main__":
    main()
    sys.exit(0)
