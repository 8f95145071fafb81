"""Writers of small flight logs for the tests, to the formats' published specifications.

* PX4 ULog (*ULog File Format*, PX4 user guide): a 16-byte header (magic ``ULog`` 0x01 0x12
  0x35, version 1, uint64 start timestamp [µs]), a flag-bits message ``B`` (8 compat and 8
  incompat flag bytes, three uint64 appended offsets), a format message ``F`` per topic
  (``name:type field;type field;...``), an info message ``I`` (``char[N] sys_name``), then per
  topic an add-logged message ``A`` (uint8 multi_id, uint16 msg_id, name) and its data messages
  ``D`` (uint16 msg_id, the packed fields, ``uint64_t timestamp`` first). Every message starts
  with uint16 msg_size (without the 3-byte header) and uint8 msg_type; little endian.
* ArduPilot DataFlash (``.bin``, *ArduPilot onboard logs*): messages of a 3-byte header 0xA3
  0x95 and the message type, the FMT message (type 128, length 89) first defining each type
  (uint8 type, uint8 length incl. header, char[4] name, char[16] format, char[64] columns),
  then the records packed little endian by their format characters.
"""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np

_ULOG_TYPES = {"uint64_t": "Q", "float": "f", "double": "d", "int32_t": "i", "uint8_t": "B"}


def _ulog_message(kind: str, payload: bytes) -> bytes:
    return struct.pack("<HB", len(payload), ord(kind)) + payload


def write_ulog(path: Path, topics: dict, *, start_us: int = 0, interleave: bool = True) -> Path:
    """Write a ULog file.

    Parameters
    ----------
    path : Path
    topics : dict
        ``name -> (fields, rows)``: ``fields`` a list of ``(c_type, name)`` after the implicit
        ``uint64_t timestamp``; ``rows`` a dict of equal-length arrays with ``timestamp`` [µs]
        and every field. A key ``(name, multi_id)`` writes that instance of the topic (a name
        alone: instance 0); the instances of a name share its fields.
    interleave : bool
        Write the data messages of all topics in time order (as a logger does).
    """
    out = bytearray(b"ULog\x01\x12\x35" + bytes([1]) + struct.pack("<Q", start_us))
    out += _ulog_message("B", bytes(16) + bytes(24))
    instances = {(k, 0) if isinstance(k, str) else k: v for k, v in topics.items()}
    formats = {name: fields for (name, _), (fields, _) in instances.items()}
    for name, fields in formats.items():
        text = ";".join(f"{t} {f}" for t, f in [("uint64_t", "timestamp"), *fields]) + ";"
        out += _ulog_message("F", f"{name}:{text}".encode())
    key = b"char[6] sys_name"
    out += _ulog_message("I", bytes([len(key)]) + key + b"hqcert")
    records = []
    for msg_id, ((name, multi_id), (fields, rows)) in enumerate(instances.items()):
        out += _ulog_message("A", struct.pack("<BH", multi_id, msg_id) + name.encode())
        layout = "<HQ" + "".join(_ULOG_TYPES[t] for t, _ in fields)
        for k, stamp in enumerate(rows["timestamp"]):
            values = [rows[f][k] for _, f in fields]
            records.append((int(stamp), msg_id, struct.pack(layout, msg_id, int(stamp), *values)))
    if interleave:
        records.sort(key=lambda r: (r[0], r[1]))
    for _, _, payload in records:
        out += _ulog_message("D", payload)
    path.write_bytes(bytes(out))
    return path


_DF_TYPES = {"Q": 8, "f": 4, "B": 1, "I": 4, "d": 8, "N": 16}
_DF_STRUCT = {"N": "16s"}
_FMTU = ("QBNN", ["TimeUS", "FmtType", "UnitIds", "MultIds"])


def write_dataflash(path: Path, messages: dict, *, instances: dict | None = None) -> Path:
    """Write a DataFlash ``.bin`` log.

    Parameters
    ----------
    path : Path
    messages : dict
        ``name -> (format, columns, rows)``: ``format`` the format characters (``Q`` uint64,
        ``f`` float, ``B`` uint8, ``I`` uint32, ``d`` double, ``N`` char[16]), ``columns`` the
        field names, ``rows`` a dict of equal-length arrays with every column; ``TimeUS`` [µs]
        orders them.
    instances : dict, optional
        ``name -> column``: the instance field of a message logged by several instances, marked
        ``#`` in an ``FMTU`` record (its unit string; ``-`` for the other columns).
    """
    messages = dict(messages)
    type_ids = {name: k for k, name in enumerate(messages, start=129)}
    if instances:
        fmtu_rows = {"TimeUS": [], "FmtType": [], "UnitIds": [], "MultIds": []}
        for name, column in instances.items():
            columns = messages[name][1]
            fmtu_rows["TimeUS"].append(0)
            fmtu_rows["FmtType"].append(type_ids[name])
            fmtu_rows["UnitIds"].append("".join("#" if c == column else "-" for c in columns))
            fmtu_rows["MultIds"].append("-" * len(columns))
        messages["FMTU"] = (*_FMTU, fmtu_rows)
        type_ids["FMTU"] = 129 + len(type_ids)
    out = bytearray()
    records = []
    for name, (fmt, columns, rows) in messages.items():
        type_id = type_ids[name]
        length = 3 + sum(_DF_TYPES[c] for c in fmt)
        out += struct.pack(
            "<BBBBB4s16s64s",
            0xA3,
            0x95,
            0x80,
            type_id,
            length,
            name.encode(),
            fmt.encode(),
            ",".join(columns).encode(),
        )
        n = len(rows[columns[0]])
        for k in range(n):
            values = [_df_value(f, rows[c][k]) for f, c in zip(fmt, columns, strict=True)]
            packing = "<BBB" + "".join(_DF_STRUCT.get(f, f) for f in fmt)
            body = struct.pack(packing, 0xA3, 0x95, type_id, *values)
            records.append((float(rows["TimeUS"][k]) if "TimeUS" in rows else k, type_id, body))
    records.sort(key=lambda r: (r[0], r[1]))
    for _, _, body in records:
        out += body
    path.write_bytes(bytes(out))
    return path


def _df_value(kind: str, value):
    if kind == "N":
        return str(value).encode()
    return int(value) if kind in "QBI" else float(value)


def microseconds(time_s) -> np.ndarray:
    """Times [s] as integer microseconds."""
    return np.round(np.asarray(time_s) * 1e6).astype(np.int64)


#: synthetic multirotor roll axis: p/δ = K ωn² e^(-τs) / (s² + 2ζωn s + ωn²) [deg/s per %]
ROLL_GAIN, ROLL_OMEGA_N, ROLL_ZETA, ROLL_DELAY_S = 2.0, 14.0, 0.55, 0.03
SWEEP_BAND_RAD_S = (0.5, 40.0)


def synthetic_roll_sweep_csv(path: Path, *, seed: int = 7, duration_s: float = 90.0) -> Path:
    """A SYNTHETIC roll-rate sweep record of a multirotor, written as CSV with units in the
    header (``time_s``, ``stick [%]``, ``p [deg/s]``) at 250 Hz, and a sidecar saying so.

    The noise a real record has: gyro vibration (a rotor harmonic at 37 Hz plus broadband
    noise), gusts (white noise through a 1.5 rad/s first-order filter, entering at the input so
    they pass through the roll dynamics) and low-frequency drift (gyro bias: a ramp and a
    0.03 Hz wander). The pilot's sweep runs over ``SWEEP_BAND_RAD_S``.
    """
    from scipy import signal

    from hqcert.ftm.signals import frequency_sweep

    rng = np.random.default_rng(seed)
    fine = np.arange(0.0, duration_s, 0.001)
    stick = frequency_sweep(fine, 10.0, *SWEEP_BAND_RAD_S, start_s=2.0, duration_s=duration_s - 4)
    gust_white = rng.standard_normal(fine.size) * 6.0
    gust = signal.lfilter(*signal.bilinear([1.5], [1.0, 1.5], fs=1000.0), gust_white)
    plant = ([ROLL_GAIN * ROLL_OMEGA_N**2], [1.0, 2 * ROLL_ZETA * ROLL_OMEGA_N, ROLL_OMEGA_N**2])
    delayed = np.interp(fine - ROLL_DELAY_S, fine, stick + gust, left=0.0)
    _, rate, _ = signal.lsim(plant, delayed, fine)
    drift = 1.5 + 0.04 * fine + 2.0 * np.sin(2 * np.pi * 0.03 * fine + 0.4)
    vibration = 4.0 * np.sin(2 * np.pi * 37.0 * fine) + 1.5 * rng.standard_normal(fine.size)
    logged = slice(None, None, 4)  # 250 Hz
    frame = {
        "time_s": fine[logged],
        "stick [%]": stick[logged] + 0.2 * rng.standard_normal(fine[logged].size),
        "p [deg/s]": (rate + drift + vibration)[logged],
    }
    header = ",".join(frame)
    rows = np.column_stack(list(frame.values()))
    path.write_text(header + "\n" + "\n".join(",".join(f"{v:.6f}" for v in r) for r in rows))
    Path(f"{path}.yaml").write_text(
        "origin: synthetic\ndescription: 'SYNTHETIC roll-rate sweep of a multirotor, not flight "
        "data: known roll dynamics with gyro vibration, gusts and drift, written by the hqcert "
        "tests'\n"
    )
    return path
