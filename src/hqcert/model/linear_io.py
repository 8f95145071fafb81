"""Reading and writing linear-model files (YAML or MATLAB ``.mat``).

The YAML format describes a :class:`~hqcert.model.linear.LinearModel` that comes from elsewhere
(a Simulink linearisation, a published model):

.. code-block:: yaml

    name: example
    notes: optional free text
    states: [{name: u, unit: m/s}, {name: q, unit: rad/s}]
    inputs: [{name: d_lon, unit: "%", delay_s: 0.036}]
    outputs: [{name: q, unit: rad/s}]            # optional, together with C
    internal_delays: [{name: sensor_q, delay_s: 0.01}]  # optional
    A: [[-0.02, 0.0], [0.0, -1.2]]               # rows = states
    B: [[0.01, 0.0], [0.3, -1.0]]                # n_inputs + n_internal columns
    C: [[0.0, 1.0], [0.0, 1.0]]                  # n_outputs + n_internal rows
    D: [[0.0, 0.0], [0.0, 0.0]]                  # optional (zeros)

``response_types`` (optional, e.g. ``{pitch: acah, roll: acah, yaw: rate}``) records the ADS-33
response type of each attitude axis of a closed-loop model (``hqcert linearize`` writes it), so
that its bandwidth is judged by the right rule.

``outputs`` and ``C`` go together: give both, or neither (the outputs are then the states,
``C = I``; not possible with internal delays, whose rows of ``C`` must be given).

The ``.mat`` format holds the variables ``A``, ``B``, ``C``, ``D``, the cell arrays
``state_names``, ``input_names``, ``output_names``, ``state_units``, ``input_units``,
``output_units``, ``internal_delay_names``, the row vectors ``input_delay_s`` and
``internal_delay_s`` [s], and the strings ``name`` and ``notes``. Only ``A`` and ``B`` are required,
so a file written by MATLAB with ``save lin.mat A B C D`` loads with the names ``x1..``,
``u1..``, ``y1..``, the unit ``"-"`` and no delays.
"""

from __future__ import annotations

import io
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
import pydantic
import scipy.io
import scipy.sparse
import yaml
from pydantic import Field
from pydantic_core import PydanticCustomError

from hqcert.atomic import write_bytes_atomic, write_text_atomic
from hqcert.errors import InputError, clip
from hqcert.model.files import read_yaml, validate
from hqcert.model.linear import InternalDelay, LinearModel, Signal
from hqcert.reading import input_file
from hqcert.schema import FileSchema

YAML_SUFFIXES = (".yaml", ".yml")
MAT_SUFFIX = ".mat"


# ----------------------------------------------------------------------------- YAML schema
def _reject_bool(value: Any) -> Any:
    if isinstance(value, bool):
        raise PydanticCustomError("number_type", "expected a number, got a boolean")
    return value


Number = Annotated[float, pydantic.AllowInfNan(False), pydantic.BeforeValidator(_reject_bool)]
Delay_s = Annotated[Number, Field(ge=0.0)]
Name = Annotated[str, Field(min_length=1)]


def _rectangular(rows: list[list[float]]) -> list[list[float]]:
    for i, row in enumerate(rows[1:], start=1):
        if len(row) != len(rows[0]):
            raise PydanticCustomError(
                "ragged_matrix",
                "ragged rows: row {i} has {got} entries, row 0 has {expected}",
                {"i": i, "got": len(row), "expected": len(rows[0])},
            )
    return rows


Matrix = Annotated[list[list[Number]], pydantic.AfterValidator(_rectangular)]


def _unique_names(items: list[Any]) -> list[Any]:
    names = [item.name for item in items]
    duplicates = sorted({x for x in names if names.count(x) > 1})
    if duplicates:
        raise PydanticCustomError(
            "duplicate_names", "duplicate names {names}", {"names": duplicates}
        )
    return items


class SignalSpec(FileSchema):
    """A state or output: ``name`` and ``unit``."""

    name: Name
    unit: str = "-"


class InputSpec(SignalSpec):
    """An external input with its pure delay ``delay_s`` [s]."""

    delay_s: Delay_s = 0.0


class InternalDelaySpec(FileSchema):
    """An internal delay channel with its delay ``delay_s`` [s]."""

    name: Name
    delay_s: Delay_s


class LinearModelFile(FileSchema):
    """Schema of a YAML linear-model file (see the module docstring)."""

    name: str
    notes: str = ""
    states: Annotated[list[SignalSpec], pydantic.AfterValidator(_unique_names)]
    inputs: Annotated[list[InputSpec], pydantic.AfterValidator(_unique_names)]
    outputs: Annotated[list[SignalSpec], pydantic.AfterValidator(_unique_names)] | None = None
    internal_delays: Annotated[list[InternalDelaySpec], pydantic.AfterValidator(_unique_names)] = []
    A: Matrix
    B: Matrix
    C: Matrix | None = None
    D: Matrix | None = None
    response_types: dict[Literal["pitch", "roll", "yaw"], Literal["rate", "acah"]] = {}


# ----------------------------------------------------------------------------- public API
def load_linear(path: str | Path) -> LinearModel:
    """Read a linear model from a YAML (``.yaml``, ``.yml``) or MATLAB (``.mat``) file.

    Parameters
    ----------
    path : path-like
        The model file; the format follows from the suffix.

    Returns
    -------
    LinearModel
        The model with its names, units and delays [s].

    Raises
    ------
    InputError
        When the file is missing or malformed; the message names the file and the field.
    """
    file = Path(path)
    suffix = _suffix(file)
    if suffix == MAT_SUFFIX:
        return _load_mat(file)
    spec = validate(LinearModelFile, read_yaml(file), file=file)
    return _assemble(
        file,
        name=spec.name,
        notes=spec.notes,
        states=[Signal(s.name, s.unit) for s in spec.states],
        inputs=[Signal(s.name, s.unit, s.delay_s) for s in spec.inputs],
        outputs=None if spec.outputs is None else [Signal(s.name, s.unit) for s in spec.outputs],
        internal_delays=[InternalDelay(d.name, d.delay_s) for d in spec.internal_delays],
        matrices={
            key: None if rows is None else _array(rows)
            for key, rows in (("A", spec.A), ("B", spec.B), ("C", spec.C), ("D", spec.D))
        },
        output_names_field="outputs",
        response_types=spec.response_types,
    )


def save_linear(model: LinearModel, path: str | Path) -> Path:
    """Write ``model`` atomically as YAML (``.yaml``, ``.yml``) or MATLAB (``.mat``).

    Parameters
    ----------
    model : LinearModel
        The model to write; matrices, names, units and delays are preserved exactly.
    path : path-like
        Destination file; the format follows from the suffix.

    Returns
    -------
    pathlib.Path
        The destination path.
    """
    file = Path(path)
    if _suffix(file) == MAT_SUFFIX:
        buffer = io.BytesIO()
        scipy.io.savemat(buffer, _mat_variables(model))
        return write_bytes_atomic(file, buffer.getvalue())
    return write_text_atomic(
        file,
        yaml.safe_dump(
            _yaml_document(model),
            sort_keys=False,
            default_flow_style=None,
            allow_unicode=True,
            width=100,
        ),
    )


# ----------------------------------------------------------------------------- assembly
def _suffix(file: Path) -> str:
    suffix = file.suffix.lower()
    if suffix not in (*YAML_SUFFIXES, MAT_SUFFIX):
        raise InputError(
            f"unknown linear-model file type {file.suffix!r}; expected .yaml, .yml or .mat",
            file=file,
        )
    return suffix


def _array(rows: list[list[float]]) -> np.ndarray:
    return np.array(rows, dtype=float).reshape(len(rows), len(rows[0]) if rows else 0)


def _assemble(
    file: Path,
    *,
    name: str,
    notes: str,
    states: list[Signal],
    inputs: list[Signal],
    outputs: list[Signal] | None,
    internal_delays: list[InternalDelay],
    matrices: dict[str, np.ndarray | None],
    output_names_field: str,
    response_types: dict[str, str] | None = None,
) -> LinearModel:
    """Apply the defaults for the outputs, ``C`` and ``D`` and build the model."""
    a, b, c, d = (matrices[key] for key in ("A", "B", "C", "D"))
    n, m, k = len(states), len(inputs), len(internal_delays)
    if c is None:
        if outputs is not None:
            raise InputError(
                f"C is required when {output_names_field} are given", file=file, field="C"
            )
        if k:
            raise InputError(
                "C is required with internal delays (its last rows drive the delays)",
                file=file,
                field="C",
            )
        outputs, c = [Signal(s.name, s.unit) for s in states], np.eye(n)
    elif outputs is None:
        raise InputError(
            f"{output_names_field} must be given together with C",
            file=file,
            field=output_names_field,
        )
    if d is None:
        d = np.zeros((len(outputs) + k, m + k))
    try:
        return LinearModel(
            name,
            a,
            b,
            c,
            d,
            tuple(states),
            tuple(inputs),
            tuple(outputs),
            tuple(internal_delays),
            notes,
            response_types or {},
        )
    except InputError as exc:
        raise InputError(exc.message, file=file, field=exc.field) from None


# ----------------------------------------------------------------------------- YAML writing
def _yaml_document(model: LinearModel) -> dict[str, Any]:
    document: dict[str, Any] = {"name": model.name}
    if model.notes:
        document["notes"] = model.notes
    document["states"] = [{"name": s.name, "unit": s.unit} for s in model.states]
    document["inputs"] = [
        {"name": s.name, "unit": s.unit, "delay_s": float(s.delay_s)} for s in model.inputs
    ]
    document["outputs"] = [{"name": s.name, "unit": s.unit} for s in model.outputs]
    if model.internal_delays:
        document["internal_delays"] = [
            {"name": d.name, "delay_s": float(d.delay_s)} for d in model.internal_delays
        ]
    for key in ("A", "B", "C", "D"):
        document[key] = getattr(model, key).tolist()
    if model.response_types:
        document["response_types"] = dict(model.response_types)
    return document


# ----------------------------------------------------------------------------- MATLAB files
def _mat_variables(model: LinearModel) -> dict[str, Any]:
    def cell(strings: list[str]) -> np.ndarray:
        return np.array(strings, dtype=object).reshape(1, len(strings))

    return {
        "name": model.name,
        "notes": model.notes,
        "A": model.A,
        "B": model.B,
        "C": model.C,
        "D": model.D,
        "state_names": cell(model.state_names),
        "state_units": cell([s.unit for s in model.states]),
        "input_names": cell(model.input_names),
        "input_units": cell([s.unit for s in model.inputs]),
        "input_delay_s": np.array([[s.delay_s for s in model.inputs]], dtype=float),
        "output_names": cell(model.output_names),
        "output_units": cell([s.unit for s in model.outputs]),
        "internal_delay_names": cell([d.name for d in model.internal_delays]),
        "internal_delay_s": np.array([[d.delay_s for d in model.internal_delays]], dtype=float),
    }


def _load_mat(file: Path) -> LinearModel:
    content = input_file(file, "MATLAB file").read_bytes()
    try:
        data = scipy.io.loadmat(io.BytesIO(content))
    except NotImplementedError:
        raise InputError(
            "MATLAB v7.3 (HDF5) files are not supported; save with -v7", file=file
        ) from None
    except (ValueError, TypeError, IndexError, OSError, scipy.io.matlab.MatReadError) as exc:
        raise InputError(f"cannot read MATLAB file: {clip(str(exc), 80)}", file=file) from None

    matrices = {key: _mat_matrix(data, key, file) for key in ("A", "B", "C", "D")}
    for key in ("A", "B"):
        if matrices[key] is None:
            raise InputError("variable missing", file=file, field=key)
    a, b, c = matrices["A"], matrices["B"], matrices["C"]

    delays_s = _mat_vector(data, "internal_delay_s", file)
    if delays_s is None and "internal_delay_names" in data:
        raise InputError(
            "internal_delay_names given without internal_delay_s",
            file=file,
            field="internal_delay_s",
        )
    delays_s = [] if delays_s is None else list(delays_s)
    delay_names = _mat_names(data, "internal_delay", len(delays_s), "d", file)
    _check_delays(delays_s, "internal_delay_s", file)
    k = len(delays_s)

    states = _mat_signals(data, "state", a.shape[0], "x", file)
    inputs = _mat_signals(data, "input", max(b.shape[1] - k, 0), "u", file)
    input_delays_s = _mat_vector(data, "input_delay_s", file)
    if input_delays_s is not None:
        _check_count(len(input_delays_s), len(inputs), "input_delay_s", "input", file)
        _check_delays(input_delays_s, "input_delay_s", file)
        inputs = [
            Signal(s.name, s.unit, float(t)) for s, t in zip(inputs, input_delays_s, strict=True)
        ]
    outputs = None
    if c is not None or "output_names" in data:
        count = 0 if c is None else max(c.shape[0] - k, 0)
        outputs = _mat_signals(data, "output", count, "y", file)
    return _assemble(
        file,
        name=_mat_string(data, "name", file, default=file.stem),
        notes=_mat_string(data, "notes", file, default=""),
        states=states,
        inputs=inputs,
        outputs=outputs,
        internal_delays=[
            InternalDelay(nm, float(t)) for nm, t in zip(delay_names, delays_s, strict=True)
        ],
        matrices=matrices,
        output_names_field="output_names",
    )


def _mat_names(data: dict[str, Any], kind: str, count: int, prefix: str, file: Path) -> list[str]:
    """Names ``<kind>_names`` (default ``<prefix>1..``; ``count`` from the matrix sizes)."""
    field = f"{kind}_names"
    names = _mat_strings(data, field, file)
    if names is None:
        return [f"{prefix}{i + 1}" for i in range(count)]
    if "" in names:
        raise InputError(f"entry {names.index('')} is empty", file=file, field=field)
    duplicates = sorted({x for x in names if names.count(x) > 1})
    if duplicates:
        raise InputError(f"duplicate names {duplicates}", file=file, field=field)
    return names


def _mat_signals(
    data: dict[str, Any], kind: str, count: int, prefix: str, file: Path
) -> list[Signal]:
    """Signals from ``<kind>_names`` and ``<kind>_units`` (default unit ``"-"``)."""
    names = _mat_names(data, kind, count, prefix, file)
    units = _mat_strings(data, f"{kind}_units", file)
    if units is None:
        units = ["-"] * len(names)
    _check_count(len(units), len(names), f"{kind}_units", f"{kind} name", file)
    return [Signal(nm, unit) for nm, unit in zip(names, units, strict=True)]


def _check_count(got: int, expected: int, field: str, per: str, file: Path) -> None:
    if got != expected:
        raise InputError(
            f"has {got} entries, expected {expected} (one per {per})", file=file, field=field
        )


def _check_delays(delays_s: list[float] | np.ndarray, field: str, file: Path) -> None:
    for i, delay_s in enumerate(delays_s):
        if not (np.isfinite(delay_s) and delay_s >= 0.0):
            raise InputError(
                f"delay must be finite and >= 0 s, got {delay_s}", file=file, field=f"{field}.{i}"
            )


def _mat_matrix(data: dict[str, Any], key: str, file: Path) -> np.ndarray | None:
    if key not in data:
        return None
    value = data[key]
    value = value.toarray() if scipy.sparse.issparse(value) else np.asarray(value)
    if value.dtype.kind not in "biuf":
        kind = "complex" if value.dtype.kind == "c" else value.dtype.name
        raise InputError(f"must be a real numeric matrix, got {kind}", file=file, field=key)
    return value.astype(float)


def _mat_vector(data: dict[str, Any], key: str, file: Path) -> np.ndarray | None:
    value = _mat_matrix(data, key, file)
    if value is not None and value.ndim > 1 and sorted(value.shape)[-2] > 1:
        raise InputError(f"must be a vector, got shape {value.shape}", file=file, field=key)
    return None if value is None else value.ravel()


def _mat_strings(data: dict[str, Any], key: str, file: Path) -> list[str] | None:
    """A cell array of strings or a (space-padded) char matrix as a list of str."""
    if key not in data:
        return None
    value = np.asarray(data[key])
    if value.dtype.kind == "U":
        return [str(row).rstrip() for row in value.ravel()]
    if value.dtype.kind != "O" or (value.ndim > 1 and sorted(value.shape)[-2] > 1):
        raise InputError(
            "must be a cell array (vector) of strings or a char matrix", file=file, field=key
        )
    strings = []
    for i, element in enumerate(value.ravel()):
        element = np.asarray(element)
        if element.dtype.kind != "U" or element.size > 1:
            raise InputError(f"entry {i} is not a string", file=file, field=key)
        strings.append(str(element.ravel()[0]) if element.size else "")
    return strings


def _mat_string(data: dict[str, Any], key: str, file: Path, *, default: str) -> str:
    strings = _mat_strings(data, key, file)
    if strings is None:
        return default
    if len(strings) > 1:
        raise InputError("must be a single string", file=file, field=key)
    return strings[0] if strings else ""
