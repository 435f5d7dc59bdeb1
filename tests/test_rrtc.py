"""RRTC, RRTConnect compiled with the clearance kernel: free paths by independent checks (coal
every millimetre, the planar closed form), goal sets, seeds, the hand-back to coal, its
parameters and its refusals."""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
import pytest

import armplan
from armplan.collision import load_scene
from armplan.planning import JointSpace, MotionChecker, plan
from armplan.planning.checks import CheckCounts
from budgets import NO_CLOCK
from oracles import collides_densely

SCENES = Path(__file__).parents[1] / "examples" / "scenes"


def _free_pairs(scene, n, seed):
    rng = np.random.default_rng(seed)
    free = [
        q for q in scene.robot.random_configurations(8 * n, rng) if not scene.world.in_collision(q)
    ]
    return list(zip(free[0::2], free[1::2], strict=False))[:n]


@pytest.mark.parametrize(
    "name",
    ["panda_pyroboplan.yaml", "irb120_opening.yaml", "irb120_shelf.yaml", "five_obstacles.yaml"],
)
def test_rrtc_paths_are_free_by_coal_every_millimetre(name):
    scene = load_scene(SCENES / name)
    queries = [(q.start, q.goal) for q in scene.queries] or _free_pairs(scene, 4, 0)
    for start, goal in queries[:4]:
        result = plan(scene.world, start, goal, planner="RRTC", **NO_CLOCK)
        assert result.solved, (name, result.status)
        np.testing.assert_allclose(result.path[[0, -1]], [start, goal], atol=1e-12)
        assert not collides_densely(scene.world, result.path).any(), name
        assert result.motions_checked >= len(result.path) - 1


def test_rrtc_hands_what_the_kernel_cannot_decide_to_coal_and_counts_it():
    """The Panda's links are meshes, known to the kernel by their hulls, their vertices and
    their cores: a probe in collision that none of them proves goes back to the checker
    (coal), and the work is counted. Random pairs are planned until one hands a motion back
    (the ninth of these does, three motions; 4 of 24 do)."""
    scene = load_scene(SCENES / "panda_pyroboplan.yaml")
    Q = scene.robot.random_configurations(120, np.random.default_rng(0))
    free = [q for q in Q if not scene.world.in_collision(q)]
    for i in range(0, 48, 2):
        result = plan(scene.world, free[i], free[i + 1], planner="RRTC", **NO_CLOCK)
        assert result.solved
        if result.exploration["handed_back"]:
            break
    assert result.exploration["handed_back"] > 0
    assert result.exploration["iterations"] >= 1
    assert result.configurations_checked > result.motions_checked


def test_rrtc_decides_every_motion_among_solids_that_are_primitives():
    """The IRB 120's links and the window's walls are boxes and cylinders: the kernel proves
    their collisions (GJK's tetrahedron around the origin) and their contacts itself, so
    through the window no motion goes back to coal."""
    scene = load_scene(SCENES / "irb120_opening.yaml")
    for query in scene.queries:
        for seed in range(3):
            result = plan(scene.world, query.start, query.goal, planner="RRTC", seed=seed,
                          **NO_CLOCK)  # fmt: skip
            assert result.solved and result.exploration["handed_back"] == 0, (query.name, seed)
            assert not collides_densely(scene.world, result.path).any()


def test_rrtc_repeats_with_a_seed_and_differs_across_seeds():
    scene = load_scene(SCENES / "irb120_shelf.yaml")
    query = scene.queries[0]
    runs = [
        plan(scene.world, query.start, query.goal, planner="RRTC", seed=s, **NO_CLOCK).path
        for s in (3, 3, 4)
    ]
    np.testing.assert_array_equal(runs[0], runs[1])
    assert runs[0].shape != runs[2].shape or not np.array_equal(runs[0], runs[2])


def test_rrtc_reaches_a_goal_set_and_returns_a_start_that_is_a_goal():
    scene = load_scene(SCENES / "five_obstacles.yaml")
    query = scene.queries[0]
    free = [q for q, _ in _free_pairs(scene, 6, 2)]
    goals = np.array([query.goal, *free[:3]])
    result = plan(scene.world, query.start, goals, planner="RRTC", **NO_CLOCK)
    assert result.solved and result.goals_tried == 1
    np.testing.assert_allclose(result.path[-1], goals[result.goal_index], atol=1e-12)
    assert not collides_densely(scene.world, result.path).any()
    # the start is one of the goals: it is returned as it is (no full turn of a joint)
    same = plan(scene.world, goals[2], goals, planner="RRTC", **NO_CLOCK)
    assert same.solved and same.goal_index == 2 and same.length == 0.0


def test_rrtc_ends_on_its_budget_of_configurations():
    """A budget too small to solve ends the search on the work done: the same result twice."""
    scene = load_scene(SCENES / "irb120_opening.yaml")
    query = scene.queries[0]
    runs = [
        plan(scene.world, query.start, query.goal, planner="RRTC", time_limit=1e4, max_checks=300)
        for _ in range(2)
    ]
    assert [r.status for r in runs] == ["timeout", "timeout"]
    assert runs[0].configurations_checked == runs[1].configurations_checked
    assert 300 <= runs[0].configurations_checked < 300 + 20_000


def test_certify_is_the_kernel_part_and_the_rest():
    """The checker's certify (kernel part, then coal) against coal alone on the motions of a
    cluttered scene: no certified motion collides at any millimetre."""
    scene = load_scene(SCENES / "irb120_opening.yaml")
    space = JointSpace(scene.robot)
    checker = MotionChecker(scene.world, space)
    pairs = _free_pairs(scene, 40, 5)
    certified = 0
    for a, b in pairs:
        if checker.certify(a, space.difference(a, b), CheckCounts()):
            certified += 1
            assert not collides_densely(scene.world, np.array([a, b])).any()
    assert 0 < certified < len(pairs)


@pytest.mark.parametrize(
    "params, message",
    [({"range": 0}, "expected a number > 0"), ({"range": "1"}, "expected a number > 0"),
     ({"speed": 1}, "no parameter")],
)  # fmt: skip
def test_rrtc_refuses_bad_parameters(params, message):
    scene = load_scene(SCENES / "five_obstacles.yaml")
    query = scene.queries[0]
    with pytest.raises(armplan.InvalidArgumentError, match=message):
        plan(scene.world, query.start, query.goal, planner="RRTC", params=params)


def test_rrtc_needs_the_world_validity():
    scene = load_scene(SCENES / "five_obstacles.yaml")
    query = scene.queries[0]
    with pytest.raises(armplan.PlanningError, match="validity='world'"):
        plan(
            scene.world, query.start, query.goal, planner="RRTC", validity="grid", resolution_deg=2
        )


def test_rrtc_range_is_the_longest_extension():
    scene = load_scene(SCENES / "five_obstacles.yaml")
    query = scene.queries[0]
    result = plan(
        scene.world, query.start, query.goal, planner="RRTC", params={"range": 0.1}, **NO_CLOCK
    )
    space = JointSpace(scene.robot)
    steps = [space.length(np.stack(p)) for p in itertools.pairwise(result.path)]
    # every extension, the meeting one too, is at most the range (the start and goal are not
    # in sight of each other here: no direct motion)
    assert result.solved and len(result.path) > 2 and max(steps) <= 0.1 + 1e-9
