"""Pose: constructors, accessors, algebra and error metrics against plain matrix algebra."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import given
from hypothesis import strategies as st

from armplan import Pose
from armplan.errors import InvalidArgumentError, NonFiniteError, QuaternionError, ShapeError


def random_pose(rng: np.random.Generator) -> Pose:
    q = rng.normal(size=4)
    return Pose.from_quaternion(rng.uniform(-1, 1, 3), q / np.linalg.norm(q))


seeds = st.integers(0, 2**32 - 1)


@given(seeds)
def test_all_representations_round_trip(seed):
    rng = np.random.default_rng(seed)
    pose = random_pose(rng)
    p = pose.position
    for other in (
        Pose.from_matrix(pose.matrix),
        Pose.from_rotation(p, pose.rotation),
        Pose.from_quaternion(p, pose.quaternion_wxyz),
        Pose.from_euler(p, pose.euler("ZYX"), "ZYX"),
        Pose.from_euler(p, pose.euler("ZYZ"), "ZYZ"),
        Pose.from_rpy(p, pose.rpy),
    ):
        err = pose.error(other)
        assert err.position_m == 0.0
        assert err.rotation_rad < 1e-12


@given(seeds)
def test_composition_and_inverse_match_matrices_and_pinocchio(seed):
    rng = np.random.default_rng(seed)
    a, b = random_pose(rng), random_pose(rng)
    np.testing.assert_allclose((a @ b).matrix, a.matrix @ b.matrix, atol=1e-14)
    np.testing.assert_allclose(a.inverse().matrix, np.linalg.inv(a.matrix), atol=1e-12)
    pa, pb = pin.SE3(a.rotation, a.position), pin.SE3(b.rotation, b.position)
    np.testing.assert_allclose((a @ b).matrix, (pa * pb).homogeneous, atol=1e-14)
    assert (a @ a.inverse()).isclose(Pose.identity(), 1e-12, 1e-12)


def test_error_metrics_closed_form():
    a = Pose.from_rpy([0.1, 0.2, 0.3], [0.0, 0.0, 0.2])
    b = Pose.from_rpy([0.1, 0.2, 0.8], [0.0, 0.0, -0.5])
    err = a.error(b)
    assert err.position_m == pytest.approx(0.5, abs=1e-15)
    assert err.rotation_rad == pytest.approx(0.7, abs=1e-14)


def test_pinocchio_xyzquat_order():
    pose = Pose.from_quaternion([1, 2, 3], [0.5, 0.5, 0.5, 0.5])
    v = pin.SE3ToXYZQUAT(pin.SE3(pose.rotation, pose.position))
    np.testing.assert_allclose(v[3:], [0.5, 0.5, 0.5, 0.5])  # symmetric: check a skewed one
    pose = Pose.from_rpy([1, 2, 3], [0.3, -0.2, 1.1])
    v = pin.SE3ToXYZQUAT(pin.SE3(pose.rotation, pose.position))
    np.testing.assert_allclose(
        v[3:], np.r_[pose.quaternion_wxyz[1:], pose.quaternion_wxyz[0]] * np.sign(v[6]), atol=1e-15
    )
    assert Pose.from_xyzquat_pinocchio(v).isclose(pose, 1e-15, 1e-12)


def test_gimbal_lock_rpy_is_sane():
    pose = Pose.from_rpy([0, 0, 0], [0.4, math.pi / 2, 0.1])
    r, p, y = pose.rpy
    assert r == 0.0 and p == pytest.approx(math.pi / 2)
    assert Pose.from_rpy([0, 0, 0], [r, p, y]).isclose(pose, 0, 1e-7)


def test_arrays_are_read_only_and_frozen():
    pose = Pose.from_rpy([1, 2, 3], [0.1, 0.2, 0.3])
    with pytest.raises(ValueError):
        pose.position[0] = 5.0
    with pytest.raises(AttributeError):
        pose.position = np.zeros(3)  # type: ignore[misc]


def test_transform_points():
    pose = Pose.from_rpy([1, 0, 0], [0, 0, math.pi / 2])
    np.testing.assert_allclose(
        pose.transform_points([[1, 0, 0], [0, 1, 0]]), [[1, 1, 0], [0, 0, 0]], atol=1e-15
    )


def test_pose_errors():
    with pytest.raises(NonFiniteError, match="position"):
        Pose.from_rpy([np.nan, 0, 0], [0, 0, 0])
    with pytest.raises(NonFiniteError, match="finite"):
        Pose.from_quaternion([0, 0, 0], [np.inf, 0, 0, 0])
    with pytest.raises(ShapeError, match=r"\(3,\)"):
        Pose.from_rpy([0, 0], [0, 0, 0])
    with pytest.raises(QuaternionError, match="norm"):
        Pose.from_quaternion([0, 0, 0], [1, 0.1, 0, 0])
    with pytest.raises(InvalidArgumentError, match=r"\[0, 0, 0, 1\]"):
        Pose.from_matrix(np.ones((4, 4)))
    with pytest.raises(ShapeError, match=r"\(4, 4\)"):
        Pose.from_matrix(np.eye(3))
    assert Pose.from_quaternion([0, 0, 0], [3, 0, 0, 0], normalize=True).isclose(Pose.identity())


def test_printed_quaternions_are_taken_as_meant_and_far_ones_are_not():
    """A quaternion rounded to four decimals (what `make demo` prints) is rescaled silently
    and gives the rotation of the exact one to ~1e-4; one off by 1e-2 is still an error; the
    norm survives components of 1e200 and 1e-160 (scaled by the largest first)."""
    rng = np.random.default_rng(5)
    for _ in range(200):
        q = rng.normal(size=4)
        q /= np.linalg.norm(q)
        exact = Pose.from_quaternion([0, 0, 0], q)
        printed = Pose.from_quaternion([0, 0, 0], np.round(q, 4))
        assert exact.error(printed).rotation_rad < 3e-4
    with pytest.raises(QuaternionError, match="must be 1 within 0.001"):
        Pose.from_quaternion([0, 0, 0], [1.01, 0, 0, 0])
    half = np.sqrt(0.5)
    huge = Pose.from_quaternion([0, 0, 0], [1e200, 0, 1e200, 0], normalize=True)
    tiny = Pose.from_quaternion([0, 0, 0], [1e-160, 0, 1e-160, 0], normalize=True)
    expected = Pose.from_quaternion([0, 0, 0], [half, 0, half, 0])
    assert huge.isclose(expected) and tiny.isclose(expected)


def test_rounded_rotation_matrices_are_projected_and_far_ones_refused(irb120):
    """A 4×4 target rounded to 8 decimals is solved by every solver (kept as given it was
    "unreachable" for SIR on 29 of 30 poses and for OPW and CLIK on all); the stored rotation
    is the nearest one (orthonormal to rounding); 1e-2 off orthonormal is still an error."""
    from armplan import ik
    from armplan.errors import RotationError

    rng = np.random.default_rng(2)
    for q in irb120.random_configurations(10, rng):
        T = np.round(irb120.fk(q).matrix, 8)
        pose = Pose.from_matrix(T)
        assert np.abs(pose.rotation.T @ pose.rotation - np.eye(3)).max() < 1e-14
        assert np.abs(pose.rotation - T[:3, :3]).max() < 1e-8
        for solver in ("sir", "opw", "clik"):
            assert ik.solve(irb120, T, solver=solver, seed=0).success, solver
    R = np.eye(3)
    R[0, 1] = 1e-2
    with pytest.raises(RotationError, match="not orthonormal"):
        Pose.from_rotation([0, 0, 0], R)
    exact = Pose.from_rpy([0, 0, 0], [0.3, 0.2, 0.1])
    assert np.array_equal(Pose.from_rotation([0, 0, 0], exact.rotation).rotation, exact.rotation)
