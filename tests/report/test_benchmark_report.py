"""A report for a tiny benchmark-function experiment: convergence in error on a log axis and the
final-error table, for a problem whose optimum is in its metadata and one whose error is a cost
term; no terrain figures."""
import math
import os
import tempfile
import unittest

import fixtures
from report_checks import ReportAssertions, figures_of, run_report


class BenchmarkReport(ReportAssertions, unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="starling-report-benchmark-")
        cls.results = os.path.join(cls.tmp.name, "results")
        fixtures.write_experiment(cls.results, "benchmark", runs=4)
        cls.out = os.path.join(cls.tmp.name, "elsewhere")
        cls.done = run_report(cls.results, "--out", cls.out)
        with open(os.path.join(cls.out, "README.md"), encoding="utf-8") as f:
            cls.markdown = f.read()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_report_goes_where_out_says(self):
        self.assertEqual(self.done.returncode, 0, self.done.stderr)
        self.assertEqual(self.done.stdout.strip(), os.path.join(self.out, "index.html"))
        self.assertFalse(os.path.exists(os.path.join(self.results, "report")))

    def test_figures(self):
        figures = self.assert_figures_valid(self.out)
        stems = {f["stem"] for f in figures}
        self.assertEqual(stems, {"convergence-iterations", "convergence-evaluations",
                                 "error-convergence-evaluations", "boxplot-fitness",
                                 "boxplot-error"})
        self.assert_pages_link_only_existing_files(self.out)
        error_caption = next(f["caption"] for f in figures
                             if f["stem"] == "error-convergence-evaluations")
        self.assertIn("log scale", error_caption)

    def test_final_error_table_uses_the_known_optimum_and_the_error_term(self):
        lines = self.markdown.splitlines()
        start = lines.index("### Final error")
        rows = {}
        for line in lines[start:]:
            if line.startswith("| sphere-5 |") or line.startswith("| shifted-5 |"):
                cells = [c.strip().strip("*") for c in line.strip("|").split("|")]
                rows[cells[0]] = cells
            if line.startswith("### Runs"):
                break
        self.assertEqual(set(rows), {"sphere-5", "shifted-5"})
        # Recompute the mean error of the first algorithm (de) from runs.jsonl: sphere's f* = 0
        # (metadata), shifted's error is the term; errors below 1e-8 count as 0.
        import json
        errors = {"sphere-5": [], "shifted-5": []}
        with open(os.path.join(self.results, "runs.jsonl"), encoding="utf-8") as f:
            for line in f:
                r = json.loads(line)
                if r["algorithm"] != "de":
                    continue
                e = r["terms"]["error"] if r["terms"] else r["best_fitness"] - 0.0
                errors[r["problem"]].append(0.0 if e < 1e-8 else e)
        for problem, values in errors.items():
            self.assertTrue(math.isclose(float(rows[problem][1]), sum(values) / len(values),
                                         rel_tol=1e-3), (problem, rows[problem][1], values))
        self.assertIn("f\\* = 0", self.markdown)  # sphere's optimum, in the problems table
        self.assertIn("f\\* = 100", self.markdown)  # shifted's, derived from terms.error

    def test_no_terrain_figures(self):
        self.assertFalse(any(f["section"] == "paths" for f in figures_of(self.out)))


del ReportAssertions

if __name__ == "__main__":
    unittest.main()
