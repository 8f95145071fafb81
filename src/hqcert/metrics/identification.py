"""Frequency-response identification from input/output time histories (CIFER-style).

Method
------
Spectra, for each window length ``T_w``:

* Every record is cut into segments of ``T_w`` spread evenly from its first to its last sample,
  consecutive segments overlapping by at least the fraction ``overlap`` of a window.
  Each segment has its linear trend removed (``detrend="linear"``, default) or only its mean
  (``detrend="constant"``), then a Hann taper (``scipy.signal.get_window("hann", n)``) applied.
* The Fourier sums ``U(ω) = Σ w[n] u[n] exp(-j ω n Δt)`` (and ``Y``) are evaluated directly at the
  log-spaced analysis frequencies by a matrix product; this is the sum a chirp-z transform
  evaluates, taken at log-spaced rather than equally spaced frequencies.
* ``G_uy = Σ conj(U) Y``, ``G_uu = Σ |U|²``, ``G_yy = Σ |Y|²`` over all segments of all records;
  ``n_d`` is the number of segments. ``H = G_uy / G_uu`` (H1 estimator),
  ``γ² = |G_uy|² / (G_uu G_yy)``, random error ``ε_r = 0.74 √(1 - γ²) / (|γ| √(2 n_d))``.
* A window is used only at frequencies with at least two periods in it, ``ω ≥ 2·2π / T_w``.

Default window lengths: five lengths spread log-uniformly from ``T_min`` to ``T_max`` with
``T_max = 2·2π / ω_min`` (two periods of the lowest frequency) and
``T_min = min(20·2π / ω_max, T_max)`` (twenty periods of the highest frequency), each rounded up
to whole samples, duplicates dropped. Every window must fit twice in the shortest record, so a
record must last at least ``2 T_max``, four periods of the lowest frequency.

Composite (weighted combination of the spectral quantities): at each frequency the spectra of
window ``i`` are normalised by its own input autospectrum (``G_uu → 1``, ``G_uy → H_i``,
``G_yy → |H_i|² / γ_i²``), so that windows are weighted by their random error alone and not by
the scale of their spectra, which for a sweep depends on the window length. The normalised spectra
are averaged with weights ``w_i = 1 / ε_i²`` (zero where window ``i`` is not used), and the
composite response and coherence are those of the averaged spectra:
``H = Σ w_i H_i / Σ w_i`` and ``γ² = |H|² Σ w_i / Σ (w_i |H_i|² / γ_i²)``. The composite random
error is the inverse-variance value ``ε_r = (Σ w_i)^(-1/2)``. For the weights, ``γ²`` is clipped
to ``[1e-12, 1 - 1e-12]``.

Limitations: ``ε_r`` is the formula for independent averages. Overlapping segments are not
independent, which matters most for a sweep, whose energy at one frequency falls into a few
neighbouring segments, and the composite rule treats window estimates computed from the same data
as independent; both make ``ε_r`` optimistic (with the default settings and a stationary random
input, the observed scatter of H is about twice the window ``ε_r`` and four to five times the
composite ``ε_r``). Near the ends of a sweep, where the excitation at a frequency lasts a fraction
of a window, errors can exceed what ``γ² ≥ coherence_min`` suggests: sweep beyond the band of
interest.

The phase is made continuous along the frequency grid, the 2π branch fixed at the lowest
frequency of the coherent band (at the lowest analysis frequency when there is no coherent band),
where the phase is its principal value in [-180, 180] deg.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.lib.stride_tricks import sliding_window_view
from scipy import signal

from hqcert.errors import InputError
from hqcert.metrics.bandwidth import BandwidthResult, bandwidth
from hqcert.validation import positive_float

#: Default coherence threshold [-] of the coherent band (identification practice).
COHERENCE_MIN = 0.6

RANDOM_ERROR_FACTOR = 0.74
TAPER = "hann"
DETREND_TYPES = ("linear", "constant")
N_DEFAULT_WINDOWS = 5
PERIODS_IN_WINDOW = 2.0
SHORTEST_WINDOW_PERIODS = 20.0
MIN_SAMPLES = 16

_GRID_RTOL = 1e-6
_ROUND_TOL = 1e-6
_COHERENCE_CLIP = 1e-12
_ENERGY_RTOL = 1e-10
_RANGE_RTOL = 1e-12
_KERNEL_ELEMENTS = 2**21

Response = Callable[[np.ndarray], np.ndarray]


@dataclass(frozen=True, eq=False)
class IdentifiedResponse:
    """A frequency response identified from time histories (composite over window lengths).

    Attributes
    ----------
    omega_rad_s : numpy.ndarray
        Analysis frequencies, log-spaced [rad/s].
    response : numpy.ndarray
        Composite frequency response H (complex) [output unit / input unit].
    gain_db : numpy.ndarray
        ``20 log10 |H|`` [dB].
    phase_deg : numpy.ndarray
        Continuous phase of H [deg].
    coherence : numpy.ndarray
        Composite coherence γ² [-].
    random_error : numpy.ndarray
        Composite normalised random error ε_r [-] (σ of |H| / |H|; the phase σ is ≈ ε_r rad).
    coherent_band_rad_s : tuple of float or None
        Lowest and highest frequency [rad/s] of the contiguous run of analysis frequencies with
        γ² ≥ ``coherence_min`` (the run with the most points, the lowest one on a tie).
    coherent_band_reason : str or None
        Why ``coherent_band_rad_s`` is None; None otherwise.
    window_lengths_s : tuple of float
        Window lengths used [s], ascending.
    n_averages : tuple of int
        Number of segments n_d per window length, over all records.
    window_response : numpy.ndarray
        H per window, shape (n_windows, n_omega); NaN where the window is not used.
    window_coherence : numpy.ndarray
        γ² per window, same shape; NaN where the window is not used.
    window_random_error : numpy.ndarray
        ε_r per window, same shape; NaN where the window is not used.
    settings : dict
        Settings and data description (JSON-able).
    """

    omega_rad_s: np.ndarray
    response: np.ndarray
    gain_db: np.ndarray
    phase_deg: np.ndarray
    coherence: np.ndarray
    random_error: np.ndarray
    coherent_band_rad_s: tuple[float, float] | None
    coherent_band_reason: str | None
    window_lengths_s: tuple[float, ...]
    n_averages: tuple[int, ...]
    window_response: np.ndarray
    window_coherence: np.ndarray
    window_random_error: np.ndarray
    settings: dict

    def coherent_mask(self, coherence_min: float | None = None) -> np.ndarray:
        """Boolean mask of the analysis frequencies with γ² ≥ ``coherence_min``.

        Parameters
        ----------
        coherence_min : float, optional
            Coherence threshold [-]; default the ``coherence_min`` used by :func:`identify`.
        """
        if coherence_min is None:
            coherence_min = self.settings["coherence_min"]
        return self.coherence >= _fraction(coherence_min, "coherence_min")

    def as_callable(self) -> Response:
        """The response as a vectorised ``response(omega_rad_s) -> complex ndarray``.

        Gain [dB] and continuous phase are interpolated linearly in ``log(omega)`` between the
        analysis frequencies, so that the result can be passed to
        :func:`hqcert.metrics.bandwidth.bandwidth` with a band inside the identified range.

        Raises
        ------
        InputError
            (When called) a frequency outside ``[omega_rad_s[0], omega_rad_s[-1]]``.
        """
        log_omega = np.log(self.omega_rad_s)
        gain_db = self.gain_db
        phase_rad = np.radians(self.phase_deg)
        low, high = float(self.omega_rad_s[0]), float(self.omega_rad_s[-1])

        def response(omega_rad_s: np.ndarray) -> np.ndarray:
            omega = np.asarray(omega_rad_s, dtype=float)
            inside = (omega >= low * (1.0 - _RANGE_RTOL)) & (omega <= high * (1.0 + _RANGE_RTOL))
            if not np.all(inside):
                raise InputError(
                    f"frequencies must lie in the identified range [{low:.6g}, {high:.6g}] rad/s",
                    field="omega_rad_s",
                )
            x = np.log(np.clip(omega, low, high))
            gain = 10.0 ** (np.interp(x, log_omega, gain_db) / 20.0)
            return gain * np.exp(1j * np.interp(x, log_omega, phase_rad))

        return response

    def to_frd(self):
        """The composite response as a python-control ``FrequencyResponseData`` [rad/s]."""
        import control

        return control.frd(self.response, self.omega_rad_s)

    def to_frame(self):
        """Columns ``omega_rad_s``, ``gain_db``, ``phase_deg``, ``coherence``,
        ``random_error`` of the composite response."""
        import pandas as pd

        return pd.DataFrame(
            {
                "omega_rad_s": self.omega_rad_s,
                "gain_db": self.gain_db,
                "phase_deg": self.phase_deg,
                "coherence": self.coherence,
                "random_error": self.random_error,
            }
        )

    def plot(self, ax=None):
        """Gain, phase and coherence on three axes (``ax`` three axes or None); returns them."""
        from hqcert import plots

        return plots.identified(self, ax)

    def to_dict(self) -> dict:
        """JSON-able dict; non-finite values become None, H is given by gain and phase."""
        return {
            "omega_rad_s": _json_list(self.omega_rad_s),
            "gain_db": _json_list(self.gain_db),
            "phase_deg": _json_list(self.phase_deg),
            "coherence": _json_list(self.coherence),
            "random_error": _json_list(self.random_error),
            "coherent_band_rad_s": (
                None if self.coherent_band_rad_s is None else list(self.coherent_band_rad_s)
            ),
            "coherent_band_reason": self.coherent_band_reason,
            "window_lengths_s": list(self.window_lengths_s),
            "n_averages": list(self.n_averages),
            "window_coherence": _json_list(self.window_coherence),
            "window_random_error": _json_list(self.window_random_error),
            "settings": dict(self.settings),
        }


def identify(
    t_s,
    u,
    y,
    *,
    omega_min_rad_s: float,
    omega_max_rad_s: float,
    window_lengths_s=None,
    overlap: float = 0.8,
    n_omega: int = 200,
    coherence_min: float = COHERENCE_MIN,
    detrend: str = "linear",
) -> IdentifiedResponse:
    """Identify the frequency response from input ``u`` to output ``y`` (see module docstring).

    Parameters
    ----------
    t_s : array_like or list of array_like
        Uniform time grid [s]: one grid shared by all records, or one grid per record.
    u, y : array_like or list of array_like
        Input and output time histories (trim removed), one 1-D array per record; a list of
        arrays gives several records of the same axis, whose segments are averaged together.
    omega_min_rad_s, omega_max_rad_s : float
        Analysis range [rad/s], ``0 < omega_min < omega_max <`` Nyquist ``π / Δt``.
    window_lengths_s : sequence of float, optional
        Window lengths [s]; default five lengths (see module docstring). The longest must hold
        two periods of ``omega_min``; each must hold two periods of ``omega_max`` and fit twice in
        the shortest record.
    overlap : float
        Fraction of a window shared by consecutive segments, ``0 <= overlap < 1``.
    n_omega : int
        Number of log-spaced analysis frequencies, >= 2.
    coherence_min : float
        Coherence threshold [-] defining the coherent band, ``0 < coherence_min < 1``.
    detrend : {"linear", "constant"}
        Remove the linear trend or only the mean of each segment.

    Returns
    -------
    IdentifiedResponse

    Raises
    ------
    InputError
        Records of different lengths, too short, not finite or on a non-uniform grid; an
        analysis range outside (0, Nyquist); records too short for ``omega_min``; invalid window
        lengths or options; an input or output with no energy.
    """
    us = _records(u, "u")
    ys = _records(y, "y")
    ts = _records(t_s, "t_s")
    if len(ys) != len(us):
        raise InputError(f"u has {len(us)} records but y has {len(ys)}", field="y")
    if len(ts) == 1:
        ts = ts * len(us)
    elif len(ts) != len(us):
        raise InputError(f"t_s has {len(ts)} grids for {len(us)} records", field="t_s")
    if detrend not in DETREND_TYPES:
        raise InputError(
            f"detrend must be one of {DETREND_TYPES}, got {detrend!r}", field="detrend"
        )
    dt = _check_records(ts, us, ys)
    for name, records in (("u", us), ("y", ys)):
        _check_energy(records, name, detrend)

    omega_min = positive_float(omega_min_rad_s, "omega_min_rad_s")
    omega_max = positive_float(omega_max_rad_s, "omega_max_rad_s")
    nyquist = math.pi / dt
    if not omega_min < omega_max < nyquist:
        raise InputError(
            f"need 0 < omega_min < omega_max < Nyquist = {nyquist:.6g} rad/s (sample interval "
            f"{dt:g} s), got ({omega_min:g}, {omega_max:g}) rad/s",
            field="omega_max_rad_s",
        )
    overlap = positive_float(overlap, "overlap", allow_zero=True)
    if overlap >= 1.0:
        raise InputError(f"overlap must satisfy 0 <= overlap < 1, got {overlap}", field="overlap")
    if isinstance(n_omega, bool) or not isinstance(n_omega, int | np.integer) or n_omega < 2:
        raise InputError(f"n_omega must be an integer >= 2, got {n_omega!r}", field="n_omega")
    coherence_min = _fraction(coherence_min, "coherence_min")

    n_shortest = min(record.size for record in us)
    lengths = _window_samples(window_lengths_s, dt, omega_min, omega_max, n_shortest)
    omega = np.geomspace(omega_min, omega_max, int(n_omega))

    shape = (lengths.size, omega.size)
    window_response = np.full(shape, np.nan, dtype=complex)
    window_coherence = np.full(shape, np.nan)
    weights = np.zeros(shape)
    n_averages = []
    for i, length in enumerate(lengths):
        used = omega * length * dt >= 2.0 * math.pi * PERIODS_IN_WINDOW * (1.0 - _ROUND_TOL)
        step = max(1, round(length * (1.0 - overlap)))
        g_uu, g_yy, g_uy, n_d = _spectra(us, ys, int(length), step, dt, omega[used], detrend)
        coherence = np.clip(np.abs(g_uy) ** 2 / (g_uu * g_yy), 0.0, 1.0)
        window_response[i, used] = g_uy / g_uu
        window_coherence[i, used] = coherence
        weights[i, used] = 1.0 / _random_error(coherence, n_d) ** 2
        n_averages.append(n_d)

    used_response = np.where(weights > 0.0, window_response, 0.0)
    clipped = np.clip(np.nan_to_num(window_coherence), _COHERENCE_CLIP, 1.0 - _COHERENCE_CLIP)
    total = weights.sum(axis=0)
    response = (weights * used_response).sum(axis=0) / total
    output_spectrum = (weights * np.abs(used_response) ** 2 / clipped).sum(axis=0) / total
    coherence = np.clip(np.abs(response) ** 2 / output_spectrum, 0.0, 1.0)
    random_error = 1.0 / np.sqrt(total)
    window_random_error = np.full(shape, np.nan)
    window_random_error[weights > 0.0] = 1.0 / np.sqrt(weights[weights > 0.0])

    band, reason, anchor = coherent_band(omega, coherence, coherence_min)
    phase_rad = np.unwrap(np.angle(response))
    phase_rad -= (
        2.0 * math.pi * np.round((phase_rad[anchor] - np.angle(response[anchor])) / (2.0 * math.pi))
    )

    settings = {
        "omega_min_rad_s": omega_min,
        "omega_max_rad_s": omega_max,
        "n_omega": int(n_omega),
        "overlap": overlap,
        "coherence_min": coherence_min,
        "detrend": detrend,
        "taper": TAPER,
        "window_lengths": "default" if window_lengths_s is None else "given",
        "estimator": "H1",
        "composite": "input-normalised spectra weighted by 1 / random_error^2",
        "sample_interval_s": dt,
        "n_records": len(us),
        "record_lengths_s": [record.size * dt for record in us],
    }
    return IdentifiedResponse(
        omega_rad_s=_frozen(omega),
        response=_frozen(response),
        gain_db=_frozen(20.0 * np.log10(np.abs(response))),
        phase_deg=_frozen(np.degrees(phase_rad)),
        coherence=_frozen(coherence),
        random_error=_frozen(random_error),
        coherent_band_rad_s=band,
        coherent_band_reason=reason,
        window_lengths_s=tuple(float(length * dt) for length in lengths),
        n_averages=tuple(n_averages),
        window_response=_frozen(window_response),
        window_coherence=_frozen(window_coherence),
        window_random_error=_frozen(window_random_error),
        settings=settings,
    )


def check_band(identified: IdentifiedResponse, omega_list) -> list[str]:
    """Reasons for every frequency of ``omega_list`` outside the coherent band.

    Parameters
    ----------
    identified : IdentifiedResponse
    omega_list : iterable of float
        Frequencies to check [rad/s], e.g. ω180 and 2·ω180 of a bandwidth result.

    Returns
    -------
    list of str
        One reason per frequency outside the coherent band; empty when all are inside.
    """
    band = identified.coherent_band_rad_s
    threshold = identified.settings["coherence_min"]
    reasons = []
    for value in omega_list:
        omega = positive_float(value, "omega_list")
        if band is None:
            reasons.append(
                f"omega = {omega:.6g} rad/s: no coherent band ({identified.coherent_band_reason})"
            )
        elif not band[0] <= omega <= band[1]:
            reasons.append(
                f"omega = {omega:.6g} rad/s is outside the coherent band [{band[0]:.6g}, "
                f"{band[1]:.6g}] rad/s (coherence >= {threshold:g})"
            )
    return reasons


def bandwidth_of_identified(
    identified: IdentifiedResponse,
    *,
    response_type: str = "rate",
    integrate: bool = False,
    phase_delay_method: str = "two_point",
) -> tuple[BandwidthResult | None, tuple[str, ...]]:
    """ADS-33E bandwidth of an identified attitude response over its coherent band, with flags.

    The bandwidth is searched over the coherent band only; the flags say where the data do not
    support it: no coherent band (no bandwidth), ω180 not reached inside the band, or ω180 or
    2ω180 outside it (:func:`check_band`).

    Parameters
    ----------
    identified : IdentifiedResponse
        Attitude response (or rate response with ``integrate``).
    response_type : {"rate", "acah"}
        Bandwidth rule of :func:`hqcert.metrics.bandwidth.bandwidth`.
    integrate : bool
        The response is a rate: integrate it (×1/s) to the attitude.
    phase_delay_method : {"two_point", "fit"}
        τp method of :func:`hqcert.metrics.bandwidth.bandwidth`.

    Returns
    -------
    tuple
        ``(BandwidthResult or None, flags)``; None when there is no coherent band.
    """
    if identified.coherent_band_rad_s is None:
        return None, ("no coherent band",)
    metric = bandwidth(
        identified.as_callable(),
        response_type=response_type,
        integrate=integrate,
        band_rad_s=identified.coherent_band_rad_s,
        phase_delay_method=phase_delay_method,
    )
    marks = [] if metric.omega_180_rad_s is None else [metric.omega_180_rad_s]
    flags = check_band(identified, [*marks, *(2.0 * w for w in marks)])
    if metric.omega_180_rad_s is None:
        flags.append("omega_180 not reached inside the coherent band")
    return metric, tuple(flags)


def _spectra(us, ys, length: int, step: int, dt: float, omega: np.ndarray, detrend: str):
    """Summed G_uu, G_yy, G_uy at ``omega`` over all segments of all records, and their number."""
    segments_u, segments_y = [], []
    for u, y in zip(us, ys, strict=True):
        n_segments = 1 + -(-(u.size - length) // step)
        starts = np.round(np.linspace(0, u.size - length, n_segments)).astype(int)
        segments_u.append(sliding_window_view(u, length)[starts])
        segments_y.append(sliding_window_view(y, length)[starts])
    segments_u = signal.detrend(np.concatenate(segments_u), type=detrend, axis=-1)
    segments_y = signal.detrend(np.concatenate(segments_y), type=detrend, axis=-1)
    taper = signal.get_window(TAPER, length)
    time_s = dt * np.arange(length)
    g_uu = np.empty(omega.size)
    g_yy = np.empty(omega.size)
    g_uy = np.empty(omega.size, dtype=complex)
    chunk = max(1, _KERNEL_ELEMENTS // length)
    for start in range(0, omega.size, chunk):
        part = slice(start, start + chunk)
        kernel = taper * np.exp(-1j * np.outer(omega[part], time_s))
        fourier_u = segments_u @ kernel.T
        fourier_y = segments_y @ kernel.T
        g_uu[part] = np.sum(np.abs(fourier_u) ** 2, axis=0)
        g_yy[part] = np.sum(np.abs(fourier_y) ** 2, axis=0)
        g_uy[part] = np.sum(np.conj(fourier_u) * fourier_y, axis=0)
    return g_uu, g_yy, g_uy, segments_u.shape[0]


def _random_error(coherence: np.ndarray, n_averages: int) -> np.ndarray:
    """Normalised random error ε_r, with γ² clipped away from 0 and 1."""
    gamma2 = np.clip(coherence, _COHERENCE_CLIP, 1.0 - _COHERENCE_CLIP)
    return RANDOM_ERROR_FACTOR * np.sqrt((1.0 - gamma2) / gamma2) / math.sqrt(2.0 * n_averages)


def coherent_band(
    omega_rad_s: np.ndarray, coherence: np.ndarray, coherence_min: float = COHERENCE_MIN
) -> tuple[tuple[float, float] | None, str | None, int]:
    """The coherent band: the longest run of consecutive frequencies with γ² ≥ ``coherence_min``
    (the lowest one on a tie).

    Parameters
    ----------
    omega_rad_s : numpy.ndarray
        Ascending frequencies [rad/s].
    coherence : numpy.ndarray
        Coherence γ² [-] at those frequencies.
    coherence_min : float
        Threshold [-].

    Returns
    -------
    band : (float, float) or None
        First and last frequency of the run [rad/s] (equal for a run of one); None without one.
    reason : str or None
        Why there is no band.
    start : int
        Index of the run's first frequency (0 without a band).
    """
    edges = np.flatnonzero(np.diff(np.concatenate(([0], coherence >= coherence_min, [0]))))
    starts, stops = edges[::2], edges[1::2] - 1
    if starts.size == 0:
        reason = (
            f"no analysis frequency has coherence >= {coherence_min:g} "
            f"(highest {float(np.max(coherence)):.3g})"
        )
        return None, reason, 0
    k = int(np.argmax(stops - starts))
    band = (float(omega_rad_s[starts[k]]), float(omega_rad_s[stops[k]]))
    return band, None, int(starts[k])


def _window_samples(window_lengths_s, dt, omega_min, omega_max, n_shortest) -> np.ndarray:
    """Window lengths in samples, ascending and distinct, checked against the records."""
    longest_s = PERIODS_IN_WINDOW * 2.0 * math.pi / omega_min
    if window_lengths_s is None:
        if n_shortest * dt < 2.0 * longest_s * (1.0 - _ROUND_TOL):
            raise InputError(
                f"record too short for omega_min = {omega_min:g} rad/s: the shortest record lasts "
                f"{n_shortest * dt:.6g} s, it must last at least {2.0 * longest_s:.6g} s (four "
                "periods of omega_min: the longest window holds two periods and fits twice)",
                field="u",
            )
        shortest_s = min(SHORTEST_WINDOW_PERIODS * 2.0 * math.pi / omega_max, longest_s)
        requested_s = np.geomspace(shortest_s, longest_s, N_DEFAULT_WINDOWS)
    else:
        try:
            requested_s = np.asarray(window_lengths_s, dtype=float).reshape(-1)
        except (TypeError, ValueError):
            raise InputError(
                f"window lengths must be numbers, got {window_lengths_s!r}",
                field="window_lengths_s",
            ) from None
        if requested_s.size == 0 or not np.all(np.isfinite(requested_s) & (requested_s > 0)):
            raise InputError(
                f"window lengths must be finite and > 0 s, got {window_lengths_s!r}",
                field="window_lengths_s",
            )
        if np.max(requested_s) < longest_s * (1.0 - _ROUND_TOL):
            raise InputError(
                f"the longest window must hold two periods of omega_min = {omega_min:g} rad/s: "
                f"at least {longest_s:.6g} s, got {np.max(requested_s):.6g} s",
                field="window_lengths_s",
            )
        shortest_s = PERIODS_IN_WINDOW * 2.0 * math.pi / omega_max
        if np.min(requested_s) < shortest_s * (1.0 - _ROUND_TOL):
            raise InputError(
                f"window {np.min(requested_s):.6g} s is never used: a window must hold two periods "
                f"of omega_max = {omega_max:g} rad/s, at least {shortest_s:.6g} s",
                field="window_lengths_s",
            )
    lengths = np.unique(np.ceil(requested_s / dt - _ROUND_TOL).astype(int))
    if 2 * lengths[-1] > n_shortest:
        raise InputError(
            f"window {lengths[-1] * dt:.6g} s does not fit twice in the shortest record "
            f"({n_shortest * dt:.6g} s)",
            field="window_lengths_s",
        )
    return lengths


def _records(value, name: str) -> list[np.ndarray]:
    """``value`` as a list of 1-D float arrays: one record, or a list/tuple of records."""
    if isinstance(value, list | tuple) and value and all(np.ndim(v) == 1 for v in value):
        items = list(value)
    else:
        items = [value]
    records = []
    for item in items:
        try:
            record = np.asarray(item, dtype=float)
        except (TypeError, ValueError):
            raise InputError(f"{name} must be numeric arrays", field=name) from None
        if record.ndim != 1:
            raise InputError(
                f"{name} must be a 1-D array or a list of 1-D arrays, got shape {record.shape}",
                field=name,
            )
        records.append(record)
    return records


def _check_records(ts, us, ys) -> float:
    """Check lengths, finiteness and uniform grids; return the common sample interval [s]."""
    intervals = []
    for k, (t, u, y) in enumerate(zip(ts, us, ys, strict=True)):
        label = f"record {k}: " if len(us) > 1 else ""
        if not t.size == u.size == y.size:
            raise InputError(
                f"{label}t_s, u and y must have the same length, got {t.size}, {u.size}, {y.size}",
                field="u",
            )
        if t.size < MIN_SAMPLES:
            raise InputError(
                f"{label}at least {MIN_SAMPLES} samples needed, got {t.size}", field="t_s"
            )
        for name, values in (("t_s", t), ("u", u), ("y", y)):
            bad = np.flatnonzero(~np.isfinite(values))
            if bad.size:
                raise InputError(
                    f"{label}{name} has {bad.size} non-finite values (first at index {bad[0]})",
                    field=name,
                )
        dt = (t[-1] - t[0]) / (t.size - 1)
        deviation = float(np.max(np.abs(np.diff(t) - dt)))
        if not dt > 0.0 or deviation > _GRID_RTOL * dt:
            raise InputError(
                f"{label}t_s must be increasing with a uniform step (mean step {dt:.6g} s, "
                f"largest deviation {deviation:.3g} s)",
                field="t_s",
            )
        intervals.append(dt)
    if max(intervals) - min(intervals) > _GRID_RTOL * min(intervals):
        raise InputError(
            f"records must share one sample interval, got {min(intervals):.9g} to "
            f"{max(intervals):.9g} s",
            field="t_s",
        )
    return float(np.mean(intervals))


def _check_energy(records, name: str, detrend: str) -> None:
    """InputError when a record is zero after removing its trend (or mean)."""
    for k, record in enumerate(records):
        residual = signal.detrend(record, type=detrend)
        if not np.max(np.abs(residual)) > _ENERGY_RTOL * np.max(np.abs(record)):
            label = f"record {k}: " if len(records) > 1 else ""
            removed = "linear trend" if detrend == "linear" else "mean"
            raise InputError(
                f"{label}{name} has no energy after removing its {removed}", field=name
            )


def _fraction(value, field: str) -> float:
    """``value`` as a float strictly between 0 and 1, else InputError."""
    number = positive_float(value, field)
    if number >= 1.0:
        raise InputError(f"must satisfy 0 < value < 1, got {number:g}", field=field)
    return number


def _frozen(array: np.ndarray) -> np.ndarray:
    """``array`` made read-only."""
    array.flags.writeable = False
    return array


def _json_list(array: np.ndarray) -> list:
    """Nested list of floats with non-finite values as None."""
    values = np.asarray(array, dtype=float)
    return np.where(np.isfinite(values), values, None).tolist()
