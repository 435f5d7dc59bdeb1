"""``armplan bench plan``: every query of a suite of scene files, every planner, many runs, on
``ompl.tools.Benchmark`` — OMPL's log per problem and one Planner Arena SQLite database.

A problem is one query of one scene file. Per problem, one ``Benchmark`` over the planners
(armplan's grid planners only where the robot has 2 or 3 joints), ``runs`` runs each of at most
``time_limit`` s, simplified as OMPL's benchmark does. armplan adds four columns to each run —
``configurations checked``, ``motions checked``, ``explored states`` (grid cells expanded, else
the planner graph's vertices) and ``revalidated`` (the returned path re-checked state by state
and motion by motion by a checker of its own) — by writing them into OMPL's log before it is
parsed: keys a post-run event adds are lost, it receives a copy (STACK-NOTES). Logs and the
database are written atomically; on Ctrl-C the finished problems are kept and the database is
built from them. The summary (success, median and p95 time, median raw and simplified length,
checks and checks per second inside planning, explored states, re-validated runs) is
computed from the database. With
``plain_baseline``, each problem also runs plain OMPL RRTConnect with a Python validity callback
over raw Pinocchio at the same motion resolution (:func:`_run_plain`), and the summary gives
the ratio of RRTConnect's median time to it.
"""

from __future__ import annotations

import contextlib
import gc
import hashlib
import io
import os
import re
import sqlite3
import tempfile
import zlib
from collections.abc import Collection, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin
from ompl import geometric as og
from ompl import tools as ot

from .._files import atomic_write, atomic_write_text
from ..collision import Scene, load_scene
from ..collision.queries import Query
from ..collision.scene import resolve_scene, scene_data
from ..errors import InvalidArgumentError, PlanningError
from ..planning import (
    JointSpace,
    MotionChecker,
    available_planners,
    make_planner,
    require_free,
    revalidate,
    sweep_radii,
    unsupported_reason,
)
from ..planning.checks import Checker, set_batch_threads
from ..planning.grid_checks import GridChecker
from ..planning.plan import (
    MAX_TIME_S,
    explored_states,
    make_setup,
    seed_ompl,
    solution_array,
)
from .parallel import run_jobs
from .report import format_table, percentile, run_metadata

__all__ = ["EXTRA_COLUMNS", "PlanBenchConfig", "format_plan_report", "run_plan_benchmark"]

EXTRA_COLUMNS = (
    ("configurations checked", "INTEGER"),
    ("motions checked", "INTEGER"),
    ("explored states", "INTEGER"),
    ("revalidated", "BOOLEAN"),
)


LOS_COLUMNS = (("los stop", "VARCHAR(16)"), ("los steps", "INTEGER"))
VALIDITIES = ("world", "grid")


@dataclass(frozen=True)
class PlanBenchConfig:
    """What ``armplan bench plan`` runs; ``validity`` "grid" looks states and motions up on
    the conservative C-space grid of ``resolution_deg`` where the robot has 2 or 3 joints (the
    others, and problems whose start or goal lies in a blocked cell, use the world; the
    summary says which); ``workers`` > 1 runs problems in that many processes, ``dask`` (a
    scheduler address) on a dask.distributed cluster."""

    suite: str
    planners: Sequence[str] = ("RRTConnect", "RRT", "PRM", "astar")
    runs: int = 10
    time_limit: float = 1.0
    out: str = "out/bench/plan"
    seed: int = 0
    simplify: bool = True
    params: dict[str, dict[str, Any]] = field(default_factory=dict)
    plain_baseline: bool = False
    validity: str = "world"
    resolution_deg: float = 1.0
    workers: int = 1
    dask: str | None = None


@dataclass(frozen=True)
class Problem:
    """One query of one scene file: ``name`` is "<file stem>:<query>"."""

    name: str
    file: str
    query: str


def suite_problems(suite: str) -> list[Problem]:
    """Every query of the scene files in ``suite`` (a folder or one file), in file-name order;
    a JSON twin of a YAML scene is skipped.

    Raises:
        InvalidArgumentError: no such folder or file, or no query in it.
        SceneError, PlanningError: a malformed scene, a query in collision (named).
    """
    path = resolve_scene(suite)  # "examples/scenes" outside a checkout: the shipped scenes
    if path.is_dir():
        files = sorted(p for p in path.iterdir() if p.suffix.lower() in (".yaml", ".yml", ".json"))
    elif path.is_file():
        files = [path]
    else:
        raise InvalidArgumentError(f"suite {suite!r} is neither a folder nor a scene file")
    problems = []
    for file in files:
        if _twin(file, files):
            continue
        scene = load_scene(file)
        stem = file.name if _stem_taken(file, files) else file.stem
        for query in scene.queries:
            name = f"{stem}:{query.name}"
            for end, q in (("start", query.start), ("goal", query.goal)):
                try:
                    require_free(scene.world, q, end)
                except PlanningError as exc:
                    raise PlanningError(f"{file}: query {query.name!r}: {exc}") from None
            problems.append(Problem(name, str(file.resolve()), query.name))
    if not problems:
        raise InvalidArgumentError(f"suite {suite!r} holds no scene with queries")
    return problems


def _twin(file: Path, files: list[Path]) -> bool:
    """Whether ``file`` is a JSON copy of a YAML scene beside it (the same data)."""
    yaml_file = file.with_suffix(".yaml")
    return (
        file.suffix == ".json" and yaml_file in files and scene_data(file) == scene_data(yaml_file)
    )


def _stem_taken(file: Path, files: list[Path]) -> bool:
    """Whether another scene of the suite has ``file``'s stem (then problems are named by
    the whole file name)."""
    return any(f != file and f.stem == file.stem and not _twin(f, files) for f in files) and (
        not _twin(file, files)
    )


def skipped_files(suite: str) -> dict[str, str]:
    """Scene files of ``suite`` that hold no problem, with the reason."""
    path = Path(suite)
    if not path.is_dir():
        return {}
    files = sorted(p for p in path.iterdir() if p.suffix.lower() in (".yaml", ".yml", ".json"))
    out = {}
    for file in files:
        if _twin(file, files):
            out[file.name] = f"a twin of {file.with_suffix('.yaml').name}"
        elif not load_scene(file).queries:
            out[file.name] = "no queries"
    return out


def _problem_seed(seed: int, problem: str) -> int:
    """A seed per problem, the same whatever runs before it."""
    return (seed * 1_000_003 + zlib.crc32(problem.encode())) % (2**31 - 1)


def run_problem(
    problem: Problem, config: PlanBenchConfig, threads: int | None = None
) -> dict[str, Any]:
    """One problem, in whichever process runs it (serial, a worker process, a dask worker),
    with ``threads`` per batched collision call (default: as set in this process):
    ``{"name", "logs": [(file name, log text)], "skipped": {planner: reason}, "failed": OMPL's
    error or None, "validity": what checked states and motions}``. Nothing is written here:
    the caller writes the logs."""
    if threads is not None:
        set_batch_threads(threads)
    scene = load_scene(problem.file)
    query = scene.query(problem.query)
    out: dict[str, Any] = {"name": problem.name, "logs": [], "skipped": {}, "failed": None}
    try:
        log, out["skipped"], out["validity"] = _run_problem(problem.name, scene, query, config)
        if log is not None:
            out["logs"].append((f"{_file(problem.name)}.log", log))
        if config.plain_baseline:
            plain = _run_plain(problem.name, scene, query, config)
            out["logs"].append((f"{_file(problem.name)}__plain.log", plain))
    except RuntimeError as exc:  # OMPL's C++ exceptions: the other problems go on
        out["failed"] = " ".join(str(exc).split())
    finally:
        gc.collect()  # the problem's OMPL objects go now, not at exit (nanobind's leaks)
    return out


def _setup(
    scene: Scene, query: Query, config: PlanBenchConfig
) -> tuple[Any, JointSpace, Checker, str]:
    """The problem's setup with the validity asked for where it applies (grid lookups need 2
    or 3 joints, and a start and goal in free cells), else the world's; and how to say it."""
    world = scene.world
    if config.validity == "grid" and scene.robot.dof in (2, 3):
        try:
            setup, space, checker = make_setup(
                world, query.start, query.goal, validity="grid",
                resolution_deg=config.resolution_deg,
            )  # fmt: skip
            assert isinstance(checker, GridChecker)
            cells = "/".join(f"{c:.3g}" for c in checker.grid.cell)
            return setup, space, checker, f"grid ({cells} [rad, m] cells)"
        except PlanningError:
            said = "world (the start or goal lies in a blocked cell of the grid)"
    elif config.validity == "grid":
        said = f"world (grid lookups need 2 or 3 joints; {scene.robot.dof} here)"
    else:
        said = "world"
    setup, space, checker = make_setup(world, query.start, query.goal)
    return setup, space, checker, said


def _run_problem(
    name: str, scene: Scene, query: Query, config: PlanBenchConfig
) -> tuple[str | None, dict[str, str], str]:
    """One Benchmark; returns its log text (with armplan's columns; None when no planner can
    plan here), the planners skipped, each with the reason, and the validity used."""
    world = scene.world
    skipped = {p: r for p in config.planners if (r := unsupported_reason(p, world)) is not None}
    if len(skipped) == len(config.planners):
        return None, skipped, config.validity
    seed_ompl(_problem_seed(config.seed, name))
    setup, space, checker, said = _setup(scene, query, config)
    # the re-check is independent of the run: a checker of its own, with no certificate of
    # the planner's motions (it certifies every motion of the path)
    exact = MotionChecker(world, space)
    si = setup.getSpaceInformation()
    bench = ot.Benchmark(setup, name)
    planners = [
        make_planner(p, si, world, config.params.get(p))
        for p in config.planners
        if p not in skipped
    ]
    for planner in planners:
        bench.addPlanner(planner)
    extra: dict[str, list[list[Any]]] = {}
    los: set[str] = set()

    def before(planner: Any) -> None:
        checker.counts.__init__()  # type: ignore[misc]
        if isinstance(checker, MotionChecker):  # a run's certificates are that run's
            checker.certificates.clear()

    def after(planner: Any, run: Any) -> None:
        valid = False
        if setup.haveExactSolutionPath():
            valid = revalidate(exact, solution_array(setup, space)).valid
            exact.certificates.clear()
        counts = checker.counts
        row = [counts.configurations, counts.motions, explored_states(planner, si), int(valid)]
        trace = getattr(planner, "trace", None)
        if trace is not None:  # a LOS planner
            row += [trace.status, max(0, len(trace.path) - 1)]
            los.add(planner.getName())
        extra.setdefault(planner.getName(), []).append(row)

    return _benchmark(bench, before, after, extra, config, los), skipped, said


LOCK_FILE = ".armplan-bench.lock"  # in --out while a benchmark writes there


def _file(problem: str) -> str:
    """A problem's name (``scene:query``) as a log file's name: ``:`` becomes ``__`` and any
    character but letters, digits, ``.``, ``-`` and ``_`` becomes ``_`` (a query named
    ``../../x`` cannot write outside ``--out``), with a digest of the name where one was
    replaced, so two names stay two files."""
    plain = problem.replace(":", "__")
    safe = re.sub(r"[^A-Za-z0-9._-]", "_", plain).lstrip(".") or "_"
    if safe != plain:
        safe = f"{safe[:150]}-{hashlib.sha256(problem.encode()).hexdigest()[:10]}"
    return safe


@contextmanager
def _locked(out: Path) -> Iterator[None]:
    """``out`` held by this process for the block: a second benchmark into the same folder
    is refused (InvalidArgumentError naming the process) rather than mixing or losing
    either's results; a lock left by a process that no longer runs is taken over."""
    lock = out / LOCK_FILE
    for _ in range(2):
        try:
            fd = os.open(lock, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o644)
        except FileExistsError:
            try:
                pid = int(lock.read_text().strip() or "0")
            except (OSError, ValueError):
                pid = 0
            if pid > 0 and _running(pid):
                raise InvalidArgumentError(
                    f"--out {str(out)!r} is in use by another benchmark (PID {pid}): wait for "
                    "it to end, or give another folder"
                ) from None
            lock.unlink(missing_ok=True)  # stale: its process is gone
            continue
        with os.fdopen(fd, "w") as f:
            f.write(str(os.getpid()))
        break
    try:
        yield
    finally:
        lock.unlink(missing_ok=True)


def _running(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _benchmark(
    bench: Any,
    before: Any,
    after: Any,
    extra: dict[str, list[list[Any]]],
    config: PlanBenchConfig,
    los: Collection[str] = (),
) -> str:
    """Run ``bench`` with the events; its log text with armplan's columns (and the LOS
    columns for the planners in ``los``)."""
    bench.setPreRunEvent(before)
    bench.setPostRunEvent(after)
    bench.benchmark(
        ot.Request(config.time_limit, 4096.0, config.runs, 0.05, False, False, config.simplify)
    )
    with tempfile.TemporaryDirectory(prefix="armplan-bench-") as folder:
        path = Path(folder) / "run.log"
        bench.saveResultsToFile(str(path))
        return add_columns(path.read_text(encoding="utf-8"), extra, los)


PLAIN_STEP_M = 0.005  # [m] the baseline's state spacing: armplan's before certified motions


def _run_plain(name: str, scene: Scene, query: Query, config: PlanBenchConfig) -> str:
    """The baseline: plain OMPL RRTConnect, its Python validity callback running Pinocchio's
    ``computeCollisions`` (default requests, the pairs that can change), OMPL's own discrete
    motion checks at the joint-space resolution that moves no robot point more than
    :data:`PLAIN_STEP_M` (step ``PLAIN_STEP_M / ‖R‖₂``, R the sweep
    radii: Σ R_j |Δq_j| ≤ ‖R‖₂ ‖Δq‖₂). Shown as ``RRTConnect_plain`` in the same experiment.

    What differs besides the callback: one uniform joint-space step, so on a motion of the
    joints with small R (the wrist) it checks more states than armplan's sweep-bound count (up
    to ‖R‖₂ / R_j times), and its states carry no margin, so its paths may clip corners between
    states (re-validation then says so). The ratio is of the same guarantee of state spacing,
    not of the same number of checks."""
    world = scene.world
    robot = world.robot
    seed_ompl(_problem_seed(config.seed, name))
    space = JointSpace(robot)
    setup = og.SimpleSetup(space.space)
    si = setup.getSpaceInformation()
    model, data = robot.model, robot.model.createData()
    geom, gdata = world.geometry, world.geometry.createData()
    chain = robot.chain
    checks = [0]

    def valid(state: Any) -> bool:
        checks[0] += 1
        q = chain.to_pinocchio(space.to_array(state))
        return not pin.computeCollisions(model, data, geom, gdata, q, True)

    setup.setStateValidityChecker(valid)
    step = PLAIN_STEP_M / float(np.linalg.norm(sweep_radii(robot, geom)))
    si.setStateValidityCheckingResolution(step / space.space.getMaximumExtent())
    setup.setStartAndGoalStates(space.new_state(query.start), space.new_state(query.goal))
    bench = ot.Benchmark(setup, name)
    planner = make_planner("RRTConnect", si, world)
    planner.setName("RRTConnect_plain")
    bench.addPlanner(planner)
    checker = MotionChecker(world, space)
    extra: dict[str, list[list[Any]]] = {}

    def before(planner: Any) -> None:
        checks[0] = 0

    def after(planner: Any, run: Any) -> None:
        valid_path = (
            setup.haveExactSolutionPath()
            and revalidate(checker, solution_array(setup, space)).valid
        )
        extra.setdefault(planner.getName(), []).append(
            [checks[0], 0, explored_states(planner, si), int(valid_path)]
        )

    return _benchmark(bench, before, after, extra, config)


def add_columns(
    log: str,
    extra: dict[str, list[list[Any]]],
    los: Collection[str] = (),
) -> str:
    """OMPL's benchmark log with :data:`EXTRA_COLUMNS` added to every planner's runs, and
    :data:`LOS_COLUMNS` to those of the planners named in ``los`` (``extra``: planner name →
    one value list per run, in run order)."""
    lines = log.split("\n")
    out: list[str] = []
    planner: str | None = None
    i = 0
    while i < len(lines):
        line = lines[i]
        out.append(line)
        if line.startswith("geometric_") and planner is None:
            planner = line[len("geometric_") :]
        elif planner is not None and line.endswith(" properties for each run"):
            count = int(line.split()[0])
            columns = EXTRA_COLUMNS + (LOS_COLUMNS if planner in los else ())
            out[-1] = f"{count + len(columns)} properties for each run"
            out += lines[i + 1 : i + 1 + count]
            out += [f"{n} {t}" for n, t in columns]
            i += count
        elif planner is not None and line.endswith(" runs") and line.split()[0].isdigit():
            n = int(line.split()[0])
            rows = extra.get(planner, [])
            if len(rows) != n:
                raise InvalidArgumentError(
                    f"benchmark log: {planner} has {n} runs, armplan recorded {len(rows)}"
                )
            for k in range(n):
                i += 1
                out.append(lines[i] + "".join(f"{v}; " for v in rows[k]))
            planner = None
        i += 1
    return "\n".join(out)


def _database(logs: list[Path], db: Path) -> None:
    """Planner Arena's database of ``logs``, written atomically."""

    def write(tmp: str) -> None:
        os.unlink(tmp)  # readBenchmarkLog appends to an existing database
        with contextlib.redirect_stdout(io.StringIO()):  # its "Processing ..." lines
            ot.readBenchmarkLog(tmp, [str(p) for p in logs], False)
            ot.computeViews(tmp, False)

    atomic_write(db, write, ".db")


def _summary(db: Path) -> list[dict[str, Any]]:
    con = sqlite3.connect(db)
    try:
        have = {row[1] for row in con.execute("PRAGMA table_info(runs)")}
        wanted = [
            "solved", "time", "solution_length", "simplified_solution_length",
            "configurations_checked", "explored_states", "revalidated", "simplification_time",
            "los_stop",
        ]  # fmt: skip
        columns = ", ".join(f"r.{c}" if c in have else "NULL" for c in wanted)
        query = (
            f"SELECT e.name, p.name, {columns} FROM runs r "
            "JOIN experiments e ON r.experimentid = e.id "
            "JOIN plannerConfigs p ON r.plannerid = p.id ORDER BY e.id, p.id"
        )
        rows = con.execute(query).fetchall()
    finally:
        con.close()
    groups: dict[tuple[str, str], list[tuple[Any, ...]]] = {}
    for row in rows:
        groups.setdefault((row[0], row[1].removeprefix("geometric_")), []).append(row[2:])
    out: list[dict[str, Any]] = []
    for (problem, planner), runs in groups.items():
        solved = [r for r in runs if r[0]]
        times = [float(r[1]) for r in runs]

        def med(k: int, pool: list[tuple[Any, ...]] = solved) -> float:
            vals = [float(r[k]) for r in pool if r[k] is not None]
            return float(np.median(vals)) if vals else float("nan")

        out.append(
            {
                "problem": problem,
                "planner": planner,
                "runs": len(runs),
                "success": len(solved) / len(runs),
                "time_median_s": float(np.median(times)),
                "time_p95_s": percentile(times, 95),
                "length_median": med(2),
                "simplified_length_median": med(3),
                "configurations_checked_median": med(4, runs),
                # the counts include simplification: divide by solve + simplification time
                "checks_per_s_median": float(
                    np.median(
                        [float(r[4]) / max(float(r[1]) + float(r[7] or 0), 1e-9) for r in runs]
                    )
                ),
                "explored_median": med(5, runs),
                "revalidated": sum(int(r[6] or 0) for r in solved),
                "solved": len(solved),
            }
        )
        stops = [str(r[8]) for r in runs if r[8] is not None]
        if stops:  # a LOS planner: why its walks ended
            out[-1]["los_stops"] = {k: stops.count(k) for k in sorted(set(stops))}
    by = {(r["problem"], r["planner"]): r for r in out}
    for r in out:
        if "los_stops" not in r:
            continue
        for other in ("RRTConnect", "astar"):  # LOS against them, same problem, same run
            base = by.get((r["problem"], other))
            if base is not None:
                r[f"time_over_{other}"] = r["time_median_s"] / max(base["time_median_s"], 1e-12)
                r[f"checks_over_{other}"] = r["configurations_checked_median"] / max(
                    base["configurations_checked_median"], 1.0
                )
                r[f"explored_over_{other}"] = r["explored_median"] / max(
                    base["explored_median"], 1.0
                )
    plain = {
        r["problem"]: float(r["time_median_s"]) for r in out if r["planner"] == "RRTConnect_plain"
    }
    for r in out:
        plain_time = plain.get(r["problem"])
        r["time_over_plain"] = float(r["time_median_s"]) / plain_time if plain_time else None
    return out


def run_plan_benchmark(config: PlanBenchConfig, progress: bool = False) -> dict[str, Any]:
    """Every problem of the suite, serially, in ``config.workers`` processes or on the dask
    scheduler ``config.dask``; see the module doc. Each finished problem's logs are written
    at once (atomically); the database is built at the end from the logs in problem order,
    so it holds the same rows however the problems were run."""
    if not config.planners:
        raise InvalidArgumentError(f"no planner given; planners: {', '.join(available_planners())}")
    twice = sorted({p for p in config.planners if list(config.planners).count(p) > 1})
    if twice:
        raise InvalidArgumentError(f"planner(s) {twice} given more than once")
    if config.dask is not None and config.workers > 1:
        raise InvalidArgumentError(
            "give workers (local processes) or a dask scheduler address, not both"
        )
    unknown = [p for p in config.planners if p not in available_planners()]
    if unknown:
        raise InvalidArgumentError(
            f"unknown planner(s) {unknown}; planners: {', '.join(available_planners())}"
        )
    stray = sorted(set(config.params) - set(config.planners))
    if stray:
        raise InvalidArgumentError(
            f"parameters given for planner(s) {stray} that are not benchmarked; "
            f"planners: {', '.join(config.planners)}"
        )
    if config.runs < 1 or not 0 < config.time_limit <= MAX_TIME_S:
        raise InvalidArgumentError(
            f"runs must be >= 1 and the time limit in (0, {MAX_TIME_S:g}] s, got "
            f"{config.runs} and {config.time_limit:g}"
        )
    if config.validity not in VALIDITIES:
        raise InvalidArgumentError(
            f"validity must be one of {', '.join(VALIDITIES)}, got {config.validity!r}"
        )
    if config.workers < 1:
        raise InvalidArgumentError(f"workers must be >= 1, got {config.workers}")
    problems = suite_problems(config.suite)
    out = Path(config.out)
    out.mkdir(parents=True, exist_ok=True)
    with _locked(out):
        return _run_locked(config, problems, out, progress)


def _run_locked(
    config: PlanBenchConfig, problems: list[Any], out: Path, progress: bool
) -> dict[str, Any]:
    """:func:`run_plan_benchmark` in ``out``, held by this process."""
    logs_dir = out / "logs"
    logs_dir.mkdir(parents=True, exist_ok=True)
    for stale in logs_dir.glob("*.log"):  # an earlier run's: this run's summary lists its own
        stale.unlink()
    done: dict[str, dict[str, Any]] = {}

    def keep(outcome: dict[str, Any]) -> None:
        for file, text in outcome["logs"]:
            outcome.setdefault("paths", []).append(str(atomic_write_text(logs_dir / file, text)))
        done[outcome["name"]] = outcome

    interrupted = run_jobs(
        run_problem,
        problems,
        keep,
        label="bench plan",
        progress=progress,
        workers=config.workers,
        dask=config.dask,
        kwargs={"config": config},
        # processes sharing the cores: fewer threads each, or OpenMP's threads fight
        worker_kwargs={"threads": max(1, (os.cpu_count() or 1) // config.workers)},
    )
    finished = [done[p.name] for p in problems if p.name in done]
    logs = [Path(path) for o in finished for path in o.get("paths", [])]
    db = out / "plan.db"
    rows: list[dict[str, Any]] = []
    if logs:
        _database(logs, db)
        rows = _summary(db)
    return {
        "benchmark": "plan",
        "inputs": {
            "suite": config.suite,
            "planners": list(config.planners),
            "runs": config.runs,
            "time_limit_s": config.time_limit,
            "seed": config.seed,
            "simplify": config.simplify,
            "plain_baseline": config.plain_baseline,
            "params": {p: dict(v) for p, v in config.params.items()},
            "validity": config.validity,
            "resolution_deg": config.resolution_deg,
            "workers": config.workers,
            "dask": config.dask,
            "problems": [p.name for p in problems],
        },
        "interrupted": interrupted,
        "database": str(db) if logs else None,
        "logs": [str(p) for p in logs],
        "validity": {o["name"]: o.get("validity", "") for o in finished},
        "skipped": {o["name"]: o["skipped"] for o in finished if o["skipped"]},
        "failed": {o["name"]: o["failed"] for o in finished if o["failed"]},
        "skipped_files": skipped_files(config.suite),
        "rows": rows,
        **run_metadata(),
    }


def _count(n: int, noun: str) -> str:
    return f"{n} {noun}" if n == 1 else f"{n} {noun}s"


def format_plan_report(record: dict[str, Any]) -> str:
    i = record["inputs"]
    head = (
        f"Planning benchmark: {_count(len(i['problems']), 'problem')}, {i['runs']} runs of at most "
        f"{i['time_limit_s']:g} s per planner (times and lengths: medians; lengths of solved "
        "runs in joint space)"
    )
    rows = [
        [
            r["problem"],
            r["planner"],
            f"{100 * r['success']:.0f} %",
            1e3 * r["time_median_s"],
            1e3 * r["time_p95_s"],
            r["length_median"],
            r["simplified_length_median"],
            round(r["configurations_checked_median"]),
            round(r["checks_per_s_median"]),
            round(r["explored_median"]),
            f"{r['revalidated']}/{r['solved']}",
            "" if r.get("time_over_plain") is None else f"{r['time_over_plain']:.3f}",
        ]
        for r in record["rows"]
    ]
    table = format_table(
        rows,
        [
            "problem",
            "planner",
            "success",
            "ms",
            "p95 ms",
            "length",
            "simplified",
            "checks",
            "checks/s",
            "explored",
            "revalidated",
            "time / plain",
        ],
    )
    out = [head, table]
    reasons: dict[str, list[str]] = {}
    for problem, planners in record["skipped"].items():
        for planner, reason in planners.items():
            reasons.setdefault(f"{planner}: {reason}", []).append(problem)
    for why, problems in reasons.items():
        out.append(f"skipped {why} ({_count(len(problems), 'problem')}: {', '.join(problems)})")
    ratios = [
        [
            r["problem"],
            r["planner"],
            *(
                f"{r[f'{kind}_over_{other}']:.3g}" if f"{kind}_over_{other}" in r else ""
                for other in ("RRTConnect", "astar")
                for kind in ("time", "checks", "explored")
            ),
        ]
        for r in record["rows"]
        if "time_over_RRTConnect" in r or "time_over_astar" in r
    ]
    if ratios:
        header = ["problem", "planner", "time/RRTC", "checks/RRTC", "explored/RRTC"]
        header += ["time/A*", "checks/A*", "explored/A*"]
        out.append("LOS planners against RRTConnect and A*, same problems (ratios of medians):")
        out.append(format_table(ratios, header))
    grid = [p for p, v in record.get("validity", {}).items() if v.startswith("grid")]
    if grid:
        out.append(f"checked by lookup on the C-space grid: {', '.join(grid)}")
    for problem, how in record.get("validity", {}).items():
        if how.startswith("world (") and record["inputs"].get("validity") == "grid":
            out.append(f"{problem}: checked on the {how}")
    los = [
        f"{r['problem']} {r['planner']}: "
        + ", ".join(f"{k} {v}" for k, v in r["los_stops"].items())
        for r in record["rows"]
        if r.get("los_stops") and set(r["los_stops"]) != {"solved"}
    ]
    if los:
        out.append("LOS walks that did not reach the goal (why they ended, runs):")
        out += [f"  {line}" for line in los]
    for problem, error in record["failed"].items():
        out.append(f"{problem}: failed (OMPL): {error}")
    for file, why in record["skipped_files"].items():
        out.append(f"not in the suite: {file} ({why})")
    if record["database"]:
        out.append(f"database (Planner Arena): {record['database']}")
    if record["interrupted"]:
        out.append("(interrupted: the problems above are the finished ones)")
    return "\n".join(out)
