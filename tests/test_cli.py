"""The command line end to end: assess, bandwidth, modes; exit codes and report contents."""

import json
import math
import shutil
from pathlib import Path
from xml.etree import ElementTree

import pytest
import yaml

from hqcert.cli.main import main
from hqcert.resources import data_dir

FAST_PLAN = Path(__file__).resolve().parent / "data" / "plan-fast.yaml"


def _plan_copy(model_folder, tmp_path, change=None):
    plan = yaml.safe_load(FAST_PLAN.read_text())
    plan["model"] = str(model_folder / "aircraft.yaml")
    if change:
        change(plan)
    path = tmp_path / "plan.yaml"
    path.write_text(yaml.safe_dump(plan, sort_keys=False))
    return path


@pytest.mark.slow
def test_assess_fast_plan_passes_and_writes_report(tmp_path, capsys):
    out = tmp_path / "report"
    assert main(["assess", str(FAST_PLAN), "--output", str(out)]) == 0
    stdout = capsys.readouterr().out
    assert "PASS — all 3 gated checks meet their required Level" in stdout
    results = json.loads((out / "results.json").read_text())
    assert results["passed"] is True
    assert [c["id"] for c in results["checks"]] == [
        "pitch-bandwidth-hover",
        "roll-bandwidth-hover",
        "yaw-bandwidth-hover",
    ]
    statuses = {"pitch": "illustrative", "roll": "illustrative", "yaw": "provisional"}
    for check in results["checks"]:
        assert check["level"] == 1 and check["status"] == statuses[check["axis"]]
    caveats = {c["axis"]: c["caveat"] for c in results["checks"]}
    assert caveats["pitch"] == "illustrative boundary, not a regulatory value"
    assert caveats["yaw"] == (
        "provisional boundary: single secondary source, verify against the standard"
    )
    html = (out / "index.html").read_text()
    assert html.count("<svg") == 6  # a Bode plot and an HQ chart per check
    assert "illustrative boundary, not a regulatory value" in html
    assert "polimi-evtol" in html and "SHA-256" in html


@pytest.mark.slow
def test_assess_default_output_is_reports_plan_name(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["assess", str(FAST_PLAN)]) == 0
    assert (tmp_path / "reports" / "fast-hover" / "index.html").is_file()


def _edit_laws(model_folder, **changes):
    aircraft = model_folder / "aircraft.yaml"
    data = yaml.safe_load(aircraft.read_text())
    for path, value in changes.items():
        node = data["control_laws"]
        *parents, key = path.split("__")
        for parent in parents:
            node = node[parent]
        node[key] = value
    aircraft.write_text(yaml.safe_dump(data, sort_keys=False))


@pytest.mark.slow
def test_failing_gate_exits_1_and_names_the_check(model_copy, tmp_path, capsys):
    # a soft pitch attitude loop (omega_BW about 1.0 rad/s) falls in Level 2 of the chart
    _edit_laws(
        model_copy,
        pitch__attitude_gain_nm_per_rad=0.8,
        pitch__rate_gain_nm_s_per_rad=0.1,
        pitch__integral_gain_nm_per_rad_s=0.0,
    )
    out = tmp_path / "report"
    assert main(["assess", str(_plan_copy(model_copy, tmp_path)), "-o", str(out)]) == 1
    stdout = capsys.readouterr().out
    results = json.loads((out / "results.json").read_text())
    assert results["gated_failures"] == ["pitch-bandwidth-hover"]
    assert "FAIL pitch-bandwidth-hover: Level 2 (required 1)" in stdout
    assert "FAIL — gated checks failing: pitch-bandwidth-hover" in stdout
    check = results["checks"][0]
    assert check["level"] == 2 and "Level 1 is required" in check["reason"]
    assert -100 < check["margin_pct"] < 0
    junit = ElementTree.parse(out / "junit.xml").getroot()
    failed = [c for c in junit.iter("testcase") if c.find("failure") is not None]
    assert [c.get("name") for c in failed] == ["pitch-bandwidth-hover"]
    assert "Level 2" in failed[0].find("failure").get("message")


@pytest.mark.slow
def test_unstable_closed_loop_fails_with_the_mode_named(model_copy, tmp_path, capsys):
    _edit_laws(model_copy, computation_delay_s=0.12)  # destabilises the attitude loops
    out = tmp_path / "report"
    assert main(["assess", str(_plan_copy(model_copy, tmp_path)), "-o", str(out)]) == 1
    results = json.loads((out / "results.json").read_text())
    for check in results["checks"]:
        assert check["level"] is None and check["passed"] is False
        assert check["reason"].startswith("closed loop unstable")


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda p: p.update(colour="red"), "colour: unknown key"),
        (lambda p: p["checks"][0].update(condition="cruise"), "unknown condition"),
        (lambda p: p["checks"][0].update(criterion="ads33e.nope"), "ads33e.nope"),
        (lambda p: p.update(strict=True), "strict runs refuse it"),
    ],
)
def test_bad_plan_exits_2_with_one_line(model_copy, tmp_path, capsys, change, message):
    plan = _plan_copy(model_copy, tmp_path, change)
    assert main(["assess", str(plan), "-o", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1
    assert not (tmp_path / "out").exists()


def test_missing_plan_exits_2(tmp_path, capsys):
    assert main(["assess", str(tmp_path / "nope.yaml")]) == 2
    assert "file not found" in capsys.readouterr().err


@pytest.mark.slow
def test_plan_text_is_escaped_in_html(model_copy, tmp_path):
    plan = _plan_copy(
        model_copy, tmp_path, lambda p: p.update(description="<script>alert(1)</script> & co")
    )
    main(["assess", str(plan), "-o", str(tmp_path / "out")])
    html = (tmp_path / "out" / "index.html").read_text()
    assert "<script>" not in html
    assert "&lt;script&gt;alert(1)&lt;/script&gt; &amp; co" in html


@pytest.mark.slow
def test_same_inputs_and_epoch_give_identical_outputs(tmp_path, monkeypatch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1700000000")
    for name in ("a", "b"):
        assert main(["assess", str(FAST_PLAN), "-o", str(tmp_path / name)]) == 0
    for file in ("index.html", "results.json", "report.pdf", "junit.xml"):
        assert (tmp_path / "a" / file).read_bytes() == (tmp_path / "b" / file).read_bytes()
    assert "2023-11-14 22:13:20 UTC" in (tmp_path / "a" / "index.html").read_text()


def test_bandwidth_cli_closed_form(capsys):
    # K e^{-tau s}/s: omega_BW,phase = pi/(4 tau), omega_180 = pi/(2 tau), tau_p = tau/2
    assert main(["bandwidth", "--num", "3", "--den", "1,0", "--delay", "0.08", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert list(out)[:7] == [
        "omega_bw_rad_s",
        "omega_bw_phase_rad_s",
        "omega_bw_gain_rad_s",
        "omega_180_rad_s",
        "tau_p_s",
        "limited_by",
        "reason",
    ]
    assert out["omega_bw_phase_rad_s"] == pytest.approx(math.pi / 0.32, rel=1e-9)
    assert out["omega_180_rad_s"] == pytest.approx(math.pi / 0.16, rel=1e-9)
    assert out["tau_p_s"] == pytest.approx(0.04, rel=1e-9)


def test_bandwidth_cli_undefined_reports_reason(capsys):
    # K/(s(Ts+1)): omega_BW,phase = 1/T, no -180 deg crossing
    assert main(["bandwidth", "--num", "2", "--den", "0.5 1 0", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["omega_bw_phase_rad_s"] == pytest.approx(2.0, rel=1e-9)
    assert out["omega_180_rad_s"] is None and out["tau_p_s"] is None
    assert "-180" in out["reason"]


def test_bandwidth_cli_linear_file_integrating_a_rate(tmp_path, capsys):
    # q/d = K/(T s + 1) with an input delay; integrated: K e^{-tau s}/(s (T s + 1))
    model = {
        "name": "rate",
        "states": [{"name": "q", "unit": "rad/s"}],
        "inputs": [{"name": "d_lon", "unit": "%", "delay_s": 0.05}],
        "A": [[-2.0]],
        "B": [[1.0]],
    }
    path = tmp_path / "rate.yaml"
    path.write_text(yaml.safe_dump(model))
    assert (
        main(["bandwidth", str(path), "--input", "d_lon", "--output", "q", "--integrate", "--json"])
        == 0
    )
    out = json.loads(capsys.readouterr().out)
    w = out["omega_bw_phase_rad_s"]  # -90 - atan(w/2) - w*0.05 (deg) = -135
    assert math.degrees(math.atan(w / 2) + 0.05 * w) == pytest.approx(45.0, abs=1e-8)


def test_bandwidth_cli_of_an_unstable_system_is_null_with_the_reason(tmp_path, capsys):
    # 1/(s - 1) has phase bandwidth 1 rad/s by the formula, but it diverges: no numbers
    assert main(["bandwidth", "--num", "1", "--den", "1 -1", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert [out[k] for k in ("omega_bw_rad_s", "omega_180_rad_s", "tau_p_s")] == [None] * 3
    assert out["reason"].startswith("closed loop unstable") and "λ = 1+0j" in out["reason"]
    # a linear-model file whose rate loop diverges (q' = 0.5 q + d_lon), integrated to attitude
    model = {
        "name": "diverging",
        "states": [{"name": "q", "unit": "rad/s"}],
        "inputs": [{"name": "d_lon", "unit": "%"}],
        "A": [[0.5]],
        "B": [[1.0]],
    }
    path = tmp_path / "diverging.yaml"
    path.write_text(yaml.safe_dump(model))
    args = ["bandwidth", str(path), "--input", "d_lon", "--output", "q", "--integrate", "--json"]
    assert main(args) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["omega_bw_phase_rad_s"] is None and "λ = 0.5+0j" in out["reason"]


@pytest.mark.slow
def test_bandwidth_cli_of_an_aircraft_reads_the_response_type_of_its_control_law(tmp_path, capsys):
    aircraft = data_dir("models") / "polimi-evtol"
    channel = ["--input", "d_lon", "--output", "theta", "--json"]
    assert main(["bandwidth", str(aircraft), *channel]) == 0
    default = json.loads(capsys.readouterr().out)
    assert main(["bandwidth", str(aircraft), *channel, "--response-type", "rate"]) == 0
    rate = json.loads(capsys.readouterr().out)
    # the reference vehicle's pitch law is ACAH: the phase bandwidth, as in the assessment
    assert default["response_type"] == "acah" and rate["response_type"] == "rate"
    assert default["omega_bw_rad_s"] == default["omega_bw_phase_rad_s"]
    assert rate["omega_bw_rad_s"] == rate["omega_bw_gain_rad_s"] < default["omega_bw_rad_s"]
    # the same aircraft with a 0.16 s computation delay diverges at hover
    copy = tmp_path / "slow-computer"
    shutil.copytree(aircraft, copy)
    spec = copy / "aircraft.yaml"
    text = spec.read_text()
    assert "computation_delay_s: 0.010" in text
    spec.write_text(text.replace("computation_delay_s: 0.010", "computation_delay_s: 0.160"))
    assert main(["bandwidth", str(copy), *channel]) == 0
    slow = json.loads(capsys.readouterr().out)
    assert slow["omega_bw_rad_s"] is None and slow["tau_p_s"] is None
    assert slow["reason"].startswith("closed loop unstable")


@pytest.mark.parametrize(
    "args, message",
    [
        (["bandwidth", "--num", "1"], "--den"),
        (["bandwidth", "--num", "1", "--den", "1,0", "--delay", "-0.1"], "delay"),
        (["bandwidth", "--num", "1", "--den", "0"], "non-zero"),
    ],
)
def test_bandwidth_cli_bad_input_exits_2(capsys, args, message):
    assert main(args) == 2
    assert message in capsys.readouterr().err


def test_bandwidth_cli_delay_too_large_to_represent_is_one_error_line_without_warnings(capsys):
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a numpy overflow warning would fail the call
        assert main(["bandwidth", "--num", "4", "--den", "1,2,0", "--delay", "1e308"]) == 2
    err = capsys.readouterr().err
    assert err.strip().splitlines() == [
        "hqcert: error: response: response must be finite and nonzero in the search band"
    ]


def test_modes_cli_json_for_a_second_order_system(tmp_path, capsys):
    # x'' + 2 zeta wn x' + wn^2 x = 0 with wn = 2, zeta = 0.25
    model = {
        "name": "osc",
        "states": [{"name": "x"}, {"name": "xdot"}],
        "inputs": [{"name": "u"}],
        "A": [[0.0, 1.0], [-4.0, -1.0]],
        "B": [[0.0], [1.0]],
    }
    path = tmp_path / "osc.yaml"
    path.write_text(yaml.safe_dump(model))
    assert main(["modes", str(path), "--json"]) == 0
    modes = json.loads(capsys.readouterr().out)
    assert len(modes) == 2
    assert set(modes[0]) >= {
        "real",
        "imag",
        "omega_n_rad_s",
        "zeta",
        "period_s",
        "t_half_s",
        "t_double_s",
        "dominant_states",
    }
    assert modes[0]["omega_n_rad_s"] == pytest.approx(2.0)
    assert modes[0]["zeta"] == pytest.approx(0.25)
    assert modes[0]["period_s"] == pytest.approx(2 * math.pi / (2 * math.sqrt(1 - 0.25**2)))
    assert modes[0]["t_half_s"] == pytest.approx(math.log(2) / 0.5)


def test_trim_cli_json_keys_and_per_rotor_values(capsys):
    assert main(["trim", "models/polimi-evtol", "--speed-m-s", "0", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert {"theta_deg", "phi_deg", "rotors", "residuals"} <= set(out)
    assert [r["name"] for r in out["rotors"]][:2] == ["R1L", "R1R"]
    assert set(out["rotors"][0]) >= {"name", "x_m", "y_m", "rpm", "throttle_pct"}
    thrust = sum(r["thrust_n"] for r in out["rotors"])
    assert thrust == pytest.approx(7.1 * 9.80665, rel=1e-9)
    assert out["rotors"][0]["x_m"] == pytest.approx(0.6)


def test_trim_cli_interference_switch(capsys):
    throttles = {}
    for switch in ("on", "off"):
        assert (
            main(
                [
                    "trim",
                    "models/polimi-evtol",
                    "--speed-m-s",
                    "6",
                    "--interference",
                    switch,
                    "--json",
                ]
            )
            == 0
        )
        out = json.loads(capsys.readouterr().out)
        assert out["interference"] is (switch == "on")
        throttles[switch] = [r["throttle_pct"] for r in out["rotors"]]
    assert throttles["on"][0] < throttles["off"][0] and throttles["on"][2] > throttles["off"][2]


def test_trim_cli_untrimmable_exits_2_naming_the_limit(capsys):
    assert main(["trim", "models/polimi-evtol", "--speed-m-s", "30"]) == 2
    err = capsys.readouterr().err
    assert "cannot trim at 30.0 m/s" in err and "rotor" in err and err.count("\n") == 1


def test_linearize_cli_writes_a_loadable_schedule(tmp_path, capsys):
    from hqcert.model.linear_io import load_linear

    out = str(tmp_path / "hover_{speed}.yaml")
    assert main(["linearize", "models/polimi-evtol", "--speed-m-s", "0", "6", "--out", out]) == 0
    for speed in ("0", "6"):
        model = load_linear(tmp_path / f"hover_{speed}.yaml")
        assert model.input_names[0] == "d_lon" and len(model.internal_delays) == 10
    assert (
        main(
            [
                "linearize",
                "models/polimi-evtol",
                "--speed-m-s",
                "0",
                "6",
                "--out",
                str(tmp_path / "x.yaml"),
            ]
        )
        == 2
    )
