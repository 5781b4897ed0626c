"""Reads a results directory (docs/results-format.md) and checks it, naming the file, line and key
at fault when something is wrong. Infinite values are null in the JSON files; here they become
float('inf') so that no null ever reaches arithmetic or a plot by accident."""
import json
import math
import os
from dataclasses import dataclass, field

import numpy as np

SUPPORTED_FORMAT = 1


class ReportError(Exception):
    """An error that leaves nothing to report; its message is shown to the user as it is."""


@dataclass
class Trace:
    iteration: np.ndarray
    evaluations: np.ndarray
    best: np.ndarray  # best-so-far fitness, inf where it was still infinite


@dataclass
class RunResult:
    line: int  # line in runs.jsonl, for messages
    index: int
    problem: str
    algorithm: str
    run: int
    seed: object
    best_fitness: float  # inf when the run found nothing finite
    feasible: bool
    terms: dict  # {} when null
    solution: dict  # {} when absent
    trace: object  # Trace or None
    evaluations: object
    iterations: object
    stop_reason: str
    wall_seconds: object
    violation: float = 0.0  # the best solution's constraint violation (inf when null)

    @property
    def finite(self):
        return math.isfinite(self.best_fitness)

    def path(self):
        """The UAV path of the best solution as arrays (x, y, agl, amsl), or None.
        A null coordinate (e.g. amsl off the terrain) becomes NaN, which plots leave out."""
        points = self.solution.get("path") if isinstance(self.solution, dict) else None
        if not isinstance(points, list) or len(points) < 2:
            return None
        try:
            columns = {key: np.array([np.nan if p[key] is None else _number(p[key])
                                      for p in points], dtype=float)
                       for key in ("x", "y", "agl", "amsl")}
        except (KeyError, TypeError, ValueError):
            return None
        if not (np.all(np.isfinite(columns["x"])) and np.all(np.isfinite(columns["y"]))):
            return None
        return columns


@dataclass
class ProblemInfo:
    label: str
    name: str
    parameters: dict
    metadata: dict
    file: object  # the problems/<label>.json path, or None when the file is missing
    known_optimum: object = None  # the file's top-level "known_optimum" ({"value", "location"})


@dataclass
class MissingCell:
    problem: str
    algorithm: str
    runs: list  # run indices not finished

    def describe(self):
        return f"problem {self.problem}, algorithm {self.algorithm}: {format_ranges(self.runs)}"


@dataclass
class Results:
    directory: str
    manifest: dict
    experiment: dict
    problems: list  # problem labels in the experiment's order
    algorithms: list  # algorithm labels in the experiment's order
    algorithm_info: dict  # label -> the manifest's algorithm entry
    problem_info: dict  # label -> ProblemInfo
    runs: list
    runs_total: int
    runs_per_cell: int
    finished: object  # the manifest's finish time, None while running or after a kill
    warnings: list = field(default_factory=list)
    missing: list = field(default_factory=list)  # MissingCell

    @property
    def partial(self):
        return self.finished is None or len(self.runs) < self.runs_total

    def runs_of(self, problem, algorithm):
        return sorted((r for r in self.runs if r.problem == problem and r.algorithm == algorithm),
                      key=lambda r: r.run)

    def runs_of_problem(self, problem):
        return [r for r in self.runs if r.problem == problem]

    def partial_description(self):
        """One sentence saying what is missing, or '' for a complete experiment."""
        if not self.partial:
            return ""
        finished = len(self.runs)
        parts = [f"partial experiment: {finished} of {self.runs_total} runs finished"]
        if self.finished is None:
            parts.append("manifest.json has no finish time (the experiment is still running, "
                         "or was stopped before the end)")
        return "; ".join(parts) + "."


def format_ranges(values):
    """[0, 1, 2, 5, 7, 8] -> 'runs 0-2, 5, 7-8'."""
    values = sorted(values)
    pieces = []
    start = previous = None
    for v in values:
        if start is None:
            start = previous = v
        elif v == previous + 1:
            previous = v
        else:
            pieces.append(_range_text(start, previous))
            start = previous = v
    if start is not None:
        pieces.append(_range_text(start, previous))
    word = "run" if len(values) == 1 else "runs"
    return f"{word} " + ", ".join(pieces)


def _range_text(a, b):
    return str(a) if a == b else f"{a}-{b}"


def _number(value):
    """A JSON number or null (infinite) as a float."""
    if value is None:
        return math.inf
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise TypeError(f"expected a number or null, got {json.dumps(value)[:40]}")
    return float(value)


def _read_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except json.JSONDecodeError as e:
        raise ReportError(f"{path}: not valid JSON: {e.msg} (line {e.lineno}, column {e.colno})")
    except OSError as e:
        raise ReportError(f"{path}: cannot be read: {e.strerror}")


def _require(mapping, key, where, kind=None):
    if not isinstance(mapping, dict) or key not in mapping:
        raise ReportError(f"{where}: missing key '{key}'")
    value = mapping[key]
    if kind is not None and not isinstance(value, kind):
        names = {dict: "an object", list: "an array", str: "a string", int: "an integer"}
        raise ReportError(f"{where}: '{key}' must be {names.get(kind, kind)}, got "
                          f"{json.dumps(value)[:60]}")
    return value


def _looks_like_experiment(path):
    return os.path.isfile(os.path.join(path, "manifest.json"))


def _check_directory(directory):
    if not os.path.exists(directory):
        raise ReportError(f"{directory}: no such directory")
    if not os.path.isdir(directory):
        raise ReportError(f"{directory}: not a directory (give the results directory that "
                          f"`starling run EXPERIMENT.yaml --out DIR` wrote)")
    entries = sorted(e for e in os.listdir(directory) if not e.startswith("."))
    if not entries:
        raise ReportError(f"{directory} is empty: there are no results to report. Write some "
                          f"with `starling run EXPERIMENT.yaml --out {directory}`.")
    if not _looks_like_experiment(directory):
        shown = ", ".join(entries[:6]) + (", ..." if len(entries) > 6 else "")
        message = (f"{directory} is not a starling results directory: it has no manifest.json "
                   f"(it holds: {shown}).")
        inside = [e for e in entries if _looks_like_experiment(os.path.join(directory, e))]
        if inside:
            message += " Results directories inside it: " + ", ".join(
                os.path.join(directory, e) for e in inside[:6]) + "."
        raise ReportError(message)


def _read_manifest(directory):
    path = os.path.join(directory, "manifest.json")
    manifest = _read_json(path)
    if not isinstance(manifest, dict):
        raise ReportError(f"{path}: expected a JSON object")
    version = _require(manifest, "format", path)
    if version != SUPPORTED_FORMAT:
        raise ReportError(f"{path}: format {json.dumps(version)} is not supported (this report "
                          f"reads format {SUPPORTED_FORMAT})")
    experiment = _require(manifest, "experiment", path, dict)
    where = f"{path}: experiment"
    for key in ("problems", "algorithms"):
        entries = _require(experiment, key, where, list)
        for i, entry in enumerate(entries):
            _require(entry, "label", f"{where}.{key}[{i}]", str)
    runs_total = _require(manifest, "runs_total", path, int)
    if runs_total < 0:
        raise ReportError(f"{path}: runs_total must not be negative, got {runs_total}")
    runs = experiment.get("runs", None)
    if runs is not None and (not isinstance(runs, int) or isinstance(runs, bool) or runs < 0):
        raise ReportError(f"{where}: 'runs' must be a non-negative integer, got {json.dumps(runs)}")
    return manifest


def _parse_trace(value, where):
    if value is None:
        return None
    if not isinstance(value, dict):
        raise ReportError(f"{where}: 'trace' must be an object or null")
    arrays = {}
    for key in ("iteration", "evaluations", "best"):
        column = value.get(key)
        if not isinstance(column, list):
            raise ReportError(f"{where}: trace.{key} must be an array")
        try:
            arrays[key] = np.array([_number(v) for v in column], dtype=float)
        except TypeError as e:
            raise ReportError(f"{where}: trace.{key}: {e}")
    lengths = {key: len(a) for key, a in arrays.items()}
    if len(set(lengths.values())) != 1:
        raise ReportError(f"{where}: trace arrays differ in length ({lengths})")
    for key in ("iteration", "evaluations"):
        a = arrays[key]
        if not np.all(np.isfinite(a)) or np.any(np.diff(a) < 0):
            raise ReportError(f"{where}: trace.{key} must be finite and non-decreasing")
    return Trace(arrays["iteration"], arrays["evaluations"], arrays["best"])


def _parse_run(record, where):
    if not isinstance(record, dict):
        raise ReportError(f"{where}: expected a JSON object")
    problem = _require(record, "problem", where, str)
    algorithm = _require(record, "algorithm", where, str)
    run = _require(record, "run", where, int)
    index = record.get("index", -1)
    try:
        best = _number(_require(record, "best_fitness", where))
    except TypeError as e:
        raise ReportError(f"{where}: best_fitness: {e}")
    terms = record.get("terms") or {}
    if not isinstance(terms, dict):
        raise ReportError(f"{where}: 'terms' must be an object or null")
    solution = record.get("solution") or {}
    if not isinstance(solution, dict):
        raise ReportError(f"{where}: 'solution' must be an object")
    try:
        violation = _number(record.get("violation", 0.0))
    except TypeError as e:
        raise ReportError(f"{where}: violation: {e}")
    return RunResult(line=0, index=index, problem=problem, algorithm=algorithm, run=run,
                     seed=record.get("seed"), best_fitness=best,
                     feasible=bool(record.get("feasible", math.isfinite(best))), terms=terms,
                     solution=solution, trace=_parse_trace(record.get("trace"), where),
                     evaluations=record.get("evaluations"), iterations=record.get("iterations"),
                     stop_reason=str(record.get("stop_reason", "")),
                     wall_seconds=record.get("wall_seconds"),
                     violation=violation)


def record_problem(record):
    """Why a parsed line is not a run record ('' when it is one): the rules of
    docs/results-format.md, shared with the C++ reader (framework/src/experiment/results.cpp)."""
    if not isinstance(record, dict):
        return "not a JSON object"
    for key in ("problem", "algorithm"):
        if not isinstance(record.get(key), str):
            return f"has no string '{key}'"
    run = record.get("run")
    if not isinstance(run, int) or isinstance(run, bool) or run < 0:
        return "has no whole number 'run' >= 0"
    best = record.get("best_fitness", "absent")
    if best is not None and (not isinstance(best, (int, float)) or isinstance(best, bool)):
        return "has no 'best_fitness' (a number or null)"
    return ""


def read_run_lines(path):
    """The run records of runs.jsonl by the shared rules (docs/results-format.md, "Reading
    runs.jsonl"): returns (records, torn) with records a list of (line number, record). Raises
    ReportError for damage: an invalid line before the last, or a run given twice."""
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        raise ReportError(f"{path}: cannot be read: {e.strerror}")
    lines = data.split(b"\n")
    tail = lines.pop()  # the bytes after the last newline: a torn write unless blank
    torn = bool(tail.strip(b" \t\r"))
    records = []
    seen = {}
    for number, raw in enumerate(lines, start=1):
        if not raw.strip(b" \t\r"):
            continue
        try:
            record = json.loads(raw.decode("utf-8"))
            problem = record_problem(record)
        except UnicodeDecodeError:
            problem = "not valid UTF-8"
        except ValueError as e:
            problem = f"not valid JSON: {getattr(e, 'msg', e)}"
        if problem:
            if not torn and all(not rest.strip(b" \t\r") for rest in lines[number:]):
                return records, True  # a complete but invalid last line: torn as well
            raise ReportError(f"{path} line {number}: not a run record ({problem}); the file is "
                              f"damaged: only the last line may be torn")
        key = (record["problem"], record["algorithm"], record["run"])
        if key in seen:
            raise ReportError(f"{path} line {number}: repeats run {key[2]} of problem '{key[0]}' "
                              f"x algorithm '{key[1]}' (first on line {seen[key]}); a runner "
                              f"never writes a run twice, so the file was edited or joined: keep "
                              f"one of the two lines")
        seen[key] = number
        records.append((number, record))
    return records, torn


def _read_runs(directory, warnings):
    path = os.path.join(directory, "runs.jsonl")
    if not os.path.exists(path):
        return []
    records, torn = read_run_lines(path)
    if torn:
        # A run being written when the runner was stopped; `starling run --resume` redoes it.
        warnings.append(f"{path}: the last line is incomplete or invalid (a run cut off when "
                        f"the experiment stopped); it is ignored.")
    runs = []
    for number, record in records:
        run = _parse_run(record, f"{path} line {number}")
        run.line = number
        runs.append(run)
    return runs


def problem_file_stem(label):
    """The runner's file name for a label: characters outside [A-Za-z0-9._+-] become '_'."""
    stem = "".join(c if (c.isascii() and c.isalnum()) or c in "._+-" else "_" for c in label)
    return "_" + stem if stem in ("", ".", "..") else stem


def _read_problem(directory, label, entry, warnings):
    path = os.path.join(directory, "problems", f"{problem_file_stem(label)}.json")
    exact = os.path.join(directory, "problems", f"{label}.json")
    if not os.path.exists(path) and os.path.exists(exact):
        path = exact
    if not os.path.exists(path):
        warnings.append(f"{path} is missing: figures that need the problem's description "
                        f"(terrain, threats, known optimum) are left out for {label}.")
        return ProblemInfo(label, str(entry.get("name", "")), entry.get("parameters") or {}, {},
                           None)
    data = _read_json(path)
    if not isinstance(data, dict):
        raise ReportError(f"{path}: expected a JSON object")
    metadata = data.get("metadata") or {}
    if not isinstance(metadata, dict):
        raise ReportError(f"{path}: 'metadata' must be an object or null")
    return ProblemInfo(label, str(data.get("name", entry.get("name", ""))),
                       data.get("parameters") or entry.get("parameters") or {}, metadata, path,
                       data.get("known_optimum"))


def load_results(directory):
    """Reads and checks a results directory; raises ReportError when there is nothing to report."""
    directory = os.path.normpath(directory)
    _check_directory(directory)
    manifest = _read_manifest(directory)
    experiment = manifest["experiment"]
    warnings = []
    problems = [p["label"] for p in experiment["problems"]]
    algorithms = [a["label"] for a in experiment["algorithms"]]
    runs = _read_runs(directory, warnings)
    runs_total = manifest["runs_total"]
    runs_per_cell = experiment.get("runs")
    if runs_per_cell is None:
        cells = max(1, len(problems) * len(algorithms))
        runs_per_cell = runs_total // cells
    if not runs:
        state = ("the experiment is still running or was stopped before its first run finished"
                 if manifest.get("finished") is None else "runs.jsonl holds no run")
        raise ReportError(f"{directory}: no run has finished yet (0 of {runs_total}): {state}. "
                          f"Nothing to report.")
    for label in sorted({r.problem for r in runs} - set(problems)):
        warnings.append(f"runs.jsonl has runs of problem {label}, which manifest.json does not "
                        f"list; they are reported after the listed ones.")
        problems.append(label)
    for label in sorted({r.algorithm for r in runs} - set(algorithms)):
        warnings.append(f"runs.jsonl has runs of algorithm {label}, which manifest.json does not "
                        f"list; they are reported after the listed ones.")
        algorithms.append(label)
    entries = {p["label"]: p for p in experiment["problems"]}
    problem_info = {label: _read_problem(directory, label, entries.get(label, {}), warnings)
                    for label in problems}
    algorithm_info = {a["label"]: a for a in experiment["algorithms"]}
    finished_keys = {(r.problem, r.algorithm, r.run) for r in runs}
    missing = []
    for p in [p["label"] for p in experiment["problems"]]:
        for a in [a["label"] for a in experiment["algorithms"]]:
            absent = [i for i in range(runs_per_cell) if (p, a, i) not in finished_keys]
            if absent:
                missing.append(MissingCell(p, a, absent))
    return Results(directory=directory, manifest=manifest, experiment=experiment,
                   problems=problems, algorithms=algorithms, algorithm_info=algorithm_info,
                   problem_info=problem_info, runs=runs, runs_total=runs_total,
                   runs_per_cell=runs_per_cell, finished=manifest.get("finished"),
                   warnings=warnings, missing=missing)
