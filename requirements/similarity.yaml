# Similarity rules that carry a sub-scale vehicle's metrics to the full-scale aircraft it stands
# for, before they are judged against criteria written for full-size aircraft and a pilot on board.
#
# Froude similarity (same V^2/(g L), same density ratio and mass distribution) with the length
# scale N = L_full / L_model: a quantity of dimensions length^a time^b scales by N^(a + b/2) from
# model to full scale (times x sqrt(N), frequencies and rates / sqrt(N), speeds x sqrt(N),
# attitudes and ratios unchanged). N is an applicant assumption stated in the plan with its basis.
#
# `quantities` gives the dimensions of every metric quantity that criteria read (the names of
# `metric` in the criteria files): `length` and `time` exponents, absent meaning 0. Angles are
# dimensionless. A criterion input missing here is refused when a similarity rule is applied.
schema_version: 1
rules:
  froude:
    title: Froude similarity
    source: >-
      Dimensional analysis of rigid-body flight dynamics at equal Froude number, the usual basis
      of dynamically scaled free-flight models (Wolowicz, Bowman and Gilbert, Similitude
      Requirements and Scaling Relationships as Applied to Model Testing, NASA TP-1435, 1979)
    status: sourced
    # model-to-full-scale factor of a unit of each dimension, as a power of N
    exponents: {length: 1.0, time: 0.5}
    unscaled:
      - >-
        Reynolds number: the model flies at a Reynolds number about N^1.5 times smaller, so its
        aerodynamic coefficients (stall, rotor profile drag, interference) are not those of the
        full-scale aircraft.
      - >-
        Motor and sensor dynamics: the time constants of the motors, filters and sensors are those
        of the model's hardware, not Froude-scaled ones.
      - >-
        Computation and transport delays of the flight control computer are the model's.
      - >-
        The pilot: the criteria describe a pilot on board a full-size aircraft; pilot dynamics,
        cues and workload do not scale.
      - >-
        Mass: at equal density the rule implies a full-scale mass N^3 times the model's (64 times
        at N = 4); a full-size design of another mass or mass distribution is
        not dynamically similar to the model.
      - >-
        The atmospheric disturbances flown on the model (turbulence records, gusts) are not
        Froude-scaled: disturbance metrics are judged as computed.
quantities:
  omega_bw_rad_s: {time: -1}
  omega_bw_phase_rad_s: {time: -1}
  omega_bw_gain_rad_s: {time: -1}
  omega_180_rad_s: {time: -1}
  tau_p_s: {time: 1}
  quickness_per_s: {time: -1}
  attitude_change_min_deg: {}
  achievable_rate_deg_s: {time: -1}
  zeta: {}
  omega_n_rad_s: {time: -1}
  zeta_omega_n_rad_s: {time: -1}
  sigma_rad_s: {time: -1}
  omega_d_rad_s: {time: -1}
  t_double_s: {time: 1}
  t_half_s: {time: 1}
  period_s: {time: 1}
  tau_r_s: {time: 1}
  t_hdot_eq_s: {time: 1}
  tau_hdot_eq_s: {time: 1}
  hdot_m_s: {length: 1, time: -1}
  off_axis_attitude_ratio: {}
  attitude_rms_deg: {}
  drb_rad_s: {time: -1}
  drp_db: {}
  saturated_fraction: {}
  peak_attitude_change_deg: {}
