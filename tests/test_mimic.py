"""Mimic joints: not degrees of freedom, moved by their master, checked against Pinocchio's own
mimic joints (``buildModelFromXML(..., mimic=True)``) and finite differences."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import armplan
from armplan.errors import URDFError
from armplan.planning.space import sweep_radii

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


def _pinocchio_mimic(xml: str) -> tuple[pin.Model, pin.Data]:
    model = pin.buildModelFromXML(xml, mimic=True)
    return model, model.createData()


def test_mimic_joints_are_not_degrees_of_freedom_and_follow_their_master():
    robot = armplan.load_robot(GRIPPER, ee_frame="tip")
    assert robot.dof == 2
    assert robot.joint_names == ("j1", "finger1")
    assert robot.mimic["j2"] == (("j1", -2.0, 0.1))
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
def test_jacobians_sum_a_mimic_joints_column_into_its_master(frame):
    robot = armplan.load_robot(GRIPPER, ee_frame="tip")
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
    # both fingers move with the one DOF: its sweep bound counts both (1 m per m each)
    assert sweep_radii(robot)[-1] == pytest.approx(2.0)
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
