"""The interactive 3D page of a UAV problem: interactive-<problem>.html, showing the terrain as a
surface, the threats as cylinders at their true heights, and the best path of each algorithm
with its start and goal. The pages of a report load plotly's JavaScript from one file beside
them, plotly.js (written once per report, about 9 MB, instead of once per page), with a relative
<script src>: they need no network and open from disk, also from a copy of the report folder.
Hovering a waypoint gives its height above ground and the least clearance over the ground of the
leg that starts there. It rotates, zooms, and each algorithm (and the threats)
is toggled by clicking its legend entry. Built with Debian's python3-plotly."""
import html
import math
import os

import numpy as np

from .style import THREAT_COLOUR
from .top_view import run_label, shown_runs
from .view_3d import _ceiling

MAX_SURFACE_CELLS = 160  # per side: enough relief, a page that stays light
MAX_LEG_SAMPLES = 4000  # points per leg at most at which its clearance is computed
PLOTLY_SCRIPT = "plotly.js"  # beside the pages, in the report directory


def plotly_available():
    try:
        import plotly.graph_objects  # noqa: F401
    except ImportError:
        return False
    return True


def write_plotly_script(report_dir):
    """Writes REPORT_DIR/plotly.js, the plotly.js of the installed plotly (Debian's
    python3-plotly), which every interactive page loads; returns its file name."""
    from plotly.offline import get_plotlyjs

    path = os.path.join(report_dir, PLOTLY_SCRIPT)
    with open(path + ".part", "w", encoding="utf-8") as f:
        f.write(get_plotlyjs())
    os.replace(path + ".part", path)  # a page never sees half a script
    return PLOTLY_SCRIPT


def _cell_size(scene):
    steps = [abs(float(a[-1] - a[0])) / (len(a) - 1) for a in (scene.x, scene.y) if len(a) > 1]
    return min(steps) if steps and min(steps) > 0 else 1.0


def leg_clearances(scene, path):
    """Least height above the ground along each leg: the leg a straight line in x, y and AMSL
    altitude, sampled every half terrain cell (the ends included) against the terrain's bilinear
    surface; NaN where an altitude is unknown."""
    clearances = []
    half_cell = 0.5 * _cell_size(scene)
    for i in range(len(path["x"]) - 1):
        length = math.hypot(path["x"][i + 1] - path["x"][i], path["y"][i + 1] - path["y"][i])
        samples = int(min(MAX_LEG_SAMPLES, max(2, math.ceil(length / half_cell) + 1)))
        t = np.linspace(0.0, 1.0, samples)
        x = path["x"][i] + t * (path["x"][i + 1] - path["x"][i])
        y = path["y"][i] + t * (path["y"][i + 1] - path["y"][i])
        z = path["amsl"][i] + t * (path["amsl"][i + 1] - path["amsl"][i])
        gap = z - scene.ground(x, y)
        clearances.append(float(np.min(gap)) if np.all(np.isfinite(gap)) else math.nan)
    return clearances


def _metres(value):
    return "—" if not math.isfinite(value) else f"{value:.1f} m"


def _hover_texts(scene, path, algorithm):
    legs = leg_clearances(scene, path)
    unit = "px" if scene.xy_unit == "px" else scene.xy_unit
    texts = []
    last = len(path["x"]) - 1
    for i in range(len(path["x"])):
        name = "start" if i == 0 else "goal" if i == last else f"waypoint {i}"
        lines = [f"<b>{html.escape(algorithm)}</b>: {name}",
                 f"x {path['x'][i]:.1f} {unit}, y {path['y'][i]:.1f} {unit}",
                 f"altitude {_metres(path['amsl'][i])} AMSL",
                 f"height above ground {_metres(path['agl'][i])}"]
        if i < last:
            lines.append(f"leg {i}→{i + 1}: least clearance {_metres(legs[i])}")
        texts.append("<br>".join(lines))
    return texts, legs


def _cylinder(go, threat, low, top, colour, first):
    theta = np.linspace(0.0, 2.0 * math.pi, 40)
    x = threat.x + threat.radius * np.cos(theta)
    y = threat.y + threat.radius * np.sin(theta)
    top_text = "no top (drawn to the view's ceiling)" if not math.isfinite(threat.top) \
        else f"top {threat.top:.1f} m AMSL"
    hover = (f"threat at ({threat.x:g}, {threat.y:g})<br>radius {threat.radius:g}<br>"
             f"{top_text}<extra></extra>")
    return go.Surface(x=np.vstack([x, x]), y=np.vstack([y, y]),
                      z=np.vstack([np.full_like(x, low), np.full_like(x, top)]),
                      surfacecolor=np.zeros((2, len(x))), colorscale=[[0, colour], [1, colour]],
                      showscale=False, opacity=0.45, name="threats", legendgroup="threats",
                      showlegend=first, hovertemplate=hover)


def interactive_view_page(results, scene, palette, report_dir, file_name):
    """Writes REPORT_DIR/FILE_NAME, which loads REPORT_DIR/plotly.js (write_plotly_script);
    returns the algorithms drawn, [] when no run has a path (nothing is written then)."""
    import plotly.graph_objects as go

    shown = shown_runs(results, scene.label)
    if not shown:
        return []
    low, high = scene.height_range
    step_x = max(1, math.ceil(len(scene.x) / MAX_SURFACE_CELLS))
    step_y = max(1, math.ceil(len(scene.y) / MAX_SURFACE_CELLS))
    xs, ys = scene.x[::step_x], scene.y[::step_y]
    z = scene.height[::step_y, ::step_x]
    traces = [go.Surface(
        x=xs, y=ys, z=z, colorscale="Earth", cmin=low, cmax=high, name="terrain",
        colorbar=dict(title=f"terrain ({scene.z_unit})", len=0.6, x=1.0),
        hovertemplate="x %{x:.1f}, y %{y:.1f}<br>ground %{z:.1f} m AMSL<extra>terrain</extra>",
        lighting=dict(ambient=0.6, diffuse=0.7, specular=0.05), opacity=1.0)]
    ceiling = max(_ceiling(scene, run.path()) for run in shown.values())
    for k, threat in enumerate(scene.threats):
        top = threat.top if math.isfinite(threat.top) else ceiling
        traces.append(_cylinder(go, threat, low, top, THREAT_COLOUR, k == 0))
    worst_clearance = {}
    for algorithm, run in shown.items():
        path = run.path()
        texts, legs = _hover_texts(scene, path, algorithm)
        finite = [c for c in legs if math.isfinite(c)]
        worst_clearance[algorithm] = min(finite) if finite else math.nan
        colour = palette.colour(algorithm)
        traces.append(go.Scatter3d(
            x=path["x"], y=path["y"], z=path["amsl"], mode="lines+markers",
            name=f"{algorithm} ({run_label(run)})",
            legendgroup=algorithm, line=dict(color=colour, width=6),
            marker=dict(size=4, color=colour), text=texts, hovertemplate="%{text}<extra></extra>"))
    start_x = [scene.start[0]]
    goal_x = [scene.goal[0]]
    first = next(iter(shown.values())).path()
    traces.append(go.Scatter3d(x=start_x, y=[scene.start[1]], z=[first["amsl"][0]],
                               mode="markers", name="start",
                               marker=dict(size=7, color="white", symbol="circle",
                                           line=dict(color="black", width=2)),
                               hovertemplate="start<extra></extra>"))
    traces.append(go.Scatter3d(x=goal_x, y=[scene.goal[1]], z=[first["amsl"][-1]],
                               mode="markers", name="goal",
                               marker=dict(size=7, color="#ffd700", symbol="diamond",
                                           line=dict(color="black", width=1)),
                               hovertemplate="goal<extra></extra>"))
    x_extent = float(scene.x[-1] - scene.x[0]) or 1.0
    y_extent = float(scene.y[-1] - scene.y[0]) or 1.0
    longest = max(x_extent, y_extent)
    unit = scene.xy_axis_unit
    figure = go.Figure(traces)
    figure.update_layout(
        title=f"{scene.label}: best path of each algorithm (drag to rotate, scroll to zoom, "
              f"click a legend entry to hide or show it)",
        scene=dict(xaxis_title=f"x ({unit})", yaxis_title=f"y ({unit})",
                   zaxis_title=f"altitude ({scene.z_unit} AMSL)",
                   zaxis=dict(range=[low, ceiling]),
                   aspectmode="manual",
                   aspectratio=dict(x=x_extent / longest, y=y_extent / longest, z=0.45)),
        legend=dict(itemclick="toggle", itemdoubleclick="toggleothers", x=0.0, y=1.0,
                    bgcolor="rgba(255,255,255,0.7)"),
        margin=dict(l=0, r=0, t=50, b=0), height=760)
    body = figure.to_html(full_html=False, include_plotlyjs=False,
                          config={"displaylogo": False, "responsive": True})
    rows = "".join(f"<tr><td>{html.escape(a)}</td><td>{_metres(worst_clearance[a])}</td>"
                   f"<td>{_metres(float(np.nanmin(shown[a].path()['agl'])))}</td></tr>"
                   for a in shown)
    note = (" Reference mode: x and y are DEM pixels, heights in metres." if scene.xy_unit == "px"
            else "")
    page = f"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{html.escape(scene.label)}: interactive 3D view</title>
<script src="{PLOTLY_SCRIPT}" charset="utf-8"></script>
<style>body {{ font-family: "DejaVu Sans", Arial, sans-serif; margin: 1em 2em; }}
table {{ border-collapse: collapse; }} td, th {{ padding: .2em .8em; text-align: left; }}</style>
</head>
<body>
<p><a href="index.html" target="_top">← the report</a></p>
{body}
<p>Terrain surface, threats as cylinders of their collision radius up to their top (a threat
without a top is drawn to the view's ceiling), the best run of each algorithm (feasible before
infeasible, then the lowest fitness) with start ○ and goal ◆. Hover a waypoint for its height
above the ground and the least clearance over the ground of the leg starting there (sampled
every half terrain cell).{note}</p>
<table><thead><tr><th>algorithm</th><th>least leg clearance</th><th>lowest waypoint (AGL)</th>
</tr></thead><tbody>{rows}</tbody></table>
</body>
</html>
"""
    with open(os.path.join(report_dir, file_name), "w", encoding="utf-8") as f:
        f.write(page)
    return list(shown)
