"""Exact sensitivities of every K&C column to the design variables.

Forward-mode differentiation through the batched solver by the complex
step: the design variable v becomes v + i h (h = 1e-30 m) and the whole
chain -- variant hardpoints, design-pose assembly (ride height held),
the loop closures at every travel point (Newton in complex arithmetic),
the tangents and the K&C formulas of :mod:`drake_susp.kinematics.metrics`
-- is evaluated in complex arithmetic; d(column)/dv = Im(column) / h.  With
no subtraction of nearby values the result is exact to rounding (the
implicit function theorem applied by the Newton iteration itself: the
imaginary part of the converged pose is -J^-1 dF/dv h).

Variants are solved in the guided body's pose with the design pose assembled
from the hardpoints as given, the drivers (wheel-centre height, axle height
and roll) held at their as-given values; K&C columns are then measured from
that pose (docs/studies.md).
"""

from dataclasses import dataclass

import numpy as np

from drake_susp.core.errors import AssemblyError, UsageError
from drake_susp.kinematics.batched import SolveMinimalSweep, minimal_columns
from drake_susp.studies.variants import VariantClosure, design_variables, parse_variable

__all__ = ["VariantSweep", "VariantSweeps", "SensitivityResult", "ComputeSensitivities", "column_unit",
           "sensitivity_unit", "STEP"]

#: Complex step [m].
STEP = 1e-30
#: Columns that are not K&C metrics (no derivative is reported).
_SKIP = ("jacobian_rcond", "residual_m")


def VariantSweep(spec, values, mode="parallel", variables=(), deltas=(), tol=1e-12,
                 design_rate=False):
    """K&C columns (name -> (N,) array) of a variant of ``spec`` whose
    design variables change by ``deltas`` [m] (real or complex), by the
    batched solver with the design pose assembled from the hardpoints as
    given.  With ``design_rate`` also returns the columns' exact derivatives
    with respect to the sweep parameter at the design point (name -> float,
    column unit per m or rad; a complex step in the parameter).  Raises
    AssemblyError where a point does not converge or the Jacobian turns
    singular."""
    deltas = np.asarray(deltas) if len(deltas) else np.zeros(0)
    closure = VariantClosure(spec, mode, list(variables), deltas)
    dtype = np.result_type(deltas, float)
    p0, R0 = closure.assemble(closure.origin + np.zeros(3, dtype), np.eye(3, dtype=dtype))
    out = _columns(closure, np.asarray(values, float), p0, R0, tol, mode, spec)
    if not design_rate:
        return out
    if np.iscomplexobj(p0):
        raise UsageError("design_rate takes real deltas")
    d = _columns(closure, np.array([1j * STEP]), p0 + 0j, R0 + 0j, tol, mode, spec)
    return out, {k: float(np.imag(v[0]) / STEP) for k, v in d.items()}


def _columns(closure, values, p0, R0, tol, mode, spec):
    s = np.concatenate([[0.0], values])
    sol = SolveMinimalSweep(closure, s, p0, R0, tol)
    if not np.all(sol.converged[1:]):
        i = int(np.flatnonzero(~sol.converged)[0])
        raise AssemblyError(f"{spec.source_file}: the variant does not close at sweep "
                            f"parameter {s[i].real:g}", travel=s[i].real)
    if np.min(sol.rcond) < 1e-10:
        raise AssemblyError(f"{spec.source_file}: the variant turns singular on the sweep")
    out = {"roll_deg" if mode == "roll" else "travel_mm":
           s[1:] * (180.0 / np.pi if mode == "roll" else 1e3)}
    out.update({k: v[1:] for k, v in minimal_columns(sol).items() if k not in out})
    return out


def VariantSweeps(spec, values, mode, variables, deltas, tol=1e-12, design_rate=False,
                  stacked=False):
    """:func:`VariantSweep` for many variants at once (deltas (V, nvar)
    [m]), solved together by one stacked batched solve.  Returns a list of
    V entries, each the columns (and design rates) of that variant, or the
    AssemblyError that rejects it.  With ``stacked`` returns instead
    (columns name -> (V, N), rates name -> (V,) or None, errors: list of V
    exceptions or None), rows of rejected variants NaN.  Variants the
    stacked solve cannot take (a singular Jacobian) are solved one by one."""
    from drake_susp.kinematics.batched import MinimalClosure
    deltas = np.asarray(deltas)
    deltas = deltas if np.iscomplexobj(deltas) else deltas.astype(float)
    V = len(deltas)
    errors = [None] * V
    single = {}
    closures = [VariantClosure(spec, mode, list(variables), d) for d in deltas]
    st = MinimalClosure.stack(closures)
    cV = st.take(np.arange(V))
    P = cV.origin + np.zeros(3, deltas.dtype)
    R = np.broadcast_to(np.eye(3, dtype=deltas.dtype), (V, 3, 3)).copy()
    nd = len(cV.drivers)
    F, _ = cV.evaluate(P, R, np.zeros((V, nd)), False)
    try:
        p0, R0, F, _, _, ok, _ = cV.newton(P, R, F[:, cV.n_closure:], 1e-13, 30)
    except np.linalg.LinAlgError:
        ok = np.zeros(V, bool)
    good = np.flatnonzero(ok)
    cols = rates = None
    values = np.asarray(values, float)
    if len(good):
        st = MinimalClosure.stack([closures[i] for i in good])
        try:
            cols, conv, rc = _stacked_columns(st, values, p0[good], R0[good], tol, mode)
            if design_rate:
                rates, _, _ = _stacked_columns(st, np.array([1j * STEP]), p0[good] + 0j,
                                               R0[good] + 0j, tol, mode)
                rates = {k: np.imag(v[:, 0]) / STEP for k, v in rates.items()}
            bad = ~np.all(conv, axis=1) | (np.min(rc, axis=1) < 1e-10)
        except (AssemblyError, np.linalg.LinAlgError):
            cols, bad = None, np.ones(len(good), bool)
        ok[good[bad]] = False
    for i in np.flatnonzero(~ok):
        single[i] = _one(spec, values, mode, variables, deltas[i], tol, design_rate)
    # assemble the outputs
    if cols is not None:
        pos = {int(i): k for k, i in enumerate(good)}
    if not stacked:
        out = []
        for i in range(V):
            if i in single:
                out.append(single[i])
                continue
            k = pos[i]
            c = {name: v[k] for name, v in cols.items()}
            out.append((c, {name: float(v[k]) for name, v in rates.items()})
                       if design_rate else c)
        return out
    template = cols if cols is not None else next(
        (r[0] if design_rate else r for r in single.values() if not isinstance(r, Exception)),
        None)
    if template is None:
        return None, None, [single[i] for i in range(V)]
    n = len(values)
    dt = np.result_type(*[np.asarray(v).dtype for v in template.values()])
    C = {name: np.full((V, n), np.nan, dtype=dt) for name in template}
    Rt = {name: np.full(V, np.nan) for name in template} if design_rate else None
    if cols is not None:
        idx = [i for i in good if i not in single]
        sel = [pos[i] for i in idx]
        for name in C:
            C[name][idx] = cols[name][sel]
            if design_rate:
                Rt[name][idx] = rates[name][sel]
    for i, r in single.items():
        if isinstance(r, Exception):
            errors[i] = r
            continue
        c, rr = r if design_rate else (r, None)
        for name in C:
            C[name][i] = c[name]
            if design_rate:
                Rt[name][i] = rr[name]
    return C, Rt, errors


def _one(spec, values, mode, variables, delta, tol, design_rate):
    try:
        return VariantSweep(spec, values, mode, variables, delta, tol, design_rate)
    except AssemblyError as exc:
        return exc


def _stacked_columns(st, values, p0, R0, tol, mode):
    """Columns (name -> (V, N)), convergence (V, N) and rcond (V, N) of a
    stacked closure over ``values`` (the design point is solved first and
    dropped)."""
    s = np.concatenate([[0.0], values])
    sol = SolveMinimalSweep(st, s, p0, R0, tol)
    V, n = len(p0), len(s)
    cols = {"roll_deg" if mode == "roll" else "travel_mm":
            np.tile(s[1:] * (180.0 / np.pi if mode == "roll" else 1e3), (V, 1))}
    for k, v in minimal_columns(sol).items():
        if k not in cols:
            cols[k] = v.reshape(V, n)[:, 1:]
    return cols, sol.converged.reshape(V, n)[:, 1:], sol.rcond.reshape(V, n)[:, 1:]


def column_unit(column):
    """Unit of a K&C column from its name ('deg', 'mm', 'deg/mm', '-')."""
    for suffix, unit in (("_deg_per_mm", "deg/mm"), ("_deg", "deg"), ("_mm", "mm")):
        if column.endswith(suffix):
            return unit
    return "-"


def sensitivity_unit(column):
    """Unit of d(column)/d(variable) per mm of the variable."""
    u = column_unit(column)
    return "1/mm" if u == "-" else (f"({u})/mm" if "/" in u else f"{u}/mm")


@dataclass
class SensitivityResult:
    """Derivatives of the K&C columns with respect to design variables.

    ``values``: column -> (N,) at design; ``derivatives``: column -> (N, V)
    in column unit per metre of the variable; ``variables``: the V
    DesignVariables; ``parameter``: the sweep column (``travel_mm`` or
    ``roll_deg``) and ``sweep`` its (N,) values."""
    model: str
    mode: str
    parameter: str
    sweep: np.ndarray
    variables: list
    values: dict
    derivatives: dict

    def table(self, metrics=None, at=None):
        """Tidy rows: dicts with metric, parameter value, variable, axis,
        value (per mm of the variable) and unit.  ``metrics`` limits the
        columns, ``at`` the sweep values (nearest points)."""
        metrics = list(self.derivatives) if metrics is None else list(metrics)
        for m in metrics:
            if m not in self.derivatives:
                raise UsageError(f"unknown K&C column '{m}' (columns: "
                                 f"{', '.join(self.derivatives)})")
        idx = range(len(self.sweep)) if at is None else \
            sorted({int(np.argmin(np.abs(self.sweep - a))) for a in np.atleast_1d(at)})
        rows = []
        for m in metrics:
            unit = sensitivity_unit(m)
            D = self.derivatives[m] * 1e-3
            for i in idx:
                for j, v in enumerate(self.variables):
                    rows.append({"metric": m, self.parameter: float(self.sweep[i]),
                                 "variable": v.name, "axis": v.axis or v.kind,
                                 "value": float(D[i, j]), "unit": unit})
        return rows


def ComputeSensitivities(spec, values, mode="parallel", variables=None, progress=None):
    """Exact d(column)/d(variable) at every point of the sweep ``values``
    [m, or rad for roll] for ``variables`` (DesignVariables or their text;
    default every hardpoint coordinate).  Returns a SensitivityResult."""
    if variables is None:
        variables = design_variables(spec)
    variables = [parse_variable(spec, v) if isinstance(v, str) else v for v in variables]
    if not variables:
        raise UsageError("no design variables")
    base = VariantSweep(spec, values, mode)
    parameter = "roll_deg" if mode == "roll" else "travel_mm"
    cols = [k for k in base if k not in _SKIP and k != parameter]
    D = {k: np.empty((len(values), len(variables))) for k in cols}
    # one stacked complex solve: variant j steps variable j by i h
    steps = VariantSweeps(spec, values, mode, variables, 1j * STEP * np.eye(len(variables)))
    for j, c in enumerate(steps):
        if isinstance(c, Exception):
            raise c
        for k in cols:
            D[k][:, j] = np.imag(c[k]) / STEP
        if progress is not None:
            progress(j + 1, len(variables))
    return SensitivityResult(spec.name, mode, parameter, np.real(base[parameter]),
                             variables, {k: np.real(base[k]) for k in cols}, D)
