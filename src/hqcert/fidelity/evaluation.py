"""Evaluation of a CS-FSTD(H) test: every check of the test against model and reference data,
the alternative groups, the test verdict, and the transport-delay limit."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from hqcert.errors import InputError
from hqcert.fidelity.bands import (
    band,
    compare_snapshot,
    compare_time_history,
    time_base,
    window_mask,
)
from hqcert.fidelity.results import CheckResult, DelayResult, TestResult
from hqcert.fidelity.tolerances import (
    TRANSPORT_DELAY_TEST,
    Check,
    CheckStatus,
    EvaluationContext,
    FstdTest,
    Signal,
    bundled_tolerances,
)

_RESPONSE_WORDS = {"oscillatory": "oscillatory", "non_oscillatory": "non-oscillatory"}


def evaluate_test(
    test: FstdTest, signals: Mapping[str, Signal], context: EvaluationContext | None = None
) -> TestResult:
    """Apply every check of a test to model and reference data.

    Parameters
    ----------
    test : FstdTest
        The test.
    signals : mapping of str to (t_s, model, reference)
        Data by quantity (or eVTOL name, see ``context.aliases``), in the check's unit:
        ``t_s`` [s] with time histories, or ``None`` with snapshot values (one or one per
        snapshot); for ``period_n`` the periods P1, P2, ... in order; for a check with a
        per-level maximum ``(None, value, None)``.
    context : EvaluationContext, optional
        Level, response character, bases and data names.

    Returns
    -------
    TestResult
        Per-check results and the verdict; a check without data or without its basis is not
        assessed, with the reason.
    """
    context = context or EvaluationContext()
    results = [evaluate_check(check, signals, context) for check in test.checks]
    return verdict_of_test(test, results, context)


def evaluate_check(
    check: Check, signals: Mapping[str, Signal], context: EvaluationContext
) -> CheckResult:
    """One check against its data."""
    unit = check.abs_si.unit if context.si_units and check.abs_si else check.unit

    def result(status, reason=None, data_name=None, comparison=None) -> CheckResult:
        return CheckResult(
            check.quantity, unit, status, reason, data_name, check.alternative_group, comparison
        )

    if check.response and context.response and check.response != context.response:
        return result("not_applicable", f"for {_RESPONSE_WORDS[check.response]} responses only")
    name = _data_name(check.quantity, signals, context)
    if name is None:
        names = (check.quantity, *context.aliases.get(check.quantity, ()))
        return result("not_assessed", f"no data for {' or '.join(names)}")
    t_s, model, reference = _unpack(signals[name], name)
    if check.max is not None:
        if context.level is None:
            return result("not_assessed", "give the FFS level", name)
        delay = transport_delay(_scalar(model, name) / 1000.0, context.level, check=check)
        reason = None if delay.passed else f"above the level {delay.level} limit"
        return result("passed" if delay.passed else "failed", reason, name, delay)
    if reference is None:
        raise InputError(f"{name}: reference data missing")
    if t_s is not None:
        t_s = time_base(t_s)
    try:
        tolerance = band(
            check,
            **_basis_inputs(check, t_s, reference, signals, context),
            engineering_reference=context.engineering_reference,
            si_units=context.si_units,
        )
    except InputError as exc:
        return result("not_assessed", exc.message, name)
    if t_s is None:
        comparison = compare_snapshot(model, reference, tolerance)
    else:
        comparison = compare_time_history(t_s, model, reference, tolerance, window_s=check.window_s)
    reason = None if comparison.passed else "outside the band"
    return result("passed" if comparison.passed else "failed", reason, name, comparison)


def _data_name(
    quantity: str, signals: Mapping[str, Signal], context: EvaluationContext
) -> str | None:
    """The first of the quantity and its aliases that has data."""
    names = (quantity, *context.aliases.get(quantity, ()))
    return next((n for n in names if n in signals), None)


def _unpack(signal: Signal, name: str) -> Signal:
    """``(t_s, model, reference)``; :class:`InputError` for another shape."""
    if not isinstance(signal, tuple) or len(signal) != 3:
        raise InputError(f"{name}: give the data as (t_s, model, reference)")
    return signal


def _scalar(value: ArrayLike, name: str) -> float:
    """One finite number."""
    array = np.asarray(value, dtype=float)
    if array.size != 1 or not np.isfinite(array).all():
        raise InputError(f"{name}: expected one finite value, got {value!r}")
    return float(array.reshape(()))


def _basis_inputs(
    check: Check,
    t_s: ArrayLike | None,
    reference: ArrayLike,
    signals: Mapping[str, Signal],
    context: EvaluationContext,
) -> dict[str, Any]:
    """The keyword arguments of :func:`band` for the check's basis."""
    quantity = check.quantity
    reference_values = np.asarray(reference, dtype=float)
    inputs: dict[str, Any] = {}
    if check.rel_basis == "full_scale":
        inputs["full_scale"] = context.full_scale.get(quantity)
    elif check.rel_basis == "reference_change":
        change = context.reference_change.get(quantity)
        if change is None and t_s is None:
            change = reference_values
        elif change is None:
            keep = window_mask(np.asarray(t_s, dtype=float), check.window_s)
            change = np.ptp(reference_values[keep], axis=0)
        inputs["reference_change"] = change
    elif check.rel_basis is not None:
        if check.rel_of is not None:
            inputs["reference_value"] = _reference_of(check.rel_of, signals, context)
        else:
            inputs["reference_value"] = context.reference_value.get(quantity, reference_values)
        if check.rel_basis == "change_from_trim":
            inputs["trim_value"] = context.trim_value.get(quantity)
    if check.rel_per_period_index is not None:
        inputs["period_index"] = np.arange(1, reference_values.size + 1)
    return inputs


def _reference_of(quantity: str, signals: Mapping[str, Signal], context: EvaluationContext):
    """The reference value of ``quantity`` (the basis of a ``rel_of`` check)."""
    if quantity in context.reference_value:
        return context.reference_value[quantity]
    name = _data_name(quantity, signals, context)
    if name is None:
        raise InputError(f"the basis is the reference {quantity}; give its data")
    return _scalar(_unpack(signals[name], name)[2], name)


def verdict_of_test(
    test: FstdTest,
    results: list[CheckResult],
    context: EvaluationContext,
) -> TestResult:
    """The test verdict from its check results (alternative groups: any member passes)."""
    groups = {
        name: _group_status([r.status for r in results if r.alternative_group == name])
        for name in test.groups
    }
    units = [(r.quantity, r.status) for r in results if r.alternative_group is None]
    units += [(f"group {name}", status) for name, status in groups.items()]
    applicable = [(name, status) for name, status in units if status != "not_applicable"]
    failed = [name for name, status in applicable if status == "failed"]
    missing = [name for name, status in applicable if status == "not_assessed"]
    if failed:
        verdict, reason = "failed", f"failed: {', '.join(failed)}"
    elif missing:
        verdict, reason = "not_assessed", f"not assessed: {', '.join(missing)}"
    elif not applicable:
        verdict, reason = "not_assessed", "no check applies to this response"
    else:
        verdict, reason = "passed", None
    return TestResult(
        test.id,
        verdict,
        test.status,
        tuple(results),
        groups,
        reason,
        context.engineering_reference,
    )


def _group_status(statuses: list[str]) -> CheckStatus:
    """Passed when any member passed; not assessed while a member could still pass."""
    for status in ("passed", "not_assessed", "failed"):
        if status in statuses:
            return status
    return "not_applicable"


def transport_delay(delay_s: float, level: str, *, check: Check | None = None) -> DelayResult:
    """A transport delay (or latency) against the limit of an FFS level.

    Parameters
    ----------
    delay_s : float
        Measured delay [s]: from controller movement to the response (4.a.2), or from the
        helicopter response (4.a.1 latency).
    level : {"B", "C", "D"}
        FFS level: at most 150 ms for Level B, 100 ms for Levels C and D.
    check : Check, optional
        A check with a per-level maximum [ms]; by default that of the bundled test 4.a.2.

    Returns
    -------
    DelayResult
        Passed when ``delay_s`` does not exceed the limit.

    Raises
    ------
    InputError
        For a negative or non-finite delay, or a level without a limit.
    """
    check = check or bundled_tolerances().get(TRANSPORT_DELAY_TEST).checks[0]
    if check.max is None:
        raise ValueError(f"{check.quantity}: the check has no per-level maximum")
    if not (math.isfinite(delay_s) and delay_s >= 0.0):
        raise InputError(f"the delay must be finite and non-negative, got {delay_s} s")
    if level not in check.max:
        levels = ", ".join(check.max)
        raise InputError(f"no {check.quantity} limit for level {level!r}; levels: {levels}")
    limit_s = check.max[level] / 1000.0
    return DelayResult(delay_s <= limit_s, float(delay_s), limit_s, level, check.quantity)
