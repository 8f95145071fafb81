"""Tests of the MIL-F-8785C cruise criteria, range and Level 3 limits, merged loading, and the
classification of the modes that modal criteria read.

Expected numbers are typed in by hand from the MIL-F-8785C secondary literature cited in
requirements/mil-f-8785c.yaml.
"""

from __future__ import annotations

import copy
import math

import control
import numpy as np
import pytest
import yaml

from hqcert.criteria import modes as classify
from hqcert.criteria.library import evaluate, load_criteria
from hqcert.errors import InputError
from hqcert.metrics.modes import Mode, modes
from hqcert.resources import data_dir

INF = math.inf

# §8, Class I: id -> (categories, {boundary: {quantity: (min, max)}}); a "–" is an absent quantity.
SECTION_8 = {
    "mil-f-8785c.phugoid": (
        ("A", "B", "C"),
        {
            "level_1_2": {"zeta": (0.04, None)},
            "level_2_3": {"zeta": (0.0, None)},
            "level_3": {"t_double_s": (55.0, None)},
        },
    ),
    "mil-f-8785c.short_period.cat_a_c": (
        ("A", "C"),
        {
            "level_1_2": {"zeta": (0.35, 1.30)},
            "level_2_3": {"zeta": (0.25, 2.00)},
            "level_3": {"zeta": (0.15, None)},
        },
    ),
    "mil-f-8785c.short_period.cat_b": (
        ("B",),
        {
            "level_1_2": {"zeta": (0.30, 2.00)},
            "level_2_3": {"zeta": (0.20, 2.00)},
            "level_3": {"zeta": (0.15, None)},
        },
    ),
    "mil-f-8785c.roll_mode.cat_a_c": (
        ("A", "C"),
        {
            "level_1_2": {"tau_r_s": (None, 1.0)},
            "level_2_3": {"tau_r_s": (None, 1.4)},
            "level_3": {"tau_r_s": (None, 10.0)},
        },
    ),
    "mil-f-8785c.roll_mode.cat_b": (
        ("B",),
        {
            "level_1_2": {"tau_r_s": (None, 1.4)},
            "level_2_3": {"tau_r_s": (None, 3.0)},
            "level_3": {"tau_r_s": (None, 10.0)},
        },
    ),
    "mil-f-8785c.spiral.cat_a_c": (
        ("A", "C"),
        {
            "level_1_2": {"t_double_s": (12.0, None)},
            "level_2_3": {"t_double_s": (8.0, None)},
            "level_3": {"t_double_s": (4.0, None)},
        },
    ),
    "mil-f-8785c.spiral.cat_b": (
        ("B",),
        {
            "level_1_2": {"t_double_s": (20.0, None)},
            "level_2_3": {"t_double_s": (8.0, None)},
            "level_3": {"t_double_s": (4.0, None)},
        },
    ),
}


def _dutch_roll(category, zeta, zeta_omega_n_rad_s, omega_n_rad_s):
    """A Dutch-roll row: minimum zeta_d / zeta_d omega_d / omega_d; Levels 2 and 3 are shared."""
    return (
        (category,),
        {
            "level_1_2": {
                "zeta": (zeta, None),
                "zeta_omega_n_rad_s": (zeta_omega_n_rad_s, None),
                "omega_n_rad_s": (omega_n_rad_s, None),
            },
            "level_2_3": {
                "zeta": (0.02, None),
                "zeta_omega_n_rad_s": (0.05, None),
                "omega_n_rad_s": (0.4, None),
            },
            "level_3": {"zeta": (0.0, None), "omega_n_rad_s": (0.4, None)},  # zeta omega_n: "–"
        },
    )


SECTION_8["mil-f-8785c.dutch_roll.cat_a"] = _dutch_roll("A", 0.19, 0.35, 1.0)
SECTION_8["mil-f-8785c.dutch_roll.cat_b"] = _dutch_roll("B", 0.08, 0.15, 0.4)
SECTION_8["mil-f-8785c.dutch_roll.cat_c"] = _dutch_roll("C", 0.08, 0.15, 1.0)
MIL_FILE = data_dir("requirements") / "mil-f-8785c.yaml"
ADS_FILE = data_dir("requirements") / "ads33e.yaml"
APPLICANT_FILE = data_dir("requirements") / "applicant-assumptions.yaml"


@pytest.fixture(scope="module")
def library():
    return load_criteria(MIL_FILE)


# ---------------------------------------------------------------- the file and its numbers


def test_file_holds_the_section_8_table(library):
    assert set(library.ids) == set(SECTION_8)
    assert library.document == "MIL-F-8785C"
    assert set(library.documents) == {"MIL-F-8785C", "HQ-secondary"}
    for criterion_id, (categories, boundaries) in SECTION_8.items():
        criterion = library.get(criterion_id)
        assert criterion.document == "MIL-F-8785C"
        assert criterion.source == "HQ-secondary"
        assert criterion.status == "provisional"
        assert "provisional" in criterion.status_note
        assert (criterion.flight_phase, criterion.mte, criterion.kind) == (
            "forward_flight",
            "any",
            "threshold",
        )
        assert criterion.categories == categories
        for name, expected in boundaries.items():
            encoded = getattr(criterion.limits, name)
            assert {q: (limit.min, limit.max) for q, limit in encoded.items()} == expected, (
                criterion_id,
                name,
            )
        assert set(criterion.limits.statuses) == {"provisional"}


def test_metric_names_are_the_mode_classifiers(library):
    for criterion in library.criteria:
        assert callable(getattr(classify, criterion.metric.name)), criterion.id


# ---------------------------------------------------------------- Levels either side of each limit

EPS = 1e-3
CASES = {
    "mil-f-8785c.phugoid": [
        ({"zeta": 0.04 + EPS, "t_double_s": INF}, 1),
        ({"zeta": 0.04 - EPS, "t_double_s": INF}, 2),
        ({"zeta": 0.0, "t_double_s": INF}, 2),  # a limit belongs to the better Level
        ({"zeta": -EPS, "t_double_s": 55.0 + EPS}, 3),
        ({"zeta": -EPS, "t_double_s": 55.0}, 3),
        ({"zeta": -EPS, "t_double_s": 55.0 - EPS}, None),
    ],
    "mil-f-8785c.short_period.cat_a_c": [
        ({"zeta": 0.35 + EPS}, 1),
        ({"zeta": 0.35 - EPS}, 2),
        ({"zeta": 1.30 - EPS}, 1),
        ({"zeta": 1.30 + EPS}, 2),
        ({"zeta": 0.25 + EPS}, 2),
        ({"zeta": 0.25 - EPS}, 3),
        ({"zeta": 2.00 - EPS}, 2),
        ({"zeta": 2.00 + EPS}, 3),  # Level 3 has no upper limit
        ({"zeta": 0.15 + EPS}, 3),
        ({"zeta": 0.15 - EPS}, None),
    ],
    "mil-f-8785c.short_period.cat_b": [
        ({"zeta": 0.30 + EPS}, 1),
        ({"zeta": 0.30 - EPS}, 2),
        ({"zeta": 2.00 - EPS}, 1),
        ({"zeta": 2.00 + EPS}, 3),  # Level 1 and Level 2 share the 2.00 upper limit
        ({"zeta": 0.20 + EPS}, 2),
        ({"zeta": 0.20 - EPS}, 3),
        ({"zeta": 0.15 + EPS}, 3),
        ({"zeta": 0.15 - EPS}, None),
    ],
    "mil-f-8785c.roll_mode.cat_a_c": [
        ({"tau_r_s": 1.0 - EPS}, 1),
        ({"tau_r_s": 1.0 + EPS}, 2),
        ({"tau_r_s": 1.4 - EPS}, 2),
        ({"tau_r_s": 1.4 + EPS}, 3),
        ({"tau_r_s": 10.0 - EPS}, 3),
        ({"tau_r_s": 10.0 + EPS}, None),
        ({"tau_r_s": INF}, None),  # a roll mode that does not subside
    ],
    "mil-f-8785c.roll_mode.cat_b": [
        ({"tau_r_s": 1.4 - EPS}, 1),
        ({"tau_r_s": 1.4 + EPS}, 2),
        ({"tau_r_s": 3.0 - EPS}, 2),
        ({"tau_r_s": 3.0 + EPS}, 3),
        ({"tau_r_s": 10.0 - EPS}, 3),
        ({"tau_r_s": 10.0 + EPS}, None),
    ],
    "mil-f-8785c.spiral.cat_a_c": [
        ({"t_double_s": INF}, 1),  # a stable spiral never doubles
        ({"t_double_s": 12.0 + EPS}, 1),
        ({"t_double_s": 12.0 - EPS}, 2),
        ({"t_double_s": 8.0 + EPS}, 2),
        ({"t_double_s": 8.0 - EPS}, 3),
        ({"t_double_s": 4.0 + EPS}, 3),
        ({"t_double_s": 4.0 - EPS}, None),
    ],
    "mil-f-8785c.spiral.cat_b": [
        ({"t_double_s": 20.0 + EPS}, 1),
        ({"t_double_s": 20.0 - EPS}, 2),
        ({"t_double_s": 8.0 + EPS}, 2),
        ({"t_double_s": 8.0 - EPS}, 3),
        ({"t_double_s": 4.0 + EPS}, 3),
        ({"t_double_s": 4.0 - EPS}, None),
    ],
}


def dutch_roll_cases(zeta_1, zeta_omega_1, omega_1):
    """Each quantity either side of each of its limits, the others well inside Level 1."""
    base = {"zeta": 0.5, "zeta_omega_n_rad_s": 1.0, "omega_n_rad_s": 2.0}

    def at(quantity, value):
        return {**base, quantity: value}

    return [
        (base, 1),
        (at("zeta", zeta_1 + EPS), 1),
        (at("zeta", zeta_1 - EPS), 2),
        (at("zeta", 0.02 + EPS), 2),
        (at("zeta", 0.02 - EPS), 3),
        (at("zeta", EPS), 3),
        (at("zeta", -EPS), None),
        (at("zeta_omega_n_rad_s", zeta_omega_1 + EPS), 1),
        (at("zeta_omega_n_rad_s", zeta_omega_1 - EPS), 2),
        (at("zeta_omega_n_rad_s", 0.05 + EPS), 2),
        (at("zeta_omega_n_rad_s", 0.05 - EPS), 3),
        (at("zeta_omega_n_rad_s", EPS), 3),  # "–": no Level 3 limit on zeta omega_n
        (at("omega_n_rad_s", omega_1 + EPS), 1),
        (at("omega_n_rad_s", omega_1 - EPS), 2 if omega_1 > 0.4 else None),
        (at("omega_n_rad_s", 0.4 + EPS), 2 if omega_1 > 0.4 else 1),
        (at("omega_n_rad_s", 0.4 - EPS), None),  # below the Level 2 and Level 3 limit 0.4
    ]


CASES["mil-f-8785c.dutch_roll.cat_a"] = dutch_roll_cases(0.19, 0.35, 1.0)
CASES["mil-f-8785c.dutch_roll.cat_b"] = dutch_roll_cases(0.08, 0.15, 0.4)
CASES["mil-f-8785c.dutch_roll.cat_c"] = dutch_roll_cases(0.08, 0.15, 1.0)


def test_every_criterion_has_cases():
    assert set(CASES) == set(SECTION_8)


@pytest.mark.parametrize("criterion_id", sorted(CASES))
def test_points_either_side_of_each_limit(library, criterion_id):
    criterion = library.get(criterion_id)
    for values, level in CASES[criterion_id]:
        result = evaluate(criterion, values)
        assert result.level == level, values
        if level is None:
            assert result.reason == "worse than Level 3: outside the Level 3 limits"
        else:
            assert result.reason is None


def test_short_period_damping_is_a_range(library):
    criterion = library.get("mil-f-8785c.short_period.cat_a_c")

    def result(zeta):
        return evaluate(criterion, {"zeta": zeta})

    too_high = result(1.5)
    assert too_high.level == 2
    assert too_high.margin_pct < 0
    assert result(1.30).margin_pct == pytest.approx(0.0, abs=1e-9)
    assert result(0.35).margin_pct == pytest.approx(0.0, abs=1e-9)
    assert result(2.00).margin_pct == pytest.approx(-100.0)
    assert result(0.25).margin_pct == pytest.approx(-100.0)
    # upper side nearest: (1.30 - 0.8) / (2.00 - 1.30); lower side nearest: (0.5 - 0.35) / 0.10
    assert result(0.8).margin_pct == pytest.approx(100 * 0.5 / 0.7)
    assert result(0.5).margin_pct == pytest.approx(150.0)
    # Category B: Level 1 and Level 2 share the upper limit 2.00, no margin between them there
    assert evaluate(library.get("mil-f-8785c.short_period.cat_b"), {"zeta": 1.9}).margin_pct is None


def test_dutch_roll_needs_all_three_limits(library):
    criterion = library.get("mil-f-8785c.dutch_roll.cat_a")

    def level(zeta, omega_n_rad_s):
        values = classify.mode_quantities(_oscillatory(zeta, omega_n_rad_s))
        return evaluate(criterion, values).level

    assert level(0.25, 2.0) == 1  # 0.25 >= 0.19, 0.5 >= 0.35, 2.0 >= 1.0
    assert level(0.20, 1.5) == 2  # zeta and omega_n pass, zeta omega_n = 0.30 < 0.35
    assert level(0.10, 4.0) == 2  # zeta omega_n = 0.40 passes, zeta < 0.19
    assert level(0.40, 0.9) == 2  # zeta and zeta omega_n = 0.36 pass, omega_n < 1.0
    assert level(0.01, 6.0) == 3  # zeta < 0.02 although zeta omega_n = 0.06 >= 0.05
    assert level(0.0, 6.0) == 3  # Level 3: zeta >= 0, no zeta omega_n limit
    assert level(-0.01, 6.0) is None


def test_infinite_values_are_values_for_thresholds_only(library):
    spiral = evaluate(library.get("mil-f-8785c.spiral.cat_b"), {"t_double_s": INF})
    assert (spiral.level, spiral.margin_pct, spiral.reason) == (1, None, None)
    nan = evaluate(library.get("mil-f-8785c.spiral.cat_b"), {"t_double_s": math.nan})
    assert nan.level is None and "t_double_s" in nan.reason
    chart = load_criteria().get("ads33e.bandwidth.pitch.hover.other_mte")
    result = evaluate(chart, {"omega_bw_rad_s": INF, "tau_p_s": 0.1})
    assert result.level is None and result.reason == "input undefined: omega_bw_rad_s"


def test_phugoid_margin_ignores_level_3(library):
    criterion = library.get("mil-f-8785c.phugoid")
    assert evaluate(criterion, {"zeta": 0.08, "t_double_s": INF}).margin_pct == pytest.approx(
        100.0
    )  # (0.08 - 0.04) / (0.04 - 0)
    unstable = evaluate(criterion, {"zeta": -0.02, "t_double_s": 60.0})
    assert unstable.level == 3
    assert unstable.margin_pct == pytest.approx(-150.0)


# ---------------------------------------------------------------- range and Level 3 limits in files

VALID = {
    "schema_version": 1,
    "document": "MIL-F-8785C",
    "documents": {"MIL-F-8785C": "Flying Qualities of Piloted Airplanes"},
    "criteria": [
        {
            "id": "test-doc.short_period",
            "title": "Short period",
            "document": "MIL-F-8785C",
            "source": "MIL-F-8785C secondary literature",
            "status": "provisional",
            "status_note": "provisional",
            "axis": "pitch",
            "flight_phase": "forward_flight",
            "mte": "any",
            "categories": ["A", "C"],
            "kind": "threshold",
            "metric": {"name": "short_period", "quantities": ["zeta"]},
            "limits": {
                "level_1_2": {"zeta": {"min": 0.35, "max": 1.3, "status": "provisional"}},
                "level_2_3": {"zeta": {"min": 0.25, "max": 2.0, "status": "provisional"}},
                "level_3": {"zeta": {"min": 0.15, "status": "provisional"}},
            },
        }
    ],
}
LIMITS = ("criteria", 0, "limits")


def _write(tmp_path, data, name="criteria.yaml"):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return path


@pytest.mark.parametrize(
    ("path", "value", "field", "message"),
    [
        (
            (*LIMITS, "level_1_2", "zeta", "min"),
            1.3,
            "criteria.0.limits.level_1_2.zeta",
            "below max",
        ),
        ((*LIMITS, "level_2_3", "zeta", "max"), 1.2, "criteria.0.limits.level_2_3", "stricter"),
        (
            (*LIMITS, "level_1_2", "zeta"),
            {"min": 0.35, "status": "provisional"},
            "criteria.0.limits.level_2_3",
            "the Level 2 limit has a max and the Level 1 limit has none",
        ),
        ((*LIMITS, "level_3", "zeta", "min"), 0.3, "criteria.0.limits.level_3", "stricter"),
        (
            (*LIMITS, "level_3", "zeta", "max"),
            1.5,
            "criteria.0.limits.level_3",
            "Level 3 max 1.5 is stricter than the Level 2 max 2",
        ),
        ((*LIMITS, "level_2_3"), {}, "criteria.0.limits.level_3", "need a Level 2/3 boundary"),
        (
            (*LIMITS, "level_3", "zeta", "status"),
            "illustrative",
            "criteria.0",
            "weakest",
        ),
        (
            (*LIMITS, "level_3", "tau_r_s"),
            {"max": 10.0, "status": "provisional"},
            "criteria.0",
            "not metric inputs",
        ),
        (("criteria", 0, "categories"), ["A", "A"], "criteria.0.categories", "repeat"),
        (("criteria", 0, "categories"), ["D"], "criteria.0.categories.0", "'A', 'B' or 'C'"),
    ],
)
def test_malformed_range_and_level_3_limits(tmp_path, path, value, field, message):
    data = copy.deepcopy(VALID)
    *parents, last = path
    target = data
    for key in parents:
        target = target[key]
    target[last] = value
    file = _write(tmp_path, data)
    with pytest.raises(InputError) as info:
        load_criteria(file)
    assert info.value.file == str(file)
    assert info.value.field == field
    assert message in info.value.message


def test_valid_range_file_loads(tmp_path):
    criterion = load_criteria(_write(tmp_path, VALID)).get("test-doc.short_period")
    assert criterion.categories == ("A", "C")
    assert evaluate(criterion, {"zeta": 1.5}).level == 2


# ---------------------------------------------------------------- loading several files


def test_default_is_the_whole_requirements_set_with_unique_ids():
    merged = load_criteria()
    ads, mil = load_criteria(ADS_FILE), load_criteria(MIL_FILE)
    applicant = load_criteria(APPLICANT_FILE)
    assert merged.files == (ADS_FILE, MIL_FILE, APPLICANT_FILE)
    assert (ads.files, mil.files) == ((ADS_FILE,), (MIL_FILE,))
    assert merged.ids == ads.ids + mil.ids + applicant.ids
    assert len(set(merged.ids)) == len(merged.ids)
    assert set(merged.documents) == {
        *("ADS-33E-PRF", "MIL-F-8785C", "HQ-secondary", "applicant", "disturbances.yaml")
    }
    assert {c.status for c in applicant.criteria} == {"illustrative"}
    assert merged.document == "ADS-33E-PRF"
    assert merged.get("mil-f-8785c.spiral.cat_b") == mil.get("mil-f-8785c.spiral.cat_b")
    assert merged.get("ads33e.heave.hover") == ads.get("ads33e.heave.hover")
    assert load_criteria([MIL_FILE]).ids == load_criteria(str(MIL_FILE)).ids == mil.ids
    assert load_criteria([MIL_FILE, ADS_FILE]).ids == mil.ids + ads.ids


def test_duplicate_id_across_files_names_the_file(tmp_path):
    other = copy.deepcopy(VALID)
    other["document"] = other["criteria"][0]["document"] = "TEST"
    other["documents"] = {"TEST": "a test document"}
    other["criteria"][0]["id"] = "mil-f-8785c.phugoid"
    file = _write(tmp_path, other)
    with pytest.raises(InputError) as info:
        load_criteria([MIL_FILE, file])
    assert info.value.file == str(file)
    assert info.value.field == "criteria.0.id"
    assert "'mil-f-8785c.phugoid' is already defined in" in info.value.message
    assert str(MIL_FILE) in info.value.message
    with pytest.raises(InputError, match="already defined"):
        load_criteria([MIL_FILE, MIL_FILE])


def test_conflicting_document_text_names_the_file(tmp_path):
    other = copy.deepcopy(VALID)
    other["documents"]["MIL-F-8785C"] = "a different edition"
    file = _write(tmp_path, other)
    with pytest.raises(InputError) as info:
        load_criteria([MIL_FILE, file])
    assert (info.value.file, info.value.field) == (str(file), "documents.MIL-F-8785C")


def test_errors_in_one_of_several_files_name_that_file(tmp_path):
    with pytest.raises(InputError) as info:
        load_criteria([ADS_FILE, tmp_path / "absent.yaml"])
    assert info.value.file == str(tmp_path / "absent.yaml")
    with pytest.raises(InputError, match="no criteria files"):
        load_criteria([])


# ---------------------------------------------------------------- mode classification

LONGITUDINAL = ("u", "w", "q", "theta")
LATERAL = ("v", "p", "r", "phi", "psi")
STATES = LONGITUDINAL + LATERAL
# known modes of the block-diagonal cruise model: (zeta, omega_n) of the pairs, real eigenvalues
SHORT_PERIOD = (0.6, 3.0)
PHUGOID = (0.05, 0.2)
DUTCH_ROLL = (0.15, 1.8)
TAU_R_S = 0.6
SPIRAL_T2_S = 30.0


def _pair_block(zeta, omega_n_rad_s):
    sigma = -zeta * omega_n_rad_s
    omega_d = omega_n_rad_s * math.sqrt(1.0 - zeta**2)
    return np.array([[sigma, omega_d], [-omega_d, sigma]])


def _eigenvalue(zeta, omega_n_rad_s):
    return complex(-zeta * omega_n_rad_s, omega_n_rad_s * math.sqrt(1.0 - zeta**2))


def _oscillatory(zeta, omega_n_rad_s):
    return Mode.from_eigenvalue(_eigenvalue(zeta, omega_n_rad_s))


def _modes(a, states):
    n = len(states)
    return modes(control.ss(a, np.zeros((n, 1)), np.eye(n), np.zeros((n, 1)), states=list(states)))


def _cruise_matrix():
    """Block-diagonal A: short period on (w, q), phugoid on (u, theta), Dutch roll on (v, r),
    roll subsidence on p, divergent spiral on phi, and the heading integrator psi' = r."""
    a = np.zeros((len(STATES), len(STATES)))

    def put(block, states):
        index = [STATES.index(s) for s in states]
        a[np.ix_(index, index)] = block

    put(_pair_block(*SHORT_PERIOD), ("w", "q"))
    put(_pair_block(*PHUGOID), ("u", "theta"))
    put(_pair_block(*DUTCH_ROLL), ("v", "r"))
    put([[-1.0 / TAU_R_S]], ("p",))
    put([[math.log(2.0) / SPIRAL_T2_S]], ("phi",))
    a[STATES.index("psi"), STATES.index("r")] = 1.0
    return a


KNOWN = {
    "short_period": _eigenvalue(*SHORT_PERIOD),
    "phugoid": _eigenvalue(*PHUGOID),
    "dutch_roll": _eigenvalue(*DUTCH_ROLL),
    "roll_subsidence": complex(-1.0 / TAU_R_S, 0.0),
    "spiral": complex(math.log(2.0) / SPIRAL_T2_S, 0.0),
}


def _eig(mode):
    return complex(mode.real, mode.imag)


@pytest.mark.parametrize("kind", sorted(KNOWN))
def test_classifier_picks_the_known_eigenvalue(kind):
    choice = getattr(classify, kind)(_modes(_cruise_matrix(), STATES))
    assert choice.kind == kind
    assert choice.reason is None
    assert _eig(choice.mode) == pytest.approx(KNOWN[kind], abs=1e-9)
    assert choice.candidates == (choice.mode,)


def test_quantities_of_the_known_modes():
    cruise = _modes(_cruise_matrix(), STATES)
    short = classify.short_period(cruise).quantities
    assert short["zeta"] == pytest.approx(0.6)
    assert short["omega_n_rad_s"] == pytest.approx(3.0)
    assert short["zeta_omega_n_rad_s"] == pytest.approx(1.8)
    assert short["t_double_s"] == INF
    assert short["tau_r_s"] is None
    roll = classify.roll_subsidence(cruise).quantities
    assert roll["tau_r_s"] == pytest.approx(TAU_R_S)
    assert roll["t_double_s"] == INF
    assert classify.spiral(cruise).quantities["t_double_s"] == pytest.approx(SPIRAL_T2_S)
    dutch = classify.dutch_roll(cruise).quantities
    assert dutch["zeta_omega_n_rad_s"] == pytest.approx(0.15 * 1.8)
    assert dutch["omega_n_rad_s"] == pytest.approx(1.8)


def test_modes_of_the_known_model_against_the_criteria(library):
    cruise = _modes(_cruise_matrix(), STATES)

    def level(criterion_id, choice):
        return evaluate(library.get(criterion_id), choice.quantities).level

    assert level("mil-f-8785c.short_period.cat_a_c", classify.short_period(cruise)) == 1
    assert level("mil-f-8785c.phugoid", classify.phugoid(cruise)) == 1
    assert level("mil-f-8785c.roll_mode.cat_a_c", classify.roll_subsidence(cruise)) == 1
    assert level("mil-f-8785c.spiral.cat_a_c", classify.spiral(cruise)) == 1  # 30 s >= 12 s
    assert level("mil-f-8785c.spiral.cat_b", classify.spiral(cruise)) == 1  # 30 s >= 20 s
    assert level("mil-f-8785c.dutch_roll.cat_a", classify.dutch_roll(cruise)) == 2  # 0.15 < 0.19
    assert level("mil-f-8785c.dutch_roll.cat_b", classify.dutch_roll(cruise)) == 1


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_classifier_picks_the_nearest_eigenvalue_with_weak_coupling(seed):
    # couple every pair of states except through the heading (psi feeds nothing back)
    coupling = 0.02 * np.random.default_rng(seed).standard_normal((len(STATES), len(STATES)))
    psi = STATES.index("psi")
    coupling[psi, :] = coupling[:, psi] = 0.0
    np.fill_diagonal(coupling, 0.0)
    cruise = _modes(_cruise_matrix() + coupling, STATES)
    for kind, known in KNOWN.items():
        chosen = getattr(classify, kind)(cruise).mode
        nearest = min(cruise, key=lambda mode, known=known: abs(_eig(mode) - known))
        assert chosen == nearest, kind


def test_stability_derivative_models():
    # coupled longitudinal and lateral models: the short period is the faster oscillatory pair,
    # the roll subsidence the fastest and the spiral the slowest non-zero real mode
    g, u_0 = 9.81, 50.0
    longitudinal = np.array(
        [[-0.045, 0.036, 0.0, -g], [-0.37, -2.02, u_0, 0.0], [0.0, -0.05, -2.05, 0.0], [0, 0, 1, 0]]
    )
    lon = _modes(longitudinal, LONGITUDINAL)
    pairs = sorted((m for m in lon if m.imag > 0), key=lambda m: m.omega_n_rad_s)
    assert len(pairs) == 2
    assert classify.short_period(lon).mode == pairs[1]
    assert classify.phugoid(lon).mode == pairs[0]
    lateral = np.array(
        [
            [-0.25, 0.0, -u_0, g, 0.0],
            [-0.3, -8.4, 2.2, 0.0, 0.0],
            [0.09, -0.35, -0.76, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0, 0.0],
        ]
    )
    lat = _modes(lateral, LATERAL)
    real = sorted((m for m in lat if m.imag == 0.0 and m.real != 0.0), key=lambda m: m.real)
    assert classify.roll_subsidence(lat).mode == real[0]
    assert classify.spiral(lat).mode == real[-1]
    assert classify.dutch_roll(lat).mode == next(m for m in lat if m.imag > 0)
    heading = next(m for m in lat if m.omega_n_rad_s == 0.0)
    assert heading.dominant_states == (("psi", 1.0),)
    assert all(heading not in getattr(classify, kind)(lat).candidates for kind in KNOWN)


def test_no_mode_of_that_kind_gives_none_with_a_reason():
    lateral_only = _modes(_cruise_matrix()[4:, 4:], LATERAL)
    choice = classify.short_period(lateral_only)
    assert (choice.mode, choice.candidates) == (None, ())
    assert choice.reason == "no oscillatory mode dominated by w, q"
    assert choice.quantities == dict.fromkeys(classify.QUANTITIES)
    result = evaluate(
        load_criteria(MIL_FILE).get("mil-f-8785c.short_period.cat_b"), choice.quantities
    )
    assert result.level is None and result.reason == "input undefined: zeta"
    longitudinal_only = _modes(_cruise_matrix()[:4, :4], LONGITUDINAL)
    assert classify.roll_subsidence(longitudinal_only).reason == "no real mode dominated by p"
    unnamed = [Mode.from_eigenvalue(_eigenvalue(0.5, 2.0), (("x0", 0.5), ("x1", 0.5)))]
    assert classify.dutch_roll(unnamed).reason == "no oscillatory mode dominated by v, r"


def test_overdamped_short_period_is_not_a_candidate():
    a = np.zeros((4, 4))
    a[1:3, 1:3] = [[-1.0, 0.5], [0.5, -4.0]]  # two real modes on (w, q)
    a[np.ix_([0, 3], [0, 3])] = _pair_block(*PHUGOID)
    lon = _modes(a, LONGITUDINAL)
    assert classify.short_period(lon).mode is None
    assert _eig(classify.phugoid(lon).mode) == pytest.approx(KNOWN["phugoid"])


def test_unstable_roll_mode_never_subsides():
    quantities = classify.mode_quantities(Mode.from_eigenvalue(complex(0.2, 0.0), (("p", 1.0),)))
    assert quantities["tau_r_s"] == INF
    assert quantities["t_double_s"] == pytest.approx(math.log(2.0) / 0.2)


# ---------------------------------------------------------------- hover mid-term modes

HOVER = ("u", "theta", "q", "q_int", "v", "phi", "p", "r", "psi", "w")


def _hover_matrix():
    """Pitch pairs on (u, theta) and (q, q_int), a roll pair on (phi, p), real yaw and heave."""
    a = np.zeros((len(HOVER), len(HOVER)))

    def put(block, states):
        index = [HOVER.index(s) for s in states]
        a[np.ix_(index, index)] = block

    put(_pair_block(0.2, 0.6), ("u", "theta"))
    put(_pair_block(0.5, 4.0), ("q", "q_int"))
    put(_pair_block(0.4, 2.5), ("phi", "p"))
    put([[-0.3]], ("v",))
    put([[-1.5]], ("r",))
    put([[-0.8]], ("w",))
    a[HOVER.index("psi"), HOVER.index("r")] = 1.0
    return a


def test_mid_term_modes_by_axis():
    hover = _modes(_hover_matrix(), HOVER)
    pitch = classify.mid_term(hover, "pitch")
    assert pitch.kind == "mid_term.pitch"
    assert sorted((_eig(m) for m in pitch.candidates), key=abs) == pytest.approx(
        sorted([_eigenvalue(0.2, 0.6), _eigenvalue(0.5, 4.0)], key=abs), abs=1e-9
    )
    assert pitch.mode.zeta == pytest.approx(0.2)  # the least damped candidate
    roll = classify.mid_term(hover, "roll")
    assert [_eig(m) for m in roll.candidates] == pytest.approx([_eigenvalue(0.4, 2.5)])
    assert roll.quantities["zeta"] == pytest.approx(0.4)
    yaw = classify.mid_term(hover, "yaw")
    assert yaw.mode is None
    assert yaw.reason == "no oscillatory mode dominated by psi, r"
    with pytest.raises(ValueError, match="axis"):
        classify.mid_term(hover, "heave")


def test_axis_mode_gives_the_mode_and_its_selection():
    hover = _modes(_hover_matrix(), HOVER)
    mode, selection = classify.axis_mode(hover, "pitch")
    assert mode == classify.mid_term(hover, "pitch").mode
    assert selection == "least damped of 2 oscillatory mode(s) dominated by theta, q"
    assert classify.axis_mode(hover, "yaw") == (None, "no oscillatory mode dominated by psi, r")


def test_mid_term_damping_applies_to_every_candidate():
    hover = _modes(_hover_matrix(), HOVER)
    criterion = load_criteria().get("ads33e.mid_term.pitch.hover")
    levels = sorted(
        (m.zeta, evaluate(criterion, classify.mode_quantities(m)).level)
        for m in classify.mid_term(hover, "pitch").candidates
    )
    assert levels == [(pytest.approx(0.2), None), (pytest.approx(0.5), 1)]  # 0.2 < 0.35
