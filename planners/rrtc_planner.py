"""``RRTC``: RRTConnect compiled with the clearance kernel, as an OMPL planner.

The search is :func:`.rrtc_kernel.rrtc` (see its module doc): OMPL's RRTConnect without a
Python call per motion. Motions are certified exactly as
:class:`~armplan.planning.checks.MotionChecker` certifies them (the kernel's part compiled,
coal's part here), so a path is as provably free as one of OMPL's planners; only the search
loop moved. It plans to a goal set at once (its goal tree has a root at each goal) and tries
the straight motion to each goal first, nearest first (a start that is a goal is returned as
it is). Parameters: ``range`` (the longest extension, OMPL's name; default 0.2 of the space's
maximum extent, OMPL's default). It needs ``validity="world"``.

Why not OMPL's own: OMPL's RRTConnect calls the checker from Python for every motion and
state; ``armplan bench plan --vs roboplan --planners RRTC,RRTConnect`` compares the two (the
CHANGELOG and the README give the figures).

The search hands the checker the certificates of its path's motions as it issued them
(:mod:`armplan.planning.certificates`), so the re-check of the path checks its states and
certifies only what no certificate covers (a circle joint's motion walked backwards).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

from armplan.collision import CollisionWorld
from armplan.errors import InvalidArgumentError, PlanningError
from armplan.planning.checks import (
    FLOOR_M,
    MAX_STEPS,
    PROBES,
    QUICK_STEPS,
    MarchState,
    MotionChecker,
    motion_checker_of,
)
from armplan.planning.registry import register_planner
from armplan.planning.space import JointSpace

from . import rrtc_kernel as kernel
from .inputs import start_and_goal

__all__ = ["RRTCPlanner"]

Certified = tuple[NDArray[np.float64], NDArray[np.float64]]  # a certified motion: (a, d)

CHUNK = 64  # iterations between two looks at the termination condition
CAPACITY = 1024  # nodes a tree holds at first (doubled when full)


class RRTCPlanner(ob.Planner):
    """RRTC on ``si`` for ``world`` (see the module doc)."""

    def __init__(
        self, si: ob.SpaceInformation, world: CollisionWorld, range: float | None = None
    ) -> None:
        super().__init__(si, "RRTC")
        self.world = world
        self.range = float(range) if range is not None else 0.2 * si.getMaximumExtent()
        _warm(world)
        self.explored_count = 0
        self.iterations = 0
        self.handed_back = 0  # motions the kernel handed back to coal

    def solve(self, ptc: ob.PlannerTerminationCondition) -> ob.PlannerStatus:
        si = self.getSpaceInformation()
        checker = motion_checker_of(si)
        if checker is None:
            raise PlanningError(
                "RRTC certifies motions with the world's sphere kernel: plan with validity='world'"
            )
        space = checker.space  # the problem's joint space (its OMPL space is si's)
        start, first = start_and_goal(self, space)
        goals = checker.goals if checker.goals is not None else first[None]
        found = self._search(checker, start, np.atleast_2d(goals), ptc)
        if found is None:
            return ob.PlannerStatus(ob.PlannerStatus.TIMEOUT)
        path, certified = found
        for a, d in certified:  # the search's certificates of the path's motions
            checker.certificates.add(a, d)
        solution = og.PathGeometric(si)
        for q in path:
            solution.append(space.new_state(q))
        self.getProblemDefinition().addSolutionPath(solution, False, 0.0, self.getName())
        return ob.PlannerStatus(ob.PlannerStatus.EXACT_SOLUTION)

    def _search(
        self,
        checker: MotionChecker,
        start: NDArray[np.float64],
        goals: NDArray[np.float64],
        ptc: ob.PlannerTerminationCondition,
    ) -> tuple[list[NDArray[np.float64]], list[Certified]] | None:
        """The path from ``start`` to one of ``goals`` and the certificates of its motions
        (:func:`_path`), or None when ``ptc`` ended the search."""
        space, world = checker.space, checker.world  # the problem's: its certificates' world
        self.explored_count, self.handed_back = 1 + len(goals), 0
        if not world.geometry.collisionPairs:  # nothing can collide: the nearest goal
            return [start, goals[int(np.argmin(space.distances(start, goals)))]], []
        clearance = world.clearance
        # the goal tree's roots nearest first: the direct motions are tried in this order
        order = np.argsort(space.distances(start, goals), kind="stable")
        run = _Run.new(space, clearance, start, goals[order], self.range)
        kernel.seed(int(ou.RNG().uniformInt(0, 2**31 - 2)))
        counts = checker.counts
        seen = np.zeros(2, dtype=np.int64)  # the kernel's counters already in counts
        reg, pending, march = run.reg, run.pending, run.march
        try:
            while True:
                code = run.step(CHUNK)
                counters = reg[[kernel.REG.CONFIGS, kernel.REG.MOTIONS]]
                counts.configurations += int(counters[0] - seen[0])
                counts.motions += int(counters[1] - seen[1])
                seen = counters
                if code == kernel.SOLVED:
                    return _path(run, reg)
                if code == kernel.FULL:
                    run.grow()
                    continue
                if code == kernel.NEED:
                    self.handed_back += 1
                    a = run.nodes[reg[kernel.REG.TREE], reg[kernel.REG.NEAREST]].copy()
                    free = checker.certify_rest(
                        a, pending[2].copy(), int(reg[kernel.REG.VERDICT_OUT]),
                        float(run.regf[1]), int(reg[kernel.REG.STEPS]),
                        int(reg[kernel.REG.PROBED]), float(run.regf[2]), march, counts,
                    )  # fmt: skip
                    reg[kernel.REG.VERDICT] = kernel.FREE_IN if free else kernel.BLOCKED_IN
                checker.check_budget()
                if ptc():
                    return None
        finally:
            self.explored_count = int(run.count.sum())
            self.iterations = int(reg[kernel.REG.ITERATIONS])

    def exploration(self) -> dict[str, Any]:
        """The last search's work: its iterations (samples drawn) and the motions the kernel
        handed back to coal."""
        return {"iterations": self.iterations, "handed_back": self.handed_back}

    def clear(self) -> None:
        super().clear()
        self.explored_count = self.iterations = self.handed_back = 0


def _path(run: _Run, reg: NDArray[np.int64]) -> tuple[list[NDArray[np.float64]], list[Certified]]:
    """Start root → the start tree's meeting node, then the goal tree's meeting node → its
    root; and each motion's certificate as the search certified it: from the parent by the
    child's move in the start tree, from the meeting motion's origin by the pending move
    between the trees, from the parent outwards in the goal tree (its path runs backwards)."""
    nodes, parent, moves = run.nodes, run.parent, run.moves
    head: list[NDArray[np.float64]] = []
    certified: list[Certified] = []
    i = int(reg[kernel.REG.SOL_START])
    while i >= 0:
        head.append(nodes[0, i].copy())
        if parent[0, i] >= 0:
            certified.append((nodes[0, parent[0, i]].copy(), moves[0, i].copy()))
        i = int(parent[0, i])
    tail: list[NDArray[np.float64]] = []
    i = int(reg[kernel.REG.SOL_GOAL])
    while i >= 0:
        tail.append(nodes[1, i].copy())
        if parent[1, i] >= 0:
            certified.append((nodes[1, parent[1, i]].copy(), moves[1, i].copy()))
        i = int(parent[1, i])
    origin = nodes[reg[kernel.REG.TREE], reg[kernel.REG.NEAREST]].copy()
    certified.append((origin, run.pending[2].copy()))
    return head[::-1] + tail, certified


@dataclass
class _Run:
    """One search's arrays, as :func:`.rrtc_kernel.rrtc` reads and writes them."""

    space: JointSpace
    clearance: Any
    nodes: NDArray[np.float64]
    parent: NDArray[np.int64]
    moves: NDArray[np.float64]
    count: NDArray[np.int64]
    reg: NDArray[np.int64]
    regf: NDArray[np.float64]
    pending: NDArray[np.float64]
    consts: NDArray[np.float64]
    march: MarchState

    @classmethod
    def new(
        cls, space: JointSpace, clearance: Any, start: NDArray[np.float64],
        goals: NDArray[np.float64], reach: float,
    ) -> _Run:  # fmt: skip
        """A search from ``start`` to the goal rows ``goals`` (k, dof), k >= 0."""
        dof, k = len(start), len(goals)
        nodes = np.empty((2, max(CAPACITY, 2 * k), dof))
        parent = np.full(nodes.shape[:2], -1, dtype=np.int64)
        nodes[0, 0], nodes[1, :k] = start, goals
        reg = np.zeros(kernel.REG.SIZE, dtype=np.int64)
        reg[kernel.REG.VERDICT] = kernel.NO_VERDICT
        return cls(
            space, clearance, nodes, parent, np.zeros_like(nodes),
            np.array([1, k], dtype=np.int64), reg,
            np.array([reach, 0.0, 0.0]), np.zeros((3, dof)),
            np.concatenate([[FLOOR_M, QUICK_STEPS, MAX_STEPS], PROBES]),
            MarchState.empty(len(clearance.world_pairs)),
        )  # fmt: skip

    def step(self, chunk: int) -> int:
        """Run the search until it returns (SOLVED, NEED, PAUSE after ``chunk`` iterations,
        or FULL)."""
        space, c, march = self.space, self.clearance, self.march
        code = kernel.rrtc(
            self.reg, self.regf, self.nodes, self.parent, self.moves, self.count, self.pending,
            space.lower, space.upper, space.circle, bool(space.circle.any()),
            c.pair_radii, self.consts, chunk, c.tree, c.geom, c.anchors, c.pairs,
            c.convex, march.rates, march.until, march.step_out,
        )  # fmt: skip
        return int(code)

    def grow(self) -> None:
        """Twice the room in both trees."""
        n = self.nodes.shape[1]
        nodes = np.empty((2, 2 * n, self.nodes.shape[2]))
        nodes[:, :n] = self.nodes
        parent = np.full((2, 2 * n), -1, dtype=np.int64)
        parent[:, :n] = self.parent
        moves = np.zeros_like(nodes)
        moves[:, :n] = self.moves
        self.nodes, self.parent, self.moves = nodes, parent, moves


def _warm(world: CollisionWorld) -> None:
    """Load (or compile, once per install) the search's code before a timed solve: a search
    with no goal, stopped before its first iteration."""
    if world.geometry.collisionPairs and not _WARM:
        space = JointSpace(world.robot)
        start = np.clip(np.zeros(world.robot.dof), space.lower, space.upper)
        run = _Run.new(space, world.clearance, start, np.zeros((0, len(start))), 1.0)
        run.step(0)
        _WARM.append(True)


_WARM: list[bool] = []


def _make(si: ob.SpaceInformation, world: CollisionWorld, params: dict[str, Any]) -> RRTCPlanner:
    unknown = sorted(set(params) - {"range"})
    if unknown:
        raise InvalidArgumentError(f"RRTC has no parameter(s) {unknown}; parameters: range")
    value = params.get("range")
    if value is not None:
        number = value if isinstance(value, int | float) and not isinstance(value, bool) else None
        if number is None or not (math.isfinite(number) and number > 0):
            raise InvalidArgumentError(f"RRTC parameter range={value!r}: expected a number > 0")
    return RRTCPlanner(si, world, value)


register_planner("RRTC", _make, goal_sets=True)
