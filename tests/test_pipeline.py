"""Plan to a pose: statuses, the trajectory re-checked against the limits and the world, the
IRB 120 scene whose nearest IK solution is blocked."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from armplan import Pose
from armplan.collision import load_scene
from armplan.pipeline import plan_to_pose
from armplan.planning import JointSpace, MotionChecker, revalidate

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
    result = plan_to_pose(five, (0.9, 0.9), START_2R, planner=planner)
    assert result.status == "solved", result.message
    assert len(result.solutions) == 2 and result.counts()["free"] == 2
    _check_trajectory(five, result)
    assert np.linalg.norm(result.tool_path[-1, :2] - [0.9, 0.9]) < 1e-9


def test_the_irb120_reaches_past_the_crate_through_another_solution(pick):
    """The scene is built so that the IK solution nearest the start collides: the pipeline
    plans to the free ones and reaches one of them."""
    query = pick.query("pick")
    goal = pick.robot.fk(query.goal)
    result = plan_to_pose(pick, goal, query.start)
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
    short = plan_to_pose(five, (0.9, 0.9), START_2R, planner="RRTConnect", time_limit=1e-6)
    assert short.status == "no_path" and "no path" in short.message
    assert short.trajectory is None and len(short.tool_path) == 0
    with pytest.raises(Exception, match="choose must be one of all, nearest, shortest"):
        plan_to_pose(five, (0.9, 0.9), START_2R, choose="best")


def test_the_goal_set_does_at_least_as_well_as_the_nearest_solution(pick):
    """Over random reachable goal poses in the crate scene: planning to every free IK
    solution succeeds wherever planning to the nearest IK solution (blocked or not, the
    peers' way) does."""
    rng = np.random.default_rng(11)
    start = pick.query("pick").start
    all_ok = nearest_ok = 0
    for _ in range(6):
        q = pick.robot.random_configuration(rng)
        goal = pick.robot.fk(q)
        every = plan_to_pose(pick, goal, start, planner="RRTConnect", seed=1)
        one = plan_to_pose(pick, goal, start, planner="RRTConnect", choose="nearest", seed=1)
        nearest = int(np.argmin(every.ik.distances(start))) if every.ik is not None else -1
        peers = one.solved and nearest >= 0 and every.solutions[nearest].status == "free"
        all_ok += every.solved
        nearest_ok += peers
        assert every.solved or not peers
    assert all_ok >= nearest_ok


def test_a_pose_start_and_json(pick):
    query = pick.query("pick")
    start_pose = pick.robot.fk(query.start)
    result = plan_to_pose(pick, pick.robot.fk(query.goal), start_pose, planner="RRTConnect")
    assert result.solved
    assert pick.robot.fk(result.start).isclose(start_pose, 1e-9, 1e-9)
    record = result.to_json()
    assert record["status"] == "solved" and len(record["solutions"]) == len(result.solutions)
    assert math.isclose(record["trajectory"]["duration_s"], result.trajectory.duration)
    assert isinstance(Pose.from_quaternion([0, 0, 0], record["goal"]["quaternion_wxyz"]), Pose)
