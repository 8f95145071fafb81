"""Regenerate the estimated tables of the reference vehicle (see ../README.md for every choice).

Run from anywhere: ``python models/polimi-evtol/derivation/make_tables.py``. The output is
deterministic; the committed CSV files are exactly what this script writes.
"""

from pathlib import Path

import numpy as np
from scipy.optimize import brentq

TABLES = Path(__file__).resolve().parent.parent / "tables"

# Lift propeller (paper Table 1): D = 0.178 m, 3 blades, chord 0.0124 m at 80 % R.
RADIUS_M = 0.089
SOLIDITY = 3 * 0.0124 / (np.pi * RADIUS_M)
LIFT_SLOPE_PER_RAD = 5.7  # section lift slope, low-Reynolds estimate
CD0 = 0.03  # section profile drag, low-Reynolds estimate
INDUCED_POWER_FACTOR = 1.15
RHO_KG_M3 = 1.225
# Calibration point (paper): 8.4 N at 1500 rad/s, 6 m/s edgewise, 0 deg inflow; H = 0.18 N.
MU_MAX = 0.80  # edgewise advance ratio of the rotors at omega_min near 20 m/s
CAL_OMEGA_RAD_S, CAL_SPEED_M_S, CAL_THRUST_N, CAL_HFORCE_N = 1500.0, 6.0, 8.4, 0.18


def thrust_coefficient(theta_rad: float, mu: float, lambda_c: float) -> float:
    """Uniform-inflow blade-element/momentum CT of an untwisted-equivalent blade."""

    def residual(ct):
        lam_i = brentq(lambda li: li - ct / (2.0 * np.hypot(mu, lambda_c + li)), 1e-6, 1.0)
        lam = lambda_c + lam_i
        return ct - 0.5 * SOLIDITY * LIFT_SLOPE_PER_RAD * (
            theta_rad * (1 / 3 + mu**2 / 2) - lam / 2
        )

    return brentq(residual, 1e-5, 0.1)


def induced_inflow(ct: float, mu: float, lambda_c: float) -> float:
    return brentq(lambda li: li - ct / (2.0 * np.hypot(mu, lambda_c + li)), 1e-6, 1.0)


def lift_rotor_table() -> None:
    tip_speed = CAL_OMEGA_RAD_S * RADIUS_M
    scale = RHO_KG_M3 * np.pi * RADIUS_M**2 * tip_speed**2
    mu_cal = CAL_SPEED_M_S / tip_speed
    theta = brentq(lambda th: thrust_coefficient(th, mu_cal, 0.0) - CAL_THRUST_N / scale, 0.01, 0.8)
    ch_per_mu = CAL_HFORCE_N / scale / mu_cal
    rows = []
    for mu in np.round(np.linspace(0.0, MU_MAX, 41), 4):
        for lambda_c in np.round(np.linspace(-0.04, 0.08, 13), 4):
            ct = thrust_coefficient(theta, mu, lambda_c)
            lam_i = induced_inflow(ct, mu, lambda_c)
            cp = (INDUCED_POWER_FACTOR * lam_i + lambda_c) * ct + SOLIDITY * CD0 / 8 * (
                1 + 4.65 * mu**2
            )
            rows.append((mu, lambda_c, ct, cp, ch_per_mu * mu))
    write(
        TABLES / "lift_propeller.csv",
        "mu,lambda_c,ct,cq,ch",
        rows,
        f"# BEMT estimate: sigma={SOLIDITY:.4f} a={LIFT_SLOPE_PER_RAD} cd0={CD0} "
        f"theta_eq={np.degrees(theta):.3f} deg; ch={ch_per_mu:.5f}*mu",
    )


def pusher_table() -> None:
    # Estimated 9x6 in two-bladed pusher: linear CT(J), CP(J) fits typical of small props.
    rows = [
        (j, 0.105 * (1 - j / 0.72), 0.048 * (1 - 0.6 * (j / 0.72) ** 2))
        for j in np.round(np.linspace(0.0, 1.0, 11), 3)
    ]
    write(
        TABLES / "pusher_propeller.csv",
        "advance_ratio,ct,cp",
        rows,
        "# estimate: 9x6 in two-bladed pusher, CT = 0.105 (1 - J/0.72), "
        "CP = 0.048 (1 - 0.6 (J/0.72)^2)",
    )


def flat_plate(alpha_deg: float, cd90: float = 1.2) -> tuple[float, float]:
    """Post-stall flat-plate lift and drag: normal force cd90 sin(alpha)."""
    a = np.radians(alpha_deg)
    normal = cd90 * np.sin(a)
    return normal * np.cos(a), normal * np.sin(a)


def blend(alpha_deg: float, inner: tuple, start_deg: float, end_deg: float) -> tuple:
    """Attached-flow values up to start_deg, flat plate from end_deg, linear blend between."""
    weight = np.clip((abs(alpha_deg) - start_deg) / (end_deg - start_deg), 0.0, 1.0)
    cl_fp, cd_fp = flat_plate(alpha_deg)
    return (1 - weight) * inner[0] + weight * cl_fp, (1 - weight) * inner[1] + weight * cd_fp


ALPHAS_DEG = np.concatenate(
    [np.arange(-90.0, -20.0, 10.0), np.arange(-20.0, 26.0, 2.0), np.arange(30.0, 91.0, 10.0)]
)


def wing_fuselage_table() -> None:
    # Body-axis alpha; zero-lift at -6 deg (paper); slope 0.084/deg (AR 11.5, finite-wing
    # estimate); early stall at Re 80,000: CL peaks near 8 deg and falls after; flat plate
    # (normal-force coefficient 1.2) beyond 30 deg so that hover and steep descent are covered.
    rows = []
    for a in ALPHAS_DEG:
        if a > 8.0:
            cl = 1.18 - 0.04 * (a - 8.0)
        elif a < -14.0:
            cl = -0.672 + 0.02 * (-14.0 - a)  # negative stall
        else:
            cl = 0.084 * (a + 6.0)
        cd = 0.035 + 0.055 * cl**2 + (0.02 * (a - 8.0) if a > 8.0 else 0.0)
        cl, cd = blend(a, (cl, cd), 20.0, 30.0)
        cm = -0.07 - 0.004 * np.clip(a, -20.0, 20.0)  # about the 25 % chord (estimate)
        rows.append((a, cl, cd, cm))
    write(
        TABLES / "wing_fuselage.csv",
        "alpha_deg,cl,cd,cm",
        rows,
        "# estimate: CL = 0.084 (alpha + 6), stall near 8 deg, flat plate beyond 30 deg; "
        "CD = 0.035 + 0.055 CL^2; Cm = -0.07 - 0.004 alpha",
    )


def tail_table() -> None:
    # NACA 0008 H-stabiliser; slope 0.0726/deg matches the paper's isolated tail (0.9 N at 6 deg,
    # 6 m/s, S = 0.0937 m^2); thin section at Re 43,000 stalls near +-10 deg; flat plate beyond.
    rows = []
    for a in ALPHAS_DEG:
        cl = 0.0726 * a if abs(a) <= 10 else np.sign(a) * (0.726 - 0.03 * (abs(a) - 10))
        cl, cd = blend(a, (cl, 0.02 + 0.08 * cl**2), 20.0, 30.0)
        rows.append((a, cl, cd, 0.0))
    write(
        TABLES / "horizontal_tail.csv",
        "alpha_deg,cl,cd,cm",
        rows,
        "# estimate: CL = 0.0726 alpha (paper isolated-tail point), stall near +-10 deg, "
        "flat plate beyond 30 deg",
    )


def interference_tables() -> None:
    alphas = [-6.0, -4.0, -2.0, 0.0, 2.0, 4.0, 6.0, 8.0]
    speeds = [0.0, 6.0, 12.0]
    # Paper (6 m/s): tail lift offset negative with nose-up moment up to ~1 N m, re-trimmed by
    # +-0.93 N per propeller; here -0.93 N at the 1.08 m arm. Held at 12 m/s, zero at 0 m/s.
    tail = [(a, v, -0.93 if v > 0 else 0.0, 1.0 if v > 0 else 0.0) for a in alphas for v in speeds]
    write(
        TABLES / "interference_tail.csv",
        "alpha_deg,airspeed_m_s,delta_lift_n,delta_moment_nm",
        tail,
        "# paper: tail offset ~+1 N m nose-up at 6 m/s; 0 m/s row assumed zero",
    )
    wing_loss = {-6: 0.3, -4: 0.2, -2: -1.0, 0: -2.25, 2: -2.5, 4: -2.75, 6: -3.0, 8: -3.0}
    wing = [(a, v, wing_loss[int(a)] if v > 0 else 0.0) for a in alphas for v in speeds]
    write(
        TABLES / "interference_wing.csv",
        "alpha_deg,airspeed_m_s,delta_lift_n",
        wing,
        "# paper: wing/fuselage lift loss 2.25-3 N at positive alpha, small gain at negative",
    )
    names = [f"R{row}{side}" for row in (1, 2, 3, 4) for side in ("L", "R")]
    header = "alpha_deg,airspeed_m_s," + ",".join(f"delta_thrust_{n}_n" for n in names)
    rows = []
    for a in alphas:
        for v in speeds:
            front, rear = (0.05, -0.2) if v > 0 else (0.0, 0.0)
            rows.append((a, v, *[front if n[1] in "13" else rear for n in names]))
    write(
        TABLES / "interference_rotors.csv",
        header,
        rows,
        "# paper: rear rotor of each pair -0.2 N, front +0.05 N (within +-0.2 N)",
    )


def write(path: Path, header: str, rows, comment: str) -> None:
    def cell(v):
        if isinstance(v, str):
            return v
        return f"{0.0 if abs(v) < 1e-12 else v:.6g}"

    lines = [comment, header] + [",".join(cell(v) for v in row) for row in rows]
    path.write_text("\n".join(lines) + "\n")


ROTORS = [  # name, x [m], y [m], spin (+1 clockwise seen from above), as in aircraft.yaml
    ("R1L", 0.60, -0.1815, 1),
    ("R1R", 0.60, 0.1815, -1),
    ("R2L", 0.33, -0.1815, -1),
    ("R2R", 0.33, 0.1815, 1),
    ("R3L", -0.33, -0.1415, 1),
    ("R3R", -0.33, 0.1415, -1),
    ("R4L", -0.60, -0.1415, -1),
    ("R4R", -0.60, 0.1415, 1),
]


def mixer_table() -> None:
    """Thrust allocation [N per unit command] of [thrust N, roll N m, pitch N m, yaw N m].

    Thrust, roll and yaw: minimum-norm (pseudo-inverse) allocation. Pitch: differential thrust
    inside each fore/aft pair (rows 1/2 and 3/4: +k on rows 1 and 3, -k on rows 2 and 4), the
    allocation of the PoliMi-eVTOL study's re-trim (+-0.93 N per propeller for 1 N m). It leaves the
    front and rear pairs' total thrust unchanged.
    """
    table = np.loadtxt(TABLES / "lift_propeller.csv", delimiter=",", skiprows=2)
    hover = table[(table[:, 0] == 0.0) & (table[:, 1] == 0.0)][0]
    kappa = RADIUS_M * hover[3] / hover[2]
    x = np.array([r[1] for r in ROTORS])
    y = np.array([r[2] for r in ROTORS])
    spin = np.array([r[3] for r in ROTORS], dtype=float)
    effectiveness = np.vstack([np.ones(8), -y, x, -spin * kappa])
    allocation = np.linalg.pinv(effectiveness)
    pattern = np.array([1.0 if name[1] in "13" else -1.0 for name, *_ in ROTORS])
    allocation[:, 2] = pattern / (x @ pattern)
    assert np.allclose(effectiveness @ allocation, np.eye(4))
    rows = [(name, *allocation[i]) for i, (name, *_) in enumerate(ROTORS)]
    write(
        TABLES / "mixer.csv",
        "rotor,thrust_n,roll_nm,pitch_nm,yaw_nm",
        rows,
        f"# thrust change per unit command; pitch inside fore/aft pairs; kappa={kappa:.5f} m",
    )


if __name__ == "__main__":
    TABLES.mkdir(exist_ok=True)
    lift_rotor_table()
    pusher_table()
    wing_fuselage_table()
    tail_table()
    interference_tables()
    mixer_table()
