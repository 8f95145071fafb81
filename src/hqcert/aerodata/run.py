"""Run descriptions: the flow condition, reference geometry and imposed motion of a load file.

A run description is a YAML mapping with the fields of :class:`RunDescription`. A *run set*
(the sidecar of a folder of load files) has ``defaults`` (fields shared by every run) and
``runs`` (one entry per load file, its ``file`` relative to the YAML file plus the fields that
differ, e.g. the motion)::

    defaults:
      speed_m_s: 6.0
      density_kg_m3: 1.225
      area_m2: 0.78
      chord_m: 0.26
      span_m: 3.0
      moment_ref_m: [0.065, 0.0, 0.0]
    runs:
      - {file: alpha_-4.dat, motion: {kind: steady, alpha_deg: -4}}
      - {file: pitch_1hz.dat, motion: {kind: pitch, alpha0_deg: 2, amplitude_deg: 2,
                                       frequency_hz: 1.0}}

Axes and angles
---------------
``axes`` names the axes of the load file: ``x_aft_z_up`` (DUST: x downstream, y right, z up)
or ``x_forward_z_down`` (flight-mechanics body axes). Loads are turned to the base frame with
the file's frame rotation; lift and drag are resolved normal and along the undisturbed
freestream, which is the base x axis (``wind_axes: base``, the geometry is rotated by α) or the
base x axis tilted by the run's α (``wind_axes: tilted_freestream``, the freestream is
rotated). Pitch oscillation: ``α(t) = α0 + α_A sin(2π f t + φ)``, pitch rate q = α̇. Plunge:
vertical position ``z(t) = z_A sin(2π f t + φ)`` (up), so ``α(t) = α0 − atan(ż/U)`` and q = 0.
"""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Annotated, Literal

import numpy as np
import pydantic
from pydantic import Field

from hqcert.errors import InputError
from hqcert.reading import read_yaml
from hqcert.schema import FileSchema

PositiveFloat = Annotated[float, Field(gt=0, allow_inf_nan=False)]
NonNegativeFloat = Annotated[float, Field(ge=0, allow_inf_nan=False)]
FiniteFloat = Annotated[float, Field(allow_inf_nan=False)]
Vector3 = tuple[FiniteFloat, FiniteFloat, FiniteFloat]


class SteadyMotion(FileSchema):
    """A steady run at fixed angles of attack and sideslip [deg]."""

    kind: Literal["steady"] = "steady"
    alpha_deg: FiniteFloat = 0.0
    beta_deg: FiniteFloat = 0.0


class PitchOscillation(FileSchema):
    """Forced sinusoidal pitching ``α = α0 + α_A sin(2π f t + φ)`` about the moment reference
    point.

    Parameters
    ----------
    alpha0_deg : float
        Mean angle of attack [deg].
    amplitude_deg : float
        Amplitude α_A [deg].
    frequency_hz : float
        Oscillation frequency f [Hz].
    phase_deg : float
        Phase φ [deg] at t = 0.
    """

    kind: Literal["pitch"] = "pitch"
    alpha0_deg: FiniteFloat
    amplitude_deg: PositiveFloat
    frequency_hz: PositiveFloat
    phase_deg: FiniteFloat = 0.0
    beta_deg: FiniteFloat = 0.0


class PlungeOscillation(FileSchema):
    """Forced sinusoidal plunge ``z = z_A sin(2π f t + φ)`` (z up) at a fixed pitch attitude.

    Parameters
    ----------
    alpha0_deg : float
        Mean (geometric) angle of attack [deg].
    amplitude_m : float
        Plunge amplitude z_A [m].
    frequency_hz : float
        Oscillation frequency [Hz].
    phase_deg : float
        Phase φ [deg] at t = 0.
    """

    kind: Literal["plunge"] = "plunge"
    alpha0_deg: FiniteFloat
    amplitude_m: PositiveFloat
    frequency_hz: PositiveFloat
    phase_deg: FiniteFloat = 0.0
    beta_deg: FiniteFloat = 0.0


Motion = Annotated[SteadyMotion | PitchOscillation | PlungeOscillation, Field(discriminator="kind")]


class RunDescription(FileSchema):
    """What a load file is: flow, reference geometry, imposed motion, what it measures.

    Parameters
    ----------
    speed_m_s : float
        Freestream speed U∞ [m/s].
    density_kg_m3 : float
        Air density ρ [kg/m^3].
    area_m2, chord_m, span_m : float
        Reference area S [m^2], chord c [m] and span b [m] of the coefficients.
    moment_ref_m : (float, float, float)
        Moment reference point [m], in reference-frame coordinates relative to the frame
        origin (a body-fixed point for a moving frame), e.g. the 25 % chord point or the CG.
    axes : {"x_aft_z_up", "x_forward_z_down"}
        Axes of the load file.
    wind_axes : {"base", "tilted_freestream"}
        Freestream along the base x axis, or tilted by the run's (mean) α.
    motion : SteadyMotion, PitchOscillation or PlungeOscillation
        The imposed motion (``kind`` selects it).
    analysis_start_s : float, optional
        Earliest time used by the analyses [s] (e.g. after the wake has developed).
    rotor_speed_rad_s : float, optional
        Rotor speed [rad/s]; harmonics are then labelled per revolution.
    component : str, optional
        What the file measures (``wing``, ``tail``, a rotor name, …).
    configuration : {"with_rotors", "without_rotors"}, optional
        For interference studies.
    file : str, optional
        The load file (in a run set: relative to the YAML file).
    """

    speed_m_s: PositiveFloat
    density_kg_m3: PositiveFloat
    area_m2: PositiveFloat
    chord_m: PositiveFloat
    span_m: PositiveFloat
    moment_ref_m: Vector3 = (0.0, 0.0, 0.0)
    axes: Literal["x_aft_z_up", "x_forward_z_down"] = "x_aft_z_up"
    wind_axes: Literal["base", "tilted_freestream"] = "base"
    motion: Motion = SteadyMotion()
    analysis_start_s: NonNegativeFloat | None = None
    rotor_speed_rad_s: PositiveFloat | None = None
    component: str | None = None
    configuration: Literal["with_rotors", "without_rotors"] | None = None
    file: str | None = None

    # ------------------------------------------------------------------ derived quantities
    @property
    def dynamic_pressure_pa(self) -> float:
        """q∞ = ½ ρ U∞² [Pa]."""
        return 0.5 * self.density_kg_m3 * self.speed_m_s**2

    @property
    def is_oscillation(self) -> bool:
        return self.motion.kind in ("pitch", "plunge")

    @property
    def omega_rad_s(self) -> float:
        """Circular frequency of the oscillation [rad/s] (0 for a steady run)."""
        return 2.0 * np.pi * self.motion.frequency_hz if self.is_oscillation else 0.0

    @property
    def reduced_frequency(self) -> float:
        """k = ω c / (2 U∞) (0 for a steady run)."""
        return self.omega_rad_s * self.chord_m / (2.0 * self.speed_m_s)

    @property
    def alpha0_deg(self) -> float:
        """Steady or mean angle of attack [deg]."""
        m = self.motion
        return m.alpha_deg if m.kind == "steady" else m.alpha0_deg

    @property
    def alpha_amplitude_deg(self) -> float:
        """Amplitude of the α oscillation [deg] (plunge: atan(z_A ω / U∞)); 0 when steady."""
        m = self.motion
        if m.kind == "pitch":
            return m.amplitude_deg
        if m.kind == "plunge":
            return float(np.degrees(np.arctan(m.amplitude_m * self.omega_rad_s / self.speed_m_s)))
        return 0.0

    @property
    def period_s(self) -> float | None:
        return 1.0 / self.motion.frequency_hz if self.is_oscillation else None

    def phase_rad(self, t_s: np.ndarray) -> np.ndarray:
        """Phase θ(t) of the α oscillation, α − α0 ∝ sin θ: θ = ω t + φ (pitch),
        ω t + φ − π/2 (plunge)."""
        m = self.motion
        offset = -0.5 * np.pi if m.kind == "plunge" else 0.0
        return self.omega_rad_s * np.asarray(t_s) + np.radians(m.phase_deg) + offset

    def alpha_rad(self, t_s: np.ndarray) -> np.ndarray:
        """Angle of attack α(t) [rad]."""
        t = np.asarray(t_s, dtype=float)
        m = self.motion
        if m.kind == "steady":
            return np.full_like(t, np.radians(m.alpha_deg))
        w, phase = self.omega_rad_s, np.radians(m.phase_deg)
        if m.kind == "pitch":
            return np.radians(m.alpha0_deg) + np.radians(m.amplitude_deg) * np.sin(w * t + phase)
        z_dot = m.amplitude_m * w * np.cos(w * t + phase)
        return np.radians(m.alpha0_deg) - np.arctan(z_dot / self.speed_m_s)

    def alpha_dot_rad_s(self, t_s: np.ndarray) -> np.ndarray:
        """Rate of change of the angle of attack α̇(t) [rad/s]."""
        t = np.asarray(t_s, dtype=float)
        m = self.motion
        if m.kind == "steady":
            return np.zeros_like(t)
        w, phase = self.omega_rad_s, np.radians(m.phase_deg)
        if m.kind == "pitch":
            return np.radians(m.amplitude_deg) * w * np.cos(w * t + phase)
        ratio = m.amplitude_m * w * np.cos(w * t + phase) / self.speed_m_s
        ratio_dot = -m.amplitude_m * w**2 * np.sin(w * t + phase) / self.speed_m_s
        return -ratio_dot / (1.0 + ratio**2)

    def pitch_rate_rad_s(self, t_s: np.ndarray) -> np.ndarray:
        """Pitch rate q(t) [rad/s] (α̇ for pitching, 0 for plunge and steady runs)."""
        if self.motion.kind == "pitch":
            return self.alpha_dot_rad_s(t_s)
        return np.zeros_like(np.asarray(t_s, dtype=float))

    def wind_tilt_rad(self) -> float:
        """Angle of the freestream from the base x axis [rad] (``tilted_freestream``: α0)."""
        return float(np.radians(self.alpha0_deg)) if self.wind_axes == "tilted_freestream" else 0.0

    def describe(self) -> str:
        """One-line summary of the motion."""
        m = self.motion
        if m.kind == "steady":
            return f"steady α = {m.alpha_deg:g} deg, β = {m.beta_deg:g} deg"
        if m.kind == "pitch":
            return (
                f"pitch α0 = {m.alpha0_deg:g} deg, α_A = {m.amplitude_deg:g} deg, "
                f"f = {m.frequency_hz:g} Hz (k = {self.reduced_frequency:.4f})"
            )
        return (
            f"plunge α0 = {m.alpha0_deg:g} deg, z_A = {m.amplitude_m:g} m, "
            f"f = {m.frequency_hz:g} Hz (k = {self.reduced_frequency:.4f})"
        )


def _validation_error(exc: pydantic.ValidationError, file, prefix: str = "") -> InputError:
    first = exc.errors()[0]
    field = ".".join(str(p) for p in (*([prefix] if prefix else []), *first["loc"])) or None
    message = "unknown key" if first["type"] == "extra_forbidden" else first["msg"]
    extra = f" (and {exc.error_count() - 1} more errors)" if exc.error_count() > 1 else ""
    return InputError(message + extra, file=file, field=field)


def run_description(data: dict, *, file: str | Path | None = None, field: str = ""):
    """Validate a mapping as a :class:`RunDescription` (InputError naming file and field)."""
    if not isinstance(data, dict):
        raise InputError(
            f"expected a mapping, got {type(data).__name__}", file=file, field=field or None
        )
    try:
        return RunDescription.model_validate(data)
    except pydantic.ValidationError as exc:
        raise _validation_error(exc, file, field) from None


def _merge(base: dict, override: dict) -> dict:
    merged = copy.deepcopy(base)
    for key, value in override.items():
        merged[key] = copy.deepcopy(value)  # nested mappings (motion) are replaced whole
    return merged


def load_run_set(path: str | Path) -> dict[Path, RunDescription]:
    """Read a run description YAML: a run set (``defaults`` + ``runs``) or a single run.

    Parameters
    ----------
    path : path-like
        The YAML file.

    Returns
    -------
    dict of pathlib.Path to RunDescription
        Keyed by the resolved load-file path (relative ``file`` entries are relative to the
        YAML file's folder). A single run without ``file`` is keyed by ``Path("")``.

    Raises
    ------
    InputError
        Malformed YAML, unknown or invalid fields (named ``runs.<i>.<field>``), a run without
        ``file``, a file listed twice.
    """
    file = Path(path)
    data = read_yaml(file, "run description")
    if not isinstance(data, dict):
        raise InputError("expected a mapping at the top level", file=file)
    folder = file.resolve().parent
    if "runs" not in data:
        run = run_description(data, file=file)
        key = Path("") if run.file is None else (folder / run.file).resolve()
        return {key: run}
    unknown = sorted(set(data) - {"defaults", "runs"})
    if unknown:
        raise InputError(
            "unknown key (a run set has 'defaults' and 'runs')", file=file, field=unknown[0]
        )
    defaults = data.get("defaults") or {}
    if not isinstance(defaults, dict):
        raise InputError("expected a mapping", file=file, field="defaults")
    runs = data["runs"]
    if not isinstance(runs, list) or not runs:
        raise InputError("expected a non-empty list of runs", file=file, field="runs")
    result: dict[Path, RunDescription] = {}
    for i, entry in enumerate(runs):
        if not isinstance(entry, dict):
            raise InputError("expected a mapping", file=file, field=f"runs.{i}")
        if not entry.get("file"):
            raise InputError("every run needs 'file'", file=file, field=f"runs.{i}.file")
        run = run_description(_merge(defaults, entry), file=file, field=f"runs.{i}")
        key = (folder / run.file).resolve()
        if key in result:
            raise InputError(f"file {run.file!r} listed twice", file=file, field=f"runs.{i}.file")
        result[key] = run
    return result


def check_run_matches(history, run: RunDescription, *, min_periods: float = 2.0) -> None:
    """Refuse a load history that does not fit its run description.

    Checks the record length against the analysis start and (oscillations) the period, and a
    moving reference frame against the imposed motion: a rotating frame must rotate by the
    described pitch oscillation (amplitude within 2 % + 0.01 deg, phase within 2 deg); a
    steady or plunge run must not rotate.

    Raises
    ------
    InputError
        With the file named and what does not match.
    """
    where = history.source or None
    start = run.analysis_start_s or history.t_s[0]
    if start >= history.t_s[-1]:
        raise InputError(
            f"analysis_start_s = {start:g} s is beyond the record's end ({history.t_s[-1]:g} s)",
            file=where,
            field="analysis_start_s",
        )
    if run.is_oscillation:
        span = history.t_s[-1] - max(start, history.t_s[0])
        periods = span * run.motion.frequency_hz
        if periods < min_periods:
            raise InputError(
                f"the record after the analysis start holds {periods:.2f} oscillation periods "
                f"of {run.period_s:g} s; at least {min_periods:g} are needed",
                file=where,
                field="motion.frequency_hz",
            )
    pitch = history.frame_pitch_rad()
    swing = float(np.ptp(pitch))
    if run.motion.kind != "pitch":
        if swing > 1e-6:
            raise InputError(
                f"the reference frame rotates by {np.degrees(swing):.3g} deg but the run "
                f"description says {run.motion.kind}",
                file=where,
                field="motion.kind",
            )
        return
    if swing <= 1e-9:
        return  # loads written in a fixed frame: nothing to compare
    theta = run.phase_rad(history.t_s)
    design = np.column_stack([np.ones_like(theta), np.sin(theta), np.cos(theta)])
    coef, *_ = np.linalg.lstsq(design, pitch, rcond=None)
    amplitude = float(np.hypot(coef[1], coef[2]))
    phase_error = float(np.degrees(np.arctan2(coef[2], coef[1])))
    expected = np.radians(run.motion.amplitude_deg)
    if abs(amplitude - expected) > 0.02 * expected + np.radians(0.01) or abs(phase_error) > 2.0:
        raise InputError(
            f"the reference frame pitches by {np.degrees(amplitude):.4g} deg amplitude with a "
            f"phase offset of {phase_error:.3g} deg, the run description says "
            f"{run.motion.amplitude_deg:g} deg at {run.motion.frequency_hz:g} Hz, phase "
            f"{run.motion.phase_deg:g} deg",
            file=where,
            field="motion",
        )
