"""The explicit C-space of a planar 2R arm with zero-thickness links, built analytically.

For a point obstacle p at distance d from the base and direction φ:

* link 2 touches p where a point of link 2 at distance s from the elbow lies on p; for each
  s in [|d − l1|, min(l2, l1 + d)] the triangle (l1, s, d) gives the angle α at the base by the
  law of cosines, hence both elbow branches θ1 = φ ∓ α, and θ1 + θ2 is the direction from the
  elbow to p;
* if d ≤ l1 link 1 touches p on the whole line θ1 = φ, for every θ2.

Rotating p about the base shifts its C-obstacle along θ1 (point translation). A segment's
C-obstacle is the union of its points' (set union); its boundary comes from the full s sweep
at the two end points and the s = smin, smax boundaries of the interior points, plus the
columns θ1 = φ of the part within reach of link 1. A polygon is the union of its edges, and by
set containment its C-obstacle's interior is enclosed by theirs. Samples are densified until
neighbours are at most half a cell apart, so each rasterised curve is 8-connected — which
separates 4-connected regions, the connectivity the labelling uses (no morphological closing
is needed; it would only widen the band) — and every enclosed region is decided by testing one
configuration of it, every cell of the band by its centre, exactly against the obstacles.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np
from numpy.typing import NDArray

from ..collision.obstacles import Box, ConvexMesh, Obstacle, Point, Polygon, Segment
from ..errors import InvalidArgumentError
from .grid import CGrid
from .morphology import erode, label
from .planar_check import PlanarScene

__all__ = ["analytic_cspace", "point_curve", "segment_boundary"]

TWO_PI = 2.0 * math.pi
REACH_TOL = 1e-9  # [m] a point this close outside a reach circle counts as on it


def _wrap(x: NDArray[np.float64]) -> NDArray[np.float64]:
    return (x + math.pi) % TWO_PI - math.pi


def _refine(
    f: Callable[[NDArray[np.float64]], NDArray[np.float64]], t: NDArray[np.float64], step: float
) -> NDArray[np.float64]:
    """Samples ``f(t)`` (curves, m, 2) of parametrised curves, with parameters inserted
    midway wherever consecutive samples are more than ``step`` apart on the torus (NaN
    samples, outside the curves' domain, never count as gaps). Only new parameters are
    evaluated in each round."""
    pts = f(t)
    for _ in range(24):
        jump = np.abs(_wrap(np.diff(pts, axis=1)))
        gaps = np.any(np.nan_to_num(jump, nan=0.0) > step, axis=(0, 2))
        if not gaps.any():
            break
        mids = 0.5 * (t[:-1][gaps] + t[1:][gaps])
        t_all = np.concatenate([t, mids])
        order = np.argsort(t_all, kind="stable")
        t = t_all[order]
        pts = np.concatenate([pts, f(mids)], axis=1)[:, order]
    return pts


def _densify(
    f: Callable[[NDArray[np.float64]], NDArray[np.float64]],
    lo: float,
    hi: float,
    step: float,
    n0: int = 16,
) -> NDArray[np.float64]:
    """Samples (2m, 2) of the two branches ``f(t)`` (2m, 2) for t in [lo, hi], refined until
    consecutive samples are within ``step`` on the torus."""

    def curves(t: NDArray[np.float64]) -> NDArray[np.float64]:
        return f(t).reshape(2, len(t), 2)

    return _refine(curves, np.linspace(lo, hi, n0), step).reshape(-1, 2)


def _two_branches(
    P: NDArray[np.float64], alpha: NDArray[np.float64], l1: float
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """(θ1, θ2) arrays (2, ...) of both elbow branches for points P (..., 2) seen at base
    angles α (...) from link 1."""
    phi = np.arctan2(P[..., 1], P[..., 0])
    t1 = np.stack([phi - alpha, phi + alpha])
    t12 = np.arctan2(P[..., 1] - l1 * np.sin(t1), P[..., 0] - l1 * np.cos(t1))
    return t1, t12 - t1


def _alpha(d: NDArray[np.float64], s: NDArray[np.float64], l1: float) -> NDArray[np.float64]:
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.arccos(np.clip((l1 * l1 + d * d - s * s) / (2.0 * l1 * d), -1.0, 1.0))


def _alpha_branches(
    p: NDArray[np.float64], alpha: NDArray[np.float64], l1: float
) -> NDArray[np.float64]:
    """(θ1, θ2) of both branches (2m, 2) for base angles α (m,) between link 1 and p: the
    elbow is at φ ∓ α and link 2 points from the elbow to p. Smooth in α, unlike in s."""
    t1, t2 = _two_branches(np.asarray(p, dtype=np.float64), alpha, l1)
    return np.stack([t1, t2], axis=-1).reshape(-1, 2)


def point_curve(p: NDArray[np.float64], l1: float, l2: float, step: float) -> NDArray[np.float64]:
    """C-points (m, 2) where link 2 passes through p, for every s in [smin, smax].

    The sweep over s is parametrised by the base angle α of the triangle (l1, s, d), which
    keeps the samples evenly spread (ds/dα vanishes where the triangle degenerates)."""
    d = math.hypot(p[0], p[1])
    s_lo, s_hi = abs(d - l1), min(l2, l1 + d)
    if d < 1e-12 or s_lo > s_hi + REACH_TOL:
        return np.empty((0, 2))
    a_lo, a_hi = (float(v) for v in _alpha(np.full(2, d), np.array([min(s_lo, s_hi), s_hi]), l1))
    n0 = int(math.ceil(3.0 * abs(a_hi - a_lo) / step)) + 2
    return _densify(lambda a: _alpha_branches(p, a, l1), a_lo, a_hi, step, n0)


def _circle_crossings(
    a: NDArray[np.float64], b: NDArray[np.float64], radius: float
) -> NDArray[np.float64]:
    """Parameters t in [0, 1] where a + t (b - a) crosses the circle of ``radius`` about 0."""
    d = b - a
    A, B, C = float(d @ d), 2.0 * float(a @ d), float(a @ a) - radius * radius
    disc = B * B - 4 * A * C
    if A == 0 or disc < 0:
        return np.empty(0)
    roots = (-B + np.array([-1.0, 1.0]) * math.sqrt(disc)) / (2 * A)
    return roots[(roots >= 0) & (roots <= 1)]


def edges_boundary(
    A: NDArray[np.float64], B: NDArray[np.float64], l1: float, l2: float, step: float
) -> NDArray[np.float64]:
    """The s = smin and s = smax boundary C-points (m, 2) of the interior points of the
    edges A[i]B[i] (E, 2), refined on a shared edge parameter t (one edge at a time is
    fastest: a shared t over-refines the others)."""
    A, B = np.asarray(A, dtype=np.float64).reshape(-1, 2), np.asarray(B, np.float64).reshape(-1, 2)
    if len(A) == 0:
        return np.empty((0, 2))

    def ends(t: NDArray[np.float64]) -> NDArray[np.float64]:
        pts = A[:, None, :] + t[None, :, None] * (B - A)[:, None, :]
        d = np.hypot(pts[..., 0], pts[..., 1])
        s_lo, s_hi = np.abs(d - l1), np.minimum(l2, l1 + d)
        # at the reach circles s_lo = s_hi up to rounding: keep those samples (curve ends)
        bad = (s_lo > s_hi + REACH_TOL) | (d < 1e-12)
        s_lo = np.minimum(s_lo, s_hi)
        out = []
        for s_val in (s_lo, s_hi):
            t1, t2 = _two_branches(pts, _alpha(d, s_val, l1), l1)
            c = np.stack([t1, t2], axis=-1)  # (2, E, m, 2)
            c[:, bad] = np.nan
            out.append(c.reshape(-1, len(t), 2))
        return np.concatenate(out)

    # the curves end where an edge leaves the reachable annulus |l1 - l2| <= d <= l1 + l2: put
    # those parameters in the shared sample set, or the band would stop short of the ends;
    # start dense enough that one or two refinement rounds suffice (angles move by about
    # ds / ρ along an edge, with ρ >= 0.3 m for most of it; the rest is refined)
    longest = float(np.max(np.linalg.norm(B - A, axis=1)))
    n0 = max(16, min(2000, int(math.ceil(longest / (0.3 * step)))))
    crossings = [
        _circle_crossings(a, b, r)
        for a, b in zip(A, B, strict=True)
        for r in (l1 + l2, abs(l1 - l2))
    ]
    t = np.unique(np.clip(np.concatenate([np.linspace(0.0, 1.0, n0), *crossings]), 0.0, 1.0))
    pts = _refine(ends, t, step).reshape(-1, 2)
    return pts[~np.isnan(pts).any(axis=1)]


def segment_boundary(
    a: NDArray[np.float64],
    b: NDArray[np.float64],
    l1: float,
    l2: float,
    step: float,
    endpoints: bool = True,
) -> NDArray[np.float64]:
    """Boundary C-points of a segment obstacle's link-2 C-obstacle (see the module doc);
    ``endpoints=False`` leaves out the end points' sweeps."""
    parts = [point_curve(a, l1, l2, step), point_curve(b, l1, l2, step)] if endpoints else []
    parts.append(edges_boundary(np.array([a]), np.array([b]), l1, l2, step))
    return np.concatenate(parts)


def _link1_columns(
    a: NDArray[np.float64], b: NDArray[np.float64], l1: float, grid: CGrid, step: float
) -> NDArray[np.float64]:
    """θ1 values [rad] of the segment's points within reach of link 1 (their whole columns are
    occupied), sampled finer than a cell."""
    length = float(np.linalg.norm(b - a))
    n = max(2, int(math.ceil(length / max(step * 0.25 * l1, 1e-9))) + 1)
    t = np.unique(np.concatenate([np.linspace(0, 1, n), _circle_crossings(a, b, l1)]))
    pts = a[None, :] + t[:, None] * (b - a)[None, :]
    near = np.hypot(pts[:, 0], pts[:, 1]) <= l1 * (1 + 1e-12)
    return np.arctan2(pts[near, 1], pts[near, 0])


def _corners(obstacle: Box | ConvexMesh) -> NDArray[np.float64]:
    if isinstance(obstacle, Box):
        h = np.array(obstacle.size) / 2
        return np.array(
            [[x, y, z] for x in (-h[0], h[0]) for y in (-h[1], h[1]) for z in (-h[2], h[2])]
        )
    return np.asarray(obstacle.vertices)


def _plane_section(obstacle: Box | ConvexMesh, T) -> NDArray[np.float64] | None:
    """The convex polygon (k, 2) where the convex solid meets the plane z = 0 (base frame):
    the hull of the crossings of every vertex pair's segment, or None if it misses the plane."""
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


def _planar_edges(obstacle: Obstacle, frame_pose) -> list[tuple[NDArray, NDArray]] | NDArray:
    """The obstacle in the arm's plane (base frame): a point (2,) or a list of edges."""
    T = frame_pose @ obstacle.pose
    if isinstance(obstacle, Point):
        return T.transform_points(obstacle.position)[:2]
    if isinstance(obstacle, Segment):
        pts = T.transform_points(obstacle.points)[:, :2]
        return [(pts[0], pts[1])]
    if isinstance(obstacle, Polygon):
        v = T.transform_points(np.c_[obstacle.vertices, np.zeros(len(obstacle.vertices))])[:, :2]
        return [(v[i], v[(i + 1) % len(v)]) for i in range(len(v))]
    if isinstance(obstacle, Box | ConvexMesh):
        section = _plane_section(obstacle, T)
        if section is None:
            return []  # does not reach the arm's plane
        return [(section[i], section[(i + 1) % len(section)]) for i in range(len(section))]
    raise InvalidArgumentError(
        f"the analytic C-space handles point, segment, polygon, box and convex-mesh obstacles, not "
        f"{type(obstacle).__name__.lower()} (use the sampled method)"
    )


def analytic_cspace(
    obstacles: Sequence[Obstacle],
    l1: float,
    l2: float,
    grid: CGrid,
    frames: dict | None = None,
    check: Callable[[NDArray[np.float64]], NDArray[np.bool_]] | None = None,
) -> NDArray[np.bool_]:
    """Occupancy (n1, n2) of the C-obstacles of ``obstacles`` for a 2R arm with links l1, l2.

    ``check(Q) -> (m,) bool`` is an exact collision test of configurations (m, 2); by default
    the closed-form planar test of :mod:`armplan.cspace.planar_check` (independent of coal;
    :meth:`CollisionWorld.in_collision_batch` also fits). Every enclosed region is decided by
    one configuration and the cells of the boundary band by their centres, so the result is
    the set of cells whose centre collides — the definition of the sampled C-space — at the
    cost of checking the band only. ``check=False`` returns the boundary band.
    Point obstacles with zero-thickness links have a C-obstacle of measure zero (a curve): it
    is kept as the cells the curve passes through.
    """
    from ..pose import Pose

    frames = frames or {}
    step = 0.5 * float(np.min(grid.cell_size()))
    planar_points: list[NDArray[np.float64]] = []
    planar_edges: list[tuple] = []
    planar_polygons: list[NDArray[np.float64]] = []
    edge_samples: list[NDArray[np.float64]] = []
    curve_samples: list[NDArray[np.float64]] = []
    columns: list[NDArray[np.float64]] = []
    for obstacle in obstacles:
        frame_pose = (
            Pose.identity() if obstacle.frame in ("base", "world") else frames[obstacle.frame]
        )
        shape = _planar_edges(obstacle, frame_pose)
        if isinstance(shape, np.ndarray):
            planar_points.append(shape)
            d = math.hypot(shape[0], shape[1])
            if d < 1e-12:
                return np.ones(grid.shape, dtype=bool)  # the base lies on link 1 everywhere
            curve_samples.append(point_curve(shape, l1, l2, step))
            if d <= l1:
                curve_samples.append(
                    np.stack(
                        [np.full(grid.shape[1], math.atan2(shape[1], shape[0])), grid.centres()[1]],
                        axis=1,
                    )
                )
            continue
        planar_edges.extend(shape)
        if len(shape) >= 3:
            planar_polygons.append(np.array([a for a, _ in shape]))
        for vertex in {tuple(a) for a, _ in shape} | {tuple(b) for _, b in shape}:
            edge_samples.append(point_curve(np.array(vertex), l1, l2, step))
        for a, b in shape:
            edge_samples.append(segment_boundary(a, b, l1, l2, step, endpoints=False))
            columns.append(_link1_columns(a, b, l1, grid, step))
    curves = grid.rasterize(np.concatenate(curve_samples) if curve_samples else np.empty((0, 2)))
    band = grid.rasterize(np.concatenate(edge_samples) if edge_samples else np.empty((0, 2)))
    cols = np.concatenate(columns) if columns else np.empty(0)
    solid = np.zeros(grid.shape[0], dtype=bool)  # columns link 1 crosses for every θ2
    if len(cols):
        hit = np.zeros(grid.shape[0], dtype=bool)
        hit[np.unique(grid.rasterize(np.stack([cols, np.zeros_like(cols)], 1)).nonzero()[0])] = True
        # a column whose neighbours are hit too lies strictly inside the swept θ1 range: its
        # centre angle crosses the obstacle, so it is occupied for every θ2 without a check;
        # the edge columns join the band
        left, right = (
            (np.roll(hit, 1), np.roll(hit, -1))
            if grid.torus
            else (np.r_[False, hit[:-1]], np.r_[hit[1:], False])
        )
        solid = hit & left & right
        band[hit & ~solid, :] = True
    band = band & ~solid[:, None]
    if check is False:
        return band | curves | solid[:, None]
    if check is None:
        check = PlanarScene(planar_points, planar_edges, planar_polygons, l1, l2).check
    c1, c2 = grid.centres()
    occupied = np.zeros(grid.shape, dtype=bool)
    labels, n = label(~band & ~solid[:, None], grid.torus)
    if n:
        # one configuration per region, away from the band where possible: the first cell
        # of each region whose neighbours are all in the region
        inner = labels * erode(labels > 0, 1, grid.torus)
        order = np.arange(labels.size)[::-1]
        first = np.zeros(n + 1, dtype=np.intp)
        first[labels.ravel()[::-1]] = order  # the last write wins: the first cell per label
        inner_first = np.full(n + 1, -1, dtype=np.intp)
        inner_first[inner.ravel()[::-1]] = order
        first = np.where(inner_first[:] >= 0, inner_first, first)
        i, j = np.unravel_index(first[1:], labels.shape)
        reps = np.stack([c1[i], c2[j]], axis=1)
        inside = np.asarray(check(reps), dtype=bool)
        occupied |= np.concatenate([[False], inside])[labels]
    bi, bj = band.nonzero()
    if len(bi):
        occupied[bi, bj] = check(np.stack([c1[bi], c2[bj]], axis=1))
    return occupied | curves | solid[:, None]
