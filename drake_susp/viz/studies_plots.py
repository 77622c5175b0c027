"""Figures of design studies: ranked sensitivities, before/after K&C curves
of an optimisation, DOE scatter matrix (matplotlib Figure + Agg canvas,
written atomically)."""

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from drake_susp.core.io import atomic_output

__all__ = ["plot_sensitivity_bars", "plot_before_after", "plot_scatter_matrix"]


def _save(fig, path):
    FigureCanvasAgg(fig)
    with atomic_output(path) as tmp:
        fig.savefig(tmp, dpi=120)
    return path


def plot_sensitivity_bars(labels, values, path, title, unit, top=15):
    """Horizontal bars of the ``top`` largest |values| (one per label),
    most influential on top."""
    values = np.asarray(values, float)
    order = np.argsort(-np.abs(values))[:top][::-1]
    fig = Figure(figsize=(7.5, 0.35 * len(order) + 1.5), layout="constrained")
    ax = fig.add_subplot()
    colours = ["tab:red" if values[i] > 0 else "tab:blue" for i in order]
    ax.barh([labels[i] for i in order], values[order], color=colours)
    ax.axvline(0.0, color="k", lw=0.6)
    ax.set_xlabel(f"sensitivity [{unit}]")
    ax.set_title(title, fontsize=10)
    ax.grid(axis="x", alpha=0.3)
    return _save(fig, path)


def plot_before_after(x, before, after, path, x_label, title):
    """One panel per column: ``before`` and ``after`` (column -> (N,)) against
    ``x`` (N,)."""
    names = list(before)
    ncols = min(3, len(names))
    nrows = -(-len(names) // ncols)
    fig = Figure(figsize=(4.2 * ncols, 3.2 * nrows), layout="constrained")
    for k, name in enumerate(names):
        ax = fig.add_subplot(nrows, ncols, k + 1)
        ax.plot(x, before[name], label="baseline", color="0.4")
        ax.plot(x, after[name], label="optimised", color="tab:red")
        ax.set_xlabel(x_label)
        ax.set_ylabel(name)
        ax.grid(alpha=0.3)
    fig.axes[0].legend(fontsize=8)
    fig.suptitle(title, fontsize=10)
    return _save(fig, path)


def plot_scatter_matrix(data, path, title, max_points=3000):
    """Scatter matrix of the columns of ``data`` (name -> (N,)), histograms
    on the diagonal."""
    names = list(data)
    n = len(names)
    N = len(data[names[0]])
    idx = np.arange(N) if N <= max_points else \
        np.random.default_rng(0).choice(N, max_points, replace=False)
    fig = Figure(figsize=(1.9 * n + 1, 1.9 * n + 1), layout="constrained")
    for i, yi in enumerate(names):
        for j, xj in enumerate(names):
            ax = fig.add_subplot(n, n, i * n + j + 1)
            x, y = np.asarray(data[xj])[idx], np.asarray(data[yi])[idx]
            if i == j:
                ax.hist(x[np.isfinite(x)], bins=30, color="0.5")
                ax.set_yticks([])
            else:
                ax.plot(x, y, ".", ms=1.5, alpha=0.4)
            if i == n - 1:
                ax.set_xlabel(xj, fontsize=7)
            else:
                ax.set_xticklabels([])
            if j == 0:
                ax.set_ylabel(yi, fontsize=7)
            else:
                ax.set_yticklabels([])
            ax.tick_params(labelsize=6)
    fig.suptitle(title, fontsize=10)
    return _save(fig, path)
