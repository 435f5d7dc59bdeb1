"""``armplan bench plan --vs roboplan``: armplan's ``plan()`` against roboplan's RRTConnect on
the same scenes, queries, seeds and time limit, every path of both re-checked by one
independent exact checker.

roboplan (``pip install roboplan``, Pinocchio and coal in C++) is the planner a user would
pick today for speed. It checks each edge at states ``collision_check_step_size`` apart (0.05
rad by default), so its paths may clip an obstacle between two states; armplan certifies every
motion whole. Per problem (a query of a scene file, or for a scene without queries ``pairs``
free start/goal pairs drawn from the seed) and per run seed:

* ``armplan``: ``plan(world, start, goal, planner="RRTConnect", seed=s, time_limit=T)``, timed
  around the whole call as users call it (after one untimed warm-up call per scene: numba's
  kernels load, or compile on a fresh install);
* ``roboplan`` at each step of ``steps`` (its default 0.05 rad and 0.005 rad): an ``RRT`` with
  ``rrt_connect`` on, ``max_planning_time`` T and ``max_nodes`` raised so that only the time
  ends a run, as for armplan (its other options at their defaults), built and run inside the
  timed call, seeded with ``setRngSeed(s)``.

roboplan sees armplan's world: the robot's URDF (and its package folders), armplan's locked
joints at armplan's values, each obstacle part as a roboplan box, sphere or cylinder at its
world placement, and collisions enabled between exactly the bodies armplan checks (a scene
with another obstacle kind is skipped, named). Every solved path of both is re-checked by coal
alone (no sphere kernel) at states no robot point moves more than ``recheck_mm`` apart
between (the sweep bound): the columns say how many paths collide. Ratios are of the median
whole-call times in the same run. roboplan is an optional extra
(``pip install 'armplan[roboplan]' (or '[bench]')``). Ctrl-C keeps the runs done.
"""

from __future__ import annotations

import itertools
import math
import re
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from ..collision import CollisionWorld, Scene, load_scene
from ..collision.scene import resolve_scene
from ..collision.world import OBSTACLE_PREFIX
from ..errors import InvalidArgumentError, MissingDependencyError
from ..planning import JointSpace, available_planners, plan
from ..planning.plan import MAX_TIME_S, check_seed
from ..robot.sweep import sweep_radii
from .report import Progress, format_table, percentile, run_metadata

__all__ = [
    "VS_SUITE",
    "PlanVsConfig",
    "format_plan_vs_report",
    "recheck",
    "roboplan_scene",
    "run_plan_vs_roboplan",
]

ROBOPLAN_STEPS = (0.05, 0.005)  # [rad] roboplan's default edge step, and one fine enough
MAX_NODES = 10**7  # roboplan's default of 1,000 nodes would end hard runs before the time
ARMPLAN = "armplan"
# the problems: the Panda among pyroboplan's obstacles (random pairs) and every query
# of the IRB 120's table, shelf, window and pick scenes
VS_SCENES = ("panda_pyroboplan", "irb120_table", "irb120_shelf", "irb120_opening", "irb120_pick")
VS_SUITE = tuple(f"examples/scenes/{name}.yaml" for name in VS_SCENES)


@dataclass(frozen=True)
class PlanVsConfig:
    """What a comparison runs: the scene files of ``suite`` (a folder or files), ``runs``
    seeds per problem, ``pairs`` random free start/goal pairs for a scene without queries,
    ``time_limit`` [s] per run for both, roboplan at each of ``steps`` [rad], the re-check at
    ``recheck_mm`` [mm] of robot motion."""

    suite: Sequence[str] = VS_SUITE
    planners: Sequence[str] = ("RRTC", "RRTConnect")
    runs: int = 3
    pairs: int = 30
    time_limit: float = 1.0
    seed: int = 0
    steps: Sequence[float] = ROBOPLAN_STEPS
    recheck_mm: float = 1.0

    def __post_init__(self) -> None:
        if self.runs < 1 or self.pairs < 1:
            raise InvalidArgumentError(
                f"runs and pairs must be >= 1, got {self.runs}, {self.pairs}"
            )
        if not (math.isfinite(self.time_limit) and self.time_limit > 0):
            raise InvalidArgumentError(f"time_limit must be > 0 s, got {self.time_limit}")
        if not self.steps or not all(math.isfinite(s) and s > 0 for s in self.steps):
            raise InvalidArgumentError(f"steps must be > 0 rad, got {list(self.steps)}")
        if not (math.isfinite(self.recheck_mm) and self.recheck_mm > 0):
            raise InvalidArgumentError(f"recheck_mm must be > 0, got {self.recheck_mm}")
        check_seed(self.seed)
        known = available_planners()
        unknown = [p for p in self.planners if p not in known]
        if not self.planners or unknown:
            raise InvalidArgumentError(
                f"planners must name armplan's planners, got {list(self.planners)}; "
                f"available: {', '.join(known)}"
            )
        if self.time_limit > MAX_TIME_S:
            raise InvalidArgumentError(
                f"time_limit must be in (0, {MAX_TIME_S:g}] s, got {self.time_limit}"
            )


def _roboplan() -> tuple[Any, Any]:
    try:
        import roboplan.core as core
        import roboplan.rrt as rrt
    except ImportError:
        raise MissingDependencyError(
            "the roboplan comparison needs roboplan: pip install 'armplan[roboplan]' (or '[bench]')"
        ) from None
    return core, rrt


def roboplan_scene(world: CollisionWorld) -> tuple[Any, list[str], NDArray[np.float64]]:
    """roboplan's Scene of ``world`` (see the module doc), the group's joint names (armplan's
    order) and the full joint vector that holds the locked joints at armplan's values.

    Raises:
        InvalidArgumentError: an obstacle part roboplan has no shape for, or a robot without
            a URDF file.
    """
    import coal

    core, _ = _roboplan()
    robot = world.robot
    settings = {"margin": world.margin, "inflation": world.inflation}
    if world.link_radius is not None:
        settings["link_radius"] = world.link_radius
    kept = {k: v for k, v in settings.items() if v}
    if kept:  # roboplan's coal checks the solids as they are
        raise InvalidArgumentError(
            f"roboplan checks the robot's solids as they are; this world sets {kept}: compare "
            "on a world without margin, inflation or link_radius"
        )
    if robot.urdf_path is None:
        raise InvalidArgumentError(f"robot {robot.name!r} has no URDF file for roboplan")
    dirs = [str(d) for d in robot.package_dirs]
    scene = core.Scene(robot.name, core.loadUrdfSceneDescription(str(robot.urdf_path), dirs))
    white = np.ones(4)
    geom, model = world.geometry, robot.model
    body: dict[int, str] = {}
    for gid, obj in enumerate(geom.geometryObjects):
        if not obj.name.startswith(OBSTACLE_PREFIX):
            body[gid] = model.frames[obj.parentFrame].name
            continue
        shape, M = obj.geometry, obj.placement
        T = np.asfortranarray(M.homogeneous)
        if isinstance(shape, coal.Box):
            scene.addBoxGeometry(obj.name, "universe", core.Box(*(2 * shape.halfSide)), T, white)
        elif isinstance(shape, coal.Sphere):
            scene.addSphereGeometry(obj.name, "universe", core.Sphere(shape.radius), T, white)
        elif isinstance(shape, coal.Cylinder):
            cylinder = core.Cylinder(shape.radius, 2 * shape.halfLength)
            scene.addCylinderGeometry(obj.name, "universe", cylinder, T, white)
        else:
            raise InvalidArgumentError(
                f"roboplan has no shape for obstacle part {obj.name!r} "
                f"({type(shape).__name__}); boxes, spheres and cylinders are compared"
            )
        body[gid] = obj.name
    checked = {frozenset((body[p.first], body[p.second])) for p in geom.collisionPairs}
    bodies = sorted(set(body.values()))
    every = [frozenset(p) for p in itertools.combinations(bodies, 2)]
    scene.setCollisions([tuple(sorted(p)) for p in every if p not in checked], False)
    scene.setCollisions([tuple(sorted(p)) for p in checked if len(p) == 2], True)
    names = list(robot.joint_names)
    scene.addGroup("arm", names)
    full = np.asarray(scene.getCurrentJointPositions(), dtype=float).copy()
    everyone = list(scene.getJointNames())
    whole = pin.buildModelFromXML(robot.urdf_xml)
    for name in robot.locked_joints:  # armplan holds them at 0 clipped into the limits
        if name in everyone and whole.existJointName(name):
            at = whole.joints[whole.getJointId(name)].idx_q
            lo, hi = whole.lowerPositionLimit[at], whole.upperPositionLimit[at]
            full[everyone.index(name)] = min(max(0.0, lo), hi)
    return scene, names, full


Problem = tuple[str, Scene, str, NDArray[np.float64], NDArray[np.float64]]


def _problems(config: PlanVsConfig) -> list[Problem]:
    """(scene label, scene, problem name, start, goal) for every problem of the suite."""
    out = []
    for entry in config.suite:
        path = resolve_scene(entry)
        files = (
            sorted(p for p in path.iterdir() if p.suffix.lower() in (".yaml", ".yml"))
            if path.is_dir()
            else [path]
        )
        for file in files:
            scene = load_scene(file)
            label = _family(Path(file))
            if scene.queries:
                for query in scene.queries:
                    out.append((label, scene, query.name, query.start, query.goal))
                continue
            rng = np.random.default_rng([config.seed, 7])
            free: list[NDArray[np.float64]] = []
            while len(free) < 2 * config.pairs:
                Q = scene.robot.random_configurations(4 * config.pairs, rng)
                free.extend(Q[~scene.world.in_collision_batch(Q)])
            for k in range(config.pairs):
                out.append((label, scene, f"pair{k}", free[2 * k], free[2 * k + 1]))
    if not out:
        raise InvalidArgumentError(f"no scene in {list(config.suite)}")
    return out


def _family(file: Path) -> str:
    """The group a scene file's problems are summarised in: ``<folder>/<family>`` for a
    family's problem file (``families/panda/bookshelf_07.yaml`` → ``panda/bookshelf``), else
    the file's stem."""
    match = re.fullmatch(r"(.+)_\d+", file.stem)
    return f"{file.parent.name}/{match.group(1)}" if match else file.stem


def recheck(world: CollisionWorld, path: NDArray[np.float64], step_m: float) -> bool:
    """Whether coal alone finds a collision on ``path`` (k, dof) at states no robot point moves
    more than ``step_m`` [m] apart between (the sweep bound; the short way round on circle
    joints): the independent re-check of both planners' paths."""
    space = JointSpace(world.robot)
    radii = sweep_radii(world.robot, world.geometry)
    rows = [path[:1]]
    for a, b in itertools.pairwise(path):
        sweep = float(np.abs(space.difference(a, b)) @ radii)
        rows.append(space.interpolate(a, b, max(1, math.ceil(sweep / step_m)))[1:])
    return bool(world.exact_in_collision_batch(np.vstack(rows)).any())


def run_plan_vs_roboplan(config: PlanVsConfig, progress: bool = False) -> dict[str, Any]:
    """Run the comparison (see the module doc) and return the JSON-ready record."""
    core, rrt = _roboplan()
    problems = _problems(config)
    mine = [f"{ARMPLAN} {p}" for p in config.planners]
    labels = [*mine, *(f"roboplan {s:g} rad" for s in config.steps)]
    rows: list[dict[str, Any]] = []
    skipped: dict[str, str] = {}
    built: dict[int, Any] = {}
    bar = Progress(len(problems) * config.runs, "bench plan vs roboplan", progress)
    interrupted = False
    step_m = 1e-3 * config.recheck_mm
    try:
        done = 0
        for label, scene, name, start, goal in problems:
            world = scene.world
            if label in skipped:  # a family shares its obstacle kinds
                done += config.runs
                continue
            if id(scene) not in built:
                try:
                    built[id(scene)] = roboplan_scene(world)
                except InvalidArgumentError as exc:
                    skipped[label] = str(exc)
                    done += config.runs
                    continue
                for planner in config.planners:  # untimed warm-up
                    plan(world, start, goal, planner=planner, time_limit=config.time_limit)
            rscene, names, full = built[id(scene)]
            for s in range(config.seed, config.seed + config.runs):
                for planner, who in zip(config.planners, mine, strict=True):
                    t0 = time.perf_counter()
                    result = plan(
                        world, start, goal, planner=planner, seed=s, time_limit=config.time_limit
                    )
                    wall = time.perf_counter() - t0
                    path = result.path if result.solved else None
                    rows.append(_row(label, name, s, who, wall, path, world, step_m))
                for step, who in zip(config.steps, labels[len(mine) :], strict=True):
                    rscene.setJointPositions(full)
                    t0 = time.perf_counter()
                    options = rrt.RRTOptions()
                    options.group_name = "arm"
                    options.rrt_connect = True
                    options.collision_check_step_size = step
                    options.max_planning_time = config.time_limit
                    options.max_nodes = MAX_NODES
                    planner = rrt.RRT(rscene, options)
                    planner.setRngSeed(s)
                    try:
                        out = planner.plan(
                            core.JointConfiguration(names, start),
                            core.JointConfiguration(names, goal),
                        )
                        found = np.asarray(out.positions, dtype=float) if out else None
                    except RuntimeError:  # roboplan raises when it finds nothing in time
                        found = None
                    wall = time.perf_counter() - t0
                    if found is not None and not len(found):
                        found = None
                    rows.append(_row(label, name, s, who, wall, found, world, step_m))
                done += 1
                bar.update(done)
    except KeyboardInterrupt:
        interrupted = True
    return {
        "benchmark": "plan_vs_roboplan",
        "inputs": {
            "suite": list(config.suite),
            "planners": list(config.planners),
            "runs": config.runs,
            "pairs": config.pairs,
            "time_limit_s": config.time_limit,
            "seed": config.seed,
            "roboplan_steps_rad": list(config.steps),
            "recheck_mm": config.recheck_mm,
            "roboplan_max_nodes": MAX_NODES,
        },
        "interrupted": interrupted,
        "skipped": skipped,
        "planners": labels,
        "runs": rows,
        "summary": _summary(rows, labels),
        **run_metadata(),
    }


def _row(
    scene: str, problem: str, seed: int, planner: str, wall: float,
    path: NDArray[np.float64] | None, world: CollisionWorld, step_m: float,
) -> dict[str, Any]:  # fmt: skip
    row = {"scene": scene, "problem": problem, "seed": seed, "planner": planner, "time_s": wall}
    if path is None:
        return {**row, "solved": False, "collides": None, "length": None}
    collides = recheck(world, path, step_m)
    return {
        **row,
        "solved": True,
        "collides": collides,
        "length": JointSpace(world.robot).length(path),
    }


def _summary(rows: list[dict[str, Any]], labels: list[str]) -> list[dict[str, Any]]:
    """Per scene and over all: per planner, runs, solved, median and p95 whole-call time,
    paths colliding on the re-check, median length; the ratio of armplan's first planner's
    median time to each other's."""
    out: list[dict[str, Any]] = []
    groups = [*sorted({r["scene"] for r in rows}), "all"]
    for group in groups:
        mine = [r for r in rows if group in ("all", r["scene"])]
        medians = {}
        for who in labels:
            runs = [r for r in mine if r["planner"] == who]
            if not runs:
                continue
            times = [r["time_s"] for r in runs]
            solved = [r for r in runs if r["solved"]]
            medians[who] = percentile(times, 50)
            out.append(
                {
                    "scene": group,
                    "planner": who,
                    "runs": len(runs),
                    "solved": len(solved),
                    "time_median_s": medians[who],
                    "time_p95_s": percentile(times, 95),
                    "colliding": sum(bool(r["collides"]) for r in solved),
                    "length_median": percentile([r["length"] for r in solved], 50)
                    if solved
                    else float("nan"),
                    "armplan_ratio": float("nan"),
                }
            )
        first = labels[0]  # armplan's first planner
        for row in out:
            if row["scene"] == group and first in medians and row["planner"] != first:
                row["armplan_ratio"] = medians[first] / row["time_median_s"]
    return out


def format_plan_vs_report(record: dict[str, Any]) -> str:
    """The comparison as a table: one row per scene and planner."""
    summary = record["summary"]
    if not summary:
        return "no run finished"
    header = [
        "scene", "planner", "solved", "median ms", "p95 ms", "colliding", "length",
        "armplan / it",
    ]  # fmt: skip
    table = [
        [
            r["scene"],
            r["planner"],
            f"{r['solved']}/{r['runs']}",
            f"{1e3 * r['time_median_s']:.1f}",
            f"{1e3 * r['time_p95_s']:.1f}",
            str(r["colliding"]),
            f"{r['length_median']:.2f}",
            "" if math.isnan(r["armplan_ratio"]) else f"{r['armplan_ratio']:.2f}",
        ]
        for r in summary
    ]
    inputs = record["inputs"]
    lines = [
        f"armplan plan() against roboplan RRTConnect: {inputs['runs']} seeds per problem, "
        f"{inputs['time_limit_s']:g} s each, whole-call times; 'colliding': paths coal finds "
        f"in collision at {inputs['recheck_mm']:g} mm of robot motion",
        format_table(table, header),
    ]
    lines += [f"skipped {k}: {v}" for k, v in record["skipped"].items()]
    return "\n".join(lines)
