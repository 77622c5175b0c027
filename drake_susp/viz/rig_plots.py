"""Plots of a quarter-car log (matplotlib Figure + Agg canvas)."""

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

__all__ = ["plot_quarter_car_log", "plot_lamat_road", "plot_fallah", "plot_rear_axle_sweep"]

_PANELS = (
    ("displacement [mm]", (("body_z_m", "body", 1e3), ("wheel_z_m", "wheel centre", 1e3),
                           ("road_z_m", "road", 1e3))),
    ("wheel travel [mm]", (("wheel_travel_m", "travel (bump +)", 1e3),)),
    ("force [N]", (("spring_force_N", "spring", 1.0), ("damper_force_N", "damper", 1.0))),
    ("tyre force [N]", (("tyre_force_N", "tyre", 1.0),)),
    ("body acceleration [m/s²]", (("body_az_mps2", "body", 1.0),)),
    ("constraint drift [µm]", (("constraint_drift_m", "max ball gap", 1e6),)),
)


def plot_quarter_car_log(log, title=""):
    """Six panels against time: displacements, travel, spring and damper
    forces, tyre force, body acceleration, constraint drift.  Returns a
    Figure (Agg canvas attached)."""
    fig = Figure(figsize=(11, 8.5))
    FigureCanvasAgg(fig)
    axes = fig.subplots(3, 2, sharex=True).ravel()
    t = log.t_s
    for ax, (label, curves) in zip(axes, _PANELS):
        for name, legend, scale in curves:
            if name in log.columns:
                ax.plot(t, log.columns[name] * scale, label=legend, lw=1.0)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
        if len(curves) > 1:
            ax.legend(fontsize=8)
    for ax in axes[-2:]:
        ax.set_xlabel("time [s]")
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    return fig


def plot_lamat_road(cases, road, title=None):
    """Shock (damper) force, body bounce and wheel travel against time on
    one ``road``, one curve per model in ``cases`` (LamatCase list)."""
    fig = Figure(figsize=(9, 8))
    FigureCanvasAgg(fig)
    axes = fig.subplots(3, 1, sharex=True)
    for case in (c for c in cases if c.road == road):
        t, c = case.run.t_s, case.run.columns
        axes[0].plot(t, c["damper_force_N"], lw=1.0, label=case.model)
        axes[1].plot(t, c["body_z_m"] * 1e3, lw=1.0, label=case.model)
        axes[2].plot(t, c["wheel_travel_m"] * 1e3, lw=1.0, label=case.model)
    for ax, label in zip(axes, ("shock force [N] (compression +)", "body bounce [mm]",
                                "wheel travel [mm] (bump +)")):
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=8)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(title or f"Lamat quarter car, {road} road")
    fig.tight_layout()
    return fig


def plot_fallah(result, title=None):
    """Fallah's MacPherson under z_r = A sin(omega t): forces, resisting
    torque, angles and track change against time."""
    fig = Figure(figsize=(11, 8))
    FigureCanvasAgg(fig)
    axes = fig.subplots(2, 2, sharex=True).ravel()
    c = result.columns
    t = c["t_s"]
    for name, label in (("spring_force_N", "spring"), ("damper_force_N", "damper"),
                        ("road_force_N", "road")):
        axes[0].plot(t, c[name], lw=1.0, label=label)
    axes[0].set_ylabel("force [N]")
    axes[0].legend(fontsize=8)
    axes[1].plot(t, c["resisting_torque_Nm"] * 1e3, lw=1.0)
    axes[1].set_ylabel("resisting torque at C0 [N·mm]")
    for name in ("camber_deg", "toe_deg", "caster_deg", "kpi_deg"):
        axes[2].plot(t, c[name], lw=1.0, label=name[:-4])
    axes[2].set_ylabel("angle [deg]")
    axes[2].legend(fontsize=8)
    axes[3].plot(t, c["track_change_m"] * 1e3, lw=1.0, label="track change (A1)")
    axes[3].plot(t, c["road_z_m"] * 1e3, lw=1.0, label="z_r")
    axes[3].set_ylabel("[mm]")
    axes[3].legend(fontsize=8)
    for ax in axes:
        ax.grid(True, alpha=0.3)
    for ax in axes[2:]:
        ax.set_xlabel("time [s]")
    fig.suptitle(title or f"Fallah MacPherson, z_r = {result.amplitude_m * 1e3:g} mm "
                 f"sin({result.omega_rad_s:g} t), chassis fixed")
    fig.tight_layout()
    return fig


def plot_rear_axle_sweep(sweep, title=None):
    """Alexandru's Figure 4: the body's vertical acceleration at the CG and
    at the seat point against time, one curve per spring stiffness."""
    fig = Figure(figsize=(10, 7))
    FigureCanvasAgg(fig)
    axes = fig.subplots(2, 1, sharex=True)
    for k, run, _ in sweep:
        for ax, point in zip(axes, ("body", "seat")):
            ax.plot(run.t_s, run.columns[f"{point}_az_mps2"], lw=1.0, label=f"k = {k / 1e3:g} N/mm")
    axes[0].set_ylabel("CG vertical acceleration [m/s²]")
    axes[1].set_ylabel("seat vertical acceleration [m/s²]")
    axes[1].set_xlabel("time [s]")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(title or "Rear axle 2S1C, 80 mm bump under the left wheel")
    fig.tight_layout()
    return fig
