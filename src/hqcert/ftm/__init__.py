"""Flight test manoeuvres: the pilot-input signals (step, pulse, doublet, 3211, sweeps,
multisines). The catalogue of manoeuvres, which names the criteria each one serves, is
:mod:`hqcert.criteria.ftm_catalogue`."""
