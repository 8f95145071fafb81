"""Reference (flight-test) data: import and unit conversion to SI (alignment with the model:
:mod:`hqcert.fidelity.alignment`).

Time histories
--------------
A CSV file holds one column per signal and a ``time_s`` column [s]; a MATLAB ``.mat`` file (v7 or
older) holds one numeric vector per signal and a vector ``time_s``. The unit of every column is
given in the CSV header as ``name [unit]`` or in a sidecar YAML file named after the data file
with ``.yaml`` appended (``run.csv.yaml``, ``run.mat.yaml``)::

    units: {pitch: deg, q: deg/s, v_z: ft/min}   # data name -> unit
    mapping: {pitch: theta, v_z: h_dot_m_s}      # data name -> model signal name
    time_offset_s: 0.0                           # added to the file's time [s]
    notes: free text
    origin: flight_test                          # flight_test | simulation | synthetic
    description: prototype 2, flight 41, pitch step at 6 m/s

Origin
------
Every reference-data set used as evidence declares where it comes from (:func:`reference_origin`):
``origin`` (``flight_test``, ``simulation`` or ``synthetic``) with a free-text ``description``,
at the top of a snapshot file or in the sidecar of a time history or frequency response. Data
generated from the model under test are ``synthetic`` and never count as sourced evidence.

A unit given in both places must agree. Blank rows at the end of a CSV file are ignored; any
other empty, NaN, infinite or non-numeric value is refused, naming the signal and the row (data
rows count from 1 after the header, so row ``n`` is on line ``n + 1``). Time must increase, and
no step may exceed ``GAP_FACTOR`` (3) times the median step.

Units
-----
Values are converted to SI: ``deg → rad``, ``deg/s → rad/s``, ``rpm → rad/s``, ``kt → m/s``,
``ft/min → m/s``, ``ft → m``; ``rad``, ``rad/s``, ``m/s``, ``m``, ``s`` and ``%`` are kept.
Pilot sticks of autopilot logs become % of travel: ``norm`` (normalised, ±1 = full travel,
× 100) and ``pwm_us`` (RC pulse width, 500 µs from neutral = full travel, × 0.2; the neutral is
an offset that trim removal takes away). Any other unit is refused. A unit requested for the
model signal (``units`` of :func:`load_reference`) must convert to the same SI unit as the data.

Mapping
-------
Data names become model signal names through the mapping (the sidecar's and the ``mapping``
argument, which must not contradict each other); a data name without an entry keeps its name.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Mapping
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Literal

import numpy as np
import pandas as pd
import scipy.io
from pydantic import Field, FiniteFloat

from hqcert.errors import InputError
from hqcert.model.files import read_yaml, validate
from hqcert.reading import input_file
from hqcert.schema import FileSchema

TIME = "time_s"
# unit -> (SI unit, factor): value [SI] = factor * value [unit]
UNITS: dict[str, tuple[str, float]] = {
    "s": ("s", 1.0),
    "rad": ("rad", 1.0),
    "deg": ("rad", math.pi / 180.0),
    "rad/s": ("rad/s", 1.0),
    "deg/s": ("rad/s", math.pi / 180.0),
    "rpm": ("rad/s", math.pi / 30.0),
    "m/s": ("m/s", 1.0),
    "kt": ("m/s", 1852.0 / 3600.0),
    "ft/min": ("m/s", 0.3048 / 60.0),
    "m": ("m", 1.0),
    "ft": ("m", 0.3048),
    "%": ("%", 1.0),
    # pilot stick of autopilot logs, as % of travel from neutral: normalised (±1 = full travel)
    # and RC pulse width in µs (500 µs from neutral = full travel, the 1000–2000 µs RC range;
    # the neutral, 1500 µs, is removed with the trim)
    "norm": ("%", 100.0),
    "pwm_us": ("%", 0.2),
}
# A gap between samples larger than this multiple of the median step is refused.
GAP_FACTOR = 3.0

_HEADER = re.compile(r"^(?P<name>.*?)\s*\[\s*(?P<unit>[^\]]*?)\s*\]$")


Origin = Literal["flight_test", "simulation", "synthetic"]


class _Sidecar(FileSchema):
    origin: Origin | None = None
    description: str | None = None
    units: dict[str, str] = Field(default_factory=dict)
    mapping: dict[str, str] = Field(default_factory=dict)
    time_offset_s: FiniteFloat = 0.0
    notes: str | None = None


class _SnapshotEntry(FileSchema):
    condition: str
    values: dict[str, FiniteFloat] = Field(min_length=1)
    units: dict[str, str]


class _SnapshotFile(FileSchema):
    origin: Origin | None = None
    description: str | None = None
    mapping: dict[str, str] = Field(default_factory=dict)
    snapshots: list[_SnapshotEntry] = Field(min_length=1)


@dataclass(frozen=True)
class ReferenceOrigin:
    """Where a reference-data set comes from.

    Attributes
    ----------
    origin : {"flight_test", "simulation", "synthetic"}
        ``synthetic``: generated from the model under test (or a variant of it); never sourced
        evidence.
    description : str
        Free text: aircraft, flight, instrumentation, or how the data were generated.
    """

    origin: str
    description: str


def reference_origin(path: str | Path) -> ReferenceOrigin:
    """The declared origin of a reference-data set (see the module text).

    Parameters
    ----------
    path : path-like
        A snapshot ``.yaml`` file (``origin`` and ``description`` at its top), or a time-history
        or frequency-response file whose sidecar ``<file>.yaml`` declares them.

    Raises
    ------
    InputError
        When the origin or its description is not declared, naming the file to add them to.
    """
    file = Path(path)
    snapshot = file.suffix in (".yaml", ".yml")
    declared = file if snapshot else Path(f"{file}.yaml")
    schema = _SnapshotFile if snapshot else _Sidecar
    data = validate(schema, read_yaml(declared), file=declared) if declared.is_file() else None
    if data is None or data.origin is None or not (data.description or "").strip():
        raise InputError(
            "reference data must declare their origin: add 'origin: flight_test | simulation |"
            " synthetic' and a 'description'"
            + ("" if snapshot else f" to the sidecar {declared.name}"),
            file=declared,
            field="origin",
        )
    return ReferenceOrigin(data.origin, data.description.strip())


@dataclass(frozen=True)
class SignalInfo:
    """Where a reference signal came from and its units.

    Attributes
    ----------
    name : str
        Model signal name.
    data_name : str
        Name in the data file.
    source_unit : str
        Unit in the data file.
    unit : str
        SI unit of the stored values.
    unit_from : str
        Where ``source_unit`` was given: ``"header"``, ``"sidecar"``, ``"header and sidecar"`` or
        ``"snapshot"``.
    model_unit : str or None
        Unit of the model signal, as requested; None when not requested.
    """

    name: str
    data_name: str
    source_unit: str
    unit: str
    unit_from: str
    model_unit: str | None

    def to_dict(self) -> dict:
        """JSON-able dict."""
        return asdict(self)


@dataclass(frozen=True, eq=False)
class ReferenceData:
    """Reference time histories in SI units, keyed by model signal name.

    Attributes
    ----------
    file : str
        The data file.
    sidecar : str or None
        The sidecar YAML file, when there is one.
    time_s : numpy.ndarray
        Sample times [s]: the file's time plus ``time_offset_s``.
    signals : dict of str to numpy.ndarray
        Values in SI units (see ``info``), one array per model signal.
    info : dict of str to SignalInfo
        Origin and units of every signal.
    time_offset_s : float
        Offset added to the file's time [s] (sidecar ``time_offset_s``).
    notes : str or None
        Sidecar notes.
    """

    file: str
    sidecar: str | None
    time_s: np.ndarray
    signals: dict[str, np.ndarray]
    info: dict[str, SignalInfo]
    time_offset_s: float
    notes: str | None

    def to_dict(self) -> dict:
        """JSON-able dict with the data."""
        return {
            "file": self.file,
            "sidecar": self.sidecar,
            "time_offset_s": self.time_offset_s,
            "notes": self.notes,
            "n_samples": int(self.time_s.size),
            "time_s": self.time_s.tolist(),
            "signals": {name: values.tolist() for name, values in self.signals.items()},
            "info": {name: info.to_dict() for name, info in self.info.items()},
        }


@dataclass(frozen=True)
class Snapshot:
    """One trim snapshot: values in SI units keyed by model signal name.

    Attributes
    ----------
    file : str
        The snapshot file.
    index : int
        Position in the file's ``snapshots`` list, from 0.
    condition : str
        The flight condition, as written.
    values : dict of str to float
        Values in SI units (see ``info``).
    info : dict of str to SignalInfo
        Origin and units of every value.
    """

    file: str
    index: int
    condition: str
    values: dict[str, float]
    info: dict[str, SignalInfo]

    def to_dict(self) -> dict:
        """JSON-able dict."""
        return {
            "file": self.file,
            "index": self.index,
            "condition": self.condition,
            "values": dict(self.values),
            "info": {name: info.to_dict() for name, info in self.info.items()},
        }


def load_reference(
    path: str | Path,
    *,
    mapping: Mapping[str, str] | None = None,
    units: Mapping[str, str] | None = None,
) -> ReferenceData:
    """Read reference time histories from a CSV or MATLAB file and convert them to SI.

    Parameters
    ----------
    path : path-like
        ``.csv`` or ``.mat`` file (see module docstring); its sidecar ``<file>.yaml`` is read
        when present.
    mapping : mapping of str to str, optional
        Data name -> model signal name, merged with the sidecar mapping.
    units : mapping of str to str, optional
        Model signal name -> unit of that model signal; the data must have a unit of the same
        kind (same SI unit).

    Returns
    -------
    ReferenceData

    Raises
    ------
    InputError
        Missing, empty or unreadable file; a column without a unit or with an unknown unit;
        header and sidecar units that disagree; no ``time_s``; an empty, NaN, infinite or
        non-numeric value (signal and row); time not increasing (row); a gap in time larger than
        ``GAP_FACTOR`` times the median step (where); a mapping or ``units`` entry naming a
        missing signal or contradicting another; a data unit that does not match the requested
        model unit (signal and both units).
    """
    file = input_file(path, "reference data file")
    if file.suffix.lower() == ".csv":
        columns, header_units, where = _read_csv(file)
    elif file.suffix.lower() == ".mat":
        columns, where = _read_mat(file)
        header_units = {}
    else:
        raise InputError(f"unsupported file type {file.suffix!r}: expected .csv or .mat", file=file)

    sidecar_file = Path(f"{file}.yaml")
    sidecar = (
        validate(_Sidecar, read_yaml(sidecar_file), file=sidecar_file)
        if sidecar_file.is_file()
        else _Sidecar()
    )
    if TIME not in columns:
        raise InputError(f"no {TIME!r} column; found {sorted(columns)}", file=file)
    time_s = columns.pop(TIME)
    _check_time(time_s, file, where)

    source_units = _source_units(columns, header_units, sidecar, file, sidecar_file)
    merged = _merged_mapping(sidecar.mapping, mapping, columns, sidecar_file, file)
    names = _model_names(columns, merged, file)
    _check_available(units or {}, set(names.values()), "units names missing signal", file)
    requested = _requested_units(units, source_units, names, file)

    signals, info = {}, {}
    for data_name, values in columns.items():
        name = names[data_name]
        unit, unit_from = source_units[data_name]
        si_unit, factor = UNITS[unit]
        signals[name] = read_only(factor * values)
        info[name] = SignalInfo(name, data_name, unit, si_unit, unit_from, requested.get(name))
    time_offset_s = float(sidecar.time_offset_s)
    return ReferenceData(
        file=str(file),
        sidecar=str(sidecar_file) if sidecar_file.is_file() else None,
        time_s=read_only(time_s + time_offset_s),
        signals=signals,
        info=info,
        time_offset_s=time_offset_s,
        notes=sidecar.notes,
    )


def load_snapshots(
    path: str | Path,
    *,
    mapping: Mapping[str, str] | None = None,
    units: Mapping[str, str] | None = None,
) -> tuple[Snapshot, ...]:
    """Read trim snapshots from a YAML file and convert them to SI.

    The file holds ``snapshots: [{condition: str, values: {name: value}, units: {name: unit}}]``
    with a unit for every value, and optionally ``mapping: {data name: model name}``. Every
    ``mapping`` and ``units`` entry must name a signal of at least one snapshot.

    Parameters
    ----------
    path : path-like
        The YAML file.
    mapping : mapping of str to str, optional
        Data name -> model signal name, merged with the file's mapping.
    units : mapping of str to str, optional
        Model signal name -> unit of that model signal (as for :func:`load_reference`).

    Returns
    -------
    tuple of Snapshot

    Raises
    ------
    InputError
        Malformed file; a value without a unit or with an unknown unit; a mapping or ``units``
        entry that names a missing signal or contradicts another; a unit mismatch.
    """
    file = Path(path)
    content = validate(_SnapshotFile, read_yaml(file), file=file)
    in_any = {data_name for entry in content.snapshots for data_name in entry.values}
    merged = _merged_mapping(content.mapping, mapping, in_any, file, file)
    model_names = {merged.get(data_name, data_name) for data_name in in_any}
    _check_available(units or {}, model_names, "units names missing signal", file)
    snapshots = []
    for index, entry in enumerate(content.snapshots):
        prefix = f"snapshots.{index}"
        extra = sorted(set(entry.units) - set(entry.values))
        if extra:
            raise InputError(
                f"unit given for missing value {extra[0]!r}",
                file=file,
                field=f"{prefix}.units.{extra[0]}",
            )
        source_units = {}
        for data_name in entry.values:
            if data_name not in entry.units:
                raise InputError(f"no unit for {data_name!r}", file=file, field=f"{prefix}.units")
            source_units[data_name] = (
                _known_unit(entry.units[data_name], file, f"{prefix}.units.{data_name}"),
                "snapshot",
            )
        names = _model_names(entry.values, merged, file)
        requested = _requested_units(units, source_units, names, file, prefix)
        values, info = {}, {}
        for data_name, value in entry.values.items():
            name = names[data_name]
            unit = source_units[data_name][0]
            si_unit, factor = UNITS[unit]
            values[name] = factor * float(value)
            info[name] = SignalInfo(name, data_name, unit, si_unit, "snapshot", requested.get(name))
        snapshots.append(Snapshot(str(file), index, entry.condition, values, info))
    return tuple(snapshots)


def _read_csv(file: Path) -> tuple[dict[str, np.ndarray], dict[str, str], Callable[[int], str]]:
    """Columns by data name, header units, and a describer of a sample index."""
    try:
        frame = pd.read_csv(
            file, dtype=str, keep_default_na=False, skip_blank_lines=False, skipinitialspace=True
        )
    except pd.errors.EmptyDataError:
        raise InputError("empty file", file=file) from None
    except (pd.errors.ParserError, UnicodeDecodeError) as exc:
        raise InputError(f"malformed CSV: {str(exc).splitlines()[0]}", file=file) from None
    text = frame.fillna("").apply(lambda column: column.str.strip())
    filled = np.flatnonzero((text != "").any(axis=1).to_numpy())
    text = text.iloc[: filled[-1] + 1 if filled.size else 0]
    if text.empty:
        raise InputError("no data rows", file=file)

    columns, header_units = {}, {}
    for header in text.columns:
        match = _HEADER.match(str(header).strip())
        name = (match["name"] if match else str(header)).strip()
        if not name or name in columns:
            raise InputError(f"empty or repeated column name in header {header!r}", file=file)
        if match:
            header_units[name] = match["unit"]
        columns[name] = pd.to_numeric(text[header], errors="coerce").to_numpy(dtype=float)
        bad = np.flatnonzero(~np.isfinite(columns[name]))
        if bad.size:
            row = int(bad[0])
            raise InputError(
                f"value {text[header].iloc[row]!r} at row {row + 1} (line "
                f"{row + 2}) is not a finite number",
                file=file,
                field=name,
            )
    return columns, header_units, lambda i: f"row {i + 1} (line {i + 2})"


def _read_mat(file: Path) -> tuple[dict[str, np.ndarray], Callable[[int], str]]:
    """Vectors by variable name, and a describer of a sample index."""
    try:
        content = scipy.io.loadmat(file, squeeze_me=True)
    except NotImplementedError:
        raise InputError("MATLAB v7.3 files are not supported: save with -v7", file=file) from None
    except (ValueError, TypeError, OSError) as exc:
        raise InputError(f"cannot read MATLAB file: {exc}", file=file) from None
    columns = {}
    for name, value in content.items():
        if name.startswith("__"):
            continue
        values = np.asarray(value)
        if values.dtype.kind not in "biuf" or values.ndim != 1:
            raise InputError(
                f"expected a numeric vector, got {values.dtype} of shape {values.shape}",
                file=file,
                field=name,
            )
        columns[name] = values.astype(float)
        bad = np.flatnonzero(~np.isfinite(columns[name]))
        if bad.size:
            raise InputError(
                f"value at row {bad[0] + 1} (sample index {bad[0]}) is not a finite number",
                file=file,
                field=name,
            )
    if not columns:
        raise InputError("empty file: no variables", file=file)
    lengths = {values.size for values in columns.values()}
    if len(lengths) > 1:
        size = columns[TIME].size if TIME in columns else max(lengths)
        odd = next(name for name, values in columns.items() if values.size != size)
        raise InputError(f"has {columns[odd].size} samples, expected {size}", file=file, field=odd)
    return columns, lambda i: f"row {i + 1} (sample index {i})"


def _check_time(time_s: np.ndarray, file: Path, where: Callable[[int], str]) -> None:
    """Refuse fewer than 2 samples, time not increasing, and gaps."""
    if time_s.size < 2:
        raise InputError(f"at least 2 samples needed, got {time_s.size}", file=file, field=TIME)
    steps = np.diff(time_s)
    back = np.flatnonzero(steps <= 0.0)
    if back.size:
        i = int(back[0]) + 1
        raise InputError(
            f"time not increasing at {where(i)}: {time_s[i]:.9g} s after {time_s[i - 1]:.9g} s",
            file=file,
            field=TIME,
        )
    median = float(np.median(steps))
    gaps = np.flatnonzero(steps > GAP_FACTOR * median)
    if gaps.size:
        i = int(gaps[0])
        raise InputError(
            f"gap of {steps[i]:.6g} s between {where(i)} and {where(i + 1)} "
            f"({time_s[i]:.9g} to {time_s[i + 1]:.9g} s), more than "
            f"{GAP_FACTOR:g} x the median step {median:.6g} s ({gaps.size} gap(s))",
            file=file,
            field=TIME,
        )


def _source_units(columns, header_units, sidecar: _Sidecar, file: Path, sidecar_file: Path):
    """Data name -> (unit, where it was given), for every column; time must be in s."""
    for name in sidecar.units:
        if name not in columns and name != TIME:
            raise InputError(
                f"unit given for missing signal {name!r}", file=sidecar_file, field=f"units.{name}"
            )
    for place in (header_units, sidecar.units):
        if place.get(TIME, "s") != "s":
            raise InputError(f"time must be in s, got {place[TIME]!r}", file=file, field=TIME)
    units = {}
    for name in columns:
        header, side = header_units.get(name), sidecar.units.get(name)
        if header is not None and side is not None and header != side:
            raise InputError(
                f"header unit {header!r} and sidecar unit {side!r} disagree",
                file=sidecar_file,
                field=f"units.{name}",
            )
        if header is None and side is None:
            raise InputError(
                f"no unit: give it in the header as '{name} [unit]' or in "
                f"{sidecar_file.name} under units",
                file=file,
                field=name,
            )
        unit_from = "header and sidecar" if header and side else "header" if header else "sidecar"
        units[name] = (_known_unit(header or side, file, name), unit_from)
    return units


def _merged_mapping(file_mapping, mapping, available, mapping_file: Path, file: Path):
    """The file's mapping updated by the ``mapping`` argument; every key must be available."""
    merged = dict(file_mapping)
    for data_name, name in (mapping or {}).items():
        if merged.get(data_name, name) != name:
            raise InputError(
                f"mapping argument maps {data_name!r} to {name!r}, the file to "
                f"{merged[data_name]!r}",
                file=mapping_file,
                field=f"mapping.{data_name}",
            )
        merged[data_name] = name
    _check_available(merged, available, "mapping names missing signal", file, "mapping.")
    return merged


def _model_names(data_names, mapping, file: Path) -> dict[str, str]:
    """Data name -> model name for every data name; two data names may not share a model name."""
    names = {data_name: mapping.get(data_name, data_name) for data_name in data_names}
    seen: dict[str, str] = {}
    for data_name, name in names.items():
        if name == TIME or name in seen:
            other = TIME if name == TIME else seen[name]
            raise InputError(
                f"{data_name!r} and {other!r} both become model signal {name!r}",
                file=file,
                field=f"mapping.{data_name}",
            )
        seen[name] = data_name
    return names


def _check_available(keys, available, message: str, file: Path, prefix: str = "") -> None:
    """InputError for the first of ``keys`` not in ``available``."""
    for key in keys:
        if key not in available:
            raise InputError(
                f"{message} {key!r}; found {sorted(available)}", file=file, field=f"{prefix}{key}"
            )


def _requested_units(units, source_units, names, file: Path, prefix: str = ""):
    """Model name -> requested unit for the signals in ``names``, checked against the data."""
    requested = {}
    where = f"{prefix}: " if prefix else ""
    for data_name, name in names.items():
        if name not in (units or {}):
            continue
        unit = _known_unit(units[name], file, name)
        data_unit = source_units[data_name][0]
        if UNITS[unit][0] != UNITS[data_unit][0]:
            raise InputError(
                f"{where}data unit {data_unit!r} does not match the model unit {unit!r}",
                file=file,
                field=name,
            )
        requested[name] = unit
    return requested


def _known_unit(unit: str, file: Path, field: str) -> str:
    """``unit`` if it is in UNITS, else InputError listing the known units."""
    if unit not in UNITS:
        raise InputError(
            f"unknown unit {unit!r}; known: {', '.join(UNITS)}", file=file, field=field
        )
    return unit


def read_only(array: np.ndarray) -> np.ndarray:
    """``array`` made read-only (and returned)."""
    array.flags.writeable = False
    return array
