"""The look shared by every figure (fonts, sizes, colours per algorithm) and how figures are saved."""
import os
from dataclasses import dataclass

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DPI = 150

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


def save_figure(figure, report_dir, stem, caption, section):
    """Writes figures/<stem>.png (150 dpi) and .pdf and closes the figure."""
    folder = os.path.join(report_dir, "figures")
    os.makedirs(folder, exist_ok=True)
    png = os.path.join("figures", stem + ".png")
    pdf = os.path.join("figures", stem + ".pdf")
    figure.savefig(os.path.join(report_dir, png), dpi=DPI)
    figure.savefig(os.path.join(report_dir, pdf))
    width, height = (round(v * DPI) for v in figure.get_size_inches())
    plt.close(figure)
    return FigureFile(stem, png, pdf, width, height, caption, section)
