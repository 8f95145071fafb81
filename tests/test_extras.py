"""Optional dependencies: a missing one fails in one line naming the extra that installs it."""

import re
import sys
import tomllib
from pathlib import Path

import pytest

from hqcert.errors import InputError
from hqcert.extras import EXTRAS, require

ROOT = Path(__file__).resolve().parent.parent


def _without(monkeypatch, module: str) -> None:
    monkeypatch.setitem(sys.modules, module, None)  # makes `import module` raise ImportError


def test_every_extra_module_is_declared_in_its_extra():
    extras = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"][
        "optional-dependencies"
    ]
    distribution = {"distributed": "dask"}  # installed by dask[distributed]
    for module, extra in EXTRAS.items():
        names = [re.split(r"[\[<>=]", spec)[0] for spec in extras[extra]]
        assert distribution.get(module, module) in names, (module, extra)
    assert set(extras["all"][0].split("[")[1].rstrip("]").split(",")) == set(EXTRAS.values())


@pytest.mark.parametrize("module", sorted(EXTRAS))
def test_missing_package_names_the_extra(monkeypatch, module):
    _without(monkeypatch, module)
    with pytest.raises(InputError) as caught:
        require(module, "doing it")
    message = str(caught.value)
    assert f"pip install 'hqcert[{EXTRAS[module]}]'" in message and "\n" not in message


def test_present_package_is_returned():
    assert require("h5py", "x").__name__ == "h5py"


def test_hdf5_loads_without_h5py(monkeypatch, tmp_path):
    from hqcert.aerodata.loads import read_loads

    file = tmp_path / "loads.h5"
    file.write_bytes(b"\x89HDF\r\n\x1a\n")
    _without(monkeypatch, "h5py")
    with pytest.raises(InputError, match=r"hqcert\[hdf5\]"):
        read_loads(file)


def test_dask_executor_without_distributed(monkeypatch):
    from hqcert.uncertainty.executors import run_batches

    _without(monkeypatch, "distributed")
    with pytest.raises(InputError, match=r"hqcert\[dask\]"):
        list(run_batches(lambda shared, batch: batch, None, [(0, 1)], executor="dask"))
