"""The package built as sdist, then wheel from that sdist, installs in a fresh virtual
environment, finds its bundled data and runs the README's main job from any folder."""

import json
import os
import subprocess
import sys
import sysconfig
import tomllib
from pathlib import Path

import pytest

from hqcert.resources import data_dir, example_plan

ROOT = Path(__file__).resolve().parent.parent


def test_bundled_data_folders_exist():
    assert (data_dir("models") / "polimi-evtol" / "aircraft.yaml").is_file()
    for name in ("ads33e.yaml", "mil-f-8785c.yaml", "cs-fstd-h.yaml", "ftm.yaml"):
        assert (data_dir("requirements") / name).is_file()
    assert example_plan().is_file()


def test_declared_packages_are_the_source_tree():
    """pyproject.toml lists every package of src/ (a new one must be added there)."""
    declared = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    found = {
        ".".join(init.parent.relative_to(ROOT / "src").parts)
        for init in (ROOT / "src").rglob("__init__.py")
    }
    data = {"hqcert.data.models": "models", "hqcert.data.requirements": "requirements"}
    assert set(declared["packages"]) == found | set(data)
    assert {k: v for k, v in declared["package-dir"].items() if k} == data


#: the environment of the installed package: no source tree on the path
CLEAN_ENV = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}


def _run(command: list, **kwargs) -> subprocess.CompletedProcess:
    done = subprocess.run(command, capture_output=True, text=True, env=CLEAN_ENV, **kwargs)
    assert done.returncode == 0, f"{command}\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    return done


def _wheel_from_sdist(out: Path) -> Path:
    """``python -m build --sdist``, then the wheel built from that sdist (not from the tree)."""
    _run([sys.executable, "-m", "build", "--sdist", "--outdir", str(out), str(ROOT)])
    (sdist,) = out.glob("hqcert-*.tar.gz")
    _run([sys.executable, "-m", "build", "--wheel", "--outdir", str(out), str(sdist)])
    (wheel,) = out.glob("hqcert-*.whl")
    return wheel


def _fresh_venv(folder: Path, wheel: Path) -> Path:
    """A new virtual environment with the wheel installed; the dependencies are the running
    interpreter's (a path file, so nothing is downloaded), hqcert itself only the wheel's."""
    _run([sys.executable, "-m", "venv", str(folder)])
    python = folder / "bin" / "python"
    site = _run([str(python), "-c", "import sysconfig; print(sysconfig.get_path('purelib'))"])
    (Path(site.stdout.strip()) / "shared-dependencies.pth").write_text(
        sysconfig.get_path("purelib") + "\n"
    )
    # --ignore-installed: a development install of hqcert on the shared path is neither used
    # nor touched
    pip = [str(python), "-m", "pip", "install", "--no-deps", "--no-index"]
    _run([*pip, "--ignore-installed", str(wheel)])
    return folder / "bin"


@pytest.mark.slow
def test_wheel_from_sdist_runs_the_bundled_example(tmp_path):
    """Every check kind at hover and 6 m/s, the Monte Carlo, turbulence, a failure case, the
    MHQRM matrix and the fidelity cards, run by the installed ``hqcert`` from another folder;
    exit 0; full report."""
    bin_dir = _fresh_venv(tmp_path / "venv", _wheel_from_sdist(tmp_path / "dist"))
    where = _run(
        [str(bin_dir / "python"), "-c", "import hqcert.resources as r; print(r.example_plan())"],
        cwd=tmp_path,
    )
    assert Path(where.stdout.strip()).is_relative_to(tmp_path / "venv")  # the wheel's data
    run_dir = tmp_path / "run"
    run_dir.mkdir()
    done = subprocess.run(
        [str(bin_dir / "hqcert"), "assess", "--quiet"],
        cwd=run_dir,
        env=CLEAN_ENV,
        capture_output=True,
        text=True,
        timeout=3600,  # the whole example; a shared machine can be slow
    )
    assert done.returncode == 0, done.stdout + done.stderr
    folder = run_dir / "reports" / "polimi-evtol-hover"
    results = json.loads((folder / "results.json").read_text())
    assert {c["metric"] for c in results["checks"]} == {
        "bandwidth",
        "quickness",
        "control_power",
        "damping",
        "heave",
        "coupling",
        "turbulence",
        "failure_transient",
    }
    assert {c["condition"] for c in results["checks"]} == {"hover", "6 m/s"}
    by_id = {c["id"]: c for c in results["checks"]}
    # analytic and identified bandwidth of the same axis agree (second method)
    for axis in ("pitch", "roll"):
        analytic = by_id[f"{axis}-bandwidth-hover"]["values"]
        identified = by_id[f"{axis}-bandwidth-hover-identified"]["values"]
        assert identified["omega_bw_rad_s"] == pytest.approx(analytic["omega_bw_rad_s"], rel=0.05)
        assert identified["tau_p_s"] == pytest.approx(analytic["tau_p_s"], abs=0.01)
    assert by_id["heave-hover"]["status"] == "provisional"  # the Level 2/3 limit
    assert by_id["yaw-bandwidth-hover"]["status"] == "provisional"  # the digitised chart
    cards = {f["id"]: f for f in results["fidelity"]}
    assert cards["trim-6ms-without-interference"]["passed"] is False  # the paper's finding
    assert cards["trim-6ms-with-interference"]["passed"] is True
    html = (folder / "index.html").read_text()
    assert html.count("<svg") >= 18 and "coherence" in html and "Model fidelity" in html
    # every dimension of the plan reaches the results
    assert by_id["pitch-bandwidth-hover"]["probability"]["meets_confidence"] is True
    assert by_id["transient@rotor-out.r4r"]["failure"] == "rotor-out.r4r"
    counts = results["mhqrm"]["counts"]
    assert sum(counts.values()) == 27 and counts["not_assessed"] < 27
    for name in ("report.pdf", "junit.xml", "mc-samples-seed20261212.csv"):
        assert (folder / name).is_file()
