"""Where derivatives come from: aero-solver load histories to derivative tables with
uncertainty.

Load histories (:mod:`~hqcert.aerodata.loads`: DUST ``integral_loads``, CSV, HDF5) and their
run descriptions (:mod:`~hqcert.aerodata.run`) become coefficient histories
(:mod:`~hqcert.aerodata.coefficients`), steady means with autocorrelation-aware uncertainty
and a convergence verdict (:mod:`~hqcert.aerodata.steady`), static derivatives with the linear
range and stall (:mod:`~hqcert.aerodata.static`), dynamic derivatives of forced oscillations
(:mod:`~hqcert.aerodata.oscillation`) by the single-point hysteresis method
(:mod:`~hqcert.aerodata.hysteresis`) and by regression (:mod:`~hqcert.aerodata.regression`),
both on one run set (:mod:`~hqcert.aerodata.dynamic`), with a frequency/amplitude study
(:mod:`~hqcert.aerodata.frequency_study`), and interference offsets with throttle corrections
(:mod:`~hqcert.aerodata.interference`); :mod:`~hqcert.aerodata.tables` writes them in the
model-file format. :mod:`~hqcert.aerodata.synthetic` generates load histories of a known model.
"""

from hqcert.aerodata.coefficients import CoefficientHistory, coefficient_history
from hqcert.aerodata.dynamic import DynamicResult, dynamic_derivatives, separated_derivatives
from hqcert.aerodata.estimates import DerivativeEstimate
from hqcert.aerodata.frequency_study import FrequencyStudy, frequency_study
from hqcert.aerodata.hysteresis import hysteresis_derivatives
from hqcert.aerodata.interference import InterferenceResult, interference_corrections
from hqcert.aerodata.loads import (
    LoadHistory,
    read_csv_loads,
    read_dust_integral_loads,
    read_hdf5_loads,
    read_loads,
    write_csv_loads,
    write_dust_integral_loads,
    write_hdf5_loads,
)
from hqcert.aerodata.oscillation import OscillationData, oscillation_data
from hqcert.aerodata.regression import regression_derivatives
from hqcert.aerodata.run import (
    PitchOscillation,
    PlungeOscillation,
    RunDescription,
    SteadyMotion,
    load_run_set,
)
from hqcert.aerodata.static import StaticDerivatives, static_derivatives
from hqcert.aerodata.steady import SteadyLoads, SteadyStatistic, steady_loads, steady_statistic

__all__ = [
    "CoefficientHistory",
    "DerivativeEstimate",
    "DynamicResult",
    "FrequencyStudy",
    "InterferenceResult",
    "LoadHistory",
    "OscillationData",
    "PitchOscillation",
    "PlungeOscillation",
    "RunDescription",
    "StaticDerivatives",
    "SteadyLoads",
    "SteadyMotion",
    "SteadyStatistic",
    "coefficient_history",
    "dynamic_derivatives",
    "frequency_study",
    "hysteresis_derivatives",
    "interference_corrections",
    "load_run_set",
    "oscillation_data",
    "read_csv_loads",
    "read_dust_integral_loads",
    "read_hdf5_loads",
    "read_loads",
    "regression_derivatives",
    "separated_derivatives",
    "static_derivatives",
    "steady_loads",
    "steady_statistic",
    "write_csv_loads",
    "write_dust_integral_loads",
    "write_hdf5_loads",
]
