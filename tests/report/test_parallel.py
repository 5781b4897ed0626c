"""Figures drawn in worker processes (--jobs N): the report is the same for every N (file set,
figures.json, README.md, index.html, the pictures and what is printed), a bad --jobs is refused
naming it, a failure in a worker is reported as in a single process, and the job runner keeps
the jobs' order for values, warnings and errors."""
import contextlib
import io
import os
import re
import tempfile
import time
import unittest
import warnings

import fixtures
from report_checks import run_report

import matplotlib

matplotlib.use("Agg")
import matplotlib.image  # noqa: E402
import numpy as np  # noqa: E402

from starling_report import cli, parallel  # noqa: E402
from starling_report import report as report_module  # noqa: E402
from starling_report.results import load_results  # noqa: E402
from starling_report.style import apply_style  # noqa: E402

WRITTEN_ON = re.compile(r"on \d{4}-\d{2}-\d{2} \d{2}:\d{2} UTC")


def files_under(directory):
    return sorted(os.path.relpath(os.path.join(root, name), directory)
                  for root, _, names in os.walk(directory) for name in names)


def text_of(path, out_dir):
    with open(path, encoding="utf-8") as f:
        return WRITTEN_ON.sub("on <time>", f.read()).replace(out_dir, "<out>")


class SameReportForEveryJobCount(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="starling-report-jobs-")
        cls.results = os.path.join(cls.tmp.name, "results")
        fixtures.write_experiment(cls.results, "uav", runs=3)
        cls.out = {}
        cls.done = {}
        for jobs in (1, 2, 3):
            out = os.path.join(cls.tmp.name, f"jobs-{jobs}")
            cls.out[jobs] = out
            cls.done[jobs] = run_report(cls.results, "--out", out, "--jobs", str(jobs))

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_every_job_count_writes_the_report(self):
        for jobs, done in self.done.items():
            self.assertEqual(done.returncode, 0, f"--jobs {jobs}: {done.stderr}")
            self.assertEqual(done.stdout.strip(), os.path.join(self.out[jobs], "index.html"))

    def test_same_files_and_pages(self):
        reference = self.out[1]
        self.assertIn(os.path.join("figures", "view3d-hills-2.pdf"), files_under(reference))
        for jobs in (2, 3):
            out = self.out[jobs]
            self.assertEqual(files_under(out), files_under(reference), f"--jobs {jobs}")
            for page in ("figures.json", "README.md", "index.html"):
                self.assertEqual(text_of(os.path.join(out, page), out),
                                 text_of(os.path.join(reference, page), reference),
                                 f"{page} of --jobs {jobs} differs from --jobs 1")

    def test_same_messages_in_the_same_order(self):
        reference = self.done[1].stderr.replace(self.out[1], "<out>")
        self.assertIn("wrote <out>/figures/convergence-iterations.png (+ PDF)", reference)
        self.assertIn("wrote <out>/interactive-hills-2.html", reference)
        for jobs in (2, 3):
            self.assertEqual(self.done[jobs].stderr.replace(self.out[jobs], "<out>"), reference)

    def test_same_pictures(self):
        for name in files_under(os.path.join(self.out[1], "figures")):
            if not name.endswith(".png"):
                continue
            one = matplotlib.image.imread(os.path.join(self.out[1], "figures", name))
            two = matplotlib.image.imread(os.path.join(self.out[2], "figures", name))
            self.assertTrue(np.array_equal(one, two), f"{name} differs between --jobs 1 and 2")


class JobsOption(unittest.TestCase):
    def test_bad_values_are_refused_naming_the_option(self):
        with tempfile.TemporaryDirectory(prefix="starling-report-badjobs-") as tmp:
            results = os.path.join(tmp, "results")
            fixtures.write_experiment(results, "benchmark", runs=2)
            before = files_under(results)
            for value in ("0", "-1", "-3", "two", "1.5", ""):
                done = run_report(results, f"--jobs={value}")
                self.assertEqual(done.returncode, 2, f"--jobs={value!r}: {done.stderr}")
                self.assertIn("--jobs", done.stderr)
                self.assertIn("must be a whole number of processes, 1 or more", done.stderr)
                self.assertIn(repr(value), done.stderr)
                self.assertNotIn("Traceback", done.stderr)
            self.assertEqual(files_under(results), before, "a refused command wrote something")

    def test_help_documents_the_option(self):
        done = run_report("--help")
        self.assertEqual(done.returncode, 0)
        text = " ".join(done.stdout.split())
        self.assertIn("--jobs N", text)
        self.assertIn("one per usable core", text)


def failing_side_view(*args):
    raise RuntimeError(f"side view failed on purpose in process {os.getpid()}")


class FailureInAWorker(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="starling-report-failing-")
        self.results = os.path.join(self.tmp.name, "results")
        fixtures.write_experiment(self.results, "uav", runs=2)
        apply_style()

    def tearDown(self):
        self.tmp.cleanup()

    def run_main(self, *args, debug=False):
        stderr = io.StringIO()
        saved = os.environ.pop("STARLING_REPORT_DEBUG", None)
        if debug:
            os.environ["STARLING_REPORT_DEBUG"] = "1"
        try:
            with contextlib.redirect_stderr(stderr), contextlib.redirect_stdout(io.StringIO()):
                status = cli.main([self.results, "--quiet", *args])
        finally:
            os.environ.pop("STARLING_REPORT_DEBUG", None)
            if saved is not None:
                os.environ["STARLING_REPORT_DEBUG"] = saved
        return status, stderr.getvalue()

    def test_an_exception_in_a_worker_is_reported_as_in_one_process(self):
        original = report_module.side_view_figure
        report_module.side_view_figure = failing_side_view
        try:
            status, message = self.run_main("--jobs", "2",
                                            "--out", os.path.join(self.tmp.name, "a"))
            status_1, message_1 = self.run_main("--jobs", "1",
                                                "--out", os.path.join(self.tmp.name, "b"))
            status_debug, message_debug = self.run_main(
                "--jobs", "2", "--out", os.path.join(self.tmp.name, "c"), debug=True)
        finally:
            report_module.side_view_figure = original
        self.assertEqual(status, 1, message)
        self.assertIn("internal error while writing the report: RuntimeError: side view failed "
                      "on purpose in process ", message)
        self.assertIn("set STARLING_REPORT_DEBUG=1 for the traceback", message)
        worker = int(re.search(r"in process (\d+)", message).group(1))
        self.assertNotEqual(worker, os.getpid(), "with --jobs 2 the figure is drawn in a worker")
        # --jobs 1 draws here and says the same.
        self.assertEqual(status_1, 1)
        self.assertEqual(re.sub(r"process \d+", "process N", message_1),
                         re.sub(r"process \d+", "process N", message))
        # The traceback on request includes the worker's, down to the failing function.
        self.assertEqual(status_debug, 1)
        self.assertIn("failing_side_view", message_debug)
        self.assertIn("Traceback", message_debug)

    def test_a_file_that_cannot_be_written_in_a_worker(self):
        # figures/ is a file: the workers cannot create the folder for their PNGs.
        messages = {}
        for jobs in ("1", "2"):
            out = os.path.join(self.tmp.name, f"out-{jobs}")
            os.makedirs(out)
            with open(os.path.join(out, "figures"), "w") as f:
                f.write("not a folder\n")
            done = run_report(self.results, "--out", out, "--jobs", jobs, "--quiet")
            self.assertEqual(done.returncode, 1, done.stderr)
            self.assertIn(f"cannot write the report into {out}: ", done.stderr)
            self.assertIn("figures", done.stderr)
            self.assertNotIn("Traceback", done.stderr)
            messages[jobs] = done.stderr.replace(out, "<out>")
        self.assertEqual(messages["2"], messages["1"])

    def test_spawned_workers_draw_the_same_report(self):
        # The jobs pickle: the platforms without fork spawn their workers.
        results = load_results(self.results)
        forked, spawned = (os.path.join(self.tmp.name, k) for k in ("fork", "spawn"))
        report_module.build_report(results, forked, "python", jobs=2, start_method="fork")
        report_module.build_report(results, spawned, "python", jobs=2, start_method="spawn")
        self.assertEqual(files_under(spawned), files_under(forked))
        for page in ("figures.json", "README.md"):
            self.assertEqual(text_of(os.path.join(spawned, page), spawned),
                             text_of(os.path.join(forked, page), forked))


# ---- the job runner -------------------------------------------------------------------------
def slow_square(value, seconds):
    time.sleep(seconds)
    return value * value


def warn_and_return(text):
    warnings.warn(text, UserWarning)
    return text


def fail(text, seconds=0.0):
    time.sleep(seconds)
    raise ValueError(text)


class TwoPartError(Exception):
    """Pickles, but does not unpickle (its __init__ wants two arguments, args holds one)."""

    def __init__(self, first, second):
        super().__init__(f"{first} and {second}")


def fail_unpicklably():
    raise TwoPartError("this", "that")


def shared_length(values):
    return len(values)


class JobRunner(unittest.TestCase):
    def test_values_and_follow_ups_come_in_job_order(self):
        # The first job takes longest: with 3 workers the others finish before it.
        jobs = [parallel.Job(slow_square, (k, 0.4 if k == 0 else 0.0)) for k in range(6)]
        # Costs that have the workers start them last to first.
        costed = [parallel.Job(slow_square, (k, 0.0), cost=k) for k in range(6)]
        for workers, jobs in ((1, jobs), (3, jobs), (3, costed)):
            seen = []
            values = parallel.run_jobs(jobs, workers,
                                       on_done=lambda index, value: seen.append((index, value)))
            self.assertEqual(values, [k * k for k in range(6)])
            self.assertEqual(seen, [(k, k * k) for k in range(6)])

    def test_warnings_are_replayed_in_job_order(self):
        jobs = [parallel.Job(warn_and_return, (f"warning {k}",)) for k in range(4)]
        for workers in (1, 2):
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                parallel.run_jobs(jobs, workers)
            self.assertEqual([str(w.message) for w in caught],
                             [f"warning {k}" for k in range(4)], f"{workers} workers")
            self.assertTrue(all(w.category is UserWarning for w in caught))
            self.assertTrue(all(w.filename == __file__ for w in caught))

    def test_the_first_failing_job_in_order_is_raised(self):
        # Job 1 fails late, job 3 early: job 1's error is the one reported, as in one process.
        jobs = [parallel.Job(slow_square, (2, 0.0)), parallel.Job(fail, ("first", 0.4)),
                parallel.Job(slow_square, (3, 0.0)), parallel.Job(fail, ("second", 0.0))]
        for workers in (1, 2):
            seen = []
            with self.assertRaises(ValueError) as raised:
                parallel.run_jobs(jobs, workers, on_done=lambda index, value: seen.append(index))
            self.assertEqual(str(raised.exception), "first")
            self.assertEqual(seen, [0])
            if workers > 1:
                self.assertIsInstance(raised.exception.__cause__, parallel.WorkerTraceback)
                self.assertIn("in fail", str(raised.exception.__cause__))

    def test_meanwhile_runs_here_and_is_replayed_after_the_jobs(self):
        jobs = [parallel.Job(warn_and_return, (f"job {k}",)) for k in range(3)]
        for workers in (1, 2):
            ran_in = []

            def meanwhile():
                ran_in.append(os.getpid())
                warnings.warn("meanwhile", UserWarning)
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                values = parallel.run_jobs(jobs, workers, meanwhile=meanwhile)
            self.assertEqual(values, ["job 0", "job 1", "job 2"])
            self.assertEqual(ran_in, [os.getpid()])
            self.assertEqual([str(w.message) for w in caught],
                             ["job 0", "job 1", "job 2", "meanwhile"], f"{workers} workers")

    def test_a_jobs_error_comes_before_meanwhiles(self):
        def meanwhile():
            raise KeyError("meanwhile")
        for workers in (1, 2):
            failing = [parallel.Job(fail, ("job",)), parallel.Job(slow_square, (1, 0.0))]
            with self.assertRaises(ValueError):
                parallel.run_jobs(failing, workers, meanwhile=meanwhile)
            with self.assertRaises(KeyError):
                parallel.run_jobs([parallel.Job(slow_square, (1, 0.0))] * 2, workers,
                                  meanwhile=meanwhile)

    def test_an_error_that_cannot_come_back_as_it_is_comes_back_named(self):
        jobs = [parallel.Job(fail_unpicklably), parallel.Job(slow_square, (1, 0.0))]
        with self.assertRaises(TwoPartError):
            parallel.run_jobs(jobs, 1)
        with self.assertRaises(RuntimeError) as raised:
            parallel.run_jobs(jobs, 2)
        self.assertEqual(str(raised.exception), "TwoPartError: this and that")

    def test_shared_objects_reach_the_workers(self):
        big = list(range(1000))
        jobs = [parallel.Job(shared_length, (parallel.Shared("big"),)) for _ in range(3)]
        for workers, method in ((1, None), (2, "fork"), (2, "spawn")):
            self.assertEqual(parallel.run_jobs(jobs, workers, shared={"big": big},
                                               start_method=method), [1000] * 3)

    def test_usable_cores(self):
        self.assertGreaterEqual(parallel.usable_cores(), 1)
        if hasattr(os, "sched_getaffinity"):
            self.assertEqual(parallel.usable_cores(), len(os.sched_getaffinity(0)))


if __name__ == "__main__":
    unittest.main()
