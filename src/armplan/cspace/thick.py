"""Thick links by Minkowski sum: a capsule link of radius r meets an obstacle exactly when the
zero-thickness link meets the obstacle grown by a disk of radius r, so the analytic C-space of
the grown obstacles is the thick-link C-space, without coal.

The growth is exact: a point becomes a disk of radius r; a segment the rectangle of half-width
r along it plus a disk at each end; a polygon (or a solid's section in the arm's plane)
itself, plus that for each of its edges — every point within r of a region lies in it or
within r of its boundary; a disk of radius R one of radius R + r.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from ..collision.obstacles import Obstacle, Polygon, Sphere
from ..errors import InvalidArgumentError
from ..pose import Pose
from .section import Disk, planar_shape

__all__ = ["grow_obstacles"]


def _band(a: NDArray[np.float64], b: NDArray[np.float64], r: float, name: str) -> list[Obstacle]:
    """The rectangle of half-width r along the segment a→b (none if it has no length)."""
    length = float(np.linalg.norm(b - a))
    if length <= 1e-12:
        return []
    n = r * np.array([a[1] - b[1], b[0] - a[0]]) / length
    return [Polygon(vertices=np.array([a + n, b + n, b - n, a - n]), name=name)]


def _disk(c: NDArray[np.float64], r: float, name: str) -> Sphere:
    return Sphere(radius=r, pose=Pose(np.array([c[0], c[1], 0.0])), name=name)


def grow_obstacles(
    obstacles: Sequence[Obstacle], frames: dict[str, Pose], radius: float
) -> list[Obstacle]:
    """Obstacles in the base frame's plane (polygons and spheres centred on it, whose sections
    are disks) whose union is ``obstacles`` grown by ``radius`` [m] > 0."""
    if not math.isfinite(radius) or radius <= 0:
        raise InvalidArgumentError(f"radius must be > 0 m, got {radius}")
    out: list[Obstacle] = []
    for obstacle in obstacles:
        name = f"{obstacle.name}+r"
        shape = planar_shape(obstacle, frames.get(obstacle.frame, Pose.identity()))
        if isinstance(shape, Disk):
            out.append(_disk(shape.centre, shape.radius + radius, name))
        elif isinstance(shape, np.ndarray):
            out.append(_disk(shape, radius, name))
        else:
            if len(shape) >= 3:
                out.append(Polygon(vertices=np.array([a for a, _ in shape]), name=name))
            ends = np.unique(np.array([v for edge in shape for v in edge]).reshape(-1, 2), axis=0)
            out.extend(_disk(v, radius, name) for v in ends)
            for a, b in shape:
                out.extend(_band(a, b, radius, name))
    return out
