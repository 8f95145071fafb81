"""Rotor-wake interference: load offsets from runs with and without rotors, and the per-rotor
throttle corrections they call for.

Offsets (with rotors − without), each from two independent steady runs with the Welch
standard error ``√(SE₁² + SE₂²)`` and Welch–Satterthwaite degrees of freedom:

- tail lift ``ΔL_t`` [N] and pitching moment ``ΔM_t`` [N m] about the moment reference point
  of the runs (the CG);
- wing/fuselage lift ``ΔL_w`` [N] and pitching moment ``ΔM_w`` [N m];
- per rotor, the thrust change ``ΔT_i`` [N] (installed, among the other rotors, minus
  isolated), the thrust being the lift-direction force of the rotor component.

Re-trim: every rotor first cancels its own thrust change, then the airframe offsets are
shared out with an allocation ``a_F,i`` [N per N of collective lift] and ``a_M,i`` [N per N m
of nose-up moment] (the model's mixer columns, or the minimum-norm allocation from the rotor
positions)::

    ΔT_req,i = −ΔT_i − a_F,i (ΔL_w + ΔL_t) − a_M,i (ΔM_w + ΔM_t)
    throttle_correction_pct_i = ΔT_req,i / (dT/dthrottle)_i

Its variance adds the independent runs' contributions; the tail (or wing) lift and moment
come from one run, so their joint contribution is taken from the batch means of the combined
signal. Verdict per rotor against the collective tolerance (±5 % in CS-FSTD(H) low-speed
trim): ``within`` when the whole confidence interval is inside, ``outside`` when it is
entirely outside, ``inconclusive`` otherwise; the check passes when every rotor is within.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass

import numpy as np
from scipy import stats

from hqcert.aerodata.steady import SteadyLoads
from hqcert.errors import AnalysisError, InputError
from hqcert.validation import positive_float, probability


@dataclass(frozen=True)
class LoadOffset:
    """A load difference (with rotors − without) and its uncertainty."""

    name: str
    value: float
    std: float
    ci_low: float
    ci_high: float
    dof: float
    unit: str

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class RotorCorrection:
    """The re-trim of one rotor.

    Attributes
    ----------
    rotor : str
    delta_thrust_n, delta_thrust_std_n : float
        Its own interference thrust change and standard error [N] (0 when not measured).
    required_delta_thrust_n, required_delta_thrust_std_n : float
        Thrust change that restores the isolated trim [N].
    contributions_n : dict
        ``rotor``, ``wing``, ``tail`` parts of the required change [N].
    thrust_per_pct_n : float
        Thrust–throttle slope [N per throttle %].
    throttle_correction_pct, throttle_correction_std_pct : float
        Throttle correction [%] and standard error.
    ci_low_pct, ci_high_pct : float
        Its confidence interval [%].
    verdict : {"within", "outside", "inconclusive"}
    """

    rotor: str
    delta_thrust_n: float
    delta_thrust_std_n: float
    required_delta_thrust_n: float
    required_delta_thrust_std_n: float
    contributions_n: dict
    thrust_per_pct_n: float
    throttle_correction_pct: float
    throttle_correction_std_pct: float
    ci_low_pct: float
    ci_high_pct: float
    dof: float
    verdict: str

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class InterferenceResult:
    """Interference offsets and throttle corrections at one flight condition.

    Attributes
    ----------
    alpha_deg, speed_m_s : float
    tail_delta_lift_n, tail_delta_moment_nm, wing_delta_lift_n, wing_delta_moment_nm :
        LoadOffset or None
    rotor_delta_thrust : dict of str to LoadOffset
    corrections : tuple of RotorCorrection
    tolerance_pct : float
    confidence : float
    passed : bool
        Every rotor's correction within the tolerance.
    verdict : str
    """

    alpha_deg: float
    speed_m_s: float
    tail_delta_lift_n: LoadOffset | None
    tail_delta_moment_nm: LoadOffset | None
    wing_delta_lift_n: LoadOffset | None
    wing_delta_moment_nm: LoadOffset | None
    rotor_delta_thrust: dict
    corrections: tuple[RotorCorrection, ...]
    tolerance_pct: float
    confidence: float
    passed: bool
    verdict: str

    def to_dict(self) -> dict:
        def offset(value):
            return None if value is None else value.to_dict()

        return {
            "alpha_deg": self.alpha_deg,
            "speed_m_s": self.speed_m_s,
            "tail_delta_lift_n": offset(self.tail_delta_lift_n),
            "tail_delta_moment_nm": offset(self.tail_delta_moment_nm),
            "wing_delta_lift_n": offset(self.wing_delta_lift_n),
            "wing_delta_moment_nm": offset(self.wing_delta_moment_nm),
            "rotor_delta_thrust": {k: v.to_dict() for k, v in self.rotor_delta_thrust.items()},
            "corrections": [c.to_dict() for c in self.corrections],
            "tolerance_pct": self.tolerance_pct,
            "confidence": self.confidence,
            "passed": self.passed,
            "verdict": self.verdict,
        }


# ----------------------------------------------------------------------------- helpers
def _combination(loads: SteadyLoads, weights: Mapping[str, float]) -> tuple[float, float, int]:
    """Mean, variance of the mean and batches − 1 of ``Σ w_q · q`` over one run's loads."""
    z = sum(w * np.asarray(loads[q].batch_means) for q, w in weights.items())
    mean = sum(w * loads[q].mean for q, w in weights.items())
    return float(mean), float(np.var(z, ddof=1) / z.size), int(z.size - 1)


def _welch_dof(parts: Sequence[tuple[float, int]]) -> float:
    total = sum(v for v, _ in parts)
    denominator = sum(v * v / d for v, d in parts if d > 0 and v > 0)
    return float(total**2 / denominator) if denominator > 0 else float("inf")


def load_offset(
    with_rotors: SteadyLoads,
    without: SteadyLoads,
    quantity: str,
    name: str,
    confidence: float = 0.95,
) -> LoadOffset:
    """``quantity`` with rotors minus without, with the Welch interval."""
    m1, v1, d1 = _combination(with_rotors, {quantity: 1.0})
    m0, v0, d0 = _combination(without, {quantity: 1.0})
    std = float(np.sqrt(v1 + v0))
    dof = _welch_dof([(v1, d1), (v0, d0)])
    half = float(stats.t.ppf(0.5 + 0.5 * confidence, min(dof, 1e6)) * std)
    value = m1 - m0
    return LoadOffset(name, value, std, value - half, value + half, dof, with_rotors[quantity].unit)


def allocation_from_positions(x_m: Sequence[float], y_m: Sequence[float]) -> np.ndarray:
    """Minimum-norm thrust allocation (n, 2): per rotor, thrust [N] per N of collective lift
    and per N m of nose-up pitching moment, with zero rolling moment.

    Rotor thrust T_i (up) at (x_i, y_i) from the CG gives lift ΣT_i, pitching moment
    Σ x_i T_i and rolling moment −Σ y_i T_i.
    """
    x = np.asarray(x_m, dtype=float)
    y = np.asarray(y_m, dtype=float)
    effect = np.vstack([np.ones_like(x), x, -y])
    return np.linalg.pinv(effect)[:, :2]


def interference_corrections(
    *,
    rotor_names: Sequence[str],
    thrust_per_pct_n: float | Sequence[float],
    tail: tuple[SteadyLoads, SteadyLoads] | None = None,
    wing: tuple[SteadyLoads, SteadyLoads] | None = None,
    rotors: Mapping[str, tuple[SteadyLoads, SteadyLoads]] | None = None,
    allocation: np.ndarray | None = None,
    rotor_position_m: np.ndarray | None = None,
    tolerance_pct: float = 5.0,
    confidence: float = 0.95,
) -> InterferenceResult:
    """Interference offsets and per-rotor throttle corrections (see the module text).

    Parameters
    ----------
    rotor_names : sequence of str
        All lift rotors, in the order of ``allocation`` and ``thrust_per_pct_n``.
    thrust_per_pct_n : float or sequence of float
        Thrust–throttle slope dT/dthrottle [N per %], one value or one per rotor.
    tail, wing : (SteadyLoads, SteadyLoads), optional
        (with rotors, without rotors) runs of the tail and of the wing/fuselage; moments about
        the CG.
    rotors : mapping of str to (SteadyLoads, SteadyLoads), optional
        Per rotor (installed, isolated) runs.
    allocation : array_like, shape (n_rotors, 2), optional
        Thrust per N of lift and per N m of pitching moment; default from
        ``rotor_position_m``.
    rotor_position_m : array_like, shape (n_rotors, 2), optional
        Rotor (x, y) relative to the CG [m], for the default allocation.
    tolerance_pct : float
        Collective (throttle) tolerance [%].
    confidence : float

    Returns
    -------
    InterferenceResult

    Raises
    ------
    InputError
        Wrong shapes, unknown rotor names, a non-positive thrust–throttle slope, runs at
        different α or speed.
    AnalysisError
        Nothing to compare.
    """
    confidence = probability(confidence, "confidence")
    tolerance_pct = positive_float(tolerance_pct, "tolerance_pct")
    names = tuple(rotor_names)
    n = len(names)
    rotors = dict(rotors or {})
    unknown = sorted(set(rotors) - set(names))
    if unknown:
        raise InputError(f"rotor runs for unknown rotors {unknown}; the rotors are {list(names)}")
    if tail is None and wing is None and not rotors:
        raise AnalysisError("no interference runs: give tail, wing or rotor pairs")
    slope = np.broadcast_to(np.asarray(thrust_per_pct_n, dtype=float), (n,)).copy()
    if not np.all(np.isfinite(slope)) or np.any(slope <= 0):
        raise InputError(
            "the thrust–throttle slope must be positive and finite", field="thrust_per_pct_n"
        )
    if allocation is None:
        if rotor_position_m is None:
            raise InputError("give the allocation or the rotor positions")
        position = np.asarray(rotor_position_m, dtype=float)
        if position.shape != (n, 2):
            raise InputError(f"rotor_position_m must have shape ({n}, 2)")
        allocation = allocation_from_positions(position[:, 0], position[:, 1])
    allocation = np.asarray(allocation, dtype=float)
    if allocation.shape != (n, 2):
        raise InputError(f"allocation must have shape ({n}, 2), got {allocation.shape}")
    runs = [r for pair in (tail, wing, *rotors.values()) if pair is not None for r in pair]
    conditions = {(round(r.alpha_deg, 6), round(r.run.speed_m_s, 6)) for r in runs}
    if len(conditions) > 1:
        raise InputError(f"interference runs at different conditions (α, U): {sorted(conditions)}")
    alpha, speed = next(iter(conditions))

    offsets = {}
    for label, pair in (("tail", tail), ("wing", wing)):
        if pair is None:
            offsets[label] = (None, None)
            continue
        offsets[label] = (
            load_offset(*pair, "lift_n", f"{label}_delta_lift_n", confidence),
            load_offset(*pair, "pitch_nm", f"{label}_delta_moment_nm", confidence),
        )
    rotor_offsets = {
        name: load_offset(*rotors[name], "lift_n", f"delta_thrust_{name}_n", confidence)
        for name in names
        if name in rotors
    }
    corrections = []
    for i, name in enumerate(names):
        a_f, a_m = allocation[i]
        parts: list[tuple[float, int]] = []  # (variance, dof) of independent runs
        contributions = {"rotor": 0.0, "wing": 0.0, "tail": 0.0}
        for label, pair in (("tail", tail), ("wing", wing)):
            if pair is None:
                continue
            weights = {"lift_n": -a_f, "pitch_nm": -a_m}
            m1, v1, d1 = _combination(pair[0], weights)
            m0, v0, d0 = _combination(pair[1], weights)
            contributions[label] = m1 - m0
            parts += [(v1, d1), (v0, d0)]
        own = rotor_offsets.get(name)
        if own is not None:
            m1, v1, d1 = _combination(rotors[name][0], {"lift_n": -1.0})
            m0, v0, d0 = _combination(rotors[name][1], {"lift_n": -1.0})
            contributions["rotor"] = m1 - m0
            parts += [(v1, d1), (v0, d0)]
        required = sum(contributions.values())
        variance = sum(v for v, _ in parts)
        dof = _welch_dof(parts)
        std = float(np.sqrt(variance))
        pct = required / slope[i]
        pct_std = std / slope[i]
        half = float(stats.t.ppf(0.5 + 0.5 * confidence, min(dof, 1e6)) * pct_std)
        lo, hi = pct - half, pct + half
        if -tolerance_pct <= lo and hi <= tolerance_pct:
            verdict = "within"
        elif hi < -tolerance_pct or lo > tolerance_pct:
            verdict = "outside"
        else:
            verdict = "inconclusive"
        corrections.append(
            RotorCorrection(
                rotor=name,
                delta_thrust_n=0.0 if own is None else own.value,
                delta_thrust_std_n=0.0 if own is None else own.std,
                required_delta_thrust_n=float(required),
                required_delta_thrust_std_n=std,
                contributions_n={k: float(v) for k, v in contributions.items()},
                thrust_per_pct_n=float(slope[i]),
                throttle_correction_pct=float(pct),
                throttle_correction_std_pct=float(pct_std),
                ci_low_pct=float(lo),
                ci_high_pct=float(hi),
                dof=dof,
                verdict=verdict,
            )
        )
    passed = all(c.verdict == "within" for c in corrections)
    worst = max(corrections, key=lambda c: abs(c.throttle_correction_pct))
    bad = [c.rotor for c in corrections if c.verdict != "within"]
    verdict = (
        f"{'PASS' if passed else 'FAIL'}: largest throttle correction "
        f"{worst.throttle_correction_pct:+.2f} % on {worst.rotor} "
        f"[{worst.ci_low_pct:+.2f}, {worst.ci_high_pct:+.2f}] against ±{tolerance_pct:g} %"
        + ("" if passed else f"; not shown within tolerance: {', '.join(bad)}")
    )
    return InterferenceResult(
        alpha_deg=float(alpha),
        speed_m_s=float(speed),
        tail_delta_lift_n=offsets["tail"][0],
        tail_delta_moment_nm=offsets["tail"][1],
        wing_delta_lift_n=offsets["wing"][0],
        wing_delta_moment_nm=offsets["wing"][1],
        rotor_delta_thrust=rotor_offsets,
        corrections=tuple(corrections),
        tolerance_pct=float(tolerance_pct),
        confidence=confidence,
        passed=passed,
        verdict=verdict,
    )
