"""Flight-test data in: log readers (CSV, PX4 ULog, ArduPilot DataFlash), signal names with
units, resampling to one uniform grid, frequency responses identified from flight logs, and
fidelity references from them (docs/flight-data.md). Names are imported on first use."""

from __future__ import annotations

import importlib

#: public name -> module defining it (imported on first access)
_PUBLIC = {
    "FlightIdentification": "hqcert.flightdata.identify",
    "OutputIdentification": "hqcert.flightdata.identify",
    "identify_flight": "hqcert.flightdata.identify",
    "RawSignal": "hqcert.flightdata.readers",
    "read_signals": "hqcert.flightdata.readers",
    "FlightRecord": "hqcert.flightdata.resample",
    "SignalRecord": "hqcert.flightdata.resample",
    "load_record": "hqcert.flightdata.resample",
    "SignalSpec": "hqcert.flightdata.signals",
    "parse_signal": "hqcert.flightdata.signals",
    "frequency_reference": "hqcert.flightdata.fidelity",
    "time_history_reference": "hqcert.flightdata.fidelity",
    "flight_reference": "hqcert.flightdata.fidelity",
}

__all__ = list(_PUBLIC)


def __getattr__(name: str):
    module = _PUBLIC.get(name)
    if module is None:
        raise AttributeError(f"module 'hqcert.flightdata' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *_PUBLIC})
