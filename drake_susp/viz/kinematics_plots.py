"""Static K&C figures of kinematics sweeps (matplotlib, off-screen Agg).

Both figures take the ``columns`` dict of a sweep result: CSV column name
(units in the name) -> 1-D numpy array, all of one length.  Panels whose
columns are absent or entirely non-finite are left out; the grid closes up.

* :func:`plot_kc_panels` -- the test-rig panel figure of an independent
  suspension, Adams/Car convention: wheel travel [mm] (bump positive) on the
  vertical axis of every panel, the characteristic on the horizontal axis.
* :func:`plot_axle_figure` -- Alexandru's Figure 3 for a rigid axle: pivot
  displacements and rotations on the vertical axis against roll phi_X [deg]
  on the horizontal axis, 2 x 2 panels, with the roll-steer coefficient
  noted.

Figures are built on :class:`matplotlib.figure.Figure` with an explicit Agg
canvas (no pyplot, no global state, no display) and written through
:func:`drake_susp.core.io.atomic_output`, so a failed write leaves no file.
"""

import math
from collections import namedtuple
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from drake_susp.core.io import atomic_output
from drake_susp.core.errors import UsageError

__all__ = ["plot_sweep", "plot_kc_panels", "plot_axle_figure", "KC_PANELS", "AXLE_PANELS"]

Panel = namedtuple("Panel", ["label", "curves"])
"""One axes: ``label`` is the characteristic's axis label (with unit);
``curves`` is a tuple of ``(column, legend)`` pairs sharing that axis."""

KC_PANELS = (
    Panel("Camber [deg]", (("camber_deg", None),)),
    Panel("Toe [deg] (toe-in +)", (("toe_deg", None),)),
    Panel("Caster [deg]", (("caster_deg", None),)),
    Panel("Kingpin inclination [deg]", (("kpi_deg", None),)),
    Panel("Half-track change [mm]", (("half_track_change_mm", None),)),
    Panel("Wheel-centre recession dx [mm]", (("dx_wc_mm", None),)),
    Panel("Ground offset [mm]", (("scrub_radius_mm", "scrub radius"),
                                 ("kingpin_offset_mm", "kingpin offset"))),
    Panel("Mechanical trail [mm]", (("trail_mm", None),)),
    Panel("Motion ratio dl/ds [-] (< 0: shortens in bump)",
          (("spring_motion_ratio", "spring"), ("damper_motion_ratio", "damper"))),
    Panel("Roll-centre height [mm]", (("roll_centre_height_mm", None),)),
    Panel("Anti-geometry [%]", (("anti_dive_percent", "anti-dive"),
                                ("anti_lift_percent", "anti-lift (braking)"),
                                ("anti_lift_drive_percent", "anti-lift (drive)"),
                                ("anti_squat_percent", "anti-squat"))),
    Panel("Wheel / ride rate [N/mm]", (("wheel_rate_N_per_mm", "wheel rate"),
                                       ("ride_rate_N_per_mm", "ride rate"))),
)
"""Panels of :func:`plot_kc_panels`, in reading order."""

AXLE_PANELS = (
    Panel(r"Pivot longitudinal displacement $\Delta X_P$ [mm]", (("dX_P_mm", None),)),
    Panel(r"Pivot lateral displacement $\Delta Y_P$ [mm]", (("dY_P_mm", None),)),
    Panel(r"Axle twist $\varphi_Y$ [deg]", (("phi_Y_deg", None),)),
    Panel(r"Axle pivot (steer) $\varphi_Z$ [deg]", (("phi_Z_deg", None),)),
)
"""Panels of :func:`plot_axle_figure` (Alexandru, Figure 3)."""

_AXIS_LABELS = {
    "travel_mm": "Wheel travel [mm] (bump +)",
    "left_travel_mm": "Left wheel travel [mm] (bump +)",
    "right_travel_mm": "Right wheel travel [mm] (bump +)",
    "heave_mm": "Heave [mm] (bump +)",
    "roll_deg": r"Roll $\varphi_X$ [deg]",
    "rack_travel_mm": "Rack travel [mm] (left +)",
}


def _finite_column(columns, name):
    """``columns[name]`` as a float array, or None if absent or all non-finite."""
    if name not in columns:
        return None
    values = np.asarray(columns[name], dtype=float).ravel()
    return values if np.isfinite(values).any() else None


def _present_panels(columns, panels):
    """Panels with at least one plottable curve, each reduced to those curves:
    a list of ``(label, [(legend, values), ...])``."""
    present = []
    for panel in panels:
        curves = [(legend, values) for name, legend in panel.curves
                  if (values := _finite_column(columns, name)) is not None]
        if curves:
            present.append((panel.label, curves))
    return present


#: A characteristic that varies less than this (in its column's unit: mm,
#: deg, ...) over the sweep is drawn as constant on a span of 1 unit, so that
#: round-off (1e-16) is not autoscaled into a curve.
CONSTANT_SPAN = 1e-6


def _draw_panel(ax, x, x_label, label, curves, x_vertical):
    """Draw one panel; ``x_vertical`` puts the sweep variable on the y axis."""
    for legend, values in curves:
        xy = (values, x) if x_vertical else (x, values)
        ax.plot(*xy, marker=".", markersize=3, linewidth=1.2, label=legend)
    ax.set_xlim(ax.get_xlim())  # freeze the data limits: the zero lines
    ax.set_ylim(ax.get_ylim())  # mark 0 only when it is in range
    data = np.concatenate([v[np.isfinite(v)] for _, v in curves])
    if data.size and np.ptp(data) < CONSTANT_SPAN:
        mid = 0.0 if np.max(np.abs(data)) < CONSTANT_SPAN else float(np.mean(data))
        (ax.set_xlim if x_vertical else ax.set_ylim)(mid - 0.5, mid + 0.5)
        ax.text(0.5, 0.92, f"constant {mid:.6g} (varies < {CONSTANT_SPAN:g})",
                transform=ax.transAxes, ha="center", fontsize="small", color="0.3")
    ax.axhline(0.0, color="0.6", linewidth=0.6)
    ax.axvline(0.0, color="0.6", linewidth=0.6)
    ax.grid(True, linewidth=0.4, alpha=0.6)
    ax.set_xlabel(label if x_vertical else x_label)
    ax.set_ylabel(x_label if x_vertical else label)
    if any(legend for legend, _ in curves):
        ax.legend(fontsize="small")


def _save_panel_figure(columns, panels, x_name, path, *, title, ncols,
                       x_vertical, note=None):
    """Lay out the present panels on a grid against ``columns[x_name]`` and
    write the figure atomically to ``path`` (format from its suffix, PNG by
    default).  Returns ``path`` as a Path."""
    x = _finite_column(columns, x_name)
    if x is None:
        raise UsageError(f"sweep column '{x_name}' is absent or all non-finite")
    present = _present_panels(columns, panels)
    if not present:
        raise UsageError(f"none of the columns of the panels is present: "
                         f"{[name for p in panels for name, _ in p.curves]}")
    bad = [name for p in panels for name, _ in p.curves
           if name in columns and np.size(columns[name]) != x.size]
    if bad:
        raise UsageError(f"columns {bad} differ in length from '{x_name}' ({x.size})")

    ncols = min(ncols, len(present))
    nrows = math.ceil(len(present) / ncols)
    fig = Figure(figsize=(4.2 * ncols, 3.4 * nrows + (0.5 if note else 0.0)),
                 layout="constrained", dpi=100)
    FigureCanvasAgg(fig)
    axes = fig.subplots(nrows, ncols, squeeze=False).ravel()
    x_label = _AXIS_LABELS.get(x_name, x_name)
    for ax, (label, curves) in zip(axes, present):
        _draw_panel(ax, x, x_label, label, curves, x_vertical)
    for ax in axes[len(present):]:
        ax.set_visible(False)
    if title:
        fig.suptitle(title)
    if note:
        fig.supxlabel(note, fontsize="medium")

    path = Path(path)
    with atomic_output(path) as tmp:
        fig.savefig(tmp, format=path.suffix.lstrip(".") or "png")
    return path


def plot_kc_panels(columns, path, title=None, x="travel_mm"):
    """Write the K&C test-rig panel figure of an independent-suspension sweep.

    Panels (those present): camber, toe, caster, KPI [deg];
    half-track change, wheel-centre recession dx, scrub radius / kingpin
    offset, trail [mm]; spring / damper motion ratio dl/ds [-] (negative
    when the element shortens in bump); roll-centre height [mm];
    anti-geometry [%]; wheel and ride rate [N/mm].  A characteristic that
    varies by less than ``CONSTANT_SPAN`` is drawn flat on a 1-unit span.  Adams/Car convention: the sweep variable ``x`` (default wheel
    travel [mm], bump positive) is on the vertical axis of every panel.

    Args:
        columns: dict column name -> 1-D array (sweep result ``columns``).
        path: output image file (format from its suffix, PNG by default).
        title: optional figure title.
        x: name of the sweep column (e.g. ``travel_mm``).

    Returns:
        ``path`` as a Path.

    Raises:
        ValueError: ``x`` missing / all-NaN, no panel column present, or
            lengths differ.
    """
    panels = KC_PANELS
    if x == "rack_travel_mm":       # a steer sweep: toe against rack travel is not bump steer
        panels = tuple(p._replace(label="Toe [deg] (toe-in +) vs rack travel")
                       if p.curves[0][0] == "toe_deg" else p for p in panels)
    return _save_panel_figure(columns, panels, x, path, title=title,
                              ncols=4, x_vertical=True)


def _roll_steer_note(columns):
    """Text noting ``roll_steer_coeff`` [-] at the point of least |roll|, or None."""
    coeff = _finite_column(columns, "roll_steer_coeff")
    roll = _finite_column(columns, "roll_deg")
    if coeff is None or roll is None or coeff.size != roll.size:
        return None
    ok = np.isfinite(coeff) & np.isfinite(roll)
    i = np.flatnonzero(ok)[np.argmin(np.abs(roll[ok]))]
    lo, hi = np.min(coeff[ok]), np.max(coeff[ok])
    text = f"Roll-steer coefficient: {coeff[i]:.4g} [-] at $\\varphi_X$ = {roll[i]:.3g} deg"
    if not np.isclose(lo, hi, rtol=1e-6, atol=1e-12):
        text += f" (range {lo:.4g} .. {hi:.4g})"
    return text


def plot_axle_figure(columns, path, title=None, x="roll_deg"):
    """Write Alexandru's Figure 3 for a rigid-axle roll sweep.

    Four panels against roll phi_X [deg] (``roll_deg``, horizontal axis;
    ``x`` picks another column, e.g. ``left_travel_mm`` for parallel or
    single wheel travel, where the roll stays zero):
    pivot displacements dX_P, dY_P [mm] and axle rotations phi_Y (twist),
    phi_Z (pivot / steer) [deg]; the roll-steer coefficient
    (``roll_steer_coeff``, [-]) is noted under the panels when present.

    Args:
        columns: dict column name -> 1-D array (axle sweep ``columns``).
        path: output image file (format from its suffix, PNG by default).
        title: optional figure title.

    Returns:
        ``path`` as a Path.

    Raises:
        ValueError: ``roll_deg`` missing / all-NaN or no panel column present.
    """
    return _save_panel_figure(columns, AXLE_PANELS, x, path,
                              title=title, ncols=2, x_vertical=False,
                              note=_roll_steer_note(columns))


def plot_sweep(result, path, title=None):
    """Write the figure of a :class:`~drake_susp.kinematics.sweep.KinematicSweepResult`:
    the axle figure (:func:`plot_axle_figure`) for a rigid axle, the K&C
    panels (:func:`plot_kc_panels`) for a corner, against the sweep's
    ``plot_axis`` column.  ``title`` defaults to 'model (mode)'.  Returns
    ``path`` as a Path."""
    title = f"{result.model} ({result.mode})" if title is None else title
    plot = plot_axle_figure if result.is_axle else plot_kc_panels
    return plot(result.columns, path, title=title, x=result.plot_axis)
