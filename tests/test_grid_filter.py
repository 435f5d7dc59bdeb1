"""The grid SIR filter, resampling and solution-set helpers, on problems with known answers."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from armplan.errors import InvalidArgumentError
from armplan.ik.grid_filter import cluster_cells, grid_filter, resample_grouped
from armplan.ik.refine import log3_batch, refine_batch
from armplan.ik.solutions import canonical, expand_periodic, merge_duplicates
from armplan.ik.structure import detect_spherical_wrist


def test_systematic_resampling_is_proportional_and_grouped():
    rng = np.random.default_rng(0)
    w = np.array([1.0, 1.0, 2.0, 0.0, 0.0, 0.0, 3.0, 1.0])
    counts = resample_grouped(w, np.array([3, 3, 2]), "systematic", rng)
    assert counts[:3].sum() == 3 and counts[3:6].sum() == 0 and counts[6:].sum() == 2
    assert counts[2] >= 1  # the heaviest particle of the first group always survives
    equal = resample_grouped(np.ones(10), np.array([10]), "systematic", rng)
    np.testing.assert_array_equal(equal, np.ones(10))  # equal weights: each drawn once
    few = resample_grouped(np.ones(10), np.array([10]), "multinomial", rng, draws=3)
    assert few.sum() == 3
    with pytest.raises(InvalidArgumentError, match="systematic"):
        resample_grouped(w, np.array([8]), "stratified", rng)


def test_filter_finds_every_root_of_a_known_function():
    roots = np.array([[0.3, 0.4], [-0.5, 0.2], [0.8, -0.9]])

    def distance(centres, _problems, h, _level):
        d = np.min(np.linalg.norm(centres[:, None, :] - roots[None], axis=2), axis=1)
        return d[:, None], np.full((len(centres), 1), float(np.linalg.norm(h)))

    out = grid_filter(
        np.array([-1.0, -1.0]),
        np.array([1.0, 1.0]),
        1,
        distance,
        (8, 3, 2),
        0.5,
        np.random.default_rng(1),
        draws=(16, 4, 4),
    )
    reps = out.centres[cluster_cells(out.centres, out.problems, out.errors[:, 0], out.half_widths)]
    for r in roots:
        assert np.min(np.abs(reps - r).max(axis=1)) <= 2 * out.half_widths.max()
    fractions = [s.volume_fraction for s in out.levels]
    assert fractions == sorted(fractions, reverse=True)


def test_cluster_suppression_is_not_transitive():
    centres = np.array([[0.0], [1.0], [2.0], [3.0]])
    reps = cluster_cells(
        centres, np.zeros(4, dtype=np.intp), np.array([0.0, 1.0, 2.0, 0.5]), np.array([0.5])
    )
    assert sorted(reps.tolist()) == [0, 3]  # 1 is suppressed by 0, 2 by 3; both ends kept


def test_expand_periodic_lists_the_2pi_copies(irb120):
    q = np.array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6])
    copies = expand_periodic(irb120, q[None])
    np.testing.assert_allclose(np.sort(copies[:, 5]), [0.6 - 2 * math.pi, 0.6, 0.6 + 2 * math.pi])
    assert len(expand_periodic(irb120, np.array([[3.0, 0, 0, 0, 0, 0]]))) == 0  # j1 ±165°
    wrapped = expand_periodic(irb120, np.array([[0.1 + 2 * math.pi, 0, 0, 0, 0, 0.0]]))
    assert np.isclose(wrapped[:, 0], 0.1).all()
    c = canonical(irb120, np.array([[0, 0, 0, 0, 0, 0.6 + 2 * math.pi]]))
    assert np.isclose(c[0, 5], 0.6)


def test_merge_duplicates_keeps_the_best():
    Q = np.array([[0.0, 0.0], [1e-9, 0.0], [1.0, 1.0]])
    assert merge_duplicates(Q, 1e-6).tolist() == [0, 2]
    assert merge_duplicates(Q, 1e-6, score=np.array([1.0, 0.0, 0.0])).tolist() == [1, 2]


def test_spherical_wrist_detection(irb120, ur5, panda):
    wrist = detect_spherical_wrist(irb120, "tool0")
    assert wrist is not None
    np.testing.assert_allclose(wrist.point_in_wrist_frame, [0.302, 0, 0], atol=1e-12)
    np.testing.assert_allclose(wrist.point_in_tool, [0, 0, -0.072], atol=1e-12)
    assert detect_spherical_wrist(ur5, "tool0") is None
    assert detect_spherical_wrist(panda, panda.ee_frame) is None


def test_log3_batch_matches_pinocchio():
    rng = np.random.default_rng(2)
    for _ in range(50):
        w = rng.normal(size=3) * rng.uniform(0, 3.0)
        R = pin.exp3(w)
        v, angle = log3_batch(R[None])
        np.testing.assert_allclose(v[0], pin.log3(R), atol=1e-12)
        assert abs(angle[0] - np.linalg.norm(w if np.linalg.norm(w) <= math.pi else v[0])) < 1e-9


def test_refine_batch_converges_from_perturbed_starts(irb120, panda):
    for robot in (irb120, panda):
        q = robot.random_configuration(3)
        target = robot.fk(q)
        starts = q + np.random.default_rng(4).normal(0, 0.05, (20, robot.dof))
        res = refine_batch(robot, robot.ee_frame, target, starts)
        assert res.converged.sum() >= 18
        for row in res.Q[res.converged]:
            err = robot.fk(row).error(target)
            assert err.position_m <= 1e-10 and err.rotation_rad <= 1e-10
