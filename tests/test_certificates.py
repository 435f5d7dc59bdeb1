"""The motions a query's checker certified: the re-check of a path skips those, and only
those (armplan.planning.certificates), checked against fresh certification and coal."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from armplan.collision import CollisionWorld, load_scene
from armplan.collision.obstacles import Box
from armplan.planning import JointSpace, MotionChecker, plan, revalidate
from armplan.planning.certificates import Certificates
from armplan.planning.checks import CheckCounts
from armplan.pose import Pose
from armplan.robot.loaders import load_robot
from budgets import NO_CLOCK
from oracles import collides_densely

SCENES = Path(__file__).parents[1] / "examples" / "scenes"


def test_a_certificate_covers_its_segment_both_ways_and_nothing_else():
    a = np.array([0.1, -0.4, 0.7])
    b = np.array([0.4, -0.2, 0.2])
    d = b - a  # as a search certifies a → b (a + d is b to a rounding: 0.1 + 0.3 is not 0.4)
    record = Certificates()
    record.add(a, d)
    assert record.covers(a, b, d)  # forward
    assert record.covers(b, a, a - b)  # backward: the same segment walked towards a
    assert not record.covers(a, b, d * (1 + 1e-12))  # another direction
    assert not record.covers(a + 1e-12, b, d)  # another origin
    shifted = b + 1e-9  # the backward end elsewhere than a + d
    assert not record.covers(shifted, a, a - shifted)
    assert not Certificates().covers(a, b, d)


def _boxed_irb120() -> tuple[CollisionWorld, MotionChecker]:
    robot = load_robot("irb120")
    box = Box(pose=Pose.from_rotation([0.45, 0.0, 0.3], np.eye(3)), size=(0.1, 0.6, 0.6))
    world = CollisionWorld(robot, [box])
    return world, MotionChecker(world, JointSpace(robot))


def test_the_recheck_certifies_what_the_checker_did_not():
    """A motion the checker certified is covered; the one after it, never certified and
    through the box, is certified by the re-check and found blocked."""
    world, checker = _boxed_irb120()
    a = np.array([1.4, 0.0, 0.0, 0.0, 0.0, 0.0])
    b = np.array([1.2, 0.2, 0.0, 0.0, 0.0, 0.0])
    through = np.array([-1.2, 0.2, 0.0, 0.0, 0.0, 0.0])  # swings the arm through the box
    assert checker.motion_free(a, b)
    assert not world.exact_in_collision(through)
    assert collides_densely(world, np.array([b, through])).any()  # the oracle: it collides
    check = revalidate(checker, np.array([a, b]))
    assert check.valid and check.covered == 1 and check.configurations == 2
    check = revalidate(checker, np.array([a, b, through]))
    assert not check.valid and check.bad_motion == 1 and check.covered == 1
    fresh = revalidate(MotionChecker(world, JointSpace(world.robot)), np.array([a, b]))
    assert fresh.valid and fresh.covered == 0 and fresh.configurations > 2


def test_a_refused_motion_leaves_no_certificate():
    _, checker = _boxed_irb120()
    a = np.array([1.2, 0.2, 0.0, 0.0, 0.0, 0.0])
    through = np.array([-1.2, 0.2, 0.0, 0.0, 0.0, 0.0])
    assert not checker.certify(a, through - a, CheckCounts())
    assert len(checker.certificates) == 0


@pytest.mark.parametrize("name", ["irb120_pick.yaml", "irb120_opening.yaml"])
def test_rrtc_certifies_every_motion_of_its_path_and_only_free_ones(name):
    """Every motion of RRTC's path is covered by a certificate the search issued (start tree
    forward, goal tree backward, the meeting motion), so the re-check checks its states
    only; every certificate it issued is a free segment by a fresh certification and by coal
    every millimetre."""
    scene = load_scene(SCENES / name)
    world, space = scene.world, JointSpace(scene.robot)
    for query in scene.queries[:2]:
        for seed in range(3):
            seen = []
            original = Certificates.add

            def spy(self, a, d, seen=seen, original=original):
                seen.append((np.array(a), np.array(d)))
                original(self, a, d)

            with pytest.MonkeyPatch.context() as patch:
                patch.setattr(Certificates, "add", spy)
                result = plan(world, query.start, query.goal, planner="RRTC", seed=seed,
                              **NO_CLOCK)  # fmt: skip
            assert result.solved
            assert result.revalidation_checks == len(result.path), (query.name, seed)
            fresh = MotionChecker(world, space)
            for a, d in seen[-(len(result.path) - 1) :]:  # the path's, registered last
                assert fresh.certify(a, d, CheckCounts())
                assert not collides_densely(world, np.array([a, a + d])).any()
