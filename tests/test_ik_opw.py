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
