"""Forced-oscillation data: the coefficient histories of a pitch or plunge run cut to whole
cycles after the start transient, with reduced frequency and nondimensional rates."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from hqcert.aerodata.coefficients import coefficient_history
from hqcert.aerodata.loads import LoadHistory
from hqcert.aerodata.run import RunDescription, check_run_matches
from hqcert.aerodata.steady import (
    detect_spikes,
)
from hqcert.errors import InputError
from hqcert.validation import count


@dataclass(frozen=True)
class OscillationData:
    """A forced-oscillation run prepared for the derivative extraction.

    Attributes
    ----------
    source : str
    run : RunDescription
    t_s : numpy.ndarray
        Time of the usable record (after the analysis start) [s].
    delta_alpha_rad, q_hat, alpha_dot_hat : numpy.ndarray
        α − α0 [rad], q c/(2U∞), α̇ c/(2U∞).
    phase_rad : numpy.ndarray
        Oscillation phase θ (α − α0 ∝ sin θ).
    signals : dict of str to numpy.ndarray
        ``cl``, ``cd``, ``cm``.
    usable : dict of str to numpy.ndarray
        Per coefficient: not a spike.
    first_cycle, last_cycle : int
        Whole cycles used: θ in [2π first_cycle, 2π (last_cycle + 1)).
    n_spikes : int
    """

    source: str
    run: RunDescription
    t_s: np.ndarray
    delta_alpha_rad: np.ndarray
    q_hat: np.ndarray
    alpha_dot_hat: np.ndarray
    phase_rad: np.ndarray
    signals: dict
    usable: dict
    first_cycle: int
    last_cycle: int
    n_spikes: int

    @property
    def n_cycles(self) -> int:
        return self.last_cycle - self.first_cycle + 1

    @property
    def in_cycles(self) -> np.ndarray:
        """Samples inside the whole cycles used."""
        two_pi = 2.0 * np.pi
        return (self.phase_rad >= two_pi * self.first_cycle) & (
            self.phase_rad < two_pi * (self.last_cycle + 1)
        )

    @property
    def cycle_index(self) -> np.ndarray:
        return np.floor(self.phase_rad / (2.0 * np.pi)).astype(int)


def oscillation_data(
    history: LoadHistory,
    run: RunDescription,
    *,
    skip_cycles: int = 1,
    spike_threshold: float = 6.0,
    coefficients: Sequence[str] = ("cl", "cd", "cm"),
) -> OscillationData:
    """Prepare a pitch or plunge run (see the module text).

    Raises
    ------
    InputError
        A steady run, a record with fewer than ``skip_cycles + 2`` periods after the analysis
        start, or a frame motion that does not match the description.
    """
    skip_cycles = count(skip_cycles, "skip_cycles")
    if not run.is_oscillation:
        raise InputError(
            "dynamic derivatives need a pitch or plunge oscillation, the run is steady",
            file=history.source or None,
            field="motion.kind",
        )
    check_run_matches(history, run, min_periods=skip_cycles + 2.0)
    ch = coefficient_history(history, run)
    start = run.analysis_start_s if run.analysis_start_s is not None else ch.t_s[0]
    keep = ch.t_s >= start
    t = ch.t_s[keep]
    phase = run.phase_rad(t)
    first = int(np.ceil(phase[0] / (2.0 * np.pi) - 1e-9)) + skip_cycles
    last = int(np.floor(phase[-1] / (2.0 * np.pi) + 1e-9)) - 1
    if last - first + 1 < 2:
        raise InputError(
            f"fewer than 2 whole cycles after skipping {skip_cycles} "
            f"(record {t[0]:g}–{t[-1]:g} s, period {run.period_s:g} s)",
            file=history.source or None,
            field="motion.frequency_hz",
        )
    half_chord_time = run.chord_m / (2.0 * run.speed_m_s)
    signals = {c: np.asarray(ch[c])[keep] for c in coefficients}
    usable = {c: ~detect_spikes(v, spike_threshold) for c, v in signals.items()}
    spikes = np.zeros(t.size, dtype=bool)
    for mask in usable.values():
        spikes |= ~mask
    return OscillationData(
        source=history.source,
        run=run,
        t_s=t,
        delta_alpha_rad=ch.alpha_rad[keep] - np.radians(run.alpha0_deg),
        q_hat=ch.pitch_rate_rad_s[keep] * half_chord_time,
        alpha_dot_hat=ch.alpha_dot_rad_s[keep] * half_chord_time,
        phase_rad=phase,
        signals=signals,
        usable=usable,
        first_cycle=first,
        last_cycle=last,
        n_spikes=int(spikes.sum()),
    )


def rate_name(coefficient: str, motion: str) -> tuple[str, str | None]:
    """Name of the rate derivative an oscillation of kind ``motion`` measures, and a note."""
    if motion == "pitch":
        return f"{coefficient}_q_per_rad", "pitch oscillation: the q + α̇ sum (q̂ = α̇̂)"
    return f"{coefficient}_alphadot_per_rad", "plunge oscillation: q = 0"
