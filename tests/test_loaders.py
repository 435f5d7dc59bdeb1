"""Loading robots by name, file and XML; every loading error path."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import armplan
from armplan.errors import (
    MissingMeshError,
    UnknownFrameError,
    UnknownRobotError,
    UnsupportedRobotError,
    URDFError,
)
from armplan.robot.loaders import builtin_urdf_dir, erd_share_dir

ONE_JOINT = """<robot name="one">
  <link name="a"/><link name="b">{geom}</link>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>"""


def test_builtin_and_erd_robots_load():
    names = armplan.available_robots()
    assert {"irb120", "planar2r", "planar3r", "ur5", "panda"} <= set(names)
    panda = armplan.load_robot("panda")
    assert panda.dof == 7 and panda.ee_frame == "panda_hand_tcp"
    assert "panda_finger_joint1" not in panda.joint_names
    # meshes resolved through package_dirs: the UR5 collision meshes are loaded
    ur5 = armplan.load_robot("UR5")
    assert ur5.collision_model.ngeoms > 0 and ur5.visual_model.ngeoms > 0


def test_load_from_path_and_xml_string_agree(tmp_path):
    path = builtin_urdf_dir() / "irb120.urdf"
    from_path = armplan.load_robot(path)
    from_xml = armplan.load_robot(path.read_text())
    q = from_path.random_configuration(1)
    assert from_path.fk(q).isclose(from_xml.fk(q), 0, 0)
    assert from_path.urdf_path == path and from_xml.urdf_path is None


def test_erd_file_with_package_dirs(tmp_path):
    share = erd_share_dir()
    assert share is not None
    urdf = share / "example-robot-data/robots/ur_description/urdf/ur5_robot.urdf"
    robot = armplan.load_robot(urdf, package_dirs=[share])
    assert robot.dof == 6 and robot.collision_model.ngeoms == 8
    with pytest.raises(MissingMeshError, match=r"package://.*not found.*package_dirs"):
        armplan.load_robot(urdf)


def test_ee_frame_override_and_unknown_frame():
    robot = armplan.load_robot("irb120", ee_frame="flange")
    assert robot.ee_frame == "flange"
    with pytest.raises(UnknownFrameError, match="frames: .*tool0"):
        armplan.load_robot("irb120", ee_frame="nope")


def test_unknown_robot_lists_names():
    with pytest.raises(UnknownRobotError, match="irb120.*planar2r.*ur5.*panda"):
        armplan.load_robot("kuka")


def test_missing_file():
    with pytest.raises(URDFError, match="does not exist"):
        armplan.load_robot("/no/such/robot.urdf")


def test_malformed_xml_names_the_file(tmp_path: Path):
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot name='x'><link name='a'></robot>")
    with pytest.raises(URDFError, match=r"bad\.urdf: malformed XML.*line 1"):
        armplan.load_robot(bad)


def test_parser_message_is_carried(tmp_path: Path):
    bad = tmp_path / "nolimits.urdf"
    bad.write_text(
        ONE_JOINT.format(geom="").replace(
            '<limit lower="-1" upper="1" effort="1" velocity="1"/>', ""
        )
    )
    with pytest.raises(URDFError, match=r"nolimits\.urdf.*does not specify limits"):
        armplan.load_robot(bad)


def test_not_a_robot_root():
    with pytest.raises(URDFError, match="<robot>"):
        armplan.load_robot("<sdf version='1.6'/>")


def test_missing_mesh(tmp_path: Path):
    path = tmp_path / "mesh.urdf"
    path.write_text(
        ONE_JOINT.format(
            geom='<visual><geometry><mesh filename="meshes/arm.stl"/></geometry></visual>'
        )
    )
    with pytest.raises(MissingMeshError, match=r"meshes/arm\.stl.*link 'b'"):
        armplan.load_robot(path)
    (tmp_path / "meshes").mkdir()
    (tmp_path / "meshes" / "arm.stl").write_text("solid empty\nendsolid empty\n")
    assert armplan.load_robot(path).dof == 1  # found relative to the URDF's folder


def test_unsupported_joint():
    xml = """<robot name="f"><link name="a"/><link name="b"/>
      <joint name="free" type="floating"><parent link="a"/><child link="b"/></joint></robot>"""
    with pytest.raises(UnsupportedRobotError, match="free.*revolute"):
        armplan.load_robot(xml)


def test_bad_locked_joint():
    with pytest.raises(URDFError, match=r"locked joints \['elbow'\].*joint_1"):
        armplan.load_robot("irb120", locked_joints=["elbow"])


def test_locked_joint_reduces_dof():
    robot = armplan.load_robot("irb120", locked_joints=["joint_6"])
    assert robot.dof == 5
    full = armplan.load_robot("irb120")
    q = np.array([0.1, 0.2, -0.3, 0.4, 0.5])
    assert robot.fk(q).isclose(full.fk(np.r_[q, 0.0]), 1e-15, 1e-15)
    assert robot.collision_model.ngeoms == 14


def test_unreadable_file(tmp_path: Path):
    bad = tmp_path / "latin1.urdf"
    bad.write_bytes(b"<robot name='\xff\xfe'/>")
    with pytest.raises(URDFError, match=r"cannot read URDF file .*latin1\.urdf"):
        armplan.load_robot(bad)


def _pair_names(robot: armplan.Robot) -> set[tuple[str, str]]:
    geom = robot.collision_model
    objs = geom.geometryObjects
    return {tuple(sorted((objs[p.first].name, objs[p.second].name))) for p in geom.collisionPairs}


def test_adjacent_pairs_removed_without_an_srdf(tmp_path: Path, irb120):
    """Every adjacent pair goes (removal once skipped every other pair: the proxies into
    Pinocchio's pair vector shift as pairs are removed), so an SRDF-less copy keeps exactly the
    built-in robot's pairs (its SRDF lists only adjacent links) and q = 0 is free."""
    copy = tmp_path / "irb120.urdf"
    copy.write_text((builtin_urdf_dir() / "irb120.urdf").read_text())
    bare = armplan.load_robot(copy)
    assert bare.srdf_path is None
    assert _pair_names(bare) == _pair_names(irb120)
    assert len(bare.collision_model.collisionPairs) == 56
    from armplan.collision import CollisionWorld

    assert not CollisionWorld(bare).in_collision(np.zeros(6))


def test_srdf_given_with_a_urdf_path():
    share = erd_share_dir()
    robots = share / "example-robot-data" / "robots"
    urdf = robots / "panda_description/urdf/panda.urdf"
    srdf = robots / "panda_description/srdf/panda.srdf"
    bare = armplan.load_robot(urdf, package_dirs=[share])
    given = armplan.load_robot(urdf, package_dirs=[share], srdf=srdf)
    assert given.srdf_path == srdf
    assert _pair_names(given) < _pair_names(bare)
    # the SRDF's disabled pairs are exactly the ones that went
    import xml.etree.ElementTree as ET

    disabled = {
        tuple(sorted((e.get("link1"), e.get("link2"))))
        for e in ET.parse(srdf).getroot().iter("disable_collisions")
    }
    frames = given.model.frames
    objs = bare.collision_model.geometryObjects
    gone = _pair_names(bare) - _pair_names(given)
    by_name = {o.name: frames[o.parentFrame].name for o in objs}
    assert gone and all(tuple(sorted((by_name[a], by_name[b]))) in disabled for a, b in gone)


@pytest.mark.parametrize(
    ("text", "words"),
    [
        (None, "cannot read SRDF"),
        ("<robot", "malformed XML"),
        ("<srdf/>", "needs <robot>"),
        ('<robot><disable_collisions link1="a" link2="gripper"/></robot>', "'gripper' is not a"),
    ],
)
def test_bad_srdf(tmp_path: Path, text, words):
    srdf = tmp_path / "robot.srdf"
    if text is not None:
        srdf.write_text(text)
    with pytest.raises(armplan.SRDFError, match=words) as err:
        armplan.load_robot(ONE_JOINT.format(geom=""), srdf=srdf)
    assert isinstance(err.value, URDFError)
    if "gripper" in words:
        assert "links: a, b" in str(err.value)


@pytest.mark.parametrize(
    ("extra", "frame", "reason"),
    [
        ("", "c", "tip of the longest chain"),
        (
            '<link name="my_tcp"/><joint name="f" type="fixed"><parent link="b"/>'
            '<child link="my_tcp"/></joint>',
            "my_tcp",
            "named like 'tcp'",
        ),
        (
            '<link name="flange"/><joint name="f" type="fixed"><parent link="b"/>'
            '<child link="flange"/></joint>',
            "flange",
            "named like 'flange'",
        ),
    ],
)
def test_default_end_effector(extra, frame, reason):
    """A frame named like a tool wins; else the tip of the longest chain (here a → b → c,
    with a shorter branch b' off a)."""
    xml = f"""<robot name="tree">
      <link name="a"/><link name="b"/><link name="c"/><link name="side"/>
      <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
        <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
      <joint name="j2" type="revolute"><parent link="b"/><child link="c"/><axis xyz="0 0 1"/>
        <origin xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
      <joint name="j3" type="revolute"><parent link="a"/><child link="side"/>
        <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
      {extra}
    </robot>"""
    robot = armplan.load_robot(xml)
    assert (robot.ee_frame, robot.ee_frame_reason) == (frame, reason)
    assert f"ee_frame={frame!r} [{reason}]" in repr(robot)


def test_panda_by_path_gets_its_tcp():
    share = erd_share_dir()
    urdf = share / "example-robot-data/robots/panda_description/urdf/panda.urdf"
    robot = armplan.load_robot(urdf, package_dirs=[share])
    assert robot.ee_frame == "panda_hand_tcp"
    assert armplan.load_robot("irb120").ee_frame_reason == "given"


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"axis": "0 0 0"}, "has axis '0 0 0'; an axis needs three finite numbers"),
        ({"lo": "1", "hi": "-1"}, "lower limit 1 > upper limit -1"),
        ({"kind": "fixed"}, "the robot has no movable joint"),
    ],
)
def test_urdf_joints_armplan_would_misread_are_refused(change, message):
    args = {"axis": "0 0 1", "lo": "-1", "hi": "1", "kind": "revolute"}
    args.update(change)
    xml = (
        '<robot name="t"><link name="a"/><link name="b"/>'
        '<joint name="j1" type="{kind}"><parent link="a"/><child link="b"/><axis xyz="{axis}"/>'
        '<limit lower="{lo}" upper="{hi}" effort="1" velocity="1"/></joint></robot>'
    ).format(**args)
    with pytest.raises(URDFError, match=message):
        armplan.load_robot(xml)
