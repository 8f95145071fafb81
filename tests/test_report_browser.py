"""The HTML report in headless Chromium: it loads without errors and shows its figures.

Skipped only when Chromium is absent outside CI; with ``CI`` set (``.ci/run`` sets it and
installs Debian's ``chromium``) a missing browser fails the test.
"""

from __future__ import annotations

import html as html_lib
import json
import os
import re
import shutil
import subprocess

import numpy as np
import pytest
from matplotlib import image

from hqcert.mhqrm.evaluate import evaluate_matrix
from hqcert.mhqrm.inputs import CellInput, CriterionOutcome
from hqcert.mhqrm.matrix import load_mhqrm
from hqcert.report.write import render_html
from report_results import EVIL, hand_built_results

pytestmark = pytest.mark.browser

# Records script errors, failed resource loads and console errors/warnings from the start, then
# writes them with the rendered size of every <svg> into the DOM after the load event.
PROBE = """<script>
window.__problems = [];
window.addEventListener("error", (e) => {
  const what = e.message || (e.target && (e.target.src || e.target.href)) || "resource";
  window.__problems.push("error: " + what);
}, true);
for (const level of ["error", "warn"]) {
  const original = console[level];
  console[level] = (...args) => {
    window.__problems.push(level + ": " + args.join(" "));
    original.apply(console, args);
  };
}
window.addEventListener("load", () => {
  const svgs = [...document.querySelectorAll("svg")].map((s) => {
    const r = s.getBoundingClientRect();
    return [r.width, r.height];
  });
  const wide = [...document.querySelectorAll("table")]
    .map((t) => [t.className || t.id || "table", t.getBoundingClientRect().width,
                 t.parentElement.clientWidth])
    .filter(([, width, room]) => width > room + 0.5);
  const clipped = [...document.querySelectorAll("td, th")]
    .filter((c) => c.scrollWidth > c.clientWidth + 1)
    .map((c) => c.textContent.slice(0, 60));
  const probe = document.createElement("pre");
  probe.id = "hqcert-probe";
  probe.textContent = JSON.stringify({
    problems: window.__problems,
    svgs: svgs,
    mhqrm_cells: document.querySelectorAll("td.mhqrm-cell").length,
    scripts: document.querySelectorAll("script").length,
    resources: performance.getEntriesByType("resource").map((r) => r.name),
    title: document.title,
    wide_tables: wide,
    clipped_cells: clipped,
  });
  document.body.appendChild(probe);
});
</script>"""


def _chromium() -> str:
    found = shutil.which("chromium") or shutil.which("chromium-browser")
    if found:
        return found
    if os.environ.get("CI"):
        pytest.fail("chromium is not installed but CI is set (.ci/run installs Debian's chromium)")
    pytest.skip("chromium is not installed (Debian package chromium; .ci/run installs it)")


def _run(browser: str, tmp_path, *args: str) -> subprocess.CompletedProcess:
    command = [
        browser,
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-dev-shm-usage",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        f"--user-data-dir={tmp_path / 'profile'}",
        "--enable-logging=stderr",
        "--v=0",
        "--window-size=1280,2000",
        *args,
    ]
    return subprocess.run(command, capture_output=True, text=True, timeout=180, check=False)


@pytest.fixture(scope="module")
def report_html():
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("SOURCE_DATE_EPOCH", "1700000000")
        outcome = CriterionOutcome("mil-f-8785c.phugoid", "provisional", 2)
        matrix = evaluate_matrix(
            load_mhqrm(), {EVIL: "cruise"}, [CellInput(EVIL, "nominal", "light", "NFE", (outcome,))]
        )
        return render_html(hand_built_results(condition=EVIL), matrix)


def _probe(browser: str, tmp_path, page_html: str) -> tuple[dict, subprocess.CompletedProcess]:
    page = tmp_path / "index.html"
    page.write_text(page_html.replace("<head>", "<head>\n" + PROBE, 1), encoding="utf-8")
    run = _run(browser, tmp_path, "--dump-dom", page.as_uri())
    assert run.returncode == 0, run.stderr[-2000:]
    found = re.search(r'<pre id="hqcert-probe">(.*?)</pre>', run.stdout, re.S)
    assert found, f"the probe did not run; stderr: {run.stderr[-2000:]}"
    return json.loads(html_lib.unescape(found.group(1))), run


def test_the_probe_sees_errors(tmp_path):
    browser = _chromium()
    broken = (
        "<!DOCTYPE html><html><head><title>broken</title></head><body>"
        "<script>console.error('boom'); undefinedFunction();</script></body></html>"
    )
    probe, _ = _probe(browser, tmp_path, broken)
    assert probe["problems"][0] == "error: boom"
    assert "undefinedFunction" in probe["problems"][1]


def test_report_loads_without_errors_and_shows_the_figures(report_html, tmp_path):
    browser = _chromium()
    assert "<script" not in report_html  # the report itself runs no script
    probe, run = _probe(browser, tmp_path, report_html)
    assert probe["problems"] == []
    assert probe["resources"] == []  # self-contained: nothing fetched
    assert probe["scripts"] == 1  # the probe only: escaped plan text did not become a script
    assert probe["title"] == "hqcert report — hand-built"
    assert len(probe["svgs"]) == 5  # Bode plot, three HQ charts, the fidelity test card
    for width, height in probe["svgs"]:
        assert width > 100 and height > 100
    assert probe["mhqrm_cells"] == 27
    console = [line for line in run.stderr.splitlines() if "CONSOLE" in line]
    assert not [line for line in console if "Uncaught" in line or "rror" in line], console
    assert "&lt;script&gt;alert" in run.stdout


@pytest.mark.browser
def test_no_table_is_wider_than_its_container_at_1280_px(report_html, tmp_path):
    browser = _chromium()
    probe, _ = _probe(browser, tmp_path, report_html)
    assert probe["wide_tables"] == []  # [class, table width, container width] of the culprits
    assert probe["clipped_cells"] == []


@pytest.mark.browser
def test_the_probe_sees_a_wide_table(tmp_path):
    browser = _chromium()
    cells = "".join(f"<td>column-{i}-{'x' * 30}</td>" for i in range(12))
    page = (
        "<!DOCTYPE html><html><head><title>t</title></head><body style='width:600px'>"
        f"<table><tr>{cells}</tr></table></body></html>"
    )
    probe, _ = _probe(browser, tmp_path, page)
    assert len(probe["wide_tables"]) == 1


def test_screenshot_is_not_blank(report_html, tmp_path):
    browser = _chromium()
    page = tmp_path / "index.html"
    page.write_text(report_html, encoding="utf-8")
    shot = tmp_path / "shot.png"
    run = _run(browser, tmp_path, f"--screenshot={shot}", page.as_uri())
    assert run.returncode == 0 and shot.is_file(), run.stderr[-2000:]
    pixels = image.imread(shot)
    assert pixels.shape[0] >= 1000 and pixels.shape[1] >= 1000
    assert float(np.std(pixels[..., :3])) > 0.05  # text, tables and plots, not a blank page


def test_missing_browser_skips_locally_and_fails_in_ci(monkeypatch):
    monkeypatch.setattr(shutil, "which", lambda name: None)
    monkeypatch.delenv("CI", raising=False)
    with pytest.raises(pytest.skip.Exception):
        _chromium()
    monkeypatch.setenv("CI", "1")
    with pytest.raises(pytest.fail.Exception, match="CI is set"):
        _chromium()
