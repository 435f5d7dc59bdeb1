"""The pipeline's commands: ``armplan plan-pose`` (a pose → all IK solutions → a plan → a
timed trajectory) and ``armplan view`` (the scene, and a pipeline result, in meshcat)."""

from __future__ import annotations

import argparse
import time
from typing import Any

import numpy as np

from ._emit import JSON_ARG, JSON_OPTS, emit
from .errors import InvalidArgumentError, JointLimitError
from .pose import Pose

__all__ = ["CHOICES", "MAX_TIME_S", "PLAN_TIME_S", "add_commands", "time_s"]

# armplan.pipeline.CHOICES, written out: importing the pipeline (OMPL, TOPP-RA) here would
# add a second to every command's start (a test keeps the two equal)
CHOICES = ("all", "nearest", "shortest")
# plan_to_pose's default time limit [s] and armplan.planning.plan.MAX_TIME_S, written out
# likewise (a test keeps them equal)
PLAN_TIME_S = 5.0
MAX_TIME_S = 1e6


def time_s(text: str) -> float:
    """A planning time limit [s] on the command line: a number in (0, MAX_TIME_S]."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of seconds, got {text!r}") from None
    if not (np.isfinite(value) and 0 < value <= MAX_TIME_S):
        raise argparse.ArgumentTypeError(f"must be in (0, {MAX_TIME_S:g}] s, got {text}")
    return value


def _goal(args: argparse.Namespace, scene: Any) -> tuple[Any, Any]:
    """(goal, start) from ``--query`` or ``--goal-position``/orientation and ``--start``."""
    robot = scene.robot
    start = None
    if args.start is not None:
        values = np.asarray(args.start, dtype=np.float64)
        start = np.deg2rad(values) if args.degrees else values
    oriented = args.goal_quaternion is not None or args.goal_rpy is not None
    if args.query is not None:
        if args.goal_position is not None or oriented:
            raise InvalidArgumentError("give --query NAME or the goal's pose, not both")
        query = scene.query(args.query)
        return robot.fk(query.goal), query.start if start is None else start
    if args.goal_position is None:
        if oriented:
            raise InvalidArgumentError("an orientation needs --goal-position X Y Z")
        return None, start
    position = list(args.goal_position)
    given = [n for n in ("goal_quaternion", "goal_rpy") if getattr(args, n) is not None]
    if len(given) > 1:
        raise InvalidArgumentError("give one orientation: --goal-quaternion or --goal-rpy")
    if not given:  # a point: (x, y) for a planar arm, (x, y, z) otherwise
        if len(position) not in (2, 3):
            raise InvalidArgumentError(
                f"--goal-position takes X Y (planar arms) or X Y Z, got {len(position)} values"
            )
        return np.array(position), start
    if len(position) != 3:
        raise InvalidArgumentError("an oriented goal needs --goal-position X Y Z")
    if args.goal_quaternion is not None:
        return Pose.from_quaternion(position, args.goal_quaternion), start
    rpy = np.deg2rad(args.goal_rpy) if args.degrees else np.asarray(args.goal_rpy)
    return Pose.from_rpy(position, rpy), start


def cmd_plan_pose(args: argparse.Namespace) -> int:
    from .collision import load_scene
    from .pipeline import plan_to_pose

    scene = load_scene(args.scene)
    goal, start = _goal(args, scene)
    if goal is None:
        raise InvalidArgumentError("give the goal: --goal-position X Y Z [orientation], or --query")
    result = _hinted(
        plan_to_pose,
        args,
        scene,
        goal,
        start,
        ik=args.ik,
        planner=args.planner,
        choose=args.choose,
        seed=args.seed,
        time_limit=args.time,
    )
    written = _outputs(args, scene, result)
    record = result.to_json()
    record["files"] = written

    def text() -> None:
        print(result.summary())
        for path in written:
            print(f"wrote {path}")

    emit(args, record, text)
    return 0 if result.solved else 1


def cmd_view(args: argparse.Namespace) -> int:
    from .collision import load_scene
    from .viz import SceneView, view_result

    if args.time is not None and args.query is None and args.goal_position is None:
        raise InvalidArgumentError(
            "--time limits the plan to a goal, and none was given: add --query NAME or "
            "--goal-position X Y [Z], or drop --time"
        )
    scene = load_scene(args.scene)
    goal, start = _goal(args, scene)
    # SIGTERM and SIGHUP stop it as Ctrl-C does (armplan._signals): the meshcat server goes
    # with us (the with below)
    if goal is not None:
        from .pipeline import plan_to_pose

        limit = PLAN_TIME_S if args.time is None else args.time
        result = _hinted(plan_to_pose, args, scene, goal, start, seed=args.seed, time_limit=limit)
        print(result.summary())
        view = view_result(scene, result)
    else:
        view = SceneView(scene)
        if start is not None:
            view.show(start)
    with view:
        if args.html:
            print(f"wrote {view.save_html(args.html)}")
            return 0
        print(f"meshcat viewer: {view.url}  (Ctrl-C to stop)", flush=True)
        while True:  # the server lives as long as this process
            time.sleep(3600)


def _hinted(fn: Any, args: argparse.Namespace, *call: Any, **options: Any) -> Any:
    """``fn(*call, **options)``; a start outside the limits given in radians gets a hint."""
    try:
        return fn(*call, **options)
    except JointLimitError as exc:
        far = args.start is not None and max(abs(v) for v in args.start) > 2 * np.pi
        if far and not args.degrees:
            raise JointLimitError(f"{exc} (angles in degrees? add --degrees)") from None
        raise


def _outputs(args: argparse.Namespace, scene: Any, result: Any) -> list[str]:
    """The figure and viewer page asked for, written; their paths."""
    written = []
    if args.png:
        from .plots.pipeline import save_pipeline_figure

        written.append(str(save_pipeline_figure(scene, result, args.png)))
    if args.html:
        from .viz import view_result

        with view_result(scene, result) as view:
            written.append(str(view.save_html(args.html)))
    return written


def _goal_arguments(s: argparse.ArgumentParser, seed: Any) -> None:
    s.add_argument("--scene", required=True, help="scene file (.yaml/.yml/.json)")
    s.add_argument(
        "--goal-position",
        type=float,
        nargs="+",
        metavar="X",
        help="X Y Z [m] of the tool (X Y for a planar arm's point)",
    )
    s.add_argument("--goal-quaternion", type=float, nargs=4, metavar=("W", "X", "Y", "Z"))
    s.add_argument("--goal-rpy", type=float, nargs=3, metavar=("ROLL", "PITCH", "YAW"))
    s.add_argument(
        "--query", metavar="NAME", help="a query of the scene: its start, and its goal's pose"
    )
    s.add_argument(
        "--start",
        type=float,
        nargs="+",
        metavar="Q",
        help="start configuration (default: the query's start, else all joints at zero)",
    )
    s.add_argument("--degrees", action="store_true", help="angles in degrees")
    s.add_argument("--seed", type=seed, default=0)


def add_commands(sub: Any, seed: Any) -> None:
    """Add ``plan-pose`` and ``view`` to the CLI's subparsers."""
    s = sub.add_parser(
        "plan-pose", help="to a pose: every IK solution, the free ones, a plan, a trajectory"
    )
    _goal_arguments(s, seed)
    s.add_argument(
        "--ik", default="sir", choices=["sir", "opw"], help="IK solver listing every solution"
    )
    s.add_argument("--planner", default="LOS+RRTConnect", help="a planner (armplan plan)")
    s.add_argument(
        "--choose",
        default="all",
        choices=CHOICES,
        help="plan to every free IK solution at once (default), to the nearest, or to each "
        "and keep the shortest",
    )
    s.add_argument(
        "--time",
        type=time_s,
        default=PLAN_TIME_S,
        help=f"planning time [s] (a planner stops when it has a path; default {PLAN_TIME_S:g})",
    )
    s.add_argument(*JSON_ARG, **JSON_OPTS)
    s.add_argument("--html", metavar="FILE", help="write the viewer page (meshcat, offline)")
    s.add_argument("--png", metavar="FILE", help="write the figure (paths, joints over time)")
    s.set_defaults(func=cmd_plan_pose)

    s = sub.add_parser("view", help="the scene (and a plan to a pose) in the meshcat viewer")
    _goal_arguments(s, seed)
    s.add_argument("--html", metavar="FILE", help="write a self-contained page and exit")
    s.add_argument(
        "--time",
        type=time_s,
        help=f"planning time [s] of the plan to the goal (default {PLAN_TIME_S:g})",
    )
    s.set_defaults(func=cmd_view)
