"""Provenance of an assessment: every input file read, with its role and SHA-256, and the
software that read it.

``results.json → provenance.inputs`` lists one :class:`InputFile` per file (plan, model and its
tables, uncertainty, failures, disturbance levels, criteria, tolerances, MHQRM table, reference
data and their sidecars); a bundled file is named by its place in the package
(``requirements/ads33e.yaml``), a user's file relative to the plan's folder.
"""

from __future__ import annotations

import hashlib
import os
import platform
import subprocess
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path

from hqcert import __version__
from hqcert.resources import data_dir

#: Roles of the input files, in the order the report lists them.
ROLES = (
    "plan",
    "model",
    "model table",
    "uncertainty",
    "failures",
    "disturbance levels",
    "criteria",
    "tolerances",
    "MHQRM table",
    "similarity rules",
    "reference data",
)
_PACKAGES = (
    *("numpy", "scipy", "control", "pandas", "pydantic", "jinja2", "matplotlib", "PyYAML"),
    *("weasyprint", "dask", "distributed", "pyarrow", "h5py"),
)


def sha256_file(path: str | os.PathLike) -> str:
    """SHA-256 of a file's bytes (hex)."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


@dataclass(frozen=True)
class InputFile:
    """One file the assessment read.

    Attributes
    ----------
    role : str
        One of :data:`ROLES`.
    path : str
        ``requirements/<name>`` or ``models/<...>`` for a bundled file, otherwise the path
        relative to the plan's folder (absolute when on another drive).
    sha256 : str
        SHA-256 of the file's bytes.
    bundled : bool
        Whether the file ships with hqcert.
    """

    role: str
    path: str
    sha256: str
    bundled: bool

    def to_dict(self) -> dict:
        return {
            "role": self.role,
            "path": self.path,
            "sha256": self.sha256,
            "bundled": self.bundled,
        }


def input_file(role: str, path: str | os.PathLike, plan_folder: Path) -> InputFile:
    """The :class:`InputFile` of ``path`` read in ``role`` by the plan in ``plan_folder``."""
    if role not in ROLES:
        raise ValueError(f"unknown input role {role!r}; one of {ROLES}")
    file = Path(path).resolve()
    for name in ("requirements", "models"):
        root = data_dir(name).resolve()
        if file.is_relative_to(root):
            return InputFile(
                role, f"{name}/{file.relative_to(root).as_posix()}", sha256_file(file), True
            )
    try:
        shown = Path(os.path.relpath(file, plan_folder.resolve())).as_posix()
    except ValueError:  # another drive
        shown = file.as_posix()
    return InputFile(role, shown, sha256_file(file), False)


def _git_commit() -> str | None:
    source = Path(__file__).resolve().parent
    try:
        out = subprocess.run(
            ["git", "-C", str(source), "rev-parse", "HEAD"],
            capture_output=True,
            text=True,
            timeout=5,
            check=True,
        )
    except (OSError, subprocess.SubprocessError):
        return None
    return out.stdout.strip() or None


def provenance(inputs: list[InputFile], random_seed: int | None) -> dict:
    """The ``provenance`` block of ``results.json``: input files (one entry per file, first
    occurrence kept, in :data:`ROLES` order), versions, seed and the time stamp
    (``SOURCE_DATE_EPOCH`` when set)."""
    versions = {}
    for name in _PACKAGES:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = None
    unique: dict[str, InputFile] = {}
    for record in inputs:
        unique.setdefault(record.path, record)
    ordered = sorted(unique.values(), key=lambda r: ROLES.index(r.role))
    return {
        "hqcert_version": __version__,
        "git_commit": _git_commit(),
        "python": platform.python_version(),
        "packages": versions,
        "inputs": [r.to_dict() for r in ordered],
        "source_date_epoch": os.environ.get("SOURCE_DATE_EPOCH"),
        "random_seed": random_seed,
    }
