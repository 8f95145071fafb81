"""The one Padé realisation: its response is the Padé approximant, on every path."""

from __future__ import annotations

import control
import numpy as np
import pytest

from delayed_loop import delayed_loop
from hqcert.model.pade import pade_realization, pade_unit_realization


@pytest.mark.parametrize("order", [1, 3, 5])
@pytest.mark.parametrize("delay_s", [0.01, 0.16])
def test_realization_is_the_pade_approximant(order, delay_s):
    a, b, c, d = pade_realization(delay_s, order)
    num, den = control.pade(delay_s, order)
    s = 1j * np.geomspace(0.1, 5.0 / delay_s, 50)
    realised = np.array([(c @ np.linalg.solve(si * np.eye(order) - a, b) + d)[0, 0] for si in s])
    np.testing.assert_allclose(realised, np.polyval(num, s) / np.polyval(den, s), rtol=1e-10)
    # entries of order 1/τ (the unit realisation scaled), not 1/τ^order
    np.testing.assert_array_equal(a * delay_s, pade_unit_realization(order)[0])


def test_closed_delay_loop_poles_are_those_of_the_pade_loop():
    """x' = -x + u(t - τ) fed back u = -2 x: poles of (s + 1)(den) + 2 num = 0."""
    tau, order = 0.2, 3
    model = delayed_loop(tau)
    num, den = control.pade(tau, order)
    expected = np.roots(np.polyadd(np.polymul([1.0, 1.0], den), 2.0 * np.asarray(num)))
    poles = np.linalg.eigvals(np.asarray(model.rational(order).A))
    np.testing.assert_allclose(np.sort_complex(poles), np.sort_complex(expected), rtol=1e-9)
