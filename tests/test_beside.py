"""Work flown in a forked process beside the assessment: the same value, the same errors."""

import os

import numpy as np
import pytest

from hqcert.assess.beside import Pending, can_fork_beside
from hqcert.assess.plan import load_plan
from hqcert.assess.run import ConditionEvidence
from hqcert.errors import AnalysisError, InputError
from hqcert.resources import data_dir

forks = pytest.mark.skipif(not can_fork_beside(), reason="needs two CPUs and fork")


def _heavy():
    rng = np.random.default_rng(7)
    a = rng.standard_normal((60, 60))
    return {"eig": np.sort_complex(np.linalg.eigvals(a)), "pid": os.getpid()}


@forks
def test_a_forked_value_is_the_value_computed_here_and_comes_from_another_process():
    beside = Pending(_heavy, "a test value", fork=True).result()
    here = Pending(_heavy, "a test value", fork=False).result()
    np.testing.assert_array_equal(beside["eig"], here["eig"])
    assert here["pid"] == os.getpid() and beside["pid"] != os.getpid()


def _fails():
    raise InputError("table rotor.csv: breakpoints not increasing")


@pytest.mark.parametrize("fork", [pytest.param(True, marks=forks), False])
def test_an_error_in_the_work_is_raised_where_the_result_is_read(fork):
    pending = Pending(_fails, "a test value", fork=fork)
    with pytest.raises(InputError, match="breakpoints not increasing"):
        pending.result()


def _dies():
    os._exit(9)


@forks
def test_a_process_that_ends_without_a_value_says_so():
    with pytest.raises(AnalysisError, match=r"computing a test value ended .*exit code 9"):
        Pending(_dies, "a test value", fork=True).result()


def _unpicklable():
    return lambda: None


@forks
def test_a_value_that_cannot_come_back_says_why():
    with pytest.raises(AnalysisError, match="cannot return the result"):
        Pending(_unpicklable, "a test value", fork=True).result()


def _sleeps():
    import time

    time.sleep(60)


@forks
def test_cancel_stops_the_process():
    pending = Pending(_sleeps, "a test value", fork=True)
    pending.cancel()
    assert not pending._process.is_alive() and pending._process.exitcode != 0


@forks
def test_flights_flown_beside_equal_flights_flown_here(reference_aircraft):
    plan, _ = load_plan(data_dir("models") / "polimi-evtol" / "plans" / "hover.yaml")
    hover = next(c for c in plan.conditions if c.name == "hover")
    checks = [c for c in plan.checks if c.id in ("heave-hover", "pitch-quickness-hover")]
    flown = []
    for fork in (True, False):
        evidence = ConditionEvidence(reference_aircraft, hover, plan, checks=checks)
        evidence.start_flights(fork=fork)
        flown.append(evidence.flown)
    beside, here = flown
    assert (
        set(beside)
        == set(here)
        == {("heave", 10.0), ("quickness", ("pitch", (5.0, 10.0, 15.0, 20.0)))}
    )
    for key in here:
        assert repr(beside[key]) == repr(here[key])
