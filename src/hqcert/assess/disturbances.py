"""Evidence for the other two MHQRM dimensions: turbulence levels and failure cases.

Turbulence: the trimmed aircraft, hands off, flies ``records`` seeded turbulence records of
each level (``requirements/disturbances.yaml``), every level in one batch; the measured window
follows a lead-in over which the turbulence fades in. Per record: the larger of the roll and
pitch attitude RMS about the trim, and the fraction of time any lift rotor's speed command sits
at a limit. The check reads the worst record; a record that departs (|Δφ| or |Δθ| beyond 30 deg)
counts as an infinite RMS (worse than every Level).

Failures: a failure case (``models/<vehicle>/failures.yaml``) modifies the aircraft; checks of the
plan are re-run on the failed aircraft (its own trim and linear model), and the sudden failure is
flown from the nominal trim, its largest attitude change judged (a departure is infinite).
"""

from __future__ import annotations

import functools

import numpy as np

from hqcert.dynamics.failures import failure_transient
from hqcert.dynamics.turbulence import level_filter, load_disturbance_levels, turbulence_record
from hqcert.dynamics.wind import SampledWind
from hqcert.errors import AnalysisError
from hqcert.metrics.disturbance import control_margin, excursion_statistics, simulation_records
from hqcert.metrics.manoeuvres import Manoeuvre, fly

DEPARTURE_DEG = 30.0


@functools.cache
def _levels():
    return load_disturbance_levels()


def turbulence_response(
    aircraft, trim_result, levels: tuple[str, ...], *, records: int, duration_s: float
) -> dict[str, dict]:
    """Fly ``records`` seeded records of each turbulence level from a trim point (one batch).

    Returns
    -------
    dict of str to dict
        Per level: ``attitude_rms_deg`` and ``saturated_fraction`` of the worst record (inf
        after a departure), and per record the RMS, peaks, departure time and control margin.
    """
    manoeuvre = turbulence_manoeuvre(
        aircraft, trim_result, levels, records=records, duration_s=duration_s
    )
    return fly(aircraft, trim_result, [manoeuvre])[0]


def turbulence_manoeuvre(
    aircraft, trim_result, levels: tuple[str, ...], *, records: int, duration_s: float
) -> Manoeuvre:
    """The hands-off records of :func:`turbulence_response` (zero stick, each level's seeded
    turbulence), to fly alone or with the other manoeuvres of the trim point."""
    data = _levels()
    spec = data.record
    winds = []
    for level in levels:
        turbulence = level_filter(
            level,
            height_agl_m=spec.height_agl_m,
            airspeed_m_s=trim_result.condition.speed_m_s,
            span_m=aircraft.spec.reference.span_m,
            levels=data,
        )
        record = turbulence_record(
            turbulence,
            duration_s=spec.lead_in_s + duration_s,
            dt_s=spec.dt_s,
            seed=spec.seed,
            n_samples=records,
        )
        winds.append(record.wind(fade_in_s=spec.fade_in_s))
    t = record.t_s
    wind = SampledWind(
        t,
        np.concatenate([w.velocity_m_s for w in winds]),
        np.concatenate([w.rates_rad_s for w in winds]),
    )

    def measure(sim) -> dict[str, dict]:
        return _turbulence_statistics(sim, data, levels, records, duration_s)

    pilot = np.zeros((len(levels) * records, t.size, 5))
    return Manoeuvre(f"turbulence records ({', '.join(levels)})", t, pilot, measure, wind)


def _turbulence_statistics(sim, data, levels, records: int, duration_s: float) -> dict[str, dict]:
    """Per level the statistics of its flown records (see :func:`turbulence_response`)."""
    spec = data.record
    t = sim.history.t_s
    omega, command = simulation_records(sim)
    vehicle = sim.system.vehicle
    trim_x = sim.trim.point.x_vehicle
    out = {}
    for k, level in enumerate(levels):
        per_record = []
        worst_rms, worst_saturation = 0.0, 0.0
        for j in range(records):
            i = k * records + j
            x = sim.history.x[i]
            change = np.degrees(np.abs(x[:, 6:8] - trim_x[6:8])).max(axis=1)
            beyond = np.flatnonzero(change > DEPARTURE_DEG)
            entry = {"record": j, "seed": spec.seed, "departure_s": None}
            if beyond.size:
                entry["departure_s"] = float(t[beyond[0]])
                worst_rms = worst_saturation = np.inf
            else:
                stats = excursion_statistics(t, x[None], trim_x, start_s=spec.lead_in_s)
                margin = control_margin(
                    t,
                    omega[i : i + 1],
                    command[i : i + 1],
                    vehicle.omega_min_rad_s,
                    vehicle.omega_max_rad_s,
                    rotor_names=list(vehicle.rotor_names),
                    start_s=spec.lead_in_s,
                )
                rms = max(float(stats.rms_phi_deg[0]), float(stats.rms_theta_deg[0]))
                saturation = float(margin.saturation_fraction[0])
                entry |= {
                    "attitude_rms_deg": rms,
                    "rms_phi_deg": float(stats.rms_phi_deg[0]),
                    "rms_theta_deg": float(stats.rms_theta_deg[0]),
                    "peak_phi_deg": float(stats.peak_phi_deg[0]),
                    "peak_theta_deg": float(stats.peak_theta_deg[0]),
                    "saturated_fraction": saturation,
                    "min_headroom_pct": float(margin.min_headroom_pct[0]),
                }
                worst_rms = max(worst_rms, rms)
                worst_saturation = max(worst_saturation, saturation)
            per_record.append(entry)
        out[level] = {
            "level": level,
            "w20_kt": data.level(level).w20_kt,
            "level_status": data.level(level).status,
            "records": per_record,
            "duration_s": duration_s,
            "lead_in_s": spec.lead_in_s,
            "dt_s": spec.dt_s,
            "attitude_rms_deg": worst_rms,
            "saturated_fraction": worst_saturation,
        }
    return out


def transient_values(aircraft, case, trim_condition) -> tuple[dict, dict]:
    """The sudden-failure transient from the nominal trim (``trim_condition``: a trim result,
    or the condition to trim at): (criterion values, detail).

    A departure gives an infinite attitude change; a transient that cannot be flown gives an
    undefined value with the reason in the detail.
    """
    try:
        result = failure_transient(aircraft, case, trim_condition, departure_deg=DEPARTURE_DEG)
    except AnalysisError as exc:
        return {"peak_attitude_change_deg": None}, {"reason": str(exc)}
    detail = result.to_dict()
    peak = max(result.peak_phi_deg, result.peak_theta_deg)
    if result.time_to_depart_s is not None:
        peak = np.inf
    return {"peak_attitude_change_deg": float(peak)}, detail
