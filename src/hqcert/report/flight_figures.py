"""Figure of a frequency response identified from flight logs, as SVG text (drawn, not computed).

:func:`identified_svg`: gain and phase with their ±1σ random-error band, the coherence with its
threshold, the coherent band shaded, and the bandwidth points of the attitude response.
"""

from __future__ import annotations

import matplotlib
import numpy as np
from matplotlib.figure import Figure

from hqcert.flightdata.identify import OutputIdentification
from hqcert.report.decimate import decimate
from hqcert.report.figures import _RC, _svg, mark_bandwidth


def identified_svg(result: OutputIdentification, title: str) -> str:
    """Bode plot and coherence of one identified output (see module docstring); the axes are
    scaled to the coherent band, the frequencies outside it drawn in grey."""
    ident = result.identified
    w = ident.omega_rad_s
    band_rad_s = ident.coherent_band_rad_s
    inside = (
        np.zeros(w.size, bool)
        if band_rad_s is None
        else (w >= band_rad_s[0]) & (w <= band_rad_s[1])
    )
    error = np.where(inside, np.nan_to_num(ident.random_error, nan=0.0, posinf=0.0), np.nan)
    with matplotlib.rc_context(_RC):
        fig = Figure(figsize=(6.4, 5.8))
        ax_gain, ax_phase, ax_coh = fig.subplots(
            3, 1, sharex=True, gridspec_kw={"height_ratios": [3, 3, 1.4]}
        )
        for ax, values, band in (
            (ax_gain, ident.gain_db, 20 * np.log10(1 + error)),
            (ax_phase, ident.phase_deg, np.degrees(error)),
        ):
            ax.semilogx(
                *decimate(ax, w, values, log_x=True),
                color="0.75",
                lw=0.8,
                label="outside the coherent band",
            )
            w_in, values_in, low, high = decimate(
                ax, w, np.where(inside, values, np.nan), values - band, values + band, log_x=True
            )
            ax.semilogx(w_in, values_in, color="C0", label="identified")
            ax.fill_between(
                w_in,
                low,
                high,
                color="C0",
                alpha=0.25,
                lw=0,
                label="±1σ random error",
            )
            if np.any(inside):
                low, high = np.min(values[inside]), np.max(values[inside])
                margin = 0.1 * (high - low) + (3.0 if ax is ax_gain else 20.0)
                ax.set_ylim(low - margin, high + margin)
        ax_coh.semilogx(*decimate(ax_coh, w, ident.coherence, log_x=True), color="C0")
        ax_coh.axhline(ident.settings["coherence_min"], color="0.3", ls="--", lw=0.8)
        ax_coh.set_ylim(0.0, 1.05)
        if ident.coherent_band_rad_s is not None:
            for ax in (ax_gain, ax_phase, ax_coh):
                ax.axvspan(*ident.coherent_band_rad_s, color="C2", alpha=0.08, lw=0)
            ax_coh.annotate(
                "coherent band", (ident.coherent_band_rad_s[0], 0.05), fontsize=7, color="C2"
            )
        if result.bandwidth is not None:
            mark_bandwidth(ax_gain, ax_phase, result.bandwidth)
        ax_gain.set_ylabel(f"gain [dB, {result.unit}]")
        ax_phase.set_ylabel("phase [deg]")
        ax_coh.set_ylabel("coherence")
        ax_coh.set_xlabel("frequency [rad/s]")
        ax_gain.legend(fontsize=7, loc="lower left")
        ax_gain.set_title(title)
        return _svg(fig)
