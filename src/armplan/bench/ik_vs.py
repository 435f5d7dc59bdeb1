"""``armplan bench ik --vs tracik``: SIR's time for every solution against TRAC-IK's seeded
solves, pose by pose in the same run.

TRAC-IK is the IK users compare against, and it finds one solution per solve near its seed,
so the fair budget for "all solutions" is several seeds: 20 by default (``--seeds``), drawn
uniformly inside the limits. Per target (the FK pose of a uniform in-limit configuration, as
in ``bench ik``): SIR with its defaults, then TRAC-IK (``pytracik``, Speed mode, its defaults
of a 5 ms timeout per solve and ε = 1e-5) from each seed, each timed around its own calls.
Both are checked against the reference set of :mod:`armplan.bench.ik_oracle`: recall counts
the reference solutions each found (TRAC-IK's distinct ones; its ε leaves ~1e-6 residuals,
inside the 1e-5 match). Reported: both times' median and p95, the median of the per-pose
ratios SIR / TRAC-IK and the ratio of the medians, recall (also counting the 2π copies of a
solution once: TRAC-IK returns one of them). ``pytracik`` is an optional extra
(``pip install 'armplan[bench]'``). Ctrl-C keeps the poses done.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import numpy as np
import pinocchio as pin

from .. import ik
from ..errors import InvalidArgumentError, MissingDependencyError
from ..ik.solutions import canonical, merge_duplicates
from ..robot.model import Robot
from .ik_oracle import matched, oracle_kind, oracle_solutions
from .report import Progress, format_table, percentile, run_metadata

__all__ = ["VsConfig", "format_vs_report", "run_vs_tracik"]

TRACIK_TIMEOUT_S = 0.005  # TRAC-IK's default per solve
TRACIK_EPSILON = 1e-5  # TRAC-IK's default
DISTINCT_RAD = 1e-4  # TRAC-IK's answers closer than this in every joint are one solution


@dataclass(frozen=True)
class VsConfig:
    """Inputs of a comparison run: ``n`` targets, ``seeds`` TRAC-IK solves per target."""

    robot: str
    n: int = 200
    seeds: int = 20
    seed: int = 0

    def __post_init__(self) -> None:
        if self.n < 1 or self.seeds < 1:
            raise InvalidArgumentError(f"n and seeds must be >= 1, got {self.n}, {self.seeds}")


def _tracik(robot: Robot) -> tuple[Any, Any]:
    """The ``pytracik`` module and a solver for ``robot``'s chain (root link → end effector)."""
    try:
        import pytracik
    except ImportError:
        raise MissingDependencyError(
            "the TRAC-IK comparison needs pytracik: pip install 'armplan[bench]'"
        ) from None
    root = next(f.name for f in robot.model.frames if f.type == pin.FrameType.BODY)
    solver = pytracik.TRAC_IK(
        root,
        robot.ee_frame,
        robot.urdf_xml,
        TRACIK_TIMEOUT_S,
        TRACIK_EPSILON,
        pytracik.SolveType.Speed,
    )
    if pytracik.get_num_joints(solver) != robot.dof:
        raise InvalidArgumentError(
            f"TRAC-IK sees {pytracik.get_num_joints(solver)} joints from {root!r} to "
            f"{robot.ee_frame!r}; {robot.name!r} has {robot.dof}"
        )
    return pytracik, solver


def run_vs_tracik(robot: Robot, config: VsConfig, progress: bool = False) -> dict[str, Any]:
    """Run the comparison (see the module doc) and return the JSON-ready record."""
    kind = oracle_kind(robot)
    if kind is None:
        raise InvalidArgumentError(f"no reference solution set for {robot.name!r}")
    pytracik, solver = _tracik(robot)
    targets_q = robot.random_configurations(config.n, np.random.default_rng([config.seed, 0]))
    sir_rng = np.random.default_rng([config.seed, 1])
    seed_rng = np.random.default_rng([config.seed, 2])
    # untimed: numba's kernels load (or compile, on a fresh install) on SIR's first solve
    warm = robot.fk(targets_q[0])
    ik.solve(robot, warm, solver="sir", seed=0)
    pytracik.ik(solver, targets_q[0], *warm.position, *warm.quaternion_wxyz[[1, 2, 3, 0]])
    rows: list[dict[str, float]] = []
    bar = Progress(config.n, f"bench ik {config.robot}: sir vs tracik", progress)
    interrupted = False
    try:
        for i, q in enumerate(targets_q):
            target = robot.fk(q)
            reference = oracle_solutions(robot, target, kind, config.seed + i)
            t0 = time.perf_counter()
            sir = ik.solve(robot, target, solver="sir", seed=sir_rng)
            sir_s = time.perf_counter() - t0
            w, x, y, z = target.quaternion_wxyz
            seeds = robot.random_configurations(config.seeds, seed_rng)
            found = []
            t0 = time.perf_counter()
            for s in seeds:
                out = pytracik.ik(solver, s, *target.position, x, y, z, w)
                if out[0] >= 0:
                    found.append(np.asarray(out[1:], dtype=float))
            tracik_s = time.perf_counter() - t0
            distinct = np.array(found) if found else np.empty((0, robot.dof))
            if len(distinct):
                distinct = distinct[merge_duplicates(distinct, DISTINCT_RAD)]
            turns = _modulo_turns(robot, reference)
            rows.append(
                {
                    "sir_s": sir_s,
                    "tracik_s": tracik_s,
                    "reference": len(reference),
                    "sir_found": matched(robot, reference, sir.solutions, kind),
                    "tracik_found": matched(robot, reference, distinct, kind),
                    "reference_mod_2pi": len(turns),
                    "sir_found_mod_2pi": matched(robot, turns, sir.solutions, "clik64"),
                    "tracik_found_mod_2pi": matched(robot, turns, distinct, "clik64"),
                }
            )
            bar.update(i + 1)
    except KeyboardInterrupt:
        interrupted = True
    return {
        "benchmark": "ik_vs_tracik",
        "inputs": {
            "robot": config.robot,
            "n": config.n,
            "seeds": config.seeds,
            "seed": config.seed,
        },
        "interrupted": interrupted,
        "poses_done": len(rows),
        "results": _figures(rows),
        "tracik": {"timeout_s": TRACIK_TIMEOUT_S, "epsilon": TRACIK_EPSILON, "mode": "Speed"},
        **run_metadata(),
    }


def _modulo_turns(robot: Robot, Q: np.ndarray) -> np.ndarray:
    """``Q`` with the 2π copies of a solution (periodic joints) counted once, wrapped."""
    if len(Q) == 0:
        return Q
    wrapped = canonical(robot, Q)
    return wrapped[merge_duplicates(wrapped, DISTINCT_RAD)]


def _figures(rows: list[dict[str, float]]) -> dict[str, Any]:
    if not rows:
        return {}
    sir = [r["sir_s"] for r in rows]
    tracik = [r["tracik_s"] for r in rows]
    total = sum(r["reference"] for r in rows) or 1
    turns = sum(r["reference_mod_2pi"] for r in rows) or 1
    return {
        "sir_time_median_s": percentile(sir, 50),
        "sir_time_p95_s": percentile(sir, 95),
        "tracik_time_median_s": percentile(tracik, 50),
        "tracik_time_p95_s": percentile(tracik, 95),
        "ratio_median_per_pose": percentile([a / b for a, b in zip(sir, tracik, strict=True)], 50),
        "ratio_of_medians": percentile(sir, 50) / percentile(tracik, 50),
        "sir_recall": sum(r["sir_found"] for r in rows) / total,
        "tracik_recall": sum(r["tracik_found"] for r in rows) / total,
        "reference_solutions": total,
        # the same with the 2π copies of a solution (joint 6's ±400°) counted once
        "sir_recall_mod_2pi": sum(r["sir_found_mod_2pi"] for r in rows) / turns,
        "tracik_recall_mod_2pi": sum(r["tracik_found_mod_2pi"] for r in rows) / turns,
    }


def format_vs_report(record: dict[str, Any]) -> str:
    """The comparison as a table."""
    f, inputs = record["results"], record["inputs"]
    if not f:
        return "no pose finished"
    header = ["solver", "median ms", "p95 ms", "recall", "recall mod 2π"]
    labels = (("sir (all solutions)", "sir"), (f"tracik ({inputs['seeds']} seeds)", "tracik"))
    table = [
        [
            label,
            f"{1e3 * f[f'{key}_time_median_s']:.3f}",
            f"{1e3 * f[f'{key}_time_p95_s']:.3f}",
            f"{100 * f[f'{key}_recall']:.2f}%",
            f"{100 * f[f'{key}_recall_mod_2pi']:.2f}%",
        ]
        for label, key in labels
    ]
    return (
        f"SIR against TRAC-IK, {record['poses_done']} poses of {inputs['robot']}, seed "
        f"{inputs['seed']}\n{format_table(table, header)}\n"
        f"SIR / TRAC-IK: median of per-pose ratios {f['ratio_median_per_pose']:.3f}, ratio of "
        f"medians {f['ratio_of_medians']:.3f}"
    )
