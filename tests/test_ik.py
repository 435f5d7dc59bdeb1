"""The IK API, the registry and CLIK."""

from __future__ import annotations

from dataclasses import FrozenInstanceError, dataclass

import numpy as np
import pytest

import armplan
from armplan import IKResult, IKStatus, Pose, ik
from armplan.errors import (
    InvalidArgumentError,
    JointLimitError,
    ShapeError,
    UnknownFrameError,
    UnknownSolverError,
)


def test_clik_on_200_random_reachable_irb120_targets(irb120):
    targets = irb120.random_configurations(200, seed=2024)
    rng = np.random.default_rng(99)  # solver randomness independent of the targets
    solved = 0
    for q in targets:
        target = irb120.fk(q)
        result = ik.solve(irb120, target, solver="clik", seed=rng)
        if not result.success:
            assert len(result) == 0 and result.best_q is not None
            continue
        solved += 1
        for sol in result.solutions:
            assert irb120.within_limits(sol)
            err = irb120.fk(sol).error(target)  # re-checked independently of the solver
            assert err.position_m <= 1e-9 and err.rotation_rad <= 1e-9
    print(f"CLIK success rate on 200 IRB 120 targets: {solved / 200:.3f}")
    assert solved >= 196


def test_clik_respects_limits_from_q_current(irb120):
    q = np.array([0.5, -0.3, 0.4, 1.0, 0.8, 6.5])  # joint 6 near its +400 deg limit
    target = irb120.fk(q)
    result = ik.solve(irb120, target, q_current=q + 0.05 * np.r_[1, 1, 1, 1, 1, -1], seed=0)
    assert result.success and irb120.within_limits(result.solutions[0])
    assert result.stats.restarts == 0  # converged from the given start
    np.testing.assert_allclose(result.solutions[0], q, atol=1e-8)


def test_clik_unreachable_reports_best_residual(irb120):
    far = Pose.from_rpy([2.0, 0.0, 0.5], [0, 0, 0])  # 2 m away, reach is 0.58 m
    result = ik.solve(irb120, far, seed=1, restarts=3, max_iterations=30)
    assert result.status == IKStatus.MAX_ITERATIONS and not result.success
    assert len(result) == 0 and result.solutions.shape == (0, 6)
    assert result.best_position_error > 1.0
    assert irb120.within_limits(result.best_q)
    assert result.stats.iterations <= 90


def test_clik_distinct_collects_several_branches(ur5):
    q = ur5.random_configuration(4)
    result = ik.solve(ur5, ur5.fk(q), seed=0, distinct=True, restarts=16)
    assert len(result) >= 2
    diffs = [
        np.abs(a - b).max()
        for i, a in enumerate(result.solutions)
        for b in result.solutions[i + 1 :]
    ]
    assert min(diffs) > 1e-6
    assert np.all(result.position_errors <= 1e-10) and np.all(result.rotation_errors <= 1e-10)


def test_solve_accepts_a_matrix_and_another_frame(irb120):
    q = irb120.random_configuration(3)
    T = irb120.fk(q, "link_6").matrix
    result = ik.solve(irb120, T, frame="link_6", seed=0)
    assert result.success and result.frame == "link_6"
    assert irb120.fk(result.solutions[0], "link_6").isclose(Pose.from_matrix(T))


def test_nearest_with_weights_and_max_jump():
    sols = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 2.0]])
    res = IKResult("solved", sols, [0, 0, 0], [0, 0, 0], Pose.identity(), "test", "tool0")
    np.testing.assert_array_equal(res.nearest([0.9, 0.1]), [1.0, 0.0])
    np.testing.assert_array_equal(res.nearest([0.6, 1.2], weights=[1.0, 0.0]), [1.0, 0.0])
    np.testing.assert_array_equal(res.nearest([0.6, 1.2], weights=[0.0, 1.0]), [0.0, 2.0])
    assert res.nearest([5.0, 5.0], max_jump=0.5) is None
    np.testing.assert_array_equal(res.nearest([0.1, 1.9], max_jump=[0.2, 0.2]), [0.0, 2.0])
    with pytest.raises(InvalidArgumentError, match=">= 0"):
        res.nearest([0, 0], weights=[-1, 1])
    with pytest.raises(ShapeError, match=r"\(2,\)"):
        res.nearest([0, 0, 0])
    empty = IKResult("max_iterations", np.empty((0, 2)), [], [], Pose.identity(), "t", "f")
    assert empty.nearest([0, 0]) is None


def test_result_is_frozen(irb120):
    result = ik.solve(irb120, irb120.fk(irb120.random_configuration(1)), seed=0)
    with pytest.raises(FrozenInstanceError):
        result.status = "x"  # type: ignore[misc]
    with pytest.raises(ValueError):
        result.solutions[0, 0] = 1.0
    assert result.stats.time_s > 0 and result.stats.fk_evaluations >= 1


def test_result_validates_shapes():
    with pytest.raises(InvalidArgumentError, match=r"position_errors.*\(2,\)"):
        IKResult("solved", np.zeros((2, 3)), [0.0], [0.0, 0.0], Pose.identity(), "t", "f")


def test_registry_plugs_in_a_solver(irb120):
    @dataclass(frozen=True)
    class EchoOptions:
        answer: float = 0.0

    @ik.register_solver("echo-test", EchoOptions)
    def echo(problem, opts):
        q = np.full((1, problem.robot.dof), opts.answer)
        return IKResult("solved", q, [0.0], [0.0], problem.target, "echo-test", problem.frame)

    assert "echo-test" in ik.available_solvers()
    result = ik.solve(irb120, Pose.identity(), solver="echo-test", answer=0.25)
    np.testing.assert_array_equal(result.solutions, np.full((1, 6), 0.25))


def test_solve_errors(irb120):
    target = irb120.fk(np.zeros(6))
    with pytest.raises(UnknownSolverError, match="registered: .*clik"):
        ik.solve(irb120, target, solver="trac-ik")
    with pytest.raises(InvalidArgumentError, match="no option.*tolerance.*valid: max_iterations"):
        ik.solve(irb120, target, tolerance=1e-3)
    with pytest.raises(InvalidArgumentError, match="restarts must be >= 1"):
        ik.solve(irb120, target, restarts=0)
    with pytest.raises(InvalidArgumentError, match="damping must be finite and > 0"):
        ik.solve(irb120, target, damping=-1.0)
    with pytest.raises(JointLimitError, match=r"q_current\[2\].*joint_3"):
        ik.solve(irb120, target, q_current=[0, 0, 1.5, 0, 0, 0])
    with pytest.raises(ShapeError, match=r"q_current must have shape \(6,\)"):
        ik.solve(irb120, target, q_current=[0, 0])
    with pytest.raises(UnknownFrameError, match="no frame 'hand'"):
        ik.solve(irb120, target, frame="hand")
    with pytest.raises(armplan.RotationError):
        ik.solve(irb120, np.diag([1.0, 1.0, 2.0, 1.0]))


@pytest.mark.parametrize("seed", [-1, "abc", 1.5, True])
def test_bad_seeds_are_refused(irb120, seed):
    target = irb120.fk(irb120.neutral())
    with pytest.raises(InvalidArgumentError, match="seed must be None, a whole number >= 0"):
        ik.solve(irb120, target, seed=seed)
    with pytest.raises(InvalidArgumentError, match="seed must be None"):
        ik.solve_many(irb120, [target], seed=seed)
