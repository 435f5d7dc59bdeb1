"""Loading robots: built-in URDFs, example-robot-data robots, URDF files and XML strings.

Pinocchio's URDF parser (urdfdom) prints its reason for rejecting a file on the C++ stderr
and raises a bare "does not contain a valid URDF model"; :func:`robot_from_xml` captures that
stderr so the :class:`~armplan.errors.URDFError` carries the parser's own message.
example-robot-data 6.0.0 on PyPI ships only the URDFs and meshes, under
``<site-packages>/cmeel.prefix/share/example-robot-data/robots``; ``package://`` mesh paths
resolve against ``.../cmeel.prefix/share``.
"""

from __future__ import annotations

import contextlib
import math
import os
import site
import sys
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import pinocchio as pin

from ..errors import MissingMeshError, SRDFError, UnknownRobotError, URDFError
from .mimic import locked_reference, read_mimic, with_followers
from .model import Robot
from .opw import IRB120_OPW, OPWParameters

__all__ = [
    "BUILTIN_ROBOTS",
    "ERD_ROBOTS",
    "available_robots",
    "build_geometry",
    "builtin_urdf_dir",
    "check_srdf",
    "erd_share_dir",
    "load_robot",
    "robot_from_xml",
]


@dataclass(frozen=True)
class RobotEntry:
    """Where a named robot's files are and how to set it up."""

    urdf: str
    srdf: str | None = None
    ee_frame: str | None = None
    locked_joints: tuple[str, ...] = ()
    description: str = ""
    opw: OPWParameters | None = None


BUILTIN_ROBOTS: dict[str, RobotEntry] = {
    "irb120": RobotEntry(
        "irb120.urdf", "irb120.srdf", "tool0", (), "ABB IRB 120, 6R, 0.58 m reach", IRB120_OPW
    ),
    "planar2r": RobotEntry("planar_2r.urdf", None, "tool0", (), "planar 2R arm, links 1.0, 0.8 m"),
    "planar3r": RobotEntry(
        "planar_3r.urdf", None, "tool0", (), "planar 3R arm, links 1.0, 0.8, 0.5 m"
    ),
}

_PANDA_FINGERS = ("panda_finger_joint1", "panda_finger_joint2")
ERD_ROBOTS: dict[str, RobotEntry] = {
    "ur3": RobotEntry(
        "ur_description/urdf/ur3_robot.urdf",
        "ur_description/srdf/ur3.srdf",
        "tool0",
        (),
        "Universal Robots UR3 (example-robot-data)",
    ),
    "ur5": RobotEntry(
        "ur_description/urdf/ur5_robot.urdf",
        "ur_description/srdf/ur5.srdf",
        "tool0",
        (),
        "Universal Robots UR5 (example-robot-data)",
    ),
    "ur10": RobotEntry(
        "ur_description/urdf/ur10_robot.urdf",
        "ur_description/srdf/ur10.srdf",
        "tool0",
        (),
        "Universal Robots UR10 (example-robot-data)",
    ),
    "panda": RobotEntry(
        "panda_description/urdf/panda.urdf",
        "panda_description/srdf/panda.srdf",
        "panda_hand_tcp",
        _PANDA_FINGERS,
        "Franka Emika Panda, 7R, fingers locked (example-robot-data)",
    ),
    "z1": RobotEntry(
        "z1_description/urdf/z1.urdf",
        None,
        "link06",
        ("jointGripper",),
        "Unitree Z1, 6R, gripper locked (example-robot-data)",
    ),
}


def builtin_urdf_dir() -> Path:
    """The folder of armplan's own URDFs (the repository's ``urdf/``)."""
    return Path(str(resources.files("armplan.urdf")))


def erd_share_dir() -> Path | None:
    """``.../cmeel.prefix/share`` holding example-robot-data, or None if it is not installed."""
    roots = [*site.getsitepackages(), site.getusersitepackages(), *sys.path]
    for root in roots:
        share = Path(root) / "cmeel.prefix" / "share"
        if (share / "example-robot-data" / "robots").is_dir():
            return share
    return None


def available_robots() -> dict[str, str]:
    """Names accepted by :func:`load_robot`, with a one-line description."""
    return {name: e.description for name, e in {**BUILTIN_ROBOTS, **ERD_ROBOTS}.items()}


def load_robot(
    name_or_path: str | os.PathLike[str],
    *,
    ee_frame: str | None = None,
    package_dirs: Sequence[str | os.PathLike[str]] = (),
    locked_joints: Sequence[str] | None = None,
    srdf: str | os.PathLike[str] | None = None,
) -> Robot:
    """Load a robot by built-in name (``irb120``, ``planar2r``, ``planar3r``), by
    example-robot-data name (``ur5``, ``panda``, ...), from a URDF file path, or from URDF XML.

    Args:
        ee_frame: end-effector frame; default ``tool0`` where it exists, else the robot's entry,
            else the last body frame on the last joint.
        package_dirs: extra folders for ``package://`` meshes.
        locked_joints: joints to remove (held at 0 or their nearest limit); named robots have
            defaults (e.g. the Panda's fingers).
        srdf: an SRDF file whose ``<disable_collisions>`` pairs are not checked (for a named
            robot it replaces the shipped one). Pairs on the same or on adjacent links are
            never checked, SRDF or not.

    Raises:
        UnknownRobotError: not a known name, not a file, not XML.
        URDFError: the file cannot be read or parsed (with the parser's message).
        MissingMeshError: a referenced mesh does not exist.
        SRDFError: the SRDF cannot be read or names links the robot does not have.
    """
    if isinstance(name_or_path, bytes) or not isinstance(name_or_path, str | os.PathLike):
        raise UnknownRobotError(
            f"a robot is a name, a URDF file path or URDF XML text (str), got "
            f"{type(name_or_path).__name__}"
        )
    text = os.fspath(name_or_path)
    if not isinstance(text, str):
        raise UnknownRobotError("a robot path must be text, not bytes")
    dirs = [os.fspath(d) for d in package_dirs]
    srdf_path = None if srdf is None else Path(os.fspath(srdf)).expanduser()
    if text.lstrip().startswith("<"):
        return robot_from_xml(
            text,
            name=None,
            package_dirs=dirs,
            ee_frame=ee_frame,
            locked_joints=locked_joints or (),
            srdf_path=srdf_path,
        )
    key = text.lower()
    if key in BUILTIN_ROBOTS:
        entry = BUILTIN_ROBOTS[key]
        folder = builtin_urdf_dir()
        return _from_entry(key, entry, folder, folder, dirs, ee_frame, locked_joints, srdf_path)
    if key in ERD_ROBOTS:
        share = erd_share_dir()
        if share is None:
            raise UnknownRobotError(
                f"robot {text!r} comes from example-robot-data, which is not installed "
                "(pip install example-robot-data)"
            )
        folder = share / "example-robot-data" / "robots"
        return _from_entry(
            key, ERD_ROBOTS[key], folder, share, dirs, ee_frame, locked_joints, srdf_path
        )
    try:
        path = Path(text).expanduser()
        found = path.is_file()
    except (OSError, RuntimeError) as exc:  # a name too long, ~user without a home
        shown = text if len(text) <= 80 else text[:77] + "..."
        raise URDFError(f"robot {shown!r} is neither a name nor a readable path: {exc}") from None
    if found:
        return robot_from_file(
            path,
            package_dirs=dirs,
            ee_frame=ee_frame,
            locked_joints=locked_joints or (),
            srdf_path=srdf_path,
        )
    if path.is_dir():
        raise URDFError(f"robot {text!r} is a folder; give a URDF file in it or a robot name")
    if path.exists():  # a FIFO, a device, a socket: not read (it may never end)
        raise URDFError(f"robot {text!r} is not a regular file; give a URDF file or a robot name")
    if path.suffix.lower() in (".urdf", ".xml") or os.sep in text:
        raise URDFError(f"URDF file {text!r} does not exist")
    names = ", ".join(available_robots())
    raise UnknownRobotError(
        f"unknown robot {text!r}: use one of {names}, a URDF file path, or URDF XML text"
    )


def _from_entry(
    name: str,
    entry: RobotEntry,
    folder: Path,
    share: Path,
    dirs: list[str],
    ee_frame: str | None,
    locked: Sequence[str] | None,
    srdf_path: Path | None,
) -> Robot:
    srdf = folder / entry.srdf if entry.srdf and (folder / entry.srdf).is_file() else None
    if srdf_path is not None:
        srdf = srdf_path
    robot = robot_from_file(
        folder / entry.urdf,
        name=name,
        package_dirs=[*dirs, str(share)],
        ee_frame=ee_frame or entry.ee_frame,
        locked_joints=entry.locked_joints if locked is None else locked,
        srdf_path=srdf,
    )
    # OPW parameters describe base → tool0 of the full chain: not with locked joints
    uses_tool0 = (ee_frame or entry.ee_frame) == "tool0"
    if entry.opw is not None and not robot.locked_joints and uses_tool0:
        robot.opw = entry.opw
    return robot


def robot_from_file(
    path: Path,
    *,
    name: str | None = None,
    package_dirs: Sequence[str] = (),
    ee_frame: str | None = None,
    locked_joints: Sequence[str] = (),
    srdf_path: Path | None = None,
) -> Robot:
    """Load a URDF file (see :func:`load_robot`)."""
    try:
        xml = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise URDFError(f"cannot read URDF file {str(path)!r}: {exc}") from None
    return robot_from_xml(
        xml,
        name=name,
        source=str(path),
        urdf_path=path,
        package_dirs=package_dirs,
        ee_frame=ee_frame,
        locked_joints=locked_joints,
        srdf_path=srdf_path,
    )


def robot_from_xml(
    xml: str,
    *,
    name: str | None = None,
    source: str = "<URDF string>",
    urdf_path: Path | None = None,
    package_dirs: Sequence[str] = (),
    ee_frame: str | None = None,
    locked_joints: Sequence[str] = (),
    srdf_path: Path | None = None,
) -> Robot:
    """Build a :class:`Robot` from URDF text; ``source`` names it in error messages."""
    try:
        root = ET.fromstring(xml)
    except ET.ParseError as exc:
        raise URDFError(f"{source}: malformed XML: {exc}") from None
    if root.tag != "robot":
        raise URDFError(f"{source}: the root element is <{root.tag}>, a URDF needs <robot>")
    base_dir = urdf_path.parent if urdf_path is not None else Path.cwd()
    twice = sorted({j for j in locked_joints if list(locked_joints).count(j) > 1})
    if twice:
        raise URDFError(f"{source}: locked joints {twice} are given more than once; give each once")
    mimic = read_mimic(root, source)
    locked = with_followers(mimic, locked_joints, source)
    check_joints(root, source, locked, list(mimic))
    check_meshes(root, source, base_dir, package_dirs)
    with _captured_stderr() as captured:
        try:
            full = pin.buildModelFromXML(xml)
        except (ValueError, RuntimeError) as exc:
            failure: Exception | None = exc
        else:
            failure = None
    if failure is not None:
        detail = " ".join("".join(captured).split()) or str(failure)
        raise URDFError(f"{source}: the URDF parser rejected it: {detail}")
    if srdf_path is not None:
        check_srdf(srdf_path, {link.get("name", "") for link in root.iter("link")})
    model = full
    missing = [j for j in locked if not full.existJointName(j)]
    if missing:
        raise URDFError(
            f"{source}: locked joints {missing} do not exist; joints: {', '.join(full.names[1:])}"
        )
    try:  # the limits a mimic joint leaves its master: the error names the file
        if locked:
            q_ref = locked_reference(full, mimic)
            model = pin.buildReducedModel(full, [full.getJointId(j) for j in locked], q_ref)
        robot = Robot(
            model,
            name=name or root.get("name") or "robot",
            urdf_xml=xml,
            urdf_path=urdf_path,
            srdf_path=srdf_path,
            package_dirs=package_dirs,
            ee_frame=ee_frame,
            full_model=full,
            locked_joints=locked,
            mimic={joint: m for joint, m in mimic.items() if joint not in locked},
            full_mimic=mimic,
        )
    except URDFError as exc:
        raise URDFError(f"{source}: {exc}") from None
    return robot


def check_joints(
    root: ET.Element, source: str, locked: Sequence[str] = (), mimic: Sequence[str] = ()
) -> None:
    """Raise URDFError for joints armplan would misread: an axis of zero length (FK returned a
    pose, the batch FK NaN), limits with lower > upper (random configurations fell outside
    them), and a robot with no degree of freedom left (SIR then failed with a TypeError):
    every joint fixed, ``locked`` or a ``mimic`` joint."""
    movable = 0
    for joint in root.iter("joint"):
        name, kind = joint.get("name", "?"), joint.get("type", "")
        if kind == "fixed":
            continue
        if kind in ("floating", "planar"):  # refused later, by type (UnsupportedRobotError)
            movable += 1
            continue
        axis = joint.find("axis")
        if axis is not None:
            try:
                xyz = [float(v) for v in axis.get("xyz", "1 0 0").split()]
            except ValueError:
                raise URDFError(f"{source}: joint {name!r} has a non-numeric axis") from None
            if len(xyz) != 3 or not all(map(math.isfinite, xyz)) or math.hypot(*xyz) < 1e-12:
                raise URDFError(
                    f"{source}: joint {name!r} has axis {axis.get('xyz')!r}; an axis needs three "
                    "finite numbers, not all zero"
                )
        limit = joint.find("limit")
        if limit is not None and kind in ("revolute", "prismatic"):
            try:
                lower = float(limit.get("lower", "0"))
                upper = float(limit.get("upper", "0"))
            except ValueError:
                raise URDFError(f"{source}: joint {name!r} has non-numeric limits") from None
            if lower > upper:
                raise URDFError(
                    f"{source}: joint {name!r} has lower limit {lower:g} > upper limit {upper:g}"
                )
        if name not in locked and name not in mimic:
            movable += 1
    if movable == 0:
        raise URDFError(
            f"{source}: the robot has no movable joint (all fixed, locked or mimic joints)"
        )


def check_meshes(
    root: ET.Element, source: str, base_dir: Path, package_dirs: Sequence[str]
) -> None:
    """Raise MissingMeshError for the first ``<mesh filename>`` that resolves to no file."""
    for link in root.iter("link"):
        for mesh in link.iter("mesh"):
            filename = mesh.get("filename", "")
            if resolve_mesh(filename, base_dir, package_dirs) is None:
                searched = [str(base_dir), *package_dirs]
                raise MissingMeshError(
                    f"{source}: mesh {filename!r} of link {link.get('name')!r} not found "
                    f"(searched: {', '.join(searched)}); pass package_dirs=[...] holding it"
                )


def resolve_mesh(filename: str, base_dir: Path, package_dirs: Sequence[str]) -> Path | None:
    """The file a URDF mesh reference points to, or None."""
    if filename.startswith("package://"):
        rest = filename[len("package://") :]
        candidates = [Path(d) / rest for d in package_dirs]
    elif filename.startswith("file://"):
        candidates = [Path(filename[len("file://") :])]
    else:
        candidates = [base_dir / filename, *(Path(d) / filename for d in package_dirs)]
    return next((c for c in candidates if c.is_file()), None)


def build_geometry(robot: Robot, kind: pin.GeometryType) -> pin.GeometryModel:
    """The robot's collision or visual GeometryModel, reduced like its model.

    For collision models every pair is added, then pairs on the same or on adjacent joints
    (parent and child, which touch by construction) are removed, then the SRDF's disabled pairs.
    """
    dirs = list(robot.package_dirs)
    if robot.urdf_path is not None:
        dirs.append(str(robot.urdf_path.parent))
    full = robot._full_model
    with _captured_stderr() as said:
        try:
            geom = pin.buildGeomFromUrdfString(full, robot.urdf_xml, kind, package_dirs=dirs)
        except (ValueError, RuntimeError) as exc:  # coal's mesh loader: a file not a mesh
            reason = " ".join(("".join(said) or str(exc)).split())[:300]
            source = robot.urdf_path or "the URDF"
            raise URDFError(
                f"{source}: a {kind.name.lower()} mesh cannot be loaded (not a mesh file?): "
                f"{reason}"
            ) from None
    if robot.locked_joints:
        q_ref = locked_reference(full, dict(robot._full_mimic))
        ids = [full.getJointId(j) for j in robot.locked_joints]
        _, geom = pin.buildReducedModel(full, geom, ids, q_ref)
    if kind == pin.GeometryType.COLLISION:
        geom.addAllCollisionPairs()
        _remove_adjacent_pairs(robot.model, geom)
        if robot.srdf_path is not None:
            pin.removeCollisionPairs(robot.model, geom, str(robot.srdf_path))
    return geom


def _remove_adjacent_pairs(model: pin.Model, geom: pin.GeometryModel) -> None:
    """Keep only pairs of geometries more than one joint apart.

    ``geom.collisionPairs`` hands out proxies into Pinocchio's vector, not copies: removing
    while iterating them shifts every proxy to the next pair and skips every other one (an
    SRDF-less IRB 120 kept base_link–link_1 and link_2–link_3). The kept pairs are copied out
    as index tuples and the list is rebuilt.
    """
    objects = geom.geometryObjects
    parents = [obj.parentJoint for obj in objects]
    keep = []
    for first, second in [(p.first, p.second) for p in geom.collisionPairs]:
        a, b = parents[first], parents[second]
        if not (a == b or model.parents[a] == b or model.parents[b] == a):
            keep.append((first, second))
    geom.removeAllCollisionPairs()
    for first, second in keep:
        geom.addCollisionPair(pin.CollisionPair(first, second))


def check_srdf(path: Path, links: set[str]) -> None:
    """Raise SRDFError unless ``path`` is a readable SRDF whose ``<disable_collisions>`` name
    only links in ``links`` (Pinocchio skips unknown names silently)."""
    try:
        root = ET.fromstring(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as exc:
        raise SRDFError(f"cannot read SRDF file {str(path)!r}: {exc}") from None
    except ET.ParseError as exc:
        raise SRDFError(f"{path}: malformed XML: {exc}") from None
    if root.tag != "robot":
        raise SRDFError(f"{path}: the root element is <{root.tag}>, an SRDF needs <robot>")
    for k, entry in enumerate(root.iter("disable_collisions")):
        for key in ("link1", "link2"):
            name = entry.get(key)
            if name not in links:
                raise SRDFError(
                    f"{path}: disable_collisions[{k}].{key} = {name!r} is not a link of the "
                    f"robot; links: {', '.join(sorted(links))}"
                )


@contextlib.contextmanager
def _captured_stderr() -> Iterator[list[str]]:
    """Redirect the process's fd 2 (C++ stderr included) into a temporary file; on exit the
    yielded list holds what was written."""
    sys.stderr.flush()
    saved = os.dup(2)
    captured: list[str] = []
    with tempfile.TemporaryFile(mode="w+") as tmp:
        os.dup2(tmp.fileno(), 2)
        try:
            yield captured
        finally:
            sys.stderr.flush()
            os.dup2(saved, 2)
            os.close(saved)
            tmp.seek(0)
            captured.append(tmp.read())
