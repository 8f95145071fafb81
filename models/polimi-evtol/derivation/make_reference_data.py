"""Regenerate the example reference data of the fidelity assessment (see ../README.md).

The "flight test" stands in for real data: the reference vehicle flown *with* its rotor-wake
interference tables, measured with sensor noise and a recording time offset. The fidelity
example then checks the model *without* interference against it — the question of *Aerodynamic
Model Development and Fidelity Assessment for eVTOL Predicted Handling Qualities* (Politecnico di
Milano). Every file declares ``origin: synthetic`` (the snapshot file at its top, the CSV files
in their sidecars ``<file>.yaml``), so no report counts them as flight-test evidence.
Deterministic (seeded); the committed files are exactly what this script writes.

Run: ``python models/polimi-evtol/derivation/make_reference_data.py``.
"""

from pathlib import Path

import numpy as np
import yaml

from hqcert.dynamics.linearize import linearize_closed_loop
from hqcert.dynamics.simulate import simulate
from hqcert.dynamics.trim import TrimCondition, trim
from hqcert.ftm.signals import step
from hqcert.metrics.bandwidth import bandwidth
from hqcert.metrics.manoeuvres import identified_bandwidth
from hqcert.model.load import load_model

FOLDER = Path(__file__).resolve().parent.parent
OUT = FOLDER / "reference"
SEED = 20261211
SPEED_M_S = 6.0
TIME_OFFSET_S = 0.05  # the recorder starts 50 ms late
NOISE = {"q": 0.3, "theta": 0.05, "throttle": 0.2, "attitude": 0.05}  # 1-sigma, data units
STAND_IN = (
    "Synthetic stand-in for flight test, generated from the reference vehicle's own model with its"
    " rotor-wake interference tables (derivation/make_reference_data.py): {what}. Not flight data."
)


def _origin(what: str) -> dict:
    return {"origin": "synthetic", "description": STAND_IN.format(what=what)}


def main() -> None:
    rng = np.random.default_rng(SEED)
    aircraft = load_model(FOLDER)
    point = trim(aircraft, TrimCondition(speed_m_s=SPEED_M_S, interference=True))
    OUT.mkdir(exist_ok=True)
    values = {
        f"throttle_{n}": float(v + rng.normal(0.0, NOISE["throttle"]))
        for n, v in zip(point.rotor_names, point.rotor_throttle_pct, strict=True)
    }
    values["pitch_attitude"] = float(point.theta_deg + rng.normal(0.0, NOISE["attitude"]))
    values["bank_attitude"] = float(point.phi_deg + rng.normal(0.0, NOISE["attitude"]))
    values["mean_rotor_speed"] = float(
        np.mean(point.rotor_throttle_pct) + rng.normal(0.0, NOISE["throttle"])
    )
    units = {k: "%" for k in values} | {"pitch_attitude": "deg", "bank_attitude": "deg"}
    snapshot = _origin("trim at 6 m/s with seeded sensor noise") | {
        "snapshots": [{"condition": f"{SPEED_M_S:g} m/s level", "values": values, "units": units}]
    }
    header = "# stand-in flight test: the model with interference, seeded sensor noise\n"
    (OUT / "trim-6ms.yaml").write_text(header + yaml.safe_dump(snapshot, sort_keys=False))

    t = np.arange(0.0, 5.0, 0.005)
    d_lon = step(t, 20.0, start_s=1.0)
    frame = simulate(aircraft, point, t, {"d_lon": d_lon}).dataframe()
    shifted = t + TIME_OFFSET_S  # what the recorder calls time
    keep = shifted <= t[-1]
    q = np.degrees(frame["q"].to_numpy()) + rng.normal(0.0, NOISE["q"], t.size)
    theta = frame["theta_deg"].to_numpy() + rng.normal(0.0, NOISE["theta"], t.size)
    rows = np.column_stack(
        [
            t[: keep.sum()],
            np.interp(t[: keep.sum()], t - TIME_OFFSET_S, d_lon),
            np.interp(t[: keep.sum()], t - TIME_OFFSET_S, q),
            np.interp(t[: keep.sum()], t - TIME_OFFSET_S, theta),
        ]
    )
    header = "time_s,d_lon [%],q [deg/s],theta [deg]"
    np.savetxt(
        OUT / "pitch-step-6ms.csv", rows, delimiter=",", header=header, comments="", fmt="%.6f"
    )
    sidecar = _origin("a 20 % pitch stick step at 6 m/s, seeded sensor noise, 50 ms record offset")
    (OUT / "pitch-step-6ms.csv.yaml").write_text(yaml.safe_dump(sidecar, sort_keys=False))

    # pitch frequency response identified from simulated sweeps (hqcert.metrics.manoeuvres)
    linear = linearize_closed_loop(aircraft, point)
    expected = bandwidth(
        linear.siso_response("theta", "d_lon"), response_type="acah", band_rad_s=(0.1, 300.0)
    )
    ident = identified_bandwidth(aircraft, point, ("pitch",), {"pitch": expected})["pitch"]
    response = ident.identified
    frf = np.column_stack(
        [response.omega_rad_s, response.gain_db, response.phase_deg, response.coherence]
    )
    np.savetxt(
        OUT / "pitch-frequency-response-6ms.csv",
        frf,
        delimiter=",",
        comments="",
        header="omega_rad_s,gain_db,phase_deg,coherence",
        fmt="%.6f",
    )
    sidecar = _origin("the pitch frequency response identified from simulated sweeps at 6 m/s")
    (OUT / "pitch-frequency-response-6ms.csv.yaml").write_text(
        yaml.safe_dump(sidecar, sort_keys=False)
    )


if __name__ == "__main__":
    main()
