"""The analytic C-space of the planar 2R arm against the brute-force sampled one (coal)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import armplan
from armplan.collision import CollisionWorld, Point, Polygon, Segment, load_scene
from armplan.cspace import CGrid, analytic_cspace, build_cspace, dilate, label, sampled_cspace
from armplan.cspace.scene_cspace import iou

L1, L2 = 1.0, 0.8


@pytest.fixture(scope="module")
def arm():
    return armplan.load_robot("planar2r")


def _compare(arm, obstacles, res=2.0):
    world = CollisionWorld(arm, obstacles, link_radius=0.0)
    grid = CGrid(res)
    A = analytic_cspace(obstacles, L1, L2, grid)  # closed-form checks: independent of coal
    S = sampled_cspace(world, grid)
    return A, S, world, grid


# millimetre coordinates: coal's GJK decides contacts of zero-thickness shapes only to ~1e-9 m,
# so sub-micrometre near-misses (a segment passing 1e-11 m from the base) are not comparable
coord = st.integers(-2200, 2200).map(lambda v: v / 1000.0)


@st.composite
def segments(draw):
    a = np.array([draw(coord), draw(coord)])
    b = a + np.array([draw(coord) / 2.2, draw(coord) / 2.2])
    if np.linalg.norm(b - a) < 1e-3:
        b = a + np.array([0.1, 0.0])
    return Segment(points=[a, b])


@st.composite
def triangles(draw):
    c = np.array([draw(coord), draw(coord)])
    r = draw(st.integers(50, 500)) / 1000.0
    a0 = draw(st.integers(0, 628)) / 100.0
    v = [c + r * np.array([math.cos(a0 + k * 2.1), math.sin(a0 + k * 2.1)]) for k in range(3)]
    return Polygon(vertices=v)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.one_of(segments(), triangles()), min_size=1, max_size=3))
def test_full_dimensional_obstacles_match_the_sampled_cspace_exactly(arm, obstacles):
    A, S, _, _ = _compare(arm, obstacles)
    np.testing.assert_array_equal(A, S)


def _arm_point_distance(Q: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Closed-form distance of point p to the two links for configurations Q (m, 2)."""
    elbow = L1 * np.stack([np.cos(Q[:, 0]), np.sin(Q[:, 0])], 1)
    tip = elbow + L2 * np.stack([np.cos(Q.sum(1)), np.sin(Q.sum(1))], 1)

    def seg(a, b):
        ab = b - a
        t = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.einsum("ij,ij->i", ab, ab), 0, 1)
        return np.linalg.norm(p - (a + t[:, None] * ab), axis=1)

    return np.minimum(seg(np.zeros_like(elbow), elbow), seg(elbow, tip))


@settings(max_examples=25, deadline=None)
@given(st.lists(st.tuples(coord, coord), min_size=1, max_size=3))
def test_point_curves_are_confirmed_within_one_cell(arm, points):
    obstacles = [Point(position=p) for p in points]
    grid = CGrid(2.0)
    A = analytic_cspace(obstacles, L1, L2, grid)
    Q = grid.configurations()
    h = grid.cell_size()[0] / 2
    dist = np.min([_arm_point_distance(Q, np.array(p)) for p in points], axis=0)
    # every occupied cell holds a configuration touching a point: the arm at the centre is
    # within the cell's sweep (reach × h for θ1, l2 × h for θ2)
    assert np.all(dist[A.ravel()] <= (L1 + L2) * h + L2 * h + 1e-12)
    # and vice versa: where the arm passes within 1 mm of a point, the cell or a neighbour
    # is occupied
    near = dist <= 1e-3
    assert np.all(dilate(A, 1).ravel()[near])


def test_segment_leaving_the_reach_circle(arm):
    """Regression: the boundary curves end on the circle d = l1 + l2 (found by hypothesis)."""
    A, S, _, _ = _compare(arm, [Segment(points=[[0.0, 2.125], [1.0, 1.125]])])
    np.testing.assert_array_equal(A, S)
    assert S.sum() > 500


@pytest.mark.parametrize("p", [(1.0, 0.0), (0.0, 1.0), (0.6, 0.8)])  # exactly at d = l1
def test_points_at_the_elbow_radius(arm, p):
    A, _, _, grid = _compare(arm, [Point(position=p)])
    phi = math.atan2(p[1], p[0])
    column = int(np.floor((phi + math.pi) / grid.cell_size()[0])) % grid.shape[0]
    assert A[column].all()  # link 1 passes through the point for every θ2


def test_base_point_occupies_everything_and_far_obstacles_nothing(arm):
    A, S, _, _ = _compare(arm, [Point(position=(0.0, 0.0))])
    assert A.all() and S.all()
    A, S, _, _ = _compare(arm, [Segment(points=[[2.5, 0], [2.5, 1]]), Point(position=(0, 2))])
    assert not A.any() and not S.any()


def test_wrap_around_is_one_region(arm):
    # a segment at θ1 = π (negative x axis) within reach of link 1: its band crosses ±π
    A, S, _, _ = _compare(arm, [Segment(points=[[-0.8, -0.1], [-0.8, 0.1]])], res=1.0)
    np.testing.assert_array_equal(A, S)
    assert A[0].any() and A[-1].any()  # occupied on both sides of the seam
    j = int(np.flatnonzero(A[0] & A[-1])[0])
    wrapped = label(A, wrap=True)[0]
    assert wrapped[0, j] == wrapped[-1, j]  # one region across θ1 = ±π
    flat = label(A, wrap=False)[0]
    assert flat[0, j] != flat[-1, j]  # two without the identification


def test_figure_scene_matches_at_fine_resolution():
    scene = load_scene("examples/scenes/five_obstacles.yaml")
    for res in (1.0, 0.5):
        a = build_cspace(scene, "analytic", res)
        s = build_cspace(scene, "sampled", res)
        assert iou(a.occupied, s.occupied) >= (0.99 if res == 1.0 else 0.995)
        assert a.checks < s.checks / 10


def test_cspace_errors(arm):
    with pytest.raises(armplan.InvalidArgumentError, match="resolution_deg"):
        CGrid(0.0)
    scene = load_scene("examples/scenes/five_obstacles.yaml")
    with pytest.raises(armplan.InvalidArgumentError, match="method 'exact'"):
        build_cspace(scene, "exact")
    irb = armplan.load_robot("irb120")
    with pytest.raises(armplan.InvalidArgumentError, match="2- or 3-joint"):
        sampled_cspace(CollisionWorld(irb, []))


@pytest.mark.parametrize("radius", [0.05, 0.1])
def test_minkowski_grown_obstacles_match_coal_capsules(arm, radius):
    from armplan.cspace.thick import grow_obstacles

    obstacles = [
        Segment(points=[[0.6, 0.9], [1.3, 0.2]]),
        Polygon(vertices=[[-0.3, 0.7], [0.3, 0.7], [0.3, 1.0], [-0.3, 1.0]]),
        Point(position=(-1.2, -0.6)),
    ]
    grid = CGrid(2.0)
    B = analytic_cspace(grow_obstacles(obstacles, {}, radius), L1, L2, grid)
    thick = CollisionWorld(arm, obstacles, link_radius=radius)
    C = sampled_cspace(thick, grid)
    assert not np.any(C & ~B)  # the circumscribed disk polygon is conservative
    assert iou(B, C) >= 0.99
    with pytest.raises(armplan.InvalidArgumentError, match="radius must be > 0"):
        grow_obstacles(obstacles, {}, 0.0)


def test_morphology_wraps_around_the_torus():
    from armplan.cspace import close, erode

    g = np.zeros((8, 8), dtype=bool)
    g[0, 0] = True
    d = dilate(g, 1)
    assert d[7, 7] and d[1, 1] and d.sum() == 9  # the neighbours across both seams
    assert not dilate(g, 1, wrap=False)[7, 7]
    assert erode(d, 1).sum() == 1 and erode(d, 1)[0, 0]
    gap = np.zeros((8, 8), dtype=bool)
    gap[:, 2] = gap[:, 4] = True  # two walls with a one-cell gap between
    assert close(gap, 1)[:, 3].all()
