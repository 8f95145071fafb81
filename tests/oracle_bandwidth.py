"""Test oracle: ADS-33E bandwidth and phase delay of one response by scalar root finding.

An independent implementation of the definitions of :mod:`hqcert.metrics.bandwidth` (per-crossing
:func:`scipy.optimize.brentq` on a per-point continuous phase, where the engine refines every
crossing of every sample together with a vectorised Chandrupatla iteration). Not part of the
package: tests compare the engine with it.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq

GAIN_MARGIN_DB = 6.0
PHASE_MARGIN_DEG = 45.0
_FIT_POINTS = 1001
_MAX_GRID_STEP_RAD = math.pi / 2
_XTOL_REL = 1e-15


def oracle_bandwidth(
    response,
    response_type: str,
    band_rad_s=(0.1, 100.0),
    n_grid: int = 2000,
    reference_deg: float | None = None,
    phase_delay_method: str = "two_point",
) -> dict:
    """ω_BW, ω_BW,phase, ω_BW,gain, ω180, τp [rad/s, s] (None when undefined), ``limited_by``
    and ``pio_susceptible`` of a vectorised ``response(omega_rad_s)``."""
    band = tuple(band_rad_s)
    if reference_deg is None:
        reference_deg = {"rate": -90.0, "acah": 0.0}[response_type]
    curve = _ContinuousResponse(
        response,
        np.geomspace(band[0], band[1], int(n_grid)),
        math.radians(reference_deg),
    )
    omega_phase = curve.lowest_phase_crossing(-math.pi + math.radians(PHASE_MARGIN_DEG))
    omega_180 = curve.lowest_phase_crossing(-math.pi)
    omega_gain = tau_p = None
    if omega_180 is not None:
        target_db = curve.gain_db_at(omega_180) + GAIN_MARGIN_DB
        omega_gain = curve.lowest_gain_crossing(target_db, omega_180)
        if 2.0 * omega_180 <= band[1]:
            tau_p = _phase_delay_s(curve, omega_180, phase_delay_method)
    pio_susceptible = False
    if response_type == "acah":
        omega_bw = omega_phase
        pio_susceptible = None not in (omega_gain, omega_phase) and omega_gain < omega_phase
    elif omega_gain is not None and omega_phase is not None:
        omega_bw = min(omega_gain, omega_phase)
    elif omega_180 is None and omega_phase is not None:
        omega_bw = omega_phase  # ADS-33 practice
    else:
        omega_bw = None
    if omega_bw is None:
        limited_by = None
    elif omega_bw == omega_phase:
        limited_by = "phase"
    else:
        limited_by = "gain"

    return {
        "omega_bw_rad_s": omega_bw,
        "omega_bw_phase_rad_s": omega_phase,
        "omega_bw_gain_rad_s": omega_gain,
        "omega_180_rad_s": omega_180,
        "tau_p_s": tau_p,
        "limited_by": limited_by,
        "pio_susceptible": bool(pio_susceptible),
    }


class _ContinuousResponse:
    """A frequency response on a log grid with its continuous phase, evaluable between points."""

    def __init__(self, response, omega_rad_s: np.ndarray, reference_phase_rad: float):
        self._response = response
        self.omega_rad_s = omega_rad_s
        self._values = _evaluate(response, omega_rad_s)
        steps_rad = np.angle(self._values[1:] / self._values[:-1])
        if steps_rad.size and np.max(np.abs(steps_rad)) > _MAX_GRID_STEP_RAD:
            at = omega_rad_s[int(np.argmax(np.abs(steps_rad)))]
            raise ValueError(f"phase changes too fast near {at:.6g} rad/s; increase n_grid")
        start_rad = float(np.angle(self._values[0]))
        start_rad += 2.0 * math.pi * round((reference_phase_rad - start_rad) / (2.0 * math.pi))
        self.phase_rad = start_rad + np.concatenate(([0.0], np.cumsum(steps_rad)))
        self.gain_db = 20.0 * np.log10(np.abs(self._values))

    def phase_rad_at(self, omega_rad_s: np.ndarray) -> np.ndarray:
        """Continuous phase [rad] at frequencies inside the grid range (1-D array)."""
        omega = np.asarray(omega_rad_s, dtype=float)
        left = np.searchsorted(self.omega_rad_s, omega, side="right") - 1
        left = np.clip(left, 0, self.omega_rad_s.size - 2)
        ratio = _evaluate(self._response, omega) / self._values[left]
        return self.phase_rad[left] + np.angle(ratio)

    def gain_db_at(self, omega_rad_s: float) -> float:
        """Gain [dB] at one frequency."""
        return float(20.0 * np.log10(np.abs(_evaluate(self._response, np.array([omega_rad_s]))[0])))

    def lowest_phase_crossing(self, target_rad: float) -> float | None:
        """Lowest frequency in the grid range where the continuous phase equals ``target_rad``."""
        return _lowest_root(
            lambda omega: float(self.phase_rad_at(np.array([omega]))[0]) - target_rad,
            self.omega_rad_s,
            self.phase_rad - target_rad,
        )

    def lowest_gain_crossing(self, target_db: float, omega_top_rad_s: float) -> float | None:
        """Lowest frequency in ``[omega_min, omega_top_rad_s]`` where the gain is ``target_db``."""
        below = self.omega_rad_s < omega_top_rad_s
        nodes = np.append(self.omega_rad_s[below], omega_top_rad_s)
        values = np.append(self.gain_db[below], self.gain_db_at(omega_top_rad_s)) - target_db
        return _lowest_root(lambda omega: self.gain_db_at(omega) - target_db, nodes, values)


def _lowest_root(func, nodes: np.ndarray, values: np.ndarray) -> float | None:
    """Lowest root of ``func`` from its ``values`` at ascending ``nodes``; None if none."""
    signs = np.sign(values)
    hits = np.flatnonzero((signs[:-1] == 0) | (signs[:-1] * signs[1:] < 0))
    if hits.size == 0:
        return float(nodes[-1]) if signs[-1] == 0 else None
    i = int(hits[0])
    if signs[i] == 0:
        return float(nodes[i])
    return float(brentq(func, nodes[i], nodes[i + 1], xtol=_XTOL_REL * nodes[i]))


def _phase_delay_s(curve: _ContinuousResponse, omega_180_rad_s: float, method: str) -> float:
    """Phase delay τp [s] from the continuous phase between ω180 and 2ω180."""
    if method == "two_point":
        phase_2w180_rad = float(curve.phase_rad_at(np.array([2.0 * omega_180_rad_s]))[0])
        return (-math.pi - phase_2w180_rad) / (2.0 * omega_180_rad_s)
    omega = np.linspace(omega_180_rad_s, 2.0 * omega_180_rad_s, _FIT_POINTS)
    slope_rad_per_rad_s = np.polyfit(omega, curve.phase_rad_at(omega), 1)[0]
    return float(-slope_rad_per_rad_s / 2.0)


def _evaluate(response, omega_rad_s: np.ndarray) -> np.ndarray:
    values = np.asarray(response(omega_rad_s), dtype=complex)
    if not np.all(np.isfinite(values)) or np.any(values == 0):
        raise ValueError("response must be finite and nonzero in the search band")
    return values
