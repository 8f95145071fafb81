# stand-in flight test: the model with interference, seeded sensor noise
origin: synthetic
description: 'Synthetic stand-in for flight test, generated from the reference vehicle''s
  own model with its rotor-wake interference tables (derivation/make_reference_data.py):
  trim at 6 m/s with seeded sensor noise. Not flight data.'
snapshots:
- condition: 6 m/s level
  values:
    throttle_R1L: 70.23446977328247
    throttle_R1R: 70.44401105399166
    throttle_R2L: 78.47223322977466
    throttle_R2R: 78.46245907725365
    throttle_R3L: 70.30112100589702
    throttle_R3R: 70.52636876476241
    throttle_R4L: 78.3516456539516
    throttle_R4R: 78.04203404797376
    pitch_attitude: -0.01919850993840724
    bank_attitude: 0.0020177201425845485
    mean_rotor_speed: 74.23829831190504
  units:
    throttle_R1L: '%'
    throttle_R1R: '%'
    throttle_R2L: '%'
    throttle_R2R: '%'
    throttle_R3L: '%'
    throttle_R3R: '%'
    throttle_R4L: '%'
    throttle_R4R: '%'
    pitch_attitude: deg
    bank_attitude: deg
    mean_rotor_speed: '%'
