"""The transition corridor: where the aircraft trims between hover and wing-borne flight.

For each airspeed the corridor is the range of pitch attitude (level flight, lift rotors
powered, pusher speed solved) in which the aircraft trims within the motor limits (lift rotors
between ω_min and ω_max, pushers between zero thrust and ω_max), the mixer's range, the model's
tables and below the stall angle of the main wing (the angle of attack of its maximum lift
coefficient). Each edge carries the reason the next pitch attitude fails. Beside it, the
wing-borne trim (lift rotors stopped) at the same speed, or why there is none.

The pitch attitudes are tried on a grid; each edge is then refined by bisection between the last
attitude that trims and the first that does not.
"""

from __future__ import annotations

import io
import itertools
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hqcert.atomic import write_bytes_atomic
from hqcert.dynamics.trim import (
    TrimCondition,
    TrimResult,
    stall_angle_deg,
    trim,
    wing_alpha_deg,
)
from hqcert.dynamics.vehicle import build_vehicle
from hqcert.errors import AnalysisError, InputError
from hqcert.model.load import Aircraft

HOVER_REASON = "pitch attitude solved in hover (no range)"

EDGE_KINDS = (
    ("pitch solved in hover", re.escape(HOVER_REASON)),
    ("stall", r"stall"),
    ("pusher negative thrust", r"pusher \S+ would need negative thrust"),
    ("pusher at omega_max", r"pusher \S+ (needs|at) \S+ rad/s,? beyond omega_max"),
    ("lift rotor below omega_min", r"below omega_min"),
    ("lift rotor at omega_max", r"rotor \S+ (needs|at) \S+ rad/s,? beyond omega_max"),
    ("mixer saturates", r"mixer saturates"),
    ("outside a table", r"outside its table"),
    ("no trim found", r"solver did not converge"),
)
"""Short names of the reasons an edge can have, with the pattern of the trim message."""


def short_reason(reason: str | None) -> str | None:
    """A trim failure without its speed prefix and the solver's own words: the limits the last
    iterate reached when the solver stalled, otherwise the limit the solution violates."""
    if reason is None:
        return None
    text = re.sub(r"^cannot trim (wing-borne )?at \S+ m/s: ", "", reason)
    if "limits reached: " in text:
        return "no converged trim; " + text.split("limits reached: ", 1)[1]
    if "; " in text and text.startswith("solver did not converge"):
        return "no converged trim; " + text.split(")", 1)[1].lstrip("; ")
    return text


def edge_kind(reason: str | None) -> str:
    """Short name of an edge reason (``"end of the pitch range"`` when there is none)."""
    if reason is None:
        return "end of the pitch range"
    for kind, pattern in EDGE_KINDS:
        if re.search(pattern, reason):
            return kind
    return "other"


@dataclass(frozen=True)
class CorridorSpeed:
    """The corridor at one airspeed.

    Attributes
    ----------
    speed_m_s : float
        Airspeed [m/s].
    theta_min_deg, theta_max_deg : float or None
        Lowest and highest pitch attitude that trims with the lift rotors powered [deg]; None
        when none does (see ``low_reason``). In hover the single solved attitude.
    low_reason, high_reason : str or None
        Why the aircraft does not trim just below ``theta_min_deg`` / above ``theta_max_deg``;
        None at the end of the searched pitch range; ``HOVER_REASON`` in hover (pitch solved).
    wing_borne_theta_deg : float or None
        Pitch attitude of the wing-borne trim (lift rotors stopped) [deg]; None when there is none.
    wing_borne_reason : str or None
        Why there is no wing-borne trim.
    """

    speed_m_s: float
    theta_min_deg: float | None
    theta_max_deg: float | None
    low_reason: str | None
    high_reason: str | None
    wing_borne_theta_deg: float | None
    wing_borne_reason: str | None

    def to_dict(self) -> dict:
        """JSON-able dict, each reason with its short ``*_kind`` and ``*_summary``."""
        return {
            "speed_m_s": self.speed_m_s,
            "theta_min_deg": self.theta_min_deg,
            "theta_max_deg": self.theta_max_deg,
            "low_reason": self.low_reason,
            "low_kind": edge_kind(self.low_reason),
            "low_summary": short_reason(self.low_reason),
            "high_reason": self.high_reason,
            "high_kind": edge_kind(self.high_reason),
            "high_summary": short_reason(self.high_reason),
            "wing_borne_theta_deg": self.wing_borne_theta_deg,
            "wing_borne_reason": self.wing_borne_reason,
            "wing_borne_summary": short_reason(self.wing_borne_reason),
        }


@dataclass(frozen=True)
class Corridor:
    """The transition corridor of an aircraft (see the module docstring).

    Attributes
    ----------
    aircraft : str
        Model name.
    speeds : tuple of CorridorSpeed
        One entry per airspeed, in the order given.
    pitch_grid_deg : tuple of float
        Pitch attitudes tried before the edges are refined [deg].
    resolution_deg : float
        Width of the bisection bracket left at each edge [deg].
    stall : (str, float)
        Main wing and its stall angle [deg].
    """

    aircraft: str
    speeds: tuple[CorridorSpeed, ...]
    pitch_grid_deg: tuple[float, ...]
    resolution_deg: float
    stall: tuple[str, float]

    def to_dict(self) -> dict:
        """JSON-able summary."""
        return {
            "aircraft": self.aircraft,
            "pitch_grid_deg": list(self.pitch_grid_deg),
            "resolution_deg": self.resolution_deg,
            "stall_surface": self.stall[0],
            "stall_angle_deg": self.stall[1],
            "speeds": [s.to_dict() for s in self.speeds],
        }

    def plot(self, path: str | Path | None = None, *, ax=None):
        """Pitch attitude versus airspeed: the powered-lift band with each edge marked by its
        reason, and the wing-borne trims. Draws on ``ax`` when given (else on a new figure),
        saves to ``path`` (PNG, SVG or PDF by suffix) when given; returns the figure."""
        if ax is None:
            from matplotlib.figure import Figure

            ax = Figure(figsize=(8, 5)).subplots()
        fig = ax.figure
        band = [s for s in self.speeds if s.theta_min_deg is not None]
        v = [s.speed_m_s for s in band]
        ax.fill_between(
            v,
            [s.theta_min_deg for s in band],
            [s.theta_max_deg for s in band],
            color="tab:blue",
            alpha=0.25,
            label="trims, lift rotors powered",
        )
        markers = dict(zip([k for k, _ in EDGE_KINDS], ".v^s*DPXo", strict=True))
        shown = set()
        for s in band:
            for theta, reason in (
                (s.theta_min_deg, s.low_reason),
                (s.theta_max_deg, s.high_reason),
            ):
                kind = edge_kind(reason)
                if kind in ("end of the pitch range", "pitch solved in hover"):
                    continue
                ax.plot(
                    s.speed_m_s,
                    theta,
                    markers.get(kind, "o"),
                    color="tab:red",
                    label=None if kind in shown else f"edge: {kind}",
                )
                shown.add(kind)
        wing = [s for s in self.speeds if s.wing_borne_theta_deg is not None]
        ax.plot(
            [s.speed_m_s for s in wing],
            [s.wing_borne_theta_deg for s in wing],
            "o-",
            color="tab:green",
            label="wing-borne trim, lift rotors stopped",
        )
        ax.axhline(self.stall[1], color="grey", ls=":", lw=1)
        ax.text(
            ax.get_xlim()[0],
            self.stall[1],
            f" {self.stall[0]} stall angle",
            va="bottom",
            fontsize=8,
        )
        ax.set_xlabel("airspeed [m/s]")
        ax.set_ylabel("pitch attitude θ [deg] (level flight)")
        title = ax.set_title(f"{self.aircraft}: transition corridor")
        title.set_parse_math(False)  # the aircraft's name is text, even with a '$' in it
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=3)
        if path is not None:  # one atomic file, staged with the command's other outputs
            buffer = io.BytesIO()
            fig.savefig(buffer, format=Path(path).suffix.lstrip(".").lower(), bbox_inches="tight")
            write_bytes_atomic(path, buffer.getvalue())
        return fig


def _attempt(aircraft: Aircraft, condition: TrimCondition, stall_deg: float):
    """(TrimResult, None) or (None, reason); a trim beyond the wing's stall angle fails."""
    try:
        result = trim(aircraft, condition)
    except AnalysisError as error:
        return None, str(error)
    vehicle = build_vehicle(aircraft, interference=result.interference)
    alpha = wing_alpha_deg(vehicle, result.point.x_vehicle)
    if alpha > stall_deg:
        return None, (
            f"cannot trim at {condition.speed_m_s} m/s: the wing at alpha {alpha:.1f} deg is "
            f"beyond its stall angle {stall_deg:g} deg"
        )
    return result, None


def _refine(aircraft, make, good: float, bad: float, bad_reason: str, stall, resolution):
    """Bisect between a trimming attitude ``good`` and a failing ``bad``; returns the last
    attitude that trims and the reason of the nearest failing one."""
    while abs(bad - good) > resolution:
        middle = 0.5 * (good + bad)
        result, reason = _attempt(aircraft, make(middle), stall)
        if result is not None:
            good = middle
        else:
            bad, bad_reason = middle, reason
    return good, bad_reason


def transition_corridor(
    aircraft: Aircraft,
    speeds_m_s: Sequence[float],
    *,
    pitch_grid_deg: Sequence[float] = tuple(np.arange(-10.0, 20.1, 2.5)),
    resolution_deg: float = 0.5,
    interference: bool | None = None,
    altitude_m: float = 0.0,
) -> Corridor:
    """The transition corridor at the given airspeeds.

    Parameters
    ----------
    aircraft : Aircraft
        The model.
    speeds_m_s : sequence of float
        Airspeeds [m/s] (0 is hover: the pitch attitude is solved there).
    pitch_grid_deg : sequence of float
        Pitch attitudes tried at each speed [deg], increasing.
    resolution_deg : float
        Bisection stops when the bracket of an edge is this narrow [deg].
    interference : bool or None
        Rotor-wake interference with the lift rotors powered; None: as the model file says.
    altitude_m : float
        Altitude [m].

    Returns
    -------
    Corridor

    Raises
    ------
    InputError
        For a negative speed, an empty or unsorted pitch grid or a non-positive resolution.
    """
    grid = [float(t) for t in pitch_grid_deg]
    if not grid or any(b <= a for a, b in itertools.pairwise(grid)):
        raise InputError("pitch_grid_deg must be a non-empty increasing sequence")
    if not resolution_deg > 0:
        raise InputError("resolution_deg must be > 0")
    if any(v < 0 for v in speeds_m_s):
        raise InputError("speeds_m_s must be >= 0")
    stall = stall_angle_deg(build_vehicle(aircraft))
    entries = []
    for speed in map(float, speeds_m_s):
        entries.append(
            _at_speed(aircraft, speed, grid, resolution_deg, interference, altitude_m, stall[1])
        )
    return Corridor(aircraft.name, tuple(entries), tuple(grid), resolution_deg, stall)


def _at_speed(aircraft, speed, grid, resolution, interference, altitude_m, stall) -> CorridorSpeed:
    def make(theta_deg: float | None, lift_rotors="powered") -> TrimCondition:
        return TrimCondition(
            speed_m_s=speed,
            pitch_deg=theta_deg,
            interference=interference,
            altitude_m=altitude_m,
            lift_rotors=lift_rotors,
        )

    wing_theta, wing_reason = None, "no airspeed"
    if speed > 0:
        result, wing_reason = _wing_borne(aircraft, make(None, "stopped"))
        wing_theta = None if result is None else result.theta_deg
    if speed == 0.0:
        result, reason = _attempt(aircraft, make(None), np.inf)
        theta = None if result is None else result.theta_deg
        reason = HOVER_REASON if reason is None else reason
        return CorridorSpeed(speed, theta, theta, reason, reason, None, wing_reason)
    outcomes = [_attempt(aircraft, make(t), stall) for t in grid]
    ok = [i for i, (r, _) in enumerate(outcomes) if r is not None]
    if not ok:
        nearest = int(np.argmin(np.abs(grid)))
        reason = outcomes[nearest][1]
        return CorridorSpeed(speed, None, None, reason, reason, wing_theta, wing_reason)
    low_i, high_i = ok[0], ok[-1]
    low, low_reason = grid[low_i], None
    if low_i > 0:
        low, low_reason = _refine(
            aircraft, make, grid[low_i], grid[low_i - 1], outcomes[low_i - 1][1], stall, resolution
        )
    high, high_reason = grid[high_i], None
    if high_i < len(grid) - 1:
        high, high_reason = _refine(
            aircraft,
            make,
            grid[high_i],
            grid[high_i + 1],
            outcomes[high_i + 1][1],
            stall,
            resolution,
        )
    return CorridorSpeed(speed, low, high, low_reason, high_reason, wing_theta, wing_reason)


def _wing_borne(
    aircraft: Aircraft, condition: TrimCondition
) -> tuple[TrimResult | None, str | None]:
    try:
        return trim(aircraft, condition), None
    except (AnalysisError, InputError) as error:
        return None, str(error)
