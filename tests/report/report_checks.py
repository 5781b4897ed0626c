"""Checks shared by the report's tests: PNG files, links in the HTML page, running the tool."""
import html.parser
import json
import os
import re
import struct
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.path.dirname(os.path.dirname(HERE))
REPORT_TOOL = os.path.join(SOURCE_DIR, "tools", "report")
PYTHON = "/usr/bin/python3"

sys.path.insert(0, REPORT_TOOL)


def png_size(path):
    """(width, height) from a PNG's IHDR chunk; raises AssertionError when it is not a PNG."""
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        raise AssertionError(f"{path} is not a PNG file")
    return struct.unpack(">II", head[16:24])


def pixel_spread(path):
    """Standard deviation of the grey level of a PNG (0 for a blank image)."""
    import matplotlib.image as mpimg
    import numpy as np
    pixels = mpimg.imread(path)
    grey = pixels[..., :3].mean(axis=-1) if pixels.ndim == 3 else pixels
    return float(np.std(grey))


def is_pdf(path):
    with open(path, "rb") as f:
        return f.read(5) == b"%PDF-"


class LinkCollector(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.links = []  # (tag, attribute, value)
        self.ids = set()
        self.tags = []

    def handle_starttag(self, tag, attrs):
        self.tags.append(tag)
        for name, value in attrs:
            if name == "id":
                self.ids.add(value)
            if name in ("src", "href") and value is not None:
                self.links.append((tag, name, value))


def parse_html(path):
    collector = LinkCollector()
    with open(path, encoding="utf-8") as f:
        collector.feed(f.read())
    collector.close()
    return collector


def run_report(directory, *extra, env=None, python=PYTHON):
    """Runs `python3 tools/report DIR ...`; returns the CompletedProcess (text)."""
    environment = dict(os.environ)
    environment.pop("STARLING_EXECUTABLE", None)
    environment["PYTHONDONTWRITEBYTECODE"] = "1"
    environment.update(env or {})
    return subprocess.run([python, "-B", REPORT_TOOL, directory, *extra], capture_output=True,
                          text=True, env=environment, timeout=600)


def figures_of(report_dir):
    with open(os.path.join(report_dir, "figures.json"), encoding="utf-8") as f:
        return json.load(f)


class ReportAssertions:
    """Mixin for unittest.TestCase: the checks every produced report must pass."""

    def assert_figures_valid(self, report_dir):
        figures = figures_of(report_dir)
        self.assertTrue(figures, "the report lists no figure")
        for figure in figures:
            png = os.path.join(report_dir, figure["png"])
            pdf = os.path.join(report_dir, figure["pdf"])
            self.assertTrue(os.path.isfile(png), png)
            self.assertTrue(os.path.isfile(pdf), pdf)
            self.assertTrue(is_pdf(pdf), f"{pdf} is not a PDF")
            width, height = png_size(png)
            self.assertEqual((width, height), (figure["width"], figure["height"]), png)
            # 150 dpi figures a page wide: at least 6 inches across.
            self.assertGreaterEqual(width, 900, png)
            self.assertGreaterEqual(height, 400, png)
            self.assertGreater(pixel_spread(png), 0.05, f"{png} looks blank")
        return figures

    def assert_pages_link_only_existing_files(self, report_dir):
        page = parse_html(os.path.join(report_dir, "index.html"))
        self.assertNotIn("script", page.tags, "the page must not need scripts")
        self.assertNotIn("link", page.tags, "the page must not load stylesheets")
        self.assertIn("style", page.tags)
        targets = []
        for tag, attribute, value in page.links:
            self.assertNotRegex(value, r"^(https?:|//|file:)", f"{tag} {attribute}={value}")
            if value.startswith("#"):
                self.assertIn(value[1:], page.ids, f"anchor {value} has no target")
                continue
            path = os.path.join(report_dir, value)
            self.assertTrue(os.path.isfile(path), f"index.html links to missing {value}")
            targets.append(value)
        with open(os.path.join(report_dir, "README.md"), encoding="utf-8") as f:
            markdown = f.read()
        markdown_links = re.findall(r"\]\(([^)#][^)]*)\)", markdown)
        for value in markdown_links:
            self.assertTrue(os.path.isfile(os.path.join(report_dir, value)),
                            f"README.md links to missing {value}")
        for figure in figures_of(report_dir):
            self.assertIn(figure["png"], targets, "a figure is not on the page")
            self.assertIn(figure["png"], markdown_links, "a figure is not in README.md")
            self.assertIn(figure["pdf"], markdown_links)
        return page, markdown
