"""The sphere kernel against coal: its verdicts are coal's on every shipped scene, its bound
is below coal's distance, and motions it certifies are free by coal every millimetre."""

from __future__ import annotations

from pathlib import Path

import numba
import numpy as np
import pytest

from armplan.collision import CollisionWorld, load_scene
from armplan.collision import clearance_kernel as kernel
from armplan.collision import gjk_kernel as gjk
from armplan.collision.obstacles import Box, Sphere
from armplan.planning import JointSpace, MotionChecker
from armplan.planning.checks import CheckCounts
from armplan.pose import Pose
from oracles import collides_densely

SCENES = Path(__file__).resolve().parents[1] / "examples" / "scenes"
SCENE_FILES = sorted(p.name for p in SCENES.glob("*.yaml"))
N = 100_000  # random configurations per scene, as the issue asks


@pytest.mark.parametrize("name", SCENE_FILES)
def test_verdicts_are_coals_on_every_shipped_scene(name):
    """FREE only where coal says free, COLLIDING only where it says collision, and the world's
    combined answer equal to coal's on every one of N configurations."""
    world = load_scene(SCENES / name).world
    Q = world.robot.random_configurations(N, np.random.default_rng(7))
    exact = world.exact_in_collision_batch(Q)
    verdicts = world.clearance.verdicts(Q, 2)
    assert not (exact & (verdicts == kernel.FREE)).any()
    assert not (~exact & (verdicts == kernel.COLLIDING)).any()
    np.testing.assert_array_equal(world.in_collision_batch(Q), exact)
    if len(world.geometry.collisionPairs):
        # the kernel decides most: coal is asked for the rest only
        assert np.mean(verdicts != kernel.UNDECIDED) > 0.5, name
    if name.startswith("irb120"):  # boxes and cylinders: the kernel proves their collisions
        assert not (verdicts == kernel.UNDECIDED).any(), name
    if name.startswith("panda"):  # meshes: proven by their cores (0.9 % left, 2.9 % without)
        assert np.mean(verdicts == kernel.UNDECIDED) < 0.015, name


def _grows(n):
    return np.empty(n)


# the kernels that allocate (their scratch, their results) and so keep numba's runtime
ALLOCATING = {
    "armplan.collision.clearance_kernel": {
        "_scratch", "_verdict_rows", "verdicts_serial", "verdicts", "_bound_rows",
        "bounds_serial", "bounds", "march", "motion_start",
    },
    "armplan.collision.gjk_kernel": set(),
    "armplan.planners.rrtc_kernel": {"seed", "rrtc", "_certify"},
}  # fmt: skip


def test_a_leaf_cannot_allocate_and_every_kernel_that_need_not_is_one():
    """Helpers compiled without numba's runtime (armplan._leaf) count no references: numba
    refuses to compile one that allocates, so a helper cannot turn back into one that pays
    them without failing; every kernel of the planning modules but those that allocate is
    one."""
    import importlib

    from numba.core.registry import CPUDispatcher

    from armplan._leaf import leaf

    with pytest.raises(numba.core.errors.TypingError):
        leaf(cache=False)(_grows)(3)
    for name, allocating in ALLOCATING.items():
        module = importlib.import_module(name)
        kernels = {
            k: f for k, f in vars(module).items()
            if isinstance(f, CPUDispatcher) and f.py_func.__module__ == name
        }  # fmt: skip
        assert allocating <= set(kernels), name
        leaves = [k for k, f in kernels.items() if f.targetoptions.get("_nrt") is False]
        assert sorted(leaves) == sorted(set(kernels) - allocating), name


@pytest.mark.parametrize(
    "name", ["panda_pyroboplan.yaml", "irb120_pick.yaml", "five_obstacles.yaml"]
)
def test_the_bound_is_below_coals_distance(name):
    world = load_scene(SCENES / name).world
    Q = world.robot.random_configurations(300, np.random.default_rng(3))
    low = world.clearance_bound(Q)
    for q, b in zip(Q, low, strict=True):
        if b > 0:
            assert b <= world.distance(q).distance + 1e-9
    assert (low > 0).mean() > 0.2  # not vacuous


def test_a_margin_is_kept_by_the_verdicts():
    """With a margin, a configuration that clears an obstacle by less than it collides, by
    the kernel as by coal."""
    from armplan.robot.loaders import load_robot

    robot = load_robot("irb120")
    box = Box(pose=Pose.from_rotation([0.45, 0.0, 0.3], np.eye(3)), size=(0.1, 0.6, 0.6))
    world = CollisionWorld(
        robot, [box, Sphere(pose=Pose.from_rotation([0.0, 0.4, 0.5], np.eye(3)), radius=0.1)]
    )
    wide = world.expanded(0.03)
    Q = robot.random_configurations(20_000, np.random.default_rng(5))
    exact = wide.exact_in_collision_batch(Q)
    np.testing.assert_array_equal(wide.in_collision_batch(Q), exact)
    assert exact.sum() > world.exact_in_collision_batch(Q).sum()  # the margin mattered


@pytest.mark.parametrize("name", ["panda_pyroboplan.yaml", "irb120_pick.yaml", "irb120_shelf.yaml"])
def test_certified_motions_are_free_by_coal_every_millimetre(name):
    """Random short and long motions between free states: every one the checker certifies
    is free when coal checks it every millimetre of robot motion; at least half the blocked
    ones are truly blocked (the checker is not vacuous). The rest are free motions refused
    where the covers overlap although the solids are millimetres apart and the coal calls a
    motion may make ran out (MAX_EXACT): conservative, never unsafe."""
    scene = load_scene(SCENES / name)
    world = scene.world
    checker = MotionChecker(world, JointSpace(scene.robot))
    rng = np.random.default_rng(11)
    Q = scene.robot.random_configurations(400, rng)
    free = Q[~world.exact_in_collision_batch(Q)]
    certified = blocked = truly_blocked = 0
    for k in range(0, 60, 2):
        a = free[k]
        for b in (free[k + 1], scene.robot.clamp(a + rng.normal(0, 0.1, scene.robot.dof))):
            if world.exact_in_collision(b):
                continue
            path = np.array([a, b])
            if checker.motion_free(a, b):
                certified += 1
                assert not collides_densely(world, path).any(), (name, k)
            else:
                blocked += 1
                truly_blocked += bool(collides_densely(world, path).any())
    assert certified >= 10 and blocked >= 5
    assert truly_blocked >= 0.5 * blocked


def test_a_start_a_tenth_of_a_millimetre_from_contact_can_be_left():
    """A motion leaving contact is certified from the first step: a fixed spacing with a
    margin could not leave a state nearer than the margin."""
    from armplan.robot.loaders import load_robot

    robot = load_robot("irb120")
    q = np.zeros(6)
    world0 = CollisionWorld(robot)
    tool = robot.fk(q).position
    size = (0.1, 0.1, 0.1)

    def box_at(x: float) -> Box:
        return Box(pose=Pose.from_rotation(tool + np.array([x, 0.0, 0.0]), np.eye(3)), size=size)

    # a box slid along x until the arm's nearest point is 0.1 mm from it (bisection)
    near, far = 0.0, 0.3
    for _ in range(60):
        mid = 0.5 * (near + far)
        if CollisionWorld(robot, [box_at(mid)]).distance(q).distance < 1e-4:
            near = mid
        else:
            far = mid
    world = CollisionWorld(robot, [box_at(far)])
    assert world.distance(q).distance == pytest.approx(1e-4, abs=1e-7)
    assert not world0.in_collision(q)
    checker = MotionChecker(world, JointSpace(robot))
    away = q.copy()
    away[1] = -0.3  # the arm tilts back, away from the box
    counts = CheckCounts()
    assert checker.certify(q, away - q, counts)
    assert not collides_densely(world, np.array([q, away]), step_m=1e-5).any()
    toward = q.copy()
    toward[1] = 0.3
    assert not checker.motion_free(q, toward)


def test_a_motion_blocked_at_its_end_evaluates_one_probe():
    """The probes go in order, the motion's end first, and stop at the first collision: a
    motion into a box that swallows the tool at its end costs its quick steps and one probe."""
    from armplan.planning.checks import QUICK_STEPS
    from armplan.robot.loaders import load_robot

    robot = load_robot("irb120")
    a, b = np.zeros(6), np.array([1.2, 0.0, 0.0, 0.0, 0.0, 0.0])
    box = Box(pose=Pose.from_rotation(robot.fk(b).position, np.eye(3)), size=(0.3, 0.3, 0.3))
    world = CollisionWorld(robot, [box])
    assert not world.exact_in_collision(a) and world.exact_in_collision(b)
    counts = CheckCounts()
    assert not MotionChecker(world, JointSpace(robot)).certify(a, b - a, counts)
    assert counts.configurations == QUICK_STEPS + 1 and counts.exact == 0


@numba.njit
def _convex_bounds(q, tree, geom, pairs, convex):
    """Every pair's convex bound at ``q`` (the kernel's internals, as the march asks them)."""
    parent, jR, jt, kind, axis, column, mult, offset = tree
    first, second, self_pair, margin = pairs
    oR, op = np.empty((len(parent), 3, 3)), np.empty((len(parent), 3))
    kernel._forward(q, parent, jR, jt, kind, axis, column, mult, offset, oR, op)
    out, X = np.empty(len(first)), np.empty((gjk.GJK_ROWS, 3))
    for p in range(len(first)):
        out[p] = gjk._pair_convex(
            p, first, second, self_pair, margin, geom[0], convex, oR, op, X, gjk.GJK_GAP, np.inf
        )
    return out


@pytest.mark.parametrize(
    "name", ["panda_pyroboplan.yaml", "irb120_opening.yaml", "five_obstacles.yaml", "map_gap.yaml"]
)
def test_the_convex_bound_is_coals_hull_distance_from_below(name):
    """The kernel's convex bound of every pair (GJK's separating-axis bound between convex
    supersets) never exceeds coal's distance with meshes as their hulls, and equals it where
    the pair is apart (coal's GJK decides to ~1e-9 m)."""
    world = load_scene(SCENES / name).world
    c = world.clearance
    margins = np.asarray(world.pair_margins)
    pairs = range(len(margins))
    apart = 0
    for q in world.robot.random_configurations(200, np.random.default_rng(11)):
        mine = _convex_bounds(q, c.tree, c.geom, c.pairs, c.convex)
        coal_hulls = world.pair_distance_bounds(q, pairs) - margins
        assert (mine > -1e299).all()  # every shipped shape has a convex superset
        assert (mine <= coal_hulls + 1e-9).all()
        far = coal_hulls > 1e-3
        apart += int(far.sum())
        np.testing.assert_allclose(mine[far], coal_hulls[far], rtol=2e-2, atol=1e-9)
    assert apart > 100


def _frame(z):
    """A rotation whose third column is the unit vector ``z``."""
    z = np.asarray(z, dtype=float) / np.linalg.norm(z)
    helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


@pytest.mark.parametrize(
    "axis", [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.3, -0.5, 0.8]], ids=["z", "x", "oblique"]
)
def test_gjk_proves_the_overlap_of_parallel_cylinders(axis):
    """Two parallel cylinders 3 cm apart across their axis: started from one origin towards
    the other, GJK's support points stay in the plane of that direction and the axis, which
    holds the origin, and it reaches the origin on a triangle; its second run, from a fixed
    axis, finds the tetrahedron that proves the overlap (no deeper than the true 2 cm along
    the axis). Apart along the axis, the bound is the closed-form gap."""
    R = _frame(axis)
    axis, across = R[:, 2], R[:, 0]
    dims = np.array([0.05, 0.1, 0.0])  # radius, half length
    pts = np.zeros((0, 3))
    for offset, overlap in ((0.18, True), (0.23, False)):
        X = np.zeros((gjk.GJK_ROWS, 3))
        X[0:3] = R  # A's rotation (its rows), then its origin; B's the same
        X[3] = [0.1, -0.2, 0.3]
        X[4:7] = R
        X[7] = X[3] + offset * axis + 0.03 * across
        low = gjk.convex_bound(
            gjk.CX_CYLINDER, dims, gjk.CX_CYLINDER, dims, pts, 0, 0, 0, 0, X, gjk.GJK_GAP, np.inf
        )
        depth, upper = X[gjk._P, 0], X[gjk._P, 1]
        if overlap:
            assert low <= 0.0
            assert 1e-4 < depth <= 0.02 + 1e-12, depth
            assert upper == 0.0
        else:
            assert depth == -1.0
            np.testing.assert_allclose([low, upper], 0.03, rtol=1e-6)
