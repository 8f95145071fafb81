"""Figures as inline SVG text, drawn from result objects only (no computation here)."""

from __future__ import annotations

import io
import re
from collections.abc import Sequence

import matplotlib
import matplotlib.ticker
import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import PathPatch
from matplotlib.path import Path

from hqcert.levels import LEVEL_UNDEFINED, LEVEL_WORSE
from hqcert.metrics.bandwidth import BandwidthResult
from hqcert.report.decimate import decimate

_RC = {
    "svg.hashsalt": "hqcert",
    "svg.fonttype": "none",
    "font.size": 9,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "text.parse_math": False,  # no mathtext: '$\\foo{$' in a name is text, not an error
}
#: No date, creator, format or type: the SVG carries no ``<metadata>`` block.
_NO_METADATA = {"Date": None, "Creator": None, "Format": None, "Type": None}


class _PlainLogFormatter(matplotlib.ticker.LogFormatter):
    """Log-axis tick labels as plain numbers (``0.1``, ``1``, ``20``), not mathtext."""

    def _num_to_string(self, x, vmin, vmax):
        return f"{x:g}"


def _plain_log_labels(fig: Figure) -> None:
    """Label the ticks of every log axis of ``fig`` with :class:`_PlainLogFormatter` (major:
    the decades; minor: the in-between values matplotlib would label on a short span)."""
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis):
            if axis.get_scale() == "log":
                axis.set_major_formatter(_PlainLogFormatter())
                axis.set_minor_formatter(_PlainLogFormatter(labelOnlyBase=False))


#: A ``<g>`` start tag (with its attributes) or end tag in matplotlib's SVG.
_GROUP_TAG = re.compile(r"<g(\s[^>]*)?>|</g>")
#: The attributes of a group that only carries matplotlib's own artist id (``line2d_12``).
_AUTO_ID = re.compile(r'\s*id="[A-Za-z][A-Za-z0-9.]*_\d+"\s*')


def unwrap_plain_groups(svg: str) -> str:
    """``svg`` without the ``<g>`` elements that carry nothing but matplotlib's artist ids.

    matplotlib wraps every artist, tick and tick line in a group of its own (``<g
    id="xtick_3">``); a group without attributes other than such an id draws nothing and
    passes nothing to its children, so its children are kept in its place. Groups with any
    other attribute (``clip-path``, ``transform``, a ``gid`` set by the figure such as
    ``mc-cloud-1``) are kept. Fewer nodes: the PDF renderer styles and draws each one.

    Parameters
    ----------
    svg : str
        SVG text as matplotlib writes it.

    Returns
    -------
    str
        The same drawing with fewer elements.
    """
    out: list[str] = []
    kept: list[bool] = []
    start = 0
    for match in _GROUP_TAG.finditer(svg):
        out.append(svg[start : match.start()])
        start = match.end()
        tag, attributes = match.group(0), match.group(1) or ""
        if tag == "</g>":
            keep = kept.pop()
        elif attributes.endswith("/"):  # an empty group: nothing to unwrap
            keep = True
        else:
            keep = bool(attributes.strip()) and _AUTO_ID.fullmatch(attributes) is None
            kept.append(keep)
        if keep:
            out.append(tag)
        else:  # the tag's line goes with it
            out[-1] = out[-1].rstrip(" ")
            start += svg.startswith("\n", start)
    out.append(svg[start:])
    return "".join(out)


def _svg(fig: Figure) -> str:
    """The figure as inline SVG: texts shown literally (names from data may hold ``$``; the rc
    settings create every text with mathtext off), log ticks as plain numbers, no metadata,
    no empty groups (:func:`unwrap_plain_groups`)."""
    _plain_log_labels(fig)
    buffer = io.StringIO()
    with matplotlib.rc_context(_RC):
        fig.savefig(buffer, format="svg", metadata=_NO_METADATA, bbox_inches="tight")
    text = buffer.getvalue()
    return unwrap_plain_groups(text[text.index("<svg") :])  # no XML prolog, DOCTYPE inline


def bode_svg(result: BandwidthResult, title: str, identified=None) -> str:
    """Bode plot of an attitude response with the −135°/−180° lines and the bandwidth points.

    ``identified`` (an identified response with ``omega_rad_s``, ``gain_db``, ``phase_deg`` and
    ``coherence``) is drawn over the analytic curve, with its coherence below.
    """
    with matplotlib.rc_context(_RC):
        if identified is None:
            fig = Figure(figsize=(6.4, 4.4))
            ax_gain, ax_phase = fig.subplots(2, 1, sharex=True)
        else:
            fig = Figure(figsize=(6.4, 5.8))
            ax_gain, ax_phase, ax_coh = fig.subplots(
                3, 1, sharex=True, gridspec_kw={"height_ratios": [3, 3, 1.4]}
            )
        w = result.omega_rad_s
        ax_gain.semilogx(
            *decimate(ax_gain, w, result.gain_db, log_x=True),
            color="C0",
            label="analytic (linear model)",
        )
        ax_phase.semilogx(*decimate(ax_phase, w, result.phase_deg, log_x=True), color="C0")
        if identified is not None:
            wi = np.asarray(identified.omega_rad_s)
            phase = np.asarray(identified.phase_deg)
            # draw the identified phase on the analytic curve's branch
            phase = phase - 360.0 * np.round(
                (phase[0] - np.interp(wi[0], w, result.phase_deg)) / 360
            )
            _points(ax_gain, wi, identified.gain_db, "C1", label="identified (simulated sweeps)")
            _points(ax_phase, wi, phase, "C1")
            ax_coh.semilogx(wi, identified.coherence, color="C1")
            ax_coh.axhline(0.6, color="0.3", ls="--", lw=0.8)
            ax_coh.set_ylim(0.0, 1.05)
            ax_coh.set_ylabel("coherence")
            ax_coh.set_xlabel("frequency [rad/s]")
            ax_gain.legend(fontsize=7, loc="lower left")
        else:
            ax_phase.set_xlabel("frequency [rad/s]")
        for level, style in ((-135.0, "--"), (-180.0, ":")):
            ax_phase.axhline(level, color="0.3", ls=style, lw=0.8)
            ax_phase.annotate(f"{level:.0f}°", (w[0], level), fontsize=7, va="bottom")
        mark_bandwidth(ax_gain, ax_phase, result)
        ax_gain.set_ylabel("gain [dB]")
        ax_phase.set_ylabel("phase [deg]")
        ax_gain.set_title(title)
        return _svg(fig)


#: Diameter of a data point [pt]: matplotlib's ``"."`` marker at ``ms=2.5`` with its edge.
_POINT_PT = 2.25
_STROKE_CODES = np.array([Path.MOVETO, Path.LINETO], dtype=Path.code_type)


def _points(ax, x, y, color: str, *, label: str | None = None) -> None:
    """Data points ``(x, y)`` as small dots in ONE path: a zero-length stroke per point with
    round caps, so a dot of :data:`_POINT_PT` in any axis scale; a ``"."`` marker would be
    one SVG element per point. ``label``: the legend entry (drawn as a ``"."`` marker)."""
    xy = np.column_stack([np.asarray(x, dtype=float), np.asarray(y, dtype=float)])
    xy = xy[np.isfinite(xy).all(axis=1)]
    path = Path(np.repeat(xy, 2, axis=0), np.tile(_STROKE_CODES, xy.shape[0]))
    path.should_simplify = False  # simplification would drop the zero-length strokes
    # zorder of a line: drawn in the order added, over or under the curves as markers were
    style = {"facecolor": "none", "edgecolor": color, "lw": _POINT_PT, "capstyle": "round"}
    ax.add_patch(PathPatch(path, zorder=2, **style))
    if label is not None:
        ax.plot([], [], ".", color=color, ms=2.5, label=label)


def mark_bandwidth(ax_gain, ax_phase, result: BandwidthResult) -> None:
    """Vertical lines at ω_BW,phase, ω_BW,gain and ω180 (those defined), labelled on the phase."""
    marks = (
        ("ω_BW,phase", result.omega_bw_phase_rad_s, "C1"),
        ("ω_BW,gain", result.omega_bw_gain_rad_s, "C2"),
        ("ω180", result.omega_180_rad_s, "C3"),
    )
    for label, omega, color in marks:
        if omega is None:
            continue
        for ax in (ax_gain, ax_phase):
            ax.axvline(omega, color=color, lw=0.8)
        ax_phase.annotate(
            f"{label} {omega:.2f}",
            (omega, ax_phase.get_ylim()[0]),
            rotation=90,
            fontsize=7,
            color=color,
            va="bottom",
            ha="right",
        )


def chart_svg(
    boundaries: Sequence[tuple[str, np.ndarray]],
    points: Sequence[Sequence[float]],
    *,
    x_label: str,
    y_label: str,
    x_max: float,
    y_max: float,
    title: str,
    caveat: str | None,
    cloud: np.ndarray | None = None,
    cloud_levels: np.ndarray | None = None,
) -> str:
    """HQ chart: Level boundaries (polylines of (x, y) vertices) and the assessed points.

    Parameters
    ----------
    boundaries : sequence of (str, numpy.ndarray)
        Boundary label and its vertices, shape ``(k, 2)``, in the axis units.
    points : sequence of [x, y]
        The nominal (assessed) points, drawn on top.
    x_label, y_label : str
        Axis labels with their units.
    x_max, y_max : float
        Upper axis limits (the lower ones are 0); widened to the cloud's 99th percentile.
    title : str
        Axes title.
    caveat : str or None
        Text for a non-sourced boundary, printed in the plot.
    cloud : numpy.ndarray, optional
        Monte Carlo points, shape ``(n, 2)`` (x, y in the axis units), drawn as small
        translucent dots under the nominal points; rows with a NaN are left out and at most
        :data:`CLOUD_MAX_POINTS` rows are drawn (evenly spaced, see :func:`thin`), each a
        small square subpath of one compound path per Level (``gid`` ``mc-cloud-<code>``).
    cloud_levels : numpy.ndarray, optional
        Per-sample Level codes, shape ``(n,)`` (1, 2, 3, 4 worse than Level 3, 0 undefined),
        colouring the dots; ignored unless it matches ``cloud`` row for row.

    Returns
    -------
    str
        The inline SVG element.
    """
    with matplotlib.rc_context(_RC):
        fig = Figure(figsize=(4.8, 3.8))
        ax = fig.subplots()
        if cloud is not None:
            x_max, y_max = _draw_cloud(ax, cloud, cloud_levels, x_max, y_max)
        for label, vertices in boundaries:
            v = np.asarray(vertices, dtype=float)
            xs = np.append(v[:, 0], x_max)
            ys = np.append(v[:, 1], v[-1, 1])
            ax.plot(xs, ys, color="0.2", lw=1.2)
            ax.annotate(label, (xs[-1], ys[-1]), fontsize=7, ha="right", va="bottom")
        for x, y in points:
            ax.plot([x], [y], marker="o", color="C3", ms=6, zorder=5)
            ax.annotate(
                f"({x:.2f}, {y:.3f})", (x, y), fontsize=7, xytext=(5, 5), textcoords="offset points"
            )
        ax.set_xlim(0.0, x_max)
        ax.set_ylim(0.0, y_max)
        ax.set_xlabel(x_label)
        ax.set_ylabel(y_label)
        ax.set_title(title)
        if caveat:
            ax.text(
                0.02,
                0.98,
                caveat,
                transform=ax.transAxes,
                fontsize=7,
                va="top",
                color="#a33",
                wrap=True,
            )
        return _svg(fig)


def fidelity_svg(result: dict) -> str:
    """Test card figure: time histories of model and reference with the tolerance band, or
    for snapshots each quantity's excursion as a fraction of its band (|ratio| ≤ 1 passes)."""
    with matplotlib.rc_context(_RC):
        checks = result["checks"]
        if result["kind"] == "frequency_response":
            curves = checks[0]["curves"]
            fig = Figure(figsize=(6.4, 4.2))
            ax_gain, ax_phase = fig.subplots(2, 1, sharex=True)
            w = curves["omega_rad_s"]
            _points(ax_gain, w, curves["reference_gain_db"], "C0", label="reference (identified)")
            ax_gain.semilogx(
                *decimate(ax_gain, w, curves["model_gain_db"], log_x=True),
                color="C3",
                label="model",
            )
            _points(ax_phase, w, curves["reference_phase_deg"], "C0")
            ax_phase.semilogx(
                *decimate(ax_phase, w, curves["model_phase_deg"], log_x=True), color="C3"
            )
            ax_gain.set_ylabel("gain [dB]")
            ax_phase.set_ylabel("phase [deg]")
            ax_phase.set_xlabel("frequency [rad/s]")
            ax_gain.legend(fontsize=7)
        elif result["kind"] == "time_history":
            fig = Figure(figsize=(6.4, 2.2 * len(checks)))
            axes = np.atleast_1d(fig.subplots(len(checks), 1, sharex=True))
            for ax, check in zip(axes, checks, strict=True):
                curves = check["curves"]
                t, ref, width, model = decimate(
                    ax, curves["time_s"], curves["reference"], curves["band"], curves["model"]
                )
                ax.fill_between(
                    t,
                    ref - width,
                    ref + width,
                    color="C0",
                    alpha=0.2,
                    label="reference ± tolerance",
                )
                ax.plot(t, ref, color="C0", lw=1.0, label="reference")
                ax.plot(t, model, color="C3", lw=1.2, label="model")
                ax.set_ylabel(f"{check['signal']} [{check['unit']}]")
            axes[0].legend(fontsize=7, loc="best")
            axes[-1].set_xlabel("time [s]")
        else:
            fig = Figure(figsize=(6.4, 2.8))
            ax = fig.subplots()
            ratios = [c["worst_excursion"] / c["band"] if c["band"] else 0.0 for c in checks]
            colors = ["C2" if c["passed"] else "C3" for c in checks]
            ax.bar(range(len(checks)), ratios, color=colors)
            ax.axhline(1.0, color="0.3", ls="--", lw=0.8)
            ax.axhline(-1.0, color="0.3", ls="--", lw=0.8)
            ax.set_xticks(
                range(len(checks)),
                [c["signal"] for c in checks],
                rotation=45,
                ha="right",
                fontsize=7,
            )
            ax.set_ylabel("(model − reference) / band")
        fig.suptitle(f"{result['id']} ({result['test']})", fontsize=9)
        return _svg(fig)


# --------------------------------------------------------------------------------------------
# Monte Carlo figures

#: Most Monte Carlo points one chart draws (the PDF renders every marker).
CLOUD_MAX_POINTS = 2000

#: Level code → (legend label, colour) of the Monte Carlo figures.
_LEVEL_STYLE = {
    1: ("Level 1", "#2b8a3e"),
    2: ("Level 2", "#e09a1a"),
    3: ("Level 3", "#c92a2a"),
    LEVEL_WORSE: ("worse than Level 3", "#5f3dc4"),
    LEVEL_UNDEFINED: ("undefined", "#868e96"),
}
_LEVEL_KEYS = (("1", 1), ("2", 2), ("3", 3), ("worse", LEVEL_WORSE), ("undefined", LEVEL_UNDEFINED))
#: The bars of the Level probabilities: the Level codes and the unstable samples (no Level).
_BAR_STYLE = (
    *((key, *_LEVEL_STYLE[code]) for key, code in _LEVEL_KEYS),
    ("unstable", "closed loop unstable", "#212529"),
)


def thin(n: int, max_points: int = CLOUD_MAX_POINTS) -> np.ndarray:
    """Indices of at most ``max_points`` of ``n`` rows, evenly spaced (deterministic).

    Parameters
    ----------
    n : int
        Number of rows.
    max_points : int
        Largest number of rows kept.

    Returns
    -------
    numpy.ndarray of int
        Increasing row indices: every row when ``n <= max_points``, else exactly
        ``max_points`` rows from the first to the last.
    """
    if n <= max_points:
        return np.arange(n)
    return np.floor(np.linspace(0, n - 1, max_points)).astype(int)


#: Half width of a Monte Carlo dot [pt].
_DOT_HALF_PT = 0.9
_SQUARE = np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0]])
_SQUARE_CODES = np.array(
    [Path.MOVETO, Path.LINETO, Path.LINETO, Path.LINETO, Path.CLOSEPOLY], dtype=Path.code_type
)


def _dots(points: np.ndarray, half: tuple[float, float]) -> Path:
    """One compound path of small squares centred on ``points`` (half sizes in data units).

    A single ``<path>`` per group instead of one ``<use>`` per marker: the PDF renderer draws
    it several times faster.
    """
    vertices = points[:, None, :] + _SQUARE[None] * np.asarray(half)
    return Path(vertices.reshape(-1, 2), np.tile(_SQUARE_CODES, points.shape[0]))


def _draw_cloud(ax, cloud, levels, x_max: float, y_max: float) -> tuple[float, float]:
    """Draw the Monte Carlo dots: one compound path per Level, ``gid`` ``mc-cloud-<code>``
    (``mc-cloud-all`` without Levels), each dot a subpath; the axes start at 0."""
    points = np.asarray(cloud, dtype=float).reshape(-1, 2)
    codes = None
    if levels is not None and np.shape(levels) == (points.shape[0],):
        codes = np.asarray(levels).astype(int)
    keep = np.isfinite(points).all(axis=1)
    points = points[keep]
    codes = None if codes is None else codes[keep]
    if points.shape[0] == 0:
        return x_max, y_max
    x_max = max(x_max, 1.05 * float(np.percentile(points[:, 0], 99)))
    y_max = max(y_max, 1.05 * float(np.percentile(points[:, 1], 99)))
    box = ax.get_position()  # the axes in figure fractions; tight cropping keeps its size
    width_pt = 72.0 * box.width * ax.figure.get_figwidth()
    height_pt = 72.0 * box.height * ax.figure.get_figheight()
    half = (_DOT_HALF_PT * x_max / width_pt, _DOT_HALF_PT * y_max / height_pt)
    chosen = thin(points.shape[0])
    points = points[chosen]
    defined = int(keep.sum())
    # Levels that do not match row for row: several points per sample (quickness)
    noun = "points" if levels is not None and codes is None else "samples"
    heading = f"Monte Carlo, {defined} {noun}" + (
        "" if chosen.size == defined else f" ({chosen.size} drawn)"
    )
    if codes is None:
        groups = [("all", "samples", "C0", np.ones(points.shape[0], bool))]
    else:
        codes = codes[chosen]
        groups = [
            (code, label, color, codes == code) for code, (label, color) in _LEVEL_STYLE.items()
        ]
    for code, label, color, mask in groups:
        if not mask.any():
            continue
        patch = PathPatch(
            _dots(points[mask], half),
            facecolor=color,
            edgecolor="none",
            alpha=0.5,
            zorder=1.5,
            label=label if codes is None else f"{label} ({int(mask.sum())})",
        )
        patch.set_gid(f"mc-cloud-{code}")
        ax.add_patch(patch)
    ax.legend(
        fontsize=6,
        title=heading,
        title_fontsize=6,
        loc="upper left",
        bbox_to_anchor=(1.01, 1.0),
        handlelength=0.8,
        frameon=False,
    )
    return x_max, y_max


def histogram_svg(
    name: str,
    values: np.ndarray,
    unit_label: str,
    boundaries: dict[str, float] | None,
    title: str,
    *,
    nominal: float | None = None,
) -> str:
    """Histogram of one metric over the Monte Carlo samples, with the Level boundaries.

    Parameters
    ----------
    name : str
        Quantity name (e.g. ``"zeta"``, ``"t_hdot_eq_s"``), the axis label.
    values : numpy.ndarray, shape (n,)
        The sampled values in ``unit_label``; NaN (undefined) samples are counted, not drawn.
    unit_label : str
        Unit of the values, e.g. ``"s"``, ``"-"`` for a ratio.
    boundaries : dict of str to float, optional
        Level boundary label (e.g. ``"Level 1/2 min"``) → value, drawn as vertical lines
        (``gid`` ``mc-boundary-<i>``); one far outside the samples' range is named in the
        plot instead.
    title : str
        Axes title.
    nominal : float, optional
        The nominal value, a solid line.

    Returns
    -------
    str
        The inline SVG element.
    """
    values = np.asarray(values, dtype=float).ravel()
    finite = values[np.isfinite(values)]
    with matplotlib.rc_context(_RC):
        fig = Figure(figsize=(4.8, 2.8))
        ax = fig.subplots()
        lines = dict(boundaries or {})
        if finite.size:
            low, high = float(finite.min()), float(finite.max())
            span = high - low or max(abs(high), 1.0) * 0.1
            window = (low - span, high + span)
            edges = np.histogram_bin_edges(finite, bins=int(np.clip(np.sqrt(finite.size), 10, 40)))
            counts, _ = np.histogram(finite, bins=edges)
            ax.stairs(counts, edges, fill=True, color="C0", alpha=0.5, label="samples")
        else:
            window = None
            ax.text(0.5, 0.5, "no defined sample", transform=ax.transAxes, ha="center")
        off_scale = []
        for i, (label, value) in enumerate(lines.items()):
            if window is not None and not window[0] <= value <= window[1]:
                off_scale.append(f"{label} {value:.4g}")
                continue
            line = ax.axvline(value, color="0.2", ls="--", lw=0.9)
            line.set_gid(f"mc-boundary-{i}")
            ax.annotate(
                f"{label} {value:.4g}",
                (value, 1.0),
                xycoords=("data", "axes fraction"),
                rotation=90,
                fontsize=6,
                va="top",
                ha="right",
                bbox={"fc": "white", "ec": "none", "alpha": 0.7, "pad": 0.5},
            )
        if nominal is not None and np.isfinite(nominal):
            ax.axvline(nominal, color="C3", lw=1.4, label=f"nominal {nominal:.4g}")
        undefined = values.size - finite.size
        notes = [f"n = {values.size}"] + ([f"{undefined} undefined"] if undefined else [])
        if off_scale:
            notes.append("off scale: " + ", ".join(off_scale))
        ax.text(0.0, -0.26, "; ".join(notes), transform=ax.transAxes, fontsize=6, va="top")
        ax.set_xlabel(f"{name} [{unit_label}]")
        ax.set_ylabel("samples")
        ax.set_title(title)
        if finite.size or nominal is not None:
            ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
        return _svg(fig)


def level_probability_svg(
    rows: Sequence[tuple[str, dict, int, float]],
) -> str:
    """Stacked bars of the Level probabilities per check, with P(Level ≤ required).

    Parameters
    ----------
    rows : sequence of (str, dict, int, float)
        Per check: its id, its ``probabilities`` (``level``: ``"1"``, ``"2"``, ``"3"``,
        ``"worse"``, ``"undefined"``, ``"unstable"``; ``at_least``: ``"1"``, ``"2"``, ``"3"``;
        each with ``p`` and ``ci95``), the required Level and the required confidence
        (probability, 0–1).

    Returns
    -------
    str
        The inline SVG element: one bar per check (top to bottom in ``rows`` order) split into
        P(Level 1), P(Level 2), P(Level 3), P(worse), P(undefined), P(unstable); a black error
        bar at P(Level ≤ required) spanning its 95 % Wilson interval; a dashed tick at the
        confidence.
    """
    with matplotlib.rc_context(_RC):
        fig = Figure(figsize=(6.4, 0.9 + 0.32 * max(len(rows), 1)))
        ax = fig.subplots()
        y = np.arange(len(rows))[::-1].astype(float)
        shares = np.array(
            [
                [probabilities["level"][key]["p"] for key, *_ in _BAR_STYLE]
                for _, probabilities, _, _ in rows
            ],
            dtype=float,
        ).reshape(len(rows), len(_BAR_STYLE))
        left = np.zeros(len(rows))
        for j, (_, label, color) in enumerate(_BAR_STYLE):
            ax.barh(y, shares[:, j], left=left, height=0.6, color=color, label=label)
            left = left + shares[:, j]
        for yi, (_, probabilities, required, confidence) in zip(y, rows, strict=True):
            meet = probabilities["at_least"][str(required)]
            low, high = meet["ci95"]
            ax.errorbar(
                [meet["p"]],
                [yi],
                # the interval holds the estimate; clip rounding (p = 0 or 1) to zero length
                xerr=[[max(meet["p"] - low, 0.0)], [max(high - meet["p"], 0.0)]],
                fmt="|",
                color="k",
                ms=9,
                capsize=3,
                lw=1.0,
            )
            ax.vlines(confidence, yi - 0.42, yi + 0.42, color="k", ls="--", lw=0.9)
        ax.set_yticks(y, [f"{r[0]} (L ≤ {r[2]})" for r in rows], fontsize=7)
        ax.set_xlim(0.0, 1.0)
        ax.set_ylim(-0.6, len(rows) - 0.4)
        ax.set_xlabel("probability (bar: P(Level); | with 95 % interval: P(Level ≤ required))")
        ax.grid(axis="y", visible=False)
        ax.legend(
            fontsize=6,
            ncol=6,
            loc="lower center",
            bbox_to_anchor=(0.5, 1.0),
            frameon=False,
        )
        return _svg(fig)


def sensitivity_svg(drivers: Sequence[Sequence], title: str) -> str:
    """Bars of the Spearman rank correlation of each parameter with the check's metric.

    Parameters
    ----------
    drivers : sequence of (str, float)
        Parameter id and its rank correlation ρ (−1 to 1), largest |ρ| first.
    title : str
        Axes title.

    Returns
    -------
    str
        The inline SVG element, one horizontal bar per parameter (top: first of ``drivers``).
    """
    with matplotlib.rc_context(_RC):
        fig = Figure(figsize=(4.8, 0.9 + 0.3 * max(len(drivers), 1)))
        ax = fig.subplots()
        names = [str(d[0]) for d in drivers]
        rho = np.array([float(d[1]) for d in drivers])
        y = np.arange(len(drivers))[::-1]
        ax.barh(y, rho, height=0.6, color=np.where(rho >= 0, "C0", "C1").tolist())
        for yi, r in zip(y, rho, strict=True):
            ax.annotate(  # beside the zero line, on the side without the bar
                f"{r:+.2f}",
                (0.0, yi),
                xytext=(-3 if r >= 0 else 3, 0),
                textcoords="offset points",
                ha="right" if r >= 0 else "left",
                va="center",
                fontsize=6,
            )
        ax.axvline(0.0, color="0.2", lw=0.8)
        ax.set_yticks(y, names, fontsize=7)
        ax.set_xlim(-1.0, 1.0)
        ax.set_xlabel("Spearman rank correlation ρ")
        ax.set_title(title)
        return _svg(fig)


def muad_envelope_svg(envelope: dict, title: str) -> str:
    """Monte Carlo band of the mismatch (sample / nominal) against the MUAD envelopes.

    Parameters
    ----------
    envelope : dict
        ``omega_rad_s`` [rad/s]; ``gain_db_min``, ``gain_db_max`` [dB] and ``phase_deg_min``,
        ``phase_deg_max`` [deg], the band of the samples' mismatch per frequency;
        ``gain_upper_db``, ``gain_lower_db`` [dB] and ``phase_upper_deg``, ``phase_lower_deg``
        [deg], the MUAD boundaries; optionally ``fraction_inside``, the fraction of samples
        inside every boundary (0–1).
    title : str
        Figure title.

    Returns
    -------
    str
        The inline SVG element: gain above, phase below, log frequency axis.
    """
    with matplotlib.rc_context(_RC):
        fig = Figure(figsize=(6.4, 4.2))
        ax_gain, ax_phase = fig.subplots(2, 1, sharex=True)
        panels = (
            (ax_gain, "gain_db", "gain_upper_db", "gain_lower_db", "gain mismatch [dB]"),
            (ax_phase, "phase_deg", "phase_upper_deg", "phase_lower_deg", "phase mismatch [deg]"),
        )
        for ax, key, upper, lower, label in panels:
            w, low, high, up, down = decimate(
                ax,
                envelope["omega_rad_s"],
                *(envelope[k] for k in (f"{key}_min", f"{key}_max", upper, lower)),
                log_x=True,
            )
            ax.fill_between(w, low, high, color="C0", alpha=0.35, lw=0, label="samples (min–max)")
            ax.plot(w, up, color="0.2", ls="--", lw=1.0)
            ax.plot(
                w,
                down,
                color="0.2",
                ls="--",
                lw=1.0,
                label="MUAD boundaries",
            )
            ax.set_xscale("log")
            ax.set_ylabel(label)
        ax_phase.set_xlabel("frequency [rad/s]")
        ax_gain.legend(fontsize=7, loc="best")
        inside = envelope.get("fraction_inside")
        if inside is not None:
            title = f"{title} — {100 * inside:.1f} % of samples inside"
        ax_gain.set_title(title)
        return _svg(fig)
