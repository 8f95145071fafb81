"""``hqcert derivatives static|dynamic|interference`` end to end on DUST files in tmp_path."""

import json

import numpy as np
import pytest
import yaml

from aerodata_cases import GEOMETRY, history, pitch_run, steady_run
from hqcert.aerodata.run import RunDescription
from hqcert.aerodata.synthetic import (
    Disturbances,
    SyntheticAero,
    constant_loads_aero,
    equivalent_derivatives,
    synthetic_loads,
    write_case,
)
from hqcert.cli.main import main

ROTORS = ("R1L", "R1R", "R2L", "R2R", "R3L", "R3R", "R4L", "R4R")


@pytest.fixture(scope="module")
def static_case(tmp_path_factory):
    folder = tmp_path_factory.mktemp("static")
    cases = []
    for i, alpha in enumerate((-4, 0, 4, 8, 10, 12, 14)):
        run = steady_run(alpha_deg=alpha, component="wing")
        cases.append((f"alpha_{alpha}.dat", run, history(run, i, duration_s=2.0)))
    write_case(folder, cases)
    return folder


def test_static_command_writes_table_figure_and_json(static_case, tmp_path, capsys):
    out, svg = tmp_path / "wing.csv", tmp_path / "wing.svg"
    code = main(
        [
            "derivatives",
            "static",
            str(static_case),
            "--json",
            "--output",
            str(out),
            "--svg",
            str(svg),
            "--surface",
            "wing_fuselage",
            "--uncertainty",
            str(tmp_path / "u.yaml"),
        ]
    )
    captured = capsys.readouterr()
    assert code == 0 and f"wrote {out}" in captured.err
    data = json.loads(captured.out)
    d = data["results"]["wing"]["derivatives"]["cl_alpha_per_rad"]
    assert d["ci_low_per_rad"] <= 4.8 <= d["ci_high_per_rad"]
    assert data["results"]["wing"]["stall"]["angle_deg"] == 10.0
    assert out.read_text().splitlines()[1] == "alpha_deg,cl,cd,cm,cl_std,cd_std,cm_std"
    assert svg.read_text().startswith("<svg")
    entries = yaml.safe_load((tmp_path / "u.yaml").read_text())["parameters"]
    assert entries[0]["path"] == "surfaces.wing_fuselage.table.cl[alpha_deg=-4]"


def test_static_command_with_explicit_files_and_run_file(static_case, capsys):
    files = [str(static_case / f"alpha_{a}.dat") for a in (0, 4, 8, 10, 12)]
    code = main(["derivatives", "static", *files, "--run", str(static_case / "run.yaml")])
    text = capsys.readouterr().out
    assert code == 0 and "5 runs" in text and "cl_alpha_per_rad" in text
    assert "stall at 10 deg" in text


def test_dynamic_command_runs_the_frequency_study(tmp_path, capsys):
    aero = SyntheticAero(lag_tau=5.0)
    cases = []
    for i, f in enumerate((1.0, 2.0, 4.0)):
        run = pitch_run(frequency_hz=f, component="wing")
        cases.append((f"pitch_{f:g}.dat", run, history(run, 20 + i, aero=aero)))
    write_case(tmp_path, cases)
    out, svg = tmp_path / "dyn.csv", tmp_path / "study.svg"
    assert (
        main(
            [
                "derivatives",
                "dynamic",
                str(tmp_path),
                "--output",
                str(out),
                "--svg",
                str(svg),
                "--json",
            ]
        )
        == 0
    )
    data = json.loads(capsys.readouterr().out)
    study = data["studies"][0]
    assert study["frequency_dependent"] is True and study["verdict"].startswith("DEPENDENT")
    k = data["runs"][0]["reduced_frequency"]
    expected = equivalent_derivatives(aero, k)["cm_q_per_rad"]
    cm_q = data["runs"][0]["regression"]["cm_q_per_rad"]
    assert abs(cm_q["value"] - expected) < 4 * cm_q["std"]
    rows = out.read_text().splitlines()
    assert rows[1].startswith("parameter,path,value,std,ci_low,ci_high")
    assert len(rows) == 2 + 3 * 6  # per run: 2 single-point + 4 regression derivatives
    assert svg.read_text().startswith("<svg")


def _interference_case(folder, tail_moment_nm=1.0):
    base = {**GEOMETRY, "moment_ref_m": (0.0, 0.0, 0.0)}
    targets = [
        ("tail", "with_rotors", 0.38 - 0.93, -0.43 + tail_moment_nm),
        ("tail", "without_rotors", 0.38, -0.43),
        ("wing", "with_rotors", 17.5, 0.5),
        ("wing", "without_rotors", 20.0, 0.5),
    ]
    for name in ROTORS:
        targets.append((name, "with_rotors", 8.4 + (0.05 if name[1] in "13" else -0.2), 0.0))
        targets.append((name, "without_rotors", 8.4, 0.0))
    cases = []
    for i, (component, configuration, lift, moment) in enumerate(targets):
        run = RunDescription(**base, component=component, configuration=configuration)
        h = synthetic_loads(
            constant_loads_aero(run, lift_n=lift, pitch_nm=moment),
            run,
            duration_s=0.5,
            dt_s=1e-3,
            rng=np.random.default_rng(i),
            disturbances=Disturbances(noise_force_n=0.01, noise_moment_nm=0.002),
            component=component,
        )
        cases.append((f"{component}_{configuration}.dat", run, h))
    write_case(folder, cases)


def test_interference_command_fails_the_tolerance_check(tmp_path, capsys):
    _interference_case(tmp_path)
    out = tmp_path / "tables"
    code = main(
        [
            "derivatives",
            "interference",
            str(tmp_path),
            "--thrust-per-pct-n",
            "0.22",
            "--output",
            str(out),
            "--svg",
            str(tmp_path / "t.svg"),
        ]
    )
    text = capsys.readouterr().out
    assert code == 1 and "FAIL" in text
    rows = (out / "throttle_corrections.csv").read_text().splitlines()
    r2l = next(r.split(",") for r in rows if ",R2L," in r)
    # by hand: (0.2 + 0.125·3.43 + 0.925926·1.0) / 0.22 = 7.07 %
    assert float(r2l[7]) == pytest.approx((0.2 + 0.125 * 3.43 + 0.925926) / 0.22, abs=0.05)
    assert r2l[-1] == "outside"
    tail = (out / "interference_tail.csv").read_text().splitlines()
    assert tail[1].startswith("alpha_deg,airspeed_m_s,delta_lift_n,delta_moment_nm")
    assert (tmp_path / "t.svg").read_text().startswith("<svg")


def test_interference_command_passes_with_small_offsets_and_model_slope(tmp_path, capsys):
    _interference_case(tmp_path, tail_moment_nm=0.2)
    assert main(["derivatives", "interference", str(tmp_path), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    slopes = [c["thrust_per_pct_n"] for c in data["results"][0]["corrections"]]
    # the trimmed reference model at 6 m/s: about the paper's 0.22 N per throttle %
    assert slopes == pytest.approx([0.22] * 8, rel=0.1)
    assert data["results"][0]["passed"] is True


def test_bad_input_exits_2_with_a_message(tmp_path, capsys):
    assert main(["derivatives", "static", str(tmp_path)]) == 2
    assert "no run description" in capsys.readouterr().err
    run = steady_run(component="wing")
    write_case(tmp_path, [("a.dat", run, history(run, 0, duration_s=1.0))])
    (tmp_path / "b.dat").write_text(" # t Fx\n0 1 2\n")
    assert (
        main(
            ["derivatives", "static", str(tmp_path / "b.dat"), "--run", str(tmp_path / "run.yaml")]
        )
        == 2
    )
    assert "no run description for load file 'b.dat'" in capsys.readouterr().err
    (tmp_path / "a.dat").write_text(" # t Fx\n0 1 2 3 4 5 6\n0.1 1 2 3 4\n")
    assert main(["derivatives", "static", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "a.dat" in err and "line 3 has 5 columns" in err and "Traceback" not in err
    assert main(["derivatives", "dynamic", str(tmp_path / "missing")]) == 2


def test_a_folder_of_symlinked_load_files_is_read(static_case, tmp_path, capsys):
    import os

    linked = tmp_path / "linked"
    linked.mkdir()
    for file in static_case.iterdir():
        os.symlink(file, linked / file.name)
    assert main(["derivatives", "static", str(linked), "--json"]) == 0
    direct = capsys.readouterr().out
    assert main(["derivatives", "static", str(static_case), "--json"]) == 0
    assert json.loads(direct)["results"] == json.loads(capsys.readouterr().out)["results"]
