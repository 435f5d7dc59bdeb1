"""The planning layer: joint spaces, the sweep bound, motions that cannot tunnel, OMPL queries
re-checked by the closed-form planar test, and every bad query's error."""

from __future__ import annotations

import itertools
import math
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import armplan
from armplan.collision import CollisionWorld, Polygon, load_scene
from armplan.cspace.planar_check import PlanarScene
from armplan.planning import JointSpace, MotionChecker, plan, revalidate, sweep_radii
from budgets import NO_CLOCK
from oracles import collides_densely

SCENES = Path(__file__).parents[1] / "examples" / "scenes"
BOARD = np.array([[0.9, -0.01], [1.7, -0.01], [1.7, 0.01], [0.9, 0.01]])  # 2 cm thick


def test_joint_space_circles_and_round_trip(planar2r, irb120):
    torus, box = JointSpace(planar2r), JointSpace(irb120)
    assert torus.compound and torus.circle.all()
    assert not box.compound and not box.circle.any()
    for space, robot in ((torus, planar2r), (box, irb120)):
        for q in robot.random_configurations(5, seed=1):
            np.testing.assert_allclose(space.to_array(space.new_state(q)), q, atol=1e-15)
    # the short way round through ±π
    d = torus.difference(np.array([3.0, 0.0]), np.array([-3.0, 0.0]))
    assert d[0] == pytest.approx(2 * math.pi - 6.0)
    path = torus.interpolate(np.array([3.0, 0.0]), np.array([-3.0, 0.0]), 4)
    assert np.all(np.abs(path[:, 0]) >= 3.0 - 1e-12)  # never through 0


def _geometry_points(robot, q):
    """Points of every collision geometry (a mesh's vertices, a primitive's bounding-box
    corners), in the base frame at ``q``, by Pinocchio's own forward kinematics (independent
    of the sweep bound)."""
    import pinocchio as pin

    data = robot.model.createData()
    pin.forwardKinematics(robot.model, data, robot.to_pinocchio(q))
    corners = []
    for obj in robot.collision_model.geometryObjects:
        shape = obj.geometry
        if hasattr(shape, "num_vertices"):  # a mesh: its vertices (its box's corners lie out
            # of its bounding sphere); vertex(i), as coal 3.0.3's vertices() reads garbage
            box = np.array([np.asarray(shape.vertex(i)) for i in range(shape.num_vertices)])
        else:
            shape.computeLocalAABB()
            lo, hi = np.asarray(shape.aabb_local.min_), np.asarray(shape.aabb_local.max_)
            box = np.array(list(itertools.product(*zip(lo, hi, strict=True))))
        placed = data.oMi[obj.parentJoint] * obj.placement
        corners.append(box @ placed.rotation.T + placed.translation)
    return np.concatenate(corners)


@pytest.mark.parametrize("name", ["irb120", "panda", "planar3r"])
def test_sweep_bound_holds_for_every_geometry_corner(robots, name):
    """No corner of any collision shape moves further than Σ R_j |Δq_j| (Pinocchio FK; the
    Panda's meshes are off-centre, the bound must still hold)."""
    robot = robots[name]
    radii = sweep_radii(robot)
    space = JointSpace(robot)
    rng = np.random.default_rng(2)
    worst = 0.0
    for a in robot.random_configurations(60, seed=3):
        b = robot.clamp(a + rng.normal(0, 0.05, robot.dof))
        bound = float(np.abs(space.difference(a, b)) @ radii)
        moved = np.linalg.norm(_geometry_points(robot, a) - _geometry_points(robot, b), axis=1)
        worst = max(worst, float(moved.max()) / bound)
    assert 0.1 < worst <= 1.0  # a bound, and not a vacuous one


@pytest.mark.parametrize("name", ["irb120", "panda"])
def test_sweep_bound_holds_joint_by_joint(robots, name):
    """Each R_j alone (measured from the axis, not the origin) bounds what one joint's turn
    moves: no corner moves further than R_j |Δq_j|, and R_j is nearly reached somewhere."""
    robot = robots[name]
    radii = sweep_radii(robot)
    for j in range(robot.dof):
        worst = 0.0
        for a in robot.random_configurations(40, seed=10 + j):
            b = a.copy()
            b[j] = np.clip(a[j] + 0.05, robot.lower[j], robot.upper[j])
            if b[j] == a[j]:
                continue
            moved = np.linalg.norm(_geometry_points(robot, a) - _geometry_points(robot, b), axis=1)
            worst = max(worst, float(moved.max()) / (radii[j] * abs(b[j] - a[j])))
        assert 0.3 < worst <= 1.0, (name, j, worst)


def test_sweep_bound_counts_prismatic_travel():
    """The point robot's y joint rides on the x joint: each moves the point one for one."""
    np.testing.assert_array_equal(sweep_radii(armplan.Robot.point2d([[0, 10], [0, 5]])), [1, 1])


def test_a_thin_board_is_never_crossed(planar2r):
    world = CollisionWorld(planar2r, [Polygon(vertices=BOARD)], link_radius=0.0)
    checker = MotionChecker(world, JointSpace(planar2r))
    a, b = np.array([-0.3, 0.0]), np.array([0.3, 0.0])  # link 1 sweeps through the board
    assert not world.in_collision(a) and not world.in_collision(b)
    assert not checker.motion_free(a, b)
    assert not revalidate(checker, np.array([a, b])).valid
    # sampling a few states alone tunnels: the board lies between them
    assert not world.in_collision_batch(JointSpace(planar2r).interpolate(a, b, 3)).any()


def _planar_truth(scene_file: Path):
    scene = load_scene(scene_file)
    polygons = [np.asarray(o.vertices, dtype=float)[:, :2] for o in scene.obstacles]
    edges = [(p[i], p[(i + 1) % len(p)]) for p in polygons for i in range(len(p))]
    return scene, PlanarScene([], edges, polygons, 1.0, 0.8)


def test_paths_are_free_by_the_closed_form_check(tmp_path):
    scene_file = tmp_path / "board.yaml"
    scene_file.write_text(
        "robot: {name: planar2r}\nobstacles:\n"
        f"  - {{type: polygon, vertices: {BOARD.tolist()}}}\n"
        "  - {type: polygon, vertices: [[-1.6, 0.4], [-1.2, 0.4], [-1.2, 0.8], [-1.6, 0.8]]}\n"
    )
    scene, truth = _planar_truth(scene_file)
    start, goal = np.array([-0.3, 0.0]), np.array([0.3, 0.0])
    for planner in ("RRTConnect", "RRT", "PRM"):
        result = plan(scene.world, start, goal, planner=planner, **NO_CLOCK)
        assert result.solved, planner
        np.testing.assert_allclose(result.path[[0, -1]], [start, goal], atol=1e-12)
        space = JointSpace(scene.robot)
        dense = np.vstack(
            [space.interpolate(a, b, 400) for a, b in itertools.pairwise(result.path)]
        )
        assert not truth.check(dense).any(), planner
        assert result.length >= float(np.linalg.norm(space.difference(start, goal)))
        assert result.motions_checked > 0
        fresh = revalidate(MotionChecker(scene.world, space), result.path)  # no certificate
        assert fresh.valid and fresh.covered == 0 and fresh.configurations > len(result.path)
        assert result.revalidation_checks <= fresh.configurations  # certificates spare work


def test_irb120_query_is_solved_and_revalidated():
    scene = load_scene(SCENES / "irb120_boxes.yaml")
    free = [
        q for q in scene.robot.random_configurations(40, seed=1) if not scene.world.in_collision(q)
    ]
    result = plan(scene.world, free[0], free[1], simplify=True, **NO_CLOCK)
    assert result.solved and result.simplified
    assert not collides_densely(scene.world, result.path).any()  # coal, every millimetre


def test_bad_queries(planar2r, irb120):
    world = CollisionWorld(planar2r, [Polygon(vertices=BOARD)], link_radius=0.0)
    free = np.array([-0.3, 0.0])
    with pytest.raises(armplan.PlanningError, match="goal is in collision: link_1 against"):
        plan(world, free, np.array([0.0, 0.0]))
    with pytest.raises(armplan.JointLimitError, match=r"start\[1\]"):
        plan(CollisionWorld(irb120), np.r_[0, 3.0, 0, 0, 0, 0], np.zeros(6))
    with pytest.raises(armplan.ShapeError, match=r"shape \(2,\)"):
        plan(world, [0.1], free)
    with pytest.raises(armplan.UnknownPlannerError, match="RRTConnect, RRT, PRM"):
        plan(world, free, np.array([0.3, 0.0]), planner="RRTx")
    with pytest.raises(
        armplan.InvalidArgumentError, match="no parameter 'rnage'; parameters:.*range"
    ):
        plan(world, free, np.array([0.3, 0.0]), params={"rnage": 0.3})


def test_parameters_reach_the_planner(planar2r):
    from ompl import base as ob

    from armplan.planning import make_ompl_planner

    si = ob.SpaceInformation(JointSpace(planar2r).space)
    planner = make_ompl_planner("RRTConnect", si, {"range": "0.25"})
    assert planner.getRange() == 0.25


@pytest.mark.parametrize(
    ("params", "message"),
    [
        ({"range": "nan"}, "range='nan': expected a finite number >= 0"),
        ({"range": -1}, "range=-1: expected a finite number >= 0"),
        ({"goal_bias": 2}, "goal_bias=2: a probability must be in"),
        ({"max_nearest_neighbors": -3}, "expected a finite number >= 0"),
    ],
)
def test_parameters_out_of_their_range_are_refused(planar2r, params, message):
    """OMPL's setters took range=nan and range=-1 and planned with them."""
    from ompl import base as ob

    from armplan.planning import make_ompl_planner

    si = ob.SpaceInformation(JointSpace(planar2r).space)
    name = "PRM" if "max_nearest_neighbors" in params else "RRT"
    with pytest.raises(armplan.InvalidArgumentError, match=re.escape(message)):
        make_ompl_planner(name, si, params)


def test_no_nanobind_leak_messages_at_exit():
    code = (
        "import numpy as np, armplan\n"
        "from armplan.collision import CollisionWorld\n"
        "from armplan.planning import plan\n"
        "arm = armplan.Robot.planar()\n"
        "r = plan(CollisionWorld(arm, link_radius=0.0), np.zeros(2), np.ones(2), time_limit=1e4)\n"
        "print(r.status)\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600)
    assert done.returncode == 0 and done.stdout.strip() == "solved"
    assert "leak" not in done.stderr and "Info:" not in done.stderr, done.stderr


@pytest.fixture(scope="module")
def five():
    return load_scene(SCENES / "five_obstacles.yaml")


def test_conservative_grid_contains_every_colliding_cell(five):
    """Every cell holding a colliding configuration is blocked: the plain C-space at the
    centres, and random configurations anywhere in the cells, checked by the closed form."""
    from armplan.cspace.scene_cspace import build_cspace
    from armplan.planning import conservative_grid

    grid = conservative_grid(five.world, 2.0)
    assert grid.method == "analytic" and all(grid.wrap)
    assert not (build_cspace(five, "analytic", 2.0).occupied & ~grid.blocked).any()
    Q = five.robot.random_configurations(20_000, seed=5)
    hit = five.world.in_collision_batch(Q)
    cells = np.array([grid.cell_of(q) for q in Q[hit]])
    assert hit.any() and grid.blocked[tuple(cells.T)].all()
    assert grid.blocked.mean() < 0.3  # conservative, not everything


@pytest.mark.parametrize("method", ["astar", "ucs", "bfs", "greedy"])
def test_grid_planners_give_free_paths(five, method):
    _, truth = _planar_truth_of(five)
    start, goal = np.radians([10, -20]), np.radians([120, 30])
    result = plan(
        five.world, start, goal, planner=method, params={"resolution_deg": 2.0}, **NO_CLOCK
    )
    assert result.solved and result.explored > 0
    np.testing.assert_allclose(result.path[[0, -1]], [start, goal], atol=1e-12)
    space = JointSpace(five.robot)
    dense = np.vstack([space.interpolate(a, b, 200) for a, b in itertools.pairwise(result.path)])
    assert not truth.check(dense).any()


def test_astar_is_shortest_on_the_grid_and_expands_least(five):
    start, goal = np.radians([10, -20]), np.radians([120, 30])
    runs = {
        m: plan(five.world, start, goal, planner=m, params={"resolution_deg": 2.0}, **NO_CLOCK)
        for m in ("astar", "ucs")
    }
    # equal grid costs (test_grid_search); the spliced start and goal differ by under a cell
    cell = math.radians(2.0) * math.sqrt(2)
    assert runs["astar"].length == pytest.approx(runs["ucs"].length, abs=2 * cell)
    assert runs["astar"].explored <= runs["ucs"].explored


def test_grid_planner_reports_no_path_on_a_disconnected_space(planar2r):
    walls = [
        Polygon(vertices=[[0.5, -0.01], [3, -0.01], [3, 0.01], [0.5, 0.01]]),
        Polygon(vertices=[[-3, -0.01], [-0.5, -0.01], [-0.5, 0.01], [-3, 0.01]]),
    ]
    world = CollisionWorld(planar2r, walls, link_radius=0.0)
    result = plan(world, np.array([0.5, 0.0]), np.array([-2.5, 0.0]), planner="astar", **NO_CLOCK)
    assert result.status == "no_path" and not result.solved and len(result.path) == 0


def test_point_robot_plans_around_a_wall():
    robot = armplan.Robot.point2d([[0, 10], [0, 6]])
    assert [j.kind for j in robot.chain.joints] == ["prismatic", "prismatic"]
    wall = Polygon(vertices=[[4, 0], [5, 0], [5, 5], [4, 5]])
    world = CollisionWorld(robot, [wall], link_radius=0.0)
    assert world.in_collision([4.5, 2.0]) and not world.in_collision([5.01, 2.0])
    for planner in ("astar", "RRTConnect"):
        result = plan(world, [1.0, 1.0], [9.0, 1.0], planner=planner, **NO_CLOCK)
        assert result.solved, planner
        dense = np.vstack(
            [JointSpace(robot).interpolate(a, b, 100) for a, b in itertools.pairwise(result.path)]
        )
        inside = (dense[:, 0] >= 4) & (dense[:, 0] <= 5) & (dense[:, 1] <= 5)
        assert not inside.any() and dense[:, 1].max() > 5, planner


def test_registry_lists_ours_and_ompls_and_rejects_bad_parameters(five):
    from armplan.planning import available_planners

    names = available_planners()
    assert names[:4] == ("astar", "ucs", "bfs", "greedy") and "RRTConnect" in names
    start, goal = np.radians([10, -20]), np.radians([120, 30])
    with pytest.raises(armplan.InvalidArgumentError, match="parameters: resolution_deg"):
        plan(five.world, start, goal, planner="astar", params={"range": 0.1})
    with pytest.raises(armplan.UnknownPlannerError, match="planners: astar, ucs, bfs, greedy"):
        plan(five.world, start, goal, planner="dijkstra")


def _planar_truth_of(scene):
    """The closed-form planar test of a 2R scene (independent of coal)."""
    from armplan.cspace.section import Disk, planar_shape

    points, edges, polygons, centres, radii = [], [], [], [], []
    for obstacle in scene.obstacles:
        shape = planar_shape(obstacle, scene.frames[obstacle.frame])
        if isinstance(shape, Disk):
            centres.append(shape.centre)
            radii.append(shape.radius)
        elif isinstance(shape, np.ndarray):
            points.append(shape)
        elif shape:
            edges += shape
            if len(shape) > 1:
                polygons.append(np.array([a for a, _ in shape]))
    disks = (np.array(centres).reshape(-1, 2), np.array(radii))
    return scene, PlanarScene(points, edges, polygons, 1.0, 0.8, disks=disks)


QUERY_SCENES = sorted(p.name for p in SCENES.glob("*.yaml") if "queries:" in p.read_text())


def test_the_shipped_suite_has_queries_everywhere_planning_is_meant():
    assert len(QUERY_SCENES) >= 12
    assert {"irb120_table.yaml", "irb120_shelf.yaml", "irb120_opening.yaml"} <= set(QUERY_SCENES)
    assert {"map_walls.yaml", "map_narrow.yaml"} <= set(QUERY_SCENES)


@pytest.mark.parametrize("name", QUERY_SCENES)
def test_every_shipped_query_is_free_and_solved(name):
    """Starts and goals free; RRTConnect solves each query and its path re-validates (the
    planner's own re-validation, then by coal alone every millimetre)."""
    scene = load_scene(SCENES / name)
    assert scene.queries
    for query in scene.queries:
        result = plan(scene.world, query.start, query.goal, **NO_CLOCK)
        assert result.solved, (name, query.name, result.status)
        assert not collides_densely(scene.world, result.path).any()


def test_seeds_repeat_runs_within_one_process(five):
    query = five.query("q3")
    runs = [
        plan(five.world, query.start, query.goal, seed=s, **NO_CLOCK).path for s in (7, 7, 8, 7)
    ]
    np.testing.assert_array_equal(runs[0], runs[1])
    np.testing.assert_array_equal(runs[0], runs[3])
    assert runs[0].shape != runs[2].shape or not np.array_equal(runs[0], runs[2])
    with pytest.raises(armplan.InvalidArgumentError, match="seed must be an integer"):
        plan(five.world, query.start, query.goal, seed=-1)
    with pytest.raises(armplan.InvalidArgumentError, match="time_limit must be in"):
        plan(five.world, query.start, query.goal, time_limit=0)


def _above_corner(gap_m: float) -> float:
    """θ1 at which link 1 (a segment from the base) passes ``gap_m`` above the board's corner
    (0.9, 0.01): 0.9 sin θ − 0.01 cos θ = gap."""
    return math.asin(gap_m / math.hypot(0.9, 0.01)) + math.atan2(0.01, 0.9)


@pytest.mark.parametrize("gap_m", [1e-3, 1e-4])
def test_a_goal_near_contact_is_reached(planar2r, gap_m):
    """Certified motions keep no margin: a goal 1 mm or 0.1 mm from the board is reached,
    and the path is free by coal every 0.05 mm."""
    world = CollisionWorld(planar2r, [Polygon(vertices=BOARD)], link_radius=0.0)
    near = np.array([_above_corner(gap_m), 0.0])
    assert not world.in_collision(near)
    assert world.distance(near).distance == pytest.approx(gap_m, rel=1e-6, abs=1e-12)
    result = plan(world, np.array([1.0, 0.0]), near, seed=1, **NO_CLOCK)
    assert result.solved
    assert not collides_densely(world, result.path, step_m=5e-5).any()


def test_a_goal_in_contact_is_refused_with_the_distance(planar2r):
    """Within CONTACT_M of the board no certified motion reaches a goal: the query says so."""
    world = CollisionWorld(planar2r, [Polygon(vertices=BOARD)], link_radius=0.0)
    touching = np.array([_above_corner(5e-7), 0.0])
    assert not world.in_collision(touching)
    with pytest.raises(armplan.PlanningError, match=r"goal is .* mm from a collision.*in contact"):
        plan(world, np.array([1.0, 0.0]), touching)


def test_self_pairs_get_twice_the_margin(irb120):
    world = CollisionWorld(irb120).expanded(0.004)
    assert set(world.pair_margins) == {0.008}  # only self pairs here


def test_length_is_omplss_path_length(robots):
    from ompl import geometric as og

    for name in ("planar2r", "irb120"):
        robot = robots[name]
        space = JointSpace(robot)
        Q = robot.random_configurations(7, seed=4)
        path = og.PathGeometric(og.SimpleSetup(space.space).getSpaceInformation())
        for q in Q:
            path.append(space.new_state(q))
        assert space.length(Q) == pytest.approx(path.length(), abs=1e-12)
        # a configuration's distance to each of several is OMPL's distance between them
        si = og.SimpleSetup(space.space).getSpaceInformation()
        a = space.new_state(Q[0])
        expected = [si.distance(a, space.new_state(q)) for q in Q[1:]]
        np.testing.assert_allclose(space.distances(Q[0], Q[1:]), expected, rtol=0, atol=1e-12)


@pytest.mark.parametrize("planner", ["BITstar", "InformedRRTstar", "KPIECE1", "LBKPIECE1"])
def test_planners_ompl_cannot_run_on_circle_joints_are_refused(five, planner):
    from armplan.planning import planner_supports

    query = five.query("q1")
    assert not planner_supports(planner, five.world)
    with pytest.raises(armplan.InvalidArgumentError, match="compound .SO2. space"):
        plan(five.world, query.start, query.goal, planner=planner)
    table = load_scene(SCENES / "irb120_table.yaml")
    assert planner_supports(planner, table.world)


def test_bitstar_leaves_no_nanobind_leak_lines():
    code = (
        "from armplan.collision import load_scene\n"
        "from armplan.planning import plan\n"
        f"s = load_scene({str(SCENES / 'irb120_table.yaml')!r})\n"
        "q = s.queries[0]\n"
        "print(plan(s.world, q.start, q.goal, planner='BITstar', time_limit=1e4,"
        " max_checks=20_000).status)\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600)
    assert done.returncode == 0 and done.stdout.strip() == "solved"
    assert "leak" not in done.stderr, done.stderr[-500:]


def test_grid_planner_parameters(five):
    query = five.query("q1")
    with pytest.raises(armplan.InvalidArgumentError, match="resolution_deg='x': expected a number"):
        plan(five.world, query.start, query.goal, planner="astar", params={"resolution_deg": "x"})
    with pytest.raises(armplan.InvalidArgumentError, match="resolution_m sizes prismatic"):
        plan(five.world, query.start, query.goal, planner="astar", params={"resolution_m": 0.1})


def test_supercover_holds_every_cell_a_dense_sampling_meets(five):
    """Each cell a densely sampled segment passes through is in the supercover (wrap
    included), and the supercover adds only cells the segment's closure touches."""
    from armplan.planning import conservative_grid
    from armplan.planning.grid_checks import supercover

    grid = conservative_grid(five.world, 5.0)
    space = JointSpace(five.robot)
    rng = np.random.default_rng(6)
    for _ in range(200):
        a, b = rng.uniform(-math.pi, math.pi, (2, 2))
        step = space.difference(a, b)
        cover = {tuple(c) for c in supercover(grid, a, step)}
        dense = a + np.linspace(0, 1, 4001)[:, None] * step
        seen = {grid.cell_of(q) for q in dense}
        assert seen <= cover
        assert len(cover) <= len(seen) + 8  # corners only add the cells they touch
    # a segment along a grid line meets the cells on both sides of it
    on_line = grid.lower + grid.cell * np.array([3.0, 2.5])
    cells = {tuple(c) for c in supercover(grid, on_line, np.array([0.0, 3 * grid.cell[1]]))}
    assert {(2, 2), (3, 2), (2, 5), (3, 5)} <= cells


@pytest.mark.parametrize("scene", ["five_obstacles", "limited", "map_walls"])
def test_compiled_segment_lookup_matches_the_supercover(scene):
    """GridChecker.segments_free (numba, stopping at the first blocked cell) gives the
    verdict of numpy's whole supercover on random segments: wrapping and bounded joints,
    segments starting on grid lines, along an axis, and longer than a half turn."""
    from armplan.planning import conservative_grid
    from armplan.planning.grid_checks import GridChecker, supercover

    world = load_scene(SCENES / f"{scene}.yaml").world
    grid = conservative_grid(world, 1.0)
    checker = GridChecker(grid, JointSpace(world.robot))
    rng = np.random.default_rng(8)
    lower, upper = checker.space.lower, checker.space.upper
    A = rng.uniform(lower, upper, (1500, 2))
    D = rng.normal(0, 1, (1500, 2)) * rng.choice([0.01, 0.3, 3.0], (1500, 1))
    D = np.where(grid.wrap, D, np.clip(A + D, lower, upper) - A)
    A[:150] = grid.lower + np.round((A[:150] - grid.lower) / grid.cell) * grid.cell
    D[150:250, 0] = 0.0
    fast = checker.segments_free(A, D)
    cover = [supercover(grid, a, d) for a, d in zip(A, D, strict=True)]
    slow = np.array([not grid.blocked[tuple(c.T)].any() for c in cover])
    np.testing.assert_array_equal(fast, slow)
    assert 0.2 < fast.mean() < 0.95  # both verdicts are exercised
    first = checker.segments_free(A, D, first=True)
    assert first.sum() == 1 and np.flatnonzero(first)[0] == np.flatnonzero(slow)[0]


def test_grid_clearance_is_the_brute_force_chessboard_distance():
    """PlanningGrid.clearance (scipy's distance transform on the grid padded across the seam)
    = the smallest chessboard distance to a blocked cell by brute force, the short way round
    on the wrapping axis, capped; 0 on blocked cells."""
    from armplan.planning.grid import CLEARANCE_CAP, PlanningGrid

    rng = np.random.default_rng(3)
    blocked = rng.random((90, 40)) < 0.01
    grid = PlanningGrid(np.zeros(2), np.ones(2), (True, False), blocked, 0.0, "test", 0.0)
    cells = np.argwhere(blocked)
    i, j = np.indices(blocked.shape)
    di = np.abs(i[..., None] - cells[:, 0])
    di = np.minimum(di, blocked.shape[0] - di)  # axis 0 wraps
    dj = np.abs(j[..., None] - cells[:, 1])
    expected = np.minimum(np.maximum(di, dj).min(axis=-1), CLEARANCE_CAP)
    np.testing.assert_array_equal(grid.clearance, expected)
    assert grid.clearance.max() > 3  # jumps happen


def test_planning_on_the_grid_lookup_gives_free_paths(five):
    _, truth = _planar_truth_of(five)
    query = five.query("q3")
    result = plan(
        five.world, query.start, query.goal, validity="grid", resolution_deg=2.0, **NO_CLOCK
    )
    assert result.solved
    space = JointSpace(five.robot)
    dense = np.vstack([space.interpolate(a, b, 200) for a, b in itertools.pairwise(result.path)])
    assert not truth.check(dense).any()
    with pytest.raises(armplan.InvalidArgumentError, match="validity must be 'world' or 'grid'"):
        plan(five.world, query.start, query.goal, validity="lookup")
    near = np.array([math.asin(0.03 / 0.9), 0.0])  # 3 cm from the board: a blocked 2° cell
    board = CollisionWorld(five.robot, [Polygon(vertices=BOARD)], link_radius=0.0)
    with pytest.raises(armplan.PlanningError, match="goal lies in a blocked cell"):
        plan(board, np.array([1.0, 0.0]), near, validity="grid", resolution_deg=2.0)


@pytest.mark.parametrize("planner", ["RRTConnect", "LOS", "LOS+RRTConnect", "astar"])
def test_a_goal_set_is_reached_at_one_of_its_goals(five, planner):
    """Planning to a goal set (every IK solution of a pose): the path ends exactly on the
    goal it names, is free by the world's check, and a goal set whose nearest goal can be
    reached directly is solved there (armplan's planners try the nearest first)."""
    q = five.query("q1")
    rng = np.random.default_rng(4)
    free = [x for x in five.robot.random_configurations(60, rng) if not five.world.in_collision(x)]
    goals = np.array([q.goal, *free[:3]])
    result = plan(five.world, q.start, goals, planner=planner, **NO_CLOCK, seed=1)
    assert result.solved and 0 <= result.goal_index < len(goals)
    np.testing.assert_allclose(result.path[-1], goals[result.goal_index], atol=1e-12)
    checker = MotionChecker(five.world, JointSpace(five.robot))
    assert revalidate(checker, result.path).valid
    if planner != "RRTConnect":  # a goal a free straight motion away from the start
        steps = [0.05 * np.array([math.cos(a), math.sin(a)]) for a in np.linspace(0, 6, 12)]
        beside = next(q.start + d for d in steps if checker.motion_free(q.start, q.start + d))
        near = np.array([beside, *goals])
        first = plan(five.world, q.start, near, planner=planner, **NO_CLOCK)
        assert first.goal_index == 0 and first.goals_tried == 1


def test_a_goal_set_row_in_collision_is_named(five):
    q = five.query("q1")
    with pytest.raises(armplan.PlanningError, match="goal 1 is in collision"):
        plan(five.world, q.start, np.array([q.goal, [-1.0, 1.0]]))
    with pytest.raises(armplan.InvalidArgumentError, match=r"goal set must be \(k, 2\)"):
        plan(five.world, q.start, np.zeros((0, 2)))


def test_prm_plans_to_a_goal_set_without_hanging():
    """ompl 2.0.1's PRM never returns from a GoalStates solve with Python callbacks; plan()
    gives it the goals one by one (NO_GOAL_SET). Run apart, so a regression fails on the
    timeout instead of hanging the suite."""
    code = (
        "import numpy as np\n"
        "from armplan.collision import load_scene\n"
        "from armplan.planning import plan\n"
        f"scene = load_scene({str(SCENES / 'five_obstacles.yaml')!r})\n"
        "q = scene.query('q1')\n"
        "goals = np.array([q.goal, q.goal + [0.05, 0.0]])\n"
        "r = plan(scene.world, q.start, goals, planner='PRM', time_limit=1e4)\n"
        "print(r.status, r.goal_index)\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    status, index = done.stdout.split()
    assert status == "solved" and index in ("0", "1")


def test_a_budget_ends_planning_the_same_way_at_any_load(five):
    """max_checks stops a query on the work done: a budget too small to solve stops near it,
    twice with the same result; a bad budget is refused."""
    q = five.query("q1")
    runs = [
        plan(five.world, q.start, q.goal, planner="RRT", seed=2, time_limit=1e4, max_checks=40)
        for _ in range(2)
    ]
    assert runs[0].status == runs[1].status != "solved"
    assert runs[0].configurations_checked == runs[1].configurations_checked
    assert 40 <= runs[0].configurations_checked < 400
    for bad in (0, 2.5, True, "10"):
        with pytest.raises(armplan.InvalidArgumentError, match="max_checks must be a whole"):
            plan(five.world, q.start, q.goal, max_checks=bad)


def test_plan_reuses_one_context_per_world_and_releases_it_with_the_world():
    """plan(world, ...) is PlanningContext.of(world).plan(...): the same context for every
    call on a world (its joint space made once), the same path as a context's own query with
    the same seed and budget, and the context goes when the world does."""
    import gc
    import importlib
    import weakref

    from armplan.planning import PlanningContext

    scene = load_scene("examples/scenes/irb120_table.yaml")
    world, query = scene.world, scene.queries[0]
    made = []

    class Counted(JointSpace):
        def __init__(self, robot):
            made.append(robot)
            super().__init__(robot)

    with pytest.MonkeyPatch.context() as patch:
        # the module, not the function plan() its package exports under the same name
        patch.setattr(importlib.import_module("armplan.planning.plan"), "JointSpace", Counted)
        context = PlanningContext.of(world)
        first = plan(world, query.start, query.goal, seed=3, **NO_CLOCK)
        plan(world, query.goal, query.start, seed=4, **NO_CLOCK)
    assert PlanningContext.of(world) is context and len(made) == 1
    again = PlanningContext(world).plan(query.start, query.goal, seed=3, **NO_CLOCK)
    assert first.solved and np.array_equal(first.path, again.path)
    gone = weakref.ref(context)
    del scene, world, context, first, again
    gc.collect()
    assert gone() is None


def test_free_status_near_obstacles_is_a_lower_bound_of_coals_distance():
    """Near the Panda's obstacles (coal's mesh distance under 5 cm) free_status says "free"
    with the kernel's bound, which is a lower bound of coal's mesh distance and as tight as
    coal's hull distance (the kernel's convex bound); a colliding state names its pair."""
    from armplan.planning import CONTACT_M, free_status

    scene = load_scene("examples/scenes/panda_pyroboplan.yaml")
    world = scene.world
    Q = scene.robot.random_configurations(400, np.random.default_rng(2))
    colliding = world.exact_in_collision_batch(Q)
    margins = np.asarray(world.pair_margins)
    pairs = range(len(margins))
    near = [q for q in Q[~colliding][:150] if world.distance(q).distance < 0.05]
    assert len(near) >= 10
    for q in near:
        status, pair, low = free_status(world, q)
        exact = world.distance(q).distance
        hull = float((world.pair_distance_bounds(q, pairs) - margins).min())
        assert status == "free" and pair is None
        assert CONTACT_M < low <= exact + 1e-9 and low >= hull - 1e-6
    status, pair, _ = free_status(world, Q[colliding][0])
    assert status == "collision" and pair is not None


def test_the_recheck_after_simplification_certifies_as_planning_did(monkeypatch):
    """Simplification lowers the coal calls a motion may make (a refused shortcut costs only
    length); the re-check of the path that follows uses the planning allowance again, or a
    motion the solve certified with more calls would be refused and the plan called invalid."""
    from armplan.planning.checks import MAX_EXACT

    plan_module = sys.modules["armplan.planning.plan"]  # the package's `plan` is the function

    seen = []
    original = plan_module.revalidate

    def spy(checker, path):
        seen.append(checker.max_exact)
        return original(checker, path)

    monkeypatch.setattr(plan_module, "revalidate", spy)
    scene = load_scene(SCENES / "irb120_shelf.yaml")
    query = scene.queries[0]
    result = plan(scene.world, query.start, query.goal, planner="RRTC", simplify=True, seed=0,
                  **NO_CLOCK)  # fmt: skip
    assert result.solved and result.simplified and seen == [MAX_EXACT]


def test_a_path_of_the_wrong_shape_is_refused_by_the_recheck(five):
    checker = MotionChecker(five.world, JointSpace(five.robot))
    for bad, shape in (([], r"\(0,\)"), (np.zeros(2), r"\(2,\)"), (np.zeros((3, 5)), r"\(3, 5\)")):
        with pytest.raises(
            armplan.errors.ShapeError, match=rf"path must have shape \(N, 2\), got {shape}"
        ):
            revalidate(checker, bad)
