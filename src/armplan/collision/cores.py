"""Cores of a mesh: balls certified inside the solid its closed surface encloses.

coal collides with a mesh's triangles, not with a solid, so a witness of a mesh collision
must lie on its triangles (:mod:`armplan.collision.spheres`). A core is the other half of a
proof: where a convex solid B holds a point of a core (inside the mesh's solid M) and a point
outside the convex hull of the mesh (so outside M), the segment between them, inside B,
crosses the surface, and a triangle meets B: coal reports the collision. Likewise two meshes
whose cores meet, each with a point outside the other's hull, have surfaces that cross (a
closed surface inside the other's solid would make its solid lie inside it). The kernel's
proof is :func:`armplan.collision.clearance_kernel._mesh_proven` (with
:func:`armplan.collision.gjk_kernel._reaches_beyond` for the points outside a hull).

A core is a candidate centre (a ball of the mesh's sphere cover, or one of
:data:`SAMPLES` points drawn in its hull) that is inside the surface by the parity of a ray's
crossings (three random rays, none passing near an edge, all odd), with the radius coal's
distance from the centre to the triangles, rounded down; the largest, each not inside one
kept before, up to :data:`MAX_CORES`. On the Panda scene's random configurations the cover's
centres alone (up to 24 cores a link) left 1.3 % of 100,000 to coal, these 0.9 %. Cores are
made only for a surface that is closed, connected and of a sphere's topology (every edge on
exactly two triangles, V − E + F = 2, every vertex on a triangle): the parity of crossings
needs it closed, the proof for two meshes connected (and a hull vertex on the surface); the
topology check is stricter than either needs. Written here because the
mesh libraries of the field that test inside-ness (trimesh, libigl) are not dependencies;
``tests/test_cores.py`` checks every core against a winding-number oracle.
"""

from __future__ import annotations

import coal
import numpy as np
from numpy.typing import NDArray

__all__ = ["CORE_MIN_M", "MAX_CORES", "SAMPLES", "core_balls", "is_closed_sphere", "mesh_triangles"]

CORE_MIN_M = 1e-3  # [m] cores thinner than this prove too little to keep
MAX_CORES = 48  # cores a mesh keeps at most (two meshes' proof compares every two of them)
SAMPLES = 200  # candidate centres drawn uniformly in the mesh's hull, besides the given ones
_RAYS = 3  # rays each candidate centre casts; all must cross the surface an odd number of times
# how near a triangle's edge (barycentric) or the ray's origin (t, in metres) a crossing is
# ambiguous
_EDGE = 1e-9
# [m] what coal's point–triangle distance (GJK to 1e-9 m) is rounded down by for a radius
_DISTANCE_SLACK = 1e-8


def mesh_triangles(mesh: coal.BVHModelBase) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """The mesh's vertices (V, 3) [m] and triangles (F, 3) (vertex indices), its own frame."""
    vertices = np.asarray(mesh.vertices(), dtype=float).reshape(-1, 3)
    tris = np.array(
        [[mesh.tri_indices(i)[k] for k in range(3)] for i in range(mesh.num_tris)],
        dtype=np.int64,
    ).reshape(-1, 3)
    return vertices, tris


def is_closed_sphere(vertices: NDArray[np.float64], tris: NDArray[np.int64]) -> bool:
    """Whether the triangles form one closed surface of a sphere's topology: every edge on
    exactly two triangles, all triangles connected through edges, V − E + F = 2."""
    if len(tris) < 4:
        return False
    edges = np.sort(np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]]), axis=1)
    unique, inverse, counts = np.unique(edges, axis=0, return_inverse=True, return_counts=True)
    if not np.all(counts == 2):
        return False
    if len(np.unique(tris)) != len(vertices):
        return False  # a vertex on no triangle: a hull vertex off the surface
    if len(vertices) - len(unique) + len(tris) != 2:
        return False
    # connected: the triangles sharing each edge joined, from triangle 0
    owner = np.tile(np.arange(len(tris)), 3)
    by_edge = np.argsort(inverse.reshape(-1), kind="stable")
    pairs = owner[by_edge].reshape(-1, 2)
    neighbours: list[list[int]] = [[] for _ in range(len(tris))]
    for a, b in pairs:
        neighbours[a].append(int(b))
        neighbours[b].append(int(a))
    seen = np.zeros(len(tris), dtype=bool)
    stack = [0]
    seen[0] = True
    while stack:
        for n in neighbours[stack.pop()]:
            if not seen[n]:
                seen[n] = True
                stack.append(n)
    return bool(seen.all())


def _crossings(
    a: NDArray[np.float64], e1: NDArray[np.float64], e2: NDArray[np.float64],
    origin: NDArray[np.float64], direction: NDArray[np.float64],
) -> int | None:  # fmt: skip
    """Triangles (corner ``a``, edges ``e1``, ``e2``) the ray from ``origin`` along
    ``direction`` crosses (Möller–Trumbore), or None where it passes near an edge or runs
    parallel to a triangle (its parity could be wrong)."""
    p = np.cross(direction, e2)
    det = np.einsum("ij,ij->i", e1, p)  # |e1 × e2| times the cosine of ray and normal
    if np.any(np.abs(det) <= 1e-9 * np.linalg.norm(np.cross(e1, e2), axis=1)):
        return None  # nearly parallel to a triangle: u, v and t lose their precision
    inv = 1.0 / det
    s = origin - a
    u = np.einsum("ij,ij->i", s, p) * inv
    q = np.cross(s, e1)
    v = (q @ direction) * inv
    t = np.einsum("ij,ij->i", e2, q) * inv
    clear = (u > _EDGE) & (v > _EDGE) & (u + v < 1 - _EDGE) & (t > _EDGE)
    near = (u > -_EDGE) & (v > -_EDGE) & (u + v < 1 + _EDGE) & (t > -_EDGE)
    if np.any(near & ~clear):
        return None
    return int(clear.sum())


def core_balls(
    mesh: coal.BVHModelBase, candidates: NDArray[np.float64], seed: int = 0
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The cores (centres (n, 3), radii (n,) [m], the mesh's frame) among ``candidates`` and
    :data:`SAMPLES` points drawn in the hull (see the module doc): none where the surface is
    not a closed sphere."""
    from scipy.spatial import ConvexHull, QhullError

    vertices, tris = mesh_triangles(mesh)
    none = (np.zeros((0, 3)), np.zeros(0))
    if not is_closed_sphere(vertices, tris):
        return none
    try:
        planes = ConvexHull(vertices).equations  # a·x + b <= 0 inside
    except QhullError:
        return none  # flat: it encloses nothing
    rng = np.random.default_rng(seed)
    lo, hi = vertices.min(axis=0), vertices.max(axis=0)
    drawn = rng.uniform(lo, hi, size=(4 * SAMPLES, 3))
    drawn = drawn[np.all(drawn @ planes[:, :3].T + planes[:, 3] <= 0, axis=1)][:SAMPLES]
    candidates = np.vstack([np.asarray(candidates, dtype=float).reshape(-1, 3), drawn])
    a, b, c = vertices[tris[:, 0]], vertices[tris[:, 1]], vertices[tris[:, 2]]
    e1, e2 = b - a, c - a
    request, identity = coal.DistanceRequest(), coal.Transform3s()
    request.gjk_tolerance = 1e-9  # coal's default 1e-6 would overstate the distance
    point = coal.Sphere(0.0)
    centres, radii = [], []
    for centre in np.asarray(candidates, dtype=float).reshape(-1, 3):
        odd = tries = 0
        while odd < _RAYS and tries < 3 * _RAYS:  # an ambiguous ray is cast again
            tries += 1
            direction = rng.normal(size=3)
            n = _crossings(a, e1, e2, centre, direction / np.linalg.norm(direction))
            if n is None:
                continue
            if n % 2 == 0:
                break  # outside
            odd += 1
        if odd < _RAYS:
            continue
        result = coal.DistanceResult()
        coal.distance(point, coal.Transform3s(np.eye(3), centre), mesh, identity, request, result)
        radius = float(result.min_distance) * (1.0 - 1e-9) - _DISTANCE_SLACK  # rounded down
        if radius >= CORE_MIN_M:
            centres.append(centre)
            radii.append(radius)
    if not centres:
        return none
    found, sizes = np.array(centres), np.array(radii)
    kept: list[int] = []
    for i in np.argsort(
        -sizes, kind="stable"
    ):  # the largest first; one inside a kept one adds nothing
        inside = np.linalg.norm(found[kept] - found[i], axis=1) + sizes[i] <= sizes[kept]
        if not inside.any():
            kept.append(int(i))
            if len(kept) == MAX_CORES:
                break
    return found[kept], sizes[kept]
