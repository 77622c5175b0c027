"""Hardpoint optimisation with exact gradients.

Design variables move hardpoints (or SS link lengths, wheel radii) within
bounds; the objective is a weighted sum of terms built from K&C columns over
the travel range; constraints bound K&C values (at a travel point or over
the range) and link lengths.  ``scipy.optimize.minimize`` (SLSQP) gets the
objective, the constraints and their exact gradients, all from one complex
step per variable through the batched solver
(:mod:`drake_susp.studies.sensitivity`).

Objective terms (``--objective NAME:WEIGHT``):

* ``<col>_rms``: RMS over the sweep of the column's change from its value at
  the design point for level columns (deg, mm: ``toe_rms`` is the RMS toe
  change, i.e. bump steer over the range), of the value itself for
  gradient columns (``_per_mm``, ``_ratio``: ``bump_steer_rms``);
* ``<col>_mean``: the mean over the sweep (gradient columns).

``<col>`` is a column name or its stem (``toe`` -> ``toe_deg``).

Constraints (``--constraint``): ``<col>@<where>~<p>%`` keeps the value
within p % of the baseline's; ``<col>@<where>=lo:hi`` within bounds (column
units); ``<where>`` is a travel value [mm], ``mean`` or ``all`` (every sweep
point: the curve within the band); ``<link>.length=lo:hi``
[mm] or ``<link>.length~<p>%`` bounds an SS link's length.  The DOF and the
reachable travel are kept by construction: a variant whose loop closures do
not converge over the whole sweep, or whose Jacobian turns singular, is
rejected (the step is shortened), and the optimum is re-checked by the
plant (DOF) and swept by the plant's own Newton route.
"""

import re
from dataclasses import dataclass, field

import numpy as np

from drake_susp.core.errors import AssemblyError, UsageError
from drake_susp.studies.sensitivity import STEP, VariantSweep, VariantSweeps
from drake_susp.studies.variants import parse_bounds

__all__ = ["Objective", "Constraint", "parse_objective", "parse_constraint",
           "OptimisationResult", "OptimiseHardpoints", "evaluate_objective"]

_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


_UNITS = ("deg", "mm", "deg_per_mm", "percent", "N", "N_per_mm", "Nm_per_deg")


def _column(columns, stem, where):
    """The K&C column ``stem`` names: itself, or the one column that is the
    stem plus a unit (``toe`` -> ``toe_deg``)."""
    names = [c for c in columns if not c.startswith("_")]
    if stem in names:
        return stem
    match = [c for c in names if c.startswith(stem + "_")]
    if len(match) > 1:
        match = [c for c in match if c[len(stem) + 1:] in _UNITS]
    if len(match) != 1:
        raise UsageError(f"{where}: '{stem}' names no single K&C column (columns: "
                         f"{', '.join(names)})")
    return match[0]


def _is_gradient(col):
    return col.endswith(("_per_mm", "_ratio", "_coeff"))


@dataclass(frozen=True)
class Objective:
    """A weighted objective term: ``kind`` 'rms' or 'mean' of ``column``."""
    column: str
    kind: str
    weight: float

    def value(self, cols):
        x = cols[self.column]
        if self.kind == "mean":
            return np.mean(x)
        d = x if _is_gradient(self.column) else x - cols["_design"][self.column]
        return np.sqrt(np.mean(d * d))


@dataclass(frozen=True)
class Constraint:
    """lo <= g <= hi (arrays) with g a column at a travel index (``at`` the
    sweep index, 'mean', or 'all' for every sweep point), or a link length
    [m] (``column`` None, ``link`` set)."""
    text: str
    lo: np.ndarray
    hi: np.ndarray
    column: str = None
    at: object = None
    link: str = None

    def value(self, cols, lengths):
        """g as a 1-D array."""
        if self.link is not None:
            return np.atleast_1d(lengths[self.link])
        x = cols[self.column]
        if self.at == "all":
            return x
        return np.atleast_1d(np.mean(x) if self.at == "mean" else x[self.at])


def parse_objective(text, columns):
    name, _, w = text.partition(":")
    try:
        weight = float(w) if w else 1.0
    except ValueError:
        raise UsageError(f"--objective '{text}': weight '{w}' is not a number") from None
    m = re.fullmatch(r"(.+)_(rms|mean)", name.strip())
    if not m:
        raise UsageError(f"--objective '{text}': expected <column>_rms or <column>_mean")
    return Objective(_column(columns, m.group(1), f"--objective '{text}'"), m.group(2), weight)


def parse_constraint(text, spec, columns, baseline, sweep_mm, base_lengths):
    """A Constraint from its text, with relative bounds resolved against the
    baseline columns and link lengths."""
    lhs, op, rhs = re.split(r"(~|=)", text, maxsplit=1) if re.search(r"[~=]", text) else \
        (text, None, None)
    if op is None:
        raise UsageError(f"--constraint '{text}': expected <column>@<where>~<p>% or "
                         "=lo:hi, or <link>.length=lo:hi [mm]")
    lhs = lhs.strip()
    if lhs.endswith(".length"):
        link = lhs[:-7]
        if link not in base_lengths:
            raise UsageError(f"--constraint '{text}': '{link}' is not an SS link")
        base = base_lengths[link]
        lo, hi = _bounds(text, op, rhs, base, scale=1e-3)
        return Constraint(text, np.atleast_1d(lo), np.atleast_1d(hi), link=link)
    col, _, where = lhs.partition("@")
    col = _column(columns, col, f"--constraint '{text}'")
    if where == "all":
        at = "all"
        base = baseline[col]
        if not np.all(np.isfinite(base)):
            raise UsageError(f"--constraint '{text}': {col} is not finite at every point")
    elif where in ("", "mean"):
        at = "mean"
        base = np.mean(baseline[col])
    else:
        try:
            s = float(where)
        except ValueError:
            raise UsageError(f"--constraint '{text}': '@{where}' is not a travel [mm] or "
                             "'mean'") from None
        at = int(np.argmin(np.abs(sweep_mm - s)))
        if abs(sweep_mm[at] - s) > 1e-9:
            raise UsageError(f"--constraint '{text}': travel {s:g} mm is not a sweep point")
        base = baseline[col][at]
    lo, hi = _bounds(text, op, rhs, base, scale=1.0)
    lo, hi = np.broadcast_arrays(np.atleast_1d(lo), np.atleast_1d(hi))
    return Constraint(text, lo.astype(float), hi.astype(float), column=col, at=at)


def _bounds(text, op, rhs, base, scale):
    rhs = rhs.strip()
    if op == "~":
        m = re.fullmatch(rf"({_NUM})%", rhs)
        if not m:
            raise UsageError(f"--constraint '{text}': expected ~<percent>%")
        p = abs(float(m.group(1))) / 100 * np.abs(base)
        return base - p, base + p
    m = re.fullmatch(rf"({_NUM}):({_NUM})", rhs)
    if not m or float(m.group(2)) < float(m.group(1)):
        raise UsageError(f"--constraint '{text}': expected lo:hi with lo <= hi")
    return float(m.group(1)) * scale, float(m.group(2)) * scale


@dataclass
class OptimisationResult:
    """``variables`` (DesignVariables), ``x`` optimal changes [m] from design,
    ``bounds`` (V,2) [m]; ``objective_before``/``objective_after``;
    ``constraints``: list of (text, lo, value, hi) arrays at the optimum;
    ``before``/``after``: K&C columns of the baseline and the optimum (batched
    solver); ``success``, ``message``, ``iterations``, ``evaluations``;
    ``link_lengths``: SS link -> (before, after) [m]."""
    variables: list
    x: np.ndarray
    bounds: np.ndarray
    objective_before: float
    objective_after: float
    constraints: list
    before: dict
    after: dict
    success: bool
    message: str
    iterations: int
    evaluations: int
    link_lengths: dict = field(default_factory=dict)


def _lengths(spec, variables, x):
    from drake_susp.studies.variants import variant_hardpoints
    hp, _, lengths = variant_hardpoints(spec, variables, x)
    out = {}
    for l in spec.links:
        if l.type == "SS":
            d = hp[l.guided[0]] - hp[l.chassis[0]]
            out[l.name] = lengths.get(l.name, np.sqrt(np.sum(d * d)))
    return out


def evaluate_objective(objectives, cols):
    """Weighted objective of a column set (design point included as
    ``cols['_design']``)."""
    return sum(o.weight * o.value(cols) for o in objectives)


class _Problem:
    """Objective and constraints with exact gradients, cached per x."""

    def __init__(self, spec, values, mode, variables, objectives, constraints, i0):
        self.args = spec, values, mode, variables
        self.objectives, self.constraints, self.i0 = objectives, constraints, i0
        self._x = None
        self.evaluations = 0

    def _columns(self, delta):
        spec, values, mode, variables = self.args
        cols = VariantSweep(spec, values, mode, variables, delta)
        cols["_design"] = {k: v[self.i0] for k, v in cols.items()}
        return cols

    def _eval(self, x):
        if self._x is not None and np.array_equal(x, self._x):
            return
        spec, values, mode, variables = self.args
        n = len(x)
        self.evaluations += 1
        try:
            base = self._columns(x)
            f = evaluate_objective(self.objectives, base)
            g = self._g_of(base, x)
            df, dg = np.zeros(n), np.zeros((len(g), n))
            D = x[None, :] + 1j * STEP * np.eye(n)
            for j, c in enumerate(VariantSweeps(spec, values, mode, variables, D)):
                if isinstance(c, Exception):
                    raise c
                c["_design"] = {k: v[self.i0] for k, v in c.items()}
                df[j] = np.imag(evaluate_objective(self.objectives, c)) / STEP
                dg[:, j] = np.imag(self._g_of(c, D[j])) / STEP
            self.ok = True
        except AssemblyError:
            # a variant that does not assemble over the sweep: reject the step
            f, df = 1e6, np.zeros(n)
            g, dg = np.full(self.n_g, -1e6), np.zeros((self.n_g, n))
            self.ok = False
        self._x, self.f, self.df, self.g, self.dg = x.copy(), float(np.real(f)), df, \
            np.real(g), dg

    def _g_of(self, cols, x):
        """Stacked constraint margins [g - lo; hi - g]."""
        spec, values, mode, variables = self.args
        L = _lengths(spec, variables, x)
        g = [c.value(cols, L) for c in self.constraints]
        return np.concatenate([v - c.lo for v, c in zip(g, self.constraints)] +
                              [c.hi - v for v, c in zip(g, self.constraints)]) \
            if g else np.zeros(0)

    @property
    def n_g(self):
        return 2 * sum(len(c.lo) for c in self.constraints)

    def fun(self, x):
        self._eval(x)
        return self.f, self.df

    def scipy_constraints(self):
        if not self.constraints:
            return []
        return [{"type": "ineq", "fun": lambda x: self._get(x)[0],
                 "jac": lambda x: self._get(x)[1]}]

    def _get(self, x):
        self._eval(x)
        return self.g, self.dg


def OptimiseHardpoints(spec, values, vary, objectives, constraints=(), mode="parallel",
                       maxiter=100, progress=None):
    """Minimise the weighted ``objectives`` (texts 'toe_rms:1') over the
    sweep ``values`` [m] by moving the variables of ``vary`` (texts
    'hardpoint.axis=lo:hi' [mm]) subject to ``constraints`` (texts).
    Returns an OptimisationResult."""
    from scipy.optimize import minimize
    parsed = [parse_bounds(spec, t) for t in vary]
    if not parsed:
        raise UsageError("nothing to vary: give --vary hardpoint.axis=lo:hi")
    labels = [p[0].label for p in parsed]
    if len(set(labels)) != len(labels):
        raise UsageError("a design variable is given twice in --vary")
    variables = [p[0] for p in parsed]
    bounds = np.array([(lo, hi) for _, lo, hi in parsed])
    if np.any(bounds[:, 0] > 0) or np.any(bounds[:, 1] < 0):
        raise UsageError("every --vary range must contain the design value (0)")
    values = np.asarray(values, float)
    i0 = int(np.argmin(np.abs(values)))
    if abs(values[i0]) > 1e-12:
        raise UsageError("the sweep must contain the design point (travel 0)")
    baseline = VariantSweep(spec, values, mode)
    baseline["_design"] = {k: v[i0] for k, v in baseline.items()}
    objs = [parse_objective(t, baseline) for t in objectives]
    if not objs:
        raise UsageError("no objective: give --objective <column>_rms:weight")
    sweep_mm = values * (180 / np.pi if mode == "roll" else 1e3)
    base_len = _lengths(spec, variables, np.zeros(len(variables)))
    cons = [parse_constraint(t, spec, baseline, baseline, sweep_mm, base_len)
            for t in constraints]
    problem = _Problem(spec, values, mode, variables, objs, cons, i0)
    f0 = evaluate_objective(objs, baseline)
    it = [0]

    def callback(x):
        it[0] += 1
        if progress is not None:
            progress(it[0], maxiter)

    # variables scaled to mm for the optimiser
    scale = 1e-3
    res = minimize(lambda z: tuple(np.array(v) * (scale if i else 1.0)
                                   for i, v in enumerate(problem.fun(z * scale))),
                   np.zeros(len(variables)), jac=True, method="SLSQP",
                   bounds=bounds / scale, callback=callback,
                   constraints=[{"type": c["type"],
                                 "fun": (lambda z, f=c["fun"]: f(z * scale)),
                                 "jac": (lambda z, j=c["jac"]: j(z * scale) * scale)}
                                for c in problem.scipy_constraints()],
                   options={"maxiter": maxiter, "ftol": 1e-12})
    x = np.clip(res.x * scale, bounds[:, 0], bounds[:, 1])
    after = VariantSweep(spec, values, mode, variables, x)
    after["_design"] = {k: v[i0] for k, v in after.items()}
    lengths_after = _lengths(spec, variables, x)
    report = [(c.text, c.lo, c.value(after, lengths_after), c.hi) for c in cons]
    strip = lambda d: {k: v for k, v in d.items() if k != "_design"}
    return OptimisationResult(variables, x, bounds, float(f0),
                              float(evaluate_objective(objs, after)), report,
                              strip(baseline), strip(after), bool(res.success),
                              str(res.message), int(res.get("nit", it[0])),
                              problem.evaluations,
                              {k: (float(base_len[k]), float(lengths_after[k]))
                               for k in base_len})
