# Test oracle: the ADS-33E-PRF chart boundaries and thresholds as digitised (vertices, Level
# boundary, status), kept apart from requirements/ads33e.yaml so that the encoding can be checked
# vertex by vertex. Sources: public images of the standard's heading charts, a student
# digitisation of its quickness and oscillation charts, secondary summaries (see the `source` of
# each criterion in requirements/ads33e.yaml).
boundaries:
- id: hover_yaw_bandwidth_TAT_L1_L2
  axis: yaw
  level_boundary: 1/2
  status: provisional
  metric_x: omega_BW_psi_rad_s
  metric_y: tau_p_psi_s
  vertices:
  - [3.47, 0.0]
  - [3.47, 0.05]
  - [3.46, 0.1]
  - [3.47, 0.12]
  - [3.48, 0.13]
  - [3.5, 0.14]
  - [3.53, 0.15]
  - [3.56, 0.16]
  - [3.61, 0.17]
  - [3.64, 0.18]
  - [3.68, 0.19]
  - [3.71, 0.2]
  - [3.89, 0.22]
  - [4.1, 0.24]
  - [4.23, 0.25]
  - [4.34, 0.26]
  - [4.46, 0.27]
  - [4.57, 0.28]
  - [4.7, 0.29]
  - [4.82, 0.3]
  - [4.91, 0.309]
- id: hover_yaw_bandwidth_TAT_L2_L3
  axis: yaw
  level_boundary: 2/3
  status: provisional
  metric_x: omega_BW_psi_rad_s
  metric_y: tau_p_psi_s
  vertices:
  - [1.99, 0.0]
  - [1.99, 0.05]
  - [1.99, 0.1]
  - [1.99, 0.12]
  - [2.0, 0.13]
  - [2.02, 0.14]
  - [2.05, 0.15]
  - [2.09, 0.16]
  - [2.14, 0.17]
  - [2.2, 0.18]
  - [2.27, 0.19]
  - [2.34, 0.2]
  - [2.47, 0.21]
  - [2.55, 0.22]
  - [2.75, 0.24]
  - [2.87, 0.25]
  - [3.1, 0.27]
  - [3.22, 0.28]
  - [3.45, 0.3]
  - [3.7, 0.32]
  - [3.93, 0.34]
  - [4.19, 0.36]
  - [4.44, 0.38]
  - [4.58, 0.395]
- id: hover_yaw_bandwidth_other_L1_L2
  axis: yaw
  level_boundary: 1/2
  status: provisional
  metric_x: omega_BW_psi_rad_s
  metric_y: tau_p_psi_s
  vertices:
  - [2.0, 0.0]
  - [2.0, 0.05]
  - [2.0, 0.1]
  - [2.0, 0.12]
  - [2.01, 0.13]
  - [2.03, 0.14]
  - [2.06, 0.15]
  - [2.09, 0.16]
  - [2.14, 0.17]
  - [2.19, 0.18]
  - [2.26, 0.19]
  - [2.34, 0.2]
  - [2.44, 0.21]
  - [2.51, 0.22]
  - [2.61, 0.23]
  - [2.71, 0.24]
  - [2.81, 0.25]
  - [2.92, 0.26]
  - [3.05, 0.27]
  - [3.13, 0.28]
  - [3.25, 0.29]
  - [3.36, 0.3]
  - [3.6, 0.32]
  - [3.83, 0.34]
  - [4.07, 0.36]
  - [4.32, 0.38]
  - [4.47, 0.395]
- id: hover_yaw_bandwidth_other_L2_L3
  axis: yaw
  level_boundary: 2/3
  status: provisional
  metric_x: omega_BW_psi_rad_s
  metric_y: tau_p_psi_s
  vertices:
  - [0.47, 0.0]
  - [0.46, 0.05]
  - [0.46, 0.1]
  - [0.47, 0.12]
  - [0.48, 0.13]
  - [0.5, 0.14]
  - [0.52, 0.15]
  - [0.55, 0.16]
  - [0.6, 0.17]
  - [0.66, 0.18]
  - [0.74, 0.19]
  - [0.81, 0.2]
  - [0.91, 0.21]
  - [1.0, 0.219]
  - [1.12, 0.23]
  - [1.21, 0.24]
  - [1.3, 0.25]
  - [1.43, 0.26]
  - [1.57, 0.27]
  - [1.68, 0.28]
  - [1.79, 0.29]
  - [1.92, 0.3]
  - [2.16, 0.32]
  - [2.4, 0.34]
  - [2.71, 0.365]
  - [2.87, 0.378]
  - [3.05, 0.393]
- id: fwd_yaw_bandwidth_air_combat_L1_L2
  axis: yaw
  level_boundary: 1/2
  status: illustrative
  metric_x: omega_BW_psi_rad_s
  metric_y: tau_p_psi_s
  vertices:
  - [3.47, 0.0]
  - [3.47, 0.05]
  - [3.46, 0.1]
  - [3.47, 0.12]
  - [3.48, 0.13]
  - [3.5, 0.14]
  - [3.53, 0.15]
  - [3.56, 0.16]
  - [3.61, 0.17]
  - [3.64, 0.18]
  - [3.68, 0.19]
  - [3.71, 0.2]
  - [3.89, 0.22]
  - [4.1, 0.24]
  - [4.23, 0.25]
  - [4.34, 0.26]
  - [4.46, 0.27]
  - [4.57, 0.28]
  - [4.7, 0.29]
  - [4.82, 0.3]
  - [4.91, 0.309]
- id: fwd_yaw_bandwidth_air_combat_L2_L3
  axis: yaw
  level_boundary: 2/3
  status: illustrative
  metric_x: omega_BW_psi_rad_s
  metric_y: tau_p_psi_s
  vertices:
  - [1.99, 0.0]
  - [1.99, 0.05]
  - [1.99, 0.1]
  - [1.99, 0.12]
  - [2.0, 0.13]
  - [2.02, 0.14]
  - [2.05, 0.15]
  - [2.09, 0.16]
  - [2.14, 0.17]
  - [2.2, 0.18]
  - [2.27, 0.19]
  - [2.34, 0.2]
  - [2.47, 0.21]
  - [2.55, 0.22]
  - [2.75, 0.24]
  - [2.87, 0.25]
  - [3.1, 0.27]
  - [3.22, 0.28]
  - [3.45, 0.3]
  - [3.7, 0.32]
  - [3.93, 0.34]
  - [4.19, 0.36]
  - [4.44, 0.38]
  - [4.58, 0.395]
- id: hover_yaw_quickness_TAT_L1_L2
  axis: yaw
  level_boundary: 1/2
  status: provisional
  metric_x: delta_psi_min_deg
  metric_y: r_pk_over_delta_psi_pk_1_per_s
  vertices:
  - [10.0, 1.73]
  - [12.0, 1.673]
  - [15.0, 1.574]
  - [20.0, 1.433]
  - [25.0, 1.333]
  - [30.0, 1.225]
  - [35.0, 1.16]
  - [40.0, 1.1]
  - [45.0, 1.067]
  - [50.0, 1.032]
  - [55.0, 1.016]
  - [60.0, 1.0]
- id: hover_yaw_quickness_TAT_L2_L3
  axis: yaw
  level_boundary: 2/3
  status: provisional
  metric_x: delta_psi_min_deg
  metric_y: r_pk_over_delta_psi_pk_1_per_s
  vertices:
  - [10.0, 0.605]
  - [12.0, 0.59]
  - [15.0, 0.57]
  - [20.0, 0.535]
  - [25.0, 0.51]
  - [30.0, 0.489]
  - [35.0, 0.459]
  - [40.0, 0.434]
  - [45.0, 0.417]
  - [50.0, 0.394]
  - [55.0, 0.378]
  - [60.0, 0.361]
- id: hover_yaw_quickness_other_L1_L2
  axis: yaw
  level_boundary: 1/2
  status: provisional
  metric_x: delta_psi_min_deg
  metric_y: r_pk_over_delta_psi_pk_1_per_s
  vertices:
  - [10.0, 1.37]
  - [12.0, 1.297]
  - [15.0, 1.188]
  - [20.0, 1.0]
  - [25.0, 0.831]
  - [30.0, 0.682]
  - [35.0, 0.594]
  - [40.0, 0.51]
  - [45.0, 0.462]
  - [50.0, 0.406]
  - [55.0, 0.366]
  - [60.0, 0.344]
- id: hover_yaw_quickness_other_L2_L3
  axis: yaw
  level_boundary: 2/3
  status: provisional
  metric_x: delta_psi_min_deg
  metric_y: r_pk_over_delta_psi_pk_1_per_s
  vertices:
  - [10.0, 0.416]
  - [12.0, 0.402]
  - [15.0, 0.377]
  - [20.0, 0.326]
  - [25.0, 0.29]
  - [30.0, 0.257]
  - [35.0, 0.229]
  - [40.0, 0.205]
  - [45.0, 0.185]
  - [50.0, 0.17]
  - [55.0, 0.161]
  - [60.0, 0.157]
- id: hover_pitch_quickness_TAT_L1_L2
  axis: pitch
  level_boundary: 1/2
  status: illustrative
  metric_x: delta_theta_min_deg
  metric_y: q_pk_over_delta_theta_pk_1_per_s
  vertices:
  - [5.5, 1.58]
  - [7.5, 1.498]
  - [10, 1.413]
  - [12.5, 1.327]
  - [15, 1.247]
  - [17.5, 1.18]
  - [20, 1.121]
  - [22.5, 1.069]
  - [25, 1.018]
  - [27.5, 0.978]
  - [29.9, 0.948]
- id: hover_pitch_quickness_TAT_L2_L3
  axis: pitch
  level_boundary: 2/3
  status: illustrative
  metric_x: delta_theta_min_deg
  metric_y: q_pk_over_delta_theta_pk_1_per_s
  vertices:
  - [5.5, 0.421]
  - [7.5, 0.416]
  - [10, 0.401]
  - [12.5, 0.393]
  - [15, 0.386]
  - [17.5, 0.38]
  - [20, 0.376]
  - [22.5, 0.367]
  - [25, 0.357]
  - [27.5, 0.349]
  - [29.7, 0.345]
- id: hover_roll_quickness_TAT_L1_L2
  axis: roll
  level_boundary: 1/2
  status: illustrative
  metric_x: delta_phi_min_deg
  metric_y: p_pk_over_delta_phi_pk_1_per_s
  vertices:
  - [10.1, 2.4]
  - [12.5, 2.285]
  - [15, 2.172]
  - [17.5, 2.068]
  - [20, 1.949]
  - [25, 1.722]
  - [30, 1.507]
  - [35, 1.372]
  - [40, 1.231]
  - [45, 1.13]
  - [49.7, 1.019]
- id: hover_roll_quickness_TAT_L2_L3
  axis: roll
  level_boundary: 2/3
  status: illustrative
  metric_x: delta_phi_min_deg
  metric_y: p_pk_over_delta_phi_pk_1_per_s
  vertices:
  - [10.2, 1.608]
  - [12.5, 1.575]
  - [15, 1.544]
  - [17.5, 1.517]
  - [20, 1.485]
  - [25, 1.424]
  - [30, 1.363]
  - [35, 1.304]
  - [40, 1.232]
  - [45, 1.131]
  - [49.6, 1.007]
- id: hover_pitch_roll_oscillation_L2_L3
  axis: pitch_roll
  level_boundary: 2/3
  status: sourced
  metric_x: sigma_real_part_rad_s (positive = unstable)
  metric_y: omega_d_imag_part_rad_s
  vertices:
  - [0.139, 0.0]
  - [0.139, 0.8]
- id: hover_pitch_roll_oscillation_L1_L2
  axis: pitch_roll
  level_boundary: 1/2
  status: illustrative
  metric_x: sigma_real_part_rad_s (positive = unstable)
  metric_y: omega_d_imag_part_rad_s
  vertices:
  - [-0.2002, 0.5531]
  - [-0.1761, 0.4853]
  - [-0.1329, 0.4967]
  - [-0.0822, 0.5068]
  - [-0.0497, 0.5114]
  - [0.0001, 0.5136]
  - [0.0499, 0.5114]
  - [0.0996, 0.5052]
  - [0.0489, 0.2474]
  - [0.0001, 0.0051]
- id: hover_heave_height_response_L1_L2
  axis: heave
  level_boundary: 1/2
  status: sourced
  metric_x: T_hdot_eq_s
  metric_y: tau_hdot_eq_s
  vertices:
  - [0.0, 0.2]
  - [5.0, 0.2]
  - [5.0, 0.0]
- id: hover_heave_height_response_L2_L3
  axis: heave
  level_boundary: 2/3
  status: provisional
  metric_x: T_hdot_eq_s
  metric_y: tau_hdot_eq_s
  vertices:
  - [0.0, 0.3]
  - [.inf, 0.3]
thresholds:
- {id: hover_yaw_control_power_moderate_agility_L1, axis: yaw, comparison: '>=', value: 22.0, level_boundary: 1/2,
  status: provisional}
- {id: hover_roll_control_power_L1_upper_bound_ADS33C, axis: roll, comparison: <=, value: 50.0, level_boundary: 1/2,
  status: illustrative}
- {id: hover_yaw_oscillation_damping_L1, axis: yaw, comparison: '>=', value: 0.19, level_boundary: 1/2,
  status: illustrative}
- {id: hover_pitch_roll_cross_coupling_L1_weak, axis: pitch_roll, comparison: <, value: 0.25, level_boundary: 1/2,
  status: illustrative}
- id: cooper_harper_level_map
  axis: all
  comparison: <=
  value: {level_1_max: 3.5, level_2_max: 6.5, level_3_max: 8.5}
  level_boundary: 1/2, 2/3, 3/beyond
  status: provisional
