"""Design of experiments on Dask: thousands of hardpoint variants, each a
batched kinematic sweep of a variant built in memory from the parsed data
file, summarised per K&C column; one Parquet row per variant.

* Designs: Latin hypercube (``lhs``), scrambled Sobol (``sobol``) or full
  factorial (``full``, ``levels`` per variable) on the box of the varied
  variables; deterministic given ``seed``.
* Work is cut into chunks of consecutive samples; every finished chunk is
  written to ``<out>.parts/chunk-NNNNN.parquet`` at once, so an interrupted
  run resumes (``resume``) without recomputing them; the parts are joined
  into ``out`` at the end and removed.  A fingerprint of the study (model
  file, variables, design, seed, sweep) guards resuming a different study.
* A variant that does not close over the sweep (or turns singular) is a
  row with ``status`` 'failed' and its ``reason``; the run goes on.
* Runs on a ``LocalCluster`` by default, or on any Dask cluster given its
  scheduler address.

Columns: ``sample``; ``d_<variable>_mm`` (the change from design);
``status``, ``reason``; per K&C column ``<col>__min``, ``<col>__max``,
``<col>__design`` (at the design ride height) and ``<col>__rate`` (its exact
derivative with respect to travel there, column unit per mm).
"""

import hashlib
import json
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from drake_susp.core.errors import UsageError
from drake_susp.studies.sensitivity import VariantSweeps
from drake_susp.studies.variants import parse_bounds

__all__ = ["DESIGNS", "MakeDesign", "EvaluateChunk", "DoeResult", "RunDoe",
           "ConnectScheduler", "check_bounds"]

DESIGNS = ("lhs", "sobol", "full")
_SKIP = ("jacobian_rcond", "residual_m")
#: Largest number of variants a study accepts.
MAX_SAMPLES = 10_000_000


def MakeDesign(n_vars, samples, design="lhs", seed=0, levels=3):
    """Unit-cube samples (M, n_vars): ``samples`` points of a Latin
    hypercube or scrambled Sobol sequence, or the ``levels``^n_vars grid of
    a full factorial (``samples`` ignored)."""
    from scipy.stats import qmc
    if design not in DESIGNS:
        raise UsageError(f"--design '{design}' is not one of {DESIGNS}")
    if n_vars < 1:
        raise UsageError("empty design: nothing to vary (give --vary)")
    if design == "full":
        if levels < 2:
            raise UsageError("--levels must be at least 2 for a full factorial")
        if levels ** n_vars > MAX_SAMPLES:
            raise UsageError(f"a full factorial of {n_vars} variables at {levels} levels has "
                             f"{levels ** n_vars} points (more than {MAX_SAMPLES})")
        g = np.linspace(0.0, 1.0, levels)
        return np.stack(np.meshgrid(*[g] * n_vars, indexing="ij"), -1).reshape(-1, n_vars)
    if samples < 1:
        raise UsageError(f"empty design: --samples {samples}")
    if samples > MAX_SAMPLES:
        raise UsageError(f"--samples {samples}: more than {MAX_SAMPLES}")
    if design == "lhs":
        return qmc.LatinHypercube(d=n_vars, seed=seed).random(samples)
    import warnings
    with warnings.catch_warnings():                 # n not a power of 2: balance warning
        warnings.simplefilter("ignore")
        return qmc.Sobol(d=n_vars, scramble=True, seed=seed).random(samples)


def EvaluateChunk(spec, values, mode, variables, deltas, start):
    """Rows (column -> array) for the variants ``deltas`` (K, V) [m],
    numbered from ``start``.  Pure: runs on a Dask worker."""
    K = len(deltas)
    rows = {"sample": np.arange(start, start + K)}
    for j, v in enumerate(variables):
        rows[f"d_{v.label}_mm"] = deltas[:, j] * 1e3
    i0 = int(np.argmin(np.abs(values)))
    cols, rates, errors = VariantSweeps(spec, values, mode, variables, deltas,
                                        design_rate=True, stacked=True)
    status = ["failed" if e is not None else "ok" for e in errors]
    reason = ["" if e is None else " ".join(str(e).split())[:300] for e in errors]
    stats = {}
    scale = np.pi / 180 if mode == "roll" else 1e-3
    with np.errstate(all="ignore"):
        import warnings
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)       # all-NaN rows
            for c, x in (cols or {}).items():
                if c in _SKIP or c.startswith(("travel_mm", "roll_deg")):
                    continue
                stats[c] = np.column_stack([np.nanmin(x, axis=1), np.nanmax(x, axis=1),
                                            x[:, i0], rates[c] * scale])
    rows["status"] = np.array(status)
    rows["reason"] = np.array(reason)
    for c, a in stats.items():
        for i, name in enumerate(("min", "max", "design", "rate")):
            rows[f"{c}__{name}"] = a[:, i]
    return rows


def check_bounds(spec, values, mode, variables, bounds):
    """Refuse bounds at which the model does not assemble at the design
    point or close over the sweep: each variable alone at its lower and
    upper bound (UsageError naming it)."""
    n = len(variables)
    D = np.zeros((2 * n + 1, n))
    for j in range(n):
        D[2 * j + 1, j], D[2 * j + 2, j] = bounds[j]
    results = VariantSweeps(spec, values, mode, variables, D)
    if isinstance(results[0], Exception):
        raise UsageError(f"{spec.source_file}: the design does not close over the sweep "
                         f"({' '.join(str(results[0]).split())})")
    for k, r in enumerate(results[1:]):
        if isinstance(r, Exception):
            j, b = k // 2, bounds[k // 2][k % 2]
            raise UsageError(f"--vary {variables[j].label}: at {b * 1e3:+g} mm the model does "
                             f"not assemble over the sweep ({' '.join(str(r).split())})")


@dataclass
class DoeResult:
    """``path`` of the Parquet file; ``rows`` variants, ``failed`` of them;
    ``computed``/``reused`` chunks; ``seconds`` of evaluation (after the
    cluster is up) and ``variants_per_s``."""
    path: Path
    rows: int
    failed: int
    computed: int
    reused: int
    seconds: float
    variants_per_s: float


def ConnectScheduler(address, timeout=5.0):
    """A distributed Client on the scheduler at ``address``; UsageError if
    it cannot be reached within ``timeout`` seconds."""
    from distributed import Client
    try:
        return Client(address, timeout=f"{timeout}s")
    except (OSError, TimeoutError) as exc:
        raise UsageError(f"--scheduler {address}: cannot reach a Dask scheduler within "
                         f"{timeout:g} s ({type(exc).__name__})") from None
    except ValueError as exc:
        raise UsageError(f"--scheduler {address}: {exc}") from None


def _fingerprint(spec, vary, design, samples, seed, levels, values, mode, chunk):
    text = Path(spec.source_file).read_bytes() if Path(spec.source_file).is_file() else b""
    key = json.dumps({"model": hashlib.sha256(text).hexdigest(), "vary": vary,
                      "design": design, "samples": samples, "seed": seed, "levels": levels,
                      "values": [float(v) for v in values], "mode": mode, "chunk": chunk},
                     sort_keys=True)
    return hashlib.sha256(key.encode()).hexdigest()[:16]


def RunDoe(spec, vary, out, samples=1000, design="lhs", seed=0, levels=3, values=None,
           mode="parallel", scheduler=None, workers=2, chunk=200, resume=False,
           overwrite=False, progress=None):
    """Run the study and write ``out`` (Parquet).  ``vary``: texts
    'hardpoint.axis=±d' or '=lo:hi' [mm]; ``values``: sweep [m] (default
    -80..80 mm, 101 points).  Returns a DoeResult."""
    import pyarrow.parquet as pq

    out = Path(out)
    if out.suffix != ".parquet":
        raise UsageError(f"--out {out}: expected a .parquet file")
    if resume and overwrite:
        raise UsageError("give --resume or --overwrite, not both")
    if chunk < 1 or workers < 1:
        raise UsageError("--chunk and --workers must be at least 1")
    values = np.linspace(-0.08, 0.08, 101) if values is None else np.asarray(values, float)
    parsed = [parse_bounds(spec, t) for t in vary]
    if not parsed:
        raise UsageError("empty design: nothing to vary (give --vary)")
    variables = [p[0] for p in parsed]
    if len({v.label for v in variables}) != len(variables):
        raise UsageError("a design variable is given twice in --vary")
    bounds = np.array([(lo, hi) for _, lo, hi in parsed])
    unit = MakeDesign(len(variables), samples, design, seed, levels)
    deltas = bounds[:, 0] + unit * (bounds[:, 1] - bounds[:, 0])
    fp = _fingerprint(spec, list(vary), design, samples, seed, levels, values, mode, chunk)
    parts = out.with_name(out.name + ".parts")
    if out.exists() or parts.exists():
        if not (resume or overwrite):
            raise UsageError(f"{out if out.exists() else parts}: exists; give --resume to "
                             "continue it or --overwrite to replace it")
        if overwrite:
            import shutil
            shutil.rmtree(parts, ignore_errors=True)
            out.unlink(missing_ok=True)
        elif out.exists():
            meta = pq.read_schema(out).metadata or {}
            if meta.get(b"drake_susp_doe") != fp.encode():
                raise UsageError(f"{out}: written by a different study (model, --vary, design, "
                                 "seed or travel differ); use --overwrite")
            table = pq.read_table(out)
            failed = int(np.sum(np.asarray(table["status"]) == "failed"))
            return DoeResult(out, table.num_rows, failed, 0, -(-len(deltas) // chunk), 0.0, 0.0)
    check_bounds(spec, values, mode, variables, bounds)
    fresh = not parts.exists()
    parts.mkdir(parents=True, exist_ok=True)
    try:
        return _run(spec, values, mode, variables, deltas, parts, out, fp, chunk, scheduler,
                    workers, progress, vary, design, seed)
    except BaseException:
        # leave resumable chunks; remove a parts directory that holds none
        if fresh and not any(parts.glob("chunk-*.parquet")):
            import shutil
            shutil.rmtree(parts, ignore_errors=True)
        raise


def _run(spec, values, mode, variables, deltas, parts, out, fp, chunk, scheduler, workers,
         progress, vary, design, seed):
    import pyarrow as pa
    import pyarrow.parquet as pq
    stamp = parts / "study.json"
    if stamp.exists() and json.loads(stamp.read_text()).get("fingerprint") != fp:
        raise UsageError(f"{parts}: partial results of a different study; use --overwrite")
    stamp.write_text(json.dumps({"fingerprint": fp}))
    starts = list(range(0, len(deltas), chunk))
    todo = [s for s in starts if not (parts / f"chunk-{s:09d}.parquet").exists()]
    client = cluster = None
    t0 = time.perf_counter()
    try:
        if todo:
            if scheduler:
                client = ConnectScheduler(scheduler)
            else:
                from distributed import Client, LocalCluster
                cluster = LocalCluster(n_workers=workers, threads_per_worker=1,
                                       processes=True, dashboard_address=None)
                client = Client(cluster)
            spec_f = client.scatter(spec, broadcast=True)
            t0 = time.perf_counter()
            futures = {client.submit(EvaluateChunk, spec_f, values, mode, variables,
                                     deltas[s:s + chunk], s, pure=False): s for s in todo}
            from distributed import as_completed
            done = 0
            for fut in as_completed(futures):
                s = futures[fut]
                rows = fut.result()
                tmp = parts / f".chunk-{s:09d}.tmp"
                pq.write_table(pa.table(rows), tmp)
                tmp.rename(parts / f"chunk-{s:09d}.parquet")
                done += 1
                if progress is not None:
                    progress(done, len(todo))
        seconds = time.perf_counter() - t0
    finally:
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()
    tables = [pq.read_table(parts / f"chunk-{s:09d}.parquet") for s in starts]
    table = pa.concat_tables(tables, promote_options="default")
    table = table.replace_schema_metadata({"drake_susp_doe": fp,
                                           "model": spec.name,
                                           "vary": json.dumps(list(vary)),
                                           "design": design, "seed": str(seed)})
    tmp = out.with_name(f".{out.name}.tmp")
    pq.write_table(table, tmp)
    tmp.rename(out)
    import shutil
    shutil.rmtree(parts, ignore_errors=True)
    n_new = sum(min(chunk, len(deltas) - s) for s in todo)
    failed = int(np.sum(np.asarray(table["status"]) == "failed"))
    return DoeResult(out, table.num_rows, failed, len(todo), len(starts) - len(todo),
                     seconds, n_new / seconds if seconds > 0 else 0.0)
