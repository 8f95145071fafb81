"""Which channels and states a batch's channel model holds: one plan for every path.

The Monte Carlo (:func:`hqcert.metrics.batch.batch_analytic_metrics`) and the scalar
:func:`hqcert.metrics.bandwidth.bandwidth` of a linear model's attitude channel build their
channel model from this plan, so a model's bandwidth is the same computation, and the same
number, on both paths: one channel model with the attitude pairs (and the heave pair when the
heave channel lies in the delay loop) on the states those need.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from hqcert.axes import ATTITUDE_AXES
from hqcert.metrics._batch_modes import CLUSTER_RTOL, loop_states
from hqcert.metrics._channels import ChannelModel, Structure, needed_entries


@dataclass(frozen=True, eq=False)
class ChannelPlan:
    """The channels and states of a batch's channel model.

    Attributes
    ----------
    pairs : list of (int, int)
        (output row, input column) of each attitude channel, in axis order.
    heave_pair : (int, int) or None
        (row of ``h_dot``, column of ``d_col``); None when the model has no heave channel.
    heave_states : numpy.ndarray of int or None
        States on the heave channel's paths (and the delay channels').
    heave_in_loop : bool
        Whether every heave state lies in the delay loop (the heave residues then come from the
        channel model).
    loop : numpy.ndarray of int
        States on a path from a delay output to a delay input.
    states : numpy.ndarray of int
        States the channel model keeps.
    entries : list of (int, int)
        Plant entries the channel model holds.
    """

    pairs: list[tuple[int, int]]
    heave_pair: tuple[int, int] | None
    heave_states: np.ndarray | None
    heave_in_loop: bool
    loop: np.ndarray
    states: np.ndarray
    entries: list[tuple[int, int]]

    def model(self, A, B, C, D, structure: Structure) -> ChannelModel | None:
        """The channel model of the samples ``A, B, C, D`` (None when it holds no entry)."""
        if not self.entries:
            return None
        return ChannelModel(
            A, B, C, D, structure, self.states, self.entries, merge_rtol=CLUSTER_RTOL
        )


def attitude_axes(model, response_types: Mapping[str, str]) -> list[tuple[str, int, int, str]]:
    """``(axis, output row, input column, response type)`` of every attitude axis the model
    has, in axis order. The channel model always serves all of them, so a sample's numbers do
    not depend on which axes were asked for; an axis not asked for is typed "rate"."""
    return [
        (axis, model.output_index(out), model.input_index(inp), response_types.get(axis, "rate"))
        for axis, (out, inp) in ATTITUDE_AXES.items()
        if out in model.output_names and inp in model.input_names
    ]


def channel_plan(nominal, structure: Structure, pairs) -> ChannelPlan:
    """The channel plan of a batch of ``nominal`` serving the attitude ``pairs``.

    Parameters
    ----------
    nominal : LinearModel
        The batch's nominal model (signal names).
    structure : Structure
        Union sparsity pattern of the batch.
    pairs : sequence of (int, int)
        (output row, input column) of each attitude channel.
    """
    pairs = [(int(r), int(c)) for r, c in pairs]
    loop = loop_states(structure)
    heave_pair, heave_states, heave_in_loop = None, None, False
    if "h_dot" in nominal.output_names and "d_col" in nominal.input_names:
        heave_pair = (nominal.output_index("h_dot"), nominal.input_index("d_col"))
        rows = [heave_pair[0], *structure.z_rows]
        cols = [heave_pair[1], *structure.w_cols]
        heave_states = np.flatnonzero(structure.relevant(rows, cols))
        heave_in_loop = loop.size > 0 and bool(np.all(np.isin(heave_states, loop)))
    model_pairs = pairs + ([heave_pair] if heave_in_loop else [])
    states = np.zeros(structure.n, dtype=bool)
    if pairs:
        rows = [r for r, _ in pairs] + structure.z_rows
        cols = [c for _, c in pairs] + structure.w_cols
        states |= structure.relevant(rows, cols)
    if heave_in_loop:
        states[loop] = True
    entries = needed_entries(structure, model_pairs) if model_pairs else []
    return ChannelPlan(
        pairs, heave_pair, heave_states, heave_in_loop, loop, np.flatnonzero(states), entries
    )
