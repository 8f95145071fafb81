"""Flight-test data in: log readers (CSV, PX4 ULog, ArduPilot DataFlash), signal names with
units, resampling to one uniform grid, and frequency responses identified from flight logs."""

from hqcert.flightdata.identify import FlightIdentification, OutputIdentification, identify_flight
from hqcert.flightdata.readers import RawSignal, read_signals
from hqcert.flightdata.resample import FlightRecord, SignalRecord, load_record
from hqcert.flightdata.signals import SignalSpec, parse_signal

__all__ = [
    "FlightIdentification",
    "FlightRecord",
    "OutputIdentification",
    "RawSignal",
    "SignalRecord",
    "SignalSpec",
    "identify_flight",
    "load_record",
    "parse_signal",
    "read_signals",
]
