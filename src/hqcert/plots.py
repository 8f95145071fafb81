"""Drawing of result objects on matplotlib axes (the ``plot(ax=None)`` methods of the results).

Every function draws one result on given axes, or on a new figure when none are given, and
returns the axes; matplotlib is imported only when something is drawn.
"""

from __future__ import annotations

import numpy as np


def _axes(ax, n: int):
    """``ax`` as given, or ``n`` new stacked axes (one axes when ``n == 1``)."""
    if ax is not None:
        return ax
    import matplotlib.pyplot as plt

    size = (6.0, 2.4 * n + 0.8)
    _, axes = plt.subplots(n, 1, sharex=n > 1, figsize=size, squeeze=False, layout="constrained")
    return axes[0, 0] if n == 1 else axes[:, 0]


def bode(omega_rad_s, gain_db, phase_deg, ax=None, *, label=None, marks=()):
    """Gain [dB] and phase [deg] against frequency [rad/s] on two axes.

    Parameters
    ----------
    omega_rad_s, gain_db, phase_deg : array_like
        Frequencies [rad/s], gain [dB], continuous phase [deg].
    ax : sequence of two matplotlib Axes, optional
        Gain and phase axes; default a new figure.
    label : str, optional
        Legend label of the curves.
    marks : sequence of (str, float)
        Vertical lines at named frequencies [rad/s] (None values are skipped).

    Returns
    -------
    numpy.ndarray of matplotlib.axes.Axes
        The gain and phase axes.
    """
    ax_gain, ax_phase = _axes(ax, 2)
    ax_gain.semilogx(omega_rad_s, gain_db, label=label)
    ax_phase.semilogx(omega_rad_s, phase_deg, label=label)
    for k, (name, omega) in enumerate(marks):
        if omega is None:
            continue
        ax_gain.axvline(omega, color=f"C{k + 1}", lw=0.8, ls="--")
        ax_phase.axvline(omega, color=f"C{k + 1}", lw=0.8, ls="--", label=f"{name} {omega:.3g}")
    if any(omega is not None for _, omega in marks):
        ax_phase.legend(fontsize=7, title="[rad/s]", title_fontsize=7, loc="lower left")
    ax_gain.set_ylabel("gain [dB]")
    ax_phase.set_ylabel("phase [deg]")
    ax_phase.set_xlabel("ω [rad/s]")
    return np.array([ax_gain, ax_phase])


def bandwidth(result, ax=None):
    """Bode curves of a :class:`~hqcert.metrics.bandwidth.BandwidthResult` with ω_BW,phase,
    ω_BW,gain and ω180 marked, the -135 and -180 deg phase lines drawn.

    Parameters
    ----------
    result : BandwidthResult
        The result.
    ax : sequence of two matplotlib Axes, optional
        Gain and phase axes; default a new figure.

    Returns
    -------
    numpy.ndarray of matplotlib.axes.Axes
    """
    axes = bode(
        result.omega_rad_s,
        result.gain_db,
        result.phase_deg,
        ax,
        marks=(
            ("ω_BW,phase", result.omega_bw_phase_rad_s),
            ("ω_BW,gain", result.omega_bw_gain_rad_s),
            ("ω180", result.omega_180_rad_s),
        ),
    )
    for level in (-135.0, -180.0):
        axes[1].axhline(level, color="0.5", lw=0.6)
    return axes


def modes(mode_set, ax=None):
    """Eigenvalues of a :class:`~hqcert.metrics.modes.ModeSet` in the s-plane [1/s].

    Parameters
    ----------
    mode_set : ModeSet
        The modes.
    ax : matplotlib Axes, optional
        Default a new figure.

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = _axes(ax, 1)
    ax.plot([m.real for m in mode_set], [m.imag for m in mode_set], "x", color="C3")
    ax.axvline(0.0, color="0.5", lw=0.6)
    ax.axhline(0.0, color="0.5", lw=0.6)
    ax.set_xlabel("Re λ [1/s]")
    ax.set_ylabel("Im λ [1/s]")
    return ax


def quickness(study, ax=None):
    """Quickness Q [1/s] against the peak attitude change [deg] of a
    :class:`~hqcert.metrics.manoeuvres.QuicknessStudy` (undefined points are left out).

    Parameters
    ----------
    study : QuicknessStudy
        The study.
    ax : matplotlib Axes, optional
        Default a new figure.

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = _axes(ax, 1)
    points = [(p.peak_change_deg, p.q_per_s) for p in study.points if p.q_per_s is not None]
    if points:
        x, y = zip(*points, strict=True)
        ax.plot(x, y, "o-", color="C0")
    ax.set_xlabel(f"peak {study.axis} attitude change [deg]")
    ax.set_ylabel("quickness Q [1/s]")
    return ax


def identified(response, ax=None):
    """Gain [dB], phase [deg] and coherence [-] of an
    :class:`~hqcert.metrics.identification.IdentifiedResponse` on three axes.

    Parameters
    ----------
    response : IdentifiedResponse
        The identified response.
    ax : sequence of three matplotlib Axes, optional
        Default a new figure.

    Returns
    -------
    numpy.ndarray of matplotlib.axes.Axes
    """
    axes = _axes(ax, 3)
    bode(response.omega_rad_s, response.gain_db, response.phase_deg, axes[:2])
    axes[2].semilogx(response.omega_rad_s, response.coherence)
    axes[2].set_ylim(0.0, 1.05)
    axes[2].set_ylabel("coherence γ² [-]")
    axes[2].set_xlabel("ω [rad/s]")
    axes[1].set_xlabel("")
    return np.asarray(axes)
