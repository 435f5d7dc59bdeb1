"""Scene files: a robot, named frames and obstacles, in YAML or JSON.

::

    robot: {name: planar2r, l1: 1.0, l2: 0.8, link_radius: 0.0}   # or {name: irb120},
                                                # {urdf: f, srdf: g} (paths beside the scene)
    frames:
      camera: {position: [0.5, -1.0, 1.2], rpy: [3.14159, 0, 0]}  # base←camera
    obstacles:
      - {type: point, position: [1.5, 0.2]}
      - {type: segment, points: [[0.2, 1.1], [0.9, 1.3]]}
      - {type: polygon, vertices: [[1.0, -0.6], [1.4, -0.6], [1.2, -0.2]]}
      - {type: box, size: [0.2, 0.2, 0.2], pose: {position: [0.1, 0.1, 1.2]}, frame: camera}
    allowed_collisions: [[panda_link0, ground]]   # pairs never checked (links, obstacles)
    queries: [{name: q1, start: [0, 0], goal: [90, 45], degrees: true}]  # see .queries

Obstacle types: point, segment, polygon (simple; non-convex ones are triangulated), box, sphere,
cylinder, capsule, convex_mesh. A pose is ``{position: [x, y, z]}`` plus at most one of
``quaternion_wxyz``, ``rpy`` or ``matrix`` (4×4), with ``degrees: true`` for angles in degrees.
Planar arms take their link lengths as ``l1, l2[, l3]`` or ``lengths: [...]``, a ``link_radius``
[m] (0 = segments) and optional joint ``limits: [[lower, upper], ...]`` [rad, or degrees with
``degrees: true``; ±π by default]; other robots may take ``inflation`` [m]. The point robot of
the thesis's maps is ``robot: {name: point2d, bounds: [[xmin, xmax], [ymin, ymax]], radius:
0}``. A URDF robot also takes ``package_dirs: [folders]`` (for ``package://`` meshes),
``locked_joints: [names]`` (held fixed; ``[]`` unlocks a named robot's default locks) and
``ee_frame``. Relative ``urdf``/``srdf``/``package_dirs`` paths are read from the scene file's
folder. An obstacle
overlapping a geometry fixed to the world (the base on a table it sinks into) is an error unless
the pair is in ``allowed_collisions``. Errors name the file, the entry and the field.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .._files import read_capped
from ..errors import ArmplanError, CollisionSetupError
from ..pose import Pose
from ..robot.loaders import load_robot
from ..robot.model import Robot
from .obstacles import (
    Box,
    Capsule,
    ConvexMesh,
    Cylinder,
    Obstacle,
    Point,
    Polygon,
    Segment,
    Sphere,
)
from .queries import Query, parse_queries
from .world import CollisionWorld

__all__ = [
    "MAX_SCENE_VALUES",
    "OBSTACLE_TYPES",
    "Scene",
    "SceneError",
    "expanded_size",
    "load_scene",
    "parse_scene",
    "scene_data",
]

PLANAR = {"planar2r": 2, "planar3r": 3}
POINT2D_KEYS = ("name", "bounds", "radius")
PLANAR_KEYS = ("name", "lengths", "link_radius", "limits", "degrees")  # and l1, l2[, l3]
URDF_ROBOT_KEYS = (
    "name",
    "urdf",
    "srdf",
    "package_dirs",
    "locked_joints",
    "ee_frame",
    "link_radius",
    "inflation",
)
TOP_LEVEL_KEYS = ("robot", "frames", "obstacles", "allowed_collisions", "queries")


class SceneError(ArmplanError, ValueError):
    """A scene file is unreadable or malformed (the message names file, entry and field)."""


@dataclass(frozen=True)
class Scene:
    """A loaded scene: the robot, its collision world and what it was built from."""

    robot: Robot
    world: CollisionWorld
    obstacles: tuple[Obstacle, ...]
    frames: Mapping[str, Pose]
    link_radius: float | None
    source: str
    queries: tuple[Query, ...] = ()

    def query(self, name: str) -> Query:
        """The query ``name``; SceneError lists the scene's queries."""
        for q in self.queries:
            if q.name == name:
                return q
        names = ", ".join(q.name for q in self.queries) or "none"
        raise SceneError(f"{self.source}: no query {name!r}; queries: {names}")


def _only(spec: Mapping, valid: tuple[str, ...], source: str, where: str, what: str) -> None:
    """Every key of ``spec`` is one of ``valid`` (a misspelt key must not be ignored)."""
    unknown = sorted(str(k) for k in set(spec) - set(valid))
    if unknown:
        raise _fail(
            source, where, f"unknown field(s) {unknown} for {what}; valid: {', '.join(valid)}"
        )


def _flag(spec: Mapping, key: str, source: str, where: str) -> bool:
    """``spec[key]`` as a YAML boolean (absent: False); ``"no"`` or 1 is an error, not True."""
    value = spec.get(key, False)
    if not isinstance(value, bool):
        raise _fail(source, f"{where}.{key}", f"must be true or false, got {value!r}")
    return value


def _fail(source: str, where: str, message: str) -> SceneError:
    return SceneError(f"{source}: {where}: {message}")


MAX_ANGLE = 1000.0  # [rad or deg] an rpy angle beyond this is a slip, not an orientation


def _pose(spec: Any, source: str, where: str) -> Pose:
    if spec is None:
        return Pose.identity()
    if not isinstance(spec, Mapping):
        raise _fail(source, where, f"a pose must be a mapping, got {type(spec).__name__}")
    unknown = set(spec) - {"position", "quaternion_wxyz", "rpy", "matrix", "degrees"}
    if unknown:
        raise _fail(
            source,
            where,
            f"unknown pose field(s) {sorted(unknown)}; valid: position, "
            "quaternion_wxyz, rpy, matrix, degrees",
        )
    orientations = [k for k in ("quaternion_wxyz", "rpy", "matrix") if k in spec]
    if len(orientations) > 1:
        raise _fail(source, where, f"give one orientation, got {orientations}")
    if "matrix" in spec and "position" in spec:
        raise _fail(
            source, where, "give position or matrix, not both (the matrix holds the position)"
        )
    degrees = _flag(spec, "degrees", source, where)
    if degrees and "rpy" not in spec:
        raise _fail(source, f"{where}.degrees", "applies to rpy angles only; there are none here")
    for field in ("position", "quaternion_wxyz", "rpy", "matrix"):
        if field in spec and not _numbers_only(spec[field]):
            raise _fail(source, f"{where}.{field}", f"must be numbers, got {spec[field]!r}")
    try:
        if "matrix" in spec:
            return Pose.from_matrix(spec["matrix"])
        position = spec.get("position", [0.0, 0.0, 0.0])
        if not isinstance(position, list | tuple) or len(position) not in (2, 3):
            raise _fail(source, f"{where}.position", f"needs 2 or 3 numbers, got {position!r}")
        if len(position) == 2:
            position = [*position, 0.0]
        if "quaternion_wxyz" in spec:
            return Pose.from_quaternion(position, spec["quaternion_wxyz"])
        rpy = np.asarray(spec.get("rpy", [0.0, 0.0, 0.0]), dtype=float)
        if rpy.shape != (3,) or not np.all(np.abs(rpy) <= MAX_ANGLE):
            raise _fail(
                source,
                f"{where}.rpy",
                f"needs 3 angles within ±{MAX_ANGLE:g} (rad, or degrees), got {spec['rpy']!r}",
            )
        return Pose.from_rpy(position, np.deg2rad(rpy) if degrees else rpy)
    except SceneError:
        raise
    except (ArmplanError, TypeError, ValueError) as exc:
        raise _fail(source, where, str(exc)) from None


def _numbers_only(value: Any) -> bool:
    """Whether ``value`` is a number or nested lists of numbers (no booleans, no strings)."""
    if isinstance(value, bool):
        return False
    if isinstance(value, int | float):
        return True
    if isinstance(value, list | tuple):
        return all(_numbers_only(v) for v in value)
    return False


def _number(
    entry: Mapping[str, Any], key: str, source: str, where: str, default: float | None = None
) -> float:
    if key not in entry:
        if default is None:
            raise _fail(source, where, f"missing field '{key}'")
        return default
    value = entry[key]
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise _fail(source, f"{where}.{key}", f"must be a finite number, got {value!r}")
    return float(value)


OBSTACLE_TYPES: dict[str, tuple[type[Obstacle], tuple[str, ...]]] = {
    "point": (Point, ("position",)),
    "segment": (Segment, ("points",)),
    "polygon": (Polygon, ("vertices", "height")),
    "box": (Box, ("size",)),
    "sphere": (Sphere, ("radius",)),
    "cylinder": (Cylinder, ("radius", "length")),
    "capsule": (Capsule, ("radius", "length")),
    "convex_mesh": (ConvexMesh, ("vertices",)),
}
_COMMON = ("type", "pose", "frame", "name")


def _obstacle(entry: Any, index: int, frames: Mapping[str, Pose], source: str) -> Obstacle:
    where = f"obstacles[{index}]"
    if not isinstance(entry, Mapping):
        raise _fail(source, where, f"an obstacle must be a mapping, got {type(entry).__name__}")
    kind = entry.get("type")
    if not isinstance(kind, str) or kind not in OBSTACLE_TYPES:
        raise _fail(
            source,
            f"{where}.type",
            f"unknown obstacle type {kind!r}; valid: {', '.join(OBSTACLE_TYPES)}",
        )
    cls, fields = OBSTACLE_TYPES[kind]
    unknown = set(entry) - set(fields) - set(_COMMON)
    if unknown:
        raise _fail(
            source,
            where,
            f"unknown field(s) {sorted(unknown)} for a {kind}; valid: "
            f"{', '.join((*fields, *_COMMON[1:]))}",
        )
    required = [f for f in fields if f != "height"]
    missing = [f for f in required if f not in entry]
    if missing:
        raise _fail(source, where, f"a {kind} needs field(s) {missing}")
    frame = entry.get("frame", "base")
    if not isinstance(frame, str) or frame not in frames:
        raise _fail(
            source, f"{where}.frame", f"unknown frame {frame!r}; frames: {', '.join(frames)}"
        )
    for field in fields:
        if field in entry and not _numbers_only(entry[field]):
            raise _fail(source, f"{where}.{field}", f"must be numbers, got {entry[field]!r}")
    name = entry.get("name", f"{kind}{index}")
    if not isinstance(name, str) or not name:
        raise _fail(source, f"{where}.name", f"must be a non-empty string, got {name!r}")
    kwargs: dict[str, Any] = {k: entry[k] for k in fields if k in entry}
    if "size" in kwargs:
        kwargs["size"] = (
            tuple(kwargs["size"]) if isinstance(kwargs["size"], list) else kwargs["size"]
        )
    try:
        return cls(
            pose=_pose(entry.get("pose"), source, f"{where}.pose"),
            frame=frame,
            name=name,
            **kwargs,
        )
    except SceneError:
        raise
    except (ArmplanError, TypeError, ValueError) as exc:
        field = next((f for f in fields if f in str(exc)), kind)
        raise _fail(source, f"{where}.{field}", str(exc)) from None


def _relative(value: Any, folder: Path | None, source: str, where: str) -> str:
    if not isinstance(value, str):
        raise _fail(source, where, f"must be a file path, got {value!r}")
    path = Path(value).expanduser()
    if folder is not None and not path.is_absolute() and not value.lstrip().startswith("<"):
        beside = folder / path
        if beside.exists():
            return str(beside)
    return value


def _names(spec: Mapping[str, Any], key: str, source: str) -> list[str]:
    """``spec[key]`` as a list of strings (absent: empty); SceneError naming the field else."""
    value = spec.get(key, [])
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise _fail(source, f"robot.{key}", f"must be a list of names, got {value!r}")
    return list(value)


def _robot(spec: Any, source: str, folder: Path | None) -> tuple[Robot, float | None, float]:
    if not isinstance(spec, Mapping) or not ({"name", "urdf"} & set(spec)):
        raise _fail(source, "robot", "needs a mapping with 'name' (or 'urdf')")
    name = str(spec.get("name", "")).lower()
    radius = spec.get("link_radius")
    if name == "point2d":
        unknown = sorted(set(spec) - set(POINT2D_KEYS))
        if unknown:
            raise _fail(
                source, "robot", f"unknown field(s) {unknown}; valid: {', '.join(POINT2D_KEYS)}"
            )
        if "bounds" not in spec:
            raise _fail(source, "robot", "point2d needs 'bounds: [[xmin, xmax], [ymin, ymax]]'")
        point_radius = _number(spec, "radius", source, "robot", 0.0)
        if point_radius < 0:
            raise _fail(source, "robot.radius", f"must be >= 0 m, got {point_radius}")
        try:
            robot = Robot.point2d(spec["bounds"], point_radius)
        except ArmplanError as exc:
            raise _fail(source, "robot.bounds", str(exc)) from None
        return robot, point_radius, 0.0
    if name in PLANAR:
        n = PLANAR[name]
        _only(spec, (*PLANAR_KEYS, *(f"l{i + 1}" for i in range(n))), source, "robot", name)
        if "lengths" in spec:
            raw_lengths = spec["lengths"]
            if not (
                isinstance(raw_lengths, list)
                and len(raw_lengths) == n
                and _numbers_only(raw_lengths)
                and all(math.isfinite(v) for v in raw_lengths)
            ):
                raise _fail(
                    source, "robot.lengths", f"needs {n} finite numbers, got {raw_lengths!r}"
                )
            lengths = [float(v) for v in raw_lengths]
        else:
            defaults = (1.0, 0.8, 0.5)
            lengths = [_number(spec, f"l{i + 1}", source, "robot", defaults[i]) for i in range(n)]
        if len(lengths) != n:
            raise _fail(
                source, "robot.lengths", f"{name} needs {n} link lengths, got {len(lengths)}"
            )
        planar_radius = _number(spec, "link_radius", source, "robot", 0.0)
        limits: list[tuple[float, float]] | None = None
        if spec.get("limits") is not None:
            try:
                pairs = np.asarray(spec["limits"], dtype=float).reshape(n, 2)
            except (TypeError, ValueError):
                raise _fail(
                    source,
                    "robot.limits",
                    f"needs {n} [lower, upper] pairs, got {spec['limits']!r}",
                ) from None
            if _flag(spec, "degrees", source, "robot"):
                pairs = np.radians(pairs)
            limits = [(float(lo), float(hi)) for lo, hi in pairs]
        try:
            robot = Robot.planar(lengths, planar_radius, name=name, limits=limits)
        except ArmplanError as exc:
            raise _fail(source, "robot", str(exc)) from None
        return robot, planar_radius, 0.0
    _only(spec, URDF_ROBOT_KEYS, source, "robot", name or "a URDF robot")
    target = (
        _relative(spec["urdf"], folder, source, "robot.urdf") if "urdf" in spec else spec["name"]
    )
    srdf = _relative(spec["srdf"], folder, source, "robot.srdf") if "srdf" in spec else None
    package_dirs = [
        _relative(d, folder, source, f"robot.package_dirs[{i}]")
        for i, d in enumerate(_names(spec, "package_dirs", source))
    ]
    locked = _names(spec, "locked_joints", source) if "locked_joints" in spec else None
    ee_frame = spec.get("ee_frame")
    if ee_frame is not None and not isinstance(ee_frame, str):
        raise _fail(source, "robot.ee_frame", f"must be a frame name, got {ee_frame!r}")
    try:
        robot = load_robot(
            target, srdf=srdf, package_dirs=package_dirs, locked_joints=locked, ee_frame=ee_frame
        )
    except ArmplanError as exc:
        raise _fail(source, "robot", str(exc)) from None
    extra_radius: float | None = None
    if radius is not None:
        extra_radius = _number(spec, "link_radius", source, "robot")
    return robot, extra_radius, _number(spec, "inflation", source, "robot", 0.0)


def _allowed(raw: Any, source: str) -> list[tuple[str, str]]:
    if raw is None:
        return []
    if not isinstance(raw, list) or not all(
        isinstance(p, list) and len(p) == 2 and all(isinstance(n, str) for n in p) for p in raw
    ):
        raise _fail(
            source, "allowed_collisions", f"must be a list of [name, name] pairs, got {raw!r}"
        )
    return [(a, b) for a, b in raw]


MAX_SCENE_VALUES = 2_000_000  # values a scene may hold once YAML's aliases are expanded


def expanded_size(data: Any, cap: int = MAX_SCENE_VALUES) -> int:
    """How many values ``data`` (parsed YAML/JSON: mappings, lists, scalars) holds once every
    shared part is counted each time it appears (what YAML's aliases expand to), counted in
    time linear in the distinct parts; stops counting past ``cap``."""
    sizes: dict[int, int] = {}

    def size(value: Any) -> int:
        if isinstance(value, Mapping):
            children: Any = [*value.keys(), *value.values()]
        elif isinstance(value, list | tuple):
            children = value
        else:
            return 1
        key = id(value)
        if key in sizes:
            return sizes[key]
        sizes[key] = cap + 1  # a cycle (a YAML alias inside itself) counts as too many
        total = 1
        for child in children:
            total += size(child)
            if total > cap:
                break
        sizes[key] = min(total, cap + 1)
        return sizes[key]

    import sys

    limit = sys.getrecursionlimit()
    sys.setrecursionlimit(max(limit, 10_000))
    try:
        return size(data)
    except RecursionError:
        return cap + 1  # nested deeper than any scene
    finally:
        sys.setrecursionlimit(limit)


def parse_scene(data: Any, source: str = "<scene>", folder: Path | None = None) -> Scene:
    """Build a :class:`Scene` from parsed YAML/JSON data (see the module doc); relative robot
    file paths are looked up in ``folder`` first. Data that expands to more than
    :data:`MAX_SCENE_VALUES` values (YAML aliases nested in aliases) is refused before it is
    read."""
    if expanded_size(data) > MAX_SCENE_VALUES:
        raise _fail(
            source,
            "top level",
            f"expands to more than {MAX_SCENE_VALUES:,} values (YAML aliases nested in "
            "aliases?): not a scene",
        )
    if not isinstance(data, Mapping):
        raise _fail(source, "top level", "a scene must be a mapping with 'robot' and 'obstacles'")
    unknown = set(data) - set(TOP_LEVEL_KEYS)
    if unknown:
        raise _fail(
            source,
            "top level",
            f"unknown key(s) {sorted(unknown)}; valid: {', '.join(TOP_LEVEL_KEYS)}",
        )
    robot, link_radius, inflation = _robot(data.get("robot"), source, folder)
    frames: dict[str, Pose] = {"base": Pose.identity()}
    raw_frames = data.get("frames") or {}
    if not isinstance(raw_frames, Mapping):
        raise _fail(source, "frames", "must be a mapping of frame name to pose")
    for name, spec in raw_frames.items():
        if str(name) == "base":  # one meaning for every method: the robot's base frame
            raise _fail(source, "frames.base", "'base' is the robot's base frame (reserved)")
        frames[str(name)] = _pose(spec, source, f"frames.{name}")
    raw = data.get("obstacles") or []
    if not isinstance(raw, list):
        raise _fail(source, "obstacles", "must be a list")
    obstacles = tuple(_obstacle(e, i, frames, source) for i, e in enumerate(raw))
    first: dict[str, int] = {}
    for i, obstacle in enumerate(obstacles):
        if obstacle.name in first:
            raise _fail(
                source,
                f"obstacles[{i}].name",
                f"{obstacle.name!r} is also the name of obstacles[{first[obstacle.name]}]: "
                "names must be unique (allowed_collisions refers to them)",
            )
        first[obstacle.name] = i
    allowed = _allowed(data.get("allowed_collisions"), source)
    try:
        world = CollisionWorld(
            robot, obstacles, frames, link_radius=link_radius, inflation=inflation, allowed=allowed
        )
    except CollisionSetupError as exc:
        link, name = exc.pairs[0]
        index = next((i for i, o in enumerate(obstacles) if o.name == name), None)
        where = "obstacles" if index is None else f"obstacles[{index}]"
        raise _fail(
            source,
            where,
            f"{name!r} overlaps {link!r}, which is fixed to the world, so every configuration "
            f"would collide: move it, or add allowed_collisions: [[{link}, {name}]]",
        ) from None
    except ArmplanError as exc:  # the robot's radii, or the allowed pairs
        message = str(exc)
        field = next((f for f in ("link_radius", "inflation") if message.startswith(f)), None)
        where = f"robot.{field}" if field else "allowed_collisions"
        raise _fail(source, where, message) from None
    queries = parse_queries(
        data.get("queries"), robot, lambda where, message: _fail(source, where, message)
    )
    return Scene(robot, world, obstacles, frames, link_radius, source, queries)


def shipped_folder() -> Path | None:
    """The folder of the scenes shipped with armplan (package data ``armplan.scenes``;
    ``examples/scenes`` in a checkout), None where it is not installed (``PYTHONPATH=src``)."""
    from importlib import resources

    try:
        return Path(str(resources.files("armplan.scenes")))
    except ModuleNotFoundError:
        return None


SUFFIXES = (".yaml", ".yml", ".json")
MAX_SCENE_BYTES = 10 * 2**20  # a scene is a few kB: more is not a scene (or /dev/zero)


def shipped_scenes() -> tuple[str, ...]:
    """The shipped scenes' file names."""
    folder = shipped_folder()
    if folder is None:
        return ()
    return tuple(sorted(p.name for p in folder.iterdir() if p.suffix in SUFFIXES))


def resolve_scene(path: str | Path) -> Path:
    """``path`` if it exists; else, for a bare name (``irb120_pick``, ``point.yaml``) or the
    README's ``examples/scenes/...`` outside a checkout (``examples/scenes/families/panda``
    too), the shipped scene or folder of that name;
    else ``path`` as given (reading it then fails naming it). A missing file in any other
    folder is never replaced by a shipped one."""
    p = Path(path).expanduser()
    folder = shipped_folder()
    if p.exists() or folder is None:
        return p
    if p == Path("examples/scenes"):
        return folder
    if p.is_relative_to("examples/scenes") and (folder / p.relative_to("examples/scenes")).exists():
        return folder / p.relative_to("examples/scenes")  # a family's folder or problem
    if p.parent not in (Path(), Path("examples/scenes")):
        return p
    for name in (p.name, *(p.name + suffix for suffix in SUFFIXES)):
        if (folder / name).is_file():
            return folder / name
    return p


def _unique_keys(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    """A JSON object, refused when a key repeats (json keeps the last one without a word)."""
    out: dict[str, Any] = {}
    for key, value in pairs:
        if key in out:
            raise json.JSONDecodeError(f"duplicated key {key!r}", "", 0)
        out[key] = value
    return out


def _loader() -> type:
    """PyYAML's safe loader reading ``1e-12`` as a number: YAML 1.1, which PyYAML follows,
    wants a dot (``1.0e-12``) and read ``link_radius: 1e-12`` as the string '1e-12'."""
    import re

    import yaml

    class Loader(yaml.SafeLoader):
        def construct_mapping(self, node: Any, deep: bool = False) -> Any:
            # YAML wants unique keys; PyYAML keeps the last one without a word
            seen: set[Any] = set()
            for key_node, _ in node.value:
                if key_node.tag == "tag:yaml.org,2002:merge":
                    continue
                key = self.construct_object(key_node, deep=deep)
                if isinstance(key, list | dict):
                    continue  # unhashable: PyYAML's own error names it
                if key in seen:
                    raise yaml.constructor.ConstructorError(
                        None, None, f"duplicated key {key!r}", key_node.start_mark
                    )
                seen.add(key)
            return super().construct_mapping(node, deep=deep)

    number = re.compile(r"^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?[eE][-+]?[0-9]+$")
    Loader.add_implicit_resolver("tag:yaml.org,2002:float", number, list("-+0123456789"))
    return Loader


def scene_data(path: str | Path) -> Any:
    """The parsed YAML/JSON of the scene file ``path`` (see :func:`load_scene`), unchecked."""
    p = resolve_scene(path)
    try:
        text = read_capped(p, MAX_SCENE_BYTES, "scene file")
    except (OSError, UnicodeDecodeError) as exc:
        raise SceneError(f"cannot read scene file {str(p)!r}: {exc}") from None
    import yaml

    try:
        return (
            json.loads(text, object_pairs_hook=_unique_keys)
            if p.suffix.lower() == ".json"
            else yaml.load(text, _loader())
        )
    except (json.JSONDecodeError, yaml.YAMLError) as exc:
        raise SceneError(
            f"{p}: not valid {'JSON' if p.suffix == '.json' else 'YAML'}: "
            f"{' '.join(str(exc).split())}"
        ) from None


def load_scene(path: str | Path) -> Scene:
    """Read a ``.yaml``/``.yml`` or ``.json`` scene file (or a shipped one by name, see
    :func:`resolve_scene`)."""
    p = resolve_scene(path)
    data = scene_data(p)
    return parse_scene(data, str(p), p.parent)
