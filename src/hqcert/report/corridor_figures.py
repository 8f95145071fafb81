"""Figure of the transition corridor as SVG text (drawn by the result's own ``plot``)."""

from __future__ import annotations

import matplotlib
from matplotlib.figure import Figure

from hqcert.dynamics.corridor import Corridor
from hqcert.report.figures import _RC, _svg


def corridor_svg(corridor: Corridor) -> str:
    """Pitch attitude versus airspeed: where the aircraft trims, each edge with its reason."""
    with matplotlib.rc_context(_RC):
        fig = Figure(figsize=(7.6, 4.4))
        corridor.plot(ax=fig.subplots())
        return _svg(fig)
