"""Write the assessment outputs: ``results.json``, ``junit.xml``, ``report.pdf``, ``index.html``
and, with a Monte Carlo study, its CSV files (``mc-*.csv``).

Every output is rendered in memory first; then each is written to a temporary file in the
output folder and the temporary files are renamed into place one after the other. A failure
while rendering (e.g. the PDF) or while writing leaves the folder as it was: no new and no
half-written file (see :func:`write_outputs`).
"""

from __future__ import annotations

import json
import math
import re
from functools import partial
from pathlib import Path

import jinja2
import numpy as np
from markupsafe import Markup

from hqcert.assess.kinds import KINDS
from hqcert.assess.results import AssessmentResults, CheckResult
from hqcert.atomic import all_or_nothing, write_bytes_atomic
from hqcert.formatting import format_number, format_quantity, negligible, unit_of
from hqcert.report.corridor_figures import corridor_svg
from hqcert.report.drawing import draw_all
from hqcert.report.figures import (
    bode_svg,
    chart_svg,
    fidelity_svg,
    histogram_svg,
    level_probability_svg,
    muad_envelope_svg,
    sensitivity_svg,
)
from hqcert.report.junit import junit_xml
from hqcert.report.pdf import render_pdf, source_date

_TEMPLATES = Path(__file__).resolve().parent / "templates"
_AXIS_LABELS = {
    "omega_bw_rad_s": "bandwidth ω_BW [rad/s]",
    "tau_p_s": "phase delay τp [s]",
    "attitude_change_min_deg": "minimum attitude change [deg]",
    "quickness_per_s": "quickness Q [1/s]",
}


def _fmt(value, pattern: str | None = None) -> str:
    """Format a number for the report: with ``pattern`` (``"%+.0f %%"``) as it says, otherwise
    to three significant digits (:func:`hqcert.formatting.format_number`); ``None`` prints as an
    em dash."""
    if pattern is None or value is None or isinstance(value, str):
        return format_number(value)
    if math.isfinite(value) and negligible(value):
        value = 0.0  # "+0", not "+1.7e-38"
    return pattern % value


def _breakable(text) -> Markup:
    """``text`` escaped, with a line-break opportunity after every ``.`` and ``_`` followed by a
    letter (long ids wrap in narrow table cells at their separators, numbers stay whole)."""
    return Markup(re.sub(r"([._])(?=[A-Za-z])", r"\1<wbr>", str(Markup.escape(text))))


def _pci(entry: dict | None) -> str:
    """A probability with its 95 % interval, ``"0.962 [0.948, 0.973]"``; None: an em dash."""
    if entry is None:
        return "—"
    low, high = entry["ci95"]
    return f"{entry['p']:.3f} [{low:.3f}, {high:.3f}]"


def _pci2(entry: dict | None) -> Markup:
    """:func:`_pci` on two lines for narrow table cells (the interval in small print)."""
    if entry is None:
        return Markup("—")
    low, high = entry["ci95"]
    return Markup("{:.3f}<br><small>[{:.3f}, {:.3f}]</small>").format(entry["p"], low, high)


def _p_meet(probability: dict | None, required_level: int) -> dict | None:
    """P(Level ≤ required) of a check's ``probability`` (``{p, ci95, count, n}``) or None."""
    if not probability or not probability.get("probabilities"):
        return None
    return probability["probabilities"]["at_least"][str(required_level)]


def _threshold_boundaries(limits: dict | None, quantity: str) -> dict[str, float] | None:
    """Boundary label → value of the limits on ``quantity`` of a check's criterion (or None)."""
    out = {
        f"{label} {side}": bound
        for label, block in (limits or {}).items()
        for side, bound in block.get(quantity, {}).items()
    }
    return out or None


def _cloud_levels(levels, cloud):
    """The Level codes of the cloud's samples: a large study keeps the values of its first
    samples only, and every sample's Level."""
    if levels is None or cloud is None:
        return levels
    return np.asarray(levels)[: len(cloud)]


def _check_figures(check: CheckResult) -> dict:
    """The figures of one check, as deferred calls (:func:`hqcert.report.drawing.draw_all`):
    Bode plot, HQ chart (with the Monte Carlo cloud when the check has samples), and for a Monte
    Carlo the histograms (threshold criteria) and the sensitivity."""
    figures = {"bode": None, "chart": None, "histograms": [], "sensitivity": None}
    if check.analytic is not None:
        figures["bode"] = partial(
            bode_svg,
            check.analytic,
            f"{check.axis} attitude / pilot input, {check.condition}"
            + (" (as computed, model scale)" if check.similarity else ""),
            identified=check.identified,
        )
    samples = check.samples or {}
    chart = check.chart
    if chart is not None:
        xs = [p[0] for p in check.points] or [0.0]
        ys = [p[1] for p in check.points] or [0.0]
        cloud = None
        if chart["x"] in samples and chart["y"] in samples:
            x, y = (np.asarray(samples[q], dtype=float).ravel() for q in (chart["x"], chart["y"]))
            if x.shape == y.shape:
                cloud = np.column_stack([x, y])
        scale = " at full scale" if check.similarity else ""
        figures["chart"] = partial(
            chart_svg,
            [(label, np.asarray(v)) for label, v in chart["boundaries"].items()],
            check.points,
            x_label=_AXIS_LABELS.get(chart["x"], chart["x"]) + scale,
            y_label=_AXIS_LABELS.get(chart["y"], chart["y"]) + scale,
            x_max=max(chart["x_range"][1], 1.15 * max(xs)),
            y_max=max(chart["y_range"][1], 1.15 * max(ys)),
            title=check.criterion_id,
            caveat=check.caveat,
            cloud=cloud,
            cloud_levels=_cloud_levels(samples.get("levels"), cloud),
        )
    else:
        for quantity, values in samples.items():
            if quantity == "levels":
                continue
            judged = check.values_full_scale or check.values  # the samples are judged values
            nominal = judged.get(quantity) if isinstance(judged, dict) else None
            figures["histograms"].append(
                partial(
                    histogram_svg,
                    quantity,
                    np.asarray(values, dtype=float),
                    unit_of(quantity),
                    _threshold_boundaries(check.limits, quantity),
                    f"{check.id}: {quantity}",
                    nominal=nominal,
                )
            )
    drivers = (check.probability or {}).get("drivers_spearman") or []
    if drivers:
        figures["sensitivity"] = partial(
            sensitivity_svg, drivers, f"{check.id}: parameters driving it"
        )
    return figures


def _monte_carlo_figures(results: AssessmentResults, document: dict) -> dict | None:
    """The study's figures, deferred: Level-probability bars and MUAD envelopes (None without a
    study)."""
    study = document.get("uncertainty")
    if results.uncertainty is None or study is None:
        return None
    rows = [
        (c.id, c.probability["probabilities"], c.required_level, study["confidence"])
        for c in results.checks
        if c.probability and c.probability.get("probabilities")
    ]
    envelopes = []
    for condition, axes in (getattr(results.uncertainty, "envelopes", None) or {}).items():
        for axis, envelope in axes.items():
            envelopes.append(
                {
                    "condition": condition,
                    "axis": axis,
                    "fraction_inside": envelope.get("fraction_inside"),
                    "svg": partial(
                        muad_envelope_svg, envelope, f"{axis}, {condition}: MUAD mismatch"
                    ),
                }
            )
    levels = partial(level_probability_svg, rows) if rows else None
    return {"levels": levels, "envelopes": envelopes}


OUTPUT_FILES = ("results.json", "junit.xml", "report.pdf", "index.html")


def _results_document(results: AssessmentResults, mhqrm=None) -> dict:
    """``results.to_dict()``, with the MHQRM matrix results when given and not already there."""
    document = results.to_dict()
    if mhqrm is None:
        mhqrm = getattr(results, "mhqrm", None)
    if mhqrm is not None and document.get("mhqrm") is None:
        document["mhqrm"] = mhqrm if isinstance(mhqrm, dict) else mhqrm.to_dict()
    return document


def _results_json(document: dict) -> bytes:
    """The ``results.json`` bytes of a results document (indented, no NaN)."""
    return (json.dumps(document, indent=2, allow_nan=False) + "\n").encode("utf-8")


def render_html(
    results: AssessmentResults,
    mhqrm=None,
    *,
    document: dict | None = None,
    workers: int | None = None,
) -> str:
    """The self-contained HTML report (inline SVG figures).

    Parameters
    ----------
    results : AssessmentResults
        The assessment.
    mhqrm : MatrixResults or dict, optional
        MHQRM matrix results (:func:`hqcert.mhqrm.evaluate.evaluate_matrix`); by default
        ``results.mhqrm`` when the results carry one. The report shows the matrix section
        only when present.
    document : dict, optional
        The ``results.json`` document when already built (default: from ``results``).
    workers : int, optional
        Processes drawing the figures (:func:`hqcert.report.drawing.draw_all`; 1: in this
        process); default the CPUs this process may use. The report is the same text either way.
    """
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(_TEMPLATES),
        autoescape=True,
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
    )
    data = document if document is not None else _results_document(results, mhqrm)
    drawn = draw_all(
        {
            "figures": {check.id: _check_figures(check) for check in results.checks},
            "fidelity": {f.id: partial(fidelity_svg, f.to_dict()) for f in results.fidelity},
            "corridor": None
            if results.corridor is None
            else partial(corridor_svg, results.corridor),
            "mc": _monte_carlo_figures(results, data),
        },
        workers,
    )
    env.filters["breakable"] = _breakable
    template = env.get_template("report.html.j2")
    moment = source_date()
    return template.render(
        r=data,
        mhqrm=data.get("mhqrm"),
        figures=drawn["figures"],
        fidelity_figures=drawn["fidelity"],
        corridor_figure=drawn["corridor"],
        mc=drawn["mc"],
        fmt=_fmt,
        value_text=format_quantity,
        pci=_pci,
        pci2=_pci2,
        p_meet=_p_meet,
        renderers={name: k.renderer for name, k in KINDS.items() if k.renderer},
        generated=moment.strftime("%Y-%m-%d %H:%M:%S UTC"),
        created_iso=moment.strftime("%Y-%m-%dT%H:%M:%SZ"),
    )


def render_outputs(results: AssessmentResults, mhqrm=None) -> dict[str, bytes]:
    """Every output file's content, in memory: ``results.json``, ``junit.xml``, ``report.pdf``
    (PDF/A-3b with ``results.json`` attached) and ``index.html``; with a Monte Carlo study
    (``results.uncertainty``) then its CSV files (``UncertaintyResults.csv_files()``:
    ``mc-samples-seed<seed>.csv``, ``mc-metrics-<condition>-seed<seed>.csv``,
    ``mc-levels-seed<seed>.csv``).

    Raises
    ------
    AnalysisError
        When the PDF cannot be rendered.
    """
    document = _results_document(results, mhqrm)
    results_json = _results_json(document)
    html = render_html(results, document=document)
    files = {
        "results.json": results_json,
        "junit.xml": junit_xml(results).encode("utf-8"),
        "report.pdf": render_pdf(html, results_json),
        "index.html": html.encode("utf-8"),
    }
    if results.uncertainty is not None:
        for name, text in results.uncertainty.csv_files().items():
            if name in files:
                raise ValueError(f"Monte Carlo file name {name!r} repeats a report file")
            files[name] = text.encode("utf-8")
    return files


def _write_all_atomic(folder: Path, files: dict[str, bytes]) -> list[Path]:
    """Stage every file in ``folder``, then rename them into place together (or not at all)."""
    with all_or_nothing():
        return [write_bytes_atomic(folder / name, data) for name, data in files.items()]


def write_outputs(results: AssessmentResults, out_dir: str | Path, mhqrm=None) -> list[Path]:
    """Write ``results.json``, ``junit.xml``, ``report.pdf``, ``index.html`` and, with a Monte
    Carlo study, its CSV files into ``out_dir``.

    Everything is rendered in memory first (:func:`render_outputs`); only then are the files
    written, each to a temporary file next to its destination, and renamed into place. An error
    or interruption before the renames leaves ``out_dir`` untouched.

    Parameters
    ----------
    results : AssessmentResults
        The assessment.
    out_dir : path-like
        Output folder, created when missing.
    mhqrm : MatrixResults or dict, optional
        MHQRM matrix results to report (default: ``results.mhqrm`` when present).

    Returns
    -------
    list of pathlib.Path
        The files written, in :data:`OUTPUT_FILES` order, then the Monte Carlo CSV files.
    """
    return _write_all_atomic(Path(out_dir), render_outputs(results, mhqrm))
