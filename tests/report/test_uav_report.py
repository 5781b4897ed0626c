"""A report for a tiny UAV-path experiment (safe mode in metres, and the paper's reference mode
in DEM pixels): every figure exists, is a valid non-blank PNG of the expected size with its PDF,
and the pages show the tables and link only to files that exist."""
import os
import re
import tempfile
import unittest

import fixtures
from report_checks import ReportAssertions, figures_of, png_size, run_report

DPI = 150


class UavReport(ReportAssertions, unittest.TestCase):
    kind = "uav"

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix=f"starling-report-{cls.kind}-")
        cls.results = os.path.join(cls.tmp.name, "results")
        fixtures.write_experiment(cls.results, cls.kind, runs=4)
        cls.done = run_report(cls.results)
        cls.report = os.path.join(cls.results, "report")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_exits_zero_and_prints_the_page(self):
        self.assertEqual(self.done.returncode, 0, self.done.stderr)
        self.assertEqual(self.done.stdout.strip(), os.path.join(self.report, "index.html"))

    def test_every_figure_is_a_valid_png_and_pdf(self):
        figures = self.assert_figures_valid(self.report)
        stems = {f["stem"] for f in figures}
        expected = {"convergence-iterations", "convergence-evaluations", "boxplot-fitness"}
        for problem in ("hills-1", "hills-2"):
            expected |= {f"topview-{problem}", f"view3d-{problem}", f"side-{problem}"}
        self.assertEqual(stems, expected)

    def test_figures_are_150_dpi(self):
        # The top view is 7.2 inches wide, the side view 7.6 x 3.9 inches.
        width, _ = png_size(os.path.join(self.report, "figures", "topview-hills-1.png"))
        self.assertEqual(width, round(7.2 * DPI))
        self.assertEqual(png_size(os.path.join(self.report, "figures", "side-hills-1.png")),
                         (round(7.6 * DPI), round(3.9 * DPI)))

    def test_pages_link_only_to_existing_files(self):
        self.assert_pages_link_only_existing_files(self.report)

    def test_pages_hold_the_paper_table_with_the_best_mean_in_bold(self):
        with open(os.path.join(self.report, "README.md"), encoding="utf-8") as f:
            markdown = f.read()
        header = next(line for line in markdown.splitlines() if line.startswith("| Problem | spso"))
        self.assertEqual(header.count("t-test"), 3)
        # The fixture's spso is clearly the best: bold mean, and the others D+ against it.
        for problem in ("hills-1", "hills-2"):
            row = next(line for line in markdown.splitlines()
                       if line.startswith(f"| {problem} |") and "NA" in line)
            cells = [c.strip() for c in row.strip("|").split("|")]
            self.assertRegex(cells[1], r"^\*\*\d+\*\*$")
            self.assertEqual(cells[3], "NA")
            self.assertEqual(cells[6], "D+")
        with open(os.path.join(self.report, "index.html"), encoding="utf-8") as f:
            page = f.read()
        self.assertIn('<th colspan="3">spso</th>', page)
        self.assertRegex(page, r'<td class="num"><strong>\d+</strong></td>')

    def test_a_run_without_a_feasible_solution_is_listed_not_plotted(self):
        with open(os.path.join(self.report, "README.md"), encoding="utf-8") as f:
            markdown = f.read()
        self.assertIn("1 run without a feasible solution", markdown)
        self.assertRegex(markdown, r"\| hills-2 \| qpso \| 3 \| \d+ \| ∞ \(none finite\) \|")
        self.assertIn("(3/4 finite)", markdown)

    def test_every_figure_has_a_caption_on_both_pages(self):
        with open(os.path.join(self.report, "index.html"), encoding="utf-8") as f:
            page = f.read()
        with open(os.path.join(self.report, "README.md"), encoding="utf-8") as f:
            markdown = f.read()
        figures = figures_of(self.report)
        self.assertEqual(len(re.findall(r"<figcaption>", page)), len(figures))
        self.assertEqual(len(re.findall(r"^\*Figure \d+\. ", markdown, re.M)), len(figures))

    def test_axes_name_the_units(self):
        captions = " ".join(f["caption"] for f in figures_of(self.report))
        if self.kind == "reference":
            self.assertIn("x and y are DEM pixels", captions)
        else:
            self.assertNotIn("DEM pixels", captions)


class ReferenceModeReport(UavReport):
    kind = "reference"


del ReportAssertions  # not a test case of its own

if __name__ == "__main__":
    unittest.main()
