"""One planning query through OMPL: a start and a goal configuration in a collision world.

The problem: :class:`~armplan.planning.space.JointSpace` (circle joints wrap), validity and
motions from :class:`~armplan.planning.checks.MotionChecker`, OMPL's ``SimpleSetup`` and the
planner by name. The answer is a :class:`PlanResult` whatever happens — solved, timed out,
approximate — whose path has been re-checked state by state and motion by motion, a motion
the query's checker certified already (and its two states) by its certificate
(:func:`~armplan.planning.checks.revalidate`). Bad queries raise: a start or goal of the
wrong length, outside the limits (JointLimitError) or in collision (PlanningError naming the
pair). OMPL objects live only inside one call, so nothing is left for nanobind to report as
leaked at exit: each query ends with a collection of the young generations, where its
objects are (a full collection took 64 ms in a process holding a pipeline's objects).
"""

from __future__ import annotations

import dataclasses
import gc
import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

from .._checks import frozen
from ..collision import CollisionWorld
from ..collision.clearance_kernel import TOLERANCE
from ..errors import InvalidArgumentError, PlanningError
from .checks import CONTACT_M, CheckCounts, Checker, MotionChecker, revalidate
from .grid import conservative_grid
from .grid_checks import GridChecker
from .ompl_planners import OMPL_PLANNERS
from .registry import make_planner, plans_goal_sets
from .space import JointSpace

__all__ = [
    "NO_GOAL_SET",
    "PlanResult",
    "PlanningContext",
    "check_seed",
    "explored_states",
    "free_status",
    "make_setup",
    "plan",
    "require_free",
    "seed_ompl",
    "solution_array",
    "takes_goal_sets",
]

ou.setLogLevel(ou.LOG_WARN)  # OMPL's Info/Debug lines off; callers may lower the level again

# ompl 2.0.1: PRM and PRMstar given a GoalStates goal never return from solve with armplan's
# Python validity callbacks (checked on the 2R arm and the IRB 120: the process hangs past the
# time limit, idle); with one goal they work. RRTConnect, RRT, RRTstar, InformedRRTstar,
# BITstar, FMT and the KPIECEs plan to a goal set (checked).
NO_GOAL_SET = ("PRM", "PRMstar")


@dataclass(frozen=True)
class PlanResult:
    """A planning query's outcome.

    Attributes:
        planner: the planner's name.
        status: "solved", "approximate" (closest state reached, not the goal), "timeout"
            (nothing within the time), "no_path" (a grid planner found no path through the
            conservative grid's free cells at its resolution: not a proof for the continuous
            space), "invalid_path" (re-validation failed; never expected).
        path: (k, dof) [rad for revolute, m for prismatic joints] from start to goal (to the
            state nearest the goal when "approximate"), re-validated; empty (0, dof) when
            there is none.
        length: ``path``'s length in OMPL's metric of the joint space (Euclidean without
            circle joints; with them the sum of the joints' distances), as the benchmark
            reports it.
        time_s: the whole call [s]: the checks of the start and goal, the setup, the solve,
            the simplification and the re-validation.
        solve_time_s / simplify_time_s / revalidate_time_s: the planner's own time, OMPL's
            simplification's and the re-validation's [s] (parts of ``time_s``).
        states_checked / motions_checked / configurations_checked: collision work of this
            query (a grid planner's cached C-space grid is built once, not counted here).
        revalidation_checks: configurations the re-validation checked (the states and the
            motions the query's checker had not certified, a certified motion's ends
            included: see :mod:`armplan.planning.certificates`).
        explored: states the planner explored (its graph's vertices; cells a grid search
            expanded; -1 for BITstar, whose planner data cannot be read safely).
        exploration: what a planner of ours saw, as arrays for figures (its
            ``exploration()``): a grid search's ``expanded`` configurations (cell centres), a
            LOS walk's ``points``, candidate ``segment_origins``/``segment_moves``/
            ``segment_free`` and ``stop``/``reason``; empty for OMPL's planners.
    """

    planner: str
    status: str
    path: NDArray[np.float64]
    length: float
    time_s: float
    states_checked: int
    motions_checked: int
    configurations_checked: int
    revalidation_checks: int
    simplified: bool
    explored: int
    exploration: Mapping[str, Any] = field(default_factory=dict)
    goal_index: int = -1
    goals_tried: int = 1
    simplify_time_s: float = 0.0
    solve_time_s: float = 0.0
    revalidate_time_s: float = 0.0

    @property
    def solved(self) -> bool:
        return self.status == "solved"


# OMPL planners that evaluate the termination condition in a thread of their own (PRM's
# solution thread): a budget reaches them through the validity callbacks, not a Python
# condition (ompl 2.0.1's solve() keeps the GIL while it joins that thread)
THREADED_PTC = ("PRM", "PRMstar", "LazyPRM", "LazyPRMstar", "SPARS", "SPARStwo")

# coal calls a motion may make during simplification (planning's: checks.MAX_EXACT): a
# shortcut that grazes an obstacle is refused sooner, and the simplification of the IRB 120
# pick path took 1.2 s at 20 against 3.5 s at 200
SIMPLIFY_EXACT = 20
# configurations one simplification may check (its budget: the same path at any load)
SIMPLIFY_CHECKS = 200_000
MIN_SIMPLIFY_S = 0.1  # [s] simplification's time when the solve used all of the limit
MAX_TIME_S = 1e6  # [s] OMPL turned 1e10 s into a deadline already past (a 1.6 ms timeout)


def takes_goal_sets(planner: str) -> bool:
    """Whether :func:`plan` gives ``planner`` a goal set at once (OMPL's planners but those
    of :data:`NO_GOAL_SET`, and armplan's that say so), rather than one goal after the
    other, nearest first, each with an equal share of the time left."""
    return (planner in OMPL_PLANNERS and planner not in NO_GOAL_SET) or plans_goal_sets(planner)


def free_status(
    world: CollisionWorld, q: NDArray[np.float64]
) -> tuple[str, tuple[str, str] | None, float]:
    """Whether ``q`` can be planned from or to: ``"free"``, ``"collision"``, or
    ``"too_close"`` (within :data:`~armplan.planning.checks.CONTACT_M` of contact by the
    distances certified motions use: no certified motion leaves or reaches it); the closest
    pair and its signed distance [m] where coal measured it, else None and a lower bound of
    the smallest distance minus margin (NaN when the world has no pairs).

    Cheapest first: the sphere kernel's bound; where it cannot tell the state clear, coal's
    collision check, then every pair's distance with meshes as their convex hulls (what
    :class:`~armplan.planning.checks.MotionChecker` measures near contact); coal's all-pair
    mesh distance only to name the pair of a state in collision or too close."""
    if not world.geometry.collisionPairs:
        return "free", None, float("nan")
    bound = float(world.clearance_bound(q, threads=1))
    if bound > CONTACT_M:  # free and clear: no coal distance (milliseconds with meshes)
        return "free", None, bound
    colliding = world.in_collision(q)
    if not colliding:
        pairs = range(len(world.geometry.collisionPairs))
        gaps = world.pair_distance_bounds(q, pairs) - np.asarray(world.pair_margins) - TOLERANCE
        if float(gaps.min()) > CONTACT_M:
            return "free", None, float(gaps.min())
    nearest = world.distance(q)
    return ("collision" if colliding else "too_close"), nearest.pair, nearest.distance


def require_free(world: CollisionWorld, q: ArrayLike, name: str) -> NDArray[np.float64]:
    """``q`` checked for shape, finiteness and limits; PlanningError naming the pair if it
    collides, or if it is within :data:`~armplan.planning.checks.CONTACT_M` of contact (no
    certified motion could leave or reach it)."""
    arr = world.robot.require_within_limits(q, name)
    status, pair, distance = free_status(world, arr)
    if status == "collision" and pair is not None:
        # no depth: coal measures it through a planar prism's thickness, not in the plane
        raise PlanningError(f"{name} is in collision: {pair[0]} against {pair[1]}")
    if status == "too_close" and pair is not None:
        raise PlanningError(
            f"{name} is {1e3 * distance:.3g} mm from a collision ({pair[0]} against "
            f"{pair[1]}): in contact, so no certified motion can leave or reach it (at least "
            f"{1e3 * CONTACT_M:.3g} mm is needed, with meshes measured as their convex hulls); "
            "move it"
        )
    return arr


def plan(
    world: CollisionWorld,
    start: ArrayLike,
    goal: ArrayLike,
    *,
    planner: str = "RRTConnect",
    time_limit: float = 1.0,
    seed: int = 0,
    simplify: bool = False,
    params: Mapping[str, Any] | None = None,
    validity: str = "world",
    resolution_deg: float = 1.0,
    max_checks: int | None = None,
) -> PlanResult:
    """:meth:`PlanningContext.plan` in ``world``'s context (built on the first call, reused by
    every later one on the same world: a loop of ``plan()`` calls costs what a context's
    queries do)."""
    if not isinstance(world, CollisionWorld):
        raise InvalidArgumentError(
            f"world must be a CollisionWorld (a scene's .world), got {type(world).__name__}"
        )
    return PlanningContext.of(world).plan(
        start,
        goal,
        planner=planner,
        time_limit=time_limit,
        seed=seed,
        simplify=simplify,
        params=params,
        validity=validity,
        resolution_deg=resolution_deg,
        max_checks=max_checks,
    )


class PlanningContext:
    """What every planning query in one collision world shares, built once: the joint space
    (OMPL's state space of the robot's joints) and the world's sphere model and compiled
    kernel (its verdicts and its motion certification), loaded or compiled here rather than in
    the first query. The world's own caches
    (coal's broad phase, thread pools, the convex-hull geometry, the conservative grids) are
    kept with the world. Each query still builds its own OMPL ``SimpleSetup``, validity checker
    and planner (0.2 ms on the Panda): they hold the query's start, goal and counters.

    ``PlanningContext.of(world)`` is the context :func:`plan` uses for ``world`` (one per
    world, released with it); a context made directly is its caller's."""

    def __init__(self, world: CollisionWorld) -> None:
        self.world = world
        self.space = JointSpace(world.robot)
        if world.geometry.collisionPairs:  # the kernel's arrays built, its code loaded
            robot = world.robot
            q = np.clip(np.zeros(robot.dof), robot.lower, robot.upper)
            world.clearance.verdicts(q[None])
            # a motion's certification too (its march), so no timed solve compiles it
            MotionChecker(world, self.space).warm(q)

    @classmethod
    def of(cls, world: CollisionWorld) -> PlanningContext:
        """The context shared by every :func:`plan` call on ``world``."""
        # kept on the world (a cycle the collector frees with it): a weak mapping from the
        # world would never release it, the context refers to its world
        context = world.__dict__.get("_planning_context")
        if context is None:
            context = world.__dict__["_planning_context"] = cls(world)
        return context

    def plan(
        self,
        start: ArrayLike,
        goal: ArrayLike,
        *,
        planner: str = "RRTConnect",
        time_limit: float = 1.0,
        seed: int = 0,
        simplify: bool = False,
        params: Mapping[str, Any] | None = None,
        validity: str = "world",
        resolution_deg: float = 1.0,
        max_checks: int | None = None,
    ) -> PlanResult:
        """Plan from ``start`` to ``goal`` (dof,) [rad] among ``world``'s obstacles with the planner
        ``planner`` (a name of :func:`~armplan.planning.registry.available_planners`) for at most
        ``time_limit`` seconds; ``seed`` seeds OMPL's random generator (see :func:`seed_ompl`).

        ``goal`` may be a goal set (k, dof), every IK solution of a pose: the path ends at
        whichever goal the planner reaches (``PlanResult.goal_index``). OMPL's planners get them
        all at once (``ob.GoalStates``: RRTConnect roots its goal tree at each), except those of
        :data:`NO_GOAL_SET`; so does armplan's ``RRTC`` (a goal tree rooted at each goal).
        armplan's other planners (LOS, A*) walk towards one goal, and those try them nearest
        first (joint-space distance), each attempt given an equal share
        of the time left.

        ``validity``: ``"world"`` checks states and motions with the collision world
        (:class:`~armplan.planning.checks.MotionChecker`); ``"grid"`` looks them up on the
        conservative C-space grid of ``resolution_deg`` (2- and 3-joint robots,
        :class:`~armplan.planning.grid_checks.GridChecker`). Either way the path is re-validated
        against the world.

        ``max_checks``: a budget of configurations the collision checks may evaluate (coal's
        calls included); planning stops on it as on the time limit, whichever comes first. A
        budget ends a run at the same point on a busy machine as on a quiet one (same seed, same
        result), which a time limit cannot: tests plan on budgets. A goal set's attempts share it
        as they share the time."""
        t_call = time.perf_counter()
        if isinstance(time_limit, bool) or not isinstance(time_limit, int | float | np.number):
            raise InvalidArgumentError(
                f"time_limit must be a number of seconds, got {time_limit!r}"
            )
        if not isinstance(simplify, bool | np.bool_):
            raise InvalidArgumentError(f"simplify must be True or False, got {simplify!r}")
        if params is not None and not isinstance(params, Mapping):
            raise InvalidArgumentError(
                f"params must be a mapping of parameter name to value, got {type(params).__name__}"
            )
        if not isinstance(planner, str):
            raise InvalidArgumentError(f"planner must be a planner's name, got {planner!r}")
        if not (np.isfinite(time_limit) and 0 < time_limit <= MAX_TIME_S):
            raise InvalidArgumentError(
                f"time_limit must be in (0, {MAX_TIME_S:g}] s, got {time_limit}"
            )
        if max_checks is not None and (
            isinstance(max_checks, bool)
            or not isinstance(max_checks, int | np.integer)
            or max_checks < 1
        ):
            raise InvalidArgumentError(
                f"max_checks must be a whole number >= 1, got {max_checks!r}"
            )
        world = self.world
        q0 = require_free(world, start, "start")
        goals = _goal_rows(world, goal)
        seed_ompl(seed)

        def once(rows: NDArray[np.float64], seconds: float, checks: int | None) -> PlanResult:
            return _plan_once(
                world,
                q0,
                rows,
                seconds,
                checks,
                planner=planner,
                params=params,
                validity=validity,
                resolution_deg=resolution_deg,
                simplify=simplify,
                space=self.space,
            )

        def whole(result: PlanResult) -> PlanResult:  # time_s: the call, its checks included
            return dataclasses.replace(result, time_s=time.perf_counter() - t_call)

        at_goal = np.flatnonzero(self.space.distances(q0, goals) <= 1e-12)
        if len(at_goal):  # the start is a goal: no motion (a planner would still wander, or turn
            # a wrist a full turn to a 2π copy of the goal)
            i = int(at_goal[0])
            return whole(
                PlanResult(
                    planner=planner,
                    status="solved",
                    path=frozen(np.stack([q0, goals[i]])),
                    length=0.0,
                    time_s=0.0,
                    states_checked=0,
                    motions_checked=0,
                    configurations_checked=0,
                    revalidation_checks=0,
                    simplified=False,
                    explored=0,
                    goal_index=i,
                )
            )
        if len(goals) == 1 or takes_goal_sets(planner):
            return whole(once(goals, float(time_limit), max_checks))
        space = self.space
        order = np.argsort(space.distances(q0, goals), kind="stable")
        deadline = time.perf_counter() + float(time_limit)
        tried: list[PlanResult] = []
        spent = 0
        for n, i in enumerate(order):
            share = (deadline - time.perf_counter()) / (len(order) - n)
            checks = None if max_checks is None else (max_checks - spent) // (len(order) - n)
            if share <= 0 or (checks is not None and checks < 1):
                break
            result = once(goals[i : i + 1], share, checks)
            spent += result.configurations_checked
            tried.append(dataclasses.replace(result, goal_index=int(i) if result.solved else -1))
            if result.solved:
                break
        if not tried:  # no time left for any attempt: the nearest goal, for its status
            last = once(goals[order[:1]], 1e-3, 1)
            return whole(dataclasses.replace(last, goal_index=int(order[0]) if last.solved else -1))
        return whole(_combined(tried))


def _goal_rows(world: CollisionWorld, goal: ArrayLike) -> NDArray[np.float64]:
    """The goal (dof,) or goal set (k, dof) as rows, each checked as :func:`require_free`."""
    dof = world.robot.dof
    arr = np.asarray(goal, dtype=np.float64)
    if arr.ndim == 2 and arr.shape[1] == dof and len(arr) >= 1:
        names = [f"goal {i}" for i in range(len(arr))] if len(arr) > 1 else ["goal"]
        return np.stack([require_free(world, g, n) for g, n in zip(arr, names, strict=True)])
    if arr.ndim == 2:
        raise InvalidArgumentError(
            f"a goal set must be (k, {dof}) with k >= 1, got shape {arr.shape}"
        )
    return require_free(world, arr, "goal")[None]


def _combined(tried: list[PlanResult]) -> PlanResult:
    """One result for attempts at a goal set, one goal after the other: the last attempt's
    outcome (solved, or the last failure), the work and time of all of them."""
    last = tried[-1]
    return dataclasses.replace(
        last,
        time_s=sum(r.time_s for r in tried),
        simplify_time_s=sum(r.simplify_time_s for r in tried),
        solve_time_s=sum(r.solve_time_s for r in tried),
        revalidate_time_s=sum(r.revalidate_time_s for r in tried),
        states_checked=sum(r.states_checked for r in tried),
        motions_checked=sum(r.motions_checked for r in tried),
        configurations_checked=sum(r.configurations_checked for r in tried),
        explored=sum(max(r.explored, 0) for r in tried),
        goals_tried=len(tried),
    )


def _plan_once(
    world: CollisionWorld,
    q0: NDArray[np.float64],
    goals: NDArray[np.float64],
    time_limit: float,
    max_checks: int | None,
    *,
    planner: str,
    params: Mapping[str, Any] | None,
    validity: str,
    resolution_deg: float,
    simplify: bool,
    space: JointSpace | None = None,
) -> PlanResult:
    """One OMPL solve from ``q0`` to the goal set ``goals`` (k, dof), checked as in :func:`plan`."""
    t_call = time.perf_counter()
    setup, space, checker = make_setup(world, q0, goals, validity, resolution_deg, space)
    exact = checker if isinstance(checker, MotionChecker) else MotionChecker(world, space)
    si = setup.getSpaceInformation()
    chosen = make_planner(planner, si, world, params)
    setup.setPlanner(chosen)
    t0 = time.perf_counter()
    stop = ob.timedPlannerTerminationCondition(float(time_limit))
    if max_checks is not None and planner in THREADED_PTC:
        # the condition is read from a second thread while solve() holds the GIL in join():
        # a Python condition there deadlocked (seen once in four runs); the callbacks, on the
        # solving thread, end the solve instead
        checker.stop_when = (max_checks, stop)
    elif max_checks is not None:
        counts = checker.counts
        budget = ob.PlannerTerminationCondition(lambda: counts.configurations >= max_checks)
        stop = ob.plannerOrTerminationCondition(stop, budget)
    outcome = setup.solve(stop)
    solving = time.perf_counter() - t0
    status = _status(outcome, setup)
    explored = explored_states(chosen, si)
    report = getattr(chosen, "exploration", None)
    exploration = dict(report()) if callable(report) else {}
    path = np.zeros((0, world.robot.dof))
    simplifying = 0.0
    if status in ("solved", "approximate"):
        if simplify and status == "solved":
            t_simplify = time.perf_counter()
            planning_exact = checker.max_exact if isinstance(checker, MotionChecker) else 0
            if isinstance(checker, MotionChecker):  # a refused shortcut costs length only
                checker.max_exact = SIMPLIFY_EXACT
            # bounded by a budget of configurations (the same path at any load) and by the
            # time the solve left (a wall-clock bound, reached only by a huge path)
            budget = checker.counts.configurations + SIMPLIFY_CHECKS
            counts = checker.counts
            left = max(float(time_limit) - solving, MIN_SIMPLIFY_S)
            done = ob.plannerOrTerminationCondition(
                ob.timedPlannerTerminationCondition(left),
                ob.PlannerTerminationCondition(lambda: counts.configurations >= budget),
            )
            try:
                setup.simplifySolution(done)
            finally:  # the re-check (the same checker) certifies as planning did
                if isinstance(checker, MotionChecker):
                    checker.max_exact = planning_exact
            simplifying = time.perf_counter() - t_simplify
        path = solution_array(setup, space)
    del setup, si, chosen, stop
    gc.collect(1)  # this query's OMPL objects are young: free them now (nanobind's exit check)
    checked = 0
    t_check = time.perf_counter()
    if len(path):
        verdict = revalidate(exact, path)
        checked = verdict.configurations
        if not verdict.valid:
            status = "invalid_path"
    goal_index = -1
    if status == "solved":
        goal_index = int(np.argmin(space.distances(path[-1], goals)))
    return PlanResult(
        planner=planner,
        status=status,
        path=frozen(path if status != "invalid_path" else np.zeros((0, world.robot.dof))),
        length=space.length(path) if len(path) and status != "invalid_path" else float("nan"),
        time_s=time.perf_counter() - t_call,
        states_checked=checker.counts.states,
        motions_checked=checker.counts.motions,
        configurations_checked=checker.counts.configurations,
        revalidation_checks=checked,
        simplified=simplify and status == "solved",
        explored=explored,
        exploration=exploration,
        goal_index=goal_index,
        simplify_time_s=simplifying,
        solve_time_s=solving,
        revalidate_time_s=time.perf_counter() - t_check,
    )


def make_setup(
    world: CollisionWorld,
    start: NDArray[np.float64],
    goal: NDArray[np.float64],
    validity: str = "world",
    resolution_deg: float = 1.0,
    space: JointSpace | None = None,
) -> tuple[og.SimpleSetup, JointSpace, Checker]:
    """OMPL's SimpleSetup for ``start`` → ``goal`` in ``world``: the joint space, the state
    validity checker and the motion validator of ``validity`` (see :func:`plan`; no planner
    yet). ``goal`` (dof,) or a goal set (k, dof), given to OMPL as ``ob.GoalStates``; the
    checker's ``query`` holds the first goal. With the grid, a start or goal in a blocked
    cell is a PlanningError. ``space``: the robot's JointSpace, made here when not given."""
    goals = np.atleast_2d(np.asarray(goal, dtype=float))
    space = JointSpace(world.robot) if space is None else space
    checker: Checker
    if validity == "world":
        checker = MotionChecker(world, space)
    elif validity == "grid":
        grid = conservative_grid(world, resolution_deg)
        checker = GridChecker(grid, space)
        named = [("start", start)] + [("goal", g) for g in goals]
        for name, q in named:
            if not checker.state_free(q):
                cells = ", ".join(f"{c:.3g}" for c in grid.cell)
                finer = (
                    "a finer resolution_deg"
                    if world.robot.revolute.all()
                    else "a finer resolution_deg (revolute joints; prismatic ones get 1/200 of "
                    "their range)"
                )
                raise PlanningError(
                    f"{name} lies in a blocked cell of the conservative grid (cells {cells} "
                    f"[rad, m] per joint; some configuration of the cell collides): use "
                    f"{finer} or validity='world'"
                )
        checker.counts = CheckCounts()
    else:
        raise InvalidArgumentError(f"validity must be 'world' or 'grid', got {validity!r}")
    checker.query = (np.array(start, dtype=float), goals[0].copy())
    checker.goals = goals.copy()
    setup = og.SimpleSetup(space.space)
    si = setup.getSpaceInformation()
    setup.setStateValidityChecker(checker.validity_function())
    si.setMotionValidator(checker.motion_validator(si))
    if len(goals) == 1:
        setup.setStartAndGoalStates(space.new_state(start), space.new_state(goals[0]))
    else:  # GoalStates copies each state it is given
        setup.setStartState(space.new_state(start))
        goal_set = ob.GoalStates(si)
        for g in goals:
            goal_set.addState(space.new_state(g))
        setup.setGoal(goal_set)
    return setup, space, checker


def solution_array(setup: og.SimpleSetup, space: JointSpace) -> NDArray[np.float64]:
    """The setup's solution path as a (k, dof) array."""
    path = setup.getSolutionPath()
    return np.array([space.to_array(path.getState(i)) for i in range(path.getStateCount())])


# BITstar's getPlannerData ties its SpaceInformation in a cycle nothing frees: nanobind then
# prints dozens of "leaked" lines at exit (checked; the other bound planners do not)
NO_PLANNER_DATA = ("kBITstar", "BITstar")


def explored_states(planner: ob.Planner, si: ob.SpaceInformation) -> int:
    """What a planner of ours reports (its ``explored_count``: cells a grid search expanded,
    states a LOS search explored), else the vertices of the planner's
    graph (OMPL's ``getPlannerData``; a Python planner may not override it, see STACK-NOTES);
    -1 where that cannot be asked (:data:`NO_PLANNER_DATA`)."""
    explored = getattr(planner, "explored_count", None)
    if explored is not None:
        return int(explored)
    if planner.getName() in NO_PLANNER_DATA:
        return -1
    data = ob.PlannerData(si)
    planner.getPlannerData(data)
    return int(data.numVertices())


def _status(outcome: ob.PlannerStatus, setup: og.SimpleSetup) -> str:
    if outcome.getStatus() == ob.PlannerStatus.INFEASIBLE:
        return "no_path"
    if not outcome:
        return "timeout"
    return "solved" if setup.haveExactSolutionPath() else "approximate"


def check_seed(seed: object) -> int:
    """``seed`` as a planning seed: an integer in [0, 2**31) (InvalidArgumentError else)."""
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or not 0 <= seed < 2**31:
        raise InvalidArgumentError(f"seed must be an integer in [0, 2**31), got {seed!r}")
    return int(seed)


def seed_ompl(seed: int) -> None:
    """Seed OMPL's random generators for the planner made next: same seed, same run. OMPL
    reseeds its seed generator on every call but logs an error after the first random number
    has been drawn (its seeds are meant to be set once), so the log is silenced around the
    call; OMPL refuses 0, so seed s is given to it as s + 1."""
    check_seed(seed)
    level = ou.getLogLevel()
    ou.setLogLevel(ou.LOG_NONE)
    try:
        ou.RNG.setSeed(int(seed) + 1)
    finally:
        ou.setLogLevel(level)
