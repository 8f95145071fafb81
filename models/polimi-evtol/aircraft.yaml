# Reference small lift+cruise eVTOL (PoliMi-eVTOL, Table 1). Every value's origin is listed in
# README.md beside this file: "paper" values are the paper's, the rest are engineering estimates.
schema_version: 1
name: polimi-evtol
description: >-
  Small lift+cruise eVTOL, 7.1 kg, 8 fixed-pitch variable-RPM lift propellers, 2 pushers,
  3 m wing, H-tail. Hover control by differential thrust (pitch, roll) and torque (yaw).
mass:
  mass_kg: 7.1
  cg_m: [0.0, 0.0, 0.049]
  inertia: {ixx_kg_m2: 0.807, iyy_kg_m2: 1.043, izz_kg_m2: 1.801, ixz_kg_m2: 0.0707}
reference:
  wing_area_m2: 0.78
  chord_m: 0.26
  span_m: 3.0
lift_rotor_types:
  lift_propeller:
    diameter_m: 0.178
    blades: 3
    chord_m: 0.0124
    performance_table: {path: tables/lift_propeller.csv}
    polar_inertia_kg_m2: 3.0e-5
    motor: {time_constant_s: 0.04, omega_min_rad_s: 300.0, omega_max_rad_s: 1980.0,
            omega_rate_max_rad_s2: 20000.0}
    # flat-plate estimate of the parked rotor (README): edgewise 1.5 c R cd0, through the disc
    # 1.2 x blade planform
    stopped: {in_plane_drag_area_m2: 4.966e-5, normal_drag_area_m2: 3.973e-3}
pusher_types:
  pusher_propeller:
    diameter_m: 0.2286
    blades: 2
    performance_table: {path: tables/pusher_propeller.csv}
    motor: {time_constant_s: 0.05, omega_min_rad_s: 0.0, omega_max_rad_s: 1000.0}
# Rows front to back: 1 at x = +0.6, 2 at +0.33, 3 at -0.33, 4 at -0.6 m; L/R = left/right.
lift_rotors:
  - {name: R1L, type: lift_propeller, position_m: [0.60, -0.1815, -0.03], spin: cw}
  - {name: R1R, type: lift_propeller, position_m: [0.60, 0.1815, -0.03], spin: ccw}
  - {name: R2L, type: lift_propeller, position_m: [0.33, -0.1815, -0.03], spin: ccw}
  - {name: R2R, type: lift_propeller, position_m: [0.33, 0.1815, -0.03], spin: cw}
  - {name: R3L, type: lift_propeller, position_m: [-0.33, -0.1415, -0.03], spin: cw}
  - {name: R3R, type: lift_propeller, position_m: [-0.33, 0.1415, -0.03], spin: ccw}
  - {name: R4L, type: lift_propeller, position_m: [-0.60, -0.1415, -0.03], spin: ccw}
  - {name: R4R, type: lift_propeller, position_m: [-0.60, 0.1415, -0.03], spin: cw}
pushers:
  - {name: PL, type: pusher_propeller, position_m: [-0.30, -0.40, 0.0], spin: ccw}
  - {name: PR, type: pusher_propeller, position_m: [-0.30, 0.40, 0.0], spin: cw}
surfaces:
  - name: wing_fuselage
    area_m2: 0.78
    chord_m: 0.26
    span_m: 3.0
    position_m: [0.0, 0.0, 0.0]
    incidence_deg: 0.0          # the 4.5 deg wing incidence is inside the body-alpha table
    coefficients: {path: tables/wing_fuselage.csv}
    lateral: {cy_beta_per_rad: -0.2, croll_beta_per_rad: -0.05, cn_beta_per_rad: 0.0}
  - name: horizontal_tail
    area_m2: 0.0937
    chord_m: 0.13
    span_m: 0.721
    position_m: [-1.08, 0.0, -0.05]
    incidence_deg: 0.0
    coefficients: {path: tables/horizontal_tail.csv}
  - name: fin_left
    orientation: vertical
    area_m2: 0.025
    chord_m: 0.13
    span_m: 0.19
    position_m: [-1.08, -0.36, -0.10]
    coefficients: {path: tables/horizontal_tail.csv}
  - name: fin_right
    orientation: vertical
    area_m2: 0.025
    chord_m: 0.13
    span_m: 0.19
    position_m: [-1.08, 0.36, -0.10]
    coefficients: {path: tables/horizontal_tail.csv}
# Control surfaces (estimates, README): flap effectiveness from thin-aerofoil theory, aileron
# rolling moment by strip theory. They trim the wing-borne aircraft; with the lift rotors
# powered they stay at zero.
control_surfaces:
  - {name: elevator, kind: flap, surfaces: [horizontal_tail], effectiveness: 0.661,
     limit_deg: 25.0}
  - {name: aileron, kind: aileron, surfaces: [wing_fuselage], croll_per_rad: -0.469,
     limit_deg: 20.0}
  - {name: rudder, kind: flap, surfaces: [fin_left, fin_right], effectiveness: -0.661,
     limit_deg: 25.0}
interference:
  enabled: true
  tail: {path: tables/interference_tail.csv}
  wing: {path: tables/interference_wing.csv}
  rotors: {path: tables/interference_rotors.csv}
mixer:
  method: table                 # pitch by differential thrust inside each fore/aft pair
  table: {path: tables/mixer.csv}
control_laws:
  design_rule: >-
    Attitude (ACAH) axes: second-order target on the rigid body 1/(I s^2) with omega_n = 5 rad/s,
    zeta = 0.7: K_att = I omega_n^2, K_rate = 2 zeta omega_n I, K_int = K_att omega_n / 10.
    Yaw rate command: crossover 3 rad/s on 1/(Izz s): K_rate = Izz 3, K_int = K_rate 3 / 5.
    Heave rate command: crossover 2 rad/s on 1/(m s): K_rate = m 2, K_int = K_rate 2 / 5.
    Motor lag, delays and rotor damping are left out of the design and show in the assessment.
  sensor_delay_s: 0.005
  computation_delay_s: 0.010
  pitch:
    type: acah
    stick_gain_deg_per_pct: 0.25
    command_filter_time_constant_s: 0.05
    attitude_gain_nm_per_rad: 26.08
    rate_gain_nm_s_per_rad: 7.301
    integral_gain_nm_per_rad_s: 13.04
  roll:
    type: acah
    stick_gain_deg_per_pct: 0.30
    command_filter_time_constant_s: 0.05
    attitude_gain_nm_per_rad: 20.18
    rate_gain_nm_s_per_rad: 5.649
    integral_gain_nm_per_rad_s: 10.09
  yaw:
    type: rate
    stick_gain_deg_s_per_pct: 0.6
    command_filter_time_constant_s: 0.0
    rate_gain_nm_s_per_rad: 5.403
    integral_gain_nm_per_rad: 3.242
  # Gain schedule (estimate, README): factors on the gains. Above 6 m/s the pitch rate gain
  # gives back the tail's aerodynamic pitch damping 1/2 rho V S_t a_t l_t^2 gained since 6 m/s
  # (0.2785 N m s/rad per m/s: 7.301, 6.187, 5.073, 4.516 N m s/rad), so that the total pitch
  # damping stays that of the design
  schedule:
    speeds_m_s: [6.0, 10.0, 14.0, 16.0]
    pitch: {rate_gain_nm_s_per_rad: [1.0, 0.84742, 0.69484, 0.61855]}
  heave:
    type: vertical_rate
    stick_gain_m_s_per_pct: 0.03
    rate_gain_n_s_per_m: 14.2
    integral_gain_n_per_m: 5.68
