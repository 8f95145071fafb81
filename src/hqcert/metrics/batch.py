"""Batched analytic metrics of many perturbed copies of one linear model (the Monte Carlo path).

:func:`batch_analytic_metrics` computes, for every sample of a
:class:`~hqcert.model.linear_batch.LinearModelBatch` and without a Python loop over the
samples, the numbers that :func:`hqcert.metrics.analytic.analytic_metrics` computes for one
model:

* per attitude axis, the ADS-33E bandwidths, ω180, phase delay, what limits the bandwidth and
  the PIO flag, as :func:`hqcert.metrics.bandwidth.bandwidth` on
  ``model.siso_response(output, input)`` (exact delays);
* the heave fit of :func:`hqcert.metrics.analytic.heave_from_linear` (Padé-closed step
  response, same bounded least-squares objective);
* for each tracked nominal eigenvalue, the nearest eigenvalue of the sample's Padé-closed
  model (the model :func:`hqcert.metrics.modes.modes` uses), its natural frequency and damping,
  and the largest real part of all its eigenvalues.

Undefined values are NaN (``limited_by`` is ``""``) with a reason code per sample;
:meth:`BatchMetrics.reason` gives the texts. The algorithm is described in
``docs/montecarlo.md`` ("Batched linear metrics").
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from hqcert.axes import ATTITUDE_AXES
from hqcert.errors import InputError
from hqcert.metrics import _batch_reasons as R
from hqcert.metrics._batch_bandwidth import QUANTITIES, AttitudeResponses, batch_bandwidth
from hqcert.metrics._batch_heave import (
    batch_heave_fit,
    expm_heave_step,
    fast_heave_step,
    heave_grid,
)
from hqcert.metrics._batch_modes import closed_loop, loop_modes
from hqcert.metrics._channel_plan import attitude_axes, channel_plan
from hqcert.metrics._channels import Structure
from hqcert.metrics.bandwidth import DEFAULT_BAND_RAD_S, RESPONSE_TYPES, _band
from hqcert.metrics.mode_numbers import mode_numbers
from hqcert.metrics.stability import unstable_poles
from hqcert.metrics.threads import one_blas_thread
from hqcert.model.linear_batch import LinearModelBatch
from hqcert.validation import positive_float

#: Samples per internal chunk (one channel model, crossings refined together).
CHUNK = 256
#: Samples per evaluation on the frequency grid (about 0.6 MB a sample: stays in cache).
GRID_CHUNK = 16

HEAVE_QUANTITIES = ("k_m_s_per_unit", "t_hdot_eq_s", "tau_hdot_eq_s", "r_squared")
MODE_QUANTITIES = ("real_1_s", "imag_rad_s", "omega_n_rad_s", "zeta")
REASONS = R.REASONS


@dataclass(frozen=True, eq=False)
class BatchMetrics:
    """Metrics of every sample of a batch: one array per quantity, units in the names.

    Attributes
    ----------
    values : dict of str to numpy.ndarray
        Shape ``(n_samples,)`` each. Keys, for each computed axis ``<axis>`` of ``pitch``,
        ``roll``, ``yaw``: ``<axis>.omega_bw_rad_s``, ``<axis>.omega_bw_phase_rad_s``,
        ``<axis>.omega_bw_gain_rad_s``, ``<axis>.omega_180_rad_s``, ``<axis>.tau_p_s`` (float,
        NaN when undefined), ``<axis>.limited_by`` (``"phase"``, ``"gain"`` or ``""``),
        ``<axis>.pio_susceptible`` (bool); ``heave.k_m_s_per_unit``, ``heave.t_hdot_eq_s``,
        ``heave.tau_hdot_eq_s``, ``heave.r_squared``; for each tracked mode ``i``:
        ``mode.<i>.real_1_s``, ``mode.<i>.imag_rad_s``, ``mode.<i>.omega_n_rad_s``,
        ``mode.<i>.zeta``; ``max_real_part_1_s`` and ``unstable`` (bool).
    reason_codes : dict of str to numpy.ndarray
        Same keys, ``uint8`` codes into ``reason_texts`` (0: defined, nothing to add).
    n_samples : int
    reason_texts : tuple of str
        Text of each reason code.
    tracked_modes : tuple of complex
        The nominal eigenvalues [1/s] that ``mode.<i>`` tracks.
    diagnostics : dict of str to numpy.ndarray
        ``heave_fast`` (bool): samples whose heave step response comes from the closed-loop
        poles and residues rather than the matrix-exponential fallback.
    """

    values: dict[str, np.ndarray]
    reason_codes: dict[str, np.ndarray]
    n_samples: int
    reason_texts: tuple[str, ...] = REASONS
    tracked_modes: tuple[complex, ...] = ()
    diagnostics: dict[str, np.ndarray] = field(default_factory=dict)

    def __post_init__(self) -> None:
        for name in ("values", "reason_codes", "diagnostics"):
            mapping = {}
            for key, array in getattr(self, name).items():
                array = np.array(array, copy=True)
                if array.shape != (self.n_samples,):
                    raise InputError(
                        f"has shape {array.shape}, expected ({self.n_samples},)",
                        field=f"{name}.{key}",
                    )
                array.setflags(write=False)
                mapping[key] = array
            object.__setattr__(self, name, mapping)
        if set(self.reason_codes) != set(self.values):
            raise InputError("reason_codes must have the keys of values", field="reason_codes")

    def reason(self, name: str) -> np.ndarray:
        """Why ``values[name]`` is undefined, per sample (``""`` where there is nothing to add).

        Raises
        ------
        KeyError
            Unknown quantity name (the message lists the names).
        """
        if name not in self.reason_codes:
            raise KeyError(f"unknown quantity {name!r}; available: {', '.join(self.values)}")
        texts = np.array(self.reason_texts, dtype=object)
        return texts[self.reason_codes[name]]

    @classmethod
    def concat(cls, parts: Sequence[BatchMetrics]) -> BatchMetrics:
        """The metrics of several batches, in order (same quantities and tracked modes)."""
        parts = list(parts)
        if not parts:
            raise InputError("need at least one BatchMetrics", field="parts")
        keys = list(parts[0].values)
        for i, part in enumerate(parts):
            if list(part.values) != keys or part.tracked_modes != parts[0].tracked_modes:
                raise InputError(
                    "parts must have the same quantities and tracked modes", field=f"parts[{i}]"
                )
        diagnostics = [k for k in parts[0].diagnostics if all(k in p.diagnostics for p in parts)]
        return cls(
            values={k: np.concatenate([p.values[k] for p in parts]) for k in keys},
            reason_codes={k: np.concatenate([p.reason_codes[k] for p in parts]) for k in keys},
            n_samples=sum(p.n_samples for p in parts),
            reason_texts=parts[0].reason_texts,
            tracked_modes=parts[0].tracked_modes,
            diagnostics={k: np.concatenate([p.diagnostics[k] for p in parts]) for k in diagnostics},
        )

    def to_frame(self, *, reasons: bool = False):
        """A pandas DataFrame with one row per sample and one column per quantity.

        Parameters
        ----------
        reasons : bool
            Also add a ``<quantity>.reason`` text column for every quantity with a reason.
        """
        import pandas as pd

        columns = dict(self.values)
        if reasons:
            for key in self.values:
                if np.any(self.reason_codes[key]):
                    columns[f"{key}.reason"] = self.reason(key)
        frame = pd.DataFrame(columns)
        frame.index.name = "sample"
        return frame


@one_blas_thread
def batch_analytic_metrics(
    batch: LinearModelBatch,
    response_types: Mapping[str, str],
    *,
    band_rad_s: tuple[float, float] = DEFAULT_BAND_RAD_S,
    n_grid: int = 256,
    pade_order: int = 3,
    tracked_modes: Sequence[complex] | None = None,
    heave_fit_window_s: float = 5.0,
    heave_dt_s: float = 0.02,
    axis_bands: Mapping[str, tuple[float, float]] | None = None,
) -> BatchMetrics:
    """Bandwidths, phase delays, heave fit and tracked modes of every sample of a batch.

    Parameters
    ----------
    batch : LinearModelBatch
        Closed-loop models with outputs ``theta``, ``phi``, ``psi`` (and ``h_dot``) and the
        pilot inputs ``d_lon``, ``d_lat``, ``d_ped`` (and ``d_col``).
    response_types : mapping of str to {"rate", "acah"}
        Response type per attitude axis to compute (keys among ``pitch``, ``roll``, ``yaw``).
    band_rad_s : (float, float)
        Bandwidth search band [rad/s].
    n_grid : int
        Log-spaced frequency points over the band.
    pade_order : int
        Padé order of the delays in the modes and the heave step response (1..10).
    tracked_modes : sequence of complex, optional
        Nominal eigenvalues [1/s] to follow (e.g. the modes of
        :func:`hqcert.criteria.modes.axis_mode`); sample ``i``'s match is its nearest
        eigenvalue.
    heave_fit_window_s : float
        Heave fit window after the step [s].
    heave_dt_s : float
        Sample time of the heave step response [s].
    axis_bands : mapping of str to (float, float), optional
        Search band [rad/s] of the axes named, instead of ``band_rad_s``. Each band is
        searched over every attitude channel, as a call with that ``band_rad_s`` does, so an
        axis's numbers are those of that call bit for bit; the modes and the heave fit are
        computed once.

    Returns
    -------
    BatchMetrics
        The heave values are undefined (reason given) when the model has no ``h_dot`` output
        or no ``d_col`` input.

    Raises
    ------
    InputError
        Not a batch, an unknown axis or response type, a bad band, grid, order, window or
        sample time, or a missing attitude channel.
    """
    if not isinstance(batch, LinearModelBatch):
        raise InputError(
            f"batch must be a LinearModelBatch, got {type(batch).__name__}", field="batch"
        )
    unknown = sorted(set(response_types) - set(ATTITUDE_AXES))
    if unknown:
        raise InputError(
            f"unknown axes {unknown}; available: {', '.join(ATTITUDE_AXES)}",
            field="response_types",
        )
    for axis, kind in response_types.items():
        if kind not in RESPONSE_TYPES:
            raise InputError(
                f"response type must be one of {RESPONSE_TYPES}, got {kind!r}",
                field=f"response_types.{axis}",
            )
    band = _band(band_rad_s)
    bands = {axis: band for axis in response_types}
    for axis, axis_band in (axis_bands or {}).items():
        if axis not in ATTITUDE_AXES:
            raise InputError(
                f"unknown axis {axis!r}; available: {', '.join(ATTITUDE_AXES)}",
                field="axis_bands",
            )
        if axis in bands:
            bands[axis] = _band(axis_band)
    if isinstance(n_grid, bool) or not isinstance(n_grid, int | np.integer) or n_grid < 2:
        raise InputError(f"n_grid must be an integer >= 2, got {n_grid!r}", field="n_grid")
    if isinstance(pade_order, bool) or not isinstance(pade_order, int | np.integer):
        raise InputError(f"pade_order must be an integer, got {pade_order!r}", field="pade_order")
    if not 1 <= pade_order <= 10:
        raise InputError(f"pade_order must be 1..10, got {pade_order}", field="pade_order")
    window = positive_float(heave_fit_window_s, "heave_fit_window_s")
    dt = positive_float(heave_dt_s, "heave_dt_s")
    tracked = tuple(complex(value) for value in (tracked_modes or ()))
    if not all(np.isfinite(value) for value in tracked):
        raise InputError("tracked modes must be finite", field="tracked_modes")

    nominal = batch.nominal
    structure = Structure.of(batch)
    n_s = batch.n_samples
    for axis in response_types:  # a missing channel of an asked axis: the model's error
        nominal.output_index(ATTITUDE_AXES[axis][0])
        nominal.input_index(ATTITUDE_AXES[axis][1])
    axes = attitude_axes(nominal, response_types)
    plan = _Plan(batch, structure, axes, int(pade_order), tracked, window, dt, wanted=bands)
    for lo in range(0, n_s, CHUNK):
        plan.run(slice(lo, min(n_s, lo + CHUNK)), int(n_grid))
    values, codes, diagnostics = plan.results()
    return BatchMetrics(
        values=values,
        reason_codes=codes,
        n_samples=n_s,
        tracked_modes=tracked,
        diagnostics=diagnostics,
    )


@one_blas_thread
def batch_responses(batch: LinearModelBatch, omega_rad_s) -> dict[str, np.ndarray]:
    """Exact-delay frequency responses of every attitude axis of every sample of a batch.

    The channel model :func:`batch_analytic_metrics` builds (every attitude axis the model has)
    evaluated at ``omega_rad_s``: the responses whose phase and gain the bandwidths are found on.

    Parameters
    ----------
    batch : LinearModelBatch
    omega_rad_s : array_like of float, shape (q,)
        Frequencies [rad/s].

    Returns
    -------
    dict of str to numpy.ndarray
        Per attitude axis of the model, the responses ``H(jω)``, shape ``(n_samples, q)``.
    """
    omega = np.asarray(omega_rad_s, dtype=float)
    axes = attitude_axes(batch.nominal, {})
    responses = AttitudeResponses.of_batch(batch, [(row, col) for _, row, col, _ in axes])
    values = responses.on_grid(omega, GRID_CHUNK)
    return {axis: values[a] for a, (axis, *_) in enumerate(axes)}


@dataclass(frozen=True, eq=False)
class ModelEvidence:
    """The batch engine's modes and heave fit of one linear model (a batch of one).

    Attributes
    ----------
    eigenvalues : numpy.ndarray of complex
        Every eigenvalue [1/s] of the Padé-closed model, in no order.
    heave : dict of str to float or None
        ``HEAVE_QUANTITIES`` of the heave fit (NaN when undefined); None without a heave
        channel.
    heave_code : int
        Reason code of the heave fit (0: defined).
    heave_grid : dict or None
        The fit's time grid (:func:`hqcert.metrics._batch_heave.heave_grid`).
    """

    eigenvalues: np.ndarray
    heave: dict | None
    heave_code: int
    heave_grid: dict | None


@one_blas_thread
def model_evidence(
    model,
    *,
    pade_order: int = 3,
    heave_fit_window_s: float = 5.0,
    heave_dt_s: float = 0.02,
) -> ModelEvidence:
    """Modes and heave fit of one linear model, computed as the Monte Carlo computes a sample.

    The model is a batch of one whose channel model serves every attitude axis the model has
    (as :func:`batch_analytic_metrics` builds it), so the numbers equal those of a batch sample
    with the same matrices exactly.

    Parameters
    ----------
    model : LinearModel
    pade_order : int
        Padé order of the internal delays (1..10).
    heave_fit_window_s, heave_dt_s : float
        As for :func:`batch_analytic_metrics` [s].
    """
    batch = LinearModelBatch.from_model(model, 1)
    structure = Structure.of(batch)
    axes = attitude_axes(model, {})
    window = positive_float(heave_fit_window_s, "heave_fit_window_s")
    dt = positive_float(heave_dt_s, "heave_dt_s")
    plan = _Plan(batch, structure, axes, int(pade_order), (), window, dt, wanted={})
    plan.run(slice(0, 1), None)
    if not plan.has_heave:
        return ModelEvidence(plan.spectra[0][0], None, R.HEAVE_NO_CHANNEL, None)
    fit, code = batch_heave_fit(plan.y, plan.grid, window)
    heave = {q: float(fit[q][0]) for q in HEAVE_QUANTITIES}
    return ModelEvidence(plan.spectra[0][0], heave, int(code[0]), plan.grid)


def closed_loop_poles(model, pade_order: int = 3) -> np.ndarray:
    """Eigenvalues [1/s] of a linear model with its delays Padé-closed at ``pade_order``.

    Parameters
    ----------
    model : hqcert.model.linear.LinearModel
    pade_order : int
        Padé order of every delay (1..10), the assessment's ``settings.pade_order``.

    Returns
    -------
    numpy.ndarray of complex
        The eigenvalues the Monte Carlo's engine computes for the model (a batch of one,
        :func:`model_evidence`), in no order: one stability decision on every path, judged by
        :func:`hqcert.metrics.stability.unstable_poles`.
    """
    model.rational(pade_order)  # validates the order
    return model_evidence(model, pade_order=pade_order).eigenvalues


# ----------------------------------------------------------------------------- stages
class _Plan:
    """What every chunk of a batch computes, and the per-sample results as they come."""

    def __init__(self, batch, structure, axes, order, tracked, window, dt, wanted):
        nominal = batch.nominal
        self.wanted = wanted  # band of each asked axis
        self.spectra: list[np.ndarray] = []
        self.batch, self.structure, self.axes, self.order = batch, structure, axes, order
        self.tracked = tracked
        self.tracked_arr = np.array(tracked, dtype=complex)
        self.window, self.dt = window, dt
        n_s = batch.n_samples
        self.kinds = [kind for *_, kind in axes]
        self.channels = channel_plan(nominal, structure, [(row, col) for _, row, col, _ in axes])
        self.pairs = self.channels.pairs
        self.has_heave = self.channels.heave_pair is not None
        self.heave_pair = self.channels.heave_pair
        self.heave_states = self.channels.heave_states
        self.heave_in_loop = self.channels.heave_in_loop
        self.model_states = self.channels.states
        self.grid = heave_grid(window, dt) if self.has_heave else None
        self.n_fit = self.grid["stop"] - self.grid["n_pad"] if self.has_heave else 0
        self.bandwidth = [{} for _ in axes]
        self.bandwidth_codes = [{} for _ in axes]
        self.spectrum_max = np.full(n_s, np.nan)
        self.nearest = np.full((n_s, len(tracked)), np.nan, dtype=complex)
        self.heave_fast = np.zeros(n_s, dtype=bool)
        self.y = np.full((n_s, self.n_fit), np.nan) if self.has_heave else None
        tau = batch.internal_delay_s
        self.signature = tau > 0.0 if structure.k else np.zeros((n_s, 0), bool)

    def run(self, part: slice, n_grid) -> None:
        """Compute the samples ``part`` (a slice of the batch)."""
        b = self.batch
        A, B, C, D = b.A[part], b.B[part], b.C[part], b.D[part]
        model = self.channels.model(A, B, C, D, self.structure)
        if self.axes and self.wanted:
            responses = AttitudeResponses(
                A,
                B,
                C,
                D,
                b.input_delay_s[part],
                b.internal_delay_s[part],
                self.structure,
                self.pairs,
                model=model,
            )
            for band in dict.fromkeys(self.wanted.values()):
                result, code, _ = batch_bandwidth(responses, self.kinds, band, n_grid, GRID_CHUNK)
                for a, (axis, *_) in enumerate(self.axes):
                    if self.wanted.get(axis) != band:
                        continue
                    for quantity in QUANTITIES:
                        self.bandwidth[a].setdefault(quantity, []).append(result[a][quantity])
                        self.bandwidth_codes[a].setdefault(quantity, []).append(code[a][quantity])
        index = np.arange(part.start, part.stop)
        signature = self.signature[part]
        patterns, which = np.unique(signature, axis=0, return_inverse=True)
        which = np.asarray(which).reshape(-1)
        for g in range(len(patterns)):
            local = np.flatnonzero(which == g)
            sub = None if model is None else (model if local.size == index.size else None)
            if model is not None and sub is None:
                sub = model.take(local)
            self._modes_and_heave(A[local], B[local], C[local], D[local], index[local], sub)

    def _modes_and_heave(self, A, B, C, D, idx, model) -> None:
        b, structure, order = self.batch, self.structure, self.order
        tau = b.internal_delay_s[idx]
        heave_model = model if self.heave_in_loop else None
        lm = loop_modes(
            A,
            B,
            C,
            D,
            tau,
            structure,
            order,
            self.heave_pair if self.heave_in_loop else None,
            model=heave_model,
            model_states=self.model_states if heave_model is not None else None,
        )
        spectrum = lm.spectrum
        self.spectra.append(spectrum)
        if spectrum.shape[1]:
            self.spectrum_max[idx] = spectrum.real.max(axis=1)
            if self.tracked:
                distance = np.abs(spectrum[:, None, :] - self.tracked_arr[None, :, None])
                self.nearest[idx] = np.take_along_axis(
                    spectrum, np.argmin(distance, axis=2), axis=1
                )
        if not self.has_heave:
            return
        heave_pair = self.heave_pair
        tau_in = b.input_delay_s[idx, heave_pair[1]]
        done = np.zeros(idx.size, dtype=bool)
        if self.heave_in_loop and lm.modal.any():
            fast = np.flatnonzero(lm.modal)
            y_fast, ok = fast_heave_step(
                lm, structure, heave_pair, fast, tau, tau_in, order, self.dt, self.n_fit
            )
            self.y[idx[fast[ok]]] = y_fast[ok]
            done[fast[ok]] = True
        if not done.all():
            rest = np.flatnonzero(~done)
            a_cl, b_cl, c_cl, d_cl = closed_loop(
                A[rest],
                B[rest],
                C[rest],
                D[rest],
                tau[rest],
                structure,
                self.heave_states,
                order,
                [heave_pair[0]],
                [heave_pair[1]],
            )
            self.y[idx[rest]] = expm_heave_step(
                a_cl,
                b_cl[:, :, 0],
                c_cl[:, 0, :],
                d_cl[:, 0, 0],
                tau_in[rest],
                order,
                self.dt,
                self.n_fit,
            )
        self.heave_fast[idx] = done

    def results(self):
        """``values``, ``reason_codes`` and ``diagnostics`` of every sample."""
        n_s = self.batch.n_samples
        values: dict[str, np.ndarray] = {}
        codes: dict[str, np.ndarray] = {}
        for a, (axis, *_) in enumerate(self.axes):
            if axis not in self.wanted:
                continue
            for quantity in QUANTITIES:
                key = f"{axis}.{quantity}"
                values[key] = np.concatenate(self.bandwidth[a][quantity])
                codes[key] = np.concatenate(self.bandwidth_codes[a][quantity])
        if self.has_heave:
            fit, fit_code = batch_heave_fit(self.y, self.grid, self.window)
        else:
            fit = {q: np.full(n_s, np.nan) for q in HEAVE_QUANTITIES}
            fit_code = np.full(n_s, R.HEAVE_NO_CHANNEL, dtype=np.uint8)
        for quantity in HEAVE_QUANTITIES:
            values[f"heave.{quantity}"] = fit[quantity]
            codes[f"heave.{quantity}"] = fit_code.copy()
        for i in range(len(self.tracked)):
            real, imag, omega_n, zeta = mode_numbers(self.nearest[:, i])
            for quantity, value in zip(MODE_QUANTITIES, (real, imag, omega_n, zeta), strict=True):
                values[f"mode.{i}.{quantity}"] = value
                codes[f"mode.{i}.{quantity}"] = np.zeros(n_s, dtype=np.uint8)
            codes[f"mode.{i}.zeta"][omega_n == 0.0] = R.MODE_ZERO
        unstable = unstable_poles(self.spectrum_max)
        for key in values:  # every metric of an unstable sample: not meaningful
            codes[key][unstable & (codes[key] == R.DEFINED)] = R.CLOSED_LOOP_UNSTABLE
        values["max_real_part_1_s"] = self.spectrum_max
        codes["max_real_part_1_s"] = np.zeros(n_s, dtype=np.uint8)
        values["unstable"] = unstable
        codes["unstable"] = np.zeros(n_s, dtype=np.uint8)
        return values, codes, {"heave_fast": self.heave_fast}
