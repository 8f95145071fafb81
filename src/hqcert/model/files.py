"""Validating YAML input files against their schemas, and reading CSV tables.

Files are opened and parsed by :mod:`hqcert.reading` (the safe input layer).
"""

from __future__ import annotations

import functools
from pathlib import Path
from typing import Any, TypeVar

import numpy as np
import pandas as pd
import pydantic

from hqcert.errors import InputError
from hqcert.reading import input_file, line_of, read_yaml

__all__ = ["read_csv_table", "read_yaml", "validate", "validation_error_to_input_error"]

ModelT = TypeVar("ModelT", bound=pydantic.BaseModel)


def validate(
    schema: type[ModelT], data: Any, *, file: str | Path, context: dict | None = None
) -> ModelT:
    """Validate ``data`` against a pydantic ``schema``; the first error becomes an InputError.

    Parameters
    ----------
    schema : type of pydantic.BaseModel
        The schema class.
    data : object
        Parsed YAML.
    file : path-like
        The file the data came from (named in the error).
    context : dict, optional
        Validation context passed to pydantic validators (e.g. the model folder).
    """
    if not isinstance(data, dict):
        raise InputError(
            f"expected a mapping at the top level, got {type(data).__name__}", file=file
        )
    try:
        return schema.model_validate(data, context=context)
    except pydantic.ValidationError as exc:
        raise validation_error_to_input_error(exc, file, data) from None


def validation_error_to_input_error(
    exc: pydantic.ValidationError, file: str | Path, data: Any = None
) -> InputError:
    """Turn the first pydantic error into a one-line :class:`InputError`.

    The field path is named, with its line when ``data`` came from
    :func:`hqcert.reading.read_yaml`; the message never echoes more than a short token.
    """
    first = exc.errors(include_url=False, include_input=False)[0]
    loc = tuple(first["loc"])
    field = ".".join(str(part) for part in loc) or None
    message = " ".join(first["msg"].split())
    if first["type"] == "extra_forbidden":
        message = "unknown key"
    if len(message) > 160:
        message = message[:159] + "…"
    line = line_of(data, loc)
    where = f" (line {line})" if line else ""
    extra = f" (and {exc.error_count() - 1} more errors)" if exc.error_count() > 1 else ""
    return InputError(message + where + extra, file=file, field=field)


def read_csv_table(
    path: Path, *, columns: list[str] | None = None, text_columns: tuple[str, ...] = ()
) -> pd.DataFrame:
    """Read a numeric CSV table; refuse missing columns, non-numeric, NaN and infinite values.

    Parameters
    ----------
    path : pathlib.Path
        CSV file with a header row.
    columns : list of str, optional
        Columns that must be present.
    text_columns : tuple of str
        Columns kept as text (e.g. names); every other column must be numeric.
    """
    input_file(path, "table file")
    stat = Path(path).stat()
    version = (stat.st_ino, stat.st_mtime_ns, stat.st_ctime_ns, stat.st_size)
    return _parsed_table(Path(path), version, tuple(columns or ()), tuple(text_columns)).copy()


@functools.lru_cache(maxsize=64)
def _parsed_table(
    path: Path, version: tuple, columns: tuple[str, ...], text_columns: tuple[str, ...]
) -> pd.DataFrame:
    """:func:`read_csv_table` of one version of a file (``version``: its inode, modification
    and change times and size): a table read again, e.g. by every re-trimmed copy of an
    aircraft, is parsed once. Callers get a copy."""
    try:
        frame = pd.read_csv(path, comment="#", skipinitialspace=True)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise InputError(f"malformed CSV: {str(exc).splitlines()[0]}", file=path) from None
    frame.columns = [str(c).strip() for c in frame.columns]
    missing = [c for c in columns if c not in frame.columns]
    if missing:
        raise InputError(f"missing columns {missing}; found {list(frame.columns)}", file=path)
    for column in frame.columns:
        if column in text_columns:
            frame[column] = frame[column].astype(str).str.strip()
            continue
        values = pd.to_numeric(frame[column], errors="coerce")
        bad = values.isna() | ~np.isfinite(values.to_numpy(dtype=float, na_value=np.nan))
        if bad.any():
            row = int(np.flatnonzero(bad.to_numpy())[0]) + 2  # header is line 1
            raise InputError(
                f"non-numeric, NaN or infinite value at line {row}", file=path, field=column
            )
        frame[column] = values.astype(float)
    if frame.empty:
        raise InputError("table has no rows", file=path)
    return frame


def read_yaml_with_overrides(
    base: Path, overrides: list[Path], collection: str, *, key: str = "id", merged=()
) -> tuple[dict, Path]:
    """A YAML mapping with the entries of ``collection`` replaced or added by later files.

    Parameters
    ----------
    base : pathlib.Path
        The file read first (a mapping).
    overrides : list of pathlib.Path
        Files read after it, in order: each holds ``collection`` (and optionally the mappings
        named in ``merged``); an entry with a known ``key`` (a list of mappings) or a known name
        (a mapping) replaces it in place, a new one is added.
    collection : str
        The top-level list or mapping that the files extend.
    key : str
        The identifying field of an entry of a list ``collection``.
    merged : tuple of str
        Further top-level mappings merged key by key (cited sources, documents).

    Returns
    -------
    data : dict
        The merged mapping (to be validated by the caller).
    file : pathlib.Path
        The file to name in a validation error: the last override, or ``base``.

    Raises
    ------
    InputError
        An override that is not a mapping, has unknown top-level keys or no ``collection``.
    """
    data = read_yaml(base)
    if not isinstance(data, dict):
        raise InputError(
            f"expected a mapping at the top level, got {type(data).__name__}", file=base
        )
    for file in overrides:
        extra = read_yaml(file)
        if not isinstance(extra, dict) or collection not in extra:
            raise InputError(f"expected a mapping with {collection!r}", file=file)
        unknown = sorted(set(extra) - {collection, "schema_version", *merged})
        if unknown:
            raise InputError(f"unknown keys {unknown}", file=file, field=unknown[0])
        for name in merged:
            data[name] = {**data.get(name, {}), **extra.get(name, {})}
        entries = extra[collection]
        if isinstance(data[collection], dict):
            data[collection] = {**data[collection], **entries}
            continue
        index = {e.get(key): i for i, e in enumerate(data[collection]) if isinstance(e, dict)}
        items = list(data[collection])
        for entry in entries if isinstance(entries, list) else ():
            where = index.get(entry.get(key)) if isinstance(entry, dict) else None
            if where is None:
                index[entry.get(key) if isinstance(entry, dict) else None] = len(items)
                items.append(entry)
            else:
                items[where] = entry
        data[collection] = items
    return data, (overrides[-1] if overrides else base)
