"""The Monte Carlo part of the report: clouds on the HQ charts, histograms, Level-probability and
sensitivity bars, MUAD envelopes, the study section and the CSV files beside the report."""

from __future__ import annotations

import dataclasses
import io
import re
import xml.etree.ElementTree as ET

import numpy as np
import pandas as pd
import pypdf
import pytest

from hqcert.report.figures import (
    CLOUD_MAX_POINTS,
    chart_svg,
    histogram_svg,
    level_probability_svg,
    muad_envelope_svg,
    sensitivity_svg,
    thin,
)
from hqcert.report.write import OUTPUT_FILES, render_html, render_outputs, write_outputs
from report_results import (
    EVIL,
    MC_PARAMETERS,
    MC_PITCH_UNDEFINED,
    MC_SAMPLES,
    MC_SEED,
    hand_built_results,
    mc_envelope,
    monte_carlo_results,
)

EPOCH = "1700000000"
SVG = "{http://www.w3.org/2000/svg}"
BOUNDARIES = [("Level 1/2", np.array([[1.5, 0.0], [1.5, 0.2], [6.0, 0.2]]))]
CSV_NAMES = [
    f"mc-samples-seed{MC_SEED}.csv",
    f"mc-metrics-hover-seed{MC_SEED}.csv",
    f"mc-levels-seed{MC_SEED}.csv",
]


def _chart(**kwargs) -> str:
    return chart_svg(
        BOUNDARIES,
        [[3.0, 0.1]],
        x_label="bandwidth [rad/s]",
        y_label="phase delay [s]",
        x_max=6.0,
        y_max=0.4,
        title="chart",
        caveat=None,
        **kwargs,
    )


def _groups(svg: str, prefix: str) -> dict[str, ET.Element]:
    """The ``<g>`` elements of an SVG whose id starts with ``prefix``."""
    root = ET.fromstring(svg)
    return {g.get("id"): g for g in root.iter(f"{SVG}g") if g.get("id", "").startswith(prefix)}


def _markers(svg: str) -> dict[str, int]:
    """Dots drawn per Monte Carlo cloud group (one closed subpath per dot)."""
    return {
        k: sum(p.get("d").count("M ") for p in g.iter(f"{SVG}path"))
        for k, g in _groups(svg, "mc-cloud-").items()
    }


def _svgs(html: str) -> list[str]:
    return re.findall(r"<svg.*?</svg>", html, re.S)


def _section(html: str, start: str, end: str) -> str:
    return html[html.index(start) : html.index(end, html.index(start))]


@pytest.fixture(scope="module")
def mc_results():
    return monte_carlo_results()


@pytest.fixture(scope="module")
def mc_html(mc_results):
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("SOURCE_DATE_EPOCH", EPOCH)
        return render_html(mc_results)


@pytest.fixture(scope="module")
def mc_outputs(mc_results):
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("SOURCE_DATE_EPOCH", EPOCH)
        return render_outputs(mc_results)


# --- figures --------------------------------------------------------------------------------


def test_chart_cloud_draws_every_finite_sample_by_level():
    rng = np.random.default_rng(1)
    cloud = rng.normal([3.0, 0.1], [0.5, 0.05], (50, 2))
    cloud[[1, 5, 9], 0] = np.nan
    cloud[9, 1] = np.nan
    levels = np.where(cloud[:, 1] > 0.2, 2, 1).astype(np.int8)
    svg = _chart(cloud=cloud, cloud_levels=levels)
    counts = _markers(svg)
    finite = np.isfinite(cloud).all(axis=1)
    assert sum(counts.values()) == 47
    assert counts["mc-cloud-1"] == int((finite & (levels == 1)).sum())
    assert counts.get("mc-cloud-2", 0) == int((finite & (levels == 2)).sum())
    assert "Monte Carlo, 47 samples" in svg
    # Levels that do not match the cloud row for row (quickness: several points per sample)
    mismatched = _chart(cloud=cloud, cloud_levels=levels[:10])
    assert _markers(mismatched) == {"mc-cloud-all": 47}
    assert "Monte Carlo, 47 points" in mismatched


def test_chart_without_cloud_is_unchanged():
    plain = _chart()
    assert plain == _chart(cloud=None, cloud_levels=None)
    assert _markers(plain) == {} and "Monte Carlo" not in plain


def test_chart_cloud_is_thinned_deterministically_and_widens_the_axes():
    cloud = np.column_stack([np.linspace(1.0, 20.0, 5000), np.full(5000, 0.1)])
    svg = _chart(cloud=cloud)
    assert _markers(svg) == {"mc-cloud-all": CLOUD_MAX_POINTS}
    assert f"5000 samples ({CLOUD_MAX_POINTS} drawn)" in svg
    assert svg == _chart(cloud=cloud)
    ticks = re.findall(r"<text[^>]*>([0-9.]+)</text>", svg)
    assert "20.0" in ticks  # the x axis reaches the cloud's 99th percentile (19.8)
    assert "20.0" not in re.findall(r"<text[^>]*>([0-9.]+)</text>", _chart())
    chosen = thin(5000)
    assert chosen.size == CLOUD_MAX_POINTS and chosen[0] == 0 and chosen[-1] == 4999
    assert np.all(np.diff(chosen) > 0)
    assert np.array_equal(thin(7), np.arange(7))


def test_histogram_draws_the_boundaries_and_names_those_off_scale():
    rng = np.random.default_rng(2)
    values = np.append(rng.normal(0.30, 0.05, 500), [np.nan, np.nan])
    boundaries = {
        "Level 1/2 min": 0.35,
        "Level 1/2 max": 1.30,
        "Level 2/3 min": 0.25,
        "Level 2/3 max": 2.00,
        "Level 3 min": 0.15,
    }
    svg = histogram_svg("zeta", values, "-", boundaries, "damping", nominal=0.30)
    assert set(_groups(svg, "mc-boundary-")) == {"mc-boundary-0", "mc-boundary-2", "mc-boundary-4"}
    for text in ("Level 1/2 min 0.35", "Level 2/3 min 0.25", "Level 3 min 0.15", "nominal 0.3"):
        assert text in svg
    assert "off scale: Level 1/2 max 1.3, Level 2/3 max 2" in svg
    assert "n = 502; 2 undefined" in svg
    assert "zeta [-]" in svg
    assert _groups(histogram_svg("zeta", values, "-", None, "no lines"), "mc-boundary-") == {}
    assert "no defined sample" in histogram_svg("zeta", np.full(4, np.nan), "-", None, "empty")


def test_level_probability_sensitivity_and_envelope_figures(mc_results):
    rows = [
        (c.id, c.probability["probabilities"], c.required_level, 0.95)
        for c in mc_results.checks
        if c.probability and c.probability["probabilities"]
    ]
    bars = level_probability_svg(rows)
    assert "pitch-bandwidth-hover (L ≤ 1)" in bars and "short-period-cruise (L ≤ 1)" in bars
    for label in ("Level 1", "Level 2", "Level 3", "worse than Level 3", "undefined"):
        assert label in bars
    drivers = [("control_laws.sensor_delay_s", -0.9312), ("mass.inertia.iyy_kg_m2", 0.3)]
    sensitivity = sensitivity_svg(drivers, "drivers")
    assert "control_laws.sensor_delay_s" in sensitivity and "-0.93" in sensitivity
    assert "+0.30" in sensitivity
    envelope = muad_envelope_svg(mc_envelope(), "pitch")
    assert "98.8 % of samples inside" in envelope and "MUAD boundaries" in envelope


# --- the report -------------------------------------------------------------------------------


def test_monte_carlo_section_shows_the_study(mc_html, mc_results):
    assert mc_html.count('id="montecarlo"') == 1
    section = _section(mc_html, 'id="montecarlo"', "</section>")
    assert f"{MC_SAMPLES} samples (random design, seed {MC_SEED}, batches of 500" in section
    assert "P(Level &lt;= required) &gt;= 0.95" in section  # the rule, escaped
    for parameter in MC_PARAMETERS:
        assert f"<code>{parameter}</code>" in section
    assert "std_pct = 10<" in section and "low = 0.02, high = 0.06" in section  # as given
    assert "sensor delay &lt;script&gt;" in section and "<script>" not in mc_html
    assert "1.23 %" in section and "exact" in section  # linearity errors
    assert f"mc-samples-seed{MC_SEED}.csv" in section
    assert "no probability: a flown (nonlinear) metric: not sampled" in section
    # the metric summary of results.json: the mean of mode.0.zeta
    mean = mc_results.uncertainty.to_dict()["metrics"]["hover"]["mode.0.zeta"]["mean"]
    assert f"{mean:.4g}" in section
    assert "98.8 % of the samples inside every boundary" in section
    assert len(_svgs(section)) == 2  # Level-probability bars, one MUAD envelope


def test_check_probabilities_appear_formatted(mc_html, mc_results):
    pitch = mc_results.checks[0].probability["probabilities"]
    p1 = pitch["level"]["1"]
    text = f"P(Level 1) = {p1['p']:.3f} [{p1['ci95'][0]:.3f}, {p1['ci95'][1]:.3f}]"
    assert text in mc_html
    assert f"{p1['p']:.3f}" == "0.988"
    meet = pitch["at_least"]["1"]
    assert f"({meet['count']} of {meet['n']} samples)" in mc_html
    assert "meets the confidence 0.95" in mc_html and "below the confidence 0.95" in mc_html
    damping = mc_results.checks[2].probability["probabilities"]["level"]["2"]
    assert f"P(Level 2) = {damping['p']:.3f} [{damping['ci95'][0]:.3f}" in mc_html
    assert "Convergence: converged" in mc_html
    assert "<code>control_laws.sensor_delay_s</code> -0.93" in mc_html
    # the summary table: P(Level ≤ required) with its interval, an em dash without a probability
    summary = _section(mc_html, '<h2 id="checks">Checks</h2>', "</table>")
    assert "<th>P(Level ≤ req.)</th>" in summary
    lo, hi = meet["ci95"]
    assert (
        f'<td class="mc-p">{meet["p"]:.3f}<br><small>[{lo:.3f}, {hi:.3f}]</small></td>' in summary
    )
    assert summary.count('<td class="mc-p">—</td>') == 3  # roll, heave, yaw


def test_clouds_histograms_and_sensitivity_in_the_check_sections(mc_html):
    svgs = _svgs(mc_html)
    # pitch: Bode, chart, sensitivity; roll and yaw: chart; damping: histogram, sensitivity;
    # the study: Level-probability bars and the MUAD envelope
    assert len(svgs) == 9
    clouds = [s for s in svgs if _markers(s)]
    assert len(clouds) == 1
    counts = _markers(clouds[0])
    finite = MC_SAMPLES - len(MC_PITCH_UNDEFINED)
    assert sum(counts.values()) == min(finite, CLOUD_MAX_POINTS)
    assert f"Monte Carlo, {finite} samples ({CLOUD_MAX_POINTS} drawn)" in clouds[0]
    assert set(counts) <= {"mc-cloud-1", "mc-cloud-2", "mc-cloud-3", "mc-cloud-4"}
    histograms = [s for s in svgs if _groups(s, "mc-boundary-")]
    assert len(histograms) == 1
    assert "Level 1/2 min 0.35" in histograms[0] and "Level 3 min 0.15" in histograms[0]
    damping = _section(mc_html, 'id="short-period-cruise-montecarlo"', "metric detail")
    assert len(_svgs(damping)) == 2 and "nominal 0.3" in damping


def test_report_without_uncertainty_has_no_monte_carlo_part(monkeypatch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", EPOCH)
    html = render_html(hand_built_results())
    assert 'id="montecarlo"' not in html and "Monte Carlo" not in html
    assert "P(Level ≤ req.)" not in html and "mc-cloud" not in html
    # a check carrying a probability without a study: its block, no study section
    results = monte_carlo_results()
    html = render_html(dataclasses.replace(results, uncertainty=None))
    assert 'id="montecarlo"' not in html and 'id="pitch-bandwidth-hover-montecarlo"' in html
    assert "meets the confidence —" in html


def test_study_without_envelopes_attribute(monkeypatch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", EPOCH)
    study = monte_carlo_results().uncertainty

    class Bare:  # the interface without ``envelopes``
        to_dict = study.to_dict
        csv_files = study.csv_files

    html = render_html(dataclasses.replace(monte_carlo_results(), uncertainty=Bare()))
    assert 'id="montecarlo"' in html and 'id="montecarlo-muad"' not in html


@pytest.mark.slow
def test_escaped_condition_names(monkeypatch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", EPOCH)
    results = monte_carlo_results(condition=EVIL)
    html = render_html(results)
    assert "<script>" not in html
    assert "<th>&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt; &amp; co</th>" in html
    assert "mc-metrics-script-alert-x-script-co-seed7.csv" in results.uncertainty.csv_files()


@pytest.mark.slow
def test_two_renders_are_byte_identical(mc_html, monkeypatch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", EPOCH)
    assert render_html(monte_carlo_results()) == mc_html  # results built and drawn again


@pytest.mark.browser
def test_browser_loads_the_monte_carlo_report(mc_html, tmp_path):
    from test_report_browser import _chromium, _probe

    browser = _chromium()
    probe, _ = _probe(browser, tmp_path, mc_html)
    assert probe["problems"] == [] and probe["resources"] == []
    assert len(probe["svgs"]) == 9
    for width, height in probe["svgs"]:
        assert width > 100 and height > 50


# --- the files --------------------------------------------------------------------------------


@pytest.mark.slow
def test_csv_files_are_rendered_and_parse_back(mc_outputs, mc_results):
    assert list(mc_outputs) == [*OUTPUT_FILES, *CSV_NAMES]
    study = mc_results.uncertainty
    read = {
        name: pd.read_csv(io.BytesIO(mc_outputs[name]), index_col="sample") for name in CSV_NAMES
    }
    samples = read[CSV_NAMES[0]]
    assert list(samples.columns) == list(MC_PARAMETERS)
    np.testing.assert_array_equal(samples.to_numpy(), study.design.to_numpy())
    metrics = read[CSV_NAMES[1]]
    np.testing.assert_array_equal(metrics.to_numpy(), study.metrics["hover"].to_numpy())
    assert metrics["pitch.tau_p_s"].isna().sum() == len(MC_PITCH_UNDEFINED)
    levels = read[CSV_NAMES[2]]
    pitch, damping = mc_results.checks[0], mc_results.checks[2]
    np.testing.assert_array_equal(levels[pitch.id].to_numpy(), pitch.samples["levels"])
    np.testing.assert_array_equal(levels[damping.id].to_numpy(), damping.samples["levels"])
    assert levels.shape == (MC_SAMPLES, 2)


@pytest.mark.pdf
@pytest.mark.slow
def test_pdf_prints_the_monte_carlo_section(mc_outputs):
    reader = pypdf.PdfReader(io.BytesIO(mc_outputs["report.pdf"]))
    text = "\n".join(page.extract_text() for page in reader.pages)
    assert "Monte Carlo" in text and "Level probabilities" in text
    assert "meets the confidence 0.95" in text
    assert reader.attachments["results.json"] == [mc_outputs["results.json"]]


@pytest.mark.slow
def test_write_outputs_writes_the_csv_files_byte_identically(
    mc_results, mc_outputs, tmp_path, monkeypatch
):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", EPOCH)
    written = write_outputs(mc_results, tmp_path)
    assert [p.name for p in written] == [*OUTPUT_FILES, *CSV_NAMES]
    for path in written:  # a second rendering, byte for byte the first
        assert path.read_bytes() == mc_outputs[path.name], path.name
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted([*OUTPUT_FILES, *CSV_NAMES])


def test_uncertainty_results_csv_files():
    """``UncertaintyResults.csv_files``: the file names and numbers (a shorter Level series, as
    a quickness check's nonlinear samples, is padded with empty fields)."""
    uncertainty = pytest.importorskip("hqcert.assess.uncertainty")
    montecarlo = pytest.importorskip("hqcert.uncertainty.montecarlo")
    from hqcert.uncertainty.spec import UncertaintySpec

    spec = UncertaintySpec(
        seed=11,
        samples=6,
        parameters=(
            {"path": "control_laws.sensor_delay_s", "distribution": "normal", "std": 1e-3},
        ),
    )
    values = np.array([[0.01], [0.02], [0.03], [0.04], [0.05], [0.06]])
    design = montecarlo.Design(("control_laws.sensor_delay_s",), values, (), 11, "sobol")
    frame = pd.DataFrame({"pitch.tau_p_s": [0.1, 0.2, np.nan, 0.4, 0.5, 0.6]})
    frame.index.name = "sample"
    full = np.array([1, 2, 0, 1, 4, 3], dtype=np.int8)
    short = np.array([1, 1, 2], dtype=np.int8)
    checks = {
        "a": uncertainty.CheckProbability("a", "linear", full, None, None, True, (), None),
        "q": uncertainty.CheckProbability("q", "nonlinear", short, None, None, True, (), None),
        "n": uncertainty.CheckProbability("n", "none", None, None, None, None, (), "why"),
    }
    study = uncertainty.UncertaintyResults(
        spec, design, {"hover 1": frame}, {}, checks, uncertainty.RunOptions()
    )
    files = study.csv_files()
    assert list(files) == [
        "mc-samples-seed11.csv",
        "mc-metrics-hover-1-seed11.csv",
        "mc-levels-seed11.csv",
    ]
    read = {k: pd.read_csv(io.StringIO(v), index_col="sample") for k, v in files.items()}
    np.testing.assert_array_equal(read["mc-samples-seed11.csv"].to_numpy(), values)
    np.testing.assert_array_equal(
        read["mc-metrics-hover-1-seed11.csv"].to_numpy(), frame.to_numpy()
    )
    levels = read["mc-levels-seed11.csv"]
    assert list(levels.columns) == ["a", "q"]
    np.testing.assert_array_equal(levels["a"].to_numpy(), full)
    assert levels["q"].iloc[:3].tolist() == [1, 1, 2] and levels["q"].iloc[3:].isna().all()
    assert "\r" not in "".join(files.values())
