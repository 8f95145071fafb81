# Wing-borne cruise of the reference vehicle: lift rotors stopped, the wing carrying the weight,
# pushers, elevator, ailerons and rudder trimmed (hqcert.dynamics.trim), sea level, nominal
# aircraft, calm air. The MIL-F-8785C modal criteria (Category B: cruise) on the bare airframe,
# controls fixed. The model's wing has no roll-damping derivative, so roll mode and spiral couple
# into one oscillation that neither classifier takes: those two checks are reported undefined
# and do not gate.
schema_version: 1
name: polimi-evtol-cruise
description: >-
  Reference small lift+cruise eVTOL wing-borne with the lift rotors stopped, 12 and 15 m/s, sea
  level, nominal aircraft, calm air: MIL-F-8785C short period, phugoid, Dutch roll, roll mode and
  spiral, Category B.
model: ../aircraft.yaml
strict: false
conditions:
  - {name: 12 m/s, speed_m_s: 12.0, lift_rotors: stopped, phase: cruise, envelope: NFE}
  - {name: 15 m/s, speed_m_s: 15.0, lift_rotors: stopped, phase: cruise, envelope: OFE}
checks:
  - {id: short-period-12ms, metric: mode, condition: 12 m/s,
     criterion: mil-f-8785c.short_period.cat_b}
  - {id: phugoid-12ms, metric: mode, condition: 12 m/s, criterion: mil-f-8785c.phugoid}
  - {id: dutch-roll-12ms, metric: mode, condition: 12 m/s, criterion: mil-f-8785c.dutch_roll.cat_b}
  - {id: roll-mode-12ms, metric: mode, condition: 12 m/s, criterion: mil-f-8785c.roll_mode.cat_b,
     gate: false}
  - {id: spiral-12ms, metric: mode, condition: 12 m/s, criterion: mil-f-8785c.spiral.cat_b,
     gate: false}
  - {id: short-period-15ms, metric: mode, condition: 15 m/s,
     criterion: mil-f-8785c.short_period.cat_b}
  - {id: phugoid-15ms, metric: mode, condition: 15 m/s, criterion: mil-f-8785c.phugoid}
  - {id: dutch-roll-15ms, metric: mode, condition: 15 m/s, criterion: mil-f-8785c.dutch_roll.cat_b}
# The MHQRM matrix of MOC VTOL.2135 with its cruise table. Reported, not gating.
mhqrm:
  tables: {cruise: cruise}
  calm_air_as: light
  confidence: {confidence: 0.95, lower_bound: wilson}
  gate: false
