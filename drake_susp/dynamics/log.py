"""Fixed-rate signal logging and reloadable simulation logs.

Logging: :func:`LogSignals` attaches ``VectorLogSink`` systems with a
publish period (default 1 ms = 1 kHz) to output ports, so samples fall on
t = k·dt whatever steps the integrator takes; :meth:`SignalLogger.Extract`
turns them into named columns.

Files: :func:`WriteSimulationLog` writes, in one all-or-nothing step
(``core.io.staged_outputs``),
  * ``log.csv``: a header ``t_s,<name>,...`` (every name carries its unit,
    e.g. ``body_z_m``, ``tyre_force_FL_N``) and one row per sample, 9
    significant digits;
  * ``log.json``: the metadata (model, data-file SHA-256, parameters, road,
    dt, integrator, Drake and drake-susp versions, wall time) and the
    column list.
:func:`LoadSimulationLog` reads both back into a :class:`SimulationLog`.
The same inputs give the same log.csv byte for byte; log.json differs
only in ``wall_time_s``.
"""

from dataclasses import dataclass, field
import hashlib
import json
import math
from pathlib import Path

import numpy as np

from drake_susp.core.errors import SuspensionDataError, UsageError
from drake_susp.core.io import staged_outputs
from drake_susp.core.tables import columns_csv_text, to_jsonable

__all__ = [
    "DEFAULT_LOG_RATE_HZ",
    "LOG_CSV",
    "LOG_JSON",
    "SignalLogger",
    "LogSignals",
    "SimulationLog",
    "run_metadata",
    "file_sha256",
    "WriteSimulationLog",
    "LoadSimulationLog",
]

#: Default logging rate [Hz].
DEFAULT_LOG_RATE_HZ = 1000.0
LOG_CSV = "log.csv"
LOG_JSON = "log.json"
_FORMAT = "%.9g"


def _check_period(period_s):
    if not (isinstance(period_s, (int, float)) and math.isfinite(period_s) and period_s > 0):
        raise UsageError(f"log period: must be a finite number > 0 s, got {period_s}")
    return float(period_s)


@dataclass
class SignalLogger:
    """VectorLogSinks of named signals (made by :func:`LogSignals`).

    Attributes:
        period_s: publish period [s].
        sinks: list of (VectorLogSink, column names, row indices).
    """

    period_s: float
    sinks: list = field(default_factory=list)

    def Extract(self, root_context):
        """(t_s (n,), columns dict name -> (n,)) from a simulated context.
        Samples are at t = k·period (a duplicate forced publish at t = 0 is
        dropped)."""
        t_ref, cols = None, {}
        for sink, names, rows in self.sinks:
            log = sink.FindLog(root_context)
            t = np.asarray(log.sample_times())
            data = np.asarray(log.data())
            keep = np.concatenate(([True], np.diff(t) > 0.5 * self.period_s)) if t.size else t
            t, data = t[keep], data[:, keep]
            if t_ref is None:
                t_ref = t
            elif t.size != t_ref.size or np.any(t != t_ref):
                raise RuntimeError("internal: loggers sampled at different times")
            for name, r in zip(names, rows):
                cols[name] = data[r].copy()
        return (np.zeros(0) if t_ref is None else t_ref), cols


def LogSignals(builder, signals, period_s=1.0 / DEFAULT_LOG_RATE_HZ, logger=None):
    """Log output ports at a fixed rate.

    Args:
        builder: the DiagramBuilder holding the ports' systems.
        signals: sequence of (OutputPort, names) with one name per entry of
            the port's vector (None skips an entry); names carry units.
        period_s: publish period [s] (1 ms: 1 kHz).
        logger: an existing SignalLogger to extend (same period).
    Returns: the SignalLogger.
    """
    from pydrake.systems.primitives import LogVectorOutput

    period_s = _check_period(period_s)
    logger = logger or SignalLogger(period_s)
    if logger.period_s != period_s:
        raise UsageError("LogSignals: one period per logger")
    for port, names in signals:
        names = list(names)
        if len(names) != port.size():
            raise UsageError(f"LogSignals: {len(names)} names for a port of size {port.size()}")
        rows = [i for i, n in enumerate(names) if n is not None]
        sink = LogVectorOutput(port, builder, period_s)
        logger.sinks.append((sink, [names[i] for i in rows], rows))
    return logger


def file_sha256(path):
    """SHA-256 hex digest of a file (None for no file)."""
    if path is None:
        return None
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 16), b""):
            h.update(chunk)
    return h.hexdigest()


def _versions():
    from importlib import metadata

    out = {}
    for dist in ("drake", "drake-susp", "numpy"):
        try:
            out[dist] = metadata.version(dist)
        except metadata.PackageNotFoundError:
            out[dist] = None
    return out


def run_metadata(model, data_file=None, parameters=None, road=None, dt_s=None,
                 integrator=None, wall_time_s=None, **extra):
    """Metadata dict for log.json.

    Args:
        model: model name.
        data_file: path of the data file (hashed with SHA-256).
        parameters: dict of run parameters (speed, duration, ...; SI).
        road: RoadSpec (its fields) or text.
        dt_s: logging period [s].
        integrator: dict (name, accuracy, max step, fixed step, ...).
        wall_time_s: wall-clock time of the simulation [s].
        extra: more keys (JSON-ready).
    """
    if hasattr(road, "to_dict"):
        road = road.to_dict()
    meta = {
        "model": str(model),
        "data_file": None if data_file is None else str(data_file),
        "data_file_sha256": file_sha256(data_file),
        "parameters": parameters or {},
        "road": road,
        "dt_s": dt_s,
        "integrator": integrator or {},
        "versions": _versions(),
        "wall_time_s": wall_time_s,
    }
    meta.update(extra)
    return meta


@dataclass
class SimulationLog:
    """Uniformly sampled signals of one simulation.

    Attributes:
        t_s: sample times [s] (n,).
        columns: name -> (n,) array; every name ends in its unit
            (``_m``, ``_mps``, ``_mps2``, ``_N``, ``_rad``, ``_1`` for flags).
        metadata: see :func:`run_metadata`.
    """

    t_s: np.ndarray
    columns: dict
    metadata: dict = field(default_factory=dict)

    @property
    def dt_s(self):
        return float(self.t_s[1] - self.t_s[0]) if self.t_s.size > 1 else math.nan

    def __getitem__(self, name):
        return self.columns[name]


def _csv_text(log):
    names = ["t_s"] + list(log.columns)
    if len(set(names)) != len(names):
        raise UsageError("SimulationLog: duplicate column names")
    return columns_csv_text({"t_s": log.t_s, **log.columns}, _FORMAT)


def WriteSimulationLog(log, out_dir, extra_files=None):
    """Write log.csv and log.json (and ``extra_files``) into ``out_dir``.

    ``extra_files``: optional dict file name -> callable(path) that writes
    that file (summary.json, plots...), staged with the log so that a
    failure anywhere leaves no partial output. Returns the dict name ->
    final path. Raises OSError naming the folder when it cannot be written.
    """
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise OSError(f"cannot write {out}: not a directory")
    names = [LOG_CSV, LOG_JSON] + list(extra_files or {})
    paths = {n: out / n for n in names}
    n = int(np.asarray(log.t_s).size)
    for k, v in log.columns.items():
        if np.asarray(v).shape != (n,):
            raise UsageError(f"SimulationLog: column {k} has shape {np.shape(v)}, need ({n},)")
    meta = dict(to_jsonable(log.metadata))
    meta["columns"] = ["t_s"] + list(log.columns)
    meta["num_samples"] = n
    with staged_outputs(*paths.values()) as tmp:
        tmp[str(paths[LOG_CSV])].write_text(_csv_text(log))
        tmp[str(paths[LOG_JSON])].write_text(json.dumps(meta, indent=2, sort_keys=True) + "\n")
        for name, writer in (extra_files or {}).items():
            writer(tmp[str(paths[name])])
    return paths


def LoadSimulationLog(directory):
    """Read a log written by :func:`WriteSimulationLog`; returns the
    :class:`SimulationLog` (arrays as written, to 9 significant digits).
    Raises SuspensionDataError naming the file for a missing or malformed log."""
    d = Path(directory)
    csv, js = d / LOG_CSV, d / LOG_JSON
    for p in (csv, js):
        if not p.is_file():
            raise SuspensionDataError(p, "file", "missing (not a simulation log folder)")
    try:
        meta = json.loads(js.read_text())
    except json.JSONDecodeError as exc:
        raise SuspensionDataError(js, "json", str(exc)) from None
    with open(csv) as f:
        names = f.readline().strip().split(",")
    if names[0] != "t_s" or names != meta.get("columns", names):
        raise SuspensionDataError(csv, "header", "columns do not match log.json")
    data = np.loadtxt(csv, delimiter=",", skiprows=1, ndmin=2)
    if data.shape[1] != len(names):
        raise SuspensionDataError(csv, "rows", f"{data.shape[1]} values per row, "
                                               f"{len(names)} columns")
    meta.pop("columns", None)
    meta.pop("num_samples", None)
    return SimulationLog(data[:, 0].copy(), {n: data[:, i].copy() for i, n in
                                             enumerate(names) if i > 0}, meta)
