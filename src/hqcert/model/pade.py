"""The one Padé realisation of a pure delay ``e^(-s τ)`` used by every path.

The approximant of ``e^(-p)`` (``p = s τ``) is put in controllable canonical form once per
order (:func:`pade_unit_realization`); a delay ``τ`` is the realisation ``(A/τ, B/τ, C, D)``
(:func:`pade_realization`), whose entries are of order ``1/τ`` (the canonical form of the
τ-scaled polynomials has entries of order ``1/τ^order``).
"""

from __future__ import annotations

import functools

import control
import numpy as np


@functools.lru_cache(maxsize=16)
def pade_polynomials(order: int) -> tuple[np.ndarray, np.ndarray]:
    """Numerator and monic denominator of the Padé approximant of ``e^(-p)``, in ``p = s τ``
    (coefficients highest power first, the numerator padded to the denominator's length)."""
    num, den = control.pade(1.0, order)
    num = np.asarray(num, dtype=float) / den[0]
    den = np.asarray(den, dtype=float) / den[0]
    num = np.concatenate([np.zeros(den.size - num.size), num])
    num.setflags(write=False)
    den.setflags(write=False)
    return num, den


@functools.lru_cache(maxsize=16)
def pade_unit_realization(order: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """Controllable canonical form (A, B, C, D) of the Padé approximant for ``τ = 1``."""
    num, den = pade_polynomials(order)
    a = np.zeros((order, order))
    a[0] = -den[1:]
    a[1:, :-1] = np.eye(order - 1)
    b = np.zeros((order, 1))
    b[0, 0] = 1.0
    d = float(num[0])
    c = (num[1:] - d * den[1:])[None, :]
    for array in (a, b, c):
        array.setflags(write=False)
    return a, b, c, d


@functools.lru_cache(maxsize=256)
def pade_realization(delay_s: float, order: int):
    """State space (A, B, C, D) of the Padé approximant of ``e^(-s delay_s)``.

    Parameters
    ----------
    delay_s : float
        Delay [s], ≥ 0; a zero delay is the empty system with ``D = 1``.
    order : int
        Padé order.

    Returns
    -------
    tuple of numpy.ndarray
        A, B, C, D (read-only; cached per delay and order).
    """
    if delay_s == 0.0:
        out = (np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), np.ones((1, 1)))
    else:
        a, b, c, d = pade_unit_realization(order)
        out = (a / delay_s, b / delay_s, c.copy(), np.array([[d]]))
    for array in out:
        array.setflags(write=False)
    return out
