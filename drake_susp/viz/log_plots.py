"""Time-history figures of a SimulationLog (matplotlib, off-screen Agg).

:func:`plot_log_panels` draws stacked panels sharing the time axis, one
panel per group of columns; columns absent from the log are skipped and
empty panels dropped. :func:`ride_panels` is the grouping of a vehicle ride
log (body accelerations, suspension travel, tyre forces, road).
"""

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

__all__ = ["plot_log_panels", "ride_panels"]


def plot_log_panels(log, panels, title=None, scales=None):
    """Figure of ``panels`` = [(axis label, [column, ...]), ...] against t [s].

    ``scales``: optional dict column -> factor (e.g. 1e3 for m -> mm; the
    axis label must say so)."""
    panels = [(label, [c for c in cols if c in log.columns]) for label, cols in panels]
    panels = [(label, cols) for label, cols in panels if cols]
    fig = Figure(figsize=(9.0, 2.2 * max(len(panels), 1) + 0.6), constrained_layout=True)
    FigureCanvasAgg(fig)
    axes = fig.subplots(len(panels), 1, sharex=True, squeeze=False)[:, 0] if panels else []
    for ax, (label, cols) in zip(axes, panels):
        for c in cols:
            ax.plot(log.t_s, log.columns[c] * (scales or {}).get(c, 1.0), lw=0.8, label=c)
        ax.set_ylabel(label)
        ax.grid(True, lw=0.3)
        if len(cols) > 1:
            ax.legend(fontsize=7, ncol=min(len(cols), 4), loc="upper right")
    if len(axes):
        axes[-1].set_xlabel("t [s]")
    if title:
        fig.suptitle(title)
    return fig


def ride_panels(wheels):
    """Panels and scales for a vehicle ride log (see dynamics.vehicle_ride)."""
    panels = [
        ("body acc. [m/s^2], [rad/s^2]", ["bounce_acc_mps2", "pitch_acc_radps2",
                                          "roll_acc_radps2"]),
        ("spring travel [mm]", [f"travel_{w}_m" for w in wheels]),
        ("tyre force [kN]", [f"tyre_force_{w}_N" for w in wheels]),
        ("road height [mm]", [f"road_z_{w}_m" for w in wheels]),
    ]
    scales = {f"travel_{w}_m": 1e3 for w in wheels}
    scales.update({f"road_z_{w}_m": 1e3 for w in wheels})
    scales.update({f"tyre_force_{w}_N": 1e-3 for w in wheels})
    return panels, scales
