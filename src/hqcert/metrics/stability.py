"""The stability rule of every path (nominal assessment, Monte Carlo, disturbance metrics).

A closed loop is judged on the eigenvalues of its Padé-closed model (every delay replaced by a
Padé approximant of the plan's ``pade_order``, the model :func:`hqcert.metrics.modes.modes`
uses): it is unstable when any eigenvalue has a real part above
:data:`UNSTABLE_REAL_PART_1_S`. Neutral modes (heading, position and other pure integrators,
``Re λ = 0``) are not unstable. The frequency-domain and time-domain metrics of an unstable
closed loop are not meaningful: it gets no Level, with :data:`UNSTABLE_TEXT` as the reason.
"""

from __future__ import annotations

import numpy as np

from hqcert.metrics import _batch_reasons as R

#: An eigenvalue with a real part above this [1/s] is unstable (it doubles in less than
#: ln 2 / 1e-6 s ≈ 8 days; numerical zeros of neutral modes stay far below it).
UNSTABLE_REAL_PART_1_S = 1e-6
#: Why the metrics of an unstable closed loop are undefined.
UNSTABLE_TEXT = R.REASONS[R.CLOSED_LOOP_UNSTABLE]


def unstable_poles(eigenvalues) -> np.ndarray:
    """Which eigenvalues are unstable.

    Parameters
    ----------
    eigenvalues : array_like of complex
        Eigenvalues [1/s] of Padé-closed loops, any shape.

    Returns
    -------
    numpy.ndarray of bool
        Same shape; NaN eigenvalues are not unstable.
    """
    return np.asarray(eigenvalues).real > UNSTABLE_REAL_PART_1_S


def unstable(eigenvalues) -> np.ndarray:
    """Whether each closed loop is unstable.

    Parameters
    ----------
    eigenvalues : array_like of complex, shape (..., n)
        The eigenvalues [1/s] of each closed loop along the last axis.

    Returns
    -------
    numpy.ndarray of bool, shape (...)
        True where any eigenvalue is unstable.
    """
    return unstable_poles(eigenvalues).any(axis=-1)


def unstable_text(poles) -> str | None:
    """Why the metrics of a closed loop with these eigenvalues are undefined (None if stable).

    Parameters
    ----------
    poles : array_like of complex, shape (n,)
        Eigenvalues [1/s] of the Padé-closed loop.
    """
    poles = np.atleast_1d(np.asarray(poles, dtype=complex))
    bad = poles[unstable_poles(poles)]
    if bad.size == 0:
        return None
    worst = bad[np.argmax(bad.real)]
    return (
        f"{UNSTABLE_TEXT} ({bad.size} pole(s) with positive real part, worst "
        f"λ = {worst.real:.3g}{worst.imag:+.3g}j 1/s)"
    )
