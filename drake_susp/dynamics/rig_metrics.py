"""Summary metrics of a quarter-car run (the ``summary.json`` of
``drake-susp simulate``): the shared log metrics plus the rig's peaks."""

import numpy as np

from drake_susp.dynamics.metrics import ComputeLogMetrics

__all__ = ["SummarizeQuarterCarRun"]


def SummarizeQuarterCarRun(rig, run, settle=True, settle_t0=None):
    """JSON-ready dict (SI units in the keys) of a QuarterCarRun of
    ``rig``: ISO 2631-1 comfort (Wk RMS, VDV), peak body acceleration,
    settling time of the body displacement (2 % band of its largest
    deviation, from ``settle_t0``; None unless ``settle``), travel range, RMS dynamic tyre load,
    lifted-off fraction, peak |spring|, |damper| and tyre forces, peak
    body bounce, the largest constraint drift and the real-time factor."""
    log = run.log
    c = log.columns
    m = ComputeLogMetrics(log, "body_az_mps2", travel=("wheel_travel_m",),
                          tyre_force=("tyre_force_N",), in_contact=("in_contact_1",),
                          static_tyre_load=[rig.wheel_load_N],
                          settle="body_z_m" if settle else None,
                          settle_t0=settle_t0).to_dict()
    duration = float(log.t_s[-1] - log.t_s[0])
    wall = log.metadata.get("wall_time_s")
    m.update({
        "peak_body_bounce_m": float(np.max(np.abs(c["body_z_m"]))),
        "peak_wheel_travel_m": float(np.max(np.abs(c["wheel_travel_m"]))),
        "peak_spring_force_N": float(np.max(np.abs(c["spring_force_N"]))),
        "peak_damper_force_N": float(np.max(np.abs(c["damper_force_N"]))),
        "peak_tyre_force_N": float(np.max(c["tyre_force_N"])),
        "static_tyre_load_N": rig.wheel_load_N,
        "max_constraint_drift_m": float(np.max(c["constraint_drift_m"])),
        "duration_s": duration,
        "wall_time_s": wall,
        "real_time_factor": duration / wall if wall else None,
    })
    return m
