"""Output safety, in one place: atomic files, all-or-nothing output sets, safe names.

- :func:`write_bytes_atomic` writes a temporary file in the target folder and renames it, so a
  reader sees the old file or the whole new one.
- Inside :func:`all_or_nothing` (every command runs inside one), files are only staged; they
  are renamed into place together when the block ends without an error, and removed (with the
  folders made for them) otherwise, so a failure or Ctrl-C half-way leaves no partial outputs.
  Two outputs of one block aimed at the same file are refused, and so is an output that is
  one of the files read in the block (:func:`note_input`, called by :mod:`hqcert.reading`).
- :func:`safe_name` turns a name read from data into one path component; :func:`fill` puts
  it into an output-name template.
- :func:`check_output_file` and :func:`check_output_folder` let a command refuse an output
  location before its analysis starts.
"""

from __future__ import annotations

import contextlib
import os
import re
import tempfile
from contextvars import ContextVar
from dataclasses import dataclass, field
from pathlib import Path

from hqcert.errors import InputError, token

MAX_NAME_CHARS = 100
"""Longest file-name component built from data."""


@dataclass
class _OutputSet:
    staged: dict[Path, str] = field(default_factory=dict)  # target -> temporary file
    made_folders: list[Path] = field(default_factory=list)
    inputs: set[Path] = field(default_factory=set)


_ACTIVE: ContextVar[_OutputSet | None] = ContextVar("hqcert_output_set", default=None)


@contextlib.contextmanager
def all_or_nothing():
    """Stage every file written in the block; rename them into place together at its end.

    On an error or an interruption inside the block, the staged files and the folders made
    for them are removed and nothing in the output locations changes. Nested blocks join the
    outer one.
    """
    if _ACTIVE.get() is not None:
        yield
        return
    outputs = _OutputSet()
    reset = _ACTIVE.set(outputs)
    try:
        yield
        for target, tmp in list(outputs.staged.items()):
            os.replace(tmp, target)
            del outputs.staged[target]
        outputs.made_folders.clear()
    finally:
        _ACTIVE.reset(reset)
        for tmp in outputs.staged.values():
            Path(tmp).unlink(missing_ok=True)
        for folder in reversed(outputs.made_folders):
            with contextlib.suppress(OSError):
                folder.rmdir()  # only when empty


def note_input(path: str | os.PathLike) -> None:
    """Record a file read inside :func:`all_or_nothing`: it must not be written over."""
    outputs = _ACTIVE.get()
    if outputs is not None:
        outputs.inputs.add(_identity(Path(path)))


def write_bytes_atomic(path: str | os.PathLike, data: bytes, *, immediately: bool = False) -> Path:
    """Write ``data`` to ``path`` so that readers see either the old file or the whole new one.

    Parameters
    ----------
    path : path-like
        Destination file; its folder is created when missing.
    data : bytes
        Content.
    immediately : bool
        Rename into place now even inside :func:`all_or_nothing` (e.g. the saved batches of a
        resumable run, which must survive an interruption).

    Returns
    -------
    pathlib.Path
        The destination path.

    Raises
    ------
    InputError
        The destination is a folder, is a file read by the same command, or is the
        destination of another output of the same :func:`all_or_nothing` block.
    """
    target = Path(path)
    outputs = None if immediately else _ACTIVE.get()
    if target.is_dir():
        raise InputError("is a folder, expected an output file", file=target)
    key = _identity(target)
    if outputs is not None:
        if key in outputs.inputs:
            raise InputError("output would overwrite an input file of this command", file=target)
        if key in outputs.staged:
            raise InputError(
                "two outputs would be written to this file (names that differ only in "
                "characters a file name cannot hold?)",
                file=target,
            )
    _make_folder(target.parent, outputs)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    try:
        umask = os.umask(0)
        os.umask(umask)
        os.fchmod(fd, 0o666 & ~umask)  # mkstemp creates 0600; give the usual file mode
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
            handle.flush()
            os.fsync(handle.fileno())
        if outputs is None:
            os.replace(tmp, target)
        else:
            outputs.staged[key] = tmp
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return target


def write_text_atomic(path: str | os.PathLike, text: str, *, immediately: bool = False) -> Path:
    """Write UTF-8 ``text`` atomically (see :func:`write_bytes_atomic`)."""
    return write_bytes_atomic(path, text.encode("utf-8"), immediately=immediately)


def safe_name(text: str, what: str = "name") -> str:
    """``text`` (a name read from data) as one file-name component.

    Runs of characters other than letters, digits, ``_``, ``.`` and ``-`` become ``-``;
    leading dots and dashes are dropped (no hidden files, no ``..``), and the result is cut to
    :data:`MAX_NAME_CHARS` characters.

    Raises
    ------
    InputError
        When nothing usable is left (e.g. ``"../.."``).
    """
    name = re.sub(r"[^A-Za-z0-9_.-]+", "-", str(text)).lstrip(".-").rstrip("-")
    name = name[:MAX_NAME_CHARS].rstrip(".-")
    if not name:
        raise InputError(f"{what} {token(text)} leaves no usable file name")
    return name


def unique_safe_names(names, what: str = "name") -> dict[str, str]:
    """Each name's :func:`safe_name`; refuse two names that give the same file name.

    Returns
    -------
    dict
        Name -> file-name component, in the order given.
    """
    result: dict[str, str] = {}
    seen: dict[str, str] = {}
    for name in names:
        safe = safe_name(name, what)
        key = safe.lower()  # case-insensitive file systems
        if key in seen and seen[key] != name:
            raise InputError(
                f"{what}s {token(seen[key])} and {token(name)} give the same file name "
                f"{safe!r}; rename one"
            )
        seen[key] = name
        result[name] = safe
    return result


def fill(template: str, placeholder: str, value: str) -> str:
    """``template`` with ``{placeholder}`` replaced by :func:`safe_name` of ``value``."""
    return template.replace("{" + placeholder + "}", safe_name(value, placeholder))


def check_output_file(path: str | os.PathLike) -> Path:
    """Refuse, before any work, an output file that cannot be written.

    Raises
    ------
    InputError
        The path is a folder, an existing file that is read-only, or its folder cannot be
        created or written.
    """
    target = Path(path)
    if target.is_dir():
        raise InputError("is a folder, expected an output file", file=target)
    if target.exists() and not os.access(target, os.W_OK):
        raise InputError("output file is read-only", file=target)
    _check_creatable(target.parent)
    return target


def check_output_folder(path: str | os.PathLike) -> Path:
    """Refuse, before any work, an output folder that is a file or cannot be made or written."""
    folder = Path(path)
    if folder.exists() and not folder.is_dir():
        raise InputError("is a file, expected an output folder", file=folder)
    _check_creatable(folder)
    return folder


def _check_creatable(folder: Path) -> None:
    existing = folder
    while not existing.exists():
        if existing.is_symlink():
            raise InputError("is a broken symbolic link", file=existing)
        existing = existing.parent
    if not existing.is_dir():
        raise InputError(f"cannot make the output folder: {existing} is a file", file=folder)
    try:  # a real probe: permission bits say nothing for root or on read-only mounts
        fd, probe = tempfile.mkstemp(prefix=".hqcert-probe-", dir=existing)
    except OSError as exc:
        reason = exc.strerror or type(exc).__name__
        raise InputError(f"output folder is not writable ({reason})", file=existing) from None
    os.close(fd)
    os.unlink(probe)


def _make_folder(folder: Path, outputs: _OutputSet | None) -> None:
    missing = []
    probe = folder
    while not probe.exists():
        missing.append(probe)
        probe = probe.parent
    folder.mkdir(parents=True, exist_ok=True)
    if outputs is not None:
        outputs.made_folders.extend(reversed(missing))


def _identity(path: Path) -> Path:
    try:
        return path.resolve()
    except OSError:
        return path.absolute()
