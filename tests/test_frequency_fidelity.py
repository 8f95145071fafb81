"""Frequency-domain fidelity: Tischler cost J, MUAD envelopes, Theil inequality coefficient."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from hqcert.errors import InputError
from hqcert.fidelity.frequency import (
    COST_EXCEEDED,
    MUAD_ENVELOPES,
    mismatch_cost,
    muad_check,
    theil_inequality,
)

OMEGA_RAD_S = np.geomspace(0.3, 30.0, 300)


def reference_response(omega):
    """A second-order response with a delay, the 'flight-test' H."""
    s = 1j * omega
    return 16.0 * np.exp(-0.05 * s) / (s**2 + 4.8 * s + 16.0)


def offset(response, gain_db, phase_deg):
    """``response`` with a constant gain [dB] and phase [deg] offset."""
    return response * 10.0 ** (gain_db / 20.0) * np.exp(1j * math.radians(phase_deg))


# ---------------------------------------------------------------- cost J


def test_cost_of_identical_responses_is_zero():
    h = reference_response(OMEGA_RAD_S)
    result = mismatch_cost(OMEGA_RAD_S, h, h, np.ones(OMEGA_RAD_S.size))
    assert result.cost == 0.0
    assert result.verdict == "nearly indistinguishable"
    assert result.n_points == 20
    assert result.band_rad_s == pytest.approx((0.3, 30.0))


@pytest.mark.parametrize(("gain_db", "phase_deg"), [(2.0, 10.0), (-1.5, -25.0), (0.0, 40.0)])
def test_cost_of_constant_offsets_matches_hand_computation(gain_db, phase_deg):
    h = reference_response(OMEGA_RAD_S)
    model = offset(h, gain_db, phase_deg)
    result = mismatch_cost(OMEGA_RAD_S, model, h, np.ones(OMEGA_RAD_S.size))
    weight = (1.58 * (1.0 - math.exp(-1.0))) ** 2
    expected = 20.0 * weight * (gain_db**2 + 0.01745 * phase_deg**2)
    assert result.cost == pytest.approx(expected, rel=1e-10)
    np.testing.assert_allclose(result.gain_error_db, gain_db, atol=1e-10)
    np.testing.assert_allclose(result.phase_error_deg, phase_deg, atol=1e-10)
    assert np.sum(result.contribution) == pytest.approx(result.cost)


def test_lower_coherence_gives_smaller_cost():
    h = reference_response(OMEGA_RAD_S)
    model = offset(h, 2.0, 10.0)
    full = mismatch_cost(OMEGA_RAD_S, model, h, np.ones(OMEGA_RAD_S.size))
    partial = mismatch_cost(
        OMEGA_RAD_S, model, h, np.full(OMEGA_RAD_S.size, 0.7), band_rad_s=(0.3, 30.0)
    )
    assert partial.cost < full.cost
    assert partial.band_from == "given"


def test_default_band_is_the_coherent_band():
    h = reference_response(OMEGA_RAD_S)
    coherence = np.where((OMEGA_RAD_S >= 1.0) & (OMEGA_RAD_S <= 10.0), 0.9, 0.3)
    result = mismatch_cost(OMEGA_RAD_S, offset(h, 1.0, 0.0), h, coherence, n_points=12)
    inside = OMEGA_RAD_S[coherence >= 0.6]
    assert result.band_rad_s == (inside[0], inside[-1])
    assert result.omega_rad_s.size == 12
    assert result.omega_rad_s[0] == pytest.approx(inside[0])
    np.testing.assert_allclose(result.coherence, 0.9)
    assert "coherence >= 0.6" in result.band_from


def test_verdicts_and_statuses():
    h = reference_response(OMEGA_RAD_S)
    ones = np.ones(OMEGA_RAD_S.size)
    verdicts = [
        mismatch_cost(OMEGA_RAD_S, offset(h, gain_db, 0.0), h, ones).verdict
        for gain_db in (1.0, 2.0, 2.6, 3.0, 4.0)
    ]
    assert verdicts == [
        "nearly indistinguishable",
        "acceptable",
        "tolerable for a single transfer function",
        "tolerable for a single transfer function only at the upper end of 150–200",
        COST_EXCEEDED,
    ]
    result = mismatch_cost(OMEGA_RAD_S, offset(h, 1.0, 0.0), h, ones)
    statuses = {constant.name: constant.status for constant in result.constants}
    assert statuses == {"W_g": "sourced", "W_p": "sourced", "c_γ": "provisional"}
    assert all(threshold.status == "provisional" for threshold in result.thresholds)
    assert [threshold.limit for threshold in result.thresholds] == [50.0, 100.0, 150.0, 200.0]
    assert result.status == "provisional"
    json.dumps(result.to_dict())


def test_phase_difference_is_continuous_across_180_deg():
    h = reference_response(OMEGA_RAD_S)
    delayed = h * np.exp(-0.2j * OMEGA_RAD_S)
    result = mismatch_cost(OMEGA_RAD_S, delayed, h, np.ones(OMEGA_RAD_S.size))
    np.testing.assert_allclose(
        result.phase_error_deg, -np.degrees(0.2 * result.omega_rad_s), rtol=1e-3
    )
    assert result.phase_error_deg[-1] < -180.0


@pytest.mark.parametrize(
    ("kwargs", "pattern"),
    [
        ({"coherence": np.full(300, 0.3)}, r"coherence: no two adjacent frequencies"),
        ({"coherence": np.full(300, 1.2)}, r"coherence: coherence must lie in \[0, 1\]"),
        ({"band_rad_s": (0.1, 10.0)}, r"band_rad_s: must satisfy"),
        ({"n_points": 1}, r"n_points: must be an integer >= 2"),
        ({"model": np.zeros(300)}, r"model: values must be finite and nonzero"),
        ({"reference": np.ones(3)}, r"reference: has 3 values, expected 300"),
    ],
)
def test_cost_refuses_bad_input(kwargs, pattern):
    h = reference_response(OMEGA_RAD_S)
    arguments = {"model": h, "reference": h, "coherence": np.ones(300), **kwargs}
    with pytest.raises(InputError, match=pattern):
        mismatch_cost(OMEGA_RAD_S, **arguments)


# ---------------------------------------------------------------- MUAD


def test_identical_responses_lie_inside_the_muad_envelopes():
    result = muad_check(OMEGA_RAD_S, np.ones(OMEGA_RAD_S.size))
    assert result.all_inside
    assert np.all(result.gain_inside) and np.all(result.phase_inside)
    assert result.worst_gain.excursion < 0.0 and result.worst_phase.excursion < 0.0
    assert result.status == "provisional"
    assert "verify every coefficient" in result.note
    assert all(envelope.status == "provisional" for envelope in result.envelopes)
    json.dumps(result.to_dict())


def test_large_gain_offset_lies_outside():
    mismatch = np.full(OMEGA_RAD_S.size, 10.0 ** (12.0 / 20.0))
    result = muad_check(OMEGA_RAD_S, mismatch)
    assert not result.all_inside
    assert not np.any(result.gain_inside[OMEGA_RAD_S < 10.0])
    assert np.all(result.phase_inside)
    worst = result.worst_gain
    assert worst.bound == "gain upper" and worst.unit == "dB"
    k = int(np.argmin(result.gain_upper_db))
    assert worst.omega_rad_s == OMEGA_RAD_S[k]
    assert worst.excursion == pytest.approx(12.0 - result.gain_upper_db[k])


def test_added_delay_leaves_through_the_phase_lower_envelope():
    result = muad_check(OMEGA_RAD_S, np.exp(-0.1j * OMEGA_RAD_S))
    assert np.all(result.gain_inside)
    assert result.worst_phase.bound == "phase lower"
    assert result.worst_phase.excursion > 0.0
    assert not result.all_inside


def test_envelope_reading_by_hand_at_one_rad_s():
    """Gain envelopes by magnitude [dB], phase envelopes by phase [deg] at s = j."""
    values = {}
    for envelope in MUAD_ENVELOPES:
        a, b, c = envelope.numerator
        d, e, f = envelope.denominator
        h = (c - a + 1j * b) / (f - d + 1j * e) * np.exp(1j * envelope.exponent_s)
        hand = 20.0 * math.log10(abs(h)) if envelope.quantity == "gain" else np.degrees(np.angle(h))
        values[envelope.name] = float(envelope.evaluate(np.array([1.0]))[0])
        assert values[envelope.name] == pytest.approx(hand, rel=1e-12)
    assert values["gain lower"] < 0.0 < values["gain upper"]
    assert values["phase lower"] < 0.0 < values["phase upper"]


# ---------------------------------------------------------------- Theil inequality


def test_theil_inequality_of_identical_and_sign_flipped_signals():
    t_s = np.linspace(0.0, 10.0, 501)
    y = np.sin(1.3 * t_s) + 0.2 * t_s
    assert theil_inequality(y, y) == 0.0
    assert theil_inequality(-y, y) == pytest.approx(1.0)
    assert 0.0 < theil_inequality(1.1 * y, y) < 0.25


def test_theil_inequality_refuses_bad_input():
    with pytest.raises(InputError, match="TIC undefined"):
        theil_inequality(np.zeros(5), np.zeros(5))
    with pytest.raises(InputError, match="reference: has 4 values, expected 5"):
        theil_inequality(np.ones(5), np.ones(4))
