"""`starling report` (apps/starling/command_report.cpp): finds tools/report, runs it with
/usr/bin/python3, passes the arguments through and returns its exit status; clear messages when
the generator or Python is missing. Needs the built executable: ctest passes its path in
STARLING_EXECUTABLE_UNDER_TEST."""
import os
import subprocess
import tempfile
import unittest

import fixtures
from report_checks import REPORT_TOOL

EXECUTABLE = os.environ.get("STARLING_EXECUTABLE_UNDER_TEST", "")


@unittest.skipUnless(EXECUTABLE, "STARLING_EXECUTABLE_UNDER_TEST is not set (run through ctest)")
class StarlingReportCommand(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="starling-report-command-")

    def tearDown(self):
        self.tmp.cleanup()

    def starling(self, *args, **env):
        environment = {k: v for k, v in os.environ.items()
                       if k not in ("STARLING_REPORT_DIR", "STARLING_PYTHON", "STARLING_EXECUTABLE")}
        environment.update(env)
        return subprocess.run([EXECUTABLE, "report", *args], capture_output=True, text=True,
                              env=environment, timeout=600)

    def test_writes_the_report_and_prints_its_page(self):
        results = os.path.join(self.tmp.name, "results")
        fixtures.write_experiment(results, "benchmark", runs=2)
        done = self.starling(results, "--out", os.path.join(self.tmp.name, "out"), "-q")
        self.assertEqual(done.returncode, 0, done.stderr)
        index = os.path.join(self.tmp.name, "out", "index.html")
        self.assertEqual(done.stdout.strip(), index)
        self.assertTrue(os.path.isfile(index))
        with open(os.path.join(self.tmp.name, "out", "README.md"), encoding="utf-8") as f:
            markdown = f.read()
        # The executable tells the report where it is, so that `starling stats` is tried.
        self.assertNotIn("STARLING_EXECUTABLE is not set", markdown)
        self.assertRegex(markdown, r"Computed by (`starling stats|the report)")

    def test_passes_the_exit_status_through(self):
        empty = os.path.join(self.tmp.name, "empty")
        os.makedirs(empty)
        done = self.starling(empty)
        self.assertEqual(done.returncode, 1)
        self.assertIn(f"{empty} is empty", done.stderr)
        self.assertEqual(self.starling().returncode, 2)  # no DIR: a usage error
        usage = self.starling("--help")
        self.assertEqual(usage.returncode, 0)
        self.assertIn("usage: starling report", usage.stdout)

    def test_explicit_report_dir(self):
        empty = os.path.join(self.tmp.name, "empty")
        os.makedirs(empty)
        done = self.starling(empty, STARLING_REPORT_DIR=REPORT_TOOL)
        self.assertIn("is empty", done.stderr)  # the generator ran
        wrong = self.starling(empty, STARLING_REPORT_DIR=self.tmp.name)
        self.assertEqual(wrong.returncode, 1)
        self.assertIn(f"STARLING_REPORT_DIR={self.tmp.name} does not hold the report generator",
                      wrong.stderr)

    def test_missing_python_is_named(self):
        done = self.starling(self.tmp.name, STARLING_PYTHON="/nonexistent/python3")
        self.assertEqual(done.returncode, 1)
        self.assertIn("/nonexistent/python3 not found", done.stderr)
        self.assertIn("python3-matplotlib", done.stderr)


if __name__ == "__main__":
    unittest.main()
