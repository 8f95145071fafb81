# Transition of the reference vehicle: a speed sweep through the transition corridor
# (`hqcert corridor models/polimi-evtol`) from powered lift to wing-borne flight, sea level,
# nominal aircraft, calm air. Powered points: ADS-33E forward-flight bandwidth (the control laws
# stay rotorcraft-like, attitude command through the lift rotors); the wing-borne point (lift
# rotors stopped): MIL-F-8785C short period, phugoid and Dutch roll of the bare airframe,
# controls fixed. Small and analytic only, so that it runs in CI.
schema_version: 1
name: polimi-evtol-transition
description: >-
  Reference small lift+cruise eVTOL, sea level, nominal aircraft, calm air: 10 and 14 m/s with
  the lift rotors powered (ADS-33E forward-flight bandwidth), 14 m/s wing-borne with the lift
  rotors stopped (MIL-F-8785C modes, Category B).
model: ../aircraft.yaml
strict: false
conditions:
  - {name: 10 m/s, speed_m_s: 10.0, phase: transition, envelope: NFE}
  - {name: 14 m/s powered, speed_m_s: 14.0, phase: transition, envelope: NFE}
  - {name: 14 m/s wing-borne, speed_m_s: 14.0, lift_rotors: stopped, phase: cruise,
     envelope: NFE}
checks:
  - {id: pitch-bandwidth-10ms, metric: bandwidth, condition: 10 m/s, axis: pitch,
     criterion: ads33e.bandwidth.pitch.forward_flight.other_mte}
  - {id: roll-bandwidth-10ms, metric: bandwidth, condition: 10 m/s, axis: roll,
     criterion: ads33e.bandwidth.roll.forward_flight.other_mte}
  - {id: pitch-bandwidth-14ms, metric: bandwidth, condition: 14 m/s powered, axis: pitch,
     criterion: ads33e.bandwidth.pitch.forward_flight.other_mte}
  - {id: roll-bandwidth-14ms, metric: bandwidth, condition: 14 m/s powered, axis: roll,
     criterion: ads33e.bandwidth.roll.forward_flight.other_mte}
  - {id: short-period-14ms-wing-borne, metric: mode, condition: 14 m/s wing-borne,
     criterion: mil-f-8785c.short_period.cat_b}
  - {id: phugoid-14ms-wing-borne, metric: mode, condition: 14 m/s wing-borne,
     criterion: mil-f-8785c.phugoid}
  - {id: dutch-roll-14ms-wing-borne, metric: mode, condition: 14 m/s wing-borne,
     criterion: mil-f-8785c.dutch_roll.cat_b}
# The MHQRM matrix of MOC VTOL.2135: its cruise table for the wing-borne point; applied to the
# transition points as an applicant assumption (stated in every cell). Reported, not gating.
mhqrm:
  tables: {transition: cruise, cruise: cruise}
  calm_air_as: light
  confidence: {confidence: 0.95, lower_bound: wilson}
  gate: false
settings:
  n_grid: 500
  pade_order: 3
  phase_delay_method: two_point
# The transition corridor (hqcert.dynamics.corridor), tabled and plotted in the report
corridor:
  speeds_m_s: [0.0, 4.0, 8.0, 12.0, 14.0, 16.0]
  pitch_grid_deg: [-7.5, -5.0, -2.5, 0.0, 2.5, 5.0, 7.5, 10.0]
  resolution_deg: 1.0
