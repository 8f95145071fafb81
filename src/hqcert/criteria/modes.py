"""The mode of a linear model that a modal criterion reads, and the quantities it reads.

Classification rule
-------------------
Each mode kind names a group of body states and a mode type:

==================  ===========  ===========  ======================================
kind                states       type         criteria
==================  ===========  ===========  ======================================
short_period        w, q         oscillatory  MIL-F-8785C, cruise (fixed wing)
phugoid             u, theta     oscillatory
dutch_roll          v, r         oscillatory
roll_subsidence     p            real
spiral              phi, r       real
mid_term pitch      theta, q     oscillatory  ADS-33E mid-term damping, hover
mid_term roll       phi, p       oscillatory
mid_term yaw        r, psi       oscillatory
==================  ===========  ===========  ======================================

A mode's *share* of a group is the sum of the participation factors of the group's states among
its dominant states (:attr:`Mode.dominant_states`; states below the dominant-state threshold count
as 0). A mode is oscillatory when ``Im λ > 0`` (one member of each complex pair) and real when
``Im λ = 0``. A mode is *dominated* by a kind when it has the kind's type, a positive share of the
kind's states, and no smaller share than of any other kind of the same type and family (the five
fixed-wing kinds, or the three hover axes). The candidates of a kind are the modes it dominates,
largest share first. The chosen mode of a fixed-wing kind is the first candidate; for the hover
mid-term damping, whose limit applies to every oscillatory mode of the axis, it is the least
damped candidate.

The heading ``psi`` of a fixed-wing model is a pure integrator: its ``λ = 0`` mode is dominated by
``psi`` alone and is a candidate of no fixed-wing kind. An overdamped short period (two real
modes) is not a short-period candidate.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

from hqcert.axes import AXES
from hqcert.metrics.modes import Mode

QUANTITIES = ("zeta", "omega_n_rad_s", "zeta_omega_n_rad_s", "t_double_s", "tau_r_s")


@dataclass(frozen=True)
class _Kind:
    states: tuple[str, ...]
    oscillatory: bool


_FIXED_WING: dict[str, _Kind] = {
    "short_period": _Kind(("w", "q"), oscillatory=True),
    "phugoid": _Kind(("u", "theta"), oscillatory=True),
    "dutch_roll": _Kind(("v", "r"), oscillatory=True),
    "roll_subsidence": _Kind(("p",), oscillatory=False),
    "spiral": _Kind(("phi", "r"), oscillatory=False),
}
_HOVER: dict[str, _Kind] = {
    name: _Kind(axis.states, oscillatory=True) for name, axis in AXES.items()
}


@dataclass(frozen=True)
class ModeChoice:
    """The mode that a modal criterion reads.

    Parameters
    ----------
    kind : str
        The mode kind, e.g. ``"short_period"`` or ``"mid_term.yaw"``.
    mode : Mode or None
        The chosen mode (see the module rule); ``None`` when there is no candidate.
    candidates : tuple of Mode
        Every mode dominated by the kind, largest share first.
    reason : str or None
        Why ``mode`` is ``None``.
    """

    kind: str
    mode: Mode | None
    candidates: tuple[Mode, ...]
    reason: str | None = None

    @property
    def quantities(self) -> dict[str, float | None]:
        """:func:`mode_quantities` of the chosen mode; every quantity ``None`` without a mode."""
        if self.mode is None:
            return dict.fromkeys(QUANTITIES)
        return mode_quantities(self.mode)


def mode_quantities(mode: Mode) -> dict[str, float | None]:
    """The quantities that modal criteria read from one mode.

    Parameters
    ----------
    mode : Mode
        The mode, eigenvalue ``λ`` [1/s].

    Returns
    -------
    dict of str to float or None
        ``zeta`` damping ratio [-] (``None`` for ``λ = 0``); ``omega_n_rad_s`` natural frequency
        ``|λ|`` [rad/s]; ``zeta_omega_n_rad_s`` ``ζ ωn = -Re λ`` [rad/s]; ``t_double_s`` time to
        double amplitude ``ln 2 / Re λ`` [s], infinite when ``Re λ ≤ 0`` (the mode never
        doubles); ``tau_r_s`` time constant ``-1/λ`` [s] of a real mode, infinite when
        ``λ ≥ 0`` (the mode never subsides), ``None`` for an oscillatory mode.
    """
    tau_r_s = None
    if mode.imag == 0.0:
        tau_r_s = -1.0 / mode.real if mode.real < 0.0 else math.inf
    return {
        "zeta": mode.zeta,
        "omega_n_rad_s": mode.omega_n_rad_s,
        "zeta_omega_n_rad_s": -mode.real,
        "t_double_s": mode.t_double_s if mode.t_double_s is not None else math.inf,
        "tau_r_s": tau_r_s,
    }


def short_period(modes: Sequence[Mode]) -> ModeChoice:
    """The short-period mode: oscillatory, dominated by ``w`` and ``q``."""
    return _choose(modes, _FIXED_WING, "short_period")


def phugoid(modes: Sequence[Mode]) -> ModeChoice:
    """The phugoid mode: oscillatory, dominated by ``u`` and ``theta``."""
    return _choose(modes, _FIXED_WING, "phugoid")


def dutch_roll(modes: Sequence[Mode]) -> ModeChoice:
    """The Dutch-roll mode: oscillatory, dominated by ``v`` and ``r``."""
    return _choose(modes, _FIXED_WING, "dutch_roll")


def roll_subsidence(modes: Sequence[Mode]) -> ModeChoice:
    """The roll subsidence: real, dominated by ``p``."""
    return _choose(modes, _FIXED_WING, "roll_subsidence")


def spiral(modes: Sequence[Mode]) -> ModeChoice:
    """The spiral mode: real, dominated by ``phi`` and ``r``."""
    return _choose(modes, _FIXED_WING, "spiral")


def mid_term(modes: Sequence[Mode], axis: Literal["pitch", "roll", "yaw"]) -> ModeChoice:
    """The oscillatory hover modes of an axis, for the ADS-33E mid-term damping criteria.

    Parameters
    ----------
    modes : sequence of Mode
        Modes of the hover linear model.
    axis : {"pitch", "roll", "yaw"}
        Pitch (``theta``, ``q``), roll (``phi``, ``p``) or yaw (``r``, ``psi``).

    Returns
    -------
    ModeChoice
        The chosen mode is the least damped candidate (smallest ``zeta``); the damping limit
        applies to every candidate (``candidates``).
    """
    if axis not in _HOVER:
        raise ValueError(f"axis must be one of {list(_HOVER)}, got {axis!r}")
    choice = _choose(modes, _HOVER, axis, f"mid_term.{axis}")
    if choice.mode is None:
        return choice
    least_damped = min(choice.candidates, key=lambda mode: mode.zeta)
    return ModeChoice(choice.kind, least_damped, choice.candidates)


def axis_mode(
    modes: Sequence[Mode], axis: Literal["pitch", "roll", "yaw"]
) -> tuple[Mode | None, str]:
    """The hover mode that an axis' mid-term damping criterion reads, and how it was selected.

    Parameters
    ----------
    modes : sequence of Mode
        Modes of the hover linear model.
    axis : {"pitch", "roll", "yaw"}
        The axis.

    Returns
    -------
    mode : Mode or None
        The least damped oscillatory mode dominated by the axis' states (:func:`mid_term`).
    selection : str
        How the mode was selected, or why there is none.
    """
    choice = mid_term(modes, axis)
    if choice.mode is None:
        return None, choice.reason
    states = ", ".join(_HOVER[axis].states)
    return choice.mode, (
        f"least damped of {len(choice.candidates)} oscillatory mode(s) dominated by {states}"
    )


def _share(mode: Mode, states: tuple[str, ...]) -> float:
    """Sum of the participation factors of ``states`` among the dominant states of ``mode``."""
    return sum(participation for state, participation in mode.dominant_states if state in states)


def _choose(
    modes: Sequence[Mode], family: dict[str, _Kind], name: str, label: str | None = None
) -> ModeChoice:
    """Candidates of kind ``name`` of ``family`` and the chosen mode (see the module rule)."""
    kind = family[name]
    rivals = [other.states for other in family.values() if other.oscillatory == kind.oscillatory]
    shares = []
    for mode in modes:
        if not (mode.imag > 0.0 if kind.oscillatory else mode.imag == 0.0):
            continue
        share = _share(mode, kind.states)
        if share > 0.0 and share >= max(_share(mode, states) for states in rivals):
            shares.append((share, mode))
    shares.sort(key=lambda item: -item[0])
    candidates = tuple(mode for _, mode in shares)
    label = label or name
    if not candidates:
        kind_text = "oscillatory" if kind.oscillatory else "real"
        reason = f"no {kind_text} mode dominated by {', '.join(kind.states)}"
        return ModeChoice(label, None, (), reason)
    return ModeChoice(label, candidates[0], candidates)
