"""Reference (flight-test) data: import, unit conversion, bad data, alignment with the model."""

from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd
import pytest
import scipy.io
import yaml

from hqcert.errors import InputError
from hqcert.fidelity.alignment import Alignment, align
from hqcert.fidelity.reference_data import (
    UNITS,
    ReferenceData,
    ReferenceOrigin,
    load_reference,
    load_snapshots,
    reference_origin,
)

DT_S = 0.01
KT_M_S = 1852.0 / 3600.0
FT_M = 0.3048


def write_csv(path, header, rows):
    """Write a CSV file with a header row and rows of values (or raw strings)."""
    lines = [",".join(header), *(",".join(str(v) for v in row) for row in rows)]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def write_yaml(path, data):
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    return path


def pulse(t_s, centre_s):
    """A smooth pulse with its peak at ``centre_s``."""
    return np.exp(-(((t_s - centre_s) / 0.5) ** 2))


@pytest.fixture()
def header_csv(tmp_path):
    rows = [
        [0.0, 10.0, 5.0, 60.0, 100.0, 600.0, 1200.0, 40.0],
        [0.1, 20.0, -5.0, 0.0, 0.0, 0, 0, 0],
    ]
    rows.append([0.2, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    header = [
        "time_s [s]",
        "theta [deg]",
        "q [deg/s]",
        "u [kt]",
        "alt [ft]",
        "vz [ft/min]",
        "rpm1 [rpm]",
        "stick [%]",
    ]
    return write_csv(tmp_path / "run.csv", header, rows)


# ---------------------------------------------------------------- import and units


def test_csv_header_units_convert_to_si(header_csv):
    data = load_reference(header_csv)
    assert isinstance(data, ReferenceData)
    assert data.sidecar is None
    np.testing.assert_allclose(data.time_s, [0.0, 0.1, 0.2])
    expected = {
        "theta": (math.radians(10.0), "rad"),
        "q": (math.radians(5.0), "rad/s"),
        "u": (60.0 * KT_M_S, "m/s"),
        "alt": (100.0 * FT_M, "m"),
        "vz": (600.0 * FT_M / 60.0, "m/s"),
        "rpm1": (1200.0 * 2.0 * math.pi / 60.0, "rad/s"),
        "stick": (40.0, "%"),
    }
    for name, (value, unit) in expected.items():
        assert data.signals[name][0] == pytest.approx(value, rel=1e-12)
        assert data.info[name].unit == unit
        assert data.info[name].unit_from == "header"
    assert data.info["u"].source_unit == "kt"
    assert not data.signals["theta"].flags.writeable
    json.dumps(data.to_dict())


def test_csv_sidecar_units_mapping_offset_and_notes(tmp_path):
    csv = write_csv(tmp_path / "ft.csv", ["time_s", "pitch", "vz"], [[0, 1, 100], [0.5, 2, 200]])
    write_yaml(
        tmp_path / "ft.csv.yaml",
        {
            "units": {"pitch": "deg", "vz": "ft/min"},
            "mapping": {"pitch": "theta", "vz": "h_dot_m_s"},
            "time_offset_s": 2.0,
            "notes": "run 12, hover",
        },
    )
    data = load_reference(csv, units={"theta": "rad", "h_dot_m_s": "m/s"})
    assert data.sidecar == str(tmp_path / "ft.csv.yaml")
    assert data.notes == "run 12, hover"
    assert data.time_offset_s == 2.0
    np.testing.assert_allclose(data.time_s, [2.0, 2.5])
    np.testing.assert_allclose(data.signals["theta"], np.radians([1.0, 2.0]))
    np.testing.assert_allclose(data.signals["h_dot_m_s"], [100 * FT_M / 60, 200 * FT_M / 60])
    info = data.info["h_dot_m_s"]
    assert (info.data_name, info.source_unit, info.unit_from) == ("vz", "ft/min", "sidecar")
    assert info.model_unit == "m/s"


def test_trailing_blank_lines_are_ignored(tmp_path):
    csv = tmp_path / "b.csv"
    csv.write_text("time_s,theta [rad]\n0,1\n1,2\n\n\n", encoding="utf-8")
    np.testing.assert_allclose(load_reference(csv).signals["theta"], [1.0, 2.0])


def test_mat_file_with_sidecar(tmp_path):
    mat = tmp_path / "ft.mat"
    time_s = np.arange(5) * 0.1
    scipy.io.savemat(mat, {"time_s": time_s, "phi": np.arange(5.0), "rpm_R1L": np.full(5, 3000.0)})
    write_yaml(tmp_path / "ft.mat.yaml", {"units": {"phi": "deg", "rpm_R1L": "rpm"}})
    data = load_reference(mat, mapping={"phi": "phi_deg"}, units={"phi_deg": "deg"})
    np.testing.assert_allclose(data.time_s, time_s)
    np.testing.assert_allclose(data.signals["phi_deg"], np.radians(np.arange(5.0)))
    np.testing.assert_allclose(data.signals["rpm_R1L"], 100.0 * math.pi)
    assert data.info["phi_deg"].model_unit == "deg"


def test_mapping_argument_and_sidecar_merge(tmp_path):
    csv = write_csv(tmp_path / "m.csv", ["time_s", "a [deg]", "b [deg]"], [[0, 1, 2], [1, 1, 2]])
    write_yaml(tmp_path / "m.csv.yaml", {"mapping": {"a": "theta"}})
    data = load_reference(csv, mapping={"b": "phi"})
    assert set(data.signals) == {"theta", "phi"}
    assert data.info["phi"].data_name == "b"


def test_mapping_conflicts_are_refused(tmp_path):
    csv = write_csv(tmp_path / "m.csv", ["time_s", "a [deg]", "b [deg]"], [[0, 1, 2], [1, 1, 2]])
    write_yaml(tmp_path / "m.csv.yaml", {"mapping": {"a": "theta"}})
    with pytest.raises(InputError, match=r"m\.csv\.yaml: mapping\.a: mapping argument maps"):
        load_reference(csv, mapping={"a": "phi"})
    with pytest.raises(InputError, match=r"'b' and 'a' both become model signal 'theta'"):
        load_reference(csv, mapping={"b": "theta"})


def test_snapshots(tmp_path):
    path = write_yaml(
        tmp_path / "trim.yaml",
        {
            "mapping": {"pitch": "theta"},
            "snapshots": [
                {
                    "condition": "hover, 500 ft",
                    "values": {"pitch": 2.0, "rpm_R1L": 2400.0},
                    "units": {"pitch": "deg", "rpm_R1L": "rpm"},
                },
                {
                    "condition": "20 kt",
                    "values": {"pitch": -1.0, "rpm_R1L": 2500.0},
                    "units": {"pitch": "deg", "rpm_R1L": "rpm"},
                },
            ],
        },
    )
    snapshots = load_snapshots(path, units={"theta": "rad"})
    assert [s.condition for s in snapshots] == ["hover, 500 ft", "20 kt"]
    assert snapshots[0].values["theta"] == pytest.approx(math.radians(2.0))
    assert snapshots[1].values["rpm_R1L"] == pytest.approx(2500.0 * math.pi / 30.0)
    assert snapshots[0].info["theta"].model_unit == "rad"
    assert snapshots[1].index == 1
    json.dumps([s.to_dict() for s in snapshots])


def test_snapshot_value_without_unit(tmp_path):
    path = write_yaml(
        tmp_path / "trim.yaml",
        {"snapshots": [{"condition": "hover", "values": {"theta": 2.0}, "units": {}}]},
    )
    with pytest.raises(InputError, match=r"trim\.yaml: snapshots\.0\.units: no unit for 'theta'"):
        load_snapshots(path)


# ---------------------------------------------------------------- bad data


def test_unit_mismatch_names_signal_and_both_units(header_csv):
    with pytest.raises(InputError) as info:
        load_reference(header_csv, units={"theta": "m/s"})
    message = str(info.value)
    assert "run.csv" in message and "theta" in message
    assert "'deg'" in message and "'m/s'" in message


def test_unknown_unit(tmp_path):
    csv = write_csv(tmp_path / "u.csv", ["time_s", "theta [grad]"], [[0, 1], [1, 2]])
    with pytest.raises(InputError, match=r"u\.csv: theta: unknown unit 'grad'"):
        load_reference(csv)


def test_column_without_unit(tmp_path):
    csv = write_csv(tmp_path / "u.csv", ["time_s", "theta"], [[0, 1], [1, 2]])
    with pytest.raises(InputError, match=r"u\.csv: theta: no unit"):
        load_reference(csv)


def test_header_and_sidecar_units_disagree(tmp_path):
    csv = write_csv(tmp_path / "u.csv", ["time_s", "theta [deg]"], [[0, 1], [1, 2]])
    write_yaml(tmp_path / "u.csv.yaml", {"units": {"theta": "rad"}})
    with pytest.raises(InputError, match=r"u\.csv\.yaml: units\.theta: header unit 'deg'"):
        load_reference(csv)


def test_non_monotonic_time_names_the_row(tmp_path):
    rows = [[0.0, 1], [0.1, 1], [0.2, 1], [0.15, 1], [0.3, 1]]
    csv = write_csv(tmp_path / "t.csv", ["time_s", "theta [deg]"], rows)
    with pytest.raises(
        InputError, match=r"t\.csv: time_s: time not increasing at row 4 \(line 5\)"
    ):
        load_reference(csv)


def test_gap_says_where(tmp_path):
    times = [0.0, 0.1, 0.2, 0.3, 0.7, 0.8, 0.9]
    csv = write_csv(tmp_path / "g.csv", ["time_s", "theta [deg]"], [[t, 1] for t in times])
    with pytest.raises(InputError) as info:
        load_reference(csv)
    message = str(info.value)
    assert "g.csv: time_s: gap of 0.4 s between row 4 (line 5) and row 5 (line 6)" in message
    assert "0.3 to 0.7 s" in message and "median step 0.1 s" in message


def test_nan_names_signal_and_row(tmp_path):
    rows = [[0.0, 1, 2], [0.1, 1, "NaN"], [0.2, 1, 2]]
    csv = write_csv(tmp_path / "n.csv", ["time_s", "theta [deg]", "q [deg/s]"], rows)
    with pytest.raises(InputError, match=r"n\.csv: q: value 'NaN' at row 2 \(line 3\)"):
        load_reference(csv)


def test_nan_in_mat_file(tmp_path):
    mat = tmp_path / "n.mat"
    scipy.io.savemat(mat, {"time_s": np.arange(4.0), "q": np.array([0.0, 1.0, np.nan, 0.0])})
    with pytest.raises(InputError, match=r"n\.mat: q: value at row 3 \(sample index 2\)"):
        load_reference(mat)


@pytest.mark.parametrize(
    ("kwargs", "pattern"),
    [
        ({"mapping": {"pitch": "theta"}}, r"m\.csv: mapping\.pitch: mapping names missing"),
        ({"units": {"phi": "deg"}}, r"m\.csv: phi: units names missing signal"),
    ],
)
def test_missing_signal(tmp_path, kwargs, pattern):
    csv = write_csv(tmp_path / "m.csv", ["time_s", "theta [deg]"], [[0, 1], [1, 2]])
    with pytest.raises(InputError, match=pattern):
        load_reference(csv, **kwargs)


def test_missing_time_column(tmp_path):
    csv = write_csv(tmp_path / "m.csv", ["t [s]", "theta [deg]"], [[0, 1], [1, 2]])
    with pytest.raises(InputError, match=r"m\.csv: no 'time_s' column"):
        load_reference(csv)


@pytest.mark.parametrize(
    ("text", "pattern"), [("", "empty file"), ("time_s,q [rad/s]\n", "no data rows")]
)
def test_empty_file(tmp_path, text, pattern):
    csv = tmp_path / "e.csv"
    csv.write_text(text, encoding="utf-8")
    with pytest.raises(InputError, match=rf"e\.csv: {pattern}"):
        load_reference(csv)


def test_unsupported_and_missing_files(tmp_path):
    with pytest.raises(InputError, match="file not found"):
        load_reference(tmp_path / "absent.csv")
    other = tmp_path / "data.txt"
    other.write_text("x", encoding="utf-8")
    with pytest.raises(InputError, match="unsupported file type"):
        load_reference(other)


# ---------------------------------------------------------------- alignment


@pytest.fixture()
def offset_case(tmp_path):
    """Reference whose pulse comes ``DELAY_S`` later than the model's, plus the model frame."""
    delay_s = 0.373
    t_ref = np.arange(0.0, 20.0, DT_S)
    theta_ref_deg = 3.0 + 5.0 * pulse(t_ref, 8.0 + delay_s)
    rpm_ref = 2000.0 + 100.0 * pulse(t_ref, 8.0 + delay_s)
    frame = pd.DataFrame({"time_s": t_ref, "theta [deg]": theta_ref_deg, "rpm [rpm]": rpm_ref})
    frame.to_csv(tmp_path / "ft.csv", index=False)
    reference = load_reference(
        tmp_path / "ft.csv", mapping={"rpm": "rpm_R1L"}, units={"theta": "rad", "rpm_R1L": "rpm"}
    )
    t_model = np.arange(0.0, 20.0, 2 * DT_S)
    model = pd.DataFrame(
        {
            "time_s": t_model,
            "theta": math.radians(3.5) + math.radians(5.0) * pulse(t_model, 8.0),
            "rpm_R1L": 2050.0 + 100.0 * pulse(t_model, 8.0),
            "d_lon": np.where(t_model >= 6.0, 1.0, 0.0),
        }
    )
    return reference, model, delay_s


def test_alignment_recovers_offset_by_cross_correlation(offset_case):
    reference, model, delay_s = offset_case
    for resample, step_s in (("reference", DT_S), ("model", 2 * DT_S)):
        result = align(
            reference, model, signals=["theta", "rpm_R1L"], offset_signal="theta", resample=resample
        )
        record = result.record
        assert record.offset_method == "cross-correlation"
        assert record.offset_signal == "theta"
        assert abs(record.offset_s + delay_s) <= step_s
        assert record.offset_correlation > 0.99
        assert record.grid_step_s == pytest.approx(step_s)
        assert record.resample == resample and record.interpolation == "linear"
    np.testing.assert_allclose(result.time_s, model["time_s"].to_numpy()[: result.time_s.size])


def test_alignment_removes_and_records_trim(offset_case):
    reference, model, delay_s = offset_case
    result = align(reference, model, signals=["theta", "rpm_R1L"], offset_s=-delay_s)
    assert isinstance(result, Alignment)
    record = result.record
    assert (record.offset_method, record.offset_s) == ("given", -delay_s)
    assert record.remove_trim and record.start_s == pytest.approx(6.0)
    assert record.start_method == "first nonzero model input 'd_lon'"
    assert record.n_trim_samples == np.count_nonzero(result.time_s < 6.0)
    rpm_rad_s = math.pi / 30.0
    assert record.trim_reference["theta"] == pytest.approx(math.radians(3.0), abs=1e-9)
    assert record.trim_model["theta"] == pytest.approx(math.radians(3.5), abs=1e-9)
    assert record.trim_reference["rpm_R1L"] == pytest.approx(2000.0 * rpm_rad_s, rel=1e-9)
    assert record.trim_model["rpm_R1L"] == pytest.approx(2050.0 * rpm_rad_s, rel=1e-9)
    assert record.model_units == {"theta": "rad", "rpm_R1L": "rpm"}
    assert result.units == {"theta": "rad", "rpm_R1L": "rad/s"}
    # trim removed and aligned: the two pulses coincide in SI units
    np.testing.assert_allclose(result.reference["rpm_R1L"], result.model["rpm_R1L"], atol=0.02)
    np.testing.assert_allclose(result.reference["theta"], result.model["theta"], atol=2e-3)
    json.dumps(result.to_dict())


def test_alignment_without_trim_removal_or_offset(offset_case):
    reference, model, _ = offset_case
    result = align(reference, model, signals=["theta"], remove_trim=False)
    record = result.record
    assert (record.offset_method, record.offset_s, record.start_s) == ("none", 0.0, None)
    assert record.trim_reference == {} and record.n_trim_samples == 0
    assert result.reference["theta"][0] == pytest.approx(math.radians(3.0))


def test_alignment_given_start_time(offset_case):
    reference, model, _ = offset_case
    result = align(reference, model, signals=["theta"], start_s=2.0)
    assert (result.record.start_s, result.record.start_method) == (2.0, "given")
    assert result.record.n_trim_samples == 200


@pytest.mark.parametrize(
    ("kwargs", "pattern"),
    [
        ({"signals": ["phi"]}, r"ft\.csv: phi: signal not in the reference data"),
        ({"signals": ["theta"], "resample": "both"}, r"resample: resample must be one of"),
        ({"signals": ["theta"], "offset_signal": "q"}, r"offset_signal: must be one of signals"),
        (
            {"signals": ["theta"], "offset_signal": "theta", "offset_s": 1.0},
            r"offset_signal: give offset_s or offset_signal, not both",
        ),
        ({"signals": ["theta"], "start_s": -1.0}, r"start_s: no grid sample before"),
        ({"signals": ["theta"], "offset_s": 100.0}, r"offset_s: .* share fewer than 2"),
    ],
)
def test_alignment_refuses_bad_requests(offset_case, kwargs, pattern):
    reference, model, _ = offset_case
    with pytest.raises(InputError, match=pattern):
        align(reference, model, **kwargs)


def test_alignment_needs_model_units_and_model_signals(tmp_path, offset_case):
    _, model, _ = offset_case
    csv = write_csv(
        tmp_path / "r.csv", ["time_s", "theta [deg]", "r [deg/s]"], [[0, 1, 0], [1, 2, 0]]
    )
    reference = load_reference(csv, units={"r": "rad/s"})
    with pytest.raises(InputError, match=r"r\.csv: theta: no model unit for 'theta'"):
        align(reference, model, signals=["theta"])
    with pytest.raises(InputError, match=r"^r: signal not in the model frame"):
        align(reference, model, signals=["r"])


def test_alignment_needs_an_input_to_remove_trim(offset_case):
    reference, model, _ = offset_case
    with pytest.raises(InputError, match=r"start_s: no nonzero pilot input"):
        align(reference, model.drop(columns="d_lon"), signals=["theta"])


def test_units_table_is_si():
    assert UNITS["kt"] == ("m/s", pytest.approx(0.514444, rel=1e-6))
    assert UNITS["ft/min"] == ("m/s", pytest.approx(0.00508))
    assert UNITS["%"] == ("%", 1.0)


def test_origin_is_declared_in_the_snapshot_file_or_the_sidecar(tmp_path):
    snapshot = tmp_path / "trim.yaml"
    entry = {"condition": "hover", "values": {"theta": 1.0}, "units": {"theta": "deg"}}
    snapshot.write_text(
        yaml.safe_dump({"origin": "flight_test", "description": "flight 41", "snapshots": [entry]})
    )
    assert reference_origin(snapshot) == ReferenceOrigin("flight_test", "flight 41")
    series = tmp_path / "run.csv"
    series.write_text("time_s,q [deg/s]\n0,0\n0.1,0\n")
    with pytest.raises(InputError, match=r"run.csv.yaml: origin: .*sidecar run.csv.yaml"):
        reference_origin(series)
    (tmp_path / "run.csv.yaml").write_text("origin: simulation\n")
    with pytest.raises(InputError, match="declare their origin"):  # a description is required
        reference_origin(series)
    (tmp_path / "run.csv.yaml").write_text("origin: simulation\ndescription: CFD-coupled run\n")
    assert reference_origin(series).origin == "simulation"
    (tmp_path / "run.csv.yaml").write_text("origin: wind_tunnel\ndescription: x\n")
    with pytest.raises(InputError, match="origin"):
        reference_origin(series)
