origin: synthetic
description: 'Synthetic stand-in for flight test, generated from the reference vehicle''s
  own model with its rotor-wake interference tables (derivation/make_reference_data.py):
  a 20 % pitch stick step at 6 m/s, seeded sensor noise, 50 ms record offset. Not
  flight data.'
