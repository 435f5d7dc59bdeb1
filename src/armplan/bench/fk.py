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

from ..errors import InvalidArgumentError
from ..robot.model import Robot
from .report import format_table, run_metadata

__all__ = ["MAX_CONFIGURATIONS", "FKBenchConfig", "format_fk_report", "run_fk_benchmark"]

MAX_CONFIGURATIONS = 10_000_000  # ~2 GiB for a 6-joint arm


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
    configurations. Ctrl-C keeps the timings finished so far (``interrupted``); ``n`` is
    refused up front beyond :data:`MAX_CONFIGURATIONS`, with the memory it would take."""
    per = 8 * robot.dof * 2 + 8 * robot.model.nq + 112  # Q, the batch's work, Pinocchio copies
    if config.n > MAX_CONFIGURATIONS:
        raise InvalidArgumentError(
            f"n = {config.n} configurations need ~{config.n * per / 2**30:.3g} GiB; at most "
            f"{MAX_CONFIGURATIONS:,} (~{MAX_CONFIGURATIONS * per / 2**30:.2g} GiB)"
        )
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
    times: dict[str, float | None] = {"raw": None, "fk": None, "batch": None}
    interrupted = False
    try:
        for name, fn in (("raw", raw), ("fk", wrapped), ("batch", batch)):
            times[name] = _median_time(fn, config.repeats) / n
    except KeyboardInterrupt:
        interrupted = True
    t_raw, t_fk, t_batch = times["raw"], times["fk"], times["batch"]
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
            "fk_over_pinocchio": _ratio(t_fk, t_raw),
            "fk_batch_over_pinocchio": _ratio(t_batch, t_raw),
            "fk_batch_max_position_diff_m": worst,
        },
        "interrupted": interrupted,
        **run_metadata(),
    }


def _ratio(a: float | None, b: float | None) -> float | None:
    return None if a is None or b is None else a / b


def _us(value: float | None) -> float | str:
    return "-" if value is None else 1e6 * value


def format_fk_report(record: dict[str, Any]) -> str:
    f, i = record["figures"], record["inputs"]
    rows = [
        ["pinocchio FK (baseline)", _us(f["pinocchio_per_call_s"]), 1.0],
        ["Robot.fk -> Pose", _us(f["fk_per_call_s"]), f["fk_over_pinocchio"] or "-"],
        [
            f"Robot.fk_batch, N={i['n']}",
            _us(f["fk_batch_per_config_s"]),
            f["fk_batch_over_pinocchio"] or "-",
        ],
    ]
    note = " (interrupted)" if record.get("interrupted") else ""
    head = f"FK benchmark{note}, {i['robot']}, median of {i['repeats']} repeats\n"
    return head + format_table(rows, ["method", "µs per configuration", "ratio to baseline"])
