"""Static derivatives from α (or β) sweeps of steady runs: tables, slopes, linear range, stall.

Input: one :class:`~hqcert.aerodata.steady.SteadyLoads` per angle (unconverged runs are set
aside unless asked for). For every coefficient the sweep gives a table of means ``y_i`` with
standard errors ``σ_i``.

- **Local slopes**: derivative at each angle of the quadratic through the point and its two
  neighbours (one-sided difference at the ends), with its standard error propagated from the
  points' errors.
- **Linear range**: grown from the point nearest ``seed_deg``: a neighbour joins while its
  deviation from the straight line fitted to the range is either statistically insignificant
  (``|r| ≤ t · √(σ_k² + var ŷ_k)``) or small (``≤ deviation_tol ·`` the line's rise over
  that step).
- **Derivative**: weighted least squares over the linear range, weights ``1/σ_i²``; straight
  line for CL, Cm (and CY, Croll, Cn in β), quadratic for CD; the slope is reported at
  ``seed_deg``. The covariance is ``(XᵀWX)⁻¹`` scaled by the Birge ratio
  ``max(1, χ²/(n − p))``; the Student-t interval has ``n − p`` degrees of freedom when the
  scatter decides, else the smallest batch-means degrees of freedom of the points.
- **Stall**: above (below) the linear range, the largest (smallest) CL before a later point
  is significantly lower (higher); none when CL keeps rising.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, dataclass

import numpy as np
from scipy import stats

from hqcert.aerodata.steady import SteadyLoads
from hqcert.errors import AnalysisError
from hqcert.validation import probability

COEFFICIENTS_BY_VARIABLE = {"alpha": ("cl", "cd", "cm"), "beta": ("cy", "croll", "cn")}
FIT_DEGREE = {"cd": 2}


@dataclass(frozen=True)
class SlopeEstimate:
    """A derivative dC/dangle with its uncertainty.

    Attributes
    ----------
    name : str
        E.g. ``cl_alpha_per_rad``.
    value_per_rad, std_per_rad : float
        Estimate and standard error [1/rad].
    ci_low_per_rad, ci_high_per_rad : float
        Confidence interval [1/rad].
    confidence : float
    dof : int
        Degrees of freedom of the interval.
    at_deg : float
        Angle at which the slope is taken [deg].
    range_deg : (float, float)
        Angles used [deg].
    n_points : int
    method : str
    """

    name: str
    value_per_rad: float
    std_per_rad: float
    ci_low_per_rad: float
    ci_high_per_rad: float
    confidence: float
    dof: int
    at_deg: float
    range_deg: tuple[float, float]
    n_points: int
    method: str

    @property
    def value_per_deg(self) -> float:
        return self.value_per_rad * np.pi / 180.0

    def covers(self, value_per_rad: float) -> bool:
        """True when ``value_per_rad`` lies inside the confidence interval."""
        return self.ci_low_per_rad <= value_per_rad <= self.ci_high_per_rad

    def to_dict(self) -> dict:
        out = asdict(self)
        out["range_deg"] = list(self.range_deg)
        out["value_per_deg"] = self.value_per_deg
        return out


@dataclass(frozen=True)
class StallResult:
    """Stall of the lift (or side-force) curve.

    Attributes
    ----------
    detected : bool
    angle_deg : float or None
        Angle of the extreme coefficient before the break [deg].
    coefficient_max, coefficient_max_std : float or None
        The extreme value and its standard error.
    reason : str or None
        Why no stall was found.
    """

    detected: bool
    angle_deg: float | None
    coefficient_max: float | None
    coefficient_max_std: float | None
    reason: str | None

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class StaticDerivatives:
    """Coefficient tables and static derivatives of a sweep.

    Attributes
    ----------
    variable : {"alpha", "beta"}
    component : str or None
    angle_deg : tuple of float
        Sweep angles of the points used, increasing [deg].
    table : dict of str to tuple of float
        Mean coefficient per angle, for each coefficient.
    table_std : dict of str to tuple of float
        Their standard errors.
    local_slopes : dict of str to tuple of SlopeEstimate
        Local slope at each angle.
    derivatives : dict of str to SlopeEstimate
        Over the linear range (``cl_alpha_per_rad``, ``cd_alpha_per_rad``, ``cm_alpha_per_rad``
        or ``cy_beta_per_rad``, ``croll_beta_per_rad``, ``cn_beta_per_rad``).
    linear_range_deg : (float, float)
    stall : StallResult
        Positive stall (above the linear range).
    stall_negative : StallResult
        Below the linear range.
    zero_lift_deg, zero_lift_std_deg : float or None
        Angle where the linear CL fit crosses zero and its standard error (α sweeps).
    fit_band : dict of str to dict
        Per coefficient the fit over the linear range on a grid: ``angle_deg``, ``value``,
        ``ci_low``, ``ci_high`` (confidence band of the fitted curve), for plots.
    excluded : tuple of (str, float, str)
        Runs set aside: source, angle, reason.
    confidence : float
    sources : tuple of str
    """

    variable: str
    component: str | None
    angle_deg: tuple[float, ...]
    table: dict
    table_std: dict
    local_slopes: dict
    derivatives: dict
    linear_range_deg: tuple[float, float]
    stall: StallResult
    stall_negative: StallResult
    zero_lift_deg: float | None
    zero_lift_std_deg: float | None
    excluded: tuple
    confidence: float
    sources: tuple[str, ...]
    fit_band: dict

    @property
    def coefficients(self) -> tuple[str, ...]:
        return COEFFICIENTS_BY_VARIABLE[self.variable]

    def to_dict(self) -> dict:
        return {
            "variable": self.variable,
            "component": self.component,
            "confidence": self.confidence,
            f"{self.variable}_deg": list(self.angle_deg),
            "table": {k: list(v) for k, v in self.table.items()},
            "table_std": {k: list(v) for k, v in self.table_std.items()},
            "derivatives": {k: v.to_dict() for k, v in self.derivatives.items()},
            "linear_range_deg": list(self.linear_range_deg),
            "stall": self.stall.to_dict(),
            "stall_negative": self.stall_negative.to_dict(),
            "zero_lift_deg": self.zero_lift_deg,
            "zero_lift_std_deg": self.zero_lift_std_deg,
            "local_slopes": {k: [s.to_dict() for s in v] for k, v in self.local_slopes.items()},
            "excluded": [{"source": s, "angle_deg": a, "reason": r} for s, a, r in self.excluded],
            "sources": list(self.sources),
            "fit_band": {c: {k: list(v) for k, v in b.items()} for c, b in self.fit_band.items()},
        }


# ----------------------------------------------------------------------------- fitting
def _wls(x: np.ndarray, y: np.ndarray, sigma: np.ndarray, degree: int):
    """Weighted polynomial fit; returns coefficients, scaled covariance, scaled flag, χ².

    Points without scatter (``sigma`` 0: an exactly constant load) cannot set a weight of
    their own: they take the smallest positive ``sigma`` of the fit, and when no point has
    one the fit is unweighted and its covariance comes from the residuals alone.
    """
    design = np.vander(x, degree + 1, increasing=True)
    positive = sigma[sigma > 0.0]
    exact = positive.size == 0
    w = 1.0 / np.maximum(sigma, 1.0 if exact else positive.min()) ** 2
    normal = design.T @ (design * w[:, None])
    cov = np.linalg.pinv(normal)
    coef = cov @ (design.T @ (w * y))
    residual = y - design @ coef
    chi2 = float(np.sum(w * residual**2))
    dof = x.size - (degree + 1)
    scale = chi2 / dof if dof > 0 else 1.0
    scaled = dof > 0 and (scale > 1.0 or exact)
    return coef, cov * (scale if scaled else 1.0), scaled, chi2


def _slope_at(coef: np.ndarray, cov: np.ndarray, x0: float) -> tuple[float, float]:
    gradient = np.array([k * x0 ** (k - 1) if k else 0.0 for k in range(coef.size)])
    return float(gradient @ coef), float(np.sqrt(max(gradient @ cov @ gradient, 0.0)))


def _interval(value, std, dof, confidence):
    half = stats.t.ppf(0.5 + 0.5 * confidence, max(dof, 1)) * std
    return value - half, value + half


def _local_slopes(name, angle_rad, y, sigma, dof_points, confidence) -> tuple[SlopeEstimate, ...]:
    n = angle_rad.size
    out = []
    for i in range(n):
        idx = [j for j in (i - 1, i, i + 1) if 0 <= j < n]
        xs = angle_rad[idx]
        if len(idx) == 3:  # derivative of the interpolating quadratic at the middle point
            h1, h2 = xs[1] - xs[0], xs[2] - xs[1]
            weights = np.array(
                [-h2 / (h1 * (h1 + h2)), (h2 - h1) / (h1 * h2), h1 / (h2 * (h1 + h2))]
            )
        else:
            weights = np.array([-1.0, 1.0]) / (xs[1] - xs[0])
        value = float(weights @ y[idx])
        std = float(np.sqrt(np.sum((weights * sigma[idx]) ** 2)))
        dof = int(min(dof_points[idx]))
        lo, hi = _interval(value, std, dof, confidence)
        out.append(
            SlopeEstimate(
                name=name,
                value_per_rad=value,
                std_per_rad=std,
                ci_low_per_rad=float(lo),
                ci_high_per_rad=float(hi),
                confidence=confidence,
                dof=dof,
                at_deg=float(np.degrees(angle_rad[i])),
                range_deg=(float(np.degrees(xs[0])), float(np.degrees(xs[-1]))),
                n_points=len(idx),
                method="local quadratic through neighbours" if len(idx) == 3 else "end difference",
            )
        )
    return tuple(out)


def linear_range(
    angle_rad: np.ndarray,
    y: np.ndarray,
    sigma: np.ndarray,
    *,
    seed_index: int,
    confidence: float = 0.95,
    deviation_tol: float = 0.05,
) -> tuple[int, int]:
    """Index range ``[lo, hi]`` (inclusive) of the linear part of ``y(angle)`` (see module)."""
    n = angle_rad.size
    lo = max(0, min(seed_index - 1, n - 3))
    hi = min(n - 1, lo + 2)
    t_crit = stats.norm.ppf(0.5 + 0.5 * confidence)

    def accepts(k: int, lo: int, hi: int) -> bool:
        idx = np.arange(lo, hi + 1)
        coef, cov, _, _ = _wls(angle_rad[idx], y[idx], sigma[idx], 1)
        xk = np.array([1.0, angle_rad[k]])
        predicted = float(xk @ coef)
        spread = float(np.sqrt(sigma[k] ** 2 + max(xk @ cov @ xk, 0.0)))
        step = abs(angle_rad[k] - angle_rad[hi if k > hi else lo])
        deviation = abs(y[k] - predicted)
        return deviation <= t_crit * spread or deviation <= deviation_tol * abs(coef[1]) * step

    grown = True
    while grown:
        grown = False
        if hi + 1 < n and accepts(hi + 1, lo, hi):
            hi += 1
            grown = True
        if lo - 1 >= 0 and accepts(lo - 1, lo, hi):
            lo -= 1
            grown = True
    return lo, hi


def _stall(angle_deg, cl, sigma, start: int, step: int, confidence: float) -> StallResult:
    """Scan from ``start`` in direction ``step`` (+1 up, −1 down) for the extreme before a
    significant break."""
    sign = 1.0 if step > 0 else -1.0
    t_crit = stats.norm.ppf(0.5 + 0.5 * confidence)
    best = start
    i = start + step
    while 0 <= i < len(cl):
        if sign * (cl[i] - cl[best]) > 0:
            best = i
        elif sign * (cl[best] - cl[i]) > t_crit * np.hypot(sigma[best], sigma[i]):
            return StallResult(
                True, float(angle_deg[best]), float(cl[best]), float(sigma[best]), None
            )
        i += step
    end = angle_deg[-1] if step > 0 else angle_deg[0]
    direction = "rising" if step > 0 else "falling"
    return StallResult(
        False,
        None,
        None,
        None,
        f"the coefficient keeps {direction} to the sweep's end ({end:g} deg): no stall in range",
    )


def static_derivatives(
    points: Sequence[SteadyLoads],
    *,
    variable: str | None = None,
    seed_deg: float = 0.0,
    confidence: float = 0.95,
    deviation_tol: float = 0.05,
    include_unconverged: bool = False,
) -> StaticDerivatives:
    """Coefficient tables, local slopes, linear range, derivatives and stall of a sweep.

    Parameters
    ----------
    points : sequence of SteadyLoads
        One steady run per angle (same component).
    variable : {"alpha", "beta"}, optional
        The swept angle; default: the one that varies.
    seed_deg : float
        Angle from which the linear range grows and at which the derivatives are taken
        [deg] (the nearest sweep point).
    confidence : float
        Level of the confidence intervals.
    deviation_tol : float
        Relative tolerance of the linear range (see the module text).
    include_unconverged : bool
        Use runs whose convergence verdict failed (they are otherwise set aside).

    Returns
    -------
    StaticDerivatives

    Raises
    ------
    AnalysisError
        Fewer than three usable angles, repeated angles, or a sweep of both α and β.
    """
    confidence = probability(confidence, "confidence")
    if not points:
        raise AnalysisError("no steady runs to build a sweep from")
    if variable is None:
        alphas = {round(p.alpha_deg, 9) for p in points}
        betas = {round(p.beta_deg, 9) for p in points}
        if len(betas) > 1 and len(alphas) > 1:
            raise AnalysisError("the runs vary both α and β: give variable='alpha' or 'beta'")
        variable = "beta" if len(betas) > 1 else "alpha"
    if variable not in COEFFICIENTS_BY_VARIABLE:
        raise AnalysisError(f"unknown sweep variable {variable!r}")
    names = COEFFICIENTS_BY_VARIABLE[variable]
    excluded = []
    used = []
    for p in points:
        angle = p.alpha_deg if variable == "alpha" else p.beta_deg
        if not p.converged and not include_unconverged:
            excluded.append((p.source, float(angle), p.reason or "not converged"))
        else:
            used.append((float(angle), p))
    used.sort(key=lambda item: item[0])
    angles = np.array([a for a, _ in used])
    if angles.size < 3:
        raise AnalysisError(
            f"a static derivative needs at least 3 usable {variable} points, got {angles.size}"
            + (f" ({len(excluded)} set aside as not converged)" if excluded else "")
        )
    if np.any(np.diff(angles) <= 0):
        repeated = angles[:-1][np.diff(angles) <= 0][0]
        raise AnalysisError(f"two runs at {variable} = {repeated:g} deg: give one per angle")
    angle_rad = np.radians(angles)
    table = {c: np.array([p[c].mean for _, p in used]) for c in names}
    sigma = {c: np.array([p[c].std_error for _, p in used]) for c in names}
    dof_points = np.array([p[names[0]].dof for _, p in used])
    seed_index = int(np.argmin(np.abs(angles - seed_deg)))
    reference = names[0]
    lo, hi = linear_range(
        angle_rad,
        table[reference],
        sigma[reference],
        seed_index=seed_index,
        confidence=confidence,
        deviation_tol=deviation_tol,
    )
    x0 = angle_rad[seed_index]
    derivatives = {}
    fit_band = {}
    zero_lift = zero_lift_std = None
    idx = np.arange(lo, hi + 1)
    grid = np.linspace(angle_rad[lo], angle_rad[hi], 31)
    for c in names:
        degree = FIT_DEGREE.get(c, 1)
        if idx.size < degree + 2:
            degree = 1
        coef, cov, scaled, _ = _wls(angle_rad[idx] - x0, table[c][idx], sigma[c][idx], degree)
        value, std = _slope_at(coef, cov, 0.0)
        dof = idx.size - (degree + 1) if scaled else int(min(dof_points[idx]))
        ci = _interval(value, std, dof, confidence)
        design = np.vander(grid - x0, coef.size, increasing=True)
        curve = design @ coef
        spread = np.sqrt(np.maximum(np.einsum("ij,jk,ik->i", design, cov, design), 0.0))
        half = stats.t.ppf(0.5 + 0.5 * confidence, max(dof, 1)) * spread
        fit_band[c] = {
            "angle_deg": tuple(float(v) for v in np.degrees(grid)),
            "value": tuple(float(v) for v in curve),
            "ci_low": tuple(float(v) for v in curve - half),
            "ci_high": tuple(float(v) for v in curve + half),
        }
        derivatives[f"{c}_{variable}_per_rad"] = SlopeEstimate(
            name=f"{c}_{variable}_per_rad",
            value_per_rad=value,
            std_per_rad=std,
            ci_low_per_rad=float(ci[0]),
            ci_high_per_rad=float(ci[1]),
            confidence=confidence,
            dof=int(dof),
            at_deg=float(angles[seed_index]),
            range_deg=(float(angles[lo]), float(angles[hi])),
            n_points=int(idx.size),
            method=(
                f"weighted least squares, degree {degree}, over the linear range"
                + (" (covariance scaled by the scatter)" if scaled else "")
            ),
        )
        if c == "cl" and degree == 1 and coef[1] != 0.0:
            zero = -coef[0] / coef[1]  # rad from x0
            gradient = np.array([-1.0 / coef[1], coef[0] / coef[1] ** 2])
            zero_lift = float(np.degrees(x0 + zero))
            zero_lift_std = float(np.degrees(np.sqrt(max(gradient @ cov @ gradient, 0.0))))
    local = {
        c: _local_slopes(
            f"{c}_{variable}_per_rad", angle_rad, table[c], sigma[c], dof_points, confidence
        )
        for c in names
    }
    stall = _stall(angles, table[reference], sigma[reference], hi, +1, confidence)
    stall_negative = _stall(angles, table[reference], sigma[reference], lo, -1, confidence)
    component = next((p.run.component for _, p in used if p.run.component), None)
    return StaticDerivatives(
        variable=variable,
        component=component,
        angle_deg=tuple(float(a) for a in angles),
        table={c: tuple(float(v) for v in table[c]) for c in names},
        table_std={c: tuple(float(v) for v in sigma[c]) for c in names},
        local_slopes=local,
        derivatives=derivatives,
        linear_range_deg=(float(angles[lo]), float(angles[hi])),
        stall=stall,
        stall_negative=stall_negative,
        zero_lift_deg=zero_lift,
        zero_lift_std_deg=zero_lift_std,
        excluded=tuple(excluded),
        confidence=confidence,
        sources=tuple(p.source for _, p in used),
        fit_band=fit_band,
    )
