# Failure cases of the reference vehicle, as model modifications (hqcert.dynamics.failures).
#
# Each case names its kind, what it changes and its assumed probability class, which places it in
# a failure-condition row of the MHQRM matrix (probable and remote: probable_remote; extremely
# remote: extremely_remote). The probability classes are ILLUSTRATIVE applicant assumptions for a
# small simplex-architecture vehicle, not the result of a safety assessment: replace them with the
# classes of your functional hazard assessment. Probability bands (reference MOC-VTOL.2135-secondary,
# low confidence): probable > 1e-5 /FH, remote 1e-5..1e-7, extremely remote 1e-7..1e-9.
#
# Rotor names as in aircraft.yaml: rows 1 (front) to 4 (rear), L/R = left/right.
schema_version: 1
aircraft: polimi-evtol
note: >-
  Probability classes are illustrative assumptions, not a safety assessment. Re-allocation,
  detection delays and degraded-law gains are design assumptions of this example.
failures:
  - id: rotor-out.r1l
    description: Front-left lift motor (R1L) stops; the mixer re-allocates over the other seven
      rotors (minimum-norm pseudo-inverse) 0.1 s after the failure.
    probability_class: remote
    probability_note: single motor/ESC failure, illustrative
    kind: rotor_out
    rotor: R1L
    reallocation: pseudo_inverse
    detection_delay_s: 0.1
  - id: rotor-out.r1l.max-margin
    description: As rotor-out.r1l, re-allocated with the hover-optimised thrust column
      (largest common margin of every rotor to its thrust limits at the hover weight).
    probability_class: remote
    probability_note: single motor/ESC failure, illustrative
    kind: rotor_out
    rotor: R1L
    reallocation: max_margin_hover
    detection_delay_s: 0.1
  - id: rotor-out.r4r
    description: Rear-right lift motor (R4R) stops; pseudo-inverse re-allocation after 0.1 s.
    probability_class: remote
    probability_note: single motor/ESC failure, illustrative
    kind: rotor_out
    rotor: R4R
    reallocation: pseudo_inverse
    detection_delay_s: 0.1
  - id: motor-limited.r2l
    description: R2L motor limited to 90 % of its speed range (about 73 % of its power).
    probability_class: probable
    probability_note: ESC thermal derating, illustrative
    kind: motor_limited
    rotor: R2L
    max_fraction: 0.9
  - id: motor-stuck.r3r
    description: R3R motor stuck at 70 % throttle, not detected.
    probability_class: extremely_remote
    probability_note: undetected ESC command freeze, illustrative
    kind: motor_stuck
    rotor: R3R
    throttle_pct: 70.0
  - id: motor-lag.all
    description: All lift motors respond twice as slowly (time constant 0.04 s to 0.08 s).
    probability_class: probable
    probability_note: degraded battery voltage, illustrative
    kind: motor_lag
    rotors: all
    factor: 2.0
  - id: sensor-failed.q
    description: Pitch-rate signal lost; the pitch law runs on attitude feedback alone.
    probability_class: remote
    probability_note: single gyro channel, no redundancy, illustrative
    kind: sensor_failed
    signal: q
  - id: added-delay.computation
    description: 20 ms more computation delay (processor overload).
    probability_class: probable
    probability_note: illustrative
    kind: added_delay
    channel: computation
    delay_s: 0.02
  - id: law-mode.rate
    description: Attitude estimate lost; pitch and roll revert to rate command without
      attitude hold (rate damping gains of the ACAH laws, no integral).
    probability_class: remote
    probability_note: attitude estimator failure, illustrative
    kind: control_law_mode
    laws:
      pitch: {type: rate, stick_gain_deg_s_per_pct: 0.6, command_filter_time_constant_s: 0.05,
              rate_gain_nm_s_per_rad: 7.301, integral_gain_nm_per_rad: 0.0}
      roll: {type: rate, stick_gain_deg_s_per_pct: 0.6, command_filter_time_constant_s: 0.05,
             rate_gain_nm_s_per_rad: 5.649, integral_gain_nm_per_rad: 0.0}
