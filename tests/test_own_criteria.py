"""The user's own criteria: files named by the plan or on the command line replace or add
criteria; every check names the file its criterion came from and that file's hash."""

import hashlib
import json
from pathlib import Path

import pytest
import yaml

from hqcert.cli.main import main
from hqcert.criteria.library import load_criteria
from hqcert.errors import InputError
from hqcert.fidelity.tolerances import load_tolerances
from hqcert.mhqrm.matrix import load_mhqrm
from hqcert.resources import data_dir

MODEL = data_dir("models") / "polimi-evtol" / "aircraft.yaml"
PITCH = "ads33e.bandwidth.pitch.hover.other_mte"


def _own_criteria(level_1_2_rad_s: float, *, new_id: str | None = None) -> dict:
    """A criteria file with one pitch-bandwidth chart whose Level 1/2 boundary starts at
    ``level_1_2_rad_s`` (the nominal hover ω_BW of the reference vehicle is about 6.3 rad/s)."""
    return {
        "schema_version": 1,
        "document": "own-copy",
        "documents": {"own-copy": "ADS-33E-PRF, Figure 3.3-1, digitised from our licensed copy"},
        "criteria": [
            {
                "id": new_id or PITCH,
                "title": "Pitch attitude bandwidth, hover, all other MTEs (own digitisation)",
                "document": "own-copy",
                "source": "Figure digitised at 300 dpi, two readers",
                "status": "sourced",
                "status_note": "digitised by the applicant from the standard",
                "axis": "pitch",
                "flight_phase": "hover_low_speed",
                "mte": "all_other",
                "kind": "chart",
                "metric": {"name": "bandwidth", "x": "omega_bw_rad_s", "y": "tau_p_s"},
                "chart": {
                    "better": "below",
                    "x_range": [0.0, 10.0],
                    "y_range": [0.0, 0.4],
                    "level_1_2": {
                        "status": "sourced",
                        "points": [[level_1_2_rad_s, 0.0], [level_1_2_rad_s, 0.2], [10.0, 0.2]],
                    },
                    "level_2_3": {
                        "status": "sourced",
                        "points": [[0.8, 0.0], [0.8, 0.3], [10.0, 0.3]],
                    },
                },
            }
        ],
    }


def _write(path: Path, data: dict) -> Path:
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def _plan(tmp_path: Path, **extra) -> Path:
    plan = {
        "schema_version": 1,
        "name": "own-criteria",
        "model": str(MODEL),
        "conditions": [{"name": "hover", "speed_m_s": 0.0}],
        "checks": [
            {
                "id": "pitch-bandwidth-hover",
                "metric": "bandwidth",
                "condition": "hover",
                "axis": "pitch",
                "criterion": PITCH,
            }
        ],
        "settings": {"n_grid": 500},
        **extra,
    }
    return _write(tmp_path / "plan.yaml", plan)


def test_a_later_file_replaces_a_bundled_id_and_adds_a_new_one(tmp_path):
    own = _write(tmp_path / "own.yaml", _own_criteria(7.0))
    extra = _write(tmp_path / "extra.yaml", _own_criteria(3.0, new_id="own.bandwidth.pitch"))
    bundled = load_criteria()
    library = load_criteria(overrides=[own, extra])
    assert library.ids == (*bundled.ids, "own.bandwidth.pitch")  # replaced in place
    assert library.get(PITCH).status == "sourced"
    assert library.get(PITCH).chart.level_1_2.points[0] == (7.0, 0.0)
    assert library.origin(PITCH) == own
    assert library.origin("own.bandwidth.pitch") == extra
    assert library.origin("ads33e.heave.hover").name == "ads33e.yaml"
    assert library.files[-2:] == (own, extra)


def test_ids_still_repeat_only_in_override_files(tmp_path):
    own = _write(tmp_path / "own.yaml", _own_criteria(7.0))
    with pytest.raises(InputError, match="already defined"):
        load_criteria([own, own])


@pytest.mark.slow
def test_strict_plan_with_own_stricter_boundary_turns_level_2_and_exits_1(tmp_path, capsys):
    own = _write(tmp_path / "own-criteria.yaml", _own_criteria(7.0))
    out = tmp_path / "report"
    plan = _plan(tmp_path, strict=True, criteria=["own-criteria.yaml"])
    assert main(["assess", str(plan), "--output", str(out)]) == 1
    stdout = capsys.readouterr().out
    assert "FAIL — gated checks failing: pitch-bandwidth-hover" in stdout
    results = json.loads((out / "results.json").read_text())
    check = results["checks"][0]
    digest = hashlib.sha256(own.read_bytes()).hexdigest()
    assert (check["level"], check["status"]) == (2, "sourced")
    assert (check["criterion_file"], check["criterion_sha256"]) == ("own-criteria.yaml", digest)
    inputs = {(f["role"], f["path"]): f["sha256"] for f in results["provenance"]["inputs"]}
    assert inputs[("criteria", "own-criteria.yaml")] == digest
    html = (out / "index.html").read_text()
    assert "own-criteria.yaml" in html and digest in html


@pytest.mark.slow
def test_command_line_criteria_come_after_the_plans(tmp_path):
    _write(tmp_path / "own-criteria.yaml", _own_criteria(7.0))
    looser = _write(tmp_path / "looser.yaml", _own_criteria(3.0))
    out = tmp_path / "report"
    plan = _plan(tmp_path, criteria=["own-criteria.yaml"])
    assert main(["assess", str(plan), "-o", str(out), "--criteria", str(looser)]) == 0
    check = json.loads((out / "results.json").read_text())["checks"][0]
    assert check["level"] == 1 and check["criterion_file"] == "looser.yaml"


def test_a_missing_own_criteria_file_exits_2_naming_it(tmp_path, capsys):
    plan = _plan(tmp_path, criteria=["absent.yaml"])
    assert main(["assess", str(plan), "-o", str(tmp_path / "out")]) == 2
    assert "absent.yaml" in capsys.readouterr().err


def test_own_tolerance_file_replaces_a_test_and_adds_one(tmp_path):
    bundled = load_tolerances()
    data = yaml.safe_load((data_dir("requirements") / "cs-fstd-h.yaml").read_text())
    trim = next(t for t in data["tests"] if t["id"] == "2.b.1")
    trim["checks"][1]["abs"] = 0.5  # pitch attitude within 0.5 deg instead of 1.5
    extra = dict(trim, id="9.z.1", name="Own trim test")
    own = _write(tmp_path / "own-tolerances.yaml", {"tests": [trim, extra]})
    library = load_tolerances(overrides=[own])
    assert library.ids == (*bundled.ids, "9.z.1")
    assert library.get("2.b.1").checks[1].abs == 0.5
    assert bundled.get("2.b.1").checks[1].abs == 1.5
    assert library.files[-1] == own
    with pytest.raises(InputError, match=r"own-tolerances.yaml: colour: unknown keys"):
        load_tolerances(overrides=[_write(own, {"tests": [trim], "colour": "red"})])


def test_own_mhqrm_table_adds_a_phase(tmp_path):
    data = yaml.safe_load((data_dir("requirements") / "mhqrm-vtol2135.yaml").read_text())
    hover = dict(data["phases"]["cruise"], label="Hover (own table)")
    own = _write(tmp_path / "own-mhqrm.yaml", {"phases": {"hover": hover}})
    matrix = load_mhqrm(overrides=[own])
    assert list(matrix.phases) == ["cruise", "hover"]
    assert matrix.phases["hover"].label == "Hover (own table)"
    assert matrix.cell("hover", "NFE", "light", "nominal") == matrix.cell(
        "cruise", "NFE", "light", "nominal"
    )


def test_command_line_mhqrm_table_is_read_after_the_plans_and_hashed(tmp_path):
    data = yaml.safe_load((data_dir("requirements") / "mhqrm-vtol2135.yaml").read_text())
    hover = dict(data["phases"]["cruise"], label="Hover (own table)")
    own = _write(tmp_path / "own-mhqrm.yaml", {"phases": {"own-hover": hover}})
    plan = _plan(tmp_path, mhqrm={"tables": {"hover": "own-hover"}, "calm_air_as": "light"})
    plan_data = yaml.safe_load(plan.read_text())
    plan_data["conditions"][0].update(phase="hover", envelope="NFE")
    _write(plan, plan_data)
    out = tmp_path / "report"
    # without the table the plan names a phase table that does not exist: bad input
    assert main(["assess", str(plan), "-o", str(out)]) == 2
    assert main(["assess", str(plan), "-o", str(out), "--mhqrm-table", str(own)]) == 0
    results = json.loads((out / "results.json").read_text())
    inputs = {
        (f["role"], Path(f["path"]).name): f["sha256"] for f in results["provenance"]["inputs"]
    }
    assert inputs[("MHQRM table", "own-mhqrm.yaml")] == hashlib.sha256(own.read_bytes()).hexdigest()
    assert "Hover (own table)" in (out / "index.html").read_text()


def test_command_line_mhqrm_table_without_an_mhqrm_section_exits_2(tmp_path, capsys):
    own = _write(tmp_path / "own-mhqrm.yaml", {"phases": {}})
    plan = _plan(tmp_path)
    assert main(["assess", str(plan), "-o", str(tmp_path / "o"), "--mhqrm-table", str(own)]) == 2
    assert "no mhqrm section" in capsys.readouterr().err
