"""Fidelity references read from flight logs.

A plan's fidelity entry with a ``log`` section (:class:`hqcert.assess.plan.FlightLogReference`)
is judged by the same cards as reference files (:mod:`hqcert.fidelity.cards`):

* ``frequency_response``: :func:`frequency_reference` identifies the reference response, from the
  axis's pilot input [% of travel] to its attitude [rad] (the rate integrated when the log gives
  the rate), for the Tischler cost J with coherence weighting and the MUAD envelopes;
* ``time_history``: :func:`time_history_reference` reads the input and the compared signals on
  one uniform grid (no trim removed: the alignment removes it), time counted from the window
  start, for the CS-FSTD(H) bands.

:func:`flight_reference` picks the one the entry needs.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from hqcert.axes import AXES
from hqcert.errors import InputError
from hqcert.fidelity.cards import FrequencyReference, time_history_units
from hqcert.fidelity.reference_data import ReferenceData, SignalInfo
from hqcert.flightdata.identify import identify_flight
from hqcert.flightdata.resample import load_record
from hqcert.flightdata.signals import parse_signal


def frequency_reference(entry, plan_folder: Path) -> FrequencyReference:
    """The attitude response of ``entry.axis`` identified from ``entry``'s flight logs.

    Parameters
    ----------
    entry : hqcert.assess.plan.FidelityEntry
        A ``frequency_response`` entry with a ``log`` section.
    plan_folder : Path
        Folder the log paths are relative to.

    Returns
    -------
    FrequencyReference
        Identified gain, phase and coherence; ``origin`` records the logs, signals, coherent
        band, windows and the identification settings.

    Raises
    ------
    InputError
        Reader, resampling and identification errors; a signal whose unit is not of the model
        signal's kind (the pilot input in %, the attitude in an angle, the rate in an angle
        rate).
    """
    log = entry.log
    axis = AXES[entry.axis]
    pilot, attitude, rate = axis.pilot_input, axis.attitude, axis.rate
    integrate = attitude not in log.signals
    output_name = rate if integrate else attitude
    wanted = {pilot: "%", output_name: "rad/s" if integrate else "rad"}
    specs = {m: parse_signal(log.signals[m], f"log.signals.{m}") for m in wanted}
    paths = [plan_folder / entry.reference, *(plan_folder / r for r in log.records)]
    result = identify_flight(
        paths,
        specs[pilot],
        [specs[output_name]],
        window_s=log.window_s,
        band_rad_s=log.band_rad_s,
        window_lengths_s=log.window_lengths_s,
        integrate=integrate,
        trim=log.trim,
    )
    for model_name, si_unit in wanted.items():
        found = result.records[0].info[specs[model_name].name].si_unit
        _check_kind(paths[0], model_name, specs[model_name], found, si_unit)
    ident = result.outputs[0].identified
    gain_db, phase_deg = ident.gain_db, ident.phase_deg
    if integrate:  # the attitude response: 1 / (j omega) times the rate response
        gain_db = gain_db - 20.0 * np.log10(ident.omega_rad_s)
        phase_deg = phase_deg - 90.0
    origin = {
        "identified_from": [r.to_dict() for r in result.records],
        "input": str(specs[pilot]),
        "output": str(specs[output_name]),
        "integrated": integrate,
        "coherent_band_rad_s": ident.coherent_band_rad_s,
        "window_lengths_s": list(ident.window_lengths_s),
        "n_averages": list(ident.n_averages),
        "settings": dict(ident.settings),
    }
    name = ", ".join(p.name for p in paths)
    return FrequencyReference(ident.omega_rad_s, gain_db, phase_deg, ident.coherence, name, origin)


def time_history_reference(entry, plan_folder: Path) -> ReferenceData:
    """The input and compared signals of a ``time_history`` entry, read from its log.

    Parameters
    ----------
    entry : hqcert.assess.plan.FidelityEntry
        A ``time_history`` entry with a ``log`` section.
    plan_folder : Path
        Folder the log path is relative to.

    Returns
    -------
    ReferenceData
        The signals on the log's uniform grid (:func:`hqcert.flightdata.load_record`, no trim
        removed), keyed by model signal name, time from the start of ``log.window_s`` (or of the
        span all signals cover), with the model units of the card.

    Raises
    ------
    InputError
        Reader and resampling errors; a signal whose unit is not of the model signal's kind.
    """
    path = plan_folder / entry.reference
    units = time_history_units(entry)
    specs = {m: parse_signal(entry.log.signals[m], f"log.signals.{m}") for m in units}
    record = load_record(path, list(specs.values()), window_s=entry.log.window_s, trim="none")
    signals, info = {}, {}
    for model_name, spec in specs.items():
        found = record.info[spec.name]
        _check_kind(path, model_name, spec, found.si_unit, units[model_name])
        signals[model_name] = record.signals[spec.name]
        info[model_name] = SignalInfo(
            model_name, spec.name, found.unit, found.si_unit, "signal map", units[model_name]
        )
    return ReferenceData(
        file=str(path),
        sidecar=None,
        time_s=record.time_s - record.time_s[0],
        signals=signals,
        info=info,
        time_offset_s=-float(record.time_s[0]),
        notes=f"read from the log by hqcert.flightdata: {record.to_dict()['resampling']}",
    )


def flight_reference(entry, plan_folder: Path) -> FrequencyReference | ReferenceData:
    """The reference of a fidelity entry with a ``log`` section, by the entry's kind."""
    if entry.kind == "time_history":
        return time_history_reference(entry, plan_folder)
    return frequency_reference(entry, plan_folder)


def _check_kind(path: Path, model_name: str, spec, found: str, wanted: str) -> None:
    """InputError when a log signal's SI unit is not the model signal's."""
    if found != wanted:
        raise InputError(
            f"{model_name} is in {wanted}, but {spec} is in {found}",
            file=path,
            field=f"log.signals.{model_name}",
        )
