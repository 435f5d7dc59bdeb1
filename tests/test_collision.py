"""The collision world against closed-form 2-D geometry, against coal's own distance, and the
GJK warm-start pitfall."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

import armplan
from armplan import Pose
from armplan.collision import (
    Box,
    CollisionWorld,
    ConvexMesh,
    Cylinder,
    Point,
    Polygon,
    Segment,
    Sphere,
)
from armplan.collision.obstacles import triangulate


def _links(q, l1=1.0, l2=0.8):
    elbow = np.array([l1 * math.cos(q[0]), l1 * math.sin(q[0])])
    tip = elbow + l2 * np.array([math.cos(q[0] + q[1]), math.sin(q[0] + q[1])])
    return [(np.zeros(2), elbow), (elbow, tip)]


def _point_segment(p, a, b):
    t = np.clip(np.dot(p - a, b - a) / np.dot(b - a, b - a), 0.0, 1.0)
    return float(np.linalg.norm(p - (a + t * (b - a))))


def _segments_distance(a, b, c, d):
    def cross(u, v):
        return u[0] * v[1] - u[1] * v[0]

    r, s = b - a, d - c
    den = cross(r, s)
    if abs(den) > 1e-15:
        t, u = cross(c - a, s) / den, cross(c - a, r) / den
        if 0 <= t <= 1 and 0 <= u <= 1:
            return 0.0
    return min(
        _point_segment(a, c, d),
        _point_segment(b, c, d),
        _point_segment(c, a, b),
        _point_segment(d, a, b),
    )


def _inside(p, poly):
    inside = False
    for i in range(len(poly)):
        a, b = poly[i], poly[(i + 1) % len(poly)]
        if (a[1] > p[1]) != (b[1] > p[1]):
            x = a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1])
            inside ^= p[0] < x
    return inside


def _segment_hits_polygon(a, b, poly):
    if _inside(a, poly) or _inside(b, poly):
        return True
    return any(
        _segments_distance(a, b, poly[i], poly[(i + 1) % len(poly)]) == 0 for i in range(len(poly))
    )


@pytest.fixture(scope="module")
def arm():
    return armplan.load_robot("planar2r")


@pytest.mark.parametrize("radius", [0.0, 0.05, 0.2])
def test_point_distance_is_the_closed_form(arm, radius):
    p = np.array([1.3, 0.4])
    world = CollisionWorld(arm, [Point(position=p)], link_radius=radius)
    for q in arm.random_configurations(300, seed=1):
        expected = min(_point_segment(p, a, b) for a, b in _links(q)) - radius
        assert abs(world.distance(q).distance - expected) < 1e-9
        assert world.in_collision(q) == (expected < 0)


def test_segment_distance_and_names(arm):
    seg = np.array([[0.2, 1.1], [1.4, 0.3]])
    world = CollisionWorld(arm, [Segment(points=seg, name="rail")], link_radius=0.0)
    for q in arm.random_configurations(300, seed=2):
        expected = min(_segments_distance(a, b, seg[0], seg[1]) for a, b in _links(q))
        result = world.distance(q)
        assert abs(result.distance - expected) < 1e-9
        assert result.pair[1] == "obstacle:rail#0"


@pytest.mark.parametrize(
    "vertices",
    [
        [[0.6, 0.6], [1.2, 0.5], [0.9, 1.1]],  # triangle
        [[0.5, -0.2], [1.5, -0.2], [1.5, 0.2], [0.5, 0.2]],  # rectangle
        [[0.4, 0.4], [1.4, 0.4], [1.4, 0.7], [0.7, 0.7], [0.7, 1.4], [0.4, 1.4]],  # non-convex L
    ],
)
def test_polygon_collisions_match_2d_geometry(arm, vertices):
    poly = np.array(vertices, dtype=float)
    world = CollisionWorld(arm, [Polygon(vertices=poly)], link_radius=0.0)
    Q = arm.random_configurations(1500, seed=3)
    expected = np.array([any(_segment_hits_polygon(a, b, poly) for a, b in _links(q)) for q in Q])
    assert expected.any() and not expected.all()
    np.testing.assert_array_equal(world.in_collision_batch(Q), expected)
    assert world.checks == len(Q)


def test_triangulation_covers_the_polygon():
    L = np.array([[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]], dtype=float)
    tris = triangulate(L)
    assert len(tris) == 4
    area = sum(
        abs(
            0.5
            * (
                (t[1, 0] - t[0, 0]) * (t[2, 1] - t[0, 1])
                - (t[1, 1] - t[0, 1]) * (t[2, 0] - t[0, 0])
            )
        )
        for t in tris
    )
    assert area == pytest.approx(3.0)


def test_camera_frame_obstacles_land_where_the_transform_says(arm):
    base_T_cam = Pose.from_rpy([0.5, -0.3, 1.2], [math.pi, 0.0, 0.4])
    in_cam = Pose.from_rpy([0.2, 0.1, 1.2], [0.1, 0.2, 0.3])
    world_cam = CollisionWorld(
        arm,
        [Box(size=(0.3, 0.2, 0.5), pose=in_cam, frame="camera")],
        frames={"camera": base_T_cam},
        link_radius=0.02,
    )
    world_base = CollisionWorld(
        arm, [Box(size=(0.3, 0.2, 0.5), pose=base_T_cam @ in_cam)], link_radius=0.02
    )
    obj = world_cam.geometry.geometryObjects[-1]
    np.testing.assert_allclose(obj.placement.homogeneous, (base_T_cam @ in_cam).matrix, atol=1e-12)
    Q = arm.random_configurations(500, seed=4)
    np.testing.assert_array_equal(world_cam.in_collision_batch(Q), world_base.in_collision_batch(Q))


def test_irb120_collisions_agree_with_the_signed_distance(irb120):
    """Regression for the two request pitfalls (see armplan.collision.world): with Pinocchio's
    default requests, 20 % of these configurations came out wrong."""
    world = CollisionWorld(
        irb120, [Box(size=(0.2, 0.2, 0.2), pose=Pose.from_rpy([0.4, 0.0, 0.3], [0, 0, 0]))]
    )
    Q = irb120.random_configurations(1000, seed=5)
    signed = np.array([world.distance(q).distance for q in Q])
    serial = np.array([world.in_collision(q) for q in Q])
    np.testing.assert_array_equal(serial, signed < 0)
    np.testing.assert_array_equal(world.in_collision_batch(Q), serial)
    defaults = world.geometry.createData()  # Pinocchio's own requests
    plain = np.array(
        [
            pin.computeCollisions(
                irb120.model,
                irb120.model.createData(),
                world.geometry,
                defaults,
                irb120.to_pinocchio(q),
                True,
            )
            for q in Q
        ]
    )
    assert (plain != serial).sum() > 0  # the pitfall is real in this wheel
    assert not world.in_collision(np.zeros(6))  # adjacent links touch, but are not checked


def test_deep_cylinder_penetration_confirmed_by_sampling(irb120):
    """link_4 and link_6 at this configuration: points of link_6's cylinder inside link_4's."""
    q = irb120.random_configurations(1000, seed=5)[91]
    frames = irb120.fk_frames(q)
    rng = np.random.default_rng(0)
    n = 20_000
    x, a, r = (
        rng.uniform(-0.013, 0, n),
        rng.uniform(0, 2 * np.pi, n),
        0.02 * np.sqrt(rng.uniform(0, 1, n)),
    )
    pts = frames["link_6"].transform_points(np.stack([x, r * np.cos(a), r * np.sin(a)], 1))
    local = (pts - frames["link_4"].position) @ frames["link_4"].rotation
    inside = (
        (local[:, 0] >= 0.149)
        & (local[:, 0] <= 0.342)
        & (np.hypot(local[:, 1], local[:, 2]) <= 0.065)
    )
    assert inside.mean() > 0.5
    assert CollisionWorld(irb120).in_collision(q)


def test_inflation_grows_convex_links_without_touching_the_robot(irb120):
    box = Box(size=(0.1, 0.1, 0.1), pose=Pose.from_rpy([0.45, 0.0, 0.63], [0, 0, 0]))
    thin = CollisionWorld(irb120, [box])
    thick = CollisionWorld(irb120, [box], inflation=0.03)
    for q in irb120.random_configurations(20, seed=7):
        a, b = thin.distance(q), thick.distance(q)
        robot_pair = not a.pair[1].startswith("obstacle:")
        if a.pair == b.pair and a.distance > 0.07:
            assert b.distance == pytest.approx(
                a.distance - (0.06 if robot_pair else 0.03), abs=1e-6
            )
    # the robot's own model is untouched (GeometryModel.copy shares the coal shapes)
    assert all(
        o.geometry.getSweptSphereRadius() == 0.0 for o in irb120.collision_model.geometryObjects
    )
    # at q = 0, link_4 and link_6 are 19 mm apart along the forearm (IRB120.md shapes)
    assert thin.distance(np.zeros(6)).distance == pytest.approx(0.019, abs=1e-9)
    assert thick.distance(np.zeros(6)).distance == pytest.approx(0.019 - 0.06, abs=1e-9)


def test_other_shapes(arm):
    shapes = [
        Sphere(radius=0.1, pose=Pose.from_rpy([1.2, 0.5, 0], [0, 0, 0])),
        Cylinder(radius=0.1, length=0.5, pose=Pose.from_rpy([-1.2, 0.5, 0], [0, 0, 0])),
        ConvexMesh(
            vertices=[[0.9, -0.9, -0.1], [1.1, -0.9, -0.1], [1.0, -0.7, -0.1], [1.0, -0.8, 0.2]]
        ),
    ]
    world = CollisionWorld(arm, shapes, link_radius=0.0)
    assert world.geometry.ngeoms == 2 + 3
    centre = np.array([1.2, 0.5])
    for q in arm.random_configurations(100, seed=6):
        d = min(_point_segment(centre, a, b) for a, b in _links(q))
        assert (
            world.in_collision(q) == (d < 0.1)
            or abs(d - 0.1) < 1e-9
            or world.distance(q).pair[1] != "obstacle:sphere#0"
        )


@pytest.mark.parametrize(
    ("make", "words"),
    [
        (lambda: Polygon(vertices=[[0, 0], [1, 1], [1, 0], [0, 1]]), "self-intersecting"),
        (lambda: Polygon(vertices=[[0, 0], [1, 0]]), ">= 3 vertices"),
        (lambda: Polygon(vertices=[[0, 0], [1, 0], [np.nan, 1]]), "finite"),
        (lambda: Segment(points=[[1, 1], [1, 1]]), "must differ"),
        (lambda: Box(size=(0.1, -0.1, 0.1)), "box size"),
        (lambda: ConvexMesh(vertices=[[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]]), "volume"),
    ],
)
def test_obstacle_errors(make, words):
    with pytest.raises(armplan.InvalidArgumentError, match=words):
        make()


def test_world_errors(arm, ur5):
    with pytest.raises(armplan.UnknownFrameError, match="camera.*frames: base"):
        CollisionWorld(arm, [Point(position=[1, 0], frame="camera")])
    with pytest.raises(armplan.InvalidArgumentError, match="link_radius"):
        CollisionWorld(arm, [], link_radius=-0.1)
    with pytest.raises(armplan.InvalidArgumentError, match="mesh"):
        CollisionWorld(ur5, [], inflation=0.01)
    with pytest.raises(armplan.InvalidArgumentError, match="no pairs"):
        CollisionWorld(arm, [], link_radius=0.0).distance([0, 0])
