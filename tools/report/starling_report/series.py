"""Best-so-far curves of several runs on a common axis, and their median and quartiles.

Runs record their best-so-far fitness at their own iterations or evaluation counts; to take a
median across runs every run is read as a step function (the best known at x is the value of the
last record at or before x) on one grid. After its last record a run keeps its final value (it
stopped, its best does not change); before its first record it has no value (NaN) and does not
count. Infinite values (nothing finite found yet) take part in the order statistics as +inf, so a
median is infinite when more than half the runs have found nothing finite."""
import numpy as np

MAX_GRID_POINTS = 400


def common_grid(xs, max_points=MAX_GRID_POINTS):
    """The sorted union of the runs' x values, thinned evenly to at most max_points."""
    values = np.unique(np.concatenate([np.asarray(x, dtype=float) for x in xs])) if xs else []
    if len(values) <= max_points:
        return np.asarray(values, dtype=float)
    picks = np.unique(np.round(np.linspace(0, len(values) - 1, max_points)).astype(int))
    return values[picks]


def step_values(x, y, grid):
    """y(grid) for the step function through (x, y); NaN before x[0], y[-1] after x[-1]."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    at = np.searchsorted(x, grid, side="right") - 1
    return np.where(at >= 0, y[np.clip(at, 0, None)], np.nan)


def quantiles(samples, qs):
    """Quantiles down the columns of samples (runs x grid) with linear interpolation.

    NaN entries are left out; +inf counts as larger than every number: a quantile that falls on
    or between an infinite value is infinite. Columns with no value give NaN."""
    samples = np.asarray(samples, dtype=float)
    if samples.ndim == 1:
        samples = samples[:, None]
    ordered = np.sort(samples, axis=0)  # NaN sorts last, +inf just before it
    count = np.sum(~np.isnan(samples), axis=0)
    out = np.full((len(qs), samples.shape[1]), np.nan)
    columns = np.arange(samples.shape[1])
    has = count > 0
    for row, q in enumerate(qs):
        position = q * np.maximum(count - 1, 0)
        low = np.floor(position).astype(int)
        high = np.ceil(position).astype(int)
        fraction = position - low
        v_low = ordered[np.clip(low, 0, None), columns]
        v_high = ordered[np.clip(high, 0, None), columns]
        with np.errstate(invalid="ignore"):
            value = np.where(fraction > 0, v_low + (v_high - v_low) * fraction, v_low)
        value = np.where(np.isinf(v_low) | ((fraction > 0) & np.isinf(v_high)), np.inf, value)
        out[row] = np.where(has, value, np.nan)
    return out


def median_band(curves, axis_key, transform=None):
    """Median and interquartile range of several runs' traces along 'iteration' or 'evaluations'.

    curves: list of Trace. transform maps the best values (e.g. to errors) before the statistics.
    Returns (grid, q25, median, q75), or None when no trace has a point."""
    pairs = []
    for trace in curves:
        x = getattr(trace, axis_key)
        y = trace.best if transform is None else transform(trace.best)
        if len(x):
            pairs.append((x, y))
    if not pairs:
        return None
    grid = common_grid([x for x, _ in pairs])
    samples = np.vstack([step_values(x, y, grid) for x, y in pairs])
    q25, q50, q75 = quantiles(samples, (0.25, 0.5, 0.75))
    return grid, q25, q50, q75
