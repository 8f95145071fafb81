"""Every analytic (linear-model) metric of one model at once: bandwidths, heave, modes."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm

from hqcert.axes import ATTITUDE_AXES
from hqcert.metrics import _batch_reasons as R
from hqcert.metrics.bandwidth import DEFAULT_BAND_RAD_S, BandwidthResult, bandwidth
from hqcert.metrics.batch import HEAVE_QUANTITIES, model_evidence
from hqcert.metrics.modes import Mode, modes
from hqcert.metrics.stability import unstable_text
from hqcert.metrics.time_domain import HeaveFit
from hqcert.model.linear import LinearModel


@dataclass(frozen=True)
class AnalyticMetrics:
    """Bandwidth and phase delay per attitude axis, the heave fit and the modes."""

    bandwidth: dict[str, BandwidthResult]
    heave: HeaveFit
    modes: tuple[Mode, ...]

    def to_dict(self) -> dict:
        return {
            "bandwidth": {k: v.to_dict() for k, v in self.bandwidth.items()},
            "heave": self.heave.to_dict(),
            "modes": [m.to_dict() for m in self.modes],
        }


def closed_loop_bandwidth(response, poles, **options) -> BandwidthResult:
    """Bandwidth and phase delay of a closed-loop attitude response, undefined when the closed
    loop is unstable.

    Parameters
    ----------
    response
        The attitude response, as for :func:`hqcert.metrics.bandwidth.bandwidth`.
    poles : array_like of complex
        Eigenvalues [1/s] of the closed loop (Padé-closed delays,
        :func:`hqcert.metrics.batch.closed_loop_poles`), judged by the rule of
        :mod:`hqcert.metrics.stability`.
    **options
        Keyword arguments of :func:`~hqcert.metrics.bandwidth.bandwidth`.

    Returns
    -------
    BandwidthResult
        For an unstable closed loop every frequency and ``tau_p_s`` are None, ``limited_by``
        None, ``pio_susceptible`` False and ``reason`` says which pole diverges; the response on
        the grid is kept (for a Bode plot).
    """
    result = bandwidth(response, **options)
    why = unstable_text(poles)
    if why is None:
        return result
    return dataclasses.replace(
        result,
        omega_bw_rad_s=None,
        omega_bw_phase_rad_s=None,
        omega_bw_gain_rad_s=None,
        omega_180_rad_s=None,
        tau_p_s=None,
        limited_by=None,
        pio_susceptible=False,
        reason=why,
    )


def step_response(
    model: LinearModel,
    output: str,
    input: str,
    *,
    duration_s: float,
    dt_s: float,
    pade_order: int = 3,
) -> tuple[np.ndarray, np.ndarray]:
    """Unit-step response of one channel, exact for the rational model with Padé delays.

    The model is discretised exactly (zero-order hold, matrix exponential) at ``dt_s``; a step is
    piecewise constant, so the samples are exact for that rational model.
    """
    system = model.rational(pade_order, input_delays=True)
    i_out, i_in = system.output_labels.index(output), system.input_labels.index(input)
    a, b = np.asarray(system.A), np.asarray(system.B)[:, i_in]
    c, d = np.asarray(system.C)[i_out], float(np.asarray(system.D)[i_out, i_in])
    n = a.shape[0]
    block = np.zeros((n + 1, n + 1))
    block[:n, :n], block[:n, n] = a * dt_s, b * dt_s
    phi = expm(block)
    a_d, b_d = phi[:n, :n], phi[:n, n]
    t = np.arange(0.0, duration_s + dt_s / 2, dt_s)
    x = np.zeros(n)
    y = np.empty(t.size)
    for k in range(t.size):
        y[k] = c @ x + d
        x = a_d @ x + b_d
    return t, y


def heave_from_linear(
    model: LinearModel, *, fit_window_s: float = 5.0, dt_s: float = 0.02, pade_order: int = 3
) -> HeaveFit:
    """ADS-33 heave fit of the linear model's climb-rate response to a unit collective step.

    The step (at 1 s, from trim) is the Padé-closed model's, and the fit is the one the Monte
    Carlo makes of a sample (:func:`hqcert.metrics.batch.model_evidence`): the numbers equal a
    batch sample's exactly.
    """
    evidence = model_evidence(
        model, pade_order=pade_order, heave_fit_window_s=fit_window_s, heave_dt_s=dt_s
    )
    grid = evidence.heave_grid
    if evidence.heave is None:
        return HeaveFit(
            None,
            None,
            None,
            None,
            None,
            None,
            None,
            fit_window_s,
            (0, 0),
            0,
            R.REASONS[R.HEAVE_NO_CHANNEL],
        )
    defined = evidence.heave_code == R.DEFINED
    first, stop = (grid["first"], grid["stop"]) if defined else (0, 0)
    return HeaveFit(
        *(evidence.heave[q] if defined else None for q in HEAVE_QUANTITIES),
        step_time_s=grid["step_time"],
        step_amplitude=grid["amplitude"],
        trim_h_dot_m_s=0.0,
        fit_window_s=float(fit_window_s),
        fit_indices=(first, stop),
        n_points=stop - first,
        reason=None if defined else R.REASONS[evidence.heave_code],
    )


def analytic_metrics(
    model: LinearModel,
    response_types: dict[str, str],
    *,
    band_rad_s: tuple[float, float] = DEFAULT_BAND_RAD_S,
    n_grid: int = 256,
    pade_order: int = 3,
) -> AnalyticMetrics:
    """All analytic metrics of a closed-loop linear model.

    Parameters
    ----------
    model : LinearModel
        Closed loop with outputs ``theta, phi, psi, h_dot`` and pilot inputs.
    response_types : dict
        ``"rate"`` or ``"acah"`` per attitude axis.
    band_rad_s, n_grid : see :func:`hqcert.metrics.bandwidth.bandwidth`.
    pade_order : int
        Padé order for the modes and the heave step response (the bandwidths use exact delays).
    """
    bw = {
        axis: bandwidth(
            model.siso_response(out, inp),
            response_type=response_types[axis],
            band_rad_s=band_rad_s,
            n_grid=n_grid,
        )
        for axis, (out, inp) in ATTITUDE_AXES.items()
    }
    return AnalyticMetrics(
        bw,
        heave_from_linear(model, pade_order=pade_order),
        tuple(modes(model, pade_order=pade_order)),
    )
