"""``armplan bench pipeline``: planning to the whole free IK solution set against planning to
the nearest IK solution only (what a single IK answer gives), on random reachable goal poses
of one scene, in one run; and the planning time of a scene's query over several seeds.

Per goal pose (FK of a random in-limit, collision-free configuration), from the scene's
first query's start: the goal set (``choose="all"``) and the nearest IK solution, planned only
when it is free (blocked, the single-answer way has failed). With armplan's planners (the
default ``LOS+RRTConnect``) the goal set is tried nearest first, so the comparison measures
what planning past a blocked nearest solution gains. Figures: both success rates,
the median planning time of each over the poses both solved and their ratio, and the
median planning time of the scene's first query over ``seeds`` seeds. Planning times are the
planners' own (``PlanResult.solve_time_s``); OMPL's simplification of the path is reported
beside them.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from ..collision.scene import load_scene
from ..errors import InvalidArgumentError
from ..pipeline import plan_to_pose
from .report import format_table, percentile, run_interruptible, run_metadata

__all__ = ["PipelineBenchConfig", "format_pipeline_report", "run_pipeline_benchmark"]


@dataclass(frozen=True)
class PipelineBenchConfig:
    scene: str
    n: int = 100
    seeds: int = 20
    seed: int = 0
    planner: str = "LOS+RRTConnect"
    time_limit: float = 5.0


def run_pipeline_benchmark(config: PipelineBenchConfig, progress: bool = False) -> dict[str, Any]:
    """Run the benchmark (see the module doc); Ctrl-C keeps the poses finished."""
    scene = load_scene(config.scene)
    robot = scene.robot
    if not scene.queries:
        raise InvalidArgumentError(
            f"{config.scene}: the benchmark needs a query (its start, and its goal's pose)"
        )
    query = scene.queries[0]
    rng = np.random.default_rng(config.seed)
    goals: list[Any] = []
    for _ in range(100 * config.n):
        if len(goals) == config.n:
            break
        q = robot.random_configuration(rng)
        if not scene.world.in_collision(q):
            goals.append(robot.fk(q))
    else:
        raise InvalidArgumentError(
            f"{config.scene}: {len(goals)} collision-free configurations in {100 * config.n} "
            "draws: the scene leaves too little free space to draw goals from"
        )
    rows: list[dict[str, Any]] = []
    options: dict[str, Any] = {"planner": config.planner, "time_limit": config.time_limit}

    def one(i: int) -> None:
        every = plan_to_pose(scene, goals[i], query.start, seed=config.seed + i, **options)
        row: dict[str, Any] = {
            "pose": i,
            "ik_solutions": len(every.solutions),
            "free": every.counts()["free"],
            "all_solved": every.solved,
            "all_time_s": every.plan.solve_time_s if every.plan is not None else None,
            "ik_solved": bool(every.ik is not None and every.ik.success),
            "nearest_free": False,
            "nearest_solved": False,
            "nearest_time_s": None,
        }
        if every.ik is not None and every.ik.success:
            nearest = int(np.argmin(every.ik.distances(query.start)))
            row["nearest_free"] = every.solutions[nearest].status == "free"
            if row["nearest_free"]:
                single = plan_to_pose(
                    scene,
                    goals[i],
                    query.start,
                    choose="nearest",
                    seed=config.seed + i,
                    **options,
                )
                row["nearest_solved"] = single.solved
                row["nearest_time_s"] = (
                    single.plan.solve_time_s if single.plan is not None else None
                )
        rows.append(row)

    interrupted = run_interruptible(
        list(range(config.n)), one, f"bench pipeline {scene.source}", progress
    )
    seed_times: list[float] = []
    seed_solved: list[bool] = []
    seed_simplify: list[float] = []
    if not interrupted:

        def seeded(s: int) -> None:
            r = plan_to_pose(scene, robot.fk(query.goal), query.start, seed=s, **options)
            seed_solved.append(r.solved)
            if r.solved and r.plan is not None:
                seed_times.append(r.plan.solve_time_s)
                seed_simplify.append(r.plan.simplify_time_s)

        interrupted = run_interruptible(
            list(range(config.seeds)), seeded, "bench pipeline: query seeds", progress
        )
    both = [r for r in rows if r["all_solved"] and r["nearest_solved"]]
    t_all = [r["all_time_s"] for r in both]
    t_near = [r["nearest_time_s"] for r in both]
    done = max(len(rows), 1)
    return {
        "benchmark": "pipeline",
        "config": asdict(config),
        **run_metadata(),
        "interrupted": interrupted,
        "poses_done": len(rows),
        "figures": {
            "all_success_rate": sum(r["all_solved"] for r in rows) / done,
            "nearest_success_rate": sum(r["nearest_solved"] for r in rows) / done,
            "nearest_blocked_rate": sum(r["ik_solved"] and not r["nearest_free"] for r in rows)
            / done,
            "unreachable_rate": sum(not r["ik_solved"] for r in rows) / done,
            "median_all_plan_s": percentile(t_all, 50),
            "median_nearest_plan_s": percentile(t_near, 50),
            "time_ratio_all_to_nearest": percentile(t_all, 50) / percentile(t_near, 50)
            if both
            else float("nan"),
            "query": query.name,
            "query_median_plan_s": percentile(seed_times, 50),
            "query_median_simplify_s": percentile(seed_simplify, 50),
            "query_seeds": len(seed_solved),
            "query_solved": sum(seed_solved),
        },
        "rows": rows,
    }


def format_pipeline_report(record: dict[str, Any]) -> str:
    f, c = record["figures"], record["config"]
    table = format_table(
        [
            [
                "goal set (all free IK solutions)",
                f"{100 * f['all_success_rate']:.1f}%",
                1e3 * f["median_all_plan_s"],
            ],
            [
                "nearest IK solution only",
                f"{100 * f['nearest_success_rate']:.1f}%",
                1e3 * f["median_nearest_plan_s"],
            ],
        ],
        ["planning to", "success", "median planner ms (both solved)"],
    )
    return "\n".join(
        [
            f"pipeline benchmark: {c['scene']}, {record['poses_done']} goal poses"
            + (f" of {c['n']} (interrupted)" if record["interrupted"] else "")
            + f", planner {c['planner']}, seed {c['seed']}",
            table,
            f"nearest IK solution blocked on {100 * f['nearest_blocked_rate']:.1f}% of the poses;"
            f" time ratio goal set / nearest {f['time_ratio_all_to_nearest']:.3g}",
            f"query {f['query']!r}: solved {f['query_solved']} of {f['query_seeds']} seeds, "
            f"median planning time {1e3 * f['query_median_plan_s']:.1f} ms (+ "
            f"{1e3 * f['query_median_simplify_s']:.1f} ms simplifying the path)",
        ]
    )
