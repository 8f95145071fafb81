"""The registry of check kinds: each kind of a plan's checks (its ``metric``) in one place.

A kind declares

* its **evidence**: what it asks of a flight condition beyond the trim, the linear model and its
  modes (:meth:`CheckKind.requests`: the manoeuvres to fly, e.g. sweeps of an axis, attitude
  changes, a collective step, turbulence records of a level; the run flies all of a
  condition's manoeuvres from its trim in one batch), and
  for the Monte Carlo how it is sampled (:attr:`CheckKind.sampling`: by the batched linear engine,
  by the batched integrator, or not) with the sampled metric columns it reads;
* its **evaluation** (:meth:`CheckKind.measure`): the criterion's input values, Level, detail and
  chart points from the evidence;
* its **report renderer** (:attr:`CheckKind.renderer`): the macro of
  ``report/templates/kinds.html.j2`` that shows its metric detail, or none.

:data:`KINDS` maps the ``metric`` name to the kind; :func:`kind_of` is the one place that reads
the name. The evidence object a kind measures is the run's ``ConditionEvidence`` (trim, linear
model, modes and the flown studies of one condition) or, for a failure transient, the flown
sudden failure.
"""

from __future__ import annotations

from collections.abc import Hashable
from dataclasses import dataclass
from typing import Literal

import numpy as np

from hqcert.assess.cruise import judge_mode
from hqcert.axes import AXES
from hqcert.criteria.library import Criterion, LevelResult
from hqcert.criteria.modes import axis_mode
from hqcert.errors import InputError
from hqcert.metrics.bandwidth import BandwidthResult
from hqcert.metrics.modes import Mode

#: Turbulence check quantity → the flown record's value it reads.
_TURBULENCE_QUANTITIES = {"attitude_rms": "attitude_rms_deg", "saturation": "saturated_fraction"}


@dataclass(frozen=True)
class Measured:
    """What the evaluation of one check gives (before its verdict against the required Level).

    Attributes
    ----------
    values : dict
        The criterion's input values (units in the keys); None where undefined.
    level : LevelResult
        The criterion's Level of ``values``.
    detail : dict
        The metric's own result (JSON-able).
    points : list of [x, y]
        Chart points.
    reason : str or None
        Why the metric is undefined, or a flag to report.
    analytic, identified : optional
        The frequency responses behind a bandwidth check (for the Bode figure).
    """

    values: dict
    level: LevelResult
    detail: dict
    points: list
    reason: str | None = None
    analytic: BandwidthResult | None = None
    identified: object | None = None


class CheckKind:
    """A kind of check. Subclasses set :attr:`name` and implement :meth:`measure`.

    Attributes
    ----------
    name : str
        The plan's ``metric``.
    sampling : {"linear", "flown", None}
        How the Monte Carlo samples it: the batched linear engine, the batched integrator
        (nonlinear samples), or not at all.
    renderer : str or None
        Macro of ``report/templates/kinds.html.j2`` for the metric detail.
    input_files : tuple of str
        Roles of the bundled requirement files the evidence reads besides the criteria (their
        hashes go into the provenance).
    """

    name: str = ""
    sampling: Literal["linear", "flown"] | None = None
    renderer: str | None = None
    input_files: tuple[str, ...] = ()

    def axis(self, check) -> str:
        """The axis a report files the check under."""
        return check.axis

    def requests(self, check) -> dict[str, Hashable]:
        """Evidence the check asks of its condition beyond trim, linear model and modes."""
        return {}

    def measure(self, check, evidence, judge, criterion: Criterion) -> Measured:
        """The criterion's input values and Level of the check, from the evidence.

        ``judge(values, row=None)`` gives the criterion's Level of values as computed (at
        their full-scale equivalents when the plan states a similarity rule).
        """
        raise NotImplementedError

    def sampled(self, check) -> Literal["linear", "flown"] | None:
        """How the Monte Carlo samples this check (see :attr:`sampling`)."""
        return self.sampling

    def not_sampled_reason(self, check) -> str:
        """Why the check has no Monte Carlo probability (when :meth:`sampled` is not linear)."""
        return (
            "a flown (nonlinear) metric: sampled only for quickness, when the study varies "
            "inertias or motor time constants and nonlinear_samples > 0"
        )

    def sample_columns(self, check, tracked_modes: dict[str, int]) -> dict[str, str] | str:
        """Criterion input → column of the batched linear metrics, or why it is not sampled."""
        raise NotImplementedError

    def sample_source(self, check) -> str:
        """What the Monte Carlo values of the check come from (reported)."""
        return "linear model"

    def tracked_mode(self, check, modes: tuple[Mode, ...]) -> complex | None:
        """The nominal closed-loop pole whose samples the check reads (mode checks)."""
        return None

    def band_rad_s(self, check) -> tuple[float, float] | None:
        """The frequency band the check searches (frequency-response checks)."""
        return None

    def disturbance(self, check) -> str | None:
        """The atmospheric disturbance level the check is flown in; None: calm air."""
        return None


def _judged(judge, values: dict, detail: dict, **more) -> Measured:
    return Measured(values, judge(values), detail, [], **more)


class Bandwidth(CheckKind):
    """ω_BW and τp of the attitude response: analytic (exact delays) or identified from sweeps."""

    name = "bandwidth"
    sampling = "linear"
    renderer = "bandwidth"

    def requests(self, check) -> dict[str, Hashable]:
        return {"identified_bandwidth": check.axis} if check.source == "identified" else {}

    def measure(self, check, evidence, judge, criterion: Criterion) -> Measured:
        analytic = evidence.analytic_bandwidth(check.axis, check.band_rad_s)
        metric, identified, reason = analytic, None, None
        if check.source == "identified":
            identified = evidence.identified[check.axis]
            metric = identified.bandwidth
            detail = {"analytic": analytic.to_dict(), "identified": identified.to_dict()}
            reason = "; ".join(identified.flags) or None
        else:
            detail = analytic.to_dict()
        values = {
            "omega_bw_rad_s": None if metric is None else metric.omega_bw_rad_s,
            "tau_p_s": None if metric is None else metric.tau_p_s,
        }
        if identified is not None and identified.flags:
            values = dict.fromkeys(values)
        points = (
            [[values["omega_bw_rad_s"], values["tau_p_s"]]] if None not in values.values() else []
        )
        return Measured(
            values,
            judge(values),
            detail,
            points,
            reason or (None if metric is None else metric.reason),
            analytic,
            None if identified is None else identified.identified,
        )

    def sampled(self, check) -> Literal["linear", "flown"] | None:
        return "linear" if check.source == "analytic" else None

    def not_sampled_reason(self, check) -> str:
        return "identified from flown sweeps: its analytic counterpart carries the probability"

    def sample_columns(self, check, tracked_modes: dict[str, int]) -> dict[str, str] | str:
        axis = check.axis
        return {"omega_bw_rad_s": f"{axis}.omega_bw_rad_s", "tau_p_s": f"{axis}.tau_p_s"}

    def band_rad_s(self, check) -> tuple[float, float] | None:
        return tuple(check.band_rad_s)


class Quickness(CheckKind):
    """Attitude quickness of each attitude change flown; the worst point decides."""

    name = "quickness"
    sampling = "flown"

    def requests(self, check) -> dict[str, Hashable]:
        return {"quickness": (check.axis, tuple(check.changes_deg))}

    def measure(self, check, evidence, judge, criterion: Criterion) -> Measured:
        study = evidence.quickness(check.axis, tuple(check.changes_deg))
        level, values, points = _worst_point(judge, study)
        return Measured(values, level, study.to_dict(), points)


class ControlPower(CheckKind):
    """Achievable rate with full stick both ways, against the row of the agility class."""

    name = "control_power"

    def requests(self, check) -> dict[str, Hashable]:
        return {"control_power": check.axis}

    def measure(self, check, evidence, judge, criterion: Criterion) -> Measured:
        power = evidence.control_power[check.axis]
        values = {"achievable_rate_deg_s": power.rate_deg_s}
        return Measured(values, judge(values, row=check.agility), power.to_dict(), [])


class Damping(CheckKind):
    """ζ of the least-damped oscillatory mode dominated by the axis (a real mode: ζ = 1)."""

    name = "damping"
    sampling = "linear"

    def measure(self, check, evidence, judge, criterion: Criterion) -> Measured:
        mode, why = axis_mode(evidence.modes, check.axis)
        if mode is None:
            mode, why = _subsidence(evidence.modes, check.axis, why)
        values = dict.fromkeys(criterion.inputs)
        if mode is not None:
            found = {
                "zeta": mode.zeta,
                "omega_n_rad_s": mode.omega_n_rad_s,
                "sigma_rad_s": mode.real,
                "omega_d_rad_s": abs(mode.imag),
            }
            values = {k: found[k] for k in criterion.inputs}
        detail = {"mode": None if mode is None else mode.to_dict(), "selection": why}
        return _judged(judge, values, detail, reason=None if mode is not None else why)

    def sample_columns(self, check, tracked_modes: dict[str, int]) -> dict[str, str] | str:
        if check.id not in tracked_modes:
            return "no nominal mode of the axis to follow through the samples"
        i = tracked_modes[check.id]
        return {
            "zeta": f"mode.{i}.zeta",
            "omega_n_rad_s": f"mode.{i}.omega_n_rad_s",
            "sigma_rad_s": f"mode.{i}.real_1_s",
            "omega_d_rad_s": f"mode.{i}.imag_rad_s",
        }

    def tracked_mode(self, check, modes: tuple[Mode, ...]) -> complex | None:
        mode, _ = axis_mode(modes, check.axis)
        return None if mode is None else complex(mode.real, mode.imag)


class FixedWingMode(CheckKind):
    """A MIL-F-8785C modal criterion on the bare-airframe mode its criterion names."""

    name = "mode"

    def axis(self, check) -> str:
        return "attitude"

    def measure(self, check, evidence, judge, criterion: Criterion) -> Measured:
        judged = judge_mode(criterion, evidence.bare_airframe_modes)
        values = {k: judged.quantities[k] for k in criterion.inputs}
        detail = {
            "mode": None if judged.chosen is None else judged.chosen.to_dict(),
            "selection": judged.mode_reason,
        }
        return Measured(values, judge(values), detail, [], judged.mode_reason)

    def not_sampled_reason(self, check) -> str:
        return "a bare-airframe mode: the Monte Carlo samples the closed loop"


class Heave(CheckKind):
    """T_ḣeq and τ_ḣeq fitted to the height-rate response to a collective step in hover."""

    name = "heave"
    sampling = "linear"

    def axis(self, check) -> str:
        return "heave"

    def requests(self, check) -> dict[str, Hashable]:
        return {"heave": check.step_pct}

    def measure(self, check, evidence, judge, criterion: Criterion) -> Measured:
        fit = evidence.heave(check.step_pct)
        values = {"t_hdot_eq_s": fit.t_hdot_eq_s, "tau_hdot_eq_s": fit.tau_hdot_eq_s}
        return _judged(judge, values, fit.to_dict(), reason=fit.reason)

    def sample_columns(self, check, tracked_modes: dict[str, int]) -> dict[str, str] | str:
        return {"t_hdot_eq_s": "heave.t_hdot_eq_s", "tau_hdot_eq_s": "heave.tau_hdot_eq_s"}

    def sample_source(self, check) -> str:
        return "linear model heave fit"


class Coupling(CheckKind):
    """Pitch→roll or roll→pitch off-axis attitude ratio within 4 s."""

    name = "coupling"

    def axis(self, check) -> str:
        return check.direction

    def requests(self, check) -> dict[str, Hashable]:
        return {"coupling": None}

    def measure(self, check, evidence, judge, criterion: Criterion) -> Measured:
        coupling = getattr(evidence.coupling, check.direction)
        values = {"off_axis_attitude_ratio": coupling.off_axis_attitude_ratio}
        return _judged(judge, values, coupling.to_dict(), reason=coupling.reason)


class Turbulence(CheckKind):
    """Hands-off flight in seeded records of a turbulence level: the worst record decides."""

    name = "turbulence"
    input_files = ("disturbance levels",)

    def axis(self, check) -> str:
        return "attitude"

    def requests(self, check) -> dict[str, Hashable]:
        return {"turbulence": ((check.records, check.duration_s), check.level)}

    def measure(self, check, evidence, judge, criterion: Criterion) -> Measured:
        detail = evidence.turbulence(check.records, check.duration_s)[check.level]
        quantity = _TURBULENCE_QUANTITIES[check.quantity]
        values = {quantity: detail[quantity]}
        level = judge(values)
        reason = None
        if not np.isfinite(values[quantity]):
            reason = f"{level.reason}: a turbulence record departs (attitude change beyond 30 deg)"
        return Measured(values, level, detail, [], reason)

    def disturbance(self, check) -> str | None:
        return check.level


class FailureTransient(CheckKind):
    """The sudden failure flown hands off from the nominal trim: the peak attitude change."""

    name = "failure_transient"

    def axis(self, check) -> str:
        return "attitude"

    def measure(self, check, evidence, judge, criterion: Criterion) -> Measured:
        values, detail = evidence.transient()
        level = judge(values)
        reason = detail.get("reason")
        if values["peak_attitude_change_deg"] == np.inf:
            reason = (
                f"{level.reason}: departs {detail['time_to_depart_s']:.2f} s after the failure "
                "(attitude change beyond 30 deg)"
            )
        return Measured(values, level, detail, [], reason)


#: Every check kind by its ``metric`` name.
KINDS: dict[str, CheckKind] = {
    kind.name: kind
    for kind in (
        Bandwidth(),
        Quickness(),
        ControlPower(),
        Damping(),
        FixedWingMode(),
        Heave(),
        Coupling(),
        Turbulence(),
        FailureTransient(),
    )
}


def kind_of(check) -> CheckKind:
    """The kind of a check (a plan check or a check result), by its ``metric``.

    Raises
    ------
    InputError
        For a metric no kind declares.
    """
    try:
        return KINDS[check.metric]
    except KeyError:
        raise InputError(
            f"check {check.id}: unknown metric {check.metric!r}; known: {', '.join(KINDS)}"
        ) from None


def _subsidence(all_modes: tuple[Mode, ...], axis: str, why: str) -> tuple[Mode | None, str]:
    """Without an oscillatory mode on the axis, its dominant stable real mode (ζ = 1)."""
    states = AXES[axis].states
    real = [
        (sum(p for s, p in m.dominant_states if s in states), m)
        for m in all_modes
        if m.imag == 0.0 and m.real < 0.0
    ]
    share, mode = max(real, key=lambda sm: sm[0], default=(0.0, None))
    if mode is None or share == 0.0:
        return None, why
    return mode, (
        f"{why}; the axis responds through the real mode λ = {mode.real:.4g} 1/s "
        f"(share {share:.2f} of {', '.join(states)}), damping ratio 1"
    )


def _worst_point(judge, study) -> tuple[LevelResult, dict, list]:
    """Level of a point series: the worst point decides (undefined if any is undefined)."""
    results, points = [], []
    for p in study.points:
        values = {"attitude_change_min_deg": p.min_change_deg, "quickness_per_s": p.q_per_s}
        results.append((judge(values), values))
        if None not in values.values():
            points.append([values["attitude_change_min_deg"], values["quickness_per_s"]])
    undefined = [r for r, _ in results if r.level is None]
    worst = (
        undefined[0]
        if undefined
        else max(
            results,
            key=lambda rv: (
                rv[0].level,
                -(rv[0].margin_pct if rv[0].margin_pct is not None else 0.0),
            ),
        )[0]
    )
    worst_values = next(v for r, v in results if r is worst)
    return worst, worst_values, points
