"""``import hqcert`` and ``hqcert --help`` import none of the heavy dependencies."""

import json
import subprocess
import sys

import pytest

HEAVY = ("control", "scipy.signal", "matplotlib", "weasyprint", "dask", "distributed", "pyarrow")

_REPORT = f"import sys, json; print(json.dumps(sorted(m for m in {HEAVY!r} if m in sys.modules)))"


def _imported_after(code: str) -> list[str]:
    done = subprocess.run(
        [sys.executable, "-c", f"{code}\n{_REPORT}"], capture_output=True, text=True, check=True
    )
    return json.loads(done.stdout.strip().splitlines()[-1])


def test_import_hqcert_is_light():
    assert _imported_after("import hqcert") == []


def test_help_is_light():
    code = (
        "import contextlib, io\n"
        "from hqcert.cli.main import main\n"
        "with contextlib.redirect_stdout(io.StringIO()), contextlib.suppress(SystemExit):\n"
        "    main(['--help'])"
    )
    assert _imported_after(code) == []


def test_public_names_load_on_first_use():
    code = "import hqcert\nassert callable(hqcert.load_linear)"
    assert "control" in _imported_after(code)  # the probe can see an import when one happens


def test_unknown_attribute_is_an_attribute_error():
    import hqcert

    with pytest.raises(AttributeError, match="no_such_name"):
        hqcert.no_such_name  # noqa: B018
