"""Rotation conversions: round trips (hypothesis), Pinocchio as the independent reference,
and the documented behaviour at gimbal lock."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import given
from hypothesis import strategies as st

from armplan import rotations as rot
from armplan.errors import InvalidArgumentError, QuaternionError, RotationError, ShapeError

finite = st.floats(-1.0, 1.0, allow_nan=False, allow_infinity=False)


@st.composite
def unit_quaternions(draw):
    v = np.array([draw(finite) for _ in range(4)])
    if np.linalg.norm(v) < 1e-3:
        v = np.array([1.0, 0.0, 0.0, 0.0])
    return v / np.linalg.norm(v)


angle = st.floats(-math.pi, math.pi, allow_nan=False)


@given(unit_quaternions())
def test_quaternion_matrix_round_trip_and_pinocchio(q):
    R = rot.matrix_from_quaternion(q)
    # Pinocchio's constructor takes (w, x, y, z); it stores (x, y, z, w)
    R_pin = pin.Quaternion(q[0], q[1], q[2], q[3]).toRotationMatrix()
    np.testing.assert_allclose(R, R_pin, atol=1e-14)
    back = rot.quaternion_from_matrix(R)
    assert back[0] >= 0
    # q and -q are the same rotation
    assert min(np.abs(back - q).max(), np.abs(back + q).max()) < 1e-12


def test_order_conversion_matches_pinocchio_storage():
    q_wxyz = np.array([0.5, 0.5, -0.5, 0.5])
    stored = pin.Quaternion(*q_wxyz).coeffs()  # Eigen storage order (x, y, z, w)
    np.testing.assert_array_equal(rot.wxyz_to_xyzw(q_wxyz), stored)
    np.testing.assert_array_equal(rot.xyzw_to_wxyz(stored), q_wxyz)


@given(angle, st.floats(-math.pi / 2 + 1e-3, math.pi / 2 - 1e-3), angle)
def test_zyx_round_trip(a, b, c):
    R = rot.matrix_from_euler([a, b, c], "ZYX")
    np.testing.assert_allclose(rot.euler_from_matrix(R, "ZYX"), [a, b, c], atol=1e-9)
    # URDF rpy is ZYX reversed: compare with Pinocchio's rpy
    np.testing.assert_allclose(pin.rpy.rpyToMatrix(c, b, a), R, atol=1e-14)


@given(angle, st.floats(1e-3, math.pi - 1e-3), angle)
def test_zyz_round_trip(a, b, c):
    R = rot.matrix_from_euler([a, b, c], "ZYZ")
    np.testing.assert_allclose(rot.euler_from_matrix(R, "ZYZ"), [a, b, c], atol=1e-9)
    np.testing.assert_allclose(R, rot.rot_z(a) @ rot.rot_y(b) @ rot.rot_z(c), atol=1e-15)


@given(angle, st.sampled_from([math.pi / 2, -math.pi / 2]), angle)
def test_zyx_gimbal_lock_returns_c_zero_and_reproduces(a, b, c):
    R = rot.matrix_from_euler([a, b, c], "ZYX")
    out = rot.euler_from_matrix(R, "ZYX")
    assert out[2] == 0.0
    assert abs(out[1] - b) < 1e-7
    np.testing.assert_allclose(rot.matrix_from_euler(out, "ZYX"), R, atol=1e-9)


@given(angle, st.sampled_from([0.0, math.pi]), angle)
def test_zyz_gimbal_lock_returns_c_zero_and_reproduces(a, b, c):
    R = rot.matrix_from_euler([a, b, c], "ZYZ")
    out = rot.euler_from_matrix(R, "ZYZ")
    assert out[2] == 0.0
    np.testing.assert_allclose(rot.matrix_from_euler(out, "ZYZ"), R, atol=1e-12)


@given(unit_quaternions())
def test_rotation_angle_matches_pinocchio_log3(q):
    R = rot.matrix_from_quaternion(q)
    assert abs(rot.rotation_angle(R) - np.linalg.norm(pin.log3(R))) < 1e-9


@pytest.mark.parametrize("theta", [0.0, 1e-12, 1e-8, 0.3, math.pi - 1e-9, math.pi])
def test_rotation_angle_precise_at_the_ends(theta):
    axis = np.array([1.0, 2.0, -0.5]) / np.linalg.norm([1.0, 2.0, -0.5])
    R = pin.exp3(axis * theta)
    assert abs(rot.rotation_angle(R) - theta) <= 1e-15 + 1e-12 * theta


def test_quaternion_errors():
    with pytest.raises(QuaternionError, match="norm"):
        rot.matrix_from_quaternion([1.0, 0.0, 0.0, 0.1])  # norm 1.005
    with pytest.raises(QuaternionError, match="zero"):
        rot.matrix_from_quaternion([0.0, 0.0, 0.0, 0.0], normalize=True)
    R = rot.matrix_from_quaternion([2.0, 0.0, 0.0, 0.0], normalize=True)
    np.testing.assert_array_equal(R, np.eye(3))
    # inside the 1e-3 tolerance the quaternion is accepted and renormalised
    np.testing.assert_array_equal(
        rot.matrix_from_quaternion([1.0 + 9e-4, 0.0, 0.0, 0.0]), np.eye(3)
    )
    with pytest.raises(ShapeError, match=r"\(4,\)"):
        rot.matrix_from_quaternion([1.0, 0.0, 0.0])


def test_rotation_and_order_errors():
    with pytest.raises(RotationError, match="orthonormal"):
        rot.check_rotation(np.diag([1.0, 1.0, 1.1]))
    with pytest.raises(RotationError, match="determinant"):
        rot.check_rotation(np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(InvalidArgumentError, match="ZYX"):
        rot.matrix_from_euler([0, 0, 0], "XYZ")
    with pytest.raises(InvalidArgumentError, match="ZYZ"):
        rot.euler_from_matrix(np.eye(3), "XYX")
