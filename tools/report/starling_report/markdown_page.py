"""README.md: the same blocks as index.html, as Markdown (pipe tables, images, blockquotes)."""
import re

from .document import (BulletList, Figure, Heading, InteractiveView, Notice, Paragraph,
                       RawMarkdown, Table,
                       flat_header, heading_shift)


def escape(text):
    """Escapes Markdown's emphasis and link characters outside `code` spans."""
    pieces = re.split(r"(`[^`]+`)", text)
    out = []
    for piece in pieces:
        if piece.startswith("`") and piece.endswith("`") and len(piece) > 1:
            out.append(piece)
        else:
            out.append(re.sub(r"([\\*_\[\]<>|#])", r"\\\1", piece))
    return "".join(out)


def _table(block):
    out = []
    if block.caption:
        out.append(f"**{escape(block.caption)}**")
        out.append("")
    columns = flat_header(block)
    out.append("| " + " | ".join(escape(c) or " " for c in columns) + " |")
    numeric = [any(row[i].numeric for row in block.rows if i < len(row))
               for i in range(len(columns))]
    out.append("|" + "|".join("---:" if n else "---" for n in numeric) + "|")
    for row in block.rows:
        cells = []
        for c in row:
            text = escape(c.text) if c.text else " "
            cells.append(f"**{text}**" if c.bold and c.text else text)
        out.append("| " + " | ".join(cells) + " |")
    for note in block.notes:
        out.append("")
        out.append(f"*{escape(note)}*")
    return "\n".join(out)


def render_markdown(title, blocks, footer):
    out = []
    headings = [b for b in blocks if isinstance(b, Heading) and b.level == 2]
    for block in blocks:
        if isinstance(block, Heading):
            out.append("#" * block.level + " " + escape(block.text))
            if block.level == 1 and headings:
                out.append("")
                out.extend(f"- [{escape(h.text)}](#{h.anchor})" for h in headings)
        elif isinstance(block, Paragraph):
            out.append(escape(block.text))
        elif isinstance(block, Notice):
            lines = [f"> **Note:** {escape(block.text)}"]
            lines.extend(f"> - {escape(t)}" for t in block.items)
            out.append("\n".join(lines))
        elif isinstance(block, BulletList):
            out.append("\n".join(f"- {escape(t)}" for t in block.items))
        elif isinstance(block, Table):
            out.append(_table(block))
        elif isinstance(block, Figure):
            f = block.file
            out.append(f"![Figure {block.number}]({f.png})\n\n"
                       f"*Figure {block.number}. {escape(f.caption)}* ([PDF]({f.pdf}))")
        elif isinstance(block, InteractiveView):
            out.append(f"[{escape(block.problem)}: interactive 3D view]({block.page}) — "
                       f"{escape(block.caption)}")
        elif isinstance(block, RawMarkdown):
            out.append(_nest_headings(block.text, block.level))
        else:
            raise TypeError(f"unknown block {type(block).__name__}")
        out.append("")
    out.append("---")
    out.append("")
    out.append(escape(footer))
    return "\n".join(out) + "\n"


def _nest_headings(text, level):
    shift = heading_shift(text, level)
    return re.sub(r"^(#{1,6})(\s)", lambda m: "#" * max(1, min(6, len(m.group(1)) + shift)) + m.group(2),
                  text.strip(), flags=re.M)
