"""The installed package finds its bundled data and runs the README's main job from any folder."""

import json
import subprocess
import sys

import pytest

from hqcert.resources import data_dir, example_plan


def test_bundled_data_folders_exist():
    assert (data_dir("models") / "polimi-evtol" / "aircraft.yaml").is_file()
    for name in ("ads33e.yaml", "mil-f-8785c.yaml", "cs-fstd-h.yaml", "ftm.yaml"):
        assert (data_dir("requirements") / name).is_file()
    assert example_plan().is_file()


def test_bundled_example_runs_from_another_folder(tmp_path):
    """Every check kind at hover and 6 m/s, the Monte Carlo, turbulence, a failure case, the
    MHQRM matrix and the fidelity cards; exit 0; full report."""
    done = subprocess.run(
        [sys.executable, "-m", "hqcert.cli.main", "assess"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=1200,
    )
    assert done.returncode == 0, done.stdout + done.stderr
    folder = tmp_path / "reports" / "polimi-evtol-hover"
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
