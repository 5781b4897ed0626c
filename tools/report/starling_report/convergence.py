"""Convergence figures (the paper's figs. 8 and 12): best-so-far fitness, or error to the known
optimum on a log axis, against iterations or evaluations; the median over the runs with the
interquartile range as a band, the algorithms overlaid, one panel per problem."""
import matplotlib.pyplot as plt
import numpy as np

from .layout import panel_grid
from .problem_kinds import error_transform
from .series import median_band
from .style import save_figure

AXIS_LABELS = {"iteration": "Iteration", "evaluations": "Evaluations"}


def _finite_or_nan(values):
    values = np.asarray(values, dtype=float)
    return np.where(np.isfinite(values), values, np.nan)


def _draw_panel(ax, results, problem, palette, axis_key, transform, log_scale):
    drawn = 0
    plotted = []
    for algorithm in results.algorithms:
        traces = [r.trace for r in results.runs_of(problem, algorithm) if r.trace is not None]
        band = median_band(traces, axis_key, transform)
        if band is None:
            continue
        grid, q25, q50, q75 = band
        colour = palette.colour(algorithm)
        low, mid, high = _finite_or_nan(q25), _finite_or_nan(q50), _finite_or_nan(q75)
        ax.fill_between(grid, low, high, color=colour, alpha=0.18, linewidth=0)
        ax.plot(grid, mid, color=colour, marker=palette.marker(algorithm), markersize=4,
                markevery=max(1, len(grid) // 8), label=f"{algorithm} (n={len(traces)})")
        plotted.append(mid[np.isfinite(mid)])
        drawn += 1
    values = np.concatenate(plotted) if plotted else np.array([])
    if log_scale is None:  # fitness: log only when it spans many decades and stays positive
        log_scale = len(values) > 0 and values.min() > 0 and values.max() / values.min() > 1e3
    if log_scale and len(values) and values.min() > 0:
        ax.set_yscale("log")
    ax.set_title(problem)
    ax.set_xlabel(AXIS_LABELS[axis_key])
    ax.grid(True, which="major")
    if axis_key == "evaluations":
        ax.ticklabel_format(axis="x", style="sci", scilimits=(0, 4))
    return drawn


def convergence_figure(results, palette, problems, axis_key, report_dir, stem, optimum=None):
    """One panel per problem; optimum: problem -> f* draws errors (log axis) instead of fitness.
    Returns the FigureFile, or None when no run has a trace."""
    if not problems:
        return None
    figure, axes = panel_grid(len(problems), panel_width=4.6, panel_height=3.4)
    total = 0
    for ax, problem in zip(axes, problems):
        if optimum is None:
            total += _draw_panel(ax, results, problem, palette, axis_key, None, None)
            ax.set_ylabel("Best fitness")
        else:
            f_star = optimum[problem]
            total += _draw_panel(ax, results, problem, palette, axis_key,
                                 error_transform(f_star), True)
            ax.set_ylabel("Error  f − f*")
    for ax in axes[len(problems):]:
        ax.set_visible(False)
    if total == 0:
        plt.close(figure)
        return None
    handles, labels = axes[0].get_legend_handles_labels()
    if handles:
        axes[0].legend(loc="upper right")
    what = "Best fitness" if optimum is None else "Error to the known optimum (f − f*, log scale)"
    caption = (f"{what} against {AXIS_LABELS[axis_key].lower()}: the median over the runs "
               f"(line) and the interquartile range (band) of each algorithm, one panel per "
               f"problem; n is the number of runs.")
    if optimum is not None:
        caption += " Errors below 1e-8 are drawn at 1e-8."
    return save_figure(figure, report_dir, stem, caption, "convergence")
