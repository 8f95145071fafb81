"""Frequency-response fidelity references identified from flight logs.

A plan's ``frequency_response`` fidelity entry with a ``log`` section
(:class:`hqcert.assess.plan.FlightLogReference`) is compared with the model through the card of
:func:`hqcert.fidelity.cards.frequency_test` (Tischler cost J with coherence weighting, MUAD
envelopes); :func:`frequency_reference` identifies its reference response: from the axis's pilot
input [% of travel] to its attitude [rad], the rate integrated when the log gives the rate.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from hqcert.axes import AXES
from hqcert.errors import InputError
from hqcert.fidelity.cards import FrequencyReference
from hqcert.flightdata.identify import identify_flight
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
        if found != si_unit:
            raise InputError(
                f"{model_name} is in {si_unit}, but {specs[model_name]} is in {found}",
                file=paths[0],
                field=f"log.signals.{model_name}",
            )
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
