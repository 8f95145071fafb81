"""Table look-ups of the flight model against numpy's one-table interpolation."""

import numpy as np
import pytest

from hqcert.dynamics.tables import Bilinear, LinearRows


def _rows():
    rng = np.random.default_rng(3)
    x = [np.array([-10.0, -2.0, 0.0, 5.0, 20.0]), np.linspace(-90.0, 90.0, 37), np.array([0, 1.0])]
    values = [rng.normal(size=(b.size, 2)) for b in x]
    return x, values


def test_linear_rows_match_numpy_interp_row_by_row_with_clipping():
    x, values = _rows()
    table = LinearRows(x, values)
    rng = np.random.default_rng(4)
    query = rng.uniform(-120.0, 120.0, size=(50, 3))
    query[0] = [-10.0, 90.0, 1.0]  # breakpoints at the ends
    query[1] = [0.0, 0.0, 0.5]  # interior breakpoints
    got = table(query)
    assert got.shape == (50, 3, 2)
    for k in range(3):
        for c in range(2):
            expected = np.interp(query[:, k], x[k], values[k][:, c])
            np.testing.assert_allclose(got[:, k, c], expected, rtol=0, atol=1e-12)


def test_bilinear_reproduces_a_bilinear_function_and_clips():
    x, y = np.array([0.0, 1.0, 3.0]), np.array([-1.0, 2.0])
    f = 2.0 + 0.5 * x[:, None] - 3.0 * y[None] + 0.25 * x[:, None] * y[None]
    interp = Bilinear(x, y, f[..., None])
    xq, yq = np.array([0.3, 2.9, 5.0]), np.array([1.5, -1.0, 9.0])
    xc, yc = np.clip(xq, 0.0, 3.0), np.clip(yq, -1.0, 2.0)
    expected = 2.0 + 0.5 * xc - 3.0 * yc + 0.25 * xc * yc
    np.testing.assert_allclose(interp(xq, yq)[:, 0], expected, rtol=0, atol=1e-12)


@pytest.mark.parametrize("n_samples", [1, 7])
def test_stacked_surface_loads_equal_a_surface_by_surface_sum(n_samples):
    """All surfaces in one pass equal the sum of each surface alone (the set of one)."""
    from dataclasses import replace

    from hqcert.dynamics.vehicle import build_vehicle, point_velocities, surface_loads
    from hqcert.model.load import load_model
    from hqcert.resources import data_dir

    vehicle = build_vehicle(load_model(data_dir("models") / "polimi-evtol"))
    rng = np.random.default_rng(5)
    velocity = rng.normal(size=(n_samples, 3)) * [20.0, 6.0, 6.0]
    rates = rng.normal(size=(n_samples, 3))
    deflection = rng.normal(size=(n_samples, len(vehicle.control_names))) * 0.2
    motion = np.hstack([velocity, rates])

    def loads(v):
        return surface_loads(v, point_velocities(v, motion).surfaces, rates, deflection)

    force, moment = loads(vehicle)
    parts = [loads(replace(vehicle, surfaces=(s,))) for s in vehicle.surfaces]
    assert len(parts) > 1
    np.testing.assert_allclose(force, sum(f for f, _ in parts), rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(moment, sum(m for _, m in parts), rtol=1e-12, atol=1e-9)


def test_a_table_read_again_is_the_file_as_it_is_now(tmp_path):
    """read_csv_table parses a file once per version: a copy each time (changing one changes
    nothing else), and a rewritten file is read again."""
    import os

    from hqcert.model.files import read_csv_table

    path = tmp_path / "t.csv"
    path.write_text("x,y\n1,2\n3,4\n")
    first = read_csv_table(path)
    first.loc[0, "x"] = 99.0
    again = read_csv_table(path)
    assert again["x"].tolist() == [1.0, 3.0]
    path.write_text("x,y\n5,6\n")
    stat = path.stat()
    os.utime(path, ns=(stat.st_atime_ns, stat.st_mtime_ns + 1))
    assert read_csv_table(path)["x"].tolist() == [5.0]
