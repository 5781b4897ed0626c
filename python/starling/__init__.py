"""starling from Python: plan UAV paths, run experiments, read results, optimise your own problem.

    import starling
    plan = starling.plan("configs/scenarios/christmas-ref.yaml", seed=1)
    plan["path"]["x"], plan["fitness"], plan["feasible"], plan["terms"], plan["trace"]["best"]
    summary = starling.run("configs/experiments/quick.yaml", out="results/quick", threads=2)
    runs = starling.load_results("results/quick", frame=True)   # a pandas DataFrame

The numbers are the `starling` executable's, bit for bit, for the same inputs and seed: every
function calls the framework's own code (the registry, solve(), the runner, the results reader).
Errors are starling.Error (starling.ConfigError when a file, key or argument is at fault) with
the messages the CLI prints. docs/python.md describes every function.
"""

import os as _os
import warnings as _warnings

import numpy as _np

from . import _layout
from . import _starling
from ._starling import ConfigError, Error

__all__ = [
    "ConfigError",
    "Error",
    "Problem",
    "evaluate",
    "list",
    "load_plugin",
    "load_results",
    "optimize",
    "plan",
    "plugins",
    "run",
    "version",
]

_TERMINATION_KEYS = ("iterations", "evaluations", "seconds", "target")


def version():
    """starling's version, e.g. '0.1.0'."""
    return _starling.version()


def load_plugin(path):
    """Loads a plugin library (lib*.so) and registers its components, as `starling --plugin`.

    Raises starling.Error naming the file when it is not a starling plugin, was built for
    another starling, or registers a name that is already taken."""
    _starling.load_plugin(_os.fspath(path))


def plugins():
    """The plugin files loaded so far (the built-in ones included)."""
    return sorted(_starling.plugins())


def _load_plugins_at_import():
    # As the executable does: the built-in plugin folder, then STARLING_PLUGIN_PATH. A plugin
    # that fails is a warning; a function needing one of its components fails with the name.
    folders = [_layout.plugin_directory]
    folders += [p for p in _os.environ.get("STARLING_PLUGIN_PATH", "").split(":") if p]
    for folder in folders:
        for file in _starling.plugin_files_in(folder):
            try:
                _starling.load_plugin(file)
            except Error as e:
                _warnings.warn(f"starling: {e}", RuntimeWarning, stacklevel=3)


_load_plugins_at_import()


def list():  # noqa: A001 - the name of `starling list`
    """Every registered algorithm, problem and encoding with its parameters: a dict with the
    keys 'algorithms', 'problems' and 'encodings', each a list of dicts as `starling list
    --json` prints them (name, summary, parameters, origin, ...)."""
    return _starling.list()


def _split_limits(params):
    limits = {k: params.pop(k) for k in _TERMINATION_KEYS if k in params}
    return limits


def _with_path(result):
    solution = result.get("solution") or {}
    points = solution.get("path") if isinstance(solution, dict) else None
    if points is not None:
        result["path"] = {
            key: _np.array([_np.nan if p[key] is None else p[key] for p in points], dtype=float)
            for key in ("x", "y", "agl", "amsl")
        }
    result["fitness"] = result["best_fitness"]
    return result


def plan(scenario, algorithm="spso", seed=1, *, encoding=None, mode=None, nodes=None,
         encoding_params=None, **params):
    """Plans one UAV path on a scenario, as `starling plan SCENARIO --algorithm A --seed S`.

    params are the algorithm's parameters (population=500, update="asynchronous", ...) and the
    limits iterations=, evaluations=, seconds=, target= (default: 200 iterations, as the CLI).
    encoding_params is a dict of the encoding's parameters; mode 'reference' or 'safe' and
    nodes override the scenario's.

    Returns a dict: 'path' ({'x', 'y', 'agl', 'amsl'}: numpy arrays, start and goal included),
    'fitness', 'feasible', 'terms' (F1..F4), 'trace' ({'iteration', 'evaluations', 'best'}:
    numpy arrays), 'genotype', 'decision', 'evaluations', 'iterations', 'stop_reason',
    'wall_seconds', 'solution' and 'metadata' (what `starling report` draws: terrain, threats).
    """
    limits = _split_limits(params)
    result = _starling.plan(
        _os.fspath(scenario), algorithm, int(seed), encoding, mode or "", int(nodes or 0),
        params, dict(encoding_params or {}), limits)
    return _with_path(result)


def evaluate(scenario, encoding, genotypes, *, mode=None):
    """Costs of genotypes on a scenario, as `starling evaluate`: genotypes is an (N, D) array,
    one genotype per row in genotype order (spherical-chain: r1, psi1, phi1, r2, ... as
    plan() returns them). Returns a dict of numpy arrays: 'cost' (N), 'feasible' (N), 'terms' ({name: (N)})
    and 'decision' (N, 3n: the decoded waypoints one after another, x, y, z, z above ground)."""
    array = _np.asarray(genotypes, dtype=float)
    if array.ndim == 1:
        array = array[_np.newaxis, :]
    return _starling.evaluate(_os.fspath(scenario), encoding, array, mode or "")


def optimize(problem, algorithm="pso", seed=1, *, encoding=None, encoding_params=None, **params):
    """Runs any starling optimizer, through any encoding, on a Python problem (a starling.Problem
    or any object with lower, upper and evaluate(x) or evaluate_batch(X)).

    params are the algorithm's parameters and at least one limit: iterations=, evaluations=,
    seconds= or target=. Returns the same dict as plan() (without 'path'): 'fitness',
    'decision' (the best solution), 'genotype', 'trace', ... An exception raised by the problem
    stops the run and comes through as it was raised."""
    limits = _split_limits(params)
    result = _starling.optimize(problem, algorithm, int(seed), encoding, params,
                                dict(encoding_params or {}), limits)
    return _with_path(result)


def run(experiment, out=None, threads=0, *, resume=False, progress=False):
    """Runs an experiment file, as `starling run EXPERIMENT --out OUT --threads N [--resume]`,
    writing the results directory (docs/results-format.md). threads=0: one per hardware thread;
    the numbers do not depend on it. Returns a dict: 'directory', 'runs_total', 'runs_done_now',
    'runs_done_before', 'threads', 'wall_seconds'. progress=True prints one line per run to
    stderr."""
    return _starling.run(_os.fspath(experiment), None if out is None else _os.fspath(out),
                         int(threads), bool(resume), bool(progress))


def _flat_row(record):
    row = {k: v for k, v in record.items() if k not in ("terms",)}
    for name, value in (record.get("terms") or {}).items():
        row["term_" + name] = _np.inf if value is None else value
    if row.get("best_fitness", 0) is None:
        row["best_fitness"] = _np.inf
    return row


def load_results(directory, frame=False):
    """The runs of a results directory, sorted by index: a list of dicts with the keys of
    runs.jsonl (docs/results-format.md; null numbers are None), or with frame=True a pandas
    DataFrame (Debian's python3-pandas), one row per run, a column per key, the cost terms as
    term_<name> columns and infinite fitness as inf. A torn last line (a run cut off by a kill)
    is dropped with a warning."""
    contents = _starling.load_results(_os.fspath(directory))
    if contents["torn_tail"]:
        _warnings.warn(f"{directory}: dropped a torn last line of runs.jsonl", RuntimeWarning,
                       stacklevel=2)
    records = contents["records"]
    if not frame:
        return records
    try:
        import pandas
    except ImportError as e:
        raise ImportError("load_results(frame=True) needs pandas: apt-get install "
                          "python3-pandas") from e
    return pandas.DataFrame([_flat_row(r) for r in records])


class Problem:
    """A problem written in Python, for starling.optimize() and any optimizer and encoding.

    Subclass it and define evaluate(self, x) -> float (x a 1-D numpy array, minimised), or
    evaluate_batch(self, X) -> one float per row of X (a 2-D numpy array, one solution per row),
    or both (the optimizers evaluate whole populations through evaluate_batch when there is
    one). NaN counts as +inf. With constraints, define evaluate_constrained(self, x) ->
    (cost, violation) instead (violation >= 0, 0 when feasible); the run's rule (the algorithm
    parameter constraints="deb", "death" or "penalty") then compares solutions.

        class Sphere(starling.Problem):
            def __init__(self, n):
                super().__init__([-5.0] * n, [5.0] * n, name="sphere")
            def evaluate(self, x):
                return float(x @ x)

    lower and upper are the box; anchor (optional) is (origin, target[, point_dimension]) for
    the chained encodings (spherical-chain, phase-angle), whose decision vector is a chain of
    points from origin towards target.
    """

    def __init__(self, lower, upper, name=None, anchor=None):
        self.lower = _np.asarray(lower, dtype=float)
        self.upper = _np.asarray(upper, dtype=float)
        self.name = name if name is not None else type(self).__name__
        self.anchor = anchor

    @property
    def dimension(self):
        return len(self.lower)

    def __repr__(self):
        return f"<starling.Problem {self.name!r}: {self.dimension} variables>"


