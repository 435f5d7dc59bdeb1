"""The ``armplan`` command line (a leaf: it only calls the public API).

Every error of armplan's hierarchy, and every bad argument, ends the program with exit code 2
and one line on stderr: ``armplan: error: <what was wrong>``.
"""

from __future__ import annotations

import argparse
import ast
import math
import os
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any, NoReturn

import numpy as np

from . import _signals, ik
from ._emit import JSON_ARG, JSON_OPTS, emit
from .cli_pipeline import PLAN_TIME_S, add_commands, time_s
from .errors import ArmplanError, InvalidArgumentError, JointLimitError, QuaternionError
from .pose import Pose
from .robot import Robot, available_robots, load_robot

__all__ = ["main"]


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:  # one line, not usage + message
        self.exit(2, f"armplan: error: {message}\n")


def _angles(values: Sequence[float], degrees: bool) -> np.ndarray:
    arr = np.asarray(values, dtype=float)
    return np.deg2rad(arr) if degrees else arr


def _joints(values: Sequence[float], degrees: bool, robot: Robot, name: str) -> np.ndarray:
    """A configuration from the command line: with ``degrees`` the revolute joints are read
    in degrees (prismatic ones stay in metres)."""
    arr = robot.check_q(np.asarray(values, dtype=float), name)
    return np.where(robot.revolute, np.deg2rad(arr), arr) if degrees else arr


def _joints_in_limits(
    values: Sequence[float], degrees: bool, robot: Robot, name: str
) -> np.ndarray:
    """:func:`_joints`, inside the limits (the error in the units given)."""
    return robot.require_within_limits(_joints(values, degrees, robot, name), name, degrees=degrees)


def _target_pose(args: argparse.Namespace) -> Pose:
    given = [n for n in ("quaternion", "rpy", "euler") if getattr(args, n) is not None]
    if len(given) > 1:
        raise InvalidArgumentError(f"give one orientation, got --{' and --'.join(given)}")
    if args.quaternion is not None:
        try:
            return Pose.from_quaternion(args.position, args.quaternion, normalize=args.normalize)
        except QuaternionError as exc:
            raise QuaternionError(f"{exc} (--normalize)") from None
    if args.rpy is not None:
        return Pose.from_rpy(args.position, _angles(args.rpy, args.degrees))
    if args.euler is not None:
        return Pose.from_euler(args.position, _angles(args.euler, args.degrees), args.order)
    raise InvalidArgumentError(
        "an orientation is required: --quaternion W X Y Z, --rpy R P Y "
        "or --euler A B C [--order ZYX|ZYZ]; for a point alone, --mask position (or xy)"
    )


def _pose_json(pose: Pose) -> dict[str, Any]:
    return {
        "position": pose.position.tolist(),
        "quaternion_wxyz": pose.quaternion_wxyz.tolist(),
        "matrix": pose.matrix.tolist(),
    }


def _fmt_q(q: np.ndarray, degrees: bool, revolute: np.ndarray | None = None) -> str:
    """``q`` for people: in degrees with ``degrees``; prismatic joints (``revolute`` False)
    in metres, marked."""
    if revolute is not None and not revolute.any():
        return "[" + ", ".join(f"{v:.6f}" for v in q) + "] m"
    if revolute is not None and not revolute.all():
        shown = [
            f"{np.rad2deg(v) if degrees else v:.6f}" if r else f"{v:.6f} m"
            for v, r in zip(q, revolute, strict=True)
        ]
        return "[" + ", ".join(shown) + f"] ({'deg' if degrees else 'rad'} for revolute joints)"
    vals = np.rad2deg(q) if degrees else q
    unit = "deg" if degrees else "rad"
    return "[" + ", ".join(f"{v:.6f}" for v in vals) + f"] {unit}"


def cmd_robots(args: argparse.Namespace) -> int:
    robots = available_robots()

    def text() -> None:
        width = max(map(len, robots))
        for name, desc in robots.items():
            print(f"{name.ljust(width)}  {desc}")

    emit(args, robots, text)
    return 0


def cmd_families(args: argparse.Namespace) -> int:
    """Scene families as benchmark problems: one scene file per problem (see
    :mod:`armplan.bench.families`)."""
    from .bench.families import FAMILIES, write_family

    families = list(args.family or FAMILIES)
    unknown = [f for f in families if f not in FAMILIES]
    if unknown:
        raise InvalidArgumentError(f"unknown families {unknown}; families: {', '.join(FAMILIES)}")
    written: dict[str, list[str]] = {}
    for family in families:
        paths = write_family(Path(args.out), args.robot, family, args.n, args.seed)
        written[family] = [str(p) for p in paths]
        if not args.quiet:
            print(f"{family}: {len(paths)} problems", file=sys.stderr)
    record = {"robot": args.robot, "seed": args.seed, "out": args.out, "files": written}
    emit(
        args,
        record,
        lambda: print(f"wrote {sum(map(len, written.values()))} scene files to {args.out}"),
    )
    return 0


def cmd_spheres(args: argparse.Namespace) -> int:
    """The sphere model of a robot: balls and witnesses per collision geometry, the volume of
    each cover over its solid's, the totals."""
    from .collision.spheres import cover, cover_volume_ratio

    robot = _robot(args)
    rows = []
    for obj in robot.collision_model.geometryObjects:
        balls = cover(obj.geometry)
        rows.append(
            {
                "geometry": obj.name,
                "shape": type(obj.geometry).__name__,
                "balls": len(balls),
                "witnesses": len(balls.inner_radii),
                "largest_radius_m": float(balls.radii.max()),
                "volume_ratio": cover_volume_ratio(obj.geometry, balls, seed=args.seed),
            }
        )
    ratios = [r["volume_ratio"] for r in rows]
    record = {
        "robot": robot.name,
        "geometries": rows,
        "balls": sum(r["balls"] for r in rows),
        "median_volume_ratio": float(np.median(ratios)) if ratios else None,
    }

    def text() -> None:
        print(f"{robot.name}: {record['balls']} balls over {len(rows)} collision geometries")
        width = max((len(r["geometry"]) for r in rows), default=8)
        head = f"{'shape':16s} balls  witnesses  largest r [m]  cover/solid"
        print(f"  {'geometry'.ljust(width)}  {head}")
        for r in rows:
            print(
                f"  {r['geometry'].ljust(width)}  {r['shape']:16s} {r['balls']:5d}  "
                f"{r['witnesses']:9d}  {r['largest_radius_m']:13.4f}  {r['volume_ratio']:11.2f}"
            )
        if ratios:
            median = record["median_volume_ratio"]
            print(f"  median cover/solid volume {median:.2f} (a mesh's solid: its hull)")

    emit(args, record, text)
    return 0


def _robot(args: argparse.Namespace) -> Robot:
    return load_robot(args.robot, srdf=args.srdf)


def cmd_fk(args: argparse.Namespace) -> int:
    robot = _robot(args)
    q = _joints(args.q, args.degrees, robot, "--q")
    pose = robot.fk(q, frame=args.frame)  # first: a bad frame is the one line of an error
    try:  # FK takes any configuration; one outside the limits is worth a note
        robot.require_within_limits(q, "--q", degrees=args.degrees)
    except JointLimitError as exc:
        print(f"armplan: note: {exc}", file=sys.stderr)

    def text() -> None:
        frame = args.frame or robot.ee_frame
        print(f"{robot.name}: {frame} at q = {_fmt_q(q, args.degrees, robot.revolute)}")
        print(f"  position [m]            {np.array2string(pose.position, precision=9)}")
        print(f"  quaternion (w, x, y, z) {np.array2string(pose.quaternion_wxyz, precision=9)}")
        rpy = np.rad2deg(pose.rpy) if args.degrees else pose.rpy
        print(
            f"  rpy [{'deg' if args.degrees else 'rad'}]               "
            f"{np.array2string(rpy, precision=6)}"
        )

    emit(args, _pose_json(pose), text)
    return 0


def cmd_ik(args: argparse.Namespace) -> int:
    robot = _robot(args)
    oriented = any(getattr(args, n) is not None for n in ("quaternion", "rpy", "euler"))
    if args.mask in ("pose", None) or oriented:
        target = _target_pose(args)
    else:  # a point: no orientation to give
        target = Pose.from_rpy(args.position, [0.0, 0.0, 0.0])
    q_current = None if args.q_current is None else _angles(args.q_current, args.degrees)
    result = ik.solve(
        robot,
        target,
        solver=args.solver,
        q_current=q_current,
        seed=args.seed,
        frame=args.frame,
        mask=args.mask,
        **dict(args.option or []),
    )
    if args.png:
        from .plots import save_ik_figure

        path = save_ik_figure(robot, result, args.png)
        if args.json is not True:
            print(f"figure: {path}")
    record = {
        "status": result.status,
        "mask": result.mask,
        "solutions": result.solutions.tolist(),
        "position_errors": result.position_errors.tolist(),
        "rotation_errors": result.rotation_errors.tolist(),
        "time_s": result.stats.time_s,
        "iterations": result.stats.iterations,
        "best_position_error": None if result.success else result.best_position_error,
        "best_rotation_error": None if result.success else result.best_rotation_error,
        "labels": list(result.labels),
        "families": [
            {
                "joints": list(f.joints),
                "sign": f.sign,
                "value": None if math.isnan(f.value) else f.value,
                "description": f.description,
            }
            for f in result.families
        ],
    }

    def text() -> None:
        print(
            f"{robot.name}: IK ({args.solver}) {result.status}, {len(result)} solution(s), "
            f"{1e3 * result.stats.time_s:.2f} ms, {result.stats.iterations} "
            f"iteration{'' if result.stats.iterations == 1 else 's'}"
        )
        labels = result.labels or ("",) * len(result)
        for s, pe, re, label in zip(
            result.solutions, result.position_errors, result.rotation_errors, labels, strict=True
        ):
            print(f"  {_fmt_q(s, args.degrees)}  |dp| {pe:.2e} m  |dR| {re:.2e} rad  {label}")
        for family in result.families:
            print(f"  singular family: {family.description}, {len(family.members)} members shown")
        if not result.success and math.isfinite(result.best_position_error):
            print(
                f"  best residual: {result.best_position_error:.3e} m, "
                f"{result.best_rotation_error:.3e} rad"
            )
        elif not result.success:
            print(f"  best residual: none ({args.solver} has no nearest configuration)")

    emit(args, record, text)
    return 0 if result.success else 1


PLANNERS_DEFAULT = "RRTConnect,RRT,PRM,astar"


def _names(text: str) -> tuple[str, ...]:
    return tuple(p.strip() for p in text.split(",") if p.strip())


def _bench_out(args: argparse.Namespace, record: dict[str, Any], table: str) -> None:
    """A benchmark's result through :func:`~armplan._emit.emit`: its table as the text."""
    emit(args, record, lambda: print(table))


def cmd_bench(args: argparse.Namespace) -> int:
    from .bench.report import interrupt_once

    with interrupt_once():  # a second Ctrl-C must not cost the finished rows' JSON
        code = _bench(args)
    if code == _signals.status():
        # a new line first: the progress line (\r) may still be open
        print("\narmplan: interrupted; what had finished is reported above", file=sys.stderr)
    return code


def _bench(args: argparse.Namespace) -> int:
    from .bench import report

    if args.bench == "cspace":
        from .bench.cspace import CSpaceBenchConfig, format_cspace_report, run_cspace_benchmark

        record = run_cspace_benchmark(
            CSpaceBenchConfig(
                scene_dir=args.scene_dir or "",
                repeats=args.repeats,
                resolutions=tuple(args.resolutions),
            ),
            progress=not args.quiet,
        )
        _bench_out(args, record, format_cspace_report(record))
        return _signals.status() if record["interrupted"] else 0
    if args.bench == "plan" and args.vs:
        return _bench_plan_vs(args)
    if args.bench == "plan":
        from .bench.plan import PlanBenchConfig, format_plan_report, run_plan_benchmark

        vs_only = [f for f, v in (("--pairs", args.pairs), ("--recheck-mm", args.recheck_mm)) if v]
        if vs_only:
            raise InvalidArgumentError(f"{', '.join(vs_only)} go with --vs roboplan only")

        record = run_plan_benchmark(
            PlanBenchConfig(
                suite=args.suite or "examples/scenes",
                planners=_names(args.planners or PLANNERS_DEFAULT),
                runs=args.runs,
                time_limit=args.time,
                out=args.out,
                seed=args.seed,
                simplify=not args.no_simplify,
                plain_baseline=args.plain_baseline,
                validity=args.validity,
                resolution_deg=args.resolution,
                params=_grouped_params(args.param or []),
                workers=args.workers,
                dask=args.dask,
            ),
            progress=not args.quiet,
        )
        summary = report.write_json_atomic(Path(args.out) / "summary.json", record)
        emit(args, record, lambda: print(f"{format_plan_report(record)}\nwrote {summary}"))
        return _signals.status() if record["interrupted"] else 0
    if args.bench == "pipeline":
        from .bench.pipeline import (
            PipelineBenchConfig,
            format_pipeline_report,
            run_pipeline_benchmark,
        )

        record = run_pipeline_benchmark(
            PipelineBenchConfig(args.scene, args.n, args.seeds, args.seed, args.planner, args.time),
            progress=not args.quiet,
        )
        _bench_out(args, record, format_pipeline_report(record))
        return _signals.status() if record["interrupted"] else 0
    if args.bench == "collision":
        from .bench.collision import (
            CollisionBenchConfig,
            format_collision_report,
            run_collision_benchmark,
        )

        record = run_collision_benchmark(
            CollisionBenchConfig(
                scene_dir=args.scene_dir or "",
                scenes=tuple(args.scenes),
                n=args.n,
                self_rate_n=args.self_rate_n,
                repeats=args.repeats,
                threads=args.threads,
                seed=args.seed,
            ),
            progress=not args.quiet,
        )
        _bench_out(args, record, format_collision_report(record))
        return _signals.status() if record["interrupted"] else 0
    robot = _robot(args)
    if args.bench == "ik" and args.vs:
        from .bench.ik_vs import VsConfig, format_vs_report, run_vs_tracik

        if args.option or args.solver != "clik":
            raise InvalidArgumentError(
                "--vs tracik times SIR with its defaults against TRAC-IK: drop --solver and "
                "--option"
            )

        record = run_vs_tracik(
            robot, VsConfig(args.robot, args.n, args.seeds, args.seed), progress=not args.quiet
        )
        _bench_out(args, record, format_vs_report(record))
    elif args.bench == "ik":
        from .bench.ik import IKBenchConfig, format_ik_report, run_ik_benchmark

        record = run_ik_benchmark(
            robot,
            IKBenchConfig(
                args.robot,
                args.solver,
                args.n,
                args.seed,
                unreachable_n=args.unreachable_n,
                baseline_n=args.baseline_n,
                options=dict(args.option or []),
            ),
            progress=not args.quiet,
        )
        _bench_out(args, record, format_ik_report(record))
    else:
        from .bench.fk import FKBenchConfig, format_fk_report, run_fk_benchmark

        record = run_fk_benchmark(robot, FKBenchConfig(args.robot, args.n, args.repeats, args.seed))
        _bench_out(args, record, format_fk_report(record))
    return _signals.status() if record.get("interrupted") else 0


def _bench_plan_vs(args: argparse.Namespace) -> int:
    """``bench plan --vs roboplan``: armplan's plan() against roboplan's RRTConnect."""
    from .bench.plan_vs import VS_SUITE, PlanVsConfig, format_plan_vs_report, run_plan_vs_roboplan

    given = {
        "--no-simplify": args.no_simplify,
        "--plain-baseline": args.plain_baseline,
        "--validity": args.validity != "world",
        "--param": bool(args.param),
        "--workers": args.workers != 1,
        "--dask": args.dask is not None,
    }
    if any(given.values()):
        raise InvalidArgumentError(
            f"--vs roboplan runs armplan's plan() (unsimplified) against roboplan's RRTConnect: "
            f"drop {', '.join(k for k, v in given.items() if v)} (it takes --suite, --planners, "
            "--runs, --pairs, --time, --seed, --recheck-mm)"
        )
    config = PlanVsConfig(
        suite=(args.suite,) if args.suite else VS_SUITE,
        planners=_names(args.planners) if args.planners else PlanVsConfig.planners,
        runs=args.runs,
        pairs=args.pairs or 30,
        time_limit=args.time,
        seed=args.seed,
        recheck_mm=args.recheck_mm or 1.0,
    )
    record = run_plan_vs_roboplan(config, progress=not args.quiet)
    from .bench import report

    summary = report.write_json_atomic(Path(args.out) / "vs_roboplan.json", record)
    emit(args, record, lambda: print(f"{format_plan_vs_report(record)}\nwrote {summary}"))
    return _signals.status() if record["interrupted"] else 0


def cmd_cspace(args: argparse.Namespace) -> int:
    from .collision import CollisionWorld, load_scene
    from .cspace.scene_cspace import build_cspace, iou, reference_cspace

    scene = load_scene(args.scene)
    world = scene.world
    if args.link_radius is not None:
        world = CollisionWorld(
            scene.robot, scene.obstacles, scene.frames, link_radius=args.link_radius
        )
    result = build_cspace(scene, args.method, args.resolution, world)
    record: dict[str, Any] = {
        "scene": args.scene,
        "method": result.method,
        "shape": list(result.occupied.shape),
        "resolution_deg": args.resolution,
        "occupied_fraction": result.occupied_fraction,
        "time_s": result.time_s,
        "collision_checks": result.checks,
    }
    if args.compare:
        # the analytic grid is scored against the sampled one plus the cells of measure-zero
        # C-obstacles (points with zero-thickness links), which centre sampling cannot see
        if args.method == "analytic":
            reference = reference_cspace(scene, args.resolution, world)
            analytic, other_time = result.occupied, reference.sampled.time_s
        else:
            reference = reference_cspace(scene, args.resolution, world, sampled=result)
            other = build_cspace(scene, "analytic", args.resolution, world)
            analytic, other_time = other.occupied, other.time_s
        record["iou"] = iou(analytic, reference.occupied)
        record["other_time_s"] = other_time
        record["touched_cells"] = int(np.count_nonzero(reference.touched))
        record["touched_time_s"] = reference.touched_s
    if args.npy:
        _save_npy(args.npy, result.occupied)
    if args.png:
        from .plots.cspace import save_cspace_figure

        save_cspace_figure(
            scene, args.png, args.method, args.resolution, link_radius=args.link_radius
        )

    def text() -> None:
        print(
            f"{args.scene}: {result.method} C-space {result.occupied.shape} at "
            f"{args.resolution:g}°, {100 * result.occupied_fraction:.2f} % occupied, "
            f"{1e3 * result.time_s:.1f} ms, {result.checks} collision checks"
        )
        if args.compare:
            print(
                f"  IoU with the other method: {record['iou']:.4f} "
                f"({1e3 * record['other_time_s']:.1f} ms)"
            )

    emit(args, record, text)
    return 0


def _length_unit(robot: Robot) -> str:
    if robot.revolute.all():
        return "rad"
    return "m" if not robot.revolute.any() else "(rad and m)"


GRID_PLANNERS = ("astar", "ucs", "bfs", "greedy")  # armplan.planners' grid searches
_CLI_NAMES = (  # what plan()'s messages call an argument, and the option that sets it
    ("time_limit", "--time"),
    ("validity='world'", "--validity world"),
    ("validity='grid'", "--validity grid"),
    ("use resolution_deg", "use --resolution"),
    ("a finer resolution_deg", "a finer --resolution"),
    ("resolution_deg must", "--resolution (resolution_deg) must"),
)


def _cli_names(message: str) -> str:
    for api, option in _CLI_NAMES:
        message = message.replace(api, option)
    return message


def cmd_plan(args: argparse.Namespace) -> int:
    from .collision import load_scene
    from .planning import plan

    scene = load_scene(args.scene)
    if args.png:
        from .plots.planning import figure_unsupported

        why = figure_unsupported(scene.robot)
        if why is not None:
            raise InvalidArgumentError(f"--png: {why}")
    if args.query is not None:
        if args.start is not None or args.goal is not None:
            raise InvalidArgumentError("give --query NAME or --start and --goal, not both")
        query = scene.query(args.query)
        start, goal = query.start, query.goal
    elif args.start is None or args.goal is None:
        raise InvalidArgumentError("give --start Q... and --goal Q..., or --query NAME")
    else:
        start = _joints_in_limits(args.start, args.degrees, scene.robot, "--start")
        goal = _joints_in_limits(args.goal, args.degrees, scene.robot, "--goal")
    params = dict(args.param or [])
    resolution = 1.0 if args.resolution is None else args.resolution
    if args.resolution is not None:  # the grid it sets: the grid planners' or the validity's
        if args.planner in GRID_PLANNERS:
            if "resolution_deg" in params and params["resolution_deg"] != args.resolution:
                raise InvalidArgumentError(
                    "give the grid once: --resolution or --param resolution_deg, not both"
                )
            params["resolution_deg"] = args.resolution
        elif args.validity != "grid":
            raise InvalidArgumentError(
                "--resolution sets the grid of the grid planners "
                f"({', '.join(GRID_PLANNERS)}) and of --validity grid; {args.planner} with "
                "--validity world has none"
            )
    try:
        result = plan(
            scene.world,
            start,
            goal,
            planner=args.planner,
            time_limit=args.time,
            seed=args.seed,
            simplify=args.simplify,
            params=params,
            validity=args.validity,
            resolution_deg=resolution,
        )
    except ArmplanError as exc:  # named by the command's options, not the API's arguments
        raise type(exc)(_cli_names(str(exc))) from None
    if args.png:
        from .plots.planning import save_plan_figure

        figure = save_plan_figure(scene, {result.planner: result}, args.png, start, goal)
        if args.json is not True:
            print(f"figure: {figure}")
    record = {
        "solved": result.solved,
        "status": result.status,
        "planner": result.planner,
        "path": result.path.tolist(),
        "length": result.length if result.solved else None,
        "time_s": result.time_s,
        "solve_time_s": result.solve_time_s,
        "simplify_time_s": result.simplify_time_s,
        "revalidate_time_s": result.revalidate_time_s,
        "explored": result.explored,
        "collision_checks": {
            "states": result.states_checked,
            "motions": result.motions_checked,
            "configurations": result.configurations_checked,
            "revalidation": result.revalidation_checks,
        },
    }
    if "stop" in result.exploration:  # a LOS walk: why it ended
        record["los"] = {k: result.exploration[k] for k in ("stop", "reason")}

    def text() -> None:
        print(
            f"{args.scene}: {result.planner} {result.status} in {1e3 * result.time_s:.1f} ms "
            f"(solve {1e3 * result.solve_time_s:.1f}"
            + (f", simplify {1e3 * result.simplify_time_s:.1f}" if result.simplified else "")
            + f", re-check {1e3 * result.revalidate_time_s:.1f}), "
            f"{len(result.path)} states, length {result.length:.4f} {_length_unit(scene.robot)}, "
            f"{result.configurations_checked} configurations checked, {result.explored} "
            "states explored"
        )
        if "los" in record:
            print(f"  LOS walk: {record['los']['stop']} ({record['los']['reason']})")
        for q in result.path:
            print(f"  {_fmt_q(q, args.degrees, scene.robot.revolute)}")

    emit(args, record, text)
    return 0 if result.solved else 1


def _save_npy(path: str, grid: np.ndarray) -> None:
    from ._files import atomic_write

    atomic_write(path, lambda tmp: np.save(tmp, grid), ".npy")


def cmd_demo(args: argparse.Namespace) -> int:
    from .demo import run_demo

    print(run_demo(seed=args.seed, out=args.out, time_limit=args.time))
    return 0


def _solver_option(text: str) -> tuple[str, object]:
    """``NAME=VALUE`` with VALUE a Python literal; ``a,b`` is read as a tuple."""
    name, sep, value = text.partition("=")
    if not sep or not name.isidentifier():
        raise argparse.ArgumentTypeError(f"expected NAME=VALUE, got {text!r}")
    literal = value
    if "," in value and not value.startswith(("(", "[")):
        literal = f"({value})" if value.endswith(",") else f"({value},)"
    try:
        return name, ast.literal_eval(literal)
    except (ValueError, SyntaxError):
        return name, value  # a plain string, e.g. resampling=multinomial


def _planner_param(text: str) -> tuple[str, str, object]:
    """``PLANNER:NAME=VALUE`` (e.g. ``LOS:step=0.2``)."""
    planner, sep, rest = text.partition(":")
    if not sep or not planner:
        raise argparse.ArgumentTypeError(f"expected PLANNER:NAME=VALUE, got {text!r}")
    name, value = _solver_option(rest)
    return planner, name, value


def _grouped_params(items: list[tuple[str, str, object]]) -> dict[str, dict[str, object]]:
    out: dict[str, dict[str, object]] = {}
    for planner, name, value in items:
        out.setdefault(planner, {})[name] = value
    return out


def _positive_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not (np.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"must be > 0, got {text}")
    return value


def _seed(text: str) -> int:
    """A seed: a whole number in [0, 2**31) (OMPL's and numpy's common range)."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a whole number, got {text!r}") from None
    if not 0 <= value < 2**31:
        raise argparse.ArgumentTypeError(f"must be in [0, 2**31), got {value}")
    return value


def _positive(text: str) -> int:
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be >= 1, got {value}")
    return value


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(
        prog="armplan",
        description="Kinematics and motion planning for manipulators. "
        "SI units (m, rad) unless --degrees; quaternions are (w, x, y, z).",
    )
    p.add_argument("--debug", action="store_true", help="show the traceback of an internal error")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    s = sub.add_parser("robots", help="list the robots load_robot knows by name")
    s.add_argument(*JSON_ARG, **JSON_OPTS)
    s.set_defaults(func=cmd_robots)

    s = sub.add_parser("families", help="scene families as benchmark problems (scene files)")
    s.add_argument("--robot", default="panda", choices=["panda", "irb120"])
    s.add_argument("--family", action="append", help="one of the families (repeat; default all)")
    s.add_argument("--n", type=_positive, default=20, help="problems per family")
    s.add_argument("--seed", type=_seed, default=0)
    s.add_argument("--out", required=True, help="folder for the scene files")
    s.add_argument("--quiet", action="store_true", help="no progress on stderr")
    s.add_argument(*JSON_ARG, **JSON_OPTS)
    s.set_defaults(func=cmd_families)

    s = sub.add_parser("spheres", help="a robot's sphere model: balls per geometry, volume")
    s.add_argument("--robot", default="irb120", help="name, URDF path (default irb120)")
    s.add_argument("--srdf", help="SRDF with the robot's disabled collision pairs")
    s.add_argument("--seed", type=_seed, default=0, help="seed of the volume estimate")
    s.add_argument(*JSON_ARG, **JSON_OPTS)
    s.set_defaults(func=cmd_spheres)

    s = sub.add_parser("fk", help="forward kinematics of one configuration")
    s.add_argument("--robot", default="irb120", help="name, URDF path (default irb120)")
    s.add_argument("--q", type=float, nargs="+", required=True, help="joint values")
    s.add_argument("--frame", help="frame (default: the end effector)")
    s.add_argument("--degrees", action="store_true", help="angles in and out in degrees")
    s.add_argument(*JSON_ARG, **JSON_OPTS)
    s.set_defaults(func=cmd_fk)

    s.add_argument("--srdf", help="SRDF with the robot's disabled collision pairs")
    s.set_defaults(func=cmd_fk)

    s = sub.add_parser("ik", help="inverse kinematics of one pose")
    s.add_argument("--robot", default="irb120")
    s.add_argument("--srdf", help="SRDF with the robot's disabled collision pairs")
    s.add_argument("--solver", default="clik", choices=ik.available_solvers())
    s.add_argument("--position", type=float, nargs=3, required=True, metavar=("X", "Y", "Z"))
    s.add_argument("--quaternion", type=float, nargs=4, metavar=("W", "X", "Y", "Z"))
    s.add_argument("--normalize", action="store_true", help="rescale a non-unit quaternion")
    s.add_argument("--rpy", type=float, nargs=3, metavar=("ROLL", "PITCH", "YAW"))
    s.add_argument("--euler", type=float, nargs=3, metavar=("A", "B", "C"))
    s.add_argument("--order", default="ZYX", choices=["ZYX", "ZYZ"])
    s.add_argument(
        "--mask",
        default="pose",
        choices=list(ik.MASKS),
        help="what must be reached: the pose, or only the position (any orientation; no "
        "orientation needed), or x and y (a planar arm)",
    )
    s.add_argument("--q-current", type=float, nargs="+", help="current configuration")
    s.add_argument("--frame", help="frame the target is for (default: the end effector)")
    s.add_argument("--seed", type=_seed, default=0)
    s.add_argument(
        "--option",
        type=_solver_option,
        action="append",
        metavar="NAME=VALUE",
        help="solver option, e.g. kappa=0.5 or schedule=10, for SIR (repeat); the options "
        "are those of the solver's Options class",
    )
    s.add_argument("--degrees", action="store_true")
    s.add_argument(*JSON_ARG, **JSON_OPTS)
    s.add_argument("--png", metavar="FILE", help="save a figure: ghost arms (+ SIR uncertainty)")
    s.set_defaults(func=cmd_ik)

    s = sub.add_parser("bench", help="benchmarks: print a table, optionally write JSON")
    bsub = s.add_subparsers(dest="bench", required=True, parser_class=_Parser)
    b = bsub.add_parser("ik", help="IK on random reachable targets")
    b.add_argument("--solver", default="clik", choices=[*ik.available_solvers(), "all"])
    b.add_argument("--n", type=_positive, default=1000)
    b.add_argument(
        "--unreachable-n",
        type=_positive,
        default=100,
        help="with --solver all: poses just outside the workspace",
    )
    b.add_argument(
        "--baseline-n",
        type=_positive,
        default=50,
        help="with --solver all: poses for SIR's attempt-1 baseline",
    )
    b.add_argument(
        "--option",
        type=_solver_option,
        action="append",
        metavar="NAME=VALUE",
        help="solver option for the measured solver, e.g. kappa=0.3 or schedule=8,3 (repeat)",
    )
    b.add_argument(
        "--vs",
        choices=["tracik"],
        help="SIR against TRAC-IK's seeded solves, pose by pose (pip install 'armplan[bench]')",
    )
    b.add_argument("--seeds", type=_positive, default=20, help="with --vs: TRAC-IK solves per pose")
    b = bsub.add_parser("fk", help="FK per call and batched, vs raw Pinocchio")
    b.add_argument("--n", type=_positive, default=10_000)
    b.add_argument("--repeats", type=_positive, default=7)
    for b in list(bsub.choices.values()):
        b.add_argument("--robot", default="irb120")
        b.add_argument("--srdf", help="SRDF with the robot's disabled collision pairs")
        b.add_argument("--seed", type=_seed, default=0)
        b.add_argument(*JSON_ARG, **JSON_OPTS)
        b.add_argument("--quiet", action="store_true", help="no progress on stderr")
        b.set_defaults(func=cmd_bench)
    b = bsub.add_parser("cspace", help="analytic vs sampled C-spaces, thick links, check rates")
    b.add_argument("--scene-dir", help="folder of the figure scenes (default examples/scenes)")
    b.add_argument("--repeats", type=_positive, default=5)
    b.add_argument("--resolutions", type=float, nargs="+", default=[1.0, 0.5])
    b.add_argument(*JSON_ARG, **JSON_OPTS)
    b.add_argument("--quiet", action="store_true", help="no progress on stderr")
    b.set_defaults(func=cmd_bench)

    b = bsub.add_parser(
        "collision", help="collision checks per second and verdicts, vs raw Pinocchio"
    )
    p_b = bsub.add_parser(
        "pipeline", help="plan to a pose: the whole free IK set vs the nearest IK solution"
    )
    p_b.add_argument("--scene", default="examples/scenes/irb120_pick.yaml")
    p_b.add_argument("--n", type=_positive, default=100, help="random reachable goal poses")
    p_b.add_argument("--seeds", type=_positive, default=20, help="seeds for the scene's query")
    p_b.add_argument("--planner", default="LOS+RRTConnect")
    p_b.add_argument("--time", type=_positive_float, default=5.0, help="planning time [s]")
    p_b.add_argument("--seed", type=_seed, default=0)
    p_b.add_argument(*JSON_ARG, **JSON_OPTS)
    p_b.add_argument("--quiet", action="store_true", help="no progress on stderr")
    p_b.set_defaults(func=cmd_bench)
    b.add_argument("--scene-dir", help="folder of the scenes (default examples/scenes)")
    b.add_argument(
        "--scenes", nargs="+", default=["irb120_boxes", "panda_pyroboplan"], metavar="NAME"
    )
    b.add_argument("--n", type=_positive, default=2000, help="configurations per scene")
    b.add_argument(
        "--self-rate-n", type=_positive, default=10_000, help="IRB 120 self-collision sample"
    )
    b.add_argument("--repeats", type=_positive, default=3)
    b.add_argument("--threads", type=_positive, default=2)
    b.add_argument("--seed", type=_seed, default=0)
    b.add_argument(*JSON_ARG, **JSON_OPTS)
    b.add_argument("--quiet", action="store_true", help="no progress on stderr")
    b.set_defaults(func=cmd_bench)

    b = bsub.add_parser("plan", help="planners on every query of a suite (OMPL Benchmark)")
    b.add_argument(
        "--suite",
        help="folder of scene files, or one (default: examples/scenes; with --vs, the Panda "
        "and IRB 120 scenes)",
    )
    b.add_argument(
        "--planners",
        help=f"comma-separated (default {PLANNERS_DEFAULT}; with --vs, armplan's: RRTC,RRTConnect)",
    )
    b.add_argument("--runs", type=_positive, default=10, help="runs (with --vs: seeds) a problem")
    b.add_argument(
        "--vs",
        choices=["roboplan"],
        help="armplan's plan() against roboplan's RRTConnect, whole calls, paths re-checked",
    )
    b.add_argument(
        "--pairs",
        type=_positive,
        help="with --vs: random start/goal pairs for a scene without queries (default 30)",
    )
    b.add_argument(
        "--recheck-mm", type=_positive_float, help="with --vs: re-check spacing [mm] (default 1)"
    )
    b.add_argument("--time", type=_positive_float, default=1.0, help="time limit per run [s]")
    b.add_argument(
        "--out",
        default="out/bench/plan",
        help="folder for logs/, plan.db, summary.json (with --vs: vs_roboplan.json)",
    )
    b.add_argument("--seed", type=_seed, default=0)
    b.add_argument("--no-simplify", action="store_true", help="do not simplify the paths")
    b.add_argument(
        "--plain-baseline",
        action="store_true",
        help="also plain OMPL RRTConnect with a raw-Pinocchio Python callback (ratio column)",
    )
    b.add_argument(
        "--validity",
        default="world",
        choices=["world", "grid"],
        help="check with the collision world (default) or look up on the conservative C-space "
        "grid where the robot has 2-3 joints",
    )
    b.add_argument("--resolution", type=_positive_float, default=1.0, metavar="DEG")
    b.add_argument(
        "--param",
        type=_planner_param,
        action="append",
        metavar="PLANNER:NAME=VALUE",
        help="a planner's parameter, e.g. RRTConnect:range=0.5 (repeat)",
    )
    b.add_argument("--workers", type=_positive, default=1, help="problems in N processes")
    b.add_argument(
        "--dask", metavar="ADDRESS", help="send problems to a dask.distributed scheduler"
    )
    b.add_argument("--quiet", action="store_true", help="no progress on stderr")
    b.add_argument(*JSON_ARG, **JSON_OPTS)
    b.set_defaults(func=cmd_bench)

    s = sub.add_parser("cspace", help="the C-space of a planar 2R scene (analytic or sampled)")
    s.add_argument("--scene", required=True, help="scene file (.yaml/.yml/.json)")
    s.add_argument("--method", default="analytic", choices=["analytic", "sampled"])
    s.add_argument("--resolution", type=float, default=1.0, metavar="DEG")
    s.add_argument(
        "--link-radius",
        type=float,
        metavar="R",
        help="thick links [m] (analytic: obstacles grown by R)",
    )
    s.add_argument(
        "--compare",
        action="store_true",
        help="also build the other method: IoU of the analytic grid with the sampled one plus "
        "the cells of point obstacles' curves (zero-thickness links), found with coal",
    )
    s.add_argument("--png", metavar="FILE", help="workspace | C-space figure")
    s.add_argument("--npy", metavar="FILE", help="boolean grid [i1, i2]")
    s.add_argument(*JSON_ARG, **JSON_OPTS)
    s.set_defaults(func=cmd_cspace)

    s = sub.add_parser("plan", help="a collision-free path between two configurations")
    s.add_argument("--scene", required=True, help="scene file (.yaml/.yml/.json)")
    s.add_argument(
        "--planner",
        default="RRTConnect",
        help="RRTC (RRTConnect compiled with armplan's kernel), the LOS family (LOS, LOSnD, "
        "LOS*, LOS+RRTConnect), astar, ucs, bfs, greedy (grid search, 2-3 joints) or an OMPL "
        "planner: RRTConnect (default), RRT, PRM, PRMstar, RRTstar, BITstar, KPIECE1, ...",
    )
    s.add_argument("--start", type=float, nargs="+", metavar="Q")
    s.add_argument("--goal", type=float, nargs="+", metavar="Q")
    s.add_argument("--query", metavar="NAME", help="a query of the scene file instead")
    s.add_argument("--time", type=_positive_float, default=1.0, help="time limit [s]")
    s.add_argument("--seed", type=_seed, default=0)
    s.add_argument("--simplify", action="store_true", help="simplify the path (OMPL)")
    s.add_argument(
        "--param",
        type=_solver_option,
        action="append",
        metavar="NAME=VALUE",
        help="planner parameter, e.g. range=0.3 (repeat)",
    )
    s.add_argument("--degrees", action="store_true", help="configurations in degrees")
    s.add_argument(
        "--validity",
        default="world",
        choices=["world", "grid"],
        help="check states and motions with the collision world (default) or look them up "
        "on the conservative C-space grid (2-3 joints)",
    )
    s.add_argument(
        "--resolution",
        type=_positive_float,
        default=None,
        metavar="DEG",
        help="grid cells [deg] of the grid planners and of --validity grid (default 1)",
    )
    s.add_argument(
        "--png",
        metavar="FILE",
        help="the path on the map (point robot) or the C-space (2R arm), with what the planner "
        "explored (A*'s cells, LOS's sight lines)",
    )
    s.add_argument(*JSON_ARG, **JSON_OPTS)
    s.set_defaults(func=cmd_plan)

    add_commands(sub, _seed)

    s = sub.add_parser(
        "demo", help="plan to a pose on built-in scenes: a 2R arm, the IRB 120 past a crate"
    )
    s.add_argument("--seed", type=_seed, default=0)
    s.add_argument("--out", default="out/demo", help="folder for the figures and pages")
    s.add_argument(
        "--time",
        type=time_s,
        default=PLAN_TIME_S,
        help=f"planning time [s] of each plan (default {PLAN_TIME_S:g})",
    )
    s.set_defaults(func=cmd_demo)
    return p


INTERNAL_ERROR = 3  # exit status of an unexpected exception (a bug: please report it)
OUTPUT_FILES = ("json", "png", "npy", "html")  # options naming a file a command writes
OUTPUT_FOLDERS = ("out",)  # options naming a folder a command writes into


def _outputs_writable(args: argparse.Namespace) -> None:
    """Every output file and folder of the command checked before any work (a read-only
    folder, a folder given as the file, a FIFO nobody reads, two outputs on one path, a file
    inside the folder a benchmark fills): a benchmark no longer runs for minutes to fail, or
    to overwrite its own database, at the end."""
    from ._files import require_writable

    files: dict[Path, str] = {}
    for dest in OUTPUT_FILES:
        value = getattr(args, dest, None)
        if isinstance(value, str):  # --json alone is True (print), not a file
            if not value:
                raise InvalidArgumentError(f"--{dest} is empty; give a file name")
            path = require_writable(value, f"--{dest}").resolve()
            if dest == "png":  # a figure: its format by the extension
                from .plots._mpl import figure_format

                figure_format(value, f"--{dest}")
            if path.exists() and not path.is_file():
                continue  # a device or a FIFO: written through, by as many as like
            if path in files:
                raise InvalidArgumentError(
                    f"--{dest} and --{files[path]} are the same file {value!r}; give two"
                )
            files[path] = dest
    for dest in OUTPUT_FOLDERS:
        value = getattr(args, dest, None)
        if not isinstance(value, str):
            continue
        if not value:
            raise InvalidArgumentError(f"--{dest} is empty; give a folder")
        if Path(value).exists() and not Path(value).is_dir():
            raise InvalidArgumentError(f"--{dest} {value!r} is a file; give a folder")
        folder = require_writable(Path(value) / "summary.json", f"--{dest} {value!r}: a file in it")
        for path, name in files.items():
            if path.is_relative_to(folder.parent.resolve()):
                raise InvalidArgumentError(
                    f"--{name} {str(path)!r} is inside --{dest} {value!r}, which the command "
                    "fills (its database, logs and summary); give a path outside it"
                )


def _compiling() -> tuple[Any, ...]:
    """The commands whose first run compiles kernels (planning, IK, the pipeline)."""
    from .cli_pipeline import cmd_plan_pose, cmd_view

    return (cmd_plan, cmd_demo, cmd_bench, cmd_ik, cmd_plan_pose, cmd_view, cmd_cspace)


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``armplan`` command.

    Exit status: 0 done, 1 not solved, 2 bad input (one line ``armplan: error: ...``), 3 an
    internal error (one line naming the exception; ``--debug`` shows the traceback), 130
    interrupted (143 by SIGTERM, 129 by SIGHUP: both stop a command as Ctrl-C does), 141 the
    output pipe closed."""
    args = build_parser().parse_args(argv)
    _signals.install()
    try:
        _outputs_writable(args)
        if getattr(args, "func", None) in _compiling():  # a first run compiles, and says so
            from ._compile import prepare

            prepare()
        return int(args.func(args))
    except ArmplanError as exc:
        print(f"armplan: error: {' '.join(str(exc).split())}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("armplan: interrupted", file=sys.stderr)
        return _signals.status()
    except BrokenPipeError:  # the reader went away (| head): stop quietly, as cat does
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141
    except MemoryError:  # an input too large for this machine that no check caught first
        print(
            "armplan: error: not enough memory for this input (smaller sizes: --n, "
            "--resolution, the schedule)",
            file=sys.stderr,
        )
        return 2
    except OSError as exc:  # the system refused a read or a write: a full disk, a folder, ...
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"armplan: error: {where}{exc.strerror or exc}", file=sys.stderr)
        return 2
    except Exception as exc:
        if args.debug:
            raise
        detail = " ".join(str(exc).split())[:300]
        print(
            f"armplan: internal error: {type(exc).__name__}: {detail} "
            "(a bug; rerun with --debug for the traceback)",
            file=sys.stderr,
        )
        return INTERNAL_ERROR
    finally:
        from ._files import release_held

        release_held()  # the FIFOs checked but not written (the command failed first)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
