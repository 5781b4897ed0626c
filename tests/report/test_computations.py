"""The numbers behind the report: reading a results directory, order statistics with infinite
values, step alignment of traces, the paper's table (mean, std, paired t-test, bold), errors."""
import math
import os
import tempfile
import unittest

import numpy as np

import fixtures
from starling_report import problem_kinds, series, statistics
from starling_report.results import ProblemInfo, ReportError, format_ranges, load_results


class Series(unittest.TestCase):
    def test_step_values_hold_the_last_record_and_are_nan_before_the_first(self):
        out = series.step_values([2, 4, 6], [10, 7, 5], np.array([0, 2, 3, 4, 9]))
        self.assertTrue(math.isnan(out[0]))
        self.assertEqual(list(out[1:]), [10, 10, 7, 5])

    def test_quantiles_with_infinite_and_missing_values(self):
        samples = np.array([[1.0, 1.0, np.nan],
                            [2.0, np.inf, np.nan],
                            [3.0, np.inf, 4.0],
                            [np.inf, np.nan, np.nan]])
        q25, q50, q75 = series.quantiles(samples, (0.25, 0.5, 0.75))
        # column 0: 1, 2, 3, inf -> median 2.5, q25 at 0.75 -> 1.75, q75 at 2.25 touches inf
        self.assertAlmostEqual(q25[0], 1.75)
        self.assertAlmostEqual(q50[0], 2.5)
        self.assertEqual(q75[0], math.inf)
        # column 1: 1, inf, inf (NaN left out) -> median inf
        self.assertEqual(q50[1], math.inf)
        self.assertAlmostEqual(q25[1], math.inf)
        # column 2: a single value
        self.assertEqual((q25[2], q50[2], q75[2]), (4.0, 4.0, 4.0))

    def test_median_band_of_runs_of_different_lengths(self):
        from starling_report.results import Trace
        a = Trace(np.array([0., 1, 2]), np.array([10., 20, 30]), np.array([9., 5, 1]))
        b = Trace(np.array([0., 1, 2, 3]), np.array([10., 20, 30, 40]), np.array([7., 7, 3, 2]))
        grid, q25, q50, q75 = series.median_band([a, b], "iteration")
        self.assertEqual(list(grid), [0, 1, 2, 3])
        self.assertEqual(list(q50), [8, 6, 2, 1.5])  # a keeps 1 after its end


class PaperTable(unittest.TestCase):
    def test_paired_t_test_against_a_hand_computed_case(self):
        # d = a - b = [-1, -1, -1, -2]: mean -1.25, sd 0.5, t = -5 with 3 degrees of freedom,
        # two-sided p = 0.01539.
        ref = statistics.summarise({0: 1.0, 1: 2.0, 2: 3.0, 3: 4.0})
        other = statistics.summarise({0: 2.0, 1: 3.0, 2: 4.0, 3: 6.0})
        label, p = statistics.paired_t_test(ref, other)
        self.assertEqual(label, "D+")
        self.assertAlmostEqual(p, 0.01539, places=4)
        self.assertEqual(statistics.paired_t_test(other, ref)[0], "D-")

    def test_insignificant_and_degenerate_cases(self):
        a = statistics.summarise({0: 1.0, 1: 5.0, 2: 2.0, 3: 4.0})
        b = statistics.summarise({0: 2.0, 1: 3.0, 2: 3.0, 3: 3.0})
        self.assertEqual(statistics.paired_t_test(a, b)[0], "N")
        self.assertEqual(statistics.paired_t_test(a, a)[0], "N")
        shifted = statistics.summarise({k: v + 1 for k, v in a.values.items()})
        self.assertEqual(statistics.paired_t_test(a, shifted)[0], "D+")
        single = statistics.summarise({0: 1.0})
        self.assertEqual(statistics.paired_t_test(single, single)[0], "NA")

    def test_pairs_with_an_infinite_side_are_left_out(self):
        a = statistics.summarise({0: 1.0, 1: 2.0, 2: math.inf, 3: 4.0})
        b = statistics.summarise({0: 2.0, 1: 3.0, 2: 1.0, 3: 5.5})
        self.assertEqual(a.finite, 3)
        self.assertAlmostEqual(a.mean, 7 / 3)
        self.assertAlmostEqual(a.std, float(np.std([1, 2, 4], ddof=1)))
        label, p = statistics.paired_t_test(a, b)
        self.assertEqual(label, "D+")  # pairs (1,2), (2,3), (4,5.5)

    def test_table_rows_bold_and_reference(self):
        values = {("p", "ref"): {0: 10.0, 1: 11.0, 2: 12.0},
                  ("p", "worse"): {0: 20.0, 1: 22.0, 2: 23.0},
                  ("p", "lucky"): {0: 1.0, 1: math.inf, 2: 1.0}}
        table = statistics.paper_table(["p"], ["ref", "worse", "lucky"],
                                       lambda p, a: values[(p, a)])
        self.assertEqual(table.tests[("p", "ref")], "NA")
        self.assertEqual(table.tests[("p", "worse")], "D+")
        # "lucky" has the lowest finite mean but an infinite run: not the best mean.
        self.assertEqual(table.best["p"], {"ref"})
        self.assertEqual(statistics.mean_text(table.cells[("p", "lucky")]), "1 (2/3 finite)")

    def test_number_format_follows_the_paper(self):
        self.assertEqual(statistics.format_number(4683.4), "4683")
        self.assertEqual(statistics.format_like(104.2, 4683.4), "104")
        self.assertEqual(statistics.format_number(0.0012346), "0.001235")
        self.assertEqual(statistics.format_number(math.inf), "∞")
        self.assertEqual(statistics.format_number(math.nan), "—")


class Errors(unittest.TestCase):
    def run_with(self, best, terms):
        from starling_report.results import RunResult
        return RunResult(0, 0, "p", "a", 0, 1, best, True, terms, {}, None, 0, 0, "", 0)

    def test_known_optimum_from_metadata_or_error_term(self):
        info = ProblemInfo("p", "f", {}, {"known_optimum": {"value": -450.0}}, None)
        self.assertEqual(problem_kinds.known_optimum(info, [])[0], -450.0)
        plain = ProblemInfo("p", "f", {}, {}, None)
        runs = [self.run_with(100.5, {"error": 0.5}), self.run_with(101.0, {"error": 1.0})]
        self.assertEqual(problem_kinds.known_optimum(plain, runs), (100.0, "terms.error"))
        self.assertEqual(problem_kinds.known_optimum(plain, [self.run_with(3.0, {})])[0], None)
        inconsistent = [self.run_with(100.5, {"error": 0.5}), self.run_with(7.0, {"error": 1.0})]
        self.assertIsNone(problem_kinds.known_optimum(plain, inconsistent)[0])

    def test_errors_below_the_floor_count_as_zero(self):
        self.assertEqual(problem_kinds.final_error(self.run_with(1e-9, {}), 0.0), 0.0)
        self.assertEqual(problem_kinds.final_error(self.run_with(2.5, {}), 0.5), 2.0)
        self.assertEqual(problem_kinds.final_error(self.run_with(math.inf, {}), 0.0), math.inf)


class Layout(unittest.TestCase):
    def test_a_single_panel_still_fills_a_page_width(self):
        import matplotlib.pyplot as plt
        from starling_report.layout import panel_grid
        figure, axes = panel_grid(1, panel_width=4.6, panel_height=3.4)
        self.assertGreaterEqual(figure.get_size_inches()[0] * 150, 900)
        plt.close(figure)
        figure, axes = panel_grid(5, panel_width=4.6, panel_height=3.4)
        self.assertEqual(len(axes), 6)  # 3 rows of 2; the caller hides the sixth
        self.assertAlmostEqual(figure.get_size_inches()[1], 3 * 3.4)
        plt.close(figure)


class Loading(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="starling-report-load-")
        self.dir = os.path.join(self.tmp.name, "r")

    def tearDown(self):
        self.tmp.cleanup()

    def test_complete_experiment(self):
        fixtures.write_experiment(self.dir, "uav", runs=3)
        results = load_results(self.dir)
        self.assertFalse(results.partial)
        self.assertEqual(len(results.runs), 18)
        self.assertEqual(results.problems, ["hills-1", "hills-2"])
        self.assertEqual(results.algorithms, ["spso", "pso", "qpso"])
        infinite = [r for r in results.runs if not r.finite]
        self.assertEqual(len(infinite), 1)  # null best_fitness read as inf
        self.assertEqual(infinite[0].best_fitness, math.inf)
        self.assertTrue(np.all(np.isinf(infinite[0].trace.best)))
        path = results.runs[0].path()
        self.assertEqual(len(path["x"]), 12)

    def test_partial_experiment_lists_missing_cells(self):
        fixtures.write_experiment(self.dir, "benchmark", runs=3, finished_runs=4,
                                  torn_last_line=True)
        results = load_results(self.dir)
        self.assertTrue(results.partial)
        self.assertEqual(len(results.runs), 4)
        self.assertEqual(sum(len(m.runs) for m in results.missing), 12 - 4)
        self.assertEqual(results.missing[0].describe(), "problem sphere-5, algorithm pso: runs 1-2")
        self.assertTrue(any("incomplete" in w for w in results.warnings))

    def test_duplicate_run_is_damage(self):
        fixtures.write_experiment(self.dir, "benchmark", runs=2)
        path = os.path.join(self.dir, "runs.jsonl")
        with open(path) as f:
            first = f.readline()
        with open(path, "a") as f:
            f.write(first.replace('"best_fitness": ', '"best_fitness": 1e9 + 0 * '))
        # That line is no longer JSON; as the last line it is torn (docs/results-format.md).
        results = load_results(self.dir)
        self.assertEqual(len(results.runs), 8)
        self.assertTrue(any("the last line is incomplete" in w for w in results.warnings))
        with open(path) as f:
            lines = f.readlines()
        lines[-1] = first
        with open(path, "w") as f:
            f.writelines(lines)
        with self.assertRaises(ReportError) as raised:  # the same run twice: which is right?
            load_results(self.dir)
        self.assertIn("first on line 1", str(raised.exception))

    def test_ranges(self):
        self.assertEqual(format_ranges([0, 1, 2, 5, 7, 8]), "runs 0-2, 5, 7-8")
        self.assertEqual(format_ranges([3]), "run 3")


if __name__ == "__main__":
    unittest.main()
