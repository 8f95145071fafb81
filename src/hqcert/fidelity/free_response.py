"""Control-dynamics checks of a free response: zero crossings, periods, overshoots and the time
to 90 % of the change, model against reference."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from hqcert.errors import InputError
from hqcert.fidelity.bands import paired, time_base
from hqcert.fidelity.results import JsonResult
from hqcert.fidelity.tolerances import ControlDynamicsMethod, bundled_tolerances

# Final fraction of a free-response record whose mean is its steady state.
_STEADY_STATE_FRACTION = 0.1
# Fraction of the change from the released position that the time to 90 % measures.
_CHANGE_FRACTION = 0.9


@dataclass(frozen=True)
class ResponseFeatures(JsonResult):
    """The features of a free response (a control released from a displacement).

    Parameters
    ----------
    steady_state : float
        Final value, in the unit of the response.
    initial_displacement : float
        ``Ad``: the displacement at release from the steady state.
    zero_crossings_s : tuple of float
        Times [s] the response crosses its steady state; a crossing counts once the response
        has left the residual band on the other side.
    time_to_first_zero_crossing_s : float or None
        ``P0`` [s] from release; ``None`` without a crossing.
    periods_s : tuple of float
        Full-cycle periods ``P1, P2, ...`` [s]: between every other zero crossing.
    overshoots : tuple of float
        Peaks ``A1, A2, ...`` after each zero crossing, signed, from the steady state.
    significant_overshoots : int
        Number of overshoots above the significance threshold times ``|Ad|``.
    time_to_90_percent_s : float or None
        Time [s] from release to 90 % of the change to the steady state; ``None`` if the record
        ends first.
    """

    steady_state: float
    initial_displacement: float
    zero_crossings_s: tuple[float, ...]
    time_to_first_zero_crossing_s: float | None
    periods_s: tuple[float, ...]
    overshoots: tuple[float, ...]
    significant_overshoots: int
    time_to_90_percent_s: float | None


def zero_crossings(t_s: ArrayLike, values: ArrayLike, *, hysteresis: float = 0.0) -> np.ndarray:
    """Times where a signal changes sign, with hysteresis.

    Parameters
    ----------
    t_s : array_like
        Time base [s], strictly increasing.
    values : array_like
        The signal (e.g. a response minus its steady state).
    hysteresis : float
        A crossing counts once the signal exceeds ``hysteresis`` in magnitude on the other side;
        its time is the last sign change before, linearly interpolated.

    Returns
    -------
    numpy.ndarray
        Crossing times [s], increasing.
    """
    t = time_base(t_s)
    y = paired(values, values, len(t))[0]
    if y.ndim != 1:
        raise InputError(f"expected a 1-D signal, got shape {y.shape}")
    outside = np.flatnonzero(np.abs(y) > hysteresis)
    side = np.sign(y[outside])
    switches = np.flatnonzero(side[1:] != side[:-1])
    changes = np.flatnonzero(np.signbit(y[:-1]) != np.signbit(y[1:]))
    times = []
    for switch in switches:
        k = changes[np.searchsorted(changes, outside[switch + 1]) - 1]
        times.append(t[k] + (t[k + 1] - t[k]) * y[k] / (y[k] - y[k + 1]))
    return np.asarray(times, dtype=float)


def response_features(
    t_s: ArrayLike,
    values: ArrayLike,
    *,
    initial_displacement: float | None = None,
    steady_state: float | None = None,
    method: ControlDynamicsMethod | None = None,
) -> ResponseFeatures:
    """Zero crossings, periods, overshoot peaks and time to 90 % of a free response.

    Parameters
    ----------
    t_s : array_like
        Time base [s], starting at the release.
    values : array_like
        The response (e.g. control position), long enough to settle into the residual band.
    initial_displacement : float, optional
        ``Ad`` from the steady state; by default the first value minus the steady state.
    steady_state : float, optional
        By default the mean of the final 10 % of the record.
    method : ControlDynamicsMethod, optional
        Residual band and significance threshold; by default those of the bundled file.

    Returns
    -------
    ResponseFeatures
        The features, times from the release.
    """
    method = method or bundled_tolerances().control_dynamics
    t = time_base(t_s)
    x = paired(values, values, len(t))[0]
    if steady_state is None:
        tail = max(1, round(_STEADY_STATE_FRACTION * len(x)))
        steady_state = float(np.mean(x[-tail:]))
    y = x - steady_state
    displacement = float(y[0]) if initial_displacement is None else float(initial_displacement)
    if displacement == 0.0 or not math.isfinite(displacement):
        raise InputError("the response starts at its steady state: give the initial displacement")
    crossings = zero_crossings(t, y, hysteresis=method.residual_band_T_Ad * abs(displacement))
    ends = np.append(crossings[1:], math.inf)[: crossings.size]
    overshoots = tuple(_peak(t, y, start, end) for start, end in zip(crossings, ends, strict=True))
    threshold = method.significant_overshoot_threshold * abs(displacement)
    return ResponseFeatures(
        steady_state=steady_state,
        initial_displacement=displacement,
        zero_crossings_s=tuple(float(c - t[0]) for c in crossings),
        time_to_first_zero_crossing_s=float(crossings[0] - t[0]) if crossings.size else None,
        periods_s=tuple(float(p) for p in crossings[2::2] - crossings[:-2:2]),
        overshoots=overshoots,
        significant_overshoots=sum(abs(a) > threshold for a in overshoots),
        time_to_90_percent_s=_time_to_90_percent(t, y, displacement),
    )


def _peak(t: np.ndarray, y: np.ndarray, start: float, end: float) -> float:
    """The value of largest magnitude of ``y`` between two times (0 without samples)."""
    segment = y[(t > start) & (t < end)]
    return float(segment[np.argmax(np.abs(segment))]) if segment.size else 0.0


def _time_to_90_percent(t: np.ndarray, y: np.ndarray, displacement: float) -> float | None:
    """Time from release until ``|y|`` first falls to 10 % of ``|displacement|``."""
    remaining = (1.0 - _CHANGE_FRACTION) * abs(displacement)
    size = np.abs(y)
    reached = np.flatnonzero(size <= remaining)
    if reached.size == 0:
        return None
    i = int(reached[0])
    if i == 0:
        return 0.0
    fraction = (size[i - 1] - remaining) / (size[i - 1] - size[i])
    return float(t[i - 1] + fraction * (t[i] - t[i - 1]) - t[0])


@dataclass(frozen=True)
class FeatureComparison(JsonResult):
    """One compared feature of a free response.

    Parameters
    ----------
    name : str
        ``P0`` (time to the first zero crossing), ``P1``, ``P2``, ... (periods), ``A1``, ``A2``,
        ... (overshoots), ``significant_overshoots`` or ``time_to_90_percent``.
    unit : str
        ``s``, ``count``, or ``response`` (the unit of the response).
    model_value : float or None
        The model's feature; ``None`` when the model has none (a failure).
    reference_value : float
        The reference feature.
    band : float
        Allowed ``|model − reference|``, in ``unit``.
    passed : bool
        Whether the model value lies within the band.
    note : str or None
        What the comparison rests on, where not a plain tolerance.
    """

    name: str
    unit: str
    model_value: float | None
    reference_value: float
    band: float
    passed: bool
    note: str | None = None


@dataclass(frozen=True)
class FreeResponseResult(JsonResult):
    """The control-dynamics comparison of a model free response with the reference.

    Parameters
    ----------
    passed : bool
        Every comparison passed.
    overdamped : bool
        The reference has no significant overshoot (time to 90 % compared instead).
    model, reference : ResponseFeatures
        The features of each response.
    comparisons : tuple of FeatureComparison
        The compared features, in order.
    """

    passed: bool
    overdamped: bool
    model: ResponseFeatures
    reference: ResponseFeatures
    comparisons: tuple[FeatureComparison, ...]


def free_response(
    t_s: ArrayLike,
    model: ArrayLike,
    reference: ArrayLike,
    *,
    initial_displacement: float | None = None,
    method: ControlDynamicsMethod | None = None,
) -> FreeResponseResult:
    """Compare a free response (control dynamics, test 2.a.5) of the model with the reference.

    Parameters
    ----------
    t_s : array_like
        Common time base [s], starting at the release.
    model, reference : array_like
        The responses, each aligned on its own steady state (mean of the final 10 %).
    initial_displacement : float, optional
        ``Ad`` from the steady state, for both responses; by default the reference's first value
        minus its steady state.
    method : ControlDynamicsMethod, optional
        Tolerances; by default ``control_dynamics`` of the bundled file.

    Returns
    -------
    FreeResponseResult
        Underdamped reference: ``P0`` within ``T_P0``, periods ``Pn`` present in both within
        ``T_Pn`` of the reference, every significant reference overshoot ``An`` within ``T_A1``
        (n = 1) or ``T_An`` (later) times ``|A1|`` (a model without that overshoot counts as
        settled, 0), and the numbers of significant overshoots within the count tolerance.
        Overdamped reference: the time to 90 % within its tolerance, and no significant model
        overshoot.
    """
    method = method or bundled_tolerances().control_dynamics
    ref = response_features(
        t_s, reference, initial_displacement=initial_displacement, method=method
    )
    mod = response_features(
        t_s, model, initial_displacement=ref.initial_displacement, method=method
    )
    overdamped = ref.significant_overshoots == 0
    if overdamped:
        if ref.time_to_90_percent_s is None:
            raise InputError("the reference does not reach 90 % of its change: extend the record")
        comparisons = [
            _feature(
                "time_to_90_percent",
                "s",
                mod.time_to_90_percent_s,
                ref.time_to_90_percent_s,
                method.overdamped_time_to_90pct_tolerance * ref.time_to_90_percent_s,
            ),
            _feature(
                "significant_overshoots",
                "count",
                mod.significant_overshoots,
                0,
                0.0,
                "the simulator must be critically damped if the helicopter is",
            ),
        ]
    else:
        comparisons = _underdamped_comparisons(mod, ref, method)
    return FreeResponseResult(
        passed=all(c.passed for c in comparisons),
        overdamped=overdamped,
        model=mod,
        reference=ref,
        comparisons=tuple(comparisons),
    )


def _underdamped_comparisons(
    model: ResponseFeatures, reference: ResponseFeatures, method: ControlDynamicsMethod
) -> list[FeatureComparison]:
    """Time to the first zero crossing, periods, overshoots and overshoot count."""
    p0 = reference.time_to_first_zero_crossing_s
    comparisons = [
        _feature(
            "P0", "s", model.time_to_first_zero_crossing_s, p0, method.period_tolerance(0) * p0
        )
    ]
    pairs = zip(model.periods_s, reference.periods_s, strict=False)
    for n, (period_model, period_reference) in enumerate(pairs, start=1):
        tolerance = method.period_tolerance(n) * period_reference
        comparisons.append(_feature(f"P{n}", "s", period_model, period_reference, tolerance))
    a1 = abs(reference.overshoots[0])
    threshold = method.significant_overshoot_threshold * abs(reference.initial_displacement)
    for n, overshoot in enumerate(reference.overshoots, start=1):
        if abs(overshoot) <= threshold:
            continue
        present = n <= len(model.overshoots)
        comparisons.append(
            _feature(
                f"A{n}",
                "response",
                model.overshoots[n - 1] if present else 0.0,
                overshoot,
                method.overshoot_tolerance(n) * a1,
                None if present else "no model overshoot: settled (0)",
            )
        )
    comparisons.append(
        _feature(
            "significant_overshoots",
            "count",
            model.significant_overshoots,
            reference.significant_overshoots,
            method.overshoot_count_tolerance,
        )
    )
    return comparisons


def _feature(
    name: str,
    unit: str,
    model_value: float | None,
    reference_value: float,
    band: float,
    note: str | None = None,
) -> FeatureComparison:
    """A feature comparison; a missing model feature fails."""
    passed = model_value is not None and abs(model_value - reference_value) <= band
    model_value = None if model_value is None else float(model_value)
    return FeatureComparison(
        name, unit, model_value, float(reference_value), float(band), passed, note
    )
