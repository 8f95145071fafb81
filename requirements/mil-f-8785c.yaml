# MIL-F-8785C modal flying-qualities criteria for the cruise phase of a lift+cruise aircraft.
#
# Every number below comes from secondary literature on ADS-33E-PRF and MIL-F-8785C (HQ-secondary), which marks the whole
# table provisional (a single secondary source, not checked against MIL-F-8785C itself): results
# that use it are marked "provisional boundary: single secondary source, verify against the
# standard". The table is for Class I aircraft (small, light) in the flight phase categories
#   A  rapid manoeuvring and precision tracking,
#   B  gradual manoeuvres: climb, cruise, descent,
#   C  terminal: take-off, approach, landing;
# `categories` lists the categories an entry applies to.
#
# Entry format: requirements/README.md (the same schema as ads33e.yaml). Every criterion is a
# threshold on quantities of one mode of the cruise linear model; `metric.name` names the mode and
# the classifier of hqcert.criteria.modes that picks it. The quantities are
#   zeta                damping ratio [-]
#   omega_n_rad_s       undamped natural frequency [rad/s]
#   zeta_omega_n_rad_s  zeta * omega_n = -Re(lambda) [rad/s]
#   t_double_s          time to double amplitude ln 2 / Re(lambda) [s]; infinite for a mode that
#                       does not grow
#   tau_r_s             roll-mode time constant -1/lambda [s]; infinite for a mode that does not
#                       decay
# The reference's Level 1 column is `level_1_2` (the Level 1 region), its Level 2 column
# `level_2_3` (the Level 1 or 2 region) and its Level 3 column `level_3` (outside it the point is
# worse than Level 3 and gets no Level). A "–" in the reference (no limit on that quantity at that
# Level) is an omitted quantity. A `min` and a `max` on one quantity are a range.

schema_version: 1
document: MIL-F-8785C
documents:
  MIL-F-8785C: >-
    Military Specification, Flying Qualities of Piloted Airplanes, MIL-F-8785C (fixed-wing flying
    qualities, used for the cruise phase of lift+cruise aircraft; see also MIL-STD-1797A).
  HQ-secondary: >-
    Secondary handling-qualities literature summarising ADS-33E-PRF and MIL-F-8785C (textbooks
    and papers), each number marked sourced / provisional / illustrative.

criteria:
  # Longitudinal modes: phugoid and short period (zeta_sp as a range for Levels 1 and 2).
  - id: mil-f-8785c.phugoid
    title: Phugoid damping, cruise, Class I, Categories A, B and C
    document: MIL-F-8785C
    source: HQ-secondary
    status: provisional
    status_note: >-
      Single secondary source (HQ-secondary, provisional). Level 1 zeta_p >= 0.04,
      Level 2 zeta_p >= 0, Level 3 T2 >= 55 s. A phugoid that does not grow has an infinite
      time to double and meets the Level 3 limit.
    axis: pitch
    flight_phase: forward_flight
    mte: any
    categories: [A, B, C]
    kind: threshold
    metric: {name: phugoid, quantities: [zeta, t_double_s]}
    limits:
      level_1_2:
        zeta: {min: 0.04, status: provisional}
      level_2_3:
        zeta: {min: 0.0, status: provisional}
      level_3:
        t_double_s: {min: 55.0, status: provisional}

  - id: mil-f-8785c.short_period.cat_a_c
    title: Short-period damping, cruise, Class I, Categories A and C
    document: MIL-F-8785C
    source: HQ-secondary
    status: provisional
    status_note: >-
      Single secondary source (HQ-secondary, provisional). Level 1 zeta_sp 0.35 to 1.30,
      Level 2 0.25 to 2.00, Level 3 >= 0.15. The short period is read from its complex pair;
      an overdamped short period (two real modes) is not paired into one zeta_sp above 1.
    axis: pitch
    flight_phase: forward_flight
    mte: any
    categories: [A, C]
    kind: threshold
    metric: {name: short_period, quantities: [zeta]}
    limits:
      level_1_2:
        zeta: {min: 0.35, max: 1.30, status: provisional}
      level_2_3:
        zeta: {min: 0.25, max: 2.00, status: provisional}
      level_3:
        zeta: {min: 0.15, status: provisional}

  - id: mil-f-8785c.short_period.cat_b
    title: Short-period damping, cruise, Class I, Category B
    document: MIL-F-8785C
    source: HQ-secondary
    status: provisional
    status_note: >-
      Single secondary source (HQ-secondary, provisional). Level 1 zeta_sp 0.30 to 2.00,
      Level 2 0.20 to 2.00, Level 3 >= 0.15. The short period is read from its complex pair;
      an overdamped short period (two real modes) is not paired into one zeta_sp above 1.
    axis: pitch
    flight_phase: forward_flight
    mte: any
    categories: [B]
    kind: threshold
    metric: {name: short_period, quantities: [zeta]}
    limits:
      level_1_2:
        zeta: {min: 0.30, max: 2.00, status: provisional}
      level_2_3:
        zeta: {min: 0.20, max: 2.00, status: provisional}
      level_3:
        zeta: {min: 0.15, status: provisional}

  # Lateral-directional modes: roll subsidence, spiral, Dutch roll.
  - id: mil-f-8785c.roll_mode.cat_a_c
    title: Roll-mode time constant, cruise, Class I, Categories A and C
    document: MIL-F-8785C
    source: HQ-secondary
    status: provisional
    status_note: >-
      Single secondary source (HQ-secondary, provisional). Maximum tau_R: Level 1 1.0 s,
      Level 2 1.4 s, Level 3 10 s. tau_R = -1/lambda of the roll subsidence; infinite when the
      mode does not decay.
    axis: roll
    flight_phase: forward_flight
    mte: any
    categories: [A, C]
    kind: threshold
    metric: {name: roll_subsidence, quantities: [tau_r_s]}
    limits:
      level_1_2:
        tau_r_s: {max: 1.0, status: provisional}
      level_2_3:
        tau_r_s: {max: 1.4, status: provisional}
      level_3:
        tau_r_s: {max: 10.0, status: provisional}

  - id: mil-f-8785c.roll_mode.cat_b
    title: Roll-mode time constant, cruise, Class I, Category B
    document: MIL-F-8785C
    source: HQ-secondary
    status: provisional
    status_note: >-
      Single secondary source (HQ-secondary, provisional). Maximum tau_R: Level 1 1.4 s,
      Level 2 3.0 s, Level 3 10 s. tau_R = -1/lambda of the roll subsidence; infinite when the
      mode does not decay.
    axis: roll
    flight_phase: forward_flight
    mte: any
    categories: [B]
    kind: threshold
    metric: {name: roll_subsidence, quantities: [tau_r_s]}
    limits:
      level_1_2:
        tau_r_s: {max: 1.4, status: provisional}
      level_2_3:
        tau_r_s: {max: 3.0, status: provisional}
      level_3:
        tau_r_s: {max: 10.0, status: provisional}

  - id: mil-f-8785c.spiral.cat_a_c
    title: Spiral stability (minimum time to double), cruise, Class I, Categories A and C
    document: MIL-F-8785C
    source: HQ-secondary
    status: provisional
    status_note: >-
      Single secondary source (HQ-secondary, provisional). Minimum time to double:
      Level 1 12 s, Level 2 8 s, Level 3 4 s. A stable or neutral spiral never doubles
      (infinite time to double): it is Level 1 with no finite design margin.
    axis: roll
    flight_phase: forward_flight
    mte: any
    categories: [A, C]
    kind: threshold
    metric: {name: spiral, quantities: [t_double_s]}
    limits:
      level_1_2:
        t_double_s: {min: 12.0, status: provisional}
      level_2_3:
        t_double_s: {min: 8.0, status: provisional}
      level_3:
        t_double_s: {min: 4.0, status: provisional}

  - id: mil-f-8785c.spiral.cat_b
    title: Spiral stability (minimum time to double), cruise, Class I, Category B
    document: MIL-F-8785C
    source: HQ-secondary
    status: provisional
    status_note: >-
      Single secondary source (HQ-secondary, provisional). Minimum time to double:
      Level 1 20 s, Level 2 8 s, Level 3 4 s. A stable or neutral spiral never doubles
      (infinite time to double): it is Level 1 with no finite design margin.
    axis: roll
    flight_phase: forward_flight
    mte: any
    categories: [B]
    kind: threshold
    metric: {name: spiral, quantities: [t_double_s]}
    limits:
      level_1_2:
        t_double_s: {min: 20.0, status: provisional}
      level_2_3:
        t_double_s: {min: 8.0, status: provisional}
      level_3:
        t_double_s: {min: 4.0, status: provisional}

  - id: mil-f-8785c.dutch_roll.cat_a
    title: Dutch-roll frequency and damping, cruise, Class I, Category A
    document: MIL-F-8785C
    source: HQ-secondary
    status: provisional
    status_note: >-
      Single secondary source (HQ-secondary, provisional). Minimum zeta_d / zeta_d omega_d
      [rad/s] / omega_d [rad/s]: Level 1 0.19 / 0.35 / 1.0, Level 2 0.02 / 0.05 / 0.4, Level 3
      0 / no limit / 0.4; a Level needs all of its limits. The reference's omega_d is read as
      the Dutch-roll undamped natural frequency (omega_n_rad_s); verify against the standard.
    axis: yaw
    flight_phase: forward_flight
    mte: any
    categories: [A]
    kind: threshold
    metric: {name: dutch_roll, quantities: [zeta, zeta_omega_n_rad_s, omega_n_rad_s]}
    limits:
      level_1_2:
        zeta: {min: 0.19, status: provisional}
        zeta_omega_n_rad_s: {min: 0.35, status: provisional}
        omega_n_rad_s: {min: 1.0, status: provisional}
      level_2_3:
        zeta: {min: 0.02, status: provisional}
        zeta_omega_n_rad_s: {min: 0.05, status: provisional}
        omega_n_rad_s: {min: 0.4, status: provisional}
      level_3:
        zeta: {min: 0.0, status: provisional}
        omega_n_rad_s: {min: 0.4, status: provisional}

  - id: mil-f-8785c.dutch_roll.cat_b
    title: Dutch-roll frequency and damping, cruise, Class I, Category B
    document: MIL-F-8785C
    source: HQ-secondary
    status: provisional
    status_note: >-
      Single secondary source (HQ-secondary, provisional). Minimum zeta_d / zeta_d omega_d
      [rad/s] / omega_d [rad/s]: Level 1 0.08 / 0.15 / 0.4, Level 2 0.02 / 0.05 / 0.4, Level 3
      0 / no limit / 0.4; a Level needs all of its limits. The reference's omega_d is read as
      the Dutch-roll undamped natural frequency (omega_n_rad_s); verify against the standard.
    axis: yaw
    flight_phase: forward_flight
    mte: any
    categories: [B]
    kind: threshold
    metric: {name: dutch_roll, quantities: [zeta, zeta_omega_n_rad_s, omega_n_rad_s]}
    limits:
      level_1_2:
        zeta: {min: 0.08, status: provisional}
        zeta_omega_n_rad_s: {min: 0.15, status: provisional}
        omega_n_rad_s: {min: 0.4, status: provisional}
      level_2_3:
        zeta: {min: 0.02, status: provisional}
        zeta_omega_n_rad_s: {min: 0.05, status: provisional}
        omega_n_rad_s: {min: 0.4, status: provisional}
      level_3:
        zeta: {min: 0.0, status: provisional}
        omega_n_rad_s: {min: 0.4, status: provisional}

  - id: mil-f-8785c.dutch_roll.cat_c
    title: Dutch-roll frequency and damping, cruise, Class I, Category C
    document: MIL-F-8785C
    source: HQ-secondary
    status: provisional
    status_note: >-
      Single secondary source (HQ-secondary, provisional). Minimum zeta_d / zeta_d omega_d
      [rad/s] / omega_d [rad/s]: Level 1 0.08 / 0.15 / 1.0, Level 2 0.02 / 0.05 / 0.4, Level 3
      0 / no limit / 0.4; a Level needs all of its limits. The reference's omega_d is read as
      the Dutch-roll undamped natural frequency (omega_n_rad_s); verify against the standard.
    axis: yaw
    flight_phase: forward_flight
    mte: any
    categories: [C]
    kind: threshold
    metric: {name: dutch_roll, quantities: [zeta, zeta_omega_n_rad_s, omega_n_rad_s]}
    limits:
      level_1_2:
        zeta: {min: 0.08, status: provisional}
        zeta_omega_n_rad_s: {min: 0.15, status: provisional}
        omega_n_rad_s: {min: 1.0, status: provisional}
      level_2_3:
        zeta: {min: 0.02, status: provisional}
        zeta_omega_n_rad_s: {min: 0.05, status: provisional}
        omega_n_rad_s: {min: 0.4, status: provisional}
      level_3:
        zeta: {min: 0.0, status: provisional}
        omega_n_rad_s: {min: 0.4, status: provisional}
