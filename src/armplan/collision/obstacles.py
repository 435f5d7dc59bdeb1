"""World obstacles: shapes placed by a pose, in the base frame or in a named frame.

Each obstacle knows its coal shape and its placement relative to its own frame. Planar
scenes (the 2R arm) use points, segments and convex polygons in the plane z = 0: a point is a
sphere of radius 0, a segment a capsule of radius 0, a polygon a prism of ``height`` extruded
symmetrically about z = 0. Shapes of zero size are exact for coal's GJK distance and collision.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import coal
import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._checks import as_array, frozen, numeric
from ..errors import InvalidArgumentError
from ..pose import Pose

__all__ = [
    "Box",
    "Capsule",
    "ConvexMesh",
    "Cylinder",
    "Obstacle",
    "Point",
    "Polygon",
    "Segment",
    "Sphere",
    "is_convex",
    "polygon_check",
    "signed_area",
    "solid_check",
    "triangulate",
]

BASE = "base"


def _positive(value: float, name: str, allow_zero: bool = False) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise InvalidArgumentError(f"{name} must be a number [m], got {value!r}") from None
    if not np.isfinite(v) or v < 0 or (v == 0 and not allow_zero):
        bound = ">= 0" if allow_zero else "> 0"
        raise InvalidArgumentError(f"{name} must be finite and {bound} m, got {value}")
    return v


@dataclass(frozen=True)
class Obstacle:
    """Common fields: ``pose`` of the shape in ``frame`` ("base" or a named frame), a name."""

    pose: Pose = field(default_factory=Pose.identity)
    frame: str = BASE
    name: str = ""

    def shape(self) -> coal.CollisionGeometry:  # pragma: no cover - overridden
        raise TypeError(f"{type(self).__name__} has no shape")

    def local_placement(self) -> Pose:
        """Placement of the coal shape relative to ``pose`` (shapes centred differently)."""
        return Pose.identity()

    def parts(self) -> list[tuple[coal.CollisionGeometry, Pose]]:
        """The coal shapes making up the obstacle, each with its placement in ``frame``."""
        return [(self.shape(), self.pose @ self.local_placement())]


@dataclass(frozen=True)
class Box(Obstacle):
    size: tuple[float, float, float] = (0.1, 0.1, 0.1)

    def __post_init__(self) -> None:
        if isinstance(self.size, str) or not isinstance(self.size, Sequence | np.ndarray):
            raise InvalidArgumentError(f"box size needs 3 values [m], got {self.size!r}")
        object.__setattr__(self, "size", tuple(_positive(s, "box size") for s in self.size))
        if len(self.size) != 3:
            raise InvalidArgumentError(f"box size needs 3 values [m], got {self.size}")

    def shape(self) -> coal.CollisionGeometry:
        return coal.Box(*self.size)


@dataclass(frozen=True)
class Sphere(Obstacle):
    radius: float = 0.05

    def __post_init__(self) -> None:
        object.__setattr__(self, "radius", _positive(self.radius, "sphere radius", True))

    def shape(self) -> coal.CollisionGeometry:
        return coal.Sphere(self.radius)


@dataclass(frozen=True)
class Cylinder(Obstacle):
    """Axis along the pose's z."""

    radius: float = 0.05
    length: float = 0.1

    def __post_init__(self) -> None:
        object.__setattr__(self, "radius", _positive(self.radius, "cylinder radius"))
        object.__setattr__(self, "length", _positive(self.length, "cylinder length"))

    def shape(self) -> coal.CollisionGeometry:
        return coal.Cylinder(self.radius, self.length)


@dataclass(frozen=True)
class Capsule(Obstacle):
    """Axis along the pose's z; ``length`` of the cylindrical part (between the caps)."""

    radius: float = 0.05
    length: float = 0.1

    def __post_init__(self) -> None:
        object.__setattr__(self, "radius", _positive(self.radius, "capsule radius", True))
        object.__setattr__(self, "length", _positive(self.length, "capsule length", True))

    def shape(self) -> coal.CollisionGeometry:
        return coal.Capsule(self.radius, self.length)


@dataclass(frozen=True)
class Point(Obstacle):
    """A point: ``position`` (2,) in the plane or (3,) [m], in ``frame``."""

    position: NDArray[np.float64] = field(default_factory=lambda: np.zeros(3))

    def __post_init__(self) -> None:
        p = numeric(self.position, "point position")
        p = np.r_[p, 0.0] if p.shape == (2,) else p
        p = _bounded(as_array(p, (3,), "point position"), "point position")
        object.__setattr__(self, "position", frozen(p))

    def shape(self) -> coal.CollisionGeometry:
        return coal.Sphere(0.0)

    def local_placement(self) -> Pose:
        return Pose(self.position)


def _planar(points: ArrayLike, name: str) -> NDArray[np.float64]:
    arr = numeric(points, name)
    if arr.ndim == 2 and arr.shape[1] == 3:
        arr = arr[:, :2]
    return _bounded(as_array(arr, (None, 2), name), name)


def _bounded(points: NDArray[np.float64], name: str) -> NDArray[np.float64]:
    """``points`` (finite already), refused beyond ±:data:`COORDINATE_LIMIT` m (a unit
    mistake; 1e300 m overflowed the segment's frame and the C-space's arithmetic)."""
    if points.size and np.max(np.abs(points)) > COORDINATE_LIMIT:
        raise InvalidArgumentError(
            f"{name}: coordinates must be within ±{COORDINATE_LIMIT:g} m, got up to "
            f"{float(np.max(np.abs(points))):.3g}"
        )
    return points


@dataclass(frozen=True)
class Segment(Obstacle):
    """A line segment between two points (2,) or (3,) [m]: a capsule of radius 0."""

    points: NDArray[np.float64] = field(default_factory=lambda: np.zeros((2, 3)))

    def __post_init__(self) -> None:
        p = numeric(self.points, "segment points")
        if p.ndim == 2 and p.shape[1] == 2:
            p = np.c_[p, np.zeros(len(p))]
        p = _bounded(as_array(p, (2, 3), "segment points"), "segment points")
        if np.linalg.norm(p[1] - p[0]) == 0:
            raise InvalidArgumentError("segment points must differ (use a point obstacle)")
        object.__setattr__(self, "points", frozen(p))

    def shape(self) -> coal.CollisionGeometry:
        return coal.Capsule(0.0, float(np.linalg.norm(self.points[1] - self.points[0])))

    def local_placement(self) -> Pose:
        a, b = self.points
        z = (b - a) / np.linalg.norm(b - a)
        helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
        x = np.cross(helper, z)
        x /= np.linalg.norm(x)
        return Pose((a + b) / 2, np.column_stack([x, np.cross(z, x), z]))


COORDINATE_LIMIT = 1e6  # [m] |coordinate| of an obstacle's vertices at most
FLATNESS_LIMIT = 1e-6  # a hull thinner than this share of its extent is not a volume


def solid_check(points: NDArray[np.float64], name: str) -> None:
    """Raise InvalidArgumentError unless the points (k, 3) span a volume coal's convex hull
    can take: coordinates within ±:data:`COORDINATE_LIMIT` m and the smallest extent at
    least :data:`FLATNESS_LIMIT` of the largest (coal 3.0.3's hull crashes the process, exit
    139, on a triangle 1e-8 thick or a tetrahedron 1e-9 off flat; checked)."""
    if not np.all(np.isfinite(points)) or np.max(np.abs(points)) > COORDINATE_LIMIT:
        raise InvalidArgumentError(
            f"{name}: coordinates must be finite and within ±{COORDINATE_LIMIT:g} m, got up to "
            f"{float(np.max(np.abs(points))):.3g}"
        )
    centred = points - points.mean(axis=0)
    sigma = np.linalg.svd(centred, compute_uv=False) if len(points) >= 3 else np.zeros(1)
    if len(sigma) < 3 or sigma[0] == 0 or sigma[-1] < FLATNESS_LIMIT * sigma[0]:
        ratio = float(sigma[-1] / sigma[0]) if len(sigma) == 3 and sigma[0] > 0 else 0.0
        raise InvalidArgumentError(
            f"{name}: the shape is flat (thickness {ratio:.3g} of its size; at least "
            f"{FLATNESS_LIMIT:g} is needed): give it some thickness, or model it as a segment"
        )


def _hull(points: NDArray[np.float64]) -> coal.CollisionGeometry:
    """coal's convex hull of points (k, 3); coal wants a std::vector of Vec3s."""
    solid_check(points, "convex shape")
    vec = coal.StdVec_Vec3s()
    for p in points:
        vec.append(np.asarray(p, dtype=np.float64))
    return coal.Convex.convexHull(vec, False, None)


def _segments_cross(p1, p2, q1, q2) -> bool:
    """Whether closed segments p1p2 and q1q2 intersect (2-D)."""

    def orient(a, b, c) -> float:
        return float((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))

    def on(a, b, c) -> bool:
        return (
            min(a[0], b[0]) - 1e-15 <= c[0] <= max(a[0], b[0]) + 1e-15
            and min(a[1], b[1]) - 1e-15 <= c[1] <= max(a[1], b[1]) + 1e-15
        )

    d1, d2 = orient(q1, q2, p1), orient(q1, q2, p2)
    d3, d4 = orient(p1, p2, q1), orient(p1, p2, q2)
    if ((d1 > 0) != (d2 > 0)) and ((d3 > 0) != (d4 > 0)) and 0 not in (d1, d2, d3, d4):
        return True
    return (
        (d1 == 0 and on(q1, q2, p1))
        or (d2 == 0 and on(q1, q2, p2))
        or (d3 == 0 and on(p1, p2, q1))
        or (d4 == 0 and on(p1, p2, q2))
    )


def polygon_check(vertices: NDArray[np.float64], name: str = "polygon") -> None:
    """Raise InvalidArgumentError unless ``vertices`` (k, 2) form a simple polygon: k >= 3,
    no repeated vertex, non-zero area, no two non-adjacent edges touching."""
    k = len(vertices)
    if k < 3:
        raise InvalidArgumentError(f"{name} needs >= 3 vertices, got {k}")
    if np.max(np.abs(vertices)) > COORDINATE_LIMIT:
        raise InvalidArgumentError(
            f"{name}: coordinates must be within ±{COORDINATE_LIMIT:g} m, got up to "
            f"{float(np.max(np.abs(vertices))):.3g}"
        )
    if len({tuple(v) for v in vertices.tolist()}) < k:
        raise InvalidArgumentError(f"{name} repeats a vertex")
    for i in range(k):
        for j in range(i + 2, k):
            if i == 0 and j == k - 1:
                continue  # adjacent through the closing edge
            if _segments_cross(
                vertices[i], vertices[(i + 1) % k], vertices[j], vertices[(j + 1) % k]
            ):
                raise InvalidArgumentError(
                    f"{name} is self-intersecting: edge {i} crosses edge {j}"
                )
    if abs(signed_area(vertices)) < 1e-14:
        raise InvalidArgumentError(f"{name} has zero area (collinear vertices)")


def signed_area(vertices: NDArray[np.float64]) -> float:
    """Shoelace area, positive for counter-clockwise vertices."""
    x, y = vertices[:, 0], vertices[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def is_convex(vertices: NDArray[np.float64]) -> bool:
    """Whether a simple polygon is convex."""
    e = np.roll(vertices, -1, axis=0) - vertices
    cross = e[:, 0] * np.roll(e, -1, axis=0)[:, 1] - e[:, 1] * np.roll(e, -1, axis=0)[:, 0]
    return bool(np.all(cross >= -1e-12) or np.all(cross <= 1e-12))


def triangulate(vertices: NDArray[np.float64]) -> list[NDArray[np.float64]]:
    """Ear-clipping triangulation of a simple polygon (k, 2) into (3, 2) triangles."""
    v = vertices if signed_area(vertices) > 0 else vertices[::-1]
    idx = list(range(len(v)))
    out = []
    while len(idx) > 3:
        for n in range(len(idx)):
            a, b, c = v[idx[n - 1]], v[idx[n]], v[idx[(n + 1) % len(idx)]]
            if (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) <= 0:
                continue  # reflex corner
            tri = np.array([a, b, c])
            others = [v[m] for m in idx if m not in (idx[n - 1], idx[n], idx[(n + 1) % len(idx)])]
            if any(_inside_triangle(p, tri) for p in others):
                continue
            out.append(tri)
            del idx[n]
            break
        else:  # pragma: no cover - a simple polygon always has an ear
            raise InvalidArgumentError("polygon could not be triangulated")
    out.append(v[idx])
    return out


def _inside_triangle(p, tri) -> bool:
    a, b, c = tri
    d = [
        (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
        for q, r in ((a, b), (b, c), (c, a))
    ]
    return all(x >= 0 for x in d) or all(x <= 0 for x in d)


@dataclass(frozen=True)
class Polygon(Obstacle):
    """A simple polygon ``vertices`` (k, 2) [m] in the plane z = 0 of ``frame``, extruded by
    ``height`` (symmetric about z = 0) into a prism. A non-convex polygon is triangulated
    (ear clipping) into convex prisms for coal; self-intersecting ones are rejected."""

    vertices: NDArray[np.float64] = field(default_factory=lambda: np.zeros((0, 2)))
    height: float = 0.1

    def __post_init__(self) -> None:
        v = _planar(self.vertices, "polygon vertices")
        polygon_check(v, "polygon vertices")
        object.__setattr__(self, "vertices", frozen(v))
        object.__setattr__(self, "height", _positive(self.height, "polygon height"))
        for piece in self.pieces():
            solid_check(self._prism_points(piece), "polygon vertices")

    def _prism_points(self, v: NDArray[np.float64]) -> NDArray[np.float64]:
        h = self.height / 2
        return np.array([[x, y, z] for x, y in v for z in (-h, h)])

    def _prism(self, v: NDArray[np.float64]) -> coal.CollisionGeometry:
        return _hull(self._prism_points(v))

    def pieces(self) -> list[NDArray[np.float64]]:
        """Convex pieces (m, 2): the polygon itself when convex, else its triangles."""
        return [self.vertices] if is_convex(self.vertices) else triangulate(self.vertices)

    def parts(self) -> list[tuple[coal.CollisionGeometry, Pose]]:
        return [(self._prism(p), self.pose) for p in self.pieces()]


@dataclass(frozen=True)
class ConvexMesh(Obstacle):
    """The convex hull of ``vertices`` (k, 3) [m], k >= 4, in ``frame``."""

    vertices: NDArray[np.float64] = field(default_factory=lambda: np.zeros((0, 3)))

    def __post_init__(self) -> None:
        v = as_array(self.vertices, (None, 3), "convex mesh vertices")
        if len(v) < 4 or np.linalg.matrix_rank(v[1:] - v[0]) < 3:
            raise InvalidArgumentError("a convex mesh needs >= 4 vertices spanning a volume")
        solid_check(v, "convex mesh vertices")
        object.__setattr__(self, "vertices", frozen(v))

    def shape(self) -> coal.CollisionGeometry:
        return _hull(self.vertices)
