"""The analytic C-space of the planar 2R arm against the brute-force sampled one (coal)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from matplotlib.path import Path

import armplan
from armplan.collision import (
    Capsule,
    CollisionWorld,
    Cylinder,
    Point,
    Polygon,
    Segment,
    Sphere,
    load_scene,
)
from armplan.cspace import CGrid, analytic_cspace, build_cspace, dilate, label, sampled_cspace
from armplan.cspace.analytic import link1_intervals, point_curve
from armplan.cspace.curves import (
    Curves,
    edge_curves,
    point_curve_cells,
    sample_curves,
    sweep_curves,
    wrap,
)
from armplan.cspace.planar_check import PlanarScene, links, segments_intersect
from armplan.cspace.sampled import touched_cells
from armplan.cspace.scene_cspace import cspace_grid, iou, reference_cspace
from armplan.pose import Pose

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


@settings(max_examples=25, deadline=None)
@given(st.lists(st.tuples(coord, coord), min_size=1, max_size=3))
def test_point_curves_are_the_cells_coal_finds_on_them(arm, points):
    """Points with zero-thickness links: the analytic curves' cells are exactly the closed cells
    in which coal's distance reaches zero (minimised along the cell edges)."""
    obstacles = [Point(position=p) for p in points]
    grid = CGrid(2.0)
    A = analytic_cspace(obstacles, L1, L2, grid)
    T = touched_cells(CollisionWorld(arm, obstacles, link_radius=0.0), grid)
    if any(math.hypot(*p) < 1e-12 for p in points):
        assert A.all()  # the base: link 1 everywhere (coal's distance has no zero to find)
    else:
        np.testing.assert_array_equal(A, T)


@pytest.mark.parametrize(
    "obstacles",
    [
        # the elbow circle crossing an edge: link 2 touches it for every θ2 (s = 0)
        [
            Segment(points=[[0.0, -0.001], [0.1, -0.001]]),
            Polygon(
                vertices=[
                    [0.2309975, 1.00649999],
                    [0.15532736, 1.04890589],
                    [0.15692397, 0.96217826],
                ]
            ),
        ],
        # link 1 at a cell centre (45°) exactly through an edge's end
        [Segment(points=[[0.01, 0.01], [0.11, 0.01]])],
        # the tip 6.5e-7 m outside a triangle at a cell centre (coal's GJK tolerance)
        [Polygon(vertices=[[0.248, 0.248], [-0.12520183, 0.46207592], [-0.12158468, 0.03184921]])],
    ],
)
def test_cases_hypothesis_found(arm, obstacles):
    A, S, _, _ = _compare(arm, obstacles)
    np.testing.assert_array_equal(A, S)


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


@pytest.mark.parametrize("name", ["point", "five_obstacles"])
def test_figure_scenes_match_the_reference_at_fine_resolution(name):
    """The targets: IoU >= 0.99 at 1°, >= 0.995 at 0.5° (measured: exactly 1). The reference
    is the sampled grid plus the cells coal finds on the point obstacles' curves."""
    scene = load_scene(f"examples/scenes/{name}.yaml")
    for res in (1.0, 0.5):
        a = build_cspace(scene, "analytic", res)
        reference = reference_cspace(scene, res)
        assert iou(a.occupied, reference.occupied) >= (0.99 if res == 1.0 else 0.995)
        assert reference.touched.sum() > 100  # the point's curve: centre sampling misses it
        assert a.checks < reference.sampled.checks / 10


def test_coal_decides_zero_thickness_contacts_to_a_nanometre(arm):
    """Regression (found by hypothesis): with coal's default GJK tolerance (1e-6 m) a tip
    6.5e-7 m outside a triangle was reported colliding; armplan asks for 1e-9 m."""
    triangle = Polygon(
        vertices=[[0.248, 0.248], [-0.12520183, 0.46207592], [-0.12158468, 0.03184921]]
    )
    world = CollisionWorld(arm, [triangle], link_radius=0.0)
    q = np.radians([1.0, 163.0])
    assert not world.in_collision(q)
    assert world.distance(q).distance == pytest.approx(6.463e-7, rel=1e-3)
    scene = PlanarScene([], [], [triangle.vertices], L1, L2)
    assert not scene.check(q[None])[0]


def test_planar_check_prunes_nothing_it_needs():
    """The pruned closed-form check against every link–edge pair tested directly."""
    rng = np.random.default_rng(7)
    Q = rng.uniform(-math.pi, math.pi, (4000, 2))
    base, elbow, tip = links(Q, L1, L2)
    for _ in range(20):
        centre = rng.uniform(-1.8, 1.8, 2)
        poly = centre + rng.uniform(0.05, 0.6) * np.stack(
            [np.cos(a := np.sort(rng.uniform(0, 2 * math.pi, 4))), np.sin(a)], axis=1
        )
        edges = [(poly[i], poly[(i + 1) % 4]) for i in range(4)]
        hit = PlanarScene([], edges, [poly], L1, L2).check(Q)
        brute = np.zeros(len(Q), dtype=bool)
        for a, b in edges:
            for p, q in ((base, elbow), (elbow, tip)):
                brute |= segments_intersect(p, q, a, b)
        inside = Path(poly).contains_points(elbow) | Path(poly).contains_points(base)
        np.testing.assert_array_equal(hit, brute | inside)


def test_link1_intervals_are_where_link1_crosses(arm):
    rng = np.random.default_rng(3)
    c1 = np.linspace(-math.pi, math.pi, 3601)
    for _ in range(30):
        a, b = rng.uniform(-1.3, 1.3, 2), rng.uniform(-1.3, 1.3, 2)
        starts, widths, _ = link1_intervals(a[None], b[None], L1)
        elbow = L1 * np.stack([np.cos(c1), np.sin(c1)], axis=1)
        crossing = segments_intersect(np.zeros_like(elbow), elbow, a, b)
        inside = ((c1[:, None] - starts[None]) % (2 * math.pi) <= widths[None]).any(axis=1)
        # equal away from the interval ends (rounding at the two tangent angles)
        ends = np.r_[starts, starts + widths]
        far = np.min(np.abs(wrap(c1[:, None] - ends[None])), axis=1, initial=1.0) > 1e-9
        np.testing.assert_array_equal(inside[far], crossing[far])


def test_curve_samples_are_within_half_a_cell():
    step = 0.5 * math.radians(1.0)
    A, B = np.array([[-0.4, 1.2], [0.9, -0.9]]), np.array([[0.5, 1.35], [1.4, -0.7]])
    sweeps = sweep_curves(np.array([[1.45, 0.35], [0.3, -0.2], [-1.1, 0.1]]), L1, L2, step)
    curves = Curves.concat([sweeps, edge_curves(A, B, L1, L2, step)])
    samples = sample_curves(curves, L1, L2, step)
    order = np.lexsort((samples.u, samples.ids))
    pts, ids = samples.points[order], samples.ids[order]
    same = (ids[1:] == ids[:-1]) & np.isfinite(pts[1:, 0]) & np.isfinite(pts[:-1, 0])
    assert np.abs(wrap(np.diff(pts, axis=0)[same])).max() <= step
    # the samples lie on the curves: link 2 passes through each sweep's point
    on_sweep = samples.ids < len(sweeps)
    _, elbow, tip = links(samples.points[on_sweep], L1, L2)
    P = curves.A[samples.ids[on_sweep]]
    cross = (tip - elbow)[:, 0] * (P - elbow)[:, 1] - (tip - elbow)[:, 1] * (P - elbow)[:, 0]
    assert np.abs(cross).max() < 1e-12


@pytest.mark.parametrize(
    "p", [(1.45, 0.35), (0.3, -0.2), (0.054, 0.388), (-0.999, 0.04), (1.79, 0.0)]
)
def test_point_curve_cells_hold_the_law_of_cosines_samples(p):
    """The closed-form cells of a point's curve (graph θ2 = g(θ1)) against the s sweep of
    the law of cosines, sampled finely: every sample in a cell, every cell near a sample."""
    grid = CGrid(2.0)
    cells = point_curve_cells(grid, np.array(p), L1, L2)
    samples = point_curve(np.array(p), L1, L2, 0.01 * grid.res)
    hit = grid.rasterize(samples)
    assert cells.any() and np.all(cells[hit])
    assert np.all(dilate(hit, 1)[cells])


def test_touched_cells_needs_points_and_stick_links(arm):
    with pytest.raises(armplan.InvalidArgumentError, match="point obstacles"):
        touched_cells(
            CollisionWorld(arm, [Segment(points=[[1, 0], [1, 1]])], link_radius=0.0), CGrid(5.0)
        )
    with pytest.raises(armplan.InvalidArgumentError, match="stick links"):
        touched_cells(CollisionWorld(arm, [Point(position=(1, 0))]), CGrid(5.0))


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
    np.testing.assert_array_equal(B, C)  # the growth is exact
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


def test_first_order_dilation_against_closed_forms(arm):
    from armplan.bench.cspace import first_order_k

    res = math.radians(1.0)
    # link 1 passing Δ beside a point at d = 0.5, link 2 turned away: σ = d sin Δ, ∇σ = (d cos Δ, 0)
    world = CollisionWorld(arm, [Point(position=(0.5, 0.0))], link_radius=0.0)
    delta = 0.05
    assert first_order_k(world, np.array([[delta, math.pi / 2]]), res) == math.ceil(
        math.tan(delta) / res
    )
    # the stretched arm pointing at a point beyond its reach: the clearance is stationary, no
    # dilation of the (empty) thin C-obstacle reaches it
    beyond = CollisionWorld(arm, [Point(position=(2.0, 0.0))], link_radius=0.0)
    assert first_order_k(beyond, np.array([[0.0, 0.0]]), res) is None


def test_morphology_matches_scipy_on_the_tiled_torus():
    from scipy import ndimage

    from armplan.cspace import erode

    rng = np.random.default_rng(1)
    for _ in range(30):
        m = rng.random((40, 37)) > 0.7
        k = int(rng.integers(1, 4))
        square = np.ones((2 * k + 1, 2 * k + 1), dtype=bool)
        tiled = np.tile(m, (3, 3))  # the torus, unrolled: the middle copy sees its wrap
        middle = (slice(40, 80), slice(37, 74))
        np.testing.assert_array_equal(dilate(m, k), ndimage.binary_dilation(tiled, square)[middle])
        np.testing.assert_array_equal(erode(m, k), ndimage.binary_erosion(tiled, square)[middle])
        np.testing.assert_array_equal(dilate(m, k, wrap=False), ndimage.binary_dilation(m, square))
        np.testing.assert_array_equal(
            erode(m, k, wrap=False), ndimage.binary_erosion(m, square, border_value=1)
        )


def test_joint_limits_give_a_box_grid_without_wrap():
    scene = load_scene("examples/scenes/limited.yaml")
    np.testing.assert_allclose(scene.robot.upper, np.radians([150, 160]))
    assert cspace_grid(load_scene("examples/scenes/point.yaml").robot).torus
    for res in (2.0, 0.9):  # 0.9° does not divide the spans: the cells shrink to tile them
        a = build_cspace(scene, "analytic", res)
        grid = a.grid
        assert not grid.torus and grid.shape == (
            math.ceil(300 / res),
            math.ceil(320 / res),
        )
        c1, c2 = grid.centres()
        assert c1[-1] < math.radians(150) and c2[-1] < math.radians(160)
        reference = reference_cspace(scene, res)
        np.testing.assert_array_equal(a.occupied, reference.occupied)
        assert reference.touched.any() and a.occupied.any()
    # at 2° the box's cells are the torus's: the box is the torus C-space cut at the limits
    box = build_cspace(scene, "analytic", 2.0).occupied
    torus = analytic_cspace(scene.obstacles, L1, L2, CGrid(2.0))
    np.testing.assert_array_equal(box, torus[15:165, 10:170])
    assert torus[:15].any() and not np.array_equal(torus[15:165], torus[:150])


def test_scene_limits_are_checked(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(
        "robot: {name: planar2r, limits: [[1, 0], [-1, 1]]}\nobstacles: []\n", encoding="utf-8"
    )
    with pytest.raises(armplan.ArmplanError, match="limits"):
        load_scene(bad)
    bad.write_text("robot: {name: planar2r, limits: [1, 2, 3]}\nobstacles: []\n", encoding="utf-8")
    with pytest.raises(armplan.ArmplanError, match="robot.limits"):
        load_scene(bad)


@settings(max_examples=30, deadline=None)
@given(
    st.lists(st.one_of(segments(), triangles()), min_size=1, max_size=2),
    st.tuples(*[st.integers(30, 180) for _ in range(4)]),
)
def test_box_grids_match_the_sampled_cspace_exactly(arm, obstacles, limits_deg):
    lower = (-math.radians(limits_deg[0]), -math.radians(limits_deg[1]))
    upper = (math.radians(limits_deg[2]), math.radians(limits_deg[3]))
    grid = CGrid(3.0, lower, upper)
    A = analytic_cspace(obstacles, L1, L2, grid)
    S = sampled_cspace(CollisionWorld(arm, obstacles, link_radius=0.0), grid)
    np.testing.assert_array_equal(A, S)


@settings(max_examples=20, deadline=None)
@given(
    st.lists(st.one_of(segments(), triangles()), min_size=1, max_size=2),
    st.lists(st.tuples(coord, coord), min_size=1, max_size=2),
)
def test_mixed_scenes_match_centres_plus_curve_cells(arm, shapes, points):
    """Points among full-dimensional obstacles: the analytic grid is the sampled grid plus the
    cells coal finds on the points' curves."""
    if any(math.hypot(*p) < 1e-12 for p in points):
        points = [(p[0] + 0.5, p[1]) for p in points]  # the base point fills everything
    pins = [Point(position=p) for p in points]
    grid = CGrid(3.0)
    A = analytic_cspace([*shapes, *pins], L1, L2, grid)
    S = sampled_cspace(CollisionWorld(arm, [*shapes, *pins], link_radius=0.0), grid)
    T = touched_cells(CollisionWorld(arm, pins, link_radius=0.0), grid)
    np.testing.assert_array_equal(A, S | T)


@st.composite
def disks(draw):
    c = [draw(coord), draw(coord)]
    r = draw(st.integers(10, 600)) / 1000.0
    kind = draw(st.sampled_from(["sphere", "cylinder", "capsule"]))
    if kind == "sphere":  # off the plane: its section is a smaller disk
        z = draw(st.integers(-9, 9)) * r / 10
        return Sphere(radius=r, pose=Pose(np.array([c[0], c[1], z])))
    shape = Cylinder if kind == "cylinder" else Capsule
    return shape(radius=r, length=0.2, pose=Pose(np.array([c[0], c[1], 0.05])))


@settings(max_examples=40, deadline=None)
@given(st.lists(st.one_of(disks(), segments(), triangles()), min_size=1, max_size=3))
def test_round_obstacles_match_the_sampled_cspace_exactly(arm, obstacles):
    """Spheres, and cylinders and capsules along z, cut the plane in disks: their C-obstacles
    (arcs, and link 2 tangent to the circles) against coal."""
    A, S, _, _ = _compare(arm, obstacles)
    np.testing.assert_array_equal(A, S)


def test_round_obstacles_need_their_axis_along_z(arm):
    tilted = Cylinder(radius=0.1, length=0.3, pose=Pose.from_rpy([1.0, 0.0, 0.0], [0.3, 0, 0]))
    with pytest.raises(armplan.InvalidArgumentError, match="axis along the base z"):
        analytic_cspace([tilted], L1, L2, CGrid(5.0))


def test_analytic_needs_stick_links():
    scene = load_scene("examples/scenes/segment.yaml")
    urdf_shapes = CollisionWorld(scene.robot, scene.obstacles)  # no link_radius
    with pytest.raises(armplan.InvalidArgumentError, match="needs stick links"):
        build_cspace(scene, "analytic", 5.0, urdf_shapes)


def test_out_of_plane_geometry_is_seen_alike_by_both_methods():
    """A point 5 m above the arm's plane blocked the analytic C-space only (z was dropped):
    points, segments and polygons off the plane are sectioned like solids. Where nothing
    meets the plane both methods' grids are empty; a segment through the plane gives the
    analytic grid of its crossing point, a prism through it that of its polygon in the plane
    (and the sampled grids agree with those too)."""
    from armplan.collision.scene import parse_scene
    from armplan.cspace.scene_cspace import build_cspace

    robot = {"name": "planar2r", "l1": 1.0, "l2": 0.8}
    cases = {
        "point above": [{"type": "point", "position": [1.3, 0.5, 5.0]}],
        "segment above": [{"type": "segment", "points": [[1.2, 0.3, 2.0], [0.2, 1.3, 2.0]]}],
        "segment through": [{"type": "segment", "points": [[1.2, 0.3, -1.0], [1.2, 0.3, 1.0]]}],
        "polygon above": [
            {
                "type": "polygon",
                "vertices": [[1, 0], [1.4, 0], [1.2, 0.4]],
                "pose": {"position": [0, 0, 5.0]},
            }
        ],
        "polygon through": [
            {
                "type": "polygon",
                "vertices": [[1, 0], [1.4, 0], [1.2, 0.4]],
                "height": 0.2,
                "pose": {"position": [0, 0, 0.05]},
            }
        ],
    }
    # what each case is in the plane: nothing, a point, the polygon itself
    same = {
        "segment through": [{"type": "point", "position": [1.2, 0.3]}],
        "polygon through": [{"type": "polygon", "vertices": [[1, 0], [1.4, 0], [1.2, 0.4]]}],
    }

    def grids(obstacles, name):
        scene = parse_scene({"robot": robot, "obstacles": obstacles}, name)
        return build_cspace(scene, "analytic", 2.0).occupied, reference_cspace(scene, 2.0)

    for name, obstacles in cases.items():
        analytic, reference = grids(obstacles, name)
        if name in same:
            in_plane, in_plane_reference = grids(same[name], name)
            assert analytic.any() and np.array_equal(analytic, in_plane), name
            assert np.array_equal(reference.sampled.occupied, in_plane_reference.sampled.occupied)
        else:
            assert not analytic.any() and not reference.occupied.any(), name
    tilted = {
        "type": "polygon",
        "vertices": [[1, 0], [1.4, 0], [1.2, 0.4]],
        "pose": {"position": [0, 0, 0], "rpy": [0.3, 0, 0]},
    }
    scene = parse_scene({"robot": robot, "obstacles": [tilted]}, "tilted")
    with pytest.raises(armplan.InvalidArgumentError, match="tilted"):
        build_cspace(scene, "analytic", 2.0)
