"""The PDF report: the HTML report printed by WeasyPrint as PDF/A-3b with ``results.json`` inside.

The PDF is the same document as ``index.html`` (one template; its ``@media print`` rules set
A4 pages, keep figures whole and give every table fixed column widths). ``results.json`` is
embedded as an associated file (PDF/A-3 ``AFRelationship /Data``, MIME type
``application/json``), so the PDF carries the numbers it shows.

Figures: the inline ``<svg>`` figures are handed to WeasyPrint as ``<img>`` elements with the
same SVG as a ``data:`` URL (:func:`figures_as_images`). The drawing is the same; WeasyPrint then
styles only the HTML elements, not every element of every figure (several seconds on a report
with fifty figures). Each ``<wbr>`` (a break opportunity in a long id) is handed over as the
zero-width space WeasyPrint draws for it (:func:`breaks_as_characters`), so it breaks there.

Reproducibility: with ``SOURCE_DATE_EPOCH`` set, the same HTML and JSON give the same PDF bytes.
WeasyPrint's PDF identifier is the MD5 hash of the document's objects (no random part), the
creation and modification dates come from the HTML ``<meta name="dcterms.created">`` /
``"dcterms.modified"`` (which the report template fills from ``SOURCE_DATE_EPOCH``), and the
attachment's dates are set here from ``SOURCE_DATE_EPOCH`` (the current time without it).
"""

from __future__ import annotations

import base64
import re
from datetime import UTC, datetime

from hqcert import validation
from hqcert.errors import AnalysisError

PDF_VARIANT = "pdf/a-3b"
ATTACHMENT_NAME = "results.json"


def source_date() -> datetime:
    """``SOURCE_DATE_EPOCH`` as an aware UTC datetime; the current time when it is not set."""
    return validation.source_date() or datetime.now(UTC)


def _weasyprint():
    try:
        import weasyprint
    except (ImportError, OSError) as exc:  # OSError: Pango or its fonts missing
        raise AnalysisError(
            f"cannot write the PDF report: WeasyPrint is not usable ({exc}); install it with "
            "its system libraries (Pango), see docs/report.md"
        ) from None
    return weasyprint


def _offline_fetcher(weasyprint):
    """A URL fetcher that allows ``data:`` URLs only (the report is self-contained); ``None``
    where this WeasyPrint has no ``URLFetcher`` class (its default fetcher is used)."""
    fetcher = getattr(weasyprint, "URLFetcher", None)
    if fetcher is None:
        return None
    try:
        return fetcher(allowed_protocols={"data"}, fail_on_errors=False)
    except TypeError:
        return None


#: An inline SVG figure of the report (matplotlib's SVG holds no nested ``<svg>``).
_INLINE_SVG = re.compile(r"<svg\b.*?</svg>", re.S)


def figures_as_images(html: str) -> str:
    """``html`` with each inline ``<svg>`` element replaced by an ``<img>`` showing that SVG.

    Parameters
    ----------
    html : str
        HTML with inline SVG figures (each a complete SVG document with its ``xmlns``).

    Returns
    -------
    str
        The same HTML where each ``<svg>…</svg>`` is ``<img src="data:image/svg+xml;base64,…">``
        (its size is the SVG's ``width`` and ``height``, as inline).
    """

    def image(match: re.Match) -> str:
        data = base64.b64encode(match.group(0).encode("utf-8")).decode("ascii")
        return f'<img alt="" src="data:image/svg+xml;base64,{data}">'

    return _INLINE_SVG.sub(image, html)


def breaks_as_characters(html: str) -> str:
    """``html`` with each ``<wbr>`` written as the zero-width space WeasyPrint draws for it.

    WeasyPrint gives a ``<wbr>`` a box of its own (``wbr::before { content: "\\200B" }``) and
    does not go back across inline boxes to break there: a long id in a narrow column was cut
    between two letters instead. As a character of the text the break is Pango's to take. The
    page shows the same characters either way; the HTML keeps its ``<wbr>`` (a copied id has no
    invisible character in it).
    """
    return html.replace("<wbr>", "\u200b")


def _unique_associated_files(document, pdf) -> None:
    """WeasyPrint finisher: list each associated file once in the catalog's ``/AF`` array
    (the PDF/A-3 step of some WeasyPrint versions adds the embedded file twice)."""
    files = pdf.catalog.get("AF")
    if files:
        unique = list(dict.fromkeys(files))
        files.clear()
        files.extend(unique)


def render_pdf(html: str, results_json: bytes, base_url: str | None = None) -> bytes:
    """Print the HTML report to a PDF/A-3b document with ``results.json`` attached.

    Parameters
    ----------
    html : str
        The self-contained HTML report (:func:`hqcert.report.write.render_html`).
    results_json : bytes
        The ``results.json`` document, embedded byte for byte.
    base_url : str, optional
        Base for relative URLs in ``html`` (the report has none; fetching is limited to
        ``data:`` URLs where WeasyPrint allows it).

    Returns
    -------
    bytes
        The PDF. Byte-identical for identical inputs when ``SOURCE_DATE_EPOCH`` is set.

    Raises
    ------
    AnalysisError
        When WeasyPrint cannot be loaded or fails to render.
    """
    weasyprint = _weasyprint()
    moment = source_date().replace(microsecond=0)
    fetcher = _offline_fetcher(weasyprint)
    html_kwargs = {"string": breaks_as_characters(figures_as_images(html)), "base_url": base_url}
    if fetcher is not None:
        html_kwargs["url_fetcher"] = fetcher
    attachment = weasyprint.Attachment(
        string=bytes(results_json),
        name=ATTACHMENT_NAME,
        description="hqcert assessment results (results.json): every number of this report",
        created=moment,
        modified=moment,
        relationship="Data",
    )
    try:
        document = weasyprint.HTML(**html_kwargs)
        return document.write_pdf(
            pdf_variant=PDF_VARIANT,
            attachments=[attachment],
            finisher=_unique_associated_files,
        )
    except Exception as exc:  # WeasyPrint raises many types; the run error names it
        raise AnalysisError(f"PDF rendering failed: {type(exc).__name__}: {exc}") from exc
