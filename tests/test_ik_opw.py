"""The OPW analytic oracle against Pinocchio FK."""

from __future__ import annotations

import math

import numpy as np
import pytest

import armplan
from armplan import Pose, ik
from armplan.ik.opw import opw_branches, polished_branches


def test_all_eight_branches_reproduce_the_pose(irb120):
    worst = 0.0
    for q in irb120.random_configurations(2000, seed=31):
        target = irb120.fk(q)
        assert opw_branches(irb120.opw, target).shape == (8, 6)
        branches = polished_branches(irb120, target)
        assert branches.shape == (8, 6)
        for b in branches:
            err = irb120.fk(b).error(target)
            worst = max(worst, err.position_m, err.rotation_rad)
    assert worst <= 1e-12, worst


def test_in_limit_set_contains_the_generating_configuration(irb120):
    for q in irb120.random_configurations(300, seed=32):
        res = ik.solve(irb120, irb120.fk(q), solver="opw")
        assert res.success and np.all(irb120.within_limits(res.solutions))
        assert np.min(np.abs(res.solutions - q).max(axis=1)) < 1e-9
        # joint 6 spans ±400°: its 2π copies inside the limits are separate solutions
        for s in res.solutions:
            for k in (-1, 1):
                copy = s.copy()
                copy[5] += 2 * k * math.pi
                if irb120.within_limits(copy):
                    assert np.min(np.abs(res.solutions - copy).max(axis=1)) < 1e-9


def test_singular_wrist_is_exact(irb120):
    q = np.array([0.3, 0.2, -0.4, 0.7, 0.0, -0.5])
    target = irb120.fk(q)
    res = ik.solve(irb120, target, solver="opw")
    assert res.success
    assert np.max(res.position_errors) < 1e-12 and np.max(res.rotation_errors) < 1e-12


def test_out_of_reach_is_unreachable(irb120):
    res = ik.solve(irb120, Pose.from_rpy([0.8, 0.0, 0.3], [0, 0, 0]), solver="opw")
    assert res.status == "unreachable" and len(res) == 0


def test_opw_needs_parameters(ur5):
    with pytest.raises(armplan.InvalidArgumentError, match="OPW parameters"):
        ik.solve(ur5, ur5.fk(np.zeros(6)), solver="opw")


def test_opw_tolerance_options_are_checked(irb120):
    target = irb120.fk(np.zeros(6))
    for name in ("verify_tol", "singular_tol", "shoulder_tol", "duplicate_tol"):
        with pytest.raises(armplan.InvalidArgumentError, match="shoulder_tol and duplicate_tol"):
            ik.solve(irb120, target, solver="opw", **{name: 0.0})


def test_the_compiled_path_gives_the_numpy_paths_solutions(irb120):
    """OPW's kernel (the common case compiled) against its numpy path: the same status and
    solutions in the same order, on random poses and poses next to the wrist's singular set,
    the stretched arm and the joint limits (where the kernel declines, the numpy path runs)."""
    rng = np.random.default_rng(21)
    Q = irb120.random_configurations(400, rng)
    Q[:60, 4] = rng.choice([0.0, 1e-12, 1e-9, 1e-7, 1e-5], 60)
    Q[60:120, 2] = -np.pi / 2 + np.arctan(0.07 / 0.302) + rng.choice([1e-9, 1e-7, 1e-5], 60)
    joints = rng.integers(0, 6, 60)
    rows = 120 + np.arange(60)
    Q[rows, joints] = np.where(
        rng.random(60) < 0.5, irb120.lower[joints] + 1e-4, irb120.upper[joints] - 1e-4
    )
    compared = 0
    for q in Q:
        target = irb120.fk(q)
        fast = ik.solve(irb120, target, solver="opw")
        slow = ik.solve(irb120, target, solver="opw", kernel=False)
        assert fast.status == slow.status and fast.solutions.shape == slow.solutions.shape, q
        np.testing.assert_allclose(fast.solutions, slow.solutions, atol=1e-12)
        assert len(fast.families) == len(slow.families)
        compared += len(fast.solutions)
    assert compared > 3000
    far = ik.solve(irb120, Pose.from_rpy([2.0, 0, 0.5], [0, 0, 0]), solver="opw")
    assert far.status == "unreachable" and len(far) == 0


@pytest.mark.parametrize("kernel", [True, False])
@pytest.mark.parametrize("j", [1, 2, 4])
def test_errors_reported_are_those_of_the_rows_returned_at_a_limit(irb120, kernel, j):
    """A solution 5e-13 rad past a limit is clamped onto it (COPY_TOL): its reported errors
    are those of the clamped row, by Pinocchio's FK, to rounding."""
    q = irb120.random_configuration(40 + j)
    q[j] = irb120.upper[j] + 5e-13
    target = irb120.fk(q)
    res = ik.solve(irb120, target, solver="opw", kernel=kernel)
    assert res.success
    for s, pe, re in zip(res.solutions, res.position_errors, res.rotation_errors, strict=True):
        err = irb120.fk(s).error(target)
        assert pe == pytest.approx(err.position_m, abs=2e-15)  # the FK rounding
        assert re == pytest.approx(err.rotation_rad, abs=2e-15)
    assert np.any(res.solutions[:, j] == irb120.upper[j])  # one clamped onto the limit
