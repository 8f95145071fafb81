"""Frequency-domain model fidelity: Tischler mismatch cost, MUAD envelopes, Theil inequality.

Mismatch cost
-------------
Tischler's cost of one transfer function over ``n`` frequencies ``ω_i`` log-spaced over the
coherent band::

    J = (20 / n) Σ W_γ(ω_i) [W_g (Δ|H|_dB)² + W_p (Δ∠H_deg)²]

with ``W_g = 1.0`` and ``W_p = 0.01745`` (sourced) and the coherence weight
``W_γ = [1.58 (1 − exp(−γ²))]²`` (provisional). The gain and phase differences are those of
the mismatch ``H_model / H_ref``; the phase difference is made continuous along the frequency
grid, the branch fixed at the lowest grid frequency used, where it is the principal value in
[-180, 180] deg. Gain and phase differences and the coherence are interpolated linearly in
``log ω``. Verdict thresholds (provisional): ``J ≤ 50`` nearly indistinguishable, ``J_avg ≤ 100``
acceptable (the average over a model's transfer functions), a single ``J`` up to 150–200
tolerable.

MUAD envelopes
--------------
The maximum unnoticeable added dynamics boundaries on the mismatch ``H_model / H_ref`` are
given as four transfer functions ``E(s)`` (provisional: verify every coefficient). The reading
used here: the gain envelopes are the magnitude ``20 log10 |E(jω)|`` [dB] of the two gain
transfer functions, the phase envelopes the phase ``∠E(jω)`` [deg] of the two phase transfer
functions, including their ``e^(±τs)`` factors. The ``e^(±τs)`` factors change only the phase,
and the magnitude of the phase-lower transfer function is of order 10⁴, so the phase
transfer functions can only be read by their phase. Every quadratic has a positive ``s``
coefficient, so its phase at ``s = jω`` is ``atan2(b ω, c − a ω²)`` in (0, 180) deg, continuous
in ``ω``. The fits describe boundaries drawn over a limited frequency range and have no meaning
far outside it (the phase-lower fit returns towards 0 deg as ``ω → 0``, the phase-upper fit
towards 180 deg).

Theil inequality coefficient
----------------------------
``TIC = √mean((y_m − y_r)²) / (√mean(y_m²) + √mean(y_r²))``: 0 for identical signals, 1 for
signals of opposite sign; ``TIC ≤ 0.25–0.3`` is good (provisional).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from hqcert.criteria.library import Status
from hqcert.errors import InputError
from hqcert.metrics.identification import COHERENCE_MIN, coherent_band
from hqcert.validation import finite_float

_STRENGTH: dict[str, int] = {"illustrative": 0, "provisional": 1, "sourced": 2}
_RANGE_RTOL = 1e-9


@dataclass(frozen=True)
class Constant:
    """A coefficient of a fidelity metric and its status.

    Attributes
    ----------
    name : str
        Symbol.
    value : float
        Value.
    meaning : str
        What it is, with its unit.
    status : {"sourced", "provisional", "illustrative"}
    """

    name: str
    value: float
    meaning: str
    status: Status

    def to_dict(self) -> dict:
        """JSON-able dict."""
        return asdict(self)


@dataclass(frozen=True)
class Threshold:
    """Upper limit of a metric for a verdict.

    Attributes
    ----------
    verdict : str
        The verdict when the metric is at most ``limit`` (and above the previous limit).
    limit : float
        Upper limit of the metric.
    note : str
        How the source states it.
    status : {"sourced", "provisional", "illustrative"}
    """

    verdict: str
    limit: float
    note: str
    status: Status

    def to_dict(self) -> dict:
        """JSON-able dict."""
        return asdict(self)


GAIN_WEIGHT = Constant("W_g", 1.0, "gain weight on (Δ|H|_dB)² [1/dB²]", "sourced")
PHASE_WEIGHT = Constant("W_p", 0.01745, "phase weight on (Δ∠H_deg)² [1/deg²]", "sourced")
COHERENCE_COEFFICIENT = Constant(
    "c_γ", 1.58, "coherence weight W_γ = [c_γ (1 − exp(−γ²))]² [-]", "provisional"
)
COST_SCALE = 20.0
COST_THRESHOLDS = (
    Threshold("nearly indistinguishable", 50.0, "J ≤ 50", "provisional"),
    Threshold(
        "acceptable", 100.0, "J_avg ≤ 100 (average over the transfer functions)", "provisional"
    ),
    Threshold(
        "tolerable for a single transfer function",
        150.0,
        "single J up to 150–200 tolerable (lower end)",
        "provisional",
    ),
    Threshold(
        "tolerable for a single transfer function only at the upper end of 150–200",
        200.0,
        "single J up to 150–200 tolerable (upper end)",
        "provisional",
    ),
)
COST_EXCEEDED = "beyond the tolerable range"
TIC_GOOD = Threshold("good", 0.3, "TIC ≤ 0.25–0.3 good (upper end)", "provisional")


@dataclass(frozen=True)
class MuadEnvelope:
    """One MUAD boundary ``E(s) = (a s² + b s + c) / (d s² + e s + f) · e^(τ s)``.

    Attributes
    ----------
    name : str
        ``"gain upper"``, ``"gain lower"``, ``"phase upper"`` or ``"phase lower"``.
    numerator, denominator : tuple of float
        Coefficients in descending powers of ``s``.
    exponent_s : float
        ``τ`` of the factor ``e^(τ s)`` [s].
    quantity : {"gain", "phase"}
        Read as ``20 log10 |E(jω)|`` [dB] (gain) or ``∠E(jω)`` [deg] (phase).
    status : {"sourced", "provisional", "illustrative"}
    """

    name: str
    numerator: tuple[float, float, float]
    denominator: tuple[float, float, float]
    exponent_s: float
    quantity: str
    status: Status

    def evaluate(self, omega_rad_s: np.ndarray) -> np.ndarray:
        """The boundary at ``omega_rad_s`` [rad/s]: [dB] for a gain, [deg] for a phase."""
        omega = np.asarray(omega_rad_s, dtype=float)
        if self.quantity == "gain":
            s = 1j * omega
            value = np.polyval(self.numerator, s) / np.polyval(self.denominator, s)
            return 20.0 * np.log10(np.abs(value))
        phase_rad = (
            _quadratic_phase_rad(self.numerator, omega)
            - _quadratic_phase_rad(self.denominator, omega)
            + self.exponent_s * omega
        )
        return np.degrees(phase_rad)

    def to_dict(self) -> dict:
        """JSON-able dict."""
        data = asdict(self)
        data["numerator"] = list(self.numerator)
        data["denominator"] = list(self.denominator)
        return data


MUAD_ENVELOPES = tuple(
    MuadEnvelope(name, numerator, denominator, exponent_s, name.split()[0], "provisional")
    for name, numerator, denominator, exponent_s in (
        ("gain upper", (3.16, 31.61, 22.79), (1.0, 27.14, 1.84), 0.0),
        ("gain lower", (0.0955, 9.92, 2.15), (1.0, 11.6, 4.95), 0.0),
        ("phase upper", (68.89, 1100.12, -275.22), (1.0, 39.94, 9.99), 0.0059),
        ("phase lower", (475.32, 184100.0, 29456.1), (1.0, 11.66, 0.0389), -0.0072),
    )
)
MUAD_NOTE = "provisional: verify every coefficient of the MUAD envelopes against the source"
MUAD_READING = (
    "gain envelopes: 20 log10 |E(jω)| [dB]; phase envelopes: ∠E(jω) [deg], including the "
    "e^(±τs) factors; both compared with the mismatch H_model / H_ref"
)


@dataclass(frozen=True, eq=False)
class CostResult:
    """Tischler mismatch cost of one transfer function.

    Attributes
    ----------
    cost : float
        J [-].
    verdict : str
        From ``thresholds`` (``COST_EXCEEDED`` above the last one).
    omega_rad_s : numpy.ndarray
        The ``n`` cost frequencies [rad/s].
    gain_error_db : numpy.ndarray
        Δ|H| = 20 log10 |H_model / H_ref| at those frequencies [dB].
    phase_error_deg : numpy.ndarray
        Δ∠H = ∠(H_model / H_ref) [deg].
    coherence : numpy.ndarray
        γ² [-].
    coherence_weight : numpy.ndarray
        W_γ [-].
    contribution : numpy.ndarray
        Each frequency's term of J (they sum to J) [-].
    band_rad_s : tuple of float
        Frequency band of the cost [rad/s].
    band_from : str
        ``"given"`` or how the coherent band was found.
    constants : tuple of Constant
        ``W_g``, ``W_p`` and the coherence-weight coefficient.
    thresholds : tuple of Threshold
        Verdict thresholds.
    status : {"sourced", "provisional", "illustrative"}
        The weakest status of ``constants`` and ``thresholds``.
    """

    cost: float
    verdict: str
    omega_rad_s: np.ndarray
    gain_error_db: np.ndarray
    phase_error_deg: np.ndarray
    coherence: np.ndarray
    coherence_weight: np.ndarray
    contribution: np.ndarray
    band_rad_s: tuple[float, float]
    band_from: str
    constants: tuple[Constant, ...]
    thresholds: tuple[Threshold, ...]
    status: Status

    @property
    def n_points(self) -> int:
        """Number of cost frequencies."""
        return int(self.omega_rad_s.size)

    def to_dict(self) -> dict:
        """JSON-able dict."""
        return {
            "cost": self.cost,
            "verdict": self.verdict,
            "n_points": self.n_points,
            "omega_rad_s": self.omega_rad_s.tolist(),
            "gain_error_db": self.gain_error_db.tolist(),
            "phase_error_deg": self.phase_error_deg.tolist(),
            "coherence": self.coherence.tolist(),
            "coherence_weight": self.coherence_weight.tolist(),
            "contribution": self.contribution.tolist(),
            "band_rad_s": list(self.band_rad_s),
            "band_from": self.band_from,
            "constants": [constant.to_dict() for constant in self.constants],
            "thresholds": [threshold.to_dict() for threshold in self.thresholds],
            "status": self.status,
        }


@dataclass(frozen=True)
class Excursion:
    """The frequency where the mismatch is farthest beyond (or nearest to) a MUAD boundary.

    Attributes
    ----------
    bound : str
        The envelope (``"gain upper"``, ...).
    omega_rad_s : float
        Frequency [rad/s].
    excursion : float
        Distance beyond the boundary, positive outside, negative (the smallest margin) when
        inside everywhere [dB or deg, see ``unit``].
    unit : str
        ``"dB"`` or ``"deg"``.
    """

    bound: str
    omega_rad_s: float
    excursion: float
    unit: str

    def to_dict(self) -> dict:
        """JSON-able dict."""
        return asdict(self)


@dataclass(frozen=True, eq=False)
class MuadResult:
    """The mismatch ``H_model / H_ref`` against the MUAD envelopes.

    Attributes
    ----------
    omega_rad_s : numpy.ndarray
        Frequencies [rad/s].
    gain_db, phase_deg : numpy.ndarray
        Mismatch gain [dB] and continuous phase [deg].
    gain_upper_db, gain_lower_db : numpy.ndarray
        Gain envelopes [dB].
    phase_upper_deg, phase_lower_deg : numpy.ndarray
        Phase envelopes [deg].
    gain_inside, phase_inside, inside : numpy.ndarray
        Per frequency: gain, phase, both within their envelopes (boundaries included).
    worst_gain, worst_phase : Excursion
        Largest gain and phase excursions.
    envelopes : tuple of MuadEnvelope
    reading : str
        How the envelope transfer functions are read.
    status : {"sourced", "provisional", "illustrative"}
    note : str
    """

    omega_rad_s: np.ndarray
    gain_db: np.ndarray
    phase_deg: np.ndarray
    gain_upper_db: np.ndarray
    gain_lower_db: np.ndarray
    phase_upper_deg: np.ndarray
    phase_lower_deg: np.ndarray
    gain_inside: np.ndarray
    phase_inside: np.ndarray
    inside: np.ndarray
    worst_gain: Excursion
    worst_phase: Excursion
    envelopes: tuple[MuadEnvelope, ...]
    reading: str
    status: Status
    note: str

    @property
    def all_inside(self) -> bool:
        """Whether the mismatch is inside every envelope at every frequency."""
        return bool(np.all(self.inside))

    def to_dict(self) -> dict:
        """JSON-able dict."""
        return {
            "omega_rad_s": self.omega_rad_s.tolist(),
            "gain_db": self.gain_db.tolist(),
            "phase_deg": self.phase_deg.tolist(),
            "gain_upper_db": self.gain_upper_db.tolist(),
            "gain_lower_db": self.gain_lower_db.tolist(),
            "phase_upper_deg": self.phase_upper_deg.tolist(),
            "phase_lower_deg": self.phase_lower_deg.tolist(),
            "gain_inside": self.gain_inside.tolist(),
            "phase_inside": self.phase_inside.tolist(),
            "inside": self.inside.tolist(),
            "all_inside": self.all_inside,
            "worst_gain": self.worst_gain.to_dict(),
            "worst_phase": self.worst_phase.to_dict(),
            "envelopes": [envelope.to_dict() for envelope in self.envelopes],
            "reading": self.reading,
            "status": self.status,
            "note": self.note,
        }


def mismatch_cost(
    omega_rad_s,
    model,
    reference,
    coherence,
    *,
    n_points: int = 20,
    band_rad_s: tuple[float, float] | None = None,
    coherence_min: float = COHERENCE_MIN,
) -> CostResult:
    """Tischler mismatch cost J of a model frequency response against the reference.

    Parameters
    ----------
    omega_rad_s : array_like
        Frequencies of the responses [rad/s], increasing, > 0.
    model, reference : array_like of complex
        Model and reference (flight-test) frequency responses at ``omega_rad_s``, nonzero.
    coherence : array_like
        Coherence γ² of the reference identification at ``omega_rad_s`` [-], in [0, 1].
    n_points : int
        Number of cost frequencies, log-spaced over the band, >= 2.
    band_rad_s : tuple of float, optional
        Cost band [rad/s] inside ``omega_rad_s``; default the coherent band: the longest run of
        frequencies with ``coherence >= coherence_min`` (the lowest one on a tie).
    coherence_min : float
        Coherence threshold of the default band [-], ``0 < coherence_min < 1``.

    Returns
    -------
    CostResult

    Raises
    ------
    InputError
        Arrays of different shapes, non-finite or zero responses, coherence outside [0, 1],
        frequencies not increasing, a band outside the frequencies, no coherent band of two or
        more frequencies, invalid options.
    """
    omega = _frequencies(omega_rad_s)
    h_model = _complex(model, "model", omega.size)
    h_ref = _complex(reference, "reference", omega.size)
    gamma2 = _real(coherence, "coherence", omega.size)
    if np.any((gamma2 < 0.0) | (gamma2 > 1.0)):
        raise InputError("coherence must lie in [0, 1]", field="coherence")
    if isinstance(n_points, bool) or not isinstance(n_points, int | np.integer) or n_points < 2:
        raise InputError(f"must be an integer >= 2, got {n_points!r}", field="n_points")
    if band_rad_s is None:
        band, band_from = _coherent_band(omega, gamma2, coherence_min)
    else:
        band, band_from = _given_band(band_rad_s, omega), "given"

    used = slice(
        int(np.searchsorted(omega, band[0] * (1.0 + _RANGE_RTOL), side="right")) - 1,
        int(np.searchsorted(omega, band[1] * (1.0 - _RANGE_RTOL), side="left")) + 1,
    )
    log_omega = np.log(omega[used])
    points = np.geomspace(band[0], band[1], int(n_points))
    log_points = np.log(points)
    gain_db = 20.0 * (np.log10(np.abs(h_model[used])) - np.log10(np.abs(h_ref[used])))
    phase_deg = _continuous_phase_deg(np.angle(h_model[used]) - np.angle(h_ref[used]))
    gain_error = np.interp(log_points, log_omega, gain_db)
    phase_error = np.interp(log_points, log_omega, phase_deg)
    gamma2_points = np.interp(log_points, log_omega, gamma2[used])

    weight = (COHERENCE_COEFFICIENT.value * (1.0 - np.exp(-gamma2_points))) ** 2
    contribution = (
        COST_SCALE
        / points.size
        * weight
        * (GAIN_WEIGHT.value * gain_error**2 + PHASE_WEIGHT.value * phase_error**2)
    )
    cost = float(np.sum(contribution))
    constants = (GAIN_WEIGHT, PHASE_WEIGHT, COHERENCE_COEFFICIENT)
    return CostResult(
        cost=cost,
        verdict=next((t.verdict for t in COST_THRESHOLDS if cost <= t.limit), COST_EXCEEDED),
        omega_rad_s=_frozen(points),
        gain_error_db=_frozen(gain_error),
        phase_error_deg=_frozen(phase_error),
        coherence=_frozen(gamma2_points),
        coherence_weight=_frozen(weight),
        contribution=_frozen(contribution),
        band_rad_s=band,
        band_from=band_from,
        constants=constants,
        thresholds=COST_THRESHOLDS,
        status=min((item.status for item in (*constants, *COST_THRESHOLDS)), key=_STRENGTH.get),
    )


def muad_check(omega_rad_s, mismatch) -> MuadResult:
    """Check the mismatch ``H_model / H_ref`` against the MUAD envelopes (provisional).

    Parameters
    ----------
    omega_rad_s : array_like
        Frequencies [rad/s], increasing, > 0.
    mismatch : array_like of complex
        ``H_model / H_ref`` at ``omega_rad_s``, nonzero. Its phase is made continuous along
        the frequencies, the branch fixed at the lowest one (principal value there).

    Returns
    -------
    MuadResult

    Raises
    ------
    InputError
        Frequencies not increasing or not positive; a mismatch of another shape, non-finite or
        zero.
    """
    omega = _frequencies(omega_rad_s)
    ratio = _complex(mismatch, "mismatch", omega.size)
    gain_db = 20.0 * np.log10(np.abs(ratio))
    phase_deg = _continuous_phase_deg(np.angle(ratio))
    bounds = {envelope.name: envelope.evaluate(omega) for envelope in MUAD_ENVELOPES}
    gain_inside = (gain_db <= bounds["gain upper"]) & (gain_db >= bounds["gain lower"])
    phase_inside = (phase_deg <= bounds["phase upper"]) & (phase_deg >= bounds["phase lower"])
    return MuadResult(
        omega_rad_s=_frozen(omega),
        gain_db=_frozen(gain_db),
        phase_deg=_frozen(phase_deg),
        gain_upper_db=_frozen(bounds["gain upper"]),
        gain_lower_db=_frozen(bounds["gain lower"]),
        phase_upper_deg=_frozen(bounds["phase upper"]),
        phase_lower_deg=_frozen(bounds["phase lower"]),
        gain_inside=_frozen(gain_inside),
        phase_inside=_frozen(phase_inside),
        inside=_frozen(gain_inside & phase_inside),
        worst_gain=_worst(omega, gain_db, bounds, "gain", "dB"),
        worst_phase=_worst(omega, phase_deg, bounds, "phase", "deg"),
        envelopes=MUAD_ENVELOPES,
        reading=MUAD_READING,
        status="provisional",
        note=MUAD_NOTE,
    )


def theil_inequality(model, reference) -> float:
    """Theil inequality coefficient of a model time history against the reference.

    Parameters
    ----------
    model, reference : array_like
        Time histories on the same samples, in the same unit.

    Returns
    -------
    float
        TIC in [0, 1] [-]; ``TIC_GOOD`` (provisional) gives the limit of a good match.

    Raises
    ------
    InputError
        Arrays of different shapes, empty, non-finite, or both zero.
    """
    y_model = np.asarray(model, dtype=float).reshape(-1)
    y_ref = _real(reference, "reference", y_model.size)
    if y_model.size == 0 or not np.all(np.isfinite(y_model)):
        raise InputError("must be a non-empty array of finite values", field="model")
    scale = math.sqrt(np.mean(y_model**2)) + math.sqrt(np.mean(y_ref**2))
    if scale == 0.0:
        raise InputError("model and reference are both zero: TIC undefined", field="reference")
    return math.sqrt(np.mean((y_model - y_ref) ** 2)) / scale


def _worst(omega, value, bounds, quantity: str, unit: str) -> Excursion:
    """The largest distance of ``value`` beyond its upper or lower boundary."""
    beyond_upper = value - bounds[f"{quantity} upper"]
    beyond_lower = bounds[f"{quantity} lower"] - value
    beyond = np.maximum(beyond_upper, beyond_lower)
    k = int(np.argmax(beyond))
    side = "upper" if beyond_upper[k] >= beyond_lower[k] else "lower"
    return Excursion(f"{quantity} {side}", float(omega[k]), float(beyond[k]), unit)


def _quadratic_phase_rad(coefficients, omega: np.ndarray) -> np.ndarray:
    """Phase of ``a s² + b s + c`` at ``s = jω`` [rad], continuous for ``b > 0``."""
    a, b, c = coefficients
    return np.arctan2(b * omega, c - a * omega**2)


def _continuous_phase_deg(phase_rad: np.ndarray) -> np.ndarray:
    """``phase_rad`` made continuous along the grid [deg], principal value at the first point."""
    unwrapped = np.unwrap(phase_rad)
    return np.degrees(unwrapped - (unwrapped[0] - math.remainder(unwrapped[0], 2.0 * math.pi)))


def _coherent_band(omega, gamma2, coherence_min) -> tuple[tuple[float, float], str]:
    """The coherent band (:func:`hqcert.metrics.identification.coherent_band`) as the cost
    band, and how it was found; a band of fewer than two frequencies is refused."""
    threshold = finite_float(coherence_min, "coherence_min")
    if not 0.0 < threshold < 1.0:
        raise InputError(f"must satisfy 0 < value < 1, got {threshold:g}", field="coherence_min")
    band, _, _ = coherent_band(omega, gamma2, threshold)
    if band is None or band[0] == band[1]:
        raise InputError(
            f"no two adjacent frequencies with coherence >= {threshold:g}: give band_rad_s",
            field="coherence",
        )
    return band, f"coherent band: longest run with coherence >= {threshold:g}"


def _given_band(band_rad_s, omega: np.ndarray) -> tuple[float, float]:
    """``band_rad_s`` checked to be an increasing pair inside ``omega``."""
    try:
        low, high = (finite_float(value, "band_rad_s") for value in band_rad_s)
    except (TypeError, ValueError):
        raise InputError(f"must be (low, high), got {band_rad_s!r}", field="band_rad_s") from None
    inside_low = omega[0] * (1.0 - _RANGE_RTOL) <= low
    inside_high = high <= omega[-1] * (1.0 + _RANGE_RTOL)
    if not (low < high and inside_low and inside_high):
        raise InputError(
            f"must satisfy {omega[0]:.6g} <= low < high <= {omega[-1]:.6g} rad/s, got "
            f"({low:g}, {high:g})",
            field="band_rad_s",
        )
    return float(max(low, omega[0])), float(min(high, omega[-1]))


def _frequencies(omega_rad_s) -> np.ndarray:
    """Frequencies as a 1-D float array, > 0, increasing, at least two."""
    omega = np.array(omega_rad_s, dtype=float).reshape(-1)
    valid = omega.size >= 2 and np.all(np.isfinite(omega)) and omega[0] > 0.0
    if not (valid and np.all(np.diff(omega) > 0.0)):
        raise InputError(
            "must be at least two finite, positive, increasing frequencies", field="omega_rad_s"
        )
    return omega


def _complex(values, field: str, size: int) -> np.ndarray:
    """A 1-D complex array of ``size`` finite, nonzero values."""
    array = np.asarray(values, dtype=complex).reshape(-1)
    if array.size != size:
        raise InputError(f"has {array.size} values, expected {size}", field=field)
    if not np.all(np.isfinite(array) & (array != 0.0)):
        raise InputError("values must be finite and nonzero", field=field)
    return array


def _real(values, field: str, size: int) -> np.ndarray:
    """A 1-D float array of ``size`` finite values."""
    array = np.asarray(values, dtype=float).reshape(-1)
    if array.size != size:
        raise InputError(f"has {array.size} values, expected {size}", field=field)
    if not np.all(np.isfinite(array)):
        raise InputError("values must be finite", field=field)
    return array


def _frozen(array: np.ndarray) -> np.ndarray:
    """``array`` made read-only."""
    array.flags.writeable = False
    return array
