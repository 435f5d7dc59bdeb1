"""The first run: armplan's kernels compiled once, in two processes, with a word on screen.

numba compiles a kernel on its first call and caches it on disk; a fresh install compiles
them all on its first planning or IK command, ~110 s of one core on this project's 2-core
host (the first ``armplan demo`` took 107 s). A compile is single-threaded, so
:func:`compile_kernels` runs the groups of :data:`GROUPS` (the IK kernels of a 6-axis arm; the
collision and planning kernels; a planar arm's IK), which share no kernel, each in a process
of its own, on what the demo runs, and the command goes on from numba's cache: the first
``armplan demo`` took 107 s, 56 s this way (quiet, this host).

:func:`cached` asks numba's own cache (its index file, stamped with the source's hash) for one
kernel of each group, so a cache outside the source tree (a read-only install, or
``NUMBA_CACHE_DIR``) counts, and a source edited since does not. Commands that compile call
:func:`prepare` first: nothing when cached, else the compile, with a line of progress where
stderr is a terminal (a log or a pipe keeps the command's own lines).
"""

from __future__ import annotations

import importlib
import multiprocessing
import os
import signal
import sys
import time
from collections.abc import Callable
from typing import Any

__all__ = ["GROUPS", "KERNELS", "cached", "compile_kernels", "prepare"]

GROUPS = ("ik", "planning", "planar")  # started in this order, at most one per core
# (module, function) whose cache entry stands for each group of kernels
KERNELS = (
    ("armplan.ik.sir_kernel", "_poses"),
    ("armplan.collision.clearance_kernel", "march"),
    ("armplan.planners.rrtc_kernel", "rrtc"),
)


def _entry_cached(module: str, function: str) -> bool:
    """Whether numba's cache holds a current entry of ``module.function`` (a kernel with
    ``cache=True``); True where that cannot be told (no cache, another numba's layout)."""
    dispatcher = getattr(importlib.import_module(module), function)
    try:
        return bool(dispatcher._cache._cache_file._load_index())
    except AttributeError:  # numba's private layout changed: assume cached, compile lazily
        return True


def cached() -> bool:
    """Whether every kernel of :data:`KERNELS` has a current entry in numba's cache."""
    return all(_entry_cached(module, function) for module, function in KERNELS)


def prepare() -> None:
    """Before a command that compiles: where the kernels are not cached, compile them
    (:func:`compile_kernels`), saying so once on a terminal."""
    if _DONE or cached():
        return
    _DONE.append(True)
    compile_kernels(progress=_terminal())


def compile_kernels(progress: bool = False) -> dict[str, float | None]:
    """Compile (or load) the kernels of each group of :data:`GROUPS` in a process of its own,
    at most one per core at a time; the seconds each took (None: it failed, and the command
    compiles what it needs itself). ``progress``: a line on stderr, updated each second.
    Ctrl-C (or TERM, HUP) stops the processes and raises KeyboardInterrupt."""
    context = multiprocessing.get_context("spawn")
    results = context.Queue()
    waiting = list(GROUPS)
    running: dict[str, Any] = {}
    took: dict[str, float | None] = {}
    cores = max(1, min(len(GROUPS), os.cpu_count() or 1))
    t0 = time.perf_counter()
    say = _line(progress)
    say(
        "armplan: compiling its kernels, once for this install (about a minute on 2 cores; "
        "later runs load them in under a second)"
    )
    try:
        while waiting or running:
            while waiting and len(running) < cores:
                group = waiting.pop(0)
                running[group] = context.Process(
                    target=_child, args=(group, os.getpid(), results), daemon=True
                )
                running[group].start()
            while not results.empty():
                group, seconds = results.get()
                took[group] = seconds
            for group, process in list(running.items()):
                if not process.is_alive():
                    process.join()
                    took.setdefault(group, None)
                    del running[group]
            say(f"  {time.perf_counter() - t0:.0f} s, {len(took)} of {len(GROUPS)} done", True)
            if running:
                time.sleep(0.2 if not progress else 1.0)
    finally:
        for process in running.values():  # interrupted: stop the compiles
            process.terminate()
            process.join()
    while not results.empty():
        group, seconds = results.get()
        took[group] = seconds
    say(f"  compiled in {time.perf_counter() - t0:.0f} s\n", True)
    return took


def _line(progress: bool) -> Callable[..., None]:
    def say(text: str, again: bool = False) -> None:
        if progress:
            print(("\r" if again else "") + text + ("" if again else "\n"), end="",
                  file=sys.stderr, flush=True)  # fmt: skip

    return say


def _child(group: str, parent: int, results: Any) -> None:
    """A compile process: Ctrl-C is its parent's to handle (which stops it), and it ends with
    its parent."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    from ._signals import die_with_parent

    die_with_parent(parent)
    t0 = time.perf_counter()
    try:
        WARM[group]()
    except Exception:  # the command compiles what it needs itself
        results.put((group, None))
        return
    results.put((group, time.perf_counter() - t0))


def _warm_ik() -> None:
    """The IK kernels the demo and ``armplan ik`` run for a 6-axis arm: SIR for a pose, OPW's
    branches (the solutions outside the limits)."""
    from .collision.scene import parse_scene
    from .demo import IRB120_PICK
    from .ik import solve
    from .ik.opw import polished_branches

    irb = parse_scene(IRB120_PICK, "<warm>")
    pose = irb.robot.fk(irb.query("pick").goal)
    solve(irb.robot, pose, solver="sir", seed=0)
    polished_branches(irb.robot, pose)


def _warm_planar() -> None:
    """SIR for a planar arm's point (its own specialisations: a group of its own, to balance
    the two processes)."""
    from .collision.scene import parse_scene
    from .demo import PLANAR_2R, PLANAR_2R_GOAL
    from .ik import solve
    from .pose import Pose

    planar = parse_scene(PLANAR_2R, "<warm>")
    point = Pose.from_rpy([*PLANAR_2R_GOAL, 0.0], [0.0, 0.0, 0.0])
    solve(planar.robot, point, solver="sir", seed=0, mask="xy")


def _warm_planning() -> None:
    """Every collision and planning kernel the demo and ``armplan plan`` run: the planning
    context (verdicts, bounds, the march), RRTC, OMPL's RRTConnect and LOS through the
    certified motions, a simplification and a trajectory; A* and LOS on a planar arm's grid."""
    import numpy as np

    from .collision.scene import parse_scene
    from .demo import IRB120_PICK, PLANAR_2R
    from .pipeline.trajectory import time_parameterise
    from .planning import plan
    from .planning.checks import MotionChecker
    from .planning.space import JointSpace

    irb = parse_scene(IRB120_PICK, "<warm>")
    pick = irb.query("pick")
    for planner in ("RRTC", "LOS+RRTConnect", "RRTConnect"):
        found = plan(irb.world, pick.start, pick.goal, planner=planner, simplify=True,
                     max_checks=50_000)  # fmt: skip
    if found.solved:
        robot = irb.robot
        checker = MotionChecker(irb.world, JointSpace(robot))
        ones = np.ones(robot.dof)
        time_parameterise(checker, found.path, ones, ones, 0.01)
    planar = parse_scene(PLANAR_2R, "<warm>")
    reach = planar.query("reach")
    for planner in ("astar", "LOS"):
        plan(planar.world, reach.start, reach.goal, planner=planner, max_checks=50_000)


WARM: dict[str, Callable[[], None]] = {
    "ik": _warm_ik,
    "planning": _warm_planning,
    "planar": _warm_planar,
}


def _terminal() -> bool:
    try:
        return sys.stderr.isatty()
    except (AttributeError, ValueError):
        return False


_DONE: list[bool] = []
