"""Scene families in the spirit of MotionBenchMaker (Chamzas, Quintero-Peña, Kingston, Moll,
Kavraki, "MotionBenchMaker: A Tool to Generate and Benchmark Motion Planning Datasets", RA-L
2022): for a robot, a family is a parametric workspace (a table with objects, a bookshelf, a
cage, ...) and a problem is one draw of it, its obstacles jittered, its start and goal
configurations the IK solutions of grasp poses sampled in two regions of it.

Families (:data:`FAMILIES`), laid out for the Panda and scaled by the ratio of reaches for
another arm (the IRB 120: 0.68), thin walls kept 2 cm thick:

* ``table_pick``: a table with three cans; start above the table, goal a side grasp of a can;
* ``table_under_pick``: a higher table; start in front of it above its top, goal under it;
* ``bookshelf``: three boards, two sides and a back; start and goal in two different gaps;
* ``cage``: four posts and a roof over a floor plate; start outside above, goal inside;
* ``box``: an open box; start outside beside it, goal down inside it;
* ``window``: a wall with a window; start on the robot's side, goal through the window.

A draw moves the whole workspace by up to ±3 cm (scaled) in x and y, ±2 cm in z and turns it
by up to ±8° about the vertical; samples each grasp pose in its region (position uniform in a
box, approach direction the region's, turned about it uniformly); solves IK by damped least
squares from random seeds inside the limits (:func:`armplan.ik.solve`, ``clik``) until a
solution is free and more than a millimetre from contact (``require_free``); redraws the pose
when none is. Same robot, family, index and seed, same problem. :func:`write_family` writes
the problems as scene files (``<family>_<NN>.yaml``, one query each, radians), atomically.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .. import ik
from .._files import atomic_write_text
from ..collision import load_scene
from ..collision.scene import parse_scene
from ..errors import InvalidArgumentError, PlanningError
from ..planning import require_free
from ..pose import Pose
from ..robot import Robot, load_robot

__all__ = ["FAMILIES", "REACH_M", "draw_problem", "write_family"]

FAMILIES = ("table_pick", "table_under_pick", "bookshelf", "cage", "box", "window")
REACH_M = {"panda": 0.855, "irb120": 0.58}  # shoulder to wrist centre, fully stretched
WALL_M = 0.02  # [m] thin walls, boards and posts, for every robot
POSE_TRIES = 60  # grasp poses drawn per end before the draw fails
SEEDS_PER_POSE = 12  # IK seeds per grasp pose
CONTACT_CLEAR_M = 1e-3  # [m] an end this near contact is redrawn


@dataclass(frozen=True)
class Region:
    """Where a grasp pose is drawn: a box (centre, half sides) [m] in the workspace frame and
    the tool's approach direction there (its z axis)."""

    centre: tuple[float, float, float]
    half: tuple[float, float, float]
    approach: tuple[float, float, float]


def _box(name: str, size: Sequence[float], at: Sequence[float]) -> dict[str, Any]:
    return {"type": "box", "name": name, "size": list(size), "position": list(at)}


def _cylinder(name: str, radius: float, length: float, at: Sequence[float]) -> dict[str, Any]:
    return {
        "type": "cylinder",
        "name": name,
        "radius": radius,
        "length": length,
        "position": list(at),
    }


DOWN, FORWARD = (0.0, 0.0, -1.0), (1.0, 0.0, 0.0)


def _layout(family: str, rng: np.random.Generator) -> tuple[list[dict[str, Any]], Region, Region]:
    """The family's obstacles (Panda scale, workspace frame) and its start and goal regions."""
    w = WALL_M
    if family == "table_pick":
        top = 0.30
        cans = []
        for k in range(3):  # the one to grasp near the middle, the others to its sides
            x = rng.uniform(0.55, 0.72)
            y = rng.uniform(-0.08, 0.08) if k == 0 else (-1) ** k * rng.uniform(0.15, 0.3)
            cans.append(_cylinder(f"can_{k}", 0.03, 0.14, (x, y, top + 0.07)))
        goal_can = cans[0]["position"]
        obstacles = [_box("table", (0.5, 1.0, 0.04), (0.65, 0.0, top - 0.02)), *cans]
        start = Region((0.45, 0.0, top + 0.35), (0.1, 0.25, 0.08), DOWN)
        # the can's upper half: the hand's width clears the table whichever way it is turned
        goal = Region((goal_can[0] - 0.1, goal_can[1], top + 0.12), (0.01, 0.01, 0.02), FORWARD)
        return obstacles, start, goal
    if family == "table_under_pick":
        top, x = 0.62, 0.85
        obstacles = [
            _box("table", (0.5, 1.0, 0.04), (x, 0.0, top - 0.02)),
            _box("leg_left", (0.04, 0.04, top - 0.04), (x + 0.2, 0.45, (top - 0.04) / 2)),
            _box("leg_right", (0.04, 0.04, top - 0.04), (x + 0.2, -0.45, (top - 0.04) / 2)),
        ]
        start = Region((0.42, 0.0, top + 0.15), (0.06, 0.2, 0.03), DOWN)
        goal = Region((x - 0.2, 0.0, 0.25), (0.02, 0.2, 0.03), FORWARD)
        return obstacles, start, goal
    if family == "bookshelf":
        x, depth, width = 0.75, 0.3, 0.8
        boards = [0.15, 0.45, 0.75, 1.05]
        obstacles = [
            _box(f"board_{k}", (depth, width, w), (x, 0.0, z)) for k, z in enumerate(boards)
        ]
        obstacles += [
            _box("side_left", (depth, w, 0.92), (x, width / 2 + w / 2, 0.6)),
            _box("side_right", (depth, w, 0.92), (x, -width / 2 - w / 2, 0.6)),
            _box("back", (w, width, 0.92), (x + depth / 2 + w / 2, 0.0, 0.6)),
        ]
        gaps = rng.permutation(3)[:2]
        regions = [
            Region((x - 0.12, 0.0, (boards[g] + boards[g + 1]) / 2), (0.03, 0.25, 0.04), FORWARD)
            for g in gaps
        ]
        return obstacles, regions[0], regions[1]
    if family == "cage":
        x, half, height = 0.7, 0.17, 0.6
        obstacles = [_box("floor", (2 * half + 0.1, 2 * half + 0.1, 0.04), (x, 0.0, 0.1))]
        for k, (sx, sy) in enumerate(((1, 1), (1, -1), (-1, 1), (-1, -1))):
            at = (x + sx * half, sy * half, 0.12 + height / 2)
            obstacles.append(_box(f"post_{k}", (w, w, height), at))
        roof = (2 * half + 0.04, 2 * half + 0.04, w)
        obstacles.append(_box("roof", roof, (x, 0.0, 0.12 + height + w / 2)))
        start = Region((0.4, 0.0, 0.78), (0.05, 0.2, 0.03), DOWN)
        goal = Region((x - half + 0.1, 0.0, 0.4), (0.03, 0.05, 0.05), FORWARD)
        return obstacles, start, goal
    if family == "box":
        x, half, height = 0.55, 0.16, 0.22
        obstacles = [
            _box("bottom", (2 * half, 2 * half, w), (x, 0.0, w / 2)),
            _box("wall_near", (w, 2 * half, height), (x - half, 0.0, height / 2)),
            _box("wall_far", (w, 2 * half, height), (x + half, 0.0, height / 2)),
            _box("wall_left", (2 * half, w, height), (x, half, height / 2)),
            _box("wall_right", (2 * half, w, height), (x, -half, height / 2)),
        ]
        start = Region((0.35, -0.45, 0.45), (0.08, 0.08, 0.08), DOWN)
        goal = Region((x, 0.0, 0.11), (0.04, 0.04, 0.02), DOWN)
        return obstacles, start, goal
    if family == "window":
        x, z, side, wide, high = 0.6, 0.55, 0.26, 1.2, 1.2
        obstacles = [
            _box("wall_left", (w, (wide - side) / 2, high), (x, (wide + side) / 4, high / 2)),
            _box("wall_right", (w, (wide - side) / 2, high), (x, -(wide + side) / 4, high / 2)),
            _box("wall_below", (w, side, z - side / 2), (x, 0.0, (z - side / 2) / 2)),
            _box("wall_above", (w, side, high - z - side / 2), (x, 0.0, (high + z + side / 2) / 2)),
        ]
        start = Region((0.35, 0.0, 0.5), (0.06, 0.2, 0.1), FORWARD)
        goal = Region((x + 0.06, 0.0, z), (0.02, 0.04, 0.04), FORWARD)
        return obstacles, start, goal
    raise InvalidArgumentError(f"unknown scene family {family!r}; families: {', '.join(FAMILIES)}")


def _scaled(
    entry: dict[str, Any], s: float, turn: NDArray[np.float64], shift: NDArray[np.float64]
) -> dict[str, Any]:
    """A Panda-scale obstacle for another arm: positions and sizes by ``s`` (walls stay
    :data:`WALL_M`), then the draw's turn about z and shift; as a scene-file entry."""
    out = {k: v for k, v in entry.items() if k != "position"}
    if "size" in out:
        out["size"] = [round(max(WALL_M, v * s) if v > WALL_M else v, 6) for v in out["size"]]
    for key in ("radius", "length"):
        if key in out:
            out[key] = round(out[key] * s, 6)
    position = turn @ (s * np.asarray(entry["position"])) + shift
    yaw = math.degrees(math.atan2(turn[1, 0], turn[0, 0]))
    out["pose"] = {
        "position": [round(float(v), 6) for v in position],
        "rpy": [0.0, 0.0, round(yaw, 6)],
        "degrees": True,
    }
    return out


def _grasp(
    region: Region,
    s: float,
    turn: NDArray[np.float64],
    shift: NDArray[np.float64],
    rng: np.random.Generator,
) -> Pose:
    """A pose of the tool in ``region`` (Panda scale), its z axis along the approach turned
    with the workspace, turned about that axis uniformly."""
    local = np.asarray(region.centre) + rng.uniform(-1, 1, 3) * np.asarray(region.half)
    z = turn @ np.asarray(region.approach)
    helper = np.array([0.0, 0.0, 1.0]) if abs(z[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    spin = rng.uniform(-math.pi, math.pi)
    c, n = math.cos(spin), math.sin(spin)
    R = np.column_stack([c * x + n * y, -n * x + c * y, z])
    return Pose.from_rotation(turn @ (s * local) + shift, R)


def draw_problem(robot_name: str, family: str, index: int, seed: int = 0) -> dict[str, Any]:
    """Problem ``index`` of ``family`` for ``robot_name`` as scene-file data (see the module
    doc). Raises PlanningError when no free start or goal is found in
    :data:`POSE_TRIES` poses."""
    if robot_name not in REACH_M:
        raise InvalidArgumentError(
            f"no scene family layout for {robot_name!r}; robots: {', '.join(REACH_M)}"
        )
    rng = np.random.default_rng([seed, FAMILIES.index(family) if family in FAMILIES else 99, index])
    robot = load_robot(robot_name)
    s = REACH_M[robot_name] / REACH_M["panda"]
    layout, start_region, goal_region = _layout(family, rng)
    yaw = math.radians(rng.uniform(-8.0, 8.0))
    turn = np.array(
        [[math.cos(yaw), -math.sin(yaw), 0.0], [math.sin(yaw), math.cos(yaw), 0.0], [0.0, 0.0, 1.0]]
    )
    shift = s * np.array(
        [rng.uniform(-0.03, 0.03), rng.uniform(-0.03, 0.03), rng.uniform(-0.02, 0.02)]
    )
    obstacles = [_scaled(e, s, turn, shift) for e in layout]
    data: dict[str, Any] = {"robot": {"name": robot_name}, "obstacles": obstacles}
    world = parse_scene(data, f"{family} {index}").world
    ends = [
        _free_solution(robot, world, r, s, turn, shift, rng, end)
        for r, end in ((start_region, "start"), (goal_region, "goal"))
    ]
    data["queries"] = [
        {
            "name": f"{family}_{index:02d}",
            "start": [float(v) for v in ends[0]],
            "goal": [float(v) for v in ends[1]],
        }
    ]
    return data


def _free_solution(
    robot: Robot,
    world: Any,
    region: Region,
    s: float,
    turn: NDArray[np.float64],
    shift: NDArray[np.float64],
    rng: np.random.Generator,
    end: str,
) -> NDArray[np.float64]:
    for _ in range(POSE_TRIES):
        target = _grasp(region, s, turn, shift, rng)
        for q0 in robot.random_configurations(SEEDS_PER_POSE, rng):
            result = ik.solve(robot, target, solver="clik", q_current=q0, seed=rng)
            if not result.success:
                continue
            q = result.solutions[0]
            try:
                require_free(world, q, end)
            except PlanningError:
                continue
            if world.distance(q).distance > CONTACT_CLEAR_M:
                return q
    raise PlanningError(
        f"no free {end} configuration in {POSE_TRIES} grasp poses of the {robot.name}"
    )


def _yaml(data: dict[str, Any], robot_name: str, family: str, index: int, seed: int) -> str:
    """A scene file's text: a comment saying where it comes from, one line per obstacle."""
    import json

    lines = [
        f"# {family} problem {index} for the {robot_name} (armplan.bench.families, seed {seed}):",
        "# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.",
        f"robot: {json.dumps(data['robot'])}",
        "obstacles:",
        *(f"  - {json.dumps(e)}" for e in data["obstacles"]),
        "queries:",
        *(f"  - {json.dumps(q)}" for q in data["queries"]),
    ]
    return "\n".join(lines) + "\n"


def write_family(
    folder: str | Path, robot_name: str, family: str, n: int = 20, seed: int = 0
) -> list[Path]:
    """Problems 0..n-1 of ``family`` for ``robot_name`` as scene files in ``folder`` (made if
    missing), each written atomically and read back to check it loads with its query."""
    if n < 1:
        raise InvalidArgumentError(f"n must be >= 1, got {n}")
    out = Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for index in range(n):
        data = draw_problem(robot_name, family, index, seed)
        path = atomic_write_text(
            out / f"{family}_{index:02d}.yaml", _yaml(data, robot_name, family, index, seed)
        )
        scene = load_scene(path)
        for q, end in ((scene.queries[0].start, "start"), (scene.queries[0].goal, "goal")):
            require_free(scene.world, q, end)
        written.append(path)
    return written
