"""CSV tables in the model-file format, with uncertainty columns, and uncertainty entries.

- Coefficient tables (``models/<vehicle>/tables/<surface>.csv`` format): ``alpha_deg, cl, cd,
  cm`` plus ``cl_std, cd_std, cm_std`` (standard errors of the means); β sweeps ``beta_deg,
  cy, croll, cn`` and their ``_std``. Extra numeric columns are accepted by the model loader.
- Derivative tables: one row per derivative, ``parameter`` (the model's field name, e.g.
  ``cm_q_per_rad``), ``path`` (the address in ``aircraft.yaml`` for the uncertainty
  specification, when the surface is given), ``value, std, ci_low, ci_high, confidence, dof,
  unit, method, note, source``.
- Interference tables (``interference_tail.csv``, ``interference_wing.csv``,
  ``interference_rotors.csv``, long format over ``alpha_deg`` × ``airspeed_m_s`` like the
  model's) with ``_std`` columns, and ``throttle_corrections.csv``.
- :func:`uncertainty_parameters`: entries in the form of the uncertainty specification's
  ``parameters`` list (normal distributions: table breakpoints as offsets with mean 0,
  derivatives with their value as mean).

Every file is written atomically; a ``#`` comment line at the top says where it came from.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from hqcert.aerodata.estimates import DerivativeEstimate
from hqcert.aerodata.interference import InterferenceResult
from hqcert.aerodata.static import SlopeEstimate, StaticDerivatives
from hqcert.atomic import write_text_atomic

#: model fields of a surface, by derivative name
MODEL_FIELDS = {
    "cl_q_per_rad": "dynamic",
    "cm_q_per_rad": "dynamic",
    "cl_alphadot_per_rad": "dynamic",
    "cm_alphadot_per_rad": "dynamic",
    "cy_beta_per_rad": "lateral",
    "croll_beta_per_rad": "lateral",
    "cn_beta_per_rad": "lateral",
}


def _number(value) -> str:
    if value is None:
        return ""
    return f"{float(value):.10g}"


def _text(value) -> str:
    text = "" if value is None else str(value)
    if any(ch in text for ch in ',"\n'):
        text = '"' + text.replace('"', '""') + '"'
    return text


def _write(path, comment: str, header: Sequence[str], rows: Sequence[Sequence[str]]) -> Path:
    lines = [f"# {comment}", ",".join(header), *(",".join(row) for row in rows)]
    return write_text_atomic(path, "\n".join(lines) + "\n")


def write_coefficient_table(
    path: str | Path, result: StaticDerivatives, comment: str | None = None
) -> Path:
    """Write the sweep's coefficient table with standard-error columns (model format)."""
    names = result.coefficients
    header = [f"{result.variable}_deg", *names, *(f"{c}_std" for c in names)]
    rows = [
        [
            _number(a),
            *(_number(result.table[c][i]) for c in names),
            *(_number(result.table_std[c][i]) for c in names),
        ]
        for i, a in enumerate(result.angle_deg)
    ]
    note = comment or (
        f"hqcert.aerodata static sweep of {result.component or 'the component'}: window means "
        f"of {len(result.angle_deg)} runs; *_std = batch-means standard error (1 sigma)"
    )
    return _write(path, note, header, rows)


def derivative_rows(
    estimates: Sequence[DerivativeEstimate | SlopeEstimate],
    *,
    surface: str | None = None,
    source: str = "",
) -> list[dict]:
    """Uniform rows (dicts) for :func:`write_derivative_table`."""
    rows = []
    for e in estimates:
        if isinstance(e, SlopeEstimate):
            row = {
                "parameter": e.name,
                "value": e.value_per_rad,
                "std": e.std_per_rad,
                "ci_low": e.ci_low_per_rad,
                "ci_high": e.ci_high_per_rad,
                "confidence": e.confidence,
                "dof": e.dof,
                "unit": "1/rad",
                "method": e.method,
                "note": f"at {e.at_deg:g} deg over {e.range_deg[0]:g}…{e.range_deg[1]:g} deg",
            }
        else:
            row = {
                "parameter": e.name,
                "value": e.value,
                "std": e.std,
                "ci_low": e.ci_low,
                "ci_high": e.ci_high,
                "confidence": e.confidence,
                "dof": e.dof,
                "unit": e.unit,
                "method": e.method,
                "note": "; ".join(x for x in (e.note, e.reason) if x),
            }
        group = MODEL_FIELDS.get(row["parameter"])
        row["path"] = f"surfaces.{surface}.{group}.{row['parameter']}" if surface and group else ""
        row["source"] = source
        rows.append(row)
    return rows


DERIVATIVE_COLUMNS = (
    "parameter",
    "path",
    "value",
    "std",
    "ci_low",
    "ci_high",
    "confidence",
    "dof",
    "unit",
    "method",
    "note",
    "source",
)


def write_derivative_table(
    path: str | Path,
    rows: Sequence[dict],
    comment: str = "hqcert.aerodata derivatives; std = 1 sigma",
) -> Path:
    """Write derivative rows (see :func:`derivative_rows`)."""
    numeric = {"value", "std", "ci_low", "ci_high", "confidence", "dof"}
    body = [
        [_number(r.get(c)) if c in numeric else _text(r.get(c)) for c in DERIVATIVE_COLUMNS]
        for r in rows
    ]
    return _write(path, comment, DERIVATIVE_COLUMNS, body)


def write_interference_tables(
    folder: str | Path, results: Sequence[InterferenceResult], rotor_names: Sequence[str]
) -> list[Path]:
    """Write ``interference_tail.csv``, ``interference_wing.csv``, ``interference_rotors.csv``
    (model format plus ``_std`` columns; one row per flight condition, sorted by α then
    airspeed; a table only when its offsets were measured) and ``throttle_corrections.csv``."""
    target = Path(folder)
    ordered = sorted(results, key=lambda r: (r.alpha_deg, r.speed_m_s))
    written = []
    source = "hqcert.aerodata interference (with rotors − without); *_std = 1 sigma"
    if any(r.tail_delta_lift_n for r in ordered):
        rows = [
            [
                _number(r.alpha_deg),
                _number(r.speed_m_s),
                _number(r.tail_delta_lift_n.value),
                _number(r.tail_delta_moment_nm.value),
                _number(r.tail_delta_lift_n.std),
                _number(r.tail_delta_moment_nm.std),
            ]
            for r in ordered
            if r.tail_delta_lift_n
        ]
        written.append(
            _write(
                target / "interference_tail.csv",
                source,
                [
                    "alpha_deg",
                    "airspeed_m_s",
                    "delta_lift_n",
                    "delta_moment_nm",
                    "delta_lift_n_std",
                    "delta_moment_nm_std",
                ],
                rows,
            )
        )
    if any(r.wing_delta_lift_n for r in ordered):
        rows = [
            [
                _number(r.alpha_deg),
                _number(r.speed_m_s),
                _number(r.wing_delta_lift_n.value),
                _number(r.wing_delta_lift_n.std),
            ]
            for r in ordered
            if r.wing_delta_lift_n
        ]
        written.append(
            _write(
                target / "interference_wing.csv",
                source,
                ["alpha_deg", "airspeed_m_s", "delta_lift_n", "delta_lift_n_std"],
                rows,
            )
        )
    if any(r.rotor_delta_thrust for r in ordered):
        header = [
            "alpha_deg",
            "airspeed_m_s",
            *(f"delta_thrust_{n}_n" for n in rotor_names),
            *(f"delta_thrust_{n}_n_std" for n in rotor_names),
        ]
        rows = []
        for r in ordered:
            offsets = [r.rotor_delta_thrust.get(n) for n in rotor_names]
            rows.append(
                [
                    _number(r.alpha_deg),
                    _number(r.speed_m_s),
                    *(_number(o.value if o else 0.0) for o in offsets),
                    *(_number(o.std if o else 0.0) for o in offsets),
                ]
            )
        written.append(
            _write(
                target / "interference_rotors.csv",
                source + "; rotors without runs are 0",
                header,
                rows,
            )
        )
    header = [
        "alpha_deg",
        "airspeed_m_s",
        "rotor",
        "delta_thrust_n",
        "required_delta_thrust_n",
        "required_delta_thrust_std_n",
        "thrust_per_pct_n",
        "throttle_correction_pct",
        "throttle_correction_std_pct",
        "ci_low_pct",
        "ci_high_pct",
        "tolerance_pct",
        "verdict",
    ]
    rows = [
        [
            _number(r.alpha_deg),
            _number(r.speed_m_s),
            _text(c.rotor),
            _number(c.delta_thrust_n),
            _number(c.required_delta_thrust_n),
            _number(c.required_delta_thrust_std_n),
            _number(c.thrust_per_pct_n),
            _number(c.throttle_correction_pct),
            _number(c.throttle_correction_std_pct),
            _number(c.ci_low_pct),
            _number(c.ci_high_pct),
            _number(r.tolerance_pct),
            c.verdict,
        ]
        for r in ordered
        for c in r.corrections
    ]
    written.append(
        _write(
            target / "throttle_corrections.csv",
            "hqcert.aerodata throttle corrections restoring the isolated trim",
            header,
            rows,
        )
    )
    return written


def uncertainty_parameters(
    *,
    static: StaticDerivatives | None = None,
    derivatives: Sequence[DerivativeEstimate] = (),
    surface: str,
) -> list[dict]:
    """Entries for the ``parameters`` list of an uncertainty specification.

    Table breakpoints: ``surfaces.<surface>.table.<c>[alpha_deg=<a>]`` normal with mean 0 and
    the standard error as ``std``; derivatives that are model fields:
    ``surfaces.<surface>.<dynamic|lateral>.<name>`` normal with the estimate as mean.
    Zero standard errors are left out (a normal needs std > 0).
    """
    entries = []
    if static is not None:
        for c in static.coefficients:
            for angle, std in zip(static.angle_deg, static.table_std[c], strict=True):
                key = f"{static.variable}_deg={angle:g}"
                if std > 0:
                    entries.append(
                        {
                            "path": f"surfaces.{surface}.table.{c}[{key}]",
                            "distribution": "normal",
                            "mean": 0.0,
                            "std": float(std),
                            "note": "standard error of the window mean (hqcert.aerodata)",
                        }
                    )
    for e in derivatives:
        group = MODEL_FIELDS.get(e.name)
        if group and e.std:
            entries.append(
                {
                    "path": f"surfaces.{surface}.{group}.{e.name}",
                    "distribution": "normal",
                    "mean": float(e.value),
                    "std": float(e.std),
                    "note": "; ".join(x for x in (e.method, e.note) if x),
                }
            )
    return entries


def write_uncertainty_parameters(path: str | Path, entries: Sequence[dict]) -> Path:
    """Write ``{"parameters": entries}`` as YAML (to merge into an uncertainty file)."""
    import yaml

    return write_text_atomic(
        path, yaml.safe_dump({"parameters": list(entries)}, sort_keys=False, allow_unicode=True)
    )
