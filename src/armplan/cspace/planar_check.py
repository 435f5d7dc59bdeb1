"""Exact collision test of a zero-thickness planar 2R arm against points, segments, polygons
and disks, vectorised over configurations — closed-form 2-D geometry, independent of coal.

Link 1 runs from the base to the elbow, link 2 from the elbow to the tip. A link meets an
edge when the two segments intersect (orientation tests, touching included), and meets a
polygon when it meets an edge or lies inside (its start point inside, by ray casting).
A point obstacle is hit when it lies on a link (distance below ``tol``), a disk when a link
comes within its radius of the centre.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

__all__ = ["PlanarScene", "links"]


def links(
    Q: NDArray[np.float64], l1: float, l2: float
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Base (m, 2) zeros, elbows (m, 2) and tips (m, 2) of configurations Q (m, 2)."""
    elbow = l1 * np.stack([np.cos(Q[:, 0]), np.sin(Q[:, 0])], axis=1)
    t12 = Q[:, 0] + Q[:, 1]
    tip = elbow + l2 * np.stack([np.cos(t12), np.sin(t12)], axis=1)
    return np.zeros_like(elbow), elbow, tip


def _orient(a, b, c):
    return (b[..., 0] - a[..., 0]) * (c[..., 1] - a[..., 1]) - (b[..., 1] - a[..., 1]) * (
        c[..., 0] - a[..., 0]
    )


def _on_segment(a, b, c, tol):
    return (
        (np.minimum(a[..., 0], b[..., 0]) - tol <= c[..., 0])
        & (c[..., 0] <= np.maximum(a[..., 0], b[..., 0]) + tol)
        & (np.minimum(a[..., 1], b[..., 1]) - tol <= c[..., 1])
        & (c[..., 1] <= np.maximum(a[..., 1], b[..., 1]) + tol)
    )


def segments_intersect(p1, p2, q1, q2, tol: float = 1e-12) -> NDArray[np.bool_]:
    """Whether segments p1p2 and q1q2 intersect (broadcasting over leading axes). Proper
    crossings from the signs of four orientations; the touching cases (an orientation within
    ``tol`` of 0, measure zero for cell centres) are resolved only where they occur."""
    d1, d2 = _orient(q1, q2, p1), _orient(q1, q2, p2)
    d3, d4 = _orient(p1, p2, q1), _orient(p1, p2, q2)
    hit = (d1 * d2 < 0) & (d3 * d4 < 0)
    near = (np.abs(d1) <= tol) | (np.abs(d2) <= tol) | (np.abs(d3) <= tol) | (np.abs(d4) <= tol)
    if np.any(near):
        P1, P2, Q1, Q2 = (np.broadcast_to(x, (*near.shape, 2))[near] for x in (p1, p2, q1, q2))
        e1, e2, e3, e4 = d1[near], d2[near], d3[near], d4[near]
        touch = (
            ((np.abs(e1) <= tol) & _on_segment(Q1, Q2, P1, tol))
            | ((np.abs(e2) <= tol) & _on_segment(Q1, Q2, P2, tol))
            | ((np.abs(e3) <= tol) & _on_segment(P1, P2, Q1, tol))
            | ((np.abs(e4) <= tol) & _on_segment(P1, P2, Q2, tol))
        )
        hit[near] |= touch
    return hit


def _inside(points: NDArray[np.float64], poly: NDArray[np.float64]) -> NDArray[np.bool_]:
    """Ray casting: points (m, 2) strictly inside the simple polygon (k, 2)."""
    inside = np.zeros(len(points), dtype=bool)
    x, y = points[:, 0], points[:, 1]
    for i in range(len(poly)):
        (ax, ay), (bx, by) = poly[i], poly[(i + 1) % len(poly)]
        crosses = (ay > y) != (by > y)
        with np.errstate(divide="ignore", invalid="ignore"):
            xs = ax + (y - ay) * (bx - ax) / (by - ay)
        inside ^= crosses & (x < xs)
    return inside


def _distance_to_base(q1: NDArray[np.float64], q2: NDArray[np.float64]) -> NDArray[np.float64]:
    """Distance (E,) from the base to each segment q1→q2 (E, 2)."""
    e = q2 - q1
    ee = np.einsum("ij,ij->i", e, e)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(ee > 0, np.clip(-np.einsum("ij,ij->i", q1, e) / ee, 0.0, 1.0), 0.0)
    return np.hypot(*(q1 + t[:, None] * e).T)


def _segment_distance(
    a: NDArray[np.float64], b: NDArray[np.float64], C: NDArray[np.float64]
) -> NDArray[np.float64]:
    """Distance (m, k) from each point C (k, 2) to each segment a→b (m, 2)."""
    ab = b - a
    rel = C[None, :, :] - a[:, None, :]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.clip(np.einsum("mkj,mj->mk", rel, ab) / np.einsum("mj,mj->m", ab, ab)[:, None], 0, 1)
    return np.linalg.norm(rel - t[..., None] * ab[:, None, :], axis=2)


class PlanarScene:
    """Points (n, 2), edges (each (2, 2)), polygons ((k, 2) each) and disks (centres (k, 2),
    radii (k,)) in the arm's plane.

    Each link is tested only against what it can reach: link 1 against the edges and points
    within l1 of the base, link 2 within l1 + l2; a polygon can hold link 2 (its elbow) only if
    it meets the elbow circle, and one holding the base collides everywhere."""

    def __init__(
        self,
        points: list[NDArray[np.float64]],
        edges: list[tuple],
        polygons: list[NDArray[np.float64]],
        l1: float,
        l2: float,
        point_tol: float = 1e-12,
        disks: tuple[NDArray[np.float64], NDArray[np.float64]] | None = None,
    ) -> None:
        self.points = np.array(points).reshape(-1, 2)
        self.edges = np.array([[a, b] for a, b in edges]).reshape(-1, 2, 2)
        self.polygons = polygons
        self.l1, self.l2, self.point_tol = l1, l2, point_tol
        margin = 1e-9  # [m] keep what is this close to a reach circle
        d_edge = _distance_to_base(self.edges[:, 0], self.edges[:, 1])
        d_point = np.hypot(self.points[:, 0], self.points[:, 1])
        self._edges = (self.edges[d_edge <= l1 + margin], self.edges[d_edge <= l1 + l2 + margin])
        self._points = (
            self.points[d_point <= l1 + margin],
            self.points[d_point <= l1 + l2 + margin],
        )
        C, R = (np.empty((0, 2)), np.empty(0)) if disks is None else disks
        C, R = np.asarray(C, dtype=np.float64).reshape(-1, 2), np.asarray(R, dtype=np.float64)
        gap = np.hypot(C[:, 0], C[:, 1]) - R  # from the base to each disk
        self._disks = tuple((C[gap <= reach], R[gap <= reach]) for reach in (l1, l1 + l2))
        origin = np.zeros((1, 2))
        self.base_inside = any(bool(_inside(origin, poly)[0]) for poly in polygons)
        self._elbow_polygons = [
            poly
            for poly in polygons
            if np.max(np.hypot(poly[:, 0], poly[:, 1])) >= l1 - margin
            and np.min(_distance_to_base(poly, np.roll(poly, -1, axis=0))) <= l1 + margin
        ]

    def check(self, Q: NDArray[np.float64]) -> NDArray[np.bool_]:
        """(m,) collision of each configuration of Q (m, 2)."""
        Q = np.asarray(Q, dtype=np.float64)
        if self.base_inside:
            return np.ones(len(Q), dtype=bool)
        base, elbow, tip = links(Q, self.l1, self.l2)
        hit = np.zeros(len(Q), dtype=bool)
        for (a, b), edges, points, (C, R) in zip(
            ((base, elbow), (elbow, tip)), self._edges, self._points, self._disks, strict=True
        ):
            if len(C):
                hit |= np.any(_segment_distance(a, b, C) <= R[None, :] + self.point_tol, axis=1)
            if len(edges):
                q1, q2 = edges[:, 0], edges[:, 1]
                e = q2 - q1  # (E, 2); orient(q1, q2, p) = e × p - e × q1
                eq1 = e[:, 0] * q1[:, 1] - e[:, 1] * q1[:, 0]
                hit |= self._crosses(a, b, q1, q2, e, eq1)
            for p in points:
                ab = b - a
                t = np.clip(
                    np.einsum("ij,ij->i", p - a, ab) / np.einsum("ij,ij->i", ab, ab), 0.0, 1.0
                )
                hit |= np.linalg.norm(p - (a + t[:, None] * ab), axis=1) <= self.point_tol
        for poly in self._elbow_polygons:
            hit |= _inside(elbow, poly)  # link 2 lying inside (link 1 inside: base inside)
        return hit

    @staticmethod
    def _crosses(a, b, q1, q2, e, eq1) -> NDArray[np.bool_]:
        """Whether link a→b (m, 2) meets any edge q1→q2 (E, 2): orientations with the edge
        terms precomputed; near-zero products (touching) resolved exactly where they occur."""
        d1 = e[None, :, 0] * a[:, None, 1] - e[None, :, 1] * a[:, None, 0] - eq1[None, :]
        d2 = e[None, :, 0] * b[:, None, 1] - e[None, :, 1] * b[:, None, 0] - eq1[None, :]
        r = b - a  # orient(a, b, q) = r × q - r × a
        ra = (r[:, 0] * a[:, 1] - r[:, 1] * a[:, 0])[:, None]
        d3 = r[:, None, 0] * q1[None, :, 1] - r[:, None, 1] * q1[None, :, 0] - ra
        d4 = r[:, None, 0] * q2[None, :, 1] - r[:, None, 1] * q2[None, :, 0] - ra
        p12, p34 = d1 * d2, d3 * d4
        hit = np.any((p12 < 0) & (p34 < 0), axis=1)
        near = (np.abs(p12) <= 1e-12) | (np.abs(p34) <= 1e-12)
        if np.any(near):
            rows, cols = np.nonzero(near)
            np.logical_or.at(hit, rows, segments_intersect(a[rows], b[rows], q1[cols], q2[cols]))
        return hit
