"""The vocabulary of reasons of the linear metrics (scalar and batched): why a value is
undefined (NaN / None) or how it was set.

Code 0 means the value is defined with nothing to add; every other code indexes
:data:`REASONS`. :data:`CLOSED_LOOP_UNSTABLE` marks every metric of a sample whose closed loop
is unstable (:mod:`hqcert.metrics.stability`): its numbers are not meaningful and it gets no
Level.
"""

from __future__ import annotations

DEFINED = 0
BW_NOT_FINITE = 1
BW_PHASE_TOO_FAST = 2
BW_NO_PHASE_135 = 3
BW_NO_PHASE_180 = 4
BW_NO_GAIN = 5
BW_2W180_ABOVE_BAND = 6
BW_RATE_UNDEFINED = 7
BW_PHASE_PRACTICE = 8
BW_ACAH_NO_PHASE = 9
HEAVE_NO_CHANNEL = 10
HEAVE_FEW_POINTS = 11
HEAVE_NO_MOVE = 12
HEAVE_FIT_FAILED = 13
MODE_ZERO = 14
CLOSED_LOOP_UNSTABLE = 15

#: Reason texts, indexed by code.
REASONS: tuple[str, ...] = (
    "",
    "response is not finite and nonzero in the search band: bandwidth and phase delay undefined",
    "phase changes by more than 90 deg between grid points: increase n_grid",
    "phase does not reach -135 deg in the search band: phase bandwidth undefined",
    "phase does not reach -180 deg in the search band: omega_180, gain bandwidth and phase "
    "delay undefined",
    "gain does not reach gain(omega_180) + 6 dB below omega_180: gain bandwidth undefined",
    "2 omega_180 is above the band top: phase delay undefined",
    "rate-response bandwidth undefined: needs the gain and phase bandwidths (or the phase "
    "bandwidth when omega_180 is undefined)",
    "bandwidth taken as the phase bandwidth (ADS-33 practice): omega_180 undefined",
    "ACAH bandwidth is the phase bandwidth, which is undefined",
    "model has no h_dot output or no d_col input: heave fit undefined",
    "fewer than 4 samples in the heave fit window",
    "vertical rate does not move from trim after the collective step",
    "least-squares heave fit did not converge",
    "zero eigenvalue: damping ratio undefined",
    "closed loop unstable: metrics are not meaningful",
)
