"""Robot model: FK against independent references, Jacobians against finite differences,
batched FK against Pinocchio, limits, generated arms and the IRB 120 description."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest
import yourdfpy

import armplan
from armplan import Pose, Robot
from armplan.errors import JointLimitError, NonFiniteError, ShapeError, UnknownFrameError
from armplan.robot.dh import dh_transform
from armplan.robot.loaders import builtin_urdf_dir
from armplan.robot.planar import planar_arm_urdf

IRB120_DH = dict(
    d=[0.290, 0, 0, 0.302, 0, 0.072],
    a=[0, 0.270, 0.070, 0, 0, 0],
    alpha=[-math.pi / 2, 0, -math.pi / 2, math.pi / 2, -math.pi / 2, 0],
    theta_offset=[0, -math.pi / 2, 0, 0, 0, math.pi],
)
IRB120_TABLE = {  # IRB120.md: lower, upper [rad], max velocity [rad/s]
    "joint_1": (-2.87979, 2.87979, 4.36332),
    "joint_2": (-1.91986, 1.91986, 4.36332),
    "joint_3": (-1.91986, 1.22173, 4.36332),
    "joint_4": (-2.79253, 2.79253, 5.58505),
    "joint_5": (-2.094395, 2.094395, 5.58505),
    "joint_6": (-6.98132, 6.98132, 7.33038),
}


KINDS_XML = """<robot name="kinds">
      <link name="a"/><link name="b"/><link name="c"/><link name="d"/><link name="e"/>
      <joint name="slide" type="prismatic"><parent link="a"/><child link="b"/>
        <origin xyz="0.1 0.2 0.3" rpy="0.1 0.2 0.3"/><axis xyz="0.3 0.5 0.8"/>
        <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
      <joint name="tilted" type="revolute"><parent link="b"/><child link="c"/>
        <origin xyz="0.1 0 0.3" rpy="0.4 0.2 0.3"/><axis xyz="0.3 -0.5 0.8"/>
        <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
      <joint name="spin" type="continuous"><parent link="c"/><child link="d"/>
        <origin xyz="0.1 0.5 0.3" rpy="0.4 0.2 0.3"/><axis xyz="0 0 1"/></joint>
      <joint name="tip" type="fixed"><parent link="d"/><child link="e"/>
        <origin xyz="0.2 0 0" rpy="0 1 0"/></joint>
    </robot>"""  # prismatic, unaligned revolute, continuous and fixed joints


def dh_fk(q: np.ndarray) -> np.ndarray:
    T = np.eye(4)
    for i in range(6):
        T = T @ dh_transform(
            q[i] + IRB120_DH["theta_offset"][i],
            IRB120_DH["d"][i],
            IRB120_DH["a"][i],
            IRB120_DH["alpha"][i],
        )
    return T


def closed_form_position_mm(q: np.ndarray, R: np.ndarray) -> np.ndarray:
    """IRB120.md's closed-form tool0 position [mm]; R is tool0's rotation."""
    c1, s1 = math.cos(q[0]), math.sin(q[0])
    s2, c2 = math.sin(q[1]), math.cos(q[1])
    s23, c23 = math.sin(q[1] + q[2]), math.cos(q[1] + q[2])
    px = 70 * c1 * s23 + 270 * c1 * s2 + 302 * c1 * c23 + 72 * R[0, 2]
    py = 70 * s1 * s23 + 270 * s1 * s2 + 302 * s1 * c23 + 72 * R[1, 2]
    pz = -302 * s23 + 70 * c23 + 270 * c2 + 290 + 72 * R[2, 2]
    return np.array([px, py, pz])


def test_irb120_home_pose(irb120):
    pose = irb120.fk(np.zeros(6))
    np.testing.assert_allclose(pose.position, [0.374, 0.0, 0.630], atol=1e-15)
    np.testing.assert_allclose(
        pose.quaternion_wxyz, [math.sqrt(0.5), 0, math.sqrt(0.5), 0], atol=1e-15
    )


def test_irb120_limits_and_names_match_the_table(irb120):
    assert irb120.joint_names == tuple(IRB120_TABLE)
    lo, hi, vel = (np.array(c) for c in zip(*IRB120_TABLE.values(), strict=True))
    np.testing.assert_array_equal(irb120.lower, lo)
    np.testing.assert_array_equal(irb120.upper, hi)
    np.testing.assert_array_equal(irb120.velocity_limits, vel)
    assert irb120.ee_frame == "tool0" and "flange" in irb120.frame_names


def test_irb120_fk_matches_yourdfpy_closed_form_and_dh(irb120):
    urdf = yourdfpy.URDF.load(
        str(builtin_urdf_dir() / "irb120.urdf"),
        load_meshes=False,
        build_scene_graph=True,
        load_collision_meshes=False,
    )
    Q = irb120.random_configurations(1000, seed=20261213)
    worst = {"yourdfpy": 0.0, "closed form": 0.0, "dh": 0.0}
    for q in Q:
        pose = irb120.fk(q)
        urdf.update_cfg(q)
        T = urdf.get_transform("tool0", "base_link")
        worst["yourdfpy"] = max(worst["yourdfpy"], np.abs(T - pose.matrix).max())
        T_dh = dh_fk(q)
        worst["dh"] = max(worst["dh"], np.abs(T_dh - pose.matrix).max())
        # the closed form needs R13, R23, R33: take them from the DH product (independent)
        p_mm = closed_form_position_mm(q, T_dh[:3, :3])
        worst["closed form"] = max(worst["closed form"], np.abs(p_mm / 1e3 - pose.position).max())
    assert all(v < 1e-9 for v in worst.values()), worst


def test_from_dh_reproduces_irb120_tool0(irb120):
    dh = Robot.from_dh(**IRB120_DH, lower=irb120.lower, upper=irb120.upper, name="irb120_dh")
    assert dh.ee_frame == "tool0" and dh.dof == 6
    np.testing.assert_array_equal(dh.lower, irb120.lower)
    for q in irb120.random_configurations(300, seed=3):
        assert dh.fk(q).isclose(irb120.fk(q), 1e-12, 1e-12)


@pytest.mark.parametrize("name", ["irb120", "ur5", "panda", "planar2r", "planar3r"])
def test_fk_batch_equals_fk_row_by_row(robots, name):
    robot = robots[name]
    Q = robot.random_configurations(500, seed=7)
    batch = robot.fk_batch(Q)
    assert batch.position.shape == (500, 3) and batch.rotation.shape == (500, 3, 3)
    for i, q in enumerate(Q):
        pose = robot.fk(q)
        assert np.abs(batch.position[i] - pose.position).max() < 1e-12
        assert np.abs(batch.rotation[i] - pose.rotation).max() < 1e-12


def test_fk_batch_other_frames_and_joint_kinds():
    robot = armplan.load_robot(KINDS_XML)
    assert robot.dof == 3 and robot.model.nq == 4  # the continuous joint is (cos, sin)
    assert robot.lower[2] == -np.inf and robot.upper[2] == np.inf
    Q = robot.random_configurations(200, seed=1)
    for frame in ("e", "c", "b"):
        batch = robot.fk_batch(Q, frame)
        for i, q in enumerate(Q):
            assert robot.fk(q, frame).isclose(
                Pose(batch.position[i], batch.rotation[i]), 1e-12, 1e-12
            )


def _numeric_jacobian(robot: Robot, q: np.ndarray, reference: str, h: float = 1e-6):
    J = np.zeros((6, robot.dof))
    p0 = robot.fk(q)
    for k in range(robot.dof):
        dq = np.zeros(robot.dof)
        dq[k] = h
        a, b = robot.fk(q + dq), robot.fk(q - dq)
        v = (a.position - b.position) / (2 * h)  # velocity of the frame origin, base axes
        w = pin.log3(a.rotation @ b.rotation.T) / (2 * h)  # angular velocity, base axes
        if reference == "local_world_aligned":
            J[:, k] = np.r_[v, w]
        elif reference == "local":
            J[:, k] = np.r_[p0.rotation.T @ v, p0.rotation.T @ w]
        else:  # world: spatial twist, linear part = velocity of the point at the base origin
            J[:, k] = np.r_[v - np.cross(w, p0.position), w]
    return J


@pytest.mark.parametrize("reference", ["world", "local", "local_world_aligned"])
@pytest.mark.parametrize("name", ["irb120", "ur5", "panda", "planar3r"])
def test_jacobian_matches_central_differences(robots, name, reference):
    robot = robots[name]
    for q in robot.random_configurations(10, seed=11):
        J = robot.jacobian(q, reference=reference)
        assert J.shape == (6, robot.dof)
        np.testing.assert_allclose(J, _numeric_jacobian(robot, q, reference), atol=1e-8)


def test_jacobian_of_another_frame_and_bad_reference(irb120):
    q = irb120.random_configuration(0)
    J = irb120.jacobian(q, frame="link_3")
    assert np.all(J[:, 3:] == 0)  # joints after link_3 do not move it
    with pytest.raises(armplan.InvalidArgumentError, match="local_world_aligned"):
        irb120.jacobian(q, reference="body")


def test_limits_and_sampling(irb120, ur5):
    Q = irb120.random_configurations(2000, seed=5)
    assert np.all(irb120.within_limits(Q))
    assert np.array_equal(Q, irb120.random_configurations(2000, seed=5))
    q = np.zeros(6)
    q[2] = 1.3  # joint_3's upper limit is 1.22173
    assert not irb120.within_limits(q)
    with pytest.raises(JointLimitError, match=r"joint_3.*1\.22173"):
        irb120.require_within_limits(q)
    np.testing.assert_array_equal(irb120.clamp(q)[2], irb120.upper[2])
    assert ur5.dof == 6 and ur5.ee_frame == "tool0"


def test_input_errors(irb120):
    with pytest.raises(ShapeError, match=r"expected|must have shape \(6,\), got \(5,\)"):
        irb120.fk(np.zeros(5))
    with pytest.raises(ShapeError, match=r"\(N, 6\)"):
        irb120.fk_batch(np.zeros((4, 5)))
    with pytest.raises(NonFiniteError, match="finite"):
        irb120.fk([0, 0, np.nan, 0, 0, 0])
    with pytest.raises(UnknownFrameError, match="tool0"):
        irb120.fk(np.zeros(6), frame="gripper")
    with pytest.raises(armplan.InvalidArgumentError, match=">= 0"):
        irb120.random_configurations(-1)


def test_fk_frames_agree_with_fk(irb120):
    q = irb120.random_configuration(9)
    frames = irb120.fk_frames(q)
    assert set(frames) == set(irb120.frame_names)
    assert frames["tool0"].isclose(irb120.fk(q), 0, 0)
    assert frames["flange"].isclose(irb120.fk(q, "flange"), 0, 0)


def test_irb120_collision_geometry_and_self_collision_pairs(irb120):
    geom = irb120.collision_model
    assert geom.ngeoms == 14  # every primitive in IRB120.md parsed (none silently dropped)
    names = {
        geom.geometryObjects[p.first].name.rsplit("_", 1)[0]
        + "|"
        + geom.geometryObjects[p.second].name.rsplit("_", 1)[0]
        for p in geom.collisionPairs
    }
    adjacent = {
        "base_link|link_1",
        "link_1|link_2",
        "link_2|link_3",
        "link_3|link_4",
        "link_4|link_5",
        "link_5|link_6",
    }
    assert not names & adjacent
    # at q = 0 the kept pairs are all free, and every overlap with all pairs is adjacent
    data = irb120.model.createData()
    full = pin.GeometryModel()
    for obj in geom.geometryObjects:
        full.addGeometryObject(obj)
    full.addAllCollisionPairs()
    from armplan.collision.world import reliable_requests

    for gm in (geom, full):
        gd = reliable_requests(gm.createData())
        pin.computeCollisions(irb120.model, data, gm, gd, np.zeros(6), False)
        hits = {
            gm.geometryObjects[p.first].name.rsplit("_", 1)[0]
            + "|"
            + gm.geometryObjects[p.second].name.rsplit("_", 1)[0]
            for k, p in enumerate(gm.collisionPairs)
            if gd.collisionResults[k].isCollision()
        }
        assert hits <= adjacent
        if gm is full:
            assert hits  # the adjacent links do touch


@pytest.mark.parametrize(
    ("file", "lengths"), [("planar_2r.urdf", (1.0, 0.8)), ("planar_3r.urdf", (1.0, 0.8, 0.5))]
)
def test_planar_files_are_the_builder_output(file, lengths):
    name = file.removesuffix(".urdf")
    text = (builtin_urdf_dir() / file).read_text()
    assert text == planar_arm_urdf(lengths, 0.05, name)


@pytest.mark.parametrize("lengths", [(1.0, 0.8), (0.7, 0.4, 0.3), (2.0,)])
def test_planar_arm_closed_form(lengths):
    robot = Robot.planar(lengths, link_radius=0.1)
    assert robot.dof == len(lengths) and robot.collision_model.ngeoms == len(lengths)
    for q in robot.random_configurations(100, seed=2):
        angles = np.cumsum(q)
        x = sum(length * math.cos(a) for length, a in zip(lengths, angles, strict=True))
        y = sum(length * math.sin(a) for length, a in zip(lengths, angles, strict=True))
        pose = robot.fk(q)
        np.testing.assert_allclose(pose.position, [x, y, 0.0], atol=1e-14)
        assert abs(pose.rpy[2] - math.remainder(angles[-1], 2 * math.pi)) < 1e-12
    assert Robot.planar(lengths, link_radius=0.0).collision_model.ngeoms == 0


def test_planar_builder_errors():
    with pytest.raises(armplan.InvalidArgumentError, match=r"\(0, 1000\] m"):
        planar_arm_urdf((1.0, -0.5))
    with pytest.raises(armplan.InvalidArgumentError, match=r"\(0, 1000\] m"):
        planar_arm_urdf((1.0, 1e300))  # a unit mistake; its geometry overflowed
    with pytest.raises(armplan.InvalidArgumentError, match=r"\[0, 1000\] m"):
        planar_arm_urdf((1.0,), link_radius=-0.1)
    with pytest.raises(armplan.InvalidArgumentError, match="at least one"):
        planar_arm_urdf(())


def test_dh_errors():
    with pytest.raises(ShapeError, match=r"\(3,\)"):
        Robot.from_dh([0, 0, 0], [0, 0], [0, 0, 0])
    with pytest.raises(armplan.InvalidArgumentError, match="lower limit"):
        Robot.from_dh([0], [1], [0], lower=[1.0], upper=[0.0])


@pytest.mark.parametrize("name", ["irb120", "ur5", "panda", "planar3r"])
def test_jacobian_batch_equals_pinocchio(robots, name):
    robot = robots[name]
    Q = robot.random_configurations(50, seed=13)
    batch, J = robot.jacobian_batch(Q)
    for i, q in enumerate(Q):
        np.testing.assert_allclose(J[i], robot.jacobian(q), atol=1e-12)
        assert np.abs(batch.position[i] - robot.fk(q).position).max() < 1e-12


def test_jacobian_batch_prismatic_unaligned_and_continuous():
    robot = armplan.load_robot(KINDS_XML)
    Q = robot.random_configurations(20, seed=2)
    _, J = robot.jacobian_batch(Q)
    for i, q in enumerate(Q):
        np.testing.assert_allclose(J[i], robot.jacobian(q), atol=1e-12)


def test_public_calls_are_safe_from_threads(irb120):
    """Four threads calling fk, jacobian and a collision world's checks at once give exactly
    the single-threaded answers (one shared Pinocchio Data gave 9 wrong poses in 8,000)."""
    from concurrent.futures import ThreadPoolExecutor

    from armplan.collision import Box, CollisionWorld

    world = CollisionWorld(
        irb120, [Box(size=[0.2, 0.2, 0.2], pose=Pose.from_rpy([0.4, 0, 0.3], [0, 0, 0]))]
    )
    Q = irb120.random_configurations(2000, np.random.default_rng(8))
    expected = [irb120.fk(q).matrix for q in Q]
    jac = [irb120.jacobian(q) for q in Q[:200]]
    hits = [world.in_collision(q) for q in Q]

    def work(k: int) -> tuple[int, int, int]:
        wrong_fk = sum(
            not np.array_equal(irb120.fk(q).matrix, e) for q, e in zip(Q, expected, strict=True)
        )
        wrong_j = sum(
            not np.array_equal(irb120.jacobian(q), j) for q, j in zip(Q[:200], jac, strict=True)
        )
        wrong_c = sum(world.in_collision(q) != h for q, h in zip(Q, hits, strict=True))
        return wrong_fk, wrong_j, wrong_c

    with ThreadPoolExecutor(4) as pool:
        results = list(pool.map(work, range(4)))
    assert results == [(0, 0, 0)] * 4
    assert 0 < sum(hits) < len(hits)  # the box is hit by some configurations: a real check


def test_non_finite_messages_name_the_entry_without_numpy_reprs(irb120):
    with pytest.raises(NonFiniteError) as err:
        irb120.fk([0, np.nan, 0, 0, 0, 0])
    assert str(err.value) == "q must be finite, got q[1] = nan"
    with pytest.raises(NonFiniteError, match=r"got Q\[1, 2\] = inf$"):
        irb120.fk_batch(np.array([[0.0] * 6, [0, 0, np.inf, 0, 0, 0]]))
