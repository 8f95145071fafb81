"""hqcert: handling-qualities certification evidence for eVTOL aircraft.

The top-level namespace is the public API, verbs over data in the style of python-control:

>>> import hqcert
>>> aircraft = hqcert.load_model("models/polimi-evtol")
>>> point = hqcert.trim(aircraft, speed_m_s=6.0)
>>> model = hqcert.linearize(aircraft, point)
>>> hqcert.bandwidth(model, axis="pitch").omega_bw_rad_s  # response type from the control law

Files: :func:`load_model`, :func:`load_linear`, :func:`save_linear`, :func:`load_plan`,
:func:`load_criteria`. Analysis: :func:`trim`, :func:`linearize`, :func:`bandwidth`,
:func:`modes`, :func:`quickness`, :func:`identify`, :func:`identify_flight` (from flight logs),
:func:`assess`. Types:
:class:`LinearModel` (``from_statespace`` / ``to_statespace`` for python-control),
:class:`TrimCondition`, :class:`InputError`, :class:`AnalysisError`. Results are frozen and
have ``to_dict()``; tabular ones ``to_frame()`` (pandas), drawable ones ``plot(ax=None)``.

Names are imported on first use, so ``import hqcert`` stays light (no python-control, SciPy
signal processing, matplotlib, WeasyPrint or Dask).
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
    "load_model": "hqcert.model.load",
    "load_linear": "hqcert.model.linear_io",
    "save_linear": "hqcert.model.linear_io",
    "load_plan": "hqcert.api",
    "load_criteria": "hqcert.criteria.library",
    "trim": "hqcert.api",
    "linearize": "hqcert.api",
    "bandwidth": "hqcert.api",
    "modes": "hqcert.api",
    "quickness": "hqcert.api",
    "identify": "hqcert.metrics.identification",
    "identify_flight": "hqcert.flightdata.identify",
    "assess": "hqcert",  # the callable package hqcert.assess (runs hqcert.api.assess)
    "LinearModel": "hqcert.model.linear",
    "TrimCondition": "hqcert.dynamics.trim",
    "InputError": "hqcert.errors",
    "AnalysisError": "hqcert.errors",
}

__all__ = ["__version__", *_PUBLIC]


def __getattr__(name: str):
    module = _PUBLIC.get(name)
    if module is None:
        raise AttributeError(f"module 'hqcert' has no attribute {name!r}")
    if module == __name__:  # a subpackage
        return importlib.import_module(f"{__name__}.{name}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *_PUBLIC})
