"""Result dataclasses of the tolerance engine (a band comparison, a transport delay, a check, a
test), each with ``to_dict()``."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from hqcert.fidelity.tolerances import CAVEATS, CheckStatus, Verdict


def _json(value: Any) -> Any:
    """``value`` with tuples as lists, numpy scalars as Python numbers and non-finite as None."""
    if isinstance(value, dict):
        return {k: _json(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json(v) for v in value]
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


class JsonResult:
    """``to_dict()`` for the result dataclasses."""

    def to_dict(self) -> dict[str, Any]:
        """JSON-able dict of the fields; non-finite numbers become None."""
        return _json(dataclasses.asdict(self))


@dataclass(frozen=True)
class ToleranceResult(JsonResult):
    """A comparison of model and reference data against a band.

    Parameters
    ----------
    passed : bool
        ``|model − reference| <= band`` at every compared sample.
    worst_excursion : float
        ``model − reference`` at the worst sample (the largest ratio to the band), in the unit of
        the data.
    worst_ratio : float
        ``|worst_excursion| / band`` there [-] (infinite for a zero band and a nonzero excursion).
    band : float
        The band at the worst sample, in the unit of the data.
    worst_index : int
        Sample (or snapshot) index of the worst sample, counted from the start of the data.
    worst_time_s : float or None
        Time of the worst sample [s]; ``None`` for snapshots.
    worst_channel : int or None
        Column of the worst sample for data with one column per channel (per-rotor data).
    window_s : (float, float) or None
        First and last compared times [s]; ``None`` for snapshots.
    n_compared : int
        Number of compared values.
    """

    passed: bool
    worst_excursion: float
    worst_ratio: float
    band: float
    worst_index: int
    worst_time_s: float | None
    worst_channel: int | None
    window_s: tuple[float, float] | None
    n_compared: int


@dataclass(frozen=True)
class DelayResult(JsonResult):
    """A delay against its per-level limit.

    Parameters
    ----------
    passed : bool
        ``delay_s <= limit_s``.
    delay_s, limit_s : float
        The delay and the limit at ``level`` [s].
    level : str
        FFS level.
    quantity : str
        The limited quantity.
    """

    passed: bool
    delay_s: float
    limit_s: float
    level: str
    quantity: str


@dataclass(frozen=True)
class CheckResult(JsonResult):
    """One check of a test.

    Parameters
    ----------
    quantity : str
        The check's quantity.
    unit : str or None
        Unit of the data and of the band (the SI unit when SI data were compared).
    status : {"passed", "failed", "not_assessed", "not_applicable"}
        Outcome; ``not_assessed`` when data or a basis are missing (see ``reason``),
        ``not_applicable`` when the check is for another response.
    reason : str or None
        Why the check is not assessed or not applicable, or what failed.
    data_name : str or None
        The data name read (the quantity, or its eVTOL name).
    alternative_group : str or None
        The check's alternative group.
    comparison : ToleranceResult, DelayResult or None
        The comparison, when assessed.
    """

    quantity: str
    unit: str | None
    status: CheckStatus
    reason: str | None = None
    data_name: str | None = None
    alternative_group: str | None = None
    comparison: ToleranceResult | DelayResult | None = None


@dataclass(frozen=True)
class TestResult(JsonResult):
    """The verdict of one FSTD test.

    Parameters
    ----------
    test_id : str
        The test.
    verdict : {"passed", "failed", "not_assessed"}
        ``failed`` when a check outside a group, or every assessed member of a group, fails;
        ``passed`` when every check outside a group and every group passes; ``not_assessed``
        otherwise (missing data, or no check applies).
    status : str
        The test's status.
    checks : tuple of CheckResult
        One per check, in file order.
    groups : dict of str to str
        Status of each alternative group: passed when any member passed.
    reason : str or None
        What failed or was not assessed.
    engineering_reference : bool
        Whether the bands were those for engineering-simulator reference data.
    """

    __test__ = False  # not a pytest test class

    test_id: str
    verdict: Verdict
    status: str
    checks: tuple[CheckResult, ...]
    groups: dict[str, CheckStatus]
    reason: str | None = None
    engineering_reference: bool = False

    @property
    def passed(self) -> bool:
        """Whether the verdict is ``passed``."""
        return self.verdict == "passed"

    @property
    def caveat(self) -> str | None:
        """Text that a report must show next to the result; ``None`` for sourced tests."""
        return CAVEATS.get(self.status)

    def check(self, quantity: str) -> CheckResult:
        """The result of the check on ``quantity``."""
        for result in self.checks:
            if result.quantity == quantity:
                return result
        raise KeyError(quantity)
