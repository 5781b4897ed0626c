#!/usr/bin/python3
"""Plan a path on the paper's Christmas Island model, plot it, then run the quick experiment
and print the mean best cost per algorithm. From the repository's root, after a build:

    PYTHONPATH=build/release/lib/python3.11/dist-packages /usr/bin/python3 \
        examples/python/plan_and_plot.py --out /tmp/plan-and-plot

(or without PYTHONPATH once `cmake --install` has put the module in a prefix on sys.path).
Writes OUT/path.png and the results directory OUT/quick. docs/python.md explains each call.
"""

import argparse
import os

import matplotlib

matplotlib.use("Agg")  # files only, no window
import matplotlib.pyplot as plt  # noqa: E402

import starling  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="results/plan-and-plot",
                        help="output folder (default: results/plan-and-plot)")
    parser.add_argument("--iterations", type=int, default=200, help="SPSO iterations")
    parser.add_argument("--threads", type=int, default=0, help="experiment threads (0: all)")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)

    # 1. One path: SPSO at the paper's settings (500 particles), seed 1.
    scenario = os.path.join(ROOT, "configs", "scenarios", "christmas-ref.yaml")
    plan = starling.plan(scenario, "spso", seed=1, iterations=args.iterations)
    path = plan["path"]
    print(f"christmas-ref: cost {plan['fitness']:.4f}, "
          f"{'feasible' if plan['feasible'] else 'INFEASIBLE'}, terms "
          + ", ".join(f"{k} {v:.4f}" for k, v in plan["terms"].items()))

    # 2. The path over the threats, and its height above ground.
    fig, (top, side) = plt.subplots(1, 2, figsize=(11, 4.5))
    for threat in plan["metadata"]["threats"]:
        top.add_patch(plt.Circle((threat["x"], threat["y"]), threat["radius"], color="tab:red",
                                 alpha=0.35))
    top.plot(path["x"], path["y"], "o-", color="tab:blue", label="SPSO")
    top.plot(path["x"][0], path["y"][0], "ks", label="start")
    top.plot(path["x"][-1], path["y"][-1], "k*", markersize=12, label="goal")
    top.set(xlabel="x (DEM column)", ylabel="y (DEM row)", title="top view", aspect="equal")
    top.legend()
    side.plot(range(len(path["agl"])), path["agl"], "o-")
    side.set(xlabel="waypoint", ylabel="height above ground (m)", title="altitude")
    fig.tight_layout()
    figure = os.path.join(args.out, "path.png")
    fig.savefig(figure, dpi=100)
    print(f"figure: {figure}")

    # 3. The quick experiment (SPSO against PSO), then the mean best cost per algorithm.
    experiment = os.path.join(ROOT, "configs", "experiments", "quick.yaml")
    summary = starling.run(experiment, out=os.path.join(args.out, "quick"), threads=args.threads)
    runs = starling.load_results(summary["directory"])
    costs = {}
    for r in runs:
        costs.setdefault(r["algorithm"], []).append(
            float("inf") if r["best_fitness"] is None else r["best_fitness"])
    print(f"quick: {summary['runs_done_now']} runs in {summary['wall_seconds']:.1f} s")
    for algorithm, values in costs.items():
        print(f"  {algorithm:<6} mean best cost {sum(values) / len(values):.4f} "
              f"over {len(values)} runs")


if __name__ == "__main__":
    main()
