"""The collision world against closed-form 2-D geometry, against coal's own distance, and the
GJK warm-start pitfall."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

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
from armplan.collision.world import FixedCollisionWarning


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


@pytest.fixture(scope="module")
def long_tube(irb120):
    """The IRB 120 as first described, link_4's tube running past joint 5 into link_6 (not
    forked): its deep cylinder–cylinder penetrations showed the request pitfalls."""
    xml = irb120.urdf_xml
    start = xml.index('<link name="link_4">')
    end = xml.index("</link>", start)
    tube = (
        '<link name="link_4"><collision><origin xyz="0.2455 0 0" rpy="0 1.5707963267948966 0"/>'
        '<geometry><cylinder radius="0.065" length="0.193"/></geometry></collision>'
    )
    return armplan.load_robot(xml[:start] + tube + xml[end:], srdf=irb120.srdf_path)


def test_irb120_collisions_agree_with_the_signed_distance(long_tube):
    """Regression for the two request pitfalls (see armplan.collision.world): with Pinocchio's
    default requests, 20 % of these configurations came out wrong."""
    irb120 = long_tube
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


def test_deep_cylinder_penetration_confirmed_by_sampling(long_tube):
    """link_4 and link_6 at this configuration: points of link_6's cylinder inside link_4's."""
    irb120 = long_tube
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
    # at q = 0 the flange (link_6, ending at x 0.374) is 26 mm from the box's face at x 0.40
    nearest = thin.distance(np.zeros(6))
    assert nearest.pair == ("link_6_0", "obstacle:box#0")
    assert nearest.distance == pytest.approx(0.026, abs=1e-9)
    # inflated, a fork prong (ending at x 0.340, inner face y 0.0375) against the flange's rim
    # (x 0.361, radius 0.02) comes first: both grow by 0.03
    rim = thick.distance(np.zeros(6))
    assert {rim.pair[0][:6], rim.pair[1][:6]} == {"link_4", "link_6"}
    assert rim.distance == pytest.approx(math.hypot(0.021, 0.0175) - 0.06, abs=1e-9)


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


def _per_pair(world: CollisionWorld, robot: armplan.Robot, Q, extra_pairs=False):
    """Reference: every checked pair (with ``extra_pairs`` the world-fixed ones too) decided
    one by one by the narrow phase, no broad phase; returns (names of each pair, (N, pairs)
    bool)."""
    geom = world.every_pair_geometry() if extra_pairs else world.geometry.copy()
    from armplan.collision.world import reliable_requests

    gdata = reliable_requests(geom.createData())
    data = robot.model.createData()
    objs = geom.geometryObjects
    names = [(objs[p.first].name, objs[p.second].name) for p in geom.collisionPairs]
    hits = np.zeros((len(Q), len(names)), dtype=bool)
    for i, q in enumerate(Q):
        pin.computeCollisions(robot.model, data, geom, gdata, robot.to_pinocchio(q), False)
        hits[i] = [r.isCollision() for r in gdata.collisionResults]
    return names, hits


PANDA_SCENE = [
    Box(size=(2, 2, 0.3), pose=Pose.from_rpy([0, 0, -0.151], [0, 0, 0]), name="ground"),
    Sphere(radius=0.2, pose=Pose.from_rpy([0, 0.1, 1.1], [0, 0, 0]), name="ball"),
    Box(size=(0.33, 0.33, 0.33), pose=Pose.from_rpy([-0.5, -0.5, 0.75], [0, 0, 0]), name="crate"),
]


def test_broad_phase_verdicts_equal_the_pair_by_pair_reference(panda):
    world = CollisionWorld(panda, PANDA_SCENE)
    assert world.broadphase and len(world.fixed_pairs) == 3  # panda_link0 × 3 obstacles
    Q = panda.random_configurations(300, seed=3)
    _, hits = _per_pair(world, panda, Q, extra_pairs=True)
    expected = hits.any(axis=1)
    assert 0.1 < expected.mean() < 0.9
    np.testing.assert_array_equal([world.in_collision(q) for q in Q], expected)
    np.testing.assert_array_equal(world.in_collision_batch(Q), expected)


def test_fixed_geometry_touching_an_obstacle_is_reported_at_construction(panda):
    sunk = Box(size=(2, 2, 0.3), pose=Pose.from_rpy([0, 0, -0.14], [0, 0, 0]), name="ground")
    with pytest.raises(armplan.CollisionSetupError, match=r"\('panda_link0', 'ground'\)"):
        CollisionWorld(panda, [sunk])
    with pytest.warns(FixedCollisionWarning, match="panda_link0"):
        warned = CollisionWorld(panda, [sunk], on_fixed_collision="warn")
    assert warned.fixed_collisions == (("panda_link0", "ground"),)
    allowed = CollisionWorld(panda, [sunk], allowed=[("panda_link0", "ground")])
    assert allowed.fixed_pairs == () and allowed.fixed_collisions == ()
    q = panda.neutral()
    assert not warned.in_collision(q) and not allowed.in_collision(q)
    with pytest.raises(armplan.InvalidArgumentError, match="'error' or 'warn'"):
        CollisionWorld(panda, [sunk], on_fixed_collision="ignore")


def test_allowed_pair_changes_the_verdict_exactly_for_that_pair(panda):
    world = CollisionWorld(panda, PANDA_SCENE)
    allowed = CollisionWorld(panda, PANDA_SCENE, allowed=[("panda_hand", "ball")])
    Q = panda.random_configurations(400, seed=4)
    names, hits = _per_pair(world, panda, Q)
    named = np.array([a.startswith("panda_hand") and b == "obstacle:ball#0" for a, b in names])
    assert named.sum() == 1
    only_named = hits[:, named].any(axis=1) & ~hits[:, ~named].any(axis=1)
    assert only_named.any()  # some configurations collide only through that pair
    for q in Q[only_named]:
        assert world.in_collision(q) and not allowed.in_collision(q)
    np.testing.assert_array_equal(allowed.in_collision_batch(Q), hits[:, ~named].any(axis=1))


@pytest.mark.parametrize(
    ("pair", "words"),
    [
        (("panda_hand", "balll"), "nothing named 'balll'"),
        (("gripper", "ball"), "links: panda_link0"),
    ],
)
def test_unknown_allowed_names_list_the_valid_ones(panda, pair, words):
    with pytest.raises(armplan.InvalidArgumentError, match=words) as err:
        CollisionWorld(panda, PANDA_SCENE, allowed=[pair])
    assert "obstacles: ground, ball, crate" in str(err.value)


def test_point_obstacles_are_checked_without_the_broad_phase(arm):
    """coal leaves a zero-volume shape's AABB at the origin: the broad phase would miss it."""
    world = CollisionWorld(arm, [Point(position=[1.3, 0.4])], link_radius=0.05)
    assert not world.broadphase
    q = np.array([0.91883352, -1.3900418])  # link 2 within 1.3 cm of the point
    assert world.distance(q).distance < 0 and world.in_collision(q)
    assert CollisionWorld(arm, [Sphere(radius=1e-9)], link_radius=0.05).broadphase
    # the pitfall is still there: coal's broad phase misses this collision
    from armplan.collision.world import reliable_requests

    gdata = reliable_requests(world.geometry.createData())
    manager = pin.BroadPhaseManager_SSaPCollisionManager(arm.model, world.geometry, gdata)
    assert not pin.computeCollisions(arm.model, arm.model.createData(), manager, q, True)


def test_irb120_forked_wrist(irb120):
    """The fork lets joint 5 swing through its whole range at q = 0 (the flange passes
    between the prongs, ~9 mm from them), and only a few random configurations self-collide
    (the wrist folded onto the base): IRB120.md."""
    world = CollisionWorld(irb120)
    sweep = np.zeros((241, 6))
    sweep[:, 4] = np.linspace(irb120.lower[4], irb120.upper[4], 241)
    assert not world.in_collision_batch(sweep).any()
    clearance = min(world.distance(q).distance for q in sweep[::10])
    assert 0.005 < clearance < 0.015
    rate = world.in_collision_batch(irb120.random_configurations(2000, seed=0)).mean()
    assert 0.03 < rate < 0.12


@pytest.mark.parametrize("scene_name", ["panda_pyroboplan", "irb120_boxes", "map_walls"])
def test_margin_collides_exactly_within_the_distance(scene_name):
    """A configuration collides with ``margin`` m iff its closest checked pair is nearer than
    that (coal's signed distances), one by one and batched, broad phase or not."""
    from armplan.collision import load_scene

    scene = load_scene(Path(__file__).parents[1] / "examples/scenes" / f"{scene_name}.yaml")
    wide = scene.world.expanded(0.01)
    assert wide.margin == 0.01 and wide.fixed_pairs == scene.world.fixed_pairs
    Q = scene.robot.random_configurations(300, seed=8)
    limits = np.array(wide.pair_margins)  # 0.01 robot–obstacle, 0.02 self pairs
    assert set(limits) <= {0.01, 0.02}
    near = np.array([(scene.world.pair_distances(q) < limits).any() for q in Q])
    assert (near & ~scene.world.in_collision_batch(Q)).any()  # the margin changes verdicts
    np.testing.assert_array_equal([wide.in_collision(q) for q in Q], near)
    np.testing.assert_array_equal(wide.in_collision_batch(Q), near)
    with pytest.raises(armplan.InvalidArgumentError, match="margin must be >= 0"):
        CollisionWorld(scene.robot, margin=-0.1)


@pytest.mark.parametrize("third_y", [1e-13, 1e-11, 1e-9, 1e-8])
def test_thin_shapes_are_refused_before_coal_sees_them(third_y):
    """coal 3.0.3's convex hull crashed the process (exit 139) on these: now one error naming
    the shape, before coal is called."""
    from armplan.collision import ConvexMesh, Polygon

    with pytest.raises(armplan.InvalidArgumentError, match="polygon vertices: the shape is flat"):
        Polygon(vertices=[[1.0, 0.0], [1.5, 0.0], [1.5, third_y]])
    with pytest.raises(armplan.InvalidArgumentError, match="convex mesh vertices: the shape is"):
        ConvexMesh(vertices=[[0, 0, 0], [1, 0, 0], [0, 1, 0], [0.3, 0.3, third_y * 0.1]])
    with pytest.raises(armplan.InvalidArgumentError, match=r"within ±1e\+06 m"):
        Polygon(vertices=[[1e200, 0.0], [0.0, 1e200], [0.0, 0.0]])


def test_near_degenerate_shapes_never_crash_the_process():
    """A fuzz of thin, tiny, huge and nearly flat polygons and meshes, in a process of its own
    (a crash there is a failed test, not a dead suite): each is refused with an armplan error
    or becomes part of a world whose checks run."""
    code = (
        "import numpy as np, armplan\n"
        "from armplan.collision import CollisionWorld, ConvexMesh, Polygon\n"
        "rng = np.random.default_rng(3)\n"
        "arm = armplan.load_robot('planar2r')\n"
        "made = refused = 0\n"
        "for k in range(300):\n"
        "    scale = 10.0 ** rng.uniform(-9, 7)\n"
        "    thin = 10.0 ** rng.uniform(-14, 0)\n"
        "    tri = np.array([[0, 0], [1, 0], [rng.uniform(0, 1), thin]]) * scale + 1.0\n"
        "    mesh = np.vstack([np.eye(3), [[0, 0, 0]], [[0.3, 0.3, thin]]]) * scale\n"
        "    for make in (lambda: Polygon(vertices=tri), lambda: ConvexMesh(vertices=mesh)):\n"
        "        try:\n"
        "            world = CollisionWorld(arm, [make()], link_radius=0.0)\n"
        "            world.in_collision(np.zeros(2))\n"
        "            made += 1\n"
        "        except armplan.ArmplanError:\n"
        "            refused += 1\n"
        "print(made, refused)\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, (done.returncode, done.stderr[-2000:])
    made, refused = map(int, done.stdout.split())
    assert made > 50 and refused > 50
