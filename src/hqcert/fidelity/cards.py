"""Model fidelity against reference data: CS-FSTD(H) tests run test by test, as test cards.

A plan's ``fidelity`` entries name a tolerance test of ``requirements/cs-fstd-h.yaml``, the
reference data, the flight condition and the model configuration under test (e.g. without the
interference tables). Snapshot tests (trim) compare the trimmed model; time-history tests fly the
nominal input on the model, align the reference to it (time offset by cross-correlation of the
input, trim removed — both recorded) and compare the responses inside the tolerance bands.

eVTOL quantities (the mapping of the tolerance file's ``evtol_mapping``): the collective control
position of a fixed-pitch, variable-RPM vehicle is each rotor's throttle (one check per rotor,
full scale 100 %); torque is read as the mean rotor throttle (% of maximum speed).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from hqcert.axes import ATTITUDE_AXES
from hqcert.dynamics.simulate import simulate
from hqcert.dynamics.trim import TrimResult, trim
from hqcert.errors import InputError
from hqcert.fidelity.alignment import align
from hqcert.fidelity.bands import band, compare_snapshot, compare_time_history
from hqcert.fidelity.reference_data import (
    ReferenceData,
    load_reference,
    load_snapshots,
    reference_origin,
)
from hqcert.fidelity.tolerances import FstdTest
from hqcert.formatting import format_number
from hqcert.ftm.signals import step
from hqcert.model.load import Aircraft

#: snapshot data name (or prefix) -> (tolerance quantity, unit of the data)
SNAPSHOT_QUANTITIES = {
    "throttle_": ("collective_control_position", "%"),
    "pitch_attitude": ("pitch_attitude", "rad"),
    "bank_attitude": ("bank_attitude", "rad"),
    "mean_rotor_speed": ("torque", "%"),
}
#: time-history model signal -> (tolerance quantity, SI unit, check unit, SI -> check unit)
TIME_HISTORY_QUANTITIES = {
    "q": ("pitch_rate", "rad/s", "deg/s", np.degrees(1.0)),
    "theta": ("pitch_attitude_change", "rad", "deg", np.degrees(1.0)),
    "p": ("roll_rate", "rad/s", "deg/s", np.degrees(1.0)),
    "phi": ("roll_attitude_change", "rad", "deg", np.degrees(1.0)),
    "r": ("yaw_rate", "rad/s", "deg/s", np.degrees(1.0)),
    "psi": ("yaw_attitude_change", "rad", "deg", np.degrees(1.0)),
}


@dataclass(frozen=True)
class FidelityCheck:
    """One quantity of a test: the band, the verdict, the worst excursion and where.

    ``curves`` (time, model, reference, band in display units) draws the test card.
    """

    quantity: str
    signal: str
    unit: str
    passed: bool
    worst_excursion: float
    band: float
    worst_ratio: float
    worst_time_s: float | None
    rule: str
    curves: dict | None = field(default=None, repr=False)

    @classmethod
    def from_outcome(
        cls, check, signal: str, unit: str, outcome, curves: dict, time_offset_s: float = 0.0
    ) -> FidelityCheck:
        """The card row of a tolerance comparison (times shifted back by ``time_offset_s``)."""
        at = None if outcome.worst_time_s is None else outcome.worst_time_s + time_offset_s
        return cls(
            check.quantity,
            signal,
            unit,
            outcome.passed,
            outcome.worst_excursion,
            outcome.band,
            outcome.worst_ratio,
            at,
            _rule(check),
            curves,
        )

    def to_dict(self) -> dict:
        return {
            "quantity": self.quantity,
            "signal": self.signal,
            "unit": self.unit,
            "passed": self.passed,
            "worst_excursion": self.worst_excursion,
            "band": self.band,
            "worst_ratio": self.worst_ratio,
            "worst_time_s": self.worst_time_s,
            "rule": self.rule,
            "curves": self.curves,
        }


@dataclass(frozen=True)
class FidelityResult:
    """A CS-FSTD(H) test card.

    ``status`` is the status of the tolerances; ``origin`` and ``origin_description`` say where
    the reference data come from (:func:`~hqcert.fidelity.reference_data.reference_origin`): a
    card on ``synthetic`` data is never sourced evidence (``evidence`` says so).
    """

    id: str
    test_id: str
    test_name: str
    condition: str
    kind: str
    model_configuration: str
    status: str
    gate: bool
    checks: tuple[FidelityCheck, ...]
    alignment: dict | None
    reference_file: str
    origin: str | None = None
    origin_description: str | None = None

    @property
    def passed(self) -> bool:
        return all(c.passed for c in self.checks)

    @property
    def evidence(self) -> str:
        """What the card is as evidence: ``synthetic`` on synthetic reference data, otherwise
        the status of its tolerances."""
        return "synthetic" if self.origin == "synthetic" else self.status

    @property
    def worst(self) -> FidelityCheck:
        return max(self.checks, key=lambda c: c.worst_ratio)

    def summary_line(self) -> str:
        verdict = "PASS" if self.passed else "FAIL"
        gate = "" if self.gate else " (not gated)"
        w = self.worst
        origin = "" if self.origin is None else f" [{self.origin} reference]"
        return (
            f"{verdict}{gate} fidelity {self.id} ({self.test_id} {self.test_name}, "
            f"{self.model_configuration}): worst {w.signal} {format_number(w.worst_excursion)} "
            f"{w.unit} against ±{format_number(w.band)} ({100 * w.worst_ratio:.0f} % of the "
            f"band){origin}"
        )

    def to_dict(self) -> dict:
        return {
            "id": self.id,
            "test": self.test_id,
            "test_name": self.test_name,
            "condition": self.condition,
            "kind": self.kind,
            "model_configuration": self.model_configuration,
            "status": self.status,
            "gate": self.gate,
            "passed": self.passed,
            "reference": self.reference_file,
            "origin": self.origin,
            "origin_description": self.origin_description,
            "evidence": self.evidence,
            "checks": [c.to_dict() for c in self.checks],
            "alignment": self.alignment,
        }


def _rule(check) -> str:
    parts = []
    if check.abs is not None:
        parts.append(f"±{check.abs:g} {check.unit or ''}".strip())
    if check.rel is not None:
        parts.append(f"±{100 * check.rel:g} % of {check.rel_basis}")
    joiner = " or " if len(parts) == 2 else ""
    return joiner.join(parts) + (" (greater of)" if len(parts) == 2 else "")


def _snapshot_model_values(result: TrimResult) -> dict[str, float]:
    values = {
        f"throttle_{n}": float(v)
        for n, v in zip(result.rotor_names, result.rotor_throttle_pct, strict=True)
    }
    values["pitch_attitude"] = float(np.radians(result.theta_deg))
    values["bank_attitude"] = float(np.radians(result.phi_deg))
    values["mean_rotor_speed"] = float(np.mean(result.rotor_throttle_pct))
    return values


def _quantity_of(name: str) -> tuple[str, str]:
    for key, value in SNAPSHOT_QUANTITIES.items():
        if name == key or (key.endswith("_") and name.startswith(key)):
            return value
    raise InputError(
        f"snapshot value {name!r} has no eVTOL mapping; known: {', '.join(SNAPSHOT_QUANTITIES)}"
    )


def snapshot_test(
    spec,
    test: FstdTest,
    aircraft: Aircraft,
    result: TrimResult,
    reference_path: Path,
    configuration: str,
) -> FidelityResult:
    """Trim snapshot of the model against the reference snapshot (one check per value)."""
    snapshot = load_snapshots(reference_path)[0]
    model = _snapshot_model_values(result)
    checks = []
    for name, reference_value in snapshot.values.items():
        quantity, unit = _quantity_of(name)
        info = snapshot.info[name]
        if info.unit != unit:  # e.g. a throttle given in deg: a unit of another kind
            raise InputError(
                f"unit {info.source_unit!r} is not a unit of {quantity} (expected a unit of "
                f"{unit!r})",
                file=reference_path,
                field=f"snapshots.{snapshot.index}.units.{info.data_name}",
            )
        check = test.check(quantity)
        scale, shown = (np.degrees(1.0), "deg") if unit == "rad" else (1.0, unit)
        model_value, ref_value = scale * model[name], scale * reference_value  # check's unit
        width = band(
            check,
            reference_value=ref_value,
            full_scale=100.0 if unit == "%" else None,
            engineering_reference=spec.engineering_reference,
        )
        outcome = compare_snapshot(model_value, ref_value, width)
        curves = {"model": model_value, "reference": ref_value}
        checks.append(FidelityCheck.from_outcome(check, name, shown, outcome, curves))
    return FidelityResult(
        spec.id,
        test.id,
        test.name,
        spec.condition,
        "snapshot",
        configuration,
        test.status,
        spec.gate,
        tuple(checks),
        None,
        reference_path.name,
    )


def time_history_units(spec) -> dict[str, str]:
    """SI unit of every model signal a time-history entry compares, and of its input (%)."""
    return {s: TIME_HISTORY_QUANTITIES[s][1] for s in spec.signals} | {spec.input.name: "%"}


def time_history_test(
    spec,
    test: FstdTest,
    aircraft: Aircraft,
    result: TrimResult,
    reference_path: Path | ReferenceData,
    configuration: str,
) -> FidelityResult:
    """Fly the nominal input on the model, align the reference to it, compare each signal.

    ``reference_path`` is a CSV or MATLAB file (:func:`load_reference`) or loaded reference data
    with the model units of :func:`time_history_units` (e.g. read from a flight log by
    :func:`hqcert.flightdata.fidelity.time_history_reference`).
    """
    signals = [s for s in spec.signals]
    if isinstance(reference_path, ReferenceData):
        reference = reference_path
        reference_path = Path(reference.file)
    else:
        reference = load_reference(reference_path, units=time_history_units(spec))
    t = np.arange(0.0, spec.input.duration_s, 0.005)
    nominal = step(t, spec.input.amplitude_pct, start_s=spec.input.start_s)
    frame = simulate(aircraft, result, t, {spec.input.name: nominal}).dataframe()
    aligned = align(
        reference, frame, signals=[*signals, spec.input.name], offset_signal=spec.input.name
    )
    start = spec.input.start_s
    keep = aligned.time_s >= start
    checks = []
    for name in signals:
        quantity, _, shown, scale = TIME_HISTORY_QUANTITIES[name]
        check = test.check(quantity)
        ref = scale * aligned.reference[name][keep]  # in the check's unit
        model = scale * aligned.model[name][keep]
        width = band(check, reference_value=ref, engineering_reference=spec.engineering_reference)
        outcome = compare_time_history(aligned.time_s[keep] - start, model, ref, width)
        curves = {
            "time_s": aligned.time_s[keep].tolist(),
            "model": model.tolist(),
            "reference": ref.tolist(),
            "band": np.broadcast_to(width, ref.shape).tolist(),
        }
        checks.append(
            FidelityCheck.from_outcome(check, name, shown, outcome, curves, time_offset_s=start)
        )
    return FidelityResult(
        spec.id,
        test.id,
        test.name,
        spec.condition,
        "time_history",
        configuration,
        test.status,
        spec.gate,
        tuple(checks),
        aligned.record.to_dict(),
        reference_path.name,
    )


#: acceptable Tischler cost (fidelity.md, provisional): J_avg <= 100
COST_ACCEPTABLE = 100.0


@dataclass(frozen=True, eq=False)
class FrequencyReference:
    """A reference (identified) frequency response for a frequency-response card.

    Attributes
    ----------
    omega_rad_s : numpy.ndarray
        Frequencies, positive and increasing [rad/s].
    gain_db, phase_deg : numpy.ndarray
        Gain [dB] and continuous phase [deg] of the attitude response to the pilot input.
    coherence : numpy.ndarray
        Coherence γ² [-] (weights the cost, defines the compared band).
    name : str
        Where it came from (file names), shown on the card.
    origin : dict or None
        How it was obtained (e.g. identification settings and records), JSON-able.
    """

    omega_rad_s: np.ndarray
    gain_db: np.ndarray
    phase_deg: np.ndarray
    coherence: np.ndarray
    name: str
    origin: dict | None = None


def load_frequency_reference(path: Path) -> FrequencyReference:
    """Reference frequency response: CSV columns ``omega_rad_s``, ``gain_db``, ``phase_deg``,
    ``coherence`` (an identified response written out, e.g. by ``hqcert identify --csv``)."""
    from hqcert.model.files import read_csv_table

    frame = read_csv_table(path, columns=["omega_rad_s", "gain_db", "phase_deg", "coherence"])
    omega = frame["omega_rad_s"].to_numpy()
    if np.any(np.diff(omega) <= 0) or omega[0] <= 0:
        raise InputError(
            "omega_rad_s must be positive and strictly increasing", file=path, field="omega_rad_s"
        )
    columns = {k: frame[k].to_numpy() for k in ("gain_db", "phase_deg", "coherence")}
    return FrequencyReference(omega, **columns, name=path.name)


def frequency_test(
    spec,
    aircraft: Aircraft,
    result: TrimResult,
    reference: Path | FrequencyReference,
    configuration: str,
) -> FidelityResult:
    """Mismatch of the linearised model's exact response against a reference (identified)
    frequency response: Tischler cost J with coherence weighting, and the MUAD envelopes.

    ``reference`` is a CSV file (:func:`load_frequency_reference`) or a loaded response (e.g.
    identified from flight logs by :func:`hqcert.flightdata.fidelity.frequency_reference`).
    """
    from hqcert.dynamics.linearize import linearize_closed_loop
    from hqcert.fidelity.frequency import mismatch_cost, muad_check

    ref = (
        reference
        if isinstance(reference, FrequencyReference)
        else load_frequency_reference(reference)
    )
    output, pilot = ATTITUDE_AXES[spec.axis]
    omega = ref.omega_rad_s
    model = linearize_closed_loop(aircraft, result).siso_response(output, pilot)(omega)
    response = 10 ** (ref.gain_db / 20) * np.exp(1j * np.radians(ref.phase_deg))
    cost = mismatch_cost(omega, model, response, ref.coherence)
    coherent = (omega >= cost.band_rad_s[0]) & (omega <= cost.band_rad_s[1])
    muad = muad_check(omega[coherent], model[coherent] / response[coherent])
    curves = {
        "omega_rad_s": omega.tolist(),
        "reference_gain_db": ref.gain_db.tolist(),
        "reference_phase_deg": ref.phase_deg.tolist(),
        "model_gain_db": (20 * np.log10(np.abs(model))).tolist(),
        "model_phase_deg": (ref.phase_deg + np.degrees(np.angle(model / response))).tolist(),
    }
    outside = int(np.count_nonzero(~muad.inside))
    checks = (
        FidelityCheck(
            "mismatch_cost",
            f"J ({spec.axis})",
            "-",
            cost.cost <= COST_ACCEPTABLE,
            cost.cost,
            COST_ACCEPTABLE,
            cost.cost / COST_ACCEPTABLE,
            None,
            f"J <= {COST_ACCEPTABLE:g} acceptable ({cost.verdict}; provisional)",
            curves,
        ),
        FidelityCheck(
            "muad",
            f"MUAD ({spec.axis})",
            "frequencies",
            outside == 0,
            float(outside),
            0.0,
            outside / max(len(muad.inside), 1),
            None,
            "mismatch inside the MUAD envelopes (coefficients provisional)",
        ),
    )
    return FidelityResult(
        spec.id,
        "frequency",
        f"{spec.axis} frequency response",
        spec.condition,
        "frequency_response",
        configuration,
        "provisional",
        spec.gate,
        checks,
        {"band_rad_s": list(cost.band_rad_s), "n_points": len(cost.omega_rad_s)}
        | ({} if ref.origin is None else {"reference_origin": ref.origin}),
        ref.name,
    )


def run_fidelity(
    spec,
    test: FstdTest | None,
    aircraft: Aircraft,
    condition,
    plan_folder: Path,
    reference: FrequencyReference | ReferenceData | None = None,
) -> FidelityResult:
    """Run one fidelity entry of a plan at its flight condition.

    ``reference``: the reference frequency response or time histories when they are not read
    from the entry's ``reference`` file (read from flight logs).
    """
    trim_condition = condition.trim_condition()
    interference = spec.interference
    if interference is not None:
        trim_condition = type(trim_condition)(
            **{**trim_condition.__dict__, "interference": interference}
        )
    result = trim(aircraft, trim_condition)
    configuration = f"model with interference {'on' if result.interference else 'off'}"
    reference_path = (plan_folder / spec.reference).resolve()
    origin = reference_origin(reference_path)
    given = reference_path if reference is None else reference
    if spec.kind == "frequency_response":
        card = frequency_test(spec, aircraft, result, given, configuration)
    elif spec.kind == "time_history":
        card = time_history_test(spec, test, aircraft, result, given, configuration)
    else:
        card = snapshot_test(spec, test, aircraft, result, reference_path, configuration)
    return replace(card, origin=origin.origin, origin_description=origin.description)
