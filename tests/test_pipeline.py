"""Plan to a pose: statuses, the trajectory re-checked against the limits and the world, the
IRB 120 scene whose nearest IK solution is blocked."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from armplan import Pose
from armplan.collision import load_scene
from armplan.errors import InvalidArgumentError, JointLimitError
from armplan.pipeline import plan_to_pose
from armplan.planning import JointSpace, MotionChecker, revalidate
from budgets import NO_CLOCK, UNTIMED

SCENES = Path(__file__).resolve().parents[1] / "examples" / "scenes"
START_2R = np.deg2rad([-47.2, 4.1])


@pytest.fixture(scope="module")
def five():
    return load_scene(SCENES / "five_obstacles.yaml")


@pytest.fixture(scope="module")
def pick():
    return load_scene(SCENES / "irb120_pick.yaml")


def _check_trajectory(scene, result):
    """Every sample inside the position limits (circle joints wrap), velocities and
    accelerations inside theirs, every sample and motion between samples collision-free, from
    the start to the chosen goal solution."""
    traj, robot = result.trajectory, scene.robot
    space = JointSpace(robot)
    bounded = ~space.circle
    assert np.all(traj.positions[:, bounded] >= robot.lower[bounded] - 1e-9)
    assert np.all(traj.positions[:, bounded] <= robot.upper[bounded] + 1e-9)
    assert np.all(np.abs(traj.velocities) <= traj.velocity_limits * (1 + 1e-9))
    assert np.all(np.abs(traj.accelerations) <= traj.acceleration_limits * (1 + 1e-9))
    assert np.all(np.diff(traj.times) > 0)
    assert revalidate(MotionChecker(scene.world, space), traj.positions).valid
    goal = result.solutions[result.chosen].q
    ends = space.wrap(np.stack([traj.positions[0], traj.positions[-1], result.start, goal]))
    assert np.abs(space.difference(ends[0], ends[2])).max() < 1e-9
    assert np.abs(space.difference(ends[1], ends[3])).max() < 1e-9
    np.testing.assert_allclose(result.tool_path, robot.fk_batch(traj.positions).position)


@pytest.mark.parametrize("planner", ["astar", "LOS+RRTConnect"])
def test_a_2r_arm_reaches_a_point(five, planner):
    result = plan_to_pose(five, (0.9, 0.9), START_2R, planner=planner, time_limit=UNTIMED)
    assert result.status == "solved", result.message
    assert len(result.solutions) == 2 and result.counts()["free"] == 2
    _check_trajectory(five, result)
    assert np.linalg.norm(result.tool_path[-1, :2] - [0.9, 0.9]) < 1e-9


def test_the_irb120_reaches_past_the_crate_through_another_solution(pick):
    """The scene is built so that the IK solution nearest the start collides: the pipeline
    plans to the free ones and reaches one of them."""
    query = pick.query("pick")
    goal = pick.robot.fk(query.goal)
    result = plan_to_pose(pick, goal, query.start, time_limit=UNTIMED)
    assert result.status == "solved", result.message
    nearest = int(np.argmin([np.linalg.norm(s.q - query.start) for s in result.solutions]))
    assert result.solutions[nearest].status == "collision"
    assert result.solutions[nearest].pair[1] == "obstacle:crate#0"
    assert result.solutions[result.chosen].status == "free" and result.chosen != nearest
    _check_trajectory(pick, result)
    assert pick.robot.fk(result.trajectory.positions[-1]).isclose(goal, 1e-9, 1e-9)


def test_each_failure_has_its_status_and_message(five):
    reach = 1.8
    out = plan_to_pose(five, (reach + 0.1, 0.0), START_2R)
    assert out.status == "goal_unreachable" and "no solution" in out.message
    inside = plan_to_pose(five, (1.15, -0.65), START_2R)  # the tool inside the triangle
    assert inside.status == "goal_in_collision"
    assert "triangle" in inside.message and inside.counts()["free"] == 0
    blocked = plan_to_pose(five, (0.9, 0.9), np.deg2rad([-74.2, 96.4]))
    assert blocked.status == "start_in_collision" and "triangle" in blocked.message
    assert np.allclose(blocked.start, np.deg2rad([-74.2, 96.4]))  # the start it was given
    short = plan_to_pose(five, (0.9, 0.9), START_2R, planner="RRTConnect", time_limit=1e-6)
    assert short.status == "no_path" and "no path" in short.message
    assert short.trajectory is None and len(short.tool_path) == 0


def test_the_goal_set_does_at_least_as_well_as_the_nearest_solution(pick):
    """Over the scene's query and random reachable goal poses: planning to every free IK
    solution succeeds wherever planning to the nearest IK solution (blocked or not: a single
    IK answer) does, and also where that nearest one is blocked."""
    rng = np.random.default_rng(11)
    query = pick.query("pick")
    goals = [pick.robot.fk(query.goal)]
    goals += [pick.robot.fk(pick.robot.random_configuration(rng)) for _ in range(5)]
    gained = 0
    for goal in goals:
        every = plan_to_pose(
            pick, goal, query.start, planner="RRTConnect", seed=1, time_limit=UNTIMED
        )
        assert every.ik is not None and every.ik.success
        nearest = int(np.argmin(every.ik.distances(query.start)))
        single_ok = False
        if every.solutions[nearest].status == "free":
            one = plan_to_pose(
                pick, goal, query.start, planner="RRTConnect", choose="nearest", time_limit=UNTIMED
            )
            single_ok = one.solved
        assert every.solved or not single_ok
        gained += every.solved and not single_ok
    assert gained >= 1  # the query's pose: its nearest solution is blocked by the crate


def test_shortest_keeps_the_shortest_of_the_plans_to_each_solution(five):
    """A* is deterministic: "shortest" equals the shortest of A*'s plans to each free IK
    solution, planned one by one."""
    from armplan.planning import plan

    best = plan_to_pose(
        five, (0.9, 0.9), START_2R, planner="astar", choose="shortest", time_limit=UNTIMED
    )
    assert best.solved and best.counts()["free"] == 2
    lengths = [
        plan(five.world, START_2R, s.q, planner="astar", simplify=True, **NO_CLOCK).length
        for s in best.solutions
    ]
    assert best.plan.length == pytest.approx(min(lengths))
    assert best.plan.length < max(lengths)  # the two elbows' plans differ: a real choice


def test_outside_limits_and_too_close_solutions_are_reported(pick, five):
    """The IRB 120's analytic branches no 2π copy brings inside the limits are listed (each
    reproducing the goal by FK, each outside a limit); a 2R configuration nearer to an
    obstacle than the motion margin is "too_close"."""
    from armplan.pipeline import classify
    from armplan.planning import free_status

    robot = pick.robot
    goal = robot.fk(np.deg2rad([30, 20, -15, 40, 50, -60]))
    result = plan_to_pose(
        pick, goal, pick.query("pick").start, planner="RRTConnect", time_limit=UNTIMED
    )
    outside = [s for s in result.solutions if s.status == "outside_limits"]
    assert outside
    for s in outside:
        assert robot.fk(s.q).isclose(goal, 1e-9, 1e-9) and not robot.within_limits(s.q)
    a, b = np.deg2rad([-74.2, 96.4]), START_2R  # colliding, free: bisect to the boundary
    for _ in range(60):
        mid = 0.5 * (a + b)
        a, b = (mid, b) if five.world.in_collision(mid) else (a, mid)
    status, pair, clearance = free_status(five.world, b)
    assert status == "too_close" and 0 <= clearance < 0.0025 and "triangle" in pair[1]
    (verdict,) = classify(five.world, np.array([b]))
    assert verdict.status == "too_close" and "no motion reaches it" in verdict.describe()


def test_bad_arguments_are_refused_before_any_work(five):
    with pytest.raises(InvalidArgumentError, match="choose must be one of all, nearest"):
        plan_to_pose(five, (0.9, 0.9), START_2R, choose="best")
    with pytest.raises(InvalidArgumentError, match="velocity_limits must be 2 finite values"):
        plan_to_pose(five, (0.9, 0.9), START_2R, velocity_limits=[1.0, -1.0])
    with pytest.raises(InvalidArgumentError, match="acceleration_limits must be 2"):
        plan_to_pose(five, (0.9, 0.9), START_2R, acceleration_limits=[1.0])
    with pytest.raises(InvalidArgumentError, match="dt must be > 0"):
        plan_to_pose(five, (0.9, 0.9), START_2R, dt=0.0)
    with pytest.raises(InvalidArgumentError, match=r"time_limit must be in \(0, 1e\+06\] s"):
        plan_to_pose(five, (0.9, 0.9), START_2R, time_limit=2e6)
    with pytest.raises(InvalidArgumentError, match="weights must be >= 0"):
        plan_to_pose(five, (0.9, 0.9), START_2R, weights=[1.0, -2.0])
    with pytest.raises(InvalidArgumentError, match="weights"):
        plan_to_pose(five, (0.9, 0.9), START_2R, weights=[1.0])
    with pytest.raises(InvalidArgumentError, match="a 4×4 matrix or a point"):
        plan_to_pose(five, (0.9, 0.9, 0.0, 1.0), START_2R)
    with pytest.raises(JointLimitError):
        plan_to_pose(five, (0.9, 0.9), [10.0, 0.0])


def test_a_pose_start_and_json(pick):
    query = pick.query("pick")
    start_pose = pick.robot.fk(query.start)
    result = plan_to_pose(
        pick, pick.robot.fk(query.goal), start_pose, planner="RRTConnect", time_limit=UNTIMED
    )
    assert result.solved
    assert pick.robot.fk(result.start).isclose(start_pose, 1e-9, 1e-9)
    record = result.to_json()
    assert record["status"] == "solved" and len(record["solutions"]) == len(result.solutions)
    assert math.isclose(record["trajectory"]["duration_s"], result.trajectory.duration)
    again = Pose.from_quaternion(record["goal"]["position"], record["goal"]["quaternion_wxyz"])
    assert again.isclose(result.goal, 1e-12, 1e-12)
    as_matrix = plan_to_pose(
        pick, result.goal.matrix, query.start, planner="RRTConnect", time_limit=UNTIMED
    )
    assert as_matrix.solved and len(as_matrix.solutions) == len(result.solutions)


def test_short_and_trivial_moves_are_timed(pick):
    """A start a rounding error from a goal solution (the query's, typed to 0.01°): TOPP-RA
    times paths of any length, and a path under TINY_RAD gets the closed-form move."""
    from armplan.pipeline.trajectory import TINY_RAD, time_parameterise

    query = pick.query("pick")
    goal = pick.robot.fk(query.goal)
    exact = plan_to_pose(
        pick, goal, query.goal + 1e-4, planner="LOS+RRTConnect", time_limit=UNTIMED
    )
    assert exact.solved and exact.trajectory.duration > 0
    checker = MotionChecker(pick.world, JointSpace(pick.robot))
    path = np.stack([query.goal, query.goal + 0.1 * TINY_RAD])
    v = pick.robot.velocity_limits
    tiny = time_parameterise(checker, path, v, 2 * v)
    assert tiny.method == "tiny" and tiny.peak_ratio <= 1.0
    np.testing.assert_allclose(tiny.positions[[0, -1]], path, atol=1e-15)


def test_refusals_of_the_pipeline(pick):
    query = pick.query("pick")
    goal = pick.robot.fk(query.goal)
    with pytest.raises(InvalidArgumentError, match="ik must list every solution: one of sir"):
        plan_to_pose(pick, goal, query.start, ik="clik")
    with pytest.raises(InvalidArgumentError, match=r"seed must be an integer in \[0, 2\*\*31\)"):
        plan_to_pose(pick, goal, query.start, seed=-1)
    far = Pose.from_rpy([2.0, 0.0, 0.5], [0, 0, 0])
    out = plan_to_pose(pick, goal, far)
    assert out.status == "start_unreachable" and "no IK solution" in out.message
