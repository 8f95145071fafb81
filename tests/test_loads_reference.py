"""Loads and a short flight of the reference aircraft against stored reference values.

``tests/data/loads_reference.npz`` holds the loads and states that the surface-by-surface,
rotor-by-rotor implementation of the flight model (commit 220cbc6) computed for the cases of
:func:`cases` and :func:`flight`: the one-pass array evaluation must reproduce them to
rounding. Regenerate (only on purpose, with the implementation taken as reference on the
import path) with ``python tests/test_loads_reference.py``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

REFERENCE = Path(__file__).parent / "data" / "loads_reference.npz"
N_SAMPLES = 16


def _aircraft():
    from hqcert.model.load import load_model
    from hqcert.resources import data_dir

    return load_model(data_dir("models") / "polimi-evtol")


#: Rate and sideslip derivatives given to every surface (the fins must ignore them), which
#: the reference aircraft leaves at zero.
DERIVATIVES = {
    "cl_q_per_rad": 3.0,
    "cm_q_per_rad": -9.0,
    "croll_p_per_rad": -0.45,
    "cn_r_per_rad": -0.12,
    "cy_beta_per_rad": -0.3,
    "croll_beta_per_rad": -0.08,
    "cn_beta_per_rad": 0.06,
}
CASES = ("interference", "clean", "stopped", "derivatives")


def vehicle_of(case: str):
    """The vehicle of a reference case."""
    from dataclasses import replace

    from hqcert.dynamics.vehicle import build_vehicle

    aircraft = _aircraft()
    if case == "interference":
        return build_vehicle(aircraft, n_samples=N_SAMPLES)
    if case == "clean":
        return build_vehicle(aircraft, n_samples=N_SAMPLES, interference=False)
    if case == "stopped":
        return build_vehicle(
            aircraft, n_samples=N_SAMPLES, stopped_rotors=["R1L", "R3R"], deflection_rad=[0, 0, 0]
        )
    vehicle = build_vehicle(aircraft, n_samples=N_SAMPLES)
    return replace(vehicle, surfaces=tuple(replace(s, **DERIVATIVES) for s in vehicle.surfaces))


def cases() -> dict[str, np.ndarray]:
    """Loads at random states of four configurations: interference on, off, two rotors
    stopped, and every surface with rate and sideslip derivatives; control-surface
    deflections per sample."""
    from hqcert.dynamics.vehicle import total_loads

    rng = np.random.default_rng(19)
    vehicles = {case: vehicle_of(case) for case in CASES}
    out = {}
    for name, vehicle in vehicles.items():
        x = np.zeros((N_SAMPLES, vehicle.n_states))
        x[:, 0:3] = rng.normal(size=(N_SAMPLES, 3)) * [12.0, 5.0, 5.0] + [8.0, 0.0, 0.0]
        x[:, 3:6] = rng.normal(size=(N_SAMPLES, 3)) * 0.8
        x[:, 6:9] = rng.normal(size=(N_SAMPLES, 3)) * 0.3
        x[:, vehicle.rotor_slice] = rng.uniform(50.0, 600.0, size=(N_SAMPLES, vehicle.n_rotors))
        x[:, vehicle.pusher_slice] = rng.uniform(0.0, 600.0, size=(N_SAMPLES, vehicle.n_pushers))
        omega_dot = rng.normal(size=(N_SAMPLES, vehicle.n_rotors)) * 100.0
        deflection = rng.normal(size=(N_SAMPLES, len(vehicle.control_names))) * 0.2
        loads = total_loads(vehicle, x, omega_dot, deflection_rad=deflection)
        out[f"{name}_x"] = x
        out[f"{name}_omega_dot"] = omega_dot
        out[f"{name}_deflection"] = deflection
        out[f"{name}_force"] = loads.force_n
        out[f"{name}_moment"] = loads.moment_nm
        out[f"{name}_thrust"] = loads.rotor_thrust_n
        out[f"{name}_pusher"] = loads.pusher_thrust_n
    return out


def flight() -> np.ndarray:
    """States of three pitch pulses from the 6 m/s trim, every 20th step of 1.5 s."""
    from hqcert.dynamics.simulate import simulate
    from hqcert.dynamics.trim import TrimCondition, trim

    aircraft = _aircraft()
    point = trim(aircraft, TrimCondition(speed_m_s=6.0))
    t = np.arange(0.0, 1.5, 0.005)
    pilot = np.zeros((3, t.size, 5))
    pilot[:, (t >= 0.2) & (t < 0.7), 0] = [[2.0], [-5.0], [9.0]]
    pilot[:, :, 1] = 1.0
    return simulate(aircraft, point, t, pilot, n_samples=3).history.x[:, ::20]


@pytest.fixture(scope="module")
def reference():
    with np.load(REFERENCE) as data:
        return dict(data)


@pytest.mark.parametrize("case", CASES)
def test_loads_equal_the_reference_implementation(reference, case):
    from hqcert.dynamics.vehicle import total_loads

    loads = total_loads(
        vehicle_of(case),
        reference[f"{case}_x"],
        reference[f"{case}_omega_dot"],
        deflection_rad=reference[f"{case}_deflection"],
    )
    for got, key in (
        (loads.force_n, "force"),
        (loads.moment_nm, "moment"),
        (loads.rotor_thrust_n, "thrust"),
        (loads.pusher_thrust_n, "pusher"),
    ):
        expected = reference[f"{case}_{key}"]
        scale = np.abs(expected).max()
        np.testing.assert_allclose(got, expected, rtol=0, atol=1e-12 * scale, err_msg=key)


def test_flight_equals_the_reference_implementation(reference):
    got = flight()
    expected = reference["flight"]
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-9 * np.abs(expected).max())


if __name__ == "__main__":
    np.savez_compressed(REFERENCE, flight=flight(), **cases())
    print(f"wrote {REFERENCE}")
