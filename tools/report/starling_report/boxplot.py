"""Boxplots of the final value (best fitness, or error) of each algorithm, one panel per problem.
Runs without a finite value are not drawn as a number: the panel says how many there were."""
import matplotlib.pyplot as plt
import numpy as np

from .layout import panel_grid
from .style import save_figure


def boxplot_figure(results, palette, problems, value_of, report_dir, stem, ylabel, caption,
                   log_scale=False):
    """value_of(run) -> float. Returns the FigureFile, or None when nothing finite is left."""
    if not problems:
        return None
    columns = min(3, len(problems))
    width = max(3.4, 0.75 * len(results.algorithms) + 1.6)
    figure, axes = panel_grid(len(problems), panel_width=width, panel_height=3.4,
                              max_columns=columns)
    anything = False
    for ax, problem in zip(axes, problems):
        data, labels, colours, infinite = [], [], [], []
        for algorithm in results.algorithms:
            runs = results.runs_of(problem, algorithm)
            if not runs:
                continue
            values = np.array([value_of(r) for r in runs], dtype=float)
            finite = values[np.isfinite(values)]
            data.append(finite if finite.size else np.array([np.nan]))
            labels.append(algorithm)
            colours.append(palette.colour(algorithm))
            infinite.append(int(np.sum(~np.isfinite(values))))
            anything = anything or finite.size > 0
        if not data:
            ax.set_visible(False)
            continue
        parts = ax.boxplot(data, patch_artist=True, widths=0.6,
                           medianprops={"color": "black", "linewidth": 1.4},
                           flierprops={"marker": "o", "markersize": 3.5, "alpha": 0.7})
        for box, colour in zip(parts["boxes"], colours):
            box.set_facecolor(colour)
            box.set_alpha(0.55)
            box.set_edgecolor(colour)
        ax.set_xticks(range(1, len(labels) + 1))
        # Runs without a finite value are counted under their algorithm's name, not drawn.
        ticks = [f"{label}\n(+{count} ∞)" if count else label
                 for label, count in zip(labels, infinite)]
        ax.set_xticklabels(ticks, rotation=30 if len(labels) > 3 else 0,
                           ha="right" if len(labels) > 3 else "center")
        if log_scale:
            finite_all = np.concatenate([d[np.isfinite(d)] for d in data])
            if finite_all.size and finite_all.min() > 0:
                ax.set_yscale("log")
        ax.set_title(problem)
        ax.set_ylabel(ylabel)
        ax.grid(True, axis="y")
    for ax in axes[len(problems):]:
        ax.set_visible(False)
    if not anything:
        plt.close(figure)
        return None
    return save_figure(figure, report_dir, stem, caption, "distributions")
