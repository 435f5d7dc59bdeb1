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


def test_a_backward_certificate_ends_within_a_few_ulp_of_the_motions_start():
    """The origin and the displacement match, the end is elsewhere: not covered; -0.0 and 0.0
    are one displacement (a joint that does not move)."""
    record = Certificates()
    record.add(np.array([1.0]), np.array([-1.0]))  # ends at 0.0
    assert record.covers(np.array([0.0]), np.array([1.0]), np.array([1.0]))
    assert not record.covers(np.array([1e-20]), np.array([1.0]), np.array([1.0]))
    still = Certificates()
    still.add(np.array([0.5, 0.2]), np.array([0.25, 0.0]))
    p = np.array([0.75, 0.2])
    assert still.covers(p, np.array([0.5, 0.2]), np.array([-0.25, -0.0]))
    assert still.covers(np.array([0.5, 0.2]), p, np.array([0.25, -0.0]))
    assert "1 segments" in repr(still) and len(still) == 1
    still.clear()
    assert len(still) == 0


def test_a_motion_ending_half_a_micrometre_from_a_box_is_blocked_without_coal():
    """Where both solids are their convex descriptors the kernel blocks a motion that comes
    within CONTACT_M of contact (GJK's upper bound), as coal's distance would: no coal call
    (it took one at least before)."""
    robot = load_robot("irb120")
    a = np.array([0.0, 0.0, 0.0, 0.0, 0.9, 0.0])
    b = np.array([0.0, 0.3, 0.3, 0.0, 0.9, 0.0])

    def world_at(top):
        box = Box(pose=Pose.from_rotation([0.45, 0.0, top - 0.05], np.eye(3)), size=(0.3, 0.3, 0.1))
        return CollisionWorld(robot, [box])

    def box_gap(world, q):
        ids = {i for v in world._obstacle_ids.values() for i in v}
        pairs = [k for k, p in enumerate(world.geometry.collisionPairs)
                 if p.first in ids or p.second in ids]  # fmt: skip
        return float(world.pair_distance_bounds(q, pairs).min())

    top = 0.1
    for _ in range(8):  # raise the box until the arm at b clears it by 0.5 µm (coal's gap)
        gap = box_gap(world_at(top), b)
        if abs(gap - 0.5e-6) < 1e-8:
            break
        top += gap - 0.5e-6
    world = world_at(top)
    assert abs(box_gap(world, b) - 0.5e-6) < 1e-8 and not world.exact_in_collision(b)
    counts = CheckCounts()
    assert not MotionChecker(world, JointSpace(robot)).certify(a, b - a, counts)
    assert counts.exact == 0
    lower = world_at(top - 1e-4)  # 0.1 mm away: free, and certified
    assert MotionChecker(lower, JointSpace(robot)).certify(a, b - a, CheckCounts())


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
    # both states are the ends of the certified motion: nothing is asked of the world
    assert check.valid and check.covered == 1 and check.configurations == 0
    check = revalidate(checker, np.array([a, b, through]))
    assert not check.valid and check.bad_motion == 1 and check.covered == 1
    fresh = revalidate(MotionChecker(world, JointSpace(world.robot)), np.array([a, b]))
    assert fresh.valid and fresh.covered == 0 and fresh.configurations > 2


def test_the_recheck_asks_the_world_for_the_states_no_certificate_holds():
    """A state in the box after a certified motion is reported (it is the end of no certified
    motion), the states of the certified motion are not asked, and one outside the limits is
    reported even where a certificate would hold it."""
    world, checker = _boxed_irb120()
    a = np.array([1.4, 0.0, 0.0, 0.0, 0.0, 0.0])
    b = np.array([1.2, 0.2, 0.0, 0.0, 0.0, 0.0])
    inside_box = np.array([0.0, 0.6, 0.0, 0.0, 0.0, 0.0])
    assert world.exact_in_collision(inside_box)
    assert checker.motion_free(a, b)
    check = revalidate(checker, np.array([a, b, inside_box]))
    assert not check.valid and check.bad_state == 2 and check.configurations == 1
    beyond = b.copy()
    beyond[0] = world.robot.upper[0] + 0.1
    checker.certificates.add(a, beyond - a)  # as if certified: the limits still refuse it
    check = revalidate(checker, np.array([a, beyond]))
    assert not check.valid and check.bad_state == 1


def test_a_refused_motion_leaves_no_certificate():
    _, checker = _boxed_irb120()
    a = np.array([1.2, 0.2, 0.0, 0.0, 0.0, 0.0])
    through = np.array([-1.2, 0.2, 0.0, 0.0, 0.0, 0.0])
    assert not checker.certify(a, through - a, CheckCounts())
    assert len(checker.certificates) == 0


def _queries(scene, pairs=6):
    """A scene's queries, or (for a scene without) ``pairs`` random free pairs."""
    if scene.queries:
        return [(q.start, q.goal) for q in scene.queries[:2]]
    Q = scene.robot.random_configurations(20 * pairs, np.random.default_rng(0))
    free = [q for q in Q if not scene.world.in_collision(q)]
    return [(free[i], free[i + 1]) for i in range(0, 2 * pairs, 2)]


@pytest.mark.parametrize(
    "name", ["irb120_pick.yaml", "irb120_opening.yaml", "panda_pyroboplan.yaml"]
)
def test_rrtc_certifies_every_motion_of_its_path_and_only_free_ones(name):
    """Every motion of RRTC's path is covered by a certificate the search issued (start tree
    forward, goal tree backward, the meeting motion; on the Panda some motions go back to coal
    and come back certified: 4 of 24 random pairs hand some back), so the re-check asks for
    nothing; every certificate it issued is a free segment by a fresh certification and by
    coal every millimetre."""
    scene = load_scene(SCENES / name)
    world, space = scene.world, JointSpace(scene.robot)
    handed_back = 0
    for start, goal in _queries(scene, pairs=24):
        for seed in range(1 if name.startswith("panda") else 3):
            seen = []
            original = Certificates.add

            def spy(self, a, d, seen=seen, original=original):
                seen.append((np.array(a), np.array(d)))
                original(self, a, d)

            with pytest.MonkeyPatch.context() as patch:
                patch.setattr(Certificates, "add", spy)
                result = plan(world, start, goal, planner="RRTC", seed=seed, **NO_CLOCK)
            assert result.solved
            handed_back += result.exploration["handed_back"]
            assert result.revalidation_checks == 0, seed  # every motion and state covered
            fresh = MotionChecker(world, space)
            motions = len(result.path) - 1
            assert len(seen) >= motions
            for a, d in seen[len(seen) - motions :]:  # the path's, registered last
                assert fresh.certify(a, d, CheckCounts())
                assert not collides_densely(world, np.array([a, a + d])).any()
    if name.startswith("panda"):
        assert handed_back > 0  # the certificates of motions coal finished are there too


def test_a_plan_with_circle_joints_is_revalidated_whole():
    """The planar 2R's joints are circles: a motion walked backwards is not covered (the
    short way round is not antisymmetric to the last bit) and is certified again; the path is
    valid either way, and a fresh checker finds it so too."""
    scene = load_scene(SCENES / "five_obstacles.yaml")
    world, space = scene.world, JointSpace(scene.robot)
    assert space.circle.all()
    for start, goal in _queries(scene):
        result = plan(world, start, goal, planner="RRTC", **NO_CLOCK)
        assert result.solved
        assert result.revalidation_checks > 0  # a motion walked backwards, certified again
        check = revalidate(MotionChecker(world, space), result.path)
        assert check.valid and check.covered == 0
        assert not collides_densely(world, result.path).any()
