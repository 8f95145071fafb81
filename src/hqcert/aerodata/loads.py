"""Load time histories of an aerodynamic solver: the data type, its readers and writers.

A :class:`LoadHistory` holds the integral force [N] and moment [N m] of one or more components
sampled in time, in the reference frame the solver wrote them in, together with that frame's
rotation matrix and origin at every sample (DUST writes both on every row of its
``integral_loads`` output, so a load history of a moving reference frame can be turned back
to the base frame).

File formats
------------
DUST ``integral_loads`` (``.dat``)
    Header lines starting with ``#`` (DUST writes them with a leading blank, `` #``), one of
    them naming the components and one the reference system; then one row per time step:
    ``t Fx Fy Fz Mx My Mz R(9) off(3)`` with the 3×3 rotation ``R`` in Fortran (column-major)
    order and the frame origin ``off`` in base-frame coordinates. The loads are the components
    in the reference frame, ``F_ref = Rᵀ F_base``, and the moment is about the frame origin.
    Older DUST versions write only the seven columns ``t Fx Fy Fz Mx My Mz`` (identity frame).
CSV (``.csv``)
    Columns ``time_s, fx_n, fy_n, fz_n, mx_nm, my_nm, mz_nm``; optionally the frame
    ``r11 … r33`` (row-major) and ``offset_x_m, offset_y_m, offset_z_m``. Lines starting with
    ``#`` are comments.
HDF5 (``.h5``, ``.hdf5``)
    Datasets ``time_s`` (n), ``force_n`` (n, 3), ``moment_nm`` (n, 3) and optionally
    ``frame_rotation`` (n, 3, 3) or (3, 3) and ``frame_offset_m`` (n, 3) or (3,); attributes
    ``components`` (comma-separated) and ``reference_frame``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from hqcert.atomic import write_text_atomic
from hqcert.errors import InputError
from hqcert.extras import require
from hqcert.reading import input_file, read_text

CSV_LOAD_COLUMNS = ("time_s", "fx_n", "fy_n", "fz_n", "mx_nm", "my_nm", "mz_nm")
CSV_FRAME_COLUMNS = tuple(f"r{i}{j}" for i in (1, 2, 3) for j in (1, 2, 3))
CSV_OFFSET_COLUMNS = ("offset_x_m", "offset_y_m", "offset_z_m")

_DUST_FULL_COLUMNS = 19  # t, F(3), M(3), R(9), off(3)
_DUST_SHORT_COLUMNS = 7  # t, F(3), M(3) (older DUST versions)
_DUST_AVERAGE_COLUMNS = (6, 18)  # time-averaged output: no time column
_FORTRAN_EXPONENT = re.compile(r"(?<=[0-9.])([+-][0-9]{3})$")  # 1.0-100 means 1.0E-100


def _readonly(array: np.ndarray) -> np.ndarray:
    array = np.array(array, dtype=float)
    array.setflags(write=False)
    return array


@dataclass(frozen=True)
class LoadHistory:
    """Integral loads of a component (or group of components) versus time.

    Parameters
    ----------
    t_s : array_like, shape (n,)
        Time [s], strictly increasing.
    force_n : array_like, shape (n, 3)
        Force [N], components in the reference frame.
    moment_nm : array_like, shape (n, 3)
        Moment [N m] about the reference-frame origin, components in the reference frame.
    frame_rotation : array_like, shape (n, 3, 3) or (3, 3), optional
        Rotation of the reference frame: ``v_base = R @ v_ref``. Default the identity.
    frame_offset_m : array_like, shape (n, 3) or (3,), optional
        Reference-frame origin in base-frame coordinates [m]. Default zero.
    source : str
        Where the data came from (file path), named in error messages.
    components : tuple of str
        Names of the solver components summed in these loads.
    reference_frame : str
        Name of the solver's reference frame.

    Raises
    ------
    InputError
        On wrong shapes, NaN or infinite values, fewer than two samples or a time vector that
        is not strictly increasing.
    """

    t_s: np.ndarray
    force_n: np.ndarray
    moment_nm: np.ndarray
    frame_rotation: np.ndarray | None = None
    frame_offset_m: np.ndarray | None = None
    source: str = ""
    components: tuple[str, ...] = ()
    reference_frame: str = ""
    notes: tuple[str, ...] = field(default=())

    def __post_init__(self):
        where = self.source or None
        t = np.asarray(self.t_s, dtype=float)
        if t.ndim != 1 or t.size < 2:
            raise InputError(
                "a load history needs a 1-D time vector of at least 2 samples",
                file=where,
                field="t_s",
            )
        n = t.size
        rotation = np.eye(3) if self.frame_rotation is None else self.frame_rotation
        offset = np.zeros(3) if self.frame_offset_m is None else self.frame_offset_m
        arrays = {
            "t_s": (t, (n,)),
            "force_n": (np.asarray(self.force_n, dtype=float), (n, 3)),
            "moment_nm": (np.asarray(self.moment_nm, dtype=float), (n, 3)),
            "frame_rotation": (
                np.broadcast_to(np.asarray(rotation, dtype=float), (n, 3, 3))
                if np.ndim(rotation) == 2
                else np.asarray(rotation, dtype=float),
                (n, 3, 3),
            ),
            "frame_offset_m": (
                np.broadcast_to(np.asarray(offset, dtype=float), (n, 3))
                if np.ndim(offset) == 1
                else np.asarray(offset, dtype=float),
                (n, 3),
            ),
        }
        for name, (value, shape) in arrays.items():
            if value.shape != shape:
                raise InputError(
                    f"expected shape {shape}, got {value.shape}", file=where, field=name
                )
            bad = ~np.isfinite(value)
            if bad.any():
                row = int(np.argwhere(bad)[0][0])
                raise InputError(
                    f"NaN or infinite value at sample {row} (t index)", file=where, field=name
                )
            object.__setattr__(self, name, _readonly(value))
        steps = np.diff(self.t_s)
        if np.any(steps <= 0):
            i = int(np.flatnonzero(steps <= 0)[0])
            raise InputError(
                f"time is not strictly increasing at sample {i + 1} "
                f"(t = {self.t_s[i]:.6g} s then {self.t_s[i + 1]:.6g} s)",
                file=where,
                field="t_s",
            )
        orthogonality = np.abs(
            np.einsum("nji,njk->nik", self.frame_rotation, self.frame_rotation) - np.eye(3)
        ).max()
        if orthogonality > 1e-5:
            raise InputError(
                f"the reference-frame matrix is not a rotation (|RᵀR − I| = {orthogonality:.2g})",
                file=where,
                field="frame_rotation",
            )
        object.__setattr__(self, "components", tuple(self.components))
        object.__setattr__(self, "notes", tuple(self.notes))

    @property
    def n_samples(self) -> int:
        """Number of samples."""
        return int(self.t_s.size)

    @property
    def duration_s(self) -> float:
        """Time span of the record [s]."""
        return float(self.t_s[-1] - self.t_s[0])

    @property
    def dt_s(self) -> float:
        """Median time step [s]."""
        return float(np.median(np.diff(self.t_s)))

    @property
    def frame_is_constant(self) -> bool:
        """True when the reference frame neither rotates nor moves over the record."""
        return bool(
            np.ptp(self.frame_rotation, axis=0).max() < 1e-9
            and np.ptp(self.frame_offset_m, axis=0).max() < 1e-9
        )

    def frame_pitch_rad(self) -> np.ndarray:
        """Rotation of the reference frame about its y axis [rad] (positive nose-up)."""
        r = self.frame_rotation
        return np.arctan2(r[:, 0, 2], r[:, 0, 0])

    def label(self) -> str:
        """Short name: the file name, else the component names."""
        if self.source:
            return Path(self.source).name
        return ",".join(self.components) or "loads"


# ----------------------------------------------------------------------------- DUST format
def _numeric(token: str) -> bool:
    try:
        float(_FORTRAN_EXPONENT.sub(r"E\1", token))
    except ValueError:
        return False
    return True


def _parse_row(line: str) -> list[float]:
    values = []
    for token in line.replace(",", " ").split():
        try:
            values.append(float(token))
        except ValueError:
            values.append(float(_FORTRAN_EXPONENT.sub(r"E\1", token)))
    return values


def read_dust_integral_loads(path: str | Path) -> LoadHistory:
    """Read a DUST ``integral_loads`` text file (``.dat``).

    Parameters
    ----------
    path : path-like
        The file.

    Returns
    -------
    LoadHistory
        With the per-row reference-frame rotation and origin, the component names and the
        reference-system name of the header.

    Raises
    ------
    InputError
        Unreadable file, no data rows, a row with the wrong number of columns or a
        non-numeric value (the line is named), a time-averaged file (no time history), NaN,
        non-monotonic time.
    """
    file = Path(path)
    text = read_text(file, "load file")
    components: tuple[str, ...] = ()
    reference = ""
    rows: list[list[str]] = []
    numbers: list[int] = []
    width = None
    average = False
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line:
            continue
        if line.startswith("#"):
            body = line.lstrip("#").strip()
            key, _, value = body.partition(":")
            key = key.lower()
            if "components" in key and "n.components" not in key and value.strip():
                components = tuple(c.strip() for c in value.split(",") if c.strip())
            elif "ref.sys" in key:
                reference = value.strip()
            elif "average" in body.lower():
                average = True
            continue
        tokens = line.replace(",", " ").split()
        if not rows and not _numeric(tokens[0]):
            # older DUST: the component list is a header line without '#'
            components = tuple(c.strip() for c in line.split(",") if c.strip())
            continue
        if width is None:
            width = len(tokens)
            if average or width in _DUST_AVERAGE_COLUMNS:
                raise InputError(
                    "this is a time-averaged integral_loads file (no time column); "
                    "write the loads without 'average' to get a time history",
                    file=file,
                )
            if width not in (_DUST_FULL_COLUMNS, _DUST_SHORT_COLUMNS):
                raise InputError(
                    f"expected {_DUST_FULL_COLUMNS} columns (t, F(3), M(3), R(9), off(3)) or "
                    f"{_DUST_SHORT_COLUMNS} (t, F, M) per row, found {width} at line {number}",
                    file=file,
                )
        elif len(tokens) != width:
            raise InputError(
                f"line {number} has {len(tokens)} columns, the first data row has {width}",
                file=file,
            )
        rows.append(tokens)
        numbers.append(number)
    if not rows:
        raise InputError("no data rows in the load file", file=file)
    try:
        data = np.array(rows, dtype=float)
    except ValueError:
        data = np.empty((len(rows), width))
        for i, tokens in enumerate(rows):
            try:
                data[i] = _parse_row(" ".join(tokens))
            except ValueError:
                raise InputError(f"non-numeric value at line {numbers[i]}", file=file) from None
    if width == _DUST_FULL_COLUMNS:
        rotation = data[:, 7:16].reshape(-1, 3, 3).transpose(0, 2, 1)  # Fortran column order
        offset = data[:, 16:19]
        notes: tuple[str, ...] = ()
    else:
        rotation, offset = np.eye(3), np.zeros(3)
        notes = ("no reference-frame columns: identity frame assumed",)
    bad = ~np.isfinite(data)
    if bad.any():
        row = int(np.argwhere(bad)[0][0])
        raise InputError(f"NaN or infinite value at line {numbers[row]}", file=file)
    return LoadHistory(
        t_s=data[:, 0],
        force_n=data[:, 1:4],
        moment_nm=data[:, 4:7],
        frame_rotation=rotation,
        frame_offset_m=offset,
        source=str(file),
        components=components,
        reference_frame=reference,
        notes=notes,
    )


def write_dust_integral_loads(path: str | Path, history: LoadHistory) -> Path:
    """Write ``history`` as a DUST ``integral_loads`` text file (19 columns per row).

    Parameters
    ----------
    path : path-like
        Destination, written atomically.
    history : LoadHistory

    Returns
    -------
    pathlib.Path
    """
    names = history.components or ("all",)
    lines = [
        f" # Integral loads: N.components: {len(names)}",
        f" #                 Ref.sys     : {history.reference_frame or '0'}",
        f" #                 Components  : {' , '.join(names)}",
        " #  t , Fx , Fy , Fz , Mx , My , Mz , ref_mat(9) , ref_off(3) ",
    ]
    rotation = history.frame_rotation.transpose(0, 2, 1).reshape(-1, 9)  # column-major
    data = np.column_stack(
        [history.t_s, history.force_n, history.moment_nm, rotation, history.frame_offset_m]
    )
    lines.extend("".join(f"{v:25.16E}" for v in row) for row in data)
    return write_text_atomic(path, "\n".join(lines) + "\n")


# ----------------------------------------------------------------------------- CSV
def read_csv_loads(path: str | Path) -> LoadHistory:
    """Read a CSV load history (columns :data:`CSV_LOAD_COLUMNS`, optional frame columns).

    Raises
    ------
    InputError
        Missing file or columns, non-numeric or NaN values (the column and line are named),
        an incomplete set of frame columns, non-monotonic time.
    """
    import pandas as pd

    file = input_file(path, "load file")
    try:
        frame = pd.read_csv(file, comment="#", skipinitialspace=True)
    except (
        pd.errors.ParserError,
        pd.errors.EmptyDataError,
        UnicodeDecodeError,
        IsADirectoryError,
    ) as exc:
        message = str(exc).splitlines()[0] if str(exc) else exc.__class__.__name__
        raise InputError(f"malformed CSV: {message}", file=file) from None
    frame.columns = [str(c).strip() for c in frame.columns]
    missing = [c for c in CSV_LOAD_COLUMNS if c not in frame.columns]
    if missing:
        raise InputError(f"missing columns {missing}; found {list(frame.columns)}", file=file)
    if frame.empty:
        raise InputError("no data rows in the load file", file=file)
    wanted = list(CSV_LOAD_COLUMNS)
    has_rotation = [c in frame.columns for c in CSV_FRAME_COLUMNS]
    has_offset = [c in frame.columns for c in CSV_OFFSET_COLUMNS]
    for group, present in ((CSV_FRAME_COLUMNS, has_rotation), (CSV_OFFSET_COLUMNS, has_offset)):
        if any(present) and not all(present):
            absent = [c for c, p in zip(group, present, strict=True) if not p]
            raise InputError(f"incomplete frame columns: missing {absent}", file=file)
        if all(present):
            wanted.extend(group)
    values = {}
    for column in wanted:
        numbers = pd.to_numeric(frame[column], errors="coerce").to_numpy(dtype=float)
        bad = ~np.isfinite(numbers)
        if bad.any():
            line = int(np.flatnonzero(bad)[0]) + 2
            raise InputError(
                f"non-numeric, NaN or infinite value at data line {line}", file=file, field=column
            )
        values[column] = numbers
    rotation = (
        np.stack([values[c] for c in CSV_FRAME_COLUMNS], axis=1).reshape(-1, 3, 3)
        if all(has_rotation)
        else None
    )
    offset = np.stack([values[c] for c in CSV_OFFSET_COLUMNS], axis=1) if all(has_offset) else None
    return LoadHistory(
        t_s=values["time_s"],
        force_n=np.stack([values[c] for c in CSV_LOAD_COLUMNS[1:4]], axis=1),
        moment_nm=np.stack([values[c] for c in CSV_LOAD_COLUMNS[4:7]], axis=1),
        frame_rotation=rotation,
        frame_offset_m=offset,
        source=str(file),
    )


def write_csv_loads(path: str | Path, history: LoadHistory) -> Path:
    """Write ``history`` as CSV with the frame columns (written atomically)."""
    header = ",".join((*CSV_LOAD_COLUMNS, *CSV_FRAME_COLUMNS, *CSV_OFFSET_COLUMNS))
    data = np.column_stack(
        [
            history.t_s,
            history.force_n,
            history.moment_nm,
            history.frame_rotation.reshape(-1, 9),
            history.frame_offset_m,
        ]
    )
    comment = f"# components: {', '.join(history.components)}\n" if history.components else ""
    body = "\n".join(",".join(f"{v:.17g}" for v in row) for row in data)
    return write_text_atomic(path, f"{comment}{header}\n{body}\n")


# ----------------------------------------------------------------------------- HDF5
def _h5py():
    return require("h5py", "reading or writing HDF5 load files")


def read_hdf5_loads(path: str | Path, group: str = "/") -> LoadHistory:
    """Read an HDF5 load history (datasets ``time_s``, ``force_n``, ``moment_nm``, optional
    ``frame_rotation``, ``frame_offset_m``) from ``group``.

    Raises
    ------
    InputError
        Missing file, group or dataset, wrong shapes, NaN, non-monotonic time.
    """
    h5py = _h5py()
    file = input_file(path, "load file")
    try:
        with h5py.File(file, "r") as handle:
            if group not in handle:
                raise InputError(f"no group {group!r}", file=file)
            node = handle[group]
            missing = [k for k in ("time_s", "force_n", "moment_nm") if k not in node]
            if missing:
                raise InputError(f"missing datasets {missing}; found {sorted(node)}", file=file)
            data = {
                k: _numeric_dataset(h5py, node[k], k, file)
                for k in node
                if k in ("time_s", "force_n", "moment_nm", "frame_rotation", "frame_offset_m")
            }
            components = node.attrs.get("components", "")
            reference = node.attrs.get("reference_frame", "")
    except OSError as exc:
        raise InputError(f"cannot read HDF5 file ({exc})", file=file) from None
    if isinstance(components, bytes):
        components = components.decode()
    if isinstance(reference, bytes):
        reference = reference.decode()
    return LoadHistory(
        t_s=data["time_s"],
        force_n=data["force_n"],
        moment_nm=data["moment_nm"],
        frame_rotation=data.get("frame_rotation"),
        frame_offset_m=data.get("frame_offset_m"),
        source=str(file),
        components=tuple(c.strip() for c in str(components).split(",") if c.strip()),
        reference_frame=str(reference),
    )


def write_hdf5_loads(path: str | Path, history: LoadHistory, group: str = "/") -> Path:
    """Write ``history`` to an HDF5 file (a temporary file renamed into place)."""
    import os
    import tempfile

    h5py = _h5py()
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    os.close(fd)
    try:
        with h5py.File(tmp, "w") as handle:
            node = handle.require_group(group)
            node["time_s"] = history.t_s
            node["force_n"] = history.force_n
            node["moment_nm"] = history.moment_nm
            node["frame_rotation"] = history.frame_rotation
            node["frame_offset_m"] = history.frame_offset_m
            node.attrs["components"] = ",".join(history.components)
            node.attrs["reference_frame"] = history.reference_frame
        os.replace(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return target


def _numeric_dataset(h5py, item, name: str, file: Path) -> np.ndarray:
    """An HDF5 dataset as a float array; InputError for a group or a non-numeric dataset."""
    if not isinstance(item, h5py.Dataset):
        raise InputError("is a group, expected a numeric dataset", file=file, field=name)
    if item.dtype.kind not in "biuf":
        raise InputError(
            f"dataset of kind {item.dtype.kind!r} ({item.dtype}), expected numbers",
            file=file,
            field=name,
        )
    return np.asarray(item[()], dtype=float)


def read_loads(path: str | Path) -> LoadHistory:
    """Read a load history, choosing the reader by the file suffix (``.csv``, ``.h5``/``.hdf5``,
    anything else: DUST ``integral_loads`` text)."""
    suffix = Path(path).suffix.lower()
    if suffix == ".csv":
        return read_csv_loads(path)
    if suffix in (".h5", ".hdf5"):
        return read_hdf5_loads(path)
    return read_dust_integral_loads(path)
