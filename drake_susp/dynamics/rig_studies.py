"""The seeds' rig experiments on the quarter-car rig.

* :func:`RunLamatStudy` -- Lamat's five-link quarter car on his road
  selector (``bumpy``, ``flat`` released from an offset, ``sine``) at one
  speed: shock (damper) force, body bounce, wheel travel, settling time;
  for several suspensions (five_link, its design variant, macpherson_405).
* :func:`RunFallahStudy` -- Fallah's MacPherson with the chassis fixed and
  the wheel driven by z_r = A sin(omega t) through a stiff wheel pad:
  spring, damper, resisting torque at C0 and road force, with camber, toe,
  caster, KPI and track against time.

Units SI; angles in degrees where the key says ``_deg``.
"""

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from drake_susp.dynamics.metrics import settling_time
from drake_susp.dynamics.quarter_car import MakeQuarterCarDiagram, RunQuarterCar
from drake_susp.dynamics.rig_data import load_rig
from drake_susp.dynamics.road import MakeRoadProfile, parse_road_spec
from drake_susp.suspension.loader import load_suspension
from drake_susp.kinematics.metrics import camber, caster, kingpin_inclination, toe

__all__ = ["LAMAT_ROADS", "LamatCase", "RunLamatStudy", "lamat_table_markdown", "lamat_table_json",
           "FallahResult", "RunFallahStudy"]

#: Lamat's road selector (Fig. 11) as road specs.
LAMAT_ROADS = {"bumpy": "bumpy", "flat": "flat", "sine": "sine"}
#: Release height of the flat-road test [m]: the corner is let go this far
#: above its design ride height (the tyre leaves the road: a drop test).
FLAT_RELEASE_M = 0.030
#: Damping ratio of Fallah's stiff wheel pad on the unsprung mass.
PAD_DAMPING_RATIO = 0.5
#: Settling band of Lamat's settling time: 2 % of the largest deviation.
SETTLING_FRACTION = 0.02


@dataclass
class LamatCase:
    """One suspension on one road.

    ``model``, ``road``; ``run`` (QuarterCarRun); ``peak_shock_force_N``
    (max |damper force|), ``peak_bounce_m`` (max |body z|),
    ``peak_travel_m`` (max |wheel travel|), ``settling_time_s`` of the
    shock force after the last disturbance (flat: the release; bumpy: the
    last bump leaving the wheel; sine: None), ``settle_from_s``;
    ``body_settling_time_s`` the same for the body displacement (band: 2 %
    of its largest deviation after ``settle_from_s``)."""
    model: str
    road: str
    run: object = field(repr=False)
    peak_shock_force_N: float
    peak_bounce_m: float
    peak_travel_m: float
    settling_time_s: float
    settle_from_s: float
    body_settling_time_s: float = None


def _last_disturbance_s(road_text, speed):
    """Time [s] after which the road is flat again (None: never)."""
    spec = parse_road_spec(road_text)
    if spec.kind == "flat":
        return 0.0
    if spec.kind in ("bump", "bumps"):
        profile = MakeRoadProfile(spec)
        breaks = getattr(profile, "breaks", ())
        return max(breaks) / speed if breaks and speed > 0 else None
    return None


def RunLamatStudy(models=("five_link", "five_link_lamat_variant", "macpherson_405"),
                  roads=tuple(LAMAT_ROADS), speed_mps=10.0, duration_s=4.0, time_step=1e-3,
                  progress=None):
    """Run every model on every road; returns a list of :class:`LamatCase`
    (model-major).  The flat road starts the corner ``FLAT_RELEASE_M``
    above design."""
    cases = []
    for model in models:
        for road in roads:
            text = LAMAT_ROADS.get(road, road)
            rig = MakeQuarterCarDiagram(model, road=text, speed_mps=speed_mps,
                                        duration_s=duration_s, time_step=time_step)
            dz0 = FLAT_RELEASE_M if parse_road_spec(text).kind == "flat" else 0.0
            run = RunQuarterCar(rig, duration_s, dz0=dz0)
            c = run.columns
            t0 = _last_disturbance_s(text, speed_mps)
            st = st_body = None
            if t0 is not None and t0 < duration_s:
                st, st_body = (settling_time(run.t_s, c[k], t0=t0, final=0.0,
                                             band=SETTLING_FRACTION * float(
                                                 np.max(np.abs(c[k][run.t_s >= t0]))))
                               for k in ("damper_force_N", "body_z_m"))
            cases.append(LamatCase(model, road, run, float(np.max(np.abs(c["damper_force_N"]))),
                                   float(np.max(np.abs(c["body_z_m"]))),
                                   float(np.max(np.abs(c["wheel_travel_m"]))), st, t0, st_body))
            if progress is not None:
                progress(len(cases), len(models) * len(roads))
    return cases


@dataclass
class FallahResult:
    """Fallah's MacPherson under z_r = A sin(omega t).

    ``columns``: ``t_s``, ``road_z_m``, ``wheel_z_m``, ``spring_force_N``,
    ``damper_force_N`` (compression +), ``resisting_torque_Nm`` (r_k times
    the strut's angle from its design direction), ``road_force_N``,
    ``camber_deg``, ``toe_deg``, ``caster_deg``, ``kpi_deg`` (changes from
    design for camber and toe; see docs/kinematics.md), ``track_change_m``
    (lateral motion of A1, outboard +).  ``peaks``: max |.| of each force;
    ``omega_rad_s``, ``amplitude_m``, ``pad_stiffness_N_per_m``."""
    columns: dict
    peaks: dict
    omega_rad_s: float
    amplitude_m: float
    pad_stiffness_N_per_m: float
    run: object = field(repr=False, default=None)


def RunFallahStudy(model="macpherson_405", omega_rad_s=5.0, amplitude_m=0.080, periods=2.0,
                   pad_stiffness_scale=10.0, time_step=1e-3):
    """Fallah's test: chassis fixed, the wheel pad moving as
    z_r = amplitude sin(omega t) from t = 0 for ``periods`` periods.  The
    pad is the rig's tyre made ``pad_stiffness_scale`` times stiffer, so the
    wheel centre follows z_r within a millimetre (Fallah prescribes the
    wheel-centre motion), damped at ``PAD_DAMPING_RATIO`` of critical on the
    unsprung mass.  Returns a :class:`FallahResult`."""
    rig_spec = load_rig(model)
    spec = load_suspension(rig_spec.suspension)
    m_u = sum(e.mass for e in spec.guided.mass_elements) + sum(l.mass for l in spec.links)
    k_pad = rig_spec.tyre_stiffness * pad_stiffness_scale
    # Pad damping: half critical on the unsprung mass, so the pad does not ring.
    rig_spec = dataclasses.replace(rig_spec, tyre_stiffness=k_pad,
                                   tyre_damping=PAD_DAMPING_RATIO * 2 * np.sqrt(k_pad * m_u))
    f_hz = omega_rad_s / (2 * np.pi)
    duration = periods * 2 * np.pi / omega_rad_s
    road = f"sine:amplitude_mm={amplitude_m * 1e3!r}:frequency_hz={f_hz!r}:start_m=0"
    rig = MakeQuarterCarDiagram(model, rig=rig_spec, road=road, speed_mps=1.0,
                                duration_s=duration, time_step=time_step, chassis_fixed=True)
    # The wheel starts with the road's velocity, as in Fallah's kinematic drive.
    run = RunQuarterCar(rig, duration, wheel_vz0=amplitude_m * omega_rad_s)
    plant, spec = rig.plant, rig.spec
    wheel = spec.guided.wheels[0]
    ctx = plant.CreateDefaultContext()
    carrier = plant.GetBodyByName(spec.guided.name)
    strut = plant.GetBodyByName("strut") if plant.HasBodyNamed("strut") else None
    k_r = next((f.stiffness for f in spec.force_elements if f.type == "torsional_spring"), 0.0)
    kp = spec.guided.kingpin
    p_low = spec.hardpoints[kp[0]] - spec.guided.origin if kp else None
    p_up = spec.hardpoints[kp[1]] if kp else None
    ta = spec.guided.track_alteration_point
    p_ta = spec.hardpoints[ta] - spec.guided.origin if ta else None
    n = run.t_s.size
    cols = {k: np.zeros(n) for k in ("camber_deg", "toe_deg", "caster_deg", "kpi_deg",
                                     "track_change_m", "resisting_torque_Nm")}
    plant.SetPositions(ctx, rig.q0)
    X0 = plant.EvalBodyPoseInWorld(ctx, carrier)
    u0 = np.array(plant.EvalBodyPoseInWorld(ctx, strut).rotation().matrix()[:, 2]) \
        if strut else None
    ta0 = np.array(X0 @ p_ta) if ta else None
    for i in range(n):
        plant.SetPositionsAndVelocities(ctx, run.states[:, i])
        X = plant.EvalBodyPoseInWorld(ctx, carrier)
        a = X.rotation() @ np.asarray(wheel.spin_axis, float)
        cols["camber_deg"][i] = np.degrees(camber(a))
        cols["toe_deg"][i] = np.degrees(toe(a, wheel.sigma))
        if kp:
            e = p_up - X @ p_low
            e = e / np.linalg.norm(e)
            cols["caster_deg"][i] = np.degrees(caster(e))
            cols["kpi_deg"][i] = np.degrees(kingpin_inclination(e, wheel.sigma))
        if ta:
            cols["track_change_m"][i] = wheel.sigma * ((X @ p_ta)[1] - ta0[1])
        if strut is not None:
            u = plant.EvalBodyPoseInWorld(ctx, strut).rotation().matrix()[:, 2]
            cols["resisting_torque_Nm"][i] = k_r * np.arccos(np.clip(u @ u0, -1.0, 1.0))
    c = run.columns
    out = {"t_s": run.t_s, "road_z_m": c["road_z_m"], "wheel_z_m": c["wheel_z_m"],
           "spring_force_N": c["spring_force_N"], "damper_force_N": c["damper_force_N"],
           "resisting_torque_Nm": cols.pop("resisting_torque_Nm"),
           "road_force_N": c["tyre_force_N"]}
    out.update(cols)
    peaks = {k: float(np.max(np.abs(out[k]))) for k in
             ("spring_force_N", "damper_force_N", "resisting_torque_Nm", "road_force_N")}
    peaks["wheel_follow_error_m"] = float(np.max(np.abs(out["wheel_z_m"] - out["road_z_m"])))
    return FallahResult(out, peaks, omega_rad_s, amplitude_m, rig.tyre.k, run)


def lamat_table_markdown(cases):
    """Markdown table of :func:`RunLamatStudy` cases: one row per road and
    model (settling time of the shock force, peak shock force, peak body
    bounce, peak wheel travel)."""
    lines = ["| road | model | settling time, shock force [s] | settling time, body [s] | "
             "peak shock force [N] | peak bounce [mm] | peak wheel travel [mm] |",
             "|---|---|---|---|---|---|---|"]
    for road in dict.fromkeys(c.road for c in cases):
        for c in (c for c in cases if c.road == road):
            st, sb = (_fmt_settling(x) for x in (c.settling_time_s, c.body_settling_time_s))
            lines.append(f"| {road} | {c.model} | {st} | {sb} | {c.peak_shock_force_N:.0f} | "
                         f"{c.peak_bounce_m * 1e3:.2f} | {c.peak_travel_m * 1e3:.2f} |")
    return "\n".join(lines) + "\n"


def _fmt_settling(x):
    return "n/a" if x is None else ("not settled" if x != x else f"{x:.3f}")


def lamat_table_json(cases):
    """JSON-ready list of the table rows (SI)."""
    return [{"road": c.road, "model": c.model, "settling_time_s": c.settling_time_s,
             "body_settling_time_s": c.body_settling_time_s,
             "settle_from_s": c.settle_from_s, "peak_shock_force_N": c.peak_shock_force_N,
             "peak_bounce_m": c.peak_bounce_m, "peak_wheel_travel_m": c.peak_travel_m,
             "max_constraint_drift_m": float(np.max(c.run.columns["constraint_drift_m"]))}
            for c in cases]
