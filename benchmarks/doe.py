"""DOE throughput: variants per second on a local Dask cluster with 1 and 2
worker processes, 101-point five_link sweeps, each variant built from the
parsed data file with perturbed hardpoints (no YAML parse, no plant), its
design pose assembled, swept, and summarised (min, max, design value and
exact travel rate of every K&C column).  The time runs from the first task
submitted to the last chunk written (cluster start-up excluded, printed
apart).  A report: exit status 0; the last line is "ALL TARGETS MET" or
"TARGETS MISSED: ...".

    python benchmarks/doe.py [--samples 3000]
"""

import argparse
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

import numpy as np  # noqa: E402

from drake_susp.studies.doe import EvaluateChunk, MakeDesign, RunDoe  # noqa: E402
from drake_susp.studies.variants import parse_bounds  # noqa: E402
from drake_susp.suspension.loader import load_suspension  # noqa: E402

#: Variants per second on 2 local workers.
TARGET = 300.0
VARY = ["upper_front_chassis.z=±5", "lateral_chassis.z=±5", "tierod_chassis.z=±5",
        "tierod_upright.z=±5", "trailing_chassis.y=±5"]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=3000)
    ap.add_argument("--chunk", type=int, default=100)
    args = ap.parse_args(argv)
    spec = load_suspension("five_link")
    values = np.linspace(-0.08, 0.08, 101)
    print(f"DOE benchmark: five_link, {len(VARY)} hardpoint coordinates ±5 mm, LHS, "
          f"{args.samples} variants, 101-point sweeps, chunks of {args.chunk}")
    print("load average %.2f %.2f %.2f (%d cores)" % (os.getloadavg() + (os.cpu_count(),)))
    # in-process reference: one core, no Dask
    variables = [parse_bounds(spec, t)[0] for t in VARY]
    d = (MakeDesign(len(VARY), 200, "lhs", 1) - 0.5) * 0.01
    EvaluateChunk(spec, values, "parallel", variables, d[:10], 0)
    t0 = time.perf_counter()
    EvaluateChunk(spec, values, "parallel", variables, d, 0)
    serial = len(d) / (time.perf_counter() - t0)
    print(f"  one process, no Dask:   {serial:7.0f} variants/s")
    rates = {}
    tmp = Path(tempfile.mkdtemp(prefix="doe_bench_"))
    try:
        for workers in (1, 2):
            out = tmp / f"w{workers}.parquet"
            t0 = time.perf_counter()
            res = RunDoe(spec, VARY, out, args.samples, "lhs", 7, values=values,
                         workers=workers, chunk=args.chunk)
            total = time.perf_counter() - t0
            rates[workers] = res.variants_per_s
            print(f"  LocalCluster {workers} worker{'s' if workers > 1 else ' '}: "
                  f"{res.variants_per_s:7.0f} variants/s ({res.rows} rows, {res.failed} failed; "
                  f"{res.seconds:.2f} s computing, {total - res.seconds:.2f} s cluster start-up "
                  "and Parquet)")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    scaling = rates[2] / rates[1]
    ok = rates[2] >= TARGET
    print(f"  scaling 1 -> 2 workers: {scaling:.2f}x")
    print(f"  2 workers {rates[2]:.0f} variants/s, target >= {TARGET:g}  "
          f"{'PASS' if ok else 'FAIL'}")
    print("load average %.2f %.2f %.2f" % os.getloadavg())
    print("ALL TARGETS MET" if ok else
          f"TARGETS MISSED: {rates[2]:.0f} variants/s on 2 workers < {TARGET:g}")
    return 0


if __name__ == "__main__":
    main()
    sys.exit(0)
