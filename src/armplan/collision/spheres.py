"""Sphere covers of collision shapes: balls whose union contains the whole solid.

A cover (:class:`SphereSet`) of a coal shape has two parts:

* **outer balls** (``centres``, ``radii``), whose union contains every point of the shape as
  coal sees it (its solid for convex shapes, its triangles for a mesh), swept-sphere radius
  included. So the distance from the shape to anything is at least the smallest distance from
  a ball to it: ``d(shape, X) >= min_i d(c_i, X) - r_i``. That lower bound is what
  :mod:`armplan.collision.clearance_kernel` evaluates to prove configurations free.
* **witnesses** (``inner_centres``, ``inner_radii``): balls (or points, radius 0) that lie
  inside what coal collides with — inside the solid of a convex shape, on the triangles of a
  mesh. A witness that meets an obstacle proves a collision coal also reports.
* **cores** of a mesh (``core_centres``, ``core_radii``; none for other shapes): balls inside
  the solid its closed surface encloses (:mod:`armplan.collision.cores`), half of a proof of
  a collision with the mesh's triangles.

How each shape is covered, and why the cover contains it:

* sphere: itself; capsule of radius r and length L: ``n + 1`` balls on its axis, ``s = L / n``
  apart (at most a cell, and 4 r or :data:`THIN_PITCH_M` on thin ones), of radius
  ``sqrt(r² + (s/2)²)`` (a point within r of the axis is within s/2 of a
  centre along it; beyond the ends within r of the end centre).
* box: a grid of ``n_x × n_y × n_z`` equal sub-boxes, each inside the ball around its centre
  through its corners (a box is the convex hull of its corners).
* cylinder, convex mesh, triangle mesh: a convex polytope P that contains the shape (the
  cylinder's circumscribed 16-gon prism; the hull of a mesh's vertices, which contains its
  triangles) is split into the Voronoi cells of k generators (k-means of points sampled in
  P). Cell i, ``P ∩ {x : |x - g_i| <= |x - g_j| for all j}``, is a convex polytope, the hull
  of its vertices (scipy's half-space intersection), so the ball that contains those vertices
  contains the cell. Every point of P lies in the cell of its nearest generator, so in that
  cell's ball. The ball's centre is chosen near the smallest enclosing one
  (Bădoiu–Clarkson iterations); its radius is then measured, so containment does not depend
  on that choice.

Radii are rounded up by :data:`ROUND_UP` (relative) plus 1e-12 m. ``tests/test_spheres.py``
samples every shipped robot's solids densely and checks each sample is inside a ball.

Covers of polytopes take tens of milliseconds each (a Panda's 1.5 s, its meshes' cores 0.15 s
of it, measured cold), so they are cached on disk, keyed by the shape's type, dimensions or
vertices (and a mesh's triangles) and the cover's parameters (``$XDG_CACHE_HOME/armplan/spheres``,
else ``~/.cache/armplan/spheres``; a cache that cannot be written is skipped). Hand-written
rather than a library's: the sphere-tree tools of the field (spheretree, foam, VAMP's cricket)
are C++ programs not on the package registries, and they fit spheres to samples, without the
containment this needs.
"""

from __future__ import annotations

import hashlib
import math
import os
import tempfile
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import coal
import numpy as np
from numpy.typing import NDArray

from .._checks import frozen
from .cores import core_balls, mesh_triangles

__all__ = [
    "CELL_M",
    "ROUND_UP",
    "SphereSet",
    "cover",
    "cover_volume_ratio",
    "inside_shape",
    "swept_radius",
]

CELL_M = 0.05  # [m] the size of a cover's pieces: a ball spans about this much of a shape
MAX_BALLS = 24  # balls per shape at most (the kernel's cost grows with them)
THIN_PITCH_M = 0.01  # [m] the closest ball spacing on a thin capsule
MAX_CAPSULE_BALLS = 128
ROUND_UP = 1e-9  # relative: radii are rounded up by this (and 1e-12 m)
PRISM_SIDES = 16  # a cylinder is covered through the 16-gon prism around it
_SAMPLES = 4000  # points k-means sees per polytope
_VERSION = 4  # of the cover's algorithm: part of the cache key
_FIELDS = ("centres", "radii", "inner_centres", "inner_radii", "core_centres", "core_radii")


@dataclass(frozen=True)
class SphereSet:
    """Outer balls (n, 3) / (n,) [m] whose union contains the shape, witnesses (m, 3) /
    (m,) [m] inside what coal collides with, and a mesh's cores (c, 3) / (c,) [m] inside the
    solid its surface encloses, in the shape's own frame (see the module doc)."""

    centres: NDArray[np.float64]
    radii: NDArray[np.float64]
    inner_centres: NDArray[np.float64]
    inner_radii: NDArray[np.float64]
    core_centres: NDArray[np.float64] = field(default_factory=lambda: np.zeros((0, 3)))
    core_radii: NDArray[np.float64] = field(default_factory=lambda: np.zeros(0))

    def __post_init__(self) -> None:
        for name in _FIELDS:
            object.__setattr__(self, name, frozen(np.asarray(getattr(self, name), dtype=float)))

    @property
    def bounding(self) -> tuple[NDArray[np.float64], float]:
        """One ball that contains every outer ball: centre (3,) and radius [m]."""
        centre = 0.5 * (self.centres.min(axis=0) + self.centres.max(axis=0))
        radius = float(np.max(np.linalg.norm(self.centres - centre, axis=1) + self.radii))
        return centre, float(_up(radius))

    def __len__(self) -> int:
        return len(self.radii)


def _up(r: float | NDArray[np.float64]) -> NDArray[np.float64]:
    return np.asarray(r, dtype=float) * (1.0 + ROUND_UP) + 1e-12


def cover(shape: coal.CollisionGeometry, cell: float = CELL_M) -> SphereSet:
    """The :class:`SphereSet` of a coal shape (sphere, capsule, box, cylinder, convex, BVH
    mesh), pieces of about ``cell`` [m]. Raises TypeError for other shapes."""
    swept = swept_radius(shape)
    if isinstance(shape, coal.Sphere):
        c, r = np.zeros((1, 3)), np.array([shape.radius])
        return _inflated(SphereSet(c, _up(r), c, r), swept)
    if isinstance(shape, coal.Capsule):
        return _inflated(_capsule(shape.radius, shape.halfLength, cell), swept)
    if isinstance(shape, coal.Box):
        return _inflated(_box(np.asarray(shape.halfSide, dtype=float), cell), swept)
    if isinstance(shape, coal.Cylinder):
        key: tuple[object, ...] = ("cylinder", shape.radius, shape.halfLength, cell)
        found = _cached(key, lambda: _cylinder(shape.radius, shape.halfLength, cell))
        return _inflated(found, swept)
    if isinstance(shape, coal.ConvexBase):
        points = np.asarray(shape.points(), dtype=float)
        key = ("convex", points.tobytes(), cell)
        return _inflated(_cached(key, lambda: _polytope(points, cell, solid=True)), swept)
    if isinstance(shape, coal.BVHModelBase):
        points, tris = mesh_triangles(shape)
        key = ("mesh", points.tobytes(), tris.tobytes(), cell)
        return _inflated(_cached(key, lambda: _with_cores(shape, points, cell)), swept)
    raise TypeError(f"no sphere cover for coal shape {type(shape).__name__}")


def swept_radius(shape: coal.CollisionGeometry) -> float:
    """The swept-sphere radius [m] coal grows a convex shape by (0 for meshes)."""
    get = getattr(shape, "getSweptSphereRadius", None)
    return float(get()) if get is not None else 0.0


def _inflated(s: SphereSet, swept: float) -> SphereSet:
    """The cover of the shape grown by a swept sphere of radius ``swept``: every radius plus
    it (a point within ``swept`` of a ball of radius r is in the ball of radius r + swept)."""
    if swept == 0:
        return s
    # no cores: only meshes have them, and meshes have no swept sphere
    return SphereSet(s.centres, _up(s.radii + swept), s.inner_centres, s.inner_radii + swept)


def _capsule(radius: float, half: float, cell: float) -> SphereSet:
    # a thin capsule (a stick link: radius 0) gets balls closer together, so that they stand
    # out of it by a few millimetres, not by half a cell: a pitch of four radii, at least
    # THIN_PITCH_M, up to MAX_CAPSULE_BALLS balls
    pitch = min(cell, max(4 * radius, THIN_PITCH_M))
    n = int(np.clip(math.ceil(2 * half / pitch), 1, MAX_CAPSULE_BALLS - 1))
    z = np.linspace(-half, half, n + 1)
    centres = np.column_stack([np.zeros_like(z), np.zeros_like(z), z])
    outer = _up(np.full(n + 1, math.hypot(radius, half / n)))
    return SphereSet(centres, outer, centres, np.full(n + 1, radius))


def _box(half: NDArray[np.float64], cell: float) -> SphereSet:
    n = np.maximum(1, np.ceil(2 * half / cell)).astype(int)
    while int(np.prod(n)) > MAX_BALLS:  # coarsen the finest axis that can be, first
        fineness = np.where(n > 1, n / np.maximum(half, 1e-300), -np.inf)
        k = int(np.argmax(fineness))
        n[k] -= 1
    sub = half / n
    axes = [np.linspace(-h + s, h - s, k) for h, s, k in zip(half, sub, n, strict=True)]
    centres = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    outer = _up(np.full(len(centres), float(np.linalg.norm(sub))))
    return SphereSet(centres, outer, centres, np.full(len(centres), float(sub.min())))


def _cylinder(radius: float, half: float, cell: float) -> SphereSet:
    angles = 2 * math.pi * np.arange(PRISM_SIDES) / PRISM_SIDES
    rim = radius / math.cos(math.pi / PRISM_SIDES)  # the prism's corners: its sides touch
    ring = np.column_stack([rim * np.cos(angles), rim * np.sin(angles)])
    corners = np.vstack([np.column_stack([ring, np.full(PRISM_SIDES, z)]) for z in (-half, half)])
    found = _polytope(corners, cell, solid=True)
    # witnesses inside the cylinder itself, not the prism
    c = found.centres
    inner = np.minimum(radius - np.hypot(c[:, 0], c[:, 1]), half - np.abs(c[:, 2]))
    keep = inner > 0
    return SphereSet(found.centres, found.radii, c[keep], inner[keep])


def _polytope(points: NDArray[np.float64], cell: float, solid: bool) -> SphereSet:
    """The Voronoi cover of the hull of ``points`` (see the module doc); witnesses: balls
    inside the hull around its cells' centres (``solid``), else the points themselves."""
    from scipy.cluster.vq import kmeans2
    from scipy.spatial import ConvexHull, HalfspaceIntersection, QhullError

    try:
        hull = ConvexHull(points)
    except QhullError:  # flat: a slightly thickened hull contains it
        jitter = np.random.default_rng(0).normal(scale=1e-7, size=points.shape)
        hull = ConvexHull(np.vstack([points, points + jitter]))
    planes = hull.equations  # a·x + b <= 0 inside
    lo, hi = points.min(axis=0), points.max(axis=0)
    k = int(np.clip(math.ceil(float(hull.volume) / cell**3), 1, MAX_BALLS))
    k = max(k, min(MAX_BALLS, math.ceil(float(np.max(hi - lo)) / (2 * cell))))
    rng = np.random.default_rng(0)
    samples = rng.uniform(lo, hi, size=(_SAMPLES * 4, 3))
    samples = samples[np.all(samples @ planes[:, :3].T + planes[:, 3] <= 0, axis=1)][:_SAMPLES]
    if len(samples) < k:
        samples = points
    generators = _generators(samples, k, kmeans2)
    centres, radii, inner = [], [], []
    for i, g in enumerate(generators):
        others = np.delete(generators, i, axis=0)
        # |x - g|² <= |x - o|²  <=>  2 (o - g)·x + |g|² - |o|² <= 0
        bisectors = np.column_stack([2 * (others - g), (g @ g) - np.sum(others**2, axis=1)])
        halfspaces = np.vstack([planes, bisectors])
        interior = _chebyshev_centre(halfspaces)
        if interior is None:
            continue  # an empty cell
        vertices = HalfspaceIntersection(halfspaces, interior).intersections
        vertices = np.vstack([vertices, points[_nearest(points, generators) == i]])
        c = _enclosing_centre(vertices)
        centres.append(c)
        radii.append(float(np.max(np.linalg.norm(vertices - c, axis=1))))
        inner.append(float(np.min(-(planes[:, :3] @ c + planes[:, 3]))))
    centres_a, inner_a = np.array(centres), np.array(inner)
    if solid:
        keep = inner_a > 0
        return SphereSet(centres_a, _up(np.array(radii)), centres_a[keep], inner_a[keep])
    return SphereSet(centres_a, _up(np.array(radii)), points, np.zeros(len(points)))


def _with_cores(mesh: coal.BVHModelBase, points: NDArray[np.float64], cell: float) -> SphereSet:
    """A mesh's cover (:func:`_polytope` of its vertices) and its cores: those of its outer
    balls' centres that :func:`~armplan.collision.cores.core_balls` certifies inside."""
    outer = _polytope(points, cell, solid=False)
    centres, radii = core_balls(mesh, outer.centres)
    return SphereSet(
        outer.centres, outer.radii, outer.inner_centres, outer.inner_radii, centres, radii
    )


def _generators(samples: NDArray[np.float64], k: int, kmeans2) -> NDArray[np.float64]:
    if k == 1:
        return samples.mean(axis=0)[None]
    centroids, labels = kmeans2(samples, k, minit="++", seed=np.random.default_rng(0))
    used = np.unique(labels)
    return centroids[used]


def _nearest(points: NDArray[np.float64], generators: NDArray[np.float64]) -> NDArray[np.intp]:
    d = np.linalg.norm(points[:, None, :] - generators[None], axis=2)
    return np.argmin(d, axis=1)


def _chebyshev_centre(halfspaces: NDArray[np.float64]) -> NDArray[np.float64] | None:
    """A point strictly inside {x : A x + b <= 0} (the centre of its largest ball), None when
    the set has no interior."""
    from scipy.optimize import linprog

    A, b = halfspaces[:, :3], halfspaces[:, 3]
    norms = np.linalg.norm(A, axis=1)
    # maximise t subject to A x + t |a| <= -b
    res = linprog(
        c=[0.0, 0.0, 0.0, -1.0],
        A_ub=np.column_stack([A, norms]),
        b_ub=-b,
        bounds=[(None, None)] * 3 + [(0, None)],
        method="highs",
    )
    if not res.success or res.x[3] <= 1e-12:
        return None
    return np.asarray(res.x[:3])


def _enclosing_centre(points: NDArray[np.float64], iterations: int = 200) -> NDArray[np.float64]:
    """Near the centre of the smallest ball containing ``points`` (Bădoiu–Clarkson)."""
    c = points.mean(axis=0)
    for k in range(1, iterations + 1):
        far = points[np.argmax(np.sum((points - c) ** 2, axis=1))]
        c = c + (far - c) / (k + 1)
    return c


# the disk cache ------------------------------------------------------------------------------
def _cache_dir() -> Path:
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "armplan" / "spheres"


_MEMORY: OrderedDict[str, SphereSet] = OrderedDict()  # this process's covers, newest last
_MEMORY_SIZE = 512


def _cached(key: tuple[object, ...], compute: Callable[[], SphereSet]) -> SphereSet:
    """The cover of ``key`` from this process's memory, the disk cache, or ``compute``."""
    digest = hashlib.sha256(repr((_VERSION, MAX_BALLS, _SAMPLES, *key)).encode()).hexdigest()
    found = _MEMORY.get(digest)
    if found is None:
        found = _from_disk(digest, compute)
        _MEMORY[digest] = found
        if len(_MEMORY) > _MEMORY_SIZE:
            _MEMORY.popitem(last=False)
    return found


def _from_disk(digest: str, compute: Callable[[], SphereSet]) -> SphereSet:
    path = _cache_dir() / f"{digest[:32]}.npz"
    try:
        with np.load(path) as f:
            return SphereSet(*(f[name] for name in _FIELDS))
    except (OSError, KeyError, ValueError):
        pass
    found = compute()
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(dir=path.parent, suffix=".tmp", delete=False) as tmp:
            np.savez(tmp, **{name: getattr(found, name) for name in _FIELDS})
        os.replace(tmp.name, path)  # atomic: a reader never sees half a file
    except OSError:
        pass
    return found


# checks and figures ------------------------------------------------------------------------
def inside_shape(shape: coal.CollisionGeometry, points: NDArray[np.float64]) -> NDArray[np.bool_]:
    """Which ``points`` (n, 3), in the shape's frame, are in its solid (for a mesh: in the hull
    of its vertices, which contains its triangles), swept-sphere radius included."""
    p = np.asarray(points, dtype=float)
    swept = swept_radius(shape)
    if isinstance(shape, coal.Sphere):
        return np.linalg.norm(p, axis=1) <= shape.radius + swept
    if isinstance(shape, coal.Capsule):
        z = np.clip(p[:, 2], -shape.halfLength, shape.halfLength)
        return (
            np.linalg.norm(p - np.column_stack([0 * z, 0 * z, z]), axis=1) <= shape.radius + swept
        )
    if isinstance(shape, coal.Box):
        outside = np.maximum(np.abs(p) - np.asarray(shape.halfSide), 0.0)
        return np.linalg.norm(outside, axis=1) <= swept
    if isinstance(shape, coal.Cylinder):
        dr = np.maximum(np.hypot(p[:, 0], p[:, 1]) - shape.radius, 0.0)
        dz = np.maximum(np.abs(p[:, 2]) - shape.halfLength, 0.0)
        return np.hypot(dr, dz) <= swept
    from scipy.spatial import ConvexHull

    vertices = shape.points() if isinstance(shape, coal.ConvexBase) else shape.vertices()
    planes = ConvexHull(np.asarray(vertices, dtype=float)).equations
    return np.max(p @ planes[:, :3].T + planes[:, 3], axis=1) <= swept


def cover_volume_ratio(
    shape: coal.CollisionGeometry, balls: SphereSet, samples: int = 20_000, seed: int = 0
) -> float:
    """Volume of the union of ``balls`` over the shape's (Monte Carlo, ``samples`` points in
    the balls' bounding box): 1 is a perfect cover; ``inf`` for a shape without volume."""
    rng = np.random.default_rng(seed)
    lo = (balls.centres - balls.radii[:, None]).min(axis=0)
    hi = (balls.centres + balls.radii[:, None]).max(axis=0)
    p = rng.uniform(lo, hi, size=(samples, 3))
    d = np.linalg.norm(p[:, None, :] - balls.centres[None], axis=2)
    in_union = np.count_nonzero(np.any(d <= balls.radii[None], axis=1))
    in_shape = np.count_nonzero(inside_shape(shape, p))
    return float(in_union / in_shape) if in_shape else math.inf
