"""Plots of a quarter-car log (matplotlib Figure + Agg canvas)."""

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

__all__ = ["plot_quarter_car_log"]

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
