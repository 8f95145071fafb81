"""Results of an assessment: per-check verdicts, modes and provenance (JSON-able)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from hqcert.assess.verdict import Verdict, build_verdict
from hqcert.criteria.library import Criterion, row_limits
from hqcert.metrics.bandwidth import BandwidthResult
from hqcert.metrics.modes import Mode

RESULTS_SCHEMA_VERSION = 1


@dataclass(frozen=True)
class CheckResult:
    """One check of the plan: a metric judged against a criterion.

    Attributes
    ----------
    values : dict
        The metric values the criterion read (units in the keys), as computed (at model scale);
        None where undefined. For a point series (quickness) the values of the point that decided
        the Level.
    values_full_scale : dict or None
        ``values`` carried to full scale by the plan's similarity rule (the values the Level is
        of); None when the plan states no rule (the vehicle judged as if full size).
    similarity : str or None
        What the rule did to this check's values, e.g. "judged at full scale, Froude similarity
        with N = 4: omega_bw_rad_s ÷ 2, tau_p_s × 2"; None when nothing was scaled.
    level : int or None
        Predicted Level (1, 2, 3) or None when it cannot be decided (see ``reason``).
    margin_pct : float or None
        Design margin: 0 on the Level 1/2 boundary, −100 on the Level 2/3 boundary.
    status : str
        Status of the criterion's boundaries: sourced, provisional or illustrative.
    caveat : str or None
        Text every report shows for a non-sourced boundary.
    passed : bool
        Level decided and at least as good as ``required_level``.
    chart : dict or None
        The criterion chart (axes, extents, boundary vertices), None for threshold criteria.
    limits : dict or None
        The limits of a threshold or table criterion (the table row used), by boundary
        (``"Level 1/2"``, ``"Level 2/3"``, ``"Level 3"``) and quantity: ``{"min": .., "max": ..}``
        (the sides given); None for chart criteria.
    points : list of [x, y]
        Chart points of the check, at full scale when a similarity rule applies.
    detail : dict
        The metric's own result (JSON-able), including the inputs flown.
    failure : str or None
        The failure case of the aircraft the check ran on (None: the nominal aircraft).
    criterion_file, criterion_sha256 : str or None
        The criteria file the criterion came from (``requirements/<name>`` when bundled,
        otherwise relative to the plan's folder) and that file's SHA-256.
    probability : dict or None
        The Monte Carlo of the check (Level probabilities with Wilson intervals, the verdict
        against the plan's confidence, the parameters that drive it); None without one.
    samples : dict or None
        The Monte Carlo values of the criterion inputs, one array per input (for the figures;
        saved as CSV beside the report, not in the JSON), and ``levels``, the per-sample Levels.
    analytic, identified : optional
        Frequency responses behind a bandwidth check (for the Bode figure).
    """

    id: str
    metric: str
    condition: str
    axis: str
    criterion_id: str
    criterion_title: str
    required_level: int
    gate: bool
    values: dict
    level: int | None
    margin_pct: float | None
    status: str
    caveat: str | None
    reason: str | None
    passed: bool
    chart: dict | None
    points: list
    detail: dict
    values_full_scale: dict | None = None
    similarity: str | None = None
    probability: dict | None = None
    failure: str | None = None
    limits: dict | None = None
    criterion_file: str | None = None
    criterion_sha256: str | None = None
    samples: dict | None = field(default=None, repr=False)
    analytic: BandwidthResult | None = field(default=None, repr=False)
    identified: object | None = field(default=None, repr=False)

    def summary_line(self) -> str:
        """One line for the terminal: verdict, Level, margin and the caveat status."""
        verdict = "PASS" if self.passed else "FAIL"
        gate = "" if self.gate else " (not gated)"
        level = "undefined" if self.level is None else str(self.level)
        margin = "" if self.margin_pct is None else f", margin {self.margin_pct:+.0f} %"
        why = f" — {self.reason}" if self.reason else ""
        return (
            f"{verdict}{gate} {self.id}: Level {level} (required {self.required_level})"
            f"{margin} [{self.status}]{why}"
        )

    def to_dict(self) -> dict:
        return {
            "id": self.id,
            "metric": self.metric,
            "condition": self.condition,
            "axis": self.axis,
            "criterion": self.criterion_id,
            "criterion_title": self.criterion_title,
            "criterion_file": self.criterion_file,
            "criterion_sha256": self.criterion_sha256,
            "values": self.values,
            "values_full_scale": self.values_full_scale,
            "similarity": self.similarity,
            "level": self.level,
            "required_level": self.required_level,
            "margin_pct": self.margin_pct,
            "status": self.status,
            "caveat": self.caveat,
            "gate": self.gate,
            "passed": self.passed,
            "reason": self.reason,
            "chart": self.chart,
            "limits": self.limits,
            "points": self.points,
            "failure": self.failure,
            "probability": self.probability,
            "metric_detail": self.detail,
        }


def chart_data(criterion: Criterion) -> dict | None:
    """The chart's axes and boundary vertices (for figures and JSON), None for thresholds."""
    chart = criterion.chart
    if chart is None:
        return None
    boundaries = {"Level 1/2": [list(p) for p in chart.level_1_2.points]}
    if chart.level_2_3 is not None:
        boundaries["Level 2/3"] = [list(p) for p in chart.level_2_3.points]
    return {
        "x": criterion.metric.x,
        "y": criterion.metric.y,
        "better": chart.better,
        "x_range": list(chart.x_range),
        "y_range": list(chart.y_range),
        "boundaries": boundaries,
    }


def limits_data(criterion: Criterion, row: str | None = None) -> dict | None:
    """The limits of a threshold or table criterion (for figures and JSON), None for charts."""
    limits = row_limits(criterion, row)
    if limits is None:
        return None
    blocks = (
        ("Level 1/2", limits.level_1_2),
        ("Level 2/3", limits.level_2_3),
        ("Level 3", limits.level_3),
    )
    return {
        label: {quantity: limit.bounds for quantity, limit in block.items()}
        for label, block in blocks
        if block
    }


@dataclass(frozen=True)
class ConditionModes:
    """Closed-loop modes at one flight condition."""

    condition: str
    model_name: str
    pade_order: int
    modes: tuple[Mode, ...]

    def to_dict(self) -> dict:
        return {
            "condition": self.condition,
            "model": self.model_name,
            "pade_order": self.pade_order,
            "modes": [m.to_dict() for m in self.modes],
        }


@dataclass(frozen=True)
class AssessmentResults:
    """Everything an assessment produced; ``to_dict`` is the ``results.json`` document."""

    plan_name: str
    description: str
    model_name: str
    strict: bool
    checks: tuple[CheckResult, ...]
    modes: tuple[ConditionModes, ...]
    settings: dict
    provenance: dict
    fidelity: tuple = ()
    uncertainty: object | None = None
    mhqrm: object | None = None
    mhqrm_gate: bool = False
    corridor: object | None = None
    similarity: dict | None = None

    @property
    def gated_failures(self) -> list[str]:
        """Ids of the gated checks and fidelity tests that failed, and the non-compliant MHQRM
        cells when the matrix gates."""
        failed = [c.id for c in (*self.checks, *self.fidelity) if c.gate and not c.passed]
        if self.mhqrm is not None and self.mhqrm_gate:
            failed += [f"mhqrm:{'/'.join(key)}" for key in self.mhqrm.not_compliant]
        return failed

    @property
    def passed(self) -> bool:
        return not self.gated_failures

    @property
    def verdict(self) -> Verdict:
        """The verdict block (:mod:`hqcert.assess.verdict`)."""
        return build_verdict(self)

    @property
    def caveats(self) -> list[str]:
        """Distinct caveats of the non-sourced criteria used, with the checks they affect."""
        seen: dict[str, list[str]] = {}
        for check in self.checks:
            if check.caveat:
                seen.setdefault(check.caveat, []).append(check.id)
        return [f"{text} ({', '.join(ids)})" for text, ids in seen.items()]

    def to_dict(self) -> dict:
        """The ``results.json`` document (JSON-safe: an infinite value, e.g. the attitude change
        of a departure, is the string ``"inf"`` or ``"-inf"``; NaN is null)."""
        return _json_safe(self._document())

    def to_frame(self):
        """One row per check: ``id``, ``metric``, ``condition``, ``axis``, ``criterion``,
        ``level``, ``required_level``, ``margin_pct``, ``status``, ``gate``, ``passed``,
        ``failure``, ``reason`` and one column per metric value (units in the names)."""
        import pandas as pd

        columns = ("id", "metric", "condition", "axis", "criterion", "level", "required_level")
        columns += ("margin_pct", "status", "gate", "passed", "failure", "reason")
        rows = []
        for check in self.checks:
            row = {k: v for k, v in check.to_dict().items() if k in columns}
            rows.append(row | {k: v for k, v in check.values.items() if k not in row})
        return pd.DataFrame(rows)

    def _document(self) -> dict:
        return {
            "schema_version": RESULTS_SCHEMA_VERSION,
            "similarity": self.similarity,
            "plan": self.plan_name,
            "description": self.description,
            "model": self.model_name,
            "strict": self.strict,
            "passed": self.passed,
            "verdict": self.verdict.to_dict(),
            "gated_failures": self.gated_failures,
            "caveats": self.caveats,
            "checks": [c.to_dict() for c in self.checks],
            "modes": [m.to_dict() for m in self.modes],
            "fidelity": [f.to_dict() for f in self.fidelity],
            "uncertainty": None if self.uncertainty is None else self.uncertainty.to_dict(),
            "mhqrm": None if self.mhqrm is None else self.mhqrm.to_dict(),
            "corridor": None if self.corridor is None else self.corridor.to_dict(),
            "settings": self.settings,
            "provenance": self.provenance,
        }


def _json_safe(value):
    """``value`` with non-finite floats replaced (``±inf`` by ``"inf"``/``"-inf"``, NaN by None)
    and numpy scalars and arrays turned into Python numbers and lists."""
    if isinstance(value, dict):
        return {k: _json_safe(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_json_safe(v) for v in value]
    if isinstance(value, np.ndarray):
        return _json_safe(value.tolist())
    if isinstance(value, np.bool_):
        return bool(value)
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, float | np.floating):
        value = float(value)
        if math.isnan(value):
            return None
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
    return value
