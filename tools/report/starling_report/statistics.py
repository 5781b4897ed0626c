"""The statistics tables in the paper's layout: per problem (row) and algorithm (three columns)
the mean and standard deviation of a final value over the runs, and a paired t-test of the first
algorithm (the reference) against each other one.

t-test notation as in the paper: D+ the reference is significantly better (lower mean), D- it is
significantly worse, N the difference is not significant, NA not applicable (the reference
itself, or fewer than two runs paired by run index). Runs are paired by their run index; a pair
with an infinite value on either side is left out. The significance level is 0.05 unless the
experiment's statistics.alpha says otherwise.

Runs with no finite value (no feasible solution) are not numbers: the mean and standard
deviation are over the finite runs and the cell says how many of the runs those are. The best
mean of a row (bold) is chosen first by the share of finite runs, then by the mean."""
import math
from dataclasses import dataclass

import numpy as np

ALPHA = 0.05


@dataclass
class CellSummary:
    values: dict  # run index -> value (inf when nothing finite)
    count: int
    finite: int
    mean: float
    std: float
    median: float
    best: float
    worst: float

    @property
    def all_finite(self):
        return self.finite == self.count


def summarise(values_by_run):
    values = np.array(list(values_by_run.values()), dtype=float)
    finite = values[np.isfinite(values)]
    nan = math.nan
    return CellSummary(
        values=dict(values_by_run), count=len(values), finite=len(finite),
        mean=float(np.mean(finite)) if len(finite) else nan,
        std=float(np.std(finite, ddof=1)) if len(finite) >= 2 else nan,
        median=float(np.median(values)) if len(values) else nan,
        best=float(np.min(values)) if len(values) else nan,
        worst=float(np.max(values)) if len(values) else nan)


def paired_t_test(reference, other, alpha=ALPHA):
    """'D+', 'D-', 'N' or 'NA' for the reference cell against another (lower is better)."""
    runs = sorted(set(reference.values) & set(other.values))
    pairs = [(reference.values[r], other.values[r]) for r in runs
             if math.isfinite(reference.values[r]) and math.isfinite(other.values[r])]
    if len(pairs) < 2:
        return "NA", math.nan
    a = np.array([p[0] for p in pairs])
    b = np.array([p[1] for p in pairs])
    differences = a - b
    if np.all(differences == differences[0]):
        # No spread in the differences: t is 0/0 (identical) or infinite (a constant shift).
        if differences[0] == 0:
            return "N", 1.0
        return ("D+" if differences[0] < 0 else "D-"), 0.0
    from scipy import stats as scipy_stats  # here: the figures' workers need none of it

    p_value = float(scipy_stats.ttest_rel(a, b).pvalue)
    if not p_value < alpha:
        return "N", p_value
    return ("D+" if np.mean(a) < np.mean(b) else "D-"), p_value


@dataclass
class PaperTable:
    problems: list
    algorithms: list
    cells: dict  # (problem, algorithm) -> CellSummary
    tests: dict  # (problem, algorithm) -> 'D+' | 'D-' | 'N' | 'NA'
    best: dict  # problem -> set of algorithms with the best mean (bold)


def paper_table(problems, algorithms, values, alpha=ALPHA):
    """values(problem, algorithm) -> {run: value}; cells with no run are left out. The first
    algorithm is the reference of the t-tests."""
    cells, tests, best = {}, {}, {}
    for p in problems:
        for a in algorithms:
            by_run = values(p, a)
            if by_run:
                cells[(p, a)] = summarise(by_run)
        present = [a for a in algorithms if (p, a) in cells]
        if not present:
            continue
        reference = cells.get((p, algorithms[0]))
        for a in present:
            if a == algorithms[0] or reference is None:
                tests[(p, a)] = "NA"
            else:
                tests[(p, a)] = paired_t_test(reference, cells[(p, a)], alpha)[0]
        ranked = [a for a in present if cells[(p, a)].finite > 0]
        if ranked:
            def key(a):
                c = cells[(p, a)]
                return (-(c.finite / c.count), c.mean)
            top = min(key(a) for a in ranked)
            best[p] = {a for a in ranked if key(a) == top}
    return PaperTable(list(problems), list(algorithms), cells, tests, best)


def format_number(value):
    """Compact numbers for tables: whole numbers from 1000 to 10^7 (the paper's fitness values),
    four significant digits otherwise."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "—"
    if math.isinf(value):
        return "∞" if value > 0 else "-∞"
    if value == 0:
        return "0"
    if 1000 <= abs(value) < 1e7:
        return f"{value:.0f}"
    return f"{value:.4g}"


def format_like(value, reference):
    """A spread in the style of its mean: whole numbers beside a whole-number mean (as the
    paper's "4683 | 104"), four significant digits otherwise."""
    if (isinstance(value, float) and math.isfinite(value) and math.isfinite(reference)
            and 1000 <= abs(reference) < 1e7):
        return f"{value:.0f}"
    return format_number(value)


def mean_text(cell):
    text = format_number(cell.mean)
    if not cell.all_finite:
        text += f" ({cell.finite}/{cell.count} finite)"
    return text
