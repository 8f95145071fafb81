"""Output safety: all-or-nothing output sets, no output over an input, names confined."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from aerodata_cases import history, steady_run
from hqcert.aerodata.synthetic import write_case
from hqcert.atomic import (
    all_or_nothing,
    check_output_file,
    check_output_folder,
    fill,
    safe_name,
    unique_safe_names,
    write_text_atomic,
)
from hqcert.cli.main import main
from hqcert.errors import InputError
from hqcert.reading import read_yaml


def test_failure_half_way_leaves_nothing(tmp_path):
    out = tmp_path / "new" / "deeper"
    with pytest.raises(RuntimeError), all_or_nothing():
        write_text_atomic(out / "table.csv", "a\n")
        write_text_atomic(out / "figure.svg", "<svg/>")
        raise RuntimeError("the figure failed")
    assert list(tmp_path.iterdir()) == []  # neither the files nor the folders made for them


def test_interrupt_half_way_keeps_the_old_file(tmp_path):
    old = tmp_path / "table.csv"
    old.write_text("old\n")
    with pytest.raises(KeyboardInterrupt), all_or_nothing():
        write_text_atomic(old, "new\n")
        raise KeyboardInterrupt
    assert old.read_text() == "old\n" and [p.name for p in tmp_path.iterdir()] == ["table.csv"]


def test_files_appear_together_at_the_end(tmp_path):
    with all_or_nothing():
        write_text_atomic(tmp_path / "a.csv", "a\n")
        assert not (tmp_path / "a.csv").exists()  # staged only
        write_text_atomic(tmp_path / "b.csv", "b\n")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.csv", "b.csv"]


def test_two_outputs_to_one_file_refused(tmp_path):
    with pytest.raises(InputError, match="two outputs would be written"), all_or_nothing():
        write_text_atomic(tmp_path / "x.csv", "1\n")
        write_text_atomic(tmp_path / "sub" / ".." / "x.csv", "2\n")
    assert list(tmp_path.iterdir()) == []


def test_output_over_an_input_refused(tmp_path):
    source = tmp_path / "aircraft.yaml"
    source.write_text("mass_kg: 1.0\n")
    with pytest.raises(InputError, match="would overwrite an input"), all_or_nothing():
        read_yaml(source)
        write_text_atomic(tmp_path / "." / "aircraft.yaml", "A: []\n")
    assert source.read_text() == "mass_kg: 1.0\n"


def test_linearize_refuses_to_write_over_its_model(model_copy, capsys):
    aircraft = model_copy / "aircraft.yaml"
    before = aircraft.read_bytes()
    argv = ["linearize", str(model_copy), "--kind", "actuators", "--out", str(aircraft)]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "output would overwrite an input file of this command" in err
    assert aircraft.read_bytes() == before


def test_linearize_schedule_is_all_or_nothing(model_copy, tmp_path, capsys):
    out = tmp_path / "lin"
    argv = [
        "linearize",
        str(model_copy),
        "--kind",
        "actuators",
        "--out",
        str(out / "m{speed}.yaml"),
    ]
    assert main([*argv, "--speed-m-s", "0", "5", "0"]) == 2  # the third speed repeats the first
    assert "two outputs would be written" in capsys.readouterr().err
    assert not out.exists()


@pytest.mark.parametrize(
    ("raw", "safe"),
    [
        ("../../x", "x"),
        ("hover 6 m/s", "hover-6-m-s"),
        (".hidden", "hidden"),
        ("a" * 300, "a" * 100),
    ],
)
def test_names_from_data_become_one_component(raw, safe):
    assert safe_name(raw) == safe
    assert fill("out/{component}.csv", "component", raw) == f"out/{safe}.csv"


@pytest.mark.parametrize("raw", ["..", "/", "$\\foo{$", ""])
def test_names_with_nothing_usable_refused(raw):
    if raw == "$\\foo{$":
        assert safe_name(raw) == "foo"
        return
    with pytest.raises(InputError, match="leaves no usable file name"):
        safe_name(raw)


def test_names_colliding_after_slugging_refused():
    assert unique_safe_names(["hover", "fwd 6"]) == {"hover": "hover", "fwd 6": "fwd-6"}
    with pytest.raises(InputError, match="give the same file name 'hover-1'"):
        unique_safe_names(["hover 1", "hover/1"], "condition name")
    with pytest.raises(InputError, match="same file name"):
        unique_safe_names(["Hover", "hover"])  # one file on a case-insensitive file system


def test_output_locations_checked_before_work(tmp_path):
    a_file = tmp_path / "file"
    a_file.write_text("x")
    with pytest.raises(InputError, match="is a folder, expected an output file"):
        check_output_file(tmp_path)
    with pytest.raises(InputError, match="is a file"):
        check_output_file(a_file / "out.csv")
    with pytest.raises(InputError, match="is a file, expected an output folder"):
        check_output_folder(a_file)
    assert check_output_folder(tmp_path / "new" / "folder") == tmp_path / "new" / "folder"


def test_assess_refuses_an_output_that_is_a_file_before_the_analysis(tmp_path, capsys):
    a_file = tmp_path / "report"
    a_file.write_text("x")
    assert main(["assess", "--output", str(a_file)]) == 2  # the bundled plan is never run
    assert (
        capsys.readouterr().err
        == f"hqcert: error: {a_file}: is a file, expected an output folder\n"
    )


def test_plan_condition_names_colliding_as_file_names_refused(tmp_path, capsys):
    plan_file = tmp_path / "plan.yaml"
    plan = yaml.safe_load((Path(__file__).parent / "data" / "plan-fast.yaml").read_text())
    plan["conditions"] = [
        dict(plan["conditions"][0], name="hover 1"),
        dict(plan["conditions"][0], name="hover/1"),
    ]
    plan_file.write_text(yaml.safe_dump(plan))
    assert main(["assess", str(plan_file), "-o", str(tmp_path / "out")]) == 2
    assert "give the same file name 'hover-1'" in capsys.readouterr().err


def test_component_name_from_a_load_file_stays_in_the_output_folder(tmp_path, capsys):
    loads = tmp_path / "loads"
    cases = []
    for i, alpha in enumerate((-4, 0, 4, 8)):
        run = steady_run(alpha_deg=alpha, component="../../escape")
        cases.append((f"alpha_{alpha}.dat", run, history(run, i, duration_s=2.0)))
    write_case(loads, cases)
    out = tmp_path / "out"
    argv = ["derivatives", "static", str(loads), "--output", str(out / "{component}.csv")]
    assert main(argv) == 0, capsys.readouterr().err
    assert [p.name for p in tmp_path.rglob("*.csv")] == ["escape.csv"]
    assert (out / "escape.csv").is_file()


def _plan_with_reference(tmp_path, reference) -> Path:
    plan = yaml.safe_load((Path(__file__).parent / "data" / "plan-fast.yaml").read_text())
    plan["model"] = str(Path(__file__).resolve().parent.parent / "models" / "polimi-evtol")
    plan["fidelity"] = [
        {
            "id": "f1",
            "test": "2.b.1",
            "condition": "hover",
            "kind": "snapshot",
            "reference": str(reference),
        }
    ]
    folder = tmp_path / "plan"
    folder.mkdir()
    (folder / "plan.yaml").write_text(yaml.safe_dump(plan))
    return folder / "plan.yaml"


def test_plan_reference_outside_its_folders_refused_without_echo(tmp_path, capsys):
    secret = tmp_path / "elsewhere" / "ref.yaml"
    secret.parent.mkdir()
    secret.write_text("SECRET_VALUE: qz-unechoed-value\n")
    plan = _plan_with_reference(tmp_path, "../elsewhere/ref.yaml")
    assert main(["fidelity", str(plan)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "fidelity.0.reference" in err
    assert "leaves the plan and model folders" in err and "--allow-path" in err
    assert "SECRET_VALUE" not in err and "qz-unechoed-value" not in err
    assert main(["--allow-path", str(secret.parent), "fidelity", str(plan)]) == 2
    err = capsys.readouterr().err  # now read: refused for what it holds, not where it is
    assert "leaves the plan" not in err and f"{secret}: snapshots: Field required" in err
    assert "SECRET_VALUE" not in err and "qz-unechoed-value" not in err


def test_unwritable_output_folder_found_by_a_real_probe():
    # /proc refuses new files even for root, whose permission bits allow everything
    with pytest.raises(InputError, match="output folder is not writable"):
        check_output_folder("/proc/hqcert-report")


@pytest.mark.parametrize(
    ("change", "field"),
    [
        ({"criteria": ["/etc/hostname"]}, "criteria.0"),
        ({"tolerances": ["../../../../etc/hostname"]}, "tolerances.0"),
        ({"uncertainty_file": "/etc/hostname"}, "uncertainty_file"),
        (
            {"failures": {"file": "/etc/hostname", "cases": [{"case": "x", "checks": []}]}},
            "failures",
        ),
    ],
)
def test_every_plan_file_reference_is_confined_before_it_is_read(tmp_path, capsys, change, field):
    plan = yaml.safe_load((Path(__file__).parent / "data" / "plan-fast.yaml").read_text())
    plan["model"] = str(Path(__file__).resolve().parent.parent / "models" / "polimi-evtol")
    (tmp_path / "plan.yaml").write_text(yaml.safe_dump(plan | change))
    assert main(["assess", str(tmp_path / "plan.yaml"), "-o", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert f"{field}" in err and "leaves the plan and model folders" in err, err


def test_mathtext_in_a_name_from_data_is_drawn_as_text():
    from hqcert.report.figures import histogram_svg, sensitivity_svg

    name = "check $\\foo{$ at hover"  # mathtext would refuse this (unknown symbol)
    svg = histogram_svg("zeta", np.linspace(0.2, 0.4, 50), "-", {"$\\bar{$": 0.3}, name)
    assert name in svg and "$\\bar{$ 0.3" in svg
    svg = sensitivity_svg([("$\\bar{$", 0.5)], name)  # a tick label from data
    assert name in svg and ">$\\bar{$</text>" in svg
