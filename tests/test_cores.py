"""Cores of meshes against a winding-number oracle, and the kernel's mesh proof against coal:
a core holds only points inside the mesh's surface, an obstacle inside a mesh (which coal's
triangles never meet) is not called a collision, and one that crosses the surface is."""

from __future__ import annotations

from pathlib import Path

import coal
import numpy as np
import pinocchio as pin
import pytest

from armplan.collision import CollisionWorld, load_scene
from armplan.collision import clearance_kernel as kernel
from armplan.collision.cores import core_balls, is_closed_sphere, mesh_triangles
from armplan.collision.obstacles import Sphere
from armplan.collision.spheres import cover
from armplan.pose import Pose

SCENES = Path(__file__).resolve().parents[1] / "examples" / "scenes"


def _oriented(tris: np.ndarray) -> np.ndarray:
    """The triangles wound consistently (each shared edge walked both ways), by a walk over
    their neighbours from the first."""
    tris = tris.copy()
    edges: dict[tuple[int, int], list[int]] = {}
    for t, (a, b, c) in enumerate(tris):
        for u, v in ((a, b), (b, c), (c, a)):
            edges.setdefault((min(u, v), max(u, v)), []).append(t)
    done = np.zeros(len(tris), dtype=bool)
    done[0] = True
    stack = [0]
    while stack:
        t = stack.pop()
        a, b, c = tris[t]
        for u, v in ((a, b), (b, c), (c, a)):
            for n in edges[(min(u, v), max(u, v))]:
                if done[n]:
                    continue
                x, y, z = tris[n]
                if (u, v) in ((x, y), (y, z), (z, x)):  # walked the same way: flip it
                    tris[n] = [x, z, y]
                done[n] = True
                stack.append(n)
    return tris


def _winding(vertices: np.ndarray, tris: np.ndarray, points: np.ndarray) -> np.ndarray:
    """The winding number of the oriented surface around each point (Van Oosterom and
    Strackee's solid angles): ±1 inside, 0 outside."""
    a = vertices[tris[:, 0]][None] - points[:, None]
    b = vertices[tris[:, 1]][None] - points[:, None]
    c = vertices[tris[:, 2]][None] - points[:, None]
    la, lb, lc = (np.linalg.norm(x, axis=2) for x in (a, b, c))
    triple = np.einsum("ntk,ntk->nt", a, np.cross(b, c))
    dots = (
        la * lb * lc
        + np.einsum("ntk,ntk->nt", a, b) * lc
        + np.einsum("ntk,ntk->nt", a, c) * lb
        + np.einsum("ntk,ntk->nt", b, c) * la
    )
    return np.sum(2.0 * np.arctan2(triple, dots), axis=1) / (4.0 * np.pi)


def _meshes(world: CollisionWorld) -> list:
    return [o for o in world.geometry.geometryObjects if isinstance(o.geometry, coal.BVHModelBase)]


def test_every_core_of_the_pandas_meshes_is_inside_its_surface():
    """Points sampled in and on every core ball of every Panda mesh wind once around the
    surface (inside it), and the cores are where the proofs need them: every mesh has some."""
    world = load_scene(SCENES / "panda_pyroboplan.yaml").world
    rng = np.random.default_rng(3)
    for obj in _meshes(world):
        vertices, tris = mesh_triangles(obj.geometry)
        assert is_closed_sphere(vertices, tris), obj.name
        balls = cover(obj.geometry)
        assert len(balls.core_radii) > 0, obj.name
        tris = _oriented(tris)
        for centre, radius in zip(balls.core_centres, balls.core_radii, strict=True):
            directions = rng.normal(size=(64, 3))
            directions /= np.linalg.norm(directions, axis=1)[:, None]
            scale = np.concatenate([np.ones(32), rng.uniform(0, 1, 32)])[:, None]
            points = centre + radius * scale * directions
            np.testing.assert_allclose(np.abs(_winding(vertices, tris, points)), 1.0, atol=1e-6)


def test_an_open_mesh_has_no_cores():
    """A Panda link's mesh with one triangle removed encloses nothing: no cores."""
    world = load_scene(SCENES / "panda_pyroboplan.yaml").world
    mesh = _meshes(world)[3].geometry
    vertices, tris = mesh_triangles(mesh)
    open_mesh = coal.BVHModelOBBRSS()
    open_mesh.beginModel(len(tris) - 1, len(vertices))
    open_mesh.addVertices(vertices)
    open_mesh.addTriangles(tris[1:])
    open_mesh.endModel()
    assert not is_closed_sphere(*mesh_triangles(open_mesh))
    centres, radii = core_balls(open_mesh, cover(mesh).centres)
    assert len(centres) == 0 and len(radii) == 0


def _link3_world(radius: float) -> tuple[CollisionWorld, np.ndarray]:
    """The Panda at q = 0 with one sphere at the centre of link 3's largest core."""
    robot = load_scene(SCENES / "panda_pyroboplan.yaml").robot
    q = np.clip(np.zeros(robot.dof), robot.lower, robot.upper)
    probe = CollisionWorld(robot)
    obj = next(o for o in _meshes(probe) if o.name.startswith("panda_link3"))
    balls = cover(obj.geometry)
    k = int(np.argmax(balls.core_radii))
    data, gdata = robot.model.createData(), probe.geometry.createData()
    pin.forwardKinematics(robot.model, data, robot.to_pinocchio(q))
    pin.updateGeometryPlacements(robot.model, data, probe.geometry, gdata)
    gid = probe.geometry.getGeometryId(obj.name)
    centre = gdata.oMg[gid].act(balls.core_centres[k])
    sphere = Sphere(radius=radius, pose=Pose.from_rotation(centre, np.eye(3)), name="inside")
    return CollisionWorld(robot, [sphere]), q


def test_an_obstacle_inside_a_mesh_is_not_a_collision_and_one_across_its_surface_is():
    """coal collides with a mesh's triangles: a 5 mm sphere inside link 3 (in its core)
    touches none, and coal says free; the kernel's proof needs the sphere to reach outside
    the link's hull as well, so it does not call it a collision. A 20 cm sphere at the same
    place crosses the surface, and the kernel proves the collision coal reports (by a core or
    by the link's vertices inside it)."""
    small, q = _link3_world(0.005)
    assert not small.exact_in_collision(q)
    assert small.clearance.verdicts(q[None])[0] != kernel.COLLIDING
    assert not small.in_collision(q)
    large, q = _link3_world(0.2)
    assert large.exact_in_collision(q)
    assert large.clearance.verdicts(q[None])[0] == kernel.COLLIDING


@pytest.mark.parametrize("seed", [0, 1])
def test_mesh_proofs_agree_with_coal_on_self_collisions(seed):
    """Random Panda configurations where only self pairs (mesh against mesh) are checked: every
    configuration the kernel calls colliding, coal does too, and the kernel proves a good part
    of the collisions. Only cores can: a mesh's witnesses are points on its triangles, and two
    points prove nothing (94 of 190 are proven for seed 0, none without cores)."""
    robot = load_scene(SCENES / "panda_pyroboplan.yaml").robot
    world = CollisionWorld(robot)
    Q = robot.random_configurations(5000, np.random.default_rng(seed))
    verdicts = world.clearance.verdicts(Q, 2)
    exact = world.exact_in_collision_batch(Q)
    assert not (~exact & (verdicts == kernel.COLLIDING)).any()
    assert not (exact & (verdicts == kernel.FREE)).any()
    assert (exact & (verdicts == kernel.COLLIDING)).sum() > 0.3 * exact.sum()


def _closed_mesh(vertices: np.ndarray, tris: np.ndarray) -> coal.BVHModelOBBRSS:
    mesh = coal.BVHModelOBBRSS()
    mesh.beginModel(len(tris), len(vertices))
    mesh.addVertices(np.asarray(vertices, dtype=float))
    mesh.addTriangles(np.asarray(tris, dtype=np.int64))
    mesh.endModel()
    return mesh


def _torus(n: int = 8, big: float = 0.1, small: float = 0.03) -> tuple[np.ndarray, np.ndarray]:
    """A closed torus of n × n quads (each two triangles): V − E + F = 0."""
    u, v = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    a, b = 2 * np.pi * u / n, 2 * np.pi * v / n
    vertices = np.stack(
        [
            (big + small * np.cos(b)) * np.cos(a),
            (big + small * np.cos(b)) * np.sin(a),
            small * np.sin(b),
        ],
        axis=-1,
    ).reshape(-1, 3)
    index = lambda i, j: (i % n) * n + (j % n)  # noqa: E731
    tris = []
    for i in range(n):
        for j in range(n):
            tris += [[index(i, j), index(i + 1, j), index(i + 1, j + 1)],
                     [index(i, j), index(i + 1, j + 1), index(i, j + 1)]]  # fmt: skip
    return vertices, np.array(tris)


def test_only_one_closed_surface_of_a_spheres_topology_gets_cores():
    """A tetrahedron is one; a torus is not (V − E + F = 0); a tetrahedron beside a torus
    passes the edge and Euler checks (2 + 0) and only its two pieces refuse it; a vertex on no
    triangle (a hull vertex off the surface) refuses it too."""
    tet_v = np.array([[0.0, 0.0, 0.0], [0.1, 0.0, 0.0], [0.0, 0.1, 0.0], [0.0, 0.0, 0.1]])
    tet_t = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    assert is_closed_sphere(tet_v, tet_t)
    torus_v, torus_t = _torus()
    assert not is_closed_sphere(torus_v, torus_t)
    both_v = np.vstack([tet_v + np.array([1.0, 0.0, 0.0]), torus_v])
    both_t = np.vstack([tet_t, torus_t + len(tet_v)])
    assert not is_closed_sphere(both_v, both_t)
    assert not is_closed_sphere(np.vstack([tet_v, [[1.0, 1.0, 1.0]]]), tet_t)
    centres, _ = core_balls(_closed_mesh(both_v, both_t), np.array([[1.02, 0.02, 0.02]]))
    assert len(centres) == 0
