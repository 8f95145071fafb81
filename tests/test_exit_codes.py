"""Exit codes that cannot be confused: 0 pass, 1 failed check, 2 bad input, 3 internal, 130."""

import os
import signal
import subprocess
import sys

import pytest

import hqcert.cli.main as cli
from hqcert.cli.main import main


def _stub(monkeypatch, behaviour):
    monkeypatch.setitem(cli._COMMANDS, "schema", behaviour)


def _raise(exc):
    def command(args):
        raise exc

    return command


def test_unexpected_error_is_internal_3_not_a_failed_check(monkeypatch, capsys):
    _stub(monkeypatch, _raise(ZeroDivisionError("float division by zero")))
    assert main(["schema", "plan"]) == cli.EXIT_INTERNAL == 3
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert err.startswith("hqcert: internal error: ZeroDivisionError: float division by zero")
    assert "--debug" in err


def test_debug_shows_the_traceback(monkeypatch):
    _stub(monkeypatch, _raise(ZeroDivisionError("x")))
    with pytest.raises(ZeroDivisionError):
        main(["--debug", "schema", "plan"])


def test_ctrl_c_is_130_with_one_line(monkeypatch, capsys):
    _stub(monkeypatch, _raise(KeyboardInterrupt()))
    assert main(["schema", "plan"]) == 130
    err = capsys.readouterr().err
    assert err == "hqcert: interrupted; no output written\n"


def test_ctrl_c_names_the_resume_folder():
    class Args:
        command = "assess"
        resume = "runs/batches"

    assert "rerun with --resume runs/batches to continue" in cli._interrupted_line(Args())
    Args.resume = None
    assert "with --resume FOLDER a rerun continues" in cli._interrupted_line(Args())


def test_unwritable_file_is_bad_input(monkeypatch, capsys):
    _stub(monkeypatch, _raise(PermissionError(13, "Permission denied", "/ro/out.csv")))
    assert main(["schema", "plan"]) == 2
    assert capsys.readouterr().err == "hqcert: error: /ro/out.csv: Permission denied\n"


@pytest.mark.parametrize("epoch", ["abc", "1e9", "99999999999999999999"])
def test_malformed_source_date_epoch_is_refused(monkeypatch, capsys, epoch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", epoch)
    assert main(["schema", "plan"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("hqcert: error: SOURCE_DATE_EPOCH: must be whole seconds") and (
        err.count("\n") == 1
    )


def _cli(body: str) -> subprocess.Popen:
    """The real console entry point in a child process, with ``schema`` replaced by ``body``."""
    lines = [
        "import sys, time",
        "import hqcert.cli.main as cli",
        "def command(args):",
        *("    " + line for line in body.splitlines()),
        'cli._COMMANDS["schema"] = command',
        'sys.exit(cli.main(["schema", "plan"]))',
    ]
    env = {k: v for k, v in os.environ.items() if k != "SOURCE_DATE_EPOCH"}
    return subprocess.Popen(
        [sys.executable, "-c", "\n".join(lines)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )


@pytest.mark.slow  # a child process imports the package (about 5 s)
@pytest.mark.parametrize(
    ("body", "code", "line"),
    [
        ("return 0", 0, ""),
        ("return 1", 1, ""),
        (
            "raise cli.InputError('bad', file='f.yaml', field='x')",
            2,
            "hqcert: error: f.yaml: x: bad\n",
        ),
        ("raise RuntimeError('boom')", 3, "hqcert: internal error: RuntimeError: boom"),
    ],
)
def test_exit_code_classes_in_a_real_process(body, code, line):
    process = _cli(body)
    _, err = process.communicate(timeout=120)
    assert process.returncode == code
    assert err.startswith(line) and "Traceback" not in err


@pytest.mark.slow
@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM])
def test_interrupt_and_termination_in_a_real_process(signum):
    process = _cli("print('ready', flush=True)\ntime.sleep(60)")
    assert process.stdout.readline() == "ready\n"
    process.send_signal(signum)
    _, err = process.communicate(timeout=60)
    assert process.returncode == 130
    assert err == "hqcert: interrupted; no output written\n"


@pytest.mark.slow
def test_ctrl_c_during_an_assessment_leaves_no_outputs(tmp_path):
    from pathlib import Path

    plan = Path(__file__).parent / "data" / "plan-fast.yaml"
    out = tmp_path / "report"
    env = {k: v for k, v in os.environ.items() if k != "SOURCE_DATE_EPOCH"}
    process = subprocess.Popen(
        [sys.executable, "-m", "hqcert.cli.main", "assess", str(plan), "-o", str(out)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )
    for line in process.stderr:  # the run says each stage on stderr
        if "trim and linearise" in line:
            break
    process.send_signal(signal.SIGINT)
    _, err = process.communicate(timeout=120)
    assert process.returncode == 130
    assert "Traceback" not in err and err.strip().splitlines()[-1].startswith(
        "hqcert: interrupted; no output written"
    )
    assert not out.exists()
