"""Plan to a pose: every IK solution of the goal → the collision-free ones → a plan to them
→ a trajectory timed within the joint limits → the tool's path.

Peers take one IK answer and plan to it, and fail when that one is blocked. Here the goal is
the whole free solution set: by default every free solution is a goal of one planning query
(``choose="all"``: OMPL's planners get them at once as ``GoalStates``; armplan's own planners
— the default ``LOS+RRTConnect`` among them — and PRM try them one after the other, nearest
first, each with an equal share of the time left), or the nearest free solution to the
start (``"nearest"``), or the shortest plan over all free solutions (``"shortest"``, one
query per solution).

Failures are data: :class:`PipelineResult` carries a status and a message naming what went
wrong — ``"goal_unreachable"`` (IK has no solution), ``"goal_in_collision"`` (every solution
collides or is too close to an obstacle, the pairs listed), ``"start_unreachable"`` (a start
pose without IK solution), ``"start_in_collision"``, ``"no_path"`` (no plan within the time,
or a LOS walk that stopped, with its reason) — and whatever was found up to there.

Limits: joint velocity limits from the robot (its URDF), acceleration limits
:data:`ACCELERATION_PER_VELOCITY` × the velocity limits unless given.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._checks import as_array, frozen
from ..collision.scene import Scene, load_scene
from ..errors import InvalidArgumentError, PlanningError
from ..ik import IKResult, solve
from ..planning import JointSpace, MotionChecker, PlanResult, plan
from ..planning.plan import MAX_TIME_S, check_seed, takes_goal_sets
from ..pose import Pose
from ..robot.model import Robot
from .goals import GoalSolution, classify, outside_limits
from .trajectory import Trajectory, check_limits, time_parameterise

__all__ = [
    "ACCELERATION_PER_VELOCITY",
    "CHOICES",
    "SOLVERS",
    "STATUSES",
    "PipelineResult",
    "plan_to_pose",
]

ACCELERATION_PER_VELOCITY = 2.0  # [1/s] default acceleration limit = 2 × velocity limit
CHOICES = ("all", "nearest", "shortest")
STATUSES = (
    "solved",
    "goal_unreachable",
    "goal_in_collision",
    "start_unreachable",
    "start_in_collision",
    "no_path",
)
SOLVERS = ("sir", "opw")  # the IK solvers that list every solution


@dataclass(frozen=True)
class PipelineResult:
    """What :func:`plan_to_pose` found (see the module doc).

    Attributes:
        status: one of :data:`STATUSES`; ``message`` says what happened in a sentence.
        start: the start configuration (dof,); ``goal`` the target pose.
        ik: the goal's IK result; ``solutions``: each solution and what became of it
            (free, collision, too_close, outside_limits).
        chosen: the index in ``solutions`` of the goal the path reaches (-1: none).
        plan: the planning result (None before planning); ``trajectory`` the timed
            trajectory and ``tool_path`` (n, 3) the tool's positions along it [m].
        timings: seconds spent in "ik", "classify", "plan", "trajectory" and "total".
    """

    status: str
    message: str
    start: NDArray[np.float64]
    goal: Pose
    ik: IKResult | None
    solutions: tuple[GoalSolution, ...]
    chosen: int
    plan: PlanResult | None
    trajectory: Trajectory | None
    tool_path: NDArray[np.float64]
    choose: str
    planner: str
    timings: Mapping[str, float] = field(default_factory=dict)

    @property
    def solved(self) -> bool:
        return self.status == "solved"

    def counts(self) -> dict[str, int]:
        """How many goal solutions ended in each class."""
        out = {"free": 0, "collision": 0, "too_close": 0, "outside_limits": 0}
        for s in self.solutions:
            out[s.status] += 1
        return out

    def summary(self) -> str:
        """A few lines for a terminal."""
        c = self.counts()
        lines = [
            f"{self.status}: {self.message}",
            f"  IK solutions {len(self.solutions)}: {c['free']} free, {c['collision']} in "
            f"collision, {c['too_close']} too close, {c['outside_limits']} outside the limits",
        ]
        if self.plan is not None:
            lines.append(
                f"  plan ({self.planner}, goals: {self.choose}): {self.plan.status}, "
                f"{1e3 * self.plan.solve_time_s:.1f} ms (+ {1e3 * self.plan.simplify_time_s:.1f}"
                f" ms simplifying), length {self.plan.length:.3f}"
            )
        if self.trajectory is not None:
            peak = ", ".join(f"{v:.2f}" for v in self.trajectory.peak_velocities)
            lines.append(
                f"  trajectory ({self.trajectory.method}): {self.trajectory.duration:.3f} s, "
                f"peak joint speeds [{peak}] rad/s"
            )
        return "\n".join(lines)

    def to_json(self) -> dict[str, Any]:
        """The result as JSON-ready data (SI units, radians)."""
        traj = self.trajectory
        return {
            "status": self.status,
            "message": self.message,
            "start": self.start.tolist(),
            "goal": {
                "position": self.goal.position.tolist(),
                "quaternion_wxyz": self.goal.quaternion_wxyz.tolist(),
            },
            "solutions": [
                {
                    "q": s.q.tolist(),
                    "status": s.status,
                    "pair": list(s.pair) if s.pair else None,
                    "clearance_m": None if np.isnan(s.clearance) else s.clearance,
                    "label": s.label,
                }
                for s in self.solutions
            ],
            "chosen": self.chosen,
            "choose": self.choose,
            "planner": self.planner,
            "plan": None
            if self.plan is None
            else {
                "status": self.plan.status,
                "time_s": self.plan.time_s,
                "solve_time_s": self.plan.solve_time_s,
                "simplify_time_s": self.plan.simplify_time_s,
                "length": None if np.isnan(self.plan.length) else self.plan.length,
                "path": self.plan.path.tolist(),
                "goals_tried": self.plan.goals_tried,
            },
            "trajectory": None
            if traj is None
            else {
                "method": traj.method,
                "duration_s": traj.duration,
                "times": traj.times.tolist(),
                "positions": traj.positions.tolist(),
                "peak_velocities": traj.peak_velocities.tolist(),
                "velocity_limits": traj.velocity_limits.tolist(),
                "acceleration_limits": traj.acceleration_limits.tolist(),
            },
            "tool_path": self.tool_path.tolist(),
            "timings_s": dict(self.timings),
        }


def plan_to_pose(
    scene: Scene | str | Path,
    goal: Pose | ArrayLike,
    start: Pose | ArrayLike | None = None,
    *,
    ik: str = "sir",
    planner: str = "LOS+RRTConnect",
    choose: str = "all",
    seed: int = 0,
    time_limit: float = 5.0,
    weights: ArrayLike | None = None,
    velocity_limits: ArrayLike | None = None,
    acceleration_limits: ArrayLike | None = None,
    dt: float = 0.01,
    params: Mapping[str, Any] | None = None,
) -> PipelineResult:
    """Plan from ``start`` to the pose ``goal`` in ``scene`` (see the module doc).

    Args:
        scene: a :class:`~armplan.collision.scene.Scene` or a scene file.
        goal: a :class:`Pose` or a 4×4 matrix, or a point: (x, y) for the ``"xy"`` mask
            (planar arms), (x, y, z) for ``"position"`` (any orientation).
        start: a configuration (dof,) [rad], a Pose (its free IK solution nearest the robot's
            neutral configuration), or None (the neutral configuration).
        ik: the IK solver for every solution of the goal (``"sir"``; ``"opw"`` where the robot
            has OPW parameters).
        planner: a planner name (:func:`armplan.planning.registry.available_planners`).
        choose: ``"all"``, ``"nearest"`` or ``"shortest"`` (:data:`CHOICES`).
        time_limit: planning time [s] (for ``"shortest"``: per solution); a planner returns
            as soon as it has a path, so the limit costs time only when it fails.
        weights: per-joint weights (dof,) >= 0 of the joint distance ``"nearest"`` ranks by
            (circle joints the short way round).
        velocity_limits, acceleration_limits: (dof,) [rad/s], [rad/s²].
        dt: the trajectory's sample spacing [s] before any uniform slow-down.

    Raises:
        InvalidArgumentError (and its kinds) for bad arguments, before any work is done.
    """
    t_all = time.perf_counter()
    if choose not in CHOICES:
        raise InvalidArgumentError(f"choose must be one of {', '.join(CHOICES)}, got {choose!r}")
    if ik not in SOLVERS:
        raise InvalidArgumentError(
            f"ik must list every solution: one of {', '.join(SOLVERS)}, got {ik!r}"
        )
    check_seed(seed)
    sc = scene if isinstance(scene, Scene) else load_scene(scene)
    robot, world = sc.robot, sc.world
    vmax, amax = _limits(robot, velocity_limits, acceleration_limits)
    if not (np.isfinite(dt) and dt > 0):
        raise InvalidArgumentError(f"dt must be > 0 s, got {dt}")
    if not (np.isfinite(time_limit) and 0 < time_limit <= MAX_TIME_S):
        raise InvalidArgumentError(f"time_limit must be in (0, {MAX_TIME_S:g}] s, got {time_limit}")
    w = _weights(robot, weights)
    target, mask = _target(goal)
    if mask == "xy" and not _planar(robot):
        raise InvalidArgumentError(
            f"a goal point (x, y) is for planar arms; {robot.name!r} moves its tool in 3-D: "
            "give (x, y, z)"
        )
    timings: dict[str, float] = {}

    def result(status: str, message: str, **found: Any) -> PipelineResult:
        timings["total"] = time.perf_counter() - t_all
        values: dict[str, Any] = {
            "ik": None,
            "solutions": (),
            "chosen": -1,
            "plan": None,
            "trajectory": None,
            "tool_path": frozen(np.zeros((0, 3))),
        }
        values.update(found)
        return PipelineResult(
            status, message, q0, target, choose=choose, planner=planner, timings=timings, **values
        )

    t = time.perf_counter()
    q0, blocked_start = _start(world, start, ik, seed)
    if blocked_start is not None:
        status, message = blocked_start
        return result(status, message)
    answer = solve(robot, target, solver=ik, seed=seed, mask=mask)
    timings["ik"] = time.perf_counter() - t
    if not answer.success:
        return result(
            "goal_unreachable",
            f"IK ({ik}) finds no solution of the goal: {answer.status}, best residual "
            f"{answer.best_position_error:.3g} m, {answer.best_rotation_error:.3g} rad",
            ik=answer,
        )
    t = time.perf_counter()
    solutions = classify(world, answer.solutions, answer.labels)
    if mask == "pose":
        solutions += outside_limits(world, target)
    timings["classify"] = time.perf_counter() - t
    free = [i for i, s in enumerate(solutions) if s.status == "free"]
    if not free:
        return result(
            "goal_in_collision",
            f"every one of the goal's {len(answer)} IK solutions inside the limits is blocked: "
            f"{_blocked_summary(solutions)}",
            ik=answer,
            solutions=solutions,
        )
    goals = np.array([solutions[i].q for i in free])
    t = time.perf_counter()
    run = _planned(world, q0, goals, choose, planner, time_limit, seed, w, params)
    timings["plan"] = time.perf_counter() - t
    found = {"ik": answer, "solutions": solutions, "plan": run}
    if not run.solved:
        reason = run.exploration.get("reason")
        why = f"; the LOS walk stopped: {reason}" if reason else ""
        return result(
            "no_path",
            f"{planner} found no path to any of the {len(free)} free goal solution(s) within "
            f"{time_limit:g} s ({run.status}{why}; {_tried(run, len(free), time_limit)})",
            **found,
        )
    chosen = free[run.goal_index]
    t = time.perf_counter()
    checker = MotionChecker(world, JointSpace(robot))
    trajectory = time_parameterise(checker, run.path, vmax, amax, dt)
    tool = robot.fk_batch(trajectory.positions).position
    timings["trajectory"] = time.perf_counter() - t
    return result(
        "solved",
        f"reached IK solution #{chosen} of {len(solutions)} ({len(free)} free) with {planner}; "
        f"trajectory {trajectory.duration:.2f} s",
        chosen=chosen,
        trajectory=trajectory,
        tool_path=frozen(tool),
        **found,
    )


def _limits(
    robot, velocity_limits: ArrayLike | None, acceleration_limits: ArrayLike | None
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    if velocity_limits is None:
        v = np.asarray(robot.velocity_limits, dtype=np.float64)
        v = np.where(np.isfinite(v) & (v > 0), v, 1.0)  # a URDF without limits: 1 rad/s
    else:
        v = check_limits(velocity_limits, robot.dof, "velocity_limits")
    if acceleration_limits is None:
        return v, ACCELERATION_PER_VELOCITY * v
    return v, check_limits(acceleration_limits, robot.dof, "acceleration_limits")


def _weights(robot, weights: ArrayLike | None) -> NDArray[np.float64]:
    if weights is None:
        return np.ones(robot.dof)
    w = as_array(weights, (robot.dof,), "weights")
    if np.any(w < 0):
        raise InvalidArgumentError(f"weights must be >= 0, got {w.tolist()}")
    return w


def _tried(run: PlanResult, free: int, time_limit: float) -> str:
    """How a failed plan to ``free`` goals spent its time: all at once, or one after the
    other with a share each (planners that walk to one goal)."""
    if takes_goal_sets(run.planner):
        return "all goals at once"
    return (
        f"{run.goals_tried} of {free} goals tried one after the other, about "
        f"{time_limit / free:.3g} s each: a longer time limit gives each more"
    )


def _planar(robot: Robot) -> bool:
    """Whether ``robot``'s tool stays in the plane z = 0 (a planar arm, the point robot):
    checked at 16 random configurations (a spatial arm leaves the plane at almost all)."""
    rng = np.random.default_rng(0)
    heights = robot.fk_batch(robot.random_configurations(16, rng)).position[:, 2]
    return bool(np.all(np.abs(heights) < 1e-9))


def _target(goal: Pose | ArrayLike) -> tuple[Pose, str]:
    """The goal as a pose and the IK mask it implies (a point: its position only)."""
    if isinstance(goal, str):
        raise InvalidArgumentError(
            f"goal must be a Pose, a 4×4 matrix or a point, got the string {goal!r} (a scene's "
            "query: scene.robot.fk(scene.query(name).goal))"
        )
    if isinstance(goal, Pose):
        return goal, "pose"
    if np.shape(goal) == (4, 4):
        return Pose.from_matrix(goal), "pose"
    point = np.asarray(goal, dtype=np.float64).reshape(-1)
    if point.shape == (2,):
        return Pose.from_rpy([point[0], point[1], 0.0], [0.0, 0.0, 0.0]), "xy"
    if point.shape == (3,):
        return Pose.from_rpy(point, [0.0, 0.0, 0.0]), "position"
    raise InvalidArgumentError(
        f"goal must be a Pose, a 4×4 matrix or a point (x, y) or (x, y, z), got shape "
        f"{np.shape(goal)}"
    )


def _start(
    world, start: Pose | ArrayLike | None, ik: str, seed: int
) -> tuple[NDArray[np.float64], tuple[str, str] | None]:
    """The start configuration, and None or the (status, message) saying why it cannot be
    planned from (the configuration then is the one given, or the neutral one for a pose)."""
    robot = world.robot
    if isinstance(start, Pose):
        answer = solve(robot, start, solver=ik, seed=seed)
        if not answer.success:
            reason = f"the start pose has no IK solution ({answer.status})"
            return robot.neutral(), ("start_unreachable", reason)
        classes = classify(world, answer.solutions, answer.labels)
        free = [s.q for s in classes if s.status == "free"]
        if not free:
            blocked = f"every IK solution of the start pose is blocked: {_blocked_summary(classes)}"
            return robot.neutral(), ("start_in_collision", blocked)
        q = min(free, key=lambda s: float(np.linalg.norm(s - robot.neutral())))
    elif start is None:
        q = robot.neutral()
    else:
        q = robot.require_within_limits(start, "start")
    (verdict,) = classify(world, np.array([q]), ())
    if verdict.status != "free":
        return np.array(q, dtype=np.float64), (
            "start_in_collision",
            f"the start is {verdict.describe()}",
        )
    return np.array(q, dtype=np.float64), None


def _blocked_summary(solutions: tuple[GoalSolution, ...]) -> str:
    """What blocks the solutions, by kind and pair, most frequent first: a line, however many
    solutions there are."""
    counts: dict[str, int] = {}
    for s in solutions:
        if s.status in ("collision", "too_close") and s.pair is not None:
            kind = "collide" if s.status == "collision" else "too close"
            key = f"{s.pair[0]} against {s.pair[1]} ({kind})"
            counts[key] = counts.get(key, 0) + 1
    ranked = sorted(counts.items(), key=lambda item: -item[1])
    shown = ", ".join(f"{n}× {key}" for key, n in ranked[:4])
    more = f", and {len(ranked) - 4} more pairs" if len(ranked) > 4 else ""
    return shown + more


def _planned(
    world,
    q0: NDArray[np.float64],
    goals: NDArray[np.float64],
    choose: str,
    planner: str,
    time_limit: float,
    seed: int,
    weights: NDArray[np.float64],
    params: Mapping[str, Any] | None,
) -> PlanResult:
    """The plan to the free goals as ``choose`` says; ``goal_index`` indexes ``goals``."""

    def to(rows: NDArray[np.float64]) -> PlanResult:
        try:
            return plan(
                world,
                q0,
                rows,
                planner=planner,
                time_limit=time_limit,
                seed=seed,
                simplify=True,
                params=params,
            )
        except PlanningError as exc:  # never expected: every row was classified free
            raise PlanningError(f"planning to the free goal solutions failed: {exc}") from None

    if choose == "all":
        return to(goals)
    space = JointSpace(world.robot)
    gaps = np.array([space.difference(q0, g) for g in goals])
    distance = np.sqrt(((gaps**2) * weights).sum(axis=1))
    if choose == "nearest":
        i = int(np.argmin(distance))
        one = to(goals[i : i + 1])
        return _reindexed(one, i)
    best: PlanResult | None = None
    for i in np.argsort(distance):
        one = _reindexed(to(goals[i : i + 1]), int(i))
        better = one.solved and (best is None or not best.solved or one.length < best.length)
        if best is None or better:
            best = one
    assert best is not None
    return best


def _reindexed(result: PlanResult, index: int) -> PlanResult:
    return dataclasses.replace(result, goal_index=index if result.solved else -1)
