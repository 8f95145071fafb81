"""Eigenvalues of a linear model as modes: frequency, damping, time to half/double, participation.

For an eigenvalue ``λ`` [1/s]:

* natural frequency ``ωn = |λ|`` [rad/s],
* damping ratio ``ζ = -Re(λ) / |λ|`` (undefined for ``λ = 0``),
* damped frequency ``ω_d = |Im(λ)|`` [rad/s] and period ``2π / ω_d`` [s] (complex modes),
* time to half amplitude ``ln 2 / -Re(λ)`` [s] (stable) or to double ``ln 2 / Re(λ)`` [s]
  (unstable),
* participation factors ``p_k = |v_k w_k| / Σ_j |v_j w_j|`` of the states, with ``v`` and ``w`` the
  right and left eigenvectors (``w^H v = 1``; the normalised ratio does not depend on the scaling).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import control
import numpy as np
import scipy.linalg
import scipy.optimize

from hqcert.metrics.mode_numbers import mode_numbers
from hqcert.model.linear import LinearModel

PARTICIPATION_MIN = 0.1
DOMINANT_STATES_MAX = 4


@dataclass(frozen=True)
class Mode:
    """One eigenvalue of the state matrix.

    Parameters
    ----------
    real, imag : float
        Real and imaginary part of the eigenvalue [1/s].
    omega_n_rad_s : float
        Natural frequency ``|λ|`` [rad/s].
    zeta : float or None
        Damping ratio ``-Re(λ)/|λ|`` [-]; None for ``λ = 0``.
    omega_d_rad_s : float
        Damped frequency ``|Im(λ)|`` [rad/s]; 0 for a real eigenvalue.
    period_s : float or None
        Period ``2π/ω_d`` [s]; None for a real eigenvalue.
    t_half_s : float or None
        Time to half amplitude ``ln 2/(-Re λ)`` [s]; None unless ``Re λ < 0``.
    t_double_s : float or None
        Time to double amplitude ``ln 2/Re λ`` [s]; None unless ``Re λ > 0``.
    dominant_states : tuple of (str, float)
        States with a normalised participation factor ≥ 0.1, largest first, at most 4.
    """

    real: float
    imag: float
    omega_n_rad_s: float
    zeta: float | None
    omega_d_rad_s: float
    period_s: float | None
    t_half_s: float | None
    t_double_s: float | None
    dominant_states: tuple[tuple[str, float], ...]

    @classmethod
    def from_eigenvalue(
        cls, eigenvalue: complex, dominant_states: tuple[tuple[str, float], ...] = ()
    ) -> Mode:
        """The mode of ``eigenvalue`` [1/s] with the given dominant states.

        An imaginary part below ``hqcert.metrics.mode_numbers.REAL_TOLERANCE`` of the modulus is
        rounding of a repeated real eigenvalue and is taken as zero.
        """
        real, imag, omega_n, zeta = (float(x[0]) for x in mode_numbers(np.array([eigenvalue])))
        omega_d = abs(imag)
        return cls(
            real=real,
            imag=imag,
            omega_n_rad_s=omega_n,
            zeta=zeta if omega_n > 0.0 else None,
            omega_d_rad_s=omega_d,
            period_s=2.0 * math.pi / omega_d if omega_d > 0.0 else None,
            t_half_s=math.log(2.0) / -real if real < 0.0 else None,
            t_double_s=math.log(2.0) / real if real > 0.0 else None,
            dominant_states=dominant_states,
        )

    def to_dict(self) -> dict[str, Any]:
        """JSON-able dict; quantities that do not apply are None."""
        return {
            "real": self.real,
            "imag": self.imag,
            "omega_n_rad_s": self.omega_n_rad_s,
            "zeta": self.zeta,
            "omega_d_rad_s": self.omega_d_rad_s,
            "period_s": self.period_s,
            "t_half_s": self.t_half_s,
            "t_double_s": self.t_double_s,
            "dominant_states": [
                {"state": state, "participation": participation}
                for state, participation in self.dominant_states
            ],
        }


@dataclass(frozen=True)
class ModeSet(Sequence):
    """The modes of one system, sorted by natural frequency; a sequence of :class:`Mode`.

    Parameters
    ----------
    modes : tuple of Mode
        The modes.
    """

    modes: tuple[Mode, ...]

    def __len__(self) -> int:
        return len(self.modes)

    def __getitem__(self, index):
        return self.modes[index]

    def to_dict(self) -> dict[str, Any]:
        """``{"modes": [...]}``, each mode as :meth:`Mode.to_dict`."""
        return {"modes": [m.to_dict() for m in self.modes]}

    def to_frame(self):
        """One row per mode: ``real``, ``imag`` [1/s], ``omega_n_rad_s``, ``zeta``,
        ``omega_d_rad_s``, ``period_s``, ``t_half_s``, ``t_double_s`` and ``dominant_states``
        (text); undefined values are NaN."""
        import pandas as pd

        rows = []
        for mode in self.modes:
            row = mode.to_dict()
            row["dominant_states"] = ", ".join(f"{n} {p:.2f}" for n, p in mode.dominant_states)
            rows.append(row)
        return pd.DataFrame(rows, columns=list(Mode.__dataclass_fields__)).astype(
            {"zeta": float, "period_s": float, "t_half_s": float, "t_double_s": float}
        )

    def plot(self, ax=None):
        """The eigenvalues in the s-plane; returns the matplotlib axes."""
        from hqcert import plots

        return plots.modes(self, ax)


def modes(model: LinearModel | control.StateSpace, *, pade_order: int = 3) -> list[Mode]:
    """Every eigenvalue of the state matrix as a :class:`Mode`.

    Parameters
    ----------
    model : LinearModel or control.StateSpace
        The system. Internal delays of a :class:`LinearModel` are closed with Padé approximants
        (their states are named ``pade:<delay>:<i>``); input delays do not change the modes.
    pade_order : int
        Order of the Padé approximant of each internal delay.

    Returns
    -------
    list of Mode
        Sorted by natural frequency [rad/s], then imaginary part [1/s]. The eigenvalues of a
        :class:`LinearModel` are those of the Monte Carlo's engine for the model
        (:func:`hqcert.metrics.batch.model_evidence`), bit for bit.
    """
    if isinstance(model, LinearModel):
        system = model.rational(pade_order)
    elif isinstance(model, control.StateSpace):
        system = model
    else:
        raise TypeError(f"expected a LinearModel or control.StateSpace, got {type(model).__name__}")
    a = np.asarray(system.A, dtype=float)
    if a.size == 0:
        return []
    names = list(system.state_labels)
    eigenvalues, left, right = scipy.linalg.eig(a, left=True, right=True)
    if isinstance(model, LinearModel):
        eigenvalues, vectors = _batch_eigenvalues(model, pade_order, eigenvalues)
    else:
        vectors = np.arange(eigenvalues.size)
    result = [
        Mode.from_eigenvalue(lam, _dominant_states(right[:, i], left[:, i], names))
        for lam, i in zip(eigenvalues, vectors, strict=True)
    ]
    return sorted(result, key=lambda mode: (mode.omega_n_rad_s, mode.imag))


def _batch_eigenvalues(model: LinearModel, pade_order: int, full: np.ndarray):
    """The eigenvalues of the Monte Carlo's engine (a batch of one), and for each the index of
    the eigenvector of ``full`` (the eigenvalues of the whole Padé-closed matrix) it is paired
    with: the pairing of least total distance."""
    from hqcert.metrics.batch import model_evidence

    eigenvalues = model_evidence(model, pade_order=pade_order).eigenvalues
    distance = np.abs(eigenvalues[:, None] - full[None, :])
    _, vectors = scipy.optimize.linear_sum_assignment(distance)
    return eigenvalues, vectors


def _dominant_states(
    right: np.ndarray, left: np.ndarray, names: list[str]
) -> tuple[tuple[str, float], ...]:
    """States with the largest normalised participation factors ``|v_k w_k| / Σ|v_j w_j|``.

    For a defective eigenvalue (``w^H v = 0``, e.g. a double integrator) the products vanish;
    the mode-shape magnitudes ``|v_k|² / Σ|v_j|²`` are used instead.
    """
    products = np.abs(right * np.conj(left))
    total = products.sum()
    if not total > 1e-12 * np.linalg.norm(right) * np.linalg.norm(left):
        products = np.abs(right) ** 2
        total = products.sum()
    participation = products / total
    order = np.argsort(-participation, kind="stable")[:DOMINANT_STATES_MAX]
    return tuple(
        (names[k], float(participation[k])) for k in order if participation[k] >= PARTICIPATION_MIN
    )


def modes_table(modes: list[Mode]) -> str:
    """A fixed-width text table of ``modes`` for a terminal.

    Columns: eigenvalue [1/s], ωn [rad/s], ζ [-], period [s], time to half (``t½``) or double
    (``t2``) amplitude [s], and the dominant states with their participation factors.
    """
    header = (
        f"{'eigenvalue [1/s]':>24}  {'ωn [rad/s]':>10}  {'ζ':>7}  {'period [s]':>10}  "
        f"{'t½/t2 [s]':>12}  dominant states"
    )
    lines = [header, "-" * len(header)]
    for mode in modes:
        eigenvalue = f"{mode.real:.4g}"
        if mode.imag:
            eigenvalue += f" {'-' if mode.imag < 0.0 else '+'} {abs(mode.imag):.4g}j"
        zeta = "-" if mode.zeta is None else f"{mode.zeta:.3f}"
        period = "-" if mode.period_s is None else f"{mode.period_s:.3g}"
        if mode.t_half_s is not None:
            time = f"t½ {mode.t_half_s:.3g}"
        elif mode.t_double_s is not None:
            time = f"t2 {mode.t_double_s:.3g}"
        else:
            time = "-"
        states = ", ".join(f"{name} {p:.2f}" for name, p in mode.dominant_states)
        lines.append(
            f"{eigenvalue:>24}  {mode.omega_n_rad_s:>10.4g}  {zeta:>7}  {period:>10}  "
            f"{time:>12}  {states}"
        )
    return "\n".join(lines)
