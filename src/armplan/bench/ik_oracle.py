"""Reference solution sets for the IK benchmark, and how solution sets are compared.

* a robot with OPW parameters (the IRB 120): the analytic solver, every in-limit solution;
* any other arm with at most 6 joints (the UR5): CLIK from many random seeds, merged — a lower
  bound of the true set, compared modulo 2π so 2π copies count once;
* redundant arms (the Panda) have a continuum of solutions: no reference set, the benchmark
  measures diversity instead.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from .. import ik
from ..ik.solutions import canonical, merge_duplicates
from ..pose import Pose
from ..robot.model import Robot

__all__ = ["MATCH_TOL", "diversity", "matched", "oracle_kind", "oracle_solutions"]

MATCH_TOL = 1e-5  # same solution when every joint agrees to this [rad] (SIR's duplicate_tol)
CLIK_ORACLE_SEEDS = 64


def oracle_kind(robot: Robot) -> str | None:
    """ "opw", "clik64" or None (redundant arm)."""
    if robot.opw is not None and robot.ee_frame == "tool0":
        return "opw"
    return "clik64" if robot.dof <= 6 else None


def oracle_solutions(robot: Robot, target: Pose, kind: str, seed: int) -> NDArray[np.float64]:
    """The reference solutions of ``target`` (canonical form for "clik64")."""
    if kind == "opw":
        return ik.solve(robot, target, solver="opw").solutions
    res = ik.solve(
        robot, target, solver="clik", seed=seed, distinct=True, restarts=CLIK_ORACLE_SEEDS
    )
    if len(res) == 0:
        return res.solutions
    Q = canonical(robot, res.solutions)
    return Q[merge_duplicates(Q, MATCH_TOL)]


def matched(
    robot: Robot, reference: NDArray[np.float64], found: NDArray[np.float64], kind: str
) -> int:
    """How many reference solutions appear in ``found`` (within MATCH_TOL; modulo 2π for
    "clik64" references, as given for "opw")."""
    if len(reference) == 0 or len(found) == 0:
        return 0
    cand = canonical(robot, found) if kind == "clik64" else found
    return int(sum(np.min(np.max(np.abs(cand - r), axis=1)) <= MATCH_TOL for r in reference))


def diversity(Q: NDArray[np.float64], separation: float = 0.1) -> int:
    """Size of a greedy subset of ``Q`` whose members are pairwise at least ``separation`` rad
    apart (largest joint difference)."""
    return len(merge_duplicates(np.asarray(Q), separation)) if len(Q) else 0
