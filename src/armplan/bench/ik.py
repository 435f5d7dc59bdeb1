"""``armplan bench ik``: IK success, speed and accuracy on random reachable targets.

Targets are FK poses of configurations drawn uniformly inside the limits with ``seed``; the
solver gets its own generator derived from the same seed. Every returned solution is checked
again here, independently of the solver: FK through Pinocchio, the pose error, the limits.
Ctrl-C stops the run and the poses finished so far are still reported (``interrupted: true``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .. import ik
from ..robot.model import Robot
from .report import Progress, format_table, percentile, run_metadata

__all__ = ["IKBenchConfig", "format_ik_report", "run_ik_benchmark"]


@dataclass(frozen=True)
class IKBenchConfig:
    """Inputs of an IK benchmark run."""

    robot: str
    solver: str = "clik"
    n: int = 1000
    seed: int = 0
    verify_tol: float = 1e-9


def run_ik_benchmark(robot: Robot, config: IKBenchConfig, progress: bool = False) -> dict[str, Any]:
    """Solve ``config.n`` random reachable targets and return the JSON-ready record."""
    targets_q = robot.random_configurations(config.n, np.random.default_rng([config.seed, 0]))
    solver_rng = np.random.default_rng([config.seed, 1])
    times, counts, iterations, fk_evals = [], [], [], []
    solved = verified = 0
    max_pos = max_rot = 0.0
    bar = Progress(config.n, f"bench ik {config.robot}/{config.solver}", progress)
    interrupted = False
    done = 0
    try:
        for done, q in enumerate(targets_q, start=1):
            target = robot.fk(q)
            res = ik.solve(robot, target, solver=config.solver, seed=solver_rng)
            times.append(res.stats.time_s)
            counts.append(len(res))
            iterations.append(res.stats.iterations)
            fk_evals.append(res.stats.fk_evaluations)
            if res.success:
                solved += 1
                errs = [robot.fk(s).error(target) for s in res.solutions]
                pos = max(e.position_m for e in errs)
                rot = max(e.rotation_rad for e in errs)
                max_pos, max_rot = max(max_pos, pos), max(max_rot, rot)
                inside = bool(np.all(robot.within_limits(res.solutions, tol=1e-12)))
                verified += int(pos <= config.verify_tol and rot <= config.verify_tol and inside)
            bar.update(done)
    except KeyboardInterrupt:
        interrupted = True
        done = len(times)
    n_done = max(done, 1)
    return {
        "benchmark": "ik",
        "inputs": {
            "robot": config.robot,
            "solver": config.solver,
            "n": config.n,
            "seed": config.seed,
            "dof": robot.dof,
            "ee_frame": robot.ee_frame,
        },
        "interrupted": interrupted,
        "poses_done": done,
        "figures": {
            "success_rate": solved / n_done,
            "verified_rate": verified / n_done,
            "solutions_per_pose_mean": float(np.mean(counts)) if counts else float("nan"),
            "solutions_per_pose_max": int(max(counts)) if counts else 0,
            "time_median_s": percentile(times, 50),
            "time_p95_s": percentile(times, 95),
            "time_mean_s": float(np.mean(times)) if times else float("nan"),
            "iterations_median": percentile(iterations, 50),
            "fk_evaluations_median": percentile(fk_evals, 50),
            "max_position_error_m": max_pos,
            "max_rotation_error_rad": max_rot,
        },
        **run_metadata(),
    }


def format_ik_report(record: dict[str, Any]) -> str:
    """The record as a printed table."""
    f, i = record["figures"], record["inputs"]
    rows = [
        [
            i["robot"],
            i["solver"],
            record["poses_done"],
            f"{100 * f['success_rate']:.1f}%",
            f"{100 * f['verified_rate']:.1f}%",
            f["solutions_per_pose_mean"],
            1e3 * f["time_median_s"],
            1e3 * f["time_p95_s"],
            f["iterations_median"],
            f["max_position_error_m"],
            f["max_rotation_error_rad"],
        ]
    ]
    header = [
        "robot",
        "solver",
        "poses",
        "success",
        "verified",
        "sol/pose",
        "median ms",
        "p95 ms",
        "iters",
        "max pos err m",
        "max rot err rad",
    ]
    note = " (interrupted)" if record["interrupted"] else ""
    cores = record["machine"]["cpu_count"]
    return f"IK benchmark{note}, seed {i['seed']}, {cores} cores\n" + format_table(rows, header)
