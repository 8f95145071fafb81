"""Every command-line option is checked against its domain before any work (exit 2, one line)."""

import pytest

from hqcert.cli.main import main
from hqcert.dynamics.trim import TrimCondition
from hqcert.errors import InputError
from hqcert.validation import bounded_float, count, probability

BAD_OPTIONS = [
    (["assess", "--samples", "1"], "--samples: must be an integer in 2..10000000, got 1"),
    (["assess", "--samples", "100000000"], "--samples: must be an integer in 2..10000000"),
    (["assess", "--samples", "1.5"], "--samples: must be an integer, got '1.5'"),
    (["assess", "--seed", "-1"], "--seed: must be an integer >= 0, got -1"),
    (["assess", "--workers", "0"], "--workers: must be an integer >= 1, got 0"),
    (["trim", "m", "--altitude-m", "-5000"], "--altitude-m: must be within [-1000, 11000]"),
    (["trim", "m", "--flight-path-deg", "1000"], "--flight-path-deg: must be within (-90, 90)"),
    (["trim", "m", "--pitch-deg", "nan"], "--pitch-deg: must be a finite number, got 'nan'"),
    (["trim", "m", "--speed-m-s", "-3"], "--speed-m-s: must be >= 0, got -3"),
    (["trim", "m", "--turn-rate-deg-s", "inf"], "--turn-rate-deg-s: must be a finite number"),
    (["linearize", "m", "--out", "x.yaml", "--speed-m-s", "0", "-1"], "--speed-m-s: must be"),
    (["modes", "f", "--pade-order", "0"], "--pade-order: must be an integer in 1..10, got 0"),
    (["bandwidth", "--num", "nan", "--den", "1"], "--num: expected finite numbers"),
    (["bandwidth", "--num", "1", "--den", "1", "--delay", "-0.1"], "--delay: must be >= 0"),
    (["bandwidth", "--num", "1", "--den", "1", "--band", "0", "10"], "--band: must be > 0"),
    (["fidelity", "d.csv", "--duration-s", "-1"], "--duration-s: must be > 0, got -1"),
    (["fidelity", "d.csv", "--amplitude-pct", "nan"], "--amplitude-pct: must be a finite"),
    (["fidelity", "d.csv", "--start-s", "-2"], "--start-s: must be >= 0, got -2"),
    (["derivatives", "static", "p", "--confidence", "1.5"], "--confidence: must be within (0, 1)"),
    (["derivatives", "static", "p", "--confidence", "0"], "--confidence: must be within (0, 1)"),
    (["derivatives", "static", "p", "--confidence", "nan"], "--confidence: must be a finite"),
    (["derivatives", "static", "p", "--seed-deg", "inf"], "--seed-deg: must be a finite"),
    (["derivatives", "dynamic", "p", "--significance", "2"], "--significance: must be within"),
    (["derivatives", "dynamic", "p", "--skip-cycles", "-1"], "--skip-cycles: must be an integer"),
    (["derivatives", "interference", "p", "--tolerance-pct", "-1"], "--tolerance-pct: must be >"),
    (["derivatives", "interference", "p", "--thrust-per-pct-n", "0"], "--thrust-per-pct-n: must"),
]


@pytest.mark.parametrize(
    ("argv", "expected"), BAD_OPTIONS, ids=[" ".join(a) for a, _ in BAD_OPTIONS]
)
def test_option_outside_its_domain_is_one_line_exit_2(argv, expected, capsys):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert expected in err and err.count("\n") == 1 and "Traceback" not in err


def test_improper_transfer_function_refused(capsys):
    assert main(["bandwidth", "--num", "1 2 3", "--den", "1 1"]) == 2
    assert "improper transfer function: --num of degree 2 over --den of degree 1" in (
        capsys.readouterr().err
    )
    assert main(["bandwidth", "--num", "0 0 1", "--den", "1 1"]) == 0  # leading zeros ignored


def test_band_order_checked_before_work(capsys):
    argv = ["bandwidth", "--num", "1", "--den", "1 1", "--band", "10", "1"]
    assert main(argv) == 2
    assert "--band LO HI needs LO < HI, got 10 1" in capsys.readouterr().err


@pytest.mark.parametrize(
    ("fields", "message"),
    [
        ({"altitude_m": -5000.0}, "altitude_m: must be within [-1000, 11000]"),
        ({"altitude_m": 12000.0}, "altitude_m: must be within [-1000, 11000]"),
        ({"flight_path_deg": 90.0}, "flight_path_deg: must be within (-90, 90)"),
        ({"speed_m_s": 5.0, "pitch_deg": -120.0}, "pitch_deg: must be within (-90, 90)"),
    ],
)
def test_python_api_applies_the_same_domains(fields, message):
    with pytest.raises(InputError) as info:
        TrimCondition(**fields)
    assert str(info.value).startswith(message)


def test_domain_edges():
    assert bounded_float(11000, "h", low=-1000, high=11000) == 11000.0
    with pytest.raises(InputError, match="must be within"):
        bounded_float(0.0, "x", low=0.0, high=1.0, open_low=True)
    for bad in (0.0, 1.0, float("nan"), True, "0.5x"):
        with pytest.raises(InputError):
            probability(bad, "confidence")
    assert probability("0.95", "confidence") == 0.95
    assert count(3.0, "n") == 3
    for bad in (2.5, True, "x", -1):
        with pytest.raises(InputError):
            count(bad, "n")
