# The reference vehicle judged as the full-scale aircraft it stands for: the calm-air checks of
# hover.yaml (same conditions, same criteria) under Froude similarity. The vehicle is a 7.1 kg,
# 3 m-span drone-scale demonstrator; ADS-33E-PRF boundaries are written for full-size aircraft,
# so its metrics are carried to full scale (times x 2, frequencies and rates / 2 for N = 4) before
# they are judged. N is an applicant assumption, stated with its basis. The report lists what
# Froude similarity leaves unscaled. No Monte Carlo, turbulence or failure cases: hover.yaml has
# them, judged as if full size. At full scale the roll rate reached with full stick (43 deg/s)
# falls short of the Level 1 moderate-agility 50 deg/s, a gated finding of this reading (exit 1);
# the quickness checks fall to Level 2 and 3 (not gated).
schema_version: 1
name: polimi-evtol-full-scale
description: >-
  Reference small lift+cruise eVTOL, sea level, nominal aircraft, calm air: hover and 6 m/s,
  ADS-33E hover/low-speed criteria, judged at full scale under Froude similarity (N = 4).
model: ../aircraft.yaml
strict: false
similarity:
  rule: froude
  length_scale: 4
  basis: >-
    ratio of wing spans: a two-to-four-seat lift+cruise passenger eVTOL of about 12 m span
    against the demonstrator's 3.0 m
conditions:
  - {name: hover, speed_m_s: 0.0, phase: hover, envelope: NFE}
  - {name: 6 m/s, speed_m_s: 6.0, phase: low speed, envelope: NFE}
checks:
  # small amplitude: bandwidth and phase delay (ADS-33E all other MTEs)
  - {id: pitch-bandwidth-hover, metric: bandwidth, condition: hover, axis: pitch,
     criterion: ads33e.bandwidth.pitch.hover.other_mte}
  - {id: roll-bandwidth-hover, metric: bandwidth, condition: hover, axis: roll,
     criterion: ads33e.bandwidth.roll.hover.other_mte}
  - {id: yaw-bandwidth-hover, metric: bandwidth, condition: hover, axis: yaw,
     criterion: ads33e.bandwidth.yaw.hover.other_mte, band_rad_s: [0.1, 300.0]}
  - {id: pitch-bandwidth-6ms, metric: bandwidth, condition: 6 m/s, axis: pitch,
     criterion: ads33e.bandwidth.pitch.hover.other_mte}
  - {id: roll-bandwidth-6ms, metric: bandwidth, condition: 6 m/s, axis: roll,
     criterion: ads33e.bandwidth.roll.hover.other_mte}
  - {id: yaw-bandwidth-6ms, metric: bandwidth, condition: 6 m/s, axis: yaw,
     criterion: ads33e.bandwidth.yaw.hover.other_mte, band_rad_s: [0.1, 300.0]}
  # moderate amplitude: attitude quickness (reported, not gated, as in hover.yaml)
  - {id: pitch-quickness-hover, metric: quickness, condition: hover, axis: pitch,
     criterion: ads33e.quickness.pitch.hover, gate: false,
     changes_deg: [5, 10, 15, 20]}
  - {id: roll-quickness-hover, metric: quickness, condition: hover, axis: roll,
     criterion: ads33e.quickness.roll.hover, gate: false,
     changes_deg: [12, 18, 24, 30]}
  - {id: yaw-quickness-hover, metric: quickness, condition: hover, axis: yaw,
     criterion: ads33e.quickness.yaw.hover.other_mte, gate: false,
     changes_deg: [10, 20, 30, 45]}
  # large amplitude: control power with rotor saturation (moderate agility)
  - {id: pitch-control-power-hover, metric: control_power, condition: hover, axis: pitch,
     criterion: ads33e.control_power.pitch.hover, agility: moderate}
  - {id: roll-control-power-hover, metric: control_power, condition: hover, axis: roll,
     criterion: ads33e.control_power.roll.hover, agility: moderate}
  - {id: yaw-control-power-hover, metric: control_power, condition: hover, axis: yaw,
     criterion: ads33e.control_power.yaw.hover, agility: moderate}
  # mid-term damping (dimensionless: unchanged), heave (times x 2), coupling (a ratio: unchanged)
  - {id: pitch-damping-hover, metric: damping, condition: hover, axis: pitch,
     criterion: ads33e.mid_term.pitch.hover}
  - {id: roll-damping-hover, metric: damping, condition: hover, axis: roll,
     criterion: ads33e.mid_term.roll.hover}
  - {id: yaw-damping-hover, metric: damping, condition: hover, axis: yaw,
     criterion: ads33e.mid_term.yaw.hover}
  # the s-plane oscillation limits on the same modes (Level 1/2 region illustrative: not gated)
  - {id: pitch-oscillation-hover, metric: damping, condition: hover, axis: pitch,
     criterion: ads33e.oscillation.pitch.hover, gate: false}
  - {id: roll-oscillation-hover, metric: damping, condition: hover, axis: roll,
     criterion: ads33e.oscillation.roll.hover, gate: false}
  - {id: heave-hover, metric: heave, condition: hover, criterion: ads33e.heave.hover}
  - {id: pitch-to-roll-coupling-hover, metric: coupling, condition: hover,
     direction: pitch_to_roll, criterion: ads33e.coupling.pitch_to_roll.hover.tracking}
  - {id: roll-to-pitch-coupling-hover, metric: coupling, condition: hover,
     direction: roll_to_pitch, criterion: ads33e.coupling.roll_to_pitch.hover.tracking}
settings:
  n_grid: 500
  pade_order: 3
  phase_delay_method: two_point
