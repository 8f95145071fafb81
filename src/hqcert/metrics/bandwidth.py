"""ADS-33E bandwidth and phase delay of an attitude frequency response.

Definitions (ADS-33E-PRF, section 3.3 and figure 2):

* ``omega_180``: lowest frequency in the search band where the continuous attitude phase reaches
  -180 deg.
* ``omega_bw_phase``: lowest frequency where the phase is -135 deg (45 deg phase margin).
* ``omega_bw_gain``: lowest frequency below ``omega_180`` where the gain is 6 dB above the gain at
  ``omega_180`` (6 dB gain margin).
* Rate response types: ``omega_bw = min(omega_bw_gain, omega_bw_phase)``. Attitude-command /
  attitude-hold (ACAH): ``omega_bw = omega_bw_phase``, and the response is flagged PIO-susceptible
  when ``omega_bw_gain < omega_bw_phase``.
* Phase delay ``tau_p = delta_phi_2w180 / (2 omega_180)`` with
  ``delta_phi_2w180 = -180 deg - phi(2 omega_180)`` in radians.

The phase is made continuous from a known low-frequency value: the response is evaluated on a
log-spaced grid, the 2π branch of the lowest grid point is the one closest to the reference phase,
and the phase is unwrapped along the grid. Crossings are refined by root finding between grid
points, where the continuous phase is the phase at the left grid point plus
``angle(H(omega) / H(omega_left))``.

One engine computes these numbers on every path: :func:`bandwidth` is a batch of one of
:mod:`hqcert.metrics._batch_bandwidth` (the Monte Carlo's), and the response of a
:class:`~hqcert.model.linear.LinearModel` channel is evaluated by the batched channel model.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import control
import numpy as np

from hqcert.axes import DEFAULT_BAND_RAD_S, RESPONSE_TYPES
from hqcert.errors import InputError
from hqcert.metrics import _batch_reasons as R
from hqcert.metrics._batch_bandwidth import (
    _MAX_GRID_STEP_RAD,
    DEFAULT_LOW_FREQUENCY_PHASE_DEG,
    GAIN_MARGIN_DB,
    PHASE_MARGIN_DEG,
    AttitudeResponses,
    OneResponse,
    batch_bandwidth,
)
from hqcert.metrics._channel_plan import attitude_axes
from hqcert.metrics.threads import one_blas_thread
from hqcert.model.linear import ChannelResponse
from hqcert.model.linear_batch import LinearModelBatch
from hqcert.validation import finite_float

__all__ = [
    "DEFAULT_BAND_RAD_S",
    "DEFAULT_LOW_FREQUENCY_PHASE_DEG",
    "GAIN_MARGIN_DB",
    "PHASE_MARGIN_DEG",
    "BandwidthResult",
    "bandwidth",
]

PHASE_DELAY_METHODS = ("two_point", "fit")
#: Points of the least-squares phase line of the "fit" phase delay.
_FIT_POINTS = 1001
#: The quantities whose reasons make up a result's ``reason``, in order.
_REASON_ORDER = (
    "omega_bw_phase_rad_s",
    "omega_180_rad_s",
    "omega_bw_gain_rad_s",
    "tau_p_s",
    "omega_bw_rad_s",
)

Response = Callable[[np.ndarray], np.ndarray]


@dataclass(frozen=True, eq=False)
class BandwidthResult:
    """Bandwidth and phase delay of one attitude response.

    Attributes
    ----------
    omega_bw_rad_s : float or None
        Bandwidth ω_BW [rad/s] for the response type; None when undefined (see ``reason``).
    omega_bw_phase_rad_s : float or None
        Phase bandwidth, where the phase is -135 deg [rad/s].
    omega_bw_gain_rad_s : float or None
        Gain bandwidth, where the gain is 6 dB above the gain at ω180 [rad/s].
    omega_180_rad_s : float or None
        Lowest frequency where the phase is -180 deg [rad/s].
    tau_p_s : float or None
        Phase delay τp [s].
    limited_by : {"phase", "gain"} or None
        Which bandwidth sets ω_BW; None when ω_BW is undefined.
    reason : str or None
        Why one or more quantities are undefined; None when all are defined.
    response_type : {"rate", "acah"}
        Response type the bandwidth rule was applied for.
    pio_susceptible : bool
        ACAH only: True when ω_BW,gain < ω_BW,phase. Always False for rate responses.
    phase_delay_method : {"two_point", "fit"}
        How τp was computed.
    band_rad_s : tuple of float
        Search band ``(omega_min, omega_max)`` [rad/s].
    omega_rad_s : numpy.ndarray
        Frequency grid [rad/s].
    gain_db : numpy.ndarray
        Gain on the grid [dB].
    phase_deg : numpy.ndarray
        Continuous phase on the grid [deg].
    """

    omega_bw_rad_s: float | None
    omega_bw_phase_rad_s: float | None
    omega_bw_gain_rad_s: float | None
    omega_180_rad_s: float | None
    tau_p_s: float | None
    limited_by: str | None
    reason: str | None
    response_type: str
    pio_susceptible: bool
    phase_delay_method: str
    band_rad_s: tuple[float, float]
    omega_rad_s: np.ndarray
    gain_db: np.ndarray
    phase_deg: np.ndarray

    def to_dict(self) -> dict:
        """Scalar results as a JSON-able dict (the grid arrays are left out)."""
        return {
            "omega_bw_rad_s": self.omega_bw_rad_s,
            "omega_bw_phase_rad_s": self.omega_bw_phase_rad_s,
            "omega_bw_gain_rad_s": self.omega_bw_gain_rad_s,
            "omega_180_rad_s": self.omega_180_rad_s,
            "tau_p_s": self.tau_p_s,
            "limited_by": self.limited_by,
            "reason": self.reason,
            "response_type": self.response_type,
            "pio_susceptible": self.pio_susceptible,
            "phase_delay_method": self.phase_delay_method,
            "band_rad_s": list(self.band_rad_s),
        }

    def to_frame(self):
        """The Bode curves: columns ``omega_rad_s``, ``gain_db``, ``phase_deg``."""
        import pandas as pd

        return pd.DataFrame(
            {"omega_rad_s": self.omega_rad_s, "gain_db": self.gain_db, "phase_deg": self.phase_deg}
        )

    def plot(self, ax=None):
        """Bode curves with ω_BW,phase, ω_BW,gain and ω180 marked; ``ax`` a pair of axes
        (gain, phase) or None for a new figure. Returns the two axes."""
        from hqcert import plots

        return plots.bandwidth(self, ax)


@one_blas_thread
def bandwidth(
    response,
    *,
    response_type: str = "rate",
    delay_s: float = 0.0,
    integrate: bool = False,
    band_rad_s=DEFAULT_BAND_RAD_S,
    n_grid: int = 2000,
    low_frequency_phase_deg: float | None = None,
    phase_delay_method: str = "two_point",
) -> BandwidthResult:
    """ADS-33E bandwidth and phase delay of an attitude frequency response.

    Parameters
    ----------
    response : callable or control.TransferFunction or control.StateSpace
        Attitude response: a vectorised ``response(omega_rad_s) -> complex ndarray``, or a
        continuous-time SISO system evaluated at ``s = j omega``.
    response_type : {"rate", "acah"}
        Rate-command or attitude-command / attitude-hold response type.
    delay_s : float
        Extra pure time delay [s], applied exactly as ``exp(-j omega delay_s)``.
    integrate : bool
        Multiply the response by ``1 / (j omega)`` (turns a rate response into an attitude
        response).
    band_rad_s : tuple of float
        Search band ``(omega_min, omega_max)`` [rad/s], ``0 < omega_min < omega_max``.
    n_grid : int
        Number of log-spaced grid points over the band.
    low_frequency_phase_deg : float, optional
        Reference phase [deg] selecting the 2π branch at ``omega_min``; default -90 for "rate",
        0 for "acah".
    phase_delay_method : {"two_point", "fit"}
        "two_point": τp from the phase at ω180 and 2ω180. "fit": τp = -slope / 2 of the
        least-squares line through the phase [rad] versus omega [rad/s] on [ω180, 2ω180]; both
        give τ/2 for ``exp(-τ s) / s``.

    Returns
    -------
    BandwidthResult

    Raises
    ------
    InputError
        Invalid delay, band, grid size, option, non-SISO or discrete-time system, or a response
        that is not finite and nonzero on the grid or whose phase changes too fast to unwrap.
    """
    if response_type not in RESPONSE_TYPES:
        raise InputError(
            f"response type must be one of {RESPONSE_TYPES}, got {response_type!r}",
            field="response_type",
        )
    if phase_delay_method not in PHASE_DELAY_METHODS:
        raise InputError(
            f"phase delay method must be one of {PHASE_DELAY_METHODS}, got {phase_delay_method!r}",
            field="phase_delay_method",
        )
    delay_s = finite_float(delay_s, "delay_s")
    if delay_s < 0.0:
        raise InputError(f"delay must be >= 0 s, got {delay_s}", field="delay_s")
    band = _band(band_rad_s)
    if isinstance(n_grid, bool) or not isinstance(n_grid, int | np.integer) or n_grid < 2:
        raise InputError(f"n_grid must be an integer >= 2, got {n_grid!r}", field="n_grid")
    if low_frequency_phase_deg is None:
        low_frequency_phase_deg = DEFAULT_LOW_FREQUENCY_PHASE_DEG[response_type]
    reference_deg = finite_float(low_frequency_phase_deg, "low_frequency_phase_deg")

    responses, a = _responses(response, delay_s, integrate)
    n_pairs = len(responses.loop.pairs) if isinstance(responses, AttitudeResponses) else 1
    values, codes, curves = batch_bandwidth(
        responses,
        [response_type] * n_pairs,
        band,
        int(n_grid),
        reference_phase_deg=[reference_deg] * n_pairs,
    )
    values, codes = values[a], codes[a]
    _refuse_unusable(int(codes["omega_180_rad_s"][0]), curves, a)

    def number(quantity: str) -> float | None:
        value = float(values[quantity][0])
        return value if math.isfinite(value) else None

    omega_180, tau_p = number("omega_180_rad_s"), number("tau_p_s")
    if tau_p is not None and phase_delay_method == "fit":
        omega = np.linspace(omega_180, 2.0 * omega_180, _FIT_POINTS)[None, :]
        phase = curves.phase_at(omega, np.full(_FIT_POINTS, a), responses)[0]
        tau_p = float(-np.polyfit(omega[0], phase, 1)[0] / 2.0)
    reasons = dict.fromkeys(
        R.REASONS[int(codes[q][0])] for q in _REASON_ORDER if codes[q][0] != R.DEFINED
    )
    return BandwidthResult(
        omega_bw_rad_s=number("omega_bw_rad_s"),
        omega_bw_phase_rad_s=number("omega_bw_phase_rad_s"),
        omega_bw_gain_rad_s=number("omega_bw_gain_rad_s"),
        omega_180_rad_s=omega_180,
        tau_p_s=tau_p,
        limited_by=str(values["limited_by"][0]) or None,
        reason="; ".join(reasons) or None,
        response_type=response_type,
        pio_susceptible=bool(values["pio_susceptible"][0]),
        phase_delay_method=phase_delay_method,
        band_rad_s=band,
        omega_rad_s=curves.grid,
        gain_db=curves.gain_db[a, 0],
        phase_deg=np.degrees(curves.phase[a, 0]),
    )


def _refuse_unusable(code: int, curves, a: int) -> None:
    """A response (pair ``a`` of the curves) that is not finite and nonzero on the grid, or
    whose phase cannot be unwrapped on it, is bad input to the scalar function."""
    if code == R.BW_NOT_FINITE:
        raise InputError("response must be finite and nonzero in the search band", field="response")
    if code == R.BW_PHASE_TOO_FAST:
        steps = np.abs(np.angle(curves.values[a, 0, 1:] / curves.values[a, 0, :-1]))
        at = curves.grid[int(np.argmax(steps))]
        raise InputError(
            f"phase changes by more than {math.degrees(_MAX_GRID_STEP_RAD):g} deg between grid "
            f"points near {at:.6g} rad/s; increase n_grid",
            field="n_grid",
        )


def _responses(response, delay_s: float, integrate: bool):
    """The attitude response as a batch of one, and the index of its pair.

    A linear model's attitude channel is one pair of the channel model the Monte Carlo builds
    for the model (:func:`hqcert.metrics._channel_plan.channel_plan` of every attitude axis
    the model has), so its numbers are the batch's exactly; another channel of a linear model
    is a channel model of its own; any other response is a callable (with the extra delay and
    integration).
    """
    if isinstance(response, ChannelResponse) and not delay_s and not integrate:
        pair = (response.i_out, response.i_in)
        pairs = [(row, col) for _, row, col, _ in attitude_axes(response.model, {})]
        if pair not in pairs:
            pairs = [pair]
        batch = LinearModelBatch.from_model(response.model, 1)
        return AttitudeResponses.of_batch(batch, pairs), pairs.index(pair)
    return OneResponse(_attitude_response(response, delay_s, integrate)), 0


def _attitude_response(response, delay_s: float, integrate: bool) -> Response:
    """The response as a vectorised callable including the extra delay and integration."""
    if isinstance(response, control.TransferFunction | control.StateSpace):
        if response.ninputs != 1 or response.noutputs != 1:
            raise InputError(
                f"system must be SISO, got {response.noutputs} outputs x {response.ninputs} inputs",
                field="response",
            )
        if control.isdtime(response, strict=True):
            raise InputError("system must be continuous-time", field="response")
        system = response

        def base(omega_rad_s: np.ndarray) -> np.ndarray:
            return np.asarray(system(1j * omega_rad_s), dtype=complex).reshape(omega_rad_s.shape)

    elif isinstance(response, control.LTI) or not callable(response):
        raise InputError(
            "response must be a callable omega_rad_s -> complex array, a control.TransferFunction "
            f"or a control.StateSpace, got {type(response).__name__}",
            field="response",
        )
    else:
        base = response

    def attitude(omega_rad_s: np.ndarray) -> np.ndarray:
        values = np.asarray(base(omega_rad_s), dtype=complex)
        if delay_s:
            # a phase too large to represent gives NaN, which the finiteness check reports
            with np.errstate(over="ignore", invalid="ignore"):
                values = values * np.exp(-1j * omega_rad_s * delay_s)
        if integrate:
            values = values / (1j * omega_rad_s)
        return values

    return attitude


def _band(band_rad_s) -> tuple[float, float]:
    """The search band as ``(omega_min, omega_max)`` with ``0 < omega_min < omega_max``."""
    try:
        low, high = band_rad_s
    except (TypeError, ValueError):
        raise InputError(
            f"band must be a pair (omega_min, omega_max), got {band_rad_s!r}", field="band_rad_s"
        ) from None
    low = finite_float(low, "band_rad_s")
    high = finite_float(high, "band_rad_s")
    if not 0.0 < low < high:
        raise InputError(
            f"band must satisfy 0 < omega_min < omega_max, got ({low}, {high}) rad/s",
            field="band_rad_s",
        )
    return (low, high)
