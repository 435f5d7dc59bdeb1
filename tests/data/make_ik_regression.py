"""Writes ``ik_regression.npy``: the 2,000 hardest IRB 120 configurations for SIR, whose poses
``tests/test_ik_singular.py`` solves against the OPW oracle.

Drawn from 20,000 uniform configurations and 6,000 with one joint within 1e-3 rad of a limit
(500 per joint and side), plus 1,000 with every joint within 1e-3 of one of its limits; ranked
by how close the pose's OPW solutions come to the arm's singular sets (σ_min / σ_max of the
3×3 wrist-centre Jacobian), to the wrist's (|sin θ5|), to each other and to the limits.
Run: ``.venv/bin/python tests/data/make_ik_regression.py`` (about a minute).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from armplan import ik, load_robot
from armplan.ik.sir import _wrist
from armplan.ik.sir_search import _arm_residual

KEEP = 2000


def _hardness(robot, wrist, q: np.ndarray) -> float:
    target = robot.fk(q)
    Q = ik.solve(robot, target, solver="opw").solutions
    if len(Q) == 0:
        return np.inf
    goal = target.position + target.rotation @ wrist.point_in_tool
    _, J = _arm_residual(robot, wrist, goal)(Q[:, :3], np.arange(len(Q)))
    sv = np.linalg.svd(J, compute_uv=False)
    arm = float((sv[:, -1] / sv[:, 0]).min())
    hand = float(np.abs(np.sin(Q[:, 4])).min())
    gaps = [np.abs(Q[a] - Q[b]).max() for a in range(len(Q)) for b in range(a)]
    limits = float(np.minimum(Q - robot.lower, robot.upper - Q).min())
    return min(arm, hand, min(gaps, default=np.inf), limits)


def main() -> None:
    robot = load_robot("irb120")
    wrist = _wrist(robot, "tool0")
    rng = np.random.default_rng(2026)
    pools = [robot.random_configurations(20_000, rng)]
    for j in range(robot.dof):
        for side in (0, 1):
            Q = robot.random_configurations(500, rng)
            inward = rng.uniform(0, 1e-3, 500)
            Q[:, j] = robot.lower[j] + inward if side == 0 else robot.upper[j] - inward
            pools.append(Q)
    Q = robot.random_configurations(1000, rng)
    side = rng.integers(0, 2, Q.shape)
    inward = rng.uniform(0, 1e-3, Q.shape)
    pools.append(np.where(side == 0, robot.lower + inward, robot.upper - inward))
    candidates = np.concatenate(pools)
    score = np.array([_hardness(robot, wrist, q) for q in candidates])
    hardest = candidates[np.argsort(score, kind="stable")[:KEEP]]
    np.save(Path(__file__).with_name("ik_regression.npy"), hardest)
    print(f"kept {KEEP} of {len(candidates)}; hardness up to {np.sort(score)[KEEP - 1]:.3g}")


if __name__ == "__main__":
    main()
