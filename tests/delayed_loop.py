"""The closed-form delayed loop of the tests: x' = -x + u(t - τ) fed back u = -2 x.

Its characteristic equation is s + 1 + 2 e^(-sτ) = 0: stable for τ < 2π/(3√3) ≈ 1.21 s
(the crossing at ω = √3 rad/s), unstable beyond; with a Padé approximant num/den of e^(-sτ)
its poles are the roots of (s + 1) den + 2 num.
"""

import numpy as np

from hqcert.model.linear import InternalDelay, LinearModel, Signal


def delayed_loop(tau_s: float) -> LinearModel:
    """The loop with internal delay ``tau_s`` [s]."""
    return LinearModel(
        name="delayed loop",
        A=np.array([[-1.0]]),
        B=np.array([[0.0, 1.0]]),
        C=np.array([[1.0], [-2.0]]),
        D=np.zeros((2, 2)),
        states=(Signal("x", "-"),),
        inputs=(Signal("u", "-"),),
        outputs=(Signal("x", "-"),),
        internal_delays=(InternalDelay("loop", tau_s),),
    )
