"""Report figures: decimation of long curves (extremes kept, within a pixel of the original), the
SVG without matplotlib's empty groups, log ticks as plain numbers, the PDF's figures as images."""

from __future__ import annotations

import base64
import re
import xml.etree.ElementTree as ET
from types import SimpleNamespace

import control
import numpy as np
import pytest
from matplotlib.figure import Figure

from hqcert.metrics.bandwidth import bandwidth
from hqcert.report.decimate import decimate_indices
from hqcert.report.drawing import figure_workers
from hqcert.report.figures import _RC, bode_svg, histogram_svg, unwrap_plain_groups
from hqcert.report.pdf import figures_as_images
from hqcert.report.write import render_html
from report_results import monte_carlo_results

SVG = "{http://www.w3.org/2000/svg}"


def _history(n=60_000, seed=3):
    """A noisy history with three known spikes (index, value)."""
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, 60.0, n)
    y = np.sin(0.7 * t) + 0.05 * rng.standard_normal(n)
    spikes = {7_001: 4.0, 31_337: -3.5, 52_000: 2.5}
    for i, v in spikes.items():
        y[i] = v
    return t, y, spikes


def _columns_of(x, columns, log_x=False):
    """Column of every sample, computed on its own (the truth the decimator is held to)."""
    u = np.log10(x) if log_x else x
    return np.minimum(((u - u[0]) / (u[-1] - u[0]) * columns).astype(int), columns - 1)


@pytest.mark.parametrize("log_x", [False, True])
def test_every_column_keeps_its_min_and_max_and_the_known_spikes(log_x):
    t, y, spikes = _history()
    x = t + 0.01 if log_x else t
    columns = 400
    kept = decimate_indices(x, y, columns, log_x=log_x)
    assert kept.size <= 4 * columns and np.all(np.diff(kept) > 0)
    assert set(spikes) <= set(kept.tolist())
    col = _columns_of(x, columns, log_x)
    for c in np.unique(col):  # on a log axis the first columns hold no sample
        original = y[col == c]
        mine = y[kept][col[kept] == c]
        assert mine.min() == original.min() and mine.max() == original.max(), c


def test_the_decimated_curve_stays_within_the_pixel_column_of_the_original():
    t, y, _ = _history()
    columns = 300
    kept = decimate_indices(t, y, columns)
    drawn = np.interp(t, t[kept], y[kept])  # the decimated polyline at every original sample
    col = _columns_of(t, columns)
    low = np.array([y[col == c].min() for c in range(columns)])
    high = np.array([y[col == c].max() for c in range(columns)])
    assert np.all(drawn >= low[col] - 1e-12) and np.all(drawn <= high[col] + 1e-12)


def _raster(x, y, columns):
    """The curve drawn as a 1-pixel aliased line (every vertex: no path simplification) on an
    axes ``columns`` pixels wide."""
    import matplotlib
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    with matplotlib.rc_context({"path.simplify": False}):
        fig = Figure(figsize=(columns / 100, 1.5), dpi=100)
        canvas = FigureCanvasAgg(fig)
        ax = fig.add_axes((0, 0, 1, 1))
        ax.set_axis_off()
        ax.plot(x, y, lw=1.0, antialiased=False, color="k")
        ax.set_xlim(x[0], x[-1])
        ax.set_ylim(-4.5, 4.5)
        canvas.draw()
        return np.asarray(canvas.buffer_rgba())[..., 0] < 128


def _dilated(mask):
    out = mask.copy()
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            out |= np.roll(np.roll(mask, dy, axis=0), dx, axis=1)
    return out


def test_drawn_at_the_figure_width_the_two_curves_differ_by_at_most_one_pixel():
    t, y, _ = _history()
    columns = 300
    kept = decimate_indices(t, y, columns)
    full, thin = _raster(t, y, columns), _raster(t[kept], y[kept], columns)
    assert full.sum() > 0 and kept.size < t.size / 40
    assert not np.any(full & ~_dilated(thin)) and not np.any(thin & ~_dilated(full))


def test_gaps_stay_gaps_and_short_curves_are_drawn_whole():
    t, y, _ = _history()
    y[5_000:9_000] = np.nan
    kept = decimate_indices(t, y, 200)
    assert {4_999, 9_000} <= set(kept.tolist())  # the curve stops and resumes where it did
    inside = kept[(kept >= 5_000) & (kept < 9_000)]
    assert inside.size >= 1 and np.all(np.isnan(y[inside]))  # the gap is still drawn as one
    assert kept.size < 1_000
    assert np.array_equal(decimate_indices(t[:800], y[:800], 200), np.arange(800))
    # several curves share the kept samples: each one's extremes are kept
    band = np.vstack([y - 1.0, -y])
    both = decimate_indices(t, band, 200)
    assert set(decimate_indices(t, band[1], 200).tolist()) <= set(both.tolist())


def _leaves(svg: str) -> list[tuple]:
    """Every element that is not a group, in document order, with the attributes it inherits
    (those of its ancestor groups other than ``id``)."""
    out = []

    def walk(element, inherited):
        if element.tag == f"{SVG}g":
            own = {k: v for k, v in element.attrib.items() if k != "id"}
            inherited = (*inherited, *sorted(own.items()))
        else:
            out.append((element.tag, tuple(sorted(element.attrib.items())), inherited))
        for child in element:
            walk(child, inherited)

    walk(ET.fromstring(svg), ())
    return out


def _raw_svg(draw) -> str:
    import io

    import matplotlib

    with matplotlib.rc_context(_RC):
        fig = Figure(figsize=(5, 3))
        draw(fig.subplots())
        buffer = io.StringIO()
        fig.savefig(buffer, format="svg", metadata={"Date": None})
    text = buffer.getvalue()
    return text[text.index("<svg") :]


def test_unwrapping_keeps_every_drawn_element_with_what_it_inherits():
    def draw(ax):
        ax.semilogx(np.logspace(-1, 2, 50), np.linspace(0, 1, 50), "o-", label="a")
        patch = ax.axvline(3.0)
        patch.set_gid("mc-boundary-0")  # a group the report looks for
        ax.fill_between([1, 2, 3], [0, 1, 0], color="C1", alpha=0.3)
        ax.legend()

    raw = _raw_svg(draw)
    flat = unwrap_plain_groups(raw)
    assert _leaves(flat) == _leaves(raw)
    assert 'id="mc-boundary-0"' in flat and 'id="line2d_1"' not in flat
    count = lambda s: len(list(ET.fromstring(s).iter()))  # noqa: E731
    assert count(flat) < 0.7 * count(raw)


def test_report_figures_have_fewer_nodes_and_plain_log_tick_labels():
    result = bandwidth(control.tf([3.0], [1.0, 0.0]), delay_s=0.08)
    svg = bode_svg(result, "pitch attitude / pilot input")
    nodes = len(list(ET.fromstring(svg).iter()))
    groups = len(list(ET.fromstring(svg).iter(f"{SVG}g")))
    assert groups < 0.1 * nodes  # matplotlib wraps nearly every element in a group of its own
    assert "mathdefault" not in svg and "<metadata" not in svg
    labels = re.findall(r"<text[^>]*>([^<]*)</text>", svg)
    assert "1" in labels and "10" in labels


def test_the_pdf_gets_each_figure_as_an_image_of_the_same_svg():
    figures = [histogram_svg("zeta", np.linspace(0.2, 0.4, 40), "-", None, f"h{i}") for i in (1, 2)]
    html = f"<p>a</p><figure>{figures[0]}</figure><p>b</p><figure>{figures[1]}</figure>"
    out = figures_as_images(html)
    assert "<svg" not in out and out.startswith("<p>a</p><figure><img")
    sources = re.findall(r'<img alt="" src="data:image/svg\+xml;base64,([^"]+)">', out)
    assert [base64.b64decode(s).decode() for s in sources] == [f.strip() for f in figures]


def test_identified_points_are_one_path_of_dots_at_the_data():
    result = bandwidth(control.tf([3.0], [1.0, 0.0]), delay_s=0.08)
    w = np.logspace(-0.5, 1.5, 200)
    identified = SimpleNamespace(
        omega_rad_s=w,
        gain_db=-20 * np.log10(w) + 9.5,
        phase_deg=-90 - np.degrees(0.08 * w),
        coherence=np.full(w.size, 0.9),
    )
    svg = bode_svg(result, "pitch", identified=identified)
    assert svg.count("<use") < w.size  # tick marks only (101): no element per point
    root = ET.fromstring(svg)
    dots = [p for p in root.iter(f"{SVG}path") if "stroke-linecap: round" in p.get("style", "")]
    assert len(dots) == 2  # gain and phase
    for path in dots:
        numbers = np.array(re.findall(r"-?\d+\.?\d*", path.get("d")), dtype=float).reshape(-1, 4)
        assert numbers.shape[0] == w.size  # one "M x y L x y" per point
        assert np.array_equal(numbers[:, :2], numbers[:, 2:])  # zero length: a round dot
        x = numbers[:, 0]
        # log-spaced frequencies land evenly spaced across the axis
        assert np.allclose(np.diff(x), np.diff(x).mean(), rtol=1e-3, atol=1e-4)
    assert "identified (simulated sweeps)" in svg


def test_the_report_is_the_same_text_drawn_in_worker_processes_or_here(monkeypatch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1700000000")
    results = monte_carlo_results()
    serial = render_html(results, workers=1)
    assert figure_workers(40, 2) == 2 and figure_workers(3) == 1
    assert render_html(results, workers=2) == serial
    assert serial.count("<svg") >= 8
