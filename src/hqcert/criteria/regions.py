"""Regions of a plane bounded by a polyline extended by two rays, for many points at once.

A Level boundary of a criterion chart, or of an s-plane region, is a polyline whose ends run on
as rays: on a bandwidth chart straight down from the first vertex and to the right from the last,
on a quickness chart to the left and to the right, in the s-plane along the end segments. The
infinite curve cuts the plane in two; the region is the side to the ``right`` or ``left`` of the
direction of travel along the vertices. Membership and distances are computed in coordinates
divided by ``scale`` (the chart spans), for arrays of points; the edge belongs to the region.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# Length of the rays that close a region, in scaled units (far beyond any chart).
RAY_LENGTH = 1e6
# Points this close to the edge (scaled units) belong to the region.
EDGE_TOLERANCE = 1e-9
_ARC_STEP_RAD = np.deg2rad(5.0)


@dataclass(frozen=True)
class Region:
    """The side of an infinite polyline.

    Parameters
    ----------
    points : numpy.ndarray
        ``(n, 2)`` vertices in chart units, ``n >= 2``.
    start_direction, end_direction : (float, float)
        Directions of the ray before the first vertex (pointing away from it) and of the ray
        after the last vertex, in chart units.
    side : {"right", "left"}
        Which side of the direction of travel the region lies on.
    scale : (float, float)
        Units of ``x`` and ``y`` in which distances are measured (the chart spans).
    """

    points: np.ndarray
    start_direction: tuple[float, float]
    end_direction: tuple[float, float]
    side: str
    scale: tuple[float, float] = (1.0, 1.0)

    def _scaled(self, x, y) -> np.ndarray:
        return np.stack(np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float)), -1) / (
            np.asarray(self.scale, float)
        )

    def _ray_ends(self) -> tuple[np.ndarray, np.ndarray]:
        curve = np.asarray(self.points, float) / np.asarray(self.scale, float)
        ends = []
        for vertex, direction in (
            (curve[0], self.start_direction),
            (curve[-1], self.end_direction),
        ):
            unit = np.asarray(direction, float) / np.asarray(self.scale, float)
            ends.append(vertex + RAY_LENGTH * unit / np.linalg.norm(unit))
        return ends[0], ends[1]

    def edges(self) -> tuple[np.ndarray, np.ndarray]:
        """Starts and ends of the edge segments (scaled): the rays (truncated) and the polyline."""
        curve = np.asarray(self.points, float) / np.asarray(self.scale, float)
        start_far, end_far = self._ray_ends()
        chain = np.vstack([start_far, curve, end_far])
        return chain[:-1], chain[1:]

    def polygon(self) -> np.ndarray:
        """The region as a closed polygon (scaled): the edge closed by an arc on its side."""
        curve = np.asarray(self.points, float) / np.asarray(self.scale, float)
        start_far, end_far = self._ray_ends()
        centre = curve.mean(axis=0)
        angle_end = np.arctan2(*(end_far - centre)[::-1])
        angle_start = np.arctan2(*(start_far - centre)[::-1])
        # the region is on the right of travel: close clockwise (angles falling), else
        # counter-clockwise
        sweep = (angle_end - angle_start) % (2 * np.pi)
        if self.side == "left":
            sweep = -((angle_start - angle_end) % (2 * np.pi))
        steps = max(2, int(np.ceil(abs(sweep) / _ARC_STEP_RAD)))
        angles = angle_end - np.linspace(0.0, sweep, steps + 1)
        arc = centre + 2 * RAY_LENGTH * np.column_stack([np.cos(angles), np.sin(angles)])
        return np.vstack([start_far, curve, end_far, arc])

    def distance(self, x, y) -> np.ndarray:
        """Distance of each point to the edge, in scaled units."""
        points = self._scaled(x, y)
        starts, ends = self.edges()
        steps = ends - starts
        rel = points[..., None, :] - starts
        t = np.clip(np.sum(rel * steps, -1) / np.sum(steps**2, -1), 0.0, 1.0)
        return np.min(np.linalg.norm(rel - t[..., None] * steps, axis=-1), axis=-1)

    def contains(self, x, y) -> np.ndarray:
        """Whether each point lies in the region (its edge included)."""
        points = self._scaled(x, y)
        polygon = self.polygon()
        a, b = polygon, np.roll(polygon, -1, axis=0)
        px, py = points[..., None, 0], points[..., None, 1]
        straddles = (a[:, 1] > py) != (b[:, 1] > py)
        with np.errstate(divide="ignore", invalid="ignore"):
            x_cross = a[:, 0] + (py - a[:, 1]) * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1])
        odd = np.sum(straddles & (px < x_cross), axis=-1) % 2 == 1
        return odd | (self.distance(x, y) <= EDGE_TOLERANCE)

    def signed_distance(self, x, y) -> tuple[np.ndarray, np.ndarray]:
        """Membership and distance to the edge, the distance positive inside."""
        inside = self.contains(x, y)
        distance = self.distance(x, y)
        return inside, np.where(inside, distance, -distance)
