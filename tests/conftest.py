import shutil
from pathlib import Path

import pytest

from hqcert.dynamics.linearize import linearize_closed_loop
from hqcert.dynamics.trim import TrimCondition, trim
from hqcert.model.load import load_model

ROOT = Path(__file__).resolve().parent.parent
REFERENCE_MODEL = ROOT / "models" / "polimi-evtol"


@pytest.fixture(scope="session")
def reference_aircraft():
    return load_model(REFERENCE_MODEL)


@pytest.fixture(scope="session")
def hover(reference_aircraft):
    """The reference aircraft trimmed at hover and its closed-loop linear model (read-only)."""
    point = trim(reference_aircraft, TrimCondition())
    return point, linearize_closed_loop(reference_aircraft, point)


@pytest.fixture(scope="session")
def forward_6ms(reference_aircraft):
    """The reference aircraft trimmed at 6 m/s and its closed-loop linear model (read-only)."""
    point = trim(reference_aircraft, TrimCondition(speed_m_s=6.0))
    return point, linearize_closed_loop(reference_aircraft, point)


@pytest.fixture()
def model_copy(tmp_path):
    """A writable copy of the reference model folder; returns the folder path."""
    target = tmp_path / "polimi-evtol"
    shutil.copytree(REFERENCE_MODEL, target)
    return target
