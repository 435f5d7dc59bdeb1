"""``armplan bench ik``: IK success, recall, precision, speed and accuracy.

Targets are FK poses of configurations drawn uniformly inside the limits with ``seed``; each
solver gets its own generator derived from the same seed. Every returned solution is checked
here, independently of the solver: Pinocchio FK, the pose error, the limits (``precision`` is
the fraction that reproduces the target within ``verify_tol``). Against the reference set of
:mod:`armplan.bench.ik_oracle`, ``recall`` is the fraction of reference solutions a solver
found. With ``--solver all`` the run adds: unreachable targets just outside the workspace
(false solutions must be 0), CLIK's recall from 1, 8 and 32 seeds, SIR's attempt-1 baseline
(uniform random particles) at equal budget and at equal recall, and on redundant arms the
number of solutions pairwise ≥ 0.1 rad apart. Wherever SIR runs, ``batch`` times
:func:`armplan.ik.solve_many` on the same targets against them one by one and against the
numpy path (``kernel=False``), in the same run, and checks the batch gives the one-by-one
results. Ctrl-C stops the run; the poses finished so far are still reported
(``interrupted: true``).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .. import ik
from ..pose import Pose
from ..robot.model import Robot
from .ik_oracle import diversity, matched, oracle_kind, oracle_solutions
from .report import Progress, format_table, percentile, run_metadata

__all__ = ["IKBenchConfig", "format_ik_report", "run_ik_benchmark", "solvers_for"]

CLIK_SEEDS = (1, 8, 32)
MAX_BASELINE_PARTICLES = 2**18  # the uniform baseline stops doubling here


@dataclass(frozen=True)
class IKBenchConfig:
    """Inputs of an IK benchmark run. ``solver`` is a registered name or "all"."""

    robot: str
    solver: str = "clik"
    n: int = 1000
    seed: int = 0
    verify_tol: float = 1e-9
    unreachable_n: int = 100
    baseline_n: int = 50
    options: dict[str, Any] = field(default_factory=dict)


def solvers_for(robot: Robot, solver: str) -> list[str]:
    """The solvers a run covers: ``solver`` itself, or every one that applies to ``robot``."""
    if solver != "all":
        return [solver]
    return ["sir", "clik", *(["opw"] if oracle_kind(robot) == "opw" else [])]


class _Tally:
    """Per-solver accumulators."""

    def __init__(self) -> None:
        self.times: list[float] = []
        self.counts: list[int] = []
        self.evals: list[int] = []
        self.iterations: list[int] = []
        self.solved = self.verified_poses = 0
        self.solutions = self.precise = 0
        self.ref_total = self.ref_found = 0
        self.max_pos = self.max_rot = 0.0
        self.diverse: list[int] = []

    def add(self, robot: Robot, target: Pose, res: ik.IKResult, tol: float) -> None:
        self.times.append(res.stats.time_s)
        self.counts.append(len(res))
        self.evals.append(res.stats.fk_evaluations)
        self.iterations.append(res.stats.iterations)
        if not res.success:
            return
        self.solved += 1
        ok_all = True
        for q in res.solutions:
            err = robot.fk(q).error(target)
            inside = bool(robot.within_limits(q, tol=1e-12))
            ok = err.position_m <= tol and err.rotation_rad <= tol and inside
            self.precise += int(ok)
            ok_all &= ok
            self.max_pos = max(self.max_pos, err.position_m)
            self.max_rot = max(self.max_rot, err.rotation_rad)
        self.solutions += len(res)
        self.verified_poses += int(ok_all)

    def figures(self, n: int) -> dict[str, Any]:
        n = max(n, 1)
        return {
            "success_rate": self.solved / n,
            "verified_rate": self.verified_poses / n,
            "precision": self.precise / self.solutions if self.solutions else float("nan"),
            "recall": self.ref_found / self.ref_total if self.ref_total else float("nan"),
            "reference_solutions": self.ref_total,
            "solutions_per_pose_mean": float(np.mean(self.counts)) if self.counts else 0.0,
            "solutions_per_pose_max": int(max(self.counts)) if self.counts else 0,
            "time_median_s": percentile(self.times, 50),
            "time_p95_s": percentile(self.times, 95),
            "time_mean_s": float(np.mean(self.times)) if self.times else float("nan"),
            "iterations_median": percentile(self.iterations, 50),
            "fk_evaluations_median": percentile(self.evals, 50),
            "max_position_error_m": self.max_pos,
            "max_rotation_error_rad": self.max_rot,
            **(
                {
                    "diverse_solutions_median": percentile(self.diverse, 50),
                    "diverse_solutions_min": int(min(self.diverse)),
                }
                if self.diverse
                else {}
            ),
        }


def run_ik_benchmark(robot: Robot, config: IKBenchConfig, progress: bool = False) -> dict[str, Any]:
    """Run the benchmark (see the module doc) and return the JSON-ready record."""
    solvers = solvers_for(robot, config.solver)
    kind = oracle_kind(robot) if (config.solver == "all" or "sir" in solvers) else None
    targets_q = robot.random_configurations(config.n, np.random.default_rng([config.seed, 0]))
    rngs = {s: np.random.default_rng([config.seed, 1, i]) for i, s in enumerate(solvers)}
    tallies = {s: _Tally() for s in solvers}
    seeds_found = {k: 0 for k in CLIK_SEEDS}
    extras = config.solver == "all"
    # untimed: numba's kernels load (or compile, on a fresh install) on a solver's first solve
    if config.n:
        warm = robot.fk(targets_q[0])
        for s in solvers:
            options = config.options if s == config.solver else {}
            ik.solve(robot, warm, solver=s, seed=0, **options)
    bar = Progress(config.n, f"bench ik {config.robot}/{config.solver}", progress)
    interrupted, done = False, 0
    try:
        for done, q in enumerate(targets_q, start=1):
            target = robot.fk(q)
            reference = (
                oracle_solutions(robot, target, kind, config.seed + done)
                if kind
                else np.empty((0, robot.dof))
            )
            for s in solvers:
                res = ik.solve(
                    robot,
                    target,
                    solver=s,
                    seed=rngs[s],
                    **(config.options if s == config.solver else {}),
                )
                tally = tallies[s]
                tally.add(robot, target, res, config.verify_tol)
                if kind:
                    tally.ref_total += len(reference)
                    tally.ref_found += matched(robot, reference, res.solutions, kind)
                if robot.dof > 6:
                    tally.diverse.append(diversity(res.solutions))
            if extras and kind:
                for k in CLIK_SEEDS:
                    res = ik.solve(
                        robot, target, solver="clik", seed=rngs["clik"], distinct=True, restarts=k
                    )
                    seeds_found[k] += matched(robot, reference, res.solutions, kind)
            bar.update(done)
    except KeyboardInterrupt:
        interrupted, done = True, len(tallies[solvers[0]].times)
    record: dict[str, Any] = {
        "benchmark": "ik",
        "inputs": {
            "robot": config.robot,
            "solver": config.solver,
            "solvers": solvers,
            "n": config.n,
            "seed": config.seed,
            "dof": robot.dof,
            "ee_frame": robot.ee_frame,
            "oracle": kind,
            "options": config.options,
        },
        "interrupted": interrupted,
        "poses_done": done,
        "results": {s: t.figures(done) for s, t in tallies.items()},
    }
    record["figures"] = record["results"][solvers[0]]
    if extras and kind and not interrupted:
        total = tallies[solvers[0]].ref_total
        record["clik_seeds_recall"] = {
            str(k): v / total if total else float("nan") for k, v in seeds_found.items()
        }
    if "sir" in solvers and not interrupted:
        try:
            record["batch"] = _batch(robot, config, [robot.fk(q) for q in targets_q[:done]])
        except KeyboardInterrupt:
            record["interrupted"] = interrupted = True
    if extras and "sir" in solvers and not interrupted:
        record["unreachable"] = _unreachable(robot, config)
        if kind:
            record["baseline"] = _baseline(robot, config, kind)
    record.update(run_metadata())
    return record


def _batch(robot: Robot, config: IKBenchConfig, targets: list[Pose]) -> dict[str, Any]:
    """SIR's :func:`~armplan.ik.solve_many` per pose, against the same poses one by one
    (each with the generator solve_many gives it) and on the numpy path, in this run."""
    options = config.options if config.solver == "sir" else {}

    def timed(run: Any) -> tuple[list[ik.IKResult], float]:
        start = time.perf_counter()
        out = run()
        return out, (time.perf_counter() - start) / max(len(targets), 1)

    batch, t_batch = timed(
        lambda: ik.solve_many(robot, targets, solver="sir", seed=config.seed, **options)
    )
    alone, t_alone = timed(
        lambda: [
            ik.solve(
                robot, t, solver="sir", seed=np.random.default_rng([config.seed, i]), **options
            )
            for i, t in enumerate(targets)
        ]
    )
    numpy_options = {**options, "kernel": False}
    slow, t_numpy = timed(
        lambda: ik.solve_many(robot, targets, solver="sir", seed=config.seed, **numpy_options)
    )
    identical = all(
        np.array_equal(a.solutions, b.solutions) for a, b in zip(batch, alone, strict=True)
    )
    return {
        "poses": len(targets),
        "batch_ms_per_pose": 1e3 * t_batch,
        "one_by_one_ms_per_pose": 1e3 * t_alone,
        "numpy_path_ms_per_pose": 1e3 * t_numpy,
        "one_by_one_over_batch": t_alone / t_batch if t_batch else float("nan"),
        "numpy_path_over_batch": t_numpy / t_batch if t_batch else float("nan"),
        "identical_to_one_by_one": identical,
        "solutions_batch": sum(len(r) for r in batch),
        "solutions_numpy_path": sum(len(r) for r in slow),
    }


def _outside_workspace(robot: Robot, config: IKBenchConfig) -> list[Pose]:
    """Reachable poses pushed radially outward past the farthest sampled tool distance."""
    rng = np.random.default_rng([config.seed, 2])
    sample = robot.fk_batch(robot.random_configurations(20_000, rng)).position
    reach = float(np.max(np.linalg.norm(sample, axis=1)))
    poses = []
    for q in robot.random_configurations(config.unreachable_n, rng):
        pose = robot.fk(q)
        direction = pose.position / max(float(np.linalg.norm(pose.position)), 1e-9)
        poses.append(Pose(direction * reach * rng.uniform(1.02, 1.10), pose.rotation))
    return poses


def _unreachable(robot: Robot, config: IKBenchConfig) -> dict[str, Any]:
    poses = _outside_workspace(robot, config)
    rng = np.random.default_rng([config.seed, 3])
    statuses, false_solutions, times = [], 0, []
    for pose in poses:
        res = ik.solve(robot, pose, solver="sir", seed=rng)
        statuses.append(res.status)
        times.append(res.stats.time_s)
        false_solutions += len(res)
    return {
        "poses": len(poses),
        "reported_unreachable": statuses.count("unreachable"),
        "false_solutions": false_solutions,
        "time_median_s": percentile(times, 50),
    }


def _baseline(robot: Robot, config: IKBenchConfig, kind: str) -> dict[str, Any]:
    """Attempt 1 (uniform particles) vs attempt 2 (the grid) on the first poses."""
    targets = [
        robot.fk(q)
        for q in robot.random_configurations(
            config.baseline_n, np.random.default_rng([config.seed, 0])
        )
    ]
    refs = [oracle_solutions(robot, t, kind, config.seed + i) for i, t in enumerate(targets)]

    def run(**options: Any) -> dict[str, float]:
        rng = np.random.default_rng([config.seed, 4])
        found = total = evals = 0
        start = time.perf_counter()
        for t, ref in zip(targets, refs, strict=True):
            res = ik.solve(robot, t, solver="sir", seed=rng, **options)
            found += matched(robot, ref, res.solutions, kind)
            total += len(ref)
            evals += res.stats.fk_evaluations
        return {
            "recall": found / max(total, 1),
            "time_per_pose_s": (time.perf_counter() - start) / len(targets),
            "fk_evaluations_per_pose": evals / len(targets),
        }

    grid = run()
    rounds = 4
    budget = max(int(grid["fk_evaluations_per_pose"] / rounds), 100)
    equal_budget = run(mode="uniform", particles=budget, rounds=rounds)
    particles, equal_recall = budget, equal_budget
    cap = min(64 * budget, MAX_BASELINE_PARTICLES)
    while equal_recall["recall"] < grid["recall"] and particles * 2 <= cap:
        particles *= 2
        equal_recall = run(mode="uniform", particles=particles, rounds=rounds)
    return {
        "poses": len(targets),
        "grid": grid,
        "uniform_equal_budget": equal_budget,
        "uniform_equal_recall": {
            **equal_recall,
            "particles": particles,
            "reached": equal_recall["recall"] >= grid["recall"],
        },
        "time_ratio_equal_recall": equal_recall["time_per_pose_s"] / grid["time_per_pose_s"],
        "evaluations_ratio_equal_recall": (
            equal_recall["fk_evaluations_per_pose"] / grid["fk_evaluations_per_pose"]
        ),
    }


def format_ik_report(record: dict[str, Any]) -> str:
    """The record as printed tables."""
    i = record["inputs"]
    header = [
        "robot",
        "solver",
        "poses",
        "success",
        "recall",
        "precision",
        "sol/pose",
        "median ms",
        "p95 ms",
        "FK evals",
        "max pos err m",
        "max rot err rad",
    ]
    rows = []
    for s, f in record["results"].items():
        rows.append(
            [
                i["robot"],
                s,
                record["poses_done"],
                f"{100 * f['success_rate']:.1f}%",
                _pct(f["recall"]),
                _pct(f["precision"]),
                f["solutions_per_pose_mean"],
                1e3 * f["time_median_s"],
                1e3 * f["time_p95_s"],
                f["fk_evaluations_median"],
                f["max_position_error_m"],
                f["max_rotation_error_rad"],
            ]
        )
    note = " (interrupted)" if record["interrupted"] else ""
    cores = record["machine"]["cpu_count"]
    out = [
        f"IK benchmark{note}, seed {i['seed']}, reference: {i['oracle'] or 'none'}, {cores} cores",
        format_table(rows, header),
    ]
    if "batch" in record:
        b = record["batch"]
        out.append(
            f"SIR solve_many on the {b['poses']} poses: {b['batch_ms_per_pose']:.3f} ms/pose; "
            f"one by one {b['one_by_one_ms_per_pose']:.3f} ms "
            f"({b['one_by_one_over_batch']:.2f}x), numpy path "
            f"{b['numpy_path_ms_per_pose']:.3f} ms ({b['numpy_path_over_batch']:.1f}x); "
            f"identical to one by one: {'yes' if b['identical_to_one_by_one'] else 'NO'}; "
            f"solutions {b['solutions_batch']} (numpy path {b['solutions_numpy_path']})"
        )
    if "clik_seeds_recall" in record:
        seeds = record["clik_seeds_recall"]
        out.append(
            "CLIK recall of the reference set from k random seeds: "
            + ", ".join(f"k={k}: {_pct(v)}" for k, v in seeds.items())
        )
    if "unreachable" in record:
        u = record["unreachable"]
        out.append(
            f"Unreachable poses (just outside the workspace): {u['reported_unreachable']}"
            f"/{u['poses']} reported unreachable, {u['false_solutions']} false solutions"
        )
    if "baseline" in record:
        b = record["baseline"]
        out.append(
            f"Attempt 1 (uniform particles) on {b['poses']} poses: at equal budget recall "
            f"{_pct(b['uniform_equal_budget']['recall'])} vs grid {_pct(b['grid']['recall'])}; "
            f"equal recall needs {b['uniform_equal_recall']['particles']} particles x 4 rounds "
            f"(reached: {b['uniform_equal_recall']['reached']}), "
            f"{b['time_ratio_equal_recall']:.1f}x the grid's time, "
            f"{b['evaluations_ratio_equal_recall']:.1f}x its FK evaluations"
        )
    for s, f in record["results"].items():
        if "diverse_solutions_median" in f:
            out.append(
                f"{s}: solutions pairwise >= 0.1 rad apart: median "
                f"{f['diverse_solutions_median']:.0f}, min {f['diverse_solutions_min']}"
            )
    return "\n".join(out)


def _pct(value: float) -> str:
    return "n/a" if value != value else f"{100 * value:.2f}%"
