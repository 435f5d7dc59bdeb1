"""The curves in C-space where link 2 of a planar 2R arm passes through a point, sampled for
a whole scene in one batch.

A point P at distance d from the base and direction φ lies on link 2, at distance s from the
elbow, on the two elbow branches θ1 = φ ∓ α of the triangle (l1, s, d) — α is the angle at the
base, from the law of cosines — with θ1 + θ2 the direction from the elbow to P. Three kinds of
curve are needed (see :mod:`armplan.cspace.analytic`), all as P(u) = A + u (B − A), u ∈ [0, 1]:

* ``SWEEP``: a fixed point (A = B) swept over every s in [|d − l1|, min(l2, l1 + d)],
  parametrised by α (evenly spread: ds/dα vanishes where the triangle degenerates);
* ``S_MIN`` / ``S_MAX``: the point runs along an edge A→B with s = |d − l1| or min(l2, l1 + d),
  the boundaries of the interior points' sweeps (NaN where P is out of reach); s = smin makes
  the triangle flat (α = 0), so its two branches are one curve.

:func:`sample_curves` refines every curve where consecutive samples are more than ``step``
apart on the torus, splitting only those intervals, so one round evaluates the new samples of
all curves together and no curve is refined for another's sake.

A point obstacle's own curve is rasterised without sampling: for each θ1 link 2 meets the
point at one θ2 only, so the curve is a graph θ2 = g(θ1), and :func:`point_curve_cells` finds
every cell it meets from g's values at the columns' ends and its two critical angles.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..angles import TWO_PI
from ..angles import wrap_angle as wrap
from .grid import CGrid

__all__ = [
    "SWEEP",
    "S_MAX",
    "S_MIN",
    "TANGENT",
    "CurveSamples",
    "Curves",
    "circle_crossings",
    "disk_curves",
    "edge_curves",
    "point_curve_cells",
    "sample_curves",
    "sweep_curves",
    "wrap",
]

REACH_TOL = 1e-9  # [m] a point this close outside a reach circle counts as on it
SWEEP, S_MIN, S_MAX, TANGENT = 0, 1, 2, 3
MAX_ROUNDS = 24  # refinement rounds (a curve through a singular point never closes its gap)


@dataclass(frozen=True)
class Curves:
    """c curves: start A (c, 2) and end B (c, 2) of the point, ``kind`` (c,), an angle range
    ``a0``, ``a1`` (c,) — the base angle α of SWEEP curves, the arc's angles about A of curves
    along a circle of ``radius`` (c,) > 0 (then P(u) = A + radius·(cos, sin)(a0 + u (a1 − a0))),
    θ1 of TANGENT curves — the branch ``sign`` (c,) (+1: θ1 = φ − α; TANGENT: the side), and
    the initial parameters ``u0`` (one sorted array in [0, 1] per curve)."""

    A: NDArray[np.float64]
    B: NDArray[np.float64]
    kind: NDArray[np.intp]
    a0: NDArray[np.float64]
    a1: NDArray[np.float64]
    sign: NDArray[np.float64]
    u0: tuple[NDArray[np.float64], ...]
    radius: NDArray[np.float64]

    def __len__(self) -> int:
        return len(self.kind)

    @staticmethod
    def concat(parts: list[Curves]) -> Curves:
        if not parts:
            z2, z = np.empty((0, 2)), np.empty(0)
            return Curves(z2, z2, np.empty(0, np.intp), z, z, z, (), z)

        def cat(field: str) -> NDArray:
            return np.concatenate([getattr(p, field) for p in parts])

        return Curves(
            cat("A"),
            cat("B"),
            cat("kind"),
            cat("a0"),
            cat("a1"),
            cat("sign"),
            tuple(u for p in parts for u in p.u0),
            cat("radius"),
        )


def _alpha(d: NDArray[np.float64], s: NDArray[np.float64], l1: float) -> NDArray[np.float64]:
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.arccos(np.clip((l1 * l1 + d * d - s * s) / (2.0 * l1 * d), -1.0, 1.0))


def evaluate(
    curves: Curves, ids: NDArray[np.intp], u: NDArray[np.float64], l1: float, l2: float
) -> NDArray[np.float64]:
    """Configurations (m, 2) of curves ``ids`` (m,) at parameters ``u`` (m,); NaN rows where
    an edge point is out of reach."""
    A = curves.A[ids]
    kind = curves.kind[ids]
    radius = curves.radius[ids]
    a0 = curves.a0[ids]
    angle = a0 + u * (curves.a1[ids] - a0)
    on_arc = (radius > 0)[:, None]
    P = np.where(
        on_arc,
        A + radius[:, None] * np.stack([np.cos(angle), np.sin(angle)], axis=1),
        A + u[:, None] * (curves.B[ids] - A),
    )
    x, y = P[:, 0], P[:, 1]
    d = np.hypot(x, y)
    s_lo, s_hi = np.abs(d - l1), np.minimum(l2, l1 + d)
    # at the reach circles s_lo = s_hi up to rounding: keep those samples (the curves' ends)
    out_of_reach = (kind != SWEEP) & ((s_lo > s_hi + REACH_TOL) | (d < 1e-12))
    s = np.where(kind == S_MIN, np.minimum(s_lo, s_hi), s_hi)
    alpha = np.where(kind == SWEEP, angle, _alpha(d, s, l1))
    alpha[out_of_reach] = np.nan
    t1 = np.arctan2(y, x) - curves.sign[ids] * alpha
    t12 = np.arctan2(y - l1 * np.sin(t1), x - l1 * np.cos(t1))
    tangent = kind == TANGENT
    if tangent.any():
        # link 2 tangent to the circle (centre A, radius) seen from the elbow at θ1 = angle,
        # the tangent point within the link
        t1[tangent] = th = angle[tangent]
        vx, vy = A[tangent, 0] - l1 * np.cos(th), A[tangent, 1] - l1 * np.sin(th)
        dE, r = np.hypot(vx, vy), radius[tangent]
        with np.errstate(invalid="ignore", divide="ignore"):
            side = np.arcsin(np.clip(r / dE, -1.0, 1.0))
            reach = np.sqrt(np.maximum(dE * dE - r * r, 0.0))
        ok = (dE >= r) & (reach <= l2 + REACH_TOL)
        t12[tangent] = np.where(ok, np.arctan2(vy, vx) + curves.sign[ids][tangent] * side, np.nan)
    return np.stack([t1, t12 - t1], axis=1)


def sweep_curves(points: NDArray[np.float64], l1: float, l2: float, step: float) -> Curves:
    """Both branches of the full s sweep of each point (n, 2) link 2 can reach (others, and
    the base point, give no curve)."""
    P = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    d = np.hypot(P[:, 0], P[:, 1])
    s_lo, s_hi = np.abs(d - l1), np.minimum(l2, l1 + d)
    ok = (d >= 1e-12) & (s_lo <= s_hi + REACH_TOL)
    P, d, s_lo, s_hi = P[ok], d[ok], s_lo[ok], s_hi[ok]
    a_lo, a_hi = _alpha(d, np.minimum(s_lo, s_hi), l1), _alpha(d, s_hi, l1)
    # two samples per step of α to start: θ2 moves faster than α near the reach circles (the
    # refinement splits what is still too far apart; a coarser start measured no faster)
    n0 = np.ceil(2.0 * np.abs(a_hi - a_lo) / step).astype(int) + 2
    u0 = tuple(np.linspace(0.0, 1.0, n) for n in n0 for _ in (1, -1))
    return Curves(
        np.repeat(P, 2, axis=0),
        np.repeat(P, 2, axis=0),
        np.full(2 * len(P), SWEEP, dtype=np.intp),
        np.repeat(a_lo, 2),
        np.repeat(a_hi, 2),
        np.tile([1.0, -1.0], len(P)),
        u0,
        np.zeros(2 * len(P)),
    )


def circle_crossings(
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


def edge_curves(
    A: NDArray[np.float64], B: NDArray[np.float64], l1: float, l2: float, step: float
) -> Curves:
    """The s = smin and s = smax curves, both branches, of the interior points of the edges
    A[i]→B[i] (E, 2): three curves per edge — s = smin = |d − l1| makes the triangle flat
    (α = 0), so both of its branches are one curve: the elbow on the ray to the point."""
    A = np.asarray(A, dtype=np.float64).reshape(-1, 2)
    B = np.asarray(B, dtype=np.float64).reshape(-1, 2)
    u0 = []
    for a, b in zip(A, B, strict=True):
        # angles move by about ds / ρ along an edge, with ρ >= 0.6 m for most of it (the rest
        # is refined); the curves end where the edge leaves the reachable annulus, so those
        # parameters are samples too, or the band would stop short of the ends
        n0 = max(16, min(2000, math.ceil(float(np.linalg.norm(b - a)) / (0.6 * step))))
        ends = [circle_crossings(a, b, r) for r in (l1 + l2, abs(l1 - l2))]
        u = np.unique(np.clip(np.concatenate([np.linspace(0.0, 1.0, n0), *ends]), 0.0, 1.0))
        u0.extend([u] * 3)
    kind = np.tile(np.array([S_MIN, S_MAX, S_MAX], dtype=np.intp), len(A))
    zeros = np.zeros(len(kind))
    return Curves(
        np.repeat(A, 3, axis=0),
        np.repeat(B, 3, axis=0),
        kind,
        zeros,
        zeros,
        np.tile([1.0, 1.0, -1.0], len(A)),
        tuple(u0),
        zeros,
    )


def disk_curves(
    centres: NDArray[np.float64], radii: NDArray[np.float64], l1: float, l2: float, step: float
) -> Curves:
    """The boundary curves of disks (centres (k, 2), radii (k,)) for link 2: along each circle
    the s = smin curve and both branches of the s = smax curve (as along an edge), and both
    sides of link 2 tangent to it — the envelope a smooth boundary adds where a polygon has
    vertex sweeps. Six curves per disk; the tangent ones are parametrised by θ1."""
    C = np.asarray(centres, dtype=np.float64).reshape(-1, 2)
    R = np.asarray(radii, dtype=np.float64).reshape(-1)
    k = len(C)
    # the arcs move the point by r dβ: sampled like an edge of length 2πr, plus where they
    # cross the reach circles (the curves' ends); the tangents over a full turn of θ1, plus
    # where the tangent point reaches the tip (their ends)
    n_tan = max(16, math.ceil(2.0 * TWO_PI / step))
    u0 = []
    for c, r in zip(C, R, strict=True):
        d, phi = float(np.hypot(*c)), math.atan2(c[1], c[0])
        n = max(16, min(4000, math.ceil(TWO_PI * r / (0.6 * step))))
        ends = [
            phi + sign * math.acos(cos)
            for rho in (l1 + l2, abs(l1 - l2))
            if d > 0 and abs(cos := (rho * rho - d * d - r * r) / (2 * r * d)) <= 1
            for sign in (-1.0, 1.0)
        ]
        arc = np.unique(np.r_[np.linspace(0.0, 1.0, n), np.mod(ends, TWO_PI) / TWO_PI])
        tip = [
            phi + sign * math.acos(cos)
            if d > 0 and abs(cos := (d * d + l1 * l1 - l2 * l2 - r * r) / (2 * l1 * d)) <= 1
            else math.nan
            for sign in (-1.0, 1.0)
        ]
        tip = [t for t in tip if math.isfinite(t)]
        tan = np.unique(
            np.r_[np.linspace(0.0, 1.0, n_tan), (wrap(np.array(tip)) + math.pi) / TWO_PI]
        )
        u0.extend([arc] * 3)
        u0.extend([tan] * 2)
    kind = np.tile(np.array([S_MIN, S_MAX, S_MAX, TANGENT, TANGENT], dtype=np.intp), k)
    return Curves(
        np.repeat(C, 5, axis=0),
        np.repeat(C, 5, axis=0),
        kind,
        np.tile([0.0, 0.0, 0.0, -math.pi, -math.pi], k),
        np.tile([TWO_PI, TWO_PI, TWO_PI, math.pi, math.pi], k),
        np.tile([1.0, 1.0, -1.0, 1.0, -1.0], k),
        tuple(u0),
        np.repeat(R, 5),
    )


@dataclass(frozen=True)
class CurveSamples:
    """Samples ``points`` (m, 2) of curves ``ids`` (m,) at parameters ``u`` (m,) (NaN rows out
    of reach), unordered."""

    points: NDArray[np.float64]
    ids: NDArray[np.intp]
    u: NDArray[np.float64]


def sample_curves(curves: Curves, l1: float, l2: float, step: float) -> CurveSamples:
    """Samples of every curve, refined until consecutive samples are within ``step`` [rad]
    on the torus (a NaN sample ends a curve: it never counts as a gap)."""
    if len(curves) == 0:
        return CurveSamples(np.empty((0, 2)), np.empty(0, np.intp), np.empty(0))
    sizes = np.array([len(u) for u in curves.u0])
    ids = np.repeat(np.arange(len(curves)), sizes)
    u = np.concatenate(curves.u0)
    pts = evaluate(curves, ids, u, l1, l2)
    pair = np.flatnonzero(ids[1:] == ids[:-1])
    cid, uL, uR, pL, pR = ids[pair], u[pair], u[pair + 1], pts[pair], pts[pair + 1]
    all_pts, all_ids, all_u = [pts], [ids], [u]
    for _ in range(MAX_ROUNDS):
        with np.errstate(invalid="ignore"):
            gap = np.any(np.abs(wrap(pR - pL)) > step, axis=1)  # False where NaN
        if not gap.any():
            break
        cid, uL, uR, pL, pR = cid[gap], uL[gap], uR[gap], pL[gap], pR[gap]
        um = 0.5 * (uL + uR)
        pm = evaluate(curves, cid, um, l1, l2)
        all_pts.append(pm)
        all_ids.append(cid)
        all_u.append(um)
        cid, uL, uR = np.concatenate([cid, cid]), np.concatenate([uL, um]), np.concatenate([um, uR])
        pL, pR = np.concatenate([pL, pm]), np.concatenate([pm, pR])
    return CurveSamples(np.concatenate(all_pts), np.concatenate(all_ids), np.concatenate(all_u))


def point_curve_cells(
    grid: CGrid, p: NDArray[np.float64], l1: float, l2: float, tol: float = 1e-9
) -> NDArray[np.bool_]:
    """Every closed cell (n1, n2) of ``grid`` that the link-2 curve of the point ``p`` meets,
    exactly (ties within ``tol`` [rad] of a grid line count on both sides).

    For a given θ1 link 2 passes through p at one θ2 only, g(θ1) = atan2(p − elbow) − θ1, and
    only where p is within l2 of the elbow: on the arc |θ1 − φ| ≤ acos((d² + l1² − l2²) /
    (2 d l1)) — the curve is the graph of g there (its two ends are the tip on p). g is
    monotonic between its critical angles θ1 = φ ± acos(d / l1) (where the elbow's motion turns
    the direction to p at the rate of θ1; only for d ≤ l1), so over each column its range
    comes from the column's ends and the critical angles inside."""
    x, y = float(p[0]), float(p[1])
    d = math.hypot(x, y)
    cells = np.zeros(grid.shape, dtype=bool)
    if d < 1e-12:
        return cells
    c = (d * d + l1 * l1 - l2 * l2) / (2.0 * d * l1)
    if c > 1.0 + REACH_TOL:
        return cells  # link 2 cannot reach p
    phi = math.atan2(y, x)
    half = math.pi if c <= -1.0 else math.acos(min(1.0, c))
    size = grid.cell_size()
    n1, n2 = grid.shape
    lines = grid.origin[0] + np.arange(n1 + 1) * size[0]
    start = phi - half  # the domain is [start, start + 2 half], periodic in θ1
    lo_off = (lines[:-1] - tol - start) % TWO_PI
    los, his, cols = [], [], []
    for shift in (0.0, TWO_PI):  # the column against the domain and against its next turn
        lo = np.maximum(lo_off, shift)
        hi = np.minimum(lo_off + size[0] + 2 * tol, shift + 2 * half)
        ok = lo <= hi
        los.append(lo[ok] - shift + start)
        his.append(hi[ok] - shift + start)
        cols.append(np.flatnonzero(ok))
    lo, hi, col = np.concatenate(los), np.concatenate(his), np.concatenate(cols)
    if len(col) == 0:
        return cells
    crit = [phi + s * math.acos(d / l1) for s in (-1.0, 1.0)] if d <= l1 else []
    t = [lo, hi]
    for a in crit:  # the critical angle's copy inside [lo, hi], else lo
        turn = np.ceil((lo - a) / TWO_PI) * TWO_PI + a
        t.append(np.where(turn <= hi, turn, lo))
    T = np.sort(np.stack(t, axis=1), axis=1)  # (m, 2..4) evaluation angles per column piece

    def g(th: NDArray[np.float64]) -> NDArray[np.float64]:
        return np.arctan2(y - l1 * np.sin(th), x - l1 * np.cos(th)) - th

    G = g(T)
    # unwrap along each piece: g is monotonic between evaluation angles, its sign from the middle
    mid = g(0.5 * (T[:, 1:] + T[:, :-1]))
    rise = wrap(mid - G[:, :-1]) >= 0
    step = np.where(rise, (G[:, 1:] - G[:, :-1]) % TWO_PI, -((G[:, :-1] - G[:, 1:]) % TWO_PI))
    step = np.where(T[:, 1:] - T[:, :-1] > 0, step, 0.0)
    G = G[:, :1] + np.concatenate([np.zeros((len(G), 1)), np.cumsum(step, axis=1)], axis=1)
    gmin, gmax = G.min(axis=1) - tol, G.max(axis=1) + tol
    full = gmax - gmin >= TWO_PI
    cells[col[full]] = True
    rows0 = grid.origin[1]
    for k in range(-2, 3):  # the copies of [gmin, gmax] that land on the grid
        r0 = np.floor((gmin + k * TWO_PI - rows0) / size[1]).astype(int)
        r1 = np.floor((gmax + k * TWO_PI - rows0) / size[1]).astype(int)
        r0, r1 = np.clip(r0, 0, n2), np.clip(r1, -1, n2 - 1)
        for i, a, b in zip(col[~full], r0[~full], r1[~full], strict=True):
            if a <= b:
                cells[i, a : b + 1] = True
    return cells
