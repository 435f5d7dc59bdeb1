"""Mimic joints: not degrees of freedom, moved by their master, checked against Pinocchio's own
mimic joints (``buildModelFromXML(..., mimic=True)``) and finite differences."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import armplan
from armplan import ik
from armplan.collision import CollisionWorld
from armplan.errors import UnsupportedRobotError, URDFError
from armplan.ik.chain_kernel import frame_chain
from armplan.ik.solutions import periodic_mask
from armplan.planning.space import circle_joints, sweep_radii

# a two-link arm whose second joint mimics the first (−2 θ1 + 0.1), and a gripper finger pair
GRIPPER = """<robot name="mimicky">
  <link name="base"/><link name="l1"/><link name="l2"/><link name="f1"/><link name="f2"/>
  <link name="tip"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1" velocity="1"/>
  </joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0.3 0 0" rpy="0.2 0 0"/><axis xyz="0 1 1"/>
    <limit lower="-5" upper="5" effort="1" velocity="1"/>
    <mimic joint="j1" multiplier="-2" offset="0.1"/>
  </joint>
  <joint name="finger1" type="prismatic"><parent link="l2"/><child link="f1"/>
    <origin xyz="0.2 0.01 0"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="1" velocity="1"/>
  </joint>
  <joint name="finger2" type="prismatic"><parent link="l2"/><child link="f2"/>
    <origin xyz="0.2 -0.01 0"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="1" velocity="1"/>
    <mimic joint="finger1"/>
  </joint>
  <joint name="tool" type="fixed"><parent link="l2"/><child link="tip"/>
    <origin xyz="0.25 0 0"/></joint>
</robot>"""


@pytest.fixture(scope="module")
def gripper() -> armplan.Robot:
    return armplan.load_robot(GRIPPER, ee_frame="tip")


def _pinocchio_mimic(xml: str) -> tuple[pin.Model, pin.Data]:
    model = pin.buildModelFromXML(xml, mimic=True)
    return model, model.createData()


def test_mimic_joints_are_not_degrees_of_freedom_and_follow_their_master(gripper):
    robot = gripper
    assert robot.dof == 2
    assert robot.joint_names == ("j1", "finger1")
    assert robot.mimic["j2"] == ("j1", -2.0, 0.1)
    assert robot.mimic["finger2"].master == "finger1"
    model, data = _pinocchio_mimic(GRIPPER)
    assert model.nq == robot.dof  # Pinocchio's own mimic model agrees on the DOFs
    Q = robot.random_configurations(50, seed=3)
    batch = robot.fk_batch(Q, "f2")
    for q, p in zip(Q, batch.position, strict=True):
        pin.framesForwardKinematics(model, data, q)
        for frame in ("tip", "f1", "f2"):
            mine = robot.fk(q, frame)
            theirs = data.oMf[model.getFrameId(frame)]
            np.testing.assert_allclose(mine.position, theirs.translation, atol=1e-15)
            np.testing.assert_allclose(mine.rotation, theirs.rotation, atol=1e-15)
        np.testing.assert_allclose(p, data.oMf[model.getFrameId("f2")].translation, atol=1e-15)


@pytest.mark.parametrize("frame", ["tip", "f2"])
def test_jacobians_sum_a_mimic_joints_column_into_its_master(gripper, frame):
    robot = gripper
    model, data = _pinocchio_mimic(GRIPPER)
    fid = model.getFrameId(frame)
    Q = robot.random_configurations(20, seed=4)
    _, batch = robot.jacobian_batch(Q, frame)
    for q, Jb in zip(Q, batch, strict=True):
        J = robot.jacobian(q, frame)
        theirs = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED)
        np.testing.assert_allclose(J, theirs, atol=1e-14)
        np.testing.assert_allclose(Jb, J, atol=1e-14)
        # the linear rows against central finite differences of FK
        h = 1e-6
        for k in range(robot.dof):
            step = np.zeros(robot.dof)
            step[k] = h
            diff = (robot.fk(q + step, frame).position - robot.fk(q - step, frame).position) / (
                2 * h
            )
            np.testing.assert_allclose(J[:3, k], diff, atol=1e-8)


def test_the_panda_unlocked_has_one_finger_degree_of_freedom():
    robot = armplan.load_robot("panda", locked_joints=[])
    assert robot.dof == 8 and robot.joint_names[-1] == "panda_finger_joint1"
    model, data = _pinocchio_mimic(robot.urdf_xml)
    q = robot.random_configuration(5)
    pin.framesForwardKinematics(model, data, q)
    for frame in ("panda_leftfinger", "panda_rightfinger", "panda_hand_tcp"):
        theirs = data.oMf[model.getFrameId(frame)].translation
        np.testing.assert_allclose(robot.fk(q, frame).position, theirs, atol=1e-15)
    gap = robot.fk(q, "panda_leftfinger").position - robot.fk(q, "panda_rightfinger").position
    assert np.linalg.norm(gap) == pytest.approx(2 * q[-1], abs=1e-12)
    # both fingers move with the one DOF, each point of either one metre per metre: the
    # bound is per point (a finger's geometry and its mimic's are summed only where one
    # geometry rides on both joints)
    assert sweep_radii(robot)[-1] == pytest.approx(1.0)
    # collision checks and the viewer place geometry from Pinocchio's q: both fingers at q[-1]
    qp = robot.to_pinocchio(q)
    assert qp.shape == (9,) and qp[-1] == qp[-2] == q[-1]
    np.testing.assert_array_equal(robot.chain.to_pinocchio_batch(q[None])[:, 0], qp)


def test_locking_a_master_locks_its_followers_where_the_relation_puts_them():
    robot = armplan.load_robot(GRIPPER, ee_frame="tip", locked_joints=["j1"])
    assert robot.locked_joints == ("j1", "j2")
    assert robot.joint_names == ("finger1",)
    model, data = _pinocchio_mimic(GRIPPER)
    q_full = np.array([0.0, 0.02])  # j1 held at 0 (inside its limits), finger1 = 0.02
    pin.framesForwardKinematics(model, data, q_full)
    tip = data.oMf[model.getFrameId("tip")]
    np.testing.assert_allclose(robot.fk([0.02], "tip").position, tip.translation, atol=1e-15)
    np.testing.assert_allclose(robot.fk([0.02], "tip").rotation, tip.rotation, atol=1e-15)
    with pytest.raises(URDFError, match="'j2' mimics 'j1', which is not locked"):
        armplan.load_robot(GRIPPER, locked_joints=["j2"])


def test_a_mimic_of_a_mimic_follows_the_first_master():
    xml = GRIPPER.replace('<mimic joint="finger1"/>', '<mimic joint="j2" multiplier="0.5"/>')
    robot = armplan.load_robot(xml, ee_frame="tip")
    m = robot.mimic["finger2"]
    assert (m.master, m.multiplier, m.offset) == ("j1", -1.0, 0.05)
    # against Pinocchio's model with every joint independent, given the composed values
    free = pin.buildModelFromXML(xml)
    data = free.createData()
    q = np.array([0.3, 0.01])
    full = np.array([0.3, -2 * 0.3 + 0.1, 0.01, 0.5 * (-2 * 0.3 + 0.1)])
    pin.framesForwardKinematics(free, data, full)
    theirs = data.oMf[free.getFrameId("f2")].translation
    np.testing.assert_allclose(robot.fk(q, "f2").position, theirs, atol=1e-15)


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        ('<mimic joint="finger1"/>', '<mimic joint="nope"/>', "mimics 'nope', which is not"),
        ('<mimic joint="finger1"/>', '<mimic joint="tool"/>', "mimics 'tool', a fixed joint"),
        ('multiplier="-2"', 'multiplier="abc"', "mimic multiplier 'abc'"),
        ('offset="0.1"', 'offset="nan"', "mimic offset 'nan'"),
        ('<mimic joint="finger1"/>', '<mimic joint="finger2"/>', "form a cycle"),
        ('<mimic joint="finger1"/>', "<mimic/>", "a <mimic> without a joint attribute"),
        (
            '<joint name="finger2" type="prismatic">',
            '<joint name="finger2" type="floating">',
            "only revolute, continuous, prismatic joints can mimic",
        ),
    ],
)
def test_bad_mimic_joints_are_refused_by_name(old, new, message):
    assert old in GRIPPER
    with pytest.raises(URDFError, match=message):
        armplan.load_robot(GRIPPER.replace(old, new))


def test_a_robot_of_mimic_joints_only_has_no_degree_of_freedom():
    xml = """<robot name="m"><link name="a"/><link name="b"/><link name="c"/>
      <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
        <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
      <joint name="k" type="revolute"><parent link="b"/><child link="c"/><axis xyz="0 0 1"/>
        <limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="j"/></joint>
    </robot>"""
    with pytest.raises(URDFError, match="no movable joint"):
        armplan.load_robot(xml, locked_joints=["j"])


def _follower_limited(lower: float, upper: float, multiplier: str, offset: str = "0") -> str:
    """GRIPPER with j2 = multiplier · j1 + offset limited to [lower, upper]."""
    xml = GRIPPER.replace('<limit lower="-5" upper="5"', f'<limit lower="{lower}" upper="{upper}"')
    return xml.replace(
        'multiplier="-2" offset="0.1"', f'multiplier="{multiplier}" offset="{offset}"'
    )


def test_a_masters_range_keeps_its_mimic_joints_inside_their_limits():
    robot = armplan.load_robot(_follower_limited(-0.1, 0.1, "3"), ee_frame="tip")
    assert robot.lower[0] == pytest.approx(-0.1 / 3) and robot.upper[0] == pytest.approx(0.1 / 3)
    assert robot.velocity_limits[0] == pytest.approx(1 / 3)  # the follower's 1 rad/s, / 3
    Q = robot.random_configurations(200, seed=0)
    assert np.all(np.abs(3 * Q[:, 0]) <= 0.1 + 1e-12)
    assert not robot.within_limits([0.7, 0.0])  # would put j2 at 2.1
    flipped = armplan.load_robot(_follower_limited(-0.1, 0.4, "-2", "0.2"), ee_frame="tip")
    assert flipped.lower[0] == pytest.approx(-0.1) and flipped.upper[0] == pytest.approx(0.15)
    with pytest.raises(URDFError, match="'j2' .* cannot stay inside its limits"):
        armplan.load_robot(_follower_limited(3.0, 4.0, "0.5"))  # j1 in [-2, 2] never reaches
    with pytest.raises(URDFError, match="'j2' .* cannot stay inside its limits"):
        armplan.load_robot(_follower_limited(-0.1, 0.1, "0", "0.5"))  # held at 0.5 > 0.1
    assert armplan.load_robot(_follower_limited(-0.1, 0.1, "0", "0.05")).lower[0] == -2.0


def test_a_master_is_periodic_only_where_a_turn_turns_its_followers_whole():
    continuous = GRIPPER.replace(
        '<joint name="j1" type="revolute">', '<joint name="j1" type="continuous">'
    ).replace('<joint name="j2" type="revolute">', '<joint name="j2" type="continuous">')
    whole = armplan.load_robot(continuous.replace('multiplier="-2"', 'multiplier="2"'))
    assert whole.cyclic[0] and periodic_mask(whole)[0] and circle_joints(whole)[0]
    part = armplan.load_robot(continuous.replace('multiplier="-2"', 'multiplier="0.5"'))
    assert not part.cyclic[0] and not periodic_mask(part)[0] and not circle_joints(part)[0]
    q = np.array([0.1, 0.0])
    turned = q + np.array([2 * np.pi, 0.0])
    assert np.linalg.norm(part.fk(q, "tip").position - part.fk(turned, "tip").position) > 1e-3
    assert np.allclose(whole.fk(q, "tip").position, whole.fk(turned, "tip").position, atol=1e-12)


def test_stick_links_follow_the_tree_through_mimic_joints(gripper):
    world = CollisionWorld(gripper, [], link_radius=0.01)
    by_joint = {}
    for obj in world.geometry.geometryObjects:
        by_joint.setdefault(gripper.model.names[obj.parentJoint], []).append(
            round(obj.geometry.halfLength * 2, 6)
        )
    # j1 → j2 (0.3 m), j2 → each finger (|(0.2, ±0.01, 0)|); the fingers carry nothing
    finger = round(float(np.hypot(0.2, 0.01)), 6)
    assert by_joint == {"j1": [0.3], "j2": [finger, finger]}


def test_the_kernels_refuse_a_mimic_joint_on_their_chain(gripper):
    with pytest.raises(UnsupportedRobotError, match="do not move mimic joints \\(j2\\)"):
        frame_chain(gripper, gripper.frame_id("tip"))


def test_pinocchio_still_cannot_reduce_its_own_mimic_model():
    """Why armplan maps mimic joints itself (robot/chain.py): Pinocchio 4.1's mimic model
    cannot lock the fingers. When this test fails, Pinocchio's own could be used."""
    xml = armplan.load_robot("panda").urdf_xml
    model = pin.buildModelFromXML(xml, mimic=True)
    finger = model.getJointId("panda_finger_joint1")
    with pytest.raises((ValueError, RuntimeError), match="Mimic joint index is lower"):
        pin.buildReducedModel(model, [finger], pin.neutral(model))


def test_a_continuous_joint_off_the_frame_axes_moves_as_pinocchio_moves_it():
    xml = GRIPPER.replace(
        '<joint name="j2" type="revolute">', '<joint name="j2" type="continuous">'
    )
    xml = xml.replace('    <mimic joint="j1" multiplier="-2" offset="0.1"/>\n', "")
    robot = armplan.load_robot(xml, ee_frame="tip")
    assert robot.dof == 3 and not np.isfinite(robot.lower[1])  # j2 (0, 1, 1): unaligned
    model = pin.buildModelFromXML(xml)
    data = model.createData()
    Q = robot.random_configurations(20, seed=6)
    batch = robot.fk_batch(Q, "tip")
    for q, p in zip(Q, batch.position, strict=True):
        pin.framesForwardKinematics(model, data, robot.to_pinocchio(q))
        theirs = data.oMf[model.getFrameId("tip")].translation
        np.testing.assert_allclose(robot.fk(q, "tip").position, theirs, atol=1e-15)
        np.testing.assert_allclose(p, theirs, atol=1e-15)


def test_a_locked_master_is_held_inside_the_range_its_followers_leave_it():
    """j2 = j1 + 3 limited to [1, 2.5] leaves j1 [-2, -0.5]: locked, j1 is held at -0.5 (0
    would put j2 at 3, outside its limits)."""
    xml = _follower_limited(1.0, 2.5, "1", "3")
    robot = armplan.load_robot(xml, ee_frame="tip", locked_joints=["j1"])
    model, data = _pinocchio_mimic(xml)
    pin.framesForwardKinematics(model, data, np.array([-0.5, 0.01]))
    expected = data.oMf[model.getFrameId("tip")]
    np.testing.assert_allclose(robot.fk([0.01], "tip").position, expected.translation, atol=1e-15)


def test_sir_refuses_an_endless_joint_it_cannot_grid():
    """Both joints continuous, j2 = 0.5 j1: j1 has no period of 2π and no limits. SIR used to
    fill its grid with NaN and fail on its own check; CLIK solves it."""
    xml = GRIPPER.replace('type="revolute"', 'type="continuous"').replace(
        'multiplier="-2"', 'multiplier="0.5"'
    )
    robot = armplan.load_robot(xml, ee_frame="tip")
    assert not robot.cyclic[0] and not np.isfinite(robot.lower[0])
    target = robot.fk([0.3, 0.01])
    with pytest.raises(armplan.InvalidArgumentError, match="j1 is unbounded and not periodic"):
        ik.solve(robot, target, "sir", mask="position")
    assert ik.solve(robot, target, "clik", mask="position").success


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (('multiplier="-2"', 'multiplier="1e300"'), "at most 1e\\+06 in size"),
        (
            ('<mimic joint="finger1"/>', '<mimic joint="finger1"/><mimic joint="j1"/>'),
            "more than one <mimic>",
        ),
    ],
)
def test_mimic_relations_too_large_or_doubled_are_refused(change, message):
    with pytest.raises(URDFError, match=message):
        armplan.load_robot(GRIPPER.replace(*change))


@pytest.mark.parametrize("locked", [(), ("finger1",)])
def test_mimic_limit_errors_name_the_file(tmp_path, locked):
    path = tmp_path / "bad.urdf"
    path.write_text(_follower_limited(3.0, 4.0, "0.5"))
    with pytest.raises(URDFError, match=r"bad\.urdf: mimic joint 'j2'"):
        armplan.load_robot(str(path), locked_joints=list(locked))


def test_a_joint_locked_twice_is_refused():
    with pytest.raises(URDFError, match=r"\['finger1'\] are given more than once; give each"):
        armplan.load_robot(GRIPPER, locked_joints=["finger1", "finger1"])


def test_a_mimic_chain_whose_relation_grows_too_large_is_refused():
    """1e6 per hop is allowed; composed along a chain it overflows: the resolved relation is
    checked too."""
    xml = GRIPPER.replace('multiplier="-2" offset="0.1"', 'multiplier="1e6"').replace(
        '<mimic joint="finger1"/>', '<mimic joint="j2" multiplier="1e6"/>'
    )
    with pytest.raises(URDFError, match="must stay within 1e\\+06"):
        armplan.load_robot(xml)
