"""CSV and JSON output of result columns (atomic writes)."""

import io
import json

import numpy as np

from drake_susp.core.io import atomic_output

__all__ = ["write_columns_csv", "columns_csv_text", "read_columns_csv", "write_json",
           "to_jsonable"]


def columns_csv_text(columns, fmt="%.12g"):
    """CSV text of ``columns`` (name -> (N,) array) with a header row: the
    one CSV writer of the package."""
    names = list(columns)
    data = np.column_stack([np.asarray(columns[n], float) for n in names])
    buf = io.StringIO()
    np.savetxt(buf, data, delimiter=",", header=",".join(names), comments="", fmt=fmt)
    return buf.getvalue()


def write_columns_csv(columns, path, fmt="%.12g"):
    """Write ``columns`` (name -> (N,) array) as CSV with a header row, atomically."""
    with atomic_output(path) as tmp:
        tmp.write_text(columns_csv_text(columns, fmt))
    return path


def read_columns_csv(path):
    """Inverse of :func:`write_columns_csv`."""
    with open(path) as f:
        names = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {n: data[:, i] for i, n in enumerate(names)}


def to_jsonable(obj):
    """numpy arrays/scalars -> lists/floats, recursively; NaN and +-inf -> None
    (JSON has no such numbers).  The one JSON sanitiser of the package."""
    if isinstance(obj, dict):
        return {str(k): to_jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [to_jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return to_jsonable(obj.tolist())
    if isinstance(obj, (np.floating, float)):
        return float(obj) if np.isfinite(obj) else None
    if isinstance(obj, np.integer):
        return int(obj)
    if isinstance(obj, np.bool_):
        return bool(obj)
    return obj


def write_json(obj, path):
    """Write ``obj`` as indented JSON, atomically."""
    with atomic_output(path) as tmp:
        tmp.write_text(json.dumps(to_jsonable(obj), indent=2) + "\n")
    return path
