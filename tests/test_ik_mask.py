"""Partial targets (task masks): a planar 2R arm reaching a point, against its closed form."""

from __future__ import annotations

import math

import numpy as np
import pytest

import armplan
from armplan import Pose, ik
from armplan.errors import InvalidArgumentError


@pytest.fixture(scope="module")
def arm2r():
    robot = armplan.load_robot("planar2r")
    stretched = robot.fk([0.0, 0.0]).position
    bent = robot.fk([0.0, math.pi / 2]).position
    return robot, float(bent[0]), float(stretched[0] - bent[0])  # robot, l1, l2


def _closed_form(l1: float, l2: float, x: float, y: float) -> list[np.ndarray]:
    """Both elbow solutions of a 2R arm reaching (x, y) (one on the boundary, none outside)."""
    c2 = (x * x + y * y - l1 * l1 - l2 * l2) / (2 * l1 * l2)
    if abs(c2) > 1:
        return []
    out = []
    for t2 in sorted({math.acos(max(-1.0, min(1.0, c2))), -math.acos(max(-1.0, min(1.0, c2)))}):
        t1 = math.atan2(y, x) - math.atan2(l2 * math.sin(t2), l1 + l2 * math.cos(t2))
        out.append(np.array([math.remainder(t1, 2 * math.pi), t2]))
    return out


@pytest.mark.parametrize("solver", ["sir", "clik"])
@pytest.mark.parametrize("mask", ["xy", "position"])
def test_a_2r_arm_reaches_points_with_both_elbows(arm2r, solver, mask):
    robot, l1, l2 = arm2r
    rng = np.random.default_rng(7)
    options = {"distinct": True, "restarts": 12} if solver == "clik" else {}
    for _ in range(15):
        radius = rng.uniform(abs(l1 - l2) + 0.05, l1 + l2 - 0.05)
        angle = rng.uniform(-math.pi, math.pi)
        x, y = radius * math.cos(angle), radius * math.sin(angle)
        target = Pose.from_rpy([x, y, 0.0], [0.0, 0.0, 0.0])
        result = ik.solve(robot, target, solver=solver, mask=mask, seed=1, **options)
        expected = _closed_form(l1, l2, x, y)
        assert result.status == "solved" and len(expected) == 2
        assert result.mask == mask
        found = np.array(
            [np.remainder(q + math.pi, 2 * math.pi) - math.pi for q in result.solutions]
        )
        for q in expected:
            assert np.min(np.abs(found - q).max(axis=1)) < 1e-9, (x, y, found, q)
        assert len(result) == 2 and np.all(result.rotation_errors == 0.0)
        assert np.all(result.position_errors <= 1e-10)


def test_sir_gives_one_solution_on_the_boundary_and_none_outside(arm2r):
    robot, l1, l2 = arm2r
    reach = l1 + l2
    on = Pose.from_rpy([reach * math.cos(0.4), reach * math.sin(0.4), 0.0], [0, 0, 0])
    result = ik.solve(robot, on, solver="sir", mask="xy")
    assert result.status == "solved" and len(result) == 1
    np.testing.assert_allclose(result.solutions[0], [0.4, 0.0], atol=1e-6)
    outside = Pose.from_rpy([reach + 1e-3, 0.0, 0.0], [0, 0, 0])
    assert ik.solve(robot, outside, solver="sir", mask="xy").status == "unreachable"
    above = Pose.from_rpy([0.5 * reach, 0.0, 0.3], [0, 0, 0])  # off the arm's plane
    assert ik.solve(robot, above, solver="sir", mask="position").status == "unreachable"
    assert ik.solve(robot, above, solver="sir", mask="xy").status == "solved"


def test_a_redundant_point_task_is_sampled_along_its_family():
    """A planar 3R arm reaching a point (2 constraints, 3 joints): SIR samples the family,
    each sample exact and at least min_separation (0.1 rad) from the others."""
    robot = armplan.load_robot("planar3r")
    point = Pose.from_rpy(robot.fk([0.3, 0.6, -0.4]).position, [0, 0, 0])
    result = ik.solve(robot, point, solver="sir", mask="xy", seed=0)
    assert result.status == "solved" and len(result) >= 4
    for q in result.solutions:
        assert np.linalg.norm(robot.fk(q).position[:2] - point.position[:2]) <= 1e-9
    apart = [
        np.abs(a - b).max()
        for i, a in enumerate(result.solutions)
        for b in result.solutions[i + 1 :]
    ]
    assert min(apart) >= 0.1


def test_masks_that_cannot_be_solved_as_asked_are_refused(arm2r, irb120):
    with pytest.raises(InvalidArgumentError, match="full pose only"):
        ik.solve(irb120, irb120.fk(np.zeros(6)), solver="opw", mask="position")
    with pytest.raises(InvalidArgumentError, match="unknown mask 'xyz'; masks: pose"):
        ik.solve(irb120, Pose.identity(), mask="xyz")
    with pytest.raises(InvalidArgumentError, match="rotation entries must be all"):
        ik.solve(irb120, Pose.identity(), mask=[1, 1, 1, 1, 0, 0])
    with pytest.raises(InvalidArgumentError, match="constrains nothing"):
        ik.solve(irb120, Pose.identity(), mask=[0] * 6)
    for bad in ([1, 1, 1], np.ones((2, 3), dtype=bool), 5, [1, 1, 1, 0, 0, 0.5], ["a"] * 6):
        with pytest.raises(InvalidArgumentError, match="mask must be a name"):
            ik.solve(irb120, Pose.identity(), mask=bad)
    with pytest.raises(InvalidArgumentError, match="structure='wrist' solves full poses"):
        ik.solve(irb120, Pose.identity(), solver="sir", mask="position", structure="wrist")


def test_clik_reaches_a_point_with_a_redundant_arm(irb120):
    """Position only on the 6-joint IRB 120: CLIK returns one solution placing the tool0
    origin to 1e-10 m, whatever the orientation."""
    q = irb120.random_configuration(3)
    point = Pose.from_rpy(irb120.fk(q).position, [0.3, -1.0, 2.0])
    result = ik.solve(irb120, point, solver="clik", mask="position", seed=0)
    assert result.success
    reached = irb120.fk(result.solutions[0]).position
    assert np.linalg.norm(reached - point.position) <= 1e-10
