"""How dynamic derivatives depend on reduced frequency and amplitude: homogeneity tests and the
first-order lag model."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import asdict, dataclass

import numpy as np
from scipy import optimize, stats

from hqcert.aerodata.dynamic import DynamicResult
from hqcert.aerodata.estimates import DerivativeEstimate, derivative_estimate
from hqcert.errors import AnalysisError
from hqcert.validation import probability


@dataclass(frozen=True)
class StudyPoint:
    """One run's estimate in a frequency/amplitude study."""

    source: str
    reduced_frequency: float
    amplitude_deg: float
    frequency_hz: float
    value: float
    std: float
    ci_low: float
    ci_high: float

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class DerivativeStudy:
    """How one derivative (by one method) varies across the runs.

    Attributes
    ----------
    name, method : str
    points : tuple of StudyPoint
    frequency_dependent, amplitude_dependent : bool or None
        None when the runs cannot test it (fewer than two frequencies at a common amplitude,
        or two amplitudes at a common frequency).
    p_value_frequency, p_value_amplitude : float or None
        χ² homogeneity p-values.
    recommended : DerivativeEstimate or None
        Weighted mean, only when no dependence is significant.
    verdict : str
    """

    name: str
    method: str
    points: tuple[StudyPoint, ...]
    frequency_dependent: bool | None
    amplitude_dependent: bool | None
    p_value_frequency: float | None
    p_value_amplitude: float | None
    recommended: DerivativeEstimate | None
    verdict: str

    def to_dict(self) -> dict:
        return {
            "name": self.name,
            "method": self.method,
            "points": [p.to_dict() for p in self.points],
            "frequency_dependent": self.frequency_dependent,
            "amplitude_dependent": self.amplitude_dependent,
            "p_value_frequency": self.p_value_frequency,
            "p_value_amplitude": self.p_value_amplitude,
            "recommended": None if self.recommended is None else self.recommended.to_dict(),
            "verdict": self.verdict,
        }


@dataclass(frozen=True)
class LagFit:
    """First-order lag model fitted across reduced frequencies for one coefficient.

    Attributes
    ----------
    coefficient : str
    static_slope : DerivativeEstimate
        A, the quasi-steady ``C_α`` [1/rad].
    rate_derivative : DerivativeEstimate
        B, the q (+ α̇) derivative without the lag [1/rad].
    tau : DerivativeEstimate
        τ̂, the lag in half-chord travel times c/(2U∞) [-].
    time_constant_s : float
        τ̂ c / (2 U∞) [s].
    low_frequency_rate_derivative : float
        B − A τ̂, the k → 0 limit of the equivalent rate derivative [1/rad].
    chi2, dof, p_value : float
        Goodness of fit.
    curve_k, curve_alpha, curve_rate : tuple of float
        The fitted equivalent derivatives on a grid of reduced frequencies, for plots.
    """

    coefficient: str
    static_slope: DerivativeEstimate
    rate_derivative: DerivativeEstimate
    tau: DerivativeEstimate
    time_constant_s: float
    low_frequency_rate_derivative: float
    chi2: float
    dof: int
    p_value: float
    curve_k: tuple[float, ...] = ()
    curve_alpha: tuple[float, ...] = ()
    curve_rate: tuple[float, ...] = ()

    def curves(self, k: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """In-phase and rate equivalent derivatives of the fitted model at ``k``."""
        a, b, tau = self.static_slope.value, self.rate_derivative.value, self.tau.value
        factor = 1.0 / (1.0 + (np.asarray(k) * tau) ** 2)
        return a * factor, b - a * tau * factor

    def to_dict(self) -> dict:
        return {
            "coefficient": self.coefficient,
            "static_slope": self.static_slope.to_dict(),
            "rate_derivative": self.rate_derivative.to_dict(),
            "tau": self.tau.to_dict(),
            "time_constant_s": self.time_constant_s,
            "low_frequency_rate_derivative": self.low_frequency_rate_derivative,
            "chi2": self.chi2,
            "dof": self.dof,
            "p_value": self.p_value,
            "curve_k": list(self.curve_k),
            "curve_alpha": list(self.curve_alpha),
            "curve_rate": list(self.curve_rate),
        }


@dataclass(frozen=True)
class FrequencyStudy:
    """Dependence of the dynamic derivatives on reduced frequency and amplitude.

    Attributes
    ----------
    alpha0_deg : float
    significance : float
        Level of the homogeneity tests.
    derivatives : dict of str to DerivativeStudy
        Keyed ``<method>:<name>`` (``regression:cm_q_per_rad``, ``hysteresis:cm_q_per_rad``).
    lag_fits : dict of str to LagFit
        Per coefficient, when three or more reduced frequencies are available.
    verdict : str
    """

    alpha0_deg: float
    significance: float
    derivatives: dict
    lag_fits: dict
    verdict: str

    @property
    def frequency_dependent(self) -> bool:
        return any(d.frequency_dependent for d in self.derivatives.values())

    def to_dict(self) -> dict:
        return {
            "alpha0_deg": self.alpha0_deg,
            "significance": self.significance,
            "frequency_dependent": self.frequency_dependent,
            "verdict": self.verdict,
            "derivatives": {k: v.to_dict() for k, v in self.derivatives.items()},
            "lag_fits": {k: v.to_dict() for k, v in self.lag_fits.items()},
        }


def _floored(std, value) -> np.ndarray:
    """Standard errors kept above round-off (1e-12 of the value), so weights stay finite."""
    return np.maximum(
        np.asarray(std, dtype=float), 1e-12 * np.abs(np.asarray(value, dtype=float)) + 1e-300
    )


def _homogeneity(points: Sequence[StudyPoint], key, other) -> tuple[float, int]:
    """χ² and dof of 'same value' within groups of equal ``other`` having ≥2 distinct ``key``."""
    groups: dict = {}
    for p in points:
        groups.setdefault(other(p), []).append(p)
    chi2, dof = 0.0, 0
    for members in groups.values():
        if len({key(p) for p in members}) < 2:
            continue
        v = np.array([p.value for p in members])
        w = 1.0 / _floored([p.std for p in members], [p.value for p in members]) ** 2
        mean = float(np.sum(w * v) / np.sum(w))
        chi2 += float(np.sum(w * (v - mean) ** 2))
        dof += len(members) - 1
    return chi2, dof


def _study(
    name: str,
    method: str,
    points: list[StudyPoint],
    significance: float,
    confidence: float,
    n_tests: int = 1,
) -> DerivativeStudy:
    def k_of(p):
        return round(p.reduced_frequency, 4)

    def a_of(p):
        return round(p.amplitude_deg, 4)

    chi_f, dof_f = _homogeneity(points, k_of, a_of)
    chi_a, dof_a = _homogeneity(points, a_of, k_of)
    p_f = float(stats.chi2.sf(chi_f, dof_f)) if dof_f else None
    p_a = float(stats.chi2.sf(chi_a, dof_a)) if dof_a else None
    level = significance / max(n_tests, 1)
    dep_f = None if p_f is None else p_f < level
    dep_a = None if p_a is None else p_a < level
    ks = [p.reduced_frequency for p in points]
    amps = [p.amplitude_deg for p in points]
    span = f"k = {min(ks):.4g}…{max(ks):.4g}, α_A = {min(amps):.3g}…{max(amps):.3g} deg"
    recommended = None
    parts = []
    if dep_f:
        parts.append(
            _dependence(points, "reduced_frequency", "the reduced frequency", p_f, "k = {:.4g}")
        )
    if dep_a:
        parts.append(_dependence(points, "amplitude_deg", "the amplitude", p_a, "α_A = {:.3g} deg"))
    if parts:
        verdict = f"{name} ({method}) " + "; ".join(parts) + ": no single value represents it"
    elif dep_f is None and dep_a is None:
        verdict = (
            f"{name} ({method}): one frequency and amplitude only ({span}); its "
            "dependence on them is untested"
        )
    else:
        v = np.array([p.value for p in points])
        w = 1.0 / _floored([p.std for p in points], [p.value for p in points]) ** 2
        mean = float(np.sum(w * v) / np.sum(w))
        chi2 = float(np.sum(w * (v - mean) ** 2))
        birge = max(1.0, chi2 / (len(points) - 1)) if len(points) > 1 else 1.0
        std = float(np.sqrt(birge / np.sum(w)))
        recommended = derivative_estimate(
            name,
            mean,
            std,
            max(len(points) - 1, 1),
            confidence,
            f"weighted mean over the runs ({method})",
        )
        tested = [
            t for t, d in (("reduced frequency", dep_f), ("amplitude", dep_a)) if d is not None
        ]
        pvals = ", ".join(f"p = {p:.2g}" for p in (p_f, p_a) if p is not None)
        verdict = (
            f"{name} ({method}): no significant dependence on {' or '.join(tested)} over "
            f"{span} ({pvals}); {mean:.4g} [{recommended.ci_low:.4g}, "
            f"{recommended.ci_high:.4g}]"
        )
    return DerivativeStudy(
        name, method, tuple(points), dep_f, dep_a, p_f, p_a, recommended, verdict
    )


def fit_lag_model(
    results: Sequence[DynamicResult], coefficient: str, *, confidence: float = 0.95
) -> LagFit | None:
    """First-order lag fit across reduced frequencies (see the module text); None with fewer
    than three distinct reduced frequencies."""
    confidence = probability(confidence, "confidence")
    pitch = [r for r in results if r.motion == "pitch"]
    a_name, r_name = f"{coefficient}_alpha_per_rad", f"{coefficient}_q_per_rad"
    pitch = [r for r in pitch if a_name in r.regression and r_name in r.regression]
    if len({round(r.reduced_frequency, 4) for r in pitch}) < 3:
        return None
    k = np.array([r.reduced_frequency for r in pitch])
    a = np.array([r.regression[a_name].value for r in pitch])
    sa = _floored([r.regression[a_name].std for r in pitch], a)
    b = np.array([r.regression[r_name].value for r in pitch])
    sb = _floored([r.regression[r_name].std for r in pitch], b)

    def residual(params):
        slope, rate, tau = params
        factor = 1.0 / (1.0 + (k * tau) ** 2)
        return np.concatenate([(a - slope * factor) / sa, (b - (rate - slope * tau * factor)) / sb])

    best = None
    for tau0 in (0.0, 0.3, 1.0, 3.0, 10.0):
        fit = optimize.least_squares(
            residual,
            [a.max() if a.mean() > 0 else a.min(), b.mean(), tau0],
            bounds=([-np.inf, -np.inf, 0.0], [np.inf, np.inf, np.inf]),
            x_scale="jac",
        )
        if best is None or fit.cost < best.cost:
            best = fit
    dof = 2 * k.size - 3
    chi2 = float(2.0 * best.cost)
    jac = best.jac
    cov = np.linalg.pinv(jac.T @ jac) * max(1.0, chi2 / dof)
    std = np.sqrt(np.maximum(np.diag(cov), 0.0))
    # the rate derivative and the lag: profile-likelihood intervals (a lag near zero makes the
    # two collinear, and the linearised covariance then claims a far too narrow interval)
    threshold = float(stats.chi2.ppf(confidence, 1)) * max(1.0, chi2 / dof)
    profiled = {
        i: _profile_interval(residual, best.x, i, chi2, threshold, std[i], 0.0 if i == 2 else None)
        for i in (1, 2)
    }
    slope, rate, tau = (float(v) for v in best.x)
    method = "first-order lag fit across reduced frequencies"
    chord, speed = pitch[0].chord_m, pitch[0].speed_m_s
    grid = np.linspace(0.0, 1.2 * k.max(), 61)
    factor = 1.0 / (1.0 + (grid * tau) ** 2)
    return LagFit(
        coefficient=coefficient,
        static_slope=derivative_estimate(
            a_name, slope, std[0], dof, confidence, method, note="quasi-steady static slope A"
        ),
        rate_derivative=_profiled(
            derivative_estimate(
                r_name,
                rate,
                std[1],
                dof,
                confidence,
                method,
                note="rate derivative without the lag, B",
            ),
            profiled[1],
        ),
        tau=_profiled(
            derivative_estimate(
                "lag_tau",
                tau,
                std[2],
                dof,
                confidence,
                method,
                unit="-",
                note="lag in half-chord travel times c/(2U)",
            ),
            profiled[2],
        ),
        time_constant_s=tau * chord / (2.0 * speed),
        low_frequency_rate_derivative=rate - slope * tau,
        chi2=chi2,
        dof=dof,
        p_value=float(stats.chi2.sf(chi2, dof)),
        curve_k=tuple(float(v) for v in grid),
        curve_alpha=tuple(float(v) for v in slope * factor),
        curve_rate=tuple(float(v) for v in rate - slope * tau * factor),
    )


def _profile_interval(residual, best, index, chi2_min, threshold, std, lower):
    """Where the profiled χ² of parameter ``index`` rises ``threshold`` above its minimum.

    The other parameters are refitted at every trial value (bounded below by ``lower``, the
    lag's 0); returns ``(low, high)``, ``low`` being ``lower`` when the bound is reached first.
    """
    others = [i for i in range(best.size) if i != index]
    lows = [0.0 if i == 2 else -np.inf for i in others]

    def excess(value: float) -> float:
        def partial(free):
            params = np.array(best, dtype=float)
            params[others] = free
            params[index] = value
            return residual(params)

        start = np.maximum(best[others], lows)
        fit = optimize.least_squares(partial, start, bounds=(lows, np.inf), x_scale="jac")
        return float(2.0 * fit.cost) - chi2_min - threshold

    ends = []
    for direction in (-1.0, 1.0):
        step = max(std, 1e-3 * abs(best[index]), 1e-9)
        inside = float(best[index])
        for _ in range(60):
            trial = inside + direction * step
            if lower is not None and trial <= lower:
                trial = lower
                if excess(trial) <= 0.0:
                    ends.append(lower)
                    break
            if excess(trial) > 0.0:
                ends.append(optimize.brentq(excess, *sorted((inside, trial)), xtol=1e-10 * step))
                break
            if trial == lower:
                ends.append(lower)
                break
            inside, step = trial, 2.0 * step
        else:
            ends.append(direction * np.inf)
    return ends[0], ends[1]


def _profiled(estimate, interval):
    """``estimate`` with its interval from the likelihood profile (its std the half-width)."""
    low, high = interval
    half = float(stats.t.ppf(0.5 + 0.5 * estimate.confidence, max(estimate.dof, 1)))
    return dataclasses.replace(
        estimate,
        ci_low=float(low),
        ci_high=float(high),
        std=float((high - low) / (2.0 * half)),
        method=estimate.method + " (profile-likelihood interval)",
    )


def frequency_study(
    results: Sequence[DynamicResult],
    *,
    significance: float = 0.01,
    confidence: float = 0.95,
) -> FrequencyStudy:
    """Test the dynamic derivatives of pitch runs for dependence on k and amplitude.

    Parameters
    ----------
    results : sequence of DynamicResult
        Pitch runs at one α0 (other motions are ignored).
    significance : float
        Family-wise level of the χ² homogeneity tests (Bonferroni over the derivatives and
        methods tested).
    confidence : float
        Level of the recommended values' intervals.

    Returns
    -------
    FrequencyStudy

    Raises
    ------
    AnalysisError
        No pitch runs, or runs at different α0.
    """
    significance = probability(significance, "significance")
    confidence = probability(confidence, "confidence")
    pitch = [r for r in results if r.motion == "pitch"]
    if not pitch:
        raise AnalysisError("a frequency study needs pitch-oscillation runs")
    alpha0 = {round(r.alpha0_deg, 6) for r in pitch}
    if len(alpha0) > 1:
        raise AnalysisError(
            f"the runs of a frequency study must share α0; got {sorted(alpha0)} deg"
        )
    collected = {}
    for method in ("regression", "hysteresis"):
        names = sorted({n for r in pitch for n in getattr(r, method)})
        for name in names:
            points = []
            for r in pitch:
                e = getattr(r, method).get(name)
                if e is None or e.std is None:
                    continue
                points.append(
                    StudyPoint(
                        r.sources[0],
                        r.reduced_frequency,
                        r.amplitude_deg,
                        r.frequency_hz,
                        e.value,
                        e.std,
                        e.ci_low,
                        e.ci_high,
                    )
                )
            if points:
                collected[(method, name)] = points
    studies = {
        f"{method}:{name}": _study(
            name, method, points, significance, confidence, n_tests=len(collected)
        )
        for (method, name), points in collected.items()
    }
    lag_fits = {}
    for c in ("cl", "cm"):
        fit = fit_lag_model(pitch, c, confidence=confidence)
        if fit is not None:
            lag_fits[c] = fit
    dependent = [s for s in studies.values() if s.frequency_dependent or s.amplitude_dependent]
    if dependent:
        lines = [s.verdict for s in dependent]
        for c, fit in lag_fits.items():
            if any(s.name.startswith(c + "_") and s.frequency_dependent for s in dependent):
                accepted = fit.p_value >= significance
                lines.append(
                    f"{c}: a first-order lag {'explains' if accepted else 'does not explain'} "
                    f"the frequency dependence (fit p = {fit.p_value:.2g}): τ̂ = "
                    f"{fit.tau.value:.3g} [{fit.tau.ci_low:.3g}, {fit.tau.ci_high:.3g}] "
                    f"(T = {fit.time_constant_s:.3g} s), quasi-steady {c}_alpha = "
                    f"{fit.static_slope.value:.4g}, {c}_q without the lag = "
                    f"{fit.rate_derivative.value:.4g} "
                    f"[{fit.rate_derivative.ci_low:.4g}, {fit.rate_derivative.ci_high:.4g}]"
                )
        verdict = "DEPENDENT: " + " | ".join(lines)
    else:
        untested = all(
            s.frequency_dependent is None and s.amplitude_dependent is None
            for s in studies.values()
        )
        verdict = (
            "UNTESTED: a single reduced frequency and amplitude; run two or more frequencies "
            "to test the dependence"
            if untested
            else "INDEPENDENT: no derivative depends significantly on the reduced frequency or "
            "the amplitude over the runs"
        )
    return FrequencyStudy(
        alpha0_deg=pitch[0].alpha0_deg,
        significance=significance,
        derivatives=studies,
        lag_fits=lag_fits,
        verdict=verdict,
    )


def _dependence(points, attribute: str, label: str, p_value: float, where: str) -> str:
    """``depends on <label> (χ² p): <value> at <low> to <value> at <high>``."""
    low = min(points, key=lambda p: getattr(p, attribute))
    high = max(points, key=lambda p: getattr(p, attribute))
    return (
        f"depends on {label} (χ² p = {p_value:.2g}): {low.value:.4g} at "
        f"{where.format(getattr(low, attribute))} to {high.value:.4g} at "
        f"{where.format(getattr(high, attribute))}"
    )
