"""Whole-process start-up of the kinematics command against bare pydrake.

Measures, in one run and alternating the two so that machine load hits
both alike:
  baseline: ``python -c "import pydrake.multibody.plant"``;
  command:  ``drake-susp kinematics five_link --travel=-80:80:1 --csv out.csv``
            (the installed console script next to this interpreter, else
            ``python -m drake_susp.cli.main``).
Each is run ``--repeat`` times (default 9) after one warm-up of each (file
cache); the medians of wall-clock and CPU time and their ratios are
printed, PASS if the wall-clock ratio is within 2x. Run:
    python benchmarks/startup.py [--repeat N]
"""

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

TARGET_RATIO = 2.0
ROOT = Path(__file__).resolve().parent.parent


def _time(cmd, env):
    """(wall, CPU) seconds of one whole process; CPU = user + system."""
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, env=env, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=9)
    a = ap.parse_args(argv)
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    with tempfile.TemporaryDirectory() as tmp:
        out = str(Path(tmp) / "out.csv")
        base = [sys.executable, "-c", "import pydrake.multibody.plant"]
        script = Path(sys.executable).parent / "drake-susp"
        entry = [str(script)] if script.exists() else [sys.executable, "-m", "drake_susp.cli.main"]
        cmd = entry + ["kinematics", "five_link", "--travel=-80:80:1", "--csv", out]
        _time(base, env), _time(cmd, env)          # warm the file cache
        tb, tc = [], []
        for _ in range(a.repeat):
            tb.append(_time(base, env))
            tc.append(_time(cmd, env))
    wb, wc = [statistics.median(t[0] for t in ts) for ts in (tb, tc)]
    cb, cc = [statistics.median(t[1] for t in ts) for ts in (tb, tc)]
    print(f"bare 'import pydrake.multibody.plant': median wall {wb * 1e3:7.1f} ms, "
          f"CPU {cb * 1e3:7.1f} ms ({a.repeat} runs)")
    print(f"'drake-susp kinematics five_link --travel=-80:80:1 --csv out.csv': median wall "
          f"{wc * 1e3:7.1f} ms, CPU {cc * 1e3:7.1f} ms ({a.repeat} runs)")
    ratio = wc / wb
    print(f"CPU-time ratio {cc / cb:.2f}x (for information: less sensitive to other load)")
    ok = ratio <= TARGET_RATIO
    print(f"wall-clock ratio {ratio:.2f}x, target <= {TARGET_RATIO:g}x: {'PASS' if ok else 'FAIL'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
