"""``armplan bench fk``: cost of one FK call and of batched FK, against raw Pinocchio.

Baseline in the same run: Pinocchio's own ``forwardKinematics`` + ``updateFramePlacement``
called from Python, per configuration. Figures are medians over ``repeats``.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import numpy as np
import pinocchio as pin

from ..robot.model import Robot
from .report import format_table, run_metadata

__all__ = ["FKBenchConfig", "format_fk_report", "run_fk_benchmark"]


@dataclass(frozen=True)
class FKBenchConfig:
    robot: str
    n: int = 10_000
    repeats: int = 7
    seed: int = 0


def _median_time(fn: Any, repeats: int) -> float:
    samples = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        samples.append(time.perf_counter() - t0)
    return float(np.median(samples))


def run_fk_benchmark(robot: Robot, config: FKBenchConfig) -> dict[str, Any]:
    """Time raw Pinocchio FK, :meth:`Robot.fk` and :meth:`Robot.fk_batch` on ``n``
    configurations."""
    Q = robot.random_configurations(config.n, config.seed)
    Qp = [robot.chain.to_pinocchio(q) for q in Q]
    model, data, fid = robot.model, robot.model.createData(), robot.ee_frame_id

    def raw() -> None:
        for qp in Qp:
            pin.forwardKinematics(model, data, qp)
            pin.updateFramePlacement(model, data, fid)

    def wrapped() -> None:
        for q in Q:
            robot.fk(q)

    def batch() -> None:
        robot.fk_batch(Q)

    n = config.n
    t_raw = _median_time(raw, config.repeats) / n
    t_fk = _median_time(wrapped, config.repeats) / n
    t_batch = _median_time(batch, config.repeats) / n
    worst = float(
        np.max(
            np.abs(
                robot.fk_batch(Q[:200]).position - np.array([robot.fk(q).position for q in Q[:200]])
            )
        )
    )
    return {
        "benchmark": "fk",
        "inputs": {
            "robot": config.robot,
            "n": n,
            "repeats": config.repeats,
            "seed": config.seed,
            "dof": robot.dof,
            "ee_frame": robot.ee_frame,
        },
        "figures": {
            "pinocchio_per_call_s": t_raw,
            "fk_per_call_s": t_fk,
            "fk_batch_per_config_s": t_batch,
            "fk_over_pinocchio": t_fk / t_raw,
            "fk_batch_over_pinocchio": t_batch / t_raw,
            "fk_batch_max_position_diff_m": worst,
        },
        **run_metadata(),
    }


def format_fk_report(record: dict[str, Any]) -> str:
    f, i = record["figures"], record["inputs"]
    rows = [
        ["pinocchio FK (baseline)", 1e6 * f["pinocchio_per_call_s"], 1.0],
        ["Robot.fk -> Pose", 1e6 * f["fk_per_call_s"], f["fk_over_pinocchio"]],
        [
            f"Robot.fk_batch, N={i['n']}",
            1e6 * f["fk_batch_per_config_s"],
            f["fk_batch_over_pinocchio"],
        ],
    ]
    head = f"FK benchmark, {i['robot']}, median of {i['repeats']} repeats\n"
    return head + format_table(rows, ["method", "µs per configuration", "ratio to baseline"])
