"""The bundled example end to end, as a certification team reads it: every check in the PDF with
its result and status, every input file hashed, the verdict with the MHQRM counts and the
shortfalls, the fidelity cards on synthetic data."""

import io
import json

import pypdf
import pytest

from hqcert.cli.main import main
from test_report_pdf import checks_table_rows

ROLES = ("plan", "model", "model table", "uncertainty", "failures", "disturbance levels")
ROLES += ("criteria", "tolerances", "MHQRM table", "reference data")


@pytest.fixture(scope="module")
def example(tmp_path_factory):
    out = tmp_path_factory.mktemp("example")
    code = main(["assess", "--samples", "64", "--quiet", "--output", str(out)])
    results = json.loads((out / "results.json").read_text())
    pdf = pypdf.PdfReader(io.BytesIO((out / "report.pdf").read_bytes()))
    text = "\n".join(page.extract_text() for page in pdf.pages)
    return code, results, text, (out / "index.html").read_text()


@pytest.mark.slow
@pytest.mark.pdf
def test_the_pdf_has_every_check_with_its_result_and_status(example):
    code, results, text, _ = example
    assert code == (0 if results["passed"] else 1)
    rows = checks_table_rows(text, [c["id"] for c in results["checks"]])
    for check in results["checks"]:
        row = rows[check["id"]]
        assert check["status"] in row, (check["id"], row)
        assert ("pass" if check["passed"] else "FAIL") in row, (check["id"], row)


@pytest.mark.slow
def test_every_input_file_is_hashed_with_its_role(example):
    _, results, _, _ = example
    inputs = results["provenance"]["inputs"]
    assert {f["role"] for f in inputs} >= set(ROLES)
    paths = {f["path"] for f in inputs}
    for name in ("hover.yaml", "uncertainty.yaml", "aircraft.yaml", "failures.yaml"):
        assert any(p.endswith(name) for p in paths), name
    for name in ("ads33e.yaml", "cs-fstd-h.yaml", "mhqrm-vtol2135.yaml", "disturbances.yaml"):
        assert f"requirements/{name}" in paths
    assert sum(p.endswith("tables/lift_propeller.csv") for p in paths) == 1
    assert all(len(f["sha256"]) == 64 for f in inputs)


@pytest.mark.slow
def test_verdict_states_the_matrix_and_names_the_shortfalls(example):
    _, results, _, html = example
    verdict = results["verdict"]
    counts = results["mhqrm"]["counts"]
    assert verdict["mhqrm_counts"] == counts
    short = [c["id"] for c in results["checks"] if not c["gate"] and not c["passed"]]
    assert short and [s["id"] for s in verdict["short_checks"]] == short
    assert "transient@rotor-out.r4r" in short
    block = html[html.index('<section id="verdict"') : html.index("</section>")]
    assert f"MHQRM matrix, {sum(counts.values())} cells:" in block
    for check_id in short:
        assert check_id in block
    cards = results["fidelity"]
    assert cards and all(c["origin"] == "synthetic" for c in cards)
    assert verdict["synthetic_fidelity"] == [c["id"] for c in cards]
