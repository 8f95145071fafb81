"""Wind: the motion of the air mass at the aircraft, as seen by its rotors and surfaces.

The vehicle state holds the *inertial* (ground-relative) body velocity and body rates. A wind
object gives, for a batch of states at a time, the air-mass velocity ``V_w`` in body axes [m/s]
and, optionally, the air-mass rotation ``omega_w`` (the rotational gust rates) [rad/s]. Every
aerodynamic load then uses the air-relative motion

.. code-block:: text

    V_air = V - V_w          omega_air = omega - omega_w
    V_air at a point r = V_air + omega_air x r

in the one place where the loads are formed (:func:`hqcert.dynamics.vehicle.total_loads`): the
rotors' inflow and H-force, the pushers' advance ratio, the surfaces' angles and dynamic pressure
and the interference tables all see the air-relative flow; the rigid-body kinematics and the
rotors' gyroscopic moments keep the inertial motion. No wind (``None``) leaves every result
unchanged.

Sign convention of the rotational gust rates: the air-mass velocity at a point ``r`` is
``V_w + omega_w x r``, i.e. ``p_w = dw_w/dy``, ``q_w = -dw_w/dx`` and ``r_w = dv_w/dx`` (body
axes x forward, y right, z down).

Wind objects (all implement :class:`Wind`):

* :class:`SteadyWind`: a mean wind given in the north-east-down frame, optionally with a shear
  profile over height (:class:`ShearProfile`, logarithmic or power law);
* :class:`SampledWind`: time histories per sample (a turbulence record, a discrete gust),
  linearly interpolated at the integrator's stage times;
* :class:`ConstantWind`: a constant body-axis air-mass motion per sample (used to linearise with
  respect to the wind);
* :func:`combine`: the sum of several.

:func:`in_steady_wind` moves a calm-air trim into a steady wind (same air-relative state, the
ground-relative velocity shifted by the wind).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Literal, Protocol

import numpy as np

from hqcert.dynamics.vehicle import STATE_INDEX
from hqcert.errors import InputError
from hqcert.validation import finite_float, positive_float

FOOT_M = 0.3048
KNOT_M_S = 1852.0 / 3600.0
REFERENCE_HEIGHT_M = 20.0 * FOOT_M
"""Height of the MIL-F-8785C reference wind W20 (20 ft) [m]."""

_TIME_RTOL = 1e-9


@dataclass(frozen=True)
class AirMotion:
    """Air-mass motion at the aircraft for a batch, in body axes.

    Attributes
    ----------
    velocity_m_s : numpy.ndarray, shape (n, 3)
        Air-mass velocity ``V_w`` in body axes [m/s].
    rates_rad_s : numpy.ndarray, shape (n, 3), or None
        Air-mass rotation (rotational gust rates) ``p_w, q_w, r_w`` in body axes [rad/s]; None
        for none.
    """

    velocity_m_s: np.ndarray
    rates_rad_s: np.ndarray | None = None


class Wind(Protocol):
    """What the closed loop and the loads need from a wind model."""

    def air_motion(self, t: float | np.ndarray, x: np.ndarray) -> AirMotion:
        """Air-mass motion for states ``x`` (n, n_vehicle_states) at time ``t`` [s] (a scalar,
        or an array (n,) of one time per row)."""
        ...

    def for_sample(self, i: int) -> Wind:
        """The wind of sample ``i`` alone (a batch of one)."""
        ...


def ned_to_body(x: np.ndarray, vectors_ned: np.ndarray) -> np.ndarray:
    """Rotate NED vectors (n, 3) into the body axes of states ``x`` (n, >= 9) (Euler 3-2-1)."""
    phi, theta, psi = (x[:, STATE_INDEX[name]] for name in ("phi", "theta", "psi"))
    sphi, cphi, sth, cth = np.sin(phi), np.cos(phi), np.sin(theta), np.cos(theta)
    spsi, cpsi = np.sin(psi), np.cos(psi)
    n, e, d = vectors_ned[:, 0], vectors_ned[:, 1], vectors_ned[:, 2]
    return np.column_stack(
        [
            cth * cpsi * n + cth * spsi * e - sth * d,
            (sphi * sth * cpsi - cphi * spsi) * n
            + (sphi * sth * spsi + cphi * cpsi) * e
            + sphi * cth * d,
            (cphi * sth * cpsi + sphi * spsi) * n
            + (cphi * sth * spsi - sphi * cpsi) * e
            + cphi * cth * d,
        ]
    )


# ----------------------------------------------------------------------------- shear
@dataclass(frozen=True)
class ShearProfile:
    """Mean wind speed over height relative to its value at a reference height.

    Parameters
    ----------
    law : {"log", "power", "uniform"}
        ``log``: ``W(h) = W_ref ln(h / z0) / ln(h_ref / z0)`` (the MIL-F-8785C low-altitude
        shear form, zero at and below ``z0``); ``power``: ``W(h) = W_ref (h / h_ref)^n``;
        ``uniform``: no shear.
    reference_height_m : float
        Height of the reference speed [m]; default 20 ft (the W20 height).
    roughness_length_m : float
        ``z0`` of the log law [m]; default 0.15 ft, the MIL-F-8785C value for Category C
        (terminal) flight phases; 2 ft for the other phases.
    exponent : float
        ``n`` of the power law [-]; default 1/7.
    """

    law: Literal["log", "power", "uniform"] = "log"
    reference_height_m: float = REFERENCE_HEIGHT_M
    roughness_length_m: float = 0.15 * FOOT_M
    exponent: float = 1.0 / 7.0

    def __post_init__(self):
        if self.law not in ("log", "power", "uniform"):
            raise InputError(f"unknown shear law {self.law!r}; use log, power or uniform")
        positive_float(self.reference_height_m, "reference_height_m")
        positive_float(self.roughness_length_m, "roughness_length_m")
        positive_float(self.exponent, "exponent")
        if self.law == "log" and self.roughness_length_m >= self.reference_height_m:
            raise InputError(
                "roughness_length_m must be below reference_height_m", field="roughness_length_m"
            )

    def factor(self, height_m: float | np.ndarray) -> np.ndarray:
        """``W(h) / W_ref`` at heights above ground ``height_m`` [m] (zero at or below ground)."""
        h = np.maximum(np.asarray(height_m, dtype=float), 0.0)
        if self.law == "uniform":
            return np.ones_like(h)
        if self.law == "power":
            return (h / self.reference_height_m) ** self.exponent
        z0 = self.roughness_length_m
        ratio = np.log(np.maximum(h, z0) / z0) / np.log(self.reference_height_m / z0)
        return ratio


def mean_wind_speed_m_s(
    reference_speed_m_s: float, height_m: float | np.ndarray, shear: ShearProfile | None = None
) -> np.ndarray:
    """Mean wind speed at ``height_m`` [m] from the speed at the profile's reference height.

    Parameters
    ----------
    reference_speed_m_s : float
        Wind speed at the reference height (W20 for the default profile) [m/s].
    height_m : float or array_like
        Height above ground [m].
    shear : ShearProfile, optional
        Default: the logarithmic MIL-F-8785C profile with ``z0`` = 0.15 ft.
    """
    profile = shear or ShearProfile()
    return reference_speed_m_s * profile.factor(height_m)


# ----------------------------------------------------------------------------- wind models
@dataclass(frozen=True)
class SteadyWind:
    """A mean wind fixed to the ground, with an optional shear profile.

    Parameters
    ----------
    speed_m_s : float
        Horizontal wind speed at the profile's reference height (with ``shear``), or everywhere
        (without) [m/s].
    from_deg : float
        Direction the wind blows *from*, clockwise from north [deg] (0: a north wind, which is
        a headwind for an aircraft heading north).
    up_m_s : float
        Vertical air velocity, positive upwards (an updraft) [m/s].
    shear : ShearProfile, optional
        Horizontal speed versus height; None: uniform.
    height_agl_m : float
        Height above ground of the aircraft at ``z_d = 0`` [m]; the height of a state is
        ``height_agl_m - z_d``. Only used with ``shear``.

    Notes
    -----
    The wind is evaluated at the CG height; its variation across the airframe (the rotation a
    vertical gradient induces) is neglected.
    """

    speed_m_s: float
    from_deg: float = 0.0
    up_m_s: float = 0.0
    shear: ShearProfile | None = None
    height_agl_m: float = REFERENCE_HEIGHT_M

    def __post_init__(self):
        for name in ("speed_m_s", "from_deg", "up_m_s", "height_agl_m"):
            finite_float(getattr(self, name), name)
        if self.speed_m_s < 0.0:
            raise InputError("must be >= 0", field="speed_m_s")

    def velocity_ned_m_s(self, height_m: float | np.ndarray) -> np.ndarray:
        """Air-mass velocity in NED at heights ``height_m`` [m], shape (n, 3)."""
        height = np.atleast_1d(np.asarray(height_m, dtype=float))
        speed = self.speed_m_s * (
            np.ones_like(height) if self.shear is None else self.shear.factor(height)
        )
        heading = np.radians(self.from_deg)
        return np.column_stack(
            [-speed * np.cos(heading), -speed * np.sin(heading), np.full_like(speed, -self.up_m_s)]
        )

    def air_motion(self, t, x: np.ndarray) -> AirMotion:
        height = self.height_agl_m - x[:, STATE_INDEX["z_d"]]
        return AirMotion(ned_to_body(x, self.velocity_ned_m_s(height)))

    def for_sample(self, i: int) -> SteadyWind:
        return self


@dataclass(frozen=True, eq=False)
class SampledWind:
    """Air-mass motion sampled on a uniform time grid, per sample, interpolated linearly.

    Parameters
    ----------
    t_s : numpy.ndarray, shape (n_t,)
        Uniform time grid [s].
    velocity_m_s : numpy.ndarray, shape (n_samples, n_t, 3)
        Air-mass velocity [m/s] in ``frame``; ``n_samples`` may be 1 (shared by all samples).
    rates_rad_s : numpy.ndarray, shape (n_samples, n_t, 3), optional
        Air-mass rotation in body axes [rad/s].
    frame : {"body", "ned"}
        Axes of ``velocity_m_s``; NED vectors are rotated into body axes with each state's
        attitude.

    Notes
    -----
    Between grid times the values are interpolated linearly (the RK4 midpoint stages fall
    between grid times when the record's step equals the integration step). Times outside the
    grid raise :class:`InputError`.
    """

    t_s: np.ndarray
    velocity_m_s: np.ndarray
    rates_rad_s: np.ndarray | None = None
    frame: Literal["body", "ned"] = "body"
    _dt: float = field(init=False, repr=False)
    _motion: np.ndarray = field(init=False, repr=False)

    def __post_init__(self):
        t = np.asarray(self.t_s, dtype=float)
        if t.ndim != 1 or t.size < 2 or not np.all(np.isfinite(t)):
            raise InputError("must be a finite 1-D grid of at least 2 times", field="t_s")
        dt = float(t[1] - t[0])
        if not dt > 0.0 or np.max(np.abs(np.diff(t) - dt)) > 1e-6 * dt:
            raise InputError("must be increasing and uniformly spaced", field="t_s")
        velocity = np.asarray(self.velocity_m_s, dtype=float)
        if velocity.ndim != 3 or velocity.shape[1:] != (t.size, 3):
            raise InputError(
                f"has shape {velocity.shape}, expected (n_samples, {t.size}, 3)",
                field="velocity_m_s",
            )
        rates = self.rates_rad_s
        if rates is not None:
            rates = np.asarray(rates, dtype=float)
            if rates.shape != velocity.shape:
                raise InputError(
                    f"has shape {rates.shape}, expected {velocity.shape}", field="rates_rad_s"
                )
        for name, values in (("velocity_m_s", velocity), ("rates_rad_s", rates)):
            if values is not None and not np.all(np.isfinite(values)):
                raise InputError("contains NaN or infinite values", field=name)
        if self.frame not in ("body", "ned"):
            raise InputError(f"unknown frame {self.frame!r}; use body or ned", field="frame")
        object.__setattr__(self, "t_s", t)
        object.__setattr__(self, "velocity_m_s", velocity)
        object.__setattr__(self, "rates_rad_s", rates)
        object.__setattr__(self, "_dt", dt)
        # velocity and rates side by side: one interpolation per call
        motion = velocity if rates is None else np.concatenate([velocity, rates], axis=-1)
        object.__setattr__(self, "_motion", motion)

    @property
    def n_samples(self) -> int:
        return self.velocity_m_s.shape[0]

    @classmethod
    def from_components(
        cls,
        t_s: np.ndarray,
        *,
        frame: Literal["body", "ned"] = "body",
        **components: np.ndarray,
    ) -> SampledWind:
        """A wind from named component histories, each (n_t,) or (n_samples, n_t).

        Parameters
        ----------
        t_s : (n_t,)
            Time grid [s].
        frame : {"body", "ned"}
            Axes of the velocity components.
        **components
            Any of ``u, v, w`` (body) or ``north, east, down`` (NED) [m/s] and ``p, q, r``
            [rad/s]; missing ones are zero.
        """
        names = ("u", "v", "w") if frame == "body" else ("north", "east", "down")
        known = {*names, "p", "q", "r"}
        unknown = sorted(set(components) - known)
        if unknown:
            raise InputError(f"unknown wind components {unknown}; known: {sorted(known)}")
        t = np.asarray(t_s, dtype=float)
        arrays = {k: np.atleast_2d(np.asarray(v, dtype=float)) for k, v in components.items()}
        n_s = max([a.shape[0] for a in arrays.values()] or [1])

        def stack(keys):
            return np.stack(
                [
                    np.broadcast_to(arrays.get(k, np.zeros((1, t.size))), (n_s, t.size))
                    for k in keys
                ],
                axis=-1,
            )

        rates = stack(("p", "q", "r")) if {"p", "q", "r"} & set(arrays) else None
        return cls(t, stack(names), rates, frame)

    def _interpolate(self, values: np.ndarray, t, n: int) -> np.ndarray:
        position = (np.asarray(t, dtype=float) - self.t_s[0]) / self._dt
        last = self.t_s.size - 1
        tol = _TIME_RTOL * max(1.0, last)
        if np.any(position < -tol) or np.any(position > last + tol):
            raise InputError(
                f"wind record covers {self.t_s[0]:g} to {self.t_s[-1]:g} s; asked for "
                f"t = {np.min(t):g} to {np.max(t):g} s",
                field="t_s",
            )
        position = np.clip(position, 0.0, last)
        i = np.minimum(np.floor(position).astype(np.intp), last - 1)
        frac = (position - i)[..., None]
        rows = np.arange(n) if self.n_samples > 1 else np.zeros(n, dtype=np.intp)
        if self.n_samples > 1 and self.n_samples != n:
            raise InputError(
                f"wind has {self.n_samples} samples for a batch of {n} states", field="n_samples"
            )
        i = np.broadcast_to(i, (n,))
        frac = np.broadcast_to(frac, (n, 1))
        return values[rows, i] + frac * (values[rows, i + 1] - values[rows, i])

    def _at_time(self, t: float, n: int) -> np.ndarray:
        """:meth:`_interpolate` of the velocities and rates at one time (the integrator's
        case), in scalar arithmetic: the same numbers, without the array bookkeeping."""
        position = (t - float(self.t_s[0])) / self._dt
        last = self.t_s.size - 1
        tol = _TIME_RTOL * max(1.0, last)
        if not -tol <= position <= last + tol:
            return self._interpolate(self._motion, t, n)  # raises the out-of-record error
        position = min(max(position, 0.0), float(last))
        i = min(math.floor(position), last - 1)
        frac = position - i
        motion = self._motion
        if self.n_samples == 1:
            return np.broadcast_to(
                motion[0, i] + frac * (motion[0, i + 1] - motion[0, i]), (n, motion.shape[2])
            )
        if self.n_samples != n:
            return self._interpolate(motion, t, n)  # raises the sample-count error
        return motion[:, i] + frac * (motion[:, i + 1] - motion[:, i])

    def air_motion(self, t, x: np.ndarray) -> AirMotion:
        n = x.shape[0]
        if np.ndim(t) == 0:
            motion = self._at_time(float(t), n)
        else:
            motion = self._interpolate(self._motion, t, n)
        velocity = motion[..., :3]
        if self.frame == "ned":
            velocity = ned_to_body(x, velocity)
        rates = None if self.rates_rad_s is None else motion[..., 3:]
        return AirMotion(velocity, rates)

    def rows(self, index: np.ndarray) -> SampledWind:
        """The wind of the samples ``index`` (itself when shared by all samples)."""
        if self.n_samples == 1:
            return self
        rates = None if self.rates_rad_s is None else self.rates_rad_s[index]
        return SampledWind(self.t_s, self.velocity_m_s[index], rates, self.frame)

    def for_sample(self, i: int) -> SampledWind:
        if self.n_samples == 1:
            return self
        rates = None if self.rates_rad_s is None else self.rates_rad_s[i : i + 1]
        return SampledWind(self.t_s, self.velocity_m_s[i : i + 1], rates, self.frame)


@dataclass(frozen=True, eq=False)
class ConstantWind:
    """A constant air-mass motion in body axes, per sample.

    Parameters
    ----------
    velocity_m_s : array_like, shape (3,) or (n_samples, 3)
        Body-axis air-mass velocity [m/s].
    rates_rad_s : array_like, shape (3,) or (n_samples, 3), optional
        Body-axis air-mass rotation [rad/s].
    """

    velocity_m_s: np.ndarray
    rates_rad_s: np.ndarray | None = None

    def air_motion(self, t, x: np.ndarray) -> AirMotion:
        n = x.shape[0]
        velocity = np.broadcast_to(np.asarray(self.velocity_m_s, dtype=float), (n, 3))
        rates = self.rates_rad_s
        if rates is not None:
            rates = np.broadcast_to(np.asarray(rates, dtype=float), (n, 3))
        return AirMotion(velocity, rates)

    def for_sample(self, i: int) -> ConstantWind:
        velocity = np.atleast_2d(self.velocity_m_s)
        rates = None if self.rates_rad_s is None else np.atleast_2d(self.rates_rad_s)
        pick = slice(i, i + 1) if velocity.shape[0] > 1 else slice(0, 1)
        return ConstantWind(velocity[pick], None if rates is None else rates[pick])


@dataclass(frozen=True, eq=False)
class WindSum:
    """The sum of several winds (velocities and rates add)."""

    parts: tuple

    def air_motion(self, t, x: np.ndarray) -> AirMotion:
        motions = [p.air_motion(t, x) for p in self.parts]
        velocity = sum(m.velocity_m_s for m in motions)
        rated = [m.rates_rad_s for m in motions if m.rates_rad_s is not None]
        return AirMotion(velocity, sum(rated) if rated else None)

    def for_sample(self, i: int) -> WindSum:
        return WindSum(tuple(p.for_sample(i) for p in self.parts))


def combine(*winds: Wind | None) -> Wind | None:
    """The sum of the given winds, ignoring None; None when there is none."""
    parts = tuple(w for w in winds if w is not None)
    if not parts:
        return None
    return parts[0] if len(parts) == 1 else WindSum(parts)


def air_motion(wind: Wind | None, t, x: np.ndarray) -> AirMotion | None:
    """``wind.air_motion(t, x)``, or None without wind."""
    return None if wind is None else wind.air_motion(t, x)


def one_minus_cosine_gust(
    t_s: np.ndarray,
    *,
    amplitude_m_s: float,
    length_m: float,
    transport_speed_m_s: float,
    start_s: float = 0.0,
    shape: Literal["full", "ramp"] = "full",
) -> np.ndarray:
    """A discrete ``1 - cos`` gust history [m/s].

    With the distance travelled into the gust ``x = V (t - t0)`` and the gust length ``d``:

    * ``shape="full"``: ``v = A/2 (1 - cos(2 pi x / d))`` for ``0 <= x <= d``, zero outside
      (peak ``A`` at ``x = d/2``);
    * ``shape="ramp"``: the MIL-F-8785C discrete-gust form, ``v = A/2 (1 - cos(pi x / d))`` for
      ``0 <= x <= d`` and ``v = A`` beyond (``d`` is the gust build-up length).

    Parameters
    ----------
    t_s : (n_t,)
        Times [s].
    amplitude_m_s : float
        Gust amplitude ``A`` [m/s] (sign gives the direction).
    length_m : float
        Gust length ``d`` [m].
    transport_speed_m_s : float
        Speed at which the aircraft crosses the gust (its airspeed, or the mean wind in hover)
        [m/s].
    start_s : float
        Time the gust front reaches the aircraft [s].
    shape : {"full", "ramp"}
    """
    amplitude = finite_float(amplitude_m_s, "amplitude_m_s")
    length = positive_float(length_m, "length_m")
    speed = positive_float(transport_speed_m_s, "transport_speed_m_s")
    start = finite_float(start_s, "start_s")
    x = speed * (np.asarray(t_s, dtype=float) - start)
    if shape == "full":
        inside = (x >= 0.0) & (x <= length)
        return np.where(inside, 0.5 * amplitude * (1.0 - np.cos(2.0 * np.pi * x / length)), 0.0)
    if shape == "ramp":
        ramp = 0.5 * amplitude * (1.0 - np.cos(np.pi * np.clip(x, 0.0, length) / length))
        return np.where(x < 0.0, 0.0, ramp)
    raise InputError(f"unknown gust shape {shape!r}; use full or ramp", field="shape")


def in_steady_wind(result, wind: Wind):
    """A trim found in calm air, flown in a steady wind.

    Parameters
    ----------
    result : TrimResult
        Trim at the airspeed wanted (:func:`hqcert.dynamics.trim.trim`).
    wind : Wind
        A steady wind (e.g. :class:`SteadyWind`), evaluated at the trim state.

    Returns
    -------
    TrimResult
        The same air-relative state with the ground-relative body velocity
        ``V = V_air + V_w``; fly it with the same ``wind``
        (:func:`hqcert.dynamics.simulate.simulate`, :func:`~hqcert.dynamics.linearize.
        linearize_closed_loop`). A headwind equal to the airspeed holds the aircraft over a
        point.
    """
    x = np.array(result.point.x_vehicle, dtype=float)
    x[0:3] = x[0:3] + wind.air_motion(0.0, x[None]).velocity_m_s[0]
    point = dataclasses.replace(result.point, x_vehicle=x)
    return dataclasses.replace(result, point=point)
