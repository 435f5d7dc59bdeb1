"""The one Levenberg–Marquardt core (armplan.ik.lm) against independent computations."""

from __future__ import annotations

import numpy as np
import pytest

from armplan import ik
from armplan.ik.clik import CLIKOptions
from armplan.ik.lm import LM, damped_steps, minimise


@pytest.mark.parametrize("shape", [(6, 6), (6, 7), (3, 3), (6, 4)])
def test_a_damped_step_is_the_tikhonov_least_squares_step(shape):
    """Both forms of the step, (JᵀJ + λI)⁻¹Jᵀe and Jᵀ(JJᵀ + λI)⁻¹e, equal numpy's lstsq on
    the stacked system [J; √λ I] dx = [e; 0]."""
    rng = np.random.default_rng(3)
    r, k = shape
    J, e = rng.normal(size=(5, r, k)), rng.normal(size=(5, r))
    lam = 10.0 ** rng.uniform(-6, 0, 5)
    steps = damped_steps(J, e, lam)
    for i in range(5):
        A = np.vstack([J[i], np.sqrt(lam[i]) * np.eye(k)])
        b = np.concatenate([e[i], np.zeros(k)])
        expected = np.linalg.lstsq(A, b, rcond=None)[0]
        np.testing.assert_allclose(steps[i], expected, rtol=1e-9, atol=1e-12)


def test_minimise_finds_the_roots_of_a_known_system_and_gives_up_where_there_is_none():
    """x² = a per coordinate: rows converge to √a (closed form) from positive starts; a row
    asked for x² = -1 has no root and stops on the stall rule, not the iteration cap."""
    a = np.array([[4.0, 9.0], [2.0, 0.25], [-1.0, 1.0]])

    def residual(X, rows):
        e = a[rows] - X**2
        J = np.zeros((len(X), 2, 2))
        J[:, 0, 0], J[:, 1, 1] = 2 * X[:, 0], 2 * X[:, 1]
        return e, J

    def converged(e, _rows):
        return np.abs(e).max(axis=1) < 1e-14

    X0 = np.array([[1.0, 1.0], [1.0, 1.0], [1.0, 1.0]])
    run = minimise(residual, X0, converged=converged, iterations=200, gauss_newton=True)
    np.testing.assert_allclose(run.X[:2], np.sqrt(a[:2]), rtol=1e-14)
    assert run.converged.tolist() == [True, True, False]
    assert run.iterations < 200  # the third row gave up on slow steps


def test_steps_are_capped_and_clipped():
    """No step moves a joint more than LM.max_step, and the clip keeps rows in their box."""
    target = np.array([[10.0]])
    seen = []

    def residual(X, _rows):
        seen.append(X.copy())
        return target - X, np.ones((len(X), 1, 1))

    run = minimise(
        residual,
        np.zeros((1, 1)),
        converged=lambda e, _r: np.abs(e[:, 0]) < 1e-12,
        iterations=100,
        clip=lambda X: np.clip(X, -1.0, 2.0),
    )
    steps = np.diff(np.concatenate(seen)[:, 0])
    assert np.all(np.abs(steps) <= LM.max_step + 1e-15)
    assert run.X[0, 0] == 2.0 and not run.converged[0]


def test_clik_defaults_are_the_cores_rules(irb120):
    """CLIK's damping, step cap and stall count are the core's, not constants of its own."""
    opts = CLIKOptions()
    assert (opts.damping, opts.max_step, opts.stall_iterations) == (
        LM.damping,
        LM.max_step,
        LM.stalls,
    )
    q = irb120.random_configuration(8)
    result = ik.solve(irb120, irb120.fk(q), solver="clik", seed=1)
    assert result.success and result.position_errors[0] <= 1e-10
