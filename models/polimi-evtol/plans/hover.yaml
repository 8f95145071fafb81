# Example assessment of the reference vehicle: predicted handling qualities at hover and at
# 6 m/s (nominal aircraft, calm air), analytic and identified bandwidths, quickness, control
# power, mid-term damping, heave and coupling. The heading bandwidth and heading quickness charts
# are provisional digitisations of the standard's charts; the pitch and roll bandwidth charts are
# illustrative placeholders and the pitch and roll quickness charts an illustrative student
# digitisation (tracking panel): the report says so for every check that uses one, and a strict
# run refuses them.
schema_version: 1
name: polimi-evtol-hover
description: >-
  Reference small lift+cruise eVTOL, sea level, nominal aircraft, calm air: hover and 6 m/s
  (low speed, interference on), ADS-33E hover/low-speed criteria.
model: ../aircraft.yaml
strict: false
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
  - {id: pitch-bandwidth-hover-identified, metric: bandwidth, source: identified,
     condition: hover, axis: pitch, criterion: ads33e.bandwidth.pitch.hover.other_mte,
     gate: false}
  - {id: roll-bandwidth-hover-identified, metric: bandwidth, source: identified,
     condition: hover, axis: roll, criterion: ads33e.bandwidth.roll.hover.other_mte,
     gate: false}
  - {id: pitch-bandwidth-6ms, metric: bandwidth, condition: 6 m/s, axis: pitch,
     criterion: ads33e.bandwidth.pitch.hover.other_mte}
  - {id: roll-bandwidth-6ms, metric: bandwidth, condition: 6 m/s, axis: roll,
     criterion: ads33e.bandwidth.roll.hover.other_mte}
  - {id: yaw-bandwidth-6ms, metric: bandwidth, condition: 6 m/s, axis: yaw,
     criterion: ads33e.bandwidth.yaw.hover.other_mte, band_rad_s: [0.1, 300.0]}
  # moderate amplitude: attitude quickness; the pitch and roll boundaries are illustrative and the
  # heading boundaries provisional, so these checks are reported but do not gate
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
  # mid-term damping, heave, coupling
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
  # atmospheric disturbance (MHQRM columns): hands-off hover in seeded Dryden turbulence of each
  # level (W20 per level: an applicant assumption, requirements/disturbances.yaml); the
  # boundaries are illustrative applicant assumptions, so these checks report but do not gate
  - {id: turbulence-attitude-light, metric: turbulence, condition: hover, level: light,
     quantity: attitude_rms, criterion: applicant.turbulence.attitude_rms.hover, gate: false,
     records: 2, duration_s: 20.0}
  - {id: turbulence-margin-light, metric: turbulence, condition: hover, level: light,
     quantity: saturation, criterion: applicant.turbulence.saturation.hover, gate: false,
     records: 2, duration_s: 20.0}
  - {id: turbulence-attitude-moderate, metric: turbulence, condition: hover, level: moderate,
     quantity: attitude_rms, criterion: applicant.turbulence.attitude_rms.hover, gate: false,
     records: 2, duration_s: 20.0}
  - {id: turbulence-margin-moderate, metric: turbulence, condition: hover, level: moderate,
     quantity: saturation, criterion: applicant.turbulence.saturation.hover, gate: false,
     records: 2, duration_s: 20.0}
  - {id: turbulence-attitude-severe, metric: turbulence, condition: hover, level: severe,
     quantity: attitude_rms, criterion: applicant.turbulence.attitude_rms.hover, gate: false,
     records: 2, duration_s: 20.0}
  - {id: turbulence-margin-severe, metric: turbulence, condition: hover, level: severe,
     quantity: saturation, criterion: applicant.turbulence.saturation.hover, gate: false,
     records: 2, duration_s: 20.0}
# Failure conditions (MHQRM rows): one rear rotor out (remote, illustrative class), the
# calm-air small-amplitude checks re-run on the failed aircraft and the sudden failure flown
failures:
  file: ../failures.yaml
  cases:
    - case: rotor-out.r4r
      checks: [pitch-bandwidth-hover, roll-bandwidth-hover, yaw-bandwidth-hover,
               pitch-damping-hover, roll-damping-hover, heave-hover]
      transient: {condition: hover, criterion: applicant.failure.transient.hover}
# The MHQRM matrix of MOC VTOL.2135: the MOC prints only the cruise example, applied here to
# hover and low speed as an applicant assumption (stated in every cell); the calm-air checks
# stand for the light disturbance level. The matrix is reported and does not gate.
mhqrm:
  tables: {hover: cruise, low speed: cruise}
  calm_air_as: light
  confidence: {confidence: 0.95, lower_bound: wilson}
  gate: false
# Uncertainty Monte Carlo over the model's inputs (uncertainty.yaml next to this plan)
uncertainty_file: uncertainty.yaml
settings:
  n_grid: 500
  pade_order: 3
  phase_delay_method: two_point
# Model fidelity (CS-FSTD(H)): reference data standing in for flight test were generated from the
# model WITH the rotor-wake interference tables (derivation/make_reference_data.py: sensor noise,
# a 50 ms recording offset), declared `origin: synthetic` in every file, so no card counts as
# flight-test evidence. The question of "Aerodynamic Model Development and Fidelity Assessment for
# eVTOL Predicted Handling Qualities" (Politecnico di Milano): does the model WITHOUT interference
# stay within the tolerances? Its trim misses the ±5 % collective band on rows 2 and 4 - a
# finding, so that test is reported and does not gate; the same test on the model with
# interference gates.
fidelity:
  - {id: trim-6ms-without-interference, test: 2.b.1, condition: 6 m/s, kind: snapshot,
     reference: ../reference/trim-6ms.yaml, interference: false, gate: false}
  - {id: trim-6ms-with-interference, test: 2.b.1, condition: 6 m/s, kind: snapshot,
     reference: ../reference/trim-6ms.yaml, interference: true}
  - id: pitch-step-6ms-without-interference
    test: 2.b.3.a
    condition: 6 m/s
    kind: time_history
    reference: ../reference/pitch-step-6ms.csv
    interference: false
    signals: [q, theta]
    input: {name: d_lon, amplitude_pct: 20.0, start_s: 1.0, duration_s: 5.0}
  - {id: pitch-frequency-response-6ms-without-interference, kind: frequency_response,
     axis: pitch, condition: 6 m/s, reference: ../reference/pitch-frequency-response-6ms.csv,
     interference: false}
