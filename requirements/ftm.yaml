# Flight test manoeuvres (FTMs) for hqcert: the pilot inputs that produce the metrics judged by the
# criteria of ads33e.yaml. Read by hqcert.criteria.ftm_catalogue.load_catalogue().
#
# Each entry gives the input axis, the pilot input, the flight condition, the metrics it feeds and
# the ids of the criteria in ads33e.yaml those metrics are judged against. The loader refuses an
# unknown criterion id and a criterion whose axis, flight phase, MTE class or metric does not fit
# the manoeuvre.
#
# Input amplitudes are in % of control travel from neutral (% stick; collective for heave). A list
# of amplitudes means one run per amplitude. Amplitudes, pulse widths, start times, dwells and
# fades are TEST-DESIGN CHOICES made for this catalogue, not values of any standard: size them for
# the aircraft under test (linear range for sweeps, chart extents for quickness).
#
# Sweeps are designed per run from the expected omega_BW and omega_180 of the response
# (hqcert.ftm.signals.design_sweep): band 0.5 omega_BW to 2.5 omega_180, record at least 5 periods
# of the lowest frequency (SysID-practice, "Frequency-response identification practice": "from about
# 0.5 omega_BW to 2-2.5 omega_180; record length >= 4-5 periods of the lowest frequency; two or
# more sweeps per axis, trim held by the control laws").
#
# Status of an entry, with the words of HQ-secondary: sourced = the manoeuvre is defined in a
# public document or two independent secondary sources; provisional = a single secondary source;
# illustrative = no source for the manoeuvre, a reasonable test design so the pipeline runs.

schema_version: 1
documents:
  ADS-33E-PRF: >-
    Handling Qualities Requirements for Military Rotorcraft, ADS-33E-PRF, US Army, 29 Feb 2000
    (supersedes ADS-33D-PRF; distribution unlimited); superseded by MIL-DTL-32742.
  HQ-secondary: >-
    Secondary handling-qualities literature summarising ADS-33E-PRF and MIL-F-8785C (textbooks
    and papers), each number marked sourced / provisional / illustrative.
  SysID-practice: >-
    Frequency-domain identification practice for rotorcraft (M. B. Tischler, R. K. Remple,
    Aircraft and Rotorcraft System Identification, AIAA), with the CS-FSTD(H) tolerance rules.
  FAA-Part-60-C2A: >-
    FAA 14 CFR Part 60 Appendix C, Table C2A: helicopter FSTD validation tests and tolerances
    (the lineage of EASA CS-FSTD(H)).
  PoliMi-eVTOL: >-
    Aerodynamic Model Development and Fidelity Assessment for eVTOL Predicted Handling Qualities,
    Politecnico di Milano (the reference small lift+cruise eVTOL).

ftms:
  # Small amplitude: frequency sweeps for bandwidth and phase delay (HQ-secondary).
  - id: ftm.pitch.sweep.hover
    title: Pitch frequency sweep, hover
    axis: pitch
    input: {kind: sweep, amplitude_pct: 10.0}
    flight_condition: {regime: hover_low_speed, speed_m_s: 0.0}
    metrics: [bandwidth, phase_delay]
    mte_class: [tracking, all_other]
    criteria: [ads33e.bandwidth.pitch.hover.tracking, ads33e.bandwidth.pitch.hover.other_mte]
    source: >-
      SysID-practice, Frequency-response identification practice (sweep design); HQ-secondary
      (bandwidth and phase delay from the attitude response)
    status: provisional
    status_note: >-
      Band and record-length rule from a single reference (SysID-practice); the rule says "about"
      0.5 omega_BW and "2-2.5" omega_180, encoded as 0.5 and 2.5. Fly two or more sweeps per axis.
      The 10 % amplitude, the 2-period dwell and the half-period fades are test-design choices.

  - id: ftm.roll.sweep.hover
    title: Roll frequency sweep, hover
    axis: roll
    input: {kind: sweep, amplitude_pct: 10.0}
    flight_condition: {regime: hover_low_speed, speed_m_s: 0.0}
    metrics: [bandwidth, phase_delay]
    mte_class: [tracking, all_other]
    criteria: [ads33e.bandwidth.roll.hover.tracking, ads33e.bandwidth.roll.hover.other_mte]
    source: >-
      SysID-practice, Frequency-response identification practice (sweep design); HQ-secondary
      (bandwidth and phase delay from the attitude response)
    status: provisional
    status_note: >-
      Band and record-length rule from a single reference (SysID-practice); the rule says "about"
      0.5 omega_BW and "2-2.5" omega_180, encoded as 0.5 and 2.5. Fly two or more sweeps per axis.
      The 10 % amplitude, the 2-period dwell and the half-period fades are test-design choices.

  - id: ftm.yaw.sweep.hover
    title: Yaw (heading) frequency sweep, hover
    axis: yaw
    input: {kind: sweep, amplitude_pct: 10.0}
    flight_condition: {regime: hover_low_speed, speed_m_s: 0.0}
    metrics: [bandwidth, phase_delay]
    mte_class: [tracking, all_other]
    criteria: [ads33e.bandwidth.yaw.hover.tracking, ads33e.bandwidth.yaw.hover.other_mte]
    source: >-
      SysID-practice, Frequency-response identification practice (sweep design); HQ-secondary
      (bandwidth and phase delay from the heading response)
    status: provisional
    status_note: >-
      Band and record-length rule from a single reference (SysID-practice); the rule says "about"
      0.5 omega_BW and "2-2.5" omega_180, encoded as 0.5 and 2.5. Fly two or more sweeps per axis.
      The 10 % amplitude, the 2-period dwell and the half-period fades are test-design choices.

  - id: ftm.heave.sweep.hover
    title: Collective (heave) frequency sweep, hover
    axis: heave
    input: {kind: sweep, amplitude_pct: 10.0}
    flight_condition: {regime: hover_low_speed, speed_m_s: 0.0}
    metrics: [heave_response]
    mte_class: [tracking, all_other]
    criteria: []
    source: >-
      SysID-practice, Frequency-response identification practice (sweep design), applied to the
      height response to collective
    status: illustrative
    status_note: >-
      The references give the sweep rule for attitude bandwidth only; here omega_BW and omega_180
      are those expected of the height response h/collective, an adaptation. The sweep gives the
      vertical-rate frequency response for model fidelity; the ADS-33E heave criterion
      (ads33e.heave.hover) is judged on the collective step ftm.heave.step.hover. The 10 %
      amplitude, the dwell and the fades are test-design choices.

  - id: ftm.pitch.sweep.forward_flight
    title: Pitch frequency sweep, forward flight at 6 m/s
    axis: pitch
    input: {kind: sweep, amplitude_pct: 10.0}
    flight_condition: {regime: forward_flight, speed_m_s: 6.0}
    metrics: [bandwidth, phase_delay]
    mte_class: [tracking, all_other]
    criteria:
      - ads33e.bandwidth.pitch.forward_flight.tracking
      - ads33e.bandwidth.pitch.forward_flight.other_mte
    source: >-
      SysID-practice, Frequency-response identification practice (sweep design); HQ-secondary;
      6 m/s is the test speed of the PoliMi-eVTOL study (PoliMi-eVTOL)
    status: provisional
    status_note: >-
      Band and record-length rule from a single reference (SysID-practice). The speed is the PoliMi-eVTOL
      study's condition, not a standard value; the references give no speed boundary between the
      hover/low-speed and forward-flight charts, so confirm against the standard which chart
      applies at 6 m/s. The 10 % amplitude, the dwell and the fades are test-design choices.

  - id: ftm.roll.sweep.forward_flight
    title: Roll frequency sweep, forward flight at 6 m/s
    axis: roll
    input: {kind: sweep, amplitude_pct: 10.0}
    flight_condition: {regime: forward_flight, speed_m_s: 6.0}
    metrics: [bandwidth, phase_delay]
    mte_class: [tracking, all_other]
    criteria:
      - ads33e.bandwidth.roll.forward_flight.tracking
      - ads33e.bandwidth.roll.forward_flight.other_mte
    source: >-
      SysID-practice, Frequency-response identification practice (sweep design); HQ-secondary;
      6 m/s is the test speed of the PoliMi-eVTOL study (PoliMi-eVTOL)
    status: provisional
    status_note: >-
      Band and record-length rule from a single reference (SysID-practice). The speed is the PoliMi-eVTOL
      study's condition, not a standard value; the references give no speed boundary between the
      hover/low-speed and forward-flight charts, so confirm against the standard which chart
      applies at 6 m/s. The 10 % amplitude, the dwell and the fades are test-design choices.

  # Moderate amplitude: attitude quickness from rapid attitude changes of increasing size without
  # control reversal (HQ-secondary): a series of rectangular pulses, one run per amplitude.
  - id: ftm.pitch.quickness_pulses.hover
    title: Pitch attitude-quickness pulse series, hover
    axis: pitch
    input: {kind: pulse, amplitude_pct: [25.0, 50.0, 75.0, 100.0], width_s: 1.0}
    flight_condition: {regime: hover_low_speed, speed_m_s: 0.0}
    metrics: [quickness]
    mte_class: [tracking, all_other]
    criteria: [ads33e.quickness.pitch.hover]
    source: HQ-secondary (quickness from rapid attitude changes without control reversal)
    status: provisional
    status_note: >-
      Measurement procedure from a single secondary source (HQ-secondary). Pulse width and
      amplitudes are test-design choices; extend the series until the attitude changes span the
      chart extent (pitch 5-30 deg).

  - id: ftm.roll.quickness_pulses.hover
    title: Roll attitude-quickness pulse series, hover
    axis: roll
    input: {kind: pulse, amplitude_pct: [25.0, 50.0, 75.0, 100.0], width_s: 1.0}
    flight_condition: {regime: hover_low_speed, speed_m_s: 0.0}
    metrics: [quickness]
    mte_class: [tracking, all_other]
    criteria: [ads33e.quickness.roll.hover]
    source: HQ-secondary (quickness from rapid attitude changes without control reversal)
    status: provisional
    status_note: >-
      Measurement procedure from a single secondary source (HQ-secondary). Pulse width and
      amplitudes are test-design choices; extend the series until the attitude changes span the
      chart extent (roll 10-50 deg).

  - id: ftm.yaw.quickness_pulses.hover
    title: Heading-quickness pulse series, hover
    axis: yaw
    input: {kind: pulse, amplitude_pct: [25.0, 50.0, 75.0, 100.0], width_s: 1.0}
    flight_condition: {regime: hover_low_speed, speed_m_s: 0.0}
    metrics: [quickness]
    mte_class: [tracking, all_other]
    criteria: [ads33e.quickness.yaw.hover.tracking, ads33e.quickness.yaw.hover.other_mte]
    source: HQ-secondary (quickness from rapid attitude changes without control reversal)
    status: provisional
    status_note: >-
      Measurement procedure from a single secondary source (HQ-secondary). Pulse width and
      amplitudes are test-design choices; extend the series until the heading changes span the
      chart extent (heading 10-60 deg).

  # Heave response to a collective step, attitudes held; fit of the first 5 s (HQ-secondary).
  - id: ftm.heave.step.hover
    title: Collective step, hover (height response)
    axis: heave
    input: {kind: step, amplitude_pct: 10.0}
    flight_condition: {regime: hover_low_speed, speed_m_s: 0.0}
    metrics: [heave_response]
    mte_class: [tracking, all_other]
    criteria: [ads33e.heave.hover]
    record_s: 5.0
    source: HQ-secondary (collective step in hover, attitudes held, first 5 s fitted)
    status: sourced
    status_note: >-
      Manoeuvre and 5 s fit window sourced (HQ-secondary). The 10 % step size is a
      test-design choice: keep it small enough for the first-order fit.

  # Large amplitude: control power, the achievable rate in each direction (HQ-secondary).
  - id: ftm.pitch.control_power_steps.hover
    title: Pitch control power, full-stick steps both ways, hover
    axis: pitch
    input: {kind: step, amplitude_pct: [100.0, -100.0]}
    flight_condition: {regime: hover_low_speed, speed_m_s: 0.0}
    metrics: [control_power]
    mte_class: [tracking, all_other]
    criteria: [ads33e.control_power.pitch.hover]
    source: HQ-secondary (minimum achievable rate, hover/low speed, rate response types)
    status: provisional
    status_note: >-
      The criterion is provisional (HQ-secondary); the reference does not describe the input,
      full control travel in each direction is the test design that reaches the achievable rate.
      The agility row is chosen when the result is judged.

  - id: ftm.roll.control_power_steps.hover
    title: Roll control power, full-stick steps both ways, hover
    axis: roll
    input: {kind: step, amplitude_pct: [100.0, -100.0]}
    flight_condition: {regime: hover_low_speed, speed_m_s: 0.0}
    metrics: [control_power]
    mte_class: [tracking, all_other]
    criteria: [ads33e.control_power.roll.hover]
    source: HQ-secondary (minimum achievable rate, hover/low speed, rate response types)
    status: provisional
    status_note: >-
      The criterion is provisional (HQ-secondary); the reference does not describe the input,
      full control travel in each direction is the test design that reaches the achievable rate.
      The agility row is chosen when the result is judged.

  - id: ftm.yaw.control_power_steps.hover
    title: Yaw control power, full-pedal steps both ways, hover
    axis: yaw
    input: {kind: step, amplitude_pct: [100.0, -100.0]}
    flight_condition: {regime: hover_low_speed, speed_m_s: 0.0}
    metrics: [control_power]
    mte_class: [tracking, all_other]
    criteria: [ads33e.control_power.yaw.hover]
    source: HQ-secondary (minimum achievable rate, hover/low speed, rate response types)
    status: provisional
    status_note: >-
      The criterion is provisional (HQ-secondary); the reference does not describe the input,
      full control travel in each direction is the test design that reaches the achievable rate.
      The agility row is chosen when the result is judged.

  # Interaxis coupling, hover: peak off-axis attitude within 4 s over the on-axis attitude at 4 s,
  # for aggressive/tracking MTEs (HQ-secondary).
  - id: ftm.pitch.coupling_step.hover
    title: Pitch step for pitch-to-roll coupling, hover
    axis: pitch
    input: {kind: step, amplitude_pct: 25.0}
    flight_condition: {regime: hover_low_speed, speed_m_s: 0.0}
    metrics: [coupling]
    mte_class: [tracking]
    agility: aggressive
    criteria: [ads33e.coupling.pitch_to_roll.hover.tracking]
    record_s: 4.0
    source: HQ-secondary (off-axis attitude ratio within 4 s)
    status: provisional
    status_note: >-
      Ratio and 4 s window from a single secondary source (HQ-secondary), for aggressive and
      tracking MTEs. The reference does not describe the input: the step and its 25 % size are
      test-design choices.

  - id: ftm.roll.coupling_step.hover
    title: Roll step for roll-to-pitch coupling, hover
    axis: roll
    input: {kind: step, amplitude_pct: 25.0}
    flight_condition: {regime: hover_low_speed, speed_m_s: 0.0}
    metrics: [coupling]
    mte_class: [tracking]
    agility: aggressive
    criteria: [ads33e.coupling.roll_to_pitch.hover.tracking]
    record_s: 4.0
    source: HQ-secondary (off-axis attitude ratio within 4 s)
    status: provisional
    status_note: >-
      Ratio and 4 s window from a single secondary source (HQ-secondary), for aggressive and
      tracking MTEs. The reference does not describe the input: the step and its 25 % size are
      test-design choices.

  - id: ftm.heave.yaw_coupling_step.hover
    title: Collective step for yaw due to collective, hover
    axis: heave
    input: {kind: step, amplitude_pct: 25.0}
    flight_condition: {regime: hover_low_speed, speed_m_s: 0.0}
    metrics: [coupling]
    mte_class: [tracking, all_other]
    criteria: []
    source: >-
      ADS-33E-PRF interaxis coupling, yaw due to collective; adapted for an eVTOL whose yaw comes
      from differential rotor torque (PoliMi-eVTOL). No public numbers.
    status: illustrative
    status_note: >-
      HQ-secondary covers pitch-roll coupling only; no criterion for yaw due to collective is
      encoded in ads33e.yaml, so the yaw response is recorded without a Level. The step and its
      25 % size are test-design choices.

  # Mid-term response: doublets exciting the attitude modes for their damping (HQ-secondary).
  - id: ftm.pitch.doublet.hover
    title: Pitch doublet for the mid-term modes, hover
    axis: pitch
    input: {kind: doublet, amplitude_pct: 10.0, width_s: 1.0}
    flight_condition: {regime: hover_low_speed, speed_m_s: 0.0}
    metrics: [modes]
    mte_class: [tracking, all_other]
    criteria: [ads33e.mid_term.pitch.hover]
    source: >-
      HQ-secondary (mid-term damping); doublet input after the dynamic-stability tests of
      FAA-Part-60-C2A (2.c.3.b, cruise), adapted to hover
    status: illustrative
    status_note: >-
      The references give the damping criterion, not a hover test input; the doublet is adapted
      from an FSTD cruise test. Width and amplitude are test-design choices: set the width near
      half the period of the mode to be excited.

  - id: ftm.roll.doublet.hover
    title: Roll doublet for the mid-term modes, hover
    axis: roll
    input: {kind: doublet, amplitude_pct: 10.0, width_s: 1.0}
    flight_condition: {regime: hover_low_speed, speed_m_s: 0.0}
    metrics: [modes]
    mte_class: [tracking, all_other]
    criteria: [ads33e.mid_term.roll.hover]
    source: >-
      HQ-secondary (mid-term damping); doublet input after the dynamic-stability tests of
      FAA-Part-60-C2A (2.c.3.b, cruise), adapted to hover
    status: illustrative
    status_note: >-
      The references give the damping criterion, not a hover test input; the doublet is adapted
      from an FSTD cruise test. Width and amplitude are test-design choices: set the width near
      half the period of the mode to be excited.

  - id: ftm.yaw.doublet.hover
    title: Yaw doublet for the mid-term modes, hover
    axis: yaw
    input: {kind: doublet, amplitude_pct: 10.0, width_s: 1.0}
    flight_condition: {regime: hover_low_speed, speed_m_s: 0.0}
    metrics: [modes]
    mte_class: [tracking, all_other]
    criteria: [ads33e.mid_term.yaw.hover]
    source: >-
      HQ-secondary (mid-term damping); doublet input after the dynamic-stability tests of
      FAA-Part-60-C2A (2.c.3.b, cruise), adapted to hover
    status: illustrative
    status_note: >-
      The references give the damping criterion, not a hover test input; the doublet is adapted
      from an FSTD cruise test. Width and amplitude are test-design choices: set the width near
      half the period of the mode to be excited.
