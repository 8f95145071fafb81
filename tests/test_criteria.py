"""Tests of the ADS-33E criteria file and of Level / margin evaluation.

Expected numbers of the placeholders and tables are typed in by hand; the digitised chart
boundaries are checked vertex by vertex in ``test_criteria_digitised.py``.
"""

from __future__ import annotations

import copy
import dataclasses

import pydantic
import pytest
import yaml

from hqcert.criteria.library import (
    check_admissible,
    evaluate,
    load_criteria,
)
from hqcert.errors import InputError
from hqcert.levels import level_to_rating
from hqcert.resources import data_dir

# §2 placeholder values: (omega_bw_rad_s, tau_p_s) of the Level 1/2 and Level 2/3 corners.
PITCH = ((1.5, 0.20), (0.8, 0.30))
ROLL = ((2.0, 0.20), (1.0, 0.30))
YAW_OTHER = ((2.0, 0.20), (1.0, 0.30))
BANDWIDTH = {
    "ads33e.bandwidth.pitch.hover.tracking": PITCH,
    "ads33e.bandwidth.pitch.hover.other_mte": PITCH,
    "ads33e.bandwidth.pitch.forward_flight.tracking": PITCH,
    "ads33e.bandwidth.pitch.forward_flight.other_mte": PITCH,
    "ads33e.bandwidth.roll.hover.tracking": ROLL,
    "ads33e.bandwidth.roll.hover.other_mte": ROLL,
    "ads33e.bandwidth.roll.forward_flight.tracking": ROLL,
    "ads33e.bandwidth.roll.forward_flight.other_mte": ROLL,
    "ads33e.bandwidth.yaw.forward_flight.other_mte": YAW_OTHER,
}
# digitised charts (vertices in test_criteria_digitised.py)
DIGITISED = {
    "ads33e.bandwidth.yaw.hover.tracking",
    "ads33e.bandwidth.yaw.hover.other_mte",
    "ads33e.bandwidth.yaw.forward_flight.tracking",
    "ads33e.quickness.pitch.hover",
    "ads33e.quickness.roll.hover",
    "ads33e.quickness.yaw.hover.tracking",
    "ads33e.quickness.yaw.hover.other_mte",
}
# §4: agility -> (Level 1, Level 2/3) minimum achievable rate [deg/s].
CONTROL_POWER = {
    "ads33e.control_power.pitch.hover": {
        "limited": (6.0, 3.0),
        "moderate": (13.0, 6.0),
        "aggressive": (30.0, 13.0),
    },
    "ads33e.control_power.roll.hover": {
        "limited": (21.0, 15.0),
        "moderate": (50.0, 21.0),
        "aggressive": (50.0, 50.0),
    },
    "ads33e.control_power.yaw.hover": {
        "limited": (9.5, 5.0),
        "moderate": (22.0, 9.5),
        "aggressive": (60.0, 22.0),
    },
}
OTHER_IDS = {
    "ads33e.mid_term.pitch.hover",
    "ads33e.mid_term.roll.hover",
    "ads33e.mid_term.yaw.hover",
    "ads33e.oscillation.pitch.hover",
    "ads33e.oscillation.roll.hover",
    "ads33e.heave.hover",
    "ads33e.coupling.pitch_to_roll.hover.tracking",
    "ads33e.coupling.roll_to_pitch.hover.tracking",
}


ADS33E_FILE = data_dir("requirements") / "ads33e.yaml"


@pytest.fixture(scope="module")
def library():
    return load_criteria(ADS33E_FILE)


def bw(omega_bw_rad_s, tau_p_s):
    return {"omega_bw_rad_s": omega_bw_rad_s, "tau_p_s": tau_p_s}


# ---------------------------------------------------------------- the file and its numbers


def test_every_entry_loads_with_source_and_status(library):
    assert set(library.ids) == set(BANDWIDTH) | DIGITISED | set(CONTROL_POWER) | OTHER_IDS
    for criterion in library.criteria:
        assert criterion.source.strip() and criterion.section, criterion.id
        assert criterion.status in {"sourced", "provisional", "illustrative"}
        assert criterion.status_note.strip()
        assert criterion.document in library.documents


def test_default_set_starts_with_the_bundled_ads33e_file(library):
    default = load_criteria()
    assert default.ids[: len(library.ids)] == library.ids
    assert default.files[0] == ADS33E_FILE


@pytest.mark.parametrize("criterion_id", sorted(BANDWIDTH))
def test_bandwidth_charts_are_the_reference_placeholders(library, criterion_id):
    (w_1, t_1), (w_2, t_2) = BANDWIDTH[criterion_id]
    criterion = library.get(criterion_id)
    chart = criterion.chart
    assert criterion.kind == "chart"
    assert (criterion.metric.x, criterion.metric.y) == ("omega_bw_rad_s", "tau_p_s")
    assert chart.better == "below"
    assert criterion.status == "illustrative"
    for boundary, omega, tau in ((chart.level_1_2, w_1, t_1), (chart.level_2_3, w_2, t_2)):
        # vertical at omega from tau_p = 0 to tau, then horizontal at tau to the right edge
        assert boundary.points[:2] == ((omega, 0.0), (omega, tau))
        assert all(y == tau for _, y in boundary.points[1:])
        assert boundary.points[-1][0] == chart.x_range[1]
        assert boundary.status == "illustrative"


def test_yaw_tracking_charts_note_the_textbook_minimum_bandwidth(library):
    hover = library.get("ads33e.bandwidth.yaw.hover.tracking")
    forward = library.get("ads33e.bandwidth.yaw.forward_flight.tracking")
    assert "3.5 rad/s" in hover.chart.level_1_2.note
    assert (hover.status, forward.status) == ("provisional", "illustrative")
    assert forward.chart.level_1_2.points == hover.chart.level_1_2.points
    assert "Padfield" in forward.source
    assert (forward.flight_phase, forward.mte) == ("forward_flight", "tracking")


@pytest.mark.parametrize("criterion_id", sorted(CONTROL_POWER))
def test_control_power_table_is_the_reference_table(library, criterion_id):
    criterion = library.get(criterion_id)
    assert criterion.kind == "table"
    assert criterion.table.row_key == "agility"
    assert criterion.status == "provisional"
    assert set(criterion.table.rows) == set(CONTROL_POWER[criterion_id])
    for agility, (level_1, level_2) in CONTROL_POWER[criterion_id].items():
        row = criterion.table.rows[agility]
        assert row.level_1_2["achievable_rate_deg_s"].min == level_1
        assert row.level_2_3["achievable_rate_deg_s"].min == level_2
        assert row.level_1_2["achievable_rate_deg_s"].status == "provisional"
        assert row.level_2_3["achievable_rate_deg_s"].status == "provisional"


@pytest.mark.parametrize(
    ("criterion_id", "zeta_min", "status"),
    [
        ("ads33e.mid_term.pitch.hover", 0.35, "provisional"),
        ("ads33e.mid_term.roll.hover", 0.35, "provisional"),
        ("ads33e.mid_term.yaw.hover", 0.19, "illustrative"),
    ],
)
def test_mid_term_damping_is_level_1_only(library, criterion_id, zeta_min, status):
    criterion = library.get(criterion_id)
    assert criterion.limits.level_1_2["zeta"].min == zeta_min
    assert criterion.limits.level_1_2["zeta"].status == status
    assert criterion.limits.level_2_3 == {}
    assert criterion.status == status


def test_yaw_damping_applies_above_half_a_radian_per_second(library):
    extent = library.get("ads33e.mid_term.yaw.hover").applies_when["omega_n_rad_s"]
    assert (extent.min, extent.max) == (0.5, None)


def test_heave_limits(library):
    criterion = library.get("ads33e.heave.hover")
    limits = criterion.limits
    assert criterion.status == "provisional"
    assert limits.level_1_2["t_hdot_eq_s"].max == 5.0
    assert limits.level_1_2["tau_hdot_eq_s"].max == 0.20
    assert set(limits.level_2_3) == {"tau_hdot_eq_s"}
    assert limits.level_2_3["tau_hdot_eq_s"].max == 0.30
    assert limits.statuses == ["sourced", "sourced", "provisional"]


@pytest.mark.parametrize("direction", ["pitch_to_roll", "roll_to_pitch"])
def test_coupling_limits(library, direction):
    criterion = library.get(f"ads33e.coupling.{direction}.hover.tracking")
    limits = criterion.limits
    assert limits.level_1_2["off_axis_attitude_ratio"].max == 0.25
    assert limits.level_2_3["off_axis_attitude_ratio"].max == 0.60
    assert criterion.status == "illustrative"
    assert criterion.mte == "tracking"


# ---------------------------------------------------------------- charts


@pytest.mark.parametrize(
    ("point", "level"),
    [((1.51, 0.19), 1), ((1.49, 0.19), 2), ((1.51, 0.21), 2), ((0.79, 0.1), 3)],
)
def test_pitch_hover_other_mte_examples(library, point, level):
    criterion = library.get("ads33e.bandwidth.pitch.hover.other_mte")
    assert evaluate(criterion, bw(*point)).level == level


@pytest.mark.parametrize("criterion_id", sorted(BANDWIDTH))
def test_points_either_side_of_each_bandwidth_boundary(library, criterion_id):
    (w_1, t_1), (w_2, t_2) = BANDWIDTH[criterion_id]
    criterion = library.get(criterion_id)
    eps = 1e-3
    cases = [
        ((w_1 + eps, t_1 / 2), 1),  # right of the Level 1/2 vertical edge
        ((w_1 - eps, t_1 / 2), 2),
        ((5.0, t_1 - eps), 1),  # below the Level 1/2 horizontal edge
        ((5.0, t_1 + eps), 2),
        ((w_2 + eps, t_1 / 2), 2),  # the Level 2/3 vertical edge
        ((w_2 - eps, t_1 / 2), 3),
        ((5.0, t_2 - eps), 2),  # the Level 2/3 horizontal edge
        ((5.0, t_2 + eps), 3),
        ((20.0, 0.0), 1),  # beyond the last vertex the boundary is held constant
    ]
    for point, level in cases:
        assert evaluate(criterion, bw(*point)).level == level, point


@pytest.mark.parametrize("criterion_id", sorted(BANDWIDTH))
def test_bandwidth_margin_on_and_between_boundaries(library, criterion_id):
    (w_1, t_1), (w_2, t_2) = BANDWIDTH[criterion_id]
    criterion = library.get(criterion_id)

    def margin(x, y):
        return evaluate(criterion, bw(x, y)).margin_pct

    assert margin(w_1, t_1 / 2) == pytest.approx(0.0, abs=1e-9)
    assert evaluate(criterion, bw(w_1, t_1)).level == 1  # a boundary belongs to the better Level
    assert evaluate(criterion, bw(w_2, t_2)).level == 2
    assert margin(5.0, t_1) == pytest.approx(0.0, abs=1e-9)
    assert margin(w_2, t_1 / 2) == pytest.approx(-100.0)
    assert margin(5.0, t_2) == pytest.approx(-100.0)
    assert margin(5.0, 0.05) > 0
    assert -100 < margin(5.0, (t_1 + t_2) / 2) < 0
    assert margin(w_2 / 2, t_1 / 2) < -100


def test_bandwidth_margin_value(library):
    # (3.0 rad/s, 0.1 s) on the 6 rad/s x 0.4 s chart: distance to the Level 1/2 edge
    # min(1.5/6, 0.1/0.4) = 0.25, to the Level 2/3 edge min(2.2/6, 0.2/0.4) = 2.2/6.
    criterion = library.get("ads33e.bandwidth.pitch.hover.other_mte")
    expected = 100 * 0.25 / (2.2 / 6 - 0.25)
    assert evaluate(criterion, bw(3.0, 0.1)).margin_pct == pytest.approx(expected)


def test_quickness_is_better_above(library):
    criterion = library.get("ads33e.quickness.pitch.hover")

    def result(delta_deg, q_per_s):
        return evaluate(
            criterion, {"attitude_change_min_deg": delta_deg, "quickness_per_s": q_per_s}
        )

    # the Level 1/2 line has a vertex at (17.5 deg, 1.18 1/s), the Level 2/3 line (17.5, 0.38).
    assert result(17.5, 1.19).level == 1
    assert result(17.5, 1.17).level == 2
    assert result(17.5, 0.39).level == 2
    assert result(17.5, 0.37).level == 3
    on_boundary = result(17.5, 1.18)
    assert (on_boundary.level, on_boundary.margin_pct) == (1, pytest.approx(0.0, abs=1e-9))
    assert result(17.5, 0.38).margin_pct == pytest.approx(-100.0)
    assert result(5.0, 3.0).margin_pct > 100  # far above, next to the chart's left end
    outside = result(4.0, 2.0)
    assert outside.level is None
    assert "attitude_change_min_deg" in outside.reason


def test_undefined_input_gives_no_level(library):
    criterion = library.get("ads33e.bandwidth.roll.hover.tracking")
    for tau in (None, float("nan")):
        result = evaluate(criterion, bw(2.5, tau))
        assert result.level is None
        assert result.margin_pct is None
        assert "tau_p_s" in result.reason
    with pytest.raises(InputError, match="omega_bw_rad_s"):
        evaluate(criterion, {"tau_p_s": 0.1})


# ---------------------------------------------------------------- thresholds and tables


def test_damping_threshold_without_level_2_boundary(library):
    criterion = library.get("ads33e.mid_term.pitch.hover")
    good = evaluate(criterion, {"zeta": 0.42})
    assert good.level == 1
    assert good.margin_pct == pytest.approx(20.0)  # (0.42 - 0.35) / 0.35
    bad = evaluate(criterion, {"zeta": 0.28})
    assert bad.level is None
    assert bad.reason == "not Level 1; Level 2/3 boundary not encoded"
    assert bad.margin_pct == pytest.approx(-20.0)


def test_yaw_damping_range(library):
    criterion = library.get("ads33e.mid_term.yaw.hover")
    assert evaluate(criterion, {"zeta": 0.19, "omega_n_rad_s": 0.5}).level == 1
    assert evaluate(criterion, {"zeta": 0.18, "omega_n_rad_s": 2.0}).level is None
    low = evaluate(criterion, {"zeta": 0.05, "omega_n_rad_s": 0.4})
    assert low.level is None
    assert "omega_n_rad_s" in low.reason
    assert low.margin_pct is None


@pytest.mark.parametrize(
    ("t_hdot_eq_s", "tau_hdot_eq_s", "level", "margin_pct"),
    [
        (4.0, 0.19, 1, 100 * 0.05 / 0.5),  # tau limits: (0.2 - 0.19)/0.2 and (0.3 - 0.19)/0.2
        (5.0, 0.15, 1, 0.0),  # on the T limit
        (4.0, 0.20, 1, 0.0),  # on the Level 1 tau limit
        (1.0, 0.25, 2, -50.0),  # halfway between the tau limits
        (4.0, 0.30, 2, -100.0),  # on the Level 2 tau limit
        (6.0, 0.10, 2, None),  # slow but any T is Level 2
        (60.0, 0.10, 2, None),
        (4.0, 0.31, 3, None),
    ],
)
def test_heave_needs_both_limits_for_level_1(
    library, t_hdot_eq_s, tau_hdot_eq_s, level, margin_pct
):
    criterion = library.get("ads33e.heave.hover")
    result = evaluate(criterion, {"t_hdot_eq_s": t_hdot_eq_s, "tau_hdot_eq_s": tau_hdot_eq_s})
    assert result.level == level
    if margin_pct is not None:
        assert result.margin_pct == pytest.approx(margin_pct, abs=1e-9)
    elif level == 2:
        assert -100 < result.margin_pct < 0
    else:
        assert result.margin_pct < -100


def test_coupling_threshold(library):
    criterion = library.get("ads33e.coupling.pitch_to_roll.hover.tracking")

    def result(ratio):
        return evaluate(criterion, {"off_axis_attitude_ratio": ratio})

    assert (result(0.25).level, result(0.25).margin_pct) == (1, 0.0)
    assert result(0.6).level == 2
    assert result(0.6).margin_pct == pytest.approx(-100.0)
    assert result(0.61).level == 3


def test_control_power_rows(library):
    criterion = library.get("ads33e.control_power.yaw.hover")

    def result(rate, agility="moderate"):
        return evaluate(criterion, {"achievable_rate_deg_s": rate}, row=agility)

    assert (result(22.0).level, result(22.0).margin_pct) == (1, 0.0)
    assert result(15.75).level == 2
    assert result(15.75).margin_pct == pytest.approx(-50.0)
    assert result(9.5).margin_pct == pytest.approx(-100.0)
    assert result(9.4).level == 3
    assert result(9.4, "limited").level == 2  # limited: Level 1 needs 9.5, Level 2 needs 5
    assert result(9.5, "limited").level == 1
    assert result(22.0).row == "moderate"
    with pytest.raises(InputError, match="agility"):
        evaluate(criterion, {"achievable_rate_deg_s": 30.0})
    with pytest.raises(InputError, match="extreme"):
        result(30.0, "extreme")
    with pytest.raises(InputError, match="not a table"):
        evaluate(library.get("ads33e.heave.hover"), {}, row="moderate")


def test_coinciding_boundaries_have_no_margin(library):
    # roll, aggressive agility: Level 1 and Level 2/3 minimum are both 50 deg/s
    criterion = library.get("ads33e.control_power.roll.hover")
    above = evaluate(criterion, {"achievable_rate_deg_s": 55.0}, row="aggressive")
    below = evaluate(criterion, {"achievable_rate_deg_s": 45.0}, row="aggressive")
    assert (above.level, below.level) == (1, 3)
    assert above.margin_pct is None and below.margin_pct is None


# ---------------------------------------------------------------- status, strict, ratings


@pytest.fixture(scope="module")
def sourced(tmp_path_factory):
    """The sourced heave criterion of the VALID file."""
    path = tmp_path_factory.mktemp("sourced") / "criteria.yaml"
    path.write_text(yaml.safe_dump(VALID, sort_keys=False), encoding="utf-8")
    return load_criteria(path).get("test.heave")


def test_strict_refuses_non_sourced(library, sourced):
    illustrative = library.get("ads33e.bandwidth.pitch.hover.other_mte")
    provisional = library.get("ads33e.mid_term.roll.hover")
    with pytest.raises(InputError) as info:
        check_admissible(illustrative, strict=True)
    assert str(info.value) == (
        "criterion ads33e.bandwidth.pitch.hover.other_mte rests on an illustrative boundary; "
        "strict runs refuse it"
    )
    with pytest.raises(InputError, match="rests on a provisional boundary; strict runs refuse"):
        check_admissible(provisional, strict=True)
    check_admissible(sourced, strict=True)
    check_admissible(illustrative, strict=False)


def test_caveats(library, sourced):
    def caveat(criterion_id, values, **kwargs):
        return evaluate(library.get(criterion_id), values, **kwargs).caveat

    assert caveat("ads33e.bandwidth.pitch.hover.tracking", bw(2.0, 0.1)) == (
        "illustrative boundary, not a regulatory value"
    )
    assert caveat("ads33e.mid_term.pitch.hover", {"zeta": 0.5}) == (
        "provisional boundary: single secondary source, verify against the standard"
    )
    assert evaluate(sourced, {"t_hdot_eq_s": 3.0, "tau_hdot_eq_s": 0.1}).caveat is None


def test_result_carries_status_and_values(library):
    result = evaluate(
        library.get("ads33e.heave.hover"), {"t_hdot_eq_s": 3.0, "tau_hdot_eq_s": 0.1, "unused": 1.0}
    )
    assert result.criterion_id == "ads33e.heave.hover"
    assert result.status == "provisional"
    assert result.values == {"t_hdot_eq_s": 3.0, "tau_hdot_eq_s": 0.1}
    assert result.reason is None
    with pytest.raises(dataclasses.FrozenInstanceError):
        result.level = 2
    with pytest.raises(pydantic.ValidationError):
        library.get("ads33e.heave.hover").status = "illustrative"


def test_level_to_rating():
    assert [level_to_rating(level) for level in (1, 2, 3, None)] == ["SAT", "ADQ", "CON", None]
    with pytest.raises(ValueError, match="level"):
        level_to_rating(4)


def test_unknown_id_lists_close_ids(library):
    with pytest.raises(InputError) as info:
        library.get("ads33e.bandwidth.pitch.hover")
    assert "ads33e.bandwidth.pitch.hover.tracking" in str(info.value)
    assert "ads33e.bandwidth.pitch.hover.other_mte" in str(info.value)


# ---------------------------------------------------------------- malformed files

VALID = {
    "schema_version": 1,
    "document": "ADS-33E-PRF",
    "documents": {"ADS-33E-PRF": "Handling Qualities Requirements for Military Rotorcraft"},
    "criteria": [
        {
            "id": "test.bandwidth.pitch",
            "title": "Pitch bandwidth",
            "document": "ADS-33E-PRF",
            "source": "ADS-33E-PRF, bandwidth and phase delay",
            "status": "illustrative",
            "status_note": "placeholder",
            "axis": "pitch",
            "flight_phase": "hover_low_speed",
            "mte": "all_other",
            "kind": "chart",
            "metric": {"name": "bandwidth", "x": "omega_bw_rad_s", "y": "tau_p_s"},
            "chart": {
                "better": "below",
                "x_range": [0.0, 6.0],
                "y_range": [0.0, 0.4],
                "level_1_2": {
                    "status": "illustrative",
                    "points": [[1.5, 0.0], [1.5, 0.2], [6.0, 0.2]],
                },
                "level_2_3": {
                    "status": "illustrative",
                    "points": [[0.8, 0.0], [0.8, 0.3], [6.0, 0.3]],
                },
            },
        },
        {
            "id": "test.heave",
            "title": "Heave",
            "document": "ADS-33E-PRF",
            "source": "ADS-33E-PRF, height response",
            "status": "sourced",
            "status_note": "sourced",
            "axis": "heave",
            "flight_phase": "hover_low_speed",
            "mte": "any",
            "kind": "threshold",
            "metric": {"name": "heave_response", "quantities": ["t_hdot_eq_s", "tau_hdot_eq_s"]},
            "limits": {
                "level_1_2": {
                    "t_hdot_eq_s": {"max": 5.0, "status": "sourced"},
                    "tau_hdot_eq_s": {"max": 0.2, "status": "sourced"},
                },
                "level_2_3": {"tau_hdot_eq_s": {"max": 0.3, "status": "sourced"}},
            },
        },
    ],
}


def _set(path, value):
    def change(data):
        *parents, last = path
        target = data
        for key in parents:
            target = target[key]
        if value is _DELETE:
            del target[last]
        else:
            target[last] = value

    return change


_DELETE = object()
CHART = ("criteria", 0, "chart")


@pytest.mark.parametrize(
    ("change", "field", "message"),
    [
        (
            _set((*CHART, "level_1_2", "points"), [[1.5, 0.0], [1.5, 0.2], [1.0, 0.2]]),
            "criteria.0.chart",
            "level_1_2: x must increase where the boundary runs level",
        ),
        (
            _set((*CHART, "level_2_3", "points"), [[0.8, 0.0], [0.8, 0.1], [6.0, 0.1]]),
            "criteria.0.chart",
            "level_1_2 vertex 1 (1.5, 0.2) lies outside the Level 2 region",
        ),
        (
            _set((*CHART, "level_2_3", "points"), [[2.0, 0.0], [2.0, 0.3], [6.0, 0.3]]),
            "criteria.0.chart",
            "level_1_2 vertex 0 (1.5, 0) lies outside the Level 2 region",
        ),
        (
            _set((*CHART, "level_1_2", "points"), [[1.5, 0.0], [1.5, 0.2], [1.6, 0.1]]),
            "criteria.0.chart",
            "level_1_2: y must not fall along a better: below boundary",
        ),
        (_set(("criteria", 0, "colour"), "red"), "criteria.0.colour", "unknown key"),
        (_set(("criteria", 0, "source"), _DELETE), "criteria.0.source", "required"),
        (_set(("criteria", 0, "source"), "  "), "criteria.0.source", "blank"),
        (_set(("criteria", 0, "status"), "approved"), "criteria.0.status", "sourced"),
        (
            _set((*CHART, "level_1_2", "status"), "certain"),
            "criteria.0.chart.level_1_2.status",
            "illustrative",
        ),
        (_set(("criteria", 0, "status"), "sourced"), "criteria.0", "weakest"),
        (
            _set(("criteria", 1, "limits", "level_2_3", "tau_hdot_eq_s", "max"), 0.15),
            "criteria.1.limits.level_2_3",
            "stricter",
        ),
        (
            _set(
                ("criteria", 1, "limits", "level_2_3", "k_hdot"),
                {"min": 0.5, "status": "sourced"},
            ),
            "criteria.1.limits.level_2_3",
            "not for Level 1",
        ),
        (
            _set(("criteria", 1, "limits", "level_1_2", "t_hdot_eq_s", "min"), 6.0),
            "criteria.1.limits.level_1_2.t_hdot_eq_s",
            "min 6 must be below max 5",
        ),
        (_set(("criteria", 1, "kind"), "chart"), "criteria.1", "needs a 'chart' block"),
        (_set(("criteria", 1, "id"), "test.heave.hover"), None, None),
        (_set(("criteria", 1, "id"), "test.bandwidth.pitch"), "criteria", "repeats"),
        (_set(("criteria", 1, "document"), "MIL-STD-1797A"), "criteria", "not in documents"),
        (_set(("document",), "MIL-F-8785C"), "documents", "main document"),
        (_set(("schema_version",), 2), "schema_version", "1"),
    ],
)
def test_malformed_files_name_file_and_field(tmp_path, change, field, message):
    data = copy.deepcopy(VALID)
    change(data)
    path = tmp_path / "criteria.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    if field is None:  # the control case: a harmless change still loads
        assert load_criteria(path).ids == ("test.bandwidth.pitch", "test.heave.hover")
        return
    with pytest.raises(InputError) as info:
        load_criteria(path)
    assert info.value.file == str(path)
    assert info.value.field == field
    assert message in info.value.message


def test_missing_file_is_an_input_error(tmp_path):
    with pytest.raises(InputError, match="not found"):
        load_criteria(tmp_path / "absent.yaml")
