"""Frequency responses, bandwidth and phase delay identified from flight logs.

The response from one input signal to one or more output signals is identified by
:func:`hqcert.metrics.identification.identify` (composite of several window lengths, coherence,
random error, coherent band) over the records of one or more logs: the segments of all records
are averaged together for each window length. The attitude response's ADS-33E bandwidth, ω180
and τp come from :func:`hqcert.metrics.bandwidth.bandwidth` over the coherent band, flagged when
ω180 or 2ω180 lie outside it (:func:`hqcert.metrics.identification.bandwidth_of_identified`).

Default analysis band: from the frequency with four periods in the shortest record (the longest
default window holds two periods and fits twice) to a fifth of the grid's Nyquist frequency.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from hqcert.errors import InputError
from hqcert.flightdata.resample import FlightRecord, load_record
from hqcert.flightdata.signals import SignalSpec, parse_signal
from hqcert.metrics.bandwidth import BandwidthResult
from hqcert.metrics.identification import (
    COHERENCE_MIN,
    IdentifiedResponse,
    bandwidth_of_identified,
    identify,
)

#: default analysis band: four periods of the lowest frequency in the shortest record ...
RECORD_PERIODS = 4.0
#: ... up to this fraction of the grid's Nyquist frequency
NYQUIST_FRACTION = 0.2


@dataclass(frozen=True, eq=False)
class OutputIdentification:
    """The identified response to one output signal, with its bandwidth and flags.

    Attributes
    ----------
    output : str
        Output signal name.
    unit : str
        SI unit of the response: output SI unit per input SI unit.
    identified : IdentifiedResponse
        The frequency response (gain, phase, coherence, random error, coherent band).
    bandwidth : BandwidthResult or None
        ADS-33E bandwidth of the attitude response; None when there is no coherent band.
    flags : tuple of str
        Why the bandwidth is not fully supported by the data (empty when it is).
    """

    output: str
    unit: str
    identified: IdentifiedResponse
    bandwidth: BandwidthResult | None
    flags: tuple[str, ...]

    def to_dict(self) -> dict:
        """JSON keys of ``hqcert identify --json`` for one output."""
        ident = self.identified.to_dict()
        return {
            "output": self.output,
            "unit": self.unit,
            "frequency_rad_s": ident["omega_rad_s"],
            "gain_db": ident["gain_db"],
            "phase_deg": ident["phase_deg"],
            "coherence": ident["coherence"],
            "random_error": ident["random_error"],
            "coherent_band_rad_s": ident["coherent_band_rad_s"],
            "coherent_band_reason": ident["coherent_band_reason"],
            "bandwidth": None if self.bandwidth is None else self.bandwidth.to_dict(),
            "flags": list(self.flags),
            "window_lengths_s": ident["window_lengths_s"],
            "n_averages": ident["n_averages"],
            "settings": ident["settings"],
        }


@dataclass(frozen=True, eq=False)
class FlightIdentification:
    """Frequency responses from one input to one or more outputs, identified from logs.

    Attributes
    ----------
    input : str
        Input signal name.
    outputs : tuple of OutputIdentification
        One per output signal, in the order requested.
    records : tuple of FlightRecord
        The resampled records, one per log.
    response_type : {"rate", "acah"}
        Bandwidth rule applied.
    integrate : bool
        Whether the outputs are rates integrated to attitudes for the bandwidth.
    """

    input: str
    outputs: tuple[OutputIdentification, ...]
    records: tuple[FlightRecord, ...]
    response_type: str
    integrate: bool

    def output(self, name: str) -> OutputIdentification:
        """The result of output ``name``."""
        for item in self.outputs:
            if item.output == name:
                return item
        raise InputError(f"no output {name!r}; outputs: {[o.output for o in self.outputs]}")

    def to_dict(self) -> dict:
        """JSON-able dict: with one output its keys at the top level, else a list ``outputs``."""
        head = {
            "input": self.input,
            "response_type": self.response_type,
            "integrate": self.integrate,
            "records": [r.to_dict() for r in self.records],
        }
        if len(self.outputs) == 1:
            return head | self.outputs[0].to_dict()
        return head | {"outputs": [o.to_dict() for o in self.outputs]}


def identify_flight(
    logs,
    input_signal,
    output_signals,
    *,
    window_s=None,
    band_rad_s=None,
    window_lengths_s=None,
    integrate: bool = False,
    response_type: str = "rate",
    coherence_min: float = COHERENCE_MIN,
    n_omega: int = 200,
    sample_interval_s: float | None = None,
    trim: str | float = "mean",
    phase_delay_method: str = "two_point",
) -> FlightIdentification:
    """Identify the frequency response of flight logs and its bandwidth (see module docstring).

    Parameters
    ----------
    logs : path-like or sequence of path-like
        One or more logs (``.csv``, ``.ulg``, ``.bin``); each is one record.
    input_signal : str or SignalSpec
        Input signal, ``name`` or ``name:unit``.
    output_signals : str, SignalSpec or sequence of them
        Output signals; several give a single-input multi-output result.
    window_s : tuple of float, optional
        Time window ``(start, end)`` [s] on each log's clock.
    band_rad_s : tuple of float, optional
        Analysis band [rad/s]; default from the shortest record and the grid (module docstring).
    window_lengths_s : sequence of float, optional
        Window lengths [s] of the identification; default its five lengths.
    integrate : bool
        Outputs are rates: integrate them (×1/s) to attitudes for the bandwidth.
    response_type : {"rate", "acah"}
        Bandwidth rule.
    coherence_min : float
        Coherence threshold of the coherent band [-].
    n_omega : int
        Number of analysis frequencies.
    sample_interval_s : float, optional
        Grid step [s]; default the slowest signal's median step (over all logs).
    trim : "mean", "none" or float
        Trim removal (:func:`hqcert.flightdata.resample.load_record`).
    phase_delay_method : {"two_point", "fit"}
        τp method of :func:`hqcert.metrics.bandwidth.bandwidth`.

    Returns
    -------
    FlightIdentification

    Raises
    ------
    InputError
        Reader, resampling and identification errors (naming the log, the signal or the option).
    """
    paths = [Path(logs)] if isinstance(logs, str | Path) else [Path(p) for p in logs]
    if not paths:
        raise InputError("no log given")
    u_spec = _spec(input_signal, "input")
    y_specs = [
        _spec(s, "output")
        for s in (
            [output_signals] if isinstance(output_signals, str | SignalSpec) else output_signals
        )
    ]
    if not y_specs:
        raise InputError("no output signal given", field="output")
    specs = [u_spec, *y_specs]
    if sample_interval_s is None and len(paths) > 1:
        probes = [load_record(p, specs, window_s=window_s, trim="none") for p in paths]
        sample_interval_s = max(r.sample_interval_s for r in probes)
    records = [
        load_record(p, specs, window_s=window_s, sample_interval_s=sample_interval_s, trim=trim)
        for p in paths
    ]
    dt = records[0].sample_interval_s
    if band_rad_s is None:
        shortest_s = min(r.time_s.size for r in records) * dt
        band = (2.0 * math.pi * RECORD_PERIODS / shortest_s, NYQUIST_FRACTION * math.pi / dt)
    else:
        band = tuple(float(v) for v in band_rad_s)
        if len(band) != 2:
            raise InputError(f"band must be LO HI [rad/s], got {band_rad_s!r}", field="band")
    t = [r.time_s - r.time_s[0] for r in records]
    u = [r.signals[u_spec.name] for r in records]
    outputs = []
    for spec in y_specs:
        ident = identify(
            t,
            u,
            [r.signals[spec.name] for r in records],
            omega_min_rad_s=band[0],
            omega_max_rad_s=band[1],
            window_lengths_s=window_lengths_s,
            n_omega=n_omega,
            coherence_min=coherence_min,
        )
        metric, flags = bandwidth_of_identified(
            ident,
            response_type=response_type,
            integrate=integrate,
            phase_delay_method=phase_delay_method,
        )
        unit = f"{records[0].info[spec.name].si_unit} per {records[0].info[u_spec.name].si_unit}"
        outputs.append(OutputIdentification(spec.name, unit, ident, metric, flags))
    return FlightIdentification(
        u_spec.name, tuple(outputs), tuple(records), response_type, bool(integrate)
    )


def _spec(value, field: str) -> SignalSpec:
    return value if isinstance(value, SignalSpec) else parse_signal(value, field)
