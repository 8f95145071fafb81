"""The report's tables on the PDF page: every column as designed, no cell overflowing its column
or cutting a word (WeasyPrint's layout of the printed report, :mod:`table_layout`)."""

from __future__ import annotations

import dataclasses
import re

import pytest
from weasyprint.formatting_structure import boxes

from hqcert.dynamics.corridor import HOVER_REASON, Corridor, CorridorSpeed
from hqcert.mhqrm.evaluate import evaluate_matrix
from hqcert.mhqrm.inputs import CellInput, CriterionOutcome
from hqcert.mhqrm.matrix import load_mhqrm
from hqcert.report.write import render_html
from report_results import hand_built_results, monte_carlo_results
from table_layout import cell_problems, printed

pytestmark = [pytest.mark.pdf, pytest.mark.slow]

#: The longest edge reason the corridor prints (a pusher at its limit with the speed it needs).
LONG_REASON = (
    "cannot trim at 24 m/s: solver did not converge (residual 3.2e-04); limits reached: pusher "
    "pusher_left at 1234.5 rad/s, beyond omega_max 1200 rad/s; lift rotor lift_rotor_front_left "
    "below omega_min"
)


def _corridor() -> Corridor:
    speeds = (
        CorridorSpeed(
            0.0,
            2.5,
            2.5,
            HOVER_REASON,
            HOVER_REASON,
            None,
            "cannot trim wing-borne at 0 m/s: stall",
        ),
        CorridorSpeed(24.0, -12.25, 17.75, LONG_REASON, "stall of wing_main", 3.125, None),
    )
    return Corridor("hand-built-vehicle", speeds, (-20.0, 0.0, 20.0), 0.25, ("wing_main", 15.0))


@pytest.fixture(scope="module")
def report_html():
    """Every table the report has: checks, MHQRM matrix and detail, the Monte Carlo tables, a
    fidelity card, the corridor, modes, settings and provenance."""
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("SOURCE_DATE_EPOCH", "1700000000")
        results = dataclasses.replace(
            monte_carlo_results(envelopes=False),
            fidelity=hand_built_results().fidelity,
            corridor=_corridor(),
        )
        outcome = CriterionOutcome("ads33e.bandwidth.pitch.hover.other_mte", "illustrative", 2)
        matrix = evaluate_matrix(
            load_mhqrm(),
            {"hover": "cruise"},
            [CellInput("hover", "nominal", "light", "NFE", (outcome,))],
        )
        return render_html(results, matrix, workers=1)


def _width_rules(html: str) -> dict[str, float]:
    """``col.<class> { width: N%; }`` of the report's style sheet: class → N."""
    return {
        name: float(width)
        for name, width in re.findall(r"col\.([\w-]+) \{ width: ([\d.]+)%; \}", html)
    }


def test_every_table_has_its_column_widths_within_the_page(report_html):
    widths = _width_rules(report_html)
    tables = re.findall(r"<table\b[^>]*>(.*?)</table>", report_html, re.S)
    assert len(tables) >= 12
    for table in tables:
        group = re.match(r"\s*<colgroup>(.*?)</colgroup>", table, re.S)
        assert group, table[:200]
        cols = re.findall(r"<col( class=\"([\w-]+)\")?( span=\"(\d+)\")?>", group.group(1))
        missing = {name for _, name, _, _ in cols if name and name not in widths}
        assert not missing, f"no width rule in templates/print-tables.css for {missing}"
        given = [widths[name] for _, name, _, _ in cols if name]
        assert all(name or span for _, name, _, span in cols), group.group(0)
        assert sum(given) <= 100, group.group(0)


def test_the_checker_sees_overflow_and_a_cut_word():
    narrow = (
        "<html lang='en'><body><table style='table-layout: fixed; width: 300px'>"
        "<colgroup><col style='width: 10%'><col></colgroup>"
        "<tr><td style='white-space: nowrap'>0.000 [0.000, 0.004]</td>"
        "<td style='overflow-wrap: anywhere'>x</td></tr>"
        "<tr><td style='overflow-wrap: anywhere'>0.000944</td><td>y</td></tr></table></body></html>"
    )
    problems = cell_problems(narrow)
    assert [p.text for p in problems if p.kind == "overflow"] == ["0.000 [0.000, 0.004]"]
    cut = [p.text for p in problems if p.kind == "split word"]
    assert cut and all(text.replace("|", "") in "0.000944" * 2 for text in cut), cut


def test_no_table_cell_overflows_or_cuts_a_word_on_the_page(report_html):
    assert cell_problems(report_html) == []


def test_every_printed_table_is_laid_out_fixed_within_the_page(report_html):
    document = printed(report_html)
    tables = []

    def walk(box, page_width):
        if isinstance(box, boxes.TableBox):
            tables.append(
                (box.element.get("class"), box.style["table_layout"], box.width, page_width)
            )
        for child in getattr(box, "children", ()):
            walk(child, page_width)

    for page in document.pages:
        walk(page._page_box, page._page_box.width)
    assert len(tables) >= 12
    for name, layout, width, page_width in tables:
        assert layout == "fixed", name
        assert width <= page_width, name


def test_the_bundled_report_tables_fit_their_columns():
    """The bundled example's report (16 tables, its real ids, numbers and reasons)."""
    from hqcert.assess.run import run_assessment
    from hqcert.resources import example_plan

    assert cell_problems(render_html(run_assessment(example_plan()))) == []
