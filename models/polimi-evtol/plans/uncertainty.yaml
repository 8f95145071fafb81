# Uncertainty of the reference vehicle's model, for the Monte Carlo of the example plan.
# Spreads are engineering estimates (stated per parameter); the design is drawn from the seed,
# so the same seed gives the same numbers on any executor and batch size.
seed: 20261212
samples: 1000
sampler: sobol
confidence: 0.95
convergence_half_width: 0.025
nonlinear_samples: 32
parameters:
  - path: mass.inertia.ixx_kg_m2
    distribution: triangular
    low: 0.807
    mode: 0.847
    high: 0.968
    note: >-
      the 17-item point-mass breakdown leaves out the components' own inertia, so the moments
      can only be larger: nominal to +20 %, most likely +5 %
  - path: mass.inertia.iyy_kg_m2
    distribution: triangular
    low: 1.043
    mode: 1.095
    high: 1.252
    note: as ixx. Izz is held - for this flat vehicle it cannot move apart from Ixx + Iyy
  - path: lift_rotor_types.lift_propeller.motor.time_constant_s
    distribution: triangular
    low: 0.03
    high: 0.06
    note: motor/ESC lag estimated, not measured; skewed towards slower motors
  - path: control_laws.computation_delay_s
    distribution: uniform
    low: 0.005
    high: 0.02
    note: flight-computer frame and ESC update latency
  - path: surfaces.horizontal_tail.table.cl
    distribution: normal
    std_pct: 10
    note: tail lift from mid-fidelity aerodynamics (scale of the whole table)
  - path: interference.tail.table.delta_moment_nm
    distribution: uniform
    low: 0.7
    high: 1.3
    note: rotor-wake interference on the tail, ±30 % of the computed offsets
correlations:
  - parameters: [mass.inertia.ixx_kg_m2, mass.inertia.iyy_kg_m2]
    rho: 0.6
    note: a common error in the component masses moves both moments together
