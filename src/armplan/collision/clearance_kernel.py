"""The compiled clearance kernel: forward kinematics → ball centres → a lower bound on the
signed distance of every checked pair, for a batch of configurations or along a motion.

The arrays it reads are built once per world by :class:`armplan.collision.clearance.Clearance`
(see there for what each holds). Per configuration:

1. the joints' poses in the base frame (the kinematic tree, mimic joints through their
   relation);
2. per pair, a coarse bound from the geometry's bounding ball (moving geometry against an
   anchor, the anchor's own distance function; two moving geometries, ball against ball),
   and only where that coarse bound could matter, the fine bound over the geometry's outer
   balls (:mod:`armplan.collision.spheres`);
3. per pair whose fine bound is not clear (or, along a motion, limits the step), the convex
   bound: GJK's separating-axis bound between convex supersets of the two solids (a mesh by
   its convex hull, boxes, cylinders, spheres and capsules exactly, a polytope by its
   vertices), as tight as coal's distance with meshes as hulls (within 1e-9 m where the pair
   is apart, tested) at ~1 µs a pair (0.7 µs to the 1 % a step needs) against ~40 µs
   through coal from Python. Where both solids have a small support (boxes, cylinders, a few
   points: :func:`_cheap_convex`) a verdict asks it before the balls, stopped as soon as it
   clears the pair, and a march asks it instead of the balls;
4. per pair still not clear, a proof of collision coal also reports: GJK's tetrahedron of
   points of A - B around the origin where both solids are their convex descriptors (boxes,
   cylinders, spheres, capsules, polytopes; not a mesh's hull), deep enough beyond the
   margin; a witness inside the obstacle; or, for a mesh, a core of it
   (:mod:`armplan.collision.cores`) holding a point of the solid that also reaches outside
   the mesh's hull, or meeting a core of another mesh, each reaching outside the other's
   hull (:func:`_mesh_proven`): on the Panda scene 0.9 % of random configurations are left
   to coal, 2.9 % without cores.

Anchors are the geometries fixed to the world (obstacles, a base link): spheres, capsules,
boxes and cylinders by their exact signed distance; convex polytopes by the largest of their
face planes (a lower bound outside, exact inside); anything else by its own outer balls (a
lower bound, never a proof).

Verdicts of :func:`verdicts`: FREE only where every pair's bound exceeds its margin by
:data:`TOLERANCE` (coal then reports no collision either), COLLIDING only on a proof, else
UNDECIDED (coal decides). :func:`bounds` proves collisions by witnesses only (its pairs are
refined in another order; it serves distances, not verdicts). :func:`march` walks a motion in
steps certified by the bound and the sweep rates (how fast each geometry can move along the
motion), and :func:`motion_start` is the part of a motion's certification the kernel does
alone.

Why GJK here and not coal's: the kernel cannot call coal, and a step the balls leave short
was handed back to Python for coal's distance, ~115 µs a call with its Python around it: on
the Panda scene 70 % of a query went there (6,172 coal calls in 60 queries; 256 after).
"""

from __future__ import annotations

import math

import numba
import numpy as np
from numba import prange

from armplan._leaf import leaf

from .gjk_kernel import (
    CONTACT_M,
    CX_HULL,
    CX_NONE,
    GJK_GAP,
    GJK_ROWS,
    NO_CONVEX,
    STEP_GAP,
    TOLERANCE,
    _cheap_convex,
    _overlap,
    _pair_convex,
    _reaches_beyond,
    _touching,
)

__all__ = [
    "BALLS",
    "BOX",
    "CAPSULE",
    "COLLIDING",
    "CYLINDER",
    "FREE",
    "POLYTOPE",
    "SPHERE",
    "TOLERANCE",
    "UNDECIDED",
    "bounds",
    "bounds_serial",
    "march",
    "motion_start",
    "verdicts",
    "verdicts_serial",
]

SPHERE, CAPSULE, BOX, CYLINDER, POLYTOPE, BALLS = 0, 1, 2, 3, 4, 5
FREE, COLLIDING, UNDECIDED = 0, 1, 2


@leaf()
def _forward(q, parent, jR, jt, kind, axis, column, mult, offset, oR, op):
    """Every joint's pose in the base frame into ``oR`` (J, 3, 3), ``op`` (J, 3) (indexed, no
    views: see the note on reference counts below)."""
    for r in range(3):
        for c in range(3):
            oR[0, r, c] = 1.0 if r == c else 0.0
        op[0, r] = 0.0
    for j in range(1, len(parent)):
        a = parent[j]
        t0, t1, t2 = jt[j, 0], jt[j, 1], jt[j, 2]
        p0 = op[a, 0] + oR[a, 0, 0] * t0 + oR[a, 0, 1] * t1 + oR[a, 0, 2] * t2
        p1 = op[a, 1] + oR[a, 1, 0] * t0 + oR[a, 1, 1] * t1 + oR[a, 1, 2] * t2
        p2 = op[a, 2] + oR[a, 2, 0] * t0 + oR[a, 2, 1] * t1 + oR[a, 2, 2] * t2
        for r in range(3):
            for c in range(3):
                oR[j, r, c] = (
                    oR[a, r, 0] * jR[j, 0, c]
                    + oR[a, r, 1] * jR[j, 1, c]
                    + oR[a, r, 2] * jR[j, 2, c]
                )
        v = mult[j] * q[column[j]] + offset[j]
        x, y, z = axis[j, 0], axis[j, 1], axis[j, 2]
        if kind[j] == 0:  # revolute: R ← R · Rot(axis, v), Rodrigues
            cs, sn = math.cos(v), math.sin(v)
            u = 1.0 - cs
            m00, m01, m02 = cs + x * x * u, x * y * u - z * sn, x * z * u + y * sn
            m10, m11, m12 = y * x * u + z * sn, cs + y * y * u, y * z * u - x * sn
            m20, m21, m22 = z * x * u - y * sn, z * y * u + x * sn, cs + z * z * u
            for r in range(3):
                r0, r1, r2 = oR[j, r, 0], oR[j, r, 1], oR[j, r, 2]
                oR[j, r, 0] = r0 * m00 + r1 * m10 + r2 * m20
                oR[j, r, 1] = r0 * m01 + r1 * m11 + r2 * m21
                oR[j, r, 2] = r0 * m02 + r1 * m12 + r2 * m22
        else:  # prismatic: p ← p + R · axis · v
            p0 += (oR[j, 0, 0] * x + oR[j, 0, 1] * y + oR[j, 0, 2] * z) * v
            p1 += (oR[j, 1, 0] * x + oR[j, 1, 1] * y + oR[j, 1, 2] * z) * v
            p2 += (oR[j, 2, 0] * x + oR[j, 2, 1] * y + oR[j, 2, 2] * z) * v
        op[j, 0], op[j, 1], op[j, 2] = p0, p1, p2


@leaf(inline="always")
def _anchor_distance(kind, P, s, x, y, z, enough):
    """Lower bound of the signed distance from point (x, y, z) to anchor with parameters
    ``P[s:]``, and whether it is exact. An anchor of balls answers with its bounding ball's
    bound where that reaches ``enough`` (all a caller needs), else with its balls'."""
    if kind == SPHERE:
        dx, dy, dz = x - P[s], y - P[s + 1], z - P[s + 2]
        return math.sqrt(dx * dx + dy * dy + dz * dz) - P[s + 3], True
    if kind == CAPSULE:  # a, b - a, |b - a|², radius
        ax, ay, az = x - P[s], y - P[s + 1], z - P[s + 2]
        dx, dy, dz, dd = P[s + 3], P[s + 4], P[s + 5], P[s + 6]
        t = 0.0
        if dd > 0.0:
            t = min(1.0, max(0.0, (ax * dx + ay * dy + az * dz) / dd))
        ex, ey, ez = ax - t * dx, ay - t * dy, az - t * dz
        return math.sqrt(ex * ex + ey * ey + ez * ez) - P[s + 7], True
    if kind in (BOX, CYLINDER):  # centre, rotation (row-major), dims, swept radius
        vx, vy, vz = x - P[s], y - P[s + 1], z - P[s + 2]
        lx = P[s + 3] * vx + P[s + 6] * vy + P[s + 9] * vz  # Rᵀ v
        ly = P[s + 4] * vx + P[s + 7] * vy + P[s + 10] * vz
        lz = P[s + 5] * vx + P[s + 8] * vy + P[s + 11] * vz
        if kind == BOX:
            qx, qy, qz = abs(lx) - P[s + 12], abs(ly) - P[s + 13], abs(lz) - P[s + 14]
            swept = P[s + 15]
            if qx <= 0.0 and qy <= 0.0 and qz <= 0.0:
                return max(qx, max(qy, qz)) - swept, True
            ox, oy, oz = max(qx, 0.0), max(qy, 0.0), max(qz, 0.0)
            return math.sqrt(ox * ox + oy * oy + oz * oz) - swept, True
        dr = math.sqrt(lx * lx + ly * ly) - P[s + 12]
        dz = abs(lz) - P[s + 13]
        swept = P[s + 14]
        if dr <= 0.0 and dz <= 0.0:
            return max(dr, dz) - swept, True
        ox, oz = max(dr, 0.0), max(dz, 0.0)
        return math.sqrt(ox * ox + oz * oz) - swept, True
    if kind == POLYTOPE:  # swept radius, count, planes (unit normal, offset)
        n = int(P[s + 1])
        best = -1e300
        for k in range(n):
            b = s + 2 + 4 * k
            best = max(best, P[b] * x + P[b + 1] * y + P[b + 2] * z + P[b + 3])
        return best - P[s], best <= 0.0
    # BALLS: count, bounding ball (centre, radius), balls (centre, radius); the union lies in
    # the bounding ball, so the distance to its sphere bounds the union's signed distance
    # from below, inside it too
    n = int(P[s])
    dx, dy, dz = x - P[s + 1], y - P[s + 2], z - P[s + 3]
    outer = math.sqrt(dx * dx + dy * dy + dz * dz) - P[s + 4]
    if outer >= enough:
        return outer, False
    best = 1e300
    for k in range(n):
        b = s + 5 + 4 * k
        dx, dy, dz = x - P[b], y - P[b + 1], z - P[b + 2]
        d = math.sqrt(dx * dx + dy * dy + dz * dz) - P[b + 3]
        best = min(best, d)
    return max(best, outer), False


# Reference counts cost: numba's runtime increments and decrements the count of every array a
# call receives or an inlined helper binds, ~5 ns each: a per-pair helper taking 17 arrays cost
# 220-320 ns a pair against 4 ns for the distance itself (the Panda scene's 124 pairs took
# 30 µs a configuration). Helpers that allocate nothing are compiled without the runtime
# (:func:`armplan._leaf.leaf`): none of that, so a pair's coarse bound costs ~12 ns as a call,
# inlined into the loop where it is one. Kernels that allocate (scratch, results) keep it.


@leaf(inline="always")
def _place(g, gjoint, ball_start, ball_local, oR, op, W, done):
    """World centres of geometry ``g``'s outer balls into ``W`` (once per configuration)."""
    if done[g]:
        return
    j = gjoint[g]
    for b in range(ball_start[g], ball_start[g + 1]):
        x, y, z = ball_local[b, 0], ball_local[b, 1], ball_local[b, 2]
        W[b, 0] = op[j, 0] + oR[j, 0, 0] * x + oR[j, 0, 1] * y + oR[j, 0, 2] * z
        W[b, 1] = op[j, 1] + oR[j, 1, 0] * x + oR[j, 1, 1] * y + oR[j, 1, 2] * z
        W[b, 2] = op[j, 2] + oR[j, 2, 0] * x + oR[j, 2, 1] * y + oR[j, 2, 2] * z
    done[g] = True


@leaf()
def _coarse(first, second, self_pair, margin, akind, astart, params, gradius, G, out):
    """Every pair's coarse bound into ``out`` (npairs,) (:func:`_pair_coarse`, where above
    :data:`TOLERANCE` clears the pair)."""
    for p in range(len(first)):
        out[p] = _pair_coarse(
            p, first, second, self_pair, margin, akind, astart, params, gradius, G, TOLERANCE
        )


@leaf()
def _fine(
    p, coarse, cap, stop, first, second, self_pair, margin, akind, astart, params,
    gjoint, gradius, ball_start, ball_local, ball_radius, oR, op, G, W, done,
):  # fmt: skip
    """Lower bound of pair ``p``'s distance minus its margin over the geometry's outer balls
    (where positive; a value <= 0 says only that the pair may collide), never below its
    ``coarse`` bound; ``coarse`` itself when that is >= ``cap`` (no refinement needed). The
    loop stops early once the bound is <= ``stop``."""
    if coarse >= cap:
        return coarse
    g = first[p]
    m = margin[p]
    _place(g, gjoint, ball_start, ball_local, oR, op, W, done)
    best = 1e300
    if not self_pair[p]:
        a = second[p]
        kind, s = akind[a], astart[a]
        for b in range(ball_start[g], ball_start[g + 1]):
            reach = ball_radius[b] + m  # a ball bounded at best or more leaves best as it is
            d, _ = _anchor_distance(kind, params, s, W[b, 0], W[b, 1], W[b, 2], best + reach)
            best = min(best, d - reach)
            if best <= stop:
                break
        return max(best, coarse)
    h = second[p]
    _place(h, gjoint, ball_start, ball_local, oR, op, W, done)
    for b in range(ball_start[g], ball_start[g + 1]):
        # the ball against h's bounding ball first: most are far from it
        dx, dy, dz = W[b, 0] - G[h, 0], W[b, 1] - G[h, 1], W[b, 2] - G[h, 2]
        near = math.sqrt(dx * dx + dy * dy + dz * dz) - ball_radius[b] - gradius[h] - m
        if near >= min(best, cap):
            best = min(best, near)
            continue
        for c in range(ball_start[h], ball_start[h + 1]):
            dx, dy, dz = W[b, 0] - W[c, 0], W[b, 1] - W[c, 1], W[b, 2] - W[c, 2]
            d = math.sqrt(dx * dx + dy * dy + dz * dz) - ball_radius[b] - ball_radius[c] - m
            best = min(best, d)
        if best <= stop:
            break
    return max(best, coarse)


@leaf()
def _balls_meet(
    p, first, second, self_pair, akind, astart, params, gjoint, start, local, radius, slack,
    oR, op,
):  # fmt: skip
    """Whether a ball of pair ``p``'s first geometry (rows ``start[g]:start[g + 1]`` of
    ``local`` and ``radius``, in its joint's frame) comes nearer the obstacle than its radius
    plus ``slack`` (by the obstacle's exact distance), or, for a self pair, nearer a ball of
    the second geometry than their radii plus ``slack`` (two points prove nothing). The
    witnesses' and the cores' proofs both ask it: one compiled copy of every anchor's
    distance for both."""
    g = first[p]
    j = gjoint[g]
    if not self_pair[p]:
        a = second[p]
        for w in range(start[g], start[g + 1]):
            x, y, z = _placed(j, local, w, oR, op)
            d, exact = _anchor_distance(akind[a], params, astart[a], x, y, z, -1e300)
            if exact and d < radius[w] + slack:
                return True
        return False
    h = second[p]
    k = gjoint[h]
    for w in range(start[g], start[g + 1]):
        x, y, z = _placed(j, local, w, oR, op)
        for v in range(start[h], start[h + 1]):
            reach = radius[w] + radius[v]
            if reach <= 0.0:
                continue  # two points: no proof
            e0, e1, e2 = _placed(k, local, v, oR, op)
            dx, dy, dz = x - e0, y - e1, z - e2
            if math.sqrt(dx * dx + dy * dy + dz * dz) < reach + slack:
                return True
    return False


@leaf(inline="always")
def _proven(
    p, first, second, self_pair, margin, akind, astart, params,
    gjoint, wit_start, wit_local, wit_radius, oR, op,
):  # fmt: skip
    """Whether a witness proves pair ``p`` collides (closer than its margin)."""
    return _balls_meet(
        p, first, second, self_pair, akind, astart, params, gjoint, wit_start, wit_local,
        wit_radius, margin[p] - TOLERANCE, oR, op,
    )  # fmt: skip


@leaf(inline="always")  # one compiled function with _mesh_proven: each costs compile time
def _cores_meet(
    p, first, second, self_pair, akind, astart, params, gjoint, core_start, core_local,
    core_radius, ckind, oR, op,
):  # fmt: skip
    """Whether a core of pair ``p``'s mesh (:mod:`armplan.collision.cores`) holds a point of
    the obstacle, a solid that is its convex descriptor, or, for two meshes, meets a core of
    the other; by more than :data:`TOLERANCE`. Half of a proof (see
    :func:`_mesh_proven`)."""
    if ckind[first[p]] != CX_HULL:
        return False  # cores are a mesh's, and a mesh's convex descriptor is its hull
    if not self_pair[p] and ckind[len(gjoint) + second[p]] in (CX_NONE, CX_HULL):
        return False  # a mesh obstacle is triangles to coal, no solid
    return _balls_meet(
        p, first, second, self_pair, akind, astart, params, gjoint, core_start, core_local,
        core_radius, -TOLERANCE, oR, op,
    )  # fmt: skip


@leaf()
def _mesh_proven(
    p, first, second, self_pair, akind, astart, params, gjoint, core_start, core_local,
    core_radius, convex, oR, op, X,
):  # fmt: skip
    """Whether pair ``p``, a mesh against a solid or two meshes, collides as coal sees it
    (triangles): a core of the mesh holds a point of the other (:func:`_cores_meet`), and the
    other holds a point outside the mesh's convex hull, so it crosses the mesh's surface
    (:mod:`armplan.collision.cores`); for two meshes each reaches outside the other's hull.
    Reads the placements the pair's last :func:`_pair_convex` left in ``X``."""
    ngeom = len(gjoint)
    if not _cores_meet(
        p, first, second, self_pair, akind, astart, params, gjoint, core_start, core_local,
        core_radius, convex[0], oR, op,
    ):  # fmt: skip
        return False
    if not _reaches_beyond(p, first, second, self_pair, ngeom, convex, X, False):
        return False
    return not self_pair[p] or _reaches_beyond(p, first, second, self_pair, ngeom, convex, X, True)


@leaf(inline="always")
def _placed(j, local, i, oR, op):
    """Row ``i`` of ``local`` (a point in joint ``j``'s frame) in the base frame."""
    x, y, z = local[i, 0], local[i, 1], local[i, 2]
    return (
        op[j, 0] + oR[j, 0, 0] * x + oR[j, 0, 1] * y + oR[j, 0, 2] * z,
        op[j, 1] + oR[j, 1, 0] * x + oR[j, 1, 1] * y + oR[j, 1, 2] * z,
        op[j, 2] + oR[j, 2, 0] * x + oR[j, 2, 1] * y + oR[j, 2, 2] * z,
    )


@leaf(inline="always")
def _centres(gjoint, gbound, oR, op, G, done):
    """World centres of every geometry's bounding ball into ``G``; no ball placed yet."""
    for g in range(len(gjoint)):
        G[g, 0], G[g, 1], G[g, 2] = _placed(gjoint[g], gbound, g, oR, op)
        done[g] = False


@numba.njit(cache=True, nogil=True)
def _scratch(njoints, ngeom, nballs):
    return (
        np.empty((njoints, 3, 3)),
        np.empty((njoints, 3)),
        np.empty((ngeom, 3)),
        np.empty((nballs, 3)),
        np.zeros(ngeom, dtype=np.bool_),
        np.empty((GJK_ROWS, 3)),
    )


@numba.njit(cache=True, nogil=True)
def _verdict_rows(Q, lo, hi, out, tree, geom, anchors, pairs, convex, first_hit=False):
    """:func:`verdicts` of rows ``lo:hi`` of ``Q`` into ``out``, on this thread; with
    ``first_hit``, up to the first COLLIDING row. Returns the end of the rows written."""
    parent, jR, jt, kind, axis, column, mult, offset = tree
    gjoint, gbound, gradius, ball_start, ball_local, ball_radius = geom[:6]
    wit_start, wit_local, wit_radius = geom[6:9]
    core_start, core_local, core_radius = geom[9:]
    akind, astart, params = anchors
    first, second, self_pair, margin = pairs
    oR, op, G, W, done, X = _scratch(len(parent), len(gjoint), len(ball_radius))
    coarse = np.empty(len(first))
    for i in range(lo, hi):
        _forward(Q[i], parent, jR, jt, kind, axis, column, mult, offset, oR, op)
        _centres(gjoint, gbound, oR, op, G, done)
        _coarse(first, second, self_pair, margin, akind, astart, params, gradius, G, coarse)
        verdict = FREE
        for p in range(len(first)):
            if coarse[p] > TOLERANCE:
                continue
            # shapes with a small support (primitives): the convex bound first, stopped once
            # it clears the pair (~3 GJK iterations against ~100 ball pairs), the balls where
            # it cannot; a mesh's hull costs more than its balls: the balls first
            cheap = _cheap_convex(p, first, second, self_pair, len(gjoint), convex[0], convex[5])
            if cheap and _pair_convex(
                p, first, second, self_pair, margin, gjoint, convex, oR, op, X, STEP_GAP,
                TOLERANCE,
            ) > TOLERANCE:  # fmt: skip
                continue
            b = _fine(
                p, coarse[p], TOLERANCE, TOLERANCE, first, second, self_pair, margin,
                akind, astart, params, gjoint, gradius, ball_start, ball_local,
                ball_radius, oR, op, G, W, done,
            )  # fmt: skip
            if b > TOLERANCE:
                continue
            if not cheap and _pair_convex(
                p, first, second, self_pair, margin, gjoint, convex, oR, op, X, STEP_GAP,
                TOLERANCE,
            ) > TOLERANCE:  # fmt: skip
                continue
            if (
                _overlap(p, first, second, self_pair, margin, len(gjoint), convex, X)
                or _proven(
                    p, first, second, self_pair, margin, akind, astart, params,
                    gjoint, wit_start, wit_local, wit_radius, oR, op,
                )
                or _mesh_proven(
                    p, first, second, self_pair, akind, astart, params, gjoint, core_start,
                    core_local, core_radius, convex, oR, op, X,
                )
            ):  # fmt: skip
                verdict = COLLIDING
                break
            verdict = UNDECIDED
        out[i] = verdict
        if first_hit and verdict == COLLIDING:
            return i + 1
    return hi


@numba.njit(cache=True, nogil=True)
def verdicts_serial(Q, tree, geom, anchors, pairs, convex):
    """:func:`verdicts` on the calling thread: a few rows cost less than a parallel
    region's start (~80 µs)."""
    out = np.empty(len(Q), dtype=np.int8)
    _verdict_rows(Q, 0, len(Q), out, tree, geom, anchors, pairs, convex)
    return out


@numba.njit(cache=True, parallel=True)
def verdicts(Q, tree, geom, anchors, pairs, convex, chunks):
    """FREE, COLLIDING or UNDECIDED (N,) int8 for each row of ``Q`` (N, dof), in ``chunks``
    parallel pieces (see the module doc)."""
    n = len(Q)
    out = np.empty(n, dtype=np.int8)
    size = (n + chunks - 1) // chunks
    for c in prange(chunks):
        _verdict_rows(Q, c * size, min(n, (c + 1) * size), out, tree, geom, anchors, pairs, convex)
    return out


# _bound_rows repeats _verdict_rows's loop on purpose: the verdict stops at the first proof
# and refines each pair only down to the tolerance; one loop for both would test the mode in
# the hottest loop of the kernel
@numba.njit(cache=True, nogil=True)
def _bound_rows(Q, lo, hi, low, proof, tree, geom, anchors, pairs, convex):
    """:func:`bounds` of rows ``lo:hi`` of ``Q`` into ``low`` and ``proof``, on this thread.
    Pairs are refined in the order of their coarse bounds, so one whose coarse bound exceeds
    the smallest bound found so far is never refined."""
    parent, jR, jt, kind, axis, column, mult, offset = tree
    gjoint, gbound, gradius, ball_start, ball_local, ball_radius = geom[:6]
    wit_start, wit_local, wit_radius = geom[6:9]
    akind, astart, params = anchors
    first, second, self_pair, margin = pairs
    oR, op, G, W, done, X = _scratch(len(parent), len(gjoint), len(ball_radius))
    coarse = np.empty(len(first))
    for i in range(lo, hi):
        _forward(Q[i], parent, jR, jt, kind, axis, column, mult, offset, oR, op)
        _centres(gjoint, gbound, oR, op, G, done)
        _coarse(first, second, self_pair, margin, akind, astart, params, gradius, G, coarse)
        best = 1e300
        proof[i] = False
        for p in np.argsort(coarse):
            if coarse[p] >= best and (proof[i] or coarse[p] > TOLERANCE):
                break  # the rest can neither lower the bound nor prove a collision
            b = _fine(
                p, coarse[p], best, -1e300, first, second, self_pair, margin,
                akind, astart, params, gjoint, gradius, ball_start, ball_local,
                ball_radius, oR, op, G, W, done,
            )  # fmt: skip
            if b < best:  # the pair may set the bound: its convex bound, as tight as coal's
                b = max(b, _pair_convex(
                    p, first, second, self_pair, margin, gjoint, convex, oR, op, X, GJK_GAP,
                    math.inf,
                ))  # fmt: skip
            best = min(best, b)
            if b <= TOLERANCE and not proof[i]:
                proof[i] = _proven(
                    p, first, second, self_pair, margin, akind, astart, params,
                    gjoint, wit_start, wit_local, wit_radius, oR, op,
                )  # fmt: skip
        low[i] = best


@numba.njit(cache=True, nogil=True)
def bounds_serial(Q, tree, geom, anchors, pairs, convex):
    """:func:`bounds` on the calling thread (see :func:`verdicts_serial`)."""
    low = np.empty(len(Q))
    proof = np.zeros(len(Q), dtype=np.bool_)
    _bound_rows(Q, 0, len(Q), low, proof, tree, geom, anchors, pairs, convex)
    return low, proof


@numba.njit(cache=True, parallel=True)
def bounds(Q, tree, geom, anchors, pairs, convex, chunks):
    """For each row of ``Q`` (N, dof): the lower bound [m] of the smallest distance minus
    margin over the pairs (where positive), and whether a witness proves a collision."""
    n = len(Q)
    low = np.empty(n)
    proof = np.zeros(n, dtype=np.bool_)
    size = (n + chunks - 1) // chunks
    for c in prange(chunks):
        _bound_rows(
            Q, c * size, min(n, (c + 1) * size), low, proof, tree, geom, anchors, pairs, convex
        )
    return low, proof


@leaf(inline="always")
def _pair_coarse(p, first, second, self_pair, margin, akind, astart, params, gradius, G, enough):
    """Pair ``p``'s coarse bound: the distance of its geometries' bounding balls minus its
    margin (an anchor by its own distance function, which may stop at ``enough``)."""
    g = first[p]
    if not self_pair[p]:
        a = second[p]
        reach = gradius[g] + margin[p]
        x, y, z = G[g, 0], G[g, 1], G[g, 2]
        d, _ = _anchor_distance(akind[a], params, astart[a], x, y, z, enough + reach)
        return d - reach
    h = second[p]
    dx, dy, dz = G[g, 0] - G[h, 0], G[g, 1] - G[h, 1], G[g, 2] - G[h, 2]
    return math.sqrt(dx * dx + dy * dy + dz * dz) - gradius[g] - gradius[h] - margin[p]


@numba.njit(cache=True, nogil=True)
def march(a, d, t, rates, until, floor, budget, tree, geom, anchors, pairs, convex, step_out):
    """Walk the motion ``a + s·d`` from ``s = t`` to 1 in steps the bound certifies. At s,
    pair p's bound b certifies it free for ``Δs <= b / rates[p]`` (its geometries move at
    most ``rates[p]`` [m] per unit s): ``until[p]`` (npairs,) holds the s up to which each
    pair is certified, by the kernel or by an exact distance before (the caller's), and is
    updated in place. At the start every pair not certified at t gets its coarse bound.
    Each step goes to the smallest ``until``; only the pairs whose certificate ends within
    the step are bounded again at the new s, the one whose certificate ends first first, the
    coarse bound before the fine one, so a pair far from everything costs nothing for many
    steps. Stops at 1 (FREE), on a witness or where two
    solids that are their convex descriptors come within :data:`CONTACT_M` by GJK's upper
    bound (COLLIDING: the motion is blocked there, as coal's distance would block it), or
    after a step of at most ``floor`` or ``budget`` steps (UNDECIDED, at the s that step
    reached); returns (verdict, s, steps) and, when UNDECIDED, each pair's certified step
    from the s before the last step into ``step_out`` (untouched otherwise): the pairs at
    ``floor`` or under need an exact distance at s."""
    parent, jR, jt, kind, axis, column, mult, offset = tree
    gjoint, gbound, gradius, ball_start, ball_local, ball_radius = geom[:6]
    wit_start, wit_local, wit_radius = geom[6:9]
    akind, astart, params = anchors
    first, second, self_pair, margin = pairs[:4]
    oR, op, G, W, done, X = _scratch(len(parent), len(gjoint), len(ball_radius))
    q = np.empty(len(a))
    npairs = len(first)
    heap = np.arange(npairs)  # the pairs, a binary min-heap keyed by their certificate's end
    sure = np.zeros(npairs, dtype=np.bool_)  # certified by the convex bound at their last bound
    steps = 0
    while True:
        for k in range(len(a)):
            q[k] = a[k] + t * d[k]
        _forward(q, parent, jR, jt, kind, axis, column, mult, offset, oR, op)
        _centres(gjoint, gbound, oR, op, G, done)
        if steps == 0:
            # every pair not certified at t gets its coarse bound first: the heap then hands
            # out the pairs whose coarse certificate ends first, the step shrinks to theirs
            # at once, and fewer pairs need GJK to certify it
            coarse_at_t = np.empty(npairs)
            _coarse(
                first, second, self_pair, margin, akind, astart, params, gradius, G, coarse_at_t
            )
            for p in range(npairs):
                if until[p] <= t:  # a lower bound of the distance: a certificate
                    until[p] = t + _step(coarse_at_t[p], rates[p])
            _heapify(heap, until, npairs)
        need = 1.0 - t  # a pair certified this far needs no new bound
        step = need
        # the pair whose certificate ends first, bounded again at t, while it limits the
        # step (a renewed one still on top is the step: ahead == step then)
        while npairs:
            p = heap[0]
            # > 0: certified at t already (0: the pair set the last step, or its coarse bound
            # at t certifies nothing)
            ahead = until[p] - t
            if ahead >= step:
                break
            cap = step * rates[p] if rates[p] > 0.0 else 1e300
            coarse = _pair_coarse(
                p, first, second, self_pair, margin, akind, astart, params, gradius, G, cap
            )
            b = coarse
            sure[p] = False
            if coarse < cap:  # the coarse bound does not certify the step
                # the convex bound, as tight as coal's, where the pair has convex supersets
                exact = _pair_convex(
                    p, first, second, self_pair, margin, gjoint, convex, oR, op, X, STEP_GAP,
                    math.inf,
                )  # fmt: skip
                if exact > NO_CONVEX:
                    b = max(coarse, exact)
                    sure[p] = exact > CONTACT_M  # no coal asked at the floor
                    if not sure[p] and _touching(
                        p, first, second, self_pair, margin, len(gjoint), convex, X
                    ):
                        return COLLIDING, t, steps
                else:  # its balls, down to the floor (below it the step is at the floor)
                    b = _fine(
                        p, coarse, cap, max(TOLERANCE, floor * rates[p]), first, second,
                        self_pair, margin, akind, astart, params, gjoint, gradius, ball_start,
                        ball_local, ball_radius, oR, op, G, W, done,
                    )  # fmt: skip
            if b <= TOLERANCE and ahead <= 0.0 and _proven(
                p, first, second, self_pair, margin, akind, astart, params,
                gjoint, wit_start, wit_local, wit_radius, oR, op,
            ):  # fmt: skip
                return COLLIDING, t, steps
            until[p] = max(until[p], t + _step(b, rates[p]))
            step = min(step, until[p] - t)
            _sift_down(heap, until, 0, npairs)  # p's certificate ends later now
        steps += 1
        if step >= need:
            return FREE, 1.0, steps
        if step <= floor and not steps >= budget:
            # small steps certified by convex bounds go on; a pair the balls alone
            # bounded there (no convex superset) needs coal. A pair at the floor whose last
            # bound was its coarse one (far from contact, but bounded loosely) is bounded by
            # its convex superset first
            renewed = False
            for k in range(npairs):
                if until[k] - t <= floor and not sure[k]:
                    e = _pair_convex(
                        k, first, second, self_pair, margin, gjoint, convex, oR, op, X,
                        STEP_GAP, math.inf,
                    )  # fmt: skip
                    if e <= CONTACT_M:  # no convex superset, or at contact
                        if e > NO_CONVEX and _touching(
                            k, first, second, self_pair, margin, len(gjoint), convex, X
                        ):
                            return COLLIDING, t, steps
                        break  # coal decides
                    sure[k] = renewed = True
                    until[k] = max(until[k], t + _step(e, rates[k]))
            else:
                if renewed:  # later certificates: the heap again
                    _heapify(heap, until, npairs)
                t += step
                continue
        if step <= floor or steps >= budget:
            for k in range(npairs):
                step_out[k] = until[k] - t
            return UNDECIDED, t + step, steps
        t += step  # certified, by the bound or by an exact distance


@numba.njit(cache=True, nogil=True)
def motion_start(
    a, d, radii, floor_m, quick, max_steps, probes, tree, geom, anchors, pairs, convex,
    rates, until, step_out,
):  # fmt: skip
    """The part of certifying the motion ``a + s·d`` (s in [0, 1]) the kernel decides alone
    (:meth:`armplan.planning.checks.MotionChecker.certify` goes on from here with coal):

    1. ``rates`` (npairs,) ← ``|d| @ radii`` (how fast each pair's distance can change [m per
       unit s]), ``until`` ← 0, and the floor: ``floor_m`` [m] of motion in s;
    2. a :func:`march` of ``quick`` steps (none with ``quick`` = 0: the probes first, and
       ``step_out`` reads "no pair at the floor" until a march writes it);
    3. if that does not decide, the verdicts of ``a + probes[k]·d`` in the probes' order: the
       first COLLIDING one blocks the motion (the probes after it are not evaluated; those
       evaluated are counted in ``steps``, with probed = 0), an UNDECIDED one needs coal
       (probed = 2, returned before going on);
    4. all probes FREE (probed = 1), and no pair at the floor: the march goes on up to
       ``max_steps`` steps in all.

    Returns (verdict, s, steps, probed, floor): FREE, COLLIDING (a proof, a contact, or a probe), or
    UNDECIDED at s, the configurations evaluated (march steps, and the probes evaluated where
    a probe collided), whether it probed (0: no, or a probe collided; 1: all probes free; 2:
    some undecided), with ``step_out`` written as :func:`march` writes it."""
    npairs = len(pairs[0])
    top = 0.0
    for p in range(npairs):
        r = 0.0
        for j in range(len(d)):
            r += abs(d[j]) * radii[j, p]
        rates[p] = r
        until[p] = 0.0
        top = max(top, r)
    floor = floor_m / top if top > 0.0 else 1.0
    t, steps = 0.0, 0
    if quick > 0:
        verdict, t, steps = march(
            a, d, 0.0, rates, until, floor, min(quick, max_steps), tree, geom, anchors, pairs,
            convex, step_out,
        )  # fmt: skip
        if verdict != UNDECIDED:
            return verdict, t, steps, 0, floor
    else:  # the probes first: no pair has been bounded, none is at the floor
        for p in range(npairs):
            step_out[p] = 1e300
    Q = np.empty((len(probes), len(a)))
    for k in range(len(probes)):
        for j in range(len(a)):
            Q[k, j] = a[j] + probes[k] * d[j]
    seen = np.empty(len(probes), dtype=np.int8)
    # in the probes' order (the motion's end first), up to the first collision
    done = _verdict_rows(Q, 0, len(probes), seen, tree, geom, anchors, pairs, convex, True)
    probed = 1
    for k in range(done):
        if seen[k] == COLLIDING:  # the probes evaluated counted as steps: the motion ends
            return COLLIDING, t, steps + done, 0, floor
        if seen[k] == UNDECIDED:
            probed = 2
    if probed == 2:
        return UNDECIDED, t, steps, 2, floor
    low = 1e300
    for p in range(npairs):
        low = min(low, step_out[p])
    if low <= floor:  # a pair at the floor: coal measures it
        return UNDECIDED, t, steps, 1, floor
    verdict, t, more = march(
        a,
        d,
        t,
        rates,
        until,
        floor,
        max_steps - steps,
        tree,
        geom,
        anchors,
        pairs,
        convex,
        step_out,
    )
    return verdict, t, steps + more, 1, floor


@leaf()
def _heapify(heap, key, n):
    """Make ``heap[:n]`` (indices into ``key``) a min-heap by ``key``."""
    for i in range(n // 2 - 1, -1, -1):
        _sift_down(heap, key, i, n)


@leaf()
def _sift_down(heap, key, i, n):
    """Restore the min-heap ``heap[:n]`` (of indices into ``key``) below position ``i``."""
    while True:
        low, left = i, 2 * i + 1
        if left < n and key[heap[left]] < key[heap[low]]:
            low = left
        if left + 1 < n and key[heap[left + 1]] < key[heap[low]]:
            low = left + 1
        if low == i:
            return
        heap[i], heap[low] = heap[low], heap[i]
        i = low


@leaf(inline="always")
def _step(bound, rate):
    """How far in s a pair whose bound is ``bound`` and rate ``rate`` stays free."""
    if bound <= TOLERANCE:
        return 0.0
    return bound / rate if rate > 0.0 else 1e300


# every kernel above keyed by all kernel sources (armplan._kernel_cache)
from armplan._kernel_cache import stamp as _stamp  # noqa: E402

_stamp(globals())
