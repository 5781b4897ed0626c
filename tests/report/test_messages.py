"""What the user is told: an empty directory, a directory that is not an experiment, a partial
(killed or still running) experiment, malformed files, a missing Python dependency; and the
choice between `starling stats` and the report's own tables."""
import json
import os
import stat
import tempfile
import textwrap
import unittest

import fixtures
from report_checks import PYTHON, REPORT_TOOL, run_report


class Messages(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="starling-report-messages-")
        self.dir = os.path.join(self.tmp.name, "results")

    def tearDown(self):
        self.tmp.cleanup()

    def assert_fails_with(self, done, *phrases):
        self.assertEqual(done.returncode, 1, done.stderr)
        self.assertEqual(done.stdout, "")
        for phrase in phrases:
            self.assertIn(phrase, done.stderr)
        self.assertNotIn("Traceback", done.stderr)

    def test_empty_directory(self):
        os.makedirs(self.dir)
        done = run_report(self.dir)
        self.assert_fails_with(done, f"{self.dir} is empty", "starling run")
        self.assertEqual(os.listdir(self.dir), [], "nothing may be written for an empty directory")

    def test_missing_directory(self):
        self.assert_fails_with(run_report(self.dir), f"{self.dir}: no such directory")

    def test_not_an_experiment(self):
        os.makedirs(self.dir)
        with open(os.path.join(self.dir, "notes.txt"), "w") as f:
            f.write("hello\n")
        done = run_report(self.dir)
        self.assert_fails_with(done, "is not a starling results directory", "no manifest.json",
                               "notes.txt")

    def test_parent_of_an_experiment_is_pointed_at_it(self):
        fixtures.write_experiment(os.path.join(self.dir, "quick"), "benchmark", runs=2)
        done = run_report(self.dir)
        self.assert_fails_with(done, "no manifest.json", os.path.join(self.dir, "quick"))

    def test_manifest_that_is_not_json(self):
        os.makedirs(self.dir)
        with open(os.path.join(self.dir, "manifest.json"), "w") as f:
            f.write("{not json")
        self.assert_fails_with(run_report(self.dir), "manifest.json: not valid JSON", "line 1")

    def test_manifest_of_another_format(self):
        fixtures.write_experiment(self.dir, "benchmark", runs=2)
        path = os.path.join(self.dir, "manifest.json")
        with open(path) as f:
            manifest = json.load(f)
        manifest["format"] = 7
        del manifest["experiment"]["problems"]
        with open(path, "w") as f:
            json.dump(manifest, f)
        self.assert_fails_with(run_report(self.dir), "format 7 is not supported")
        manifest["format"] = 1
        with open(path, "w") as f:
            json.dump(manifest, f)
        self.assert_fails_with(run_report(self.dir), "missing key 'problems'")

    def test_no_run_finished_yet(self):
        fixtures.write_experiment(self.dir, "benchmark", runs=2, finished_runs=0)
        done = run_report(self.dir)
        self.assert_fails_with(done, "no run has finished yet (0 of 8)", "still running")

    def test_partial_experiment_reports_what_is_finished_and_says_what_is_missing(self):
        fixtures.write_experiment(self.dir, "uav", runs=4, finished_runs=9, torn_last_line=True)
        done = run_report(self.dir)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertIn("partial experiment: 9 of 24 runs finished", done.stderr)
        self.assertIn("no finish time", done.stderr)
        self.assertIn("the last line is incomplete", done.stderr)
        # Runs are problem-major: the first 9 are hills-1's spso (0-3), pso (0-3) and qpso 0.
        self.assertIn("missing: problem hills-1, algorithm qpso: runs 1-3", done.stderr)
        self.assertIn("missing: problem hills-2, algorithm spso: runs 0-3", done.stderr)
        with open(os.path.join(self.dir, "report", "README.md"), encoding="utf-8") as f:
            markdown = f.read()
        self.assertIn("partial experiment: 9 of 24 runs finished", markdown)
        self.assertIn("problem hills-1, algorithm qpso: runs 1-3", markdown)
        self.assertIn("| hills-1 | qpso | 1/4 |", markdown)
        self.assertIn("| hills-2 | spso | 0/4 |", markdown)
        with open(os.path.join(self.dir, "report", "figures.json")) as f:
            stems = {figure["stem"] for figure in json.load(f)}
        self.assertIn("topview-hills-1", stems)
        self.assertNotIn("topview-hills-2", stems)  # no run of it has finished

    def test_invalid_line_in_the_middle_names_file_and_line(self):
        fixtures.write_experiment(self.dir, "benchmark", runs=2)
        path = os.path.join(self.dir, "runs.jsonl")
        with open(path) as f:
            lines = f.readlines()
        lines[2] = lines[2][:40] + "\n"
        with open(path, "w") as f:
            f.writelines(lines)
        self.assert_fails_with(run_report(self.dir),
                               f"{path} line 3: not a run record (not valid JSON", "damaged")

    def test_wrong_type_names_the_key(self):
        fixtures.write_experiment(self.dir, "benchmark", runs=2)
        path = os.path.join(self.dir, "runs.jsonl")
        with open(path) as f:
            lines = f.readlines()
        record = json.loads(lines[1])
        record["best_fitness"] = "low"
        lines[1] = json.dumps(record) + "\n"
        with open(path, "w") as f:
            f.writelines(lines)
        self.assert_fails_with(run_report(self.dir), "line 2: not a run record", "'best_fitness'")

    def test_bad_or_missing_problem_file_is_named_and_the_rest_reported(self):
        fixtures.write_experiment(self.dir, "uav", runs=2)
        os.remove(os.path.join(self.dir, "problems", "hills-1.json"))
        path = os.path.join(self.dir, "problems", "hills-2.json")
        with open(path) as f:
            problem = json.load(f)
        problem["metadata"]["terrain"]["height"].pop()
        with open(path, "w") as f:
            json.dump(problem, f)
        done = run_report(self.dir)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertIn("problems/hills-1.json is missing", done.stderr)
        self.assertIn(f"{path}: metadata.terrain.height must have one row per terrain.y value",
                      done.stderr)
        with open(os.path.join(self.dir, "report", "figures.json")) as f:
            stems = {figure["stem"] for figure in json.load(f)}
        self.assertEqual(stems, {"convergence-iterations", "convergence-evaluations",
                                 "boxplot-fitness"})
        with open(os.path.join(self.dir, "report", "README.md"), encoding="utf-8") as f:
            self.assertIn("metadata.terrain.height must have one row", f.read())

    def test_missing_matplotlib_names_the_debian_package(self):
        fixtures.write_experiment(self.dir, "benchmark", runs=2)
        import subprocess
        blocker = textwrap.dedent(f"""
            import runpy, sys
            sys.modules["matplotlib"] = None  # import matplotlib now fails
            sys.argv = ["report", {self.dir!r}]
            runpy.run_path({REPORT_TOOL!r}, run_name="__main__")
        """)
        done = subprocess.run([PYTHON, "-B", "-c", blocker], capture_output=True, text=True)
        self.assertEqual(done.returncode, 3)
        self.assertIn("matplotlib not found", done.stderr)
        self.assertIn("apt-get install python3-matplotlib", done.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "report")))


class StatisticsSource(unittest.TestCase):
    """`starling stats --format markdown` is used when it works; otherwise the report's tables."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="starling-report-stats-")
        self.dir = os.path.join(self.tmp.name, "results")
        fixtures.write_experiment(self.dir, "benchmark", runs=2)

    def tearDown(self):
        self.tmp.cleanup()

    def fake_starling(self, body):
        path = os.path.join(self.tmp.name, "starling")
        with open(path, "w") as f:
            f.write(f"#!{PYTHON}\nimport sys\n" + textwrap.dedent(body))
        os.chmod(path, os.stat(path).st_mode | stat.S_IXUSR)
        return path

    def read(self, name):
        with open(os.path.join(self.dir, "report", name), encoding="utf-8") as f:
            return f.read()

    def test_uses_starling_stats_when_it_works(self):
        fake = self.fake_starling("""
            assert sys.argv[1:] == ["stats", sys.argv[2], "--format", "markdown"], sys.argv
            print("## Fitness")
            print("| Problem | de Mean |")
            print("|---|---:|")
            print("| sphere-5 | **0.125** |")
        """)
        done = run_report(self.dir, env={"STARLING_EXECUTABLE": fake})
        self.assertEqual(done.returncode, 0, done.stderr)
        markdown = self.read("README.md")
        self.assertIn("| sphere-5 | **0.125** |", markdown)
        self.assertIn("\n### Fitness\n", markdown)  # nested under the report's own headings
        self.assertIn("Computed by `starling stats", markdown)
        self.assertNotIn("### Best fitness", markdown)
        page = self.read("index.html")
        self.assertIn('<td class="num"><strong>0.125</strong></td>', page)
        self.assertIn("<h3>Fitness</h3>", page)

    def test_falls_back_when_starling_stats_fails(self):
        fake = self.fake_starling("""
            sys.stderr.write("starling stats: not built yet\\n")
            sys.exit(1)
        """)
        done = run_report(self.dir, env={"STARLING_EXECUTABLE": fake})
        self.assertEqual(done.returncode, 0, done.stderr)
        markdown = self.read("README.md")
        self.assertIn("### Best fitness", markdown)
        self.assertIn("`starling stats` failed (exit 1: starling stats: not built yet)", markdown)

    def test_stats_starling_insists(self):
        done = run_report(self.dir, "--stats", "starling")
        self.assertEqual(done.returncode, 1)
        self.assertIn("--stats starling: STARLING_EXECUTABLE is not set", done.stderr)


if __name__ == "__main__":
    unittest.main()
