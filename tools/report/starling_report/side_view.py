"""Side view of a planned path (the paper's fig. 9 c-d): the path's altitude and the ground's
along the horizontal distance flown, with the allowed band between h_min and h_max above the
ground."""
import matplotlib.pyplot as plt
import numpy as np

from .style import save_figure

SAMPLES = 600


def profile(scene, path, samples=SAMPLES):
    """(distance at waypoints, dense distance, dense ground, dense path altitude)."""
    steps = np.hypot(np.diff(path["x"]), np.diff(path["y"]))
    at_waypoints = np.concatenate([[0.0], np.cumsum(steps)])
    total = at_waypoints[-1]
    dense = np.unique(np.concatenate([np.linspace(0.0, total, samples), at_waypoints]))
    x = np.interp(dense, at_waypoints, path["x"])
    y = np.interp(dense, at_waypoints, path["y"])
    altitude = np.interp(dense, at_waypoints, path["amsl"])
    return at_waypoints, dense, scene.ground(x, y), altitude


def side_view_figure(scene, run, colour, marker, report_dir, stem):
    path = run.path()
    at_waypoints, distance, ground, altitude = profile(scene, path)
    low = float(np.nanmin(ground))
    with np.errstate(invalid="ignore"):
        high = float(np.nanmax(np.concatenate([altitude, ground + scene.altitude_max])))
    base = low - 0.08 * (high - low + 1.0)
    figure, ax = plt.subplots(figsize=(7.6, 3.9), layout="constrained")
    ax.fill_between(distance, base, ground, color="#a6845a", alpha=0.9, linewidth=0,
                    label="Ground")
    ax.fill_between(distance, ground + scene.altitude_min, ground + scene.altitude_max,
                    color="#2ca02c", alpha=0.16, linewidth=0,
                    label=f"Allowed band: {scene.altitude_min:g}–{scene.altitude_max:g} "
                          f"{scene.z_unit} above ground")
    ax.plot(distance, ground + scene.altitude_min, color="#2ca02c", linewidth=0.9,
            linestyle="--", label="h_min")
    ax.plot(distance, ground + scene.altitude_max, color="#2ca02c", linewidth=0.9,
            linestyle=":", label="h_max")
    ax.plot(distance, altitude, color=colour, linewidth=2.0, label=f"Path ({run.algorithm})")
    ax.plot(at_waypoints, path["amsl"], linestyle="none", marker=marker, markersize=5,
            color=colour, label="Waypoints")
    ax.plot(0, path["amsl"][0], linestyle="none", marker="o", markersize=9,
            markerfacecolor="white", markeredgecolor="black", markeredgewidth=1.6, label="Start", clip_on=False)
    ax.plot(at_waypoints[-1], path["amsl"][-1], linestyle="none", marker="*", markersize=15,
            markerfacecolor="#ffd700", markeredgecolor="black", label="Goal", clip_on=False)
    ax.set_xlim(0, distance[-1] if distance[-1] > 0 else 1)
    ax.set_ylim(base, high + 0.1 * (high - base))
    ax.set_xlabel(f"Horizontal distance flown ({scene.xy_axis_unit})")
    ax.set_ylabel(f"Altitude ({scene.z_unit} AMSL)")
    ax.set_title(f"{scene.label}: side view of the best path ({run.algorithm}, run {run.run})")
    ax.grid(True)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=4, frameon=False)
    caption = (f"Side view of problem {scene.label}: the altitude of the best path "
               f"({run.algorithm}, run {run.run}) and of the ground beneath it along the "
               f"horizontal distance flown; the green band is the allowed flight height, "
               f"from h_min = {scene.altitude_min:g} to h_max = {scene.altitude_max:g} "
               f"{scene.z_unit} above the ground.")
    if scene.xy_unit == "px":
        caption += " Reference mode: distance in DEM pixels, altitude in metres."
    return save_figure(figure, report_dir, stem, caption, "paths")
