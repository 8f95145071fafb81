"""Dynamic (rate) derivatives of one set of forced-oscillation runs, by both methods.

The methods are in :mod:`~hqcert.aerodata.hysteresis` and :mod:`~hqcert.aerodata.regression`,
the frequency and amplitude study in :mod:`~hqcert.aerodata.frequency_study`.

Reduced frequency ``k = ω c / (2 U∞)``; rates are nondimensional, ``q̂ = q c/(2U∞)``,
``α̇̂ = α̇ c/(2U∞)``. The first ``skip_cycles`` cycles after the analysis start are discarded
(start transient) and whole cycles are used.

**Single-point (hysteresis) method** of *Aerodynamic Model Development and Fidelity Assessment
for eVTOL Predicted Handling Qualities* (Politecnico di Milano). With ``α = α0 + α_A sin ωt`` and
``C = … + C_q q̂``, the upstroke and downstroke branches at ``α = α0`` differ by
``2 C_q α_A k``; with Δ the half-thickness (each branch's distance from the mean),
``C_q = Δ / (α_A k)`` [α_A in rad]. Per cycle, each branch value is the intercept of a local
quadratic in time fitted over ``±half_width`` of a period around the crossing, with Hann
weights against the leakage of rotor harmonics (this averages noise and harmonics); the
half-thickness is divided by the same fit's gain on ``cos ω(t − t_c)``, which makes it exact
for a sinusoidal load; the derivative
is the mean over cycles, its interval Student-t over the cycle-to-cycle scatter
(``n_cycles − 1`` degrees of freedom). For a pitch oscillation this measures ``C_q + C_α̇``;
for a plunge (q = 0) it measures ``C_α̇``.

**Regression** over the whole cycles: ordinary least squares of
``C = C_0 + C_α (α − α0) + C_q q̂ [+ C_α̇ α̇̂]`` with one intercept per run. Pitch runs alone
give the sum ``C_q + C_α̇`` (q̂ ≡ α̇̂); a plunge run at the same α0 and k separates the two.
The residuals are autocorrelated (solver noise, rotor harmonics), so the covariance is
heteroskedasticity-and-autocorrelation consistent: Newey–West with the Bartlett kernel and
a bandwidth of at least ten residual correlation times, per run (``covariance="hac"``,
Student-t on n − p degrees of freedom), or clustered by cycle (``covariance="cycles"``,
Student-t on n_cycles − 1).

**Frequency and amplitude study**: for every derivative, a χ² test of homogeneity of the
estimates across reduced frequencies (at each amplitude) and across amplitudes (at each
frequency), at a family-wise level (Bonferroni over the derivatives and methods tested).
When a dependence is significant the verdict says so and gives no single value. With three or
more frequencies a first-order lag model is fitted to the in-phase and out-of-phase derivatives
together, ``C_α,eq(k) = A/(1 + k²τ̂²)``, ``C_q,eq(k) = B − A τ̂/(1 + k²τ̂²)`` (weighted
nonlinear least squares, covariance scaled by the Birge ratio): A is the quasi-steady static
slope, B the rate derivative without the lag, τ̂ the lag in half-chord travel times.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from hqcert.aerodata.hysteresis import hysteresis_derivatives, hysteresis_loops
from hqcert.aerodata.loads import LoadHistory
from hqcert.aerodata.oscillation import OscillationData, oscillation_data
from hqcert.aerodata.regression import regression_derivatives
from hqcert.aerodata.run import RunDescription
from hqcert.errors import AnalysisError
from hqcert.validation import count, probability


@dataclass(frozen=True)
class DynamicResult:
    """Dynamic derivatives of one oscillation run (or one pitch + plunge group).

    Attributes
    ----------
    sources : tuple of str
    motion : str
        ``pitch``, ``plunge`` or ``pitch+plunge``.
    alpha0_deg, amplitude_deg, frequency_hz, reduced_frequency : float
    speed_m_s, chord_m : float
    n_cycles : int
    n_spikes : int
    hysteresis : dict of str to DerivativeEstimate
        Single-point method (empty for a pitch + plunge group).
    regression : dict of str to DerivativeEstimate
    diagnostics : dict of str to RegressionDiagnostics
    half_thickness : dict of str to tuple of float
        Per-cycle hysteresis half-thickness.
    loops : dict
        Phase-averaged hysteresis loops (``alpha_deg`` and each coefficient).
    confidence : float
    """

    sources: tuple[str, ...]
    motion: str
    alpha0_deg: float
    amplitude_deg: float
    frequency_hz: float
    reduced_frequency: float
    speed_m_s: float
    chord_m: float
    n_cycles: int
    n_spikes: int
    hysteresis: dict
    regression: dict
    diagnostics: dict
    half_thickness: dict
    loops: dict
    confidence: float

    def to_dict(self) -> dict:
        return {
            "sources": list(self.sources),
            "motion": self.motion,
            "alpha0_deg": self.alpha0_deg,
            "amplitude_deg": self.amplitude_deg,
            "frequency_hz": self.frequency_hz,
            "reduced_frequency": self.reduced_frequency,
            "speed_m_s": self.speed_m_s,
            "chord_m": self.chord_m,
            "n_cycles": self.n_cycles,
            "n_spikes": self.n_spikes,
            "confidence": self.confidence,
            "hysteresis": {k: v.to_dict() for k, v in self.hysteresis.items()},
            "regression": {k: v.to_dict() for k, v in self.regression.items()},
            "diagnostics": {k: v.to_dict() for k, v in self.diagnostics.items()},
            "half_thickness": {k: list(v) for k, v in self.half_thickness.items()},
            "loops": {k: list(v) for k, v in self.loops.items()},
        }


def dynamic_derivatives(
    history: LoadHistory | OscillationData,
    run: RunDescription | None = None,
    *,
    coefficients: Sequence[str] = ("cl", "cm"),
    confidence: float = 0.95,
    skip_cycles: int = 1,
    covariance: str = "hac",
    half_width: float = 1.0 / 12.0,
) -> DynamicResult:
    """Both methods on one pitch or plunge run.

    Parameters
    ----------
    history : LoadHistory or OscillationData
    run : RunDescription
        Needed with a LoadHistory.
    coefficients : sequence of str
    confidence : float
    skip_cycles : int
    covariance : {"hac", "cycles"}
    half_width : float
        Local-fit half-width of the hysteresis method (fraction of a period).

    Returns
    -------
    DynamicResult
    """
    confidence = probability(confidence, "confidence")
    skip_cycles = count(skip_cycles, "skip_cycles")
    data = (
        history
        if isinstance(history, OscillationData)
        else oscillation_data(history, run, skip_cycles=skip_cycles)
    )
    hysteresis, thickness = hysteresis_derivatives(
        data, coefficients, confidence=confidence, half_width=half_width
    )
    regression, diagnostics = regression_derivatives(
        [data], coefficients, confidence=confidence, covariance=covariance
    )
    r = data.run
    return DynamicResult(
        sources=(data.source,),
        motion=r.motion.kind,
        alpha0_deg=r.alpha0_deg,
        amplitude_deg=r.alpha_amplitude_deg,
        frequency_hz=r.motion.frequency_hz,
        reduced_frequency=r.reduced_frequency,
        speed_m_s=r.speed_m_s,
        chord_m=r.chord_m,
        n_cycles=data.n_cycles,
        n_spikes=data.n_spikes,
        hysteresis=hysteresis,
        regression=regression,
        diagnostics=diagnostics,
        half_thickness=thickness,
        loops=hysteresis_loops(data, coefficients),
        confidence=confidence,
    )


def separated_derivatives(
    cases: Sequence[OscillationData],
    *,
    coefficients: Sequence[str] = ("cl", "cm"),
    confidence: float = 0.95,
    covariance: str = "hac",
) -> DynamicResult:
    """q and α̇ derivatives from pitch and plunge runs at one α0 and reduced frequency."""
    confidence = probability(confidence, "confidence")
    kinds = {c.run.motion.kind for c in cases}
    if kinds != {"pitch", "plunge"}:
        raise AnalysisError("separating q and α̇ needs at least one pitch and one plunge run")
    regression, diagnostics = regression_derivatives(
        cases, coefficients, confidence=confidence, covariance=covariance
    )
    pitch = next(c for c in cases if c.run.motion.kind == "pitch")
    r = pitch.run
    return DynamicResult(
        sources=tuple(c.source for c in cases),
        motion="pitch+plunge",
        alpha0_deg=r.alpha0_deg,
        amplitude_deg=r.alpha_amplitude_deg,
        frequency_hz=r.motion.frequency_hz,
        reduced_frequency=r.reduced_frequency,
        speed_m_s=r.speed_m_s,
        chord_m=r.chord_m,
        n_cycles=sum(c.n_cycles for c in cases),
        n_spikes=sum(c.n_spikes for c in cases),
        hysteresis={},
        regression=regression,
        diagnostics=diagnostics,
        half_thickness={},
        loops=hysteresis_loops(pitch, coefficients),
        confidence=confidence,
    )
