"""Benchmark of the modal pipeline on the 17-DOF Kunchev-Pavlov Fig. 6 model.

Measures, in one process:
  1. data file -> Drake plant build -> static equilibrium -> exact
     linearisation (AutoDiff K, B; Drake Linearize A) -> eigen (+ labels),
     i.e. ComputeModes(file, closed_form_check=False); target < 0.5 s;
  2. the eigen step alone (modes.solve_eigenproblems on the Drake matrices:
     eigh(K, M), the eigenvalues of the 34x34 A and their pairing to the
     undamped modes) against plain scipy.linalg.eig(C, M) on the
     closed-form matrices of the same model. Target: within 2x. This is the
     target ratio; the other ratios are printed for information.

Prints the timings, the ratios and PASS/FAIL. Run:
    python benchmarks/modal.py
"""

import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

import numpy as np  # noqa: E402
import scipy.linalg  # noqa: E402

from drake_susp.vehicle import ComputeModes, closed_form_matrices  # noqa: E402
from drake_susp.vehicle.modes import solve_eigenproblems  # noqa: E402
from drake_susp.vehicle.params import DATA_DIR, load_vehicle_parameters  # noqa: E402

PIPELINE_TARGET_S = 0.5
EIGEN_RATIO_TARGET = 2.0


def _best(fn, repeat=7, number=200):
    """Best-of-`repeat` mean time of `number` calls [s]."""
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        times.append((time.perf_counter() - t0) / number)
    return min(times)


def main():
    path = DATA_DIR / "kunchev_fig6.yaml"
    runs = []
    for _ in range(5):
        t0 = time.perf_counter()
        r = ComputeModes(path, closed_form_check=False)
        runs.append(time.perf_counter() - t0)
    cold, warm = runs[0], statistics.median(runs[1:])
    print(f"model: {path.name}, DOF {r.num_dof}")
    print(f"pipeline (file -> build -> equilibrium -> linearise -> eigen): "
          f"first {1e3 * cold:.1f} ms, median of next {len(runs) - 1}: {1e3 * warm:.1f} ms")
    for k, v in r.timings.items():
        print(f"    {k:24s} {1e3 * v:8.2f} ms")
    ok1 = max(cold, warm) < PIPELINE_TARGET_S
    print(f"  target < {PIPELINE_TARGET_S} s: {'PASS' if ok1 else 'FAIL'}")

    lm = r.linear_model
    M, K, A = lm.M, 0.5 * (lm.K + lm.K.T), lm.A
    cf = closed_form_matrices(load_vehicle_parameters(path))
    n = cf.M.shape[0]
    Minv = np.linalg.inv(cf.M)
    A_cf = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ cf.C, -Minv @ cf.B]])

    B = lm.B
    t_step = _best(lambda: solve_eigenproblems(M, K, B, A))
    t_eig = _best(lambda: scipy.linalg.eig(cf.C, cf.M))
    t_und = _best(lambda: scipy.linalg.eigh(K, M, check_finite=False))
    t_old = _best(lambda: (scipy.linalg.eigh(K, M, check_finite=False),
                           scipy.linalg.eig(A, check_finite=False)))
    ratio = t_step / t_eig
    print(f"eigen step, Drake matrices (eigh(K, M) + eigvals(A) + pairing) {1e6 * t_step:8.1f} us")
    print(f"scipy.linalg.eig(C, M), closed-form matrices                 {1e6 * t_eig:8.1f} us")
    print(f"  TARGET RATIO eigen step / scipy eig(C, M) = {ratio:.2f} "
          f"(target <= {EIGEN_RATIO_TARGET})")
    print("  for information:")
    print(f"    eigh(K, M) alone                          {1e6 * t_und:8.1f} us  "
          f"ratio {t_und / t_eig:.2f}")
    print(f"    eigh(K, M) + eig(A) with eigenvectors     {1e6 * t_old:8.1f} us  "
          f"ratio {t_old / t_eig:.2f}")
    ok2 = ratio <= EIGEN_RATIO_TARGET
    print(f"  eigen step target: {'PASS' if ok2 else 'FAIL'}")
    print("OVERALL:", "PASS" if ok1 and ok2 else "FAIL")
    return 0 if ok1 and ok2 else 1


if __name__ == "__main__":
    sys.exit(main())
