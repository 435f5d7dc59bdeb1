"""Obstacles seen in the plane of a planar arm (z = 0 of the base frame): a point, the edges
of a segment, a polygon, or the section of a convex solid (box, convex mesh) by that plane, or
a disk — the section of a sphere, or of a cylinder or capsule whose axis is along z.

Out-of-plane geometry is sectioned like the rest, so the analytic and the sampled methods
see the same obstacles: a point off the plane is no obstacle (it used to be projected onto
the plane: a point 5 m above the arm blocked the analytic C-space only), a segment crossing
the plane is the crossing point, a polygon's prism counts where the plane passes through it."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..collision.obstacles import (
    Box,
    Capsule,
    ConvexMesh,
    Cylinder,
    Obstacle,
    Point,
    Polygon,
    Segment,
    Sphere,
)
from ..errors import InvalidArgumentError
from ..pose import Pose

__all__ = ["Disk", "Edges", "planar_shape", "plane_section"]

Edges = list[tuple[NDArray[np.float64], NDArray[np.float64]]]


@dataclass(frozen=True)
class Disk:
    """A closed disk in the plane: ``centre`` (2,) [m], ``radius`` [m] > 0."""

    centre: NDArray[np.float64]
    radius: float


def _round_section(obstacle: Sphere | Cylinder | Capsule, T: Pose) -> Disk | None:
    """The disk where the round solid placed at ``T`` meets z = 0 (None if it misses it or
    only touches it). Cylinders and capsules need their axis along z."""
    centre = T.position
    if isinstance(obstacle, Sphere):
        height = abs(float(centre[2]))
    else:
        axis = T.rotation[:, 2]
        if abs(abs(float(axis[2])) - 1.0) > 1e-9:
            raise InvalidArgumentError(
                f"the analytic C-space takes a {type(obstacle).__name__.lower()} only with its "
                "axis along the base z (its section is then a disk); use the sampled method"
            )
        beyond = abs(float(centre[2])) - obstacle.length / 2  # past the cylindrical part
        if isinstance(obstacle, Cylinder):
            return Disk(centre[:2].copy(), obstacle.radius) if beyond <= 0 else None
        height = max(0.0, beyond)
    if height >= obstacle.radius:
        return None
    return Disk(centre[:2].copy(), math.sqrt(obstacle.radius**2 - height**2))


def _corners(obstacle: Box | ConvexMesh) -> NDArray[np.float64]:
    if isinstance(obstacle, Box):
        h = np.array(obstacle.size) / 2
        return np.array(
            [[x, y, z] for x in (-h[0], h[0]) for y in (-h[1], h[1]) for z in (-h[2], h[2])]
        )
    return np.asarray(obstacle.vertices)


def plane_section(obstacle: Box | ConvexMesh, T: Pose) -> NDArray[np.float64] | None:
    """The convex polygon (k, 2) where the convex solid placed at ``T`` (base frame) meets the
    plane z = 0: the hull of the crossings of every vertex pair's segment, or None if it misses
    the plane or only touches it."""
    V = T.transform_points(_corners(obstacle))
    z = V[:, 2]
    pts = [V[i, :2] for i in range(len(V)) if abs(z[i]) < 1e-12]
    for i in range(len(V)):
        for j in range(i + 1, len(V)):
            if z[i] * z[j] < 0:
                t = z[i] / (z[i] - z[j])
                pts.append(V[i, :2] + t * (V[j, :2] - V[i, :2]))
    if len(pts) < 3:
        return None
    from scipy.spatial import ConvexHull, QhullError

    P = np.array(pts)
    try:
        hull = ConvexHull(P)
    except QhullError:
        return None  # degenerate (the solid only touches the plane)
    return P[hull.vertices]


IN_PLANE = 1e-12  # [m] a point this close to z = 0 lies in the arm's plane
PARALLEL_TOL = 1e-9  # a prism whose axis is this close to z (1 − |cos|) is parallel to it


def _segment_section(P: NDArray[np.float64]) -> NDArray[np.float64] | Edges:
    """A segment (2, 3) in the base frame meets the plane z = 0 in itself (lying in it), one
    point (crossing or touching it), or not at all."""
    (a, b), (za, zb) = P[:, :2], P[:, 2]
    if abs(za) < IN_PLANE and abs(zb) < IN_PLANE:
        return [(a, b)]
    if za * zb < 0:
        return a + za / (za - zb) * (b - a)
    for point, z in ((a, za), (b, zb)):
        if abs(z) < IN_PLANE:
            return point.copy()
    return []


def _prism_section(polygon: Polygon, T: Pose) -> Edges:
    """A polygon's prism (``height`` about its plane) parallel to the arm's plane: the polygon
    where the plane z = 0 passes through the prism, nothing where it passes above or below.
    A tilted prism's section is refused (it may fall apart into pieces): the sampled method
    takes it."""
    normal = T.rotation[:, 2]
    if abs(abs(float(normal[2])) - 1.0) > PARALLEL_TOL:
        raise InvalidArgumentError(
            f"polygon {polygon.name!r} is tilted against the arm's plane: the analytic C-space "
            "takes polygons parallel to it (use the sampled method)"
        )
    if abs(float(T.position[2])) > polygon.height / 2:
        return []
    v = T.transform_points(np.c_[polygon.vertices, np.zeros(len(polygon.vertices))])[:, :2]
    return [(v[i], v[(i + 1) % len(v)]) for i in range(len(v))]


def planar_shape(obstacle: Obstacle, frame_pose: Pose) -> NDArray[np.float64] | Edges | Disk:
    """The obstacle in the arm's plane (base frame), its frame at ``frame_pose``: a point (2,),
    its edges (a polygon's in order, closed; none if it misses the plane) or a disk."""
    T = frame_pose @ obstacle.pose
    if isinstance(obstacle, Point):
        p = T.transform_points(obstacle.position)
        return p[:2] if abs(float(p[2])) < IN_PLANE else []
    if isinstance(obstacle, Segment):
        return _segment_section(T.transform_points(obstacle.points))
    if isinstance(obstacle, Polygon):
        return _prism_section(obstacle, T)
    if isinstance(obstacle, Box | ConvexMesh):
        section = plane_section(obstacle, T)
        if section is None:
            return []  # does not reach the arm's plane
        return [(section[i], section[(i + 1) % len(section)]) for i in range(len(section))]
    if isinstance(obstacle, Sphere | Cylinder | Capsule):
        T = T @ obstacle.local_placement()
        if isinstance(obstacle, Sphere) and obstacle.radius == 0:
            return T.position[:2].copy() if abs(float(T.position[2])) < 1e-12 else []
        disk = _round_section(obstacle, T)
        return [] if disk is None else disk
    raise InvalidArgumentError(
        f"the analytic C-space handles point, segment, polygon, box, convex-mesh, sphere, "
        f"cylinder and capsule obstacles, not "
        f"{type(obstacle).__name__.lower()} (use the sampled method)"
    )
