"""International Standard Atmosphere (troposphere) density."""

from __future__ import annotations

import numpy as np

SEA_LEVEL_DENSITY_KG_M3 = 1.225
SEA_LEVEL_TEMPERATURE_K = 288.15
LAPSE_RATE_K_M = 0.0065
GRAVITY_M_S2 = 9.80665
GAS_CONSTANT_J_KG_K = 287.05287


def density_kg_m3(altitude_m: float | np.ndarray) -> float | np.ndarray:
    """ISA air density in the troposphere (0–11 km, used from -1 km) [kg/m^3].

    Parameters
    ----------
    altitude_m : float or array_like
        Geopotential altitude [m].
    """
    ratio = 1.0 - LAPSE_RATE_K_M * np.asarray(altitude_m, dtype=float) / SEA_LEVEL_TEMPERATURE_K
    exponent = GRAVITY_M_S2 / (GAS_CONSTANT_J_KG_K * LAPSE_RATE_K_M) - 1.0
    return SEA_LEVEL_DENSITY_KG_M3 * ratio**exponent
