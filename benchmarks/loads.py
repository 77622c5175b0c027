"""Joint-loads benchmark: inverse dynamics along a 1001-sample motion
(z = 80 mm sin(5 t), one period) for the MacPherson and the five-link, in
ms per sample, against a plain ``numpy.linalg.lstsq`` solve of the same
equations [B, J_c^T] [u; lambda] = ID(q, v, vdot) in the same run, with
the springs preloaded to the vertical load case (``PreloadModel``, as the
CLI does by default); then the MacPherson's peak reaction at each of
Fallah's joints under that motion.  A report: the exit status is 0 regardless; the last line is "ALL TARGETS
MET" or "TARGETS MISSED: ...".

    python benchmarks/loads.py        # options: --repeats N, --samples N
"""

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from benchmarks.kinematics import _load, _time                                 # noqa: E402
from drake_susp.kinematics.motion import RunMotionAnalysis, sinusoidal_travel  # noqa: E402
from drake_susp.loads import ComputeJointLoads, PreloadModel, fallah_columns    # noqa: E402
from drake_susp.suspension.model import MakeSuspensionModel                    # noqa: E402

#: ms per sample of ComputeJointLoads on a 1001-sample motion.
TARGET_MS = 0.2
MODELS = ("macpherson_405", "five_link")


def _lstsq(A, b):
    return np.array([np.linalg.lstsq(A[n], b[n], rcond=None)[0] for n in range(len(A))])


def _ours(A, b):
    """The solver's stage: batched inverse, exact 1-norm condition check."""
    Ainv = np.linalg.inv(A)
    rcond = 1.0 / (np.abs(A).sum(axis=1).max(axis=1) * np.abs(Ainv).sum(axis=1).max(axis=1))
    assert np.all(rcond > 1e-10)
    return np.einsum("nij,nj->ni", Ainv, b)


def _peaks(res, spec):
    """One line per Fallah joint: peak |F|, where, peak components."""
    cols = fallah_columns(res, spec)
    t, z = res.t_s, res.travel_m * 1e3
    lines = []
    for j in ("A0", "A", "B0", "B", "C0", "C", "J"):
        F = np.column_stack([cols[f"{j}_F{a}_N"] for a in "xyz"])
        n = int(np.argmax(np.linalg.norm(F, axis=1)))
        comp = ", ".join(f"{np.abs(F[:, i]).max():.1f}" for i in range(3))
        extra = (f"; |M_x| {np.abs(cols['A0_Mx_Nm']).max():.1f} N m, |M_z| "
                 f"{np.abs(cols['A0_Mz_Nm']).max():.1f} N m") if j == "A0" else ""
        lines.append(f"{j:<3} peak |F| {np.linalg.norm(F[n]):8.1f} N at t = {t[n]:.3f} s, "
                     f"z = {z[n]:+.1f} mm; peak |F_x|, |F_y|, |F_z| {comp} N{extra}")
    for key in ("spring_force_N", "damper_force_N", "F_R_N"):
        lines.append(f"{key}: {cols[key].min():.1f} .. {cols[key].max():.1f}")
    lines.append(f"R_C0_Nm: <= {cols['R_C0_Nm'].max():.4f}; steering rack force: <= "
                 f"{np.abs(res.lock_force_N).max():.1f} N")
    return lines


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--samples", type=int, default=1001)
    args = ap.parse_args(argv)
    n, reps = args.samples, args.repeats
    print(f"Joint-loads benchmark: {n} samples of z = 80 mm sin(5 t) over one period, best of "
          f"{reps} and median after a warm-up; the motion (kinematics) is computed once, "
          f"untimed in the target")
    print(f"start: {_load()}")
    t = np.linspace(0.0, 2 * np.pi / 5, n)
    z = sinusoidal_travel(t, 0.08, 5.0)
    missed, rows = [], []
    for name in MODELS:
        model = MakeSuspensionModel(name)
        kin_best, _, motion = _time(lambda: RunMotionAnalysis(model, t, *z, points=False), 2)
        model, _ = PreloadModel(model)
        best, med, res = _time(lambda: ComputeJointLoads(model, motion, keep_system=True), reps)
        if name == "macpherson_405":
            peaks = _peaks(res, model.spec)
        A, b = res.system
        ls_best, ls_med, x_ls = _time(lambda: _lstsq(A, b), reps)
        our_best, our_med, x = _time(lambda: _ours(A, b), reps)
        agree = float(np.abs(x_ls - x).max() / np.abs(x).max())
        ms, ms_med = best / n * 1e3, med / n * 1e3
        ok = ms <= TARGET_MS
        if not ok:
            missed.append(f"{name} {ms:.3f} ms/sample > {TARGET_MS}")
        rows.append((name, ms, ms_med, our_best / n * 1e3, ls_best / n * 1e3,
                     (best - our_best + ls_best) / n * 1e3, agree, kin_best / n * 1e3, ok))
    hdr = (f"{'model':<16}{'loads best':>11}{'median':>9}{'solve':>9}{'lstsq':>9}"
           f"{'loads w/ lstsq':>16}{'lstsq/solve':>12}{'agree':>10}{'kinematics':>12}"
           f"{'total':>8}{'target':>8}{'':>6}")
    print()
    print(f"{'':<16}{'ms per sample':^60}")
    print(hdr)
    print("-" * len(hdr))
    for name, ms, med, solve, ls, with_ls, agree, kin, ok in rows:
        print(f"{name:<16}{ms:>11.4f}{med:>9.4f}{solve:>9.4f}{ls:>9.4f}{with_ls:>16.4f}"
              f"{ls / solve:>11.1f}x{agree:>10.1e}{kin:>12.4f}{ms + kin:>8.4f}{TARGET_MS:>8.2f}"
              f"{'PASS' if ok else 'FAIL':>6}")
    print()
    print("loads: ComputeJointLoads given the motion (Drake inverse dynamics, constraint "
          "Jacobians, batched solve with the singularity check, joint wrenches); solve: its "
          "linear-solve stage (batched inverse with the exact 1-norm condition check); lstsq: numpy.linalg.lstsq per "
          "sample on the same systems; loads w/ lstsq: the whole computation with lstsq in "
          "place of the solve stage; agree: max |x_lstsq - x| / max |x|; kinematics: "
          "RunMotionAnalysis(..., points=False), the loop-closed q, v, vdot (not part of the "
          "target); total: kinematics + loads, for information.")
    print()
    print("macpherson_405 peaks (springs preloaded to the vertical load case), forces on the "
          "outboard body, world axes:")
    for line in peaks:
        print("  " + line)
    print(f"end: {_load()}")
    print("ALL TARGETS MET" if not missed else "TARGETS MISSED: " + "; ".join(missed))
    return 0


if __name__ == "__main__":
    sys.exit(main())
