"""hqcert: handling-qualities certification evidence for eVTOL aircraft.

The top-level namespace is the public API, verbs over data in the style of python-control:
:func:`load_linear` and :func:`save_linear` read and write linear models (YAML or MATLAB
``.mat``). Names are imported on first use, so ``import hqcert`` stays light (no
python-control, SciPy signal processing, matplotlib, WeasyPrint or Dask).
"""

from __future__ import annotations

import importlib
from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("hqcert")
except PackageNotFoundError:
    __version__ = "0.1.0"

#: public name -> module defining it (imported on first access)
_PUBLIC = {
    "load_linear": "hqcert.model.linear_io",
    "save_linear": "hqcert.model.linear_io",
}

__all__ = ["__version__", *_PUBLIC]


def __getattr__(name: str):
    module = _PUBLIC.get(name)
    if module is None:
        raise AttributeError(f"module 'hqcert' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *_PUBLIC})
