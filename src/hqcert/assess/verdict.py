"""The verdict block: everything a reader must know first, built once from the results.

The HTML report (``id="verdict"``), the top of the PDF, the command line and
``results.json → verdict`` all show :attr:`Verdict.lines` of the same :class:`Verdict`:

- the gate result (the exit code: gated checks, gated fidelity cards, gated MHQRM cells);
- the scale the vehicle was judged at (the plan's similarity rule and N, or as if full size);
- the MHQRM cells counted by status;
- the non-gated checks that fall short of their required Level, each named with its reason;
- the fidelity cards that fail, and those compared with synthetic reference data;
- the share of the results that rest on provisional or illustrative boundaries or on
  synthetic reference data.
"""

from __future__ import annotations

from dataclasses import dataclass

#: Words of the MHQRM cell statuses, in the order the verdict counts them.
CELL_WORDS = {
    "compliant": "compliant",
    "rests_on_provisional": "compliant on non-sourced boundaries",
    "not_compliant": "not compliant",
    "not_assessed": "not assessed",
    "not_considered": "not considered",
}


@dataclass(frozen=True)
class Shortfall:
    """A result that falls short: its id and why."""

    id: str
    reason: str

    def to_dict(self) -> dict:
        return {"id": self.id, "reason": self.reason}


@dataclass(frozen=True)
class Verdict:
    """What the assessment says, in the order a reader needs it.

    Attributes
    ----------
    passed : bool
        Every gated item passed (the exit code is 0).
    gated : int
        Number of gated checks and fidelity cards.
    gated_failures : tuple of str
        Ids of the gated items that failed (MHQRM cells as ``mhqrm:<cell>`` when the matrix gates).
    mhqrm_counts : dict of str to int or None
        MHQRM cells per status (None without a matrix).
    short_checks : tuple of Shortfall
        Non-gated checks below their required Level or without a Level.
    failed_fidelity : tuple of Shortfall
        Fidelity cards that fail (gated or not).
    synthetic_fidelity : tuple of str
        Fidelity cards whose reference data are synthetic (generated from a model).
    reliance : dict of str to int
        Number of results (checks and fidelity cards) resting on ``provisional`` or
        ``illustrative`` boundaries or tolerances, or on ``synthetic`` reference data.
    n_results : int
        Checks plus fidelity cards.
    scale : str or None
        The similarity statement: the rule and length scale the metrics were carried to full
        scale with, or that the vehicle was judged as if full size; None when not recorded.
    """

    passed: bool
    gated: int
    gated_failures: tuple[str, ...]
    mhqrm_counts: dict[str, int] | None
    short_checks: tuple[Shortfall, ...]
    failed_fidelity: tuple[Shortfall, ...]
    synthetic_fidelity: tuple[str, ...]
    reliance: dict[str, int]
    n_results: int
    scale: str | None = None

    @property
    def headline(self) -> str:
        """The gate result in one line."""
        if self.passed:
            return f"PASS — all {self.gated} gated checks meet their required Level"
        return f"FAIL — gated checks failing: {', '.join(self.gated_failures)}"

    @property
    def lines(self) -> tuple[str, ...]:
        """The verdict as text lines after the headline (the same in every output)."""
        out = [] if self.scale is None else [self.scale]
        if self.mhqrm_counts is not None:
            total = sum(self.mhqrm_counts.values())
            parts = [
                f"{n} {CELL_WORDS.get(status, status)}"
                for status, n in self.mhqrm_counts.items()
                if n
            ]
            out.append(f"MHQRM matrix, {total} cells: {', '.join(parts)}.")
        if self.short_checks:
            out.append(
                f"{len(self.short_checks)} non-gated check(s) fall short: "
                + "; ".join(f"{s.id} ({s.reason})" for s in self.short_checks)
                + "."
            )
        else:
            out.append("Every non-gated check meets its required Level.")
        if self.failed_fidelity:
            out.append(
                f"{len(self.failed_fidelity)} fidelity card(s) fail: "
                + "; ".join(f"{s.id} ({s.reason})" for s in self.failed_fidelity)
                + "."
            )
        if self.synthetic_fidelity:
            out.append(
                f"{len(self.synthetic_fidelity)} fidelity card(s) compare with synthetic reference "
                f"data, not flight test: {', '.join(self.synthetic_fidelity)}."
            )
        reliance = [f"{n} on {word} inputs" for word, n in self.reliance.items() if n]
        if reliance:
            out.append(
                f"Of {self.n_results} results, {', '.join(reliance)}: not certification evidence "
                "until sourced."
            )
        else:
            out.append(f"All {self.n_results} results rest on sourced inputs.")
        return tuple(out)

    def to_dict(self) -> dict:
        return {
            "passed": self.passed,
            "headline": self.headline,
            "lines": list(self.lines),
            "gated": self.gated,
            "gated_failures": list(self.gated_failures),
            "mhqrm_counts": self.mhqrm_counts,
            "short_checks": [s.to_dict() for s in self.short_checks],
            "failed_fidelity": [s.to_dict() for s in self.failed_fidelity],
            "synthetic_fidelity": list(self.synthetic_fidelity),
            "reliance": dict(self.reliance),
            "n_results": self.n_results,
            "scale": self.scale,
        }


def build_verdict(results) -> Verdict:
    """The :class:`Verdict` of an :class:`~hqcert.assess.results.AssessmentResults`."""
    checks, fidelity = results.checks, results.fidelity
    short = tuple(
        Shortfall(c.id, c.reason or f"Level {c.level} where Level {c.required_level} is required")
        for c in checks
        if not c.gate and not c.passed
    )
    failed = tuple(Shortfall(f.id, _fidelity_reason(f)) for f in fidelity if not f.passed)
    reliance = {"provisional": 0, "illustrative": 0, "synthetic": 0}
    for item in (*checks, *fidelity):
        evidence = getattr(item, "evidence", item.status)  # a fidelity card: synthetic first
        if evidence in reliance:
            reliance[evidence] += 1
    matrix = results.mhqrm
    return Verdict(
        passed=results.passed,
        gated=sum(item.gate for item in (*checks, *fidelity)),
        gated_failures=tuple(results.gated_failures),
        mhqrm_counts=None if matrix is None else dict(matrix.counts),
        short_checks=short,
        failed_fidelity=failed,
        synthetic_fidelity=tuple(f.id for f in fidelity if f.origin == "synthetic"),
        reliance=reliance,
        n_results=len(checks) + len(fidelity),
        scale=(getattr(results, "similarity", None) or {}).get("statement"),
    )


def _fidelity_reason(card) -> str:
    worst = card.worst
    gate = "gated" if card.gate else "not gated"
    return f"{gate}; worst {worst.signal} at {100 * worst.worst_ratio:.0f} % of its band"
