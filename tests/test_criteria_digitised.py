"""The digitised ADS-33E-PRF chart boundaries in ``requirements/ads33e.yaml``, vertex by vertex.

The oracle is ``tests/data/ads33e-digitised.yaml`` (the digitisation as recorded, with statuses).
Levels of points on either side of every vertex and segment are checked against an independent
reading of each polyline: ``x`` interpolated in ``y`` on phase-delay charts (the digitised lines
rise strictly), ``y`` interpolated in ``x`` on quickness charts.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml
from matplotlib.path import Path as MplPath

from hqcert.criteria.library import evaluate, levels, load_criteria
from hqcert.resources import data_dir

ORACLE = yaml.safe_load((Path(__file__).parent / "data" / "ads33e-digitised.yaml").read_text())
BOUNDARIES = {b["id"]: b for b in ORACLE["boundaries"]}
THRESHOLDS = {t["id"]: t for t in ORACLE["thresholds"]}

# digitised boundary -> (criterion id, chart boundary)
CHART_BOUNDARIES = {
    "hover_yaw_bandwidth_TAT_L1_L2": ("ads33e.bandwidth.yaw.hover.tracking", "level_1_2"),
    "hover_yaw_bandwidth_TAT_L2_L3": ("ads33e.bandwidth.yaw.hover.tracking", "level_2_3"),
    "hover_yaw_bandwidth_other_L1_L2": ("ads33e.bandwidth.yaw.hover.other_mte", "level_1_2"),
    "hover_yaw_bandwidth_other_L2_L3": ("ads33e.bandwidth.yaw.hover.other_mte", "level_2_3"),
    "fwd_yaw_bandwidth_air_combat_L1_L2": (
        "ads33e.bandwidth.yaw.forward_flight.tracking",
        "level_1_2",
    ),
    "fwd_yaw_bandwidth_air_combat_L2_L3": (
        "ads33e.bandwidth.yaw.forward_flight.tracking",
        "level_2_3",
    ),
    "hover_yaw_quickness_TAT_L1_L2": ("ads33e.quickness.yaw.hover.tracking", "level_1_2"),
    "hover_yaw_quickness_TAT_L2_L3": ("ads33e.quickness.yaw.hover.tracking", "level_2_3"),
    "hover_yaw_quickness_other_L1_L2": ("ads33e.quickness.yaw.hover.other_mte", "level_1_2"),
    "hover_yaw_quickness_other_L2_L3": ("ads33e.quickness.yaw.hover.other_mte", "level_2_3"),
    "hover_pitch_quickness_TAT_L1_L2": ("ads33e.quickness.pitch.hover", "level_1_2"),
    "hover_pitch_quickness_TAT_L2_L3": ("ads33e.quickness.pitch.hover", "level_2_3"),
    "hover_roll_quickness_TAT_L1_L2": ("ads33e.quickness.roll.hover", "level_1_2"),
    "hover_roll_quickness_TAT_L2_L3": ("ads33e.quickness.roll.hover", "level_2_3"),
}
# the figures' extents where they were read from the image (x_range, y_range)
CHART_RANGES = {
    "ads33e.bandwidth.yaw.hover.tracking": ((0.0, 5.0), (0.0, 0.4)),
    "ads33e.bandwidth.yaw.hover.other_mte": ((0.0, 5.0), (0.0, 0.4)),
    "ads33e.quickness.yaw.hover.tracking": ((0.0, 60.0), (0.0, 2.5)),
    "ads33e.quickness.yaw.hover.other_mte": ((0.0, 60.0), (0.0, 2.5)),
}
CHARTS = sorted({criterion for criterion, _ in CHART_BOUNDARIES.values()})


@pytest.fixture(scope="module")
def library():
    return load_criteria(data_dir("requirements") / "ads33e.yaml")


@pytest.mark.parametrize("boundary_id", sorted(CHART_BOUNDARIES))
def test_chart_boundary_is_the_digitisation_vertex_by_vertex(library, boundary_id):
    criterion_id, name = CHART_BOUNDARIES[boundary_id]
    digitised = BOUNDARIES[boundary_id]
    assert name == {"1/2": "level_1_2", "2/3": "level_2_3"}[digitised["level_boundary"]]
    criterion = library.get(criterion_id)
    boundary = getattr(criterion.chart, name)
    assert [list(p) for p in boundary.points] == digitised["vertices"]
    assert boundary.status == digitised["status"]
    assert criterion.axis == digitised["axis"]


# s-plane oscillation limits: one figure, encoded for pitch and for roll
REGION_BOUNDARIES = {
    "hover_pitch_roll_oscillation_L1_L2": "level_1_2",
    "hover_pitch_roll_oscillation_L2_L3": "level_2_3",
}
OSCILLATION = ("ads33e.oscillation.pitch.hover", "ads33e.oscillation.roll.hover")


def test_every_digitised_boundary_is_encoded():
    heave = {"hover_heave_height_response_L1_L2", "hover_heave_height_response_L2_L3"}
    assert set(BOUNDARIES) == set(CHART_BOUNDARIES) | set(REGION_BOUNDARIES) | heave


@pytest.mark.parametrize("criterion_id", OSCILLATION)
@pytest.mark.parametrize("boundary_id", sorted(REGION_BOUNDARIES))
def test_oscillation_region_is_the_digitisation_vertex_by_vertex(
    library, criterion_id, boundary_id
):
    digitised = BOUNDARIES[boundary_id]
    criterion = library.get(criterion_id)
    boundary = getattr(criterion.region, REGION_BOUNDARIES[boundary_id])
    assert [list(p) for p in boundary.points] == digitised["vertices"]
    assert boundary.status == digitised["status"]
    assert (criterion.kind, criterion.metric.x, criterion.metric.y) == (
        "region",
        "sigma_rad_s",
        "omega_d_rad_s",
    )
    assert criterion.axis in digitised["axis"]  # "pitch_roll"
    assert criterion.status == "illustrative"  # the weakest: the Level 1/2 region


def _far_polygon(points: np.ndarray, closing: list) -> Path:
    """An independent closed polygon of a line: its ends extended 100 units along the end
    segments, closed through the given far corners (matplotlib's point-in-polygon)."""
    start = points[0] + 100 * (points[0] - points[1]) / np.linalg.norm(points[0] - points[1])
    end = points[-1] + 100 * (points[-1] - points[-2]) / np.linalg.norm(points[-1] - points[-2])
    return MplPath(np.vstack([start, points, end, closing]))


@pytest.mark.parametrize("criterion_id", OSCILLATION)
def test_levels_either_side_of_the_oscillation_lines(library, criterion_id):
    criterion = library.get(criterion_id)
    plane = criterion.region
    level_1 = np.asarray(plane.level_1_2.points)
    # Level 1 lies left of (inside) the line that ends below the origin: close it far left
    polygon = _far_polygon(level_1, [[-500.0, -500.0], [-500.0, 500.0]])
    probes = []
    for points in (level_1, np.asarray(plane.level_2_3.points)):
        steps = points[1:] - points[:-1]
        normals = (
            np.column_stack([-steps[:, 1], steps[:, 0]]) / np.linalg.norm(steps, axis=1)[:, None]
        )
        middles = (points[1:] + points[:-1]) / 2
        offset = 1e-3 * normals * plane.spans
        probes += [middles + offset, middles - offset]
    probes = np.vstack(probes)
    in_1 = polygon.contains_points(probes)
    in_2 = probes[:, 0] <= 0.139
    expected = np.where(in_1, 1, np.where(in_2, 2, 3))
    assert set(expected) == {1, 2, 3}
    inputs = {"sigma_rad_s": probes[:, 0], "omega_d_rad_s": probes[:, 1]}
    assert np.array_equal(levels(criterion, inputs), expected)
    scalar = [evaluate(criterion, {"sigma_rad_s": x, "omega_d_rad_s": y}).level for x, y in probes]
    assert scalar == expected.tolist()
    # the sourced Level 2/3 limit: time to double amplitude 5 s
    assert plane.level_2_3.points[0][0] == pytest.approx(np.log(2) / 5, abs=5e-4)


@pytest.mark.parametrize("criterion_id", CHARTS)
def test_criterion_status_is_the_weakest_of_its_digitised_boundaries(library, criterion_id):
    order = ["illustrative", "provisional", "sourced"]
    statuses = [
        BOUNDARIES[b]["status"] for b, (c, _) in CHART_BOUNDARIES.items() if c == criterion_id
    ]
    criterion = library.get(criterion_id)
    assert criterion.status == min(statuses, key=order.index)
    assert criterion.status in criterion.status_note.lower()


@pytest.mark.parametrize("criterion_id", sorted(CHART_RANGES))
def test_chart_ranges_are_those_of_the_figure(library, criterion_id):
    chart = library.get(criterion_id).chart
    assert (chart.x_range, chart.y_range) == CHART_RANGES[criterion_id]


def test_heave_corners_are_the_digitised_regions(library):
    limits = library.get("ads33e.heave.hover").limits
    level_1 = BOUNDARIES["hover_heave_height_response_L1_L2"]
    level_2 = BOUNDARIES["hover_heave_height_response_L2_L3"]
    # Level 1: the corner T <= 5 s, tau <= 0.2 s; Level 2: tau <= 0.3 s for any T
    assert [limits.level_1_2["t_hdot_eq_s"].max, limits.level_1_2["tau_hdot_eq_s"].max] == max(
        level_1["vertices"]
    )
    assert set(limits.level_2_3) == {"tau_hdot_eq_s"}
    assert [np.inf, limits.level_2_3["tau_hdot_eq_s"].max] == level_2["vertices"][-1]
    assert limits.level_1_2["t_hdot_eq_s"].status == level_1["status"] == "sourced"
    assert limits.level_2_3["tau_hdot_eq_s"].status == level_2["status"] == "provisional"
    assert library.get("ads33e.heave.hover").status == "provisional"


@pytest.mark.parametrize(
    ("threshold_id", "criterion_id", "row", "quantity", "side"),
    [
        (
            "hover_yaw_control_power_moderate_agility_L1",
            "ads33e.control_power.yaw.hover",
            "moderate",
            "achievable_rate_deg_s",
            "min",
        ),
        ("hover_yaw_oscillation_damping_L1", "ads33e.mid_term.yaw.hover", None, "zeta", "min"),
        (
            "hover_pitch_roll_cross_coupling_L1_weak",
            "ads33e.coupling.pitch_to_roll.hover.tracking",
            None,
            "off_axis_attitude_ratio",
            "max",
        ),
        (
            "hover_pitch_roll_cross_coupling_L1_weak",
            "ads33e.coupling.roll_to_pitch.hover.tracking",
            None,
            "off_axis_attitude_ratio",
            "max",
        ),
    ],
)
def test_thresholds_are_encoded_with_their_status(
    library, threshold_id, criterion_id, row, quantity, side
):
    threshold = THRESHOLDS[threshold_id]
    criterion = library.get(criterion_id)
    limits = criterion.limits if row is None else criterion.table.rows[row]
    limit = limits.level_1_2[quantity]
    assert getattr(limit, side) == threshold["value"]
    assert {">=": "min", "<=": "max", "<": "max"}[threshold["comparison"]] == side
    assert limit.status == threshold["status"]


def test_roll_control_power_meets_the_flight_test_upper_bound(library):
    """The OH-58D report: the Level 1 roll rate of the limited and aggressive classes is at most
    50 deg/s."""
    bound = THRESHOLDS["hover_roll_control_power_L1_upper_bound_ADS33C"]["value"]
    rows = library.get("ads33e.control_power.roll.hover").table.rows
    for agility in ("limited", "aggressive"):
        assert rows[agility].level_1_2["achievable_rate_deg_s"].min <= bound


# ---------------------------------------------------------------- Levels either side of each line


def _oracle_inside(points: np.ndarray, better: str, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Independent region test of a digitised line (edge included)."""
    if better == "above":
        return y >= np.interp(x, points[:, 0], points[:, 1])
    assert np.all(np.diff(points[:, 1]) > 0), "digitised phase-delay lines rise strictly"
    x_edge = np.interp(y, points[:, 1], points[:, 0])
    return (y <= points[-1, 1]) & (x >= x_edge)


def _probe_pairs(points: np.ndarray, spans: np.ndarray, better: str, step: float):
    """Points just either side of every vertex and every segment midpoint of a polyline."""
    offset = np.array([step * spans[0], 0.0] if better == "below" else [0.0, step * spans[1]])
    anchors = np.vstack([points, (points[1:] + points[:-1]) / 2])
    return anchors + offset, anchors - offset


@pytest.mark.parametrize("boundary_id", sorted(CHART_BOUNDARIES))
def test_levels_either_side_of_every_digitised_line(library, boundary_id):
    criterion_id, name = CHART_BOUNDARIES[boundary_id]
    criterion = library.get(criterion_id)
    chart = criterion.chart
    points = np.asarray(getattr(chart, name).points)
    lines = {n: np.asarray(getattr(chart, n).points) for n in ("level_1_2", "level_2_3")}
    better_side, worse_side = _probe_pairs(points, chart.spans, chart.better, 1e-3)
    probes = np.vstack([better_side, worse_side])
    x, y = probes.T
    keep = np.ones(len(x), dtype=bool)
    for extent in criterion.applies_when.values():
        keep &= (x >= extent.min) & (x <= extent.max)
    x, y = x[keep], y[keep]
    in_1 = _oracle_inside(lines["level_1_2"], chart.better, x, y)
    in_2 = _oracle_inside(lines["level_2_3"], chart.better, x, y)
    expected = np.where(in_1, 1, np.where(in_2, 2, 3))
    # the probes straddle this line in the oracle's reading
    own = _oracle_inside(points, chart.better, x, y)
    n = int(keep[: len(better_side)].sum())
    assert own[:n].all() and not own[n:].any()
    inputs = dict(zip(criterion.inputs, (x, y), strict=True))
    assert np.array_equal(levels(criterion, inputs), expected)
    scalar = [
        evaluate(criterion, dict(zip(criterion.inputs, p, strict=True))).level
        for p in zip(x, y, strict=True)
    ]
    assert scalar == expected.tolist()


def test_requirements_readme_lists_every_ads33e_criterion_with_its_status(library):
    readme = (Path(__file__).parents[1] / "requirements" / "README.md").read_text(encoding="utf-8")
    rows = {}
    for line in readme.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) >= 3 and cells[0].startswith("`") and cells[0].endswith("`"):
            rows[cells[0].strip("`")] = cells[2]
    for criterion in library.criteria:
        assert rows.get(criterion.id) == criterion.status, criterion.id
