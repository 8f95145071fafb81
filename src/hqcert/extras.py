"""Optional dependencies: import one, or say in one line which extra installs it.

The extras of ``pyproject.toml``: ``dask`` (distributed Monte Carlo executor), ``parquet``
(resumable Monte Carlo store), ``hdf5`` (HDF5 load files), ``logs`` (flight-log readers) and
``all``.
"""

from __future__ import annotations

import importlib
from types import ModuleType

from hqcert.errors import InputError

#: module -> the extra that installs it
EXTRAS = {
    "distributed": "dask",
    "dask": "dask",
    "pyarrow": "parquet",
    "h5py": "hdf5",
    "pyulog": "logs",
    "pymavlink": "logs",
}


def require(module: str, purpose: str) -> ModuleType:
    """Import an optional dependency, or fail naming the extra to install.

    Parameters
    ----------
    module : str
        Top-level module name, a key of :data:`EXTRAS` (e.g. ``"h5py"``).
    purpose : str
        What needs it, completing "... needs the optional package ..." (e.g. ``"reading HDF5
        load files"``).

    Returns
    -------
    types.ModuleType
        The imported module.

    Raises
    ------
    InputError
        The package is not installed; the message names ``pip install 'hqcert[<extra>]'``.
    """
    extra = EXTRAS[module]
    try:
        return importlib.import_module(module)
    except ImportError:
        raise InputError(
            f"{purpose} needs the optional package {module}: pip install 'hqcert[{extra}]'"
        ) from None
