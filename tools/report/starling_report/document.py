"""The report as a list of blocks, rendered both as HTML and as Markdown so that index.html and
README.md hold the same content."""
import re
from dataclasses import dataclass, field


@dataclass
class Heading:
    level: int
    text: str

    @property
    def anchor(self):
        return slug(self.text)


@dataclass
class Paragraph:
    text: str  # plain text; `code` spans are kept as code in both renderings


@dataclass
class Notice:
    text: str
    items: list = field(default_factory=list)


@dataclass
class BulletList:
    items: list


@dataclass
class Cell:
    text: str
    bold: bool = False
    numeric: bool = False
    colour: str = ""  # an algorithm's colour, shown as a swatch on the HTML page


@dataclass
class HeaderCell:
    text: str
    span: int = 1


@dataclass
class Table:
    caption: str
    header: list  # rows of HeaderCell
    rows: list  # rows of Cell
    notes: list = field(default_factory=list)


@dataclass
class Figure:
    number: int
    file: object  # style.FigureFile


@dataclass
class InteractiveView:
    """A link to a problem's interactive 3D page; the HTML page also shows it inline."""
    problem: str
    page: str  # file name, relative to the report folder
    caption: str
    inline: bool = False  # embed it in index.html (the first one: the report opens on it)


@dataclass
class RawMarkdown:
    """Markdown made by another program (`starling stats`); headings are nested below level."""
    text: str
    level: int = 3


def slug(text):
    text = re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-")
    return text or "section"


def flat_header(table):
    """One name per column (Markdown has one header row): group and sub-heading joined."""
    columns = None
    for row in table.header:
        expanded = []
        for cell in row:
            expanded.extend([cell.text] * cell.span)
        if columns is None:
            columns = expanded
        else:
            columns = [" ".join(t for t in (a, b) if t) for a, b in zip(columns, expanded)]
    return columns or []


def heading_shift(text, level):
    """How many levels to add so that the text's top headings become `level`."""
    depths = [len(m.group(1)) for m in re.finditer(r"^(#{1,6})\s", text, flags=re.M)]
    return level - min(depths) if depths else 0
