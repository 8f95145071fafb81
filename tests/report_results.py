"""Hand-built assessment results for the report tests (no model run: fast).

The checks cover every JUnit outcome: a passing gated bandwidth check (with its Bode plot and
HQ chart), a gated chart check in Level 2, a gated threshold check in Level 2, a gated check that
could not be computed, a check that is not gated, and a failing gated fidelity test card.

:func:`monte_carlo_results` adds a hand-built Monte Carlo study (:class:`HandBuiltStudy`):
Level probabilities and samples on the bandwidth and damping checks, a check without a
probability (and its reason), the study settings, per-condition metric frames and a MUAD
envelope.
"""

from __future__ import annotations

import dataclasses
import functools
from dataclasses import dataclass, field

import control
import numpy as np
import pandas as pd

from hqcert.assess.results import (
    AssessmentResults,
    CheckResult,
    ConditionModes,
    chart_data,
    limits_data,
)
from hqcert.atomic import safe_name
from hqcert.criteria.library import evaluate, levels, load_criteria
from hqcert.fidelity.cards import FidelityCheck, FidelityResult
from hqcert.metrics.bandwidth import bandwidth
from hqcert.metrics.modes import modes
from hqcert.statistics import level_probabilities, summary
from hqcert.uncertainty.spec import UncertaintySpec

EVIL = "<script>alert('x')</script> & co"


@functools.cache
def _library():
    return load_criteria()


def _check(
    check_id,
    criterion_id,
    values,
    *,
    condition="hover",
    axis="pitch",
    metric="bandwidth",
    gate=True,
    required_level=1,
    analytic=None,
    reason=None,
):
    criterion = _library().get(criterion_id)
    level = evaluate(criterion, values)
    passed = level.level is not None and level.level <= required_level
    if level.level is None:
        reason = reason or level.reason
    elif not passed:
        reason = f"Level {level.level} where Level {required_level} is required"
    chart = chart_data(criterion)
    points = [list(values.values())] if chart and None not in values.values() else []
    return CheckResult(
        id=check_id,
        metric=metric,
        condition=condition,
        axis=axis,
        criterion_id=criterion.id,
        criterion_title=criterion.title,
        required_level=required_level,
        gate=gate,
        values=values,
        level=level.level,
        margin_pct=level.margin_pct,
        status=level.status,
        caveat=level.caveat,
        reason=reason,
        passed=passed,
        chart=chart,
        limits=limits_data(criterion),
        points=points,
        detail={"note": "hand-built"},
        analytic=analytic,
    )


def hand_built_results(
    *,
    condition: str = "hover",
    description: str = "Hand-built results.",
    with_fidelity: bool = True,
) -> AssessmentResults:
    """Assessment results built by hand (every number is typed in or evaluated directly)."""
    pitch = bandwidth(control.tf([3.0], [1.0, 0.0]), delay_s=0.08)
    checks = (
        _check(
            "pitch-bandwidth-hover",
            "ads33e.bandwidth.pitch.hover.other_mte",
            {"omega_bw_rad_s": pitch.omega_bw_rad_s, "tau_p_s": pitch.tau_p_s},
            condition=condition,
            analytic=pitch,
        ),
        _check(
            "roll-bandwidth-hover",
            "ads33e.bandwidth.roll.hover.other_mte",
            {"omega_bw_rad_s": 1.2, "tau_p_s": 0.25},
            condition=condition,
            axis="roll",
        ),
        _check(
            "short-period-cruise",
            "mil-f-8785c.short_period.cat_a_c",
            {"zeta": 0.30},
            condition=condition,
            metric="damping",
        ),
        _check(
            "heave-hover",
            "ads33e.heave.hover",
            {"t_hdot_eq_s": None, "tau_hdot_eq_s": None},
            condition=condition,
            axis="heave",
            metric="heave",
            reason="input undefined: t_hdot_eq_s, tau_hdot_eq_s (no collective step flown)",
        ),
        _check(
            "yaw-bandwidth-hover",
            "ads33e.bandwidth.yaw.hover.other_mte",
            {"omega_bw_rad_s": 3.0, "tau_p_s": 0.1},
            condition=condition,
            axis="yaw",
            gate=False,
        ),
    )
    fidelity = ()
    if with_fidelity:
        fidelity = (
            FidelityResult(
                id="trim-hover",
                test_id="1.a",
                test_name="trim, hover",
                condition=condition,
                kind="snapshot",
                model_configuration="interference on",
                status="sourced",
                gate=True,
                checks=(
                    FidelityCheck(
                        "pitch attitude",
                        "theta",
                        "deg",
                        True,
                        0.5,
                        1.5,
                        0.5 / 1.5,
                        None,
                        "±1.5 deg",
                    ),
                    FidelityCheck(
                        "collective", "throttle", "%", False, -7.5, 5.0, 1.5, None, "±5 %"
                    ),
                ),
                alignment=None,
                reference_file="reference/trim-hover.yaml",
            ),
        )
    return AssessmentResults(
        plan_name="hand-built",
        description=description,
        model_name="hand-built-vehicle",
        strict=False,
        checks=checks,
        modes=(
            ConditionModes(
                condition, "hand-built", 3, tuple(modes(control.ss([[-1.0]], [[1.0]], [[1.0]], 0)))
            ),
        ),
        settings={"n_grid": 500},
        provenance={
            "hqcert_version": "0.1.0",
            "git_commit": None,
            "python": "3.11",
            "packages": {"numpy": "2"},
            "random_seed": None,
            "inputs": [
                {"role": "plan", "path": "hand-built.yaml", "sha256": "0" * 64, "bundled": False}
            ],
        },
        fidelity=fidelity,
    )


# --------------------------------------------------------------------------------------------
# Monte Carlo

MC_SEED = 7
MC_SAMPLES = 2500
MC_PARAMETERS = ("mass.inertia.iyy_kg_m2", "control_laws.sensor_delay_s")
#: Samples of the pitch bandwidth check whose metrics are undefined (NaN rows of its cloud).
MC_PITCH_UNDEFINED = (3, 17, 400, 2499)


@dataclass(frozen=True)
class HandBuiltStudy:
    """A Monte Carlo study typed in for the report tests, with the interface the report uses
    of ``hqcert.assess.uncertainty.UncertaintyResults``: ``to_dict()``, ``csv_files()`` (the
    same file names) and the optional ``envelopes``."""

    spec: UncertaintySpec
    design: pd.DataFrame
    metrics: dict[str, pd.DataFrame]
    linearity: dict[str, dict[str, float | None]]
    levels: dict[str, np.ndarray]
    envelopes: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        return {
            "seed": self.spec.seed,
            "samples": self.spec.samples,
            "sampler": self.spec.sampler,
            "batch_size": self.spec.batch_size,
            "confidence": self.spec.confidence,
            "rule": (
                f"P(Level <= required) >= {self.spec.confidence:g} (point estimate, "
                "95 % Wilson interval reported)"
            ),
            "parameters": [p.model_dump(exclude_defaults=True) for p in self.spec.parameters],
            "parameter_ids": list(self.design.columns),
            "model_error": self.linearity,
            "metrics": {
                condition: {c: summary(frame[c].to_numpy()) for c in frame.columns}
                for condition, frame in self.metrics.items()
            },
            "executor": "serial",
        }

    def csv_files(self) -> dict[str, str]:
        seed = self.spec.seed
        files = {f"mc-samples-seed{seed}.csv": self.design.to_csv(lineterminator="\n")}
        for condition, frame in self.metrics.items():
            name = f"mc-metrics-{safe_name(condition)}-seed{seed}.csv"
            files[name] = frame.to_csv(lineterminator="\n")
        frame = pd.DataFrame({k: pd.Series(v, dtype="Int8") for k, v in self.levels.items()})
        frame.index.name = "sample"
        files[f"mc-levels-seed{seed}.csv"] = frame.to_csv(lineterminator="\n")
        return files


def mc_probability(sampled: np.ndarray, required_level: int, drivers, source: str) -> dict:
    """A check's ``probability`` entry as the Monte Carlo writes it, from per-sample Levels."""
    stats = level_probabilities(sampled, 0.025)
    meet = stats.at_least[str(required_level)]
    return {
        "source": source,
        "probabilities": stats.to_dict(),
        "meets_confidence": bool(meet.p >= 0.95),
        "drivers_spearman": [list(d) for d in drivers],
        "reason": None,
    }


def mc_envelope(n: int = 60) -> dict:
    """A MUAD envelope entry: the sampled mismatch band inside boundaries that widen with ω."""
    w = np.logspace(-1, 1.3, n)
    spread = 0.4 + 0.3 * np.log10(w / 0.1)
    return {
        "omega_rad_s": w.tolist(),
        "gain_db_min": (-spread).tolist(),
        "gain_db_max": spread.tolist(),
        "phase_deg_min": (-4 * spread).tolist(),
        "phase_deg_max": (4 * spread).tolist(),
        "gain_upper_db": (2 + spread).tolist(),
        "gain_lower_db": (-2 - spread).tolist(),
        "phase_upper_deg": (10 + 5 * spread).tolist(),
        "phase_lower_deg": (-10 - 5 * spread).tolist(),
        "fraction_inside": 0.9876,
    }


def monte_carlo_results(*, condition: str = "hover", envelopes: bool = True):
    """:func:`hand_built_results` with a Monte Carlo study typed in (seeded, no model run).

    The pitch bandwidth check (chart) and the short-period damping check (threshold) carry
    probabilities and samples; the heave check carries a probability entry without numbers (its
    reason); the roll and yaw checks carry none.
    """
    results = hand_built_results(condition=condition, with_fidelity=False)
    rng = np.random.default_rng(MC_SEED)
    n = MC_SAMPLES
    iyy = rng.normal(1.0, 0.1, n)
    delay = rng.uniform(0.02, 0.06, n)
    design = pd.DataFrame({MC_PARAMETERS[0]: 180.0 * iyy, MC_PARAMETERS[1]: delay})
    design.index.name = "sample"
    checks = {c.id: c for c in results.checks}
    pitch = checks["pitch-bandwidth-hover"]
    omega = pitch.values["omega_bw_rad_s"] / iyy**0.5 + rng.normal(0.0, 0.05, n)
    tau = pitch.values["tau_p_s"] + 4.0 * (delay - 0.02) + rng.normal(0.0, 0.004, n)
    omega[list(MC_PITCH_UNDEFINED)] = np.nan
    tau[list(MC_PITCH_UNDEFINED)] = np.nan
    zeta = 0.30 + 0.05 * (1.0 - iyy) / 0.1 + rng.normal(0.0, 0.01, n)
    library = _library()
    pitch_levels = levels(
        library.get(pitch.criterion_id), {"omega_bw_rad_s": omega, "tau_p_s": tau}
    )
    damping = checks["short-period-cruise"]
    zeta_levels = levels(library.get(damping.criterion_id), {"zeta": zeta})
    replaced = {
        pitch.id: dataclasses.replace(
            pitch,
            probability=mc_probability(
                pitch_levels,
                pitch.required_level,
                [(MC_PARAMETERS[1], -0.9312), (MC_PARAMETERS[0], -0.3021)],
                f"linear model, {n} samples",
            ),
            samples={"omega_bw_rad_s": omega, "tau_p_s": tau, "levels": pitch_levels},
        ),
        damping.id: dataclasses.replace(
            damping,
            probability=mc_probability(
                zeta_levels,
                damping.required_level,
                [(MC_PARAMETERS[0], -0.9801)],
                f"linear model, {n} samples",
            ),
            samples={"zeta": zeta, "levels": zeta_levels},
        ),
        "heave-hover": dataclasses.replace(
            checks["heave-hover"],
            probability={
                "source": "none",
                "probabilities": None,
                "meets_confidence": None,
                "drivers_spearman": [],
                "reason": "a flown (nonlinear) metric: not sampled",
            },
        ),
    }
    spec = UncertaintySpec(
        seed=MC_SEED,
        samples=n,
        sampler="random",
        batch_size=500,
        parameters=(
            {"path": MC_PARAMETERS[0], "distribution": "normal", "std_pct": 10.0},
            {
                "path": MC_PARAMETERS[1],
                "distribution": "uniform",
                "low": 0.02,
                "high": 0.06,
                "note": f"sensor delay {EVIL}",
            },
        ),
    )
    metrics = pd.DataFrame(
        {"pitch.omega_bw_rad_s": omega, "pitch.tau_p_s": tau, "mode.0.zeta": zeta}
    )
    metrics.index.name = "sample"
    study = HandBuiltStudy(
        spec=spec,
        design=design,
        metrics={condition: metrics},
        linearity={
            condition: {
                "curve_error": {MC_PARAMETERS[0]: 0.0123, MC_PARAMETERS[1]: None},
                "interaction_error": 0.004,
            }
        },
        levels={pitch.id: pitch_levels, damping.id: zeta_levels},
        envelopes={condition: {"pitch": mc_envelope()}} if envelopes else {},
    )
    return dataclasses.replace(
        results,
        checks=tuple(replaced.get(c.id, c) for c in results.checks),
        uncertainty=study,
        provenance={**results.provenance, "random_seed": MC_SEED},
    )
