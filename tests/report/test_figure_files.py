"""The shortcuts that make the figures cheaper draw the same pictures: write_png gives savefig's
pixels (as RGB), the 3D terrain surface built with numpy is plot_surface's, the 3D view's PDF
holds the surface as an image, the shaded relief has an alpha channel only where needed, and the
terrain grid read at numpy's speed is the one read cell by cell, with the same messages for bad
cells."""
import math
import os
import tempfile
import unittest

import matplotlib

matplotlib.use("Agg")
import matplotlib.colors  # noqa: E402
import matplotlib.image  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from PIL import Image  # noqa: E402

import fixtures  # noqa: E402
from report_checks import figures_of, run_report  # noqa: E402

from starling_report.style import DPI, apply_style, write_png  # noqa: E402
from starling_report.terrain import (MetadataError, scene_from_metadata,  # noqa: E402
                                     shaded_relief, terrain_colormap)
from starling_report.view_3d import terrain_surface  # noqa: E402


def pixels(path):
    return matplotlib.image.imread(path)[..., :3]


class FigureFiles(unittest.TestCase):
    def setUp(self):
        apply_style()
        self.tmp = tempfile.TemporaryDirectory(prefix="starling-report-files-")

    def tearDown(self):
        self.tmp.cleanup()
        plt.close("all")

    def path(self, name):
        return os.path.join(self.tmp.name, name)

    def test_write_png_gives_savefigs_pixels_as_rgb(self):
        figure, ax = plt.subplots(figsize=(4, 3), layout="constrained")
        ax.plot([0, 1, 2], [2, 0, 1], marker="o", label="a line")
        ax.imshow(np.random.default_rng(1).random((20, 30)), extent=(0, 2, 0, 2), aspect="auto")
        ax.set_title("title")
        ax.legend()
        figure.savefig(self.path("savefig.png"), dpi=DPI)
        write_png(figure, self.path("write_png.png"))
        with Image.open(self.path("write_png.png")) as image:
            self.assertEqual(image.mode, "RGB")
            self.assertEqual(image.size, (4 * DPI, 3 * DPI))
            self.assertAlmostEqual(image.info["dpi"][0], DPI, places=0)
        self.assertTrue(np.array_equal(pixels(self.path("write_png.png")),
                                       pixels(self.path("savefig.png"))))

    def test_write_png_keeps_transparency(self):
        figure, ax = plt.subplots(figsize=(4, 3))
        figure.patch.set_alpha(0.0)
        ax.plot([0, 1], [0, 1])
        write_png(figure, self.path("clear.png"))
        with Image.open(self.path("clear.png")) as image:
            self.assertEqual(image.mode, "RGBA")

    def test_terrain_surface_draws_what_plot_surface_draws(self):
        x = np.linspace(0.0, 90.0, 13)
        y = np.linspace(0.0, 60.0, 9)
        gx, gy = np.meshgrid(x, y)
        z = 40 + 20 * np.sin(gx / 20.0) * np.cos(gy / 15.0)
        colours = plt.get_cmap("terrain")((z - z.min()) / np.ptp(z))
        for name, draw in (("plot_surface", lambda ax: ax.plot_surface(
                               gx, gy, z, facecolors=colours, linewidth=0, antialiased=False,
                               shade=False, rcount=len(y), ccount=len(x))),
                           ("terrain_surface", lambda ax: terrain_surface(
                               ax, x, y, z, colours, linewidth=0, antialiased=False))):
            figure = plt.figure(figsize=(5, 4))
            ax = figure.add_subplot(projection="3d")
            draw(ax)
            ax.view_init(elev=32, azim=-58)
            figure.savefig(self.path(f"{name}.png"), dpi=DPI)
        self.assertTrue(np.array_equal(pixels(self.path("terrain_surface.png")),
                                       pixels(self.path("plot_surface.png"))))

    def test_the_3d_views_pdf_holds_the_surface_as_an_image(self):
        results = os.path.join(self.tmp.name, "results")
        fixtures.write_experiment(results, "uav", runs=2)
        done = run_report(results, "--quiet", "--jobs", "1")
        self.assertEqual(done.returncode, 0, done.stderr)
        report = os.path.join(results, "report")
        kinds = {f["stem"].split("-")[0]: f for f in figures_of(report)}
        with open(os.path.join(report, kinds["view3d"]["pdf"]), "rb") as f:
            pdf = f.read()
        self.assertIn(b"/Subtype /Image", pdf)
        # The side view has nothing rasterised: its PDF is all vector graphics.
        with open(os.path.join(report, kinds["side"]["pdf"]), "rb") as f:
            self.assertNotIn(b"/Subtype /Image", f.read())


class ShadedRelief(unittest.TestCase):
    def scene(self, heights):
        return scene_from_metadata("p", metadata(heights), "p.json")

    def test_opaque_without_no_data_transparent_where_there_is(self):
        norm = matplotlib.colors.Normalize(vmin=0.0, vmax=10.0)
        cmap = terrain_colormap()
        full = shaded_relief(self.scene([[1, 2, 3], [4, 5, 6]]), cmap, norm)
        self.assertEqual(full.shape, (2, 3, 3))  # RGB: nothing to mask
        holed = shaded_relief(self.scene([[1, 2, 3], [4, None, 6]]), cmap, norm)
        self.assertEqual(holed.shape, (2, 3, 4))
        self.assertEqual(holed[1, 1, 3], 0.0)
        self.assertTrue(np.all(np.delete(holed[..., 3].ravel(), 4) == 1.0))


def metadata(heights):
    return {"terrain": {"x": [0.0, 10.0, 20.0], "y": [0.0, 10.0], "height": heights},
            "start": [0, 0, 10], "goal": [20, 10, 10], "altitude": {"min": 5, "max": 50}}


class TerrainGrid(unittest.TestCase):
    def test_plain_numbers_read_as_they_are(self):
        scene = scene_from_metadata("p", metadata([[1, 2.5, 3], [4, 5, -6.25]]), "p.json")
        self.assertEqual(scene.height.tolist(), [[1.0, 2.5, 3.0], [4.0, 5.0, -6.25]])
        self.assertEqual(scene.height.dtype, np.float64)

    def test_no_data_cells(self):
        scene = scene_from_metadata("p", metadata([[1, None, 3], [4, -3.4e38, 6]]), "p.json")
        self.assertTrue(math.isnan(scene.height[0, 1]) and math.isnan(scene.height[1, 1]))
        self.assertEqual(scene.height[1, 2], 6.0)

    def test_bad_cells_are_named(self):
        for bad in (True, "7", float("inf"), float("nan"), [1]):
            with self.assertRaises(MetadataError) as raised:
                scene_from_metadata("p", metadata([[1, 2, 3], [4, bad, 6]]), "p.json")
            self.assertIn("p.json: metadata.terrain.height[1][1] must be a finite number",
                          str(raised.exception), repr(bad))


if __name__ == "__main__":
    unittest.main()
