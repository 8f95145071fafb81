"""Dynamic derivatives by least-squares regression over whole cycles, with HAC or cycle-clustered
covariance."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, dataclass

import numpy as np

from hqcert.aerodata.estimates import derivative_estimate
from hqcert.aerodata.oscillation import OscillationData, rate_name
from hqcert.aerodata.steady import (
    detect_harmonics,
    integrated_correlation_time,
    remove_harmonics,
)
from hqcert.errors import AnalysisError
from hqcert.validation import probability


def hac_bandwidth(t_s: np.ndarray, residual: np.ndarray) -> int:
    """Bartlett-kernel bandwidth [lags] for the Newey–West covariance.

    The larger of Andrews' (1991) AR(1) plug-in and ten integrated autocorrelation times of
    the residual (Bartlett's downward bias of the long-run variance is about τ/(2(L+1)), so
    under 5 %), both computed after removing the residual's harmonics (rotor harmonics would
    otherwise pass for short correlation); at most n/4.
    """
    half = residual.size // 2
    smooth = remove_harmonics(t_s, residual, detect_harmonics(t_s[half:], residual[half:]))
    e = smooth - smooth.mean()
    denominator = float(e[:-1] @ e[:-1])
    rho = float(e[1:] @ e[:-1]) / denominator if denominator > 0 else 0.0
    rho = float(np.clip(rho, -0.99, 0.99))
    alpha = 4.0 * rho**2 / ((1.0 - rho) ** 2 * (1.0 + rho) ** 2)
    andrews = 1.1447 * (alpha * e.size) ** (1.0 / 3.0)
    tau = integrated_correlation_time(e)
    return int(min(np.ceil(max(andrews, 10.0 * tau)), e.size // 4))


def _hac_meat(scores: np.ndarray, bandwidth: int) -> np.ndarray:
    meat = scores.T @ scores
    for lag in range(1, bandwidth + 1):
        weight = 1.0 - lag / (bandwidth + 1.0)
        gamma = scores[lag:].T @ scores[:-lag]
        meat += weight * (gamma + gamma.T)
    return meat


@dataclass(frozen=True)
class RegressionDiagnostics:
    """Fit quality of one coefficient's regression.

    Attributes
    ----------
    r_squared : float
    residual_std : float
    bandwidth : int or None
        Newey–West lags (largest over the runs).
    n_samples : int
    n_cycles : int
    covariance : str
    """

    r_squared: float
    residual_std: float
    bandwidth: int | None
    n_samples: int
    n_cycles: int
    covariance: str

    def to_dict(self) -> dict:
        return asdict(self)


def regression_derivatives(
    cases: Sequence[OscillationData],
    coefficients: Sequence[str] = ("cl", "cm"),
    *,
    confidence: float = 0.95,
    covariance: str = "hac",
) -> tuple[dict, dict]:
    """Least-squares derivatives over whole cycles of one or more runs (see module text).

    Parameters
    ----------
    cases : sequence of OscillationData
        Runs at one α0 and one reduced frequency (pitch, plunge or both).
    coefficients : sequence of str
    confidence : float
    covariance : {"hac", "cycles"}

    Returns
    -------
    estimates : dict of str to DerivativeEstimate
        ``<c>_alpha_per_rad`` (equivalent, in phase with α) and ``<c>_q_per_rad`` (with a
        note when it is the q + α̇ sum), ``<c>_alphadot_per_rad`` when a plunge run is given.
    diagnostics : dict of str to RegressionDiagnostics

    Raises
    ------
    AnalysisError
        Runs at different α0 or reduced frequency, or too few cycles for the covariance.
    """
    confidence = probability(confidence, "confidence")
    if not cases:
        raise AnalysisError("no oscillation runs given")
    if covariance not in ("hac", "cycles"):
        raise AnalysisError(f"unknown covariance {covariance!r}")
    alpha0 = {round(c.run.alpha0_deg, 6) for c in cases}
    ks = [c.run.reduced_frequency for c in cases]
    if len(alpha0) > 1 or (max(ks) - min(ks)) > 0.01 * max(ks):
        raise AnalysisError(
            "runs combined in one regression must share α0 and the reduced frequency; got "
            + ", ".join(
                f"α0 = {c.run.alpha0_deg:g} deg, k = {c.run.reduced_frequency:.4f}" for c in cases
            )
        )
    kinds = {c.run.motion.kind for c in cases}
    separate = "plunge" in kinds and "pitch" in kinds
    plunge_only = kinds == {"plunge"}
    n_runs = len(cases)
    estimates, diagnostics = {}, {}
    for c in coefficients:
        blocks = []
        for i, case in enumerate(cases):
            use = case.in_cycles & case.usable[c]
            intercepts = np.zeros((use.sum(), n_runs))
            intercepts[:, i] = 1.0
            rate_columns = (
                [case.q_hat[use], case.alpha_dot_hat[use]]
                if separate
                else [case.alpha_dot_hat[use]]
                if plunge_only
                else [case.q_hat[use]]
            )
            design = np.column_stack([intercepts, case.delta_alpha_rad[use], *rate_columns])
            blocks.append(
                (design, case.signals[c][use], case.cycle_index[use] + 1000 * i, case.t_s[use])
            )
        x = np.vstack([b[0] for b in blocks])
        y = np.concatenate([b[1] for b in blocks])
        cycles = np.concatenate([b[2] for b in blocks])
        n, p = x.shape
        bread = np.linalg.pinv(x.T @ x)
        beta = bread @ (x.T @ y)
        residual = y - x @ beta
        groups = np.unique(cycles)
        if covariance == "hac":
            meat = np.zeros((p, p))
            bandwidth = 0
            start = 0
            for design, _, _, times in blocks:
                e = residual[start : start + design.shape[0]]
                start += design.shape[0]
                lags = hac_bandwidth(times, e)
                bandwidth = max(bandwidth, lags)
                meat += _hac_meat(design * e[:, None], lags)
            cov = bread @ meat @ bread * n / (n - p)
            dof = n - p
            label = f"OLS, Newey–West covariance (Bartlett, {bandwidth} lags)"
        else:
            if groups.size <= p:
                raise AnalysisError(
                    f"cycle-clustered covariance needs more cycles ({groups.size}) than "
                    f"parameters ({p})"
                )
            meat = np.zeros((p, p))
            for g in groups:
                s = x[cycles == g].T @ residual[cycles == g]
                meat += np.outer(s, s)
            factor = groups.size / (groups.size - 1) * (n - 1) / (n - p)
            cov = bread @ meat @ bread * factor
            dof = groups.size - 1
            bandwidth = None
            label = "OLS, covariance clustered by cycle"
        std = np.sqrt(np.maximum(np.diag(cov), 0.0))
        j = n_runs
        estimates[f"{c}_alpha_per_rad"] = derivative_estimate(
            f"{c}_alpha_per_rad",
            beta[j],
            std[j],
            dof,
            confidence,
            label,
            note="equivalent in-phase derivative at this reduced frequency",
        )
        if separate:
            estimates[f"{c}_q_per_rad"] = derivative_estimate(
                f"{c}_q_per_rad",
                beta[j + 1],
                std[j + 1],
                dof,
                confidence,
                label,
                note="separated from α̇ with the plunge run",
            )
            estimates[f"{c}_alphadot_per_rad"] = derivative_estimate(
                f"{c}_alphadot_per_rad",
                beta[j + 2],
                std[j + 2],
                dof,
                confidence,
                label,
                note="separated from q with the plunge run",
            )
        else:
            name, note = rate_name(c, "plunge" if plunge_only else "pitch")
            estimates[name] = derivative_estimate(
                name, beta[j + 1], std[j + 1], dof, confidence, label, note=note
            )
        total = float(np.sum((y - y.mean()) ** 2))
        diagnostics[c] = RegressionDiagnostics(
            r_squared=float(1.0 - residual @ residual / total) if total > 0 else 1.0,
            residual_std=float(np.sqrt(residual @ residual / (n - p))),
            bandwidth=bandwidth,
            n_samples=int(n),
            n_cycles=int(groups.size),
            covariance=covariance,
        )
    return estimates, diagnostics
