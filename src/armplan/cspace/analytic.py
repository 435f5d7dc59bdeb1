"""The explicit C-space of a planar 2R arm with zero-thickness links, built analytically.

For a point obstacle p at distance d from the base and direction φ:

* link 2 touches p where a point of link 2 at distance s from the elbow lies on p; for each
  s in [|d − l1|, min(l2, l1 + d)] the triangle (l1, s, d) gives the angle α at the base by the
  law of cosines, hence both elbow branches θ1 = φ ∓ α, and θ1 + θ2 is the direction from the
  elbow to p (:mod:`armplan.cspace.curves`);
* if d ≤ l1 link 1 touches p on the whole line θ1 = φ, for every θ2.

Rotating p about the base shifts its C-obstacle along θ1 (point translation): the curves are
computed in the point's own direction φ. A segment's C-obstacle is the union of its points'
(set union); its boundary comes from the full s sweep at the two end points and the s = smin,
smax boundaries of the interior points. A polygon is the union of its edges, and by set
containment its C-obstacle's interior is enclosed by theirs. Where an edge is within reach of
link 1, link 1 crosses it for every θ2 on an interval of θ1 — the angle the edge's part inside
the circle of radius l1 subtends at the base — so those columns are solid, in closed form.

A disk (the section of a sphere, or of a cylinder or capsule along z) is bounded by a circle:
the s = smin and s = smax curves run along it as along an edge, and since it has no vertices
the envelope takes their place — link 2 tangent to the circle. Link 1 meets it on a θ1 interval
in closed form (up to tangency, or to the elbow on the circle).

A point obstacle's C-obstacle has measure zero (a curve): it is rasterised exactly, every
closed cell it meets, from its closed form as a graph θ2 = g(θ1)
(:func:`armplan.cspace.curves.point_curve_cells`). The boundary curves of segments and polygons
are sampled in one batch, refined until neighbours are at most half a cell apart, so each
rasterised curve is 8-connected — which separates 4-connected regions, the connectivity the
labelling uses (no morphological closing is needed; it would only widen the band). Every
enclosed region is decided by testing one configuration of it, every cell of the
band by its centre, exactly against the obstacles.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..angles import TWO_PI
from ..collision.obstacles import Obstacle
from ..pose import Pose
from .curves import (
    Curves,
    circle_crossings,
    disk_curves,
    edge_curves,
    point_curve_cells,
    sample_curves,
    sweep_curves,
    wrap,
)
from .grid import CGrid
from .morphology import erode, label
from .planar_check import PlanarScene
from .section import Disk, planar_shape

__all__ = [
    "AnalyticCSpace",
    "analytic_cspace",
    "build_analytic",
    "disk_intervals",
    "link1_intervals",
    "point_curve",
    "segment_boundary",
]

BASE_TOL = 1e-12  # [m] an obstacle this close to the base touches link 1 everywhere
ANGLE_TOL = 1e-12  # [rad] rounding of angles computed two ways
Check = Callable[[NDArray[np.float64]], NDArray[np.bool_]]  # configurations (m, 2) -> (m,) hit
THIN_TOL = 1e-9  # [rad, m] a measure-zero curve this close to a grid line touches both sides


def point_curve(p: NDArray[np.float64], l1: float, l2: float, step: float) -> NDArray[np.float64]:
    """C-points (m, 2) where link 2 passes through p, for every s in [smin, smax], sampled
    at most ``step`` [rad] apart."""
    samples = sample_curves(sweep_curves(np.asarray(p, np.float64), l1, l2, step), l1, l2, step)
    return samples.points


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
    parts = [edge_curves(np.array([a]), np.array([b]), l1, l2, step)]
    if endpoints:
        parts.append(sweep_curves(np.array([a, b]), l1, l2, step))
    pts = sample_curves(Curves.concat(parts), l1, l2, step).points
    return pts[np.isfinite(pts).all(axis=1)]


def link1_intervals(
    A: NDArray[np.float64], B: NDArray[np.float64], l1: float
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]] | None:
    """θ1 intervals (start (k,), width (k,) [rad]) on which link 1 crosses the edges
    A[i]→B[i] — the angle subtended at the base by each edge's part within the circle of
    radius l1 — and the directions [rad] of the edges' crossings of that circle. None if an
    edge passes through the base (link 1 then touches it everywhere)."""
    starts, widths = [], []
    crossings: list[float] = []
    for a, b in zip(A, B, strict=True):
        inside = np.hypot(*a) <= l1, np.hypot(*b) <= l1
        t = circle_crossings(a, b, l1)
        crossings.extend(math.atan2(*(a + tk * (b - a))[::-1]) for tk in t)
        lo = 0.0 if inside[0] else (float(t.min()) if len(t) else None)
        hi = 1.0 if inside[1] else (float(t.max()) if len(t) else None)
        if lo is None or hi is None or lo > hi:
            continue  # the edge stays outside the circle
        p, q = a + lo * (b - a), a + hi * (b - a)
        pq = q - p
        denom = float(pq @ pq)
        s = 0.0 if denom == 0 else min(1.0, max(0.0, -float(p @ pq) / denom))
        if np.hypot(*(p + s * pq)) <= BASE_TOL:
            return None
        phi_p, phi_q = math.atan2(p[1], p[0]), math.atan2(q[1], q[0])
        w = float(wrap(np.array(phi_q - phi_p)))  # a segment off the base subtends < π
        starts.append(phi_p if w >= 0 else phi_q)
        widths.append(abs(w))
    return np.array(starts), np.array(widths), np.array(crossings)


def disk_intervals(
    C: NDArray[np.float64], R: NDArray[np.float64], l1: float
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """θ1 intervals (start (k,), width (k,) [rad]) on which link 1 meets the disks (centres
    C (k, 2) off the base, radii R (k,)), and the directions [rad] where link 1's circle crosses
    their boundaries. Link 1 reaches a disk up to the angle where it is tangent to it, if the
    tangent point is within l1 of the base, else where the elbow lies on its circle."""
    d = np.hypot(C[:, 0], C[:, 1])
    phi = np.arctan2(C[:, 1], C[:, 0])
    with np.errstate(invalid="ignore", divide="ignore"):
        tangent = np.arcsin(np.clip(R / d, -1.0, 1.0))
        cos_elbow = (l1 * l1 + d * d - R * R) / (2.0 * l1 * d)
        elbow = np.arccos(np.clip(cos_elbow, -1.0, 1.0))
    reach = np.sqrt(np.maximum(d * d - R * R, 0.0)) <= l1
    half = np.where(reach, tangent, elbow)
    meets = d - R <= l1
    on_circle = np.abs(cos_elbow) <= 1.0
    crossings = np.concatenate([(phi - elbow)[on_circle], (phi + elbow)[on_circle]])
    return (phi - half)[meets], (2 * half)[meets], crossings


def _columns(grid: CGrid, theta1: NDArray[np.float64]) -> NDArray[np.bool_]:
    """(n1, 1): the columns holding the angles ``theta1`` [rad]."""
    cells = grid.rasterize(np.stack([theta1, np.zeros_like(theta1)], axis=1))
    return np.asarray(np.any(cells, axis=1))[:, None]


def _solid_columns(
    c1: NDArray[np.float64], starts: NDArray[np.float64], widths: NDArray[np.float64]
) -> NDArray[np.bool_]:
    """Columns whose centre angle lies in one of the closed intervals (to ``ANGLE_TOL``: link 1
    touching an edge's end collides, and a centre computed as exactly that angle may round
    to either side)."""
    if len(starts) == 0:
        return np.zeros(len(c1), dtype=bool)
    offset = (c1[:, None] - starts[None, :] + ANGLE_TOL) % TWO_PI
    return np.any(offset <= widths[None, :] + 2 * ANGLE_TOL, axis=1)


@dataclass(frozen=True)
class AnalyticCSpace:
    """The analytic construction's result: ``occupied`` (n1, n2), and its parts — the boundary
    ``band`` (cells decided by their centres), the ``thin`` cells of measure-zero C-obstacles,
    the ``solid`` columns of link 1 (n1,) — the number of enclosed ``regions`` and of
    configurations checked."""

    occupied: NDArray[np.bool_]
    band: NDArray[np.bool_]
    thin: NDArray[np.bool_]
    solid: NDArray[np.bool_]
    regions: int
    checks: int


def analytic_cspace(
    obstacles: Sequence[Obstacle],
    l1: float,
    l2: float,
    grid: CGrid,
    frames: dict | None = None,
    check: Check | None = None,
) -> NDArray[np.bool_]:
    """Occupancy (n1, n2) of the C-obstacles of ``obstacles`` for a 2R arm with links l1, l2
    (the ``occupied`` grid of :func:`build_analytic`, which documents the arguments)."""
    return build_analytic(obstacles, l1, l2, grid, frames, check).occupied


def build_analytic(
    obstacles: Sequence[Obstacle],
    l1: float,
    l2: float,
    grid: CGrid,
    frames: dict | None = None,
    check: Check | None = None,
) -> AnalyticCSpace:
    """The C-obstacles of ``obstacles`` (frames: base←frame poses) for a 2R arm with links
    l1, l2 on ``grid``.

    ``check(Q) -> (m,) bool`` is an exact collision test of configurations (m, 2); by default
    the closed-form planar test of :mod:`armplan.cspace.planar_check` (independent of coal;
    :meth:`CollisionWorld.in_collision_batch` also fits). Every enclosed region is decided by
    one configuration and the cells of the boundary band by their centres, so the result is
    the set of cells whose centre collides — the definition of the sampled C-space — at the
    cost of checking the band only.

    Point obstacles with zero-thickness links have a C-obstacle of measure zero (a curve, and
    the column θ1 = φ if d ≤ l1): it is kept as every closed cell the curve meets, in closed
    form (:func:`armplan.cspace.curves.point_curve_cells`), since no cell centre lies on it —
    :func:`armplan.cspace.sampled.touched_cells` is its ground truth.
    """
    frames = frames or {}
    step = 0.5 * float(np.min(grid.cell_size()))
    c1, c2 = grid.centres()
    points: list[NDArray[np.float64]] = []
    edges: list[tuple[NDArray[np.float64], NDArray[np.float64]]] = []
    polygons: list[NDArray[np.float64]] = []
    vertices: list[NDArray[np.float64]] = []
    disks: list[Disk] = []
    for obstacle in obstacles:
        frame = Pose.identity() if obstacle.frame in ("base", "world") else frames[obstacle.frame]
        shape = planar_shape(obstacle, frame)
        if isinstance(shape, Disk):
            if math.hypot(*shape.centre) <= shape.radius + BASE_TOL:
                return _everything(grid)  # the base inside the disk
            disks.append(shape)
            continue
        if isinstance(shape, np.ndarray):
            if math.hypot(shape[0], shape[1]) <= BASE_TOL:
                return _everything(grid)  # the base lies on link 1 everywhere
            points.append(shape)
            continue
        edges.extend(shape)
        if len(shape) >= 3:
            polygons.append(np.array([a for a, _ in shape]))
        vertices.extend(np.unique(np.array([v for e in shape for v in e]), axis=0))
    P = np.array(points).reshape(-1, 2)
    A = np.array([a for a, _ in edges]).reshape(-1, 2)
    B = np.array([b for _, b in edges]).reshape(-1, 2)
    intervals = link1_intervals(A, B, l1)
    if intervals is None:
        return _everything(grid)  # an edge through the base
    C = np.array([d.centre for d in disks]).reshape(-1, 2)
    R = np.array([d.radius for d in disks])
    disk_starts, disk_widths, disk_crossings = disk_intervals(C, R, l1)

    vertex_sweeps = sweep_curves(np.array(vertices).reshape(-1, 2), l1, l2, step)
    curves = [vertex_sweeps, edge_curves(A, B, l1, l2, step), disk_curves(C, R, l1, l2, step)]
    samples = sample_curves(Curves.concat(curves), l1, l2, step)
    band = grid.rasterize(samples.points[np.isfinite(samples.points).all(axis=1)])
    thin = np.zeros(grid.shape, dtype=bool)
    for p in P:
        thin |= point_curve_cells(grid, p, l1, l2, THIN_TOL)
    near = np.hypot(P[:, 0], P[:, 1]) <= l1  # link 1 passes through these on a line θ1 = φ
    if near.any():
        phi = np.arctan2(P[near, 1], P[near, 0])
        phi = np.concatenate([phi - THIN_TOL, phi + THIN_TOL])  # on a grid line: both columns
        thin |= _columns(grid, phi)
    starts, widths, crossings = (
        np.concatenate(x)
        for x in zip(intervals, (disk_starts, disk_widths, disk_crossings), strict=True)
    )
    solid = _solid_columns(c1, starts, widths)[:, None]  # link 1 meets an obstacle for every θ2
    if len(crossings):
        # with the elbow where an edge crosses its circle (s = 0 on the s = smin curve) link 2
        # touches the edge for every θ2: a line θ1 = φ that no sampling of that singular
        # curve resolves, so its columns join the band
        band |= _columns(grid, crossings)
    band &= ~solid
    if check is None:
        check = PlanarScene(points, edges, polygons, l1, l2, disks=(C, R)).check
    labels, n, ri, rj = _regions(~band & ~solid, grid.torus)
    bi, bj = band.nonzero()
    # the regions' configurations and the band's centres, checked in one call
    Q = np.stack([c1[np.concatenate([ri, bi])], c2[np.concatenate([rj, bj])]], axis=1)
    hit = np.asarray(check(Q), dtype=bool)
    occupied = np.concatenate([[False], hit[:n]])[labels]
    occupied[bi, bj] = hit[n:]
    return AnalyticCSpace(occupied | thin | solid, band, thin, solid[:, 0], n, n + len(bi))


def _regions(
    free: NDArray[np.bool_], torus: bool
) -> tuple[NDArray[np.intp], int, NDArray[np.intp], NDArray[np.intp]]:
    """Labels (n1, n2) of the 4-connected regions of ``free`` (1..n), n, and one cell (i, j)
    per region, away from the band where possible: the first cell of each region whose
    neighbours are all in the region. A grid free everywhere (no band: points only) is one
    region."""
    if free.all():
        return np.ones(free.shape, dtype=np.intp), 1, np.zeros(1, np.intp), np.zeros(1, np.intp)
    labels, n = label(free, torus)
    inner = labels * erode(labels > 0, 1, torus)
    order = np.arange(labels.size)[::-1]
    first = np.zeros(n + 1, dtype=np.intp)
    first[labels.ravel()[::-1]] = order  # the last write wins: the first cell per label
    inner_first = np.full(n + 1, -1, dtype=np.intp)
    inner_first[inner.ravel()[::-1]] = order
    ri, rj = np.unravel_index(np.where(inner_first >= 0, inner_first, first)[1:], labels.shape)
    return labels, n, ri, rj


def _everything(grid: CGrid) -> AnalyticCSpace:
    full, empty = np.ones(grid.shape, dtype=bool), np.zeros(grid.shape, dtype=bool)
    return AnalyticCSpace(full, empty, empty, np.ones(grid.shape[0], dtype=bool), 0, 0)
