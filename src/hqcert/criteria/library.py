"""Predicted-HQ criteria read from ``requirements/`` and the Level of a metric value against them.

A criteria file (``requirements/ads33e.yaml``, ``requirements/mil-f-8785c.yaml``) lists criteria
of three kinds:

``chart``
    A point ``(x, y)`` against Level boundaries drawn as polylines (bandwidth:
    ``x = omega_bw_rad_s``, ``y = tau_p_s``; quickness: ``x`` the attitude change in deg, ``y`` the
    quickness in 1/s) whose ends run on as rays (:mod:`hqcert.criteria.regions`).
    ``better: below`` (bandwidth): the edge runs down from the first vertex, up along the
    vertices (``y`` never falls) and right from the last; the region is below and to the right.
    ``better: above`` (quickness): ``x`` increases, the edge is held level beyond both ends and
    the region is above it; where the chart ends in ``x`` is set by the criterion's
    ``applies_when``.
``region``
    A point ``(x, y)`` of a plane (the s-plane of a mode: ``x = sigma_rad_s``, the real part,
    ``y = omega_d_rad_s``, the damped frequency) against Level regions, each the side ``side``
    of a polyline that runs on along its end segments.
``threshold``
    Scalar limits (``min``, ``max`` or both, a range) per quantity; a Level needs every limit of
    its boundary.
``table``
    Threshold limits per row (control power per agility level); :func:`evaluate` takes the row.

``level_1_2`` is the Level 1/2 boundary (the Level 1 region); ``level_2_3`` is the Level 2/3
boundary (the Level 1 ∪ 2 region) and may be absent when no number is known. Threshold and table
limits may also give ``level_3``, the Level 3 limits (the Level 1 ∪ 2 ∪ 3 region): a point outside
them is worse than Level 3 and gets no Level.

Design margin (CONDUIT style): with ``s1`` the signed distance to the Level 1/2 boundary and ``s2``
the signed distance to the Level 2/3 boundary (both positive on the better side), the margin is
``100 s1 / (s2 - s1)`` [%]: 0 on the Level 1/2 boundary, −100 on the Level 2/3 boundary, positive
inside Level 1. Chart distances are Euclidean in coordinates divided by the chart spans
(``x_range``, ``y_range``); threshold distances are relative to the Level-1 limit of each
quantity (of each bound of a range), the smallest over the quantities. Without a Level 2/3
boundary the margin is ``100 s1``.

:func:`load_criteria` reads one criteria file, or several (by default every bundled criteria file)
into one library.
"""

from __future__ import annotations

import itertools
import math
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Literal

import numpy as np
from pydantic import (
    AfterValidator,
    Field,
    FiniteFloat,
    PrivateAttr,
    ValidationInfo,
    field_validator,
    model_validator,
)

from hqcert.criteria.regions import Region
from hqcert.errors import InputError
from hqcert.levels import LEVEL_UNDEFINED, LEVEL_WORSE
from hqcert.model.files import read_yaml, validate
from hqcert.resources import data_dir
from hqcert.schema import FileSchema
from hqcert.validation import find_by_id

Status = Literal["sourced", "provisional", "illustrative"]
_STATUS_STRENGTH: dict[str, int] = {"illustrative": 0, "provisional": 1, "sourced": 2}
_CAVEATS: dict[str, str] = {
    "illustrative": "illustrative boundary, not a regulatory value",
    "provisional": "provisional boundary: single secondary source, verify against the standard",
}
_BLOCKS: dict[str, str] = {
    "chart": "chart",
    "region": "region",
    "threshold": "limits",
    "table": "table",
}
# Kinds whose metric is a point (x, y) of a plane.
_PLANAR = ("chart", "region")
# The bundled criteria files that load_criteria() reads by default, in order.
REQUIREMENTS_FILES = ("ads33e.yaml", "mil-f-8785c.yaml", "applicant-assumptions.yaml")

_TOLERANCE = 1e-12


def _non_blank(text: str) -> str:
    if not text.strip():
        raise ValueError("must not be blank")
    return text


NonBlank = Annotated[str, AfterValidator(_non_blank)]
Quantity = Annotated[str, Field(pattern=r"^[a-z][a-z0-9_]*$")]


@dataclass(frozen=True)
class Distances:
    """Where a point lies relative to the Level 1/2 and Level 2/3 boundaries.

    Parameters
    ----------
    in_level_1 : bool
        Inside the Level 1 region.
    s_1 : float
        Signed distance to the Level 1/2 boundary, positive inside Level 1.
    in_level_1_2 : bool or None
        Inside the Level 1 ∪ 2 region; ``None`` when the Level 2/3 boundary is not encoded.
    s_2 : float or None
        Signed distance to the Level 2/3 boundary, positive inside Level 1 ∪ 2.
    in_level_3 : bool or None
        Inside the Level 3 limits; ``None`` when no Level 3 limits are encoded.
    """

    in_level_1: bool
    s_1: float
    in_level_1_2: bool | None = None
    s_2: float | None = None
    in_level_3: bool | None = None

    @property
    def level(self) -> int | None:
        """1, 2 or 3; ``None`` outside Level 1 when the Level 2/3 boundary is not encoded, and
        outside the Level 3 limits (worse than Level 3)."""
        if self.in_level_1:
            return 1
        if self.in_level_1_2 is None:
            return None
        if self.in_level_1_2:
            return 2
        return None if self.in_level_3 is False else 3

    @property
    def margin_pct(self) -> float | None:
        """CONDUIT-style design margin ``100 s_1 / (s_2 - s_1)`` [%] (``100 s_1`` without s_2).

        ``None`` where the two boundaries coincide (no gap between them) and where a distance is
        infinite (an infinite input value, e.g. the time to double of a mode that does not grow).
        """
        if not all(math.isfinite(s) for s in (self.s_1, self.s_2) if s is not None):
            return None
        if self.s_2 is None:
            return 100.0 * self.s_1
        gap = self.s_2 - self.s_1
        return 100.0 * self.s_1 / gap if gap > _TOLERANCE else None


class Metric(FileSchema):
    """What a criterion reads: a chart point (``x``, ``y``) or scalar ``quantities``.

    Parameters
    ----------
    name : str
        Metric family, e.g. ``"bandwidth"``, ``"quickness"``, ``"heave_response"``.
    x, y : str, optional
        Chart abscissa and ordinate quantities (chart criteria), units in the names.
    quantities : tuple of str
        Scalar quantities (threshold and table criteria), units in the names.
    """

    name: NonBlank
    x: Quantity | None = None
    y: Quantity | None = None
    quantities: tuple[Quantity, ...] = ()

    @model_validator(mode="after")
    def _one_shape(self) -> Metric:
        chart = self.x is not None or self.y is not None
        if chart and (self.x is None or self.y is None or self.quantities):
            raise ValueError("a chart metric gives both x and y and no quantities")
        if not chart and not self.quantities:
            raise ValueError("give x and y (chart) or quantities (threshold, table)")
        if len(set(self.inputs)) != len(self.inputs):
            raise ValueError(f"quantities repeat: {list(self.inputs)}")
        return self

    @property
    def inputs(self) -> tuple[str, ...]:
        """The quantities a value is needed for, in order."""
        return (self.x, self.y) if self.x is not None else self.quantities


class Range(FileSchema):
    """Inclusive range of a quantity over which a criterion is defined.

    Parameters
    ----------
    min, max : float, optional
        Bounds in the quantity's unit; at least one.
    """

    min: FiniteFloat | None = None
    max: FiniteFloat | None = None

    @model_validator(mode="after")
    def _bounds(self) -> Range:
        if self.min is None and self.max is None:
            raise ValueError("give min, max or both")
        if self.min is not None and self.max is not None and self.min >= self.max:
            raise ValueError(f"min {self.min} must be below max {self.max}")
        return self

    def contains(self, value: float) -> bool:
        """Whether ``value`` lies in the range (bounds included)."""
        return (self.min is None or value >= self.min) and (self.max is None or value <= self.max)


class Limit(FileSchema):
    """One scalar limit of a Level boundary.

    Parameters
    ----------
    min, max : float, optional
        The better side is ``value >= min``, ``value <= max``, or both (a range, ``min < max``);
        at least one is given.
    status : {"sourced", "provisional", "illustrative"}
        Status of the number or numbers.
    note : str, optional
        Where the number comes from, e.g. the figure it was read in.
    """

    min: FiniteFloat | None = None
    max: FiniteFloat | None = None
    status: Status
    note: str | None = None

    @model_validator(mode="after")
    def _bounds(self) -> Limit:
        if self.min is None and self.max is None:
            raise ValueError("give min, max or both")
        if self.min is not None and self.max is not None and self.min >= self.max:
            raise ValueError(f"min {self.min:g} must be below max {self.max:g}")
        return self

    @property
    def bounds(self) -> dict[str, float]:
        """The given bounds by side, ``"min"`` and ``"max"``."""
        return {
            side: bound for side in ("min", "max") if (bound := getattr(self, side)) is not None
        }

    def signed_distance(self, value: float, scale: Limit | None = None) -> float:
        """Distance of ``value`` from the limit, positive on the better side.

        Parameters
        ----------
        value : float
            The value, in the quantity's unit.
        scale : Limit, optional
            When given, the distance to each bound is divided by the magnitude of ``scale``'s bound
            on the same side (by 1 when that bound is 0 or absent).

        Returns
        -------
        float
            The smaller of the distances to the bounds (one bound, or both of a range).
        """
        divisors = scale.bounds if scale is not None else {}
        return min(
            (value - bound if side == "min" else bound - value)
            / (abs(divisors.get(side, 0.0)) or 1.0)
            for side, bound in self.bounds.items()
        )


class Limits(FileSchema):
    """Scalar Level boundaries: every limit of a boundary must hold.

    Parameters
    ----------
    level_1_2 : dict of str to Limit
        Limits of the Level 1 region, by quantity.
    level_2_3 : dict of str to Limit
        Limits of the Level 1 ∪ 2 region; empty when the Level 2/3 boundary is not encoded.
    level_3 : dict of str to Limit
        Limits of the Level 1 ∪ 2 ∪ 3 region (a point outside is worse than Level 3); empty when
        not encoded. They may limit quantities that the better Levels do not (the phugoid's
        Level 3 reads the time to double); nesting is checked for the shared quantities only.
    """

    level_1_2: dict[Quantity, Limit] = Field(min_length=1)
    level_2_3: dict[Quantity, Limit] = {}
    level_3: dict[Quantity, Limit] = {}

    @field_validator("level_2_3")
    @classmethod
    def _level_1_inside_level_2(cls, value: dict[str, Limit], info: ValidationInfo):
        level_1 = info.data.get("level_1_2")
        if level_1 is not None:
            _check_nested(value, level_1, "2", "1", shared_only=False)
        return value

    @field_validator("level_3")
    @classmethod
    def _level_2_inside_level_3(cls, value: dict[str, Limit], info: ValidationInfo):
        if "level_2_3" not in info.data:
            return value
        if value and not info.data["level_2_3"]:
            raise ValueError("Level 3 limits need a Level 2/3 boundary (level_2_3)")
        _check_nested(value, info.data["level_2_3"], "3", "2", shared_only=True)
        return value

    @property
    def statuses(self) -> list[str]:
        """Statuses of every limit."""
        return [
            limit.status
            for boundary in (self.level_1_2, self.level_2_3, self.level_3)
            for limit in boundary.values()
        ]

    def distances(self, values: Mapping[str, float]) -> Distances:
        """Membership and signed distances for both boundaries, and Level 3 membership.

        A boundary's signed distance is the smallest over its limits of the distance to each
        bound divided by the Level-1 bound of that quantity and side (by 1 when that bound is 0).
        """

        def distance(boundary: dict[str, Limit]) -> float:
            return min(
                limit.signed_distance(values[q], self.level_1_2[q]) for q, limit in boundary.items()
            )

        s_1 = distance(self.level_1_2)
        if not self.level_2_3:
            return Distances(s_1 >= 0, s_1)
        s_2 = distance(self.level_2_3)
        in_level_3 = (
            all(limit.signed_distance(values[q]) >= 0 for q, limit in self.level_3.items())
            if self.level_3
            else None
        )
        return Distances(s_1 >= 0, s_1, s_2 >= 0, s_2, in_level_3)

    @property
    def quantities(self) -> set[str]:
        """Quantities that the limits read."""
        return set(self.level_1_2) | set(self.level_2_3) | set(self.level_3)


def _check_nested(
    limits: dict[str, Limit],
    better: dict[str, Limit],
    level: str,
    better_level: str,
    *,
    shared_only: bool,
) -> None:
    """Refuse Level ``level`` limits whose region does not contain the Level ``better_level`` one.

    Every bound of a limit needs a bound on the same side in ``better`` that is at least as
    strict. Quantities absent from ``better`` are refused unless ``shared_only``.
    """
    inside = f"the Level {better_level} region must lie inside the Level {level} region"
    for quantity, limit in limits.items():
        strict = better.get(quantity)
        if strict is None:
            if shared_only:
                continue
            raise ValueError(
                f"{quantity} is limited for Level {level} but not for Level {better_level}; "
                f"{inside}"
            )
        for side, bound in limit.bounds.items():
            strict_bound = strict.bounds.get(side)
            if strict_bound is None:
                raise ValueError(
                    f"{quantity}: the Level {level} limit has a {side} and the Level "
                    f"{better_level} limit has none; {inside}"
                )
            if (bound > strict_bound) if side == "min" else (bound < strict_bound):
                raise ValueError(
                    f"{quantity}: Level {level} {side} {bound:g} is stricter than the Level "
                    f"{better_level} {side} {strict_bound:g}; {inside}"
                )


class Boundary(FileSchema):
    """A chart boundary: polyline vertices ``(x, y)``.

    Parameters
    ----------
    status : {"sourced", "provisional", "illustrative"}
        Status of this boundary.
    note : str, optional
        Where the vertices come from, e.g. the figure they were digitised from.
    points : tuple of (float, float)
        Vertices in chart units. On ``better: above`` charts ``x`` increases strictly; on
        ``better: below`` charts ``y`` never falls and ``x`` increases where ``y`` stays level
        (a digitised near-vertical edge may wander in ``x``).
    """

    status: Status
    note: str | None = None
    points: tuple[tuple[FiniteFloat, FiniteFloat], ...] = Field(min_length=2)


def _check_monotone(points: tuple[tuple[float, float], ...], better: str) -> None:
    """Refuse vertices that do not run the way a ``better`` chart's boundary must."""
    for i, ((x_0, y_0), (x_1, y_1)) in enumerate(itertools.pairwise(points)):
        if better == "above" and x_1 <= x_0:
            raise ValueError(
                f"x must increase strictly along the boundary: vertex {i} x = {x_0:g}, "
                f"vertex {i + 1} x = {x_1:g}"
            )
        if better == "below" and y_1 < y_0:
            raise ValueError(
                f"y must not fall along a better: below boundary: vertex {i} y = {y_0:g}, "
                f"vertex {i + 1} y = {y_1:g}"
            )
        if better == "below" and y_1 == y_0 and x_1 <= x_0:
            raise ValueError(
                f"x must increase where the boundary runs level: vertex {i} x = {x_0:g}, "
                f"vertex {i + 1} x = {x_1:g}"
            )


class _Plane(FileSchema):
    """Level regions of a point ``(x, y)``: what charts and s-plane regions share.

    ``x_range`` and ``y_range`` are the figure's extents; their spans scale the distances of the
    design margin. Subclasses give ``level_1_2``, ``level_2_3`` (optional) and :meth:`region`.
    """

    x_range: tuple[FiniteFloat, FiniteFloat]
    y_range: tuple[FiniteFloat, FiniteFloat]

    @field_validator("x_range", "y_range")
    @classmethod
    def _increasing(cls, extent: tuple[float, float]):
        if extent[1] <= extent[0]:
            raise ValueError(f"range must increase, got {list(extent)}")
        return extent

    @property
    def spans(self) -> np.ndarray:
        """Figure spans ``(x, y)`` in its units."""
        return np.array([self.x_range[1] - self.x_range[0], self.y_range[1] - self.y_range[0]])

    @property
    def statuses(self) -> list[str]:
        """Statuses of every boundary."""
        return [b.status for b in (self.level_1_2, self.level_2_3) if b is not None]

    def region(self, boundary: Boundary) -> Region:
        """The region of ``boundary`` (given by the subclass)."""
        raise NotImplementedError

    def _check_nested(self) -> None:
        if self.level_2_3 is not None:
            _check_inside(self.region(self.level_1_2), self.region(self.level_2_3))

    def inside(self, boundary: Boundary, x, y) -> np.ndarray:
        """Whether each point ``(x, y)`` lies in the region of ``boundary`` (edge included)."""
        return self.region(boundary).contains(x, y)

    def distances(self, x: float, y: float) -> Distances:
        """Membership and signed distances (in figure spans) of ``(x, y)`` for both boundaries."""
        inside_1, s_1 = self.region(self.level_1_2).signed_distance(x, y)
        if self.level_2_3 is None:
            return Distances(bool(inside_1), float(s_1))
        inside_2, s_2 = self.region(self.level_2_3).signed_distance(x, y)
        return Distances(bool(inside_1), float(s_1), bool(inside_2), float(s_2))


class Chart(_Plane):
    """Level boundaries on a two-dimensional chart.

    Parameters
    ----------
    better : {"below", "above"}
        ``"below"`` (phase delay): a boundary's edge runs down from its first vertex and to the
        right from its last, and the region is below and to the right of it; ``"above"``
        (quickness): the edge runs left and right, held level, and the region is above it.
    x_range, y_range : (float, float)
        Chart extents in chart units; their spans scale the distances of the design margin.
    level_1_2 : Boundary
        Level 1/2 boundary.
    level_2_3 : Boundary, optional
        Level 2/3 boundary; ``None`` when not encoded.
    """

    better: Literal["below", "above"]
    level_1_2: Boundary
    level_2_3: Boundary | None = None

    @model_validator(mode="after")
    def _boundaries_fit(self) -> Chart:
        for name in ("level_1_2", "level_2_3"):
            boundary = getattr(self, name)
            if boundary is not None:
                try:
                    _check_monotone(boundary.points, self.better)
                except ValueError as exc:
                    raise ValueError(f"{name}: {exc}") from None
        self._check_nested()
        return self

    def region(self, boundary: Boundary) -> Region:
        """The region of ``boundary``, distances in chart spans."""
        below = self.better == "below"
        return Region(
            np.asarray(boundary.points, dtype=float),
            start_direction=(0.0, -1.0) if below else (-1.0, 0.0),
            end_direction=(1.0, 0.0),
            side="right" if below else "left",
            scale=tuple(self.spans),
        )


class RegionBoundary(Boundary):
    """A region boundary: a polyline whose ends run on along its end segments.

    Parameters
    ----------
    side : {"right", "left"}
        Which side of the direction of travel along the vertices the better Level lies on.
    """

    side: Literal["right", "left"]


class PlaneRegions(_Plane):
    """Level regions of a plane, e.g. the s-plane of a mode (``x = sigma``, ``y = omega_d``).

    Each boundary is a polyline extended at both ends along its end segments; its region is the
    side ``side`` of it.

    Parameters
    ----------
    x_range, y_range : (float, float)
        Extents of the figure; their spans scale the distances of the design margin.
    level_1_2 : RegionBoundary
        Level 1/2 boundary.
    level_2_3 : RegionBoundary, optional
        Level 2/3 boundary; ``None`` when not encoded.
    """

    level_1_2: RegionBoundary
    level_2_3: RegionBoundary | None = None

    @model_validator(mode="after")
    def _nested(self) -> PlaneRegions:
        self._check_nested()
        return self

    def region(self, boundary: RegionBoundary) -> Region:
        """The region of ``boundary``, distances in figure spans."""
        points = np.asarray(boundary.points, dtype=float)
        return Region(
            points,
            start_direction=tuple(points[0] - points[1]),
            end_direction=tuple(points[-1] - points[-2]),
            side=boundary.side,
            scale=tuple(self.spans),
        )


# Digitised Level 1/2 and Level 2/3 lines drawn on one chart may cross by the digitising error
# where both leave the chart (chart spans; about 0.004 s of 0.4 s of phase delay).
_NESTING_TOLERANCE = 0.01


def _check_inside(level_1: Region, level_2: Region) -> None:
    """Refuse a Level 2/3 boundary whose region does not contain the Level 1 region.

    Every vertex of the Level 1/2 boundary must lie in the Level 2 region, and no vertex of the
    Level 2/3 boundary inside the Level 1 region, each within :data:`_NESTING_TOLERANCE`.
    """
    inside = "the Level 1 region must lie inside the Level 2 region"
    for name, region, other, want in (
        ("level_1_2", level_2, level_1, True),
        ("level_2_3", level_1, level_2, False),
    ):
        x, y = np.asarray(other.points, dtype=float).T
        found, distance = region.signed_distance(x, y)
        bad = (found != want) & (np.abs(distance) > _NESTING_TOLERANCE)
        if bad.any():
            i = int(np.argmax(bad))
            where = "outside the Level 2" if want else "inside the Level 1"
            raise ValueError(
                f"{name} vertex {i} ({x[i]:g}, {y[i]:g}) lies {where} region; {inside}"
            )


class Table(FileSchema):
    """Threshold limits per row.

    Parameters
    ----------
    row_key : str
        What selects a row, e.g. ``"agility"``.
    rows : dict of str to Limits
        Limits per row.
    """

    row_key: Quantity
    rows: dict[str, Limits] = Field(min_length=1)

    @property
    def statuses(self) -> list[str]:
        """Statuses of every limit of every row."""
        return [status for limits in self.rows.values() for status in limits.statuses]

    @property
    def quantities(self) -> set[str]:
        """Quantities that the limits read."""
        return set().union(*(limits.quantities for limits in self.rows.values()))


class Criterion(FileSchema):
    """One predicted-HQ criterion.

    Parameters
    ----------
    id : str
        Dotted identifier, e.g. ``"ads33e.bandwidth.pitch.hover.other_mte"``.
    title : str
        Human-readable name.
    document : str
        Key of the cited document in the file's ``documents``.
    section : str, optional
        Paragraph or figure of that document.
    source : str
        Where the numbers were taken from (reference file and section).
    status : {"sourced", "provisional", "illustrative"}
        The weakest status of the criterion's boundaries.
    status_note : str
        What the status rests on.
    axis : {"pitch", "roll", "yaw", "heave"}
        Controlled axis.
    flight_phase : {"hover_low_speed", "forward_flight"}
        Flight phase the criterion applies to.
    mte : {"tracking", "all_other", "any"}
        Mission-task-element class: target acquisition and tracking, all other MTEs, or any.
    categories : tuple of {"A", "B", "C"}
        MIL-F-8785C flight phase categories the criterion applies to (A: rapid manoeuvring and
        precision tracking, B: gradual manoeuvres, C: terminal); empty for criteria that are not
        split by category.
    kind : {"chart", "region", "threshold", "table"}
        Which of ``chart``, ``region``, ``limits`` or ``table`` holds the boundaries.
    metric : Metric
        Quantities read.
    applies_when : dict of str to Range
        Ranges of input quantities outside which the criterion gives no Level.
    chart, region, limits, table : optional
        The boundaries, the one named by ``kind``.
    """

    id: str = Field(pattern=r"^[a-z0-9_-]+(\.[a-z0-9_-]+)+$")
    title: NonBlank
    document: NonBlank
    section: str | None = None
    source: NonBlank
    status: Status
    status_note: NonBlank
    axis: Literal["pitch", "roll", "yaw", "heave"]
    flight_phase: Literal["hover_low_speed", "forward_flight"]
    mte: Literal["tracking", "all_other", "any"]
    categories: tuple[Literal["A", "B", "C"], ...] = ()
    kind: Literal["chart", "region", "threshold", "table"]
    metric: Metric
    applies_when: dict[Quantity, Range] = {}
    chart: Chart | None = None
    region: PlaneRegions | None = None
    limits: Limits | None = None
    table: Table | None = None

    @field_validator("categories")
    @classmethod
    def _unique_categories(cls, categories: tuple[str, ...]):
        if len(set(categories)) != len(categories):
            raise ValueError(f"categories repeat: {list(categories)}")
        return categories

    @model_validator(mode="after")
    def _consistent(self) -> Criterion:
        for kind, block in _BLOCKS.items():
            if (getattr(self, block) is not None) != (kind == self.kind):
                verb = "needs" if kind == self.kind else "must not have"
                raise ValueError(f"kind {self.kind!r} {verb} a {block!r} block")
        if (self.kind in _PLANAR) != (self.metric.x is not None):
            shape = "x and y" if self.kind in _PLANAR else "quantities"
            raise ValueError(f"metric: kind {self.kind!r} needs {shape}")
        inputs = set(self.metric.inputs)
        used = set(self.applies_when)
        if self.kind not in _PLANAR:
            used |= self.boundaries.quantities
        if used - inputs:
            raise ValueError(f"quantities {sorted(used - inputs)} are not metric inputs")
        if self.kind not in _PLANAR and inputs - used:
            raise ValueError(f"metric quantities {sorted(inputs - used)} are not limited")
        weakest = min(self.boundaries.statuses, key=_STATUS_STRENGTH.get)
        if self.status != weakest:
            raise ValueError(
                f"status {self.status!r} must be the weakest status of its boundaries ({weakest!r})"
            )
        return self

    @property
    def plane(self) -> Chart | PlaneRegions | None:
        """The Level regions of a point ``(x, y)`` (chart and region kinds), else None."""
        return self.chart if self.chart is not None else self.region

    @property
    def boundaries(self) -> Chart | PlaneRegions | Limits | Table:
        """The block named by ``kind``: ``chart``, ``limits`` or ``table``."""
        return getattr(self, _BLOCKS[self.kind])

    @property
    def inputs(self) -> tuple[str, ...]:
        """Quantities that :func:`evaluate` needs a value for."""
        return self.metric.inputs


class CriteriaLibrary(FileSchema):
    """A versioned criteria file, or several merged by :func:`load_criteria`.

    Parameters
    ----------
    schema_version : int
        Format version (1).
    document : str
        Key of the main document in ``documents``.
    documents : dict of str to str
        Cited documents: key to full reference.
    criteria : tuple of Criterion
        The criteria, with unique ids.
    """

    schema_version: Literal[1]
    document: NonBlank
    documents: dict[str, NonBlank] = Field(min_length=1)
    criteria: tuple[Criterion, ...] = Field(min_length=1)
    _files: tuple[Path, ...] = PrivateAttr(default=())
    _origins: dict[str, Path] = PrivateAttr(default_factory=dict)

    @field_validator("documents")
    @classmethod
    def _main_document_cited(cls, documents: dict[str, str], info: ValidationInfo):
        document = info.data.get("document")
        if document is not None and document not in documents:
            raise ValueError(f"the main document {document!r} is not listed")
        return documents

    @field_validator("criteria")
    @classmethod
    def _unique_and_cited(cls, criteria: tuple[Criterion, ...], info: ValidationInfo):
        documents = info.data.get("documents", {})
        seen: set[str] = set()
        for index, criterion in enumerate(criteria):
            if criterion.id in seen:
                raise ValueError(f"criterion {index}: id {criterion.id!r} repeats")
            seen.add(criterion.id)
            if documents and criterion.document not in documents:
                raise ValueError(
                    f"criterion {index} ({criterion.id}): document {criterion.document!r} is not "
                    f"in documents {sorted(documents)}"
                )
        return criteria

    @property
    def files(self) -> tuple[Path, ...]:
        """The criteria files read by :func:`load_criteria`, in order; empty when built in code."""
        return self._files

    @property
    def ids(self) -> tuple[str, ...]:
        """Criterion ids in file order."""
        return tuple(c.id for c in self.criteria)

    def origin(self, criterion_id: str) -> Path | None:
        """The file the criterion ``criterion_id`` was read from (None when built in code)."""
        return self._origins.get(criterion_id)

    def get(self, criterion_id: str) -> Criterion:
        """The criterion with id ``criterion_id``.

        Raises
        ------
        InputError
            When the id is unknown, listing close ids.
        """
        return find_by_id(self.criteria, criterion_id, "criterion")


def load_criteria(
    paths: str | os.PathLike | Sequence[str | os.PathLike] | None = None,
    *,
    overrides: Sequence[str | os.PathLike] = (),
) -> CriteriaLibrary:
    """Read and validate one criteria file, or several into one library, then the user's files.

    Parameters
    ----------
    paths : path-like or sequence of path-like, optional
        One file, or several in order; by default the bundled criteria set, the ``requirements/``
        files :data:`REQUIREMENTS_FILES` (ADS-33E-PRF, MIL-F-8785C, then the applicant assumptions).
        A criterion id may appear in one of them only.
    overrides : sequence of path-like
        Criteria files read after ``paths``, in order (a plan's ``criteria:``, ``hqcert assess
        --criteria``): a criterion whose id is already known replaces it, a new id is added.

    Returns
    -------
    CriteriaLibrary
        The validated criteria, of every file in file order (a replaced criterion keeps its
        place), with ``files`` the files read and ``origin(id)`` the file each criterion came
        from. For several files ``documents`` is the union of the files' documents and
        ``document`` the main document of the first file.

    Raises
    ------
    InputError
        When a file is missing or malformed, when a criterion id repeats across ``paths``, or when
        two files cite the same document key with different texts, naming the file and the field.
    """
    if paths is None:
        files = [data_dir("requirements") / name for name in REQUIREMENTS_FILES]
    elif isinstance(paths, (str, os.PathLike)):
        files = [Path(paths)]
    else:
        files = [Path(p) for p in paths]
    if not files:
        raise InputError("no criteria files given")
    extra = [Path(p) for p in overrides]
    libraries = [validate(CriteriaLibrary, read_yaml(file), file=file) for file in files + extra]
    if len(libraries) == 1:
        library = libraries[0]
        origins = dict.fromkeys(library.ids, files[0])
    else:
        library, origins = _merge(files + extra, libraries, replaceable=len(files))
    library._files = tuple(files + extra)
    library._origins = origins
    return library


def _merge(
    files: list[Path], libraries: list[CriteriaLibrary], *, replaceable: int
) -> tuple[CriteriaLibrary, dict[str, Path]]:
    """One library of the criteria of ``libraries`` (read from ``files``) and the file of each
    criterion. Ids are unique across the first ``replaceable`` files; a later file replaces a
    criterion of the same id."""
    origins: dict[str, Path] = {}
    merged: dict[str, Criterion] = {}
    document_files: dict[str, Path] = {}
    documents: dict[str, str] = {}
    for position, (file, library) in enumerate(zip(files, libraries, strict=True)):
        for key, text in library.documents.items():
            if documents.setdefault(key, text) != text:
                raise InputError(
                    f"document {key!r} is cited with a different text in {document_files[key]}",
                    file=file,
                    field=f"documents.{key}",
                )
            document_files.setdefault(key, file)
        for index, criterion in enumerate(library.criteria):
            if criterion.id in origins and position < replaceable:
                raise InputError(
                    f"criterion id {criterion.id!r} is already defined in {origins[criterion.id]}",
                    file=file,
                    field=f"criteria.{index}.id",
                )
            origins[criterion.id] = file
            merged[criterion.id] = criterion
    library = CriteriaLibrary(
        schema_version=1,
        document=libraries[0].document,
        documents=documents,
        criteria=tuple(merged.values()),
    )
    return library, origins


@dataclass(frozen=True)
class LevelResult:
    """The predicted Level of one criterion.

    Parameters
    ----------
    criterion_id : str
        The criterion.
    level : {1, 2, 3} or None
        Predicted Level; 3 means beyond the Level 2/3 boundary (and inside the Level 3 limits
        when they are encoded). ``None`` when undefined or worse than Level 3 (see ``reason``).
    margin_pct : float or None
        Design margin [%]: 0 on the Level 1/2 boundary, −100 on the Level 2/3 boundary, positive
        inside Level 1 (see :class:`Distances`); ``None`` for an undefined input or a value outside
        ``applies_when``, where the two boundaries coincide, and for an infinite distance.
    status : str
        The criterion's status.
    status_note : str
        What the status rests on.
    values : dict of str to float or None
        The input values used.
    reason : str or None
        Why ``level`` is ``None``.
    row : str or None
        The table row used (table criteria).
    """

    criterion_id: str
    level: int | None
    margin_pct: float | None
    status: str
    status_note: str
    values: dict[str, float | None]
    reason: str | None = None
    row: str | None = None

    @property
    def caveat(self) -> str | None:
        """Text that a report must show next to the result; ``None`` for sourced criteria."""
        return _CAVEATS.get(self.status)


def check_admissible(criterion: Criterion, strict: bool) -> None:
    """Refuse a criterion that is not sourced in a strict run.

    Parameters
    ----------
    criterion : Criterion
        The criterion.
    strict : bool
        Whether the run accepts sourced criteria only.

    Raises
    ------
    InputError
        When ``strict`` and the criterion's status is not ``"sourced"``.
    """
    if strict and criterion.status != "sourced":
        article = "an" if criterion.status == "illustrative" else "a"
        raise InputError(
            f"criterion {criterion.id} rests on {article} {criterion.status} boundary; "
            "strict runs refuse it"
        )


def evaluate(
    criterion: Criterion, values: Mapping[str, float | None], *, row: str | None = None
) -> LevelResult:
    """Predicted Level and design margin of ``values`` against ``criterion``.

    Parameters
    ----------
    criterion : Criterion
        The criterion.
    values : mapping of str to float or None
        Input values by quantity name (units in the names, see ``criterion.inputs``); ``None``
        or NaN marks an undefined metric. An infinite value is a value for threshold and table
        criteria (e.g. the time to double of a mode that does not grow) and undefined on a chart.
    row : str, optional
        Table row (e.g. the agility level); required for table criteria only.

    Returns
    -------
    LevelResult
        Level 1, 2 or 3 (that of :func:`levels` for this one point) with the margin, or
        ``level=None`` with the reason: an undefined input, a value outside ``applies_when``, a
        point worse than the lowest encoded boundary, or a point outside the Level 3 limits
        (worse than Level 3).

    Raises
    ------
    InputError
        When an input is missing or the row is missing, unknown or not applicable.
    """
    limits = row_limits(criterion, row)
    missing = [q for q in criterion.inputs if q not in values]
    if missing:
        raise InputError(f"criterion {criterion.id} needs values for {missing}")
    used = {q: values[q] for q in criterion.inputs}

    def result(level, margin, reason=None):
        return LevelResult(
            criterion.id, level, margin, criterion.status, criterion.status_note, used, reason, row
        )

    undefined = [
        q
        for q, v in used.items()
        if v is None or math.isnan(v) or (criterion.plane is not None and math.isinf(v))
    ]
    if undefined:
        return result(None, None, f"input undefined: {', '.join(undefined)}")
    for quantity, extent in criterion.applies_when.items():
        if not extent.contains(used[quantity]):
            outside = f"{quantity} = {used[quantity]:g}, encoded for {_range_text(extent)}"
            return result(None, None, f"outside the criterion's range: {outside}")
    if criterion.plane is not None:
        where = criterion.plane.distances(used[criterion.metric.x], used[criterion.metric.y])
    else:
        where = limits.distances(used)
    # the Level is that of :func:`levels` (one reading of the boundaries); ``where`` the margin
    code = int(
        levels(criterion, {q: np.array([v], dtype=float) for q, v in used.items()}, row=row)[0]
    )
    if code in (1, 2, 3):
        return result(code, where.margin_pct)
    reason = (
        "not Level 1; Level 2/3 boundary not encoded"
        if where.in_level_1_2 is None
        else "worse than Level 3: outside the Level 3 limits"
    )
    return result(None, where.margin_pct, reason)


def row_limits(criterion: Criterion, row: str | None = None) -> Limits | None:
    """The limits of a table row (``criterion.limits`` for other kinds; None for a chart).

    Raises
    ------
    InputError
        For a row of a criterion that is not a table, or a missing or unknown table row.
    """
    table = criterion.table
    if table is None:
        if row is not None:
            raise InputError(f"criterion {criterion.id} is not a table; it takes no row")
        return criterion.limits
    if row not in table.rows:
        given = "no row given" if row is None else f"unknown row {row!r}"
        raise InputError(
            f"criterion {criterion.id}: {given}; {table.row_key} is one of {list(table.rows)}"
        )
    return table.rows[row]


def _range_text(extent: Range) -> str:
    """``"≥ a"``, ``"≤ b"`` or ``"a to b"``."""
    if extent.max is None:
        return f"≥ {extent.min:g}"
    if extent.min is None:
        return f"≤ {extent.max:g}"
    return f"{extent.min:g} to {extent.max:g}"


def levels(
    criterion: Criterion, values: Mapping[str, np.ndarray], *, row: str | None = None
) -> np.ndarray:
    """Levels of many points at once (the Monte Carlo form of :func:`evaluate`, no margins).

    Parameters
    ----------
    criterion : Criterion
    values : mapping of str to array_like
        One array per input quantity, all of the same shape; NaN marks an undefined metric.
    row : str, optional
        Table row, as for :func:`evaluate`.

    Returns
    -------
    numpy.ndarray of int8
        1, 2 or 3; :data:`LEVEL_WORSE` (4) where :func:`evaluate` gives no Level because the
        point is worse than the lowest encoded boundary or outside the Level 3 limits;
        :data:`LEVEL_UNDEFINED` (0) for an undefined input or a point outside ``applies_when``.
    """
    limits = row_limits(criterion, row)
    missing = [q for q in criterion.inputs if q not in values]
    if missing:
        raise InputError(f"criterion {criterion.id} needs values for {missing}")
    used = {q: np.asarray(values[q], dtype=float) for q in criterion.inputs}
    shape = np.broadcast_shapes(*(v.shape for v in used.values()))
    undefined = np.zeros(shape, dtype=bool)
    for v in used.values():
        undefined |= np.isnan(v) | (criterion.plane is not None and np.isinf(v))
    for quantity, extent in criterion.applies_when.items():
        v = used[quantity]
        if extent.min is not None:
            undefined |= v < extent.min
        if extent.max is not None:
            undefined |= v > extent.max
    with np.errstate(invalid="ignore"):
        if criterion.plane is not None:
            chart = criterion.plane
            x, y = used[criterion.metric.x], used[criterion.metric.y]

            def inside(boundary: Boundary | None):
                if boundary is None:
                    return None
                return chart.inside(boundary, x, y) & np.isfinite(x) & np.isfinite(y)

            in_1, in_12, in_3 = inside(chart.level_1_2), inside(chart.level_2_3), None
        else:

            def inside(boundary: dict[str, Limit]):
                if not boundary:
                    return None
                ok = np.ones(shape, dtype=bool)
                for q, limit in boundary.items():
                    if limit.min is not None:
                        ok &= used[q] >= limit.min
                    if limit.max is not None:
                        ok &= used[q] <= limit.max
                return ok

            in_1, in_12, in_3 = (
                inside(limits.level_1_2),
                inside(limits.level_2_3),
                inside(limits.level_3),
            )
    out = np.full(shape, LEVEL_WORSE, dtype=np.int8)
    if in_12 is not None:
        level_3 = np.full(shape, True) if in_3 is None else in_3
        out[~in_12 & level_3] = 3
        out[in_12] = 2
    out[in_1] = 1
    out[undefined] = LEVEL_UNDEFINED
    return out
