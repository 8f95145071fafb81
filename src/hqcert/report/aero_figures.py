"""Figures of the aerodynamic-data stage as inline SVG text, drawn from result objects only.

- :func:`coefficient_svg`: a coefficient versus α (or β) with the points' confidence
  intervals, the fit over the linear range with its confidence band, the linear range and
  the stall;
- :func:`hysteresis_svg`: phase-averaged load loops of forced oscillations;
- :func:`frequency_study_svg`: dynamic derivatives versus reduced frequency with their
  intervals and the fitted first-order lag model;
- :func:`throttle_corrections_svg`: per-rotor throttle corrections with their intervals
  against the collective tolerance.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import matplotlib
import numpy as np
from matplotlib.figure import Figure
from scipy import stats

from hqcert.aerodata.dynamic import DynamicResult
from hqcert.aerodata.frequency_study import FrequencyStudy
from hqcert.aerodata.interference import InterferenceResult
from hqcert.aerodata.static import StaticDerivatives
from hqcert.report.figures import _RC, _svg

_LABELS = {"cl": "CL", "cd": "CD", "cm": "Cm", "cy": "CY", "croll": "Croll", "cn": "Cn"}


def coefficient_svg(result: StaticDerivatives, coefficients: Sequence[str] | None = None) -> str:
    """Coefficients of a sweep with confidence intervals, linear-range fit band and stall."""
    names = list(coefficients or result.coefficients)
    with matplotlib.rc_context(_RC):
        fig = Figure(figsize=(6.4, 2.3 * len(names)))
        axes = np.atleast_1d(fig.subplots(len(names), 1, sharex=True))
        angle = np.asarray(result.angle_deg)
        for ax, c in zip(axes, names, strict=True):
            y = np.asarray(result.table[c])
            se = np.asarray(result.table_std[c])
            half = stats.norm.ppf(0.5 + 0.5 * result.confidence) * se
            ax.errorbar(
                angle,
                y,
                yerr=half,
                fmt="o",
                ms=3,
                color="C0",
                capsize=2,
                label=f"window mean ± {result.confidence:.0%} CI",
            )
            band = result.fit_band.get(c)
            if band:
                ax.fill_between(
                    band["angle_deg"],
                    band["ci_low"],
                    band["ci_high"],
                    color="C1",
                    alpha=0.3,
                    lw=0,
                    label="fit over the linear range (CI band)",
                )
                ax.plot(band["angle_deg"], band["value"], color="C1", lw=1.2)
            lo, hi = result.linear_range_deg
            ax.axvspan(lo, hi, color="0.85", alpha=0.4, lw=0)
            derivative = result.derivatives.get(f"{c}_{result.variable}_per_rad")
            if derivative is not None:
                ax.set_title(
                    f"{_LABELS.get(c, c)}: d/d{result.variable} = {derivative.value_per_rad:.4g} "
                    f"[{derivative.ci_low_per_rad:.4g}, {derivative.ci_high_per_rad:.4g}] /rad "
                    f"at {derivative.at_deg:g} deg",
                    fontsize=8,
                )
            if c == names[0]:
                for stall in (result.stall, result.stall_negative):
                    if stall.detected:
                        ax.axvline(stall.angle_deg, color="C3", ls="--", lw=0.8)
                        ax.annotate(
                            f"stall {stall.angle_deg:g}°",
                            (stall.angle_deg, y.min()),
                            color="C3",
                            fontsize=7,
                            rotation=90,
                            va="bottom",
                            ha="right",
                        )
                ax.legend(fontsize=7, loc="best")
            ax.set_ylabel(_LABELS.get(c, c))
        symbol = "α" if result.variable == "alpha" else "β"
        axes[-1].set_xlabel(f"{symbol} [deg]  (shaded: linear range {lo:g}…{hi:g} deg)")
        if result.component:
            fig.suptitle(result.component, fontsize=9)
        return _svg(fig)


def hysteresis_svg(
    results: DynamicResult | Sequence[DynamicResult], coefficients: Sequence[str] = ("cl", "cm")
) -> str:
    """Phase-averaged hysteresis loops (coefficient versus α) of one or more runs."""
    runs = [results] if isinstance(results, DynamicResult) else list(results)
    with matplotlib.rc_context(_RC):
        fig = Figure(figsize=(6.4, 2.6 * len(coefficients)))
        axes = np.atleast_1d(fig.subplots(len(coefficients), 1, sharex=True))
        for i, r in enumerate(runs):
            label = f"k = {r.reduced_frequency:.3f}, α_A = {r.amplitude_deg:g}°"
            for ax, c in zip(axes, coefficients, strict=True):
                if c in r.loops:
                    ax.plot(
                        r.loops["alpha_deg"], r.loops[c], color=f"C{i % 10}", lw=1.1, label=label
                    )
        for ax, c in zip(axes, coefficients, strict=True):
            ax.axvline(runs[0].alpha0_deg, color="0.4", ls=":", lw=0.8)
            ax.set_ylabel(_LABELS.get(c, c))
        axes[0].legend(fontsize=7, loc="best")
        axes[-1].set_xlabel("α [deg]  (dotted: α0, where the single-point method reads Δ)")
        fig.suptitle("hysteresis loops (phase-averaged over the cycles used)", fontsize=9)
        return _svg(fig)


def frequency_study_svg(
    study: FrequencyStudy,
    reference: Mapping[str, tuple[Sequence[float], Sequence[float]]] | None = None,
) -> str:
    """Equivalent derivatives versus reduced frequency with intervals and the lag-model fit.

    ``reference`` optionally maps a derivative name to (k, values) curves to overlay (e.g. a
    known closed form).
    """
    names = sorted({s.name for s in study.derivatives.values()})
    with matplotlib.rc_context(_RC):
        fig = Figure(figsize=(6.4, 2.2 * len(names)))
        axes = np.atleast_1d(fig.subplots(len(names), 1, sharex=True))
        for ax, name in zip(axes, names, strict=True):
            for j, method in enumerate(("regression", "hysteresis")):
                s = study.derivatives.get(f"{method}:{name}")
                if s is None:
                    continue
                k = np.array([p.reduced_frequency for p in s.points])
                v = np.array([p.value for p in s.points])
                err = np.array(
                    [
                        [p.value - p.ci_low for p in s.points],
                        [p.ci_high - p.value for p in s.points],
                    ]
                )
                offset = 0.004 * j * (k.max() if k.size else 1.0)
                ax.errorbar(
                    k + offset,
                    v,
                    yerr=err,
                    fmt="os"[j],
                    ms=3.5,
                    capsize=2,
                    color=f"C{j}",
                    label=method,
                )
            coefficient = name.split("_")[0]
            fit = study.lag_fits.get(coefficient)
            if fit is not None and fit.curve_k:
                curve = fit.curve_alpha if name.endswith("_alpha_per_rad") else fit.curve_rate
                if name.endswith(("_alpha_per_rad", "_q_per_rad")):
                    ax.plot(
                        fit.curve_k,
                        curve,
                        color="C2",
                        lw=1.0,
                        label=f"first-order lag fit (τ̂ = {fit.tau.value:.3g})",
                    )
            if reference and name in reference:
                ax.plot(*reference[name], color="0.2", ls="--", lw=0.9, label="reference")
            ax.set_ylabel(f"{name} [1/rad]", fontsize=7)
            ax.legend(fontsize=6, loc="best")
        axes[-1].set_xlabel("reduced frequency k = ωc/(2U∞)")
        fig.suptitle(
            f"frequency study at α0 = {study.alpha0_deg:g} deg: "
            f"{study.verdict.split(':')[0].lower()}",
            fontsize=9,
        )
        return _svg(fig)


def throttle_corrections_svg(results: InterferenceResult | Sequence[InterferenceResult]) -> str:
    """Per-rotor throttle corrections (bars, with intervals) and the ±tolerance lines."""
    runs = [results] if isinstance(results, InterferenceResult) else list(results)
    with matplotlib.rc_context(_RC):
        fig = Figure(figsize=(6.4, 2.8))
        ax = fig.subplots()
        width = 0.8 / len(runs)
        for j, r in enumerate(runs):
            x = np.arange(len(r.corrections)) + (j - 0.5 * (len(runs) - 1)) * width
            value = np.array([c.throttle_correction_pct for c in r.corrections])
            err = np.array(
                [
                    [c.throttle_correction_pct - c.ci_low_pct for c in r.corrections],
                    [c.ci_high_pct - c.throttle_correction_pct for c in r.corrections],
                ]
            )
            colors = [
                "C2" if c.verdict == "within" else "C3" if c.verdict == "outside" else "C1"
                for c in r.corrections
            ]
            ax.bar(
                x,
                value,
                width=width * 0.9,
                color=colors,
                yerr=err,
                capsize=2,
                label=f"α = {r.alpha_deg:g}°, U = {r.speed_m_s:g} m/s",
            )
        tolerance = runs[0].tolerance_pct
        for level in (tolerance, -tolerance):
            ax.axhline(level, color="0.3", ls="--", lw=0.8)
        ax.set_xticks(
            range(len(runs[0].corrections)), [c.rotor for c in runs[0].corrections], fontsize=7
        )
        ax.set_ylabel("throttle correction [%]")
        ax.legend(fontsize=7, loc="best")
        ax.set_title(
            f"re-trim for interference (±{tolerance:g} % collective tolerance)", fontsize=9
        )
        return _svg(fig)
