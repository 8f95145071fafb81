"""What a reader sees of the report's tables on the PDF pages, read from WeasyPrint's layout.

:func:`cell_problems` lays the HTML out for print (WeasyPrint's own boxes, not the CSS that asked
for them) and lists, for every table cell on every page, text wider than its cell (overflow,
drawn over the next column) and words split where the text has no break opportunity (a number
or a word cut in two, e.g. ``0.00094`` / ``2``).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import weasyprint
from weasyprint.formatting_structure import boxes

from hqcert.report.pdf import breaks_as_characters, figures_as_images

#: Layout rounding: a text box this far past its cell's content edge [CSS px] is not overflow.
_TOLERANCE_PX = 0.5


@dataclass(frozen=True)
class CellProblem:
    """One table cell of the PDF that is not read as written."""

    page: int  #: page number, from 1
    table: str  #: the table's class attribute (``""`` without one)
    kind: str  #: ``"overflow"`` or ``"split word"``
    text: str  #: the cell's text (split words: the two line ends, ``"…|…"``)


def _source_text(element) -> str:
    """The cell's text as written, a space for every ``<br>`` (a line break is a break)."""
    parts = [element.text or ""]
    for child in element:
        if child.tag == "br":
            parts.append(" ")
        else:
            parts.append(_source_text(child))
        parts.append(child.tail or "")
    return "".join(parts)


def _lines(cell) -> list[tuple[str, list]]:
    """The cell's line boxes as (text, text boxes), in order."""
    found = []

    def walk(box):
        if isinstance(box, boxes.LineBox):
            texts = list(_text_boxes(box))
            # a <wbr> is drawn as a zero-width space (WeasyPrint's wbr::before)
            found.append(("".join(t.text for t in texts).replace("\u200b", ""), texts))
            return
        for child in getattr(box, "children", ()):
            walk(child)

    walk(cell)
    return found


def _text_boxes(box):
    if isinstance(box, boxes.TextBox):
        yield box
    for child in getattr(box, "children", ()):
        yield from _text_boxes(child)


def _split_words(source: str, lines: list[str]) -> list[str]:
    """The line ends of ``lines`` that cut a word of ``source`` (no space there, a letter or
    digit on both sides)."""
    split, position = [], 0
    for line, following in itertools.pairwise(lines):
        found = source.find(line, position)
        if found < 0 or not line or not following:
            continue
        position = found + len(line)
        rest = source[position:]
        if rest and not rest[0].isspace() and line[-1].isalnum() and following[0].isalnum():
            split.append(f"{line[-12:]}|{following[:12]}")
    return split


def _cells(box, table=None):
    """(table class, cell box) of every table cell under ``box``."""
    if isinstance(box, boxes.TableBox):
        table = box.element.get("class") or ""
    if isinstance(box, boxes.TableCellBox):
        yield table, box
        return
    for child in getattr(box, "children", ()):
        yield from _cells(child, table)


def printed(html: str) -> weasyprint.Document:
    """``html`` laid out on pages as :func:`hqcert.report.pdf.render_pdf` prints it."""
    return weasyprint.HTML(string=breaks_as_characters(figures_as_images(html))).render()


def cell_problems(html: str) -> list[CellProblem]:
    """The table cells of ``html`` printed as the PDF report prints it that overflow their
    column or split a word.

    Parameters
    ----------
    html : str
        The HTML report (:func:`hqcert.report.write.render_html`).

    Returns
    -------
    list of CellProblem
        Empty when every cell's text fits its column and breaks between words only (at a space,
        a hyphen, a ``<wbr>`` or a ``<br>``).
    """
    document = printed(html)
    problems = []
    for number, page in enumerate(document.pages, start=1):
        for table, cell in _cells(page._page_box):
            right = cell.content_box_x() + cell.width + _TOLERANCE_PX
            lines = _lines(cell)
            text = " ".join(line for line, _ in lines)
            if any(t.position_x + t.width > right for _, texts in lines for t in texts):
                problems.append(CellProblem(number, table, "overflow", text))
            source = " ".join(_source_text(cell.element).replace("\u200b", "").split())
            for split in _split_words(source, [line.strip() for line, _ in lines]):
                problems.append(CellProblem(number, table, "split word", split))
    return problems
