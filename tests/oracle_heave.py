"""Test oracle: the heave model fitted by :func:`scipy.optimize.least_squares` (trust-region
reflective on K, T, τ together), independent of the package's variable-projection solver."""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import least_squares

from hqcert.metrics.time_domain import _first_order_step


def oracle_heave_fit(time_s, response, amplitude: float, window_s: float) -> np.ndarray:
    """K [m/s per unit], T [s], τ [s] of ``response`` (vertical rate minus trim after the step
    at ``time_s = 0``, uniform grid)."""
    level = float(np.mean(response[-max(1, response.size // 10) :]))
    rising = np.sign(level) * response
    t10 = float(time_s[np.argmax(rising >= 0.1 * abs(level))])
    t63 = float(time_s[np.argmax(rising >= (1.0 - math.exp(-1.0)) * abs(level))])
    lag = max((t63 - t10) / (1.0 + math.log(0.9)), 0.05 * window_s)
    delay = min(max(t63 - lag, 0.0), 0.5 * window_s)
    fit = least_squares(
        lambda p: _first_order_step(time_s, amplitude, *p)[0] - response,
        [level / amplitude, lag, delay],
        jac=lambda p: _first_order_step(time_s, amplitude, *p)[1],
        bounds=([-np.inf, 1e-6, 0.0], [np.inf, np.inf, window_s]),
        x_scale="jac",
        ftol=1e-14,
        xtol=1e-14,
        gtol=1e-14,
    )
    return fit.x
