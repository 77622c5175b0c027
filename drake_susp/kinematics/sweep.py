"""Kinematic sweeps with K&C metrics.

Independent suspensions sweep prescribed wheel-centre travel s (bump
positive, the wheel centre's world z relative to the assembled design pose,
chassis fixed).  A rigid axle sweeps left/right wheel travel (parallel,
opposite or single) or prescribed (heave, roll) at the axle centre.
Every point is a Newton-converged loop closure; its residual is reported.
Output columns carry their units in their names; angles follow ISO 8855 and
SAE/ISO signs (docs/conventions.md, docs/kinematics.md).
"""

from dataclasses import dataclass, field

import numpy as np

from drake_susp.core.linalg import lu_solve
from . import metrics as km
from drake_susp.kinematics.assembly import AssembleModel
from drake_susp.kinematics.closure import AXIS_POINTS, Driver, axes_rate, line_length
from drake_susp.kinematics.continuation import March, _point
from drake_susp.kinematics.position import SolveOptions
from drake_susp.kinematics.travel import TRAVEL_MODES, MakeTravelProblem, check_mode
from drake_susp.core.errors import AssemblyError, UsageError
from drake_susp.kinematics.batched import RunBatchedSweep, batched_applies

__all__ = ["KinematicSweepResult", "RunKinematicSweep", "SWEEP_MODES", "SOLVERS"]

SWEEP_MODES = TRAVEL_MODES
#: The parameter column of each sweep mode (default travel_mm).
_PARAMETER = {"roll": "roll_deg", "steer": "rack_travel_mm"}
_DEG = 180.0 / np.pi
#: 'batched': the minimal-coordinate solver where it applies (else the plant
#: route); 'drake': always the plant's Newton continuation.
SOLVERS = ("batched", "drake")
#: The column an axle sweep is plotted against, by mode (default left_travel_mm).
_AXLE_PLOT_AXIS = {"roll": "roll_deg", "opposite": "roll_deg", "heave": "heave_mm"}


@dataclass(frozen=True)
class KinematicSweepResult:
    """Result of a kinematic sweep.

    ``columns``: name -> (N,) array; units are in the names (mm, deg,
    deg/mm, m, -).  ``q``: (N, nq) plant positions.  ``body_poses``: body
    name -> (N, 4, 4) world poses X_WB [m].  ``max_residual_m``: largest
    loop-closure residual over the sweep.  ``assembly``: the design-pose
    AssemblyReport.  ``mode``: the sweep mode.  ``parameter``: the sweep
    parameter column (``travel_mm``, ``roll_deg`` or ``rack_travel_mm``).
    ``template``: the suspension template (``rigid_axle`` or a corner's).
    ``solver``: 'batched' (minimal coordinates, :mod:`.batched`; then
    ``jacobian_rcond`` is that of the 6x6 minimal Jacobian and
    ``plant_residuals_m`` maps the points the plant rechecked to their
    residuals) or 'drake' (the plant's Newton continuation)."""
    model: str
    mode: str
    parameter: str
    columns: dict
    q: np.ndarray
    body_poses: dict
    max_residual_m: float
    assembly: object
    iterations: np.ndarray = field(default=None)
    template: str = None
    solver: str = "drake"
    plant_residuals_m: dict = field(default=None)

    @property
    def is_axle(self):
        """True for a rigid-axle sweep (both wheels on one guided body)."""
        return self.template == "rigid_axle"

    @property
    def plot_axis(self):
        """The column a plot of this sweep draws against: the parameter of a
        corner sweep; for an axle the roll (roll, opposite travel), the
        axle-centre heave (heave) or the left-wheel travel (parallel, single)."""
        if not self.is_axle:
            return self.parameter
        return _AXLE_PLOT_AXIS.get(self.mode, "left_travel_mm")


def RunKinematicSweep(model, values, mode="parallel", options=SolveOptions(), progress=None,
                      poses=True, heave=0.0, solver="batched"):
    """Sweep ``model`` (a SuspensionModel) over ``values``.

    ``values``: wheel travel [m] (modes parallel/opposite/single), axle
    roll phi_X [rad] (mode 'roll', at the axle-centre height ``heave`` [m]
    above design) or axle-centre heave [m] at zero roll (mode 'heave').
    Returns a :class:`KinematicSweepResult`; displacements are measured
    from the design pose.

    ``solver`` 'batched' (default) solves every point at once in the guided
    body's pose (:mod:`drake_susp.kinematics.batched`, the plant checking
    the DOF and a sample of residuals); modes or models it does not handle
    (steer sweeps, a heaved roll sweep, parsed SDFormat models) and any
    point it cannot converge go to the plant route, 'drake', which
    explains failures (which link, what travel)."""
    if solver not in SOLVERS:
        raise UsageError(f"solver '{solver}' is not one of {SOLVERS}")
    if solver == "batched":
        if batched_applies(model, mode, heave):
            try:
                result = RunBatchedSweep(model, values, mode, options, poses)
            except (AssemblyError, UsageError):
                pass                     # the plant route explains (or solves) it
            else:
                if progress is not None:
                    progress(len(result.columns[result.parameter]),
                             len(result.columns[result.parameter]))
                return result
    spec = model.spec
    axle = spec.template == "rigid_axle"
    if heave and mode != "roll":
        raise UsageError("heave= goes with mode 'roll' (a roll sweep at a heaved ride height)")
    if heave:
        check_mode(model, "roll")                        # refuse a non-axle before heaving
    q_start = _heaved_pose(model, heave, options) if heave else None
    tp = MakeTravelProblem(model, mode, options, q_start)
    closure = tp.closure
    probe = _Probe(model, closure)
    scale = _DEG if mode == "roll" else 1e3
    values = np.asarray(values, float)
    samples = March(closure, tp.q0, np.concatenate([[0.0], values]), tp.targets_of,
                    tp.dtargets, options, tp.describe, progress, capture=probe.capture)
    # Sample 0 is the design pose: the reference of every displacement.
    samples[0] = _capture_at(probe, closure, AssembleModel(model, options)[0], tp.dtargets) \
        if heave else samples[0]
    raw = {k: np.array([s[k] for s in samples]) for k in samples[0]}
    parameter = _PARAMETER.get(mode, "travel_mm")
    columns = {parameter: values * scale}
    named = probe.view(raw)
    derived = _axle_columns(named, spec.guided.wheels, mode) if axle else \
        _corner_columns(named, spec, model, steer=mode == "steer",
                        params=np.concatenate([[0.0], values]))
    columns.update({k: v[1:] for k, v in derived.items() if k not in columns})
    raw = {k: v[1:] for k, v in raw.items()}
    columns["residual_m"] = raw["residual"]
    body_poses = probe.body_poses(raw["q"]) if poses else {}
    return KinematicSweepResult(spec.name, mode, parameter,
                                columns, raw["q"], body_poses,
                                float(np.max(raw["residual"])), tp.report, raw["iterations"],
                                spec.template)


def _heaved_pose(model, heave, options):
    """The axle raised by ``heave`` [m] at zero roll (continuation)."""
    tp = MakeTravelProblem(model, "heave", options)
    return March(tp.closure, tp.q0, [heave], tp.targets_of, tp.dtargets, options,
                 tp.describe)[0].q


def _capture_at(probe, closure, q, dtargets):
    """Probe sample at the consistent pose ``q``."""
    closure.set_positions(q)
    r, J = closure.evaluate()
    return probe.capture(_point(closure, 0.0, q, r, J, 0, dtargets))


class _Probe:
    """Captures, at each converged pose, the raw vectors the metrics need,
    from the point kinematics already evaluated by the Newton solver."""

    def __init__(self, model, closure):
        self.model = model
        self.closure = closure
        kin = closure.kin
        spec = model.spec
        g = model.guided
        cp = model.carrier_points
        kin.points(g, oriented=True)
        for w in spec.guided.wheels:
            kin.points(g).add(w.center_point, cp[w.center_point])
        gb = spec.guided
        if gb.kingpin:
            for name in gb.kingpin:
                if name in cp:                  # on the guided body (else on the chassis)
                    kin.points(g).add(name, cp[name])
        if gb.track_alteration_point:
            kin.points(g).add(gb.track_alteration_point, cp[gb.track_alteration_point])
        for s in model.springs:
            kin.points(s.body_B).add(f"{s.name}_end", s.p_BQ)
        self.rack_rhs = None
        if model.rack_index is not None and not gb.kingpin:
            self.rack_rhs = np.zeros(closure.n_rows)
            self.rack_rhs[-1] = 1.0
        # Conventions: the multilink steering axis is the screw axis when the
        # rack moves with the spring locked (its length row replaces travel).
        self.locked_spring = SpringLengthRow(model, kin)
        self.travel_row = closure.n_constraints
        self._unit_travel = np.zeros(closure.n_rows)
        self._unit_travel[self.travel_row] = 1.0

    def capture(self, pt):
        """Raw state at a converged pose: all point positions P (3 x K) and
        their velocities per unit sweep parameter V (K x 3)."""
        kin = self.closure.kin
        out = {"q": pt.q.copy(), "P": kin.P, "V": (kin.J @ pt.tangent).reshape(-1, 3),
               "residual": float(np.abs(pt.r[:self.closure.n_constraints]).max()),
               "iterations": pt.iterations, "rcond": pt.rcond}
        if self.rack_rhs is not None:
            out["V_steer"] = (kin.J @ self._steer_tangent(pt)).reshape(-1, 3)
        return out

    def _steer_tangent(self, pt):
        """dv per unit rack travel with the spring length (or, without a
        spring, the wheel travel) held."""
        y = lu_solve(pt.lu, self.rack_rhs)
        if not self.locked_spring:
            return y
        # Replace the travel row by the spring-length row: a rank-one change
        # of J, solved with J's LU factors (Sherman-Morrison).
        i = self.travel_row
        c = self.locked_spring.evaluate_row(self.closure.kin) - pt.J[i]
        w = lu_solve(pt.lu, self._unit_travel)
        denom = 1.0 + c @ w
        if abs(denom) < 1e-10 * (1.0 + abs(c @ w)):   # spring length not independent
            return np.full_like(y, np.nan)
        return y - w * (c @ y) / denom

    def view(self, raw):
        """Named per-sample vectors from the stacked raw arrays."""
        kin, g = self.closure.kin, self.model.guided
        P, V = raw["P"], raw["V"]
        pos = lambda b, n: P[:, :, kin.gid(b, n)]
        vel = lambda b, n, key="V": raw[key][:, kin.gid(b, n), :]
        i0 = kin.gid(g, "_origin")
        R = P[:, :, i0 + 1:i0 + 4] - P[:, :, [i0]]
        out = {"R": R, "origin": pos(g, "_origin"), "v_origin": vel(g, "_origin"),
               "omega": axes_rate(R, [vel(g, n) for n in AXIS_POINTS])}
        spec = self.model.spec
        for w in spec.guided.wheels:
            out[f"W_{w.side}"] = pos(g, w.center_point)
            out[f"vW_{w.side}"] = vel(g, w.center_point)
        gb = spec.guided
        if gb.kingpin:
            for key, name in zip("LU", gb.kingpin):
                if name in self.model.carrier_points:
                    out[key] = pos(g, name)
                    out[f"v{key}"] = vel(g, name)
        if gb.track_alteration_point:
            out["track_point"] = pos(g, gb.track_alteration_point)
        if "V_steer" in raw:
            w = spec.guided.wheels[0]
            out["omega_steer"] = axes_rate(R, [vel(g, n, "V_steer")
                                            for n in AXIS_POINTS])
            out["vW_steer"] = vel(g, w.center_point, "V_steer")
        for s in self.model.springs:
            u = pos(s.body_B, f"{s.name}_end") - s.p_AP
            length = np.linalg.norm(u, axis=1)
            out[f"len_{s.name}"] = length
            out[f"rate_{s.name}"] = np.sum(u * vel(s.body_B, f"{s.name}_end"), axis=1) / length
        out["residual"] = raw["residual"]
        out["rcond"] = raw["rcond"]
        return out

    def body_poses(self, qs):
        """World poses of the bodies that carry named points, per sample."""
        plant, ctx = self.model.plant, self.model.CreateContext()
        names = [n for n in self.model.body_points if n != "ground"]
        bodies = {n: plant.GetBodyByName(n) for n in names}
        out = {n: np.empty((len(qs), 4, 4)) for n in names}
        for i, q in enumerate(qs):
            plant.SetPositions(ctx, q)
            for n, b in bodies.items():
                out[n][i] = plant.EvalBodyPoseInWorld(ctx, b).GetAsMatrix4()
        return out


class SpringLengthRow:
    """The Jacobian row of the first spring's length (None-like when the
    model has no spring: ``bool(row)`` is False)."""

    def __init__(self, model, kin):
        self.spring = next((s for s in model.springs if s.is_spring), None)
        if self.spring is not None:
            kin.points(self.spring.body_B).add(f"{self.spring.name}_end", self.spring.p_BQ)

    def __bool__(self):
        return self.spring is not None

    def driver(self):
        """A 'length' Driver holding this spring at its current length."""
        s = self.spring
        return Driver(f"{s.name}_length", "length", s.body_B, f"{s.name}_end",
                      p_B=tuple(s.p_BQ), anchor=tuple(s.p_AP))

    def evaluate_row(self, kin):
        """d(length)/dv at the pose held in ``kin`` (after an update)."""
        s = self.spring
        return line_length(kin, kin.gid(s.body_B, f"{s.name}_end"), s.p_AP)[1]


def _corner_columns(raw, spec, model, steer=False, params=None, ref=0):
    """K&C columns of an independent corner.  In a steer sweep the tangent
    is per unit rack travel: the travel gradients, motion ratios and instant
    centres are replaced by the steer gradients.  ``ref``: index of the
    design sample displacements are measured from (or one per sample)."""
    w = spec.guided.wheels[0]
    sigma = w.sigma
    a_B = w.spin_axis          # guided body is world-aligned at design
    R = raw["R"]
    a = (R.reshape(-1, 3) @ a_B).reshape(-1, 3)      # R a_B, one 2-D product
    omega = raw["omega"]
    da = km._cross(omega, a)
    W = raw[f"W_{w.side}"]
    vW = raw[f"vW_{w.side}"]
    i0 = ref
    z_g = W[:, 2] - w.loaded_radius           # the rig's wheel pad follows the wheel
    C, dC = km.contact_point_and_rate(W, a, z_g, vW, da, vW[:, 2])   # pad follows the wheel
    cols = {}
    camber, toe, camber_rate, toe_rate = km.wheel_angles_and_rates(a, da, sigma)
    cols["camber_deg"] = camber * _DEG
    cols["toe_deg"] = toe * _DEG
    cols["camber_change_deg"] = cols["camber_deg"] - cols["camber_deg"][i0]
    cols["toe_change_deg"] = cols["toe_deg"] - cols["toe_deg"][i0]
    if steer:
        h = km.heading(a, sigma)
        cols["steer_angle_deg"] = np.degrees(np.arctan2(h[:, 1], h[:, 0]))   # ISO yaw, left +
        cols["toe_per_rack_deg_per_mm"] = toe_rate * _DEG * 1e-3
        cols["camber_per_rack_deg_per_mm"] = camber_rate * _DEG * 1e-3
    else:
        cols["camber_gain_deg_per_mm"] = camber_rate * _DEG * 1e-3
        cols["bump_steer_deg_per_mm"] = toe_rate * _DEG * 1e-3
    e = L = de = None
    gb = spec.guided
    if gb.kingpin:
        L, U = raw["L"], raw.get("U", spec.point(gb.kingpin[1]))   # U may be on the chassis
        d = U - L
        n = np.sqrt(np.sum(d * d, axis=1))[:, None]          # complex-step safe
        e = d / n
        dd = raw.get("vU", 0.0) - raw["vL"]
        de = (dd - e * np.sum(e * dd, axis=1)[:, None]) / n
    elif "omega_steer" in raw:
        point, direction, _ = km.screw_axis(raw["omega_steer"], raw["vW_steer"], W)
        e = direction * np.sign(direction[:, 2].real)[:, None]
        L = point
    if e is not None:
        G, scrub, trail, offset = km.steer_axis_offsets(W, C, L, e, a, sigma, z_g)
        cols["caster_deg"] = km.caster(e) * _DEG
        cols["kpi_deg"] = km.kingpin_inclination(e, sigma) * _DEG
        cols["scrub_radius_mm"] = scrub * 1e3
        cols["trail_mm"] = trail * 1e3
        cols["kingpin_offset_mm"] = offset * 1e3
        if de is not None and not steer:
            cols["caster_gain_deg_per_mm"] = km.caster_rate(e, de) * _DEG * 1e-3
    dW = W - W[i0]
    cols["dx_wc_mm"] = dW[:, 0] * 1e3
    cols["dy_wc_mm"] = dW[:, 1] * 1e3
    cols["dz_wc_mm"] = dW[:, 2] * 1e3
    cols["half_track_change_mm"] = sigma * (C[:, 1] - C[i0, 1]) * 1e3
    if "track_point" in raw:
        cols["track_alteration_mm"] = sigma * (raw["track_point"][:, 1]
                                               - raw["track_point"][i0, 1]) * 1e3
    kinds = ["spring" if s.is_spring else "damper" for s in model.springs]
    for s, kind in zip(model.springs, kinds):
        cols[f"{s.name}_length_mm"] = raw[f"len_{s.name}"] * 1e3
        if not steer:
            label = kind if kinds.count(kind) == 1 else s.name    # e.g. spring_motion_ratio
            cols[f"{label}_motion_ratio"] = raw[f"rate_{s.name}"]
    cols["jacobian_rcond"] = raw["rcond"]
    if steer:
        return cols
    cols.update(_centre_columns(omega, vW, W, C, dC, z_g, spec.extra.get("vehicle")))
    cols.update(_rate_columns(raw, spec, model, C, params))
    return cols


def _centre_columns(omega, vW, W, C, dC, z_g, vehicle):
    """Instant centres, roll centre, swing arms and anti-geometry
    (conventions.md): FVIC from omega_x alone, SVIC from omega_y alone, the
    roll centre from the contact point's front-view velocity ``dC``."""
    cols = {}
    fvic = km.front_view_instant_centre(omega, vW, W)
    svic = km.side_view_instant_centre(omega, vW, W)
    cols["fvic_y_mm"] = fvic[:, 1] * 1e3
    cols["fvic_z_mm"] = (fvic[:, 2] - z_g) * 1e3
    cols["svic_x_mm"] = svic[:, 0] * 1e3
    cols["svic_z_mm"] = (svic[:, 2] - z_g) * 1e3
    fv_arm, sv_arm = km.swing_arm_lengths(C, fvic, svic)
    cols["fv_swing_arm_mm"] = fv_arm * 1e3
    cols["sv_swing_arm_mm"] = sv_arm * 1e3
    cols["roll_centre_height_mm"] = km.roll_centre_height(C, dC) * 1e3
    if vehicle is None:
        return cols
    v_C = km.point_velocity(omega, vW, W, C)      # contact point as a carrier point
    at = {"outboard": v_C, "inboard": vW}
    tan_b = km.anti_tangent(at[vehicle.brakes], vehicle.axle)
    tan_d = km.anti_tangent(at[vehicle.drive], vehicle.axle)
    braking, drive = ("anti_dive", "anti_lift_drive") if vehicle.axle == "front" else \
        ("anti_lift", "anti_squat")
    cols["sv_brake_angle_deg"] = np.arctan(tan_b) * _DEG           # complex-step safe
    cols[f"{braking}_percent"] = km.anti_percent(vehicle.share("braking"), tan_b,
                                                 vehicle.wheelbase, vehicle.cg_height)
    if vehicle.share("drive") > 0:
        cols["sv_drive_angle_deg"] = np.arctan(tan_d) * _DEG
        cols[f"{drive}_percent"] = km.anti_percent(vehicle.share("drive"), tan_d,
                                                   vehicle.wheelbase, vehicle.cg_height)
    return cols


def _rate_columns(raw, spec, model, C, s):
    """Wheel load, wheel rate (with the geometric term from the spring
    preload), ride rate and mirrored-pair roll stiffness.  dMR/ds is the
    second-order finite difference of the exact MR over the sweep points."""
    elements = {f.name: f for f in spec.force_elements}
    springs = [sp.name for sp in model.springs if sp.is_spring]
    if not springs or s is None:
        return {}
    d_ds = _gradient_stencil(s)
    load = np.zeros(len(s))
    rate = np.zeros(len(s))
    for name in springs:
        f = elements[name]
        force = f.stiffness * (raw[f"len_{name}"] - f.free_length)     # tension positive
        MR = raw[f"rate_{name}"]
        dMR = d_ds(MR)
        load += force * MR
        rate += km.wheel_rate(f.stiffness, MR, force, dMR)
    cols = {"wheel_load_N": load, "wheel_rate_N_per_mm": rate * 1e-3}
    vehicle = spec.extra.get("vehicle")
    if vehicle is not None and vehicle.tyre_vertical_stiffness:
        cols["ride_rate_N_per_mm"] = km.ride_rate(rate, vehicle.tyre_vertical_stiffness) * 1e-3
    track = 2.0 * np.abs(C[:, 1])
    cols["roll_stiffness_Nm_per_deg"] = km.roll_stiffness(track, rate) * np.pi / 180.0
    return cols


_STENCIL = np.arange(3)


def _gradient_stencil(s):
    """d/ds over the distinct values of the sweep parameters ``s`` (N,):
    the function y (N,) -> np.gradient(y at the sorted distinct s, those s,
    edge_order=2) read back at every point (a repeated s takes the value of
    its last occurrence), all nan with fewer than three distinct values.
    numpy's non-uniform formulas, written as three neighbours and weights
    per point (np.unique and np.gradient cost ten times more on a sweep)."""
    n = len(s)
    order = s.argsort(kind="stable")
    ss = s[order]
    new = np.empty(n + 1, bool)               # ss[j] starts a new distinct value
    new[0] = new[n] = True
    np.not_equal(ss[1:], ss[:-1], out=new[1:n])
    last = new[1:].nonzero()[0]               # the last of each group in ss
    m = len(last)
    if m < 3:
        return lambda y: np.full(n, np.nan)
    x = ss[last]
    rep = order[last]                          # the point each distinct value is read from
    h = x[1:] - x[:-1]
    w = np.empty((m, 3))
    nbr = np.empty((m, 3), int)
    dx1, dx2 = h[:-1], h[1:]
    w[1:-1, 0] = -dx2 / (dx1 * (dx1 + dx2))
    w[1:-1, 1] = (dx2 - dx1) / (dx1 * dx2)
    w[1:-1, 2] = dx1 / (dx2 * (dx1 + dx2))
    nbr[1:-1] = np.arange(m - 2)[:, None] + _STENCIL
    dx1, dx2 = h[0], h[1]
    w[0] = (-(2.0 * dx1 + dx2) / (dx1 * (dx1 + dx2)), (dx1 + dx2) / (dx1 * dx2),
            -dx1 / (dx2 * (dx1 + dx2)))
    dx1, dx2 = h[-2], h[-1]
    w[-1] = (dx2 / (dx1 * (dx1 + dx2)), -(dx2 + dx1) / (dx1 * dx2),
             (2.0 * dx2 + dx1) / (dx2 * (dx1 + dx2)))
    nbr[0], nbr[-1] = (0, 1, 2), (m - 3, m - 2, m - 1)
    group = np.empty(n, int)                   # distinct-value index of every point
    group[order] = new[:n].cumsum() - 1
    idx, w = rep[nbr[group]], w[group]
    return lambda y: w[:, 0] * y[idx[:, 0]] + w[:, 1] * y[idx[:, 1]] + w[:, 2] * y[idx[:, 2]]


def _axle_columns(raw, wheels, mode=None, ref=0):
    R = raw["R"]
    phi_x, phi_y, phi_z = km.rpy_from_rotation(R)
    i0 = ref
    P = raw["origin"]
    cols = {}
    cols["roll_deg"] = phi_x * _DEG
    cols["heave_mm"] = (P[:, 2] - P[i0, 2]) * 1e3
    for w in sorted(wheels, key=lambda w: -w.sigma):
        W = raw[f"W_{w.side}"]
        cols[f"{w.side}_travel_mm"] = (W[:, 2] - W[i0, 2]) * 1e3
    cols["dX_P_mm"] = (P[:, 0] - P[i0, 0]) * 1e3
    cols["dY_P_mm"] = (P[:, 1] - P[i0, 1]) * 1e3
    cols["phi_Y_deg"] = phi_y * _DEG
    cols["phi_Z_deg"] = phi_z * _DEG
    rates = km.rpy_rates(phi_y, phi_z, raw["omega"])
    with np.errstate(divide="ignore", invalid="ignore"):
        # undefined where the sweep does not roll the axle (parallel travel)
        cols["roll_steer_coeff"] = np.where(np.abs(rates[:, 0]) > 1e-9 * np.abs(rates).max(),
                                            rates[:, 2] / rates[:, 0], np.nan)
    for w in sorted(wheels, key=lambda w: -w.sigma):
        a = np.einsum("nij,j->ni", R, w.spin_axis)
        cols[f"camber_{w.side}_deg"] = km.camber(a) * _DEG
        cols[f"toe_{w.side}_deg"] = km.toe(a, w.sigma) * _DEG
    if mode in ("roll", "opposite"):
        # the axle's front-view instant centre relative to the body: its roll centre
        fvic = km.front_view_instant_centre(raw["omega"], raw["v_origin"], P)
        z_g = np.mean([raw[f"W_{w.side}"][:, 2] - w.loaded_radius for w in wheels], axis=0)
        cols["roll_centre_y_mm"] = fvic[:, 1] * 1e3
        cols["roll_centre_height_mm"] = (fvic[:, 2] - z_g) * 1e3
    cols["jacobian_rcond"] = raw["rcond"]
    return cols
