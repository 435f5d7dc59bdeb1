"""The LOS family: the published rule, its known behaviour on the thesis's maps, the variants,
batched candidate checks, and the planners through OMPL and the registry."""

from __future__ import annotations

import itertools
import math
from pathlib import Path

import numpy as np
import pytest

import armplan
from armplan.collision import load_scene, parse_scene
from armplan.planners import LOS_PLANNERS, los_search
from armplan.planning import CONTACT_M, JointSpace, MotionChecker, plan
from armplan.planning.checks import CheckCounts, Checker
from armplan.planning.grid import conservative_grid
from armplan.planning.grid_checks import GridChecker
from budgets import NO_CLOCK
from oracles import collides_densely

SCENES = Path(__file__).parents[1] / "examples" / "scenes"


def _box_hit(a, b, box):
    """Whether segment a → b meets the closed axis-aligned box ((x0, y0), (x1, y1)): a
    closed-form slab test, independent of coal and of the planners."""
    (x0, y0), (x1, y1) = box
    t0, t1 = 0.0, 1.0
    for k, (lo, hi) in enumerate(((x0, x1), (y0, y1))):
        d = b[k] - a[k]
        if abs(d) < 1e-15:
            if not lo <= a[k] <= hi:
                return False
            continue
        u, v = sorted(((lo - a[k]) / d, (hi - a[k]) / d))
        t0, t1 = max(t0, u), min(t1, v)
        if t0 > t1:
            return False
    return True


def _wall_map(start, goal):
    box = ((4.0, 2.0), (5.0, 8.0))
    scene = parse_scene(
        {
            "robot": {"name": "point2d", "bounds": [[0, 10], [0, 10]]},
            "obstacles": [
                {"type": "polygon", "vertices": [[4, 2], [5, 2], [5, 8], [4, 8]]},
            ],
        }
    )
    return scene, box, np.array(start, float), np.array(goal, float)


@pytest.mark.parametrize(
    ("start", "goal", "sense"),
    [
        ((1.0, 4.0), (9.0, 6.0), 1.0),  # positive slope: counter-clockwise
        ((1.0, 6.0), (9.0, 4.0), -1.0),  # negative: clockwise
        ((1.0, 5.0), (9.0, 5.0), 1.0),  # zero: counter-clockwise
        ((4.5, 1.0), (4.5, 9.0), 1.0),  # infinite (through the wall): counter-clockwise
    ],
)
def test_published_los_turns_by_the_slope_sign_from_the_start_goal_angle(start, goal, sense):
    """The first step: rotated from α₀ by k·ε·π/100 in the slope's sense, k the first increment
    whose L-long segment clears the wall (the closed-form slab test, the wall grown by the
    checker's contact distance CONTACT_M; clipped at the map's edge), then one step d along
    it."""
    scene, box, a, b = _wall_map(start, goal)
    checker = MotionChecker(scene.world, JointSpace(scene.robot))
    step = 0.25
    trace = los_search(checker, a, b, variant="published", step=step, max_steps=1)
    length = float(np.linalg.norm(b - a))
    alpha0 = math.atan2(b[1] - a[1], b[0] - a[0])
    m = CONTACT_M
    grown = ((box[0][0] - m, box[0][1] - m), (box[1][0] + m, box[1][1] + m))
    for k in itertools.count(1):
        angle = alpha0 + sense * k * math.pi / 100
        u = np.array([math.cos(angle), math.sin(angle)])
        room = min(
            ((10.0 if u[j] > 0 else 0.0) - a[j]) / u[j] for j in range(2) if abs(u[j]) > 1e-15
        )
        end = a + min(length, room) * u
        if min(length, room) >= step and not _box_hit(a, end, grown):
            break
    np.testing.assert_allclose(
        trace.path[1], a + step * np.array([math.cos(angle), math.sin(angle)]), atol=1e-12
    )
    assert trace.status == "budget"


def test_published_los_on_the_thesis_maps():
    """Success on the I-shaped map's long queries, a way round the narrow gap, failure on the
    trap map (with the reason); LOS+RRTConnect solves the trap."""
    i_shape = load_scene(SCENES / "map_i_shape.yaml")
    for name in ("long_positive", "long_negative"):
        q = i_shape.query(name)
        assert plan(i_shape.world, q.start, q.goal, planner="LOS", **NO_CLOCK).solved
    gap = load_scene(SCENES / "map_gap.yaml")
    q = gap.query("beside_gap")
    result = plan(gap.world, q.start, q.goal, planner="LOS", **NO_CLOCK)
    assert result.solved
    crossings = [
        a[1] + (5 - a[0]) * (b[1] - a[1]) / (b[0] - a[0])
        for a, b in itertools.pairwise(result.path)
        if (a[0] - 5) * (b[0] - 5) <= 0 and a[0] != b[0]
    ]
    assert crossings and all(not 4.9 < y < 5.1 for y in crossings)  # round, not through
    assert result.length > 1.4 * float(np.linalg.norm(q.goal - q.start))
    q = gap.query("below_gap")  # the walk nears the gap before it turns: through it
    result = plan(gap.world, q.start, q.goal, planner="LOS", **NO_CLOCK)
    crossings = [
        a[1] + (5 - a[0]) * (b[1] - a[1]) / (b[0] - a[0])
        for a, b in itertools.pairwise(result.path)
        if (a[0] - 5) * (b[0] - 5) <= 0 and a[0] != b[0]
    ]
    assert result.solved and any(4.9 < y < 5.1 for y in crossings)
    trap = load_scene(SCENES / "map_trap.yaml")
    for q in trap.queries:
        failed = plan(trap.world, q.start, q.goal, planner="LOS", **NO_CLOCK)
        assert failed.status == "approximate"
        hybrid = plan(trap.world, q.start, q.goal, planner="LOS+RRTConnect", seed=3, **NO_CLOCK)
        assert hybrid.solved


def test_published_los_says_why_it_stopped():
    trap = load_scene(SCENES / "map_trap.yaml")
    q = trap.query("zigzag")
    checker = MotionChecker(trap.world, JointSpace(trap.robot))
    trace = los_search(checker, q.start, q.goal, variant="published", step=0.28)
    assert trace.status in ("cycle", "stalled") and trace.reason
    origins, moves, free = trace.segments()
    assert len(origins) == len(moves) == len(free) and free.any() and not free.all()
    assert trace.explored == len(trace.path) + len(free)


def test_los_star_never_stands_twice_in_a_cell_and_lossnd_stops_on_a_cycle():
    """In the E's bay the greedy LOSnD goes back and forth and stops on its third visit of a
    cell; LOS*, never standing twice in a cell, walks on until it is boxed in; both keep the
    walk they made."""
    scene = load_scene(SCENES / "map_nonconvex.yaml")
    q = scene.query("round_it")
    checker = MotionChecker(scene.world, JointSpace(scene.robot))
    step = 0.28
    star = los_search(checker, q.start, q.goal, variant="star", step=step, max_steps=400)
    cells = [tuple(np.floor(p / (step / 2)).astype(int)) for p in star.path]
    assert len(cells) == len(set(cells))
    assert star.status == "stalled" and "not yet visited" in star.reason
    nd = los_search(checker, q.start, q.goal, variant="nd", step=step)
    cells = [tuple(np.floor(p / (step / 2)).astype(int)) for p in nd.path]
    assert nd.status == "cycle" and max(cells.count(c) for c in cells) == 3
    into = scene.query("into_the_bay")  # where the memory pays: LOS* gets in, LOSnD cycles
    assert los_search(checker, into.start, into.goal, variant="star", step=step).status == "solved"
    assert los_search(checker, into.start, into.goal, variant="nd", step=step).status == "cycle"


def test_batched_segments_match_one_by_one_checks():
    """MotionChecker.segments_free over many candidates: every segment it certifies is free by
    coal every millimetre, few free ones are refused; with ``first`` only the first free row
    is flagged."""
    scene = load_scene(SCENES / "irb120_shelf.yaml")
    checker = MotionChecker(scene.world, JointSpace(scene.robot))
    rng = np.random.default_rng(4)
    A = scene.robot.random_configurations(40, seed=5)
    D = rng.normal(0, 0.4, A.shape)
    B = np.clip(A + D, scene.robot.lower, scene.robot.upper)
    D = B - A
    batched = checker.segments_free(A, D)
    dense = np.array(
        [collides_densely(scene.world, np.array([a, b])).any() for a, b in zip(A, B, strict=True)]
    )
    assert not (batched & dense).any()  # every certified segment is free every millimetre
    assert np.mean(batched == ~dense) >= 0.9  # and few free ones are refused
    assert 0 < batched.sum() < len(A)
    first = checker.segments_free(A, D, first=True)
    assert first.sum() == 1 and np.flatnonzero(first)[0] == np.flatnonzero(batched)[0]


class _Relay(Checker):
    """The grid checker's answers through a checker that is not a GridChecker: los_search
    then takes its Python walk."""

    def __init__(self, grid: GridChecker) -> None:
        self.grid, self.space, self.counts = grid, grid.space, grid.counts

    def state_free(self, q):
        return self.grid.state_free(q)

    def motion_free(self, a, b):
        return self.grid.motion_free(a, b)

    def segments_free(self, A, D, first=False):
        return self.grid.segments_free(A, D, first)


def test_the_compiled_grid_walk_is_the_python_walk():
    """Published LOS on a grid checker (the numba walk) and through a relay (the Python
    walk) give the same trace on every 2-D suite query: points, tested segments, verdicts,
    status, reason, counts — also with patience and with a step budget."""
    compared = 0
    for path in sorted(SCENES.glob("*.yaml")):
        scene = load_scene(path)
        if scene.robot.dof != 2:
            continue
        checker = GridChecker(conservative_grid(scene.world, 1.0), JointSpace(scene.robot))
        step = float(np.linalg.norm(checker.space.upper - checker.space.lower)) / 50
        for q in scene.queries:
            if not (checker.state_free(q.start) and checker.state_free(q.goal)):
                continue
            for options in ({}, {"patience": 4}, {"max_steps": 7, "epsilon": 3.0}):
                traces, counts = [], []
                for searcher in (checker, _Relay(checker)):
                    checker.counts = CheckCounts()
                    searcher.counts = checker.counts
                    traces.append(los_search(searcher, q.start, q.goal, step=step, **options))
                    counts.append(checker.counts)
                fast, slow = traces
                where = (path.name, q.name, options)
                assert (fast.status, fast.reason) == (slow.status, slow.reason), where
                np.testing.assert_array_equal(np.array(fast.path), np.array(slow.path))
                for a, b in zip(fast.segments(), slow.segments(), strict=True):
                    np.testing.assert_array_equal(a, b)
                assert counts[0] == counts[1] and fast.explored == slow.explored, where
                compared += 1
    assert compared >= 3 * 28


@pytest.mark.parametrize("name", ["LOS", "LOSnD", "LOS*", "LOS+RRTConnect"])
def test_los_planners_on_the_2r_arm_in_the_world_and_on_its_grid(name):
    """Solved or approximate, never an invalid path (plan re-validates against the world);
    on the grid every motion it used is free by lookup."""
    scene = load_scene(SCENES / "five_obstacles.yaml")
    q = scene.query("q1")
    for validity in ("world", "grid"):
        result = plan(scene.world, q.start, q.goal, planner=name, validity=validity, **NO_CLOCK)
        assert result.status in ("solved", "approximate"), (name, validity, result.status)
        assert result.configurations_checked > 0 and result.explored > 0
    grid = GridChecker(conservative_grid(scene.world, 1.0), JointSpace(scene.robot))
    assert all(grid.motion_free(a, b) for a, b in itertools.pairwise(result.path))


def test_losnd_and_the_hybrid_plan_for_the_irb120():
    scene = load_scene(SCENES / "irb120_table.yaml")
    for q in scene.queries:
        for name in ("LOSnD", "LOS+RRTConnect"):
            result = plan(scene.world, q.start, q.goal, planner=name, **NO_CLOCK)
            assert result.solved, (q.name, name)
    with pytest.raises(armplan.InvalidArgumentError, match="published LOS works in 2-D"):
        plan(scene.world, q.start, q.goal, planner="LOS")


def test_los_parameters_are_checked():
    scene = load_scene(SCENES / "map_walls.yaml")
    q = scene.query("back")
    for params, message in (
        ({"stepp": 1}, r"LOS has no parameter\(s\) \['stepp'\]; parameters: step"),
        ({"epsilon": 0}, r"epsilon=0: expected in \[0.01, 100\]"),
        ({"epsilon": 0.001}, r"epsilon=0.001: expected in \[0.01, 100\]"),
        ({"step": "abc"}, "step='abc': expected a number"),
        ({"max_steps": 2.5}, "max_steps=2.5: expected a whole number"),
    ):
        with pytest.raises(armplan.InvalidArgumentError, match=message):
            plan(scene.world, q.start, q.goal, planner="LOS", params=params)
    with pytest.raises(armplan.InvalidArgumentError, match="has no parameter"):
        plan(scene.world, q.start, q.goal, planner="LOS", params={"patience": 3})
    for params, message in (
        ({"max_steps": float("inf")}, "max_steps=inf: expected a whole number"),
        ({"step": float("nan")}, r"step=nan: expected > 0"),
        ({"lookahead": 0.5}, r"lookahead=0.5: expected >= 1"),
    ):
        with pytest.raises(armplan.InvalidArgumentError, match=message):
            plan(scene.world, q.start, q.goal, planner="LOSnD", params=params)
    result = plan(
        scene.world,
        q.start,
        q.goal,
        planner="LOS+RRTConnect",
        params={"patience": 2, "range": 1},
        **NO_CLOCK,
    )
    assert result.solved
    assert set(LOS_PLANNERS) <= set(armplan.planning.available_planners())


def test_los_honours_the_time_limit_while_it_turns_and_ends_nearest_the_goal():
    """With the finest turn (20,000 sight lines a turn) the walk still stops at the time limit;
    an approximate path ends where the walk came nearest the goal, and says why it stopped."""
    import time

    scene = load_scene(SCENES / "map_trap.yaml")
    q = scene.query("zigzag")
    for name in ("LOS", "LOSnD", "LOS+RRTConnect"):
        t0 = time.perf_counter()
        plan(scene.world, q.start, q.goal, planner=name, time_limit=0.3, params={"epsilon": 0.01})
        assert time.perf_counter() - t0 < 10.0, name  # a time limit, tested as one: wide
    result = plan(scene.world, q.start, q.goal, planner="LOS", **NO_CLOCK)
    assert result.status == "approximate" and result.exploration["stop"] == "cycle"
    walk = result.exploration["points"]
    gaps = np.linalg.norm(walk - q.goal, axis=1)
    np.testing.assert_allclose(result.path[-1], walk[int(np.argmin(gaps))])


def test_our_planners_refuse_problems_armplan_did_not_set_up():
    """They take the start from the problem's checker: OMPL's start-state wrappers would
    delete the state they point to (planners/inputs.py)."""
    from ompl import base as ob
    from ompl import geometric as og

    from armplan.planning import make_planner

    scene = load_scene(SCENES / "map_walls.yaml")
    q = scene.query("back")
    space = JointSpace(scene.robot)
    setup = og.SimpleSetup(space.space)
    setup.setStateValidityChecker(lambda state: True)
    setup.setStartAndGoalStates(space.new_state(q.start), space.new_state(q.goal))
    for name in ("LOS", "astar"):
        setup.setPlanner(make_planner(name, setup.getSpaceInformation(), scene.world))
        with pytest.raises(Exception, match="plans problems set up by armplan"):
            setup.solve(ob.timedPlannerTerminationCondition(1.0))
