# CS-FSTD(H) helicopter FSTD validation tests and tolerances, applied to eVTOL model fidelity.
#
# Every test, check and number below is re-expressed from the public sources
# FAA-Part-60-C2A (46 tests; the values of FAA 14 CFR Part 60 Appendix C Table C2A,
# which shares its JAR-FSTD H lineage with EASA CS-FSTD(H)). hqcert.fidelity.tolerances reads the
# file (load_tolerances) and applies it (band, compare_time_history, evaluate_test, free_response,
# dynamic_stability, transport_delay).
#
# Status words (requirements/README.md): a test is `sourced` when the reference reads it with
# high confidence in the Part 60 table, `provisional` otherwise (medium confidence: a single
# secondary source or a value the reference flags for checking against CS-FSTD(H)).
#
# Test fields: id (Part 60 App. C numbering; EASA uses roman sub-items, e.g. 2.d.3.i), name,
# section, flight_condition, levels_faa_ffs (FAA helicopter FFS levels B, C, D; null where the
# marks are not legible), levels_note, source (keys of `sources`), confidence, status,
# applicable_evtol (true, false or partial, with applicable_evtol_note; the reference flags only
# the tests that do not apply or apply in part, the others apply through `evtol_mapping`), note,
# checks.
#
# Check fields, one tolerance on one quantity:
#   quantity, unit       the compared quantity and the unit of `abs` (and of the data)
#   abs                  tolerance in `unit`
#   rel, rel_basis       tolerance as a fraction of a basis (see tolerance_semantics.rel_basis):
#                        full_scale, reference_value, change_from_trim, reference_change
#   full_scale           the full-scale value for rel_basis full_scale, in `unit`: 100 for
#                        quantities in percent of their maximum or of travel (derived, not a
#                        table value); absent where the unit gives none (the run supplies it)
#   rule                 greater_of: band = max(abs, rel * |basis|);
#                        either_may_be_used: members of an alternative_group are alternatives
#   alternative_group    checks sharing a group: any one member within its tolerance suffices
#   rel_per_period_index the control-dynamics period tolerance T_Pn = rel_per_period_index * (n+1)
#                        (source text "0.10*(n+1)"; n = 0 is the time to the first zero crossing)
#   rel_of               the quantity whose reference value is the basis (A1 for later overshoots)
#   abs_si               the table's SI equivalent of `abs` (used for data in SI units)
#   max                  upper limit per FFS level (latency, transport delay), in `unit`
#   window_s             compared window from the start of the record (control release) [s]
#   response             oscillatory / non_oscillatory: the check applies to that response only
#   applies, also, note  the reference's conditions and remarks, verbatim
#   source               set only on a check that is not a table row (taken from the method text)

schema_version: 1
document: CS-FSTD(H)
title: >-
  Helicopter FSTD validation tests and tolerances (FAA 14 CFR Part 60 App. C Table C2A; numbers
  corroborated for EASA CS-FSTD(H) by an FTD-1 QTG tool)
reference: >-
  FAA 14 CFR Part 60 Appendix C, Table C2A (FAA-Part-60-C2A), applied with the rules of
  SysID-practice.
notes:
  - >-
    Test ids follow Part 60 App. C; CS-FSTD(H) uses the same scheme with roman sub-items
    (2.d.3.i, 2.d.3.ii) (NVG).
  - >-
    The values are those of FAA 14 CFR Part 60 Appendix C Table C2A, which shares its lineage
    (JAR-FSTD H) with CS-FSTD(H); an EASA CS-FSTD(H) FTD Level 1 QTG tool carries the same values
    for 18 tests. EASA attribution: medium confidence.
  - >-
    levels_faa_ffs lists FAA helicopter FFS levels (B, C, D; no Level A helicopter FFS). null =
    marks not legible. EASA levels (FFS A-D, FTD 1-3, FNPT) not retrieved.
  - >-
    Expanded from the reference: the YAML anchors are written out per test; the alternative of
    1.a.2 (rotor speed change for power turbine speed change) is a second check in the
    alternative_group speed_change; the period tolerance "0.10*(n+1)" of 2.a.5 is
    rel_per_period_index 0.1; 2.a.5 carries the overdamped time-to-90 % check of the
    control-dynamics method as a sixth check.

sources:
  P60C: >-
    14 CFR Part 60 App. C, Attachment 2, Table C2A (1-1-19 eCFR print) via
    http://www.faraim.org.s3-website-us-east-1.amazonaws.com/faa/far/14CFR/vol2/part60/<N>/page-<N>.html
  P60D: 14 CFR Part 60 App. D, Attachment 2, Table D2A (helicopter FTD), same host
  NVG: >-
    public CS-FSTD(H) FTD Level 1 QTG generator (NVGSIM, qtg_data_structure.py), recurrent
    tolerances

tolerance_semantics:
  greater_of: >-
    When abs and rel are both given the less restrictive value may be used: band = max(abs,
    rel * |basis|). Source: Part 60 App. A/B Att. 2 para 2.b ('When two tolerance values are given
    for a parameter, the less restrictive may be used unless otherwise indicated').
  either_may_be_used: >-
    Alternative quantities (alternative_group): demonstrating any one member within its tolerance
    is sufficient (table wording '... or ...').
  rel_basis:
    full_scale: >-
      Percent-only tolerance: fraction of the maximum value of the parameter within its normal
      operating range measured from neutral/zero (App. A/B para 2.b). E.g. control position +-5 %
      = 5 % of travel; torque +-3 % = 3 percentage points of max torque.
    reference_value: >-
      Fraction of the reference (flight-test) value of the compared quantity, e.g. peak rate,
      attitude change, period (interpretation; not stated explicitly).
    change_from_trim: Fraction of the reference change of the parameter from its trim value.
    reference_change: Fraction of the total change of the parameter in the reference test.
  time_histories: >-
    Results are time histories unless the table allows snapshots; a test fails when results fall
    outside the tolerance(s) (App. C para 11.b(2)); modelling correct only at test points is not
    acceptable (App. A 2.e).
  non_flight_test_reference: >-
    Engineering-simulator reference data must be reproduced within 20 % of the corresponding
    flight-test tolerance (App. C para 11.a).
  low_speed_airspeed: >-
    For take-off/landing tests with speed range < 40 kt the airspeed tolerance may be applied to
    ground speed (App. C 1.c, 1.j).
  application: >-
    How hqcert applies the rules. A time history fails where |model - reference| exceeds the band
    at any sample of the compared window (window_s from the start of the record, else the whole
    record); snapshots are compared point by point; data with one column per channel (per-rotor
    speeds) are compared column by column. reference_value on a time history is the reference at
    each sample (rel * |reference(t)|) unless the run gives a scalar basis (e.g. the peak rate).
    change_from_trim needs the trim value of the parameter; reference_change is the run's value,
    else the range (max - min) of the reference over the window, else |reference| of a snapshot
    that is itself a change. Engineering-simulator reference data multiply every band by 0.2. A
    check whose response differs from the run's response does not apply. A check without data or
    without its basis is not assessed (never a pass); a test passes when every applicable check
    outside an alternative group passes and every alternative group has a passing member.

control_dynamics:
  source: P60C page 361 (pdf.txt); P60D page 453
  procedure: >-
    align steady-state values, then compare first zero crossing, periods and overshoot peaks;
    simulator must be critically damped if the helicopter is
  significant_overshoot_threshold: 0.05
  residual_band_T_Ad: 0.05
  overshoot_count_tolerance: 1
  T_P0: 0.1
  T_P1: 0.2
  T_P2: 0.3
  T_Pn_per_index: 0.1
  T_A1: 0.1
  T_An: 0.2
  amplitude_note: >-
    The reference's method block prints "T_An: 0.10 of A1": every overshoot tolerance is a
    fraction of A1, the first overshoot's reference amplitude. The 2.a.5 row (first overshoot
    +-10 %, second and later +-20 %) and SysID-practice ("first overshoot +-10 % of A1, later ones
    +-20 %") give the fractions: T_A1 0.10 for A1 and T_An 0.20 of A1 for A2, A3, ...; set T_An
    to 0.1 to apply the printed method value to the later overshoots too.
  overdamped_time_to_90pct_tolerance: 0.1
  note: >-
    Fractions of the reference value: periods T_Pn of Pn (P0 the time to the first zero crossing,
    Pn the n-th full cycle); overshoot thresholds and the residual band of the initial
    displacement Ad; T_Pn = T_Pn_per_index * (n+1) for n > 2.

# eVTOL quantities for the helicopter ones. A check on a helicopter quantity reads the data under
# the helicopter name or, failing that, under `evtol_quantity` and then the `alternatives` in
# order. The check's tolerance, unit and full scale stay those of the table: percent quantities
# are percent of their maximum (100 % full scale), percent_travel of the inceptor's travel.
evtol_mapping:
  collective_control_position:
    evtol_quantity: heave_command
    unit: percent_travel
    alternatives: [rotor_throttle_per_rotor]
    note: >-
      Collective lever or heave (vertical) command inceptor position, % of its travel. Where a
      check gives the position in in (mm), give the inceptor position in that unit. For a
      fixed-pitch, variable-RPM vehicle whose augmented heave inceptor trims at neutral, each
      rotor's throttle (% of its maximum speed) is its collective: the PoliMi-eVTOL study compares
      per-rotor throttle with this ±5 % band, one check per rotor (hqcert.fidelity.cards).
  torque:
    evtol_quantity: total_shaft_power
    unit: percent
    alternatives: [mean_rotor_speed]
    note: >-
      Default: total shaft power of the lift and propulsion rotors in % of its maximum in the
      normal operating range, the power-required measure that main-rotor torque is in the trim
      and performance tests. mean_rotor_speed (% of nominal) may be given instead for a
      fixed-pitch vehicle that trims by rotor speed; it is not the default because rotor_speed
      already compares every rotor's speed.
  rotor_speed:
    evtol_quantity: rotor_speed_per_rotor
    unit: percent
    note: >-
      Per-rotor RPM in % of that rotor's nominal RPM, one column per rotor (samples x rotors);
      every rotor must stay within the band.
  longitudinal_control_position:
    evtol_quantity: longitudinal_stick_position
    unit: percent_travel
    note: Pitch inceptor (longitudinal stick), % of its travel.
  lateral_control_position:
    evtol_quantity: lateral_stick_position
    unit: percent_travel
    note: Roll inceptor (lateral stick), % of its travel.
  directional_control_position:
    evtol_quantity: pedal_position
    unit: percent_travel
    note: Yaw inceptor (pedals or stick twist), % of its travel.

tests:
  - id: 1.a.1.a
    name: Engine start and acceleration (transient)
    section: 1. Performance / 1.a Engine assessment
    flight_condition: Ground, rotor brake used and not used (if applicable); start sequence
      to idle and idle to operating RPM
    levels_faa_ffs: [B, C, D]
    source: P60C page 336
    confidence: high
    status: sourced
    applicable_evtol: false
    checks:
      - quantity: light_off_time
        unit: s
        abs: 1.0
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of
      - {quantity: torque, unit: percent, rel: 0.05, rel_basis: full_scale, full_scale: 100}
      - {quantity: rotor_speed, unit: percent, rel: 0.03, rel_basis: full_scale, full_scale: 100}
      - {quantity: fuel_flow, rel: 0.1, rel_basis: full_scale}
      - quantity: gas_generator_speed
        unit: percent
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100
      - quantity: power_turbine_speed
        unit: percent
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100
      - {quantity: gas_turbine_temperature, unit: degC, abs: 30}

  - id: 1.a.1.b
    name: Steady-state idle and operating RPM
    section: 1. Performance / 1.a Engine assessment
    flight_condition: Ground; snapshots allowed
    levels_faa_ffs: [B, C, D]
    source: P60C page 336
    confidence: high
    status: sourced
    applicable_evtol: false
    checks:
      - {quantity: torque, unit: percent, rel: 0.03, rel_basis: full_scale, full_scale: 100}
      - {quantity: rotor_speed, unit: percent, rel: 0.015, rel_basis: full_scale, full_scale: 100}
      - {quantity: fuel_flow, rel: 0.05, rel_basis: full_scale}
      - quantity: gas_generator_speed
        unit: percent
        rel: 0.02
        rel_basis: full_scale
        full_scale: 100
      - quantity: power_turbine_speed
        unit: percent
        rel: 0.02
        rel_basis: full_scale
        full_scale: 100
      - {quantity: turbine_gas_temperature, unit: degC, abs: 20}

  - id: 1.a.2
    name: Power turbine speed trim
    section: 1. Performance / 1.a Engine assessment
    flight_condition: Ground; trim actuation both directions
    levels_faa_ffs: [B, C, D]
    source: P60C page 336
    confidence: high
    status: sourced
    applicable_evtol: false
    checks:
      - quantity: power_turbine_speed_change
        rel: 0.1
        rel_basis: reference_change
        rule: either_may_be_used
        alternative_group: speed_change
      - quantity: rotor_speed_change
        unit: percent_NR
        abs: 0.5
        rule: either_may_be_used
        alternative_group: speed_change
        note: the source's alternative to power_turbine_speed_change

  - id: 1.a.3
    name: Engine and rotor speed governing
    section: 1. Performance / 1.a Engine assessment
    flight_condition: Climb and descent; step collective input
    levels_faa_ffs: [B, C, D]
    source: P60C page 336; NVG
    confidence: high
    status: sourced
    applicable_evtol: partial
    applicable_evtol_note: rotor/propulsor speed governing
    checks:
      - {quantity: torque, unit: percent, rel: 0.05, rel_basis: full_scale, full_scale: 100}
      - {quantity: rotor_speed, unit: percent, rel: 0.015, rel_basis: full_scale, full_scale: 100}

  - id: 1.b.1
    name: Minimum radius turn
    section: 1. Performance / 1.b Surface operations
    flight_condition: Ground; brake pedal position and pressure matched if brakes used
    levels_faa_ffs: [B, C, D]
    source: P60C page 336
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - quantity: turn_radius
        unit: ft
        abs: 3
        rel: 0.2
        rel_basis: reference_value
        rule: greater_of
        abs_si: {value: 0.9, unit: m}

  - id: 1.b.2
    name: Rate of turn vs pedal deflection, brake application or nosewheel angle
    section: 1. Performance / 1.b Surface operations
    flight_condition: Ground/take-off
    levels_faa_ffs: [B, C, D]
    source: P60C page 337
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - quantity: turn_rate
        unit: deg/s
        abs: 2
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of

  - id: 1.b.3
    name: Taxi
    section: 1. Performance / 1.b Surface operations
    flight_condition: Ground; specific ground speed, wind and density altitude
    levels_faa_ffs: [B, C, D]
    source: P60C page 337
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - {quantity: pitch_angle, unit: deg, abs: 1.5}
      - {quantity: torque, unit: percent, rel: 0.03, rel_basis: full_scale, full_scale: 100}
      - quantity: longitudinal_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100
      - quantity: lateral_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100
      - quantity: directional_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100
      - quantity: collective_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100

  - id: 1.b.4
    name: Brake effectiveness
    section: 1. Performance / 1.b Surface operations
    flight_condition: Ground
    levels_faa_ffs: [B, C, D]
    source: P60C page 337
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - {quantity: time, rel: 0.1, rel_basis: reference_value}
      - {quantity: distance, rel: 0.1, rel_basis: reference_value}

  - id: 1.c.1
    name: Take-off, all engines
    section: 1. Performance / 1.c Take-off
    flight_condition: Ground/take-off and initial segment of climb; running take-off (Level
      B) or take-off from hover (Levels C, D); record from initiation to >= 200 ft (61
      m) AGL; Level B criteria only above effective translational lift
    levels_faa_ffs: [B, C, D]
    levels_note: third X mark truncated in the excerpt
    source: P60C page 337; NVG
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - quantity: airspeed
        unit: kt
        abs: 3
        note: may be applied to ground speed when the test speed range is < 40 kt
      - {quantity: altitude, unit: ft, abs: 20, abs_si: {value: 6.1, unit: m}}
      - {quantity: torque, unit: percent, rel: 0.03, rel_basis: full_scale, full_scale: 100}
      - {quantity: rotor_speed, unit: percent, rel: 0.015, rel_basis: full_scale, full_scale: 100}
      - quantity: vertical_velocity
        unit: ft/min
        abs: 100
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of
        abs_si: {value: 0.5, unit: m/s}
      - {quantity: pitch_attitude, unit: deg, abs: 1.5}
      - {quantity: bank_attitude, unit: deg, abs: 2}
      - {quantity: heading, unit: deg, abs: 2}
      - quantity: longitudinal_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100
      - quantity: lateral_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100
      - quantity: directional_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100
      - quantity: collective_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100

  - id: 1.c.2
    name: One engine inoperative, continued take-off
    section: 1. Performance / 1.c Take-off
    flight_condition: OEI
    levels_faa_ffs: null
    source: NVG (FAA text truncated)
    confidence: medium
    status: provisional
    applicable_evtol: true
    note: FAA tolerance text not visible; parameter set taken from the EASA FTD-1 QTG
      tool, identical to 1.c.1 without vertical velocity
    checks:
      - quantity: airspeed
        unit: kt
        abs: 3
        note: may be applied to ground speed when the test speed range is < 40 kt
      - {quantity: altitude, unit: ft, abs: 20, abs_si: {value: 6.1, unit: m}}
      - {quantity: torque, unit: percent, rel: 0.03, rel_basis: full_scale, full_scale: 100}
      - {quantity: rotor_speed, unit: percent, rel: 0.015, rel_basis: full_scale, full_scale: 100}
      - {quantity: pitch_attitude, unit: deg, abs: 1.5}
      - {quantity: bank_attitude, unit: deg, abs: 2}
      - {quantity: heading, unit: deg, abs: 2}
      - quantity: longitudinal_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100
      - quantity: lateral_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100
      - quantity: directional_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100
      - quantity: collective_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100

  - id: 1.c.3
    name: One engine inoperative, rejected take-off
    section: 1. Performance / 1.c Take-off
    flight_condition: Ground, take-off; time history from take-off point to touchdown,
      near limiting performance
    levels_faa_ffs: [C, D]
    source: P60C page 338
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - {quantity: airspeed, unit: kt, abs: 3}
      - {quantity: altitude, unit: ft, abs: 20, abs_si: {value: 6.1, unit: m}}
      - {quantity: torque, unit: percent, rel: 0.03, rel_basis: full_scale, full_scale: 100}
      - {quantity: rotor_speed, unit: percent, rel: 0.015, rel_basis: full_scale, full_scale: 100}
      - {quantity: pitch_attitude, unit: deg, abs: 1.5}
      - {quantity: roll_angle, unit: deg, abs: 1.5}
      - {quantity: heading, unit: deg, abs: 2}
      - quantity: longitudinal_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100
      - quantity: lateral_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100
      - quantity: directional_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100
      - quantity: collective_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100
      - quantity: distance
        unit: ft
        abs: 100
        rel: 0.075
        rel_basis: reference_value
        rule: greater_of
        abs_si: {value: 30, unit: m}

  - id: 1.d
    name: Hover performance
    section: 1. Performance
    flight_condition: In ground effect (IGE) and out of ground effect (OGE); light and
      heavy gross weight; snapshots allowed
    levels_faa_ffs: [C, D]
    source: P60C page 338; NVG
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - {quantity: torque, unit: percent, rel: 0.03, rel_basis: full_scale, full_scale: 100}
      - {quantity: pitch_attitude, unit: deg, abs: 1.5}
      - {quantity: bank_attitude, unit: deg, abs: 1.5}
      - quantity: longitudinal_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100
      - quantity: lateral_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100
      - quantity: directional_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100
      - quantity: collective_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100

  - id: 1.e
    name: Vertical climb performance
    section: 1. Performance
    flight_condition: From OGE hover; light and heavy gross weight; snapshots allowed
    levels_faa_ffs: [C, D]
    source: P60C page 338; NVG
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - quantity: vertical_velocity
        unit: ft/min
        abs: 100
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of
        abs_si: {value: 0.5, unit: m/s}
      - quantity: directional_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100
      - quantity: collective_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100

  - id: 1.f
    name: Level flight performance and trimmed flight control positions
    section: 1. Performance
    flight_condition: Cruise, augmentation on and off; two gross weight/CG combinations;
      trim speeds throughout the airspeed envelope; snapshots allowed (validates speeds
      above max-endurance speed)
    levels_faa_ffs: null
    levels_note: X marks illegible in the page rendering
    source: P60C page 339; NVG
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - {quantity: torque, unit: percent, rel: 0.03, rel_basis: full_scale, full_scale: 100}
      - {quantity: pitch_attitude, unit: deg, abs: 1.5}
      - {quantity: sideslip_angle, unit: deg, abs: 2}
      - quantity: longitudinal_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100
      - quantity: lateral_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100
      - quantity: directional_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100
      - quantity: collective_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100

  - id: 1.g
    name: Climb performance and trimmed flight control positions
    section: 1. Performance
    flight_condition: All engines and one engine inoperative; augmentation on and off;
      normal climb power; two GW/CG combinations; snapshots allowed
    levels_faa_ffs: [B, C, D]
    source: P60C page 339
    confidence: high
    status: sourced
    applicable_evtol: true
    note: CFR prints '(6.1m/sec)' for 100 fpm here (misprint; 100 fpm = 0.51 m/s). EASA
      FTD-1 tool additionally lists airspeed +-3 kt
    checks:
      - quantity: vertical_velocity
        unit: ft/min
        abs: 100
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of
        abs_si: {value: 0.5, unit: m/s}
      - {quantity: pitch_attitude, unit: deg, abs: 1.5}
      - {quantity: sideslip_angle, unit: deg, abs: 2}
      - quantity: longitudinal_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100
      - quantity: lateral_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100
      - quantity: directional_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100
      - quantity: collective_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100

  - id: 1.h.1
    name: Descent performance and trimmed flight control positions
    section: 1. Performance / 1.h Descent
    flight_condition: At or near 1,000 fpm (5 m/s) rate of descent at normal approach
      speed; augmentation on and off; two GW/CG combinations; snapshots allowed
    levels_faa_ffs: [B, C, D]
    source: P60C page 339; NVG
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - {quantity: torque, unit: percent, rel: 0.03, rel_basis: full_scale, full_scale: 100}
      - {quantity: pitch_attitude, unit: deg, abs: 1.5}
      - {quantity: sideslip_angle, unit: deg, abs: 2}
      - quantity: longitudinal_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100
      - quantity: lateral_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100
      - quantity: directional_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100
      - quantity: collective_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100

  - id: 1.i
    name: Autorotative entry
    section: 1. Performance
    flight_condition: Cruise or climb; rapid throttle reduction to idle (maximum-range
      speed in cruise, or Vy near MCP in climb)
    levels_faa_ffs: [C, D]
    source: P60C page 340
    confidence: high
    status: sourced
    applicable_evtol: false
    checks:
      - {quantity: rotor_speed, unit: percent, rel: 0.03, rel_basis: full_scale, full_scale: 100}
      - {quantity: pitch_attitude, unit: deg, abs: 2}
      - {quantity: roll_attitude, unit: deg, abs: 3}
      - {quantity: yaw_attitude, unit: deg, abs: 5}
      - {quantity: airspeed, unit: kt, abs: 5}
      - quantity: vertical_velocity
        unit: ft/min
        abs: 200
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of
        abs_si: {value: 1.0, unit: m/s}

  - id: 1.j.1
    name: Landing, all engines
    section: 1. Performance / 1.j Landing
    flight_condition: Approach; running landing (Level B) or approach to hover (Levels
      C, D); Level B criteria only above effective translational lift
    levels_faa_ffs: [B, C, D]
    source: P60C page 340; NVG
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - quantity: airspeed
        unit: kt
        abs: 3
        note: may be applied to ground speed when the test speed range is < 40 kt
      - {quantity: altitude, unit: ft, abs: 20, abs_si: {value: 6.1, unit: m}}
      - {quantity: torque, unit: percent, rel: 0.03, rel_basis: full_scale, full_scale: 100}
      - {quantity: rotor_speed, unit: percent, rel: 0.015, rel_basis: full_scale, full_scale: 100}
      - {quantity: pitch_attitude, unit: deg, abs: 1.5}
      - {quantity: bank_attitude, unit: deg, abs: 1.5}
      - {quantity: heading, unit: deg, abs: 2}
      - quantity: longitudinal_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100
      - quantity: lateral_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100
      - quantity: directional_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100
      - quantity: collective_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100

  - id: 1.j.2
    name: Landing, one engine inoperative
    section: 1. Performance / 1.j Landing
    flight_condition: Approach
    levels_faa_ffs: null
    levels_note: marks truncated
    source: P60C page 340; NVG
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - quantity: airspeed
        unit: kt
        abs: 3
        note: may be applied to ground speed when the test speed range is < 40 kt
      - {quantity: altitude, unit: ft, abs: 20, abs_si: {value: 6.1, unit: m}}
      - {quantity: torque, unit: percent, rel: 0.03, rel_basis: full_scale, full_scale: 100}
      - {quantity: rotor_speed, unit: percent, rel: 0.015, rel_basis: full_scale, full_scale: 100}
      - {quantity: pitch_attitude, unit: deg, abs: 1.5}
      - {quantity: bank_attitude, unit: deg, abs: 1.5}
      - {quantity: heading, unit: deg, abs: 2}
      - quantity: longitudinal_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100
      - quantity: lateral_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100
      - quantity: directional_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100
      - quantity: collective_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100

  - id: 1.j.3
    name: Balked landing
    section: 1. Performance / 1.j Landing
    flight_condition: Approach; manoeuvre initiated from a stabilised approach at the
      landing decision point (LDP)
    levels_faa_ffs: null
    levels_note: marks not legible
    source: P60C page 341 (pdf.txt)
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - quantity: airspeed
        unit: kt
        abs: 3
        note: may be applied to ground speed when the test speed range is < 40 kt
      - {quantity: altitude, unit: ft, abs: 20, abs_si: {value: 6.1, unit: m}}
      - {quantity: torque, unit: percent, rel: 0.03, rel_basis: full_scale, full_scale: 100}
      - {quantity: rotor_speed, unit: percent, rel: 0.015, rel_basis: full_scale, full_scale: 100}
      - {quantity: pitch_attitude, unit: deg, abs: 1.5}
      - {quantity: bank_attitude, unit: deg, abs: 1.5}
      - {quantity: heading, unit: deg, abs: 2}
      - quantity: longitudinal_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100
      - quantity: lateral_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100
      - quantity: directional_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100
      - quantity: collective_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100

  - id: 1.j.4
    name: Autorotational landing
    section: 1. Performance / 1.j Landing
    flight_condition: From a stabilised autorotative descent to touchdown; alternatives
      (simulated flare at altitude / power-on termination) may be agreed
    levels_faa_ffs: null
    source: P60C page 341 (pdf.txt)
    confidence: high
    status: sourced
    applicable_evtol: false
    checks:
      - {quantity: torque, unit: percent, rel: 0.03, rel_basis: full_scale, full_scale: 100}
      - {quantity: rotor_speed, unit: percent, rel: 0.03, rel_basis: full_scale, full_scale: 100}
      - quantity: vertical_velocity
        unit: ft/min
        abs: 100
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of
        abs_si: {value: 0.5, unit: m/s}
      - {quantity: pitch_attitude, unit: deg, abs: 2}
      - {quantity: bank_attitude, unit: deg, abs: 2}
      - {quantity: heading, unit: deg, abs: 5}
      - quantity: longitudinal_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100
      - quantity: lateral_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100
      - quantity: directional_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100
      - quantity: collective_control_position
        unit: percent_travel
        rel: 0.1
        rel_basis: full_scale
        full_scale: 100

  - id: 2.a.1
    name: Cyclic force vs position
    section: 2. Handling qualities / 2.a Control system mechanical characteristics
    flight_condition: Ground, static; hydraulics pressurised; trim on and off; friction
      off; augmentation on and off; uninterrupted sweep to the stops (not required with
      aircraft-hardware modular controllers)
    levels_faa_ffs: [B, C, D]
    source: P60C page 342; NVG
    confidence: medium
    status: provisional
    applicable_evtol: true
    checks:
      - quantity: breakout_force
        unit: lbf
        abs: 0.25
        rel: 0.25
        rel_basis: reference_value
        rule: greater_of
        abs_si: {value: 0.112, unit: daN}
      - quantity: force
        unit: lbf
        abs: 1.0
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of
        abs_si: {value: 0.224, unit: daN}
        note: CFR prints '1.0 lb. (0.224 daN)' - internally inconsistent (1 lbf = 0.445
          daN); EASA FTD-1 tool uses 2.24 N (0.224 daN) for cyclic force; verify against
          CS-FSTD(H)

  - id: 2.a.2
    name: Collective and pedals force vs position
    section: 2. Handling qualities / 2.a Control system mechanical characteristics
    flight_condition: As 2.a.1
    levels_faa_ffs: [B, C, D]
    source: P60C page 342; NVG
    confidence: medium
    status: provisional
    applicable_evtol: true
    checks:
      - quantity: breakout_force
        unit: lbf
        abs: 0.5
        rel: 0.25
        rel_basis: reference_value
        rule: greater_of
        abs_si: {value: 0.224, unit: daN}
      - quantity: force
        unit: lbf
        abs: 1.0
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of
        abs_si: {value: 0.448, unit: daN}
        note: CFR prints '(0.224 daN)'; EASA FTD-1 tool uses 4.48 N (0.448 daN)

  - id: 2.a.3
    name: Brake pedal force vs position
    section: 2. Handling qualities / 2.a Control system mechanical characteristics
    flight_condition: Ground, static
    levels_faa_ffs: [B, C, D]
    source: P60C page 342
    confidence: high
    status: sourced
    applicable_evtol: false
    checks:
      - quantity: brake_pedal_force
        unit: lbf
        abs: 5
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of
        abs_si: {value: 2.224, unit: daN}

  - id: 2.a.4
    name: Trim system rate (all applicable systems)
    section: 2. Handling qualities / 2.a Control system mechanical characteristics
    flight_condition: Ground, static; trim on; friction off; tolerance applies to the
      recorded trim rate
    levels_faa_ffs: [B, C, D]
    source: P60C page 342; P60D page 443; NVG
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - {quantity: trim_rate, rel: 0.1, rel_basis: reference_value}

  - id: 2.a.5
    name: Control dynamics (all axes)
    section: 2. Handling qualities / 2.a Control system mechanical characteristics
    flight_condition: Hover/cruise; trim on; friction off; normal displacement (25-50
      % of full throw) in both directions per axis; irreversible systems may be tested
      ground/static
    levels_faa_ffs: [C, D]
    levels_note: two X marks in pdf text; read as C, D
    source: P60C page 343; P60D page 443; control-dynamics method P60C page 361
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - quantity: time_to_first_zero_crossing
        unit: s
        rel: 0.1
        rel_basis: reference_value
        response: oscillatory
      - quantity: period_n
        unit: s
        rel_per_period_index: 0.1
        rel_basis: reference_value
        response: oscillatory
        note: N/n = sequential full-cycle period index
      - quantity: first_overshoot_amplitude
        rel: 0.1
        rel_basis: reference_value
        response: oscillatory
      - quantity: subsequent_overshoot_amplitude
        rel: 0.2
        rel_basis: reference_value
        rel_of: first_overshoot_amplitude
        response: oscillatory
        note: only overshoots > 5 % of initial displacement count
      - {quantity: number_of_significant_overshoots, unit: count, abs: 1, response: oscillatory}
      - quantity: time_to_90_percent
        unit: s
        rel: 0.1
        rel_basis: reference_value
        response: non_oscillatory
        source: 'control_dynamics (P60C page 361): critically damped and overdamped responses'
        note: time to complete 90 % of the change from the released position to steady
          state

  - id: 2.a.6
    name: Control system freeplay
    section: 2. Handling qualities / 2.a Control system mechanical characteristics
    flight_condition: Ground, static; hydraulics pressurised
    levels_faa_ffs: [C, D]
    levels_note: two X marks in pdf text; App D FTD lists 5, 6, 7
    source: P60C page 343
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - {quantity: freeplay, unit: in, abs: 0.1, abs_si: {value: 2.5, unit: mm}}

  - id: 2.b.1
    name: Trimmed flight control positions
    section: 2. Handling qualities / 2.b Low airspeed handling qualities
    flight_condition: 'Translational flight IGE: sideward, rearward and forward; augmentation
      on and off; several speed increments to the translational limits and 45 kt forward;
      snapshots allowed'
    levels_faa_ffs: [C, D]
    source: P60C page 343
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - {quantity: torque, unit: percent, rel: 0.03, rel_basis: full_scale, full_scale: 100}
      - {quantity: pitch_attitude, unit: deg, abs: 1.5}
      - {quantity: bank_attitude, unit: deg, abs: 2}
      - quantity: longitudinal_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100
      - quantity: lateral_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100
      - quantity: directional_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100
      - quantity: collective_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100

  - id: 2.b.2
    name: Critical azimuth
    section: 2. Handling qualities / 2.b Low airspeed handling qualities
    flight_condition: Stationary hover with relative wind from several azimuths incl.
      the most critical (details not retrieved)
    levels_faa_ffs: null
    source: P60C page 343 (pdf.txt)
    confidence: high
    status: sourced
    applicable_evtol: true
    note: tolerances read; flight-condition text and level marks not retrieved
    checks:
      - {quantity: torque, unit: percent, rel: 0.03, rel_basis: full_scale, full_scale: 100}
      - {quantity: pitch_attitude, unit: deg, abs: 1.5}
      - {quantity: bank_attitude, unit: deg, abs: 2}
      - quantity: longitudinal_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100
      - quantity: lateral_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100
      - quantity: directional_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100
      - quantity: collective_control_position
        unit: percent_travel
        rel: 0.05
        rel_basis: full_scale
        full_scale: 100

  - id: 2.b.3.a
    name: Longitudinal
    section: 2. Handling qualities / 2.b Low airspeed handling qualities / 2.b.3 Control
      response
    flight_condition: Hover in ground effect, augmentation on and off; step control input;
      'short time' test without entering translational flight; off-axis response must
      show correct trend (unaugmented)
    levels_faa_ffs: [C, D]
    source: P60C page 343; P60D (2014 ed. page 338)
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - quantity: pitch_rate
        unit: deg/s
        abs: 2
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of
      - quantity: pitch_attitude_change
        unit: deg
        abs: 1.5
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of

  - id: 2.b.3.b
    name: Lateral
    section: 2. Handling qualities / 2.b Low airspeed handling qualities / 2.b.3 Control
      response
    flight_condition: Hover in ground effect, augmentation on and off; step control input;
      'short time' test without entering translational flight; off-axis response must
      show correct trend (unaugmented)
    levels_faa_ffs: [C, D]
    source: P60C page 344
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - quantity: roll_rate
        unit: deg/s
        abs: 3
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of
      - quantity: roll_attitude_change
        unit: deg
        abs: 3
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of

  - id: 2.b.3.c
    name: Directional
    section: 2. Handling qualities / 2.b Low airspeed handling qualities / 2.b.3 Control
      response
    flight_condition: Hover in ground effect, augmentation on and off; step control input;
      'short time' test without entering translational flight; off-axis response must
      show correct trend (unaugmented)
    levels_faa_ffs: [C, D]
    source: P60C page 344
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - quantity: yaw_rate
        unit: deg/s
        abs: 2
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of
      - quantity: heading_change
        unit: deg
        abs: 2
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of

  - id: 2.b.3.d
    name: Vertical
    section: 2. Handling qualities / 2.b Low airspeed handling qualities / 2.b.3 Control
      response
    flight_condition: Hover, augmentation on and off; step control input
    levels_faa_ffs: [C, D]
    source: P60C page 344
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - {quantity: normal_acceleration, unit: g, abs: 0.1}

  - id: 2.c.1
    name: Control response
    section: 2. Handling qualities / 2.c Longitudinal handling qualities
    flight_condition: Cruise, augmentation on and off; two cruise airspeeds incl. minimum-power-required
      speed; step input; off-axis correct trend (unaugmented)
    levels_faa_ffs: [B, C, D]
    source: P60C page 344
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - quantity: pitch_rate
        unit: deg/s
        abs: 2
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of
      - quantity: pitch_attitude_change
        unit: deg
        abs: 1.5
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of

  - id: 2.c.2
    name: Static stability
    section: 2. Handling qualities / 2.c Longitudinal handling qualities
    flight_condition: FAA flight-condition text not retrieved; EASA FTD-1 QTG tool uses
      cruise (trim 120 KIAS, +-5/+-10 kt) and autorotation (trim 75 KIAS, +-10..20 kt)
      speed sweeps; force may be cross-plotted for irreversible systems; snapshots allowed
    levels_faa_ffs: null
    levels_note: marks not retrieved
    source: P60C page 344; NVG
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - quantity: longitudinal_control_position
        unit: in
        abs: 0.25
        rel: 0.1
        rel_basis: change_from_trim
        rule: greater_of
        abs_si: {value: 6.3, unit: mm}
        alternative_group: longitudinal
      - quantity: longitudinal_control_force
        unit: lbf
        abs: 0.5
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of
        abs_si: {value: 0.223, unit: daN}
        alternative_group: longitudinal
        note: position OR force may be used to show the match

  - id: 2.c.3.a
    name: Long-term response
    section: 2. Handling qualities / 2.c Longitudinal handling qualities / 2.c.3 Dynamic
      stability
    flight_condition: 'Cruise, augmentation on and off; periodic: three full cycles (6
      overshoots) or enough to determine time to half/double amplitude; may end early
      if divergent'
    levels_faa_ffs: [B, C, D]
    source: P60C page 345
    confidence: high
    status: sourced
    applicable_evtol: true
    note: non-periodic responses must show the same convergent/divergent character as
      flight test
    checks:
      - {quantity: period, unit: s, rel: 0.1, rel_basis: reference_value, response: oscillatory}
      - quantity: time_to_half_or_double_amplitude
        unit: s
        rel: 0.1
        rel_basis: reference_value
        alternative_group: damping
        response: oscillatory
        note: OR damping ratio
      - quantity: damping_ratio
        unit: '-'
        abs: 0.02
        alternative_group: damping
        response: oscillatory
      - quantity: non_periodic_pitch_attitude
        unit: deg
        abs: 3
        window_s: 20
        response: non_oscillatory
        applies: non-periodic responses, 20 s after control release
      - quantity: non_periodic_airspeed
        unit: kt
        abs: 5
        window_s: 20
        response: non_oscillatory
        applies: non-periodic responses, 20 s after control release

  - id: 2.c.3.b
    name: Short-term response
    section: 2. Handling qualities / 2.c Longitudinal handling qualities / 2.c.3 Dynamic
      stability
    flight_condition: Cruise or climb, augmentation on and off; at least two airspeeds;
      doublet at natural frequency (pulse acceptable for deadbeat aug-on responses)
    levels_faa_ffs: [B, C, D]
    source: P60C page 345
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - {quantity: pitch_attitude, unit: deg, abs: 1.5, alternative_group: pitch}
      - {quantity: pitch_rate, unit: deg/s, abs: 2, alternative_group: pitch}
      - {quantity: normal_acceleration, unit: g, abs: 0.1}

  - id: 2.c.4
    name: Manoeuvring stability
    section: 2. Handling qualities / 2.c Longitudinal handling qualities
    flight_condition: Cruise or climb, augmentation on and off; at least two airspeeds
      at 30-45 deg bank; cross-plot allowed for irreversible systems; snapshots allowed
    levels_faa_ffs: null
    levels_note: FFS marks cut; FTD levels 6, 7
    source: P60C page 345; P60D page 446
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - quantity: longitudinal_control_position
        unit: in
        abs: 0.25
        rel: 0.1
        rel_basis: change_from_trim
        rule: greater_of
        abs_si: {value: 6.3, unit: mm}
        alternative_group: longitudinal
      - quantity: longitudinal_control_force
        unit: lbf
        abs: 0.5
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of
        abs_si: {value: 0.223, unit: daN}
        alternative_group: longitudinal
        note: position OR force may be used to show the match

  - id: 2.d.1.a
    name: Lateral
    section: 2. Handling qualities / 2.d Lateral and directional handling qualities /
      2.d.1 Control response
    flight_condition: Cruise, augmentation on and off; at least two airspeeds incl. near
      minimum-power speed; step input; off-axis correct trend
    levels_faa_ffs: [B, C, D]
    source: P60C page 346
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - quantity: roll_rate
        unit: deg/s
        abs: 3
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of
      - quantity: roll_attitude_change
        unit: deg
        abs: 3
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of

  - id: 2.d.1.b
    name: Directional
    section: 2. Handling qualities / 2.d Lateral and directional handling qualities /
      2.d.1 Control response
    flight_condition: As 2.d.1.a
    levels_faa_ffs: [B, C, D]
    source: P60C page 346
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - quantity: yaw_rate
        unit: deg/s
        abs: 2
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of
      - quantity: yaw_attitude_change
        unit: deg
        abs: 2
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of

  - id: 2.d.2
    name: Directional static stability
    section: 2. Handling qualities / 2.d Lateral and directional handling qualities
    flight_condition: Cruise, or climb (descent permitted instead), augmentation on and
      off; steady-heading sideslips at fixed collective, at least two sideslip angles
      each side of trim; snapshots allowed
    levels_faa_ffs: [B, C, D]
    source: P60C page 346; NVG
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - quantity: lateral_control_position
        unit: in
        abs: 0.25
        rel: 0.1
        rel_basis: change_from_trim
        rule: greater_of
        abs_si: {value: 6.3, unit: mm}
        alternative_group: lateral
      - quantity: lateral_control_force
        unit: lbf
        abs: 0.5
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of
        abs_si: {value: 0.223, unit: daN}
        alternative_group: lateral
        note: position OR force may be used to show the match
      - {quantity: roll_attitude, unit: deg, abs: 1.5}
      - quantity: directional_control_position
        unit: in
        abs: 0.25
        rel: 0.1
        rel_basis: change_from_trim
        rule: greater_of
        abs_si: {value: 6.3, unit: mm}
        alternative_group: directional
      - quantity: directional_control_force
        unit: lbf
        abs: 1.0
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of
        abs_si: {value: 0.448, unit: daN}
        alternative_group: directional
        note: position OR force may be used to show the match
      - quantity: longitudinal_control_position
        unit: in
        abs: 0.25
        rel: 0.1
        rel_basis: change_from_trim
        rule: greater_of
        abs_si: {value: 6.3, unit: mm}
      - quantity: vertical_velocity
        unit: ft/min
        abs: 100
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of
        abs_si: {value: 0.5, unit: m/s}

  - id: 2.d.3.a
    name: Lateral-directional oscillations (EASA numbering 2.d.3.i)
    section: 2. Handling qualities / 2.d Lateral and directional handling qualities /
      2.d.3 Dynamic lateral and directional stability
    flight_condition: Cruise or climb, augmentation on and off; at least two airspeeds;
      cyclic or pedal doublet; six full cycles (12 overshoots) or enough to determine
      time to half/double amplitude
    levels_faa_ffs: [B, C, D]
    source: P60C page 347; P60D page 447; NVG
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - quantity: period
        unit: s
        abs: 0.5
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of
        response: oscillatory
      - quantity: time_to_half_or_double_amplitude
        unit: s
        rel: 0.1
        rel_basis: reference_value
        alternative_group: damping
        response: oscillatory
      - quantity: damping_ratio
        unit: '-'
        abs: 0.02
        alternative_group: damping
        response: oscillatory
      - quantity: bank_to_sideslip_peak_time_difference
        unit: s
        abs: 1.0
        rel: 0.2
        rel_basis: reference_value
        rule: greater_of
        response: oscillatory
      - quantity: non_periodic_airspeed
        unit: kt
        abs: 10
        window_s: 20
        response: non_oscillatory
      - quantity: non_periodic_roll_rate
        unit: deg/s
        abs: 5
        window_s: 20
        alternative_group: roll
        response: non_oscillatory
      - quantity: non_periodic_roll_attitude
        unit: deg
        abs: 5
        window_s: 20
        alternative_group: roll
        response: non_oscillatory
      - quantity: non_periodic_yaw_rate
        unit: deg/s
        abs: 4
        window_s: 20
        alternative_group: yaw
        response: non_oscillatory
      - quantity: non_periodic_yaw_angle
        unit: deg
        abs: 4
        window_s: 20
        alternative_group: yaw
        response: non_oscillatory

  - id: 2.d.3.b
    name: Spiral stability (EASA numbering 2.d.3.ii)
    section: 2. Handling qualities / 2.d Lateral and directional handling qualities /
      2.d.3 Dynamic lateral and directional stability
    flight_condition: Cruise or climb, augmentation on and off; release from pedal-only
      or cyclic-only turns, 20 s, both directions
    levels_faa_ffs: [B, C, D]
    source: P60C page 347; NVG
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - quantity: roll_angle
        unit: deg
        abs: 2
        rel: 0.1
        rel_basis: reference_value
        rule: greater_of

  - id: 2.d.3.c
    name: Adverse/proverse yaw
    section: 2. Handling qualities / 2.d Lateral and directional handling qualities /
      2.d.3 Dynamic lateral and directional stability
    flight_condition: Cruise or climb, augmentation on and off; entry into cyclic-only
      turns at moderate rate, both directions
    levels_faa_ffs: [B, C, D]
    source: P60C page 347
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - {quantity: transient_sideslip_angle, unit: deg, abs: 2, also: correct trend required}

  - id: 4.a.1
    name: Latency (relative to helicopter response)
    section: 4. Visual system / 4.a Visual system response time (either 4.a.1 or 4.a.2)
    flight_condition: 'Level B: take-off, climb, descent; Levels C/D: climb, cruise, descent,
      hover; one test per axis (pitch, roll, yaw) for each of take-off, cruise, approach/landing'
    levels_faa_ffs: [B, C, D]
    source: P60C page 351
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - {quantity: latency_after_helicopter_response, unit: ms, max: {B: 150, C: 100, D: 100}}

  - id: 4.a.2
    name: Transport delay (relative to controller movement)
    section: 4. Visual system / 4.a Visual system response time (either 4.a.1 or 4.a.2)
    flight_condition: N/A flight condition; separate test per axis (pitch, roll, yaw);
      latency values still used to review tests where latency is visible
    levels_faa_ffs: [B, C, D]
    source: P60C page 351; method P60C page 373
    confidence: high
    status: sourced
    applicable_evtol: true
    checks:
      - quantity: transport_delay_after_controller_movement
        unit: ms
        max: {B: 150, C: 100, D: 100}
