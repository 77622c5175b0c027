"""Plots of mode shapes and road-input transmissibility.

The functions draw into a new :class:`matplotlib.figure.Figure` with its
own Agg canvas (no pyplot, no backend chosen for the user) and return it;
``save_figure`` writes it atomically (temporary file, then rename).
"""

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from drake_susp.core.io import atomic_output
from drake_susp.ride.response import heave_transmissibility, road_frf

__all__ = ["plot_mode_shapes", "plot_transmissibility", "save_figure", "close_figure"]


def _agg_figure(**kwargs):
    """A Figure drawn by its own Agg canvas."""
    fig = Figure(**kwargs)
    FigureCanvasAgg(fig)
    return fig


def plot_mode_shapes(result, max_modes=None):
    """Bar chart per mode of the mass-normalised mode shape (one panel per mode)."""
    n = result.num_dof if max_modes is None else min(max_modes, result.num_dof)
    cols = min(4, n)
    rows = int(np.ceil(n / cols))
    fig = _agg_figure(figsize=(3.6 * cols, 2.6 * rows))
    axes = fig.subplots(rows, cols, squeeze=False)
    coords = list(result.coordinates)
    x = np.arange(len(coords))
    for k in range(rows * cols):
        ax = axes[k // cols][k % cols]
        if k >= n:
            ax.axis("off")
            continue
        phi = result.mode_shapes[:, k]
        phi = phi / np.max(np.abs(phi))
        ax.bar(x, phi, color=["C3" if c == result.dominant_coordinates[k] else "C0"
                              for c in coords])
        ax.set_xticks(x)
        ax.set_xticklabels(coords, rotation=90, fontsize=7)
        ax.set_ylim(-1.1, 1.1)
        z = result.damping_ratios[k]
        ax.set_title(f"{k + 1}: {result.frequencies_hz[k]:.2f} Hz, "
                     f"zeta {z:.2f}\n{result.labels[k]}", fontsize=8)
        ax.axhline(0.0, color="k", lw=0.5)
    fig.suptitle(f"{result.scheme}: mode shapes (scaled to max |entry| = 1)", fontsize=10)
    fig.tight_layout()
    return fig


def plot_transmissibility(rim, title="", speed=None, f_hz=None):
    """|FRF| of the outputs for the same road height under every wheel
    (heave input; rear wheels delayed by wheelbase/V if a speed is given),
    and for the front-left wheel alone."""
    f = np.logspace(-1, 2, 1500) if f_hz is None else np.asarray(f_hz, float)
    Hh = heave_transmissibility(rim, f, None)
    Hv = heave_transmissibility(rim, f, speed) if speed else None
    Hw = road_frf(rim, f)
    k_fl = rim.wheels.index("FL") if "FL" in rim.wheels else 0
    names = rim.output_names
    groups = [("body accelerations per road height [1/s^2; pitch, roll: rad/(s^2 m)]",
               [i for i, s in enumerate(names) if s.endswith("_acc")]),
              ("suspension travel per road height [-]",
               [i for i, s in enumerate(names) if s.startswith("travel_")]),
              ("dynamic tyre load per road height [N/m]",
               [i for i, s in enumerate(names) if s.startswith("tyre_load_")])]
    fig = _agg_figure(figsize=(12, 3.2 * len(groups)))
    axes = fig.subplots(len(groups), 2, squeeze=False)
    for g, (label, idx) in enumerate(groups):
        left = [(np.abs(Hh[:, i]), "-", names[i]) for i in idx]
        if Hv is not None:
            left += [(np.abs(Hv[:, i]), "--", f"{names[i]} (V={speed:g} m/s)") for i in idx]
        _loglog_panel(axes[g][0], f, left)
        _loglog_panel(axes[g][1], f, [(np.abs(Hw[:, i, k_fl]), "-", names[i]) for i in idx])
        axes[g][0].set_title(f"all wheels, in phase: {label}", fontsize=9)
        axes[g][1].set_title(f"{rim.wheels[k_fl]} wheel only: {label}", fontsize=9)
        for ax in axes[g]:
            ax.grid(True, which="both", lw=0.3)
            ax.set_xlabel("frequency [Hz]")
            if idx:
                ax.legend(fontsize=6, ncol=2)
    fig.suptitle(title or "road-input transmissibility", fontsize=10)
    fig.tight_layout()
    return fig


def _loglog_panel(ax, f, curves, floor=1e-8):
    """Log-log curves; a curve that is zero by symmetry (peak below
    ``floor`` times the panel's peak) is listed in the legend, not drawn."""
    peak = max((c.max() for c, _, _ in curves), default=0.0)
    for c, style, name in curves:
        if c.max() < floor * peak:
            ax.plot([], [], style, label=f"{name} (zero)")
            continue
        ax.loglog(f, np.maximum(c, floor * peak), style, lw=0.8 if style == "--" else 1.2,
                  label=name)


def save_figure(fig, path, dpi=110, fmt=None):
    """Write a figure (atomically when ``fmt`` is None; with ``fmt`` given,
    ``path`` is already a staged temporary file)."""
    if fmt is not None:
        fig.savefig(path, dpi=dpi, format=fmt)
        return
    with atomic_output(path) as tmp:
        fig.savefig(tmp, dpi=dpi, format=str(path).rsplit(".", 1)[-1] if "." in str(path)
                    else "png")


def close_figure(fig):
    """Kept for callers of the pyplot version: a Figure not made by pyplot
    holds no global state, so there is nothing to close."""
