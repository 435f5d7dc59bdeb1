"""The collision world: a robot's collision geometry plus world obstacles, checked by coal.

Built on Pinocchio's GeometryModel. Robot geometry comes from the URDF (self-collision pairs on
the same or adjacent links and the SRDF's disabled pairs are removed, see
:func:`armplan.robot.loaders.build_geometry`), or, with ``link_radius``, is rebuilt as one
capsule per link along the segment from each joint to the next (to the end-effector frame for
the last link): a radius of 0 gives true segments, exact for coal's GJK; a chain without length
(the point robot of :mod:`armplan.robot.point2d`) becomes a sphere, radius 0 a point.
``inflation`` instead grows the URDF's convex shapes by a swept-sphere radius (not meshes).
Obstacles sit on the universe joint, placed in the base frame or in a named frame (a camera,
with its base←camera pose given in ``frames``). Only robot–obstacle and the robot's own self
pairs are checked.

Pairs whose answer never changes are decided once, when the world is built: a robot geometry
fixed to the world (on the universe joint, like a base link) against an obstacle. One that
collides is an error naming the pair (``on_fixed_collision="error"``, the default: such a world
collides in every configuration), or a warning after which the pair is ignored (``"warn"``).
``allowed`` names further pairs never to check, by link, geometry or obstacle name. Queries go
through coal's broad phase, so only pairs whose bounding boxes overlap reach the narrow phase:
single configurations through a spatially sorted sweep-and-prune manager (SSaP, the fastest
here), batches through Pinocchio's pool of dynamic AABB-tree managers (the only pool it binds).
Both give the narrow phase's verdicts (``armplan bench collision`` counts mismatches on every
run); coal's plain sweep-and-prune and AABB-tree-array managers did not (see the CHANGELOG) and
are not used. The broad phase leaves a bounding box without volume (a point obstacle, a zero-
radius stick link) unplaced, at its local position, where it is paired with the wrong shapes: a
world holding one is checked pair by pair (``broadphase`` is then False). Every step is measured
by ``armplan bench collision``.

Three pitfalls of the pinned wheels (pin 4.1 / coal 3.0.3), all switched off by
:func:`reliable_requests` in every GeometryData armplan uses, the parallel pool's included:

* Pinocchio creates its collision requests with ``enable_cached_gjk_guess = True``: GJK starts
  from the previous query's result. Reused across configurations this gave wrong answers — 428
  of 2,000 random IRB 120 configurations with one box reported free while a fresh GeometryData
  and coal's distance said "collision".
* It also sets ``enable_contact = False``, and coal's GJK-only intersection test then missed deep
  cylinder–cylinder penetrations (link_4 against link_6 of the IRB 120, 2.4 cm deep, confirmed by
  sampling points of one cylinder inside the other) that ``coal.collide`` with contacts, and
  ``coal.distance``, report. With contacts on, collisions and the sign of the distance agree.
* GJK stops at ``gjk_tolerance = 1e-6`` m by default, so contacts of zero-thickness links are
  decided only to about a micrometre: a planar arm whose tip was 6.5e-7 m outside a triangle
  was reported colliding. armplan asks for 1e-9 m (:data:`GJK_TOLERANCE`), which costs nothing
  measurable (five-obstacle sampled C-space, IRB 120 batches) and makes coal agree with the
  closed-form planar tests of :mod:`armplan.cspace.planar_check`.
"""

from __future__ import annotations

import numbers
import threading
import warnings
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Literal

import coal
import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike, NDArray

from ..errors import CollisionSetupError, InvalidArgumentError, UnknownFrameError
from ..pose import Pose
from ..robot.model import Robot
from .clearance import Clearance
from .clearance_kernel import COLLIDING, UNDECIDED
from .obstacles import BASE, Obstacle

__all__ = ["CollisionWorld", "DistanceResult", "FixedCollisionWarning", "reliable_requests"]

OBSTACLE_PREFIX = "obstacle:"
GJK_TOLERANCE = 1e-9  # [m] coal's default is 1e-6 (see the module doc)


@dataclass(frozen=True)
class DistanceResult:
    """Smallest signed distance [m] over the checked pairs (negative: penetration depth), the
    two geometry names and the nearest points (3,) on each, in the base frame."""

    distance: float
    pair: tuple[str, str]
    points: tuple[NDArray[np.float64], NDArray[np.float64]]


def reliable_requests(
    gdata: pin.GeometryData, margin: float | Sequence[float] = 0.0
) -> pin.GeometryData:
    """Every collision request of ``gdata`` without GJK warm start, with contacts and GJK
    tolerance :data:`GJK_TOLERANCE`, every distance request with that tolerance too (see the
    module doc), and coal's security margin ``margin`` [m] (pairs closer than it collide; one
    value, or one per pair); returns ``gdata``."""
    margins = (
        [float(margin)] * len(gdata.collisionRequests)
        if isinstance(margin, int | float)
        else [float(m) for m in margin]
    )
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)  # the flag is marked deprecated
        for request, pair_margin in zip(gdata.collisionRequests, margins, strict=True):
            request.enable_cached_gjk_guess = False
            request.gjk_initial_guess = coal.GJKInitialGuess.DefaultGuess
            request.enable_contact = True
            request.gjk_tolerance = GJK_TOLERANCE
            request.security_margin = pair_margin
        for request in gdata.distanceRequests:
            request.gjk_tolerance = GJK_TOLERANCE
    return gdata


class FixedCollisionWarning(UserWarning):
    """A geometry fixed to the world overlaps an obstacle; the pair is ignored from then on."""


def _has_volume(shape: coal.CollisionGeometry) -> bool:
    """Whether ``shape``'s bounding box has volume: coal's broad phase leaves a flat or empty
    box (a point, a zero-radius capsule) where it was, unplaced (checked)."""
    shape.computeLocalAABB()  # meshes from the URDF have none until asked
    box = shape.aabb_local
    return bool(np.all(np.asarray(box.max_) - np.asarray(box.min_) > 0))


def _with_hulls(geometry: pin.GeometryModel) -> pin.GeometryModel:
    """A copy of ``geometry`` (same objects, placements and pairs) with each mesh replaced by
    the convex hull of its vertices."""
    hulls = geometry.copy()
    for obj in hulls.geometryObjects:
        if isinstance(obj.geometry, coal.BVHModelBase):
            shape = obj.geometry.clone()
            shape.buildConvexRepresentation(False)
            obj.geometry = shape.convex
    return hulls


def _se3(pose: Pose) -> pin.SE3:
    return pin.SE3(pose.rotation, pose.position)


# [m] a radius (link or inflation) this small is rounding, not a thickness (1e-300 divided by
# zero in the C-space's curves), this large a unit mistake (1e300 overflowed its sections)
MIN_RADIUS, MAX_RADIUS = 1e-9, 1e3
_BUILD_LOCK = threading.Lock()  # one sphere model per world, whichever thread asks first


class CollisionWorld:
    """A robot among obstacles.

    Args:
        robot: the robot (its collision model, or stick links with ``link_radius``).
        obstacles: world obstacles.
        frames: named frames, each the pose of that frame in the base frame (base←frame).
        link_radius: rebuild the robot as capsules of this radius [m] along its links.
        inflation: grow the URDF's convex collision shapes by this radius [m].
        allowed: pairs never checked, each two names of links, robot geometries or obstacles
            (see :meth:`geometry_names`); an unknown name is an InvalidArgumentError listing
            the valid ones.
        on_fixed_collision: a geometry fixed to the world overlapping an obstacle raises
            CollisionSetupError (``"error"``) or warns FixedCollisionWarning and ignores the
            pair (``"warn"``).
        margin: how far [m] every robot point may be from where it is checked: a
            configuration collides when a robot–obstacle pair is closer than the margin or a
            self pair closer than twice it (both links may move; coal's ``security_margin``
            per pair, broad phase included, checked against signed distances). Fixed pairs are
            decided without it; distances ignore it.

    Attributes:
        fixed_pairs: geometry id pairs decided at construction (never checked per query).
        fixed_collisions: names of those pairs found colliding (only with ``"warn"``).
    """

    def __init__(
        self,
        robot: Robot,
        obstacles: Sequence[Obstacle] = (),
        frames: Mapping[str, Pose] | None = None,
        link_radius: float | None = None,
        inflation: float = 0.0,
        allowed: Iterable[tuple[str, str]] = (),
        on_fixed_collision: Literal["error", "warn"] = "error",
        margin: float = 0.0,
    ) -> None:
        if on_fixed_collision not in ("error", "warn"):
            raise InvalidArgumentError(
                f"on_fixed_collision must be 'error' or 'warn', got {on_fixed_collision!r}"
            )
        if not (np.isfinite(margin) and margin >= 0):
            raise InvalidArgumentError(f"margin must be >= 0 m, got {margin}")
        numeric = isinstance(inflation, numbers.Real) and not isinstance(inflation, bool)
        if not (numeric and (inflation == 0 or MIN_RADIUS <= inflation <= MAX_RADIUS)):
            raise InvalidArgumentError(
                f"inflation must be 0 or in [{MIN_RADIUS:g}, {MAX_RADIUS:g}] m, got {inflation!r}"
            )
        if isinstance(obstacles, Obstacle) or not isinstance(obstacles, Iterable):
            raise InvalidArgumentError(
                f"obstacles must be a list of obstacles, got {type(obstacles).__name__} (wrap a "
                "single one in a list)"
            )
        bad = [type(o).__name__ for o in obstacles if not isinstance(o, Obstacle)]
        if bad:
            raise InvalidArgumentError(f"obstacles must be Obstacle objects, got {bad}")
        for name, pose in dict(frames or {}).items():
            if not isinstance(pose, Pose):
                raise InvalidArgumentError(
                    f"frames[{name!r}] must be a Pose (base ← frame), got {type(pose).__name__}"
                )
        self.robot = robot
        self.margin = float(margin)
        self.inflation = float(inflation)
        self.on_fixed_collision = on_fixed_collision
        self.frames = {BASE: Pose.identity(), "world": Pose.identity(), **dict(frames or {})}
        self.obstacles = tuple(obstacles)
        self.link_radius = link_radius
        self.checks = 0  # configurations checked
        self.exact_checks = 0  # of those, decided by coal (the sphere kernel could not)
        self.distance_queries = 0
        if link_radius is not None:
            numeric_radius = isinstance(link_radius, numbers.Real) and not isinstance(
                link_radius, bool
            )
            if not (
                numeric_radius and (link_radius == 0 or MIN_RADIUS <= link_radius <= MAX_RADIUS)
            ):
                raise InvalidArgumentError(
                    f"link_radius must be 0 or in [{MIN_RADIUS:g}, {MAX_RADIUS:g}] m, "
                    f"got {link_radius!r}"
                )
            geom = self._stick_links(link_radius)
        else:
            geom = robot.collision_model.copy()
            if inflation:
                self._inflate(geom, inflation)
        robot_ids = list(range(geom.ngeoms))
        pairs = (
            [(p.first, p.second) for p in robot.collision_model.collisionPairs]
            if link_radius is None
            else self._stick_self_pairs(geom)
        )
        self._obstacle_ids: dict[str, list[int]] = {}
        for obstacle in self.obstacles:
            placement = self.frame_pose(obstacle.frame)
            label = obstacle.name or type(obstacle).__name__.lower()
            for k, (shape, pose) in enumerate(obstacle.parts()):
                oid = geom.addGeometryObject(
                    pin.GeometryObject(
                        f"{OBSTACLE_PREFIX}{label}#{k}", 0, _se3(placement @ pose), shape
                    )
                )
                self._obstacle_ids.setdefault(label, []).append(oid)
                pairs.extend((rid, oid) for rid in robot_ids)
        self.geometry = geom
        self.allowed = tuple((str(a), str(b)) for a, b in allowed)
        skipped = self._allowed_pairs(self.allowed)
        pairs = [p for p in pairs if p not in skipped]
        self.fixed_pairs, self.fixed_collisions = self._decide_fixed(pairs, on_fixed_collision)
        fixed = set(self.fixed_pairs)
        geom.removeAllCollisionPairs()
        for a, b in pairs:
            if (a, b) not in fixed:
                geom.addCollisionPair(pin.CollisionPair(a, b))
        obstacle_ids = {i for ids in self._obstacle_ids.values() for i in ids}
        # every robot point moves by at most the margin: two links may close twice that
        self.pair_margins = tuple(
            self.margin * (1.0 if p.first in obstacle_ids or p.second in obstacle_ids else 2.0)
            for p in geom.collisionPairs
        )
        # coal's broad phase does not place zero-volume boxes (points, zero-radius capsules):
        # such worlds are checked pair by pair
        self.broadphase = all(_has_volume(o.geometry) for o in geom.geometryObjects)
        self._local = threading.local()  # Data, GeometryData, broad phase, pool per thread

    def every_pair_geometry(self) -> pin.GeometryModel:
        """A copy of the checked geometry with the pairs decided at construction put back:
        what a reference that checks everything (no shortcut) needs."""
        geom = self.geometry.copy()
        for a, b in self.fixed_pairs:
            geom.addCollisionPair(pin.CollisionPair(a, b))
        return geom

    def expanded(self, margin: float) -> CollisionWorld:
        """The same world with ``margin`` [m] more security margin: a configuration collides
        when any checked pair is closer than the total. Fixed pairs stay decided as here."""
        return CollisionWorld(
            self.robot,
            self.obstacles,
            self.frames,
            link_radius=self.link_radius,
            inflation=self.inflation,
            allowed=self.allowed,
            on_fixed_collision=self.on_fixed_collision,
            margin=self.margin + margin,
        )

    # construction -----------------------------------------------------------------------------
    def frame_pose(self, frame: str) -> Pose:
        """base←frame for a named frame. Raises UnknownFrameError listing the frames."""
        if frame not in self.frames:
            raise UnknownFrameError(
                f"unknown frame {frame!r} for an obstacle; frames: {', '.join(self.frames)}"
            )
        return self.frames[frame]

    def geometry_names(self) -> dict[str, dict[str, list[int]]]:
        """Names ``allowed`` accepts, by kind ("links", "geometries", "obstacles"), each with
        its geometry ids: a link stands for all its geometries, an obstacle for all its parts."""
        links: dict[str, list[int]] = {}
        geometries: dict[str, list[int]] = {}
        frames = self.robot.model.frames
        obstacle_ids = {i for ids in self._obstacle_ids.values() for i in ids}
        for gid, obj in enumerate(self.geometry.geometryObjects):
            if gid in obstacle_ids:
                continue
            geometries[obj.name] = [gid]
            if obj.parentFrame < len(frames):
                links.setdefault(frames[obj.parentFrame].name, []).append(gid)
        return {"links": links, "geometries": geometries, "obstacles": dict(self._obstacle_ids)}

    def _label(self, gid: int) -> str:
        """The name a user gives for geometry ``gid``: its obstacle's or its link's."""
        for kind in ("obstacles", "links"):
            for name, ids in self.geometry_names()[kind].items():
                if gid in ids:
                    return name
        return str(self.geometry.geometryObjects[gid].name)

    def _allowed_pairs(self, allowed: Sequence[tuple[str, str]]) -> set[tuple[int, int]]:
        if not allowed:
            return set()
        by_kind = self.geometry_names()
        names = {n: ids for kind in by_kind.values() for n, ids in kind.items()}
        skipped: set[tuple[int, int]] = set()
        for a, b in allowed:
            for name in (a, b):
                if name not in names:
                    valid = "; ".join(f"{k}: {', '.join(v) or '-'}" for k, v in by_kind.items())
                    raise InvalidArgumentError(
                        f"allowed pair ({a!r}, {b!r}): nothing named {name!r}; {valid}"
                    )
            for i in names[a]:
                for j in names[b]:
                    skipped.update({(i, j), (j, i)})
        return skipped

    def _decide_fixed(
        self, pairs: Sequence[tuple[int, int]], on_collision: str
    ) -> tuple[tuple[tuple[int, int], ...], tuple[tuple[str, str], ...]]:
        """Pairs of two geometries fixed to the world (the universe joint), checked once now,
        and the names of those that collide (see the module doc)."""
        objects = self.geometry.geometryObjects
        fixed = tuple(
            (a, b) for a, b in pairs if objects[a].parentJoint == 0 and objects[b].parentJoint == 0
        )
        colliding = []
        request = coal.CollisionRequest()
        request.enable_contact = True
        request.gjk_tolerance = GJK_TOLERANCE
        for a, b in fixed:
            oa, ob = objects[a], objects[b]
            result = coal.CollisionResult()
            coal.collide(
                oa.geometry,
                coal.Transform3s(oa.placement.rotation, oa.placement.translation),
                ob.geometry,
                coal.Transform3s(ob.placement.rotation, ob.placement.translation),
                request,
                result,
            )
            if result.isCollision():
                colliding.append((self._label(a), self._label(b)))
        if colliding:
            listed = ", ".join(f"({a!r}, {b!r})" for a, b in dict.fromkeys(colliding))
            message = (
                f"fixed to the world and overlapping: {listed}; every configuration would "
                f"collide. Move the obstacle, or allow the pair: allowed=[{listed}]"
            )
            if on_collision == "error":
                error = CollisionSetupError(message)
                error.pairs = tuple(dict.fromkeys(colliding))
                raise error
            warnings.warn(f"{message}; ignoring these pairs", FixedCollisionWarning, stacklevel=3)
        return fixed, tuple(colliding)

    def _stick_links(self, radius: float) -> pin.GeometryModel:
        """One capsule per link: from each joint to each joint it carries directly (mimic
        joints too), or, on a joint that carries none, to the end-effector frame when it is
        there; a chain without length (the point robot's prismatic joints) is a sphere at the
        end effector."""
        model = self.robot.model
        geom = pin.GeometryModel()
        joints = self.robot.chain.all_joints
        ee = model.frames[self.robot.ee_frame_id]
        for j in joints:
            children = [k.index for k in joints if k.parent == j.index]
            tips = [np.asarray(model.jointPlacements[k].translation) for k in children]
            for tip in tips or [self._ee_offset(ee, j.index)]:
                length = float(np.linalg.norm(tip))
                if length < 1e-12:
                    continue
                z = tip / length
                helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
                x = np.cross(helper, z)
                x /= np.linalg.norm(x)
                R = np.column_stack([x, np.cross(z, x), z])
                geom.addGeometryObject(
                    pin.GeometryObject(
                        f"link_{geom.ngeoms + 1}",
                        j.index,
                        pin.SE3(R, tip / 2),
                        coal.Capsule(radius, length),
                    )
                )
        if geom.ngeoms == 0 and joints:
            geom.addGeometryObject(
                pin.GeometryObject("point", ee.parentJoint, ee.placement, coal.Sphere(radius))
            )
        return geom

    def _ee_offset(self, ee: pin.Frame, joint_index: int) -> NDArray[np.float64]:
        if ee.parentJoint != joint_index:
            return np.zeros(3)
        return np.asarray(ee.placement.translation)

    def _stick_self_pairs(self, geom: pin.GeometryModel) -> list[tuple[int, int]]:
        """Capsule pairs more than one joint apart (adjacent capsules share a joint)."""
        parents = [o.parentJoint for o in geom.geometryObjects]
        model = self.robot.model
        pairs = []
        for a in range(len(parents)):
            for b in range(a + 1, len(parents)):
                ja, jb = parents[a], parents[b]
                if ja != jb and model.parents[jb] != ja and model.parents[ja] != jb:
                    pairs.append((a, b))
        return pairs

    @staticmethod
    def _inflate(geom: pin.GeometryModel, radius: float) -> None:
        for obj in geom.geometryObjects:
            if isinstance(obj.geometry, coal.BVHModelBase):
                raise InvalidArgumentError(
                    f"inflation needs convex primitives; {obj.name!r} is a mesh (use "
                    "link_radius to rebuild the links as capsules)"
                )
            # GeometryModel.copy() shares the coal shapes: clone before changing one
            shape = obj.geometry.clone()
            shape.setSweptSphereRadius(radius)
            obj.geometry = shape

    # queries ----------------------------------------------------------------------------------
    # per-thread state: Pinocchio's Data and GeometryData are written by every check, so two
    # threads sharing them read each other's placements
    @property
    def _data(self) -> pin.Data:
        return self._thread_state()[0]

    @property
    def _gdata(self) -> pin.GeometryData:
        return self._thread_state()[1]

    @property
    def _manager(self) -> Any:
        return self._thread_state()[2]

    @property
    def _pool(self) -> Any:
        return getattr(self._local, "pool", None)

    @_pool.setter
    def _pool(self, pool: Any) -> None:
        self._local.pool = pool

    def _thread_state(self) -> tuple[Any, Any, Any]:
        state = getattr(self._local, "state", None)
        if state is None:
            data = self.robot.model.createData()
            gdata = reliable_requests(self.geometry.createData(), self.pair_margins)
            manager = (
                pin.BroadPhaseManager_SSaPCollisionManager(self.robot.model, self.geometry, gdata)
                if self.broadphase
                else None
            )
            state = self._local.state = (data, gdata, manager)
        return state

    def _pin_q(self, q: ArrayLike) -> NDArray[np.float64]:
        return self.robot.to_pinocchio(q)

    @property
    def clearance(self) -> Clearance:
        """The world's sphere model for the compiled kernel (built on first use; see
        :mod:`armplan.collision.clearance`)."""
        found = self.__dict__.get("_clearance")
        if found is None:
            with _BUILD_LOCK:
                found = self.__dict__.get("_clearance")
                if found is None:
                    found = self.__dict__["_clearance"] = Clearance(self)
        return found

    def clearance_bound(self, Q: ArrayLike, threads: int = 2) -> NDArray[np.float64]:
        """A lower bound [m] (N,) of each configuration's smallest distance over the checked
        pairs, minus their margins, where it is positive (a configuration whose bound is > 0
        is free: no robot point comes nearer to an obstacle, or to another link, than that);
        a value <= 0 says only that it may collide. Rows of ``Q`` (N, dof) or one (dof,).
        Computed by the compiled sphere kernel, about a microsecond a configuration."""
        arr = np.asarray(Q, dtype=np.float64)
        single = arr.ndim == 1
        rows = self.robot.check_batch(arr[None] if single else arr)
        low, _ = self.clearance.bounds(rows, threads)
        return low[0] if single else low

    def in_collision(self, q: ArrayLike) -> bool:
        """Whether configuration ``q`` (dof,) collides (self or with an obstacle): the sphere
        kernel where it decides, coal where it does not (the same verdict as coal's, see
        :mod:`armplan.collision.clearance`)."""
        self.checks += 1
        row = self.robot.check_q(q)[None]
        verdict = int(self.clearance.verdicts(row, 1)[0])
        if verdict != UNDECIDED:
            return verdict == COLLIDING
        return self.exact_in_collision(q)

    def exact_in_collision(self, q: ArrayLike) -> bool:
        """Whether ``q`` (dof,) collides, decided by coal alone (no sphere kernel)."""
        self.exact_checks += 1
        if self._manager is None:
            return bool(
                pin.computeCollisions(
                    self.robot.model, self._data, self.geometry, self._gdata, self._pin_q(q), True
                )
            )
        return bool(
            pin.computeCollisions(self.robot.model, self._data, self._manager, self._pin_q(q), True)
        )

    def in_collision_batch(self, Q: ArrayLike, threads: int = 2) -> NDArray[np.bool_]:
        """Collision of every row of ``Q`` (N, dof): the sphere kernel on ``threads`` cores,
        coal (Pinocchio's parallel pool) for the rows it leaves undecided."""
        Q = self.robot.check_batch(Q)
        self.checks += len(Q)
        if len(Q) == 0:
            return np.zeros(0, dtype=bool)
        verdicts = self.clearance.verdicts(Q, threads)
        out = verdicts == COLLIDING
        undecided = np.flatnonzero(verdicts == UNDECIDED)
        if len(undecided):
            out[undecided] = self.exact_in_collision_batch(Q[undecided], threads)
        return out

    def exact_in_collision_batch(self, Q: ArrayLike, threads: int = 2) -> NDArray[np.bool_]:
        """Collision of every row of ``Q`` (N, dof) decided by coal alone, in parallel."""
        Q = self.robot.check_batch(Q)
        self.exact_checks += len(Q)
        if len(Q) == 0:
            return np.zeros(0, dtype=bool)
        if self._pool is None or self._pool.size() < threads:
            pool_type = (
                pin.BroadPhaseManagerPool_DynamicAABBTreeCollisionManager
                if self.broadphase
                else pin.GeometryPool
            )
            self._pool = pool_type(self.robot.model, self.geometry, threads)
            for gdata in self._pool.getGeometryDatas():
                reliable_requests(gdata, self.pair_margins)
        qs = self.robot.chain.to_pinocchio_batch(Q)
        out = pin.computeCollisionsInParallel(threads, self._pool, qs, True)
        return np.asarray(out, dtype=bool)

    def pair_distances(self, q: ArrayLike) -> NDArray[np.float64]:
        """Signed distance [m] of every checked pair at ``q`` (order of
        ``geometry.collisionPairs``), without naming them: for inner loops."""
        self.distance_queries += 1
        pin.computeDistances(
            self.robot.model, self._data, self.geometry, self._gdata, self._pin_q(q)
        )
        return np.array([r.min_distance for r in self._gdata.distanceResults])

    def pair_distance_bounds(self, q: ArrayLike, pairs: Iterable[int]) -> NDArray[np.float64]:
        """Distance [m] by coal of the checked pairs ``pairs`` (indices into
        ``geometry.collisionPairs``) at ``q`` (dof,) with every mesh replaced by the convex
        hull of its vertices: exact for convex shapes, a lower bound for a mesh (its hull
        contains it), and 20× faster than coal's mesh distance (4 against 80–100 µs for a
        Panda link against a sphere or a box; the Panda's meshes are their hulls, so the
        same distance). What certified motions ask where the sphere kernel's bound is too
        small."""
        self.distance_queries += 1
        hulls, data, gdata = self._hull_state()
        pin.updateGeometryPlacements(self.robot.model, data, hulls, gdata, self._pin_q(q))
        return np.array([pin.computeDistance(hulls, gdata, int(k)).min_distance for k in pairs])

    def _hull_state(self) -> tuple[pin.GeometryModel, pin.Data, pin.GeometryData]:
        state = getattr(self._local, "hulls", None)
        if state is None:
            with _BUILD_LOCK:
                hulls = self.__dict__.get("_hulls")
                if hulls is None:
                    hulls = self.__dict__["_hulls"] = _with_hulls(self.geometry)
            state = (hulls, self.robot.model.createData(), hulls.createData())
            reliable_requests(state[2])
            self._local.hulls = state
        return state

    def distance(self, q: ArrayLike) -> DistanceResult:
        """The closest checked pair at ``q`` (signed distance, names, nearest points)."""
        self.distance_queries += 1
        if not self.geometry.collisionPairs:
            raise InvalidArgumentError(
                "the world has no pairs to measure (no obstacles and no self-collision pairs)"
            )
        pin.computeDistances(
            self.robot.model, self._data, self.geometry, self._gdata, self._pin_q(q)
        )
        results = self._gdata.distanceResults
        k = int(np.argmin([r.min_distance for r in results]))
        pair = self.geometry.collisionPairs[k]
        names = (
            self.geometry.geometryObjects[pair.first].name,
            self.geometry.geometryObjects[pair.second].name,
        )
        r = results[k]
        return DistanceResult(
            float(r.min_distance),
            names,
            (np.array(r.getNearestPoint1()), np.array(r.getNearestPoint2())),
        )

    def __repr__(self) -> str:
        return (
            f"CollisionWorld({self.robot.name!r}, {len(self.obstacles)} obstacles, "
            f"{len(self.geometry.collisionPairs)} pairs checked, {len(self.fixed_pairs)} "
            "decided at construction)"
        )
