"""Readers of flight logs: CSV with units in the header, PX4 ULog and ArduPilot DataFlash.

Every reader returns, for each requested signal, its own sample times [s] and its values
converted to SI; the samples are not resampled (see :mod:`hqcert.flightdata.resample`).

* CSV (``.csv``): read by :func:`hqcert.fidelity.reference_data.load_reference` (a ``time_s``
  column, units in the header as ``name [unit]`` or in a ``<file>.yaml`` sidecar).
* PX4 ULog (``.ulg``): read with pyulog. A signal is ``topic.field`` of the first instance
  (``multi_id`` 0) of the topic, or ``topic[k].field`` of its instance ``k``; time is the
  message ``timestamp`` [µs] on the log's clock. A topic with a quaternion ``q[0..3]``
  (``vehicle_attitude``) also has the derived fields ``roll``, ``pitch`` and ``yaw`` [rad]: its
  Z-Y-X Euler angles, unwrapped.
* ArduPilot DataFlash (``.bin``): read with pymavlink's ``DFReader_binary``. A signal is
  ``MSG.Field``; time is the message's ``TimeUS`` field [µs] (the reader's message time when
  the message has no ``TimeUS``). A message logged by several instances (its instance field,
  e.g. ``I`` of ``IMU``, marked ``#`` in the log's ``FMTU`` units) is read by instance:
  ``MSG.Field`` is instance 0, ``MSG[k].Field`` instance ``k``.

pyulog and pymavlink are the optional extra ``logs`` (:func:`hqcert.extras.require` names it).
"""

from __future__ import annotations

import contextlib
import io
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hqcert.errors import InputError
from hqcert.extras import require
from hqcert.fidelity.reference_data import UNITS, load_reference
from hqcert.flightdata.signals import SignalSpec
from hqcert.reading import input_file

FORMATS = {".csv": "csv", ".ulg": "ulog", ".bin": "dataflash"}
#: derived ULog fields of a topic with a quaternion q[0..3] (e.g. vehicle_attitude.roll) [rad]
EULER_FIELDS = ("roll", "pitch", "yaw")
_US = 1e-6
#: a ULog topic or DataFlash message with its instance, ``topic[k]`` (``multi_id`` k, or the
#: value k of the message's instance field)
_INSTANCE = re.compile(r"(?P<topic>[^\[\]]+)\[(?P<instance>\d+)\]")


@dataclass(frozen=True, eq=False)
class RawSignal:
    """One signal of a log on its own sample times, in SI.

    Attributes
    ----------
    spec : SignalSpec
        The signal as requested.
    time_s : numpy.ndarray
        Sample times on the log's clock [s], strictly increasing.
    values : numpy.ndarray
        Values in ``si_unit``.
    unit : str
        Unit of the values in the log.
    si_unit : str
        Unit of ``values``.
    """

    spec: SignalSpec
    time_s: np.ndarray
    values: np.ndarray
    unit: str
    si_unit: str


def log_format(path: Path) -> str:
    """``"csv"``, ``"ulog"`` or ``"dataflash"`` from the file suffix, else InputError."""
    try:
        return FORMATS[path.suffix.lower()]
    except KeyError:
        raise InputError(
            f"unsupported log type {path.suffix!r}: expected {', '.join(FORMATS)}", file=path
        ) from None


def read_signals(path, specs: list[SignalSpec]) -> dict[str, RawSignal]:
    """Read ``specs`` from a log, keyed by signal name.

    Parameters
    ----------
    path : path-like
        ``.csv``, ``.ulg`` or ``.bin`` file.
    specs : list of SignalSpec
        The signals; log signals (ULog, DataFlash) need a unit.

    Returns
    -------
    dict of str to RawSignal

    Raises
    ------
    InputError
        Missing or unreadable file, unsupported type, missing reader package (naming the
        ``logs`` extra), a missing topic/message or field (naming the log, the topic and the
        field, with the available names), a log signal without a unit, a CSV unit that disagrees
        with the header, non-finite values, or sample times that do not increase.
    """
    file = input_file(path, "flight log")
    kind = log_format(file)
    if kind == "csv":
        return _read_csv(file, specs)
    for spec in specs:
        if spec.unit is None:
            raise InputError(
                f"give the unit of {spec.name!r} as {spec.name}:UNIT (e.g. :rad/s); "
                f"{kind} logs carry none the reader uses",
                file=file,
                field=spec.name,
            )
        if not spec.field:
            what = "topic.field" if kind == "ulog" else "MSG.Field"
            raise InputError(f"a {kind} signal is {what}, got {spec.name!r}", file=file)
    columns = _read_ulog(file, specs) if kind == "ulog" else _read_dataflash(file, specs)
    signals = {}
    for spec in specs:
        time_s, values = columns[spec.name]
        signals[spec.name] = _raw(file, spec, time_s, values, spec.unit)
    return signals


def _raw(file: Path, spec: SignalSpec, time_s, values, unit: str) -> RawSignal:
    """Check finiteness and increasing time, convert to SI."""
    time_s = np.asarray(time_s, dtype=float)
    values = np.asarray(values, dtype=float)
    where = f"{spec.group} field {spec.field}" if spec.field else spec.name
    if time_s.size < 2:
        raise InputError(f"{where}: {time_s.size} sample(s), need at least 2", file=file)
    bad = np.flatnonzero(~np.isfinite(values))
    if bad.size:
        raise InputError(
            f"{where}: {bad.size} non-finite value(s), first at t = {time_s[bad[0]]:.6f} s",
            file=file,
            field=spec.name,
        )
    back = np.flatnonzero(np.diff(time_s) <= 0.0)
    if back.size:
        i = int(back[0]) + 1
        raise InputError(
            f"{where}: time not monotonic at sample {i}: {time_s[i]:.6f} s after "
            f"{time_s[i - 1]:.6f} s",
            file=file,
            field=spec.name,
        )
    si_unit, factor = UNITS[unit]
    return RawSignal(spec, _frozen(time_s), _frozen(factor * values), unit, si_unit)


def _read_csv(file: Path, specs: list[SignalSpec]) -> dict[str, RawSignal]:
    data = load_reference(file)
    signals = {}
    for spec in specs:
        if spec.name not in data.signals:
            raise InputError(
                f"no column {spec.name!r}; columns: {', '.join(sorted(data.signals))}",
                file=file,
                field=spec.name,
            )
        info = data.info[spec.name]
        if spec.unit is not None and spec.unit != info.source_unit:
            raise InputError(
                f"unit {spec.unit!r} given for {spec.name!r} but the file says "
                f"{info.source_unit!r}",
                file=file,
                field=spec.name,
            )
        factor = UNITS[info.source_unit][1]
        signals[spec.name] = _raw(
            file, spec, data.time_s, data.signals[spec.name] / factor, info.source_unit
        )
    return signals


def _read_ulog(file: Path, specs: list[SignalSpec]) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    ULog = require("pyulog", "reading ULog files").ULog
    chosen = {spec.name: _instance(spec) for spec in specs}
    topics = sorted({topic for topic, _ in chosen.values()})
    try:
        with contextlib.redirect_stdout(io.StringIO()):
            log = ULog(str(file), topics)
    except Exception as exc:  # pyulog raises bare exceptions of several types on bad files
        raise InputError(f"not a readable ULog file ({exc})", file=file) from None
    datasets = {(d.name, d.multi_id): d for d in log.data_list}
    columns = {}
    for spec in specs:
        topic, instance = chosen[spec.name]
        dataset = datasets.get((topic, instance))
        if dataset is None and (found := sorted(m for t, m in datasets if t == topic)):
            raise InputError(
                f"topic {topic!r} has no instance {instance}; instances: "
                + ", ".join(map(str, found)),
                file=file,
                field=spec.name,
            )
        data = None if dataset is None else {**dataset.data, **_euler_angles(dataset.data)}
        fields = None if data is None else [k for k in data if k != "timestamp"]
        _check_named(file, spec, "topic", topic, fields, lambda: _ulog_topics(file))
        columns[spec.name] = (_US * data["timestamp"], data[spec.field])
    return columns


def _instance(spec: SignalSpec) -> tuple[str, int]:
    """The topic (message) and instance of a ULog (DataFlash) signal: ``topic`` is instance 0,
    ``topic[k]`` instance ``k``."""
    match = _INSTANCE.fullmatch(spec.group)
    if match is None:
        return spec.group, 0
    return match["topic"], int(match["instance"])


def _euler_angles(data: dict) -> dict[str, np.ndarray]:
    """Derived fields ``roll``, ``pitch``, ``yaw`` [rad] of a topic with a quaternion
    ``q[0..3]`` (Hamilton, scalar first, rotating the body frame into the reference frame, as
    PX4's ``vehicle_attitude.q``): the Z-Y-X Euler angles, each unwrapped to be continuous."""
    keys = [f"q[{i}]" for i in range(4)]
    if not all(k in data for k in keys) or any(k in data for k in EULER_FIELDS):
        return {}
    w, x, y, z = (np.asarray(data[k], dtype=float) for k in keys)
    roll = np.arctan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y))
    pitch = np.arcsin(np.clip(2.0 * (w * y - z * x), -1.0, 1.0))
    yaw = np.arctan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
    return {name: np.unwrap(a) for name, a in zip(EULER_FIELDS, (roll, pitch, yaw), strict=True)}


def _read_dataflash(
    file: Path, specs: list[SignalSpec]
) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    require("pymavlink", "reading DataFlash logs")
    from pymavlink.DFReader import DFReader_binary

    try:
        with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
            log = DFReader_binary(str(file), zero_time_base=True)
    except Exception as exc:  # pymavlink raises bare exceptions of several types on bad files
        raise InputError(f"not a readable DataFlash log ({exc})", file=file) from None
    chosen = {spec.name: _instance(spec) for spec in specs}
    messages = sorted({message for message, _ in chosen.values()})
    known = {fmt.name: fmt for fmt in log.formats.values() if fmt.name != "FMT"}
    for spec in specs:
        message, instance = chosen[spec.name]
        fmt = known.get(message)
        fields = None if fmt is None else [c for c in fmt.columns if c != "TimeUS"]
        _check_named(file, spec, "message", message, fields, lambda: sorted(known))
        if _INSTANCE.fullmatch(spec.group) and fmt.instance_field is None:
            raise InputError(
                f"message {message!r} is not logged by instances (no instance field in the "
                f"log's FMTU units); read it as {message}.{spec.field}",
                file=file,
                field=spec.name,
            )
    rows: dict[str, list[tuple[float, dict]]] = {name: [] for name in messages}
    while True:
        try:
            with contextlib.redirect_stderr(io.StringIO()):
                message = log.recv_match(type=messages)
        except Exception as exc:  # a truncated or corrupt record
            raise InputError(
                f"DataFlash log unreadable after a record ({exc})", file=file
            ) from None
        if message is None:
            break
        values = message.to_dict()
        time_s = _US * values["TimeUS"] if "TimeUS" in values else message._timestamp
        rows[message.get_type()].append((time_s, values))
    columns = {}
    for spec in specs:
        message, instance = chosen[spec.name]
        found = rows[message]
        if not found:
            raise InputError(
                f"message {message!r} is defined but never logged", file=file, field=spec.name
            )
        key = known[message].instance_field
        if key is not None:
            logged = sorted({int(v[key]) for _, v in found})
            found = [(t, v) for t, v in found if int(v[key]) == instance]
            if not found:
                raise InputError(
                    f"message {message!r} has no instance {instance}; instances: "
                    f"{', '.join(map(str, logged))}",
                    file=file,
                    field=spec.name,
                )
        columns[spec.name] = (
            np.array([t for t, _ in found]),
            np.array([v[spec.field] for _, v in found], dtype=float),
        )
    return columns


def _check_named(file: Path, spec: SignalSpec, word: str, group: str, fields, available) -> None:
    """InputError naming the log, the topic/message and the field when either is missing.

    ``fields`` are the fields of ``group``, the topic or message of ``spec`` without its
    instance (None when the group is not in the log); ``available()`` lists the groups that are.
    """
    if fields is None:
        raise InputError(
            f"no {word} {group!r} in the log; {word}s: {', '.join(available()) or 'none'}",
            file=file,
            field=spec.name,
        )
    if spec.field not in fields:
        raise InputError(
            f"{word} {group!r} has no field {spec.field!r}; fields: {', '.join(fields)}",
            file=file,
            field=spec.name,
        )


def _ulog_topics(file: Path) -> list[str]:
    """Every topic with data in a ULog file (read again without a topic filter), its further
    instances as ``topic[k]``."""
    from pyulog import ULog  # present: the file was read with it

    with contextlib.redirect_stdout(io.StringIO()):
        found = {(d.name, d.multi_id) for d in ULog(str(file)).data_list}
    return [name if k == 0 else f"{name}[{k}]" for name, k in sorted(found)]


def _frozen(array: np.ndarray) -> np.ndarray:
    array.flags.writeable = False
    return array
