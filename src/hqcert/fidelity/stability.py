"""Dynamic-stability checks: oscillatory (period, time to half/double or damping ratio) and
non-oscillatory (attitude and speed over the test duration) long-term responses."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from hqcert.errors import InputError
from hqcert.fidelity.bands import TIME_RTOL, time_base
from hqcert.fidelity.evaluation import evaluate_check, verdict_of_test
from hqcert.fidelity.results import CheckResult, TestResult
from hqcert.fidelity.tolerances import (
    LONG_TERM_RESPONSE_TEST,
    EvaluationContext,
    FstdTest,
    Signal,
    bundled_tolerances,
)
from hqcert.metrics.modes import Mode


@dataclass(frozen=True, eq=False)
class NonOscillatoryResponse:
    """A non-periodic long-term response: time histories after control release.

    Parameters
    ----------
    t_s : array_like
        Time [s], starting at control release.
    signals : dict of str to array_like
        Values by quantity in the checks' units, e.g. ``pitch_attitude`` [deg] and ``airspeed``
        [kt]; the names may carry the checks' ``non_periodic_`` prefix.
    """

    t_s: np.ndarray
    signals: Mapping[str, np.ndarray]


def dynamic_stability(
    model_mode: Mode | NonOscillatoryResponse,
    reference_mode: Mode | NonOscillatoryResponse,
    *,
    test: FstdTest | None = None,
    context: EvaluationContext | None = None,
) -> TestResult:
    """Compare a long-term (dynamic stability) response of the model with the reference.

    Parameters
    ----------
    model_mode, reference_mode : Mode or NonOscillatoryResponse
        An oscillatory mode (:class:`hqcert.metrics.modes.Mode`, e.g. ``Mode.from_eigenvalue``)
        for a periodic response, a :class:`NonOscillatoryResponse` for a non-periodic one. The
        model record must cover the reference record.
    test : FstdTest, optional
        The test; by default the bundled 2.c.3.a (longitudinal long-term response): period
        ±10 %, time to half/double ±10 % or damping ratio ±0.02; non-periodic: pitch attitude
        ±3° and airspeed ±5 kt over 20 s.
    context : EvaluationContext, optional
        Further options; the response character is set from the modes.

    Returns
    -------
    TestResult
        The checks for the response character; failed when the model and the reference differ
        in character (periodic or not), and the time to half/double fails when one mode
        converges and the other diverges.
    """
    test = test or bundled_tolerances().get(LONG_TERM_RESPONSE_TEST)
    context = context or EvaluationContext()
    for name, mode in (("model", model_mode), ("reference", reference_mode)):
        if isinstance(mode, Mode) and mode.period_s is None:
            raise InputError(
                f"the {name} mode is real (not oscillatory): give its time history as a "
                "NonOscillatoryResponse"
            )
    oscillatory = isinstance(reference_mode, Mode)
    if isinstance(model_mode, Mode) != oscillatory:
        character = ("oscillatory", "non-oscillatory")
        reason = (
            f"the model response is {character[not isinstance(model_mode, Mode)]} and the "
            f"reference response is {character[not oscillatory]}"
        )
        checks = [
            CheckResult(c.quantity, c.unit, "not_assessed", reason, None, c.alternative_group)
            for c in test.checks
        ]
        result = verdict_of_test(test, checks, context)
        return dataclasses.replace(result, verdict="failed", reason=reason)
    if oscillatory:
        return _oscillatory_stability(test, model_mode, reference_mode, context)
    return _non_oscillatory_stability(test, model_mode, reference_mode, context)


def _oscillatory_stability(
    test: FstdTest, model: Mode, reference: Mode, context: EvaluationContext
) -> TestResult:
    """Period, time to half/double and damping ratio of two oscillatory modes."""
    context = dataclasses.replace(context, response="oscillatory")
    signals: dict[str, Signal] = {
        "period": (None, model.period_s, reference.period_s),
        "damping_ratio": (None, model.zeta, reference.zeta),
    }
    model_time = model.t_half_s or model.t_double_s
    reference_time = reference.t_half_s or reference.t_double_s
    if model_time is not None and reference_time is not None:
        signals["time_to_half_or_double_amplitude"] = (None, model_time, reference_time)
    results = [evaluate_check(check, signals, context) for check in test.checks]
    quantity = "time_to_half_or_double_amplitude"
    reason = None
    if model_time is None or reference_time is None:
        reason = "a neutrally stable mode has no time to half or double amplitude"
    elif (model.t_double_s is None) != (reference.t_double_s is None):
        words = {True: "diverges (time to double)", False: "converges (time to half)"}
        reason = (
            f"the model mode {words[model.t_double_s is not None]} and the reference mode "
            f"{words[reference.t_double_s is not None]}"
        )
    if reason is not None:
        status = "not_assessed" if model_time is None or reference_time is None else "failed"
        results = [
            dataclasses.replace(r, status=status, reason=reason) if r.quantity == quantity else r
            for r in results
        ]
    return verdict_of_test(test, results, context)


def _non_oscillatory_stability(
    test: FstdTest,
    model: NonOscillatoryResponse,
    reference: NonOscillatoryResponse,
    context: EvaluationContext,
) -> TestResult:
    """Time histories of two non-periodic responses, on the reference time base."""
    t_reference, t_model = time_base(reference.t_s), time_base(model.t_s)
    slack = TIME_RTOL * max(1.0, float(np.abs(t_reference).max()))
    if t_model[0] > t_reference[0] + slack or t_model[-1] < t_reference[-1] - slack:
        raise InputError("the model record must cover the reference record")
    signals: dict[str, Signal] = {
        name: (t_reference, np.interp(t_reference, t_model, model.signals[name]), values)
        for name, values in reference.signals.items()
        if name in model.signals
    }
    prefix = "non_periodic_"
    aliases = dict(context.aliases)
    for check in test.checks:
        if check.quantity.startswith(prefix):
            aliases[check.quantity] = (check.quantity.removeprefix(prefix),)
    context = dataclasses.replace(context, response="non_oscillatory", aliases=aliases)
    results = [evaluate_check(check, signals, context) for check in test.checks]
    return verdict_of_test(test, results, context)
