"""A run that talks: stage lines with the elapsed time, results as decided, progress bars with
real steps, and silence with --quiet."""

import re

import pytest

from hqcert.assess.log import RunLog
from hqcert.cli.main import main
from hqcert.uncertainty import montecarlo
from test_montecarlo import spec_of, study_of

FAST_PLAN = "tests/data/plan-fast.yaml"


def test_stage_lines_carry_the_elapsed_time_and_silence_prints_nothing(capsys):
    RunLog(enabled=True).stage("trim and linearise hover")
    RunLog(enabled=False).stage("never shown")
    out, err = capsys.readouterr()
    assert out == ""
    assert re.fullmatch(r"\[ +\d+\.\d s\] trim and linearise hover\n", err)


@pytest.mark.parametrize(
    "samples, batch_size, expected",
    [(1000, None, 100), (100, None, 10), (99, None, 99), (1001, None, 101), (1000, 7, 7)],
)
def test_default_batches_give_ten_steps_from_100_samples(samples, batch_size, expected):
    spec = spec_of(samples=samples, batch_size=batch_size)
    assert spec.batch_samples() == expected
    assert spec.batch_samples(32) == (32 if batch_size is None else batch_size)


class _Bar:
    def __init__(self, total, initial):
        self.total, self.initial, self.updates, self.closed = total, initial, 0, False

    def update(self, n):
        self.updates += n

    def close(self):
        self.closed = True


def test_the_progress_bar_counts_every_batch():
    study, design = study_of(spec_of())  # 400 samples
    bars = []

    def factory(total, initial):
        bars.append(_Bar(total, initial))
        return bars[-1]

    montecarlo.run(montecarlo.evaluate_linear, study, design, batch_size=40, progress=factory)
    (bar,) = bars
    assert (bar.total, bar.initial, bar.updates, bar.closed) == (10, 0, 10, True)


@pytest.mark.slow
def test_assess_says_each_stage_and_each_result_before_the_report(tmp_path, capsys):
    assert main(["assess", FAST_PLAN, "-o", str(tmp_path / "loud")]) == 0
    err = capsys.readouterr().err.splitlines()
    text = [re.sub(r"^\[ +\d+\.\d s\] ", "", line) for line in err]
    assert all(re.match(r"^\[ +\d+\.\d s\] ", line) for line in err), err
    assert text[0].startswith("plan fast-hover: 1 conditions, 3 checks")
    assert text[1] == "trim and linearise hover"
    results = [i for i, line in enumerate(text) if line.startswith("PASS pitch-bandwidth-hover")]
    assert results and results[0] < text.index(f"write the report to {tmp_path / 'loud'}")
    assert text[-1] == "done"
    assert main(["assess", FAST_PLAN, "-o", str(tmp_path / "quiet"), "--quiet"]) == 0
    assert capsys.readouterr().err == ""
