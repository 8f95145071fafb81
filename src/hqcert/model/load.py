"""Load an aircraft model folder: validate ``aircraft.yaml``, read and check its tables."""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.interpolate import RectBivariateSpline

from hqcert.errors import InputError
from hqcert.model.aircraft import AircraftFile, LiftRotorType, RotorInstance, Surface
from hqcert.model.files import read_csv_table, read_yaml, validate


@dataclass(frozen=True)
class Grid2D:
    """Values on a complete rectangular grid of two breakpoint vectors.

    Parameters
    ----------
    x, y : numpy.ndarray
        Strictly increasing breakpoints.
    values : dict of str to numpy.ndarray
        Each of shape ``(len(x), len(y))``.
    """

    x_name: str
    y_name: str
    x: np.ndarray
    y: np.ndarray
    values: dict[str, np.ndarray]


@dataclass(frozen=True)
class RotorPerformance:
    """Smooth interpolation of a lift rotor's ct, cq, ch versus (mu, lambda_c).

    Bicubic splines give continuous first derivatives, which the linear models use.
    """

    grid: Grid2D

    def _spline(self, name: str) -> RectBivariateSpline:
        kx = min(3, len(self.grid.x) - 1)
        ky = min(3, len(self.grid.y) - 1)
        return RectBivariateSpline(self.grid.x, self.grid.y, self.grid.values[name], kx=kx, ky=ky)

    def coefficient(
        self, name: str, mu: float, lambda_c: float, *, d_mu: int = 0, d_lambda: int = 0
    ) -> float:
        """Coefficient ``name`` (``ct``, ``cq`` or ``ch``) or a partial derivative of it.

        Raises
        ------
        InputError
            When (mu, lambda_c) lies outside the table.
        """
        g = self.grid
        if not (g.x[0] <= mu <= g.x[-1] and g.y[0] <= lambda_c <= g.y[-1]):
            raise InputError(
                f"rotor table does not cover mu={mu:.4f}, lambda_c={lambda_c:.4f} "
                f"(mu {g.x[0]}..{g.x[-1]}, lambda_c {g.y[0]}..{g.y[-1]})"
            )
        return float(self._spline(name).ev(mu, lambda_c, dx=d_mu, dy=d_lambda))


@dataclass(frozen=True)
class LiftRotor:
    """An installed lift rotor with CG-relative position [m] and spin sign (+1 = CW from above,
    i.e. rotor angular velocity along +z body)."""

    name: str
    position_m: np.ndarray
    spin_sign: int
    kind: LiftRotorType
    performance: RotorPerformance

    @property
    def radius_m(self) -> float:
        return 0.5 * self.kind.diameter_m

    @property
    def disk_area_m2(self) -> float:
        return float(np.pi * self.radius_m**2)


@dataclass(frozen=True)
class Aircraft:
    """A loaded, validated aircraft model.

    Attributes
    ----------
    spec : AircraftFile
        The validated ``aircraft.yaml``.
    folder : pathlib.Path
        The model folder.
    lift_rotors : tuple of LiftRotor
        Lift rotors, positions relative to the CG.
    surface_tables : dict of str to dict of str to numpy.ndarray
        Per surface its ``alpha_deg``, ``cl``, ``cd``, ``cm`` columns.
    interference : dict of str to Grid2D
        Loaded interference tables (``tail``, ``wing``, ``rotors``) that the model declares.
    mixer_table : numpy.ndarray or None
        Thrust allocation (n_rotors, 4) from the model's mixer table, rows in rotor order.
    file_sha256 : dict of str to str
        SHA-256 of every file read (relative path → hex digest), for provenance.
    """

    spec: AircraftFile
    folder: Path
    lift_rotors: tuple[LiftRotor, ...]
    surface_tables: dict[str, dict[str, np.ndarray]]
    interference: dict[str, Grid2D]
    mixer_table: np.ndarray | None
    file_sha256: dict[str, str]

    @property
    def name(self) -> str:
        return self.spec.name

    @property
    def mass_kg(self) -> float:
        return self.spec.mass.mass_kg

    @property
    def inertia_kg_m2(self) -> np.ndarray:
        return self.spec.mass.inertia.tensor()


def as_aircraft(aircraft: Aircraft | str | Path) -> Aircraft:
    """An :class:`Aircraft` as given, or the one :func:`load_model` reads from a path."""
    return aircraft if isinstance(aircraft, Aircraft) else load_model(aircraft)


def load_model(path: str | Path) -> Aircraft:
    """Load ``aircraft.yaml`` (or the folder holding it) and every table it references.

    Parameters
    ----------
    path : path-like
        The ``aircraft.yaml`` file or its folder.

    Returns
    -------
    Aircraft

    Raises
    ------
    InputError
        Naming the file and field of the first problem found.
    """
    file = Path(path)
    if file.is_dir():
        file = file / "aircraft.yaml"
    folder = file.parent.resolve()
    spec = validate(AircraftFile, read_yaml(file), file=file, context={"model_folder": folder})
    hashes = {file.name: _sha256(file)}

    def table(ref, columns, field, text_columns=()):
        csv = folder / ref.path
        hashes[ref.path] = _sha256(csv)
        try:
            return read_csv_table(csv, columns=columns, text_columns=text_columns)
        except InputError as exc:
            raise InputError(
                f"{exc.message} (referenced by {field})", file=exc.file, field=exc.field
            ) from None

    _check_geometry(spec, file)
    performance = {}
    for key, kind in spec.lift_rotor_types.items():
        frame = table(
            kind.performance_table,
            ["mu", "lambda_c", "ct", "cq", "ch"],
            f"lift_rotor_types.{key}.performance_table",
        )
        grid = _grid(
            frame, "mu", "lambda_c", ["ct", "cq", "ch"], folder / kind.performance_table.path
        )
        performance[key] = RotorPerformance(grid)
    cg = np.asarray(spec.mass.cg_m)
    lift_rotors = tuple(
        LiftRotor(
            r.name,
            np.asarray(r.position_m) - cg,
            1 if r.spin == "cw" else -1,
            spec.lift_rotor_types[r.type],
            performance[r.type],
        )
        for r in spec.lift_rotors
    )
    for key, kind in spec.pusher_types.items():
        frame = table(
            kind.performance_table,
            ["advance_ratio", "ct", "cp"],
            f"pusher_types.{key}.performance_table",
        )
        _strictly_increasing(
            frame["advance_ratio"].to_numpy(), folder / kind.performance_table.path, "advance_ratio"
        )
    surface_tables = {}
    for i, surface in enumerate(spec.surfaces):
        frame = table(
            surface.coefficients, ["alpha_deg", "cl", "cd", "cm"], f"surfaces.{i}.coefficients"
        )
        _strictly_increasing(
            frame["alpha_deg"].to_numpy(), folder / surface.coefficients.path, "alpha_deg"
        )
        surface_tables[surface.name] = {c: frame[c].to_numpy() for c in frame.columns}
    interference = {}
    rotor_columns = [f"delta_thrust_{r.name}_n" for r in spec.lift_rotors]
    for key, columns in (
        ("tail", ["delta_lift_n", "delta_moment_nm"]),
        ("wing", ["delta_lift_n"]),
        ("rotors", rotor_columns),
    ):
        ref = getattr(spec.interference, key)
        if ref is not None:
            frame = table(ref, ["alpha_deg", "airspeed_m_s", *columns], f"interference.{key}")
            interference[key] = _grid(
                frame, "alpha_deg", "airspeed_m_s", columns, folder / ref.path
            )
    mixer_table = None
    if spec.mixer.table is not None:
        frame = table(
            spec.mixer.table,
            ["rotor", "thrust_n", "roll_nm", "pitch_nm", "yaw_nm"],
            "mixer.table",
            text_columns=("rotor",),
        )
        names = [r.name for r in spec.lift_rotors]
        if sorted(frame["rotor"]) != sorted(names) or len(frame) != len(names):
            raise InputError(
                f"mixer table rows {list(frame['rotor'])} must name each lift rotor once: {names}",
                file=folder / spec.mixer.table.path,
                field="rotor",
            )
        ordered = frame.set_index("rotor").loc[names]
        mixer_table = ordered[["thrust_n", "roll_nm", "pitch_nm", "yaw_nm"]].to_numpy()
    return Aircraft(spec, folder, lift_rotors, surface_tables, interference, mixer_table, hashes)


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _strictly_increasing(values: np.ndarray, file: Path, column: str) -> None:
    steps = np.diff(values)
    if np.any(steps <= 0):
        row = int(np.flatnonzero(steps <= 0)[0]) + 3  # header + 1-based + the later row
        raise InputError(
            f"breakpoints must be strictly increasing (line {row})", file=file, field=column
        )


def _grid(frame, x_name: str, y_name: str, columns: list[str], file: Path) -> Grid2D:
    """Turn a long-format table into a complete rectangular grid (refusing gaps and repeats)."""
    x = np.unique(frame[x_name].to_numpy())
    y = np.unique(frame[y_name].to_numpy())
    if len(frame) != len(x) * len(y):
        raise InputError(
            f"table is not a complete grid: {len(frame)} rows for {len(x)} "
            f"{x_name} × {len(y)} {y_name} breakpoints (missing or repeated rows)",
            file=file,
        )
    ordered = frame.sort_values([x_name, y_name])
    if ordered[[x_name, y_name]].duplicated().any():
        raise InputError("repeated breakpoint pair", file=file)
    if not np.array_equal(frame[[x_name, y_name]].to_numpy(), ordered[[x_name, y_name]].to_numpy()):
        raise InputError(
            f"rows must be sorted by {x_name}, then {y_name} (non-monotonic breakpoints)", file=file
        )
    values = {c: ordered[c].to_numpy().reshape(len(x), len(y)) for c in columns}
    return Grid2D(x_name, y_name, x, y, values)


def _check_geometry(spec: AircraftFile, file: Path) -> None:
    """Refuse rotors and surfaces placed outside the vehicle's bounding box."""
    half_span = 0.5 * spec.reference.span_m
    aft = min([s.position_m[0] - s.chord_m for s in spec.surfaces] or [-half_span])
    length = max(abs(aft), half_span)
    entries: list[tuple[str, RotorInstance | Surface]] = [
        *((f"lift_rotors.{i}", r) for i, r in enumerate(spec.lift_rotors)),
        *((f"pushers.{i}", r) for i, r in enumerate(spec.pushers)),
    ]
    for field, rotor in entries:
        x, y, z = rotor.position_m
        if abs(y) > half_span or abs(x) > length or abs(z) > length:
            raise InputError(
                f"rotor {rotor.name!r} at {rotor.position_m} m lies outside the "
                f"vehicle (half span {half_span} m, length {length:.2f} m)",
                file=file,
                field=f"{field}.position_m",
            )
