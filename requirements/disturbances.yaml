# Atmospheric disturbance levels (light / moderate / severe) of the MHQRM, as data.
#
# MOC VTOL.2135 names the three atmospheric disturbance levels of its rating matrix but defines
# no gust or turbulence values for them ("The exact values of the gusts are currently not defined
# for each AD level", as quoted secondarily; MOC-VTOL.2135-secondary). Every number
# below is therefore an APPLICANT ASSUMPTION: the MIL-F-8785C low-altitude turbulence model with
# the reference winds W20 its light / moderate / severe curves use. Replace them with the values
# agreed with the authority; keep `source`, `status` and `status_note` up to date.
#
# Read by hqcert.dynamics.turbulence.load_disturbance_levels(); the formulas the numbers feed are
# in the docstring of hqcert.dynamics.turbulence and in docs/disturbances-and-failures.md.
# Status words as in requirements/README.md (sourced / provisional / illustrative).

schema_version: 1
title: Atmospheric disturbance levels for MHQRM assessments (applicant assumption)
documents:
  MIL-F-8785C: >-
    Military Specification, Flying Qualities of Piloted Airplanes, MIL-F-8785C, section 3.7
    (atmospheric disturbances: continuous random turbulence, discrete gusts, wind shear).
  MIL-HDBK-1797: >-
    Military Handbook, Flying Qualities of Piloted Aircraft, MIL-HDBK-1797 (shaping filters of
    the Dryden and von Karman forms).
  MOC-VTOL.2135: >-
    EASA Means of Compliance with SC-VTOL, MOC VTOL.2135 (MHQRM); defines the disturbance levels
    by name only.
  MOC-VTOL.2135-secondary: >-
    Public secondary sources quoting EASA MOC VTOL.2135 (MHQRM matrices, dimensions and their
    definitions).
note: >-
  MOC VTOL.2135 gives no gust values for its disturbance levels; the W20 values and the
  turbulence model are the applicant's stated assumption, not regulatory values.

turbulence:
  model: mil-f-8785c-low-altitude
  form: dryden
  sigma_w_over_w20: 0.1
  height_floor_ft: 10.0
  height_ceiling_ft: 1000.0
  source: MIL-F-8785C section 3.7 (low-altitude model) via MOC-VTOL.2135-secondary
  status: provisional
  status_note: >-
    L_w = h, L_u = L_v = h / (0.177 + 0.000823 h)^1.2, sigma_u / sigma_w = sigma_v / sigma_w =
    1 / (0.177 + 0.000823 h)^0.4 (h in ft, 10 ft <= h < 1000 ft), sigma_w = 0.1 W20. Not checked
    against the standard's text; its use for the MOC VTOL.2135 levels is an applicant assumption.

levels:
  light:
    w20_kt: 15
    source: MOC-VTOL.2135-secondary (example assumption after MIL-F-8785C)
    status: illustrative
    status_note: >-
      Unverified applicant assumption (MOC-VTOL.2135-secondary: confidence low): MOC VTOL.2135 defines no
      gust value for the level. Not a regulatory value; agree it with the authority.
  moderate:
    w20_kt: 30
    source: MOC-VTOL.2135-secondary (example assumption after MIL-F-8785C)
    status: illustrative
    status_note: >-
      Unverified applicant assumption (MOC-VTOL.2135-secondary: confidence low): MOC VTOL.2135 defines no
      gust value for the level. Not a regulatory value; agree it with the authority.
  severe:
    w20_kt: 45
    source: MOC-VTOL.2135-secondary (example assumption after MIL-F-8785C)
    status: illustrative
    status_note: >-
      Unverified applicant assumption (MOC-VTOL.2135-secondary: confidence low): MOC VTOL.2135 defines no
      gust value for the level. Not a regulatory value; agree it with the authority.

shear:
  law: log
  reference_height_ft: 20.0
  roughness_length_ft: {category_c: 0.15, other: 2.0}
  source: MIL-F-8785C section 3.7 (wind shear, low altitude)
  status: provisional
  status_note: >-
    Mean wind W(h) = W20 ln(h / z0) / ln(20 / z0), z0 = 0.15 ft for Category C (terminal)
    flight phases and 2.0 ft for the others; not checked against the standard's text.

hover:
  transport_speed: mean_wind
  mean_wind_flown: false
  status: illustrative
  note: >-
    Frozen turbulence needs a speed at which the gust field passes the aircraft. In hover it is
    taken as the mean wind at the aircraft's height from W20 and the Category C shear profile
    (the larger of that and the airspeed in forward flight). The hover records are flown about
    the calm-air hover trim: the steady part of the mean wind is a separate trim condition
    (hqcert.dynamics.wind.SteadyWind), not added to the turbulence. A modelling choice of this
    tool, not a value from a standard.

# Default record: a 60 s measured window at a 5 ms step (the RK4 step of the reference vehicle,
# equal to its sensor delay), after a 10 s lead-in over whose first 5 s the turbulence fades in
# (the aircraft starts from its calm-air trim). Test-design choices, not requirements.
record:
  duration_s: 60.0
  dt_s: 0.005
  seed: 20240607
  height_agl_m: 10.0
  lead_in_s: 10.0
  fade_in_s: 5.0
