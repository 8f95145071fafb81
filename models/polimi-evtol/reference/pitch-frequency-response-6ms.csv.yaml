origin: synthetic
description: 'Synthetic stand-in for flight test, generated from the reference vehicle''s
  own model with its rotor-wake interference tables (derivation/make_reference_data.py):
  the pitch frequency response identified from simulated sweeps at 6 m/s. Not flight
  data.'
