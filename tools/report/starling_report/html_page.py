"""index.html: one self-contained page (inline CSS, no script, no network) that links only to
its own files (figures, the interactive 3D pages, which it may show in a frame), so that it opens
from disk in any browser."""
import html
import re

from .document import (BulletList, Figure, Heading, InteractiveView, Notice, Paragraph,
                       RawMarkdown, Table, heading_shift, slug)

CSS = """
body { font-family: "DejaVu Sans", "Helvetica Neue", Arial, sans-serif; color: #1a1a1a;
       max-width: 1150px; margin: 2em auto; padding: 0 1.5em; line-height: 1.45; }
h1 { font-size: 1.7em; border-bottom: 2px solid #333; padding-bottom: .2em; }
h2 { font-size: 1.35em; margin-top: 2em; border-bottom: 1px solid #bbb; }
h3 { font-size: 1.12em; margin-top: 1.6em; }
code { font-family: "DejaVu Sans Mono", monospace; font-size: .92em; background: #f3f3f3;
       padding: 0 .2em; }
nav ul { columns: 2; }
table { border-collapse: collapse; margin: .8em 0 1.4em; font-size: .92em; }
caption { caption-side: top; text-align: left; font-weight: bold; padding-bottom: .4em; }
thead tr:first-child th { border-top: 2px solid #222; }
thead tr:last-child th { border-bottom: 1px solid #222; }
tbody tr:last-child td { border-bottom: 2px solid #222; }
th, td { padding: .25em .7em; text-align: left; vertical-align: top; }
th[colspan] { text-align: center; }
.swatch { display: inline-block; width: .9em; height: .9em; margin-right: .4em;
          vertical-align: -.1em; border-radius: 2px; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
tbody tr:nth-child(even) { background: #f7f7f7; }
.notes { font-size: .85em; color: #444; margin-top: -.9em; }
.notice { background: #fff6d6; border-left: 5px solid #e0a800; padding: .6em 1em; margin: 1em 0; }
figure { margin: 1.2em 0 2em; }
figure img { max-width: 100%; height: auto; border: 1px solid #ddd; }
iframe.view3d { width: 100%; height: 860px; border: 1px solid #ddd; }
figcaption { font-size: .92em; color: #333; margin-top: .4em; }
footer { margin-top: 3em; font-size: .85em; color: #666; border-top: 1px solid #ccc; }
"""


def inline(text):
    """Escapes text and keeps `code` spans and **bold** as markup."""
    escaped = html.escape(text)
    escaped = re.sub(r"`([^`]+)`", r"<code>\1</code>", escaped)
    return re.sub(r"\*\*([^*]+)\*\*", r"<strong>\1</strong>", escaped)


def _table(block):
    out = ["<table>"]
    if block.caption:
        out.append(f"<caption>{inline(block.caption)}</caption>")
    out.append("<thead>")
    for row in block.header:
        cells = "".join(
            f'<th colspan="{c.span}">{inline(c.text)}</th>' if c.span > 1 else f"<th>{inline(c.text)}</th>"
            for c in row)
        out.append(f"<tr>{cells}</tr>")
    out.append("</thead><tbody>")
    for row in block.rows:
        cells = []
        for c in row:
            text = inline(c.text)
            if c.bold:
                text = f"<strong>{text}</strong>"
            if c.colour:
                text = f'<span class="swatch" style="background:{html.escape(c.colour)}"></span>{text}'
            cells.append(f'<td class="num">{text}</td>' if c.numeric else f"<td>{text}</td>")
        out.append("<tr>" + "".join(cells) + "</tr>")
    out.append("</tbody></table>")
    for note in block.notes:
        out.append(f'<p class="notes">{inline(note)}</p>')
    return "\n".join(out)


def markdown_to_html(text, level):
    """The small part of Markdown that `starling stats` prints: headings, pipe tables, lists
    and paragraphs. Anything else is kept as preformatted text rather than guessed at."""
    shift = heading_shift(text, level)
    out = []
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        line = lines[i].rstrip()
        if not line.strip():
            i += 1
            continue
        heading = re.match(r"^(#{1,6})\s+(.*)$", line)
        if heading:
            depth = max(1, min(6, len(heading.group(1)) + shift))
            out.append(f"<h{depth}>{inline(heading.group(2))}</h{depth}>")
            i += 1
            continue
        if line.lstrip().startswith("|"):
            rows = []
            while i < len(lines) and lines[i].lstrip().startswith("|"):
                rows.append(lines[i].strip())
                i += 1
            out.append(_pipe_table(rows))
            continue
        if re.match(r"^\s*[-*]\s+", line):
            items = []
            while i < len(lines) and re.match(r"^\s*[-*]\s+", lines[i]):
                items.append(re.sub(r"^\s*[-*]\s+", "", lines[i]))
                i += 1
            out.append("<ul>" + "".join(f"<li>{inline(t)}</li>" for t in items) + "</ul>")
            continue
        paragraph = []
        while (i < len(lines) and lines[i].strip() and not lines[i].lstrip().startswith(("|", "#"))
               and not re.match(r"^\s*[-*]\s+", lines[i])):
            paragraph.append(lines[i].strip())
            i += 1
        out.append(f"<p>{inline(' '.join(paragraph))}</p>")
    return "\n".join(out)


def _split_row(row):
    body = row.strip()
    if body.startswith("|"):
        body = body[1:]
    if body.endswith("|") and not body.endswith("\\|"):
        body = body[:-1]
    cells = re.split(r"(?<!\\)\|", body)
    return [c.strip().replace("\\|", "|") for c in cells]


def _pipe_table(rows):
    if len(rows) < 2 or not re.match(r"^\|?[\s:|-]+\|?$", rows[1]):
        return "<pre>" + html.escape("\n".join(rows)) + "</pre>"
    header = _split_row(rows[0])
    out = ["<table><thead><tr>" + "".join(f"<th>{inline(c)}</th>" for c in header) +
           "</tr></thead><tbody>"]
    for row in rows[2:]:
        cells = _split_row(row)
        out.append("<tr>" + "".join(
            f'<td class="num">{inline(c)}</td>' if re.match(r"^[*]*[-+]?[\d.]", c) else
            f"<td>{inline(c)}</td>" for c in cells) + "</tr>")
    out.append("</tbody></table>")
    return "\n".join(out)


def render_html(title, blocks, footer):
    body = []
    headings = [b for b in blocks if isinstance(b, Heading) and b.level == 2]
    for block in blocks:
        if isinstance(block, Heading):
            body.append(f'<h{block.level} id="{block.anchor}">{inline(block.text)}</h{block.level}>')
            if block.level == 1 and headings:
                body.append("<nav><ul>" + "".join(
                    f'<li><a href="#{h.anchor}">{inline(h.text)}</a></li>' for h in headings) +
                    "</ul></nav>")
        elif isinstance(block, Paragraph):
            body.append(f"<p>{inline(block.text)}</p>")
        elif isinstance(block, Notice):
            items = "".join(f"<li>{inline(t)}</li>" for t in block.items)
            body.append(f'<div class="notice"><p>{inline(block.text)}</p>'
                        f'{"<ul>" + items + "</ul>" if items else ""}</div>')
        elif isinstance(block, BulletList):
            body.append("<ul>" + "".join(f"<li>{inline(t)}</li>" for t in block.items) + "</ul>")
        elif isinstance(block, Table):
            body.append(_table(block))
        elif isinstance(block, Figure):
            f = block.file
            body.append(
                f'<figure id="{slug("figure-" + f.stem)}">'
                f'<a href="{html.escape(f.png)}"><img src="{html.escape(f.png)}" '
                f'width="{f.width}" height="{f.height}" alt="{html.escape(f.caption)}"></a>'
                f"<figcaption><strong>Figure {block.number}.</strong> {inline(f.caption)} "
                f'(<a href="{html.escape(f.pdf)}">PDF</a>)</figcaption></figure>')
        elif isinstance(block, InteractiveView):
            link = (f'<p><a href="{html.escape(block.page)}"><strong>{inline(block.problem)}'
                    f'</strong>: open the interactive 3D view</a> — {inline(block.caption)}</p>')
            frame = (f'<iframe class="view3d" src="{html.escape(block.page)}" '
                     f'title="{html.escape(block.problem)}: interactive 3D view"></iframe>')
            body.append(link + (frame if block.inline else ""))
        elif isinstance(block, RawMarkdown):
            body.append(markdown_to_html(block.text, block.level))
        else:
            raise TypeError(f"unknown block {type(block).__name__}")
    return ("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            f"<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
            f"<title>{html.escape(title)}</title>\n<style>{CSS}</style>\n</head>\n<body>\n" +
            "\n".join(body) + f"\n<footer><p>{inline(footer)}</p></footer>\n</body>\n</html>\n")
