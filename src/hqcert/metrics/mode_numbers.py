"""Natural frequency and damping of eigenvalues: the one definition of every path.

A leaf of :mod:`hqcert.metrics`: the scalar :class:`hqcert.metrics.modes.Mode` and the batched
engine (:mod:`hqcert.metrics.batch`) both read their numbers from :func:`mode_numbers`.
"""

from __future__ import annotations

import numpy as np

#: An imaginary part at most this fraction of the eigenvalue's modulus is rounding of a repeated
#: real eigenvalue and is taken as zero.
REAL_TOLERANCE = 1e-9


def mode_numbers(eigenvalues: np.ndarray):
    """Real part [1/s], imaginary part [rad/s], natural frequency ωn [rad/s] and damping ζ [-]
    of each eigenvalue (ζ NaN where ωn is 0), the one definition of every path.

    An imaginary part below ``REAL_TOLERANCE`` of the modulus is rounding of a repeated real
    eigenvalue and is taken as zero.
    """
    eigenvalues = np.asarray(eigenvalues, dtype=complex)
    real, imag = eigenvalues.real.copy(), eigenvalues.imag.copy()
    omega_n = np.abs(eigenvalues)
    imag[np.abs(imag) <= REAL_TOLERANCE * omega_n] = 0.0
    omega_n = np.where(imag == 0.0, np.abs(real), omega_n)
    with np.errstate(divide="ignore", invalid="ignore"):
        zeta = np.where(omega_n > 0.0, -real / omega_n, np.nan)
    return real, imag, omega_n, zeta
