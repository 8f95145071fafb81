"""Synthetic load histories from a known aerodynamic model (the truth the extraction must find).

The model (:class:`SyntheticAero`) has piecewise-linear quasi-steady coefficients with a stall
break, a drag polar, linear sideslip derivatives and rate derivatives, and a first-order
unsteady lag: the static (circulatory) part of CL, CD and Cm responds to the quasi-steady
value through ``1/(T s + 1)`` with ``T = τ̂ c/(2 U∞)`` (τ̂ nondimensional, in half-chord travel
times, Wagner/Theodorsen-like)::

    C(t) = lag_T[C_static(α(t))] + C_q q̂ + C_α̇ α̇̂,    q̂ = q c/(2U∞),  α̇̂ = α̇ c/(2U∞)

For α = α0 + α_A sin ωt inside the linear range the response is again sinusoidal and the
equivalent in-phase and out-of-phase derivatives at reduced frequency k = ωc/(2U∞) are, in
closed form (:func:`equivalent_derivatives`)::

    C_α,eq(k)      = C_α / (1 + k² τ̂²)
    C_q,eq(k)      = C_q + C_α̇ − C_α τ̂ / (1 + k² τ̂²)     (pitch: q̂ = α̇̂)
    C_α̇,eq(k)     = C_α̇ − C_α τ̂ / (1 + k² τ̂²)           (plunge: q̂ = 0)

so with τ̂ > 0 the dynamic derivatives depend on k (quasi-steady limit τ̂ = 0: no dependence).

Disturbances (:class:`Disturbances`): a wake-development start transient, AR(1) noise on each
load, rotor harmonics at multiples of the rotor frequency, a linear drift (an unconverged run)
and spikes (unconverged samples). All randomness comes from the ``numpy.random.Generator``
passed in.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy import signal

from hqcert.aerodata.coefficients import loads_from_wind_axes
from hqcert.aerodata.loads import LoadHistory, write_dust_integral_loads
from hqcert.aerodata.run import RunDescription
from hqcert.atomic import write_text_atomic


@dataclass(frozen=True)
class SyntheticAero:
    """Known-truth aerodynamic model (coefficients on the run's S, c, b; angles in deg or rad
    as named).

    Parameters
    ----------
    cl_alpha_per_rad : float
        Lift-curve slope in the linear range [1/rad].
    alpha_zero_lift_deg : float
        Zero-lift angle [deg].
    alpha_stall_deg, alpha_stall_negative_deg : float
        Ends of the linear range (positive and negative stall) [deg].
    cl_alpha_post_stall_per_rad : float
        Lift-curve slope beyond the stall [1/rad].
    cd0, cd_k : float
        Drag polar ``CD = cd0 + cd_k CL²``.
    cm0, cm_alpha_per_rad, cm_alpha_post_stall_per_rad : float
        ``Cm = cm0 + Cmα α`` [1/rad] with a slope change beyond the stall.
    cy_beta_per_rad, croll_beta_per_rad, cn_beta_per_rad : float
        Sideslip derivatives [1/rad].
    cl_q_per_rad, cm_q_per_rad, cl_alphadot_per_rad, cm_alphadot_per_rad : float
        Rate derivatives per radian of q̂ and α̇̂.
    lag_tau : float
        Nondimensional lag time constant τ̂ (T = τ̂ c / (2U∞)); 0 is quasi-steady.
    """

    cl_alpha_per_rad: float = 4.8
    alpha_zero_lift_deg: float = -6.0
    alpha_stall_deg: float = 10.0
    alpha_stall_negative_deg: float = -16.0
    cl_alpha_post_stall_per_rad: float = -1.5
    cd0: float = 0.035
    cd_k: float = 0.055
    cm0: float = -0.07
    cm_alpha_per_rad: float = -0.23
    cm_alpha_post_stall_per_rad: float = -0.8
    cy_beta_per_rad: float = -0.2
    croll_beta_per_rad: float = -0.05
    cn_beta_per_rad: float = 0.03
    cl_q_per_rad: float = 3.5
    cm_q_per_rad: float = -4.0
    cl_alphadot_per_rad: float = 0.0
    cm_alphadot_per_rad: float = 0.0
    lag_tau: float = 0.0

    def _break(self, alpha_deg: np.ndarray, slope: float, post: float) -> np.ndarray:
        a = np.radians(alpha_deg)
        hi, lo = np.radians(self.alpha_stall_deg), np.radians(self.alpha_stall_negative_deg)
        return slope * a + (post - slope) * (np.maximum(a - hi, 0.0) + np.minimum(a - lo, 0.0))

    def static(self, alpha_deg, beta_deg=0.0) -> dict[str, np.ndarray]:
        """Quasi-steady coefficients ``cl, cd, cm, cy, croll, cn`` at α, β [deg]."""
        alpha = np.asarray(alpha_deg, dtype=float)
        beta = np.radians(np.broadcast_to(np.asarray(beta_deg, dtype=float), alpha.shape))
        cl = self._break(alpha, self.cl_alpha_per_rad, self.cl_alpha_post_stall_per_rad) - (
            self.cl_alpha_per_rad * np.radians(self.alpha_zero_lift_deg)
        )
        cm = self.cm0 + self._break(alpha, self.cm_alpha_per_rad, self.cm_alpha_post_stall_per_rad)
        return {
            "cl": cl,
            "cd": self.cd0 + self.cd_k * cl**2,
            "cm": cm,
            "cy": self.cy_beta_per_rad * beta,
            "croll": self.croll_beta_per_rad * beta,
            "cn": self.cn_beta_per_rad * beta,
        }

    def static_slopes(self, alpha_deg: float) -> dict[str, float]:
        """Exact local slopes dC/dα [1/rad] at ``alpha_deg`` (``cl``, ``cd``, ``cm``)."""
        inside = self.alpha_stall_negative_deg < alpha_deg < self.alpha_stall_deg
        cl_a = self.cl_alpha_per_rad if inside else self.cl_alpha_post_stall_per_rad
        cm_a = self.cm_alpha_per_rad if inside else self.cm_alpha_post_stall_per_rad
        cl = float(self.static(alpha_deg)["cl"])
        return {"cl": cl_a, "cd": 2.0 * self.cd_k * cl * cl_a, "cm": cm_a}


@dataclass(frozen=True)
class ConstantAero(SyntheticAero):
    """Constant coefficients (no α dependence, no rate terms), e.g. for interference runs.

    Parameters
    ----------
    values : tuple of (str, float)
        Coefficient name (``cl``, ``cd``, ``cm``, ``cy``, ``croll``, ``cn``) and value;
        unnamed coefficients are 0.
    """

    values: tuple[tuple[str, float], ...] = ()
    cl_q_per_rad: float = 0.0
    cm_q_per_rad: float = 0.0

    def static(self, alpha_deg, beta_deg=0.0) -> dict[str, np.ndarray]:
        alpha = np.asarray(alpha_deg, dtype=float)
        out = {c: np.zeros_like(alpha) for c in ("cl", "cd", "cm", "cy", "croll", "cn")}
        for name, value in self.values:
            out[name] = np.full_like(alpha, value)
        return out


def constant_loads_aero(
    run: RunDescription, *, lift_n: float = 0.0, drag_n: float = 0.0, pitch_nm: float = 0.0
) -> ConstantAero:
    """A :class:`ConstantAero` giving the stated mean lift [N], drag [N] and pitching moment
    [N m] under ``run``."""
    qs = run.dynamic_pressure_pa * run.area_m2
    return ConstantAero(
        values=(("cl", lift_n / qs), ("cd", drag_n / qs), ("cm", pitch_nm / (qs * run.chord_m)))
    )


def equivalent_derivatives(aero: SyntheticAero, k: float, motion: str = "pitch") -> dict:
    """Closed-form equivalent derivatives of the lagged model at reduced frequency ``k``.

    Parameters
    ----------
    aero : SyntheticAero
    k : float
        Reduced frequency ωc/(2U∞).
    motion : {"pitch", "plunge"}

    Returns
    -------
    dict
        ``cl_alpha_per_rad``, ``cm_alpha_per_rad`` (in phase with α) and, for pitch,
        ``cl_q_per_rad``, ``cm_q_per_rad`` (the q + α̇ sum), for plunge
        ``cl_alphadot_per_rad``, ``cm_alphadot_per_rad`` (in the linear range).
    """
    factor = 1.0 / (1.0 + (k * aero.lag_tau) ** 2)
    out = {}
    for c in ("cl", "cm"):
        slope = getattr(aero, f"{c}_alpha_per_rad")
        lag = -slope * aero.lag_tau * factor
        out[f"{c}_alpha_per_rad"] = slope * factor
        if motion == "pitch":
            out[f"{c}_q_per_rad"] = (
                getattr(aero, f"{c}_q_per_rad") + getattr(aero, f"{c}_alphadot_per_rad") + lag
            )
        else:
            out[f"{c}_alphadot_per_rad"] = getattr(aero, f"{c}_alphadot_per_rad") + lag
    return out


@dataclass(frozen=True)
class Disturbances:
    """What makes synthetic loads look like solver output.

    Parameters
    ----------
    noise_force_n, noise_moment_nm : float
        Standard deviation of the AR(1) noise on each force [N] and moment [N m].
    noise_correlation_s : float
        AR(1) correlation time [s] (0: white).
    rotor_speed_rad_s : float or None
        Rotor speed for the harmonics [rad/s].
    harmonics : sequence of (int, float)
        (per-rev order, lift amplitude [N]); drag gets 20 %, the pitching moment 0.1 m × it.
    transient_fraction, transient_time_s : float
        Start transient ``C · (1 − fraction · exp(−t/τ))`` of the wake development.
    drift_n_per_s : float
        Linear drift of the lift [N/s] (an unconverged run).
    spikes : int
        Number of spikes (1–3 samples wide) placed after the first 10 % of the record.
    spike_n : float
        Spike size on the lift [N] (half of it on the drag, 0.1 m × it on the moment).
    """

    noise_force_n: float = 0.0
    noise_moment_nm: float = 0.0
    noise_correlation_s: float = 0.0
    rotor_speed_rad_s: float | None = None
    harmonics: tuple[tuple[int, float], ...] = ()
    transient_fraction: float = 0.0
    transient_time_s: float = 0.1
    drift_n_per_s: float = 0.0
    spikes: int = 0
    spike_n: float = 0.0


def ar1_noise(n: int, std: float, rho: float, rng: np.random.Generator) -> np.ndarray:
    """Stationary AR(1) series ``x_t = ρ x_{t-1} + e_t`` with marginal standard deviation
    ``std``."""
    if std == 0.0:
        return np.zeros(n)
    innovations = rng.normal(0.0, std * np.sqrt(1.0 - rho**2), n)
    start = rng.normal(0.0, std)
    return signal.lfilter([1.0], [1.0, -rho], innovations, zi=[rho * start])[0]


def first_order_lag(u: np.ndarray, dt: float, time_constant_s: float) -> np.ndarray:
    """Exact response of ``T ẏ + y = u`` to ``u`` linear between samples (first-order hold),
    starting in equilibrium at ``u[0]``."""
    if time_constant_s <= 0.0:
        return np.asarray(u, dtype=float)
    a = np.exp(-dt / time_constant_s)
    c = 1.0 - time_constant_s / dt * (1.0 - a)
    b = [c, (1.0 - a) - c]
    return signal.lfilter(b, [1.0, -a], u, zi=[u[0] * (1.0 - c)])[0]


def _rotation_y(angle: np.ndarray) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    zero, one = np.zeros_like(angle), np.ones_like(angle)
    return np.stack(
        [np.stack([c, zero, s], -1), np.stack([zero, one, zero], -1), np.stack([-s, zero, c], -1)],
        axis=-2,
    )


def synthetic_loads(
    aero: SyntheticAero,
    run: RunDescription,
    *,
    duration_s: float,
    dt_s: float,
    rng: np.random.Generator,
    disturbances: Disturbances = Disturbances(),
    moving_frame: bool = True,
    component: str = "wing",
) -> LoadHistory:
    """A load history of ``aero`` flying ``run`` (see the module text).

    Parameters
    ----------
    aero : SyntheticAero
    run : RunDescription
    duration_s, dt_s : float
        Record length and time step [s].
    rng : numpy.random.Generator
        The only source of randomness.
    disturbances : Disturbances
    moving_frame : bool
        Write the loads in a frame pitched with the geometry (rotation about y by α(t), or α0
        for a plunge, on every row); otherwise in the base frame.
    component : str
        Component name in the file header.

    Returns
    -------
    LoadHistory
    """
    n = round(duration_s / dt_s) + 1
    t = dt_s * np.arange(n)
    alpha = run.alpha_rad(t)
    alpha_deg = np.degrees(alpha)
    beta = run.motion.beta_deg
    half_chord_time = run.chord_m / (2.0 * run.speed_m_s)
    static = aero.static(alpha_deg, beta)
    lag = aero.lag_tau * half_chord_time
    coef = {
        k: first_order_lag(v, dt_s, lag) if k in ("cl", "cd", "cm") else v
        for k, v in static.items()
    }
    q_hat = run.pitch_rate_rad_s(t) * half_chord_time
    ad_hat = run.alpha_dot_rad_s(t) * half_chord_time
    coef["cl"] = coef["cl"] + aero.cl_q_per_rad * q_hat + aero.cl_alphadot_per_rad * ad_hat
    coef["cm"] = coef["cm"] + aero.cm_q_per_rad * q_hat + aero.cm_alphadot_per_rad * ad_hat
    d = disturbances
    if d.transient_fraction:
        start = 1.0 - d.transient_fraction * np.exp(-t / d.transient_time_s)
        coef = {k: v * start for k, v in coef.items()}
    qs = run.dynamic_pressure_pa * run.area_m2
    loads = {
        "lift_n": coef["cl"] * qs,
        "drag_n": coef["cd"] * qs,
        "side_n": coef["cy"] * qs,
        "roll_nm": coef["croll"] * qs * run.span_m,
        "pitch_nm": coef["cm"] * qs * run.chord_m,
        "yaw_nm": coef["cn"] * qs * run.span_m,
    }
    loads["lift_n"] = loads["lift_n"] + d.drift_n_per_s * t
    if d.harmonics:
        if d.rotor_speed_rad_s is None:
            raise ValueError("harmonics need rotor_speed_rad_s")
        for order, amplitude in d.harmonics:
            phase = rng.uniform(0.0, 2.0 * np.pi, 3)
            wave = order * d.rotor_speed_rad_s * t
            loads["lift_n"] = loads["lift_n"] + amplitude * np.sin(wave + phase[0])
            loads["drag_n"] = loads["drag_n"] + 0.2 * amplitude * np.sin(wave + phase[1])
            loads["pitch_nm"] = loads["pitch_nm"] + 0.1 * amplitude * np.sin(wave + phase[2])
    rho = np.exp(-dt_s / d.noise_correlation_s) if d.noise_correlation_s > 0 else 0.0
    for name in loads:
        std = d.noise_force_n if name.endswith("_n") else d.noise_moment_nm
        loads[name] = loads[name] + ar1_noise(n, std, rho, rng)
    if d.spikes:
        where = rng.choice(np.arange(n // 10, n - 3), size=d.spikes, replace=False)
        for i in where:
            width = int(rng.integers(1, 4))
            size = d.spike_n * rng.choice([-1.0, 1.0])
            loads["lift_n"][i : i + width] += size
            loads["drag_n"][i : i + width] += 0.5 * size
            loads["pitch_nm"][i : i + width] += 0.1 * size
    if moving_frame:  # the geometry's pitch: α(t) when pitching, α0 when plunging
        pitch = alpha if run.motion.kind != "plunge" else np.full(n, np.radians(run.alpha0_deg))
        rotation = _rotation_y(pitch - run.wind_tilt_rad())
    else:
        rotation = np.broadcast_to(np.eye(3), (n, 3, 3))
    force, moment = loads_from_wind_axes(**loads, run=run, frame_rotation=rotation)
    return LoadHistory(
        t_s=t,
        force_n=force,
        moment_nm=moment,
        frame_rotation=rotation,
        frame_offset_m=np.array([0.2, 0.0, 0.0]),
        source="",
        components=(component,),
        reference_frame="body" if moving_frame else "0",
    )


def write_run_set(path: str | Path, runs: Sequence[RunDescription]) -> Path:
    """Write a run-set YAML (every run complete, with its ``file``) atomically."""
    import yaml

    entries = [r.model_dump(mode="json", exclude_none=True) for r in runs]
    if any("file" not in e for e in entries):
        raise ValueError("every run of a run set needs 'file'")
    return write_text_atomic(path, yaml.safe_dump({"runs": entries}, sort_keys=False))


def write_case(
    folder: str | Path,
    cases: Sequence[tuple[str, RunDescription, LoadHistory]],
    *,
    run_file: str = "run.yaml",
) -> Path:
    """Write load histories as DUST ``integral_loads`` files plus their run set.

    Parameters
    ----------
    folder : path-like
    cases : sequence of (file name, RunDescription, LoadHistory)

    Returns
    -------
    pathlib.Path
        The run-set file.
    """
    target = Path(folder)
    runs = []
    for name, run, history in cases:
        write_dust_integral_loads(target / name, history)
        runs.append(run.model_copy(update={"file": name}))
    return write_run_set(target / run_file, runs)


#: reference geometry and flow of the examples (the Politecnico di Milano study's vehicle at 6 m/s)
EXAMPLE_RUN = {
    "speed_m_s": 6.0,
    "density_kg_m3": 1.225,
    "area_m2": 0.78,
    "chord_m": 0.26,
    "span_m": 3.0,
    "moment_ref_m": (0.065, 0.0, 0.0),
}
#: rotor disturbances of the examples: 3/rev and 6/rev at 1500 rad/s, correlated noise
EXAMPLE_DISTURBANCES = Disturbances(
    noise_force_n=0.05,
    noise_moment_nm=0.01,
    noise_correlation_s=0.002,
    rotor_speed_rad_s=1500.0,
    harmonics=((3, 0.3), (6, 0.1)),
    transient_fraction=0.3,
    transient_time_s=0.08,
    spikes=2,
    spike_n=3.0,
)
#: paper-like interference loads (without rotors, with rotors): N, N m about the CG
EXAMPLE_INTERFERENCE = {
    "tail": ((0.38, -0.43), (0.38 - 0.93, -0.43 + 1.0)),
    "wing": ((20.0, 0.5), (17.5, 0.5)),
}
EXAMPLE_ROTORS = ("R1L", "R1R", "R2L", "R2R", "R3L", "R3R", "R4L", "R4R")


def write_example(
    folder: str | Path, kind: str, *, seed: int = 0, lag_tau: float = 5.0, dt_s: float = 2e-4
) -> Path:
    """Write an example case (DUST files + ``run.yaml``) of a known model.

    Parameters
    ----------
    folder : path-like
    kind : {"static", "dynamic", "interference"}
        ``static``: α = −10…16 deg every 2 deg, 1.5 s each, stall at 10 deg, the α = 6 deg
        run drifting (unconverged); ``dynamic``: pitch α0 = 2 deg, α_A = 2 deg at 0.5, 1, 2,
        4 Hz, α_A = 1 deg at 1 Hz and a plunge at 1 Hz (α_A ≈ 2 deg), six cycles each, with
        the lag τ̂ = ``lag_tau``; ``interference``: tail, wing and eight rotors with and
        without rotors at α = 0, 6 m/s (:data:`EXAMPLE_INTERFERENCE`; installed rotors
        +0.05 N on rows 1 and 3, −0.2 N on rows 2 and 4 of 8.4 N isolated).
    seed : int
        Seed of the ``numpy.random.Generator`` (one child stream per file).
    lag_tau : float
        τ̂ of the dynamic example.
    dt_s : float
        Time step [s].

    Returns
    -------
    pathlib.Path
        The run-set file.
    """
    from hqcert.aerodata.run import PitchOscillation, PlungeOscillation, SteadyMotion

    streams = iter(np.random.SeedSequence(seed).spawn(64))
    base = dict(EXAMPLE_RUN, rotor_speed_rad_s=1500.0)
    cases = []
    if kind == "static":
        aero = SyntheticAero()
        for alpha in range(-10, 17, 2):
            run = RunDescription(**base, motion=SteadyMotion(alpha_deg=alpha), component="wing")
            d = EXAMPLE_DISTURBANCES
            if alpha == 6:
                d = Disturbances(**{**d.__dict__, "drift_n_per_s": 0.6})
            history = synthetic_loads(
                aero,
                run,
                duration_s=1.5,
                dt_s=dt_s,
                rng=np.random.default_rng(next(streams)),
                disturbances=d,
            )
            cases.append((f"alpha_{alpha:+03d}.dat", run, history))
    elif kind == "dynamic":
        aero = SyntheticAero(lag_tau=lag_tau)
        motions = [
            PitchOscillation(alpha0_deg=2.0, amplitude_deg=2.0, frequency_hz=f)
            for f in (0.5, 1.0, 2.0, 4.0)
        ]
        motions.append(PitchOscillation(alpha0_deg=2.0, amplitude_deg=1.0, frequency_hz=1.0))
        z_amplitude = np.tan(np.radians(2.0)) * base["speed_m_s"] / (2 * np.pi)
        motions.append(
            PlungeOscillation(alpha0_deg=2.0, amplitude_m=float(z_amplitude), frequency_hz=1.0)
        )
        d = Disturbances(**{**EXAMPLE_DISTURBANCES.__dict__, "transient_fraction": 0.0})
        for m in motions:
            run = RunDescription(**base, motion=m, component="wing")
            history = synthetic_loads(
                aero,
                run,
                duration_s=6.0 / m.frequency_hz,
                dt_s=dt_s,
                rng=np.random.default_rng(next(streams)),
                disturbances=d,
            )
            amplitude = f"a{m.amplitude_deg:g}" if m.kind == "pitch" else "plunge"
            cases.append((f"{m.kind}_{amplitude}_f{m.frequency_hz:g}.dat", run, history))
    elif kind == "interference":
        base["moment_ref_m"] = (0.0, 0.0, 0.0)  # the CG
        steady = SteadyMotion(alpha_deg=0.0)
        targets = []
        for component, (without, with_rotors) in EXAMPLE_INTERFERENCE.items():
            targets.append((component, "without_rotors", without))
            targets.append((component, "with_rotors", with_rotors))
        for name in EXAMPLE_ROTORS:
            change = 0.05 if name[1] in "13" else -0.2
            targets.append((name, "without_rotors", (8.4, 0.0)))
            targets.append((name, "with_rotors", (8.4 + change, 0.0)))
        for component, configuration, (lift, moment) in targets:
            run = RunDescription(
                **base, motion=steady, component=component, configuration=configuration
            )
            aero = constant_loads_aero(run, lift_n=lift, pitch_nm=moment)
            history = synthetic_loads(
                aero,
                run,
                duration_s=0.8,
                dt_s=dt_s,
                rng=np.random.default_rng(next(streams)),
                disturbances=EXAMPLE_DISTURBANCES,
                component=component,
            )
            cases.append((f"{component}_{configuration}.dat", run, history))
    else:
        raise ValueError(f"unknown example kind {kind!r}")
    return write_case(folder, cases)
