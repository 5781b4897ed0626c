"""The look shared by every figure (fonts, sizes, colours per algorithm) and how figures are saved."""
import os
from dataclasses import dataclass

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from PIL import Image, PngImagePlugin  # noqa: E402 (Debian's python3-pil, which matplotlib uses)

DPI = 150
# The parts of a PDF drawn as an image (the top view's shaded relief, the 3D view's terrain
# surface) have the PNG's resolution; all else in a PDF is vector graphics.
PDF_RASTER_DPI = DPI
# zlib level of the PNGs: matplotlib's default (6) spent 0.1-0.3 s per figure compressing, level 3
# takes half of that; written as RGB (the figures are opaque), they stay as small as before.
PNG_COMPRESSION = 3

# One colour and marker per algorithm, in the experiment's order, in every figure. Saturated and
# dark enough to read over the (lightened) terrain; no pure red, which marks threats.
ALGORITHM_COLOURS = ["#1f4fe0", "#c2188f", "#000000", "#f07f00", "#00a0c8", "#6a3d9a",
                     "#8c510a", "#1b7837", "#7f7f7f", "#b8860b"]
ALGORITHM_MARKERS = ["o", "s", "^", "D", "v", "P", "X", "h", "<", ">"]
THREAT_COLOUR = "#d7191c"


def apply_style():
    matplotlib.rcParams.update({
        "font.size": 10,
        "axes.titlesize": 11,
        "axes.labelsize": 10,
        "legend.fontsize": 9,
        "xtick.labelsize": 9,
        "ytick.labelsize": 9,
        "axes.grid": False,
        "grid.alpha": 0.35,
        "grid.linewidth": 0.6,
        "lines.linewidth": 1.6,
        "savefig.dpi": DPI,
        "figure.dpi": DPI,
        "pdf.fonttype": 42,  # TrueType in PDFs, so the text stays text
        "legend.framealpha": 0.9,
    })


class Palette:
    """Colour and marker of each algorithm label, fixed by the experiment's algorithm order."""

    def __init__(self, algorithms):
        self.order = list(algorithms)

    def _slot(self, algorithm):
        if algorithm not in self.order:
            self.order.append(algorithm)
        return self.order.index(algorithm)

    def colour(self, algorithm):
        return ALGORITHM_COLOURS[self._slot(algorithm) % len(ALGORITHM_COLOURS)]

    def marker(self, algorithm):
        return ALGORITHM_MARKERS[self._slot(algorithm) % len(ALGORITHM_MARKERS)]


@dataclass
class FigureFile:
    stem: str
    png: str  # file names relative to the report directory
    pdf: str
    width: int  # PNG size in pixels
    height: int
    caption: str
    section: str


def safe_stem(text):
    """A file-name-safe version of a label."""
    cleaned = "".join(c if (c.isascii() and c.isalnum()) or c in "-_." else "_" for c in text)
    return cleaned.strip("._") or "x"


def write_png(figure, path):
    """The picture of figure.savefig(path, dpi=DPI), pixel for pixel, written as an RGB PNG when
    every pixel is opaque (a quarter less to compress and to store than matplotlib's RGBA),
    at zlib level PNG_COMPRESSION."""
    if figure.dpi != DPI:
        figure.set_dpi(DPI)
    canvas = figure.canvas if isinstance(figure.canvas, FigureCanvasAgg) else FigureCanvasAgg(figure)
    canvas.draw()  # runs the layout engine first, as savefig does
    rgba = np.asarray(canvas.buffer_rgba())
    image = Image.fromarray(rgba[..., :3].copy() if rgba[..., 3].min() == 255 else rgba.copy())
    info = PngImagePlugin.PngInfo()
    info.add_text("Software", f"Matplotlib version{matplotlib.__version__}, https://matplotlib.org/")
    image.save(path, format="png", dpi=(DPI, DPI), pnginfo=info, compress_level=PNG_COMPRESSION)


def save_figure(figure, report_dir, stem, caption, section):
    """Writes figures/<stem>.png (150 dpi) and .pdf and closes the figure."""
    folder = os.path.join(report_dir, "figures")
    os.makedirs(folder, exist_ok=True)
    png = os.path.join("figures", stem + ".png")
    pdf = os.path.join("figures", stem + ".pdf")
    write_png(figure, os.path.join(report_dir, png))
    if figure.get_layout_engine() is not None:
        # The PDF keeps the PNG's layout: laying the figure out again at the PDF's 72 dpi took
        # a third of the PDF's time, and only moved its parts by a point or so (the top view's
        # colour bar by a few) away from where the PNG has them.
        figure.set_layout_engine("none")
    figure.savefig(os.path.join(report_dir, pdf), dpi=PDF_RASTER_DPI)
    width, height = (round(v * DPI) for v in figure.get_size_inches())
    plt.close(figure)
    return FigureFile(stem, png, pdf, width, height, caption, section)
