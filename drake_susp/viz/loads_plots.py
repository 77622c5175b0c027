"""Joint reactions against time (matplotlib, off-screen Agg).

:func:`plot_reactions` takes a
:class:`~drake_susp.loads.inverse_dynamics.JointLoadsResult` and draws the
magnitude of the reaction force at every joint (legend: the joint name,
Fallah's name where the model is a MacPherson), the reaction moments of the
joints that carry one, and the road force with the spring and damper
tensions.  Written through :func:`drake_susp.core.io.atomic_output`.
"""

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from drake_susp.core.io import atomic_output

__all__ = ["plot_reactions"]


def plot_reactions(result, path, names=None, labels=None, title=None, extra=None):
    """Write the reactions figure of ``result`` to ``path``.  ``names``:
    reactions to draw (default all); ``labels``: name -> legend text;
    ``extra``: legend -> (N,) force magnitudes [N] drawn dashed with the
    reaction forces (e.g. Fallah's C and J)."""
    names = list(result.reactions) if names is None else list(names)
    labels = labels or {}
    t = result.t_s
    fig = Figure(figsize=(10, 9))
    FigureCanvasAgg(fig)
    axF, axM, axR = fig.subplots(3, 1, sharex=True)
    for name in names:
        r = result.reaction(name)
        label = labels.get(name, name)
        axF.plot(t, np.linalg.norm(r.F_W, axis=1), label=label)
        M = np.linalg.norm(r.M_W, axis=1)
        if M.max() > 1e-3 * max(np.linalg.norm(r.F_W, axis=1).max(), 1e-12) * 0.1:
            axM.plot(t, M, label=label)
    for label, series in (extra or {}).items():
        axF.plot(t, series, "--", label=label)
    for i, side in enumerate(result.wheel_sides):
        axR.plot(t, result.drive_force_N[:, i], label=f"road force F_R ({side})")
    for el, d in result.elements.items():
        if "tension_N" in d:
            axR.plot(t, d["tension_N"], label=f"{el} tension")
    axF.set_ylabel("|reaction force| [N]")
    axM.set_ylabel("|reaction moment| [N m]")
    axR.set_ylabel("force [N]")
    axR.set_xlabel("time [s]")
    for ax in (axF, axM, axR):
        ax.grid(True, alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7, ncol=2, loc="upper right")
    fig.suptitle(title or f"{result.model}: joint reactions (on the outboard body)")
    fig.tight_layout()
    with atomic_output(path) as tmp:
        fig.savefig(tmp, dpi=110)
    return path
