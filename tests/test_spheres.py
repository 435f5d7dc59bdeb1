"""Sphere covers: every point of every shipped robot's solids lies in a ball, every witness
inside what coal collides with; judged by coal's own distances, not by the cover's code."""

from __future__ import annotations

import coal
import numpy as np
import pytest

from armplan.collision import CollisionWorld
from armplan.collision import spheres as sph
from armplan.robot.loaders import available_robots, load_robot

ROBOTS = sorted(available_robots())


def _signed(shape: coal.CollisionGeometry, points: np.ndarray) -> np.ndarray:
    """coal's distance from each point (a sphere of radius 0) to ``shape`` in its frame."""
    point = coal.Sphere(0.0)
    request, result = coal.DistanceRequest(), coal.DistanceResult()
    request.enable_signed_distance = True
    identity = coal.Transform3s()
    out = []
    for p in points:
        result.clear()
        out.append(
            coal.distance(shape, identity, point, coal.Transform3s(np.eye(3), p), request, result)
        )
    return np.array(out)


def _surface_points(shape: coal.CollisionGeometry, n: int, rng) -> np.ndarray:
    """Points on a mesh's triangles (uniform barycentric), for the meshes' covers."""
    vertices = np.asarray(shape.vertices())
    triangles = np.array(
        [[t[0], t[1], t[2]] for t in (shape.tri_indices(i) for i in range(shape.num_tris))]
    )
    pick = triangles[rng.integers(len(triangles), size=n)]
    u, v = rng.random(n), rng.random(n)
    flip = u + v > 1
    u[flip], v[flip] = 1 - u[flip], 1 - v[flip]
    a, b, c = vertices[pick[:, 0]], vertices[pick[:, 1]], vertices[pick[:, 2]]
    return a + u[:, None] * (b - a) + v[:, None] * (c - a)


def _covered(balls: sph.SphereSet, points: np.ndarray) -> np.ndarray:
    d = np.linalg.norm(points[:, None, :] - balls.centres[None], axis=2)
    return np.any(d <= balls.radii[None], axis=1)


def _shapes(name: str):
    robot = load_robot(name)
    worlds = [CollisionWorld(robot)]
    if robot.dof <= 3:
        worlds.append(CollisionWorld(robot, link_radius=0.05))
    for world in worlds:
        for obj in world.geometry.geometryObjects:
            yield obj.name, obj.geometry


@pytest.mark.parametrize("name", ROBOTS)
def test_every_solid_of_every_robot_lies_in_its_balls(name):
    rng = np.random.default_rng(0)
    shapes = list(_shapes(name))
    assert shapes
    for label, shape in shapes:
        balls = sph.cover(shape)
        shape.computeLocalAABB()
        lo, hi = np.asarray(shape.aabb_local.min_), np.asarray(shape.aabb_local.max_)
        grid = rng.uniform(lo - 1e-3, hi + 1e-3, size=(1500, 3))
        if isinstance(shape, coal.BVHModelBase):
            inside = _surface_points(shape, 1500, rng)  # coal collides with its triangles
        else:
            inside = grid[_signed(shape, grid) <= 0]
            assert len(inside) > 50, label  # the samples reach into the solid
        assert _covered(balls, inside).all(), label
        # the vertices and faces too: the extreme points of a solid
        if isinstance(shape, coal.BVHModelBase):
            assert _covered(balls, np.asarray(shape.vertices())).all(), label


@pytest.mark.parametrize("name", ["irb120", "panda", "ur5", "planar2r"])
def test_witnesses_lie_in_what_coal_collides_with(name):
    rng = np.random.default_rng(1)
    for label, shape in _shapes(name):
        balls = sph.cover(shape)
        centres, radii = balls.inner_centres, balls.inner_radii
        assert len(radii), label
        # a witness ball's centre and points on its sphere are inside (or on) the shape
        direction = rng.normal(size=(len(radii), 3))
        direction /= np.linalg.norm(direction, axis=1, keepdims=True)
        rim = centres + 0.999 * radii[:, None] * direction
        if isinstance(shape, coal.BVHModelBase):
            assert np.all(radii == 0), label  # points of the mesh itself
            assert np.abs(_signed(shape, centres)).max() < 1e-9, label
        else:
            assert (_signed(shape, np.vstack([centres, rim])) <= 1e-9).all(), label


def test_a_capsule_and_a_sphere_are_covered_exactly_where_they_can_be():
    sphere = sph.cover(coal.Sphere(0.2))
    assert len(sphere) == 1 and sphere.radii[0] == pytest.approx(0.2)
    capsule = sph.cover(coal.Capsule(0.05, 0.4), cell=0.1)
    assert len(capsule) == 5  # 0.4 m in 0.1 m pieces: five balls on the axis
    assert capsule.radii[0] == pytest.approx(np.hypot(0.05, 0.05))
    swept = coal.Box(0.1, 0.1, 0.1)
    swept.setSweptSphereRadius(0.02)
    grown = sph.cover(swept)
    plain = sph.cover(coal.Box(0.1, 0.1, 0.1))
    np.testing.assert_allclose(grown.radii, plain.radii + 0.02, rtol=1e-8)


@pytest.mark.parametrize("size", [(2.0, 2.0, 0.3), (1.0, 1.0, 0.01), (0.01, 3.0, 0.02)])
def test_a_large_flat_box_is_covered_within_the_ball_budget(size):
    """A plate or a floor as a link: the cover coarsens its finest axis that can be coarsened
    (an axis already one piece thick was picked for ever before: the loop never ended) and
    contains every corner, edge and face point within MAX_BALLS balls."""
    box = coal.Box(*size)
    balls = sph.cover(box)
    assert len(balls) <= sph.MAX_BALLS
    half = np.asarray(size) / 2
    rng = np.random.default_rng(5)
    points = rng.uniform(-half, half, size=(4000, 3))
    corners = np.array(np.meshgrid(*[[-h, h] for h in half], indexing="ij")).reshape(3, -1).T
    assert _covered(balls, np.vstack([points, corners])).all()


def test_covers_are_cached_on_disk(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    sph._MEMORY.clear()
    shape = coal.Cylinder(0.05, 0.3)
    first = sph.cover(shape)
    files = list((tmp_path / "armplan" / "spheres").glob("*.npz"))
    assert len(files) == 1
    sph._MEMORY.clear()  # a new process: from the disk
    again = sph.cover(coal.Cylinder(0.05, 0.3))
    np.testing.assert_array_equal(first.centres, again.centres)
    files[0].write_bytes(b"not an npz")  # a broken file is computed again, not trusted
    sph._MEMORY.clear()
    np.testing.assert_array_equal(sph.cover(coal.Cylinder(0.05, 0.3)).radii, first.radii)
    assert not list(tmp_path.rglob("*.tmp"))  # nothing half-written left


def test_the_volume_overhead_is_reported_and_bounded():
    robot = load_robot("irb120")
    ratios = [
        sph.cover_volume_ratio(o.geometry, sph.cover(o.geometry))
        for o in robot.collision_model.geometryObjects
    ]
    assert all(1.0 <= r < 5.0 for r in ratios)


def test_an_unknown_shape_is_refused():
    with pytest.raises(TypeError, match="no sphere cover for coal shape"):
        sph.cover(coal.Halfspace(np.array([0.0, 0.0, 1.0]), 0.0))
