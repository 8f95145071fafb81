"""MHQRM matrix (MOC VTOL.2135) and the cell verdicts.

The expected cells are typed in by hand from the reference cruise table (MOC VTOL.2135 example,
as reproduced in the Politecnico di Milano eVTOL study, its Figure 1); the probabilities are
worked by hand as exact fractions.
"""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from hqcert.criteria.library import evaluate, load_criteria
from hqcert.errors import InputError
from hqcert.mhqrm.cell import evaluate_cell
from hqcert.mhqrm.confidence import ConfidenceRule, wilson_lower_bound
from hqcert.mhqrm.evaluate import evaluate_matrix
from hqcert.mhqrm.inputs import CellInput, CriterionOutcome
from hqcert.mhqrm.matrix import load_mhqrm, required_rating
from hqcert.mhqrm.ratings import rating_at_least, rating_rank
from hqcert.resources import data_dir

# The cruise table as printed: failure → disturbance → (NFE, OFE, LFE); N1 NOTE 1, N2 NOTE 2.
CRUISE = {
    "nominal": {
        "light": ("SAT", "SAT", "SAT"),
        "moderate": ("SAT", "SAT", "ADQ+N1"),
        "severe": ("SAT", "ADQ+N1", "CON+N1"),
    },
    "probable_remote": {
        "light": ("SAT", "SAT", "SAT"),
        "moderate": ("SAT", "ADQ+N1", "CON+N1"),
        "severe": ("ADQ", "CON+N1", "CON+N1"),
    },
    "extremely_remote": {
        "light": ("SAT", "ADQ", "CON"),
        "moderate": ("ADQ", "CON+N1", "N2"),
        "severe": ("CON", "N2", "N2"),
    },
}
ENVELOPES = ("NFE", "OFE", "LFE")


@pytest.fixture(scope="module")
def matrix():
    return load_mhqrm()


@pytest.fixture(scope="module")
def sourced_matrix(matrix):
    """The same matrix with the cruise table marked sourced (to see plain ``compliant``)."""
    data = yaml.safe_load((data_dir("requirements") / "mhqrm-vtol2135.yaml").read_text())
    data["phases"]["cruise"]["status"] = "sourced"
    return type(matrix).model_validate(data)


def sourced(criterion_id, level=None, **kwargs):
    return CriterionOutcome(criterion_id, "sourced", level, **kwargs)


# --- the matrix file -------------------------------------------------------------------------


def test_matrix_file_encodes_the_reference_cruise_table(matrix):
    assert matrix.failures == ("nominal", "probable_remote", "extremely_remote")
    assert matrix.disturbances == ("light", "moderate", "severe")
    assert matrix.envelopes == ENVELOPES
    for failure, row in CRUISE.items():
        for disturbance, printed in row.items():
            for envelope, text in zip(ENVELOPES, printed, strict=True):
                cell = matrix.cell("cruise", envelope, disturbance, failure)
                rating, _, note = text.partition("+")
                if text == "N2":
                    assert cell.rating is None and cell.notes == ("NOTE2",)
                else:
                    assert cell.rating == rating
                    assert cell.notes == (("NOTE1",) if note == "N1" else ())


def test_matrix_statuses_follow_the_reference(matrix):
    dims = matrix.dimensions
    assert matrix.phases["cruise"].status == "provisional"  # a reproduction of the MOC example
    assert dims.flight_envelope.status == "sourced"
    assert dims.atmospheric_disturbance.numeric_definition is None
    w20 = dims.atmospheric_disturbance.example_assumption_unverified
    assert w20.status == "illustrative" and w20.w20_kt == {
        "light": 15,
        "moderate": 30,
        "severe": 45,
    }
    assert dims.failure_condition.probability_bands_per_fh_unverified.status == "provisional"
    assert {r: d.hqr_max for r, d in matrix.ratings.items()} == {
        "SAT": 3,
        "ADQ": 6,
        "CON": 8,
        "unacceptable": 10,
    }
    assert "extremely improbable" in matrix.notes["NOTE2"].text
    assert matrix.notes["NOTE2"].semantics.minimum_rating_otherwise == "CON"
    assert matrix.notes["NOTE1"].semantics.more_favourable_envelopes_must_comply


def _bad(tmp_path, change):
    data = yaml.safe_load((data_dir("requirements") / "mhqrm-vtol2135.yaml").read_text())
    change(data)
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    with pytest.raises(InputError) as info:
        load_mhqrm(path)
    return str(info.value)


def test_loader_refuses_incomplete_or_inconsistent_tables(tmp_path):
    cells = lambda d: d["phases"]["cruise"]["cells"]  # noqa: E731
    assert "envelope must be ['NFE', 'OFE', 'LFE']" in _bad(
        tmp_path, lambda d: cells(d)["nominal"]["light"].pop("OFE")
    )
    assert "unknown notes ['NOTE3']" in _bad(
        tmp_path, lambda d: cells(d)["nominal"]["light"]["NFE"].update(notes=["NOTE3"])
    )
    assert "the rating comes from ['NOTE2']" in _bad(
        tmp_path, lambda d: cells(d)["extremely_remote"]["severe"]["LFE"].update(rating="CON")
    )
    assert "give a rating" in _bad(
        tmp_path, lambda d: cells(d)["nominal"]["light"]["NFE"].pop("rating")
    )
    assert "bad.yaml" in _bad(tmp_path, lambda d: d.update(colour="red"))


def test_rating_order():
    assert [rating_rank(r) for r in ("SAT", "ADQ", "CON", "unacceptable")] == [1, 2, 3, 4]
    assert rating_at_least("SAT", "ADQ") and rating_at_least("ADQ", "ADQ")
    assert not rating_at_least("CON", "ADQ") and not rating_at_least(None, "CON")
    assert not rating_at_least("unacceptable", "CON")


# --- required ratings and the notes ----------------------------------------------------------


def test_required_rating_with_note_1(matrix):
    r = required_rating("cruise", "LFE", "moderate", "nominal", definition=matrix)
    assert (r.rating, r.kind, r.notes, r.transient) == ("ADQ", "minimum", ("NOTE1",), True)
    assert r.status == "provisional"


@pytest.mark.parametrize(
    "failure, disturbance, envelope",
    [
        ("extremely_remote", "moderate", "LFE"),
        ("extremely_remote", "severe", "OFE"),
        ("extremely_remote", "severe", "LFE"),
    ],
)
def test_note_2_cells(matrix, failure, disturbance, envelope):
    unknown = matrix.required_rating("cruise", envelope, disturbance, failure)
    assert (unknown.rating, unknown.kind) == ("CON", "minimum")
    assert "not shown extremely improbable" in unknown.basis
    likely = matrix.required_rating(
        "cruise", envelope, disturbance, failure, extremely_improbable=False
    )
    assert likely.rating == "CON" and "greater than extremely improbable" in likely.basis
    improbable = matrix.required_rating(
        "cruise", envelope, disturbance, failure, extremely_improbable=True
    )
    assert (improbable.rating, improbable.kind) == (None, "not_considered")
    cell = evaluate_cell(improbable, [sourced("c", 3)])
    assert cell.status == "not_considered" and "not considered" in cell.reason


def test_unknown_coordinates_are_input_errors(matrix):
    with pytest.raises(InputError, match="unknown envelope 'XFE'"):
        matrix.required_rating("cruise", "XFE", "light", "nominal")
    with pytest.raises(InputError, match="unknown phase of flight 'hover'"):
        matrix.required_rating("hover", "NFE", "light", "nominal")


# --- hand-worked cruise cells (nominal Levels, no Monte Carlo) --------------------------------

MIL = "mil-f-8785c"


def _cruise_outcomes(zeta_dutch_roll: float):
    """Cruise criteria at one condition, evaluated with the bundled (provisional) boundaries."""
    library = load_criteria()
    values = {
        f"{MIL}.phugoid": {"zeta": 0.06, "t_double_s": float("inf")},  # ≥ 0.04: Level 1
        f"{MIL}.short_period.cat_b": {"zeta": 0.6},  # 0.30–2.00: Level 1
        f"{MIL}.dutch_roll.cat_b": {
            "zeta": zeta_dutch_roll,
            "zeta_omega_n_rad_s": zeta_dutch_roll * 2.0,
            "omega_n_rad_s": 2.0,
        },
    }
    return [
        CriterionOutcome.from_level_result(evaluate(library.get(cid), v), condition="cruise-40")
        for cid, v in values.items()
    ]


def test_hand_worked_nominal_light_nfe_dutch_roll_level_2_is_not_compliant(matrix):
    # ζd = 0.05, ωd = 2 rad/s, ζdωd = 0.1 rad/s: Level 2 (Cat B Level 1 needs ζd ≥ 0.08 and
    # ζdωd ≥ 0.15; Level 2 ζd ≥ 0.02, ζdωd ≥ 0.05, ωd ≥ 0.4) → ADQ;
    # phugoid and short period Level 1 → SAT; worst ADQ; the minimum is SAT → not compliant.
    outcomes = _cruise_outcomes(0.05)
    assert [o.level for o in outcomes] == [1, 1, 2]
    required = matrix.required_rating("cruise", "NFE", "light", "nominal")
    cell = evaluate_cell(required, outcomes)
    assert (required.rating, cell.predicted_rating, cell.status) == ("SAT", "ADQ", "not_compliant")
    assert f"({MIL}.dutch_roll.cat_b)" in cell.reason and cell.p_meet is None
    assert cell.combination.startswith("deterministic")


def test_hand_worked_nominal_moderate_lfe_adq_is_met_but_rests_on_provisional(matrix):
    # the same aircraft (worst ADQ) meets the ADQ minimum of nominal / moderate / LFE (NOTE 1)
    required = matrix.required_rating("cruise", "LFE", "moderate", "nominal")
    cell = evaluate_cell(required, _cruise_outcomes(0.05))
    assert (required.rating, cell.predicted_rating, cell.status) == (
        "ADQ",
        "ADQ",
        "rests_on_provisional",
    )
    assert cell.rests_on == (
        "cruise minimum ratings (provisional)",
        f"{MIL}.phugoid (provisional)",
        f"{MIL}.short_period.cat_b (provisional)",
        f"{MIL}.dutch_roll.cat_b (provisional)",
    )


def test_hand_worked_probable_remote_severe_nfe(sourced_matrix):
    # minimum ADQ (no note). Levels 1 and 2 → ADQ: compliant; a Level 3 → CON: not compliant.
    required = sourced_matrix.required_rating("cruise", "NFE", "severe", "probable_remote")
    assert required.rating == "ADQ"
    met = evaluate_cell(required, [sourced("a", 1), sourced("b", 2)])
    assert (met.predicted_rating, met.status, met.rests_on) == ("ADQ", "compliant", ())
    failed = evaluate_cell(required, [sourced("a", 2), sourced("b", 3)])
    assert (failed.predicted_rating, failed.status) == ("CON", "not_compliant")
    assert failed.reason == "predicted CON where ADQ is required (b)"


def test_hand_worked_note_2_cell_extremely_remote_moderate_lfe(sourced_matrix):
    # NOTE 2 without a showing of extreme improbability: minimum CON.
    required = sourced_matrix.required_rating("cruise", "LFE", "moderate", "extremely_remote")
    assert required.rating == "CON"
    assert evaluate_cell(required, [sourced("a", 3)]).status == "compliant"
    beyond = evaluate_cell(required, [sourced("a", None, worse_than_level=3)])
    assert (beyond.predicted_rating, beyond.status) == ("unacceptable", "not_compliant")


def test_worse_than_level_is_read_from_the_level_result():
    library = load_criteria()
    phugoid = library.get(f"{MIL}.phugoid")
    result = evaluate(phugoid, {"zeta": -0.1, "t_double_s": 20.0})  # T2 < 55 s
    outcome = CriterionOutcome.from_level_result(result)
    assert outcome.level is None and outcome.worse_than_level == 3
    assert outcome.nominal_rating == "unacceptable"


def test_not_assessed_cells(sourced_matrix):
    required = sourced_matrix.required_rating("cruise", "NFE", "light", "nominal")
    empty = evaluate_cell(required, [])
    assert (empty.status, empty.reason) == ("not_assessed", "no criterion results for this cell")
    undefined = evaluate_cell(
        required, [sourced("a", 1), sourced("b", None, reason="input undefined: zeta")]
    )
    assert undefined.status == "not_assessed" and undefined.predicted_rating is None
    assert undefined.reason == "criterion undefined: b: input undefined: zeta"
    # an undefined criterion does not hide a failure of another
    failed = evaluate_cell(required, [sourced("a", 2), sourced("b", None, reason="undefined")])
    assert failed.status == "not_compliant"
    # not Level 1 with the Level 2/3 boundary not encoded: fails SAT, unknown for ADQ
    not_l1 = sourced("c", None, reason="not Level 1; Level 2/3 boundary not encoded")
    not_l1 = CriterionOutcome("c", "sourced", None, not_l1.reason, 1)
    assert evaluate_cell(required, [not_l1]).status == "not_compliant"
    adq = sourced_matrix.required_rating("cruise", "OFE", "severe", "nominal")
    assert evaluate_cell(adq, [not_l1]).status == "not_assessed"
    strict = ConfidenceRule(require_probability=True)
    assert "requires a probability" in evaluate_cell(required, [sourced("a", 1)], strict).reason


# --- probabilities ---------------------------------------------------------------------------

# Per-sample Levels of two criteria over the same 8 Monte Carlo samples.
A = [1, 2, 1, 1, 1, 1, 1, 1]
B = [1, 2, 1, 1, 1, 1, 3, 1]


def test_joint_probability_from_per_sample_levels(sourced_matrix):
    sat = sourced_matrix.required_rating("cruise", "NFE", "light", "nominal")
    outcomes = [sourced("a", 1, sample_levels=A), sourced("b", 1, sample_levels=B)]
    cell = evaluate_cell(sat, outcomes, ConfidenceRule(confidence=0.75))
    # the 2nd sample (both ADQ) and the 7th (b CON) miss SAT: 6 of 8 meet
    assert (cell.n_meet, cell.n_samples, cell.p_meet) == (6, 8, 0.75)
    assert cell.status == "compliant" and cell.p_decision == 0.75
    assert [c.p_meet for c in cell.criteria] == [7 / 8, 6 / 8]
    # worst rating per sample: SAT ×6, ADQ (sample 1), CON (sample 6)
    assert cell.rating_probabilities == {"SAT": 0.75, "ADQ": 0.125, "CON": 0.125, "no_level": 0.0}
    assert evaluate_cell(sat, outcomes).status == "not_compliant"  # 0.75 < 0.95
    adq = sourced_matrix.required_rating("cruise", "OFE", "severe", "nominal")
    cell = evaluate_cell(adq, outcomes, ConfidenceRule(confidence=0.875))
    assert (cell.n_meet, cell.p_meet, cell.status) == (7, 0.875, "compliant")


def test_marginal_combinations_of_the_same_samples(sourced_matrix):
    # the same samples given as Level probabilities only: a (7/8, 1/8, 0), b (6/8, 1/8, 1/8)
    sat = sourced_matrix.required_rating("cruise", "NFE", "light", "nominal")
    a = sourced("a", 1, level_probabilities=(7 / 8, 1 / 8, 0.0), n_samples=8)
    b = sourced("b", 1, level_probabilities=(6 / 8, 1 / 8, 1 / 8), n_samples=8)
    bonferroni = evaluate_cell(sat, [a, b])
    assert bonferroni.p_meet == 1 - (1 / 8 + 2 / 8) == 0.625  # ≤ the joint 0.75
    independent = evaluate_cell(sat, [a, b], ConfidenceRule(marginal_combination="independence"))
    assert independent.p_meet == 7 / 8 * 6 / 8 == 0.65625
    assert bonferroni.rating_probabilities is None and bonferroni.n_samples is None
    single = evaluate_cell(sat, [b])
    assert single.rating_probabilities == {"SAT": 0.75, "ADQ": 0.125, "CON": 0.125, "no_level": 0}


def test_undefined_samples_do_not_meet(sourced_matrix):
    con = sourced_matrix.required_rating("cruise", "NFE", "severe", "extremely_remote")
    cell = evaluate_cell(con, [sourced("a", 3, sample_levels=[3, None, 3, 4, 3, np.nan, 3, 3])])
    assert (cell.n_meet, cell.p_meet) == (5, 5 / 8)
    assert cell.criteria[0].n_undefined_samples == 2
    assert cell.rating_probabilities["no_level"] == 3 / 8


def test_nominal_failure_of_a_criterion_without_monte_carlo_decides(sourced_matrix):
    sat = sourced_matrix.required_rating("cruise", "NFE", "light", "nominal")
    cell = evaluate_cell(sat, [sourced("a", 1, sample_levels=[1] * 8), sourced("b", 2)])
    assert cell.p_meet == 0.0 and cell.status == "not_compliant"
    assert "b nominally worse than SAT" in cell.reason
    # counts, probability and words agree: b fails in every sample, so none of the 8 meets SAT
    assert (cell.n_meet, cell.n_samples) == (0, 8)
    assert cell.evidence_text == "P = 0 (0 of 8 samples meet SAT)"
    assert "(0/8 samples meet SAT)" in cell.combination
    assert cell.label == "NOT COMPLIANT"


def test_joint_and_marginal_evidence_counts_the_joint_samples(sourced_matrix):
    sat = sourced_matrix.required_rating("cruise", "NFE", "light", "nominal")
    joint = sourced("a", 1, sample_levels=A)  # 7 of 8 meet SAT
    marginal = sourced("b", 1, level_probabilities=(0.5, 0.5, 0.0), n_samples=8)
    cell = evaluate_cell(sat, [joint, marginal], ConfidenceRule(confidence=0.1))
    assert (cell.n_meet, cell.n_samples) == (7, 8)  # never "7/?"
    assert cell.p_meet == pytest.approx(1 - (1 / 8 + 0.5))  # Bonferroni of 7/8 and 0.5
    assert cell.evidence_text == (
        "P = 0.375 (7 of 8 samples meet SAT on the sampled criteria; with 1 other criterion, "
        "the lowest b at P = 0.500)"
    )


def test_sample_arrays_of_one_cell_must_have_the_same_length(sourced_matrix):
    sat = sourced_matrix.required_rating("cruise", "NFE", "light", "nominal")
    with pytest.raises(InputError, match="same Monte Carlo samples"):
        evaluate_cell(sat, [sourced("a", 1, sample_levels=A), sourced("b", 1, sample_levels=[1])])
    with pytest.raises(InputError, match="need n_samples"):
        sourced("a", 1, level_probabilities=(1.0, 0.0, 0.0))
    with pytest.raises(InputError, match="must be 0"):
        sourced("a", 1, sample_levels=[1, 5])


# --- confidence rule and the Wilson bound ----------------------------------------------------


def test_wilson_lower_bound_against_hand_computation():
    # p = 1, n = 100, z = Φ⁻¹(0.975) = 1.959964: n / (n + z²) = 100 / 103.841459 = 0.963007
    assert wilson_lower_bound(1.0, 100, 0.975) == pytest.approx(0.9630065017930143, abs=1e-12)
    assert wilson_lower_bound(1.0, 100, 0.975) == pytest.approx(100 / 103.8414588, abs=1e-9)
    # p = 0.9, n = 100, z = 1.644854, z² = 2.705543:
    # (0.9 + 0.013528 − 1.644854 √(0.0009 + 0.0000676)) / 1.027055 = 0.862362 / 1.027055
    assert wilson_lower_bound(0.9, 100, 0.95) == pytest.approx(0.839644, abs=1e-6)


def test_confidence_rule_with_wilson_bound(sourced_matrix):
    sat = sourced_matrix.required_rating("cruise", "NFE", "light", "nominal")
    samples = [1] * 19 + [2]  # P = 19/20 = 0.95
    outcome = [sourced("a", 1, sample_levels=samples)]
    assert evaluate_cell(sat, outcome).status == "compliant"  # 0.95 ≥ 0.95
    rule = ConfidenceRule(lower_bound="wilson")
    cell = evaluate_cell(sat, outcome, rule)
    # (0.95 + 0.067639 − 1.644854 √(0.002375 + 0.001691)) / 1.135277 = 0.80399
    assert cell.p_meet == 0.95 and cell.p_decision == pytest.approx(0.8039928, abs=1e-7)
    assert cell.status == "not_compliant" and "P 0.804 < 0.95" in cell.reason
    assert "Wilson" in rule.text() and "0.95" in rule.text()
    assert rule.to_dict()["lower_bound"] == "wilson"


# --- the whole matrix ------------------------------------------------------------------------


def test_evaluate_matrix_note_1_links_and_not_assessed_cells(sourced_matrix):
    mapping = {"cruise-40": "cruise", "cruise-50": "cruise"}
    ok, adq = [sourced("a", 1)], [sourced("a", 2)]
    inputs = [
        # nominal / moderate: NFE SAT met, OFE SAT not met (ADQ), LFE ADQ+N1 met on its own
        CellInput("cruise-40", "nominal", "moderate", "NFE", tuple(ok)),
        CellInput("cruise-40", "nominal", "moderate", "OFE", tuple(adq)),
        CellInput("cruise-40", "nominal", "moderate", "LFE", tuple(adq)),
        # nominal / severe: NFE not assessed, OFE ADQ+N1 met → not assessed through NOTE 1
        CellInput("cruise-50", "nominal", "severe", "OFE", tuple(adq)),
        # probable_remote / moderate: all three met (NFE SAT, OFE ADQ, LFE CON)
        CellInput("cruise-40", "probable_remote", "moderate", "NFE", tuple(ok)),
        CellInput("cruise-40", "probable_remote", "moderate", "OFE", tuple(adq)),
        CellInput("cruise-50", "probable_remote", "moderate", "LFE", (sourced("a", 3),)),
    ]
    results = evaluate_matrix(
        sourced_matrix,
        mapping,
        inputs,
        extremely_improbable=[("cruise", "extremely_remote", "severe", "LFE")],
    )
    cruise = results.phase("cruise")
    assert len(cruise.cells) == 27 and cruise.conditions == ("cruise-40", "cruise-50")
    lfe = cruise.cell("nominal", "moderate", "LFE")
    assert lfe.status == "not_compliant"
    assert lfe.reason == "NOTE 1: more favourable envelope not compliant: OFE"
    assert [(lk["envelope"], lk["status"]) for lk in lfe.links] == [
        ("NFE", "compliant"),
        ("OFE", "not_compliant"),
    ]
    assert any("without exceptional piloting skill" in item for item in lfe.open_items)
    severe = cruise.cell("nominal", "severe", "OFE")
    assert severe.status == "not_assessed"
    assert severe.reason == "NOTE 1: more favourable envelope not assessed: NFE"
    assert cruise.cell("probable_remote", "moderate", "LFE").status == "compliant"
    assert cruise.cell("extremely_remote", "severe", "LFE").status == "not_considered"
    assert cruise.cell("extremely_remote", "severe", "OFE").reason == (
        "no criterion results for this cell"
    )
    assert results.counts == {
        "compliant": 4,
        "rests_on_provisional": 0,
        "not_compliant": 2,
        "not_assessed": 20,
        "not_considered": 1,
    }
    assert results.not_compliant == [
        ("cruise", "nominal", "moderate", "OFE"),
        ("cruise", "nominal", "moderate", "LFE"),
    ]
    document = results.to_dict()
    assert document["phases"][0]["cells"][0]["required"]["rating"] == "SAT"
    assert document["rule"]["confidence"] == 0.95 and document["rule"]["text"]


def test_matrix_combines_the_conditions_of_a_cell_and_notes_expectations(sourced_matrix):
    mapping = {"cruise-40": "cruise", "cruise-50": "cruise"}
    inputs = [
        CellInput("cruise-40", "nominal", "moderate", "LFE", (sourced("a", 1),)),
        CellInput("cruise-50", "nominal", "moderate", "LFE", (sourced("b", 2),)),
        # lower disturbance, same envelope: worse (CON) than ADQ in moderate → expectation noted
        CellInput("cruise-40", "nominal", "light", "LFE", (sourced("a", 3),)),
    ]
    cell = (
        evaluate_matrix(sourced_matrix, mapping, inputs)
        .phase("cruise")
        .cell("nominal", "moderate", "LFE")
    )
    assert cell.predicted_rating == "ADQ" and cell.conditions == ("cruise-40", "cruise-50")
    assert (
        "NOTE 1 expectation not met: predicted CON in light disturbance, worse than ADQ in "
        "moderate" in cell.open_items
    )


def test_matrix_input_errors(matrix):
    item = CellInput("cruise-40", "nominal", "light", "NFE", (sourced("a", 1),))
    with pytest.raises(InputError, match="has no phase of flight"):
        evaluate_matrix(matrix, {}, [item])
    with pytest.raises(InputError, match="unknown phase of flight 'climb'"):
        evaluate_matrix(matrix, {"cruise-40": "climb"}, [item])
    bad = CellInput("cruise-40", "nominal", "light", "XFE", item.outcomes)
    with pytest.raises(InputError, match=r"cell input 0 \(cruise-40\): unknown envelope"):
        evaluate_matrix(matrix, {"cruise-40": "cruise"}, [bad])


def test_rests_on_marks_assumptions(sourced_matrix):
    item = CellInput(
        "c",
        "nominal",
        "light",
        "NFE",
        (sourced("a", 1),),
        rests_on=("W20 assumption (illustrative)",),
    )
    results = evaluate_matrix(sourced_matrix, {"c": "cruise"}, [item])
    cell = results.phase("cruise").cell("nominal", "light", "NFE")
    assert cell.status == "rests_on_provisional"
    assert results.caveats == ["W20 assumption (illustrative)"]
    assert (cell.rests_on_status, cell.label) == (
        "illustrative",
        "compliant, rests on illustrative",
    )
    provisional = CriterionOutcome("p", "provisional", 1)
    cell = evaluate_cell(
        sourced_matrix.required_rating("cruise", "NFE", "light", "nominal"), [provisional]
    )
    assert cell.label == "compliant, rests on provisional"
    mixed = CriterionOutcome("i", "illustrative", 1)
    cell = evaluate_cell(cell.required, [provisional, mixed])
    assert cell.label == "compliant, rests on illustrative"  # the weakest is named


def test_per_sample_levels_of_the_criteria_library_are_accepted(sourced_matrix):
    from hqcert.criteria import library

    criterion = load_criteria().get(f"{MIL}.dutch_roll.cat_b")
    zeta = np.array([0.10, 0.05, 0.01, np.nan])  # Levels 1, 2, 3 and undefined at ωd = 2 rad/s
    codes = library.levels(
        criterion, {"zeta": zeta, "zeta_omega_n_rad_s": 2.0 * zeta, "omega_n_rad_s": 2.0}
    )
    assert codes.tolist() == [1, 2, 3, 0]
    adq = sourced_matrix.required_rating("cruise", "OFE", "severe", "nominal")
    cell = evaluate_cell(adq, [CriterionOutcome(criterion.id, "sourced", 1, sample_levels=codes)])
    assert (cell.n_meet, cell.n_samples, cell.p_meet) == (2, 4, 0.5)
