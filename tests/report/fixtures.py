"""Small synthetic results directories in the format of docs/results-format.md, for the report's
tests (and for trying the report without running an experiment):

    python3 tests/report/fixtures.py uav /tmp/demo-uav
    python3 tests/report/fixtures.py benchmark /tmp/demo-bench --partial 7

Kinds: 'uav' (UAV paths over synthetic terrain in metres), 'reference' (the same in the paper's
reference mode: x/y in DEM pixels, z in metres) and 'benchmark' (benchmark functions, one with its
known optimum in the metadata and one with the error as a cost term). The numbers are made up
but shaped like real runs (monotone best-so-far traces, a better and a worse algorithm, one run
without a feasible solution); they are deterministic for a given seed."""
import argparse
import csv
import json
import math
import os

import numpy as np

CSV_COLUMNS = ["index", "problem", "algorithm", "algorithm_name", "encoding", "run", "seed",
               "best_fitness", "feasible", "evaluations", "iterations", "stop_reason",
               "wall_seconds"]


# ---- terrain ------------------------------------------------------------------------------------
def synthetic_terrain(nx, ny, cell, rng):
    """Heights in metres on an nx x ny grid: a few Gaussian hills on a gentle slope."""
    x = np.arange(nx) * cell
    y = np.arange(ny) * cell
    gx, gy = np.meshgrid(x, y)
    height = 40.0 + 0.02 * gx + 0.01 * gy
    for _ in range(6):
        cx, cy = rng.uniform(0, x[-1]), rng.uniform(0, y[-1])
        spread = rng.uniform(0.08, 0.2) * x[-1]
        height += rng.uniform(30, 110) * np.exp(-((gx - cx) ** 2 + (gy - cy) ** 2) / (2 * spread ** 2))
    return x, y, height


def bilinear(x, y, height, px, py):
    fx = np.clip(np.interp(px, x, np.arange(len(x))), 0, len(x) - 1.000001)
    fy = np.clip(np.interp(py, y, np.arange(len(y))), 0, len(y) - 1.000001)
    i, j = np.floor(fx).astype(int), np.floor(fy).astype(int)
    tx, ty = fx - i, fy - j
    return ((1 - tx) * (1 - ty) * height[j, i] + tx * (1 - ty) * height[j, i + 1] +
            (1 - tx) * ty * height[j + 1, i] + tx * ty * height[j + 1, i + 1])


# ---- records ------------------------------------------------------------------------------------
def trace_for(rng, final, initial, iterations, population, infinite_until=0):
    """A best-so-far trace falling from initial towards final (monotone, with plateaus)."""
    steps = np.arange(iterations + 1)
    noisy = final + (initial - final) * np.exp(-steps / (0.22 * iterations)) * rng.uniform(0.8, 1.2, len(steps))
    best = np.minimum.accumulate(np.maximum(noisy, final))
    best[-1] = final
    best = [None if k < infinite_until else float(v) for k, v in enumerate(best)]
    return {"iteration": [int(s) for s in steps],
            "evaluations": [int(population * (s + 1)) for s in steps],
            "best": best}


def manifest(name, problems, algorithms, runs, finished):
    return {
        "format": 1,
        "starling": {"version": "0.1.0", "commit": "fixture", "compiler": "GNU 12.2.0"},
        "machine": {"hostname": "fixture-host", "cores": 2, "os": "Linux 6.1 x86_64"},
        "started": "2026-12-12T10:00:00Z",
        "finished": "2026-12-12T10:03:12Z" if finished else None,
        "threads": 2,
        "runs_total": len(problems) * len(algorithms) * runs,
        "experiment": {
            "name": name, "file": f"/fixtures/{name}.yaml", "seed": 42, "runs": runs,
            "termination": {"iterations": 30}, "plugins": [],
            "problems": [{"label": p["label"], "name": p["name"], "parameters": p["parameters"]}
                         for p in problems],
            "algorithms": [{"label": a["label"], "name": a["name"], "parameters": a["parameters"],
                            "encoding": {"name": a["encoding"], "parameters": {}},
                            "termination": {"iterations": a["iterations"]}} for a in algorithms],
        },
    }


def uav_problems(kind, rng):
    """kind 'uav' gives the safe cost mode in metres, 'reference' the paper's reference mode."""
    mode = "reference" if kind == "reference" else "safe"
    problems = []
    for k, label in enumerate(["hills-1", "hills-2"]):
        nx, ny, cell = 64, 48, 10.0
        x, y, height = synthetic_terrain(nx, ny, cell, rng)
        if mode == "reference":  # the grid and the paths in pixels, heights in metres
            x, y = np.arange(nx, dtype=float), np.arange(ny, dtype=float)
        scale = 1.0 if mode != "reference" else 1.0 / cell
        threats = [{"x": float(x[-1] * fx), "y": float(y[-1] * fy), "radius": r * scale,
                    "top": top}
                   for fx, fy, r, top in [(0.35, 0.45, 45, None), (0.6, 0.6, 35, None),
                                          (0.55, 0.25, 30, 260.0), (0.8, 0.75, 40, None)][:3 + k]]
        problems.append({
            "label": label, "name": "uav-path",
            "parameters": {"scenario": f"/fixtures/{label}.yaml", "waypoints": 12, "mode": mode},
            "metadata": {
                "kind": "uav-path", "scenario": f"/fixtures/{label}.yaml", "dem": None,
                "mode": mode,
                "units": {"xy": "px", "z": "m"} if mode == "reference" else {"xy": "m", "z": "m"},
                "start": [float(x[-1] * 0.05), float(y[-1] * 0.1), 100.0],
                "goal": [float(x[-1] * 0.95), float(y[-1] * 0.9), 100.0],
                "altitude": {"min": 50, "max": 150},
                "threats": threats, "danger_distance": 10 * scale, "drone_size": 1 * scale,
                "terrain": {"x": [float(v) for v in x], "y": [float(v) for v in y],
                            "height": [[float(v) for v in row] for row in height]},
            },
        })
    return problems


def uav_path(problem, rng, wiggle):
    m = problem["metadata"]
    x, y = np.array(m["terrain"]["x"]), np.array(m["terrain"]["y"])
    height = np.array(m["terrain"]["height"])
    t = np.linspace(0, 1, 12)
    (sx, sy, _), (gx, gy, _) = m["start"], m["goal"]
    normal = np.array([-(gy - sy), gx - sx]) / math.hypot(gx - sx, gy - sy)
    offset = wiggle * (x[-1] - x[0]) * (0.18 * np.sin(math.pi * t) +
                                        0.03 * rng.standard_normal(len(t)) * np.sin(math.pi * t))
    px = sx + t * (gx - sx) + offset * normal[0]
    py = sy + t * (gy - sy) + offset * normal[1]
    agl = np.clip(100 + 25 * rng.standard_normal(len(t)), 55, 145)
    agl[0] = agl[-1] = 100.0
    ground = bilinear(x, y, height, px, py)
    return {"path": [{"x": float(a), "y": float(b), "agl": float(h), "amsl": float(g + h)}
                     for a, b, h, g in zip(px, py, agl, ground)]}


def uav_records(problems, algorithms, runs, rng):
    records = []
    index = 0
    for p_index, problem in enumerate(problems):
        base = 4800.0 + 500 * p_index
        for a_index, algorithm in enumerate(algorithms):
            for run in range(runs):
                final = base * algorithm["quality"] + rng.normal(0, 40 * algorithm["spread"])
                infeasible = algorithm["label"] == "qpso" and p_index == 1 and run == runs - 1
                trace = trace_for(rng, final, 3.0 * base, algorithm["iterations"],
                                  algorithm["population"], infinite_until=3)
                if infeasible:
                    trace["best"] = [None] * len(trace["best"])
                terms = None if infeasible else {
                    "F1": round(final * 0.8, 3), "F2": round(final * 0.1, 3),
                    "F3": round(final * 0.06, 3), "F4": round(final * 0.04, 3)}
                records.append(record(index, problem, algorithm, run, None if infeasible else final,
                                      not infeasible, terms,
                                      uav_path(problem, rng, 0.3 + 0.6 * a_index + 0.2 * rng.random()),
                                      trace))
                index += 1
    return records


def benchmark_problems():
    return [
        {"label": "sphere-5", "name": "sphere", "parameters": {"dimension": 5},
         "metadata": {"kind": "benchmark", "known_optimum": {"value": 0.0, "location": [0] * 5}}},
        {"label": "shifted-5", "name": "shifted-rastrigin", "parameters": {"dimension": 5},
         "metadata": {"kind": "benchmark"}},  # optimum 100, known from terms.error only
    ]


def benchmark_records(problems, algorithms, runs, rng):
    records = []
    index = 0
    for problem in problems:
        offset = 0.0 if problem["label"] == "sphere-5" else 100.0
        for a_index, algorithm in enumerate(algorithms):
            for run in range(runs):
                error = 10.0 ** rng.normal(-6 + 3 * a_index, 0.5)
                if a_index == 0 and run == 0:
                    error = 3e-10  # below the 1e-8 floor: counts as 0
                trace = trace_for(rng, offset + error, offset + 5e3, algorithm["iterations"],
                                  algorithm["population"])
                # error traces need many decades: make the fall geometric
                steps = np.arange(algorithm["iterations"] + 1)
                geometric = np.minimum.accumulate(error * (5e3 / error) ** (1 - steps / steps[-1]))
                trace["best"] = [float(offset + v) for v in geometric]
                records.append(record(index, problem, algorithm, run, offset + error, True,
                                      {"error": error} if offset else {},
                                      {"x": list(rng.normal(0, 1e-3, 5))}, trace))
                index += 1
    return records


def record(index, problem, algorithm, run, best, feasible, terms, solution, trace):
    return {"index": index, "problem": problem["label"], "algorithm": algorithm["label"],
            "algorithm_name": algorithm["name"], "encoding": algorithm["encoding"], "run": run,
            "seed": 1000003 * index + 17, "best_fitness": best, "feasible": feasible,
            "terms": terms, "solution": solution, "genotype": [0.0, 1.0], "decision": [0.0, 1.0],
            "trace": trace, "evaluations": trace["evaluations"][-1],
            "iterations": trace["iteration"][-1], "stop_reason": "iterations",
            "wall_seconds": round(0.5 + 0.01 * index, 3)}


# ---- writing ------------------------------------------------------------------------------------
def write_csv(path, records):
    terms = sorted({k for r in records for k in (r["terms"] or {})})
    with open(path, "w", newline="", encoding="utf-8") as f:
        out = csv.writer(f)
        out.writerow(CSV_COLUMNS + [f"term_{t}" for t in terms])
        for r in sorted(records, key=lambda r: r["index"]):
            row = ["inf" if r[c] is None and c == "best_fitness" else
                   ("true" if r[c] is True else "false" if r[c] is False else r[c])
                   for c in CSV_COLUMNS]
            row += [(r["terms"] or {}).get(t, "inf" if r["terms"] is None else "") for t in terms]
            out.writerow(row)


def write_experiment(directory, kind="uav", runs=4, finished_runs=None, torn_last_line=False,
                     seed=7):
    """Writes a results directory; finished_runs < all gives a partial (killed) experiment.
    Returns the manifest."""
    rng = np.random.default_rng(seed)
    if kind in ("uav", "reference"):
        algorithms = [
            {"label": "spso", "name": "pso", "encoding": "spherical-chain", "quality": 1.0,
             "spread": 1.0, "iterations": 30, "population": 50, "parameters": {"population": 50}},
            {"label": "pso", "name": "pso", "encoding": "cartesian", "quality": 1.08,
             "spread": 1.0, "iterations": 30, "population": 50, "parameters": {"population": 50}},
            {"label": "qpso", "name": "qpso", "encoding": "cartesian", "quality": 1.3,
             "spread": 4.0, "iterations": 30, "population": 50, "parameters": {"population": 50}},
        ]
        problems = uav_problems(kind, rng)
        records = uav_records(problems, algorithms, runs, rng)
        name = "fixture-uav" if kind == "uav" else "fixture-reference"
    elif kind == "benchmark":
        algorithms = [
            {"label": "de", "name": "de", "encoding": "cartesian", "iterations": 60,
             "population": 10, "parameters": {"population": 10}},
            {"label": "pso", "name": "pso", "encoding": "cartesian", "iterations": 30,
             "population": 20, "parameters": {"population": 20}},
        ]
        problems = benchmark_problems()
        records = benchmark_records(problems, algorithms, runs, rng)
        name = "fixture-benchmark"
    else:
        raise ValueError(f"unknown fixture kind {kind!r}")
    complete = finished_runs is None or finished_runs >= len(records)
    kept = records if complete else records[:finished_runs]
    os.makedirs(os.path.join(directory, "problems"), exist_ok=True)
    info = manifest(name, problems, algorithms, runs, complete)
    with open(os.path.join(directory, "manifest.json"), "w", encoding="utf-8") as f:
        json.dump(info, f, indent=2)
    for p in problems:
        with open(os.path.join(directory, "problems", p["label"] + ".json"), "w",
                  encoding="utf-8") as f:
            json.dump({"label": p["label"], "name": p["name"], "parameters": p["parameters"],
                       "metadata": p["metadata"]}, f)
    with open(os.path.join(directory, "runs.jsonl"), "w", encoding="utf-8") as f:
        for r in kept:
            f.write(json.dumps(r) + "\n")
        if torn_last_line and not complete:
            f.write(json.dumps(records[len(kept)])[:150])  # cut off mid-write, no newline
    if complete:
        write_csv(os.path.join(directory, "runs.csv"), kept)
    return info


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("kind", choices=("uav", "reference", "benchmark"))
    parser.add_argument("directory")
    parser.add_argument("--runs", type=int, default=4, help="runs per problem and algorithm")
    parser.add_argument("--partial", type=int, metavar="K",
                        help="stop after K runs, as if the experiment had been killed")
    args = parser.parse_args()
    write_experiment(args.directory, args.kind, args.runs, args.partial, args.partial is not None)
    print(args.directory)


if __name__ == "__main__":
    main()
