"""The report outputs: escaping, the MHQRM section, byte-identical outputs, atomic writing."""

from __future__ import annotations

import json

import pytest

from hqcert import atomic
from hqcert.errors import AnalysisError
from hqcert.mhqrm.evaluate import evaluate_matrix
from hqcert.mhqrm.inputs import CellInput, CriterionOutcome
from hqcert.mhqrm.matrix import load_mhqrm
from hqcert.report import write
from hqcert.report.write import OUTPUT_FILES, render_html, render_outputs, write_outputs
from report_results import EVIL, hand_built_results

EPOCH = "1700000000"  # 2023-11-14 22:13:20 UTC


@pytest.fixture(scope="module")
def results():
    return hand_built_results(condition=EVIL, description=f"plan note {EVIL}")


def _matrix(condition: str):
    outcome = CriterionOutcome("mil-f-8785c.phugoid", "provisional", 2, check_id="phugoid")
    inputs = [
        CellInput(condition, "nominal", "light", "NFE", (outcome,)),
        CellInput(condition, "nominal", "moderate", "LFE", (outcome,)),
    ]
    return evaluate_matrix(load_mhqrm(), {condition: "cruise"}, inputs)


def test_text_from_model_and_plan_files_is_escaped(results, monkeypatch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", EPOCH)
    html = render_html(results, _matrix(EVIL))
    assert "<script>" not in html
    assert "&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt; &amp; co" in html
    assert f"plan note {EVIL}" not in html
    assert html.count("<svg") == 5  # Bode + chart, two charts, fidelity card
    assert '<meta name="dcterms.created" content="2023-11-14T22:13:20Z">' in html


@pytest.mark.slow
def test_mhqrm_section_is_shown_when_present(results, monkeypatch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", EPOCH)
    assert 'id="mhqrm"' not in render_html(results)
    html = render_html(results, _matrix("cruise-40"))
    assert 'id="mhqrm"' in html and "Phase of flight: CRUISE (Example)" in html
    assert html.count('class="mhqrm-cell') == 27
    # nominal / light / NFE: SAT required, Level 2 (ADQ) predicted → red cell
    assert html.count("mhqrm-cell mhqrm-not_compliant") == 1
    # nominal / moderate / LFE: ADQ met, but NFE and OFE not assessed (NOTE 1)
    assert "NOTE 1: more favourable envelope not assessed: NFE, OFE" in html
    assert "cruise minimum ratings (provisional)" in html
    files = render_outputs(results, _matrix("cruise-40"))
    document = json.loads(files["results.json"])
    assert document["mhqrm"]["counts"]["not_compliant"] == 1


@pytest.mark.slow
def test_same_inputs_and_epoch_give_byte_identical_outputs(results, tmp_path, monkeypatch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", EPOCH)
    a = write_outputs(results, tmp_path / "a")
    b = write_outputs(results, tmp_path / "b")
    assert [p.name for p in a] == list(OUTPUT_FILES)
    for first, second in zip(a, b, strict=True):
        assert first.read_bytes() == second.read_bytes(), first.name
    assert "2023-11-14 22:13:20 UTC" in (tmp_path / "a" / "index.html").read_text()
    assert sorted(p.name for p in (tmp_path / "a").iterdir()) == sorted(OUTPUT_FILES)


@pytest.mark.slow
def test_failed_pdf_leaves_no_new_file(results, tmp_path, monkeypatch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", EPOCH)
    out = tmp_path / "out"

    def broken(html, results_json, base_url=None):
        raise AnalysisError("PDF rendering failed: broken on purpose")

    monkeypatch.setattr(write, "render_pdf", broken)
    with pytest.raises(AnalysisError, match="broken on purpose"):
        write_outputs(results, out)
    assert not out.exists()
    # an existing report stays as it was, with no temporary files left behind
    out.mkdir()
    (out / "index.html").write_text("old report")
    with pytest.raises(AnalysisError):
        write_outputs(results, out)
    assert [p.name for p in out.iterdir()] == ["index.html"]
    assert (out / "index.html").read_text() == "old report"


@pytest.mark.slow
def test_failed_write_removes_staged_files(results, tmp_path, monkeypatch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", EPOCH)
    files = render_outputs(results)
    out = tmp_path / "out"
    out.mkdir()
    calls = []
    real_replace = atomic.os.replace

    def replace_then_fail(src, dst):
        calls.append(dst)
        raise OSError("disk full")

    monkeypatch.setattr(atomic.os, "replace", replace_then_fail)
    with pytest.raises(OSError, match="disk full"):
        write._write_all_atomic(out, files)
    monkeypatch.setattr(atomic.os, "replace", real_replace)
    assert len(calls) == 1 and list(out.iterdir()) == []
