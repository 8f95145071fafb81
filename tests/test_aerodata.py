"""hqcert.aerodata: load files, run descriptions, coefficients, steady statistics, static
derivatives, interference — each against independent numbers (closed forms, hand numbers, the
known truth of the synthetic model)."""

import numpy as np
import pytest
import yaml
from scipy import stats

from aerodata_cases import GEOMETRY, NOISY, ROTOR_RAD_S, history, pitch_run, steady_run
from hqcert.aerodata.coefficients import coefficient_history
from hqcert.aerodata.interference import allocation_from_positions, interference_corrections
from hqcert.aerodata.loads import (
    LoadHistory,
    read_csv_loads,
    read_dust_integral_loads,
    read_hdf5_loads,
    read_loads,
    write_csv_loads,
    write_dust_integral_loads,
    write_hdf5_loads,
)
from hqcert.aerodata.run import RunDescription, check_run_matches, load_run_set
from hqcert.aerodata.static import static_derivatives
from hqcert.aerodata.steady import detect_harmonics, detect_spikes, steady_loads, steady_statistic
from hqcert.aerodata.synthetic import (
    Disturbances,
    SyntheticAero,
    ar1_noise,
    constant_loads_aero,
    synthetic_loads,
)
from hqcert.aerodata.tables import write_coefficient_table
from hqcert.errors import AnalysisError, InputError
from hqcert.model.load import load_model

AERO = SyntheticAero()


# ----------------------------------------------------------------------------- load files
def test_dust_integral_loads_round_trip_keeps_the_moving_frame(tmp_path):
    run = pitch_run()
    original = history(run, 0)
    path = write_dust_integral_loads(tmp_path / "loads.dat", original)
    lines = path.read_text().splitlines()
    assert all(line.startswith(" #") for line in lines[:4])
    assert "Components  : wing" in lines[2]
    row = [float(v) for v in lines[10].split()]
    assert len(row) == 19
    # the 3×3 matrix is written column-major (Fortran): R11 R21 R31 R12 …
    np.testing.assert_array_equal(row[7:16], original.frame_rotation[6].T.ravel())
    back = read_dust_integral_loads(path)
    for name in ("t_s", "force_n", "moment_nm", "frame_rotation", "frame_offset_m"):
        np.testing.assert_array_equal(getattr(back, name), getattr(original, name))
    assert back.components == ("wing",) and back.reference_frame == "body"
    # the frame pitches with the geometry: R13 = sin(α(t)) for x-aft, z-up axes
    np.testing.assert_allclose(
        back.frame_rotation[:, 0, 2], np.sin(run.alpha_rad(back.t_s)), atol=1e-14
    )
    assert not back.frame_is_constant


def test_dust_old_seven_column_format_and_fortran_exponents(tmp_path):
    text = (
        " # comments ... n.components: 2\n # comments ... ref.sys     : 0\n"
        "wing , tail\n #  t  Fx  Fy  Fz  Mx  My  Mz\n"
        "  0.0 1.0 0.0 2.0 0.0 0.5 0.0\n  0.1 1.5-100 0.0 2.5 0.0 0.25 0.0\n"
    )
    (tmp_path / "old.dat").write_text(text)
    h = read_dust_integral_loads(tmp_path / "old.dat")
    assert h.components == ("wing", "tail")
    assert h.force_n[1, 0] == pytest.approx(1.5e-100, rel=1e-12)
    np.testing.assert_array_equal(h.frame_rotation[1], np.eye(3))
    assert "identity frame" in h.notes[0]


def test_csv_and_hdf5_round_trip(tmp_path):
    pytest.importorskip("h5py")
    original = history(pitch_run(), 1)
    for path, write, read in (
        (tmp_path / "loads.csv", write_csv_loads, read_csv_loads),
        (tmp_path / "loads.h5", write_hdf5_loads, read_hdf5_loads),
    ):
        write(path, original)
        back = read(path)
        assert back.source == str(path)
        for name in ("t_s", "force_n", "moment_nm", "frame_rotation", "frame_offset_m"):
            np.testing.assert_array_equal(getattr(back, name), getattr(original, name))
        assert read_loads(path).n_samples == original.n_samples


def _dust_text(rows, header=True):
    head = " # Integral loads: N.components: 1\n #  t , Fx , Fy , Fz , Mx , My , Mz\n"
    return (head if header else "") + "\n".join(rows) + "\n"


@pytest.mark.parametrize(
    ("body", "message"),
    [
        (_dust_text(["0 1 2 3 4 5 6", "0.2 1 2 3 4 5 6", "0.1 1 2 3 4 5 6"]), "not strictly"),
        (_dust_text(["0 1 2 3 4 5 6", "0.1 1 nan 3 4 5 6"]), "NaN or infinite value at line 4"),
        (_dust_text(["0 1 2 3 4 5 6", "0.1 1 2 3 4 5"]), "line 4 has 6 columns"),
        (_dust_text(["0 1 2 3 4", "0.1 1 2 3 4"]), "expected 19 columns"),
        (_dust_text(["0 1 2 3 4 5 6", "0.1 1 x 3 4 5 6"]), "non-numeric value at line 4"),
        (_dust_text([]), "no data rows"),
        (" # Fx_average , Fy_average\n 1 2 3 4 5 6\n", "time-averaged"),
    ],
)
def test_malformed_dust_files_raise_input_error(tmp_path, body, message):
    path = tmp_path / "bad.dat"
    path.write_text(body)
    with pytest.raises(InputError, match=message) as info:
        read_dust_integral_loads(path)
    assert info.value.file == str(path)


def test_malformed_csv_and_hdf5_and_missing_files(tmp_path):
    (tmp_path / "a.csv").write_text("time_s,fx_n,fy_n\n0,1,2\n")
    with pytest.raises(InputError, match="missing columns"):
        read_csv_loads(tmp_path / "a.csv")
    header = "time_s,fx_n,fy_n,fz_n,mx_nm,my_nm,mz_nm,r11\n"
    (tmp_path / "b.csv").write_text(header + "0,1,2,3,4,5,6,1\n0.1,1,2,3,4,5,6,1\n")
    with pytest.raises(InputError, match="incomplete frame columns"):
        read_csv_loads(tmp_path / "b.csv")
    (tmp_path / "c.csv").write_text(header[:-5] + "\n0,1,2,3,4,5,6\n0.1,1,2,three,4,5,6\n")
    with pytest.raises(InputError, match="data line 3") as info:
        read_csv_loads(tmp_path / "c.csv")
    assert info.value.field == "fz_n"
    h5py = pytest.importorskip("h5py")
    with h5py.File(tmp_path / "d.h5", "w") as f:
        f["time_s"] = np.arange(3.0)
    with pytest.raises(InputError, match="missing datasets"):
        read_hdf5_loads(tmp_path / "d.h5")
    with pytest.raises(InputError, match="not found"):
        read_loads(tmp_path / "nothing.dat")


def test_load_history_refuses_bad_arrays():
    t = np.arange(5.0)
    with pytest.raises(InputError, match="not a rotation"):
        LoadHistory(t, np.zeros((5, 3)), np.zeros((5, 3)), frame_rotation=2 * np.eye(3))
    with pytest.raises(InputError, match="shape"):
        LoadHistory(t, np.zeros((4, 3)), np.zeros((5, 3)))


# ----------------------------------------------------------------------------- run descriptions
def test_run_set_merges_defaults_and_names_bad_fields(tmp_path):
    spec = {
        "defaults": {**GEOMETRY, "moment_ref_m": list(GEOMETRY["moment_ref_m"])},
        "runs": [
            {"file": "a.dat", "motion": {"kind": "steady", "alpha_deg": 4}},
            {
                "file": "sub/b.dat",
                "speed_m_s": 8.0,
                "motion": {"kind": "pitch", "alpha0_deg": 2, "amplitude_deg": 1, "frequency_hz": 2},
            },
        ],
    }
    (tmp_path / "run.yaml").write_text(yaml.safe_dump(spec))
    runs = load_run_set(tmp_path / "run.yaml")
    a, b = runs[(tmp_path / "a.dat").resolve()], runs[(tmp_path / "sub" / "b.dat").resolve()]
    assert a.alpha0_deg == 4 and a.speed_m_s == 6.0 and b.speed_m_s == 8.0
    # k = ω c / (2U) by hand
    assert b.reduced_frequency == pytest.approx(2 * np.pi * 2 * 0.26 / 16)
    spec["runs"][1]["motion"]["amplitude_deg"] = -1
    (tmp_path / "run.yaml").write_text(yaml.safe_dump(spec))
    with pytest.raises(InputError) as info:
        load_run_set(tmp_path / "run.yaml")
    assert info.value.field == "runs.1.motion.pitch.amplitude_deg"
    spec["runs"][1] = {"motion": {"kind": "steady"}}
    (tmp_path / "run.yaml").write_text(yaml.safe_dump(spec))
    with pytest.raises(InputError, match="needs 'file'"):
        load_run_set(tmp_path / "run.yaml")
    (tmp_path / "run.yaml").write_text("speed_m_s: 6\nchord: 0.2\n")
    with pytest.raises(InputError):
        load_run_set(tmp_path / "run.yaml")


def test_run_description_that_does_not_match_the_file():
    run = pitch_run(amplitude_deg=2.0)
    h = history(run, 0, duration_s=3.0)
    check_run_matches(h, run)
    with pytest.raises(InputError, match="pitches by 2 deg amplitude"):
        check_run_matches(h, pitch_run(amplitude_deg=3.0))
    with pytest.raises(InputError, match="says steady"):
        check_run_matches(h, steady_run())
    with pytest.raises(InputError, match=r"holds 1\.50 oscillation periods"):
        check_run_matches(h, pitch_run(frequency_hz=0.5), min_periods=2.0)
    with pytest.raises(InputError, match="beyond the record"):
        check_run_matches(h, steady_run(analysis_start_s=10.0))


# ----------------------------------------------------------------------------- coefficients
def test_coefficients_by_hand():
    # 10 N of lift applied at the moment reference point, written about the frame origin
    run = steady_run(alpha_deg=0.0)
    d = np.array(run.moment_ref_m)
    force = np.tile([0.0, 0.0, 10.0], (3, 1))
    h = LoadHistory(np.arange(3.0), force, np.cross(d, force))
    c = coefficient_history(h, run)
    qs = 0.5 * 1.225 * 36 * 0.78
    np.testing.assert_allclose(c["cl"], 10.0 / qs)
    np.testing.assert_allclose(c["cm"], 0.0, atol=1e-15)
    # the same force in flight-mechanics axes (x forward, z down) and in a tilted freestream
    h_frd = LoadHistory(np.arange(3.0), -force, np.cross(d * [-1, 1, -1], -force))
    run_frd = run.model_copy(
        update={"axes": "x_forward_z_down", "moment_ref_m": tuple(d * [-1, 1, -1])}
    )
    np.testing.assert_allclose(coefficient_history(h_frd, run_frd)["cl"], 10.0 / qs)
    tilted = steady_run(alpha_deg=30.0, wind_axes="tilted_freestream")
    c = coefficient_history(h, tilted)
    np.testing.assert_allclose(c["lift_n"], 10.0 * np.cos(np.radians(30)))
    np.testing.assert_allclose(c["drag_n"], 10.0 * np.sin(np.radians(30)))


def test_moving_frame_and_base_frame_give_the_same_coefficients():
    run = pitch_run()
    moving = coefficient_history(history(run, 3, moving_frame=True), run)
    fixed = coefficient_history(history(run, 3, moving_frame=False), run)
    for name in ("cl", "cd", "cm"):
        np.testing.assert_allclose(moving[name], fixed[name], atol=1e-12)


# ----------------------------------------------------------------------------- steady
def _ar1_variance_of_mean(sigma, rho, n):
    """Exact variance of the mean of n samples of a stationary AR(1) series."""
    return sigma**2 / n * ((1 + rho) / (1 - rho) - 2 * rho * (1 - rho**n) / (n * (1 - rho) ** 2))


def test_standard_error_of_ar1_noise_matches_the_closed_form():
    sigma, rho, n, mu = 1.0, 0.9, 5000, 3.0
    exact = np.sqrt(_ar1_variance_of_mean(sigma, rho, n))
    t = 1e-3 * np.arange(n)
    errors, covered, iid = [], 0, []
    for seed in range(100):
        x = mu + ar1_noise(n, sigma, rho, np.random.default_rng(seed))
        s = steady_statistic(t, x)
        errors.append(s.std_error)
        iid.append(s.std_error_iid)
        covered += s.ci_low <= mu <= s.ci_high
    assert np.mean(errors) == pytest.approx(exact, rel=0.1)
    assert 0.88 <= covered / 100 <= 0.995
    # ignoring the autocorrelation would understate the error by √τ = √19
    assert np.mean(errors) / np.mean(iid) == pytest.approx(np.sqrt((1 + rho) / (1 - rho)), rel=0.2)


def test_confidence_interval_shrinks_with_more_data_and_less_noise():
    rng = np.random.default_rng(7)
    t = 1e-3 * np.arange(32000)
    x = ar1_noise(t.size, 1.0, 0.8, rng)
    short = steady_statistic(t[:4000], x[:4000])
    long = steady_statistic(t, x)
    quiet = steady_statistic(t[:4000], 0.1 * x[:4000])
    width = short.ci_high - short.ci_low
    assert (long.ci_high - long.ci_low) / width == pytest.approx(np.sqrt(4000 / 32000), rel=0.35)
    assert (quiet.ci_high - quiet.ci_low) / width == pytest.approx(0.1, rel=1e-6)


def test_spikes_are_detected_and_excluded():
    n = 4000
    t = 1e-3 * np.arange(n)
    clean = 2.0 + ar1_noise(n, 0.1, 0.5, np.random.default_rng(2))
    spiky = clean.copy()
    where = [800, 1500, 1501, 3100]
    spiky[where] += 20.0  # 200 standard deviations
    mask = detect_spikes(spiky)
    assert mask[where].all() and mask.sum() <= 3 * len(where) + 4
    assert not detect_spikes(clean).any()
    s, reference = steady_statistic(t, spiky), steady_statistic(t, clean)
    assert abs(s.mean - reference.mean) < 0.1 * reference.std_error
    assert abs(spiky.mean() - reference.mean) > 3 * reference.std_error  # spikes would matter


def test_harmonics_are_found_and_labelled_per_revolution():
    t = 1e-3 * np.arange(3000)
    f_rev = ROTOR_RAD_S / (2 * np.pi)
    x = (
        0.3 * np.sin(2 * np.pi * 3 * f_rev * t + 0.4)
        + 0.1 * np.cos(2 * np.pi * 6 * f_rev * t)
        + ar1_noise(t.size, 0.02, 0.3, np.random.default_rng(0))
    )
    found = detect_harmonics(t, x, rotor_speed_rad_s=ROTOR_RAD_S)
    assert [h.label for h in found] == ["3/rev", "6/rev"]
    assert [h.amplitude for h in found] == pytest.approx([0.3, 0.1], rel=0.03)
    assert found[0].frequency_hz == pytest.approx(3 * f_rev, rel=1e-3)
    assert detect_harmonics(t, ar1_noise(t.size, 0.02, 0.3, np.random.default_rng(1))) == ()


def test_steady_loads_recover_the_known_coefficients():
    """Transient, rotor harmonics, correlated noise and spikes: the 95 % intervals of 30
    independent runs cover the truth about 95 % of the time."""
    run = steady_run(alpha_deg=4.0)
    d = Disturbances(**{**NOISY.__dict__, "transient_fraction": 0.4, "transient_time_s": 0.1})
    truth = AERO.static(4.0)
    covered = {name: 0 for name in ("cl", "cd", "cm")}
    z = {name: [] for name in covered}
    for seed in range(30):
        loads = steady_loads(history(run, 300 + seed, duration_s=2.0, disturbances=d), run)
        for name in covered:
            s = loads[name]
            covered[name] += s.ci_low <= truth[name] <= s.ci_high
            z[name].append((s.mean - truth[name]) / s.std_error)
    for name in covered:
        assert covered[name] >= 25, (name, covered[name])  # P(≤ 24 of 30 | 95 %) < 1 %
        assert abs(np.mean(z[name])) < 0.5  # no bias from the transient
    # one run in detail
    loads = steady_loads(history(run, 0, disturbances=d), run)
    assert loads.converged, loads.reason
    # the start transient (0.4 · e^(−t/0.1 s)) is cut off: below 0.5 % at the window start
    assert 0.4 * np.exp(-loads.window_start_s / 0.1) < 0.005
    assert 3 <= loads.n_spikes <= 3 * 5
    assert [h.label for h in loads["lift_n"].harmonics] == ["3/rev", "6/rev"]
    assert loads["lift_n"].harmonics[0].amplitude == pytest.approx(0.3, rel=0.05)


def test_unconverged_and_too_short_runs():
    run = steady_run()
    drifting = Disturbances(**{**NOISY.__dict__, "drift_n_per_s": 0.5})
    loads = steady_loads(history(run, 0, disturbances=drifting), run)
    assert not loads.converged and ("drifts" in loads.reason or "transient" in loads.reason)
    with pytest.raises(InputError, match="too short"):
        steady_loads(history(run, 0, duration_s=0.15), run)


# ----------------------------------------------------------------------------- static
@pytest.fixture(scope="module")
def alpha_sweep():
    points = []
    for i, alpha in enumerate(range(-10, 17, 2)):
        run = steady_run(alpha_deg=alpha, component="wing")
        d = NOISY if alpha != 6 else Disturbances(**{**NOISY.__dict__, "drift_n_per_s": 0.8})
        points.append(steady_loads(history(run, 100 + i, disturbances=d), run))
    return points


def test_static_derivatives_recover_the_truth_linear_range_and_stall(alpha_sweep):
    confidence = 1 - 0.05 / 4  # four intervals checked at once
    result = static_derivatives(alpha_sweep, confidence=confidence)
    slopes = AERO.static_slopes(0.0)
    for name in ("cl", "cd", "cm"):
        d = result.derivatives[f"{name}_alpha_per_rad"]
        assert d.covers(slopes[name]), (name, d.value_per_rad, slopes[name])
        assert d.at_deg == 0.0
    assert result.zero_lift_deg - 3 * result.zero_lift_std_deg < -6.0
    assert -6.0 < result.zero_lift_deg + 3 * result.zero_lift_std_deg
    assert result.linear_range_deg == (-10.0, 10.0)
    assert result.stall.detected and result.stall.angle_deg == 10.0
    assert result.stall.coefficient_max == pytest.approx(float(AERO.static(10.0)["cl"]), abs=2e-3)
    assert not result.stall_negative.detected
    assert [a for _, a, _ in result.excluded] == [6.0]
    # beyond the stall the local slope is the post-stall slope (neighbours 12 and 16 deg)
    local = {s.at_deg: s for s in result.local_slopes["cl"]}
    assert local[14.0].covers(AERO.cl_alpha_post_stall_per_rad)
    # the confidence band of the fit brackets the fitted curve
    band = result.fit_band["cl"]
    assert all(
        lo < v < hi
        for lo, v, hi in zip(band["ci_low"], band["value"], band["ci_high"], strict=True)
    )


def test_static_beta_sweep_gives_the_lateral_derivatives():
    points = []
    for i, beta in enumerate((-6, -3, 0, 3, 6)):
        run = steady_run(alpha_deg=2.0, beta_deg=beta)
        points.append(steady_loads(history(run, 200 + i), run))
    result = static_derivatives(points, confidence=1 - 0.05 / 3)
    assert result.variable == "beta"
    for name in ("cy", "croll", "cn"):
        d = result.derivatives[f"{name}_beta_per_rad"]
        assert d.covers(getattr(AERO, f"{name}_beta_per_rad")), (name, d.value_per_rad)


def test_static_needs_three_usable_points(alpha_sweep):
    with pytest.raises(AnalysisError, match="at least 3 usable"):
        static_derivatives(alpha_sweep[:2])


def test_coefficient_table_is_read_by_the_model_loader(alpha_sweep, model_copy):
    result = static_derivatives(alpha_sweep)
    write_coefficient_table(model_copy / "tables" / "wing_fuselage.csv", result)
    text = (model_copy / "tables" / "wing_fuselage.csv").read_text().splitlines()
    assert text[1] == "alpha_deg,cl,cd,cm,cl_std,cd_std,cm_std"
    aircraft = load_model(model_copy)
    table = aircraft.surface_tables["wing_fuselage"]
    np.testing.assert_allclose(table["cl"], result.table["cl"], rtol=1e-9)
    np.testing.assert_allclose(table["cl_std"], result.table_std["cl"], rtol=1e-9)


# ----------------------------------------------------------------------------- interference
ROTORS = ("R1L", "R1R", "R2L", "R2R", "R3L", "R3R", "R4L", "R4R")
MIXER = np.array([[0.125, 0.925926 * s] for s in (1, 1, -1, -1, 1, 1, -1, -1)])


def _steady(component, configuration, lift, moment, seed, noise=1e-4):
    run = RunDescription(
        **{**GEOMETRY, "moment_ref_m": (0.0, 0.0, 0.0)},
        component=component,
        configuration=configuration,
    )
    d = Disturbances(noise_force_n=noise, noise_moment_nm=noise)
    h = synthetic_loads(
        constant_loads_aero(run, lift_n=lift, pitch_nm=moment),
        run,
        duration_s=0.5,
        dt_s=1e-3,
        rng=np.random.default_rng(seed),
        disturbances=d,
    )
    return steady_loads(h, run)


def _interference_runs(tail_moment=1.0, wing_loss=2.5):
    tail = (
        _steady("tail", "with_rotors", 0.38 - 0.93, -0.43 + tail_moment, 1),
        _steady("tail", "without_rotors", 0.38, -0.43, 2),
    )
    wing = (
        _steady("wing", "with_rotors", 20.0 - wing_loss, 0.5, 3),
        _steady("wing", "without_rotors", 20.0, 0.5, 4),
    )
    rotors = {
        name: (
            _steady(name, "with_rotors", 8.4 + (0.05 if name[1] in "13" else -0.2), 0, 10 + i),
            _steady(name, "without_rotors", 8.4, 0.0, 30 + i),
        )
        for i, name in enumerate(ROTORS)
    }
    return tail, wing, rotors


def test_throttle_corrections_against_hand_numbers():
    tail, wing, rotors = _interference_runs()
    result = interference_corrections(
        rotor_names=ROTORS,
        thrust_per_pct_n=0.22,
        tail=tail,
        wing=wing,
        rotors=rotors,
        allocation=MIXER,
    )
    # by hand: ΔT_req = −ΔT_rotor − 0.125 (ΔL_wing + ΔL_tail) ∓ 0.925926 ΔM_tail, / 0.22 N/%
    collective = -0.125 * (-2.5 - 0.93)
    front = (-0.05 + collective - 0.925926 * 1.0) / 0.22
    rear = (0.2 + collective + 0.925926 * 1.0) / 0.22
    by_rotor = {c.rotor: c for c in result.corrections}
    for name in ROTORS:
        expected = front if name[1] in "13" else rear
        assert by_rotor[name].throttle_correction_pct == pytest.approx(expected, abs=0.01)
    assert by_rotor["R1L"].verdict == "within" and by_rotor["R2L"].verdict == "outside"
    assert not result.passed and result.verdict.startswith("FAIL")
    assert result.tail_delta_moment_nm.value == pytest.approx(1.0, abs=1e-3)
    small = interference_corrections(
        rotor_names=ROTORS,
        thrust_per_pct_n=0.22,
        tail=_interference_runs(tail_moment=0.2)[0],
        wing=wing,
        rotors=rotors,
        allocation=MIXER,
    )
    assert small.passed and small.verdict.startswith("PASS")


def test_minimum_norm_allocation_balances_lift_pitch_and_roll():
    x = np.array([0.6, 0.6, 0.33, 0.33, -0.33, -0.33, -0.6, -0.6])
    y = np.array([-0.18, 0.18, -0.18, 0.18, -0.14, 0.14, -0.14, 0.14])
    a = allocation_from_positions(x, y)
    np.testing.assert_allclose([a[:, 0].sum(), x @ a[:, 0], y @ a[:, 0]], [1, 0, 0], atol=1e-12)
    np.testing.assert_allclose([a[:, 1].sum(), x @ a[:, 1], y @ a[:, 1]], [0, 1, 0], atol=1e-12)


def test_interference_input_errors():
    tail, _, rotors = _interference_runs()
    with pytest.raises(InputError, match="unknown rotors"):
        interference_corrections(
            rotor_names=ROTORS[:4], thrust_per_pct_n=0.22, rotors=rotors, allocation=MIXER[:4]
        )
    with pytest.raises(InputError, match="positive"):
        interference_corrections(
            rotor_names=ROTORS, thrust_per_pct_n=0.0, tail=tail, allocation=MIXER
        )
    other = steady_loads(history(steady_run(alpha_deg=4.0), 0), steady_run(alpha_deg=4.0))
    with pytest.raises(InputError, match="different conditions"):
        interference_corrections(
            rotor_names=ROTORS, thrust_per_pct_n=0.22, tail=(tail[0], other), allocation=MIXER
        )
    with pytest.raises(AnalysisError):
        interference_corrections(rotor_names=ROTORS, thrust_per_pct_n=0.22, allocation=MIXER)


def test_student_t_interval_of_a_difference_uses_welch_dof():
    tail, _, _ = _interference_runs()
    offset = interference_corrections(
        rotor_names=ROTORS, thrust_per_pct_n=0.22, tail=tail, allocation=MIXER
    ).tail_delta_lift_n
    v1, v0 = (np.var(r["lift_n"].batch_means, ddof=1) / len(r["lift_n"].batch_means) for r in tail)
    d1, d0 = (len(r["lift_n"].batch_means) - 1 for r in tail)
    dof = (v1 + v0) ** 2 / (v1**2 / d1 + v0**2 / d0)
    assert offset.dof == pytest.approx(dof)
    half = stats.t.ppf(0.975, dof) * np.sqrt(v1 + v0)
    assert offset.ci_high - offset.value == pytest.approx(half)


def test_exactly_constant_loads_are_converged_and_give_the_exact_derivatives():
    # no noise, no harmonics: every channel is constant over each run (a clean synthetic case)
    from hqcert.aerodata.steady import integrated_correlation_time

    assert integrated_correlation_time(np.full(500, 0.84096923514)) == 1.0
    points = []
    for i, alpha in enumerate((-4, 0, 4, 8)):
        run = steady_run(alpha_deg=alpha, component="wing")
        h = history(run, i, duration_s=2.0, disturbances=Disturbances())
        points.append(steady_loads(h, run))
    assert all(p.converged for p in points)
    result = static_derivatives(points)
    truth = SyntheticAero()
    assert result.derivatives["cl_alpha_per_rad"].value_per_rad == pytest.approx(
        truth.cl_alpha_per_rad, rel=1e-9
    )
    assert result.derivatives["cm_alpha_per_rad"].value_per_rad == pytest.approx(
        truth.cm_alpha_per_rad, rel=1e-9
    )
