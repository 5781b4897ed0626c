"""Top view of a UAV problem (the paper's figs. 6-7 and 10-11): the terrain as a shaded relief
with a colour bar in metres, the threats as circles (collision radius filled, danger ring
dashed), start and goal, and the best path of each algorithm."""
import matplotlib.pyplot as plt
import numpy as np
from matplotlib import cm
from matplotlib import colors as mcolors
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Patch

from .style import THREAT_COLOUR, save_figure
from .terrain import shaded_relief, terrain_colormap


def best_run(runs):
    """The run to show for an algorithm: feasible before infeasible, then the lowest fitness;
    only runs whose solution has a path. None when there is none."""
    candidates = [r for r in runs if r.path() is not None]
    if not candidates:
        return None
    return min(candidates, key=lambda r: (not r.feasible, r.best_fitness, r.run))


def shown_runs(results, label):
    """algorithm -> the run drawn for it (best_run) on problem `label`, in the experiment's
    algorithm order; the algorithms without a path are left out."""
    shown = {}
    for algorithm in results.algorithms:
        run = best_run(results.runs_of(label, algorithm))
        if run is not None:
            shown[algorithm] = run
    return shown


def run_label(run):
    if not run.finite:
        return "no finite fitness"
    text = f"{run.best_fitness:.0f}" if abs(run.best_fitness) >= 1000 else f"{run.best_fitness:.4g}"
    return text if run.feasible else text + ", infeasible"


def draw_terrain(ax, scene, with_colour_bar=True):
    """Shaded relief with height contours; returns the colour bar (or None)."""
    low, high = scene.height_range
    cmap = terrain_colormap()
    norm = mcolors.Normalize(vmin=low, vmax=high)
    dx = (scene.x[-1] - scene.x[0]) / max(len(scene.x) - 1, 1)
    dy = (scene.y[-1] - scene.y[0]) / max(len(scene.y) - 1, 1)
    extent = (scene.x[0] - dx / 2, scene.x[-1] + dx / 2, scene.y[0] - dy / 2, scene.y[-1] + dy / 2)
    ax.imshow(shaded_relief(scene, cmap, norm), origin="lower", extent=extent,
              interpolation="bilinear", aspect="equal", zorder=0)
    finite = scene.height[np.isfinite(scene.height)]
    if len(scene.x) > 1 and len(scene.y) > 1 and finite.size and finite.max() > finite.min():
        ax.contour(scene.x, scene.y, scene.height, levels=10, colors="k", linewidths=0.35,
                   alpha=0.35, zorder=1)
    ax.set_xlim(extent[0], extent[1])
    ax.set_ylim(extent[2], extent[3])
    if not with_colour_bar:
        return None
    mappable = cm.ScalarMappable(norm=norm, cmap=cmap)
    return ax.figure.colorbar(mappable, ax=ax, shrink=0.85, pad=0.02,
                              label=f"Terrain height ({scene.z_unit})")


def draw_threats(ax, scene):
    for t in scene.threats:
        ax.add_patch(Circle((t.x, t.y), t.radius, facecolor=THREAT_COLOUR, alpha=0.45,
                            edgecolor=THREAT_COLOUR, linewidth=1.0, zorder=2))
        ax.add_patch(Circle((t.x, t.y), scene.danger_radius(t), fill=False,
                            edgecolor=THREAT_COLOUR, linestyle="--", linewidth=1.0, zorder=2))


def draw_start_goal(ax, scene):
    ax.plot(scene.start[0], scene.start[1], linestyle="none", marker="o", markersize=9,
            markerfacecolor="white", markeredgecolor="black", markeredgewidth=1.6, zorder=6)
    ax.plot(scene.goal[0], scene.goal[1], linestyle="none", marker="*", markersize=15,
            markerfacecolor="#ffd700", markeredgecolor="black", markeredgewidth=1.0, zorder=6)


def legend_handles_for_scene(scene):
    unit = scene.xy_axis_unit
    handles = [
        Line2D([], [], linestyle="none", marker="o", markersize=8, markerfacecolor="white",
               markeredgecolor="black", markeredgewidth=1.6, label="Start"),
        Line2D([], [], linestyle="none", marker="*", markersize=13, markerfacecolor="#ffd700",
               markeredgecolor="black", label="Goal"),
    ]
    if scene.threats:
        handles.append(Patch(facecolor=THREAT_COLOUR, alpha=0.45, edgecolor=THREAT_COLOUR,
                             label="Threat (collision radius)"))
        handles.append(Line2D([], [], color=THREAT_COLOUR, linestyle="--",
                              label=f"Danger ring (+{scene.drone_size + scene.danger_distance:g} "
                                    f"{unit})"))
    return handles


def _include_paths(ax, paths):
    """Widens the axes beyond the terrain when a path leaves it, so that no path is cut off."""
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    xs = np.concatenate([p["x"] for p in paths])
    ys = np.concatenate([p["y"] for p in paths])
    margin = 0.02 * max(x1 - x0, y1 - y0)
    if xs.min() < x0 or xs.max() > x1:
        ax.set_xlim(min(x0, xs.min() - margin), max(x1, xs.max() + margin))
    if ys.min() < y0 or ys.max() > y1:
        ax.set_ylim(min(y0, ys.min() - margin), max(y1, ys.max() + margin))


def top_view_figure(results, scene, palette, report_dir, stem):
    """The FigureFile, with the runs of shown_runs; None when no run has a path."""
    shown = shown_runs(results, scene.label)
    if not shown:
        return None
    x_extent = scene.x[-1] - scene.x[0]
    y_extent = scene.y[-1] - scene.y[0]
    ratio = y_extent / x_extent if x_extent > 0 else 1.0
    legend_entries = len(shown) + 2 + (2 if scene.threats else 0)
    legend_rows = -(-legend_entries // 3)
    # The map is about 5.4 inches wide; below it the axis label and the legend's rows.
    height = min(10.0, max(4.0, 5.4 * ratio + 1.3 + 0.3 * legend_rows))
    figure, ax = plt.subplots(figsize=(7.2, height), layout="constrained")
    draw_terrain(ax, scene)
    draw_threats(ax, scene)
    handles = []
    for rank, (algorithm, run) in enumerate(shown.items()):
        path = run.path()
        # The experiment's first algorithm (usually the one proposed) is drawn on top.
        line, = ax.plot(path["x"], path["y"], color=palette.colour(algorithm), linewidth=2.0,
                        marker=palette.marker(algorithm), markersize=4,
                        zorder=4 + 0.01 * (len(shown) - rank),
                        label=f"{algorithm} ({run_label(run)})")
        handles.append(line)
    draw_start_goal(ax, scene)
    _include_paths(ax, [run.path() for run in shown.values()])
    unit = scene.xy_axis_unit
    ax.set_xlabel(f"x ({unit})")
    ax.set_ylabel(f"y ({unit})")
    ax.set_title(scene.label)
    ax.legend(handles=handles + legend_handles_for_scene(scene), loc="upper center",
              bbox_to_anchor=(0.5, -0.11), ncol=3, frameon=False)
    caption = (f"Top view of problem {scene.label}: the best path found by each algorithm over "
               f"the terrain (colour bar: height in {scene.z_unit}); threats as filled circles "
               f"(collision radius) with their danger ring dashed (radius + drone size + danger "
               f"distance); start ○ and goal ★. The legend gives each path's fitness.")
    if scene.xy_unit == "px":
        caption += " Reference mode: x and y are DEM pixels, heights in metres."
    return save_figure(figure, report_dir, stem, caption, "paths")
