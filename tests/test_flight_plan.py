"""The flight plan of a condition: the manoeuvres its checks ask for, and only those."""

import pytest

from hqcert.assess.plan import load_plan
from hqcert.assess.run import ConditionEvidence
from hqcert.resources import data_dir


@pytest.fixture(scope="module")
def bundled():
    plan, _ = load_plan(data_dir("models") / "polimi-evtol" / "plans" / "hover.yaml")
    return plan, {c.name: c for c in plan.conditions}


def test_the_flight_plan_holds_every_manoeuvre_the_checks_of_the_condition_ask_for(
    reference_aircraft, bundled
):
    plan, conditions = bundled
    evidence = ConditionEvidence(reference_aircraft, conditions["hover"], plan)
    flights = evidence.flight_plan()
    assert set(flights) == {
        ("identified_bandwidth", None),
        ("quickness", ("pitch", (5.0, 10.0, 15.0, 20.0))),
        ("quickness", ("roll", (12.0, 18.0, 24.0, 30.0))),
        ("quickness", ("yaw", (10.0, 20.0, 30.0, 45.0))),
        ("control_power", None),
        ("heave", 10.0),
        ("coupling", None),
        ("turbulence", (2, 20.0)),
    }
    # two mirrored sweeps per identified axis, both directions per control-power axis, two
    # records per turbulence level
    records = {key[0]: m.n_records for key, m in flights.items()}
    assert records["identified_bandwidth"] == 4
    assert records["control_power"] == 6
    assert records["turbulence"] == 6
    assert sum(m.n_records for m in flights.values()) == 31
    # the longest record sets the batch: the 30 s sweeps after 1 s at trim, plus 1 s
    assert max(m.t_s[-1] for m in flights.values()) == pytest.approx(32.0 - 0.005)


def test_evidence_for_some_checks_plans_only_their_manoeuvres(reference_aircraft, bundled):
    plan, conditions = bundled
    heave = [c for c in plan.checks if c.id == "heave-hover"]
    evidence = ConditionEvidence(reference_aircraft, conditions["hover"], plan, checks=heave)
    assert list(evidence.flight_plan()) == [("heave", 10.0)]
    at_6ms = ConditionEvidence(reference_aircraft, conditions["6 m/s"], plan)
    assert at_6ms.flight_plan() == {}  # analytic checks only: nothing to fly
