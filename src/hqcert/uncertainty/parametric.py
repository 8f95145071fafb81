"""A linear model as a function of the uncertain parameters, evaluated for a batch of samples.

For an aircraft, each model parameter gets its *response curve*: the exact change of the
closed-loop matrices when that parameter alone moves to each of seven nodes spanning its
distribution (the 0.1 %, 2.3 %, 15.9 %, 50 %, 84.1 %, 97.7 % and 99.9 % quantiles and the
nominal), each a re-linearised model (re-trimmed unless the parameter cannot move the trim:
an inertia or a motor time constant); between nodes the change is a cubic spline
of the parameter, entry by entry. A sample's model is the nominal plus the sum of its
parameters' changes: exact at the nodes, nonlinear in each parameter (an inertia or a motor lag
enters as 1/p), additive across parameters. Two errors are measured and reported: the spline's
error at two points between nodes (``curve_error``, per parameter) and the additivity error at a
few joint samples against their exact re-trimmed models (``interaction_error``). Delays are
applied exactly per sample. For a linear-model file, matrix entries and delays are the
parameters themselves, so the batch is exact.
"""

from __future__ import annotations

import dataclasses
import hashlib
from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicSpline

from hqcert.dynamics.linearize import linearize_closed_loop
from hqcert.dynamics.trim import TrimCondition, TrimResult, trim
from hqcert.errors import AnalysisError, InputError
from hqcert.metrics.threads import one_blas_thread
from hqcert.model.linear import LinearModel
from hqcert.model.linear_batch import LinearModelBatch
from hqcert.model.load import Aircraft
from hqcert.uncertainty.nonlinear import nonlinear_path
from hqcert.uncertainty.parameters import (
    Parameter,
    delay_indices,
    expand,
    linear_parameter,
    perturbed,
)

MATRICES = ("A", "B", "C", "D")
CURVE_QUANTILES = (0.001, 0.0228, 0.1587, 0.5, 0.8413, 0.9772, 0.999)
CHECK_QUANTILES = (0.07, 0.93)
NO_EFFECT_RTOL = 1e-9


@dataclass(frozen=True)
class ParametricModel:
    """Nominal closed-loop model, per-parameter response curves or gradients, delay targets.

    Attributes
    ----------
    nominal : LinearModel
    parameters : tuple of Parameter
    gradients : dict of str to numpy.ndarray
        Per matrix name, shape ``(d, *matrix.shape)``: the exact change per unit of a
        linear-model entry parameter (zero for the others).
    delay_targets : tuple
        Per parameter ``None`` or ``(kind, indices)``: ``kind`` "input" or "internal".
    curves : tuple
        Per parameter ``None`` or ``(nodes, changes)``: the node values (K,) and, per matrix
        name, the exact change of the matrix at each node, shape ``(K, *matrix.shape)``.
    curve_error : tuple of float or None
        Per parameter with a curve, the largest relative error of the spline between nodes
        (None for exact parameters).
    interaction_error : float or None
        Largest relative error of the additive model at joint samples (None when not checked).
    """

    nominal: LinearModel
    parameters: tuple[Parameter, ...]
    gradients: dict[str, np.ndarray]
    delay_targets: tuple
    curves: tuple = ()
    curve_error: tuple[float | None, ...] = ()
    interaction_error: float | None = None

    @property
    def ids(self) -> tuple[str, ...]:
        return tuple(p.id for p in self.parameters)

    @property
    def nominal_values(self) -> np.ndarray:
        return np.array([p.nominal for p in self.parameters])

    def digest(self) -> str:
        """SHA-256 of everything that determines the batch models (for resumable runs)."""
        h = hashlib.sha256()
        for name in MATRICES:
            h.update(np.ascontiguousarray(getattr(self.nominal, name)).tobytes())
            h.update(np.ascontiguousarray(self.gradients[name]).tobytes())
        h.update(repr([(s.name, s.delay_s) for s in self.nominal.inputs]).encode())
        h.update(repr(self.nominal.internal_delays).encode())
        for curve in self.curves:
            if curve is not None:
                h.update(np.ascontiguousarray(curve[0]).tobytes())
                for name in MATRICES:
                    h.update(np.ascontiguousarray(curve[1][name]).tobytes())
        h.update(repr(self.parameters).encode())
        return h.hexdigest()

    def changes(self, values: np.ndarray) -> dict[str, np.ndarray]:
        """The change of each matrix from the nominal for a batch of values, (n_s, *shape)."""
        values = np.asarray(values, dtype=float)
        deviation = values - self.nominal_values
        out = {
            name: np.ascontiguousarray(np.einsum("sd,dij->sij", deviation, self.gradients[name]))
            for name in MATRICES
        }
        for j, curve in enumerate(self.curves):
            if curve is None:
                continue
            nodes, node_changes = curve
            for name in MATRICES:
                flat = node_changes[name].reshape(len(nodes), -1)
                moved = np.flatnonzero(flat.any(axis=0))  # the other entries never change
                if moved.size:
                    spline = CubicSpline(nodes, flat[:, moved], axis=0)
                    out[name].reshape(values.shape[0], -1)[:, moved] += spline(values[:, j])
        return out

    def batch(self, values: np.ndarray) -> LinearModelBatch:
        """The models of a batch of parameter values, shape ``(n_s, d)``."""
        values = np.asarray(values, dtype=float)
        if values.ndim != 2 or values.shape[1] != len(self.parameters):
            raise InputError(
                f"parameter values must have shape (n_samples, {len(self.parameters)}), "
                f"got {values.shape}"
            )
        changes = self.changes(values)
        matrices = {name: getattr(self.nominal, name)[None] + changes[name] for name in MATRICES}
        n_s = values.shape[0]
        input_delay = np.tile([s.delay_s for s in self.nominal.inputs], (n_s, 1))
        internal_delay = np.tile([d.delay_s for d in self.nominal.internal_delays], (n_s, 1))
        for j, target in enumerate(self.delay_targets):
            if target is None:
                continue
            kind, index = target
            if np.any(values[:, j] < 0):
                raise InputError(f"{self.parameters[j].id}: a sampled delay is negative")
            (input_delay if kind == "input" else internal_delay)[:, index] = values[:, j, None]
        return LinearModelBatch(
            self.nominal,
            matrices["A"],
            matrices["B"],
            matrices["C"],
            matrices["D"],
            input_delay,
            internal_delay,
        )


def from_linear(model: LinearModel, paths: tuple[str, ...]) -> ParametricModel:
    """Parameters that are entries and delays of a linear model (exact)."""
    parameters, targets = [], []
    gradients = {name: np.zeros((len(paths), *getattr(model, name).shape)) for name in MATRICES}
    for j, path in enumerate(paths):
        parameter, target = linear_parameter(model, path)
        parameters.append(parameter)
        if target[0] == "matrix":
            _, name, row, col = target
            gradients[name][j, row, col] = 1.0
            targets.append(None)
        else:
            targets.append(target)
    return ParametricModel(model, tuple(parameters), gradients, tuple(targets))


def resolve(aircraft: Aircraft, paths: tuple[str, ...]) -> tuple[list[Parameter], list[str]]:
    """Expanded parameters of an aircraft and the path each came from."""
    parameters, origins = [], []
    for path in paths:
        for parameter in expand(aircraft, path):
            parameters.append(parameter)
            origins.append(path)
    ids = [p.id for p in parameters]
    repeated = sorted({i for i in ids if ids.count(i) > 1})
    if repeated:
        raise InputError(f"parameters given twice (directly and through [*]): {repeated}")
    return parameters, origins


@one_blas_thread
def from_aircraft(
    aircraft: Aircraft,
    condition: TrimCondition,
    parameters: list[Parameter],
    distributions,
    *,
    joint_values: np.ndarray | None = None,
) -> ParametricModel:
    """Response curves of the closed loop at ``condition`` for each parameter.

    Parameters
    ----------
    aircraft : Aircraft
    condition : TrimCondition
    parameters : list of Parameter
        From :func:`resolve`.
    distributions : sequence of scipy.stats frozen distributions
        Each parameter's distribution: its quantiles place the curve's nodes.
    joint_values : (m, d) array, optional
        Joint samples at which the additive model is checked against exact models.

    Raises
    ------
    AnalysisError
        When a perturbed aircraft cannot be trimmed (the message names the parameter).
    """
    nominal_trim = trim(aircraft, condition)
    nominal = linearize_closed_loop(aircraft, nominal_trim)
    d = len(parameters)
    gradients = {name: np.zeros((d, *getattr(nominal, name).shape)) for name in MATRICES}
    targets, curves, errors = [], [], []
    for j, parameter in enumerate(parameters):
        if parameter.kind == "delay":
            targets.append(delay_indices(nominal, parameter.id))
            curves.append(None)
            errors.append(None)
            continue
        targets.append(None)
        curve = _curve(aircraft, condition, nominal_trim, parameter, distributions[j], nominal)
        curves.append(curve)
        errors.append(
            _curve_error(
                aircraft, condition, nominal_trim, parameter, distributions[j], nominal, curve
            )
        )
    model = ParametricModel(
        nominal, tuple(parameters), gradients, tuple(targets), tuple(curves), tuple(errors)
    )
    if joint_values is None or not any(c is not None for c in curves):
        return model
    worst = 0.0
    for row in np.atleast_2d(joint_values):
        changes = {p.id: v for p, v in zip(parameters, row, strict=True) if p.kind != "delay"}
        exact = _exact(aircraft, condition, nominal_trim, changes, nominal)
        predicted = model.changes(row[None])
        worst = max(worst, _relative(exact, {n: v[0] for n, v in predicted.items()}, nominal))
    return dataclasses.replace(model, interaction_error=worst)


def _nodes(parameter: Parameter, distribution) -> np.ndarray:
    nodes = np.append(distribution.ppf(CURVE_QUANTILES), parameter.nominal)
    nodes = np.unique(nodes[np.isfinite(nodes)])
    keep = np.concatenate([[True], np.diff(nodes) > 1e-9 * max(1.0, np.abs(nodes).max())])
    return nodes[keep]


def _curve(aircraft, condition, nominal_trim, parameter, distribution, nominal):
    nodes = _nodes(parameter, distribution)
    changes = {name: [] for name in MATRICES}
    for value in nodes:
        # the node at the nominal value is the nominal model: no re-trim
        moved = {} if value == parameter.nominal else {parameter.id: value}
        exact = _exact(aircraft, condition, nominal_trim, moved, nominal)
        for name in MATRICES:
            changes[name].append(exact[name])
    return nodes, {name: np.array(v) for name, v in changes.items()}


def _curve_error(
    aircraft, condition, nominal_trim, parameter, distribution, nominal, curve
) -> float:
    """Largest relative error of the spline at two points between nodes."""
    nodes, node_changes = curve
    worst = 0.0
    for value in distribution.ppf(CHECK_QUANTILES):
        exact = _exact(aircraft, condition, nominal_trim, {parameter.id: value}, nominal)
        predicted = {}
        for name in MATRICES:
            shape = node_changes[name].shape[1:]
            spline = CubicSpline(nodes, node_changes[name].reshape(len(nodes), -1), axis=0)
            predicted[name] = spline(value).reshape(shape)
        worst = max(worst, _relative(exact, predicted, nominal))
    return worst


def _exact(
    aircraft, condition, nominal_trim: TrimResult, changes: dict[str, float], nominal
) -> dict[str, np.ndarray]:
    """The exact change of the matrices for a set of parameter values: re-trimmed, unless
    every changed parameter leaves the trim where it is (an inertia or a motor time constant,
    :func:`~hqcert.uncertainty.nonlinear.nonlinear_path`: they enter no force or moment of a
    steady state), then linearised at the nominal trim ``nominal_trim`` (of ``condition``)."""
    if not changes:
        return {name: np.zeros_like(np.asarray(getattr(nominal, name))) for name in MATRICES}
    changed = perturbed(aircraft, changes)
    text = ", ".join(f"{k} = {v:.6g}" for k, v in changes.items())
    try:
        if all(nonlinear_path(path) for path in changes):
            at = nominal_trim
        else:
            at = trim(changed, condition)
        model = linearize_closed_loop(changed, at)
    except AnalysisError as exc:
        raise AnalysisError(f"{text}: {exc}") from None
    if [s.name for s in model.states] != [s.name for s in nominal.states]:
        raise AnalysisError(f"{text} changes the model's states")
    return {
        name: np.asarray(getattr(model, name)) - np.asarray(getattr(nominal, name))
        for name in MATRICES
    }


def _relative(exact: dict, predicted: dict, nominal) -> float:
    """||exact − predicted|| / ||exact change||, 0 for a change below the no-effect floor."""
    change = np.concatenate([exact[n].ravel() for n in MATRICES])
    error = np.concatenate([(exact[n] - predicted[n]).ravel() for n in MATRICES])
    base = np.concatenate([np.asarray(getattr(nominal, n)).ravel() for n in MATRICES])
    scale = np.linalg.norm(change)
    if scale <= NO_EFFECT_RTOL * np.linalg.norm(base):
        return 0.0
    return float(np.linalg.norm(error) / scale)
