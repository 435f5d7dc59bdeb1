"""A collision world's sphere model, laid out for the compiled clearance kernel.

:class:`Clearance` turns a :class:`~armplan.collision.world.CollisionWorld` into the arrays of
:mod:`armplan.collision.clearance_kernel`: the kinematic tree, each moving geometry's sphere
cover (:mod:`armplan.collision.spheres`) in its joint's frame, each geometry fixed to the world
(an obstacle, a base link) as an *anchor* with a distance function, and the world's checked
pairs in the order of ``world.geometry.collisionPairs`` with their margins. The world asks it
for verdicts and bounds; where the bound cannot decide, coal does (see the world).

Theorem: for each pair, ``d(A, B) >= min over A's balls of d(ball, B)`` because A lies in the
union of its balls; so a bound above the margin means coal's distance is above it too (up to
:data:`~armplan.collision.gjk_kernel.TOLERANCE`). A witness ball inside A (or a point
of A's triangles) that meets B means A meets B; so does a tetrahedron of points of A - B
around the origin where A and B are their convex descriptors
(:mod:`armplan.collision.gjk_kernel`); and a core of a mesh A (a ball inside its closed
surface) that holds a point of a solid B when B also reaches outside A's hull (B crosses A's
triangles), or meets a core of a mesh B when each reaches outside the other's hull (their
surfaces cross; :mod:`armplan.collision.cores`).
"""

from __future__ import annotations

import functools
from typing import Any

import coal
import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..robot.sweep import geometry_sweep_radii
from . import clearance_kernel as kernel
from . import gjk_kernel as gjk
from .spheres import CELL_M, cover, swept_radius

__all__ = ["Clearance", "kernel_array"]

# fewer rows than this are checked on the calling thread: a parallel region costs ~80 µs to
# start, about 8 Panda configurations
SERIAL_ROWS = 32


def _row(R: NDArray[np.float64]) -> list[float]:
    return [float(v) for v in np.asarray(R, dtype=float).reshape(9)]


def _anchor(shape: coal.CollisionGeometry, M: Any, cell: float) -> tuple[int, list[float]]:
    """The kernel's kind and parameters of a shape fixed at world placement ``M`` (pin.SE3)."""
    R, t = np.asarray(M.rotation, dtype=float), np.asarray(M.translation, dtype=float)
    swept = swept_radius(shape)
    if isinstance(shape, coal.Sphere):
        return kernel.SPHERE, [*t, shape.radius + swept]
    if isinstance(shape, coal.Capsule):
        a = t - R[:, 2] * shape.halfLength
        d = 2 * R[:, 2] * shape.halfLength
        return kernel.CAPSULE, [*a, *d, float(d @ d), shape.radius + swept]
    if isinstance(shape, coal.Box):
        return kernel.BOX, [*t, *_row(R), *np.asarray(shape.halfSide), swept]
    if isinstance(shape, coal.Cylinder):
        return kernel.CYLINDER, [*t, *_row(R), shape.radius, shape.halfLength, swept]
    if isinstance(shape, coal.ConvexBase) and shape.num_normals_and_offsets > 0:
        normals = np.asarray(shape.normals(), dtype=float) @ R.T
        offsets = np.asarray(shape.offsets(), dtype=float) - normals @ t
        planes = np.column_stack([normals, offsets]).reshape(-1)
        return kernel.POLYTOPE, [swept, float(len(normals)), *planes]
    balls = cover(shape, cell)
    centres = balls.centres @ R.T + t
    flat = np.column_stack([centres, balls.radii]).reshape(-1)
    centre, radius = balls.bounding
    return kernel.BALLS, [float(len(balls)), *(R @ centre + t), radius, *flat]


class Clearance:
    """The kernel's view of ``world`` (a CollisionWorld): see the module doc. ``cell`` [m] is
    the cover's piece size."""

    def __init__(self, world: Any, cell: float = CELL_M) -> None:
        robot, geom = world.robot, world.geometry
        model = robot.model
        self.world = world
        J = model.njoints
        parent = np.zeros(J, dtype=np.int64)
        jR = np.tile(np.eye(3), (J, 1, 1))
        jt = np.zeros((J, 3))
        kind = np.zeros(J, dtype=np.int64)
        axis = np.zeros((J, 3))
        column = np.zeros(J, dtype=np.int64)
        mult = np.zeros(J)
        offset = np.zeros(J)
        for j in robot.chain.all_joints:
            parent[j.index] = j.parent
            jR[j.index], jt[j.index] = j.placement_rotation, j.placement_translation
            kind[j.index] = 0 if j.kind == "revolute" else 1
            axis[j.index] = j.axis
            column[j.index], mult[j.index], offset[j.index] = j.idx_v, j.multiplier, j.offset
        self.tree = (parent, jR, jt, kind, axis, column, mult, offset)

        objects = list(geom.geometryObjects)
        moving = [i for i, o in enumerate(objects) if o.parentJoint != 0]
        self.geometry_index = {gid: k for k, gid in enumerate(moving)}  # world id → kernel
        gjoint, gbound, gradius = [], [], []
        ball_start, ball_local, ball_radius = [0], [], []
        wit_start, wit_local, wit_radius = [0], [], []
        core_start, core_local, core_radius = [0], [], []
        for gid in moving:
            obj = objects[gid]
            balls = cover(obj.geometry, cell)
            R, t = np.asarray(obj.placement.rotation), np.asarray(obj.placement.translation)
            centre, radius = balls.bounding
            gjoint.append(obj.parentJoint)
            gbound.append(R @ centre + t)
            gradius.append(radius)
            ball_local.append(balls.centres @ R.T + t)
            ball_radius.append(balls.radii)
            ball_start.append(ball_start[-1] + len(balls))
            wit_local.append(balls.inner_centres.reshape(-1, 3) @ R.T + t)
            wit_radius.append(balls.inner_radii)
            wit_start.append(wit_start[-1] + len(balls.inner_radii))
            core_local.append(balls.core_centres.reshape(-1, 3) @ R.T + t)
            core_radius.append(balls.core_radii)
            core_start.append(core_start[-1] + len(balls.core_radii))
        self.balls = int(ball_start[-1])
        self.geom = (
            np.array(gjoint, dtype=np.int64),
            np.array(gbound, dtype=float).reshape(-1, 3),
            np.array(gradius, dtype=float),
            np.array(ball_start, dtype=np.int64),
            _stack(ball_local),
            _concat(ball_radius),
            np.array(wit_start, dtype=np.int64),
            _stack(wit_local),
            _concat(wit_radius),
            np.array(core_start, dtype=np.int64),
            _stack(core_local),
            _concat(core_radius),
        )

        fixed = sorted({i for p in geom.collisionPairs for i in (p.first, p.second)} - set(moving))
        self.anchor_index = {gid: k for k, gid in enumerate(fixed)}
        akind: list[int] = []
        astart: list[int] = []
        params: list[float] = []
        for gid in fixed:
            k, values = _anchor(objects[gid].geometry, objects[gid].placement, cell)
            akind.append(k)
            astart.append(len(params))
            params.extend(values)
        self.anchors = (
            np.array(akind, dtype=np.int64),
            np.array(astart, dtype=np.int64),
            np.array(params, dtype=float),
        )

        described = [_convex(objects[gid].geometry) for gid in moving]
        for gid in fixed:
            k, R, t, dim, radius, pts = _convex(objects[gid].geometry)
            M = objects[gid].placement  # the anchor's placement is the world's
            described.append(
                (
                    k,
                    np.asarray(M.rotation, dtype=float),
                    np.asarray(M.translation, dtype=float),
                    dim,
                    radius,
                    pts,
                )
            )
        self.convex = _convex_arrays(
            [(k, *_placed_in(objects[gid].placement, R, t), dim, radius, pts)
             for gid, (k, R, t, dim, radius, pts) in zip(moving, described, strict=False)]
            + described[len(moving):]
        )  # fmt: skip

        first, second, self_pair = [], [], []
        for p in geom.collisionPairs:
            a, b = p.first, p.second
            if a not in self.geometry_index:
                a, b = b, a
            first.append(self.geometry_index[a])
            if b in self.geometry_index:
                second.append(self.geometry_index[b])
                self_pair.append(True)
            else:
                second.append(self.anchor_index[b])
                self_pair.append(False)
        self.world_pairs = [(p.first, p.second) for p in geom.collisionPairs]
        self.pairs = (
            np.array(first, dtype=np.int64),
            np.array(second, dtype=np.int64),
            np.array(self_pair, dtype=np.bool_),
            np.array(world.pair_margins, dtype=float),
        )

    @functools.cached_property
    def pair_radii(self) -> NDArray[np.float64]:
        """(dof, npairs) [m per rad; per m for prismatic joints]: how fast each pair's distance
        can change, ``Σ_j R_jp |Δq_j|`` along a straight motion. A joint that carries both
        geometries of a self pair moves them rigidly together (their distance stays), so a
        self pair counts only the joints that carry one of its geometries and not the other,
        each with the sweep radius of the geometry it carries
        (:func:`~armplan.robot.sweep.geometry_sweep_radii`); a pair with a fixed geometry
        counts every joint that moves the other."""
        world = self.world
        robot = world.robot
        per_geometry = geometry_sweep_radii(robot, world.geometry)
        model = robot.model
        column = {j.index: j.idx_v for j in robot.chain.all_joints}
        carried = np.zeros((robot.dof, world.geometry.ngeoms), dtype=bool)
        for gid, obj in enumerate(world.geometry.geometryObjects):
            j = obj.parentJoint
            while j > 0:  # the joints on the way from the base carry it
                carried[column[j], gid] = True
                j = model.parents[j]
        radii = np.zeros((robot.dof, len(self.world_pairs)))
        for p, (a, b) in enumerate(self.world_pairs):
            only_a, only_b = carried[:, a] & ~carried[:, b], carried[:, b] & ~carried[:, a]
            radii[:, p] = np.where(only_a, per_geometry[:, a], 0.0) + np.where(
                only_b, per_geometry[:, b], 0.0
            )
        radii.setflags(write=False)
        return radii

    def verdicts(self, Q: NDArray[np.float64], threads: int = 1) -> NDArray[np.int8]:
        """FREE / COLLIDING / UNDECIDED (N,) of the kernel for configurations ``Q`` (N, dof)."""
        Q = kernel_array(Q)
        if len(self.pairs[0]) == 0:
            return np.full(len(Q), kernel.FREE, dtype=np.int8)
        if threads <= 1 or len(Q) < SERIAL_ROWS:
            return kernel.verdicts_serial(
                Q, self.tree, self.geom, self.anchors, self.pairs, self.convex
            )
        return kernel.verdicts(
            Q, self.tree, self.geom, self.anchors, self.pairs, self.convex, threads
        )

    def bounds(
        self, Q: NDArray[np.float64], threads: int = 1
    ) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
        """Lower bounds (N,) [m] of the smallest signed distance minus margin, and where a
        witness proves a collision."""
        Q = kernel_array(Q)
        if len(self.pairs[0]) == 0:
            return np.full(len(Q), np.inf), np.zeros(len(Q), dtype=bool)
        if threads <= 1 or len(Q) < SERIAL_ROWS:
            return kernel.bounds_serial(
                Q, self.tree, self.geom, self.anchors, self.pairs, self.convex
            )
        return kernel.bounds(
            Q, self.tree, self.geom, self.anchors, self.pairs, self.convex, threads
        )


def kernel_array(x: ArrayLike) -> NDArray[np.float64]:
    """``x`` as the kernels' arrays are typed: C-contiguous float64, writeable. numba compiles
    a read-only array as a type of its own, so a frozen path (a PlanResult's) compiled every
    kernel it met a second time: 13 s of the first demo."""
    arr = np.ascontiguousarray(x, dtype=np.float64)
    return arr if arr.flags.writeable else arr.copy()


def _convex(
    shape: coal.CollisionGeometry,
) -> tuple[int, NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], float,
           NDArray[np.float64]]:  # fmt: skip
    """The kernel's convex superset of ``shape`` in its own frame: (kind, rotation,
    translation, dims, radius, points). Spheres and capsules are points grown by their radius,
    boxes and cylinders exact, a convex polytope its vertices, a mesh the convex hull of its
    vertices (coal's, as the world's hull distances use); anything else has none
    (``CX_NONE``). Every kind is grown by coal's swept-sphere radius."""
    eye, zero, no_points = np.eye(3), np.zeros(3), np.zeros((0, 3))
    swept = swept_radius(shape)
    if isinstance(shape, coal.Sphere):
        return gjk.CX_POINTS, eye, zero, zero, shape.radius + swept, np.zeros((1, 3))
    if isinstance(shape, coal.Capsule):
        ends = np.array([[0.0, 0.0, -shape.halfLength], [0.0, 0.0, shape.halfLength]])
        return gjk.CX_POINTS, eye, zero, zero, shape.radius + swept, ends
    if isinstance(shape, coal.Box):
        return gjk.CX_BOX, eye, zero, np.asarray(shape.halfSide, dtype=float), swept, no_points
    if isinstance(shape, coal.Cylinder):
        dims = np.array([shape.radius, shape.halfLength, 0.0])
        return gjk.CX_CYLINDER, eye, zero, dims, swept, no_points
    if isinstance(shape, coal.ConvexBase):
        points = np.asarray(shape.points(), dtype=float).reshape(-1, 3)
        return gjk.CX_POINTS, eye, zero, zero, swept, points
    if isinstance(shape, coal.BVHModelBase):
        mesh = shape.clone()
        mesh.buildConvexRepresentation(False)
        points = np.asarray(mesh.convex.points(), dtype=float).reshape(-1, 3)
        return gjk.CX_HULL, eye, zero, zero, 0.0, points
    return gjk.CX_NONE, eye, zero, zero, 0.0, no_points


def _placed_in(
    M: Any, R: NDArray[np.float64], t: NDArray[np.float64]
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """A frame (R, t) in a geometry's own frame, expressed in its joint's frame (the
    geometry's placement ``M``, pin.SE3)."""
    MR, Mt = np.asarray(M.rotation, dtype=float), np.asarray(M.translation, dtype=float)
    return MR @ R, MR @ t + Mt


def _convex_arrays(items: list[tuple[Any, ...]]) -> tuple[NDArray[Any], ...]:
    """The kernel's convex descriptors (kind, R, t, dims, radius, points) as arrays: kinds
    (N,), rotations (N, 3, 3), translations (N, 3), dims (N, 3), radii (N,), the start of
    each one's points (N + 1,) and the points (P, 3)."""
    starts = np.cumsum([0, *(len(it[5]) for it in items)]).astype(np.int64)
    return (
        np.array([it[0] for it in items], dtype=np.int64),
        np.ascontiguousarray(np.array([it[1] for it in items], dtype=float).reshape(-1, 3, 3)),
        np.ascontiguousarray(np.array([it[2] for it in items], dtype=float).reshape(-1, 3)),
        np.ascontiguousarray(np.array([it[3] for it in items], dtype=float).reshape(-1, 3)),
        np.array([it[4] for it in items], dtype=float),
        starts,
        _stack([np.asarray(it[5], dtype=float).reshape(-1, 3) for it in items]),
    )


def _stack(parts: list[NDArray[np.float64]]) -> NDArray[np.float64]:
    return np.ascontiguousarray(np.vstack(parts) if parts else np.zeros((0, 3)))


def _concat(parts: list[NDArray[np.float64]]) -> NDArray[np.float64]:
    return np.ascontiguousarray(np.concatenate(parts) if parts else np.zeros(0))
