"""Numbers for people: three significant digits, the unit's zero tolerance, no 16-digit floats."""

import math

import pytest

from hqcert.formatting import format_number, format_quantity, split_unit
from hqcert.report.write import _fmt


@pytest.mark.parametrize(
    "value, unit, text",
    [
        (6.289123456789012, "rad/s", "6.29"),
        (0.07391234, "s", "0.0739"),
        (1578.4, "1/s", "1578"),
        (23.527, "rad/s", "23.5"),
        (-0.403125, "%", "-0.403"),
        (1.7e-38, "-", "0"),
        (3e-7, "deg", "0"),  # below the unit's tolerance
        (3e-7, "-", "3.00e-07"),  # a ratio keeps it
        (2.5e7, "-", "2.50e+07"),
        (0.0, "s", "0"),
        (None, "s", "—"),
        (math.nan, "s", "—"),
        (math.inf, "deg", "∞"),
        ("-inf", "deg", "−∞"),
    ],
)
def test_format_number(value, unit, text):
    assert format_number(value, unit) == text


def test_quantities_carry_their_unit_from_the_name():
    assert split_unit("omega_bw_rad_s") == ("omega_bw", "rad/s")
    assert split_unit("achievable_rate_deg_s") == ("achievable_rate", "deg/s")
    assert split_unit("zeta") == ("zeta", "-")
    assert format_quantity("tau_p_s", 0.0739123) == "tau_p = 0.0739 s"
    assert format_quantity("off_axis_attitude_ratio", 1.7e-38) == "off_axis_attitude_ratio = 0"
    assert format_quantity("peak_attitude_change_deg", "inf") == "peak_attitude_change = ∞"


def test_report_patterns_print_negligible_values_as_zero():
    assert _fmt(1.7e-38, "%+.3g") == "+0"
    assert _fmt(-2.0e-12, "%.3f") == "0.000"
    assert _fmt(0.123456, "%.3f") == "0.123"
    assert _fmt(12.3456) == "12.3"
