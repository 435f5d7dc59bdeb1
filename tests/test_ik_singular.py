"""SIR and the OPW oracle next to the IRB 120's singular sets: the wrist (θ5 = 0), the shoulder
(wrist centre on axis 1) and the elbow (arm stretched), at distances from 0 to 1e-5.

At a distance δ from a singular set some joints are known only to ~1e-15/δ (θ4 and θ6 next to
the wrist's, θ1 next to the shoulder's): two solutions count as the same when they agree to
that, and to the merge distance (``duplicate_tol``, 1e-5 rad) next to the elbow, where the two
elbow branches are closer than it and are one solution."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

from armplan import ik
from armplan.bench.ik_oracle import matched
from armplan.ik.sir import _wrist

MERGE = 1e-5  # SIROptions.duplicate_tol and OPWOptions.duplicate_tol
STRETCHED = -np.pi / 2 + np.arctan(0.07 / 0.302)  # θ3 of the IRB 120's stretched arm


def _wrap(x):
    return (x + np.pi) % (2 * np.pi) - np.pi


def _on_family(q, families):
    """Whether ``q`` lies on one of the reported families (to 1e-9)."""
    for f in families:
        i, j = f.joints
        member = f.members[0]
        rest = [k for k in range(len(q)) if k not in (i, j)]
        if np.abs(_wrap(q[rest] - member[rest])).max() <= 1e-9 and (
            abs(_wrap(q[i] - f.sign * q[j] - f.value)) <= 1e-9
        ):
            return True
    return False


def _check(robot, q, slack):
    """SIR's and OPW's answers for the pose of ``q``: both solved, every solution exact and
    inside the limits, no two of SIR's closer than the merge distance, every OPW solution in
    SIR's list (to ``slack`` (6,) per joint) or on one of SIR's families, as many of each, and
    the pose's own configuration among them."""
    target = robot.fk(q)
    sir = ik.solve(robot, target, solver="sir", seed=0)
    opw = ik.solve(robot, target, solver="opw")
    assert sir.status == "solved" and opw.status == "solved", (q, sir.status, opw.status)
    for result in (sir, opw):
        for s in result.solutions:
            assert robot.within_limits(s)
            err = robot.fk(s).error(target)
            assert err.position_m <= 1e-9 and err.rotation_rad <= 1e-9
    S = sir.solutions
    gaps = [np.abs(S[a] - S[b]).max() for a in range(len(S)) for b in range(a)]
    assert min(gaps, default=np.inf) > MERGE, (q, min(gaps))

    def known(x):
        near = len(S) and (np.abs(_wrap(S - x)) <= slack).all(axis=1).any()
        return bool(near) or _on_family(x, sir.families)

    missing = [o for o in opw.solutions if not known(o)]
    assert not missing, (q, missing, S)
    assert len(S) == len(opw.solutions), (q, S, opw.solutions)  # no near-copies either side
    assert known(q), (q, S)
    return sir, opw


@pytest.mark.parametrize("theta5", [0.0, 1e-12, 1e-9, 1e-7, 1e-6, 1e-5])
def test_next_to_the_wrist_singularity(irb120, theta5):
    """θ5 at or below 1e-10 rad: a family θ4 + θ6 = const (SIR and OPW alike); above it the
    isolated solutions, every one (θ5 from 1e-9 to 1e-6 came back "unreachable")."""
    rng = np.random.default_rng(11)
    for _ in range(20):
        q = irb120.random_configuration(rng)
        q[4] = theta5
        singular = theta5 <= 1e-10
        # isolated: θ4, θ6 known to ~1e-15/θ5; a family: members compared as they are, or
        # through the reported family (its joints, sign and value)
        wrist = 1e-6 if singular else 1e-6 + 1e-12 / theta5
        sir, opw = _check(irb120, q, np.array([1e-6, 1e-6, 1e-6, wrist, 1e-6, wrist]))
        assert bool(sir.families) == singular and bool(opw.families) == singular


def _with_wrist_centre_off_axis_1(robot, q, distance):
    """``q`` with θ2 moved so that the wrist centre lies ``distance`` [m] from axis 1 (the IRB
    120 has a1 = b = 0: the distance depends on θ2 and θ3 alone), or None if θ3 allows none."""
    wrist = _wrist(robot, "tool0")

    def signed(theta2):
        x = q.copy()
        x[1] = theta2
        pose = robot.fk(x)
        centre = pose.position + pose.rotation @ wrist.point_in_tool
        heading = np.array([np.cos(x[0]), np.sin(x[0])])
        return float(heading @ centre[:2]) - distance

    grid = np.linspace(robot.lower[1], robot.upper[1], 60)
    values = np.array([signed(t) for t in grid])
    change = np.flatnonzero(np.sign(values[:-1]) != np.sign(values[1:]))
    if not len(change):
        return None
    out = q.copy()
    out[1] = brentq(signed, grid[change[0]], grid[change[0] + 1], xtol=1e-16, rtol=1e-15)
    return out


def test_on_the_shoulder_singularity_theta1_is_free(irb120):
    """The wrist centre on axis 1: SIR and OPW report θ1-free families (one per arm solution
    and wrist branch), every member exact, OPW's members and the pose's own configuration on
    SIR's families (SIR gave ~44 scattered solutions and no family)."""
    rng = np.random.default_rng(14)
    checked = 0
    while checked < 10:
        q = _with_wrist_centre_off_axis_1(irb120, irb120.random_configuration(rng), 0.0)
        if q is None or not irb120.within_limits(q):
            continue
        target = irb120.fk(q)
        results = [ik.solve(irb120, target, solver=s, seed=0) for s in ("sir", "opw")]
        keys = []
        for result in results:
            assert result.status == "solved" and result.families, q
            assert all(f.joints == (0,) and "θ1 free" in f.description for f in result.families)
            for s in result.solutions:
                err = irb120.fk(s).error(target)
                assert err.position_m <= 1e-9 and err.rotation_rad <= 1e-9
            keys.append(
                {
                    (round(m[1], 6), round(m[2], 6), np.sign(round(m[4], 9)))
                    for m in result.solutions
                }
            )
        assert keys[1] <= keys[0], (q, keys)
        assert (round(q[1], 6), round(q[2], 6), np.sign(round(q[4], 9))) in keys[0]
        checked += 1


@pytest.mark.parametrize("distance", [1e-9, 1e-7, 1e-6, 1e-5])
def test_next_to_the_shoulder_singularity(irb120, distance):
    """Wrist centre 1e-9 to 1e-5 m from axis 1: every isolated solution (within 0.5 µm SIR
    said "unreachable"), θ1 known to ~1e-15 m / distance."""
    rng = np.random.default_rng(12)
    checked = 0
    while checked < 20:
        q = _with_wrist_centre_off_axis_1(irb120, irb120.random_configuration(rng), distance)
        if q is None or not irb120.within_limits(q):
            continue
        shoulder = 1e-6 + 1e-14 / distance
        _check(irb120, q, np.array([shoulder, 1e-6, 1e-6, shoulder, shoulder, shoulder]))
        checked += 1


@pytest.mark.parametrize("offset", [1e-9, 1e-7, 1e-6, 1e-5])
def test_next_to_the_elbow_singularity(irb120, offset):
    """θ3 1e-9 to 1e-5 rad from the stretched arm: the two elbow branches are one solution
    when closer than the merge distance, two otherwise; never a cloud of near-copies (SIR
    gave 12 where OPW has 3 or 6), and OPW no longer calls the pose unreachable."""
    rng = np.random.default_rng(13)
    checked = 0
    while checked < 20:
        q = irb120.random_configuration(rng)
        q[2] = STRETCHED + offset
        if not irb120.within_limits(q):
            continue
        _check(irb120, q, np.full(6, 2 * MERGE))
        checked += 1


def test_the_regression_set_of_the_2000_hardest_poses(irb120):
    """100 % recall and no false solution on ``tests/data/ik_regression.npy``: the 2,000 of
    27,000 configurations (uniform, and within 1e-3 rad of the limits) whose OPW solutions
    come nearest the singular sets, each other and the limits (``make_ik_regression.py``).
    Cells holding two solutions, and solutions 3e-4 rad inside a limit, lost some before."""
    configurations = np.load(Path(__file__).parent / "data" / "ik_regression.npy")
    assert configurations.shape == (2000, 6)
    missing = extra = 0
    for i, q in enumerate(configurations):
        target = irb120.fk(q)
        reference = ik.solve(irb120, target, solver="opw").solutions
        found = ik.solve(irb120, target, solver="sir", seed=i)
        assert found.status == "solved", (i, q)
        for s in found.solutions:
            err = irb120.fk(s).error(target)
            assert err.position_m <= 1e-9 and err.rotation_rad <= 1e-9
        missing += len(reference) - matched(irb120, reference, found.solutions, "opw")
        extra += len(found.solutions) - matched(irb120, found.solutions, reference, "opw")
    assert missing == 0 and extra == 0, (missing, extra)


def test_a_cell_whose_newton_row_walks_off_is_searched_again(irb120):
    """A filter cell by θ1's lower limit held the solution θ = (-2.854, 0.318, -1.919) of
    the arm; Newton from the cell's estimate walked 3.1 rad to another solution, and only a
    stalled row's restarts had found the first. Cells no arm solution explains are now
    searched from their quadrants (``sir_search._explained``)."""
    q = np.array(
        [
            0.287786481134,
            0.299297128935,
            -1.919359884862,
            0.8942214751,
            -1.99153783533,
            -3.37102122224,
        ]
    )
    target = irb120.fk(q)
    reference = ik.solve(irb120, target, solver="opw").solutions
    for kernel in (True, False):
        found = ik.solve(irb120, target, solver="sir", seed=2246, kernel=kernel)
        assert len(reference) == 15
        assert matched(irb120, reference, found.solutions, "opw") == len(reference), kernel
