"""report.pdf: PDF/A-3b with results.json attached, reproducible under SOURCE_DATE_EPOCH."""

from __future__ import annotations

import io
import json
import re

import pypdf
import pytest

from hqcert.report.pdf import render_pdf
from hqcert.report.write import render_html
from report_results import hand_built_results

pytestmark = [pytest.mark.pdf, pytest.mark.slow]

EPOCH = "1700000000"  # 2023-11-14 22:13:20 UTC


@pytest.fixture(scope="module")
def rendered():
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("SOURCE_DATE_EPOCH", EPOCH)
        results = hand_built_results()
        html = render_html(results)
        results_json = (json.dumps(results.to_dict(), indent=2) + "\n").encode()
        first = render_pdf(html, results_json)
        second = render_pdf(html, results_json)
        patch.setenv("SOURCE_DATE_EPOCH", str(int(EPOCH) + 60))
        later = render_pdf(html, results_json)
    return {"html": html, "json": results_json, "pdf": first, "again": second, "later": later}


@pytest.fixture(scope="module")
def reader(rendered):
    return pypdf.PdfReader(io.BytesIO(rendered["pdf"]))


def test_pdf_is_byte_identical_for_the_same_input_and_epoch(rendered):
    assert rendered["pdf"].startswith(b"%PDF-1.7")
    assert rendered["pdf"] == rendered["again"]
    assert rendered["later"] != rendered["pdf"]  # the dates come from SOURCE_DATE_EPOCH


def test_pages_and_text(reader):
    assert len(reader.pages) >= 1
    width, height = (float(v) for v in reader.pages[0].mediabox[2:])
    assert (round(width), round(height)) == (595, 842)  # A4 in points
    text = "\n".join(page.extract_text() for page in reader.pages)
    assert "FAIL — gated checks failing" in text
    assert "roll-bandwidth-hover" in text and "short-period-cruise" in text
    assert "illustrative boundary, not a regulatory value" in text


def test_results_json_is_attached_byte_for_byte(rendered, reader):
    assert list(reader.attachments) == ["results.json"]
    assert reader.attachments["results.json"] == [rendered["json"]]
    root = reader.trailer["/Root"]
    (spec,) = [a.get_object() for a in root["/AF"]]
    assert spec["/AFRelationship"] == "/Data" and spec["/UF"] == "results.json"
    stream = spec["/EF"]["/F"].get_object()
    assert stream["/Subtype"] == "/application/json"
    assert stream["/Params"]["/ModDate"] == "D:20231114221320Z"


def test_pdf_declares_pdf_a_3b(reader):
    xmp = reader.xmp_metadata
    assert (xmp.pdfaid_part, xmp.pdfaid_conformance) == ("3", "B")
    assert reader.trailer["/Root"]["/OutputIntents"][0].get_object()["/S"] == "/GTS_PDFA1"
    assert reader.metadata["/CreationDate"] == "D:20231114221320Z"
    assert reader.metadata["/ModDate"] == "D:20231114221320Z"
    assert reader.metadata["/Title"] == "hqcert report — hand-built"


def _squeezed(text: str) -> str:
    """PDF text without whitespace (table cells wrap ids across lines)."""
    return re.sub(r"\s+", "", text)


def checks_table_rows(pdf_text: str, check_ids: list[str]) -> dict[str, str]:
    """The text of each check's row of the Checks table, by check id (rows in table order)."""
    text = _squeezed(pdf_text)
    start = text.index("checkcond.criterionvalue")
    positions = []
    for check_id in check_ids:
        found = text.index(check_id, positions[-1] + 1 if positions else start)
        positions.append(found)
    # the last row ends where its reason row or its own section (both "<id>:") starts
    tail = text.find(f"{check_ids[-1]}:", positions[-1] + 1)
    ends = [*positions[1:], tail if tail > 0 else len(text)]
    return {i: text[p:e] for i, p, e in zip(check_ids, positions, ends, strict=True)}


@pytest.mark.pdf
def test_every_check_of_the_pdf_has_its_id_result_and_status(reader):
    text = "\n".join(page.extract_text() for page in reader.pages)
    checks = hand_built_results().to_dict()["checks"]
    rows = checks_table_rows(text, [c["id"] for c in checks])
    for check in checks:
        row = rows[check["id"]]
        assert check["status"] in row, (check["id"], row)
        assert ("pass" if check["passed"] else "FAIL") in row, (check["id"], row)
        assert ("yes" if check["gate"] else "no") in row
