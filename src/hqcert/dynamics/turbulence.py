"""Continuous random turbulence: MIL-F-8785C / MIL-HDBK-1797 low-altitude model.

Intensities and scale lengths (MIL-F-8785C section 3.7, low altitude, h < 1000 ft, h in ft):

.. code-block:: text

    L_w = h                   L_u = L_v = h / (0.177 + 0.000823 h)^1.2          [ft]
    sigma_w = 0.1 W20         sigma_u / sigma_w = sigma_v / sigma_w = 1 / (0.177 + 0.000823 h)^0.4

with W20 the wind speed at 20 ft, set per disturbance level in ``requirements/disturbances.yaml``
(an applicant assumption: MOC VTOL.2135 gives no gust values). Below 10 ft the values at 10 ft
are used (the model's floor); above 1000 ft the low-altitude model does not apply and
:class:`InputError` is raised (the medium/high-altitude model is not implemented). The
intensities and scale lengths are evaluated once, at the stated height above ground, and held
during a record.

Spectra (one-sided, over ω ≥ 0 in rad/s, ``∫ Φ dω = σ²``; frozen turbulence carried past the
aircraft at the transport speed V, ω = Ω V):

* Dryden: ``Φ_u = σ_u² (2 L_u / π V) / (1 + (L_u ω/V)²)``,
  ``Φ_v = σ_v² (L_v / π V) (1 + 3 (L_v ω/V)²) / (1 + (L_v ω/V)²)²``, ``Φ_w`` as ``Φ_v`` with
  ``L_w, σ_w``;
* von Kármán: ``Φ_u = σ_u² (2 L_u / π V) / (1 + (1.339 L_u ω/V)²)^(5/6)``,
  ``Φ_v = σ_v² (L_v / π V) (1 + 8/3 (1.339 L_v ω/V)²) / (1 + (1.339 L_v ω/V)²)^(11/6)``, ``Φ_w``
  likewise;
* rotational gusts (both forms), wing span b: ``Φ_p = σ_w² 0.8 (π / 4b)^(1/3) / (V L_w^(2/3))
  / (1 + (4 b ω / π V)²)``, ``Φ_q = (ω/V)² / (1 + (4 b ω / π V)²) Φ_w``,
  ``Φ_r = (ω/V)² / (1 + (3 b ω / π V)²) Φ_v``.

Shaping filters driven by white noise of unit one-sided spectral density (MIL-HDBK-1797 forms),
``T = L / V``: Dryden ``H_u = σ_u √(2L_u/πV) / (1 + T_u s)``,
``H_v = σ_v √(L_v/πV) (1 + √3 T_v s) / (1 + T_v s)²``; von Kármán through the rational
approximations given with the MIL-HDBK-1797 filters (as implemented in the MathWorks Aerospace
Blockset "Von Karman Wind Turbulence Model (Continuous)"):
``H_u = σ_u √(2L_u/πV) (1 + 0.25 T_u s) / (1 + 1.357 T_u s + 0.1987 T_u² s²)``,
``H_v = σ_v √(L_v/πV) (1 + 2.7478 T_v s + 0.3398 T_v² s²) /
(1 + 2.9958 T_v s + 1.9754 T_v² s² + 0.1539 T_v³ s³)``; they follow the exact spectra within
3.3 % (u) and 4.5 % (v, w) up to ``ω T = 10`` and roll off faster beyond (variance 3 to 4 %
low);
``H_p = σ_w √(0.8/V) (π/4b)^(1/6) / (L_w^(1/3) (1 + 4b s/πV))``,
``H_q = -(s/V) / (1 + 4b s/πV) H_w`` and ``H_r = (s/V) / (1 + 3b s/πV) H_v``. The signs of q
and r follow :mod:`hqcert.dynamics.wind` (``q_w = -dw_w/dx``, ``r_w = dv_w/dx``, with
``d/dx = (1/V) d/dt`` for frozen turbulence met head-on).

Discrete time: the filters' joint state ``x`` is propagated exactly at the record step,
``x_{k+1} = e^{A dt} x_k + e_k`` with ``e_k ~ N(0, Q_d)`` and
``Q_d = ∫_0^dt e^{As} B W B' e^{A's} ds`` (Van Loan's matrix exponential), and ``x_0`` is
drawn from the stationary covariance, so every sample has the continuous process's variance and
autocovariance at the sample times for any step. The gust components are applied in body axes.

Randomness: each sample has its own stream, ``SeedSequence(seed).spawn`` child number
``first_sample + i``, so a sample's record does not depend on the batch size or on how a batch
is split.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Literal

import numpy as np
from pydantic import Field
from scipy.linalg import expm, solve_continuous_lyapunov

from hqcert.dynamics.rows import rows_times
from hqcert.dynamics.wind import (
    FOOT_M,
    KNOT_M_S,
    SampledWind,
    ShearProfile,
    mean_wind_speed_m_s,
)
from hqcert.errors import InputError
from hqcert.model.aircraft import NonNegativeFloat, PositiveFloat
from hqcert.schema import FileSchema
from hqcert.validation import positive_float

LOW_ALTITUDE_FLOOR_FT = 10.0
LOW_ALTITUDE_CEILING_FT = 1000.0
SIGMA_W_OVER_W20 = 0.1
FORMS = ("dryden", "von_karman")
COMPONENTS = (
    ("u", "m/s"),
    ("v", "m/s"),
    ("w", "m/s"),
    ("p", "rad/s"),
    ("q", "rad/s"),
    ("r", "rad/s"),
)
NOISE_INPUTS = ("n_u", "n_v", "n_w", "n_p")
WHITE_NOISE_INTENSITY = np.pi
"""Intensity of the driving white noise: unit one-sided spectral density (2π·(1/2))."""

_VON_KARMAN_U = ((0.25, 1.0), (0.1987, 1.357, 1.0))
_VON_KARMAN_VW = ((0.3398, 2.7478, 1.0), (0.1539, 1.9754, 2.9958, 1.0))
_VON_KARMAN_SCALE = 1.339


@dataclass(frozen=True)
class TurbulenceIntensity:
    """MIL-F-8785C low-altitude intensities and scale lengths at one height.

    Attributes
    ----------
    height_agl_m : float
        Height above ground asked for [m].
    height_used_ft : float
        Height the formulas were evaluated at, after the 10 ft floor [ft].
    w20_m_s : float
        Wind speed at 20 ft [m/s].
    sigma_u_m_s, sigma_v_m_s, sigma_w_m_s : float
        RMS gust velocities [m/s].
    length_u_m, length_v_m, length_w_m : float
        Scale lengths [m].
    """

    height_agl_m: float
    height_used_ft: float
    w20_m_s: float
    sigma_u_m_s: float
    sigma_v_m_s: float
    sigma_w_m_s: float
    length_u_m: float
    length_v_m: float
    length_w_m: float

    def to_dict(self) -> dict:
        return dict(self.__dict__)


def low_altitude_turbulence(
    height_agl_m: float, w20_m_s: float, *, sigma_w_over_w20: float = SIGMA_W_OVER_W20
) -> TurbulenceIntensity:
    """Intensities and scale lengths of the MIL-F-8785C low-altitude model.

    Parameters
    ----------
    height_agl_m : float
        Height above ground [m], at most 1000 ft; below 10 ft the 10 ft values are used.
    w20_m_s : float
        Wind speed at 20 ft [m/s] (the disturbance level).
    sigma_w_over_w20 : float
        ``sigma_w / W20`` [-]; 0.1 in the MIL-F-8785C low-altitude model.

    Raises
    ------
    InputError
        Negative or non-finite values, or a height above 1000 ft.
    """
    height = positive_float(height_agl_m, "height_agl_m", allow_zero=True)
    w20 = positive_float(w20_m_s, "w20_m_s", allow_zero=True)
    h_ft = height / FOOT_M
    if h_ft > LOW_ALTITUDE_CEILING_FT * (1.0 + 1e-12):
        raise InputError(
            f"height {height:g} m is above the low-altitude model's {LOW_ALTITUDE_CEILING_FT:g} "
            "ft; the medium/high-altitude model is not implemented",
            field="height_agl_m",
        )
    h_ft = max(h_ft, LOW_ALTITUDE_FLOOR_FT)
    base = 0.177 + 0.000823 * h_ft
    sigma_w = positive_float(sigma_w_over_w20, "sigma_w_over_w20") * w20
    sigma_uv = sigma_w / base**0.4
    length_uv = h_ft / base**1.2 * FOOT_M
    return TurbulenceIntensity(
        height_agl_m=height,
        height_used_ft=h_ft,
        w20_m_s=w20,
        sigma_u_m_s=sigma_uv,
        sigma_v_m_s=sigma_uv,
        sigma_w_m_s=sigma_w,
        length_u_m=length_uv,
        length_v_m=length_uv,
        length_w_m=h_ft * FOOT_M,
    )


def transport_speed_m_s(
    airspeed_m_s: float,
    w20_m_s: float,
    height_agl_m: float,
    shear: ShearProfile | None = None,
) -> float:
    """Speed at which the frozen turbulence field passes the aircraft [m/s].

    The larger of the airspeed and the mean wind at the aircraft's height (from W20 and the
    shear profile): in hover the turbulence is carried past the aircraft by the mean wind.
    """
    airspeed = positive_float(airspeed_m_s, "airspeed_m_s", allow_zero=True)
    mean = float(mean_wind_speed_m_s(w20_m_s, height_agl_m, shear))
    speed = max(airspeed, mean)
    if speed <= 0.0:
        raise InputError(
            "no transport speed: zero airspeed and zero mean wind; frozen turbulence needs V > 0",
            field="airspeed_m_s",
        )
    return speed


# ----------------------------------------------------------------------------- filters
def _canonical(num, den) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Strictly proper SISO ``num/den`` (descending powers of s) in controllable canonical form."""
    den = np.asarray(den, dtype=float)
    num = np.asarray(num, dtype=float) / den[0]
    den = den / den[0]
    n = den.size - 1
    if num.size > n:
        raise ValueError("filter must be strictly proper")
    num = np.concatenate([np.zeros(n - num.size), num])
    a = np.zeros((n, n))
    a[0] = -den[1:]
    a[1:, :-1] = np.eye(n - 1)
    b = np.zeros((n, 1))
    b[0, 0] = 1.0
    return a, b, num[None, :]


@dataclass(frozen=True, eq=False)
class TurbulenceFilter:
    """Shaping filters of the six gust components as one state-space system.

    ``x' = A x + B n``, ``[u, v, w, p, q, r] = C x`` with ``n`` four independent white noises
    of unit one-sided spectral density (intensity π). Outputs in m/s and rad/s.

    Attributes
    ----------
    form : {"dryden", "von_karman"}
    intensity : TurbulenceIntensity
    transport_speed_m_s : float
        V [m/s].
    span_m : float
        Wing span b of the rotational gust filters [m].
    A, B, C : numpy.ndarray
    state_names : tuple of str
    """

    form: str
    intensity: TurbulenceIntensity
    transport_speed_m_s: float
    span_m: float
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    state_names: tuple[str, ...]

    @property
    def n_states(self) -> int:
        return self.A.shape[0]

    def frequency_response(self, omega_rad_s: np.ndarray) -> np.ndarray:
        """``H(jω)`` from the four noises to the six components, shape (n_w, 6, 4)."""
        omega = np.atleast_1d(np.asarray(omega_rad_s, dtype=float))
        n = self.n_states
        resolvent = 1j * omega[:, None, None] * np.eye(n)[None] - self.A[None]
        return self.C[None] @ np.linalg.solve(
            resolvent, np.broadcast_to(self.B, (omega.size, *self.B.shape))
        )

    def psd(self, omega_rad_s: np.ndarray) -> np.ndarray:
        """One-sided power spectral density of each component [unit² / (rad/s)], (n_w, 6)."""
        return np.sum(np.abs(self.frequency_response(omega_rad_s)) ** 2, axis=-1)

    def stationary_covariance(self) -> np.ndarray:
        """Stationary state covariance P, from ``A P + P A' + B W B' = 0``."""
        q = WHITE_NOISE_INTENSITY * self.B @ self.B.T
        p = solve_continuous_lyapunov(self.A, -q)
        return 0.5 * (p + p.T)

    def variances(self) -> np.ndarray:
        """Stationary variance of each component, ``diag(C P C')``, shape (6,)."""
        return np.einsum("ij,jk,ik->i", self.C, self.stationary_covariance(), self.C)

    def discrete(self, dt_s: float) -> tuple[np.ndarray, np.ndarray]:
        """Exact discrete equivalent at step ``dt_s`` [s]: ``(e^{A dt}, Q_d)`` (Van Loan)."""
        dt = positive_float(dt_s, "dt_s")
        n = self.n_states
        block = np.zeros((2 * n, 2 * n))
        block[:n, :n] = -self.A
        block[:n, n:] = WHITE_NOISE_INTENSITY * self.B @ self.B.T
        block[n:, n:] = self.A.T
        f = expm(block * dt)
        phi = f[n:, n:].T
        q_d = phi @ f[:n, n:]
        return phi, 0.5 * (q_d + q_d.T)

    def to_dict(self) -> dict:
        return {
            "form": self.form,
            "transport_speed_m_s": self.transport_speed_m_s,
            "span_m": self.span_m,
            **self.intensity.to_dict(),
        }


def turbulence_filter(
    intensity: TurbulenceIntensity,
    *,
    transport_speed_m_s: float,
    span_m: float,
    form: Literal["dryden", "von_karman"] = "dryden",
) -> TurbulenceFilter:
    """The shaping filters of the MIL-F-8785C / MIL-HDBK-1797 model (module docstring).

    Parameters
    ----------
    intensity : TurbulenceIntensity
        From :func:`low_altitude_turbulence`.
    transport_speed_m_s : float
        V, the speed of the frozen field past the aircraft [m/s], > 0 (see
        :func:`transport_speed_m_s`).
    span_m : float
        Wing span b [m].
    form : {"dryden", "von_karman"}
    """
    if form not in FORMS:
        raise InputError(f"unknown turbulence form {form!r}; use one of {FORMS}", field="form")
    speed = positive_float(transport_speed_m_s, "transport_speed_m_s")
    span = positive_float(span_m, "span_m")
    i = intensity
    t_u, t_v, t_w = (length / speed for length in (i.length_u_m, i.length_v_m, i.length_w_m))
    gain_u = i.sigma_u_m_s * np.sqrt(2.0 * i.length_u_m / (np.pi * speed))
    gain_v = i.sigma_v_m_s * np.sqrt(i.length_v_m / (np.pi * speed))
    gain_w = i.sigma_w_m_s * np.sqrt(i.length_w_m / (np.pi * speed))
    if form == "dryden":
        blocks = [
            _canonical([gain_u], [t_u, 1.0]),
            _canonical(gain_v * np.array([np.sqrt(3.0) * t_v, 1.0]), [t_v**2, 2.0 * t_v, 1.0]),
            _canonical(gain_w * np.array([np.sqrt(3.0) * t_w, 1.0]), [t_w**2, 2.0 * t_w, 1.0]),
        ]
    else:
        (nu, du), (nv, dv) = _VON_KARMAN_U, _VON_KARMAN_VW

        def scaled(coefficients, t):
            powers = np.arange(len(coefficients))[::-1]
            return np.asarray(coefficients) * t**powers

        blocks = [
            _canonical(gain_u * scaled(nu, t_u), scaled(du, t_u)),
            _canonical(gain_v * scaled(nv, t_v), scaled(dv, t_v)),
            _canonical(gain_w * scaled(nv, t_w), scaled(dv, t_w)),
        ]
    t_p = 4.0 * span / (np.pi * speed)
    t_r = 3.0 * span / (np.pi * speed)
    gain_p = (
        i.sigma_w_m_s
        * np.sqrt(0.8 / speed)
        * (np.pi / (4.0 * span)) ** (1.0 / 6.0)
        / i.length_w_m ** (1.0 / 3.0)
    )
    sizes = [blk[0].shape[0] for blk in blocks]
    n_vel = sum(sizes)
    n = n_vel + 3  # + p, q, r filter states
    a = np.zeros((n, n))
    b = np.zeros((n, 4))
    c = np.zeros((6, n))
    start = 0
    names = []
    for k, ((a_k, b_k, c_k), size) in enumerate(zip(blocks, sizes, strict=True)):
        rows = slice(start, start + size)
        a[rows, rows] = a_k
        b[rows, k] = b_k[:, 0]
        c[k, rows] = c_k[0]
        names += [f"{'uvw'[k]}_{j}" for j in range(size)]
        start += size
    i_p, i_q, i_r = n_vel, n_vel + 1, n_vel + 2
    names += ["p_0", "q_0", "r_0"]
    # p: independent first-order filter
    a[i_p, i_p] = -1.0 / t_p
    b[i_p, 3] = gain_p / t_p
    c[3, i_p] = 1.0
    # q = -(s/V)/(1 + T s) w  = -(1/(V T)) (w - x_q),  x_q' = (w - x_q)/T
    a[i_q, :] += c[2] / t_p
    a[i_q, i_q] -= 1.0 / t_p
    c[4] = -(c[2] - np.eye(n)[i_q]) / (speed * t_p)
    # r = +(s/V)/(1 + T s) v
    a[i_r, :] += c[1] / t_r
    a[i_r, i_r] -= 1.0 / t_r
    c[5] = (c[1] - np.eye(n)[i_r]) / (speed * t_r)
    return TurbulenceFilter(form, intensity, speed, span, a, b, c, tuple(names))


# ----------------------------------------------------------------------------- analytic spectra
def dryden_psd(
    intensity: TurbulenceIntensity, transport_speed_m_s: float, span_m: float, omega_rad_s
) -> np.ndarray:
    """Analytic one-sided Dryden spectra of u, v, w, p, q, r, shape (n_w, 6)."""
    omega = np.atleast_1d(np.asarray(omega_rad_s, dtype=float))
    v, b, i = float(transport_speed_m_s), float(span_m), intensity

    def lateral(sigma, length):
        x = (length * omega / v) ** 2
        return sigma**2 * length / (np.pi * v) * (1.0 + 3.0 * x) / (1.0 + x) ** 2

    phi_u = (
        i.sigma_u_m_s**2
        * 2.0
        * i.length_u_m
        / (np.pi * v)
        / (1.0 + (i.length_u_m * omega / v) ** 2)
    )
    phi_v = lateral(i.sigma_v_m_s, i.length_v_m)
    phi_w = lateral(i.sigma_w_m_s, i.length_w_m)
    phi_p = (
        i.sigma_w_m_s**2
        * 0.8
        * (np.pi / (4.0 * b)) ** (1.0 / 3.0)
        / (v * i.length_w_m ** (2.0 / 3.0))
        / (1.0 + (4.0 * b * omega / (np.pi * v)) ** 2)
    )
    phi_q = (omega / v) ** 2 / (1.0 + (4.0 * b * omega / (np.pi * v)) ** 2) * phi_w
    phi_r = (omega / v) ** 2 / (1.0 + (3.0 * b * omega / (np.pi * v)) ** 2) * phi_v
    return np.column_stack([phi_u, phi_v, phi_w, phi_p, phi_q, phi_r])


def von_karman_psd(
    intensity: TurbulenceIntensity, transport_speed_m_s: float, omega_rad_s
) -> np.ndarray:
    """Exact one-sided von Kármán spectra of u, v, w (not the rational fits), shape (n_w, 3)."""
    omega = np.atleast_1d(np.asarray(omega_rad_s, dtype=float))
    v, i, k = float(transport_speed_m_s), intensity, _VON_KARMAN_SCALE

    def lateral(sigma, length):
        x = (k * length * omega / v) ** 2
        return sigma**2 * length / (np.pi * v) * (1.0 + 8.0 / 3.0 * x) / (1.0 + x) ** (11.0 / 6.0)

    x_u = (k * i.length_u_m * omega / v) ** 2
    phi_u = i.sigma_u_m_s**2 * 2.0 * i.length_u_m / (np.pi * v) / (1.0 + x_u) ** (5.0 / 6.0)
    return np.column_stack(
        [phi_u, lateral(i.sigma_v_m_s, i.length_v_m), lateral(i.sigma_w_m_s, i.length_w_m)]
    )


# ----------------------------------------------------------------------------- records
def _seed_sequence(seed) -> np.random.SeedSequence:
    if isinstance(seed, np.random.SeedSequence):
        return seed
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
        raise InputError(
            f"seed must be a non-negative integer or a numpy SeedSequence, got {seed!r}",
            field="seed",
        )
    return np.random.SeedSequence(int(seed))


def sample_generator(seed, index: int) -> np.random.Generator:
    """The generator of sample ``index``: child ``index`` of ``SeedSequence(seed)``.

    Built from the entropy and spawn key, so the same child is returned however often it is
    asked for (``SeedSequence.spawn`` itself advances a counter).
    """
    root = _seed_sequence(seed)
    child = np.random.SeedSequence(root.entropy, spawn_key=(*root.spawn_key, int(index)))
    return np.random.Generator(np.random.PCG64(child))


def _matrix_sqrt(matrix: np.ndarray) -> np.ndarray:
    """``L`` with ``L L' = matrix`` for a symmetric positive semi-definite matrix."""
    values, vectors = np.linalg.eigh(0.5 * (matrix + matrix.T))
    return vectors * np.sqrt(np.clip(values, 0.0, None))


@dataclass(frozen=True, eq=False)
class TurbulenceRecord:
    """Seeded turbulence histories of a batch, in body axes.

    Attributes
    ----------
    t_s : numpy.ndarray, shape (n_t,)
        Time grid [s].
    velocity_m_s : numpy.ndarray, shape (n_samples, n_t, 3)
        Gust velocities u, v, w [m/s].
    rates_rad_s : numpy.ndarray, shape (n_samples, n_t, 3)
        Rotational gusts p, q, r [rad/s].
    filter : TurbulenceFilter
        The shaping filters.
    seed_entropy : int
        Entropy of the root SeedSequence.
    seed_spawn_key : tuple of int
        Spawn key of the root SeedSequence.
    first_sample : int
        Child number of the first sample.
    """

    t_s: np.ndarray
    velocity_m_s: np.ndarray
    rates_rad_s: np.ndarray
    filter: TurbulenceFilter
    seed_entropy: int
    seed_spawn_key: tuple[int, ...]
    first_sample: int

    @property
    def n_samples(self) -> int:
        return self.velocity_m_s.shape[0]

    def components(self) -> np.ndarray:
        """All six components, shape (n_samples, n_t, 6)."""
        return np.concatenate([self.velocity_m_s, self.rates_rad_s], axis=-1)

    def wind(self, *, rotational: bool = True, fade_in_s: float = 0.0) -> SampledWind:
        """The record as a body-axis :class:`~hqcert.dynamics.wind.SampledWind`.

        Parameters
        ----------
        rotational : bool
            Include the rotational gusts p, q, r.
        fade_in_s : float
            Multiply the record by ``(1 - cos(pi t' / T)) / 2`` over its first ``T`` seconds
            (``t'`` from the record start). An aircraft starting from its calm-air trim meets a
            stationary record as a step gust of the record's initial value; fading it in avoids
            that start-up transient. Measure the response after the fade.
        """
        fade = positive_float(fade_in_s, "fade_in_s", allow_zero=True)
        gain = np.ones(self.t_s.size)
        if fade > 0.0:
            elapsed = np.clip((self.t_s - self.t_s[0]) / fade, 0.0, 1.0)
            gain = 0.5 * (1.0 - np.cos(np.pi * elapsed))
        gain = gain[None, :, None]
        rates = self.rates_rad_s * gain if rotational else None
        return SampledWind(self.t_s, self.velocity_m_s * gain, rates, "body")

    def to_dict(self) -> dict:
        """Provenance and parameters (no arrays)."""
        return {
            **self.filter.to_dict(),
            "dt_s": float(self.t_s[1] - self.t_s[0]),
            "duration_s": float(self.t_s[-1] - self.t_s[0]),
            "n_samples": self.n_samples,
            "seed_entropy": self.seed_entropy,
            "seed_spawn_key": list(self.seed_spawn_key),
            "first_sample": self.first_sample,
            "discretisation": "exact (matrix exponential, Van Loan state-noise covariance)",
        }


def turbulence_record(
    turbulence: TurbulenceFilter,
    *,
    duration_s: float,
    dt_s: float,
    seed,
    n_samples: int = 1,
    first_sample: int = 0,
    start_s: float = 0.0,
) -> TurbulenceRecord:
    """Generate stationary turbulence records, exact in discrete time.

    Parameters
    ----------
    turbulence : TurbulenceFilter
        The shaping filters (:func:`turbulence_filter`).
    duration_s, dt_s : float
        Record length and step [s]; the grid is ``start_s + k dt_s``, k = 0 .. round(T/dt).
    seed : int or numpy.random.SeedSequence
        Root seed; sample ``i`` uses child ``first_sample + i``.
    n_samples : int
        Batch size.
    first_sample : int
        Child number of the first sample (to split one batch into chunks reproducibly).
    start_s : float
        Time of the first sample [s].
    """
    duration = positive_float(duration_s, "duration_s")
    dt = positive_float(dt_s, "dt_s")
    for name, value, low in (("n_samples", n_samples, 1), ("first_sample", first_sample, 0)):
        if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < low:
            raise InputError(f"must be an integer >= {low}, got {value!r}", field=name)
    root = _seed_sequence(seed)
    n_t = round(duration / dt) + 1
    t = start_s + dt * np.arange(n_t)
    phi, q_d = turbulence.discrete(dt)
    root_p = _matrix_sqrt(turbulence.stationary_covariance())
    root_q = _matrix_sqrt(q_d)
    n_x = turbulence.n_states
    draws = np.empty((n_t, n_samples, n_x))
    for i in range(n_samples):  # one stream per sample: independent of the batch size
        draws[:, i] = sample_generator(root, first_sample + i).standard_normal((n_t, n_x))
    # row-wise products: a sample's record must not depend on the batch it is drawn in
    noise = rows_times(draws, root_q)
    x = np.empty((n_t, n_samples, n_x))
    x[0] = rows_times(draws[0], root_p)
    for k in range(n_t - 1):
        x[k + 1] = rows_times(x[k], phi) + noise[k + 1]
    y = np.transpose(rows_times(x, turbulence.C), (1, 0, 2))
    return TurbulenceRecord(
        t,
        np.ascontiguousarray(y[..., :3]),
        np.ascontiguousarray(y[..., 3:]),
        turbulence,
        int(root.entropy),
        tuple(int(k) for k in root.spawn_key),
        int(first_sample),
    )


# ----------------------------------------------------------------------------- levels (data)
Status = Literal["sourced", "provisional", "illustrative"]


class TurbulenceLevel(FileSchema):
    """One disturbance level: its reference wind W20 and where the number comes from."""

    w20_kt: NonNegativeFloat
    source: str
    status: Status
    status_note: str = ""

    @property
    def w20_m_s(self) -> float:
        return self.w20_kt * KNOT_M_S


class TurbulenceModelSpec(FileSchema):
    model: Literal["mil-f-8785c-low-altitude"]
    form: Literal["dryden", "von_karman"] = "dryden"
    sigma_w_over_w20: PositiveFloat
    height_floor_ft: PositiveFloat
    height_ceiling_ft: PositiveFloat
    source: str
    status: Status
    status_note: str = ""


class ShearSpec(FileSchema):
    law: Literal["log", "power"]
    reference_height_ft: PositiveFloat
    roughness_length_ft: dict[Literal["category_c", "other"], PositiveFloat]
    power_exponent: PositiveFloat | None = None
    source: str
    status: Status
    status_note: str = ""

    def profile(self, category: Literal["category_c", "other"] = "category_c") -> ShearProfile:
        """The shear profile for a flight-phase category."""
        return ShearProfile(
            law=self.law,
            reference_height_m=self.reference_height_ft * FOOT_M,
            roughness_length_m=self.roughness_length_ft[category] * FOOT_M,
            exponent=self.power_exponent or 1.0 / 7.0,
        )


class HoverSpec(FileSchema):
    transport_speed: Literal["mean_wind"]
    mean_wind_flown: bool = False
    status: Status
    note: str


class RecordSpec(FileSchema):
    """Default turbulence record: measured length, step, seed, height, and the lead-in flown
    before the measured window (the record fades in over ``fade_in_s`` of it)."""

    duration_s: PositiveFloat
    dt_s: PositiveFloat
    seed: Annotated[int, Field(ge=0)] = 0
    height_agl_m: PositiveFloat
    lead_in_s: NonNegativeFloat = 0.0
    fade_in_s: NonNegativeFloat = 0.0


class DisturbanceLevels(FileSchema):
    """``requirements/disturbances.yaml``: the atmospheric disturbance levels of the MHQRM."""

    schema_version: Literal[1] = 1
    title: str
    documents: dict[str, str]
    note: str
    turbulence: TurbulenceModelSpec
    levels: dict[str, TurbulenceLevel]
    shear: ShearSpec
    hover: HoverSpec
    record: RecordSpec

    def level(self, name: str) -> TurbulenceLevel:
        """The level ``name``; :class:`InputError` naming the known levels otherwise."""
        if name not in self.levels:
            raise InputError(
                f"unknown disturbance level {name!r}; known: {', '.join(self.levels)}",
                field="levels",
            )
        return self.levels[name]


def load_disturbance_levels(path: str | Path | None = None) -> DisturbanceLevels:
    """Read the disturbance levels (default: the bundled ``requirements/disturbances.yaml``).

    Raises
    ------
    InputError
        Naming the file and field of the first problem (a level among light, moderate and
        severe missing, unknown keys, bad values).
    """
    from hqcert.model.files import read_yaml, validate
    from hqcert.resources import data_dir

    file = Path(path) if path is not None else data_dir("requirements") / "disturbances.yaml"
    levels = validate(DisturbanceLevels, read_yaml(file), file=file)
    missing = [k for k in ("light", "moderate", "severe") if k not in levels.levels]
    if missing:
        raise InputError(f"missing disturbance levels {missing}", file=file, field="levels")
    return levels


def level_filter(
    level: str,
    *,
    height_agl_m: float,
    airspeed_m_s: float,
    span_m: float,
    form: Literal["dryden", "von_karman"] | None = None,
    levels: DisturbanceLevels | None = None,
) -> TurbulenceFilter:
    """Shaping filters for a named disturbance level of ``requirements/disturbances.yaml``.

    The transport speed is :func:`transport_speed_m_s` (the airspeed, or in hover the mean wind
    at the height from W20 and the file's Category C shear profile).
    """
    data = levels or load_disturbance_levels()
    w20 = data.level(level).w20_m_s
    intensity = low_altitude_turbulence(
        height_agl_m, w20, sigma_w_over_w20=data.turbulence.sigma_w_over_w20
    )
    speed = transport_speed_m_s(airspeed_m_s, w20, height_agl_m, data.shear.profile())
    return turbulence_filter(
        intensity,
        transport_speed_m_s=speed,
        span_m=span_m,
        form=form or data.turbulence.form,
    )
