"""Saved Monte Carlo batches (``--resume``): a store that proves what it holds.

A store is a folder marked by :data:`STORE_MARK`; each study in it (a flight condition, a
quickness check) has a sub-folder with ``manifest.json`` and one ``batch-<first sample>.parquet``
per finished batch. The manifest records what produced the batches (the study's digest, the
design's hash, the seed, the sample and batch counts) and the SHA-256 of every batch file. On
resume

- a manifest of another study is refused (a silent mix of two studies),
- a batch whose bytes do not match its hash, that cannot be read, or whose rows are not the
  batch's samples is recomputed and named in :attr:`Resume.recomputed` - never trusted,
- files the manifest does not list are ignored and named in :attr:`Resume.ignored`,
- a folder that is not a store, a store that is a file, a manifest that is not the expected
  JSON object are refused (:class:`~hqcert.errors.InputError`, exit code 2).
"""

from __future__ import annotations

import hashlib
import io
import json
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from hqcert.atomic import write_bytes_atomic, write_text_atomic
from hqcert.errors import InputError

STORE_MARK = "hqcert-batches.json"
MANIFEST = "manifest.json"
_MARK = {"format": "hqcert saved Monte Carlo batches", "version": 1}


def open_store(root: str | Path) -> Path:
    """Check (or create) the store folder ``root`` of a resumable run.

    Raises
    ------
    InputError
        ``root`` is a file, a non-empty folder without the store mark, or its mark is not
        the store's.
    """
    folder = Path(root)
    mark = folder / STORE_MARK
    if folder.exists() and not folder.is_dir():
        raise InputError("is a file, expected a folder of saved Monte Carlo batches", file=folder)
    if folder.is_dir() and any(folder.iterdir()):
        if not mark.is_file():
            raise InputError(
                f"is not a folder of saved Monte Carlo batches (no {STORE_MARK}); give a new "
                "or empty folder to --resume",
                file=folder,
            )
        if _json(mark) != _MARK:
            raise InputError("is not an hqcert batch-store mark", file=mark)
        return folder
    write_text_atomic(mark, json.dumps(_MARK) + "\n", immediately=True)
    return folder


@dataclass
class Resume:
    """The batches of one study found in a store (first sample → file), and what was not
    trusted."""

    folder: Path
    study: dict
    hashes: dict[str, str] = field(default_factory=dict)
    batches: dict[int, Path] = field(default_factory=dict)
    recomputed: list[str] = field(default_factory=list)
    ignored: list[str] = field(default_factory=list)

    def save(self, start: int, frame: pd.DataFrame) -> None:
        """Save a finished batch, then list its hash in the manifest (both survive Ctrl-C)."""
        buffer = io.BytesIO()
        frame.to_parquet(buffer)
        data = buffer.getvalue()
        name = _batch_name(start)
        write_bytes_atomic(self.folder / name, data, immediately=True)
        self.hashes[name] = hashlib.sha256(data).hexdigest()
        self._write_manifest()

    def load(self, start: int, columns: list[str] | None = None) -> pd.DataFrame:
        """The saved batch whose first sample is ``start`` (only ``columns`` when given)."""
        return pd.read_parquet(self.folder / _batch_name(start), columns=columns)

    def column(self, start: int, name: str):
        """One column of the saved batch whose first sample is ``start``, as a numpy array."""
        import pyarrow.parquet as pq

        table = pq.read_table(self.folder / _batch_name(start), columns=[name])
        return table.column(name).to_numpy()

    def summary(self) -> dict:
        """Counts and names for the results: reused, recomputed and ignored batches."""
        return {
            "folder": str(self.folder),
            "reused_batches": len(self.batches),
            "recomputed_batches": list(self.recomputed),
            "ignored_files": list(self.ignored),
        }

    def _write_manifest(self) -> None:
        document = {"study": self.study, "batches": dict(sorted(self.hashes.items()))}
        text = json.dumps(document, indent=2, sort_keys=True) + "\n"
        write_text_atomic(self.folder / MANIFEST, text, immediately=True)


def resume(folder: str | Path, study: dict, samples: int, batch_size: int) -> Resume:
    """The trusted batches of ``study`` in ``folder`` (created when missing).

    Parameters
    ----------
    folder : path-like
        The study's sub-folder of a store.
    study : dict
        What produced the batches (JSON types); must equal the saved one.
    samples : int
        Samples of the run.
    batch_size : int
        Samples per batch (the last batch may be shorter).
    """
    folder = Path(folder)
    if folder.exists() and not folder.is_dir():
        raise InputError("is a file, expected a folder of saved batches", file=folder)
    folder.mkdir(parents=True, exist_ok=True)
    state = Resume(folder, study)
    path = folder / MANIFEST
    if not path.exists():
        state.ignored = sorted(p.name for p in folder.iterdir())
        state._write_manifest()
        return state
    saved = _json(path)
    if not (
        isinstance(saved, dict)
        and isinstance(saved.get("study"), dict)
        and isinstance(saved.get("batches"), dict)
        and all(isinstance(v, str) for v in saved["batches"].values())
    ):
        raise InputError(
            "not a batch manifest (expected an object with 'study' and 'batches')", file=path
        )
    if saved["study"] != study:
        changed = sorted(k for k in study if saved["study"].get(k) != study[k])
        raise InputError(
            f"the saved batches belong to another study (different {', '.join(changed)}); "
            "remove the folder or choose another one",
            file=path,
        )
    expected = {_batch_name(s): s for s in range(0, samples, batch_size)}
    listed = saved["batches"]
    for name in sorted(p.name for p in folder.iterdir()):
        if name == MANIFEST:
            continue
        if name not in listed or name not in expected:
            state.ignored.append(name)
    for name, digest in sorted(listed.items()):
        start = expected.get(name)
        if start is None:
            continue
        if not _trusted(folder / name, digest, start, min(batch_size, samples - start)):
            state.recomputed.append(name)
            continue
        state.batches[start] = folder / name
        state.hashes[name] = digest
    state._write_manifest()
    return state


def _trusted(file: Path, digest: str, start: int, size: int) -> bool:
    """Whether the bytes of ``file`` match ``digest`` and it holds its ``size`` samples."""
    try:
        data = file.read_bytes()
    except OSError:
        return False
    if hashlib.sha256(data).hexdigest() != digest:
        return False
    try:
        frame = pd.read_parquet(io.BytesIO(data))
    except Exception:  # any batch that cannot be read is recomputed
        return False
    return list(frame.index) == list(range(start, start + size))


def _batch_name(start: int) -> str:
    return f"batch-{start:09d}.parquet"


def _json(path: Path):
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError):
        raise InputError("not valid JSON (a damaged batch store?)", file=path) from None
