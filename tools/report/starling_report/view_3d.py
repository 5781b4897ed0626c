"""3D view of a planned path over the terrain surface with the threats as cylinders (the
paper's fig. 9 a-b)."""
import math

import matplotlib.pyplot as plt
import numpy as np
from matplotlib import cm
from matplotlib import colors as mcolors
from mpl_toolkits.mplot3d import art3d

from .style import THREAT_COLOUR, save_figure
from .terrain import terrain_colormap

MAX_SURFACE_CELLS = 90  # per side; matplotlib stays fast


def _ceiling(scene, path):
    """Height at which cylinders without a top are cut: above the path and the altitude band."""
    low, high = scene.height_range
    highest = np.nanmax(path["amsl"]) if np.any(np.isfinite(path["amsl"])) else high
    top = max(float(highest), high + scene.altitude_max)
    return top + 0.08 * (top - low)


def terrain_surface(ax, x, y, z, face_colours, **properties):
    """What ax.plot_surface(X, Y, Z, facecolors=face_colours, rcount=len(y), ccount=len(x),
    shade=False, **properties) draws (one quad per grid cell, coloured by its lower-left corner,
    the same vertex order), built with numpy instead of plot_surface's Python loop over the
    cells, which took a quarter of the figure's time."""
    grid_x, grid_y = np.meshgrid(x, y)
    corners = []
    for a in (grid_x, grid_y, z):
        corners.append(np.stack([a[:-1, :-1], a[:-1, 1:], a[1:, 1:], a[1:, :-1]], axis=-1))
    quads = np.stack(corners, axis=-1).reshape(-1, 4, 3)
    colours = np.asarray(face_colours)[:-1, :-1].reshape(-1, np.shape(face_colours)[-1])
    had_data = ax.has_data()
    surface = art3d.Poly3DCollection(quads, **properties)
    surface.set_facecolors(colours)
    surface.set_edgecolors(colours)
    ax.add_collection(surface)
    ax.auto_scale_xyz(grid_x, grid_y, z, had_data)
    return surface


def view_3d_figure(scene, run, colour, marker, report_dir, stem):
    path = run.path()
    low, high = scene.height_range
    cmap = terrain_colormap()
    norm = mcolors.Normalize(vmin=low, vmax=high)
    step_x = max(1, math.ceil(len(scene.x) / MAX_SURFACE_CELLS))
    step_y = max(1, math.ceil(len(scene.y) / MAX_SURFACE_CELLS))
    xs, ys = scene.x[::step_x], scene.y[::step_y]
    z = scene.height[::step_y, ::step_x]
    z = np.where(np.isfinite(z), z, low)
    light = mcolors.LightSource(azdeg=315, altdeg=45)
    faces = light.shade(z, cmap=cmap, norm=norm, blend_mode="soft",
                        vert_exag=0.12 * max(xs[-1] - xs[0], ys[-1] - ys[0], 1e-9) / (high - low))

    figure = plt.figure(figsize=(7.6, 5.8))
    ax = figure.add_subplot(projection="3d", computed_zorder=False)
    surface = terrain_surface(ax, xs, ys, z, faces, linewidth=0, antialiased=False, zorder=1)
    # In the PDF the terrain surface is an image (at style.PDF_RASTER_DPI) while the threats, the
    # path, the text and the axes stay vector graphics: its thousands of tiny vector faces made
    # the PDF slow to write and to display, for nothing that the image does not show.
    surface.set_rasterized(True)
    ceiling = _ceiling(scene, path)
    theta = np.linspace(0, 2 * math.pi, 48)
    for t in scene.threats:
        top = t.top if math.isfinite(t.top) else ceiling
        cx = t.x + t.radius * np.cos(theta)
        cy = t.y + t.radius * np.sin(theta)
        ax.plot_surface(np.vstack([cx, cx]), np.vstack([cy, cy]),
                        np.vstack([np.full_like(cx, low), np.full_like(cx, top)]),
                        color=THREAT_COLOUR, alpha=0.35, linewidth=0, shade=False, zorder=2)
        ax.plot(cx, cy, np.full_like(cx, top), color=THREAT_COLOUR, linewidth=0.8, zorder=3)
    ground = path["amsl"] - path["agl"]
    for x, y, g, a in zip(path["x"], path["y"], ground, path["amsl"]):
        ax.plot([x, x], [y, y], [g, a], color="0.25", linewidth=0.6, linestyle=":", zorder=4)
    ax.plot(path["x"], path["y"], path["amsl"], color=colour, linewidth=2.4, marker=marker,
            markersize=4, zorder=5, label=f"{run.algorithm}, run {run.run}")
    ax.scatter([path["x"][0]], [path["y"][0]], [path["amsl"][0]], s=60, c="white",
               edgecolors="black", linewidths=1.5, depthshade=False, zorder=6, label="Start")
    ax.scatter([path["x"][-1]], [path["y"][-1]], [path["amsl"][-1]], s=160, c="#ffd700",
               marker="*", edgecolors="black", linewidths=0.8, depthshade=False, zorder=6,
               label="Goal")
    unit = scene.xy_axis_unit
    ax.set_xlabel(f"x ({unit})", labelpad=6)
    ax.set_ylabel(f"y ({unit})", labelpad=6)
    ax.set_zlabel(f"Altitude ({scene.z_unit} AMSL)", labelpad=6)
    ax.set_xlim(scene.x[0], scene.x[-1])
    ax.set_ylim(scene.y[0], scene.y[-1])
    ax.set_zlim(low, ceiling)
    x_extent = scene.x[-1] - scene.x[0] or 1.0
    y_extent = scene.y[-1] - scene.y[0] or 1.0
    ax.set_box_aspect((x_extent, y_extent, 0.45 * max(x_extent, y_extent)))
    ax.view_init(elev=32, azim=-58)
    ax.set_title(f"{scene.label}: best path ({run.algorithm}, fitness {_fitness(run)})")
    ax.legend(loc="upper left", bbox_to_anchor=(0.0, 0.98))
    figure.subplots_adjust(left=0.0, right=0.86, bottom=0.03, top=0.95)
    bar_axes = figure.add_axes([0.88, 0.25, 0.022, 0.5])
    figure.colorbar(cm.ScalarMappable(norm=norm, cmap=cmap), cax=bar_axes,
                    label=f"Terrain height ({scene.z_unit})")
    caption = (f"3D view of problem {scene.label}: the best path of the experiment "
               f"({run.algorithm}, run {run.run}) over the terrain surface; threats as "
               f"cylinders of their collision radius (those without a top are cut above the "
               f"path); dotted lines drop from the waypoints to the ground.")
    if scene.xy_unit == "px":
        caption += " Reference mode: x and y are DEM pixels, altitude in metres."
    return save_figure(figure, report_dir, stem, caption, "paths")


def _fitness(run):
    if not run.finite:
        return "∞"
    return f"{run.best_fitness:.0f}" if abs(run.best_fitness) >= 1000 else f"{run.best_fitness:.4g}"
