"""The interactive 3D page of each UAV problem (interactive-<problem>.html): written, linked and
shown first by index.html, loading plotly's JavaScript from the one plotly.js beside it (nothing
from the network), its hover texts right; and, in headless Chromium (Debian's chromium), rendered
with no console error into a screenshot that is not blank and shows the paths and the threats.
Without Chromium the browser tests are skipped, except under CI=true where they fail."""
import json
import math
import os
import re
import shutil
import subprocess
import tempfile
import unittest

import numpy as np

import fixtures
from report_checks import parse_html, run_report

from starling_report.interactive_view import leg_clearances
from starling_report.style import ALGORITHM_COLOURS, THREAT_COLOUR
from starling_report.terrain import Scene

CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                  "--no-first-run", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--enable-unsafe-swiftshader"]
# Messages of the browser engine itself (software WebGL, canvas read-back hints), not the page's.
ENGINE_NOISE = re.compile(r"GL Driver Message|willReadFrequently|software WebGL|"
                          r"enable-unsafe-swiftshader")


def chromium():
    path = shutil.which("chromium") or shutil.which("chromium-browser")
    if path is None and os.environ.get("CI") == "true":
        raise AssertionError("chromium is not installed (tools/debian-packages.txt lists it) "
                             "and CI=true: the browser test must run")
    return path


def run_chromium(browser, profile, *args):
    return subprocess.run([browser, *CHROMIUM_FLAGS, f"--user-data-dir={profile}",
                           "--window-size=1300,1000", "--virtual-time-budget=15000", *args],
                          capture_output=True, text=True, timeout=240)


def hex_rgb(colour):
    return np.array([int(colour[i:i + 2], 16) for i in (1, 3, 5)]) / 255.0


class InteractivePages(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="starling-report-3d-")
        cls.results = os.path.join(cls.tmp.name, "results")
        fixtures.write_experiment(cls.results, "uav", runs=3)
        cls.done = run_report(cls.results)
        cls.report = os.path.join(cls.results, "report")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def page(self, name):
        with open(os.path.join(self.report, name), encoding="utf-8") as f:
            return f.read()

    def test_one_page_per_uav_problem_linked_and_shown_first(self):
        self.assertEqual(self.done.returncode, 0, self.done.stderr)
        for problem in ("hills-1", "hills-2"):
            self.assertTrue(os.path.isfile(os.path.join(self.report, f"interactive-{problem}.html")))
        index = parse_html(os.path.join(self.report, "index.html"))
        frames = [v for tag, a, v in index.links if tag == "iframe"]
        self.assertEqual(frames, ["interactive-hills-1.html"])
        links = [v for tag, a, v in index.links if tag == "a"]
        self.assertIn("interactive-hills-2.html", links)
        html = self.page("index.html")
        # The report opens on the view: its section comes before the experiment's summary.
        self.assertLess(html.index('id="interactive-3d-view"'), html.index('id="experiment"'))
        with open(os.path.join(self.report, "README.md"), encoding="utf-8") as f:
            self.assertIn("(interactive-hills-2.html)", f.read())

    def test_pages_load_the_one_shared_plotly_script(self):
        script = os.path.join(self.report, "plotly.js")
        self.assertTrue(os.path.isfile(script), "plotly.js is not in the report directory")
        self.assertGreater(os.path.getsize(script), 1_000_000)  # plotly.js itself
        with open(script, encoding="utf-8") as f:
            self.assertIn("newPlot", f.read())
        for problem in ("hills-1", "hills-2"):
            html = self.page(f"interactive-{problem}.html")
            scripts = re.findall(r"<script[^>]*>", html)
            sources = [re.search(r'src="([^"]*)"', tag).group(1) for tag in scripts if "src=" in tag]
            # One relative reference to the file beside the page: it opens from disk, in a copy
            # of the folder too.
            self.assertEqual(sources, ["plotly.js"], problem)
            self.assertLess(len(html), 1_000_000, "plotly.js is embedded again")
            self.assertIsNone(re.search(r"<link[^>]+href=", html))
            markup = re.sub(r"<script[^>]*>.*?</script>", "", html, flags=re.S)
            self.assertIsNone(re.search(r"""(src|href)=["']?(https?:|//|file:|/)""", markup))
            self.assertIn("Plotly.newPlot", html)

    def test_pages_written_elsewhere_have_their_script_beside_them(self):
        out = os.path.join(self.tmp.name, "elsewhere", "report")
        done = run_report(self.results, "--out", out, "--quiet")
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertTrue(os.path.isfile(os.path.join(out, "plotly.js")))
        self.assertIn('<script src="plotly.js"', self.page_at(out, "interactive-hills-1.html"))
        # Copied away from both, the report still has everything its pages load.
        copy = os.path.join(self.tmp.name, "copied")
        shutil.copytree(out, copy)
        shutil.rmtree(os.path.dirname(out))
        page = parse_html(os.path.join(copy, "interactive-hills-1.html"))
        for tag, attribute, value in page.links:
            if tag == "script":
                self.assertTrue(os.path.isfile(os.path.join(copy, value)), value)

    def page_at(self, directory, name):
        with open(os.path.join(directory, name), encoding="utf-8") as f:
            return f.read()

    def test_hover_gives_each_waypoints_height_above_ground(self):
        html = self.page("interactive-hills-1.html")
        with open(os.path.join(self.results, "runs.jsonl"), encoding="utf-8") as f:
            runs = [json.loads(line) for line in f]
        spso = [r for r in runs if r["problem"] == "hills-1" and r["algorithm"] == "spso"]
        best = min(spso, key=lambda r: (not r["feasible"], r["best_fitness"], r["run"]))
        path = best["solution"]["path"]
        for i, p in enumerate(path[1:-1], start=1):
            self.assertIn(f"spso</b>: waypoint {i}<br>", html)
            self.assertIn(f"height above ground {p['agl']:.1f} m", html)
        legs = re.findall(r"spso</b>: [^\"]*?leg (\d+)(?:→|\\u2192)(\d+): least clearance", html)
        self.assertEqual([(int(a), int(b)) for a, b in legs],
                         [(i, i + 1) for i in range(len(path) - 1)])

    def test_leg_clearance_finds_the_ridge_between_waypoints(self):
        # A ridge 100 m high along x = 50 on flat ground at 0; a leg at 150 m AMSL crossing it
        # clears it by 50 m although both of its ends are 150 m above the ground.
        x = np.arange(0.0, 101.0, 1.0)
        y = np.arange(0.0, 21.0, 1.0)
        ridge = np.maximum(0.0, 100.0 - 40.0 * np.abs(x - 50.0))
        scene = Scene("ridge", x, y, np.tile(ridge, (len(y), 1)), [], (10, 10, 150),
                      (90, 10, 150), 50, 200, 0, 0, "m", "m", "safe")
        path = {"x": np.array([10.0, 90.0, 90.0]), "y": np.array([10.0, 10.0, 15.0]),
                "amsl": np.array([150.0, 150.0, 160.0])}
        path["agl"] = path["amsl"] - scene.ground(path["x"], path["y"])
        legs = leg_clearances(scene, path)
        self.assertAlmostEqual(legs[0], 50.0, delta=1e-9)
        self.assertAlmostEqual(legs[1], 150.0, delta=1e-9)
        path["amsl"][1] = math.nan
        self.assertTrue(math.isnan(leg_clearances(scene, path)[0]))

    def test_renders_in_headless_chromium(self):
        browser = chromium()
        if browser is None:
            self.skipTest("chromium is not installed (apt-get install chromium)")
        page = "file://" + os.path.join(self.report, "interactive-hills-1.html")
        with tempfile.TemporaryDirectory(prefix="starling-chromium-") as profile:
            dom = run_chromium(browser, profile, "--enable-logging=stderr", "--v=0",
                               "--dump-dom", page)
        self.assertEqual(dom.returncode, 0, dom.stderr[-3000:])
        console = [line for line in dom.stderr.splitlines() if ":CONSOLE" in line]
        errors = [line for line in console if not ENGINE_NOISE.search(line)]
        self.assertEqual(errors, [], "the page wrote to the console")
        # plotly drew the 3D scene: a WebGL container with its canvas, no "WebGL not supported".
        markup = re.sub(r"<script[^>]*>.*?</script>", "", dom.stdout, flags=re.S)
        self.assertTrue('class="gl-container"' in markup, "no WebGL container in the page")
        self.assertTrue(re.search(r"<canvas[^>]+width=\"[1-9]", markup), "no canvas drawn")
        self.assertFalse("WebGL is not supported" in markup, "plotly found no WebGL")

        shot = os.path.join(self.tmp.name, "interactive-hills-1.png")
        with tempfile.TemporaryDirectory(prefix="starling-chromium-") as profile:
            done = run_chromium(browser, profile, f"--screenshot={shot}", page)
        self.assertTrue(os.path.isfile(shot), done.stderr[-3000:])
        import matplotlib.image
        pixels = matplotlib.image.imread(shot)[..., :3]
        self.assertEqual(pixels.shape[:2], (1000, 1300))
        self.assertGreater(float(pixels.std()), 0.05, "the screenshot is blank")

        def share_near(colour, tolerance=0.12):
            distance = np.abs(pixels - hex_rgb(colour)).max(axis=-1)
            return float(np.mean(distance < tolerance))

        # The first algorithm's path (its palette colour) and the threats are on the picture.
        self.assertGreater(share_near(ALGORITHM_COLOURS[0]), 1e-4, "no path drawn")
        self.assertGreater(share_near(THREAT_COLOUR, 0.25), 1e-3, "no threat drawn")


if __name__ == "__main__":
    unittest.main()
