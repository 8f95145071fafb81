# ADS-33E-PRF predicted handling-qualities criteria for hqcert.
#
# Every boundary carries a status word:
#   sourced      read in a public document or in two independent secondary sources;
#   provisional  a single good source, e.g. a digitisation of a clean public image of the
#                standard's chart (digitising error about +/-0.03 rad/s, +/-0.004 s, +/-0.02 1/s):
#                results that use it are marked "provisional boundary: single secondary source,
#                verify against the standard";
#   illustrative no public number, a student digitisation or an inference: of the right shape so
#                the pipeline runs end to end; results are marked "illustrative boundary, not a
#                regulatory value".
# A criterion's `status` is the weakest status of its boundaries (the loader checks it); strict
# runs refuse every criterion that is not sourced.
#
# Replacing a boundary with one digitised from your copy of ADS-33E-PRF (or of MIL-DTL-32742,
# which supersedes it):
#   1. Copy this file and load the copy (hqcert.criteria.library.load_criteria(path)); keep the ids.
#   2. In the criterion, replace `points` of `level_1_2` (the Level 1/2 boundary) and `level_2_3`
#      (the Level 2/3 boundary) with the digitised vertices [x, y] in the chart units named by
#      `metric` (rad/s and s for bandwidth charts). On bandwidth charts (`better: below`) the
#      vertices run upwards (y never falls; x increases where y stays level), the edge continues
#      straight down from the first vertex and to the right from the last; on quickness charts
#      (`better: above`) x increases strictly and the edge is held level beyond both ends.
#   3. Set each boundary's `status` (sourced when read in the standard) and `note` (figure and
#      edition), the criterion's `section` (paragraph or figure), `source`, `status`, and
#      `status_note`. Set `x_range`/`y_range` to the chart extents of the figure.
#   Threshold and table limits are edited the same way: `min` or `max`, `status`, `note`.
#   Omit `level_2_3` when the Level 2/3 boundary is not known: points outside Level 1 then get no
#   Level ("not Level 1; Level 2/3 boundary not encoded").
#
# `x_range` and `y_range` are the extents of the chart: those of the digitised figure where one
# was digitised, otherwise presentation choices; they scale distances for the design margin.

schema_version: 1
document: ADS-33E-PRF
documents:
  ADS-33E-PRF: >-
    Handling Qualities Requirements for Military Rotorcraft, ADS-33E-PRF, US Army, 29 Feb 2000
    (supersedes ADS-33D-PRF, 10 May 1996; distribution unlimited); superseded by MIL-DTL-32742.

criteria:
  # Small amplitude: attitude bandwidth and phase delay (charts of tau_p against omega_BW)

  - id: ads33e.bandwidth.pitch.hover.tracking
    title: Pitch attitude bandwidth and phase delay, hover/low speed, target acquisition and tracking
    document: ADS-33E-PRF
    section: >-
      hover/low speed small-amplitude pitch attitude changes, bandwidth-phase-delay chart,
      target acquisition and tracking (no public numbers reached)
    source: >-
      hqcert placeholder: the shape of the ADS-33E-PRF bandwidth charts (a vertical
      minimum-bandwidth edge, then a limit on phase delay) with values chosen so the pipeline
      runs; no public numbers reached
    status: illustrative
    status_note: >-
      No public numbers: placeholder of the chart's shape, Level 1/2 vertical at 1.5 rad/s up to
      tau_p = 0.2 s, Level 2/3 at 0.8 rad/s up to 0.3 s. NOT ADS-33E values; replace with
      digitised boundaries.
    axis: pitch
    flight_phase: hover_low_speed
    mte: tracking
    kind: chart
    metric: {name: bandwidth, x: omega_bw_rad_s, y: tau_p_s}
    chart:
      better: below
      x_range: [0.0, 6.0]
      y_range: [0.0, 0.40]
      level_1_2:
        status: illustrative
        note: illustrative placeholder
        points: [[1.5, 0.0], [1.5, 0.20], [6.0, 0.20]]
      level_2_3:
        status: illustrative
        note: illustrative placeholder
        points: [[0.8, 0.0], [0.8, 0.30], [6.0, 0.30]]

  - id: ads33e.bandwidth.pitch.hover.other_mte
    title: Pitch attitude bandwidth and phase delay, hover/low speed, all other MTEs
    document: ADS-33E-PRF
    section: >-
      hover/low speed small-amplitude pitch attitude changes, bandwidth-phase-delay chart, all
      other MTEs (no public numbers reached)
    source: >-
      hqcert placeholder: the shape of the ADS-33E-PRF bandwidth charts (a vertical
      minimum-bandwidth edge, then a limit on phase delay) with values chosen so the pipeline
      runs; no public numbers reached
    status: illustrative
    status_note: >-
      No public numbers: placeholder of the chart's shape, Level 1/2 vertical at 1.5 rad/s up to
      tau_p = 0.2 s, Level 2/3 at 0.8 rad/s up to 0.3 s. NOT ADS-33E values; replace with
      digitised boundaries.
    axis: pitch
    flight_phase: hover_low_speed
    mte: all_other
    kind: chart
    metric: {name: bandwidth, x: omega_bw_rad_s, y: tau_p_s}
    chart:
      better: below
      x_range: [0.0, 6.0]
      y_range: [0.0, 0.40]
      level_1_2:
        status: illustrative
        note: illustrative placeholder
        points: [[1.5, 0.0], [1.5, 0.20], [6.0, 0.20]]
      level_2_3:
        status: illustrative
        note: illustrative placeholder
        points: [[0.8, 0.0], [0.8, 0.30], [6.0, 0.30]]

  - id: ads33e.bandwidth.pitch.forward_flight.tracking
    title: Pitch attitude bandwidth and phase delay, forward flight, target acquisition and tracking
    document: ADS-33E-PRF
    section: >-
      forward flight small-amplitude pitch attitude changes, bandwidth-phase-delay chart, target
      acquisition and tracking (no public numbers reached)
    source: >-
      hqcert placeholder: the shape of the ADS-33E-PRF bandwidth charts (a vertical
      minimum-bandwidth edge, then a limit on phase delay) with values chosen so the pipeline
      runs; no public numbers reached
    status: illustrative
    status_note: >-
      No public numbers: placeholder of the chart's shape, Level 1/2 vertical at 1.5 rad/s up to
      tau_p = 0.2 s, Level 2/3 at 0.8 rad/s up to 0.3 s. NOT ADS-33E values; replace with
      digitised boundaries.
    axis: pitch
    flight_phase: forward_flight
    mte: tracking
    kind: chart
    metric: {name: bandwidth, x: omega_bw_rad_s, y: tau_p_s}
    chart:
      better: below
      x_range: [0.0, 6.0]
      y_range: [0.0, 0.40]
      level_1_2:
        status: illustrative
        note: illustrative placeholder
        points: [[1.5, 0.0], [1.5, 0.20], [6.0, 0.20]]
      level_2_3:
        status: illustrative
        note: illustrative placeholder
        points: [[0.8, 0.0], [0.8, 0.30], [6.0, 0.30]]

  - id: ads33e.bandwidth.pitch.forward_flight.other_mte
    title: Pitch attitude bandwidth and phase delay, forward flight, all other MTEs
    document: ADS-33E-PRF
    section: >-
      forward flight small-amplitude pitch attitude changes, bandwidth-phase-delay chart, all
      other MTEs (no public numbers reached)
    source: >-
      hqcert placeholder: the shape of the ADS-33E-PRF bandwidth charts (a vertical
      minimum-bandwidth edge, then a limit on phase delay) with values chosen so the pipeline
      runs; no public numbers reached
    status: illustrative
    status_note: >-
      No public numbers: placeholder of the chart's shape, Level 1/2 vertical at 1.5 rad/s up to
      tau_p = 0.2 s, Level 2/3 at 0.8 rad/s up to 0.3 s. NOT ADS-33E values; replace with
      digitised boundaries.
    axis: pitch
    flight_phase: forward_flight
    mte: all_other
    kind: chart
    metric: {name: bandwidth, x: omega_bw_rad_s, y: tau_p_s}
    chart:
      better: below
      x_range: [0.0, 6.0]
      y_range: [0.0, 0.40]
      level_1_2:
        status: illustrative
        note: illustrative placeholder
        points: [[1.5, 0.0], [1.5, 0.20], [6.0, 0.20]]
      level_2_3:
        status: illustrative
        note: illustrative placeholder
        points: [[0.8, 0.0], [0.8, 0.30], [6.0, 0.30]]

  - id: ads33e.bandwidth.roll.hover.tracking
    title: Roll attitude bandwidth and phase delay, hover/low speed, target acquisition and tracking
    document: ADS-33E-PRF
    section: >-
      hover/low speed small-amplitude roll attitude changes, bandwidth-phase-delay chart, target
      acquisition and tracking (no public numbers reached)
    source: >-
      hqcert placeholder: the shape of the ADS-33E-PRF bandwidth charts (a vertical
      minimum-bandwidth edge, then a limit on phase delay) with values chosen so the pipeline
      runs; no public numbers reached
    status: illustrative
    status_note: >-
      No public numbers: placeholder of the chart's shape, Level 1/2 vertical at 2.0 rad/s up to
      tau_p = 0.2 s, Level 2/3 at 1.0 rad/s up to 0.3 s. NOT ADS-33E values; replace with
      digitised boundaries.
    axis: roll
    flight_phase: hover_low_speed
    mte: tracking
    kind: chart
    metric: {name: bandwidth, x: omega_bw_rad_s, y: tau_p_s}
    chart:
      better: below
      x_range: [0.0, 6.0]
      y_range: [0.0, 0.40]
      level_1_2:
        status: illustrative
        note: illustrative placeholder
        points: [[2.0, 0.0], [2.0, 0.20], [6.0, 0.20]]
      level_2_3:
        status: illustrative
        note: illustrative placeholder
        points: [[1.0, 0.0], [1.0, 0.30], [6.0, 0.30]]

  - id: ads33e.bandwidth.roll.hover.other_mte
    title: Roll attitude bandwidth and phase delay, hover/low speed, all other MTEs
    document: ADS-33E-PRF
    section: >-
      hover/low speed small-amplitude roll attitude changes, bandwidth-phase-delay chart, all
      other MTEs (no public numbers reached)
    source: >-
      hqcert placeholder: the shape of the ADS-33E-PRF bandwidth charts (a vertical
      minimum-bandwidth edge, then a limit on phase delay) with values chosen so the pipeline
      runs; no public numbers reached
    status: illustrative
    status_note: >-
      No public numbers: placeholder of the chart's shape, Level 1/2 vertical at 2.0 rad/s up to
      tau_p = 0.2 s, Level 2/3 at 1.0 rad/s up to 0.3 s. NOT ADS-33E values; replace with
      digitised boundaries.
    axis: roll
    flight_phase: hover_low_speed
    mte: all_other
    kind: chart
    metric: {name: bandwidth, x: omega_bw_rad_s, y: tau_p_s}
    chart:
      better: below
      x_range: [0.0, 6.0]
      y_range: [0.0, 0.40]
      level_1_2:
        status: illustrative
        note: illustrative placeholder
        points: [[2.0, 0.0], [2.0, 0.20], [6.0, 0.20]]
      level_2_3:
        status: illustrative
        note: illustrative placeholder
        points: [[1.0, 0.0], [1.0, 0.30], [6.0, 0.30]]

  - id: ads33e.bandwidth.roll.forward_flight.tracking
    title: Roll attitude bandwidth and phase delay, forward flight, target acquisition and tracking
    document: ADS-33E-PRF
    section: >-
      forward flight small-amplitude roll attitude changes, bandwidth-phase-delay chart, target
      acquisition and tracking (no public numbers reached)
    source: >-
      hqcert placeholder: the shape of the ADS-33E-PRF bandwidth charts (a vertical
      minimum-bandwidth edge, then a limit on phase delay) with values chosen so the pipeline
      runs; no public numbers reached
    status: illustrative
    status_note: >-
      No public numbers: placeholder of the chart's shape, Level 1/2 vertical at 2.0 rad/s up to
      tau_p = 0.2 s, Level 2/3 at 1.0 rad/s up to 0.3 s. NOT ADS-33E values; replace with
      digitised boundaries.
    axis: roll
    flight_phase: forward_flight
    mte: tracking
    kind: chart
    metric: {name: bandwidth, x: omega_bw_rad_s, y: tau_p_s}
    chart:
      better: below
      x_range: [0.0, 6.0]
      y_range: [0.0, 0.40]
      level_1_2:
        status: illustrative
        note: illustrative placeholder
        points: [[2.0, 0.0], [2.0, 0.20], [6.0, 0.20]]
      level_2_3:
        status: illustrative
        note: illustrative placeholder
        points: [[1.0, 0.0], [1.0, 0.30], [6.0, 0.30]]

  - id: ads33e.bandwidth.roll.forward_flight.other_mte
    title: Roll attitude bandwidth and phase delay, forward flight, all other MTEs
    document: ADS-33E-PRF
    section: >-
      forward flight small-amplitude roll attitude changes, bandwidth-phase-delay chart, all
      other MTEs (no public numbers reached)
    source: >-
      hqcert placeholder: the shape of the ADS-33E-PRF bandwidth charts (a vertical
      minimum-bandwidth edge, then a limit on phase delay) with values chosen so the pipeline
      runs; no public numbers reached
    status: illustrative
    status_note: >-
      No public numbers: placeholder of the chart's shape, Level 1/2 vertical at 2.0 rad/s up to
      tau_p = 0.2 s, Level 2/3 at 1.0 rad/s up to 0.3 s. NOT ADS-33E values; replace with
      digitised boundaries.
    axis: roll
    flight_phase: forward_flight
    mte: all_other
    kind: chart
    metric: {name: bandwidth, x: omega_bw_rad_s, y: tau_p_s}
    chart:
      better: below
      x_range: [0.0, 6.0]
      y_range: [0.0, 0.40]
      level_1_2:
        status: illustrative
        note: illustrative placeholder
        points: [[2.0, 0.0], [2.0, 0.20], [6.0, 0.20]]
      level_2_3:
        status: illustrative
        note: illustrative placeholder
        points: [[1.0, 0.0], [1.0, 0.30], [6.0, 0.30]]

  - id: ads33e.bandwidth.yaw.hover.tracking
    title: Heading bandwidth and phase delay, hover/low speed, target acquisition and tracking
    document: ADS-33E-PRF
    section: >-
      hover/low-speed small-amplitude heading changes, bandwidth-phase-delay chart, panel (a)
      'Target Acquisition and Tracking' (figure number not visible in the image)
    source: >-
      Vertices digitised from a public image of the ADS-33E-PRF hover/low-speed small-amplitude
      heading-change chart (bandwidth against phase delay), published in the GitHub repository
      Ye-Dehuo/Quadrotor-Attitude-Control (img/Small_Amplitude_Attitude_Level_Diagram.png,
      commit ad34015), digitised for hqcert on the drawn grid (0-5 rad/s, 0-0.4 s), the line
      centre taken on the un-hatched side; the minimum-bandwidth edge checked against Padfield,
      Helicopter Flight Dynamics, Fig. 6.64 and its text ('Level 1 boundary at 3.5 rad/s',
      common to hover/low-speed tracking and forward-flight air combat)
    status: provisional
    status_note: >-
      Provisional: one clean image of the standard's chart, digitised (error about +/-0.03
      rad/s, +/-0.004 s). Level 1 lies to the right of and below the Level 1/2 line. The lines
      leave the chart at its right edge and top; beyond their last vertices the limit on phase
      delay is held level.
    axis: yaw
    flight_phase: hover_low_speed
    mte: tracking
    kind: chart
    metric: {name: bandwidth, x: omega_bw_rad_s, y: tau_p_s}
    chart:
      better: below
      x_range: [0.0, 5.0]
      y_range: [0.0, 0.40]
      level_1_2:
        status: provisional
        note: >-
          digitised; vertical near 3.47 rad/s up to tau_p 0.12 s (the textbook says 3.5 rad/s,
          inside the digitising error), then rising to the chart's right edge (omega = 12.18 tau
          + 1.17 for tau 0.26-0.31 s)
        points: [[3.47, 0.0], [3.47, 0.05], [3.46, 0.1], [3.47, 0.12], [3.48, 0.13], [3.5, 0.14],
                 [3.53, 0.15], [3.56, 0.16], [3.61, 0.17], [3.64, 0.18], [3.68, 0.19], [3.71, 0.2],
                 [3.89, 0.22], [4.1, 0.24], [4.23, 0.25], [4.34, 0.26], [4.46, 0.27], [4.57, 0.28],
                 [4.7, 0.29], [4.82, 0.3], [4.91, 0.309]]
      level_2_3:
        status: provisional
        note: >-
          digitised; vertical on the 2.0 rad/s grid line up to tau_p 0.12 s, then rising to the
          chart top (omega = 12.20 tau - 0.20 for tau 0.265-0.39 s)
        points: [[1.99, 0.0], [1.99, 0.05], [1.99, 0.1], [1.99, 0.12], [2.0, 0.13], [2.02, 0.14],
                 [2.05, 0.15], [2.09, 0.16], [2.14, 0.17], [2.2, 0.18], [2.27, 0.19], [2.34, 0.2],
                 [2.47, 0.21], [2.55, 0.22], [2.75, 0.24], [2.87, 0.25], [3.1, 0.27], [3.22, 0.28],
                 [3.45, 0.3], [3.7, 0.32], [3.93, 0.34], [4.19, 0.36], [4.44, 0.38], [4.58, 0.395]]

  - id: ads33e.bandwidth.yaw.hover.other_mte
    title: Heading bandwidth and phase delay, hover/low speed, all other MTEs
    document: ADS-33E-PRF
    section: >-
      hover/low-speed small-amplitude heading changes, bandwidth-phase-delay chart, panel (b)
      'All Other MTEs' (figure number not visible in the image)
    source: >-
      Vertices digitised from a public image of the ADS-33E-PRF hover/low-speed small-amplitude
      heading-change chart (bandwidth against phase delay), published in the GitHub repository
      Ye-Dehuo/Quadrotor-Attitude-Control (img/Small_Amplitude_Attitude_Level_Diagram.png,
      commit ad34015), digitised for hqcert on the drawn grid (0-5 rad/s, 0-0.4 s), the line
      centre taken on the un-hatched side
    status: provisional
    status_note: >-
      Provisional: one clean image of the standard's chart, digitised (error about +/-0.03
      rad/s, +/-0.004 s). The panel is titled 'All Other MTEs'; how UCE > 1 or divided attention
      is treated for yaw is not shown. Both lines reach the chart top (0.393-0.395 s); beyond
      their last vertices the limit on phase delay is held level.
    axis: yaw
    flight_phase: hover_low_speed
    mte: all_other
    kind: chart
    metric: {name: bandwidth, x: omega_bw_rad_s, y: tau_p_s}
    chart:
      better: below
      x_range: [0.0, 5.0]
      y_range: [0.0, 0.40]
      level_1_2:
        status: provisional
        note: >-
          digitised; vertical on the 2.0 rad/s grid line up to tau_p 0.12 s, then rising (omega
          = 11.79 tau - 0.17)
        points: [[2.0, 0.0], [2.0, 0.05], [2.0, 0.1], [2.0, 0.12], [2.01, 0.13], [2.03, 0.14],
                 [2.06, 0.15], [2.09, 0.16], [2.14, 0.17], [2.19, 0.18], [2.26, 0.19], [2.34, 0.2],
                 [2.44, 0.21], [2.51, 0.22], [2.61, 0.23], [2.71, 0.24], [2.81, 0.25], [2.92, 0.26],
                 [3.05, 0.27], [3.13, 0.28], [3.25, 0.29], [3.36, 0.3], [3.6, 0.32], [3.83, 0.34],
                 [4.07, 0.36], [4.32, 0.38], [4.47, 0.395]]
      level_2_3:
        status: provisional
        note: >-
          digitised; vertical near 0.46-0.47 rad/s (not on a grid line) up to tau_p 0.12 s, then
          rising (omega = 12.13 tau - 1.72) to the chart top near 3.05 rad/s
        points: [[0.47, 0.0], [0.46, 0.05], [0.46, 0.1], [0.47, 0.12], [0.48, 0.13], [0.5, 0.14],
                 [0.52, 0.15], [0.55, 0.16], [0.6, 0.17], [0.66, 0.18], [0.74, 0.19], [0.81, 0.2],
                 [0.91, 0.21], [1.0, 0.219], [1.12, 0.23], [1.21, 0.24], [1.3, 0.25], [1.43, 0.26],
                 [1.57, 0.27], [1.68, 0.28], [1.79, 0.29], [1.92, 0.3], [2.16, 0.32], [2.4, 0.34],
                 [2.71, 0.365], [2.87, 0.378], [3.05, 0.393]]

  - id: ads33e.bandwidth.yaw.forward_flight.tracking
    title: Heading bandwidth and phase delay, forward flight, target acquisition and tracking (air combat)
    document: ADS-33E-PRF
    section: >-
      forward-flight heading bandwidth, air combat (chart not seen)
    source: >-
      Inferred from Padfield, Helicopter Flight Dynamics, Fig. 6.64 and its text ('Level 1
      boundary at 3.5 rad/s', common to hover/low-speed tracking and forward-flight air combat):
      one chart for both; vertices of the hover/low-speed tracking chart, digitised from a
      public image of the ADS-33E-PRF hover/low-speed small-amplitude heading-change chart
      (bandwidth against phase delay), published in the GitHub repository
      Ye-Dehuo/Quadrotor-Attitude-Control (img/Small_Amplitude_Attitude_Level_Diagram.png,
      commit ad34015), digitised for hqcert on the drawn grid (0-5 rad/s, 0-0.4 s), the line
      centre taken on the un-hatched side
    status: illustrative
    status_note: >-
      Illustrative: not digitised from a forward-flight chart; only the textbook's statement
      that the hover/low-speed tracking and forward-flight air-combat heading chart is common.
    axis: yaw
    flight_phase: forward_flight
    mte: tracking
    kind: chart
    metric: {name: bandwidth, x: omega_bw_rad_s, y: tau_p_s}
    chart:
      better: below
      x_range: [0.0, 5.0]
      y_range: [0.0, 0.40]
      level_1_2:
        status: illustrative
        note: >-
          vertices of the hover/low-speed tracking Level 1/2 line
        points: [[3.47, 0.0], [3.47, 0.05], [3.46, 0.1], [3.47, 0.12], [3.48, 0.13], [3.5, 0.14],
                 [3.53, 0.15], [3.56, 0.16], [3.61, 0.17], [3.64, 0.18], [3.68, 0.19], [3.71, 0.2],
                 [3.89, 0.22], [4.1, 0.24], [4.23, 0.25], [4.34, 0.26], [4.46, 0.27], [4.57, 0.28],
                 [4.7, 0.29], [4.82, 0.3], [4.91, 0.309]]
      level_2_3:
        status: illustrative
        note: >-
          vertices of the hover/low-speed tracking Level 2/3 line
        points: [[1.99, 0.0], [1.99, 0.05], [1.99, 0.1], [1.99, 0.12], [2.0, 0.13], [2.02, 0.14],
                 [2.05, 0.15], [2.09, 0.16], [2.14, 0.17], [2.2, 0.18], [2.27, 0.19], [2.34, 0.2],
                 [2.47, 0.21], [2.55, 0.22], [2.75, 0.24], [2.87, 0.25], [3.1, 0.27], [3.22, 0.28],
                 [3.45, 0.3], [3.7, 0.32], [3.93, 0.34], [4.19, 0.36], [4.44, 0.38], [4.58, 0.395]]

  - id: ads33e.bandwidth.yaw.forward_flight.other_mte
    title: Heading bandwidth and phase delay, forward flight, all other MTEs
    document: ADS-33E-PRF
    section: >-
      forward flight small-amplitude heading changes, bandwidth-phase-delay chart, all other
      MTEs (no public numbers reached)
    source: >-
      hqcert placeholder: the shape of the ADS-33E-PRF bandwidth charts (a vertical
      minimum-bandwidth edge, then a limit on phase delay) with values chosen so the pipeline
      runs; no public numbers reached
    status: illustrative
    status_note: >-
      No public numbers: placeholder of the chart's shape, Level 1/2 vertical at 2.0 rad/s up to
      tau_p = 0.2 s, Level 2/3 at 1.0 rad/s up to 0.3 s. NOT ADS-33E values; replace with
      digitised boundaries. No forward-flight all-other-MTEs heading chart was reached.
    axis: yaw
    flight_phase: forward_flight
    mte: all_other
    kind: chart
    metric: {name: bandwidth, x: omega_bw_rad_s, y: tau_p_s}
    chart:
      better: below
      x_range: [0.0, 6.0]
      y_range: [0.0, 0.40]
      level_1_2:
        status: illustrative
        note: illustrative placeholder
        points: [[2.0, 0.0], [2.0, 0.20], [6.0, 0.20]]
      level_2_3:
        status: illustrative
        note: illustrative placeholder
        points: [[1.0, 0.0], [1.0, 0.30], [6.0, 0.30]]

  # Moderate amplitude: attitude quickness (Q = peak rate / peak attitude change, against the
  # minimum attitude change); Level 1 lies ABOVE the boundary, and the chart's extent in attitude
  # change is the criterion's `applies_when`.

  - id: ads33e.quickness.pitch.hover
    title: Pitch attitude quickness, hover/low speed (target acquisition and tracking, inferred)
    document: ADS-33E-PRF
    section: >-
      hover/low-speed moderate-amplitude pitch attitude changes (pitch quickness), presumably
      panel 'Target Acquisition and Tracking'
    source: >-
      Vertices from a student digitisation of an ADS-33E-PRF quickness chart stored as MATLAB
      files in the GitHub repository YPrencipe/CCHThesis (commit eee3dad, qpitchhq1.mat and
      qpitchhq2.mat, plotted there as the Level boundaries), resampled for hqcert by local
      linear fits
    status: illustrative
    status_note: >-
      Illustrative: a student digitisation, better shape than a placeholder, not a regulatory
      value. The lines start with a vertical stub at 5 deg and run to 30 deg. The MTE panel is
      not named in the source; taken as target acquisition and tracking because the same
      author's heading files match that panel of the heading chart. That heading digitisation
      runs 0.03-0.08 1/s high against a clean image of the chart; expect similar error here.
    axis: pitch
    flight_phase: hover_low_speed
    mte: tracking
    kind: chart
    metric: {name: attitude_quickness, x: attitude_change_min_deg, y: quickness_per_s}
    applies_when:
      attitude_change_min_deg: {min: 5.0, max: 30.0}
    chart:
      better: above
      x_range: [5.0, 30.0]
      y_range: [0.0, 2.0]
      level_1_2:
        status: illustrative
        note: >-
          student digitisation (qpitchhq1), resampled; held level from the 5 deg stub to 5.5 deg
        points: [[5.5, 1.58], [7.5, 1.498], [10.0, 1.413], [12.5, 1.327], [15.0, 1.247], [17.5, 1.18],
                 [20.0, 1.121], [22.5, 1.069], [25.0, 1.018], [27.5, 0.978], [29.9, 0.948]]
      level_2_3:
        status: illustrative
        note: >-
          student digitisation (qpitchhq2), resampled
        points: [[5.5, 0.421], [7.5, 0.416], [10.0, 0.401], [12.5, 0.393], [15.0, 0.386],
                 [17.5, 0.38], [20.0, 0.376], [22.5, 0.367], [25.0, 0.357], [27.5, 0.349],
                 [29.7, 0.345]]

  - id: ads33e.quickness.roll.hover
    title: Roll attitude quickness, hover/low speed (target acquisition and tracking, inferred)
    document: ADS-33E-PRF
    section: >-
      hover/low-speed moderate-amplitude roll attitude changes (roll quickness), presumably
      panel 'Target Acquisition and Tracking'
    source: >-
      Vertices from a student digitisation of an ADS-33E-PRF quickness chart stored as MATLAB
      files in the GitHub repository YPrencipe/CCHThesis (commit 8636b14, prollhq1.mat and
      prollhq2.mat, plotted there as the Level boundaries), resampled for hqcert by local linear
      fits
    status: illustrative
    status_note: >-
      Illustrative: a student digitisation from 10 to 50 deg only (the chart may extend
      further). SUSPECT Level 2/3 line: it meets the Level 1/2 line near 40-50 deg (both about
      1.0 1/s at 50 deg), unusual for a Level 2/3 line; it may be another boundary mislabelled.
      Verify before use. The MTE panel is not named in the source; taken as target acquisition
      and tracking because the same author's heading files match that panel of the heading
      chart. That heading digitisation runs 0.03-0.08 1/s high against a clean image of the
      chart; expect similar error here.
    axis: roll
    flight_phase: hover_low_speed
    mte: tracking
    kind: chart
    metric: {name: attitude_quickness, x: attitude_change_min_deg, y: quickness_per_s}
    applies_when:
      attitude_change_min_deg: {min: 10.0, max: 50.0}
    chart:
      better: above
      x_range: [10.0, 50.0]
      y_range: [0.0, 3.0]
      level_1_2:
        status: illustrative
        note: >-
          student digitisation (prollhq1), resampled
        points: [[10.1, 2.4], [12.5, 2.285], [15.0, 2.172], [17.5, 2.068], [20.0, 1.949],
                 [25.0, 1.722], [30.0, 1.507], [35.0, 1.372], [40.0, 1.231], [45.0, 1.13],
                 [49.7, 1.019]]
      level_2_3:
        status: illustrative
        note: >-
          SUSPECT: student digitisation (prollhq2), resampled; meets the Level 1/2 line near 50
          deg
        points: [[10.2, 1.608], [12.5, 1.575], [15.0, 1.544], [17.5, 1.517], [20.0, 1.485],
                 [25.0, 1.424], [30.0, 1.363], [35.0, 1.304], [40.0, 1.232], [45.0, 1.131],
                 [49.6, 1.007]]

  - id: ads33e.quickness.yaw.hover.tracking
    title: Heading quickness, hover/low speed, target acquisition and tracking
    document: ADS-33E-PRF
    section: >-
      hover/low-speed moderate-amplitude heading changes (heading quickness) chart, panel (a)
      'Target Acquisition and Tracking'
    source: >-
      Vertices digitised from a public image of the ADS-33E-PRF hover/low-speed
      moderate-amplitude heading-change (heading quickness) chart, published in the GitHub
      repository Ye-Dehuo/Quadrotor-Attitude-Control
      (img/Medium_Amplitude_Attitude_Level_Diagram.png, commit ad34015), digitised for hqcert on
      the drawn grid (0-60 deg, 0-2.5 1/s)
    status: provisional
    status_note: >-
      Provisional: one clean image of the standard's chart, digitised (error about +/-0.3 deg,
      +/-0.015 1/s). Level 1 lies above the Level 1/2 line. Each line starts with a short
      vertical stub at 10 deg (no requirement below 10 deg) and ends at the chart edge, 60 deg.
      A second (student) digitisation runs 0.00-0.08 1/s higher; the clean image is preferred.
    axis: yaw
    flight_phase: hover_low_speed
    mte: tracking
    kind: chart
    metric: {name: attitude_quickness, x: attitude_change_min_deg, y: quickness_per_s}
    applies_when:
      attitude_change_min_deg: {min: 10.0, max: 60.0}
    chart:
      better: above
      x_range: [0.0, 60.0]
      y_range: [0.0, 2.5]
      level_1_2:
        status: provisional
        note: >-
          digitised
        points: [[10.0, 1.73], [12.0, 1.673], [15.0, 1.574], [20.0, 1.433], [25.0, 1.333],
                 [30.0, 1.225], [35.0, 1.16], [40.0, 1.1], [45.0, 1.067], [50.0, 1.032],
                 [55.0, 1.016], [60.0, 1.0]]
      level_2_3:
        status: provisional
        note: >-
          digitised
        points: [[10.0, 0.605], [12.0, 0.59], [15.0, 0.57], [20.0, 0.535], [25.0, 0.51],
                 [30.0, 0.489], [35.0, 0.459], [40.0, 0.434], [45.0, 0.417], [50.0, 0.394],
                 [55.0, 0.378], [60.0, 0.361]]

  - id: ads33e.quickness.yaw.hover.other_mte
    title: Heading quickness, hover/low speed, all other MTEs
    document: ADS-33E-PRF
    section: >-
      hover/low-speed moderate-amplitude heading changes (heading quickness) chart, panel (b)
      'All Other MTEs'
    source: >-
      Vertices digitised from a public image of the ADS-33E-PRF hover/low-speed
      moderate-amplitude heading-change (heading quickness) chart, published in the GitHub
      repository Ye-Dehuo/Quadrotor-Attitude-Control
      (img/Medium_Amplitude_Attitude_Level_Diagram.png, commit ad34015), digitised for hqcert on
      the drawn grid (0-60 deg, 0-2.5 1/s)
    status: provisional
    status_note: >-
      Provisional: one clean image of the standard's chart, digitised (error about +/-0.3 deg,
      +/-0.015 1/s). Level 1 lies above the Level 1/2 line. Each line starts with a short
      vertical stub at 10 deg (no requirement below 10 deg) and ends at the chart edge, 60 deg.
    axis: yaw
    flight_phase: hover_low_speed
    mte: all_other
    kind: chart
    metric: {name: attitude_quickness, x: attitude_change_min_deg, y: quickness_per_s}
    applies_when:
      attitude_change_min_deg: {min: 10.0, max: 60.0}
    chart:
      better: above
      x_range: [0.0, 60.0]
      y_range: [0.0, 2.5]
      level_1_2:
        status: provisional
        note: >-
          digitised
        points: [[10.0, 1.37], [12.0, 1.297], [15.0, 1.188], [20.0, 1.0], [25.0, 0.831],
                 [30.0, 0.682], [35.0, 0.594], [40.0, 0.51], [45.0, 0.462], [50.0, 0.406],
                 [55.0, 0.366], [60.0, 0.344]]
      level_2_3:
        status: provisional
        note: >-
          digitised
        points: [[10.0, 0.416], [12.0, 0.402], [15.0, 0.377], [20.0, 0.326], [25.0, 0.29],
                 [30.0, 0.257], [35.0, 0.229], [40.0, 0.205], [45.0, 0.185], [50.0, 0.17],
                 [55.0, 0.161], [60.0, 0.157]]

  # Large amplitude: control power, minimum achievable rate [deg/s] per agility level, hover and
  # low speed, rate response types. `achievable_rate_deg_s` is the smaller of the rate magnitudes
  # reached in the two directions (the table gives each limit as ±). The table's single "Level
  # 2/3" column is encoded as the Level 2/3 boundary.
  - id: ads33e.control_power.pitch.hover
    title: Pitch control power (minimum achievable pitch rate), hover/low speed
    document: ADS-33E-PRF
    section: hover/low-speed large-amplitude pitch attitude changes (control power)
    source: >-
      A secondary reproduction of the ADS-33E-PRF hover/low-speed control-power table (single
      source, not re-read in the standard)
    status: provisional
    status_note: >-
      Single secondary source (provisional). Rate response types.
    axis: pitch
    flight_phase: hover_low_speed
    mte: any
    kind: table
    metric: {name: control_power, quantities: [achievable_rate_deg_s]}
    table:
      row_key: agility
      rows:
        limited:
          level_1_2: {achievable_rate_deg_s: {min: 6.0, status: provisional}}
          level_2_3: {achievable_rate_deg_s: {min: 3.0, status: provisional}}
        moderate:
          level_1_2: {achievable_rate_deg_s: {min: 13.0, status: provisional}}
          level_2_3: {achievable_rate_deg_s: {min: 6.0, status: provisional}}
        aggressive:
          level_1_2: {achievable_rate_deg_s: {min: 30.0, status: provisional}}
          level_2_3: {achievable_rate_deg_s: {min: 13.0, status: provisional}}

  - id: ads33e.control_power.roll.hover
    title: Roll control power (minimum achievable roll rate), hover/low speed
    document: ADS-33E-PRF
    section: hover/low-speed large-amplitude roll attitude changes (control power)
    source: >-
      A secondary reproduction of the ADS-33E-PRF hover/low-speed control-power table (single
      source, not re-read in the standard); cross-check: Ham, Gardner and Tischler, Flight
      testing and frequency domain analysis for rotorcraft handling qualities characteristics
      (OH-58D), a roll rate of ±50 deg/s "meets ADS-33 Level 1 roll rate requirements for
      limited and aggressive maneuvering" (ADS-33C era)
    status: provisional
    status_note: >-
      Single secondary source (provisional). Rate response types. The Level 1 rates of the
      limited and aggressive rows (21 and 50 deg/s) are at most 50 deg/s, as the OH-58D flight
      test report implies (illustrative cross-check: it gives no table value).
    axis: roll
    flight_phase: hover_low_speed
    mte: any
    kind: table
    metric: {name: control_power, quantities: [achievable_rate_deg_s]}
    table:
      row_key: agility
      rows:
        limited:
          level_1_2: {achievable_rate_deg_s: {min: 21.0, status: provisional}}
          level_2_3: {achievable_rate_deg_s: {min: 15.0, status: provisional}}
        moderate:
          level_1_2: {achievable_rate_deg_s: {min: 50.0, status: provisional}}
          level_2_3: {achievable_rate_deg_s: {min: 21.0, status: provisional}}
        aggressive:
          level_1_2: {achievable_rate_deg_s: {min: 50.0, status: provisional}}
          level_2_3: {achievable_rate_deg_s: {min: 50.0, status: provisional}}

  - id: ads33e.control_power.yaw.hover
    title: Yaw control power (minimum achievable yaw rate), hover/low speed
    document: ADS-33E-PRF
    section: hover/low-speed large-amplitude heading changes (control power)
    source: >-
      A secondary reproduction of the ADS-33E-PRF hover/low-speed control-power table (single
      source, not re-read in the standard); moderate-agility Level 1 also in the summary of the
      ADS-33 hover/low-speed yaw criteria at heli-air.net (2016-04-20, "the limit for moderate
      agility MTE is +/-22 deg/s for Level 1 HQ")
    status: provisional
    status_note: >-
      Moderate-agility Level 1 (±22 deg/s) provisional (one secondary summary, medium
      confidence); every other number from a single secondary source (provisional). Rate
      response types.
    axis: yaw
    flight_phase: hover_low_speed
    mte: any
    kind: table
    metric: {name: control_power, quantities: [achievable_rate_deg_s]}
    table:
      row_key: agility
      rows:
        limited:
          level_1_2: {achievable_rate_deg_s: {min: 9.5, status: provisional}}
          level_2_3: {achievable_rate_deg_s: {min: 5.0, status: provisional}}
        moderate:
          level_1_2:
            achievable_rate_deg_s:
              min: 22.0
              status: provisional
              note: heli-air.net summary of the ADS-33 hover/low-speed yaw criteria
          level_2_3: {achievable_rate_deg_s: {min: 9.5, status: provisional}}
        aggressive:
          level_1_2: {achievable_rate_deg_s: {min: 60.0, status: provisional}}
          level_2_3: {achievable_rate_deg_s: {min: 22.0, status: provisional}}

  # Mid-term response: damping ratio of the oscillatory modes. No Level 2 boundary is given, so
  # only the Level 1/2 limit is encoded (the s-plane oscillation limits follow).
  - id: ads33e.mid_term.pitch.hover
    title: Pitch mid-term response damping, hover/low speed
    document: ADS-33E-PRF
    section: hover/low-speed mid-term response and dynamic stability (pitch)
    source: >-
      The rule of thumb zeta >= 0.35 quoted for the ADS-33E-PRF hover/low-speed pitch (roll)
      oscillation limits (single secondary source)
    status: provisional
    status_note: >-
      Level 1 zeta >= 0.35 from a single secondary source (provisional). The standard uses an
      s-plane region with relaxed limits below about 0.5 rad/s: this limit is applied at every
      frequency, which is conservative for low-frequency modes. Level 2 boundary not given.
    axis: pitch
    flight_phase: hover_low_speed
    mte: any
    kind: threshold
    metric: {name: mid_term_damping, quantities: [zeta]}
    limits:
      level_1_2:
        zeta: {min: 0.35, status: provisional}

  - id: ads33e.mid_term.roll.hover
    title: Roll mid-term response damping, hover/low speed
    document: ADS-33E-PRF
    section: hover/low-speed mid-term response and dynamic stability (roll)
    source: >-
      The rule of thumb zeta >= 0.35 quoted for the ADS-33E-PRF hover/low-speed pitch (roll)
      oscillation limits (single secondary source)
    status: provisional
    status_note: >-
      Level 1 zeta >= 0.35 from a single secondary source (provisional). The standard uses an
      s-plane region with relaxed limits below about 0.5 rad/s: this limit is applied at every
      frequency, which is conservative for low-frequency modes. Level 2 boundary not given.
    axis: roll
    flight_phase: hover_low_speed
    mte: any
    kind: threshold
    metric: {name: mid_term_damping, quantities: [zeta]}
    limits:
      level_1_2:
        zeta: {min: 0.35, status: provisional}

  # s-plane oscillation limits: the eigenvalue (sigma = Re lambda, positive unstable; omega_d =
  # |Im lambda|) of the axis' least-damped mode against Level regions. Level 1 lies right of the
  # Level 1/2 line travelled from its upper-left end (left of the zeta ~ 0.35 line above about
  # 0.5 rad/s, inside the arc of omega_n ~ 0.5 rad/s and the line back to the origin below it);
  # Level 1 and 2 lie left of the Level 2/3 line sigma = 0.139 rad/s. Each line runs on along its
  # end segments.
  - id: ads33e.oscillation.pitch.hover
    title: Pitch oscillation limits (s-plane), hover/low speed
    document: ADS-33E-PRF
    section: >-
      3.3.2.3 and Figure 7, 'Limits on pitch (roll) oscillations, hover and low speed' (panel of
      the Level 1/2 line not identified, probably fully attended / UCE 1)
    source: >-
      Level 2/3: a public source record of a Bo 105 simulation that read ADS-33E-PRF 3.3.2.3 and
      Figure 7 (sigma 0.139 rad/s, time to double 5 s), and an independent student digitisation
      in the GitHub repository YPrencipe/CCHThesis (phugHQ2.mat, commit 6e83c61: sigma
      0.1379-0.1392 rad/s for omega_d 0-0.80 rad/s). Level 1/2: the same student digitisation
      (phugHQ1.mat)
    status: illustrative
    status_note: >-
      Level 2/3 boundary sourced (two independent sources): sigma = 0.139 rad/s = ln 2 / 5 s,
      drawn for omega_d 0-0.8 rad/s and held above. Level 1/2 region illustrative (a student
      digitisation, panel not named). The assessment gives an unstable closed loop no Level,
      so points with sigma > 0 are judged only when this criterion is evaluated directly.
    axis: pitch
    flight_phase: hover_low_speed
    mte: any
    kind: region
    metric: {name: oscillation, x: sigma_rad_s, y: omega_d_rad_s}
    region:
      x_range: [-0.6, 0.3]
      y_range: [0.0, 1.0]
      level_1_2:
        status: illustrative
        side: right
        note: >-
          student digitisation: a zeta ~ 0.34 line above omega_d ~ 0.49 rad/s, an arc of omega_n
          ~ 0.515 rad/s from sigma -0.18 to +0.10, a line back to the origin
        points: [[-0.2002, 0.5531], [-0.1761, 0.4853], [-0.1329, 0.4967], [-0.0822, 0.5068],
                 [-0.0497, 0.5114], [0.0001, 0.5136], [0.0499, 0.5114], [0.0996, 0.5052],
                 [0.0489, 0.2474], [0.0001, 0.0051]]
      level_2_3:
        status: sourced
        side: left
        note: sigma = 0.139 rad/s (time to double amplitude 5 s)
        points: [[0.139, 0.0], [0.139, 0.8]]

  # s-plane oscillation limits: the eigenvalue (sigma = Re lambda, positive unstable; omega_d =
  # |Im lambda|) of the axis' least-damped mode against Level regions. Level 1 lies right of the
  # Level 1/2 line travelled from its upper-left end (left of the zeta ~ 0.35 line above about
  # 0.5 rad/s, inside the arc of omega_n ~ 0.5 rad/s and the line back to the origin below it);
  # Level 1 and 2 lie left of the Level 2/3 line sigma = 0.139 rad/s. Each line runs on along its
  # end segments.
  - id: ads33e.oscillation.roll.hover
    title: Roll oscillation limits (s-plane), hover/low speed
    document: ADS-33E-PRF
    section: >-
      3.3.2.3 and Figure 7, 'Limits on pitch (roll) oscillations, hover and low speed' (panel of
      the Level 1/2 line not identified, probably fully attended / UCE 1)
    source: >-
      Level 2/3: a public source record of a Bo 105 simulation that read ADS-33E-PRF 3.3.2.3 and
      Figure 7 (sigma 0.139 rad/s, time to double 5 s), and an independent student digitisation
      in the GitHub repository YPrencipe/CCHThesis (phugHQ2.mat, commit 6e83c61: sigma
      0.1379-0.1392 rad/s for omega_d 0-0.80 rad/s). Level 1/2: the same student digitisation
      (phugHQ1.mat)
    status: illustrative
    status_note: >-
      Level 2/3 boundary sourced (two independent sources): sigma = 0.139 rad/s = ln 2 / 5 s,
      drawn for omega_d 0-0.8 rad/s and held above. Level 1/2 region illustrative (a student
      digitisation, panel not named). The assessment gives an unstable closed loop no Level,
      so points with sigma > 0 are judged only when this criterion is evaluated directly.
    axis: roll
    flight_phase: hover_low_speed
    mte: any
    kind: region
    metric: {name: oscillation, x: sigma_rad_s, y: omega_d_rad_s}
    region:
      x_range: [-0.6, 0.3]
      y_range: [0.0, 1.0]
      level_1_2:
        status: illustrative
        side: right
        note: >-
          student digitisation: a zeta ~ 0.34 line above omega_d ~ 0.49 rad/s, an arc of omega_n
          ~ 0.515 rad/s from sigma -0.18 to +0.10, a line back to the origin
        points: [[-0.2002, 0.5531], [-0.1761, 0.4853], [-0.1329, 0.4967], [-0.0822, 0.5068],
                 [-0.0497, 0.5114], [0.0001, 0.5136], [0.0499, 0.5114], [0.0996, 0.5052],
                 [0.0489, 0.2474], [0.0001, 0.0051]]
      level_2_3:
        status: sourced
        side: left
        note: sigma = 0.139 rad/s (time to double amplitude 5 s)
        points: [[0.139, 0.0], [0.139, 0.8]]

  - id: ads33e.mid_term.yaw.hover
    title: Yaw mid-term response damping, hover/low speed
    document: ADS-33E-PRF
    section: hover/low-speed yaw mid-term response and dynamic stability
    source: >-
      Summary of the ADS-33 hover/low-speed yaw criteria at heli-air.net (2016-04-20): "For
      Level 1, the minimum value of 0.19 is specified for yaw damping ratio for all oscillations
      with a frequency of more than 0.5 rad/s"
    status: illustrative
    status_note: >-
      Level 1 zeta >= 0.19 for oscillations above 0.5 rad/s, one secondary summary of low
      confidence (illustrative, not a regulatory value). Modes below 0.5 rad/s get no Level
      (limits there not encoded); at exactly 0.5 rad/s the limit is applied. Level 2 boundary
      not given.
    axis: yaw
    flight_phase: hover_low_speed
    mte: any
    kind: threshold
    metric: {name: mid_term_damping, quantities: [zeta, omega_n_rad_s]}
    applies_when:
      omega_n_rad_s: {min: 0.5}
    limits:
      level_1_2:
        zeta: {min: 0.19, status: illustrative}

  # Height response to a collective step in hover: fit of
  # hdot/delta_c = K exp(-tau_hdot_eq s) / (T_hdot_eq s + 1) to the first 5 s of vertical rate.
  # The chart's Level 1 region is the corner T_hdot_eq <= 5 s, tau_hdot_eq <= 0.20 s; its Level 2
  # region tau_hdot_eq <= 0.30 s for any T_hdot_eq.
  - id: ads33e.heave.hover
    title: Height (heave) response to collective, hover
    document: ADS-33E-PRF
    section: hover height response to collective
    source: >-
      Summary of the ADS-33 hover/low-speed heave-axis criteria (after Raol and Singh) at
      heli-air.net (2016-04-20): "For HQ Level 1 the max T is 5 s and max delay is 0.2 s, and
      for HQ Level 2 the max T is infinity and the delay is 0.3 s"; T <= 5 s for Level 1 also in
      the changelog of an independent simulator
    status: provisional
    status_note: >-
      Level 1 limits sourced (two independent sources); the Level 2/3 limit tau_hdot_eq <= 0.30 s
      from one source (provisional). Level 1 needs both limits; Level 2 allows any T_hdot_eq.
      The fit-quality floor (r^2, provisional) is a condition on the fit, not part of this
      criterion.
    axis: heave
    flight_phase: hover_low_speed
    mte: any
    kind: threshold
    metric: {name: heave_response, quantities: [t_hdot_eq_s, tau_hdot_eq_s]}
    limits:
      level_1_2:
        t_hdot_eq_s: {max: 5.0, status: sourced}
        tau_hdot_eq_s: {max: 0.20, status: sourced}
      level_2_3:
        tau_hdot_eq_s: {max: 0.30, status: provisional}

  # Interaxis coupling, hover: peak off-axis attitude within 4 s over the on-axis attitude at
  # 4 s, for aggressive/tracking MTEs.
  - id: ads33e.coupling.pitch_to_roll.hover.tracking
    title: Pitch-to-roll coupling (roll response to a pitch input), hover
    document: ADS-33E-PRF
    section: hover interaxis coupling (pitch-roll)
    source: >-
      A public hobby-grade flight-test tool ("Must be <0.25 for Level 1 hover"; its own metric
      definition differs from ADS-33's); the Level 2 value 0.60 was not found in a source
    status: illustrative
    status_note: >-
      Illustrative: Level 1 ratio 0.25 from one low-confidence source, Level 2 ratio 0.60 an
      unconfirmed recollection; not regulatory values. For aggressive and tracking MTEs.
    axis: pitch
    flight_phase: hover_low_speed
    mte: tracking
    kind: threshold
    metric: {name: interaxis_coupling, quantities: [off_axis_attitude_ratio]}
    limits:
      level_1_2:
        off_axis_attitude_ratio: {max: 0.25, status: illustrative}
      level_2_3:
        off_axis_attitude_ratio: {max: 0.60, status: illustrative}

  - id: ads33e.coupling.roll_to_pitch.hover.tracking
    title: Roll-to-pitch coupling (pitch response to a roll input), hover
    document: ADS-33E-PRF
    section: hover interaxis coupling (pitch-roll)
    source: >-
      A public hobby-grade flight-test tool ("Must be <0.25 for Level 1 hover"; its own metric
      definition differs from ADS-33's); the Level 2 value 0.60 was not found in a source
    status: illustrative
    status_note: >-
      Illustrative: Level 1 ratio 0.25 from one low-confidence source, Level 2 ratio 0.60 an
      unconfirmed recollection; not regulatory values. For aggressive and tracking MTEs.
    axis: roll
    flight_phase: hover_low_speed
    mte: tracking
    kind: threshold
    metric: {name: interaxis_coupling, quantities: [off_axis_attitude_ratio]}
    limits:
      level_1_2:
        off_axis_attitude_ratio: {max: 0.25, status: illustrative}
      level_2_3:
        off_axis_attitude_ratio: {max: 0.60, status: illustrative}
