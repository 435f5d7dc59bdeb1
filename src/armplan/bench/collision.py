"""``armplan bench collision``: collision checks per second and their verdicts, step by step.

For each scene (default: the IRB 120 among three boxes, and the Panda scene like pyroboplan's
example), on the same random in-limit configurations, each method's checks per second (median
of ``repeats``, after one warm-up) as a ratio to the baseline — Pinocchio's own
``computeCollisions`` with its default requests over the pairs that can change (world-fixed
pairs removed), what a user would write — and its verdicts against the reference (every pair,
world-fixed ones included, decided one by one by the narrow phase with
:func:`~armplan.collision.world.reliable_requests`). The steps: all pairs; the pairs that can
change; reliable requests; coal's sweep-and-prune broad phase (``CollisionWorld.in_collision``)
and, for the record, its dynamic AABB tree; batches on ``threads`` threads, pair by pair
(``GeometryPool``) and through AABB-tree managers (``CollisionWorld.in_collision_batch``).
For the IRB 120 also the self-collision rate of ``self_rate_n`` random configurations and the
collisions over joint 5's range at q = 0.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from ..collision import CollisionWorld, load_scene
from ..collision.world import reliable_requests
from .cspace import default_scene_dir
from .report import format_table, run_interruptible, run_metadata

__all__ = ["CollisionBenchConfig", "format_collision_report", "run_collision_benchmark"]

BASELINE = "pinocchio, changeable pairs"


@dataclass(frozen=True)
class CollisionBenchConfig:
    scene_dir: str = ""
    scenes: Sequence[str] = ("irb120_boxes", "panda_pyroboplan")
    n: int = 2000
    self_rate_n: int = 10_000
    repeats: int = 3
    threads: int = 2
    seed: int = 0


Check = Callable[[NDArray[np.float64]], NDArray[np.bool_]]


def _one_by_one(model: pin.Model, geom: pin.GeometryModel, gdata: pin.GeometryData) -> Check:
    data = model.createData()
    return lambda P: np.array(
        [pin.computeCollisions(model, data, geom, gdata, q, True) for q in P.T]
    )


def _managed(model: pin.Model, manager: Any) -> Check:
    data = model.createData()
    return lambda P: np.array([pin.computeCollisions(model, data, manager, q, True) for q in P.T])


def _pooled(pool: Any, threads: int) -> Check:
    return lambda P: np.asarray(pin.computeCollisionsInParallel(threads, pool, P, True), bool)


def _methods(world: CollisionWorld, threads: int) -> dict[str, tuple[Check, bool]]:
    """name → (check over Pinocchio configurations (nq, N), whether it takes armplan's q)."""
    model = world.robot.model
    every = world.every_pair_geometry()
    changing = world.geometry
    pool = pin.GeometryPool(model, changing, threads)
    for gdata in pool.getGeometryDatas():
        reliable_requests(gdata)
    tree = reliable_requests(changing.createData())
    methods: dict[str, tuple[Check, bool]] = {
        "pinocchio, all pairs": (_one_by_one(model, every, every.createData()), False),
        BASELINE: (_one_by_one(model, changing, changing.createData()), False),
        "+ reliable requests": (
            _one_by_one(model, changing, reliable_requests(changing.createData())),
            False,
        ),
        "CollisionWorld.in_collision": (
            lambda Q: np.array([world.in_collision(q) for q in Q]),
            True,
        ),
        "(dynamic AABB-tree broad phase)": (
            _managed(
                model, pin.BroadPhaseManager_DynamicAABBTreeCollisionManager(model, changing, tree)
            ),
            False,
        ),
        f"GeometryPool, {threads} threads": (_pooled(pool, threads), False),
        f"CollisionWorld.in_collision_batch, {threads} threads": (
            lambda Q: world.in_collision_batch(Q, threads),
            True,
        ),
    }
    if not world.broadphase:  # the broad phase is not used by this world (see its doc)
        del methods["(dynamic AABB-tree broad phase)"]
    return methods


def _reference(world: CollisionWorld, P: NDArray[np.float64]) -> NDArray[np.bool_]:
    """Every pair, world-fixed ones included, one by one, reliable requests, no stop."""
    geom = world.every_pair_geometry()
    gdata = reliable_requests(geom.createData())
    data = world.robot.model.createData()
    out = np.zeros(P.shape[1], dtype=bool)
    for i, q in enumerate(P.T):
        pin.computeCollisions(world.robot.model, data, geom, gdata, q, False)
        out[i] = any(r.isCollision() for r in gdata.collisionResults)
    return out


def _scene_row(name: str, folder: Path, config: CollisionBenchConfig) -> dict[str, Any]:
    scene = load_scene(folder / f"{name}.yaml")
    world, robot = scene.world, scene.robot
    Q = robot.random_configurations(config.n, config.seed)
    P = robot.chain.to_pinocchio_batch(Q)
    truth = _reference(world, P)
    methods: list[dict[str, Any]] = []
    for label, (check, takes_q) in _methods(world, config.threads).items():
        arg = Q if takes_q else P
        verdicts = check(arg)  # warm-up (thread pools, broad-phase trees)
        times = []
        for _ in range(config.repeats):
            t0 = time.perf_counter()
            check(arg)
            times.append(time.perf_counter() - t0)
        methods.append(
            {
                "method": label,
                "checks_per_s": config.n / float(np.median(times)),
                "mismatches": int(np.count_nonzero(verdicts != truth)),
            }
        )
    base = float(next(m["checks_per_s"] for m in methods if m["method"] == BASELINE))
    for m in methods:
        m["ratio_to_baseline"] = m["checks_per_s"] / base
    row: dict[str, Any] = {
        "scene": name,
        "robot": robot.name,
        "obstacles": len(scene.obstacles),
        "pairs_checked": len(world.geometry.collisionPairs),
        "pairs_decided_at_construction": len(world.fixed_pairs),
        "broadphase": world.broadphase,
        "colliding_fraction": float(truth.mean()),
        "methods": methods,
    }
    if robot.name == "irb120":
        row.update(_irb120_self_collision(robot, config))
    return row


def _irb120_self_collision(robot: Any, config: CollisionBenchConfig) -> dict[str, Any]:
    alone = CollisionWorld(robot)
    rate = alone.in_collision_batch(robot.random_configurations(config.self_rate_n, config.seed))
    sweep = np.zeros((241, robot.dof))
    sweep[:, 4] = np.linspace(robot.lower[4], robot.upper[4], 241)
    return {
        "self_collision_rate": float(rate.mean()),
        "self_collision_n": config.self_rate_n,
        "joint5_sweep_collisions": int(alone.in_collision_batch(sweep).sum()),
        "joint5_sweep_samples": len(sweep),
    }


def run_collision_benchmark(config: CollisionBenchConfig, progress: bool = False) -> dict[str, Any]:
    """Every scene of ``config``; on Ctrl-C the finished scenes are returned
    (``interrupted: true``)."""
    folder = Path(config.scene_dir) if config.scene_dir else default_scene_dir()
    rows: list[dict[str, Any]] = []
    interrupted = run_interruptible(
        config.scenes,
        lambda name: rows.append(_scene_row(name, folder, config)),
        "bench collision",
        progress,
    )
    return {
        "benchmark": "collision",
        "inputs": {
            "scenes": list(config.scenes),
            "n": config.n,
            "self_rate_n": config.self_rate_n,
            "repeats": config.repeats,
            "threads": config.threads,
            "seed": config.seed,
        },
        "interrupted": interrupted,
        "baseline": BASELINE,
        "scenes": rows,
        **run_metadata(),
    }


def format_collision_report(record: dict[str, Any]) -> str:
    i = record["inputs"]
    out = [
        f"Collision checks, {i['n']} random configurations per scene, median of "
        f"{i['repeats']} after a warm-up; ratio to '{record['baseline']}'; mismatches against "
        "every pair decided one by one with reliable requests"
    ]
    for row in record["scenes"]:
        out.append(
            f"\n{row['scene']} ({row['robot']}, {row['obstacles']} obstacles): "
            f"{row['pairs_checked']} pairs checked, {row['pairs_decided_at_construction']} "
            f"decided at construction, {100 * row['colliding_fraction']:.1f} % colliding"
        )
        rows = [
            [m["method"], round(m["checks_per_s"]), m["ratio_to_baseline"], m["mismatches"]]
            for m in row["methods"]
        ]
        out.append(format_table(rows, ["method", "checks/s", "ratio", "mismatches"]))
        if "self_collision_rate" in row:
            out.append(
                f"self-collision: {100 * row['self_collision_rate']:.2f} % of "
                f"{row['self_collision_n']} random configurations; joint 5 over its range at "
                f"q = 0: {row['joint5_sweep_collisions']} of {row['joint5_sweep_samples']} collide"
            )
    if record["interrupted"]:
        out.append("(interrupted: the scenes above are the finished ones)")
    return "\n".join(out)
