"""The clearance kernel's convex bounds: GJK between convex supersets of two solids.

Where the balls of :mod:`armplan.collision.clearance_kernel` cannot certify a step, the
distance between convex supersets of the two solids bounds it (a mesh by its convex hull, a
cylinder, box, sphere or capsule exactly, a polytope by its vertices), grown by their radii,
at ~1 µs a pair against ~40 µs through coal from Python; where both solids are their
descriptors, GJK's answer also proves a collision or a contact coal agrees with. Why GJK here
and not coal's: the kernels cannot call coal.
"""

from __future__ import annotations

import math

from armplan._leaf import leaf

__all__ = [
    "CONTACT_M",
    "CX_BOX",
    "CX_CYLINDER",
    "CX_HULL",
    "CX_NONE",
    "CX_POINTS",
    "GJK_GAP",
    "GJK_ROWS",
    "NO_CONVEX",
    "STEP_GAP",
    "TOLERANCE",
    "convex_bound",
]
# [m] a pair this near contact blocks a motion: the kernel blocks it where both solids are
# their convex descriptors (GJK's upper bound), else coal measures it
# (armplan.planning.checks.CONTACT_M is this)
CONTACT_M = 1e-6
# [m] a pair is proven free only this much beyond its margin: coal's GJK decides to 1e-9 m
# (armplan's GJK_TOLERANCE) and the kernel's forward kinematics differs from Pinocchio's by
# ~1e-15 m, so a bound this far clear is clear for coal too
TOLERANCE = 1e-7


# Convex bounds: where the balls cannot certify a step, the distance between convex supersets
# of the two solids (a mesh by its convex hull, a cylinder, box, sphere or capsule exactly, a
# polytope by its vertices), grown by their radii. Any direction u gives a rigorous lower
# bound, min over x in A - B of x·u = -(h_A(-u) + h_B(u)) with h the support function (the
# separating-axis bound): GJK only chooses u well, so its arithmetic can cost tightness,
# never correctness. Kinds of a convex descriptor:
CX_NONE, CX_POINTS, CX_BOX, CX_CYLINDER = -1, 0, 1, 2
# a mesh by the convex hull of its vertices: points like CX_POINTS, but a superset of the
# solid (bounds only: an overlap of hulls proves nothing); every other kind is the solid
CX_HULL = 3
NO_CONVEX = -1e299  # a convex bound at or below this: the pair has no convex superset
GJK_ITERATIONS = 48  # GJK iterations of one bound at most
# relative gaps between GJK's upper and lower bounds at which it stops: the tight one for
# :func:`bounds` (a clearance as coal measures it), the loose one for verdicts and steps (a
# bound 1 % short costs 1 % shorter steps; 40 % fewer iterations on the IRB 120's shapes)
GJK_GAP = 1e-6
STEP_GAP = 1e-2


# Rows of the GJK scratch ``X`` (GJK_ROWS, 3) one call of the kernel allocates once: A's
# placement (R's rows, then t), B's, the simplex, a face of it, the best face (no allocation
# per bound: five small arrays a bound and five per tetrahedron cost ~60 % of its time), and
# the last bound's proof of overlap (:func:`convex_bound`)
_A, _B, _S, _F, _O, _P = 0, 4, 8, 12, 16, 19
GJK_ROWS = 20
# [m] what a proof of overlap leaves for the rounding of the support points (~1e-15 m)
ROUNDING_M = 1e-12


@leaf(error_model="numpy")
def _support(kind, X, at, d0, d1, d2, pts, lo, hi, ux, uy, uz):
    """The point of convex set (kind, placement ``X[at:at + 4]``, dims d0-d2, points
    ``pts[lo:hi]``) farthest along (ux, uy, uz), in world coordinates (its radius left out)."""
    lx = X[at, 0] * ux + X[at + 1, 0] * uy + X[at + 2, 0] * uz  # Rᵀ u
    ly = X[at, 1] * ux + X[at + 1, 1] * uy + X[at + 2, 1] * uz
    lz = X[at, 2] * ux + X[at + 1, 2] * uy + X[at + 2, 2] * uz
    if kind == CX_BOX:
        px = d0 if lx >= 0.0 else -d0
        py = d1 if ly >= 0.0 else -d1
        pz = d2 if lz >= 0.0 else -d2
    elif kind == CX_CYLINDER:
        rho = math.sqrt(lx * lx + ly * ly)
        px = d0 * lx / rho if rho > 0.0 else 0.0
        py = d0 * ly / rho if rho > 0.0 else 0.0
        pz = d1 if lz >= 0.0 else -d1
    else:
        best, i = -1e300, lo
        for k in range(lo, hi):
            s = pts[k, 0] * lx + pts[k, 1] * ly + pts[k, 2] * lz
            if s > best:
                best, i = s, k
        px, py, pz = pts[i, 0], pts[i, 1], pts[i, 2]
    t = at + 3
    return (
        X[t, 0] + X[at, 0] * px + X[at, 1] * py + X[at, 2] * pz,
        X[t, 1] + X[at + 1, 0] * px + X[at + 1, 1] * py + X[at + 1, 2] * pz,
        X[t, 2] + X[at + 2, 0] * px + X[at + 2, 1] * py + X[at + 2, 2] * pz,
    )


@leaf()
def _closest(X, n):
    """The point of the simplex ``X[_S:_S + n]`` (n <= 4 points) nearest the origin; the
    simplex is reduced in place to the vertices that carry it. Returns (x, y, z, n); n = 0
    when the origin lies in the tetrahedron."""
    if n == 1:
        return X[_S, 0], X[_S, 1], X[_S, 2], 1
    if n == 2:
        return _segment(X)
    if n == 3:
        return _triangle(X, _S, _S + 1, _S + 2, _S)
    # a tetrahedron: the origin inside it, or the nearest of its faces
    best, pick = 1e300, -1
    bx = by = bz = 0.0
    for f in range(4):
        if not _beyond(X, f):
            continue
        i, j, k = _S + (f + 1) % 4, _S + (f + 2) % 4, _S + (f + 3) % 4
        x, y, z, m = _triangle(X, i, j, k, _F)
        d = x * x + y * y + z * z
        if d < best:
            best, pick = d, m
            for r in range(m):
                X[_O + r, 0], X[_O + r, 1], X[_O + r, 2] = X[_F + r, 0], X[_F + r, 1], X[_F + r, 2]
            bx, by, bz = x, y, z
    if pick < 0:
        return 0.0, 0.0, 0.0, 0
    for r in range(pick):
        X[_S + r, 0], X[_S + r, 1], X[_S + r, 2] = X[_O + r, 0], X[_O + r, 1], X[_O + r, 2]
    return bx, by, bz, pick


@leaf()
def _beyond(X, f):
    """Whether the origin lies beyond the face of the tetrahedron ``X[_S:_S + 4]`` opposite
    vertex ``f`` (on the other side of it from ``f``)."""
    i, j, k, f = _S + (f + 1) % 4, _S + (f + 2) % 4, _S + (f + 3) % 4, _S + f
    ax, ay, az = X[i, 0], X[i, 1], X[i, 2]
    bx, by, bz = X[j, 0] - ax, X[j, 1] - ay, X[j, 2] - az
    cx, cy, cz = X[k, 0] - ax, X[k, 1] - ay, X[k, 2] - az
    nx, ny, nz = by * cz - bz * cy, bz * cx - bx * cz, bx * cy - by * cx
    side_f = nx * (X[f, 0] - ax) + ny * (X[f, 1] - ay) + nz * (X[f, 2] - az)
    side_o = -(nx * ax + ny * ay + nz * az)
    return side_f * side_o <= 0.0


@leaf(error_model="numpy")
def _segment(X):
    ax, ay, az = X[_S, 0], X[_S, 1], X[_S, 2]
    dx, dy, dz = X[_S + 1, 0] - ax, X[_S + 1, 1] - ay, X[_S + 1, 2] - az
    dd = dx * dx + dy * dy + dz * dz
    lam = -(ax * dx + ay * dy + az * dz) / dd if dd > 0.0 else 0.0
    if lam <= 0.0:
        return ax, ay, az, 1
    if lam >= 1.0:
        X[_S, 0], X[_S, 1], X[_S, 2] = X[_S + 1, 0], X[_S + 1, 1], X[_S + 1, 2]
        return X[_S, 0], X[_S, 1], X[_S, 2], 1
    return ax + lam * dx, ay + lam * dy, az + lam * dz, 2


@leaf(error_model="numpy")
def _triangle(X, ia, ib, ic, o):
    """Nearest point to the origin of triangle X[ia], X[ib], X[ic] (Ericson, Real-Time
    Collision Detection, 5.1.5); the vertices that carry it into rows ``o`` on (read first,
    so ``o`` may be one of the three)."""
    ax, ay, az = X[ia, 0], X[ia, 1], X[ia, 2]
    bx, by, bz = X[ib, 0], X[ib, 1], X[ib, 2]
    cx, cy, cz = X[ic, 0], X[ic, 1], X[ic, 2]
    abx, aby, abz = bx - ax, by - ay, bz - az
    acx, acy, acz = cx - ax, cy - ay, cz - az
    d1 = -(abx * ax + aby * ay + abz * az)
    d2 = -(acx * ax + acy * ay + acz * az)
    if d1 <= 0.0 and d2 <= 0.0:
        X[o, 0], X[o, 1], X[o, 2] = ax, ay, az
        return ax, ay, az, 1
    d3 = -(abx * bx + aby * by + abz * bz)
    d4 = -(acx * bx + acy * by + acz * bz)
    if d3 >= 0.0 and d4 <= d3:
        X[o, 0], X[o, 1], X[o, 2] = bx, by, bz
        return bx, by, bz, 1
    vc = d1 * d4 - d3 * d2
    if vc <= 0.0 and d1 >= 0.0 and d3 <= 0.0:
        v = d1 / (d1 - d3)
        X[o, 0], X[o, 1], X[o, 2] = ax, ay, az
        X[o + 1, 0], X[o + 1, 1], X[o + 1, 2] = bx, by, bz
        return ax + v * abx, ay + v * aby, az + v * abz, 2
    d5 = -(abx * cx + aby * cy + abz * cz)
    d6 = -(acx * cx + acy * cy + acz * cz)
    if d6 >= 0.0 and d5 <= d6:
        X[o, 0], X[o, 1], X[o, 2] = cx, cy, cz
        return cx, cy, cz, 1
    vb = d5 * d2 - d1 * d6
    if vb <= 0.0 and d2 >= 0.0 and d6 <= 0.0:
        w = d2 / (d2 - d6)
        X[o, 0], X[o, 1], X[o, 2] = ax, ay, az
        X[o + 1, 0], X[o + 1, 1], X[o + 1, 2] = cx, cy, cz
        return ax + w * acx, ay + w * acy, az + w * acz, 2
    va = d3 * d6 - d5 * d4
    if va <= 0.0 and (d4 - d3) >= 0.0 and (d5 - d6) >= 0.0:
        w = (d4 - d3) / ((d4 - d3) + (d5 - d6))
        X[o, 0], X[o, 1], X[o, 2] = bx, by, bz
        X[o + 1, 0], X[o + 1, 1], X[o + 1, 2] = cx, cy, cz
        return bx + w * (cx - bx), by + w * (cy - by), bz + w * (cz - bz), 2
    denom = 1.0 / (va + vb + vc)
    v, w = vb * denom, vc * denom
    X[o, 0], X[o, 1], X[o, 2] = ax, ay, az
    X[o + 1, 0], X[o + 1, 1], X[o + 1, 2] = bx, by, bz
    X[o + 2, 0], X[o + 2, 1], X[o + 2, 2] = cx, cy, cz
    return ax + abx * v + acx * w, ay + aby * v + acy * w, az + abz * v + acz * w, 3


@leaf(error_model="numpy")
def convex_bound(ka, da, kb, db, pts, alo, ahi, blo, bhi, X, gap, enough):
    """A lower bound [m] of the distance between convex sets A and B (each a kind, dims and
    points ``pts[lo:hi]``, their radii left out; placed in the world by rows ``X[0:4]`` (A: R's
    rows, then t) and ``X[4:8]`` (B) of the scratch ``X`` (:data:`GJK_ROWS`, 3)): the best
    separating-axis bound over GJK's directions (see above), within the relative ``gap`` of
    the distance where they are apart, or the first that reaches ``enough``; <= 0 where they
    may touch. ``X[_P, 0]`` is left at the depth by which the origin lies inside a
    tetrahedron of points of A - B where GJK found one (A and B overlap at least that deep),
    else -1; ``X[_P, 1]`` at the length of GJK's last point of A - B, an upper bound of the
    distance (0 where they overlap).

    GJK starts from the direction from A's origin towards B's, near the answer for most
    pairs. Where it then reaches the origin on a segment or a triangle of A - B, it has no
    tetrahedron to prove an overlap with, and it runs once more from a fixed axis; the bounds
    are the best of both runs. That happens to parallel cylinders: A - B is a cylinder whose
    axis passes through B's origin minus A's, so the plane of that axis and the first
    direction holds the origin, and every support point stays in it. No first direction
    helps two coaxial cylinders (the axis of A - B then passes through the origin itself):
    their overlap is left to the balls, the witnesses and coal."""
    ux = X[_B + 3, 0] - X[_A + 3, 0]
    uy = X[_B + 3, 1] - X[_A + 3, 1]
    uz = X[_B + 3, 2] - X[_A + 3, 2]
    if ux == 0.0 and uy == 0.0 and uz == 0.0:
        ux = 1.0
    a0, a1, a2, b0, b1, b2 = da[0], da[1], da[2], db[0], db[1], db[2]
    best, upper = -1e300, 1e300
    for _run in range(2):
        X[_P, 0] = -1.0
        x0, y0, z0 = _support(ka, X, _A, a0, a1, a2, pts, alo, ahi, ux, uy, uz)
        x1, y1, z1 = _support(kb, X, _B, b0, b1, b2, pts, blo, bhi, -ux, -uy, -uz)
        vx, vy, vz = x0 - x1, y0 - y1, z0 - z1
        X[_S, 0], X[_S, 1], X[_S, 2] = vx, vy, vz
        n = 1
        unproven = False  # the origin reached on fewer than four points
        for _ in range(GJK_ITERATIONS):
            norm = math.sqrt(vx * vx + vy * vy + vz * vz)
            if norm <= 1e-12:
                unproven = True
                break  # the origin is in A - B: they touch or overlap
            ax, ay, az = _support(ka, X, _A, a0, a1, a2, pts, alo, ahi, -vx, -vy, -vz)
            bx, by, bz = _support(kb, X, _B, b0, b1, b2, pts, blo, bhi, vx, vy, vz)
            wx, wy, wz = ax - bx, ay - by, az - bz
            low = (vx * wx + vy * wy + vz * wz) / norm
            best = max(best, low)
            if norm - best <= gap * norm + 1e-12 or best >= enough:
                break
            X[_S + n, 0], X[_S + n, 1], X[_S + n, 2] = wx, wy, wz
            vx, vy, vz, n = _closest(X, n + 1)
            if n == 0:
                X[_P, 0] = _depth(X)
                break
        upper = min(upper, math.sqrt(vx * vx + vy * vy + vz * vz) if n else 0.0)
        if not unproven:
            break
        # from a fixed axis (y where the first direction was along x)
        along_x = abs(ux) >= 0.9 * math.sqrt(ux * ux + uy * uy + uz * uz)
        ux, uy, uz = (0.0, 1.0, 0.0) if along_x else (1.0, 0.0, 0.0)
    X[_P, 1] = upper
    return best


@leaf(error_model="numpy")
def _depth(X):
    """The distance from the origin to the nearest face plane of the tetrahedron
    ``X[_S:_S + 4]``, which contains it (0 where it is flat)."""
    best = 1e300
    for f in range(4):
        i, j, k = _S + (f + 1) % 4, _S + (f + 2) % 4, _S + (f + 3) % 4
        ax, ay, az = X[i, 0], X[i, 1], X[i, 2]
        bx, by, bz = X[j, 0] - ax, X[j, 1] - ay, X[j, 2] - az
        cx, cy, cz = X[k, 0] - ax, X[k, 1] - ay, X[k, 2] - az
        nx, ny, nz = by * cz - bz * cy, bz * cx - bx * cz, bx * cy - by * cx
        norm = math.sqrt(nx * nx + ny * ny + nz * nz)
        if norm == 0.0:
            return 0.0
        best = min(best, abs(nx * ax + ny * ay + nz * az) / norm)
    return best


@leaf()
def _solid_gap(p, first, second, self_pair, margin, ngeom, convex, X):
    """What the last :func:`_pair_convex` of pair ``p`` tells of the solids themselves,
    where both are their convex descriptors (no mesh hull): (True, the depth by which they
    overlap beyond the margin or -1e300 where GJK found no overlap, an upper bound of their
    distance minus the margin); else (False, -1e300, 1e300)."""
    ckind, cradius = convex[0], convex[4]
    g = first[p]
    h = second[p] if self_pair[p] else ngeom + second[p]
    for k in (g, h):
        if ckind[k] == CX_NONE or ckind[k] == CX_HULL:
            return False, -1e300, 1e300
    grown = cradius[g] + cradius[h] + margin[p]
    depth = X[_P, 0] + grown - ROUNDING_M if X[_P, 0] >= 0.0 else -1e300
    return True, depth, X[_P, 1] - grown


@leaf()
def _touching(p, first, second, self_pair, margin, ngeom, convex, X):
    """Whether the last :func:`_pair_convex` of pair ``p`` found its solids (their convex
    descriptors) within :data:`CONTACT_M` of contact beyond the margin by GJK's upper bound:
    a motion there is blocked, as coal's distance would block it."""
    solid, _, upper = _solid_gap(p, first, second, self_pair, margin, ngeom, convex, X)
    return solid and upper <= CONTACT_M


@leaf()
def _overlap(p, first, second, self_pair, margin, ngeom, convex, X):
    """Whether the last :func:`_pair_convex` of pair ``p`` proved it collides: both solids
    are their convex descriptors and GJK found the origin inside A - B deep enough that the
    solids, grown by their radii, overlap by more than the margin's :data:`TOLERANCE` (coal
    then reports the collision too)."""
    solid, depth, _ = _solid_gap(p, first, second, self_pair, margin, ngeom, convex, X)
    return solid and depth > TOLERANCE


@leaf(inline="always")  # compiled into its one caller: each function costs compile time
def _reaches_beyond(p, first, second, self_pair, ngeom, convex, X, inner_is_a):
    """Whether, at the placements the last :func:`_pair_convex` of pair ``p`` wrote into
    ``X``, one of its convex sets grown by its radius (A's with ``inner_is_a``, else B's)
    holds a point more than :data:`TOLERANCE` beyond the other's supporting plane along one
    of seven directions (the other's three axes both ways, and from its origin towards the
    first's): a point outside the other's convex superset, so outside the other solid."""
    ckind, cdim, cradius, cstart, cpts = convex[0], convex[3], convex[4], convex[5], convex[6]
    g = first[p]
    h = second[p] if self_pair[p] else ngeom + second[p]
    i, o = (g, h) if inner_is_a else (h, g)
    irow, orow = (_A, _B) if inner_is_a else (_B, _A)
    for n in range(7):
        if n < 6:
            c = n // 2
            sign = 1.0 if n % 2 == 0 else -1.0
            ux, uy, uz = sign * X[orow, c], sign * X[orow + 1, c], sign * X[orow + 2, c]
        else:
            ux = X[irow + 3, 0] - X[orow + 3, 0]
            uy = X[irow + 3, 1] - X[orow + 3, 1]
            uz = X[irow + 3, 2] - X[orow + 3, 2]
            norm = math.sqrt(ux * ux + uy * uy + uz * uz)
            if norm == 0.0:
                return False
            ux, uy, uz = ux / norm, uy / norm, uz / norm
        di, do = cdim[i], cdim[o]
        xi, yi, zi = _support(
            ckind[i], X, irow, di[0], di[1], di[2], cpts, cstart[i], cstart[i + 1], ux, uy, uz
        )
        xo, yo, zo = _support(
            ckind[o], X, orow, do[0], do[1], do[2], cpts, cstart[o], cstart[o + 1], ux, uy, uz
        )
        beyond = (xi - xo) * ux + (yi - yo) * uy + (zi - zo) * uz + cradius[i] - cradius[o]
        if beyond > TOLERANCE:
            return True
    return False


CHEAP_SUPPORT = 8  # points of a convex descriptor whose GJK costs less than its balls


@leaf()
def _cheap_convex(p, first, second, self_pair, ngeom, ckind, cstart):
    """Whether pair ``p``'s convex descriptors are boxes, cylinders or at most
    :data:`CHEAP_SUPPORT` points each (a sphere's centre, a capsule's ends, a small polytope):
    GJK then costs less than the outer balls."""
    g = first[p]
    h = second[p] if self_pair[p] else ngeom + second[p]
    for k in (g, h):
        if ckind[k] == CX_NONE:
            return False
        if ckind[k] in (CX_POINTS, CX_HULL) and cstart[k + 1] - cstart[k] > CHEAP_SUPPORT:
            return False
    return True


@leaf()
def _placement(j, R, t, oR, op, X, at):
    """The world placement of a frame placed at (R, t) in joint ``j``'s frame, into
    ``X[at:at + 4]`` (R's rows, then t)."""
    for r in range(3):
        for c in range(3):
            X[at + r, c] = oR[j, r, 0] * R[0, c] + oR[j, r, 1] * R[1, c] + oR[j, r, 2] * R[2, c]
        X[at + 3, r] = op[j, r] + oR[j, r, 0] * t[0] + oR[j, r, 1] * t[1] + oR[j, r, 2] * t[2]


@leaf()
def _pair_convex(p, first, second, self_pair, margin, gjoint, convex, oR, op, X, gap, enough):
    """Pair ``p``'s convex lower bound [m] of its distance minus margin (see above), or
    -1e300 where one of its solids has no convex superset; ``X`` the GJK scratch, ``gap`` its
    relative tolerance, ``enough`` a bound at which it may stop (:func:`convex_bound`)."""
    ckind, cR, ct, cdim, cradius, cstart, cpts = convex
    g = first[p]
    h = second[p] if self_pair[p] else len(gjoint) + second[p]
    if ckind[g] == CX_NONE or ckind[h] == CX_NONE:
        return -1e300  # below NO_CONVEX
    _placement(gjoint[g], cR[g], ct[g], oR, op, X, _A)
    if self_pair[p]:
        _placement(gjoint[h], cR[h], ct[h], oR, op, X, _B)
    else:
        for r in range(3):
            for c in range(3):
                X[_B + r, c] = cR[h, r, c]
            X[_B + 3, r] = ct[h, r]
    grown = cradius[g] + cradius[h] + margin[p]
    low = convex_bound(
        ckind[g], cdim[g], ckind[h], cdim[h], cpts,
        cstart[g], cstart[g + 1], cstart[h], cstart[h + 1], X, gap, enough + grown,
    )  # fmt: skip
    return low - grown


# every kernel above keyed by its source (armplan._kernel_cache)
from armplan._kernel_cache import stamp as _stamp  # noqa: E402

_stamp(globals())
