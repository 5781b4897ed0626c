#!/usr/bin/python3
"""Compares a results directory's SPSO runs on christmas-ref with the public code's distribution.

    /usr/bin/python3 tools/compare-with-public-spso.py RESULTS_DIR [--algorithm spso]
        [--problem christmas-ref]

The public code's figures are those of ../shared/data/reference/README.md: five runs of the
public MATLAB code in GNU Octave, and the summary of 945 runs of an independent C++ port (median
4717.9, about 28 % of runs on the eastern route above 5000). Only the five Octave values are
given one by one, so three tests are made, each at alpha = 0.05:
  - Mann-Whitney U of the runs against the five Octave values (two-sided);
  - a sign test of the runs' median against the port's median 4717.9;
  - a binomial test of the share of runs above 5000 against 28 %.
The runs are consistent with the public code when no test rejects. Exit status 0 when
consistent, 1 when not, 2 on bad input.
"""
import argparse
import csv
import math
import sys
from pathlib import Path

from scipy import stats

OCTAVE_RUNS = [4702.19, 4741.02, 4686.30, 5162.13, 5163.72]
PORT_MEDIAN = 4717.9
EASTERN_SHARE = 0.28
EASTERN_ABOVE = 5000.0
ALPHA = 0.05


def final_costs(directory, algorithm, problem):
    path = Path(directory) / "runs.csv"
    if not path.is_file():
        raise SystemExit(f"compare-with-public-spso: {path}: no such file (a results directory?)")
    costs = []
    with path.open(newline="") as f:
        for row in csv.DictReader(f):
            if row["algorithm"] == algorithm and row["problem"] == problem:
                value = float(row["best_fitness"])
                costs.append(value)
    if not costs:
        raise SystemExit(f"compare-with-public-spso: {path}: no runs of '{algorithm}' on '{problem}'")
    return costs


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results")
    parser.add_argument("--algorithm", default="spso")
    parser.add_argument("--problem", default="christmas-ref")
    args = parser.parse_args()
    try:
        costs = final_costs(args.results, args.algorithm, args.problem)
    except SystemExit as e:
        print(e, file=sys.stderr)
        return 2
    finite = [c for c in costs if math.isfinite(c)]
    n = len(costs)
    eastern = sum(1 for c in costs if c > EASTERN_ABOVE)
    above_median = sum(1 for c in costs if c > PORT_MEDIAN)
    below_median = sum(1 for c in costs if c < PORT_MEDIAN)
    u = stats.mannwhitneyu(costs, OCTAVE_RUNS, alternative="two-sided")
    sign = stats.binomtest(above_median, above_median + below_median, 0.5)
    share = stats.binomtest(eastern, n, EASTERN_SHARE)
    print(f"{args.algorithm} on {args.problem}: {n} runs, {len(finite)} feasible")
    if finite:
        ordered = sorted(finite)
        median = ordered[len(ordered) // 2] if len(ordered) % 2 else (
            ordered[len(ordered) // 2 - 1] + ordered[len(ordered) // 2]) / 2
        mean = sum(finite) / len(finite)
        print(f"  mean {mean:.1f}, median {median:.1f}, min {ordered[0]:.1f}, max {ordered[-1]:.1f}")
    rows = [
        ("Mann-Whitney U against the 5 Octave runs", u.pvalue),
        (f"sign test of the median against {PORT_MEDIAN}", sign.pvalue),
        (f"share above {EASTERN_ABOVE:.0f}: {eastern}/{n} against {EASTERN_SHARE:.0%}", share.pvalue),
    ]
    consistent = True
    for name, p in rows:
        verdict = "consistent" if p > ALPHA else "differs"
        consistent = consistent and p > ALPHA
        print(f"  {name}: p = {p:.3f} ({verdict})")
    print("consistent with the public code" if consistent else "NOT consistent with the public code")
    return 0 if consistent else 1


if __name__ == "__main__":
    sys.exit(main())
