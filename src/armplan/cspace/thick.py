"""Thick links by Minkowski sum: a capsule link of radius r meets an obstacle exactly when the
zero-thickness link meets the obstacle grown by a disk of radius r. Growing each convex piece
(a point, a segment, a convex polygon or a solid's section in the arm's plane) by the disk and
taking the analytic C-space of the grown pieces gives the thick-link C-space without coal.

The disk is replaced by a circumscribed regular polygon of ``sides`` sides, which contains it:
the grown pieces over-reach by at most ``r (1/cos(π/sides) - 1)`` (0.2 % of r for 48 sides).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray
from scipy.spatial import ConvexHull

from ..collision.obstacles import Box, ConvexMesh, Obstacle, Point, Polygon, Segment
from ..errors import InvalidArgumentError
from ..pose import Pose

__all__ = ["grow_obstacles"]


def _disk(r: float, sides: int) -> NDArray[np.float64]:
    R = r / math.cos(math.pi / sides)
    a = (np.arange(sides) + 0.5) * 2 * math.pi / sides
    return R * np.stack([np.cos(a), np.sin(a)], axis=1)


def _planar_pieces(obstacle: Obstacle, frame: Pose) -> list[NDArray[np.float64]]:
    """Convex point sets (k, 2) in the base frame's plane whose union is the obstacle."""
    from .section import plane_section

    T = frame @ obstacle.pose
    if isinstance(obstacle, Point):
        return [T.transform_points(obstacle.position)[None, :2]]
    if isinstance(obstacle, Segment):
        return [T.transform_points(obstacle.points)[:, :2]]
    if isinstance(obstacle, Polygon):
        return [T.transform_points(np.c_[p, np.zeros(len(p))])[:, :2] for p in obstacle.pieces()]
    if isinstance(obstacle, Box | ConvexMesh):
        section = plane_section(obstacle, T)
        return [] if section is None else [section]
    raise InvalidArgumentError(f"cannot grow a {type(obstacle).__name__.lower()} obstacle")


def grow_obstacles(
    obstacles: Sequence[Obstacle], frames: dict[str, Pose], radius: float, sides: int = 48
) -> list[Polygon]:
    """Convex polygons (base frame) covering each obstacle grown by ``radius`` [m]."""
    if not math.isfinite(radius) or radius <= 0:
        raise InvalidArgumentError(f"radius must be > 0 m, got {radius}")
    disk = _disk(radius, sides)
    out = []
    for obstacle in obstacles:
        frame = frames.get(obstacle.frame, Pose.identity())
        for piece in _planar_pieces(obstacle, frame):
            cloud = (piece[:, None, :] + disk[None, :, :]).reshape(-1, 2)
            hull = ConvexHull(cloud)
            out.append(Polygon(vertices=cloud[hull.vertices], name=f"{obstacle.name}+r"))
    return out
