"""The SIR solver: every solution of a pose against the OPW oracle (and CLIK on the UR5),
precision, unreachable poses, singular families, determinism, options."""

from __future__ import annotations

import math

import numpy as np
import pytest

import armplan
from armplan import Pose, ik
from armplan.bench.ik_oracle import diversity, matched, oracle_solutions


def _missing(reference: np.ndarray, found: np.ndarray) -> int:
    if len(found) == 0:
        return len(reference)
    return int(sum(np.min(np.abs(found - r).max(axis=1)) > 1e-6 for r in reference))


def _check_exact(robot, target, res):
    for q in res.solutions:
        assert robot.within_limits(q)
        err = robot.fk(q).error(target)
        assert err.position_m <= 1e-9 and err.rotation_rad <= 1e-9


def test_finds_every_oracle_solution_on_200_random_poses(irb120):
    missing = total = 0
    for i, q in enumerate(irb120.random_configurations(200, seed=41)):
        target = irb120.fk(q)
        oracle = ik.solve(irb120, target, solver="opw").solutions
        res = ik.solve(irb120, target, solver="sir", seed=i)
        assert res.success
        _check_exact(irb120, target, res)
        missing += _missing(oracle, res.solutions)
        total += len(oracle)
        assert _missing(res.solutions, oracle) == 0  # nothing the oracle does not know
    assert missing == 0, f"missed {missing} of {total}"


def _near_special_poses(robot, n):
    rng = np.random.default_rng(43)
    poses = []
    for k in range(n):
        q = robot.random_configuration(rng)
        if k % 2 == 0:  # wrist nearly singular
            q[4] = rng.choice([-1, 1]) * rng.uniform(1e-5, 1e-3)
        else:  # some joints close to a limit
            j = rng.integers(0, 6)
            q[j] = (robot.upper[j] if rng.random() < 0.5 else robot.lower[j]) - np.sign(
                q[j]
            ) * rng.uniform(1e-4, 1e-2)
        poses.append(q)
    return poses


def test_near_singular_and_near_limit_poses(irb120):
    for i, q in enumerate(_near_special_poses(irb120, 40)):
        q = irb120.clamp(q)
        target = irb120.fk(q)
        oracle = ik.solve(irb120, target, solver="opw").solutions
        res = ik.solve(irb120, target, solver="sir", seed=i)
        _check_exact(irb120, target, res)
        assert _missing(oracle, res.solutions) == 0, (i, q)


def _impossible_orientations(robot, n):
    """Reachable wrist positions with orientations no in-limit wrist can give (OPW: branches
    exist, none inside the limits)."""
    rng = np.random.default_rng(44)
    out = []
    while len(out) < n:
        q = robot.random_configuration(rng)
        pose = robot.fk(q)
        R = armplan.rotations.matrix_from_quaternion(rng.normal(size=4), normalize=True)
        candidate = Pose(pose.position, R)
        if ik.solve(robot, candidate, solver="opw").status == "unreachable":
            out.append(candidate)
    return out


def test_unreachable_targets_give_no_false_solution(irb120):
    beyond = [
        Pose.from_rpy([0.75 * math.cos(a), 0.75 * math.sin(a), 0.4], [0, a, 0])
        for a in np.linspace(0, 2, 10)
    ]
    for i, pose in enumerate(beyond + _impossible_orientations(irb120, 10)):
        res = ik.solve(irb120, pose, solver="sir", seed=i)
        assert res.status == "unreachable" and len(res) == 0
        assert res.best_position_error > 0 or res.best_rotation_error > 0


def test_singular_pose_returns_the_family(irb120):
    q = np.array([0.3, 0.2, -0.4, 0.7, 0.0, -0.5])
    target = irb120.fk(q)
    res = ik.solve(irb120, target, solver="sir", seed=0)
    assert res.success and res.singular
    for fam in res.families:
        assert fam.joints == (3, 5) and fam.sign == -1 and "θ4 + θ6" in fam.description
        assert len(fam.members) >= 2
        np.testing.assert_allclose(fam.members[:, 3] + fam.members[:, 5], fam.value, atol=1e-9)
        spread = np.ptp(fam.members[:, 3])
        assert spread > 1.0  # representatives spread along the family
        for m in fam.members:
            assert irb120.within_limits(m)
            assert max(irb120.fk(m).error(target)) <= 1e-9
    # the generating configuration lies on one of the families
    on = [
        abs(q[3] + q[5] - f.value) < 1e-9
        and np.allclose(np.delete(q, [3, 5]), np.delete(f.members[0], [3, 5]), atol=1e-9)
        for f in res.families
    ]
    assert any(on)


def test_fixed_seed_gives_identical_results(irb120):
    target = irb120.fk(irb120.random_configuration(45))
    a = ik.solve(irb120, target, solver="sir", seed=7)
    b = ik.solve(irb120, target, solver="sir", seed=7)
    np.testing.assert_array_equal(a.solutions, b.solutions)
    assert a.levels == b.levels and a.labels == b.labels


def test_branch_labels_name_the_eight_branches(irb120):
    q = np.array([0.2, 0.1, -0.3, 0.4, 0.9, 0.3])
    res = ik.solve(irb120, irb120.fk(q), solver="sir", seed=0)
    assert len(res.labels) == len(res)
    first_copies = {
        lab for lab, s in zip(res.labels, res.solutions, strict=True) if -math.pi <= s[5] < math.pi
    }
    assert all(lab.split("/")[2] in ("flip", "noflip") for lab in res.labels)
    assert len(first_copies) == len({tuple(np.round(s[:5], 6)) for s in res.solutions})
    generating = res.labels[int(np.argmin(np.abs(res.solutions - q).max(axis=1)))]
    assert generating == "front/up/noflip"


def test_filter_statistics_shrink(irb120):
    res = ik.solve(irb120, irb120.fk(irb120.random_configuration(46)), solver="sir", seed=0)
    (arm,) = res.levels  # one level, the arm's (the wrist is solved in closed form)
    assert arm.level == 0 and arm.particles == 12**2  # (θ2, θ3), the default schedule (12,)
    assert 0 < arm.volume_fraction < 0.2 and arm.cells_alive > 0
    deeper = ik.solve(
        irb120, res.target, solver="sir", seed=0, schedule=(8, 3, 2), draws=(32, 6, 4)
    )
    stage = [lv for lv in deeper.levels[:3]]
    assert [lv.level for lv in stage] == [0, 1, 2]
    assert stage[0].volume_fraction > stage[1].volume_fraction > stage[2].volume_fraction
    assert res.stats.fk_evaluations >= sum(level.particles for level in res.levels)


def test_unrefined_and_uniform_modes(irb120):
    q = irb120.random_configuration(47)
    target = irb120.fk(q)
    rough = ik.solve(irb120, target, solver="sir", seed=0, refine=False)
    assert rough.status == "approximate" and len(rough) > 0
    assert np.min(rough.position_errors) < 0.05
    uniform = ik.solve(irb120, target, solver="sir", seed=0, mode="uniform", particles=5000)
    _check_exact(irb120, target, uniform)


def test_ur5_recall_against_many_seed_clik(ur5):
    found = total = 0
    for i, q in enumerate(ur5.random_configurations(4, seed=48)):
        target = ur5.fk(q)
        reference = oracle_solutions(ur5, target, "clik64", seed=i)
        res = ik.solve(ur5, target, solver="sir", seed=i)
        _check_exact(ur5, target, res)
        found += matched(ur5, reference, res.solutions, "clik64")
        total += len(reference)
    assert found / total >= 0.99, (found, total)


def test_panda_returns_many_diverse_exact_solutions(panda):
    for i, q in enumerate(panda.random_configurations(2, seed=49)):
        target = panda.fk(q)
        res = ik.solve(panda, target, solver="sir", seed=i)
        _check_exact(panda, target, res)
        assert diversity(res.solutions) >= 16


def test_sorting_and_choice(irb120):
    q = irb120.random_configuration(50)
    res = ik.solve(irb120, irb120.fk(q), solver="sir", seed=0)
    ordered = res.sorted_by_distance(q)
    np.testing.assert_allclose(ordered.solutions[0], q, atol=1e-9)
    d = ordered.distances(q)
    assert (
        np.all(np.diff(d) >= 0)
        and ordered.labels[0] == res.labels[int(np.argmin(res.distances(q)))]
    )
    assert res.nearest(q, max_jump=1e-6) is not None
    assert res.nearest(q + 0.5, max_jump=1e-3) is None


@pytest.mark.parametrize(
    ("options", "words"),
    [
        ({"schedule": (1, 2)}, "schedule"),
        ({"draws": (0,)}, "draws"),
        ({"schedule": "12,"}, "tuple of ints"),
        ({"mode": "random"}, "mode 'random' is not one of grid, uniform"),
        ({"resampling": "residual"}, "systematic"),
        ({"kappa": 0.0}, "kappa must be > 0"),
        ({"particles": 0}, "particles must be >= 1"),
    ],
)
def test_option_errors(irb120, options, words):
    with pytest.raises(armplan.InvalidArgumentError, match=words):
        ik.solve(irb120, irb120.fk(np.zeros(6)), solver="sir", **options)


def test_wrist_structure_is_required_when_asked(ur5):
    with pytest.raises(armplan.InvalidArgumentError, match="spherical wrist"):
        ik.solve(ur5, ur5.fk(np.zeros(6)), solver="sir", structure="wrist")


def test_solve_many_is_order_independent(irb120):
    targets = [irb120.fk(q) for q in irb120.random_configurations(3, seed=51)]
    batch = ik.solve_many(irb120, targets, solver="sir", seed=3)
    again = ik.solve_many(irb120, targets[:2], solver="sir", seed=3)
    assert [len(r) for r in batch[:2]] == [len(r) for r in again]
    np.testing.assert_array_equal(batch[1].solutions, again[1].solutions)
    with pytest.raises(armplan.InvalidArgumentError, match="no option"):
        ik.solve_many(irb120, targets, solver="sir", bogus=1)


def _kinds_of_poses(robot, n_random: int, seed: int) -> list[np.ndarray]:
    """Configurations of every kind: random, next to the wrist's and the elbow's singular
    sets, within 1e-3 rad of a limit."""
    rng = np.random.default_rng(seed)
    poses = list(robot.random_configurations(n_random, seed=seed + 1))
    for column, value in ((4, 1e-8), (2, -np.pi / 2 + np.arctan(0.07 / 0.302) + 1e-6)):
        for _ in range(10):
            q = robot.random_configuration(rng)
            q[column] = value
            poses.append(q)
    for j in range(6):
        q = robot.random_configuration(rng)
        q[j] = robot.lower[j] + 1e-3 * rng.random()
        poses.append(q)
    return poses


def test_the_compiled_path_finds_what_the_numpy_path_finds(irb120):
    """SIR's wrist path compiled (the default, :mod:`armplan.ik.sir_kernel`) and in numpy
    (kernel=False): the same solutions, labels, filter statistics and evaluation counts on
    random poses, next to the singular sets and by the limits."""
    from armplan.ik.branches import branch_labels
    from armplan.ik.structure import detect_spherical_wrist

    wrist = detect_spherical_wrist(irb120, "tool0")
    from armplan.ik import sir_kernel

    poses = _kinds_of_poses(irb120, 100, 22)
    assert len(poses) == 126
    model = sir_kernel.wrist_model(irb120, wrist, "tool0", 12)
    tols = np.array([1e-5, 1e-10, 1e-10, 1e-9, 1e-5])
    answered = 0
    for i, q in enumerate(poses):
        target = irb120.fk(q)
        direct = sir_kernel.solve_wrist(
            model, target.rotation, target.position, 0.5, 0.4, 64, tols, 512
        )
        answered += direct.count != sir_kernel.DECLINED
        fast = ik.solve(irb120, target, solver="sir", seed=i)
        slow = ik.solve(irb120, target, solver="sir", seed=i, kernel=False)
        assert fast.status == slow.status == "solved"
        assert len(fast.solutions) == len(slow.solutions), i
        # next to the elbow the two branches 2e-6 apart are one solution: either may be kept
        gaps = [np.abs(fast.solutions - s).max(axis=1).min() for s in slow.solutions]
        assert max(gaps) <= 2e-5, (i, max(gaps))
        stretched = 110 <= i < 120  # either elbow branch of the one solution may be kept
        parts = (lambda label: label.split("/")[::2]) if stretched else (lambda label: label)
        assert sorted(map(parts, fast.labels)) == sorted(map(parts, slow.labels)), i
        assert fast.labels == branch_labels(irb120, wrist, fast.solutions), i
        assert fast.levels == slow.levels and fast.families == slow.families == ()
        assert fast.stats.fk_evaluations == slow.stats.fk_evaluations, i
        assert np.all(fast.position_errors <= 1e-9) and np.all(fast.rotation_errors <= 1e-9)
    assert answered >= 100  # the kernel itself answered (random poses), not only the numpy path


def test_the_kernel_declines_the_rare_cases_to_the_numpy_path(irb120):
    """The wrist on its singular set (a family), the wrist centre on axis 1 (the shoulder's
    family) and a pose out of reach: the kernel declines, and solve gives the numpy path's
    answer from the same random state."""
    from armplan.ik import sir_kernel
    from armplan.ik.structure import detect_spherical_wrist

    wrist = detect_spherical_wrist(irb120, "tool0")
    model = sir_kernel.wrist_model(irb120, wrist, "tool0", 12)
    tols = np.array([1e-5, 1e-10, 1e-10, 1e-9, 1e-5])
    singular = irb120.fk(np.array([0.3, 0.2, 0.1, 0.4, 0.0, 0.5]))
    far = Pose.from_rpy([2.0, 0.0, 0.5], [0.0, 0.0, 0.0])
    shoulder = _on_axis_1_pose(irb120)
    for target in (singular, far, shoulder):
        answer = sir_kernel.solve_wrist(
            model, target.rotation, target.position, 0.5, 0.4, 64, tols, 512
        )
        assert answer.count == sir_kernel.DECLINED
        fast = ik.solve(irb120, target, solver="sir", seed=4)
        slow = ik.solve(irb120, target, solver="sir", seed=4, kernel=False)
        assert fast.status == slow.status
        # the same solutions; the numpy path's arm Newton is numba's where kernel=True
        np.testing.assert_allclose(fast.solutions, slow.solutions, rtol=0, atol=1e-12)
        assert len(fast.families) == len(slow.families)
    assert ik.solve(irb120, singular, solver="sir", seed=0).families
    assert ik.solve(irb120, far, solver="sir", seed=0).status == "unreachable"


def _on_axis_1_pose(robot) -> Pose:
    """A pose whose wrist centre lies on axis 1 (found by bisection on θ2, θ3 = 0)."""
    from armplan.ik.structure import detect_spherical_wrist

    wrist = detect_spherical_wrist(robot, "tool0")

    def offset(theta2: float) -> float:
        pose = robot.fk(np.array([0.4, theta2, 0.0, 0.3, 0.6, 0.2]))
        centre = pose.position + pose.rotation @ wrist.point_in_tool
        return float(centre[0] * np.cos(0.4) + centre[1] * np.sin(0.4))

    lo, hi = -1.0, 1.0
    assert offset(lo) * offset(hi) < 0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if offset(lo) * offset(mid) > 0 else (lo, mid)
    return robot.fk(np.array([0.4, 0.5 * (lo + hi), 0.0, 0.3, 0.6, 0.2]))


def test_solve_many_gives_what_solve_gives_one_by_one(irb120, monkeypatch):
    """The batched path (the kernel over all poses, in two threads' chunks, the declined
    poses on the numpy path) returns exactly the results of solve with each pose's
    generator, in order, on a batch mixing every kind of pose."""
    from armplan.ik import sir_kernel

    monkeypatch.setattr(sir_kernel, "_cores", lambda: 2)
    configurations = _kinds_of_poses(irb120, 60, 40)
    targets = [irb120.fk(q) for q in configurations]
    targets.append(irb120.fk(np.array([0.3, 0.2, 0.1, 0.4, 0.0, 0.5])))  # a family
    targets.append(Pose.from_rpy([2.0, 0.0, 0.5], [0.0, 0.0, 0.0]))  # out of reach
    batch = ik.solve_many(irb120, targets, solver="sir", seed=9)
    assert len(batch) == len(targets)
    for i, (target, result) in enumerate(zip(targets, batch, strict=True)):
        alone = ik.solve(irb120, target, solver="sir", seed=np.random.default_rng([9, i]))
        assert result.status == alone.status, i
        np.testing.assert_array_equal(result.solutions, alone.solutions)
        assert result.labels == alone.labels and len(result.families) == len(alone.families)
        assert result.stats.time_s > 0
    assert batch[-2].families and batch[-1].status == "unreachable"
