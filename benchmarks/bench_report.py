"""Writing the bundled example's report: the figures (HTML) and the PDF, the previous way and
the current way in the same run.

Results: the bundled example (``hqcert.resources.example_plan()``) assessed once in this run
with ``--samples`` Monte Carlo samples (default: the plan's), or read from ``--results FILE``
(a pickle this script wrote with the same code; written there when missing).

Previous way, rebuilt here from the current code: every figure's SVG as matplotlib writes it
(every artist and tick in a group of its own, the metadata block, mathtext switched off by a
walk over every artist of the figure), no decimation of long curves, data points as ``"."``
markers (one SVG element each), the figures drawn one after the other in this process, and the
PDF printed from the HTML with the figures inline (WeasyPrint styles every figure element as
HTML) and the tables in the previous print layout (below).

Previous table layout: the PDF of the current HTML without the print rules of
``templates/print-tables.css`` (WeasyPrint's automatic table layout: every cell's content
measured to size the columns) and with each ``<wbr>`` an element of its own (not
:func:`hqcert.report.pdf.breaks_as_characters`).

Current way: :func:`hqcert.report.write.render_html` (figures drawn in a process pool over the
CPUs, :mod:`hqcert.report.drawing`) and :func:`hqcert.report.pdf.render_pdf`.

Prints per way the figures' SVG elements and the wall time of ``render_html`` (figures and
template) and of ``render_pdf``, best of ``--repeat`` runs each, interleaved, and the ratios;
the CPU time of this process too (``time.process_time``: on a shared machine the wall time also
counts the other processes, but the CPU time leaves out the figure workers); then the PDF of the
current HTML in the previous table layout and in the current one (fixed layout, designed column
widths), interleaved, with their ratio; then the whole report stage
(:func:`hqcert.report.write.render_outputs`: JSON, JUnit, PDF, HTML, CSV).

Run: ``python benchmarks/bench_report.py [--samples N] [--results FILE] [--repeat N]``.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import pickle
import re
import time
from pathlib import Path
from unittest import mock

import matplotlib
import matplotlib.text
import numpy as np

from hqcert.report import corridor_figures, figures, flight_figures, pdf, write

_SVG = re.compile(r"<svg\b.*?</svg>", re.S)
_PRINT_TABLES_CSS = (Path(write.__file__).parent / "templates" / "print-tables.css").read_text()


def _previous_svg(fig) -> str:
    """A figure's SVG as the report wrote it before: mathtext off on every text found by a walk
    over the figure, the metadata block, every matplotlib group."""
    for text in fig.findobj(matplotlib.text.Text):
        text.set_parse_math(False)
    buffer = io.StringIO()
    with matplotlib.rc_context(figures._RC):
        fig.savefig(buffer, format="svg", metadata={"Date": None}, bbox_inches="tight")
    text = buffer.getvalue()
    return text[text.index("<svg") :]


def _whole(ax, x, *ys, log_x=False):
    """No decimation: the curves as given."""
    return tuple(np.asarray(a, dtype=float) for a in (x, *ys))


def _markers(ax, x, y, color, *, label=None):
    """Data points as ``"."`` markers, one SVG element each."""
    ax.plot(x, y, ".", color=color, ms=2.5, label=label)


def _previous_tables(html: str) -> str:
    """The HTML as printed before: no print rules for the tables, ``<wbr>`` elements kept."""
    return html.replace(_PRINT_TABLES_CSS, "")


@contextlib.contextmanager
def previous_tables():
    """Print the tables of the report as before (see the module docstring)."""
    with mock.patch.object(pdf, "breaks_as_characters", _previous_tables):
        yield


@contextlib.contextmanager
def previous_way():
    """Draw and print the report as before (see the module docstring)."""
    with contextlib.ExitStack() as stack:
        for module in (figures, flight_figures, corridor_figures):
            stack.enter_context(mock.patch.object(module, "_svg", _previous_svg))
        for module in (figures, flight_figures):
            stack.enter_context(mock.patch.object(module, "decimate", _whole))
        stack.enter_context(mock.patch.object(figures, "_points", _markers))
        stack.enter_context(mock.patch.dict(figures._RC, {"text.parse_math": True}))
        stack.enter_context(mock.patch.object(pdf, "figures_as_images", lambda html: html))
        stack.enter_context(previous_tables())
        yield


def _results(samples: int | None, cache: Path | None):
    if cache is not None and cache.exists():
        return pickle.loads(cache.read_bytes())
    from hqcert.assess.run import run_assessment
    from hqcert.resources import example_plan

    start = time.perf_counter()
    results = run_assessment(example_plan(), samples=samples)
    print(f"assessed the bundled example in {time.perf_counter() - start:.1f} s")
    if cache is not None:
        cache.write_bytes(pickle.dumps(results))
    return results


def _elements(html: str) -> int:
    """Elements of the inline SVG figures (start and empty-element tags)."""
    return sum(len(re.findall(r"<[A-Za-z]", svg)) for svg in _SVG.findall(html))


def _time(function, *args, **kwargs):
    """Wall and CPU seconds (this process) of ``function(*args, **kwargs)``, and its value."""
    wall, cpu = time.perf_counter(), time.process_time()
    out = function(*args, **kwargs)
    return (time.perf_counter() - wall, time.process_time() - cpu), out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--samples", type=int, default=None, help="Monte Carlo samples")
    parser.add_argument("--results", type=Path, default=None, help="results pickle (cache)")
    parser.add_argument("--repeat", type=int, default=2, help="timed runs of each way")
    args = parser.parse_args()

    results = _results(args.samples, args.results)
    document = write._results_document(results)
    results_json = write._results_json(document)
    times = {way: {"html": [], "pdf": []} for way in ("previous", "current")}
    tables = {"previous": [], "current": []}
    elements = {}
    for _ in range(args.repeat):
        for way in ("previous", "current"):
            with previous_way() if way == "previous" else contextlib.nullcontext():
                workers = 1 if way == "previous" else None
                seconds, html = _time(
                    write.render_html, results, document=document, workers=workers
                )
                times[way]["html"].append(seconds)
                elements[way] = _elements(html)
                seconds, _ = _time(pdf.render_pdf, html, results_json)
                times[way]["pdf"].append(seconds)
        for way in ("previous", "current"):
            with previous_tables() if way == "previous" else contextlib.nullcontext():
                seconds, _ = _time(pdf.render_pdf, html, results_json)
            tables[way].append(seconds)
    print(f"{len(_SVG.findall(html))} figures, best of {args.repeat} runs each, interleaved")
    for k, clock in enumerate(("wall", "CPU")):
        best = {w: {part: min(t[k] for t in v) for part, v in p.items()} for w, p in times.items()}
        print(f"{clock} seconds")
        print(f"{'':10s} {'SVG elements':>13s} {'HTML [s]':>9s} {'PDF [s]':>8s} {'both [s]':>9s}")
        for way in ("previous", "current"):
            b = best[way]
            print(
                f"{way:10s} {elements[way]:13d} {b['html']:9.2f} {b['pdf']:8.2f} "
                f"{b['html'] + b['pdf']:9.2f}"
            )
        ratio = {part: best["previous"][part] / best["current"][part] for part in ("html", "pdf")}
        both = sum(best["previous"].values()) / sum(best["current"].values())
        print(f"{clock}: html_speedup {ratio['html']:.2f} pdf_speedup {ratio['pdf']:.2f} ", end="")
        print(f"report_speedup {both:.2f}")
    print(f"elements_ratio {elements['previous'] / elements['current']:.2f}")
    best = {way: [min(t[k] for t in v) for k in (0, 1)] for way, v in tables.items()}
    print("PDF of the current HTML, previous table layout / fixed layout with designed widths:")
    for k, clock in enumerate(("wall", "CPU")):
        previous, current = best["previous"][k], best["current"][k]
        print(f"{clock}: {previous:.2f} s / {current:.2f} s ", end="")
        print(f"table_pdf_speedup {previous / current:.2f}")
    (wall, cpu), files = _time(write.render_outputs, results)
    print(f"report stage (render_outputs, {len(files)} files): {wall:.2f} s wall, {cpu:.2f} s CPU")


if __name__ == "__main__":
    main()
