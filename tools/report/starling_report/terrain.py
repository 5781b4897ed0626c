"""The UAV problem's description from problems/<label>.json metadata: terrain grid, threats,
start, goal, altitude band and units, checked and turned into arrays."""
import math
from dataclasses import dataclass

import numpy as np
from matplotlib import colors as mcolors
from matplotlib import pyplot as plt
from scipy.interpolate import RegularGridInterpolator


# Heights beyond this (in metres) are no-data markers such as GeoTIFF's -3.4e38, not terrain.
NO_DATA_BEYOND = 1e5


class MetadataError(ValueError):
    """A UAV problem description that cannot be drawn; the message names the file and key."""


@dataclass
class Threat:
    x: float
    y: float
    radius: float
    top: float  # absolute altitude of the cylinder's top, inf for a cylinder without top


@dataclass
class Scene:
    label: str
    x: np.ndarray  # grid columns (ascending)
    y: np.ndarray  # grid rows (ascending)
    height: np.ndarray  # (ny, nx), NaN where the terrain has no data
    threats: list
    start: tuple  # (x, y, agl)
    goal: tuple
    altitude_min: float  # AGL band
    altitude_max: float
    danger_distance: float
    drone_size: float
    xy_unit: str  # 'm' or 'px'
    z_unit: str
    mode: str

    @property
    def xy_axis_unit(self):
        return "DEM pixels" if self.xy_unit == "px" else self.xy_unit

    def ground(self, x, y):
        """Terrain height at points (bilinear in the grid; clamped to the grid's edge)."""
        x = np.clip(np.asarray(x, dtype=float), self.x[0], self.x[-1])
        y = np.clip(np.asarray(y, dtype=float), self.y[0], self.y[-1])
        if len(self.x) < 2 or len(self.y) < 2:
            return np.full(np.shape(x), float(np.nanmean(self.height)))
        interpolate = RegularGridInterpolator((self.y, self.x), self.height, method="linear")
        return interpolate(np.stack([y, x], axis=-1))

    @property
    def height_range(self):
        finite = self.height[np.isfinite(self.height)]
        if finite.size == 0:
            return 0.0, 1.0
        low, high = float(finite.min()), float(finite.max())
        if high - low < 1e-9:
            low, high = low - 0.5, high + 0.5
        return low, high

    def danger_radius(self, threat):
        return threat.radius + self.drone_size + self.danger_distance


def _number(value, where, allow_null=False):
    if value is None and allow_null:
        return math.inf
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise MetadataError(f"{where} must be a finite number, got {value!r}")
    return float(value)


def _point(value, where):
    if not isinstance(value, list) or len(value) < 2:
        raise MetadataError(f"{where} must be [x, y, agl]")
    numbers = [_number(v, f"{where}[{i}]") for i, v in enumerate(value[:3])]
    while len(numbers) < 3:
        numbers.append(0.0)
    return tuple(numbers)


def _axis(values, where):
    if not isinstance(values, list) or len(values) < 2:
        raise MetadataError(f"{where} must be an array of at least two numbers")
    axis = np.array([_number(v, f"{where}[{i}]") for i, v in enumerate(values)])
    steps = np.diff(axis)
    if len(axis) > 1 and not (np.all(steps > 0) or np.all(steps < 0)):
        raise MetadataError(f"{where} must be strictly increasing or decreasing")
    return axis


def _plain_heights(rows):
    """The grid as an array when every height is a finite int or float within NO_DATA_BEYOND
    (the usual case, at numpy's speed), else None."""
    if any(type(v) not in (int, float) for row in rows for v in row):
        return None
    height = np.array(rows, dtype=float)
    if not np.all(np.abs(height) <= NO_DATA_BEYOND):  # also false for inf and NaN
        return None
    return height


def scene_from_metadata(label, metadata, source):
    """Builds the Scene of a uav-path problem; source names the file in messages."""
    where = f"{source}: metadata"
    terrain = metadata.get("terrain")
    if not isinstance(terrain, dict):
        raise MetadataError(f"{where}.terrain is missing (the grid the report draws)")
    x = _axis(terrain.get("x"), f"{where}.terrain.x")
    y = _axis(terrain.get("y"), f"{where}.terrain.y")
    rows = terrain.get("height")
    if not isinstance(rows, list) or len(rows) != len(y):
        raise MetadataError(f"{where}.terrain.height must have one row per terrain.y value "
                            f"({len(y)}), got {len(rows) if isinstance(rows, list) else rows!r}")
    for j, row in enumerate(rows):
        if not isinstance(row, list) or len(row) != len(x):
            raise MetadataError(f"{where}.terrain.height[{j}] must have {len(x)} values "
                                f"(one per terrain.x)")
    height = _plain_heights(rows)
    if height is None:  # no-data cells, or a value to name in a message: cell by cell
        height = np.empty((len(y), len(x)))
        for j, row in enumerate(rows):
            for i, v in enumerate(row):
                if v is None:
                    height[j, i] = np.nan  # no data
                else:
                    value = _number(v, f"{where}.terrain.height[{j}][{i}]")
                    height[j, i] = value if abs(value) <= NO_DATA_BEYOND else np.nan
    if x[0] > x[-1]:
        x, height = x[::-1], height[:, ::-1]
    if y[0] > y[-1]:
        y, height = y[::-1], height[::-1, :]
    threats = []
    for k, t in enumerate(metadata.get("threats") or []):
        if not isinstance(t, dict):
            raise MetadataError(f"{where}.threats[{k}] must be an object")
        threats.append(Threat(_number(t.get("x"), f"{where}.threats[{k}].x"),
                              _number(t.get("y"), f"{where}.threats[{k}].y"),
                              _number(t.get("radius"), f"{where}.threats[{k}].radius"),
                              _number(t.get("top"), f"{where}.threats[{k}].top", True)))
    altitude = metadata.get("altitude") or {}
    if not isinstance(altitude, dict):
        raise MetadataError(f"{where}.altitude must be an object {{min, max}}")
    units = metadata.get("units") or {}
    return Scene(label=label, x=x, y=y, height=height, threats=threats,
                 start=_point(metadata.get("start"), f"{where}.start"),
                 goal=_point(metadata.get("goal"), f"{where}.goal"),
                 altitude_min=_number(altitude.get("min", 0), f"{where}.altitude.min"),
                 altitude_max=_number(altitude.get("max", 0), f"{where}.altitude.max"),
                 danger_distance=_number(metadata.get("danger_distance", 0),
                                         f"{where}.danger_distance"),
                 drone_size=_number(metadata.get("drone_size", 0), f"{where}.drone_size"),
                 xy_unit=str(units.get("xy", "m")), z_unit=str(units.get("z", "m")),
                 mode=str(metadata.get("mode", "")))


def terrain_colormap():
    """matplotlib's 'terrain' without its sea blues, lightened so that paths stand out on it."""
    base = plt.get_cmap("terrain")
    samples = base(np.linspace(0.25, 0.95, 256))
    samples[:, :3] = 0.3 + 0.7 * samples[:, :3]
    return mcolors.ListedColormap(samples, name="starling_terrain")


def shaded_relief(scene, cmap, norm):
    """RGB image of the terrain coloured by height and lit from the north-west (hillshade), with
    an alpha channel (0 where the terrain has no data) only when some cell has no data: an
    opaque image without one is drawn the same, and a PDF holds it without a transparency mask
    (which took a sixth of the top view's PDF time to write).

    The vertical exaggeration is chosen from the map's extent so that the relief reads the same
    whether x/y are metres or DEM pixels."""
    height = scene.height
    fill = np.where(np.isfinite(height), height, norm.vmin)
    low, high = scene.height_range
    extent = max(scene.x[-1] - scene.x[0], scene.y[-1] - scene.y[0], 1e-9)
    dx = (scene.x[-1] - scene.x[0]) / max(len(scene.x) - 1, 1) or 1.0
    dy = (scene.y[-1] - scene.y[0]) / max(len(scene.y) - 1, 1) or 1.0
    exaggeration = 0.12 * extent / (high - low)
    light = mcolors.LightSource(azdeg=315, altdeg=45)
    # Rows run south to north here, the image is drawn with origin='lower': flip for the light.
    rgb = light.shade(fill[::-1], cmap=cmap, norm=norm, vert_exag=exaggeration, dx=dx, dy=dy,
                      blend_mode="soft")[::-1]
    rgb = np.array(rgb)[..., :3]
    no_data = ~np.isfinite(height)
    if not no_data.any():
        return rgb
    rgba = np.concatenate([rgb, np.ones(rgb.shape[:2] + (1,))], axis=-1)
    rgba[no_data, 3] = 0.0
    return rgba
