"""Steady loads with their uncertainty: analysis window, spikes, standard error, harmonics.

Method, for one load history (all quantities share one window and one batch layout):

1. **Spikes** (unconverged samples, e.g. a wake particle crossing a panel): Hampel
   identifier over ``spike_window`` samples (distance from the running median in units of
   ``1.4826 ·`` the running median absolute deviation, floored at its record median); a
   sample is a spike when that exceeds ``spike_threshold`` in any of the six loads.
   Spikes and their neighbours are excluded and bridged by linear interpolation in time (so
   the record stays uniformly sampled for the spectra).
2. **Window**: from ``analysis_start_s`` (e.g. after the wake development) and after the
   initial transient found by MSER (White 1997: the truncation point ``d`` minimising
   ``Σ_{j>d} (z_j − z̄_d)² / (n_b − d)²`` over batch means ``z``, searched in the first half
   of the record; a minimum at the end of that half means the transient does not settle).
   The batches are ten correlation times long (at least 5 samples) and the harmonics found
   in the second half of the record are removed first: MSER stops where the transient sinks
   below the batch-mean noise, so longer batches leave a smaller bias; periodic content
   would only inflate that noise.
3. **Standard error of the mean** by non-overlapping batch means: ``n_b`` batches
   (10…30) each at least ``10 τ`` long (adjacent batch means then correlate by about
   τ/(2·10τ) = 0.05), τ the integrated autocorrelation time (Geyer's initial
   positive sequence), ``SE = s_z / √n_b`` with a Student-t interval on ``n_b − 1`` degrees of
   freedom. The effective sample size ``n / τ`` and the naive i.i.d. error ``s/√n`` are
   reported alongside.
4. **Convergence**: a t-test of the linear trend of the batch means (family-wise level
   ``drift_alpha`` per run, Bonferroni-split over the six loads); a run is converged when no
   load drifts, the transient settles and the window holds enough batches.
5. **Harmonics**: Blackman–Harris periodogram of the window; local maxima more than
   ``harmonic_threshold`` times the running-median noise floor; frequency refined by parabolic
   interpolation, amplitude by a joint least-squares sinusoid fit; labelled ``n/rev`` when
   the rotor speed is known.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np
from scipy import ndimage, signal, stats

from hqcert.aerodata.coefficients import QUANTITIES, CoefficientHistory, coefficient_history
from hqcert.aerodata.loads import LoadHistory
from hqcert.aerodata.run import RunDescription, check_run_matches
from hqcert.errors import InputError

#: the loads whose spikes, transients and drift decide for the whole run
DIMENSIONAL = ("lift_n", "drag_n", "side_n", "roll_nm", "pitch_nm", "yaw_nm")
MIN_WINDOW_SAMPLES = 200
TRANSIENT_REASON = "the initial transient does not settle within the first half of the record"
BATCHES_REASON = "the window holds fewer than 10 batches of 10 correlation times"
MIN_BATCHES, MAX_BATCHES = 10, 30
BATCH_CORRELATION_TIMES = 10.0
MSER_CORRELATION_TIMES = 10.0


# ----------------------------------------------------------------------------- building blocks
def detect_spikes(
    x: np.ndarray, threshold: float = 6.0, window: int = 7, floor: float | None = None
) -> np.ndarray:
    """Boolean mask of spike samples (and their immediate neighbours), Hampel identifier.

    A sample is a spike when it lies more than ``threshold`` robust standard deviations from
    the median of the ``window`` samples around it; the robust standard deviation is
    ``1.4826 ·`` the median absolute deviation of those samples from that median, but never
    below the record's typical (median) value of it, so that a locally quiet stretch does not
    make ordinary noise look like spikes.

    Parameters
    ----------
    x : numpy.ndarray
        Uniformly sampled signal.
    threshold : float
        Spike threshold in robust standard deviations.
    window : int
        Window length [samples] (odd); bursts up to ``window // 2`` samples wide are found.
    floor : float, optional
        Smallest robust scale (so that round-off in a signal that is zero is no spike);
        default ``1e-9 · max |x|``.
    """
    x = np.asarray(x, dtype=float)
    half = window // 2
    view = np.lib.stride_tricks.sliding_window_view(np.pad(x, half, mode="edge"), 2 * half + 1)
    median = np.median(view, axis=1)
    scale = 1.4826 * np.median(np.abs(view - median[:, None]), axis=1)
    if floor is None:
        floor = 1e-9 * float(np.max(np.abs(x)))
    scale = np.maximum(scale, max(float(np.median(scale)), floor, 1e-300))
    mask = np.abs(x - median) > threshold * scale
    return ndimage.binary_dilation(mask, iterations=1) if mask.any() else mask


def bridge(t: np.ndarray, x: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """``x`` with the masked samples replaced by linear interpolation in ``t``."""
    if not mask.any():
        return np.asarray(x, dtype=float)
    keep = ~mask
    return np.interp(t, t[keep], np.asarray(x)[keep])


def mser_truncation(x: np.ndarray, batch: int = 5, max_fraction: float = 0.5) -> tuple[int, bool]:
    """MSER-``batch`` truncation point of an initial transient.

    Returns
    -------
    index : int
        First sample of the steady part.
    at_limit : bool
        True when the optimum lies at the end of the searched range (the transient does not
        settle within ``max_fraction`` of the record).
    """
    x = np.asarray(x, dtype=float)
    nb = x.size // batch
    if nb < 4:
        return 0, False
    z = x[: nb * batch].reshape(nb, batch).mean(axis=1)
    s1 = np.cumsum(z[::-1])[::-1]
    s2 = np.cumsum((z * z)[::-1])[::-1]
    count = nb - np.arange(nb)
    sse = np.maximum(s2 - s1**2 / count, 0.0)
    d_max = max(1, int(max_fraction * nb))
    mser = sse[: d_max + 1] / count[: d_max + 1] ** 2
    if np.ptp(z) == 0.0:
        return 0, False
    d = int(np.argmin(mser))
    return d * batch, d >= d_max


def integrated_correlation_time(x: np.ndarray) -> float:
    """Integrated autocorrelation time τ [samples] by Geyer's initial positive sequence
    (τ = 1 for uncorrelated samples and for a constant signal; effective sample size n/τ)."""
    x = np.asarray(x, dtype=float)
    if x.size == 0 or np.ptp(x) == 0.0:
        return 1.0  # x - mean(x) of a constant is a rounding offset, not a correlated signal
    x = x - np.mean(x)
    n = x.size
    variance = float(np.dot(x, x) / n)
    if n < 4 or variance <= 0.0:
        return 1.0
    size = 1 << int(np.ceil(np.log2(2 * n)))
    spectrum = np.fft.rfft(x, size)
    acf = np.fft.irfft(spectrum * np.conj(spectrum), size)[:n] / (n * variance)
    pairs = acf[: 2 * (n // 2)].reshape(-1, 2).sum(axis=1)
    negative = np.flatnonzero(pairs <= 0.0)
    stop = int(negative[0]) if negative.size else pairs.size
    positive = np.minimum.accumulate(pairs[:stop])  # initial monotone sequence
    return float(max(1.0, -1.0 + 2.0 * positive.sum()))


def drift_test(batch_means: np.ndarray) -> tuple[float, float]:
    """Linear trend of the batch means: total change over the window and the two-sided
    p-value of the slope (Student-t on n_b − 2 degrees of freedom)."""
    z = np.asarray(batch_means, dtype=float)
    j = np.arange(z.size) - 0.5 * (z.size - 1)
    slope = float(j @ (z - z.mean()) / (j @ j))
    residual = z - z.mean() - slope * j
    dof = z.size - 2
    s2 = float(residual @ residual) / dof
    change = slope * z.size
    if s2 <= 0.0:
        return change, 1.0 if slope == 0.0 else 0.0
    t = slope / np.sqrt(s2 / (j @ j))
    return change, float(2.0 * stats.t.sf(abs(t), dof))


@dataclass(frozen=True)
class Harmonic:
    """A periodic component of a load.

    Attributes
    ----------
    frequency_hz : float
        Frequency [Hz].
    amplitude : float
        Amplitude, in the unit of the load.
    per_rev : int or None
        Multiple of the rotor frequency when the rotor speed is known and it matches within
        5 % of one per-rev step.
    label : str
        ``"3/rev"`` or the frequency.
    snr_db : float
        Peak over the noise floor of the periodogram [dB].
    """

    frequency_hz: float
    amplitude: float
    per_rev: int | None
    label: str
    snr_db: float

    def to_dict(self) -> dict:
        return asdict(self)


def detect_harmonics(
    t_s: np.ndarray,
    x: np.ndarray,
    *,
    rotor_speed_rad_s: float | None = None,
    max_count: int = 6,
    threshold: float = 30.0,
) -> tuple[Harmonic, ...]:
    """Dominant periodic components of a uniformly sampled signal (see the module text).

    Parameters
    ----------
    t_s, x : numpy.ndarray
        Time [s] and signal.
    rotor_speed_rad_s : float, optional
        Labels the harmonics per revolution.
    max_count : int
        Most harmonics returned (the strongest).
    threshold : float
        Peak-to-noise-floor power ratio (30: a false alarm per bin below 1e-9 for Gaussian
        noise).

    Returns
    -------
    tuple of Harmonic
        Sorted by frequency.
    """
    x = np.asarray(x, dtype=float)
    n = x.size
    if n < 64:
        return ()
    dt = float(np.median(np.diff(t_s)))
    y = x - x.mean()
    power = np.abs(np.fft.rfft(y * signal.windows.blackmanharris(n))) ** 2
    freq = np.fft.rfftfreq(n, dt)
    size = max(31, (power.size // 64) | 1)
    floor = ndimage.median_filter(power, size=size, mode="reflect")
    floor = np.maximum(floor, 1e-300)
    local_max = power == ndimage.maximum_filter(power, size=9, mode="reflect")
    candidates = np.flatnonzero(local_max & (power > threshold * floor))
    # at least 10 periods in the record: slower content is not told apart from drift
    candidates = candidates[(candidates >= 10) & (candidates < power.size - 1)]
    if candidates.size == 0:
        return ()
    candidates = candidates[np.argsort(power[candidates])[::-1][:max_count]]
    refined = []
    for i in candidates:
        a, b, c = np.log(power[i - 1 : i + 2] + 1e-300)
        denominator = a - 2.0 * b + c
        delta = 0.5 * (a - c) / denominator if denominator < 0 else 0.0
        refined.append((freq[i] + delta * (freq[1] - freq[0]), 10 * np.log10(power[i] / floor[i])))
    tt = np.asarray(t_s) - t_s[0]
    columns = [np.ones(n)]
    for f, _ in refined:
        columns += [np.cos(2 * np.pi * f * tt), np.sin(2 * np.pi * f * tt)]
    coef, *_ = np.linalg.lstsq(np.column_stack(columns), x, rcond=None)
    f_rev = None if rotor_speed_rad_s is None else rotor_speed_rad_s / (2 * np.pi)
    result = []
    for j, (f, snr) in enumerate(refined):
        amplitude = float(np.hypot(coef[1 + 2 * j], coef[2 + 2 * j]))
        order = None
        if f_rev is not None:
            ratio = f / f_rev
            if round(ratio) >= 1 and abs(ratio - round(ratio)) < 0.05:
                order = round(ratio)
        label = f"{order}/rev" if order is not None else f"{f:.4g} Hz"
        result.append(Harmonic(float(f), amplitude, order, label, float(snr)))
    return tuple(sorted(result, key=lambda h: h.frequency_hz))


# ----------------------------------------------------------------------------- results
@dataclass(frozen=True)
class SteadyStatistic:
    """Mean of one load over the analysis window with its uncertainty and convergence.

    Attributes
    ----------
    quantity, unit : str
        E.g. ``"cl"``, ``"-"`` or ``"lift_n"``, ``"N"``.
    mean : float
        Window mean.
    std_error : float
        Batch-means standard error of the mean.
    ci_low, ci_high : float
        Student-t confidence interval of the mean.
    confidence : float
        Its level.
    dof : int
        Degrees of freedom (batches − 1).
    std_error_iid : float
        ``s/√n``, what ignoring the autocorrelation would give.
    n_effective : float
        Effective sample size ``n/τ``.
    correlation_time_s : float
        Integrated autocorrelation time [s].
    std_dev : float
        Standard deviation of the signal in the window.
    drift : float
        Change over the window of the batch means' linear trend.
    drift_p_value : float
        p-value of that trend.
    converged : bool
    reason : str or None
        Why not converged.
    harmonics : tuple of Harmonic
    batch_means : tuple of float
        The batch means (for error propagation of combinations of loads of one run).
    """

    quantity: str
    unit: str
    mean: float
    std_error: float
    ci_low: float
    ci_high: float
    confidence: float
    dof: int
    std_error_iid: float
    n_effective: float
    correlation_time_s: float
    std_dev: float
    drift: float
    drift_p_value: float
    converged: bool
    reason: str | None
    harmonics: tuple[Harmonic, ...] = ()
    batch_means: tuple[float, ...] = field(default=(), repr=False)

    def to_dict(self) -> dict:
        out = {k: v for k, v in asdict(self).items() if k not in ("harmonics", "batch_means")}
        out["harmonics"] = [h.to_dict() for h in self.harmonics]
        return out


@dataclass(frozen=True)
class SteadyLoads:
    """Steady loads and coefficients of one run.

    Attributes
    ----------
    source : str
        The load file.
    run : RunDescription
    window_start_s, window_end_s : float
        Analysis window [s].
    transient_end_s : float
        End of the initial transient found by MSER-5 [s].
    n_samples, n_batches : int
    batch_length_s : float
    spike_times_s : tuple of float
        Times of the excluded spike samples [s].
    converged : bool
        Every load converged (see the module text).
    reason : str or None
    statistics : dict of str to SteadyStatistic
        Every entry of :data:`hqcert.aerodata.coefficients.QUANTITIES`.
    notes : tuple of str
    """

    source: str
    run: RunDescription
    window_start_s: float
    window_end_s: float
    transient_end_s: float
    n_samples: int
    n_batches: int
    batch_length_s: float
    spike_times_s: tuple[float, ...]
    converged: bool
    reason: str | None
    statistics: dict
    notes: tuple[str, ...] = ()

    def __getitem__(self, quantity: str) -> SteadyStatistic:
        return self.statistics[quantity]

    @property
    def alpha_deg(self) -> float:
        return self.run.alpha0_deg

    @property
    def beta_deg(self) -> float:
        return self.run.motion.beta_deg

    @property
    def n_spikes(self) -> int:
        return len(self.spike_times_s)

    def to_dict(self) -> dict:
        return {
            "source": self.source,
            "component": self.run.component,
            "configuration": self.run.configuration,
            "alpha_deg": self.alpha_deg,
            "beta_deg": self.beta_deg,
            "speed_m_s": self.run.speed_m_s,
            "window_start_s": self.window_start_s,
            "window_end_s": self.window_end_s,
            "transient_end_s": self.transient_end_s,
            "n_samples": self.n_samples,
            "n_batches": self.n_batches,
            "batch_length_s": self.batch_length_s,
            "n_spikes": self.n_spikes,
            "spike_times_s": list(self.spike_times_s[:50]),
            "converged": self.converged,
            "reason": self.reason,
            "notes": list(self.notes),
            "statistics": {k: v.to_dict() for k, v in self.statistics.items()},
        }


# ----------------------------------------------------------------------------- analysis
def remove_harmonics(t_s: np.ndarray, x: np.ndarray, harmonics: tuple[Harmonic, ...]):
    """``x`` minus the least-squares sinusoids at the harmonics' frequencies (mean kept)."""
    if not harmonics:
        return np.asarray(x, dtype=float)
    tt = np.asarray(t_s) - t_s[0]
    columns = [np.ones_like(tt)]
    for h in harmonics:
        columns += [
            np.cos(2 * np.pi * h.frequency_hz * tt),
            np.sin(2 * np.pi * h.frequency_hz * tt),
        ]
    design = np.column_stack(columns)
    coef, *_ = np.linalg.lstsq(design, x, rcond=None)
    return x - design[:, 1:] @ coef[1:]


def _smooth_part(t: np.ndarray, x: np.ndarray, rotor_speed_rad_s) -> np.ndarray:
    """The signal without the harmonics found in its second half (used to locate the
    transient and the correlation time, which periodic content would otherwise mislead)."""
    half = t.size // 2
    harmonics = detect_harmonics(t[half:], x[half:], rotor_speed_rad_s=rotor_speed_rad_s)
    return remove_harmonics(t, x, harmonics)


def _mser_batch(smooth: np.ndarray) -> int:
    """MSER batch length [samples]: ten correlation times of the steady second half (so that
    the truncation leaves a bias small against the standard error), between 5 and n/20."""
    tau = integrated_correlation_time(smooth[smooth.size // 2 :])
    return int(np.clip(np.ceil(MSER_CORRELATION_TIMES * tau), 5, max(5, smooth.size // 20)))


def _uniform(t: np.ndarray, signals: dict) -> tuple[np.ndarray, dict, list[str]]:
    steps = np.diff(t)
    dt = float(np.median(steps))
    if np.max(np.abs(steps - dt)) <= 1e-3 * dt:
        return t, signals, []
    grid = t[0] + dt * np.arange(int(np.floor((t[-1] - t[0]) / dt)) + 1)
    resampled = {k: np.interp(grid, t, v) for k, v in signals.items()}
    return grid, resampled, [f"non-uniform time steps: resampled to dt = {dt:.6g} s"]


def _statistic(
    quantity: str,
    unit: str,
    x: np.ndarray,
    dt: float,
    n_batches: int,
    *,
    confidence: float,
    drift_level: float,
    transient_settled: bool,
    batches_ok: bool,
    harmonics: tuple[Harmonic, ...],
    smooth: np.ndarray | None = None,
) -> SteadyStatistic:
    length = x.size // n_batches
    used = x[x.size - length * n_batches :]
    z = used.reshape(n_batches, length).mean(axis=1)
    mean = float(used.mean())
    se = float(z.std(ddof=1) / np.sqrt(n_batches))
    dof = n_batches - 1
    half = float(stats.t.ppf(0.5 + 0.5 * confidence, dof) * se)
    tau = integrated_correlation_time(
        used if smooth is None else smooth[smooth.size - length * n_batches :]
    )
    drift, p = drift_test(z)
    reasons = []
    if not transient_settled:
        reasons.append(TRANSIENT_REASON)
    if p < drift_level:
        reasons.append(
            f"{quantity} drifts by {drift:.4g} {unit} over the window (trend p = {p:.2g})"
        )
    if not batches_ok:
        reasons.append(BATCHES_REASON)
    return SteadyStatistic(
        quantity=quantity,
        unit=unit,
        mean=mean,
        std_error=se,
        ci_low=mean - half,
        ci_high=mean + half,
        confidence=confidence,
        dof=dof,
        std_error_iid=float(used.std(ddof=1) / np.sqrt(used.size)),
        n_effective=float(used.size / tau),
        correlation_time_s=float(tau * dt),
        std_dev=float(used.std(ddof=1)),
        drift=drift,
        drift_p_value=p,
        converged=not reasons,
        reason="; ".join(reasons) or None,
        harmonics=harmonics,
        batch_means=tuple(float(v) for v in z),
    )


def _batches_for(tau_samples: float, n: int) -> tuple[int, bool]:
    supported = int(n // (BATCH_CORRELATION_TIMES * tau_samples))
    return int(np.clip(supported, MIN_BATCHES, MAX_BATCHES)), supported >= MIN_BATCHES


def steady_statistic(
    t_s: np.ndarray,
    x: np.ndarray,
    *,
    quantity: str = "x",
    unit: str = "-",
    start_s: float | None = None,
    confidence: float = 0.95,
    drift_alpha: float = 0.001,
    spike_threshold: float = 6.0,
    rotor_speed_rad_s: float | None = None,
) -> SteadyStatistic:
    """The steady analysis of a single signal (spikes, MSER window, batch means, drift,
    harmonics) — :func:`steady_loads` does the same for all loads of a run together.

    Raises
    ------
    InputError
        When the analysis window holds fewer than 200 samples.
    """
    t = np.asarray(t_s, dtype=float)
    t, sig, _ = _uniform(t, {"x": np.asarray(x, dtype=float)})
    x = sig["x"]
    keep = t >= (start_s if start_s is not None else t[0])
    t, x = t[keep], x[keep]
    if x.size < MIN_WINDOW_SAMPLES:
        raise InputError(
            f"analysis window too short: {x.size} samples (at least {MIN_WINDOW_SAMPLES} needed)"
        )
    x = bridge(t, x, detect_spikes(x, spike_threshold))
    smooth = _smooth_part(t, x, rotor_speed_rad_s)
    first, at_limit = mser_truncation(smooth, batch=_mser_batch(smooth))
    t, x, smooth = t[first:], x[first:], smooth[first:]
    if x.size < MIN_WINDOW_SAMPLES:
        raise InputError(
            f"analysis window too short: {x.size} samples (at least {MIN_WINDOW_SAMPLES} needed)"
        )
    dt = float(np.median(np.diff(t)))
    n_batches, ok = _batches_for(integrated_correlation_time(smooth), x.size)
    harmonics = detect_harmonics(t, x, rotor_speed_rad_s=rotor_speed_rad_s)
    return _statistic(
        quantity,
        unit,
        x,
        dt,
        n_batches,
        confidence=confidence,
        drift_level=drift_alpha,
        transient_settled=not at_limit,
        batches_ok=ok,
        harmonics=harmonics,
        smooth=smooth,
    )


def steady_loads(
    history: LoadHistory | CoefficientHistory,
    run: RunDescription | None = None,
    *,
    confidence: float = 0.95,
    drift_alpha: float = 0.001,
    spike_threshold: float = 6.0,
    spike_window: int = 7,
) -> SteadyLoads:
    """Steady loads and coefficients of one run with uncertainty and a convergence verdict.

    Parameters
    ----------
    history : LoadHistory or CoefficientHistory
        The loads (a LoadHistory needs ``run``).
    run : RunDescription
        The run (steady; an oscillation is analysed as a mean over its window).
    confidence : float
        Level of the confidence intervals.
    drift_alpha : float
        Family-wise level of the drift test over the six loads of the run.
    spike_threshold : float
        Spike threshold in robust standard deviations.
    spike_window : int
        Running-median length for the spike detection [samples].

    Returns
    -------
    SteadyLoads

    Raises
    ------
    InputError
        Run description that does not match the file, analysis window shorter than 200
        samples.
    """
    if isinstance(history, LoadHistory):
        if run is None:
            raise InputError("steady_loads needs the run description of a LoadHistory")
        check_run_matches(history, run, min_periods=0.0)
        coefficients = coefficient_history(history, run)
    else:
        coefficients = history
        run = coefficients.run
    source = coefficients.source
    t, signals, notes = _uniform(coefficients.t_s, dict(coefficients.signals))
    start = run.analysis_start_s if run.analysis_start_s is not None else t[0]
    keep = t >= start
    t = t[keep]
    signals = {k: v[keep] for k, v in signals.items()}
    if t.size < MIN_WINDOW_SAMPLES:
        raise InputError(
            f"analysis window too short: {t.size} samples after {start:g} s (at least "
            f"{MIN_WINDOW_SAMPLES} needed)",
            file=source or None,
        )
    mask = np.zeros(t.size, dtype=bool)
    for group in (DIMENSIONAL[:3], DIMENSIONAL[3:]):  # forces, moments
        floor = 1e-9 * max(float(np.max(np.abs(signals[name]))) for name in group)
        for name in group:
            mask |= detect_spikes(signals[name], spike_threshold, spike_window, floor)
    spike_times = tuple(float(v) for v in t[mask])
    if mask.mean() > 0.2:
        notes.append(f"{mask.mean():.0%} of the samples flagged as spikes")
    signals = {k: bridge(t, v, mask) for k, v in signals.items()}
    first, settled = 0, True
    smooth = {name: _smooth_part(t, signals[name], run.rotor_speed_rad_s) for name in DIMENSIONAL}
    for name in DIMENSIONAL:
        index, at_limit = mser_truncation(smooth[name], batch=_mser_batch(smooth[name]))
        first = max(first, index)
        settled &= not at_limit
    transient_end = float(t[first])
    t = t[first:]
    signals = {k: v[first:] for k, v in signals.items()}
    smooth = {k: v[first:] for k, v in smooth.items()}
    if t.size < MIN_WINDOW_SAMPLES:
        raise InputError(
            f"analysis window too short: {t.size} samples after the transient (ends at "
            f"{transient_end:g} s; at least {MIN_WINDOW_SAMPLES} needed)",
            file=source or None,
        )
    dt = float(np.median(np.diff(t)))
    tau = max(integrated_correlation_time(smooth[name]) for name in DIMENSIONAL)
    n_batches, batches_ok = _batches_for(tau, t.size)
    length = t.size // n_batches
    t_used = t[t.size - length * n_batches :]
    level = drift_alpha / len(DIMENSIONAL)
    statistics = {}
    scale = {
        "cl": "lift_n",
        "cd": "drag_n",
        "cy": "side_n",
        "cm": "pitch_nm",
        "croll": "roll_nm",
        "cn": "yaw_nm",
    }
    for name, unit in QUANTITIES.items():
        x = signals[name][t.size - length * n_batches :]
        harmonics = detect_harmonics(t_used, x, rotor_speed_rad_s=run.rotor_speed_rad_s)
        base = scale.get(name, name)
        statistics[name] = _statistic(
            name,
            unit,
            x,
            dt,
            n_batches,
            confidence=confidence,
            drift_level=level,
            transient_settled=settled,
            batches_ok=batches_ok,
            harmonics=harmonics,
            smooth=smooth[base],
        )
    failed = []
    for n in DIMENSIONAL:
        for reason in (statistics[n].reason or "").split("; "):
            if reason and reason not in failed:
                failed.append(reason)
    return SteadyLoads(
        source=source,
        run=run,
        window_start_s=float(t_used[0]),
        window_end_s=float(t_used[-1]),
        transient_end_s=transient_end,
        n_samples=int(t_used.size),
        n_batches=n_batches,
        batch_length_s=float(length * dt),
        spike_times_s=spike_times,
        converged=not failed,
        reason="; ".join(failed) or None,
        statistics=statistics,
        notes=tuple(notes),
    )
