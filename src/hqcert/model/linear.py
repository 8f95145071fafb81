"""Linear models with exact time delays.

A :class:`LinearModel` is a rational state-space system ``P`` plus two kinds of pure delay:

* **input delays** ``delay_s`` on each external input (``u_d(t) = u(t - tau)``), and
* **internal delays** closing delay channels of ``P`` (sensor and computation delays inside
  feedback loops), in the linear-fractional form

  .. code-block:: text

      [y]   [P11 P12] [u_d]
      [z] = [P21 P22] [w  ]      w_k(t) = z_k(t - tau_k)

  where the last ``n_internal`` inputs of ``P`` are the delay outputs ``w`` and the last
  ``n_internal`` outputs of ``P`` are the delay inputs ``z``.

The frequency response is evaluated exactly (``e^(-j omega tau)``, no Padé approximant);
:meth:`LinearModel.rational` returns a Padé-closed ``control.StateSpace`` where a rational model is
needed (eigenvalues, time simulation).
"""

from __future__ import annotations

import functools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import control
import numpy as np

from hqcert.axes import AXES, RESPONSE_TYPES
from hqcert.errors import InputError
from hqcert.model.pade import pade_realization
from hqcert.validation import PADE_ORDER_RANGE, count

MODAL_CONDITION_LIMIT = 1e8
#: Attributes a model computes on demand and keeps (dropped when pickled).
_CACHES = ("_rational_cache", "modal_form")


@dataclass(frozen=True)
class Signal:
    """A named signal of a linear model.

    Parameters
    ----------
    name : str
        Signal name, unique within its kind (state, input or output).
    unit : str
        Physical unit, e.g. ``"rad/s"`` or ``"%"``.
    delay_s : float
        Pure time delay of an input [s]; always 0 for states and outputs.
    """

    name: str
    unit: str = "-"
    delay_s: float = 0.0


@dataclass(frozen=True)
class InternalDelay:
    """A delay closing channel ``k`` of the plant: ``w_k(t) = z_k(t - delay_s)``.

    Parameters
    ----------
    name : str
        What the delay represents, e.g. ``"sensor:theta"``.
    delay_s : float
        Delay [s], ≥ 0.
    """

    name: str
    delay_s: float


@dataclass(frozen=True)
class LinearModel:
    """A linear time-invariant model with exact input and internal delays.

    Parameters
    ----------
    name : str
        Model name.
    A, B, C, D : numpy.ndarray
        Plant matrices including the delay channels: ``B`` has ``n_inputs + n_internal`` columns,
        ``C`` and ``D`` have ``n_outputs + n_internal`` rows.
    states, inputs, outputs : tuple of Signal
        Names and units of the states, the external inputs (with their delays) and the external
        outputs.
    internal_delays : tuple of InternalDelay
        The delay channels, in the order of the extra columns of ``B`` and rows of ``C``.
    notes : str
        Free text carried into reports (where the model came from).
    response_types : mapping of str to str
        ADS-33 response type (``"rate"`` or ``"acah"``) of each attitude axis (``"pitch"``,
        ``"roll"``, ``"yaw"``) a closed-loop model knows from its control laws; empty when
        unknown (a bare airframe, a model from elsewhere).
    """

    name: str
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    states: tuple[Signal, ...]
    inputs: tuple[Signal, ...]
    outputs: tuple[Signal, ...]
    internal_delays: tuple[InternalDelay, ...] = ()
    notes: str = ""
    response_types: Mapping[str, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        n, m, p, k = (
            len(self.states),
            len(self.inputs),
            len(self.outputs),
            len(self.internal_delays),
        )
        expected = {"A": (n, n), "B": (n, m + k), "C": (p + k, n), "D": (p + k, m + k)}
        for key, shape in expected.items():
            matrix = np.array(getattr(self, key), dtype=float, copy=True)
            if matrix.size == 0 and matrix.shape != shape and 0 in shape and matrix.ndim < 2:
                matrix = np.zeros(shape)
            if matrix.shape != shape:
                raise InputError(
                    f"matrix has shape {matrix.shape}, expected {shape} "
                    f"({n} states, {m} inputs, {p} outputs, {k} internal delays)",
                    field=key,
                )
            if not np.all(np.isfinite(matrix)):
                raise InputError("matrix contains NaN or infinite values", field=key)
            matrix.setflags(write=False)
            object.__setattr__(self, key, matrix)
        for kind, signals in (
            ("states", self.states),
            ("inputs", self.inputs),
            ("outputs", self.outputs),
            ("internal_delays", self.internal_delays),
        ):
            names = [s.name for s in signals]
            duplicates = sorted({x for x in names if names.count(x) > 1})
            if duplicates:
                raise InputError(f"duplicate names {duplicates}", field=kind)
        for i, signal in enumerate(self.inputs):
            if not (np.isfinite(signal.delay_s) and signal.delay_s >= 0.0):
                raise InputError(
                    f"delay_s must be finite and >= 0, got {signal.delay_s}",
                    field=f"inputs.{i}.delay_s",
                )
        for kind, signals in (("states", self.states), ("outputs", self.outputs)):
            for i, signal in enumerate(signals):
                if signal.delay_s != 0.0:
                    raise InputError("only inputs carry a delay", field=f"{kind}.{i}.delay_s")
        for i, delay in enumerate(self.internal_delays):
            if not (np.isfinite(delay.delay_s) and delay.delay_s >= 0.0):
                raise InputError(
                    f"delay_s must be finite and >= 0, got {delay.delay_s}",
                    field=f"internal_delays.{i}.delay_s",
                )
        for axis, kind in self.response_types.items():
            if axis not in AXES or kind not in RESPONSE_TYPES:
                raise InputError(
                    f"expected an axis of {tuple(AXES)} mapped to one of {RESPONSE_TYPES}, "
                    f"got {axis!r}: {kind!r}",
                    field="response_types",
                )
        object.__setattr__(self, "response_types", dict(self.response_types))

    # ------------------------------------------------------------------ names
    @property
    def state_names(self) -> list[str]:
        return [s.name for s in self.states]

    @property
    def input_names(self) -> list[str]:
        return [s.name for s in self.inputs]

    @property
    def output_names(self) -> list[str]:
        return [s.name for s in self.outputs]

    def input_index(self, name: str) -> int:
        """Index of external input ``name``; :class:`InputError` when unknown."""
        return _index(self.input_names, name, "input")

    def output_index(self, name: str) -> int:
        """Index of external output ``name``; :class:`InputError` when unknown."""
        return _index(self.output_names, name, "output")

    # --------------------------------------------------------- frequency domain
    def __getstate__(self) -> dict:
        """Pickle the model without its caches (rational forms hold unpicklable callables)."""
        return {k: v for k, v in self.__dict__.items() if k not in _CACHES}

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)

    @functools.cached_property
    def modal_form(self) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        """Poles λ, ``V⁻¹ B`` and ``C V`` of the plant, or None when ``A`` is empty or its
        eigenvectors are too ill-conditioned (condition number ≥ 1e8) for a modal evaluation."""
        if not self.A.shape[0]:
            return None
        poles, vectors = np.linalg.eig(self.A)
        if np.linalg.cond(vectors) >= MODAL_CONDITION_LIMIT:
            return None
        return poles, np.linalg.solve(vectors, self.B), self.C @ vectors

    def frequency_response(self, omega_rad_s: np.ndarray) -> np.ndarray:
        """Exact frequency response of the external channels.

        Parameters
        ----------
        omega_rad_s : array_like, shape (n_w,)
            Frequencies [rad/s], > 0.

        Returns
        -------
        numpy.ndarray, shape (n_w, n_outputs, n_inputs), complex
            ``H(j omega)`` including every input and internal delay exactly.
        """
        omega = np.atleast_1d(np.asarray(omega_rad_s, dtype=float))
        p, m, k = len(self.outputs), len(self.inputs), len(self.internal_delays)
        plant = _plant_response(self.A, self.B, self.C, self.D, omega)
        h = plant[:, :p, :m]
        if k:
            tau = np.array([d.delay_s for d in self.internal_delays])
            delay = np.exp(-1j * omega[:, None] * tau[None, :])  # (n_w, k)
            p12 = plant[:, :p, m:] * delay[:, None, :]
            p21 = plant[:, p:, :m]
            p22 = plant[:, p:, m:] * delay[:, None, :]
            loop = np.eye(k)[None, :, :] - p22
            h = h + p12 @ np.linalg.solve(loop, p21)
        tau_in = np.array([s.delay_s for s in self.inputs])
        return h * np.exp(-1j * omega[:, None] * tau_in[None, :])[:, None, :]

    def siso_response(self, output: str, input: str) -> ChannelResponse:
        """The exact response of one output to one input, prepared for fast evaluation."""
        return ChannelResponse(self, self.output_index(output), self.input_index(input))

    # ------------------------------------------------------------- python-control
    @classmethod
    def from_statespace(
        cls,
        system: control.StateSpace,
        *,
        delays=None,
        names: Mapping[str, Sequence[str]] | None = None,
        units: Mapping[str, Sequence[str]] | None = None,
        response_types: Mapping[str, str] | None = None,
        name: str | None = None,
    ) -> LinearModel:
        """A linear model of a continuous-time python-control ``StateSpace``.

        Parameters
        ----------
        system : control.StateSpace
            The system (``dt = 0``); its signal labels name the states, inputs and outputs.
        delays : mapping of str to float or sequence of float, optional
            Pure input delays [s], by input name or one per input; default none.
        names : mapping, optional
            ``{"states": [...], "inputs": [...], "outputs": [...]}`` replacing the labels.
        units : mapping, optional
            Units in the same form; default ``"-"``.
        response_types : mapping of str to str, optional
            ADS-33 response type (``"rate"``/``"acah"``) per attitude axis.
        name : str, optional
            Model name; default the system's.

        Returns
        -------
        LinearModel
            Exact input delays, no internal delays.
        """
        if not isinstance(system, control.StateSpace):
            raise InputError(f"expected a control.StateSpace, got {type(system).__name__}")
        if not system.isctime():
            raise InputError("the system must be continuous time (dt = 0)")
        labels = {
            "states": list(system.state_labels),
            "inputs": list(system.input_labels),
            "outputs": list(system.output_labels),
        }
        names = {**labels, **(names or {})}
        units = units or {}
        signals = {}
        for kind, default in labels.items():
            chosen = list(names[kind])
            unit = list(units.get(kind, ["-"] * len(default)))
            if len(chosen) != len(default) or len(unit) != len(default):
                raise InputError(
                    f"expected {len(default)} {kind} names and units, got {len(chosen)} and "
                    f"{len(unit)}",
                    field=kind,
                )
            signals[kind] = list(zip(chosen, unit, strict=True))
        if delays is None:
            delay_s = [0.0] * len(signals["inputs"])
        elif isinstance(delays, Mapping):
            unknown = sorted(set(delays) - {n for n, _ in signals["inputs"]})
            if unknown:
                raise InputError(f"delays of unknown inputs {unknown}", field="delays")
            delay_s = [float(delays.get(n, 0.0)) for n, _ in signals["inputs"]]
        else:
            delay_s = [float(d) for d in delays]
            if len(delay_s) != len(signals["inputs"]):
                raise InputError(
                    f"expected {len(signals['inputs'])} input delays, got {len(delay_s)}",
                    field="delays",
                )
        return cls(
            name=system.name if name is None else name,
            A=np.asarray(system.A, dtype=float),
            B=np.asarray(system.B, dtype=float),
            C=np.asarray(system.C, dtype=float),
            D=np.asarray(system.D, dtype=float),
            states=tuple(Signal(n, u) for n, u in signals["states"]),
            inputs=tuple(
                Signal(n, u, d) for (n, u), d in zip(signals["inputs"], delay_s, strict=True)
            ),
            outputs=tuple(Signal(n, u) for n, u in signals["outputs"]),
            response_types=response_types or {},
        )

    def to_statespace(self, pade_order: int = 3) -> control.StateSpace:
        """The model as a python-control ``StateSpace``, every delay (input and internal) by a
        Padé approximant.

        Parameters
        ----------
        pade_order : int
            Order of the Padé approximant of each delay, 1..10.

        Returns
        -------
        control.StateSpace
            Named inputs and outputs; approximant states named ``pade:...``. Its frequency
            response differs from the exact one (:meth:`frequency_response`) by the Padé error
            (orders above about 4 of millisecond delays lose accuracy to ill-conditioning).
        """
        return self.rational(pade_order, input_delays=True)

    # ------------------------------------------------------------- rational form
    def rational(self, pade_order: int = 3, *, input_delays: bool = False) -> control.StateSpace:
        """Close the internal delays with Padé approximants.

        Parameters
        ----------
        pade_order : int
            Order of the Padé approximant of each delay.
        input_delays : bool
            Also approximate the input delays (for time simulation); by default the input
            delays are left out (they do not change the eigenvalues).

        Returns
        -------
        control.StateSpace
            Rational model with named external inputs and outputs; the approximant states are
            appended after the model states and named ``pade:<delay name>:<i>``.
        """
        low, high = PADE_ORDER_RANGE
        pade_order = count(pade_order, "pade_order", low=low, high=high)
        cache = self.__dict__.setdefault("_rational_cache", {})
        key = (pade_order, input_delays)
        if key not in cache:
            cache[key] = self._rational(pade_order, input_delays)
        return cache[key]

    def _rational(self, pade_order: int, input_delays: bool) -> control.StateSpace:
        p, m, k = len(self.outputs), len(self.inputs), len(self.internal_delays)
        a, b, c, d = self.A, self.B[:, :m], self.C[:p], self.D[:p, :m]
        state_names = list(self.state_names)
        if k:
            blocks = [pade_realization(delay.delay_s, pade_order) for delay in self.internal_delays]
            a, b, c, d = _close_delay_channels(self.A, self.B, self.C, self.D, p, m, blocks)
            for delay, block in zip(self.internal_delays, blocks, strict=True):
                state_names += [f"pade:{delay.name}:{i}" for i in range(block[0].shape[0])]
        system = control.ss(
            a,
            b,
            c,
            d,
            inputs=self.input_names,
            outputs=self.output_names,
            states=state_names,
            name=self.name,
        )
        if input_delays and any(s.delay_s > 0 for s in self.inputs):
            pre = [pade_realization(s.delay_s, pade_order) for s in self.inputs]
            a_in, b_in, c_in, d_in = _block_diag_ss(pre)
            names_in = [
                f"pade:input:{s.name}:{i}"
                for s, blk in zip(self.inputs, pre, strict=True)
                for i in range(blk[0].shape[0])
            ]
            delay_sys = control.ss(a_in, b_in, c_in, d_in, states=names_in)
            combined = control.series(delay_sys, system)
            system = control.ss(
                combined.A,
                combined.B,
                combined.C,
                combined.D,
                inputs=self.input_names,
                outputs=self.output_names,
                states=names_in + state_names,
                name=self.name,
            )
        return system


class ChannelResponse:
    """``H(omega_rad_s)`` of one external channel of a :class:`LinearModel`, exact delays.

    The plant rows and columns the channel needs (its own and the delay channels) are put in
    pole–residue form once, ``P(jω) = Σ_k R_k / (jω − λ_k) + D``, so that each evaluation is
    one matrix product over the poles followed by the small delay-loop solve. When the
    eigenvectors are ill-conditioned (a defective or nearly defective ``A``) the evaluation
    falls back to solving the resolvent at every frequency.

    Parameters
    ----------
    model : LinearModel
        The model.
    i_out, i_in : int
        External output and input indices.

    Attributes
    ----------
    model : LinearModel
    i_out, i_in : int
    """

    def __init__(self, model: LinearModel, i_out: int, i_in: int):
        self.model, self.i_out, self.i_in = model, i_out, i_in
        p, m, k = len(model.outputs), len(model.inputs), len(model.internal_delays)
        rows = [i_out, *range(p, p + k)]
        cols = [i_in, *range(m, m + k)]
        self._b, self._c = model.B[:, cols], model.C[rows]
        self._d = model.D[np.ix_(rows, cols)]
        self._a = model.A
        self._tau = np.array([d.delay_s for d in model.internal_delays])
        self._tau_in = model.inputs[i_in].delay_s
        self._poles = None
        modal = model.modal_form
        if modal is not None:
            poles, left, right = modal
            self._poles = poles
            self._residues = np.einsum("rn,nc->nrc", right[rows], left[:, cols]).reshape(
                poles.size, -1
            )

    def plant(self, omega_rad_s: np.ndarray) -> np.ndarray:
        """The delay-free plant rows/columns of the channel, shape (n_w, 1 + k, 1 + k)."""
        omega = np.atleast_1d(np.asarray(omega_rad_s, dtype=float))
        shape = (omega.size, *self._d.shape)
        if self._poles is None:
            return _plant_response(self._a, self._b, self._c, self._d, omega)
        weights = 1.0 / (1j * omega[:, None] - self._poles[None, :])
        return (weights @ self._residues).reshape(shape) + self._d

    def __call__(self, omega_rad_s: np.ndarray) -> np.ndarray:
        omega = np.atleast_1d(np.asarray(omega_rad_s, dtype=float))
        plant = self.plant(omega)
        h = plant[:, 0, 0]
        if self._tau.size:
            delay = np.exp(-1j * omega[:, None] * self._tau[None, :])
            p12 = plant[:, :1, 1:] * delay[:, None, :]
            p22 = plant[:, 1:, 1:] * delay[:, None, :]
            loop = np.eye(self._tau.size)[None] - p22
            h = h + (p12 @ np.linalg.solve(loop, plant[:, 1:, :1]))[:, 0, 0]
        return h * np.exp(-1j * omega * self._tau_in)


# ----------------------------------------------------------------------------- helpers
def _index(names: list[str], name: str, kind: str) -> int:
    try:
        return names.index(name)
    except ValueError:
        raise InputError(f"unknown {kind} {name!r}; available: {', '.join(names)}") from None


def _plant_response(a, b, c, d, omega: np.ndarray) -> np.ndarray:
    """``C (j omega I - A)^-1 B + D`` for every frequency, shape (n_w, rows(C), cols(B))."""
    n = a.shape[0]
    if n == 0:
        return np.broadcast_to(d.astype(complex), (omega.size, *d.shape)).copy()
    resolvent = 1j * omega[:, None, None] * np.eye(n)[None] - a[None]
    return c[None] @ np.linalg.solve(resolvent, np.broadcast_to(b, (omega.size, *b.shape))) + d


def _block_diag_ss(blocks):
    from scipy.linalg import block_diag

    a = block_diag(*[blk[0] for blk in blocks]) if blocks else np.zeros((0, 0))
    b = block_diag(*[blk[1] for blk in blocks])
    c = block_diag(*[blk[2] for blk in blocks])
    d = block_diag(*[blk[3] for blk in blocks])
    n = sum(blk[0].shape[0] for blk in blocks)
    return (
        a.reshape(n, n),
        b.reshape(n, len(blocks)),
        c.reshape(len(blocks), n),
        d.reshape(len(blocks), len(blocks)),
    )


def _close_delay_channels(a, b, c, d, p, m, blocks):
    """Close ``w = Delta z`` with ``Delta`` the block-diagonal of ``blocks`` (state space)."""
    ad, bd, cd, dd = _block_diag_ss(blocks)
    k = len(blocks)
    b1, b2 = b[:, :m], b[:, m:]
    c1, c2 = c[:p], c[p:]
    d11, d12, d21, d22 = d[:p, :m], d[:p, m:], d[p:, :m], d[p:, m:]
    # w = Cd xd + Dd z,  z = C2 x + D21 u + D22 w  ->  w = E (Cd xd + Dd C2 x + Dd D21 u)
    e = np.linalg.inv(np.eye(k) - dd @ d22)
    w_x, w_xd, w_u = e @ dd @ c2, e @ cd, e @ dd @ d21
    z_x, z_xd, z_u = c2 + d22 @ w_x, d22 @ w_xd, d21 + d22 @ w_u
    a_cl = np.block([[a + b2 @ w_x, b2 @ w_xd], [bd @ z_x, ad + bd @ z_xd]])
    b_cl = np.vstack([b1 + b2 @ w_u, bd @ z_u])
    c_cl = np.hstack([c1 + d12 @ w_x, d12 @ w_xd])
    d_cl = d11 + d12 @ w_u
    return a_cl, b_cl, c_cl, d_cl
