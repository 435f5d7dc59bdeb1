"""SIR's arm on a wrist-partitioned robot: θ1 in closed form from the wrist centre's azimuth
(``armplan.ik.arm_geometry``), the solutions across axis 1, and θ1 ranges of every kind
(limited, narrow, unbounded), each checked against the OPW closed form."""

from __future__ import annotations

import math

import numpy as np
import pytest

import armplan
from armplan import ik
from armplan.bench.ik_oracle import matched
from armplan.ik import sir_search
from armplan.ik.arm_geometry import aligned_starts, cylinder, cylinder_coordinates
from armplan.ik.structure import detect_spherical_wrist

JOINT_1_LIMIT = '<limit lower="-2.87979" upper="2.87979" effort="0" velocity="4.36332"/>'


def _with_joint_1(irb120: armplan.Robot, limit: str, kind: str = "revolute") -> armplan.Robot:
    """The IRB 120 with joint 1 given ``limit`` (and ``kind``): the same kinematics."""
    xml = irb120.urdf_xml
    assert JOINT_1_LIMIT in xml
    xml = xml.replace(JOINT_1_LIMIT, limit).replace(
        '<joint name="joint_1" type="revolute">', f'<joint name="joint_1" type="{kind}">'
    )
    return armplan.load_robot(xml, ee_frame="tool0")


def _goal(robot: armplan.Robot, q: np.ndarray) -> np.ndarray:
    wrist = detect_spherical_wrist(robot, "tool0")
    pose = robot.fk(q)
    return pose.position + pose.rotation @ wrist.point_in_tool


def test_theta_1_from_the_azimuth_places_the_wrist_centre(irb120):
    """θ1 turns the azimuth one for one: from (θ2, θ3) of a configuration and its wrist
    centre's azimuth, aligned_starts gives back its θ1 (and Pinocchio's FK agrees)."""
    wrist = detect_spherical_wrist(irb120, "tool0")
    cyl = cylinder(irb120, wrist)
    for q in irb120.random_configurations(50, seed=8):
        goal = _goal(irb120, q)
        (_, distance), azimuth = cylinder_coordinates(cyl, goal[None])
        starts = aligned_starts(irb120, wrist, q[None, 1:3], float(azimuth[0]))
        assert 1 <= len(starts) <= 2  # two where θ1 ± 2π is also inside Newton's window
        assert np.all(np.diff(starts[:, 0]) > 0)  # the copies from the lowest
        k = int(np.argmin(np.abs(starts[:, 0] - q[0])))
        assert starts[k, 0] == pytest.approx(q[0], abs=1e-12)
        np.testing.assert_allclose(starts[k, 1:], q[1:3])
        assert distance[0] > 0


def _near_axis_1(robot: armplan.Robot, count: int, within: float) -> np.ndarray:
    """``count`` configurations whose wrist centre lies within ``within`` [m] of axis 1 (but
    not on it), by rejection from seeded random ones."""
    wrist = detect_spherical_wrist(robot, "tool0")
    cyl = cylinder(robot, wrist)
    Q = robot.random_configurations(20000, seed=21)
    kept = []
    for q in Q:
        (_, distance), _ = cylinder_coordinates(cyl, _goal(robot, q)[None])
        if 1e-4 < distance[0] < within:
            kept.append(q)
        if len(kept) == count:
            break
    return np.array(kept)


def test_solutions_across_axis_1_are_found_and_needed(irb120, monkeypatch):
    """Within a cell's reach of axis 1 the solutions reaching over the axis (θ1 + π) share an
    estimate with those on the target's side: both paths find every OPW solution, and the
    numpy path without the step across the axis does not."""
    Q = _near_axis_1(irb120, 12, 0.03)
    assert len(Q) == 12
    targets = [irb120.fk(q) for q in Q]
    references = [ik.solve(irb120, t, solver="opw").solutions for t in targets]
    for kernel in (True, False):
        for i, (t, ref) in enumerate(zip(targets, references, strict=True)):
            found = ik.solve(irb120, t, solver="sir", seed=i, kernel=kernel)
            assert found.status == "solved"
            assert matched(irb120, ref, found.solutions, "opw") == len(ref), (kernel, i)
    monkeypatch.setattr(sir_search, "_across_axis", lambda *a, **k: (a[4], a[5]))
    lost = 0
    for i, (t, ref) in enumerate(zip(targets, references, strict=True)):
        found = ik.solve(irb120, t, solver="sir", seed=i, kernel=False)
        lost += len(ref) - matched(irb120, ref, found.solutions, "opw")
    assert lost > 0


@pytest.mark.parametrize(
    ("limit", "kind"),
    [
        ('<limit lower="-0.5" upper="0.7" effort="0" velocity="4"/>', "revolute"),
        ('<limit effort="0" velocity="4"/>', "continuous"),
        (
            '<limit lower="-3.14159265358979" upper="3.14159265358979" effort="0" velocity="4"/>',
            "revolute",
        ),
    ],
    ids=["narrow", "unbounded", "a-whole-turn"],
)
def test_every_theta_1_range_gets_every_solution(irb120, limit, kind):
    """A narrow θ1 range (estimates whose θ1 falls outside Newton's window start from the
    nearest copy, clipped), an unbounded one and one of exactly 2π (θ1 searched modulo 2π:
    one start per estimate, not three): every OPW solution of the IRB 120 inside the range,
    compared modulo 2π on θ1 where it is periodic."""
    robot = _with_joint_1(irb120, limit, kind)
    periodic = not (math.isfinite(robot.lower[0]) and robot.upper[0] - robot.lower[0] < 6.28)
    for i, q in enumerate(robot.random_configurations(40, seed=31)):
        target = robot.fk(q)
        ref = ik.solve(irb120, target, solver="opw").solutions
        if periodic:
            ref = ref.copy()
            ref[:, 0] = (ref[:, 0] + np.pi) % (2 * np.pi) - np.pi
            ref = ref[np.unique(np.round(ref, 8), axis=0, return_index=True)[1]]
        ref = ref[robot.within_limits(ref)]
        for kernel in (True, False):
            found = ik.solve(robot, target, solver="sir", seed=i, kernel=kernel)
            sols = found.solutions.copy()
            if periodic:
                sols[:, 0] = (sols[:, 0] + np.pi) % (2 * np.pi) - np.pi
            assert matched(robot, ref, sols, "opw") == len(ref), (i, kernel)
            assert np.all(robot.within_limits(found.solutions))


def test_an_unbounded_theta_1_starts_newton_once_per_estimate(irb120):
    """θ1 searched modulo 2π gets one start per estimate (three copies inside an infinite
    window would triple the Newton rows): no more FK evaluations than the IRB 120's own."""
    robot = _with_joint_1(irb120, '<limit effort="0" velocity="4"/>', "continuous")
    for i, q in enumerate(irb120.random_configurations(20, seed=32)):
        target = irb120.fk(q)
        mine = ik.solve(robot, target, solver="sir", seed=i).stats.fk_evaluations
        theirs = ik.solve(irb120, target, solver="sir", seed=i).stats.fk_evaluations
        assert mine <= theirs, i


def test_unrefined_estimates_are_inside_the_limits(irb120):
    """θ1 from the azimuth is clipped into a narrow range, and a closed-form wrist outside
    θ4's limits is dropped: every estimate is a configuration inside the limits."""
    robot = _with_joint_1(irb120, '<limit lower="-0.5" upper="0.7" effort="0" velocity="4"/>')
    for i, q in enumerate(robot.random_configurations(20, seed=33)):
        rough = ik.solve(robot, robot.fk(q), solver="sir", seed=i, refine=False)
        assert rough.status == "approximate" and len(rough.solutions) > 0, i
        assert np.all(robot.within_limits(rough.solutions)), i
