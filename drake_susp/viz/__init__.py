"""Plots (matplotlib Figure + Agg canvas, no backend chosen) and Meshcat
HTML animations.  Public names are imported on first use."""

from drake_susp.core.lazy import lazy_exports

__getattr__, __dir__, __all__ = lazy_exports(__name__, {
    ".kinematics_plots": ["plot_sweep", "plot_kc_panels", "plot_axle_figure"],
    ".modal_plots": ["plot_mode_shapes", "plot_transmissibility", "save_figure"],
    ".animation": ["WriteSweepAnimationHtml"],
    ".log_plots": ["plot_log_panels", "ride_panels"],
})
