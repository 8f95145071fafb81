"""Work flown in a forked process beside the assessment: the same value, the same errors."""

import os

import numpy as np
import pytest

from hqcert.assess.beside import Pending, can_fork_beside
from hqcert.assess.plan import load_plan
from hqcert.assess.run import ConditionEvidence
from hqcert.assess.uncertainty import RunOptions, begin_uncertainty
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


@forks
def test_sampled_quickness_flown_beside_equals_flown_here(reference_aircraft):
    plan, _ = load_plan(data_dir("models") / "polimi-evtol" / "plans" / "hover.yaml")
    plan = plan.model_copy(
        update={
            "checks": [c for c in plan.checks if c.id == "roll-quickness-hover"],
            "uncertainty": plan.uncertainty.model_copy(update={"nonlinear_samples": 2}),
        }
    )
    hover = next(c for c in plan.conditions if c.name == "hover")
    evidence = {"hover": ConditionEvidence(reference_aircraft, hover, plan)}
    flown = []
    for fork in (True, False):
        begun = begin_uncertainty(plan, reference_aircraft, evidence, RunOptions(), fork=fork)
        assert (begun.quickness._process is not None) == fork
        flown.append(begun.quickness.result())
    beside, here = flown
    assert list(beside) == list(here) == ["roll-quickness-hover"]
    frame = here["roll-quickness-hover"]
    assert frame.shape == (2, 2 * len(plan.checks[0].changes_deg))
    assert np.isfinite(frame.to_numpy()).all()
    assert beside["roll-quickness-hover"].equals(frame)


@pytest.mark.slow
@forks
def test_ctrl_c_while_flights_fly_beside_ends_both_processes_with_one_line(tmp_path):
    import signal
    import subprocess
    import sys
    import time

    out = tmp_path / "report"
    env = {k: v for k, v in os.environ.items() if k != "SOURCE_DATE_EPOCH"}
    process = subprocess.Popen(
        [sys.executable, "-m", "hqcert.cli.main", "assess", "-o", str(out)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
        start_new_session=True,  # its own process group, as a terminal's Ctrl-C reaches it
    )
    for line in process.stderr:
        if "(in a second process)" in line:
            break
    time.sleep(1.0)
    os.killpg(process.pid, signal.SIGINT)  # the parent and the forked child, as Ctrl-C does
    _, err = process.communicate(timeout=120)
    assert process.returncode == 130
    assert "Traceback" not in err
    assert err.strip().splitlines()[-1].startswith("hqcert: interrupted; no output written")
    assert not out.exists()
    time.sleep(0.5)
    with pytest.raises(ProcessLookupError):  # no process of the group is left
        os.killpg(process.pid, 0)
