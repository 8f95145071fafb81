"""Dynamic derivatives by the single-point (hysteresis) method, and the hysteresis loops."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from hqcert.aerodata.estimates import DerivativeEstimate, derivative_estimate
from hqcert.aerodata.oscillation import OscillationData, rate_name
from hqcert.validation import probability

LOOP_BINS = 72


def _branch_value(data: OscillationData, coefficient: str, phase: float, half_width: float):
    """Local-quadratic value of the coefficient at the instant of oscillation phase ``phase``
    and the same fit's response to ``cos(θ − phase)`` (its gain on the out-of-phase part)."""
    w = data.run.omega_rad_s
    tc = (phase - (data.phase_rad[0] - w * data.t_s[0])) / w
    span = half_width * data.run.period_s
    near = (np.abs(data.t_s - tc) <= span) & data.usable[coefficient]
    if near.sum() < 5 or data.t_s[0] > tc - span or data.t_s[-1] < tc + span:
        return None
    tau = (data.t_s[near] - tc) / span
    weight = np.cos(0.5 * np.pi * tau)  # square root of Hann weights: little harmonic leakage
    design = np.column_stack([np.ones_like(tau), tau, tau * tau]) * weight[:, None]
    targets = (
        np.column_stack([data.signals[coefficient][near], np.cos(w * (data.t_s[near] - tc))])
        * weight[:, None]
    )
    coef, *_ = np.linalg.lstsq(design, targets, rcond=None)
    return float(coef[0, 0]), float(coef[0, 1])


def hysteresis_derivatives(
    data: OscillationData,
    coefficients: Sequence[str] = ("cl", "cm"),
    *,
    confidence: float = 0.95,
    half_width: float = 1.0 / 12.0,
) -> tuple[dict, dict]:
    """Single-point (hysteresis-thickness) rate derivatives (see the module text).

    Parameters
    ----------
    data : OscillationData
    coefficients : sequence of str
    confidence : float
    half_width : float
        Half-width of the local fit around each crossing, as a fraction of the period.

    Returns
    -------
    estimates : dict of str to DerivativeEstimate
        ``<c>_q_per_rad`` (pitch) or ``<c>_alphadot_per_rad`` (plunge).
    half_thickness : dict of str to tuple of float
        Per coefficient the half-thicknesses Δ of each cycle.
    """
    confidence = probability(confidence, "confidence")
    run = data.run
    scale = np.radians(run.alpha_amplitude_deg) * run.reduced_frequency
    estimates, thickness = {}, {}
    for c in coefficients:
        deltas = []
        for n in range(data.first_cycle, data.last_cycle + 1):
            up = _branch_value(data, c, 2.0 * np.pi * n, half_width)
            down = _branch_value(data, c, 2.0 * np.pi * n + np.pi, half_width)
            if up is not None and down is not None:
                # divide by the fit's gain on the out-of-phase part (1 − O((ω·span)⁴))
                deltas.append(0.5 * (up[0] - down[0]) / (0.5 * (up[1] + down[1])))
        name, note = rate_name(c, run.motion.kind)
        thickness[c] = tuple(deltas)
        method = "single-point hysteresis thickness at α0 (mean over cycles)"
        if len(deltas) < 2:
            value = deltas[0] / scale if deltas else None
            estimates[name] = DerivativeEstimate(
                name,
                value,
                None,
                None,
                None,
                confidence,
                None,
                "1/rad",
                method,
                note,
                reason=f"{len(deltas)} usable cycle(s): at least 2 are needed for an interval",
            )
            continue
        d = np.asarray(deltas)
        estimates[name] = derivative_estimate(
            name,
            d.mean() / scale,
            d.std(ddof=1) / np.sqrt(d.size) / scale,
            d.size - 1,
            confidence,
            method,
            note=note,
        )
    return estimates, thickness


def hysteresis_loops(
    data: OscillationData, coefficients: Sequence[str] = ("cl", "cm"), bins: int = LOOP_BINS
) -> dict:
    """Phase-averaged loops over the cycles used: ``{"alpha_deg": (...), c: (...)}``."""
    inside = data.in_cycles
    phase = np.mod(data.phase_rad[inside], 2.0 * np.pi)
    index = np.minimum((phase / (2.0 * np.pi) * bins).astype(int), bins - 1)
    alpha = np.degrees(data.delta_alpha_rad[inside]) + data.run.alpha0_deg
    count = np.bincount(index, minlength=bins)
    valid = count > 0
    loops = {
        "alpha_deg": tuple(
            float(v) for v in (np.bincount(index, alpha, bins)[valid] / count[valid])
        )
    }
    for c in coefficients:
        ok = data.usable[c][inside]
        total = np.bincount(index[ok], data.signals[c][inside][ok], bins)
        n = np.bincount(index[ok], minlength=bins)
        values = np.where(n > 0, total / np.maximum(n, 1), np.nan)[valid]
        loops[c] = tuple(float(v) for v in values)
    loops["alpha_deg"] = loops["alpha_deg"] + loops["alpha_deg"][:1]  # close the loop
    for c in coefficients:
        loops[c] = loops[c] + loops[c][:1]
    return loops
