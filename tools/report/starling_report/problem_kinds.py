"""What kind of problem a label is (a UAV path with terrain, a benchmark function with a known
optimum, or neither) and how to measure a benchmark run's error."""
import math

import numpy as np

# Below this an error counts as zero (the CEC benchmarks' convention); on log axes errors are
# drawn no lower than this.
ERROR_FLOOR = 1e-8


def is_uav_path(info):
    return isinstance(info.metadata, dict) and info.metadata.get("kind") == "uav-path"


def _optimum_value(value):
    if isinstance(value, dict):
        value = value.get("value")
    if isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value):
        return float(value)
    return None


def known_optimum(info, runs):
    """(f*, where it came from) for a problem, or (None, '') when nothing gives it.

    Looked for at the top of problems/<label>.json ('known_optimum', as the runner writes it),
    in the problem's metadata ('known_optimum' or 'optimum', a number or {"value": ...}), then
    derived from the runs' cost term 'error' (f* = best_fitness - error, which must agree
    between runs)."""
    value = _optimum_value(info.known_optimum)
    if value is not None:
        return value, "known_optimum"
    for key in ("known_optimum", "optimum"):
        value = _optimum_value(info.metadata.get(key)) if isinstance(info.metadata, dict) else None
        if value is not None:
            return value, f"metadata.{key}"
    derived = [r.best_fitness - float(r.terms["error"]) for r in runs
               if r.finite and isinstance(r.terms.get("error"), (int, float))
               and not isinstance(r.terms.get("error"), bool)]
    if derived:
        spread = max(derived) - min(derived)
        scale = max(1.0, max(abs(v) for v in derived))
        if spread <= 1e-6 * scale:
            return float(np.median(derived)), "terms.error"
    return None, ""


def final_error(run, optimum):
    """best - f*, with errors below ERROR_FLOOR counted as 0; inf for a run with nothing finite."""
    if not run.finite:
        return math.inf
    error = run.terms.get("error") if isinstance(run.terms, dict) else None
    if not isinstance(error, (int, float)) or isinstance(error, bool):
        error = run.best_fitness - optimum
    error = max(float(error), 0.0)
    return 0.0 if error < ERROR_FLOOR else error


def error_transform(optimum):
    """Maps best-so-far fitness values to errors drawn on a log axis (floored at ERROR_FLOOR)."""
    def transform(best):
        with np.errstate(invalid="ignore"):
            return np.maximum(np.asarray(best, dtype=float) - optimum, ERROR_FLOOR)
    return transform
